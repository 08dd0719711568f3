//! The thruster model between a command and the force on the hull: saturation, the motor's
//! dynamics (an optional first-order lag on the force, Yoerger's rotor or Bessa's motor and
//! propeller), and health as an efficiency.
//!
//! Order: the motor follows the saturated command; health multiplies what the motor delivers. A
//! thruster failing (health → 0) therefore stops pushing at once, whatever it is commanded and
//! whatever its dynamics (scenario.md: "a failed thruster produces no force").

use crate::error::PlantError;
use vehicle::Thrust;

/// Yoerger, Cooke and Slotine (1990), "The influence of thruster dynamics on underwater vehicle
/// behavior and their incorporation into control system design", IEEE J. Oceanic Eng. 15(3)
/// (also UUV Simulator's `Yoerger` dynamics): the propeller speed Ω (rad/s) obeys
/// Ω̇ = β u − α Ω|Ω|, and the thrust is T = k Ω|Ω| with k = `k_forward` for Ω ≥ 0 and `k_reverse`
/// for Ω < 0, and T = 0 while |Ω| < `dead_zone` (a propeller too slow to push). The drive u is
/// chosen so that the steady state delivers the (saturated) command F outside the dead zone,
/// β u = α F / k(F), so Ω̇ = α (F / k(F) − Ω|Ω|). Small commands respond slowly, large ones fast
/// (the linearised time constant is 1 / (2 α |Ω|)), which a first-order lag cannot show.
/// In a scenario file, `[yoerger_thrusters]`: every key given but `dead_zone` (default 0).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Yoerger {
    /// α (1/rad): the rotor's quadratic drag over its inertia.
    pub alpha: f64,
    /// k forward and reverse (N s²/rad²).
    pub k_forward: f64,
    pub k_reverse: f64,
    /// |Ω| below which the thrust is 0 (rad/s).
    #[cfg_attr(feature = "serde", serde(default))]
    pub dead_zone: f64,
}

impl Yoerger {
    fn k(&self, omega_or_force: f64) -> f64 {
        if omega_or_force >= 0.0 {
            self.k_forward
        } else {
            self.k_reverse
        }
    }

    /// Thrust at rotor speed Ω.
    pub fn thrust(&self, omega: f64) -> f64 {
        if omega.abs() < self.dead_zone {
            0.0
        } else {
            self.k(omega) * omega * omega.abs()
        }
    }

    /// Ω̇ for the command F, given as its steady Ω|Ω| = F / k(F) (computed once per command: the
    /// rotor is the plant's hot path with this model on).
    fn rate(&self, omega: f64, steady: f64) -> f64 {
        self.alpha * (steady - omega * omega.abs())
    }

    /// The command F as its steady Ω|Ω| = F / k(F) and that speed's |Ω|: computed once per
    /// command by the caller.
    fn steady_for(&self, f: f64) -> (f64, f64) {
        let steady = f / self.k(f);
        (steady, steady.abs().sqrt())
    }

    /// Ω after h with the command's (Ω|Ω|, |Ω|) of [`Self::steady_for`] held: RK4 on steps short
    /// against the fastest time constant at this command (1 / (2 α |Ω|) at the larger of the two
    /// speeds), at most 1/10 of it; a rotor too stiff for that in [`MAX_RK4_STEPS`] by
    /// [`HeldRotor::settle`] (with q = α and the drive r = α F / k).
    fn advance_to(&self, omega: f64, (steady, steady_speed): (f64, f64), h: f64) -> f64 {
        let fastest = 2.0 * self.alpha * omega.abs().max(steady_speed);
        rk4_held(omega, h, fastest, |w| self.rate(w, steady))
            .unwrap_or_else(|| self.held((steady, steady_speed)).settle(omega, h))
    }

