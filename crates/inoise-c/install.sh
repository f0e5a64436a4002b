#!/usr/bin/env bash
# Installs the C library built by `cargo build --release -p inoise-c` under PREFIX:
# PREFIX/lib/libinoise.{a,so}, PREFIX/include/inoise.h and inoise.hpp, and
# PREFIX/lib/pkgconfig/inoise.pc. Run from anywhere in the clone: bash crates/inoise-c/install.sh PREFIX
set -euo pipefail
prefix=${1:?usage: install.sh PREFIX}
root=$(cd "$(dirname "$0")/../.." && pwd)
lib=${CARGO_TARGET_DIR:-$root/target}/release
for f in libinoise.a libinoise.so; do
  [ -f "$lib/$f" ] || { echo "install.sh: $lib/$f is missing: run cargo build --release -p inoise-c first" >&2; exit 1; }
done
version=$(sed -n 's/^#define INOISE_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\)$/\2/p' "$root/crates/inoise-c/include/inoise.h" | paste -sd.)
# The static library's system libraries on Linux with glibc, as
# `cargo rustc --release -p inoise-c --crate-type staticlib -- --print native-static-libs` prints them;
# set INOISE_NATIVE_STATIC_LIBS for another target.
native=${INOISE_NATIVE_STATIC_LIBS:--lgcc_s -lutil -lrt -lpthread -lm -ldl -lc}
mkdir -p "$prefix/lib/pkgconfig" "$prefix/include"
cp "$lib/libinoise.a" "$lib/libinoise.so" "$prefix/lib/"
cp "$root/crates/inoise-c/include/inoise.h" "$root/crates/inoise-c/include/inoise.hpp" "$prefix/include/"
prefix_abs=$(cd "$prefix" && pwd)
cat >"$prefix/lib/pkgconfig/inoise.pc" <<PC
prefix=$prefix_abs
libdir=\${prefix}/lib
includedir=\${prefix}/include

Name: inoise
Description: Exact box-filtered Perlin noise (the C ABI of the Rust crate inoise)
Version: $version
Cflags: -I\${includedir}
Libs: -L\${libdir} -linoise
Libs.private: $native
PC
echo "installed inoise $version under $prefix_abs (pkg-config: $prefix_abs/lib/pkgconfig)"
