//! The `f32` evaluation's box means that the small-box kernel does not take:
//! intervals crossing two or more lattice lines, and every box of a periodic field
//! (docs/MATH.md §11). Each axis is the default path's decomposition (§4, §5) in `f32`: up
//! to four boundary points with their mean weights `Ŵ`, `Ψ̂`, and the interior's runs of
//! points at weight `1 / width` and `Ψ̂ = 0`, folded mod the axis's period. The contraction
//! takes each combination of parts apart, at a cost bounded whatever the box; in 2D:
//!
//! - boundary × boundary: at most 16 lattice points, directly;
//! - boundary in x × a run in y: the run's gradients are consecutive entries of the last
//!   hash, `P[P[x] + y]`, so one prefix sum over `P[0], P[1], …` gives each run in two reads;
//! - a run in x × boundary in y: at most 4 points per run residue, so ≤ 4 · 2 · 255 directly;
//! - run × run: both have `Ψ̂ = 0`, so they add nothing.
//!
//! 3D ([`contract3`]) adds runs in two axes: along z, windows as above; in x and y, the
//! boundary of z folded into one value per hash prefix, whose prefix sums give the runs in y.
//!
//! Everything is `f32`, so an `f32`-only FPU runs it in hardware.

use crate::fade::{
    CornerWeights, Fade, at, at_slope, mean, mean_from_zero, mean_slope, mean_slope_from_zero,
    mean_slope_to_one, mean_to_one,
};
use crate::kernel::lanes::{Scalar32, Simd};
use crate::period::Period;
use crate::perlin::Perlin;
use crate::single::cell_residues;

/// One lattice point's share of an axis, divided by the box's width on it.
#[derive(Clone, Copy)]
struct Point {
    residue: u8,
    w: f32,
    psi: f32,
}

/// `len` consecutive residues from `start`, each with `Ŵ = weight` and `Ψ̂ = 0`.
#[derive(Clone, Copy)]
struct Run {
    start: u8,
    len: u8,
    weight: f32,
}

/// An axis: `count` boundary points and up to three runs (the remainder after whole periods
/// up to the period's end, its part wrapped past it, and on a short period every residue once
/// per whole period in the interior).
#[derive(Clone, Copy)]
struct Axis {
    points: [Point; 4],
    count: usize,
    runs: [Run; 3],
}

const UNUSED: Point = Point { residue: 0, w: 0.0, psi: 0.0 };
const EMPTY: Run = Run { start: 0, len: 0, weight: 0.0 };
const NOTHING: Axis = Axis { points: [UNUSED; 4], count: 0, runs: [EMPTY; 3] };

impl Axis {
    #[inline]
    fn points(&self) -> &[Point] {
        self.points.get(..self.count).unwrap_or(&self.points)
    }
}

/// The four boundary points of an interval spanning `span ≥ 1` cells, from its pieces' corner
/// means `ma` (over `[ta, 1]`, length `la`) and `mb` (over `[0, tb]`, length `lb`) and a whole
/// cell's `full`: the default path's `edges_of`, in `f32`.
#[allow(clippy::too_many_arguments)]
#[inline]
fn edges(
    (ra, ra1): (u8, u8),
    (rb, rb1): (u8, u8),
    (la, lb): (f32, f32),
    inv: f32,
    ma: CornerWeights<f32>,
    mb: CornerWeights<f32>,
    full: CornerWeights<f32>,
) -> [Point; 4] {
    [
        Point { residue: ra, w: la * ma.w_lo * inv, psi: la * ma.psi_lo * inv },
        Point {
            residue: ra1,
            w: (la * ma.w_hi + full.w_lo) * inv,
            psi: (la * ma.psi_hi + full.psi_lo) * inv,
        },
        Point { residue: rb, w: (lb * mb.w_lo + full.w_hi) * inv, psi: (lb * mb.psi_lo + full.psi_hi) * inv },
        Point { residue: rb1, w: lb * mb.w_hi * inv, psi: lb * mb.psi_hi * inv },
    ]
}

