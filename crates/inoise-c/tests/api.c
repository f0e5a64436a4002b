/*
 * The ABI's contract beyond the vector file: Perlin's published value bit for bit, the
 * version, the messages, NaN in and out, the handles, empty buffers (which may be NULL) and
 * empty grids, and every error path: its code, and every output left as it was (each is
 * filled with a sentinel first).
 */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "inoise.h"

static int checks, failures;

#define EXPECT(cond)                                                     \
    do {                                                                 \
        checks++;                                                        \
        if (!(cond)) {                                                   \
            fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond); \
            failures++;                                                  \
        }                                                                \
    } while (0)

static uint64_t bits(double d) {
    uint64_t b;
    memcpy(&b, &d, sizeof b);
    return b;
}

/* A double that no function computes: outputs are filled with it before an error call. */
#define SENTINEL (-12345.678)
enum { N = 16 };
static double sentinel_out[4 * N];

static void fill(double *p, size_t n) {
    size_t i;
    for (i = 0; i < n; i++) p[i] = SENTINEL;
}

static int untouched(const double *p, size_t n) {
    size_t i;
    for (i = 0; i < n; i++)
        if (bits(p[i]) != bits(SENTINEL)) return 0;
    return 1;
}

/* An error call: the code it returned, and whether `out` (n doubles) kept the sentinel. */
#define EXPECT_ERROR(code, call, out, n)                                     \
    do {                                                                     \
        inoise_result r_;                                                    \
        fill((out), (n));                                                    \
        r_ = (call);                                                         \
        if (r_ != (code))                                                    \
            fprintf(stderr, "  %s returned %d (%s)\n", #call, (int)r_, inoise_result_message(r_)); \
        EXPECT(r_ == (code));                                                \
        EXPECT(untouched((out), (n)));                                       \
    } while (0)

static void published_value_and_version(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    char version[32];
    double v = inoise_noise3(p, 3.14, 42.0, 7.0);
    if (bits(v) != bits(0.13691995878400012))
        fprintf(stderr, "  noise3(3.14, 42, 7) = %.17g (0x%016" PRIx64 ")\n", v, bits(v));
    EXPECT(bits(v) == bits(0.13691995878400012));
    EXPECT(inoise_noise3(p, 0.5, 0.5, 0.5) == -0.25);
    EXPECT(inoise_version() == INOISE_VERSION);
    sprintf(version, "%d.%d.%d", INOISE_VERSION_MAJOR, INOISE_VERSION_MINOR, INOISE_VERSION_PATCH);
    EXPECT(strcmp(inoise_version_string(), version) == 0);
    EXPECT(INOISE_OK == 0);
    EXPECT(inoise_simd_backend() != NULL && strlen(inoise_simd_backend()) > 0);
}

static void messages(void) {
    int a, b;
    for (a = INOISE_OK; a <= INOISE_PANIC; a++) {
        EXPECT(inoise_result_message(a) != NULL && strlen(inoise_result_message(a)) > 0);
        for (b = INOISE_OK; b < a; b++) EXPECT(strcmp(inoise_result_message(a), inoise_result_message(b)) != 0);
    }
    EXPECT(strcmp(inoise_result_message(-1), "unknown inoise_result code") == 0);
    EXPECT(strcmp(inoise_result_message(INOISE_PANIC + 1), "unknown inoise_result code") == 0);
    EXPECT(strcmp(inoise_result_message(INOISE_OK), "success") == 0);
}

static void nan_in_nan_out_and_null_handles(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    double v = 1.0, g[3] = {1.0, 1.0, 1.0};
    EXPECT(isnan(inoise_noise3(p, NAN, 0.5, 0.5)));
    EXPECT(isnan(inoise_inoise2(p, 0.0, 0.0, INFINITY, 1.0)));
    EXPECT(isnan(inoise_noise2f(p, 0.5f, -INFINITY)));
    EXPECT(inoise_noise3_deriv(p, 0.5, NAN, 0.5, &v, g) == INOISE_OK);
    EXPECT(isnan(v) && isnan(g[0]) && isnan(g[1]) && isnan(g[2]));
    /* Functions returning a value give NaN for a NULL handle. */
    EXPECT(isnan(inoise_noise3(NULL, 0.5, 0.5, 0.5)));
    EXPECT(isnan(inoise_inoise2(NULL, 0.0, 0.0, 1.0, 1.0)));
    EXPECT(isnan(inoise_noise3f(NULL, 0.5f, 0.5f, 0.5f)));
    EXPECT(isnan(inoise_fbm2(NULL, 0.5, 0.5)));
    EXPECT(isnan(inoise_ifbm4f(NULL, 0, 0, 0, 0, 1, 1, 1, 1)));
    {
        /* A misaligned handle gives NaN too (an inoise_fbm is 8-byte aligned). */
        inoise_fbm *f = NULL;
        EXPECT(inoise_fbm_new(p, 3, 2.0, 0.5, &f) == INOISE_OK);
        EXPECT(isnan(inoise_fbm2((const inoise_fbm *)(const void *)((const char *)f + 1), 0.5, 0.5)));
        EXPECT(!isnan(inoise_fbm2(f, 0.5, 0.5)));
        inoise_fbm_free(f);
    }
    /* Freeing NULL and the shared handles does nothing. */
    inoise_perlin_free(NULL);
    inoise_fbm_free(NULL);
    inoise_perlin_free(inoise_perlin_improved());
    inoise_perlin_free(inoise_perlin_classic());
    EXPECT(inoise_noise3(inoise_perlin_improved(), 0.5, 0.5, 0.5) == -0.25);
    EXPECT(inoise_perlin_improved() == inoise_perlin_improved());
}

static void constructor_errors(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    inoise_perlin *const marker = (inoise_perlin *)&sentinel_out[0];
    inoise_perlin *out = marker;
    inoise_fbm *const fmarker = (inoise_fbm *)&sentinel_out[1];
    inoise_fbm *fout = fmarker;
    uint8_t table[256];
    int i;
    for (i = 0; i < 256; i++) table[i] = (uint8_t)(255 - i);

    EXPECT(inoise_perlin_with_period(p, 8, 0, 8, 8, &out) == INOISE_INVALID_PERIOD && out == marker);
    EXPECT(inoise_perlin_with_period(p, 8, 8, 257, 8, &out) == INOISE_INVALID_PERIOD && out == marker);
    EXPECT(inoise_perlin_with_period(NULL, 8, 8, 8, 8, &out) == INOISE_NULL_ARGUMENT && out == marker);
    EXPECT(inoise_perlin_with_period(p, 8, 8, 8, 8, NULL) == INOISE_NULL_ARGUMENT);

    EXPECT(inoise_perlin_from_permutation(table, 255, &out) == INOISE_INVALID_PERMUTATION && out == marker);
    table[7] = table[8];
    EXPECT(inoise_perlin_from_permutation(table, 256, &out) == INOISE_INVALID_PERMUTATION && out == marker);
    EXPECT(inoise_perlin_from_permutation(NULL, 256, &out) == INOISE_NULL_ARGUMENT && out == marker);
    /* An empty table may be NULL: it is no permutation. */
    EXPECT(inoise_perlin_from_permutation(NULL, 0, &out) == INOISE_INVALID_PERMUTATION && out == marker);
    EXPECT(inoise_perlin_from_permutation(table, SIZE_MAX, &out) == INOISE_TOO_LARGE && out == marker);
    for (i = 0; i < 256; i++) table[i] = (uint8_t)(255 - i);
    EXPECT(inoise_perlin_from_permutation(table, 256, NULL) == INOISE_NULL_ARGUMENT);
    EXPECT(inoise_perlin_from_permutation(table, 256, &out) == INOISE_OK && out != marker);
    inoise_perlin_free(out);

    EXPECT(inoise_fbm_new(p, 0, 2.0, 0.5, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(p, INOISE_MAX_OCTAVES + 1, 2.0, 0.5, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(p, INOISE_MAX_OCTAVES, 2.0, 0.5, &fout) == INOISE_OK && fout != fmarker);
    inoise_fbm_free(fout);
    fout = fmarker;
    EXPECT(inoise_fbm_new(p, 8, 0.0, 0.5, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(p, 8, -2.0, 0.5, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(p, 8, NAN, 0.5, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(p, 8, INFINITY, 0.5, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(p, 8, 2.0, NAN, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(p, 8, 2.0, -INFINITY, &fout) == INOISE_INVALID_FBM && fout == fmarker);
    EXPECT(inoise_fbm_new(NULL, 8, 2.0, 0.5, &fout) == INOISE_NULL_ARGUMENT && fout == fmarker);
    EXPECT(inoise_fbm_new(p, 8, 2.0, 0.5, NULL) == INOISE_NULL_ARGUMENT);
    /* A handle made from another stays valid once that one is freed. */
    out = inoise_perlin_seeded(9);
    EXPECT(inoise_fbm_new(out, 3, 2.0, 0.5, &fout) == INOISE_OK && fout != fmarker);
    {
        double before = inoise_fbm2(fout, 0.3, 0.7);
        inoise_perlin_free(out);
        EXPECT(bits(inoise_fbm2(fout, 0.3, 0.7)) == bits(before));
    }
    inoise_fbm_free(fout);
}

static void scalar_errors(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    double v[4], g[4];
    char raw[64];
    double *misaligned = (double *)(raw + 1);
    fill(v, 4);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_noise3_deriv(NULL, 0.5, 0.5, 0.5, v, g), g, 4);
    EXPECT(untouched(v, 4));
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_noise3_deriv(p, 0.5, 0.5, 0.5, v, NULL), v, 4);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_inoise2_deriv(p, 0.1, 0.2, 0.6, 0.5, NULL, g), g, 4);
    EXPECT_ERROR(INOISE_MISALIGNED_ARGUMENT, inoise_inoise2_deriv(p, 0.1, 0.2, 0.6, 0.5, misaligned, g), g, 4);
    fill(v, 4);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_ifbm2_deriv(NULL, 0.1, 0.2, 0.6, 0.5, v, g), g, 4);
    EXPECT(untouched(v, 4));
}

/* The value and the gradient of one call are two outputs: overlapping, they are refused. */
static void overlapping_value_and_gradient(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    inoise_fbm *f = NULL;
    const double corners[8] = {0.0, 0.0, 1.0, 0.2, 1.2, 1.2, 0.2, 1.0};
    inoise_footprint2 fp, kept;
    double buf[8];
    float *buf32 = (float *)buf;
    EXPECT(inoise_fbm_new(p, 4, 2.0, 0.5, &f) == INOISE_OK);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_noise3_deriv(p, 0.5, 0.25, 0.5, buf + 1, buf), buf, 8);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_noise3_deriv(p, 0.5, 0.25, 0.5, buf + 2, buf), buf, 8);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_inoise2_deriv(p, 0.1, 0.2, 0.6, 0.5, buf, buf), buf, 8);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_ifbm4_deriv(f, 0, 0, 0, 0, 1, 1, 1, 1, buf + 4, buf + 1), buf, 8);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_noise1_deriv(p, 0.3, buf + 3, buf + 3), buf, 8);
    /* In float, the value inside the gradient's two floats (which span one double). */
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_fbm2_derivf(f, 0.5f, 0.25f, buf32 + 1, buf32), buf, 8);
    /* Next to each other is fine. */
    fill(buf, 8);
    EXPECT(inoise_noise3_deriv(p, 0.5, 0.25, 0.5, buf + 3, buf) == INOISE_OK);
    EXPECT(bits(buf[3]) == bits(inoise_noise3(p, 0.5, 0.25, 0.5)) && untouched(buf + 4, 4));
    fill(buf, 8);
    EXPECT(inoise_fbm2_derivf(f, 0.5f, 0.25f, buf32 + 2, buf32) == INOISE_OK);
    EXPECT(buf32[2] == inoise_fbm2f(f, 0.5f, 0.25f) && untouched(buf + 2, 6));

    /* A footprint mean's outputs: apart from each other and from the footprint. */
    EXPECT(inoise_footprint2_from_corners(corners, 6, &fp) == INOISE_OK);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_ifbm2_footprint_deriv(f, &fp, buf + 2, buf + 1), buf, 8);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_inoise2_footprint_deriv(p, &fp, buf, buf), buf, 8);
    kept = fp;
    EXPECT(inoise_ifbm2_footprint(f, &fp, &fp.corners[1][0]) == INOISE_OVERLAPPING_BUFFERS);
    EXPECT(inoise_inoise2_footprint_deriv(p, &fp, buf, &fp.corners[3][0]) == INOISE_OVERLAPPING_BUFFERS);
    EXPECT(memcmp(&fp, &kept, sizeof fp) == 0);
    /* A footprint made in place over its own corners. */
    EXPECT(inoise_footprint2_from_corners(&fp.corners[0][0], 6, &fp) == INOISE_OVERLAPPING_BUFFERS);
    EXPECT(memcmp(&fp, &kept, sizeof fp) == 0);
    fill(buf, 8);
    EXPECT(inoise_ifbm2_footprint_deriv(f, &fp, buf + 2, buf) == INOISE_OK);
    EXPECT(inoise_ifbm2_footprint(f, &fp, buf + 7) == INOISE_OK && bits(buf[2]) == bits(buf[7]));
    inoise_fbm_free(f);
}

