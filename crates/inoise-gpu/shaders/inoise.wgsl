// inoise for shaders: Perlin noise, its exact mean over a box and its derivatives, fBm and
// its box and footprint means, in f32 (docs/GPU.md). The one definition: the GLSL and HLSL
// files beside it are generated from this one (crates/inoise-gpu, `--regenerate`).
//
// The field is a uniform buffer (`InoiseField`, filled by `inoise_gpu::FieldBuffer` or
// `FieldBuffer.bytes()` of the same layout): the permutation, the prefix sums of the
// gradients along it, the period and the fade. An fBm's octaves are a second one
// (`InoiseFbm`). Every public function starts with `inoise_`.

struct InoiseField {
    // Entry i of the permutation at perm[i / 4][i % 4].
    perm: array<vec4<u32>, 64>,
    // prefix2[k].xy = Σ_{i<k} grad2(P[i]); prefix3[k].xyz the same of grad3 (exact: multiples
    // of ½, and both sums are 0 at k = 256).
    prefix2: array<vec4<f32>, 257>,
    prefix3: array<vec4<f32>, 257>,
    // The period of each axis, 1 to 256 (256: the plain field).
    period: vec4<u32>,
    // 0: the quintic fade 6t⁵ − 15t⁴ + 10t³; 1: the cubic 3t² − 2t³.
    fade: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

struct InoiseOctave {
    // i · (0.3183…, 0.5774…, 0.7071…), rounded to f32.
    shift: vec4<f32>,
    // The period of this octave's field per axis (grows with the lacunarity, see Fbm::tiles).
    period: vec4<u32>,
    frequency: f32,
    amplitude: f32,
    pad0: f32,
    pad1: f32,
}

struct InoiseFbm {
    octaves: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
    octave: array<InoiseOctave, 16>,
}

@group(0) @binding(0) var<uniform> inoise_field: InoiseField;
@group(0) @binding(1) var<uniform> inoise_fbm: InoiseFbm;

// ---------------------------------------------------------------------------------------
// Lattice, hashes and gradients

fn inoise_perm(i: u32) -> u32 {
    let k = i & 255u;
    return inoise_field.perm[k >> 2u][k & 3u];
}

fn inoise_grad2(h: u32) -> vec2<f32> {
    let k = h & 7u;
    // (±1, ±½) for k < 4, (±½, ±1) above; bit 0 negates x, bit 1 negates y.
    var g = select(vec2<f32>(1.0, 0.5), vec2<f32>(0.5, 1.0), k >= 4u);
    if ((k & 1u) != 0u) { g.x = -g.x; }
    if ((k & 2u) != 0u) { g.y = -g.y; }
    return g;
}

fn inoise_grad3(h: u32) -> vec3<f32> {
    // Perlin's grad() of ImprovedNoise (2002): u = h < 8 ? x : y,
    // v = h < 4 ? y : (h == 12 || h == 14 ? x : z), negated by bits 0 and 1.
    let k = h & 15u;
    var g = vec3<f32>(0.0, 0.0, 0.0);
    let su = select(1.0, -1.0, (k & 1u) != 0u);
    let sv = select(1.0, -1.0, (k & 2u) != 0u);
    if (k < 8u) { g.x = su; } else { g.y = su; }
    if (k < 4u) { g.y = sv; } else if (k == 12u || k == 14u) { g.x = sv; } else { g.z = sv; }
    return g;
}

fn inoise_is_finite(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u;
}

fn inoise_nan() -> f32 {
    return bitcast<f32>(0x7fc00000u);
}

// x = cell + t exactly, t in [0, 1) (for x in [−2^−25, 0), x + 1 rounds to 1: the lattice
// point 0 instead), as the CPU's f32 split does.
struct InoiseSplit {
    cell: f32,
    t: f32,
}

fn inoise_split(x: f32) -> InoiseSplit {
    var cell = floor(x);
    var t = x - cell;
    if (t >= 1.0) {
        cell = cell + 1.0;
        t = 0.0;
    }
    return InoiseSplit(cell, t);
}

// cell mod period (1 to 256) for an integer-valued f32 of any magnitude, exactly: by
// integers below 2^24, beyond as significand · 2^k with 2^k mod period by doubling.
fn inoise_residue(cell: f32, period: u32) -> u32 {
    let a = abs(cell);
    var r = 0u;
    if (a < 16777216.0) {
        r = u32(a) % period;
    } else {
        let bits = bitcast<u32>(a);
        let m = (bits & 0x7fffffu) | 0x800000u;
        let k = min(((bits >> 23u) & 0xffu) - 150u, 105u);
        var p2 = 1u % period;
        for (var i = 0u; i < k; i = i + 1u) {
            p2 = (p2 * 2u) % period;
        }
        r = ((m % period) * p2) % period;
    }
    if (cell < 0.0 && r != 0u) {
        r = period - r;
    }
    return r;
}

// ---------------------------------------------------------------------------------------
// The fade and the corner weights: (w_lo, w_hi, ψ_lo, ψ_hi) of a cell's two corners, at a
// point or averaged over a piece [u0, u1], each from the nearer side of the cell (the
// mirror image 1 − t where t ≥ ½), the CPU's f32 operations in its order.

fn inoise_quintic() -> bool {
    return inoise_field.fade == 0u;
}

fn inoise_curve(t: f32) -> f32 {
    if (inoise_quintic()) {
        return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
    }
    return t * t * (3.0 - 2.0 * t);
}

fn inoise_curve_slope(t: f32) -> f32 {
    if (inoise_quintic()) {
        let u = t * (t - 1.0);
        return 30.0 * u * u;
    }
    return 6.0 * t * (1.0 - t);
}

fn inoise_mirror(m: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(m.y, m.x, 0.0 - m.w, 0.0 - m.z);
}

fn inoise_mirror_slope(m: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(0.0 - m.y, 0.0 - m.x, m.w, m.z);
}

fn inoise_at(t: f32) -> vec4<f32> {
    let far = !(t < 0.5);
    let v = select(t, 1.0 - t, far);
    let f = inoise_curve(v);
    let w_lo = 1.0 - f;
    let m = vec4<f32>(w_lo, f, v * w_lo, (v - 1.0) * f);
    return select(m, inoise_mirror(m), far);
}

fn inoise_at_slope(t: f32) -> vec4<f32> {
    let far = !(t < 0.5);
    let v = select(t, 1.0 - t, far);
    let f = inoise_curve(v);
    let d = inoise_curve_slope(v);
    let m = vec4<f32>(0.0 - d, d, 1.0 - f - v * d, f + (v - 1.0) * d);
    return select(m, inoise_mirror_slope(m), far);
}

fn inoise_mean_one_sided(u0: f32, u1: f32) -> vec4<f32> {
    let s1 = u1 + u0;
    let p2 = u0 * u0;
    let q2 = u1 * u1;
    let p3 = p2 * u0;
    let s2 = q2 + u0 * s1;
    let s3 = (q2 + p2) * s1;
    let s4 = q2 * s2 + p3 * s1;
    var f = 0.0;
    var tf = 0.0;
    if (inoise_quintic()) {
        let p4 = p2 * p2;
        let s5 = q2 * s3 + p4 * s1;
        let s6 = q2 * s4 + p4 * u0 * s1;
        f = 2.5 * s3 - 3.0 * s4 + s5;
        tf = 2.0 * s4 - 2.5 * s5 + 0.857142866 * s6;
    } else {
        f = s2 - 0.5 * s3;
        tf = 0.75 * s3 - 0.4 * s4;
    }
    let t = 0.5 * s1;
    return vec4<f32>(1.0 - f, f, t - tf, tf - f);
}

fn inoise_mean(u0: f32, u1: f32) -> vec4<f32> {
    let far = 1.0 < u0 + u1;
    let m = inoise_mean_one_sided(select(u0, 1.0 - u1, far), select(u1, 1.0 - u0, far));
    return select(m, inoise_mirror(m), far);
}

fn inoise_mean_from_zero(u: f32) -> vec4<f32> {
    let u2 = u * u;
    let u3 = u2 * u;
    var f = 0.0;
    var tf = 0.0;
    if (inoise_quintic()) {
        f = u3 * (2.5 + u * (u - 3.0));
        tf = u3 * u * (2.0 + u * (0.857142866 * u - 2.5));
    } else {
        f = u2 * (1.0 - 0.5 * u);
        tf = u3 * (0.75 - 0.4 * u);
    }
    return vec4<f32>(1.0 - f, f, 0.5 * u - tf, tf - f);
}

fn inoise_mean_to_one(u: f32) -> vec4<f32> {
    return inoise_mirror(inoise_mean_from_zero(1.0 - u));
}

fn inoise_mean_slope_one_sided(u0: f32, u1: f32) -> vec4<f32> {
    let s1 = u1 + u0;
    let p2 = u0 * u0;
    let q2 = u1 * u1;
    let p3 = p2 * u0;
    let s2 = q2 + u0 * s1;
    let s3 = (q2 + p2) * s1;
    var f = 0.0;
    var d = 0.0;
    var td = 0.0;
    if (inoise_quintic()) {
        let s4 = q2 * s2 + p3 * s1;
        let p4 = p2 * p2;
        let s5 = q2 * s3 + p4 * s1;
        f = 2.5 * s3 - 3.0 * s4 + s5;
        d = 6.0 * s4 - 15.0 * s3 + 10.0 * s2;
        td = 5.0 * s5 - 12.0 * s4 + 7.5 * s3;
    } else {
        f = s2 - 0.5 * s3;
        d = 3.0 * s1 - 2.0 * s2;
        td = 2.0 * s2 - 1.5 * s3;
    }
    return vec4<f32>(0.0 - d, d, 1.0 - f - td, f + td - d);
}

fn inoise_mean_slope(u0: f32, u1: f32) -> vec4<f32> {
    let far = 1.0 < u0 + u1;
    let m = inoise_mean_slope_one_sided(select(u0, 1.0 - u1, far), select(u1, 1.0 - u0, far));
    return select(m, inoise_mirror_slope(m), far);
}

fn inoise_mean_slope_to_one(u: f32) -> vec4<f32> {
    return inoise_mirror_slope(inoise_mean_slope_one_sided(0.0, 1.0 - u));
}

fn inoise_mean_slope_from_zero(u: f32) -> vec4<f32> {
    return inoise_mean_slope_one_sided(0.0, u);
}

// ---------------------------------------------------------------------------------------
// Point noise: the 2^D corners' g·(p − L), lerped axis by axis from the last, with the
// gradient carried up the same lerps (docs/MATH.md §7).

// An axis of a point: the residues of its cell's two lattice points and the weights
// (w0, w1, f′(t)) and t.
struct InoisePointAxis {
    lo: u32,
    hi: u32,
    t: f32,
    w0: f32,
    w1: f32,
    slope: f32,
}

fn inoise_point_axis(x: f32, period: u32) -> InoisePointAxis {
    let s = inoise_split(x);
    let lo = inoise_residue(s.cell, period);
    let hi = (lo + 1u) % period;
    let near = s.t < 0.5;
    let f = inoise_curve(select(1.0 - s.t, s.t, near));
    let w1 = select(f, 1.0 - f, !near);
    let w0 = select(1.0 - f, f, !near);
    return InoisePointAxis(lo, hi, s.t, w0, w1, inoise_curve_slope(s.t));
}

// (value, ∂x, ∂y) at p on a field of the given periods.
fn inoise_point2(p: vec2<f32>, period: vec2<u32>) -> vec3<f32> {
    if (!inoise_is_finite(p.x) || !inoise_is_finite(p.y)) {
        return vec3<f32>(inoise_nan());
    }
    let ax = inoise_point_axis(p.x, period.x);
    let ay = inoise_point_axis(p.y, period.y);
    var dots: array<f32, 4>;
    var g: array<vec2<f32>, 4>;
    // The hash chain's first level, once per side of x.
    let h0 = array<u32, 2>(inoise_perm(ax.lo), inoise_perm(ax.hi));
    for (var c = 0u; c < 4u; c = c + 1u) {
        let hx = (c & 2u) != 0u;
        let hy = (c & 1u) != 0u;
        let h = inoise_perm(h0[c >> 1u] + select(ay.lo, ay.hi, hy));
        let gr = inoise_grad2(h);
        let dx = select(ax.t, ax.t - 1.0, hx);
        let dy = select(ay.t, ay.t - 1.0, hy);
        dots[c] = gr.x * dx + gr.y * dy;
        g[c] = gr;
    }
    // Along y: corners (0, 1) and (2, 3).
    var d2: array<f32, 2>;
    var g2: array<vec2<f32>, 2>;
    for (var j = 0u; j < 2u; j = j + 1u) {
        let a = dots[2u * j];
        let b = dots[2u * j + 1u];
        var gj = vec2<f32>(ay.w0 * g[2u * j].x + ay.w1 * g[2u * j + 1u].x,
                           ay.w0 * g[2u * j].y + ay.w1 * g[2u * j + 1u].y);
        gj.y = gj.y + ay.slope * (b - a);
        g2[j] = gj;
        d2[j] = ay.w0 * a + ay.w1 * b;
    }
    let a = d2[0];
    let b = d2[1];
    var gr = vec2<f32>(ax.w0 * g2[0].x + ax.w1 * g2[1].x, ax.w0 * g2[0].y + ax.w1 * g2[1].y);
    gr.x = gr.x + ax.slope * (b - a);
    return vec3<f32>(ax.w0 * a + ax.w1 * b, gr);
}

// (value, ∂x, ∂y, ∂z) at p on a field of the given periods.
fn inoise_point3(p: vec3<f32>, period: vec3<u32>) -> vec4<f32> {
    if (!inoise_is_finite(p.x) || !inoise_is_finite(p.y) || !inoise_is_finite(p.z)) {
        return vec4<f32>(inoise_nan());
    }
    let ax = inoise_point_axis(p.x, period.x);
    let ay = inoise_point_axis(p.y, period.y);
    let az = inoise_point_axis(p.z, period.z);
    var dots: array<f32, 8>;
    var g: array<vec3<f32>, 8>;
    // The hash chain's first two levels, once per side of x and of (x, y).
    let h0 = array<u32, 2>(inoise_perm(ax.lo), inoise_perm(ax.hi));
    var h1: array<u32, 4>;
    for (var i = 0u; i < 4u; i = i + 1u) {
        h1[i] = inoise_perm(h0[i >> 1u] + select(ay.lo, ay.hi, (i & 1u) != 0u));
    }
    for (var c = 0u; c < 8u; c = c + 1u) {
        let hx = (c & 4u) != 0u;
        let hy = (c & 2u) != 0u;
        let hz = (c & 1u) != 0u;
        let h = inoise_perm(h1[c >> 1u] + select(az.lo, az.hi, hz));
        let gr = inoise_grad3(h);
        let dx = select(ax.t, ax.t - 1.0, hx);
        let dy = select(ay.t, ay.t - 1.0, hy);
        let dz = select(az.t, az.t - 1.0, hz);
        dots[c] = gr.x * dx + gr.y * dy + gr.z * dz;
        g[c] = gr;
    }
    // Along z, then y, then x, each level halving the corners.
    var n = 4u;
    for (var e = 0u; e < 3u; e = e + 1u) {
        let axis = 2u - e;
        var w0 = az.w0;
        var w1 = az.w1;
        var sl = az.slope;
        if (axis == 1u) { w0 = ay.w0; w1 = ay.w1; sl = ay.slope; }
        if (axis == 0u) { w0 = ax.w0; w1 = ax.w1; sl = ax.slope; }
        for (var j = 0u; j < n; j = j + 1u) {
            let a = dots[2u * j];
            let b = dots[2u * j + 1u];
            let ga = g[2u * j];
            let gb = g[2u * j + 1u];
            var gj = vec3<f32>(w0 * ga.x + w1 * gb.x, w0 * ga.y + w1 * gb.y, w0 * ga.z + w1 * gb.z);
            gj[axis] = gj[axis] + sl * (b - a);
            g[j] = gj;
            dots[j] = w0 * a + w1 * b;
        }
        n = n / 2u;
    }
    return vec4<f32>(dots[0], g[0]);
}

// ---------------------------------------------------------------------------------------
// Box means (docs/MATH.md §2–§5): per axis the mean weights Ŵ, Ψ̂ of the lattice points
// the interval's ends touch (at most 4) and, for an interval crossing two lattice lines or
// more, the interior's runs of residues (Ŵ = 1/width, Ψ̂ = 0; at most 3: the rest of the
// count mod the period, which may wrap, and every residue for whole periods of a periodic
// axis). Then the contraction Σ_L Σ_k g_k(L) Ψ̂_k Π_{e≠k} Ŵ_e, nested from the first axis,
// each level summing the one below it: a run on the last axis is a window of the prefix
// sums, a run in y above a run in x a window of the prefix sums of H(m) (3D). Every loop is
// bounded by the period: a box of any size costs at most a fixed number of lookups.

struct InoiseAxis {
    // The boundary points' residues and weights, their count in `n`.
    r: vec4<u32>,
    w: vec4<f32>,
    psi: vec4<f32>,
    // The weights' derivatives, for a shift of the interval.
    dw: vec4<f32>,
    dpsi: vec4<f32>,
    n: u32,
    // Runs of residues [start, start + len) (within the period) and their weight.
    run_start: vec3<u32>,
    run_len: vec3<u32>,
    run_w: vec3<f32>,
}

fn inoise_across(ta: f32, tb: f32, ma: vec4<f32>, mb: vec4<f32>) -> array<vec3<f32>, 2> {
    let la = 1.0 - ta;
    let lb = tb;
    let inv = 1.0 / (la + lb);
    let fa = la * inv;
    let fb = lb * inv;
    return array<vec3<f32>, 2>(
        vec3<f32>(fa * ma.x, fa * ma.y + fb * mb.x, fb * mb.y),
        vec3<f32>(fa * ma.z, fa * ma.w + fb * mb.z, fb * mb.w),
    );
}

fn inoise_axis(lo: f32, hi: f32, period: u32) -> InoiseAxis {
    var ax: InoiseAxis;
    ax.run_len = vec3<u32>(0u);
    ax.run_start = vec3<u32>(0u);
    ax.run_w = vec3<f32>(0.0);
    let le = lo <= hi;
    let a = select(hi, lo, le);
    let b = select(lo, hi, le);
    let sa = inoise_split(a);
    let sb = inoise_split(b);
    let ra = inoise_residue(sa.cell, period);
    let ta = sa.t;
    let tb = sb.t;
    let same = sa.cell == sb.cell;
    // At most one lattice line crossed: the small-box kernel's 2 or 3 points.
    if (same || sb.cell - sa.cell == 1.0) {
        ax.r = vec4<u32>(ra, (ra + 1u) % period, (ra + 2u) % period, 0u);
        var w: vec3<f32>;
        var psi: vec3<f32>;
        var dw: vec3<f32>;
        var dpsi: vec3<f32>;
        if (same) {
            ax.n = 2u;
            var m = inoise_mean(ta, tb);
            var s = inoise_mean_slope(ta, tb);
            if (ta == tb) {
                m = inoise_at(ta);
                s = inoise_at_slope(ta);
            }
            w = vec3<f32>(m.x, m.y, 0.0);
            psi = vec3<f32>(m.z, m.w, 0.0);
            dw = vec3<f32>(s.x, s.y, 0.0);
            dpsi = vec3<f32>(s.z, s.w, 0.0);
        } else {
            ax.n = 3u;
            let m = inoise_across(ta, tb, inoise_mean_to_one(ta), inoise_mean_from_zero(tb));
            let s = inoise_across(ta, tb, inoise_mean_slope_to_one(ta), inoise_mean_slope_from_zero(tb));
            w = m[0];
            psi = m[1];
            dw = s[0];
            dpsi = s[1];
        }
        ax.w = vec4<f32>(w, 0.0);
        ax.psi = vec4<f32>(psi, 0.0);
        ax.dw = vec4<f32>(dw, 0.0);
        ax.dpsi = vec4<f32>(dpsi, 0.0);
        return ax;
    }
    // Two lines or more: the points ca, ca + 1, cb, cb + 1 from the end pieces [ta, 1] of
    // cell ca and [0, tb] of cell cb and the whole cells beside them (means ½ for w,
    // ±c for ψ, −1 and 1 for w′, 0 for ψ′), all over the width.
    let rb = inoise_residue(sb.cell, period);
    // 1 / (b − a), halved first so that a box wider than f32's range stays finite.
    let inv = 0.5 / (0.5 * b - 0.5 * a);
    let la = 1.0 - ta;
    let lb = tb;
    let ma = inoise_mean_to_one(ta);
    let mb = inoise_mean_from_zero(tb);
    let sla = inoise_mean_slope_to_one(ta);
    let slb = inoise_mean_slope_from_zero(tb);
    let c = select(0.15, 0.142857149, inoise_quintic());
    ax.n = 4u;
    ax.r = vec4<u32>(ra, (ra + 1u) % period, rb, (rb + 1u) % period);
    ax.w = vec4<f32>(la * ma.x, la * ma.y + 0.5, 0.5 + lb * mb.x, lb * mb.y) * inv;
    ax.psi = vec4<f32>(la * ma.z, la * ma.w + c, lb * mb.z - c, lb * mb.w) * inv;
    ax.dw = vec4<f32>(la * sla.x, la * sla.y - 1.0, 1.0 + lb * slb.x, lb * slb.y) * inv;
    ax.dpsi = vec4<f32>(la * sla.z, la * sla.w, lb * slb.z, lb * slb.w) * inv;
    // The interior points ca + 2 … cb − 1: their count mod the period from the residues,
    // exactly; whole periods (a periodic axis only: on the plain field they add 0).
    let start = (ra + 2u) % period;
    let rest = (rb + 2u * period - ra - 2u) % period;
    var whole = 0.0;
    if (period < 256u) {
        let count = sb.cell - sa.cell - 2.0;
        whole = max(round((count - f32(rest)) / f32(period)), 0.0);
    }
    let run_w = inv;
    // At most 1 / period: a count beyond f32's range (its rounding) weighs each residue so,
    // and so does a box wider than 2^100 cells, whose 1 / width a GPU may flush to 0.
    let huge = 0.5 * b - 0.5 * a > 1.0e30;
    let every = select(0.0, 1.0 / f32(period), period < 256u);
    let whole_w = select(min(whole * inv, 1.0 / f32(period)), every, huge);
    let first = min(rest, period - start);
    ax.run_start = vec3<u32>(start, 0u, 0u);
    ax.run_len = vec3<u32>(first, rest - first, select(0u, period, whole_w != 0.0));
    ax.run_w = vec3<f32>(run_w, run_w, whole_w);
    return ax;
}

// Σ_{k<len} g(P[(start + k) mod 256]) for the 2D (dim 2) or 3D gradients' component c.
fn inoise_window(start: u32, len: u32, dim: u32, c: u32) -> f32 {
    let s = start & 255u;
    var e = s + len;
    if (e > 256u) { e = e - 256u; }
    if (dim == 2u) {
        return inoise_field.prefix2[e][c] - inoise_field.prefix2[s][c];
    }
    return inoise_field.prefix3[e][c] - inoise_field.prefix3[s][c];
}

// The weights of boundary point i, or their derivatives.
fn inoise_weights(ax: InoiseAxis, i: u32, slope: bool) -> vec2<f32> {
    if (slope) {
        return vec2<f32>(ax.dw[i], ax.dpsi[i]);
    }
    return vec2<f32>(ax.w[i], ax.psi[i]);
}

// The contraction in 2D with axis x's or y's weights replaced by their derivatives
// (`sx`, `sy`; the runs' derivatives are 0).
fn inoise_contract2(x: InoiseAxis, y: InoiseAxis, sx: bool, sy: bool) -> f32 {
    var mixed = 0.0;
    for (var i = 0u; i < 4u; i = i + 1u) {
        if (i < x.n) {
        let hx = inoise_perm(x.r[i]);
        // Σ_y Ŵ_y g_x and Σ_y Ψ̂_y g_y below this point.
        var r0 = 0.0;
        var rm = 0.0;
        for (var j = 0u; j < y.n; j = j + 1u) {
            let g = inoise_grad2(inoise_perm(hx + y.r[j]));
            let wy = inoise_weights(y, j, sy);
            r0 = r0 + wy.x * g.x;
            rm = rm + wy.y * g.y;
        }
        if (!sy) {
            for (var k = 0u; k < 3u; k = k + 1u) {
                if (y.run_len[k] > 0u) {
                    r0 = r0 + y.run_w[k] * inoise_window(hx + y.run_start[k], y.run_len[k], 2u, 0u);
                }
            }
        }
        let wx = inoise_weights(x, i, sx);
        mixed = mixed + (wx.x * rm + wx.y * r0);
    }
    }
    if (!sx) {
        // Runs in x (Ψ̂ = 0) meet y's boundary points only.
        for (var k = 0u; k < 3u; k = k + 1u) {
            var sum = 0.0;
            for (var r = x.run_start[k]; r < x.run_start[k] + x.run_len[k]; r = r + 1u) {
                let hx = inoise_perm(r);
                for (var j = 0u; j < 4u; j = j + 1u) {
        if (j < y.n) {
                    let g = inoise_grad2(inoise_perm(hx + y.r[j]));
                    sum = sum + inoise_weights(y, j, sy).y * g.y;
                }
    }
            }
            if (x.run_len[k] > 0u) {
                mixed = mixed + x.run_w[k] * sum;
            }
        }
    }
    return mixed;
}

// The innermost level in 3D at hash prefix h: (Σ Ŵ_z g_x, Σ Ŵ_z g_y, Σ Ψ̂_z g_z).
fn inoise_rows_z(z: InoiseAxis, h: u32, sz: bool) -> vec3<f32> {
    var r = vec3<f32>(0.0);
    for (var k = 0u; k < 4u; k = k + 1u) {
        if (k < z.n) {
        let g = inoise_grad3(inoise_perm(h + z.r[k]));
        let wz = inoise_weights(z, k, sz);
        r.x = r.x + wz.x * g.x;
        r.y = r.y + wz.x * g.y;
        r.z = r.z + wz.y * g.z;
    }
    }
    if (!sz) {
        for (var k = 0u; k < 3u; k = k + 1u) {
            if (z.run_len[k] > 0u) {
                r.x = r.x + z.run_w[k] * inoise_window(h + z.run_start[k], z.run_len[k], 3u, 0u);
                r.y = r.y + z.run_w[k] * inoise_window(h + z.run_start[k], z.run_len[k], 3u, 1u);
            }
        }
    }
    return r;
}

// The middle level in 3D at hash prefix h (y's boundary points only):
// (Σ Ŵ_y r_x, Σ Ŵ_y r_mixed + Ψ̂_y r_y).
fn inoise_rows_y_points(y: InoiseAxis, z: InoiseAxis, h: u32, sy: bool, sz: bool) -> vec2<f32> {
    var r0 = 0.0;
    var rm = 0.0;
    for (var j = 0u; j < 4u; j = j + 1u) {
        if (j < y.n) {
        let sub = inoise_rows_z(z, inoise_perm(h + y.r[j]), sz);
        let wy = inoise_weights(y, j, sy);
        r0 = r0 + wy.x * sub.x;
        rm = rm + (wy.x * sub.z + wy.y * sub.y);
    }
    }
    return vec2<f32>(r0, rm);
}

fn inoise_contract3(x: InoiseAxis, y: InoiseAxis, z: InoiseAxis, sx: bool, sy: bool, sz: bool) -> f32 {
    var mixed = 0.0;
    for (var i = 0u; i < 4u; i = i + 1u) {
        if (i < x.n) {
        let hx = inoise_perm(x.r[i]);
        var rows = inoise_rows_y_points(y, z, hx, sy, sz);
        if (!sy) {
            for (var k = 0u; k < 3u; k = k + 1u) {
                var r0 = 0.0;
                var rm = 0.0;
                for (var r = y.run_start[k]; r < y.run_start[k] + y.run_len[k]; r = r + 1u) {
                    let sub = inoise_rows_z(z, inoise_perm(hx + r), sz);
                    r0 = r0 + sub.x;
                    rm = rm + sub.z;
                }
                if (y.run_len[k] > 0u) {
                    rows = rows + y.run_w[k] * vec2<f32>(r0, rm);
                }
            }
        }
        let wx = inoise_weights(x, i, sx);
        mixed = mixed + (wx.x * rows.y + wx.y * rows.x);
    }
    }
    if (sx || (x.run_len.x + x.run_len.y + x.run_len.z) == 0u) {
        return mixed;
    }
    // Runs in x: y's boundary points level by level; y's runs meet z's boundary points only,
    // Σ_j H(P[hx + j]) with H(m) = Σ_k Ψ̂_z g_z(P[m + r_k]), a window of its prefix sums.
    let y_runs = !sy && (y.run_len.x + y.run_len.y + y.run_len.z) > 0u;
    var q: array<f32, 257>;
    q[0] = 0.0;
    if (y_runs) {
        for (var u = 0u; u < 256u; u = u + 1u) {
            let m = inoise_perm(u);
            var hm = 0.0;
            for (var k = 0u; k < 4u; k = k + 1u) {
        if (k < z.n) {
                hm = hm + inoise_weights(z, k, sz).y * inoise_grad3(inoise_perm(m + z.r[k])).z;
            }
    }
            q[u + 1u] = q[u] + hm;
        }
    }
    for (var k = 0u; k < 3u; k = k + 1u) {
        var sum = 0.0;
        for (var r = x.run_start[k]; r < x.run_start[k] + x.run_len[k]; r = r + 1u) {
            let hx = inoise_perm(r);
            var rm = inoise_rows_y_points(y, z, hx, sy, sz).y;
            if (y_runs) {
                for (var l = 0u; l < 3u; l = l + 1u) {
                    if (y.run_len[l] > 0u) {
                        let s = (hx + y.run_start[l]) & 255u;
                        let e = s + y.run_len[l];
                        var win = q[min(e, 256u)] - q[s];
                        if (e > 256u) { win = win + q[e - 256u]; }
                        rm = rm + y.run_w[l] * win;
                    }
                }
            }
            sum = sum + rm;
        }
        if (x.run_len[k] > 0u) {
            mixed = mixed + x.run_w[k] * sum;
        }
    }
    return mixed;
}

// (mean, ∂x, ∂y) over the box between lo and hi (corners in any order); with `grad` false
// only the mean (the gradient 0).
fn inoise_box2(lo: vec2<f32>, hi: vec2<f32>, period: vec2<u32>, grad: bool) -> vec3<f32> {
    if (all(lo == hi)) {
        return inoise_point2(lo, period);
    }
    if (!inoise_is_finite(lo.x) || !inoise_is_finite(lo.y) || !inoise_is_finite(hi.x) || !inoise_is_finite(hi.y)) {
        return vec3<f32>(inoise_nan());
    }
    let x = inoise_axis(lo.x, hi.x, period.x);
    let y = inoise_axis(lo.y, hi.y, period.y);
    let v = inoise_contract2(x, y, false, false);
    if (!grad) {
        return vec3<f32>(v, 0.0, 0.0);
    }
    return vec3<f32>(v, inoise_contract2(x, y, true, false), inoise_contract2(x, y, false, true));
}

// (mean, ∂x, ∂y, ∂z) over the box between lo and hi, as inoise_box2.
fn inoise_box3(lo: vec3<f32>, hi: vec3<f32>, period: vec3<u32>, grad: bool) -> vec4<f32> {
    if (all(lo == hi)) {
        return inoise_point3(lo, period);
    }
    if (!inoise_is_finite(lo.x) || !inoise_is_finite(lo.y) || !inoise_is_finite(lo.z)
        || !inoise_is_finite(hi.x) || !inoise_is_finite(hi.y) || !inoise_is_finite(hi.z)) {
        return vec4<f32>(inoise_nan());
    }
    let x = inoise_axis(lo.x, hi.x, period.x);
    let y = inoise_axis(lo.y, hi.y, period.y);
    let z = inoise_axis(lo.z, hi.z, period.z);
    let v = inoise_contract3(x, y, z, false, false, false);
    if (!grad) {
        return vec4<f32>(v, 0.0, 0.0, 0.0);
    }
    return vec4<f32>(
        v,
        inoise_contract3(x, y, z, true, false, false),
        inoise_contract3(x, y, z, false, true, false),
        inoise_contract3(x, y, z, false, false, true),
    );
}

// ---------------------------------------------------------------------------------------
// fBm: Σ amplitude · noise(p · frequency + shift) over the octaves of `inoise_fbm`, in the
// CPU's order; the gradient scaled by amplitude · frequency. The box means are exact: each
// octave's mean over the box scaled by its frequency.

fn inoise_fbm2_at(p: vec2<f32>) -> vec3<f32> {
    var total = 0.0;
    var grad = vec2<f32>(0.0);
    for (var i = 0u; i < min(inoise_fbm.octaves, 16u); i = i + 1u) {
        let o = inoise_fbm.octave[i];
        let r = inoise_point2(p * o.frequency + o.shift.xy, o.period.xy);
        total = total + o.amplitude * r.x;
        let scale = o.amplitude * o.frequency;
        grad = grad + scale * r.yz;
    }
    return vec3<f32>(total, grad);
}

fn inoise_fbm3_at(p: vec3<f32>) -> vec4<f32> {
    var total = 0.0;
    var grad = vec3<f32>(0.0);
    for (var i = 0u; i < min(inoise_fbm.octaves, 16u); i = i + 1u) {
        let o = inoise_fbm.octave[i];
        let r = inoise_point3(p * o.frequency + o.shift.xyz, o.period.xyz);
        total = total + o.amplitude * r.x;
        let scale = o.amplitude * o.frequency;
        grad = grad + scale * r.yzw;
    }
    return vec4<f32>(total, grad);
}

fn inoise_ifbm2_at(lo: vec2<f32>, hi: vec2<f32>, grad: bool) -> vec3<f32> {
    var total = 0.0;
    var g = vec2<f32>(0.0);
    for (var i = 0u; i < min(inoise_fbm.octaves, 16u); i = i + 1u) {
        let o = inoise_fbm.octave[i];
        let r = inoise_box2(lo * o.frequency + o.shift.xy, hi * o.frequency + o.shift.xy, o.period.xy, grad);
        total = total + o.amplitude * r.x;
        g = g + (o.amplitude * o.frequency) * r.yz;
    }
    return vec3<f32>(total, g);
}

fn inoise_ifbm3_at(lo: vec3<f32>, hi: vec3<f32>, grad: bool) -> vec4<f32> {
    var total = 0.0;
    var g = vec3<f32>(0.0);
    for (var i = 0u; i < min(inoise_fbm.octaves, 16u); i = i + 1u) {
        let o = inoise_fbm.octave[i];
        let r = inoise_box3(lo * o.frequency + o.shift.xyz, hi * o.frequency + o.shift.xyz, o.period.xyz, grad);
        total = total + o.amplitude * r.x;
        g = g + (o.amplitude * o.frequency) * r.yzw;
    }
    return vec4<f32>(total, g);
}

// ---------------------------------------------------------------------------------------
// The public functions, on `inoise_field` (and `inoise_fbm`).

// Perlin noise at p.
fn inoise_noise2(p: vec2<f32>) -> f32 {
    return inoise_point2(p, inoise_field.period.xy).x;
}

// (noise, ∂x, ∂y) at p.
fn inoise_noise2_deriv(p: vec2<f32>) -> vec3<f32> {
    return inoise_point2(p, inoise_field.period.xy);
}

fn inoise_noise3(p: vec3<f32>) -> f32 {
    return inoise_point3(p, inoise_field.period.xyz).x;
}

fn inoise_noise3_deriv(p: vec3<f32>) -> vec4<f32> {
    return inoise_point3(p, inoise_field.period.xyz);
}

// The exact mean of the noise over the box between lo and hi.
fn inoise_mean2(lo: vec2<f32>, hi: vec2<f32>) -> f32 {
    return inoise_box2(lo, hi, inoise_field.period.xy, false).x;
}

// (mean, ∂x, ∂y): the mean and its derivative for a shift of the box along each axis.
fn inoise_mean2_deriv(lo: vec2<f32>, hi: vec2<f32>) -> vec3<f32> {
    return inoise_box2(lo, hi, inoise_field.period.xy, true);
}

fn inoise_mean3(lo: vec3<f32>, hi: vec3<f32>) -> f32 {
    return inoise_box3(lo, hi, inoise_field.period.xyz, false).x;
}

fn inoise_mean3_deriv(lo: vec3<f32>, hi: vec3<f32>) -> vec4<f32> {
    return inoise_box3(lo, hi, inoise_field.period.xyz, true);
}

fn inoise_fbm2(p: vec2<f32>) -> f32 {
    return inoise_fbm2_at(p).x;
}

fn inoise_fbm2_deriv(p: vec2<f32>) -> vec3<f32> {
    return inoise_fbm2_at(p);
}

fn inoise_fbm3(p: vec3<f32>) -> f32 {
    return inoise_fbm3_at(p).x;
}

fn inoise_fbm3_deriv(p: vec3<f32>) -> vec4<f32> {
    return inoise_fbm3_at(p);
}

// The exact mean of the fBm over the box between lo and hi.
fn inoise_ifbm2(lo: vec2<f32>, hi: vec2<f32>) -> f32 {
    return inoise_ifbm2_at(lo, hi, false).x;
}

fn inoise_ifbm2_deriv(lo: vec2<f32>, hi: vec2<f32>) -> vec3<f32> {
    return inoise_ifbm2_at(lo, hi, true);
}

fn inoise_ifbm3(lo: vec3<f32>, hi: vec3<f32>) -> f32 {
    return inoise_ifbm3_at(lo, hi, false).x;
}

fn inoise_ifbm3_deriv(lo: vec3<f32>, hi: vec3<f32>) -> vec4<f32> {
    return inoise_ifbm3_at(lo, hi, true);
}

// ---------------------------------------------------------------------------------------
// Pixel footprints (docs/FOOTPRINTS.md): the mean of the fBm over what a pixel sees, the
// quadrilateral of its four corners' texture points, as the weighted box means ("probes")
// the CPU's `Fbm::ifbm2_footprint` sums: an axis-aligned rectangle is its box; otherwise
// density pieces where the footprint's Jacobian changes, each cut into slabs across one
// axis, as many as its shape calls for within `max_probes` (1 to 64), weighted by the
// octaves' sensitivity to shape at their cell size. The same decisions in f32.

// A bilinear patch center + s·b + t·c + s·t·d, s, t in [−½, ½].
struct InoisePatch {
    center: vec2<f32>,
    b: vec2<f32>,
    c: vec2<f32>,
    d: vec2<f32>,
}

// The edges from the corners' differences (the CPU's sums regrouped): in f32 they keep the
// footprint's shape to its own size's precision, not to the coordinates'.
fn inoise_patch(q0: vec2<f32>, q1: vec2<f32>, q2: vec2<f32>, q3: vec2<f32>) -> InoisePatch {
    return InoisePatch(
        0.25 * ((q0 + q1) + (q2 + q3)),
        0.5 * ((q1 - q0) + (q2 - q3)),
        0.5 * ((q3 - q0) + (q2 - q1)),
        (q2 - q1) - (q3 - q0),
    );
}

// A piece [s0, s1] × [t0, t1] of a patch, its corners taken relative to the patch's center.
fn inoise_piece(p: InoisePatch, s0: f32, s1: f32, t0: f32, t1: f32) -> InoisePatch {
    var rel = p;
    rel.center = vec2<f32>(0.0);
    var piece = inoise_patch(inoise_patch_at(rel, s0, t0), inoise_patch_at(rel, s1, t0),
                             inoise_patch_at(rel, s1, t1), inoise_patch_at(rel, s0, t1));
    piece.center = piece.center + p.center;
    return piece;
}

// Q(s, t) for s, t in [0, 1].
fn inoise_patch_at(p: InoisePatch, s: f32, t: f32) -> vec2<f32> {
    let u = s - 0.5;
    let v = t - 0.5;
    return p.center + u * p.b + v * p.c + (u * v) * p.d;
}

fn inoise_patch_size(p: InoisePatch) -> f32 {
    let e = abs(p.b) + abs(p.c);
    return max(e.x, e.y);
}

fn inoise_cross(a: vec2<f32>, b: vec2<f32>) -> f32 {
    return a.x * b.y - a.y * b.x;
}

// The fBm's sensitivity to a footprint of extent x cells: Σ |a| · min(x · f, 1) / Σ |a|.
fn inoise_sensitivity(x: f32) -> f32 {
    var s = 0.0;
    var total = 0.0;
    for (var i = 0u; i < min(inoise_fbm.octaves, 16u); i = i + 1u) {
        let o = inoise_fbm.octave[i];
        s = s + abs(o.amplitude) * min(x * o.frequency, 1.0);
        total = total + abs(o.amplitude);
    }
    if (total > 0.0) {
        return s / total;
    }
    return 1.0;
}

// The share of a parallelogram's area its n slabs across axis a misplace (the slanted
// edges' slivers).
fn inoise_slivers(b_in: vec2<f32>, c_in: vec2<f32>, area: f32, n: u32, a: u32) -> f32 {
    // The edges in (a, o) order.
    let b = abs(select(b_in, b_in.yx, a == 1u));
    let c = abs(select(c_in, c_in.yx, a == 1u));
    let width = b.x + c.x;
    let sb = max(f32(n) * b.x / width, 1.0);
    let sc = max(f32(n) * c.x / width, 1.0);
    return b.x * b.y / (4.0 * area * sb) + c.x * c.y / (4.0 * area * sc);
}

// The fewest slabs (1, or 3 up to the budget) that keep the slivers within target, and
// their axis.
fn inoise_slab_count(b: vec2<f32>, c: vec2<f32>, goal: f32, budget: u32) -> vec2<u32> {
    let area = abs(inoise_cross(b, c));
    if (!(area > 0.0)) {
        return vec2<u32>(1u, 0u);
    }
    let most = select(1u, budget, budget >= 3u);
    // The counts 1, 3, 4, … most in turn, axis 0 before axis 1.
    var found = vec2<u32>(0u, 0u);
    var n = 1u;
    for (var step = 0u; step < 64u; step = step + 1u) {
        if (found.x != 0u) {
        } else if (inoise_slivers(b, c, area, n, 0u) <= goal) {
            found = vec2<u32>(n, 0u);
        } else if (inoise_slivers(b, c, area, n, 1u) <= goal) {
            found = vec2<u32>(n, 1u);
        } else if (n >= most) {
            // Ties (exact once every edge spans a slab) go to the first axis, by a margin
            // rounding cannot cross (the CPU's TIE).
            let tie = inoise_slivers(b, c, area, most, 0u) <= inoise_slivers(b, c, area, most, 1u) * 1.0000152587890625;
            found = vec2<u32>(most, select(1u, 0u, tie));
        }
        n = select(n + 1u, 3u, n == 1u);
    }
    return found;
}

// A footprint's probes: their boxes and weights, gathered first and their means taken after,
// in order. (Taken inside the slabs' loops, some of lavapipe's invocations left the pieces'
// loop early when their neighbours in a SIMD group cut slabs: a miscompile of loops whose
// trip counts differ between invocations, reproduced with groups of 8 and not of 1.)
var<private> inoise_probe_box: array<vec4<f32>, 64>;
var<private> inoise_probe_weight: array<f32, 64>;

// How many probes are gathered.
struct InoiseProbes {
    count: u32,
}

fn inoise_probe(acc: InoiseProbes, lo: vec2<f32>, hi: vec2<f32>, weight: f32) -> InoiseProbes {
    var r = acc;
    if (r.count < 64u) {
        inoise_probe_box[r.count] = vec4<f32>(lo, hi);
        inoise_probe_weight[r.count] = weight;
        r.count = r.count + 1u;
    }
    return r;
}

// The extent along o of the parallelogram (vertices v, in (a, o) coordinates) at x.
fn inoise_extent(v: array<vec2<f32>, 4>, x: f32) -> vec2<f32> {
    // ±f32::MAX, not infinities (which a compiler may assume never occur).
    var lo = 3.40282347e38;
    var hi = -lo;
    for (var k = 0u; k < 4u; k = k + 1u) {
        let p = v[k];
        let q = v[(k + 1u) % 4u];
        if (p.x == q.x) {
            if (p.x == x) {
                lo = min(lo, min(p.y, q.y));
                hi = max(hi, max(p.y, q.y));
            }
        } else if ((p.x - x) * (q.x - x) <= 0.0) {
            let y = p.y + (q.y - p.y) * ((x - p.x) / (q.x - p.x));
            lo = min(lo, y);
            hi = max(hi, y);
        }
    }
    if (lo <= hi) {
        return vec2<f32>(lo, hi);
    }
    return vec2<f32>(x, x);
}

// A slab: its ends along the cut axis a, its extent along the other, its share of the area.
struct InoiseSlab {
    lo: f32,
    hi: f32,
    lo_o: f32,
    hi_o: f32,
    weight: f32,
}

// Slab i of the k of the stretch [l, r].
fn inoise_slab(v: array<vec2<f32>, 4>, area: f32, l: f32, r: f32, k: u32, i: u32) -> InoiseSlab {
    let kf = f32(k);
    let fi = f32(i);
    let sl = l + (r - l) * (fi / kf);
    var sr = l + (r - l) * ((fi + 1.0) / kf);
    if (i + 1u == k) {
        sr = r;
    }
    let ext = inoise_extent(v, 0.5 * (sl + sr));
    return InoiseSlab(sl, sr, ext.x, ext.y, (sr - sl) * (ext.y - ext.x) / area);
}

// A density piece of weight `share` as n slabs across axis a (n = 1: one box of its
// centroid and spread).
fn inoise_slabs(acc: InoiseProbes, piece: InoisePatch, n_in: u32, a: u32, share: f32) -> InoiseProbes {
    var r = acc;
    if (n_in <= 1u) {
        let b = piece.b;
        let c = piece.c;
        let spread = sqrt(b * b + c * c + piece.d * piece.d / 12.0);
        r = inoise_probe(acc, piece.center - 0.5 * spread, piece.center + 0.5 * spread, share);
    } else {
        r = inoise_slab_probes(acc, piece, n_in, a, share);
    }
    return r;
}

// inoise_slabs for n ≥ 2.
fn inoise_slab_probes(acc: InoiseProbes, piece: InoisePatch, n_in: u32, a: u32, share: f32) -> InoiseProbes {
    var r = acc;
    let b = piece.b;
    let c = piece.c;
    // The piece in (a, o) coordinates, relative to its center (the vertices' order and the
    // stretches' lengths to the piece's own precision; the center added back to each box).
    let ce = vec2<f32>(0.0);
    let center = select(piece.center, piece.center.yx, a == 1u);
    let be = select(b, b.yx, a == 1u);
    let cv = select(c, c.yx, a == 1u);
    let v = array<vec2<f32>, 4>(
        ce + -0.5 * be + -0.5 * cv,
        ce + 0.5 * be + -0.5 * cv,
        ce + 0.5 * be + 0.5 * cv,
        ce + -0.5 * be + 0.5 * cv,
    );
    let area = abs(be.x * cv.y - be.y * cv.x);
    // The vertices' positions along a, sorted.
    var xs = array<f32, 4>(v[0].x, v[1].x, v[2].x, v[3].x);
    for (var i = 0u; i < 3u; i = i + 1u) {
        for (var j = 0u; j < 3u - i; j = j + 1u) {
            if (xs[j] > xs[j + 1u]) {
                let t = xs[j];
                xs[j] = xs[j + 1u];
                xs[j + 1u] = t;
            }
        }
    }
    let width = xs[3] - xs[0];
    // Stretches under 1/1024 of the width are empty (the CPU's STRETCH_MIN): vertices that
    // coincide in exact arithmetic differ by rounding only.
    let tiny = width * 0.0009765625;
    var nonempty = 0u;
    for (var k = 0u; k < 3u; k = k + 1u) {
        if (xs[k + 1u] - xs[k] > tiny) {
            nonempty = nonempty + 1u;
        }
    }
    let n = max(n_in, nonempty);
    var counts = array<u32, 3>(0u, 0u, 0u);
    var given = 0u;
    for (var k = 0u; k < 3u; k = k + 1u) {
        let l = xs[k];
        let rr = xs[k + 1u];
        if (rr - l > tiny) {
            // A whole share in exact arithmetic stays whole (the CPU's SHARE_SLACK).
            counts[k] = 1u + u32(floor(f32(n - nonempty) * (rr - l) / width + 0.0009765625));
            given = given + counts[k];
        }
    }
    // The rest from rounding down, one each to the longest stretches per slab.
    for (var guard = 0u; guard < 64u; guard = guard + 1u) {
        if (given >= n) {
            continue;
        }
        var best = 3u;
        var best_len = 0.0;
        for (var k = 0u; k < 3u; k = k + 1u) {
            let l = xs[k];
            let rr = xs[k + 1u];
            let len = (rr - l) / f32(max(counts[k], 1u));
            if (rr - l > tiny && (best == 3u || len > best_len * 1.0000152587890625)) {
                best = k;
                best_len = len;
            }
        }
        // (A stretch always qualifies: one is at least a third of the width.)
        if (best < 3u) {
            counts[best] = counts[best] + 1u;
        }
        given = given + 1u;
    }
    // Where a short stretch was left out, the others' shares scaled to the whole piece's.
    var dropped = false;
    for (var k = 0u; k < 3u; k = k + 1u) {
        let len = xs[k + 1u] - xs[k];
        dropped = dropped || (len > 0.0 && !(len > tiny));
    }
    var scale = 1.0;
    // The slabs in one loop, stretch by stretch.
    let slabs = counts[0] + counts[1] + counts[2];
    if (dropped) {
        var total = 0.0;
        for (var j = 0u; j < 64u; j = j + 1u) {
            if (j >= slabs) {
                continue;
            }
            let k = select(select(2u, 1u, j < counts[0] + counts[1]), 0u, j < counts[0]);
            let i = j - select(select(counts[0] + counts[1], counts[0], k == 1u), 0u, k == 0u);
            let w = inoise_slab(v, area, xs[k], xs[k + 1u], counts[k], i).weight;
            if (w > 0.0) {
                total = total + w;
            }
        }
        if (total > 0.0) {
            scale = 1.0 / total;
        }
    }
    for (var j = 0u; j < 64u; j = j + 1u) {
        if (j >= slabs) {
            continue;
        }
        let k = select(select(2u, 1u, j < counts[0] + counts[1]), 0u, j < counts[0]);
        let i = j - select(select(counts[0] + counts[1], counts[0], k == 1u), 0u, k == 0u);
        {
            let sl = inoise_slab(v, area, xs[k], xs[k + 1u], counts[k], i);
            if (sl.weight > 0.0) {
                // (Both axes are set: the box is the slab's along a, its extent along o.)
                var lo = center + vec2<f32>(sl.lo, sl.lo_o);
                var hi = center + vec2<f32>(sl.hi, sl.hi_o);
                if (a == 1u) {
                    lo = lo.yx;
                    hi = hi.yx;
                }
                r = inoise_probe(r, lo, hi, share * sl.weight * scale);
            }
        }
    }
    return r;
}

// The corners' bounding box.
fn inoise_bounds_mean(q0: vec2<f32>, q1: vec2<f32>, q2: vec2<f32>, q3: vec2<f32>) -> f32 {
    return inoise_ifbm2_at(min(min(q0, q1), min(q2, q3)), max(max(q0, q1), max(q2, q3)), false).x;
}

// Whether the corners are an axis-aligned box (each axis constant or varying along one side
// pair only, at most one axis along each).
fn inoise_is_box(q0: vec2<f32>, q1: vec2<f32>, q2: vec2<f32>, q3: vec2<f32>) -> bool {
    var along_s = 0u;
    var along_t = 0u;
    for (var e = 0u; e < 2u; e = e + 1u) {
        let a = q0[e];
        let b = q1[e];
        let c = q2[e];
        let d = q3[e];
        if (a == b && b == c && c == d) {
            continue;
        }
        if (a == d && b == c) {
            along_s = along_s + 1u;
        } else if (a == b && c == d) {
            along_t = along_t + 1u;
        } else {
            return false;
        }
    }
    return along_s <= 1u && along_t <= 1u;
}

// The mean of the fBm over the footprint of a pixel whose corners (x0, y0), (x1, y0),
// (x1, y1), (x0, y1) see the texture points q0 … q3, from at most `max_probes` box means
// (1 to 64; the CPU's default is 16). NaN if a corner is not finite.
fn inoise_footprint2(q0: vec2<f32>, q1: vec2<f32>, q2: vec2<f32>, q3: vec2<f32>, max_probes: u32) -> f32 {
    return inoise_footprint_of(inoise_patch(q0, q1, q2, q3), q0, q1, q2, q3, max_probes);
}

// The footprint mean of the patch `whole` whose corners are q0 … q3.
fn inoise_footprint_of(whole: InoisePatch, q0: vec2<f32>, q1: vec2<f32>, q2: vec2<f32>, q3: vec2<f32>, max_probes: u32) -> f32 {
    let all = array<vec2<f32>, 4>(q0, q1, q2, q3);
    for (var k = 0u; k < 4u; k = k + 1u) {
        if (!inoise_is_finite(all[k].x) || !inoise_is_finite(all[k].y)) {
            return inoise_nan();
        }
    }
    let probes = clamp(max_probes, 1u, 64u);
    if (inoise_is_box(q0, q1, q2, q3)) {
        return inoise_ifbm2_at(q0, q2, false).x;
    }
    // Extents whose products could overflow f32: the corners' bounds (whose mean is near 0).
    if (!(inoise_patch_size(whole) < 1e18)) {
        return inoise_bounds_mean(q0, q1, q2, q3);
    }
    let jacobian = abs(inoise_cross(whole.b, whole.c));
    let allowed = 0.15 / clamp(inoise_sensitivity(inoise_patch_size(whole)), 1e-30, 1.0);
    var ks = 1u;
    var kt = 1u;
    if (jacobian > 0.0) {
        let k_s = abs(inoise_cross(whole.b, whole.d)) / (jacobian * allowed);
        let k_t = abs(inoise_cross(whole.d, whole.c)) / (jacobian * allowed);
        if (k_s > 1.0) { ks = u32(ceil(min(k_s, 64.0))); }
        if (k_t > 1.0) { kt = u32(ceil(min(k_t, 64.0))); }
    }
    while (ks * kt > probes) {
        if (ks >= kt) { ks = ks - 1u; } else { kt = kt - 1u; }
    }
    let budget = probes / (ks * kt);
    let goal = 0.6 / f32(probes);
    let fs = f32(ks);
    let ft = f32(kt);
    let share = 1.0 / (fs * ft);
    var acc = InoiseProbes(0u);
    // One loop over the pieces, js fastest.
    for (var p = 0u; p < 64u; p = p + 1u) {
        if (p >= ks * kt) {
            continue;
        }
        let js = p % ks;
        let jt = p / ks;
        let s0 = f32(js) / fs;
        let s1 = f32(js + 1u) / fs;
        let t0 = f32(jt) / ft;
        let t1 = f32(jt + 1u) / ft;
        var piece = whole;
        if (ks * kt != 1u) {
            piece = inoise_piece(whole, s0, s1, t0, t1);
        }
        let weight = clamp(inoise_sensitivity(inoise_patch_size(piece)), 1e-30, 1.0);
        let sc = inoise_slab_count(piece.b, piece.c, goal / weight, budget);
        acc = inoise_slabs(acc, piece, sc.x, sc.y, share);
    }
    if (acc.count == 0u) {
        return inoise_bounds_mean(q0, q1, q2, q3);
    }
    // Σ weight · mean / Σ weight in probe order, from −0 (the CPU's `Probes::combine`).
    var sum = -0.0;
    var total = 0.0;
    for (var k = 0u; k < 64u; k = k + 1u) {
        if (k >= acc.count) {
            continue;
        }
        let b = inoise_probe_box[k];
        sum = sum + inoise_probe_weight[k] * inoise_ifbm2_at(b.xy, b.zw, false).x;
        total = total + inoise_probe_weight[k];
    }
    if (total == 1.0) {
        return sum;
    }
    return sum / total;
}

// inoise_footprint2 of the parallelogram center ± dpdx/2 ± dpdy/2: a fragment shader's
// footprint from its texture coordinates' screen-space derivatives (`dpdx(uv)`, `dpdy(uv)`).
fn inoise_footprint2_grad(center: vec2<f32>, dx: vec2<f32>, dy: vec2<f32>, max_probes: u32) -> f32 {
    let hx = 0.5 * dx;
    let hy = 0.5 * dy;
    // The patch from the derivatives themselves (the corners' f32 rounding would blur a small
    // footprint's shape far from the origin); the corners for the box test and the bounds.
    let whole = InoisePatch(center, dx, dy, vec2<f32>(0.0));
    return inoise_footprint_of(whole, center - hx - hy, center + hx - hy, center + hx + hy, center - hx + hy, max_probes);
}
