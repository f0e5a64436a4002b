//! A noise field with its prefix-sum tables on the heap (feature `alloc`), so seeded and
//! user permutations get the O(1) 2D and O(n) 3D box means that the reference permutation
//! has built in.

use alloc::boxed::Box;
use alloc::vec;
use core::fmt;

use crate::float::Float;
use crate::perlin::{Accel, Perlin};
use crate::tables::{Prefix0, Prefix1, Tables2, fill_prefix0, fill_prefix1};
use crate::tables3::{Inner2, Outer, Tables3, fill_inner, fill_outer};

/// A [`Perlin`] field with its 2D and 3D gradient prefix sums built at run time (385.5 KiB on
/// the heap), so [`inoise2`](Self::inoise2) costs O(1) for boxes of any size and
/// [`inoise3`](Self::inoise3) O(min(n, 256)), whatever the permutation. Use
/// [`perlin`](Self::perlin) for everything else (1D and 4D have no tables).
///
/// For the reference permutation with the `tables` feature the compile-time tables are
/// shared and nothing is allocated.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Perlin, TabledPerlin};
/// let plain = Perlin::seeded(7);
/// let tabled = TabledPerlin::new(plain);
/// let (lo, hi) = ([-300.25, 12.5], [411.0, 913.75]);
/// let (a, b): (f64, f64) = (tabled.inoise2(lo, hi), plain.inoise2(lo, hi));
/// assert!((a - b).abs() < 1e-12);
/// ```
#[derive(Clone)]
pub struct TabledPerlin {
    noise: Perlin,
    /// `None` when the compile-time tables of the reference permutation apply, or when the
    /// field is periodic on axis 0 or 1, where neither table applies (they hold sums over
    /// residues mod 256, which a shorter period does not follow; a call periodic on one of its
    /// axes takes the table-free path).
    heap: Option<Heap>,
}

/// The tables of one permutation: 2D (`s0`, `t1`) and 3D (`s3`, `t0`, `t2`), 385.5 KiB.
#[derive(Clone)]
struct Heap {
    s0: Prefix0,
    t1: Box<Prefix1>,
    s3: Outer,
    t0: Box<Inner2>,
    t2: Box<Inner2>,
}

/// 256 zeroed rows of 256 `i16` on the heap, never on a stack (a `Box::new` of an array
/// literal may pass through one in debug builds).
fn zeroed_rows() -> Box<[[i16; 256]; 256]> {
    let rows: Box<[[i16; 256]]> = vec![[0; 256]; 256].into_boxed_slice();
    match rows.try_into() {
        Ok(table) => table,
        // The slice was made with 256 rows just above, so its length is the array's.
        Err(_) => unreachable!("a 256-row slice converts to a 256-row array"),
    }
}

impl TabledPerlin {
    /// Builds the tables for `noise`'s permutation (about 200 000 additions). The tables
    /// follow the permutation's own period, 256, so a call on a field with a shorter period on
    /// one of the call's axes ([`Perlin::with_period`]) takes the table-free path (the same
    /// results as [`Perlin`]'s); a field periodic on axis 0 or 1 gets no tables at all.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let t = inoise::TabledPerlin::new(inoise::Perlin::seeded(1));
    /// assert_eq!(t.perlin(), &inoise::Perlin::seeded(1));
    /// ```
    #[must_use]
    pub fn new(noise: Perlin) -> Self {
        let reference = noise.reference_accel();
        let heap = if noise.is_periodic_in::<2>() || (reference.two.is_some() && reference.three.is_some()) {
            None
        } else {
            let (mut t1, mut t0, mut t2) = (zeroed_rows(), zeroed_rows(), zeroed_rows());
            let perm = noise.permutation();
            let (mut s0, mut s3) = ([0; 256], [[0; 256]; 2]);
            fill_prefix0(perm, &mut s0);
            fill_prefix1(perm, &mut t1);
            fill_outer(perm, &mut s3);
            fill_inner(perm, 0, &mut t0);
            fill_inner(perm, 2, &mut t2);
            Some(Heap { s0, t1, s3, t0, t2 })
        };
        Self { noise, heap }
    }

    /// The wrapped field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// assert_eq!(TabledPerlin::new(Perlin::classic()).perlin(), &Perlin::classic());
    /// ```
    #[must_use]
    pub const fn perlin(&self) -> &Perlin {
        &self.noise
    }

