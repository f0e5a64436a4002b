//! Figure 1 of Stephenson's sketch, re-created: a plane receding to the horizon, textured
//! with fBm, point-sampled at pixel centers (top left) against the fBm's mean over each
//! pixel's footprint (top right; `ifbm2_footprint` from the four corners' hits); below, 4×4
//! supersampling (left) and a dense supersampled ground truth (right). Prints each method's
//! RMSE against the truth and its render time (the median of `--repeat` rounds, the three
//! methods timed in turn in each), 8×8
//! supersampling's too.
//!
//! Run: `cargo run --release --example figure1 [-- --width 320 --height 200 --out figure1.png
//!       --crop figure1_horizon.png --truth 48 --yaw 0 --probes 6 --repeat 5 --check-truth
//!       --json]`

mod render;

use render::{FigureArgs, gray, rmse, timed_rounds, write_grid};
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

struct Args {
    fig: FigureArgs,
    crop: Option<PathBuf>,
    check_truth: bool,
    dump_inoise: Option<PathBuf>,
}

const USAGE: &str = "usage: figure1 [--width W] [--height H] [--out PNG] [--crop PNG] [--truth N] \
                     [--yaw DEGREES] [--probes 1..64] [--repeat N] [--check-truth] [--json] \
                     [--dump-inoise FILE]\n  \
                     --dump-inoise FILE: also write the inoise panel's values, row by row, as \
                     little-endian f64 (what crates/inoise-c/examples/figure1.c checks)";

/// The arguments, or `None` for `--help`.
fn parse() -> Result<Option<Args>, String> {
    let (mut crop, mut check_truth, mut dump_inoise) = (None, false, None);
    let fig = FigureArgs::new("figure1.png", 48, 5).parse(|flag, value| {
        match flag {
            "--crop" => crop = Some(PathBuf::from(value()?)),
            "--check-truth" => check_truth = true,
            "--dump-inoise" => dump_inoise = Some(PathBuf::from(value()?)),
            _ => return Ok(false),
        }
        Ok(true)
    })?;
    Ok(fig.map(|fig| Args { fig, crop, check_truth, dump_inoise }))
}

