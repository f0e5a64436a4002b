//! The scene of Figure 1 and its four renderings: a ground plane textured with fBm, seen from
//! a camera looking towards the horizon. Shared by `examples/figure1` and `tests/suite/figure1.rs`.

use std::ops::{Add, Mul};

use inoise::{Fbm, Footprint, Perlin};

/// A 3-vector, the little of one the camera needs (glam interoperates with the library too,
/// see the README; the example does without it to build in less time).
#[derive(Clone, Copy, Debug, PartialEq)]
struct DVec3 {
    x: f64,
    y: f64,
    z: f64,
}

impl DVec3 {
    const fn new(x: f64, y: f64, z: f64) -> Self {
        Self { x, y, z }
    }

    fn cross(self, o: Self) -> Self {
        Self::new(self.y * o.z - o.y * self.z, self.z * o.x - o.z * self.x, self.x * o.y - o.x * self.y)
    }

    fn normalize(self) -> Self {
        let length = (self.x * self.x + self.y * self.y + self.z * self.z).sqrt();
        length.recip() * self
    }
}

impl Add for DVec3 {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Mul<DVec3> for f64 {
    type Output = DVec3;
    fn mul(self, v: DVec3) -> DVec3 {
        DVec3::new(self * v.x, self * v.y, self * v.z)
    }
}

/// Texture frequency: lattice cells per world unit at the base octave.
const TEXTURE_SCALE: f64 = 4.0;
/// Eye height above the plane, in world units.
const EYE_HEIGHT: f64 = 1.0;
/// Rays that miss the plane, or hit it beyond this distance, see the far-field value.
const FAR: f64 = 1e6;

/// The scene: camera and texture.
pub struct Scene {
    pub width: usize,
    pub height: usize,
    fbm: Fbm,
    eye: DVec3,
    forward: DVec3,
    right: DVec3,
    up: DVec3,
    tan_half_fov: f64,
    max_probes: usize,
}

/// Probes per footprint for the inoise panel: fewer than the library's default (16), the
/// setting of the README's Figure 1 table, where the error is under half of 4×4
/// supersampling's at about its cost.
pub const DEFAULT_PROBES: usize = 6;

/// The scene's camera and texture mapping, for renderers of the same scene elsewhere
/// (crates/inoise-gpu's `gpu_figure1`): rays through image points as [`Scene`] traces them.
#[allow(dead_code)] // used by crates/inoise-gpu/examples/gpu_figure1.rs
pub struct Camera {
    pub eye: [f64; 3],
    pub forward: [f64; 3],
    pub right: [f64; 3],
    pub up: [f64; 3],
    pub tan_half_fov: f64,
    /// Lattice cells per world unit.
    pub texture_scale: f64,
    /// Rays meeting the plane beyond this distance miss it.
    pub far: f64,
}

/// One rendering: texture values (not display values), row-major, and which pixels show ground.
#[derive(Default)]
pub struct Image {
    pub values: Vec<f64>,
    pub ground: Vec<bool>,
}

impl Scene {
    /// The default scene at `width × height` pixels: 8 octaves, lacunarity 2, gain 0.5; the
    /// horizon a fifth of the way down.
    #[allow(dead_code)] // used by examples/bump and tests/suite/figure1.rs
    pub fn new(width: usize, height: usize) -> Self {
        Self::with_yaw(width, height, 0.0)
    }

    /// The scene with the camera turned by `yaw_degrees` about the vertical axis, so that the
    /// pixels' footprints are sheared and rotated against the lattice.
    pub fn with_yaw(width: usize, height: usize, yaw_degrees: f64) -> Self {
        let fbm = Fbm::new(Perlin::improved(), 8, 2.0, 0.5).expect("constant fBm parameters are valid");
        let tan_half_fov = (30f64).to_radians().tan();
        // Pitch down so the horizon (direction with y = 0) lands at 1/5 of the height.
        let horizon_ndc = 1.0 - 2.0 * 0.2;
        let pitch = (horizon_ndc * tan_half_fov).atan();
        let yaw = yaw_degrees.to_radians();
        let forward = DVec3::new(yaw.sin() * pitch.cos(), -pitch.sin(), yaw.cos() * pitch.cos());
        let right = DVec3::new(yaw.cos(), 0.0, -yaw.sin());
        let up = forward.cross(right);
        Self {
            width,
            height,
            fbm,
            eye: DVec3::new(0.0, EYE_HEIGHT, 0.0),
            forward,
            right,
            up,
            tan_half_fov,
            max_probes: DEFAULT_PROBES,
        }
    }

