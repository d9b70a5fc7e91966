/* triangles.c: the Cornell scene by looping over every triangle (Program 3 of the TRaX course).
 * Each pixel's primary ray is tested against every triangle; the closest hit is shaded with
 * Lambertian reflection of the point light, with a shadow ray that also loops over every
 * triangle, and an ambient term: colour = Kd (0.2 + 0.8 max(0, n.l) visible). */
#include "trax.h"
#include "scene.h"

void trax_main(void)
{
    int xres = GetXRes(), yres = GetYRes(), fb = GetFrameBuffer();
    float inv_w = GetInvXRes(), inv_h = GetInvYRes();
    struct camera cam = camera_load(GetCamera());
    struct scene s = scene_load(false);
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
