//! Fractal Brownian motion: a sum of octaves of the noise, and its exact box mean.

use core::fmt;

use crate::float::{Float, widen};
use crate::perlin::Perlin;

/// Why [`Fbm::new`] rejected a configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FbmError {
    /// `octaves` must be in `1..=Fbm::MAX_OCTAVES`; holds the value given.
    Octaves(u32),
    /// `lacunarity` must be finite and positive; holds the value given.
    Lacunarity(f64),
    /// `gain` must be finite; holds the value given.
    Gain(f64),
}

impl fmt::Display for FbmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Octaves(n) => write!(f, "fBm needs 1..={} octaves, got {n}", Fbm::MAX_OCTAVES),
            Self::Lacunarity(l) => write!(f, "fBm lacunarity must be finite and positive, got {l}"),
            Self::Gain(g) => write!(f, "fBm gain must be finite, got {g}"),
        }
    }
}

impl core::error::Error for FbmError {}

/// Fractal Brownian motion over a [`Perlin`] field:
/// `fbm(p) = Σ_{i<octaves} gainⁱ · noise(lacunarityⁱ · p + i·s)`, with the fixed per-axis shift
/// `s = (0.3183…, 0.5774…, 0.7071…, 0.4142…)` so the octaves do not vanish together at lattice
/// points.
///
/// The box versions (`ifbm1`..`ifbm4`) are exact: the mean over a box is the sum of each
/// octave's mean over the box scaled by its frequency (an affine change of variables keeps
/// means), so octaves far above the footprint's Nyquist limit average to nearly zero by
/// themselves: no frequency clamping.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let v: f64 = f.fbm2([0.3, 0.7]);
/// let m: f64 = f.ifbm2([0.0, 0.5], [0.6, 0.9]);
/// assert!(v.abs() <= f.bound::<2>() && m.abs() <= f.bound::<2>());
/// // Over a footprint many cells wide the fine octaves vanish, and so does most of the sum.
/// let wide: f64 = f.ifbm2([0.0, 0.0], [300.0, 300.0]);
/// assert!(wide.abs() < 0.01);
/// # Ok::<(), inoise::FbmError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fbm {
    noise: Perlin,
    octaves: u32,
    lacunarity: f64,
    gain: f64,
    /// The factor each octave's period grows by while it stays within 256: the lacunarity
    /// when it is a whole number up to 256, else 1 (see [`Fbm::tiles`]).
    growth: u16,
}

impl Fbm {
    /// Per-axis offset added to octave `i`'s coordinates, times `i`: irrational-looking steps
    /// (1/π, 1/√3, 1/√2, √2 − 1, to 9 digits) so that octaves do not all sit on lattice points,
    /// where every octave is zero, at once.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// assert_eq!(inoise::Fbm::OCTAVE_SHIFT[0], 0.318_309_886);
    /// ```
    // Written to 9 digits on purpose: the values are part of the field's definition.
    #[allow(clippy::approx_constant)]
    pub const OCTAVE_SHIFT: [f64; 4] = [0.318_309_886, 0.577_350_269, 0.707_106_781, 0.414_213_562];

    /// The most octaves [`Fbm::new`] accepts.
    pub const MAX_OCTAVES: u32 = 64;

    /// An fBm with `octaves` octaves, frequency × `lacunarity` and amplitude × `gain` per octave.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fbm, FbmError, Perlin};
    /// assert!(Fbm::new(Perlin::improved(), 8, 2.0, 0.5).is_ok());
    /// assert_eq!(Fbm::new(Perlin::improved(), 0, 2.0, 0.5), Err(FbmError::Octaves(0)));
    /// assert!(Fbm::new(Perlin::improved(), 4, f64::NAN, 0.5).is_err());
    /// ```
    ///
    /// # Errors
    /// [`FbmError`] if `octaves` is 0 or above [`Fbm::MAX_OCTAVES`], `lacunarity` is not finite
    /// and positive, or `gain` is not finite.
    pub fn new(noise: Perlin, octaves: u32, lacunarity: f64, gain: f64) -> Result<Self, FbmError> {
        if octaves == 0 || octaves > Self::MAX_OCTAVES {
            return Err(FbmError::Octaves(octaves));
        }
        if !(lacunarity.is_finite() && lacunarity > 0.0) {
            return Err(FbmError::Lacunarity(lacunarity));
        }
        if !gain.is_finite() {
            return Err(FbmError::Gain(gain));
        }
        let whole = libm::floor(lacunarity) == lacunarity;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let growth = if whole && lacunarity <= 256.0 { lacunarity as u16 } else { 1 }; // 1..=256
        Ok(Self { noise, octaves, lacunarity, gain, growth })
    }

