//! Exact texel means over a [`Grid`], computed separably (docs/MATH.md §9).
//!
//! A box mean is `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` over the lattice points `L`, with
//! per-axis weights of the box's interval on each axis. On a grid the texels of one column
//! share their interval on `x`, those of one row their intervals on the other axes. Splitting
//! the sum at the first axis,
//!
//! `mean = Σ_{Lx} Ψ̂_x(Lx)·A(Lx) + Ŵ_x(Lx)·B(Lx)`, with
//! `A(Lx) = Σ_{L'} g_x(Lx, L') Π_{e>0} Ŵ_e` and
//! `B(Lx) = Σ_{L'} Σ_{k>0} g_k(Lx, L') Ψ̂_k Π_{e>0, e≠k} Ŵ_e`,
//!
//! where `A` and `B` depend on the row only. So each row computes `A` and `B` once for the
//! lattice columns its texels touch, and each texel costs two multiply-adds per lattice column
//! of its `x` interval. The weights are [`AxisWeights`], the large-box path's own (any size,
//! whole periods dropped, periodic fields folded), so any grid can be summed this way; texels
//! of more than [`SEPARABLE`] cells take cheaper forms ([`Mode`]). 2D texels of a cell or
//! more (period 256) are differences of corner values instead ([`add_summed_layer`],
//! docs/MATH.md §9): each grid corner's integral from −∞, shared by the four texels around
//! it, from the reference tables or, for another permutation, prefix sums computed per tile.
//!
//! The texels are taken in tiles of [`COLUMNS`] × [`ROWS`]: a tile's column weights (or grid
//! lines) are computed once per octave and its sums kept in `f64` across the octaves, on the
//! stack, so the tile size sets the stack: 32 × 32 (about 21–25 KiB), or where there is no
//! OS 8 × 8 (about 10 KiB, at more time spent on the per-tile weights; docs/EMBEDDED.md).
//! The sums run in another order
//! than the pointwise functions', so results agree with them to rounding, not to the bit.

use crate::axis::{AxisWeights, Weight};
use crate::fade::{CornerWeights, Fade};
use crate::grad::{grad_of, grad2};
use crate::lattice::split;
use crate::period::Period;
use crate::prefix::Row;
use crate::tables::{Points2, Prefix0, Tables2, fill_prefix0, fill_prefix1_row};
use crate::{Fbm, Float, Grid, GridError, Perlin};

/// Texel columns per tile: where there is no OS, tiles of 8 × 8, whose buffers fit a small
/// stack (docs/EMBEDDED.md); the same values either way.
#[cfg(not(target_os = "none"))]
const COLUMNS: usize = 32;
#[cfg(target_os = "none")]
const COLUMNS: usize = 8;
/// Texel rows per tile (in 3D, rows of every `(y, z)`, `y` fastest).
#[cfg(not(target_os = "none"))]
const ROWS: usize = 32;
#[cfg(target_os = "none")]
const ROWS: usize = 8;
/// The largest step, in cells of a layer, that takes the separable sums: a row's sums cover
/// the lattice columns its tile's texels touch, about `COLUMNS · step` of them, each over the
/// row's lattice points, so their cost per texel grows with the square of the step. Beyond,
/// 2D texels on a tabled field take [`Mode::Tabled`] (or, with both steps of a cell or more,
/// [`add_summed_layer`] before it), the others the large-box strategies on the tile's
/// weights, all in constant time per texel.
const SEPARABLE: f64 = 2.0;
/// The smallest step, in cells of a layer on both axes, that takes [`add_summed_layer`]. A
/// texel's mean there is a difference of four corner values divided by its area, so the
/// corner values' rounding is divided by the area too; the values stay within about 5 for the
/// reference permutation, whose prefix sums stay within 23 (docs/MATH.md §9), so at a cell or
/// more the error stays of order 1e-15, far below the contract's 1e-12.
const SUMMED: f64 = 1.0;
/// The smallest texel width, in cells, that [`add_summed_layer`] takes (coordinates rounded to
/// `T` may leave a texel narrower than its step); a tile with a narrower one takes the other
/// modes.
const SUMMED_WIDTH: f64 = 0.5;

/// One term of a sum of noise: the field, where it samples (`x · frequency + shift` on each
/// axis) and its weight in the sum; a plain field is one layer with frequency 1, shift 0.
struct Layer<'a, const D: usize> {
    field: &'a Perlin,
    frequency: f64,
    shift: [f64; D],
    amplitude: f64,
}

/// Visits every entry of `axis` as `(residue, Ŵ, Ψ̂)`, entries of equal residue in a row
/// merged (an interval crossing one lattice line lists that point twice).
#[inline(always)]
fn entries(axis: &AxisWeights, mut f: impl FnMut(u8, f64, f64)) {
    let mut pending: Option<Weight> = None;
    axis.for_each(|e| match &mut pending {
        Some(p) if p.residue == e.residue => {
            p.w += e.w;
            p.psi += e.psi;
        }
        _ => {
            if let Some(p) = pending.replace(e) {
                f(p.residue, p.w, p.psi);
            }
        }
    });
    if let Some(p) = pending {
        f(p.residue, p.w, p.psi);
    }
}

