//! Figure 3, filtered turbulence: the receding plane of Figure 1 textured with turbulence,
//! `Σᵢ gainⁱ·|noise(2ⁱ·p + i·s)|` over 8 octaves, six ways: point samples at pixel centers
//! (top left); the classic frequency-clamped turbulence, each octave faded out as its cells
//! shrink below the pixel (top middle; Advanced RenderMan's `filteredsnoise` fade,
//! `1 − smoothstep(0.2, 0.75, width)`); `FbmFilter::turbulence` over each pixel's footprint
//! (top right); 4×4 and 8×8 supersampling and a dense supersampled ground truth (bottom).
//! Prints each method's RMSE against the truth, its render time (the median of `--repeat`
//! rounds, the methods timed in turn in each), and the mean of the image's far half (the
//! ground above the middle row), where clamping loses the fine octaves' mean. With `--ramp`
//! the turbulence is coloured by a fire-like colour ramp: every method maps its samples
//! through the ramp, and the filtered one maps turbulence's mean and variance over the
//! footprint (`FbmFilter::turbulence_stats`) through it (`ValueStats::ramp_colors`); RMSE and
//! means are then over the three channels.
//!
//! Run: `cargo run --release --example figure3 [-- --width 320 --height 200 --out figure3.png
//!       --truth 24 --yaw 0 --probes 6 --far 4 --repeat 3 --ramp --json]`

// The scene of Figure 1; its fBm renderings serve `figure1`.
#[allow(dead_code)]
#[path = "../figure1/render.rs"]
mod render;

use inoise::{Fbm, FbmFilter, Footprint, ValueStats};
use render::{FilterArgs, Image, Scene, rmse, timed_rounds, worst_and_median, write_grid};

const USAGE: &str = "usage: figure3 [--width W] [--height H] [--out PNG] [--truth N] [--yaw DEGREES] \
                     [--probes 1..64] [--far CELLS] [--repeat N] [--ramp] [--variance N] [--json]\n\
                     Renders Figure 3 (filtered turbulence) and prints RMSE, times and far-half means;\n\
                     --far is FbmFilter's threshold for stationary octaves, --ramp colours the turbulence;\n\
                     --variance N renders nothing and checks turbulence's mean and variance and the fBm's\n\
                     variance against quadrature over every Nth pixel.";

/// A pixel's colour: grey turbulence in every channel, or the ramp's colour.
type Rgb = [f64; 3];

/// The colour ramp of `--ramp`, over turbulence's range (about 0–0.8): dark red, orange,
/// yellow, near white.
const FIRE: [(f64, Rgb); 5] = [
    (0.1, [0.08, 0.02, 0.05]),
    (0.25, [0.6, 0.1, 0.04]),
    (0.4, [0.95, 0.5, 0.08]),
    (0.55, [1.0, 0.85, 0.35]),
    (0.75, [1.0, 1.0, 0.92]),
];

/// How a turbulence value becomes a colour.
#[derive(Clone, Copy)]
enum Look {
    Grey,
    Ramp,
}

impl Look {
    /// The colour of a turbulence value.
    fn of(self, t: f64) -> Rgb {
        match self {
            Look::Grey => [t; 3],
            Look::Ramp => ValueStats { mean: t, variance: 0.0 }.ramp_colors(&FIRE),
        }
    }

    /// The filtered colour over a footprint.
    fn filtered(self, filter: &FbmFilter, fp: &Footprint<f64, 2>) -> Rgb {
        match self {
            Look::Grey => [filter.turbulence(fp); 3],
            Look::Ramp => filter.turbulence_stats(fp).ramp_colors(&FIRE),
        }
    }
}

/// Turbulence at texture point `uv`, each octave faded by `fade(octave frequency)`.
fn turbulence(fbm: &Fbm, uv: [f64; 2], fade: impl Fn(f64) -> f64) -> f64 {
    fbm.octaves()
        .map(|o| {
            let f = fade(o.frequency);
            if f == 0.0 {
                0.0
            } else {
                f * o.amplitude * fbm.octave_noise(&o).noise2::<f64>(o.apply(uv)).abs()
            }
        })
        .sum()
}

