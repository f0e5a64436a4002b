//! Conformance of the shaders on a GPU (in CI Mesa's lavapipe, a software Vulkan device):
//! a compute shader evaluates each function of the WGSL on a shared set of vectors, and
//! every result is put in a tier (docs/GPU.md):
//!
//! - **bit-equal**: the bits of the Rust `f32` functions (`Single`, `SingleFbm`, and for box
//!   fBm `Single`'s box means summed as the shader sums them);
//! - **within bound**: within the first-order bound of the shader's `f32` arithmetic against
//!   the default `f64` path at the same `f32` inputs (the CPU computes in `f64` and rounds
//!   once);
//! - **mismatch**: neither, which fails the test, printing the input in decimal and hex.
//!
//! Without an adapter the test prints `SKIPPED` and passes, unless `INOISE_GPU_REQUIRED` is
//! set (CI sets it where it installed lavapipe).

#[path = "support/bounds.rs"]
mod bounds;
#[path = "support/gpu.rs"]
mod gpu;

use gpu::{Func, Gpu};
use inoise::{Fade, Fbm, Footprint, Perlin};
use inoise_core::testing::{F32_UNIT, single_fbm_bound, single_gradient_bound, single_value_bound};

/// One input: up to two `vec4`s (a point; a box's corners; a footprint's four corners).
type Input = [[f32; 4]; 2];

/// Tier counts and the worst error (in units of `2^−24`) of one function on one field.
#[derive(Default)]
struct Tally {
    bit_equal: usize,
    within: usize,
    mismatch: Vec<String>,
    worst_value: f64,
    worst_gradient: f64,
}

impl Tally {
    fn total(&self) -> usize {
        self.bit_equal + self.within + self.mismatch.len()
    }
}

/// What the CPU says about one input: the `f32` function's bits (if there is one), the `f64`
/// reference, and the bounds on the value and on each gradient component.
struct Expected {
    single: Option<[f32; 4]>,
    exact: [f64; 4],
    bounds: (f64, f64),
}

fn hex(v: &[f32]) -> String {
    v.iter().map(|x| format!("{x:e} ({:#010x})", x.to_bits())).collect::<Vec<_>>().join(", ")
}

/// `n` components of the value and gradient checked: 1 (value only) or 1 + D.
fn classify(t: &mut Tally, what: &str, input: &Input, got: [f32; 4], want: &Expected, n: usize) {
    let bits = |a: &[f32; 4]| a.iter().take(n).map(|v| v.to_bits()).collect::<Vec<_>>();
    let nan_in = input.iter().flatten().any(|v| !v.is_finite());
    if nan_in {
        if got.iter().take(n).all(|v| v.is_nan()) {
            t.within += 1;
        } else {
            t.mismatch.push(format!(
                "{what}: non-finite input {} gave {}",
                hex(&input.concat()),
                hex(&got[..n])
            ));
        }
        return;
    }
    if want.single.is_some_and(|s| bits(&s) == bits(&got)) {
        t.bit_equal += 1;
    }
    let mut ok = true;
    for (k, (&g, &e)) in got.iter().zip(&want.exact).enumerate().take(n) {
        let err = (f64::from(g) - e).abs();
        let bound = if k == 0 { want.bounds.0 } else { want.bounds.1 };
        let units = err / F32_UNIT;
        if k == 0 {
            t.worst_value = t.worst_value.max(units);
        } else {
            t.worst_gradient = t.worst_gradient.max(units);
        }
        // NaN errors are mismatches too.
        ok &= err <= bound;
    }
    if !ok {
        t.mismatch.push(format!(
            "{what}: input {} gave {} against {:?} (bounds {:e}, {:e})",
            hex(&input.concat()),
            hex(&got[..n]),
            &want.exact[..n],
            want.bounds.0,
            want.bounds.1
        ));
    } else if want.single.is_none_or(|s| bits(&s) != bits(&got)) {
        t.within += 1;
    }
}

/// The largest coordinate of an input, at least 1: the magnitude its bound is taken at.
fn magnitude(p: &Input) -> f64 {
    p.iter().flatten().fold(1.0f64, |m, v| m.max(f64::from(v.abs())))
}

fn widen<const D: usize>(v: &[f32; 4]) -> [f64; D] {
    core::array::from_fn(|e| f64::from(v[e]))
}

fn narrow<const D: usize>(v: &[f32; 4]) -> [f32; D] {
    core::array::from_fn(|e| v[e])
}

