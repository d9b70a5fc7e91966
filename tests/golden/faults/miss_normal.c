/* A kernel with a classic bug: the normal of the hit triangle is taken before checking that
 * the ray hit anything. A miss has h.tri = -1, and the helper reads the triangle's vertices
 * from below address 0. traxsim names the faulting instruction inside the inlined helpers and
 * the chain of calls down to this file's line, and the pixel the thread was shading. */
#include "trax.h"
#include "scene.h"

void trax_main(void)
{
    int xres = GetXRes(), yres = GetYRes(), fb = GetFrameBuffer();
    float inv_w = GetInvXRes(), inv_h = GetInvYRes();
    struct camera cam = camera_load(GetCamera());
    struct scene s = scene_load(true);
    for (int pix = atomicinc(0); pix < xres * yres; pix = atomicinc(0)) {
        int x = pix % xres, y = pix / xres;
        struct ray r = camera_ray(cam, x, y, inv_w, inv_h);
        struct hit h = scene_closest(&s, r);
        struct vec3 n = face_forward(tri_normal(h.tri), r.dir);
        write_pixel(fb, pix, v3_clamp01(v3_scale(n, 0.5f)));
    }
}
