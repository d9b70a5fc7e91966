/* printf: the format is a string literal checked against the arguments at compile time. */
#include "trax.h"

struct V { float x; };

void trax_main(void)
{
    int i = 1;
    float f = 2.0f;
    unsigned u = 3u;
    struct V v = { 1.0f };
    int *p = &i;
    printf("ok %d %u %f %c %x %%\n", i, u, f, 'a', u);
    printf("%d\n", f);                   //~ ERROR E1034
    printf("%f\n", i);                   //~ ERROR E1034
    printf("%u\n", p);                   //~ ERROR E1034
    printf("%f\n", v);                   //~ ERROR E1034
    printf("%d %d\n", i);                //~ ERROR E1033
    printf("%d\n", i, u);                //~ ERROR E1033
    printf();                            //~ ERROR E1033
    printf("%s\n", i);                   //~ ERROR E1034
    printf("%ld\n", i);                  //~ ERROR E1034
    printf("%d\n", 5L);                  //~ ERROR E1034
    printf("%lld\n", i);                 //~ ERROR E1032
    printf("%hd\n", i);                  //~ ERROR E1032
    printf("%.2s\n", "abc");             //~ ERROR E1032
    printf("%.3d\n", i);                 //~ ERROR E1032
    printf("%e\n", f);                   //~ ERROR E1032
    printf("%*d\n", i, i);               //~ ERROR E1032
    printf("50%");                       //~ ERROR E1032
    printf("bad \q escape");             //~ ERROR E1032
    printf(i);                           //~ ERROR E1032
    int n = printf("x");                 //~ ERROR E1003
    trax_printi("n");                    //~ ERROR E1003
    int q = printf;                      //~ ERROR E1001
    trax_printi(q);
    trax_printi(n);
}
