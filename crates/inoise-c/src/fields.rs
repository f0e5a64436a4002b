//! The handles (`inoise_perlin`, `inoise_fbm`), their constructors and free functions, the
//! result messages, the version and the SIMD backend.

use core::ffi::c_char;

use inoise_core::{Fbm, Perlin};

use crate::ffi::{Handle, buffer, exports, put, slice, status};
use crate::result::inoise_result;

/// A noise field (C: `inoise_perlin`, opaque): a permutation, a fade curve and a period per
/// axis. Immutable once made, so one handle may be used from any number of threads at once.
#[allow(non_camel_case_types)]
pub struct inoise_perlin(pub(crate) Perlin);

/// An fBm over a field (C: `inoise_fbm`, opaque): octaves, lacunarity, gain. Immutable and
/// shareable between threads, as `inoise_perlin`.
#[allow(non_camel_case_types)]
pub struct inoise_fbm(pub(crate) Fbm);

/// The handles `inoise_perlin_improved` and `inoise_perlin_classic` return: shared, never
/// allocated, so those calls cannot fail and freeing them does nothing.
static IMPROVED: inoise_perlin = inoise_perlin(Perlin::improved());
static CLASSIC: inoise_perlin = inoise_perlin(Perlin::classic());

/// A new handle on the heap, as C's pointer.
fn boxed<T>(value: T) -> *mut T {
    Box::into_raw(Box::new(value))
}

/// Whether `p` is one of the two static handles.
fn is_static(p: *const inoise_perlin) -> bool {
    core::ptr::eq(p, &raw const IMPROVED) || core::ptr::eq(p, &raw const CLASSIC)
}

