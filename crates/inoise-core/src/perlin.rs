//! The public noise generator: a permutation and a fade curve.

use crate::axis::AxisWeights;
use crate::corners;
use crate::fade::{Cubic, Fade, Quintic};
use crate::float::{Float, widen};
use crate::grad::grad_of;
use crate::kernel::{self, Scalar, Tables};
use crate::period::{self, Period, PeriodError};
use crate::perm::{self, PermutationError, REFERENCE_PERMUTATION};
use crate::sum;
use crate::tables::{self, Tables2};
use crate::tables3::{self, Tables3};

/// Each coordinate as a one-element block of the [`Scalar`] kernels.
#[inline(always)]
fn lanes<const D: usize>(p: [f64; D]) -> [[f64; 1]; D] {
    let mut out = [[0.0]; D];
    for (o, v) in out.iter_mut().zip(p) {
        *o = [v];
    }
    out
}

/// Prefix-sum tables built for a field's permutation, where it has them: 2D (O(1) boxes) and
/// 3D (O(n) boxes).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Accel<'a> {
    pub two: Option<Tables2<'a>>,
    pub three: Option<Tables3<'a>>,
}

/// A Perlin noise field: point samples (`noise1`..`noise4`) and exact box means
/// (`inoise1`..`inoise4`) of the same field, with period 256 on every axis or a shorter one
/// of your choice ([`Perlin::with_period`]). 266 bytes, `Copy`, no allocation.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::Perlin;
/// let n = Perlin::improved();
/// let point: f64 = n.noise2([1.25, 3.5]);
/// let mean: f64 = n.inoise2([1.0, 3.0], [1.5, 4.0]); // average over a 0.5 × 1 box
/// assert!(point.abs() <= inoise::BOUND_2D && mean.abs() <= inoise::BOUND_2D);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Perlin {
    perm: [u8; 256],
    fade: Fade,
    /// `perm` is [`REFERENCE_PERMUTATION`] (so its compile-time tables apply); derived from
    /// `perm`, kept to save a 256-byte comparison per large box.
    reference: bool,
    /// The period of each axis, in `1..=256`.
    period: [u16; 4],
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
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// assert_eq!(n.noise3([0.5, 0.5, 0.5]), -0.25);
    /// ```
    #[must_use]
    pub const fn improved() -> Self {
        Self { perm: REFERENCE_PERMUTATION, fade: Fade::Quintic, reference: true, period: period::PLAIN }
    }

    /// Perlin's reference permutation with the cubic fade of the original (1985) noise.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let c = inoise::Perlin::classic();
    /// assert_eq!(c.fade(), inoise::Fade::Cubic);
    /// ```
    #[must_use]
    pub const fn classic() -> Self {
        Self { perm: REFERENCE_PERMUTATION, fade: Fade::Cubic, reference: true, period: period::PLAIN }
    }

    /// A field whose permutation is the reference table shuffled by `seed`, quintic fade.
    ///
    /// The shuffle is fixed by this documentation and the same on every platform: for `i`
    /// from 255 down to 1, draw `r` from `SplitMix64` seeded with `seed` (Steele, Lea, Flood
    /// 2014: state `+= 0x9E37_79B9_7F4A_7C15`, then the two xor-shift-multiply rounds), take
    /// `j = ((r >> 32) * (i + 1)) >> 32`, and swap entries `i` and `j`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Perlin;
    /// let a = Perlin::seeded(7);
    /// assert_eq!(a, Perlin::seeded(7));
    /// assert_ne!(a.permutation(), Perlin::seeded(8).permutation());
    /// ```
    #[must_use]
    pub const fn seeded(seed: u64) -> Self {
        let perm = perm::shuffled(seed);
        Self { perm, fade: Fade::Quintic, reference: perm::is_reference(&perm), period: period::PLAIN }
    }

    /// A field on your own permutation, quintic fade. Errors unless `table` holds each of
    /// `0..=255` exactly once.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, PermutationError};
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
        Ok(Self { perm, fade: Fade::Quintic, reference: perm::is_reference(&perm), period: period::PLAIN })
    }

    /// The same permutation with another fade curve.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fade, Perlin};
    /// assert_eq!(Perlin::improved().with_fade(Fade::Cubic), Perlin::classic());
    /// ```
    #[must_use]
    pub const fn with_fade(self, fade: Fade) -> Self {
        Self { fade, ..self }
    }

    /// The same field made periodic: axis `e` (of `noise1`..`noise4` alike) repeats every
    /// `period[e]` cells, `period[e]` a `u16` in `1..=256`. Give one period per axis you use
    /// (`[8, 8]` for a 2D tile); the axes not given keep 256.
    ///
    /// The gradient at lattice point `L` is the one this field has at `(L_e mod period_e)`, so
    /// `noise(p + k·period_e·ê) == noise(p)` bit for bit wherever the shifted coordinate is
    /// exact, and every box mean, fBm and batch function inherits the period. `[256; 4]` is
    /// the plain field, bit for bit (256 is the permutation's own period). Box means stay
    /// exact and cost no more for huge boxes: whole periods of an axis fold into one weight
    /// per residue (docs/MATH.md §8).
    ///
    /// A field with a period below 256 is evaluated by the general per-axis sums rather than
    /// the small-box kernels, on every backend: a point costs about as much as a small box.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, PeriodError};
    /// let tile = Perlin::improved().with_period([8, 8])?;
    /// assert_eq!(tile.period(), [8, 8, 256, 256]);
    /// let (p, q) = ([1.25, 3.5], [1.25 + 8.0, 3.5 - 16.0]);
    /// assert_eq!(tile.noise2::<f64>(p), tile.noise2(q));
    /// // One whole period on every axis averages to zero.
    /// assert!(tile.inoise2::<f64>([0.0, 0.0], [8.0, 8.0]).abs() < 1e-15);
    /// assert_eq!(Perlin::improved().with_period([256; 4])?, Perlin::improved());
    /// assert_eq!(Perlin::improved().with_period([4, 257, 4, 4]), Err(PeriodError { axis: 1, value: 257 }));
    /// # Ok::<(), PeriodError>(())
    /// ```
    ///
    /// # Errors
    /// [`PeriodError`] naming the first axis whose period is 0 or above 256.
    pub fn with_period<const N: usize>(self, period: [u16; N]) -> Result<Self, PeriodError> {
        const { assert!(N >= 1 && N <= 4, "periods are given for 1 to 4 axes") };
        let mut all = period::PLAIN;
        for (a, p) in all.iter_mut().zip(period) {
            *a = p;
        }
        let period = period::validate(all)?;
        Ok(Self { period, ..self })
    }

    /// The period of each axis: `[256; 4]` unless set by [`Perlin::with_period`].
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Perlin;
    /// assert_eq!(Perlin::improved().period(), [256; 4]);
    /// assert_eq!(Perlin::seeded(3).with_period([5, 6, 7, 8]).map(|p| p.period()), Ok([5, 6, 7, 8]));
    /// ```
    #[must_use]
    pub const fn period(&self) -> [u16; 4] {
        self.period
    }

    /// [`Self::with_period`] for a period known to be valid (an [`crate::Octave`]'s).
    pub(crate) fn at_period(self, period: [u16; 4]) -> Self {
        Self { period, ..self }
    }

    /// The permutation table.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// assert_eq!(inoise::Perlin::improved().permutation()[0], 151);
    /// ```
    #[must_use]
    pub const fn permutation(&self) -> &[u8; 256] {
        &self.perm
    }

    /// The fade curve.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// assert_eq!(inoise::Perlin::improved().fade(), inoise::Fade::Quintic);
    /// ```
    #[must_use]
    pub const fn fade(&self) -> Fade {
        self.fade
    }

    /// Whether one of the first `D` axes (those a `D`-dimensional call uses) has a period
    /// below 256, so that the kernels, which step through residues mod 256, do not apply.
    /// The other axes' periods do not change the path, so they do not change a result's bits.
    #[inline(always)]
    pub(crate) fn is_periodic_in<const D: usize>(&self) -> bool {
        let mut differ = 0;
        for &p in self.period.iter().take(D) {
            differ |= p ^ 256;
        }
        differ != 0
    }

    /// The point value at `p` and, for `G = D`, its gradient.
    #[inline(always)]
    pub(crate) fn point_any<const D: usize, const G: usize>(&self, p: [f64; D]) -> (f64, [f64; G]) {
        self.point_with::<D, G, true>(p)
    }

    /// [`Self::point_any`] with the fade chosen at compile time (`FIXED`: one kernel per fade,
    /// no branch inside) or at run time (one kernel for both, the same bits).
    #[inline(always)]
    fn point_with<const D: usize, const G: usize, const FIXED: bool>(&self, p: [f64; D]) -> (f64, [f64; G]) {
        if self.is_periodic_in::<D>() {
            return period::point::<D, G>(&self.perm, self.fade, Period::of(self.period), p);
        }
        let tables = Tables::new(Scalar, &self.perm, self.fade);
        let r = match (FIXED, self.fade) {
            (false, fade) => kernel::noise_with::<Scalar, Fade, D, G>(Scalar, fade, &tables, &lanes(p), 1),
            (true, Fade::Quintic) => {
                kernel::noise_with::<Scalar, Quintic, D, G>(Scalar, Quintic, &tables, &lanes(p), 1)
            }
            (true, Fade::Cubic) => {
                kernel::noise_with::<Scalar, Cubic, D, G>(Scalar, Cubic, &tables, &lanes(p), 1)
            }
        };
        (r.value[0], r.grad.map(|g| g[0]))
    }

    #[inline(always)]
    pub(crate) fn point<T: Float, const D: usize>(&self, p: [T; D]) -> T {
        T::from_f64(self.point_any::<D, 0>(widen(p)).0)
    }

    #[inline(always)]
    pub(crate) fn point_deriv<T: Float, const D: usize>(&self, p: [T; D]) -> (T, [T; D]) {
        let (v, g) = self.point_any::<D, D>(widen(p));
        (T::from_f64(v), g.map(T::from_f64))
    }

    /// The box mean in `f64` and, for `G = D`, its gradient: NaN for any non-finite
    /// coordinate, axes swapped where reversed, the point value (bit for bit) where every
    /// axis has zero width.
    ///
    /// The kernel takes boxes crossing at most one lattice line per axis; the rest,
    /// non-finite coordinates among them (whose cells are ±∞ or NaN, so never within one line
    /// of the other end), and every box of a periodic field go to [`Self::large_box_mean`].
    ///
    /// `accel` holds prefix sums built for this permutation (a `TabledPerlin`'s), or is `None`
    /// for the compile-time reference tables where this is the reference permutation.
    ///
    /// Compiled once, here, for each dimension and gradient count (`concrete_box_means!`): a
    /// caller's crate compiles only the conversions, not the box kernels again.
    #[inline(always)]
    pub(crate) fn box_mean_any<const D: usize, const G: usize>(
        &self,
        lo: [f64; D],
        hi: [f64; D],
        accel: Option<&Accel<'_>>,
    ) -> (f64, [f64; G]) {
        let a = accel;
        let ([x0, y0, z0, w0], [x1, y1, z1, w1]) = (fit::<D, 4>(lo), fit::<D, 4>(hi));
        match (D, G) {
            (1, 0) => lift(self.box1(x0, x1, a)),
            (1, _) => lift(self.box1_deriv(x0, x1, a)),
            (2, 0) => lift(self.box2(x0, y0, x1, y1, a)),
            (2, _) => lift(self.box2_deriv(x0, y0, x1, y1, a)),
            (3, 0) => lift(self.box3(x0, y0, z0, x1, y1, z1, a)),
            (3, _) => lift(self.box3_deriv(x0, y0, z0, x1, y1, z1, a)),
            (4, 0) => lift(self.box4(x0, y0, z0, w0, x1, y1, z1, w1, a)),
            _ => lift(self.box4_deriv(x0, y0, z0, w0, x1, y1, z1, w1, a)),
        }
    }

    /// [`Self::box_mean_any`] itself, one kernel per fade.
    #[inline(always)]
    fn box_mean_with<const D: usize, const G: usize>(
        &self,
        lo: [f64; D],
        hi: [f64; D],
        accel: Option<&Accel<'_>>,
    ) -> (f64, [f64; G]) {
        if lo == hi {
            return self.box_at_point::<D, G>(lo);
        }
        if !self.is_periodic_in::<D>()
            && let Some(r) = self.small_box_mean::<D, G>(lo, hi)
        {
            return r;
        }
        self.large_box_mean::<D, G>(lo, hi, self.accel_or_reference(accel))
    }

    /// A box of zero width: the point's value. Out of line on targets without an operating
    /// system, as [`Self::small_box_mean`] is.
    #[cfg_attr(target_os = "none", inline(never))]
    #[cfg_attr(not(target_os = "none"), inline(always))]
    fn box_at_point<const D: usize, const G: usize>(&self, p: [f64; D]) -> (f64, [f64; G]) {
        self.point_any::<D, G>(p)
    }

    /// The small-box kernel's mean, if it takes the box (at most one lattice line crossed per
    /// axis). Out of line on targets without an operating system, so that the kernel's frame
    /// is not on the stack under [`Self::large_box_mean`] (the stack bound of docs/EMBEDDED.md);
    /// inline elsewhere, where the call would cost more than the frame.
    #[cfg_attr(target_os = "none", inline(never))]
    #[cfg_attr(not(target_os = "none"), inline(always))]
    fn small_box_mean<const D: usize, const G: usize>(
        &self,
        lo: [f64; D],
        hi: [f64; D],
    ) -> Option<(f64, [f64; G])> {
        let tables = Tables::new(Scalar, &self.perm, self.fade);
        let (l, h) = (lanes(lo), lanes(hi));
        let r = match self.fade {
            Fade::Quintic => {
                kernel::box_mean_with::<Scalar, Quintic, D, G>(Scalar, Quintic, &tables, &l, &h, 1)
            }
            Fade::Cubic => kernel::box_mean_with::<Scalar, Cubic, D, G>(Scalar, Cubic, &tables, &l, &h, 1),
        };
        (r.computed != 0).then(|| (r.value[0], r.grad.map(|g| g[0])))
    }

    #[inline(always)]
    pub(crate) fn box_mean<T: Float, const D: usize>(
        &self,
        lo: [T; D],
        hi: [T; D],
        accel: Option<&Accel<'_>>,
    ) -> T {
        T::from_f64(self.box_mean_any::<D, 0>(widen(lo), widen(hi), accel).0)
    }

    #[inline(always)]
    pub(crate) fn box_mean_deriv<T: Float, const D: usize>(
        &self,
        lo: [T; D],
        hi: [T; D],
        accel: Option<&Accel<'_>>,
    ) -> (T, [T; D]) {
        let (v, g) = self.box_mean_any::<D, D>(widen(lo), widen(hi), accel);
        (T::from_f64(v), g.map(T::from_f64))
    }

    /// Boxes crossing two or more lattice lines on some axis, non-finite input, and every box
    /// of a periodic field; with `G = D` the gradient too, each component the same contraction
    /// with that axis's weights replaced by their derivatives ([`AxisWeights::slope_in`]). Out
    /// of line so the small-box path stays compact.
    #[inline(never)]
    fn large_box_mean<const D: usize, const G: usize>(
        &self,
        lo: [f64; D],
        hi: [f64; D],
        accel: Accel<'_>,
    ) -> (f64, [f64; G]) {
        if lo.iter().chain(&hi).any(|v| !v.is_finite()) {
            return (f64::NAN, [f64::NAN; G]);
        }
        // Filled in place, so that no second copy is on the stack.
        let mut axes = [AxisWeights::NOTHING; D];
        self.fill_axes(&mut axes, lo, hi);
        let mut grad = [0.0; G];
        if G > 0 {
            // One axis's weights swapped for its slopes at a time, and back: less stack than
            // a copy of every axis.
            let periods = Period::of::<D>(self.period);
            for (k, g) in grad.iter_mut().enumerate() {
                let mut mean = None;
                if let (Some(axis), Some(&period), Some(&l), Some(&h)) =
                    (axes.get_mut(k), periods.get(k), lo.get(k), hi.get(k))
                {
                    let (a, b) = if l <= h { (l, h) } else { (h, l) };
                    mean = Some(core::mem::replace(axis, AxisWeights::slope_in(self.fade, period, a, b)));
                }
                *g = self.contract_axes(&axes, accel);
                if let (Some(axis), Some(mean)) = (axes.get_mut(k), mean) {
                    *axis = mean;
                }
            }
        }
        (self.contract_axes(&axes, accel), grad)
    }

    /// The mean weights of every axis, each with its ends in order.
    #[inline]
    fn fill_axes<const D: usize>(&self, axes: &mut [AxisWeights; D], lo: [f64; D], hi: [f64; D]) {
        let periods = Period::of::<D>(self.period);
        for (e, axis) in axes.iter_mut().enumerate() {
            let (a, b) = if lo[e] <= hi[e] { (lo[e], hi[e]) } else { (hi[e], lo[e]) };
            *axis = AxisWeights::mean_in(self.fade, periods[e], a, b);
        }
    }

    /// `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` for per-axis weights of any size, by the
    /// cheapest strategy for them.
    pub(crate) fn contract_axes<const D: usize>(&self, axes: &[AxisWeights; D], accel: Accel<'_>) -> f64 {
        if self.is_periodic_in::<D>() {
            // The tables and the small-box kernel step through residues mod 256; the general
            // sums take each point's residue as given.
            return sum::contract(&self.perm, axes, grad_of::<D>);
        }
        if let ([x, y], Some(t)) = (axes.as_slice(), accel.two) {
            return tables::box_mean2(&self.perm, t, x, y);
        }
        if let ([x, y, z], Some(t)) = (axes.as_slice(), accel.three) {
            // O(n) in the first axis's length, when that beats the general sums.
            let (direct, windowed) = sum::estimates(axes);
            if tables3::cost(x, y, z) < direct.min(windowed) {
                return tables3::box_mean3(t, x, y, z);
            }
        }
        // A few cells per axis (at most 8 lattice points mod 256): the small-box kernel's
        // contraction, up to 8^D points, beats the general sums.
        if D >= 2
            && let Some(value) = corners::contract_few(&self.perm, self.fade, axes)
        {
            return value;
        }
        sum::contract(&self.perm, axes, grad_of::<D>)
    }

    /// `accel`, or for `None` the reference tables ([`Self::reference_accel`]): built where a
    /// large box needs them, not by every caller of a box mean.
    #[inline(always)]
    fn accel_or_reference<'a>(&self, accel: Option<&Accel<'a>>) -> Accel<'a> {
        accel.copied().unwrap_or_else(|| self.reference_accel())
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
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// assert_eq!(n.noise1(3.0), 0.0); // zero at every lattice point
    /// assert!(n.noise1(3.5f32).abs() <= inoise::BOUND_1D as f32);
    /// ```
    #[must_use]
    #[inline]
    pub fn noise1<T: Float>(&self, x: T) -> T {
        self.point([x])
    }

    /// 2D noise at `p`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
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
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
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
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// assert!(n.noise4([0.1f64, 0.2, 0.3, 0.4]).abs() <= inoise::BOUND_4D);
    /// assert!(n.noise4([f64::NAN, 0.0, 0.0, 0.0]).is_nan());
    /// ```
    #[must_use]
    #[inline]
    pub fn noise4<T: Float>(&self, p: impl Into<[T; 4]>) -> T {
        self.point(p.into())
    }

    /// [`noise1`](Self::noise1) and its derivative `dn/dx`, exactly (not a finite difference):
    /// the value is `noise1(x)` bit for bit, and `|dn/dx| ≤` [`SLOPE_1D`](crate::SLOPE_1D)
    /// (see the crate docs). NaN or ±∞ gives NaN in both.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (v, d): (f64, f64) = n.noise1_deriv(3.0);
    /// assert_eq!((v, d), (0.0, n.noise1_deriv(3.0).1)); // at a lattice point: the gradient
    /// assert_eq!(n.noise1_deriv(0.3f64).0, n.noise1(0.3));
    /// ```
    #[must_use]
    #[inline]
    pub fn noise1_deriv<T: Float>(&self, x: T) -> (T, T) {
        let (v, [d]) = self.point_deriv([x]);
        (v, d)
    }

    /// [`noise2`](Self::noise2) and its gradient `(∂n/∂x, ∂n/∂y)`, exactly: the value is
    /// `noise2(p)` bit for bit; each component is bounded by
    /// [`SLOPE_2D`](crate::SLOPE_2D).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (v, [dx, dy]): (f64, [f64; 2]) = n.noise2_deriv([1.25, 3.5]);
    /// assert_eq!(v, n.noise2([1.25, 3.5]));
    /// // The gradient is the slope of the value: a central difference agrees.
    /// let h = 1e-6;
    /// let fd = (n.noise2([1.25 + h, 3.5]) - n.noise2([1.25 - h, 3.5])) / (2.0 * h);
    /// assert!((dx - fd).abs() < 1e-6 && dy.abs() <= inoise::SLOPE_2D);
    /// ```
    #[must_use]
    #[inline]
    pub fn noise2_deriv<T: Float>(&self, p: impl Into<[T; 2]>) -> (T, [T; 2]) {
        self.point_deriv(p.into())
    }

    /// [`noise3`](Self::noise3) and its gradient, exactly: the value is `noise3(p)` bit for
    /// bit; each component is bounded by [`SLOPE_3D`](crate::SLOPE_3D).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (v, g): (f32, [f32; 3]) = n.noise3_deriv([0.5f32, 0.5, 0.5]);
    /// assert_eq!(v, -0.25);
    /// assert!(g.iter().all(|c| c.abs() <= inoise::SLOPE_3D as f32));
    /// ```
    #[must_use]
    #[inline]
    pub fn noise3_deriv<T: Float>(&self, p: impl Into<[T; 3]>) -> (T, [T; 3]) {
        self.point_deriv(p.into())
    }

    /// [`noise4`](Self::noise4) and its gradient, exactly: the value is `noise4(p)` bit for
    /// bit; each component is bounded by [`SLOPE_4D`](crate::SLOPE_4D).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (v, g): (f64, [f64; 4]) = n.noise4_deriv([0.1, f64::NAN, 0.3, 0.4]);
    /// assert!(v.is_nan() && g.iter().all(|c| c.is_nan()));
    /// ```
    #[must_use]
    #[inline]
    pub fn noise4_deriv<T: Float>(&self, p: impl Into<[T; 4]>) -> (T, [T; 4]) {
        self.point_deriv(p.into())
    }

    /// The exact mean of [`noise1`](Self::noise1) over `[lo, hi]`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// // A whole period averages to zero; a degenerate interval is the point value.
    /// assert!(n.inoise1(0.0f64, 256.0).abs() < 1e-15);
    /// assert_eq!(n.inoise1(0.3, 0.3), n.noise1(0.3));
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise1<T: Float>(&self, lo: T, hi: T) -> T {
        self.box_mean([lo], [hi], None)
    }

    /// [`inoise1`](Self::inoise1) and its derivative for a shift of the interval: `d/dt` of the
    /// mean over `[lo + t, hi + t]` at `t = 0`, which is `(noise1(hi) − noise1(lo)) / (hi − lo)`
    /// computed without that cancellation (and `noise1_deriv(lo)` for `lo == hi`). The value
    /// is `inoise1`'s bits; a reversed interval gives the same pair.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (m, d): (f64, f64) = n.inoise1_deriv(0.25, 1.5);
    /// assert_eq!(m, n.inoise1(0.25, 1.5));
    /// let fd = (n.noise1(1.5f64) - n.noise1(0.25)) / 1.25;
    /// assert!((d - fd).abs() < 1e-14);
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise1_deriv<T: Float>(&self, lo: T, hi: T) -> (T, T) {
        let (v, [d]) = self.box_mean_deriv([lo], [hi], None);
        (v, d)
    }

    /// The exact mean of [`noise2`](Self::noise2) over the box `[lo, hi]`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let m = n.inoise2([0.0, 0.0], [0.5, 0.25]);
    /// assert_eq!(m, n.inoise2([0.5, 0.25], [0.0, 0.0])); // corners in any order
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise2<T: Float>(&self, lo: impl Into<[T; 2]>, hi: impl Into<[T; 2]>) -> T {
        self.box_mean(lo.into(), hi.into(), None)
    }

    /// [`inoise2`](Self::inoise2) and its gradient: for each axis `e`, the derivative of the mean
    /// for a shift of the box along `e`, which for an axis of nonzero width is (the mean over
    /// the face at `hi_e` − the mean over the face at `lo_e`) / width, and for a zero-width
    /// axis the derivative of the lower-dimensional mean along it. Computed exactly from the
    /// same per-axis weights, without cancellation; the value is `inoise2`'s bits, and each
    /// component is bounded by [`SLOPE_2D`](crate::SLOPE_2D).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (lo, hi) = ([0.1, 0.2], [0.6, 0.7]);
    /// let (m, [dx, dy]): (f64, [f64; 2]) = n.inoise2_deriv(lo, hi);
    /// assert_eq!(m, n.inoise2(lo, hi));
    /// // The x component is the difference of the faces' means over the width.
    /// let faces = (n.inoise2([0.6, 0.2], [0.6, 0.7]) - n.inoise2([0.1, 0.2], [0.1, 0.7])) / 0.5;
    /// assert!((dx - faces).abs() < 1e-12 && dy.abs() <= inoise::SLOPE_2D);
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise2_deriv<T: Float>(&self, lo: impl Into<[T; 2]>, hi: impl Into<[T; 2]>) -> (T, [T; 2]) {
        self.box_mean_deriv(lo.into(), hi.into(), None)
    }

    /// The exact mean of [`noise3`](Self::noise3) over the box `[lo, hi]`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let m = n.inoise3([0.1f32, 0.2, 0.3], [0.2, 0.3, 0.4]);
    /// assert!(m.abs() <= 2.0);
    /// assert!(n.inoise3([0.0, 0.0, 0.0], [f64::INFINITY, 1.0, 1.0]).is_nan());
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise3<T: Float>(&self, lo: impl Into<[T; 3]>, hi: impl Into<[T; 3]>) -> T {
        self.box_mean(lo.into(), hi.into(), None)
    }

    /// [`inoise3`](Self::inoise3) and its gradient: for each axis `e`, the derivative of the mean
    /// for a shift of the box along `e`, which for an axis of nonzero width is (the mean over
    /// the face at `hi_e` − the mean over the face at `lo_e`) / width, and for a zero-width
    /// axis the derivative of the lower-dimensional mean along it. Computed exactly from the
    /// same per-axis weights, without cancellation; the value is `inoise3`'s bits, and each
    /// component is bounded by [`SLOPE_3D`](crate::SLOPE_3D).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (m, g): (f64, [f64; 3]) = n.inoise3_deriv([0.5; 3], [0.5; 3]);
    /// assert_eq!((m, g), n.noise3_deriv([0.5; 3])); // a point: the point gradient
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise3_deriv<T: Float>(&self, lo: impl Into<[T; 3]>, hi: impl Into<[T; 3]>) -> (T, [T; 3]) {
        self.box_mean_deriv(lo.into(), hi.into(), None)
    }

    /// The exact mean of [`noise4`](Self::noise4) over the box `[lo, hi]`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let whole = n.inoise4([-f64::MAX; 4], [f64::MAX; 4]);
    /// assert!(whole.abs() < 1e-12); // the noise averages to zero over whole periods
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise4<T: Float>(&self, lo: impl Into<[T; 4]>, hi: impl Into<[T; 4]>) -> T {
        self.box_mean(lo.into(), hi.into(), None)
    }

    /// [`inoise4`](Self::inoise4) and its gradient: for each axis `e`, the derivative of the mean
    /// for a shift of the box along `e`, which for an axis of nonzero width is (the mean over
    /// the face at `hi_e` − the mean over the face at `lo_e`) / width, and for a zero-width
    /// axis the derivative of the lower-dimensional mean along it. Computed exactly from the
    /// same per-axis weights, without cancellation; the value is `inoise4`'s bits, and each
    /// component is bounded by [`SLOPE_4D`](crate::SLOPE_4D).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (m, g): (f64, [f64; 4]) = n.inoise4_deriv([0.0; 4], [f64::INFINITY; 4]);
    /// assert!(m.is_nan() && g.iter().all(|c| c.is_nan()));
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise4_deriv<T: Float>(&self, lo: impl Into<[T; 4]>, hi: impl Into<[T; 4]>) -> (T, [T; 4]) {
        self.box_mean_deriv(lo.into(), hi.into(), None)
    }
}

