/*
 * The binding vectors (tests/suite/binding_vectors.rs writes them; the format is in its doc
 * comment), checked through the C ABI: every record's outputs must be the Rust API's bits (or
 * NaN where those are NaN), and every value function of the header must have records.
 *
 * Usage: vectors FILE      check every record of FILE
 *        vectors --list    print the functions this program checks, one per line
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "inoise.h"

/* Every value function of the header: X(kind, name, handle, type, scalar inputs, dimension). */
#define FUNCTIONS(X) \
    X(VAL, inoise_noise1, perlin, double, 1, 1) \
    X(VAL, inoise_inoise1, perlin, double, 2, 1) \
    X(DER, inoise_noise1_deriv, perlin, double, 1, 1) \
    X(DER, inoise_inoise1_deriv, perlin, double, 2, 1) \
    X(PBATCH, inoise_noise1_batch, perlin, double, 1, 1) \
    X(BBATCH, inoise_inoise1_batch, perlin, double, 1, 1) \
    X(PDBATCH, inoise_noise1_deriv_batch, perlin, double, 1, 1) \
    X(BDBATCH, inoise_inoise1_deriv_batch, perlin, double, 1, 1) \
    X(VAL, inoise_noise1f, perlin, float, 1, 1) \
    X(VAL, inoise_inoise1f, perlin, float, 2, 1) \
    X(DER, inoise_noise1_derivf, perlin, float, 1, 1) \
    X(DER, inoise_inoise1_derivf, perlin, float, 2, 1) \
    X(PBATCH, inoise_noise1_batchf, perlin, float, 1, 1) \
    X(BBATCH, inoise_inoise1_batchf, perlin, float, 1, 1) \
    X(PDBATCH, inoise_noise1_deriv_batchf, perlin, float, 1, 1) \
    X(BDBATCH, inoise_inoise1_deriv_batchf, perlin, float, 1, 1) \
    X(VAL, inoise_noise2, perlin, double, 2, 2) \
    X(VAL, inoise_inoise2, perlin, double, 4, 2) \
    X(DER, inoise_noise2_deriv, perlin, double, 2, 2) \
    X(DER, inoise_inoise2_deriv, perlin, double, 4, 2) \
    X(PBATCH, inoise_noise2_batch, perlin, double, 2, 2) \
    X(BBATCH, inoise_inoise2_batch, perlin, double, 2, 2) \
    X(PDBATCH, inoise_noise2_deriv_batch, perlin, double, 2, 2) \
    X(BDBATCH, inoise_inoise2_deriv_batch, perlin, double, 2, 2) \
    X(VAL, inoise_noise2f, perlin, float, 2, 2) \
    X(VAL, inoise_inoise2f, perlin, float, 4, 2) \
    X(DER, inoise_noise2_derivf, perlin, float, 2, 2) \
    X(DER, inoise_inoise2_derivf, perlin, float, 4, 2) \
    X(PBATCH, inoise_noise2_batchf, perlin, float, 2, 2) \
    X(BBATCH, inoise_inoise2_batchf, perlin, float, 2, 2) \
    X(PDBATCH, inoise_noise2_deriv_batchf, perlin, float, 2, 2) \
    X(BDBATCH, inoise_inoise2_deriv_batchf, perlin, float, 2, 2) \
    X(VAL, inoise_noise3, perlin, double, 3, 3) \
    X(VAL, inoise_inoise3, perlin, double, 6, 3) \
    X(DER, inoise_noise3_deriv, perlin, double, 3, 3) \
    X(DER, inoise_inoise3_deriv, perlin, double, 6, 3) \
    X(PBATCH, inoise_noise3_batch, perlin, double, 3, 3) \
    X(BBATCH, inoise_inoise3_batch, perlin, double, 3, 3) \
    X(PDBATCH, inoise_noise3_deriv_batch, perlin, double, 3, 3) \
    X(BDBATCH, inoise_inoise3_deriv_batch, perlin, double, 3, 3) \
    X(VAL, inoise_noise3f, perlin, float, 3, 3) \
    X(VAL, inoise_inoise3f, perlin, float, 6, 3) \
    X(DER, inoise_noise3_derivf, perlin, float, 3, 3) \
    X(DER, inoise_inoise3_derivf, perlin, float, 6, 3) \
    X(PBATCH, inoise_noise3_batchf, perlin, float, 3, 3) \
    X(BBATCH, inoise_inoise3_batchf, perlin, float, 3, 3) \
    X(PDBATCH, inoise_noise3_deriv_batchf, perlin, float, 3, 3) \
    X(BDBATCH, inoise_inoise3_deriv_batchf, perlin, float, 3, 3) \
    X(VAL, inoise_noise4, perlin, double, 4, 4) \
    X(VAL, inoise_inoise4, perlin, double, 8, 4) \
    X(DER, inoise_noise4_deriv, perlin, double, 4, 4) \
    X(DER, inoise_inoise4_deriv, perlin, double, 8, 4) \
    X(PBATCH, inoise_noise4_batch, perlin, double, 4, 4) \
    X(BBATCH, inoise_inoise4_batch, perlin, double, 4, 4) \
    X(PDBATCH, inoise_noise4_deriv_batch, perlin, double, 4, 4) \
    X(BDBATCH, inoise_inoise4_deriv_batch, perlin, double, 4, 4) \
    X(VAL, inoise_noise4f, perlin, float, 4, 4) \
    X(VAL, inoise_inoise4f, perlin, float, 8, 4) \
    X(DER, inoise_noise4_derivf, perlin, float, 4, 4) \
    X(DER, inoise_inoise4_derivf, perlin, float, 8, 4) \
    X(PBATCH, inoise_noise4_batchf, perlin, float, 4, 4) \
    X(BBATCH, inoise_inoise4_batchf, perlin, float, 4, 4) \
    X(PDBATCH, inoise_noise4_deriv_batchf, perlin, float, 4, 4) \
    X(BDBATCH, inoise_inoise4_deriv_batchf, perlin, float, 4, 4) \
    X(GRID2, inoise_noise2_grid, perlin, double, 2, 2) \
    X(GDER2, inoise_noise2_deriv_grid, perlin, double, 2, 2) \
    X(GRID2, inoise_inoise2_grid, perlin, double, 2, 2) \
    X(GDER2, inoise_inoise2_deriv_grid, perlin, double, 2, 2) \
    X(GRID2, inoise_noise2_gridf, perlin, float, 2, 2) \
    X(GDER2, inoise_noise2_deriv_gridf, perlin, float, 2, 2) \
    X(GRID2, inoise_inoise2_gridf, perlin, float, 2, 2) \
    X(GDER2, inoise_inoise2_deriv_gridf, perlin, float, 2, 2) \
    X(GRID3, inoise_noise3_grid, perlin, double, 3, 3) \
    X(GDER3, inoise_noise3_deriv_grid, perlin, double, 3, 3) \
    X(GRID3, inoise_inoise3_grid, perlin, double, 3, 3) \
    X(GDER3, inoise_inoise3_deriv_grid, perlin, double, 3, 3) \
    X(GRID3, inoise_noise3_gridf, perlin, float, 3, 3) \
    X(GDER3, inoise_noise3_deriv_gridf, perlin, float, 3, 3) \
    X(GRID3, inoise_inoise3_gridf, perlin, float, 3, 3) \
    X(GDER3, inoise_inoise3_deriv_gridf, perlin, float, 3, 3) \
    X(VAL, inoise_fbm1, fbm, double, 1, 1) \
    X(VAL, inoise_ifbm1, fbm, double, 2, 1) \
    X(DER, inoise_fbm1_deriv, fbm, double, 1, 1) \
    X(DER, inoise_ifbm1_deriv, fbm, double, 2, 1) \
    X(PBATCH, inoise_fbm1_batch, fbm, double, 1, 1) \
    X(BBATCH, inoise_ifbm1_batch, fbm, double, 1, 1) \
    X(PDBATCH, inoise_fbm1_deriv_batch, fbm, double, 1, 1) \
    X(BDBATCH, inoise_ifbm1_deriv_batch, fbm, double, 1, 1) \
    X(VAL, inoise_fbm1f, fbm, float, 1, 1) \
    X(VAL, inoise_ifbm1f, fbm, float, 2, 1) \
    X(DER, inoise_fbm1_derivf, fbm, float, 1, 1) \
    X(DER, inoise_ifbm1_derivf, fbm, float, 2, 1) \
    X(PBATCH, inoise_fbm1_batchf, fbm, float, 1, 1) \
    X(BBATCH, inoise_ifbm1_batchf, fbm, float, 1, 1) \
    X(PDBATCH, inoise_fbm1_deriv_batchf, fbm, float, 1, 1) \
    X(BDBATCH, inoise_ifbm1_deriv_batchf, fbm, float, 1, 1) \
    X(VAL, inoise_fbm2, fbm, double, 2, 2) \
    X(VAL, inoise_ifbm2, fbm, double, 4, 2) \
    X(DER, inoise_fbm2_deriv, fbm, double, 2, 2) \
    X(DER, inoise_ifbm2_deriv, fbm, double, 4, 2) \
    X(PBATCH, inoise_fbm2_batch, fbm, double, 2, 2) \
    X(BBATCH, inoise_ifbm2_batch, fbm, double, 2, 2) \
    X(PDBATCH, inoise_fbm2_deriv_batch, fbm, double, 2, 2) \
    X(BDBATCH, inoise_ifbm2_deriv_batch, fbm, double, 2, 2) \
    X(VAL, inoise_fbm2f, fbm, float, 2, 2) \
    X(VAL, inoise_ifbm2f, fbm, float, 4, 2) \
    X(DER, inoise_fbm2_derivf, fbm, float, 2, 2) \
    X(DER, inoise_ifbm2_derivf, fbm, float, 4, 2) \
    X(PBATCH, inoise_fbm2_batchf, fbm, float, 2, 2) \
    X(BBATCH, inoise_ifbm2_batchf, fbm, float, 2, 2) \
    X(PDBATCH, inoise_fbm2_deriv_batchf, fbm, float, 2, 2) \
    X(BDBATCH, inoise_ifbm2_deriv_batchf, fbm, float, 2, 2) \
    X(VAL, inoise_fbm3, fbm, double, 3, 3) \
    X(VAL, inoise_ifbm3, fbm, double, 6, 3) \
    X(DER, inoise_fbm3_deriv, fbm, double, 3, 3) \
    X(DER, inoise_ifbm3_deriv, fbm, double, 6, 3) \
    X(PBATCH, inoise_fbm3_batch, fbm, double, 3, 3) \
    X(BBATCH, inoise_ifbm3_batch, fbm, double, 3, 3) \
    X(PDBATCH, inoise_fbm3_deriv_batch, fbm, double, 3, 3) \
    X(BDBATCH, inoise_ifbm3_deriv_batch, fbm, double, 3, 3) \
    X(VAL, inoise_fbm3f, fbm, float, 3, 3) \
    X(VAL, inoise_ifbm3f, fbm, float, 6, 3) \
    X(DER, inoise_fbm3_derivf, fbm, float, 3, 3) \
    X(DER, inoise_ifbm3_derivf, fbm, float, 6, 3) \
    X(PBATCH, inoise_fbm3_batchf, fbm, float, 3, 3) \
    X(BBATCH, inoise_ifbm3_batchf, fbm, float, 3, 3) \
    X(PDBATCH, inoise_fbm3_deriv_batchf, fbm, float, 3, 3) \
    X(BDBATCH, inoise_ifbm3_deriv_batchf, fbm, float, 3, 3) \
    X(VAL, inoise_fbm4, fbm, double, 4, 4) \
    X(VAL, inoise_ifbm4, fbm, double, 8, 4) \
    X(DER, inoise_fbm4_deriv, fbm, double, 4, 4) \
    X(DER, inoise_ifbm4_deriv, fbm, double, 8, 4) \
    X(PBATCH, inoise_fbm4_batch, fbm, double, 4, 4) \
    X(BBATCH, inoise_ifbm4_batch, fbm, double, 4, 4) \
    X(PDBATCH, inoise_fbm4_deriv_batch, fbm, double, 4, 4) \
    X(BDBATCH, inoise_ifbm4_deriv_batch, fbm, double, 4, 4) \
    X(VAL, inoise_fbm4f, fbm, float, 4, 4) \
    X(VAL, inoise_ifbm4f, fbm, float, 8, 4) \
    X(DER, inoise_fbm4_derivf, fbm, float, 4, 4) \
    X(DER, inoise_ifbm4_derivf, fbm, float, 8, 4) \
    X(PBATCH, inoise_fbm4_batchf, fbm, float, 4, 4) \
    X(BBATCH, inoise_ifbm4_batchf, fbm, float, 4, 4) \
    X(PDBATCH, inoise_fbm4_deriv_batchf, fbm, float, 4, 4) \
    X(BDBATCH, inoise_ifbm4_deriv_batchf, fbm, float, 4, 4) \
    X(GRID2, inoise_fbm2_grid, fbm, double, 2, 2) \
    X(GDER2, inoise_fbm2_deriv_grid, fbm, double, 2, 2) \
    X(GRID2, inoise_ifbm2_grid, fbm, double, 2, 2) \
    X(GDER2, inoise_ifbm2_deriv_grid, fbm, double, 2, 2) \
    X(GRID2, inoise_fbm2_gridf, fbm, float, 2, 2) \
    X(GDER2, inoise_fbm2_deriv_gridf, fbm, float, 2, 2) \
    X(GRID2, inoise_ifbm2_gridf, fbm, float, 2, 2) \
    X(GDER2, inoise_ifbm2_deriv_gridf, fbm, float, 2, 2) \
    X(GRID3, inoise_fbm3_grid, fbm, double, 3, 3) \
    X(GDER3, inoise_fbm3_deriv_grid, fbm, double, 3, 3) \
    X(GRID3, inoise_ifbm3_grid, fbm, double, 3, 3) \
    X(GDER3, inoise_ifbm3_deriv_grid, fbm, double, 3, 3) \
    X(GRID3, inoise_fbm3_gridf, fbm, float, 3, 3) \
    X(GDER3, inoise_fbm3_deriv_gridf, fbm, float, 3, 3) \
    X(GRID3, inoise_ifbm3_gridf, fbm, float, 3, 3) \
    X(GDER3, inoise_ifbm3_deriv_gridf, fbm, float, 3, 3) \
    X(FCORNERS, inoise_footprint2_from_corners, none, double, 2, 2) \
    X(FDERIVS, inoise_footprint2_from_derivatives, none, double, 2, 2) \
    X(FCORNERS, inoise_footprint3_from_corners, none, double, 3, 3) \
    X(FDERIVS, inoise_footprint3_from_derivatives, none, double, 3, 3) \
    X(FMEAN, inoise_inoise2_footprint, perlin, double, 2, 2) \
    X(FMEAN, inoise_inoise3_footprint, perlin, double, 3, 3) \
    X(FDER, inoise_inoise2_footprint_deriv, perlin, double, 2, 2) \
    X(FBATCH, inoise_inoise2_footprint_batch, perlin, double, 2, 2) \
    X(FBATCH, inoise_inoise3_footprint_batch, perlin, double, 3, 3) \
    X(FDBATCH, inoise_inoise2_footprint_deriv_batch, perlin, double, 2, 2) \
    X(FMEAN, inoise_ifbm2_footprint, fbm, double, 2, 2) \
    X(FMEAN, inoise_ifbm3_footprint, fbm, double, 3, 3) \
    X(FDER, inoise_ifbm2_footprint_deriv, fbm, double, 2, 2) \
    X(FBATCH, inoise_ifbm2_footprint_batch, fbm, double, 2, 2) \
    X(FBATCH, inoise_ifbm3_footprint_batch, fbm, double, 3, 3) \
    X(FDBATCH, inoise_ifbm2_footprint_deriv_batch, fbm, double, 2, 2)

