//! The `f32` evaluation's batches: [`Batch`]`<`[`Single`]`>`, with `Single`'s bits. On the
//! `avx2` backend blocks of 32 in four registers of eight `f32` lanes (`Avx2Single32`), on
//! `avx512vbmi` blocks of 64 in four registers of sixteen (`Avx512Single`), the whole slice in
//! one call compiled for the backend; the elements the kernels leave (boxes crossing two or
//! more lattice lines on an axis, boxes of zero width, huge or non-finite coordinates) and
//! every element on the other backends or of a periodic field take `Single` itself.

use inoise_core::{Grid, GridError, LengthError, Single, SingleFbm};

use super::{Batch, check_boxes};
use crate::backend::Backend;

/// The batch methods of the `f32` evaluation.
macro_rules! single_batches {
    ($(($noise:ident, $inoise:ident, $d:literal, $example:literal, $box_example:literal)),* $(,)?) => {
        impl Batch<'_, Single> {
            $(
                #[doc = concat!("[`Single::", stringify!($noise), "`] of every `input[i]` into `out[i]`, its bits.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `out.len() != input.len()` (nothing is written).")]
                pub fn $noise(&self, input: &[[f32; $d]], out: &mut [f32]) -> Result<(), LengthError> {
                    LengthError::check("out", input.len(), out.len())?;
                    run::<$d, false>(self, input, input, out);
                    Ok(())
                }

                #[doc = concat!("[`Single::", stringify!($inoise), "`] of every box `[lo[i], hi[i]]` into `out[i]`, its bits.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $box_example, "\n```\n\n# Errors\n[`LengthError`] if `hi` or `out` is not as long as `lo` (nothing is written).")]
                pub fn $inoise(&self, lo: &[[f32; $d]], hi: &[[f32; $d]], out: &mut [f32]) -> Result<(), LengthError> {
                    check_boxes(lo.len(), hi.len())?;
                    LengthError::check("out", lo.len(), out.len())?;
                    run::<$d, true>(self, lo, hi, out);
                    Ok(())
                }
            )*
        }
    };
}

single_batches!(
    (
        noise2,
        inoise2,
        2,
        "use inoise::simd::Batch;\nlet single = inoise::Perlin::improved().single();\nlet mut out = [0.0f32; 2];\nBatch::new(&single).noise2(&[[0.25, 0.5], [3.0, 4.0]], &mut out)?;\nassert_eq!(out, [single.noise2([0.25, 0.5]), 0.0]);\n# Ok::<(), Box<dyn std::error::Error>>(())",
        "use inoise::simd::Batch;\nlet single = inoise::Perlin::improved().single();\nlet (lo, hi) = ([[0.1f32, 0.2], [0.0, 0.0]], [[0.6, 0.5], [3.5, 0.5]]);\nlet mut out = [0.0f32; 2];\nBatch::new(&single).inoise2(&lo, &hi, &mut out)?;\nassert_eq!(out, [single.inoise2(lo[0], hi[0]), single.inoise2(lo[1], hi[1])]);\nassert!(Batch::new(&single).inoise2(&lo, &hi[..1], &mut out).is_err());\n# Ok::<(), Box<dyn std::error::Error>>(())"
    ),
    (
        noise3,
        inoise3,
        3,
        "use inoise::simd::Batch;\nlet single = inoise::Perlin::improved().single();\nlet mut out = [0.0f32; 9];\nBatch::new(&single).noise3(&[[0.5; 3]; 9], &mut out)?;\nassert_eq!(out, [-0.25; 9]);\n# Ok::<(), Box<dyn std::error::Error>>(())",
        "use inoise::simd::Batch;\nlet single = inoise::Perlin::improved().single();\nlet mut out = [0.0f32; 1];\nBatch::new(&single).inoise3(&[[0.1; 3]], &[[0.4; 3]], &mut out)?;\nassert_eq!(out[0], single.inoise3([0.1; 3], [0.4; 3]));\n# Ok::<(), Box<dyn std::error::Error>>(())"
    ),
);

