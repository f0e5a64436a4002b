//! `inoise._inoise`: the compiled half of the `inoise` Python package.
//!
//! The public API is `inoise/__init__.py`, which checks and converts its arguments (dtypes,
//! shapes, broadcasting) with numpy and calls the functions here with C-contiguous `float32` or
//! `float64` arrays, their outputs allocated and of the right shapes. Every function here checks
//! again what it relies on (dtypes, contiguity, lengths) and raises instead of trusting its
//! caller, so calling this module directly cannot crash the interpreter either.
//!
//! Each computation runs with the GIL released (`Python::detach`), through the SIMD dispatch of
//! `inoise::simd::batch` and `inoise::simd::grid`, and inside `catch_unwind`: nothing here can
//! panic on any input (no indexing, unwrapping or unchecked splitting), and a panic from a
//! dependency would still become a Python exception, not an abort.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::time::Instant;

use inoise::simd::batch::{self, BatchFloat};
use inoise::simd::{Backend, grid};
use inoise::{Fade, Fbm, Float, Footprint, Grid, GridError, LengthError, Perlin};
use numpy::{
    Element, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyReadwriteArrayDyn, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyMemoryError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

/// Elements a thread gets at least when a call is split over threads: starting a thread costs
/// about as much as a few thousand points.
const MIN_PART: usize = 16_384;

/// A field: a Perlin noise or an fBm of one.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Perlin(Perlin),
    Fbm(Fbm),
}

/// Why a computation stopped; turned into a Python exception once the GIL is held again.
#[derive(Debug)]
enum Failure {
    Length(LengthError),
    Grid(GridError),
    /// A flat input's length is not a whole number of its elements.
    Shape {
        argument: &'static str,
        expected: usize,
        found: usize,
    },
    /// The last axis of an input is not a dimension the function has.
    Dim {
        argument: &'static str,
        found: usize,
        allowed: &'static str,
    },
    /// A footprint's `max_probes` (at this index) is not in 1..=64.
    Probes {
        index: usize,
        value: i64,
    },
    /// The function has no form of this dimension on this field.
    Unsupported(&'static str),
    Memory(usize),
    /// A panic caught, or a split that cannot happen.
    Internal,
}

impl From<LengthError> for Failure {
    fn from(e: LengthError) -> Self {
        Self::Length(e)
    }
}

impl From<GridError> for Failure {
    fn from(e: GridError) -> Self {
        Self::Grid(e)
    }
}

impl From<Failure> for PyErr {
    fn from(f: Failure) -> Self {
        match f {
            Failure::Length(e) => PyValueError::new_err(format!(
                "`{}` has {} elements, expected {} (one per input element)",
                e.argument, e.found, e.expected
            )),
            Failure::Grid(e) => PyValueError::new_err(e.to_string()),
            Failure::Shape { argument, expected, found } => {
                PyValueError::new_err(format!("`{argument}` has {found} values, expected {expected}"))
            }
            Failure::Dim { argument, found, allowed } => PyValueError::new_err(format!(
                "`{argument}` has {found} coordinates per element, expected {allowed}"
            )),
            Failure::Probes { index, value } => PyValueError::new_err(format!(
                "a footprint takes 1 to {} probes, not {value} (max_probes at flat index {index})",
                Footprint::<f64, 2>::MAX_PROBES
            )),
            Failure::Unsupported(what) => PyValueError::new_err(what),
            Failure::Memory(n) => PyMemoryError::new_err(format!("could not allocate {n} footprints")),
            Failure::Internal => PyRuntimeError::new_err(
                "inoise: internal error (a panic in the Rust code was caught); please report it with the inputs",
            ),
        }
    }
}

/// Runs `f`, a panic becoming [`Failure::Internal`]: outputs may then be partly written, and the
/// caller raises instead of returning them.
fn guarded<R>(f: impl FnOnce() -> Result<R, Failure>) -> Result<R, Failure> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(Err(Failure::Internal))
}

/// A field, opaque to Python: the public `inoise.Perlin` and `inoise.Fbm` hold one.
#[pyclass(frozen, module = "inoise._inoise")]
#[derive(Clone, Copy)]
struct Field {
    kind: Kind,
}

fn perlin_of(kind: &Kind) -> Perlin {
    match kind {
        Kind::Perlin(p) => *p,
        Kind::Fbm(f) => f.noise(),
    }
}

#[pymethods]
impl Field {
    /// `Perlin::improved()`.
    #[staticmethod]
    fn improved() -> Self {
        Self { kind: Kind::Perlin(Perlin::improved()) }
    }

    /// `Perlin::classic()`.
    #[staticmethod]
    fn classic() -> Self {
        Self { kind: Kind::Perlin(Perlin::classic()) }
    }

    /// `Perlin::seeded(seed)`.
    #[staticmethod]
    fn seeded(seed: u64) -> Self {
        Self { kind: Kind::Perlin(Perlin::seeded(seed)) }
    }