    /// The camera.
    #[allow(dead_code)] // used by crates/inoise-gpu/examples/gpu_figure1.rs
    pub fn camera(&self) -> Camera {
        let v = |d: DVec3| [d.x, d.y, d.z];
        Camera {
            eye: v(self.eye),
            forward: v(self.forward),
            right: v(self.right),
            up: v(self.up),
            tan_half_fov: self.tan_half_fov,
            texture_scale: TEXTURE_SCALE,
            far: FAR,
        }
    }

    /// Texture coordinates where the ray through image point `(px, py)` (pixels, y down) meets
    /// the plane, or `None` if it misses it (or meets it beyond `FAR`).
    fn hit(&self, px: f64, py: f64) -> Option<[f64; 2]> {
        let aspect = self.width as f64 / self.height as f64;
        let nx = (2.0 * px / self.width as f64 - 1.0) * self.tan_half_fov * aspect;
        let ny = (1.0 - 2.0 * py / self.height as f64) * self.tan_half_fov;
        let dir = (self.forward + nx * self.right + ny * self.up).normalize();
        if dir.y >= 0.0 {
            return None;
        }
        let t = -self.eye.y / dir.y;
        if t > FAR {
            return None;
        }
        let p = self.eye + t * dir;
        Some([p.x * TEXTURE_SCALE, p.z * TEXTURE_SCALE])
    }

    /// The texture seen along a ray; the far field (sky and beyond `FAR`) is the texture's
    /// mean, 0.
    fn shade(&self, px: f64, py: f64) -> f64 {
        self.hit(px, py).map_or(0.0, |uv| self.fbm.fbm2(uv))
    }

    fn render(&self, mut pixel: impl FnMut(usize, usize) -> f64) -> Image {
        let values = (0..self.width * self.height).map(|i| pixel(i % self.width, i / self.width)).collect();
        self.image(values)
    }

    /// Point sampling at pixel centers.
    pub fn point(&self) -> Image {
        self.render(|x, y| self.shade(x as f64 + 0.5, y as f64 + 0.5))
    }

    /// At most `max_probes` box means per pixel footprint for [`Self::inoise`].
    ///
    /// # Errors
    /// The library's, for a count outside 1 to `Footprint::MAX_PROBES`.
    pub fn with_max_probes(self, max_probes: usize) -> Result<Self, inoise::FootprintError> {
        Footprint::from_corners([[0.0f64; 2]; 4]).with_max_probes(max_probes)?;
        Ok(Self { max_probes, ..self })
    }

    /// The mean of the fBm over each pixel, from the footprint its four corners' hits span
    /// (`Fbm::ifbm2_footprint`, a row at a time through the batch function): under
    /// perspective a footprint is far from a box, and the footprint mean weighs its far and
    /// near parts as the pixel does. A pixel with no corner on the ground sees the far field.
    pub fn inoise(&self) -> Image {
        let mut values = vec![0.0; self.width * self.height];
        let mut means = Vec::new();
        for (y, row) in values.chunks_mut(self.width).enumerate() {
            let (columns, footprints) = self.row_footprints(y);
            means.resize(footprints.len(), 0.0);
            inoise::simd::batch::ifbm2_footprint(&self.fbm, &footprints, &mut means)
                .expect("one mean per footprint");
            for (&x, &m) in columns.iter().zip(&means) {
                row[x] = m;
            }
        }
        let ground = (0..self.width * self.height)
            .map(|i| self.hit((i % self.width) as f64 + 0.5, (i / self.width) as f64 + 0.5).is_some())
            .collect();
        Image { values, ground }
    }

    /// The footprints of row `y`'s pixels with a corner on the ground, and their columns.
    pub fn row_footprints(&self, y: usize) -> (Vec<usize>, Vec<Footprint<f64, 2>>) {
        let (above, below) = (self.corner_row(y), self.corner_row(y + 1));
        (0..self.width)
            .filter(|&x| [above[x], above[x + 1], below[x], below[x + 1]].iter().any(Option::is_some))
            .map(|x| (x, self.footprint_of(&above, &below, x)))
            .unzip()
    }

