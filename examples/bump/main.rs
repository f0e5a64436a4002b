//! Figure 2, filtered bump mapping: the receding plane of Figure 1 as a height field
//! `h = AMPLITUDE · fbm(u, v)`, lit by one distant light (Lambert, `max(0, n·l)`): normals from
//! the point gradient at each pixel center (top left); shading from the slopes' mean and
//! covariance over each pixel's footprint, `FbmFilter::lambert` (top right); 4×4 supersampled
//! shading with point normals (bottom left); and a dense supersampled ground truth (bottom
//! right). Also renders, without showing it, the shading of the footprint's mean normal
//! (`ifbm2_footprint_deriv`). Prints each method's RMSE against the truth and its render time
//! (the median of `--repeat` rounds, the methods timed in turn in each).
//!
//! Run: `cargo run --release --example bump [-- --width 320 --height 200 --out figure2.png
//!       --truth 24 --yaw 0 --probes 6 --far 4 --repeat 3 --json]`

// The scene of Figure 1; its texture renderings serve `figure1`, not this example.
#[allow(dead_code)]
#[path = "../figure1/render.rs"]
mod render;

use inoise::FbmFilter;
use render::{FilterArgs, Scene, rmse, timed_rounds, worst_and_median, write_grid};

/// Height of the bumps per unit of fBm, in texture units.
const AMPLITUDE: f64 = 0.12;
/// Direction towards the light (texture `u`, texture `v`, height), normalised in `shade`.
const LIGHT: [f64; 3] = [-0.55, 0.45, 0.7];

const USAGE: &str = "usage: bump [--width W] [--height H] [--out PNG] [--truth N] [--yaw DEGREES] \
                     [--probes 1..64] [--far CELLS] [--repeat N] [--variance N] [--json]\n\
                     Renders Figure 2 (filtered bump mapping) and prints RMSE and times; --far is \
                     FbmFilter's threshold for stationary octaves; --variance N renders nothing and \
                     checks the slopes' variance against quadrature over every Nth pixel.";

/// Lambert shading of the height field whose gradient (in texture units) is `grad`.
fn shade(grad: [f64; 2]) -> f64 {
    let n = [-AMPLITUDE * grad[0], -AMPLITUDE * grad[1], 1.0];
    let nl = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let ll = (LIGHT[0] * LIGHT[0] + LIGHT[1] * LIGHT[1] + LIGHT[2] * LIGHT[2]).sqrt();
    ((n[0] * LIGHT[0] + n[1] * LIGHT[1] + n[2] * LIGHT[2]) / (nl * ll)).max(0.0)
}

/// The far field (sky, and ground beyond the scene's range) is shaded as a flat plane.
fn flat() -> f64 {
    shade([0.0, 0.0])
}

/// Shading at image point `(px, py)` from the point gradient there.
fn point_shade(scene: &Scene, px: f64, py: f64) -> f64 {
    scene.texture_point(px, py).map_or_else(flat, |uv| shade(scene.fbm().fbm2_deriv(uv).1))
}

