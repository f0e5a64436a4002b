"""inoise: Perlin noise and its exact box-filtered mean, on numpy arrays.

The mean of Perlin noise over a box (a pixel's or texel's footprint) computed exactly from the
lattice gradients, so detail finer than the box averages away by itself: no supersampling, no
aliasing. Point samples, box means, fBm and filtered fBm in 1D to 4D, their gradients, pixel
footprints, and whole grids of points or texels in one call, in float32 or float64, with the
bits of the Rust library (``inoise`` on crates.io) on every SIMD backend.

>>> import numpy as np, inoise
>>> n = inoise.Perlin.improved()
>>> float(n.noise([3.14, 42.0, 7.0]))              # Ken Perlin's ImprovedNoise
0.13691995878400012
>>> m = n.inoise([[10.0, 20.0]], [[10.75, 20.5]])  # the exact mean over a 0.75 x 0.5 box
>>> fbm = inoise.Fbm(n, 8, 2.0, 0.5)
>>> heights = fbm.ifbm_grid((0.0, 0.0), 1 / 64, (256, 256), dtype=np.float32)  # texel means
>>> heights.shape, heights.dtype
((256, 256), dtype('float32'))

Conventions, for every function:

* Points have shape ``(..., D)``, ``D`` in 1-4 (coordinates last: ``x, y, z, w``); a call
  returns shape ``(...)``, and the ``_deriv`` forms also the gradients, shape ``(..., D)``.
* ``lo`` and ``hi`` of boxes broadcast against each other as numpy arrays do. A reversed axis
  (``lo > hi``) gives the swapped box's mean, a zero-width one the point value along it.
* float32 in gives float32 out (the Rust float32 path: computed in float64, rounded once),
  float64 gives float64, integers are converted to float64, and a float32 array with a
  float64 or integer one gives float64. Any other dtype is a ``TypeError``. Arrays of any
  strides work (copied when not C-contiguous).
* NaN or infinite coordinates give NaN; no input crashes or raises but for the wrong shapes,
  dtypes and parameters, which raise ``ValueError`` or ``TypeError`` naming the expected and
  found values, before anything is computed.
* Computation releases the GIL. ``threads=n`` splits a large call over ``n`` threads
  (``0``: one per core) with the single-thread bits.
* The value forms take ``out=``, a C-contiguous array of the result's shape and dtype to
  write into (and return) instead of a new one, as numpy's functions do.
"""

from __future__ import annotations

import operator
import os

import numpy as np

from . import _inoise

__version__ = "0.1.0"

__all__ = [
    "BOUNDS",
    "DEFAULT_MAX_PROBES",
    "MAX_OCTAVES",
    "MAX_PROBES",
    "Fbm",
    "Perlin",
    "backend",
    "footprint_corners",
]

#: ``|noise| <= BOUNDS[D - 1]`` for every point and box of a ``D``-dimensional field.
BOUNDS: tuple = _inoise.BOUNDS
#: The most octaves an :class:`Fbm` takes.
MAX_OCTAVES: int = _inoise.MAX_OCTAVES
#: The most probes (box means) a footprint's mean may take.
MAX_PROBES: int = _inoise.MAX_PROBES
#: The probes a footprint's mean takes unless ``max_probes`` says otherwise.
DEFAULT_MAX_PROBES: int = _inoise.DEFAULT_MAX_PROBES


def backend() -> str:
    """The SIMD backend the calls run on in this process.

    One of ``"avx512vbmi"``, ``"avx2"``, ``"neon"``, ``"simd128"``, ``"scalar"``: chosen once
    per process from the CPU, or by the environment variable ``INOISE_SIMD`` set before the
    first call. Every backend gives the same bits.
    """
    return _inoise.backend()


# ---- argument checks and conversions -------------------------------------------------------


