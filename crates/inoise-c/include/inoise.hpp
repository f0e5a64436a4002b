/*
 * inoise.hpp: a small C++11 RAII wrapper over inoise.h. Hand-written (inoise.h is generated).
 *
 * inoise::Perlin and inoise::Fbm own their handle (moveable, not copyable; the handle is
 * freed by the destructor). Their methods are the C functions without the handle argument;
 * the constructors that can fail throw inoise::Error, which holds the inoise_result. The
 * batch and grid helpers take std::vector (empty ones too: the C functions accept the NULL
 * data() of an empty vector with a length of 0) and throw inoise::Error on a bad length.
 * Anything not wrapped here is one C call on handle() away.
 *
 *     inoise::Perlin field = inoise::Perlin::improved();
 *     inoise::Fbm fbm(field, 8, 2.0, 0.5);
 *     double texel = fbm.ifbm2(0.0, 0.0, 0.25, 0.25);
 */
#ifndef INOISE_HPP
#define INOISE_HPP

#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "inoise.h"

namespace inoise {

/** A failed call: what() is inoise_result_message(code()). */
class Error : public std::runtime_error {
  public:
    explicit Error(inoise_result code) : std::runtime_error(inoise_result_message(code)), code_(code) {}
    inoise_result code() const noexcept { return code_; }

  private:
    inoise_result code_;
};

/** Throws Error unless r is INOISE_OK. */
inline void check(inoise_result r) {
    if (r != INOISE_OK) throw Error(r);
}

namespace detail {
/** nx * ny, or Error(INOISE_TOO_LARGE) where the product overflows. */
inline size_t grid_len(size_t nx, size_t ny) {
    if (ny != 0 && nx > SIZE_MAX / ny) throw Error(INOISE_TOO_LARGE);
    return nx * ny;
}

/** Arithmetic arguments other than three floats (integers, say, or a mix): the double call. */
template <typename X, typename Y, typename Z> struct double_call {
    static const bool value =
        std::is_arithmetic<X>::value && std::is_arithmetic<Y>::value && std::is_arithmetic<Z>::value &&
        !(std::is_same<X, float>::value && std::is_same<Y, float>::value && std::is_same<Z, float>::value);
};
} // namespace detail

/** A noise field (inoise_perlin), owned. */
class Perlin {
  public:
    /** Perlin's reference field, quintic fade (ImprovedNoise). */
    static Perlin improved() { return Perlin(inoise_perlin_improved()); }
    /** The reference permutation with the cubic fade. */
    static Perlin classic() { return Perlin(inoise_perlin_classic()); }
    /** The reference permutation shuffled by seed. */
    static Perlin seeded(uint64_t seed) { return Perlin(inoise_perlin_seeded(seed)); }
    /** Your own permutation of 0..255; throws Error(INOISE_INVALID_PERMUTATION) otherwise. */
    static Perlin from_permutation(const std::vector<uint8_t> &table) {
        inoise_perlin *p = nullptr;
        check(inoise_perlin_from_permutation(table.data(), table.size(), &p));
        return Perlin(p);
    }

    Perlin(Perlin &&other) noexcept : p_(other.p_) { other.p_ = nullptr; }
    Perlin &operator=(Perlin &&other) noexcept {
        std::swap(p_, other.p_);
        return *this;
    }
    Perlin(const Perlin &) = delete;
    Perlin &operator=(const Perlin &) = delete;
    ~Perlin() { inoise_perlin_free(p_); }

    /** This field with the given periods (1..256 per axis); throws Error otherwise. */
    Perlin with_period(uint16_t px, uint16_t py, uint16_t pz, uint16_t pw) const {
        inoise_perlin *p = nullptr;
        check(inoise_perlin_with_period(p_, px, py, pz, pw, &p));
        return Perlin(p);
    }

    double noise2(double x, double y) const { return inoise_noise2(p_, x, y); }
    double noise3(double x, double y, double z) const { return inoise_noise3(p_, x, y, z); }
    /** Three floats: inoise_noise3f. */
    float noise3(float x, float y, float z) const { return inoise_noise3f(p_, x, y, z); }
    /** Any other arguments (noise3(3, 42, 7), or ints and floats mixed): in double, as noise3(double, double, double). */
    template <typename X, typename Y, typename Z,
              typename std::enable_if<detail::double_call<X, Y, Z>::value, int>::type = 0>
    double noise3(X x, Y y, Z z) const {
        return inoise_noise3(p_, static_cast<double>(x), static_cast<double>(y), static_cast<double>(z));
    }
    /** The exact mean over [x0, x1] x [y0, y1]. */
    double inoise2(double x0, double y0, double x1, double y1) const { return inoise_inoise2(p_, x0, y0, x1, y1); }
    double inoise3(double x0, double y0, double z0, double x1, double y1, double z1) const {
        return inoise_inoise3(p_, x0, y0, z0, x1, y1, z1);
    }