enum { MAX_TOKENS = 1 << 16 };

typedef struct record {
    const char *line; /* for messages */
    char name[96];
    const char *field;
    int f32;
    uint64_t in[MAX_TOKENS];
    int in_wide[MAX_TOKENS]; /* 2: f64 bits, 1: f32 bits, 0: integer */
    size_t nin;
    uint64_t out[MAX_TOKENS];
    int out_wide[MAX_TOKENS];
    size_t nout;
} record;

static double to_double(uint64_t bits) {
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
}

static float to_float(uint64_t bits) {
    uint32_t b = (uint32_t)bits;
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static uint64_t bits_double(double d) {
    uint64_t b;
    memcpy(&b, &d, sizeof b);
    return b;
}

static uint64_t bits_float(float f) {
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

#define CONV_double to_double
#define CONV_float to_float
#define BITS_double bits_double
#define BITS_float bits_float

/* An input coordinate of record r, as the function's type. */
#define IN(T, i) CONV_##T(r->in[i])

/* ---- Fields, built once per spec ---- */

typedef struct field {
    char spec[1024];
    inoise_perlin *perlin;
    inoise_fbm *fbm;
    struct field *next;
} field;

static field *fields;

static int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

/* The field of a spec: base[/period:a:b:c:d][/fbm:octaves:lacunarity:gain]. */
static field *field_of(const char *spec) {
    field *f;
    char buf[1024], *part, *save = NULL;
    for (f = fields; f; f = f->next)
        if (strcmp(f->spec, spec) == 0) return f;
    f = calloc(1, sizeof *f);
    if (!f || strlen(spec) >= sizeof buf) return NULL;
    strcpy(f->spec, spec);
    strcpy(buf, spec);
    for (part = strtok_r(buf, "/", &save); part; part = strtok_r(NULL, "/", &save)) {
        inoise_perlin *next = NULL;
        if (strcmp(part, "improved") == 0) {
            f->perlin = inoise_perlin_improved();
        } else if (strcmp(part, "classic") == 0) {
            f->perlin = inoise_perlin_classic();
        } else if (strncmp(part, "seeded:", 7) == 0) {
            f->perlin = inoise_perlin_seeded(strtoull(part + 7, NULL, 10));
        } else if (strncmp(part, "perm:", 5) == 0) {
            uint8_t table[256];
            size_t i;
            if (strlen(part + 5) != 512) return NULL;
            for (i = 0; i < 256; i++)
                table[i] = (uint8_t)(hex_digit(part[5 + 2 * i]) * 16 + hex_digit(part[6 + 2 * i]));
            if (inoise_perlin_from_permutation(table, 256, &f->perlin) != INOISE_OK) return NULL;
        } else if (strncmp(part, "period:", 7) == 0) {
            unsigned p[4];
            if (sscanf(part + 7, "%u:%u:%u:%u", &p[0], &p[1], &p[2], &p[3]) != 4) return NULL;
            if (inoise_perlin_with_period(f->perlin, (uint16_t)p[0], (uint16_t)p[1], (uint16_t)p[2],
                                          (uint16_t)p[3], &next) != INOISE_OK)
                return NULL;
            inoise_perlin_free(f->perlin);
            f->perlin = next;
        } else if (strncmp(part, "fbm:", 4) == 0) {
            char *end;
            unsigned long octaves = strtoul(part + 4, &end, 10);
            uint64_t lacunarity = strtoull(end + 1, &end, 0);
            uint64_t gain = strtoull(end + 1, &end, 0);
            if (inoise_fbm_new(f->perlin, (uint32_t)octaves, to_double(lacunarity), to_double(gain), &f->fbm) !=
                INOISE_OK)
                return NULL;
        } else {
            return NULL;
        }
    }
    f->next = fields;
    fields = f;
    return f;
}

static const inoise_perlin *get_perlin(const record *r) {
    field *f = field_of(r->field);
    return f ? f->perlin : NULL;
}

static const inoise_fbm *get_fbm(const record *r) {
    field *f = field_of(r->field);
    return f ? f->fbm : NULL;
}

static const void *get_none(const record *r) {
    (void)r;
    return "";
}

/* ---- Comparison ---- */

static void print_tokens(const uint64_t *t, const int *wide, size_t n) {
    size_t i;
    for (i = 0; i < n && i < 24; i++) {
        if (wide[i] == 2)
            fprintf(stderr, " %.17g (0x%016" PRIx64 ")", to_double(t[i]), t[i]);
        else if (wide[i] == 1)
            fprintf(stderr, " %.9g (0x%08" PRIx32 ")", (double)to_float(t[i]), (uint32_t)t[i]);
        else
            fprintf(stderr, " %" PRIu64, t[i]);
    }
    if (n > 24) fprintf(stderr, " ... (%zu tokens)", n);
}

/* Whether got[k] (bits of width wide) matches want: equal bits, or both NaN. */
static int matches(uint64_t got, uint64_t want, int wide) {
    if (got == want) return 1;
    if (wide == 2) return to_double(got) != to_double(got) && to_double(want) != to_double(want);
    if (wide == 1) return to_float(got) != to_float(got) && to_float(want) != to_float(want);
    return 0;
}

static int fail(const record *r, const char *why, size_t k, uint64_t got) {
    fprintf(stderr, "FAIL %s on %s (%s): %s", r->name, r->field, r->f32 ? "f32" : "f64", why);
    if (k < r->nout) {
        fprintf(stderr, " at output %zu: got 0x%016" PRIx64 ", want", k, got);
        print_tokens(&r->out[k], &r->out_wide[k], 1);
    }
    fprintf(stderr, "\n  inputs:");
    print_tokens(r->in, r->in_wide, r->nin);
    fprintf(stderr, "\n");
    return 0;
}

/* Checks the `count` outputs in got (bits) against the record's. */
static int check(const record *r, const uint64_t *got, size_t count) {
    size_t k;
    if (count != r->nout) return fail(r, "wrong number of outputs", (size_t)-1, 0);
    for (k = 0; k < count; k++)
        if (!matches(got[k], r->out[k], r->out_wide[k])) return fail(r, "different bits", k, got[k]);
    return 1;
}

static uint64_t got[MAX_TOKENS];

/* ---- One runner per kind of function ---- */

#define A1(T) IN(T, 0)
#define A2(T) A1(T), IN(T, 1)
#define A3(T) A2(T), IN(T, 2)
#define A4(T) A3(T), IN(T, 3)
#define A5(T) A4(T), IN(T, 4)
#define A6(T) A5(T), IN(T, 5)
#define A7(T) A6(T), IN(T, 6)
#define A8(T) A7(T), IN(T, 7)

#define VAL(name, H, T, K, D)                                  \
    static int run_##name(const record *r) {                   \
        T v = name(get_##H(r), A##K(T));                       \
        got[0] = BITS_##T(v);                                  \
        return check(r, got, 1);                               \
    }

#define DER(name, H, T, K, D)                                  \
    static int run_##name(const record *r) {                   \
        T v, g[D];                                             \
        size_t k;                                              \
        if (name(get_##H(r), A##K(T), &v, g) != INOISE_OK)     \
            return fail(r, "not INOISE_OK", (size_t)-1, 0);    \
        got[0] = BITS_##T(v);                                  \
        for (k = 0; k < D; k++) got[1 + k] = BITS_##T(g[k]);   \
        return check(r, got, 1 + D);                           \
    }

/* The n elements of D coordinates from input token `first` on, as T. */
#define ARRAY(T, first, count, dst)                                      \
    do {                                                                 \
        size_t i_;                                                       \
        for (i_ = 0; i_ < (count); i_++) (dst)[i_] = IN(T, (first) + i_); \
    } while (0)

#define PBATCH(name, H, T, K, D)                                           \
    static int run_##name(const record *r) {                               \
        size_t n = (size_t)r->in[0], k;                                    \
        T *p = malloc(sizeof(T) * (n * D + 1)), *out = malloc(sizeof(T) * (n + 1)); \
        int ok;                                                            \
        ARRAY(T, 1, n * D, p);                                             \
        ok = name(get_##H(r), p, n, out, n) == INOISE_OK;                  \
        for (k = 0; k < n; k++) got[k] = BITS_##T(out[k]);                 \
        ok = ok ? check(r, got, n) : fail(r, "not INOISE_OK", (size_t)-1, 0); \
        free(p);                                                           \
        free(out);                                                         \
        return ok;                                                         \
    }

#define BBATCH(name, H, T, K, D)                                           \
    static int run_##name(const record *r) {                               \
        size_t n = (size_t)r->in[0], k;                                    \
        T *lo = malloc(sizeof(T) * (n * D + 1)), *hi = malloc(sizeof(T) * (n * D + 1)); \
        T *out = malloc(sizeof(T) * (n + 1));                              \
        int ok;                                                            \
        ARRAY(T, 1, n * D, lo);                                            \
        ARRAY(T, 1 + n * D, n * D, hi);                                    \
        ok = name(get_##H(r), lo, hi, n, out, n) == INOISE_OK;             \
        for (k = 0; k < n; k++) got[k] = BITS_##T(out[k]);                 \
        ok = ok ? check(r, got, n) : fail(r, "not INOISE_OK", (size_t)-1, 0); \
        free(lo);                                                          \
        free(hi);                                                          \
        free(out);                                                         \
        return ok;                                                         \
    }

#define PDBATCH(name, H, T, K, D)                                          \
    static int run_##name(const record *r) {                               \
        size_t n = (size_t)r->in[0], k;                                    \
        T *p = malloc(sizeof(T) * (n * D + 1)), *v = malloc(sizeof(T) * (n + 1)); \
        T *g = malloc(sizeof(T) * (n * D + 1));                            \
        int ok;                                                            \
        ARRAY(T, 1, n * D, p);                                             \
        ok = name(get_##H(r), p, n, v, n, g, n * D) == INOISE_OK;          \
        for (k = 0; k < n; k++) got[k] = BITS_##T(v[k]);                   \
        for (k = 0; k < n * D; k++) got[n + k] = BITS_##T(g[k]);           \
        ok = ok ? check(r, got, n + n * D) : fail(r, "not INOISE_OK", (size_t)-1, 0); \
        free(p);                                                           \
        free(v);                                                           \
        free(g);                                                           \
        return ok;                                                         \
    }

#define BDBATCH(name, H, T, K, D)                                          \
    static int run_##name(const record *r) {                               \
        size_t n = (size_t)r->in[0], k;                                    \
        T *lo = malloc(sizeof(T) * (n * D + 1)), *hi = malloc(sizeof(T) * (n * D + 1)); \
        T *v = malloc(sizeof(T) * (n + 1)), *g = malloc(sizeof(T) * (n * D + 1)); \
        int ok;                                                            \
        ARRAY(T, 1, n * D, lo);                                            \
        ARRAY(T, 1 + n * D, n * D, hi);                                    \
        ok = name(get_##H(r), lo, hi, n, v, n, g, n * D) == INOISE_OK;     \
        for (k = 0; k < n; k++) got[k] = BITS_##T(v[k]);                   \
        for (k = 0; k < n * D; k++) got[n + k] = BITS_##T(g[k]);           \
        ok = ok ? check(r, got, n + n * D) : fail(r, "not INOISE_OK", (size_t)-1, 0); \
        free(lo);                                                          \
        free(hi);                                                          \
        free(v);                                                           \
        free(g);                                                           \
        return ok;                                                         \
    }

/* Grids: origin and step as T, then the counts. */
#define GRID2(name, H, T, K, D)                                                               \
    static int run_##name(const record *r) {                                                  \
        size_t nx = (size_t)r->in[4], ny = (size_t)r->in[5], len = nx * ny, k;                \
        T *out = malloc(sizeof(T) * (len + 1));                                               \
        int ok = name(get_##H(r), IN(T, 0), IN(T, 1), IN(T, 2), IN(T, 3), nx, ny, out, len) == INOISE_OK; \
        for (k = 0; k < len; k++) got[k] = BITS_##T(out[k]);                                  \
        ok = ok ? check(r, got, len) : fail(r, "not INOISE_OK", (size_t)-1, 0);               \
        free(out);                                                                            \
        return ok;                                                                            \
    }

#define GRID3(name, H, T, K, D)                                                               \
    static int run_##name(const record *r) {                                                  \
        size_t nx = (size_t)r->in[6], ny = (size_t)r->in[7], nz = (size_t)r->in[8];           \
        size_t len = nx * ny * nz, k;                                                         \
        T *out = malloc(sizeof(T) * (len + 1));                                               \
        int ok = name(get_##H(r), IN(T, 0), IN(T, 1), IN(T, 2), IN(T, 3), IN(T, 4), IN(T, 5), nx, ny, nz, \
                      out, len) == INOISE_OK;                                                 \
        for (k = 0; k < len; k++) got[k] = BITS_##T(out[k]);                                  \
        ok = ok ? check(r, got, len) : fail(r, "not INOISE_OK", (size_t)-1, 0);               \
        free(out);                                                                            \
        return ok;                                                                            \
    }

#define GDER2(name, H, T, K, D)                                                               \
    static int run_##name(const record *r) {                                                  \
        size_t nx = (size_t)r->in[4], ny = (size_t)r->in[5], len = nx * ny, k;                \
        T *v = malloc(sizeof(T) * (len + 1)), *g = malloc(sizeof(T) * (2 * len + 1));         \
        int ok = name(get_##H(r), IN(T, 0), IN(T, 1), IN(T, 2), IN(T, 3), nx, ny, v, len, g, 2 * len) == \
                 INOISE_OK;                                                                   \
        for (k = 0; k < len; k++) got[k] = BITS_##T(v[k]);                                    \
        for (k = 0; k < 2 * len; k++) got[len + k] = BITS_##T(g[k]);                          \
        ok = ok ? check(r, got, 3 * len) : fail(r, "not INOISE_OK", (size_t)-1, 0);           \
        free(v);                                                                              \
        free(g);                                                                              \
        return ok;                                                                            \
    }

#define GDER3(name, H, T, K, D)                                                               \
    static int run_##name(const record *r) {                                                  \
        size_t nx = (size_t)r->in[6], ny = (size_t)r->in[7], nz = (size_t)r->in[8];           \
        size_t len = nx * ny * nz, k;                                                         \
        T *v = malloc(sizeof(T) * (len + 1)), *g = malloc(sizeof(T) * (3 * len + 1));         \
        int ok = name(get_##H(r), IN(T, 0), IN(T, 1), IN(T, 2), IN(T, 3), IN(T, 4), IN(T, 5), nx, ny, nz, \
                      v, len, g, 3 * len) == INOISE_OK;                                       \
        for (k = 0; k < len; k++) got[k] = BITS_##T(v[k]);                                    \
        for (k = 0; k < 3 * len; k++) got[len + k] = BITS_##T(g[k]);                          \
        ok = ok ? check(r, got, 4 * len) : fail(r, "not INOISE_OK", (size_t)-1, 0);           \
        free(v);                                                                              \
        free(g);                                                                              \
        return ok;                                                                            \
    }

/* A footprint from the record's tokens at `first`: 4 * D corners, then max_probes. */
#define READ_FOOTPRINT(D, fp, first)                                         \
    do {                                                                     \
        size_t c_, a_;                                                       \
        for (c_ = 0; c_ < 4; c_++)                                           \
            for (a_ = 0; a_ < D; a_++) (fp).corners[c_][a_] = IN(double, (first) + D * c_ + a_); \
        (fp).max_probes = (uint32_t)r->in[(first) + 4 * D];                  \
    } while (0)

#define PUT_FOOTPRINT(D, fp)                                                 \
    do {                                                                     \
        size_t c_, a_;                                                       \
        for (c_ = 0; c_ < 4; c_++)                                           \
            for (a_ = 0; a_ < D; a_++) got[D * c_ + a_] = bits_double((fp).corners[c_][a_]); \
        got[4 * D] = (fp).max_probes;                                        \
    } while (0)

#define FCORNERS(name, H, T, K, D)                                           \
    static int run_##name(const record *r) {                                 \
        double c[4 * D];                                                     \
        inoise_footprint##D fp;                                              \
        (void)get_##H(r);                                                    \
        ARRAY(double, 0, 4 * D, c);                                          \
        if (name(c, (uint32_t)r->in[4 * D], &fp) != INOISE_OK)               \
            return fail(r, "not INOISE_OK", (size_t)-1, 0);                  \
        PUT_FOOTPRINT(D, fp);                                                \
        return check(r, got, 4 * D + 1);                                     \
    }

