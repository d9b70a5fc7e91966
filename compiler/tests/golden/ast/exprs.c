/* Precedence and associativity of every operator level; casts, sizeof, ?:, comma. */
struct p { int x; int a[2]; };
int f(int a, int b, struct p *q, struct p r)
{
    a = b = a + b * 2 - (a << 1) % 3;
    a += b -= 1;
    a = a < b == b > a != (a <= b) >= 1;
    a = a & b ^ a | b && a || !b;
    a = a ? b : a ? 1 : 2;
    a = -a + +b - ~a * (int)(float)b;
    a = sizeof a + sizeof(struct p) + sizeof(int *[3]);
    a = q->x + q->a[1] + r.a[0] + (&r)->x + *&a;
    a = (a++, --b, a--, ++b);
    return a;
}
void trax_main(void) { }
