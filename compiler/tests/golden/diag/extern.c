/* extern objects: one object, however many declarations; it must be defined somewhere. */
#include "trax.h"

extern int ok;
int ok = 3;
extern int ok;
extern float conflict;
int conflict;                   //~ ERROR E1002
extern int missing;             //~ ERROR E1038
extern int unused;
extern int init_extern = 1;     //~ ERROR E1021
static int st;
int st;                         //~ ERROR E1002

void trax_main(void)
{
    extern int later;
    extern float ok;            //~ ERROR E1002
    trax_printi(ok + missing + later + st);
}

int later = 4;
