//! Pixel footprints: the mean of the noise over what a pixel sees, from the texture-space
//! points a renderer traces through the pixel's corners (or its derivatives), as a weighted
//! sum of box means ("probes"). docs/FOOTPRINTS.md gives the method and its measured error.

use core::fmt;
use core::marker::PhantomData;

use crate::float::{Float, widen};
use crate::{Fbm, Perlin};

/// Why [`Footprint::with_max_probes`] refused a setting.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Footprint, FootprintError};
/// let fp = Footprint::from_corners([[0.0f64, 0.0]; 4]);
/// let err = fp.with_max_probes(65).unwrap_err();
/// assert_eq!(err, FootprintError::MaxProbes(65));
/// assert_eq!(err.to_string(), "a footprint takes 1 to 64 probes, not 65");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FootprintError {
    /// The number of probes is 0 or above [`Footprint::MAX_PROBES`].
    MaxProbes(usize),
}

impl fmt::Display for FootprintError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::MaxProbes(n) => {
                write!(f, "a footprint takes 1 to {} probes, not {n}", Footprint::<f64, 2>::MAX_PROBES)
            }
        }
    }
}

impl core::error::Error for FootprintError {}

/// A pixel's footprint in texture space (`D` = 2 or 3): the quadrilateral the pixel sees,
/// given by the texture-space points seen through its four corners.
///
/// What [`Perlin::inoise2_footprint`] and the others estimate is the mean of the noise over
/// the pixel in **screen space**, `∫∫ n(Q(s, t)) ds dt` over `s, t ∈ [0, 1]`, where `Q` is the
/// bilinear map of the corners: `Q(0, 0)`, `Q(1, 0)`, `Q(1, 1)`, `Q(0, 1)` are the corners in
/// the order given. From derivatives, `Q` is affine (a parallelogram). Under perspective the
/// far part of a pixel covers more texture than the near part, and the screen-space mean
/// weighs both parts as the pixel does, not by their texture area.
///
/// The mean is a weighted sum of exact box means, the probes ([`Perlin::footprint_probes`]):
/// an axis-aligned rectangle is one probe, the box itself, so its mean is
/// [`Perlin::inoise2`]'s bits; other footprints are cut into slabs across one axis, each
/// slab's box having the slab's area, as many as the footprint's shear and size call for, at
/// most [`Footprint::max_probes`] (default [`Footprint::DEFAULT_MAX_PROBES`]).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Footprint, Perlin};
/// let n = Perlin::improved();
/// // A rectangle: one probe, the box mean itself.
/// let rect = Footprint::from_corners([[0.1, 0.2], [0.9, 0.2], [0.9, 0.7], [0.1, 0.7]]);
/// assert_eq!(n.inoise2_footprint(&rect), n.inoise2([0.1, 0.2], [0.9, 0.7]));
/// // A pixel seen at an angle: a parallelogram from the screen-space derivatives.
/// let fp = Footprint::from_derivatives([10.0f64, 20.0], [0.6, 0.3], [-0.1, 0.4]);
/// let m = n.inoise2_footprint(&fp);
/// assert!(m.abs() <= inoise::BOUND_2D);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Footprint<T, const D: usize> {
    corners: [[f64; D]; 4],
    max_probes: usize,
    output: PhantomData<T>,
}

impl<T: Float, const D: usize> Footprint<T, D> {
    /// The most probes a footprint can be given.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Footprint;
    /// let fp = Footprint::from_corners([[0.0f64, 0.0]; 4]);
    /// assert!(fp.with_max_probes(Footprint::<f64, 2>::MAX_PROBES).is_ok());
    /// ```
    pub const MAX_PROBES: usize = 64;
    /// The probes a footprint may use unless [`Footprint::with_max_probes`] says otherwise.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Footprint;
    /// let fp = Footprint::from_derivatives([0.0f64; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(fp.max_probes(), Footprint::<f64, 3>::DEFAULT_MAX_PROBES);
    /// ```
    pub const DEFAULT_MAX_PROBES: usize = 16;

    /// The footprint seen through a pixel's four corners, in the order `(x0, y0)`, `(x1, y0)`,
    /// `(x1, y1)`, `(x0, y1)` of the pixel (either orientation).
    ///
    /// Any corners are accepted: non-finite ones make the mean NaN; a footprint of zero area
    /// (all corners on a line) is one box of its centroid and spread, and four equal corners
    /// give the point value.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Footprint;
    /// let fp = Footprint::from_corners([[0.0f32, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    /// assert_eq!(fp.corners()[2], [1.0, 1.0]);
    /// ```
    #[must_use]
    pub fn from_corners(corners: [[T; D]; 4]) -> Self {
        Self { corners: corners.map(widen), max_probes: Self::DEFAULT_MAX_PROBES, output: PhantomData }
    }