/// The two corners of one cell.
#[inline]
fn one_cell((residue, above): (u8, u8), c: CornerWeights<f32>) -> Axis {
    let lo = Point { residue, w: c.w_lo, psi: c.psi_lo };
    let hi = Point { residue: above, w: c.w_hi, psi: c.psi_hi };
    Axis { points: [lo, hi, UNUSED, UNUSED], count: 2, runs: [EMPTY; 3] }
}

const ZERO_CELL: CornerWeights<f32> = CornerWeights { w_lo: 0.0, w_hi: 0.0, psi_lo: 0.0, psi_hi: 0.0 };

/// The mean weights over `[lo, hi]` (finite, `lo ≤ hi`) on an axis of period `period`; with
/// `SLOPE`, their derivatives for a shift of the interval (boundary points only: a point whose
/// support lies inside has derivative 0).
fn axis<const SLOPE: bool>(fade: Fade, period: Period, lo: f32, hi: f32) -> Axis {
    let s = Scalar32;
    let ((ca, ta, ba), (cb, tb, bb)) = (s.split_one(lo), s.split_one(hi));
    let ra = cell_residues(period, ca, ba);
    if ca == cb {
        // A degenerate axis takes the point weights themselves.
        let c = match (SLOPE, ta == tb) {
            (false, true) => at(s, fade, ta),
            (false, false) => mean(s, fade, ta, tb),
            (true, true) => at_slope(s, fade, ta),
            (true, false) => mean_slope(s, fade, ta, tb),
        };
        return one_cell(ra, c);
    }
    let span = cb - ca; // ≥ 1; rounded past 2^24 cells, where it weighs 2^−24 of the mean
    if span == f32::INFINITY {
        // Wider than f32 can count: the boundary weighs ~1/span ≈ 0 and the rest is whole
        // periods, which add nothing on the plain field and weigh 1/P per residue otherwise.
        if SLOPE || period == Period::PLAIN {
            return NOTHING;
        }
        #[allow(clippy::cast_possible_truncation)] // below 256 here
        let all = Run { start: 0, len: period.len() as u8, weight: 1.0 / f32::from(period.len()) };
        return Axis { runs: [all, EMPTY, EMPTY], ..NOTHING };
    }
    let rb = cell_residues(period, cb, bb);
    let (la, lb) = (1.0 - ta, tb);
    let whole = span >= 2.0;
    let (ma, mb, full) = if SLOPE {
        // A whole cell's integral of each weight's derivative: its change across the cell.
        let full = CornerWeights { w_lo: -1.0, w_hi: 1.0, psi_lo: 0.0, psi_hi: 0.0 };
        (mean_slope_to_one(s, fade, ta), mean_slope_from_zero(s, fade, tb), full)
    } else {
        (mean_to_one(s, fade, ta), mean_from_zero(s, fade, tb), mean(s, fade, 0.0, 1.0))
    };
    let full = if whole { full } else { ZERO_CELL };
    let inv = 1.0 / (la + lb + (span - 1.0));
    let points = edges(ra, rb, (la, lb), inv, ma, mb, full);
    let mut out = Axis { points, count: 4, runs: [EMPTY; 3] };
    if SLOPE || span < 3.0 {
        return out;
    }
    if period == Period::PLAIN {
        // span − 2 interior points from ia + 2; whole periods of them add nothing, and the
        // remainder comes exactly from the residues.
        let len = rb.0.wrapping_sub(ra.0).wrapping_sub(2);
        out.runs[0] = Run { start: ra.0.wrapping_add(2), len, weight: inv };
        return out;
    }
    // span − 2 = q·P + m interior points from residue ia + 2 (mod P).
    let p = period.len();
    let start = period.add(ra.0, 2);
    let m = period.add(rb.0, 2 * p - 2 - u16::from(ra.0));
    let q = ((span - 2.0) - f32::from(m)) / f32::from(p); // exact below 2^24
    let first = u16::from(m).min(p - u16::from(start));
    #[allow(clippy::cast_possible_truncation)] // all below P ≤ 255
    {
        out.runs = [
            Run { start, len: first as u8, weight: inv },
            Run { start: 0, len: (u16::from(m) - first) as u8, weight: inv },
            Run { start: 0, len: if q > 0.0 { p as u8 } else { 0 }, weight: q * inv },
        ];
    }
    out
}

