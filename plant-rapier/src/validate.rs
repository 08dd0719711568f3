//! The checks that turn a bad configuration into an error: numbers and ranges, the seabed and the
//! obstacles, and that the hull starts clear of both (a contact query on the shapes `terrain`
//! builds). Apart from `config`, so that the types know nothing of the shapes they describe.

use crate::config::{Obstacle, ObstacleShape, PlantConfig, SeabedHeights};
use crate::error::PlantError;
use crate::limits::MAX_POSITION;
use vehicle::Vec3;

fn finite(what: &'static str, x: f64) -> Result<f64, PlantError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(PlantError::NotFinite(what))
    }
}

fn positive(what: &'static str, x: f64) -> Result<(), PlantError> {
    if finite(what, x)? > 0.0 {
        Ok(())
    } else {
        Err(PlantError::OutOfRange { what, value: x, expected: "> 0" })
    }
}

/// `x` finite and >= 0, else an error naming `what` (NaN is `NotFinite`, a negative `OutOfRange`).
fn non_negative(what: &'static str, x: f64) -> Result<(), PlantError> {
    if finite(what, x)? >= 0.0 {
        Ok(())
    } else {
        Err(PlantError::OutOfRange { what, value: x, expected: ">= 0" })
    }
}

impl PlantConfig {
    /// Every check `RapierPlant::new` makes; also usable on its own (the FMU calls it when it
    /// leaves initialization mode).
    pub fn validate(&self) -> Result<(), PlantError> {
        let p = &self.params;
        positive("params.radius", p.radius)?;
        positive("params.mass", p.mass)?;
        positive("params.rho_vehicle", p.rho_vehicle)?;
        positive("params.rho_water", p.rho_water)?;
        positive("params.gravity", p.gravity)?;
        for (what, x) in [
            ("params.z_g", p.z_g),
            ("params.d_t1", p.d_t1),
            ("params.d_r1", p.d_r1),
            ("params.d_r2", p.d_r2),
            ("params.thruster_r", p.thruster_r),
            ("params.thruster_rz", p.thruster_rz),
        ] {
            finite(what, x)?;
        }
        // Non-dissipative damping would let the plant run away; the paper's are negative.
        for (what, x) in [("params.d_t1", p.d_t1), ("params.d_r1", p.d_r1), ("params.d_r2", p.d_r2)]
        {
            if x > 0.0 {
                return Err(PlantError::OutOfRange {
                    what,
                    value: x,
                    expected: "<= 0 (dissipative)",
                });
            }
        }
        if self.eta0.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("eta0"));
        }
        if self.nu0.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("nu0"));
        }
        if self.current_ned.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("current_ned"));
        }
        crate::ocean::check_current_speed(
            "|current_ned| (the current's speed)",
            self.current_ned.norm(),
        )?;
        // ZYX Euler angles are singular at θ = ±90°: ν(0) cannot be given there.
        if self.eta0[4].cos().abs() < 1e-6 {
            return Err(PlantError::OutOfRange {
                what: "eta0[5] (pitch)",
                value: self.eta0[4],
                expected: "away from ±π/2",
            });
        }
        positive("f_max", self.f_max)?;
        non_negative("time_constant", self.time_constant)?;
        positive("max_substep", self.max_substep)?;
        if let Some(c) = &self.current_process {
            c.validate()?;
        }
        if let Some(s) = &self.sensors {
            s.validate()?;
        }
        if let Some(w) = &self.waves {
            w.validate()?;
        }
        if let Some(b) = &self.seabed {
            finite("seabed depth", b.depth)?;
            non_negative("seabed friction", b.friction)?;
            if !(0.0..=1.0).contains(&finite("seabed restitution", b.restitution)?) {
                return Err(PlantError::OutOfRange {
                    what: "seabed restitution",
                    value: b.restitution,
                    expected: "in [0, 1]",
                });
            }
            // The hull must start above the seabed, not in it.
            if self.eta0[2] + p.radius > b.depth {
                return Err(PlantError::OutOfRange {
                    what: "eta0[3] (the start depth) + radius",
                    value: self.eta0[2] + p.radius,
                    expected: "<= seabed depth (the hull starts above the seabed)",
                });
            }
        }
        if let Some(h) = self.seabed.as_ref().and_then(|b| b.heights.as_ref().map(|h| (b.depth, h)))
        {
            self.validate_heights(h.0, h.1)?;
        }
        for (k, o) in self.obstacles.iter().enumerate() {
            self.validate_obstacle(k, o)?;
        }
        self.thruster_dynamics.validate(self.f_max)?;
        // The added mass folded in at the origin moves the centre of mass up; the inertia about
        // it must stay positive (it does for any sane vehicle, not for any numbers).
        let m_total = p.mass + p.added_mass();
        let shift = (p.mass * p.z_g).powi(2) / m_total;
        if p.inertia() - shift <= 0.0 {
            return Err(PlantError::OutOfRange {
                what: "params (inertia about the centre of mass)",
                value: p.inertia() - shift,
                expected: "> 0",
            });
        }
        Ok(())
    }
}

