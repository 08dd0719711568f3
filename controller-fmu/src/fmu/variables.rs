//! The controller FMU's variables: this table is the single source of truth for value
//! references, causality, units and start values, from which `modelDescription.xml` is generated.

use fmi_shell::table::integer;
use fmi_shell::units;
use fmi_shell::{Causality, Initial, ModelInfo, Start, Table, Unit, Variability, Variable};
use region_control::allocation::F_MAX_DEFAULT;
use region_control::law::{default_theta_hat_start, Gains, LawKind};
use region_control::robust;
use std::sync::LazyLock;

/// Value references. Reals are numbered 0.. in table order; each block is a structured array.
pub mod vr {
    pub const ETA: u32 = 0;
    pub const NU: u32 = 6;
    pub const ETA_D: u32 = 12;
    pub const ETA_D_DOT: u32 = 18;
    pub const ETA_D_DDOT: u32 = 24;
    pub const REGION_SCALE: u32 = 30;
    pub const REGION_SCALE_DOT: u32 = 36;
    pub const REGION_SCALE_DDOT: u32 = 42;
    pub const THRUSTER_HEALTH: u32 = 48;
    pub const KAPPA_R: u32 = 56;
    pub const K_P: u32 = 57;
    pub const ALPHA: u32 = 58;
    pub const K_V: u32 = 59;
    pub const L_D: u32 = 65;
    pub const THETA_HAT_START: u32 = 73;
    /// Thruster limit of the saturation-aware allocators (the pseudoinverse ignores it).
    pub const F_MAX: u32 = 81;
    pub const F_TH: u32 = 82;
    pub const TAU: u32 = 90;
    pub const TAU_ALLOC: u32 = 96;
    pub const REGION_F: u32 = 102;
    pub const THETA_HAT: u32 = 103;
    pub const ALLOCATION_WRENCH_ERROR: u32 = 111;
    /// Number of Real variables (value references 0..N_REAL).
    pub const N_REAL: usize = 112;
    /// Integer parameter: 0 = the eta_d inputs, 1 = the scenario path built in.
    pub const REFERENCE: u32 = 112;
    /// Integer parameter: 0 pseudoinverse, 1 saturation-weighted, 2 l-infinity, 3 box-constrained.
    pub const ALLOCATOR: u32 = 113;
    /// Integer output: 0 ok, 1 saturated, 2 rank-deficient, 3 no healthy thruster.
    pub const ALLOCATION_STATUS: u32 = 114;
    /// Boolean output: f ≤ 0.
    pub const INSIDE_REGION: u32 = 115;
    /// Integer parameter: 0 = the paper's law (21)-(22), 1 = the robust region law (law 1).
    pub const LAW: u32 = 116;
    // Law 1's Real parameters and output, after the paper's variables so that those keep their
    // value references.
    pub const FADE_BAND: u32 = 117;
    pub const REGION_ERROR_MAX: u32 = 118;
    pub const THETA_MIN: u32 = 119;
    pub const THETA_MAX: u32 = 127;
    pub const DISTURBANCE_GAIN: u32 = 135;
    pub const DISTURBANCE_MAX: u32 = 138;
    pub const DISTURBANCE_BAND: u32 = 139;
    pub const DISTURBANCE_HAT: u32 = 140;
    pub const REGION_MARGIN: u32 = 143;
    /// The FMI 3.0 face's independent variable `time`, where the published
    /// OdinRegionController3.fmu has it; no variable of the table takes it.
    pub const FMI3_TIME: u32 = 144;
    pub const APPROACH_DECELERATION: u32 = 145;
    /// One past the largest value reference; Reals are 0..N_REAL and FADE_BAND..N_VR (with the
    /// gap at FMI3_TIME).
    pub const N_VR: usize = 146;