/// Entries per axis kept merged for the separable sums: an interval of at most 2 cells has at
/// most 5 (four edge points and one interior point), a little more on short periods.
const MERGED: usize = 8;

/// An axis's [`entries`], merged and stored, for the loops that visit them once per row or
/// texel.
#[derive(Clone, Copy)]
struct Merged {
    len: usize,
    residue: [u8; MERGED],
    w: [f64; MERGED],
    psi: [f64; MERGED],
}

impl Merged {
    /// `axis`'s entries, if there are at most [`MERGED`].
    fn of(axis: &AxisWeights) -> Option<Self> {
        let mut m = Self { len: 0, residue: [0; MERGED], w: [0.0; MERGED], psi: [0.0; MERGED] };
        let mut fits = true;
        entries(axis, |r, w, psi| {
            if let (Some(rs), Some(ws), Some(ps)) =
                (m.residue.get_mut(m.len), m.w.get_mut(m.len), m.psi.get_mut(m.len))
            {
                (*rs, *ws, *ps) = (r, w, psi);
                m.len += 1;
            } else {
                fits = false;
            }
        });
        fits.then_some(m)
    }

    /// The entries as `(residue, Ŵ, Ψ̂)`.
    #[inline(always)]
    fn iter(&self) -> impl Iterator<Item = (u8, f64, f64)> + '_ {
        self.residue.iter().zip(&self.w).zip(&self.psi).take(self.len).map(|((&r, &w), &psi)| (r, w, psi))
    }
}

/// The weights of the interval between `a` and `b` (either order) as a layer samples it, or
/// `None` where an end is not finite.
#[inline]
fn weights(
    field: &Perlin,
    period: Period,
    frequency: f64,
    shift: f64,
    a: f64,
    b: f64,
) -> Option<AxisWeights> {
    let (a, b) = (a * frequency + shift, b * frequency + shift);
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    Some(AxisWeights::mean_in(field.fade(), period, lo, hi))
}

/// A bit set of residues.
#[derive(Clone, Copy)]
struct Residues([u64; 4]);

impl Residues {
    fn insert(&mut self, r: u8) {
        if let Some(word) = self.0.get_mut(usize::from(r >> 6)) {
            *word |= 1 << (r & 63);
        }
    }

    /// Every residue in the set, in increasing order.
    fn for_each(&self, mut f: impl FnMut(u8)) {
        for (w, &word) in (0u8..).zip(&self.0) {
            let mut bits = word;
            while bits != 0 {
                // Below 64, so the residue fits a byte.
                #[allow(clippy::cast_possible_truncation)]
                let r = (w << 6) | bits.trailing_zeros() as u8;
                f(r);
                bits &= bits - 1;
            }
        }
    }
}

/// `(A, B)` of the docs above for lattice column `r` and a row's axes after the first.
#[inline(always)]
fn row_sums<const D: usize>(perm: &[u8; 256], rest: &[Merged], r: u8) -> (f64, f64) {
    let first = perm[usize::from(r)];
    let (mut a, mut b) = (0.0, 0.0);
    match rest {
        [y] => {
            for (ry, wy, py) in y.iter() {
                let g = grad_of::<D>(perm[usize::from(first.wrapping_add(ry))]);
                if let [gx, gy, ..] = g.as_slice() {
                    a += gx * wy;
                    b += gy * py;
                }
            }
        }
        [y, z] => {
            for (ry, wy, py) in y.iter() {
                let second = perm[usize::from(first.wrapping_add(ry))];
                for (rz, wz, pz) in z.iter() {
                    let g = grad_of::<D>(perm[usize::from(second.wrapping_add(rz))]);
                    if let [gx, gy, gz, ..] = g.as_slice() {
                        a += gx * (wy * wz);
                        b += gy * (py * wz) + gz * (wy * pz);
                    }
                }
            }
        }
        _ => {}
    }
    (a, b)
}

/// A sum of layers, visited one by one.
type Layers<'a, const D: usize> = dyn Fn(&mut dyn FnMut(&Layer<'_, D>)) + 'a;

