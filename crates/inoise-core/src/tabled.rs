//! A noise field with its 2D prefix-sum tables on the heap (feature `alloc`), so seeded and
//! user permutations get the O(1) 2D box mean that the reference permutation has built in.

use alloc::boxed::Box;
use alloc::vec;
use core::fmt;

use crate::float::Float;
use crate::grad::grad2;
use crate::perlin::Perlin;
use crate::tables::{fill_prefix0, fill_prefix1, Prefix0, Prefix1, Tables2};

/// A [`Perlin`] field with its 2D gradient prefix sums built at run time (128.5 KiB on the
/// heap), so [`inoise2`](Self::inoise2) costs O(1) for boxes of any size whatever the
/// permutation. Every other function is the wrapped field's, value for value.
///
/// For the reference permutation with the `tables` feature the compile-time tables are
/// shared and nothing is allocated.
///
/// ```
/// use inoise_core::{Perlin, TabledPerlin};
/// let plain = Perlin::seeded(7);
/// let tabled = TabledPerlin::new(plain);
/// let (lo, hi) = ([-300.25, 12.5], [411.0, 913.75]);
/// let (a, b): (f64, f64) = (tabled.inoise2(lo, hi), plain.inoise2(lo, hi));
/// assert!((a - b).abs() < 1e-12);
/// ```
#[derive(Clone)]
pub struct TabledPerlin {
    noise: Perlin,
    s0: Prefix0,
    /// `None` when the compile-time tables of the reference permutation apply.
    t1: Option<Box<Prefix1>>,
}

impl TabledPerlin {
    /// Builds the tables for `noise`'s permutation (about 65 000 additions).
    ///
    /// ```
    /// let t = inoise_core::TabledPerlin::new(inoise_core::Perlin::seeded(1));
    /// assert_eq!(t.perlin(), &inoise_core::Perlin::seeded(1));
    /// ```
    #[must_use]
    pub fn new(noise: Perlin) -> Self {
        let mut s0 = [0; 256];
        fill_prefix0(noise.permutation(), &mut s0);
        let t1 = if noise.reference_tables2().is_some() {
            None
        } else {
            // Zeroed on the heap, then filled in place: the 128 KiB never pass through a
            // stack (a `Box::new` of an array literal may, in debug builds). The conversion
            // cannot fail (256 rows); if it did, the field would fall back to the table-free
            // path, same results.
            let rows: Box<[[i16; 256]]> = vec![[0; 256]; 256].into_boxed_slice();
            Box::<Prefix1>::try_from(rows).ok().map(|mut t1| {
                fill_prefix1(noise.permutation(), &mut t1);
                t1
            })
        };
        Self { noise, s0, t1 }
    }

    /// The wrapped field.
    ///
    /// ```
    /// use inoise_core::{Perlin, TabledPerlin};
    /// assert_eq!(TabledPerlin::new(Perlin::classic()).perlin(), &Perlin::classic());
    /// ```
    #[must_use]
    pub const fn perlin(&self) -> &Perlin {
        &self.noise
    }

    fn tables2(&self) -> Option<Tables2<'_>> {
        match &self.t1 {
            Some(t1) => Some(Tables2::new(&self.s0, t1)),
            None => self.noise.reference_tables2(),
        }
    }

    /// [`Perlin::noise2`] of the wrapped field.
    ///
    /// ```
    /// use inoise_core::{Perlin, TabledPerlin};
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
    /// use inoise_core::{Perlin, TabledPerlin};
    /// let t = TabledPerlin::new(Perlin::seeded(11));
    /// let whole: f64 = t.inoise2([-f64::MAX, -f64::MAX], [f64::MAX, f64::MAX]);
    /// assert!(whole.abs() < 1e-12); // whole periods average to zero
    /// assert!(t.inoise2([0.0, f64::NAN], [1.0, 1.0]).is_nan());
    /// ```
    #[must_use]
    #[inline]
    pub fn inoise2<T: Float>(&self, lo: impl Into<[T; 2]>, hi: impl Into<[T; 2]>) -> T {
        self.noise.box_mean(lo.into(), hi.into(), grad2, self.tables2())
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
    use crate::sum;

    /// Heap tables against the table-free sums, for seeded permutations and both fades, on
    /// boxes from a few cells to several periods.
    #[test]
    fn heap_tables_agree_with_the_table_free_path() {
        let mut seed = 5u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            f64::from(u32::try_from(seed >> 32).unwrap_or(0)) / 4_294_967_296.0
        };
        for noise in [Perlin::seeded(1), Perlin::seeded(0xDEAD_BEEF).with_fade(crate::Fade::Cubic)] {
            let tabled = TabledPerlin::new(noise);
            assert!(tabled.t1.is_some());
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

    #[cfg(feature = "tables")]
    #[test]
    fn reference_permutation_shares_the_static_tables() {
        assert!(TabledPerlin::new(Perlin::improved()).t1.is_none());
        assert!(TabledPerlin::new(Perlin::seeded(2)).t1.is_some());
    }
}