    /// The checks [`crate::PlantConfig::validate`] makes, naming each parameter.
    pub fn validate(&self) -> Result<(), PlantError> {
        Self::ALPHA.check("thruster alpha", self.alpha)?;
        THRUST_COEFFICIENT.check("thruster k_forward", self.k_forward)?;
        THRUST_COEFFICIENT.check("thruster k_reverse", self.k_reverse)?;
        Self::DEAD_ZONE.check("thruster dead_zone", self.dead_zone)
    }

    /// α: the rotor's rate gain.
    pub const ALPHA: Bound = Bound::above(0.0, "> 0");
    /// |Ω| below which there is no thrust.
    pub const DEAD_ZONE: Bound = Bound::at_least(0.0, ">= 0");

    /// The rotor in [`HeldRotor`]'s form for the command's (Ω|Ω|, |Ω|) of [`Self::steady_for`].
    fn held(&self, (steady, speed): (f64, f64)) -> HeldRotor {
        HeldRotor { p: 0.0, q: self.alpha, r: self.alpha * steady, target: steady.signum() * speed }
    }
}

/// The most RK4 steps a rotor takes in one half sub-step (ten per fastest time constant): a
/// rotor that would need more is stiff and goes to [`HeldRotor::settle`], whose cost does not
/// grow with the stiffness. 50 steps × 43 ns × 8 rotors × 2 halves × 400 sub-steps is 28 ms of
/// CPU per simulated second at the worst (release build, measured per RK4 step); every rotor
/// the closed-form tests use takes 1 to 3.
pub const MAX_RK4_STEPS: usize = 50;

/// A rotor speed after h under a held drive: classical RK4 of Ω̇ = `rate`(Ω) on equal steps at
/// most a tenth of 1 / `fastest` (the fastest linearised rate over the interval), at least one.
/// None where that takes more than [`MAX_RK4_STEPS`]: explicit RK4 is then the wrong tool
/// (it is unstable for steps beyond 2.8 / rate, and ten per time constant would cost without
/// bound). Yoerger's and Bessa's rotors both integrate so.
// `!(n <= MAX)` on purpose: a NaN rate is not a count either.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn rk4_held(omega: f64, h: f64, fastest: f64, rate: impl Fn(f64) -> f64) -> Option<f64> {
    let n = (h * fastest * 10.0).ceil();
    if !(n <= MAX_RK4_STEPS as f64) {
        return None;
    }
    let n = (n as usize).max(1);
    let dt = h / n as f64;
    let mut w = omega;
    for _ in 0..n {
        let k1 = rate(w);
        let k2 = rate(w + 0.5 * dt * k1);
        let k3 = rate(w + 0.5 * dt * k2);
        let k4 = rate(w + dt * k3);
        w += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    Some(w)
}

/// RK4's step in a stiff rotor's reversal, in local time constants: the non-stiff path's tenth
/// (its error, about 1e-7 of the speed, is what the closed-form tests measure on both).
const REVERSAL_STEP: f64 = 0.1;

/// Both rotors in one form, Ω̇ = r − p Ω − q Ω|Ω| with p, q ≥ 0 (not both 0) and the drive r
/// held: Bessa's p = K_v1 / J, q = K_v2 / J, r = drive / J; Yoerger's p = 0, q = α, r = α F / k.
/// The right-hand side falls strictly with Ω, so its one root, `target` (the steady speed
/// Ω_F), is approached monotonically and never crossed.
#[derive(Clone, Copy, Debug)]
struct HeldRotor {
    p: f64,
    q: f64,
    r: f64,
    target: f64,
}

impl HeldRotor {
    fn rate(&self, w: f64) -> f64 {
        self.r - self.p * w - self.q * w * w.abs()
    }

    /// The linearised rate p + 2 q |Ω| at the larger of |Ω| and |Ω_F| (1/s).
    fn fastest(&self, w: f64) -> f64 {
        self.p + 2.0 * self.q * w.abs().max(self.target.abs())
    }

