//! Statistics of the noise and of fBm over a box or a pixel's footprint, and the filtered
//! nonlinear functions they give (docs/MATH.md §10): the mean and variance of the values,
//! the mean and covariance of the slopes, from the exact box means and second moments; and
//! from them filtered bump shading, turbulence, transfer curves and `sin`.

use core::fmt;

use crate::fbm::Fbm;
use crate::float::{Float, widen};
use crate::footprint::{Footprint, Probe, bounds};
use crate::length::LengthError;
use crate::moments::{NODES, WEIGHTS};
use crate::perlin::Perlin;

/// The mean and covariance of a slope field (a height field's gradient) over a box or a
/// pixel's footprint: what filtered bump shading needs (LEAN mapping's first and second
/// moments), from [`Perlin::inoise2_slope_stats`] or [`FbmFilter::slopes`].
///
/// ```
/// # extern crate inoise_core as inoise;
/// let n = inoise::Perlin::improved();
/// let s = n.inoise2_slope_stats([0.25, 0.5], [1.75, 1.25]);
/// let (_, g): (f64, [f64; 2]) = n.inoise2_deriv([0.25, 0.5], [1.75, 1.25]);
/// assert!((s.mean[0] - g[0]).abs() < 1e-14 && (s.mean[1] - g[1]).abs() < 1e-14);
/// assert!(s.covariance[0][0] >= 0.0 && s.covariance[1][1] >= 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlopeStats<const D: usize> {
    /// The mean gradient.
    pub mean: [f64; D],
    /// The gradient's covariance, `E[∇n ∇nᵀ] − mean meanᵀ` (symmetric, positive
    /// semi-definite up to rounding).
    pub covariance: [[f64; D]; D],
}

impl<const D: usize> SlopeStats<D> {
    /// No slope anywhere: a flat, constant field.
    pub const FLAT: Self = Self { mean: [0.0; D], covariance: [[0.0; D]; D] };

    /// NaN in every entry: the statistics of a non-finite box or footprint.
    const NAN: Self = Self { mean: [f64::NAN; D], covariance: [[f64::NAN; D]; D] };

    /// From a mean gradient and the mean of `∇n ∇nᵀ`.
    fn from_moments(mean: [f64; D], second: [[f64; D]; D]) -> Self {
        let mut covariance = second;
        for (a, row) in covariance.iter_mut().enumerate() {
            for (b, v) in row.iter_mut().enumerate() {
                *v -= mean[a] * mean[b];
            }
        }
        Self { mean, covariance }
    }
}

impl SlopeStats<2> {
    /// The mean Lambert shading, `E[max(0, N·L)]`, of a bump-mapped plane whose height is
    /// `amplitude` times the field these slopes are of, lit from `light` (any length; `z`
    /// the plane's normal, `x` and `y` the field's axes): the slopes taken as normal with
    /// this mean and covariance, and the expectation by 5 × 5-point Gauss–Hermite quadrature.
    /// With zero covariance it is the shading of the mean slope; `light` not finite or zero
    /// gives NaN.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::SlopeStats;
    /// let flat = SlopeStats::<2>::FLAT.lambert(1.0, [0.0, 0.0, 2.0]);
    /// assert!((flat - 1.0).abs() < 1e-15);
    /// // A rough patch seen from a grazing light is darker on average than its mean plane.
    /// let rough = SlopeStats { mean: [0.0; 2], covariance: [[0.5, 0.0], [0.0, 0.5]] };
    /// let light = [0.8, 0.0, 0.6];
    /// assert!(rough.lambert(0.5, light) < SlopeStats::<2>::FLAT.lambert(0.5, light));
    /// ```
    #[must_use]
    pub fn lambert(&self, amplitude: f64, light: [f64; 3]) -> f64 {
        let norm = libm::sqrt(light[0] * light[0] + light[1] * light[1] + light[2] * light[2]);
        if !(norm.is_finite() && norm > 0.0) {
            return f64::NAN;
        }
        let l = light.map(|c| c / norm);
        let shade = |s: [f64; 2]| {
            let n = [-amplitude * s[0], -amplitude * s[1], 1.0];
            let len = libm::sqrt(n[0] * n[0] + n[1] * n[1] + 1.0);
            ((n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / len).max(0.0)
        };
        let cov = &self.covariance;
        // Cholesky of the covariance; a negative variance from rounding counts as zero.
        let l00 = libm::sqrt(cov[0][0].max(0.0));
        let l10 = if l00 > 0.0 { cov[1][0] / l00 } else { 0.0 };
        let l11 = libm::sqrt((cov[1][1] - l10 * l10).max(0.0));
        let mut sum = 0.0;
        for &(z0, w0) in &HERMITE {
            for &(z1, w1) in &HERMITE {
                let s = [self.mean[0] + l00 * z0, self.mean[1] + l10 * z0 + l11 * z1];
                sum += w0 * w1 * shade(s);
            }
        }
        // NaN statistics give NaN (`max` would have hidden them).
        let nan = amplitude.is_nan() || self.mean.iter().chain(cov.iter().flatten()).any(|v| v.is_nan());
        if nan { f64::NAN } else { sum }
    }
}

/// The mean and variance of a value over a box or a pixel's footprint, from
/// [`Perlin::inoise2_value_stats`] or [`FbmFilter::values`]: with them, nonlinear functions of
/// the value filter as their expectation for a normal value of that mean and variance.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::ValueStats;
/// let v = ValueStats { mean: 0.2, variance: 0.0 };
/// assert_eq!(v.abs(), 0.2);
/// assert!((v.sin(1.0) - 1.2f64.sin()).abs() < 1e-15);
/// // A spread value: |x| averages above |mean|, sin(x) shrinks by exp(−variance / 2).
/// let spread = ValueStats { mean: 0.2, variance: 0.09 };
/// assert!(spread.abs() > 0.2);
/// assert!((spread.sin(1.0) - 1.2f64.sin() * (-0.045f64).exp()).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValueStats {
    /// The mean.
    pub mean: f64,
    /// The variance (not negative, up to rounding).
    pub variance: f64,
}