/// The texel means of the sum of `layers` over `grid` into `out` (its length checked).
fn texel_means<T: Float, const D: usize>(
    grid: &Grid<T, D>,
    out: &mut [T],
    layers: &Layers<'_, D>,
) -> Result<(), GridError> {
    const { assert!(D == 2 || D == 3, "texel grids are 2D or 3D") };
    if out.len() != grid.len() {
        return Err(GridError::OutputLength { expected: grid.len(), found: out.len() });
    }
    let size = grid.size();
    let width = size.first().copied().unwrap_or(0);
    let rows = size.iter().skip(1).product::<usize>();
    // Each row's sums by lattice column, written before they are read (once for the call:
    // zeroing 4 KB per tile and layer cost more than a texel's sum).
    let mut sums = RowSums { a: [0.0; 256], b: [0.0; 256] };
    for row0 in (0..rows).step_by(ROWS) {
        for col0 in (0..width).step_by(COLUMNS) {
            let tile = Tile { col0, cols: COLUMNS.min(width - col0), row0, rows: ROWS.min(rows - row0) };
            let mut acc = [[0.0f64; COLUMNS]; ROWS];
            layers(&mut |layer: &Layer<'_, D>| add_layer(grid, &tile, layer, &mut acc, &mut sums));
            for (q, acc_row) in acc.iter().enumerate().take(tile.rows) {
                let start = (row0 + q) * width + col0;
                if let Some(dst) = out.get_mut(start..start + tile.cols) {
                    for (o, &v) in dst.iter_mut().zip(acc_row) {
                        *o = T::from_f64(v);
                    }
                }
            }
        }
    }
    Ok(())
}

/// `A` and `B` of the docs above for each lattice column of a row, by residue.
struct RowSums {
    a: [f64; 256],
    b: [f64; 256],
}

impl RowSums {
    /// `(A, B)` from `f` at every residue of `needed`.
    #[inline(always)]
    fn fill(&mut self, needed: &Residues, mut f: impl FnMut(u8) -> (f64, f64)) {
        needed.for_each(|r| {
            let (a, b) = f(r);
            self.a[usize::from(r)] = a;
            self.b[usize::from(r)] = b;
        });
    }

    /// A separable texel's mean from its column's merged entries: two multiply-adds each.
    #[inline(always)]
    fn texel(&self, column: &Merged) -> f64 {
        let mut m = 0.0;
        for (r, w, psi) in column.iter() {
            m += psi * self.a[usize::from(r)] + w * self.b[usize::from(r)];
        }
        m
    }
}

/// A tile of texels: `cols` columns from `col0`, `rows` rows from `row0` (rows count every
/// axis after the first, `y` fastest).
struct Tile {
    col0: usize,
    cols: usize,
    row0: usize,
    rows: usize,
}

/// Adds `layer`'s texel means over `tile` to `acc`: as differences of corner values where
/// they apply ([`add_summed_layer`]), else through the row sums ([`add_row_sums_layer`]). The
/// two do not share a stack frame.
#[inline]
fn add_layer<T: Float, const D: usize>(
    grid: &Grid<T, D>,
    tile: &Tile,
    layer: &Layer<'_, D>,
    acc: &mut [[f64; COLUMNS]; ROWS],
    sums: &mut RowSums,
) {
    let field = layer.field;
    if let (2, false) = (D, field.is_periodic_in::<D>())
        && grid.step().iter().all(|s| s.to_f64().abs() * layer.frequency.abs() >= SUMMED)
    {
        let narrow = add_summed_layer(grid, tile, layer, field.reference_accel().two, acc);
        if narrow.any() {
            add_narrow_texels(grid, tile, layer, acc, sums, &narrow);
        }
        return;
    }
    add_row_sums_layer(grid, tile, layer, acc, sums);
}

/// The texels of a tile that [`add_summed_layer`] leaves to the other modes: those in a
/// column or a row narrower than [`SUMMED_WIDTH`]. Decided texel by texel, so that a texel's
/// bits do not depend on the tile it falls in (a window of a grid cuts other tiles).
struct Narrow {
    columns: [bool; COLUMNS],
    rows: [bool; ROWS],
}

impl Narrow {
    fn any(&self) -> bool {
        self.columns.iter().chain(&self.rows).any(|&n| n)
    }
}

/// Adds `layer`'s means of the `narrow` texels of `tile` to `acc`, by the row sums (through
/// a tile of their own, in a frame of its own: a rare path, for coordinates rounded coarser
/// than the step).
#[inline(never)]
fn add_narrow_texels<T: Float, const D: usize>(
    grid: &Grid<T, D>,
    tile: &Tile,
    layer: &Layer<'_, D>,
    acc: &mut [[f64; COLUMNS]; ROWS],
    sums: &mut RowSums,
    narrow: &Narrow,
) {
    let mut means = [[0.0f64; COLUMNS]; ROWS];
    add_row_sums_layer(grid, tile, layer, &mut means, sums);
    for ((acc_row, row), &narrow_row) in acc.iter_mut().zip(&means).zip(&narrow.rows) {
        for ((v, &m), &narrow_column) in acc_row.iter_mut().zip(row).zip(&narrow.columns) {
            if narrow_row || narrow_column {
                *v += m;
            }
        }
    }
}

/// Adds `layer`'s texel means over `tile` to `acc` by one of the [`Mode`]s.
#[inline(never)]
fn add_row_sums_layer<T: Float, const D: usize>(
    grid: &Grid<T, D>,
    tile: &Tile,
    layer: &Layer<'_, D>,
    acc: &mut [[f64; COLUMNS]; ROWS],
    sums: &mut RowSums,
) {
    let field = layer.field;
    let period = Period::of::<D>(field.period());
    let perm = field.permutation();
    let ny = grid.size().get(1).copied().unwrap_or(1);
    let coordinate = |axis: usize, i: usize| grid.coordinate(axis, i).map_or(f64::NAN, Float::to_f64);
    // The interval of texel `i` on `axis` as the layer samples it.
    let ends = |axis: usize, i: usize| {
        let (Some(&period), Some(&shift)) = (period.get(axis), layer.shift.get(axis)) else {
            return None;
        };
        weights(field, period, layer.frequency, shift, coordinate(axis, i), coordinate(axis, i + 1))
    };
    let accel = field.reference_accel();
    let mode = if grid.step().iter().all(|s| s.to_f64().abs() * layer.frequency.abs() <= SEPARABLE) {
        Mode::Separable
    } else if let (Some(tables), false) = (accel.two.filter(|_| D == 2), field.is_periodic_in::<D>()) {
        Mode::Tabled(tables)
    } else {
        Mode::PerTexel
    };
    let mut columns = [Column::Nan; COLUMNS];
    let needed = tile_columns(&mode, tile, |c| ends(0, c), &mut columns);
    // Whether every column with finite ends has its entries merged: the separable rows can
    // then take the short loop below, which reads the merged entries only.
    let columns_merged = columns.iter().take(tile.cols).all(|c| !matches!(c, Column::Axis(_)));
    for (q, acc_row) in acc.iter_mut().enumerate().take(tile.rows) {
        let row = tile.row0 + q;
        let (iy, iz) = (row % ny, row / ny);
        if let (Mode::Separable, true) = (&mode, columns_merged) {
            // The row's merged entries straight from its weights; a row without them (an end
            // not finite, or too many entries) takes the general loop below.
            let y = ends(1, iy).as_ref().and_then(Merged::of);
            let z = if D == 3 { ends(2, iz).as_ref().and_then(Merged::of) } else { y };
            if let (Some(y), Some(z)) = (y, z) {
                let rest = [y, z];
                let rest = rest.get(..D - 1).unwrap_or(&[]);
                sums.fill(&needed, |r| row_sums::<D>(perm, rest, r));
                for (v, column) in acc_row.iter_mut().zip(&columns).take(tile.cols) {
                    let mean = match column {
                        Column::Merged(cm) => sums.texel(cm),
                        _ => f64::NAN,
                    };
                    *v += layer.amplitude * mean;
                }
                continue;
            }
        }
        let mut axes = [AxisWeights::NOTHING; D];
        let mut finite = true;
        for (k, slot) in axes.iter_mut().enumerate().skip(1) {
            let i = if k == 1 { iy } else { iz };
            match ends(k, i) {
                Some(axis) => *slot = axis,
                None => finite = false,
            }
        }
        if !finite {
            for v in acc_row.iter_mut() {
                *v = f64::NAN;
            }
            continue;
        }
        let rest = axes.get(1..).unwrap_or(&[]);
        // The row's merged entries (in the separable mode); a row with too many for them takes
        // the large-box strategies texel by texel.
        let row_merged = match mode {
            Mode::Separable => row_entries(rest),
            _ => None,
        };
        let row_merged = row_merged.as_ref().and_then(|m| m.get(..D - 1));
        match (&mode, rest, row_merged) {
            (Mode::Separable, _, Some(rm)) => sums.fill(&needed, |r| row_sums::<D>(perm, rm, r)),
            (Mode::Tabled(tables), [y], _) => sums.fill(&needed, |r| tabled_row_sums(perm, *tables, y, r)),
            _ => {}
        }
        for (c, (v, column)) in acc_row.iter_mut().zip(&columns).enumerate().take(tile.cols) {
            // A merged column's weights again where this row cannot take the merged entries.
            let axis = match column {
                Column::Nan => None,
                Column::Merged(_) if row_merged.is_some() => Some(AxisWeights::NOTHING),
                Column::Merged(_) => ends(0, tile.col0 + c),
                Column::Axis(axis) => Some(*axis),
            };
            let col_merged = match column {
                Column::Merged(m) => Some(m),
                _ => None,
            };
            let mean = axis.as_ref().map_or(f64::NAN, |axis| match (&mode, rest, col_merged, row_merged) {
                (Mode::Separable, _, Some(cm), Some(_)) => sums.texel(cm),
                (Mode::Tabled(tables), [y], _, _) => tabled_texel(*tables, axis, y, sums),
                _ => {
                    // The large-box strategies (windowed sums) on the shared weights.
                    let mut all = axes;
                    if let Some(first) = all.first_mut() {
                        *first = *axis;
                    }
                    field.contract_axes(&all, accel)
                }
            });
            *v += layer.amplitude * mean;
        }
    }
}

/// The weights of `tile`'s columns as `mode` reads them into `columns`, from `ends` of each
/// column's index; returns the lattice columns whose row sums they read. (Into a slot, not
/// returned: a returned array of 5 KB was copied.)
#[inline(always)]
fn tile_columns(
    mode: &Mode,
    tile: &Tile,
    ends: impl Fn(usize) -> Option<AxisWeights>,
    columns: &mut [Column; COLUMNS],
) -> Residues {
    let mut needed = Residues([0; 4]);
    for (c, column) in columns.iter_mut().enumerate().take(tile.cols) {
        let Some(axis) = ends(tile.col0 + c) else { continue };
        *column = match mode {
            Mode::Separable => match Merged::of(&axis) {
                Some(m) => {
                    m.iter().for_each(|(r, _, _)| needed.insert(r));
                    Column::Merged(m)
                }
                None => Column::Axis(axis),
            },
            Mode::Tabled(_) => {
                axis.edges().iter().for_each(|e| needed.insert(e.residue));
                Column::Axis(axis)
            }
            Mode::PerTexel => Column::Axis(axis),
        };
    }
    needed
}

/// A grid line of a 2D layer as [`corner_value`] needs it: the residue `r` of the cell it
/// falls in, the cell and the fraction `t` in it (for the texels' widths), and the integrals
/// from −∞ to the line of the weights of the cell's lattice points `r` and `r + 1`:
/// `∫w(s − L) ds` in `w`, `∫(s − L)·w(s − L) ds` in `psi`. (Points below `r` have all their
/// support before the line: `1` and `0`; points above `r + 1` none of it.)
#[derive(Clone, Copy)]
struct Line {
    residue: u8,
    cell: f64,
    t: f64,
    w: [f64; 2],
    psi: [f64; 2],
}

impl Line {
    const NAN: Self = Self { residue: 0, cell: f64::NAN, t: f64::NAN, w: [f64::NAN; 2], psi: [f64::NAN; 2] };

    /// The line at `x` (NaN throughout where `x` is not finite), with `full` the fade's
    /// whole-cell weights: point `r` has the whole cell below it (as its high corner) and
    /// `[0, t]` of its own, point `r + 1` that piece only.
    #[inline]
    fn at(fade: Fade, full: CornerWeights, x: f64) -> Self {
        let s = split(x);
        let m = fade.mean_from_zero(s.t);
        let t = s.t;
        Self {
            residue: s.residue,
            cell: s.cell,
            t,
            w: [full.w_hi + t * m.w_lo, t * m.w_hi],
            psi: [full.psi_hi + t * m.psi_lo, t * m.psi_hi],
        }
    }

    /// The signed width from this line to `to`, in cells.
    #[inline]
    fn width_to(&self, to: &Self) -> f64 {
        (to.cell - self.cell) + (to.t - self.t)
    }
}

/// The integral of the 2D field over `(−∞, x] × (−∞, y]` at the lines `x` and `y`, up to terms
/// that depend on `x` alone or on `y` alone, which cancel from a texel's four corners
/// (docs/MATH.md §9): `Σ_a Ψx(a)·Cx(a) + Σ_b Ψy(b)·Cy(b)` over the cells' lattice points
/// `a ∈ {rx, rx + 1}`, `b ∈ {ry, ry + 1}`, where `Cx(a) = Σ_{Ly} g₀(a, Ly)·Wy(Ly)` is a
/// prefix sum of the column (the points below `ry`, weight 1) plus its two edge points, and
/// `Cy(b)` the same along the row. Prefix sums from 0, not from −∞: they differ by a constant
/// of the column (or row), and the whole periods between sum to zero (docs/MATH.md §4).
#[inline(always)]
fn corner_value(perm: &[u8; 256], sums: &impl CornerSums, x: &Line, y: &Line) -> f64 {
    let first = |r: u8| perm[usize::from(r)];
    // The four lattice points as indices `P[x] + y` into the points.
    let (i00, i10) =
        (first(x.residue).wrapping_add(y.residue), first(x.residue.wrapping_add(1)).wrapping_add(y.residue));
    let [p00, p01, p10, p11] = [i00, i00.wrapping_add(1), i10, i10.wrapping_add(1)].map(|i| sums.point(i));
    let [row0, row1] = sums.row_prefix(y.residue, x.residue);
    let cx0 = p00[0] + (y.w[0] * p00[1] + y.w[1] * p01[1]);
    let cx1 = p10[0] + (y.w[0] * p10[1] + y.w[1] * p11[1]);
    let cy0 = row0 + (x.w[0] * p00[2] + x.w[1] * p10[2]);
    let cy1 = row1 + (x.w[0] * p01[2] + x.w[1] * p11[2]);
    (x.psi[0] * cx0 + x.psi[1] * cx1) + (y.psi[0] * cy0 + y.psi[1] * cy1)
}

/// The prefix sums [`corner_value`] reads: from the reference tables, or for any other
/// permutation computed as a tile's grid lines need them ([`LocalSums`]). Both give the same
/// exact sums (of halves and ones), so the same bits for the same permutation.
trait CornerSums {
    /// Makes the row prefix sums of cell rows `y` and `y + 1` readable: called before the
    /// corners on each grid line, the lines of a tile in order.
    fn rows(&mut self, y: u8);
    /// Entry `i` of [`Points2`]: `(Σ_{j<i} g₀(P[j]), g₀(P[i]), g₁(P[i]))`.
    fn point(&self, i: u8) -> [f64; 3];
    /// `Σ_{x<r} g₁(P[(P[x] + y') mod 256])` for `y'` = `y` and `y + 1`, `y` the last row given
    /// to [`Self::rows`].
    fn row_prefix(&self, y: u8, r: u8) -> [f64; 2];
}

/// The reference permutation's tables.
struct TableSums<'a> {
    tables: Tables2<'a>,
    points: &'a Points2,
}