    /// Ω after h, in a time that does not grow with the stiffness, for a rotor of any stiffness.
    ///
    /// On the side of Ω_F (Ω Ω_F ≥ 0, or Ω_F = 0) Ω|Ω| = σ Ω² with σ the sign of that side, and
    /// the deviation e = Ω − Ω_F obeys, exactly (r = p Ω_F + σ q Ω_F²):
    ///
    ///   ė = −λ e − β e²,   λ = p + 2 q |Ω_F|,   β = σ q,
    ///
    /// Bernoulli's equation, whose solution is e(t) = e₀ e^{−λt} / (1 + β e₀ (1 − e^{−λt}) / λ):
    /// no step size, nothing to be stable or unstable, exact up to rounding however small the
    /// time constant (e^{−λt} underflows to 0 and the rotor sits at Ω_F), and for λ = 0 (Yoerger's
    /// rotor commanded 0) the algebraic decay e₀ / (1 + β e₀ t). From rest it is Yoerger's
    /// √s tanh(α √s t). The denominator stays ≥ 1/2: β e₀ < 0 only when Ω lies between 0 and
    /// Ω_F, where |e₀| ≤ |Ω_F| and q |Ω_F| (1 − e^{−λt}) / λ ≤ 1/2.
    ///
    /// Turning against Ω_F's sign (a reversal) the drag and the drive both slow the rotor, and
    /// it reaches 0 after a time that RK4 on steps of [`REVERSAL_STEP`] times the local time
    /// constant 1 / (p + 2 q max(|Ω|, |Ω_F|)) resolves. Each such step lowers ln |Ω̇| by about
    /// [`REVERSAL_STEP`] while |Ω| > |Ω_F|, and the last stretch (|Ω| ≤ |Ω_F|, where |Ω̇| ≥ |r|)
    /// takes at most 2 / [`REVERSAL_STEP`]; so the count is bounded by
    /// (ln(|Ω̇(Ω₀)| / |r|) + 2) / [`REVERSAL_STEP`], a few tens for any real reversal (14 000 for
    /// the most extreme finite numbers) and paid once per reversal, not per sub-step. Past 0 the
    /// rest of h is the exact solution above.
    fn settle(&self, omega: f64, h: f64) -> f64 {
        let mut w = omega;
        let mut left = h;
        while left > 0.0 && w * self.target < 0.0 {
            // min: a NaN rate takes the whole rest at once (the plant then refuses the step).
            let dt = left.min(REVERSAL_STEP / self.fastest(w));
            let k1 = self.rate(w);
            let k2 = self.rate(w + 0.5 * dt * k1);
            let k3 = self.rate(w + 0.5 * dt * k2);
            let k4 = self.rate(w + dt * k3);
            w += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            left -= dt;
        }
        if left > 0.0 {
            w = self.target
                + self.deviation_after(
                    w - self.target,
                    if self.target != 0.0 { self.target } else { w },
                    left,
                );
        }
        w
    }

    /// Bernoulli's e(t) of [`Self::settle`] from e₀ on the side of the sign of `side`.
    fn deviation_after(&self, e0: f64, side: f64, t: f64) -> f64 {
        let lambda = self.p + 2.0 * self.q * self.target.abs();
        let beta = side.signum() * self.q;
        let x = lambda * t;
        // (1 − e^{−λt}) / λ = t φ(λt), φ(x) = (1 − e^{−x}) / x → 1 as x → 0, by expm1 so that a
        // slow rotor loses no digits.
        let phi = if x > 0.0 { -(-x).exp_m1() / x } else { 1.0 };
        e0 * (-x).exp() / (1.0 + beta * e0 * t * phi)
    }
}

