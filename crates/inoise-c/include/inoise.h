/*
 * inoise.h: the C ABI of inoise, exact box-filtered Perlin noise: the mean of the noise over
 * a box (a pixel's footprint), computed from the lattice gradients.
 *
 * GENERATED from crates/inoise-c/src by its test `the_header_is_up_to_date`; do not
 * edit (`INOISE_BLESS=1 cargo test -p inoise-c header` rewrites it).
 *
 * Link: libinoise.a (with the system libraries in crates/inoise-c/README.md) or libinoise.so,
 * from `cargo build --release -p inoise-c`. This header is C99 and C++11.
 *
 * Conventions, for every function:
 * - Coordinates are in lattice cells: the noise has one gradient per integer point, and
 *   period 256 on every axis (or the periods of inoise_perlin_with_period). A box is
 *   [lo, hi] per axis; lo > hi on an axis gives the swapped box's mean, lo == hi the point
 *   value along that axis.
 * - Results are the Rust API's (crate inoise), bit for bit, on every CPU and SIMD backend.
 *   The double functions compute in double; the float ones (suffix f) widen their inputs
 *   exactly, compute in double and round once.
 * - NaN or +-infinity in an input gives NaN in the outputs it reaches. Nothing else is an
 *   error: huge coordinates (up to +-DBL_MAX) are exact and cost no more.
 * - Functions returning a value (double or float) return NaN for a NULL or misaligned
 *   handle. The others return an inoise_result: INOISE_OK (0) or an error code, and on any
 *   error write nothing to any output. Buffers are passed with their lengths (in elements of
 *   their type); a buffer of length 0 may be NULL (as the data() of an empty std::vector), a
 *   NULL pointer with a nonzero length is INOISE_NULL_ARGUMENT.
 * - Outputs must not overlap inputs or each other (INOISE_OVERLAPPING_BUFFERS); inputs may
 *   overlap each other. No other thread may write an input or touch an output during the
 *   call. Outputs need not be initialised: every element is written, none is read.
 * - Handles (inoise_perlin, inoise_fbm) are immutable once made: one handle may be used from
 *   any number of threads at once, with no locking. Free each with its free function once
 *   no thread uses it.
 * - The library never unwinds into C: every function has a panic boundary. It has no panic
 *   path; if one were reached, a function returning an inoise_result would return
 *   INOISE_PANIC, one returning a value NaN, and inoise_perlin_seeded NULL. (The handles of
 *   inoise_perlin_improved and inoise_perlin_classic are static, so those two cannot fail.)
 *   A build of the library that aborts on a panic is refused at compile time.
 */
#ifndef INOISE_H
#define INOISE_H

#include <stddef.h>
#include <stdint.h>

/** The version of this header; inoise_version() gives the library's. */
#define INOISE_VERSION_MAJOR 0
#define INOISE_VERSION_MINOR 1
#define INOISE_VERSION_PATCH 0
/** MAJOR * 10000 + MINOR * 100 + PATCH. */
#define INOISE_VERSION (INOISE_VERSION_MAJOR * 10000 + INOISE_VERSION_MINOR * 100 + INOISE_VERSION_PATCH)

