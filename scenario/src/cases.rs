//! The two cases × two controllers of scenario.md, and thruster fault schedules.

use serde::{Deserialize, Serialize};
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

/// The paper's two cases: what a run is, by its fault schedule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Case {
    NoFault,
    Fault,
}

impl Case {
    pub const ALL: [Case; 2] = [Case::NoFault, Case::Fault];

    /// The name in file names, summary.json and the docs: `no_fault`, `fault`.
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

    /// The case of a run with this fault schedule: a fault, whatever it is, makes it a fault run.
    pub fn of_faults(faults: &[Fault]) -> Case {
        if faults.is_empty() {
            Case::NoFault
        } else {
            Case::Fault
        }
    }
}

impl fmt::Display for Case {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Case {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Case::ALL.into_iter().find(|c| c.name() == s.trim()).ok_or_else(|| format!("case must be \"no_fault\" or \"fault\", got {s:?}"))
    }
}

/// What a run's controller is: region control, or "conventional tracking", the same law with the
/// region shrunk to a point (κ_r = [`KAPPA_CONVENTIONAL`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    Region,
    Conventional,
}

impl ControllerKind {
    pub const ALL: [ControllerKind; 2] = [ControllerKind::Region, ControllerKind::Conventional];

    /// The name in file names, summary.json and the docs: `region`, `conventional`.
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

    /// What a run with this κ_r is: conventional tracking at or below the project's
    /// [`KAPPA_CONVENTIONAL`] (a region too small to be one), region control above it.
    pub fn of_kappa_r(kappa_r: f64) -> ControllerKind {
        if kappa_r <= KAPPA_CONVENTIONAL {
            ControllerKind::Conventional
        } else {
            ControllerKind::Region
        }
    }
}

impl fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ControllerKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        ControllerKind::ALL
            .into_iter()
            .find(|c| c.name() == s.trim())
            .ok_or_else(|| format!("controller must be \"region\" or \"conventional\", got {s:?}"))
    }
}

/// The controller FMU's thrust allocator (docs/allocation.md). Its number is the FMU's Integer
/// parameter `allocator`, and it is what JSON (plan.json, `--run-json`) and results.csv hold, so
/// that those files and the campaign run ids stay as they were; a scenario or campaign file may
/// give the number or the name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Allocator {
    /// 0: the paper's weighted pseudoinverse of E (eq. 20).
    #[default]
    Pseudoinverse = 0,
    /// 1: saturation-weighted (eqs. 30-31).
    SaturationWeighted = 1,
    /// 2: ℓ∞ minimax (Remark 2).
    Minimax = 2,
    /// 3: box-constrained least squares.
    Box = 3,
}

impl Allocator {
    pub const ALL: [Allocator; 4] = [Allocator::Pseudoinverse, Allocator::SaturationWeighted, Allocator::Minimax, Allocator::Box];

    /// The FMU's `allocator` value.
    pub fn index(self) -> i32 {
        self as i32
    }

    /// The name a file may use instead of the number.
    pub fn name(self) -> &'static str {
        match self {
            Allocator::Pseudoinverse => "pseudoinverse",
            Allocator::SaturationWeighted => "saturation_weighted",
            Allocator::Minimax => "minimax",
            Allocator::Box => "box",
        }
    }

    fn expected() -> String {
        Allocator::ALL.iter().map(|a| format!("{} ({})", a.index(), a.name())).collect::<Vec<_>>().join(", ")
    }

    /// The allocator of the FMU's `allocator` value.
    pub fn from_i32(v: i32) -> Result<Self, String> {
        Self::from_i64(v as i64)
    }

    fn from_i64(v: i64) -> Result<Self, String> {
        Allocator::ALL
            .into_iter()
            .find(|a| a.index() as i64 == v)
            .ok_or_else(|| format!("allocator must be one of {}, got {v}: it is not an allocator", Self::expected()))
    }
}

impl fmt::Display for Allocator {
    /// The name (`box`); the number is [`Allocator::index`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Allocator {
    type Err = String;
    /// The number (`3`) or the name (`box`).
    fn from_str(s: &str) -> Result<Self, String> {
        let s = s.trim();
        if let Ok(v) = s.parse::<i64>() {
            return Self::from_i64(v);
        }
        Allocator::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| format!("allocator must be one of {}, got {s:?}: it is not an allocator", Self::expected()))
    }
}