impl ValueStats {
    /// The standard deviation, from a variance taken as zero where rounding made it negative.
    fn sigma(&self) -> f64 {
        libm::sqrt(non_negative(self.variance))
    }

    /// `E[|X|]` for `X` normal with this mean and variance (the folded normal's mean);
    /// `|mean|` for a variance of zero.
    #[must_use]
    pub fn abs(&self) -> f64 {
        let (m, s) = (self.mean, self.sigma());
        if s == 0.0 || m.is_nan() {
            return if s.is_nan() { f64::NAN } else { m.abs() };
        }
        let z = m / s;
        s * FRAC_2_SQRT_2PI * libm::exp(-0.5 * z * z) + m * (1.0 - 2.0 * normal_cdf(-z))
    }

    /// `E[sin(phase + X)]` for `X` normal with this mean and variance:
    /// `sin(phase + mean) · exp(−variance / 2)`, exactly (marble-like patterns,
    /// `sin(x + fbm)`, filtered).
    #[must_use]
    pub fn sin(&self, phase: f64) -> f64 {
        libm::sin(phase + self.mean) * libm::exp(-0.5 * non_negative(self.variance))
    }

    /// `E[curve(X)]` for `X` normal with this mean and variance, `curve` the piecewise-linear
    /// function through the `(x, y)` points `stops` (sorted by `x`, constant beyond the first
    /// and the last): a transfer curve or one channel of a colour ramp, filtered exactly for
    /// that normal value, in closed form per segment. NaN for no stops, stops out of order
    /// or not finite, or NaN statistics. [`ramp_colors`](Self::ramp_colors) filters several
    /// channels at once.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::ValueStats;
    /// let ramp = [(-0.5, 0.0), (0.0, 0.2), (0.5, 1.0)];
    /// // No spread: the curve at the mean.
    /// assert!((ValueStats { mean: 0.25, variance: 0.0 }.ramp(&ramp) - 0.6).abs() < 1e-15);
    /// // A wide spread tends to the mean of the ends.
    /// assert!((ValueStats { mean: 0.0, variance: 1e6 }.ramp(&ramp) - 0.5).abs() < 1e-3);
    /// ```
    #[must_use]
    pub fn ramp(&self, stops: &[(f64, f64)]) -> f64 {
        let [v] = self.ramp_with(stops.iter().map(|&(x, y)| (x, [y])));
        v
    }

    /// [`ramp`](Self::ramp) for a colour ramp (or any `N` curves through the same `x`s): the
    /// stops `(x, [y₀, …])` give each channel's curve, and each channel is filtered exactly
    /// for this normal value. The normal's distribution at each stop is taken once for all
    /// channels. NaN in every channel for no stops, stops out of order or not finite, or NaN
    /// statistics.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::ValueStats;
    /// // Black to orange to white.
    /// let ramp = [(0.0, [0.0, 0.0, 0.0]), (0.3, [1.0, 0.5, 0.0]), (0.6, [1.0, 1.0, 1.0])];
    /// let v = ValueStats { mean: 0.3, variance: 0.01 };
    /// let rgb = v.ramp_colors(&ramp);
    /// let red: Vec<(f64, f64)> = ramp.iter().map(|&(x, c)| (x, c[0])).collect();
    /// assert!((rgb[0] - v.ramp(&red)).abs() < 1e-15);
    /// // Spread around the orange stop pulls each channel towards its neighbours' mean.
    /// assert!(rgb[0] < 1.0 && rgb[1] > 0.45 && rgb[2] > 0.0);
    /// ```
    #[must_use]
    pub fn ramp_colors<const N: usize>(&self, stops: &[(f64, [f64; N])]) -> [f64; N] {
        self.ramp_with(stops.iter().copied())
    }