impl Batch<'_, SingleFbm> {
    /// [`SingleFbm::fbm2`] of every `input[i]` into `out[i]`, its bits: the octaves in the
    /// same order and arithmetic, each a block at a time.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// use inoise::{Fbm, Perlin, simd::Batch};
    /// let f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?.single();
    /// let pts: Vec<[f32; 2]> = (0..100).map(|i| [i as f32 * 0.37, 1.5]).collect();
    /// let mut out = vec![0.0f32; 100];
    /// Batch::new(&f).fbm2(&pts, &mut out)?;
    /// assert_eq!(out[42], f.fbm2(pts[42]));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthError`] if `out.len() != input.len()` (nothing is written).
    pub fn fbm2(&self, input: &[[f32; 2]], out: &mut [f32]) -> Result<(), LengthError> {
        LengthError::check("out", input.len(), out.len())?;
        run_fbm::<2>(self, input, out);
        Ok(())
    }

    /// [`SingleFbm::fbm3`] of every `input[i]` into `out[i]`, its bits.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// use inoise::{Fbm, Perlin, simd::Batch};
    /// let f = Fbm::new(Perlin::seeded(3), 5, 2.0, 0.5)?.single();
    /// let mut out = [0.0f32; 2];
    /// Batch::new(&f).fbm3(&[[0.3, 0.7, -1.1], [f32::NAN, 0.0, 0.0]], &mut out)?;
    /// assert_eq!(out[0], f.fbm3([0.3, 0.7, -1.1]));
    /// assert!(out[1].is_nan());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`LengthError`] if `out.len() != input.len()` (nothing is written).
    pub fn fbm3(&self, input: &[[f32; 3]], out: &mut [f32]) -> Result<(), LengthError> {
        LengthError::check("out", input.len(), out.len())?;
        run_fbm::<3>(self, input, out);
        Ok(())
    }
}

impl Batch<'_, Single> {
    /// [`Single::noise2`] of every point of `grid` into `out`, in the grid's order
    /// ([`Grid::points`]), its bits: the points a block at a time through
    /// [`noise2`](Self::noise2).
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// use inoise::{Grid, Perlin, simd::Batch};
    /// let single = Perlin::improved().single();
    /// let grid = Grid::new([-3.0f32, 0.5], [0.125; 2], [40, 9])?;
    /// let mut out = vec![0.0; grid.len()];
    /// Batch::new(&single).noise2_grid(&grid, &mut out)?;
    /// assert!(grid.points().zip(&out).all(|(p, &v)| v == single.noise2(p)));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`GridError::OutputLength`] if `out.len() != grid.len()` (nothing is written).
    pub fn noise2_grid(&self, grid: &Grid<f32, 2>, out: &mut [f32]) -> Result<(), GridError> {
        grid_run(self.backend, self.field, None, grid, out, |p, o| run::<2, false>(self, p, p, o))
    }

    /// [`Single::noise3`] of every point of `grid` into `out`, in the grid's order, its bits.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// use inoise::{Grid, Perlin, simd::Batch};
    /// let single = Perlin::seeded(7).single();
    /// let grid = Grid::new([0.1f32; 3], [0.125; 3], [17, 5, 3])?;
    /// let mut out = vec![0.0; grid.len()];
    /// Batch::new(&single).noise3_grid(&grid, &mut out)?;
    /// assert!(grid.points().zip(&out).all(|(p, &v)| v == single.noise3(p)));
    /// assert!(Batch::new(&single).noise3_grid(&grid, &mut out[1..]).is_err());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`GridError::OutputLength`] if `out.len() != grid.len()` (nothing is written).
    pub fn noise3_grid(&self, grid: &Grid<f32, 3>, out: &mut [f32]) -> Result<(), GridError> {
        grid_run(self.backend, self.field, None, grid, out, |p, o| run::<3, false>(self, p, p, o))
    }
}