    /// The parallelogram `center ± dpdx/2 ± dpdy/2`: a pixel's footprint from its center's
    /// texture coordinates and their screen-space derivatives (GLSL's `textureGrad`, OSL's
    /// `Dx`/`Dy`). Computed in `f64`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Footprint;
    /// let fp = Footprint::from_derivatives([1.0f64, 2.0], [0.5, 0.0], [0.0, 0.25]);
    /// assert_eq!(fp.corners(), [[0.75, 1.875], [1.25, 1.875], [1.25, 2.125], [0.75, 2.125]]);
    /// ```
    #[must_use]
    pub fn from_derivatives(center: [T; D], dpdx: [T; D], dpdy: [T; D]) -> Self {
        let (c, dx, dy) = (widen(center), widen(dpdx), widen(dpdy));
        let corner = |sx: f64, sy: f64| -> [f64; D] {
            let mut p = c;
            for ((p, &x), &y) in p.iter_mut().zip(&dx).zip(&dy) {
                *p += sx * 0.5 * x + sy * 0.5 * y;
            }
            p
        };
        Self {
            corners: [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)],
            max_probes: Self::DEFAULT_MAX_PROBES,
            output: PhantomData,
        }
    }

    /// The same footprint with at most `max_probes` box means: fewer are faster, more are
    /// closer to the exact mean over a sheared or rotated footprint (docs/FOOTPRINTS.md has
    /// the error per setting). One probe is a single box of the footprint's centroid and
    /// spread.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, FootprintError};
    /// let fp = Footprint::from_corners([[0.0f64, 0.0], [1.0, 0.5], [0.5, 1.5], [-0.5, 1.0]]);
    /// assert_eq!(fp.with_max_probes(4)?.max_probes(), 4);
    /// assert_eq!(fp.with_max_probes(0), Err(FootprintError::MaxProbes(0)));
    /// # Ok::<(), FootprintError>(())
    /// ```
    ///
    /// # Errors
    /// [`FootprintError::MaxProbes`] for 0 or more than [`Footprint::MAX_PROBES`].
    pub fn with_max_probes(self, max_probes: usize) -> Result<Self, FootprintError> {
        if max_probes == 0 || max_probes > Self::MAX_PROBES {
            return Err(FootprintError::MaxProbes(max_probes));
        }
        Ok(Self { max_probes, ..self })
    }

    /// The most box means this footprint's mean may take.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Footprint;
    /// let fp = Footprint::from_corners([[0.0f64, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    /// assert_eq!(fp.max_probes(), Footprint::<f64, 2>::DEFAULT_MAX_PROBES);
    /// ```
    #[must_use]
    pub const fn max_probes(&self) -> usize {
        self.max_probes
    }

    /// The corners, widened to `f64`, in the order given.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Footprint;
    /// let fp = Footprint::from_corners([[0.5f32, 0.25], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    /// assert_eq!(fp.corners()[0], [0.5, 0.25]);
    /// ```
    #[must_use]
    pub const fn corners(&self) -> [[f64; D]; 4] {
        self.corners
    }

    /// Whether every corner is finite (otherwise the footprint's means are NaN).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Footprint;
    /// assert!(Footprint::from_corners([[0.0f64, 1.0]; 4]).is_finite());
    /// assert!(!Footprint::from_corners([[0.0f64, f64::NAN]; 4]).is_finite());
    /// ```
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.corners.iter().flatten().all(|v| v.is_finite())
    }
}

/// One box of a footprint's mean: the mean is `Σ weight · inoise(lo, hi)` over its probes.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Footprint, Perlin};
/// let rect = Footprint::from_corners([[0.0f64, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]);
/// let probes = Perlin::improved().footprint_probes(&rect);
/// let p = probes.as_slice()[0];
/// assert_eq!((p.lo, p.hi, p.weight), ([0.0, 0.0], [2.0, 1.0], 1.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probe<const D: usize> {
    /// One corner of the box.
    pub lo: [f64; D],
    /// The opposite corner.
    pub hi: [f64; D],
    /// The box's share of the footprint, in `(0, 1]`; the shares sum to 1 (to rounding).
    pub weight: f64,
}

/// The probes of one footprint, at most [`Footprint::MAX_PROBES`], in the order their
/// weighted means are summed ([`Perlin::footprint_probes`], [`Fbm::footprint_probes`]).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Footprint, Perlin};
/// let fp = Footprint::from_derivatives([0.0f64; 2], [3.0, 3.0], [-0.3, 0.3]).with_max_probes(8)?;
/// assert!(Perlin::improved().footprint_probes(&fp).len() <= 8);
/// # Ok::<(), inoise::FootprintError>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Probes<const D: usize> {
    len: usize,
    probes: [Probe<D>; 64],
}

impl<const D: usize> Probes<D> {
    const EMPTY: Probe<D> = Probe { lo: [0.0; D], hi: [0.0; D], weight: 0.0 };

    fn new() -> Self {
        Self { len: 0, probes: [Self::EMPTY; 64] }
    }

    /// Appends a probe; past the capacity it is dropped (the callers stay within their budget,
    /// itself at most the capacity).
    fn push(&mut self, probe: Probe<D>) {
        if let Some(slot) = self.probes.get_mut(self.len) {
            *slot = probe;
            self.len += 1;
        }
    }

    /// The probes, in order.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let n = Perlin::improved();
    /// let fp = Footprint::from_derivatives([3.0f64, 4.0], [1.0, 1.0], [-0.3, 0.3]);
    /// let probes = n.footprint_probes(&fp);
    /// let total: f64 = probes.as_slice().iter().map(|p| p.weight).sum();
    /// assert!((total - 1.0).abs() < 1e-12 && probes.len() <= fp.max_probes());
    /// ```
    #[must_use]
    pub fn as_slice(&self) -> &[Probe<D>] {
        self.probes.get(..self.len).unwrap_or(&[])
    }

