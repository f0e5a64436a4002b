//! Test support shared by the workspace's unit tests, integration tests and fuzz targets
//! (feature `testing`): the one table of test tolerances, each derived from the accuracy
//! contract in the crate docs, and the one generator of edge-case coordinates. Not part of the
//! stable API: it changes with the tests.
//!
//! ```
//! # extern crate inoise_core as inoise;
//! use inoise::testing::{edge_coordinates, tolerance};
//! let n = inoise::Perlin::improved();
//! for x in edge_coordinates() {
//!     let v: f64 = n.inoise1(x, x + 0.5);
//!     assert_eq!(v.is_nan(), !x.is_finite()); // NaN in, NaN out; finite in, finite out
//! }
//! assert!(tolerance::MEAN_F64 <= 1e-12);
//! ```

/// Test tolerances. Each is the contract's bound where the contract states one, or derived
/// from it (the derivation is on each constant); no test uses a literal of its own.
pub mod tolerance {
    /// `inoise` in `f64` against an independent exact mean (quadrature of the point noise per
    /// cell, exact rationals), any finite box: the contract.
    pub const MEAN_F64: f64 = 1e-12;
    /// `inoise` in `f32` against the exact mean of the same `f32` box: the contract.
    pub const MEAN_F32: f64 = 1e-5;
    /// `noise` in `f64` against Perlin's published `ImprovedNoise` values and exact rationals,
    /// `|x| < 2³¹`: the contract.
    pub const POINT_F64: f64 = 1e-14;
    /// `noise3` in `f32` against Perlin's reference at the `f32` point: the contract.
    pub const POINT_F32: f64 = 1e-6;
    /// Whole periods on every axis average to zero; the folded sum of up to `4 + 2·P` terms of
    /// size ≤ 1/width per axis rounds to well below [`MEAN_F64`]: a tenth of it.
    pub const WHOLE_PERIOD: f64 = MEAN_F64 / 10.0;
    /// Slack for rounding in identities between our own functions (a bound plus rounding,
    /// two orders of evaluation of one sum): a tenth of [`MEAN_F64`].
    pub const ROUNDING: f64 = MEAN_F64 / 10.0;
    /// A point gradient (`noise*_deriv`) against an independent gradient (quadrature of the
    /// point gradient, the definition): as for the values it is the gradient of.
    pub const POINT_DERIV_F64: f64 = POINT_F64;
    /// The step of the central differences of point values ([`point_fd`]).
    pub const FD_STEP: f64 = 1e-6;
    /// The step of the central differences of box means ([`mean_fd`]): 2⁻¹⁵ ≈ 3.1e-5, near
    /// the step `(3·MEAN_F64 / T)^(1/3)` that balances the rounding of the two means against
    /// the truncation for the third-derivative bounds `T` of 1D–4D (about 70 to 400).
    pub const MEAN_FD_STEP: f64 = 1.0 / 32768.0;

    /// Largest `|f′|`, `|f″|` and `|f‴|` of a fade on `[0, 1]`. Quintic `6t⁵ − 15t⁴ + 10t³`:
    /// `f′ = 30t²(1 − t)²` peaks at `t = ½` (15/8); `f″ = 60t(1 − t)(1 − 2t)` at
    /// `t = ½ ± √3/6` (10/√3); `f‴ = 60(6t² − 6t + 1)` at the ends (60). Cubic `3t² − 2t³`:
    /// `f′ = 6t(1 − t)` (3/2), `f″ = 6(1 − 2t)` (6), `f‴ = −12` (12). Checked against sampled
    /// differences in this module's tests.
    #[must_use]
    pub fn fade_derivative_bounds(fade: crate::Fade) -> [f64; 3] {
        match fade {
            crate::Fade::Quintic => [1.875, 10.0 / 1.732_050_807_568_877_2, 60.0],
            crate::Fade::Cubic => [1.5, 6.0, 12.0],
        }
    }

    /// A bound on every second partial derivative of the noise of value bound `b` (the
    /// dimension's `max ‖g‖₁`, `BOUND_1D`…) inside a cell, and so of every box mean (the mean
    /// of the derivative). The noise is `Σ_c W_c(x)·L_c(x)`, with `W_c = Π w_e` the corner
    /// weights (`w = 1 − f(t)` or `f(t)`, `|w′| ≤ f′max`) summing to 1 and `L_c = g_c·(x − c)`,
    /// `|L_c| ≤ b`, `|∂L_c| ≤ 1` (every gradient component is at most 1). Along one axis:
    /// `f″max·|L₁ − L₀| + 2·f′max·|g₁ − g₀| ≤ 2·f″max·b + 4·f′max`; across two axes the
    /// double difference of `L` and the differences of `g`: `4·f′max²·b + 4·f′max`.
    #[must_use]
    pub fn second_derivative_bound(fade: crate::Fade, b: f64) -> f64 {
        let [d1, d2, _] = fade_derivative_bounds(fade);
        (2.0 * d2 * b + 4.0 * d1).max(4.0 * d1 * d1 * b + 4.0 * d1)
    }

