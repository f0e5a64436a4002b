//! Compiles the shim against a FastNoise2 build: `FASTNOISE2_SRC` (its source tree, for the
//! headers), `FASTSIMD_SRC` (FastSIMD's source tree, which FastNoise2's headers include) and
//! `FASTNOISE2_BUILD` (its CMake build directory, for `libFastNoise.a` and the generated
//! configuration header).

use std::env;
use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-env-changed=FASTNOISE2_SRC");
    println!("cargo:rerun-if-env-changed=FASTNOISE2_BUILD");
    println!("cargo:rerun-if-env-changed=FASTSIMD_SRC");
    println!("cargo:rerun-if-changed=shim.cpp");
    let var = |name: &str| env::var_os(name).map(PathBuf::from);
    let (Some(src), Some(simd), Some(build)) =
        (var("FASTNOISE2_SRC"), var("FASTSIMD_SRC"), var("FASTNOISE2_BUILD"))
    else {
        println!(
            "cargo:warning=set FASTNOISE2_SRC, FASTSIMD_SRC and FASTNOISE2_BUILD (scripts/fastnoise2.sh does)"
        );
        std::process::exit(1);
    };
    cc::Build::new()
        .cpp(true)
        .std("c++17")
        .opt_level(3)
        .include(src.join("include"))
        .include(simd.join("include"))
        .include(build.join("src/fastsimd/FastSIMD_FastNoise/include"))
        .define("FASTNOISE_STATIC_LIB", None)
        .file("shim.cpp")
        .compile("fn2shim");
    let lib = build.join("Release/lib");
    println!("cargo:rerun-if-changed={}", lib.join("libFastNoise.a").display());
    println!("cargo:rustc-link-search=native={}", lib.display());
    // After the shim (whose `cc` build links the C++ standard library).
    println!("cargo:rustc-link-lib=static=FastNoise");
}
