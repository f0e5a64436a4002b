#!/usr/bin/env bash
# Installs the C library built by `cargo build --release -p inoise-c` under PREFIX:
# PREFIX/lib/libinoise.a; PREFIX/lib/libinoise.so.MAJOR.MINOR.PATCH with the links
# libinoise.so.MAJOR (its soname, which programs load) and libinoise.so (which `-linoise`
# finds); PREFIX/include/inoise.h and inoise.hpp; and PREFIX/lib/pkgconfig/inoise.pc.
# Run from anywhere in the clone: bash crates/inoise-c/install.sh PREFIX
set -euo pipefail
prefix=${1:?usage: install.sh PREFIX}
root=$(cd "$(dirname "$0")/../.." && pwd)
lib=${CARGO_TARGET_DIR:-$root/target}/release
for f in libinoise.a libinoise.so; do
  [ -f "$lib/$f" ] || { echo "install.sh: $lib/$f is missing: run cargo build --release -p inoise-c first" >&2; exit 1; }
done
version=$(sed -n 's/^#define INOISE_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\)$/\2/p' "$root/crates/inoise-c/include/inoise.h" | paste -sd.)
major=${version%%.*}
# The static library's system libraries on Linux with glibc, as
# `cargo rustc --release -p inoise-c --crate-type staticlib -- --print native-static-libs` prints them
# (crates/inoise-c/ci.sh checks that they still are); set INOISE_NATIVE_STATIC_LIBS for another target.
native=${INOISE_NATIVE_STATIC_LIBS:--lgcc_s -lutil -lrt -lpthread -lm -ldl -lc}
mkdir -p "$prefix/lib/pkgconfig" "$prefix/include"
cp "$lib/libinoise.a" "$prefix/lib/"
# Replaced, not written through: a running program may have the old file mapped.
rm -f "$prefix/lib/libinoise.so.$version" "$prefix/lib/libinoise.so.$major" "$prefix/lib/libinoise.so"
cp "$lib/libinoise.so" "$prefix/lib/libinoise.so.$version"
ln -s "libinoise.so.$version" "$prefix/lib/libinoise.so.$major"
ln -s "libinoise.so.$major" "$prefix/lib/libinoise.so"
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
echo "installed inoise $version under $prefix_abs (libinoise.so.$major; pkg-config: $prefix_abs/lib/pkgconfig)"
