//! Figure 2, filtered bump mapping: the receding plane of Figure 1 as a height field
//! `h = AMPLITUDE · fbm(u, v)`, lit by one distant light (Lambert, `max(0, n·l)`), four ways:
//! normals from the point gradient at each pixel center (top left); normals from the gradient
//! of the mean over each pixel's footprint, `ifbm2_footprint_deriv` (top right); 4×4 supersampled
//! shading with point normals (bottom left); and a dense supersampled ground truth (bottom
//! right). Prints each method's RMSE against the truth and its render time.
//!
//! Run: `cargo run --release --example bump [-- --width 320 --height 200 --out figure2.png
//!       --truth 24 --json]`

// The scene of Figure 1; its texture renderings serve `figure1`, not this example.
#[allow(dead_code)]
#[path = "../figure1/render.rs"]
mod render;

use render::{Image, Scene, rmse, write_grid};
use std::path::PathBuf;
use std::time::Instant;

/// Height of the bumps per unit of fBm, in texture units.
const AMPLITUDE: f64 = 0.12;
/// Direction towards the light (texture `u`, texture `v`, height), normalised in `shade`.
const LIGHT: [f64; 3] = [-0.55, 0.45, 0.7];

struct Args {
    width: usize,
    height: usize,
    out: PathBuf,
    truth: usize,
    probes: usize,
    json: bool,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        width: 320,
        height: 200,
        out: PathBuf::from("figure2.png"),
        truth: 24,
        probes: render::DEFAULT_PROBES,
        json: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or(format!("{flag} needs a value"));
        let number = |v: String| v.parse::<usize>().map_err(|e| format!("{flag}: {e}"));
        match flag.as_str() {
            "--width" => a.width = number(value()?)?,
            "--height" => a.height = number(value()?)?,
            "--out" => a.out = PathBuf::from(value()?),
            "--truth" => a.truth = number(value()?)?,
            "--probes" => a.probes = number(value()?)?,
            "--json" => a.json = true,
            "--help" | "-h" => {
                return Err("usage: bump [--width W] [--height H] [--out PNG] [--truth N] [--probes 1..64] [--json]\n\
                            Renders Figure 2 (filtered bump mapping) and prints RMSE and times."
                    .into());
            }
            other => return Err(format!("unknown flag {other} (try --help)")),
        }
    }
    if a.width < 4 || a.height < 4 || a.truth == 0 {
        return Err("width and height must be at least 4, truth at least 1".into());
    }
    Ok(a)
}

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

fn render(
    scene: &Scene,
    rows: std::ops::Range<usize>,
    pixel: &(dyn Fn(usize, usize) -> f64 + Sync),
) -> Vec<f64> {
    rows.flat_map(|y| (0..scene.width).map(move |x| pixel(x, y))).collect()
}

/// `pixel` over the image on `threads` threads, in bands of rows.
fn render_parallel(scene: &Scene, threads: usize, pixel: &(dyn Fn(usize, usize) -> f64 + Sync)) -> Vec<f64> {
    let band = scene.height.div_ceil(threads.max(1)).max(1);
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..scene.height)
            .step_by(band)
            .map(|y0| s.spawn(move || render(scene, y0..(y0 + band).min(scene.height), pixel)))
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap_or_default()).collect()
    })
}

fn image(scene: &Scene, values: Vec<f64>) -> Image {
    let ground = (0..scene.width * scene.height)
        .map(|i| {
            scene.texture_point((i % scene.width) as f64 + 0.5, (i / scene.width) as f64 + 0.5).is_some()
        })
        .collect();
    Image { values, ground }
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

fn timed(f: impl FnOnce() -> Vec<f64>) -> (Vec<f64>, f64) {
    let t = Instant::now();
    let v = f();
    (v, t.elapsed().as_secs_f64() * 1e3)
}

/// Shading (0–1) as 8-bit grey.
fn grey(values: &[f64]) -> Vec<u8> {
    values.iter().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect()
}

fn run() -> Result<(), String> {
    let args = parse()?;
    let scene = Scene::new(args.width, args.height)
        .with_max_probes(args.probes)
        .map_err(|e| format!("--probes: {e}"))?;
    let all = 0..scene.height;
    let (point, point_ms) =
        timed(|| render(&scene, all.clone(), &|x, y| point_shade(&scene, x as f64 + 0.5, y as f64 + 0.5)));
    let (inoise, inoise_ms) = timed(|| filtered(&scene));
    let (ss4, ss4_ms) = timed(|| render(&scene, all.clone(), &|x, y| supersampled(&scene, x, y, 4, 4)));
    if !args.json {
        eprintln!("ground truth, {0}×{0} samples per pixel…", args.truth);
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let truth = render_parallel(&scene, threads, &|x, y| supersampled(&scene, x, y, args.truth, 32));
    let (point, inoise, ss4, truth) =
        (image(&scene, point), image(&scene, inoise), image(&scene, ss4), image(&scene, truth));
    let (point_rmse, inoise_rmse, ss4_rmse) =
        (rmse(&point, &truth), rmse(&inoise, &truth), rmse(&ss4, &truth));
    let panels = [&point, &inoise, &ss4, &truth].map(|img| grey(&img.values));
    let panels: Vec<&[u8]> = panels.iter().map(Vec::as_slice).collect();
    write_grid(&args.out, &panels, args.width, args.height, 2)?;
    if args.json {
        println!(
            "{{\"width\": {}, \"height\": {}, \"truth\": {}, \"point_rmse\": {point_rmse:.6}, \
             \"inoise_rmse\": {inoise_rmse:.6}, \"ss4_rmse\": {ss4_rmse:.6}, \"point_ms\": {point_ms:.1}, \
             \"inoise_ms\": {inoise_ms:.1}, \"ss4_ms\": {ss4_ms:.1}}}",
            args.width, args.height, args.truth
        );
    } else {
        println!("{:<28} {:>8} {:>10}", "method", "RMSE", "time (ms)");
        println!("{:<28} {point_rmse:>8.4} {point_ms:>10.1}", "point-gradient normals");
        println!("{:<28} {inoise_rmse:>8.4} {inoise_ms:>10.1}", "footprint-mean normals");
        println!("{:<28} {ss4_rmse:>8.4} {ss4_ms:>10.1}", "4×4 supersampled shading");
        println!("wrote {}", args.out.display());
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("bump: {e}");
        std::process::exit(2);
    }
}
