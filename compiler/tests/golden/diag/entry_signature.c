/* `trax_main` must be `void trax_main(void)`. */
int trax_main(int x) { return x; } //~ ERROR E2003