    /// The filtered curves through `stops`.
    fn ramp_with<const N: usize>(&self, stops: impl Iterator<Item = (f64, [f64; N])> + Clone) -> [f64; N] {
        let ordered = stops.clone().zip(stops.clone().skip(1)).all(|(a, b)| a.0 <= b.0);
        let finite = stops.clone().all(|(x, y)| x.is_finite() && y.iter().all(|y| y.is_finite()));
        let (Some((x0, y0)), Some((xn, yn))) = (stops.clone().next(), stops.clone().last()) else {
            return [f64::NAN; N];
        };
        if !(ordered && finite) || self.mean.is_nan() || self.variance.is_nan() {
            return [f64::NAN; N];
        }
        let (m, s) = (self.mean, self.sigma());
        if s == 0.0 {
            return curve_at(stops, m);
        }
        let z = |x: f64| (x - m) / s;
        // The tails: the ends' values times their probabilities.
        let (low, high) = (normal_cdf(z(x0)), normal_cdf(-z(xn)));
        let mut sum: [f64; N] = core::array::from_fn(|c| y0[c] * low + yn[c] * high);
        // Each segment: P(a < X < b) and E[X; a < X < b] = m·P − s·(φ(z_b) − φ(z_a)), the
        // distribution at each stop taken once.
        let at = |x: f64| {
            let z = z(x);
            (normal_cdf(z), normal_pdf(z))
        };
        let mut previous: Option<(f64, [f64; N], (f64, f64))> = None;
        for (xb, yb) in stops {
            let b = at(xb);
            if let Some((xa, ya, a)) = previous
                && xb > xa
            {
                let p = b.0 - a.0;
                let first = m * p - s * (b.1 - a.1);
                for c in 0..N {
                    let slope = (yb[c] - ya[c]) / (xb - xa);
                    sum[c] += (ya[c] - slope * xa) * p + slope * first;
                }
            }
            previous = Some((xb, yb, b));
        }
        sum
    }
}

/// The piecewise-linear curves through `stops` at `x`, constant beyond the ends.
fn curve_at<const N: usize>(stops: impl Iterator<Item = (f64, [f64; N])>, x: f64) -> [f64; N] {
    let mut last: Option<(f64, [f64; N])> = None;
    for (xb, yb) in stops {
        match last {
            // At or before the first stop: its value.
            None if x <= xb => return yb,
            Some(_) if x == xb => return yb,
            Some((xa, ya)) if x <= xb && xb > xa => {
                return core::array::from_fn(|c: usize| ya[c] + (yb[c] - ya[c]) * (x - xa) / (xb - xa));
            }
            _ => {}
        }
        last = Some((xb, yb));
    }
    // Beyond the last stop (or none: NaN).
    last.map_or([f64::NAN; N], |(_, y)| y)
}

/// `√(2/π)`: `E|Z|` for a standard normal `Z`.
const FRAC_2_SQRT_2PI: f64 = 0.797_884_560_802_865_4;

/// The standard normal distribution function, from `erfc` (accurate in both tails).
fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z * core::f64::consts::FRAC_1_SQRT_2)
}

/// The standard normal density.
fn normal_pdf(z: f64) -> f64 {
    0.398_942_280_401_432_7 * libm::exp(-0.5 * z * z)
}

/// Gauss–Hermite nodes and weights for `E[f(Z)]`, `Z` standard normal, 5 points (the
/// probabilists' rule: nodes `0`, `±√(5 ± √10)`, weights summing to 1).
#[allow(clippy::excessive_precision)]
const HERMITE: [(f64, f64); 5] = [
    (-2.856_970_013_872_805_6, 0.011_257_411_327_720_689),
    (-1.355_626_179_974_265_9, 0.222_075_922_005_612_64),
    (0.0, 0.533_333_333_333_333_3),
    (1.355_626_179_974_265_9, 0.222_075_922_005_612_64),
    (2.856_970_013_872_805_6, 0.011_257_411_327_720_689),
];

impl Perlin {
    /// The mean and covariance of [`noise2`](Self::noise2)'s gradient over the box
    /// `[lo, hi]`: the mean is [`inoise2_deriv`](Self::inoise2_deriv)'s gradient (to
    /// rounding), the covariance from [`inoise2_slope_moments`](Self::inoise2_slope_moments),
    /// both exact, computed in one pass over the box's cells. NaN or ±∞ gives NaN.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (lo, hi) = ([3.0, 4.0], [5.5, 4.5]);
    /// let s = n.inoise2_slope_stats(lo, hi);
    /// let m: [[f64; 2]; 2] = n.inoise2_slope_moments(lo, hi);
    /// assert!((s.covariance[0][1] - (m[0][1] - s.mean[0] * s.mean[1])).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn inoise2_slope_stats<T: Float>(
        &self,
        lo: impl Into<[T; 2]>,
        hi: impl Into<[T; 2]>,
    ) -> SlopeStats<2> {
        let (mean, second) = self.slope_stats_any::<2>(widen(lo.into()), widen(hi.into()));
        SlopeStats::from_moments(mean, second)
    }
}

impl Perlin {
    /// The mean and variance of [`noise2`](Self::noise2) over the box `[lo, hi]`: the mean is
    /// [`inoise2`](Self::inoise2)'s (to rounding), the variance from
    /// [`inoise2_second_moment`](Self::inoise2_second_moment), both exact, in one pass.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let v = n.inoise2_value_stats([0.3, 0.2], [2.8, 1.1]);
    /// assert!((v.mean - n.inoise2::<f64>([0.3, 0.2], [2.8, 1.1])).abs() < 1e-15);
    /// assert!(v.variance > 0.0);
    /// ```
    #[must_use]
    pub fn inoise2_value_stats<T: Float>(&self, lo: impl Into<[T; 2]>, hi: impl Into<[T; 2]>) -> ValueStats {
        let (mean, second) = self.value_stats_any::<2>(widen(lo.into()), widen(hi.into()));
        ValueStats { mean, variance: second - mean * mean }
    }
}

/// Why [`FbmFilter::with_far_cells`] refused a threshold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FarCellsError(pub f64);

impl fmt::Display for FarCellsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the far threshold must be a finite number of cells above 0, got {}", self.0)
    }
}

impl core::error::Error for FarCellsError {}