    /// A bound on every third partial derivative inside a cell, as for
    /// [`second_derivative_bound`]: along one axis `2·f‴max·b + 6·f″max` (`f‴·ΔL + 3f″·Δg`),
    /// twice along one and once along another `4·f′max·f″max·b + 2·f″max + 8·f′max²`, along
    /// three `8·f′max³·b + 12·f′max²`.
    #[must_use]
    pub fn third_derivative_bound(fade: crate::Fade, b: f64) -> f64 {
        let [d1, d2, d3] = fade_derivative_bounds(fade);
        let pure = 2.0 * d3 * b + 6.0 * d2;
        let mixed = 4.0 * d1 * d2 * b + 2.0 * d2 + 8.0 * d1 * d1;
        let three = 8.0 * d1 * d1 * d1 * b + 12.0 * d1 * d1;
        pure.max(mixed).max(three)
    }

    /// A point gradient against the central difference `(f(x + h) − f(x − h)) / 2h`,
    /// `h =` [`FD_STEP`], the stencil inside one cell: the two values' errors
    /// `2·POINT_F64 / 2h` (1e-8), the truncation `h²/6 · T` ([`third_derivative_bound`]:
    /// below 1e-10), and the gradient's own [`POINT_DERIV_F64`].
    #[must_use]
    pub fn point_fd(fade: crate::Fade, b: f64) -> f64 {
        let h = FD_STEP;
        POINT_F64 / h + h * h / 6.0 * third_derivative_bound(fade, b) + POINT_DERIV_F64
    }

    /// A box gradient along a zero-width axis against the central difference of the
    /// lower-dimensional mean, `h =` [`MEAN_FD_STEP`], inside one cell along that axis: as
    /// [`point_fd`] with [`MEAN_F64`] for the values and [`MEAN_DERIV_F64`] for the gradient
    /// (about 1e-7).
    #[must_use]
    pub fn mean_fd(fade: crate::Fade, b: f64) -> f64 {
        let h = MEAN_FD_STEP;
        MEAN_F64 / h + h * h / 6.0 * third_derivative_bound(fade, b) + MEAN_DERIV_F64
    }

    /// A box gradient component against (mean over the high face − mean over the low face) /
    /// width `w`, the faces' means computed with `inoise` on degenerate faces: the identity is
    /// exact, the two means are each within [`MEAN_F64`] (`2·MEAN_F64 / w`), the gradient
    /// within [`MEAN_DERIV_F64`], and dividing by the rounded width adds [`ROUNDING`].
    #[must_use]
    pub fn face_difference(w: f64) -> f64 {
        2.0 * MEAN_F64 / w + MEAN_DERIV_F64 + ROUNDING
    }

    /// The mean over a box against the point's first-order Taylor expansion,
    /// `|m − v(c) − ∇v(c)·(mid − c)|`, where `reach` bounds `‖x − c‖₁` over the box: the
    /// remainder `½·H·reach²` ([`second_derivative_bound`]), the mean's [`MEAN_F64`], the
    /// value's [`POINT_F64`], and [`ROUNDING`] for the expansion's own arithmetic. Valid where
    /// the box lies in the cells around `c` (the noise is C¹, piecewise C² with bounded
    /// second derivatives, so Taylor's bound holds across lattice lines too).
    #[must_use]
    pub fn tiny_box(fade: crate::Fade, b: f64, reach: f64) -> f64 {
        0.5 * second_derivative_bound(fade, b) * reach * reach + MEAN_F64 + POINT_F64 + ROUNDING
    }

    /// A box gradient over `[c − ε, c + ε]` (corners exact, so its center is `c`) against the
    /// point gradient at `c`, the box inside one cell: the first-order term averages out over
    /// the symmetric box, the remainder is `½·T·(D·ε)²` ([`third_derivative_bound`]), plus
    /// the two gradients' own errors.
    #[must_use]
    pub fn tiny_box_gradient(fade: crate::Fade, b: f64, reach: f64) -> f64 {
        0.5 * third_derivative_bound(fade, b) * reach * reach + MEAN_DERIV_F64 + POINT_DERIV_F64
    }
    /// A box gradient against quadrature of the point gradient (the gradient of the mean is
    /// the mean of the gradient): as for the means.
    pub const MEAN_DERIV_F64: f64 = MEAN_F64;
}

/// The unit roundoff of `f32`, `2^−24`.
pub const F32_UNIT: f64 = 5.960_464_477_539_063e-8;

/// The first-order bound on a value of the `f32` evaluation ([`crate::Single`]) of dimension
/// `d` (1 to 4) against the `f64` path at the same coordinates (docs/MATH.md §11): `k · u ·
/// S` along the longest chain of `k = 11 + 4d` rounded operations (split, fade, dot product,
/// `d` lerps), `S ≤ 2d` the sum of the terms' magnitudes (the weights sum to 1, a corner's dot
/// product is at most the gradient's L1 norm, at most `d`, the fade's Horner terms at most
/// twice the fade), plus the rounding of `t = x + 1` for `x` in `(−1, 0)`, at most `u` times
/// the slope bound (`Fade::slope_bound` of the dimension's value bound) on each axis.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Fade, testing::single_value_bound};
/// let n = inoise::Perlin::improved();
/// let err = (f64::from(n.single().noise3([0.3f32, 1.7, -2.2])) - n.noise3::<f64>([0.3f32, 1.7, -2.2].map(f64::from))).abs();
/// assert!(err <= single_value_bound(3, Fade::Quintic));
/// ```
#[must_use]
#[allow(clippy::cast_precision_loss)]
pub fn single_value_bound(d: usize, fade: crate::Fade) -> f64 {
    let df = d as f64;
    let k = 11.0 + 4.0 * df;
    let b = crate::grad::L1_BOUND.get(d.wrapping_sub(1)).copied().unwrap_or(f64::NAN);
    (2.0 * df * k + df * fade.slope_bound(b)) * F32_UNIT
}