/// `a`'s first `K` entries (the rest zero): between a generic `[f64; D]` and a concrete
/// `[f64; K]` with `K = D` (so nothing is lost).
#[inline(always)]
fn fit<const D: usize, const K: usize>(a: [f64; D]) -> [f64; K] {
    let mut out = [0.0; K];
    for (o, x) in out.iter_mut().zip(a) {
        *o = x;
    }
    out
}

/// A concrete result `(value, [f64; K])` as the generic `(value, [f64; G])`, `K = G`.
#[inline(always)]
fn lift<const K: usize, const G: usize>((v, g): (f64, [f64; K])) -> (f64, [f64; G]) {
    (v, fit(g))
}

/// The box means of one dimension and gradient count as non-generic functions, compiled once
/// in this crate (2D to 4D are `#[inline(never)]`, so other crates call them, as they call
/// [`scalar_box_mean`]; the small 1D kernel is `#[inline]`, into its callers).
macro_rules! concrete_box_means {
    ($(($inline:meta, $name:ident, $d:literal, $g:literal, [$($l:ident),+], [$($h:ident),+])),+) => {
        impl Perlin {
            $(
                // The corners as separate `f64` arguments, so they come in registers, not
                // through memory.
                #[$inline]
                #[allow(clippy::too_many_arguments)]
                fn $name(&self, $($l: f64,)+ $($h: f64,)+ accel: Option<&Accel<'_>>) -> (f64, [f64; $g]) {
                    self.box_mean_with::<$d, $g>([$($l),+], [$($h),+], accel)
                }
            )+
        }
    };
}

