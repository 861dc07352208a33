//! The bytes behind a glTF URI: a file beside the glTF (its path
//! percent-decoded), a `data:` URI (base64 or percent-encoded), the GLB's
//! BIN chunk; and the FNV-1a hash of every file read, the asset's cache key.

use std::path::Path;

/// FNV-1a, 64 bits (Fowler, Noll, Vo): `h = (h ⊕ byte) · 0x100000001b3`
/// from `h = 0xcbf29ce484222325`, one byte at a time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fnv1a(u64);

impl Fnv1a {
    /// FNV-1a's offset basis.
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    /// FNV-1a's 64-bit prime.
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// The hash of nothing.
    pub fn new() -> Fnv1a {
        Fnv1a(Self::OFFSET)
    }

    /// Hashes `bytes`.
    pub fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(Self::PRIME);
        }
    }

    /// Hashes one file's content: its length (8 bytes, little-endian), then
    /// its bytes, so that a byte moved from one file to the next changes
    /// the hash too.
    pub fn write_file(&mut self, bytes: &[u8]) {
        self.write(&(bytes.len() as u64).to_le_bytes());
        self.write(bytes);
    }

    /// The hash so far.
    pub fn finish(&self) -> u64 {
        self.0
    }
}

impl Default for Fnv1a {
    fn default() -> Fnv1a {
        Fnv1a::new()
    }
}

/// The value of each base64 character (RFC 4648's standard alphabet, and
/// its URL-safe `-` and `_`), 255 for any other byte.
const BASE64: [u8; 256] = {
    let mut t = [255u8; 256];
    let alphabet = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut i = 0;
    while i < 64 {
        t[alphabet[i] as usize] = i as u8;
        i += 1;
    }
    t[b'-' as usize] = 62;
    t[b'_' as usize] = 63;
    t
};

/// Decodes base64 (RFC 4648 §4, or §5's URL-safe alphabet), with or
/// without its `=` padding. `None` on a character outside the alphabet, on
/// anything but padding after the first `=`, or on a length that leaves a
/// lone 6-bit character (4k + 1 characters).
pub fn decode_base64(text: &str) -> Option<Vec<u8>> {
    let bytes = text.as_bytes();
    let body_len = bytes.iter().position(|&c| c == b'=').unwrap_or(bytes.len());
    let (body, padding) = bytes.split_at(body_len);
    if padding.len() > 2 || padding.iter().any(|&c| c != b'=') || body.len() % 4 == 1 {
        return None;
    }
    let mut out = Vec::with_capacity(body.len() / 4 * 3 + 2);
    let (mut acc, mut bits) = (0u32, 0u32);
    for &c in body {
        let v = BASE64[c as usize];
        if v == 255 {
            return None;
        }
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    Some(out)
}

/// Decodes `%XX` escapes (RFC 3986 §2.1) to bytes. `None` on a `%` not
/// followed by two hex digits.
pub fn percent_decode(text: &str) -> Option<Vec<u8>> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = |k: usize| bytes.get(k).and_then(|&c| (c as char).to_digit(16));
            out.push((hex(i + 1)? * 16 + hex(i + 2)?) as u8);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(out)
}

/// What a URI names.
#[derive(Debug, Clone, PartialEq)]
pub enum Uri {
    /// A `data:` URI's bytes and media type (`None` where it gives none).
    Data {
        /// The media type, e.g. `image/png`.
        mime: Option<String>,
        /// The decoded payload.
        bytes: Vec<u8>,
    },
    /// A file, relative to the glTF's folder (or absolute).
    File(std::path::PathBuf),
}

