//! The batch driver: inputs staged axis by axis in `f64`, [`STAGE`] elements at a time, run
//! through one of the core's kernels, octave by octave for fBm, summed in the scalar `Fbm`'s
//! order; the elements a kernel leaves (huge or non-finite coordinates, boxes crossing two or
//! more lattice lines on an axis) go to the scalar core, and zero-width boxes to the point
//! kernel, so every result is the scalar core's.
//!
//! The driver itself runs no vector instruction: it moves `f64` stages. Each backend runs
//! two kinds of [`Job`] compiled for its instructions ([`Simd::run`]): [`Prepare`] (the field's tables, once
//! per batch) and [`Kernel`] (one kernel over one stage). So a backend compiles each kernel
//! once per operation and dimension, as a function of its own, and the driver, the staging
//! and the fBm octaves not at all.
//!
//! The slices are read and written through [`Io`], a trait object, a stage at a time: the
//! driver is then compiled once per kernel and dimension, not again for each element type
//! (`f32`, `f64`) and slice shape.

use core::marker::PhantomData;

use inoise_core::kernel::{self, Evaluated, Job, Simd, Tables};
use inoise_core::{Fade, Fbm, Grid, Octave, Perlin};

use crate::backend::Batchable;
use crate::batch::BatchFloat;

mod grid;
pub(crate) use grid::{GridRows, GridRun, takes_fbm};

/// Elements staged per pass: the widest block (AVX-512, 64).
pub(crate) const STAGE: usize = 64;

/// Coordinates (or results) of up to [`STAGE`] elements, axis by axis.
pub(crate) type Stage<const D: usize> = [[f64; STAGE]; D];

/// One of the two kernels with `G` gradient components (`G` is 0, or `D` for gradients).
pub(crate) trait Op<const D: usize, const G: usize> {
    /// Boxes (two corners per element) rather than points.
    const BOXES: bool;
    /// The kernel on `chunks` chunks of a block (`hi` unused for points).
    fn block<S: Simd>(
        s: S,
        tables: &Tables<'_, S, D>,
        lo: &[S::Block; D],
        hi: &[S::Block; D],
        chunks: usize,
    ) -> Evaluated<S, G>;
    /// The scalar core on one element.
    fn one(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [f64; G]);
    /// The scalar core on an element a block kernel left: [`Op::one`]'s bits.
    fn left(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [f64; G]) {
        Self::one(perlin, lo, hi)
    }
}

/// Noise (and gradients) at points.
pub(crate) struct Points;
/// Box means (and gradients).
pub(crate) struct Boxes;

impl<const D: usize, const G: usize> Op<D, G> for Points {
    const BOXES: bool = false;
    #[inline(always)]
    fn block<S: Simd>(
        s: S,
        t: &Tables<'_, S, D>,
        lo: &[S::Block; D],
        _: &[S::Block; D],
        chunks: usize,
    ) -> Evaluated<S, G> {
        kernel::noise(s, t, lo, chunks)
    }
    // Out of line: the fallback is rare, and one copy serves every backend.
    #[inline(never)]
    fn one(perlin: &Perlin, p: [f64; D], _: [f64; D]) -> (f64, [f64; G]) {
        value_or_deriv(|| kernel::scalar_noise(perlin, p), || kernel::scalar_noise_deriv(perlin, p))
    }
}

impl<const D: usize, const G: usize> Op<D, G> for Boxes {
    const BOXES: bool = true;
    #[inline(always)]
    fn block<S: Simd>(
        s: S,
        t: &Tables<'_, S, D>,
        lo: &[S::Block; D],
        hi: &[S::Block; D],
        chunks: usize,
    ) -> Evaluated<S, G> {
        kernel::box_mean(s, t, lo, hi, chunks)
    }
    #[inline(never)]
    fn one(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [f64; G]) {
        value_or_deriv(
            || kernel::scalar_box_mean(perlin, lo, hi),
            || kernel::scalar_box_mean_deriv(perlin, lo, hi),
        )
    }
    // What a kernel leaves is mostly boxes crossing two lattice lines or more.
    #[inline(never)]
    fn left(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [f64; G]) {
        value_or_deriv(
            || kernel::scalar_box_mean_left(perlin, lo, hi),
            || kernel::scalar_box_mean_deriv_left(perlin, lo, hi),
        )
    }
}

