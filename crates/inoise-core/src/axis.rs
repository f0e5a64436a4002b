//! One axis of a box: the mean weight `Ŵ` and mean wavelet `Ψ̂` of every lattice point whose
//! support meets the interval, folded by residue mod 256 (DESIGN.md §2, §3).

use crate::fade::{CornerWeights, Fade};
use crate::lattice::split;

/// One lattice point's share of an axis: `Ŵ` and `Ψ̂` already divided by the box width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Weight {
    pub residue: u8,
    pub w: f64,
    pub psi: f64,
}

/// The lattice points strictly inside the interval, where `Ŵ = 1/width` and `Ψ̂ = 0`, folded
/// mod 256: every residue gets `base`, and the `extra_len` residues from `start` get `extra` more.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Interior {
    start: u8,
    extra_len: u8,
    base: f64,
    extra: f64,
}

impl Interior {
    const EMPTY: Self = Self {
        start: 0,
        extra_len: 0,
        base: 0.0,
        extra: 0.0,
    };

    /// Number of distinct residues this run touches.
    fn len(&self) -> usize {
        if self.base > 0.0 {
            256
        } else {
            usize::from(self.extra_len)
        }
    }
}

/// The weights of one axis of a box: up to four boundary points plus the folded interior.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct AxisWeights {
    edges: [Weight; 4],
    n_edges: u8,
    interior: Interior,
}

impl AxisWeights {
    #[inline(always)]
    fn one_cell(residue: u8, c: CornerWeights) -> Self {
        let lo = Weight {
            residue,
            w: c.w_lo,
            psi: c.psi_lo,
        };
        let hi = Weight {
            residue: residue.wrapping_add(1),
            w: c.w_hi,
            psi: c.psi_hi,
        };
        Self {
            edges: [lo, hi, lo, lo],
            n_edges: 2,
            interior: Interior::EMPTY,
        }
    }

    /// The mean weights over `[lo, hi]`, finite with `lo ≤ hi`.
    ///
    /// Pieces: `[ta, 1]` of cell `ia`, whole cells `ia+1 .. ib−1`, `[0, tb]` of cell `ib`, each
    /// averaged on its own and combined by length. Points `ia`, `ia+1`, `ib`, `ib+1` take the
    /// partial pieces (and the next whole cell); points `ia+2 ..= ib−1` have their whole support
    /// inside, so `∫w = 1` and `∫ψ = 0` exactly.
    pub(crate) fn mean(fade: Fade, lo: f64, hi: f64) -> Self {
        let a = split(lo);
        let b = split(hi);
        if a.cell == b.cell {
            // A degenerate axis takes the point weights themselves, not their (equal up to
            // rounding) mean over a zero-width piece.
            let c = if a.t == b.t {
                fade.at(a.t)
            } else {
                fade.mean(a.t, b.t)
            };
            return Self::one_cell(a.residue, c);
        }
        let span = b.cell - a.cell; // ≥ 1; rounds only past 2^53, where it no longer matters
        if span == f64::INFINITY {
            // Wider than f64 can count (only near ±f64::MAX): the boundary weighs ~1/span ≈ 0
            // and the interior is uniform over residues to within 256/span ≈ 1e-306.
            let interior = Interior {
                start: 0,
                extra_len: 0,
                base: 1.0 / 256.0,
                extra: 0.0,
            };
            return Self {
                edges: [Weight {
                    residue: 0,
                    w: 0.0,
                    psi: 0.0,
                }; 4],
                n_edges: 0,
                interior,
            };
        }
        let (la, lb) = (1.0 - a.t, b.t);
        let (ma, mb) = (fade.mean(a.t, 1.0), fade.mean(0.0, b.t));
        // Whole cells between the partial ones: the first lends its low-corner half to point
        // ia+1, the last its high-corner half to point ib.
        let whole = span >= 2.0;
        let full = if whole {
            fade.full_cell()
        } else {
            CornerWeights {
                w_lo: 0.0,
                w_hi: 0.0,
                psi_lo: 0.0,
                psi_hi: 0.0,
            }
        };
        let width = la + lb + (span - 1.0);
        let inv = 1.0 / width;
        let (ra, rb) = (a.residue, b.residue);
        let edges = [
            Weight {
                residue: ra,
                w: la * ma.w_lo * inv,
                psi: la * ma.psi_lo * inv,
            },
            Weight {
                residue: ra.wrapping_add(1),
                w: (la * ma.w_hi + full.w_lo) * inv,
                psi: (la * ma.psi_hi + full.psi_lo) * inv,
            },
            Weight {
                residue: rb,
                w: (lb * mb.w_lo + full.w_hi) * inv,
                psi: (lb * mb.psi_lo + full.psi_hi) * inv,
            },
            Weight {
                residue: rb.wrapping_add(1),
                w: lb * mb.w_hi * inv,
                psi: lb * mb.psi_hi * inv,
            },
        ];
        let interior = if span >= 3.0 {
            // span − 2 interior points from ia+2; their count mod 256 comes from the exact
            // residues, the number of whole periods from the (possibly rounded) span.
            let count = span - 2.0;
            let extra_len = rb.wrapping_sub(ra).wrapping_sub(2);
            let periods = libm::floor(count / 256.0);
            Interior {
                start: ra.wrapping_add(2),
                extra_len,
                base: periods * inv,
                extra: inv,
            }
        } else {
            Interior::EMPTY
        };
        Self {
            edges,
            n_edges: 4,
            interior,
        }
    }

