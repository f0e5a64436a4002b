"""The package against the Rust API, bit for bit, on the binding vector file.

Every record names a C function (`inoise_noise3_batchf`, ...), its field, dtype, inputs and
the Rust API's outputs as bits (format in tests/suite/binding_vectors.rs). Each is mapped to
the Python call that computes the same thing and its outputs compared bit for bit (NaN
matching NaN). Only the records of functions with no Python equivalent are skipped, and
counted; every public Python function must be covered by some record.
"""

from __future__ import annotations

import collections
import re

import numpy as np
import pytest

import inoise

from conftest import SUMMARY

# C functions without a Python counterpart: a footprint from corners is the corners array
# itself in Python (its record's output is its input).
NO_EQUIVALENT = {"inoise_footprint2_from_corners", "inoise_footprint3_from_corners"}

VALUE = re.compile(r"^inoise_(noise|inoise|fbm|ifbm)([1-4])(_deriv)?(?:(_batch)|(_grid))?(f)?$")
FOOTPRINT = re.compile(r"^inoise_(inoise|ifbm)([23])_footprint(_deriv)?(_batch)?$")
CONSTRUCTOR = re.compile(r"^inoise_footprint([23])_from_(corners|derivatives)$")


def token(t: str):
    """A record token: `0x` + 16 hex digits an f64's bits, + 8 an f32's, else an integer."""
    if t.startswith("0x"):
        bits = int(t, 16)
        if len(t) == 18:
            return np.array([bits], np.uint64).view(np.float64)[0]
        if len(t) == 10:
            return np.array([bits], np.uint32).view(np.float32)[0]
        raise ValueError(f"bad token {t}")
    return int(t)


_fields: dict = {}


def field(spec: str):
    """The field of a record's spec: base[/period:...][/fbm:...]."""
    if spec in _fields:
        return _fields[spec]
    parts = spec.split("/")
    base = parts[0]
    if base == "improved":
        f = inoise.Perlin.improved()
    elif base == "classic":
        f = inoise.Perlin.classic()
    elif base.startswith("seeded:"):
        f = inoise.Perlin.seeded(int(base[7:]))
    elif base.startswith("perm:"):
        f = inoise.Perlin.from_permutation(list(bytes.fromhex(base[5:])))
    else:
        raise ValueError(f"unknown field {spec}")
    for p in parts[1:]:
        name, *args = p.split(":")
        if name == "period":
            f = f.with_period([int(a) for a in args])
        elif name == "fbm":
            f = inoise.Fbm(f, int(args[0]), float(token(args[1])), float(token(args[2])))
        else:
            raise ValueError(f"unknown field part {p} in {spec}")
    _fields[spec] = f
    return f


def hexbits(v) -> str:
    a = np.asarray(v)
    width = a.dtype.itemsize
    return "0x" + format(int(a.view(f"u{width}")), f"0{2 * width}x")


def describe(values) -> str:
    return "[" + ", ".join(f"{float(v)!r} ({hexbits(v)})" for v in np.asarray(values).ravel()) + "]"


def same_bits(got, expected) -> np.ndarray:
    got = np.asarray(got)
    expected = np.asarray(expected)
    width = expected.dtype.itemsize
    equal = got.view(f"u{width}") == expected.view(f"u{width}")
    return equal | (np.isnan(got) & np.isnan(expected))


class Record:
    def __init__(self, line: str, number: int):
        tokens = line.split()
        arrow = tokens.index("->")
        self.line, self.number = line, number
        self.name, self.spec = tokens[0], tokens[1]
        self.dtype = np.dtype({"f64": np.float64, "f32": np.float32}[tokens[2]])
        self.inputs = [token(t) for t in tokens[3:arrow]]
        self.outputs = [token(t) for t in tokens[arrow + 1 :]]

    def floats(self, values) -> np.ndarray:
        return np.array(values, dtype=self.dtype)