    /// How many probes there are (at least 1 for a footprint's).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let rect = Footprint::from_corners([[0.0f64, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]);
    /// assert_eq!(Perlin::improved().footprint_probes(&rect).len(), 1);
    /// ```
    #[must_use]
    pub const fn len(&self) -> usize {
        self.len
    }

    /// Whether there are none (never, for a footprint's probes).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let fp = Footprint::from_derivatives([0.0f64; 2], [1.0, 1.0], [-1.0, 1.0]);
    /// assert!(!Perlin::improved().footprint_probes(&fp).is_empty());
    /// ```
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// `Σ weight · mean(lo, hi) / Σ weight`, in probe order: one probe of weight 1 gives its
    /// mean's bits. The footprint means are this over their probes.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let n = Perlin::improved();
    /// let fp = Footprint::from_derivatives([5.0f64, 6.0], [0.8, 0.3], [-0.2, 0.5]);
    /// let m = n.footprint_probes(&fp).combine(|p| n.inoise2(p.lo, p.hi));
    /// assert_eq!(m, n.inoise2_footprint(&fp));
    /// ```
    #[must_use]
    pub fn combine(&self, mut mean: impl FnMut(&Probe<D>) -> f64) -> f64 {
        // From −0, so that one probe of weight 1 keeps a mean of −0.
        let (mut sum, mut total) = (-0.0, 0.0);
        for p in self.as_slice() {
            sum += p.weight * mean(p);
            total += p.weight;
        }
        if total == 1.0 { sum } else { sum / total }
    }
}

impl<const D: usize> Probes<D> {
    /// [`Probes::combine`] of values and their gradients: both weighted alike, in probe order.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let n = Perlin::improved();
    /// let fp = Footprint::from_derivatives([1.0f64, 2.0], [0.5, 0.5], [-0.2, 0.4]);
    /// let (v, g) = n.footprint_probes(&fp).combine_deriv(|p| n.inoise2_deriv(p.lo, p.hi));
    /// assert_eq!((v, g), n.inoise2_footprint_deriv(&fp));
    /// ```
    #[must_use]
    pub fn combine_deriv(&self, mut mean: impl FnMut(&Probe<D>) -> (f64, [f64; D])) -> (f64, [f64; D]) {
        let (mut sum, mut total, mut grad) = (-0.0, 0.0, [-0.0; D]);
        for p in self.as_slice() {
            let (v, g) = mean(p);
            sum += p.weight * v;
            for (s, ge) in grad.iter_mut().zip(g) {
                *s += p.weight * ge;
            }
            total += p.weight;
        }
        if total == 1.0 { (sum, grad) } else { (sum / total, grad.map(|g| g / total)) }
    }
}

/// The relative change of the footprint's Jacobian across one density piece above which the
/// piece is split, for a footprint of a cell or more (the screen-space weight of a bilinear
/// footprint varies across it, and the pieces are taken as parallelograms); smaller
/// footprints, where the shape matters less, allow more in proportion.
const DENSITY_CHANGE: f64 = 0.15;

/// Footprints this wide (in cells) are one box, their bounds: every product the probes take
/// of two extents stays finite below it.
const HUGE: f64 = 1e150;

/// The slab count's target, times the budget: the share of a piece's area its slabs' boxes
/// may misplace ("slivers", see [`slab_count`]), `SLIVERS / max_probes`.
const SLIVERS: f64 = 0.6;

/// The relative margin by which one choice must beat another to win over the first one:
/// symmetric footprints make exact ties (two stretches of a parallelogram of one length; both
/// slab axes misplacing `width_a · width_o / (4 · area · n)` once every edge spans a slab), and
/// without a margin rounding decides them, differently in `f64` and in the shaders' `f32`.
const TIE: f64 = 1.0 + 1.0 / 65_536.0;

/// Added to a stretch's share of the slabs before rounding it down: a share that is a whole
/// number in exact arithmetic (symmetric footprints) stays one under rounding, in `f64` and
/// in `f32` alike.
const SHARE_SLACK: f64 = 1.0 / 1024.0;

/// The shortest stretch between a parallelogram's vertices that gets slabs, as a share of its
/// width (see [`slabs`]).
const STRETCH_MIN: f64 = 1.0 / 1024.0;

/// `a × b` in the plane of axes `(i, j)`.
fn cross<const D: usize>(a: &[f64; D], b: &[f64; D], (i, j): (usize, usize)) -> f64 {
    at(a, i) * at(b, j) - at(a, j) * at(b, i)
}

/// `v[i]`, or 0 past the end (never, for the axes below `D` this module uses).
fn at<const D: usize>(v: &[f64; D], i: usize) -> f64 {
    v.get(i).copied().unwrap_or(0.0)
}

fn map<const D: usize>(f: impl Fn(usize) -> f64) -> [f64; D] {
    let mut out = [0.0; D];
    for (e, o) in out.iter_mut().enumerate() {
        *o = f(e);
    }
    out
}

