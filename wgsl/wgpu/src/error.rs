//! What can go wrong, as a typed enum, and the error scopes that turn a
//! device's errors into it.

use agaa_wgsl::{Composed, ShaderError};
use core::fmt;

/// Why a pass could not be built or recorded, or a result not read.
#[derive(Debug, Clone)]
pub enum Error {
    /// A pass did not validate (naga's message, located in the library's
    /// files).
    Shader(ShaderError),
    /// A buffer larger than the device binds as storage.
    BufferTooLarge {
        /// The buffer, as labelled on the device.
        buffer: &'static str,
        /// Its size.
        bytes: u64,
        /// `min(max_buffer_size, max_storage_buffer_binding_size)` of the device.
        limit: u64,
    },
    /// A G-buffer beyond the device's texture size or array layers.
    TextureTooLarge {
        /// Width, height and layers asked for.
        size: [u32; 3],
        /// The device's `max_texture_dimension_2d` and `max_texture_array_layers`.
        limit: [u32; 2],
    },
    /// The device ran out of memory while creating `what`.
    OutOfMemory {
        /// What was being created.
        what: String,
    },
    /// The inputs do not fit each other or the library: a sample count
    /// other than 1, 2, 4, 8, 16, more lights than [`crate::MAX_LIGHTS`], a
    /// G-buffer of another size than the outputs, a texture of another
    /// format or usage, a non-finite camera or light, more passes than a
    /// [`crate::Timestamps`] holds... The message says which and what fits.
    BadInput(String),
    /// The device reported an error while `what` was created or read.
    Device {
        /// What was being done.
        what: String,
        /// wgpu's message.
        message: String,
    },
}

impl Error {
    /// Whether the request exceeds the device's memory or binding limits:
    /// the same frame smaller (fewer pixels or samples) may succeed, where
    /// a bad input ([`Error::is_bad_input`]) must be corrected and the
    /// other errors ([`Error::Shader`], [`Error::Device`]) would recur.
    pub fn is_limit(&self) -> bool {
        matches!(self, Error::BufferTooLarge { .. } | Error::TextureTooLarge { .. } | Error::OutOfMemory { .. })
    }

    /// Whether the inputs are malformed or do not fit each other
    /// ([`Error::BadInput`]).
    pub fn is_bad_input(&self) -> bool {
        matches!(self, Error::BadInput(_))
    }

    pub(crate) fn device(what: &str, message: impl fmt::Display) -> Error {
        Error::Device { what: what.to_string(), message: message.to_string() }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Shader(e) => write!(f, "{e}"),
            Error::BufferTooLarge { buffer, bytes, limit } => write!(
                f,
                "the {buffer} buffer would be {} MiB; this adapter binds at most {} MiB per storage buffer \
                 (max_storage_buffer_binding_size)",
                bytes.div_ceil(1 << 20),
                limit >> 20
            ),
            Error::TextureTooLarge { size: [w, h, l], limit: [side, layers] } => write!(
                f,
                "a {w}×{h} G-buffer of {l} layers does not fit this adapter \
                 (at least 1, at most {side} texels per side and {layers} array layers)"
            ),
            Error::OutOfMemory { what } => write!(f, "{what}: the device is out of memory"),
            Error::BadInput(m) => f.write_str(m),
            Error::Device { what, message } => write!(f, "{what}: {message}"),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Shader(e) => Some(e),
            _ => None,
        }
    }
}

/// Runs `f` inside error scopes for validation, out-of-memory and internal
/// errors, and turns the first error the device reports into an [`Error`]
/// naming `what`: so that a failure is a value, not a panic in wgpu's
/// default uncaptured-error handler. Blocks on the scopes (on native
/// backends they are ready once `f` returns).
pub fn checked<T>(device: &wgpu::Device, what: &str, f: impl FnOnce() -> T) -> Result<T, Error> {
    let scopes = [wgpu::ErrorFilter::Internal, wgpu::ErrorFilter::OutOfMemory, wgpu::ErrorFilter::Validation]
        .map(|filter| device.push_error_scope(filter));
    let out = f();
    // Popped innermost first; the first error found is the one reported.
    let mut first = None;
    for scope in scopes.into_iter().rev() {
        if let Some(e) = pollster::block_on(scope.pop()) {
            first.get_or_insert(e);
        }
    }
    match first {
        Some(wgpu::Error::OutOfMemory { .. }) => Err(Error::OutOfMemory { what: what.to_string() }),
        Some(e) => Err(Error::device(what, e)),
        None => Ok(out),
    }
}

/// A shader module from a composed source, validated by naga first so
/// that an error names the file and line.
pub fn shader_module(device: &wgpu::Device, label: &str, source: &Composed) -> Result<wgpu::ShaderModule, Error> {
    agaa_wgsl::validate(source).map_err(Error::Shader)?;
    checked(device, label, || {
        device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(source.source().into()),
        })
    })
}