/// The mean of `n` over `[lo, hi]` (1D to 3D) and, for `G = D`, its gradient, in `f32`: the
/// boxes the small-box kernel does not take (any box is right here, at more cost). NaN where
/// a corner is not finite. Out of line: the small boxes' path stays compact.
#[inline(never)]
pub(crate) fn large_box_mean<const D: usize, const G: usize>(
    n: &Perlin,
    lo: [f32; D],
    hi: [f32; D],
) -> (f32, [f32; G]) {
    if lo.iter().chain(&hi).any(|v| !v.is_finite()) {
        return (f32::NAN, [f32::NAN; G]);
    }
    let periods = Period::of::<D>(n.period());
    let ends = |e: usize| if lo[e] <= hi[e] { (lo[e], hi[e]) } else { (hi[e], lo[e]) };
    let means: [Axis; D] = core::array::from_fn(|e| {
        let (a, b) = ends(e);
        axis::<false>(n.fade(), periods[e], a, b)
    });
    let mut grad = [0.0f32; G];
    for (k, g) in grad.iter_mut().enumerate().take(D) {
        // Axis k's weights swapped for their derivatives.
        let (a, b) = ends(k);
        let mut axes = means;
        axes[k] = axis::<true>(n.fade(), periods[k], a, b);
        *g = contract(n.permutation(), &axes);
    }
    (contract(n.permutation(), &means), grad)
}

/// `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` over the axes (1 to 3 of them).
fn contract<const D: usize>(perm: &[u8; 256], axes: &[Axis; D]) -> f32 {
    let grads = &crate::grad::SINGLES;
    match axes.as_slice() {
        [x] => {
            // Σ g Ψ̂, and the runs have Ψ̂ = 0: the boundary points are everything.
            let g = &grads[0][0];
            let mut acc = 0.0f32;
            for p in x.points() {
                acc += p.psi * g[usize::from(perm[usize::from(p.residue)] & 31)];
            }
            acc
        }
        [x, y] => contract2(perm, [&grads[1][0], &grads[1][1]], x, y),
        [x, y, z] => contract3(perm, [&grads[2][0], &grads[2][1], &grads[2][2]], [x, y, z]),
        _ => f32::NAN, // only 1D to 3D boxes come here
    }
}

/// [`contract`] in 2D, the hash of lattice point `(i, j)` being `P[P[i] + j]`.
fn contract2(perm: &[u8; 256], [gx, gy]: [&[f32; 32]; 2], x: &Axis, y: &Axis) -> f32 {
    let hash = |i: u8, j: u8| perm[usize::from(perm[usize::from(i)].wrapping_add(j))];
    let g = |table: &[f32; 32], h: u8| table[usize::from(h & 31)];
    // Boundary × boundary.
    let mut edges = 0.0f32;
    for px in x.points() {
        for py in y.points() {
            let h = hash(px.residue, py.residue);
            edges += g(gx, h) * (px.psi * py.w) + g(gy, h) * (px.w * py.psi);
        }
    }
    // Boundary in x × runs in y: Σ_j gx(P[a + j]) over a run is a window of the prefix sums
    // of gx(P[k]) in k (`LastAxis`).
    let mut by_x = 0.0f32;
    if has_runs(y) {
        let mut sums = LastAxis::EMPTY;
        sums.fill(perm, gx);
        for px in x.points() {
            by_x += px.psi * sums.runs(perm[usize::from(px.residue)], y);
        }
    }
    // Runs in x × boundary in y: every point of the run, directly.
    let by_y = over_runs(x, |i| {
        let mut sum = 0.0f32;
        for py in y.points() {
            sum += py.psi * g(gy, hash(i, py.residue));
        }
        sum
    });
    edges + by_x + by_y
}

