//! Grids of points on a backend: the grid's first axis a block of columns at a time, each
//! block split and weighted once ([`kernel::grid_columns`]) and then run down every row of the
//! grid ([`kernel::grid_noise`]), whose other coordinates are split once per row. An fBm is
//! its octaves' grids, each block of columns prepared once per octave and each row's values
//! summed over the octaves as `Fbm::fbm2` sums them. The elements the kernel leaves (huge or
//! non-finite coordinates) take the scalar core, point by point, as do fields periodic on one
//! of the grid's axes (see `entry.rs`).

use inoise_core::kernel::{self, GridColumns, Job, Simd, Tables};
use inoise_core::{Fbm, Octave, Perlin};

use super::{Field, GradElement, GridSlices, Prepare, STAGE, add_octave};
use crate::backend::Batchable;
use crate::batch::BatchFloat;

/// A grid's coordinates and the slice of its values, as the grid job sees them.
pub(crate) trait GridRows<const D: usize> {
    /// Points per axis.
    fn size(&self) -> [usize; D];
    /// Coordinate `i` of axis `axis`, in `f64`.
    fn coordinate(&self, axis: usize, i: usize) -> f64;
    /// The values of elements `x0..x0 + values.len()` of row `row` (the rows numbered over the
    /// axes after the first, in storage order) and, where the grid has a slice of gradients,
    /// their gradients from `grads` (one row per component, of which the first
    /// `values.len()` are read; empty without gradients); those whose bit in `computed` is
    /// clear are taken from the scalar core instead.
    fn put_row(
        &mut self,
        field: Field<'_>,
        row: usize,
        x0: usize,
        values: &[f64],
        grads: &[[f64; STAGE]],
        computed: u64,
    );
    /// Every element from the pointwise function, in storage order.
    fn pointwise(&mut self, field: Field<'_>);
}

impl<T: BatchFloat, G: GradElement<T, D>, const D: usize> GridRows<D> for GridSlices<'_, T, G, D> {
    fn size(&self) -> [usize; D] {
        self.grid.size()
    }

    fn coordinate(&self, axis: usize, i: usize) -> f64 {
        self.grid.coordinate(axis, i).map_or(0.0, |x| x.to_f64())
    }

    fn put_row(
        &mut self,
        field: Field<'_>,
        row: usize,
        x0: usize,
        values: &[f64],
        grads: &[[f64; STAGE]],
        computed: u64,
    ) {
        let size = self.grid.size();
        let start = row.saturating_mul(size[0]).saturating_add(x0);
        let Some(out) = self.out.get_mut(start..) else { return };
        let n = values.len().min(out.len());
        let all = if n >= 64 { u64::MAX } else { (1 << n) - 1 };
        let slots = self.grads.get_mut(start..).unwrap_or(&mut []);
        if computed & all == all {
            // The usual case, as loops the compiler vectorises.
            for (o, &v) in out.iter_mut().zip(values) {
                *o = T::from_f64(v);
            }
            for (e, component) in grads.iter().enumerate() {
                for (slot, &g) in slots.iter_mut().zip(component).take(n) {
                    slot.set(e, g);
                }
            }
            return;
        }
        for (i, (o, &v)) in out.iter_mut().zip(values).enumerate() {
            let slot = slots.get_mut(i);
            if i < 64 && computed >> i & 1 == 1 {
                *o = T::from_f64(v);
                if let Some(slot) = slot {
                    for (e, component) in grads.iter().enumerate() {
                        slot.set(e, component.get(i).copied().unwrap_or(f64::NAN));
                    }
                }
            } else if let Some(index) = self.grid.index(start + i) {
                *o = point_value(field, self.grid.point(index), slot);
            }
        }
    }

    fn pointwise(&mut self, field: Field<'_>) {
        let mut slots = self.grads.iter_mut();
        for (o, p) in self.out.iter_mut().zip(self.grid.points()) {
            *o = point_value(field, p, slots.next());
        }
    }
}