impl Batch<'_, SingleFbm> {
    /// [`SingleFbm::fbm2`] of every point of `grid` into `out`, in the grid's order, its bits.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// use inoise::{Fbm, Grid, Perlin, simd::Batch};
    /// let f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?.single();
    /// let grid = Grid::new([0.0f32; 2], [0.125; 2], [33, 20])?;
    /// let mut out = vec![0.0; grid.len()];
    /// Batch::new(&f).fbm2_grid(&grid, &mut out)?;
    /// assert!(grid.points().zip(&out).all(|(p, &v)| v == f.fbm2(p)));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`GridError::OutputLength`] if `out.len() != grid.len()` (nothing is written).
    pub fn fbm2_grid(&self, grid: &Grid<f32, 2>, out: &mut [f32]) -> Result<(), GridError> {
        let single = self.field.fbm().noise().single();
        grid_run(self.backend, &single, Some(self.field), grid, out, |p, o| run_fbm::<2>(self, p, o))
    }

    /// [`SingleFbm::fbm3`] of every point of `grid` into `out`, in the grid's order, its bits.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// use inoise::{Fbm, Grid, Perlin, simd::Batch};
    /// let f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?.single();
    /// let grid = Grid::new([-1.0f32; 3], [0.25; 3], [9, 4, 4])?;
    /// let mut out = vec![0.0; grid.len()];
    /// Batch::new(&f).fbm3_grid(&grid, &mut out)?;
    /// assert!(grid.points().zip(&out).all(|(p, &v)| v == f.fbm3(p)));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`GridError::OutputLength`] if `out.len() != grid.len()` (nothing is written).
    pub fn fbm3_grid(&self, grid: &Grid<f32, 3>, out: &mut [f32]) -> Result<(), GridError> {
        let single = self.field.fbm().noise().single();
        grid_run(self.backend, &single, Some(self.field), grid, out, |p, o| run_fbm::<3>(self, p, o))
    }
}

/// A grid of `single` (the noise of an fBm's octaves, with `fbm`) into `out`: on an `f32`
/// backend the grid kernel (each block of columns split and hashed once, down every row),
/// where the field has period 256 on the grid's axes; else the points `GRID_CHUNK` at a time
/// through `batch`.
fn grid_run<const D: usize>(
    backend: Backend,
    single: &Single,
    fbm: Option<&SingleFbm>,
    grid: &Grid<f32, D>,
    out: &mut [f32],
    batch: impl FnMut(&[[f32; D]], &mut [f32]),
) -> Result<(), GridError> {
    if out.len() != grid.len() {
        return Err(GridError::OutputLength { expected: grid.len(), found: out.len() });
    }
    if grid.is_empty() {
        // No rows, however many columns: nothing to prepare them for.
        return Ok(());
    }
    #[cfg(target_arch = "x86_64")]
    if single.perlin().period().iter().take(D).all(|&p| p == 256)
        && vectors::on_f32_backend::<false, _>(
            backend,
            vectors::GridJob::<D> { single, fbm, grid, out: &mut *out },
        )
    {
        return Ok(());
    }
    let _ = (backend, single, fbm);
    by_chunks(grid, out, batch);
    Ok(())
}

/// Points of a grid per call of the batch loops: whole blocks of every `f32` backend, and few
/// enough to stay in the first-level cache.
const GRID_CHUNK: usize = 256;

/// Every point of `grid` ([`Grid::points`], storage order), `GRID_CHUNK` at a time through
/// `eval` into the matching elements of `out` (of the grid's length).
fn by_chunks<const D: usize>(
    grid: &Grid<f32, D>,
    out: &mut [f32],
    mut eval: impl FnMut(&[[f32; D]], &mut [f32]),
) {
    let mut points = grid.points();
    let mut chunk = [[0.0f32; D]; GRID_CHUNK];
    for o in out.chunks_mut(GRID_CHUNK) {
        for (c, p) in chunk.iter_mut().zip(&mut points) {
            *c = p;
        }
        eval(chunk.get(..o.len()).unwrap_or(&[]), o);
    }
}

