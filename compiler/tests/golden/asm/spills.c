//@ opt: 2
/* More live values than registers across a loop: regalloc2 spills to the frame (lw/sw off
 * $sp), and the frame is laid out below the saved registers. */
#include "trax.h"

void trax_main(void)
{
    int b = loadi(0, 8);
    float v[40];
    for (int i = 0; i < 40; i++)
        v[i] = loadf(b, i);
    float a0 = v[0], a1 = v[1], a2 = v[2], a3 = v[3], a4 = v[4], a5 = v[5], a6 = v[6], a7 = v[7], a8 = v[8], a9 = v[9];
    float b0 = v[10], b1 = v[11], b2 = v[12], b3 = v[13], b4 = v[14], b5 = v[15], b6 = v[16], b7 = v[17], b8 = v[18], b9 = v[19];
    float c0 = v[20], c1 = v[21], c2 = v[22], c3 = v[23], c4 = v[24], c5 = v[25], c6 = v[26], c7 = v[27], c8 = v[28], c9 = v[29];
    float d0 = v[30], d1 = v[31], d2 = v[32], d3 = v[33], d4 = v[34], d5 = v[35], d6 = v[36], d7 = v[37], d8 = v[38], d9 = v[39];
    for (int r = 0; r < 4; r++) {
        a0 += d9; a1 += a0; a2 += a1; a3 += a2; a4 += a3; a5 += a4; a6 += a5; a7 += a6; a8 += a7; a9 += a8;
        b0 += a9; b1 += b0; b2 += b1; b3 += b2; b4 += b3; b5 += b4; b6 += b5; b7 += b6; b8 += b7; b9 += b8;
        c0 += b9; c1 += c0; c2 += c1; c3 += c2; c4 += c3; c5 += c4; c6 += c5; c7 += c6; c8 += c7; c9 += c8;
        d0 += c9; d1 += d0; d2 += d1; d3 += d2; d4 += d3; d5 += d4; d6 += d5; d7 += d6; d8 += d7; d9 += d8;
    }
    trax_printf(a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9);
    trax_printf(b0 + b1 + b2 + b3 + b4 + b5 + b6 + b7 + b8 + b9);
    trax_printf(c0 + c1 + c2 + c3 + c4 + c5 + c6 + c7 + c8 + c9);
    trax_printf(d0 + d1 + d2 + d3 + d4 + d5 + d6 + d7 + d8 + d9);
}