    /// `Perlin::from_permutation(table)`.
    #[staticmethod]
    fn from_permutation(table: &[u8]) -> PyResult<Self> {
        Perlin::from_permutation(table)
            .map(|p| Self { kind: Kind::Perlin(p) })
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// A field from its parts (for pickling): permutation, fade, periods.
    #[staticmethod]
    fn from_parts(table: &[u8], cubic: bool, period: [u16; 4]) -> PyResult<Self> {
        let p = Perlin::from_permutation(table).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let fade = if cubic { Fade::Cubic } else { Fade::Quintic };
        let p = p.with_fade(fade).with_period(period).map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(Self { kind: Kind::Perlin(p) })
    }

    /// `Perlin::with_period` with 1 to 4 periods (the rest keep 256).
    fn with_period(&self, period: Vec<u16>) -> PyResult<Self> {
        let Kind::Perlin(p) = self.kind else {
            return Err(PyTypeError::new_err("with_period is a Perlin method"));
        };
        let made = match period.as_slice() {
            &[a] => p.with_period([a]),
            &[a, b] => p.with_period([a, b]),
            &[a, b, c] => p.with_period([a, b, c]),
            &[a, b, c, d] => p.with_period([a, b, c, d]),
            other => {
                return Err(PyValueError::new_err(format!(
                    "with_period takes 1 to 4 periods (one per axis), got {}",
                    other.len()
                )));
            }
        };
        made.map(|p| Self { kind: Kind::Perlin(p) }).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// `Fbm::new(noise, octaves, lacunarity, gain)`.
    #[staticmethod]
    fn fbm(noise: &Field, octaves: u32, lacunarity: f64, gain: f64) -> PyResult<Self> {
        let Kind::Perlin(p) = noise.kind else {
            return Err(PyTypeError::new_err("an fBm is made of a Perlin field"));
        };
        Fbm::new(p, octaves, lacunarity, gain)
            .map(|f| Self { kind: Kind::Fbm(f) })
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The permutation table (of the fBm's field for an fBm).
    #[getter]
    fn permutation<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        PyBytes::new(py, perlin_of(&self.kind).permutation())
    }

    /// Whether the fade is the cubic one (`classic`).
    #[getter]
    fn cubic(&self) -> bool {
        perlin_of(&self.kind).fade() == Fade::Cubic
    }

    /// The periods of the four axes.
    #[getter]
    fn period(&self) -> (u16, u16, u16, u16) {
        let [a, b, c, d] = perlin_of(&self.kind).period();
        (a, b, c, d)
    }

    /// The fBm's octaves, lacunarity and gain (`None` for a Perlin field).
    #[getter]
    fn fbm_parameters(&self) -> Option<(u32, f64, f64)> {
        match self.kind {
            Kind::Fbm(f) => Some((f.octave_count(), f.lacunarity(), f.gain())),
            Kind::Perlin(_) => None,
        }
    }

    /// `Fbm::tiles()` (a Perlin field: whether some axis has a period below 256).
    #[getter]
    fn tiles(&self) -> bool {
        match self.kind {
            Kind::Fbm(f) => f.tiles(),
            Kind::Perlin(p) => p.period().iter().any(|&q| q < 256),
        }
    }

    /// The bound on `|value|` in dimension `dim` (1 to 4).
    fn bound(&self, dim: usize) -> PyResult<f64> {
        let plain = [inoise::BOUND_1D, inoise::BOUND_2D, inoise::BOUND_3D, inoise::BOUND_4D];
        match (self.kind, dim) {
            (Kind::Perlin(_), 1..=4) => Ok(plain.get(dim - 1).copied().unwrap_or(f64::NAN)),
            (Kind::Fbm(f), 1) => Ok(f.bound::<1>()),
            (Kind::Fbm(f), 2) => Ok(f.bound::<2>()),
            (Kind::Fbm(f), 3) => Ok(f.bound::<3>()),
            (Kind::Fbm(f), 4) => Ok(f.bound::<4>()),
            _ => Err(PyValueError::new_err(format!("the dimension must be 1 to 4, got {dim}"))),
        }
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Field>().is_ok_and(|o| o.get().kind == self.kind)
    }
}

/// The SIMD backend the batches and grids run on in this process.
#[pyfunction]
fn backend() -> String {
    Backend::active().to_string()
}

/// `f32` or `f64`, as numpy and the batches know them.
trait Real: BatchFloat + Element + Copy {}
impl Real for f32 {}
impl Real for f64 {}

/// `obj` as a read-only array of `T`, C-contiguous.
fn readonly<'py, T: Real>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<PyReadonlyArrayDyn<'py, T>> {
    let arr = obj.cast::<PyArrayDyn<T>>().map_err(|_| {
        PyTypeError::new_err(format!("`{name}` must be a numpy array of {}", std::any::type_name::<T>()))
    })?;
    if !arr.is_c_contiguous() {
        return Err(PyValueError::new_err(format!("`{name}` must be C-contiguous")));
    }
    arr.try_readonly().map_err(|e| PyValueError::new_err(format!("`{name}`: {e}")))
}

/// `obj` as a writeable array of `T`, C-contiguous.
fn readwrite<'py, T: Real>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<PyReadwriteArrayDyn<'py, T>> {
    let arr = obj.cast::<PyArrayDyn<T>>().map_err(|_| {
        PyTypeError::new_err(format!("`{name}` must be a numpy array of {}", std::any::type_name::<T>()))
    })?;
    if !arr.is_c_contiguous() {
        return Err(PyValueError::new_err(format!("`{name}` must be C-contiguous")));
    }
    arr.try_readwrite().map_err(|e| PyValueError::new_err(format!("`{name}`: {e}")))
}

fn slice<'a, T: Real>(a: &'a PyReadonlyArrayDyn<'_, T>, name: &str) -> PyResult<&'a [T]> {
    a.as_slice().map_err(|e| PyValueError::new_err(format!("`{name}`: {e}")))
}

fn slice_mut<'a, T: Real>(a: &'a mut PyReadwriteArrayDyn<'_, T>, name: &str) -> PyResult<&'a mut [T]> {
    a.as_slice_mut().map_err(|e| PyValueError::new_err(format!("`{name}`: {e}")))
}

/// The output arrays of a call: the values and, if given, the gradients, kept borrowed.
struct Outputs<'py, T: Real> {
    values: PyReadwriteArrayDyn<'py, T>,
    grads: Option<PyReadwriteArrayDyn<'py, T>>,
}

impl<'py, T: Real> Outputs<'py, T> {
    fn of(values: &Bound<'py, PyAny>, grads: Option<&Bound<'py, PyAny>>) -> PyResult<Self> {
        let values = readwrite::<T>(values, "values")?;
        Ok(Self { values, grads: grads.map(|g| readwrite::<T>(g, "grads")).transpose()? })
    }

    /// The values and the gradients (empty without them) as slices.
    fn slices(&mut self) -> PyResult<(&mut [T], &mut [T])> {
        let v = slice_mut(&mut self.values, "values")?;
        let g: &mut [T] = match &mut self.grads {
            Some(g) => slice_mut(g, "grads")?,
            None => &mut [],
        };
        Ok((v, g))
    }
}

/// The last axis of an input array: its coordinates per element.
fn last_axis<T: Real>(a: &PyReadonlyArrayDyn<'_, T>) -> usize {
    a.shape().last().copied().unwrap_or(0)
}

/// Whether the output arrays hold `f64` (else `f32`; anything else is a `TypeError`).
fn is_f64(values: &Bound<'_, PyAny>) -> PyResult<bool> {
    if values.cast::<PyArrayDyn<f64>>().is_ok() {
        Ok(true)
    } else if values.cast::<PyArrayDyn<f32>>().is_ok() {
        Ok(false)
    } else {
        Err(PyTypeError::new_err("`values` must be a numpy array of float32 or float64"))
    }
}

/// `flat` as elements of `D` values.
fn chunks<'a, T, const D: usize>(flat: &'a [T], argument: &'static str) -> Result<&'a [[T; D]], Failure> {
    let (whole, rest) = flat.as_chunks::<D>();
    if rest.is_empty() {
        Ok(whole)
    } else {
        Err(Failure::Shape { argument, expected: whole.len() * D + D, found: flat.len() })
    }
}

fn chunks_mut<'a, T, const D: usize>(
    flat: &'a mut [T],
    argument: &'static str,
) -> Result<&'a mut [[T; D]], Failure> {
    let len = flat.len();
    let (whole, rest) = flat.as_chunks_mut::<D>();
    if rest.is_empty() {
        Ok(whole)
    } else {
        Err(Failure::Shape { argument, expected: whole.len() * D + D, found: len })
    }
}