impl Serialize for Allocator {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_i32(self.index())
    }
}

impl<'de> Deserialize<'de> for Allocator {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Allocator;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                write!(f, "an allocator: one of {}", Allocator::expected())
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Allocator, E> {
                Allocator::from_i64(v).map_err(E::custom)
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Allocator, E> {
                Allocator::from_i64(i64::try_from(v).unwrap_or(i64::MAX)).map_err(E::custom)
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Allocator, E> {
                v.parse().map_err(E::custom)
            }
        }
        d.deserialize_any(Visitor)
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

    #[test]
    fn case_and_controller_read_back_their_names_and_refuse_others() {
        for c in Case::ALL {
            assert_eq!(c.name().parse::<Case>(), Ok(c));
            assert_eq!(serde_json::to_string(&c).unwrap(), format!("\"{}\"", c.name()));
        }
        for k in ControllerKind::ALL {
            assert_eq!(k.to_string().parse::<ControllerKind>(), Ok(k));
            assert_eq!(serde_json::from_str::<ControllerKind>(&format!("\"{k}\"")).unwrap(), k);
        }
        assert!("nofault".parse::<Case>().unwrap_err().contains("case must be"));
        assert!("Region".parse::<ControllerKind>().unwrap_err().contains("controller must be"));
        assert_eq!((Case::NoFault.to_string(), Case::Fault.to_string()), ("no_fault".into(), "fault".into()));
        assert_eq!((Case::of_faults(&[]), Case::of_faults(&Case::Fault.faults())), (Case::NoFault, Case::Fault));
        // The project's two κ_r, and a value between: only the point-sized region is conventional.
        assert_eq!(ControllerKind::of_kappa_r(KAPPA_CONVENTIONAL), ControllerKind::Conventional);
        assert_eq!(ControllerKind::of_kappa_r(KAPPA_REGION), ControllerKind::Region);
        assert_eq!(ControllerKind::of_kappa_r(0.01), ControllerKind::Region);
    }

    #[test]
    fn an_allocator_is_its_fmu_number_in_json_and_a_number_or_name_in_files() {
        // The FMU's numbering (controller-fmu's `allocator` parameter, docs/allocation.md).
        let numbered = [(0, Allocator::Pseudoinverse), (1, Allocator::SaturationWeighted), (2, Allocator::Minimax), (3, Allocator::Box)];
        for (n, a) in numbered {
            assert_eq!(a.index(), n);
            assert_eq!(Allocator::from_i32(n), Ok(a));
            assert_eq!(serde_json::to_string(&a).unwrap(), n.to_string());
            assert_eq!(serde_json::from_str::<Allocator>(&n.to_string()).unwrap(), a);
            assert_eq!(serde_json::from_str::<Allocator>(&format!("\"{}\"", a.name())).unwrap(), a);
            assert_eq!(n.to_string().parse::<Allocator>(), Ok(a));
            assert_eq!(a.name().parse::<Allocator>(), Ok(a));
        }
        for bad in ["4", "-1", "boxed", ""] {
            let e = bad.parse::<Allocator>().unwrap_err();
            assert!(e.contains("allocator must be one of 0 (pseudoinverse)") && e.contains("not an allocator"), "{bad}: {e}");
        }
        let e = serde_json::from_str::<Allocator>("7").unwrap_err().to_string();
        assert!(e.contains("got 7"), "{e}");
        assert!(serde_json::from_str::<Allocator>("1.5").is_err());
        // In TOML (scenario and campaign files) the key is named by the file's reader; the value's
        // message says what an allocator is.
        #[derive(Deserialize, Debug)]
        struct File {
            #[allow(dead_code)]
            allocator: Allocator,
        }
        let e = toml::from_str::<File>("allocator = 9\n").unwrap_err().to_string();
        assert!(e.contains("allocator") && e.contains("got 9"), "{e}");
        assert_eq!(toml::from_str::<File>("allocator = \"minimax\"\n").unwrap().allocator, Allocator::Minimax);
    }
}
