//! Periodic fields: the lattice index of each axis taken modulo a period of 1 to 256 before
//! hashing (docs/MATH.md §8).

use core::fmt;
use core::num::NonZeroU16;

use crate::fade::{CornerWeights, Fade};
use crate::grad::grad_of;
use crate::lattice::split;

/// The period of every axis of the plain field: the permutation's length.
pub(crate) const PLAIN: [u16; 4] = [256; 4];

/// Why [`Perlin::with_period`](crate::Perlin::with_period) rejected a period.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Perlin, PeriodError};
/// let err = Perlin::improved().with_period([16, 0, 16, 16]).unwrap_err();
/// assert_eq!(err, PeriodError { axis: 1, value: 0 });
/// assert_eq!(err.to_string(), "the period of axis 1 must be in 1..=256, got 0");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PeriodError {
    /// The axis (0 to 3) whose period is out of range.
    pub axis: usize,
    /// The period given for it.
    pub value: u16,
}

impl fmt::Display for PeriodError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the period of axis {} must be in 1..=256, got {}", self.axis, self.value)
    }
}

impl core::error::Error for PeriodError {}

/// Checks that every period is in `1..=256`; the first one out of range is the error.
pub(crate) fn validate(period: [u16; 4]) -> Result<[u16; 4], PeriodError> {
    match period.iter().position(|&p| !(1..=256).contains(&p)) {
        Some(axis) => Err(PeriodError { axis, value: period[axis] }),
        None => Ok(period),
    }
}

/// One axis's period, for reducing lattice cells: in `1..=256` (zero is unrepresentable, so
/// the remainders below cannot divide by it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Period(NonZeroU16);

impl Period {
    pub(crate) const PLAIN: Self = Self(NonZeroU16::MIN.saturating_add(255));

    /// The first `D` periods of a validated `period` (`D ≤ 4`).
    pub(crate) fn of<const D: usize>(period: [u16; 4]) -> [Self; D] {
        let mut out = [Self::PLAIN; D];
        for (o, p) in out.iter_mut().zip(period) {
            if let Some(p) = NonZeroU16::new(p) {
                *o = Self(p);
            }
        }
        out
    }

    /// The period as a count of residues.
    pub(crate) fn len(self) -> u16 {
        self.0.get()
    }

    /// `cell mod period` for an integer-valued `cell` of any magnitude, exactly: below 2^52
    /// by a floored quotient, beyond by `fmod` (exact in IEEE arithmetic), a negative
    /// remainder (an integer above `−256`) plus the period. NaN and ±∞ give 0 (their callers
    /// return NaN anyway).
    pub(crate) fn residue(self, cell: f64) -> u8 {
        let p = f64::from(self.len());
        let r = if cell.abs() < 4_503_599_627_370_496.0 {
            // Below 2^52, `cell / p` is within half an ulp < 1/(2p) of `k + j/p`, so it never
            // rounds onto or across an integer: its floor is exact, and so is `cell − k·p`.
            cell - p * libm::floor(cell / p)
        } else {
            let r = libm::fmod(cell, p);
            if r < 0.0 { r + p } else { r }
        };
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let residue = r as u8; // an integer in [0, p) ⊂ [0, 255]; NaN saturates to 0
        residue
    }

    /// `(r + k) mod period` for a residue `r < period`.
    pub(crate) fn add(self, r: u8, k: u16) -> u8 {
        #[allow(clippy::cast_possible_truncation)]
        let sum = ((u16::from(r) + k) % self.0) as u8; // below the period, so ≤ 255
        sum
    }
}

/// The noise of a periodic field at `p`, and with `G = D` its gradient: the `2^D` corners of
/// the cell, each hashed from its residues mod the periods (first axis outermost, as the
/// kernels do), `value = Σ_corners Π_e w_e · g·(p − L)`. The value's operations do not depend
/// on `G`, so a derivative's value is the point value bit for bit. NaN or ±∞ gives NaN
/// (their fractions are NaN).
pub(crate) fn point<const D: usize, const G: usize>(
    perm: &[u8; 256],
    fade: Fade,
    periods: [Period; D],
    p: [f64; D],
) -> (f64, [f64; G]) {
    const { assert!(G == 0 || G == D, "gradients: none or one per axis") };
    let mut low = [0u8; D];
    let mut high = [0u8; D];
    let mut t = [0.0; D];
    let mut w = [CornerWeights { w_lo: 0.0, w_hi: 0.0, psi_lo: 0.0, psi_hi: 0.0 }; D];
    let mut dw = w;
    for e in 0..D {
        let s = split(p[e]);
        low[e] = periods[e].residue(s.cell);
        high[e] = periods[e].add(low[e], 1);
        t[e] = s.t;
        w[e] = fade.at(s.t);
        if G > 0 {
            dw[e] = fade.at_slope(s.t);
        }
    }
    let (mut value, mut grad) = (0.0, [0.0; G]);
    for corner in 0..(1usize << D) {
        // Bit `D − 1 − e` of `corner`: axis `e` at the cell's high side.
        let up = |e: usize| (corner >> (D - 1 - e)) & 1 == 1;
        let mut hash = 0u8;
        let mut weight = 1.0;
        for e in 0..D {
            let (r, we) = if up(e) { (high[e], w[e].w_hi) } else { (low[e], w[e].w_lo) };
            hash = perm[usize::from(hash.wrapping_add(r))];
            weight *= we;
        }
        let g = grad_of::<D>(hash);
        let mut dot = 0.0;
        for e in 0..D {
            dot += g[e] * if up(e) { t[e] - 1.0 } else { t[e] };
        }
        value += weight * dot;
        if G > 0 {
            for (j, gj) in grad.iter_mut().enumerate() {
                let mut others = 1.0;
                for e in (0..D).filter(|&e| e != j) {
                    others *= if up(e) { w[e].w_hi } else { w[e].w_lo };
                }
                let dwj = if up(j) { dw[j].w_hi } else { dw[j].w_lo };
                *gj += dwj * others * dot + weight * g[j];
            }
        }
    }
    (value, grad)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residues_are_floor_mod() {
        for p in [1u16, 2, 3, 7, 100, 255, 256] {
            let [period] = Period::of::<1>([p, 0, 0, 0]);
            for cell in [-1000.0, -257.0, -256.0, -7.0, -1.0, -0.0, 0.0, 1.0, 6.0, 7.0, 255.0, 256.0, 1e6] {
                let want = cell - f64::from(p) * libm::floor(cell / f64::from(p));
                assert_eq!(f64::from(period.residue(cell)), want, "cell {cell} period {p}");
            }
            // Far beyond 2^53, where every double is an integer: 2^60 = 2^60 mod p exactly.
            let big = 1_152_921_504_606_846_976.0_f64;
            let want = (1u128 << 60) % u128::from(p);
            assert_eq!(u128::from(period.residue(big)), want);
            assert_eq!(u128::from(period.residue(-big)), (u128::from(p) - want) % u128::from(p));
        }
    }

    #[test]
    fn validation_names_the_axis() {
        assert_eq!(validate([1, 256, 7, 100]), Ok([1, 256, 7, 100]));
        assert_eq!(validate([5, 5, 257, 0]), Err(PeriodError { axis: 2, value: 257 }));
        assert_eq!(validate([0, 5, 5, 5]), Err(PeriodError { axis: 0, value: 0 }));
    }
}