/// Every point of `input` into `out` (the lengths checked): the vector octaves where the
/// field has period 256 on the axes used (so every octave's field is the fBm's own), else
/// `SingleFbm` element by element.
fn run_fbm<const D: usize>(batch: &Batch<'_, SingleFbm>, input: &[[f32; D]], out: &mut [f32]) {
    let fbm = batch.field;
    #[cfg(target_arch = "x86_64")]
    if fbm.fbm().noise().period().iter().take(D).all(|&p| p == 256)
        && vectors::on_f32_backend::<false, _>(
            batch.backend,
            vectors::FbmJob::<D> { fbm, input, out: &mut *out },
        )
    {
        return;
    }
    let _ = batch;
    for (o, p) in out.iter_mut().zip(input) {
        *o = one_fbm::<D>(fbm, *p);
    }
}

/// One fBm value by `SingleFbm` itself, out of line.
#[inline(never)]
fn one_fbm<const D: usize>(fbm: &SingleFbm, p: [f32; D]) -> f32 {
    let at = |e: usize| p.get(e).copied().unwrap_or(0.0);
    if D == 2 { fbm.fbm2([at(0), at(1)]) } else { fbm.fbm3([at(0), at(1), at(2)]) }
}

/// Every element of `lo` (to `hi` for boxes) into `out`, the lengths checked.
fn run<const D: usize, const BOXES: bool>(
    batch: &Batch<'_, Single>,
    lo: &[[f32; D]],
    hi: &[[f32; D]],
    out: &mut [f32],
) {
    let single = batch.field;
    #[cfg(target_arch = "x86_64")]
    if single.perlin().period().iter().take(D).all(|&p| p == 256)
        && vectors::on_f32_backend::<false, _>(
            batch.backend,
            vectors::Job::<D, BOXES> { single, lo, hi, out: &mut *out },
        )
    {
        return;
    }
    let _ = batch;
    for ((o, l), h) in out.iter_mut().zip(lo).zip(hi) {
        *o = one::<D, BOXES>(single, *l, *h);
    }
}

/// One point of `single` (the noise of one octave), out of line: for the grid jobs' points
/// the vector kernel leaves.
#[cfg(target_arch = "x86_64")]
#[inline(never)]
fn one_point<const D: usize>(single: &Single, p: [f32; D]) -> f32 {
    one::<D, false>(single, p, p)
}

/// One element by `Single` itself. Out of line: one copy, not one per backend's loop.
#[inline(never)]
fn one<const D: usize, const BOXES: bool>(single: &Single, lo: [f32; D], hi: [f32; D]) -> f32 {
    let at = |p: &[f32; D], e: usize| p.get(e).copied().unwrap_or(0.0);
    let (l2, h2) = ([at(&lo, 0), at(&lo, 1)], [at(&hi, 0), at(&hi, 1)]);
    let (l3, h3) = ([l2[0], l2[1], at(&lo, 2)], [h2[0], h2[1], at(&hi, 2)]);
    match (D, BOXES) {
        (2, false) => single.noise2(l2),
        (2, true) => single.inoise2(l2, h2),
        (_, false) => single.noise3(l3),
        _ => single.inoise3(l3, h3),
    }
}

/// The vector loop on the `f32` backends.
#[cfg(target_arch = "x86_64")]
mod vectors {
    use inoise_core::kernel::{self, GridColumns, Simd, Tables};
    use inoise_core::{Grid, Single, SingleFbm};

    use crate::arch::avx2::Avx2Single32;
    use crate::arch::avx512::{Avx512Single, GradStore, GradsAs};
    use crate::backend::Backend;

    /// The most elements a block of an `f32` backend holds.
    const MOST: usize = 64;

    /// An `f32` backend's registers from and to `f32` values, and its blocks through them.
    pub(super) trait F32Lanes: Simd {
        /// This backend keeping the gradients it looks up as `f32`, for grid rows that reuse
        /// them (itself where it has no such form).
        type FloatGrads: F32Lanes + Simd<Block = Self::Block>;
        /// The [`FloatGrads`](Self::FloatGrads) token: it exists once this one does.
        fn float_grads(self) -> Self::FloatGrads;
        /// A register from `LANES` values.
        fn register(self, x: &[f32]) -> Self::F;
        /// A register's `LANES` values into `out`.
        fn register_values(self, v: Self::F, out: &mut [f32]);