/// A piece of a footprint as a bilinear patch `center + s·b + t·c + s·t·d`, `s, t ∈ [−½, ½]`.
#[derive(Clone, Copy)]
struct Patch<const D: usize> {
    center: [f64; D],
    b: [f64; D],
    c: [f64; D],
    d: [f64; D],
}

impl<const D: usize> Patch<D> {
    fn of(q: &[[f64; D]; 4]) -> Self {
        let [q0, q1, q2, q3] = q;
        Self {
            center: map(|e| 0.25 * ((at(q0, e) + at(q1, e)) + (at(q2, e) + at(q3, e)))),
            b: map(|e| 0.5 * ((at(q1, e) + at(q2, e)) - (at(q0, e) + at(q3, e)))),
            c: map(|e| 0.5 * ((at(q3, e) + at(q2, e)) - (at(q0, e) + at(q1, e)))),
            d: map(|e| (at(q2, e) - at(q1, e)) - (at(q3, e) - at(q0, e))),
        }
    }

    /// `Q(s, t)` for `s, t ∈ [0, 1]`.
    fn at(&self, s: f64, t: f64) -> [f64; D] {
        let (s, t) = (s - 0.5, t - 0.5);
        map(|e| at(&self.center, e) + s * at(&self.b, e) + t * at(&self.c, e) + s * t * at(&self.d, e))
    }

    /// The plane the patch is cut in: the two axes its area projects onto most (for `D = 2`,
    /// both), and the third axis if any.
    fn plane(&self) -> ((usize, usize), Option<usize>) {
        if D < 3 {
            return ((0, 1), None);
        }
        let n = [
            cross(&self.b, &self.c, (1, 2)),
            cross(&self.b, &self.c, (2, 0)),
            cross(&self.b, &self.c, (0, 1)),
        ];
        let [x, y, z] = n.map(f64::abs);
        if x >= y && x >= z {
            ((1, 2), Some(0))
        } else if y >= z {
            ((2, 0), Some(1))
        } else {
            ((0, 1), Some(2))
        }
    }

    /// Its extent: the largest of `|b_e| + |c_e|` over the axes.
    fn size(&self) -> f64 {
        (0..D).map(|e| at(&self.b, e).abs() + at(&self.c, e).abs()).fold(0.0, f64::max)
    }
}

/// Whether the corners are an axis-aligned box (each axis constant or varying along one side
/// pair only, at most one axis along each), whose screen-space mean is its box mean.
fn is_box<const D: usize>(q: &[[f64; D]; 4]) -> bool {
    let [q0, q1, q2, q3] = q;
    let (mut along_s, mut along_t) = (0, 0);
    for e in 0..D {
        let (a, b, c, d) = (at(q0, e), at(q1, e), at(q2, e), at(q3, e));
        if a == b && b == c && c == d {
            continue;
        }
        if a == d && b == c {
            along_s += 1;
        } else if a == b && c == d {
            along_t += 1;
        } else {
            return false;
        }
    }
    along_s <= 1 && along_t <= 1
}

/// How many slabs across which axis of the plane `(i, j)` a parallelogram with edges `b`, `c`
/// needs so that the boxes misplace at most `target` of its area: each edge not along the
/// cuts contributes slivers of `|e_a|·|e_o| / (4·area·n_e)` over its `n_e` slabs (the boxes
/// take each slab's mid-line height, so a slanted edge leaves a triangle in and one out).
/// The fewest slabs up to `budget`, on either axis.
fn slab_count<const D: usize>(
    b: &[f64; D],
    c: &[f64; D],
    plane: (usize, usize),
    target: f64,
    budget: usize,
) -> (usize, usize) {
    let area = cross(b, c, plane).abs();
    let (i, j) = plane;
    // Zero or NaN: no slabs to cut.
    if area.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
        return (1, i);
    }
    let slivers = |n: usize, a: usize, o: usize| -> f64 {
        let width = at(b, a).abs() + at(c, a).abs();
        [b, c]
            .iter()
            .map(|e| {
                #[allow(clippy::cast_precision_loss)]
                let slabs = (n as f64 * at(e, a).abs() / width).max(1.0);
                at(e, a).abs() * at(e, o).abs() / (4.0 * area * slabs)
            })
            .sum()
    };
    // One box, or a staircase of at least one slab per stretch between vertices (3).
    let most = if budget >= 3 { budget } else { 1 };
    for n in core::iter::once(1).chain(3..=most) {
        if slivers(n, i, j) <= target {
            return (n, i);
        }
        if slivers(n, j, i) <= target {
            return (n, j);
        }
    }
    (most, if slivers(most, i, j) <= slivers(most, j, i) * TIE { i } else { j })
}

