#!/usr/bin/env bash
# CI of the C ABI, after `cargo test --workspace` (whose test binaries it runs: the header
# against its generator, the binding vectors): the release libraries, their static link flags
# and soname, the header as C99 and C++11, the C and C++ tests against the static and the
# shared library, the exported symbols against the header, install.sh, the CMake snippet
# through pkg-config, and Figure 1's inoise panel from C against the Rust example, bit for bit. Uses the system cc and c++; installs cmake and pkg-config with
# apt-get where they are missing, or says SKIPPED. Run from the repository root:
# bash crates/inoise-c/ci.sh
set -euo pipefail
cd "$(dirname "$0")/../.."

start=$SECONDS
step() { printf '\n== [%3ds] inoise-c: %s\n' "$((SECONDS - start))" "$*"; }
skip() { printf 'SKIPPED: %s\n' "$*"; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null 2>&1; then sudo "$@"; else return 1; fi; }
apt_updated=""
apt_install() {
  command -v apt-get >/dev/null 2>&1 || return 1
  if [ -z "$apt_updated" ]; then as_root apt-get update -qq >/dev/null 2>&1 || return 1; apt_updated=1; fi
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null 2>&1
}

target=${CARGO_TARGET_DIR:-target}
lib=$target/release
inc=crates/inoise-c/include
tests=crates/inoise-c/tests
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cflags=(-std=c99 -D_POSIX_C_SOURCE=200809L -O2 -ffp-contract=off -Wall -Wextra -Werror -pedantic -I"$inc")
cxxflags=(-std=c++11 -O2 -Wall -Wextra -Werror -pedantic -I"$inc")
# What `cargo rustc --release -p inoise-c --crate-type staticlib -- --print native-static-libs`
# prints on Linux with glibc (README.md, install.sh); checked against that below, and linking
# the static tests with exactly these checks that they suffice.
static_libs=(-lgcc_s -lutil -lrt -lpthread -lm -ldl -lc)

step "the static library's system libraries, as rustc prints them (README.md and install.sh state them)"
# A build of inoise-c alone as a staticlib, in target/release as the others (its dependencies
# are the release build's); cargo replays the note when the build is fresh.
printed=$(cargo rustc -q --release -p inoise-c --crate-type staticlib -- --print native-static-libs 2>&1 |
  sed -n 's/^.*native-static-libs: //p' | awk 'NR == 1')
if [ "$printed" != "${static_libs[*]}" ]; then
  echo "rustc prints the static library's system libraries as:  $printed"
  echo "but README.md, install.sh and this script state:        ${static_libs[*]}"
  echo "update the three to what rustc prints"; exit 1
fi
echo "native-static-libs: $printed (as stated)"

