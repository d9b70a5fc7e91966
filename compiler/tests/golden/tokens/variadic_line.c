/* Variadic macros, `__VA_ARGS__`, `__LINE__` and `__FILE__`. */
#define LOG(...) printf(__VA_ARGS__)
#define LOGF(fmt, ...) printf(fmt, __VA_ARGS__)
#define STRV(...) #__VA_ARGS__
#define COMMA(fmt, ...) printf(fmt , ## __VA_ARGS__)
#define HERE __LINE__
#define AT(x) x + HERE
#define WHERE printf(__FILE__ ":%d\n", __LINE__)

void f(void)
{
    LOG("one\n");
    LOG("%d %d\n", 1, (2, 3));
    LOG();
    LOGF("%d\n", 1, 2);
    LOGF("empty rest\n", );
    STRV(a,  b ,c);
    STRV();
    COMMA("x", );
    __LINE__;
    HERE;
    AT(__LINE__);
    AT(
        1
    );
    WHERE;
    printf(__FILE__);
}
#if defined(__LINE__) && defined __FILE__ && __LINE__ == 29
int builtins_are_defined = __LINE__;
#endif
#ifdef __FILE__
int ifdef_file;
#endif