/// The pointwise value of a grid's point: `noise2(p)` or `noise3(p)` of a plain field,
/// `fbm2(p)` or `fbm3(p)` of an fBm; with a gradient slot, the `_deriv` function's value and
/// gradient.
#[inline(always)]
fn point_value<T: BatchFloat, G: GradElement<T, D>, const D: usize>(
    field: Field<'_>,
    p: [T; D],
    grad: Option<&mut G>,
) -> T {
    const { assert!(D == 2 || D == 3, "grids of points are 2D or 3D") };
    let at = |e: usize| p.get(e).copied().unwrap_or(p[0]);
    let (p2, p3) = ([at(0), at(1)], [at(0), at(1), at(2)]);
    let Some(slot) = grad else {
        return match (field, D) {
            (Field::Perlin(n), 2) => n.noise2(p2),
            (Field::Perlin(n), _) => n.noise3(p3),
            (Field::Fbm(f), 2) => f.fbm2(p2),
            (Field::Fbm(f), _) => f.fbm3(p3),
        };
    };
    let mut put = |v: T, g: &[T]| {
        for (e, c) in g.iter().enumerate() {
            slot.set(e, c.to_f64());
        }
        v
    };
    match (field, D) {
        (Field::Perlin(n), 2) => {
            let (v, g) = n.noise2_deriv(p2);
            put(v, &g)
        }
        (Field::Perlin(n), _) => {
            let (v, g) = n.noise3_deriv(p3);
            put(v, &g)
        }
        (Field::Fbm(f), 2) => {
            let (v, g) = f.fbm2_deriv(p2);
            put(v, &g)
        }
        (Field::Fbm(f), _) => {
            let (v, g) = f.fbm3_deriv(p3);
            put(v, &g)
        }
    }
}

/// The most octaves an fBm grid keeps a block of columns for: a longer fBm takes the batch
/// driver (`entry.rs`).
pub(crate) const GRID_OCTAVES: usize = 16;

/// Whether the grid job takes `fbm` over `D` axes: at most [`GRID_OCTAVES`] octaves, none of
/// them periodic on those axes (whose grids the kernels do not evaluate).
pub(crate) fn takes_fbm<const D: usize>(fbm: &Fbm) -> bool {
    fbm.octaves().count() <= GRID_OCTAVES
        && fbm.octaves().all(|o| fbm.octave_noise(&o).period().iter().take(D).all(|&p| p == 256))
}

/// The noise over a grid (with `G = D`, its gradient too): what the grid entry points
/// dispatch to a backend. An fBm must be one the grid job takes ([`takes_fbm`]).
pub(crate) struct GridRun<'a, const D: usize, const G: usize> {
    pub(crate) field: Field<'a>,
    pub(crate) rows: &'a mut dyn GridRows<D>,
}

impl<const D: usize, const G: usize> Batchable for GridRun<'_, D, G> {
    fn on<S: Simd>(self, s: S) {
        let noise: Perlin = match self.field {
            Field::Perlin(n) => *n,
            Field::Fbm(f) => f.noise(),
        };
        let tables = s.run(Prepare::<D> { perm: noise.permutation(), fade: noise.fade() });
        s.run(GridPoints::<S, D, G> { tables: &tables, field: self.field, rows: self.rows });
    }

    /// Point by point on the scalar core.
    fn on_scalar(self) {
        self.rows.pointwise(self.field);
    }
}

/// The [`Job`] that evaluates a whole grid: for each block of columns, every row.
struct GridPoints<'a, 't, S: Simd, const D: usize, const G: usize> {
    tables: &'a Tables<'t, S, D>,
    field: Field<'a>,
    rows: &'a mut dyn GridRows<D>,
}

