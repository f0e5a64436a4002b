//! The fade curves and the per-axis weights they define, at a point and averaged over a piece,
//! written once over a lane type ([`crate::kernel::Simd`]) and over the choice of curve
//! ([`Curve`]: fixed at compile time, or a run-time [`Fade`]).

use crate::kernel::lanes::{Scalar, Simd};

/// The fade curve `f` that blends neighbouring lattice points along each axis.
///
/// The per-axis weight of lattice point `L` at `x` is `w(x − L) = 1 − f(|x − L|)` for
/// `|x − L| ≤ 1`; both curves satisfy `f(1 − t) = 1 − f(t)`, so the weights of a cell's two
/// corners sum to 1.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Fade, Perlin};
/// assert_eq!(Perlin::improved().fade(), Fade::Quintic);
/// assert_eq!(Perlin::classic().fade(), Fade::Cubic);
/// assert_eq!(Fade::Quintic.eval(0.5), 0.5);
/// assert_eq!(Fade::Cubic.eval(0.25), 0.15625);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Fade {
    /// `6t⁵ − 15t⁴ + 10t³`: Perlin's improved noise (2002), continuous second derivative.
    #[default]
    Quintic,
    /// `3t² − 2t³`: Perlin's original noise (1985), the one the sketch's renderers used.
    Cubic,
}

/// Weights and wavelet values of the two corners of a cell, at a point or averaged over a
/// piece `[u0, u1]` of the cell (in local coordinates), in `f64` or in lanes of a backend.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct CornerWeights<F = f64> {
    /// Mean of `w` for the cell's low corner: `1 − f(t)`.
    pub w_lo: F,
    /// Mean of `w` for the high corner: `f(t)`.
    pub w_hi: F,
    /// Mean of `ψ` for the low corner: `t·(1 − f(t))`.
    pub psi_lo: F,
    /// Mean of `ψ` for the high corner: `(t − 1)·f(t)`.
    pub psi_hi: F,
}

impl<F: Copy> CornerWeights<F> {
    #[inline(always)]
    pub(crate) fn to_array(self) -> [F; 4] {
        [self.w_lo, self.w_hi, self.psi_lo, self.psi_hi]
    }

    #[inline(always)]
    pub(crate) fn from_array([w_lo, w_hi, psi_lo, psi_hi]: [F; 4]) -> Self {
        Self { w_lo, w_hi, psi_lo, psi_hi }
    }
}

/// Which fade a kernel evaluates: [`Quintic`] or [`Cubic`], fixed at compile time (the scalar
/// core: one kernel per fade, no branch inside), or a [`Fade`] value (the SIMD kernels: one
/// kernel for both, a branch per fade evaluation that the predictor always gets right). Both
/// run the same operations, so their results are the same bits.
pub(crate) trait Curve: Copy {
    /// Whether this is the quintic fade.
    fn quintic(self) -> bool;
}

/// The quintic fade, chosen at compile time.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Quintic;

/// The cubic fade, chosen at compile time.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cubic;

impl Curve for Quintic {
    #[inline(always)]
    fn quintic(self) -> bool {
        true
    }
}

impl Curve for Cubic {
    #[inline(always)]
    fn quintic(self) -> bool {
        false
    }
}

impl Curve for Fade {
    #[inline(always)]
    fn quintic(self) -> bool {
        matches!(self, Self::Quintic)
    }
}

/// `f(t)`: the quintic fade for `c`, else the cubic one (Horner).
#[inline(always)]
pub(crate) fn curve<S: Simd, C: Curve>(s: S, c: C, t: S::F) -> S::F {
    if c.quintic() {
        t * t * t * (t * (t * s.splat(6.0) - s.splat(15.0)) + s.splat(10.0))
    } else {
        t * t * (s.splat(3.0) - s.splat(2.0) * t)
    }
}

/// Corner weights at the point `t` of a cell.
#[inline(always)]
pub(crate) fn at<S: Simd, C: Curve>(s: S, c: C, t: S::F) -> CornerWeights<S::F> {
    if S::FADE_BOTH_SIDES {
        let far = !s.lt(t, s.splat(0.5));
        return mirrored(s, far, at_one_sided(s, c, s.select(far, s.splat(1.0) - t, t)), false);
    }
    at_one_sided(s, c, t)
}