fn pack(v: f32, g: &[f32]) -> [f32; 4] {
    let mut out = [v, 0.0, 0.0, 0.0];
    out[1..=g.len()].copy_from_slice(g);
    out
}

fn pack64(v: f64, g: &[f64]) -> [f64; 4] {
    let mut out = [v, 0.0, 0.0, 0.0];
    out[1..=g.len()].copy_from_slice(g);
    out
}

struct Vectors {
    points: Vec<Input>,
    boxes: Vec<Input>,
    wide: Vec<Input>,
    special: Vec<Input>,
}

/// Random points at scales from a cell to beyond what `f32` resolves (2^22 and up: a cell
/// holds two values, then one), lattice lines and their neighbours, and boxes: within a
/// cell, across one line, on lattice lines, of zero width on one axis, reversed, of 2 to
/// 1 024 cells, at large coordinates.
fn vectors(rng: &mut fastrand::Rng, per: usize) -> Vectors {
    let scales = [1.0f32, 16.0, 300.0, 1e4, 4.2e6, 5e7, 1e30];
    let mut points = Vec::new();
    for &s in &scales {
        for _ in 0..per {
            let v = [(); 4].map(|()| (rng.f32() * 2.0 - 1.0) * s);
            points.push([v, [0.0; 4]]);
        }
    }
    let lattice =
        [0.0f32, -0.0, 1.0, -1.0, 255.0, 256.0, -256.0, 0.5, -0.5, -1e-30, -3e-8, 1e-30, 16_777_216.0];
    for _ in 0..per {
        let v = [(); 4].map(|()| lattice[rng.usize(..lattice.len())] + rng.i32(-3..3) as f32);
        points.push([v, [0.0; 4]]);
    }
    let mut boxes = Vec::new();
    for _ in 0..per {
        let lo = [(); 4].map(|()| (rng.f32() * 2.0 - 1.0) * 20.0);
        let within = lo.map(|v| v + rng.f32() * 0.5 * (1.0 - (v - v.floor())));
        boxes.push([lo, within]);
        let across = lo.map(|v| v + rng.f32() * 1.5);
        boxes.push([lo, across]);
        let on_lines = lo.map(|v| v.floor());
        boxes.push([on_lines, on_lines.map(|v| v + rng.i32(0..2) as f32 + [0.0, 0.5, 1.0][rng.usize(..3)])]);
        let mut flat = across;
        flat[rng.usize(..3)] = lo[0];
        let mut flat_lo = lo;
        flat_lo[rng.usize(..3)] = lo[0];
        boxes.push([flat_lo, flat]);
        boxes.push([across, lo]);
        let far = [(); 4].map(|()| (rng.f32() * 2.0 - 1.0) * [1e4f32, 1e6, 5e7][rng.usize(..3)]);
        boxes.push([far, far.map(|v| v + rng.f32() * 2.0 * (1.0 + v.abs() * 1e-6))]);
    }
    let mut wide = Vec::new();
    for k in 0..per {
        // Widths of 1 to 1 024 cells (log-uniform), on every axis or one.
        let lo = [(); 4].map(|()| (rng.f32() * 2.0 - 1.0) * 600.0);
        let width = |rng: &mut fastrand::Rng| 2f32.powf(rng.f32() * 10.0);
        let hi = if k % 3 == 0 {
            let mut h = lo.map(|v| v + rng.f32() * 0.9);
            h[rng.usize(..2)] += width(rng);
            h
        } else {
            lo.map(|v| v + width(rng))
        };
        wide.push([lo, hi]);
    }
    // Finite extremes only: WGSL lets implementations assume no NaN or infinity
    // (docs/GPU.md), and lavapipe does.
    let special_values = [f32::MAX, -f32::MAX, 3e38, -1e38, 1.5e38];
    let mut special = Vec::new();
    for &v in &special_values {
        for e in 0..3 {
            let mut p = [0.3f32, 1.7, -2.2, 0.0];
            p[e] = v;
            special.push([p, [0.9, 2.5, -1.1, 0.0]]);
            special.push([[0.3, 1.7, -2.2, 0.0], p]);
        }
    }
    Vectors { points, boxes, wide, special }
}