def _array(x, name: str) -> np.ndarray:
    """``x`` as an array of a dtype inoise takes (float32, float64 or an integer)."""
    a = np.asarray(x)
    kind = a.dtype.kind
    if (kind == "f" and a.dtype.itemsize in (4, 8)) or kind in "iu":
        return a
    raise TypeError(
        f"{name} has dtype {a.dtype}; inoise takes float32, float64 or integer arrays "
        "(integers are converted to float64)"
    )


def _common_dtype(*arrays: np.ndarray) -> np.dtype:
    """float32 if every array is float32, else float64."""
    if all(a.dtype.kind == "f" and a.dtype.itemsize == 4 for a in arrays):
        return np.dtype(np.float32)
    return np.dtype(np.float64)


def _check_dim(shape: tuple, name: str, allowed: tuple) -> int:
    d = shape[-1] if shape else None
    if d not in allowed:
        expect = ", ".join(str(a) for a in allowed[:-1]) + f" or {allowed[-1]}"
        raise ValueError(
            f"{name} must have shape (..., D) with D = {expect} (one coordinate per axis, last); "
            f"found shape {shape}"
        )
    return d


def _threads(threads) -> int:
    try:
        t = operator.index(threads)
    except TypeError:
        raise TypeError(f"threads must be an int, found {type(threads).__name__}") from None
    if t < 0:
        raise ValueError(f"threads must be 0 (one per core) or a positive count; found {t}")
    if t == 0:
        try:
            t = len(os.sched_getaffinity(0))
        except AttributeError:
            t = os.cpu_count() or 1
    # More threads than this only split the work finer than it pays.
    return min(t, 1024)


def _output(out, shape: tuple, dt: np.dtype) -> np.ndarray:
    """A new array for the result, or ``out`` checked to be one."""
    if out is None:
        return np.empty(shape, dt)
    if not isinstance(out, np.ndarray):
        raise TypeError(f"out must be a numpy array; found {type(out).__name__}")
    if out.dtype != dt:
        raise TypeError(f"out has dtype {out.dtype}; this call gives {dt}")
    if out.shape != tuple(shape):
        raise ValueError(f"out has shape {out.shape}; this call gives shape {tuple(shape)}")
    if not out.flags.c_contiguous:
        raise ValueError("out must be C-contiguous")
    if not out.flags.writeable:
        raise ValueError("out is read-only")
    return out


def _result(values: np.ndarray):
    """A 0-d result as a numpy scalar, as numpy's own functions return it."""
    return values[()] if values.ndim == 0 else values


def _broadcast(arrays: list, names: list) -> list:
    shapes = [a.shape for a in arrays]
    if all(s == shapes[0] for s in shapes):
        return arrays
    try:
        return list(np.broadcast_arrays(*arrays))
    except ValueError:
        found = ", ".join(f"{n} has shape {s}" for n, s in zip(names, shapes))
        raise ValueError(f"{' and '.join(names)} must broadcast to one shape; {found}") from None


def _points_call(field, points, deriv: bool, threads, out=None) -> object:
    p = _array(points, "points")
    dt = _common_dtype(p)
    _check_dim(p.shape, "points", (1, 2, 3, 4))
    t = _threads(threads)
    p = np.ascontiguousarray(p, dtype=dt)
    values = _output(out, p.shape[:-1], dt)
    grads = np.empty(p.shape, dt) if deriv else None
    _inoise.points(field, p, values, grads, t)
    if out is not None:
        return out
    return (_result(values), grads) if deriv else _result(values)


def _boxes_call(field, lo, hi, deriv: bool, threads, out=None) -> object:
    lo, hi = _array(lo, "lo"), _array(hi, "hi")
    dt = _common_dtype(lo, hi)
    lo, hi = _broadcast([lo, hi], ["lo", "hi"])
    _check_dim(lo.shape, "lo and hi (broadcast)", (1, 2, 3, 4))
    t = _threads(threads)
    lo = np.ascontiguousarray(lo, dtype=dt)
    hi = np.ascontiguousarray(hi, dtype=dt)
    values = _output(out, lo.shape[:-1], dt)
    grads = np.empty(lo.shape, dt) if deriv else None
    _inoise.boxes(field, lo, hi, values, grads, t)
    if out is not None:
        return out
    return (_result(values), grads) if deriv else _result(values)