step "cargo build --release -p inoise-c and the figure1 example (one build, shared crates)"
cargo build -q --release -p inoise-c -p inoise-examples --example figure1 --lib
ls -l "$lib/libinoise.a" "$lib/libinoise.so" | awk '{print $5, $9}'
lib_abs=$(cd "$lib" && pwd)
major=$(sed -n 's/^#define INOISE_VERSION_MAJOR \([0-9]*\)$/\1/p' "$inc/inoise.h")
soname=$(readelf -d "$lib/libinoise.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]$/\1/p')
[ "$soname" = "libinoise.so.$major" ] || { echo "libinoise.so's soname is '$soname', not libinoise.so.$major"; exit 1; }
# A program linked against the build tree asks for the soname at run time (README.md).
ln -sf libinoise.so "$lib/libinoise.so.$major"
echo "soname $soname (readelf -d), linked to libinoise.so in $lib"

step "the test binaries of cargo test --workspace (built by it already; on a fresh clone, this builds them)"
artifacts=$(cargo test -q --workspace --no-run --message-format=json)
executable() { # executable PACKAGE_DIR TARGET: the test binary of target TARGET of the package at PACKAGE_DIR
  if command -v python3 >/dev/null 2>&1; then
    printf '%s\n' "$artifacts" | python3 -c '
import json, os, sys
manifest = os.path.realpath(os.path.join(sys.argv[1], "Cargo.toml"))
for line in sys.stdin:
    try:
        m = json.loads(line)
    except ValueError:
        continue
    if (m.get("reason") == "compiler-artifact" and m.get("executable")
            and m["target"]["name"] == sys.argv[2] and os.path.realpath(m["manifest_path"]) == manifest):
        print(m["executable"])
        break
' "$1" "$2"
  else
    printf '%s\n' "$artifacts" | grep "\"manifest_path\":\"[^\"]*$1/Cargo.toml\"" |
      sed -n "s/.*\"target\":{[^}]*\"name\":\"$2\"[^}]*}.*\"executable\":\"\([^\"]*\)\".*/\1/p" | awk 'NR == 1'
  fi
}
abi_unit=$(executable "$PWD/crates/inoise-c" inoise)
suite=$(executable "$PWD" suite)
[ -x "$abi_unit" ] && [ -x "$suite" ] || { echo "the test binaries were not found"; exit 1; }

step "the header is its generator's output, and names every exported symbol"
(cd crates/inoise-c && "$abi_unit" -q header:: version)
git diff --exit-code -- "$inc/inoise.h"
declared=$(grep -oE '^[a-z_0-9 ]*[ *](inoise_[a-z0-9_]+)\(' "$inc/inoise.h" | grep -oE 'inoise_[a-z0-9_]+\($' | tr -d '(' | sort)
exported=$(nm -D --defined-only "$lib/libinoise.so" | awk '$2 == "T" && $3 ~ /^inoise_/ {print $3}' | sort)
if [ "$declared" != "$exported" ]; then
  diff <(echo "$declared") <(echo "$exported") || true
  echo "the header's functions (<) and the shared library's symbols (>) differ"; exit 1
fi
nm "$lib/libinoise.a" 2>/dev/null | awk '$2 == "T" && $3 ~ /^inoise_/ {print $3}' | sort -u | diff - <(echo "$exported") >/dev/null ||
  { echo "libinoise.a and libinoise.so export different functions"; exit 1; }
echo "$(echo "$declared" | wc -l) functions declared and exported by both libraries"

step "the Rust docs of inoise-c (-D warnings; a target directory of their own, as they share the facade's doc path)"
cargo rustdoc -q -p inoise-c --lib --target-dir "$work/rustdoc" -- -D warnings
echo "cargo rustdoc -p inoise-c: no warnings"

step "the header compiles as C99 and C++11 (-Wall -Wextra -Werror -pedantic)"
printf '#include "inoise.h"\n#include "inoise.h"\nint main(void) { return inoise_version() == INOISE_VERSION ? 0 : 1; }\n' >"$work/h.c"
cc "${cflags[@]}" -Wconversion -Wstrict-prototypes -c "$work/h.c" -o "$work/h.o"
cp "$work/h.c" "$work/h.cpp"
c++ "${cxxflags[@]}" -c "$work/h.cpp" -o "$work/hpp.o"
printf '#include "inoise.hpp"\nint main() { return inoise::Perlin::improved().noise3(0.5, 0.5, 0.5) == -0.25 ? 0 : 1; }\n' >"$work/w.cpp"
c++ "${cxxflags[@]}" -c "$work/w.cpp" -o "$work/w.o"
echo "inoise.h compiles as C99 and C++11, inoise.hpp as C++11"

step "the binding vectors, written afresh (the suite's binding_vectors test), so that they are this tree's"
vectors=$target/tmp/binding-vectors.txt
rm -f "$vectors"
"$suite" -q binding_vectors 2>&1 | grep -v '^$'
[ -s "$vectors" ] || { echo "the suite's binding_vectors test did not write $vectors"; exit 1; }

step "C and C++ tests against libinoise.a and libinoise.so"
for kind in static shared; do
  if [ "$kind" = static ]; then link=("$lib/libinoise.a" "${static_libs[@]}"); else link=(-L"$lib" -linoise -Wl,-rpath,"$lib_abs"); fi
  cc "${cflags[@]}" "$tests/vectors.c" "${link[@]}" -o "$work/vectors-$kind"
  cc "${cflags[@]}" "$tests/api.c" "${link[@]}" -lm -o "$work/api-$kind"
  cc "${cflags[@]}" -pthread "$tests/threads.c" "${link[@]}" -o "$work/threads-$kind"
  c++ "${cxxflags[@]}" "$tests/raii.cpp" "${link[@]}" -o "$work/raii-$kind"
  if [ "$kind" = shared ]; then
    # Captured first: `ldd | grep -q` fails under pipefail when grep's early exit stops ldd.
    deps=$(ldd "$work/api-$kind")
    [[ $deps == *"libinoise.so.$major => $lib_abs/libinoise.so.$major"* ]] ||
      { echo "$deps"; echo "the shared test does not load $lib_abs/libinoise.so.$major"; exit 1; }
  fi
  for t in vectors api threads raii; do
    echo "-- $t ($kind)"
    if [ "$t" = vectors ]; then "$work/$t-$kind" "$vectors"; else "$work/$t-$kind"; fi
  done
done
# Every function of the header is checked: by the vector file, or by api.c.
listed=$("$work/vectors-static" --list | sort)
untested=$(comm -23 <(echo "$declared") <(echo "$listed") | while read -r f; do grep -q "\b$f(" "$tests/api.c" || echo "$f"; done)
[ -z "$untested" ] || { echo "functions no C test calls: $untested"; exit 1; }
echo "every declared function is checked ($(echo "$listed" | wc -l) by the vectors, the rest by api.c)"

step "install.sh, pkg-config and the CMake snippet"
bash crates/inoise-c/install.sh "$work/prefix"
version=$(sed -n 's/^#define INOISE_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\)$/\2/p' "$inc/inoise.h" | paste -sd.)
[ -f "$work/prefix/lib/libinoise.so.$version" ] && [ ! -L "$work/prefix/lib/libinoise.so.$version" ] &&
  [ "$(readlink "$work/prefix/lib/libinoise.so.$major")" = "libinoise.so.$version" ] &&
  [ "$(readlink "$work/prefix/lib/libinoise.so")" = "libinoise.so.$major" ] ||
  { ls -l "$work/prefix/lib"; echo "install.sh: not libinoise.so.$version with the links libinoise.so.$major and libinoise.so"; exit 1; }
grep -qxF "Libs.private: ${static_libs[*]}" "$work/prefix/lib/pkgconfig/inoise.pc" ||
  { echo "inoise.pc's Libs.private are not ${static_libs[*]}"; exit 1; }
echo "libinoise.so.$version, libinoise.so.$major -> libinoise.so.$version, libinoise.so -> libinoise.so.$major"
if ! command -v pkg-config >/dev/null 2>&1; then
  echo "installing pkg-config"; apt_install pkg-config || true
fi
if ! command -v cmake >/dev/null 2>&1; then
  echo "installing cmake"; apt_install cmake || true
fi
if command -v pkg-config >/dev/null 2>&1; then
  export PKG_CONFIG_PATH=$work/prefix/lib/pkgconfig
  echo "pkg-config: $(pkg-config --modversion inoise): $(pkg-config --cflags --libs inoise); --static: $(pkg-config --static --libs inoise)"
  # shellcheck disable=SC2046
  # The README's shared link through pkg-config, with the rpath a prefix off the loader's path needs.
  cc "${cflags[@]}" crates/inoise-c/cmake/main.c $(pkg-config --cflags --libs inoise) -Wl,-rpath,"$work/prefix/lib" -o "$work/pc-consumer"
  deps=$(ldd "$work/pc-consumer")
  [[ $deps == *"libinoise.so.$major => $work/prefix/lib/libinoise.so.$major"* ]] ||
    { echo "$deps"; echo "the pkg-config consumer does not load the installed libinoise.so.$major"; exit 1; }
  "$work/pc-consumer"
  # The README's static link through pkg-config: the archive for -linoise, nothing else changed.
  # shellcheck disable=SC2046
  cc "${cflags[@]}" crates/inoise-c/cmake/main.c $(pkg-config --cflags inoise) -L"$work/prefix/lib" \
    -Wl,-Bstatic -linoise -Wl,-Bdynamic "${static_libs[@]}" -o "$work/pc-static"
  deps=$(ldd "$work/pc-static")
  [[ $deps != *libinoise* ]] || { echo "the static pkg-config link loads libinoise.so"; exit 1; }
  "$work/pc-static" >/dev/null
  if command -v cmake >/dev/null 2>&1; then
    cmake -S crates/inoise-c/cmake -B "$work/cmake" -DCMAKE_BUILD_TYPE=Release >"$work/cmake.log" 2>&1 || { cat "$work/cmake.log"; exit 1; }
    cmake --build "$work/cmake" >>"$work/cmake.log" 2>&1 || { cat "$work/cmake.log"; exit 1; }
    "$work/cmake/inoise_consumer"
    echo "the CMake snippet (pkg_check_modules) configured, built and ran ($(cmake --version | awk 'NR == 1'))"
  else
    skip "CMake snippet: cmake is missing and could not be installed"
  fi
else
  skip "pkg-config and CMake: pkg-config is missing and could not be installed"
fi

step "Figure 1's inoise panel from C (examples/figure1.c) against the Rust example, bit for bit"
cc "${cflags[@]}" crates/inoise-c/examples/figure1.c "$lib/libinoise.a" "${static_libs[@]}" -o "$work/figure1-c"
for yaw in 0 30; do
  "$work/figure1-c" --yaw "$yaw" --out "$work/figure1-$yaw.pgm" --values "$work/c-$yaw.values"
  "$lib/examples/figure1" --yaw "$yaw" --truth 1 --repeat 1 --out "$work/rust-$yaw.png" --dump-inoise "$work/rust-$yaw.values" >/dev/null
  cmp "$work/c-$yaw.values" "$work/rust-$yaw.values"
  echo "yaw $yaw: the C panel's $(($(stat -c %s "$work/c-$yaw.values") / 8)) pixels are the Rust panel's bits"
done

step "done"
echo "inoise-c CI passed in $((SECONDS - start)) s"