/// [`single_value_bound`] for a gradient component: three operations more on the chain (the
/// fade's slope and its product), terms of at most `f′max · d + 1` (`f′·dot` and `w·g`), and
/// the rounding of `t` times the second derivative's bound on each axis
/// ([`tolerance::second_derivative_bound`]).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Fade, testing::{single_gradient_bound, single_value_bound}};
/// assert!(single_gradient_bound(2, Fade::Quintic) > single_value_bound(2, Fade::Quintic));
/// ```
#[must_use]
#[allow(clippy::cast_precision_loss)]
pub fn single_gradient_bound(d: usize, fade: crate::Fade) -> f64 {
    let df = d as f64;
    let k = 14.0 + 4.0 * df;
    let b = crate::grad::L1_BOUND.get(d.wrapping_sub(1)).copied().unwrap_or(f64::NAN);
    (2.0 * k * (fade.max_slope() * df + 1.0) + df * tolerance::second_derivative_bound(fade, b)) * F32_UNIT
}

/// The first-order bound on a box mean of the `f32` evaluation ([`crate::Single::inoise2`] and
/// the others) of dimension `d` (1 to 4) against the `f64` path at the same coordinates, and
/// on each gradient component (docs/MATH.md §11): `k · u · S` along the longest chain of
/// `k = 20 + 4d` rounded operations (split, the piece's power sums, the weights' polynomial,
/// the pieces' lengths, the contraction's `d` levels), `S` the terms' magnitudes: the
/// weights' polynomials sum terms of at most 6.5 (their derivatives' 31) against power sums
/// at most 1 (the piece is taken from the nearer side, `u0 + u1 ≤ 1`), times the gradient's
/// L1 norm, at most `d`; plus the rounding of the fraction for `x` in `(−1, 0)` and of the
/// mirrored end `1 − u0`, `u` each times the slope (for the gradient, the second
/// derivative's) bound on each axis. Boxes beyond the kernel's reach take longer sums, whose
/// terms each carry a boundary weight of about `1 / width` or less: the bound is claimed for
/// them on that basis (docs/MATH.md §11).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Fade, testing::single_box_bound};
/// let n = inoise::Perlin::improved();
/// let (lo, hi) = ([0.3f32, 1.7], [0.9, 2.2]);
/// let err = f64::from(n.single().inoise2(lo, hi)) - n.inoise2::<f64>(lo.map(f64::from), hi.map(f64::from));
/// assert!(err.abs() <= single_box_bound(2, Fade::Quintic).0);
/// ```
#[must_use]
#[allow(clippy::cast_precision_loss)]
pub fn single_box_bound(d: usize, fade: crate::Fade) -> (f64, f64) {
    let df = d as f64;
    let k = 20.0 + 4.0 * df;
    let b = crate::grad::L1_BOUND.get(d.wrapping_sub(1)).copied().unwrap_or(f64::NAN);
    let value = k * 6.5 * df + 2.0 * df * fade.slope_bound(b);
    let gradient = k * 31.0 * df + 2.0 * df * tolerance::second_derivative_bound(fade, b);
    (value * F32_UNIT, gradient * F32_UNIT)
}

/// The first-order bound on [`crate::SingleFbm`]'s value of dimension `d` against the `f64`
/// path at a point whose coordinates are at most `p_max` in magnitude (docs/MATH.md §11), and
/// on each gradient component: per octave of amplitude `a`, frequency `f` and shift `s`, the
/// point's own bound, the rounding of its coordinates `p · f + s` to `f32` (at most
/// `u · (3|p|f + 2|s|)` on each axis, the frequency and shift rounded too) times the slope
/// (for the gradient, the second derivative) bound on each axis, and of its amplitude; and the
/// sum's rounding, `u` per octave times the sum of the octaves' terms' bounds. The gradient's
/// terms are the value's times `f` (the chain rule).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Fbm, Perlin, testing::single_fbm_bound};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let p = [1.25f32, 3.5];
/// let (value_bound, _) = single_fbm_bound(&f, 2, 3.5);
/// assert!((f64::from(f.single().fbm2(p)) - f.fbm2::<f64>(p.map(f64::from))).abs() <= value_bound);
/// # Ok::<(), inoise::FbmError>(())
/// ```
#[must_use]
#[allow(clippy::cast_precision_loss)]
pub fn single_fbm_bound(fbm: &crate::Fbm, d: usize, p_max: f64) -> (f64, f64) {
    let fade = fbm.noise().fade();
    let (df, u) = (d as f64, F32_UNIT);
    let b = crate::grad::L1_BOUND.get(d.wrapping_sub(1)).copied().unwrap_or(f64::NAN);
    let (slope, second) = (fade.slope_bound(b), tolerance::second_derivative_bound(fade, b));
    let (mut value, mut gradient, mut value_terms, mut gradient_terms) = (0.0, 0.0, 0.0, 0.0);
    for o in fbm.octaves() {
        let (a, f) = (o.amplitude.abs(), o.frequency.abs());
        let s = o.shift::<4>().iter().take(d).fold(0.0f64, |m, v| m.max(v.abs()));
        let coordinates = df * u * (3.0 * p_max * f + 2.0 * s);
        value += a * (single_value_bound(d, fade) + slope * coordinates + u * b);
        gradient += a * f * (single_gradient_bound(d, fade) + second * coordinates + 2.0 * u * slope);
        value_terms += a * b;
        gradient_terms += a * f * slope;
    }
    let steps = f64::from(fbm.octave_count()) * u;
    (value + steps * value_terms, gradient + steps * gradient_terms)
}

