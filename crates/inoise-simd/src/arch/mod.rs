//! The backends: one module per instruction set, each a token type implementing
//! [`inoise_core::kernel::Simd`]. All of this crate's `unsafe` code is here.

/// `impl $trait for $t` for each `($trait, $method, $op)`: `Self($wrap!($op(self.0, o.0)))`,
/// where `$wrap` is the backend's macro that calls its intrinsics (and states why it may).
#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "aarch64", target_feature = "neon"),
    all(target_arch = "wasm32", target_feature = "simd128")
))]
macro_rules! binary_ops {
    ($t:ident, $wrap:ident: $(($tr:ident, $f:ident, $op:ident)),+ $(,)?) => {
        $(
            impl core::ops::$tr for $t {
                type Output = Self;
                #[inline(always)]
                fn $f(self, o: Self) -> Self {
                    Self($wrap!($op(self.0, o.0)))
                }
            }
        )+
    };
}

/// The 256-entry lookup of the x86 backends without a byte permute across 256 entries
/// (`vpshufb` looks up 16 entries per 128-bit lane; see `avx2.rs`): the low and high chains
/// over the 16 XOR-chained rows of `$table` ([`xor_rows`]) at index `$i`, for the caller to
/// blend on bit 7 of the index. `$shuffle`, `$sub`, `$xor` are the register width's byte
/// shuffle, subtraction and XOR, `$sixteen` every byte 16, `$wrap` the backend's intrinsic
/// macro.
#[cfg(target_arch = "x86_64")]
macro_rules! xor_chain_lookup {
    ($wrap:ident, $table:expr, $i:expr, $sixteen:expr, $shuffle:ident, $sub:ident, $xor:ident) => {{
        let (table, sixteen) = ($table, $sixteen);
        let mut index = $i;
        let mut low = $wrap!($shuffle(table[0], index));
        for row in &table[1..8] {
            index = $wrap!($sub(index, sixteen));
            low = $wrap!($xor(low, $shuffle(*row, index)));
        }
        index = $wrap!($sub(index, sixteen));
        let mut high = $wrap!($shuffle(table[8], index));
        for row in &table[9..] {
            index = $wrap!($sub(index, sixteen));
            high = $wrap!($xor(high, $shuffle(*row, index)));
        }
        (low, high)
    }};
}

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2;
#[cfg(target_arch = "x86_64")]
pub(crate) mod avx512;
#[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
pub(crate) mod neon;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(crate) mod wasm;

/// The permutation cut into 16 rows of 16, each row XOR the one before it except rows 0 and
/// 8: the `vpshufb` tables of the AVX2 lookup (see `avx2.rs`).
#[cfg(target_arch = "x86_64")]
pub(crate) fn xor_rows(table: &[u8; 256]) -> [[u8; 16]; 16] {
    let mut rows = [[0u8; 16]; 16];
    for (row, src) in rows.iter_mut().zip(table.chunks_exact(16)) {
        row.copy_from_slice(src);
    }
    // From the end, so the rows XORed in are still the originals.
    for k in (1..16).rev() {
        if k != 8 {
            let prev = rows[k - 1];
            for (b, p) in rows[k].iter_mut().zip(prev) {
                *b ^= p;
            }
        }
    }
    rows
}

#[cfg(test)]
mod tests {
    use inoise_core::kernel::{Job, Simd};
    use inoise_core::testing::{LaneError, check_lanes, check_scalar_hashes};

    /// [`check_lanes`] as a job, so it runs with the backend's instructions enabled.
    struct Check;

    impl<S: Simd> Job<S> for Check {
        type Output = Result<(), LaneError>;
        fn run(self, s: S) -> Result<(), LaneError> {
            check_lanes(s)?;
            check_scalar_hashes(s)
        }
    }

    fn check<S: Simd>(name: &str, token: Option<S>, ran: &mut std::vec::Vec<std::string::String>) {
        if let Some(t) = token {
            if let Err(e) = t.run(Check) {
                panic!("{name}: {e}");
            }
            ran.push(name.into());
        }
    }

    /// Every operation of every backend this CPU runs, lane by lane against the scalar
    /// operation (a lookup of all 256 bytes, every gradient component, the byte order of
    /// `low_bytes`, `sign(−0.0)`, NaN comparisons): a wrong operation shows here by name,
    /// not only as a wrong noise value. And the point kernel with the hashes on the scalar
    /// core against the vector chain's, on each backend.
    #[test]
    fn every_backend_op_matches_the_scalar_op() {
        let mut ran = std::vec::Vec::new();
        #[cfg(target_arch = "x86_64")]
        {
            check("avx2", super::avx2::Avx2::new(), &mut ran);
            #[cfg(feature = "lanes")]
            check("avx2 on blocks of 8", super::avx2::Avx2Eight::new(), &mut ran);
            check("avx512 without vbmi", super::avx512::Avx512::<false>::new(), &mut ran);
            check("avx512vbmi", super::avx512::Avx512::<true>::new(), &mut ran);
        }
        #[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
        check("neon", super::neon::Neon::new(), &mut ran);
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        check("simd128", super::wasm::Simd128::new(), &mut ran);
        std::println!("lane check ran on: scalar (core), {}", ran.join(", "));
        assert_eq!(check_lanes(inoise_core::kernel::Scalar), Ok(()));
        assert_eq!(check_scalar_hashes(inoise_core::kernel::Scalar), Ok(()));
    }
}
