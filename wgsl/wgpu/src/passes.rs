//! The compute passes of a frame (`light.wgsl`, `resolve.wgsl`, composed
//! by `shared.rs`): shader modules and bind-group layouts built
//! once per device, and a pipeline per entry point, sample count, method and
//! output (the passes' pipeline-overridable constants `SAMPLES`, `AGAA`,
//! `NDF`, `FIXED`, `OUTPUT`, `SHADE`), built on first use and kept.
//!
//! Why one pipeline per sample count: with `SAMPLES` a constant every loop
//! over a pixel's samples has a constant trip count, the driver unrolls it
//! and keeps the per-sample arrays in registers; with the count in a
//! uniform, lavapipe kept them in memory indexed at run time.

use crate::error::{checked, shader_module};
use crate::mode::{Method, Mode, Output, Rate, Resolve, Split};
use crate::shared;
use crate::variant::{LightBinding, Variant};
use crate::{Error, Timestamps};
use std::collections::HashMap;
use std::sync::Mutex;

/// A compute entry point of the frame's passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Entry {
    /// `light_main`: clustering, aggregation, lighting and merge (AGAA) or
    /// per-sample lighting (SSAA), and the resolve when the output is resolved.
    Light,
    /// `merge_main`: AGAA's per-sample colors from its aggregates' (the seed's merge pass).
    Merge,
    /// `resolve_main`: the mean of tone-mapped per-sample colors.
    Resolve,
}

impl Entry {
    fn name(self) -> &'static str {
        match self {
            Entry::Light => "light_main",
            Entry::Merge => "merge_main",
            Entry::Resolve => "resolve_main",
        }
    }
}

/// A binding of a pass, in binding order (explicit layouts: an entry point
/// may leave some of its pass's bindings unused).
#[derive(Debug, Clone, Copy)]
enum Slot {
    Uniform,
    Texels,
    Read,
    Write,
}

const LIGHT_SLOTS: [Slot; 7] =
    [Slot::Uniform, Slot::Uniform, Slot::Texels, Slot::Texels, Slot::Write, Slot::Write, Slot::Write];
const RESOLVE_SLOTS: [Slot; 6] = [Slot::Uniform, Slot::Texels, Slot::Read, Slot::Read, Slot::Write, Slot::Write];

/// One pass's module and layouts.
#[derive(Debug)]
struct Module {
    module: wgpu::ShaderModule,
    bind_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
}

/// The frame's compute passes on one device.
#[derive(Debug)]
pub(crate) struct Passes {
    light: Module,
    resolve: Module,
    pipelines: Mutex<HashMap<(Entry, Mode, Variant), wgpu::ComputePipeline>>,
}

fn module(device: &wgpu::Device, label: &str, source: &agaa_wgsl::Composed, slots: &[Slot]) -> Result<Module, Error> {
    let module = shader_module(device, label, source)?;
    let entries: Vec<wgpu::BindGroupLayoutEntry> = slots
        .iter()
        .enumerate()
        .map(|(i, slot)| wgpu::BindGroupLayoutEntry {
            binding: i as u32,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: match slot {
                Slot::Uniform => wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                Slot::Texels => wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Uint,
                    view_dimension: wgpu::TextureViewDimension::D2Array,
                    multisampled: false,
                },
                Slot::Read | Slot::Write => wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Storage { read_only: matches!(slot, Slot::Read) },
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
            },
            count: None,
        })
        .collect();
    let bind_layout =
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some(label), entries: &entries });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(&bind_layout)],
        immediate_size: 0,
    });
    Ok(Module { module, bind_layout, layout })
}

impl Passes {
    /// Validates and loads the passes, the point lights bound as `binding`.
    pub(crate) fn new(device: &wgpu::Device, binding: LightBinding) -> Result<Passes, Error> {
        let slots = match binding {
            LightBinding::Uniform => LIGHT_SLOTS,
            #[cfg(feature = "diagnostics")]
            LightBinding::Storage => {
                let mut slots = LIGHT_SLOTS;
                slots[1] = Slot::Read;
                slots
            }
        };
        let light = module(device, "light", &shared::light(binding), &slots)?;
        let resolve = module(device, "resolve", &shared::resolve(), &RESOLVE_SLOTS)?;
        Ok(Passes { light, resolve, pipelines: Mutex::new(HashMap::new()) })
    }