concrete_box_means!(
    // The 1D kernel is small: inlined into the caller, where the call cost a sixth of it.
    (inline, box1, 1, 0, [x0], [x1]),
    (inline, box1_deriv, 1, 1, [x0], [x1]),
    (inline(never), box2, 2, 0, [x0, y0], [x1, y1]),
    (inline(never), box2_deriv, 2, 2, [x0, y0], [x1, y1]),
    (inline(never), box3, 3, 0, [x0, y0, z0], [x1, y1, z1]),
    (inline(never), box3_deriv, 3, 3, [x0, y0, z0], [x1, y1, z1]),
    (inline(never), box4, 4, 0, [x0, y0, z0, w0], [x1, y1, z1, w1]),
    (inline(never), box4_deriv, 4, 4, [x0, y0, z0, w0], [x1, y1, z1, w1])
);

/// Whether some axis of the box crosses two lattice lines or more (or is not finite): boxes
/// the small-box kernel would leave to [`Perlin::large_box_mean`] (its test in 2D to 4D, from
/// the same split, the ends in the kernel's order; 1D's kernel declines these too), so going
/// there directly gives the same bits.
fn crosses_two_lines<const D: usize>(lo: &[f64; D], hi: &[f64; D]) -> bool {
    lo.iter().zip(hi).any(|(&l, &h)| {
        let (a, b) = if l <= h { (l, h) } else { (h, l) };
        let (ca, cb) = (crate::lattice::split(a).cell, crate::lattice::split(b).cell);
        !(ca == cb || cb - ca == 1.0)
    })
}

