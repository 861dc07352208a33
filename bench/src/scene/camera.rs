//! The camera, its jittered projections, and the sample patterns.
//!
//! View space looks down −Z (right-handed, glam's `camera::rh`), depth
//! in wgpu's `[0, 1]`. Pixel coordinates have their origin at the top-left
//! corner and +Y down, as the rasterizer's; a sample offset is in pixels
//! from the pixel centre, in the same orientation (the D3D convention, so
//! `agaa_wgpu::standard_pattern` reads as D3D documents it).

use glam::{Mat4, Vec2, Vec3};

/// A pinhole camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Eye position, world space.
    pub position: Vec3,
    /// The point looked at.
    pub target: Vec3,
    /// World up.
    pub up: Vec3,
    /// Vertical field of view, radians.
    pub fov_y: f32,
    /// Near plane distance (the far plane is at infinity-ish, [`FAR`]).
    pub near: f32,
}

/// Far plane distance: beyond every scene object.
pub const FAR: f32 = 200.0;

impl Camera {
    /// World → view.
    pub fn view(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.position, self.target, self.up)
    }

    /// `(tan(fov_x/2), tan(fov_y/2))` for an image of `width × height`.
    pub fn tan_half_fov(&self, width: u32, height: u32) -> Vec2 {
        let ty = (0.5 * self.fov_y).tan();
        Vec2::new(ty * width as f32 / height as f32, ty)
    }

    /// View → clip with the image shifted so that the rasterizer's sample at
    /// each pixel centre sees the scene point at `offset` pixels from it.
    ///
    /// The library's: `agaa_wgpu::Camera::projection` jittered by
    /// `agaa_wgpu::jittered_projection`.
    pub fn projection(&self, width: u32, height: u32, offset: Vec2) -> Mat4 {
        let p = agaa_wgpu::Camera::perspective(self.fov_y, width, height).projection(self.near, FAR);
        agaa_wgpu::jittered_projection(p, width, height, offset)
    }

    /// The world-space ray through pixel position `p` (pixels, top-left
    /// origin, +Y down; a pixel's centre is at `x + 0.5`): origin and unit
    /// direction.
    pub fn ray(&self, width: u32, height: u32, p: Vec2) -> (Vec3, Vec3) {
        let t = self.tan_half_fov(width, height);
        let ndc = Vec2::new(2.0 * p.x / width as f32 - 1.0, 1.0 - 2.0 * p.y / height as f32);
        let inv = self.view().inverse();
        let dir = inv.transform_vector3(Vec3::new(ndc.x * t.x, ndc.y * t.y, -1.0)).normalize();
        (self.position, dir)
    }

    /// Positive view depth of a world point (distance along the view axis).
    pub fn view_depth(&self, p: Vec3) -> f32 {
        -self.view().transform_point3(p).z
    }

    /// The pixel position (as [`Camera::ray`] takes it) of a world point.
    pub fn project(&self, width: u32, height: u32, p: Vec3) -> Vec2 {
        let v = self.view().transform_point3(p);
        let t = self.tan_half_fov(width, height);
        let ndc = Vec2::new(v.x / (-v.z * t.x), v.y / (-v.z * t.y));
        Vec2::new((ndc.x + 1.0) * 0.5 * width as f32, (1.0 - ndc.y) * 0.5 * height as f32)
    }
}

/// A stratified pattern of `side²` samples for the reference: one sample
/// per cell of a `side × side` grid, at a position inside the cell drawn
/// from `seed` (deterministic), in pixels from the pixel centre.
pub fn stratified_pattern(side: u32, seed: u64) -> Vec<Vec2> {
    let mut unit = super::unit_stream(seed ^ 0x9E37_79B9_7F4A_7C15);
    let mut out = Vec::with_capacity((side * side) as usize);
    for j in 0..side {
        for i in 0..side {
            let (u, v) = (unit(), unit());
            out.push(Vec2::new((i as f32 + u) / side as f32 - 0.5, (j as f32 + v) / side as f32 - 0.5));
        }
    }
    out
}

/// A sub-pixel camera path: `frames` image offsets (in pixels) on a
/// stratified grid inside one pixel, the motion a slow camera pan makes
/// between frames; every sample of frame `k` is shifted by `path[k]`.
pub fn subpixel_path(frames: u32, seed: u64) -> Vec<Vec2> {
    let side = (frames as f32).sqrt().ceil().max(1.0) as u32;
    stratified_pattern(side, seed ^ 0x5EED).into_iter().take(frames as usize).collect()
}