    /// Whether a Real value reference is an output (computed by the model).
    pub fn is_real_output(vr: u32) -> bool {
        (F_TH..N_REAL as u32).contains(&vr) || (DISTURBANCE_HAT..DISTURBANCE_HAT + 3).contains(&vr)
    }

    /// Whether a Real value reference is a parameter (fixed after initialization).
    pub fn is_real_parameter(vr: u32) -> bool {
        (KAPPA_R..F_TH).contains(&vr)
            || (FADE_BAND..DISTURBANCE_HAT).contains(&vr)
            || vr == REGION_MARGIN
            || vr == APPROACH_DECELERATION
    }
}

pub const GUID: &str = "{5f1c2a9e-7d43-4b8e-9a61-0d2e4c6b8a10}";

const FORCE_UNITS: [&str; 6] = ["N", "N", "N", "N.m", "N.m", "N.m"];
const K_V_UNITS: [&str; 6] = ["N.s/m", "N.s/m", "N.s/m", "N.m.s/rad", "N.m.s/rad", "N.m.s/rad"];
/// Units of θ = [m + X_u̇, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W − B, z_G W].
const THETA_UNITS: [&str; 8] = ["kg", "kg.m", "kg.m2", "kg/m", "kg.m2", "kg.m2/s", "N", "N.m"];

static UNITS: [Unit; 17] = units::concat(&[
    &units::POSE_AND_VELOCITY,
    &units::ACCELERATIONS,
    &[
        Unit::si("s-1", 0, 0, -1, 0),
        Unit::si("s-2", 0, 0, -2, 0),
        Unit::si("N", 1, 1, -2, 0),
        Unit::si("N.m", 1, 2, -2, 0),
        Unit::si("N.s/m", 1, 0, -1, 0),
        Unit::si("N.m.s/rad", 1, 2, -1, -1),
        Unit::si("kg", 1, 0, 0, 0),
        Unit::si("kg.m", 1, 1, 0, 0),
        Unit::si("kg.m2", 1, 2, 0, 0),
        Unit::si("kg/m", 1, -1, 0, 0),
        Unit::si("kg.m2/s", 1, 2, -1, 0),
    ],
]);

pub static INFO: ModelInfo = ModelInfo {
    model_name: "OdinRegionController",
    model_identifier: "OdinRegionController",
    guid: GUID,
    description:
        "Adaptive region tracking control with fault-tolerant thrust allocation for the ODIN AUV \
                  (Ismail, Faudzi, Dunnigan 2014), NED / SNAME conventions",
    version: env!("CARGO_PKG_VERSION"),
    units: &UNITS,
    fmi3_model_identifier: Some("OdinRegionController3"),
    ..ModelInfo::WORKSPACE
};

