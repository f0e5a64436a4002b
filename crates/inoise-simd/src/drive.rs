//! The batch drivers, generic over the backend: inputs staged axis by axis in `f64`, up to
//! [`STAGE`] elements at a time, run through the core's kernels a block at a time; the
//! elements a kernel leaves (huge or non-finite coordinates, boxes crossing two or more
//! lattice lines on an axis) go to the scalar core, so every result is the scalar core's.
//!
//! No closures here or in the kernels: a closure's body is compiled outside the backend's
//! `#[target_feature]` function, where the kernels' intrinsics would not inline.

use inoise_core::kernel::{self, Simd, Tables};
use inoise_core::{Fbm, Float, Octave, Perlin};

use crate::batch::BatchFloat;

/// Elements staged per pass: the widest block (AVX-512, 64).
const STAGE: usize = 64;

/// Coordinates of up to [`STAGE`] elements, axis by axis.
type Stage<const D: usize> = [[f64; STAGE]; D];

/// A slice element that is a point of dimension `D`: `[T; D]`, or a bare `T` in 1D.
pub(crate) trait Element<T, const D: usize>: Copy {
    /// The coordinates.
    fn coords(self) -> [T; D];
}

impl<T: BatchFloat> Element<T, 1> for T {
    #[inline(always)]
    fn coords(self) -> [T; 1] {
        [self]
    }
}

impl<T: BatchFloat, const D: usize> Element<T, D> for [T; D] {
    #[inline(always)]
    fn coords(self) -> [T; D] {
        self
    }
}

/// Whether `S` is the one-lane backend, which is the scalar core itself.
const fn scalar<S: Simd>() -> bool {
    S::LANES * S::CHUNKS == 1
}

/// Stages `input` (at most [`STAGE`] elements), zeroing the rest so a partial block's padding
/// lanes are cheap ones (a lattice point; degenerate boxes).
#[inline(always)]
fn stage<T: Float, E: Element<T, D>, const D: usize>(out: &mut Stage<D>, input: &[E]) {
    for (e, axis) in out.iter_mut().enumerate() {
        for (slot, p) in axis.iter_mut().zip(input) {
            *slot = p.coords()[e].to_f64();
        }
        for slot in axis.iter_mut().skip(input.len()) {
            *slot = 0.0;
        }
    }
}

/// Element `i` of `stage`.
#[inline(always)]
fn at<const D: usize>(stage: &Stage<D>, i: usize) -> [f64; D] {
    let mut p = [0.0; D];
    for (pe, axis) in p.iter_mut().zip(stage) {
        *pe = axis.get(i).copied().unwrap_or(0.0);
    }
    p
}

/// Elements `start..` of every axis as blocks.
#[inline(always)]
fn blocks<S: Simd, const D: usize>(s: S, stage: &Stage<D>, start: usize) -> [S::Block; D] {
    let mut out = [s.block(s.splat(0.0)); D];
    for (b, axis) in out.iter_mut().zip(stage) {
        let xs = axis.get(start..).unwrap_or(&[]);
        for (c, x) in b.as_mut().iter_mut().zip(xs.chunks_exact(S::LANES)) {
            *c = s.load(x);
        }
    }
    out
}

/// `$out[..$len]` from a kernel run block by block: `$kernel` evaluates the block at
/// `$start`, whose first `$chunks` chunks hold elements, and `$fallback` is the scalar core's
/// value for element `$i`, for the elements the kernel leaves.
macro_rules! by_blocks {
    ($s:ident, $len:expr, $out:expr, |$start:ident, $chunks:ident| $kernel:expr, |$i:ident| $fallback:expr $(,)?) => {{
        let (len, out): (usize, &mut [f64; STAGE]) = ($len, $out);
        let block = S::LANES * S::CHUNKS;
        let mut $start = 0;
        while $start < len {
            let n = (len - $start).min(block);
            let $chunks = n.div_ceil(S::LANES);
            let (v, ok): (S::Block, u64) = $kernel;
            let dst = out.get_mut($start..).unwrap_or(&mut []);
            for (c, o) in v.as_ref().iter().take($chunks).zip(dst.chunks_mut(S::LANES)) {
                $s.store(*c, o);
            }
            let mut left = !ok & if n >= 64 { u64::MAX } else { (1 << n) - 1 };
            while left != 0 {
                let lane = left.trailing_zeros() as usize;
                left &= left - 1;
                let $i = $start + lane;
                if let Some(o) = dst.get_mut(lane) {
                    *o = $fallback;
                }
            }
            $start += block;
        }
    }};
}

