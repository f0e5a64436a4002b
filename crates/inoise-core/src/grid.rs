//! Regular grids of points and of texels: the layout the grid batches of `inoise-simd`
//! evaluate, and the pointwise definition they are tested against.

use core::fmt;

use crate::float::{Float, sealed::Sealed};

/// Why [`Grid::new`] refused a grid, or a grid's output could not be written
/// ([`GridError::OutputLength`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GridError {
    /// The step on this axis is zero (every point of the axis would coincide).
    ZeroStep(usize),
    /// The step on this axis is NaN or infinite.
    NonFiniteStep(usize),
    /// The number of points, the product of the sizes, does not fit in `usize`.
    TooLarge,
    /// An output slice does not have one element per point of the grid.
    OutputLength {
        /// The grid's number of points.
        expected: usize,
        /// The slice's length.
        found: usize,
    },
}

impl fmt::Display for GridError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::ZeroStep(a) => write!(f, "grid step on axis {a} is zero"),
            Self::NonFiniteStep(a) => write!(f, "grid step on axis {a} is not finite"),
            Self::TooLarge => write!(f, "grid has more points than usize can count"),
            Self::OutputLength { expected, found } => {
                write!(f, "the grid has {expected} elements but the output has {found}")
            }
        }
    }
}

impl core::error::Error for GridError {}

/// A regular grid of `size[0] × … × size[D − 1]` points: point `index` is
/// `origin[a] + step[a] · index[a]` on each axis `a`, and texel `index` the box from that point
/// to the next point on every axis ([`Grid::cell`]).
///
/// Element `index` of a grid's output is stored at
/// `index[0] + size[0] · (index[1] + size[1] · (index[2] + …))`: `x` varies fastest, as in a
/// row-major image or a voxel volume indexed `[z][y][x]`.
///
/// Coordinates are computed in `T` (`f32` or `f64`) exactly as written, one multiplication and
/// one addition, both rounded to `T` ([`Grid::point`]); the noise of a point is then the noise
/// of those coordinates. A texel's high corner is the next texel's low corner to the bit, so
/// the texels of a grid tile its region with neither gap nor overlap.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Grid, Perlin};
/// let grid = Grid::new([0.0f32, 10.0], [0.125, -0.25], [64, 32])?;
/// assert_eq!(grid.len(), 64 * 32);
/// assert_eq!(grid.point([3, 2]), [0.375, 9.5]);
/// assert_eq!(grid.cell([3, 2]), ([0.375, 9.5], [0.5, 9.25]));
/// // The pointwise definition of a grid of noise, in storage order:
/// let n = Perlin::improved();
/// let values: Vec<f32> = grid.points().map(|p| n.noise2(p)).collect();
/// assert_eq!(values[3 + 64 * 2], n.noise2([0.375f32, 9.5]));
/// # Ok::<(), inoise::GridError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid<T, const D: usize> {
    /// The point of index 0 of the grid this one is a window of (itself, unless made by
    /// [`Grid::window`]).
    origin: [T; D],
    step: [T; D],
    /// This grid's first index in that grid's, per axis.
    start: [usize; D],
    size: [usize; D],
    len: usize,
}

