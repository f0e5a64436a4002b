//! Noise and box means over slices of `f32` or `f64`, any length, no allocation. Each
//! function panics only if its slices' lengths differ.
//!
//! Built with AVX-512 VBMI (`RUSTFLAGS="-C target-cpu=native"` on a CPU that has it), points
//! in 1D–4D and boxes in 1D–3D run 64 at a time through a block kernel: the hash chains on
//! 64 byte lanes at once, the arithmetic in `f64x8` (the tail block is padded). Otherwise
//! points and 1D, 3D, 4D boxes go through the scalar core one by one and small 2D boxes
//! through the lane kernels, 8 `f32` or 4 `f64` at a time: each the faster choice measured
//! on that build. fBm (`fbm1..4`, `ifbm1..4`) goes octave by octave through the block kernel,
//! or element by element through the scalar `Fbm`.
//! Boxes crossing two or more lattice lines on some axis, and huge or non-finite inputs,
//! always take the scalar core (with its prefix-sum tables).

mod fbm;
pub use fbm::{fbm1, fbm2, fbm3, fbm4, ifbm1, ifbm2, ifbm3, ifbm4};

use crate::block::{Kernel, BLOCK};
use crate::lane::Lane;
use crate::lanes;
use inoise_core::gradients::{grad1, grad2, grad3, grad4};
use inoise_core::{Float, Perlin};
use wide::{f32x8, f64x4};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// `f32` or `f64`, with the lane type its batches run on.
pub trait BatchFloat: Float + sealed::Sealed + Default {
    /// `f32x8` for `f32`, `f64x4` for `f64`.
    type Lane: Lane<Scalar = Self>;
}

impl BatchFloat for f32 {
    type Lane = f32x8;
}

impl BatchFloat for f64 {
    type Lane = f64x4;
}

type LaneOf<T> = <T as BatchFloat>::Lane;

/// Runs `f` over `out.len()` inputs, `LANES` at a time; `get(i)` is input `i` as `D` lanes' worth
/// of coordinates. The tail pads with input 0 (whose results are discarded).
#[inline(always)]
fn run<T: BatchFloat, const D: usize, const K: usize>(
    out: &mut [T],
    get: impl Fn(usize) -> [[T; D]; K],
    f: impl Fn([[LaneOf<T>; D]; K]) -> LaneOf<T>,
) {
    let n = LaneOf::<T>::LANES;
    for (c, chunk) in out.chunks_mut(n).enumerate() {
        let mut cols = [[LaneOf::<T>::zeros(); D]; K];
        for lane in 0..n {
            let i = c * n + if lane < chunk.len() { lane } else { 0 };
            for (col, v) in cols.iter_mut().zip(get(i)) {
                for (slot, x) in col.iter_mut().zip(v) {
                    if let Some(s) = slot.as_mut().get_mut(lane) {
                        *s = x;
                    }
                }
            }
        }
        let v = f(cols.map(|k| k.map(LaneOf::<T>::from_array))).to_array();
        for (o, r) in chunk.iter_mut().zip(v.as_ref()) {
            *o = *r;
        }
    }
}

/// Batches run 64 elements at a time through [`Kernel`] where its byte-table lookups are
/// single instructions (AVX-512 VBMI: `vpermi2b`). Without it `wide` emulates them, which
/// measured slower than the scalar core (AVX2 build, 3D points), so points
/// and 1D/3D/4D boxes then go through the core one by one and small 2D boxes through the
/// lane kernels (the faster of the two there, measured). Both paths are compiled and tested
/// in every build.
const BLOCKS: bool = cfg!(all(target_arch = "x86_64", target_feature = "avx512vbmi"));

