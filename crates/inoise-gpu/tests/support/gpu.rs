//! A compute-shader runner on whatever wgpu adapter is present (a software one in CI: Mesa's
//! lavapipe): the library's WGSL plus an entry point that evaluates one of its functions on
//! a list of inputs. Shared by the conformance tests and examples/gpu_figure1.rs.

#![allow(dead_code)]

use inoise_gpu::{FbmBuffer, FieldBuffer};
use wgpu::util::DeviceExt;

/// The functions the check shader evaluates, by index (`Func as u32`): each reads up to
/// two `vec4` inputs and writes one `vec4` (the value first, then the gradient).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    Noise2Deriv = 0,
    Noise3Deriv,
    Mean2Deriv,
    Mean3Deriv,
    Fbm2Deriv,
    Fbm3Deriv,
    Ifbm2Deriv,
    Ifbm3Deriv,
    Noise2,
    Noise3,
    Mean2,
    Mean3,
    Fbm2,
    Fbm3,
    Ifbm2,
    Ifbm3,
    /// The footprint fBm from four corners (inputs: two `vec4`s, the corners' xy pairs).
    Footprint2,
    /// The footprint fBm from derivatives (inputs: center and `dpdx`, then `dpdy`).
    Footprint2Grad,
}

const ENTRY: &str = r"
struct InoiseCheck {
    which: u32,
    count: u32,
    max_probes: u32,
    pad: u32,
}
@group(0) @binding(2) var<storage, read> inoise_check_in: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> inoise_check_out: array<vec4<f32>>;
@group(0) @binding(4) var<uniform> inoise_check: InoiseCheck;

@compute @workgroup_size(64)
fn inoise_check_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x + 65535u * 64u * id.y;
    if (i >= inoise_check.count) {
        return;
    }
    let a = inoise_check_in[2u * i];
    let b = inoise_check_in[2u * i + 1u];
    var r = vec4<f32>(0.0);
    switch inoise_check.which {
        case 0u: { r = vec4<f32>(inoise_noise2_deriv(a.xy), 0.0); }
        case 1u: { r = inoise_noise3_deriv(a.xyz); }
        case 2u: { r = vec4<f32>(inoise_mean2_deriv(a.xy, b.xy), 0.0); }
        case 3u: { r = inoise_mean3_deriv(a.xyz, b.xyz); }
        case 4u: { r = vec4<f32>(inoise_fbm2_deriv(a.xy), 0.0); }
        case 5u: { r = inoise_fbm3_deriv(a.xyz); }
        case 6u: { r = vec4<f32>(inoise_ifbm2_deriv(a.xy, b.xy), 0.0); }
        case 7u: { r = inoise_ifbm3_deriv(a.xyz, b.xyz); }
        case 8u: { r.x = inoise_noise2(a.xy); }
        case 9u: { r.x = inoise_noise3(a.xyz); }
        case 10u: { r.x = inoise_mean2(a.xy, b.xy); }
        case 11u: { r.x = inoise_mean3(a.xyz, b.xyz); }
        case 12u: { r.x = inoise_fbm2(a.xy); }
        case 13u: { r.x = inoise_fbm3(a.xyz); }
        case 14u: { r.x = inoise_ifbm2(a.xy, b.xy); }
        case 15u: { r.x = inoise_ifbm3(a.xyz, b.xyz); }
        case 16u: { r.x = inoise_footprint2(a.xy, a.zw, b.xy, b.zw, inoise_check.max_probes); }
        case 17u: { r.x = inoise_footprint2_grad(a.xy, a.zw, b.xy, inoise_check.max_probes); }
        default: {}
    }
    inoise_check_out[i] = r;
}
";

pub struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipeline: wgpu::ComputePipeline,
    pub adapter: wgpu::AdapterInfo,
}

impl Gpu {
    /// The check shader on the first adapter wgpu finds (Vulkan), or why there is none.
    pub fn new() -> Result<Self, String> {
        Self::with_entry(ENTRY, "inoise_check_main")
    }

