/* typedef and enum: typedef names as specifiers, casts and sizeof operands; a typedef name
   redeclared as a variable, parameter, member or tag; enumerators with and without values. */
typedef struct { float x, y, z; } Vec3;
typedef struct Ray Ray;
struct Ray { Vec3 o, d; Ray *next; };
typedef unsigned int u32, *pu32;
typedef const float cfloat;
typedef int Row[4];
enum Material { DIFFUSE, MIRROR = 4, GLASS, LAST = GLASS * 2 + 1, };
enum { MAX_DEPTH = 8 };
static u32 scale(Vec3 *v, int Vec3) { return (u32)Vec3 * sizeof(Ray) + (u32)v->x; }
static int pick(enum Material m) { return m == MIRROR ? 1 : 0; }
struct Holder { u32 u32; };
void trax_main(void)
{
    Row rows[MAX_DEPTH];
    Vec3 a = { 1, 2, 3 };
    u32 *p = 0, n = 1;
    pu32 q = &n;
    cfloat c = 1.5f;
    struct Holder h;
    h.u32 = n;
    {
        float u32 = c * 2.0f;
        a.x = u32 * u32;
        typedef int Vec3;
        Vec3 k = 3;
        n += (unsigned)k;
    }
    for (int pu32 = 0; pu32 < 3; pu32++)
        n += (u32)pu32;
    rows[0][0] = pick(GLASS);
    p = q;
    (void)scale(&a, 2);
    (void)p;
    (void)h;
}