/// Filtered nonlinear functions of a 2D fBm over pixel footprints: the mean and variance of
/// its values ([`values`](Self::values)), the mean and covariance of its slopes
/// ([`slopes`](Self::slopes)) and from them bump shading ([`lambert`](Self::lambert)),
/// turbulence ([`turbulence`](Self::turbulence)), transfer curves and `sin`
/// ([`ValueStats`]).
///
/// Per octave, the footprint in that octave's coordinates takes its own probes
/// ([`Perlin::footprint_probes`]) and each probe's exact statistics
/// ([`Perlin::inoise2_value_stats`], [`Perlin::inoise2_slope_stats`]), the probes combined as a
/// mixture; octaves whose footprint spans more than [`far_cells`](Self::far_cells) of their
/// cells take their field's stationary moments (its exact moments over a whole period,
/// computed once by [`FbmFilter::new`]), where a footprint's own would cost most and differ
/// least. The means are exact (but for the far octaves', taken over their bounding box, where
/// they are near zero), and so is each octave's own variance; the covariances between
/// octaves are modelled: octaves whose footprint lies within a cell vary about linearly across
/// it, so their cross terms are those of their linear parts (from each octave's mean gradient,
/// or mean Hessian for the slopes, over the footprint's bounding box, and the footprint's
/// spread), and larger octaves are taken as independent; the results are kept a variance and a
/// covariance (not below zero). Against quadrature of the fBm over pixel-sized
/// boxes, the slopes' variance is within 0.41 of its value (relative, worst case; docs/MATH.md
/// §10).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{FbmFilter, Fbm, Footprint, Perlin};
/// let fbm = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;
/// let filter = FbmFilter::new(fbm);
/// let pixel = Footprint::from_derivatives([10.0, 20.0], [0.02, 0.0], [0.005, 0.03]);
/// let s = filter.slopes(&pixel);
/// assert!(s.covariance[0][0] > 0.0);
/// let shade = filter.lambert(&pixel, 0.12, [-0.55, 0.45, 0.7]);
/// assert!((0.0..=1.0).contains(&shade));
/// // On a rectangle (one probe for every octave) the mean is the box mean.
/// let rect = Footprint::from_derivatives([10.0, 20.0], [0.02, 0.0], [0.0, 0.03]);
/// let v = filter.values(&rect);
/// assert!((v.mean - fbm.ifbm2([9.99, 19.985], [10.01, 20.015])).abs() < 1e-12 && v.variance >= 0.0);
/// assert!(filter.turbulence(&rect) >= v.abs() - 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FbmFilter {
    fbm: Fbm,
    far: f64,
    /// Each octave's field's stationary statistics, by octave index.
    stationary: [Stationary; Fbm::MAX_OCTAVES as usize],
}

/// A field's moments over a whole period.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Stationary {
    /// The mean of `∇n ∇nᵀ`.
    slopes: [[f64; 2]; 2],
    /// The mean of `n²` (the mean of `n` is 0).
    variance: f64,
    /// The mean of `|n|`.
    abs: f64,
    /// The mean of `|x|` for a normal `x` of mean 0 and the variance `variance`.
    gaussian_abs: f64,
}

impl Stationary {
    const ZERO: Self = Self { slopes: [[0.0; 2]; 2], variance: 0.0, abs: 0.0, gaussian_abs: 0.0 };

    /// The stationary moments of `n`, of period `period` on the first two axes: exact over
    /// the period for `n²` and the slopes; for `|n|`, 7 × 7-point Gauss–Legendre per cell,
    /// exact but where the zero line crosses a cell (its kink), converged to about 1e-5.
    fn of(n: &Perlin, period: [u16; 4]) -> Self {
        let whole = [f64::from(period[0]), f64::from(period[1])];
        let slopes = n.slope_moments_any::<2>([0.0; 2], whole);
        let variance = n.second_moment_any::<2>([0.0; 2], whole);
        let mut abs = 0.0;
        for cx in 0..period[0] {
            for cy in 0..period[1] {
                for (&x, &wx) in NODES.iter().zip(&WEIGHTS) {
                    for (&y, &wy) in NODES.iter().zip(&WEIGHTS) {
                        let v = n.point_any::<2, 0>([f64::from(cx) + x, f64::from(cy) + y]).0;
                        abs += wx * wy * v.abs();
                    }
                }
            }
        }
        let gaussian_abs = ValueStats { mean: 0.0, variance }.abs();
        Self { slopes, variance, abs: abs / (whole[0] * whole[1]), gaussian_abs }
    }
}

/// One octave's view of a footprint.
struct OctaveView {
    /// The octave's weight in the fBm: its amplitude.
    amplitude: f64,
    /// Its frequency: a texture-space gradient is `amplitude · frequency` times its own.
    frequency: f64,
    /// The octave's field.
    noise: Perlin,
    /// The footprint in the octave's coordinates.
    footprint: Footprint<f64, 2>,
    /// Its bounding box there.
    lo: [f64; 2],
    hi: [f64; 2],
    /// Its size there, in cells (the bounding box's longer side).
    size: f64,
}

impl FbmFilter {
    /// The footprint size beyond which an octave takes its stationary moments, in that
    /// octave's cells, unless [`with_far_cells`](Self::with_far_cells) says otherwise.
    pub const DEFAULT_FAR_CELLS: f64 = 4.0;

