//! The two frames of the scene and ODIN's thruster layout in the body frame.
//!
//! Data are NED (x north, y east, z down). The GPU draws in a right-handed y-up frame:
//! `render = (north, up, east) = (x, -z, y)`. It is right-handed because north × up = east in
//! NED (N × (−D) = E), and "up" on screen is −z, so a deeper point is drawn lower.

use vehicle::{thrusters::configuration_matrix, OdinParams};

/// Maps a NED point (or direction) to the y-up render frame.
pub fn ned_to_render(p: [f64; 3]) -> [f64; 3] {
    [p[0], -p[2], p[1]]
}

/// One thruster in the body frame: where it sits and the direction of its force for F > 0.
#[derive(Clone, Copy, Debug)]
pub struct ThrusterMount {
    pub position: [f64; 3],
    pub direction: [f64; 3],
}

/// The eight thrusters, derived from E (A.4) so the drawing cannot disagree with the
/// allocation. Column i of E is (d, r × d): the force direction d and its moment. The line of
/// action is r = (d × m)/|d|² + λd; λ = 0 picks its point closest to the centre. That is
/// exact for thrusters 1–4 (radius R_z, in the horizontal plane) and, for the vertical
/// thrusters 5–8, whose height E does not fix, places them in the horizontal plane at radius R.
pub fn thruster_mounts() -> [ThrusterMount; 8] {
    let e = configuration_matrix(&OdinParams::paper());
    std::array::from_fn(|i| {
        let d = [e[(0, i)], e[(1, i)], e[(2, i)]];
        let m = [e[(3, i)], e[(4, i)], e[(5, i)]];
        let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let c = [d[1] * m[2] - d[2] * m[1], d[2] * m[0] - d[0] * m[2], d[0] * m[1] - d[1] * m[0]];
        ThrusterMount { position: c.map(|v| v / dd), direction: d.map(|v| v / dd.sqrt()) }
    })
}
