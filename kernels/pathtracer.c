/* pathtracer.c: a small Kajiya-style path tracer for incoherent secondary rays.
 *
 * For each of --num-samples samples per pixel (header word 17): a ray through a random point of
 * the pixel; at each of up to --ray-depth vertices (header word 16): add the direct light of the
 * point light (Lambertian, shadow ray through the BVH), then continue in a cosine-weighted
 * random direction with the throughput multiplied by the surface's Kd. A ray that leaves the
 * scene adds the background times its throughput. Radiance is averaged over the samples and
 * clamped to [0, 1]. The estimator, per sample:
 *     L = sum_k T_k Kd_k max(0, n_k.l_k) V_k  +  T_m background     (T_0 = 1, T_k+1 = T_k Kd_k)
 * Random numbers come from rng.h, seeded by pixel and sample, so the image does not depend on
 * the chip's shape and a host build gives the same pixels. With TRAX_USE_RAND they come from
 * trax_rand (the RAND instruction: one stream per thread), as simtrax's sample path tracer did;
 * the image then depends on which thread rendered which pixel. */
#include "trax.h"
#include "scene.h"
#include "rng.h"

#ifdef TRAX_USE_RAND
#define NEXT_RANDOM(g) trax_rand()
#else
#define NEXT_RANDOM(g) rng_next(g)
#endif

/* A cosine-weighted direction around the unit normal n: a uniform point of the unit disk
 * (by rejection), lifted onto the hemisphere. */
static struct vec3 cosine_direction(struct vec3 n, struct rng *g)
{
    float x, y, d;
    do {
        x = 2.0f * NEXT_RANDOM(g) - 1.0f;
        y = 2.0f * NEXT_RANDOM(g) - 1.0f;
        d = x * x + y * y;
    } while (d >= 1.0f);
    float z = trax_sqrt(1.0f - d);
    /* an orthonormal basis (t, b, n) */
    struct vec3 a = fabsf(n.x) > 0.5f ? v3(0.0f, 1.0f, 0.0f) : v3(1.0f, 0.0f, 0.0f);
    struct vec3 t = v3_normalize(v3_cross(a, n));
    struct vec3 b = v3_cross(n, t);
    return v3_normalize(v3_add(v3_add(v3_scale(t, x), v3_scale(b, y)), v3_scale(n, z)));
}

void trax_main(void)
{
    int xres = GetXRes(), yres = GetYRes(), fb = GetFrameBuffer();
    float inv_w = GetInvXRes(), inv_h = GetInvYRes();
    int samples = GetNumSamples(), depth = GetRayDepth();
    struct camera cam = camera_load(GetCamera());
    struct scene s = scene_load(true);
    struct vec3 sky = background();
    float inv_samples = trax_rcp((float)samples);
    for (int pix = atomicinc(0); pix < xres * yres; pix = atomicinc(0)) {
        int x = pix % xres, y = pix / xres;
#ifdef TRAX_ID_BUFFER
        /* the id buffer holds the hit of the pixel-centre ray, as the reference's */
        id_buffer_write(cam, x, y, inv_w, inv_h, pix, scene_closest(&s, camera_ray(cam, x, y, inv_w, inv_h)));
#endif
        struct vec3 sum = v3(0.0f, 0.0f, 0.0f);
        for (int k = 0; k < samples; k++) {
            struct rng g = rng_seed(pix, k);
            float jx = NEXT_RANDOM(&g), jy = NEXT_RANDOM(&g);
            struct ray r = camera_ray_jittered(cam, x, y, jx, jy, inv_w, inv_h);
            struct vec3 throughput = v3(1.0f, 1.0f, 1.0f);
            struct vec3 radiance = v3(0.0f, 0.0f, 0.0f);
            for (int bounce = 0; bounce < depth; bounce++) {
                /* bounces leave a surface: the test that cannot find it again (scene.h) */
                struct hit h = bounce == 0 ? scene_closest(&s, r) : scene_closest_from_surface(&s, r);
                if (h.tri < 0) {
                    radiance = v3_add(radiance, v3_mul(throughput, sky));
                    break;
                }
                struct vec3 n = face_forward(tri_normal(h.tri), r.dir);
                struct vec3 kd = material_kd(tri_material(h.tri));
                radiance = v3_add(radiance, v3_scale(v3_mul(throughput, kd), lambert(&s, r, h, n)));
                throughput = v3_mul(throughput, kd);
                r.org = spawn_origin(r, h, n);
                r.dir = cosine_direction(n, &g);
            }
            sum = v3_add(sum, radiance);
        }
        write_pixel(fb, pix, v3_clamp01(v3_scale(sum, inv_samples)));
    }
}
