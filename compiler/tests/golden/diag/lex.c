/* Lexical errors: each is reported once and parsing goes on. */
int a = 1 @ 2;          //~ ERROR E0001
int b = 08;             //~ ERROR E0004
int c = 2147483648;     //~ ERROR E0005
float d = 1e99f;        //~ ERROR E0006
float e = 1e+;          //~ ERROR E0004
int f = 'ab';           //~ ERROR E0007
int g = '\q';           //~ ERROR E0007
long h = 10LL;          //~ ERROR E2006
float i = 1.0L;         //~ ERROR E2001
int j = "open;          //~ ERROR E0003
int k = 0x;             //~ ERROR E0004
/* never closed         //~ ERROR E0002