impl CornerSums for TableSums<'_> {
    #[inline(always)]
    fn rows(&mut self, _y: u8) {}

    #[inline(always)]
    fn point(&self, i: u8) -> [f64; 3] {
        self.points[usize::from(i)]
    }

    #[inline(always)]
    fn row_prefix(&self, y: u8, r: u8) -> [f64; 2] {
        [self.tables.prefix1(y, r), self.tables.prefix1(y.wrapping_add(1), r)]
    }
}

/// The sums of a permutation without tables (a seeded field), as the tables hold them
/// (twice the sums, as integers): the column prefix sums built once per tile and octave, the
/// two rows of a grid line when it needs them (one when the line below shares a row), 256
/// additions each. 1.5 KB.
struct LocalSums<'a> {
    perm: &'a [u8; 256],
    prefix0: Prefix0,
    /// The rows of `t1` for cell rows `row` and `row + 1`.
    rows: [Row; 2],
    row: Option<u8>,
}

impl<'a> LocalSums<'a> {
    fn new(perm: &'a [u8; 256]) -> Self {
        let mut prefix0 = [0; 256];
        fill_prefix0(perm, &mut prefix0);
        Self { perm, prefix0, rows: [[0; 256]; 2], row: None }
    }
}

impl CornerSums for LocalSums<'_> {
    fn rows(&mut self, y: u8) {
        let [first, second] = &mut self.rows;
        match self.row {
            Some(r) if r == y => return,
            Some(r) if r.wrapping_add(1) == y => core::mem::swap(first, second),
            _ => fill_prefix1_row(self.perm, y, first),
        }
        fill_prefix1_row(self.perm, y.wrapping_add(1), second);
        self.row = Some(y);
    }

    #[inline(always)]
    fn point(&self, i: u8) -> [f64; 3] {
        let g = grad2(self.perm[usize::from(i)]);
        [0.5 * f64::from(self.prefix0[usize::from(i)]), g[0], g[1]]
    }

    #[inline(always)]
    fn row_prefix(&self, _y: u8, r: u8) -> [f64; 2] {
        let [first, second] = &self.rows;
        [0.5 * f64::from(first[usize::from(r)]), 0.5 * f64::from(second[usize::from(r)])]
    }
}

