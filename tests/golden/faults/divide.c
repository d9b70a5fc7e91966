/* An integer division by zero two helpers deep, at one pixel: pixel 5 of the first row. The
 * report names the helpers, this file's line and the work item (pixel) the thread took. */
#include "trax.h"

static int spread(int a, int b)
{
    return 1000 / (a - b);
}

static int shade(int x, int y)
{
    return spread(x, 5) + y;
}

void trax_main(void)
{
    int xres = GetXRes(), yres = GetYRes(), fb = GetFrameBuffer();
    for (int pix = atomicinc(0); pix < xres * yres; pix = atomicinc(0)) {
        int v = shade(pix % xres, pix / xres);
        storef((float)v / 1000.0f, fb + 3 * pix, 0);
    }
}
