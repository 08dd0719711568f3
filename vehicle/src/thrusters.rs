//! ODIN's thruster layout, E of (A.4): columns 1–4 horizontal, 5–8 vertical.

use crate::{ConfigMatrix, OdinParams};
use std::f64::consts::FRAC_PI_4;

/// Indices (0-based) of the horizontal thrusters, 1–4 in the paper's numbering.
pub const HORIZONTAL: [usize; 4] = [0, 1, 2, 3];
/// Indices (0-based) of the vertical thrusters, 5–8 in the paper's numbering.
pub const VERTICAL: [usize; 4] = [4, 5, 6, 7];

/// The thruster configuration matrix E of (A.4): τ = E F_th in the body frame.
pub fn configuration_matrix(p: &OdinParams) -> ConfigMatrix {
    let s = FRAC_PI_4.sin();
    let r = p.thruster_r;
    let rz = p.thruster_rz;
    #[rustfmt::skip]
    let e = ConfigMatrix::from_row_slice(&[
        s,  -s,  -s,   s,   0.0,   0.0,   0.0,   0.0,
        s,   s,  -s,  -s,   0.0,   0.0,   0.0,   0.0,
        0.0, 0.0, 0.0, 0.0, -1.0,  -1.0,  -1.0,  -1.0,
        0.0, 0.0, 0.0, 0.0,  r * s, r * s, -r * s, -r * s,
        0.0, 0.0, 0.0, 0.0,  r * s, -r * s, -r * s, r * s,
        rz, -rz,  rz, -rz,  0.0,   0.0,   0.0,   0.0,
    ]);
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn full_layout_spans_six_dof_and_survives_one_fault_per_group() {
        let e = configuration_matrix(&OdinParams::paper());
        assert_eq!(e.rank(1e-9), 6);
        // Any one horizontal and one vertical thruster may fail: the rest still span 6 DOF.
        for h in HORIZONTAL {
            for v in VERTICAL {
                let mut reduced = e;
                reduced.column_mut(h).fill(0.0);
                reduced.column_mut(v).fill(0.0);
                assert_eq!(reduced.rank(1e-9), 6, "thrusters {} and {} failed", h + 1, v + 1);
            }
        }
        // Two horizontal thrusters out: surge/sway/yaw can no longer all be produced.
        let mut reduced = e;
        reduced.column_mut(0).fill(0.0);
        reduced.column_mut(1).fill(0.0);
        assert!(reduced.rank(1e-9) < 6);
    }
}