/// `value()` for `G = 0`, else `deriv()` with its gradient as the `G` components: what an
/// operation's scalar path returns.
#[inline(always)]
fn value_or_deriv<const D: usize, const G: usize>(
    value: impl FnOnce() -> f64,
    deriv: impl FnOnce() -> (f64, [f64; D]),
) -> (f64, [f64; G]) {
    if G == 0 {
        (value(), [0.0; G])
    } else {
        let (v, g) = deriv();
        (v, widen_grad(g))
    }
}

/// A gradient as the `G` components an operation has (`G = D` when it has any).
#[inline(always)]
fn widen_grad<const D: usize, const G: usize>(g: [f64; D]) -> [f64; G] {
    let mut out = [0.0; G];
    for (o, x) in out.iter_mut().zip(g) {
        *o = x;
    }
    out
}

/// A batch's slices as the driver sees them: `len` elements, staged and stored a stage at a
/// time in `f64`.
pub(crate) trait Io<const D: usize> {
    /// Number of elements.
    fn len(&self) -> usize;
    /// Elements `start..` (at most [`STAGE`]) of the points or low corners (`hi == false`) or
    /// of the high corners into `out`, the rest of `out` zero.
    fn stage(&self, start: usize, hi: bool, out: &mut Stage<D>);
    /// Results of elements `start..` (at most [`STAGE`]) from `values` and, if the batch has
    /// gradients, from `grads` (one row per axis).
    fn put(&mut self, start: usize, values: &[f64; STAGE], grads: &[[f64; STAGE]]);
}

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

/// A slice element that holds a gradient of dimension `D`: `[T; D]`, or a bare `T` in 1D.
pub(crate) trait GradElement<T, const D: usize>: Copy {
    /// Stores component `e` of `g`, rounded to `T`.
    fn set(&mut self, e: usize, g: f64);
}

impl<T: BatchFloat> GradElement<T, 1> for T {
    #[inline(always)]
    fn set(&mut self, _: usize, g: f64) {
        *self = T::from_f64(g);
    }
}

impl<T: BatchFloat, const D: usize> GradElement<T, D> for [T; D] {
    #[inline(always)]
    fn set(&mut self, e: usize, g: f64) {
        if let Some(o) = self.get_mut(e) {
            *o = T::from_f64(g);
        }
    }
}

/// The slices of one batch: points (`lo == hi`) or boxes, values and, unless `grads` is
/// empty, gradients; all of `out`'s length (checked by the callers).
pub(crate) struct Slices<'a, T, E, G> {
    pub(crate) lo: &'a [E],
    pub(crate) hi: &'a [E],
    pub(crate) out: &'a mut [T],
    pub(crate) grads: &'a mut [G],
}

impl<T: BatchFloat, E: Element<T, D>, G: GradElement<T, D>, const D: usize> Io<D> for Slices<'_, T, E, G> {
    fn len(&self) -> usize {
        self.out.len()
    }

    fn stage(&self, start: usize, hi: bool, out: &mut Stage<D>) {
        let input = if hi { self.hi } else { self.lo };
        let input = input.get(start..).unwrap_or(&[]);
        for (e, axis) in out.iter_mut().enumerate() {
            for (slot, p) in axis.iter_mut().zip(input) {
                *slot = p.coords()[e].to_f64();
            }
            for slot in axis.iter_mut().skip(input.len()) {
                *slot = 0.0;
            }
        }
    }

    fn put(&mut self, start: usize, values: &[f64; STAGE], grads: &[[f64; STAGE]]) {
        put(self.out, self.grads, start, values, grads);
    }
}

/// Results of elements `start..` (at most [`STAGE`]) into `out` and, unless it is empty, `grads`.
fn put<T: BatchFloat, G: GradElement<T, D>, const D: usize>(
    out: &mut [T],
    grads: &mut [G],
    start: usize,
    values: &[f64; STAGE],
    grad_stage: &[[f64; STAGE]],
) {
    for (o, v) in out.get_mut(start..).unwrap_or(&mut []).iter_mut().zip(values) {
        *o = T::from_f64(*v);
    }
    for (i, g) in grads.get_mut(start..).unwrap_or(&mut []).iter_mut().take(STAGE).enumerate() {
        for (e, axis) in grad_stage.iter().enumerate() {
            g.set(e, axis.get(i).copied().unwrap_or(0.0));
        }
    }
}

/// A grid's points (or texels, `lo` at each point and `hi` at the next point on every axis)
/// and the slices of its results, all of the grid's length (checked by the callers).
pub(crate) struct GridSlices<'a, T, G, const D: usize> {
    pub(crate) grid: &'a Grid<T, D>,
    pub(crate) out: &'a mut [T],
    pub(crate) grads: &'a mut [G],
}