/// Adds a 2D `layer`'s texel means over `tile` to `acc` by differences of corner values: each texel's
/// mean is its four corners' [`corner_value`]s differenced and divided by its area, every
/// corner shared by the texels around it. Returns the texels it leaves alone, those narrower
/// than [`SUMMED_WIDTH`] on an axis (coordinates rounded to `T`, or zero widths where they no
/// longer resolve the step): those take the other modes.
#[inline(never)]
fn add_summed_layer<T: Float, const D: usize>(
    grid: &Grid<T, D>,
    tile: &Tile,
    layer: &Layer<'_, D>,
    tables: Option<Tables2<'_>>,
    acc: &mut [[f64; COLUMNS]; ROWS],
) -> Narrow {
    match tables.and_then(|t| Some(TableSums { tables: t, points: t.points()? })) {
        Some(mut sums) => add_summed_layer_with(grid, tile, layer, &mut sums, acc),
        None => add_summed_layer_local(grid, tile, layer, acc),
    }
}

/// [`add_summed_layer`] for a permutation without tables, in a frame of its own.
#[inline(never)]
fn add_summed_layer_local<T: Float, const D: usize>(
    grid: &Grid<T, D>,
    tile: &Tile,
    layer: &Layer<'_, D>,
    acc: &mut [[f64; COLUMNS]; ROWS],
) -> Narrow {
    add_summed_layer_with(grid, tile, layer, &mut LocalSums::new(layer.field.permutation()), acc)
}

