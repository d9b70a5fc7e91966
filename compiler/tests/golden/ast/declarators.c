/* Parenthesised and abstract declarators, bit-field widths (parsed, refused by sema only in
   diag goldens), unions. */
typedef float shade_fn(float);
float (*rows)[4];
int (*ops[3])(int, int);
float (*nth(float (*m)[4], int i))[4];
union U { int i; float f; };
void apply(float (*)(float), int (*)[3]);
unsigned s = sizeof(int (*)[3]);
int *p = (int *)0;