impl<T: BatchFloat, G: GradElement<T, D>, const D: usize> Io<D> for GridSlices<'_, T, G, D> {
    fn len(&self) -> usize {
        self.out.len()
    }

    fn stage(&self, start: usize, hi: bool, out: &mut Stage<D>) {
        let n = self.grid.len().saturating_sub(start).min(STAGE);
        let size = self.grid.size();
        let mut index = self.grid.index(start).unwrap_or([0; D]);
        for i in 0..n {
            let mut at = index;
            if hi {
                for a in &mut at {
                    *a = a.saturating_add(1);
                }
            }
            for (axis, x) in out.iter_mut().zip(self.grid.point(at)) {
                if let Some(slot) = axis.get_mut(i) {
                    *slot = x.to_f64();
                }
            }
            // The next index in storage order, `x` fastest.
            for (a, &s) in index.iter_mut().zip(&size) {
                *a += 1;
                if *a < s {
                    break;
                }
                *a = 0;
            }
        }
        for axis in out.iter_mut() {
            for slot in axis.iter_mut().skip(n) {
                *slot = 0.0;
            }
        }
    }

    fn put(&mut self, start: usize, values: &[f64; STAGE], grads: &[[f64; STAGE]]) {
        put(self.out, self.grads, start, values, grads);
    }
}

/// What a batch evaluates: a field's noise, or an fBm's sum over its octaves.
#[derive(Clone, Copy)]
pub(crate) enum Field<'a> {
    Perlin(&'a Perlin),
    Fbm(&'a Fbm),
}

impl<'a> Field<'a> {
    /// Whether the field has a period below 256 on one of the first `D` axes (those a batch
    /// of dimension `D` uses; the others' periods do not matter to it).
    pub(crate) fn is_periodic_in<const D: usize>(self) -> bool {
        self.parts().0.period().iter().take(D).any(|&p| p != 256)
    }

    /// The noise, and the fBm if it is one.
    fn parts(self) -> (Perlin, Option<&'a Fbm>) {
        match self {
            Field::Perlin(p) => (*p, None),
            Field::Fbm(f) => (f.noise(), Some(f)),
        }
    }
}

/// The [`Job`] that prepares a field's tables for a backend, once per batch.
pub(crate) struct Prepare<'a, const D: usize> {
    pub(crate) perm: &'a [u8; 256],
    pub(crate) fade: Fade,
}

impl<'a, S: Simd + 'a, const D: usize> Job<S> for Prepare<'a, D> {
    type Output = Tables<'a, S, D>;
    #[inline(always)]
    fn run(self, s: S) -> Tables<'a, S, D> {
        Tables::new(s, self.perm, self.fade)
    }
}

/// The [`Job`] that runs kernel `K` over one stage: `n` elements of `lo` (and `hi`) into `res`
/// (and `grad`), a block at a time. Returns the bit masks of the elements left to the scalar
/// core and of the zero-width boxes (for the point kernel).
pub(crate) struct Kernel<'a, 't, S: Simd, K, const D: usize, const G: usize> {
    tables: &'a Tables<'t, S, D>,
    lo: &'a Stage<D>,
    hi: &'a Stage<D>,
    n: usize,
    res: &'a mut [f64; STAGE],
    grad: &'a mut [[f64; STAGE]; G],
    op: PhantomData<K>,
}

impl<S: Simd, K: Op<D, G>, const D: usize, const G: usize> Job<S> for Kernel<'_, '_, S, K, D, G> {
    type Output = (u64, u64);
    #[inline(always)]
    fn run(self, s: S) -> (u64, u64) {
        let block = S::LANES * S::CHUNKS;
        let (mut left, mut degenerate) = (0, 0);
        let mut start = 0;
        while start < self.n {
            let m = (self.n - start).min(block);
            let chunks = m.div_ceil(S::LANES);
            let r = K::block(s, self.tables, &blocks(s, self.lo, start), &blocks(s, self.hi, start), chunks);
            let dst = self.res.get_mut(start..).unwrap_or(&mut []);
            for (c, o) in r.value.as_ref().iter().take(chunks).zip(dst.chunks_mut(S::LANES)) {
                s.store(*c, o);
            }
            for (ge, ga) in r.grad.iter().zip(self.grad.iter_mut()) {
                let gdst = ga.get_mut(start..).unwrap_or(&mut []);
                for (c, o) in ge.as_ref().iter().take(chunks).zip(gdst.chunks_mut(S::LANES)) {
                    s.store(*c, o);
                }
            }
            let elements = if m >= 64 { u64::MAX } else { (1 << m) - 1 };
            left |= (!r.computed & !r.degenerate & elements) << start;
            degenerate |= (r.degenerate & elements) << start;
            start += block;
        }
        (left, degenerate)
    }
}

