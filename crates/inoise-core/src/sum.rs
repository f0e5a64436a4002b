//! The box mean as a contraction of per-axis weights with the lattice gradients:
//! `Σ_L Σ_k g_k(L) · Ψ̂_k(L_k) · Π_{e≠k} Ŵ_e(L_e)` (docs/MATH.md §2).

use crate::axis::{AxisWeights, Run, Weight};

/// A dimension's gradient set, indexed by the final hash. Passed as a function item (a
/// zero-sized type), so every kernel is monomorphised with its gradients inlined.
pub(crate) trait Grad<const D: usize>: Fn(u8) -> [f64; D] + Copy {}
impl<const D: usize, F: Fn(u8) -> [f64; D] + Copy> Grad<D> for F {}

/// Widest table row: one pure-`Ŵ` sum per outer gradient component (≤ 3 in 4D, padded to
/// 4) plus the mixed sum in slot [`MIXED`].
pub(crate) const ROW: usize = 5;
pub(crate) const MIXED: usize = 4;
pub(crate) type Row = [f64; ROW];
type Table = [Row; 256];

/// Contracts the axes by whichever of the two strategies is cheaper for these sizes.
pub(crate) fn contract<const D: usize>(perm: &[u8; 256], axes: &[AxisWeights; D], grad: impl Grad<D>) -> f64 {
    if let [axis] = axes.as_slice() {
        // 1D: `Σ g Ψ̂`, and the interior run has `Ψ̂ = 0`: the edges are everything.
        return axis.edges().iter().map(|e| e.psi * grad(perm[usize::from(e.residue)])[0]).sum();
    }
    let (direct, windowed) = estimates(axes);
    if direct <= windowed { direct_sum(perm, axes, grad) } else { windowed_sum(perm, axes, grad) }
}

/// Rough costs of [`direct_sum`] and [`windowed_sum`] in one unit, from the benches: a leaf
/// of the recursive walk costs about 16·D of it; the windowed levels about 7·D per row, 256
/// rows per level.
pub(crate) fn estimates<const D: usize>(axes: &[AxisWeights; D]) -> (usize, usize) {
    let direct = axes.iter().fold(16 * D, |acc, a| acc.saturating_mul(a.len()));
    (direct, 256 * 7 * D * D)
}

/// Nested loops over every combination of entries: cost `Π len`, best for small boxes.
pub(crate) fn direct_sum<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
) -> f64 {
    let mut acc = 0.0;
    walk(perm, axes, grad, 0, 0, 1.0, [0.0; D], &mut acc);
    acc
}

/// Depth-first over axes. `pure_w` is `Π Ŵ` of the axes so far and `mixed[k]` is
/// `Ψ̂_k Π_{e≠k} Ŵ_e` over them; at the leaf the gradient is dotted with `mixed`.
#[allow(clippy::too_many_arguments)]
fn walk<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
    depth: usize,
    hash: u8,
    pure_w: f64,
    mixed: [f64; D],
    acc: &mut f64,
) {
    let Some(axis) = axes.get(depth) else {
        let g = grad(hash);
        *acc += g.iter().zip(&mixed).map(|(g, m)| g * m).sum::<f64>();
        return;
    };
    axis.for_each(|e| {
        let next = perm[usize::from(hash.wrapping_add(e.residue))];
        let mut m = mixed;
        for v in m.iter_mut().take(depth) {
            *v *= e.w;
        }
        if let Some(v) = m.get_mut(depth) {
            *v = pure_w * e.psi;
        }
        walk(perm, axes, grad, depth + 1, next, pure_w * e.w, m, acc);
    });
}

