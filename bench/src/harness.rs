//! Runs one library function over a batch of cases on a device.
//!
//! The compute wrapper comes from the function's naga signature
//! (`agaa_wgsl::wrapper`), so the harness knows nothing about individual
//! functions. Inputs and outputs are flat `u32` rows (f32 slots as bits).
//! The output buffer is pre-filled with a sentinel; a slot that still holds
//! it after the dispatch was never written, which is an error (a second run
//! with another sentinel tells a real result from an unwritten slot).

use crate::gpu::{DeviceError, Gpu};
use crate::target::Target;
use agaa_wgsl::wrapper::{ENTRY_POINT, WORKGROUP_SIZE, Wrapper, compute_wrapper};
use agaa_wgsl::{Composed, ShaderError, validate};
use core::fmt;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;
use wgpu::util::DeviceExt;

/// Two sentinels (quiet NaNs with payloads no arithmetic produces).
const SENTINELS: [u32; 2] = [0x7fa5_a5a5, 0x7f9e_5e5e];

/// Why a batch could not be run.
#[derive(Debug, Clone)]
pub enum HarnessError {
    /// No device for the target.
    Device(DeviceError),
    /// The composed source did not validate.
    Shader(ShaderError),
    /// The function cannot be wrapped (missing, or a type the harness cannot pass).
    Signature(String),
    /// An input row does not fit the signature.
    Input(String),
    /// The device reported an error.
    Gpu(String),
    /// A case's output slot was never written.
    Unwritten {
        /// Function.
        function: String,
        /// Case index.
        case: usize,
        /// Output slot.
        slot: usize,
    },
}

impl fmt::Display for HarnessError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HarnessError::Device(e) => write!(f, "{e}"),
            HarnessError::Shader(e) => write!(f, "{e}"),
            HarnessError::Signature(e) | HarnessError::Input(e) | HarnessError::Gpu(e) => f.write_str(e),
            HarnessError::Unwritten { function, case, slot } => {
                write!(f, "{function}: case {case} output slot {slot} was never written by the shader")
            }
        }
    }
}

impl std::error::Error for HarnessError {}

struct Prepared {
    wrapper: Wrapper,
    input_is_u32: Vec<bool>,
    output_is_u32: Vec<bool>,
    pipeline: wgpu::ComputePipeline,
}

/// A device plus the pipelines built on it, one per (library, function).
pub struct Harness {
    gpu: Gpu,
    pipelines: RefCell<HashMap<(u64, String), Rc<Prepared>>>,
}

fn hash_source(s: &str) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    s.hash(&mut h);
    h.finish()
}

impl Harness {
    /// Opens the device of `target`.
    pub fn open(target: Target) -> Result<Harness, HarnessError> {
        Ok(Harness { gpu: Gpu::open(target).map_err(HarnessError::Device)?, pipelines: RefCell::default() })
    }