impl<S: Simd, const D: usize, const G: usize> Job<S> for GridPoints<'_, '_, S, D, G> {
    type Output = ();
    #[inline(always)]
    fn run(self, s: S) {
        let size = self.rows.size();
        let block = S::LANES * S::CHUNKS;
        let mut xs = [0.0; STAGE];
        let mut out = RowOut { values: [0.0; STAGE], grads: [[0.0; STAGE]; G] };
        let mut octave = RowOut { values: [0.0; STAGE], grads: [[0.0; STAGE]; G] };
        // Each block's layers, in place (they are large: moved, they would be copied).
        let mut layers: [Option<(Option<Octave>, GridColumns<S, D>)>; GRID_OCTAVES] = [None; GRID_OCTAVES];
        let mut x0 = 0;
        while x0 < size[0] {
            let n = (size[0] - x0).min(block);
            for (i, x) in xs.iter_mut().enumerate().take(n) {
                *x = self.rows.coordinate(0, x0 + i);
            }
            let chunks = n.div_ceil(S::LANES);
            // The last chunk's lanes past the grid repeat its last column, so they lie in its
            // cells (`grid_columns` looks at every lane's cell).
            let last = xs.get(n.wrapping_sub(1)).copied().unwrap_or(0.0);
            for x in xs.iter_mut().take(chunks * S::LANES).skip(n) {
                *x = last;
            }
            // An fBm is one layer per octave, lowest first; a plain field one layer without
            // an octave, its columns as they are. One loop for both, whose count is known
            // only at run time, so the compiler neither unrolls it into a copy of the kernel
            // per octave nor compiles the columns twice.
            let octaves = match self.field {
                Field::Fbm(f) => Some(f.octaves()),
                Field::Perlin(_) => None,
            };
            let plain = octaves.is_none().then_some(None);
            let mut count = 0;
            for (layer, o) in layers.iter_mut().zip(octaves.into_iter().flatten().map(Some).chain(plain)) {
                *layer = Some((o, columns_at::<S, D, G>(s, self.tables, &xs, chunks, o.as_ref())));
                count += 1;
            }
            let mut eval =
                LayerRows { s, tables: self.tables, layers: &mut layers, count, chunks, octave: &mut octave };
            each_row(&mut *self.rows, self.field, (x0, n), &mut out, &mut eval);
            x0 += block;
        }
    }
}

/// A row of a block of columns: each element's value and, for `G = D`, gradient.
struct RowOut<const G: usize> {
    values: [f64; STAGE],
    grads: [[f64; STAGE]; G],
}

/// A block of columns of every layer (one for a plain field, each octave's for an fBm), row
/// by row.
struct LayerRows<'a, 't, S: Simd, const D: usize, const G: usize> {
    s: S,
    tables: &'a Tables<'t, S, D>,
    /// Each layer's octave (`None`: a plain field's one layer) and columns.
    layers: &'a mut [Option<(Option<Octave>, GridColumns<S, D>)>; GRID_OCTAVES],
    /// The layers in use, the first `count`.
    count: usize,
    chunks: usize,
    /// One octave's row, for an fBm.
    octave: &'a mut RowOut<G>,
}

impl<S: Simd, const D: usize, const G: usize> LayerRows<'_, '_, S, D, G> {
    /// The row whose coordinates after the first are `row[1..]`, into `out`; returns the
    /// elements computed. For an fBm, `Σ amplitude · noise` over the octaves in order, from
    /// `+0`, each at `row · frequency + shift`, and for `G = D` the gradients summed with
    /// `amplitude · frequency`: `Fbm::fbm2_deriv`'s sums, operation for operation.
    #[inline(always)]
    fn row(&mut self, row: [f64; D], out: &mut RowOut<G>) -> u64 {
        let (s, chunks) = (self.s, self.chunks);
        let octave = &mut *self.octave;
        let mut computed = u64::MAX;
        for (k, (o, columns)) in self.layers.iter_mut().take(self.count).flatten().enumerate() {
            let Some(o) = o else {
                // A plain field's layer: its values are the row's, as they are.
                computed &= s.run(RowJob { tables: self.tables, columns, row, chunks, out: &mut *out });
                continue;
            };
            if k == 0 {
                for v in out.values.iter_mut().chain(out.grads.iter_mut().flatten()) {
                    *v = 0.0;
                }
            }
            let at = o.apply(row);
            computed &= s.run(RowJob { tables: self.tables, columns, row: at, chunks, out: &mut *octave });
            add_octave(
                (&mut out.values, &mut out.grads),
                o,
                (&octave.values, &octave.grads),
                chunks * S::LANES,
            );
        }
        computed
    }
}

