//! A tileable fBm texture, box-filtered exactly: each texel is the mean of the fBm over its
//! square (`ifbm2` on a field with period `P`), and the texture spans one period, so it tiles
//! without a seam. Writes the texture (16-bit grey PNG) and a 2×2 tiled preview; with
//! `--compare` also the same texture point-sampled, side by side; prints the RMSE of both
//! against a supersampled ground truth.
//!
//! Run: `cargo run --release --example tile -- --size 256 --period 8 --out tile.png`
//!      (also `--octaves N`, `--seed S`, `--gain G`, `--preview PNG`, `--compare PNG`,
//!      `--truth K`, `--help`)

mod texture;

use std::path::PathBuf;
use std::time::Instant;
use texture::{Spec, rmse, tiled, write_png16};

const USAGE: &str = "usage: tile [--size N] [--period P] [--out PNG] [--octaves N] [--seed S] [--gain G]
            [--preview PNG] [--compare PNG] [--truth K]
  --size N      texels per side (2..=4096, default 256)
  --period P    the field's period in lattice cells, 1..=256 (default 8): the texture spans one
  --out PNG     the texture, 16-bit grey (default tile.png)
  --octaves N   fBm octaves, 1..=64 (default 6; lacunarity 2, so the fBm tiles too)
  --seed S      a seeded permutation (default: Perlin's reference table)
  --gain G      amplitude ratio between octaves (default 0.5)
  --preview PNG the texture repeated 2x2 (default: the output name with -2x2)
  --compare PNG the 2x2 previews of the box-filtered and the point-sampled texture side by side
  --truth K     supersample K x K points per texel for the RMSE figures (default 8; 0: skip)";

struct Args {
    spec: Spec,
    out: PathBuf,
    preview: Option<PathBuf>,
    compare: Option<PathBuf>,
    truth: usize,
}

/// The arguments, or `None` for `--help`.
fn parse() -> Result<Option<Args>, String> {
    let mut spec = Spec { size: 256, period: 8, octaves: 6, seed: None, gain: 0.5 };
    let (mut out, mut preview, mut compare, mut truth) = (PathBuf::from("tile.png"), None, None, 8);
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or(format!("{flag} needs a value (try --help)"));
        match flag.as_str() {
            "--size" => spec.size = value()?.parse().map_err(|e| format!("--size: {e}"))?,
            "--period" => spec.period = value()?.parse().map_err(|e| format!("--period: {e}"))?,
            "--out" => out = PathBuf::from(value()?),
            "--octaves" => spec.octaves = value()?.parse().map_err(|e| format!("--octaves: {e}"))?,
            "--seed" => spec.seed = Some(value()?.parse().map_err(|e| format!("--seed: {e}"))?),
            "--gain" => spec.gain = value()?.parse().map_err(|e| format!("--gain: {e}"))?,
            "--preview" => preview = Some(PathBuf::from(value()?)),
            "--compare" => compare = Some(PathBuf::from(value()?)),
            "--truth" => truth = value()?.parse().map_err(|e| format!("--truth: {e}"))?,
            "--help" | "-h" => return Ok(None),
            other => return Err(format!("unknown flag {other} (try --help)")),
        }
    }
    if !(2..=4096).contains(&spec.size) {
        return Err(format!("--size must be in 2..=4096, got {}", spec.size));
    }
    if !spec.gain.is_finite() {
        return Err(format!("--gain must be finite, got {}", spec.gain));
    }
    if truth > 64 {
        return Err(format!("--truth must be at most 64, got {truth}"));
    }
    Ok(Some(Args { spec, out, preview, compare, truth }))
}

fn with_suffix(path: &std::path::Path, suffix: &str) -> PathBuf {
    let stem = path.file_stem().map_or_else(|| "tile".into(), |s| s.to_string_lossy().into_owned());
    path.with_file_name(format!("{stem}{suffix}.png"))
}

fn run() -> Result<(), String> {
    let Some(args) = parse()? else {
        println!("{USAGE}");
        return Ok(());
    };
    let spec = args.spec;
    let fbm = spec.fbm()?;
    let n = spec.size;

    let start = Instant::now();
    let boxed = spec.box_filtered(&fbm)?;
    let box_ms = start.elapsed().as_secs_f64() * 1e3;
    let start = Instant::now();
    let per_texel = spec.box_filtered_per_texel(&fbm);
    let per_texel_ms = start.elapsed().as_secs_f64() * 1e3;
    // The grid bake shares each row's sums between its texels, so it rounds differently.
    if per_texel.iter().zip(&boxed).any(|(a, b)| (a - b).abs() > 1e-12) {
        return Err("the grid bake and the per-texel ifbm2 calls disagree by more than 1e-12".into());
    }
    let start = Instant::now();
    let point = spec.point_sampled(&fbm);
    let point_ms = start.elapsed().as_secs_f64() * 1e3;

    write_png16(&args.out, &[&boxed], n, n)?;
    let preview = args.preview.unwrap_or_else(|| with_suffix(&args.out, "-2x2"));
    write_png16(&preview, &[&tiled(&boxed, n)], 2 * n, 2 * n)?;
    println!("wrote {} ({n}x{n}, period {}) and {}", args.out.display(), spec.period, preview.display());
    if let Some(path) = &args.compare {
        write_png16(path, &[&tiled(&boxed, n), &tiled(&point, n)], 2 * n, 2 * n)?;
        println!("wrote {} (left: box-filtered, right: point-sampled)", path.display());
    }
    println!(
        "box-filtered {box_ms:.0} ms through grid::ifbm2 ({per_texel_ms:.0} ms as per-texel ifbm2 calls, within 1e-12), point-sampled {point_ms:.0} ms"
    );
    if args.truth > 0 {
        let truth = spec.supersampled(&fbm, args.truth);
        println!(
            "RMSE against {k}x{k} supersampling: box-filtered {:.1e}, point-sampled {:.4}",
            rmse(&boxed, &truth),
            rmse(&point, &truth),
            k = args.truth
        );
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("{e}");
        std::process::exit(2);
    }
}