        /// A block from `LANES × CHUNKS` values.
        #[inline(always)]
        fn block_of(self, x: &[f32; MOST]) -> Self::Block {
            let mut block = self.block(self.splat(0.0));
            // A loop, not `map`: a closure's body would not be compiled for the backend.
            for (b, lanes) in block.as_mut().iter_mut().zip(x.chunks_exact(Self::LANES)) {
                *b = self.register(lanes);
            }
            block
        }
        /// A block's `LANES × CHUNKS` values.
        #[inline(always)]
        fn values_of(self, v: &Self::Block) -> [f32; MOST] {
            let mut out = [0.0; MOST];
            for (o, chunk) in out.chunks_exact_mut(Self::LANES).zip(v.as_ref()) {
                self.register_values(*chunk, o);
            }
            out
        }
    }

    impl F32Lanes for Avx2Single32 {
        type FloatGrads = Self;
        #[inline(always)]
        fn float_grads(self) -> Self {
            self
        }
        #[inline(always)]
        fn register(self, x: &[f32]) -> Self::F {
            let mut lanes = [0.0; 8];
            lanes.copy_from_slice(x);
            self.lanes(&lanes)
        }
        #[inline(always)]
        fn register_values(self, v: Self::F, out: &mut [f32]) {
            out.copy_from_slice(&self.to_array(v));
        }
    }

    impl<const FLOAT_GRADS: bool> F32Lanes for Avx512Single<FLOAT_GRADS>
    where
        GradsAs<FLOAT_GRADS>: GradStore,
    {
        type FloatGrads = Avx512Single<true>;
        #[inline(always)]
        fn float_grads(self) -> Avx512Single<true> {
            self.with_float_grads()
        }
        #[inline(always)]
        fn register(self, x: &[f32]) -> Self::F {
            let mut lanes = [0.0; 16];
            lanes.copy_from_slice(x);
            self.lanes(&lanes)
        }
        #[inline(always)]
        fn register_values(self, v: Self::F, out: &mut [f32]) {
            out.copy_from_slice(&self.to_array(v));
        }
    }

    /// Runs `job` on `backend`'s `f32` backend (`Avx512Single` on `avx512vbmi`, keeping its
    /// gradients as `f32` with `FLOAT_GRADS`; `Avx2Single32` on `avx2`), if it has one and
    /// this CPU runs it: whether it ran.
    pub(super) fn on_f32_backend<const FLOAT_GRADS: bool, J>(backend: Backend, job: J) -> bool
    where
        GradsAs<FLOAT_GRADS>: GradStore,
        J: kernel::Job<Avx512Single<FLOAT_GRADS>, Output = ()> + kernel::Job<Avx2Single32, Output = ()>,
    {
        if backend == Backend::Avx512Vbmi
            && let Some(s) = Avx512Single::<FLOAT_GRADS>::new()
        {
            s.run(job);
            return true;
        }
        if matches!(backend, Backend::Avx2 | Backend::Avx512Vbmi)
            && let Some(s) = Avx2Single32::new()
        {
            s.run(job);
            return true;
        }
        false
    }