static void batch_errors(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    inoise_fbm *f = NULL;
    double lo[2 * N], hi[2 * N], out[N], grads[2 * N + 2], both[3 * N];
    float lo32[2 * N], hi32[2 * N], out32[N];
    int i;
    for (i = 0; i < 2 * N; i++) {
        lo[i] = 0.3 * i;
        hi[i] = 0.3 * i + 0.45;
        lo32[i] = (float)lo[i];
        hi32[i] = (float)hi[i];
    }
    EXPECT(inoise_fbm_new(p, 4, 2.0, 0.5, &f) == INOISE_OK);

    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_inoise2_batch(NULL, lo, hi, N, out, N), out, N);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_inoise2_batch(p, NULL, hi, N, out, N), out, N);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_inoise2_batch(p, lo, NULL, N, out, N), out, N);
    EXPECT(inoise_inoise2_batch(p, lo, hi, N, NULL, N) == INOISE_NULL_ARGUMENT);
    /* Empty buffers may be NULL (as an empty std::vector's data()); with a length they may not. */
    EXPECT_ERROR(INOISE_OK, inoise_inoise2_batch(p, NULL, NULL, 0, out, 0), out, N);
    EXPECT(inoise_inoise2_batch(p, NULL, NULL, 0, NULL, 0) == INOISE_OK);
    EXPECT(inoise_noise3_batchf(p, NULL, 0, NULL, 0) == INOISE_OK);
    EXPECT(inoise_ifbm2_deriv_batch(f, NULL, NULL, 0, NULL, 0, NULL, 0) == INOISE_OK);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_noise2_batch(p, NULL, 0, out, 1), out, N);
    EXPECT(inoise_noise2_batch(p, lo, N, NULL, 0) == INOISE_LENGTH_MISMATCH);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_noise2_batch(p, NULL, 1, out, 1), out, N);
    EXPECT(inoise_noise2_batch(p, lo, 1, NULL, 1) == INOISE_NULL_ARGUMENT);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_ifbm2_deriv_batch(f, lo, hi, N, out, N, NULL, 0), out, N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_inoise2_batch(p, lo, hi, N, out, N - 1), out, N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_inoise2_batch(p, lo, hi, N - 1, out, N), out, N);
    EXPECT_ERROR(INOISE_TOO_LARGE, inoise_inoise2_batch(p, lo, hi, SIZE_MAX / 2, out, N), out, N);
    EXPECT_ERROR(INOISE_MISALIGNED_ARGUMENT, inoise_inoise2_batch(p, (const double *)((const char *)lo + 4), hi, N - 1, out, N - 1), out, N);
    /* An output overlapping an input: in place is refused. */
    memcpy(both, lo, sizeof lo);
    EXPECT(inoise_inoise2_batch(p, both, hi, N, both + N, N) == INOISE_OVERLAPPING_BUFFERS);
    EXPECT(memcmp(both, lo, sizeof lo) == 0);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_noise2_batch(p, lo, N, (double *)lo, N), out, 0);
    EXPECT(lo[1] == 0.3);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_noise2_batch(p, lo, N, out, N + 1), out, N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_ifbm2_batch(f, lo, hi, N, out, 0), out, N);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_fbm3_batch(NULL, lo, 4, out, 4), out, N);
    {
        float sentinel32[N];
        for (i = 0; i < N; i++) out32[i] = sentinel32[i] = -7.5f;
        EXPECT(inoise_inoise2_batchf(p, lo32, hi32, N, out32, N - 1) == INOISE_LENGTH_MISMATCH);
        EXPECT(memcmp(out32, sentinel32, sizeof out32) == 0);
    }
    /* With gradients: each length, and the two outputs overlapping. */
    fill(grads, 2 * N + 2);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_inoise2_deriv_batch(p, lo, hi, N, out, N, grads, 2 * N - 1), out, N);
    EXPECT(untouched(grads, 2 * N + 2));
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_inoise2_deriv_batch(p, lo, hi, N, out, N, grads, 2 * N + 2), out, N);
    EXPECT(untouched(grads, 2 * N + 2));
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_noise2_deriv_batch(p, lo, N, out, N - 1, grads, 2 * N), out, N);
    EXPECT(untouched(grads, 2 * N + 2));
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_noise2_deriv_batch(p, lo, N, grads, N, grads + N - 1, 2 * N), out, 0);
    EXPECT(untouched(grads, 2 * N + 2));
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_ifbm2_deriv_batch(f, lo, hi, N, out, N, NULL, 2 * N), out, N);
    /* And the good call works on the same buffers. */
    EXPECT(inoise_inoise2_deriv_batch(p, lo, hi, N, out, N, grads, 2 * N) == INOISE_OK);
    EXPECT(bits(out[3]) == bits(inoise_inoise2(p, lo[6], lo[7], hi[6], hi[7])));
    inoise_fbm_free(f);
}