#ifdef __cplusplus
extern "C" {
#endif

/** A result code: INOISE_OK (0) or one of the errors of enum inoise_result_code. */
typedef int32_t inoise_result;

/** A noise field: permutation, fade curve and periods. Opaque; see inoise_perlin_improved. */
typedef struct inoise_perlin inoise_perlin;

/** An fBm over a field: octaves, lacunarity, gain. Opaque; see inoise_fbm_new. */
typedef struct inoise_fbm inoise_fbm;

/**
 * A pixel's footprint in 2D texture space: the texture points seen through the pixel's four
 * corners, corners[k] = {x, y}, in the order (x0, y0), (x1, y0), (x1, y1), (x0, y1) of the
 * pixel, in lattice cells; and the most exact box means (probes) its mean may take, 1 to
 * INOISE_MAX_PROBES. A plain struct: fill it yourself, or with
 * inoise_footprint2_from_corners or inoise_footprint2_from_derivatives.
 */
typedef struct inoise_footprint2 {
    double corners[4][2];
    uint32_t max_probes;
} inoise_footprint2;

/** A footprint in 3D texture space (a surface patch of a solid texture), as inoise_footprint2. */
typedef struct inoise_footprint3 {
    double corners[4][3];
    uint32_t max_probes;
} inoise_footprint3;

/** The probes a footprint takes unless told otherwise (Rust: Footprint::DEFAULT_MAX_PROBES). */
#define INOISE_DEFAULT_MAX_PROBES 16
/** The most probes a footprint can take (Rust: Footprint::MAX_PROBES). */
#define INOISE_MAX_PROBES 64
/** The most octaves an fBm can have (Rust: Fbm::MAX_OCTAVES). */
#define INOISE_MAX_OCTAVES 64

/** The result codes (inoise_result_message gives each one's message). */
enum inoise_result_code {
    /** Success. */
    INOISE_OK = 0,
    /** A handle or pointer argument is NULL. */
    INOISE_NULL_ARGUMENT = 1,
    /** A pointer argument is not aligned for its type. */
    INOISE_MISALIGNED_ARGUMENT = 2,
    /** An output length does not match the number of elements the inputs give. */
    INOISE_LENGTH_MISMATCH = 3,
    /** A count or grid size describes more bytes than an address space holds. */
    INOISE_TOO_LARGE = 4,
    /** An output buffer overlaps an input or another output. */
    INOISE_OVERLAPPING_BUFFERS = 5,
    /** A period is 0 or above 256. */
    INOISE_INVALID_PERIOD = 6,
    /** The permutation does not hold each of 0..255 exactly once in 256 entries. */
    INOISE_INVALID_PERMUTATION = 7,
    /**
     * The fBm parameters are out of range: octaves 1..64, lacunarity finite and positive, gain
     * finite.
     */
    INOISE_INVALID_FBM = 8,
    /** A grid step is zero, NaN or infinite. */
    INOISE_INVALID_GRID_STEP = 9,
    /** A footprint's max_probes is 0 or above 64. */
    INOISE_INVALID_PROBES = 10,
    /** Internal error: the library panicked (a bug; please report it). */
    INOISE_PANIC = 11,
};

/* ---- Fields: constructors and free functions ---- */

/**
 * Ken Perlin's reference field with the quintic fade: `inoise_noise3` of it is his
 * `ImprovedNoise` (2002). A shared handle, never NULL; freeing it is allowed and does nothing.
 */
inoise_perlin *inoise_perlin_improved(void);

/**
 * Perlin's reference permutation with the cubic fade of his original (1985) noise. A shared
 * handle, never NULL; freeing it is allowed and does nothing.
 */
inoise_perlin *inoise_perlin_classic(void);

/**
 * The reference permutation shuffled by `seed` (SplitMix64 and Fisher-Yates, specified in the
 * Rust docs of `Perlin::seeded`: the same field on every platform), quintic fade. Never NULL:
 * nothing in it can fail (an allocation failure aborts, as in Rust), so the panic boundary's
 * NULL has no path here. Free it with `inoise_perlin_free`.
 */
inoise_perlin *inoise_perlin_seeded(uint64_t seed);

/**
 * A field on your own permutation, quintic fade: `table` holds `len` bytes, which must be each
 * of 0..255 exactly once (so `len` is 256). On success `*out` is the new handle (free it with
 * `inoise_perlin_free`).
 *
 * Errors: `INOISE_NULL_ARGUMENT` (`out` NULL, or `table` NULL with a nonzero `len`),
 * `INOISE_MISALIGNED_ARGUMENT` (`out` not aligned for a pointer), `INOISE_TOO_LARGE` (`len`
 * above `PTRDIFF_MAX`, or `table + len` past the end of the address space),
 * `INOISE_INVALID_PERMUTATION` (not a permutation of 0..255, which any `len` but 256 is);
 * `*out` is then left as it was.
 */
inoise_result inoise_perlin_from_permutation(
    const uint8_t *table,
    size_t len,
    inoise_perlin **out);

/**
 * `field` made periodic: axis 0 (x) repeats every `px` lattice cells, axis 1 (y) every `py`,
 * and so on, each in 1..256 (256 is the plain field's own period; as RenderMan's `pnoise`, the
 * lattice index is taken modulo the period before hashing). Every function inherits the period;
 * box means stay exact at any size. On success `*out` is a new handle (free it with
 * `inoise_perlin_free`); `field` is unchanged.
 *
 * Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT` (`field` or `out`),
 * `INOISE_INVALID_PERIOD` (a period 0 or above 256); `*out` is then left as it was.
 */
inoise_result inoise_perlin_with_period(
    const inoise_perlin *field,
    uint16_t px,
    uint16_t py,
    uint16_t pz,
    uint16_t pw,
    inoise_perlin **out);

/**
 * Frees a field handle. NULL, and the shared handles of `inoise_perlin_improved` and
 * `inoise_perlin_classic`, are ignored. Handles made from this one (`inoise_fbm_new`,
 * `inoise_perlin_with_period`) hold their own copy and stay valid.
 */
void inoise_perlin_free(inoise_perlin *field);

/**
 * fBm over `field`: `fbm(p) = sum over i < octaves of gain^i * noise(lacunarity^i * p + i * s)`
 * with a fixed per-axis shift `s` (the Rust docs of `Fbm`). `octaves` in 1 to
 * `INOISE_MAX_OCTAVES`, `lacunarity` finite and positive, `gain` finite. On success `*out` is
 * the new handle (free it with `inoise_fbm_free`); it holds a copy of the field, which may be
 * freed.
 *
 * Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT` (`field` or `out`),
 * `INOISE_INVALID_FBM`; `*out` is then left as it was.
 */
inoise_result inoise_fbm_new(
    const inoise_perlin *field,
    uint32_t octaves,
    double lacunarity,
    double gain,
    inoise_fbm **out);

/** Frees an fBm handle; NULL is ignored. */
void inoise_fbm_free(inoise_fbm *fbm);

/* ---- Results, version, SIMD backend ---- */

/**
 * A static, NUL-terminated English message for `result` (never NULL; a value that is no code
 * gives "unknown inoise_result code"). Do not free it.
 */
const char *inoise_result_message(inoise_result result);

/**
 * The library's version as `INOISE_VERSION` spells it: `major * 10000 + minor * 100 + patch`.
 * Compare it with the header's `INOISE_VERSION` to check that the header and the library you
 * linked are the same release.
 */
uint32_t inoise_version(void);

/** The library's version as a static string, `"MAJOR.MINOR.PATCH"`. */
const char *inoise_version_string(void);

/**
 * The SIMD backend the batch and grid functions run on in this process, as a static string:
 * `"avx512vbmi"`, `"avx2"`, `"neon"`, `"simd128"` or `"scalar"`. Detected once per process; the
 * environment variable `INOISE_SIMD` (one of those names) overrides it where the CPU supports
 * that backend. Every backend gives the same bits.
 */
const char *inoise_simd_backend(void);

/* ---- Point noise and exact box means ---- */

/**
 * The noise of `field` at `x` (Rust: `Perlin::noise1`). Coordinates are in lattice cells; the
 * field has period 256 on every axis (or its own, `inoise_perlin_with_period`); |value| <= 1.
 * NaN if `field` is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_noise1(const inoise_perlin *field, double x);

/**
 * `inoise_noise1` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_noise1f(const inoise_perlin *field, float x);

/**
 * The noise of `field` at `(x, y)` (Rust: `Perlin::noise2`), in lattice cells; |value| <= 1.5.
 * NaN if `field` is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_noise2(const inoise_perlin *field, double x, double y);

/**
 * `inoise_noise2` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_noise2f(const inoise_perlin *field, float x, float y);

/**
 * The noise of `field` at `(x, y, z)` (Rust: `Perlin::noise3`), in lattice cells; |value| <= 2.
 * On `inoise_perlin_improved()` this is Ken Perlin's `ImprovedNoise`: `inoise_noise3(p, 3.14,
 * 42, 7)` is 0.13691995878400012. NaN if `field` is NULL or misaligned, or an input is NaN or
 * +-infinity.
 */
double inoise_noise3(const inoise_perlin *field, double x, double y, double z);

/**
 * `inoise_noise3` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_noise3f(const inoise_perlin *field, float x, float y, float z);

/**
 * The noise of `field` at `(x, y, z, w)` (Rust: `Perlin::noise4`), in lattice cells; |value| <=
 * 3. NaN if `field` is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_noise4(const inoise_perlin *field, double x, double y, double z, double w);

/**
 * `inoise_noise4` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_noise4f(const inoise_perlin *field, float x, float y, float z, float w);

/**
 * The exact mean of `inoise_noise1` over `[x0, x1]` (Rust: `Perlin::inoise1`): `x0 > x1` gives
 * the mean over `[x1, x0]`, `x0 == x1` the point value. Exact and bounded in cost for any
 * finite interval, up to `[-DBL_MAX, DBL_MAX]`. NaN if `field` is NULL or misaligned, or an
 * input is NaN or +-infinity.
 */
double inoise_inoise1(const inoise_perlin *field, double x0, double x1);

/**
 * `inoise_inoise1` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_inoise1f(const inoise_perlin *field, float x0, float x1);

/**
 * The exact mean of `inoise_noise2` over the box `[x0, x1] x [y0, y1]` (Rust:
 * `Perlin::inoise2`): a pixel's footprint in texture space, in lattice cells. A reversed axis
 * gives the swapped box's mean, a zero-width axis the point value along it; exact for any
 * finite box. NaN if `field` is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_inoise2(const inoise_perlin *field, double x0, double y0, double x1, double y1);

/**
 * `inoise_inoise2` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_inoise2f(const inoise_perlin *field, float x0, float y0, float x1, float y1);

/**
 * The exact mean of `inoise_noise3` over the box `[x0, x1] x [y0, y1] x [z0, z1]` (Rust:
 * `Perlin::inoise3`), axes as in `inoise_inoise2`. NaN if `field` is NULL or misaligned, or an
 * input is NaN or +-infinity.
 */
double inoise_inoise3(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double x1,
    double y1,
    double z1);

/**
 * `inoise_inoise3` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_inoise3f(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float x1,
    float y1,
    float z1);

/**
 * The exact mean of `inoise_noise4` over the box from `(x0, y0, z0, w0)` to `(x1, y1, z1, w1)`
 * (Rust: `Perlin::inoise4`), axes as in `inoise_inoise2`. NaN if `field` is NULL or misaligned,
 * or an input is NaN or +-infinity.
 */
double inoise_inoise4(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double w0,
    double x1,
    double y1,
    double z1,
    double w1);

/**
 * `inoise_inoise4` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_inoise4f(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float w0,
    float x1,
    float y1,
    float z1,
    float w1);

/* ---- Point noise and box means with their gradients ---- */

/**
 * `inoise_noise1` and its exact derivative (Rust: `Perlin::noise1_deriv`); the value is
 * `inoise_noise1`'s bits. Writes the value to `*value` and the gradient to `grad[0..1]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_noise1_deriv(
    const inoise_perlin *field,
    double x,
    double *value,
    double *grad);

/**
 * `inoise_noise1_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_noise1_derivf(
    const inoise_perlin *field,
    float x,
    float *value,
    float *grad);

/**
 * `inoise_noise2` and its exact gradient (Rust: `Perlin::noise2_deriv`); the value is
 * `inoise_noise2`'s bits. Writes the value to `*value` and the gradient to `grad[0..2]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_noise2_deriv(
    const inoise_perlin *field,
    double x,
    double y,
    double *value,
    double *grad);

/**
 * `inoise_noise2_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_noise2_derivf(
    const inoise_perlin *field,
    float x,
    float y,
    float *value,
    float *grad);

/**
 * `inoise_noise3` and its exact gradient (Rust: `Perlin::noise3_deriv`); the value is
 * `inoise_noise3`'s bits. Writes the value to `*value` and the gradient to `grad[0..3]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_noise3_deriv(
    const inoise_perlin *field,
    double x,
    double y,
    double z,
    double *value,
    double *grad);

/**
 * `inoise_noise3_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_noise3_derivf(
    const inoise_perlin *field,
    float x,
    float y,
    float z,
    float *value,
    float *grad);

/**
 * `inoise_noise4` and its exact gradient (Rust: `Perlin::noise4_deriv`); the value is
 * `inoise_noise4`'s bits. Writes the value to `*value` and the gradient to `grad[0..4]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_noise4_deriv(
    const inoise_perlin *field,
    double x,
    double y,
    double z,
    double w,
    double *value,
    double *grad);

/**
 * `inoise_noise4_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_noise4_derivf(
    const inoise_perlin *field,
    float x,
    float y,
    float z,
    float w,
    float *value,
    float *grad);

/**
 * `inoise_inoise1` and its derivative for a shift of the interval, (noise(x1) - noise(x0)) /
 * (x1 - x0) computed without that cancellation (Rust: `Perlin::inoise1_deriv`). Writes the
 * value to `*value` and the gradient to `grad[0..1]` (x component first). Each component is NaN
 * where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_inoise1_deriv(
    const inoise_perlin *field,
    double x0,
    double x1,
    double *value,
    double *grad);

/**
 * `inoise_inoise1_deriv` in `float`. The `float` version (suffix `f`) widens its inputs
 * exactly, computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_inoise1_derivf(
    const inoise_perlin *field,
    float x0,
    float x1,
    float *value,
    float *grad);

/**
 * `inoise_inoise2` and its gradient for a shift of the box: per axis (mean over the upper face
 * - mean over the lower face) / width, without that cancellation; along a zero-width axis the
 * derivative of the lower-dimensional mean (Rust: `Perlin::inoise2_deriv`). Writes the value to
 * `*value` and the gradient to `grad[0..2]` (x component first). Each component is NaN where an
 * input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_inoise2_deriv(
    const inoise_perlin *field,
    double x0,
    double y0,
    double x1,
    double y1,
    double *value,
    double *grad);

/**
 * `inoise_inoise2_deriv` in `float`. The `float` version (suffix `f`) widens its inputs
 * exactly, computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_inoise2_derivf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float x1,
    float y1,
    float *value,
    float *grad);

/**
 * `inoise_inoise3` and its gradient for a shift of the box, as `inoise_inoise2_deriv` (Rust:
 * `Perlin::inoise3_deriv`). Writes the value to `*value` and the gradient to `grad[0..3]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_inoise3_deriv(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double x1,
    double y1,
    double z1,
    double *value,
    double *grad);

/**
 * `inoise_inoise3_deriv` in `float`. The `float` version (suffix `f`) widens its inputs
 * exactly, computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_inoise3_derivf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float x1,
    float y1,
    float z1,
    float *value,
    float *grad);

/**
 * `inoise_inoise4` and its gradient for a shift of the box, as `inoise_inoise2_deriv` (Rust:
 * `Perlin::inoise4_deriv`). Writes the value to `*value` and the gradient to `grad[0..4]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_inoise4_deriv(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double w0,
    double x1,
    double y1,
    double z1,
    double w1,
    double *value,
    double *grad);

/**
 * `inoise_inoise4_deriv` in `float`. The `float` version (suffix `f`) widens its inputs
 * exactly, computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_inoise4_derivf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float w0,
    float x1,
    float y1,
    float z1,
    float w1,
    float *value,
    float *grad);

/* ---- fBm and filtered fBm (box means of fBm) ---- */

/**
 * The fBm `fbm` at `x` (Rust: `Fbm::fbm1`): the sum of its octaves of the noise. NaN if `field`
 * is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_fbm1(const inoise_fbm *field, double x);

/**
 * `inoise_fbm1` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_fbm1f(const inoise_fbm *field, float x);

/**
 * The fBm `fbm` at `(x, y)` (Rust: `Fbm::fbm2`). NaN if `field` is NULL or misaligned, or an
 * input is NaN or +-infinity.
 */
double inoise_fbm2(const inoise_fbm *field, double x, double y);

/**
 * `inoise_fbm2` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_fbm2f(const inoise_fbm *field, float x, float y);

/**
 * The fBm `fbm` at `(x, y, z)` (Rust: `Fbm::fbm3`). NaN if `field` is NULL or misaligned, or an
 * input is NaN or +-infinity.
 */
double inoise_fbm3(const inoise_fbm *field, double x, double y, double z);

/**
 * `inoise_fbm3` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_fbm3f(const inoise_fbm *field, float x, float y, float z);

/**
 * The fBm `fbm` at `(x, y, z, w)` (Rust: `Fbm::fbm4`). NaN if `field` is NULL or misaligned, or
 * an input is NaN or +-infinity.
 */
double inoise_fbm4(const inoise_fbm *field, double x, double y, double z, double w);

/**
 * `inoise_fbm4` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_fbm4f(const inoise_fbm *field, float x, float y, float z, float w);

/**
 * The exact mean of `inoise_fbm1` over `[x0, x1]` (Rust: `Fbm::ifbm1`): each octave's exact
 * mean over the interval scaled by its frequency, so octaves finer than the interval average
 * out by themselves. NaN if `field` is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_ifbm1(const inoise_fbm *field, double x0, double x1);

/**
 * `inoise_ifbm1` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_ifbm1f(const inoise_fbm *field, float x0, float x1);

/**
 * The exact mean of `inoise_fbm2` over the box `[x0, x1] x [y0, y1]` (Rust: `Fbm::ifbm2`):
 * filtered fBm, axes as in `inoise_inoise2`. NaN if `field` is NULL or misaligned, or an input
 * is NaN or +-infinity.
 */
double inoise_ifbm2(const inoise_fbm *field, double x0, double y0, double x1, double y1);

/**
 * `inoise_ifbm2` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_ifbm2f(const inoise_fbm *field, float x0, float y0, float x1, float y1);

/**
 * The exact mean of `inoise_fbm3` over a box (Rust: `Fbm::ifbm3`), axes as in `inoise_inoise2`.
 * NaN if `field` is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_ifbm3(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double x1,
    double y1,
    double z1);

/**
 * `inoise_ifbm3` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_ifbm3f(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float x1,
    float y1,
    float z1);

/**
 * The exact mean of `inoise_fbm4` over a box (Rust: `Fbm::ifbm4`), axes as in `inoise_inoise2`.
 * NaN if `field` is NULL or misaligned, or an input is NaN or +-infinity.
 */
double inoise_ifbm4(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double w0,
    double x1,
    double y1,
    double z1,
    double w1);

/**
 * `inoise_ifbm4` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
float inoise_ifbm4f(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float w0,
    float x1,
    float y1,
    float z1,
    float w1);

/* ---- fBm and filtered fBm with their gradients ---- */

/**
 * `inoise_fbm1` and its derivative: each octave's scaled by its amplitude and frequency (Rust:
 * `Fbm::fbm1_deriv`). Writes the value to `*value` and the gradient to `grad[0..1]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_fbm1_deriv(
    const inoise_fbm *field,
    double x,
    double *value,
    double *grad);

/**
 * `inoise_fbm1_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_fbm1_derivf(const inoise_fbm *field, float x, float *value, float *grad);

/**
 * `inoise_fbm2` and its gradient (Rust: `Fbm::fbm2_deriv`). Writes the value to `*value` and
 * the gradient to `grad[0..2]` (x component first). Each component is NaN where an input is NaN
 * or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_fbm2_deriv(
    const inoise_fbm *field,
    double x,
    double y,
    double *value,
    double *grad);

/**
 * `inoise_fbm2_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_fbm2_derivf(
    const inoise_fbm *field,
    float x,
    float y,
    float *value,
    float *grad);

/**
 * `inoise_fbm3` and its gradient (Rust: `Fbm::fbm3_deriv`). Writes the value to `*value` and
 * the gradient to `grad[0..3]` (x component first). Each component is NaN where an input is NaN
 * or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_fbm3_deriv(
    const inoise_fbm *field,
    double x,
    double y,
    double z,
    double *value,
    double *grad);

/**
 * `inoise_fbm3_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_fbm3_derivf(
    const inoise_fbm *field,
    float x,
    float y,
    float z,
    float *value,
    float *grad);

/**
 * `inoise_fbm4` and its gradient (Rust: `Fbm::fbm4_deriv`). Writes the value to `*value` and
 * the gradient to `grad[0..4]` (x component first). Each component is NaN where an input is NaN
 * or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_fbm4_deriv(
    const inoise_fbm *field,
    double x,
    double y,
    double z,
    double w,
    double *value,
    double *grad);

/**
 * `inoise_fbm4_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_fbm4_derivf(
    const inoise_fbm *field,
    float x,
    float y,
    float z,
    float w,
    float *value,
    float *grad);

/**
 * `inoise_ifbm1` and its derivative for a shift of the interval (Rust: `Fbm::ifbm1_deriv`).
 * Writes the value to `*value` and the gradient to `grad[0..1]` (x component first). Each
 * component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_ifbm1_deriv(
    const inoise_fbm *field,
    double x0,
    double x1,
    double *value,
    double *grad);

/**
 * `inoise_ifbm1_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_ifbm1_derivf(
    const inoise_fbm *field,
    float x0,
    float x1,
    float *value,
    float *grad);

/**
 * `inoise_ifbm2` and its gradient for a shift of the box (Rust: `Fbm::ifbm2_deriv`): the normal
 * of a filtered height field. Writes the value to `*value` and the gradient to `grad[0..2]` (x
 * component first). Each component is NaN where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_ifbm2_deriv(
    const inoise_fbm *field,
    double x0,
    double y0,
    double x1,
    double y1,
    double *value,
    double *grad);

/**
 * `inoise_ifbm2_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_ifbm2_derivf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float x1,
    float y1,
    float *value,
    float *grad);

/**
 * `inoise_ifbm3` and its gradient for a shift of the box (Rust: `Fbm::ifbm3_deriv`). Writes the
 * value to `*value` and the gradient to `grad[0..3]` (x component first). Each component is NaN
 * where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_ifbm3_deriv(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double x1,
    double y1,
    double z1,
    double *value,
    double *grad);

/**
 * `inoise_ifbm3_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_ifbm3_derivf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float x1,
    float y1,
    float z1,
    float *value,
    float *grad);

/**
 * `inoise_ifbm4` and its gradient for a shift of the box (Rust: `Fbm::ifbm4_deriv`). Writes the
 * value to `*value` and the gradient to `grad[0..4]` (x component first). Each component is NaN
 * where an input is NaN or +-infinity.
 *
 * Errors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or
 * `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.
 */
inoise_result inoise_ifbm4_deriv(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double w0,
    double x1,
    double y1,
    double z1,
    double w1,
    double *value,
    double *grad);

/**
 * `inoise_ifbm4_deriv` in `float`. The `float` version (suffix `f`) widens its inputs exactly,
 * computes in double and rounds once: the bits of the Rust function on `f32`.
 */
inoise_result inoise_ifbm4_derivf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float w0,
    float x1,
    float y1,
    float z1,
    float w1,
    float *value,
    float *grad);

