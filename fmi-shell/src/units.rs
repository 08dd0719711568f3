//! The units every FMU of the workspace declares the vehicle's motion in, stated once: the unit
//! names of a pose, a body velocity and an acceleration in SNAME order (x, y, z, φ, θ, ψ and
//! u, v, w, p, q, r), and their `<UnitDefinitions>` entries, angles shown in degrees.

use crate::Unit;

/// A pose [x, y, z, φ, θ, ψ] (NED, ZYX Euler angles).
pub const POSE: [&str; 6] = ["m", "m", "m", "rad", "rad", "rad"];
/// A body velocity [u, v, w, p, q, r].
pub const VELOCITY: [&str; 6] = ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"];
/// An acceleration, e.g. the second derivative of a pose.
pub const ACCELERATION: [&str; 6] = ["m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2"];

pub const METRE: Unit = Unit::si("m", 0, 1, 0, 0);
pub const RADIAN: Unit = Unit::degrees("rad", 0, "deg");
pub const METRE_PER_SECOND: Unit = Unit::si("m/s", 0, 1, -1, 0);
pub const RADIAN_PER_SECOND: Unit = Unit::degrees("rad/s", -1, "deg/s");
pub const METRE_PER_SECOND2: Unit = Unit::si("m/s2", 0, 1, -2, 0);
pub const RADIAN_PER_SECOND2: Unit = Unit::degrees("rad/s2", -2, "deg/s2");
pub const NEWTON: Unit = Unit::si("N", 1, 1, -2, 0);

/// The definitions of [`POSE`]'s and [`VELOCITY`]'s units, in that order.
pub const POSE_AND_VELOCITY: [Unit; 4] = [METRE, RADIAN, METRE_PER_SECOND, RADIAN_PER_SECOND];
/// The definitions of [`ACCELERATION`]'s units.
pub const ACCELERATIONS: [Unit; 2] = [METRE_PER_SECOND2, RADIAN_PER_SECOND2];

/// `parts` one after the other, for a model's `<UnitDefinitions>` (which lists them in this
/// order). `N` must be their total length: a wrong one fails the build, where the constant is
/// evaluated.
pub const fn concat<const N: usize>(parts: &[&[Unit]]) -> [Unit; N] {
    let mut out = [Unit::si("", 0, 0, 0, 0); N];
    let (mut part, mut n) = (0, 0);
    while part < parts.len() {
        let mut i = 0;
        while i < parts[part].len() {
            assert!(n < N, "more units than the array holds");
            out[n] = parts[part][i];
            (n, i) = (n + 1, i + 1);
        }
        part += 1;
    }
    assert!(n == N, "fewer units than the array holds");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concat_keeps_the_order_and_every_unit() {
        const ALL: [Unit; 7] = concat(&[&POSE_AND_VELOCITY, &[NEWTON], &ACCELERATIONS]);
        let names: Vec<&str> = ALL.iter().map(|u| u.name).collect();
        assert_eq!(names, ["m", "rad", "m/s", "rad/s", "N", "m/s2", "rad/s2"]);
        assert_eq!(ALL[1].display.map(|d| d.name), Some("deg"));
    }

    #[test]
    fn the_six_dof_names_are_defined() {
        let defined: Vec<&str> =
            POSE_AND_VELOCITY.iter().chain(&ACCELERATIONS).map(|u| u.name).collect();
        for name in POSE.iter().chain(&VELOCITY).chain(&ACCELERATION) {
            assert!(defined.contains(name), "{name} has no definition");
        }
    }
}