    /// The hits of the pixel corners along row boundary `y`.
    fn corner_row(&self, y: usize) -> Vec<Option<[f64; 2]>> {
        (0..=self.width).map(|x| self.hit(x as f64, y as f64)).collect()
    }

    /// Pixel `x`'s footprint between the corner rows above and below it.
    fn footprint_of(
        &self,
        above: &[Option<[f64; 2]>],
        below: &[Option<[f64; 2]>],
        x: usize,
    ) -> Footprint<f64, 2> {
        self.footprint_from([above[x], above[x + 1], below[x + 1], below[x]], x)
    }

    /// The footprint of pixel column `x` from its corners' hits in footprint order (top left,
    /// top right, bottom right, bottom left); a corner that misses the plane lands at `FAR`.
    fn footprint_from(&self, hits: [Option<[f64; 2]>; 4], x: usize) -> Footprint<f64, 2> {
        let columns = [x, x + 1, x + 1, x];
        let mut corners = [[0.0; 2]; 4];
        for ((c, hit), cx) in corners.iter_mut().zip(hits).zip(columns) {
            *c = hit.unwrap_or_else(|| self.far_point(cx as f64));
        }
        let footprint = Footprint::from_corners(corners);
        // `max_probes` was checked by `with_max_probes`; the default is valid.
        footprint.with_max_probes(self.max_probes).unwrap_or(footprint)
    }

    /// Texture coordinates seen at image point `(px, py)`, if the ray meets the plane.
    #[allow(dead_code)] // used by examples/bump
    pub fn texture_point(&self, px: f64, py: f64) -> Option<[f64; 2]> {
        self.hit(px, py)
    }

    /// The texture.
    #[allow(dead_code)] // used by examples/bump
    pub fn fbm(&self) -> &Fbm {
        &self.fbm
    }

    /// Where a corner above the horizon is taken to land: ahead (along the camera's heading)
    /// at `FAR`.
    fn far_point(&self, cx: f64) -> [f64; 2] {
        let aspect = self.width as f64 / self.height as f64;
        let nx = (2.0 * cx / self.width as f64 - 1.0) * self.tan_half_fov * aspect;
        let heading = self.forward.x.hypot(self.forward.z);
        let (fx, fz) = (self.forward.x / heading, self.forward.z / heading);
        let (x, z) = (nx * self.right.x + fx, nx * self.right.z + fz);
        [x * FAR * TEXTURE_SCALE, z * FAR * TEXTURE_SCALE]
    }

    /// The mean of `n × m` stratified jittered samples per pixel (`seed` picks the jitter).
    pub fn supersampled(&self, n: usize, m: usize, seed: u64) -> Image {
        let mut rng = fastrand::Rng::with_seed(seed);
        self.render(|x, y| self.pixel_mean(x, y, n, m, &mut rng))
    }

    fn pixel_mean(&self, x: usize, y: usize, n: usize, m: usize, rng: &mut fastrand::Rng) -> f64 {
        let mut acc = 0.0;
        for i in 0..n {
            for j in 0..m {
                let px = x as f64 + (i as f64 + rng.f64()) / n as f64;
                let py = y as f64 + (j as f64 + rng.f64()) / m as f64;
                acc += self.shade(px, py);
            }
        }
        acc / (n * m) as f64
    }

