//! Figure 1's inoise panel rendered on the GPU: a compute shader traces each pixel's four
//! corner rays to the ground plane in `f32` and takes the fBm's mean over the footprint they
//! span (`inoise_footprint2`), as `examples/figure1` does on the CPU (`Fbm::ifbm2_footprint`
//! from the same corners). Writes the panel as 8-bit grey with figure1's mapping, so it can
//! be compared pixel by pixel with the top right of figure1's image, and checks it against
//! the CPU: its RMSE against the supersampled ground truth within 1.05× the CPU panel's, and
//! every pixel within the shaders' error bound of the CPU panel's (docs/GPU.md).
//!
//! Run: `cargo run --release -p inoise-gpu --example gpu_figure1 -- --out gpu_figure1.png
//!       [--width 320 --height 200 --truth 48 --probes 6 --yaw 0]` (in crates/inoise-gpu)

#[path = "../tests/support/bounds.rs"]
mod bounds;
#[path = "../tests/support/gpu.rs"]
mod gpu;
#[path = "../../../examples/figure1/render.rs"]
#[allow(dead_code)]
mod render;

use render::{FigureArgs, Image, gray, rmse, write_grid};
use std::time::Instant;

const USAGE: &str = "usage: gpu_figure1 [--out PNG] [--width W] [--height H] [--truth N] [--probes 1..64] \
                     [--yaw DEGREES]\n  \
                     Renders figure1's inoise panel on the first GPU adapter (Vulkan; software in CI) and \
                     checks it against the CPU's; exits non-zero if a check fails.";

/// Per pixel: four corner rays in f32 as `Scene::hit` traces them in f64, a corner that misses
/// the plane landing at `far` ahead, and the footprint fBm of the four hits (0, the far
/// field's mean, where no corner meets the ground).
const ENTRY: &str = r"
struct Figure {
    eye: vec4<f32>,
    forward: vec4<f32>,
    right: vec4<f32>,
    up: vec4<f32>,
    // width, height, tan(fov / 2), texture scale
    view: vec4<f32>,
    // far, the heading's x and z, the horizon's row (pixels from the top)
    heading: vec4<f32>,
    probes: vec4<u32>,
}
@group(0) @binding(2) var<storage, read> figure_unused: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> figure_out: array<vec4<f32>>;
@group(0) @binding(4) var<uniform> figure: Figure;

// (u, v, 1) where the ray through image point (px, py) meets the plane, (0, 0, 0) if not.
fn figure_hit(px: f32, py: f32) -> vec3<f32> {
    let aspect = figure.view.x / figure.view.y;
    let nx = (2.0 * px / figure.view.x - 1.0) * figure.view.z * aspect;
    let ny = (1.0 - 2.0 * py / figure.view.y) * figure.view.z;
    var d = figure.forward.xyz + nx * figure.right.xyz + ny * figure.up.xyz;
    // The height from the horizon's row (forward.y + ny_h · up.y = 0, right.y = 0), which
    // the sum above has only after cancelling near the horizon.
    d.y = (2.0 * (figure.heading.w - py) / figure.view.y) * figure.view.z * figure.up.y;
    let dir = normalize(d);
    if (dir.y >= 0.0) {
        return vec3<f32>(0.0);
    }
    let t = -figure.eye.y / dir.y;
    if (t > figure.heading.x) {
        return vec3<f32>(0.0);
    }
    let p = figure.eye.xyz + t * dir;
    return vec3<f32>(p.x * figure.view.w, p.z * figure.view.w, 1.0);
}

fn figure_far(cx: f32) -> vec2<f32> {
    let aspect = figure.view.x / figure.view.y;
    let nx = (2.0 * cx / figure.view.x - 1.0) * figure.view.z * aspect;
    let x = nx * figure.right.x + figure.heading.y;
    let z = nx * figure.right.z + figure.heading.z;
    return vec2<f32>(x, z) * (figure.heading.x * figure.view.w);
}

@compute @workgroup_size(8, 8)
fn figure_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let w = u32(figure.view.x);
    let h = u32(figure.view.y);
    if (id.x >= w || id.y >= h) {
        return;
    }
    let x = f32(id.x);
    let y = f32(id.y);
    let cx = array<f32, 4>(x, x + 1.0, x + 1.0, x);
    let cy = array<f32, 4>(y, y, y + 1.0, y + 1.0);
    var q: array<vec2<f32>, 4>;
    var any = false;
    for (var k = 0u; k < 4u; k = k + 1u) {
        let hit = figure_hit(cx[k], cy[k]);
        if (hit.z != 0.0) {
            q[k] = hit.xy;
            any = true;
        } else {
            q[k] = figure_far(cx[k]);
        }
    }
    var m = 0.0;
    if (any) {
        m = inoise_footprint2(q[0], q[1], q[2], q[3], figure.probes.x);
    }
    // (The runner binds an input array; this keeps it in the layout.)
    if (figure.probes.y != 0u) {
        m = m + figure_unused[0].x;
    }
    figure_out[id.y * w + id.x] = vec4<f32>(m, 0.0, 0.0, 0.0);
}
";

