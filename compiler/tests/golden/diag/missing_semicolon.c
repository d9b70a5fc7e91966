/* A statement or declaration that ends without `;`: the error points where the `;` goes, as
 * gcc's "expected ';' before 'for'", and the parse goes on as if it were there (no follow-on
 * errors). */
void trax_main(void)
{
    int n = 4                   //~ ERROR E0201
    for (int i = 0; i < n; i++) {
        n = n - 1               //~ ERROR E0201
    }
    int y = n * 2               //~ ERROR E0201
    if (y > 3)
        y = 1;
    n = y                       //~ ERROR E0201
}
int g(void) { return 1 }        //~ ERROR E0201
