//! Grids of points on a backend: the grid's first axis a block of columns at a time, each
//! block split and weighted once ([`kernel::grid_columns`]) and then run down every row of the
//! grid ([`kernel::grid_noise`]), whose other coordinates are split once per row. The
//! elements the kernel leaves (huge or non-finite coordinates) take the scalar core, point by
//! point, as do fields periodic on one of the grid's axes (see `entry.rs`).

use inoise_core::Perlin;
use inoise_core::kernel::{self, Job, Simd, Tables};

use super::{GradElement, GridSlices, Prepare, STAGE};
use crate::backend::Batchable;
use crate::batch::BatchFloat;

/// A grid's coordinates and the slice of its values, as the grid job sees them.
pub(crate) trait GridRows<const D: usize> {
    /// Points per axis.
    fn size(&self) -> [usize; D];
    /// Coordinate `i` of axis `axis`, in `f64`.
    fn coordinate(&self, axis: usize, i: usize) -> f64;
    /// The values of elements `x0..x0 + values.len()` of row `row` (the rows numbered over the
    /// axes after the first, in storage order); those whose bit in `computed` is clear are
    /// taken from the scalar core instead.
    fn put_row(&mut self, perlin: &Perlin, row: usize, x0: usize, values: &[f64], computed: u64);
    /// Every element from the pointwise function, in storage order.
    fn pointwise(&mut self, perlin: &Perlin);
}

impl<T: BatchFloat, G: GradElement<T, D>, const D: usize> GridRows<D> for GridSlices<'_, T, G, D> {
    fn size(&self) -> [usize; D] {
        self.grid.size()
    }

    fn coordinate(&self, axis: usize, i: usize) -> f64 {
        self.grid.coordinate(axis, i).map_or(0.0, |x| x.to_f64())
    }

    fn put_row(&mut self, perlin: &Perlin, row: usize, x0: usize, values: &[f64], computed: u64) {
        let size = self.grid.size();
        let start = row.saturating_mul(size[0]).saturating_add(x0);
        let Some(out) = self.out.get_mut(start..) else { return };
        let n = values.len().min(out.len());
        let all = if n >= 64 { u64::MAX } else { (1 << n) - 1 };
        if computed & all == all {
            // The usual case, as a loop the compiler vectorises.
            for (o, &v) in out.iter_mut().zip(values) {
                *o = T::from_f64(v);
            }
            return;
        }
        for (i, (o, &v)) in out.iter_mut().zip(values).enumerate() {
            if i < 64 && computed >> i & 1 == 1 {
                *o = T::from_f64(v);
            } else if let Some(index) = self.grid.index(start + i) {
                *o = point_noise(perlin, self.grid.point(index));
            }
        }
    }

    fn pointwise(&mut self, perlin: &Perlin) {
        for (o, p) in self.out.iter_mut().zip(self.grid.points()) {
            *o = point_noise(perlin, p);
        }
    }
}

/// The pointwise noise of a grid's point, `perlin.noise2(p)` or `perlin.noise3(p)`.
#[inline(always)]
fn point_noise<T: BatchFloat, const D: usize>(perlin: &Perlin, p: [T; D]) -> T {
    const { assert!(D == 2 || D == 3, "grids of points are 2D or 3D") };
    let at = |e: usize| p.get(e).copied().unwrap_or(p[0]);
    match D {
        2 => perlin.noise2([at(0), at(1)]),
        _ => perlin.noise3([at(0), at(1), at(2)]),
    }
}

/// The noise over a grid: what the grid entry points dispatch to a backend.
pub(crate) struct GridRun<'a, const D: usize> {
    pub(crate) perlin: &'a Perlin,
    pub(crate) rows: &'a mut dyn GridRows<D>,
}

impl<const D: usize> Batchable for GridRun<'_, D> {
    fn on<S: Simd>(self, s: S) {
        let tables = s.run(Prepare::<D> { perm: self.perlin.permutation(), fade: self.perlin.fade() });
        s.run(GridPoints { tables: &tables, perlin: self.perlin, rows: self.rows });
    }

    /// Point by point on the scalar core.
    fn on_scalar(self) {
        self.rows.pointwise(self.perlin);
    }
}

/// The [`Job`] that evaluates a whole grid: for each block of columns, every row.
struct GridPoints<'a, 't, S: Simd, const D: usize> {
    tables: &'a Tables<'t, S, D>,
    perlin: &'a Perlin,
    rows: &'a mut dyn GridRows<D>,
}

impl<S: Simd, const D: usize> Job<S> for GridPoints<'_, '_, S, D> {
    type Output = ();
    #[inline(always)]
    fn run(self, s: S) {
        let size = self.rows.size();
        let rows: usize = size.iter().skip(1).product();
        let block = S::LANES * S::CHUNKS;
        let mut xs = [0.0; STAGE];
        let mut values = [0.0; STAGE];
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
            let mut xb = s.block(s.splat(0.0));
            for (c, x) in xb.as_mut().iter_mut().zip(xs.chunks_exact(S::LANES)) {
                *c = s.load(x);
            }
            let mut columns = kernel::grid_columns::<S, D, 0>(s, self.tables, &xb, chunks);
            let mut index = [0usize; D];
            let mut row_at = [0.0; D];
            for (e, y) in row_at.iter_mut().enumerate().skip(1) {
                *y = self.rows.coordinate(e, 0);
            }
            for row in 0..rows {
                let r = kernel::grid_noise::<S, D, 0>(s, self.tables, &mut columns, row_at);
                for (c, o) in r.value.as_ref().iter().take(chunks).zip(values.chunks_mut(S::LANES)) {
                    s.store(*c, o);
                }
                self.rows.put_row(self.perlin, row, x0, &values[..n], r.computed);
                // The next row: the axes after the first, the second fastest.
                for e in 1..D {
                    index[e] += 1;
                    if index[e] < size[e] {
                        row_at[e] = self.rows.coordinate(e, index[e]);
                        break;
                    }
                    index[e] = 0;
                    row_at[e] = self.rows.coordinate(e, 0);
                }
            }
            x0 += block;
        }
    }
}