/// `out[i] = noise(input[i])`, `out.len() == input.len()`.
#[inline(always)]
pub(crate) fn points<S: Simd, T: Float, E: Element<T, D>, const D: usize>(
    s: S,
    perlin: &Perlin,
    input: &[E],
    out: &mut [T],
) {
    if scalar::<S>() {
        for (o, p) in out.iter_mut().zip(input) {
            *o = T::from_f64(kernel::scalar_noise(perlin, widen(p.coords())));
        }
        return;
    }
    let tables = Tables::<S, D>::new(s, perlin);
    let mut st = [[0.0; STAGE]; D];
    let mut res = [0.0; STAGE];
    for (inp, chunk) in input.chunks(STAGE).zip(out.chunks_mut(STAGE)) {
        stage(&mut st, inp);
        by_blocks!(
            s,
            inp.len(),
            &mut res,
            |start, chunks| kernel::noise(s, &tables, &blocks(s, &st, start), chunks),
            |i| kernel::scalar_noise(perlin, at(&st, i)),
        );
        for (o, r) in chunk.iter_mut().zip(res) {
            *o = T::from_f64(r);
        }
    }
}

/// `out[i] = inoise(lo[i], hi[i])`, the slices of one length.
#[inline(always)]
pub(crate) fn boxes<S: Simd, T: Float, E: Element<T, D>, const D: usize>(
    s: S,
    perlin: &Perlin,
    lo: &[E],
    hi: &[E],
    out: &mut [T],
) {
    if scalar::<S>() {
        for ((o, a), b) in out.iter_mut().zip(lo).zip(hi) {
            *o = T::from_f64(kernel::scalar_box_mean(perlin, widen(a.coords()), widen(b.coords())));
        }
        return;
    }
    let tables = Tables::<S, D>::new(s, perlin);
    let (mut a, mut b) = ([[0.0; STAGE]; D], [[0.0; STAGE]; D]);
    let mut res = [0.0; STAGE];
    for ((l, h), chunk) in lo.chunks(STAGE).zip(hi.chunks(STAGE)).zip(out.chunks_mut(STAGE)) {
        stage(&mut a, l);
        stage(&mut b, h);
        by_blocks!(
            s,
            chunk.len(),
            &mut res,
            |start, chunks| kernel::box_mean(
                s,
                &tables,
                &blocks(s, &a, start),
                &blocks(s, &b, start),
                chunks
            ),
            |i| kernel::scalar_box_mean(perlin, at(&a, i), at(&b, i)),
        );
        for (o, r) in chunk.iter_mut().zip(res) {
            *o = T::from_f64(r);
        }
    }
}

/// `stage` mapped by an octave, `x · frequency + shift` per axis (in `f64`, as
/// [`Octave::apply`] does).
#[inline(always)]
fn octave_stage<const D: usize>(stage: &Stage<D>, octave: &Octave, len: usize) -> Stage<D> {
    let mut out = *stage;
    for (axis, shift) in out.iter_mut().zip(octave.shift) {
        for x in axis.iter_mut().take(len) {
            *x = *x * octave.frequency + shift;
        }
    }
    out
}

