/* `##`: pasted tokens, placemarkers (empty arguments), rescanning. */
#define CAT(a, b) a ## b
#define XCAT(a, b) CAT(a, b)
#define CAT3(a, b, c) a ## b ## c
#define OBJ var ## _1
#define N 42
#define foo_1 100
#define ARROW(p, m) p CAT(-, >) m
#define SHL_EQ(x) x CAT(<<, =) 1

int CAT(fo, o) = CAT(1, 2);
int OBJ = CAT(0x, 1F);
int CAT(, left) = CAT(3, );
int CAT3(a, , c) = CAT3(, , 7) CAT(, );
int xs = CAT(N, 1) + XCAT(N, 1);
int rescanned = CAT(foo_, 1);
int multi = CAT(1 + x, y + 3);
int chain = CAT3(1, 2, 3) + CAT3(., 5, f) + CAT(1e+, 5);
void f(struct s *p) { ARROW(p, x) = 1; SHL_EQ(y); }
int self = CAT(CA, T)(1, 2);