    /// The pipeline of `entry` for `mode` (the resolve pass's entries read
    /// only its sample count and resolve); the lighting pass as `variant`.
    pub(crate) fn pipeline(
        &self,
        device: &wgpu::Device,
        entry: Entry,
        mode: Mode,
        variant: Variant,
    ) -> Result<PassPipeline, Error> {
        let light = entry == Entry::Light;
        if !mode.is_agaa() && mode.output == Output::Aggregates {
            return Err(Error::BadInput(format!("{}: SSAA has no aggregates to write", mode.name())));
        }
        let threshold = match mode.rate {
            Rate::Aggregated => None,
            Rate::Above(t) => Some(t.get()),
        };
        let resolved_linear = mode.output == Output::Resolved && mode.resolve != Resolve::Tonemapped;
        if let Some(t) = threshold
            && (!mode.is_agaa() || mode.output == Output::Aggregates || resolved_linear || !t.is_finite() || t < 0.0)
        {
            return Err(Error::BadInput(format!(
                "{}: a per-pixel rate needs AGAA writing per-sample colors or resolving them tone-mapped, and a \
                 finite threshold ≥ 0 (`Mode::aggregated` lights every pixel as its aggregates)",
                mode.name()
            )));
        }
        let key = if light { (entry, mode, variant) } else { (entry, mode.baseline(), Variant::FULL) };
        let module = if light { &self.light } else { &self.resolve };
        let mut cache = self.pipelines.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(p) = cache.get(&key) {
            return Ok(PassPipeline { pipeline: p.clone() });
        }
        let mut constants =
            vec![("SAMPLES", mode.samples as f64), ("TONEMAP", (mode.resolve == Resolve::Tonemapped) as u8 as f64)];
        if light {
            let (agaa, ndf, split) = match mode.method {
                Method::Ssaa => (false, 0, Split::Distance),
                Method::Agaa { ndf, split } => (true, shared::ndf_id(ndf), split),
            };
            let output = shared::output_id(mode.output);
            constants.extend([
                ("AGAA", agaa as u8 as f64),
                ("NDF", ndf as f64),
                ("FIXED", (split == Split::Fixed) as u8 as f64),
                ("LOBE_SPLIT", (split == Split::Lobe) as u8 as f64),
                ("OUTPUT", output as f64),
                ("SHADE", variant.shade as u8 as f64),
                ("CLUSTER", variant.cluster as u8 as f64),
                ("RATE", threshold.is_some() as u8 as f64),
                ("RATE_THRESHOLD", threshold.unwrap_or(0.0) as f64),
            ]);
        }
        let name = entry.name();
        let pipeline = checked(device, name, || {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(name),
                layout: Some(&module.layout),
                module: &module.module,
                entry_point: Some(name),
                compilation_options: wgpu::PipelineCompilationOptions {
                    constants: &constants,
                    zero_initialize_workgroup_memory: true,
                },
                cache: None,
            })
        })?;
        cache.insert(key, pipeline.clone());
        Ok(PassPipeline { pipeline })
    }

    /// The bind group of `entry`'s pass binding `resources` in order
    /// (binding `i` is resource `i`; the merge and the resolve share one
    /// layout).
    pub(crate) fn bind_group(
        &self,
        device: &wgpu::Device,
        entry: Entry,
        resources: &[wgpu::BindingResource<'_>],
    ) -> wgpu::BindGroup {
        let module = if entry == Entry::Light { &self.light } else { &self.resolve };
        let entries: Vec<wgpu::BindGroupEntry<'_>> = resources
            .iter()
            .enumerate()
            .map(|(i, r)| wgpu::BindGroupEntry { binding: i as u32, resource: r.clone() })
            .collect();
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(entry.name()),
            layout: &module.bind_layout,
            entries: &entries,
        })
    }
}

/// A compute pipeline of the frame's passes.
#[derive(Debug, Clone)]
pub(crate) struct PassPipeline {
    pipeline: wgpu::ComputePipeline,
}

impl PassPipeline {
    /// Records one dispatch of `groups` workgroups with `bind` as its bind
    /// group, timed by `timer` under `label`.
    pub(crate) fn dispatch(
        &self,
        enc: &mut wgpu::CommandEncoder,
        bind: &wgpu::BindGroup,
        groups: (u32, u32),
        timer: Option<&mut Timestamps>,
        label: &'static str,
    ) -> Result<(), Error> {
        let timestamp_writes = match timer {
            Some(t) => t.compute_pass(label)?,
            None => None,
        };
        let mut c = enc.begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some(label), timestamp_writes });
        c.set_pipeline(&self.pipeline);
        c.set_bind_group(0, bind, &[]);
        c.dispatch_workgroups(groups.0, groups.1, 1);
        Ok(())
    }
}