    /// The underlying noise field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::classic(), 3, 2.0, 0.5).unwrap();
    /// assert_eq!(f.noise(), Perlin::classic());
    /// ```
    #[must_use]
    pub const fn noise(&self) -> Perlin {
        self.noise
    }

    /// A bound on `|fbm|` and `|ifbm|` in dimension `D` (1 to 4, checked at compile time):
    /// `Σ |gain|ⁱ · BOUND`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 2, 2.0, 0.5).unwrap();
    /// assert_eq!(f.bound::<3>(), 1.5 * inoise::BOUND_3D);
    /// ```
    #[must_use]
    pub fn bound<const D: usize>(&self) -> f64 {
        let per_octave = crate::grad::l1_bound::<D>();
        // |gainⁱ| by repeated multiplication is |gain|ⁱ by repeated multiplication, bit for bit.
        let total: f64 = self.octaves().map(|o| o.amplitude.abs()).sum();
        total * per_octave
    }

    /// A bound on each gradient component of `fbm` and `ifbm` in dimension `D` (1 to 4,
    /// checked at compile time): `Σ |gain|ⁱ · lacunarityⁱ · slope bound` (the field's fade's,
    /// [`Fade::slope_bound`]).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 2, 2.0, 0.5).unwrap();
    /// assert_eq!(f.slope_bound::<3>(), 2.0 * inoise::SLOPE_3D);
    /// ```
    ///
    /// [`Fade::slope_bound`]: crate::Fade::slope_bound
    #[must_use]
    pub fn slope_bound<const D: usize>(&self) -> f64 {
        let per_octave = crate::grad::l1_bound::<D>();
        let total: f64 = self.octaves().map(|o| (o.amplitude * o.frequency).abs()).sum();
        total * self.noise.fade().slope_bound(per_octave)
    }

    /// The number of octaves.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// assert_eq!(Fbm::new(Perlin::improved(), 6, 2.0, 0.5).unwrap().octave_count(), 6);
    /// ```
    #[must_use]
    #[inline]
    pub const fn octave_count(&self) -> u32 {
        self.octaves
    }

    /// The frequency ratio between consecutive octaves.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// assert_eq!(Fbm::new(Perlin::improved(), 6, 2.5, 0.5).unwrap().lacunarity(), 2.5);
    /// ```
    #[must_use]
    #[inline]
    pub const fn lacunarity(&self) -> f64 {
        self.lacunarity
    }

    /// Whether this fBm repeats with its field's period ([`Perlin::period`]) on every axis:
    /// true exactly when the lacunarity is a whole number.
    ///
    /// Octave `i` samples the field at `lacunarityⁱ · p + shift`; moving `p` by one period `P`
    /// moves that by `lacunarityⁱ · P`, a whole number of periods only for a whole-number
    /// lacunarity. With `tiles()` false the sum still exists but shows a seam at the period.
    ///
    /// So that the finer octaves of a tile do not repeat the coarsest one `lacunarityⁱ` times,
    /// each octave's field has its own period where the lacunarity `L` is whole: octave `i`
    /// uses `P·Lⁱ` on an axis of period `P` while that is at most 256, and keeps the last such
    /// period after (it still divides `P·Lⁱ`, so the octave still tiles). The plain field's
    /// 256 never grows. [`Octave::period`] and [`Fbm::octave_noise`] give each octave's.
    /// The repeat holds to the rounding of the octaves' coordinates: `lacunarityⁱ · p + shift`
    /// and its shifted copy round differently (the shifts are not on a binary grid), so the
    /// two sides agree within about 1e-12, not bit for bit.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fbm, Perlin};
    /// let field = Perlin::improved().with_period([16, 16, 256, 256])?;
    /// let f = Fbm::new(field, 5, 2.0, 0.5)?;
    /// assert!(f.tiles());
    /// let (a, b): (f64, f64) = (f.fbm2([0.25, 1.5]), f.fbm2([0.25 + 16.0, 1.5]));
    /// assert!((a - b).abs() < 1e-12);
    /// assert!(!Fbm::new(field, 5, 1.9, 0.5)?.tiles());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// [`Perlin::period`]: crate::Perlin::period
    #[must_use]
    pub fn tiles(&self) -> bool {
        libm::floor(self.lacunarity) == self.lacunarity
    }