    /// The device.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// The pipeline cached under `key`, or the one built from `library` and
    /// the wrapper `make` returns (called only on a cache miss).
    fn prepare(
        &self,
        key: (u64, String),
        library: &Composed,
        make: impl FnOnce() -> Result<Wrapper, HarnessError>,
    ) -> Result<Rc<Prepared>, HarnessError> {
        if let Some(p) = self.pipelines.borrow().get(&key) {
            return Ok(p.clone());
        }
        let wrapper = make()?;
        let function = key.1.as_str();
        let composed = library.clone().with("<compute wrapper>", &wrapper.source);
        // Validate the whole thing ourselves first, for a located message.
        validate(&composed).map_err(HarnessError::Shader)?;
        let device = &self.gpu.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(function),
            source: wgpu::ShaderSource::Wgsl(composed.source().into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(function),
            layout: None,
            module: &shader,
            entry_point: Some(ENTRY_POINT),
            compilation_options: Default::default(),
            cache: None,
        });
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(HarnessError::Gpu(format!("{}: pipeline for `{function}`: {e}", self.gpu.target)));
        }
        let flags = |t: &agaa_wgsl::wrapper::SlotTy| t.slots().into_iter().map(|(_, u)| u).collect::<Vec<_>>();
        let input_is_u32 = wrapper.signature.params.iter().flat_map(|(_, t)| flags(t)).collect();
        let output_is_u32 = wrapper.signature.result.as_ref().map(flags).unwrap_or_default();
        let p = Rc::new(Prepared { wrapper, input_is_u32, output_is_u32, pipeline });
        self.pipelines.borrow_mut().insert(key, p.clone());
        Ok(p)
    }

    /// Evaluates `function` of `library` on every row; returns one output row
    /// per input row, f32 and u32 slots as f64.
    ///
    /// The library is parsed and the pipeline built once per (library,
    /// function); later calls reuse them.
    pub fn run(&self, library: &Composed, function: &str, rows: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, HarnessError> {
        let key = (hash_source(library.source()), function.to_string());
        let p = self.prepare(key, library, || {
            let (module, _) = validate(library).map_err(HarnessError::Shader)?;
            compute_wrapper(&module, function).map_err(HarnessError::Signature)
        })?;
        self.execute(&p, rows)
    }

    /// Like [`Harness::run`] with a caller-supplied wrapper (a probe of the
    /// caller's, or a test of the harness itself).
    pub fn run_wrapper(
        &self,
        library: &Composed,
        wrapper: Wrapper,
        rows: &[Vec<f64>],
    ) -> Result<Vec<Vec<f64>>, HarnessError> {
        let key = (hash_source(&format!("{}{}", library.source(), wrapper.source)), wrapper.signature.name.clone());
        let p = self.prepare(key, library, || Ok(wrapper))?;
        self.execute(&p, rows)
    }

    /// Times `function` of `library` over `rows` on the device: `repeats`
    /// dispatches, each timed by the wall clock from its submission to its
    /// completion; returns the milliseconds of each and the
    /// outputs of the last, as [`Harness::run`] returns them.
    pub fn time(
        &self,
        library: &Composed,
        function: &str,
        rows: &[Vec<f64>],
        repeats: u32,
    ) -> Result<(Vec<f64>, Vec<Vec<f64>>), HarnessError> {
        let key = (hash_source(library.source()), function.to_string());
        let p = self.prepare(key, library, || {
            let (module, _) = validate(library).map_err(HarnessError::Shader)?;
            compute_wrapper(&module, function).map_err(HarnessError::Signature)
        })?;
        self.time_prepared(&p, rows, repeats)
    }

    /// [`Harness::time`] with a caller-supplied wrapper.
    pub fn time_wrapper(
        &self,
        library: &Composed,
        wrapper: Wrapper,
        rows: &[Vec<f64>],
        repeats: u32,
    ) -> Result<(Vec<f64>, Vec<Vec<f64>>), HarnessError> {
        let key = (hash_source(&format!("{}{}", library.source(), wrapper.source)), wrapper.signature.name.clone());
        let p = self.prepare(key, library, || Ok(wrapper))?;
        self.time_prepared(&p, rows, repeats)
    }

    fn time_prepared(
        &self,
        p: &Prepared,
        rows: &[Vec<f64>],
        repeats: u32,
    ) -> Result<(Vec<f64>, Vec<Vec<f64>>), HarnessError> {
        let input = self.pack(p, rows)?;
        let mut times = Vec::new();
        let mut out = Vec::new();
        for _ in 0..repeats.max(1) {
            let (words, ms) = self.dispatch(p, &input, rows.len(), SENTINELS[0], true)?;
            times.extend(ms);
            out = words;
        }
        Ok((times, self.unpack(p, &out)))
    }

    fn pack(&self, p: &Prepared, rows: &[Vec<f64>]) -> Result<Vec<u32>, HarnessError> {
        let function = p.wrapper.signature.name.as_str();
        let w_in = p.wrapper.input_width;
        let mut input = Vec::with_capacity(rows.len() * w_in.max(1));
        for (i, row) in rows.iter().enumerate() {
            if row.len() != w_in {
                return Err(HarnessError::Input(format!(
                    "{function}: case {i} has {} values, the signature takes {w_in}",
                    row.len()
                )));
            }
            for (k, (&x, &u)) in row.iter().zip(&p.input_is_u32).enumerate() {
                input.push(if u {
                    if x.fract() != 0.0 || !(0.0..=u32::MAX as f64).contains(&x) {
                        return Err(HarnessError::Input(format!("{function}: case {i} slot {k}: {x} is not a u32")));
                    }
                    x as u32
                } else {
                    if !x.is_finite() {
                        return Err(HarnessError::Input(format!(
                            "{function}: case {i} slot {k}: {x} is not finite (WGSL assumes finite math; NaN/Inf are a CPU-side contract)"
                        )));
                    }
                    (x as f32).to_bits()
                });
            }
        }
        Ok(input)
    }

    fn unpack(&self, p: &Prepared, words: &[u32]) -> Vec<Vec<f64>> {
        words
            .chunks(p.wrapper.output_width.max(1))
            .map(|c| {
                c.iter()
                    .zip(&p.output_is_u32)
                    .map(|(&b, &u)| if u { b as f64 } else { f32::from_bits(b) as f64 })
                    .collect()
            })
            .collect()
    }

    fn execute(&self, p: &Prepared, rows: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, HarnessError> {
        let function = p.wrapper.signature.name.as_str();
        let w_out = p.wrapper.output_width;
        let input = self.pack(p, rows)?;
        let (first, _) = self.dispatch(p, &input, rows.len(), SENTINELS[0], false)?;
        let suspicious: Vec<usize> = (0..first.len()).filter(|&k| first[k] == SENTINELS[0]).collect();
        if !suspicious.is_empty() {
            let (second, _) = self.dispatch(p, &input, rows.len(), SENTINELS[1], false)?;
            if let Some(&k) = suspicious.iter().find(|&&k| second[k] == SENTINELS[1]) {
                return Err(HarnessError::Unwritten {
                    function: function.to_string(),
                    case: k / w_out,
                    slot: k % w_out,
                });
            }
        }
        Ok(self.unpack(p, &first))
    }

    /// One dispatch over every case; with `timed`, its milliseconds too,
    /// by the wall clock.
    fn dispatch(
        &self,
        p: &Prepared,
        input: &[u32],
        cases: usize,
        sentinel: u32,
        timed: bool,
    ) -> Result<(Vec<u32>, Option<f64>), HarnessError> {
        let device = &self.gpu.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let out_len = cases * p.wrapper.output_width;
        // Zero-sized bindings are invalid: pad to one element.
        let in_buf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("agaa_in"),
            contents: bytemuck::cast_slice(if input.is_empty() { &[0u32][..] } else { input }),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let out_buf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("agaa_out"),
            contents: bytemuck::cast_slice(&vec![sentinel; out_len.max(1)]),
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        });
        let count = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("agaa_count"),
            contents: bytemuck::cast_slice(&[cases as u32, 0, 0, 0]),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let read = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("agaa_read"),
            size: (out_len.max(1) * 4) as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &p.pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: in_buf.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: out_buf.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 2, resource: count.as_entire_binding() },
            ],
        });
        let groups = (cases as u32).div_ceil(WORKGROUP_SIZE).max(1);
        let max = device.limits().max_compute_workgroups_per_dimension.max(1);
        let (gx, gy) = (groups.min(max), groups.div_ceil(max));
        let dispatch = |enc: &mut wgpu::CommandEncoder| {
            let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor { label: None, timestamp_writes: None });
            pass.set_pipeline(&p.pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups(gx, gy, 1);
        };
        let mut enc = device.create_command_encoder(&Default::default());
        let mut ms = None;
        if timed {
            // The kernel alone in a submission (see Gpu::submit_timed).
            dispatch(&mut enc);
            ms = Some(self.gpu.submit_timed(enc).map_err(|e| HarnessError::Gpu(format!("poll: {e}")))?);
            enc = device.create_command_encoder(&Default::default());
        } else {
            dispatch(&mut enc);
        }
        enc.copy_buffer_to_buffer(&out_buf, 0, &read, 0, (out_len.max(1) * 4) as u64);
        self.gpu.queue.submit([enc.finish()]);
        let slice = read.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| HarnessError::Gpu(format!("poll: {e}")))?;
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(HarnessError::Gpu(format!("{}: dispatch: {e}", self.gpu.target)));
        }
        rx.recv()
            .map_err(|e| HarnessError::Gpu(format!("map: {e}")))?
            .map_err(|e| HarnessError::Gpu(format!("map: {e}")))?;
        let data = slice.get_mapped_range().map_err(|e| HarnessError::Gpu(format!("map range: {e}")))?;
        let out: Vec<u32> = bytemuck::cast_slice(&data)[..out_len].to_vec();
        drop(data);
        read.unmap();
        Ok((out, ms))
    }
}