def _probes(max_probes, shape: tuple) -> np.ndarray:
    mp = np.asarray(max_probes)
    if mp.dtype.kind not in "iu":
        raise TypeError(f"max_probes must be an int or an integer array; found dtype {mp.dtype}")
    if mp.size and (mp.min() < 1 or mp.max() > MAX_PROBES):
        bad = mp.min() if mp.min() < 1 else mp.max()
        raise ValueError(f"a footprint takes 1 to {MAX_PROBES} probes, not {bad} (max_probes)")
    try:
        mp = np.broadcast_to(mp, shape)
    except ValueError:
        raise ValueError(
            f"max_probes must broadcast to the footprints' shape {shape}; found shape {mp.shape}"
        ) from None
    return np.ascontiguousarray(mp, dtype=np.int64)


def _footprint_call(field, args: tuple, deriv: bool, max_probes, threads, name: str, out=None) -> object:
    if len(args) == 1:
        c = _array(args[0], "corners")
        dt = _common_dtype(c)
        if c.ndim < 2 or c.shape[-2] != 4 or c.shape[-1] not in (2, 3):
            raise ValueError(
                "corners must have shape (..., 4, 2) or (..., 4, 3) (four corners of D = 2 or 3 "
                f"coordinates); found shape {c.shape}"
            )
        d = c.shape[-1]
        batch = c.shape[:-2]
        inputs = [np.ascontiguousarray(c, dtype=dt), None, None, None]
    elif len(args) == 3:
        arrays = [_array(a, n) for a, n in zip(args, ("center", "dpdx", "dpdy"))]
        dt = _common_dtype(*arrays)
        arrays = _broadcast(arrays, ["center", "dpdx", "dpdy"])
        d = _check_dim(arrays[0].shape, "center, dpdx and dpdy (broadcast)", (2, 3))
        batch = arrays[0].shape[:-1]
        inputs = [None] + [np.ascontiguousarray(a, dtype=dt) for a in arrays]
    else:
        raise TypeError(
            f"{name} takes corners (..., 4, D), or center, dpdx and dpdy (..., D): "
            f"1 or 3 arrays, got {len(args)}"
        )
    if deriv and d != 2:
        raise ValueError(
            f"{name} is 2D only (D = 2): the Rust API has no 3D footprint gradient; found D = {d}"
        )
    mp = _probes(max_probes, batch)
    t = _threads(threads)
    values = _output(out, batch, dt)
    grads = np.empty(batch + (d,), dt) if deriv else None
    _inoise.footprints(field, d, *inputs, mp, values, grads, t)
    if out is not None:
        return out
    return (_result(values), grads) if deriv else _result(values)


def _grid_dtype(dtype) -> np.dtype:
    try:
        dt = np.dtype(dtype)
    except TypeError:
        raise TypeError(f"dtype must be float32 or float64; found {dtype!r}") from None
    if dt not in (np.dtype(np.float32), np.dtype(np.float64)):
        raise TypeError(f"dtype must be float32 or float64; found {dt}")
    return dt


def _per_axis(x, d: int, name: str) -> list:
    a = _array(x, name)
    if a.ndim == 0:
        a = np.repeat(a, d)
    if a.shape != (d,):
        axes = ", ".join("xyz"[:d])
        raise ValueError(
            f"{name} must be a number or {d} numbers ({axes}) for a grid of shape of length {d}; "
            f"found shape {a.shape}"
        )
    return [float(v) for v in a.astype(np.float64)]


