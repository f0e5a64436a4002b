//! The header's generator: `include/inoise.h` is this module's rendering of the declarations
//! `exports!` lists, after a preamble of types and conventions written here. A test compares
//! the file with the rendering; `INOISE_BLESS=1 cargo test -p inoise-c header` rewrites it.

use core::fmt::Write;

use inoise_core::{Fbm, Footprint};

use crate::ffi::Decl;
use crate::result::CODES;

/// The header's sections, in order: a title and the functions of one `exports!` list.
const SECTIONS: &[(&str, &[Decl])] = &[
    ("Fields: constructors and free functions", crate::fields::FIELDS),
    ("Results, version, SIMD backend", crate::fields::MISC),
    ("Point noise and exact box means", crate::scalar::NOISE),
    ("Point noise and box means with their gradients", crate::scalar::NOISE_DERIV),
    ("fBm and filtered fBm (box means of fBm)", crate::scalar::FBM),
    ("fBm and filtered fBm with their gradients", crate::scalar::FBM_DERIV),
    ("Pixel footprints", crate::footprint::FOOTPRINTS),
    ("Footprint means over arrays", crate::footprint::FOOTPRINT_BATCHES),
    ("Batches of points", crate::batch::NOISE_BATCHES),
    ("Batches of boxes", crate::batch::BOX_BATCHES),
    ("Batches of points with gradients", crate::batch::NOISE_DERIV_BATCHES),
    ("Batches of boxes with gradients", crate::batch::BOX_DERIV_BATCHES),
    ("Grids of points and of exact texel means", crate::grid::VALUE_GRIDS),
    ("Grids with gradients", crate::grid::SLOPE_GRIDS),
];

/// The comment width.
const WIDTH: usize = 96;