#define FDERIVS(name, H, T, K, D)                                            \
    static int run_##name(const record *r) {                                 \
        double c[3 * D];                                                     \
        inoise_footprint##D fp;                                              \
        (void)get_##H(r);                                                    \
        ARRAY(double, 0, 3 * D, c);                                          \
        if (name(c, c + D, c + 2 * D, (uint32_t)r->in[3 * D], &fp) != INOISE_OK) \
            return fail(r, "not INOISE_OK", (size_t)-1, 0);                  \
        PUT_FOOTPRINT(D, fp);                                                \
        return check(r, got, 4 * D + 1);                                     \
    }

#define FMEAN(name, H, T, K, D)                                              \
    static int run_##name(const record *r) {                                 \
        inoise_footprint##D fp;                                              \
        double v;                                                            \
        READ_FOOTPRINT(D, fp, 0);                                            \
        if (name(get_##H(r), &fp, &v) != INOISE_OK) return fail(r, "not INOISE_OK", (size_t)-1, 0); \
        got[0] = bits_double(v);                                             \
        return check(r, got, 1);                                             \
    }

#define FDER(name, H, T, K, D)                                               \
    static int run_##name(const record *r) {                                 \
        inoise_footprint##D fp;                                              \
        double v, g[2];                                                      \
        READ_FOOTPRINT(D, fp, 0);                                            \
        if (name(get_##H(r), &fp, &v, g) != INOISE_OK) return fail(r, "not INOISE_OK", (size_t)-1, 0); \
        got[0] = bits_double(v);                                             \
        got[1] = bits_double(g[0]);                                          \
        got[2] = bits_double(g[1]);                                          \
        return check(r, got, 3);                                             \
    }

#define FBATCH(name, H, T, K, D)                                             \
    static int run_##name(const record *r) {                                 \
        size_t n = (size_t)r->in[0], k;                                      \
        inoise_footprint##D *fps = malloc(sizeof *fps * (n + 1));            \
        double *out = malloc(sizeof(double) * (n + 1));                      \
        int ok;                                                              \
        for (k = 0; k < n; k++) READ_FOOTPRINT(D, fps[k], 1 + k * (4 * D + 1)); \
        ok = name(get_##H(r), fps, n, out, n) == INOISE_OK;                  \
        for (k = 0; k < n; k++) got[k] = bits_double(out[k]);                \
        ok = ok ? check(r, got, n) : fail(r, "not INOISE_OK", (size_t)-1, 0); \
        free(fps);                                                           \
        free(out);                                                           \
        return ok;                                                           \
    }

#define FDBATCH(name, H, T, K, D)                                            \
    static int run_##name(const record *r) {                                 \
        size_t n = (size_t)r->in[0], k;                                      \
        inoise_footprint##D *fps = malloc(sizeof *fps * (n + 1));            \
        double *v = malloc(sizeof(double) * (n + 1)), *g = malloc(sizeof(double) * (2 * n + 1)); \
        int ok;                                                              \
        for (k = 0; k < n; k++) READ_FOOTPRINT(D, fps[k], 1 + k * (4 * D + 1)); \
        ok = name(get_##H(r), fps, n, v, n, g, 2 * n) == INOISE_OK;          \
        for (k = 0; k < n; k++) got[k] = bits_double(v[k]);                  \
        for (k = 0; k < 2 * n; k++) got[n + k] = bits_double(g[k]);          \
        ok = ok ? check(r, got, 3 * n) : fail(r, "not INOISE_OK", (size_t)-1, 0); \
        free(fps);                                                           \
        free(v);                                                             \
        free(g);                                                             \
        return ok;                                                           \
    }

#define DEFINE(kind, name, H, T, K, D) kind(name, H, T, K, D)
FUNCTIONS(DEFINE)

typedef struct entry {
    const char *name;
    int (*run)(const record *);
    int f32;
    long records;
} entry;

#define IS_F32_double 0
#define IS_F32_float 1
#define TABLE(kind, name, H, T, K, D) {#name, run_##name, IS_F32_##T, 0},
static entry table[] = {FUNCTIONS(TABLE)};
enum { FUNCTION_COUNT = sizeof table / sizeof table[0] };

static entry *lookup(const char *name) {
    size_t i;
    for (i = 0; i < FUNCTION_COUNT; i++)
        if (strcmp(table[i].name, name) == 0) return &table[i];
    return NULL;
}

/* Splits a record line into r; 0 if it is malformed. */
static int parse(char *line, record *r) {
    char *tok, *save = NULL;
    int outputs = 0;
    r->line = line;
    r->nin = r->nout = 0;
    tok = strtok_r(line, " \t\n", &save);
    if (!tok || strlen(tok) >= sizeof r->name) return 0;
    strcpy(r->name, tok);
    r->field = strtok_r(NULL, " \t\n", &save);
    tok = strtok_r(NULL, " \t\n", &save);
    if (!r->field || !tok) return 0;
    r->f32 = strcmp(tok, "f32") == 0;
    while ((tok = strtok_r(NULL, " \t\n", &save))) {
        int wide = strncmp(tok, "0x", 2) == 0 ? (strlen(tok) == 18 ? 2 : strlen(tok) == 10 ? 1 : -1) : 0;
        if (wide < 0) return 0;
        if (strcmp(tok, "->") == 0) {
            outputs = 1;
            continue;
        }
        if (outputs) {
            if (r->nout >= MAX_TOKENS) return 0;
            r->out_wide[r->nout] = wide;
            r->out[r->nout++] = strtoull(tok, NULL, 0);
        } else {
            if (r->nin >= MAX_TOKENS) return 0;
            r->in_wide[r->nin] = wide;
            r->in[r->nin++] = strtoull(tok, NULL, 0);
        }
    }
    return outputs;
}

int main(int argc, char **argv) {
    static char line[1 << 22];
    static record r;
    FILE *file;
    long records = 0, failures = 0, missing = 0;
    size_t i;
    if (argc == 2 && strcmp(argv[1], "--list") == 0) {
        for (i = 0; i < FUNCTION_COUNT; i++) printf("%s\n", table[i].name);
        return 0;
    }
    if (argc != 2) {
        fprintf(stderr, "usage: %s binding-vectors.txt | --list\n", argv[0]);
        return 2;
    }
    file = fopen(argv[1], "r");
    if (!file) {
        perror(argv[1]);
        return 2;
    }
    while (fgets(line, sizeof line, file)) {
        entry *e;
        if (line[0] == '#' || line[0] == '\n') continue;
        if (!parse(line, &r)) {
            fprintf(stderr, "FAIL malformed record: %.200s\n", line);
            failures++;
            continue;
        }
        e = lookup(r.name);
        if (!e) {
            fprintf(stderr, "FAIL no such function in the C test's table: %s\n", r.name);
            failures++;
            continue;
        }
        if (e->f32 != r.f32) {
            fprintf(stderr, "FAIL %s: dtype does not match the function\n", r.name);
            failures++;
            continue;
        }
        if (strcmp(r.field, "-") != 0 && !field_of(r.field)) {
            fprintf(stderr, "FAIL %s: cannot build field %.80s\n", r.name, r.field);
            failures++;
            continue;
        }
        e->records++;
        records++;
        if (!e->run(&r)) failures++;
        if (failures > 20) break;
    }
    fclose(file);
    for (i = 0; i < FUNCTION_COUNT; i++) {
        if (table[i].records == 0) {
            fprintf(stderr, "FAIL %s has no records\n", table[i].name);
            missing++;
        }
    }
    printf("binding vectors: %ld records of %d functions checked on the %s backend\n", records,
           (int)FUNCTION_COUNT, inoise_simd_backend());
    printf("%ld passed, %ld failed\n", records - failures, failures + missing);
    return failures || missing ? 1 : 0;
}
