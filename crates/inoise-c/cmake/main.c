#include <stdio.h>
#include "inoise.h"
int main(void) {
    inoise_fbm *fbm = NULL;
    inoise_footprint2 pixel; /* the texture points a pixel's four corners see */
    const double corners[8] = {10.0, 20.0, 10.6, 20.1, 10.9, 21.4, 10.1, 21.2};
    double mean;
    inoise_result r = inoise_fbm_new(inoise_perlin_improved(), 8, 2.0, 0.5, &fbm);
    if (r == INOISE_OK) r = inoise_footprint2_from_corners(corners, INOISE_DEFAULT_MAX_PROBES, &pixel);
    if (r == INOISE_OK) r = inoise_ifbm2_footprint(fbm, &pixel, &mean);
    if (r != INOISE_OK) return fprintf(stderr, "inoise: %s\n", inoise_result_message(r)), 1;
    printf("noise3(3.14, 42, 7) = %.17g, filtered fBm over the pixel = %.17g\n", inoise_noise3(inoise_perlin_improved(), 3.14, 42, 7), mean);
    inoise_fbm_free(fbm);
    return 0;
}