/// Innermost axis first, one table row per hash prefix (256 of them). Row `A` at level `e`
/// holds, for the axes `e..D` below prefix `A`, the sums `Σ g_k Π Ŵ` for each outer component
/// `k < e` and the mixed sum `Σ_{k≥e} g_k Ψ̂_k Π_{j≠k} Ŵ_j`.
///
/// An axis's interior run needs the rows below at `P[A + start + j]` for `j < len`: prefix
/// sums of the rows below in the order `P[0], P[1], …` make that one window. Every component
/// of every row sums to zero over all 256 prefixes (each is a combination of gradient sums
/// over a whole period, `grad.rs`), so a window may wrap: it is `prefix[end] − prefix[start]`
/// with `end = start + len mod 256`. Each level costs 256 rows of (edges + 1 window) whatever
/// the box, so the cost of any box is bounded by a constant.
///
/// Out of line, so that its tables are not in the frame of [`contract`] on the direct path.
#[inline(never)]
pub(crate) fn windowed_sum<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
) -> f64 {
    if let [x, y] = axes.as_slice() {
        return windowed_sum2(perm, x, y, grad);
    }
    // Where stack is scarce, 3D and 4D within a few KiB rather than 51, at a higher cost
    // (docs/EMBEDDED.md).
    #[cfg(target_os = "none")]
    if let [x, y, z] = axes.as_slice() {
        return windowed_sum3(perm, x, y, z, grad);
    }
    #[cfg(target_os = "none")]
    if let [x, y, z, w] = axes.as_slice() {
        return windowed_sum4(perm, [x, y, z, w], grad);
    }
    windowed_tables(perm, axes, grad)
}

/// [`windowed_sum`] keeping every level's rows and prefix sums in tables (40 KB of stack).
pub(crate) fn windowed_tables<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
) -> f64 {
    // Level D is the gradients themselves (read through `grad`, not tabulated). Each level
    // below is computed in hash order, `a = P[0], P[1], …`, so the prefix sums the next level's
    // windows need accumulate in the same pass; tables alternate between two pairs of
    // buffers, swapped by reference.
    let leaf = |h: u8| leaf_row(grad(h));
    let (mut buf_a, mut buf_b): (Table, Table) = ([[0.0; ROW]; 256], [[0.0; ROW]; 256]);
    let (mut pre_a, mut pre_b): (Table, Table) = ([[0.0; ROW]; 256], [[0.0; ROW]; 256]);
    let (mut below, mut level) = (&mut buf_a, &mut buf_b);
    let (mut prefix, mut next_prefix) = (&mut pre_a, &mut pre_b);
    for (e, axis) in axes.iter().enumerate().rev() {
        let top = e + 1 == D;
        // A copy: read through a reference, the edges would be loaded again after every
        // store to the tables.
        let (edges, runs) = (*padded_edges(axis), axis.runs());
        macro_rules! step {
            ($e:literal) => {{
                if top {
                    prefix_in_hash_order::<$e>(perm, leaf, prefix);
                }
                if $e == 0 {
                    return if top {
                        level_row::<0>(perm, &edges, &runs, 0, leaf, |i| prefix[usize::from(i)])[MIXED]
                    } else {
                        level_row::<0>(perm, &edges, &runs, 0, |h| below[usize::from(h)], |i| prefix[usize::from(i)])
                            [MIXED]
                    };
                }
                let mut acc = [0.0; ROW];
                for (&a, p) in perm.iter().zip(next_prefix.iter_mut()) {
                    let row = if top {
                        level_row::<$e>(perm, &edges, &runs, a, leaf, |i| prefix[usize::from(i)])
                    } else {
                        level_row::<$e>(perm, &edges, &runs, a, |h| below[usize::from(h)], |i| prefix[usize::from(i)])
                    };
                    level[usize::from(a)] = row;
                    // The next level (`$e − 1`) reads components `k < $e − 1` and the mixed one.
                    *p = acc;
                    for k in 0..usize::saturating_sub($e, 1) {
                        acc[k] += row[k];
                    }
                    acc[MIXED] += row[MIXED];
                }
            }};
        }
        match e {
            0 => step!(0),
            1 => step!(1),
            2 => step!(2),
            _ => step!(3),
        }
        core::mem::swap(&mut below, &mut level);
        core::mem::swap(&mut prefix, &mut next_prefix);
    }
    0.0
}

