//! The small-box kernel: boxes whose every axis touches at most `N` consecutive lattice points
//! (mod 256), summed in nested loops (one per axis, written out by a macro). `N = 3` is a box
//! crossing at most one lattice line per axis, as most pixel footprints do; `N = 8` covers
//! boxes of a few cells.
//!
//! Each loop level returns a row like those of [`crate::sum`]'s tables: for the axes
//! below it, `Σ g_k Π Ŵ` for every outer component `k` and the mixed sum
//! `Σ_k g_k Ψ̂_k Π_{e≠k} Ŵ_e`. That costs `D` multiply-adds per lattice point, the same as
//! a point sample's `g·(p − L)`, with no division and no cancellation.

use crate::axis::AxisWeights;
use crate::fade::Fade;
use crate::lattice::split;
use crate::sum::{Grad, Row, MIXED, ROW};

/// Up to `N` consecutive lattice points `residue, residue+1, …` (mod 256) of one axis of a
/// box, with their mean weights `w` and mean wavelets `psi`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Corners<const N: usize> {
    residue: u8,
    n: usize,
    w: [f64; N],
    psi: [f64; N],
}

impl<const N: usize> Corners<N> {
    pub(crate) const EMPTY: Self = Self { residue: 0, n: 0, w: [0.0; N], psi: [0.0; N] };

    #[inline(always)]
    fn len(&self) -> usize {
        self.n.min(N)
    }

    /// The axis as consecutive residues from its first lattice point, if they fit in `N`.
    /// Entries are placed by residue, so points a whole period apart (whose gradients are the
    /// same) share a slot.
    pub(crate) fn from_axis(axis: &AxisWeights) -> Option<Self> {
        if axis.len() > 4 + N {
            return None; // more residues than slots, even if some coincide mod 256
        }
        let first = axis.edges().first().map_or(0, |e| e.residue);
        let mut out = Self { residue: first, ..Self::EMPTY };
        let mut fits = true;
        axis.for_each(|e| {
            let slot = usize::from(e.residue.wrapping_sub(first));
            if let (Some(w), Some(psi)) = (out.w.get_mut(slot), out.psi.get_mut(slot)) {
                *w += e.w;
                *psi += e.psi;
                out.n = out.n.max(slot + 1);
            } else {
                fits = false;
            }
        });
        fits.then_some(out)
    }
}

impl Corners<3> {
    /// The axis `[lo, hi]` (finite, `lo ≤ hi`) if it crosses at most one lattice line.
    ///
    /// Inside one cell it is the two corners' means over `[ta, tb]` (the point weights when
    /// `lo == hi`); across one line, the pieces `[ta, 1]` and `[0, tb]` weighted by length,
    /// the shared lattice point taking a share from each.
    #[inline(always)]
    pub(crate) fn small_box(fade: Fade, lo: f64, hi: f64) -> Option<Self> {
        let a = split(lo);
        let b = split(hi);
        if a.cell == b.cell {
            let m = if a.t == b.t { fade.at(a.t) } else { fade.mean(a.t, b.t) };
            return Some(Self {
                residue: a.residue,
                n: 2,
                w: [m.w_lo, m.w_hi, 0.0],
                psi: [m.psi_lo, m.psi_hi, 0.0],
            });
        }
        if b.cell - a.cell != 1.0 {
            return None;
        }
        let (la, lb) = (1.0 - a.t, b.t);
        let inv = 1.0 / (la + lb);
        let (fa, fb) = (la * inv, lb * inv);
        let (ma, mb) = (fade.mean(a.t, 1.0), fade.mean_from_zero(b.t));
        Some(Self {
            residue: a.residue,
            n: 3,
            w: [fa * ma.w_lo, fa * ma.w_hi + fb * mb.w_lo, fb * mb.w_hi],
            psi: [fa * ma.psi_lo, fa * ma.psi_hi + fb * mb.psi_lo, fb * mb.psi_hi],
        })
    }
}

/// One loop per axis. `$h` is the hash prefix; each `($ax, $e)` is an axis and its index.
macro_rules! nest {
    ($perm:ident, $grad:ident, $h:expr, ) => {{
        let mut row: Row = [0.0; ROW];
        for (r, g) in row.iter_mut().zip($grad($h)) {
            *r = g;
        }
        row
    }};
    ($perm:ident, $grad:ident, $h:expr, ($ax:ident, $e:literal) $(, ($rest:ident, $re:literal))*) => {{
        let mut row: Row = [0.0; ROW];
        let mut lattice = u8::wrapping_add($h, $ax.residue);
        for i in 0..$ax.len() {
            let h = $perm[usize::from(lattice)];
            lattice = lattice.wrapping_add(1);
            let sub = nest!($perm, $grad, h, $(($rest, $re)),*);
            let (w, psi) = ($ax.w[i], $ax.psi[i]);
            for k in 0..$e {
                row[k] += w * sub[k];
            }
            row[MIXED] += w * sub[MIXED] + psi * sub[$e];
        }
        row
    }};
}

/// `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` over the given lattice points, `D = 1..=4`.
#[inline(always)]
#[allow(clippy::reversed_empty_ranges)]
pub(crate) fn corner_sum<const D: usize, const N: usize>(
    perm: &[u8; 256],
    axes: &[Corners<N>; D],
    grad: impl Grad<D>,
) -> f64 {
    let row = match axes.as_slice() {
        // 1D needs no weights, only `Σ g Ψ̂` (an unused third point has `Ψ̂ = 0`).
        [x] => {
            let mut row: Row = [0.0; ROW];
            let mut lattice = x.residue;
            for psi in x.psi {
                row[MIXED] += psi * grad(perm[usize::from(lattice)])[0];
                lattice = lattice.wrapping_add(1);
            }
            row
        }
        [x, y] => nest!(perm, grad, 0, (x, 0), (y, 1)),
        [x, y, z] => nest!(perm, grad, 0, (x, 0), (y, 1), (z, 2)),
        [x, y, z, w] => nest!(perm, grad, 0, (x, 0), (y, 1), (z, 2), (w, 3)),
        _ => [f64::NAN; ROW],
    };
    row[MIXED]
}