/// The scalar core's value (and, if `grad` is not empty, gradient) at the point `lo` or over
/// the box `[lo, hi]`, in the dimension `lo.len()` (1 to 4; other lengths give NaN). Not
/// generic, so it is compiled once, here: a backend's fallback for the elements its kernels
/// leave calls it rather than compiling the scalar core again.
fn scalar_any(perlin: &Perlin, lo: &[f64], hi: Option<&[f64]>, grad: &mut [f64]) -> f64 {
    /// One dimension: the point or box path with or without the gradient.
    macro_rules! dim {
        ($d:literal, $lo:expr) => {{
            let lo: [f64; $d] = $lo;
            let mut h = lo;
            for (x, y) in h.iter_mut().zip(hi.unwrap_or(&[])) {
                *x = *y;
            }
            // One kernel for both fades: a fallback, where compiling less matters more.
            let (v, g) = match (hi.is_some(), grad.is_empty()) {
                (false, true) => (perlin.point_with::<$d, 0, false>(lo).0, [0.0; $d]),
                (false, false) => perlin.point_with::<$d, $d, false>(lo),
                // What a backend leaves is mostly boxes crossing two lattice lines or more,
                // which the small-box kernel would only try and leave again.
                (true, true) if crosses_two_lines(&lo, &h) => {
                    (perlin.large_box_mean::<$d, 0>(lo, h, perlin.reference_accel()).0, [0.0; $d])
                }
                (true, false) if crosses_two_lines(&lo, &h) => {
                    perlin.large_box_mean::<$d, $d>(lo, h, perlin.reference_accel())
                }
                (true, true) => (perlin.box_mean_any::<$d, 0>(lo, h, None).0, [0.0; $d]),
                (true, false) => perlin.box_mean_any::<$d, $d>(lo, h, None),
            };
            for (o, x) in grad.iter_mut().zip(g) {
                *o = x;
            }
            v
        }};
    }
    match *lo {
        [x] => dim!(1, [x]),
        [x, y] => dim!(2, [x, y]),
        [x, y, z] => dim!(3, [x, y, z]),
        [x, y, z, w] => dim!(4, [x, y, z, w]),
        _ => f64::NAN,
    }
}

