//! The small-box contraction `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` over per-axis
//! lattice points and weights (docs/MATH.md §2), `D` = 2 to 4, for every element of a block:
//! the boxes crossing at most one lattice line per axis (3 points each), and the scalar core's
//! boxes of a few cells (`corners.rs`, up to 8 points per axis).

use core::ops::{Add, Mul};

use super::lanes::Simd;
use super::small_axis::AxisBlock;
use super::tables::Tables;

/// Table rows: one `Σ g_k Π Ŵ` per outer gradient component (at most 3, in 4D) and the mixed
/// sum in slot [`MIXED`].
const ROW: usize = 5;
const MIXED: usize = 4;

/// The hash chains of every lattice point of the boxes, as leaf gradient components: leaf
/// `((i₀·N + i₁)·N + i₂)…` for point `i_e` of axis `e`.
macro_rules! leaves {
    ($s:ident, $tables:ident, $leaves:ident, $idx:expr, $h:expr, ) => {{
        if let Some(leaf) = $leaves.get_mut($idx) {
            for (g, table) in leaf.iter_mut().zip(&$tables.grad) {
                *g = $s.grad_lookup(table, $h);
            }
        }
    }};
    ($s:ident, $tables:ident, $leaves:ident, $idx:expr, $h:expr, $ax:expr $(, $rest:expr)*) => {{
        let mut lattice = $s.u8_add($h, $ax.residue);
        for i in 0..$ax.points.min(N) {
            let h = $s.lookup(&$tables.perm, lattice);
            leaves!($s, $tables, $leaves, $idx * N + i, h, $($rest),*);
            lattice = $s.u8_add(lattice, $s.u8_splat(1));
        }
    }};
}

/// `row += (w, ψ) ⊗ sub` for a level `e` above the innermost: the outer components' sums by `w`,
/// and the mixed sum by `w` and, for component `e`, by `ψ`.
#[inline(always)]
fn accumulate<F: Copy + Add<Output = F> + Mul<Output = F>>(
    row: &mut [F; ROW],
    sub: &[F; ROW],
    w: F,
    psi: F,
    e: usize,
) {
    for (r, s) in row.iter_mut().zip(sub).take(e) {
        *r = *r + w * *s;
    }
    row[MIXED] = row[MIXED] + (w * sub[MIXED] + psi * sub[e]);
}

/// [`accumulate`] at the innermost level `e`, straight from a lattice point's gradient `g`.
#[inline(always)]
fn accumulate_leaf<F: Copy + Add<Output = F> + Mul<Output = F>, const D: usize>(
    row: &mut [F; ROW],
    g: &[F; D],
    w: F,
    psi: F,
    e: usize,
) {
    for (j, gj) in g.iter().enumerate() {
        if j < e {
            row[j] = row[j] + w * *gj;
        } else if j == e {
            row[MIXED] = row[MIXED] + psi * *gj;
        }
    }
}

/// The contraction for chunk `$k`, depth first: each level returns rows, for the axes below
/// it, `Σ g_j Π Ŵ` for every outer component `j` and the mixed sum `Σ_j g_j Ψ̂_j Π_{e≠j} Ŵ_e`,
/// `D` multiply-adds per lattice point, no division and no cancellation. Row 0 is the mean;
/// with `G > 0`, row `k + 1` is its derivative along axis `k`: the same sums with axis `k`'s
/// weights replaced by their derivatives (`$sl`), which each level computes for its own axis
/// from row 0 below it and carries up for the axes below it.
///
/// `$h` is the node's hash prefix. A one-chunk block (the scalar core) follows the hash chain
/// down the nest itself; wider blocks read the leaves computed once for all their chunks.
macro_rules! nest {
    // The innermost axis, straight from the leaves' gradients.
    ($s:ident, $tables:ident, $leaves:ident, $k:ident, $idx:expr, $h:expr, ($ax:expr, $sl:expr, $e:literal)) => {{
        let zero = $s.splat(0.0);
        let mut rows = [[zero; ROW]; 5];
        let mut lattice = $s.u8_add($h, $ax.residue);
        for (i, (w, psi)) in $ax.w.iter().zip(&$ax.psi).enumerate().take($ax.points) {
            let mut inline = [S::GradBytes::default(); D];
            let leaf = if S::CHUNKS == 1 {
                let h = $s.lookup(&$tables.perm, lattice);
                lattice = $s.u8_add(lattice, $s.u8_splat(1));
                // A loop, not `from_fn`: a closure's body is compiled outside the backend's
                // `#[target_feature]` function, and its lookups would not be inlined.
                for (bytes, table) in inline.iter_mut().zip(&$tables.grad) {
                    *bytes = $s.grad_lookup(table, h);
                }
                Some(&inline)
            } else {
                $leaves.get($idx * N + i)
            };
            if let Some(leaf) = leaf {
                let mut g = [zero; D];
                for (j, ((gj, bytes), table)) in g.iter_mut().zip(leaf).zip(&$tables.grad).enumerate() {
                    *gj = $s.grad_chunk(table, bytes, $k, crate::grad::integers::<D>(j));
                }
                accumulate_leaf(&mut rows[0], &g, w.as_ref()[$k], psi.as_ref()[$k], $e);
                if G > 0 {
                    // The slopes are read only here: without gradients they are not touched.
                    let (dw, dpsi) = ($sl.w[i].as_ref()[$k], $sl.psi[i].as_ref()[$k]);
                    accumulate_leaf(&mut rows[$e + 1], &g, dw, dpsi, $e);
                }
            }
        }
        rows
    }};
    ($s:ident, $tables:ident, $leaves:ident, $k:ident, $idx:expr, $h:expr, ($ax:expr, $sl:expr, $e:literal) $(, ($rest:expr, $rsl:expr, $re:literal))+) => {{
        let mut rows = [[$s.splat(0.0); ROW]; 5];
        let mut lattice = $s.u8_add($h, $ax.residue);
        for (i, (w, psi)) in $ax.w.iter().zip(&$ax.psi).enumerate().take($ax.points) {
            let h = if S::CHUNKS == 1 { $s.lookup(&$tables.perm, lattice) } else { lattice };
            lattice = $s.u8_add(lattice, $s.u8_splat(1));
            let subs = nest!($s, $tables, $leaves, $k, $idx * N + i, h $(, ($rest, $rsl, $re))+);
            let (w, psi) = (w.as_ref()[$k], psi.as_ref()[$k]);
            accumulate(&mut rows[0], &subs[0], w, psi, $e);
            if G > 0 {
                let (dw, dpsi) = ($sl.w[i].as_ref()[$k], $sl.psi[i].as_ref()[$k]);
                accumulate(&mut rows[$e + 1], &subs[0], dw, dpsi, $e);
                for r in $e + 2..=D {
                    accumulate(&mut rows[r], &subs[r], w, psi, $e);
                }
            }
        }
        rows
    }};
}

