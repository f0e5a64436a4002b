/*
 * Figure 1's inoise panel, rendered the way a renderer calls a shadeop: for each pixel, the
 * texture points its four corners' rays hit on a ground plane, the footprint they span, and
 * one call for the mean of 8-octave fBm over it. Written as an 8-bit PGM; with --values, the
 * panel's doubles too, which are the Rust example's (`figure1 --dump-inoise`) bit for bit:
 * the same camera, computed with the same IEEE operations in the same order (compile with
 * -ffp-contract=off, so that no multiply-add is fused), the same footprints, the same field.
 *
 *   cc -std=c99 -O2 -ffp-contract=off -I crates/inoise-c/include crates/inoise-c/examples/figure1.c \
 *      target/release/libinoise.a -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc -o figure1
 *   ./figure1 [--width 320] [--height 200] [--yaw 0] [--probes 6] [--out figure1.pgm] [--values FILE]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "inoise.h"

/* Lattice cells per world unit at the base octave, eye height, and the far field's distance. */
#define TEXTURE_SCALE 4.0
#define EYE_HEIGHT 1.0
#define FAR 1e6
#define PI 3.14159265358979323846

typedef struct vec3 {
    double x, y, z;
} vec3;

static vec3 v3(double x, double y, double z) {
    vec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static vec3 add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec3 scale(double s, vec3 v) { return v3(s * v.x, s * v.y, s * v.z); }
static vec3 cross(vec3 a, vec3 b) {
    return v3(a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y);
}
/* v times the reciprocal of its length, as glam's normalize. */
static vec3 normalize(vec3 v) {
    double length = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return scale(1.0 / length, v);
}

typedef struct scene {
    int width, height;
    vec3 eye, forward, right, up;
    double tan_half_fov;
} scene;

/* The camera of examples/figure1/render.rs, turned by yaw degrees about the vertical. */
static scene make_scene(int width, int height, double yaw_degrees) {
    /* Read through a volatile, so that the compiler calls the C library's tan and atan as the
       Rust example does rather than folding them at compile time. */
    volatile double thirty = 30.0;
    const double rads_per_degree = PI / 180.0;
    scene s;
    double horizon_ndc = 1.0 - 2.0 * 0.2, pitch, yaw;
    s.width = width;
    s.height = height;
    s.tan_half_fov = tan(thirty * rads_per_degree);
    pitch = atan(horizon_ndc * s.tan_half_fov);
    yaw = yaw_degrees * rads_per_degree;
    s.forward = v3(sin(yaw) * cos(pitch), -sin(pitch), cos(yaw) * cos(pitch));
    s.right = v3(cos(yaw), 0.0, -sin(yaw));
    s.up = cross(s.forward, s.right);
    s.eye = v3(0.0, EYE_HEIGHT, 0.0);
    return s;
}

/* Texture coordinates where the ray through image point (px, py) meets the plane; 0 if it
   misses it or meets it beyond FAR. */
static int hit(const scene *s, double px, double py, double uv[2]) {
    double aspect = (double)s->width / (double)s->height;
    double nx = (2.0 * px / (double)s->width - 1.0) * s->tan_half_fov * aspect;
    double ny = (1.0 - 2.0 * py / (double)s->height) * s->tan_half_fov;
    vec3 dir = normalize(add(add(s->forward, scale(nx, s->right)), scale(ny, s->up)));
    double t;
    vec3 p;
    if (dir.y >= 0.0) return 0;
    t = -s->eye.y / dir.y;
    if (t > FAR) return 0;
    p = add(s->eye, scale(t, dir));
    uv[0] = p.x * TEXTURE_SCALE;
    uv[1] = p.z * TEXTURE_SCALE;
    return 1;
}

/* Where a corner above the horizon is taken to land: ahead, along the heading, at FAR. */
static void far_point(const scene *s, double cx, double uv[2]) {
    double aspect = (double)s->width / (double)s->height;
    double nx = (2.0 * cx / (double)s->width - 1.0) * s->tan_half_fov * aspect;
    double heading = hypot(s->forward.x, s->forward.z);
    double fx = s->forward.x / heading, fz = s->forward.z / heading;
    double x = nx * s->right.x + fx, z = nx * s->right.z + fz;
    uv[0] = x * FAR * TEXTURE_SCALE;
    uv[1] = z * FAR * TEXTURE_SCALE;
}

static unsigned char gray(double v) {
    double g = 0.5 + 0.9 * v;
    if (!(g > 0.0)) g = 0.0;
    if (g > 1.0) g = 1.0;
    return (unsigned char)round(g * 255.0);
}

static int usage(const char *why) {
    fprintf(stderr, "figure1: %s\nusage: figure1 [--width W] [--height H] [--yaw DEGREES] [--probes 1..64] "
                    "[--out PGM] [--values FILE]\n", why);
    return 2;
}

int main(int argc, char **argv) {
    int width = 320, height = 200, x, y, i;
    unsigned probes = 6;
    double yaw = 0.0;
    const char *out_path = "figure1.pgm", *values_path = NULL;
    inoise_fbm *fbm = NULL;
    double *above, *below, *values;
    int *above_hit, *below_hit;
    scene s;
    FILE *f;
    unsigned char *pixels;

    for (i = 1; i < argc; i++) {
        if (i + 1 >= argc) return usage("every flag takes a value");
        if (strcmp(argv[i], "--width") == 0) width = atoi(argv[++i]);
        else if (strcmp(argv[i], "--height") == 0) height = atoi(argv[++i]);
        else if (strcmp(argv[i], "--yaw") == 0) yaw = atof(argv[++i]);
        else if (strcmp(argv[i], "--probes") == 0) probes = (unsigned)atoi(argv[++i]);
        else if (strcmp(argv[i], "--out") == 0) out_path = argv[++i];
        else if (strcmp(argv[i], "--values") == 0) values_path = argv[++i];
        else return usage("unknown flag");
    }
    if (width < 4 || height < 4) return usage("width and height must be at least 4");
    if (inoise_fbm_new(inoise_perlin_improved(), 8, 2.0, 0.5, &fbm) != INOISE_OK) return 1;
    s = make_scene(width, height, yaw);
    above = malloc(sizeof(double) * 2 * (size_t)(width + 1));
    below = malloc(sizeof(double) * 2 * (size_t)(width + 1));
    above_hit = malloc(sizeof(int) * (size_t)(width + 1));
    below_hit = malloc(sizeof(int) * (size_t)(width + 1));
    values = calloc((size_t)width * (size_t)height, sizeof(double));
    pixels = malloc((size_t)width * (size_t)height);
    if (!above || !below || !above_hit || !below_hit || !values || !pixels) return 1;

    for (x = 0; x <= width; x++) below_hit[x] = hit(&s, x, 0, &below[2 * x]);
    for (y = 0; y < height; y++) {
        /* The corner row above this pixel row is the one below the last. */
        memcpy(above, below, sizeof(double) * 2 * (size_t)(width + 1));
        memcpy(above_hit, below_hit, sizeof(int) * (size_t)(width + 1));
        for (x = 0; x <= width; x++) below_hit[x] = hit(&s, x, y + 1, &below[2 * x]);
        for (x = 0; x < width; x++) {
            /* The pixel's corners in footprint order: top left, top right, bottom right, bottom left. */
            const double *row[4] = {above, above, below, below};
            const int *hits[4] = {above_hit, above_hit, below_hit, below_hit};
            const int column[4] = {x, x + 1, x + 1, x};
            double corners[8];
            inoise_footprint2 fp;
            int k;
            if (!(above_hit[x] || above_hit[x + 1] || below_hit[x] || below_hit[x + 1])) continue;
            for (k = 0; k < 4; k++) {
                if (hits[k][column[k]]) {
                    corners[2 * k] = row[k][2 * column[k]];
                    corners[2 * k + 1] = row[k][2 * column[k] + 1];
                } else {
                    far_point(&s, column[k], &corners[2 * k]);
                }
            }
            /* The shadeop: one footprint, one call. */
            if (inoise_footprint2_from_corners(corners, probes, &fp) != INOISE_OK ||
                inoise_ifbm2_footprint(fbm, &fp, &values[(size_t)y * (size_t)width + (size_t)x]) != INOISE_OK)
                return usage("--probes must be 1 to 64");
        }
    }

    for (i = 0; i < width * height; i++) pixels[i] = gray(values[i]);
    f = fopen(out_path, "wb");
    if (!f) {
        perror(out_path);
        return 1;
    }
    fprintf(f, "P5\n%d %d\n255\n", width, height);
    fwrite(pixels, 1, (size_t)width * (size_t)height, f);
    fclose(f);
    if (values_path) {
        /* Little-endian doubles, as the Rust example's --dump-inoise writes them. */
        f = fopen(values_path, "wb");
        if (!f) {
            perror(values_path);
            return 1;
        }
        for (i = 0; i < width * height; i++) {
            unsigned char b[8];
            unsigned long long u;
            int k;
            memcpy(&u, &values[i], 8);
            for (k = 0; k < 8; k++) b[k] = (unsigned char)(u >> (8 * k));
            fwrite(b, 1, 8, f);
        }
        fclose(f);
    }
    printf("wrote %s (%dx%d, the inoise panel, yaw %g, at most %u probes per pixel)\n", out_path, width, height, yaw,
           probes);
    inoise_fbm_free(fbm);
    free(above);
    free(below);
    free(above_hit);
    free(below_hit);
    free(values);
    free(pixels);
    return 0;
}
