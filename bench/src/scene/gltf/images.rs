//! A glTF image's bytes decoded to 8-bit RGBA, top row first: PNG (the
//! `png` crate, every color type and depth normalized) and JPEG
//! (`jpeg-decoder`: gray, RGB, CMYK). Any other format is an error that
//! names it (KTX2, WebP, DDS, ...), read from the mime type where the file
//! gives one, else from the bytes' signature.

use super::AssetImage;
use super::sources::{self, Fnv1a, Uri};
use std::path::Path;

/// The longest side an image may have: a 16384² RGBA image is 1 GiB, and
/// past that the decode alone would hold most of the machine's memory (the
/// upload checks its device's own texture limit).
pub const MAX_IMAGE_SIDE: u32 = 16384;

/// The most bytes a decoder may allocate: one RGBA image of
/// [`MAX_IMAGE_SIDE`]² (a 16-bit PNG's rows are stripped to 8 bits as read).
const MAX_DECODE_BYTES: usize = 4 * (MAX_IMAGE_SIDE as usize) * (MAX_IMAGE_SIDE as usize);

const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";
const JPEG_SIGNATURE: &[u8] = &[0xFF, 0xD8, 0xFF];
const KTX2_SIGNATURE: &[u8] = b"\xABKTX 20\xBB\r\n\x1a\n";

/// A glTF image's encoded bytes and the mime type the file gives them.
#[derive(Debug, Clone, PartialEq)]
pub struct Encoded {
    /// The PNG or JPEG file's bytes (so far unchecked).
    pub bytes: Vec<u8>,
    /// The mime type, where the file gives one.
    pub mime: Option<String>,
}

/// Reads glTF image `index`'s bytes from its buffer view, `data:` URI or
/// file (hashed into `hash` as read), for [`decode`]. A mime type other
/// than PNG's or JPEG's fails before any file is read. (From the JSON:
/// gltf 1.4's `Image::source` unwraps a buffer view's mime type and a URI
/// that may be absent.)
pub fn read(
    doc: &gltf::Document,
    index: usize,
    buffers: &[Vec<u8>],
    dir: &Path,
    hash: &mut Fnv1a,
) -> Result<Encoded, String> {
    let json = doc.as_json().images.get(index).ok_or("does not exist")?;
    let mime = json.mime_type.as_ref().map(|m| m.0.clone());
    check_mime(mime.as_deref())?;
    if let Some(view) = &json.buffer_view {
        let view = doc.views().nth(view.value()).ok_or("its buffer view does not exist")?;
        return Ok(Encoded { bytes: sources::view_bytes(&view, buffers)?.to_vec(), mime });
    }
    match sources::parse_uri(json.uri.as_deref().ok_or("neither a uri nor a bufferView")?, dir)? {
        Uri::Data { mime: data_mime, bytes } => {
            check_mime(data_mime.as_deref())?;
            Ok(Encoded { bytes, mime: data_mime.or(mime) })
        }
        Uri::File(path) => Ok(Encoded { bytes: sources::read_file(&path, hash)?, mime }),
    }
}

/// An error for a mime type that is neither PNG's nor JPEG's.
fn check_mime(mime: Option<&str>) -> Result<(), String> {
    match mime.map(str::to_ascii_lowercase).as_deref() {
        None | Some("image/png" | "image/jpeg" | "image/jpg") => Ok(()),
        Some(m) => Err(unsupported(m)),
    }
}

/// "X is not supported", with X the format's name where it is a known one.
fn unsupported(format: &str) -> String {
    let name = match format {
        "image/ktx2" => "KTX2",
        "image/webp" => "WebP",
        "image/vnd-ms.dds" | "image/vnd.ms-dds" => "DDS",
        other => other,
    };
    format!("{name} is not supported (PNG and JPEG only)")
}

/// Decodes PNG or JPEG `bytes` (told apart by their signature) to RGBA8.
/// `mime` only names the format in the error for other bytes.
pub fn decode(bytes: &[u8], mime: Option<&str>) -> Result<AssetImage, String> {
    if bytes.starts_with(PNG_SIGNATURE) {
        decode_png(bytes).map_err(|e| format!("PNG: {e}"))
    } else if bytes.starts_with(JPEG_SIGNATURE) {
        decode_jpeg(bytes).map_err(|e| format!("JPEG: {e}"))
    } else if bytes.starts_with(KTX2_SIGNATURE) {
        Err(unsupported("image/ktx2"))
    } else if bytes.len() >= 12 && &bytes[..4] == b"RIFF" && &bytes[8..12] == b"WEBP" {
        Err(unsupported("image/webp"))
    } else if bytes.starts_with(b"DDS ") {
        Err(unsupported("image/vnd-ms.dds"))
    } else {
        match mime {
            Some(m) => Err(format!("the bytes are neither PNG nor JPEG (mime type {m})")),
            None => Err("the bytes are neither PNG nor JPEG".to_string()),
        }
    }
}