/// A rotor's parameters and the saturation together: at the command ±`f_max` its steady speed,
/// drive and fastest rate (and their product with 4 |Ω_F|, the largest term the integration of a
/// reversal forms) must be finite, else no step with them can be integrated (e.g. k_forward
/// 5e-324, or K_v2 / J beyond 1e308 / Ω_F²). The error names the parameters.
fn full_thrust_is_finite(
    what: &'static str, f_max: f64, held: impl Fn(f64) -> HeldRotor,
) -> Result<(), PlantError> {
    for f in [f_max, -f_max] {
        let rotor = held(f);
        let scale = 4.0 * rotor.fastest(rotor.target) * rotor.target.abs();
        if !(rotor.target.is_finite() && rotor.r.is_finite() && scale.is_finite()) {
            return Err(PlantError::OutOfRange {
                what,
                value: f,
                expected: "a rotor whose steady speed, drive and rate at this command (the saturation +-f_max) are finite",
            });
        }
    }
    Ok(())
}

/// A parameter's check: finite, and `ok`, else an error naming it.
/// Where a rotor parameter must lie, stated once: [`Yoerger::validate`] and [`Bessa::validate`]
/// check it, and the plant FMU's variable table takes its min or max and its check on set from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    pub kind: BoundKind,
    pub at: f64,
    /// The bound in words, for the messages: "> 0".
    pub words: &'static str,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundKind {
    Above,
    AtLeast,
    AtMost,
}

impl Bound {
    pub const fn above(at: f64, words: &'static str) -> Self {
        Self { kind: BoundKind::Above, at, words }
    }
    pub const fn at_least(at: f64, words: &'static str) -> Self {
        Self { kind: BoundKind::AtLeast, at, words }
    }
    pub const fn at_most(at: f64, words: &'static str) -> Self {
        Self { kind: BoundKind::AtMost, at, words }
    }
    pub fn holds(&self, x: f64) -> bool {
        match self.kind {
            BoundKind::Above => x > self.at,
            BoundKind::AtLeast => x >= self.at,
            BoundKind::AtMost => x <= self.at,
        }
    }
    fn check(&self, what: &'static str, x: f64) -> Result<(), PlantError> {
        check(what, x, self.holds(x), self.words)
    }
}

/// Thrust per Ω|Ω|, forward and in reverse (Yoerger's k, Bessa's k_r and k_l).
pub const THRUST_COEFFICIENT: Bound = Bound::above(0.0, "> 0");

fn check(what: &'static str, x: f64, ok: bool, expected: &'static str) -> Result<(), PlantError> {
    if !x.is_finite() {
        Err(PlantError::NotFinite(what))
    } else if ok {
        Ok(())
    } else {
        Err(PlantError::OutOfRange { what, value: x, expected })
    }
}

/// Bessa, Dutra and Kreuzer's thruster ("Model 2" of *Dynamic positioning of underwater robotic
/// vehicles with thruster dynamics compensation*; UUV Simulator's `ThrusterDynamicsBessa` with
/// its `ConversionFunctionBessa`): a DC motor drives the propeller, whose speed Ω (rad/s) obeys
///
///   J Ω̇ = (K_t / R_m) V − K_v1 Ω − K_v2 Ω|Ω|,
///
/// and the thrust has a dead zone that is part of the propeller map, not a jump:
///
///   T = k_r (Ω|Ω| − δ_r) for Ω|Ω| ≥ δ_r,   T = k_l (Ω|Ω| − δ_l) for Ω|Ω| ≤ δ_l,   0 between,
///
/// with δ_l ≤ 0 ≤ δ_r. The plant is commanded in force, so the drive V is the voltage that holds
/// the speed Ω_F whose thrust is the (saturated) command F; K_t / R_m then only scales V and
/// drops out: J Ω̇ = K_v1 (Ω_F − Ω) + K_v2 (Ω_F|Ω_F| − Ω|Ω|). Every force is reachable; the dead
/// zone delays the thrust (a rotor from rest pushes nothing until Ω² passes δ_r) instead of
/// swallowing small commands. The linearised time constant is J / (K_v1 + 2 K_v2 |Ω|).
/// In a scenario file, `[bessa_thrusters]`: every key given but the dead zone's (default 0: none).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Bessa {
    /// J_msp (kg m²): the motor, shaft and propeller's inertia.
    pub inertia: f64,
    /// K_v1 (N m s/rad): linear (viscous) friction of the motor.
    pub k_v1: f64,
    /// K_v2 (N m s²/rad²): quadratic drag of the propeller.
    pub k_v2: f64,
    /// k_r and k_l (N s²/rad²): thrust per Ω|Ω| forward and in reverse.
    pub k_forward: f64,
    pub k_reverse: f64,
    /// δ_r ≥ 0 and δ_l ≤ 0 (rad²/s²): the dead zone's edges in Ω|Ω|.
    #[cfg_attr(feature = "serde", serde(default))]
    pub delta_forward: f64,
    #[cfg_attr(feature = "serde", serde(default))]
    pub delta_reverse: f64,
}