fn build() -> Vec<Variable> {
    let g = Gains::default();
    let rg = g.robust;
    let theta_hat_0 = default_theta_hat_start();
    // Outputs depend directly on the inputs (the law is evaluated at the current inputs).
    let mut t = Table::new(true);
    t.inputs(
        "eta",
        &[0.0; 6],
        &units::POSE,
        "Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles",
    );
    t.inputs("nu", &[0.0; 6], &units::VELOCITY, "Measured body velocity [u, v, w, p, q, r]");
    t.inputs(
        "eta_d",
        &[0.0; 6],
        &units::POSE,
        "Reference point of the region (used when reference = 0)",
    );
    t.inputs(
        "eta_d_dot",
        &[0.0; 6],
        &units::VELOCITY,
        "Time derivative of eta_d (earth frame rates)",
    );
    t.inputs("eta_d_ddot", &[0.0; 6], &units::ACCELERATION, "Second time derivative of eta_d");
    t.inputs("region_scale", &[1.0; 6], &[], "Diagonal of the region scaling B(t), each > 0");
    t.inputs("region_scale_dot", &[0.0; 6], &["s-1"; 6], "Time derivative of region_scale");
    t.inputs("region_scale_ddot", &[0.0; 6], &["s-2"; 6], "Second time derivative of region_scale");
    t.inputs(
        "thruster_health",
        &[1.0; 8],
        &[],
        "Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)",
    );
    t.parameters("kappa_r", &[g.kappa_r], &[], "Region half-size kappa_r of f = sum s_i (eta_i - eta_d,i)^2 - kappa_r^2 (0.001 = conventional tracking)");
    t.parameters("k_p", &[g.k_p], &[], "Gain k_p of the region potential P = k_p/2 max(0, f)^2");
    t.parameters("alpha", &[g.alpha], &[], "Gain alpha of the region error in nu_r and tau");
    t.parameters("K_v", g.k_v.as_slice(), &K_V_UNITS, "Diagonal of the velocity gain K_v");
    t.parameters(
        "L_d",
        g.l_d.as_slice(),
        &[],
        "Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)",
    );
    t.parameters(
        "theta_hat_start",
        theta_hat_0.as_slice(),
        &THETA_UNITS,
        "Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]",
    );
    t.parameters(
        "F_max",
        &[F_MAX_DEFAULT],
        &["N"],
        "Thruster limit |F_i| <= F_max used by allocators 1-3 (the pseudoinverse, allocator 0, ignores it); the plant's default is the same 100 N",
    );
    t.outputs(
        "F_th",
        8,
        &["N"; 8],
        "Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)",
    );
    t.outputs("tau", 6, &FORCE_UNITS, "Generalized force demanded by the control law (21)");
    t.outputs(
        "tau_alloc",
        6,
        &FORCE_UNITS,
        "Generalized force the allocation delivers, E diag(health) F_th",
    );
    t.outputs("region_f", 1, &[], "Region function f (<= 0 inside the region)");
    t.outputs("theta_hat", 8, &THETA_UNITS, "Current parameter estimate theta_hat");
    t.outputs(
        "allocation_wrench_error",
        1,
        &["N"],
        "Euclidean norm of tau_alloc - tau (N and N.m mixed): 0 when the allocation is exact",
    );
    debug_assert_eq!(t.next_vr() as usize, vr::N_REAL);
    // The ranges the model checks when these are set (importers can warn before): B and the gains
    // positive (the FMU refuses 0), the healths fractions.
    for (first, n, min, max) in [
        (vr::REGION_SCALE, 6, 0.0, None),
        (vr::THRUSTER_HEALTH, 8, 0.0, Some(1.0)),
        (vr::KAPPA_R, 1, 0.0, None),
        (vr::K_P, 1, 0.0, None),
        (vr::ALPHA, 1, 0.0, None),
        (vr::K_V, 6, 0.0, None),
        (vr::L_D, 8, 0.0, None),
        (vr::F_MAX, 1, 0.0, None),
    ] {
        t.bound(first, n, Some(min), max);
    }
    t.push(integer(
        "reference",
        Causality::Parameter,
        0,
        Some(0.0),
        Some(1.0),
        "Source of the reference: 0 = the eta_d inputs, 1 = the scenario path built in",
    ));
    t.push(integer(
        "allocator",
        Causality::Parameter,
        0,
        Some(0.0),
        Some(3.0),
        "Thrust allocation: 0 = weighted pseudoinverse (paper eq. 20), 1 = saturation-weighted (Remark 4), \
         2 = l-infinity minimax (Remark 2), 3 = box-constrained least squares |F_i| <= F_max (docs/allocation.md)",
    ));
    t.push(Variable {
        name: "allocation_status".into(),
        value_reference: vr::ALLOCATION_STATUS,
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        start: Start::Integer(None),
        unit: None,
        min: None,
        max: None,
        description: "0 ok, 1 a thruster command at or beyond F_max (allocators 1-3), 2 healthy thrusters do not span 6 DOF (least squares), 3 no healthy thruster".into(),
        feedthrough: true,
    });
    t.push(Variable {
        name: "inside_region".into(),
        value_reference: vr::INSIDE_REGION,
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        start: Start::Boolean(None),
        unit: None,
        min: None,
        max: None,
        description: "True when region_f <= 0".into(),
        feedthrough: true,
    });
    let laws = region_control::numbered::range::<LawKind>();
    t.push(integer(
        "law",
        Causality::Parameter,
        LawKind::default().index(),
        Some(f64::from(*laws.start())),
        Some(f64::from(*laws.end())),
        LawKind::description(),
    ));
    t.parameters(
        "fade_band",
        &[rg.fade_band],
        &[],
        "Law 1: the path feed-forward fades from full at the region boundary (f = 0) to none at f = -fade_band (units of f: m2 for positions); > 0",
    );
    t.parameters("region_error_max", &[rg.region_error_max], &["m/s"], "Law 1: bound of the region error |e_B| (the velocity the region term may demand, for region_scale = 1)");
    t.parameters(
        "theta_min",
        rg.theta_min.as_slice(),
        &THETA_UNITS,
        "Law 1: lower bounds of theta_hat (projection)",
    );
    t.parameters(
        "theta_max",
        rg.theta_max.as_slice(),
        &THETA_UNITS,
        "Law 1: upper bounds of theta_hat (projection)",
    );
    t.parameters("disturbance_gain", rg.disturbance_gain.as_slice(), &[], "Law 1: adaptation gain of the earth-frame disturbance estimate (north, east, down; N^2/(m/s)/s)");
    t.parameters(
        "disturbance_max",
        &[rg.disturbance_max],
        &["N"],
        "Law 1: bound of each component of the disturbance estimate",
    );
    t.parameters(
        "disturbance_band",
        &[rg.disturbance_band],
        &[],
        "Law 1: the disturbance estimate adapts where f >= -disturbance_band kappa_r^2 (0: outside the region only, 1: everywhere), in [0, 1]",
    );
    for (first, n, admissible) in [
        (vr::FADE_BAND, 1, robust::FADE_BAND),
        (vr::REGION_ERROR_MAX, 1, robust::REGION_ERROR_MAX),
        (vr::DISTURBANCE_GAIN, 3, robust::DISTURBANCE_GAIN),
        (vr::DISTURBANCE_MAX, 1, robust::DISTURBANCE_MAX),
        (vr::DISTURBANCE_BAND, 1, robust::DISTURBANCE_BAND),
    ] {
        let (min, max) = admissible.bounds();
        t.bound(first, n, min, max);
    }
    t.outputs("disturbance_hat", 3, &["N"; 3], "Law 1: estimated steady disturbance force in the earth frame (north, east, down), compensated in tau; 0 with law 0");
    t.parameters(
        "region_margin",
        &[rg.region_margin],
        &[],
        &format!(
            "Law 1: the law's boundary lies this fraction of kappa_r inside the region (kappa_law = kappa_r (1 - region_margin)), so that the vehicle, \
             which rides the law's boundary, stays inside the region; {}",
            robust::REGION_MARGIN.describe()
        ),
    );
    let (min, max) = robust::REGION_MARGIN.bounds();
    t.bound(vr::REGION_MARGIN, 1, min, max);
    assert_eq!(t.reserve(), vr::FMI3_TIME);
    t.parameters(
        "approach_deceleration",
        &[rg.approach_deceleration],
        &["m/s2"],
        &format!(
            "Law 1: the region term demands at most the approach speed sqrt(2 a d) at a distance d outside the law's boundary, from which this deceleration a stops the vehicle at the boundary (for region_scale = 1); {}",
            robust::APPROACH_DECELERATION.describe()
        ),
    );
    let (min, max) = robust::APPROACH_DECELERATION.bounds();
    t.bound(vr::APPROACH_DECELERATION, 1, min, max);
    debug_assert_eq!(t.next_vr() as usize, vr::N_VR);
    t.into_vec()
}

pub static VARIABLES: LazyLock<Vec<Variable>> = LazyLock::new(build);
