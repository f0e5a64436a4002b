//! The `f32` evaluation: the point kernels run in single precision ([`Scalar32`]), for
//! speed where `f32` is the native width (lanes of twice as many elements, FPUs of `f32`
//! only, GPU shaders), beside the default contract of `f64` arithmetic rounded once
//! (docs/MATH.md §11).

use crate::fade::Fade;
use crate::fbm::Fbm;
use crate::kernel::lanes::{Scalar32, Simd};
use crate::kernel::point::{CORNERS, noise_of_hashes, point_axes};
use crate::kernel::{self, Tables};
use crate::period::Period;
use crate::perlin::Perlin;

/// A field evaluated in `f32` arithmetic: the kernels of [`Perlin`]'s methods, every
/// operation in single precision in the same order (no fused multiply-add), so the same
/// bits on every platform. Made by [`Perlin::single`].
///
/// The default methods of [`Perlin`] compute in `f64` and round once, within half an `f32`
/// ulp of the exact noise; these are within a few ulps of 1 of it, absolutely (points' values
/// about 3, gradients about 12; box means' values about 21, gradients about 105; the bounds
/// are in docs/MATH.md §11 and tested), and cost less where `f64` is slow or half as wide.
/// Coordinates keep their `f32` meaning at any magnitude: beyond `2^22` a cell holds at most
/// two `f32` values (its corner and its middle), beyond `2^23` only its corner, where the
/// noise is 0.
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// let single = n.single();
/// let fast = single.noise3([1.25f32, 3.5, -0.75]);
/// let exact: f64 = n.noise3([1.25, 3.5, -0.75]);
/// assert!((f64::from(fast) - exact).abs() < 1e-6);
/// // Lattice points are exact zeros; NaN in gives NaN out.
/// assert_eq!(single.noise2([3.0, -7.0]), 0.0);
/// assert!(single.noise2([f32::NAN, 0.0]).is_nan());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Single {
    perlin: Perlin,
}

impl Perlin {
    /// This field evaluated in `f32` arithmetic ([`Single`]).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::seeded(7);
    /// assert_eq!(n.single().perlin(), &n);
    /// ```
    #[must_use]
    pub const fn single(&self) -> Single {
        Single { perlin: *self }
    }
}

impl Single {
    /// The field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::classic();
    /// assert_eq!(n.single().perlin().fade(), inoise::Fade::Cubic);
    /// ```
    #[must_use]
    pub const fn perlin(&self) -> &Perlin {
        &self.perlin
    }

    /// [`Perlin::noise1`] in `f32` arithmetic.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// assert!((f64::from(n.single().noise1(0.3)) - n.noise1::<f64>(0.3)).abs() < 1e-7);
    /// ```
    #[must_use]
    pub fn noise1(&self, x: f32) -> f32 {
        self.point::<1, 0>([x]).0
    }

    /// [`Perlin::noise2`] in `f32` arithmetic.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// assert!((f64::from(n.single().noise2([0.3, 1.7])) - n.noise2::<f64>([0.3, 1.7])).abs() < 1e-7);
    /// ```
    #[must_use]
    pub fn noise2(&self, p: impl Into<[f32; 2]>) -> f32 {
        self.point::<2, 0>(p.into()).0
    }

    /// [`Perlin::noise3`] in `f32` arithmetic.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let p = [0.3, 1.7, -2.2];
    /// assert!((f64::from(n.single().noise3(p)) - n.noise3::<f64>(p.map(f64::from))).abs() < 1e-6);
    /// ```
    #[must_use]
    pub fn noise3(&self, p: impl Into<[f32; 3]>) -> f32 {
        self.point::<3, 0>(p.into()).0
    }

    /// [`Perlin::noise4`] in `f32` arithmetic.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let p = [0.3, 1.7, -2.2, 5.1];
    /// assert!((f64::from(n.single().noise4(p)) - n.noise4::<f64>(p.map(f64::from))).abs() < 1e-6);
    /// ```
    #[must_use]
    pub fn noise4(&self, p: impl Into<[f32; 4]>) -> f32 {
        self.point::<4, 0>(p.into()).0
    }

