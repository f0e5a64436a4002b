//! What every exported function shares: the panic boundary, the checks that turn C pointers
//! into references and slices, and each Rust type's C spelling, from which the header is
//! written.

use core::ffi::c_char;
use core::ops::Range;
use core::panic::AssertUnwindSafe;

use inoise_core::{Fbm, Perlin};

use crate::footprint::{inoise_footprint2, inoise_footprint3};
use crate::result::inoise_result;

/// The value an exported function returns if its body panicked.
pub(crate) trait OnPanic {
    fn on_panic() -> Self;
}

impl OnPanic for f64 {
    fn on_panic() -> Self {
        Self::NAN
    }
}

impl OnPanic for f32 {
    fn on_panic() -> Self {
        Self::NAN
    }
}

impl OnPanic for u32 {
    fn on_panic() -> Self {
        0
    }
}

impl OnPanic for () {
    fn on_panic() -> Self {}
}

impl OnPanic for inoise_result {
    fn on_panic() -> Self {
        Self::PANIC
    }
}

impl OnPanic for *const c_char {
    fn on_panic() -> Self {
        inoise_result::PANIC.message().as_ptr()
    }
}

impl<T> OnPanic for *mut T {
    fn on_panic() -> Self {
        core::ptr::null_mut()
    }
}

/// The panic boundary: `f`'s value, or [`OnPanic::on_panic`] if it panicked, so that no
/// unwinding reaches C. The library has no panic path; this is the guarantee if it had one.
pub(crate) fn guard<R: OnPanic>(f: impl FnOnce() -> R) -> R {
    std::panic::catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| R::on_panic())
}

/// `Ok` as `INOISE_OK`, an error as its code: the bodies of the fallible functions use `?`.
pub(crate) fn status(f: impl FnOnce() -> Result<(), inoise_result>) -> inoise_result {
    match f() {
        Ok(()) => inoise_result::OK,
        Err(e) => e,
    }
}

/// The C spelling of a type, as the header writes it.
pub(crate) trait CType {
    const C: &'static str;
}

