//! fBm over slices. With the block kernel (AVX-512 VBMI) each octave's coordinates are mapped
//! exactly as the scalar [`Fbm`] maps them ([`inoise_core::Octave::apply`], in `f64`),
//! evaluated by the parent's batch functions 64 elements at a time, and summed in the same
//! order, so these agree with `Fbm::fbm*` and `Fbm::ifbm*` as closely as the batch noise agrees
//! with the scalar core. Without it, the octaves' `f64` boxes would go through lane kernels
//! that measured slower than the scalar `Fbm` (8-octave `ifbm2`: 329 vs 317 ns per box in one
//! run), so every element goes through the scalar `Fbm`.

use super::{check, scalar, scalar_boxes, BatchFloat, BLOCKS};
use inoise_core::{Fbm, Float, Perlin};

/// Elements per chunk: one block of the block kernel. A chunk's scratch lives on the stack:
/// `2·K·D + 2` arrays of 64 `f64` for `K` corners in `D` dimensions (at most 9 KiB).
const CHUNK: usize = crate::block::BLOCK;

/// Coordinates of one chunk: `K` corners (1 for points, 2 for boxes), each `D`-dimensional.
type Corners<const D: usize, const K: usize> = [[[f64; D]; CHUNK]; K];

/// `out[i] = Σ_octaves amplitude · eval(octave's coordinates of element i)`, `CHUNK` elements
/// at a time; `get(i)` is element `i`'s corners, `eval(perlin, corners, len, values)` one
/// octave's batch evaluation of the first `len` elements into `values`.
#[inline(always)]
fn sum_octaves<T: BatchFloat, const D: usize, const K: usize>(
    fbm: &Fbm,
    out: &mut [T],
    get: impl Fn(usize) -> [[T; D]; K],
    eval: impl Fn(&Perlin, &Corners<D, K>, usize, &mut [f64]),
) {
    let perlin = fbm.noise();
    for (c, chunk) in out.chunks_mut(CHUNK).enumerate() {
        let len = chunk.len();
        let mut base: Corners<D, K> = [[[0.0; D]; CHUNK]; K];
        for i in 0..len {
            for (corner, p) in base.iter_mut().zip(get(c * CHUNK + i)) {
                if let Some(slot) = corner.get_mut(i) {
                    *slot = p.map(Float::to_f64);
                }
            }
        }
        let mut total = [0.0f64; CHUNK];
        let mut values = [0.0f64; CHUNK];
        let mut coords: Corners<D, K> = base;
        for octave in fbm.octaves() {
            for (scaled, corner) in coords.iter_mut().zip(&base) {
                for (q, p) in scaled.iter_mut().zip(corner).take(len) {
                    *q = octave.apply(*p);
                }
            }
            eval(&perlin, &coords, len, &mut values[..len]);
            for (t, v) in total.iter_mut().zip(&values).take(len) {
                *t += octave.amplitude * v;
            }
        }
        for (o, t) in chunk.iter_mut().zip(&total) {
            *o = T::from_f64(*t);
        }
    }
}

/// [`Fbm::fbm1`] of every `xs[i]` into `out[i]`.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let xs = [0.25f64, 1.5, -7.75];
/// let mut out = [0.0; 3];
/// inoise_simd::batch::fbm1(&f, &xs, &mut out);
/// assert!((out[2] - f.fbm1([-7.75f64])).abs() < 1e-14);
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If `xs.len() != out.len()`.
pub fn fbm1<T: BatchFloat>(fbm: &Fbm, xs: &[T], out: &mut [T]) {
    check("fbm1", xs.len(), out.len());
    if BLOCKS {
        sum_octaves(fbm, out, |i| [[xs[i]]], |n, [p], len, v| super::noise1(n, p[..len].as_flattened(), v));
    } else {
        scalar(out, xs, |x| fbm.fbm1([*x]));
    }
}

