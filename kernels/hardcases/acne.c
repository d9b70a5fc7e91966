/* acne.c: the shadow-ray trials of traxsim::reference::hardcases::acne::image (docs/ACCURACY.md
 * part 2): word END (header word 14) = n; trial i at END + 1 + 9i (camera origin, camera
 * direction, light). For each, the camera ray's closest hit on the scene (one surface, perhaps
 * with a coplanar twin), its normal facing the camera, the shadow ray exactly as lambert()
 * starts it (spawn_origin, shade.h; shadow_ray_to, scene.h) and scene_occluded with the shadow
 * test. Result i at END + 1 + 9n + i: 1 if the shadow ray is blocked (by the surface itself:
 * acne), 0 if it reaches the light, 3 if the camera ray missed; the shadow ray's origin and
 * t_max at END + 1 + 10n + 4i. Every triangle is tested (no BVH), as the host does. */
#include "trax.h"
#include "scene.h"

void trax_main(void)
{
    int end = loadi(0, TRAX_END_MEMORY);
    int n = loadi(end, 0);
    int trials = end + 1, results = end + 1 + 9 * n, spawns = end + 1 + 10 * n;
    struct scene s = scene_load(false);
    for (int i = atomicinc(0); i < n; i = atomicinc(0)) {
        int a = trials + 9 * i;
        struct ray r;
        r.org = v3_load(a);
        r.dir = v3_load(a + 3);
        struct vec3 light = v3_load(a + 6);
        struct hit h = scene_closest(&s, r);
        if (h.tri < 0) {
            storei(3, results, i);
            continue;
        }
        struct vec3 nrm = face_forward(tri_normal(h.tri), r.dir);
        struct shadow_ray sr = shadow_ray_to(spawn_origin(r, h, nrm), light);
        storei(scene_occluded(&s, sr.r, sr.dist) ? 1 : 0, results, i);
        storef(sr.r.org.x, spawns + 4 * i, 0);
        storef(sr.r.org.y, spawns + 4 * i, 1);
        storef(sr.r.org.z, spawns + 4 * i, 2);
        storef(sr.dist, spawns + 4 * i, 3);
    }
}
