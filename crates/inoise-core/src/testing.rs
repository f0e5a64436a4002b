//! Test support shared by the workspace's unit tests, integration tests and fuzz targets
//! (feature `testing`): the one table of test tolerances, each derived from the accuracy
//! contract in the crate docs, and the one generator of edge-case coordinates. Not part of the
//! stable API: it changes with the tests.
//!
//! ```
//! use inoise_core::testing::{edge_coordinates, tolerance};
//! let n = inoise_core::Perlin::improved();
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
    /// A gradient against a central difference `(f(x + h) − f(x − h)) / 2h` with `h = 1e-6`:
    /// the truncation error `h²·max|f‴|/6` is below 1e-9 for the bounded fades, the rounding
    /// error `2·POINT_F64 / 2h` is 1e-8; 1e-6 leaves room for both.
    pub const DERIV_FD: f64 = 1e-6;
    /// The step of those central differences.
    pub const FD_STEP: f64 = 1e-6;
    /// A box gradient against (mean over the high face − mean over the low face) / width, for
    /// widths ≥ 0.5: two means each within [`MEAN_F64`], divided by the width, with room.
    pub const FACE_DIFFERENCE: f64 = 1e-9;
    /// A box gradient against quadrature of the point gradient (the gradient of the mean is
    /// the mean of the gradient): as for the means.
    pub const MEAN_DERIV_F64: f64 = MEAN_F64;
}

/// Lattice lines and switch points the walks centre on: 0, ±1, ±255, ±256 (residue wrap),
/// the rounding split's end 2⁵¹ and 2⁵² (every double an integer beyond), a far 10¹⁵.
pub const CENTRES: [f64; 10] = [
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
pub const EDGE_COUNT: usize = CENTRES.len() * 9 + SPECIAL.len();

/// The edge-case coordinates: 4-ulp walks on both sides of every lattice line and switch
/// point in [`CENTRES`], then the [`SPECIAL`] values: [`EDGE_COUNT`] values, the same every
/// run.
pub fn edge_coordinates() -> impl Iterator<Item = f64> {
    CENTRES.into_iter().flat_map(|c| (-4..=4).map(move |k| ulps(c, k))).chain(SPECIAL)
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

#[cfg(test)]
mod tests {
    use super::*;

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
