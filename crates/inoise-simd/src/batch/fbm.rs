//! fBm over slices. With the block kernel (AVX-512 VBMI) each octave's coordinates are mapped
//! exactly as the scalar [`Fbm`] maps them ([`inoise_core::Octave::apply`], in `f64`),
//! evaluated 64 elements at a time by one [`Kernel`] built per call, and summed in the same
//! order, so these agree with `Fbm::fbm*` and `Fbm::ifbm*` as closely as the batch noise agrees
//! with the scalar core. Without it, the octaves' `f64` boxes would go through lane kernels
//! that measured slower than the scalar `Fbm` (8-octave `ifbm2`: 329 vs 317 ns per box in one
//! run), so every element goes through the scalar `Fbm`.

use super::{check, scalar, scalar_boxes, BatchFloat, BLOCKS};
use crate::block::{Kernel, BLOCK};
use inoise_core::gradients::{grad1, grad2, grad3, grad4};
use inoise_core::{Fbm, Float};

/// `out[i] = Σ_octaves amplitude · kernel(octave's coordinates)[i]`, [`BLOCK`] elements at a
/// time; `get(i)` is element `i`'s `K` corners (1 for points, 2 for boxes), `kernel` one
/// block's evaluation in the block kernel's layout (corner, axis, element). A block's scratch
/// lives on the stack: `2·K·D + 1` arrays of 64 `f64` (at most 8.5 KiB).
#[inline(always)]
fn sum_octaves<T: BatchFloat, const D: usize, const K: usize>(
    fbm: &Fbm,
    out: &mut [T],
    get: impl Fn(usize) -> [[T; D]; K],
    kernel: impl Fn(&[[[f64; BLOCK]; D]; K]) -> [f64; BLOCK],
) {
    for (c, chunk) in out.chunks_mut(BLOCK).enumerate() {
        let len = chunk.len();
        let mut base = [[[0.0f64; D]; K]; BLOCK];
        for (i, corners) in base.iter_mut().enumerate().take(len) {
            *corners = get(c * BLOCK + i).map(|p| p.map(Float::to_f64));
        }
        // The tail's padding lanes stay zero; their results are discarded.
        let mut coords = [[[0.0f64; BLOCK]; D]; K];
        let mut total = [0.0f64; BLOCK];
        for octave in fbm.octaves() {
            for (i, corners) in base.iter().enumerate().take(len) {
                for (corner, p) in coords.iter_mut().zip(corners) {
                    for (axis, q) in corner.iter_mut().zip(octave.apply(*p)) {
                        axis[i] = q;
                    }
                }
            }
            for (t, v) in total.iter_mut().zip(kernel(&coords)).take(len) {
                *t += octave.amplitude * v;
            }
        }
        for (o, t) in chunk.iter_mut().zip(total) {
            *o = T::from_f64(t);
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
        let n = fbm.noise();
        let kernel = Kernel::new(&n, grad1);
        sum_octaves(fbm, out, |i| [[xs[i]]], |[c]| kernel.noise(c, |q| n.noise1(q[0])));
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
        let n = fbm.noise();
        let kernel = Kernel::new(&n, grad2);
        sum_octaves(fbm, out, |i| [ps[i]], |[c]| kernel.noise(c, |q| n.noise2(q)));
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
        let n = fbm.noise();
        let kernel = Kernel::new(&n, grad3);
        sum_octaves(fbm, out, |i| [ps[i]], |[c]| kernel.noise(c, |q| n.noise3(q)));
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
        let n = fbm.noise();
        let kernel = Kernel::new(&n, grad4);
        sum_octaves(fbm, out, |i| [ps[i]], |[c]| kernel.noise(c, |q| n.noise4(q)));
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
        let n = fbm.noise();
        let kernel = Kernel::new(&n, grad1);
        sum_octaves(
            fbm,
            out,
            |i| [[lo[i]], [hi[i]]],
            |[a, b]| kernel.box_mean(a, b, |a, b| n.inoise1(a[0], b[0])),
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
        let n = fbm.noise();
        let kernel = Kernel::new(&n, grad2);
        sum_octaves(fbm, out, |i| [lo[i], hi[i]], |[a, b]| kernel.box_mean(a, b, |a, b| n.inoise2(a, b)));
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
        let n = fbm.noise();
        let kernel = Kernel::new(&n, grad3);
        sum_octaves(fbm, out, |i| [lo[i], hi[i]], |[a, b]| kernel.box_mean(a, b, |a, b| n.inoise3(a, b)));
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
    // 4D boxes have no block kernel (see `batch::inoise4`): octave by octave they would be
    // the scalar core's calls anyway.
    scalar_boxes(out, lo, hi, |a, b| fbm.ifbm4(a, b));
}

#[cfg(test)]
mod tests {
    use super::*;
    use inoise_core::Perlin;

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
        let n = f.noise();
        let kernel = Kernel::new(&n, grad3);
        for len in [1usize, 64, 100] {
            let lo: [[f64; 3]; 100] = core::array::from_fn(|_| core::array::from_fn(|_| next()));
            let hi: [[f64; 3]; 100] = lo.map(|p| p.map(|x| x + (next() + 30.0) / 200.0));
            let mut out = [0.0f64; 100];
            sum_octaves(
                &f,
                &mut out[..len],
                |i| [lo[i], hi[i]],
                |[a, b]| kernel.box_mean(a, b, |a, b| n.inoise3(a, b)),
            );
            for i in 0..len {
                let want: f64 = f.ifbm3(lo[i], hi[i]);
                assert!((out[i] - want).abs() <= tol, "ifbm3 {:?}..{:?}: {} vs {want}", lo[i], hi[i], out[i]);
            }
            sum_octaves(&f, &mut out[..len], |i| [lo[i]], |[c]| kernel.noise(c, |q| n.noise3(q)));
            for i in 0..len {
                let want: f64 = f.fbm3(lo[i]);
                assert!((out[i] - want).abs() <= tol, "fbm3 {:?}: {} vs {want}", lo[i], out[i]);
            }
        }
    }
}
