//! The two cases × two controllers of scenario.md, and thruster fault schedules.

use std::fmt;
use std::str::FromStr;
use vehicle::{Thrust, Vec6, N_THRUSTERS};

/// Initial pose of scenario.md: on the path at t = 0.
pub const ETA0: [f64; 6] = [1.5, 0.0, -1.2, 0.0, 0.0, 0.0];
/// Duration of a run (s).
pub const DURATION: f64 = 300.0;
/// Communication step (s).
pub const STEP: f64 = 0.01;
/// κ_r of region control.
pub const KAPPA_REGION: f64 = 0.25;
/// κ_r of "conventional tracking": the same law with a region shrunk to a point.
pub const KAPPA_CONVENTIONAL: f64 = 0.001;

pub fn eta0() -> Vec6 {
    Vec6::from(ETA0)
}

/// A thruster that fails completely at a time (1-based thruster number, as in the paper).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fault {
    pub thruster: usize,
    pub time: f64,
}

impl Fault {
    pub fn new(thruster: usize, time: f64) -> Result<Self, String> {
        if !(1..=N_THRUSTERS).contains(&thruster) {
            return Err(format!("thruster must be 1..={N_THRUSTERS}, got {thruster}"));
        }
        if !(time.is_finite() && time >= 0.0) {
            return Err(format!("fault time must be finite and >= 0, got {time}"));
        }
        Ok(Self { thruster, time })
    }
}

impl FromStr for Fault {
    type Err = String;
    /// `N@T`: thruster N fails at T seconds (e.g. `1@120`).
    fn from_str(s: &str) -> Result<Self, String> {
        let (n, t) = s.split_once('@').ok_or_else(|| format!("expected THRUSTER@TIME (e.g. 1@120), got '{s}'"))?;
        let n = n.trim().parse().map_err(|_| format!("'{n}' is not a thruster number"))?;
        let t = t.trim().parse().map_err(|_| format!("'{t}' is not a time in seconds"))?;
        Fault::new(n, t)
    }
}

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}@{}", self.thruster, self.time)
    }
}

/// Health of every thruster at time t under a fault schedule: 1 healthy, 0 failed.
pub fn health_at(faults: &[Fault], t: f64) -> Thrust {
    let mut h = Thrust::repeat(1.0);
    for f in faults.iter().filter(|f| t >= f.time) {
        h[f.thruster - 1] = 0.0;
    }
    h
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Case {
    NoFault,
    Fault,
}

impl Case {
    pub fn name(self) -> &'static str {
        match self {
            Case::NoFault => "no_fault",
            Case::Fault => "fault",
        }
    }

    /// Case 2: thruster 1 (horizontal) and thruster 5 (vertical) fail at 120 s.
    pub fn faults(self) -> Vec<Fault> {
        match self {
            Case::NoFault => vec![],
            Case::Fault => vec![Fault { thruster: 1, time: 120.0 }, Fault { thruster: 5, time: 120.0 }],
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ControllerKind {
    Region,
    Conventional,
}

impl ControllerKind {
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Region => "region",
            ControllerKind::Conventional => "conventional",
        }
    }

    pub fn default_kappa_r(self) -> f64 {
        match self {
            ControllerKind::Region => KAPPA_REGION,
            ControllerKind::Conventional => KAPPA_CONVENTIONAL,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faults_parse_and_apply_from_their_time() {
        let f: Fault = "5@120".parse().unwrap();
        assert_eq!(f, Fault { thruster: 5, time: 120.0 });
        assert!("9@1".parse::<Fault>().is_err());
        assert!("0@1".parse::<Fault>().is_err());
        assert!("1@-3".parse::<Fault>().is_err());
        assert!("1-3".parse::<Fault>().is_err());
        let faults = Case::Fault.faults();
        assert_eq!(health_at(&faults, 119.99), Thrust::repeat(1.0));
        let h = health_at(&faults, 120.0);
        assert_eq!((h[0], h[4], h[1]), (0.0, 0.0, 1.0));
    }
}
