"""Shared fixtures: the binding vector file the Rust test suite writes, and a summary line of
what was checked against it."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
# The tests import the installed package, never the source directory python/inoise (which has
# no compiled module): `python -m pytest` run in python/ puts that directory first on sys.path.
PACKAGE_SOURCE = ROOT / "python"
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != PACKAGE_SOURCE]
# What the Rust test `binding_vectors` (tests/suite/binding_vectors.rs) writes: its
# CARGO_TARGET_TMPDIR, under the target directory.
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
VECTORS = pathlib.Path(os.environ.get("INOISE_BINDING_VECTORS", TARGET / "tmp" / "binding-vectors.txt"))
GENERATE = ["cargo", "test", "--workspace", "--test", "suite", "binding_vectors"]

# Filled by test_vectors.py, printed at the end of the run.
SUMMARY: dict = {}


@pytest.fixture(scope="session")
def vector_file() -> pathlib.Path:
    """The vector file, written by the Rust test suite first if it is missing."""
    if not VECTORS.exists():
        if shutil.which("cargo") is None or not (ROOT / "Cargo.toml").exists():
            pytest.fail(
                f"no binding vector file at {VECTORS}, and no cargo and repository to write it: run "
                f"`{' '.join(GENERATE)}` in the repository root (or set INOISE_BINDING_VECTORS)"
            )
        print(f"\nwriting the binding vectors: {' '.join(GENERATE)} (in {ROOT})")
        done = subprocess.run(GENERATE, cwd=ROOT)
        if done.returncode != 0 or not VECTORS.exists():
            pytest.fail(f"`{' '.join(GENERATE)}` failed (exit {done.returncode}) or wrote no {VECTORS}")
    return VECTORS


def pytest_terminal_summary(terminalreporter):
    if SUMMARY:
        terminalreporter.write_line(
            "binding vectors: {checked} records checked bit for bit, {skipped} skipped "
            "(no Python equivalent: {skipped_functions})".format(**SUMMARY)
        )