/* ---- Pixel footprints ---- */

/**
 * The footprint seen through a pixel's four corners: `corners` holds 8 doubles, the texture
 * points `(x, y)` traced through the pixel's corners in the order `(x0, y0)`, `(x1, y0)`, `(x1,
 * y1)`, `(x0, y1)` of the pixel (either orientation), in lattice cells; the means estimate the
 * mean over the pixel in screen space, the bilinear map of these corners (Rust:
 * `Footprint::from_corners`). Any corners are accepted: non-finite ones make the means NaN,
 * four equal ones give the point value. `max_probes` (1 to `INOISE_MAX_PROBES`;
 * `INOISE_DEFAULT_MAX_PROBES` is the Rust API's default) bounds the box means a mean takes.
 *
 * Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT`, `INOISE_INVALID_PROBES`,
 * `INOISE_OVERLAPPING_BUFFERS` if `*out` overlaps an input; `*out` is then left as it was.
 */
inoise_result inoise_footprint2_from_corners(
    const double *corners,
    uint32_t max_probes,
    inoise_footprint2 *out);

/**
 * The parallelogram `center +- dpdx/2 +- dpdy/2`: a pixel's footprint from its centre's texture
 * coordinates and their screen-space derivatives (GLSL `textureGrad`, OSL `Dx`/`Dy`); each
 * holds 2 doubles, in lattice cells (per pixel for the derivatives). Corner k is `center + sx *
 * 0.5 * dpdx + sy * 0.5 * dpdy` with `(sx, sy)` = (-1, -1), (1, -1), (1, 1), (-1, 1), in double
 * (Rust: `Footprint::from_derivatives`).
 *
 * Errors: as `inoise_footprint2_from_corners`.
 */
