//! The point kernel on a grid: the first axis split and faded once per block of columns, the
//! other axes once per row, the first level of the hash chain once per column block. Where
//! the block's columns lie in a few neighbouring cells, each row hashes those cells' corners
//! once on the scalar core and hands every element its corners' hashes by a one-register
//! lookup ([`Simd::lookup16`]), in place of the vector hash chain. The corners' gradients
//! are kept for the next row, which reuses them where it lies in the same cells. The rest is
//! [`noise`](super::noise)'s, operation for operation.

use super::lanes::{Scalar, Scalar32, Simd, lanes_mask};
use super::output::Evaluated;
use super::point::{
    CORNERS, Gradients, PointAxis, chain_rest, corner_gradients_into, corner_hashes, first_hashes,
    noise_of_gradients, point_axis,
};
use super::tables::Tables;
use crate::fade::{Fade, curve, slope};
use crate::lattice::{ROUNDABLE, split};

/// A block of a grid's first-axis coordinates, split and weighted, what its rows start their
/// corners' hashes from, and the last row's corner gradients: what [`grid_noise`] shares
/// between the rows of a grid.
#[derive(Clone, Copy)]
pub struct GridColumns<S: Simd, const D: usize> {
    axis: PointAxis<S>,
    chunks: usize,
    hashes: ColumnHashes<S>,
    /// The residues, on the axes after the first, of the row whose corners `gradients` holds
    /// (`None` before the first row): a row in the same cells, as most rows of a fine grid
    /// are, reuses them.
    row: Option<[u8; D]>,
    gradients: Gradients<S, D>,
}

/// How the rows of a block of columns hash their corners.
#[derive(Clone, Copy)]
enum ColumnHashes<S: Simd> {
    /// The block's cells are few: per row on the scalar core ([`row_hashes`]).
    Near(NearCells<S>),
    /// The vector chain from the first level, `P[X]` and `P[X + 1]`.
    Chain([S::U8; 2]),
}

/// A block of columns whose cells lie among 15 neighbouring residues, and so whose cells'
/// lattice points fit a 16-byte table.
#[derive(Clone, Copy)]
struct NearCells<S: Simd> {
    /// The number of lattice points from the lowest cell's (at most 16).
    points: usize,
    /// `P[X]` for those lattice points `X`.
    first: [u8; 16],
    /// Each element's cell as its lattice point's index in `first`.
    offset: S::U8,
}

/// The block's [`NearCells`], if its computed elements' cells lie among 15 neighbouring
/// residues (mod 256, which is all the hashes see).
#[inline(always)]
fn near_cells<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axis: &PointAxis<S>,
    chunks: usize,
) -> Option<NearCells<S>> {
    let mut residues = [0u8; 64];
    s.store_bytes(axis.residue, &mut residues);
    let ok = axis.ok & lanes_mask(chunks * S::LANES);
    let lead = *residues.get(usize::try_from(ok.trailing_zeros()).ok()?)?;
    // Each computed element's residue as a signed offset from the first one's.
    let (mut low, mut high) = (0i8, 0i8);
    for (i, &r) in residues.iter().enumerate() {
        if ok >> i & 1 == 1 {
            #[allow(clippy::cast_possible_wrap)]
            let o = r.wrapping_sub(lead) as i8;
            (low, high) = (low.min(o), high.max(o));
        }
    }
    // The cells `low..=high` from `lead`, and the lattice point above the last.
    let points = usize::try_from(i16::from(high) - i16::from(low) + 2).ok().filter(|&p| p <= 16)?;
    #[allow(clippy::cast_sign_loss)]
    let base = lead.wrapping_add(low as u8);
    let mut first = [0u8; 16];
    for (x, f) in (base..=u8::MAX).chain(0..base).zip(&mut first).take(points) {
        *f = tables.raw[usize::from(x)];
    }
    Some(NearCells { points, first, offset: s.u8_add(axis.residue, s.u8_splat(base.wrapping_neg())) })
}