/// The far field (sky, and ground beyond the scene's range) shows the texture's mean.
fn far_field(filter: &FbmFilter, look: Look) -> Rgb {
    let huge = Footprint::from_corners([[0.0, 0.0], [1e6, 0.0], [1e6, 1e6], [0.0, 1e6]]);
    look.filtered(filter, &huge)
}

/// `1 − smoothstep(0.2, 0.75, w)`: the classic fade of an octave whose cells are `1 / w`
/// pixels wide.
fn clamp_fade(w: f64) -> f64 {
    let t = ((w - 0.2) / (0.75 - 0.2)).clamp(0.0, 1.0);
    1.0 - t * t * (3.0 - 2.0 * t)
}

/// The texture's width across pixel `(x, y)` in texture units: the longer side of its
/// footprint's bounding box.
fn pixel_width(fp: &Footprint<f64, 2>) -> f64 {
    let c = fp.corners();
    let span = |e: usize| {
        let (lo, hi) =
            c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), q| (l.min(q[e]), h.max(q[e])));
        hi - lo
    };
    span(0).max(span(1))
}

/// One value per pixel from its footprint (`None` for pixels whose center misses the plane).
fn per_footprint(scene: &Scene, far: Rgb, f: &dyn Fn(&Footprint<f64, 2>) -> Rgb) -> Vec<Rgb> {
    let mut out = vec![far; scene.width * scene.height];
    for (y, row) in out.chunks_mut(scene.width).enumerate() {
        let (columns, footprints) = scene.row_footprints(y);
        for (&x, fp) in columns.iter().zip(&footprints) {
            if scene.texture_point(x as f64 + 0.5, y as f64 + 0.5).is_some() {
                row[x] = f(fp);
            }
        }
    }
    out
}

