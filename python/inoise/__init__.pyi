"""inoise: Perlin noise and its exact box-filtered mean, on numpy arrays (see __init__.py)."""

from typing import Any, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
BOUNDS: Tuple[float, float, float, float]
MAX_OCTAVES: int
MAX_PROBES: int
DEFAULT_MAX_PROBES: int

_Array = npt.ArrayLike
_Float = Union[np.float32, np.float64]
# A result: an array of the batch shape, or a numpy scalar for a single point or box.
_Out = Union[npt.NDArray[np.floating[Any]], _Float]
_Deriv = Tuple[_Out, npt.NDArray[np.floating[Any]]]
_Probes = Union[int, npt.ArrayLike]
_DType = npt.DTypeLike
_Grid = npt.NDArray[np.floating[Any]]
_GridDeriv = Tuple[_Grid, _Grid]
# out=: a C-contiguous array of the result's shape and dtype, written into and returned.
_OutArg = Optional[npt.NDArray[np.floating[Any]]]
_Start = Optional[Union[int, Sequence[int]]]

def backend() -> str:
    """The SIMD backend in use: "avx512vbmi", "avx2", "neon", "simd128" or "scalar" (INOISE_SIMD
    overrides it when set before the first call); every backend gives the same bits."""

def footprint_corners(center: _Array, dpdx: _Array, dpdy: _Array) -> npt.NDArray[np.float64]:
    """The float64 corners (..., 4, D) of the parallelograms center +- dpdx/2 +- dpdy/2, D = 2 or 3,
    in the order (-, -), (+, -), (+, +), (-, +): the Rust Footprint::from_derivatives corners."""

class Perlin:
    """A Perlin noise field: improved() (Perlin's ImprovedNoise; Perlin() is the same), classic(),
    seeded(seed), from_permutation(table), each optionally with_period(periods). Immutable,
    hashable, picklable; |noise| <= BOUNDS[D - 1]."""

    def __init__(self) -> None: ...
    @classmethod
    def improved(cls) -> Perlin:
        """Perlin's reference permutation, quintic fade: noise([3.14, 42, 7]) == 0.13691995878400012."""
    @classmethod
    def classic(cls) -> Perlin:
        """Perlin's reference permutation with the 1985 cubic fade."""
    @classmethod
    def seeded(cls, seed: int) -> Perlin:
        """The reference table shuffled by seed (0..2**64-1; a specified shuffle), quintic fade."""
    @classmethod
    def from_permutation(cls, table: _Array) -> Perlin:
        """A field on a table holding each of 0..255 exactly once (ValueError otherwise)."""
    def with_period(self, periods: Union[int, Sequence[int]]) -> Perlin:
        """The field repeating every periods[e] cells on axis e: 1 to 4 periods in 1..256 (the rest keep 256)."""
    @property
    def permutation(self) -> npt.NDArray[np.uint8]:
        """The 256-entry permutation (a copy)."""
    @property
    def fade(self) -> str:
        """"quintic" or "cubic"."""
    @property
    def period(self) -> Tuple[int, int, int, int]:
        """The period of each axis (256 unless set)."""
    def noise(self, points: _Array, *, threads: int = 1, out: _OutArg = None) -> _Out:
        """The noise at points (..., D), D in 1-4 (coordinates last); returns (...). float32 in, float32 out;
        float64 or integers, float64. NaN or infinite coordinates give NaN."""
    def noise_deriv(self, points: _Array, *, threads: int = 1) -> _Deriv:
        """(values, gradients (..., D)) at points (..., D); the values are noise()'s bits."""
    def inoise(self, lo: _Array, hi: _Array, *, threads: int = 1, out: _OutArg = None) -> _Out:
        """The exact mean of the noise over each box [lo, hi]; lo and hi broadcast to (..., D). A reversed
        axis gives the swapped box's mean, a zero-width one the point value along it."""
    def inoise_deriv(self, lo: _Array, hi: _Array, *, threads: int = 1) -> _Deriv:
        """(means, gradients (..., D)) over the boxes [lo, hi]; the means are inoise()'s bits."""
    @overload
    def inoise_footprint(
        self, corners: _Array, /, *, max_probes: _Probes = 16, threads: int = 1, out: _OutArg = None
    ) -> _Out:
        """The mean over pixel footprints from their corners (..., 4, D), D = 2 or 3, in the order
        (x0, y0), (x1, y0), (x1, y1), (x0, y1); at most max_probes (1-64) box means each."""
    @overload
    def inoise_footprint(
        self,
        center: _Array,
        dpdx: _Array,
        dpdy: _Array,
        /,
        *,
        max_probes: _Probes = 16,
        threads: int = 1,
        out: _OutArg = None,
    ) -> _Out:
        """The mean over the parallelograms center +- dpdx/2 +- dpdy/2 (each (..., D), broadcast)."""
    @overload
    def inoise_footprint_deriv(
        self, corners: _Array, /, *, max_probes: _Probes = 16, threads: int = 1
    ) -> _Deriv:
        """(means, gradients (..., 2)) over 2D footprints from their corners (..., 4, 2)."""
    @overload
    def inoise_footprint_deriv(
        self, center: _Array, dpdx: _Array, dpdy: _Array, /, *, max_probes: _Probes = 16, threads: int = 1
    ) -> _Deriv:
        """(means, gradients (..., 2)) over 2D parallelogram footprints."""
    def noise_grid(
        self,
        origin: _Array,
        step: _Array,
        shape: Sequence[int],
        *,
        dtype: _DType = ...,
        threads: int = 1,
        out: _OutArg = None,
        start: _Start = None,
    ) -> _Grid:
        """The noise at every point of a grid, C-contiguous of shape `shape` (numpy order: (ny, nx) or
        (nz, ny, nx)). origin and step are per axis in x, y[, z] order (a number: every axis). Grid point
        index is origin + step * index, computed in dtype (float32 or float64): result[j, i] is at
        x = origin[0] + step[0] * i, y = origin[1] + step[1] * j. The points are the texels' corners; to
        sample at texel centres, shift the origin by step / 2. The bits of noise() at each point."""
    def noise_grid_deriv(
        self, origin: _Array, step: _Array, shape: Sequence[int], *, dtype: _DType = ..., threads: int = 1, start: _Start = None
    ) -> _GridDeriv:
        """(values, gradients of shape + (D,)) at every point of a grid (as noise_grid)."""
    def inoise_grid(
        self,
        origin: _Array,
        step: _Array,
        shape: Sequence[int],
        *,
        dtype: _DType = ...,
        threads: int = 1,
        out: _OutArg = None,
        start: _Start = None,
    ) -> _Grid:
        """The exact mean over every texel of a grid (shape in numpy order; origin, step per axis x, y[, z]).
        Grid point index is origin + step * index: those are the texels' corners, texel [j, i] the box from
        point (i, j) to point (i + 1, j + 1). (To point-sample at texel centres instead, shift the origin
        by step / 2.) Within 1e-13 of inoise() per texel in float64."""
    def inoise_grid_deriv(
        self, origin: _Array, step: _Array, shape: Sequence[int], *, dtype: _DType = ..., threads: int = 1, start: _Start = None
    ) -> _GridDeriv:
        """(means, gradients of shape + (D,)) over every texel of a grid (as inoise_grid)."""
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