    /// [`Perlin::noise2_deriv`] in `f32` arithmetic: the value ([`noise2`](Self::noise2)'s
    /// bits) and the gradient.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (v, g) = n.single().noise2_deriv([0.3f32, 1.7]);
    /// let (_, want): (f64, [f64; 2]) = n.noise2_deriv([0.3, 1.7]);
    /// assert_eq!(v, n.single().noise2([0.3, 1.7]));
    /// assert!((f64::from(g[0]) - want[0]).abs() < 1e-5 && (f64::from(g[1]) - want[1]).abs() < 1e-5);
    /// ```
    #[must_use]
    pub fn noise2_deriv(&self, p: impl Into<[f32; 2]>) -> (f32, [f32; 2]) {
        self.point::<2, 2>(p.into())
    }

    /// [`Perlin::noise3_deriv`] in `f32` arithmetic: the value ([`noise3`](Self::noise3)'s
    /// bits) and the gradient.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (v, _) = n.single().noise3_deriv([0.3f32, 1.7, -2.2]);
    /// assert_eq!(v, n.single().noise3([0.3, 1.7, -2.2]));
    /// ```
    #[must_use]
    pub fn noise3_deriv(&self, p: impl Into<[f32; 3]>) -> (f32, [f32; 3]) {
        self.point::<3, 3>(p.into())
    }

    /// [`Perlin::inoise1`] in `f32` arithmetic: the exact mean of the noise over `[lo, hi]`,
    /// any interval (see [`inoise2`](Self::inoise2)).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let m = n.single().inoise1(0.25, 0.75);
    /// assert!((f64::from(m) - n.inoise1::<f64>(0.25, 0.75)).abs() < 1e-6);
    /// assert_eq!(n.single().inoise1(0.3, 0.3), n.single().noise1(0.3));
    /// ```
    #[must_use]
    pub fn inoise1(&self, lo: f32, hi: f32) -> f32 {
        self.box_mean::<1, 0>([lo], [hi]).0
    }

    /// [`Perlin::inoise2`] in `f32` arithmetic: the exact mean of the noise over the box
    /// `[lo, hi]` (corners in any order), within about 21 ulps of 1 (`2^−24`) of the default
    /// path's, its gradient ([`inoise2_deriv`](Self::inoise2_deriv)) within about 105.
    ///
    /// Boxes crossing at most one lattice line per axis (a pixel's footprint on noise of a
    /// cell or more per pixel) run the small-box kernel in `f32`. The others (boxes of several
    /// cells, whose mean is small) and every box of a periodic field take the general sums in
    /// `f32`: boundary points and interior runs, at most about 2 000 terms whatever the box
    /// (docs/MATH.md §11). No `f64` operation either way. A box of zero width is
    /// [`noise2`](Self::noise2)'s value, bit for bit.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let single = n.single();
    /// let (lo, hi) = ([0.25f32, 1.5], [0.75, 2.25]);
    /// let m = single.inoise2(lo, hi);
    /// assert!((f64::from(m) - n.inoise2::<f64>(lo.map(f64::from), hi.map(f64::from))).abs() < 1e-6);
    /// assert_eq!(single.inoise2(hi, lo), m);
    /// assert_eq!(single.inoise2(lo, lo), single.noise2(lo));
    /// assert!(single.inoise2([0.0, f32::NAN], hi).is_nan());
    /// ```
    #[must_use]
    pub fn inoise2(&self, lo: impl Into<[f32; 2]>, hi: impl Into<[f32; 2]>) -> f32 {
        self.box_mean::<2, 0>(lo.into(), hi.into()).0
    }