exports! { FIELDS;
    /// Ken Perlin's reference field with the quintic fade: `inoise_noise3` of it is his
    /// `ImprovedNoise` (2002). A shared handle, never NULL; freeing it is allowed and does
    /// nothing.
    fn inoise_perlin_improved() -> *mut inoise_perlin {
        (&raw const IMPROVED).cast_mut()
    }

    /// Perlin's reference permutation with the cubic fade of his original (1985) noise. A
    /// shared handle, never NULL; freeing it is allowed and does nothing.
    fn inoise_perlin_classic() -> *mut inoise_perlin {
        (&raw const CLASSIC).cast_mut()
    }

    /// The reference permutation shuffled by `seed` (SplitMix64 and Fisher–Yates, specified in
    /// the Rust docs of `Perlin::seeded`: the same field on every platform), quintic fade.
    /// Never NULL: nothing in it can fail (an allocation failure aborts, as in Rust), so the
    /// panic boundary's NULL has no path here. Free it with `inoise_perlin_free`.
    fn inoise_perlin_seeded(seed: u64) -> *mut inoise_perlin {
        boxed(inoise_perlin(Perlin::seeded(seed)))
    }

    /// A field on your own permutation, quintic fade: `table` holds `len` bytes, which must be
    /// each of 0..255 exactly once (so `len` is 256). On success `*out` is the new handle (free
    /// it with `inoise_perlin_free`).
    ///
    /// Errors: `INOISE_NULL_ARGUMENT` (`out` NULL, or `table` NULL with a nonzero `len`),
    /// `INOISE_MISALIGNED_ARGUMENT` (`out` not aligned for a pointer), `INOISE_TOO_LARGE`
    /// (`len` above `PTRDIFF_MAX`, or `table + len` past the end of the address space),
    /// `INOISE_INVALID_PERMUTATION` (not a permutation of 0..255, which any `len` but 256 is);
    /// `*out` is then left as it was.
    fn inoise_perlin_from_permutation(table: *const u8, len: usize, out: *mut *mut inoise_perlin) -> inoise_result {
        status(|| {
            buffer(table, len)?;
            crate::ffi::pointer(out)?;
            // SAFETY: `buffer` checked the pointer; the caller's `table` holds `len` bytes.
            let perm = Perlin::from_permutation(unsafe { slice(table, len) })?;
            // SAFETY: `out` is not NULL and aligned; the caller passes a writable pointer.
            unsafe { put(out, boxed(inoise_perlin(perm))) };
            Ok(())
        })
    }

    /// `field` made periodic: axis 0 (x) repeats every `px` lattice cells, axis 1 (y) every
    /// `py`, and so on, each in 1..256 (256 is the plain field's own period; as RenderMan's
    /// `pnoise`, the lattice index is taken modulo the period before hashing). Every function
    /// inherits the period; box means stay exact at any size. On success `*out` is a new
    /// handle (free it with `inoise_perlin_free`); `field` is unchanged.
    ///
    /// Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT` (`field` or `out`),
    /// `INOISE_INVALID_PERIOD` (a period 0 or above 256); `*out` is then left as it was.
    fn inoise_perlin_with_period(
        field: *const inoise_perlin,
        px: u16,
        py: u16,
        pz: u16,
        pw: u16,
        out: *mut *mut inoise_perlin,
    ) -> inoise_result {
        status(|| {
            // SAFETY: the caller passes NULL or a live handle.
            let field = unsafe { inoise_perlin::get(field) }?;
            crate::ffi::pointer(out)?;
            let periodic = field.with_period([px, py, pz, pw])?;
            // SAFETY: `out` is not NULL and aligned; the caller passes a writable pointer.
            unsafe { put(out, boxed(inoise_perlin(periodic))) };
            Ok(())
        })
    }

    /// Frees a field handle. NULL, and the shared handles of `inoise_perlin_improved` and
    /// `inoise_perlin_classic`, are ignored. Handles made from this one (`inoise_fbm_new`,
    /// `inoise_perlin_with_period`) hold their own copy and stay valid.
    fn inoise_perlin_free(field: *mut inoise_perlin) -> () {
        if !field.is_null() && !is_static(field) {
            // SAFETY: the caller passes a handle this library allocated and has not freed.
            drop(unsafe { Box::from_raw(field) });
        }
    }

    /// fBm over `field`: `fbm(p) = sum over i < octaves of gain^i * noise(lacunarity^i * p + i * s)`
    /// with a fixed per-axis shift `s` (the Rust docs of `Fbm`). `octaves` in 1 to
    /// `INOISE_MAX_OCTAVES`, `lacunarity` finite and positive, `gain` finite. On success `*out`
    /// is the new handle (free it with `inoise_fbm_free`); it holds a copy of the field, which
    /// may be freed.
    ///
    /// Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT` (`field` or `out`),
    /// `INOISE_INVALID_FBM`; `*out` is then left as it was.
    fn inoise_fbm_new(
        field: *const inoise_perlin,
        octaves: u32,
        lacunarity: f64,
        gain: f64,
        out: *mut *mut inoise_fbm,
    ) -> inoise_result {
        status(|| {
            // SAFETY: the caller passes NULL or a live handle.
            let field = unsafe { inoise_perlin::get(field) }?;
            crate::ffi::pointer(out)?;
            let fbm = Fbm::new(*field, octaves, lacunarity, gain)?;
            // SAFETY: `out` is not NULL and aligned; the caller passes a writable pointer.
            unsafe { put(out, boxed(inoise_fbm(fbm))) };
            Ok(())
        })
    }

    /// Frees an fBm handle; NULL is ignored.
    fn inoise_fbm_free(fbm: *mut inoise_fbm) -> () {
        if !fbm.is_null() {
            // SAFETY: the caller passes a handle this library allocated and has not freed.
            drop(unsafe { Box::from_raw(fbm) });
        }
    }
}

exports! { MISC;
    /// A static, NUL-terminated English message for `result` (never NULL; a value that is no
    /// code gives "unknown inoise_result code"). Do not free it.
    fn inoise_result_message(result: inoise_result) -> *const c_char {
        result.message().as_ptr()
    }

    /// The library's version as `INOISE_VERSION` spells it:
    /// `major * 10000 + minor * 100 + patch`. Compare it with the header's `INOISE_VERSION` to
    /// check that the header and the library you linked are the same release.
    fn inoise_version() -> u32 {
        crate::version::NUMBER
    }

    /// The library's version as a static string, `"MAJOR.MINOR.PATCH"`.
    fn inoise_version_string() -> *const c_char {
        crate::version::STRING.as_ptr()
    }

    /// The SIMD backend the batch and grid functions run on in this process, as a static
    /// string: `"avx512vbmi"`, `"avx2"`, `"neon"`, `"simd128"` or `"scalar"`. Detected once per
    /// process; the environment variable `INOISE_SIMD` (one of those names) overrides it
    /// where the CPU supports that backend. Every backend gives the same bits.
    fn inoise_simd_backend() -> *const c_char {
        match inoise_simd::Backend::active() {
            inoise_simd::Backend::Scalar => c"scalar".as_ptr(),
            inoise_simd::Backend::Avx2 => c"avx2".as_ptr(),
            inoise_simd::Backend::Avx512Vbmi => c"avx512vbmi".as_ptr(),
            inoise_simd::Backend::Neon => c"neon".as_ptr(),
            inoise_simd::Backend::Simd128 => c"simd128".as_ptr(),
        }
    }
}