/// The parallelogram `center + s·b + t·c` (`s, t ∈ [−½, ½]`) of a density piece of weight
/// `share`, as `n` slabs across axis `a` of its plane (`n = 1`: one box of its centroid and
/// spread), into `out`. Any axis outside the plane is constant over the piece.
fn slabs<const D: usize>(
    piece: &Patch<D>,
    plane: (usize, usize),
    n: usize,
    a: usize,
    share: f64,
    out: &mut Probes<D>,
) {
    let (b, c) = (&piece.b, &piece.c);
    if n <= 1 {
        // The box with the piece's mean and variance on every axis.
        let spread: [f64; D] = map(|e| {
            libm::sqrt(at(b, e) * at(b, e) + at(c, e) * at(c, e) + at(&piece.d, e) * at(&piece.d, e) / 12.0)
        });
        let lo = map(|e| at(&piece.center, e) - 0.5 * at(&spread, e));
        let hi = map(|e| at(&piece.center, e) + 0.5 * at(&spread, e));
        out.push(Probe { lo, hi, weight: share });
        return;
    }
    let o = if a == plane.0 { plane.1 } else { plane.0 };
    let center = &piece.center;
    let vertex = |s: f64, t: f64| {
        [at(center, a) + s * at(b, a) + t * at(c, a), at(center, o) + s * at(b, o) + t * at(c, o)]
    };
    let v = [vertex(-0.5, -0.5), vertex(0.5, -0.5), vertex(0.5, 0.5), vertex(-0.5, 0.5)];
    let area = cross(b, c, (a, o)).abs();
    // The extent along `o` of the parallelogram at `x` along `a`.
    let extent = |x: f64| -> (f64, f64) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..4 {
            let (p, q) = (v[k], v[(k + 1) % 4]);
            if p[0] == q[0] {
                if p[0] == x {
                    lo = lo.min(p[1].min(q[1]));
                    hi = hi.max(p[1].max(q[1]));
                }
            } else if (p[0] - x) * (q[0] - x) <= 0.0 {
                let y = p[1] + (q[1] - p[1]) * ((x - p[0]) / (q[0] - p[0]));
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if lo <= hi { (lo, hi) } else { (x, x) }
    };
    let mut xs = [v[0][0], v[1][0], v[2][0], v[3][0]];
    xs.sort_unstable_by(f64::total_cmp);
    let [x0, x1, x2, x3] = xs;
    let width = x3 - x0;
    // Slabs between consecutive vertices, where both edges above and below are single lines,
    // so a slab's box (its mid-line's extent) has the slab's area: each stretch its share of
    // the `n`, at least one.
    let stretches = [(x0, x1), (x1, x2), (x2, x3)];
    let (counts, dropped) = stretch_counts(&stretches, n, width);
    // Slab `i` of the `k` of a stretch: its ends along `a`, its extent along `o` and its share
    // of the piece's area.
    let slab = |(l, r): (f64, f64), k: usize, i: usize| {
        #[allow(clippy::cast_precision_loss)]
        let (kf, fi) = (k as f64, i as f64);
        let (sl, sr) =
            (l + (r - l) * (fi / kf), if i + 1 == k { r } else { l + (r - l) * ((fi + 1.0) / kf) });
        let (lo_o, hi_o) = extent(0.5 * (sl + sr));
        (sl, sr, lo_o, hi_o, (sr - sl) * (hi_o - lo_o) / area)
    };
    let positive = |w: f64| w.partial_cmp(&0.0) == Some(core::cmp::Ordering::Greater);
    // Where a short stretch was left out, the others' shares scaled to the whole piece's.
    let mut scale = 1.0;
    if dropped {
        let mut total = 0.0;
        for (&stretch, &k) in stretches.iter().zip(&counts) {
            for i in 0..k {
                let w = slab(stretch, k, i).4;
                if positive(w) {
                    total += w;
                }
            }
        }
        if positive(total) {
            scale = 1.0 / total;
        }
    }
    for (&stretch, &k) in stretches.iter().zip(&counts) {
        for i in 0..k {
            let (sl, sr, lo_o, hi_o, weight) = slab(stretch, k, i);
            if !positive(weight) {
                continue;
            }
            let mut lo = *center;
            let mut hi = *center;
            let mut set = |e: usize, l: f64, h: f64| {
                if let (Some(lo), Some(hi)) = (lo.get_mut(e), hi.get_mut(e)) {
                    (*lo, *hi) = (l, h);
                }
            };
            set(a, sl, sr);
            set(o, lo_o, hi_o);
            out.push(Probe { lo, hi, weight: share * weight * scale });
        }
    }
}

/// How many of `n` slabs each stretch between a parallelogram's vertices gets: its share of
/// the width rounded down, at least one, the rest one each to the longest per slab; and
/// whether a stretch was left out.
///
/// A stretch shorter than `STRETCH_MIN` of the width is taken as empty: vertices that share a
/// position in exact arithmetic (a trapezoid's parallel edges, seen from a camera without
/// roll) differ by rounding only, and slabs there would waste the budget on slivers of no
/// area. Its area, at most half that share, is left out, the other slabs' weights scaled to the
/// piece's ([`slabs`]).
fn stretch_counts(stretches: &[(f64, f64); 3], n: usize, width: f64) -> ([usize; 3], bool) {
    let tiny = width * STRETCH_MIN;
    let long = |l: f64, r: f64| r - l > tiny;
    // At least 3 slabs come here (`slab_count`), so every stretch has one.
    let nonempty = stretches.iter().filter(|&&(l, r)| long(l, r)).count();
    let n = n.max(nonempty);
    let mut counts = [0usize; 3];
    let mut given = 0;
    for (k, &(l, r)) in counts.iter_mut().zip(stretches) {
        if long(l, r) {
            #[allow(clippy::cast_precision_loss, clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let share = libm::floor((n - nonempty) as f64 * (r - l) / width + SHARE_SLACK) as usize;
            *k = 1 + share;
            given += *k;
        }
    }
    // The rest (from rounding down) to the longest stretches, one each.
    while given < n {
        let mut best = None;
        for (idx, &(l, r)) in stretches.iter().enumerate() {
            #[allow(clippy::cast_precision_loss)]
            let len = (r - l) / counts.get(idx).map_or(1, |&k| k.max(1)) as f64;
            if long(l, r) && best.is_none_or(|(_, b)| len > b * TIE) {
                best = Some((idx, len));
            }
        }
        match best.and_then(|(idx, _)| counts.get_mut(idx)) {
            Some(k) => *k += 1,
            None => break,
        }
        given += 1;
    }
    (counts, stretches.iter().any(|&(l, r)| r > l && !long(l, r)))
}

/// The probes of a footprint whose shape error at extent `x` (in lattice cells) is weighted by
/// `sensitivity(x)` in `[0, 1]` (1: as large as a cell's; below: smaller footprints, whose
/// shape matters less).
fn probes_with<const D: usize>(
    corners: &[[f64; D]; 4],
    max_probes: usize,
    sensitivity: impl Fn(f64) -> f64,
) -> Probes<D> {
    const { assert!(D == 2 || D == 3, "footprints are 2D or 3D") };
    let mut out = Probes::new();
    let max_probes = max_probes.clamp(1, 64);
    if is_box(corners) {
        out.push(Probe { lo: corners[0], hi: corners[2], weight: 1.0 });
        return out;
    }
    let whole = Patch::of(corners);
    let finite = |v: &[f64; D]| v.iter().all(|x| x.is_finite());
    let measurable = finite(&whole.center)
        && finite(&whole.b)
        && finite(&whole.c)
        && finite(&whole.d)
        && whole.size() < HUGE;
    if !measurable {
        // Extents whose squares could overflow: the corners' bounds, whose mean is finite and,
        // at such sizes, near 0 whatever the shape.
        out.push(bounds(corners));
        return out;
    }
    let (plane, normal) = whole.plane();
    if let Some(p) = normal
        && (at(&whole.b, p) != 0.0 || at(&whole.c, p) != 0.0 || at(&whole.d, p) != 0.0)
    {
        tilted(&whole, max_probes, &sensitivity, &mut out);
        return out;
    }
    // Density pieces: the Jacobian `b×c + (b×d)·s + (d×c)·t` changes by at most
    // `DENSITY_CHANGE` of itself across a piece.
    let jacobian = cross(&whole.b, &whole.c, plane).abs();
    let allowed = DENSITY_CHANGE / sensitivity(whole.size()).clamp(1e-300, 1.0);
    let pieces = |change: f64| -> usize {
        let k = change / (jacobian * allowed);
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        if k > 1.0 { libm::ceil(k.min(64.0)) as usize } else { 1 }
    };
    let (mut ks, mut kt) = if jacobian > 0.0 {
        (pieces(cross(&whole.b, &whole.d, plane).abs()), pieces(cross(&whole.d, &whole.c, plane).abs()))
    } else {
        (1, 1)
    };
    while ks * kt > max_probes {
        if ks >= kt { ks -= 1 } else { kt -= 1 }
    }
    let budget = max_probes / (ks * kt);
    #[allow(clippy::cast_precision_loss)]
    let target = SLIVERS / max_probes as f64;
    #[allow(clippy::cast_precision_loss)]
    let (fs, ft) = (ks as f64, kt as f64);
    let share = 1.0 / (fs * ft);
    for jt in 0..kt {
        for js in 0..ks {
            #[allow(clippy::cast_precision_loss)]
            let (s0, s1, t0, t1) =
                (js as f64 / fs, (js + 1) as f64 / fs, jt as f64 / ft, (jt + 1) as f64 / ft);
            let piece = if ks * kt == 1 {
                whole
            } else {
                Patch::of(&[whole.at(s0, t0), whole.at(s1, t0), whole.at(s1, t1), whole.at(s0, t1)])
            };
            let weight = sensitivity(piece.size()).clamp(1e-300, 1.0);
            let (n, a) = slab_count(&piece.b, &piece.c, plane, target / weight, budget);
            slabs(&piece, plane, n, a, share, &mut out);
        }
    }
    if out.is_empty() {
        // No slab with a positive area survived rounding (never seen; kept so that a mean
        // always has a probe).
        out.push(bounds(corners));
    }
    out
}

/// One probe: the corners' bounding box.
pub(crate) fn bounds<const D: usize>(corners: &[[f64; D]; 4]) -> Probe<D> {
    let (mut lo, mut hi) = (corners[0], corners[0]);
    for c in corners {
        for ((l, h), &v) in lo.iter_mut().zip(hi.iter_mut()).zip(c) {
            (*l, *h) = (l.min(v), h.max(v));
        }
    }
    Probe { lo, hi, weight: 1.0 }
}

/// A 3D footprint outside every axis plane: its points' coordinates are correlated on all
/// three axes, which no box has, so it is cut into a grid of pieces of about equal sides, each
/// one box of its centroid and spread, as many as its size calls for up to `max_probes`.
fn tilted<const D: usize>(
    whole: &Patch<D>,
    max_probes: usize,
    sensitivity: impl Fn(f64) -> f64,
    out: &mut Probes<D>,
) {
    let length = |v: &[f64; D]| libm::sqrt(v.iter().map(|x| x * x).sum());
    let (lb, lc) = (length(&whole.b), length(&whole.c));
    #[allow(clippy::cast_precision_loss, clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let count = (libm::floor(max_probes as f64 * sensitivity(whole.size()).clamp(0.0, 1.0)) as usize)
        .clamp(1, max_probes);
    #[allow(clippy::cast_precision_loss, clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let ks = if lb > 0.0 && lc > 0.0 {
        (libm::round(libm::sqrt(count as f64 * lb / lc)) as usize).clamp(1, count)
    } else if lb > 0.0 {
        count
    } else {
        1
    };
    let kt = (count / ks).max(1);
    #[allow(clippy::cast_precision_loss)]
    let (fs, ft) = (ks as f64, kt as f64);
    for jt in 0..kt {
        for js in 0..ks {
            #[allow(clippy::cast_precision_loss)]
            let (s0, s1, t0, t1) =
                (js as f64 / fs, (js + 1) as f64 / fs, jt as f64 / ft, (jt + 1) as f64 / ft);
            let piece = Patch::of(&[whole.at(s0, t0), whole.at(s1, t0), whole.at(s1, t1), whole.at(s0, t1)]);
            slabs(&piece, (0, 1), 1, 0, 1.0 / (fs * ft), out);
        }
    }
}