fn invalid(what: String, value: f64, expected: &'static str) -> PlantError {
    PlantError::Invalid { what, value, expected }
}

/// `x` finite and > 0, else an error naming `what`.
fn positive_at(what: impl Fn() -> String, x: f64) -> Result<(), PlantError> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(invalid(what(), x, "finite and > 0"))
    }
}

/// What an obstacle's size (half extent, radius, half height, a hull point's coordinate) must be.
const OBSTACLE_SIZE_RANGE: &str =
    "in (0, 1e7] m: an obstacle fits the plant's bounds (plant_rapier::plant::MAX_POSITION)";

/// An obstacle's size: finite, > 0 and at most the plant's position bound, else an error naming `what`.
fn size_at(what: impl Fn() -> String, x: f64) -> Result<(), PlantError> {
    positive_at(&what, x)?;
    if x > MAX_POSITION {
        return Err(invalid(what(), x, OBSTACLE_SIZE_RANGE));
    }
    Ok(())
}

/// The friction and restitution of a contact material.
fn material(key: &str, friction: f64, restitution: f64) -> Result<(), PlantError> {
    if !(friction.is_finite() && friction >= 0.0) {
        return Err(invalid(format!("{key}.friction"), friction, "finite and >= 0"));
    }
    if !(0.0..=1.0).contains(&restitution) {
        return Err(invalid(format!("{key}.restitution"), restitution, "in [0, 1]"));
    }
    Ok(())
}

impl PlantConfig {
    /// ODIN's hull (a ball of its radius) at the start position, as parry sees it.
    fn start_hull(&self) -> (rapier3d_f64::parry::shape::Ball, rapier3d_f64::math::Pose) {
        let at = rapier3d_f64::math::Vector::new(self.eta0[0], self.eta0[1], self.eta0[2]);
        (
            crate::terrain::hull_ball(self.params.radius),
            rapier3d_f64::math::Pose::from_translation(at),
        )
    }

