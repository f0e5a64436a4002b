//! Value stability and cross-platform determinism of the scalar core: a digest (FNV-1a over
//! the result bits) of every function on fixed inputs, pinned. The same digest must come out
//! on every platform; CI runs this file on x86-64 and, under qemu, on aarch64 (and on wasm32
//! where it can), so a platform-dependent result anywhere in the core shows up as a mismatch.
//! A change of the pinned value is a change of the noise's outputs: see CHANGELOG.md.

use inoise::{Fade, Fbm, Perlin};

/// FNV-1a, 64 bits (Fowler, Noll, Vo; the published offset basis and prime).
struct Fnv(u64);

impl Fnv {
    fn add(&mut self, v: f64) {
        // Every NaN counts as one value: which NaN an operation returns differs by platform
        // (x86's default NaN is negative, ARM's positive) and is not part of the contract.
        let bits = if v.is_nan() { 0x7ff8_0000_0000_0000 } else { v.to_bits() };
        for byte in bits.to_le_bytes() {
            self.0 ^= u64::from(byte);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

impl Fnv {
    /// `noise1..4` at `l` and `inoise1..4` over `[l, u]`, in that order.
    fn add_points_and_means(&mut self, n: &Perlin, l: [f64; 4], u: [f64; 4]) {
        self.add(n.noise1(l[0]));
        self.add(n.noise2([l[0], l[1]]));
        self.add(n.noise3([l[0], l[1], l[2]]));
        self.add(n.noise4(l));
        self.add(n.inoise1(l[0], u[0]));
        self.add(n.inoise2([l[0], l[1]], [u[0], u[1]]));
        self.add(n.inoise3([l[0], l[1], l[2]], [u[0], u[1], u[2]]));
        self.add(n.inoise4(l, u));
    }
}

/// The inputs: a seeded LCG's high bits mapped to assorted scales, plus special values.
fn inputs(count: usize) -> Vec<([f64; 4], [f64; 4])> {
    let mut state = 0x853c_49e6_748f_ea9b_u64;
    let mut next = move || {
        state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / 9_007_199_254_740_992.0
    };
    let special = [0.0, -0.0, 1.0, -1e-300, 255.5, 2_251_799_813_685_248.0, 1e300, f64::NAN, f64::INFINITY];
    (0..count)
        .map(|i| {
            let scale = [1.0, 10.0, 300.0, 1e6, 1e15][i % 5];
            let lo: [f64; 4] = core::array::from_fn(|e| {
                if (i + e) % 97 < special.len() { special[(i + e) % 97] } else { (next() - 0.5) * scale }
            });
            let width = [0.0, 0.3, 1.4, 7.0, 300.0][(i / 5) % 5];
            let hi: [f64; 4] = core::array::from_fn(|e| lo[e] + next() * width);
            (lo, hi)
        })
        .collect()
}

fn digest() -> u64 {
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    let cases = inputs(3000);
    for n in
        [Perlin::improved(), Perlin::classic(), Perlin::seeded(42).with_fade(Fade::Cubic), Perlin::seeded(7)]
    {
        for (lo, hi) in &cases {
            let (l, u) = (*lo, *hi);
            h.add_points_and_means(&n, l, u);
            let (l32, u32) = (l.map(|x| x as f32), u.map(|x| x as f32));
            h.add(f64::from(n.noise3([l32[0], l32[1], l32[2]])));
            h.add(f64::from(n.inoise2([l32[0], l32[1]], [u32[0], u32[1]])));
        }
    }
    let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5).expect("valid fBm");
    for (lo, hi) in cases.iter().take(500) {
        h.add(f.fbm3([lo[0], lo[1], lo[2]]));
        h.add(f.ifbm2([lo[0], lo[1]], [hi[0], hi[1]]));
    }
    h.0
}

/// The same for periodic fields (their own evaluators: corners hashed mod the period, the
/// per-axis sums with folded periods) and a tiling fBm with growing octave periods.
fn periodic_digest() -> u64 {
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    let cases = inputs(1500);
    let fields = [
        Perlin::improved().with_period([7, 16, 100, 255]),
        Perlin::seeded(42).with_fade(Fade::Cubic).with_period([1, 2, 3, 5]),
    ];
    for n in fields.into_iter().map(|f| f.expect("valid periods")) {
        for (lo, hi) in &cases {
            let (l, u) = (*lo, *hi);
            h.add_points_and_means(&n, l, u);
            let (v, g) = n.noise3_deriv([l[0], l[1], l[2]]);
            h.add(v);
            g.into_iter().for_each(|x| h.add(x));
        }
    }
    let tile = Perlin::improved().with_period([8, 8, 256, 256]).expect("valid periods");
    let f = Fbm::new(tile, 6, 2.0, 0.5).expect("valid fBm");
    for (lo, hi) in cases.iter().take(300) {
        h.add(f.fbm2([lo[0], lo[1]]));
        h.add(f.ifbm2([lo[0], lo[1]], [hi[0], hi[1]]));
    }
    h.0
}

#[test]
fn periodic_fields_give_the_pinned_bits_on_every_platform() {
    let got = periodic_digest();
    assert_eq!(
        got, PINNED_PERIODIC,
        "digest {got:#018x}, pinned {PINNED_PERIODIC:#018x}: periodic outputs changed"
    );
}

/// The digest of [`periodic_digest`] as of this release (x86-64; aarch64 and wasm32 in CI).
const PINNED_PERIODIC: u64 = 0x3e5f_91aa_bf9c_7414;

#[test]
fn the_scalar_core_gives_the_pinned_bits_on_every_platform() {
    let got = digest();
    assert_eq!(got, PINNED, "digest {got:#018x}, pinned {PINNED:#018x}: the scalar core's outputs changed");
}

/// The digest of [`digest`] as of this release (x86-64, aarch64 under qemu and wasm32 agree).
const PINNED: u64 = 0x7cb0_1234_189e_7c11;