    /// `supersampled` spread over `threads` bands of rows, calling `progress(rows_done)`.
    pub fn supersampled_parallel(
        &self,
        n: usize,
        m: usize,
        seed: u64,
        threads: usize,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Image {
        let rows_per_band = self.height.div_ceil(threads.max(1)).max(1);
        let done = std::sync::atomic::AtomicUsize::new(0);
        let mut values = vec![0.0; self.width * self.height];
        std::thread::scope(|s| {
            for (band, chunk) in values.chunks_mut(self.width * rows_per_band).enumerate() {
                let done = &done;
                s.spawn(move || {
                    let mut rng = fastrand::Rng::with_seed(seed.wrapping_add(band as u64));
                    for (r, row) in chunk.chunks_mut(self.width).enumerate() {
                        let y = band * rows_per_band + r;
                        for (x, v) in row.iter_mut().enumerate() {
                            *v = self.pixel_mean(x, y, n, m, &mut rng);
                        }
                        progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
                    }
                });
            }
        });
        let ground = (0..self.width * self.height)
            .map(|i| self.hit((i % self.width) as f64 + 0.5, (i / self.width) as f64 + 0.5).is_some())
            .collect();
        Image { values, ground }
    }
}

/// Sub-pixel samples per axis of [`Scene::pixel_stats`]: at the figures' finest octaves (about
/// 3 cells per pixel near the camera) some 20 per cell, where doubling them moves the
/// variances by under 0.1 %.
pub const VARIANCE_SAMPLES: usize = 64;

#[allow(dead_code)] // used by examples/bump and examples/figure3
impl Scene {
    /// Every `every`th pixel (row by row) whose four corners see the ground, with its
    /// footprint: the pixels a variance check measures.
    pub fn sampled_footprints(&self, every: usize) -> Vec<(usize, usize, Footprint<f64, 2>)> {
        let mut out = Vec::new();
        let mut k = 0usize;
        for y in 0..self.height {
            let (above, below) = (self.corner_row(y), self.corner_row(y + 1));
            for x in 0..self.width {
                if [above[x], above[x + 1], below[x], below[x + 1]].iter().all(Option::is_some) {
                    if k.is_multiple_of(every) {
                        out.push((x, y, self.footprint_of(&above, &below, x)));
                    }
                    k += 1;
                }
            }
        }
        out
    }

    /// The mean and variance over pixel `(x, y)` of each of `f`'s outputs at the texture
    /// points of its `VARIANCE_SAMPLES²` sub-pixel midpoints (the pixel's corners all on the
    /// ground, so every point is).
    pub fn pixel_stats<const K: usize>(
        &self,
        x: usize,
        y: usize,
        f: &dyn Fn([f64; 2]) -> [f64; K],
    ) -> [(f64, f64); K] {
        let m = VARIANCE_SAMPLES;
        let (mut sum, mut squares) = ([0.0; K], [0.0; K]);
        for i in 0..m {
            for j in 0..m {
                let (px, py) =
                    (x as f64 + (i as f64 + 0.5) / m as f64, y as f64 + (j as f64 + 0.5) / m as f64);
                let v = self.hit(px, py).map_or([f64::NAN; K], f);
                for k in 0..K {
                    sum[k] += v[k];
                    squares[k] += v[k] * v[k];
                }
            }
        }
        let n = (m * m) as f64;
        core::array::from_fn(|k| {
            let mean = sum[k] / n;
            (mean, squares[k] / n - mean * mean)
        })
    }
}

/// The worst and the median of relative errors `|model − truth| / truth` (sorted in place).
#[allow(dead_code)] // used by examples/bump and examples/figure3
pub fn worst_and_median(errors: &mut [f64]) -> (f64, f64) {
    errors.sort_by(f64::total_cmp);
    (errors.last().copied().unwrap_or(f64::NAN), errors.get(errors.len() / 2).copied().unwrap_or(f64::NAN))
}

/// RMS difference over the pixels whose center sees the ground.
pub fn rmse(a: &Image, b: &Image) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for ((x, y), g) in a.values.iter().zip(&b.values).zip(&a.ground) {
        if *g {
            sum += (x - y) * (x - y);
            n += 1;
        }
    }
    (sum / n.max(1) as f64).sqrt()
}

/// Display value of a texture value, 0–255.
pub fn gray(v: f64) -> u8 {
    ((0.5 + 0.9 * v).clamp(0.0, 1.0) * 255.0).round() as u8
}

#[allow(dead_code)] // used by the examples, not by tests/suite/figure1.rs
/// Writes 8-bit panels side by side (`cols` per row), 2-pixel white gutters: grey, or RGB
/// where the panels hold three bytes a pixel.
pub fn write_grid(
    path: &std::path::Path,
    panels: &[&[u8]],
    w: usize,
    h: usize,
    cols: usize,
) -> Result<(), String> {
    let rows = panels.len().div_ceil(cols);
    let c = if panels.first().is_some_and(|p| p.len() == 3 * w * h) { 3 } else { 1 };
    let (gw, gh) = (cols * w + (cols - 1) * 2, rows * h + (rows - 1) * 2);
    let mut pixels = vec![255u8; c * gw * gh];
    for (k, panel) in panels.iter().enumerate() {
        let (ox, oy) = ((k % cols) * (w + 2), (k / cols) * (h + 2));
        for y in 0..h {
            pixels[c * ((oy + y) * gw + ox)..][..c * w].copy_from_slice(&panel[c * y * w..][..c * w]);
        }
    }
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), gw as u32, gh as u32);
    enc.set_color(if c == 3 { png::ColorType::Rgb } else { png::ColorType::Grayscale });
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::High);
    let mut writer = enc.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&pixels).map_err(|e| e.to_string())
}

