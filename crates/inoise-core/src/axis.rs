//! One axis of a box: the mean weight `Ŵ` and mean wavelet `Ψ̂` of every lattice point whose
//! support meets the interval, folded by residue mod the axis's period (docs/MATH.md §4, §5,
//! §8).

use crate::fade::{CornerWeights, Fade};
use crate::lattice::{Split, split};
use crate::period::Period;

/// One lattice point's share of an axis: `Ŵ` and `Ψ̂` already divided by the box width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Weight {
    pub residue: u8,
    pub w: f64,
    pub psi: f64,
}

/// The lattice points strictly inside the interval that are left after whole periods are
/// dropped: `len` consecutive residues from `start`, each with `Ŵ = weight`, `Ψ̂ = 0`.
///
/// Whole periods drop out exactly: for any fixed other coordinates, the noise integrates to
/// zero over a period along any axis, since every wavelet there integrates to zero and the
/// other components' gradients sum to zero over the 256 hash values (see `grad.rs`). So the
/// interior points of `N` whole periods contribute nothing, whatever `N`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Run {
    pub start: u8,
    pub len: u8,
    pub weight: f64,
}

impl Run {
    const EMPTY: Self = Self { start: 0, len: 0, weight: 0.0 };
}

/// The weights of one axis of a box: up to four boundary points plus the folded interior.
///
/// On the plain field (period 256) the interior is one run; whole periods add nothing. On a
/// shorter period `P` the interior's `q·P + m` points fold into every residue `q` times (the
/// `extra[0]` run over all `P` residues at weight `q / width`) and `m` residues once more,
/// which may wrap past `P − 1` (`run` up to the wrap, `extra[1]` from 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct AxisWeights {
    edges: Edges,
    run: Run,
    extra: [Run; 2],
}

/// The boundary points of an axis: none (a box wider than `f64` can count), the two corners
/// of one cell, the three points of an interval crossing one lattice line (merged so on
/// periodic fields, whose sums do not merge them), or the four points around the two ends
/// of a longer interval. Kept in four slots, the unused ones zero weights at residue 0, so
/// the windowed sums read all four in place ([`AxisWeights::padded_edges`]).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Edges {
    points: [Weight; 4],
    len: u8,
}

impl Edges {
    const UNUSED: Weight = Weight { residue: 0, w: 0.0, psi: 0.0 };
    const ZERO: Self = Self { points: [Self::UNUSED; 4], len: 0 };

    #[inline(always)]
    fn two(lo: Weight, hi: Weight) -> Self {
        Self { points: [lo, hi, Self::UNUSED, Self::UNUSED], len: 2 }
    }

    /// The four boundary points of an interval; on a periodic field crossing one line, the
    /// middle two (the same lattice point) merged. The plain field keeps four: its sums and
    /// kernels give the bits they always have.
    #[inline(always)]
    fn of(e: [Weight; 4], period: Period, span: f64) -> Self {
        if period == Period::PLAIN || span != 1.0 {
            return Self { points: e, len: 4 };
        }
        let [a, b, c, d] = e;
        let merged = Weight { residue: b.residue, w: b.w + c.w, psi: b.psi + c.psi };
        Self { points: [a, merged, d, Self::UNUSED], len: 3 }
    }

    #[inline(always)]
    fn as_slice(&self) -> &[Weight] {
        self.points.get(..usize::from(self.len)).unwrap_or(&self.points)
    }
}

/// A split coordinate's residue and that of the lattice point above it, mod the period.
#[inline(always)]
fn residues(period: Period, s: &Split) -> (u8, u8) {
    if period == Period::PLAIN {
        (s.residue, s.residue.wrapping_add(1))
    } else {
        let r = period.residue(s.cell);
        (r, period.add(r, 1))
    }
}