/// The scalar core's noise at `p` in dimension `D` (1 to 4): `perlin.noise3(p)` for `D = 3`
/// and so on, for code generic over the dimension (a backend's fallback for the elements its
/// kernels leave). Compiled once, in this crate.
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// assert_eq!(inoise::kernel::scalar_noise(&n, [0.3, 0.7]), n.noise2([0.3, 0.7]));
/// ```
#[must_use]
#[inline]
pub fn scalar_noise<const D: usize>(perlin: &Perlin, p: [f64; D]) -> f64 {
    scalar_any(perlin, &p, None, &mut [])
}

/// The scalar core's mean over the box `[lo, hi]` in dimension `D` (1 to 4), any box:
/// `perlin.inoise3(lo, hi)` for `D = 3` and so on (with the reference tables where they
/// apply). Compiled once, in this crate.
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// let (lo, hi) = ([0.3, 0.7, 2.0], [9.5, 0.8, 2.5]);
/// assert_eq!(inoise::kernel::scalar_box_mean(&n, lo, hi), n.inoise3(lo, hi));
/// ```
#[must_use]
#[inline]
pub fn scalar_box_mean<const D: usize>(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> f64 {
    const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
    // Straight to the box mean compiled for this dimension: most boxes here are small.
    perlin.box_mean_any::<D, 0>(lo, hi, None).0
}

/// [`scalar_box_mean`] for a box a block kernel left: the same bits, with boxes crossing two
/// lattice lines or more (most of what the kernels leave) sent to the large-box path before
/// the small-box kernel would try them again. Compiled once, in this crate.
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// let (lo, hi) = ([0.3, 0.7, 2.0], [9.5, 0.8, 2.5]);
/// assert_eq!(inoise::kernel::scalar_box_mean_left(&n, lo, hi), n.inoise3(lo, hi));
/// ```
#[must_use]
#[inline]
pub fn scalar_box_mean_left<const D: usize>(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> f64 {
    scalar_any(perlin, &lo, Some(&hi), &mut [])
}

/// The scalar core's noise and gradient at `p` in dimension `D` (1 to 4): `noise3_deriv` for
/// `D = 3` and so on. Compiled once, in this crate.
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// assert_eq!(inoise::kernel::scalar_noise_deriv(&n, [0.3, 0.7]), n.noise2_deriv([0.3, 0.7]));
/// ```
#[must_use]
#[inline]
pub fn scalar_noise_deriv<const D: usize>(perlin: &Perlin, p: [f64; D]) -> (f64, [f64; D]) {
    let mut grad = [0.0; D];
    (scalar_any(perlin, &p, None, &mut grad), grad)
}

/// The scalar core's box mean and gradient over `[lo, hi]` in dimension `D` (1 to 4), any
/// box: `inoise3_deriv` for `D = 3` and so on. Compiled once, in this crate.
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// let (lo, hi) = ([0.3, 0.7, 2.0], [9.5, 0.8, 2.5]);
/// assert_eq!(inoise::kernel::scalar_box_mean_deriv(&n, lo, hi), n.inoise3_deriv(lo, hi));
/// ```
#[must_use]
#[inline]
pub fn scalar_box_mean_deriv<const D: usize>(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [f64; D]) {
    const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
    perlin.box_mean_any::<D, D>(lo, hi, None)
}

/// [`scalar_box_mean_deriv`] for a box a block kernel left, as [`scalar_box_mean_left`] is
/// for the values: the same bits. Compiled once, in this crate.
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// let (lo, hi) = ([0.3, 0.7, 2.0], [9.5, 0.8, 2.5]);
/// assert_eq!(inoise::kernel::scalar_box_mean_deriv_left(&n, lo, hi), n.inoise3_deriv(lo, hi));
/// ```
#[must_use]
#[inline]
pub fn scalar_box_mean_deriv_left<const D: usize>(
    perlin: &Perlin,
    lo: [f64; D],
    hi: [f64; D],
) -> (f64, [f64; D]) {
    let mut grad = [0.0; D];
    (scalar_any(perlin, &lo, Some(&hi), &mut grad), grad)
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
    fn the_bounded_2d_windowed_sum_has_the_tables_bits() {
        // Plain and periodic axes, mean and derivative weights, boxes of 1 to 1000 cells, so
        // runs wrap, edges repeat residues and window ends coincide.
        let mut next = crate::uniform_for_tests(7);
        for n in [
            Perlin::improved(),
            Perlin::seeded(3),
            Perlin::improved().with_period([5, 7]).expect("a valid period"),
        ] {
            let periods = Period::of::<2>(n.period);
            for i in 0..400 {
                let lo = [next() * 2000.0 - 1000.0, next() * 2000.0 - 1000.0];
                let w = [next() * 10f64.powf(3.0 * next()), next() * 10f64.powf(3.0 * next())];
                let axes: [AxisWeights; 2] = core::array::from_fn(|e| {
                    if i % 2 == 0 {
                        AxisWeights::mean_in(n.fade, periods[e], lo[e], lo[e] + w[e])
                    } else {
                        AxisWeights::slope_in(n.fade, periods[e], lo[e], lo[e] + w[e])
                    }
                });
                let bounded = sum::windowed_sum(&n.perm, &axes, crate::grad::grad2);
                let tables = sum::windowed_tables(&n.perm, &axes, crate::grad::grad2);
                assert_eq!(bounded.to_bits(), tables.to_bits(), "{lo:?} + {w:?}: {bounded} vs {tables}");
            }
        }
    }

    #[test]
    fn the_bounded_3d_windowed_sum_has_the_tables_bits() {
        // As in 2D: plain, seeded and periodic fields, mean and derivative weights, boxes of 1
        // to 300 cells per axis.
        let mut next = crate::uniform_for_tests(11);
        for n in [
            Perlin::improved(),
            Perlin::seeded(5),
            Perlin::improved().with_period([5, 7, 3]).expect("a valid period"),
            // Long periods: long wrapping runs on every axis.
            Perlin::classic().with_period([200, 255, 131]).expect("a valid period"),
        ] {
            let periods = Period::of::<3>(n.period);
            for i in 0..150 {
                let lo: [f64; 3] = core::array::from_fn(|_| next() * 2000.0 - 1000.0);
                let w: [f64; 3] = core::array::from_fn(|_| next() * 10f64.powf(2.5 * next()));
                let axes: [AxisWeights; 3] = core::array::from_fn(|e| {
                    if i % 4 == e {
                        AxisWeights::slope_in(n.fade, periods[e], lo[e], lo[e] + w[e])
                    } else {
                        AxisWeights::mean_in(n.fade, periods[e], lo[e], lo[e] + w[e])
                    }
                });
                let [x, y, z] = &axes;
                let bounded = sum::windowed_sum3(&n.perm, x, y, z, grad3);
                let tables = sum::windowed_tables(&n.perm, &axes, grad3);
                assert_eq!(
                    bounded.to_bits(),
                    tables.to_bits(),
                    "{lo:?} + {w:?} ({:#x?} + {:#x?}): {bounded} vs {tables}",
                    lo.map(f64::to_bits),
                    w.map(f64::to_bits)
                );
            }
        }
    }

    #[test]
    fn the_bounded_sums_leaf_prefix_sums_fit_in_i8() {
        // Over any permutation, a prefix sum of a component lies between minus its count of
        // −1s and its count of +1s over the 256 hash values: within i8 if both are ≤ 127.
        fn check<const D: usize>(grad: impl Fn(u8) -> [f64; D]) {
            for k in 0..D {
                let values: std::vec::Vec<f64> = (0..=255u8).map(|h| grad(h)[k]).collect();
                assert!(values.iter().all(|v| [-1.0, 0.0, 1.0].contains(v)), "{D}D component {k}");
                let plus = values.iter().filter(|&&v| v > 0.0).count();
                let minus = values.iter().filter(|&&v| v < 0.0).count();
                assert!(plus <= 127 && minus <= 127, "{D}D component {k}: {plus} +1s, {minus} -1s");
            }
        }
        check(grad3);
        check(grad4);
    }

    #[test]
    fn the_bounded_4d_windowed_sum_has_the_tables_bits() {
        let mut next = crate::uniform_for_tests(13);
        for n in [
            Perlin::improved(),
            Perlin::seeded(9).with_fade(Fade::Cubic),
            Perlin::improved().with_period([5, 7, 3, 9]).expect("a valid period"),
            Perlin::improved().with_period([200, 255, 131, 77]).expect("a valid period"),
        ] {
            let periods = Period::of::<4>(n.period);
            for i in 0..20 {
                let lo: [f64; 4] = core::array::from_fn(|_| next() * 2000.0 - 1000.0);
                let w: [f64; 4] = core::array::from_fn(|_| next() * 10f64.powf(2.5 * next()));
                let axes: [AxisWeights; 4] = core::array::from_fn(|e| {
                    if i % 5 == e {
                        AxisWeights::slope_in(n.fade, periods[e], lo[e], lo[e] + w[e])
                    } else {
                        AxisWeights::mean_in(n.fade, periods[e], lo[e], lo[e] + w[e])
                    }
                });
                let [x, y, z, t] = &axes;
                let bounded = sum::windowed_sum4(&n.perm, [x, y, z, t], grad4);
                let tables = sum::windowed_tables(&n.perm, &axes, grad4);
                assert_eq!(
                    bounded.to_bits(),
                    tables.to_bits(),
                    "{lo:?} + {w:?} ({:#x?} + {:#x?}): {bounded} vs {tables}",
                    lo.map(f64::to_bits),
                    w.map(f64::to_bits)
                );
            }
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
