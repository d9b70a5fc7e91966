/* Parenthesised declarators (function pointers, pointers to arrays) are not in the grammar. */
int (*fp)(int);                 //~ ERROR E0201