/// Runs `work` on every part: the first parts on threads of their own, the last on this one
/// (and any part whose thread could not be started, after the others). The first error is
/// returned.
fn run_parts<P: Send>(
    parts: Vec<P>,
    work: &(dyn Fn(P) -> Result<(), Failure> + Sync),
) -> Result<(), Failure> {
    if parts.len() <= 1 {
        return parts.into_iter().try_for_each(work);
    }
    let slots: Vec<Mutex<Option<P>>> = parts.into_iter().map(|p| Mutex::new(Some(p))).collect();
    let take = |slot: &Mutex<Option<P>>| match slot.lock() {
        Ok(mut p) => p.take(),
        Err(poisoned) => poisoned.into_inner().take(),
    };
    let Some((last, rest)) = slots.split_last() else { return Ok(()) };
    std::thread::scope(|s| {
        let handles: Vec<_> = rest
            .iter()
            .filter_map(|slot| {
                std::thread::Builder::new().spawn_scoped(s, move || take(slot).map_or(Ok(()), work)).ok()
            })
            .collect();
        let mut result = take(last).map_or(Ok(()), work);
        for h in handles {
            let r = h.join().unwrap_or(Err(Failure::Internal));
            result = result.and(r);
        }
        for slot in rest {
            if let Some(p) = take(slot) {
                result = result.and(work(p));
            }
        }
        result
    })
}

/// How many parts `n` elements are split into on `threads` threads.
fn part_count(n: usize, threads: usize) -> usize {
    threads.min(n / MIN_PART).max(1)
}

/// The elements of one part of a batch: inputs `a` (points, footprints or `lo`), `b` (`hi`,
/// or `a` again where there is no second input), values `v` and gradients `g` (empty without
/// them).
type Part<'a, A, B, V, G> = (&'a [A], &'a [B], &'a mut [V], &'a mut [G]);

/// A batch function over one part: `(inputs, second inputs, values, gradients)`.
type PartFn<'f, A, B, V, G> = dyn Fn(&[A], &[B], &mut [V], &mut [G]) -> Result<(), Failure> + Sync + 'f;

/// `f` over `a`, `b`, `v`, `g` (each of `n` elements, `g` possibly empty), split into
/// contiguous parts run on up to `threads` threads. Element-wise batches give the same bits
/// however they are split.
fn split<A: Sync, B: Sync, V: Send, G: Send>(
    threads: usize,
    a: &[A],
    b: &[B],
    v: &mut [V],
    g: &mut [G],
    f: &PartFn<'_, A, B, V, G>,
) -> Result<(), Failure> {
    let n = a.len();
    LengthError::check("hi", n, b.len())?;
    LengthError::check("values", n, v.len())?;
    if !g.is_empty() {
        LengthError::check("grads", n, g.len())?;
    }
    let k = part_count(n, threads);
    if k == 1 {
        return f(a, b, v, g);
    }
    let size = n.div_ceil(k);
    let mut parts: Vec<Part<'_, A, B, V, G>> = Vec::with_capacity(k);
    let (mut a, mut b, mut v, mut g) = (a, b, v, g);
    while !a.is_empty() {
        let m = size.min(a.len());
        let (a0, a1) = a.split_at_checked(m).ok_or(Failure::Internal)?;
        let (b0, b1) = b.split_at_checked(m).ok_or(Failure::Internal)?;
        let (v0, v1) = std::mem::take(&mut v).split_at_mut_checked(m).ok_or(Failure::Internal)?;
        let all = std::mem::take(&mut g);
        let (g0, g1) = if all.is_empty() {
            all.split_at_mut(0)
        } else {
            all.split_at_mut_checked(m).ok_or(Failure::Internal)?
        };
        parts.push((a0, b0, v0, g0));
        (a, b, v, g) = (a1, b1, v1, g1);
    }
    run_parts(parts, &|(a, b, v, g)| f(a, b, v, g))
}

