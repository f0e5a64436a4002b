//! The public noise generator: a permutation and a fade curve.

use crate::axis::AxisWeights;
use crate::corners;
use crate::fade::Fade;
use crate::float::{widen, Float};
use crate::grad::grad_of;
use crate::kernel::{self, Scalar, Tables};
use crate::perm::{self, PermutationError, REFERENCE_PERMUTATION};
use crate::sum;
use crate::tables::{self, Tables2};
use crate::tables3::{self, Tables3};

/// Prefix-sum tables built for a field's permutation, where it has them: 2D (O(1) boxes) and
/// 3D (O(n) boxes).
/// Each coordinate as a one-element block of the [`Scalar`] kernels.
#[inline(always)]
fn lanes<const D: usize>(p: [f64; D]) -> [[f64; 1]; D] {
    let mut out = [[0.0]; D];
    for (o, v) in out.iter_mut().zip(p) {
        *o = [v];
    }
    out
}

#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Accel<'a> {
    pub two: Option<Tables2<'a>>,
    pub three: Option<Tables3<'a>>,
}

/// A Perlin noise field: point samples (`noise1`..`noise4`) and exact box means
/// (`inoise1`..`inoise4`) of the same field. 257 bytes, `Copy`, no allocation.
///
/// ```
/// use inoise_core::Perlin;
/// let n = Perlin::improved();
/// let point: f64 = n.noise2([1.25, 3.5]);
/// let mean: f64 = n.inoise2([1.0, 3.0], [1.5, 4.0]); // average over a 0.5 × 1 box
/// assert!(point.abs() <= inoise_core::BOUND_2D && mean.abs() <= inoise_core::BOUND_2D);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Perlin {
    perm: [u8; 256],
    fade: Fade,
    /// `perm` is [`REFERENCE_PERMUTATION`] (so its compile-time tables apply); derived from
    /// `perm`, kept to save a 256-byte comparison per large box.
    reference: bool,
}

impl Default for Perlin {
    /// [`Perlin::improved`].
    fn default() -> Self {
        Self::improved()
    }
}

impl Perlin {
    /// Perlin's reference permutation with the quintic fade: `noise3` is Ken Perlin's
    /// `ImprovedNoise` (2002).
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// assert_eq!(n.noise3([0.5, 0.5, 0.5]), -0.25);
    /// ```
    #[must_use]
    pub const fn improved() -> Self {
        Self { perm: REFERENCE_PERMUTATION, fade: Fade::Quintic, reference: true }
    }

    /// Perlin's reference permutation with the cubic fade of the original (1985) noise.
    ///
    /// ```
    /// let c = inoise_core::Perlin::classic();
    /// assert_eq!(c.fade(), inoise_core::Fade::Cubic);
    /// ```
    #[must_use]
    pub const fn classic() -> Self {
        Self { perm: REFERENCE_PERMUTATION, fade: Fade::Cubic, reference: true }
    }

    /// A field whose permutation is the reference table shuffled by `seed`, quintic fade.
    ///
    /// The shuffle is fixed by this documentation and the same on every platform: for `i`
    /// from 255 down to 1, draw `r` from `SplitMix64` seeded with `seed` (Steele, Lea, Flood
    /// 2014: state `+= 0x9E37_79B9_7F4A_7C15`, then the two xor-shift-multiply rounds), take
    /// `j = ((r >> 32) * (i + 1)) >> 32`, and swap entries `i` and `j`.
    ///
    /// ```
    /// use inoise_core::Perlin;
    /// let a = Perlin::seeded(7);
    /// assert_eq!(a, Perlin::seeded(7));
    /// assert_ne!(a.permutation(), Perlin::seeded(8).permutation());
    /// ```
    #[must_use]
    pub const fn seeded(seed: u64) -> Self {
        let perm = perm::shuffled(seed);
        Self { perm, fade: Fade::Quintic, reference: perm::is_reference(&perm) }
    }

