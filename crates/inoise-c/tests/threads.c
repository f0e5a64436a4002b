/*
 * One handle used from two threads at once gives the single-thread bits: handles are
 * immutable, so the header promises they need no locking. Each thread runs point, box, batch,
 * grid and footprint calls on the same two handles; both must match a run on one thread.
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "inoise.h"

enum { N = 4096, GRID = 64, ROUNDS = 8 };

typedef struct work {
    const inoise_perlin *perlin;
    const inoise_fbm *fbm;
    const double *lo, *hi;
    double *out; /* 4 * N + GRID * GRID */
    pthread_barrier_t *start;
    int status;
} work;

/* Every kind of call, into w->out. */
static void run(work *w) {
    size_t i;
    double *o = w->out;
    inoise_footprint2 fp;
    w->status = 0;
    for (i = 0; i < N; i++) o[i] = inoise_noise3(w->perlin, w->lo[2 * i], w->lo[2 * i + 1], w->hi[2 * i]);
    for (i = 0; i < N; i++) o[N + i] = inoise_ifbm2(w->fbm, w->lo[2 * i], w->lo[2 * i + 1], w->hi[2 * i], w->hi[2 * i + 1]);
    if (inoise_inoise2_batch(w->perlin, w->lo, w->hi, N, o + 2 * N, N) != INOISE_OK) w->status = 1;
    for (i = 0; i < N; i++) {
        const double c[8] = {w->lo[2 * i], w->lo[2 * i + 1], w->hi[2 * i], w->lo[2 * i + 1] + 0.1,
                             w->hi[2 * i] + 0.05, w->hi[2 * i + 1], w->lo[2 * i] - 0.1, w->hi[2 * i + 1]};
        if (inoise_footprint2_from_corners(c, 6, &fp) != INOISE_OK || inoise_ifbm2_footprint(w->fbm, &fp, &o[3 * N + i]) != INOISE_OK)
            w->status = 1;
    }
    if (inoise_ifbm2_grid(w->fbm, 0.3, -1.7, 0.125, 0.125, GRID, GRID, o + 4 * N, GRID * GRID) != INOISE_OK) w->status = 1;
}

static void *thread_main(void *arg) {
    work *w = arg;
    int round;
    pthread_barrier_wait(w->start);
    for (round = 0; round < ROUNDS && w->status == 0; round++) run(w);
    return NULL;
}

int main(void) {
    static double lo[2 * N], hi[2 * N];
    const size_t len = 4 * N + GRID * GRID;
    double *single = malloc(len * sizeof *single), *a = malloc(len * sizeof *a), *b = malloc(len * sizeof *b);
    inoise_perlin *perlin = inoise_perlin_seeded(2001);
    inoise_fbm *fbm = NULL;
    pthread_barrier_t start;
    pthread_t ta, tb;
    work ws, wa, wb;
    unsigned long long state = 0x9e3779b97f4a7c15ull;
    size_t i, differ = 0;
    for (i = 0; i < 2 * N; i++) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        lo[i] = (double)(state >> 11) / 9007199254740992.0 * 200.0 - 100.0;
        hi[i] = lo[i] + (double)((state >> 20) & 1023) / 512.0;
    }
    if (!single || !a || !b || inoise_fbm_new(perlin, 8, 2.0, 0.5, &fbm) != INOISE_OK) return 2;
    ws = (work){perlin, fbm, lo, hi, single, NULL, 0};
    run(&ws);
    pthread_barrier_init(&start, NULL, 2);
    wa = (work){perlin, fbm, lo, hi, a, &start, 0};
    wb = (work){perlin, fbm, lo, hi, b, &start, 0};
    pthread_create(&ta, NULL, thread_main, &wa);
    pthread_create(&tb, NULL, thread_main, &wb);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    for (i = 0; i < len; i++) {
        if (memcmp(&single[i], &a[i], sizeof(double)) != 0 || memcmp(&single[i], &b[i], sizeof(double)) != 0) {
            if (differ++ < 5)
                fprintf(stderr, "FAIL output %zu: one thread %.17g, two threads %.17g and %.17g\n", i, single[i], a[i], b[i]);
        }
    }
    printf("two threads on one handle: %zu outputs, %d rounds each, on the %s backend\n", len, ROUNDS,
           inoise_simd_backend());
    printf("%d passed, %d failed\n", differ == 0 && ws.status == 0 && wa.status == 0 && wb.status == 0,
           differ != 0 || ws.status || wa.status || wb.status);
    inoise_fbm_free(fbm);
    inoise_perlin_free(perlin);
    free(single);
    free(a);
    free(b);
    return differ == 0 && ws.status == 0 && wa.status == 0 && wb.status == 0 ? 0 : 1;
}
