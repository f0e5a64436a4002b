//! inoise for shaders: the noise of [`inoise`](https://docs.rs/inoise), its exact mean over a
//! box, their derivatives, fBm and its box means, as WGSL source ([`WGSL`]) with GLSL
//! ([`GLSL_450`], [`GLSL_ES300`]) and HLSL ([`HLSL`]) generated from it, and the uniform
//! buffers a field and an fBm are read from ([`FieldBuffer`], [`FbmBuffer`]).
//!
//! The shaders compute in `f32`: points, fBm and the boxes of a cell or so on plain fields
//! give the bits of [`inoise_core::Single`] where the shader compiler keeps the operations as
//! written (no fused multiply-add); everywhere they are within the bounds docs/GPU.md derives
//! and the conformance suite checks on a software GPU.
//!
//! ```
//! use inoise_gpu::{FieldBuffer, WGSL};
//! let field = FieldBuffer::new(&inoise_core::Perlin::improved());
//! assert_eq!(field.bytes().len(), FieldBuffer::SIZE);
//! assert!(WGSL.contains("fn inoise_mean2(lo: vec2<f32>, hi: vec2<f32>) -> f32"));
//! ```
#![no_std]
#![forbid(unsafe_code)]

extern crate alloc;

use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;

use inoise_core::gradients::{grad2, grad3};
use inoise_core::{Fade, Fbm, Perlin};

/// The WGSL source: structs `InoiseField` and `InoiseFbm`, their uniforms `inoise_field`
/// (`@group(0) @binding(0)`) and `inoise_fbm` (`@binding(1)`), and the functions
/// `inoise_noise2`, `inoise_mean2`, `inoise_fbm2`, `inoise_ifbm2`, their `_deriv` forms and
/// the 3D ones. [`wgsl_at`] moves the bindings.
pub const WGSL: &str = include_str!("../shaders/inoise.wgsl");

/// GLSL 4.50 core, generated from [`WGSL`] by naga: the same functions, with naga's names
/// (a trailing `_` where the WGSL name ends in a digit: `inoise_mean2_`), the uniforms as
/// blocks at bindings 0 and 1.
pub const GLSL_450: &str = include_str!("../shaders/generated/inoise.450.glsl");

/// GLSL ES 3.00 (WebGL 2), generated as [`GLSL_450`] is.
pub const GLSL_ES300: &str = include_str!("../shaders/generated/inoise.es300.glsl");

/// HLSL (shader model 5.0), generated as [`GLSL_450`] is; the uniforms as `cbuffer`s at
/// `b0` and `b1`.
pub const HLSL: &str = include_str!("../shaders/generated/inoise.hlsl");

/// [`WGSL`] with its two uniforms at `@group(group)`, bindings `field` and `fbm`.
///
/// ```
/// let src = inoise_gpu::wgsl_at(2, 0, 1);
/// assert!(src.contains("@group(2) @binding(0) var<uniform> inoise_field"));
/// ```
#[must_use]
pub fn wgsl_at(group: u32, field: u32, fbm: u32) -> String {
    WGSL.replace(
        "@group(0) @binding(0) var<uniform> inoise_field",
        &alloc::format!("@group({group}) @binding({field}) var<uniform> inoise_field"),
    )
    .replace(
        "@group(0) @binding(1) var<uniform> inoise_fbm",
        &alloc::format!("@group({group}) @binding({fbm}) var<uniform> inoise_fbm"),
    )
}

/// The uniform buffer `InoiseField` of a field: its permutation, the prefix sums of its 2D
/// and 3D gradients along the permutation, its period and its fade, in the layout of the
/// shaders' struct (std140 and WGSL's uniform layout agree on it), little-endian.
///
/// ```
/// use inoise_core::Perlin;
/// use inoise_gpu::FieldBuffer;
/// let b = FieldBuffer::new(&Perlin::improved().with_period([8, 16]).unwrap());
/// let bytes = b.bytes();
/// // The permutation's first entry, then the period after the prefix sums.
/// assert_eq!(u32::from_le_bytes(bytes[0..4].try_into().unwrap()), 151);
/// let at = FieldBuffer::PERIOD_OFFSET;
/// assert_eq!(u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()), 8);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FieldBuffer {
    bytes: Vec<u8>,
}

impl FieldBuffer {
    /// The buffer's size in bytes.
    pub const SIZE: usize = 64 * 16 + 2 * 257 * 16 + 32;
    /// Where the period (four `u32`) starts.
    pub const PERIOD_OFFSET: usize = 64 * 16 + 2 * 257 * 16;