inoise_result inoise_footprint2_from_derivatives(
    const double *center,
    const double *dpdx,
    const double *dpdy,
    uint32_t max_probes,
    inoise_footprint2 *out);

/**
 * `inoise_footprint2_from_corners` in 3D: `corners` holds 12 doubles, four `(x, y, z)` points
 * (a surface patch of a solid texture).
 */
inoise_result inoise_footprint3_from_corners(
    const double *corners,
    uint32_t max_probes,
    inoise_footprint3 *out);

/**
 * `inoise_footprint2_from_derivatives` in 3D: `center`, `dpdx` and `dpdy` hold 3 doubles each.
 */
inoise_result inoise_footprint3_from_derivatives(
    const double *center,
    const double *dpdx,
    const double *dpdy,
    uint32_t max_probes,
    inoise_footprint3 *out);

/**
 * The mean of `inoise_noise2` over the pixel whose footprint is `*fp` (Rust:
 * `Perlin::inoise2_footprint`): a weighted sum of at most `fp->max_probes` exact box means; an
 * axis-aligned rectangle gives `inoise_inoise2`'s bits. NaN if a corner is not finite. Written
 * to `*out`.
 *
 * Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT`, `INOISE_INVALID_PROBES`,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps `*fp` (or, with a gradient, the other
 * output); nothing is written.
 */