/// [`windowed_tables`] in 2D in under 1.5 KiB of stack, to the same bits: the leaves' prefix sums, of
/// the one component the top level reads, in `f32`, which holds them exactly (each gradient
/// component is a multiple of ½ of magnitude at most 1, so every partial sum of at most 256 is
/// a multiple of ½ below 2⁹); the last level needs only one row, so of the top level's rows it
/// needs the four its edges name, computed again, and its prefix sums at the at most six
/// window ends its runs name, recorded in the one pass over the rows in hash order.
fn windowed_sum2<const D: usize>(
    perm: &[u8; 256],
    x: &AxisWeights,
    y: &AxisWeights,
    grad: impl Grad<D>,
) -> f64 {
    let leaf = |h: u8| leaf_row(grad(h));
    let (edges_y, runs_y) = (padded_edges(y), y.runs());
    let mut leaves = [0.0f32; 256];
    let mut acc = 0.0;
    for (p, &h) in leaves.iter_mut().zip(perm) {
        // Exact: see above.
        #[allow(clippy::cast_possible_truncation)]
        {
            *p = acc as f32;
        }
        acc += leaf(h)[0];
    }
    // The leaves' mixed component is zero: their prefix rows hold component 0 alone.
    let leaf_prefix = |i: u8| {
        let mut row = [0.0; ROW];
        row[0] = f64::from(leaves[usize::from(i)]);
        row
    };
    let top = |a: u8| level_row::<1>(perm, edges_y, &runs_y, a, leaf, leaf_prefix);
    last_level(perm, padded_edges(x), &x.runs(), top, |a| top(a)[MIXED])
}

