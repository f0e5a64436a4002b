//! **inoise-c**: the C ABI of inoise, built as `libinoise.a` and `libinoise.so`
//! (`cargo build --release -p inoise-c`), declared in `include/inoise.h`.
//!
//! Every function is the Rust API's, bit for bit: the same noise, box means, fBm, footprint
//! means, batches and grids, with handles for the fields (`inoise_perlin`, `inoise_fbm`).
//! Errors are result codes (`inoise_result`), checked before anything is written; a panic
//! boundary in every function turns a panic, which the library has no path to, into
//! `INOISE_PANIC` (or NaN, or NULL). `README.md` beside this crate is the C guide; the header
//! documents every function.
//!
//! The header is generated from this crate: each exported function is written once, through
//! `exports!`, which also lists its C declaration and doc comment; a test renders the header
//! from those lists and fails if `include/inoise.h` differs (`INOISE_BLESS=1` rewrites it).

#![warn(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
// The C ABI spells its types in C's style, and its functions take what C passes.
#![allow(non_camel_case_types, clippy::too_many_arguments)]

// Every exported function's panic boundary is `catch_unwind`, which a panic that aborts never
// reaches: such a build would kill the C caller's process where the header promises a code.
#[cfg(panic = "abort")]
compile_error!(
    "inoise-c must be built with panic = \"unwind\": its panic boundary (catch_unwind in every exported function) cannot catch a panic that aborts"
);

mod ffi;

mod batch;
mod fields;
mod footprint;
mod grid;
#[cfg(test)]
mod header;
mod result;
mod scalar;

pub use fields::{inoise_fbm, inoise_perlin};
pub use footprint::{inoise_footprint2, inoise_footprint3};
pub use result::inoise_result;

/// The version, from `Cargo.toml`, as the header's macros and `inoise_version` give it.
mod version {
    use core::ffi::CStr;

    /// A decimal number's value, at compile time (0 for anything else).
    const fn parse(s: &str) -> u32 {
        let bytes = s.as_bytes();
        let mut i = 0;
        let mut value = 0u32;
        while i < bytes.len() {
            let digit = bytes[i].wrapping_sub(b'0');
            if digit > 9 {
                return 0;
            }
            value = value.saturating_mul(10).saturating_add(digit as u32);
            i += 1;
        }
        value
    }

    pub(crate) const MAJOR: u32 = parse(env!("CARGO_PKG_VERSION_MAJOR"));
    pub(crate) const MINOR: u32 = parse(env!("CARGO_PKG_VERSION_MINOR"));
    pub(crate) const PATCH: u32 = parse(env!("CARGO_PKG_VERSION_PATCH"));
    /// `major * 10000 + minor * 100 + patch`.
    pub(crate) const NUMBER: u32 = MAJOR * 10000 + MINOR * 100 + PATCH;
    /// `"MAJOR.MINOR.PATCH"`, NUL-terminated.
    pub(crate) const STRING: &CStr =
        match CStr::from_bytes_with_nul(concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes()) {
            Ok(s) => s,
            Err(_) => c"",
        };
}

#[cfg(test)]
mod tests {
    use crate::ffi::exports;
    use crate::result::inoise_result;

    exports! { HOOKS;
        /// Panics when `panic` is not zero: the test of the boundary every export has.
        fn inoise_test_panic(panic: u32) -> inoise_result {
            assert!(panic == 0, "the panic boundary's test");
            inoise_result::OK
        }

        /// Panics when `panic` is not zero, in a function returning a double.
        fn inoise_test_panic_value(panic: u32) -> f64 {
            assert!(panic == 0, "the panic boundary's test");
            1.0
        }
    }

    /// An exported function whose body panics returns `INOISE_PANIC` (NaN for a value), and
    /// the process goes on: the boundary of `exports!`, which every function has.
    #[test]
    fn a_panicking_export_returns_inoise_panic() {
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        // SAFETY: no pointers.
        let (code, value) = unsafe { (inoise_test_panic(1), inoise_test_panic_value(1)) };
        // SAFETY: no pointers.
        let (fine, one) = unsafe { (inoise_test_panic(0), inoise_test_panic_value(0)) };
        std::panic::set_hook(hook);
        assert_eq!(code, inoise_result::PANIC);
        assert!(value.is_nan());
        assert_eq!((fine, one), (inoise_result::OK, 1.0));
    }

    /// `exports!` records each function as the header declares it: its name, its C return
    /// and argument types, its doc comment.
    #[test]
    fn exports_records_the_c_declarations() {
        let decls: Vec<_> = HOOKS.iter().map(|d| (d.name, d.ret, d.args)).collect();
        let arg: &[(&str, &str)] = &[("panic", "uint32_t")];
        assert_eq!(
            decls,
            [("inoise_test_panic", "inoise_result", arg), ("inoise_test_panic_value", "double", arg)]
        );
        assert!(HOOKS.iter().all(|d| d.doc.concat().contains("Panics when `panic` is not zero")));
    }

    /// The version functions give `Cargo.toml`'s version, read from the file itself.
    #[test]
    fn the_version_is_cargo_tomls() {
        let manifest = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../Cargo.toml"))
            .unwrap_or_default();
        let section = manifest.split("[workspace.package]").nth(1).unwrap_or_default();
        let version = section
            .lines()
            .find_map(|l| l.trim().strip_prefix("version = \"").and_then(|v| v.strip_suffix('"')))
            .unwrap_or_default();
        let parts: Vec<u32> = version.split('.').filter_map(|p| p.parse().ok()).collect();
        assert_eq!(parts.len(), 3, "[workspace.package] version in Cargo.toml: {version:?}");
        // SAFETY: returns a static string.
        let text = unsafe { core::ffi::CStr::from_ptr(crate::fields::inoise_version_string()) };
        assert_eq!(text.to_str(), Ok(version));
        // SAFETY: no arguments.
        let number = unsafe { crate::fields::inoise_version() };
        assert_eq!(number, parts[0] * 10000 + parts[1] * 100 + parts[2]);
        let header = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/include/inoise.h"))
            .unwrap_or_default();
        for (name, want) in ["MAJOR", "MINOR", "PATCH"].iter().zip(&parts) {
            let line = format!("#define INOISE_VERSION_{name} {want}\n");
            assert!(header.contains(&line), "include/inoise.h lacks {line:?}");
        }
    }
}