impl<T: Float, const D: usize> Grid<T, D> {
    /// The grid of `size[a]` points on each axis `a`, from `origin` by `step`.
    ///
    /// A negative step runs the axis backwards; an origin of NaN or ±∞ is accepted (the noise
    /// of such points is NaN). A size of zero on some axis gives an empty grid.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Grid, GridError};
    /// assert!(Grid::new([0.0f64; 3], [0.5; 3], [4, 4, 4]).is_ok());
    /// assert_eq!(Grid::new([0.0f64; 2], [0.5, 0.0], [4, 4]), Err(GridError::ZeroStep(1)));
    /// assert_eq!(Grid::new([0.0f32; 2], [f32::NAN, 1.0], [4, 4]), Err(GridError::NonFiniteStep(0)));
    /// assert_eq!(Grid::new([0.0f64; 2], [1.0; 2], [usize::MAX, 2]), Err(GridError::TooLarge));
    /// assert!(Grid::new([0.0f64; 3], [1.0; 3], [usize::MAX, 2, 0])?.is_empty());
    /// # Ok::<(), GridError>(())
    /// ```
    ///
    /// # Errors
    /// [`GridError`] for a zero or non-finite step, or a number of points beyond `usize`.
    pub fn new(origin: [T; D], step: [T; D], size: [usize; D]) -> Result<Self, GridError> {
        const { assert!(D >= 1 && D <= 4, "grids have 1 to 4 dimensions") };
        for (a, s) in step.iter().enumerate() {
            let s = s.to_f64();
            if !s.is_finite() {
                return Err(GridError::NonFiniteStep(a));
            }
            if s == 0.0 {
                return Err(GridError::ZeroStep(a));
            }
        }
        Ok(Self { origin, step, start: [0; D], size, len: Self::count(size)? })
    }

    /// The part of this grid of `size` points from index `start` (on each axis; it may reach
    /// past this grid's own points): its points are this grid's, `origin + step · (start +
    /// index)` computed as [`Grid::point`] computes them here, bit for bit, and its texels this
    /// grid's texels. So grids of its windows (a tile, a chunk of a distributed array, a
    /// thread's share) are this grid's values, whatever the step; a new grid from the window's
    /// first point would round its coordinates anew.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.1f64, -3.0], [0.1, 0.3], [100, 50])?;
    /// let w = g.window([17, 20], [10, 5])?;
    /// assert_eq!(w.point([2, 3]), g.point([19, 23]));
    /// assert_eq!(w.cell([0, 0]), g.cell([17, 20]));
    /// assert_eq!((w.size(), w.len()), ([10, 5], 50));
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    ///
    /// # Errors
    /// [`GridError::TooLarge`] if an index of the window (`start + size` on some axis) or its
    /// number of points does not fit in `usize`.
    pub fn window(&self, start: [usize; D], size: [usize; D]) -> Result<Self, GridError> {
        let mut first = self.start;
        for ((f, &s), &n) in first.iter_mut().zip(&start).zip(&size) {
            *f = f.checked_add(s).ok_or(GridError::TooLarge)?;
            f.checked_add(n).ok_or(GridError::TooLarge)?;
        }
        Ok(Self { origin: self.origin, step: self.step, start: first, size, len: Self::count(size)? })
    }

    /// The number of points of a grid of `size`: an axis of no points empties the grid,
    /// however long the others.
    fn count(size: [usize; D]) -> Result<usize, GridError> {
        if size.contains(&0) {
            Ok(0)
        } else {
            size.iter().try_fold(1usize, |n, &s| n.checked_mul(s)).ok_or(GridError::TooLarge)
        }
    }