/// [`windowed_tables`] in 3D in under 2 KiB of stack, to the same bits, for targets where stack
/// is scarce (on others the tables are faster). As [`windowed_sum2`], but one level deeper:
///
/// - the leaves' prefix sums of the two components the top level reads, as `i8`: each is an
///   integer in [−96, 96] (a 3D gradient component is +1 at at most 96 of the 256 hash values
///   of a permutation, −1 at as many, 0 at the rest; `grad.rs`), so the table's `f64` sums
///   come back exactly;
/// - the top level's rows are computed where they are read, not kept;
/// - of the middle level's prefix sums in hash order, the mixed component, which its windows
///   read at every offset, is kept at every [`STRIDE`]-th one and completed from the top
///   level's rows in between; component 0, which only the last level's four edges read, is
///   recorded at the at most 24 window ends those edges name;
/// - the middle level's rows are computed in hash order once, for the last level's window
///   ends, and again at its four edges.
///
/// Each sum adds the same terms in the same order as the tables do, so the bits are theirs.
#[cfg_attr(not(any(target_os = "none", test)), allow(dead_code))]
#[inline(never)]
pub(crate) fn windowed_sum3<const D: usize>(
    perm: &[u8; 256],
    x: &AxisWeights,
    y: &AxisWeights,
    z: &AxisWeights,
    grad: impl Grad<D>,
) -> f64 {
    let leaf = |h: u8| leaf_row(grad(h));
    let mut leaves = [[0i8; 2]; 256];
    let mut acc = [0.0; 2];
    for (p, &h) in leaves.iter_mut().zip(perm) {
        // Exact: see above.
        #[allow(clippy::cast_possible_truncation)]
        {
            *p = acc.map(|a| a as i8);
        }
        let g = leaf(h);
        acc[0] += g[0];
        acc[1] += g[1];
    }
    // The leaves' mixed component is zero, and the top level reads components 0 and 1.
    let leaf_prefix = |i: u8| {
        let [a, b] = leaves[usize::from(i)];
        let mut row = [0.0; ROW];
        row[0] = f64::from(a);
        row[1] = f64::from(b);
        row
    };
    let (edges_z, runs_z) = (padded_edges(z), z.runs());
    let top = |a: u8| level_row::<2>(perm, edges_z, &runs_z, a, leaf, leaf_prefix);
    // Its mixed component alone, the same operations: the leaves' prefix sums of the mixed
    // component are zero, and the others are not read.
    let top_mixed = |a: u8| level_row::<2>(perm, edges_z, &runs_z, a, leaf, |_| [0.0; ROW])[MIXED];

    // The window ends of the middle level's rows at the last level's edges, and its own.
    let (edges_y, runs_y) = (padded_edges(y), y.runs());
    let (edges_x, runs_x) = (padded_edges(x), x.runs());
    let mut ends0 = [None::<u8>; 24];
    let mut slots = ends0.iter_mut();
    for e in edges_x {
        let h = perm[usize::from(e.residue)];
        for run in runs_y.iter().filter(|r| r.len > 0) {
            let start = h.wrapping_add(run.start);
            for end in [start, start.wrapping_add(run.len)] {
                if let Some(slot) = slots.next() {
                    *slot = Some(end);
                }
            }
        }
    }
    // Every `STRIDE`-th of the mixed prefix sums; one in between is the one before plus the
    // rows in between, added in the same order, so the same bits.
    let mut middle_m = [0.0; 256 / STRIDE];
    let mut at_ends0 = [0.0; 24];
    let mut acc = [0.0; 2];
    for (j, &a) in perm.iter().enumerate() {
        if let Some(p) = middle_m.get_mut(j / STRIDE).filter(|_| j % STRIDE == 0) {
            *p = acc[1];
        }
        let j = u8::try_from(j).ok();
        for (end, value) in ends0.iter().zip(at_ends0.iter_mut()) {
            if *end == j && end.is_some() {
                *value = acc[0];
            }
        }
        let row = top(a);
        acc[0] += row[0];
        acc[1] += row[MIXED];
    }
    let middle_at = |i: u8| {
        let i = usize::from(i);
        let mut sum = middle_m.get(i / STRIDE).copied().unwrap_or(0.0);
        for &a in perm.get(i - i % STRIDE..i).unwrap_or(&[]) {
            sum += top_mixed(a);
        }
        sum
    };
    let middle_prefix = |i: u8| {
        let mut row = [0.0; ROW];
        row[MIXED] = middle_at(i);
        if let Some(k) = ends0.iter().position(|e| *e == Some(i)) {
            row[0] = at_ends0[k];
        }
        row
    };
    // Only the mixed component is summed over the last level's windows: component 0 is not
    // looked up here, and its unused sums are dropped by the compiler.
    let middle_mixed_prefix = |i: u8| {
        let mut row = [0.0; ROW];
        row[MIXED] = middle_at(i);
        row
    };
    let middle = |a: u8| level_row::<1>(perm, edges_y, &runs_y, a, top, middle_prefix);
    let middle_mixed = |a: u8| level_row::<1>(perm, edges_y, &runs_y, a, top, middle_mixed_prefix)[MIXED];
    last_level(perm, edges_x, &runs_x, middle, middle_mixed)
}

