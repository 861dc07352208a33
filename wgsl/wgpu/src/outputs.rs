//! What the passes write after the G-buffer, per size, sample count and
//! output: AGAA's metadata, its two lit colors per pixel (the seed's merge
//! layout), the per-sample colors and the resolved image.

use crate::error::checked;
use crate::gbuffer::{BYTES_PER_SAMPLE, MIN_LAYERS};
use crate::mode::{Mode, Output};
use crate::read::read_buffer;
use crate::{Error, TILE};

/// The metadata word of pixel `(x, y)` in a `width`-wide frame and the
/// shift of its 16 bits: for N ≤ 8 two pixels of a row per `u32` (rows
/// padded to an even width; GL cannot store to `R16Uint` textures), for
/// N = 16 a word per pixel. The 16 bits: bit `i` set when sample `i` is in
/// the second aggregate (`agaa_math::cluster::meta_aggregate`), the
/// pixel's shading models above (`meta_model`). WGSL twin:
/// `frame_meta_word` in `frame.wgsl`.
pub fn meta_word(width: u32, samples: u32, x: u32, y: u32) -> (usize, u32) {
    let (x, y, width) = (x as usize, y as usize, width as usize);
    if samples > 8 { (y * width + x, 0) } else { (y * width.div_ceil(2) + x / 2, 16 * (x as u32 & 1)) }
}

/// The metadata of pixel `(x, y)` in `words`, [`Outputs::metadata`] read
/// back: its 16 bits for N ≤ 8, its word for N = 16 (read as the resolve
/// pass reads it, `resolve_aggregates` in `resolve.wgsl`).
pub fn meta_of(words: &[u32], width: u32, samples: u32, x: u32, y: u32) -> u32 {
    let (word, shift) = meta_word(width, samples, x, y);
    if samples > 8 { words[word] } else { (words[word] >> shift) & 0xffff }
}

/// Words of AGAA metadata a `width × height` frame of `samples` allocates.
pub fn meta_words(width: u32, height: u32, samples: u32) -> u64 {
    if samples > 8 { width as u64 * height as u64 } else { width.div_ceil(2) as u64 * height as u64 }
}

/// Words of rate bits per [`TILE`]` × TILE` tile: a bit per pixel.
pub const RATE_WORDS_PER_TILE: u32 = TILE * TILE / 32;
const _: () = assert!((TILE * TILE).is_multiple_of(32), "a tile's rate bits fill whole words");

/// Words of rate bits a `width × height` frame allocates after its
/// [`meta_words`]: [`RATE_WORDS_PER_TILE`] per tile of the lighting pass.
pub fn rate_words(width: u32, height: u32) -> u64 {
    width.div_ceil(TILE) as u64 * height.div_ceil(TILE) as u64 * RATE_WORDS_PER_TILE as u64
}

/// The word of [`Outputs::metadata`] holding pixel `(x, y)`'s rate bit, and
/// the bit: set when the frame's lighting pass lit the pixel sample by
/// sample (every pixel under SSAA, none under [`crate::Rate::Aggregated`]
/// AGAA, the pixels above the threshold under [`crate::Rate::Above`]).
/// Tile-major after the [`meta_words`] words of metadata: tile
/// `(x / TILE, y / TILE)`, row-major over `⌈width / TILE⌉` tiles a row, owns
/// [`RATE_WORDS_PER_TILE`] words, and local pixel `l = (y % TILE)·TILE +
/// x % TILE` is bit `l % 32` of its word `l / 32`. WGSL twin:
/// `frame_rate_word` in `frame.wgsl`.
pub fn rate_bit(width: u32, height: u32, samples: u32, x: u32, y: u32) -> (usize, u32) {
    let tile = (y / TILE) as u64 * width.div_ceil(TILE) as u64 + (x / TILE) as u64;
    let local = (y % TILE) * TILE + x % TILE;
    let word = meta_words(width, height, samples) + tile * RATE_WORDS_PER_TILE as u64 + (local / 32) as u64;
    (word as usize, local % 32)
}