/// Regression guards of the `f32` evaluation below its first-order bounds: the worst errors
/// seen are 3.3 ulps of 1 for values and 11.8 for gradients (docs/MATH.md §11); a kernel that
/// lost precision (the quintic's Horner form cancelling near `t = 1` in both weights reaches
/// 16–38 ulps) fails these. In ulps of 1 ([`F32_UNIT`]).
pub mod single_guard {
    /// Points' values, any coordinates.
    pub const VALUE_ULPS: f64 = 6.0;
    /// Points' gradient components, any coordinates.
    pub const GRADIENT_ULPS: f64 = 16.0;
    /// Box means' values, any coordinates: the worst seen is 21 (the weights' polynomials sum
    /// larger terms than the point's fade); from one side of the cell only, 124.
    pub const BOX_VALUE_ULPS: f64 = 32.0;
    /// Box means' gradient components: the worst seen is 104 (a periodic field's; 102 on the
    /// plain field); from one side only, 570.
    pub const BOX_GRADIENT_ULPS: f64 = 128.0;
    /// An fBm's value within a cell of the origin, where the octaves' coordinates are exact
    /// to about `|p| · f · u`: the points' guard times the octaves' amplitudes' sum, at most 2.
    pub const FBM_NEAR_ULPS: f64 = 2.0 * VALUE_ULPS;
}

/// Lattice lines and switch points the walks center on: 0, ±1, ±255, ±256 (residue wrap),
/// the rounding split's end 2⁵¹ and 2⁵² (every double an integer beyond), a far 10¹⁵.
pub const CENTERS: [f64; 10] = [
    0.0,
    1.0,
    -1.0,
    255.0,
    256.0,
    -256.0,
    2_251_799_813_685_248.0,
    -2_251_799_813_685_248.0,
    4_503_599_627_370_496.0,
    1e15,
];

/// Values that are hard on their own: signed zeros, the smallest subnormal, a tiny negative
/// whose fraction rounds to 1, half-cells, the largest finite values, ±∞ and NaN.
pub const SPECIAL: [f64; 14] = [
    -0.0,
    5e-324,
    -5e-324,
    -1e-300,
    -1e-17,
    0.5,
    -0.5,
    255.5,
    1e300,
    f64::MAX,
    -f64::MAX,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
];

/// `x` moved by `k` units in the last place, towards +∞ for `k > 0` (`x` finite).
fn ulps(x: f64, k: i64) -> f64 {
    let mut v = x;
    for _ in 0..k.unsigned_abs() {
        v = if k > 0 { v.next_up() } else { v.next_down() };
    }
    v
}

/// How many values [`edge_coordinates`] gives.
pub const EDGE_COUNT: usize = CENTERS.len() * 9 + SPECIAL.len();

/// The edge-case coordinates: 4-ulp walks on both sides of every lattice line and switch
/// point in [`CENTERS`], then the [`SPECIAL`] values: [`EDGE_COUNT`] values, the same every
/// run.
pub fn edge_coordinates() -> impl Iterator<Item = f64> {
    CENTERS.into_iter().flat_map(|c| (-4..=4).map(move |k| ulps(c, k))).chain(SPECIAL)
}