fn fields() -> Vec<(&'static str, Perlin)> {
    let periodic = Perlin::improved().with_period([7, 16, 100]).expect("valid periods");
    let tiny = Perlin::seeded(3).with_period([1, 2, 3]).expect("valid periods");
    vec![
        ("improved", Perlin::improved()),
        ("classic", Perlin::classic()),
        ("seeded 7", Perlin::seeded(7)),
        ("seeded 7, cubic", Perlin::seeded(7).with_fade(Fade::Cubic)),
        ("periodic [7, 16, 100]", periodic),
        ("periodic [1, 2, 3]", tiny),
        ("periodic [255, 200, 129]", Perlin::classic().with_period([255, 200, 129]).expect("valid periods")),
    ]
}

struct Report {
    rows: Vec<(String, String, Tally)>,
}

impl Report {
    fn add(&mut self, func: &str, field: &str, t: Tally) {
        self.rows.push((func.to_string(), field.to_string(), t));
    }
}

/// The point, box and fBm vectors of one field through one function.
#[allow(clippy::too_many_arguments)]
fn check(
    gpu: &Gpu,
    report: &mut Report,
    name: &str,
    field_name: &str,
    field: &Perlin,
    fbm: Option<&Fbm>,
    func: Func,
    inputs: &[Input],
    n: usize,
    expect: &dyn Fn(&Input) -> Expected,
) {
    check_probes(gpu, report, name, field_name, field, fbm, (func, 6), inputs, n, expect);
}

/// [`check`] with the footprints' probe budget.
#[allow(clippy::too_many_arguments)]
fn check_probes(
    gpu: &Gpu,
    report: &mut Report,
    name: &str,
    field_name: &str,
    field: &Perlin,
    fbm: Option<&Fbm>,
    (func, probes): (Func, u32),
    inputs: &[Input],
    n: usize,
    expect: &dyn Fn(&Input) -> Expected,
) {
    let got = gpu.run(field, fbm, func, probes, inputs);
    let mut t = Tally::default();
    for (input, &g) in inputs.iter().zip(&got) {
        let before = t.mismatch.len();
        classify(&mut t, &format!("{name} on {field_name}"), input, g, &expect(input), n);
        if t.mismatch.len() > before {
            // The same input alone: whether the batch around it mattered.
            let alone = gpu.run(field, fbm, func, probes, &[*input])[0];
            if let Some(m) = t.mismatch.last_mut() {
                m.push_str(&format!("; alone it gives {}", hex(&alone[..n])));
            }
        }
    }
    report.add(name, field_name, t);
}