impl AxisWeights {
    #[inline(always)]
    fn one_cell((residue, above): (u8, u8), c: CornerWeights) -> Self {
        let lo = Weight { residue, w: c.w_lo, psi: c.psi_lo };
        let hi = Weight { residue: above, w: c.w_hi, psi: c.psi_hi };
        Self { edges: Edges::two(lo, hi), run: Run::EMPTY, extra: [Run::EMPTY; 2] }
    }

    /// No lattice point with any weight (boxes wider than `f64` can count, on the plain field).
    pub(crate) const NOTHING: Self = Self { edges: Edges::ZERO, run: Run::EMPTY, extra: [Run::EMPTY; 2] };

    /// The mean weights over `[lo, hi]`, finite with `lo ≤ hi`.
    ///
    /// Pieces: `[ta, 1]` of cell `ia`, whole cells `ia+1 .. ib−1`, `[0, tb]` of cell `ib`, each
    /// averaged on its own and combined by length. Points `ia`, `ia+1`, `ib`, `ib+1` take the
    /// partial pieces (and the next whole cell); points `ia+2 ..= ib−1` have their whole support
    /// inside, so `∫w = 1` and `∫ψ = 0` exactly.
    #[cfg(test)]
    pub(crate) fn mean(fade: Fade, lo: f64, hi: f64) -> Self {
        Self::mean_in(fade, Period::PLAIN, lo, hi)
    }

    /// [`Self::mean`] with the lattice taken mod `period`.
    pub(crate) fn mean_in(fade: Fade, period: Period, lo: f64, hi: f64) -> Self {
        let a = split(lo);
        let b = split(hi);
        if a.cell == b.cell {
            // A degenerate axis takes the point weights themselves, not their (equal up to
            // rounding) mean over a zero-width piece.
            let c = if a.t == b.t { fade.at(a.t) } else { fade.mean(a.t, b.t) };
            return Self::one_cell(residues(period, &a), c);
        }
        let span = b.cell - a.cell; // ≥ 1; rounds only past 2^53, where it no longer matters
        if span == f64::INFINITY {
            // Wider than f64 can count (only near ±f64::MAX): the boundary weighs ~1/span ≈ 0
            // and the rest is whole periods. On the plain field they contribute nothing (see
            // [`Run`]); on a shorter period every residue weighs 1/P.
            if period == Period::PLAIN {
                return Self::NOTHING;
            }
            let p = period.len();
            #[allow(clippy::cast_possible_truncation)]
            let all = Run { start: 0, len: p as u8, weight: 1.0 / f64::from(p) }; // p ≤ 255 here
            return Self { extra: [all, Run::EMPTY], ..Self::NOTHING };
        }
        let (la, lb) = (1.0 - a.t, b.t);
        let (ma, mb) = (fade.mean(a.t, 1.0), fade.mean(0.0, b.t));
        // Whole cells between the partial ones: the first lends its low-corner half to point
        // ia+1, the last its high-corner half to point ib.
        let whole = span >= 2.0;
        let full = if whole {
            fade.full_cell()
        } else {
            CornerWeights { w_lo: 0.0, w_hi: 0.0, psi_lo: 0.0, psi_hi: 0.0 }
        };
        let (ra, rb) = (residues(period, &a), residues(period, &b));
        let edges = Edges::of(Self::edges_of(ra, rb, la, lb, span, ma, mb, full), period, span);
        let inv = 1.0 / (la + lb + (span - 1.0));
        if span < 3.0 {
            return Self { edges, run: Run::EMPTY, extra: [Run::EMPTY; 2] };
        }
        if period == Period::PLAIN {
            // span − 2 interior points from ia+2; all but `count mod 256` of them make up whole
            // periods, and that remainder comes exactly from the residues.
            let run = Run {
                start: ra.0.wrapping_add(2),
                len: rb.0.wrapping_sub(ra.0).wrapping_sub(2),
                weight: inv,
            };
            return Self { edges, run, extra: [Run::EMPTY; 2] };
        }
        // n = span − 2 = q·P + m interior points from residue ia+2 (mod P).
        let p = period.len();
        let start = period.add(ra.0, 2);
        // (rb − ra − 2) mod P, from the residues, so it stays exact past 2^53.
        let m = period.add(rb.0, 2 * p - 2 - u16::from(ra.0));
        let q = ((span - 2.0) - f64::from(m)) / f64::from(p); // exact below 2^53
        let first = u16::from(m).min(p - u16::from(start));
        #[allow(clippy::cast_possible_truncation)] // all below P ≤ 255
        let (run, wrap, base) = (
            Run { start, len: first as u8, weight: inv },
            Run { start: 0, len: (u16::from(m) - first) as u8, weight: inv },
            Run { start: 0, len: if q > 0.0 { p as u8 } else { 0 }, weight: q * inv },
        );
        Self { edges, run, extra: [base, wrap] }
    }