    /// The field octave `octave` samples: [`Fbm::noise`] with the octave's period
    /// ([`Octave::period`]).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved().with_period([8, 100, 256, 256])?, 4, 2.0, 0.5)?;
    /// let periods: Vec<[u16; 4]> = f.octaves().map(|o| f.octave_noise(&o).period()).collect();
    /// assert_eq!(periods, [[8, 100, 256, 256], [16, 200, 256, 256], [32, 200, 256, 256], [64, 200, 256, 256]]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn octave_noise(&self, octave: &Octave) -> Perlin {
        self.noise.at_period(octave.period)
    }

    /// The amplitude ratio between consecutive octaves.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// assert_eq!(Fbm::new(Perlin::improved(), 6, 2.0, -0.4).unwrap().gain(), -0.4);
    /// ```
    #[must_use]
    #[inline]
    pub const fn gain(&self) -> f64 {
        self.gain
    }

    /// The octaves, lowest frequency first: what [`Fbm::fbm2`] and the others sum, exposed so
    /// that other evaluators (SIMD batches) produce the same coordinates bit for bit.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 3, 2.0, 0.5).unwrap();
    /// let p = [0.25f64, 0.5];
    /// let sum: f64 = f.octaves().map(|o| o.amplitude * f.noise().noise2(o.apply(p))).sum();
    /// assert_eq!(sum, f.fbm2(p));
    /// ```
    #[must_use]
    #[inline]
    pub const fn octaves(&self) -> Octaves {
        Octaves {
            index: 0,
            count: self.octaves,
            frequency: 1.0,
            amplitude: 1.0,
            lacunarity: self.lacunarity,
            gain: self.gain,
            period: self.noise.period(),
            growth: self.growth,
        }
    }

    /// `f(field, octave)` for each octave, with the octave's field: the fBm's own unless the
    /// octave's period differs (no copy in the usual case).
    #[inline(always)]
    pub(crate) fn each_octave(&self, mut f: impl FnMut(&Perlin, &Octave)) {
        let base = self.noise.period();
        for octave in self.octaves() {
            let scaled;
            let field = if octave.period == base {
                &self.noise
            } else {
                scaled = self.noise.at_period(octave.period);
                &scaled
            };
            f(field, &octave);
        }
    }

    /// Sums `amplitude · f(octave)` over the octaves.
    #[inline]
    fn sum_octaves(&self, mut f: impl FnMut(&Perlin, &Octave) -> f64) -> f64 {
        let mut total = 0.0;
        self.each_octave(|field, octave| total += octave.amplitude * f(field, octave));
        total
    }

    /// [`Self::sum_octaves`] of values and gradients: the value summed as there, each
    /// octave's gradient scaled by `amplitude · frequency` (the chain rule for `p · frequency`).
    #[inline]
    fn sum_octaves_deriv<const D: usize>(
        &self,
        mut f: impl FnMut(&Perlin, &Octave) -> (f64, [f64; D]),
    ) -> (f64, [f64; D]) {
        let mut total = 0.0;
        let mut grad = [0.0; D];
        self.each_octave(|field, octave| {
            let (v, g) = f(field, octave);
            total += octave.amplitude * v;
            let scale = octave.amplitude * octave.frequency;
            for (t, ge) in grad.iter_mut().zip(g) {
                *t += scale * ge;
            }
        });
        (total, grad)
    }
}

/// One octave of an [`Fbm`]: it samples the noise at `p · frequency + shift` and weighs the
/// sample by `amplitude`.
///
/// ```
/// # extern crate inoise_core as inoise;
/// # use inoise::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 3, 2.0, 0.5).unwrap();
/// let third = f.octaves().last().unwrap();
/// assert_eq!((third.frequency, third.amplitude), (4.0, 0.25));
/// assert_eq!(third.shift::<3>()[1], 2.0 * Fbm::OCTAVE_SHIFT[1]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Octave {
    /// `lacunarityⁱ` for octave `i`, by repeated multiplication.
    pub frequency: f64,
    /// `gainⁱ`, by repeated multiplication.
    pub amplitude: f64,
    /// `i · Fbm::OCTAVE_SHIFT[axis]`, per axis; see [`Octave::shift`].
    shift: [f64; 4],
    /// The period of the octave's field (see [`Fbm::tiles`]); valid by construction.
    period: [u16; 4],
}