    /// How many entries [`Self::for_each`] visits.
    #[inline]
    pub(crate) fn len(&self) -> usize {
        usize::from(self.n_edges) + self.interior.len()
    }

    /// The boundary points: the only ones with `Ψ̂ ≠ 0`.
    #[inline(always)]
    pub(crate) fn edges(&self) -> &[Weight] {
        self.edges.get(..usize::from(self.n_edges)).unwrap_or(&[])
    }

    /// Visits every entry: boundary points, then interior residues (`psi = 0`). Entries may
    /// repeat a residue; the sum over entries is what counts.
    #[inline(always)]
    pub(crate) fn for_each(&self, mut f: impl FnMut(Weight)) {
        for &e in self.edges() {
            f(e);
        }
        let run = self.interior;
        if run.base > 0.0 {
            for j in 0..=255u8 {
                let extra = if j < run.extra_len { run.extra } else { 0.0 };
                f(Weight {
                    residue: run.start.wrapping_add(j),
                    w: run.base + extra,
                    psi: 0.0,
                });
            }
        } else {
            for j in 0..run.extra_len {
                f(Weight {
                    residue: run.start.wrapping_add(j),
                    w: run.extra,
                    psi: 0.0,
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn totals(a: &AxisWeights) -> (f64, usize) {
        let (mut sum, mut n) = (0.0, 0);
        a.for_each(|e| {
            sum += e.w;
            n += 1;
        });
        (sum, n)
    }

    #[test]
    fn weights_are_a_partition_of_unity() {
        for fade in [Fade::Quintic, Fade::Cubic] {
            for (lo, hi) in [
                (0.25, 0.75),
                (0.5, 1.5),
                (0.5, 2.5),
                (0.5, 3.5),
                (-3.3, 700.1),
                (1e15, 1e15 + 1000.5),
                (-f64::MAX, f64::MAX),
                (-1e300, 1e300),
                (1.0 - f64::EPSILON / 2.0, 1.0 + f64::EPSILON),
            ] {
                let a = AxisWeights::mean(fade, lo, hi);
                let (sum, n) = totals(&a);
                assert!((sum - 1.0).abs() < 1e-13, "[{lo:e}, {hi:e}]: Σw = {sum}");
                assert_eq!(n, a.len());
                assert!(n <= 260);
            }
        }
    }

    #[test]
    fn interior_counts_fold_by_period() {
        // [0.5, 600.5]: interior points 2..=599, i.e. 598 = 2·256 + 86 points.
        let a = AxisWeights::mean(Fade::Quintic, 0.5, 600.5);
        let mut per_residue = [0.0f64; 256];
        a.for_each(|e| per_residue[usize::from(e.residue)] += e.w);
        let edge_residues: [usize; 4] = [0, 1, 600 % 256, 600 % 256 + 1];
        assert_eq!(
            a.edges()
                .iter()
                .map(|e| usize::from(e.residue))
                .collect::<std::vec::Vec<_>>(),
            edge_residues
        );
        let unit = 1.0 / 600.0;
        // Away from the edges: 3 (3, 259, 515) and 87 (87, 343, 599) occur three times, 90
        // (90, 346) and 255 (255, 511) twice.
        for (r, times) in [(3, 3.0), (87, 3.0), (90, 2.0), (255, 2.0)] {
            assert!(
                (per_residue[r] - times * unit).abs() < 1e-15,
                "residue {r}: {}",
                per_residue[r]
            );
        }
    }
}