/// [`Fbm::fbm2`] of every point.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let mut out = [0.0f32; 1];
/// inoise_simd::batch::fbm2(&f, &[[0.3, 0.7]], &mut out);
/// assert!((out[0] - f.fbm2([0.3f32, 0.7])).abs() < 1e-6);
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If `ps.len() != out.len()`.
pub fn fbm2<T: BatchFloat>(fbm: &Fbm, ps: &[[T; 2]], out: &mut [T]) {
    check("fbm2", ps.len(), out.len());
    if BLOCKS {
        sum_octaves(fbm, out, |i| [ps[i]], |n, [p], len, v| super::noise2(n, &p[..len], v));
    } else {
        scalar(out, ps, |p| fbm.fbm2(*p));
    }
}

/// [`Fbm::fbm3`] of every point.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let mut out = [0.0f64; 1];
/// inoise_simd::batch::fbm3(&f, &[[0.3, 0.7, 1.1]], &mut out);
/// assert!((out[0] - f.fbm3([0.3f64, 0.7, 1.1])).abs() < 1e-14);
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If `ps.len() != out.len()`.
pub fn fbm3<T: BatchFloat>(fbm: &Fbm, ps: &[[T; 3]], out: &mut [T]) {
    check("fbm3", ps.len(), out.len());
    if BLOCKS {
        sum_octaves(fbm, out, |i| [ps[i]], |n, [p], len, v| super::noise3(n, &p[..len], v));
    } else {
        scalar(out, ps, |p| fbm.fbm3(*p));
    }
}

/// [`Fbm::fbm4`] of every point.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let mut out = [0.0f64; 1];
/// inoise_simd::batch::fbm4(&f, &[[0.3, 0.7, 1.1, -2.0]], &mut out);
/// assert!((out[0] - f.fbm4([0.3f64, 0.7, 1.1, -2.0])).abs() < 1e-14);
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If `ps.len() != out.len()`.
pub fn fbm4<T: BatchFloat>(fbm: &Fbm, ps: &[[T; 4]], out: &mut [T]) {
    check("fbm4", ps.len(), out.len());
    if BLOCKS {
        sum_octaves(fbm, out, |i| [ps[i]], |n, [p], len, v| super::noise4(n, &p[..len], v));
    } else {
        scalar(out, ps, |p| fbm.fbm4(*p));
    }
}

/// [`Fbm::ifbm1`] of every interval `[lo[i], hi[i]]`.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;
/// let mut out = [0.0f64; 2];
/// inoise_simd::batch::ifbm1(&f, &[0.25, 3.0], &[0.75, 3.0], &mut out);
/// assert!((out[0] - f.ifbm1([0.25f64], [0.75])).abs() < 1e-14);
/// assert_eq!(out[1], f.fbm1([3.0f64])); // a zero-width interval is the point value
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn ifbm1<T: BatchFloat>(fbm: &Fbm, lo: &[T], hi: &[T], out: &mut [T]) {
    check("ifbm1", lo.len(), out.len());
    check("ifbm1", hi.len(), out.len());
    if BLOCKS {
        sum_octaves(
            fbm,
            out,
            |i| [[lo[i]], [hi[i]]],
            |n, [a, b], len, v| super::inoise1(n, a[..len].as_flattened(), b[..len].as_flattened(), v),
        );
    } else {
        scalar_boxes(out, lo, hi, |a, b| fbm.ifbm1([a], [b]));
    }
}

/// [`Fbm::ifbm2`] of every box `[lo[i], hi[i]]`: one pixel footprint per element.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;
/// let mut out = [0.0f32; 1];
/// inoise_simd::batch::ifbm2(&f, &[[0.1, 0.2]], &[[0.35, 0.3]], &mut out);
/// assert!((out[0] - f.ifbm2([0.1f32, 0.2], [0.35, 0.3])).abs() < 1e-6);
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn ifbm2<T: BatchFloat>(fbm: &Fbm, lo: &[[T; 2]], hi: &[[T; 2]], out: &mut [T]) {
    check("ifbm2", lo.len(), out.len());
    check("ifbm2", hi.len(), out.len());
    if BLOCKS {
        sum_octaves(
            fbm,
            out,
            |i| [lo[i], hi[i]],
            |n, [a, b], len, v| super::inoise2(n, &a[..len], &b[..len], v),
        );
    } else {
        scalar_boxes(out, lo, hi, |a, b| fbm.ifbm2(a, b));
    }
}