/// The mean of `n × n` stratified jittered point samples per pixel.
fn supersampled(scene: &Scene, look: Look, far: Rgb, x: usize, y: usize, n: usize, seed: u64) -> Rgb {
    let mut rng =
        fastrand::Rng::with_seed(seed ^ ((y * scene.width + x) as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let mut acc = [0.0; 3];
    for i in 0..n {
        for j in 0..n {
            let px = x as f64 + (i as f64 + rng.f64()) / n as f64;
            let py = y as f64 + (j as f64 + rng.f64()) / n as f64;
            let c =
                scene.texture_point(px, py).map_or(far, |uv| look.of(turbulence(scene.fbm(), uv, |_| 1.0)));
            for (a, c) in acc.iter_mut().zip(c) {
                *a += c;
            }
        }
    }
    acc.map(|a| a / (n * n) as f64)
}

/// An image's channels, each as an [`Image`] with the scene's ground.
fn channels(scene: &Scene, colours: &[Rgb]) -> [Image; 3] {
    [0, 1, 2].map(|c| scene.image(colours.iter().map(|v| v[c]).collect()))
}

/// The RMS difference over the ground pixels and the three channels.
fn rmse_rgb(a: &[Image; 3], b: &[Image; 3]) -> f64 {
    (a.iter().zip(b).map(|(a, b)| rmse(a, b).powi(2)).sum::<f64>() / 3.0).sqrt()
}

/// The mean over the ground pixels above the middle row (the far half of the plane) and the
/// three channels.
fn far_mean(scene: &Scene, img: &[Image; 3]) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for channel in img {
        for (i, (v, g)) in channel.values.iter().zip(&channel.ground).enumerate() {
            if *g && i / scene.width < scene.height / 2 {
                sum += v;
                n += 1;
            }
        }
    }
    sum / n.max(1) as f64
}

/// Turbulence (about 0–0.8) as 8-bit grey, or the ramp's colours as 8-bit RGB.
fn bytes(look: Look, colours: &[Rgb]) -> Vec<u8> {
    let byte = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    match look {
        Look::Grey => colours.iter().map(|c| byte(c[0] * 1.6)).collect(),
        Look::Ramp => colours.iter().flatten().map(|&v| byte(v)).collect(),
    }
}

/// `--variance`: over sampled pixel footprints, turbulence's mean and variance
/// (`FbmFilter::turbulence_stats`, what `--ramp` maps) and the fBm's variance
/// (`FbmFilter::values`) against quadrature over the pixel.
fn variance_check(scene: &Scene, filter: &FbmFilter, every: usize, json: bool) -> Result<(), String> {
    let fbm = scene.fbm();
    let (mut turbulence_mean, mut turbulence_variance, mut values_variance) =
        (Vec::new(), Vec::new(), Vec::new());
    for (x, y, fp) in scene.sampled_footprints(every) {
        let [t, v] = scene.pixel_stats(x, y, &|uv| [turbulence(fbm, uv, |_| 1.0), fbm.fbm2(uv)]);
        let (ts, vs) = (filter.turbulence_stats(&fp), filter.values(&fp));
        turbulence_mean.push((ts.mean - t.0).abs() / t.0);
        turbulence_variance.push((ts.variance - t.1).abs() / t.1);
        values_variance.push((vs.variance - v.1).abs() / v.1);
    }
    let n = values_variance.len();
    let [(tm_worst, tm_median), (tv_worst, tv_median), (vv_worst, vv_median)] =
        [&mut turbulence_mean, &mut turbulence_variance, &mut values_variance].map(|e| worst_and_median(e));
    if json {
        println!(
            "{{\"footprints\": {n}, \"far_cells\": {}, \"turbulence_mean_worst\": {tm_worst:.4}, \
             \"turbulence_mean_median\": {tm_median:.4}, \"turbulence_variance_worst\": {tv_worst:.4}, \
             \"turbulence_variance_median\": {tv_median:.4}, \"values_variance_worst\": {vv_worst:.4}, \
             \"values_variance_median\": {vv_median:.4}}}",
            filter.far_cells()
        );
    } else {
        println!("{n} footprints, relative errors against quadrature over each pixel (worst, median):");
        println!("  turbulence's mean (FbmFilter::turbulence_stats):     {tm_worst:.4}, {tm_median:.4}");
        println!("  turbulence's variance (FbmFilter::turbulence_stats): {tv_worst:.4}, {tv_median:.4}");
        println!("  the fBm's variance (FbmFilter::values):              {vv_worst:.4}, {vv_median:.4}");
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let mut look = Look::Grey;
    let Some(args) = FilterArgs::parse("figure3.png", |flag, _| {
        let ramp = flag == "--ramp";
        if ramp {
            look = Look::Ramp;
        }
        Ok(ramp)
    })?
    else {
        println!("{USAGE}");
        return Ok(());
    };
    let (scene, filter) = args.scene()?;
    if let Some(every) = args.variance {
        return variance_check(&scene, &filter, every, args.fig.json);
    }
    let far = far_field(&filter, look);
    let all = 0..scene.height;
    let fbm = scene.fbm();
    let point_at = |x: usize, y: usize| {
        scene
            .texture_point(x as f64 + 0.5, y as f64 + 0.5)
            .map_or(far, |uv| look.of(turbulence(fbm, uv, |_| 1.0)))
    };
    let [(point, point_ms), (clamped, clamped_ms), (mom, moments_ms), (ss4, ss4_ms), (ss8, ss8_ms)] =
        timed_rounds(
            args.fig.repeat,
            [
                &|| scene.pixels(all.clone(), &point_at),
                &|| {
                    per_footprint(&scene, far, &|fp| {
                        let (c, w) = (fp.corners(), pixel_width(fp));
                        let center = [
                            0.25 * (c[0][0] + c[1][0] + c[2][0] + c[3][0]),
                            0.25 * (c[0][1] + c[1][1] + c[2][1] + c[3][1]),
                        ];
                        look.of(turbulence(fbm, center, |frequency| clamp_fade(w * frequency)))
                    })
                },
                &|| per_footprint(&scene, far, &|fp| look.filtered(&filter, fp)),
                &|| scene.pixels(all.clone(), &|x, y| supersampled(&scene, look, far, x, y, 4, 4)),
                &|| scene.pixels(all.clone(), &|x, y| supersampled(&scene, look, far, x, y, 8, 8)),
            ],
        );
    if !args.fig.json {
        eprintln!("ground truth, {0}×{0} samples per pixel…", args.fig.truth);
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let truth =
        scene.pixels_parallel(threads, &|x, y| supersampled(&scene, look, far, x, y, args.fig.truth, 32));
    let panels = [&point, &clamped, &mom, &ss4, &ss8, &truth].map(|img| bytes(look, img));
    let panels: Vec<&[u8]> = panels.iter().map(Vec::as_slice).collect();
    write_grid(&args.fig.out, &panels, args.fig.width, args.fig.height, 3)?;
    let [point, clamped, mom, ss4, ss8, truth] =
        [point, clamped, mom, ss4, ss8, truth].map(|v| channels(&scene, &v));
    let rms = [&point, &clamped, &mom, &ss4, &ss8].map(|img| rmse_rgb(img, &truth));
    let [truth_far, moments_far, clamped_far, point_far] =
        [&truth, &mom, &clamped, &point].map(|img| far_mean(&scene, img));
    if args.fig.json {
        println!(
            "{{\"width\": {}, \"height\": {}, \"truth\": {}, \"yaw\": {}, \"max_probes\": {}, \
             \"ramp\": {}, \"point_rmse\": {:.6}, \"clamped_rmse\": {:.6}, \"moments_rmse\": {:.6}, \
             \"ss4_rmse\": {:.6}, \"ss8_rmse\": {:.6}, \"point_ms\": {point_ms:.1}, \"clamped_ms\": {clamped_ms:.1}, \
             \"moments_ms\": {moments_ms:.1}, \"ss4_ms\": {ss4_ms:.1}, \"ss8_ms\": {ss8_ms:.1}, \
             \"truth_far_mean\": {truth_far:.6}, \"moments_far_mean\": {moments_far:.6}, \
             \"clamped_far_mean\": {clamped_far:.6}, \"point_far_mean\": {point_far:.6}}}",
            args.fig.width,
            args.fig.height,
            args.fig.truth,
            args.fig.yaw,
            args.fig.probes,
            matches!(look, Look::Ramp),
            rms[0],
            rms[1],
            rms[2],
            rms[3],
            rms[4]
        );
    } else {
        let filtered = match look {
            Look::Grey => "FbmFilter::turbulence",
            Look::Ramp => "turbulence_stats → ramp_colors",
        };
        println!("{:<34} {:>8} {:>10} {:>10}", "method", "RMSE", "time (ms)", "far mean");
        println!("{:<34} {:>8.4} {point_ms:>10.1} {point_far:>10.4}", "point sampling", rms[0]);
        println!("{:<34} {:>8.4} {clamped_ms:>10.1} {clamped_far:>10.4}", "frequency clamping", rms[1]);
        println!("{:<34} {:>8.4} {moments_ms:>10.1} {moments_far:>10.4}", filtered, rms[2]);
        println!("{:<34} {:>8.4} {ss4_ms:>10.1}", "4×4 supersampling", rms[3]);
        println!("{:<34} {:>8.4} {ss8_ms:>10.1}", "8×8 supersampling", rms[4]);
        println!("{:<34} {:>8} {:>10} {truth_far:>10.4}", "ground truth", "", "");
        println!("wrote {}", args.fig.out.display());
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("figure3: {e}");
        std::process::exit(2);
    }
}