/// `batch::$f(field, …)` in 1D takes plain values, elsewhere arrays.
macro_rules! flat {
    (1, $x:expr) => {
        $x.as_flattened()
    };
    ($d:literal, $x:expr) => {
        $x
    };
}
macro_rules! flat_mut {
    (1, $x:expr) => {
        $x.as_flattened_mut()
    };
    ($d:literal, $x:expr) => {
        $x
    };
}

/// The point functions (`noise*`, `fbm*`, with or without gradients) over `inp`.
fn run_points<T: Real>(
    kind: Kind,
    deriv: bool,
    dim: usize,
    inp: &[T],
    v: &mut [T],
    g: &mut [T],
    threads: usize,
) -> Result<(), Failure> {
    macro_rules! go {
        ($d:tt, $n:ident, $nd:ident, $f:ident, $fd:ident) => {{
            let i = chunks::<T, $d>(inp, "points")?;
            let gs = chunks_mut::<T, $d>(g, "grads")?;
            match (kind, deriv) {
                (Kind::Perlin(p), false) => {
                    split(threads, i, i, v, &mut [] as &mut [[T; $d]], &|i, _, o, _| {
                        Ok(batch::$n(&p, flat!($d, i), o)?)
                    })
                }
                (Kind::Perlin(p), true) => split(threads, i, i, v, gs, &|i, _, o, g| {
                    Ok(batch::$nd(&p, flat!($d, i), o, flat_mut!($d, g))?)
                }),
                (Kind::Fbm(f), false) => split(threads, i, i, v, &mut [] as &mut [[T; $d]], &|i, _, o, _| {
                    Ok(batch::$f(&f, flat!($d, i), o)?)
                }),
                (Kind::Fbm(f), true) => split(threads, i, i, v, gs, &|i, _, o, g| {
                    Ok(batch::$fd(&f, flat!($d, i), o, flat_mut!($d, g))?)
                }),
            }
        }};
    }
    match dim {
        1 => go!(1, noise1, noise1_deriv, fbm1, fbm1_deriv),
        2 => go!(2, noise2, noise2_deriv, fbm2, fbm2_deriv),
        3 => go!(3, noise3, noise3_deriv, fbm3, fbm3_deriv),
        4 => go!(4, noise4, noise4_deriv, fbm4, fbm4_deriv),
        found => Err(Failure::Dim { argument: "points", found, allowed: "1 to 4" }),
    }
}

/// The box functions (`inoise*`, `ifbm*`, with or without gradients) over `[lo, hi]`.
#[allow(clippy::too_many_arguments)]
fn run_boxes<T: Real>(
    kind: Kind,
    deriv: bool,
    dim: usize,
    lo: &[T],
    hi: &[T],
    v: &mut [T],
    g: &mut [T],
    threads: usize,
) -> Result<(), Failure> {
    macro_rules! go {
        ($d:tt, $n:ident, $nd:ident, $f:ident, $fd:ident) => {{
            let l = chunks::<T, $d>(lo, "lo")?;
            let h = chunks::<T, $d>(hi, "hi")?;
            let gs = chunks_mut::<T, $d>(g, "grads")?;
            match (kind, deriv) {
                (Kind::Perlin(p), false) => {
                    split(threads, l, h, v, &mut [] as &mut [[T; $d]], &|l, h, o, _| {
                        Ok(batch::$n(&p, flat!($d, l), flat!($d, h), o)?)
                    })
                }
                (Kind::Perlin(p), true) => split(threads, l, h, v, gs, &|l, h, o, g| {
                    Ok(batch::$nd(&p, flat!($d, l), flat!($d, h), o, flat_mut!($d, g))?)
                }),
                (Kind::Fbm(f), false) => split(threads, l, h, v, &mut [] as &mut [[T; $d]], &|l, h, o, _| {
                    Ok(batch::$f(&f, flat!($d, l), flat!($d, h), o)?)
                }),
                (Kind::Fbm(f), true) => split(threads, l, h, v, gs, &|l, h, o, g| {
                    Ok(batch::$fd(&f, flat!($d, l), flat!($d, h), o, flat_mut!($d, g))?)
                }),
            }
        }};
    }
    match dim {
        1 => go!(1, inoise1, inoise1_deriv, ifbm1, ifbm1_deriv),
        2 => go!(2, inoise2, inoise2_deriv, ifbm2, ifbm2_deriv),
        3 => go!(3, inoise3, inoise3_deriv, ifbm3, ifbm3_deriv),
        4 => go!(4, inoise4, inoise4_deriv, ifbm4, ifbm4_deriv),
        found => Err(Failure::Dim { argument: "lo", found, allowed: "1 to 4" }),
    }
}

/// `noise*` or `fbm*` of every point of `input` (C-contiguous, shape `(..., D)`) into `values`
/// (shape `(...)`) and, if given, the gradients into `grads` (the shape of `input`).
#[pyfunction]
#[pyo3(signature = (field, input, values, grads, threads))]
fn points(
    py: Python<'_>,
    field: &Field,
    input: &Bound<'_, PyAny>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    if is_f64(values)? {
        points_t::<f64>(py, field.kind, input, values, grads, threads)
    } else {
        points_t::<f32>(py, field.kind, input, values, grads, threads)
    }
}

fn points_t<T: Real>(
    py: Python<'_>,
    kind: Kind,
    input: &Bound<'_, PyAny>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    let input = readonly::<T>(input, "points")?;
    let dim = last_axis(&input);
    let inp = slice(&input, "points")?;
    let deriv = grads.is_some();
    let mut outputs = Outputs::<T>::of(values, grads)?;
    let (v, g) = outputs.slices()?;
    if deriv {
        LengthError::check("grads", inp.len(), g.len()).map_err(Failure::from)?;
    }
    py.detach(move || guarded(|| run_points(kind, deriv, dim, inp, v, g, threads)))?;
    Ok(())
}