/// [`at`] from `t`'s side of the cell.
#[inline(always)]
fn at_one_sided<S: Simd, C: Curve>(s: S, c: C, t: S::F) -> CornerWeights<S::F> {
    let f = curve(s, c, t);
    let w_lo = s.splat(1.0) - f;
    CornerWeights { w_lo, w_hi: f, psi_lo: t * w_lo, psi_hi: (t - s.splat(1.0)) * f }
}

/// Corner weights averaged over the piece `[u0, u1]` of a cell, `0 ≤ u0 ≤ u1 ≤ 1`.
///
/// Never a difference of antiderivatives: the mean of `t^k` is `s_k / (k + 1)` with
/// `s_k = Σ_m u0^m u1^(k−m)`, a sum of non-negative terms, which equals `(k + 1)·u^k` when
/// `u0 = u1 = u`, so a degenerate piece gives the point value (up to rounding).
#[inline(always)]
pub(crate) fn mean<S: Simd, C: Curve>(s: S, c: C, u0: S::F, u1: S::F) -> CornerWeights<S::F> {
    if S::FADE_BOTH_SIDES {
        let (far, v0, v1) = nearer_piece(s, u0, u1);
        return mirrored(s, far, mean_one_sided(s, c, v0, v1), false);
    }
    mean_one_sided(s, c, u0, u1)
}

/// [`mean`] from the piece's own side of the cell.
#[inline(always)]
fn mean_one_sided<S: Simd, C: Curve>(s: S, c: C, u0: S::F, u1: S::F) -> CornerWeights<S::F> {
    // s_k = u1·s_{k−1} + u0^k unrolled twice, s_k = u1²·s_{k−2} + u0^(k−1)·s_1, so the
    // even and odd chains run side by side: half the latency, still no subtraction.
    let s1 = u1 + u0;
    let (p2, q2) = (u0 * u0, u1 * u1);
    let p3 = p2 * u0;
    let s2 = q2 + u0 * s1;
    let s3 = (q2 + p2) * s1;
    let s4 = q2 * s2 + p3 * s1;
    // mean(f) and mean(t·f): coefficients c_k / (k + 1) against s_k.
    let (f, tf) = if c.quintic() {
        let p4 = p2 * p2;
        let s5 = q2 * s3 + p4 * s1;
        let s6 = q2 * s4 + p4 * u0 * s1;
        (
            s.splat(2.5) * s3 - s.splat(3.0) * s4 + s5,
            s.splat(2.0) * s4 - s.splat(2.5) * s5 + s.splat(6.0 / 7.0) * s6,
        )
    } else {
        (s2 - s.splat(0.5) * s3, s.splat(0.75) * s3 - s.splat(0.4) * s4)
    };
    let t = s.splat(0.5) * s1;
    CornerWeights { w_lo: s.splat(1.0) - f, w_hi: f, psi_lo: t - tf, psi_hi: tf - f }
}

/// [`mean`] over `[0, u]`, where `s_k = u^k`: the same values, fewer operations.
#[inline(always)]
pub(crate) fn mean_from_zero<S: Simd, C: Curve>(s: S, c: C, u: S::F) -> CornerWeights<S::F> {
    let u2 = u * u;
    let u3 = u2 * u;
    let (f, tf) = if c.quintic() {
        (
            u3 * (s.splat(2.5) + u * (u - s.splat(3.0))),
            u3 * u * (s.splat(2.0) + u * (s.splat(6.0 / 7.0) * u - s.splat(2.5))),
        )
    } else {
        (u2 * (s.splat(1.0) - s.splat(0.5) * u), u3 * (s.splat(0.75) - s.splat(0.4) * u))
    };
    CornerWeights { w_lo: s.splat(1.0) - f, w_hi: f, psi_lo: s.splat(0.5) * u - tf, psi_hi: tf - f }
}

/// `f′(t)`: `30t²(t − 1)²` (quintic) or `6t(1 − t)` (cubic).
#[inline(always)]
pub(crate) fn slope<S: Simd, C: Curve>(s: S, c: C, t: S::F) -> S::F {
    if c.quintic() {
        let u = t * (t - s.splat(1.0));
        s.splat(30.0) * u * u
    } else {
        s.splat(6.0) * t * (s.splat(1.0) - t)
    }
}

