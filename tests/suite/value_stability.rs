//! Value stability and cross-platform determinism of the scalar core: digests (FNV-1a over
//! the result bits) of every function on fixed inputs, pinned. The same digests must come out
//! on every platform; CI runs this file on x86-64 and, under qemu, on aarch64 (and on wasm32
//! where it can), so a platform-dependent result anywhere in the core shows up as a mismatch.
//!
//! Two kinds of pin:
//!
//! - **Fine** ([`PINNED`], [`PINNED_PERIODIC`], [`PINNED_DERIV`], [`PINNED_TEXELS`],
//!   [`PINNED_SINGLE`], [`PINNED_SINGLE_BOX`]): every bit of every result.
//!   A change is a change of the noise's outputs, if only in the last bits (a new evaluation
//!   order within the accuracy contract may do that in a minor release): re-pinning one needs
//!   a CHANGELOG.md entry naming the new digest spelled as here, `0x` and four underscored
//!   groups of four lowercase hex digits (`0x7cb0_1234_189e_7c11`), which
//!   [`the_changelog_names_every_pinned_digest`] checks (for the coarse digest too).
//! - **Coarse** ([`PINNED_COARSE`]): values rounded to multiples of 1e-9 on a dyadic grid of
//!   inputs. It must never change: last-bit changes leave it alone, so a change means the
//!   field itself changed (permutation, gradients, fade, hashing, periods, octave rule), which
//!   is a breaking change (README, "Value stability").

use inoise::{Fade, Fbm, Grid, Perlin};

/// FNV-1a, 64 bits (Fowler, Noll, Vo; the published offset basis and prime).
struct Fnv(u64);

impl Fnv {
    const BASIS: u64 = 0xcbf2_9ce4_8422_2325;

    fn new() -> Self {
        Fnv(Self::BASIS)
    }