/// `inoise*` or `ifbm*` of every box `[lo, hi]` (both C-contiguous of one shape `(..., D)`) into
/// `values` and, if given, `grads`.
#[pyfunction]
#[pyo3(signature = (field, lo, hi, values, grads, threads))]
fn boxes(
    py: Python<'_>,
    field: &Field,
    lo: &Bound<'_, PyAny>,
    hi: &Bound<'_, PyAny>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    if is_f64(values)? {
        boxes_t::<f64>(py, field.kind, lo, hi, values, grads, threads)
    } else {
        boxes_t::<f32>(py, field.kind, lo, hi, values, grads, threads)
    }
}

fn boxes_t<T: Real>(
    py: Python<'_>,
    kind: Kind,
    lo: &Bound<'_, PyAny>,
    hi: &Bound<'_, PyAny>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    let lo = readonly::<T>(lo, "lo")?;
    let hi = readonly::<T>(hi, "hi")?;
    let dim = last_axis(&lo);
    if lo.shape() != hi.shape() {
        return Err(PyValueError::new_err(format!(
            "`lo` and `hi` must have one shape, found {:?} and {:?}",
            lo.shape(),
            hi.shape()
        )));
    }
    let (l, h) = (slice(&lo, "lo")?, slice(&hi, "hi")?);
    let deriv = grads.is_some();
    let mut outputs = Outputs::<T>::of(values, grads)?;
    let (v, g) = outputs.slices()?;
    if deriv {
        LengthError::check("grads", l.len(), g.len()).map_err(Failure::from)?;
    }
    py.detach(move || guarded(|| run_boxes(kind, deriv, dim, l, h, v, g, threads)))?;
    Ok(())
}

/// The corners of footprints: given, or from derivatives.
enum Shapes<'a, T> {
    Corners(&'a [T]),
    Derivatives(&'a [T], &'a [T], &'a [T]),
}

/// The footprints of `shapes`, `probes[i]` probes each, every one checked before any is used.
fn build_footprints<T: Real, const D: usize>(
    shapes: &Shapes<'_, T>,
    probes: &[i64],
) -> Result<Vec<Footprint<T, D>>, Failure> {
    let n = probes.len();
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| Failure::Memory(n))?;
    let with = |fp: Footprint<T, D>, index: usize, value: i64| {
        usize::try_from(value)
            .ok()
            .and_then(|p| fp.with_max_probes(p).ok())
            .ok_or(Failure::Probes { index, value })
    };
    match shapes {
        Shapes::Corners(flat) => {
            let points = chunks::<T, D>(flat, "corners")?;
            let quads = chunks::<[T; D], 4>(points, "corners")?;
            LengthError::check("max_probes", quads.len(), n)?;
            for (index, (q, &p)) in quads.iter().zip(probes).enumerate() {
                out.push(with(Footprint::from_corners(*q), index, p)?);
            }
        }
        Shapes::Derivatives(c, dx, dy) => {
            let (c, dx, dy) =
                (chunks::<T, D>(c, "center")?, chunks::<T, D>(dx, "dpdx")?, chunks::<T, D>(dy, "dpdy")?);
            LengthError::check("max_probes", c.len(), n)?;
            LengthError::check("dpdx", c.len(), dx.len())?;
            LengthError::check("dpdy", c.len(), dy.len())?;
            for (index, (((c, dx), dy), &p)) in c.iter().zip(dx).zip(dy).zip(probes).enumerate() {
                out.push(with(Footprint::from_derivatives(*c, *dx, *dy), index, p)?);
            }
        }
    }
    Ok(out)
}

/// The footprint means (`inoise2_footprint`, `ifbm3_footprint`, …) of `shapes`.
#[allow(clippy::too_many_arguments)]
fn run_footprints<T: Real>(
    kind: Kind,
    deriv: bool,
    dim: usize,
    shapes: &Shapes<'_, T>,
    probes: &[i64],
    v: &mut [T],
    g: &mut [T],
    threads: usize,
) -> Result<(), Failure> {
    match (dim, deriv) {
        (2, false) => {
            let fps = build_footprints::<T, 2>(shapes, probes)?;
            split(threads, &fps, &fps, v, &mut [] as &mut [[T; 2]], &|fp, _, o, _| match kind {
                Kind::Perlin(p) => Ok(batch::inoise2_footprint(&p, fp, o)?),
                Kind::Fbm(f) => Ok(batch::ifbm2_footprint(&f, fp, o)?),
            })
        }
        (2, true) => {
            let fps = build_footprints::<T, 2>(shapes, probes)?;
            let gs = chunks_mut::<T, 2>(g, "grads")?;
            LengthError::check("grads", fps.len(), gs.len())?;
            split(threads, &fps, &fps, v, gs, &|fp, _, o, g| match kind {
                Kind::Perlin(p) => Ok(batch::inoise2_footprint_deriv(&p, fp, o, g)?),
                Kind::Fbm(f) => Ok(batch::ifbm2_footprint_deriv(&f, fp, o, g)?),
            })
        }
        (3, false) => {
            let fps = build_footprints::<T, 3>(shapes, probes)?;
            split(threads, &fps, &fps, v, &mut [] as &mut [[T; 2]], &|fp, _, o, _| match kind {
                Kind::Perlin(p) => Ok(batch::inoise3_footprint(&p, fp, o)?),
                Kind::Fbm(f) => Ok(batch::ifbm3_footprint(&f, fp, o)?),
            })
        }
        (3, true) => Err(Failure::Unsupported(
            "footprint gradients are 2D only (the Rust API has no 3D footprint gradient): corners of shape (..., 4, 2)",
        )),
        (found, _) => Err(Failure::Dim { argument: "corners", found, allowed: "2 or 3" }),
    }
}