    /// The filter of `fbm`: its octaves' stationary moments, each over its field's whole
    /// period (computed once per distinct period: about 50 ms for a plain field of period 256,
    /// most of it the mean of `|n|`).
    #[must_use]
    pub fn new(fbm: Fbm) -> Self {
        let mut stationary = [Stationary::ZERO; Fbm::MAX_OCTAVES as usize];
        let mut last: Option<([u16; 4], Stationary)> = None;
        for (slot, octave) in stationary.iter_mut().zip(fbm.octaves()) {
            let period = octave.period();
            let m = match last {
                Some((p, m)) if p[..2] == period[..2] => m,
                _ => Stationary::of(&fbm.octave_noise(&octave), period),
            };
            last = Some((period, m));
            *slot = m;
        }
        Self { fbm, far: Self::DEFAULT_FAR_CELLS, stationary }
    }

    /// The same filter with octaves taking their stationary moments beyond `cells` of their
    /// own cells: fewer are faster, more are closer to the exact footprint statistics.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{FbmFilter, Fbm, Perlin};
    /// let filter = FbmFilter::new(Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?);
    /// assert_eq!(filter.with_far_cells(2.0)?.far_cells(), 2.0);
    /// assert!(filter.with_far_cells(0.0).is_err());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`FarCellsError`] unless `cells` is finite and above 0.
    pub fn with_far_cells(self, cells: f64) -> Result<Self, FarCellsError> {
        if cells.is_finite() && cells > 0.0 {
            Ok(Self { far: cells, ..self })
        } else {
            Err(FarCellsError(cells))
        }
    }

    /// The footprint size, in an octave's cells, beyond which the octave takes its stationary
    /// moments.
    #[must_use]
    pub const fn far_cells(&self) -> f64 {
        self.far
    }

    /// The fBm.
    #[must_use]
    pub const fn fbm(&self) -> &Fbm {
        &self.fbm
    }