/// The derivatives of the corner weights at the point `t` of a cell: `−f′`, `f′`,
/// `1 − f − t f′`, `f + (t − 1) f′`.
#[inline(always)]
pub(crate) fn at_slope<S: Simd, C: Curve>(s: S, c: C, t: S::F) -> CornerWeights<S::F> {
    if S::FADE_BOTH_SIDES {
        let far = !s.lt(t, s.splat(0.5));
        return mirrored(s, far, at_slope_one_sided(s, c, s.select(far, s.splat(1.0) - t, t)), true);
    }
    at_slope_one_sided(s, c, t)
}

/// [`at_slope`] from `t`'s side of the cell.
#[inline(always)]
fn at_slope_one_sided<S: Simd, C: Curve>(s: S, c: C, t: S::F) -> CornerWeights<S::F> {
    let (f, d) = (curve(s, c, t), slope(s, c, t));
    let one = s.splat(1.0);
    CornerWeights { w_lo: s.splat(0.0) - d, w_hi: d, psi_lo: one - f - t * d, psi_hi: f + (t - one) * d }
}

/// The means of the corner weights' derivatives over the piece `[u0, u1]`, `0 ≤ u0 ≤ u1 ≤ 1`,
/// by the same divided differences as [`mean`] (no difference of end values, so no
/// cancellation for short pieces), equal to [`at_slope`] when `u0 = u1`.
#[inline(always)]
pub(crate) fn mean_slope<S: Simd, C: Curve>(s: S, c: C, u0: S::F, u1: S::F) -> CornerWeights<S::F> {
    if S::FADE_BOTH_SIDES {
        let (far, v0, v1) = nearer_piece(s, u0, u1);
        return mirrored(s, far, mean_slope_one_sided(s, c, v0, v1), true);
    }
    mean_slope_one_sided(s, c, u0, u1)
}

/// [`mean_slope`] from the piece's own side of the cell.
#[inline(always)]
fn mean_slope_one_sided<S: Simd, C: Curve>(s: S, c: C, u0: S::F, u1: S::F) -> CornerWeights<S::F> {
    let s1 = u1 + u0;
    let (p2, q2) = (u0 * u0, u1 * u1);
    let p3 = p2 * u0;
    let s2 = q2 + u0 * s1;
    let s3 = (q2 + p2) * s1;
    // mean(f), mean(f′) and mean(t·f′): coefficients c_k / (k + 1) against s_k.
    let (f, d, td) = if c.quintic() {
        let s4 = q2 * s2 + p3 * s1;
        let p4 = p2 * p2;
        let s5 = q2 * s3 + p4 * s1;
        (
            s.splat(2.5) * s3 - s.splat(3.0) * s4 + s5,
            s.splat(6.0) * s4 - s.splat(15.0) * s3 + s.splat(10.0) * s2,
            s.splat(5.0) * s5 - s.splat(12.0) * s4 + s.splat(7.5) * s3,
        )
    } else {
        (s2 - s.splat(0.5) * s3, s.splat(3.0) * s1 - s.splat(2.0) * s2, s.splat(2.0) * s2 - s.splat(1.5) * s3)
    };
    let one = s.splat(1.0);
    CornerWeights { w_lo: s.splat(0.0) - d, w_hi: d, psi_lo: one - f - td, psi_hi: f + td - d }
}

/// The piece `[u0, u1]` from the nearer side of the cell, for lanes that take the fades from
/// both sides ([`Simd::FADE_BOTH_SIDES`]): where `u0 + u1 > 1`, `[1 − u1, 1 − u0]`, whose
/// polynomial sums `s_k` stay below 1 instead of cancelling near `(k + 1)·u^k`. Returns the
/// lanes mirrored and the piece.
#[inline(always)]
fn nearer_piece<S: Simd>(s: S, u0: S::F, u1: S::F) -> (S::M, S::F, S::F) {
    let one = s.splat(1.0);
    let far = s.lt(one, u0 + u1);
    (far, s.select(far, one - u1, u0), s.select(far, one - u0, u1))
}

/// Weights computed at the mirror image `1 − t` of the cell, taken back: the fades' symmetry
/// `f(1 − t) = 1 − f(t)` swaps the corners and negates the wavelets, `ψ_lo(1 − t) = −ψ_hi(t)`;
/// for the weights' derivatives (`derivative`) the chain rule negates all four.
#[inline(always)]
fn mirror<S: Simd>(s: S, m: CornerWeights<S::F>, derivative: bool) -> CornerWeights<S::F> {
    let zero = s.splat(0.0);
    if derivative {
        CornerWeights { w_lo: zero - m.w_hi, w_hi: zero - m.w_lo, psi_lo: m.psi_hi, psi_hi: m.psi_lo }
    } else {
        CornerWeights { w_lo: m.w_hi, w_hi: m.w_lo, psi_lo: zero - m.psi_hi, psi_hi: zero - m.psi_lo }
    }
}