    /// The first point: the `origin` given to [`Grid::new`], or for a [`Grid::window`] its
    /// grid's point at the window's start.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([1.5f64, 2.0], [0.5; 2], [2, 2])?;
    /// assert_eq!(g.origin(), [1.5, 2.0]);
    /// assert_eq!(g.window([1, 0], [1, 2])?.origin(), [2.0, 2.0]);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    pub fn origin(&self) -> [T; D] {
        // A grid's own origin as given (`−0.0 + step · 0` would be `+0.0`).
        let mut p = self.point([0; D]);
        for ((pa, &o), &first) in p.iter_mut().zip(&self.origin).zip(&self.start) {
            if first == 0 {
                *pa = o;
            }
        }
        p
    }

    /// The spacing of the points on each axis.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.0f64; 2], [0.5, -1.0], [2, 2])?;
    /// assert_eq!(g.step(), [0.5, -1.0]);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    pub fn step(&self) -> [T; D] {
        self.step
    }

    /// The number of points on each axis.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.0f64; 3], [0.5; 3], [8, 4, 2])?;
    /// assert_eq!(g.size(), [8, 4, 2]);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    pub fn size(&self) -> [usize; D] {
        self.size
    }

    /// The number of points (or texels): the product of the sizes.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.0f64; 3], [0.5; 3], [8, 4, 2])?;
    /// assert_eq!(g.len(), 64);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the grid has no points (a size of zero on some axis).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.0f64; 2], [0.5; 2], [8, 0])?;
    /// assert!(g.is_empty());
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Point `index`: `origin[a] + step[a] * (index[a] as T)` on each axis `a` (for a
    /// [`Grid::window`], its grid's origin and index `start + index`), in `T`, each
    /// operation rounded (no fused multiply-add). Any index is accepted, inside the grid or
    /// not; `index[a] as T` rounds to the nearest `T` where the index has more bits than `T`'s
    /// mantissa.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.1f64, 0.0], [0.1, 1.0], [10, 10])?;
    /// assert_eq!(g.point([2, 3]), [0.1 + 0.1 * 2.0, 3.0]);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn point(&self, index: [usize; D]) -> [T; D] {
        let mut p = self.origin;
        for (((pa, &s), &i), &first) in p.iter_mut().zip(&self.step).zip(&index).zip(&self.start) {
            // Past `usize` (an index far outside a window) the index saturates.
            *pa = <T as Sealed>::grid_coordinate(*pa, s, first.saturating_add(i));
        }
        p
    }

    /// Coordinate `axis` of the points whose index on that axis is `i`: [`Grid::point`]'s
    /// value there, `origin[axis] + step[axis] * (i as T)` (each axis's coordinate depends on
    /// its own index alone); `None` for an axis the grid does not have.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.1f64, 0.0], [0.1, 1.0], [10, 10])?;
    /// assert_eq!(g.coordinate(0, 2), Some(g.point([2, 7])[0]));
    /// assert_eq!(g.coordinate(2, 0), None);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn coordinate(&self, axis: usize, i: usize) -> Option<T> {
        let i = self.start.get(axis)?.saturating_add(i);
        Some(<T as Sealed>::grid_coordinate(*self.origin.get(axis)?, *self.step.get(axis)?, i))
    }

    /// Texel `index`: the box from [`Grid::point`]`(index)` to the point one further on every
    /// axis, as `(lo, hi)` (for a negative step `hi < lo` on that axis, which the box means
    /// treat as the swapped interval).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.0f64; 2], [0.25; 2], [4, 4])?;
    /// assert_eq!(g.cell([1, 3]), ([0.25, 0.75], [0.5, 1.0]));
    /// // Neighbouring texels share their faces exactly.
    /// assert_eq!(g.cell([1, 3]).1[0], g.cell([2, 3]).0[0]);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn cell(&self, index: [usize; D]) -> ([T; D], [T; D]) {
        let mut next = index;
        for i in &mut next {
            *i = i.saturating_add(1);
        }
        (self.point(index), self.point(next))
    }

    /// The index of the element stored at `position` (`x` fastest), or `None` past the end.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.0f64; 3], [1.0; 3], [4, 3, 2])?;
    /// assert_eq!(g.index(0), Some([0, 0, 0]));
    /// assert_eq!(g.index(5), Some([1, 1, 0]));
    /// assert_eq!(g.index(23), Some([3, 2, 1]));
    /// assert_eq!(g.index(24), None);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    #[must_use]
    pub fn index(&self, position: usize) -> Option<[usize; D]> {
        if position >= self.len {
            return None;
        }
        let mut index = [0; D];
        let mut rest = position;
        for (i, &s) in index.iter_mut().zip(&self.size) {
            // `s > 0`: the grid is not empty.
            *i = rest % s;
            rest /= s;
        }
        Some(index)
    }

    /// Every point in storage order (`x` fastest).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let g = inoise::Grid::new([0.0f64; 2], [0.5; 2], [2, 2])?;
    /// let points: Vec<[f64; 2]> = g.points().collect();
    /// assert_eq!(points, [[0.0, 0.0], [0.5, 0.0], [0.0, 0.5], [0.5, 0.5]]);
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    pub fn points(&self) -> impl ExactSizeIterator<Item = [T; D]> + '_ {
        self.indices().map(|i| self.point(i))
    }

    /// Every texel in storage order (`x` fastest), as [`Grid::cell`] gives them.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Grid, Perlin};
    /// let g = Grid::new([0.0f64; 2], [0.5; 2], [2, 2])?;
    /// let n = Perlin::improved();
    /// // The pointwise definition of a grid of exact texel means.
    /// let means: Vec<f64> = g.cells().map(|(lo, hi)| n.inoise2(lo, hi)).collect();
    /// assert_eq!(means[1], n.inoise2([0.5, 0.0], [1.0, 0.5]));
    /// # Ok::<(), inoise::GridError>(())
    /// ```
    pub fn cells(&self) -> impl ExactSizeIterator<Item = ([T; D], [T; D])> + '_ {
        self.indices().map(|i| self.cell(i))
    }

    /// Every index in storage order.
    fn indices(&self) -> Indices<D> {
        Indices { size: self.size, next: [0; D], left: self.len }
    }
}