fn parse() -> Result<Option<FigureArgs>, String> {
    FigureArgs::new("gpu_figure1.png", 48, 1).parse(|_, _| Ok(false))
}

fn run() -> Result<bool, String> {
    let Some(args) = parse()? else {
        println!("{USAGE}");
        return Ok(true);
    };
    let scene = args.scene()?;
    let (w, h) = (scene.width, scene.height);
    let gpu = gpu::Gpu::with_entry(ENTRY, "figure_main")?;
    println!("adapter: {} ({:?}, {})", gpu.adapter.name, gpu.adapter.device_type, gpu.adapter.driver_info);
    let cam = scene.camera();
    let fbm = *scene.fbm();
    let heading = cam.forward[0].hypot(cam.forward[2]);
    #[allow(clippy::cast_possible_truncation)]
    let f = |v: f64| v as f32;
    let mut params = Vec::new();
    let mut push = |v: [f32; 4]| params.extend(v.iter().flat_map(|x| x.to_le_bytes()));
    push([f(cam.eye[0]), f(cam.eye[1]), f(cam.eye[2]), 0.0]);
    push([f(cam.forward[0]), f(cam.forward[1]), f(cam.forward[2]), 0.0]);
    push([f(cam.right[0]), f(cam.right[1]), f(cam.right[2]), 0.0]);
    push([f(cam.up[0]), f(cam.up[1]), f(cam.up[2]), 0.0]);
    push([w as f32, h as f32, f(cam.tan_half_fov), f(cam.texture_scale)]);
    // The horizon's row: where forward.y + ny · up.y = 0.
    let horizon = 0.5 * h as f64 * (1.0 + cam.forward[1] / (cam.up[1] * cam.tan_half_fov));
    push([f(cam.far), f(cam.forward[0] / heading), f(cam.forward[2] / heading), f(horizon)]);
    params.extend([args.probes as u32, 0, 0, 0].iter().flat_map(|x| x.to_le_bytes()));

    let started = Instant::now();
    let out = gpu.dispatch(
        &fbm.noise(),
        Some(&fbm),
        &params,
        &[],
        w * h,
        [w.div_ceil(8) as u32, h.div_ceil(8) as u32],
    );
    let gpu_s = started.elapsed().as_secs_f64();
    let cpu_panel = scene.inoise();
    let gpu_panel =
        Image { values: out.iter().map(|v| f64::from(v[0])).collect(), ground: cpu_panel.ground.clone() };
    let pixels: Vec<u8> = gpu_panel.values.iter().map(|&v| gray(v)).collect();
    write_grid(&args.out, &[&pixels], w, h, 1)?;
    println!(
        "wrote {} ({w}×{h}; the GPU's dispatch took {gpu_s:.2} s, with the shader's compilation)",
        args.out.display()
    );

    // Every pixel against the CPU panel, within the footprint bound at its corners'
    // magnitude (the corner rays take about 16 rounded operations in f32).
    let mut worst = (0.0f64, 0usize);
    let mut outside = Vec::new();
    for y in 0..h {
        let (columns, footprints) = scene.row_footprints(y);
        for (x, fp) in columns.into_iter().zip(footprints) {
            let i = y * w + x;
            let p_max = fp.corners().iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            let bound = bounds::footprint_bound(&fbm, p_max, 16.0);
            let err = (gpu_panel.values[i] - cpu_panel.values[i]).abs();
            if err / bound > worst.0 {
                worst = (err / bound, i);
            }
            if err > bound {
                outside.push(format!(
                    "pixel ({x}, {y}): GPU {} CPU {} (bound {bound:.3e})",
                    gpu_panel.values[i], cpu_panel.values[i]
                ));
            }
        }
    }
    let identical =
        gpu_panel.values.iter().zip(&cpu_panel.values).filter(|(a, b)| gray(**a) == gray(**b)).count();
    println!(
        "pixels: {} of {} within the bound of the CPU panel's (worst {:.3} of its bound, pixel {}); {identical} of {} \
         the same 8-bit grey",
        w * h - outside.len(),
        w * h,
        worst.0,
        worst.1,
        w * h
    );
    for line in outside.iter().take(10) {
        println!("  outside: {line}");
    }

    let started = Instant::now();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let truth = scene.supersampled_parallel(args.truth, args.truth, 0x5eed, threads, &|_| {});
    let (gpu_rmse, cpu_rmse) = (rmse(&gpu_panel, &truth), rmse(&cpu_panel, &truth));
    let ratio = gpu_rmse / cpu_rmse;
    println!(
        "RMSE against the {0}×{0} ground truth ({1:.1} s): GPU {gpu_rmse:.5}, CPU inoise panel {cpu_rmse:.5} ({ratio:.4}×)",
        args.truth,
        started.elapsed().as_secs_f64()
    );
    let ok = outside.is_empty() && ratio <= 1.05;
    println!("{}", if ok { "checks passed" } else { "CHECK FAILED" });
    Ok(ok)
}

fn main() {
    match run() {
        Ok(true) => {}
        Ok(false) => std::process::exit(1),
        Err(e) => {
            eprintln!("gpu_figure1: {e}");
            eprintln!("{USAGE}");
            std::process::exit(2);
        }
    }
}