impl Octave {
    /// The offset added to each of the `D` coordinates (1 to 4, checked at compile time):
    /// `i · Fbm::OCTAVE_SHIFT[axis]` for octave `i`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 3, 2.0, 0.5).unwrap();
    /// let third = f.octaves().last().unwrap();
    /// assert_eq!(third.shift::<2>(), [2.0 * Fbm::OCTAVE_SHIFT[0], 2.0 * Fbm::OCTAVE_SHIFT[1]]);
    /// ```
    #[must_use]
    pub fn shift<const D: usize>(&self) -> [f64; D] {
        const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
        core::array::from_fn(|e| self.shift[e])
    }

    /// The period of each axis of the field this octave samples ([`Fbm::octave_noise`]).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved().with_period([4; 4]).unwrap(), 3, 3.0, 0.5).unwrap();
    /// let p: Vec<u16> = f.octaves().map(|o| o.period()[0]).collect();
    /// assert_eq!(p, [4, 12, 36]);
    /// ```
    #[must_use]
    pub const fn period(&self) -> [u16; 4] {
        self.period
    }

    /// `p · frequency + shift` on each axis: where this octave samples the noise.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 2, 2.0, 0.5).unwrap();
    /// let second = f.octaves().nth(1).unwrap();
    /// assert_eq!(second.apply([1.0]), [2.0 + Fbm::OCTAVE_SHIFT[0]]);
    /// ```
    #[must_use]
    #[inline]
    pub fn apply<const D: usize>(&self, p: [f64; D]) -> [f64; D] {
        let mut q = p;
        for (q, s) in q.iter_mut().zip(self.shift) {
            *q = *q * self.frequency + s;
        }
        q
    }
}

/// The iterator of [`Fbm::octaves`]: exactly [`Fbm::octave_count`] octaves.
///
/// ```
/// # extern crate inoise_core as inoise;
/// # use inoise::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 5, 1.5, 0.5).unwrap();
/// assert_eq!(f.octaves().len(), 5);
/// let freqs: Vec<f64> = f.octaves().map(|o| o.frequency).collect();
/// assert_eq!(freqs, [1.0, 1.5, 2.25, 3.375, 5.0625]);
/// ```
#[derive(Clone, Debug)]
pub struct Octaves {
    index: u32,
    count: u32,
    frequency: f64,
    amplitude: f64,
    lacunarity: f64,
    gain: f64,
    period: [u16; 4],
    growth: u16,
}

impl Iterator for Octaves {
    type Item = Octave;

    #[inline]
    fn next(&mut self) -> Option<Octave> {
        if self.index >= self.count {
            return None;
        }
        let i = f64::from(self.index);
        let octave = Octave {
            frequency: self.frequency,
            amplitude: self.amplitude,
            shift: Fbm::OCTAVE_SHIFT.map(|step| i * step),
            period: self.period,
        };
        for p in &mut self.period {
            // Both at most 256, so the product fits; growth 1 (or 256 at 256) keeps it.
            let grown = u32::from(*p) * u32::from(self.growth);
            if let Ok(g) = u16::try_from(grown)
                && g <= 256
            {
                *p = g;
            }
        }
        self.index += 1;
        self.frequency *= self.lacunarity;
        self.amplitude *= self.gain;
        Some(octave)
    }

    #[inline]
    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = usize::try_from(self.count.saturating_sub(self.index)).unwrap_or(usize::MAX);
        (left, Some(left))
    }
}

impl ExactSizeIterator for Octaves {}

/// `fbmD` and `ifbmD` for one dimension.
macro_rules! fbm_dim {
    ($dim:literal, $fbm:ident, $ifbm:ident, $noise:ident, $inoise:ident, $point_doc:literal, $box_doc:literal) => {
        impl Fbm {
            #[doc = $point_doc]
            #[must_use]
            #[inline]
            pub fn $fbm<T: Float>(&self, p: impl Into<[T; $dim]>) -> T {
                let p: [f64; $dim] = widen(p.into());
                T::from_f64(self.sum_octaves(|n, o| n.$noise(o.apply(p))))
            }

            #[doc = $box_doc]
            #[must_use]
            #[inline]
            pub fn $ifbm<T: Float>(&self, lo: impl Into<[T; $dim]>, hi: impl Into<[T; $dim]>) -> T {
                let (lo, hi): ([f64; $dim], [f64; $dim]) = (widen(lo.into()), widen(hi.into()));
                T::from_f64(self.sum_octaves(|n, o| n.$inoise(o.apply(lo), o.apply(hi))))
            }
        }
    };
}

