//! The result codes: one table gives each code's name, value and message, for the Rust
//! constants, `inoise_result_message` and the header.

use inoise_core::{FbmError, FootprintError, GridError, LengthError, PeriodError, PermutationError};

/// What a fallible function returns: `INOISE_OK` (0) or one of the error codes below. A plain
/// `int32_t` in C, so that any value a caller passes back (to `inoise_result_message`) is
/// defined.
#[allow(non_camel_case_types)]
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct inoise_result(pub i32);

/// Each code: its C name, value and message (the message is also its header comment).
#[cfg_attr(not(test), allow(dead_code))]
pub(crate) const CODES: &[(&str, i32, &str)] = &[
    ("INOISE_OK", 0, "success"),
    ("INOISE_NULL_ARGUMENT", 1, "a handle or pointer argument is NULL"),
    ("INOISE_MISALIGNED_ARGUMENT", 2, "a pointer argument is not aligned for its type"),
    ("INOISE_LENGTH_MISMATCH", 3, "an output length does not match the number of elements the inputs give"),
    ("INOISE_TOO_LARGE", 4, "a count or grid size describes more bytes than an address space holds"),
    ("INOISE_OVERLAPPING_BUFFERS", 5, "an output buffer overlaps an input or another output"),
    ("INOISE_INVALID_PERIOD", 6, "a period is 0 or above 256"),
    (
        "INOISE_INVALID_PERMUTATION",
        7,
        "the permutation does not hold each of 0..255 exactly once in 256 entries",
    ),
    (
        "INOISE_INVALID_FBM",
        8,
        "the fBm parameters are out of range: octaves 1..64, lacunarity finite and positive, gain finite",
    ),
    ("INOISE_INVALID_GRID_STEP", 9, "a grid step is zero, NaN or infinite"),
    ("INOISE_INVALID_PROBES", 10, "a footprint's max_probes is 0 or above 64"),
    ("INOISE_PANIC", 11, "internal error: the library panicked (a bug; please report it)"),
];

/// The message of a code that is none of the above.
pub(crate) const UNKNOWN: &core::ffi::CStr = c"unknown inoise_result code";

/// The messages as C strings, in the order of [`CODES`] (checked by a test).
pub(crate) const MESSAGES: &[&core::ffi::CStr] = &[
    c"success",
    c"a handle or pointer argument is NULL",
    c"a pointer argument is not aligned for its type",
    c"an output length does not match the number of elements the inputs give",
    c"a count or grid size describes more bytes than an address space holds",
    c"an output buffer overlaps an input or another output",
    c"a period is 0 or above 256",
    c"the permutation does not hold each of 0..255 exactly once in 256 entries",
    c"the fBm parameters are out of range: octaves 1..64, lacunarity finite and positive, gain finite",
    c"a grid step is zero, NaN or infinite",
    c"a footprint's max_probes is 0 or above 64",
    c"internal error: the library panicked (a bug; please report it)",
];

impl inoise_result {
    /// Success.
    pub const OK: Self = Self(0);
    /// A handle or pointer argument is NULL.
    pub const NULL_ARGUMENT: Self = Self(1);
    /// A pointer argument is not aligned for its type.
    pub const MISALIGNED_ARGUMENT: Self = Self(2);
    /// An output length does not match the number of elements the inputs give.
    pub const LENGTH_MISMATCH: Self = Self(3);
    /// A count or grid size describes more bytes than an address space holds.
    pub const TOO_LARGE: Self = Self(4);
    /// An output buffer overlaps an input or another output.
    pub const OVERLAPPING_BUFFERS: Self = Self(5);
    /// A period is 0 or above 256.
    pub const INVALID_PERIOD: Self = Self(6);
    /// The permutation is not one of `0..=255`.
    pub const INVALID_PERMUTATION: Self = Self(7);
    /// fBm parameters out of range.
    pub const INVALID_FBM: Self = Self(8);
    /// A grid step is zero, NaN or infinite.
    pub const INVALID_GRID_STEP: Self = Self(9);
    /// A footprint's `max_probes` is out of range.
    pub const INVALID_PROBES: Self = Self(10);
    /// The library panicked; the panic boundary turned it into this code.
    pub const PANIC: Self = Self(11);

    /// The static message of this code.
    pub(crate) fn message(self) -> &'static core::ffi::CStr {
        usize::try_from(self.0).ok().and_then(|i| MESSAGES.get(i)).copied().unwrap_or(UNKNOWN)
    }
}

impl From<LengthError> for inoise_result {
    fn from(_: LengthError) -> Self {
        Self::LENGTH_MISMATCH
    }
}

impl From<GridError> for inoise_result {
    fn from(e: GridError) -> Self {
        match e {
            GridError::ZeroStep(_) | GridError::NonFiniteStep(_) => Self::INVALID_GRID_STEP,
            GridError::TooLarge => Self::TOO_LARGE,
            GridError::OutputLength { .. } => Self::LENGTH_MISMATCH,
        }
    }
}

impl From<PeriodError> for inoise_result {
    fn from(_: PeriodError) -> Self {
        Self::INVALID_PERIOD
    }
}

impl From<PermutationError> for inoise_result {
    fn from(_: PermutationError) -> Self {
        Self::INVALID_PERMUTATION
    }
}

impl From<FbmError> for inoise_result {
    fn from(_: FbmError) -> Self {
        Self::INVALID_FBM
    }
}

impl From<FootprintError> for inoise_result {
    fn from(_: FootprintError) -> Self {
        Self::INVALID_PROBES
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_messages_and_constants_agree() {
        assert_eq!(CODES.len(), MESSAGES.len());
        for (i, ((name, value, message), c)) in CODES.iter().zip(MESSAGES).enumerate() {
            assert_eq!(usize::try_from(*value).ok(), Some(i), "{name}: codes are consecutive from 0");
            assert_eq!(c.to_str().ok(), Some(*message), "{name}");
            assert_eq!(inoise_result(*value).message(), *c, "{name}");
        }
        let named = [
            inoise_result::OK,
            inoise_result::NULL_ARGUMENT,
            inoise_result::MISALIGNED_ARGUMENT,
            inoise_result::LENGTH_MISMATCH,
            inoise_result::TOO_LARGE,
            inoise_result::OVERLAPPING_BUFFERS,
            inoise_result::INVALID_PERIOD,
            inoise_result::INVALID_PERMUTATION,
            inoise_result::INVALID_FBM,
            inoise_result::INVALID_GRID_STEP,
            inoise_result::INVALID_PROBES,
            inoise_result::PANIC,
        ];
        assert_eq!(named.map(|r| r.0).to_vec(), CODES.iter().map(|c| c.1).collect::<Vec<_>>());
        for bad in [-1, 12, i32::MAX, i32::MIN] {
            assert_eq!(inoise_result(bad).message(), UNKNOWN, "{bad}");
        }
    }
}
