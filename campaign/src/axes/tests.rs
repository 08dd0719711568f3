use super::*;
use std::collections::HashSet;
use std::path::Path;

/// The ocean of `base` with these values put in, written out by hand for each part: a second
/// implementation of what the axes' parts do together.
#[allow(clippy::type_complexity)]
fn by_hand(
    base: &ScenarioFile,
    (sensors, sensor_seed, height, period, wave_seed, sigma, current_seed, observer): (
        Option<&str>,
        Option<u64>,
        Option<f64>,
        Option<f64>,
        Option<u64>,
        Option<f64>,
        Option<u64>,
        Option<ObserverKind>,
    ),
) -> (Vec<Value>, serde_json::Map<String, Value>) {
    let mut s = base.clone();
    if let Some(m) = sensors {
        s.sensors = m.into();
    }
    let noisy = s.sensors == "noisy";
    s.sensor_seed = if noisy { sensor_seed.unwrap_or(s.sensor_seed) } else { 0 };
    match height {
        Some(0.0) => s.waves = None,
        Some(h) => match &mut s.waves {
            Some(w) => w.significant_height = h,
            None => {
                s.waves = Some(
                    serde_json::from_value(
                        json!({"height": h, "period": ocean::DEFAULT_WAVE_PERIOD}),
                    )
                    .unwrap(),
                )
            }
        },
        None => {}
    }
    if let Some(w) = &mut s.waves {
        w.peak_period = period.unwrap_or(w.peak_period);
        w.seed = wave_seed.unwrap_or(w.seed);
    }
    if let Some(c) = &mut s.current_process {
        c.speed.sigma = sigma.unwrap_or(c.speed.sigma);
        c.seed = current_seed.unwrap_or(c.seed);
    }
    s.observer = observer.unwrap_or(s.observer);
    let w = s.waves.as_ref();
    let c = s.current_process.as_ref();
    let values = vec![
        json!(s.sensors),
        json!(noisy.then_some(s.sensor_seed)),
        json!(w.map_or(0.0, |w| w.significant_height)),
        json!(w.map(|w| w.peak_period)),
        json!(w.map(|w| w.seed)),
        json!(c.map_or(0.0, |c| c.speed.sigma)),
        json!(c.map(|c| c.seed)),
        json!(s.observer),
    ];
    (values, ocean::diff(&s))
}

fn harbour() -> ScenarioFile {
    ocean::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/harbour.toml")).unwrap()
}