/// `Σ_run weight · Σ_{i in run} f(i)` over an axis's runs, each run's residues in order.
#[inline(always)]
fn over_runs(axis: &Axis, mut f: impl FnMut(u8) -> f32) -> f32 {
    let mut total = 0.0f32;
    for run in &axis.runs {
        let (mut sum, mut i) = (0.0f32, run.start);
        for _ in 0..run.len {
            sum += f(i);
            i = i.wrapping_add(1);
        }
        total += run.weight * sum;
    }
    total
}

/// Whether an axis has interior points.
#[inline]
fn has_runs(a: &Axis) -> bool {
    a.runs.iter().any(|r| r.len > 0)
}

/// The prefix sums `S[k] = Σ_{q<k} g(P[q])` of one gradient component over the last hash
/// lookup, for runs along the last axis: `Σ_j g(P[a + j])` over a run is `S[end] − S[start]`.
/// The 2D and 3D components are ±½, ±1 or 0, so the sums are multiples of ½ below 256 (exact
/// in `f32`), and every component sums to zero over the 256 hashes, so over all 256 `q`: a run
/// that wraps past 255 is the same difference.
struct LastAxis([f32; 256]);

impl LastAxis {
    const EMPTY: Self = Self([0.0; 256]);

    /// Filled in place, for a component (one table on the stack, not a copy of it).
    #[inline]
    fn fill(&mut self, perm: &[u8; 256], g: &[f32; 32]) {
        let mut acc = 0.0f32;
        for (slot, &h) in self.0.iter_mut().zip(perm) {
            *slot = acc;
            acc += g[usize::from(h & 31)];
        }
    }

    /// `Σ_run weight · Σ_{j in run} g(P[a + j])` over the axis's runs.
    #[inline]
    fn runs(&self, a: u8, axis: &Axis) -> f32 {
        let at = |k: u8| self.0[usize::from(k)];
        let mut sum = 0.0f32;
        for run in &axis.runs {
            let from = a.wrapping_add(run.start);
            sum += run.weight * (at(from.wrapping_add(run.len)) - at(from));
        }
        sum
    }
}

/// [`contract`] in 3D, the hash of lattice point `(i, j, k)` being `P[P[P[i] + j] + k]`: the
/// seven combinations of boundary points and runs with a boundary point somewhere (runs have
/// `Ψ̂ = 0`, so three runs add nothing), each at a bounded cost ([`runs_in_z`],
/// [`runs_in_xy`], the others directly).
fn contract3(perm: &[u8; 256], [gx, gy, gz]: [&[f32; 32]; 3], [x, y, z]: [&Axis; 3]) -> f32 {
    let p = |i: u8| perm[usize::from(i)];
    let g = |table: &[f32; 32], h: u8| table[usize::from(h & 31)];
    let mut total = 0.0f32;
    // Boundary everywhere: at most 64 points.
    for px in x.points() {
        for py in y.points() {
            let a = p(p(px.residue).wrapping_add(py.residue));
            for pz in z.points() {
                let h = p(a.wrapping_add(pz.residue));
                total += g(gx, h) * (px.psi * py.w * pz.w)
                    + g(gy, h) * (px.w * py.psi * pz.w)
                    + g(gz, h) * (px.w * py.w * pz.psi);
            }
        }
    }
    if has_runs(z) {
        total += runs_in_z(perm, [gx, gy], [x, y, z]);
    }
    // Runs in y, the boundary of x and z: every point of the run, directly.
    for px in x.points() {
        let b = p(px.residue);
        total += over_runs(y, |j| {
            let (a, mut sum) = (p(b.wrapping_add(j)), 0.0f32);
            for pz in z.points() {
                let h = p(a.wrapping_add(pz.residue));
                sum += g(gx, h) * (px.psi * pz.w) + g(gz, h) * (px.w * pz.psi);
            }
            sum
        });
    }
    // Runs in x, the boundary of y and z: directly.
    total += over_runs(x, |i| {
        let (b, mut sum) = (p(i), 0.0f32);
        for py in y.points() {
            let a = p(b.wrapping_add(py.residue));
            for pz in z.points() {
                let h = p(a.wrapping_add(pz.residue));
                sum += g(gy, h) * (py.psi * pz.w) + g(gz, h) * (py.w * pz.psi);
            }
        }
        sum
    });
    if has_runs(x) && has_runs(y) {
        total += runs_in_xy(perm, gz, [x, y, z]);
    }
    total
}