    fn accel(&self) -> Accel<'_> {
        match &self.heap {
            Some(h) => Accel {
                two: Some(Tables2::new(&h.s0, &h.t1, None)),
                three: Some(Tables3::new(self.noise.permutation(), &h.s3, &h.t0, &h.t2)),
            },
            None => self.noise.reference_accel(),
        }
    }

    /// [`Perlin::noise2`] of the wrapped field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let n = Perlin::seeded(3);
    /// assert_eq!(TabledPerlin::new(n).noise2([0.3, 0.7]), n.noise2([0.3, 0.7]));
    /// ```
    #[must_use]
    #[inline]
    pub fn noise2<T: Float>(&self, p: impl Into<[T; 2]>) -> T {
        self.noise.noise2(p)
    }

    /// The exact mean of [`noise2`](Self::noise2) over the box `[lo, hi]`, in O(1) for any
    /// box; the same contract as [`Perlin::inoise2`].
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let t = TabledPerlin::new(Perlin::seeded(11));
    /// let whole: f64 = t.inoise2([-f64::MAX, -f64::MAX], [f64::MAX, f64::MAX]);
    /// assert!(whole.abs() < 1e-12); // whole periods average to zero
    /// assert!(t.inoise2([0.0, f64::NAN], [1.0, 1.0]).is_nan());
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise2<T: Float>(&self, lo: impl Into<[T; 2]>, hi: impl Into<[T; 2]>) -> T {
        self.noise.box_mean(lo.into(), hi.into(), Some(&self.accel()))
    }

    /// [`Perlin::noise3`] of the wrapped field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let n = Perlin::seeded(3);
    /// assert_eq!(TabledPerlin::new(n).noise3([0.3, 0.7, 0.1]), n.noise3([0.3, 0.7, 0.1]));
    /// ```
    #[must_use]
    #[inline]
    pub fn noise3<T: Float>(&self, p: impl Into<[T; 3]>) -> T {
        self.noise.noise3(p)
    }

    /// The exact mean of [`noise3`](Self::noise3) over the box `[lo, hi]`, in O(min(n, 256))
    /// for a box spanning `n` cells on its first axis; the same contract as
    /// [`Perlin::inoise3`].
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let n = Perlin::seeded(5);
    /// let t = TabledPerlin::new(n);
    /// let (lo, hi) = ([0.25, -3.5, 10.0], [40.5, 2.0, 31.75]);
    /// let (a, b): (f64, f64) = (t.inoise3(lo, hi), n.inoise3(lo, hi));
    /// assert!((a - b).abs() < 1e-12);
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise3<T: Float>(&self, lo: impl Into<[T; 3]>, hi: impl Into<[T; 3]>) -> T {
        self.noise.box_mean(lo.into(), hi.into(), Some(&self.accel()))
    }
}

impl TabledPerlin {
    /// [`Perlin::noise2_deriv`] of the wrapped field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let n = Perlin::seeded(3);
    /// assert_eq!(TabledPerlin::new(n).noise2_deriv([0.3, 0.7]), n.noise2_deriv([0.3, 0.7]));
    /// ```
    #[must_use]
    #[inline]
    pub fn noise2_deriv<T: Float>(&self, p: impl Into<[T; 2]>) -> (T, [T; 2]) {
        self.noise.noise2_deriv(p)
    }

    /// [`Perlin::inoise2_deriv`] with this field's tables: O(1) for any box, gradient
    /// included.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let n = Perlin::seeded(11);
    /// let t = TabledPerlin::new(n);
    /// let (lo, hi) = ([-300.25, 12.5], [411.0, 913.75]);
    /// let ((a, ga), (b, gb)): ((f64, [f64; 2]), (f64, [f64; 2])) = (t.inoise2_deriv(lo, hi), n.inoise2_deriv(lo, hi));
    /// assert!((a - b).abs() < 1e-12 && (ga[0] - gb[0]).abs() < 1e-12 && (ga[1] - gb[1]).abs() < 1e-12);
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise2_deriv<T: Float>(&self, lo: impl Into<[T; 2]>, hi: impl Into<[T; 2]>) -> (T, [T; 2]) {
        self.noise.box_mean_deriv(lo.into(), hi.into(), Some(&self.accel()))
    }

    /// [`Perlin::noise3_deriv`] of the wrapped field.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let n = Perlin::seeded(3);
    /// assert_eq!(TabledPerlin::new(n).noise3_deriv([0.3, 0.7, 0.1]), n.noise3_deriv([0.3, 0.7, 0.1]));
    /// ```
    #[must_use]
    #[inline]
    pub fn noise3_deriv<T: Float>(&self, p: impl Into<[T; 3]>) -> (T, [T; 3]) {
        self.noise.noise3_deriv(p)
    }