inoise_result inoise_inoise2_footprint(
    const inoise_perlin *field,
    const inoise_footprint2 *fp,
    double *out);

/**
 * `inoise_inoise2_footprint` and its gradient for a shift of the footprint, to `*value` and
 * `grad[0..2]` (Rust: `Perlin::inoise2_footprint_deriv`).
 *
 * Errors: as `inoise_inoise2_footprint`; nothing is written.
 */
inoise_result inoise_inoise2_footprint_deriv(
    const inoise_perlin *field,
    const inoise_footprint2 *fp,
    double *value,
    double *grad);

/**
 * The mean of `inoise_noise3` over a 3D footprint (Rust: `Perlin::inoise3_footprint`): a patch
 * in an axis plane is cut as in 2D, a tilted one becomes a grid of boxes.
 *
 * Errors: as `inoise_inoise2_footprint`; nothing is written.
 */
inoise_result inoise_inoise3_footprint(
    const inoise_perlin *field,
    const inoise_footprint3 *fp,
    double *out);

/**
 * The mean of the fBm over the pixel whose footprint is `*fp` (Rust: `Fbm::ifbm2_footprint`):
 * filtered fBm, the call a renderer makes per pixel. The probes follow the octaves' cell sizes;
 * an axis-aligned rectangle gives `inoise_ifbm2`'s bits.
 *
 * Errors: as `inoise_inoise2_footprint`; nothing is written.
 */
inoise_result inoise_ifbm2_footprint(
    const inoise_fbm *fbm,
    const inoise_footprint2 *fp,
    double *out);

/**
 * `inoise_ifbm2_footprint` and its gradient, to `*value` and `grad[0..2]`: the normal of a
 * height field filtered over the pixel (Rust: `Fbm::ifbm2_footprint_deriv`).
 *
 * Errors: as `inoise_inoise2_footprint`; nothing is written.
 */
inoise_result inoise_ifbm2_footprint_deriv(
    const inoise_fbm *fbm,
    const inoise_footprint2 *fp,
    double *value,
    double *grad);

/**
 * The mean of the fBm over a 3D footprint (Rust: `Fbm::ifbm3_footprint`).
 *
 * Errors: as `inoise_inoise2_footprint`; nothing is written.
 */
inoise_result inoise_ifbm3_footprint(
    const inoise_fbm *fbm,
    const inoise_footprint3 *fp,
    double *out);

/* ---- Footprint means over arrays ---- */

/**
 * `inoise_inoise2_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len`
 * must be `n`), the probes of neighbouring footprints evaluated together as batches of box
 * means on `inoise_simd_backend()`: the bits of one call per footprint.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps the footprints or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated, `INOISE_INVALID_PROBES` if a
 * footprint's `max_probes` is 0 or above `INOISE_MAX_PROBES`.
 */
inoise_result inoise_inoise2_footprint_batch(
    const inoise_perlin *field,
    const inoise_footprint2 *fps,
    size_t n,
    double *out,
    size_t out_len);

/**
 * `inoise_inoise2_footprint_deriv` of each of the `n` footprints: `values[i]` and `grads[2 * i
 * + axis]` (`values_len` must be `n`, `grads_len` `2 * n`).
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps the footprints or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated, `INOISE_INVALID_PROBES` if a
 * footprint's `max_probes` is 0 or above `INOISE_MAX_PROBES`.
 */
inoise_result inoise_inoise2_footprint_deriv_batch(
    const inoise_perlin *field,
    const inoise_footprint2 *fps,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_inoise3_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len`
 * must be `n`).
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps the footprints or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated, `INOISE_INVALID_PROBES` if a
 * footprint's `max_probes` is 0 or above `INOISE_MAX_PROBES`.
 */
inoise_result inoise_inoise3_footprint_batch(
    const inoise_perlin *field,
    const inoise_footprint3 *fps,
    size_t n,
    double *out,
    size_t out_len);

/**
 * `inoise_ifbm2_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len` must
 * be `n`): a row of pixels in one call, the bits of one call per footprint.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps the footprints or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated, `INOISE_INVALID_PROBES` if a
 * footprint's `max_probes` is 0 or above `INOISE_MAX_PROBES`.
 */
inoise_result inoise_ifbm2_footprint_batch(
    const inoise_fbm *fbm,
    const inoise_footprint2 *fps,
    size_t n,
    double *out,
    size_t out_len);

/**
 * `inoise_ifbm2_footprint_deriv` of each of the `n` footprints: `values[i]` and `grads[2 * i +
 * axis]` (`values_len` must be `n`, `grads_len` `2 * n`).
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps the footprints or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated, `INOISE_INVALID_PROBES` if a
 * footprint's `max_probes` is 0 or above `INOISE_MAX_PROBES`.
 */
inoise_result inoise_ifbm2_footprint_deriv_batch(
    const inoise_fbm *fbm,
    const inoise_footprint2 *fps,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_ifbm3_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len` must
 * be `n`).
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps the footprints or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated, `INOISE_INVALID_PROBES` if a
 * footprint's `max_probes` is 0 or above `INOISE_MAX_PROBES`.
 */
inoise_result inoise_ifbm3_footprint_batch(
    const inoise_fbm *fbm,
    const inoise_footprint3 *fps,
    size_t n,
    double *out,
    size_t out_len);

/* ---- Batches of points ---- */