impl Bessa {
    /// Thrust at rotor speed Ω.
    pub fn thrust(&self, omega: f64) -> f64 {
        let s = omega * omega.abs();
        if s >= self.delta_forward {
            self.k_forward * (s - self.delta_forward)
        } else if s <= self.delta_reverse {
            self.k_reverse * (s - self.delta_reverse)
        } else {
            0.0
        }
    }

    /// The steady speed whose thrust is F: the inverse of [`Self::thrust`] (0 for F = 0).
    pub fn speed_for(&self, f: f64) -> f64 {
        if f > 0.0 {
            // Ω² = δ_r + F / k_r.
            (self.delta_forward + f / self.k_forward).sqrt()
        } else if f < 0.0 {
            // Ω|Ω| = δ_l + F / k_l < 0.
            -(-self.delta_reverse - f / self.k_reverse).sqrt()
        } else {
            0.0
        }
    }

    /// The friction and drag torque K_v1 Ω + K_v2 Ω|Ω| (N m).
    fn drag(&self, omega: f64) -> f64 {
        self.k_v1 * omega + self.k_v2 * omega * omega.abs()
    }

    /// Ω̇ with the drive torque (K_t / R_m) V = `drive`.
    fn rate(&self, omega: f64, drive: f64) -> f64 {
        (drive - self.drag(omega)) / self.inertia
    }

    /// The command F as the steady speed Ω_F that delivers it and the drive torque that holds
    /// it there, (Ω_F, K_v1 Ω_F + K_v2 Ω_F|Ω_F|): computed once per command by the caller.
    fn drive_for(&self, f: f64) -> (f64, f64) {
        let target = self.speed_for(f);
        (target, self.drag(target))
    }

    /// Ω after h with the command's (Ω_F, drive) of [`Self::drive_for`] held: RK4 on steps at most
    /// 1/10 of the fastest linearised time constant J / (K_v1 + 2 K_v2 |Ω|) at the larger of the
    /// two speeds.
    fn advance_to(&self, omega: f64, (target, drive): (f64, f64), h: f64) -> f64 {
        let fastest = (self.k_v1 + 2.0 * self.k_v2 * omega.abs().max(target.abs())) / self.inertia;
        rk4_held(omega, h, fastest, |w| self.rate(w, drive))
            .unwrap_or_else(|| self.held(target, drive).settle(omega, h))
    }

    /// The rotor in [`HeldRotor`]'s form for the command's (Ω_F, drive).
    fn held(&self, target: f64, drive: f64) -> HeldRotor {
        HeldRotor {
            p: self.k_v1 / self.inertia,
            q: self.k_v2 / self.inertia,
            r: drive / self.inertia,
            target,
        }
    }

    /// J_msp.
    pub const INERTIA: Bound = Bound::above(0.0, "> 0");
    /// K_v1 and K_v2, each (and [`Self::drags`] for the two).
    pub const FRICTION: Bound = Bound::at_least(0.0, ">= 0");
    /// δ_r and δ_l: the dead zone holds Ω|Ω| = 0.
    pub const DELTA_FORWARD: Bound = Bound::at_least(0.0, ">= 0");
    pub const DELTA_REVERSE: Bound = Bound::at_most(0.0, "<= 0");

