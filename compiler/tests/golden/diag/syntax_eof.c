/* The file ends inside a function. */
void trax_main(void)
{
    int x = 1;                  //~ ERROR E0202
