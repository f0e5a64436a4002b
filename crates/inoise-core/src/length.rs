//! The error of a call whose slices do not match: the batch functions of `inoise-simd` and
//! every binding built on them return it instead of panicking.

use core::fmt;

/// A slice passed to a batch call does not have the length the call needs: the batch
/// functions check every slice before they write anything, so on this error no output was
/// touched.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::LengthError;
/// let err = LengthError { argument: "out", expected: 4, found: 3 };
/// assert_eq!(err.to_string(), "`out` has 3 elements, expected 4 (one per input element)");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LengthError {
    /// The parameter whose slice has the wrong length (`"hi"`, `"out"`, `"values"`, `"grads"`).
    pub argument: &'static str,
    /// The length it needs: the number of input elements (points, boxes or footprints).
    pub expected: usize,
    /// The length it has.
    pub found: usize,
}

impl LengthError {
    /// `Ok` if `found == expected`, else the error for `argument`.
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// use inoise::LengthError;
    /// assert!(LengthError::check("out", 2, 2).is_ok());
    /// assert_eq!(LengthError::check("hi", 2, 5), Err(LengthError { argument: "hi", expected: 2, found: 5 }));
    /// ```
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ.
    pub const fn check(argument: &'static str, expected: usize, found: usize) -> Result<(), Self> {
        if expected == found { Ok(()) } else { Err(Self { argument, expected, found }) }
    }
}

impl fmt::Display for LengthError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "`{}` has {} elements, expected {} (one per input element)",
            self.argument, self.found, self.expected
        )
    }
}

impl core::error::Error for LengthError {}
