//! The point kernel on a grid: the first axis split and faded once per block of columns, the
//! other axes once per row, the first level of the hash chain once per column block; the
//! rest is [`noise`](super::noise)'s, operation for operation.

use super::lanes::{Scalar, Simd};
use super::output::Evaluated;
use super::point::{PointAxis, first_hashes, noise_of_axes, point_axis};
use super::tables::Tables;
use crate::fade::{Fade, curve, slope};
use crate::lattice::{ROUNDABLE, split};

/// A block of a grid's first-axis coordinates, split and weighted, and the first level of
/// their hash chains: what [`grid_noise`] shares between the rows of a grid.
#[derive(Clone, Copy)]
pub struct GridColumns<S: Simd> {
    axis: PointAxis<S>,
    first: [S::U8; 2],
    chunks: usize,
}

/// The first `chunks` chunks of the block `x` (at least 1, at most [`Simd::CHUNKS`]) as the
/// columns of a grid, with `G` gradient components to come (0, or `D`).
///
/// ```
/// use inoise_core::kernel::{self, Scalar, Tables};
/// let n = inoise_core::Perlin::improved();
/// let t = Tables::<Scalar, 2>::new(Scalar, n.permutation(), n.fade());
/// let columns = kernel::grid_columns::<_, 2, 0>(Scalar, &t, &[0.25], 1);
/// let r = kernel::grid_noise::<_, 2, 0>(Scalar, &t, &columns, [0.0, 3.5]);
/// assert_eq!((r.value[0], r.computed), (n.noise2([0.25, 3.5]), 1));
/// ```
#[inline(always)]
pub fn grid_columns<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &S::Block,
    chunks: usize,
) -> GridColumns<S> {
    let chunks = chunks.clamp(1, S::CHUNKS);
    let axis = point_axis::<S, _, G>(s, tables.fade, x, chunks);
    GridColumns { axis, first: first_hashes(s, tables, &axis), chunks }
}

/// The noise of dimension `D` (and, `G = D`, its gradient) at the points whose first
/// coordinate is each element of `columns` and whose others are `row[1..]` (`row[0]` is not
/// read): one row of a grid's block of columns. The same bits as [`noise`](super::noise) at
/// those points. Elements are computed where the columns' coordinates and every `row[e]` are
/// below `2^51` in magnitude.
///
/// ```
/// use inoise_core::kernel::{self, Scalar, Tables};
/// let n = inoise_core::Perlin::classic();
/// let t = Tables::<Scalar, 3>::new(Scalar, n.permutation(), n.fade());
/// let columns = kernel::grid_columns::<_, 3, 3>(Scalar, &t, &[-7.125], 1);
/// let r = kernel::grid_noise::<_, 3, 3>(Scalar, &t, &columns, [0.0, 1.5, 2.75]);
/// let (v, g) = n.noise3_deriv([-7.125, 1.5, 2.75]);
/// assert_eq!((r.value[0], [r.grad[0][0], r.grad[1][0], r.grad[2][0]]), (v, g));
/// ```
#[inline(always)]
pub fn grid_noise<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    columns: &GridColumns<S>,
    row: [f64; D],
) -> Evaluated<S, G> {
    let mut axes = [columns.axis; D];
    for (axis, &y) in axes.iter_mut().zip(&row).skip(1) {
        *axis = row_axis::<S, G>(s, tables.fade, y);
    }
    noise_of_axes(s, tables, &axes, columns.first, columns.chunks)
}

/// One coordinate shared by every element, split and weighted once on the scalar core (the
/// same operations as on lanes, so the same bits) and broadcast. Not computed (`ok` clear)
/// from `2^51` in magnitude, as the lanes' split would not be.
#[inline(always)]
fn row_axis<S: Simd, const G: usize>(s: S, fade: Fade, y: f64) -> PointAxis<S> {
    let part = split(y);
    let f = curve(Scalar, fade, part.t);
    let d = if G > 0 { slope(Scalar, fade, part.t) } else { 1.0 };
    let all = |v: f64| s.block(s.splat(v));
    PointAxis {
        t: all(part.t),
        w0: all(1.0 - f),
        w1: all(f),
        slope: all(d),
        residue: s.u8_splat(part.residue),
        ok: if y.abs() < ROUNDABLE { u64::MAX } else { 0 },
    }
}