    /// A field on your own permutation, quintic fade. Errors unless `table` holds each of
    /// `0..=255` exactly once.
    ///
    /// ```
    /// use inoise_core::{Perlin, PermutationError};
    /// let identity: Vec<u8> = (0..=255).collect();
    /// assert!(Perlin::from_permutation(&identity).is_ok());
    /// assert_eq!(Perlin::from_permutation(&[1, 2, 3]), Err(PermutationError::WrongLength(3)));
    /// ```
    ///
    /// # Errors
    /// [`PermutationError::WrongLength`] unless there are 256 entries,
    /// [`PermutationError::Repeated`] if a value occurs twice.
    pub fn from_permutation(table: &[u8]) -> Result<Self, PermutationError> {
        let perm = perm::validate(table)?;
        Ok(Self { perm, fade: Fade::Quintic, reference: perm::is_reference(&perm) })
    }

    /// The same permutation with another fade curve.
    ///
    /// ```
    /// use inoise_core::{Fade, Perlin};
    /// assert_eq!(Perlin::improved().with_fade(Fade::Cubic), Perlin::classic());
    /// ```
    #[must_use]
    pub const fn with_fade(self, fade: Fade) -> Self {
        Self { perm: self.perm, fade, reference: self.reference }
    }

    /// The permutation table.
    ///
    /// ```
    /// assert_eq!(inoise_core::Perlin::improved().permutation()[0], 151);
    /// ```
    #[must_use]
    pub const fn permutation(&self) -> &[u8; 256] {
        &self.perm
    }

    /// The fade curve.
    ///
    /// ```
    /// assert_eq!(inoise_core::Perlin::improved().fade(), inoise_core::Fade::Quintic);
    /// ```
    #[must_use]
    pub const fn fade(&self) -> Fade {
        self.fade
    }

    #[inline(always)]
    pub(crate) fn point<T: Float, const D: usize>(&self, p: [T; D]) -> T {
        let (v, _) = kernel::noise(Scalar, &Tables::new(Scalar, self), &lanes(widen(p)), 1);
        T::from_f64(v[0])
    }

    /// The box mean in `f64`: NaN for any non-finite coordinate, axes swapped where reversed.
    ///
    /// The kernel takes boxes crossing at most one lattice line per axis (and all-degenerate
    /// ones); the rest, non-finite coordinates among them (whose cells are ±∞ or NaN, so never
    /// within one line of the other end), go to [`Self::large_box_mean`].
    ///
    /// `accel` holds prefix sums built for this permutation, if any.
    #[inline]
    pub(crate) fn box_mean<T: Float, const D: usize>(&self, lo: [T; D], hi: [T; D], accel: Accel<'_>) -> T {
        let (lo, hi) = (widen(lo), widen(hi));
        let (v, ok) = kernel::box_mean(Scalar, &Tables::new(Scalar, self), &lanes(lo), &lanes(hi), 1);
        if ok == 0 {
            return T::from_f64(self.large_box_mean(lo, hi, accel));
        }
        T::from_f64(v[0])
    }

    /// Boxes crossing two or more lattice lines on some axis, and non-finite input. Out of
    /// line so the small-box path stays compact.
    #[inline(never)]
    fn large_box_mean<const D: usize>(&self, lo: [f64; D], hi: [f64; D], accel: Accel<'_>) -> f64 {
        if lo.iter().chain(&hi).any(|v| !v.is_finite()) {
            return f64::NAN;
        }
        let axes: [AxisWeights; D] = core::array::from_fn(|e| {
            let (a, b) = if lo[e] <= hi[e] { (lo[e], hi[e]) } else { (hi[e], lo[e]) };
            AxisWeights::mean(self.fade, a, b)
        });
        if let ([x, y], Some(t)) = (axes.as_slice(), accel.two) {
            return tables::box_mean2(&self.perm, t, x, y);
        }
        if let ([x, y, z], Some(t)) = (axes.as_slice(), accel.three) {
            // O(n) in the first axis's length, when that beats the general sums.
            let (direct, windowed) = sum::estimates(&axes);
            if tables3::cost(x, y, z) < direct.min(windowed) {
                return tables3::box_mean3(t, x, y, z);
            }
        }
        // A few cells per axis (at most 8 lattice points mod 256): the small-box kernel's
        // contraction, up to 8^D points, beats the general sums.
        if D >= 2 {
            if let Some(value) = corners::contract_few(self, &axes) {
                return value;
            }
        }
        sum::contract(&self.perm, &axes, grad_of::<D>)
    }