    /// Whether the rotor has some drag: without any it never settles, its speed winding up
    /// without bound.
    pub fn drags(k_v1: f64, k_v2: f64) -> bool {
        k_v1 + k_v2 > 0.0
    }

    /// The checks [`crate::PlantConfig::validate`] makes, naming each parameter.
    pub fn validate(&self) -> Result<(), PlantError> {
        Self::INERTIA.check("thruster inertia (Bessa's J_msp)", self.inertia)?;
        Self::FRICTION.check("thruster k_v1 (Bessa's K_v1)", self.k_v1)?;
        Self::FRICTION.check("thruster k_v2 (Bessa's K_v2)", self.k_v2)?;
        check(
            "thruster k_v1 + k_v2 (Bessa's K_v1 + K_v2)",
            self.k_v1 + self.k_v2,
            Self::drags(self.k_v1, self.k_v2),
            "> 0 (some drag)",
        )?;
        THRUST_COEFFICIENT.check("thruster k_forward (Bessa's k_r)", self.k_forward)?;
        THRUST_COEFFICIENT.check("thruster k_reverse (Bessa's k_l)", self.k_reverse)?;
        Self::DELTA_FORWARD
            .check("thruster delta_forward (Bessa's delta_r)", self.delta_forward)?;
        Self::DELTA_REVERSE.check("thruster delta_reverse (Bessa's delta_l)", self.delta_reverse)
    }
}

/// How a thruster's motor follows its command.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum ThrusterDynamics {
    /// The force follows through a first-order lag of `time_constant` (0: at once), the default.
    #[default]
    Lag,
    /// Yoerger's rotor.
    Yoerger(Yoerger),
    /// Bessa's motor and propeller.
    Bessa(Bessa),
}