/// The indices of a grid in storage order.
struct Indices<const D: usize> {
    size: [usize; D],
    next: [usize; D],
    left: usize,
}

impl<const D: usize> Iterator for Indices<D> {
    type Item = [usize; D];

    fn next(&mut self) -> Option<[usize; D]> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        let current = self.next;
        for (i, &s) in self.next.iter_mut().zip(&self.size) {
            *i += 1;
            if *i < s {
                break;
            }
            *i = 0;
        }
        Some(current)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.left, Some(self.left))
    }
}

impl<const D: usize> ExactSizeIterator for Indices<D> {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_follow_the_formula_in_t() {
        let g = Grid::new([0.1f32, -3.0], [0.3, 1e-3], [5, 7]).unwrap_or_else(|e| panic!("{e}"));
        for (k, p) in g.points().enumerate() {
            let (i, j) = (k % 5, k / 5);
            #[allow(clippy::cast_precision_loss)]
            let expected = [0.1f32 + 0.3 * i as f32, -3.0 + 1e-3 * j as f32];
            assert_eq!(p.map(f32::to_bits), expected.map(f32::to_bits), "index {i}, {j}");
            assert_eq!(g.index(k), Some([i, j]));
        }
        assert_eq!(g.points().len(), 35);
    }

    #[test]
    fn empty_grids_have_no_points() {
        let g = Grid::new([0.0f64; 3], [1.0; 3], [4, 0, 4]).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((g.len(), g.points().count(), g.index(0)), (0, 0, None));
    }

    #[test]
    fn a_non_finite_origin_is_accepted() {
        let g = Grid::new([f64::NAN, f64::INFINITY], [1.0; 2], [2, 2]).unwrap_or_else(|e| panic!("{e}"));
        assert!(g.point([1, 1])[0].is_nan());
        assert_eq!(g.point([1, 1])[1], f64::INFINITY);
    }

    #[test]
    fn errors_name_the_axis() {
        assert_eq!(Grid::new([0.0f64; 3], [1.0, 1.0, -0.0], [1; 3]), Err(GridError::ZeroStep(2)));
        assert_eq!(
            Grid::new([0.0f64; 2], [f64::NEG_INFINITY, 1.0], [1; 2]),
            Err(GridError::NonFiniteStep(0))
        );
        assert_eq!(Grid::new([0.0f64; 3], [1.0; 3], [1 << 30, 1 << 30, 1 << 30]), Err(GridError::TooLarge));
        assert!(Grid::new([0.0f64; 1], [-2.0], [usize::MAX]).is_ok());
    }
}