fn run() -> Result<(), String> {
    let Some(args) = parse()? else {
        println!("{USAGE}");
        return Ok(());
    };
    let scene = args.fig.scene()?;
    let started = Instant::now();
    let note = |what: &str| {
        if started.elapsed().as_secs_f64() > 1.0 && !args.fig.json {
            eprintln!("[{:6.1} s] {what}", started.elapsed().as_secs_f64());
        }
    };

    let r = args.fig.repeat;
    let [(point, point_ms), (inoise, inoise_ms), (ss4, ss4_ms)] =
        timed_rounds(r, [&|| scene.point(), &|| scene.inoise(), &|| scene.supersampled(4, 4, 4)]);
    if let Some(path) = &args.dump_inoise {
        let bytes: Vec<u8> = inoise.values.iter().flat_map(|v| v.to_le_bytes()).collect();
        std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let [(ss8, ss8_ms)] = timed_rounds(1, [&|| scene.supersampled(8, 8, 8)]);
    note("point, inoise, 4×4 and 8×8 done; ground truth next");
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let height = args.fig.height;
    let last = std::sync::atomic::AtomicUsize::new(0);
    let progress = |rows: usize| {
        let pct = rows * 100 / height;
        if started.elapsed().as_secs_f64() > 1.0
            && pct / 10 > last.swap(pct / 10, std::sync::atomic::Ordering::Relaxed)
        {
            eprintln!("[{:6.1} s] ground truth {pct}%", started.elapsed().as_secs_f64());
        }
    };
    let [(truth, truth_ms)] = timed_rounds(
        1,
        [&|| scene.supersampled_parallel(args.fig.truth, args.fig.truth, 32, threads, &progress)],
    );
    let (point_rmse, inoise_rmse, ss4_rmse, ss8_rmse) =
        (rmse(&point, &truth), rmse(&inoise, &truth), rmse(&ss4, &truth), rmse(&ss8, &truth));
    let convergence = if args.check_truth {
        note("second ground truth with twice the samples");
        let finer = scene.supersampled_parallel(args.fig.truth, 2 * args.fig.truth, 64, threads, &|_| {});
        Some(rmse(&truth, &finer))
    } else {
        None
    };

    let panels: Vec<Vec<u8>> =
        [&point, &inoise, &ss4, &truth].iter().map(|i| i.values.iter().map(|&v| gray(v)).collect()).collect();
    write_grid(
        &args.fig.out,
        &[&panels[0], &panels[1], &panels[2], &panels[3]],
        args.fig.width,
        args.fig.height,
        2,
    )?;
    // The horizon, where aliasing is worst: the top third of the ground, 3× nearest-neighbour.
    let crop_path = args.crop.clone().unwrap_or_else(|| {
        args.fig.out.with_file_name(format!(
            "{}_horizon.png",
            args.fig.out.file_stem().map_or("figure1".into(), |s| s.to_string_lossy())
        ))
    });
    let (cw, ch, zoom) = (args.fig.width / 2, args.fig.height / 6, 3);
    let (x0, y0) = (args.fig.width / 4, args.fig.height / 5);
    let crop = |img: &[u8]| -> Vec<u8> {
        let mut out = Vec::with_capacity(cw * ch * zoom * zoom);
        for y in 0..ch * zoom {
            for x in 0..cw * zoom {
                out.push(img[(y0 + y / zoom).min(args.fig.height - 1) * args.fig.width + x0 + x / zoom]);
            }
        }
        out
    };
    write_grid(
        &crop_path,
        &[&crop(&panels[0]), &crop(&panels[1]), &crop(&panels[3])],
        cw * zoom,
        ch * zoom,
        3,
    )?;

    if args.fig.json {
        let mut line = format!(
            "{{\"point_rmse\": {point_rmse}, \"inoise_rmse\": {inoise_rmse}, \"ss4_rmse\": {ss4_rmse}, \
             \"point_ms\": {point_ms:.3}, \"inoise_ms\": {inoise_ms:.3}, \"ss4_ms\": {ss4_ms:.3}, \
             \"truth_ms\": {truth_ms:.3}, \"width\": {}, \"height\": {}, \"truth_samples\": {}, \
             \"ss8_rmse\": {ss8_rmse}, \"ss8_ms\": {ss8_ms:.3}, \"yaw\": {}, \"max_probes\": {}",
            args.fig.width,
            args.fig.height,
            args.fig.truth * args.fig.truth,
            args.fig.yaw,
            args.fig.probes
        );
        if let Some(c) = convergence {
            line += &format!(", \"truth_doubling_rms\": {c}");
        }
        line += "}";
        println!("{line}");
    } else {
        println!(
            "{}×{} pixels per panel, ground truth {}×{} jittered samples per pixel, yaw {}°, \
             at most {} probes per footprint",
            args.fig.width, args.fig.height, args.fig.truth, args.fig.truth, args.fig.yaw, args.fig.probes
        );
        println!("method        RMSE vs truth   time (ms, 1 thread, median of {r})");
        println!("point         {point_rmse:>12.5}   {point_ms:>10.1}");
        println!("inoise        {inoise_rmse:>12.5}   {inoise_ms:>10.1}");
        println!("4×4 ss        {ss4_rmse:>12.5}   {ss4_ms:>10.1}");
        println!("8×8 ss        {ss8_rmse:>12.5}   {ss8_ms:>10.1} (one run)");
        println!("truth                         {truth_ms:>10.1} ({threads} threads)");
        if let Some(c) = convergence {
            println!(
                "truth with twice the samples differs by RMS {c:.6} ({:.3} of the inoise RMSE)",
                c / inoise_rmse
            );
        }
        println!("wrote {} and {}", args.fig.out.display(), crop_path.display());
    }
    std::io::stdout().flush().map_err(|e| e.to_string())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("figure1: {e}");
        std::process::exit(2);
    }
}