const PREAMBLE: &str = r"/*
 * inoise.h: the C ABI of inoise, exact box-filtered Perlin noise: the mean of the noise over
 * a box (a pixel's footprint), computed from the lattice gradients.
 *
 * GENERATED from crates/inoise-c/src by its test `the_header_is_up_to_date`; do not
 * edit (`INOISE_BLESS=1 cargo test -p inoise-c header` rewrites it).
 *
 * Link: libinoise.a (with the system libraries in crates/inoise-c/README.md) or libinoise.so,
 * from `cargo build --release -p inoise-c`. This header is C99 and C++11.
 *
 * Conventions, for every function:
 * - Coordinates are in lattice cells: the noise has one gradient per integer point, and
 *   period 256 on every axis (or the periods of inoise_perlin_with_period). A box is
 *   [lo, hi] per axis; lo > hi on an axis gives the swapped box's mean, lo == hi the point
 *   value along that axis.
 * - Results are the Rust API's (crate inoise), bit for bit, on every CPU and SIMD backend.
 *   The double functions compute in double; the float ones (suffix f) widen their inputs
 *   exactly, compute in double and round once.
 * - NaN or +-infinity in an input gives NaN in the outputs it reaches. Nothing else is an
 *   error: huge coordinates (up to +-DBL_MAX) are exact and cost no more.
 * - Functions returning a value (double or float) return NaN for a NULL or misaligned
 *   handle. The others return an inoise_result: INOISE_OK (0) or an error code, and on any
 *   error write nothing to any output. Buffers are passed with their lengths (in elements of
 *   their type); a buffer of length 0 may be NULL (as the data() of an empty std::vector), a
 *   NULL pointer with a nonzero length is INOISE_NULL_ARGUMENT.
 * - Outputs must not overlap inputs or each other (INOISE_OVERLAPPING_BUFFERS); inputs may
 *   overlap each other. No other thread may write an input or touch an output during the
 *   call. Outputs need not be initialised: every element is written, none is read.
 * - Handles (inoise_perlin, inoise_fbm) are immutable once made: one handle may be used from
 *   any number of threads at once, with no locking. Free each with its free function once
 *   no thread uses it.
 * - The library never unwinds into C: every function has a panic boundary. It has no panic
 *   path; if one were reached, a function returning an inoise_result would return
 *   INOISE_PANIC, one returning a value NaN, and inoise_perlin_seeded NULL. (The handles of
 *   inoise_perlin_improved and inoise_perlin_classic are static, so those two cannot fail.)
 *   A build of the library that aborts on a panic is refused at compile time.
 */
#ifndef INOISE_H
#define INOISE_H

#include <stddef.h>
#include <stdint.h>

";

const TYPES: &str = r"/** A result code: INOISE_OK (0) or one of the errors of enum inoise_result_code. */
typedef int32_t inoise_result;

/** A noise field: permutation, fade curve and periods. Opaque; see inoise_perlin_improved. */
typedef struct inoise_perlin inoise_perlin;

/** An fBm over a field: octaves, lacunarity, gain. Opaque; see inoise_fbm_new. */
typedef struct inoise_fbm inoise_fbm;

/**
 * A pixel's footprint in 2D texture space: the texture points seen through the pixel's four
 * corners, corners[k] = {x, y}, in the order (x0, y0), (x1, y0), (x1, y1), (x0, y1) of the
 * pixel, in lattice cells; and the most exact box means (probes) its mean may take, 1 to
 * INOISE_MAX_PROBES. A plain struct: fill it yourself, or with
 * inoise_footprint2_from_corners or inoise_footprint2_from_derivatives.
 */
typedef struct inoise_footprint2 {
    double corners[4][2];
    uint32_t max_probes;
} inoise_footprint2;

/** A footprint in 3D texture space (a surface patch of a solid texture), as inoise_footprint2. */
typedef struct inoise_footprint3 {
    double corners[4][3];
    uint32_t max_probes;
} inoise_footprint3;

";

/// The limits the header defines, from the Rust API's constants.
fn limits() -> String {
    format!(
        "/** The probes a footprint takes unless told otherwise (Rust: Footprint::DEFAULT_MAX_PROBES). */\n\
         #define INOISE_DEFAULT_MAX_PROBES {}\n\
         /** The most probes a footprint can take (Rust: Footprint::MAX_PROBES). */\n\
         #define INOISE_MAX_PROBES {}\n\
         /** The most octaves an fBm can have (Rust: Fbm::MAX_OCTAVES). */\n\
         #define INOISE_MAX_OCTAVES {}\n\n",
        Footprint::<f64, 2>::DEFAULT_MAX_PROBES,
        Footprint::<f64, 2>::MAX_PROBES,
        Fbm::MAX_OCTAVES,
    )
}

/// `text` in ASCII, so that the header is plain C whatever the compiler's source charset.
fn ascii(text: &str) -> String {
    text.replace("±∞", "+-infinity")
        .replace('±', "+-")
        .replace('∞', "infinity")
        .replace('×', "x")
        .replace(['−', '–'], "-")
        .replace('∂', "d")
}

/// Word-wraps `text` (paragraphs separated by blank lines) into comment lines: one line if it
/// fits.
fn comment(text: &str, indent: &str) -> String {
    let text = ascii(text);
    let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
    if !text.contains("\n\n") && indent.len() + flat.len() + 7 <= WIDTH {
        return format!("{indent}/** {flat} */\n");
    }
    let mut out = format!("{indent}/**\n");
    let mut first = true;
    for paragraph in text.split("\n\n") {
        let words: Vec<&str> = paragraph.split_whitespace().collect();
        if words.is_empty() {
            continue;
        }
        if !first {
            out += &format!("{indent} *\n");
        }
        first = false;
        let mut line = String::new();
        for w in words {
            if !line.is_empty() && indent.len() + 3 + line.len() + 1 + w.len() > WIDTH {
                out += &format!("{indent} * {line}\n");
                line.clear();
            }
            if !line.is_empty() {
                line.push(' ');
            }
            line += w;
        }
        out += &format!("{indent} * {line}\n");
    }
    out + &format!("{indent} */\n")
}

/// `type name`, without a space after a `*`.
fn typed(ty: &str, name: &str) -> String {
    if ty.ends_with('*') { format!("{ty}{name}") } else { format!("{ty} {name}") }
}

/// One function's declaration, its arguments on one line or one per line.
fn declaration(d: &Decl) -> String {
    let head = typed(d.ret, d.name);
    let args: Vec<String> = d.args.iter().map(|(n, t)| typed(t, n)).collect();
    let one_line = format!("{head}({});\n", if args.is_empty() { "void".into() } else { args.join(", ") });
    if one_line.len() <= WIDTH {
        return one_line;
    }
    format!("{head}(\n    {});\n", args.join(",\n    "))
}

/// The header, as the file should be.
pub(crate) fn render() -> String {
    let mut h = String::from(PREAMBLE);
    let v = (crate::version::MAJOR, crate::version::MINOR, crate::version::PATCH);
    let _ = write!(
        h,
        "/** The version of this header; inoise_version() gives the library's. */\n\
         #define INOISE_VERSION_MAJOR {}\n#define INOISE_VERSION_MINOR {}\n#define INOISE_VERSION_PATCH {}\n\
         /** MAJOR * 10000 + MINOR * 100 + PATCH. */\n\
         #define INOISE_VERSION (INOISE_VERSION_MAJOR * 10000 + INOISE_VERSION_MINOR * 100 + INOISE_VERSION_PATCH)\n\n\
         #ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n",
        v.0, v.1, v.2
    );
    h += TYPES;
    h += &limits();
    h += "/** The result codes (inoise_result_message gives each one's message). */\nenum inoise_result_code {\n";
    for (name, code, message) in CODES {
        h += &comment(&format!("{}.", capitalised(message.to_str().unwrap_or_default())), "    ");
        h += &format!("    {name} = {},\n", code.0);
    }
    h += "};\n";
    for (title, decls) in SECTIONS {
        h += &format!("\n/* ---- {title} ---- */\n");
        for d in *decls {
            h += "\n";
            h += &comment(&d.doc.join("\n").replace("\n \n", "\n\n"), "");
            h += &declaration(d);
        }
    }
    h += "\n#ifdef __cplusplus\n} /* extern \"C\" */\n#endif\n\n#endif /* INOISE_H */\n";
    h
}

/// `s` with its first letter in upper case.
fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().chain(c).collect()).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    const PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/include/inoise.h");

    /// The checked-in header is the rendering of the exported functions, byte for byte.
    #[test]
    fn the_header_is_up_to_date() {
        let want = render();
        let have = std::fs::read_to_string(PATH).unwrap_or_default();
        if have == want {
            return;
        }
        if std::env::var_os("INOISE_BLESS").is_some() {
            std::fs::write(PATH, &want).unwrap_or_else(|e| panic!("writing {PATH}: {e}"));
            eprintln!("wrote {PATH}");
            return;
        }
        let line = have.lines().zip(want.lines()).position(|(a, b)| a != b).unwrap_or(0);
        panic!(
            "{PATH} is not the header the exports give (first difference at line {}):\n  file: {:?}\n  want: {:?}\n\
             regenerate it with INOISE_BLESS=1 cargo test -p inoise-c header",
            line + 1,
            have.lines().nth(line).unwrap_or(""),
            want.lines().nth(line).unwrap_or("")
        );
    }

    /// Every function of every section is named `inoise_*` once, and documented.
    #[test]
    fn every_declaration_is_named_once_and_documented() {
        let mut names: Vec<&str> = SECTIONS.iter().flat_map(|(_, d)| d.iter().map(|d| d.name)).collect();
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count, "a function is in two sections");
        for (_, decls) in SECTIONS {
            for d in *decls {
                assert!(d.name.starts_with("inoise_"), "{}", d.name);
                assert!(
                    d.doc.iter().map(|l| l.trim().len()).sum::<usize>() > 20,
                    "{} is undocumented",
                    d.name
                );
            }
        }
    }

    /// The structs the header declares have the Rust layout.
    #[test]
    fn footprint_layouts_match_the_header() {
        use crate::footprint::{inoise_footprint2, inoise_footprint3};
        assert_eq!((size_of::<inoise_footprint2>(), align_of::<inoise_footprint2>()), (72, 8));
        assert_eq!(core::mem::offset_of!(inoise_footprint2, max_probes), 64);
        assert_eq!((size_of::<inoise_footprint3>(), align_of::<inoise_footprint3>()), (104, 8));
        assert_eq!(core::mem::offset_of!(inoise_footprint3, max_probes), 96);
    }
}