    /// The derivatives of [`Self::mean`]'s weights for a shift of `[lo, hi]` (finite,
    /// `lo ≤ hi`): `(w(hi − L) − w(lo − L)) / (hi − lo)` for each lattice point `L`, computed as
    /// the same pieces' means of the weights' derivatives (no difference of end values), the
    /// point derivatives for a degenerate axis. Points whose support lies inside the interval
    /// have derivative 0, so there is no interior run.
    pub(crate) fn slope_in(fade: Fade, period: Period, lo: f64, hi: f64) -> Self {
        let a = split(lo);
        let b = split(hi);
        if a.cell == b.cell {
            let c = if a.t == b.t { fade.at_slope(a.t) } else { fade.mean_slope(a.t, b.t) };
            return Self::one_cell(residues(period, &a), c);
        }
        let span = b.cell - a.cell;
        if span == f64::INFINITY {
            // As in `mean`: the boundary weighs ~1/span ≈ 0.
            return Self::NOTHING;
        }
        let (la, lb) = (1.0 - a.t, b.t);
        let (ma, mb) = (fade.mean_slope(a.t, 1.0), fade.mean_slope(0.0, b.t));
        // A whole cell's integral of each weight's derivative: its change across the cell.
        let full = if span >= 2.0 {
            CornerWeights { w_lo: -1.0, w_hi: 1.0, psi_lo: 0.0, psi_hi: 0.0 }
        } else {
            CornerWeights { w_lo: 0.0, w_hi: 0.0, psi_lo: 0.0, psi_hi: 0.0 }
        };
        Self {
            edges: Edges::of(
                Self::edges_of(residues(period, &a), residues(period, &b), la, lb, span, ma, mb, full),
                period,
                span,
            ),
            run: Run::EMPTY,
            extra: [Run::EMPTY; 2],
        }
    }

