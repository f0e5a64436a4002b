//! Slope statistics of a height field over a box or a pixel's footprint, and the filtered
//! shading they give (docs/MATH.md §10): the mean and covariance of the noise's or an fBm's
//! gradient, from the exact box means and second moments of the slopes.

use core::fmt;

use crate::fbm::Fbm;
use crate::float::{Float, widen};
use crate::footprint::Footprint;
use crate::perlin::Perlin;

/// The mean and covariance of a slope field (a height field's gradient) over a box or a
/// pixel's footprint: what filtered bump shading needs (LEAN mapping's first and second
/// moments), from [`Perlin::inoise2_slope_stats`] or [`BumpFilter::slopes`].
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
        if self.mean.iter().chain(cov.iter().flatten()).any(|v| v.is_nan()) { f64::NAN } else { sum }
    }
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

/// Why [`BumpFilter::with_far_cells`] refused a threshold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FarCellsError(pub f64);

impl fmt::Display for FarCellsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the far threshold must be a finite number of cells above 0, got {}", self.0)
    }
}

impl core::error::Error for FarCellsError {}

/// The slopes of a 2D fBm height field over pixel footprints, and the filtered bump shading
/// they give: per octave, the footprint in that octave's coordinates and its own probes
/// ([`Perlin::footprint_probes`]), each probe's exact slope mean and moments
/// ([`Perlin::inoise2_slope_stats`]), the probes combined as a mixture; octaves whose
/// footprint spans more than [`far_cells`](Self::far_cells) cells take their field's
/// stationary slope moments (its exact moments over a whole period, computed once by
/// [`BumpFilter::new`]), where a footprint's own would cost most and differ least. The mean
/// is exact, and so is each octave's own covariance; the covariances between octaves are
/// modelled: octaves whose footprint lies within a cell vary about linearly across it, so
/// their cross terms are those of their linear parts (from each octave's mean Hessian over
/// the footprint's bounding box, and the box's spread), and larger octaves are taken as
/// independent. Against quadrature of the fBm's gradient the variance is within 0.41 of its
/// value (relative, worst over pixel-sized boxes; docs/MATH.md §10).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{BumpFilter, Fbm, Footprint, Perlin};
/// let fbm = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;
/// let filter = BumpFilter::new(fbm);
/// let pixel = Footprint::from_derivatives([10.0, 20.0], [0.02, 0.0], [0.005, 0.03]);
/// let s = filter.slopes(&pixel);
/// assert!(s.covariance[0][0] > 0.0);
/// let shade = filter.lambert(&pixel, 0.12, [-0.55, 0.45, 0.7]);
/// assert!((0.0..=1.0).contains(&shade));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BumpFilter {
    fbm: Fbm,
    far: f64,
    /// Each octave's stationary mean of `∇n ∇nᵀ`, by octave index.
    stationary: [[[f64; 2]; 2]; Fbm::MAX_OCTAVES as usize],
}

impl BumpFilter {
    /// The footprint size beyond which an octave takes its stationary moments, in that
    /// octave's cells, unless [`with_far_cells`](Self::with_far_cells) says otherwise.
    pub const DEFAULT_FAR_CELLS: f64 = 4.0;