    /// The compile-time tables, when this is the reference permutation and the `tables`
    /// feature is on.
    #[inline(always)]
    #[cfg_attr(not(feature = "tables"), allow(clippy::unused_self))]
    pub(crate) fn reference_accel(&self) -> Accel<'static> {
        #[cfg(feature = "tables")]
        if self.reference {
            return Accel { two: Some(tables::REFERENCE_TABLES2), three: Some(tables3::REFERENCE_TABLES3) };
        }
        Accel::default()
    }

    /// [`Self::noise1`] on a one-element array, so fBm can treat every dimension alike.
    #[inline]
    pub(crate) fn noise1_arr(&self, p: [f64; 1]) -> f64 {
        self.noise1(p[0])
    }

    /// [`Self::inoise1`] on one-element arrays.
    #[inline]
    pub(crate) fn inoise1_arr(&self, lo: [f64; 1], hi: [f64; 1]) -> f64 {
        self.inoise1(lo[0], hi[0])
    }

    /// 1D noise at `x`.
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// assert_eq!(n.noise1(3.0), 0.0); // zero at every lattice point
    /// assert!(n.noise1(3.5f32).abs() <= inoise_core::BOUND_1D as f32);
    /// ```
    #[must_use]
    #[inline]
    pub fn noise1<T: Float>(&self, x: T) -> T {
        self.point([x])
    }

    /// 2D noise at `p`.
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// assert_eq!(n.noise2([-4.0, 9.0]), 0.0);
    /// ```
    #[must_use]
    #[inline]
    pub fn noise2<T: Float>(&self, p: impl Into<[T; 2]>) -> T {
        self.point(p.into())
    }

    /// 3D noise at `p`: Perlin's `ImprovedNoise.noise(x, y, z)` for [`Perlin::improved`].
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// let v: f64 = n.noise3([-3.14, -42.5, 7.25]);
    /// assert!((v + 0.7063475021053753).abs() < 1e-14);
    /// ```
    #[must_use]
    #[inline]
    pub fn noise3<T: Float>(&self, p: impl Into<[T; 3]>) -> T {
        self.point(p.into())
    }

    /// 4D noise at `p`.
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// assert!(n.noise4([0.1f64, 0.2, 0.3, 0.4]).abs() <= inoise_core::BOUND_4D);
    /// assert!(n.noise4([f64::NAN, 0.0, 0.0, 0.0]).is_nan());
    /// ```
    #[must_use]
    #[inline]
    pub fn noise4<T: Float>(&self, p: impl Into<[T; 4]>) -> T {
        self.point(p.into())
    }

    /// The exact mean of [`noise1`](Self::noise1) over `[lo, hi]`.
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// // A whole period averages to zero; a degenerate interval is the point value.
    /// assert!(n.inoise1(0.0f64, 256.0).abs() < 1e-15);
    /// assert_eq!(n.inoise1(0.3, 0.3), n.noise1(0.3));
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise1<T: Float>(&self, lo: T, hi: T) -> T {
        self.box_mean([lo], [hi], Accel::default())
    }

    /// The exact mean of [`noise2`](Self::noise2) over the box `[lo, hi]`.
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// let m = n.inoise2([0.0, 0.0], [0.5, 0.25]);
    /// assert_eq!(m, n.inoise2([0.5, 0.25], [0.0, 0.0])); // corners in any order
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise2<T: Float>(&self, lo: impl Into<[T; 2]>, hi: impl Into<[T; 2]>) -> T {
        self.box_mean(lo.into(), hi.into(), self.reference_accel())
    }

    /// The exact mean of [`noise3`](Self::noise3) over the box `[lo, hi]`.
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// let m = n.inoise3([0.1f32, 0.2, 0.3], [0.2, 0.3, 0.4]);
    /// assert!(m.abs() <= 2.0);
    /// assert!(n.inoise3([0.0, 0.0, 0.0], [f64::INFINITY, 1.0, 1.0]).is_nan());
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise3<T: Float>(&self, lo: impl Into<[T; 3]>, hi: impl Into<[T; 3]>) -> T {
        self.box_mean(lo.into(), hi.into(), self.reference_accel())
    }

    /// The exact mean of [`noise4`](Self::noise4) over the box `[lo, hi]`.
    ///
    /// ```
    /// let n = inoise_core::Perlin::improved();
    /// let whole = n.inoise4([-f64::MAX; 4], [f64::MAX; 4]);
    /// assert!(whole.abs() < 1e-12); // the noise averages to zero over whole periods
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise4<T: Float>(&self, lo: impl Into<[T; 4]>, hi: impl Into<[T; 4]>) -> T {
        self.box_mean(lo.into(), hi.into(), Accel::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grad::{grad3, grad4};

    #[cfg(feature = "tables")]
    #[test]
    fn tabled_2d_path_agrees_with_the_table_free_one() {
        let n = Perlin::improved();
        let mut next = crate::uniform_for_tests(1);
        for _ in 0..300 {
            let lo = [next() * 2000.0 - 1000.0, next() * 2000.0 - 1000.0];
            let w = [next() * 700.0, next() * 700.0];
            let axes: [AxisWeights; 2] =
                core::array::from_fn(|e| AxisWeights::mean(n.fade, lo[e], lo[e] + w[e]));
            let tabled = tables::box_mean2(&n.perm, tables::REFERENCE_TABLES2, &axes[0], &axes[1]);
            let plain = sum::contract(&n.perm, &axes, crate::grad::grad2);
            assert!((tabled - plain).abs() <= 1e-14, "{lo:?} + {w:?}: tabled {tabled} plain {plain}");
        }
    }

    #[test]
    fn direct_and_windowed_sums_agree() {
        // Boxes of a few to a few hundred cells, so both strategies run on the same input.
        let n = Perlin::improved();
        let boxes: [([f64; 3], [f64; 3]); 5] = [
            ([0.3, 0.6, 0.1], [2.7, 1.2, 3.9]),
            ([-5.5, 3.25, 7.0], [4.5, 12.0, 9.75]),
            ([100.1, -40.2, 0.0], [131.9, -20.7, 16.5]),
            ([0.5, 0.5, 0.5], [300.5, 1.5, 2.5]),
            // Runs of 200+ residues on two axes, and whole periods dropped on one.
            ([0.25, -3.5, 0.75], [230.5, 210.0, 600.25]),
        ];
        for (lo, hi) in boxes {
            let axes = core::array::from_fn(|e| AxisWeights::mean(n.fade, lo[e], hi[e]));
            let d = sum::direct_sum(&n.perm, &axes, grad3);
            let t = sum::windowed_sum(&n.perm, &axes, grad3);
            assert!((d - t).abs() < 1e-14, "{lo:?}..{hi:?}: direct {d} windowed {t}");
        }
        let (lo, hi) = ([0.3, -2.6, 1.1, 0.0], [3.7, 6.2, 2.9, 5.5]);
        let axes = core::array::from_fn(|e| AxisWeights::mean(n.fade, lo[e], hi[e]));
        let d = sum::direct_sum(&n.perm, &axes, grad4);
        let t = sum::windowed_sum(&n.perm, &axes, grad4);
        assert!((d - t).abs() < 1e-14, "4D: direct {d} windowed {t}");
    }
}