def _grid_shape(shape) -> tuple:
    try:
        s = tuple(operator.index(v) for v in shape)
    except TypeError:
        raise TypeError(f"shape must be a tuple of ints; found {shape!r}") from None
    if len(s) not in (2, 3):
        raise ValueError(
            f"grids are 2D or 3D: shape must be (ny, nx) or (nz, ny, nx); found {s} ({len(s)} axes)"
        )
    if any(v < 0 for v in s):
        raise ValueError(f"shape must not be negative; found {s}")
    return s


def _grid_start(start, d: int) -> list:
    if start is None:
        return [0] * d
    try:
        s = [operator.index(v) for v in np.atleast_1d(np.asarray(start))]
    except TypeError:
        raise TypeError(f"start must be {d} ints (x, y[, z]); found {start!r}") from None
    if len(s) == 1:
        s = s * d
    if len(s) != d or any(v < 0 for v in s):
        raise ValueError(f"start must be {d} indices (x, y[, z]), none negative; found {start!r}")
    return s


def _grid_call(field, texels: bool, deriv: bool, origin, step, shape, dtype, threads, out=None, start=None) -> object:
    s = _grid_shape(shape)
    d = len(s)
    dt = _grid_dtype(dtype)
    o = _per_axis(origin, d, "origin")
    st = _per_axis(step, d, "step")
    first = _grid_start(start, d)
    t = _threads(threads)
    values = _output(out, s, dt)
    grads = np.empty(s + (d,), dt) if deriv else None
    _inoise.grid_fill(field, texels, o, st, first, list(reversed(s)), values, grads, t)
    return (values, grads) if deriv else values


_GRID_DOC = """

        ``origin`` and ``step`` are per axis in the coordinates' order (``x, y[, z]``; a number
        is the same on every axis); ``shape`` is the array's shape, numpy's order: ``(ny, nx)``
        or ``(nz, ny, nx)``, as an image is (height, width). Grid point ``index`` is
        ``origin + step * index``: ``result[j, i]`` is at ``x = origin[0] + step[0] * i``,
        ``y = origin[1] + step[1] * j``, each computed in ``dtype`` (one multiplication and one
        addition, each rounded). Those points are the texels' **corners**: texel ``[j, i]`` is
        the box from point ``(i, j)`` to point ``(i + 1, j + 1)``. To point-sample at texel
        **centres**, shift the origin by ``step / 2``.

        ``dtype`` is float32 or float64 (``origin`` and ``step`` are rounded to it once).
        ``start`` (``x, y[, z]``, default 0) makes this grid the part of the larger grid from
        ``origin`` by ``step`` whose first point is that grid's point ``start``: its points
        are ``origin + step * (start + index)``, the larger grid's bits whatever the step, so
        the parts of a grid (tiles, chunks, as :func:`inoise.dask.grid` cuts them) assemble
        into one call's array. Returns a new C-contiguous array of ``shape``{grads}.
        ``threads=n`` (0: one per core) cuts the grid along its slowest axis into such parts,
        with the same bits.
        Raises ``ValueError`` for a zero or non-finite step or a shape not of 2 or 3 axes."""


