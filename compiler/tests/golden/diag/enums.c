/* enum errors: values out of range, non-constant values, duplicates, undefined and
   redefined enums, tags of the wrong kind, empty enums. */
#include "trax.h"

enum Big { BIG = 2147483647, BIGGER };      //~ ERROR E1030
enum Huge { HUGE = 0x80000000 };            //~ ERROR E1030
enum Neg { LOW = -2147483647 - 1, OK };
int var = 3;
enum Var { FROM_VAR = var };                //~ ERROR E1014
enum Div { DIVZ = 1 / 0 };                  //~ ERROR E1024
enum Dup { A, B, A };                       //~ ERROR E1002
int B;                                      //~ ERROR E1002
enum Dup { C };                             //~ ERROR E1002
enum Missing m;                             //~ ERROR E1031
struct S { int x; };
enum S { SE };                              //~ ERROR E1002
enum Dup *pd;
struct Dup sd;                              //~ ERROR E1002
enum Empty { };                             //~ ERROR E1031
enum Fl { FL = 1.5f };                      //~ ERROR E1014

void trax_main(void)
{
    int x = OK;
    switch (x) {
    case A: break;
    case OK: break;
    case 0: break;                          //~ ERROR E1017
    }
    trax_printi(x + (int)sizeof(pd));
}