/// Whether the frame whose [`Outputs::metadata`] read back is `words` lit
/// pixel `(x, y)` sample by sample ([`rate_bit`]).
pub fn rate_of(words: &[u32], width: u32, height: u32, samples: u32, x: u32, y: u32) -> bool {
    let (word, bit) = rate_bit(width, height, samples, x, y);
    (words[word] >> bit) & 1 == 1
}

/// Bytes a `w`×`h` frame at `samples` per pixel allocates on the device, at
/// most: per sample the G-buffer's [`BYTES_PER_SAMPLE`] (at least
/// [`MIN_LAYERS`] layers of it) and a color (4 B); per pixel two aggregate
/// colors (8 B), the resolved image (16 B) and the metadata (at most 4 B,
/// and the [`rate_words`] after it), each buffer rounded up to whole
/// `vec4<u32>`s as [`Outputs`] allocates it: a [`crate::GBuffer`] and
/// [`Outputs`] for [`Output::Aggregates`].
pub fn frame_bytes(w: u32, h: u32, samples: u32) -> u64 {
    let pixels = w as u64 * h as u64;
    let gbuffer = samples.max(MIN_LAYERS) as u64 * BYTES_PER_SAMPLE as u64;
    let colors = storage_bytes(pixels * samples as u64) + storage_bytes(pixels * 2);
    pixels * gbuffer + colors + pixels * 16 + storage_bytes(pixels + rate_words(w, h))
}

/// Words in a `vec4<u32>`, the unit the passes store per-sample colors in.
const VEC4_WORDS: u64 = 4;

/// The bytes [`storage`] allocates for `words` 32-bit words: at least one,
/// rounded up to whole 16-byte [`VEC4_WORDS`] groups (the passes bind the
/// per-sample colors as `array<vec4<u32>>`, which a buffer must hold one of
/// at least). Saturates rather than wraps, so that a size past `u64` fails
/// the device's limit check.
fn storage_bytes(words: u64) -> u64 {
    words.max(1).div_ceil(VEC4_WORDS).saturating_mul(4 * VEC4_WORDS)
}

/// A zeroed storage buffer of `words` 32-bit words ([`storage_bytes`] of
/// them), named `label` for the device's errors. Checked against the
/// device's largest buffer and storage binding first, so that a frame too
/// large for the device is an error naming the buffer, its size and the
/// limit, not a validation failure at the first dispatch that binds it.
pub(crate) fn storage(device: &wgpu::Device, label: &'static str, words: u64) -> Result<wgpu::Buffer, Error> {
    let limits = device.limits();
    let limit = limits.max_buffer_size.min(limits.max_storage_buffer_binding_size);
    let bytes = storage_bytes(words);
    if bytes > limit {
        return Err(Error::BufferTooLarge { buffer: label, bytes, limit });
    }
    checked(device, label, || {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: bytes,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    })
}

/// The buffers a frame's passes write, for one size, sample count and
/// [`Output`]: built once and reused by every frame and mode they serve
/// ([`Outputs::serves`]). A buffer the output does not use is one `vec4<u32>`.
#[derive(Debug)]
pub struct Outputs {
    width: u32,
    height: u32,
    samples: u32,
    output: Output,
    meta: wgpu::Buffer,
    aggregates: wgpu::Buffer,
    sample_colors: wgpu::Buffer,
    resolved: wgpu::Buffer,
    unused: wgpu::Buffer,
}

impl Outputs {
    /// Allocates the buffers of `output` for `width × height` at `samples`
    /// per pixel, each checked against the device's limits first.
    pub fn new(device: &wgpu::Device, width: u32, height: u32, samples: u32, output: Output) -> Result<Outputs, Error> {
        if !matches!(samples, 1 | 2 | 4 | 8 | 16) {
            return Err(Error::BadInput(format!("{samples} samples: supported 1, 2, 4, 8, 16")));
        }
        let pixels = width as u64 * height as u64;
        let per_sample = if output == Output::Resolved { 1 } else { pixels * samples as u64 };
        Ok(Outputs {
            width,
            height,
            samples,
            output,
            meta: storage(device, "metadata", meta_words(width, height, samples) + rate_words(width, height))?,
            aggregates: storage(device, "aggregate colors", if output == Output::Aggregates { pixels * 2 } else { 1 })?,
            sample_colors: storage(device, "sample colors", per_sample)?,
            resolved: storage(device, "resolved", pixels * 4)?,
            unused: storage(device, "unused binding", 4)?,
        })
    }