/**
 * `inoise_noise1` of every point: `points` holds `n` points of 1 coordinates each (`points[1 *
 * i + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be
 * `n`. Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise1_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_noise1_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_noise1_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_noise2` of every point: `points` holds `n` points of 2 coordinates each (`points[2 *
 * i + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be
 * `n`. Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise2_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_noise2_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_noise2_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_noise3` of every point: `points` holds `n` points of 3 coordinates each (`points[3 *
 * i + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be
 * `n`. Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise3_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_noise3_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_noise3_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_noise4` of every point: `points` holds `n` points of 4 coordinates each (`points[4 *
 * i + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be
 * `n`. Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise4_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_noise4_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_noise4_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_fbm1` of every point: `points` holds `n` points of 1 coordinates each (`points[1 * i
 * + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be `n`.
 * Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm1_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_fbm1_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_fbm1_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_fbm2` of every point: `points` holds `n` points of 2 coordinates each (`points[2 * i
 * + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be `n`.
 * Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm2_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_fbm2_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_fbm2_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_fbm3` of every point: `points` holds `n` points of 3 coordinates each (`points[3 * i
 * + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be `n`.
 * Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm3_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_fbm3_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_fbm3_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_fbm4` of every point: `points` holds `n` points of 4 coordinates each (`points[4 * i
 * + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be `n`.
 * Runs on `inoise_simd_backend()`, with the bits of one call per point.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm4_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_fbm4_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_fbm4_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *out,
    size_t out_len);

/* ---- Batches of boxes ---- */

/**
 * `inoise_inoise1` of every box: box `i` spans `lo[1 * i + axis]` to `hi[1 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise1_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_inoise1_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_inoise1_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_inoise2` of every box: box `i` spans `lo[2 * i + axis]` to `hi[2 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise2_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_inoise2_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_inoise2_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_inoise3` of every box: box `i` spans `lo[3 * i + axis]` to `hi[3 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise3_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_inoise3_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_inoise3_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_inoise4` of every box: box `i` spans `lo[4 * i + axis]` to `hi[4 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise4_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_inoise4_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_inoise4_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_ifbm1` of every box: box `i` spans `lo[1 * i + axis]` to `hi[1 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm1_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_ifbm1_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_ifbm1_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_ifbm2` of every box: box `i` spans `lo[2 * i + axis]` to `hi[2 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm2_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_ifbm2_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_ifbm2_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_ifbm3` of every box: box `i` spans `lo[3 * i + axis]` to `hi[3 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm3_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_ifbm3_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_ifbm3_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/**
 * `inoise_ifbm4` of every box: box `i` spans `lo[4 * i + axis]` to `hi[4 * i + axis]` on each
 * axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on
 * `inoise_simd_backend()`, with the bits of one call per box.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm4_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *out,
    size_t out_len);

/** `inoise_ifbm4_batch` in `float` (`out_len` counts floats). */
inoise_result inoise_ifbm4_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *out,
    size_t out_len);

/* ---- Batches of points with gradients ---- */

/**
 * `inoise_noise1_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[1 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `1 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise1_deriv_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_noise1_deriv_batch` in `float`. */
