//! The result codes: one table gives each code's name, value and message, for the Rust
//! constants, `inoise_result_message` and the header.

use core::ffi::CStr;

use inoise_core::{FbmError, FootprintError, GridError, LengthError, PeriodError, PermutationError};

/// What a fallible function returns: `INOISE_OK` (0) or one of the error codes below. A plain
/// `int32_t` in C, so that any value a caller passes back (to `inoise_result_message`) is
/// defined.
#[allow(non_camel_case_types)]
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct inoise_result(pub i32);

/// The message of a code that is none of the codes.
pub(crate) const UNKNOWN: &CStr = c"unknown inoise_result code";

/// `text`, which ends in its only NUL, as a C string (a test checks that no message is lost).
const fn c_str(text: &'static str) -> &'static CStr {
    match CStr::from_bytes_with_nul(text.as_bytes()) {
        Ok(s) => s,
        Err(_) => UNKNOWN,
    }
}

/// The codes, from one list of names, values and messages: the Rust constants (documented
/// with the message), [`CODES`] for `inoise_result_message` and the header (which writes each
/// message as its code's comment).
macro_rules! codes {
    ($($name:ident = $value:literal, $message:literal;)*) => {
        impl inoise_result {
            $(
                #[doc = concat!("`INOISE_", stringify!($name), "`: ", $message, ".")]
                pub const $name: Self = Self($value);
            )*
        }

        /// Each code: its C name, the code and its message.
        pub(crate) const CODES: &[(&str, inoise_result, &CStr)] =
            &[$((concat!("INOISE_", stringify!($name)), inoise_result::$name, c_str(concat!($message, "\0")))),*];
    };
}

// The numbers in the messages are the Rust API's limits (`Fbm::MAX_OCTAVES`,
// `Footprint::MAX_PROBES`, the period of the lattice); a test checks them.
codes! {
    OK = 0, "success";
    NULL_ARGUMENT = 1, "a handle or pointer argument is NULL";
    MISALIGNED_ARGUMENT = 2, "a pointer argument is not aligned for its type";
    LENGTH_MISMATCH = 3, "an output length does not match the number of elements the inputs give";
    TOO_LARGE = 4, "a count or grid size describes more bytes than an address space holds";
    OVERLAPPING_BUFFERS = 5, "an output buffer overlaps an input or another output";
    INVALID_PERIOD = 6, "a period is 0 or above 256";
    INVALID_PERMUTATION = 7, "the permutation does not hold each of 0..255 exactly once in 256 entries";
    INVALID_FBM = 8, "the fBm parameters are out of range: octaves 1..64, lacunarity finite and positive, gain finite";
    INVALID_GRID_STEP = 9, "a grid step is zero, NaN or infinite";
    INVALID_PROBES = 10, "a footprint's max_probes is 0 or above 64";
    PANIC = 11, "internal error: the library panicked (a bug; please report it)";
}

impl inoise_result {
    /// The static message of this code.
    pub(crate) fn message(self) -> &'static CStr {
        CODES.iter().find(|c| c.1 == self).map_or(UNKNOWN, |c| c.2)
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
    fn codes_are_consecutive_and_each_has_its_own_message() {
        for (i, (name, code, message)) in CODES.iter().enumerate() {
            assert_eq!(usize::try_from(code.0).ok(), Some(i), "{name}: codes are consecutive from 0");
            assert_ne!(*message, UNKNOWN, "{name}: its message has a NUL inside");
            assert!(!message.is_empty(), "{name}");
            assert_eq!(code.message(), *message, "{name}");
            assert_eq!(
                CODES.iter().filter(|c| c.2 == *message).count(),
                1,
                "{name}: its message is another's too"
            );
        }
        assert_eq!(inoise_result::OK.0, 0);
        assert_eq!(CODES.last().map(|c| c.1), Some(inoise_result::PANIC), "INOISE_PANIC is the last code");
        for bad in [-1, 12, i32::MAX, i32::MIN] {
            assert_eq!(inoise_result(bad).message(), UNKNOWN, "{bad}");
        }
    }

    /// The limits the messages state are the Rust API's.
    #[test]
    fn the_messages_state_the_rust_limits() {
        use inoise_core::{Fbm, Footprint, Perlin, REFERENCE_PERMUTATION};
        let text = |r: inoise_result| r.message().to_str().unwrap_or_default();
        let octaves = format!("octaves 1..{}", Fbm::MAX_OCTAVES);
        assert!(text(inoise_result::INVALID_FBM).contains(&octaves), "{octaves}");
        let probes = format!("0 or above {}", Footprint::<f64, 2>::MAX_PROBES);
        assert!(text(inoise_result::INVALID_PROBES).contains(&probes), "{probes}");
        // The largest period is the lattice's own, the permutation's length.
        let lattice = REFERENCE_PERMUTATION.len();
        assert!(text(inoise_result::INVALID_PERIOD).ends_with(&format!("above {lattice}")));
        assert!(text(inoise_result::INVALID_PERMUTATION).contains(&format!("in {lattice} entries")));
        let largest = u16::try_from(lattice).unwrap_or(0);
        assert!(Perlin::improved().with_period([largest; 4]).is_ok());
        assert!(Perlin::improved().with_period([largest + 1, 1, 1, 1]).is_err());
    }
}