/// Runs a 64-element block kernel over `out.len()` elements; `get(i)` is element `i` as `K`
/// points (1 for noise, 2 for a box's corners). The tail block pads with zeros (whose
/// results are discarded).
#[inline(always)]
fn run_blocks<T: BatchFloat, const D: usize, const K: usize>(
    out: &mut [T],
    get: impl Fn(usize) -> [[T; D]; K],
    kernel: impl Fn(&[[[f64; BLOCK]; D]; K]) -> [f64; BLOCK],
) {
    for (b, chunk) in out.chunks_mut(BLOCK).enumerate() {
        let mut coords = [[[0.0; BLOCK]; D]; K];
        for i in 0..chunk.len() {
            for (point, v) in coords.iter_mut().zip(get(b * BLOCK + i)) {
                for (c, x) in point.iter_mut().zip(v) {
                    c[i & (BLOCK - 1)] = x.to_f64();
                }
            }
        }
        for (o, v) in chunk.iter_mut().zip(kernel(&coords)) {
            *o = T::from_f64(v);
        }
    }
}

/// `out[i] = f(&input[i])`, the scalar core element by element.
#[inline(always)]
fn scalar<T, I>(out: &mut [T], input: &[I], f: impl Fn(&I) -> T) {
    for (o, x) in out.iter_mut().zip(input) {
        *o = f(x);
    }
}

/// `out[i] = f(lo[i], hi[i])`, the scalar core box by box.
#[inline(always)]
fn scalar_boxes<T, I: Copy>(out: &mut [T], lo: &[I], hi: &[I], f: impl Fn(I, I) -> T) {
    for ((o, a), b) in out.iter_mut().zip(lo).zip(hi) {
        *o = f(*a, *b);
    }
}

fn check(what: &str, a: usize, b: usize) {
    assert!(a == b, "inoise_simd::batch::{what}: input has {a} elements but output has {b}");
}

/// [`Perlin::noise1`] of every `xs[i]` into `out[i]`.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let xs = [0.5f32, 1.0, 2.25];
/// let mut out = [0.0f32; 3];
/// inoise_simd::batch::noise1(&n, &xs, &mut out);
/// assert_eq!(out[1], 0.0);
/// ```
///
/// # Panics
/// If `xs.len() != out.len()`.
pub fn noise1<T: BatchFloat>(perlin: &Perlin, xs: &[T], out: &mut [T]) {
    check("noise1", xs.len(), out.len());
    if BLOCKS {
        let kernel = Kernel::new(perlin, grad1);
        run_blocks(out, |i| [[xs[i]]], |[c]| kernel.noise(c, |q| perlin.noise1(q[0])));
    } else {
        scalar(out, xs, |x| perlin.noise1(*x));
    }
}

/// [`Perlin::noise2`] of every point.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let mut out = [0.0f64; 2];
/// inoise_simd::batch::noise2(&n, &[[0.5, 0.5], [3.0, 4.0]], &mut out);
/// assert_eq!(out[1], 0.0);
/// ```
///
/// # Panics
/// If `ps.len() != out.len()`.
pub fn noise2<T: BatchFloat>(perlin: &Perlin, ps: &[[T; 2]], out: &mut [T]) {
    check("noise2", ps.len(), out.len());
    if BLOCKS {
        let kernel = Kernel::new(perlin, grad2);
        run_blocks(out, |i| [ps[i]], |[c]| kernel.noise(c, |q| perlin.noise2(q)));
    } else {
        scalar(out, ps, |p| perlin.noise2(*p));
    }
}

/// [`Perlin::noise3`] of every point.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let mut out = [0.0f32; 9];
/// inoise_simd::batch::noise3(&n, &[[0.5f32; 3]; 9], &mut out);
/// assert_eq!(out, [-0.25; 9]);
/// ```
///
/// # Panics
/// If `ps.len() != out.len()`.
pub fn noise3<T: BatchFloat>(perlin: &Perlin, ps: &[[T; 3]], out: &mut [T]) {
    check("noise3", ps.len(), out.len());
    if BLOCKS {
        let kernel = Kernel::new(perlin, grad3);
        run_blocks(out, |i| [ps[i]], |[c]| kernel.noise(c, |q| perlin.noise3(q)));
    } else {
        scalar(out, ps, |p| perlin.noise3(*p));
    }
}

