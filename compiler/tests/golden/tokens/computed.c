/* Computed #include (C99 6.10.2p4) and #if arithmetic in intmax_t/uintmax_t (C99 6.10.1p4). */
#define HEADER "inc.h"
#include HEADER
#define QUOTE(x) #x
#include QUOTE(inc.h)
int from_header = FROM_HEADER;
#if 0u - 1 > 0
int unsigned_wraps = 1;
#endif
#if -1 < 0u
int never;
#else
int signed_converts = 2;
#endif
#if 0 && 1 / 0
int never2;
#elif 1 || 1 % 0
int not_evaluated = 3;
#endif
#if 0xFFFFFFFFFFFFFFFF == -1 && (0xFFFFFFFFFFFFFFFF >> 63) == 1 && (-1 >> 63) == -1
int sixty_four_bits = 4;
#endif
#if (1 ? -1 : 0u) > 0 && 18446744073709551615 > 0 && -1 / 2u > 0
int usual_conversions = 5;
#endif
#if 9223372036854775807 + 1 < 0 && 9223372036854775807u + 1 > 0
int signed_wraps = 6;
#endif
