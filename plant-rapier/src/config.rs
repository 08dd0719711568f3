//! What a plant is built from, and the checks that turn a bad configuration into an error.

use crate::plant::MAX_POSITION;
use std::fmt;
use vehicle::{OdinParams, Vec3, Vec6};

/// Everything [`crate::RapierPlant::new`] needs.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantConfig {
    pub params: OdinParams,
    /// Initial pose η(0) = [x, y, z, φ, θ, ψ] (m, rad), NED, ZYX Euler angles.
    pub eta0: Vec6,
    /// Initial body velocity ν(0) = [u, v, w, p, q, r] of the body origin (m/s, rad/s).
    pub nu0: Vec6,
    /// Saturation of every thruster, |F| ≤ f_max (N).
    pub f_max: f64,
    /// First-order lag of the thrusters (s); 0 delivers the command at once.
    pub time_constant: f64,
    /// Constant ocean current in the earth frame (m/s).
    pub current_ned: Vec3,
    /// Largest rapier step (s): `step(dt)` cuts dt into equal sub-steps no longer than this.
    pub max_substep: f64,
    /// A varying current on top of `current_ned` (Gauss–Markov speed and direction, a depth
    /// profile: [`crate::ocean`]); None, the default, leaves the constant current alone.
    pub current_process: Option<crate::ocean::CurrentProcessConfig>,
    /// How the thrusters' motors follow their commands: the first-order lag of `time_constant`
    /// (the default) or Yoerger's rotor ([`crate::thrusters::Yoerger`]).
    pub thruster_dynamics: crate::thrusters::ThrusterDynamics,
    /// A seabed at this depth (flat, or a height field over part of it), with ODIN's hull as a
    /// ball collider of its radius: rapier's contact solver then gives the contact force. None,
    /// the default: open water.
    pub seabed: Option<Seabed>,
    /// Static obstacles (piers, walls, rocks) as rapier colliders; the hull is a ball collider
    /// whenever there is a seabed or an obstacle. Empty, the default: open water, no colliders.
    pub obstacles: Vec<Obstacle>,
    /// Noisy sensors ([`crate::sensors`]): the plant then also reports a measured η and ν.
    /// None, the default: the measured state is the true one.
    pub sensors: Option<crate::sensors::SensorsConfig>,
    /// Linear waves from a JONSWAP spectrum ([`crate::waves`]). None, the default: a flat sea.
    pub waves: Option<crate::waves::WaveConfig>,
}

/// A horizontal seabed (a rapier half-space), optionally with a height field over part of it,
/// and the contact's material.
#[derive(Clone, Debug, PartialEq)]
pub struct Seabed {
    /// Depth of the seabed (m, NED z, positive down).
    pub depth: f64,
    /// Coulomb friction coefficient (≥ 0).
    pub friction: f64,
    /// Restitution in [0, 1].
    pub restitution: f64,
    /// Relief over a rectangle (a rapier height field); outside it, and below it, the flat
    /// half-space at `depth` stays. None: flat everywhere.
    pub heights: Option<SeabedHeights>,
}

/// A seabed height field: `rows` × `cols` samples on a regular grid over a `size_x` × `size_y`
/// rectangle centred on `center_xy`; row i lies at x = cx − size_x/2 + i·size_x/(rows − 1),
/// column j at y = cy − size_y/2 + j·size_y/(cols − 1). Between the samples the surface is
/// rapier's triangulation: each cell split along its diagonal from (x_i, y_{j+1}) to
/// (x_{i+1}, y_j).
#[derive(Clone, Debug, PartialEq)]
pub struct SeabedHeights {
    /// Samples along x (≥ 2).
    pub rows: usize,
    /// Samples along y (≥ 2).
    pub cols: usize,
    /// NED z offsets from `depth` (m), row-major (`heights[i * cols + j]`): ≤ 0, since the
    /// half-space at `depth` stays under the relief (negative: shallower, a mound).
    pub heights: Vec<f64>,
    /// Extent along x (m).
    pub size_x: f64,
    /// Extent along y (m).
    pub size_y: f64,
    /// Centre of the rectangle, [x, y] (m, NED).
    pub center_xy: [f64; 2],
}

impl SeabedHeights {
    /// x of row i and y of column j (m, NED).
    pub fn grid_point(&self, i: usize, j: usize) -> (f64, f64) {
        let x = self.center_xy[0] - 0.5 * self.size_x + self.size_x * i as f64 / (self.rows - 1) as f64;
        let y = self.center_xy[1] - 0.5 * self.size_y + self.size_y * j as f64 / (self.cols - 1) as f64;
        (x, y)
    }
}