/// [`mirror`] where `far`, `m` itself elsewhere.
#[inline(always)]
fn mirrored<S: Simd>(s: S, far: S::M, m: CornerWeights<S::F>, derivative: bool) -> CornerWeights<S::F> {
    let back = mirror(s, m, derivative);
    CornerWeights {
        w_lo: s.select(far, back.w_lo, m.w_lo),
        w_hi: s.select(far, back.w_hi, m.w_hi),
        psi_lo: s.select(far, back.psi_lo, m.psi_lo),
        psi_hi: s.select(far, back.psi_hi, m.psi_hi),
    }
}

/// [`mean`] over `[u, 1]`; from both sides, always the mirror image of `[0, 1 − u]`.
#[inline(always)]
pub(crate) fn mean_to_one<S: Simd, C: Curve>(s: S, c: C, u: S::F) -> CornerWeights<S::F> {
    if S::FADE_BOTH_SIDES {
        return mirror(s, mean_from_zero(s, c, s.splat(1.0) - u), false);
    }
    mean(s, c, u, s.splat(1.0))
}

/// [`mean_slope`] over `[u, 1]`, as [`mean_to_one`].
#[inline(always)]
pub(crate) fn mean_slope_to_one<S: Simd, C: Curve>(s: S, c: C, u: S::F) -> CornerWeights<S::F> {
    if S::FADE_BOTH_SIDES {
        return mirror(s, mean_slope_one_sided(s, c, s.splat(0.0), s.splat(1.0) - u), true);
    }
    mean_slope(s, c, u, s.splat(1.0))
}

/// [`mean_slope`] over `[0, u]`: on the nearer side already.
#[inline(always)]
pub(crate) fn mean_slope_from_zero<S: Simd, C: Curve>(s: S, c: C, u: S::F) -> CornerWeights<S::F> {
    mean_slope_one_sided(s, c, s.splat(0.0), u)
}

impl Fade {
    /// `f(t)`, the fade curve at `t` (meant for `t` in `[0, 1]`).
    #[must_use]
    #[inline]
    pub fn eval(self, t: f64) -> f64 {
        curve(Scalar, self, t)
    }

    /// The fade's steepest slope, `max f′`: `15/8` (quintic, at `t = 1/2`) or `3/2` (cubic).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::Fade;
    /// assert_eq!((Fade::Quintic.max_slope(), Fade::Cubic.max_slope()), (1.875, 1.5));
    /// ```
    #[must_use]
    pub const fn max_slope(self) -> f64 {
        match self {
            Self::Quintic => 1.875,
            Self::Cubic => 1.5,
        }
    }

    /// The bound on each gradient component of noise with this fade whose values are bounded
    /// by `value_bound` (`BOUND_1D`…): `1 + 2·max_slope·value_bound` (see [`SLOPE_3D`]).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Fade, BOUND_3D, SLOPE_3D};
    /// assert_eq!(Fade::Quintic.slope_bound(BOUND_3D), SLOPE_3D);
    /// assert_eq!(Fade::Cubic.slope_bound(BOUND_3D), 7.0);
    /// ```
    ///
    /// [`SLOPE_3D`]: crate::SLOPE_3D
    #[must_use]
    pub fn slope_bound(self, value_bound: f64) -> f64 {
        1.0 + 2.0 * self.max_slope() * value_bound
    }

    /// Corner weights at the point `t` of a cell.
    #[inline(always)]
    pub(crate) fn at(self, t: f64) -> CornerWeights {
        at(Scalar, self, t)
    }

    /// Corner weights averaged over the piece `[u0, u1]` of a cell (see [`mean`]).
    #[inline]
    pub(crate) fn mean(self, u0: f64, u1: f64) -> CornerWeights {
        mean(Scalar, self, u0, u1)
    }

    /// Corner weights averaged over `[0, u]` (see [`mean_from_zero`]).
    #[inline]
    pub(crate) fn mean_from_zero(self, u: f64) -> CornerWeights {
        mean_from_zero(Scalar, self, u)
    }

