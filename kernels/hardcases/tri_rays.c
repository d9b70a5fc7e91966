/* tri_rays.c: traces the ray buffer of a triangle hard case (traxsim::reference::hardcases,
 * TriCase::image; docs/ACCURACY.md part 2): word END (header word 14) = n; ray i at
 * END + 1 + 8i (origin, direction, tmin, tmax); result i at END + 1 + 8n + 2i: the closest hit's
 * triangle record address (-1 for none), then its t.
 *
 * By default every triangle is tested in record order with the runtime's closest-hit loop
 * (tri_closest) and the closest-hit test the build's switches select (triangle.h), so the
 * answers can be compared bit for bit with traxsim::reference::variants::closest_first.
 *   HARDCASE_SHADOW_TEST   the same loop with the shadow-ray test
 *   HARDCASE_BVH           through the BVH (bvh_closest: box tests and traversal as the kernels
 *                          use them), for counting leaks on closed meshes */
#include "trax.h"
#include "scene.h"

void trax_main(void)
{
    int end = loadi(0, TRAX_END_MEMORY);
    int n = loadi(end, 0);
    int rays = end + 1, results = end + 1 + 8 * n;
    struct scene s = scene_load(true);
    for (int i = atomicinc(0); i < n; i = atomicinc(0)) {
        int a = rays + 8 * i;
        struct ray r;
        r.org = v3_load(a);
        r.dir = v3_load(a + 3);
        float tmin = loadf(a, 6);
        struct hit h;
        h.t = loadf(a, 7);
        h.tri = -1;
#if defined(HARDCASE_BVH)
        bvh_closest(r, s.bvh, tmin, &h);
#else
        struct ray_frame f = ray_frame_make(r);
#if defined(HARDCASE_SHADOW_TEST)
        tri_closest_with(r, &f, s.tris, s.ntris, tmin, &h, TRAX_TRI_SHADOW);
#else
        tri_closest(r, &f, s.tris, s.ntris, tmin, &h);
#endif
#endif
        storei(h.tri, results + 2 * i, 0);
        storef(h.t, results + 2 * i, 1);
    }
}