    /** inoise_inoise2_batch: lo and hi hold n interleaved (x, y) corners; returns the n means. */
    std::vector<double> inoise2(const std::vector<double> &lo, const std::vector<double> &hi) const {
        if (lo.size() % 2 != 0 || hi.size() != lo.size()) throw Error(INOISE_LENGTH_MISMATCH);
        std::vector<double> out(lo.size() / 2);
        check(inoise_inoise2_batch(p_, lo.data(), hi.data(), out.size(), out.data(), out.size()));
        return out;
    }

    /** inoise_inoise2_grid: nx * ny exact texel means, x fastest. */
    std::vector<double> inoise2_grid(double x0, double y0, double dx, double dy, size_t nx, size_t ny) const {
        std::vector<double> out(detail::grid_len(nx, ny));
        check(inoise_inoise2_grid(p_, x0, y0, dx, dy, nx, ny, out.data(), out.size()));
        return out;
    }

    /** The C handle, for the functions not wrapped here. */
    const inoise_perlin *handle() const noexcept { return p_; }

  private:
    explicit Perlin(inoise_perlin *p) : p_(p) {
        if (!p_) throw Error(INOISE_PANIC);
    }
    inoise_perlin *p_;
};

/** An fBm (inoise_fbm), owned; it holds a copy of its field. */
class Fbm {
  public:
    /** Throws Error(INOISE_INVALID_FBM) for parameters out of range. */
    Fbm(const Perlin &field, uint32_t octaves, double lacunarity, double gain) : f_(nullptr) {
        check(inoise_fbm_new(field.handle(), octaves, lacunarity, gain, &f_));
    }
    Fbm(Fbm &&other) noexcept : f_(other.f_) { other.f_ = nullptr; }
    Fbm &operator=(Fbm &&other) noexcept {
        std::swap(f_, other.f_);
        return *this;
    }
    Fbm(const Fbm &) = delete;
    Fbm &operator=(const Fbm &) = delete;
    ~Fbm() { inoise_fbm_free(f_); }

    double fbm2(double x, double y) const { return inoise_fbm2(f_, x, y); }
    /** Filtered fBm: the exact mean over [x0, x1] x [y0, y1]. */
    double ifbm2(double x0, double y0, double x1, double y1) const { return inoise_ifbm2(f_, x0, y0, x1, y1); }
    /** The mean over a pixel's footprint; throws Error(INOISE_INVALID_PROBES) for a bad max_probes. */
    double ifbm2_footprint(const inoise_footprint2 &fp) const {
        double v = 0.0;
        check(inoise_ifbm2_footprint(f_, &fp, &v));
        return v;
    }

    /** inoise_ifbm2_grid: nx * ny texels of filtered fBm, x fastest. */
    std::vector<double> ifbm2_grid(double x0, double y0, double dx, double dy, size_t nx, size_t ny) const {
        std::vector<double> out(detail::grid_len(nx, ny));
        check(inoise_ifbm2_grid(f_, x0, y0, dx, dy, nx, ny, out.data(), out.size()));
        return out;
    }

    const inoise_fbm *handle() const noexcept { return f_; }

  private:
    inoise_fbm *f_;
};

/** A footprint from a pixel's corners ({x, y} each, in pixel order); throws Error on a bad max_probes. */
inline inoise_footprint2 footprint_from_corners(const double corners[8], uint32_t max_probes = INOISE_DEFAULT_MAX_PROBES) {
    inoise_footprint2 fp;
    check(inoise_footprint2_from_corners(corners, max_probes, &fp));
    return fp;
}

/** The parallelogram center +- dpdx/2 +- dpdy/2. */
inline inoise_footprint2 footprint_from_derivatives(const double center[2], const double dpdx[2], const double dpdy[2],
                                                    uint32_t max_probes = INOISE_DEFAULT_MAX_PROBES) {
    inoise_footprint2 fp;
    check(inoise_footprint2_from_derivatives(center, dpdx, dpdy, max_probes, &fp));
    return fp;
}

} // namespace inoise

#endif /* INOISE_HPP */