/// Boxes that are hard as a whole (4D corners; lower dimensions use the leading axes): a
/// plain one, degenerate, lattice points, ±0 corners, reversed, mixed degenerate axes,
/// straddling a line by one ulp, fractions rounding to 1, tiny and subnormal widths, across
/// one and two lines, a long axis, both sides of 2⁵¹ and 2⁵², far, the whole range, NaN and
/// ±∞ among finite coordinates, residues wrapping past 255.
#[must_use]
pub fn hard_boxes() -> [([f64; 4], [f64; 4]); 23] {
    let k = 3.0f64;
    let r = 2_251_799_813_685_248.0f64; // 2^51: where the rounding split ends
    [
        ([0.1, 0.2, 0.3, 0.4], [0.5, 0.6, 0.7, 0.8]),
        ([0.5; 4], [0.5; 4]),                                                 // degenerate
        ([0.0, -0.0, 1.0, -1.0], [0.0, -0.0, 1.0, -1.0]),                     // lattice points
        ([-0.0, 0.0, -0.0, 0.0], [0.0, -0.0, 0.0, -0.0]),                     // ±0 corners
        ([0.7, 0.9, 0.2, 0.1], [0.2, 0.3, 0.1, 0.05]),                        // reversed
        ([0.7, 0.2, 0.2, 0.1], [0.2, 0.2, 0.6, 0.1]),                         // mixed degenerate axes
        ([k.next_down(); 4], [k.next_up(); 4]),                               // straddling by one ulp
        ([-1e-300, -1e-17, -5e-324, -f64::EPSILON], [1e-300, 0.0, 0.0, 0.0]), // fractions rounding to 1
        ([1e-9, -1e-9, 5.0, -5.0], [2e-9, 1e-9, 5.0 + 1e-9, -5.0 + 1e-9]),    // tiny
        ([-2.7e-11, 1e-320, 0.0, 0.0], [-3.8e-260, -1.9e-303, 5e-310, 5e-324]), // subnormal widths
        ([-7.5, 100.25, -0.75, 12.0], [-6.9, 100.75, 0.25, 12.5]),            // across one line
        ([-3.3, 2.2, 1.1, 0.0], [40.0, 2.9, 1.2, 0.4]),                       // a long axis
        ([0.5, 0.5, 0.5, 0.5], [2.5, 0.6, 0.7, 0.8]),                         // across two lines
        ([r - 0.5, -r + 0.5, r - 1.5, 0.25], [r - 0.25, -r + 0.75, r - 1.0, 0.5]), // just below 2^51
        ([r, -r, r + 1.0, 0.25], [r + 0.5, -r + 0.5, r + 1.5, 0.5]),          // at and past 2^51
        (
            [4_503_599_627_370_495.5, 4_503_599_627_370_496.0, 1e15 + 0.125, 1.0],
            [4_503_599_627_370_496.0, 4_503_599_627_370_497.0, 1e15 + 0.5, 1.5],
        ),
        ([1e15, -1e15, 3e38, 1e308], [1e15 + 0.5, -1e15 + 0.25, 3e38, 1e308]), // far
        ([9.3e18, -9.3e18, f64::MAX, -f64::MAX], [9.3e18, -9.3e18, f64::MAX, -f64::MAX]),
        ([-f64::MAX; 4], [f64::MAX; 4]),                   // whole range
        ([f64::NAN, 0.5, 0.5, 0.5], [0.6, 0.7, 0.8, 0.9]), // NaN among finite
        ([0.25, f64::INFINITY, 0.5, 0.5], [0.5, 0.5, 0.5, 0.5]),
        ([0.25, 0.5, f64::NEG_INFINITY, 0.5], [0.5, 0.5, f64::NEG_INFINITY, 0.5]),
        ([255.5, -256.25, 511.75, -0.5], [256.5, -255.75, 512.25, 0.5]), // residues wrapping
    ]
}

/// An operation of a [`Simd`](crate::kernel::Simd) backend that gave another result than the
/// scalar operation it stands for: the operation, the lane (or byte, or hash) and its inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneError {
    /// What was checked.
    pub op: &'static str,
    /// The lane, byte or table index.
    pub index: usize,
    /// The inputs (unused ones zero).
    pub inputs: [f64; 2],
    /// What the backend gave and what was expected.
    pub got: f64,
    /// What the scalar operation gives.
    pub expected: f64,
}

impl core::fmt::Display for LaneError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let [a, b] = self.inputs;
        write!(
            f,
            "{} at lane {}: inputs {a:e} ({:#018x}), {b:e} ({:#018x}): got {:e} ({:#018x}), expected {:e} ({:#018x})",
            self.op,
            self.index,
            a.to_bits(),
            b.to_bits(),
            self.got,
            self.got.to_bits(),
            self.expected,
            self.expected.to_bits()
        )
    }
}

/// Values every lane operation is checked on: signed zeros, subnormals, ±1, halves, the
/// rounding split's edge, huge, ±∞ and NaN (with its sign bit clear and set).
const LANE_VALUES: [f64; 16] = [
    0.0,
    -0.0,
    5e-324,
    -2.5e-310,
    1.0,
    -1.0,
    0.5,
    -3.75,
    255.5,
    2_251_799_813_685_248.0,
    -1e300,
    f64::MAX,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    -f64::NAN,
];

/// A scalar operation a lane operation stands for.
type Binary = fn(f64, f64) -> f64;
/// A scalar comparison a lane mask stands for.
type Compare = fn(f64, f64) -> bool;