    fn validate_heights(&self, depth: f64, h: &SeabedHeights) -> Result<(), PlantError> {
        let key = "seabed.heights";
        for (name, n) in [("rows", h.rows), ("cols", h.cols)] {
            if n < 2 {
                return Err(invalid(format!("{key}.{name}"), n as f64, ">= 2"));
            }
        }
        crate::terrain::check_height_samples(key, h.rows, h.cols)?;
        if h.heights.len() != h.rows * h.cols {
            return Err(invalid(
                format!("{key}.heights (its length)"),
                h.heights.len() as f64,
                "rows × cols values",
            ));
        }
        for (k, &z) in h.heights.iter().enumerate() {
            // The half-space at `depth` stays under the relief: an offset below it would be hidden.
            if !(z.is_finite() && z <= 0.0) {
                return Err(invalid(
                    format!("{key}.heights[{k}] (row {}, column {})", k / h.cols, k % h.cols),
                    z,
                    "finite and <= 0 (at or above the seabed depth)",
                ));
            }
        }
        positive_at(|| format!("{key}.size_x"), h.size_x)?;
        positive_at(|| format!("{key}.size_y"), h.size_y)?;
        for (k, c) in h.center_xy.iter().enumerate() {
            if !c.is_finite() {
                return Err(invalid(format!("{key}.center_xy[{k}]"), *c, "finite"));
            }
        }
        // The hull must start above the relief: its centre above the surface and the ball clear.
        let (x0, y0, z0) = (self.eta0[0], self.eta0[1], self.eta0[2]);
        if let Some(z_s) = h.surface_z(depth, x0, y0) {
            if z0 > z_s {
                return Err(invalid(
                    format!("{key} (the surface under the start, z = {z_s} m): eta0[3] (the start depth)"),
                    z0,
                    "above the height field (the hull starts above the seabed)",
                ));
            }
        }
        let (ball, at) = self.start_hull();
        let (field, pose) = crate::terrain::heightfield_shape(h, depth);
        if let Ok(Some(c)) = rapier3d_f64::parry::query::contact(&at, &ball, &pose, &*field, 0.0) {
            return Err(invalid(
                format!("{key} (the hull at the start pose reaches into it): the signed distance"),
                c.dist,
                "> 0 (the hull starts clear of the seabed)",
            ));
        }
        Ok(())
    }

    fn validate_obstacle(&self, k: usize, o: &Obstacle) -> Result<(), PlantError> {
        let key = format!("obstacles[{k}]");
        for (i, c) in o.center.iter().enumerate() {
            if !c.is_finite() {
                return Err(invalid(format!("{key}.center[{i}]"), *c, "finite"));
            }
            // Past the plant's position bound the contact query is computed with the hull's
            // position lost to rounding (1e300 - 1.5 = 1e300) and reports an overlap.
            if c.abs() > MAX_POSITION {
                return Err(invalid(
                    format!("{key}.center[{i}] (the obstacle's position)"),
                    *c,
                    "within ±1e7 m: the plant's bounds (plant_rapier::plant::MAX_POSITION)",
                ));
            }
        }
        material(&key, o.friction, o.restitution)?;
        match &o.shape {
            ObstacleShape::Cuboid { half_extents, yaw } => {
                for (i, &x) in half_extents.iter().enumerate() {
                    size_at(|| format!("{key}.half_extents[{i}]"), x)?;
                }
                if !yaw.is_finite() {
                    return Err(invalid(format!("{key}.yaw"), *yaw, "finite"));
                }
            }
            ObstacleShape::Cylinder { radius, half_height } => {
                size_at(|| format!("{key}.radius"), *radius)?;
                size_at(|| format!("{key}.half_height"), *half_height)?;
            }
            ObstacleShape::ConvexHull { points } => {
                if points.len() < 4 {
                    return Err(invalid(
                        format!("{key}.points (their number)"),
                        points.len() as f64,
                        ">= 4 points, not coplanar",
                    ));
                }
                crate::terrain::check_hull_points(&format!("{key}.points"), points.len())?;
                for (i, p) in points.iter().enumerate() {
                    if p.iter().any(|x| !x.is_finite()) {
                        return Err(invalid(
                            format!("{key}.points[{i}]"),
                            p.iter().copied().find(|x| !x.is_finite()).unwrap_or(f64::NAN),
                            "finite",
                        ));
                    }
                    // Coordinates past this overflow the flatness check's cross products (1e300²).
                    if let Some(x) = p.iter().copied().find(|x| x.abs() > MAX_POSITION) {
                        return Err(invalid(format!("{key}.points[{i}] (the hull's size: a coordinate relative to the centre)"), x, OBSTACLE_SIZE_RANGE));
                    }
                }
                let thickness = hull_thickness(points);
                if thickness.is_nan() || thickness <= 1e-9 * hull_extent(points) {
                    return Err(invalid(
                        format!("{key}.points (the largest distance from the plane of the others)"),
                        thickness,
                        "> 0: at least 4 points not in one plane",
                    ));
                }
            }
        }
        let Some((shape, pose)) = crate::terrain::obstacle_shape(o) else {
            return Err(invalid(
                format!("{key}.points"),
                0.0,
                "points whose convex hull has a volume",
            ));
        };
        let (ball, at) = self.start_hull();
        if let Ok(Some(c)) = rapier3d_f64::parry::query::contact(&at, &ball, &pose, &*shape, 0.0) {
            return Err(invalid(format!("{key} (it contains or overlaps the hull at the start pose): the signed distance"), c.dist, "> 0 (the hull starts clear of the obstacle)"));
        }
        Ok(())
    }
}

