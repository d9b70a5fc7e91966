/* `#`: spelling of the argument as written, whitespace collapsed, quotes and backslashes
   in literals escaped, the argument not macro-expanded. */
#define STR(x) #x
#define XSTR(x) STR(x)
#define N 42
#define WRAP(x) STR(  x  +  1 )
#define PAIR(a, b) #a #b

const char *ws = STR(   a   +	b   /* comment */ *
    c   );
const char *lit = STR("q\"\\n" '\'' '"' '\\');
const char *empty = STR();
const char *blank = STR(   );
const char *raw = STR(N);
const char *expanded = XSTR(N);
const char *commas = STR((a, b) [c]);
const char *nested = WRAP(  y  *  z  );
const char *line = STR(__LINE__);
const char *glued = STR(a+b-c);
const char *two = PAIR(x, "y");