/// [`add_summed_layer`] on `sums`.
#[inline(always)]
fn add_summed_layer_with<T: Float, const D: usize>(
    grid: &Grid<T, D>,
    tile: &Tile,
    layer: &Layer<'_, D>,
    sums: &mut impl CornerSums,
    acc: &mut [[f64; COLUMNS]; ROWS],
) -> Narrow {
    let fade = layer.field.fade();
    let full = fade.full_cell();
    let line = |axis: usize, i: usize| {
        let shift = layer.shift.get(axis).copied().unwrap_or(f64::NAN);
        let x = grid.coordinate(axis, i).map_or(f64::NAN, Float::to_f64);
        Line::at(fade, full, x * layer.frequency + shift)
    };
    let (mut xs, mut ys) = ([Line::NAN; COLUMNS + 1], [Line::NAN; ROWS + 1]);
    for (i, l) in xs.iter_mut().enumerate().take(tile.cols + 1) {
        *l = line(0, tile.col0 + i);
    }
    for (i, l) in ys.iter_mut().enumerate().take(tile.rows + 1) {
        *l = line(1, tile.row0 + i);
    }
    // The reciprocal widths; a NaN one (a coordinate not finite) makes its texels NaN. A
    // narrow column's is 0, so that its texels get +0 here (sums of finite corner values).
    let (mut inv_x, mut inv_y) = ([0.0; COLUMNS], [0.0; ROWS]);
    let mut narrow = Narrow { columns: [false; COLUMNS], rows: [false; ROWS] };
    for (inv, lines, n, narrow) in [
        (&mut inv_x[..], &xs[..], tile.cols, &mut narrow.columns[..]),
        (&mut inv_y[..], &ys[..], tile.rows, &mut narrow.rows[..]),
    ] {
        for ((v, (a, b)), narrow) in
            inv.iter_mut().zip(lines.iter().zip(lines.iter().skip(1))).zip(narrow).take(n)
        {
            let width = a.width_to(b);
            *narrow = width.abs() < SUMMED_WIDTH;
            *v = if *narrow { 0.0 } else { 1.0 / width };
        }
    }
    let perm = layer.field.permutation();
    let mut corners = |y: &Line, out: &mut [f64; COLUMNS + 1]| {
        sums.rows(y.residue);
        for (v, x) in out.iter_mut().zip(&xs).take(tile.cols + 1) {
            *v = corner_value(perm, &*sums, x, y);
        }
    };
    let (mut below, mut above) = ([0.0; COLUMNS + 1], [0.0; COLUMNS + 1]);
    corners(&ys[0], &mut below);
    for (((acc_row, y), &inv_h), &narrow_row) in
        acc.iter_mut().zip(ys.iter().skip(1)).zip(&inv_y).zip(&narrow.rows).take(tile.rows)
    {
        corners(y, &mut above);
        if narrow_row {
            below = above;
            continue;
        }
        let scale = layer.amplitude * inv_h;
        let pairs = above.iter().zip(above.iter().skip(1)).zip(below.iter().zip(below.iter().skip(1)));
        for ((v, &inv_w), ((a0, a1), (b0, b1))) in acc_row.iter_mut().zip(&inv_x).zip(pairs).take(tile.cols) {
            *v += scale * (((a1 - a0) - (b1 - b0)) * inv_w);
        }
        below = above;
    }
    narrow
}