/// An error for a side of 0 or past [`MAX_IMAGE_SIDE`].
fn check_size(width: u32, height: u32) -> Result<(), String> {
    if width == 0 || height == 0 || width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(format!("{width}×{height} pixels: each side must be 1 to {MAX_IMAGE_SIDE}"));
    }
    Ok(())
}

/// A PNG of any color type and depth as RGBA8: palettes and low-depth
/// gray expanded (`tRNS` to alpha), 16-bit channels stripped to their high
/// byte, gray copied to RGB, alpha 255 where the image has none.
fn decode_png(bytes: &[u8]) -> Result<AssetImage, String> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::normalize_to_color8());
    decoder.set_limits(png::Limits { bytes: MAX_DECODE_BYTES });
    let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
    let (width, height) = (reader.info().width, reader.info().height);
    check_size(width, height)?;
    let size = reader.output_buffer_size().ok_or("too large")?;
    let mut buf = vec![0; size];
    let frame = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    // An APNG's first frame may be smaller than its canvas.
    let (width, height) = (frame.width.min(width), frame.height.min(height));
    let (color, depth) = (frame.color_type, frame.bit_depth);
    if depth != png::BitDepth::Eight {
        return Err(format!("{depth:?} bits per channel after normalizing"));
    }
    let row = frame.line_size;
    let pixels = (width as usize) * (height as usize);
    let mut rgba = Vec::with_capacity(4 * pixels);
    for y in 0..height as usize {
        let line = buf.get(y * row..(y + 1) * row).ok_or("short image data")?;
        match color {
            png::ColorType::Rgba => line.chunks_exact(4).for_each(|p| rgba.extend_from_slice(p)),
            png::ColorType::Rgb => line.chunks_exact(3).for_each(|p| rgba.extend_from_slice(&[p[0], p[1], p[2], 255])),
            png::ColorType::GrayscaleAlpha => {
                line.chunks_exact(2).for_each(|p| rgba.extend_from_slice(&[p[0], p[0], p[0], p[1]]))
            }
            png::ColorType::Grayscale => line.iter().for_each(|&g| rgba.extend_from_slice(&[g, g, g, 255])),
            png::ColorType::Indexed => return Err("a palette left unexpanded".to_string()),
        }
    }
    if rgba.len() != 4 * pixels {
        return Err("short image data".to_string());
    }
    Ok(AssetImage { width, height, rgba })
}

/// A baseline or progressive JPEG as RGBA8: RGB as is, gray copied to RGB
/// (16-bit gray to its high byte), CMYK as `R = (255 − C)(255 − K)/255`
/// and so on (the `image` crate's conversion of `jpeg-decoder`'s CMYK),
/// alpha 255.
fn decode_jpeg(bytes: &[u8]) -> Result<AssetImage, String> {
    let mut decoder = jpeg_decoder::Decoder::new(bytes);
    decoder.set_max_decoding_buffer_size(MAX_DECODE_BYTES);
    decoder.read_info().map_err(|e| e.to_string())?;
    let info = decoder.info().ok_or("no header")?;
    let (width, height) = (u32::from(info.width), u32::from(info.height));
    check_size(width, height)?;
    let data = decoder.decode().map_err(|e| e.to_string())?;
    let pixels = (width as usize) * (height as usize);
    let channels = info.pixel_format.pixel_bytes();
    if data.len() < channels * pixels {
        return Err("short image data".to_string());
    }
    let data = &data[..channels * pixels];
    let mut rgba = Vec::with_capacity(4 * pixels);
    match info.pixel_format {
        jpeg_decoder::PixelFormat::RGB24 => {
            data.chunks_exact(3).for_each(|p| rgba.extend_from_slice(&[p[0], p[1], p[2], 255]))
        }
        jpeg_decoder::PixelFormat::L8 => data.iter().for_each(|&g| rgba.extend_from_slice(&[g, g, g, 255])),
        jpeg_decoder::PixelFormat::L16 => data.chunks_exact(2).for_each(|p| {
            let g = (u16::from_ne_bytes([p[0], p[1]]) >> 8) as u8;
            rgba.extend_from_slice(&[g, g, g, 255]);
        }),
        jpeg_decoder::PixelFormat::CMYK32 => data.chunks_exact(4).for_each(|p| {
            let k = 255 - u32::from(p[3]);
            let ink = |c: u8| ((255 - u32::from(c)) * k / 255) as u8;
            rgba.extend_from_slice(&[ink(p[0]), ink(p[1]), ink(p[2]), 255]);
        }),
    }
    Ok(AssetImage { width, height, rgba })
}