    /// The library with `entry` (WGSL using bindings 2, 3 and 4 as the check shader does: a
    /// read-only storage array of `vec4`, the output array, a uniform) and its entry point.
    pub fn with_entry(entry: &str, name: &str) -> Result<Self, String> {
        let instance = wgpu::Instance::new(&wgpu::InstanceDescriptor {
            backends: wgpu::Backends::VULKAN,
            ..Default::default()
        });
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .map_err(|e| format!("no GPU adapter (Vulkan): {e}"))?;
        let info = adapter.get_info();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("inoise-gpu check"),
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| format!("no device on {}: {e}", info.name))?;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("inoise check"),
            source: wgpu::ShaderSource::Wgsl(format!("{}\n{entry}", inoise_gpu::WGSL).into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("inoise check"),
            layout: None,
            module: &module,
            entry_point: Some(name),
            compilation_options: Default::default(),
            cache: None,
        });
        Ok(Self { device, queue, pipeline, adapter: info })
    }

    /// `func` of `field` (and `fbm`, for the fBm functions) on each input pair.
    pub fn run(
        &self,
        field: &inoise::Perlin,
        fbm: Option<&inoise::Fbm>,
        func: Func,
        max_probes: u32,
        inputs: &[[[f32; 4]; 2]],
    ) -> Vec<[f32; 4]> {
        let mut out = Vec::with_capacity(inputs.len());
        // Chunks small enough that one dispatch of the costliest boxes stays short.
        for chunk in inputs.chunks(1 << 16) {
            let bytes: Vec<u8> = chunk.iter().flatten().flatten().flat_map(|v| v.to_le_bytes()).collect();
            let params: Vec<u8> = [func as u32, chunk.len() as u32, max_probes, 0]
                .iter()
                .flat_map(|v| v.to_le_bytes())
                .collect();
            let groups = chunk.len().div_ceil(64) as u32;
            out.extend(self.dispatch(
                field,
                fbm,
                &params,
                &bytes,
                chunk.len(),
                [groups.min(65535), groups.div_ceil(65535)],
            ));
        }
        out
    }

    /// One dispatch of `groups` workgroups with the field's and the fBm's buffers, `params`
    /// (binding 4) and `inputs` (binding 2), reading back `count` `vec4`s (binding 3).
    pub fn dispatch(
        &self,
        field: &inoise::Perlin,
        fbm: Option<&inoise::Fbm>,
        params: &[u8],
        inputs: &[u8],
        count: usize,
        groups: [u32; 2],
    ) -> Vec<[f32; 4]> {
        let d = &self.device;
        let init = |label: &str, contents: &[u8], usage| {
            d.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
        };
        let field_buf = init("field", FieldBuffer::new(field).bytes(), wgpu::BufferUsages::UNIFORM);
        let fbm_bytes = match fbm {
            Some(f) => FbmBuffer::new(f).expect("at most 16 octaves").bytes().to_vec(),
            None => vec![0; FbmBuffer::SIZE],
        };
        let fbm_buf = init("fbm", &fbm_bytes, wgpu::BufferUsages::UNIFORM);
        let in_buf =
            init("in", if inputs.is_empty() { &[0; 16] } else { inputs }, wgpu::BufferUsages::STORAGE);
        let size = (count.max(1) * 16) as u64;
        let out_buf = d.create_buffer(&wgpu::BufferDescriptor {
            label: Some("out"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let read_buf = d.create_buffer(&wgpu::BufferDescriptor {
            label: Some("read"),
            size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let param_buf = init("params", params, wgpu::BufferUsages::UNIFORM);
        let layout = self.pipeline.get_bind_group_layout(0);
        let entries: Vec<wgpu::BindGroupEntry> =
            [(0, &field_buf), (1, &fbm_buf), (2, &in_buf), (3, &out_buf), (4, &param_buf)]
                .into_iter()
                .map(|(binding, b)| wgpu::BindGroupEntry { binding, resource: b.as_entire_binding() })
                .collect();
        let bind = d.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layout,
            entries: &entries,
        });
        let mut enc = d.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        {
            let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor::default());
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups(groups[0], groups[1], 1);
        }
        enc.copy_buffer_to_buffer(&out_buf, 0, &read_buf, 0, size);
        self.queue.submit([enc.finish()]);
        let slice = read_buf.slice(..);
        slice.map_async(wgpu::MapMode::Read, |r| r.expect("map the results"));
        d.poll(wgpu::PollType::Wait).expect("the dispatch finishes");
        let data = slice.get_mapped_range();
        let out = data
            .chunks_exact(16)
            .take(count)
            .map(|c| {
                let f = |k: usize| f32::from_le_bytes([c[4 * k], c[4 * k + 1], c[4 * k + 2], c[4 * k + 3]]);
                [f(0), f(1), f(2), f(3)]
            })
            .collect();
        drop(data);
        read_buf.unmap();
        out
    }
}