#[test]
fn the_shaders_agree_with_the_cpu() {
    let gpu = match Gpu::new() {
        Ok(g) => g,
        Err(e) => {
            assert!(
                std::env::var_os("INOISE_GPU_REQUIRED").is_none(),
                "INOISE_GPU_REQUIRED is set, but: {e}"
            );
            println!("SKIPPED: GPU conformance: {e}");
            return;
        }
    };
    println!("adapter: {} ({:?}, {})", gpu.adapter.name, gpu.adapter.device_type, gpu.adapter.driver_info);
    let mut rng = fastrand::Rng::with_seed(0x1_9e37_79b9);
    let v = vectors(&mut rng, 1000);
    let mut report = Report { rows: Vec::new() };
    for (field_name, field) in fields() {
        let fade = field.fade();
        let single = field.single();
        let (v2, g2) = (single_value_bound(2, fade), single_gradient_bound(2, fade));
        let (v3, g3) = (single_value_bound(3, fade), single_gradient_bound(3, fade));
        let points: Vec<Input> = v.points.iter().chain(&v.special).copied().collect();
        check(
            &gpu,
            &mut report,
            "noise2_deriv",
            field_name,
            &field,
            None,
            Func::Noise2Deriv,
            &points,
            3,
            &|p| {
                let (s, sg) = single.noise2_deriv(narrow::<2>(&p[0]));
                let (e, eg): (f64, [f64; 2]) = field.noise2_deriv(widen::<2>(&p[0]));
                Expected { single: Some(pack(s, &sg)), exact: pack64(e, &eg), bounds: (v2, g2) }
            },
        );
        check(
            &gpu,
            &mut report,
            "noise3_deriv",
            field_name,
            &field,
            None,
            Func::Noise3Deriv,
            &points,
            4,
            &|p| {
                let (s, sg) = single.noise3_deriv(narrow::<3>(&p[0]));
                let (e, eg): (f64, [f64; 3]) = field.noise3_deriv(widen::<3>(&p[0]));
                Expected { single: Some(pack(s, &sg)), exact: pack64(e, &eg), bounds: (v3, g3) }
            },
        );
        check(&gpu, &mut report, "noise2", field_name, &field, None, Func::Noise2, &points, 1, &|p| {
            let s = single.noise2(narrow::<2>(&p[0]));
            Expected {
                single: Some(pack(s, &[])),
                exact: pack64(field.noise2(widen::<2>(&p[0])), &[]),
                bounds: (v2, g2),
            }
        });
        check(&gpu, &mut report, "noise3", field_name, &field, None, Func::Noise3, &points, 1, &|p| {
            let s = single.noise3(narrow::<3>(&p[0]));
            Expected {
                single: Some(pack(s, &[])),
                exact: pack64(field.noise3(widen::<3>(&p[0])), &[]),
                bounds: (v3, g3),
            }
        });
        let (b2, b3) = (bounds::box_bound(2, fade), bounds::box_bound(3, fade));
        let boxes: Vec<Input> = v.boxes.iter().chain(&v.wide).chain(&v.special).copied().collect();
        check(
            &gpu,
            &mut report,
            "mean2_deriv",
            field_name,
            &field,
            None,
            Func::Mean2Deriv,
            &boxes,
            3,
            &|p| {
                let (s, sg) = single.inoise2_deriv(narrow::<2>(&p[0]), narrow::<2>(&p[1]));
                let (e, eg): (f64, [f64; 2]) = field.inoise2_deriv(widen::<2>(&p[0]), widen::<2>(&p[1]));
                Expected { single: Some(pack(s, &sg)), exact: pack64(e, &eg), bounds: b2 }
            },
        );
        check(
            &gpu,
            &mut report,
            "mean3_deriv",
            field_name,
            &field,
            None,
            Func::Mean3Deriv,
            &boxes,
            4,
            &|p| {
                let (s, sg) = single.inoise3_deriv(narrow::<3>(&p[0]), narrow::<3>(&p[1]));
                let (e, eg): (f64, [f64; 3]) = field.inoise3_deriv(widen::<3>(&p[0]), widen::<3>(&p[1]));
                Expected { single: Some(pack(s, &sg)), exact: pack64(e, &eg), bounds: b3 }
            },
        );
        // Value-only means: the small boxes, then boxes of 1 to 1 024 cells apart (the general
        // sums: the error of the shaders' handling of large boxes, docs/GPU.md).
        let small: Vec<Input> = v.boxes.iter().chain(&v.special).copied().collect();
        for (suffix, set) in [("", &small), (" 1–1024 cells", &v.wide)] {
            check(
                &gpu,
                &mut report,
                &format!("mean2{suffix}"),
                field_name,
                &field,
                None,
                Func::Mean2,
                set,
                1,
                &|p| {
                    let s = single.inoise2(narrow::<2>(&p[0]), narrow::<2>(&p[1]));
                    let e: f64 = field.inoise2(widen::<2>(&p[0]), widen::<2>(&p[1]));
                    Expected { single: Some(pack(s, &[])), exact: pack64(e, &[]), bounds: b2 }
                },
            );
            check(
                &gpu,
                &mut report,
                &format!("mean3{suffix}"),
                field_name,
                &field,
                None,
                Func::Mean3,
                set,
                1,
                &|p| {
                    let s = single.inoise3(narrow::<3>(&p[0]), narrow::<3>(&p[1]));
                    let e: f64 = field.inoise3(widen::<3>(&p[0]), widen::<3>(&p[1]));
                    Expected { single: Some(pack(s, &[])), exact: pack64(e, &[]), bounds: b3 }
                },
            );
        }
    }
    for (fbm_name, fbm) in [
        ("fBm, 8 octaves", Fbm::new(Perlin::improved(), 8, 2.0, 0.5).expect("valid")),
        (
            "periodic fBm [4, 4, 4], 8 octaves",
            Fbm::new(Perlin::seeded(5).with_period([4, 4, 4]).expect("valid"), 8, 2.0, 0.5).expect("valid"),
        ),
    ] {
        let field = fbm.noise();
        let single = fbm.single();
        // Points within 300 of the origin (beyond, the finer octaves' coordinates round to
        // fractions of a cell, as any f32 implementation's do).
        let points: Vec<Input> =
            v.points.iter().filter(|p| p[0].iter().all(|c| c.abs() <= 300.0)).copied().collect();
        check(
            &gpu,
            &mut report,
            "fbm2_deriv",
            fbm_name,
            &field,
            Some(&fbm),
            Func::Fbm2Deriv,
            &points,
            3,
            &|p| {
                let (s, sg) = single.fbm2_deriv(narrow::<2>(&p[0]));
                let (e, eg): (f64, [f64; 2]) = fbm.fbm2_deriv(widen::<2>(&p[0]));
                Expected {
                    single: Some(pack(s, &sg)),
                    exact: pack64(e, &eg),
                    bounds: single_fbm_bound(&fbm, 2, magnitude(p)),
                }
            },
        );
        check(
            &gpu,
            &mut report,
            "fbm3_deriv",
            fbm_name,
            &field,
            Some(&fbm),
            Func::Fbm3Deriv,
            &points,
            4,
            &|p| {
                let (s, sg) = single.fbm3_deriv(narrow::<3>(&p[0]));
                let (e, eg): (f64, [f64; 3]) = fbm.fbm3_deriv(widen::<3>(&p[0]));
                Expected {
                    single: Some(pack(s, &sg)),
                    exact: pack64(e, &eg),
                    bounds: single_fbm_bound(&fbm, 3, magnitude(p)),
                }
            },
        );
        let boxes: Vec<Input> = v
            .boxes
            .iter()
            .chain(&v.wide)
            .filter(|b| b.iter().flatten().all(|c| c.abs() <= 2000.0))
            .copied()
            .collect();
        // The Rust f32 functions' sum in the shader's order: Σ a · Single::inoise (lo·f + s, hi·f + s).
        let octave_sum = |lo: &[f32; 4], hi: &[f32; 4], d: usize| -> f32 {
            let mut total = 0.0f32;
            for o in fbm.octaves() {
                let n = fbm.octave_noise(&o).single();
                #[allow(clippy::cast_possible_truncation)]
                let (f, a, s) = (o.frequency as f32, o.amplitude as f32, o.shift::<3>().map(|v| v as f32));
                let q = |p: &[f32; 4], e: usize| p[e] * f + s[e];
                let m = if d == 2 {
                    n.inoise2([q(lo, 0), q(lo, 1)], [q(hi, 0), q(hi, 1)])
                } else {
                    n.inoise3([q(lo, 0), q(lo, 1), q(lo, 2)], [q(hi, 0), q(hi, 1), q(hi, 2)])
                };
                total += a * m;
            }
            total
        };
        check(&gpu, &mut report, "ifbm2", fbm_name, &field, Some(&fbm), Func::Ifbm2, &boxes, 1, &|p| {
            let e: f64 = fbm.ifbm2(widen::<2>(&p[0]), widen::<2>(&p[1]));
            Expected {
                single: Some(pack(octave_sum(&p[0], &p[1], 2), &[])),
                exact: pack64(e, &[]),
                bounds: bounds::ifbm_bound(&fbm, 2, magnitude(p)),
            }
        });
        check(
            &gpu,
            &mut report,
            "ifbm2_deriv",
            fbm_name,
            &field,
            Some(&fbm),
            Func::Ifbm2Deriv,
            &boxes,
            3,
            &|p| {
                let (e, eg): (f64, [f64; 2]) = fbm.ifbm2_deriv(widen::<2>(&p[0]), widen::<2>(&p[1]));
                Expected {
                    single: None,
                    exact: pack64(e, &eg),
                    bounds: bounds::ifbm_bound(&fbm, 2, magnitude(p)),
                }
            },
        );
        let boxes3: Vec<Input> = boxes.iter().step_by(4).copied().collect();
        check(&gpu, &mut report, "ifbm3", fbm_name, &field, Some(&fbm), Func::Ifbm3, &boxes3, 1, &|p| {
            let e: f64 = fbm.ifbm3(widen::<3>(&p[0]), widen::<3>(&p[1]));
            Expected {
                single: Some(pack(octave_sum(&p[0], &p[1], 3), &[])),
                exact: pack64(e, &[]),
                bounds: bounds::ifbm_bound(&fbm, 3, magnitude(p)),
            }
        });
        // Footprints: parallelograms and perspective quadrilaterals of 0.01 to 30 cells.
        let mut quads = Vec::new();
        for _ in 0..2000 {
            let c = [(rng.f32() * 2.0 - 1.0) * 100.0, (rng.f32() * 2.0 - 1.0) * 100.0];
            let size = 10f32.powf(rng.f32() * 3.5 - 2.0);
            let (dx, dy) = (
                [size * (rng.f32() - 0.5), size * (rng.f32() - 0.5)],
                [size * (rng.f32() - 0.5), size * (rng.f32() - 0.5)],
            );
            let taper = 1.0 + rng.f32();
            let q = [
                [c[0] - dx[0] - dy[0], c[1] - dx[1] - dy[1]],
                [c[0] + dx[0] - dy[0], c[1] + dx[1] - dy[1]],
                [c[0] + taper * (dx[0] + dy[0]), c[1] + taper * (dx[1] + dy[1])],
                [c[0] + taper * (-dx[0] + dy[0]), c[1] + taper * (-dx[1] + dy[1])],
            ];
            quads.push([[q[0][0], q[0][1], q[1][0], q[1][1]], [q[2][0], q[2][1], q[3][0], q[3][1]]]);
        }
        // The derivatives' form, as a fragment shader calls it: the corners `uv ± dpdx/2 ±
        // dpdy/2` taken in f32 (three more roundings each).
        let grads: Vec<Input> = quads
            .iter()
            .map(|q| {
                let (c, dx, dy) = (
                    [q[0][0], q[0][1]],
                    [q[0][2] - q[0][0], q[0][3] - q[0][1]],
                    [q[1][0] - q[0][0], q[1][1] - q[0][1]],
                );
                [[c[0], c[1], dx[0], dx[1]], [dy[0], dy[1], 0.0, 0.0]]
            })
            .collect();
        // 6 (figure1's), 16 (the CPU's default) and 32. At 64, lavapipe gives 14 of 8 000 of
        // these footprints wrong in a dispatch of many (each right alone): docs/GPU.md.
        for probes in [6u32, 16, 32] {
            let (name, grad_name) = (format!("footprint2 ({probes})"), format!("footprint2_grad ({probes})"));
            check_probes(
                &gpu,
                &mut report,
                &name,
                fbm_name,
                &field,
                Some(&fbm),
                (Func::Footprint2, probes),
                &quads,
                1,
                &|p| {
                    let corners =
                        [[p[0][0], p[0][1]], [p[0][2], p[0][3]], [p[1][0], p[1][1]], [p[1][2], p[1][3]]];
                    let fp = Footprint::from_corners(corners.map(|c| c.map(f64::from)))
                        .with_max_probes(probes as usize)
                        .expect("1 to 64 probes");
                    let bound = bounds::footprint_bound(&fbm, magnitude(p), 0.0);
                    Expected {
                        single: None,
                        exact: pack64(fbm.ifbm2_footprint(&fp), &[]),
                        bounds: (bound, 0.0),
                    }
                },
            );
            check_probes(
                &gpu,
                &mut report,
                &grad_name,
                fbm_name,
                &field,
                Some(&fbm),
                (Func::Footprint2Grad, probes),
                &grads,
                1,
                &|p| {
                    let (c, dx, dy) = ([p[0][0], p[0][1]], [p[0][2], p[0][3]], [p[1][0], p[1][1]]);
                    let fp =
                        Footprint::from_derivatives(c.map(f64::from), dx.map(f64::from), dy.map(f64::from))
                            .with_max_probes(probes as usize)
                            .expect("1 to 64 probes");
                    // The corners' magnitude: the center's plus the derivatives'.
                    let m = c.iter().chain(&dx).chain(&dy).fold(1.0f64, |m, v| m + f64::from(v.abs()));
                    let bound = bounds::footprint_bound(&fbm, m, 3.0);
                    Expected {
                        single: None,
                        exact: pack64(fbm.ifbm2_footprint(&fp), &[]),
                        bounds: (bound, 0.0),
                    }
                },
            );
        }
    }
    println!(
        "{:<20} {:<34} {:>7} {:>10} {:>12} {:>9} {:>12} {:>12}",
        "function", "field", "inputs", "bit-equal", "within bound", "mismatch", "worst value", "worst grad."
    );
    let mut mismatches = Vec::new();
    for (func, field, t) in &report.rows {
        println!(
            "{func:<20} {field:<34} {:>7} {:>10} {:>12} {:>9} {:>10.1} u {:>10.1} u",
            t.total(),
            t.bit_equal,
            t.within,
            t.mismatch.len(),
            t.worst_value,
            t.worst_gradient
        );
        mismatches.extend(t.mismatch.iter().take(5).cloned());
    }
    assert!(mismatches.is_empty(), "mismatches:\n{}", mismatches.join("\n"));
}
