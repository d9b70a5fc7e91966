/* Register pressure: more live values than registers, integer and float, so the allocator
 * must spill; the values are combined in an order that keeps all of them alive. */
#include "trax.h"

static int id(int x) { return x; }

void trax_main(void)
{
    int v[72];
    float f[40];
    int seed = id(12345);
    for (int i = 0; i < 72; i++) {
        seed = seed * 1103515245 + 12345;
        v[i] = (seed >> 8) & 0xffff;
    }
    for (int i = 0; i < 40; i++)
        f[i] = (float)v[i] * 0.001f;
    /* Scalar copies: the optimiser keeps them in registers. */
    int a0 = v[0], a1 = v[1], a2 = v[2], a3 = v[3], a4 = v[4], a5 = v[5], a6 = v[6], a7 = v[7];
    int a8 = v[8], a9 = v[9], a10 = v[10], a11 = v[11], a12 = v[12], a13 = v[13], a14 = v[14], a15 = v[15];
    int a16 = v[16], a17 = v[17], a18 = v[18], a19 = v[19], a20 = v[20], a21 = v[21], a22 = v[22], a23 = v[23];
    int a24 = v[24], a25 = v[25], a26 = v[26], a27 = v[27], a28 = v[28], a29 = v[29], a30 = v[30], a31 = v[31];
    int a32 = v[32], a33 = v[33], a34 = v[34], a35 = v[35], a36 = v[36], a37 = v[37], a38 = v[38], a39 = v[39];
    float g0 = f[0], g1 = f[1], g2 = f[2], g3 = f[3], g4 = f[4], g5 = f[5], g6 = f[6], g7 = f[7];
    float g8 = f[8], g9 = f[9], g10 = f[10], g11 = f[11], g12 = f[12], g13 = f[13], g14 = f[14], g15 = f[15];
    float g16 = f[16], g17 = f[17], g18 = f[18], g19 = f[19], g20 = f[20], g21 = f[21], g22 = f[22], g23 = f[23];
    for (int r = 0; r < 3; r++) {
        a0 += a39; a1 ^= a0; a2 += a1 * 3; a3 -= a2; a4 += a3 >> 1; a5 ^= a4; a6 += a5; a7 -= a6;
        a8 += a7; a9 ^= a8; a10 += a9; a11 -= a10; a12 += a11; a13 ^= a12; a14 += a13; a15 -= a14;
        a16 += a15; a17 ^= a16; a18 += a17; a19 -= a18; a20 += a19; a21 ^= a20; a22 += a21; a23 -= a22;
        a24 += a23; a25 ^= a24; a26 += a25; a27 -= a26; a28 += a27; a29 ^= a28; a30 += a29; a31 -= a30;
        a32 += a31; a33 ^= a32; a34 += a33; a35 -= a34; a36 += a35; a37 ^= a36; a38 += a37; a39 -= a38;
        g0 += g23 * 0.5f; g1 -= g0; g2 += g1 * g0; g3 -= g2 * 0.25f; g4 += g3; g5 -= g4; g6 += g5; g7 -= g6;
        g8 += g7; g9 -= g8 * 0.5f; g10 += g9; g11 -= g10; g12 += g11; g13 -= g12; g14 += g13; g15 -= g14;
        g16 += g15; g17 -= g16; g18 += g17 * 0.125f; g19 -= g18; g20 += g19; g21 -= g20; g22 += g21; g23 -= g22;
    }
    trax_printi(a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9);
    trax_printi(a10 ^ a11 ^ a12 ^ a13 ^ a14 ^ a15 ^ a16 ^ a17 ^ a18 ^ a19);
    trax_printi(a20 - a21 + a22 - a23 + a24 - a25 + a26 - a27 + a28 - a29);
    trax_printi(a30 + a31 * 2 + a32 * 3 + a33 * 4 + a34 * 5 + a35 * 6 + a36 * 7 + a37 * 8 + a38 * 9 + a39);
    trax_printf(g0 + g1 + g2 + g3 + g4 + g5 + g6 + g7);
    trax_printf(g8 * g9 + g10 * g11 + g12 * g13 + g14 * g15);
    trax_printf(g16 - g17 + g18 - g19 + g20 - g21 + g22 - g23);
    int total = 0;
    for (int i = 0; i < 72; i++)
        total += v[i] * (i + 1);
    trax_printi(total);
}