class Perlin:
    """A Perlin noise field: point samples and exact box means of one field.

    Make one with :meth:`improved` (Ken Perlin's reference table, quintic fade; ``Perlin()``
    is the same), :meth:`classic` (the 1985 cubic fade), :meth:`seeded` or
    :meth:`from_permutation`, optionally made periodic with :meth:`with_period`. The field has
    period 256 on every axis otherwise, and ``|noise| <= BOUNDS[D - 1]`` (1, 1.5, 2, 3 for
    1D-4D). Immutable, hashable, picklable.
    """

    __slots__ = ("_field", "_label")

    def __init__(self) -> None:
        self._field = _inoise.Field.improved()
        self._label = "Perlin.improved()"

    @classmethod
    def _of(cls, field, label: str) -> Perlin:
        p = cls.__new__(cls)
        p._field = field
        p._label = label
        return p

    @classmethod
    def improved(cls) -> Perlin:
        """Perlin's reference permutation with the quintic fade: its 3D noise is Ken Perlin's
        ``ImprovedNoise`` (2002), ``noise([3.14, 42, 7]) == 0.13691995878400012``."""
        return cls._of(_inoise.Field.improved(), "Perlin.improved()")

    @classmethod
    def classic(cls) -> Perlin:
        """Perlin's reference permutation with the cubic fade of the original (1985) noise."""
        return cls._of(_inoise.Field.classic(), "Perlin.classic()")

    @classmethod
    def seeded(cls, seed: int) -> Perlin:
        """The reference table shuffled by ``seed`` (an int in 0..2**64-1), quintic fade.

        The shuffle is specified (SplitMix64 and Fisher-Yates, as the Rust docs give it) and
        the same on every platform and in every binding."""
        s = operator.index(seed)
        if not 0 <= s < 2**64:
            raise ValueError(f"seed must be in 0..=2**64-1; found {s}")
        return cls._of(_inoise.Field.seeded(s), f"Perlin.seeded({s})")

    @classmethod
    def from_permutation(cls, table) -> Perlin:
        """A field on your own permutation: ``table`` holds each of 0..255 exactly once
        (any integer array-like of 256 entries), quintic fade. ``ValueError`` otherwise."""
        t = np.asarray(table)
        if t.dtype.kind not in "iu":
            raise TypeError(f"a permutation table holds integers; found dtype {t.dtype}")
        if t.ndim != 1:
            raise ValueError(f"a permutation table is one-dimensional; found shape {t.shape}")
        if t.size and (t.min() < 0 or t.max() > 255):
            bad = int(t.min()) if t.min() < 0 else int(t.max())
            raise ValueError(f"a permutation table holds values in 0..=255; found {bad}")
        return cls._of(
            _inoise.Field.from_permutation(t.astype(np.uint8).tobytes()),
            "Perlin.from_permutation(...)",
        )

    def with_period(self, periods) -> Perlin:
        """The same field repeating every ``periods[e]`` cells on axis ``e``.

        ``periods`` is a sequence of 1 to 4 ints in 1..256, one per axis you use (``(8, 8)``
        for a 2D tile); the axes not given keep 256. ``noise(p + k * period * e_axis) ==
        noise(p)`` bit for bit, and every box mean, fBm (whole-number lacunarity) and grid
        inherits it. ``ValueError`` naming the first bad axis otherwise."""
        if isinstance(periods, (int, np.integer)):
            periods = (periods,)
        try:
            ps = [operator.index(v) for v in periods]
        except TypeError:
            raise TypeError(f"periods must be a sequence of ints; found {periods!r}") from None
        if not 1 <= len(ps) <= 4:
            raise ValueError(f"with_period takes 1 to 4 periods (one per axis); got {len(ps)}")
        for axis, v in enumerate(ps):
            if not 0 <= v < 2**16:
                raise ValueError(f"the period of axis {axis} must be in 1..=256, got {v}")
        label = f"{self._label}.with_period({tuple(ps)})"
        return Perlin._of(self._field.with_period(ps), label)

    @property
    def permutation(self) -> np.ndarray:
        """The 256-entry permutation table (a new uint8 array)."""
        return np.frombuffer(self._field.permutation, dtype=np.uint8).copy()

    @property
    def fade(self) -> str:
        """The fade curve: ``"quintic"`` (improved) or ``"cubic"`` (classic)."""
        return "cubic" if self._field.cubic else "quintic"

    @property
    def period(self) -> tuple:
        """The period of each of the four axes (256 unless set by :meth:`with_period`)."""
        return self._field.period

    def __eq__(self, other) -> bool:
        return isinstance(other, Perlin) and self._field == other._field

    def __hash__(self) -> int:
        return hash((self._field.permutation, self._field.cubic, self._field.period))

    def __repr__(self) -> str:
        return self._label

    def __reduce__(self):
        f = self._field
        return (_perlin_from_parts, (f.permutation, f.cubic, f.period, self._label))

    # ---- points and boxes

    def noise(self, points, *, threads: int = 1, out=None):
        """The noise at ``points``, shape ``(..., D)`` with ``D`` in 1-4 (``x, y, z, w`` last).

        Returns shape ``(...)`` (a numpy scalar for one point), in the points' float dtype.
        NaN or infinite coordinates give NaN."""
        return _points_call(self._field, points, False, threads, out)

    def noise_deriv(self, points, *, threads: int = 1):
        """``(values, gradients)`` at ``points`` ``(..., D)``: the values are :meth:`noise`'s
        bits, the gradients shape ``(..., D)`` (``d/dx, d/dy, ...``), exact."""
        return _points_call(self._field, points, True, threads)

    def inoise(self, lo, hi, *, threads: int = 1, out=None):
        """The exact mean of the noise over each box ``[lo, hi]``.

        ``lo`` and ``hi`` broadcast to one shape ``(..., D)``, ``D`` in 1-4; returns ``(...)``.
        A reversed axis gives the swapped box's mean, a zero-width axis the point value along
        it, a box of any finite size a bounded cost; NaN or infinite corners give NaN."""
        return _boxes_call(self._field, lo, hi, False, threads, out)

    def inoise_deriv(self, lo, hi, *, threads: int = 1):
        """``(means, gradients)`` over the boxes ``[lo, hi]``: the means are :meth:`inoise`'s
        bits, the gradients ``(..., D)`` are those of the mean with respect to moving the box."""
        return _boxes_call(self._field, lo, hi, True, threads)

    # ---- pixel footprints

    def inoise_footprint(self, *footprint, max_probes=DEFAULT_MAX_PROBES, threads: int = 1, out=None):
        """The mean of the noise over pixel footprints in texture space.

        Either ``inoise_footprint(corners)``, the points seen through each pixel's four corners
        in the order ``(x0, y0), (x1, y0), (x1, y1), (x0, y1)``, shape ``(..., 4, D)``; or
        ``inoise_footprint(center, dpdx, dpdy)``, the parallelogram ``center +- dpdx/2 +-
        dpdy/2`` (each ``(..., D)``, broadcast), ``D`` = 2 or 3. Returns ``(...)``.

        The mean is over the pixel in screen space, a weighted sum of at most ``max_probes``
        exact box means (an int or an integer array broadcasting to ``(...)``, each 1 to 64;
        default 16): an axis-aligned rectangle is one probe, its :meth:`inoise` bits."""
        return _footprint_call(self._field, footprint, False, max_probes, threads, "inoise_footprint", out)

    def inoise_footprint_deriv(self, *footprint, max_probes=DEFAULT_MAX_PROBES, threads: int = 1):
        """``(means, gradients)`` of 2D footprints (as :meth:`inoise_footprint`, ``D`` = 2):
        the gradients ``(..., 2)`` of the mean with respect to moving the footprint."""
        return _footprint_call(
            self._field, footprint, True, max_probes, threads, "inoise_footprint_deriv"
        )

    # ---- grids

    def noise_grid(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, out=None, start=None) -> np.ndarray:
        """The noise at every point of a regular grid (a heightmap or volume) in one call:
        the bits of :meth:`noise` at each point."""
        return _grid_call(self._field, False, False, origin, step, shape, dtype, threads, out, start)

    def noise_grid_deriv(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, start=None):
        """``(values, gradients)`` at every point of a grid (as :meth:`noise_grid`)."""
        return _grid_call(self._field, False, True, origin, step, shape, dtype, threads, None, start)

    def inoise_grid(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, out=None, start=None) -> np.ndarray:
        """The exact mean of the noise over every texel of a grid: a texture or heightmap of
        texel means in one call, sharing each row's sums (within 1e-13 of :meth:`inoise` of
        each texel in float64; the same value or a neighbour in float32)."""
        return _grid_call(self._field, True, False, origin, step, shape, dtype, threads, out, start)

    def inoise_grid_deriv(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, start=None):
        """``(means, gradients)`` over every texel of a grid (as :meth:`inoise_grid`)."""
        return _grid_call(self._field, True, True, origin, step, shape, dtype, threads, None, start)