/// A footprint's mean from its probes' means: NaN if a corner is not finite.
fn footprint_mean<T: Float, const D: usize>(
    footprint: &Footprint<T, D>,
    probes: impl FnOnce() -> Probes<D>,
    mean: impl FnMut(&Probe<D>) -> f64,
) -> T {
    if !footprint.is_finite() {
        return T::from_f64(f64::NAN);
    }
    T::from_f64(probes().combine(mean))
}

/// [`footprint_mean`] with the gradient: NaN on every component if a corner is not finite.
fn footprint_mean_deriv<T: Float, const D: usize>(
    footprint: &Footprint<T, D>,
    probes: impl FnOnce() -> Probes<D>,
    mean: impl FnMut(&Probe<D>) -> (f64, [f64; D]),
) -> (T, [T; D]) {
    if !footprint.is_finite() {
        return (T::from_f64(f64::NAN), [T::from_f64(f64::NAN); D]);
    }
    let (v, g) = probes().combine_deriv(mean);
    (T::from_f64(v), g.map(T::from_f64))
}

/// The sensitivity of one octave of unit cells to a footprint of extent `x` cells: a
/// footprint well inside a cell sees the noise as nearly linear, where shape barely matters.
fn cell_sensitivity(x: f64) -> f64 {
    x.min(1.0)
}