/// The merged entries of a row's axes after the first (the unused second slot, in 2D, a copy
/// of the first), if each has at most [`MERGED`].
#[inline(always)]
fn row_entries(rest: &[AxisWeights]) -> Option<[Merged; 2]> {
    match rest {
        [y] => Merged::of(y).map(|y| [y, y]),
        [y, z] => Some([Merged::of(y)?, Merged::of(z)?]),
        _ => None,
    }
}

/// A 2D texel of several cells through the tables: its `x` edges through the row's sums, its
/// interior run (whose `Ψ̂` is 0) through `B` summed over it, one window per edge of `y`.
#[inline]
fn tabled_texel(tables: Tables2<'_>, x: &AxisWeights, y: &AxisWeights, sums: &RowSums) -> f64 {
    let mut m = 0.0;
    for e in x.edges() {
        m += e.psi * sums.a[usize::from(e.residue)] + e.w * sums.b[usize::from(e.residue)];
    }
    let run = x.run();
    let mut inner = 0.0;
    for ey in y.edges() {
        inner += ey.psi * tables.run1(ey.residue, run.start, run.len);
    }
    m + run.weight * inner
}

/// A tile column's weights, as its layer's [`Mode`] reads them.
#[derive(Clone, Copy)]
enum Column {
    /// An end not finite: the column's texels are NaN.
    Nan,
    /// The separable sums' merged entries.
    Merged(Merged),
    /// The weights themselves: the other modes, and separable columns with too many entries.
    Axis(AxisWeights),
}