inoise_result inoise_noise1_deriv_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_noise2_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[2 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `2 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise2_deriv_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_noise2_deriv_batch` in `float`. */
inoise_result inoise_noise2_deriv_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_noise3_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[3 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `3 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise3_deriv_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_noise3_deriv_batch` in `float`. */
inoise_result inoise_noise3_deriv_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_noise4_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[4 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `4 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise4_deriv_batch(
    const inoise_perlin *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_noise4_deriv_batch` in `float`. */
inoise_result inoise_noise4_deriv_batchf(
    const inoise_perlin *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_fbm1_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[1 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `1 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm1_deriv_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_fbm1_deriv_batch` in `float`. */
inoise_result inoise_fbm1_deriv_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_fbm2_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[2 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `2 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm2_deriv_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_fbm2_deriv_batch` in `float`. */
inoise_result inoise_fbm2_deriv_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_fbm3_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[3 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `3 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm3_deriv_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_fbm3_deriv_batch` in `float`. */
inoise_result inoise_fbm3_deriv_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_fbm4_deriv` of every point, laid out as in the batch without gradients: `values[i]`
 * receives point `i`'s value and `grads[4 * i + axis]` its gradient; `values_len` must be `n`
 * and `grads_len` `4 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm4_deriv_batch(
    const inoise_fbm *field,
    const double *points,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_fbm4_deriv_batch` in `float`. */
inoise_result inoise_fbm4_deriv_batchf(
    const inoise_fbm *field,
    const float *points,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/* ---- Batches of boxes with gradients ---- */

/**
 * `inoise_inoise1_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[1 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `1 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise1_deriv_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_inoise1_deriv_batch` in `float`. */
inoise_result inoise_inoise1_deriv_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_inoise2_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[2 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `2 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise2_deriv_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_inoise2_deriv_batch` in `float`. */
inoise_result inoise_inoise2_deriv_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_inoise3_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[3 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `3 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise3_deriv_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_inoise3_deriv_batch` in `float`. */
inoise_result inoise_inoise3_deriv_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_inoise4_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[4 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `4 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise4_deriv_batch(
    const inoise_perlin *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_inoise4_deriv_batch` in `float`. */
inoise_result inoise_inoise4_deriv_batchf(
    const inoise_perlin *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_ifbm1_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[1 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `1 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm1_deriv_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_ifbm1_deriv_batch` in `float`. */
inoise_result inoise_ifbm1_deriv_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_ifbm2_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[2 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `2 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm2_deriv_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_ifbm2_deriv_batch` in `float`. */
inoise_result inoise_ifbm2_deriv_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_ifbm3_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[3 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `3 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm3_deriv_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_ifbm3_deriv_batch` in `float`. */
inoise_result inoise_ifbm3_deriv_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_ifbm4_deriv` of every box, laid out as in the batch without gradients: `values[i]`
 * receives box `i`'s mean and `grads[4 * i + axis]` its gradient; `values_len` must be `n` and
 * `grads_len` `4 * n`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm4_deriv_batch(
    const inoise_fbm *field,
    const double *lo,
    const double *hi,
    size_t n,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/** `inoise_ifbm4_deriv_batch` in `float`. */
inoise_result inoise_ifbm4_deriv_batchf(
    const inoise_fbm *field,
    const float *lo,
    const float *hi,
    size_t n,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/* ---- Grids of points and of exact texel means ---- */

/**
 * `inoise_noise2` at every point of a grid into `out` (`out_len` must be `nx * ny`): the bits
 * of one call per point. The grid has `nx` points on the x axis from `x0` by `dx` (and so on):
 * point `(i, j)` is `(x0 + dx * i, y0 + dy * j)`, computed in the grid's type, one
 * multiplication and one addition each, rounded (no fused multiply-add); a negative step runs
 * the axis backwards. Element `i + nx * j` of the output is point (or texel) `(i, j)`: x
 * fastest, a row-major image (`[y][x]`). A grid with a count of 0 has no points and returns at
 * once (its outputs may be NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise2_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *out,
    size_t out_len);

/**
 * `inoise_noise2_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_noise2_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *out,
    size_t out_len);

/**
 * `inoise_noise3` at every point of a grid into `out` (`out_len` must be `nx * ny * nz`): the
 * bits of one call per point. The grid has `nx` points on the x axis from `x0` by `dx` (and so
 * on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j, z0 + dz * k)`, computed in the grid's
 * type, one multiplication and one addition each, rounded (no fused multiply-add); a negative
 * step runs the axis backwards. Element `i + nx * (j + ny * k)` of the output is point (or
 * texel) `(i, j, k)`: x fastest, a row-major volume (`[z][y][x]`). A grid with a count of 0 has
 * no points and returns at once (its outputs may be NULL, with lengths of 0). Runs on
 * `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_noise3_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *out,
    size_t out_len);

/**
 * `inoise_noise3_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_noise3_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *out,
    size_t out_len);

/**
 * The exact mean of `inoise_noise2` over every texel of a grid into `out` (`out_len` must be
 * `nx * ny`): texel `(i, j)` is the box from point `(i, j)` to point `(i + 1, j + 1)`, so
 * neighbouring texels share their edges to the bit. Rows share their sums: within 1e-13 of
 * `inoise_inoise2` of each texel in double (the same bits on every backend and platform), that
 * value or a neighbour in float. The grid has `nx` points on the x axis from `x0` by `dx` (and
 * so on): point `(i, j)` is `(x0 + dx * i, y0 + dy * j)`, computed in the grid's type, one
 * multiplication and one addition each, rounded (no fused multiply-add); a negative step runs
 * the axis backwards. Element `i + nx * j` of the output is point (or texel) `(i, j)`: x
 * fastest, a row-major image (`[y][x]`). A grid with a count of 0 has no points and returns at
 * once (its outputs may be NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise2_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *out,
    size_t out_len);

/**
 * `inoise_inoise2_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_inoise2_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *out,
    size_t out_len);

/**
 * The exact mean of `inoise_noise3` over every texel of a grid into `out` (`out_len` must be
 * `nx * ny * nz`), texels as in `inoise_inoise2_grid`. The grid has `nx` points on the x axis
 * from `x0` by `dx` (and so on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j, z0 + dz *
 * k)`, computed in the grid's type, one multiplication and one addition each, rounded (no fused
 * multiply-add); a negative step runs the axis backwards. Element `i + nx * (j + ny * k)` of
 * the output is point (or texel) `(i, j, k)`: x fastest, a row-major volume (`[z][y][x]`). A
 * grid with a count of 0 has no points and returns at once (its outputs may be NULL, with
 * lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_inoise3_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *out,
    size_t out_len);

/**
 * `inoise_inoise3_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_inoise3_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *out,
    size_t out_len);

/**
 * `inoise_fbm2` at every point of a grid into `out` (`out_len` must be `nx * ny`): the bits of
 * one call per point. The grid has `nx` points on the x axis from `x0` by `dx` (and so on):
 * point `(i, j)` is `(x0 + dx * i, y0 + dy * j)`, computed in the grid's type, one
 * multiplication and one addition each, rounded (no fused multiply-add); a negative step runs
 * the axis backwards. Element `i + nx * j` of the output is point (or texel) `(i, j)`: x
 * fastest, a row-major image (`[y][x]`). A grid with a count of 0 has no points and returns at
 * once (its outputs may be NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm2_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *out,
    size_t out_len);

/**
 * `inoise_fbm2_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_fbm2_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *out,
    size_t out_len);

/**
 * `inoise_fbm3` at every point of a grid into `out` (`out_len` must be `nx * ny * nz`): the
 * bits of one call per point. The grid has `nx` points on the x axis from `x0` by `dx` (and so
 * on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j, z0 + dz * k)`, computed in the grid's
 * type, one multiplication and one addition each, rounded (no fused multiply-add); a negative
 * step runs the axis backwards. Element `i + nx * (j + ny * k)` of the output is point (or
 * texel) `(i, j, k)`: x fastest, a row-major volume (`[z][y][x]`). A grid with a count of 0 has
 * no points and returns at once (its outputs may be NULL, with lengths of 0). Runs on
 * `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_fbm3_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *out,
    size_t out_len);

/**
 * `inoise_fbm3_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_fbm3_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *out,
    size_t out_len);

/**
 * The exact mean of the fBm over every texel of a grid into `out` (`out_len` must be `nx *
 * ny`), texels as in `inoise_inoise2_grid`: a texture without aliasing (within the sum of the
 * amplitudes times 1e-12 of `inoise_ifbm2` per texel). The grid has `nx` points on the x axis
 * from `x0` by `dx` (and so on): point `(i, j)` is `(x0 + dx * i, y0 + dy * j)`, computed in
 * the grid's type, one multiplication and one addition each, rounded (no fused multiply-add); a
 * negative step runs the axis backwards. Element `i + nx * j` of the output is point (or texel)
 * `(i, j)`: x fastest, a row-major image (`[y][x]`). A grid with a count of 0 has no points and
 * returns at once (its outputs may be NULL, with lengths of 0). Runs on
 * `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm2_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *out,
    size_t out_len);

/**
 * `inoise_ifbm2_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_ifbm2_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *out,
    size_t out_len);

/**
 * The exact mean of the fBm over every texel of a 3D grid into `out` (`out_len` must be `nx *
 * ny * nz`), texels as in `inoise_inoise2_grid`. The grid has `nx` points on the x axis from
 * `x0` by `dx` (and so on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j, z0 + dz * k)`,
 * computed in the grid's type, one multiplication and one addition each, rounded (no fused
 * multiply-add); a negative step runs the axis backwards. Element `i + nx * (j + ny * k)` of
 * the output is point (or texel) `(i, j, k)`: x fastest, a row-major volume (`[z][y][x]`). A
 * grid with a count of 0 has no points and returns at once (its outputs may be NULL, with
 * lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_LENGTH_MISMATCH` unless each length is as stated.
 */
inoise_result inoise_ifbm3_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *out,
    size_t out_len);

/**
 * `inoise_ifbm3_grid` in `float`: origin and step are floats and each point's coordinates are
 * computed in `float` (`out_len` counts floats).
 */
inoise_result inoise_ifbm3_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *out,
    size_t out_len);

/* ---- Grids with gradients ---- */

/**
 * `inoise_noise2_deriv` at every point of a grid: `values[p]` and `grads[2 * p + axis]` for
 * element `p` (`values_len` must be `nx * ny`, `grads_len` twice that). The grid has `nx`
 * points on the x axis from `x0` by `dx` (and so on): point `(i, j)` is `(x0 + dx * i, y0 + dy
 * * j)`, computed in the grid's type, one multiplication and one addition each, rounded (no
 * fused multiply-add); a negative step runs the axis backwards. Element `i + nx * j` of the
 * output is point (or texel) `(i, j)`: x fastest, a row-major image (`[y][x]`). A grid with a
 * count of 0 has no points and returns at once (its outputs may be NULL, with lengths of 0).
 * Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_noise2_deriv_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_noise2_deriv_grid` in `float`: origin and step are floats and each point's
 * coordinates are computed in `float`.
 */
inoise_result inoise_noise2_deriv_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_noise3_deriv` at every point of a grid: `values[p]` and `grads[3 * p + axis]`
 * (`values_len` must be `nx * ny * nz`, `grads_len` three times that). The grid has `nx` points
 * on the x axis from `x0` by `dx` (and so on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j,
 * z0 + dz * k)`, computed in the grid's type, one multiplication and one addition each, rounded
 * (no fused multiply-add); a negative step runs the axis backwards. Element `i + nx * (j + ny *
 * k)` of the output is point (or texel) `(i, j, k)`: x fastest, a row-major volume
 * (`[z][y][x]`). A grid with a count of 0 has no points and returns at once (its outputs may be
 * NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_noise3_deriv_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_noise3_deriv_grid` in `float`: origin and step are floats and each point's
 * coordinates are computed in `float`.
 */
inoise_result inoise_noise3_deriv_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_inoise2_deriv` of every texel of a grid (texels as in `inoise_inoise2_grid`):
 * `values[p]` and `grads[2 * p + axis]` (`values_len` must be `nx * ny`, `grads_len` twice
 * that). The grid has `nx` points on the x axis from `x0` by `dx` (and so on): point `(i, j)`
 * is `(x0 + dx * i, y0 + dy * j)`, computed in the grid's type, one multiplication and one
 * addition each, rounded (no fused multiply-add); a negative step runs the axis backwards.
 * Element `i + nx * j` of the output is point (or texel) `(i, j)`: x fastest, a row-major image
 * (`[y][x]`). A grid with a count of 0 has no points and returns at once (its outputs may be
 * NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_inoise2_deriv_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_inoise2_deriv_grid` in `float`: origin and step are floats and each point's
 * coordinates are computed in `float`.
 */
inoise_result inoise_inoise2_deriv_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_inoise3_deriv` of every texel of a grid: `values[p]` and `grads[3 * p + axis]`
 * (`values_len` must be `nx * ny * nz`, `grads_len` three times that). The grid has `nx` points
 * on the x axis from `x0` by `dx` (and so on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j,
 * z0 + dz * k)`, computed in the grid's type, one multiplication and one addition each, rounded
 * (no fused multiply-add); a negative step runs the axis backwards. Element `i + nx * (j + ny *
 * k)` of the output is point (or texel) `(i, j, k)`: x fastest, a row-major volume
 * (`[z][y][x]`). A grid with a count of 0 has no points and returns at once (its outputs may be
 * NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_inoise3_deriv_grid(
    const inoise_perlin *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_inoise3_deriv_grid` in `float`: origin and step are floats and each point's
 * coordinates are computed in `float`.
 */
inoise_result inoise_inoise3_deriv_gridf(
    const inoise_perlin *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_fbm2_deriv` at every point of a grid: `values[p]` and `grads[2 * p + axis]`
 * (`values_len` must be `nx * ny`, `grads_len` twice that). The grid has `nx` points on the x
 * axis from `x0` by `dx` (and so on): point `(i, j)` is `(x0 + dx * i, y0 + dy * j)`, computed
 * in the grid's type, one multiplication and one addition each, rounded (no fused
 * multiply-add); a negative step runs the axis backwards. Element `i + nx * j` of the output is
 * point (or texel) `(i, j)`: x fastest, a row-major image (`[y][x]`). A grid with a count of 0
 * has no points and returns at once (its outputs may be NULL, with lengths of 0). Runs on
 * `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_fbm2_deriv_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_fbm2_deriv_grid` in `float`: origin and step are floats and each point's coordinates
 * are computed in `float`.
 */
inoise_result inoise_fbm2_deriv_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_fbm3_deriv` at every point of a grid: `values[p]` and `grads[3 * p + axis]`
 * (`values_len` must be `nx * ny * nz`, `grads_len` three times that). The grid has `nx` points
 * on the x axis from `x0` by `dx` (and so on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j,
 * z0 + dz * k)`, computed in the grid's type, one multiplication and one addition each, rounded
 * (no fused multiply-add); a negative step runs the axis backwards. Element `i + nx * (j + ny *
 * k)` of the output is point (or texel) `(i, j, k)`: x fastest, a row-major volume
 * (`[z][y][x]`). A grid with a count of 0 has no points and returns at once (its outputs may be
 * NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_fbm3_deriv_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_fbm3_deriv_grid` in `float`: origin and step are floats and each point's coordinates
 * are computed in `float`.
 */
inoise_result inoise_fbm3_deriv_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_ifbm2_deriv` of every texel of a grid: `values[p]` and `grads[2 * p + axis]`
 * (`values_len` must be `nx * ny`, `grads_len` twice that). The grid has `nx` points on the x
 * axis from `x0` by `dx` (and so on): point `(i, j)` is `(x0 + dx * i, y0 + dy * j)`, computed
 * in the grid's type, one multiplication and one addition each, rounded (no fused
 * multiply-add); a negative step runs the axis backwards. Element `i + nx * j` of the output is
 * point (or texel) `(i, j)`: x fastest, a row-major image (`[y][x]`). A grid with a count of 0
 * has no points and returns at once (its outputs may be NULL, with lengths of 0). Runs on
 * `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_ifbm2_deriv_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double dx,
    double dy,
    size_t nx,
    size_t ny,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_ifbm2_deriv_grid` in `float`: origin and step are floats and each point's coordinates
 * are computed in `float`.
 */
inoise_result inoise_ifbm2_deriv_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float dx,
    float dy,
    size_t nx,
    size_t ny,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

/**
 * `inoise_ifbm3_deriv` of every texel of a grid: `values[p]` and `grads[3 * p + axis]`
 * (`values_len` must be `nx * ny * nz`, `grads_len` three times that). The grid has `nx` points
 * on the x axis from `x0` by `dx` (and so on): point `(i, j, k)` is `(x0 + dx * i, y0 + dy * j,
 * z0 + dz * k)`, computed in the grid's type, one multiplication and one addition each, rounded
 * (no fused multiply-add); a negative step runs the axis backwards. Element `i + nx * (j + ny *
 * k)` of the output is point (or texel) `(i, j, k)`: x fastest, a row-major volume
 * (`[z][y][x]`). A grid with a count of 0 has no points and returns at once (its outputs may be
 * NULL, with lengths of 0). Runs on `inoise_simd_backend()`.
 *
 * Errors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT`
 * for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or
 * +-infinity, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows,
 * `INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, `INOISE_LENGTH_MISMATCH` unless each
 * length is as stated.
 */
inoise_result inoise_ifbm3_deriv_grid(
    const inoise_fbm *field,
    double x0,
    double y0,
    double z0,
    double dx,
    double dy,
    double dz,
    size_t nx,
    size_t ny,
    size_t nz,
    double *values,
    size_t values_len,
    double *grads,
    size_t grads_len);

/**
 * `inoise_ifbm3_deriv_grid` in `float`: origin and step are floats and each point's coordinates
 * are computed in `float`.
 */
inoise_result inoise_ifbm3_deriv_gridf(
    const inoise_fbm *field,
    float x0,
    float y0,
    float z0,
    float dx,
    float dy,
    float dz,
    size_t nx,
    size_t ny,
    size_t nz,
    float *values,
    size_t values_len,
    float *grads,
    size_t grads_len);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* INOISE_H */
