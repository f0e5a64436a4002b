//! Which kernels run: the backends, their detection, the `INOISE_SIMD` override, and the one
//! place a job is sent to a backend.

use core::fmt;
use core::str::FromStr;
use core::sync::atomic::{AtomicU8, Ordering};

use inoise_core::kernel::Simd;

#[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
use crate::arch::neon::Neon;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use crate::arch::wasm::Simd128;
#[cfg(target_arch = "x86_64")]
use crate::arch::{avx2::Avx2, avx512::Avx512Vbmi};

/// A set of batch kernels for one instruction set. Every backend gives the scalar core's
/// results bit for bit; they differ only in speed.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::Backend;
/// let b = Backend::detected();
/// assert!(b.is_supported() && Backend::Scalar.is_supported());
/// assert_eq!(b.to_string().parse::<Backend>(), Ok(b));
/// println!("batches run on {}", Backend::active());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Backend {
    /// The scalar core, element by element: every CPU.
    Scalar,
    /// x86-64 with AVX2 (Intel Haswell, AMD Zen and later): blocks of 32, 4 `f64` lanes.
    Avx2,
    /// x86-64 with AVX-512 F, BW and VBMI (Intel Ice Lake, AMD Zen 4 and later): blocks of 64,
    /// 8 `f64` lanes.
    Avx512Vbmi,
    /// aarch64 NEON: blocks of 16, 2 `f64` lanes.
    Neon,
    /// wasm32 with `simd128` enabled at compile time: blocks of 16, 2 `f64` lanes.
    Simd128,
}

/// The name [`Backend`] was asked for is none of `scalar`, `avx2`, `avx512vbmi`, `neon`,
/// `simd128`.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// assert!("sse9".parse::<inoise::simd::Backend>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct UnknownBackend;

impl fmt::Display for UnknownBackend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("unknown SIMD backend (expected scalar, avx2, avx512vbmi, neon or simd128)")
    }
}

impl core::error::Error for UnknownBackend {}

/// [`Batch::with_backend`](crate::Batch::with_backend) was asked for a backend this CPU (or
/// this build) cannot run; holds it.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{Backend, Batch};
/// let n = inoise::Perlin::improved();
/// for b in Backend::ALL {
///     assert_eq!(Batch::with_backend(&n, b).is_ok(), b.is_supported());
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Unsupported(pub Backend);

impl fmt::Display for Unsupported {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the {} SIMD backend is not supported on this CPU or build", self.0)
    }
}

impl core::error::Error for Unsupported {}

impl Backend {
    /// Every backend, in order of preference from last to first.
    pub const ALL: [Self; 5] = [Self::Scalar, Self::Avx2, Self::Avx512Vbmi, Self::Neon, Self::Simd128];

    /// The name, as [`Display`](fmt::Display) writes it and `INOISE_SIMD` takes it.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// assert_eq!(inoise::simd::Backend::Avx512Vbmi.name(), "avx512vbmi");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Scalar => "scalar",
            Self::Avx2 => "avx2",
            Self::Avx512Vbmi => "avx512vbmi",
            Self::Neon => "neon",
            Self::Simd128 => "simd128",
        }
    }

    /// Whether this CPU and build can run the backend: detected at run time with the `std`
    /// feature (x86-64), fixed at compile time otherwise and on aarch64 and wasm32.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// assert!(inoise::simd::Backend::Scalar.is_supported());
    /// ```
    #[must_use]
    pub fn is_supported(self) -> bool {
        match self {
            Self::Scalar => true,
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => Avx2::new().is_some(),
            #[cfg(target_arch = "x86_64")]
            Self::Avx512Vbmi => Avx512Vbmi::new().is_some(),
            #[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
            Self::Neon => Neon::new().is_some(),
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            Self::Simd128 => Simd128::new().is_some(),
            #[allow(unreachable_patterns)]
            _ => false,
        }
    }

    /// The fastest backend this CPU supports.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// assert!(inoise::simd::Backend::detected().is_supported());
    /// ```
    #[must_use]
    pub fn detected() -> Self {
        [Self::Avx512Vbmi, Self::Avx2, Self::Neon, Self::Simd128]
            .into_iter()
            .find(|b| b.is_supported())
            .unwrap_or(Self::Scalar)
    }

    /// The backend the batch functions use in this process: the one the environment variable
    /// `INOISE_SIMD` names if this CPU supports it (with the `std` feature), else
    /// [`Backend::detected`]. Chosen on first use and kept.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// let b = inoise::simd::Backend::active();
    /// assert!(b.is_supported());
    /// assert_eq!(b, inoise::simd::Backend::active());
    /// ```
    #[must_use]
    pub fn active() -> Self {
        static ACTIVE: AtomicU8 = AtomicU8::new(u8::MAX);
        if let Some(&b) = Self::ALL.get(usize::from(ACTIVE.load(Ordering::Relaxed))) {
            return b;
        }
        let chosen = Self::from_env().filter(|b| b.is_supported()).unwrap_or_else(Self::detected);
        #[allow(clippy::cast_possible_truncation)]
        let index = Self::ALL.iter().position(|&b| b == chosen).unwrap_or(0) as u8;
        ACTIVE.store(index, Ordering::Relaxed);
        chosen
    }

    #[cfg(feature = "std")]
    fn from_env() -> Option<Self> {
        std::env::var("INOISE_SIMD").ok()?.trim().parse().ok()
    }

    #[cfg(not(feature = "std"))]
    fn from_env() -> Option<Self> {
        None
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Backend {
    type Err = UnknownBackend;

    /// A backend by its [`name`](Backend::name), ignoring ASCII case.
    fn from_str(s: &str) -> Result<Self, UnknownBackend> {
        Self::ALL.into_iter().find(|b| b.name().eq_ignore_ascii_case(s)).ok_or(UnknownBackend)
    }
}

/// A batch to run on whichever backend [`dispatch`] picks.
pub(crate) trait Batchable {
    /// On backend `s`.
    fn on<S: Simd>(self, s: S);
    /// On the scalar core.
    fn on_scalar(self);
}

/// Runs `batch` on `backend`, or on the scalar core if this CPU lacks it.
#[inline]
pub(crate) fn dispatch<B: Batchable>(backend: Backend, batch: B) {
    match backend {
        #[cfg(target_arch = "x86_64")]
        Backend::Avx512Vbmi => {
            if let Some(s) = Avx512Vbmi::new() {
                return batch.on(s);
            }
        }
        #[cfg(target_arch = "x86_64")]
        Backend::Avx2 => {
            if let Some(s) = Avx2::new() {
                return batch.on(s);
            }
        }
        #[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
        Backend::Neon => {
            if let Some(s) = Neon::new() {
                return batch.on(s);
            }
        }
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        Backend::Simd128 => {
            if let Some(s) = Simd128::new() {
                return batch.on(s);
            }
        }
        _ => {}
    }
    batch.on_scalar();
}