/// Each method's result and median run time in ms over `rounds` rounds (at least one), the
/// methods timed in turn within each round so that a change in the machine's speed reaches all
/// of them.
#[allow(dead_code)] // used by the examples, not by tests/suite/figure1.rs
pub fn timed_rounds<T: Default, const N: usize>(
    rounds: usize,
    methods: [&dyn Fn() -> T; N],
) -> [(T, f64); N] {
    let mut times = [(); N].map(|()| Vec::with_capacity(rounds.max(1)));
    let mut results: [T; N] = [(); N].map(|()| T::default());
    for _ in 0..rounds.max(1) {
        for ((method, t), r) in methods.iter().zip(&mut times).zip(&mut results) {
            let start = std::time::Instant::now();
            *r = method();
            t.push(start.elapsed().as_secs_f64() * 1e3);
        }
    }
    let mut out = [(); N].map(|()| (T::default(), 0.0));
    for ((o, r), t) in out.iter_mut().zip(results).zip(&mut times) {
        t.sort_by(f64::total_cmp);
        *o = (r, t[t.len() / 2]);
    }
    out
}

impl Scene {
    /// `pixel(x, y)` for every pixel of `rows`, row by row.
    #[allow(dead_code)] // used by examples/bump and examples/figure3
    pub fn pixels<T>(
        &self,
        rows: std::ops::Range<usize>,
        pixel: &(dyn Fn(usize, usize) -> T + Sync),
    ) -> Vec<T> {
        rows.flat_map(|y| (0..self.width).map(move |x| pixel(x, y))).collect()
    }

    /// [`Self::pixels`] of the whole image on `threads` threads, in bands of rows.
    #[allow(dead_code)] // used by examples/bump and examples/figure3
    pub fn pixels_parallel<T: Send>(
        &self,
        threads: usize,
        pixel: &(dyn Fn(usize, usize) -> T + Sync),
    ) -> Vec<T> {
        let band = self.height.div_ceil(threads.max(1)).max(1);
        std::thread::scope(|s| {
            let handles: Vec<_> = (0..self.height)
                .step_by(band)
                .map(|y0| s.spawn(move || self.pixels(y0..(y0 + band).min(self.height), pixel)))
                .collect();
            handles.into_iter().flat_map(|h| h.join().unwrap_or_default()).collect()
        })
    }

    /// `values` (one per pixel) as an image, with the pixels whose center sees the ground.
    pub fn image(&self, values: Vec<f64>) -> Image {
        let ground = (0..self.width * self.height)
            .map(|i| self.hit((i % self.width) as f64 + 0.5, (i / self.width) as f64 + 0.5).is_some())
            .collect();
        Image { values, ground }
    }
}

/// The flags the figure examples share.
#[allow(dead_code)] // used by the examples, not by tests/suite/figure1.rs
pub struct FigureArgs {
    pub width: usize,
    pub height: usize,
    pub out: std::path::PathBuf,
    pub truth: usize,
    pub yaw: f64,
    pub probes: usize,
    pub repeat: usize,
    pub json: bool,
}

/// What an example's own flag handler was given: the flag's value on demand.
#[allow(dead_code)] // used by the examples, not by tests/suite/figure1.rs
pub type NextValue<'a> = dyn FnMut() -> Result<String, String> + 'a;

#[allow(dead_code)] // used by the examples, not by tests/suite/figure1.rs
impl FigureArgs {
    /// A 320×200 image written to `out`, with a `truth`×`truth` supersampled reference.
    pub fn new(out: &str, truth: usize, repeat: usize) -> Self {
        Self {
            width: 320,
            height: 200,
            out: out.into(),
            truth,
            yaw: 0.0,
            probes: DEFAULT_PROBES,
            repeat,
            json: false,
        }
    }