    /// [`Perlin::inoise3`] in `f32` arithmetic, as [`inoise2`](Self::inoise2) is in 2D (the
    /// general sums at most about 25 000 terms).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (lo, hi) = ([0.25f32, 1.5, -0.5], [0.75, 2.25, 0.125]);
    /// let m = n.single().inoise3(lo, hi);
    /// assert!((f64::from(m) - n.inoise3::<f64>(lo.map(f64::from), hi.map(f64::from))).abs() < 1e-6);
    /// ```
    #[must_use]
    pub fn inoise3(&self, lo: impl Into<[f32; 3]>, hi: impl Into<[f32; 3]>) -> f32 {
        self.box_mean::<3, 0>(lo.into(), hi.into()).0
    }

    /// [`Perlin::inoise2_deriv`] in `f32` arithmetic: the mean ([`inoise2`](Self::inoise2)'s
    /// bits) and its derivative for a shift of the box along each axis.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (lo, hi) = ([0.25f32, 1.5], [0.75, 2.25]);
    /// let (m, g) = n.single().inoise2_deriv(lo, hi);
    /// let (_, want): (f64, [f64; 2]) = n.inoise2_deriv(lo.map(f64::from), hi.map(f64::from));
    /// assert_eq!(m, n.single().inoise2(lo, hi));
    /// assert!((f64::from(g[0]) - want[0]).abs() < 1e-5 && (f64::from(g[1]) - want[1]).abs() < 1e-5);
    /// ```
    #[must_use]
    pub fn inoise2_deriv(&self, lo: impl Into<[f32; 2]>, hi: impl Into<[f32; 2]>) -> (f32, [f32; 2]) {
        self.box_mean::<2, 2>(lo.into(), hi.into())
    }

    /// [`Perlin::inoise3_deriv`] in `f32` arithmetic: the mean ([`inoise3`](Self::inoise3)'s
    /// bits) and its gradient.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (lo, hi) = ([0.25f32, 1.5, -0.5], [0.75, 2.25, 0.125]);
    /// let (m, _) = n.single().inoise3_deriv(lo, hi);
    /// assert_eq!(m, n.single().inoise3(lo, hi));
    /// ```
    #[must_use]
    pub fn inoise3_deriv(&self, lo: impl Into<[f32; 3]>, hi: impl Into<[f32; 3]>) -> (f32, [f32; 3]) {
        self.box_mean::<3, 3>(lo.into(), hi.into())
    }

    #[inline(always)]
    fn point<const D: usize, const G: usize>(&self, p: [f32; D]) -> (f32, [f32; G]) {
        point(&self.perlin, p)
    }

    #[inline(always)]
    fn box_mean<const D: usize, const G: usize>(&self, lo: [f32; D], hi: [f32; D]) -> (f32, [f32; G]) {
        box_mean(&self.perlin, lo, hi)
    }
}

/// The mean of `n` over the box `[lo, hi]` in `f32` and, for `G = D`, its gradient: the point
/// where the box has zero width, the small-box kernel on [`Scalar32`] where it takes the box,
/// else the general sums in `f32` (`single_boxes.rs`).
#[inline(always)]
fn box_mean<const D: usize, const G: usize>(n: &Perlin, lo: [f32; D], hi: [f32; D]) -> (f32, [f32; G]) {
    if lo == hi {
        return point(n, lo);
    }
    if !n.is_periodic_in::<D>() {
        let s = Scalar32;
        let tables = Tables::<Scalar32, D>::new(s, n.permutation(), n.fade());
        let (l, h) = (lo.map(|v| [v]), hi.map(|v| [v]));
        // The fade at run time, as for the points: one kernel for both.
        let r = kernel::box_mean_with::<Scalar32, Fade, D, G>(s, n.fade(), &tables, &l, &h, 1);
        if r.computed != 0 {
            return (r.value[0], r.grad.map(|g| g[0]));
        }
    }
    crate::single_boxes::large_box_mean(n, lo, hi)
}

