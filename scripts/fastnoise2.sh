#!/usr/bin/env bash
# Builds FastNoise2 from local source trees and times inoise's f32 grids beside it, the calls
# alternating in one process (benches/fastnoise2).
#   scripts/fastnoise2.sh <FastNoise2 source> <FastSIMD source> [--rounds N]
# FastNoise2's CMake would fetch FastSIMD; CPM_FastSIMD_SOURCE points it at the local copy.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
if [[ $# -lt 2 ]]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
fn2=$(realpath "$1") fastsimd=$(realpath "$2")
shift 2
here=$(cd "$(dirname "$0")/.." && pwd)
build=${FASTNOISE2_BUILD:-$here/target/fastnoise2-build}
mkdir -p "$(dirname "$build")"
cmake -S "$fn2" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFASTNOISE2_TOOLS=OFF -DFASTNOISE2_TESTS=OFF \
  -DCPM_FastSIMD_SOURCE="$fastsimd" > "$build.log" 2>&1 || { cat "$build.log"; exit 1; }
cmake --build "$build" -j"$(nproc)" >> "$build.log" 2>&1 || { tail -30 "$build.log"; exit 1; }
FASTNOISE2_SRC=$fn2 FASTSIMD_SRC=$fastsimd FASTNOISE2_BUILD=$build \
  cargo run --release -q --manifest-path "$here/benches/fastnoise2/Cargo.toml" \
  --target-dir "$here/target/fastnoise2" -- "$@"
