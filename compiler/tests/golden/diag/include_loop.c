/* A header that includes itself without a guard. */
#include "include_loop.c"       //~ ERROR E0106
