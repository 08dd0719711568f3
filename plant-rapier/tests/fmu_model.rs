//! `PlantModel` through the `fmi_shell::Model` trait, as the FMI adapter drives it, compared
//! with the `RapierPlant` it wraps.

use fmi_shell::{Causality, Initial, Model, Start, Variability};
use plant_rapier::fmu::*;
use plant_rapier::{PlantConfig, PlantModel, RapierPlant, Thrust, Vec6};

fn by_name(name: &str) -> u32 {
    PlantModel::variables().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).value_reference
}

#[test]
fn variable_table_is_the_specified_one() {
    let vars = PlantModel::variables();
    assert!(vars.windows(2).all(|w| w[0].value_reference < w[1].value_reference));
    let count = |c: Causality| vars.iter().filter(|v| v.causality == c).count();
    assert_eq!(count(Causality::Input), 8 + 8 + 3);
    assert_eq!(count(Causality::Output), 12);
    assert_eq!(count(Causality::Parameter), 14);
    for v in vars {
        assert!(matches!(v.start, Start::Real(_)), "{}", v.name);
        match v.causality {
            Causality::Output => {
                assert!(!v.feedthrough && v.initial == Some(Initial::Calculated) && v.start == Start::Real(None), "{}", v.name);
                assert_eq!(v.variability, Variability::Continuous);
            }
            Causality::Parameter => assert_eq!(v.variability, Variability::Fixed, "{}", v.name),
            _ => {}
        }
        if let Some(u) = v.unit {
            assert!(PlantModel::info().units.iter().any(|d| d.name == u), "{} has undeclared unit {u}", v.name);
        }
    }
    for i in 1..=8 {
        let h = &vars[by_name(&format!("thruster_health[{i}]")) as usize];
        assert_eq!(h.start, Start::Real(Some(1.0)));
        assert_eq!(vars[by_name(&format!("F_th[{i}]")) as usize].unit, Some("N"));
    }
    let d = PlantConfig::default();
    for i in 0..6 {
        assert_eq!(vars[by_name(&format!("eta_start[{}]", i + 1)) as usize].start, Start::Real(Some(d.eta0[i])));
    }
    assert_eq!(vars[by_name("eta[4]") as usize].unit, Some("rad"));
    assert_eq!(vars[by_name("nu[6]") as usize].unit, Some("rad/s"));
    assert_eq!(vars[by_name("thruster_time_constant") as usize].unit, Some("s"));
    let info = PlantModel::info();
    assert_eq!((info.model_identifier, info.model_name), ("OdinPlant", "OdinPlant"));
    assert_eq!(info.default_experiment, (0.0, 300.0, 0.01));
    // SI exponents: N = kg m s⁻².
    let n = info.units.iter().find(|u| u.name == "N").unwrap();
    assert_eq!((n.kg, n.m, n.s, n.rad), (1, 1, -2, 0));
}

#[test]
fn model_steps_exactly_like_the_plant() {
    let mut m = PlantModel::new();
    let eta0 = Vec6::new(0.5, -0.3, 2.0, 0.05, -0.02, 1.0);
    for i in 0..6 {
        m.set_real(VR_ETA_START + i, eta0[i as usize]).unwrap();
    }
    m.set_real(VR_TIME_CONSTANT, 0.2).unwrap();
    // Before initialization the outputs read as the start values.
    assert_eq!(m.get_real(VR_ETA + 5).unwrap(), 1.0);
    m.exit_initialization(0.0).unwrap();
    let mut plant = RapierPlant::new(PlantConfig { eta0, time_constant: 0.2, ..Default::default() }).unwrap();
    let f = Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]);
    let mut h = Thrust::repeat(1.0);
    for k in 0..500 {
        if k == 200 {
            h[2] = 0.0;
            m.set_real(VR_HEALTH + 2, 0.0).unwrap();
            m.set_real(VR_CURRENT, 0.1).unwrap();
            plant.try_set_current(&plant_rapier::Vec3::new(0.1, 0.0, 0.0)).unwrap();
        }
        for i in 0..8 {
            m.set_real(VR_F_TH + i, f[i as usize] * (k as f64 * 0.01).cos()).unwrap();
        }
        plant.set_thrust_command(&(f * (k as f64 * 0.01).cos()));
        plant.set_health(&h);
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        plant.step(0.01);
    }
    for i in 0..6 {
        assert_eq!(m.get_real(VR_ETA + i).unwrap(), plant.eta()[i as usize]);
        assert_eq!(m.get_real(VR_NU + i).unwrap(), plant.nu()[i as usize]);
    }
}

#[test]
fn bad_parameters_and_inputs_are_errors() {
    let mut m = PlantModel::new();
    m.set_real(VR_F_MAX, 0.0).unwrap();
    assert!(m.exit_initialization(0.0).is_err());
    let mut m = PlantModel::new();
    assert!(m.set_real(VR_HEALTH, 1.5).is_err());
    assert!(m.set_real(VR_HEALTH, -0.1).is_err());
    assert!(m.set_real(VR_ETA, 1.0).is_err(), "outputs are not settable");
    assert!(m.get_real(999).is_err());
    assert!(m.do_step(0.0, 0.01).is_err(), "no plant before initialization");
    m.exit_initialization(0.0).unwrap();
    assert!(m.do_step(0.0, -1.0).is_err());
}

#[test]
fn serialized_state_continues_identically() {
    let mut m = PlantModel::new();
    m.exit_initialization(0.0).unwrap();
    m.set_real(VR_F_TH, 5.0).unwrap();
    m.do_step(0.0, 0.37).unwrap();
    let bytes = m.serialize().unwrap();
    let mut copy = PlantModel::deserialize(&bytes).unwrap();
    for k in 0..50 {
        m.do_step(0.37 + k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(0.37 + k as f64 * 0.01, 0.01).unwrap();
    }
    for vr in (VR_ETA..VR_ETA + 6).chain(VR_NU..VR_NU + 6) {
        assert_eq!(m.get_real(vr).unwrap(), copy.get_real(vr).unwrap());
    }
    assert!(PlantModel::deserialize(&bytes[..bytes.len() - 8]).is_err());
    assert!(PlantModel::deserialize(&[1, 2, 3]).is_err());
    // Before initialization too.
    let fresh = PlantModel::new();
    assert!(PlantModel::deserialize(&fresh.serialize().unwrap()).unwrap().plant().is_none());
}

/// As the controller's check: the published plant description (tests/landed/) keeps every
/// variable's value reference, type, causality, variability, unit, start and bounds.
#[test]
fn the_published_variables_keep_their_value_references_and_types() {
    let landed = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/landed/OdinPlant-fmi2.xml")).expect("landed plant description");
    let kept = fmi_shell::compat::keeps_promises(&landed, &fmi_shell::model_description::<PlantModel>());
    assert!(kept.is_ok(), "FMI 2.0 plant:\n{}", kept.unwrap_err());
    let landed3 = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/landed/OdinPlant-fmi3.xml")).expect("landed FMI 3.0 plant description");
    let kept3 = fmi_shell::compat::keeps_promises(&landed3, &fmi_shell::model_description3::<PlantModel>());
    assert!(kept3.is_ok(), "FMI 3.0 plant:\n{}", kept3.unwrap_err());
}