    /// The buffer of `field`. Its period on axes 0 to 2 is the shaders'; 256 is the plain
    /// field.
    #[must_use]
    pub fn new(field: &Perlin) -> Self {
        let mut bytes = Vec::with_capacity(Self::SIZE);
        let perm = field.permutation();
        for &p in perm {
            bytes.extend_from_slice(&u32::from(p).to_le_bytes());
        }
        // Prefix sums: exact (components are multiples of ½, sums at most 256 in magnitude).
        let mut sum2 = [0.0f32; 2];
        let mut sum3 = [0.0f32; 3];
        let mut prefix2 = Vec::with_capacity(257 * 16);
        let mut prefix3 = Vec::with_capacity(257 * 16);
        for k in 0..=256usize {
            for c in [sum2[0], sum2[1], 0.0, 0.0] {
                prefix2.extend_from_slice(&c.to_le_bytes());
            }
            for c in [sum3[0], sum3[1], sum3[2], 0.0] {
                prefix3.extend_from_slice(&c.to_le_bytes());
            }
            if let Some(&h) = perm.get(k) {
                #[allow(clippy::cast_possible_truncation)] // ±1, ±½, 0: exact in f32
                {
                    let (g2, g3) = (grad2(h), grad3(h));
                    sum2 = [sum2[0] + g2[0] as f32, sum2[1] + g2[1] as f32];
                    sum3 = [sum3[0] + g3[0] as f32, sum3[1] + g3[1] as f32, sum3[2] + g3[2] as f32];
                }
            }
        }
        bytes.extend_from_slice(&prefix2);
        bytes.extend_from_slice(&prefix3);
        for p in field.period() {
            bytes.extend_from_slice(&u32::from(p).to_le_bytes());
        }
        let fade: u32 = match field.fade() {
            Fade::Quintic => 0,
            Fade::Cubic => 1,
        };
        for w in [fade, 0, 0, 0] {
            bytes.extend_from_slice(&w.to_le_bytes());
        }
        Self { bytes }
    }

    /// The bytes to upload.
    #[must_use]
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }
}

/// Why an fBm has no [`FbmBuffer`].
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 20, 2.0, 0.5).unwrap();
/// let err = inoise_gpu::FbmBuffer::new(&f).unwrap_err();
/// assert_eq!(err.to_string(), "the shaders take 1 to 16 octaves, not 20");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GpuError {
    /// More octaves than [`FbmBuffer::MAX_OCTAVES`].
    Octaves(u32),
}

impl fmt::Display for GpuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Octaves(n) => {
                write!(f, "the shaders take 1 to {} octaves, not {n}", FbmBuffer::MAX_OCTAVES)
            }
        }
    }
}

impl core::error::Error for GpuError {}

/// The uniform buffer `InoiseFbm` of an fBm: per octave its frequency, amplitude and shift
/// (the CPU's `f64` values rounded to `f32`, as [`inoise_core::SingleFbm`] takes them) and the
/// period of its field. The field itself is the [`FieldBuffer`] of [`Fbm::noise`].
///
/// ```
/// use inoise_core::{Fbm, Perlin};
/// let f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;
/// let b = inoise_gpu::FbmBuffer::new(&f)?;
/// assert_eq!(b.bytes().len(), inoise_gpu::FbmBuffer::SIZE);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FbmBuffer {
    bytes: Vec<u8>,
}

impl FbmBuffer {
    /// The most octaves the shaders sum.
    pub const MAX_OCTAVES: u32 = 16;
    /// The buffer's size in bytes.
    pub const SIZE: usize = 16 + 16 * 48;

    /// The buffer of `fbm`.
    ///
    /// # Errors
    /// [`GpuError::Octaves`] for more than [`FbmBuffer::MAX_OCTAVES`] octaves.
    pub fn new(fbm: &Fbm) -> Result<Self, GpuError> {
        let count = fbm.octave_count();
        if count > Self::MAX_OCTAVES {
            return Err(GpuError::Octaves(count));
        }
        let mut bytes = Vec::with_capacity(Self::SIZE);
        for w in [count, 0, 0, 0] {
            bytes.extend_from_slice(&w.to_le_bytes());
        }
        for o in fbm.octaves() {
            #[allow(clippy::cast_possible_truncation)] // rounded to f32 on purpose
            let shift = o.shift::<3>().map(|s| s as f32);
            for s in [shift[0], shift[1], shift[2], 0.0] {
                bytes.extend_from_slice(&s.to_le_bytes());
            }
            let period = o.period();
            for p in [period[0], period[1], period[2], period[3]] {
                bytes.extend_from_slice(&u32::from(p).to_le_bytes());
            }
            #[allow(clippy::cast_possible_truncation)]
            for v in [o.frequency as f32, o.amplitude as f32, 0.0, 0.0] {
                bytes.extend_from_slice(&v.to_le_bytes());
            }
        }
        bytes.resize(Self::SIZE, 0);
        Ok(Self { bytes })
    }

    /// The bytes to upload.
    #[must_use]
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }
}