/// `fbmD_deriv` and `ifbmD_deriv` for one dimension.
macro_rules! fbm_deriv_dim {
    ($dim:literal, $fbm:ident, $ifbm:ident, $point_doc:literal, $box_doc:literal) => {
        impl Fbm {
            #[doc = $point_doc]
            #[must_use]
            #[inline]
            pub fn $fbm<T: Float>(&self, p: impl Into<[T; $dim]>) -> (T, [T; $dim]) {
                let p: [f64; $dim] = widen(p.into());
                narrow(self.sum_octaves_deriv(|n, o| n.point_deriv::<f64, $dim>(o.apply(p))))
            }

            #[doc = $box_doc]
            #[must_use]
            #[inline]
            pub fn $ifbm<T: Float>(
                &self,
                lo: impl Into<[T; $dim]>,
                hi: impl Into<[T; $dim]>,
            ) -> (T, [T; $dim]) {
                let (lo, hi): ([f64; $dim], [f64; $dim]) = (widen(lo.into()), widen(hi.into()));
                narrow(
                    self.sum_octaves_deriv(|n, o| {
                        n.box_mean_deriv::<f64, $dim>(o.apply(lo), o.apply(hi), None)
                    }),
                )
            }
        }
    };
}

/// A value and gradient rounded to `T`.
#[inline]
fn narrow<T: Float, const D: usize>((v, g): (f64, [f64; D])) -> (T, [T; D]) {
    let mut out = [T::from_f64(0.0); D];
    for (o, ge) in out.iter_mut().zip(g) {
        *o = T::from_f64(ge);
    }
    (T::from_f64(v), out)
}

fbm_deriv_dim!(
    2,
    fbm2_deriv,
    ifbm2_deriv,
    "[`Fbm::fbm2`] and its gradient: each octave's gradient scaled by its frequency and amplitude; the value is `fbm2`'s bits.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nlet (v, g): (f64, [f64; 2]) = f.fbm2_deriv([0.25, 0.5]);\nassert_eq!(v, f.fbm2([0.25f64, 0.5]));\nassert!(g.iter().all(|c| c.abs() <= f.slope_bound::<2>()));\n```",
    "[`Fbm::ifbm2`] and its gradient for a shift of the box; the value is `ifbm2`'s bits.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nlet (m, _): (f64, [f64; 2]) = f.ifbm2_deriv([0.0, 0.0], [0.5, 0.5]);\nassert_eq!(m, f.ifbm2([0.0f64, 0.0], [0.5, 0.5]));\n```"
);
fbm_deriv_dim!(
    3,
    fbm3_deriv,
    ifbm3_deriv,
    "[`Fbm::fbm3`] and its gradient: each octave's gradient scaled by its frequency and amplitude; the value is `fbm3`'s bits.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nlet (v, _): (f64, [f64; 3]) = f.fbm3_deriv([0.25, 0.5, 0.75]);\nassert_eq!(v, f.fbm3([0.25f64, 0.5, 0.75]));\n```",
    "[`Fbm::ifbm3`] and its gradient for a shift of the box; the value is `ifbm3`'s bits.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nlet (m, _): (f64, [f64; 3]) = f.ifbm3_deriv([0.0; 3], [0.5; 3]);\nassert_eq!(m, f.ifbm3([0.0f64; 3], [0.5; 3]));\n```"
);
fbm_deriv_dim!(
    4,
    fbm4_deriv,
    ifbm4_deriv,
    "[`Fbm::fbm4`] and its gradient: each octave's gradient scaled by its frequency and amplitude; the value is `fbm4`'s bits.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nlet (v, _): (f64, [f64; 4]) = f.fbm4_deriv([0.25; 4]);\nassert_eq!(v, f.fbm4([0.25f64; 4]));\n```",
    "[`Fbm::ifbm4`] and its gradient for a shift of the box; the value is `ifbm4`'s bits.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nlet (m, _): (f64, [f64; 4]) = f.ifbm4_deriv([0.0; 4], [0.5; 4]);\nassert_eq!(m, f.ifbm4([0.0f64; 4], [0.5; 4]));\n```"
);

