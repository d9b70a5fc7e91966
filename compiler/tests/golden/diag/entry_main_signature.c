/* Without `trax_main`, `main` is the entry, and must be `int main(void)`. */
int main(int argc) { return argc; } //~ ERROR E2003