/// The shape of a static obstacle, in a frame whose origin is the obstacle's centre.
#[derive(Clone, Debug, PartialEq)]
pub enum ObstacleShape {
    /// A box of these half extents (m) along x, y, z, turned by `yaw` (rad) about the NED z axis.
    Cuboid { half_extents: Vec3, yaw: f64 },
    /// A cylinder with a vertical axis (NED z), e.g. a pier piling.
    Cylinder { radius: f64, half_height: f64 },
    /// The convex hull of these points (m, NED, relative to the centre): at least 4, not coplanar.
    ConvexHull { points: Vec<Vec3> },
}

/// A static obstacle: a rapier collider fixed in the earth frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    pub shape: ObstacleShape,
    /// Centre (m, NED).
    pub center: Vec3,
    /// Coulomb friction coefficient (≥ 0) against the hull.
    pub friction: f64,
    /// Restitution in [0, 1] against the hull.
    pub restitution: f64,
}

/// Default saturation (N). The paper gives none; the reference scenario asks a few newtons of
/// each thruster (Table 1: about 1.6 N mean horizontal-group norm), so 100 N never saturates it.
pub const DEFAULT_F_MAX: f64 = 100.0;

/// Default rapier step: a quarter of the 0.01 s communication step. The fast roll/pitch pole
/// (I/|d_r2| ≈ 0.02 s) is what sets it; docs/plant.md has the measured errors.
pub const DEFAULT_MAX_SUBSTEP: f64 = 0.0025;

impl Default for PlantConfig {
    /// The reference scenario (`docs/scenario.md`): η(0) = [1.5, 0, −1.2, 0, 0, 0], at rest.
    fn default() -> Self {
        Self {
            params: OdinParams::paper(),
            eta0: Vec6::new(1.5, 0.0, -1.2, 0.0, 0.0, 0.0),
            nu0: Vec6::zeros(),
            f_max: DEFAULT_F_MAX,
            time_constant: 0.0,
            current_ned: Vec3::zeros(),
            max_substep: DEFAULT_MAX_SUBSTEP,
            current_process: None,
            thruster_dynamics: crate::thrusters::ThrusterDynamics::Lag,
            seabed: None,
            obstacles: Vec::new(),
            sensors: None,
            waves: None,
        }
    }
}

/// Why a plant could not be built or an input was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum PlantError {
    /// A number that must be finite is not.
    NotFinite(&'static str),
    /// A number outside the range it must lie in.
    OutOfRange { what: &'static str, value: f64, expected: &'static str },
    /// The state left its physical bounds (or is not finite) in a step: the integration blew up.
    Diverged { what: &'static str, value: f64, bound: f64, time: f64 },
    /// A step could not be integrated at `time`: a force, a torque or a thruster state the plant
    /// computed is not finite, or rapier found the body's motion not finite. `what` says which,
    /// with the inputs that led there.
    StepFailed { what: String, time: f64 },
    /// A number that must be finite and in a range is not, for a key built at run time
    /// (`obstacles[2].half_extents`, `seabed.heights.heights[7]`): printed like `OutOfRange`.
    Invalid { what: String, value: f64, expected: &'static str },
}

/// A number for a message: `{}`'s shortest round-trip digits where they are few, `{:e}`'s (the
/// same digits, at most 17 significant) for magnitudes from 1e16 on and below 1e-5, where `{}`
/// writes every digit of the decimal expansion (301 of them for 1e300, 324 for 5e-324).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-5..1e16).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

impl fmt::Display for PlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantError::NotFinite(what) => write!(f, "{what} is not finite"),
            PlantError::OutOfRange { what, value, expected } => {
                write!(f, "{what} = {} is out of range: expected {expected}", Num(*value))
            }
            PlantError::Invalid { what, value, expected } => {
                write!(f, "{what} = {} is out of range: expected {expected}", Num(*value))
            }
            PlantError::Diverged { what, value, bound, time } => write!(
                f,
                "the state diverged at t = {}: {what} = {} is beyond its physical bound ±{} (the integration blew up; the step is refused and the plant is left as it was before it)",
                Num(*time),
                Num(*value),
                Num(*bound)
            ),
            PlantError::StepFailed { what, time } => {
                write!(f, "the step failed at t = {}: {what} (the step is refused and the plant is left as it was before it)", Num(*time))
            }
        }
    }
}

impl std::error::Error for PlantError {}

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