/// Footprint means: from `corners` (shape `(..., 4, D)`) or from `center`, `dpdx`, `dpdy`
/// (each `(..., D)`), with `max_probes` (int64, shape `(...)`), into `values` and `grads`.
#[pyfunction]
#[pyo3(signature = (field, dim, corners, center, dpdx, dpdy, max_probes, values, grads, threads))]
#[allow(clippy::too_many_arguments)]
fn footprints(
    py: Python<'_>,
    field: &Field,
    dim: usize,
    corners: Option<&Bound<'_, PyAny>>,
    center: Option<&Bound<'_, PyAny>>,
    dpdx: Option<&Bound<'_, PyAny>>,
    dpdy: Option<&Bound<'_, PyAny>>,
    max_probes: &Bound<'_, PyAny>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    let inputs = (corners, center, dpdx, dpdy);
    if is_f64(values)? {
        footprints_t::<f64>(py, field.kind, dim, inputs, max_probes, values, grads, threads)
    } else {
        footprints_t::<f32>(py, field.kind, dim, inputs, max_probes, values, grads, threads)
    }
}

type FootprintInputs<'a, 'py> = (
    Option<&'a Bound<'py, PyAny>>,
    Option<&'a Bound<'py, PyAny>>,
    Option<&'a Bound<'py, PyAny>>,
    Option<&'a Bound<'py, PyAny>>,
);

#[allow(clippy::too_many_arguments)]
fn footprints_t<T: Real>(
    py: Python<'_>,
    kind: Kind,
    dim: usize,
    inputs: FootprintInputs<'_, '_>,
    max_probes: &Bound<'_, PyAny>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    // The input arrays, kept borrowed while their slices are in use.
    let (corners, derivatives);
    let shapes = match inputs {
        (Some(c), None, None, None) => {
            corners = readonly::<T>(c, "corners")?;
            Shapes::Corners(slice(&corners, "corners")?)
        }
        (None, Some(c), Some(dx), Some(dy)) => {
            derivatives =
                [readonly::<T>(c, "center")?, readonly::<T>(dx, "dpdx")?, readonly::<T>(dy, "dpdy")?];
            let [c, dx, dy] = &derivatives;
            Shapes::Derivatives(slice(c, "center")?, slice(dx, "dpdx")?, slice(dy, "dpdy")?)
        }
        _ => return Err(PyTypeError::new_err("footprints take corners, or center, dpdx and dpdy")),
    };
    let probes_arr = max_probes
        .cast::<PyArrayDyn<i64>>()
        .map_err(|_| PyTypeError::new_err("`max_probes` must be a numpy array of int64"))?
        .try_readonly()
        .map_err(|e| PyValueError::new_err(format!("`max_probes`: {e}")))?;
    let probes = probes_arr.as_slice().map_err(|e| PyValueError::new_err(format!("`max_probes`: {e}")))?;
    let deriv = grads.is_some();
    let mut outputs = Outputs::<T>::of(values, grads)?;
    let (v, g) = outputs.slices()?;
    py.detach(move || guarded(|| run_footprints(kind, deriv, dim, &shapes, probes, v, g, threads)))?;
    Ok(())
}

/// The corners of `Footprint::from_derivatives(center, dpdx, dpdy)` (all `float64`, shape
/// `(..., D)`, `D` 2 or 3) into `out` (shape `(..., 4, D)`).
#[pyfunction]
fn footprint_corners(
    py: Python<'_>,
    center: &Bound<'_, PyAny>,
    dpdx: &Bound<'_, PyAny>,
    dpdy: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let (c, dx, dy) =
        (readonly::<f64>(center, "center")?, readonly::<f64>(dpdx, "dpdx")?, readonly::<f64>(dpdy, "dpdy")?);
    let dim = last_axis(&c);
    let (c, dx, dy) = (slice(&c, "center")?, slice(&dx, "dpdx")?, slice(&dy, "dpdy")?);
    let mut out = readwrite::<f64>(out, "out")?;
    let o = slice_mut(&mut out, "out")?;
    fn fill<const D: usize>(c: &[f64], dx: &[f64], dy: &[f64], o: &mut [f64]) -> Result<(), Failure> {
        let (c, dx, dy) =
            (chunks::<f64, D>(c, "center")?, chunks::<f64, D>(dx, "dpdx")?, chunks::<f64, D>(dy, "dpdy")?);
        let o = chunks_mut::<[f64; D], 4>(chunks_mut::<f64, D>(o, "out")?, "out")?;
        LengthError::check("dpdx", c.len(), dx.len())?;
        LengthError::check("dpdy", c.len(), dy.len())?;
        LengthError::check("out", c.len(), o.len())?;
        for (((o, c), dx), dy) in o.iter_mut().zip(c).zip(dx).zip(dy) {
            *o = Footprint::<f64, D>::from_derivatives(*c, *dx, *dy).corners();
        }
        Ok(())
    }
    py.detach(move || {
        guarded(|| match dim {
            2 => fill::<2>(c, dx, dy, o),
            3 => fill::<3>(c, dx, dy, o),
            found => Err(Failure::Dim { argument: "center", found, allowed: "2 or 3" }),
        })
    })?;
    Ok(())
}

/// `grid` cut along its last axis into up to `parts` windows ([`Grid::window`], whose values
/// are the grid's bit for bit); `None` where it is not worth cutting.
fn grid_parts<T: Float, const D: usize>(grid: &Grid<T, D>, parts: usize) -> Option<Vec<Grid<T, D>>> {
    let size = grid.size();
    let last = D.checked_sub(1)?;
    let n = *size.get(last)?;
    let k = parts.min(n).min(grid.len() / MIN_PART);
    if k <= 1 {
        return None;
    }
    // `n * i / k` without overflow: below `n`, so it fits a `usize` again.
    let share = |i: usize| usize::try_from(n as u128 * i as u128 / k as u128).unwrap_or(n);
    let mut out = Vec::with_capacity(k);
    for i in 0..k {
        let (start, end) = (share(i), share(i + 1));
        let (mut from, mut sub_size) = ([0; D], size);
        *from.get_mut(last)? = start;
        *sub_size.get_mut(last)? = end - start;
        out.push(grid.window(from, sub_size).ok()?);
    }
    Some(out)
}