/// The point value of `n` at `p` and, for `G = D`, the gradient, in `f32`: the point kernel on
/// [`Scalar32`]; a periodic field's corners hashed from their residues mod the periods and
/// then the same arithmetic.
#[inline(always)]
fn point<const D: usize, const G: usize>(n: &Perlin, p: [f32; D]) -> (f32, [f32; G]) {
    let s = Scalar32;
    let tables = Tables::<Scalar32, D>::new(s, n.permutation(), n.fade());
    let x = p.map(|v| [v]);
    // The fade at run time: one kernel for both fades (the same bits as one per fade), half
    // the code to compile.
    let fade = n.fade();
    let r = if n.is_periodic_in::<D>() {
        let hash = periodic_hashes::<D>(n, &p);
        let axes = point_axes::<Scalar32, Fade, D, G>(s, fade, &x, 1);
        noise_of_hashes(s, &tables, axes.each_ref(), &hash, 1)
    } else {
        kernel::noise_with::<Scalar32, Fade, D, G>(s, fade, &tables, &x, 1)
    };
    (r.value[0], r.grad.map(|g| g[0]))
}

/// An fBm evaluated in `f32` arithmetic ([`Fbm::single`]): each octave's coordinates
/// `p · frequency + shift` and its noise ([`Single`]) in `f32`, the octaves summed in `f32` in
/// the default path's order. The octaves' frequencies, amplitudes and shifts are the default
/// path's `f64` values rounded to `f32`, taken per call (a few `f64` operations per octave).
///
/// Besides the point noise's error, each octave's coordinates round to `f32`: at `|p|` of
/// 100 and a frequency of 128 an `f32` coordinate resolves about 1/1000 of a cell, so the
/// finer octaves of a large-coordinate fBm differ from the `f64` path's by up to their
/// amplitude times their slope times that (docs/MATH.md §11).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let v = f.single().fbm2([1.25f32, 3.5]);
/// assert!((f64::from(v) - f.fbm2::<f64>([1.25, 3.5])).abs() < 1e-5);
/// assert!(f.single().fbm3([f32::NAN, 0.0, 0.0]).is_nan());
/// # Ok::<(), inoise::FbmError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingleFbm {
    fbm: Fbm,
}

impl Fbm {
    /// This fBm evaluated in `f32` arithmetic ([`SingleFbm`]).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let f = inoise::Fbm::new(inoise::Perlin::improved(), 4, 2.0, 0.5)?;
    /// assert_eq!(f.single().fbm(), &f);
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub const fn single(&self) -> SingleFbm {
        SingleFbm { fbm: *self }
    }
}

impl SingleFbm {
    /// The fBm.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let f = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5)?;
    /// assert_eq!(f.single().fbm().octave_count(), 6);
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub const fn fbm(&self) -> &Fbm {
        &self.fbm
    }

    /// [`Fbm::fbm2`] in `f32` arithmetic.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let f = inoise::Fbm::new(inoise::Perlin::improved(), 4, 2.0, 0.5)?;
    /// assert!((f64::from(f.single().fbm2([0.3, 0.7])) - f.fbm2::<f64>([0.3, 0.7])).abs() < 1e-6);
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn fbm2(&self, p: impl Into<[f32; 2]>) -> f32 {
        self.sum::<2, 0>(p.into()).0
    }

    /// [`Fbm::fbm3`] in `f32` arithmetic.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let f = inoise::Fbm::new(inoise::Perlin::improved(), 4, 2.0, 0.5)?;
    /// let p = [0.3, 0.7, -1.1];
    /// assert!((f64::from(f.single().fbm3(p)) - f.fbm3::<f64>(p.map(f64::from))).abs() < 1e-6);
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn fbm3(&self, p: impl Into<[f32; 3]>) -> f32 {
        self.sum::<3, 0>(p.into()).0
    }

    /// [`Fbm::fbm2_deriv`] in `f32` arithmetic: the value ([`fbm2`](Self::fbm2)'s bits) and
    /// the gradient, each octave's scaled by its amplitude times its frequency.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let f = inoise::Fbm::new(inoise::Perlin::improved(), 4, 2.0, 0.5)?;
    /// let (v, _) = f.single().fbm2_deriv([0.3f32, 0.7]);
    /// assert_eq!(v, f.single().fbm2([0.3, 0.7]));
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn fbm2_deriv(&self, p: impl Into<[f32; 2]>) -> (f32, [f32; 2]) {
        self.sum::<2, 2>(p.into())
    }