impl Perlin {
    /// The probes [`Perlin::inoise2_footprint`] and [`Perlin::inoise3_footprint`] sum: for
    /// footprints of extent below a cell, where the shape matters less, fewer.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let n = Perlin::improved();
    /// let rotated = Footprint::from_derivatives([0.0f64, 0.0], [1.5, 1.5], [-1.5, 1.5]);
    /// assert!(n.footprint_probes(&rotated).len() > 1);
    /// let small = Footprint::from_derivatives([0.0f64, 0.0], [0.01, 0.01], [-0.01, 0.01]);
    /// assert_eq!(n.footprint_probes(&small).len(), 1);
    /// ```
    #[must_use]
    pub fn footprint_probes<T: Float, const D: usize>(&self, footprint: &Footprint<T, D>) -> Probes<D> {
        probes_with(&footprint.corners, footprint.max_probes, cell_sensitivity)
    }

    /// The mean of [`noise2`](Self::noise2) over a pixel's footprint (see [`Footprint`]): the
    /// weighted box means of its probes; an axis-aligned rectangle gives
    /// [`inoise2`](Self::inoise2)'s bits. NaN if a corner is not finite.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let n = Perlin::improved();
    /// let fp = Footprint::from_corners([[0.0f32, 0.0], [1.0, 0.2], [1.2, 1.2], [0.2, 1.0]]);
    /// let m: f32 = n.inoise2_footprint(&fp);
    /// assert!(m.abs() <= inoise::BOUND_2D as f32);
    /// ```
    #[must_use]
    pub fn inoise2_footprint<T: Float>(&self, footprint: &Footprint<T, 2>) -> T {
        footprint_mean(footprint, || self.footprint_probes(footprint), |p| self.inoise2(p.lo, p.hi))
    }

    /// [`Perlin::inoise2_footprint`] and its gradient: the derivative of the mean for a shift
    /// of the whole footprint along each axis (the probes' [`inoise2_deriv`](Self::inoise2_deriv)
    /// gradients, weighted as their means are), for normals of a filtered height field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let n = Perlin::improved();
    /// let rect = Footprint::from_corners([[0.1f64, 0.2], [0.6, 0.2], [0.6, 0.7], [0.1, 0.7]]);
    /// assert_eq!(n.inoise2_footprint_deriv(&rect), n.inoise2_deriv([0.1, 0.2], [0.6, 0.7]));
    /// ```
    #[must_use]
    pub fn inoise2_footprint_deriv<T: Float>(&self, footprint: &Footprint<T, 2>) -> (T, [T; 2]) {
        footprint_mean_deriv(
            footprint,
            || self.footprint_probes(footprint),
            |p| self.inoise2_deriv(p.lo, p.hi),
        )
    }