def evaluate(rec: Record):
    """The Python call equivalent to `rec`'s C function, its outputs flattened in the record's
    order, and the Python functions it exercised; None for no equivalent."""
    if rec.name in NO_EQUIVALENT:
        return None
    m = VALUE.match(rec.name)
    if m:
        family, d, deriv, batch, grid, _ = m.groups()
        d, deriv = int(d), bool(deriv)
        f = field(rec.spec)
        if grid:
            origin, step = rec.inputs[:d], rec.inputs[d : 2 * d]
            size = rec.inputs[2 * d : 3 * d]
            name = {"noise": "noise_grid", "inoise": "inoise_grid", "fbm": "fbm_grid", "ifbm": "ifbm_grid"}[family]
            name += "_deriv" if deriv else ""
            out = getattr(f, name)(
                [float(v) for v in origin], [float(v) for v in step], tuple(reversed(size)), dtype=rec.dtype
            )
            return flatten(out), {name}, f"origin {describe(rec.floats(origin))}, step {describe(rec.floats(step))}, size {size}"
        name = family + ("_deriv" if deriv else "")
        boxes = family in ("inoise", "ifbm")
        if batch:
            n, flat = rec.inputs[0], rec.inputs[1:]
        else:
            n, flat = None, rec.inputs
        arrays = rec.floats(flat)
        if boxes:
            half = len(arrays) // 2
            lo, hi = arrays[:half], arrays[half:]
            if n is not None:
                lo, hi = lo.reshape(n, d), hi.reshape(n, d)
            out = getattr(f, name)(lo, hi)
            shown = f"lo {describe(lo)}, hi {describe(hi)}"
        else:
            pts = arrays.reshape(n, d) if n is not None else arrays
            out = getattr(f, name)(pts)
            shown = f"points {describe(pts)}"
        return flatten(out), {name}, shown
    m = FOOTPRINT.match(rec.name)
    if m:
        family, d, deriv, batch = m.groups()
        d, deriv = int(d), bool(deriv)
        f = field(rec.spec)
        name = ("inoise_footprint" if family == "inoise" else "ifbm_footprint") + ("_deriv" if deriv else "")
        per = 4 * d + 1
        if batch:
            n, flat = rec.inputs[0], rec.inputs[1:]
        else:
            n, flat = 1, rec.inputs
        rows = [flat[k * per : (k + 1) * per] for k in range(n)]
        corners = np.array([r[:-1] for r in rows], np.float64).reshape(n, 4, d)
        probes = np.array([r[-1] for r in rows], np.int64)
        if not batch:
            corners, probes = corners[0], int(probes[0])
        out = getattr(f, name)(corners, max_probes=probes)
        return flatten(out), {name}, f"corners {describe(corners)}, max_probes {probes}"
    m = CONSTRUCTOR.match(rec.name)
    if m:
        d = int(m.group(1))
        c, dx, dy = (np.array(rec.inputs[k * d : (k + 1) * d], np.float64) for k in range(3))
        probes = rec.inputs[3 * d]
        corners = inoise.footprint_corners(c, dx, dy)
        # The record's max_probes is passed through; its output is the input.
        return (
            np.concatenate([corners.ravel(), [np.float64(probes)]]),
            {"footprint_corners"},
            f"center {describe(c)}, dpdx {describe(dx)}, dpdy {describe(dy)}",
        )
    raise AssertionError(f"line {rec.number}: no mapping for {rec.name}")


def flatten(out) -> np.ndarray:
    if isinstance(out, tuple):
        return np.concatenate([np.asarray(o).ravel() for o in out])
    return np.asarray(out).ravel()


def records(path):
    with open(path) as fh:
        for number, line in enumerate(fh, 1):
            if line.strip() and not line.startswith("#"):
                yield Record(line.rstrip("\n"), number)


# Every public function and method that computes values; each must have records.
PUBLIC = {
    "noise", "noise_deriv", "inoise", "inoise_deriv", "fbm", "fbm_deriv", "ifbm", "ifbm_deriv",
    "inoise_footprint", "inoise_footprint_deriv", "ifbm_footprint", "ifbm_footprint_deriv",
    "noise_grid", "noise_grid_deriv", "inoise_grid", "inoise_grid_deriv",
    "fbm_grid", "fbm_grid_deriv", "ifbm_grid", "ifbm_grid_deriv", "footprint_corners",
}  # fmt: skip


def test_every_record_has_the_rust_bits(vector_file):
    checked, skipped = 0, collections.Counter()
    covered, fields = set(), set()
    failures = []
    for rec in records(vector_file):
        result = evaluate(rec)
        if result is None:
            skipped[rec.name] += 1
            continue
        got, names, shown = result
        covered |= names
        fields.add(rec.spec.split("/")[0].split(":")[0])
        expected = np.array(rec.outputs, rec.dtype)
        checked += 1
        if got.shape != expected.shape:
            failures.append(f"line {rec.number} {rec.name} {rec.spec}: {got.size} outputs, expected {expected.size}")
            continue
        if got.dtype != expected.dtype:
            failures.append(f"line {rec.number} {rec.name}: dtype {got.dtype}, expected {expected.dtype}")
            continue
        bad = ~same_bits(got, expected)
        if bad.any():
            k = int(np.argmax(bad))
            failures.append(
                f"line {rec.number} {rec.name} {rec.spec} {rec.dtype}: {shown}: output {k} is "
                f"{describe(got[k])}, the Rust API gives {describe(expected[k])} ({int(bad.sum())} differ)"
            )
    SUMMARY.update(
        checked=checked,
        skipped=sum(skipped.values()),
        skipped_functions=", ".join(f"{n} x{c}" for n, c in sorted(skipped.items())) or "none",
    )
    print(f"\n{checked} records checked; skipped {dict(skipped)}")
    assert not failures, f"{len(failures)} records differ:\n" + "\n".join(failures[:20])
    assert checked > 1000, f"only {checked} records: is the vector file complete?"
    assert covered == PUBLIC, f"Python functions without records: {sorted(PUBLIC - covered)}"
    assert {"improved", "classic", "seeded", "perm"} <= fields
    # The skipped functions are those without an equivalent, nothing else.
    assert set(skipped) <= NO_EQUIVALENT


def test_the_published_value_is_the_first_record(vector_file):
    first = next(records(vector_file))
    assert (first.name, first.spec) == ("inoise_noise3", "improved")
    assert [float(v) for v in first.inputs] == [3.14, 42.0, 7.0]
    assert float(first.outputs[0]) == 0.13691995878400012


@pytest.mark.parametrize("spec", ["improved/period:8:8:8:8", "seeded:7/period:5:7:3:256"])
def test_periodic_fields_of_the_records_repeat(spec):
    # An identity, independent of the records: a shift by whole periods gives the same bits
    # (coordinates whose shifted values are exact).
    f = field(spec)
    p = np.array([[0.375, 1.6875, 2.25, 0.9375], [5.25, -3.5, 7.75, 100.125]])
    shift = np.array(f.period[:4], np.float64) * np.array([1, -2, 3, 1])
    assert np.array_equal(f.noise(p), f.noise(p + shift))
