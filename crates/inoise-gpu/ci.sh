#!/usr/bin/env bash
# CI of inoise-gpu (a workspace of its own, so that wgpu stays out of the main workspace's
# build): formatting, the library's lints and docs, then one release build for the tests and
# the example: the translations regenerated and diffed, the GLSL compiled (glslang), the
# conformance suite on a software GPU (Mesa's lavapipe), and gpu_figure1 against the CPU's
# Figure 1 panel. Needs the Rust toolchain; .ci/run installs lavapipe and glslang or this
# skips the parts that need them, saying so.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_INCREMENTAL=0
start=$SECONDS
note() { printf '== [%4ds] inoise-gpu: %s\n' "$((SECONDS - start))" "$*"; }

note "cargo fmt --check; clippy and rustdoc of the library (-D warnings)"
cargo fmt --check
cargo clippy -q --lib -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc -q --no-deps --lib

# Lavapipe, if installed: the adapter the tests must find (INOISE_GPU_REQUIRED turns a
# missing adapter into a failure); a real GPU on the machine is not used.
icd=/usr/share/vulkan/icd.d/lvp_icd.$(uname -m).json
[ -f "$icd" ] || icd=""
if [ -n "$icd" ]; then
  export VK_ICD_FILENAMES="$icd" INOISE_GPU_REQUIRED=1
  # Mesa's window-system code warns without one; nothing here draws to a window.
  if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
    XDG_RUNTIME_DIR=$(mktemp -d)
    export XDG_RUNTIME_DIR
  fi
else
  echo "SKIPPED: the GPU parts of the tests and the example: no lavapipe (Debian: mesa-vulkan-drivers)"
fi

# glslang, if installed, must then be used (the test skips without it otherwise).
command -v glslangValidator >/dev/null 2>&1 && export INOISE_GLSLANG_REQUIRED=1

note "cargo test --release (the translations, glslang, the conformance suite, doc tests)"
cargo test -q --release -- --nocapture 2>&1 | grep -v "^$\|^running\|^test result: ok. 0 passed" || exit 1

if [ -n "$icd" ]; then
  note "gpu_figure1: Figure 1's inoise panel on $(basename "$icd" .json), against the CPU's"
  cargo run -q --release --example gpu_figure1 -- --out target/gpu_figure1.png
fi
note "done"