/// The hashes of every element's corners along one row of [`NearCells`], whose axes after
/// the first have the residues `residue[1..]`: each lattice point's chain once, on the scalar
/// core, then one [`Simd::lookup16`] per corner. The same hashes as the vector chain's.
#[inline(always)]
fn row_hashes<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    near: &NearCells<S>,
    residue: [u8; D],
) -> [S::U8; CORNERS] {
    let rest = 1 << (D - 1);
    // `table[j][k]`: the hash at lattice point `k` of the first axis and corner `j` of the
    // others (bit `D − 1 − e` of `j · 2` for axis `e`, as in the point kernel).
    let mut table = [[0u8; 16]; CORNERS / 2];
    for (k, &x) in near.first.iter().enumerate().take(near.points) {
        let hash = chain_rest::<D>(tables.raw, x, &residue);
        for (t, &h) in table.iter_mut().zip(&hash).take(rest) {
            t[k] = h;
        }
    }
    let high = s.u8_add(near.offset, s.u8_splat(1));
    let mut out = [s.u8_splat(0); CORNERS];
    for (c, o) in out.iter_mut().enumerate().take(1 << D) {
        let index = if c >> (D - 1) == 1 { high } else { near.offset };
        *o = s.lookup16(&table[c & (rest - 1)], index);
    }
    out
}

/// The first `chunks` chunks of the block `x` (at least 1, at most [`Simd::CHUNKS`]) as the
/// columns of a grid, with `G` gradient components to come (0, or `D`).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::{self, Scalar, Tables};
/// let n = inoise::Perlin::improved();
/// let t = Tables::<Scalar, 2>::new(Scalar, n.permutation(), n.fade());
/// let mut columns = kernel::grid_columns::<_, 2, 0>(Scalar, &t, &[0.25], 1);
/// let r = kernel::grid_noise::<_, 2, 0>(Scalar, &t, &mut columns, [0.0, 3.5]);
/// assert_eq!((r.value[0], r.computed), (n.noise2([0.25, 3.5]), 1));
/// ```
#[inline(always)]
pub fn grid_columns<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &S::Block,
    chunks: usize,
) -> GridColumns<S, D> {
    let chunks = chunks.clamp(1, S::CHUNKS);
    let axis = point_axis::<S, _, G>(s, tables.fade, x, chunks);
    let hashes = match near_cells(s, tables, &axis, chunks) {
        Some(near) => ColumnHashes::Near(near),
        None => ColumnHashes::Chain(first_hashes(s, tables, &axis)),
    };
    let gradients = [[S::GradBytes::default(); D]; CORNERS];
    GridColumns { axis, chunks, hashes, row: None, gradients }
}