/// [`windowed_tables`] in 4D in under 2 KiB of stack, to the same bits, for targets where
/// stack is scarce. Of the leaves' prefix sums and of the two middle levels', one in a stride
/// ([`LEAF_STRIDE4`], [`TOP_STRIDE4`], [`SECOND_STRIDE4`]) is kept and the rest completed where
/// read from the rows in between, added in the same order (the leaves' in `i8`: each
/// component is +1 at 96 of the 256 hash values, −1 at 96, 0 at the rest, so they are
/// integers in [−96, 96]); no level's rows are kept, each is computed where it is read. Bounded, but the
/// lower levels' rows are computed again for every read of them, so it costs two orders of
/// magnitude more than the tables (docs/EMBEDDED.md).
#[cfg_attr(not(any(target_os = "none", test)), allow(dead_code))]
#[inline(never)]
pub(crate) fn windowed_sum4<const D: usize>(
    perm: &[u8; 256],
    [x, y, z, w]: [&AxisWeights; 4],
    grad: impl Grad<D>,
) -> f64 {
    let mut leaves = [[0i8; 3]; 256 / LEAF_STRIDE4];
    let mut acc = [0i8; 3];
    for (j, &h) in perm.iter().enumerate() {
        if let Some(p) = leaves.get_mut(j / LEAF_STRIDE4).filter(|_| j % LEAF_STRIDE4 == 0) {
            *p = acc;
        }
        for (a, g) in acc.iter_mut().zip(grad(h)) {
            *a = a.wrapping_add(unit(g));
        }
    }
    let levels = Levels4::<_, D> {
        perm,
        grad,
        leaves: &leaves,
        axes: [padded_edges(y), padded_edges(z), padded_edges(w)],
        weights: [y, z, w],
    };
    // Level 2 reads components 0, 1 and the mixed one of the top level's prefix sums; level 1
    // component 0 and the mixed one of level 2's.
    let mut at3: Strided<3, { 256 / TOP_STRIDE4 }> = [[0.0; 3]; 256 / TOP_STRIDE4];
    strided_prefix(&mut at3, perm, |a| levels.top(a), |r| [r[0], r[1], r[MIXED]]);
    let mut at2: Strided<2, { 256 / SECOND_STRIDE4 }> = [[0.0; 2]; 256 / SECOND_STRIDE4];
    strided_prefix(&mut at2, perm, |a| levels.second(&at3, a), |r| [r[0], r[MIXED]]);
    let first = |a: u8| levels.first(&at3, &at2, a);
    last_level(perm, padded_edges(x), &x.runs(), first, |a| first(a)[MIXED])
}

/// What [`windowed_sum4`]'s levels read; each level's row out of line, so that the nested
/// levels' temporaries are not all in one frame.
struct Levels4<'a, G, const D: usize> {
    perm: &'a [u8; 256],
    grad: G,
    /// Every [`LEAF_STRIDE4`]-th of the leaves' prefix sums.
    leaves: &'a [[i8; 3]; 256 / LEAF_STRIDE4],
    /// The axes below the last one, outermost first.
    axes: [&'a [Weight; 4]; 3],
    /// The same axes, for their runs (read where used: a copy is stack).
    weights: [&'a AxisWeights; 3],
}

/// Every `S`-th prefix sum of a level's rows, in the components the level above reads.
type Strided<const C: usize, const N: usize> = [[f64; C]; N];

impl<const D: usize, G: Grad<D>> Levels4<'_, G, D> {
    #[inline(never)]
    fn top(&self, a: u8) -> Row {
        let leaf = |h: u8| leaf_row((self.grad)(h));
        // Integers, completed in integers: cheap where `f64` is software.
        let leaf_prefix = |i: u8| {
            let i = usize::from(i);
            let mut sum = self.leaves.get(i / LEAF_STRIDE4).copied().unwrap_or([0; 3]);
            for &h in self.perm.get(i - i % LEAF_STRIDE4..i).unwrap_or(&[]) {
                for (s, g) in sum.iter_mut().zip((self.grad)(h)) {
                    *s = s.wrapping_add(unit(g));
                }
            }
            let mut row = [0.0; ROW];
            for (r, &l) in row.iter_mut().zip(&sum) {
                *r = f64::from(l);
            }
            row
        };
        level_row::<3>(self.perm, self.axes[2], &self.weights[2].runs(), a, leaf, leaf_prefix)
    }

    #[inline(never)]
    fn second(&self, at3: &Strided<3, { 256 / TOP_STRIDE4 }>, a: u8) -> Row {
        let prefix = |i: u8| {
            let [p0, p1, m] = strided_at(self.perm, at3, i, |a| self.top(a), |r| [r[0], r[1], r[MIXED]]);
            let mut row = [0.0; ROW];
            (row[0], row[1], row[MIXED]) = (p0, p1, m);
            row
        };
        level_row::<2>(self.perm, self.axes[1], &self.weights[1].runs(), a, |h| self.top(h), prefix)
    }

    #[inline(never)]
    fn first(
        &self,
        at3: &Strided<3, { 256 / TOP_STRIDE4 }>,
        at2: &Strided<2, { 256 / SECOND_STRIDE4 }>,
        a: u8,
    ) -> Row {
        let prefix = |i: u8| {
            let [p0, m] = strided_at(self.perm, at2, i, |a| self.second(at3, a), |r| [r[0], r[MIXED]]);
            let mut row = [0.0; ROW];
            (row[0], row[MIXED]) = (p0, m);
            row
        };
        level_row::<1>(self.perm, self.axes[0], &self.weights[0].runs(), a, |h| self.second(at3, h), prefix)
    }
}

