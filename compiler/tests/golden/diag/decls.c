/* Declarations. */
#include "trax.h"

struct Fwd;
struct Fwd g;                   //~ ERROR E1013
void nothing;                   //~ ERROR E1013
int zero[0];                    //~ ERROR E1015
int neg[-2];                    //~ ERROR E1015
int n = 4;
int var[n];                     //~ ERROR E1014
int div[1 / 0];                 //~ ERROR E1024
unsigned float uf;              //~ ERROR E1020
int float both;                 //~ ERROR E1020
static extern int se;           //~ ERROR E1020
const c;                        //~ ERROR E1020
int arr(void)[3];               //~ ERROR E1027
int noname(int) { return 0; }   //~ ERROR E1027
int vd(void, int);              //~ ERROR E1027
struct Dup { int a; float a; }; //~ ERROR E1028
struct Rec { struct Rec inner; }; //~ ERROR E1028
struct Empty { };               //~ ERROR E1028
int sz = sizeof(struct Fwd);    //~ ERROR E1026
int list[2] = { 1, 2, 3 };      //~ ERROR E1021
int nonconst = n;               //~ ERROR E1021
int scalar = { };               //~ ERROR E1021
int declared_only(void);        //~ ERROR E1027

void trax_main(void)
{
    int unsized[];              //~ ERROR E1015
    float arr2[2] = 1.0f;       //~ ERROR E1021
                                //~^ WARNING W0001
    trax_printi(declared_only());
}