/// The noise of dimension `D` (and, `G = D`, its gradient) at the points whose first
/// coordinate is each element of `columns` and whose others are `row[1..]` (`row[0]` is not
/// read): one row of a grid's block of columns. The same bits as [`noise`](super::noise) at
/// those points. Elements are computed where the columns' coordinates and every `row[e]` are
/// below [`Simd::ROUNDABLE`] in magnitude (`2^51` for `f64` lanes, `2^22` for `f32` lanes).
///
/// The corners' hashes and gradients depend on the row only through its cells, so a row in
/// the cells of the one before (`columns` keeps them) skips both: any order of rows gives the
/// same bits, a grid's order (rows of one cell in turn) the fewest lookups.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::{self, Scalar, Tables};
/// let n = inoise::Perlin::classic();
/// let t = Tables::<Scalar, 3>::new(Scalar, n.permutation(), n.fade());
/// let mut columns = kernel::grid_columns::<_, 3, 3>(Scalar, &t, &[-7.125], 1);
/// let r = kernel::grid_noise::<_, 3, 3>(Scalar, &t, &mut columns, [0.0, 1.5, 2.75]);
/// let (v, g) = n.noise3_deriv([-7.125, 1.5, 2.75]);
/// assert_eq!((r.value[0], [r.grad[0][0], r.grad[1][0], r.grad[2][0]]), (v, g));
/// // The next row, in the same cells: the same corners, taken from `columns`.
/// let r = kernel::grid_noise::<_, 3, 0>(Scalar, &t, &mut columns, [0.0, 1.625, 2.75]);
/// assert_eq!(r.value[0], n.noise3([-7.125, 1.625, 2.75]));
/// ```
#[inline(always)]
pub fn grid_noise<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    columns: &mut GridColumns<S, D>,
    row: [f64; D],
) -> Evaluated<S, G> {
    // The row's axes after the first (grids are 2D or 3D); the columns' axis is read in
    // place, not copied.
    let second = row.get(1).map(|&y| row_axis::<S, G>(s, tables.fade, y));
    let third = row.get(2).map(|&z| row_axis::<S, G>(s, tables.fade, z));
    let mut axes = [&columns.axis; D];
    let mut residue = [0u8; D];
    for (e, axis) in [(1, &second), (2, &third)] {
        if let (Some(a), Some(r), Some((row_axis, row_residue))) = (axes.get_mut(e), residue.get_mut(e), axis)
        {
            (*a, *r) = (row_axis, *row_residue);
        }
    }
    if columns.row != Some(residue) {
        let hash = match &columns.hashes {
            ColumnHashes::Near(near) => row_hashes(s, tables, near, residue),
            ColumnHashes::Chain(first) => corner_hashes(s, tables, *first, axes),
        };
        // In place: a backend's gradients can be kilobytes (converted to floats), whose copy
        // from a returned array cost more than their lookups.
        corner_gradients_into(s, tables, &hash, &mut columns.gradients);
        columns.row = Some(residue);
    }
    noise_of_gradients(s, tables, axes, &columns.gradients, columns.chunks)
}

/// One coordinate shared by every element, split and weighted once on the one-lane backend of
/// the lanes' precision (the scalar core for `f64` lanes, [`Scalar32`] for `f32` lanes: the
/// same operations, so the same bits) and broadcast, with its residue. Not computed (`ok`
/// clear) from [`Simd::ROUNDABLE`] in magnitude, as the lanes' split would not be.
#[inline(always)]
fn row_axis<S: Simd, const G: usize>(s: S, fade: Fade, y: f64) -> (PointAxis<S>, u8) {
    let all = |v: f64| s.block(s.splat(v));
    let ok = if y.abs() < S::ROUNDABLE { u64::MAX } else { 0 };
    // `f64` lanes are those that split as the scalar core does (to `2^51`, fades from the low
    // side); the `f32` backends split to `2^22` and fade from the nearer side.
    if S::ROUNDABLE == ROUNDABLE && !S::FADE_BOTH_SIDES {
        let part = split(y);
        let f = curve(Scalar, fade, part.t);
        let d = if G > 0 { slope(Scalar, fade, part.t) } else { 1.0 };
        let axis = PointAxis {
            t: all(part.t),
            w0: all(1.0 - f),
            w1: all(f),
            slope: all(d),
            residue: s.u8_splat(part.residue),
            ok,
        };
        return (axis, part.residue);
    }
    // `f32` lanes: `y` is an `f32` (a grid's coordinate), so the cast is exact.
    #[allow(clippy::cast_possible_truncation)]
    let one = point_axis::<Scalar32, _, G>(Scalar32, fade, &[y as f32], 1);
    let lane = |v: [f32; 1]| all(f64::from(v[0]));
    let axis = PointAxis {
        t: lane(one.t),
        w0: lane(one.w0),
        w1: lane(one.w1),
        slope: lane(one.slope),
        residue: s.u8_splat(one.residue),
        ok,
    };
    (axis, one.residue)
}