    /// `(width, height)` in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Samples per pixel.
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Whether a frame of `mode` can write these buffers: the same sample
    /// count, and every buffer its output writes (aggregates serve every
    /// output, per-sample colors serve themselves and the resolved image).
    pub fn serves(&self, mode: Mode) -> bool {
        let output_ok = match mode.output {
            Output::Aggregates => self.output == Output::Aggregates,
            Output::Samples => self.output != Output::Resolved,
            Output::Resolved => true,
        };
        mode.samples == self.samples && output_ok
    }

    /// AGAA's metadata, [`meta_words`] words laid out by [`meta_word`]
    /// (written by AGAA frames), then every frame's rate decision,
    /// [`rate_words`] words laid out by [`rate_bit`] (read with [`rate_of`]).
    pub fn metadata(&self) -> &wgpu::Buffer {
        &self.meta
    }

    /// AGAA's two lit colors per pixel ([`Output::Aggregates`]):
    /// `u32` R11G11B10F (`agaa_math::packing::pack_r11g11b10`), pixel-major.
    pub fn aggregates(&self) -> &wgpu::Buffer {
        &self.aggregates
    }

    /// The per-sample colors: each sample's lit color plus its emissive,
    /// linear, `u32` R11G11B10F, `[(y·W + x)·N + i]`: for sample-rate
    /// post-processing (one `vec4<u32>` unless the output is per-sample).
    pub fn sample_colors(&self) -> &wgpu::Buffer {
        &self.sample_colors
    }

    /// The resolved image: `vec4<f32>` per pixel, row-major, RGB the mean
    /// of the tone-mapped samples (display-linear, in `[0, 1)`), or under
    /// [`crate::mode::Resolve::Linear`] the mean of the linear samples.
    pub fn resolved(&self) -> &wgpu::Buffer {
        &self.resolved
    }

    /// The resolved image read back ([`Outputs::resolved`]): RGBA per
    /// pixel, row-major. Submits a copy and blocks until the device is done.
    pub fn read_resolved(&self, device: &wgpu::Device, queue: &wgpu::Queue) -> Result<Vec<[f32; 4]>, Error> {
        let pixels = self.width as u64 * self.height as u64;
        Ok(bytemuck::pod_collect_to_vec(&read_buffer(device, queue, &self.resolved, pixels * 16)?))
    }

    /// The last frame's rate decision read back: per pixel, row-major,
    /// whether its lighting pass lit it sample by sample ([`rate_bit`]'s
    /// bits of [`Outputs::metadata`]). Submits a copy and blocks until the
    /// device is done.
    pub fn read_rates(&self, device: &wgpu::Device, queue: &wgpu::Queue) -> Result<Vec<bool>, Error> {
        let (w, h, n) = (self.width, self.height, self.samples);
        let bytes = 4 * (meta_words(w, h, n) + rate_words(w, h));
        let words: Vec<u32> = bytemuck::pod_collect_to_vec(&read_buffer(device, queue, &self.meta, bytes)?);
        Ok((0..h).flat_map(|y| (0..w).map(move |x| (x, y))).map(|(x, y)| rate_of(&words, w, h, n, x, y)).collect())
    }

    /// Whether these are [`Output::Aggregates`]'s buffers.
    pub(crate) fn has_aggregates(&self) -> bool {
        self.output == Output::Aggregates
    }

    /// What the output was built for.
    pub fn output(&self) -> Output {
        self.output
    }

    pub(crate) fn unused(&self) -> &wgpu::Buffer {
        &self.unused
    }
}