/// [`Fbm::ifbm3`] of every box.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 5, 2.0, 0.5)?;
/// let mut out = [0.0f64; 1];
/// inoise_simd::batch::ifbm3(&f, &[[0.1; 3]], &[[0.4; 3]], &mut out);
/// assert!((out[0] - f.ifbm3([0.1f64; 3], [0.4; 3])).abs() < 1e-14);
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn ifbm3<T: BatchFloat>(fbm: &Fbm, lo: &[[T; 3]], hi: &[[T; 3]], out: &mut [T]) {
    check("ifbm3", lo.len(), out.len());
    check("ifbm3", hi.len(), out.len());
    if BLOCKS {
        sum_octaves(
            fbm,
            out,
            |i| [lo[i], hi[i]],
            |n, [a, b], len, v| super::inoise3(n, &a[..len], &b[..len], v),
        );
    } else {
        scalar_boxes(out, lo, hi, |a, b| fbm.ifbm3(a, b));
    }
}

/// [`Fbm::ifbm4`] of every box.
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 3, 2.0, 0.5)?;
/// let mut out = [0.0f64; 1];
/// inoise_simd::batch::ifbm4(&f, &[[0.1; 4]], &[[0.4; 4]], &mut out);
/// assert!((out[0] - f.ifbm4([0.1f64; 4], [0.4; 4])).abs() < 1e-14);
/// # Ok::<(), inoise_core::FbmError>(())
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn ifbm4<T: BatchFloat>(fbm: &Fbm, lo: &[[T; 4]], hi: &[[T; 4]], out: &mut [T]) {
    check("ifbm4", lo.len(), out.len());
    check("ifbm4", hi.len(), out.len());
    if BLOCKS {
        sum_octaves(
            fbm,
            out,
            |i| [lo[i], hi[i]],
            |n, [a, b], len, v| super::inoise4(n, &a[..len], &b[..len], v),
        );
    } else {
        scalar_boxes(out, lo, hi, |a, b| fbm.ifbm4(a, b));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The octave-by-octave path in every build (the public functions take it only with
    /// VBMI): against the scalar `Fbm`, within 1e-14 per octave's unit amplitude.
    #[test]
    fn octave_sums_match_the_scalar_fbm() {
        let f = Fbm::new(Perlin::seeded(4), 7, 2.1, 0.55).unwrap_or_else(|e| panic!("{e}"));
        let tol = 1e-14 * (0..7).map(|i| 0.55f64.powi(i)).sum::<f64>();
        let mut state = 0x2545_F491_4F6C_DD1D_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            #[allow(clippy::cast_precision_loss)]
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            u * 60.0 - 30.0
        };
        for len in [1usize, 64, 100] {
            let lo: [[f64; 3]; 100] = core::array::from_fn(|_| core::array::from_fn(|_| next()));
            let hi: [[f64; 3]; 100] = lo.map(|p| p.map(|x| x + (next() + 30.0) / 200.0));
            let mut out = [0.0f64; 100];
            sum_octaves(
                &f,
                &mut out[..len],
                |i| [lo[i], hi[i]],
                |n, [a, b], k, v| {
                    super::super::inoise3(n, &a[..k], &b[..k], v);
                },
            );
            for i in 0..len {
                let want: f64 = f.ifbm3(lo[i], hi[i]);
                assert!((out[i] - want).abs() <= tol, "ifbm3 {:?}..{:?}: {} vs {want}", lo[i], hi[i], out[i]);
            }
            sum_octaves(&f, &mut out[..len], |i| [lo[i]], |n, [p], k, v| super::super::noise3(n, &p[..k], v));
            for i in 0..len {
                let want: f64 = f.fbm3(lo[i]);
                assert!((out[i] - want).abs() <= tol, "fbm3 {:?}: {} vs {want}", lo[i], out[i]);
            }
        }
    }
}
