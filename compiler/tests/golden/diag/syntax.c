/* Several syntax errors in one run: recovery at `;` and `}`. */
void f(void)
{
    int x = ;                   //~ ERROR E0201
    x = 1 + / 2;                //~ ERROR E0201
    if (x > ) x = 2;            //~ ERROR E0201
    x = 3                       //~ ERROR E0201
}
int g(void) { return 1 }        //~ ERROR E0201
struct S { int a b; };          //~ ERROR E0201
int h(void) { int y = 2; return y; }
