/* Preprocessor errors and warnings. */
#include "no_such_header.h"     //~ ERROR E0103
#define NOT_A_HEADER 42
#include NOT_A_HEADER            //~ ERROR E0102
#frobnicate                     //~ ERROR E0101
#define                         //~ ERROR E0102
#define F(x) (x + 1)
#define F(x) (x + 2)            //~ WARNING W0006
#define STR(a) #b               //~ ERROR E0111
#define VAR(x) __VA_ARGS__      //~ ERROR E0111
#pragma pack(1)                 //~ WARNING W0005
#warning this kernel is old     //~ WARNING W0007
#if 1 +                         //~ ERROR E0108
#endif
#if 1 / 0                       //~ ERROR E0108
#endif
#if 1
#else
#else                           //~ ERROR E0104
#endif
#endif                          //~ ERROR E0104
int a = F(1, 2);                //~ ERROR E0105
#error stop here                //~ ERROR E0107
#line 10                        //~ ERROR E0109
int b = F(3;                    //~ ERROR E0105
#ifdef F                        //~ ERROR E0104
