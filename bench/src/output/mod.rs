//! Output folders written whole or not at all, PNG images, and labels.
//!
//! A command that writes pictures writes them into a temporary sibling of
//! the folder the user named, and renames it into place only when every
//! file is written: a failed run leaves nothing half-written, and a
//! previous run's folder is never overwritten without `--force`.

pub mod font;

use std::path::{Path, PathBuf};

/// A folder being written; [`OutputDir::commit`] puts it in place, dropping
/// it uncommitted removes what was written.
#[derive(Debug)]
pub struct OutputDir {
    target: PathBuf,
    staging: PathBuf,
    committed: bool,
}

impl OutputDir {
    /// Starts writing `target`. Fails, saying why, when `target` exists and
    /// is not an empty folder (unless `force`), or when its parent cannot be
    /// written.
    pub fn create(target: &Path, force: bool) -> Result<OutputDir, String> {
        if target.exists() {
            if !target.is_dir() {
                return Err(format!("{} exists and is not a folder", target.display()));
            }
            let non_empty = std::fs::read_dir(target)
                .map_err(|e| format!("cannot read {}: {e}", target.display()))?
                .next()
                .is_some();
            if non_empty && !force {
                return Err(format!(
                    "{} exists and is not empty (a previous run's output?); choose another --out or pass --force to replace it",
                    target.display()
                ));
            }
        }
        let parent = target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        std::fs::create_dir_all(parent).map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
        let name = target.file_name().ok_or_else(|| format!("{} is not a folder path", target.display()))?;
        let staging = parent.join(format!(".{}.tmp-{}", name.to_string_lossy(), std::process::id()));
        let _ = std::fs::remove_dir_all(&staging);
        std::fs::create_dir(&staging).map_err(|e| format!("cannot write into {}: {e}", parent.display()))?;
        Ok(OutputDir { target: target.to_path_buf(), staging, committed: false })
    }

    /// Where a file called `name` is written until the commit.
    pub fn path(&self, name: &str) -> PathBuf {
        self.staging.join(name)
    }

    /// The folder the files end up in.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Moves the written folder into place (replacing an empty or, with
    /// `force`, a previous one).
    pub fn commit(mut self) -> Result<PathBuf, String> {
        if self.target.exists() {
            std::fs::remove_dir_all(&self.target)
                .map_err(|e| format!("cannot replace {}: {e}", self.target.display()))?;
        }
        std::fs::rename(&self.staging, &self.target)
            .map_err(|e| format!("cannot move the output into {}: {e}", self.target.display()))?;
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// An 8-bit RGB image.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major RGB bytes.
    pub rgb: Vec<u8>,
}

impl Image {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Image {
        Image { width, height, rgb: vec![0; width as usize * height as usize * 3] }
    }

    /// An image from linear display values in `[0, 1]` per pixel, sRGB-encoded.
    pub fn from_linear(width: u32, height: u32, f: impl Fn(u32, u32) -> glam::Vec3) -> Image {
        let mut img = Image::new(width, height);
        for y in 0..height {
            for x in 0..width {
                img.set(x, y, f(x, y).to_array().map(|c| (srgb_encode(c) * 255.0 + 0.5) as u8));
            }
        }
        img
    }

    /// An image from values already display-encoded in `[0, 1]` (no sRGB curve).
    pub fn from_display(width: u32, height: u32, f: impl Fn(u32, u32) -> glam::Vec3) -> Image {
        let mut img = Image::new(width, height);
        for y in 0..height {
            for x in 0..width {
                img.set(x, y, f(x, y).to_array().map(|c| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8));
            }
        }
        img
    }

    /// Sets a pixel.
    pub fn set(&mut self, x: u32, y: u32, rgb: [u8; 3]) {
        let at = (y as usize * self.width as usize + x as usize) * 3;
        self.rgb[at..at + 3].copy_from_slice(&rgb);
    }

    /// A pixel.
    pub fn get(&self, x: u32, y: u32) -> [u8; 3] {
        let at = (y as usize * self.width as usize + x as usize) * 3;
        [self.rgb[at], self.rgb[at + 1], self.rgb[at + 2]]
    }

    /// Writes the image as a PNG.
    pub fn write_png(&self, path: &Path) -> Result<(), String> {
        let file = std::fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let mut enc = png::Encoder::new(std::io::BufWriter::new(file), self.width, self.height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().map_err(|e| format!("{}: {e}", path.display()))?;
        w.write_image_data(&self.rgb).map_err(|e| format!("{}: {e}", path.display()))?;
        w.finish().map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// The sRGB transfer function of a linear value clamped to `[0, 1]` (the
/// present pass's, so that the bench's PNGs and a view's 8-bit target agree).
pub use agaa_wgpu::srgb_encode;