/// [`grid_row`] as a stage of its own ([`Simd::run`]): the row kernel compiled once per
/// backend, dimension and gradient count, apart from the loops over rows and octaves that
/// call it once per row of a block (LLVM's time grows faster than the size of a function).
struct RowJob<'a, 't, S: Simd, const D: usize, const G: usize> {
    tables: &'a Tables<'t, S, D>,
    columns: &'a mut GridColumns<S, D>,
    row: [f64; D],
    chunks: usize,
    out: &'a mut RowOut<G>,
}

impl<S: Simd, const D: usize, const G: usize> Job<S> for RowJob<'_, '_, S, D, G> {
    type Output = u64;
    #[inline(always)]
    fn run(self, s: S) -> u64 {
        grid_row(s, self.tables, self.columns, self.row, self.chunks, self.out)
    }
}

/// [`kernel::grid_noise`] on one row into `out`; returns the elements computed.
#[inline(always)]
fn grid_row<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    columns: &mut GridColumns<S, D>,
    row: [f64; D],
    chunks: usize,
    out: &mut RowOut<G>,
) -> u64 {
    let r = kernel::grid_noise::<S, D, G>(s, tables, columns, row);
    for (c, o) in r.value.as_ref().iter().take(chunks).zip(out.values.chunks_mut(S::LANES)) {
        s.store(*c, o);
    }
    for (component, g) in out.grads.iter_mut().zip(&r.grad) {
        for (c, o) in g.as_ref().iter().take(chunks).zip(component.chunks_mut(S::LANES)) {
            s.store(*c, o);
        }
    }
    r.computed
}

/// The block's columns `xs` (`chunks` chunks of them) as they are or, with an octave, as it
/// samples them ([`Octave::apply`] on the first axis, which even at frequency 1 and shift 0
/// turns `−0` into `+0`).
#[inline(always)]
fn columns_at<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    xs: &[f64; STAGE],
    chunks: usize,
    octave: Option<&Octave>,
) -> GridColumns<S, D> {
    let mut lanes = *xs;
    if let Some(o) = octave {
        for l in &mut lanes {
            [*l] = o.apply([*l]);
        }
    }
    let mut xb = s.block(s.splat(0.0));
    for (c, l) in xb.as_mut().iter_mut().zip(lanes.chunks_exact(S::LANES)) {
        *c = s.load(l);
    }
    kernel::grid_columns::<S, D, G>(s, tables, &xb, chunks)
}

/// `eval.row(row, out)` for every row of the block of `n` columns from `x0`, rows in storage
/// order with `row` their coordinates (the first not read); each row's values and gradients
/// (the first `n` of each) go to [`GridRows::put_row`] with the mask `eval` returns.
#[inline(always)]
fn each_row<S: Simd, const D: usize, const G: usize>(
    rows: &mut dyn GridRows<D>,
    field: Field<'_>,
    (x0, n): (usize, usize),
    out: &mut RowOut<G>,
    eval: &mut LayerRows<'_, '_, S, D, G>,
) {
    let size = rows.size();
    let count: usize = size.iter().skip(1).product();
    let mut index = [0usize; D];
    let mut row_at = [0.0; D];
    for (e, y) in row_at.iter_mut().enumerate().skip(1) {
        *y = rows.coordinate(e, 0);
    }
    for row in 0..count {
        let computed = eval.row(row_at, out);
        rows.put_row(field, row, x0, out.values.get(..n).unwrap_or(&[]), &out.grads, computed);
        // The next row: the axes after the first, the second fastest.
        for e in 1..D {
            index[e] += 1;
            if index[e] < size[e] {
                row_at[e] = rows.coordinate(e, index[e]);
                break;
            }
            index[e] = 0;
            row_at[e] = rows.coordinate(e, 0);
        }
    }
}
