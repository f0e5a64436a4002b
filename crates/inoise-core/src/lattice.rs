//! Splitting a coordinate exactly into a lattice cell and a fraction (docs/MATH.md §6): the
//! rounding split every backend runs on its lanes, and the scalar split with its far path.

use crate::kernel::lanes::{Scalar, Simd};

/// `1.5 · 2^52`: for `|x| < 2^51`, `x + ROUNDER` lies in `[2^52, 2^53)`, where the spacing of
/// doubles is 1, so the addition rounds `x` to the nearest integer and the low mantissa bits
/// hold that integer plus `2^51` (≡ 0 mod 256).
pub(crate) const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// Below `2^51` in magnitude the rounding addition is exact up to its intended rounding.
pub(crate) const ROUNDABLE: f64 = 2_251_799_813_685_248.0;

/// `x = cell + t` for `|x| < 2^51`: `cell` from the rounding addition, branch-free and without
/// a float–integer conversion, one lower where that rounded up.
///
/// The one inexact case: for `x` in `(−2^−54, 0)`, `x + 1` rounds to 1, so the fraction would
/// be 1; `x` is taken as the lattice point 0, a displacement below `2^−54`. `−0.0` is 0.
#[inline(always)]
pub(crate) fn split_near<S: Simd>(s: S, x: S::F) -> (S::F, S::F) {
    let (one, zero, rounder) = (s.splat(1.0), s.splat(0.0), s.splat(S::ROUNDER));
    let nearest = (x + rounder) - rounder;
    // The sign bit, not `x < nearest`: it also catches −0.0 (fixed by the carry below). A
    // coin flip for random input, so a mask, never a branch.
    let below = s.sign(x - nearest);
    let cell = nearest - s.mask(below, one);
    let t = x - cell;
    let carry = s.le(one, t);
    (s.select(carry, cell + one, cell), s.select(carry, zero, t))
}

/// One axis of a block split at the lattice: `x = cell + t`, `t` in `[0, 1)`.
#[derive(Clone, Copy)]
pub(crate) struct BlockSplit<S: Simd> {
    /// `floor(x)` (an integer-valued float).
    pub cell: S::Block,
    /// `x − cell`.
    pub t: S::Block,
    /// `cell mod 256`, per element.
    pub residue: S::U8,
    /// Bit `i` set where element `i` was split exactly (and so can be computed here).
    pub ok: u64,
}

/// The first `chunks` chunks of a block split at the lattice. On lanes, [`split_near`]: exact
/// for `|x| < 2^51`, the other lanes (huge, NaN, ±∞) not `ok`. On the one-lane [`Scalar`]
/// backend, [`split`] with its far path: every input, always `ok` (non-finite input gives a
/// NaN fraction).
#[inline(always)]
pub(crate) fn split_block<S: Simd>(s: S, x: &S::Block, chunks: usize) -> BlockSplit<S> {
    if S::LANES * S::CHUNKS == 1 {
        // A one-lane backend: its own split of every input.
        let x0 = x.as_ref().first().copied().unwrap_or_else(|| s.splat(f64::NAN));
        let (cell, t, residue) = s.split_one(x0);
        return BlockSplit { cell: s.block(cell), t: s.block(t), residue: s.u8_splat(residue), ok: 1 };
    }
    let (mut cell, mut t, mut biased) = (*x, *x, *x);
    let mut ok = 0;
    let parts = cell.as_mut().iter_mut().zip(t.as_mut()).zip(biased.as_mut());
    for (k, ((c, f), b)) in parts.enumerate().take(chunks) {
        let xk = *b;
        let (ck, tk) = split_near(s, xk);
        ok |= s.bits(s.lt(s.abs(xk), s.splat(S::ROUNDABLE))) << (k * S::LANES);
        *b = ck + s.splat(S::ROUNDER);
        *c = ck;
        *f = tk;
    }
    BlockSplit { cell, t, residue: s.low_bytes(&biased), ok }
}

/// Beyond 2^52 in magnitude every `f64` is an integer.
const ALL_INTEGERS: f64 = 4_503_599_627_370_496.0;

/// A coordinate split as `x = cell + t`, exactly (up to one case below).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Split {
    /// `floor(x)`, an integer-valued float (any magnitude up to `f64::MAX`).
    pub cell: f64,
    /// `cell mod 256`, exact for every finite `x`.
    pub residue: u8,
    /// `x - cell` in `[0, 1)`; NaN when `x` is not finite.
    pub t: f64,
}

/// Splits `x` into lattice cell, its residue mod 256, and the fraction in the cell.
///
/// For `|x| < 2^51` the cell comes from the rounding addition of [`split_near`], the
/// same code every SIMD backend runs; larger magnitudes go through [`split_far`]. The one
/// inexact case: for `x` in `(-2^-54, 0)`, `x + 1` rounds to 1, so `x` is taken as the lattice
/// point 0, a displacement below 2^-54.
#[inline(always)]
pub(crate) fn split(x: f64) -> Split {
    if x.abs() < ROUNDABLE {
        let (cell, t) = split_near(Scalar, x);
        // `cell + ROUNDER` holds the cell in its low mantissa bits (see `ROUNDER`).
        #[allow(clippy::cast_possible_truncation)]
        let residue = (cell + ROUNDER).to_bits() as u8;
        Split { cell, residue, t }
    } else {
        split_far(x)
    }
}

