/* Designations in initialisers; compound literals next to casts and parentheses. */
struct v3 { float x, y, z; };
struct ray { struct v3 org, dir; };
int a[4] = { [2] = 5, [0] = 1, 2 };
struct ray r = { .org.x = 1.0f, .dir = { .z = 2.0f }, .org.y = 3.0f };
typedef struct v3 Vec3;
float f(float a)
{
    Vec3 v = (Vec3){ .x = a, 2.0f };
    return ((struct v3){ 1, 2, 3 }).y + (float)(int)a + (a) + (int[2]){ [1] = 4 }[1] + v.y;
}
