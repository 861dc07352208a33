//! The sample patterns a renderer's fill jitters its layers by.

use glam::Vec2;

/// The D3D standard sample positions in 1/16 pixel, +Y down
/// (`D3D11_STANDARD_MULTISAMPLE_PATTERN`), so results read like MSAA's.
const PATTERN_1: [[i8; 2]; 1] = [[0, 0]];
const PATTERN_2: [[i8; 2]; 2] = [[4, 4], [-4, -4]];
const PATTERN_4: [[i8; 2]; 4] = [[-2, -6], [6, -2], [-6, 2], [2, 6]];
const PATTERN_8: [[i8; 2]; 8] = [[1, -3], [-1, 3], [5, 1], [-3, -5], [-5, 5], [-7, -1], [3, 7], [7, -7]];
const PATTERN_16: [[i8; 2]; 16] = [
    [1, 1],
    [-1, -3],
    [-3, 2],
    [4, -1],
    [-5, -2],
    [2, 5],
    [5, 3],
    [3, -5],
    [-2, 6],
    [0, -7],
    [-4, -6],
    [-6, 4],
    [-8, 0],
    [7, -4],
    [6, 7],
    [-7, -8],
];

/// Sample counts of the standard patterns.
pub const STANDARD_COUNTS: [u32; 5] = [1, 2, 4, 8, 16];

/// The standard pattern of `n` samples (1, 2, 4, 8 or 16), in pixels from
/// the pixel centre; `None` for other counts.
pub fn standard_pattern(n: u32) -> Option<Vec<Vec2>> {
    let p: &[[i8; 2]] = match n {
        1 => &PATTERN_1,
        2 => &PATTERN_2,
        4 => &PATTERN_4,
        8 => &PATTERN_8,
        16 => &PATTERN_16,
        _ => return None,
    };
    Some(p.iter().map(|&[x, y]| Vec2::new(x as f32, y as f32) / 16.0).collect())
}