/// A 4D gradient component (−1, 0 or 1) as an integer.
#[inline(always)]
fn unit(g: f64) -> i8 {
    i8::from(g > 0.0) - i8::from(g < 0.0)
}

/// Prefix sums in hash order of the components `pick` takes from `row`, at every
/// `S`-th prefix.
#[inline(always)]
fn strided_prefix<const C: usize, const N: usize>(
    out: &mut [[f64; C]; N],
    perm: &[u8; 256],
    row: impl Fn(u8) -> Row,
    pick: impl Fn(&Row) -> [f64; C],
) {
    let stride = 256 / N;
    let mut acc = [0.0; C];
    for (j, &a) in perm.iter().enumerate() {
        if let Some(p) = out.get_mut(j / stride).filter(|_| j % stride == 0) {
            *p = acc;
        }
        for (s, v) in acc.iter_mut().zip(pick(&row(a))) {
            *s += v;
        }
    }
}

/// Prefix `i` from [`strided_prefix`]'s: the kept one before it plus the rows in between, in
/// the same order, so the bits of the sum kept in full.
#[inline(always)]
fn strided_at<const C: usize, const N: usize>(
    perm: &[u8; 256],
    at: &[[f64; C]; N],
    i: u8,
    row: impl Fn(u8) -> Row,
    pick: impl Fn(&Row) -> [f64; C],
) -> [f64; C] {
    let (i, stride) = (usize::from(i), 256 / N);
    let mut acc = at.get(i / stride).copied().unwrap_or([0.0; C]);
    for &a in perm.get(i - i % stride..i).unwrap_or(&[]) {
        for (s, v) in acc.iter_mut().zip(pick(&row(a))) {
            *s += v;
        }
    }
    acc
}

/// The last level's one row, from the level below's rows (`below`, read at the four edges):
/// their mixed component's prefix sums (`mixed`, the same component, perhaps computed more
/// cheaply) at the at most six window ends the runs name, recorded in one pass in hash order.
#[inline(always)]
fn last_level(
    perm: &[u8; 256],
    edges: &[Weight; 4],
    runs: &[Run; 3],
    below: impl Fn(u8) -> Row,
    mixed: impl Fn(u8) -> f64,
) -> f64 {
    let mut ends = [None::<u8>; 6];
    for (pair, run) in ends.chunks_mut(2).zip(runs.iter().filter(|r| r.len > 0)) {
        for (slot, end) in pair.iter_mut().zip([run.start, run.start.wrapping_add(run.len)]) {
            *slot = Some(end);
        }
    }
    let mut at_ends = [0.0; 6];
    let mut acc = 0.0;
    for (j, &a) in perm.iter().enumerate() {
        for (end, value) in ends.iter().zip(at_ends.iter_mut()) {
            if *end == u8::try_from(j).ok() {
                *value = acc;
            }
        }
        acc += mixed(a);
    }
    let prefix = |i: u8| {
        let mut row = [0.0; ROW];
        if let Some(k) = ends.iter().position(|e| *e == Some(i)) {
            row[MIXED] = at_ends[k];
        }
        row
    };
    level_row::<0>(perm, edges, runs, 0, below, prefix)[MIXED]
}