/// `out[i] = fbm(input[i])`: each octave through the point kernel, summed in the scalar
/// `Fbm`'s order. `scalar_fbm` is the scalar `Fbm` (what the one-lane backend runs).
#[inline(always)]
pub(crate) fn fbm_points<S: Simd, T: Float, E: Element<T, D>, const D: usize>(
    s: S,
    fbm: &Fbm,
    input: &[E],
    out: &mut [T],
    scalar_fbm: impl Fn([T; D]) -> T,
) {
    if scalar::<S>() {
        for (o, p) in out.iter_mut().zip(input) {
            *o = scalar_fbm(p.coords());
        }
        return;
    }
    let perlin = fbm.noise();
    let tables = Tables::<S, D>::new(s, &perlin);
    let mut base = [[0.0; STAGE]; D];
    let mut res = [0.0; STAGE];
    for (inp, chunk) in input.chunks(STAGE).zip(out.chunks_mut(STAGE)) {
        let len = inp.len();
        stage(&mut base, inp);
        let mut total = [0.0; STAGE];
        for octave in fbm.octaves() {
            let st = octave_stage(&base, &octave, len);
            by_blocks!(
                s,
                len,
                &mut res,
                |start, chunks| kernel::noise(s, &tables, &blocks(s, &st, start), chunks),
                |i| kernel::scalar_noise(&perlin, at(&st, i)),
            );
            for (t, r) in total.iter_mut().zip(res).take(len) {
                *t += octave.amplitude * r;
            }
        }
        for (o, t) in chunk.iter_mut().zip(total) {
            *o = T::from_f64(t);
        }
    }
}

/// `out[i] = ifbm(lo[i], hi[i])`: each octave through the box kernel, summed in the scalar
/// `Fbm`'s order. `scalar_ifbm` is the scalar `Fbm` (what the one-lane backend runs).
#[inline(always)]
pub(crate) fn fbm_boxes<S: Simd, T: Float, E: Element<T, D>, const D: usize>(
    s: S,
    fbm: &Fbm,
    lo: &[E],
    hi: &[E],
    out: &mut [T],
    scalar_ifbm: impl Fn([T; D], [T; D]) -> T,
) {
    if scalar::<S>() {
        for ((o, a), b) in out.iter_mut().zip(lo).zip(hi) {
            *o = scalar_ifbm(a.coords(), b.coords());
        }
        return;
    }
    let perlin = fbm.noise();
    let tables = Tables::<S, D>::new(s, &perlin);
    let (mut a, mut b) = ([[0.0; STAGE]; D], [[0.0; STAGE]; D]);
    let mut res = [0.0; STAGE];
    for ((l, h), chunk) in lo.chunks(STAGE).zip(hi.chunks(STAGE)).zip(out.chunks_mut(STAGE)) {
        let len = chunk.len();
        stage(&mut a, l);
        stage(&mut b, h);
        let mut total = [0.0; STAGE];
        for octave in fbm.octaves() {
            let (oa, ob) = (octave_stage(&a, &octave, len), octave_stage(&b, &octave, len));
            by_blocks!(
                s,
                len,
                &mut res,
                |start, chunks| kernel::box_mean(
                    s,
                    &tables,
                    &blocks(s, &oa, start),
                    &blocks(s, &ob, start),
                    chunks
                ),
                |i| kernel::scalar_box_mean(&perlin, at(&oa, i), at(&ob, i)),
            );
            for (t, r) in total.iter_mut().zip(res).take(len) {
                *t += octave.amplitude * r;
            }
        }
        for (o, t) in chunk.iter_mut().zip(total) {
            *o = T::from_f64(t);
        }
    }
}

/// A slice element that holds a gradient of dimension `D`: `[T; D]`, or a bare `T` in 1D.
pub(crate) trait GradElement<T, const D: usize>: Copy {
    /// Stores `g`, rounded to `T`.
    fn set(&mut self, g: [f64; D]);
}

impl<T: BatchFloat> GradElement<T, 1> for T {
    #[inline(always)]
    fn set(&mut self, g: [f64; 1]) {
        *self = T::from_f64(g[0]);
    }
}