def _perlin_from_parts(permutation: bytes, cubic: bool, period: tuple, label: str) -> Perlin:
    return Perlin._of(_inoise.Field.from_parts(permutation, cubic, list(period)), label)


class Fbm:
    """Fractal Brownian motion over a :class:`Perlin` field, and its exact box mean.

    ``fbm(p) = sum over i < octaves of gain**i * noise(lacunarity**i * p + i * s)``, with a
    fixed per-axis shift ``s`` (the Rust ``Fbm::OCTAVE_SHIFT``). The box means (:meth:`ifbm`,
    :meth:`ifbm_grid`, footprints) average every octave exactly over the box scaled by its
    frequency, so octaves finer than the box fade by themselves: filtered fBm.

    ``octaves`` is 1 to 64, ``lacunarity`` finite and positive, ``gain`` finite; otherwise
    ``ValueError``. ``|fbm| <= bound(D)``: normalise by it rather than by one image's range.
    """

    __slots__ = ("_field", "_perlin")

    def __init__(self, perlin: Perlin, octaves: int, lacunarity: float = 2.0, gain: float = 0.5):
        if not isinstance(perlin, Perlin):
            raise TypeError(f"Fbm takes a Perlin field; found {type(perlin).__name__}")
        try:
            o = operator.index(octaves)
        except TypeError:
            raise TypeError(f"octaves must be an int; found {type(octaves).__name__}") from None
        if not 0 <= o < 2**32:
            raise ValueError(f"fBm needs 1..={MAX_OCTAVES} octaves, got {o}")
        self._perlin = perlin
        self._field = _inoise.Field.fbm(perlin._field, o, float(lacunarity), float(gain))

    @property
    def perlin(self) -> Perlin:
        """The field the octaves sample."""
        return self._perlin

    @property
    def octaves(self) -> int:
        """The number of octaves."""
        return self._field.fbm_parameters[0]

    @property
    def lacunarity(self) -> float:
        """The frequency factor from one octave to the next."""
        return self._field.fbm_parameters[1]

    @property
    def gain(self) -> float:
        """The amplitude factor from one octave to the next."""
        return self._field.fbm_parameters[2]

    @property
    def tiles(self) -> bool:
        """Whether the sum repeats with the field's periods (a periodic field and a
        whole-number lacunarity): octave ``i`` then has period ``P * lacunarity**i``."""
        return self._field.tiles

    def bound(self, dim: int) -> float:
        """A bound on ``|fbm|`` and every box mean in dimension ``dim`` (1-4): the sum of the
        octaves' amplitudes times ``BOUNDS[dim - 1]``."""
        return self._field.bound(operator.index(dim))

    def __eq__(self, other) -> bool:
        return isinstance(other, Fbm) and self._field == other._field

    def __hash__(self) -> int:
        return hash((self._perlin, self._field.fbm_parameters))

    def __repr__(self) -> str:
        o, lac, g = self._field.fbm_parameters
        return f"Fbm({self._perlin!r}, {o}, {lac!r}, {g!r})"

    def __reduce__(self):
        o, lac, g = self._field.fbm_parameters
        return (Fbm, (self._perlin, o, lac, g))

    def fbm(self, points, *, threads: int = 1, out=None):
        """The fBm at ``points`` ``(..., D)``, ``D`` in 1-4; returns ``(...)``."""
        return _points_call(self._field, points, False, threads, out)

    def fbm_deriv(self, points, *, threads: int = 1):
        """``(values, gradients)`` of the fBm at ``points``; gradients ``(..., D)``."""
        return _points_call(self._field, points, True, threads)

    def ifbm(self, lo, hi, *, threads: int = 1, out=None):
        """Filtered fBm: the exact mean of the fBm over each box ``[lo, hi]`` (broadcast,
        ``(..., D)``); returns ``(...)``."""
        return _boxes_call(self._field, lo, hi, False, threads, out)

    def ifbm_deriv(self, lo, hi, *, threads: int = 1):
        """``(means, gradients)`` of the filtered fBm over the boxes ``[lo, hi]``."""
        return _boxes_call(self._field, lo, hi, True, threads)

    def ifbm_footprint(self, *footprint, max_probes=DEFAULT_MAX_PROBES, threads: int = 1, out=None):
        """Filtered fBm over pixel footprints: from ``corners`` ``(..., 4, D)`` or from
        ``center, dpdx, dpdy`` (as :meth:`Perlin.inoise_footprint`)."""
        return _footprint_call(self._field, footprint, False, max_probes, threads, "ifbm_footprint", out)

    def ifbm_footprint_deriv(self, *footprint, max_probes=DEFAULT_MAX_PROBES, threads: int = 1):
        """``(means, gradients)`` of the filtered fBm over 2D footprints."""
        return _footprint_call(
            self._field, footprint, True, max_probes, threads, "ifbm_footprint_deriv"
        )

    def fbm_grid(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, out=None, start=None) -> np.ndarray:
        """The fBm at every point of a regular grid: the bits of :meth:`fbm` at each point."""
        return _grid_call(self._field, False, False, origin, step, shape, dtype, threads, out, start)

    def fbm_grid_deriv(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, start=None):
        """``(values, gradients)`` of the fBm at every point of a grid."""
        return _grid_call(self._field, False, True, origin, step, shape, dtype, threads, None, start)

    def ifbm_grid(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, out=None, start=None) -> np.ndarray:
        """Filtered fBm over every texel of a grid: a heightmap of exact texel means in one
        call (within 1e-13 of :meth:`ifbm` of each texel in float64)."""
        return _grid_call(self._field, True, False, origin, step, shape, dtype, threads, out, start)

    def ifbm_grid_deriv(self, origin, step, shape, *, dtype=np.float64, threads: int = 1, start=None):
        """``(means, gradients)`` of the filtered fBm over every texel of a grid."""
        return _grid_call(self._field, True, True, origin, step, shape, dtype, threads, None, start)