static void grid_errors(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    inoise_fbm *f = NULL;
    double out[4 * N], grads[8 * N];
    EXPECT(inoise_fbm_new(p, 4, 2.0, 0.5, &f) == INOISE_OK);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_noise2_grid(NULL, 0, 0, 0.5, 0.5, 4, 4, out, 16), out, 4 * N);
    EXPECT(inoise_noise2_grid(p, 0, 0, 0.5, 0.5, 4, 4, NULL, 16) == INOISE_NULL_ARGUMENT);
    EXPECT_ERROR(INOISE_INVALID_GRID_STEP, inoise_noise2_grid(p, 0, 0, 0.0, 0.5, 4, 4, out, 16), out, 4 * N);
    EXPECT_ERROR(INOISE_INVALID_GRID_STEP, inoise_inoise2_grid(p, 0, 0, 0.5, NAN, 4, 4, out, 16), out, 4 * N);
    EXPECT_ERROR(INOISE_INVALID_GRID_STEP, inoise_ifbm3_grid(f, 0, 0, 0, 0.5, 0.5, INFINITY, 4, 4, 4, out, 64), out, 4 * N);
    EXPECT_ERROR(INOISE_INVALID_GRID_STEP, inoise_noise2_gridf(p, 0, 0, 0.0f, 0.5f, 4, 4, (float *)out, 16), out, 4 * N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_noise2_grid(p, 0, 0, 0.5, 0.5, 4, 4, out, 15), out, 4 * N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_inoise3_grid(p, 0, 0, 0, 0.5, 0.5, 0.5, 4, 4, 4, out, 63), out, 4 * N);
    EXPECT_ERROR(INOISE_TOO_LARGE, inoise_noise2_grid(p, 0, 0, 0.5, 0.5, SIZE_MAX, 3, out, 16), out, 4 * N);
    EXPECT_ERROR(INOISE_TOO_LARGE, inoise_noise2_grid(p, 0, 0, 0.5, 0.5, 4, 4, out, SIZE_MAX / 4), out, 4 * N);
    fill(grads, 8 * N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_noise2_deriv_grid(p, 0, 0, 0.5, 0.5, 4, 4, out, 16, grads, 31), out, 4 * N);
    EXPECT(untouched(grads, 8 * N));
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_ifbm2_deriv_grid(f, 0, 0, 0.5, 0.5, 4, 4, out, 16, grads, 30), out, 4 * N);
    EXPECT(untouched(grads, 8 * N));
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_noise2_deriv_grid(p, 0, 0, 0.5, 0.5, 4, 4, grads, 16, grads + 8, 32), out, 0);
    EXPECT(untouched(grads, 8 * N));
    EXPECT(inoise_noise2_grid(p, 0, 0, 0.5, 0.5, 0, 4, out, 0) == INOISE_OK); /* an empty grid */
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_noise2_deriv_grid(p, 0, 0, 0.5, 0.5, 4, 4, out, 16, NULL, 32), out, 4 * N);
    inoise_fbm_free(f);
}

