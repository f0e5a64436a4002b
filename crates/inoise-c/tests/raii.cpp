// The C++ wrapper (inoise.hpp): its handles give the C functions' bits, free themselves, move,
// and throw inoise::Error with the C result code on a bad argument.
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "inoise.hpp"

static int failures = 0, checks = 0;

static unsigned long long bits(double d) {
    unsigned long long b;
    std::memcpy(&b, &d, sizeof b);
    return b;
}

#define EXPECT(cond)                                                       \
    do {                                                                   \
        checks++;                                                          \
        if (!(cond)) {                                                     \
            std::fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond); \
            failures++;                                                    \
        }                                                                  \
    } while (0)

template <typename F> static inoise_result thrown(F f) {
    try {
        f();
    } catch (const inoise::Error &e) {
        EXPECT(std::strcmp(e.what(), inoise_result_message(e.code())) == 0);
        return e.code();
    }
    return INOISE_OK;
}

int main() {
    inoise::Perlin improved = inoise::Perlin::improved();
    // Perlin's published value, through the wrapper.
    EXPECT(bits(improved.noise3(3.14, 42.0, 7.0)) == bits(0.13691995878400012));
    EXPECT(bits(improved.inoise2(0.1, 0.2, 0.6, 0.5)) == bits(inoise_inoise2(inoise_perlin_improved(), 0.1, 0.2, 0.6, 0.5)));

    inoise::Perlin seeded = inoise::Perlin::seeded(42);
    inoise::Perlin moved = std::move(seeded);
    EXPECT(seeded.handle() == nullptr);
    EXPECT(std::isnan(seeded.noise2(0.5, 0.5))); // a moved-from handle is NULL: NaN, not a crash
    inoise_perlin *c = inoise_perlin_seeded(42);
    EXPECT(bits(moved.noise3(1.5, 2.25, -3.0)) == bits(inoise_noise3(c, 1.5, 2.25, -3.0)));
    EXPECT(bits(moved.noise3(1.5f, 2.25f, -3.0f)) == bits(inoise_noise3f(c, 1.5f, 2.25f, -3.0f)));
    inoise_perlin_free(c);
    // Integers pick the double call (not ambiguous between double and float), three floats the
    // float one, a mix the double one.
    EXPECT(bits(improved.noise3(3, 42, 7)) == bits(inoise_noise3(inoise_perlin_improved(), 3.0, 42.0, 7.0)));
    EXPECT(bits(improved.noise3(1, 2.5f, 3.25)) == bits(inoise_noise3(inoise_perlin_improved(), 1.0, 2.5, 3.25)));
    static_assert(std::is_same<decltype(improved.noise3(3, 42, 7)), double>::value, "integers: double");
    static_assert(std::is_same<decltype(improved.noise3(3u, 42L, 'a')), double>::value, "any integers: double");
    static_assert(std::is_same<decltype(improved.noise3(1.5f, 2.5f, 3.5f)), float>::value, "floats: float");
    static_assert(std::is_same<decltype(improved.noise3(1.5f, 2, 3.5f)), double>::value, "a mix: double");

    inoise::Fbm fbm(improved, 8, 2.0, 0.5);
    inoise_fbm *cf = nullptr;
    EXPECT(inoise_fbm_new(inoise_perlin_improved(), 8, 2.0, 0.5, &cf) == INOISE_OK);
    EXPECT(bits(fbm.ifbm2(0.0, 0.5, 0.6, 0.9)) == bits(inoise_ifbm2(cf, 0.0, 0.5, 0.6, 0.9)));
    const double corners[8] = {10.0, 20.0, 10.6, 20.1, 10.9, 21.4, 10.1, 21.2};
    inoise_footprint2 fp = inoise::footprint_from_corners(corners, 6);
    double want = 0.0;
    EXPECT(inoise_ifbm2_footprint(cf, &fp, &want) == INOISE_OK);
    EXPECT(bits(fbm.ifbm2_footprint(fp)) == bits(want));
    std::vector<double> grid = fbm.ifbm2_grid(0.0, 0.0, 0.125, 0.125, 16, 8);
    std::vector<double> cgrid(16 * 8);
    EXPECT(inoise_ifbm2_grid(cf, 0.0, 0.0, 0.125, 0.125, 16, 8, cgrid.data(), cgrid.size()) == INOISE_OK);
    EXPECT(grid == cgrid);
    inoise_fbm_free(cf);

    // Empty vectors (whose data() is NULL in the common standard libraries) are empty batches
    // and grids, not errors.
    const std::vector<double> none;
    EXPECT(improved.inoise2(none, none).empty());
    EXPECT(improved.inoise2_grid(0.0, 0.0, 0.5, 0.5, 0, 16).empty());
    EXPECT(fbm.ifbm2_grid(0.0, 0.0, 0.5, 0.5, 16, 0).empty());
    EXPECT(fbm.ifbm2_grid(0.0, 0.0, 0.5, 0.5, SIZE_MAX, 0).empty());
    EXPECT(thrown([&] { fbm.ifbm2_grid(0.0, 0.0, 0.5, 0.5, SIZE_MAX, 2); }) == INOISE_TOO_LARGE);
    EXPECT(thrown([&] { improved.inoise2_grid(0.0, 0.0, 0.0, 0.5, 0, 4); }) == INOISE_INVALID_GRID_STEP);

    std::vector<double> lo = {0.1, 0.2, 5.0, -3.0}, hi = {0.6, 0.5, 5.5, -2.0};
    std::vector<double> means = improved.inoise2(lo, hi);
    EXPECT(means.size() == 2 && bits(means[1]) == bits(improved.inoise2(5.0, -3.0, 5.5, -2.0)));

    // Errors as exceptions carrying the C code.
    EXPECT(thrown([&] { inoise::Fbm bad(improved, 0, 2.0, 0.5); }) == INOISE_INVALID_FBM);
    EXPECT(thrown([&] { improved.with_period(8, 0, 8, 8); }) == INOISE_INVALID_PERIOD);
    EXPECT(thrown([] { inoise::Perlin::from_permutation(std::vector<uint8_t>(256, 7)); }) == INOISE_INVALID_PERMUTATION);
    EXPECT(thrown([] { inoise::Perlin::from_permutation(std::vector<uint8_t>()); }) == INOISE_INVALID_PERMUTATION);
    EXPECT(thrown([&] { improved.inoise2(std::vector<double>(3), std::vector<double>(3)); }) == INOISE_LENGTH_MISMATCH);
    EXPECT(thrown([&] { improved.inoise2_grid(0.0, 0.0, 0.0, 1.0, 4, 4); }) == INOISE_INVALID_GRID_STEP);
    EXPECT(thrown([&] { inoise::footprint_from_corners(corners, 65); }) == INOISE_INVALID_PROBES);
    inoise::Perlin tile = improved.with_period(4, 4, 256, 256);
    EXPECT(bits(tile.noise2(0.25, 1.5)) == bits(tile.noise2(4.25, -2.5)));

    std::printf("C++ wrapper: %d checks on the %s backend\n", checks, inoise_simd_backend());
    std::printf("%d passed, %d failed\n", checks - failures, failures);
    return failures ? 1 : 0;
}