impl ThrusterDynamics {
    /// The model's parameters (each by name), and with the saturation `f_max` whether the rotor
    /// can be integrated at full thrust ([`full_thrust_is_finite`]).
    pub fn validate(&self, f_max: f64) -> Result<(), PlantError> {
        match self {
            ThrusterDynamics::Lag => Ok(()),
            ThrusterDynamics::Yoerger(y) => {
                y.validate()?;
                full_thrust_is_finite(
                    "thruster alpha, k_forward, k_reverse (Yoerger's rotor at the command)",
                    f_max,
                    |f| y.held(y.steady_for(f)),
                )
            }
            ThrusterDynamics::Bessa(b) => {
                b.validate()?;
                full_thrust_is_finite("thruster inertia, k_v1, k_v2, k_forward, k_reverse, delta_forward, delta_reverse (Bessa's rotor at the command)", f_max, |f| {
                    let (target, drive) = b.drive_for(f);
                    b.held(target, drive)
                })
            }
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct ThrusterBank {
    f_max: f64,
    time_constant: f64,
    dynamics: ThrusterDynamics,
    command: Thrust,
    health: Thrust,
    /// The motor's state: with the lag, its output force (N, before health); with Yoerger's
    /// rotor or Bessa's model, the propeller speeds Ω (rad/s).
    motor: Thrust,
}

impl ThrusterBank {
    /// `f_max > 0` and `time_constant >= 0` are checked by [`crate::PlantConfig::validate`].
    pub fn new(f_max: f64, time_constant: f64) -> Self {
        Self::with_dynamics(f_max, time_constant, ThrusterDynamics::Lag)
    }

    pub fn with_dynamics(f_max: f64, time_constant: f64, dynamics: ThrusterDynamics) -> Self {
        Self {
            f_max,
            time_constant,
            dynamics,
            command: Thrust::zeros(),
            health: Thrust::repeat(1.0),
            motor: Thrust::zeros(),
        }
    }

    /// Stores the command; non-finite entries are taken as 0 (no force is the safe reading).
    pub fn set_command(&mut self, f: &Thrust) {
        self.command = f.map(|x| if x.is_finite() { x } else { 0.0 });
        if self.time_constant == 0.0 && self.dynamics == ThrusterDynamics::Lag {
            self.motor = self.saturated();
        }
    }

    /// Stores the health, clamped to [0, 1]; NaN reads as failed.
    pub fn set_health(&mut self, h: &Thrust) {
        self.health = h.map(|x| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) });
    }

    pub fn command(&self) -> &Thrust {
        &self.command
    }

    pub fn health(&self) -> &Thrust {
        &self.health
    }

    /// The lag's state (N, before health), for snapshots.
    pub fn motor(&self) -> &Thrust {
        &self.motor
    }

    /// Restores what [`Self::command`], [`Self::health`] and [`Self::motor`] returned.
    pub fn restore(&mut self, command: Thrust, health: Thrust, motor: Thrust) {
        self.command = command;
        self.health = health;
        self.motor = motor;
    }

    fn saturated(&self) -> Thrust {
        self.command.map(|x| x.clamp(-self.f_max, self.f_max))
    }

    /// A rotor model's step: each rotor speed advanced by two halves of h with its command held
    /// (`held` turns the command into what `step` needs, once per thruster), and Simpson's mean
    /// of the thrust at the start, the middle and the end, times health.
    fn rotor_mean<P: Copy>(
        &mut self, target: &Thrust, h: f64, held: impl Fn(f64) -> P,
        step: impl Fn(f64, P, f64) -> f64, thrust: impl Fn(f64) -> f64,
    ) -> Thrust {
        let mut mean = Thrust::zeros();
        for i in 0..self.motor.len() {
            let (w0, p) = (self.motor[i], held(target[i]));
            let half = step(w0, p, 0.5 * h);
            let end = step(half, p, 0.5 * h);
            mean[i] = (thrust(w0) + 4.0 * thrust(half) + thrust(end)) / 6.0;
            self.motor[i] = end;
        }
        mean.component_mul(&self.health)
    }

    /// What reaches the hull now.
    pub fn delivered(&self) -> Thrust {
        match self.dynamics {
            ThrusterDynamics::Lag => self.motor.component_mul(&self.health),
            ThrusterDynamics::Yoerger(y) => {
                self.motor.map(|w| y.thrust(w)).component_mul(&self.health)
            }
            ThrusterDynamics::Bessa(b) => {
                self.motor.map(|w| b.thrust(w)).component_mul(&self.health)
            }
        }
    }

    /// Advances the motor by `h` with the command held, and returns the force to apply over that
    /// interval: for the lag the exact mean of the exponential response, so that a coarse
    /// sub-step does not bias the impulse; for the rotor Simpson's mean of the thrust at the
    /// start, the middle and the end.
    pub fn advance(&mut self, h: f64) -> Thrust {
        let target = self.saturated();
        match self.dynamics {
            ThrusterDynamics::Yoerger(y) => {
                return self.rotor_mean(
                    &target,
                    h,
                    |f| y.steady_for(f),
                    |w, held, dt| y.advance_to(w, held, dt),
                    |w| y.thrust(w),
                )
            }
            ThrusterDynamics::Bessa(b) => {
                return self.rotor_mean(
                    &target,
                    h,
                    |f| b.drive_for(f),
                    |w, drive, dt| b.advance_to(w, drive, dt),
                    |w| b.thrust(w),
                )
            }
            ThrusterDynamics::Lag => {}
        }
        if self.time_constant == 0.0 {
            self.motor = target;
            return self.delivered();
        }
        let decay = (-h / self.time_constant).exp();
        // Mean over [0, h] of target + (motor − target) e^{−t/T}.
        let mean_factor = if h > 0.0 { self.time_constant / h * (1.0 - decay) } else { 1.0 };
        let mean = target + (self.motor - target) * mean_factor;
        self.motor = target + (self.motor - target) * decay;
        mean.component_mul(&self.health)
    }
}

#[cfg(test)]
mod tests;