    /// The filter of `fbm`: its octaves' stationary slope moments, each over its field's whole
    /// period (the exact moments over `[0, P₀] × [0, P₁]`; about 6 ms for a plain field of
    /// period 256, computed once per distinct period).
    #[must_use]
    pub fn new(fbm: Fbm) -> Self {
        let mut stationary = [[[0.0; 2]; 2]; Fbm::MAX_OCTAVES as usize];
        let mut last: Option<([u16; 4], [[f64; 2]; 2])> = None;
        for (slot, octave) in stationary.iter_mut().zip(fbm.octaves()) {
            let period = octave.period();
            let m = match last {
                Some((p, m)) if p[..2] == period[..2] => m,
                _ => {
                    let n = fbm.octave_noise(&octave);
                    let whole = [f64::from(period[0]), f64::from(period[1])];
                    n.slope_moments_any::<2>([0.0; 2], whole)
                }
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
    /// use inoise::{BumpFilter, Fbm, Perlin};
    /// let filter = BumpFilter::new(Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?);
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

    /// The mean and covariance of the fBm's gradient over the pixel footprint `fp`, the
    /// probes as [`Fbm::ifbm2_footprint`] weighs them. NaN for a non-finite footprint.
    #[must_use]
    pub fn slopes<T: Float>(&self, fp: &Footprint<T, 2>) -> SlopeStats<2> {
        if !fp.is_finite() {
            return SlopeStats::NAN;
        }
        let mut out = SlopeStats::<2>::FLAT;
        // The sum of the near octaves' mean Hessians (in texture coordinates, scaled by their
        // weights) and of their own linear parts' covariances, for the cross terms.
        let mut hessian = [[0.0; 2]; 2];
        let mut linear_own = [[0.0; 2]; 2];
        let spread = {
            let c = fp.corners();
            let (mut lo, mut hi) = (c[0], c[0]);
            for q in &c {
                for e in 0..2 {
                    lo[e] = lo[e].min(q[e]);
                    hi[e] = hi[e].max(q[e]);
                }
            }
            [(hi[0] - lo[0]) * (hi[0] - lo[0]) / 12.0, (hi[1] - lo[1]) * (hi[1] - lo[1]) / 12.0]
        };
        for (octave, stationary) in self.fbm.octaves().zip(&self.stationary) {
            let c = octave.amplitude * octave.frequency;
            let corners = fp.corners().map(|q| octave.apply(q));
            let (mut lo, mut hi) = (corners[0], corners[0]);
            for q in &corners {
                for e in 0..2 {
                    lo[e] = lo[e].min(q[e]);
                    hi[e] = hi[e].max(q[e]);
                }
            }
            let size = (hi[0] - lo[0]).max(hi[1] - lo[1]);
            if size > self.far {
                for (o, s) in out.covariance.iter_mut().flatten().zip(stationary.iter().flatten()) {
                    *o += c * c * s;
                }
                continue;
            }
            let n = self.fbm.octave_noise(&octave);
            let scaled = Footprint::<f64, 2>::from_corners(corners);
            let scaled = scaled.with_max_probes(fp.max_probes()).unwrap_or(scaled);
            let (mut mean, mut second, mut total) = ([0.0; 2], [[0.0; 2]; 2], 0.0);
            for probe in n.footprint_probes(&scaled).as_slice() {
                let (g, m) = n.slope_stats_any::<2>(probe.lo, probe.hi);
                for a in 0..2 {
                    mean[a] += probe.weight * g[a];
                    for b in 0..2 {
                        second[a][b] += probe.weight * m[a][b];
                    }
                }
                total += probe.weight;
            }
            let octave_stats =
                SlopeStats::from_moments(mean.map(|v| v / total), second.map(|r| r.map(|v| v / total)));
            for a in 0..2 {
                out.mean[a] += c * octave_stats.mean[a];
                for b in 0..2 {
                    out.covariance[a][b] += c * c * octave_stats.covariance[a][b];
                }
            }
            if size < 1.0 {
                // The octave's mean Hessian over its bounding box, from face means of the
                // gradient (divergence theorem), in texture coordinates.
                let mut h = [[0.0; 2]; 2];
                for b in 0..2 {
                    let (mut flo, mut fhi) = ((lo, hi), (lo, hi));
                    flo.1[b] = lo[b];
                    fhi.0[b] = hi[b];
                    let (_, g_lo) = n.box_mean_deriv::<f64, 2>(flo.0, flo.1, None);
                    let (_, g_hi) = n.box_mean_deriv::<f64, 2>(fhi.0, fhi.1, None);
                    let w = hi[b] - lo[b];
                    for a in 0..2 {
                        h[a][b] = if w > 0.0 { (g_hi[a] - g_lo[a]) / w } else { 0.0 } * c * octave.frequency;
                    }
                }
                for a in 0..2 {
                    for b in 0..2 {
                        hessian[a][b] += h[a][b];
                        for k in 0..2 {
                            linear_own[a][b] += h[a][k] * spread[k] * h[b][k];
                        }
                    }
                }
            }
        }
        // The near octaves' cross-covariances as those of their linear parts: the covariance
        // of the summed linear part less the octaves' own.
        for a in 0..2 {
            for b in 0..2 {
                let mut joint = 0.0;
                for k in 0..2 {
                    joint += hessian[a][k] * spread[k] * hessian[b][k];
                }
                out.covariance[a][b] += joint - linear_own[a][b];
            }
        }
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
