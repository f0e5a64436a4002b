// FastNoise2's nodes behind a C interface of the few calls the comparison makes.
#include <FastNoise/FastNoise.h>

namespace {
// `avx2_only`: capped at AVX2, else the best feature set this CPU has.
FastSIMD::FeatureSet cap(int avx2_only) {
    return avx2_only ? FastSIMD::FeatureSet::AVX2 : FastSIMD::FeatureSet::Max;
}
}

extern "C" {

// A Perlin node at feature scale 1 (one lattice cell per unit, as inoise's) capped at
// `cap(avx2_only)`, its SmartNode kept alive on the heap.
void* fn2_perlin(int avx2_only) {
    auto perlin = FastNoise::New<FastNoise::Perlin>(cap(avx2_only));
    if (!perlin) return nullptr;
    perlin->SetScale(1.0f);
    return new FastNoise::SmartNode<>(perlin);
}

// An fBm of `octaves` octaves of such a Perlin node, gain 0.5 and lacunarity 2.
void* fn2_fbm(int avx2_only, int octaves) {
    auto perlin = FastNoise::New<FastNoise::Perlin>(cap(avx2_only));
    auto fbm = FastNoise::New<FastNoise::FractalFBm>(cap(avx2_only));
    if (!perlin || !fbm) return nullptr;
    perlin->SetScale(1.0f);
    fbm->SetSource(perlin);
    fbm->SetOctaveCount(octaves);
    fbm->SetGain(0.5f);
    fbm->SetLacunarity(2.0f);
    return new FastNoise::SmartNode<>(fbm);
}

unsigned fn2_level(const void* node) {
    return static_cast<unsigned>((*static_cast<const FastNoise::SmartNode<>*>(node))->GetActiveFeatureSet());
}

void fn2_free(void* node) { delete static_cast<FastNoise::SmartNode<>*>(node); }

void fn2_grid2(const void* node, float* out, float x0, float y0, int nx, int ny, float step) {
    (*static_cast<const FastNoise::SmartNode<>*>(node))->GenUniformGrid2D(out, x0, y0, nx, ny, step, step, 1337);
}

void fn2_grid3(const void* node, float* out, float x0, float y0, float z0, int nx, int ny, int nz, float step) {
    (*static_cast<const FastNoise::SmartNode<>*>(node))
        ->GenUniformGrid3D(out, x0, y0, z0, nx, ny, nz, step, step, step, 1337);
}
}