    /// The mean of [`noise3`](Self::noise3) over a footprint in 3D (a surface patch of a solid
    /// texture), as [`Perlin::inoise2_footprint`]: a patch in an axis plane is cut there as in
    /// 2D; one tilted out of every axis plane becomes a grid of boxes, each with its piece's
    /// centroid and spread on all three axes.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Footprint, Perlin};
    /// let n = Perlin::improved();
    /// let fp = Footprint::from_derivatives([0.5f64, 0.5, 0.5], [0.3, 0.0, 0.3], [0.0, 0.4, 0.0]);
    /// assert!(n.inoise3_footprint(&fp).abs() <= inoise::BOUND_3D);
    /// ```
    #[must_use]
    pub fn inoise3_footprint<T: Float>(&self, footprint: &Footprint<T, 3>) -> T {
        footprint_mean(footprint, || self.footprint_probes(footprint), |p| self.inoise3(p.lo, p.hi))
    }
}

impl Fbm {
    /// The probes [`Fbm::ifbm2_footprint`] and [`Fbm::ifbm3_footprint`] sum: as
    /// [`Perlin::footprint_probes`], the shape weighted by each octave's amplitude at its own
    /// cell size.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fbm, Footprint, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
    /// let fp = Footprint::from_derivatives([0.0f64, 0.0], [0.3, 0.3], [-0.3, 0.3]);
    /// assert!(f.footprint_probes(&fp).len() >= 1);
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn footprint_probes<T: Float, const D: usize>(&self, footprint: &Footprint<T, D>) -> Probes<D> {
        // Each octave's share of the amplitude and its frequency, once per footprint.
        let mut octaves = [(0.0, 0.0); Fbm::MAX_OCTAVES as usize];
        let mut total = 0.0;
        for (slot, o) in octaves.iter_mut().zip(self.octaves()) {
            *slot = (o.amplitude.abs(), o.frequency);
            total += o.amplitude.abs();
        }
        let used = octaves.get(..self.octaves().len()).unwrap_or(&octaves);
        probes_with(&footprint.corners, footprint.max_probes, |x| {
            let s: f64 = used.iter().map(|&(a, f)| a * cell_sensitivity(x * f)).sum();
            if total > 0.0 { s / total } else { 1.0 }
        })
    }

    /// The mean of [`Fbm::fbm2`] over a pixel's footprint (see [`Footprint`]): the weighted
    /// [`Fbm::ifbm2`] of its probes; an axis-aligned rectangle gives `ifbm2`'s bits.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fbm, Footprint, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;
    /// let rect = Footprint::from_corners([[0.1f64, 0.2], [0.4, 0.2], [0.4, 0.3], [0.1, 0.3]]);
    /// assert_eq!(f.ifbm2_footprint(&rect), f.ifbm2([0.1, 0.2], [0.4, 0.3]));
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn ifbm2_footprint<T: Float>(&self, footprint: &Footprint<T, 2>) -> T {
        footprint_mean(footprint, || self.footprint_probes(footprint), |p| self.ifbm2(p.lo, p.hi))
    }

    /// [`Fbm::ifbm2_footprint`] and its gradient, as [`Perlin::inoise2_footprint_deriv`]:
    /// the normals of a height field filtered over each pixel's footprint.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fbm, Footprint, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
    /// let fp = Footprint::from_derivatives([3.0f64, 1.0], [0.2, 0.1], [-0.1, 0.3]);
    /// let (v, g) = f.ifbm2_footprint_deriv(&fp);
    /// assert_eq!(v, f.ifbm2_footprint(&fp));
    /// assert!(g[0].abs() <= f.slope_bound::<2>() && g[1].abs() <= f.slope_bound::<2>());
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn ifbm2_footprint_deriv<T: Float>(&self, footprint: &Footprint<T, 2>) -> (T, [T; 2]) {
        footprint_mean_deriv(footprint, || self.footprint_probes(footprint), |p| self.ifbm2_deriv(p.lo, p.hi))
    }

    /// The mean of [`Fbm::fbm3`] over a footprint in 3D, as [`Perlin::inoise3_footprint`].
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fbm, Footprint, Perlin};
    /// let f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?;
    /// let fp = Footprint::from_derivatives([0.5f64; 3], [0.2, 0.1, 0.0], [0.0, 0.1, 0.2]);
    /// assert!(f.ifbm3_footprint(&fp).abs() <= f.bound::<3>());
    /// # Ok::<(), inoise::FbmError>(())
    /// ```
    #[must_use]
    pub fn ifbm3_footprint<T: Float>(&self, footprint: &Footprint<T, 3>) -> T {
        footprint_mean(footprint, || self.footprint_probes(footprint), |p| self.ifbm3(p.lo, p.hi))
    }
}