class Fbm:
    """fBm over a Perlin field: sum of gain**i * noise(lacunarity**i * p + i * shift) over 1 to 64
    octaves; its box means (ifbm, ifbm_grid, footprints) are exact, so fine octaves fade by themselves."""

    def __init__(self, perlin: Perlin, octaves: int, lacunarity: float = 2.0, gain: float = 0.5) -> None: ...
    @property
    def perlin(self) -> Perlin: ...
    @property
    def octaves(self) -> int: ...
    @property
    def lacunarity(self) -> float: ...
    @property
    def gain(self) -> float: ...
    @property
    def tiles(self) -> bool:
        """Whether the sum tiles with the field's periods (a whole-number lacunarity)."""
    def bound(self, dim: int) -> float:
        """A bound on |fbm| and every box mean in dimension dim (1-4)."""
    def fbm(self, points: _Array, *, threads: int = 1, out: _OutArg = None) -> _Out:
        """The fBm at points (..., D), D in 1-4; returns (...)."""
    def fbm_deriv(self, points: _Array, *, threads: int = 1) -> _Deriv:
        """(values, gradients (..., D)) of the fBm at points."""
    def ifbm(self, lo: _Array, hi: _Array, *, threads: int = 1, out: _OutArg = None) -> _Out:
        """Filtered fBm: the exact mean over each box [lo, hi] (broadcast to (..., D))."""
    def ifbm_deriv(self, lo: _Array, hi: _Array, *, threads: int = 1) -> _Deriv:
        """(means, gradients (..., D)) of the filtered fBm over the boxes."""
    @overload
    def ifbm_footprint(
        self, corners: _Array, /, *, max_probes: _Probes = 16, threads: int = 1, out: _OutArg = None
    ) -> _Out:
        """Filtered fBm over footprints from their corners (..., 4, D), D = 2 or 3."""
    @overload
    def ifbm_footprint(
        self,
        center: _Array,
        dpdx: _Array,
        dpdy: _Array,
        /,
        *,
        max_probes: _Probes = 16,
        threads: int = 1,
        out: _OutArg = None,
    ) -> _Out:
        """Filtered fBm over the parallelograms center +- dpdx/2 +- dpdy/2."""
    @overload
    def ifbm_footprint_deriv(
        self, corners: _Array, /, *, max_probes: _Probes = 16, threads: int = 1
    ) -> _Deriv:
        """(means, gradients (..., 2)) of the filtered fBm over 2D footprints from corners."""
    @overload
    def ifbm_footprint_deriv(
        self, center: _Array, dpdx: _Array, dpdy: _Array, /, *, max_probes: _Probes = 16, threads: int = 1
    ) -> _Deriv:
        """(means, gradients (..., 2)) of the filtered fBm over 2D parallelograms."""
    def fbm_grid(
        self,
        origin: _Array,
        step: _Array,
        shape: Sequence[int],
        *,
        dtype: _DType = ...,
        threads: int = 1,
        out: _OutArg = None,
        start: _Start = None,
    ) -> _Grid:
        """The fBm at every point of a grid (as Perlin.noise_grid: grid point index is origin + step * index,
        the texels' corners; shift by step / 2 for texel centres). fbm()'s bits at each point."""
    def fbm_grid_deriv(
        self, origin: _Array, step: _Array, shape: Sequence[int], *, dtype: _DType = ..., threads: int = 1, start: _Start = None
    ) -> _GridDeriv:
        """(values, gradients of shape + (D,)) of the fBm at every point of a grid."""
    def ifbm_grid(
        self,
        origin: _Array,
        step: _Array,
        shape: Sequence[int],
        *,
        dtype: _DType = ...,
        threads: int = 1,
        out: _OutArg = None,
        start: _Start = None,
    ) -> _Grid:
        """Filtered fBm over every texel of a grid: a heightmap of exact texel means (as
        Perlin.inoise_grid: the points origin + step * index are the texels' corners)."""
    def ifbm_grid_deriv(
        self, origin: _Array, step: _Array, shape: Sequence[int], *, dtype: _DType = ..., threads: int = 1, start: _Start = None
    ) -> _GridDeriv:
        """(means, gradients of shape + (D,)) of the filtered fBm over every texel of a grid."""
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...