for _cls in (Perlin, Fbm):
    for _name in dir(_cls):
        if _name.endswith(("_grid", "_grid_deriv")):
            _f = getattr(_cls, _name)
            _grads = (
                ", and the gradients, of ``shape + (D,)`` (``d/dx, d/dy[, d/dz]`` last)"
                if _name.endswith("_deriv")
                else ""
            )
            _f.__doc__ += _GRID_DOC.format(grads=_grads)
del _cls, _name, _f, _grads


def footprint_corners(center, dpdx, dpdy) -> np.ndarray:
    """The corners of the parallelogram footprint ``center +- dpdx/2 +- dpdy/2``.

    ``center``, ``dpdx``, ``dpdy`` broadcast to ``(..., D)``, ``D`` = 2 or 3; returns float64
    ``(..., 4, D)`` in the order ``(-, -), (+, -), (+, +), (-, +)`` (signs of dpdx, dpdy),
    computed in float64 as the Rust ``Footprint::from_derivatives`` does: the footprint the
    ``center, dpdx, dpdy`` form of :meth:`Perlin.inoise_footprint` averages over."""
    arrays = [_array(a, n) for a, n in zip((center, dpdx, dpdy), ("center", "dpdx", "dpdy"))]
    arrays = _broadcast(arrays, ["center", "dpdx", "dpdy"])
    d = _check_dim(arrays[0].shape, "center, dpdx and dpdy (broadcast)", (2, 3))
    c, dx, dy = (np.ascontiguousarray(a, dtype=np.float64) for a in arrays)
    out = np.empty(c.shape[:-1] + (4, d), np.float64)
    _inoise.footprint_corners(c, dx, dy, out)
    return out