/// [`contract3`]'s terms with runs in z: windows of the last lookup's prefix sums, next to the
/// boundary of x and y (two components) and to runs in y (x's `Ψ̂`) or in x (y's). One table
/// at a time, x's component then y's, and out of line: a small frame where stack is scarce.
#[inline(never)]
fn runs_in_z(perm: &[u8; 256], [gx, gy]: [&[f32; 32]; 2], [x, y, z]: [&Axis; 3]) -> f32 {
    let p = |i: u8| perm[usize::from(i)];
    let mut total = 0.0f32;
    let mut sums = LastAxis::EMPTY;
    sums.fill(perm, gx);
    for px in x.points() {
        let b = p(px.residue);
        for py in y.points() {
            total += (px.psi * py.w) * sums.runs(p(b.wrapping_add(py.residue)), z);
        }
        total += px.psi * over_runs(y, |j| sums.runs(p(b.wrapping_add(j)), z));
    }
    sums.fill(perm, gy);
    for px in x.points() {
        let b = p(px.residue);
        for py in y.points() {
            total += (px.w * py.psi) * sums.runs(p(b.wrapping_add(py.residue)), z);
        }
    }
    total += over_runs(x, |i| {
        let (b, mut sum) = (p(i), 0.0f32);
        for py in y.points() {
            sum += py.psi * sums.runs(p(b.wrapping_add(py.residue)), z);
        }
        sum
    });
    total
}

/// [`contract3`]'s terms with runs in x and y, next to the boundary of z: only z's `Ψ̂`. With
/// `m = P[i] + j` the point's hashes are `P[P[m] + k]`, so the boundary of z folds into one
/// value per `m`, `H(m) = Σ_k Ψ̂_z(k) gz(P[P[m] + k])`, and a run in y is a window of H's
/// prefix sums in `m`. These are not exact, so a window that wraps takes both pieces. Out of
/// line, as [`runs_in_z`].
#[inline(never)]
fn runs_in_xy(perm: &[u8; 256], gz: &[f32; 32], [x, y, z]: [&Axis; 3]) -> f32 {
    let p = |i: u8| perm[usize::from(i)];
    let mut prefix = [0.0f32; 257];
    let mut acc = 0.0f32;
    for (m, slot) in (0..=255u8).zip(prefix.iter_mut()) {
        *slot = acc;
        let a = p(m);
        for pz in z.points() {
            acc += pz.psi * gz[usize::from(p(a.wrapping_add(pz.residue)) & 31)];
        }
    }
    if let Some(last) = prefix.last_mut() {
        *last = acc;
    }
    let at = |k: usize| prefix.get(k).copied().unwrap_or(0.0);
    let window = |from: u8, len: u8| {
        let (from, end) = (usize::from(from), usize::from(from) + usize::from(len));
        if end <= 256 { at(end) - at(from) } else { (at(256) - at(from)) + at(end - 256) }
    };
    over_runs(x, |i| {
        let (b, mut sum) = (p(i), 0.0f32);
        for run in &y.runs {
            sum += run.weight * window(b.wrapping_add(run.start), run.len);
        }
        sum
    })
}