    /// The four boundary points of an interval spanning `span ≥ 1` cells, from its partial
    /// pieces' corner means `ma` (over `[ta, 1]`, length `la`) and `mb` (over `[0, tb]`, length
    /// `lb`) and a whole cell's `full`, each divided by the width.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn edges_of(
        (ra, ra1): (u8, u8),
        (rb, rb1): (u8, u8),
        la: f64,
        lb: f64,
        span: f64,
        ma: CornerWeights,
        mb: CornerWeights,
        full: CornerWeights,
    ) -> [Weight; 4] {
        let width = la + lb + (span - 1.0);
        let inv = 1.0 / width;
        [
            Weight { residue: ra, w: la * ma.w_lo * inv, psi: la * ma.psi_lo * inv },
            Weight {
                residue: ra1,
                w: (la * ma.w_hi + full.w_lo) * inv,
                psi: (la * ma.psi_hi + full.psi_lo) * inv,
            },
            Weight {
                residue: rb,
                w: (lb * mb.w_lo + full.w_hi) * inv,
                psi: (lb * mb.psi_lo + full.psi_hi) * inv,
            },
            Weight { residue: rb1, w: lb * mb.w_hi * inv, psi: lb * mb.psi_hi * inv },
        ]
    }

    /// How many entries [`Self::for_each`] visits.
    #[inline]
    pub(crate) fn len(&self) -> usize {
        self.runs().iter().fold(self.edges().len(), |n, r| n + usize::from(r.len))
    }

    /// The boundary points: the only ones with `Ψ̂ ≠ 0`.
    #[inline(always)]
    pub(crate) fn edges(&self) -> &[Weight] {
        self.edges.as_slice()
    }

    /// [`Self::edges`] padded to four with zero weights at residue 0.
    #[inline(always)]
    pub(crate) fn padded_edges(&self) -> &[Weight; 4] {
        &self.edges.points
    }

    /// The interior points left after whole periods, on the plain field: the one run there
    /// is (the prefix-sum tables, built for the plain field only, read just this one).
    #[inline(always)]
    pub(crate) fn run(&self) -> Run {
        self.run
    }

    /// Every run of the interior: [`Self::run`], then on a shorter period the whole periods'
    /// run over all residues and the part of the remainder that wrapped past the period.
    #[inline(always)]
    pub(crate) fn runs(&self) -> [Run; 3] {
        [self.run, self.extra[0], self.extra[1]]
    }

    /// Visits every entry: boundary points, then the run (`psi = 0`). Entries may repeat a
    /// residue; the sum over entries is what counts.
    #[inline(always)]
    pub(crate) fn for_each(&self, mut f: impl FnMut(Weight)) {
        for &e in self.edges() {
            f(e);
        }
        for run in self.runs() {
            let mut residue = run.start;
            for _ in 0..run.len {
                f(Weight { residue, w: run.weight, psi: 0.0 });
                residue = residue.wrapping_add(1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn total_weight(a: &AxisWeights) -> (f64, usize) {
        let (mut sum, mut n) = (0.0, 0);
        a.for_each(|e| {
            sum += e.w;
            n += 1;
        });
        (sum, n)
    }

    #[test]
    fn weights_and_dropped_periods_make_a_partition_of_unity() {
        // Σ_L ∫w(x − L) = width; whole periods of interior points (weight 1/width each) are
        // left out, so Σ Ŵ = 1 − 256·N/width with N = floor((span − 2) / 256).
        for fade in [Fade::Quintic, Fade::Cubic] {
            for (lo, hi) in [
                (0.25, 0.75),
                (0.5, 1.5),
                (0.5, 2.5),
                (0.5, 3.5),
                (-3.3, 700.1),
                (1e15, 1e15 + 1000.5),
                (1.0 - f64::EPSILON / 2.0, 1.0 + f64::EPSILON),
            ] {
                let a = AxisWeights::mean(fade, lo, hi);
                let (sum, n) = total_weight(&a);
                let span = libm::floor(hi) - libm::floor(lo);
                let periods = if span >= 2.0 { libm::floor((span - 2.0) / 256.0) } else { 0.0 };
                let want = 1.0 - 256.0 * periods / (hi - lo);
                assert!((sum - want).abs() < 1e-13, "[{lo:e}, {hi:e}]: Σw = {sum}, want {want}");
                assert_eq!(n, a.len());
                assert!(n <= 259);
            }
        }
    }

    #[test]
    fn the_run_is_what_whole_periods_leave() {
        // [0.5, 600.5]: interior points 2..=599, 598 = 2·256 + 86 of them: the run is the 86
        // residues 2..=87, each once, at 1/600.
        let a = AxisWeights::mean(Fade::Quintic, 0.5, 600.5);
        assert_eq!(a.run(), Run { start: 2, len: 86, weight: 1.0 / 600.0 });
        let edge_residues: std::vec::Vec<u8> = a.edges().iter().map(|e| e.residue).collect();
        assert_eq!(edge_residues, [0, 1, 88, 89]);
        // The whole range is all whole periods and a negligible boundary.
        assert_eq!(AxisWeights::mean(Fade::Quintic, -f64::MAX, f64::MAX).len(), 0);
    }
}