/// Resolves `uri` against the folder `dir` of the glTF that names it:
/// `data:[mime][;base64],payload`, a `file:` URI, or a relative path
/// (percent-decoded). Any other scheme (`http:`, ...) is an error.
pub fn parse_uri(uri: &str, dir: &Path) -> Result<Uri, String> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (header, payload) = rest.split_once(',').ok_or("a data: URI without its ','")?;
        let (mime, base64) = match header.strip_suffix(";base64") {
            Some(mime) => (mime, true),
            None => (header, false),
        };
        let bytes = if base64 { decode_base64(payload) } else { percent_decode(payload) };
        let bytes = bytes.ok_or("a data: URI whose payload does not decode")?;
        let mime = mime.split(';').next().filter(|m| !m.is_empty()).map(str::to_string);
        return Ok(Uri::Data { mime, bytes });
    }
    let path = match uri.split_once(':') {
        // A scheme is two or more letters before a ':' (one is a drive letter).
        Some((scheme, rest)) if scheme.len() > 1 && scheme.chars().all(|c| c.is_ascii_alphanumeric()) => {
            if scheme.eq_ignore_ascii_case("file") {
                rest.strip_prefix("//").unwrap_or(rest)
            } else {
                return Err(format!("URI scheme {scheme}: is not supported (files and data: URIs only)"));
            }
        }
        _ => uri,
    };
    let decoded = percent_decode(path).ok_or("a URI with a bad %-escape")?;
    let decoded = String::from_utf8(decoded).map_err(|_| "a URI that is not UTF-8 once %-decoded")?;
    Ok(Uri::File(dir.join(decoded)))
}

/// An I/O error's text without Rust's ` (os error N)` suffix.
pub fn io_text(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.find(" (os error ") {
        Some(k) => text[..k].to_string(),
        None => text,
    }
}

/// Reads the file `path` and hashes it into `hash`.
pub fn read_file(path: &Path, hash: &mut Fnv1a) -> Result<Vec<u8>, String> {
    let bytes = std::fs::read(path).map_err(|e| io_text(&e))?;
    hash.write_file(&bytes);
    Ok(bytes)
}

/// `"{what} {index} ({uri})"`, or `"{what} {index}"` for a `data:` URI or
/// none: how an error names a buffer or an image. A URI past
/// [`LABEL_CHARS`] is cut there, with an ellipsis.
pub fn label(what: &str, index: usize, uri: Option<&str>) -> String {
    match uri {
        Some(u) if !u.starts_with("data:") => match u.char_indices().nth(LABEL_CHARS) {
            Some((cut, _)) => format!("{what} {index} ({}…)", &u[..cut]),
            None => format!("{what} {index} ({u})"),
        },
        _ => format!("{what} {index}"),
    }
}

/// The longest URI an error message quotes whole: a file name, not a
/// mangled `data:` URI's payload.
pub const LABEL_CHARS: usize = 80;

/// Every buffer's bytes, in index order: the GLB's BIN chunk, a `data:`
/// URI, or a file beside the glTF (hashed into `hash` as read). Each holds
/// at least its `byteLength`.
pub fn load_buffers(
    doc: &gltf::Document,
    blob: Option<&[u8]>,
    dir: &Path,
    hash: &mut Fnv1a,
) -> Result<Vec<Vec<u8>>, String> {
    let mut out = Vec::new();
    for buffer in doc.buffers() {
        let (uri, data) = match buffer.source() {
            gltf::buffer::Source::Bin => (None, blob.map(<[u8]>::to_vec).ok_or("the GLB has no BIN chunk".to_string())),
            gltf::buffer::Source::Uri(uri) => (
                Some(uri),
                parse_uri(uri, dir).and_then(|u| match u {
                    Uri::Data { bytes, .. } => Ok(bytes),
                    Uri::File(path) => read_file(&path, hash),
                }),
            ),
        };
        let label = label("buffer", buffer.index(), uri);
        let data = data.map_err(|e| format!("{label}: {e}"))?;
        if data.len() < buffer.length() {
            return Err(format!("{label}: {} bytes, byteLength {}", data.len(), buffer.length()));
        }
        out.push(data);
    }
    Ok(out)
}

/// The bytes of buffer view `view` (within its buffer's, checked).
pub fn view_bytes<'b>(view: &gltf::buffer::View, buffers: &'b [Vec<u8>]) -> Result<&'b [u8], String> {
    let data = buffers.get(view.buffer().index()).map(Vec::as_slice).unwrap_or(&[]);
    view.offset()
        .checked_add(view.length())
        .and_then(|end| data.get(view.offset()..end))
        .ok_or_else(|| format!("buffer view {} lies past the end of its buffer", view.index()))
}