/// How a stage of elements is evaluated: kernel `K` on a backend ([`Lanes`]), or the scalar
/// core element by element ([`OneByOne`]).
trait Evaluate<const D: usize, const G: usize> {
    /// Boxes rather than points (whose `hi` is unused).
    fn boxes(&self) -> bool;
    /// `out.0[..n]` (and `out.1[e][..n]`) for the staged elements `corners` (low, high).
    fn stage(
        &self,
        perlin: &Perlin,
        corners: (&Stage<D>, &Stage<D>),
        n: usize,
        out: (&mut [f64; STAGE], &mut [[f64; STAGE]; G]),
    );
}

/// Kernel `K` on backend `S`, a stage at a time; the point kernel for zero-width boxes, the
/// scalar core for the elements the kernels leave.
struct Lanes<'t, S: Simd, K, const D: usize> {
    s: S,
    tables: Tables<'t, S, D>,
    op: PhantomData<K>,
}

/// The scalar core, element by element: the one-lane backend.
struct OneByOne<K>(PhantomData<K>);

impl<K: Op<D, G>, const D: usize, const G: usize> Evaluate<D, G> for OneByOne<K> {
    fn boxes(&self) -> bool {
        K::BOXES
    }
    fn stage(
        &self,
        perlin: &Perlin,
        (lo, hi): (&Stage<D>, &Stage<D>),
        n: usize,
        (res, res_grad): (&mut [f64; STAGE], &mut [[f64; STAGE]; G]),
    ) {
        for i in 0..n {
            one::<K, D, G>(perlin, (lo, hi), i, (res, res_grad));
        }
    }
}

impl<S: Simd, K: Op<D, G>, const D: usize, const G: usize> Evaluate<D, G> for Lanes<'_, S, K, D> {
    fn boxes(&self) -> bool {
        K::BOXES
    }
    fn stage(
        &self,
        perlin: &Perlin,
        (lo, hi): (&Stage<D>, &Stage<D>),
        n: usize,
        (res, grad): (&mut [f64; STAGE], &mut [[f64; STAGE]; G]),
    ) {
        let job = Kernel::<S, K, D, G> { tables: &self.tables, lo, hi, n, res, grad, op: PhantomData };
        let (mut left, degenerate) = self.s.run(job);
        if degenerate != 0 {
            // Boxes of zero width on every axis: the point value, bit for bit.
            let (mut points, mut point_grad) = ([0.0; STAGE], [[0.0; STAGE]; G]);
            let job = Kernel::<S, Points, D, G> {
                tables: &self.tables,
                lo,
                hi: lo,
                n,
                res: &mut points,
                grad: &mut point_grad,
                op: PhantomData,
            };
            let (point_left, _) = self.s.run(job);
            let mut bits = degenerate;
            while bits != 0 {
                let i = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                if let (Some(r), Some(p)) = (res.get_mut(i), points.get(i)) {
                    *r = *p;
                }
                for (g, pg) in grad.iter_mut().zip(&point_grad) {
                    if let (Some(r), Some(p)) = (g.get_mut(i), pg.get(i)) {
                        *r = *p;
                    }
                }
            }
            left |= point_left & degenerate;
        }
        while left != 0 {
            let i = left.trailing_zeros() as usize;
            left &= left - 1;
            put_one::<D, G>(K::left(perlin, at(lo, i), at(hi, i)), i, (res, grad));
        }
    }
}

/// Element `i` of `res` (and `res_grad`) from the scalar core.
#[inline(always)]
fn one<K: Op<D, G>, const D: usize, const G: usize>(
    perlin: &Perlin,
    (lo, hi): (&Stage<D>, &Stage<D>),
    i: usize,
    (res, res_grad): (&mut [f64; STAGE], &mut [[f64; STAGE]; G]),
) {
    put_one::<D, G>(K::one(perlin, at(lo, i), at(hi, i)), i, (res, res_grad));
}