impl PlantConfig {
    /// Whether the plant has rapier colliders: a seabed or an obstacle (the hull is then a ball
    /// collider, and the contact force is part of the state).
    pub fn has_colliders(&self) -> bool {
        self.seabed.is_some() || !self.obstacles.is_empty()
    }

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
        for (what, x) in [("params.d_t1", p.d_t1), ("params.d_r1", p.d_r1), ("params.d_r2", p.d_r2)] {
            if x > 0.0 {
                return Err(PlantError::OutOfRange { what, value: x, expected: "<= 0 (dissipative)" });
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
        crate::ocean::check_current_speed("|current_ned| (the current's speed)", self.current_ned.norm())?;
        // ZYX Euler angles are singular at θ = ±90°: ν(0) cannot be given there.
        if self.eta0[4].cos().abs() < 1e-6 {
            return Err(PlantError::OutOfRange { what: "eta0[5] (pitch)", value: self.eta0[4], expected: "away from ±π/2" });
        }
        positive("f_max", self.f_max)?;
        if finite("time_constant", self.time_constant)? < 0.0 {
            return Err(PlantError::OutOfRange { what: "time_constant", value: self.time_constant, expected: ">= 0" });
        }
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
            if finite("seabed friction", b.friction)? < 0.0 {
                return Err(PlantError::OutOfRange { what: "seabed friction", value: b.friction, expected: ">= 0" });
            }
            if !(0.0..=1.0).contains(&finite("seabed restitution", b.restitution)?) {
                return Err(PlantError::OutOfRange { what: "seabed restitution", value: b.restitution, expected: "in [0, 1]" });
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
        if let Some(h) = self.seabed.as_ref().and_then(|b| b.heights.as_ref().map(|h| (b.depth, h))) {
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
            return Err(PlantError::OutOfRange { what: "params (inertia about the centre of mass)", value: p.inertia() - shift, expected: "> 0" });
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
const OBSTACLE_SIZE_RANGE: &str = "in (0, 1e7] m: an obstacle fits the plant's bounds (plant_rapier::plant::MAX_POSITION)";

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

impl SeabedHeights {
    /// NED z of the triangulated surface above (x, y) (m), for a seabed at `depth`; None outside
    /// the rectangle. Cell (i, j) spans rows i, i + 1 and columns j, j + 1; with
    /// u = (x − x_i)/Δx, v = (y − y_j)/Δy its triangle u + v ≤ 1 is the plane through the samples
    /// (i, j), (i + 1, j), (i, j + 1), and u + v ≥ 1 the one through (i + 1, j + 1), (i + 1, j),
    /// (i, j + 1) (rapier's split, see [`SeabedHeights`]).
    pub fn surface_z(&self, depth: f64, x: f64, y: f64) -> Option<f64> {
        let (dx, dy) = (self.size_x / (self.rows - 1) as f64, self.size_y / (self.cols - 1) as f64);
        let s = (x - (self.center_xy[0] - 0.5 * self.size_x)) / dx;
        let t = (y - (self.center_xy[1] - 0.5 * self.size_y)) / dy;
        let (n_i, n_j) = ((self.rows - 1) as f64, (self.cols - 1) as f64);
        if !(0.0..=n_i).contains(&s) || !(0.0..=n_j).contains(&t) {
            return None;
        }
        let (i, j) = ((s.floor() as usize).min(self.rows - 2), (t.floor() as usize).min(self.cols - 2));
        let (u, v) = (s - i as f64, t - j as f64);
        let h = |a: usize, b: usize| self.heights[(i + a) * self.cols + j + b];
        let offset =
            if u + v <= 1.0 { h(0, 0) + u * (h(1, 0) - h(0, 0)) + v * (h(0, 1) - h(0, 0)) } else { h(1, 1) + (1.0 - u) * (h(0, 1) - h(1, 1)) + (1.0 - v) * (h(1, 0) - h(1, 1)) };
        Some(depth + offset)
    }
}

impl PlantConfig {
    /// ODIN's hull (a ball of its radius) at the start position, as parry sees it.
    fn start_hull(&self) -> (rapier3d_f64::parry::shape::Ball, rapier3d_f64::math::Pose) {
        let at = rapier3d_f64::math::Vector::new(self.eta0[0], self.eta0[1], self.eta0[2]);
        (crate::terrain::hull_ball(self.params.radius), rapier3d_f64::math::Pose::from_translation(at))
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
            return Err(invalid(format!("{key}.heights (its length)"), h.heights.len() as f64, "rows × cols values"));
        }
        for (k, &z) in h.heights.iter().enumerate() {
            // The half-space at `depth` stays under the relief: an offset below it would be hidden.
            if !(z.is_finite() && z <= 0.0) {
                return Err(invalid(format!("{key}.heights[{k}] (row {}, column {})", k / h.cols, k % h.cols), z, "finite and <= 0 (at or above the seabed depth)"));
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
            return Err(invalid(format!("{key} (the hull at the start pose reaches into it): the signed distance"), c.dist, "> 0 (the hull starts clear of the seabed)"));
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
                return Err(invalid(format!("{key}.center[{i}] (the obstacle's position)"), *c, "within ±1e7 m: the plant's bounds (plant_rapier::plant::MAX_POSITION)"));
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
                    return Err(invalid(format!("{key}.points (their number)"), points.len() as f64, ">= 4 points, not coplanar"));
                }
                crate::terrain::check_hull_points(&format!("{key}.points"), points.len())?;
                for (i, p) in points.iter().enumerate() {
                    if p.iter().any(|x| !x.is_finite()) {
                        return Err(invalid(format!("{key}.points[{i}]"), p.iter().copied().find(|x| !x.is_finite()).unwrap_or(f64::NAN), "finite"));
                    }
                    // Coordinates past this overflow the flatness check's cross products (1e300²).
                    if let Some(x) = p.iter().copied().find(|x| x.abs() > MAX_POSITION) {
                        return Err(invalid(format!("{key}.points[{i}] (the hull's size: a coordinate relative to the centre)"), x, OBSTACLE_SIZE_RANGE));
                    }
                }
                let thickness = hull_thickness(points);
                if thickness.is_nan() || thickness <= 1e-9 * hull_extent(points) {
                    return Err(invalid(format!("{key}.points (the largest distance from the plane of the others)"), thickness, "> 0: at least 4 points not in one plane"));
                }
            }
        }
        let Some((shape, pose)) = crate::terrain::obstacle_shape(o) else {
            return Err(invalid(format!("{key}.points"), 0.0, "points whose convex hull has a volume"));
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
    let far = |from: &dyn Fn(&Vec3) -> f64| points.iter().copied().max_by(|a, b| from(a).total_cmp(&from(b))).unwrap_or_default();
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

    /// `expected` is a literal: it must give the bound the check uses.
    #[test]
    fn the_obstacle_bounds_messages_give_the_plants_position_bound() {
        assert_eq!(MAX_POSITION, 1e7);
        assert!(OBSTACLE_SIZE_RANGE.contains("1e7"));
    }

    /// Digits as `{}` writes them where they are few; `{:e}` (shortest round trip, read back
    /// exactly) for the huge and the tiny, where `{}` writes hundreds of digits.
    #[test]
    fn numbers_in_messages_have_at_most_17_significant_digits() {
        for (x, text) in
            [(0.01, "0.01"), (1.5, "1.5"), (-2.0, "-2"), (0.0, "0"), (1e300, "1e300"), (5e-324, "5e-324"), (-1.7976931348623157e308, "-1.7976931348623157e308"), (f64::NAN, "NaN")]
        {
            assert_eq!(Num(x).to_string(), text);
        }
        for x in [1e15, 1.2345678901234567e16, 3e-5, 9.999999e-6, 123456.789, 1.0 / 3.0, f64::MIN_POSITIVE, f64::MAX] {
            let t = Num(x).to_string();
            let digits = t.split(['e', 'E']).next().unwrap().chars().filter(|c| c.is_ascii_digit()).collect::<String>();
            assert!(digits.trim_start_matches('0').len() <= 17, "{x}: {t}");
            assert_eq!(t.parse::<f64>().unwrap(), x, "{t} reads back");
        }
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
            PlantConfig { eta0: Vec6::new(0.0, 0.0, 0.0, 0.0, f64::NAN, 0.0), ..Default::default() },
            PlantConfig { eta0: Vec6::new(0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0), ..Default::default() },
            PlantConfig { nu0: Vec6::repeat(f64::INFINITY), ..Default::default() },
            PlantConfig { current_ned: Vec3::new(f64::NAN, 0.0, 0.0), ..Default::default() },
            PlantConfig { params: OdinParams { mass: -1.0, ..OdinParams::paper() }, ..Default::default() },
            PlantConfig { params: OdinParams { d_t1: 248.0, ..OdinParams::paper() }, ..Default::default() },
            PlantConfig { params: OdinParams { z_g: 10.0, ..OdinParams::paper() }, ..Default::default() },
        ];
        for (k, c) in bad.iter().enumerate() {
            assert!(c.validate().is_err(), "case {k} accepted");
        }
    }
}