/// How [`add_row_sums_layer`] sums a layer's texels. (2D texels of a cell or more on a field
/// with prefix-sum tables take [`add_summed_layer`] before these.)
enum Mode {
    /// Each row's `A` and `B` over every lattice column its tile's texels touch.
    Separable,
    /// 2D texels of several cells on a field with prefix-sum tables: `A` and `B` at the
    /// columns' edge points only (each with one window for the row's run), and each texel's
    /// interior run as one window per edge of the row (the tables' `run1`).
    Tabled(Tables2<'static>),
    /// Texel by texel, by the large-box strategies.
    PerTexel,
}

/// `(A, B)` at lattice column `r` for a row `y` through the tables: `A` over `y`'s edges and,
/// as one window, its run; `B` over its edges (the run's `Ψ̂` is 0).
#[inline]
fn tabled_row_sums(perm: &[u8; 256], tables: Tables2<'_>, y: &AxisWeights, r: u8) -> (f64, f64) {
    let first = perm[usize::from(r)];
    let (mut a, mut b) = (0.0, 0.0);
    for e in y.edges() {
        let g = grad_of::<2>(perm[usize::from(first.wrapping_add(e.residue))]);
        a += e.w * g[0];
        b += e.psi * g[1];
    }
    let run = y.run();
    (a + run.weight * tables.run0(first.wrapping_add(run.start), run.len), b)
}

macro_rules! perlin_grids {
    ($(($name:ident, $d:literal, $pointwise:ident)),*) => {
        impl Perlin {
            $(
                #[doc = concat!("[`", stringify!($pointwise), "`](Self::", stringify!($pointwise), ") over every texel of `grid` ([`Grid::cells`]) into `out`, in the grid's order, computed separably: each row's sums are shared by its texels, so a texel of up to 2 cells costs a few multiply-adds once its row's are done; in 2D with period 256, a texel of a cell or more is the difference of its four corners' integrals, each shared by the texels around it (docs/MATH.md §9).\n\nThe values agree with the texel-by-texel `", stringify!($pointwise), "` to rounding (well within the accuracy contract's 1e-12 in `f64`; in `f32` the same value or a neighbour), for any grid, field and origin (a texel with a coordinate that is not finite is NaN); the same on every platform. No allocation.\n\n# Errors\n[`GridError::OutputLength`] if `out.len() != grid.len()`.\n\n```\n# extern crate inoise_core as inoise;\nuse inoise::{Grid, Perlin};\nlet n = Perlin::improved();\nlet grid = Grid::new([0.3f64; ", stringify!($d), "], [0.125; ", stringify!($d), "], [9; ", stringify!($d), "])?;\nlet mut out = vec![0.0; grid.len()];\nn.", stringify!($name), "(&grid, &mut out)?;\nfor ((lo, hi), v) in grid.cells().zip(&out) {\n    assert!((v - n.", stringify!($pointwise), "(lo, hi)).abs() < 1e-12);\n}\n# Ok::<(), inoise::GridError>(())\n```")]
                pub fn $name<T: Float>(&self, grid: &Grid<T, $d>, out: &mut [T]) -> Result<(), GridError> {
                    texel_means(grid, out, &|visit| {
                        visit(&Layer { field: self, frequency: 1.0, shift: [0.0; $d], amplitude: 1.0 });
                    })
                }
            )*
        }
    };
}

perlin_grids!((inoise2_grid, 2, inoise2), (inoise3_grid, 3, inoise3));

macro_rules! fbm_grids {
    ($(($name:ident, $d:literal, $pointwise:ident, $perlin:ident)),*) => {
        impl Fbm {
            $(
                #[doc = concat!("[`", stringify!($pointwise), "`](Self::", stringify!($pointwise), ") over every texel of `grid` ([`Grid::cells`]) into `out`, in the grid's order, computed separably octave by octave, as [`Perlin::", stringify!($perlin), "`] is.\n\nThe values agree with the texel-by-texel `", stringify!($pointwise), "` to rounding (in `f64` within 1e-12 times the sum of the octaves' amplitudes; in `f32` the same value or a neighbour). No allocation.\n\n# Errors\n[`GridError::OutputLength`] if `out.len() != grid.len()`.\n\n```\n# extern crate inoise_core as inoise;\nuse inoise::{Fbm, Grid, Perlin};\nlet f = Fbm::new(Perlin::improved(), 5, 2.0, 0.5)?;\nlet grid = Grid::new([-1.7f64; ", stringify!($d), "], [0.25; ", stringify!($d), "], [6; ", stringify!($d), "])?;\nlet mut out = vec![0.0; grid.len()];\nf.", stringify!($name), "(&grid, &mut out)?;\nfor ((lo, hi), v) in grid.cells().zip(&out) {\n    assert!((v - f.", stringify!($pointwise), "(lo, hi)).abs() < 1e-12);\n}\n# Ok::<(), Box<dyn std::error::Error>>(())\n```")]
                pub fn $name<T: Float>(&self, grid: &Grid<T, $d>, out: &mut [T]) -> Result<(), GridError> {
                    texel_means(grid, out, &|visit| {
                        for octave in self.octaves() {
                            let field = self.octave_noise(&octave);
                            visit(&Layer {
                                field: &field,
                                frequency: octave.frequency,
                                shift: octave.shift::<$d>(),
                                amplitude: octave.amplitude,
                            });
                        }
                    })
                }
            )*
        }
    };
}

fbm_grids!((ifbm2_grid, 2, ifbm2, inoise2_grid), (ifbm3_grid, 3, ifbm3, inoise3_grid));
