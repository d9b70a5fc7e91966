/* box_rays.c: traces the box ray buffer of traxsim::reference::hardcases::box_image
 * (docs/ACCURACY.md part 2): word END (header word 14) = n; ray i at END + 1 + 14i (box min,
 * box max, origin, direction, tmin, tmax); result i at END + 1 + 14n + 3i: 1 for a hit and 0
 * for a miss, then the interval [t0, t1]. The test is box.h's (robust, or TRAX_BOX_NAIVE),
 * with its once-per-ray check and the reciprocal direction of fmath.h, as in the BVH. */
#include "trax.h"
#include "box.h"

void trax_main(void)
{
    int end = loadi(0, TRAX_END_MEMORY);
    int n = loadi(end, 0);
    int rays = end + 1, results = end + 1 + 14 * n;
    for (int i = atomicinc(0); i < n; i = atomicinc(0)) {
        int a = rays + 14 * i;
        struct ray r;
        r.org = v3_load(a + 6);
        r.dir = v3_load(a + 9);
        float tmin = loadf(a, 12), tmax = loadf(a, 13);
        struct box_span s;
        s.hit = false;
        s.t0 = tmin;
        s.t1 = tmax;
        if (box_accepts_ray(r, tmin, tmax))
            s = box_interval(r, ray_inv_dir(r), a, tmin, tmax);
        storei(s.hit ? 1 : 0, results + 3 * i, 0);
        storef(s.t0, results + 3 * i, 1);
        storef(s.t1, results + 3 * i, 2);
    }
}
