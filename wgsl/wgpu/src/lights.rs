//! The lights a frame is lit by: a sun and up to [`MAX_LIGHTS`] point
//! lights, all in the camera's view space (the passes shade in view space).

use crate::Error;
use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// Point lights the light uniform holds (`FRAME_MAX_LIGHTS` in
/// `frame.wgsl`, and the tile's light bitmask: 8 × 32 bits).
pub const MAX_LIGHTS: usize = 256;

/// A point light as the passes read it (`PassLight`, 32 bytes): a sphere
/// of influence of `radius` around `position`, the inverse-square falloff
/// windowed to zero at the radius (UE4's, `agaa_math::light`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct GpuLight {
    /// Position, view space.
    pub position: [f32; 3],
    /// `1 / radius`.
    pub inv_radius: f32,
    /// Radiant intensity per channel (linear RGB).
    pub intensity: [f32; 3],
    /// Radius of influence, in view-space units; positive.
    pub radius: f32,
}

impl GpuLight {
    /// A light at `position` (view space) of `intensity` and `radius`.
    pub fn new(position: Vec3, intensity: Vec3, radius: f32) -> GpuLight {
        GpuLight { position: position.to_array(), inv_radius: 1.0 / radius, intensity: intensity.to_array(), radius }
    }
}

/// The directional light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sun {
    /// Unit direction toward the sun, view space.
    pub direction: Vec3,
    /// Illuminance per channel (linear RGB); zero for none.
    pub illuminance: Vec3,
}

/// The lights on the device: a uniform (and storage) buffer of
/// [`MAX_LIGHTS`] [`GpuLight`]s, and the sun, which travels in each
/// frame's uniforms.
#[derive(Debug)]
pub struct Lights {
    buffer: wgpu::Buffer,
    sun: Sun,
    written: u32,
    active: u32,
}

impl Lights {
    /// The buffer, with no point light and no sun.
    pub fn new(device: &wgpu::Device) -> Lights {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("agaa lights"),
            size: (MAX_LIGHTS * core::mem::size_of::<GpuLight>()) as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Lights { buffer, sun: Sun { direction: Vec3::Z, illuminance: Vec3::ZERO }, written: 0, active: 0 }
    }

    /// Sets the sun and the point lights, every one of them active. The
    /// points reach the buffer with the queue's next submission
    /// (`Queue::write_buffer`): a frame recorded before this call and
    /// submitted after it sees the new points, as any wgpu write.
    pub fn set(&mut self, queue: &wgpu::Queue, sun: Sun, points: &[GpuLight]) -> Result<(), Error> {
        if points.len() > MAX_LIGHTS {
            return Err(Error::BadInput(format!(
                "{} point lights; the light uniform holds {MAX_LIGHTS}",
                points.len()
            )));
        }
        if !sun.direction.is_finite() || !sun.illuminance.is_finite() {
            return Err(Error::BadInput(format!("the sun {sun:?} is not finite")));
        }
        if let Some(bad) = points.iter().find(|l| !(l.radius > 0.0 && l.radius.is_finite())) {
            return Err(Error::BadInput(format!(
                "a point light of radius {}: radii are positive and finite",
                bad.radius
            )));
        }
        if !points.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(points));
        }
        self.sun = sun;
        self.written = points.len() as u32;
        self.active = self.written;
        Ok(())
    }

    /// Lights only the first `k` of the points set (clamped to their
    /// count) from the next recorded frame on, without writing the buffer;
    /// returns the count in use.
    #[cfg(feature = "diagnostics")]
    pub fn use_first(&mut self, k: usize) -> u32 {
        self.active = k.min(self.written as usize) as u32;
        self.active
    }

    /// The sun.
    pub fn sun(&self) -> Sun {
        self.sun
    }

    /// Point lights in use.
    pub fn count(&self) -> u32 {
        self.active
    }

    /// The buffer the lighting pass binds.
    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }
}
