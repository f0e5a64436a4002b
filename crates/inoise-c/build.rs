//! Gives `libinoise.so` its soname, `libinoise.so.MAJOR` (the crate's major version), on ELF
//! targets: a program linked with `-linoise` then asks for that name at run time, so that a
//! release with another major cannot be loaded in its place. `install.sh` installs the
//! library as `libinoise.so.MAJOR.MINOR.PATCH` with the two links to it.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // The OS of the target, not of the machine running this script.
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let elf = matches!(os.as_str(), "linux" | "android" | "freebsd" | "netbsd" | "openbsd" | "dragonfly");
    if elf {
        let major = env!("CARGO_PKG_VERSION_MAJOR");
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libinoise.so.{major}");
    }
}
