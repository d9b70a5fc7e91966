/* bvh.c: ray casting through the BVH (Program 4 of the TRaX course). Non-recursive traversal
 * with a fixed stack in local memory: the nearer child first, subtrees skipped when their entry
 * distance is past the closest hit, shadow rays stopping at the first hit (bvh.h). Shading as
 * triangles.c: colour = Kd (0.2 + 0.8 max(0, n.l) visible). This is the kernel for real scenes
 * (the bunny, sponza), which the triangle loop cannot render in reasonable simulated time. */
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
        struct vec3 c = background();
        if (h.tri >= 0) {
            struct vec3 n = face_forward(tri_normal(h.tri), r.dir);
            float shade = 0.2f + 0.8f * lambert(&s, r, h, n);
            c = v3_scale(material_kd(tri_material(h.tri)), shade);
        }
        write_pixel(fb, pix, v3_clamp01(c));
        id_buffer_write(cam, x, y, inv_w, inv_h, pix, h);
    }
}