/// [`Perlin::noise4`] of every point.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let mut out = [1.0f64; 1];
/// inoise_simd::batch::noise4(&n, &[[2.0, 3.0, 4.0, 5.0]], &mut out);
/// assert_eq!(out, [0.0]);
/// ```
///
/// # Panics
/// If `ps.len() != out.len()`.
pub fn noise4<T: BatchFloat>(perlin: &Perlin, ps: &[[T; 4]], out: &mut [T]) {
    check("noise4", ps.len(), out.len());
    if BLOCKS {
        let kernel = Kernel::new(perlin, grad4);
        run_blocks(out, |i| [ps[i]], |[c]| kernel.noise(c, |q| perlin.noise4(q)));
    } else {
        scalar(out, ps, |p| perlin.noise4(*p));
    }
}

/// [`Perlin::inoise1`] of every interval `[lo[i], hi[i]]`.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let mut out = [1.0f64; 2];
/// inoise_simd::batch::inoise1(&n, &[0.0, 0.25], &[256.0, 0.25], &mut out);
/// assert!(out[0].abs() < 1e-15 && out[1] == n.noise1(0.25));
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn inoise1<T: BatchFloat>(perlin: &Perlin, lo: &[T], hi: &[T], out: &mut [T]) {
    check("inoise1", lo.len(), out.len());
    check("inoise1", hi.len(), out.len());
    if BLOCKS {
        let kernel = Kernel::new(perlin, grad1);
        run_blocks(
            out,
            |i| [[lo[i]], [hi[i]]],
            |[a, b]| kernel.box_mean(a, b, |a, b| perlin.inoise1(a[0], b[0])),
        );
    } else {
        scalar_boxes(out, lo, hi, |a, b| perlin.inoise1(a, b));
    }
}

/// [`Perlin::inoise2`] of every box `[lo[i], hi[i]]`.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let mut out = [0.0f32; 1];
/// inoise_simd::batch::inoise2(&n, &[[0.1, 0.2]], &[[0.6, 0.5]], &mut out);
/// assert!((out[0] - n.inoise2([0.1f32, 0.2], [0.6, 0.5])).abs() < 1e-6);
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn inoise2<T: BatchFloat>(perlin: &Perlin, lo: &[[T; 2]], hi: &[[T; 2]], out: &mut [T]) {
    check("inoise2", lo.len(), out.len());
    check("inoise2", hi.len(), out.len());
    if BLOCKS {
        let kernel = Kernel::new(perlin, grad2);
        run_blocks(out, |i| [lo[i], hi[i]], |[a, b]| kernel.box_mean(a, b, |a, b| perlin.inoise2(a, b)));
    } else {
        run(out, |i| [lo[i], hi[i]], |[a, b]| lanes::inoise2(perlin, a, b));
    }
}

/// [`Perlin::inoise3`] of every box.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let mut out = [0.0f64; 1];
/// inoise_simd::batch::inoise3(&n, &[[0.1; 3]], &[[0.4; 3]], &mut out);
/// assert!((out[0] - n.inoise3([0.1f64; 3], [0.4; 3])).abs() < 1e-14);
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn inoise3<T: BatchFloat>(perlin: &Perlin, lo: &[[T; 3]], hi: &[[T; 3]], out: &mut [T]) {
    check("inoise3", lo.len(), out.len());
    check("inoise3", hi.len(), out.len());
    if BLOCKS {
        let kernel = Kernel::new(perlin, grad3);
        run_blocks(out, |i| [lo[i], hi[i]], |[a, b]| kernel.box_mean(a, b, |a, b| perlin.inoise3(a, b)));
    } else {
        scalar_boxes(out, lo, hi, |a, b| perlin.inoise3(a, b));
    }
}

/// [`Perlin::inoise4`] of every box.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let mut out = [0.0f64; 1];
/// inoise_simd::batch::inoise4(&n, &[[0.1; 4]], &[[0.4; 4]], &mut out);
/// assert!((out[0] - n.inoise4([0.1f64; 4], [0.4; 4])).abs() < 1e-14);
/// ```
///
/// # Panics
/// If the three slices' lengths differ.
pub fn inoise4<T: BatchFloat>(perlin: &Perlin, lo: &[[T; 4]], hi: &[[T; 4]], out: &mut [T]) {
    check("inoise4", lo.len(), out.len());
    check("inoise4", hi.len(), out.len());
    scalar_boxes(out, lo, hi, |a, b| perlin.inoise4(a, b));
}

