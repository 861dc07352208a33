//! naga validation and translation to every target.

use crate::{Composed, ShaderError};
use naga::back;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

/// A naga backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// SPIR-V 1.0 (Vulkan).
    SpirV,
    /// GLSL ES 3.10, the first GLSL ES with compute shaders (GL, llvmpipe).
    Glsl,
    /// HLSL shader model 5.1 (D3D12).
    Hlsl,
    /// MSL 2.0 (Metal).
    Msl,
}

impl Target {
    /// Every backend.
    pub const ALL: [Target; 4] = [Target::SpirV, Target::Glsl, Target::Hlsl, Target::Msl];

    /// The backend's name.
    pub fn name(self) -> &'static str {
        match self {
            Target::SpirV => "spv",
            Target::Glsl => "glsl",
            Target::Hlsl => "hlsl",
            Target::Msl => "msl",
        }
    }
}

/// A located error: the innermost labelled span gives the file and line,
/// and every label is listed with its own file and line.
fn located(c: &Composed, stage: &'static str, message: String, labels: Vec<(naga::Span, String)>) -> ShaderError {
    let src = c.source();
    let mut text = message;
    let mut at = None;
    for (span, label) in labels.iter().filter(|(s, _)| s.is_defined()) {
        let l = span.location(src);
        let (path, line) = c.locate(l.line_number as usize);
        text.push_str(&format!("\n  {path}:{line}:{}: {label}", l.line_position));
        at = Some((path.to_string(), line, l.line_position as usize));
    }
    match at {
        Some((path, line, column)) => ShaderError { stage, path: Some(path), line, column, message: text },
        None => ShaderError { stage, path: None, line: 0, column: 0, message: text },
    }
}

/// Parses and validates a composed source with every validation flag.
pub fn validate(c: &Composed) -> Result<(naga::Module, ModuleInfo), ShaderError> {
    let src = c.source();
    let module = naga::front::wgsl::parse_str(src).map_err(|e| {
        let labels = e.labels().map(|(s, l)| (s, l.to_string())).collect();
        located(c, "parse", e.message().to_string(), labels)
    })?;
    let info = Validator::new(ValidationFlags::all(), Capabilities::empty()).validate(&module).map_err(|e| {
        let mut message = e.as_inner().to_string();
        let mut source = std::error::Error::source(e.as_inner());
        while let Some(inner) = source {
            message.push_str(&format!(": {inner}"));
            source = inner.source();
        }
        let labels = e.spans().map(|(s, l)| (*s, l.clone())).collect();
        located(c, "validate", message, labels)
    })?;
    Ok((module, info))
}

/// Parses and validates a standalone source labelled `path`.
pub fn validate_source(path: &str, source: &str) -> Result<(naga::Module, ModuleInfo), ShaderError> {
    validate(&crate::compose(&[]).with(path, source))
}

/// Translates a validated module for `target`; `entry_point` is a compute
/// entry point (GLSL and the others write one entry point at a time).
pub fn translate(
    module: &naga::Module,
    info: &ModuleInfo,
    target: Target,
    entry_point: &str,
) -> Result<String, ShaderError> {
    let fail = |e: String| ShaderError { stage: target.name(), path: None, line: 0, column: 0, message: e };
    let stage = naga::ShaderStage::Compute;
    match target {
        Target::SpirV => {
            let pipeline = back::spv::PipelineOptions { shader_stage: stage, entry_point: entry_point.to_string() };
            let words = back::spv::write_vec(module, info, &back::spv::Options::default(), Some(&pipeline))
                .map_err(|e| fail(e.to_string()))?;
            Ok(format!("{} SPIR-V words", words.len()))
        }
        Target::Glsl => {
            let options = back::glsl::Options { version: back::glsl::Version::new_gles(310), ..Default::default() };
            let pipeline = back::glsl::PipelineOptions {
                shader_stage: stage,
                entry_point: entry_point.to_string(),
                multiview: None,
            };
            let mut out = String::new();
            let mut w = back::glsl::Writer::new(&mut out, module, info, &options, &pipeline, Default::default())
                .map_err(|e| fail(e.to_string()))?;
            w.write().map_err(|e| fail(e.to_string()))?;
            Ok(out)
        }
        Target::Hlsl => {
            let options = back::hlsl::Options::default();
            let pipeline = back::hlsl::PipelineOptions { entry_point: Some((stage, entry_point.to_string())) };
            let mut out = String::new();
            back::hlsl::Writer::new(&mut out, &options, &pipeline)
                .write(module, info, None)
                .map_err(|e| fail(e.to_string()))?;
            Ok(out)
        }
        Target::Msl => {
            let pipeline = back::msl::PipelineOptions {
                entry_point: Some((stage, entry_point.to_string())),
                ..Default::default()
            };
            let (out, _) = back::msl::write_string(module, info, &back::msl::Options::default(), &pipeline)
                .map_err(|e| fail(e.to_string()))?;
            Ok(out)
        }
    }
}