    /// The corner weights' derivatives at the point `t` of a cell (see [`at_slope`]).
    #[inline]
    pub(crate) fn at_slope(self, t: f64) -> CornerWeights {
        at_slope(Scalar, self, t)
    }

    /// The means of the corner weights' derivatives over `[u0, u1]` (see [`mean_slope`]).
    #[inline]
    pub(crate) fn mean_slope(self, u0: f64, u1: f64) -> CornerWeights {
        mean_slope(Scalar, self, u0, u1)
    }

    /// Corner weights averaged over a whole cell.
    #[inline]
    pub(crate) fn full_cell(self) -> CornerWeights {
        self.mean(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn fades_are_symmetric_and_hit_the_ends() {
        for fade in [Fade::Quintic, Fade::Cubic] {
            assert_eq!(fade.eval(0.0), 0.0);
            assert_eq!(fade.eval(1.0), 1.0);
            for i in 0..=64 {
                let t = f64::from(i) / 64.0;
                assert!(close(fade.eval(1.0 - t), 1.0 - fade.eval(t), 1e-15), "{fade:?} t={t}");
            }
        }
    }

    #[test]
    fn degenerate_mean_is_the_point_value() {
        // Both sides round terms as large as 15 (e.g. 3·s4 = 15u⁴): a few ulp of 16 is 4e-15.
        for fade in [Fade::Quintic, Fade::Cubic] {
            for i in 0..=100 {
                let u = f64::from(i) / 100.0;
                let (m, p) = (fade.mean(u, u), fade.at(u));
                for (a, b) in [(m.w_lo, p.w_lo), (m.w_hi, p.w_hi), (m.psi_lo, p.psi_lo), (m.psi_hi, p.psi_hi)]
                {
                    assert!(close(a, b, 4e-15), "{fade:?} u={u}: {a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn means_from_zero_match_the_general_mean() {
        for fade in [Fade::Quintic, Fade::Cubic] {
            for i in 0..=100 {
                let u = f64::from(i) / 100.0;
                let (a, b) = (fade.mean(0.0, u), fade.mean_from_zero(u));
                for (x, y) in [(a.w_lo, b.w_lo), (a.w_hi, b.w_hi), (a.psi_lo, b.psi_lo), (a.psi_hi, b.psi_hi)]
                {
                    assert!(close(x, y, 4e-15), "{fade:?} u={u}: {x} vs {y}");
                }
            }
        }
    }

    #[test]
    fn full_cell_means_match_exact_integrals() {
        // ∫₀¹ f = 1/2 for both; ∫₀¹ t·f = 5/14 (quintic), 7/20 (cubic), by hand integration
        // of the monomials.
        let q = Fade::Quintic.full_cell();
        assert!(close(q.w_hi, 0.5, 1e-16) && close(q.psi_lo, 0.5 - 5.0 / 14.0, 1e-16));
        assert!(close(q.psi_hi, 5.0 / 14.0 - 0.5, 1e-16));
        let c = Fade::Cubic.full_cell();
        assert!(close(c.w_hi, 0.5, 1e-16) && close(c.psi_lo, 0.5 - 7.0 / 20.0, 1e-16));
    }

    #[test]
    fn piece_means_match_simpson_on_pieces() {
        // Composite Simpson with 2000 panels on degree ≤ 6 polynomials: error < 1e-13.
        for fade in [Fade::Quintic, Fade::Cubic] {
            for (u0, u1) in [(0.0, 1.0), (0.1, 0.9), (0.3, 0.31), (0.0, 0.5), (0.75, 1.0)] {
                let n = 2000;
                let h = (u1 - u0) / f64::from(n);
                let mut acc = [0.0; 4];
                for k in 0..=n {
                    let wgt = if k == 0 || k == n {
                        1.0
                    } else if k % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    let p = fade.at(u0 + h * f64::from(k));
                    for (a, v) in acc.iter_mut().zip([p.w_lo, p.w_hi, p.psi_lo, p.psi_hi]) {
                        *a += wgt * v;
                    }
                }
                let m = fade.mean(u0, u1);
                for (a, v) in acc.iter().zip([m.w_lo, m.w_hi, m.psi_lo, m.psi_hi]) {
                    let simpson = a * h / 3.0 / (u1 - u0);
                    assert!(close(simpson, v, 1e-13), "{fade:?} [{u0}, {u1}]: {simpson} vs {v}");
                }
            }
        }
    }
}
