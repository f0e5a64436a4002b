# The compiled module: called by inoise/__init__.py with checked, C-contiguous arrays.
from typing import Optional, final

import numpy as np

BOUNDS: tuple[float, float, float, float]
MAX_OCTAVES: int
MAX_PROBES: int
DEFAULT_MAX_PROBES: int

@final
class Field:
    @staticmethod
    def improved() -> Field: ...
    @staticmethod
    def classic() -> Field: ...
    @staticmethod
    def seeded(seed: int) -> Field: ...
    @staticmethod
    def from_permutation(table: bytes) -> Field: ...
    @staticmethod
    def from_parts(table: bytes, cubic: bool, period: list[int]) -> Field: ...
    @staticmethod
    def fbm(noise: Field, octaves: int, lacunarity: float, gain: float) -> Field: ...
    def with_period(self, period: list[int]) -> Field: ...
    @property
    def permutation(self) -> bytes: ...
    @property
    def cubic(self) -> bool: ...
    @property
    def period(self) -> tuple[int, int, int, int]: ...
    @property
    def fbm_parameters(self) -> Optional[tuple[int, float, float]]: ...
    @property
    def tiles(self) -> bool: ...
    def bound(self, dim: int) -> float: ...

def backend() -> str: ...
def points(field: Field, input: np.ndarray, values: np.ndarray, grads: Optional[np.ndarray], threads: int) -> None: ...
def boxes(
    field: Field, lo: np.ndarray, hi: np.ndarray, values: np.ndarray, grads: Optional[np.ndarray], threads: int
) -> None: ...
def footprints(
    field: Field,
    dim: int,
    corners: Optional[np.ndarray],
    center: Optional[np.ndarray],
    dpdx: Optional[np.ndarray],
    dpdy: Optional[np.ndarray],
    max_probes: np.ndarray,
    values: np.ndarray,
    grads: Optional[np.ndarray],
    threads: int,
) -> None: ...
def footprint_corners(center: np.ndarray, dpdx: np.ndarray, dpdy: np.ndarray, out: np.ndarray) -> None: ...
def grid_fill(
    field: Field,
    texels: bool,
    origin: list[float],
    step: list[float],
    start: list[int],
    size: list[int],
    values: np.ndarray,
    grads: Optional[np.ndarray],
    threads: int,
) -> None: ...
def time_batch(field: Field, a: np.ndarray, b: Optional[np.ndarray], reps: int) -> list[float]: ...
def time_grid(
    field: Field, texels: bool, origin: list[float], step: list[float], size: list[int], single: bool, reps: int
) -> list[float]: ...