    /// The command line parsed over these defaults; flags not shared go to `own(flag, value)`,
    /// which returns whether it knew the flag. `Ok(None)` means `--help` was asked for.
    pub fn parse(
        mut self,
        mut own: impl FnMut(&str, &mut NextValue) -> Result<bool, String>,
    ) -> Result<Option<Self>, String> {
        let mut it = std::env::args().skip(1);
        while let Some(flag) = it.next() {
            let mut value = || it.next().ok_or(format!("{flag} needs a value (try --help)"));
            match flag.as_str() {
                "--width" => self.width = parse_value(&flag, value()?)?,
                "--height" => self.height = parse_value(&flag, value()?)?,
                "--out" => self.out = value()?.into(),
                "--truth" => self.truth = parse_value(&flag, value()?)?,
                "--yaw" => {
                    self.yaw = parse_value(&flag, value()?)?;
                    if !self.yaw.is_finite() {
                        return Err("--yaw must be a finite number of degrees".into());
                    }
                }
                "--probes" => self.probes = parse_value(&flag, value()?)?,
                "--repeat" => self.repeat = parse_value(&flag, value()?)?,
                "--json" => self.json = true,
                "--help" | "-h" => return Ok(None),
                other => {
                    if !own(other, &mut value)? {
                        return Err(format!("unknown flag {other} (try --help)"));
                    }
                }
            }
        }
        if self.width < 4 || self.height < 4 || self.truth == 0 || self.repeat == 0 {
            return Err("width and height must be at least 4, truth and repeat at least 1".into());
        }
        Ok(Some(self))
    }

    /// The scene these flags describe.
    pub fn scene(&self) -> Result<Scene, String> {
        Scene::with_yaw(self.width, self.height, self.yaw)
            .with_max_probes(self.probes)
            .map_err(|e| format!("--probes: {e}"))
    }
}

/// `value` as the number `flag` takes, or an error naming the flag.
#[allow(dead_code)] // used by the examples, not by tests/suite/figure1.rs
pub fn parse_value<T: std::str::FromStr>(flag: &str, value: String) -> Result<T, String>
where
    T::Err: std::fmt::Display,
{
    value.parse().map_err(|e| format!("{flag}: {e} (found {value:?})"))
}

/// The shared flags and `--far`, [`inoise::FbmFilter`]'s threshold for stationary octaves: the
/// arguments of the filtered figures (`bump`, `figure3`).
#[allow(dead_code)] // used by examples/bump and examples/figure3
pub struct FilterArgs {
    pub fig: FigureArgs,
    pub far: f64,
    /// `--variance N`: check the filter's variances against quadrature over every `N`th
    /// footprint instead of rendering.
    pub variance: Option<usize>,
}

#[allow(dead_code)] // used by examples/bump and examples/figure3
impl FilterArgs {
    /// The command line, with a 24×24 truth and 3 rounds by default, flags of the example's
    /// own to `own` (as [`FigureArgs::parse`]); `Ok(None)` for `--help`.
    pub fn parse(
        out: &str,
        mut own: impl FnMut(&str, &mut NextValue) -> Result<bool, String>,
    ) -> Result<Option<Self>, String> {
        let (mut far, mut variance) = (inoise::FbmFilter::DEFAULT_FAR_CELLS, None);
        let fig = FigureArgs::new(out, 24, 3).parse(|flag, value| match flag {
            "--far" => {
                far = parse_value(flag, value()?)?;
                Ok(true)
            }
            "--variance" => {
                let every: usize = parse_value(flag, value()?)?;
                if every == 0 {
                    return Err("--variance needs a stride of at least 1, found 0".into());
                }
                variance = Some(every);
                Ok(true)
            }
            _ => own(flag, value),
        })?;
        Ok(fig.map(|fig| Self { fig, far, variance }))
    }

    /// The scene and the filter of its texture these flags describe.
    pub fn scene(&self) -> Result<(Scene, inoise::FbmFilter), String> {
        let scene = self.fig.scene()?;
        let filter = inoise::FbmFilter::new(*scene.fbm())
            .with_far_cells(self.far)
            .map_err(|e| format!("--far: {e}"))?;
        Ok((scene, filter))
    }
}