fbm_dim!(
    2,
    fbm2,
    ifbm2,
    noise2,
    inoise2,
    "2D fBm at `p`.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nassert!(f.fbm2([0.25f64, 0.5]).abs() <= f.bound::<2>());\n```",
    "The exact mean of [`Fbm::fbm2`] over the box `[lo, hi]`.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nassert!(f.ifbm2([0.0f64, 0.0], [0.5, 0.5]).abs() <= f.bound::<2>());\n```"
);
fbm_dim!(
    3,
    fbm3,
    ifbm3,
    noise3,
    inoise3,
    "3D fBm at `p`.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nassert!(f.fbm3([0.25f64, 0.5, 0.75]).abs() <= f.bound::<3>());\n```",
    "The exact mean of [`Fbm::fbm3`] over the box `[lo, hi]`.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nassert!(f.ifbm3([0.0f64; 3], [0.5; 3]).abs() <= f.bound::<3>());\n```"
);
fbm_dim!(
    4,
    fbm4,
    ifbm4,
    noise4,
    inoise4,
    "4D fBm at `p`.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nassert!(f.fbm4([0.25f64; 4]).abs() <= f.bound::<4>());\n```",
    "The exact mean of [`Fbm::fbm4`] over the box `[lo, hi]`.\n\n```\n# extern crate inoise_core as inoise;\n# use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();\nassert!(f.ifbm4([0.0f64; 4], [0.5; 4]).abs() <= f.bound::<4>());\n```"
);

/// 1D takes and returns scalars, as [`Perlin::noise1`] does.
///
/// [`Perlin::noise1`]: crate::Perlin::noise1
impl Fbm {
    /// 1D fBm at `x`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();
    /// let v: f64 = f.fbm1(0.25);
    /// assert!(v.abs() <= f.bound::<1>());
    /// ```
    #[must_use]
    #[inline]
    pub fn fbm1<T: Float>(&self, x: T) -> T {
        let p = widen([x]);
        T::from_f64(self.sum_octaves(|n, o| n.noise1_arr(o.apply(p))))
    }

    /// The exact mean of [`Fbm::fbm1`] over `[lo, hi]`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();
    /// assert_eq!(f.ifbm1(0.25, 0.25), f.fbm1(0.25f64));
    /// ```
    #[must_use]
    #[inline]
    pub fn ifbm1<T: Float>(&self, lo: T, hi: T) -> T {
        let (lo, hi) = (widen([lo]), widen([hi]));
        T::from_f64(self.sum_octaves(|n, o| n.inoise1_arr(o.apply(lo), o.apply(hi))))
    }

    /// [`Fbm::fbm1`] and its derivative: each octave's derivative scaled by its frequency and
    /// amplitude; the value is `fbm1`'s bits.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();
    /// let (v, d): (f64, f64) = f.fbm1_deriv(0.25);
    /// assert_eq!(v, f.fbm1(0.25f64));
    /// let h = 1e-6;
    /// assert!((d - (f.fbm1(0.25 + h) - f.fbm1(0.25 - h)) / (2.0 * h)).abs() < 1e-6);
    /// ```
    #[must_use]
    #[inline]
    pub fn fbm1_deriv<T: Float>(&self, x: T) -> (T, T) {
        let p = widen([x]);
        let (v, [d]) = narrow::<T, 1>(self.sum_octaves_deriv(|n, o| n.point_deriv::<f64, 1>(o.apply(p))));
        (v, d)
    }

    /// [`Fbm::ifbm1`] and its derivative for a shift of the interval; the value is `ifbm1`'s
    /// bits.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// # use inoise::{Fbm, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).unwrap();
    /// assert_eq!(f.ifbm1_deriv(0.25, 0.25), f.fbm1_deriv(0.25f64));
    /// ```
    #[must_use]
    #[inline]
    pub fn ifbm1_deriv<T: Float>(&self, lo: T, hi: T) -> (T, T) {
        let (lo, hi) = (widen([lo]), widen([hi]));
        let (v, [d]) = narrow::<T, 1>(
            self.sum_octaves_deriv(|n, o| n.box_mean_deriv::<f64, 1>(o.apply(lo), o.apply(hi), None)),
        );
        (v, d)
    }
}
