/* A kernel without `trax_main` (reported without a source location). */
int helper(void) { return 1; }