/// Chunk `k` of the contraction's results from its top rows.
#[inline(always)]
fn put<S: Simd, const D: usize, const G: usize>(
    out: &mut S::Block,
    grad: &mut [S::Block; D],
    k: usize,
    rows: &[[S::F; ROW]; 5],
) {
    out.as_mut()[k] = rows[0][MIXED];
    if G > 0 {
        for (g, row) in grad.iter_mut().zip(&rows[1..]) {
            g.as_mut()[k] = row[MIXED];
        }
    }
}

/// `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` over the lattice points of the axes, `D` = 2
/// to 4, for every element of a block, and with `G > 0` its derivative along each axis (the
/// same sum with that axis's weights from `slopes`); without, `slopes` is not read and the
/// derivatives are zero. `L` is the number of leaves, `N^D`. One nest per dimension, chosen
/// by `D` (so only that dimension's is compiled).
#[inline(always)]
pub(crate) fn contract<S: Simd, const D: usize, const N: usize, const L: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axes: &[AxisBlock<S, N>; D],
    slopes: &[AxisBlock<S, N>; D],
    chunks: usize,
) -> (S::Block, [S::Block; D]) {
    match D {
        2 => contract2::<S, D, N, L, G>(s, tables, axes, slopes, chunks),
        3 => contract3::<S, D, N, L, G>(s, tables, axes, slopes, chunks),
        _ => contract4::<S, D, N, L, G>(s, tables, axes, slopes, chunks),
    }
}

/// The contraction of one dimension: the leaves' gradients (computed once for all chunks on
/// blocks wider than one chunk), then the nest for each chunk.
macro_rules! contract_nest {
    ($name:ident, $n:literal, [$($ax:ident),+], [$($sl:ident),+], $(($a:ident, $s:ident, $e:literal)),+) => {
        #[inline(always)]
        #[allow(clippy::reversed_empty_ranges)]
        fn $name<S: Simd, const D: usize, const N: usize, const L: usize, const G: usize>(
            s: S,
            tables: &Tables<'_, S, D>,
            axes: &[AxisBlock<S, N>; D],
            slopes: &[AxisBlock<S, N>; D],
            chunks: usize,
        ) -> (S::Block, [S::Block; D]) {
            let mut out = s.block(s.splat(0.0));
            let mut grad = [out; D];
            let (Ok([$($ax),+]), Ok([$($sl),+])) = (<&[_; $n]>::try_from(axes.as_slice()), <&[_; $n]>::try_from(slopes.as_slice())) else {
                return (out, grad);
            };
            let mut leaves = [[S::GradBytes::default(); D]; L];
            let root = s.u8_splat(0);
            if S::CHUNKS > 1 {
                leaves!(s, tables, leaves, 0, root, $($ax),+);
            }
            for k in 0..chunks {
                let rows = nest!(s, tables, leaves, k, 0, root, $(($a, $s, $e)),+);
                put::<S, D, G>(&mut out, &mut grad, k, &rows);
            }
            (out, grad)
        }
    };
}

contract_nest!(contract2, 2, [x, y], [sx, sy], (x, sx, 0), (y, sy, 1));
contract_nest!(contract3, 3, [x, y, z], [sx, sy, sz], (x, sx, 0), (y, sy, 1), (z, sz, 2));
contract_nest!(contract4, 4, [x, y, z, w], [sx, sy, sz, sw], (x, sx, 0), (y, sy, 1), (z, sz, 2), (w, sw, 3));