    /// Each octave's view of `fp`, with its stationary moments.
    fn octaves<'a, T: Float>(
        &'a self,
        fp: &'a Footprint<T, 2>,
    ) -> impl Iterator<Item = (OctaveView, &'a Stationary)> + 'a {
        self.fbm.octaves().zip(&self.stationary).map(move |(octave, stationary)| {
            let corners = fp.corners().map(|q| octave.apply(q));
            let Probe { lo, hi, .. } = bounds(&corners);
            let footprint = Footprint::<f64, 2>::from_corners(corners);
            let view = OctaveView {
                amplitude: octave.amplitude,
                frequency: octave.frequency,
                noise: self.fbm.octave_noise(&octave),
                footprint: footprint.with_max_probes(fp.max_probes()).unwrap_or(footprint),
                lo,
                hi,
                size: (hi[0] - lo[0]).max(hi[1] - lo[1]),
            };
            (view, stationary)
        })
    }

    /// The covariance of a point uniform over `fp` in screen space, in texture coordinates:
    /// `(u uᵀ + v vᵀ) / 12` for the parallelogram of the footprint's mean edges `u` and `v`
    /// (a rectangle's `diag(w²/12, h²/12)`).
    fn spread<T: Float>(fp: &Footprint<T, 2>) -> [[f64; 2]; 2] {
        let c = fp.corners();
        let u = [0, 1].map(|e| 0.5 * ((c[1][e] - c[0][e]) + (c[2][e] - c[3][e])));
        let v = [0, 1].map(|e| 0.5 * ((c[3][e] - c[0][e]) + (c[2][e] - c[1][e])));
        [0, 1].map(|a| [0, 1].map(|b| (u[a] * u[b] + v[a] * v[b]) / 12.0))
    }

    /// The mean and variance of the fBm over the pixel footprint `fp`: the mean is the
    /// screen-space mean [`Fbm::ifbm2_footprint`] estimates, from each octave's own probes
    /// (the same where the footprint is a rectangle; octaves beyond
    /// [`far_cells`](Self::far_cells), near zero there, over their bounding box), the variance
    /// exact per octave, its cross terms modelled (see the type's documentation). NaN for a
    /// non-finite footprint.
    #[must_use]
    pub fn values<T: Float>(&self, fp: &Footprint<T, 2>) -> ValueStats {
        if !fp.is_finite() {
            return ValueStats { mean: f64::NAN, variance: f64::NAN };
        }
        let spread = Self::spread(fp);
        let (mut mean, mut variance) = (0.0, 0.0);
        let mut linear = Linear::default();
        for (o, stationary) in self.octaves(fp) {
            let a = o.amplitude;
            if o.size > self.far {
                mean += a * o.noise.box_mean::<f64, 2>(o.lo, o.hi, None);
                variance += a * a * stationary.variance;
                continue;
            }
            let (m, v) = mixture(&o);
            mean += a * m;
            variance += a * a * v;
            linear.add(&o, a, &spread);
        }
        ValueStats { mean, variance: non_negative(variance + linear.cross_terms(&spread)) }
    }

    /// Filtered turbulence, `E[Σᵢ aᵢ |nᵢ|]` over the pixel footprint `fp` (`aᵢ` the octaves'
    /// amplitudes): per octave the mean of `|n|` for a value of the octave's exact mean and
    /// variance over its footprint, normal but for its tails: the folded normal's mean scaled
    /// towards the field's own stationary `E|n|` as the variance nears the stationary one
    /// (docs/MATH.md §10). Exact for point-sized footprints (`|mean|`) and for footprints of
    /// many cells (the stationary mean), where frequency clamping would fade the octave to 0.
    /// NaN for a non-finite footprint. [`turbulence_stats`](Self::turbulence_stats) gives its
    /// variance too.
    #[must_use]
    pub fn turbulence<T: Float>(&self, fp: &Footprint<T, 2>) -> f64 {
        self.turbulence_with::<T, false>(fp).mean
    }

    /// The mean and variance of turbulence `Σᵢ aᵢ |nᵢ|` over the pixel footprint `fp`, for a
    /// colour ramp or transfer curve applied to turbulence ([`ValueStats::ramp_colors`]): the
    /// mean is [`turbulence`](Self::turbulence); the variance sums each octave's variance of
    /// `|n|`, its exact mean of `n²` less the square of its modelled `E|n|` (the stationary
    /// ones where the octave is far), and the octaves' cross terms are modelled as
    /// [`values`](Self::values) models them, each octave's linear part scaled by the mean
    /// slope of `|x|` for its normal value, `2Φ(mean/σ) − 1` (docs/MATH.md §10). A
    /// point-sized footprint has none. NaN for a non-finite footprint.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{FbmFilter, Fbm, Footprint, Perlin};
    /// let filter = FbmFilter::new(Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?);
    /// let pixel = Footprint::from_derivatives([10.0, 20.0], [0.3, 0.0], [0.1, 0.4]);
    /// let t = filter.turbulence_stats(&pixel);
    /// assert_eq!(t.mean, filter.turbulence(&pixel));
    /// assert!(t.variance > 0.0);
    /// let fire = [(0.0, [0.1, 0.0, 0.0]), (0.4, [1.0, 0.5, 0.0]), (0.8, [1.0, 1.0, 0.9])];
    /// let rgb = t.ramp_colors(&fire);
    /// assert!(rgb.iter().all(|c| (0.0..=1.0).contains(c)));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn turbulence_stats<T: Float>(&self, fp: &Footprint<T, 2>) -> ValueStats {
        self.turbulence_with::<T, true>(fp)
    }

    /// [`turbulence_stats`](Self::turbulence_stats), its variance left 0 without `VARIANCE`.
    fn turbulence_with<T: Float, const VARIANCE: bool>(&self, fp: &Footprint<T, 2>) -> ValueStats {
        if !fp.is_finite() {
            return ValueStats { mean: f64::NAN, variance: f64::NAN };
        }
        let spread = Self::spread(fp);
        let (mut mean, mut variance) = (0.0, 0.0);
        let mut linear = Linear::default();
        for (o, stationary) in self.octaves(fp) {
            let a = o.amplitude.abs();
            if o.size > self.far {
                mean += a * stationary.abs;
                variance += a * a * non_negative(stationary.variance - stationary.abs * stationary.abs);
                continue;
            }
            let (m, v) = mixture(&o);
            let stats = ValueStats { mean: m, variance: v };
            let abs = turbulent_abs(stats, stationary);
            mean += a * abs;
            if VARIANCE {
                variance += a * a * non_negative(v + m * m - abs * abs);
                // The slope of `E|m + σZ|` in `m`: `|n|`'s linear part is `n`'s times it.
                let sigma = stats.sigma();
                let slope = if sigma > 0.0 { 1.0 - 2.0 * normal_cdf(-m / sigma) } else { m.signum() };
                linear.add(&o, slope * a, &spread);
            }
        }
        ValueStats { mean, variance: non_negative(variance + linear.cross_terms(&spread)) }
    }

    /// The mean and covariance of the fBm's gradient over the pixel footprint `fp`, the
    /// probes as [`Fbm::ifbm2_footprint`] weighs them. NaN for a non-finite footprint.
    #[must_use]
    // Axis indices into the Hessian, the spread and the faces at once.
    #[allow(clippy::needless_range_loop)]
    pub fn slopes<T: Float>(&self, fp: &Footprint<T, 2>) -> SlopeStats<2> {
        if !fp.is_finite() {
            return SlopeStats::NAN;
        }
        let spread = Self::spread(fp);
        let mut out = SlopeStats::<2>::FLAT;
        // The near octaves' summed mean Hessians (in texture coordinates, scaled by their
        // weights) and their own linear parts' covariances, for the cross terms.
        let mut hessian = [[0.0; 2]; 2];
        let mut linear_own = [[0.0; 2]; 2];
        for (o, stationary) in self.octaves(fp) {
            let c = o.amplitude * o.frequency;
            if o.size > self.far {
                let (_, g) = o.noise.box_mean_deriv::<f64, 2>(o.lo, o.hi, None);
                for a in 0..2 {
                    out.mean[a] += c * g[a];
                }
                for (v, s) in out.covariance.iter_mut().flatten().zip(stationary.slopes.iter().flatten()) {
                    *v += c * c * s;
                }
                continue;
            }
            let (mut mean, mut second, mut total) = ([0.0; 2], [[0.0; 2]; 2], 0.0);
            for probe in o.noise.footprint_probes(&o.footprint).as_slice() {
                let (g, m) = o.noise.slope_stats_any::<2>(probe.lo, probe.hi);
                for a in 0..2 {
                    mean[a] += probe.weight * g[a];
                    for b in 0..2 {
                        second[a][b] += probe.weight * m[a][b];
                    }
                }
                total += probe.weight;
            }
            let octave =
                SlopeStats::from_moments(mean.map(|v| v / total), second.map(|r| r.map(|v| v / total)));
            for a in 0..2 {
                out.mean[a] += c * octave.mean[a];
                for b in 0..2 {
                    out.covariance[a][b] += c * c * octave.covariance[a][b];
                }
            }
            if o.size < 1.0 {
                // The octave's mean Hessian over its bounding box, from face means of the
                // gradient (divergence theorem), in texture coordinates.
                let mut h = [[0.0; 2]; 2];
                for b in 0..2 {
                    let (mut face_lo, mut face_hi) = ((o.lo, o.hi), (o.lo, o.hi));
                    face_lo.1[b] = o.lo[b];
                    face_hi.0[b] = o.hi[b];
                    let (_, g_lo) = o.noise.box_mean_deriv::<f64, 2>(face_lo.0, face_lo.1, None);
                    let (_, g_hi) = o.noise.box_mean_deriv::<f64, 2>(face_hi.0, face_hi.1, None);
                    let w = o.hi[b] - o.lo[b];
                    for a in 0..2 {
                        h[a][b] = (if w > 0.0 { (g_hi[a] - g_lo[a]) / w } else { 0.0 }) * c * o.frequency;
                    }
                }
                for a in 0..2 {
                    for b in 0..2 {
                        hessian[a][b] += h[a][b];
                        linear_own[a][b] += form(h[a], &spread, h[b]);
                    }
                }
            }
        }
        // The near octaves' cross-covariances as those of their linear parts: the covariance
        // of the summed linear part less the octaves' own.
        for a in 0..2 {
            for b in 0..2 {
                out.covariance[a][b] += form(hessian[a], &spread, hessian[b]) - linear_own[a][b];
            }
        }
        // A model: kept a covariance (variances not below zero, the correlation within ±1).
        let c = &mut out.covariance;
        (c[0][0], c[1][1]) = (non_negative(c[0][0]), non_negative(c[1][1]));
        let bound = libm::sqrt(c[0][0] * c[1][1]);
        // Not `clamp`, which panics on a NaN bound: NaN stays NaN.
        let off = if c[0][1] > bound {
            bound
        } else if c[0][1] < -bound {
            -bound
        } else {
            c[0][1]
        };
        (c[0][1], c[1][0]) = (off, off);
        out
    }

    /// The filtered Lambert shading of the height field `amplitude · fbm` over the pixel
    /// footprint `fp`, lit from `light`: [`SlopeStats::lambert`] of [`slopes`](Self::slopes).
    /// NaN for a non-finite footprint.
    #[must_use]
    pub fn lambert<T: Float>(&self, fp: &Footprint<T, 2>, amplitude: f64, light: [f64; 3]) -> f64 {
        self.slopes(fp).lambert(amplitude, light)
    }
}

