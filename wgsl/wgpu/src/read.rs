//! Reading a buffer back to the host: the resolved image, the rate bits,
//! for tests, tools and debugging views; a frame itself never leaves the
//! device.

use crate::Error;

/// Copies the first `size` bytes of `buffer` (usage `COPY_SRC`) back to the
/// host: submits a copy, then blocks until the device is done. For
/// [`crate::Outputs::resolved`] (`bytemuck::cast_slice::<u8, [f32; 4]>`)
/// or the rate bits ([`crate::rate_of`] on [`crate::Outputs::metadata`]).
pub fn read_buffer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
    size: u64,
) -> Result<Vec<u8>, Error> {
    let staging = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("agaa read-back"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut enc = device.create_command_encoder(&Default::default());
    enc.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
    queue.submit([enc.finish()]);
    map_read(device, &staging)
}

/// Maps a `MAP_READ` buffer whose copies have been submitted, blocking
/// until the device is done, and copies it out.
pub fn map_read(device: &wgpu::Device, staging: &wgpu::Buffer) -> Result<Vec<u8>, Error> {
    let slice = staging.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| Error::device("poll", e))?;
    rx.recv().map_err(|e| Error::device("map", e))?.map_err(|e| Error::device("map", e))?;
    let data = slice.get_mapped_range().map_err(|e| Error::device("map range", e))?.to_vec();
    staging.unmap();
    Ok(data)
}
