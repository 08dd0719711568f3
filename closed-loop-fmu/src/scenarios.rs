//! The scenarios the FMU can run: odin-sim's default and the files of `scenarios/`, embedded at
//! build time and read by odin-sim's own parser (`sim::experiment::ScenarioFile`), so that the
//! FMU's harbour is the file odin-sim runs, not a copy of its values.

use navigation::ObserverKind;
use sim::experiment::ScenarioFile;

/// A scenario by the number of the FMU's `scenario` parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Scenario {
    /// odin-sim without `--scenario`: calm water, ideal sensors, the plant's defaults.
    #[default]
    Default,
    /// `scenarios/harbour.toml`: seabed, pier piling, varying current, waves, noisy sensors.
    Harbour,
    /// `scenarios/coarse_plant.toml`: the default scenario with two rapier steps per step.
    CoarsePlant,
}

impl Scenario {
    pub const ALL: [Scenario; 3] = [Scenario::Default, Scenario::Harbour, Scenario::CoarsePlant];

    /// What the model description says of the values.
    pub const DESCRIPTION: &'static str = "The scenario, as odin-sim's --scenario: 0 = odin-sim's default (calm water, ideal sensors), 1 = scenarios/harbour.toml (seabed, pier piling, varying current, JONSWAP waves, noisy sensors), 2 = scenarios/coarse_plant.toml (the default with a 0.005 s rapier sub-step); kappa_r, law, allocator, observer and the faults apply on top of it, as odin-sim's flags do";

    pub fn index(self) -> i32 {
        self as i32
    }

    pub fn from_i32(value: i32) -> Result<Self, String> {
        Self::ALL.into_iter().find(|s| s.index() == value).ok_or_else(|| {
            format!("scenario must be 0 (default), 1 (harbour) or 2 (coarse_plant), got {value}")
        })
    }

    /// The file's text as built in, `None` for the default (no file).
    fn text(self) -> Option<(&'static str, &'static str)> {
        macro_rules! file {
            ($name:literal) => {
                (
                    concat!("scenarios/", $name),
                    include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/", $name)),
                )
            };
        }
        match self {
            Scenario::Default => None,
            Scenario::Harbour => Some(file!("harbour.toml")),
            Scenario::CoarsePlant => Some(file!("coarse_plant.toml")),
        }
    }

    /// The scenario file, parsed as `odin-sim --scenario` parses it.
    pub fn file(self) -> Result<ScenarioFile, String> {
        match self.text() {
            None => Ok(ScenarioFile::default()),
            Some((name, text)) => {
                let file: ScenarioFile = toml::from_str(text)
                    .map_err(|e| format!("{name} is not a valid scenario file: {e}"))?;
                file.fault_list().map_err(|e| format!("{name}: {e:#}"))?;
                Ok(file)
            }
        }
    }
}

/// The observer by the number of the FMU's `observer` parameter (its place in
/// `ObserverKind::ALL`: 0 none, 1 kf, 2 wave_filter).
pub fn observer_from_i32(value: i32) -> Result<ObserverKind, String> {
    usize::try_from(value)
        .ok()
        .and_then(|i| ObserverKind::ALL.get(i).copied())
        .ok_or_else(|| format!("observer must be 0 (none), 1 (kf) or 2 (wave_filter), got {value}"))
}

pub fn observer_index(kind: ObserverKind) -> i32 {
    ObserverKind::ALL.iter().position(|k| *k == kind).unwrap_or(0) as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_files_are_the_scenario_files_on_disk() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
        for (scenario, name) in
            [(Scenario::Harbour, "harbour.toml"), (Scenario::CoarsePlant, "coarse_plant.toml")]
        {
            let on_disk = ScenarioFile::load(&dir.join(name)).unwrap();
            assert_eq!(scenario.file().unwrap(), on_disk, "{name}");
        }
        assert_eq!(Scenario::Default.file().unwrap(), ScenarioFile::default());
    }

    #[test]
    fn refused_numbers_name_their_parameter() {
        assert!(Scenario::from_i32(9).unwrap_err().starts_with("scenario"));
        assert!(Scenario::from_i32(-1).unwrap_err().contains("got -1"));
        assert!(observer_from_i32(5).unwrap_err().starts_with("observer"));
        assert!(observer_from_i32(-1).is_err());
        for (i, kind) in ["none", "kf", "wave_filter"].iter().enumerate() {
            let k = observer_from_i32(i as i32).unwrap();
            assert_eq!((k.name(), observer_index(k)), (*kind, i as i32));
        }
        for s in Scenario::ALL {
            assert_eq!(Scenario::from_i32(s.index()), Ok(s));
        }
    }
}
