/* Misused `#`, `##` and `__VA_ARGS__`, bad pastes and variadic argument counts. */
#define STR(a) #b                       //~ ERROR E0111
#define LEFT ## x                       //~ ERROR E0111
#define RIGHT(x) x ##                   //~ ERROR E0111
#define NOTVA(x) __VA_ARGS__            //~ ERROR E0111
#define VAPARAM(__VA_ARGS__) 1          //~ ERROR E0102
#define NOTLAST(..., x) 1               //~ ERROR E0102
#define CAT(a, b) a ## b                //~ ERROR E0112
#define GLUE(a, b) a ## b               //~ ERROR E0112
#define LOGF(fmt, ...) printf(fmt, __VA_ARGS__)
#define LOG(...) printf(__VA_ARGS__)

int plus = CAT(+, -);
int strs = GLUE("a", "b");
void f(void)
{
    LOGF("no arguments\n");             //~ ERROR E0105
    LOG();
}
