#!/usr/bin/env bash
# CI for the Python package (python/): a virtual environment with maturin, numpy, pytest,
# dask, distributed and zarr; `pip install ./python` (the README's command); the pytest suite
# (the Rust bits on the binding vector file, the API, the GIL, threads, the Dask seam on a
# two-process LocalCluster); mypy's stubtest on the type stubs; `maturin build --release` and
# a check that the wheel is abi3 and works. Prints `SKIPPED: <reason>` for what this machine cannot do. Run from the repository
# root as `bash python/ci.sh`, after `cargo test --workspace` (which writes the vector file;
# pytest writes it otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."

start=$SECONDS
step() { printf '\n== [%4ds] python: %s\n' "$((SECONDS - start))" "$*"; }
skip() { printf 'SKIPPED: %s\n' "$*"; }

python=${PYTHON:-python3}
if ! command -v "$python" >/dev/null 2>&1; then
  skip "the Python package: no $python"
  exit 0
fi

step "virtual environment (python/target/ci-venv)"
venv=python/target/ci-venv
if [ ! -x "$venv/bin/python" ]; then
  rm -rf "$venv"
  if ! "$python" -m venv "$venv" >/dev/null 2>&1; then
    rm -rf "$venv"
    skip "the Python package: '$python -m venv' does not work here (install the venv module)"
    exit 0
  fi
fi
py="$venv/bin/python"
"$py" --version

step "pip install maturin numpy pytest dask distributed zarr mypy"
if ! "$py" -m pip index versions maturin >/dev/null 2>&1; then
  skip "the Python package: pip cannot reach the package index (PyPI)"
  exit 0
fi
"$py" -m pip install -q --disable-pip-version-check "maturin>=1.9.4,<2" numpy pytest "dask[array]" distributed zarr mypy

step "pip install ./python (builds the extension with maturin, release)"
"$py" -m pip install -q --disable-pip-version-check --force-reinstall --no-deps ./python
"$py" -c 'import inoise; print("inoise", inoise.__version__, "on", inoise.backend())'

step "pytest python/tests (vector file, API, GIL, threads, Dask seam on 2 worker processes)"
"$py" -m pytest -q -p no:cacheprovider python/tests

step "stubtest: the type stubs (.pyi) agree with the installed package"
(cd python/target && "../../$py" -m mypy.stubtest inoise --ignore-missing-stub)

step "maturin build --release: one abi3 wheel for CPython >= 3.9"
rm -rf python/target/wheels
(cd python && "../$py" -m maturin build --release --quiet --out target/wheels)
wheel=$(ls python/target/wheels/*.whl)
echo "built $(basename "$wheel")"
case "$(basename "$wheel")" in
  inoise-*-cp39-abi3-*.whl) echo "the wheel's tag is abi3 (cp39-abi3)" ;;
  *) echo "the wheel is not tagged cp39-abi3: $(basename "$wheel")"; exit 1 ;;
esac
"$py" -m pip install -q --disable-pip-version-check --force-reinstall --no-deps "$wheel"
"$py" -c '
import inoise
v = inoise.Perlin.improved().noise([3.14, 42, 7])
assert v == 0.13691995878400012, v
print("the installed wheel gives Perlin'"'"'s noise3(3.14, 42, 7) =", repr(float(v)))'

echo "python CI passed in $((SECONDS - start)) s"