macro_rules! c_types {
    ($($t:ty => $c:literal),* $(,)?) => {
        $(impl CType for $t { const C: &'static str = $c; })*
    };
}

c_types!(
    () => "void",
    f64 => "double",
    f32 => "float",
    usize => "size_t",
    u16 => "uint16_t",
    u32 => "uint32_t",
    u64 => "uint64_t",
    inoise_result => "inoise_result",
    *const f64 => "const double *",
    *mut f64 => "double *",
    *const f32 => "const float *",
    *mut f32 => "float *",
    *const u8 => "const uint8_t *",
    *const c_char => "const char *",
    *const crate::fields::inoise_perlin => "const inoise_perlin *",
    *mut crate::fields::inoise_perlin => "inoise_perlin *",
    *mut *mut crate::fields::inoise_perlin => "inoise_perlin **",
    *const crate::fields::inoise_fbm => "const inoise_fbm *",
    *mut crate::fields::inoise_fbm => "inoise_fbm *",
    *mut *mut crate::fields::inoise_fbm => "inoise_fbm **",
    *const inoise_footprint2 => "const inoise_footprint2 *",
    *mut inoise_footprint2 => "inoise_footprint2 *",
    *const inoise_footprint3 => "const inoise_footprint3 *",
    *mut inoise_footprint3 => "inoise_footprint3 *",
);

/// One exported function as the header declares it.
#[cfg_attr(not(test), allow(dead_code))]
pub(crate) struct Decl {
    pub name: &'static str,
    pub ret: &'static str,
    pub args: &'static [(&'static str, &'static str)],
    /// The doc comment, one string per `///` line (or a generated one with newlines).
    pub doc: &'static [&'static str],
}

/// Exports each function (`#[no_mangle] extern "C"`, its body behind the panic boundary)
/// and lists it in the table `$table` for the header.
macro_rules! exports {
    ($table:ident; $(
        $(#[doc = $doc:expr])*
        fn $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty $body:block
    )*) => {
        $(
            $(#[doc = $doc])*
            #[doc = ""]
            #[doc = "# Safety"]
            #[doc = ""]
            #[doc = "Each pointer argument is NULL or valid for what `include/inoise.h` says this function reads and writes."]
            #[unsafe(no_mangle)]
            #[allow(clippy::unused_unit)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                $crate::ffi::guard(move || $body)
            }
        )*

        /// The declarations of this module's exported functions, for the header.
        #[cfg_attr(not(test), allow(dead_code))]
        pub(crate) const $table: &[$crate::ffi::Decl] = &[$(
            $crate::ffi::Decl {
                name: stringify!($name),
                ret: <$ret as $crate::ffi::CType>::C,
                args: &[$((stringify!($arg), <$ty as $crate::ffi::CType>::C)),*],
                doc: &[$($doc),*],
            }
        ),*];
    };
}
pub(crate) use exports;

/// A handle type: the opaque C struct around a field.
pub(crate) trait Handle {
    /// The field behind the handle.
    type Field;
    /// The field behind `handle`.
    ///
    /// # Safety
    /// `handle` is NULL or a live handle this library returned.
    unsafe fn get<'a>(handle: *const Self) -> Result<&'a Self::Field, inoise_result>;
}

impl Handle for crate::fields::inoise_perlin {
    type Field = Perlin;
    unsafe fn get<'a>(handle: *const Self) -> Result<&'a Perlin, inoise_result> {
        pointer(handle)?;
        // SAFETY: not NULL, aligned, and (the caller's contract) a live handle, never written
        // after creation.
        Ok(unsafe { &(*handle).0 })
    }
}

impl Handle for crate::fields::inoise_fbm {
    type Field = Fbm;
    unsafe fn get<'a>(handle: *const Self) -> Result<&'a Fbm, inoise_result> {
        pointer(handle)?;
        // SAFETY: as for `inoise_perlin`.
        Ok(unsafe { &(*handle).0 })
    }
}

/// `p` is not NULL and is aligned for `T`.
pub(crate) fn pointer<T>(p: *const T) -> Result<(), inoise_result> {
    if p.is_null() {
        Err(inoise_result::NULL_ARGUMENT)
    } else if !p.is_aligned() {
        Err(inoise_result::MISALIGNED_ARGUMENT)
    } else {
        Ok(())
    }
}

/// The address range of `len` elements of `T` at `p`, after the checks every buffer gets:
/// aligned, at most `isize::MAX` bytes, not wrapping around the address space, and not NULL
/// unless `len` is 0. An empty buffer may be NULL, as most C APIs allow (the `data()` of an
/// empty `std::vector` is NULL); it is the empty range `0..0`, which overlaps nothing.
pub(crate) fn buffer<T>(p: *const T, len: usize) -> Result<Range<usize>, inoise_result> {
    if p.is_null() && len == 0 {
        return Ok(0..0);
    }
    pointer(p)?;
    let bytes = len
        .checked_mul(size_of::<T>())
        .filter(|&b| isize::try_from(b).is_ok())
        .ok_or(inoise_result::TOO_LARGE)?;
    let start = p.addr();
    let end = start.checked_add(bytes).ok_or(inoise_result::TOO_LARGE)?;
    Ok(start..end)
}

/// No output range overlaps an input range or another output range (empty ranges overlap
/// nothing): what Rust's `&` and `&mut` need of the slices made from them.
pub(crate) fn disjoint(outputs: &[&Range<usize>], inputs: &[&Range<usize>]) -> Result<(), inoise_result> {
    let meets = |a: &Range<usize>, b: &Range<usize>| {
        !a.is_empty() && !b.is_empty() && a.start < b.end && b.start < a.end
    };
    for (i, o) in outputs.iter().enumerate() {
        let others = outputs.iter().skip(i + 1).chain(inputs);
        if others.into_iter().any(|r| meets(o, r)) {
            return Err(inoise_result::OVERLAPPING_BUFFERS);
        }
    }
    Ok(())
}

/// The error of a case that the checks before it exclude. Were it reached, it would be a
/// bug of this library, so it is reported as one (the internal-error code), never as a
/// caller's error such as a length mismatch.
pub(crate) const BUG: inoise_result = inoise_result::PANIC;

/// An element of a float buffer: `f32`, `f64`, or an array of them (a point or a gradient),
/// laid out as `D` consecutive `Scalar`s with the alignment of one. Every bit pattern is a
/// value of each of these types, which [`slice_mut`] relies on.
pub(crate) trait Elem: Copy {
    /// `f32` or `f64`.
    type Scalar;
    /// The number of scalars in one element.
    const D: usize;
}

impl Elem for f64 {
    type Scalar = f64;
    const D: usize = 1;
}

impl Elem for f32 {
    type Scalar = f32;
    const D: usize = 1;
}

impl<T: Elem<Scalar = T>, const N: usize> Elem for [T; N] {
    type Scalar = T;
    const D: usize = N;
}

/// `grads_len` scalars as elements of `E`: a length that is not a whole number of elements
/// cannot match.
pub(crate) fn elements<E: Elem>(grads_len: usize) -> Result<usize, inoise_result> {
    if grads_len.is_multiple_of(E::D) { Ok(grads_len / E::D) } else { Err(inoise_result::LENGTH_MISMATCH) }
}

/// The slice of `len` elements at `p`: an input.
///
/// # Safety
/// `buffer(p, len)` succeeded, the caller's buffer holds `len` initialised elements, and no
/// output slice overlaps it (`disjoint`).
pub(crate) unsafe fn slice<'a, T>(p: *const T, len: usize) -> &'a [T] {
    if p.is_null() {
        // `buffer` accepts NULL only with a length of 0.
        return &[];
    }
    // SAFETY: the caller's contract above: not NULL, aligned, `len` initialised elements
    // within one allocation of at most `isize::MAX` bytes, not written during the call.
    unsafe { core::slice::from_raw_parts(p, len) }
}

/// The mutable slice of `len` elements at `p`: an output, which the caller's C code may have
/// left uninitialised (a `malloc`'d buffer).
///
/// # Safety
/// `buffer(p, len)` succeeded; the `len` elements are writable and exclusively this call's
/// while it runs (no other slice overlaps them, `disjoint`, and by the header's contract no
/// other thread touches them); and the slice is given only to the Rust functions of
/// `inoise_core` and `inoise_simd`, which write every element before any read of it and never
/// read an element they have not written.
///
/// The elements need not be initialised (nothing zeroes them first): `E` is [`Elem`], whose
/// types have no invalid bit patterns, and nothing reads an element before writing it. Whether a `&mut [f64]` to uninitialised memory is
/// itself undefined behaviour is, under the current Rust reference, not yet decided; Miri
/// accepts it, and it is the contract users of `std::io::Read` rely on when they pass it
/// uninitialised byte buffers.
pub(crate) unsafe fn slice_mut<'a, E: Elem>(p: *mut E, len: usize) -> &'a mut [E] {
    if p.is_null() {
        // `buffer` accepts NULL only with a length of 0.
        return &mut [];
    }
    // SAFETY: the caller's contract above.
    unsafe { core::slice::from_raw_parts_mut(p, len) }
}

/// Writes `value` to `*p`, which `pointer(p)` (or `buffer(p, 1)`) accepted.
///
/// # Safety
/// `p` is valid for a write of `T`.
pub(crate) unsafe fn put<T>(p: *mut T, value: T) {
    // SAFETY: the caller's contract above; a raw write, so `p` may alias anything the
    // function has already read.
    unsafe { p.write(value) }
}

/// `f()`'s value written to `*value` and its gradient to `grad[0..D]`, after checking both
/// (each against the other and against `inputs`): nothing is written on an error.
///
/// # Safety
/// `value` and `grad` are NULL or writable for one `T` and for `D` of them.
pub(crate) unsafe fn put_slope<T, const D: usize>(
    value: *mut T,
    grad: *mut T,
    inputs: &[&Range<usize>],
    f: impl FnOnce() -> (T, [T; D]),
) -> Result<(), inoise_result> {
    disjoint(&[&buffer(value, 1)?, &buffer(grad, D)?], inputs)?;
    let (v, g) = f();
    // SAFETY: checked (not NULL, aligned, apart); the caller's `value` holds one `T` and
    // `grad` `D`, and `[T; D]` is `D` consecutive `T`.
    unsafe {
        put(value, v);
        put(grad.cast::<[T; D]>(), g);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buffers_are_checked_before_they_become_slices() {
        let data = [0.0f64; 8];
        let p = data.as_ptr();
        assert_eq!(buffer(p, 8), Ok(p.addr()..p.addr() + 64));
        assert_eq!(buffer(core::ptr::null::<f64>(), 0), Ok(0..0), "an empty buffer may be NULL");
        assert_eq!(buffer(core::ptr::null::<f64>(), 1), Err(inoise_result::NULL_ARGUMENT));
        assert_eq!(disjoint(&[&(0..0)], &[&(0..0)]), Ok(()), "two NULL buffers overlap nothing");
        // SAFETY: `buffer` accepted them (NULL with a length of 0).
        let (empty, empty_mut) =
            unsafe { (slice(core::ptr::null::<f64>(), 0), slice_mut(core::ptr::null_mut::<[f32; 2]>(), 0)) };
        assert!(empty.is_empty() && empty_mut.is_empty());
        assert_eq!(
            buffer(p.cast::<u8>().wrapping_add(1).cast::<f64>(), 1),
            Err(inoise_result::MISALIGNED_ARGUMENT)
        );
        assert_eq!(buffer(p, usize::MAX / 4), Err(inoise_result::TOO_LARGE));
        assert_eq!(buffer(p, (isize::MAX as usize) / 8 + 1), Err(inoise_result::TOO_LARGE));
        let (a, b, c) = (0..16, 8..24, 16..32);
        assert_eq!(disjoint(&[&a], &[&c]), Ok(()));
        assert_eq!(disjoint(&[&a], &[&b]), Err(inoise_result::OVERLAPPING_BUFFERS));
        assert_eq!(disjoint(&[&a, &b], &[]), Err(inoise_result::OVERLAPPING_BUFFERS));
        assert_eq!(disjoint(&[&(8..8)], &[&a]), Ok(()), "an empty range overlaps nothing");
        assert_eq!(disjoint(&[], &[&a, &b]), Ok(()), "inputs may overlap each other");
    }

    /// A panic inside an exported function's body comes out as the type's panic value.
    #[test]
    fn the_panic_boundary_turns_a_panic_into_its_code() {
        // The same boundary the `exports!` functions use, around a body that panics; the
        // default hook would print the panic, which is expected here.
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let code = guard(|| -> inoise_result { panic!("a test of the boundary") });
        let value = guard(|| -> f64 { panic!("a test of the boundary") });
        let value32 = guard(|| -> f32 { panic!("a test of the boundary") });
        let handle = guard(|| -> *mut crate::fields::inoise_perlin { panic!("a test of the boundary") });
        let text = guard(|| -> *const c_char { panic!("a test of the boundary") });
        std::panic::set_hook(hook);
        assert_eq!(code, inoise_result::PANIC);
        assert!(value.is_nan() && value32.is_nan());
        assert!(handle.is_null());
        assert_eq!(text, inoise_result::PANIC.message().as_ptr());
        assert_eq!(guard(|| 2.5f64), 2.5, "no panic, the body's value");
    }
}
