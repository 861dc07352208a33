//! naga validation of composed sources (the WGSL front end only).

use crate::{Composed, ShaderError};
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

/// A located error: the innermost labelled span gives the file and line,
/// and every label is listed with its own file and line.
pub(crate) fn located(
    c: &Composed,
    stage: &'static str,
    message: String,
    labels: Vec<(naga::Span, String)>,
) -> ShaderError {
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