/// Shading from `n × n` stratified samples per pixel, point normals at each (jitter from `seed`
/// and the pixel, so the bands of a parallel render do not matter).
fn supersampled(scene: &Scene, x: usize, y: usize, n: usize, seed: u64) -> f64 {
    let mut rng =
        fastrand::Rng::with_seed(seed ^ ((y * scene.width + x) as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let mut acc = 0.0;
    for i in 0..n {
        for j in 0..n {
            let px = x as f64 + (i as f64 + rng.f64()) / n as f64;
            let py = y as f64 + (j as f64 + rng.f64()) / n as f64;
            acc += point_shade(scene, px, py);
        }
    }
    acc / (n * n) as f64
}

/// Shading from the gradient of the mean over each pixel's footprint (the footprint of its
/// four corners' hits, as figure1's inoise panel takes it), a row at a time through the batch
/// function; pixels whose center misses the plane see the flat far field.
fn filtered(scene: &Scene) -> Vec<f64> {
    let mut shades = vec![flat(); scene.width * scene.height];
    let (mut values, mut grads) = (Vec::new(), Vec::new());
    for (y, row) in shades.chunks_mut(scene.width).enumerate() {
        let (columns, footprints) = scene.row_footprints(y);
        values.resize(footprints.len(), 0.0);
        grads.resize(footprints.len(), [0.0; 2]);
        inoise::simd::batch::ifbm2_footprint_deriv(scene.fbm(), &footprints, &mut values, &mut grads)
            .expect("one value and gradient per footprint");
        for (&x, g) in columns.iter().zip(&grads) {
            if scene.texture_point(x as f64 + 0.5, y as f64 + 0.5).is_some() {
                row[x] = shade(*g);
            }
        }
    }
    shades
}

/// Shading from the slopes' mean and covariance over each pixel's footprint
/// (`FbmFilter::lambert`); pixels whose center misses the plane see the flat far field.
fn moments(scene: &Scene, filter: &FbmFilter) -> Vec<f64> {
    let mut shades = vec![flat(); scene.width * scene.height];
    for (y, row) in shades.chunks_mut(scene.width).enumerate() {
        let (columns, footprints) = scene.row_footprints(y);
        for (&x, fp) in columns.iter().zip(&footprints) {
            if scene.texture_point(x as f64 + 0.5, y as f64 + 0.5).is_some() {
                row[x] = filter.lambert(fp, AMPLITUDE, LIGHT);
            }
        }
    }
    shades
}

/// Shading (0–1) as 8-bit grey.
fn grey(values: &[f64]) -> Vec<u8> {
    values.iter().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect()
}

/// `--variance`: the slopes' variance (the covariance's trace) and mean over sampled pixel
/// footprints, `FbmFilter::slopes` against quadrature of the fBm's gradient over the pixel.
fn variance_check(scene: &Scene, filter: &FbmFilter, every: usize, json: bool) -> Result<(), String> {
    let fbm = scene.fbm();
    let (mut variance, mut mean) = (Vec::new(), Vec::new());
    for (x, y, fp) in scene.sampled_footprints(every) {
        let [gx, gy] = scene.pixel_stats(x, y, &|uv| fbm.fbm2_deriv(uv).1);
        let s = filter.slopes(&fp);
        let truth = gx.1 + gy.1;
        variance.push((s.covariance[0][0] + s.covariance[1][1] - truth).abs() / truth);
        mean.push(((s.mean[0] - gx.0).hypot(s.mean[1] - gy.0)) / truth.sqrt());
    }
    let n = variance.len();
    let ((worst, median), (mean_worst, mean_median)) =
        (worst_and_median(&mut variance), worst_and_median(&mut mean));
    if json {
        println!(
            "{{\"footprints\": {n}, \"far_cells\": {}, \"slope_variance_worst\": {worst:.4}, \
             \"slope_variance_median\": {median:.4}, \"slope_mean_worst\": {mean_worst:.4}, \
             \"slope_mean_median\": {mean_median:.4}}}",
            filter.far_cells()
        );
    } else {
        println!("{n} footprints, FbmFilter::slopes against quadrature over each pixel:");
        println!("  variance (trace), relative error: worst {worst:.4}, median {median:.4}");
        println!(
            "  mean gradient, error over the truth's standard deviation: worst {mean_worst:.4}, median {mean_median:.4}"
        );
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let Some(args) = FilterArgs::parse("figure2.png", |_, _| Ok(false))? else {
        println!("{USAGE}");
        return Ok(());
    };
    let (scene, filter) = args.scene()?;
    if let Some(every) = args.variance {
        return variance_check(&scene, &filter, every, args.fig.json);
    }
    let all = 0..scene.height;
    let [(point, point_ms), (mom, moments_ms), (mean, mean_ms), (ss4, ss4_ms)] = timed_rounds(
        args.fig.repeat,
        [
            &|| scene.pixels(all.clone(), &|x, y| point_shade(&scene, x as f64 + 0.5, y as f64 + 0.5)),
            &|| moments(&scene, &filter),
            &|| filtered(&scene),
            &|| scene.pixels(all.clone(), &|x, y| supersampled(&scene, x, y, 4, 4)),
        ],
    );
    if !args.fig.json {
        eprintln!("ground truth, {0}×{0} samples per pixel…", args.fig.truth);
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let truth = scene.pixels_parallel(threads, &|x, y| supersampled(&scene, x, y, args.fig.truth, 32));
    let [point, mom, mean, ss4, truth] = [point, mom, mean, ss4, truth].map(|v| scene.image(v));
    let [point_rmse, moments_rmse, mean_rmse, ss4_rmse] =
        [&point, &mom, &mean, &ss4].map(|img| rmse(img, &truth));
    let panels = [&point, &mom, &ss4, &truth].map(|img| grey(&img.values));
    let panels: Vec<&[u8]> = panels.iter().map(Vec::as_slice).collect();
    write_grid(&args.fig.out, &panels, args.fig.width, args.fig.height, 2)?;
    if args.fig.json {
        println!(
            "{{\"width\": {}, \"height\": {}, \"truth\": {}, \"yaw\": {}, \"max_probes\": {}, \"far_cells\": {}, \
             \"point_rmse\": {point_rmse:.6}, \"moments_rmse\": {moments_rmse:.6}, \"mean_rmse\": {mean_rmse:.6}, \
             \"ss4_rmse\": {ss4_rmse:.6}, \"point_ms\": {point_ms:.1}, \"moments_ms\": {moments_ms:.1}, \
             \"mean_ms\": {mean_ms:.1}, \"ss4_ms\": {ss4_ms:.1}}}",
            args.fig.width, args.fig.height, args.fig.truth, args.fig.yaw, args.fig.probes, args.far
        );
    } else {
        println!("{:<34} {:>8} {:>10}", "method", "RMSE", "time (ms)");
        println!("{:<34} {point_rmse:>8.4} {point_ms:>10.1}", "point-gradient normals");
        println!("{:<34} {moments_rmse:>8.4} {moments_ms:>10.1}", "footprint slope moments");
        println!("{:<34} {mean_rmse:>8.4} {mean_ms:>10.1}", "footprint-mean normals (not shown)");
        println!("{:<34} {ss4_rmse:>8.4} {ss4_ms:>10.1}", "4×4 supersampled shading");
        println!("wrote {}", args.fig.out.display());
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("bump: {e}");
        std::process::exit(2);
    }
}