/// Parallel versions of the batch functions (feature `rayon`): the slices are cut into
/// chunks of [`par::CHUNK`] elements processed on rayon's thread pool. Same results as the
/// sequential functions, element for element.
#[cfg(feature = "rayon")]
pub mod par {
    use super::BatchFloat;
    use inoise_core::{Fbm, Perlin};
    use rayon::prelude::*;

    /// Elements per parallel task.
    pub const CHUNK: usize = 4096;

    // `$field` is the field type the sequential function takes, `$make` a doc-test line
    // that builds one as `n`.
    macro_rules! par_points {
        ($name:ident, $field:ty, $make:literal, $in:ty) => {
            #[doc = concat!("[`super::", stringify!($name), "`] across threads.\n\n```\n", $make, "\nlet input = vec![Default::default(); 10_000];\nlet mut a = vec![0.0f64; 10_000];\nlet mut b = a.clone();\ninoise_simd::batch::par::", stringify!($name), "(&n, &input, &mut a);\ninoise_simd::batch::", stringify!($name), "(&n, &input, &mut b);\nassert_eq!(a, b);\n```\n\n# Panics\nIf the slices' lengths differ.")]
            pub fn $name<T: BatchFloat + Send + Sync>(field: &$field, input: &[$in], out: &mut [T]) {
                super::check(stringify!($name), input.len(), out.len());
                input.par_chunks(CHUNK).zip(out.par_chunks_mut(CHUNK)).for_each(|(i, o)| super::$name(field, i, o));
            }
        };
    }
    macro_rules! par_boxes {
        ($name:ident, $field:ty, $make:literal, $in:ty) => {
            #[doc = concat!("[`super::", stringify!($name), "`] across threads.\n\n```\n", $make, "\nlet lo = vec![Default::default(); 10_000];\nlet hi = lo.clone();\nlet mut a = vec![0.0f64; 10_000];\nlet mut b = a.clone();\ninoise_simd::batch::par::", stringify!($name), "(&n, &lo, &hi, &mut a);\ninoise_simd::batch::", stringify!($name), "(&n, &lo, &hi, &mut b);\nassert_eq!(a, b);\n```\n\n# Panics\nIf the slices' lengths differ.")]
            pub fn $name<T: BatchFloat + Send + Sync>(field: &$field, lo: &[$in], hi: &[$in], out: &mut [T]) {
                super::check(stringify!($name), lo.len(), out.len());
                super::check(stringify!($name), hi.len(), out.len());
                lo.par_chunks(CHUNK)
                    .zip(hi.par_chunks(CHUNK))
                    .zip(out.par_chunks_mut(CHUNK))
                    .for_each(|((l, h), o)| super::$name(field, l, h, o));
            }
        };
    }
    par_points!(noise1, Perlin, "let n = inoise_core::Perlin::improved();", T);
    par_points!(noise2, Perlin, "let n = inoise_core::Perlin::improved();", [T; 2]);
    par_points!(noise3, Perlin, "let n = inoise_core::Perlin::improved();", [T; 3]);
    par_points!(noise4, Perlin, "let n = inoise_core::Perlin::improved();", [T; 4]);
    par_boxes!(inoise1, Perlin, "let n = inoise_core::Perlin::improved();", T);
    par_boxes!(inoise2, Perlin, "let n = inoise_core::Perlin::improved();", [T; 2]);
    par_boxes!(inoise3, Perlin, "let n = inoise_core::Perlin::improved();", [T; 3]);
    par_boxes!(inoise4, Perlin, "let n = inoise_core::Perlin::improved();", [T; 4]);
    par_points!(
        fbm1,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        T
    );
    par_points!(
        fbm2,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 2]
    );
    par_points!(
        fbm3,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 3]
    );
    par_points!(
        fbm4,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 4]
    );
    par_boxes!(
        ifbm1,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        T
    );
    par_boxes!(
        ifbm2,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 2]
    );
    par_boxes!(
        ifbm3,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 3]
    );
    par_boxes!(
        ifbm4,
        Fbm,
        "let n = inoise_core::Fbm::new(inoise_core::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 4]
    );
}