impl<T: BatchFloat, const D: usize> GradElement<T, D> for [T; D] {
    #[inline(always)]
    fn set(&mut self, g: [f64; D]) {
        for (o, v) in self.iter_mut().zip(g) {
            *o = T::from_f64(v);
        }
    }
}

/// [`by_blocks`] for kernels that also give a gradient: `$grad[e][..$len]` gets its components,
/// and `$fallback` is the scalar core's `(value, gradient)`.
macro_rules! by_blocks_slope {
    ($s:ident, $len:expr, $out:expr, $grad:expr, |$start:ident, $chunks:ident| $kernel:expr, |$i:ident| $fallback:expr $(,)?) => {{
        let (len, out, grad): (usize, &mut [f64; STAGE], &mut [[f64; STAGE]; D]) = ($len, $out, $grad);
        let block = S::LANES * S::CHUNKS;
        let mut $start = 0;
        while $start < len {
            let n = (len - $start).min(block);
            let $chunks = n.div_ceil(S::LANES);
            let (v, g, ok): (S::Block, [S::Block; D], u64) = $kernel;
            let dst = out.get_mut($start..).unwrap_or(&mut []);
            for (c, o) in v.as_ref().iter().take($chunks).zip(dst.chunks_mut(S::LANES)) {
                $s.store(*c, o);
            }
            for (ge, ga) in g.iter().zip(grad.iter_mut()) {
                let gdst = ga.get_mut($start..).unwrap_or(&mut []);
                for (c, o) in ge.as_ref().iter().take($chunks).zip(gdst.chunks_mut(S::LANES)) {
                    $s.store(*c, o);
                }
            }
            let mut left = !ok & if n >= 64 { u64::MAX } else { (1 << n) - 1 };
            while left != 0 {
                let lane = left.trailing_zeros() as usize;
                left &= left - 1;
                let $i = $start + lane;
                let (fv, fg): (f64, [f64; D]) = $fallback;
                if let Some(o) = dst.get_mut(lane) {
                    *o = fv;
                }
                for (ga, x) in grad.iter_mut().zip(fg) {
                    if let Some(o) = ga.get_mut($i) {
                        *o = x;
                    }
                }
            }
            $start += block;
        }
    }};
}

/// Element `i` of every axis of a result stage, as a gradient.
#[inline(always)]
fn grad_at<const D: usize>(grad: &[[f64; STAGE]; D], i: usize) -> [f64; D] {
    at(grad, i)
}

/// `out[i], grads[i] = noise_deriv(input[i])`, the slices of one length.
#[inline(always)]
pub(crate) fn points_deriv<S: Simd, T: Float, E: Element<T, D>, G: GradElement<T, D>, const D: usize>(
    s: S,
    perlin: &Perlin,
    input: &[E],
    out: &mut [T],
    grads: &mut [G],
) {
    if scalar::<S>() {
        for ((o, g), p) in out.iter_mut().zip(grads.iter_mut()).zip(input) {
            let (v, d) = kernel::scalar_noise_deriv(perlin, widen(p.coords()));
            (*o, ()) = (T::from_f64(v), g.set(d));
        }
        return;
    }
    let tables = Tables::<S, D>::new(s, perlin);
    let mut st = [[0.0; STAGE]; D];
    let (mut res, mut res_grad) = ([0.0; STAGE], [[0.0; STAGE]; D]);
    for ((inp, chunk), gchunk) in input.chunks(STAGE).zip(out.chunks_mut(STAGE)).zip(grads.chunks_mut(STAGE))
    {
        stage(&mut st, inp);
        by_blocks_slope!(
            s,
            inp.len(),
            &mut res,
            &mut res_grad,
            |start, chunks| kernel::noise_deriv(s, &tables, &blocks(s, &st, start), chunks),
            |i| kernel::scalar_noise_deriv(perlin, at(&st, i)),
        );
        for (i, ((o, g), r)) in chunk.iter_mut().zip(gchunk.iter_mut()).zip(res).enumerate() {
            *o = T::from_f64(r);
            g.set(grad_at(&res_grad, i));
        }
    }
}