/// Same bits, or both NaN (which NaN an operation returns is not part of the contract).
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// Checks each operation of a backend's [`Simd`](crate::kernel::Simd) implementation lane by
/// lane against the scalar operation it stands for, as the kernels rely on it: loads and
/// stores, `+ − × ÷` (IEEE, no fused multiply-add), `abs`, the comparisons (false on NaN,
/// `−0 == +0`), `sign` (set for `−0.0`), `select`, `mask`, `bits`, `all`, the byte operations
/// (`u8_add` wrapping, `low_bytes` in element order), a permutation lookup of every index
/// 0–255, a 16-byte table's lookup of every index 0–15 at every element, bytes loaded in
/// element order (`load_bytes`), and every gradient component of every dimension for every
/// hash 0–255. Run it where
/// the backend's instructions are enabled (inside its `#[target_feature]` function).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::Scalar;
/// assert_eq!(inoise::testing::check_lanes(Scalar), Ok(()));
/// ```
///
/// # Errors
/// The first operation whose result differs, with its inputs.
#[allow(clippy::too_many_lines)]
pub fn check_lanes<S: crate::kernel::Simd>(s: S) -> Result<(), LaneError> {
    use crate::grad::COMPONENTS;
    use crate::lattice::ROUNDER;

    let lanes = S::LANES;
    let err = |op, index, inputs, got, expected| Err(LaneError { op, index, inputs, got, expected });
    let mut buf = [0.0; 64];
    let mut pairs = [[0.0; 2]; 256];
    for (i, p) in pairs.iter_mut().enumerate() {
        *p = [LANE_VALUES[i % 16], LANE_VALUES[i / 16]];
    }
    // Every pair of values, `lanes` at a time.
    for group in pairs.chunks(lanes) {
        let (mut a, mut b) = ([0.0; 64], [0.0; 64]);
        for (i, p) in group.iter().enumerate() {
            (a[i], b[i]) = (p[0], p[1]);
        }
        let (va, vb) = (s.load(&a[..lanes]), s.load(&b[..lanes]));
        let binary: [(&str, S::F, Binary); 4] = [
            ("add", va + vb, |x, y| x + y),
            ("sub", va - vb, |x, y| x - y),
            ("mul", va * vb, |x, y| x * y),
            ("div", va / vb, |x, y| x / y),
        ];
        for (op, v, f) in binary {
            s.store(v, &mut buf[..lanes]);
            for (i, p) in group.iter().enumerate() {
                if !same(buf[i], f(p[0], p[1])) {
                    return err(op, i, *p, buf[i], f(p[0], p[1]));
                }
            }
        }
        s.store(s.abs(va), &mut buf[..lanes]);
        for (i, p) in group.iter().enumerate() {
            if !same(buf[i], p[0].abs()) {
                return err("abs", i, *p, buf[i], p[0].abs());
            }
        }
        let masks: [(&str, S::M, Compare); 4] = [
            ("lt", s.lt(va, vb), |x, y| x < y),
            ("le", s.le(va, vb), |x, y| x <= y),
            ("eq", s.eq(va, vb), |x, y| x == y),
            ("sign", s.sign(va), |x, _| x.is_sign_negative()),
        ];
        for (op, m, f) in masks {
            let bits = s.bits(m);
            s.store(s.select(m, va, vb), &mut buf[..lanes]);
            let mut masked = [0.0; 64];
            s.store(s.mask(m, va), &mut masked[..lanes]);
            let mut all = true;
            for (i, p) in group.iter().enumerate() {
                let want = f(p[0], p[1]);
                all &= want;
                let got = (bits >> i) & 1 == 1;
                if got != want {
                    return err(op, i, *p, f64::from(u8::from(got)), f64::from(u8::from(want)));
                }
                let (sel, msk) = if want { (p[0], p[0]) } else { (p[1], 0.0) };
                if !same(buf[i], sel) {
                    return err("select", i, *p, buf[i], sel);
                }
                if !same(masked[i], msk) {
                    return err("mask", i, *p, masked[i], msk);
                }
            }
            if group.len() == lanes && s.all(m) != all {
                return err("all", 0, group[0], f64::from(u8::from(s.all(m))), f64::from(u8::from(all)));
            }
            let combined = [("and", m & s.lt(va, vb)), ("or", m | s.lt(va, vb)), ("not", !m)];
            for (op, c) in combined {
                let bits_c = s.bits(c);
                for (i, p) in group.iter().enumerate() {
                    let (x, y) = (f(p[0], p[1]), p[0] < p[1]);
                    let want = match op {
                        "and" => x && y,
                        "or" => x || y,
                        _ => !x,
                    };
                    if ((bits_c >> i) & 1 == 1) != want {
                        return err(op, i, *p, f64::from(u8::from(!want)), f64::from(u8::from(want)));
                    }
                }
            }
        }
    }
    // A short load fills the missing lanes with NaN; a block repeats its value.
    s.store(s.load(&[2.5]), &mut buf[..lanes]);
    for (i, v) in buf.iter().enumerate().take(lanes) {
        let want = if i == 0 { 2.5 } else { f64::NAN };
        if !same(*v, want) {
            return err("load", i, [2.5, 0.0], *v, want);
        }
    }
    for (k, chunk) in s.block(s.splat(-7.25)).as_ref().iter().enumerate() {
        s.store(*chunk, &mut buf[..lanes]);
        if buf.iter().take(lanes).any(|v| *v != -7.25) {
            return err("block", k, [-7.25, 0.0], buf[0], -7.25);
        }
    }
    // Bytes: element `i` of a block holding `c + ROUNDER` gives byte `c mod 256` in place `i`.
    let elements = lanes * S::CHUNKS;
    let mut block = s.block(s.splat(0.0));
    for base in [0usize, 100, 250] {
        for (k, chunk) in block.as_mut().iter_mut().enumerate() {
            let mut v = [0.0; 64];
            for (i, x) in v.iter_mut().enumerate().take(lanes) {
                // Cells from −300 up: negative cells too, residues wrapping.
                #[allow(clippy::cast_precision_loss)]
                let cell = (base + k * lanes + i) as f64 - 300.0;
                *x = cell + ROUNDER;
            }
            *chunk = s.load(&v[..lanes]);
        }
        let bytes = s.low_bytes(&block);
        let mut out = [0u8; 64];
        s.store_bytes(bytes, &mut out[..elements]);
        let added = s.u8_add(bytes, s.u8_splat(200));
        let mut sum = [0u8; 64];
        s.store_bytes(added, &mut sum[..elements]);
        for (i, (b, a)) in out.iter().zip(&sum).enumerate().take(elements) {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let want = ((base + i + 512 - 300) % 256) as u8; // cell mod 256, cell = base + i − 300
            if *b != want {
                return err("low_bytes", i, [0.0; 2], f64::from(*b), f64::from(want));
            }
            if *a != want.wrapping_add(200) {
                return err("u8_add", i, [0.0; 2], f64::from(*a), f64::from(want.wrapping_add(200)));
            }
        }
    }
    // Lookups of every index, a block at a time, in a permutation with no fixed pattern.
    let perm = crate::perm::shuffled(0x5EED);
    let table = s.perm(&perm);
    let mut index = [0u8; 256];
    for start in (0..256).step_by(elements.min(256)) {
        let idx = block_bytes(s, |e| start + e);
        s.store_bytes(s.lookup(&table, idx), &mut index[..elements.min(256)]);
        for (i, got) in index.iter().enumerate().take(elements.min(256)) {
            let h = (start + i) % 256;
            if *got != perm[h] {
                return err("lookup", h, [0.0; 2], f64::from(*got), f64::from(perm[h]));
            }
        }
        // Every gradient component of every dimension at these hashes.
        for components in &COMPONENTS {
            for component in components {
                let g = s.grad(component);
                let bytes = s.grad_lookup(&g, idx);
                for k in 0..S::CHUNKS {
                    s.store(s.grad_chunk(&g, &bytes, k, component.integers), &mut buf[..lanes]);
                    for (i, v) in buf.iter().enumerate().take(lanes) {
                        let h = (start + k * lanes + i) % 256;
                        let want = component.values[h % 32];
                        if !same(*v, want) {
                            return err("grad_lookup", h, [0.0; 2], *v, want);
                        }
                    }
                }
            }
        }
    }
    // The one-register table, every index below 16 at every element (a 128-bit shuffle must
    // see the table in each of its lanes).
    let small: [u8; 16] = core::array::from_fn(|i| perm[255 - i]);
    for shift in 0..16 {
        s.store_bytes(
            s.lookup16(&small, block_bytes(s, |e| (shift + e) % 16)),
            &mut index[..elements.min(256)],
        );
        for (i, got) in index.iter().enumerate().take(elements.min(256)) {
            let h = (shift + i) % 16;
            if *got != small[h] {
                return err("lookup16", h, [0.0; 2], f64::from(*got), f64::from(small[h]));
            }
        }
    }
    // Bytes loaded in element order, those from 16 up 0.
    let bytes: [u8; 16] = core::array::from_fn(|i| perm[(3 * i + 7) % 256]);
    let mut back = [0xAAu8; 64];
    s.store_bytes(s.load_bytes(&bytes), &mut back[..elements]);
    for (i, got) in back.iter().enumerate().take(elements) {
        let want = bytes.get(i).copied().unwrap_or(0);
        if *got != want {
            return err("load_bytes", i, [0.0; 2], f64::from(*got), f64::from(want));
        }
    }
    Ok(())
}