    /// A whole slice, a block at a time.
    pub(super) struct Job<'a, const D: usize, const BOXES: bool> {
        pub single: &'a Single,
        pub lo: &'a [[f32; D]],
        pub hi: &'a [[f32; D]],
        pub out: &'a mut [f32],
    }

    impl<S: F32Lanes, const D: usize, const BOXES: bool> kernel::Job<S> for Job<'_, D, BOXES> {
        type Output = ();
        #[inline(always)]
        fn run(self, s: S) {
            let perlin = self.single.perlin();
            let tables = Tables::<_, D>::new(s, perlin.permutation(), perlin.fade());
            let per_block = (S::LANES * S::CHUNKS).min(MOST);
            for (k, out) in self.out.chunks_mut(per_block).enumerate() {
                let (lo, hi) =
                    (axes(self.lo, k * per_block, per_block), axes(self.hi, k * per_block, per_block));
                let zero = s.block(s.splat(0.0));
                let (mut l, mut h) = ([zero; D], [zero; D]);
                // A loop, not `map`: a closure's body would not be compiled for the backend.
                for e in 0..D {
                    (l[e], h[e]) = (s.block_of(&lo[e]), s.block_of(&hi[e]));
                }
                let chunks = out.len().div_ceil(S::LANES);
                let r = if BOXES {
                    kernel::box_mean::<_, D, 0>(s, &tables, &l, &h, chunks)
                } else {
                    s.run(Points { tables: &tables, x: &l, chunks })
                };
                let values = s.values_of(&r.value);
                let all = if out.len() >= 64 { u64::MAX } else { (1 << out.len()) - 1 };
                if r.computed & all == all {
                    // Every element computed: a plain copy.
                    for (o, &v) in out.iter_mut().zip(&values) {
                        *o = v;
                    }
                    continue;
                }
                for (i, (o, &v)) in out.iter_mut().zip(&values).enumerate() {
                    *o = if r.computed >> i & 1 == 1 {
                        v
                    } else {
                        let element =
                            |a: &[[f32; MOST]; D]| -> [f32; D] { core::array::from_fn(|e| a[e][i]) };
                        super::one::<D, BOXES>(self.single, element(&lo), element(&hi))
                    };
                }
            }
        }
    }

    /// The point kernel on one block, a stage of its own ([`Simd::run`]): one copy per backend
    /// and dimension, shared by the points' and the fBm's loops.
    struct Points<'a, 't, S: Simd, const D: usize> {
        tables: &'a Tables<'t, S, D>,
        x: &'a [S::Block; D],
        chunks: usize,
    }

    impl<S: F32Lanes, const D: usize> kernel::Job<S> for Points<'_, '_, S, D> {
        type Output = kernel::Evaluated<S, 0>;
        #[inline(always)]
        fn run(self, s: S) -> Self::Output {
            kernel::noise::<_, D, 0>(s, self.tables, self.x, self.chunks)
        }
    }

    /// A whole slice of fBm points, a block at a time, octave by octave.
    pub(super) struct FbmJob<'a, const D: usize> {
        pub fbm: &'a SingleFbm,
        pub input: &'a [[f32; D]],
        pub out: &'a mut [f32],
    }

    impl<S: F32Lanes, const D: usize> kernel::Job<S> for FbmJob<'_, D> {
        type Output = ();
        #[inline(always)]
        #[allow(clippy::cast_possible_truncation)]
        fn run(self, s: S) {
            let (fbm, noise) = (self.fbm.fbm(), self.fbm.fbm().noise());
            let single = noise.single();
            let tables = Tables::<_, D>::new(s, noise.permutation(), noise.fade());
            let per_block = (S::LANES * S::CHUNKS).min(MOST);
            for (k, out) in self.out.chunks_mut(per_block).enumerate() {
                let p = axes(self.input, k * per_block, per_block);
                let zero = s.block(s.splat(0.0));
                let mut x = [zero; D];
                for e in 0..D {
                    x[e] = s.block_of(&p[e]);
                }
                let chunks = out.len().div_ceil(S::LANES);
                let all = if out.len() >= 64 { u64::MAX } else { (1 << out.len()) - 1 };
                let mut total = zero;
                for octave in fbm.octaves() {
                    // `SingleFbm`'s arithmetic: `p · f + shift` and `total + a · v` in `f32`.
                    let (f, a, shift) =
                        (octave.frequency as f32, octave.amplitude as f32, octave.shift::<D>());
                    let mut q = [zero; D];
                    for e in 0..D {
                        let (fv, sv) = (s.splat(f64::from(f)), s.splat(f64::from(shift[e] as f32)));
                        for c in 0..chunks {
                            q[e].as_mut()[c] = x[e].as_ref()[c] * fv + sv;
                        }
                    }
                    let r = s.run(Points { tables: &tables, x: &q, chunks });
                    let mut v = r.value;
                    if r.computed & all != all {
                        let mut values = s.values_of(&v);
                        let q_values: [[f32; MOST]; D] = core::array::from_fn(|e| s.values_of(&q[e]));
                        for (i, slot) in values.iter_mut().enumerate().take(out.len()) {
                            if r.computed >> i & 1 == 0 {
                                *slot =
                                    super::one_point::<D>(&single, core::array::from_fn(|e| q_values[e][i]));
                            }
                        }
                        v = s.block_of(&values);
                    }
                    let av = s.splat(f64::from(a));
                    for c in 0..chunks {
                        total.as_mut()[c] = total.as_ref()[c] + av * v.as_ref()[c];
                    }
                }
                for (o, &t) in out.iter_mut().zip(&s.values_of(&total)) {
                    *o = t;
                }
            }
        }
    }

    /// A whole grid of points: for each block of columns, every row, through the grid kernel.
    pub(super) struct GridJob<'a, const D: usize> {
        /// The field, or an fBm's octaves' field.
        pub single: &'a Single,
        /// The fBm, summed as `SingleFbm` sums it; `None` for the plain field.
        pub fbm: Option<&'a SingleFbm>,
        pub grid: &'a Grid<f32, D>,
        pub out: &'a mut [f32],
    }

    /// A layer's columns, keeping their gradients as `f32` where the grid's rows reuse them
    /// (rows at most half a cell apart), as bytes where each row's are new.
    #[derive(Clone, Copy)]
    enum Columns<S: F32Lanes, const D: usize> {
        Bytes(GridColumns<S, D>),
        Floats(GridColumns<S::FloatGrads, D>),
    }

    impl<S: F32Lanes, const D: usize> kernel::Job<S> for GridJob<'_, D> {
        type Output = ();
        #[inline(always)]
        #[allow(clippy::cast_possible_truncation)]
        fn run(self, s: S) {
            let perlin = self.single.perlin();
            let tables = Tables::<_, D>::new(s, perlin.permutation(), perlin.fade());
            let fs = s.float_grads();
            let float_tables = Tables::<_, D>::new(fs, perlin.permutation(), perlin.fade());
            let size = self.grid.size();
            // How far apart the rows are in cells, at frequency 1.
            let row_step = if size.get(1).is_some_and(|&n| n > 1) {
                self.grid.step().get(1).map_or(f32::INFINITY, |s| s.abs())
            } else {
                f32::INFINITY
            };
            let per_block = (S::LANES * S::CHUNKS).min(MOST);
            let rows = self.grid.len().checked_div(size[0]).unwrap_or(0);
            let octaves = self.fbm.map(|f| {
                f.fbm().octaves().map(|o| {
                    let shift = o.shift::<D>();
                    (o.frequency as f32, o.amplitude as f32, core::array::from_fn(|e| shift[e] as f32))
                })
            });
            // An fBm's octaves in `f32` (frequency, amplitude, shift, as `SingleFbm` rounds them),
            // or the plain field's one layer without an octave.
            let plain: Option<Option<(f32, f32, [f32; D])>> = octaves.is_none().then_some(None);
            let mut x0 = 0;
            while x0 < size[0] {
                let n = (size[0] - x0).min(per_block);
                let chunks = n.div_ceil(S::LANES);
                let all = if n >= 64 { u64::MAX } else { (1 << n) - 1 };
                // The lanes past the grid repeat its last column, so they lie in its cells.
                let mut xs = [0.0f32; MOST];
                for (i, x) in xs.iter_mut().enumerate() {
                    *x = self.grid.coordinate(0, x0 + i.min(n - 1)).unwrap_or(f32::NAN);
                }
                // Layer by layer (an fBm's octaves, lowest first; a plain field's one layer,
                // its columns as they are), each down every row: a layer's columns stay in
                // registers across its rows, and only one is on the stack. An fBm sums into
                // the output in its octaves' order, from `+0` as `SingleFbm` does.
                for (k, o) in octaves.clone().into_iter().flatten().map(Some).chain(plain).enumerate() {
                    let mut cx = xs;
                    let mut frequency = 1.0;
                    if let Some((f, _, shift)) = o {
                        for x in &mut cx {
                            *x = *x * f + shift[0];
                        }
                        frequency = f;
                    }
                    let block = s.block_of(&cx);
                    let mut columns = if row_step * frequency <= 0.5 {
                        Columns::Floats(kernel::grid_columns::<_, D, 0>(fs, &float_tables, &block, chunks))
                    } else {
                        Columns::Bytes(kernel::grid_columns::<_, D, 0>(s, &tables, &block, chunks))
                    };
                    let mut index = [0usize; D];
                    for row in 0..rows {
                        let mut q = [0.0f32; D];
                        for (e, (c, &i)) in q.iter_mut().zip(&index).enumerate().skip(1) {
                            *c = self.grid.coordinate(e, i).unwrap_or(f32::NAN);
                        }
                        if let Some((f, _, shift)) = o {
                            for (c, &sh) in q.iter_mut().zip(&shift).skip(1) {
                                *c = *c * f + sh;
                            }
                        }
                        let row_at = q.map(f64::from);
                        let (mut v, computed) = match &mut columns {
                            Columns::Bytes(c) => {
                                let r = kernel::grid_noise::<_, D, 0>(s, &tables, c, row_at);
                                (r.value, r.computed)
                            }
                            Columns::Floats(c) => {
                                let r = kernel::grid_noise::<_, D, 0>(fs, &float_tables, c, row_at);
                                (r.value, r.computed)
                            }
                        };
                        if computed & all != all {
                            let mut values = s.values_of(&v);
                            for (i, slot) in values.iter_mut().enumerate().take(n) {
                                if computed >> i & 1 == 0 {
                                    let mut point = q;
                                    point[0] = cx[i];
                                    *slot = super::one_point::<D>(self.single, point);
                                }
                            }
                            v = s.block_of(&values);
                        }
                        let start = row * size[0] + x0;
                        if let Some(out) = self.out.get_mut(start..start + n) {
                            let mut total = s.block(s.splat(0.0));
                            if k > 0 {
                                if n == per_block {
                                    for (t, o) in total.as_mut().iter_mut().zip(out.chunks_exact(S::LANES)) {
                                        *t = s.register(o);
                                    }
                                } else {
                                    let mut lanes = [0.0f32; MOST];
                                    lanes[..n].copy_from_slice(out);
                                    total = s.block_of(&lanes);
                                }
                            }
                            match o {
                                None => total = v,
                                Some((_, a, _)) => {
                                    let av = s.splat(f64::from(a));
                                    for c in 0..chunks {
                                        total.as_mut()[c] = total.as_ref()[c] + av * v.as_ref()[c];
                                    }
                                }
                            }
                            if n == per_block {
                                for (o, &r) in out.chunks_exact_mut(S::LANES).zip(total.as_ref()) {
                                    s.register_values(r, o);
                                }
                            } else {
                                out.copy_from_slice(&s.values_of(&total)[..n]);
                            }
                        }
                        for (i, &sz) in index.iter_mut().zip(&size).skip(1) {
                            *i += 1;
                            if *i < sz {
                                break;
                            }
                            *i = 0;
                        }
                    }
                }
                x0 += per_block;
            }
        }
    }

    /// The `N` elements of `block` axis by axis into `out`.
    #[inline(always)]
    fn whole_block<const D: usize, const N: usize>(block: &[[f32; D]; N], out: &mut [[f32; MOST]; D]) {
        for (i, p) in block.iter().enumerate() {
            for (o, &x) in out.iter_mut().zip(p) {
                o[i] = x;
            }
        }
    }

    /// Elements `start..start + per_block` (at most `MOST`) of `v` axis by axis, the last element
    /// repeated past the end of `v`.
    #[inline(always)]
    fn axes<const D: usize>(v: &[[f32; D]], start: usize, per_block: usize) -> [[f32; MOST]; D] {
        let mut out = [[0.0; MOST]; D];
        let rest = v.get(start..).unwrap_or(&[]);
        // A whole block, of a length known at compile time: no per-element test, so the copy
        // is vectorised.
        let whole = match per_block {
            MOST => rest.first_chunk::<MOST>().map(|b| whole_block(b, &mut out)),
            32 => rest.first_chunk::<32>().map(|b| whole_block(b, &mut out)),
            _ => None,
        };
        if whole.is_some() {
            return out;
        }
        for i in 0..MOST {
            if let Some(p) = v.get(start + i).or(v.last()) {
                for (o, &x) in out.iter_mut().zip(p) {
                    o[i] = x;
                }
            }
        }
        out
    }
}