    /// [`Fbm::fbm3_deriv`] in `f32` arithmetic: the value ([`fbm3`](Self::fbm3)'s bits) and
    /// the gradient.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let f = inoise::Fbm::new(inoise::Perlin::improved(), 4, 2.0, 0.5)?;
    /// let (v, _) = f.single().fbm3_deriv([0.3f32, 0.7, -1.1]);
    /// assert_eq!(v, f.single().fbm3([0.3, 0.7, -1.1]));
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn fbm3_deriv(&self, p: impl Into<[f32; 3]>) -> (f32, [f32; 3]) {
        self.sum::<3, 3>(p.into())
    }

    /// `Σ amplitude · noise(p · frequency + shift)` over the octaves in `f32`, and for `G = D`
    /// the gradient, `Σ (amplitude · frequency) · ∇noise`.
    #[allow(clippy::cast_possible_truncation)]
    fn sum<const D: usize, const G: usize>(&self, p: [f32; D]) -> (f32, [f32; G]) {
        let (mut total, mut grad) = (0.0f32, [0.0f32; G]);
        self.fbm.each_octave(|field, octave| {
            let (f, a) = (octave.frequency as f32, octave.amplitude as f32);
            let shift = octave.shift::<D>();
            let q: [f32; D] = core::array::from_fn(|e| p[e] * f + shift[e] as f32);
            let (v, g) = point::<D, G>(field, q);
            total += a * v;
            let scale = a * f;
            for (t, ge) in grad.iter_mut().zip(g) {
                *t += scale * ge;
            }
        });
        (total, grad)
    }
}

/// The hashes of the corners of `p`'s cell on a periodic field, in the kernel's corner order
/// (bit `D − 1 − e`: axis `e` at the cell's high side), each chained as `P[… P[P[X] + Y] …]`
/// from the corner's residues mod the axes' periods.
fn periodic_hashes<const D: usize>(n: &Perlin, p: &[f32; D]) -> [u8; CORNERS] {
    let perm = n.permutation();
    let periods = Period::of::<D>(n.period());
    let mut low = [0u8; D];
    let mut high = [0u8; D];
    for e in 0..D {
        let (cell, _, byte) = Scalar32.split_one(p[e]);
        (low[e], high[e]) = cell_residues(periods[e], cell, byte);
    }
    let mut hash = [0u8; CORNERS];
    for (corner, h) in hash.iter_mut().enumerate().take(1 << D) {
        let mut chain = 0u8;
        for e in 0..D {
            let r = if (corner >> (D - 1 - e)) & 1 == 1 { high[e] } else { low[e] };
            chain = perm[usize::from(chain.wrapping_add(r))];
        }
        *h = chain;
    }
    hash
}

/// The residues mod `period` of an integer-valued `cell`, whose residue mod 256 is `byte`, and
/// of the cell above it.
#[inline]
pub(crate) fn cell_residues(period: Period, cell: f32, byte: u8) -> (u8, u8) {
    if period == Period::PLAIN {
        return (byte, byte.wrapping_add(1));
    }
    let r = residue(cell, period.len());
    (r, period.add(r, 1))
}

/// `cell mod period` for an integer-valued `cell` (`period` in `1..=256`): by integers below
/// `2^24`, where every `f32` integer converts exactly, and by an exact `fmod` beyond. NaN
/// gives 0 (its fraction is NaN, and so is the result).
fn residue(cell: f32, period: u16) -> u8 {
    let p = i32::from(period);
    let r = if libm::fabsf(cell) < 16_777_216.0 {
        #[allow(clippy::cast_possible_truncation)]
        let c = cell as i32;
        c.rem_euclid(p)
    } else {
        let pf = f32::from(period);
        let r = libm::fmodf(cell, pf);
        #[allow(clippy::cast_possible_truncation)]
        let r = (if r < 0.0 { r + pf } else { r }) as i32;
        r
    };
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let r = r as u8; // in [0, period) ⊂ [0, 255]
    r
}