/// The batch forms: one result per footprint, `f32` or `f64` footprints (the results in
/// the footprints' type where they are one number). Each checks `out` before it writes
/// anything; a non-finite footprint gives NaN in its own result only.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{FbmFilter, Fbm, Footprint, Perlin, LengthError};
/// let filter = FbmFilter::new(Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?);
/// let pixels: Vec<Footprint<f32, 2>> = (0..4)
///     .map(|i| Footprint::from_derivatives([i as f32, 2.0], [0.05, 0.0], [0.0, 0.05]))
///     .collect();
/// let mut shade = [0.0f32; 4];
/// filter.lambert_batch(&pixels, 0.12, [-0.55, 0.45, 0.7], &mut shade)?;
/// assert_eq!(shade[2], filter.lambert(&pixels[2], 0.12, [-0.55, 0.45, 0.7]) as f32);
/// let mut short = [0.0f32; 3];
/// assert_eq!(
///     filter.turbulence_batch(&pixels, &mut short),
///     Err(LengthError { argument: "out", expected: 4, found: 3 })
/// );
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
impl FbmFilter {
    /// [`values`](Self::values) of each footprint.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{FbmFilter, Fbm, Footprint, Perlin};
    /// let filter = FbmFilter::new(Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?);
    /// let pixels = [Footprint::from_derivatives([1.0, 2.0], [0.1, 0.0], [0.0, 0.1]); 2];
    /// let mut out = [inoise::ValueStats { mean: 0.0, variance: 0.0 }; 2];
    /// filter.values_batch(&pixels, &mut out)?;
    /// assert_eq!(out[1], filter.values(&pixels[1]));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthError`] unless `out` has one element per footprint.
    pub fn values_batch<T: Float>(
        &self,
        fps: &[Footprint<T, 2>],
        out: &mut [ValueStats],
    ) -> Result<(), LengthError> {
        each(fps, out, |fp| self.values(fp))
    }

    /// [`turbulence`](Self::turbulence) of each footprint, rounded to `T`.
    ///
    /// # Errors
    /// [`LengthError`] unless `out` has one element per footprint.
    pub fn turbulence_batch<T: Float>(
        &self,
        fps: &[Footprint<T, 2>],
        out: &mut [T],
    ) -> Result<(), LengthError> {
        each(fps, out, |fp| T::from_f64(self.turbulence(fp)))
    }