/// Which grid function: points or texels.
#[derive(Clone, Copy)]
struct GridOp {
    texels: bool,
    deriv: bool,
}

/// The grid functions of one dimension, `$name(kind, op, grid, values, grads)`.
macro_rules! grid_calls {
    ($($name:ident, $d:literal: $n:ident $nd:ident $i:ident $id:ident $f:ident $fd:ident $if_:ident $ifd:ident);* $(;)?) => {
        $(
            fn $name<T: Real>(
                kind: Kind,
                op: GridOp,
                g: &Grid<T, $d>,
                v: &mut [T],
                gr: &mut [[T; $d]],
            ) -> Result<(), Failure> {
                match (kind, op.texels, op.deriv) {
                    (Kind::Perlin(p), false, false) => Ok(grid::$n(&p, g, v)?),
                    (Kind::Perlin(p), false, true) => Ok(grid::$nd(&p, g, v, gr)?),
                    (Kind::Perlin(p), true, false) => Ok(grid::$i(&p, g, v)?),
                    (Kind::Perlin(p), true, true) => Ok(grid::$id(&p, g, v, gr)?),
                    (Kind::Fbm(f), false, false) => Ok(grid::$f(&f, g, v)?),
                    (Kind::Fbm(f), false, true) => Ok(grid::$fd(&f, g, v, gr)?),
                    (Kind::Fbm(f), true, false) => Ok(grid::$if_(&f, g, v)?),
                    (Kind::Fbm(f), true, true) => Ok(grid::$ifd(&f, g, v, gr)?),
                }
            }
        )*
    };
}

grid_calls!(
    grid_call2, 2: noise2 noise2_deriv inoise2 inoise2_deriv fbm2 fbm2_deriv ifbm2 ifbm2_deriv;
    grid_call3, 3: noise3 noise3_deriv inoise3 inoise3_deriv fbm3 fbm3_deriv ifbm3 ifbm3_deriv;
);

/// A grid function of dimension `D`: [`grid_call2`] or [`grid_call3`].
type GridCall<T, const D: usize> =
    fn(Kind, GridOp, &Grid<T, D>, &mut [T], &mut [[T; D]]) -> Result<(), Failure>;

/// The grid `op` of `kind` over `grid`, split over threads where [`grid_parts`] can.
fn run_grid<T: Real, const D: usize>(
    call: GridCall<T, D>,
    kind: Kind,
    op: GridOp,
    grid: Grid<T, D>,
    v: &mut [T],
    g: &mut [T],
    threads: usize,
) -> Result<(), Failure> {
    let gs: &mut [[T; D]] = chunks_mut::<T, D>(g, "grads")?;
    // The grid functions' own check and error, before the output is cut into parts.
    for found in [v.len()].into_iter().chain(op.deriv.then_some(gs.len())) {
        if found != grid.len() {
            return Err(GridError::OutputLength { expected: grid.len(), found }.into());
        }
    }
    let Some(parts) = grid_parts(&grid, threads) else {
        return call(kind, op, &grid, v, gs);
    };
    let mut jobs = Vec::with_capacity(parts.len());
    let (mut v, mut gs) = (v, gs);
    for sub in parts {
        let len = sub.len();
        let (v0, v1) = std::mem::take(&mut v).split_at_mut_checked(len).ok_or(Failure::Internal)?;
        let gs_all = std::mem::take(&mut gs);
        let (g0, g1) = if op.deriv {
            gs_all.split_at_mut_checked(len).ok_or(Failure::Internal)?
        } else {
            gs_all.split_at_mut(0)
        };
        jobs.push((sub, v0, g0));
        (v, gs) = (v1, g1);
    }
    run_parts(jobs, &|(sub, v, g)| call(kind, op, &sub, v, g))
}

/// A grid of points or texels: `origin`, `step` and `size` per axis, x first (2 or 3 axes), into
/// `values` (and `grads`), whose dtype is the grid's.
#[pyfunction]
#[pyo3(signature = (field, texels, origin, step, start, size, values, grads, threads))]
#[allow(clippy::too_many_arguments)]
fn grid_fill(
    py: Python<'_>,
    field: &Field,
    texels: bool,
    origin: Vec<f64>,
    step: Vec<f64>,
    start: Vec<usize>,
    size: Vec<usize>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    let op = GridOp { texels, deriv: grads.is_some() };
    let axes = GridAxes { origin: &origin, step: &step, start: &start, size: &size };
    if is_f64(values)? {
        grid_t::<f64>(py, field.kind, op, &axes, values, grads, threads)
    } else {
        grid_t::<f32>(py, field.kind, op, &axes, values, grads, threads)
    }
}

/// A grid as Python gives it: per axis, x first, the origin, step, first index (of a window of
/// a larger grid) and number of points.
struct GridAxes<'a> {
    origin: &'a [f64],
    step: &'a [f64],
    start: &'a [usize],
    size: &'a [usize],
}

impl GridAxes<'_> {
    /// The grid, a window of the grid from `origin` by `step`.
    fn grid<T: Real, const D: usize>(&self) -> Result<Grid<T, D>, Failure> {
        let (origin, step) = (axes::<T, D>(self.origin, "origin")?, axes::<T, D>(self.step, "step")?);
        let (start, size) = (axes_usize::<D>(self.start)?, axes_usize::<D>(self.size)?);
        Ok(Grid::new(origin, step, size)?.window(start, size)?)
    }
}

/// `D` values of `v`, each rounded to `T` (once, as numpy's `astype` rounds).
fn axes<T: Float, const D: usize>(v: &[f64], argument: &'static str) -> Result<[T; D], Failure> {
    let a: &[f64; D] = v.try_into().map_err(|_| Failure::Shape { argument, expected: D, found: v.len() })?;
    Ok(a.map(T::from_f64))
}