/// Checks [`kernel::noise_scalar_hashes`](crate::kernel::noise_scalar_hashes) against
/// [`kernel::noise`](crate::kernel::noise) on backend `s`, bit for bit: values, gradients and
/// the computed masks, in 1 to 4 dimensions, on blocks of one chunk and of every chunk, with
/// coordinates spread over many cells and residues, and NaN, ±∞, `2^51` and `−0` among them.
/// Past the first 16 elements (all the scalar chain takes), nothing may be computed. Run it
/// where the backend's instructions are enabled.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::Scalar;
/// assert_eq!(inoise::testing::check_scalar_hashes(Scalar), Ok(()));
/// ```
///
/// # Errors
/// The first element whose value, gradient or computed bit differs, with its coordinates
/// (the first two axes).
pub fn check_scalar_hashes<S: crate::kernel::Simd>(s: S) -> Result<(), LaneError> {
    scalar_hashes_in::<S, 1>(s)?;
    scalar_hashes_in::<S, 2>(s)?;
    scalar_hashes_in::<S, 3>(s)?;
    scalar_hashes_in::<S, 4>(s)
}

/// [`check_scalar_hashes`] in dimension `D`.
fn scalar_hashes_in<S: crate::kernel::Simd, const D: usize>(s: S) -> Result<(), LaneError> {
    use crate::kernel::{Tables, noise, noise_scalar_hashes};
    let perm = crate::perm::shuffled(0x00C0_FFEE);
    let lanes = S::LANES;
    for fade in [crate::Fade::Quintic, crate::Fade::Cubic] {
        let tables = Tables::<S, D>::new(s, &perm, fade);
        for round in 0..24usize {
            // Coordinate `e` of element `i`: spread over ±150 cells; one element per round an
            // edge value on one axis.
            let mut coords = [[0.0f64; 64]; D];
            for (e, c) in coords.iter_mut().enumerate() {
                for (i, x) in c.iter_mut().enumerate() {
                    #[allow(clippy::cast_precision_loss)]
                    let spread = ((i * 37 + e * 101 + round * 53) % 611) as f64 * 0.4913 - 150.0;
                    *x = if i == round % 16 && e == round % D { LANE_VALUES[round % 16] } else { spread };
                }
            }
            let mut x = [s.block(s.splat(0.0)); D];
            for (b, c) in x.iter_mut().zip(&coords) {
                for (chunk, v) in b.as_mut().iter_mut().zip(c.chunks(lanes)) {
                    *chunk = s.load(v);
                }
            }
            for chunks in [1, S::CHUNKS] {
                let elements = (chunks * lanes).min(64);
                let mask = |m: u64| m & if elements >= 64 { u64::MAX } else { (1 << elements) - 1 };
                let sixteen = mask(u64::MAX) & 0xFFFF;
                let (a, b) = (
                    noise::<S, D, 0>(s, &tables, &x, chunks),
                    noise_scalar_hashes::<S, D, 0>(s, &tables, &x, chunks),
                );
                let (ag, bg) = (
                    noise::<S, D, D>(s, &tables, &x, chunks),
                    noise_scalar_hashes::<S, D, D>(s, &tables, &x, chunks),
                );
                let at = |i: usize| [coords[0][i % 64], coords[D - 1][i % 64]];
                for (got, want, g) in
                    [(b.computed, a.computed, bg.computed), (bg.computed, ag.computed, b.computed)]
                {
                    if mask(got) != mask(want) & sixteen || mask(g) != mask(got) {
                        let i = (mask(got) ^ (mask(want) & sixteen)).trailing_zeros() as usize;
                        #[allow(clippy::cast_precision_loss)]
                        return Err(LaneError {
                            op: "noise_scalar_hashes computed",
                            index: i,
                            inputs: at(i),
                            got: (got >> (i % 64) & 1) as f64,
                            expected: ((want & sixteen) >> (i % 64) & 1) as f64,
                        });
                    }
                }
                let (mut want_buf, mut got_buf) = ([0.0; 64], [0.0; 64]);
                for k in 0..chunks {
                    let pairs = [(a.value, b.value), (ag.value, bg.value)]
                        .into_iter()
                        .chain(ag.grad.iter().zip(&bg.grad).map(|(p, q)| (*p, *q)));
                    for (n, (want, got)) in pairs.enumerate() {
                        s.store(want.as_ref()[k], &mut want_buf[..lanes]);
                        s.store(got.as_ref()[k], &mut got_buf[..lanes]);
                        for (l, (&w, &g)) in want_buf.iter().zip(&got_buf).enumerate().take(lanes) {
                            let i = k * lanes + l;
                            if b.computed >> (i % 64) & 1 == 1 && !same(g, w) {
                                let op = if n < 2 {
                                    "noise_scalar_hashes value"
                                } else {
                                    "noise_scalar_hashes gradient"
                                };
                                return Err(LaneError { op, index: i, inputs: at(i), got: g, expected: w });
                            }
                        }
                    }
                }
            }
        }
    }
    Ok(())
}

