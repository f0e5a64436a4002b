//! Box means on lanes (used for 2D), for boxes that cross at most one lattice line per axis
//! (most pixel footprints): per-axis weights in SIMD, then the contraction over the 3 lattice
//! points per axis in SIMD with the hash chains one lane at a time. Lanes with larger boxes, huge or
//! non-finite coordinates take the scalar core; no lane affects another.

use crate::lane::{fix_lanes, gather_gradients, lane_f64, residues, Lane};
use inoise_core::{Fade, Perlin};

/// Mean corner weights over `[u0, u1]` in local cell coordinates: the lane twin of the core's
/// divided differences (`s_k = Σ u0^m u1^(k−m)`, non-negative terms, two chains).
#[inline(always)]
fn mean<L: Lane>(fade: Fade, u0: L, u1: L) -> [L; 4] {
    let s1 = u1 + u0;
    let (p2, q2) = (u0 * u0, u1 * u1);
    let p3 = p2 * u0;
    let s2 = q2 + u0 * s1;
    let s3 = (q2 + p2) * s1;
    let s4 = q2 * s2 + p3 * s1;
    let (f, tf) = match fade {
        Fade::Quintic => {
            let p4 = p2 * p2;
            let s5 = q2 * s3 + p4 * s1;
            let s6 = q2 * s4 + p4 * u0 * s1;
            (
                L::splat(2.5) * s3 - L::splat(3.0) * s4 + s5,
                L::splat(2.0) * s4 - L::splat(2.5) * s5 + L::splat(6.0 / 7.0) * s6,
            )
        }
        Fade::Cubic => (s2 - L::splat(0.5) * s3, L::splat(0.75) * s3 - L::splat(0.4) * s4),
    };
    let t = L::splat(0.5) * s1;
    [L::splat(1.0) - f, f, t - tf, tf - f]
}

/// [`mean`] over `[0, u]`, where `s_k = u^k`: the same values, fewer operations (the core's
/// `Fade::mean_from_zero`).
#[inline(always)]
fn mean_from_zero<L: Lane>(fade: Fade, u: L) -> [L; 4] {
    let (u2, s) = (u * u, L::splat);
    let u3 = u2 * u;
    let (f, tf) = match fade {
        Fade::Quintic => {
            (u3 * (s(2.5) + u * (u - s(3.0))), u3 * u * (s(2.0) + u * (s(6.0 / 7.0) * u - s(2.5))))
        }
        Fade::Cubic => (u2 * (s(1.0) - s(0.5) * u), u3 * (s(0.75) - s(0.4) * u)),
    };
    [s(1.0) - f, f, s(0.5) * u - tf, tf - f]
}

/// One axis of a box per lane: the mean weights `Ŵ`, `Ψ̂` of the lattice points `cell`,
/// `cell + 1`, `cell + 2`, and the lanes (bits of `ok`) for which they are the whole story:
/// small finite coordinates crossing at most one lattice line.
pub(crate) struct AxisLanes<L> {
    pub w: [L; 3],
    pub psi: [L; 3],
    pub cell: L,
    pub ok: u32,
}

/// [`AxisLanes`] of the interval between `lo` and `hi` (either order).
#[inline(always)]
pub(crate) fn axis_weights<L: Lane>(fade: Fade, lo: L, hi: L) -> AxisLanes<L> {
    let (zero, one) = (L::splat(0.0), L::splat(1.0));
    let (a, b) = (lo.min(hi), lo.max(hi));
    let (ca, cb) = (a.floor_small(), b.floor_small());
    let (ta, tb) = (a - ca, b - cb);
    let span = cb - ca;
    // Crossing two or more lines: the scalar core.
    let ok = lo.small_mask() & hi.small_mask() & span.le_mask(one);
    // Inside one cell: the piece [ta, tb]; across one line: [ta, 1] and [0, tb].
    let u = L::select_eq(span, zero, tb, one);
    let ub = L::select_eq(span, zero, zero, tb);
    let (la, lb) = (u - ta, ub);
    let width = la + lb;
    // One division, not two (a vector division costs as much as the rest of the axis), and
    // not through `1 / width`, which overflows for subnormal widths.
    let fb = L::select_gt(width, zero, lb.div(width), zero);
    let fa = one - fb;
    let ma = mean(fade, ta, u);
    let mb = mean_from_zero(fade, ub);
    AxisLanes {
        w: [fa * ma[0], fa * ma[1] + fb * mb[0], fb * mb[1]],
        psi: [fa * ma[2], fa * ma[3] + fb * mb[2], fb * mb[3]],
        cell: ca,
        ok,
    }
}

/// The box mean of dimension `D`, one box per lane. `scalar` is the core's box mean.
#[inline(always)]
pub(crate) fn box_mean<L: Lane, const D: usize>(
    perlin: &Perlin,
    lo: [L; D],
    hi: [L; D],
    grad: impl Fn(u8) -> [f64; D],
    scalar: impl Fn([f64; D], [f64; D]) -> f64,
) -> L {
    let mut ok = u32::MAX;
    let mut w = [[L::splat(0.0); 3]; D];
    let mut psi = [[L::splat(0.0); 3]; D];
    let mut res = [[0u8; 16]; D];
    for e in 0..D {
        let axis = axis_weights(perlin.fade(), lo[e], hi[e]);
        (w[e], psi[e], res[e]) = (axis.w, axis.psi, residues(axis.cell));
        ok &= axis.ok;
    }
    let value = contract(perlin.permutation(), &w, &psi, &res, grad);
    fix_lanes(value, ok, |lane| {
        let (l, h) = (lo.map(L::to_array), hi.map(L::to_array));
        scalar(
            core::array::from_fn(|e| lane_f64::<L>(&l[e], lane)),
            core::array::from_fn(|e| lane_f64::<L>(&h[e], lane)),
        )
    })
}

/// Rows as in the core's sums: `[Σ g_k Π Ŵ for outer k…, mixed]`, the mixed one in slot 4.
const MIXED: usize = 4;

/// `Σ_L Σ_k g_k Ψ̂_k Π_{e≠k} Ŵ_e` over 3 lattice points per axis, all lanes at once.
#[inline(always)]
fn contract<L: Lane, const D: usize>(
    perm: &[u8; 256],
    w: &[[L; 3]; D],
    psi: &[[L; 3]; D],
    res: &[[u8; 16]; D],
    grad: impl Fn(u8) -> [f64; D],
) -> L {
    // Leaves in order with the last axis fastest: 3^D of them (used for D ≤ 2, so ≤ 9; the
    // arrays allow 3D).
    let leaves = 3usize.pow(D as u32);
    let g = gather_gradients::<L, D, 3, 27>(perm, res, grad);
    let zero = L::splat(0.0);
    let mut rows = [[zero; 5]; 27];
    for (row, gc) in rows.iter_mut().zip(&g).take(leaves) {
        for (r, gk) in row.iter_mut().zip(gc) {
            *r = L::from_array(*gk);
        }
    }
    let mut n = leaves;
    for e in (0..D).rev() {
        n /= 3;
        for j in 0..n {
            let mut out = [zero; 5];
            for i in 0..3 {
                let sub = rows[3 * j + i];
                for k in 0..e {
                    out[k] = out[k] + w[e][i] * sub[k];
                }
                out[MIXED] = out[MIXED] + w[e][i] * sub[MIXED] + psi[e][i] * sub[e];
            }
            rows[j] = out;
        }
    }
    rows[0][MIXED]
}
