/* trax_printf.h: the host definition of a kernel's printf (trax.h maps printf to
 * trax_host_printf). Included by exactly one file of a host program (runtime/host/trax_host.c,
 * tests/exec/host/runtime.c), after trax.h.
 *
 * It prints what traxsim's PRINTF prints for the same call: `<Thread: 0> ` (the host runs one
 * thread), the formatted text, and a newline if the text does not end in one. traxcc has
 * checked the format, so C's vsnprintf formats it the same way. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

int trax_host_printf(const char *format, ...)
{
    char small[512];
    char *text = small;
    va_list ap;
    int n;
    va_start(ap, format);
    n = vsnprintf(small, sizeof small, format, ap);
    va_end(ap);
    if (n < 0)
        return n;
    if ((size_t)n >= sizeof small) {
        text = malloc((size_t)n + 1);
        if (!text)
            return -1;
        va_start(ap, format);
        vsnprintf(text, (size_t)n + 1, format, ap);
        va_end(ap);
    }
    fputs("<Thread: 0> ", stdout);
    fputs(text, stdout);
    if (n == 0 || text[n - 1] != '\n')
        fputc('\n', stdout);
    if (text != small)
        free(text);
    return n;
}