/// Byte `byte(e) mod 256` at every element `e` of a block, made as the kernels make their
/// bytes: `low_bytes` of `byte(e) + 1.5·2^52`.
fn block_bytes<S: crate::kernel::Simd>(s: S, byte: impl Fn(usize) -> usize) -> S::U8 {
    let mut block = s.block(s.splat(0.0));
    for (k, chunk) in block.as_mut().iter_mut().enumerate() {
        let mut v = [0.0; 64];
        for (i, x) in v.iter_mut().enumerate().take(S::LANES) {
            #[allow(clippy::cast_precision_loss)]
            let h = (byte(k * S::LANES + i) % 256) as f64;
            *x = h + crate::lattice::ROUNDER;
        }
        *chunk = s.load(&v[..S::LANES]);
    }
    s.low_bytes(&block)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scalar_lanes_pass_their_own_check() {
        assert_eq!(check_lanes(crate::kernel::Scalar), Ok(()));
    }

    /// The fade bounds the derivative tolerances rest on are the sampled maxima: no smaller
    /// (a bound) and within 0.5 % (not loose). Differences of `Fade::eval` over `[2h, 1 − 2h]`
    /// (`f‴` peaks at the ends, where the sample is 0.2 % below it).
    #[test]
    fn the_fade_derivative_bounds_are_the_maxima() {
        for fade in [crate::Fade::Quintic, crate::Fade::Cubic] {
            let bounds = tolerance::fade_derivative_bounds(fade);
            assert_eq!(bounds[0], fade.max_slope());
            let f = |t: f64| fade.eval(t);
            let h = 1e-4;
            let mut max = [0.0f64; 3];
            for i in 0..=1000 {
                let t = 2.0 * h + (1.0 - 4.0 * h) * f64::from(i) / 1000.0;
                let d1 = (f(t + h) - f(t - h)) / (2.0 * h);
                let d2 = (f(t + h) - 2.0 * f(t) + f(t - h)) / (h * h);
                let d3 =
                    (f(t + 2.0 * h) - 2.0 * f(t + h) + 2.0 * f(t - h) - f(t - 2.0 * h)) / (2.0 * h * h * h);
                for (m, d) in max.iter_mut().zip([d1, d2, d3]) {
                    *m = m.max(d.abs());
                }
            }
            for k in 0..3 {
                assert!(
                    max[k] <= bounds[k] * (1.0 + 1e-4),
                    "{fade:?} f^({}) sampled {} > {}",
                    k + 1,
                    max[k],
                    bounds[k]
                );
                assert!(
                    max[k] >= bounds[k] * (1.0 - 5e-3),
                    "{fade:?} f^({}) sampled {} ≪ {}",
                    k + 1,
                    max[k],
                    bounds[k]
                );
            }
        }
    }

    #[test]
    fn the_walks_are_one_ulp_apart_and_counted() {
        assert_eq!(edge_coordinates().count(), EDGE_COUNT);
        let walk: [f64; 9] = core::array::from_fn(|k| edge_coordinates().nth(9 + k).unwrap_or(0.0));
        for pair in walk.windows(2) {
            assert_eq!(pair[1].to_bits(), pair[0].next_up().to_bits());
        }
        assert_eq!(walk[4], 1.0);
    }
}