/* A grid with no points returns at once, however long its other axes: nothing is prepared
 * for the blocks of a long first axis when there are no rows. */
static void empty_grids(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    inoise_fbm *f = NULL;
    double out[N], grads[3 * N];
    float out32[N];
    clock_t start;
    double seconds;
    int i;
    EXPECT(inoise_fbm_new(p, 8, 2.0, 0.5, &f) == INOISE_OK);
    fill(grads, 3 * N);
    for (i = 0; i < N; i++) out32[i] = -7.5f;
    start = clock();
    EXPECT_ERROR(INOISE_OK, inoise_noise2_grid(p, 0.1, 0.2, 0.5, 0.5, SIZE_MAX, 0, out, 0), out, N);
    EXPECT_ERROR(INOISE_OK, inoise_fbm2_grid(f, 0.1, 0.2, 0.5, 0.5, SIZE_MAX, 0, out, 0), out, N);
    EXPECT_ERROR(INOISE_OK, inoise_inoise2_grid(p, 0.1, 0.2, 0.5, 0.5, SIZE_MAX / 2, 0, out, 0), out, N);
    EXPECT_ERROR(INOISE_OK, inoise_ifbm2_grid(f, 0.1, 0.2, 0.5, 0.5, SIZE_MAX, 0, out, 0), out, N);
    EXPECT_ERROR(INOISE_OK, inoise_noise3_grid(p, 0.1, 0.2, 0.3, 0.5, 0.5, 0.5, SIZE_MAX, 0, 7, out, 0), out, N);
    EXPECT_ERROR(INOISE_OK, inoise_ifbm3_grid(f, 0.1, 0.2, 0.3, 0.5, 0.5, 0.5, SIZE_MAX, 0, SIZE_MAX, out, 0), out, N);
    EXPECT_ERROR(INOISE_OK, inoise_noise2_deriv_grid(p, 0.1, 0.2, 0.5, 0.5, SIZE_MAX, 0, out, 0, grads, 0), out, N);
    EXPECT_ERROR(INOISE_OK, inoise_ifbm3_deriv_grid(f, 0.1, 0.2, 0.3, 0.5, 0.5, 0.5, SIZE_MAX, 0, 3, out, 0, grads, 0), out, N);
    EXPECT(untouched(grads, 3 * N));
    EXPECT(inoise_noise2_gridf(p, 0.1f, 0.2f, 0.5f, 0.5f, SIZE_MAX, 0, out32, 0) == INOISE_OK);
    EXPECT(out32[0] == -7.5f);
    /* And with NULL outputs, as empty buffers may be. */
    EXPECT(inoise_noise2_grid(p, 0.1, 0.2, 0.5, 0.5, SIZE_MAX, 0, NULL, 0) == INOISE_OK);
    EXPECT(inoise_fbm2_deriv_grid(f, 0.1, 0.2, 0.5, 0.5, SIZE_MAX, 0, NULL, 0, NULL, 0) == INOISE_OK);
    seconds = (double)(clock() - start) / CLOCKS_PER_SEC;
    if (seconds >= 1.0) fprintf(stderr, "  the empty grids took %.2f s\n", seconds);
    EXPECT(seconds < 1.0);
    /* Empty, but with a length: a mismatch, still nothing written. */
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_noise2_grid(p, 0.1, 0.2, 0.5, 0.5, SIZE_MAX, 0, out, 1), out, N);
    /* A step is checked even when there are no points. */
    EXPECT_ERROR(INOISE_INVALID_GRID_STEP, inoise_noise2_grid(p, 0.1, 0.2, 0.0, 0.5, SIZE_MAX, 0, out, 0), out, N);
    inoise_fbm_free(f);
}

