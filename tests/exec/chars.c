/* char, signed char, unsigned char, short and unsigned short: the integer promotions, wrapping
 * conversions, byte and halfword memory (lb/lbu/lh/lhu/sb/sh), string literals as char arrays,
 * strings walked through pointers, tables of strings, printf %s and %c, chars in structs and
 * switches, and the mixed-signedness comparisons C's promotions make. */
#include "trax.h"

struct packed { char c; short s; unsigned char u; unsigned short us; int i; };

static const char *const names[] = { "red", "green", "blue", "" };
static char message[16] = "global";
static unsigned char ramp[5] = { 0, 64, 128, 192, 255 };
static short deltas[4] = { -300, 300, -32768, 32767 };
static char grid[2][4] = { "abc", "xyz" };

static int length(const char *s)
{
    int n = 0;
    while (*s++)
        n++;
    return n;
}

static void copy(char *dst, const char *src)
{
    while ((*dst++ = *src++) != 0) {
    }
}

static int compare(const char *a, const char *b)
{
    while (*a && *a == *b) {
        a++;
        b++;
    }
    return (unsigned char)*a - (unsigned char)*b;
}

static void upper(char *s)
{
    for (; *s; s++)
        if (*s >= 'a' && *s <= 'z')
            *s = (char)(*s - 'a' + 'A');
}

static unsigned char saturate(int v) { return v < 0 ? 0 : v > 255 ? 255 : (unsigned char)v; }
static signed char half(signed char c) { return (signed char)(c / 2); }
static short widen(char c) { return c; }

static int classify(char c)
{
    switch (c) {
    case 'a': case 'e': case 'i': case 'o': case 'u':
        return 1;
    case ' ':
        return 2;
    case '\n':
        return 3;
    default:
        return 0;
    }
}

void trax_main(void)
{
    int k = trax_getid(1); /* 0 on both builds; not a constant to the compiler */
    char c = 'A' + k;
    signed char sc = -5;
    unsigned char uc = 250;
    short sh = -1234;
    unsigned short us = 65000;
    printf("values: %d %c %d %u %d %u\n", c, c, sc, uc, sh, us);
    printf("promoted: %d %d %d %d\n", c + 1, uc + 10, sc * 100, us * 2);
    uc += 10;
    sc -= 125;
    c = (char)200;
    sh = (short)70000;
    us = (unsigned short)-1;
    printf("wrapped: %u %d %d %d %u\n", uc, sc, c, sh, us);
    unsigned char inc = 255;
    inc++;
    signed char dec = -128;
    dec--;
    printf("inc/dec: %u %d\n", inc, dec);
    printf("constants: %d %d %d %d\n", '\xff', (char)'\xff', (unsigned char)'\xff', '\377' + 0);
    printf("compare: %d %d %d %d\n", (char)-1 < 0, (unsigned char)255 > 0, c < uc, (short)-1 == -1);
    printf("shifts: %d %d %u\n", (unsigned char)0x80 << 1, (signed char)-128 >> 2, (unsigned short)0x8000 >> 15);
    printf("floats: %f %f %u %d\n", (float)sc, (float)us, (unsigned char)200.75f, (signed char)-3.9f);

    char s[] = "hello, trax";
    char buf[32];
    copy(buf, s);
    upper(buf);
    printf("strings: [%s] [%s] %d %u\n", s, buf, length(s), (unsigned)sizeof s);
    printf("widths: [%8s] [%-8s] [%3c] [%-3c] [%c]\n", "abc", "de", 'x', 'y', s[k + 4]);
    printf("compare: %d %d %d\n", compare("abc", "abd") < 0, compare("same", "same"), compare("b", "a") > 0);
    for (int i = 0; i < 4; i++)
        printf("name %d: %s (%d)\n", i, names[i], length(names[i]));
    printf("global: %s %c %s %s\n", message, message[k + 1], grid[0], grid[1]);
    message[0] = 'G';
    copy(message + 6, "!!");
    printf("edited: %s %d\n", message, length(message));
    int vowels = 0, spaces = 0;
    const char *text = "a quick brown fox\n";
    for (const char *p = text; *p; p++) {
        int t = classify(*p);
        vowels += t == 1;
        spaces += t == 2;
    }
    printf("vowels %d spaces %d newline %d\n", vowels, spaces, classify(text[length(text) - 1]));

    unsigned sum = 0;
    for (int i = 0; i < 5; i++)
        sum = sum * 31u + ramp[i];
    printf("ramp: %u %u %u\n", sum, saturate(-4), saturate(1000));
    int dsum = 0;
    for (int i = 0; i < 4; i++)
        dsum += deltas[i];
    deltas[k] += 1000;
    printf("deltas: %d %d %d\n", dsum, deltas[0], half(-9));
    printf("widen: %d %d\n", widen((char)-3), widen('z'));

    struct packed p = { 'q', -2, 200, 60000, 7 };
    p.c++;
    p.s *= 1000;
    p.u += p.c;
    p.us += 6000;
    printf("packed: %c %d %u %u %d %u\n", p.c, p.s, p.u, p.us, p.i, (unsigned)sizeof(struct packed));

    unsigned char bytes[8];
    for (int i = 0; i < 8; i++)
        bytes[i] = (unsigned char)(i * 37 + k);
    unsigned h = 2166136261u;
    for (int i = 0; i < 8; i++)
        h = (h ^ bytes[i]) * 16777619u;
    printf("fnv: %u\n", h);
    short hist[4] = { 0 };
    for (int i = 0; i < 8; i++)
        hist[bytes[i] & 3]--;
    printf("hist: %d %d %d %d\n", hist[0], hist[1], hist[2], hist[3]);
}
