/* box.c: the scene's bounding box (BVH node 0), unshaded, to check the ray-box slab test.
 * Each pixel shows which face its ray meets first: x faces red, y green, z blue, darker for the
 * faces on the negative side; a ray that starts inside the box shows the face it leaves by, at
 * half brightness. Rays that miss get the background colour. With TRAX_BOX_NAIVE the test is the
 * naive slab test (box.h), which the robust one must agree with except where it breaks. */
#include "trax.h"
#include "box.h"
#include "shade.h"

void trax_main(void)
{
    int xres = GetXRes(), yres = GetYRes(), fb = GetFrameBuffer(), node = GetBVH();
    float inv_w = GetInvXRes(), inv_h = GetInvYRes();
    struct camera cam = camera_load(GetCamera());
    struct vec3 lo = v3_load(node), hi = v3_load(node + 3);
    for (int pix = atomicinc(0); pix < xres * yres; pix = atomicinc(0)) {
        struct ray r = camera_ray(cam, pix % xres, pix / xres, inv_w, inv_h);
        struct vec3 inv = ray_inv_dir(r);
        struct vec3 c = background();
        /* the whole line through the box (tmin = -inf), so an entry behind the eye shows */
        struct box_span span = box_interval(r, inv, node, -NO_HIT, NO_HIT);
        if (box_accepts_ray(r, 0.0f, NO_HIT) && span.hit && span.t1 >= 0.0f) {
            bool inside = span.t0 < 0.0f;
            /* the face is the plane the ray crosses at the distance that decided the hit */
            float t0x = (lo.x - r.org.x) * inv.x, t1x = (hi.x - r.org.x) * inv.x;
            float t0y = (lo.y - r.org.y) * inv.y, t1y = (hi.y - r.org.y) * inv.y;
            float t0z = (lo.z - r.org.z) * inv.z, t1z = (hi.z - r.org.z) * inv.z;
            float nx = min(t0x, t1x), ny = min(t0y, t1y), nz = min(t0z, t1z);
            float fx = max(t0x, t1x), fy = max(t0y, t1y), fz = max(t0z, t1z);
            float k = inside ? 0.5f : 1.0f;
            float s;
            if (!inside) {
                if (nx >= ny && nx >= nz) {
                    s = r.dir.x > 0.0f ? 0.5f : 1.0f;
                    c = v3(k * s, 0.0f, 0.0f);
                } else if (ny >= nz) {
                    s = r.dir.y > 0.0f ? 0.5f : 1.0f;
                    c = v3(0.0f, k * s, 0.0f);
                } else {
                    s = r.dir.z > 0.0f ? 0.5f : 1.0f;
                    c = v3(0.0f, 0.0f, k * s);
                }
            } else {
                if (fx <= fy && fx <= fz) {
                    s = r.dir.x > 0.0f ? 1.0f : 0.5f;
                    c = v3(k * s, 0.0f, 0.0f);
                } else if (fy <= fz) {
                    s = r.dir.y > 0.0f ? 1.0f : 0.5f;
                    c = v3(0.0f, k * s, 0.0f);
                } else {
                    s = r.dir.z > 0.0f ? 1.0f : 0.5f;
                    c = v3(0.0f, 0.0f, k * s);
                }
            }
        }
        write_pixel(fb, pix, c);
    }
}