/// The largest distance between two of the points (m).
fn hull_extent(points: &[Vec3]) -> f64 {
    points.iter().flat_map(|a| points.iter().map(move |b| (a - b).norm())).fold(0.0, f64::max)
}

/// How far the points stand out of a plane: the farthest point from the plane through the two
/// farthest apart and the one farthest from their line (0 for coplanar points).
fn hull_thickness(points: &[Vec3]) -> f64 {
    let far = |from: &dyn Fn(&Vec3) -> f64| {
        points.iter().copied().max_by(|a, b| from(a).total_cmp(&from(b))).unwrap_or_default()
    };
    let a = points[0];
    let b = far(&|p| (p - a).norm());
    let a = far(&|p| (p - b).norm());
    let line = (b - a).normalize();
    let c = far(&|p| (p - a).cross(&line).norm());
    let n = (b - a).cross(&(c - a));
    if n.norm().is_nan() || n.norm() == 0.0 {
        return 0.0;
    }
    let n = n.normalize();
    points.iter().map(|p| (p - a).dot(&n).abs()).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use vehicle::{OdinParams, Vec6};

    /// `expected` is a literal: it must give the bound the check uses.
    #[test]
    fn the_obstacle_bounds_messages_give_the_plants_position_bound() {
        assert_eq!(MAX_POSITION, 1e7);
        assert!(OBSTACLE_SIZE_RANGE.contains("1e7"));
    }

    #[test]
    fn default_is_valid_and_bad_numbers_are_refused() {
        assert_eq!(PlantConfig::default().validate(), Ok(()));
        let bad = [
            PlantConfig { f_max: 0.0, ..Default::default() },
            PlantConfig { f_max: f64::NAN, ..Default::default() },
            PlantConfig { time_constant: -1.0, ..Default::default() },
            PlantConfig { max_substep: 0.0, ..Default::default() },
            PlantConfig { max_substep: f64::INFINITY, ..Default::default() },
            PlantConfig {
                eta0: Vec6::new(0.0, 0.0, 0.0, 0.0, f64::NAN, 0.0),
                ..Default::default()
            },
            PlantConfig {
                eta0: Vec6::new(0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0),
                ..Default::default()
            },
            PlantConfig { nu0: Vec6::repeat(f64::INFINITY), ..Default::default() },
            PlantConfig { current_ned: Vec3::new(f64::NAN, 0.0, 0.0), ..Default::default() },
            PlantConfig {
                params: OdinParams { mass: -1.0, ..OdinParams::paper() },
                ..Default::default()
            },
            PlantConfig {
                params: OdinParams { d_t1: 248.0, ..OdinParams::paper() },
                ..Default::default()
            },
            PlantConfig {
                params: OdinParams { z_g: 10.0, ..OdinParams::paper() },
                ..Default::default()
            },
        ];
        for (k, c) in bad.iter().enumerate() {
            assert!(c.validate().is_err(), "case {k} accepted");
        }
    }
}