    /// [`turbulence_stats`](Self::turbulence_stats) of each footprint.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{FbmFilter, Fbm, Footprint, Perlin};
    /// let filter = FbmFilter::new(Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?);
    /// let pixels = [Footprint::from_derivatives([1.0, 2.0], [0.1, 0.0], [0.0, 0.1]); 2];
    /// let mut out = [inoise::ValueStats { mean: 0.0, variance: 0.0 }; 2];
    /// filter.turbulence_stats_batch(&pixels, &mut out)?;
    /// assert_eq!(out[1], filter.turbulence_stats(&pixels[1]));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthError`] unless `out` has one element per footprint.
    pub fn turbulence_stats_batch<T: Float>(
        &self,
        fps: &[Footprint<T, 2>],
        out: &mut [ValueStats],
    ) -> Result<(), LengthError> {
        each(fps, out, |fp| self.turbulence_stats(fp))
    }

    /// [`slopes`](Self::slopes) of each footprint.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{FbmFilter, Fbm, Footprint, Perlin};
    /// let filter = FbmFilter::new(Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?);
    /// let pixels = [Footprint::from_derivatives([1.0, 2.0], [0.1, 0.0], [0.0, 0.1]); 2];
    /// let mut out = [inoise::SlopeStats::<2>::FLAT; 2];
    /// filter.slopes_batch(&pixels, &mut out)?;
    /// assert_eq!(out[1], filter.slopes(&pixels[1]));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthError`] unless `out` has one element per footprint.
    pub fn slopes_batch<T: Float>(
        &self,
        fps: &[Footprint<T, 2>],
        out: &mut [SlopeStats<2>],
    ) -> Result<(), LengthError> {
        each(fps, out, |fp| self.slopes(fp))
    }

    /// [`lambert`](Self::lambert) of each footprint, rounded to `T`.
    ///
    /// # Errors
    /// [`LengthError`] unless `out` has one element per footprint.
    pub fn lambert_batch<T: Float>(
        &self,
        fps: &[Footprint<T, 2>],
        amplitude: f64,
        light: [f64; 3],
        out: &mut [T],
    ) -> Result<(), LengthError> {
        each(fps, out, |fp| T::from_f64(self.lambert(fp, amplitude, light)))
    }
}

/// `f` of each footprint into `out`, once its length is checked.
fn each<T: Float, O>(
    fps: &[Footprint<T, 2>],
    out: &mut [O],
    f: impl Fn(&Footprint<T, 2>) -> O,
) -> Result<(), LengthError> {
    LengthError::check("out", fps.len(), out.len())?;
    for (o, fp) in out.iter_mut().zip(fps) {
        *o = f(fp);
    }
    Ok(())
}

/// The mean and variance of an octave over its footprint: each probe's exact mean and mean
/// of `n²`, combined as a mixture.
fn mixture(o: &OctaveView) -> (f64, f64) {
    let (mut mean, mut second, mut total) = (0.0, 0.0, 0.0);
    for probe in o.noise.footprint_probes(&o.footprint).as_slice() {
        let (m, s) = o.noise.value_stats_any::<2>(probe.lo, probe.hi);
        mean += probe.weight * m;
        second += probe.weight * s;
        total += probe.weight;
    }
    let mean = mean / total;
    (mean, second / total - mean * mean)
}

/// The near octaves' summed linear parts over a footprint, and the sum of their own
/// covariances, for the cross terms between octaves (see [`FbmFilter`]).
#[derive(Default)]
struct Linear {
    sum: [f64; 2],
    own: f64,
}

impl Linear {
    /// Adds octave `o`'s linear part times `weight` (its amplitude, or what multiplies the
    /// octave in the sum), if its footprint lies within a cell: the gradient of its mean over
    /// its bounding box, in texture units.
    fn add(&mut self, o: &OctaveView, weight: f64, spread: &[[f64; 2]; 2]) {
        if o.size < 1.0 {
            let (_, g) = o.noise.box_mean_deriv::<f64, 2>(o.lo, o.hi, None);
            let g = g.map(|g| g * weight * o.frequency);
            for (s, g) in self.sum.iter_mut().zip(g) {
                *s += g;
            }
            self.own += form(g, spread, g);
        }
    }

    /// The cross terms: the covariance of the summed linear part less the octaves' own.
    fn cross_terms(&self, spread: &[[f64; 2]; 2]) -> f64 {
        form(self.sum, spread, self.sum) - self.own
    }
}

/// `gᵀ S h`.
fn form(g: [f64; 2], s: &[[f64; 2]; 2], h: [f64; 2]) -> f64 {
    g[0] * (s[0][0] * h[0] + s[0][1] * h[1]) + g[1] * (s[1][0] * h[0] + s[1][1] * h[1])
}

/// `v`, or 0 where rounding (or a model) made it negative; NaN stays NaN.
fn non_negative(v: f64) -> f64 {
    if v < 0.0 { 0.0 } else { v }
}

/// `E|n|` of an octave whose value over the footprint has these statistics: the folded
/// normal's mean, times `1 + (κ − 1)·min(1, variance / stationary variance)` with `κ` the
/// field's stationary `E|n|` over the folded normal's of the stationary variance, so that
/// no spread gives `|mean|` and the stationary spread the field's own `E|n|`.
fn turbulent_abs(v: ValueStats, stationary: &Stationary) -> f64 {
    let gaussian = stationary.gaussian_abs;
    if gaussian.is_nan() || gaussian <= 0.0 {
        return v.abs();
    }
    let kappa = stationary.abs / gaussian;
    let share = (v.variance / stationary.variance).clamp(0.0, 1.0);
    v.abs() * (1.0 + (kappa - 1.0) * share)
}