/// `out[i], grads[i] = inoise_deriv(lo[i], hi[i])`, the slices of one length.
#[inline(always)]
pub(crate) fn boxes_deriv<S: Simd, T: Float, E: Element<T, D>, G: GradElement<T, D>, const D: usize>(
    s: S,
    perlin: &Perlin,
    (lo, hi): (&[E], &[E]),
    out: &mut [T],
    grads: &mut [G],
) {
    if scalar::<S>() {
        for (((o, g), a), b) in out.iter_mut().zip(grads.iter_mut()).zip(lo).zip(hi) {
            let (v, d) = kernel::scalar_box_mean_deriv(perlin, widen(a.coords()), widen(b.coords()));
            (*o, ()) = (T::from_f64(v), g.set(d));
        }
        return;
    }
    let tables = Tables::<S, D>::new(s, perlin);
    let (mut a, mut b) = ([[0.0; STAGE]; D], [[0.0; STAGE]; D]);
    let (mut res, mut res_grad) = ([0.0; STAGE], [[0.0; STAGE]; D]);
    let stages =
        lo.chunks(STAGE).zip(hi.chunks(STAGE)).zip(out.chunks_mut(STAGE)).zip(grads.chunks_mut(STAGE));
    for (((l, h), chunk), gchunk) in stages {
        stage(&mut a, l);
        stage(&mut b, h);
        by_blocks_slope!(
            s,
            chunk.len(),
            &mut res,
            &mut res_grad,
            |start, chunks| kernel::box_mean_deriv(
                s,
                &tables,
                &blocks(s, &a, start),
                &blocks(s, &b, start),
                chunks
            ),
            |i| kernel::scalar_box_mean_deriv(perlin, at(&a, i), at(&b, i)),
        );
        for (i, ((o, g), r)) in chunk.iter_mut().zip(gchunk.iter_mut()).zip(res).enumerate() {
            *o = T::from_f64(r);
            g.set(grad_at(&res_grad, i));
        }
    }
}

/// `(total, gradient) += octave · (value, gradient)` for the first `len` elements, as the
/// scalar `Fbm` sums them.
#[inline(always)]
fn add_octave<const D: usize>(
    (total, grad): (&mut [f64; STAGE], &mut [[f64; STAGE]; D]),
    octave: &Octave,
    (res, res_grad): (&[f64; STAGE], &[[f64; STAGE]; D]),
    len: usize,
) {
    for (t, r) in total.iter_mut().zip(res).take(len) {
        *t += octave.amplitude * r;
    }
    let scale = octave.amplitude * octave.frequency;
    for (ga, ra) in grad.iter_mut().zip(res_grad) {
        for (g, r) in ga.iter_mut().zip(ra).take(len) {
            *g += scale * r;
        }
    }
}