/// [`split`] for `|x| ≥ 2^51`, ±∞ and NaN.
///
/// Below 2^52 the cell goes through an `i64`, exact there; beyond, `x` is already an
/// integer and its residue is reduced as a float, exactly. Never an `as i32` cast: that
/// saturates past 2^31 and breaks periodicity far from the origin.
#[inline(never)]
fn split_far(x: f64) -> Split {
    if x.abs() < ALL_INTEGERS {
        #[allow(clippy::cast_possible_truncation)]
        let mut i = x as i64;
        #[allow(clippy::cast_precision_loss)]
        if (i as f64) > x {
            i -= 1;
        }
        // No fraction reaches 1 here: |x| ≥ 2^51.
        #[allow(clippy::cast_precision_loss)]
        let t = x - i as f64;
        #[allow(clippy::cast_precision_loss, clippy::cast_sign_loss)]
        Split { cell: i as f64, residue: (i & 255) as u8, t }
    } else {
        // Integer-valued, or ±∞/NaN (then t is NaN and the residue is irrelevant).
        // x / 256 and 256·floor(x / 256) are exact, and so is the difference (< 256).
        let r = x - 256.0 * libm::floor(x / 256.0);
        // `x − x`: 0 for a finite x, NaN for ±∞ and NaN.
        #[allow(clippy::eq_op)]
        let t = x - x;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let residue = r as u8; // r is an integer in [0, 256); NaN saturates to 0
        Split { cell: x, residue, t }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_are_exact_and_in_range() {
        let cases: [(f64, f64, u8, f64); 10] = [
            (0.0, 0.0, 0, 0.0),
            (-0.0, 0.0, 0, 0.0),
            (0.75, 0.0, 0, 0.75),
            (-0.25, -1.0, 255, 0.75),
            (-1.0, -1.0, 255, 0.0),
            (255.5, 255.0, 255, 0.5),
            (256.5, 256.0, 0, 0.5),
            (-256.5, -257.0, 255, 0.5),
            (4_503_599_627_370_497.0, 4_503_599_627_370_497.0, 1, 0.0),
            (-4_503_599_627_370_497.0, -4_503_599_627_370_497.0, 255, 0.0),
        ];
        for (x, cell, residue, t) in cases {
            let s = split(x);
            assert_eq!((s.cell, s.residue, s.t), (cell, residue, t), "x = {x:e} ({:#x})", x.to_bits());
        }
    }

    #[test]
    fn tiny_negative_rounds_to_the_lattice_point() {
        let s = split(-1e-300);
        assert_eq!((s.cell, s.residue, s.t), (0.0, 0, 0.0));
        let s = split(-f64::EPSILON);
        assert_eq!(s.cell, -1.0);
        assert!(s.t < 1.0);
    }

    fn assert_split_is_floor(x: f64) {
        let s = split(x);
        let cell = libm::floor(x);
        let residue = cell - 256.0 * libm::floor(cell / 256.0);
        let t = x - cell;
        // The one documented exception: a fraction that rounds up to 1 is the point above.
        let expected = if t >= 1.0 { (cell + 1.0, (residue + 1.0) % 256.0, 0.0) } else { (cell, residue, t) };
        assert_eq!((s.cell, f64::from(s.residue), s.t), expected, "x = {x:e} ({:#x})", x.to_bits());
    }

    /// Every split agrees with `libm::floor` and a residue reduced by exact float arithmetic,
    /// on both sides of the 2^51 and 2^52 switch points and across magnitudes.
    #[test]
    fn agrees_with_floor_everywhere() {
        for x in [255.999_999_999, -1e-300, -1e-17].into_iter().chain(crate::testing::edge_coordinates()) {
            if x.is_finite() {
                assert_split_is_floor(x);
            }
        }
        for edge in [ROUNDABLE, ALL_INTEGERS] {
            let (mut up, mut down) = (edge, edge);
            for _ in 0..8 {
                for x in [up, -up, down, -down] {
                    assert_split_is_floor(x);
                }
                up = f64::from_bits(up.to_bits() + 1);
                down = f64::from_bits(down.to_bits() - 1);
            }
        }
        // A Weyl walk over bit patterns, mixed: every exponent, both signs.
        let mut state = 0x9E37_79B9_7F4A_7C15_u64;
        for _ in 0..20_000 {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let x = f64::from_bits(state ^ (state >> 29));
            if x.is_finite() {
                assert_split_is_floor(x);
                // The same mantissa at every magnitude from 2^-8 to 2^60.
                for k in -8..=60 {
                    assert_split_is_floor(libm::ldexp(libm::frexp(x).0, k));
                }
            }
        }
    }

    #[test]
    fn huge_values_reduce_exactly() {
        // 2^60 + 256·k + r: the residue is r whatever the magnitude.
        let x = 1_152_921_504_606_846_976.0 + 512.0 * 3.0 + 256.0; // ulp is 256 here
        assert_eq!(split(x).residue, 0);
        assert_eq!(split(f64::MAX).residue, 0);
        assert_eq!(split(-f64::MAX).residue, 0);
        // 9.3e18 = 93·10^17 and 2^17 divides 10^17, so it is ≡ 0 (mod 256).
        assert_eq!(split(9.3e18).residue, 0);
        assert_eq!(split(2f64.powi(53) + 2.0).residue, 2);
    }

    #[test]
    fn non_finite_gives_nan_fraction() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(split(x).t.is_nan());
        }
    }
}
