/* gradient.c: the smallest useful kernel. Every thread takes pixels from a shared counter
 * (global register 0) and writes a red/green gradient into the framebuffer. */
#include "trax.h"

void trax_main(void)
{
    int xres = GetXRes();
    int yres = GetYRes();
    int fb = GetFrameBuffer();
    float inv_x = GetInvXRes();
    float inv_y = GetInvYRes();

    for (int pix = atomicinc(0); pix < xres * yres; pix = atomicinc(0)) {
        int x = pix % xres;
        int y = pix / xres;
        int addr = fb + 3 * pix;
        storef((float)x * inv_x, addr, 0);
        storef((float)y * inv_y, addr, 1);
        storef(0.25f, addr, 2);
    }
}