/// `out[i], grads[i] = fbm_deriv(input[i])`; `scalar` is the scalar `Fbm`'s.
#[inline(always)]
pub(crate) fn fbm_points_deriv<S: Simd, T: Float, E: Element<T, D>, G: GradElement<T, D>, const D: usize>(
    s: S,
    fbm: &Fbm,
    input: &[E],
    (out, grads): (&mut [T], &mut [G]),
    scalar_fbm: impl Fn([T; D]) -> (T, [T; D]),
) {
    if scalar::<S>() {
        for ((o, g), p) in out.iter_mut().zip(grads.iter_mut()).zip(input) {
            let (v, d) = scalar_fbm(p.coords());
            *o = v;
            g.set(widen(d));
        }
        return;
    }
    let perlin = fbm.noise();
    let tables = Tables::<S, D>::new(s, &perlin);
    let mut base = [[0.0; STAGE]; D];
    let (mut res, mut res_grad) = ([0.0; STAGE], [[0.0; STAGE]; D]);
    for ((inp, chunk), gchunk) in input.chunks(STAGE).zip(out.chunks_mut(STAGE)).zip(grads.chunks_mut(STAGE))
    {
        let len = inp.len();
        stage(&mut base, inp);
        let (mut total, mut grad) = ([0.0; STAGE], [[0.0; STAGE]; D]);
        for octave in fbm.octaves() {
            let st = octave_stage(&base, &octave, len);
            by_blocks_slope!(
                s,
                len,
                &mut res,
                &mut res_grad,
                |start, chunks| kernel::noise_deriv(s, &tables, &blocks(s, &st, start), chunks),
                |i| kernel::scalar_noise_deriv(&perlin, at(&st, i)),
            );
            add_octave((&mut total, &mut grad), &octave, (&res, &res_grad), len);
        }
        for (i, ((o, g), t)) in chunk.iter_mut().zip(gchunk.iter_mut()).zip(total).enumerate() {
            *o = T::from_f64(t);
            g.set(grad_at(&grad, i));
        }
    }
}

/// `out[i], grads[i] = ifbm_deriv(lo[i], hi[i])`; `scalar` is the scalar `Fbm`'s.
#[inline(always)]
pub(crate) fn fbm_boxes_deriv<S: Simd, T: Float, E: Element<T, D>, G: GradElement<T, D>, const D: usize>(
    s: S,
    fbm: &Fbm,
    (lo, hi): (&[E], &[E]),
    (out, grads): (&mut [T], &mut [G]),
    scalar_ifbm: impl Fn([T; D], [T; D]) -> (T, [T; D]),
) {
    if scalar::<S>() {
        for (((o, g), a), b) in out.iter_mut().zip(grads.iter_mut()).zip(lo).zip(hi) {
            let (v, d) = scalar_ifbm(a.coords(), b.coords());
            *o = v;
            g.set(widen(d));
        }
        return;
    }
    let perlin = fbm.noise();
    let tables = Tables::<S, D>::new(s, &perlin);
    let (mut a, mut b) = ([[0.0; STAGE]; D], [[0.0; STAGE]; D]);
    let (mut res, mut res_grad) = ([0.0; STAGE], [[0.0; STAGE]; D]);
    let stages =
        lo.chunks(STAGE).zip(hi.chunks(STAGE)).zip(out.chunks_mut(STAGE)).zip(grads.chunks_mut(STAGE));
    for (((l, h), chunk), gchunk) in stages {
        let len = chunk.len();
        stage(&mut a, l);
        stage(&mut b, h);
        let (mut total, mut grad) = ([0.0; STAGE], [[0.0; STAGE]; D]);
        for octave in fbm.octaves() {
            let (oa, ob) = (octave_stage(&a, &octave, len), octave_stage(&b, &octave, len));
            by_blocks_slope!(
                s,
                len,
                &mut res,
                &mut res_grad,
                |start, chunks| {
                    kernel::box_mean_deriv(s, &tables, &blocks(s, &oa, start), &blocks(s, &ob, start), chunks)
                },
                |i| kernel::scalar_box_mean_deriv(&perlin, at(&oa, i), at(&ob, i)),
            );
            add_octave((&mut total, &mut grad), &octave, (&res, &res_grad), len);
        }
        for (i, ((o, g), t)) in chunk.iter_mut().zip(gchunk.iter_mut()).zip(total).enumerate() {
            *o = T::from_f64(t);
            g.set(grad_at(&grad, i));
        }
    }
}

/// Every coordinate as `f64`.
#[inline(always)]
fn widen<T: Float, const D: usize>(p: [T; D]) -> [f64; D] {
    let mut out = [0.0; D];
    for (o, x) in out.iter_mut().zip(p) {
        *o = x.to_f64();
    }
    out
}