/// `(v, g)` into element `i` of `res` (and `res_grad`).
#[inline(always)]
fn put_one<const D: usize, const G: usize>(
    (v, g): (f64, [f64; G]),
    i: usize,
    (res, res_grad): (&mut [f64; STAGE], &mut [[f64; STAGE]; G]),
) {
    if let Some(o) = res.get_mut(i) {
        *o = v;
    }
    for (ga, x) in res_grad.iter_mut().zip(g) {
        if let Some(o) = ga.get_mut(i) {
            *o = x;
        }
    }
}

/// Kernel `K` over a batch's slices: what the entry points dispatch to a backend.
pub(crate) struct Run<'a, K, const D: usize, const G: usize> {
    pub(crate) field: Field<'a>,
    pub(crate) io: &'a mut dyn Io<D>,
    pub(crate) op: PhantomData<K>,
}

impl<K: Op<D, G>, const D: usize, const G: usize> Batchable for Run<'_, K, D, G> {
    /// On backend `s`: the field's tables prepared once, then the kernel a stage at a time.
    fn on<S: Simd>(self, s: S) {
        let (perlin, fbm) = self.field.parts();
        let tables = s.run(Prepare::<D> { perm: perlin.permutation(), fade: perlin.fade() });
        let lanes = Lanes::<S, K, D> { s, tables, op: PhantomData };
        drive(&lanes, &perlin, fbm, self.io);
    }

    /// On the scalar core, element by element.
    fn on_scalar(self) {
        let (perlin, fbm) = self.field.parts();
        drive(&OneByOne::<K>(PhantomData), &perlin, fbm, self.io);
    }
}

/// Runs `eval` over `io`, a stage at a time: the field once, or every octave of `fbm` summed
/// in the scalar `Fbm`'s order (values by `amplitude`, gradients by `amplitude · frequency`).
/// `eval` is a trait object, so this is compiled once per dimension and gradient count.
fn drive<const D: usize, const G: usize>(
    eval: &dyn Evaluate<D, G>,
    perlin: &Perlin,
    fbm: Option<&Fbm>,
    io: &mut dyn Io<D>,
) {
    let len = io.len();
    let boxes = eval.boxes();
    let (mut lo, mut hi) = ([[0.0; STAGE]; D], [[0.0; STAGE]; D]);
    let (mut res, mut res_grad) = ([0.0; STAGE], [[0.0; STAGE]; G]);
    let mut start = 0;
    while start < len {
        let n = (len - start).min(STAGE);
        io.stage(start, false, &mut lo);
        if boxes {
            io.stage(start, true, &mut hi);
        }
        let Some(f) = fbm else {
            eval.stage(perlin, (&lo, &hi), n, (&mut res, &mut res_grad));
            io.put(start, &res, &res_grad);
            start += STAGE;
            continue;
        };
        let (mut total, mut grad) = ([0.0; STAGE], [[0.0; STAGE]; G]);
        let (mut octave_lo, mut octave_hi) = ([[0.0; STAGE]; D], [[0.0; STAGE]; D]);
        for o in f.octaves() {
            octave_stage(&lo, &o, n, &mut octave_lo);
            if boxes {
                octave_stage(&hi, &o, n, &mut octave_hi);
            }
            // An octave of a periodic fBm may have a longer period than the field (the block
            // kernels' `Lanes` only run fields plain on the batch's axes, whose octaves are too).
            let field = f.octave_noise(&o);
            eval.stage(&field, (&octave_lo, &octave_hi), n, (&mut res, &mut res_grad));
            add_octave((&mut total, &mut grad), &o, (&res, &res_grad), n);
        }
        io.put(start, &total, &grad);
        start += STAGE;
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

/// The first `len` elements of `stage` mapped by an octave into `out`, `x · frequency + shift`
/// per axis (in `f64`, as [`Octave::apply`] does).
#[inline(always)]
fn octave_stage<const D: usize>(stage: &Stage<D>, octave: &Octave, len: usize, out: &mut Stage<D>) {
    for ((o, axis), shift) in out.iter_mut().zip(stage).zip(octave.shift::<D>()) {
        for (y, x) in o.iter_mut().zip(axis).take(len) {
            *y = *x * octave.frequency + shift;
        }
    }
}

/// `(total, gradient) += octave · (value, gradient)` for the first `len` elements, as the
/// scalar `Fbm` sums them.
#[inline(always)]
fn add_octave<const G: usize>(
    (total, grad): (&mut [f64; STAGE], &mut [[f64; STAGE]; G]),
    octave: &Octave,
    (res, res_grad): (&[f64; STAGE], &[[f64; STAGE]; G]),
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