static void footprint_errors(void) {
    const inoise_perlin *p = inoise_perlin_improved();
    inoise_fbm *f = NULL;
    const double corners[8] = {0.0, 0.0, 1.0, 0.2, 1.2, 1.2, 0.2, 1.0};
    const double center[2] = {3.0, 4.0}, dx[2] = {0.5, 0.1}, dy[2] = {-0.1, 0.4};
    inoise_footprint2 fp, fps[N], kept;
    double out[N], grads[2 * N];
    int i;
    EXPECT(inoise_fbm_new(p, 6, 2.0, 0.5, &f) == INOISE_OK);
    memset(&kept, 0x5a, sizeof kept);
    fp = kept;
    EXPECT(inoise_footprint2_from_corners(corners, 0, &fp) == INOISE_INVALID_PROBES);
    EXPECT(inoise_footprint2_from_corners(corners, INOISE_MAX_PROBES + 1, &fp) == INOISE_INVALID_PROBES);
    EXPECT(inoise_footprint2_from_derivatives(center, dx, dy, 0, &fp) == INOISE_INVALID_PROBES);
    EXPECT(inoise_footprint2_from_derivatives(center, NULL, dy, 6, &fp) == INOISE_NULL_ARGUMENT);
    EXPECT(inoise_footprint2_from_corners(NULL, 6, &fp) == INOISE_NULL_ARGUMENT);
    EXPECT(memcmp(&fp, &kept, sizeof fp) == 0);
    EXPECT(inoise_footprint2_from_corners(corners, 6, NULL) == INOISE_NULL_ARGUMENT);
    EXPECT(inoise_footprint2_from_corners(corners, 6, &fp) == INOISE_OK);
    EXPECT(fp.max_probes == 6 && fp.corners[2][0] == 1.2 && fp.corners[3][1] == 1.0);
    /* From derivatives: the parallelogram center +- dpdx/2 +- dpdy/2. */
    EXPECT(inoise_footprint2_from_derivatives(center, dx, dy, 16, &fp) == INOISE_OK);
    EXPECT(fp.corners[0][0] == 3.0 + (-1.0 * 0.5 * 0.5 + -1.0 * 0.5 * -0.1));
    EXPECT(fp.corners[2][1] == 4.0 + (1.0 * 0.5 * 0.1 + 1.0 * 0.5 * 0.4));

    for (i = 0; i < N; i++) fps[i] = fp;
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_ifbm2_footprint(NULL, &fp, out), out, 1);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_ifbm2_footprint(f, NULL, out), out, 1);
    EXPECT(inoise_ifbm2_footprint(f, &fp, NULL) == INOISE_NULL_ARGUMENT);
    fp.max_probes = 0;
    EXPECT_ERROR(INOISE_INVALID_PROBES, inoise_ifbm2_footprint(f, &fp, out), out, 1);
    EXPECT_ERROR(INOISE_INVALID_PROBES, inoise_inoise2_footprint_deriv(p, &fp, out, grads), out, 1);
    fp.max_probes = INOISE_MAX_PROBES + 1;
    EXPECT_ERROR(INOISE_INVALID_PROBES, inoise_inoise2_footprint(p, &fp, out), out, 1);
    fp.max_probes = INOISE_MAX_PROBES;
    EXPECT(inoise_inoise2_footprint(p, &fp, out) == INOISE_OK);
    /* A batch with one bad footprint among good ones writes nothing. */
    fps[N - 1].max_probes = 0;
    EXPECT_ERROR(INOISE_INVALID_PROBES, inoise_ifbm2_footprint_batch(f, fps, N, out, N), out, N);
    fps[N - 1].max_probes = 16;
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_ifbm2_footprint_batch(f, fps, N, out, N - 1), out, N);
    fill(grads, 2 * N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_ifbm2_footprint_deriv_batch(f, fps, N, out, N, grads, 2 * N - 1), out, N);
    EXPECT(untouched(grads, 2 * N));
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_ifbm2_footprint_batch(f, fps, N, (double *)fps, N), out, 0);
    EXPECT(fps[0].max_probes == 16);
    EXPECT_ERROR(INOISE_OK, inoise_inoise3_footprint_batch(p, NULL, 0, out, 0), out, N);
    EXPECT(inoise_ifbm2_footprint_deriv_batch(f, NULL, 0, NULL, 0, NULL, 0) == INOISE_OK);
    EXPECT_ERROR(INOISE_NULL_ARGUMENT, inoise_inoise3_footprint_batch(p, NULL, 3, out, 3), out, N);
    fill(grads, 2 * N);
    EXPECT_ERROR(INOISE_LENGTH_MISMATCH, inoise_ifbm2_footprint_deriv_batch(f, fps, N, out, N, NULL, 0), out, N);
    EXPECT_ERROR(INOISE_OVERLAPPING_BUFFERS, inoise_ifbm2_footprint_deriv_batch(f, fps, N, grads, N, grads + N - 1, 2), out, 0);
    EXPECT(untouched(grads, 2 * N));
    /* One bad footprint in a later chunk (the library converts them 64 at a time): nothing written. */
    {
        enum { MANY = 150 };
        static inoise_footprint2 many[MANY];
        static double many_out[MANY];
        for (i = 0; i < MANY; i++) many[i] = fps[i % N];
        many[MANY - 3].max_probes = 0;
        EXPECT_ERROR(INOISE_INVALID_PROBES, inoise_ifbm2_footprint_batch(f, many, MANY, many_out, MANY), many_out, MANY);
        many[MANY - 3].max_probes = 16;
        EXPECT(inoise_ifbm2_footprint_batch(f, many, MANY, many_out, MANY) == INOISE_OK);
        for (i = 0; i < MANY; i += 37) {
            double one = 0.0;
            EXPECT(inoise_ifbm2_footprint(f, &many[i], &one) == INOISE_OK && bits(one) == bits(many_out[i]));
        }
    }
    EXPECT(inoise_ifbm2_footprint_batch(f, fps, N, out, N) == INOISE_OK);
    {
        double one = 0.0;
        EXPECT(inoise_ifbm2_footprint(f, &fps[5], &one) == INOISE_OK && bits(one) == bits(out[5]));
    }
    inoise_fbm_free(f);
}

int main(void) {
    published_value_and_version();
    messages();
    nan_in_nan_out_and_null_handles();
    constructor_errors();
    scalar_errors();
    overlapping_value_and_gradient();
    batch_errors();
    grid_errors();
    empty_grids();
    footprint_errors();
    printf("C ABI contract: %d checks on the %s backend\n", checks, inoise_simd_backend());
    printf("%d passed, %d failed\n", checks - failures, failures);
    return failures ? 1 : 0;
}
