/* Statements, including the dangling else and case labels deep inside a switch body. */
int g(int n)
{
    int s = 0;
    if (n > 0)
        if (n > 10)
            s = 1;
        else
            s = 2;
    while (n--) { if (n == 3) continue; s += n; }
    do s++; while (s < 100);
    for (int i = 0, j = 1; i < n; i++, j *= 2) ;
    for (;;) break;
    switch (n) {
    case 1: { s = 5; break; }
    case 2 + 1: s = 6;
    default: if (s) { case 9: s = 7; }
    }
    { ; }
    return s;
}
void trax_main(void) { g(1); }