#[test]
fn the_parts_resolve_every_combination_as_the_rules_written_out_by_hand_and_read_back() {
    let keys: Vec<&str> = parts().map(|(a, _, _)| a.key).collect();
    assert_eq!(
        keys,
        [
            "sensors",
            "sensor_seed",
            "wave_height",
            "wave_period",
            "wave_seed",
            "current_sigma",
            "current_seed",
            "observer"
        ],
        "by_hand knows these parts"
    );
    let mut n = 0;
    for base in [ScenarioFile::default(), harbour()] {
        for sensors in [None, Some("ideal"), Some("noisy")] {
            for sensor_seed in [None, Some(3)] {
                for height in [None, Some(0.0), Some(0.4)] {
                    for period in [None, Some(3.5)] {
                        for wave_seed in [None, Some(9)] {
                            for sigma in [None, Some(0.0), Some(0.05)] {
                                for current_seed in [None, Some(4)] {
                                    for observer in [None, Some(ObserverKind::Kf)] {
                                        let given = (
                                            sensors,
                                            sensor_seed,
                                            height,
                                            period,
                                            wave_seed,
                                            sigma,
                                            current_seed,
                                            observer,
                                        );
                                        let mut o = ocean::Overrides::default();
                                        let put =
                                            |o: &mut ocean::Overrides, k, v: Option<Value>| {
                                                v.into_iter().for_each(|v| o.set(k, v))
                                            };
                                        put(&mut o, "sensors", sensors.map(|v| json!(v)));
                                        put(&mut o, "sensor_seed", sensor_seed.map(|v| json!(v)));
                                        put(&mut o, "wave_height", height.map(|v| json!(v)));
                                        put(&mut o, "wave_period", period.map(|v| json!(v)));
                                        put(&mut o, "wave_seed", wave_seed.map(|v| json!(v)));
                                        put(&mut o, "current_sigma", sigma.map(|v| json!(v)));
                                        put(&mut o, "current_seed", current_seed.map(|v| json!(v)));
                                        put(&mut o, "observer", observer.map(|v| json!(v)));
                                        let run = crate::resolve::resolve("x", &base, &o).unwrap();
                                        let (values, tables) = by_hand(&base, given);
                                        assert_eq!(
                                            (&run.values, &run.tables),
                                            (&values, &tables),
                                            "{o:?}"
                                        );
                                        // What `--run-json` does: the tables and the values they show give the run again.
                                        assert_eq!(
                                            crate::resolve::resolve(
                                                "x",
                                                &ocean::scenario(&run.tables).unwrap(),
                                                &run.overrides()
                                            )
                                            .unwrap(),
                                            run,
                                            "{o:?}"
                                        );
                                        n += 1;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(n, 2 * 3 * 2 * 3 * 2 * 2 * 3 * 2 * 2);
}

#[test]
fn an_ocean_s_json_has_its_parts_under_their_column_names_and_a_plan_without_observer_reads_as_none(
) {
    let mut o = ocean::Overrides::default();
    o.set("wave_height", json!(0.4));
    let run = crate::resolve::resolve("calm", &ScenarioFile::default(), &o).unwrap();
    let text = serde_json::to_string(&run).unwrap();
    // The names and order plan.json has always had; the observer left out at "none".
    let want = r#"{"name":"calm","sensors":"ideal","sensor_seed":null,"wave_height_m":0.4,"wave_period_s":5.0,"wave_seed":"#;
    assert!(
        text.starts_with(want)
            && text.contains(r#","current_sigma_mps":0.0,"current_seed":null,"tables":{"waves":"#)
            && !text.contains("observer"),
        "{text}"
    );
    assert_eq!(serde_json::from_str::<OceanRun>(&text).unwrap(), run);
    o.set("observer", json!("kf"));
    let kf = crate::resolve::resolve("calm", &ScenarioFile::default(), &o).unwrap();
    let text = serde_json::to_string(&kf).unwrap();
    assert!(text.contains(r#","current_seed":null,"observer":"kf","tables":"#), "{text}");
    assert_eq!(
        serde_json::from_str::<OceanRun>(&text).unwrap().observer().unwrap(),
        ObserverKind::Kf
    );
    // A key missing or unknown is refused, naming it.
    let Value::Object(mut m) = serde_json::to_value(&run).unwrap() else { unreachable!() };
    m.remove("wave_seed");
    let e = serde_json::from_value::<OceanRun>(Value::Object(m.clone())).unwrap_err().to_string();
    assert!(e.contains("missing field `wave_seed`"), "{e}");
    m.insert("wave_seed".into(), json!(1));
    m.insert("wave_sead".into(), json!(1));
    let e = serde_json::from_value::<OceanRun>(Value::Object(m)).unwrap_err().to_string();
    assert!(e.contains("unknown field `wave_sead`"), "{e}");
    // A height written without its point is the same height; another number is not.
    let Value::Object(mut m) = serde_json::to_value(&kf).unwrap() else { unreachable!() };
    let calm = |m: &serde_json::Map<String, Value>| {
        serde_json::from_value::<OceanRun>(Value::Object(m.clone())).unwrap()
    };
    m["current_sigma_mps"] = json!(0);
    assert_eq!(calm(&m), kf);
    m["current_sigma_mps"] = json!(1);
    assert_ne!(calm(&m), kf);
    m["current_sigma_mps"] = json!(0.0);
    m["current_seed"] = json!(2);
    assert_ne!(calm(&m), kf);
}

#[test]
fn keys_and_columns_are_named_once_and_the_ocean_axes_come_last() {
    let keys: HashSet<_> = AXES.iter().map(|a| a.key).collect();
    assert_eq!(keys.len(), AXES.len());
    let names: Vec<&str> = RUN_COLUMNS.iter().chain(OCEAN_COLUMNS.iter()).copied().collect();
    assert_eq!(names.iter().collect::<HashSet<_>>().len(), names.len(), "{names:?}");
    assert_eq!(AXES.iter().map(|a| a.columns.len()).sum::<usize>() + 2, names.len());
    // The ocean's product is resolved into one axis, the run product's last (file.rs).
    let first_ocean = AXES.iter().position(|a| a.group == Group::Ocean).unwrap();
    assert!(AXES[first_ocean..].iter().all(|a| a.group == Group::Ocean));
    assert_eq!(AXES[first_ocean].key, "ocean");
    assert!(AXES[0].group == Group::Faults && AXES[1..].iter().all(|a| a.group != Group::Faults));
}

#[test]
fn the_columns_are_the_ones_results_csv_has_always_had() {
    // Spelt out: results folders written by earlier versions keep resuming (the header must
    // match) and the Python side reads these names.
    assert_eq!(
        RUN_COLUMNS,
        [
            "id",
            "faults",
            "fault_time",
            "kappa_r",
            "theta_hat_fraction",
            "current_speed",
            "current_direction_deg",
            "f_max",
            "allocator",
            "law",
            "start_offset",
            "lost_rank"
        ]
    );
    assert_eq!(
        OCEAN_COLUMNS,
        [
            "ocean",
            "sensors",
            "sensor_seed",
            "wave_height_m",
            "wave_period_s",
            "wave_seed",
            "current_sigma_mps",
            "current_seed",
            "observer"
        ]
    );
}

#[test]
fn a_part_axis_has_one_value_column_and_its_levels_give_the_ocean_a_value_under_its_own_key() {
    let c = Ctx { key: "", dir: Path::new("."), duration: 1.0, fault_sets: &[], fault_times: &[] };
    let candidates = [
        toml::Value::Integer(1),
        toml::Value::Float(0.5),
        toml::Value::String("noisy".into()),
        toml::Value::String("kf".into()),
    ];
    for a in AXES {
        let values = a.columns.iter().filter(|c| matches!(c.cell, Cell::Value)).count();
        if a.part.is_none() {
            assert_eq!(values, 0, "{}", a.key);
            continue;
        }
        assert!(values == 1 && a.columns.len() == 1 && a.group == Group::Ocean, "{}", a.key);
        // A value this axis accepts (as the campaign file's parser gives it its key).
        let levels = candidates
            .iter()
            .find_map(|v| {
                (a.parse)(&Ctx { key: a.key, ..c }, &[Spanned::new(0..0, v.clone())]).ok()
            })
            .unwrap_or_else(|| panic!("{}", a.key));
        let mut p = Point::new(1.0, 0.1);
        levels[0].apply(&mut p);
        let mut want = ocean::Overrides::default();
        want.set(
            a.key,
            p.overrides.get(a.key).cloned().unwrap_or_else(|| {
                panic!("{} sets no value under its key: {:?}", a.key, p.overrides)
            }),
        );
        assert_eq!(p.overrides, want, "{} sets only its own key", a.key);
    }
}

#[test]
fn every_default_is_a_value_its_own_axis_accepts() {
    let dir = Path::new(".");
    let c = Ctx { key: "", dir, duration: 1.0, fault_sets: &[], fault_times: &[] };
    for a in AXES.iter().filter(|a| a.default.is_some()) {
        let levels = (a.parse)(&c, &[Spanned::new(0..0, (a.default.unwrap())())])
            .unwrap_or_else(|e| panic!("{}: {e:?}", a.key));
        assert_eq!(levels.len(), 1, "{}", a.key);
    }
}