/// How many of the leaves' prefix sums [`windowed_sum4`] keeps: one in `LEAF_STRIDE4`
/// (completed in integers, cheaply); of the top level's, one in `TOP_STRIDE4`; of the level
/// below's, one in `SECOND_STRIDE4`. Each read of the top level's costs up to 15 of its rows,
/// of the second's up to 7 of its rows; the other way round costs as much and takes more stack.
const LEAF_STRIDE4: usize = 16;
const TOP_STRIDE4: usize = 16;
const SECOND_STRIDE4: usize = 8;
// Every stride divides 256: the kept sums' last slot is then the one before prefix 255, and
// no completion reads past it.
const _: () = assert!(256 % STRIDE == 0 && 256 % LEAF_STRIDE4 == 0);
const _: () = assert!(256 % TOP_STRIDE4 == 0 && 256 % SECOND_STRIDE4 == 0);

/// How many of the middle level's prefix sums [`windowed_sum3`] keeps: one in `STRIDE`.
const STRIDE: usize = 4;

/// The table row of a gradient: its components, the mixed sum zero.
#[inline(always)]
fn leaf_row<const D: usize>(g: [f64; D]) -> Row {
    let mut row = [0.0; ROW];
    for (r, g) in row.iter_mut().zip(g) {
        *r = g;
    }
    row
}

/// An axis's boundary points, padded with zero weights to four (see [`level_row`]), in
/// place: a copy per axis would be stack.
#[inline(always)]
fn padded_edges(axis: &AxisWeights) -> &[Weight; 4] {
    axis.padded_edges()
}

/// `prefix[i] = Σ_{j<i} row(P[j])` for `i < 256` (the full sum is zero), in the components
/// a level `E` window reads: `k < E` and the mixed one.
#[inline(always)]
fn prefix_in_hash_order<const E: usize>(perm: &[u8; 256], row: impl Fn(u8) -> Row, prefix: &mut Table) {
    let mut acc = [0.0; ROW];
    for (p, &h) in prefix.iter_mut().zip(perm) {
        *p = acc;
        let r = row(h);
        for k in 0..E {
            acc[k] += r[k];
        }
        acc[MIXED] += r[MIXED];
    }
}

/// Row `a` of level `E`: components `k < E` and the mixed one. `edges` is the axis's
/// boundary points padded with zero weights to four (a fixed, unrolled loop: large boxes
/// have four anyway), `runs` its interior (each run a window of consecutive residues).
#[inline(always)]
fn level_row<const E: usize>(
    perm: &[u8; 256],
    edges: &[Weight; 4],
    runs: &[Run; 3],
    a: u8,
    below: impl Fn(u8) -> Row,
    prefix: impl Fn(u8) -> Row,
) -> Row {
    let mut row = [0.0; ROW];
    for en in edges {
        let sub = below(perm[usize::from(a.wrapping_add(en.residue))]);
        for k in 0..E {
            row[k] += en.w * sub[k];
        }
        row[MIXED] += en.w * sub[MIXED] + en.psi * sub[E];
    }
    for run in runs.iter().filter(|r| r.len > 0) {
        let start = a.wrapping_add(run.start);
        let (p0, p1) = (prefix(start), prefix(start.wrapping_add(run.len)));
        for k in 0..E {
            row[k] += run.weight * (p1[k] - p0[k]);
        }
        row[MIXED] += run.weight * (p1[MIXED] - p0[MIXED]);
    }
    row
}