    fn add_u64(&mut self, bits: u64) {
        for byte in bits.to_le_bytes() {
            self.0 ^= u64::from(byte);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// Where the results go: their bits ([`Fnv`]) or their coarse values ([`Coarse`]).
trait Sink {
    fn add(&mut self, v: f64);

    fn add_all(&mut self, g: impl IntoIterator<Item = f64>) {
        g.into_iter().for_each(|x| self.add(x));
    }
}

impl Sink for Fnv {
    fn add(&mut self, v: f64) {
        // Every NaN counts as one value: which NaN an operation returns differs by platform
        // (x86's default NaN is negative, ARM's positive) and is not part of the contract.
        self.add_u64(if v.is_nan() { 0x7ff8_0000_0000_0000 } else { v.to_bits() });
    }
}

/// `noise1..4` at `l` and `inoise1..4` over `[l, u]`, in that order.
fn add_points_and_means(h: &mut impl Sink, n: &Perlin, l: [f64; 4], u: [f64; 4]) {
    h.add(n.noise1(l[0]));
    h.add(n.noise2([l[0], l[1]]));
    h.add(n.noise3([l[0], l[1], l[2]]));
    h.add(n.noise4(l));
    h.add(n.inoise1(l[0], u[0]));
    h.add(n.inoise2([l[0], l[1]], [u[0], u[1]]));
    h.add(n.inoise3([l[0], l[1], l[2]], [u[0], u[1], u[2]]));
    h.add(n.inoise4(l, u));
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
    let mut h = Fnv::new();
    let cases = inputs(3000);
    for n in
        [Perlin::improved(), Perlin::classic(), Perlin::seeded(42).with_fade(Fade::Cubic), Perlin::seeded(7)]
    {
        for (lo, hi) in &cases {
            let (l, u) = (*lo, *hi);
            add_points_and_means(&mut h, &n, l, u);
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
    let mut h = Fnv::new();
    let cases = inputs(1500);
    let fields = [
        Perlin::improved().with_period([7, 16, 100, 255]),
        Perlin::seeded(42).with_fade(Fade::Cubic).with_period([1, 2, 3, 5]),
    ];
    for n in fields.into_iter().map(|f| f.expect("valid periods")) {
        for (lo, hi) in &cases {
            let (l, u) = (*lo, *hi);
            add_points_and_means(&mut h, &n, l, u);
            let (v, g) = n.noise3_deriv([l[0], l[1], l[2]]);
            h.add(v);
            h.add_all(g);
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

/// The derivatives, every bit: `noise1_deriv..noise4_deriv` at the inputs' lower corners and
/// `inoise1_deriv..inoise4_deriv` over their boxes (value, then gradient), for plain fields,
/// `f32` too, a periodic field, and the fBm derivatives (`fbm1_deriv..fbm4_deriv`,
/// `ifbm1_deriv..ifbm4_deriv`) of a plain and a tiling fBm.
fn deriv_digest() -> u64 {
    fn add_derivs(h: &mut Fnv, n: &Perlin, l: [f64; 4], u: [f64; 4]) {
        let (v, d) = n.noise1_deriv(l[0]);
        h.add_all([v, d]);
        let (v, g) = n.noise2_deriv([l[0], l[1]]);
        h.add(v);
        h.add_all(g);
        let (v, g) = n.noise3_deriv([l[0], l[1], l[2]]);
        h.add(v);
        h.add_all(g);
        let (v, g) = n.noise4_deriv(l);
        h.add(v);
        h.add_all(g);
        let (v, d) = n.inoise1_deriv(l[0], u[0]);
        h.add_all([v, d]);
        let (v, g) = n.inoise2_deriv([l[0], l[1]], [u[0], u[1]]);
        h.add(v);
        h.add_all(g);
        let (v, g) = n.inoise3_deriv([l[0], l[1], l[2]], [u[0], u[1], u[2]]);
        h.add(v);
        h.add_all(g);
        let (v, g) = n.inoise4_deriv(l, u);
        h.add(v);
        h.add_all(g);
    }
    let mut h = Fnv::new();
    let cases = inputs(800);
    for n in
        [Perlin::improved(), Perlin::classic(), Perlin::seeded(42).with_fade(Fade::Cubic), Perlin::seeded(7)]
    {
        for (lo, hi) in &cases {
            add_derivs(&mut h, &n, *lo, *hi);
            let (l32, u32) = (lo.map(|x| x as f32), hi.map(|x| x as f32));
            let (v, g) = n.noise3_deriv([l32[0], l32[1], l32[2]]);
            h.add(f64::from(v));
            h.add_all(g.map(f64::from));
            let (v, g) = n.inoise2_deriv([l32[0], l32[1]], [u32[0], u32[1]]);
            h.add(f64::from(v));
            h.add_all(g.map(f64::from));
        }
    }
    let periodic = Perlin::improved().with_period([7, 16, 100, 255]).expect("valid periods");
    for (lo, hi) in cases.iter().take(300) {
        add_derivs(&mut h, &periodic, *lo, *hi);
    }
    let tile = Perlin::improved().with_period([8, 8, 256, 256]).expect("valid periods");
    for f in [Fbm::new(Perlin::improved(), 6, 2.0, 0.5), Fbm::new(tile, 4, 2.0, 0.5)] {
        let f = f.expect("valid fBm");
        for (l, u) in cases.iter().take(200) {
            let (v, d) = f.fbm1_deriv(l[0]);
            h.add_all([v, d]);
            let (v, g) = f.fbm2_deriv([l[0], l[1]]);
            h.add(v);
            h.add_all(g);
            let (v, g) = f.fbm3_deriv([l[0], l[1], l[2]]);
            h.add(v);
            h.add_all(g);
            let (v, g) = f.fbm4_deriv(*l);
            h.add(v);
            h.add_all(g);
            let (v, d) = f.ifbm1_deriv(l[0], u[0]);
            h.add_all([v, d]);
            let (v, g) = f.ifbm2_deriv([l[0], l[1]], [u[0], u[1]]);
            h.add(v);
            h.add_all(g);
            let (v, g) = f.ifbm3_deriv([l[0], l[1], l[2]], [u[0], u[1], u[2]]);
            h.add(v);
            h.add_all(g);
            let (v, g) = f.ifbm4_deriv(*l, *u);
            h.add(v);
            h.add_all(g);
        }
    }
    h.0
}

/// The coarse digest's sink: each value `v` as the integer `round(v·1e9 + φ)`, that is
/// rounded to a multiple of 1e-9 with the rounding boundaries at `(k + ½ − φ)·1e-9`, and the
/// smallest distance of a value to a boundary seen. The offset `φ` ([`COARSE_OFFSET`]) keeps
/// the boundaries off the values the dyadic inputs give exactly: plain rounding (`φ = 0`) has
/// a boundary at every odd multiple of 2⁻¹⁰ (`2⁻¹⁰·1e9 = 5⁹/2`), values that `noise1` and
/// `noise2` take at many sixteenths, and at values like `51/5120` that `inoise1` takes over
/// widths of 5/16 (found so); such a value computed a last bit differently rounds the other
/// way.
struct Coarse {
    h: Fnv,
    margin: f64,
}

/// `(√5 − 1)/2`: no short binary or small-denominator fraction is near it.
const COARSE_OFFSET: f64 = 0.618_033_988_749_894_9;

impl Sink for Coarse {
    fn add(&mut self, v: f64) {
        // |v| < 6 (the fBm's bound), so |t| < 2³³ and its two roundings are at most 2⁻¹⁹ each
        // (2e-15 in units of `v`); `t − k` is exact (Sterbenz).
        let t = v * 1e9 + COARSE_OFFSET;
        let k = t.round();
        let margin = (0.5 - (t - k).abs()) * 1e-9;
        // NaN or ±∞ (none occurs) gives a NaN margin, which fails the margin check.
        self.margin = if margin.is_nan() { f64::NEG_INFINITY } else { self.margin.min(margin) };
        self.h.add_u64(k as i64 as u64);
    }
}

/// How many inputs each of [`COARSE_SEEDS`] gives.
const COARSE_BLOCK: usize = 16;

/// The LCG seeds of the coarse inputs, one per block of [`COARSE_BLOCK`]: each the first seed
/// (counting from 0, then from the previous one's successor) whose inputs keep every value the
/// coarse digest rounds at least 2e-12 from a rounding boundary (about one in five inputs has
/// a value nearer one).
const COARSE_SEEDS: [u64; 8] = [53, 99, 168, 205, 219, 317, 371, 401];

/// One block of coarse inputs: boxes with corners on the 1/16 grid, lower corners in cells
/// −1024 to 1023 per axis, widths 0 to 40/16 per axis (points, boxes within a cell and boxes
/// over a few cells), every coordinate exact in `f32` and `f64`.
fn coarse_inputs(seed: u64) -> Vec<([f64; 4], [f64; 4])> {
    let mut state = seed;
    let mut next = move |n: u64| {
        state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        ((state >> 33) % n) as f64
    };
    (0..COARSE_BLOCK)
        .map(|_| {
            let lo: [f64; 4] = core::array::from_fn(|_| next(2048) - 1024.0 + next(16) / 16.0);
            let hi: [f64; 4] = core::array::from_fn(|e| lo[e] + next(41) / 16.0);
            (lo, hi)
        })
        .collect()
}

/// Values rounded to multiples of 1e-9 ([`Coarse`]) of `noise1..4` and `inoise1..4` for
/// four plain fields (both permutations, a seeded one with either fade) and two periodic
/// ones, and of `fbm1..4`, `ifbm1..4` of a plain fBm and `fbm2..3`, `ifbm2..3` of a tiling
/// one, on [`coarse_inputs`]; with the smallest margin to a rounding boundary.
///
/// On these inputs (boxes of a few cells, coordinates below 2¹¹) the values agree with an
/// independent reference (`inoise_props::reference`: the definition for points, quadrature
/// for means) to 2e-16 for points and 1.1e-14 for means, and each is at least 2e-12 from a
/// boundary ([`COARSE_SEEDS`]). So any evaluation within 1e-12 of the current values (the
/// accuracy contract's bound for box means) rounds every value the same way and keeps the
/// margin at least 1e-12, which the test checks too: no last-bit change can move this digest.
/// A change of the field moves most values by far more than 1e-9.
fn coarse_digest() -> (u64, f64) {
    let mut c = Coarse { h: Fnv::new(), margin: f64::INFINITY };
    let coarse = CoarseFields::new();
    for (l, u) in COARSE_SEEDS.into_iter().flat_map(coarse_inputs) {
        coarse.add(&mut c, l, u);
    }
    (c.h.0, c.margin)
}

/// The fields of [`coarse_digest`].
struct CoarseFields {
    fields: [Perlin; 6],
    fbm: Fbm,
    tiling: Fbm,
}

impl CoarseFields {
    fn new() -> Self {
        let periodic = |n: Perlin, p| n.with_period(p).expect("valid periods");
        let fields = [
            Perlin::improved(),
            Perlin::classic(),
            Perlin::seeded(42).with_fade(Fade::Cubic),
            Perlin::seeded(7),
            periodic(Perlin::improved(), [7, 16, 100, 255]),
            periodic(Perlin::seeded(42).with_fade(Fade::Cubic), [1, 2, 3, 5]),
        ];
        let fbm = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).expect("valid fBm");
        let tile = periodic(Perlin::improved(), [8, 8, 256, 256]);
        let tiling = Fbm::new(tile, 4, 2.0, 0.5).expect("valid fBm");
        CoarseFields { fields, fbm, tiling }
    }

    /// The values of one input, in order: each field's points and means, then the fBms'.
    fn add(&self, c: &mut Coarse, l: [f64; 4], u: [f64; 4]) {
        for n in &self.fields {
            add_points_and_means(c, n, l, u);
        }
        let (f, t) = (&self.fbm, &self.tiling);
        c.add(f.fbm1(l[0]));
        c.add(f.fbm2([l[0], l[1]]));
        c.add(f.fbm3([l[0], l[1], l[2]]));
        c.add(f.fbm4(l));
        c.add(f.ifbm1(l[0], u[0]));
        c.add(f.ifbm2([l[0], l[1]], [u[0], u[1]]));
        c.add(f.ifbm3([l[0], l[1], l[2]], [u[0], u[1], u[2]]));
        c.add(f.ifbm4(l, u));
        c.add(t.fbm2([l[0], l[1]]));
        c.add(t.fbm3([l[0], l[1], l[2]]));
        c.add(t.ifbm2([l[0], l[1]], [u[0], u[1]]));
        c.add(t.ifbm3([l[0], l[1], l[2]], [u[0], u[1], u[2]]));
    }
}

/// A digest as this file and CHANGELOG.md spell it: `0x` and four groups of four hex digits
/// separated by underscores (`0x7cb0_1234_189e_7c11`).
fn spelled(digest: u64) -> String {
    let hex = format!("{digest:016x}");
    format!("0x{}_{}_{}_{}", &hex[..4], &hex[4..8], &hex[8..12], &hex[12..])
}

/// What a failing fine digest says.
fn fine_mismatch(what: &str, got: u64, pinned: u64) -> String {
    format!(
        "digest {}, pinned {}: {what} changed. If that is intended (a new evaluation order \
         within the accuracy contract), re-pin it and add a CHANGELOG.md entry naming the new \
         digest (the_changelog_names_every_pinned_digest checks it); if the coarse digest \
         changed too, the field itself changed.",
        spelled(got),
        spelled(pinned)
    )
}

#[test]
fn periodic_fields_give_the_pinned_bits_on_every_platform() {
    let got = periodic_digest();
    assert_eq!(got, PINNED_PERIODIC, "{}", fine_mismatch("periodic outputs", got, PINNED_PERIODIC));
}

/// The digest of [`periodic_digest`] as of this release (x86-64; aarch64 and wasm32 in CI).
const PINNED_PERIODIC: u64 = 0x3e5f_91aa_bf9c_7414;

#[test]
fn the_scalar_core_gives_the_pinned_bits_on_every_platform() {
    let got = digest();
    assert_eq!(got, PINNED, "{}", fine_mismatch("the scalar core's outputs", got, PINNED));
}

/// The digest of [`digest`] as of this release (x86-64, aarch64 under qemu and wasm32 agree).
const PINNED: u64 = 0x7cb0_1234_189e_7c11;

/// The fields of the `f32` evaluation's digests: plain, classic, seeded with the cubic fade,
/// periodic.
fn single_fields() -> [Perlin; 4] {
    [
        Perlin::improved(),
        Perlin::classic(),
        Perlin::seeded(42).with_fade(Fade::Cubic),
        Perlin::improved().with_period([7, 16, 100, 255]).expect("valid periods"),
    ]
}
/// The `f32` evaluation ([`Perlin::single`], [`Fbm::single`]), every bit: `noise1..noise4`
/// and the 2D and 3D derivatives at the inputs' lower corners rounded to `f32`, on plain,
/// seeded, cubic and periodic fields; `fbm2` and `fbm3_deriv` of a plain and a tiling fBm.
fn single_digest() -> u64 {
    let mut h = Fnv::new();
    let cases = inputs(2000);
    let fields = single_fields();
    for n in fields {
        let s = n.single();
        for (lo, _) in &cases {
            let l = lo.map(|x| x as f32);
            h.add(f64::from(s.noise1(l[0])));
            h.add(f64::from(s.noise2([l[0], l[1]])));
            h.add(f64::from(s.noise3([l[0], l[1], l[2]])));
            h.add(f64::from(s.noise4(l)));
            let (v, g) = s.noise2_deriv([l[0], l[1]]);
            h.add(f64::from(v));
            h.add_all(g.map(f64::from));
            let (v, g) = s.noise3_deriv([l[0], l[1], l[2]]);
            h.add(f64::from(v));
            h.add_all(g.map(f64::from));
        }
    }
    let tile = Perlin::improved().with_period([8, 8, 256, 256]).expect("valid periods");
    for f in [Fbm::new(Perlin::improved(), 6, 2.0, 0.5), Fbm::new(tile, 4, 2.0, 0.5)] {
        let f = f.expect("valid fBm").single();
        for (lo, _) in cases.iter().take(500) {
            let l = lo.map(|x| x as f32);
            h.add(f64::from(f.fbm2([l[0], l[1]])));
            let (v, g) = f.fbm3_deriv([l[0], l[1], l[2]]);
            h.add(f64::from(v));
            h.add_all(g.map(f64::from));
        }
    }
    h.0
}

#[test]
fn the_single_evaluation_gives_the_pinned_bits_on_every_platform() {
    let got = single_digest();
    assert_eq!(got, PINNED_SINGLE, "{}", fine_mismatch("the f32 evaluation", got, PINNED_SINGLE));
}

/// The digest of [`single_digest`] as of this release (x86-64; aarch64 and wasm32 in CI).
const PINNED_SINGLE: u64 = 0xfd57_bc30_16bd_875e;

/// The `f32` evaluation's box means (`Single::inoise1`–`inoise3` and the derivatives) on
/// [`single_digest`]'s fields, over the fixed boxes.
fn single_box_digest() -> u64 {
    let mut h = Fnv::new();
    let cases = inputs(2000);
    let fields = single_fields();
    for n in fields {
        let s = n.single();
        for (lo, hi) in &cases {
            let (l, u) = (lo.map(|x| x as f32), hi.map(|x| x as f32));
            h.add(f64::from(s.inoise1(l[0], u[0])));
            h.add(f64::from(s.inoise2([l[0], l[1]], [u[0], u[1]])));
            let (v, g) = s.inoise2_deriv([l[0], l[1]], [u[0], u[1]]);
            h.add(f64::from(v));
            h.add_all(g.map(f64::from));
            let (v, g) = s.inoise3_deriv([l[0], l[1], l[2]], [u[0], u[1], u[2]]);
            h.add(f64::from(v));
            h.add_all(g.map(f64::from));
        }
    }
    h.0
}

#[test]
fn the_single_box_means_give_the_pinned_bits_on_every_platform() {
    let got = single_box_digest();
    assert_eq!(got, PINNED_SINGLE_BOX, "{}", fine_mismatch("the f32 box means", got, PINNED_SINGLE_BOX));
}

/// The digest of [`single_box_digest`] as of this release (x86-64; aarch64 and wasm32 in CI).
const PINNED_SINGLE_BOX: u64 = 0x8010_1fa6_2885_b3bd;

#[test]
fn derivatives_give_the_pinned_bits_on_every_platform() {
    let got = deriv_digest();
    assert_eq!(got, PINNED_DERIV, "{}", fine_mismatch("the derivatives", got, PINNED_DERIV));
}

/// The digest of [`deriv_digest`] as of this release (x86-64, aarch64 under qemu and wasm32
/// under Node agree).
const PINNED_DERIV: u64 = 0x7798_f015_9baa_8158;

/// The texel grids (`inoise2_grid`, `inoise3_grid`, `ifbm2_grid`, `ifbm3_grid`) over grids
/// that take each of their forms (separable, tabled, per texel), on a plain, a seeded and a
/// periodic field.
fn texel_digest() -> u64 {
    let mut h = Fnv::new();
    let fields =
        [Perlin::improved(), Perlin::seeded(7), Perlin::improved().with_period([6, 10, 256, 256]).unwrap()];
    let grids = [
        ([0.3, -7.7, 2.2], [0.125, 0.37, -0.9]),
        ([1e6 + 0.5, 3.25, -40.0], [1.7, -3.0, 0.5]),
        ([-2.5, 0.75, 9.0], [300.0, 2.5, 11.0]),
        // Between half a cell and a cell: the row sums, though corner differences would be
        // accurate there too (this pins where the form changes).
        ([-3.3, 5.1, 1.0], [0.7, -0.8, 0.6]),
    ];
    for n in fields {
        let f = Fbm::new(n, 4, 2.0, 0.5).unwrap();
        for (origin, step) in grids {
            let g2 = Grid::new([origin[0], origin[1]], [step[0], step[1]], [19, 17]).unwrap();
            let mut out = vec![0.0; g2.len()];
            n.inoise2_grid(&g2, &mut out).unwrap();
            h.add_all(out.iter().copied());
            f.ifbm2_grid(&g2, &mut out).unwrap();
            h.add_all(out.iter().copied());
            let g3 = Grid::new(origin, step, [9, 5, 4]).unwrap();
            let mut out = vec![0.0; g3.len()];
            n.inoise3_grid(&g3, &mut out).unwrap();
            h.add_all(out.iter().copied());
            f.ifbm3_grid(&g3, &mut out).unwrap();
            h.add_all(out.iter().copied());
        }
    }
    h.0
}

#[test]
fn texel_grids_give_the_pinned_bits_on_every_platform() {
    let got = texel_digest();
    assert_eq!(got, PINNED_TEXELS, "{}", fine_mismatch("the texel grids", got, PINNED_TEXELS));
}

/// The digest of [`texel_digest`] as of this release (x86-64; aarch64 and wasm32 in CI).
const PINNED_TEXELS: u64 = 0x78bb_654f_341b_f1fd;

#[test]
fn the_field_gives_the_coarse_values_it_always_gave() {
    let (got, margin) = coarse_digest();
    assert_eq!(
        got,
        PINNED_COARSE,
        "coarse digest {}, pinned {}: values moved by more than 1e-12, so the field itself \
         changed (permutation, gradients, fade, hashing, periods or the fBm octaves). That is \
         a breaking change; this pin must not be moved to make the test pass.",
        spelled(got),
        spelled(PINNED_COARSE)
    );
    assert!(
        margin >= 1e-12,
        "a coarse value is {margin:e} from a rounding boundary (at least 2e-12 when pinned): \
         the values moved by more than 1e-12"
    );
}

/// The digest of [`coarse_digest`]: the values of the field to 1e-9. Never changes (see the
/// module docs); a different value means the noise itself changed, a breaking change.
const PINNED_COARSE: u64 = 0x9633_5a8a_b07e_2f10;

/// Every pinned digest, spelled as in this file ([`spelled`]), appears in CHANGELOG.md: a new
/// fine digest needs a CHANGELOG entry naming it.
#[test]
fn the_changelog_names_every_pinned_digest() {
    const CHANGELOG: &str = include_str!("../../CHANGELOG.md");
    assert_eq!(spelled(PINNED), "0x7cb0_1234_189e_7c11");
    for (name, digest) in [
        ("PINNED", PINNED),
        ("PINNED_PERIODIC", PINNED_PERIODIC),
        ("PINNED_DERIV", PINNED_DERIV),
        ("PINNED_TEXELS", PINNED_TEXELS),
        ("PINNED_COARSE", PINNED_COARSE),
        ("PINNED_SINGLE", PINNED_SINGLE),
        ("PINNED_SINGLE_BOX", PINNED_SINGLE_BOX),
    ] {
        let s = spelled(digest);
        assert!(
            CHANGELOG.contains(&s),
            "CHANGELOG.md does not name {name} = {s}: a re-pinned digest needs a CHANGELOG entry \
             naming the new value (and saying what changed the outputs)"
        );
    }
}