    /// [`Perlin::inoise3_deriv`] with this field's tables, gradient included.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::{Perlin, TabledPerlin};
    /// let n = Perlin::seeded(5);
    /// let t = TabledPerlin::new(n);
    /// let (lo, hi) = ([0.25, -3.5, 10.0], [40.5, 2.0, 31.75]);
    /// let ((a, ga), (b, gb)): ((f64, [f64; 3]), (f64, [f64; 3])) = (t.inoise3_deriv(lo, hi), n.inoise3_deriv(lo, hi));
    /// assert!((a - b).abs() < 1e-12 && ga.iter().zip(gb).all(|(x, y)| (x - y).abs() < 1e-12));
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise3_deriv<T: Float>(&self, lo: impl Into<[T; 3]>, hi: impl Into<[T; 3]>) -> (T, [T; 3]) {
        self.noise.box_mean_deriv(lo.into(), hi.into(), Some(&self.accel()))
    }
}

impl From<Perlin> for TabledPerlin {
    /// [`TabledPerlin::new`].
    fn from(noise: Perlin) -> Self {
        Self::new(noise)
    }
}

impl fmt::Debug for TabledPerlin {
    /// The wrapped field only: the tables are derived from it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TabledPerlin").field("noise", &self.noise).finish_non_exhaustive()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::axis::AxisWeights;
    use crate::grad::{grad2, grad3};
    use crate::sum;

    /// Heap tables against the table-free sums, for seeded permutations and both fades, on
    /// boxes from a few cells to several periods.
    #[test]
    fn heap_tables_agree_with_the_table_free_path() {
        let mut next = crate::uniform_for_tests(5);
        for noise in [Perlin::seeded(1), Perlin::seeded(0xDEAD_BEEF).with_fade(crate::Fade::Cubic)] {
            let tabled = TabledPerlin::new(noise);
            assert!(tabled.heap.is_some());
            for _ in 0..200 {
                let lo = [next() * 2000.0 - 1000.0, next() * 2000.0 - 1000.0];
                let w = [next() * 900.0, next() * 900.0];
                let hi = [lo[0] + w[0], lo[1] + w[1]];
                let axes: [AxisWeights; 2] =
                    core::array::from_fn(|e| AxisWeights::mean(noise.fade(), lo[e], hi[e]));
                let plain = sum::contract(noise.permutation(), &axes, grad2);
                let fast: f64 = tabled.inoise2(lo, hi);
                assert!(
                    (fast - plain).abs() <= 1e-13,
                    "{lo:?}..{hi:?} ({:x?}..{:x?}): tabled {fast} plain {plain}",
                    lo.map(f64::to_bits),
                    hi.map(f64::to_bits)
                );
            }
        }
    }

    /// Heap 3D tables against the general sums: first axes from a few to several hundred
    /// cells (where the tabled path is chosen), inner axes of every kind.
    #[test]
    fn heap_3d_tables_agree_with_the_general_sums() {
        let mut next = crate::uniform_for_tests(17);
        for noise in [Perlin::seeded(3), Perlin::seeded(44).with_fade(crate::Fade::Cubic)] {
            let tabled = TabledPerlin::new(noise);
            for wx in [2.5, 9.0, 33.3, 90.0] {
                for wyz in [[0.3, 5.5], [12.0, 0.0], [300.0, 40.5], [1.5, 700.0]] {
                    let lo = [next() * 600.0 - 300.0, next() * 600.0 - 300.0, next() * 600.0 - 300.0];
                    let hi = [lo[0] + wx, lo[1] + wyz[0], lo[2] + wyz[1]];
                    let axes: [AxisWeights; 3] =
                        core::array::from_fn(|e| AxisWeights::mean(noise.fade(), lo[e], hi[e]));
                    let plain = sum::contract(noise.permutation(), &axes, grad3);
                    let fast: f64 = tabled.inoise3(lo, hi);
                    assert!(
                        (fast - plain).abs() <= 1e-13,
                        "{lo:?}..{hi:?} ({:x?}..{:x?}): tabled {fast:e} plain {plain:e}",
                        lo.map(f64::to_bits),
                        hi.map(f64::to_bits)
                    );
                }
            }
        }
    }

    #[cfg(feature = "tables")]
    #[test]
    fn reference_permutation_shares_the_static_tables() {
        assert!(TabledPerlin::new(Perlin::improved()).heap.is_none());
        assert!(TabledPerlin::new(Perlin::seeded(2)).heap.is_some());
    }
}
