//! Periodic fields: the lattice index of each axis taken modulo a period of 1 to 256 before
//! hashing (docs/MATH.md §8).

use core::fmt;
use core::num::NonZeroU16;

/// The period of every axis of the plain field: the permutation's length.
pub(crate) const PLAIN: [u16; 4] = [256; 4];

/// Why [`Perlin::with_period`](crate::Perlin::with_period) rejected a period.
///
/// ```
/// use inoise_core::{Perlin, PeriodError};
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
    pub(crate) fn of<const D: usize>(period: &[u16; 4]) -> [Self; D] {
        let mut out = [Self::PLAIN; D];
        for (o, &p) in out.iter_mut().zip(period) {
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

    /// `cell mod period` for an integer-valued `cell` of any magnitude, exactly: `fmod` is
    /// exact in IEEE arithmetic, and adding the period to a negative remainder (an integer
    /// above `−256`) is too. NaN and ±∞ give 0 (their callers return NaN anyway).
    pub(crate) fn residue(self, cell: f64) -> u8 {
        let p = f64::from(self.len());
        let r = libm::fmod(cell, p);
        let r = if r < 0.0 { r + p } else { r };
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residues_are_floor_mod() {
        for p in [1u16, 2, 3, 7, 100, 255, 256] {
            let [period] = Period::of::<1>(&[p, 0, 0, 0]);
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