fn grid_t<T: Real>(
    py: Python<'_>,
    kind: Kind,
    op: GridOp,
    axes: &GridAxes<'_>,
    values: &Bound<'_, PyAny>,
    grads: Option<&Bound<'_, PyAny>>,
    threads: usize,
) -> PyResult<()> {
    let mut outputs = Outputs::<T>::of(values, grads)?;
    let (v, g) = outputs.slices()?;
    py.detach(move || {
        guarded(|| match axes.size.len() {
            2 => run_grid::<T, 2>(grid_call2, kind, op, axes.grid()?, v, g, threads),
            3 => run_grid::<T, 3>(grid_call3, kind, op, axes.grid()?, v, g, threads),
            found => Err(Failure::Dim { argument: "shape", found, allowed: "2 or 3" }),
        })
    })?;
    Ok(())
}

fn axes_usize<const D: usize>(v: &[usize]) -> Result<[usize; D], Failure> {
    v.try_into().map_err(|_| Failure::Shape { argument: "size", expected: D, found: v.len() })
}

/// For `python/bench.py`: the seconds each of `reps` Rust batch calls takes on `a` (points, or
/// `lo`) and `b` (`hi` for boxes), into an output allocated once, as a Rust program calling
/// `inoise::simd::batch` would: the other side of the Python calls' timing, in one process.
#[pyfunction]
#[pyo3(signature = (field, a, b, reps))]
fn time_batch(
    py: Python<'_>,
    field: &Field,
    a: &Bound<'_, PyAny>,
    b: Option<&Bound<'_, PyAny>>,
    reps: usize,
) -> PyResult<Vec<f64>> {
    fn go<T: Real>(
        py: Python<'_>,
        kind: Kind,
        a: &Bound<'_, PyAny>,
        b: Option<&Bound<'_, PyAny>>,
        reps: usize,
    ) -> PyResult<Vec<f64>> {
        let a = readonly::<T>(a, "a")?;
        let dim = last_axis(&a);
        let b = b.map(|b| readonly::<T>(b, "b")).transpose()?;
        let fa = slice(&a, "a")?;
        let fb = match &b {
            Some(b) => Some(slice(b, "b")?),
            None => None,
        };
        let n = fa.len().checked_div(dim).unwrap_or(0);
        let times = py.detach(move || {
            guarded(|| {
                let mut out = vec![T::default(); n];
                let call = |out: &mut [T]| match fb {
                    Some(fb) => run_boxes(kind, false, dim, fa, fb, out, &mut [], 1),
                    None => run_points(kind, false, dim, fa, out, &mut [], 1),
                };
                // Once untimed, so that the output's pages are mapped, as in a benchmark loop.
                call(&mut out)?;
                let mut times = Vec::with_capacity(reps);
                for _ in 0..reps {
                    let t = Instant::now();
                    call(&mut out)?;
                    times.push(t.elapsed().as_secs_f64());
                }
                Ok(times)
            })
        })?;
        Ok(times)
    }
    if a.cast::<PyArrayDyn<f64>>().is_ok() {
        go::<f64>(py, field.kind, a, b, reps)
    } else {
        go::<f32>(py, field.kind, a, b, reps)
    }
}

/// For `python/bench.py`: the seconds each of `reps` Rust grid calls takes (`float32` if
/// `single`), into an output allocated once.
#[pyfunction]
#[pyo3(signature = (field, texels, origin, step, size, single, reps))]
#[allow(clippy::too_many_arguments)]
fn time_grid(
    py: Python<'_>,
    field: &Field,
    texels: bool,
    origin: Vec<f64>,
    step: Vec<f64>,
    size: Vec<usize>,
    single: bool,
    reps: usize,
) -> PyResult<Vec<f64>> {
    fn go<T: Real>(
        kind: Kind,
        texels: bool,
        origin: &[f64],
        step: &[f64],
        size: &[usize],
        reps: usize,
    ) -> Result<Vec<f64>, Failure> {
        let op = GridOp { texels, deriv: false };
        let (origin, step, size) =
            (axes::<T, 2>(origin, "origin")?, axes::<T, 2>(step, "step")?, axes_usize::<2>(size)?);
        let grid = Grid::new(origin, step, size)?;
        let mut out = vec![T::default(); grid.len()];
        grid_call2(kind, op, &grid, &mut out, &mut [])?;
        let mut times = Vec::with_capacity(reps);
        for _ in 0..reps {
            let t = Instant::now();
            grid_call2(kind, op, &grid, &mut out, &mut [])?;
            times.push(t.elapsed().as_secs_f64());
        }
        Ok(times)
    }
    let kind = field.kind;
    let times = py.detach(move || {
        guarded(|| {
            if single {
                go::<f32>(kind, texels, &origin, &step, &size, reps)
            } else {
                go::<f64>(kind, texels, &origin, &step, &size, reps)
            }
        })
    })?;
    Ok(times)
}

#[pymodule]
fn _inoise(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Field>()?;
    m.add_function(wrap_pyfunction!(backend, m)?)?;
    m.add_function(wrap_pyfunction!(points, m)?)?;
    m.add_function(wrap_pyfunction!(boxes, m)?)?;
    m.add_function(wrap_pyfunction!(footprints, m)?)?;
    m.add_function(wrap_pyfunction!(footprint_corners, m)?)?;
    m.add_function(wrap_pyfunction!(grid_fill, m)?)?;
    m.add_function(wrap_pyfunction!(time_batch, m)?)?;
    m.add_function(wrap_pyfunction!(time_grid, m)?)?;
    m.add("BOUNDS", (inoise::BOUND_1D, inoise::BOUND_2D, inoise::BOUND_3D, inoise::BOUND_4D))?;
    m.add("MAX_OCTAVES", Fbm::MAX_OCTAVES)?;
    m.add("MAX_PROBES", Footprint::<f64, 2>::MAX_PROBES)?;
    m.add("DEFAULT_MAX_PROBES", Footprint::<f64, 2>::DEFAULT_MAX_PROBES)?;
    Ok(())
}
