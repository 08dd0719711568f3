//! The closed loop as SSP 1.0 XML: `SystemStructure.ssd` and one `.ssv` parameter set per
//! (run, component), from the model descriptions.
//!
//! The importers' SSP readers decide the shape (docs/cosim.md, "SSP"):
//! - parameter bindings sit on the components (libcosim and Ecos ignore the system's);
//! - every set is a whole run, named alike on both components: Ecos applies the one set
//!   `init(parameter_set=...)` names, libcosim the first binding of each component, so sets do not
//!   stack, and the first is the paper's default run (no fault, region control);
//! - connectors are declared only for connected variables (fmpy looks for a connection of every
//!   input connector) and carry their type (libcosim and Ecos read it from the connector);
//! - the prefixes are `ssd:`, `ssc:`, `ssv:` (libcosim matches the qualified names literally).

use super::description::{Description, UnitDef};
use crate::docs::Listed;
use crate::Result;

pub const NAME: &str = "OdinClosedLoop";

/// One FMU of the system: the element's name and the FMU's file stem in `target/fmu/`.
pub struct Component {
    pub name: &'static str,
    pub fmu: &'static str,
}

impl Component {
    /// Where the FMU is in the package.
    pub fn source(&self) -> String {
        format!("resources/{}.fmu", self.fmu)
    }
}

/// The FMI 2.0 FMUs (libcosim has no FMI 3.0), in the order of [`files`]' descriptions; each
/// structure holds some of them ([`Structure::components`]), the package all.
pub const COMPONENTS: [Component; 3] = [
    Component { name: "plant", fmu: "OdinPlant" },
    Component { name: "controller", fmu: "OdinRegionController" },
    Component { name: "navigation", fmu: "OdinNavigation" },
];

/// One connection of arrays: every element of `from` (an output) feeds the element of `to` (an
/// input) of the same index; the arrays must have the same length, type and units.
pub struct Link {
    pub from: (&'static str, &'static str),
    pub to: (&'static str, &'static str),
}

/// The wiring: the plant's state to the controller, the controller's thrust to the plant, and the
/// plant's fault schedule to the controller's health input (the paper's controller knows at once
/// which thrusters failed).
pub const LINKS: [Link; 4] = [
    Link { from: ("plant", "eta"), to: ("controller", "eta") },
    Link { from: ("plant", "nu"), to: ("controller", "nu") },
    Link { from: ("controller", "F_th"), to: ("plant", "F_th") },
    Link { from: ("plant", "reported_health"), to: ("controller", "thruster_health") },
];

/// The same loop closed through the plant's sensors (docs/ocean.md, "Sensors"): the controller is
/// given what they measure, not the true state.
pub const NOISY_LINKS: [Link; 4] = [
    Link { from: ("plant", "eta_measured"), to: ("controller", "eta") },
    Link { from: ("plant", "nu_measured"), to: ("controller", "nu") },
    Link { from: ("controller", "F_th"), to: ("plant", "F_th") },
    Link { from: ("plant", "reported_health"), to: ("controller", "thruster_health") },
];

/// The loop through the navigation observer (docs/navigation.md, "As an FMU"), as `odin-sim
/// --observer wave_filter` wires it (sim/src/master.rs): the plant's readings and their counts
/// go to the observer, with the thrust the plant is given (the controller's F_th: the plant has
/// no output of the force it delivers, and the master tells its Navigator the command too) and
/// the health it applies; the observer's estimate goes to the controller.
pub const OBSERVER_LINKS: [Link; 9] = [
    Link { from: ("plant", "eta_measured"), to: ("navigation", "eta_measured") },
    Link { from: ("plant", "nu_measured"), to: ("navigation", "nu_measured") },
    Link { from: ("plant", "sensor_count"), to: ("navigation", "sensor_count") },
    Link { from: ("controller", "F_th"), to: ("navigation", "F_th") },
    Link { from: ("plant", "reported_health"), to: ("navigation", "thruster_health") },
    Link { from: ("navigation", "eta_hat"), to: ("controller", "eta") },
    Link { from: ("navigation", "nu_hat"), to: ("controller", "nu") },
    Link { from: ("controller", "F_th"), to: ("plant", "F_th") },
    Link { from: ("plant", "reported_health"), to: ("controller", "thruster_health") },
];

/// The harbour's sea (scenarios/harbour.toml's `[waves]`), on the plant FMU's parameters; the
/// FMU's defaults of the other wave parameters (gamma 3.3, 100 components, surface at z = -2.4)
/// are a scenario file's.
const HARBOUR_SEA: [(&str, Value); 6] = [
    ("wave_model", Value::Integer(1)),
    ("wave_seed", Value::Integer(3)),
    ("wave_height", Value::Real(0.3)),
    ("wave_period", Value::Real(4.0)),
    ("wave_direction", Value::Real(0.5)),
    ("wave_spreading", Value::Real(0.2)),
];

/// What `odin-sim --observer wave_filter` computes for [`HARBOUR_SEA`] (sim/src/navigate.rs):
/// `observer_config`'s wave model (`WaveModel::from_sea` of the plant's JONSWAP spectrum at the
/// path's mean depth; one ω₀ for the three axes, σ north, east, down) and `controller_kappa` of
/// region control's 0.25 (κ_r − 1.25 ‖σ/ω₀‖), in round-trip digits: they need the plant's
/// spectrum, which xtask does not link. tests/test_ssp.py recomputes them from the spectrum, and
/// the runs of this structure are compared with odin-sim's.
const SEA_WAVE_OMEGA0: f64 = 1.576195939168254;
const SEA_WAVE_SIGMA: [f64; 3] = [0.06836566973376428, 0.03953609699063766, 0.07897447539173173];
const SEA_REGION_KAPPA: f64 = 0.16142695888492814;

/// `sim::navigate::SEA_TUNING_LAW1`, the tuning odin-sim gives law 1 with the wave filter in a
/// sea, on the controller FMU's parameters.
const SEA_TUNING_LAW1: [(&str, Value); 10] = [
    ("fade_band", Value::Real(0.1)),
    ("K_v[1]", Value::Real(200.0)),
    ("K_v[2]", Value::Real(200.0)),
    ("K_v[3]", Value::Real(200.0)),
    ("K_v[4]", Value::Real(1.1)),
    ("K_v[5]", Value::Real(1.1)),
    ("K_v[6]", Value::Real(1.1)),
    ("disturbance_gain[1]", Value::Real(150.0)),
    ("disturbance_gain[2]", Value::Real(150.0)),
    ("disturbance_gain[3]", Value::Real(150.0)),
];

/// The observer in wave_filter mode with the sea's wave model; its sensor noise is copied from
/// the plant's description ([`observer_noise`]).
const SEA_OBSERVER: [(&str, Value); 5] = [
    ("observer", Value::Integer(2)),
    ("wave_omega0", Value::Real(SEA_WAVE_OMEGA0)),
    ("wave_sigma[1]", Value::Real(SEA_WAVE_SIGMA[0])),
    ("wave_sigma[2]", Value::Real(SEA_WAVE_SIGMA[1])),
    ("wave_sigma[3]", Value::Real(SEA_WAVE_SIGMA[2])),
];

/// The plant parameters of the observer's runs: the noisy sensors (seed 1) and the sea.
const OBSERVER_PLANT: [(&str, Value); 8] = [
    ("sensors_model", Value::Integer(1)),
    ("sensors_seed", Value::Integer(1)),
    HARBOUR_SEA[0],
    HARBOUR_SEA[1],
    HARBOUR_SEA[2],
    HARBOUR_SEA[3],
    HARBOUR_SEA[4],
    HARBOUR_SEA[5],
];

/// One system structure of the package: an SSP parameter set cannot rewire a system, so a loop
/// wired differently is a second `.ssd` beside the default `SystemStructure.ssd`, with sets of its own.
pub struct Structure {
    /// The `.ssd` file's name in the package.
    pub ssd: &'static str,
    /// The system's name.
    pub name: &'static str,
    pub description: &'static str,
    /// The components it holds, in [`COMPONENTS`]' order.
    pub components: &'static [&'static str],
    pub links: &'static [Link],
    /// Prefix of its parameter sets' names (the default structure's have none).
    pub prefix: &'static str,
    /// Plant parameters every one of its sets adds.
    pub plant: &'static [(&'static str, Value)],
    /// Controller parameters every one of its sets adds, after `law` and `allocator`.
    pub controller: &'static [(&'static str, Value)],
    /// The observer's parameters every one of its sets gives, after the plant's sensor noise
    /// (with a `navigation` component only).
    pub navigation: &'static [(&'static str, Value)],
    /// The κ_r region control gives the controller; None: the controller's `kappa_r` start.
    pub region_kappa: Option<f64>,
    /// Whether its runs include case 2 with each other allocator.
    pub allocators: bool,
    /// Its runs' one law; None: each law the controller declares.
    pub law: Option<i32>,
}

/// The default structure first (the one an importer reads from the `.ssp`), then the loop through
/// the noisy sensors with `sensors_seed` 1 and law 1 (what `sensors = "noisy"`, `sensor_seed = 1`
/// does in a scenario file run with `--law 1`), then that loop in the harbour's sea through the
/// observer (what the same file with the harbour's `[waves]` does with `--law 1 --observer
/// wave_filter`).
pub const STRUCTURES: [Structure; 3] = [
    Structure {
        ssd: "SystemStructure.ssd",
        name: NAME,
        description: "ODIN's closed loop: the rapier plant and the adaptive region controller (FMI 2.0), at the paper's 0.01 s step; one parameter set per run (docs/cosim.md, SSP)",
        components: &["plant", "controller"],
        links: &LINKS,
        prefix: "",
        plant: &[],
        controller: &[],
        navigation: &[],
        region_kappa: None,
        allocators: true,
        law: None,
    },
    Structure {
        ssd: "SystemStructureNoisySensors.ssd",
        name: "OdinClosedLoopNoisySensors",
        description: "ODIN's closed loop through the plant's noisy sensors: the controller (the robust region law) is given eta_measured and nu_measured (sensors_model = 1, sensors_seed = 1); one parameter set per run (docs/cosim.md, SSP)",
        components: &["plant", "controller"],
        links: &NOISY_LINKS,
        prefix: "noisy_",
        plant: &[("sensors_model", Value::Integer(1)), ("sensors_seed", Value::Integer(1))],
        controller: &[],
        navigation: &[],
        region_kappa: None,
        allocators: false,
        // The paper's law integrates the sensors' noise and diverges (docs/results.md, "Under
        // sensor noise"): these runs use the robust region law.
        law: Some(1),
    },
    Structure {
        ssd: "SystemStructureObserver.ssd",
        name: "OdinClosedLoopObserver",
        description: "ODIN's closed loop through the navigation observer in a sea: the plant's noisy sensors (sensors_seed = 1) and the harbour's waves feed OdinNavigation (wave_filter), whose estimate eta_hat, nu_hat the controller (the robust region law with odin-sim's sea tuning and region margin) is given; one parameter set per run (docs/cosim.md, SSP)",
        components: &["plant", "controller", "navigation"],
        links: &OBSERVER_LINKS,
        prefix: "observer_",
        plant: &OBSERVER_PLANT,
        controller: &SEA_TUNING_LAW1,
        navigation: &SEA_OBSERVER,
        // The region the controller aims for; odin-sim scores the run against 0.25.
        region_kappa: Some(SEA_REGION_KAPPA),
        allocators: false,
        // Law 1 with the wave filter, as odin-sim's sea tuning is for.
        law: Some(1),
    },
];

/// Conventional tracking: region control with a region so small that it is tracking
/// (docs/scenario.md; region control's kappa_r is the controller's default).
pub const CONVENTIONAL_KAPPA_R: f64 = 0.001;
/// The paper's case 2 (docs/scenario.md): thrusters 1 and 5 fail completely at 120 s.
pub const FAULT_TIME: f64 = 120.0;
pub const FAULT_THRUSTERS: [usize; 2] = [1, 5];

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
}

/// A whole run: the values it gives each component's parameters.
#[derive(Debug, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub description: String,
    pub values: Vec<(&'static str, String, Value)>,
}

fn component<'a>(descriptions: &[&'a Description], name: &str) -> Result<&'a Description> {
    let i = COMPONENTS
        .iter()
        .position(|c| c.name == name)
        .ok_or_else(|| format!("no component {name}"))?;
    descriptions.get(i).copied().ok_or_else(|| format!("no model description for component {name}"))
}

/// The integer range a description declares for `name` (its min..=max).
fn integer_range(d: &Description, name: &str) -> Result<std::ops::RangeInclusive<i32>> {
    let v = d.variable(name)?;
    let bound = |s: &str, what| {
        s.parse::<i32>()
            .map_err(|_| format!("{}: {name} declares no integer {what} ({s:?})", d.model_name))
    };
    Ok(bound(&v.min, "min")?..=bound(&v.max, "max")?)
}

/// The runs: the paper's two cases × region / conventional control with each law, and case 2
/// with region control and each other allocator. The laws and allocators are those the
/// controller's description declares (`law`, `allocator`: min..=max); region control's kappa_r is
/// its default (`kappa_r`'s start).
pub fn parameter_sets(
    descriptions: &[&Description], structure: &Structure,
) -> Result<Vec<ParameterSet>> {
    let plant = component(descriptions, "plant")?;
    let controller = component(descriptions, "controller")?;
    let kappa = controller.variable("kappa_r")?;
    let default_region: f64 = kappa.start.parse().map_err(|_| {
        format!("{}: kappa_r has no Real start ({:?})", controller.model_name, kappa.start)
    })?;
    let region = structure.region_kappa.unwrap_or(default_region);
    let observer = match structure.components.contains(&"navigation") {
        true => observer_noise(plant)?
            .into_iter()
            .chain(structure.navigation.iter().map(|(n, v)| (n.to_string(), *v)))
            .collect(),
        false => Vec::new(),
    };
    let thrusters = plant.array("fault_health")?.len();
    let laws = integer_range(controller, "law")?;
    let allocators = integer_range(controller, "allocator")?;

    let mut runs = Vec::new();
    let chosen = match structure.law {
        Some(law) if laws.contains(&law) => law..=law,
        Some(law) => {
            return Err(format!(
                "{}: law {law} is outside the controller's law range {}..={}",
                structure.ssd,
                laws.start(),
                laws.end()
            ))
        }
        None => laws.clone(),
    };
    for law in chosen {
        for fault in [false, true] {
            for (kind, kappa_r) in [("region", region), ("conventional", CONVENTIONAL_KAPPA_R)] {
                runs.push((fault, kind, kappa_r, law, *allocators.start()));
            }
        }
    }
    if structure.allocators {
        for allocator in allocators.clone().skip(1) {
            runs.push((true, "region", region, *laws.start(), allocator));
        }
    }

    let mut sets = Vec::new();
    for (fault, kind, kappa_r, law, allocator) in runs {
        let case = if fault { "fault" } else { "no_fault" };
        let mut name = format!("{}{case}_{kind}", structure.prefix);
        if law != *laws.start() {
            name += &format!("_law{law}");
        }
        if allocator != *allocators.start() {
            name += &format!("_allocator{allocator}");
        }
        let failed: Vec<String> = FAULT_THRUSTERS.iter().map(|t| t.to_string()).collect();
        let what = if fault {
            format!("thrusters {} fail at {FAULT_TIME} s", failed.join(" and "))
        } else {
            "no fault".into()
        };
        let description = format!("{what}; {kind} control (kappa_r = {kappa_r}), law {law}, allocator {allocator}; the controller follows its built-in path");
        let mut values = vec![
            ("plant", "fault_time".to_string(), Value::Real(if fault { FAULT_TIME } else { 0.0 })),
            // The controller's eta_d inputs are not connected: it follows its own copy of the path.
            ("controller", "reference".to_string(), Value::Integer(1)),
            ("controller", "kappa_r".to_string(), Value::Real(kappa_r)),
            ("controller", "law".to_string(), Value::Integer(law)),
            ("controller", "allocator".to_string(), Value::Integer(allocator)),
        ];
        for i in 1..=thrusters {
            let health = if fault && FAULT_THRUSTERS.contains(&i) { 0.0 } else { 1.0 };
            values.insert(i, ("plant", format!("fault_health[{i}]"), Value::Real(health)));
        }
        for (k, (name, value)) in structure.plant.iter().enumerate() {
            values.insert(thrusters + 1 + k, ("plant", name.to_string(), *value));
        }
        values.extend(structure.controller.iter().map(|(n, v)| ("controller", n.to_string(), *v)));
        values.extend(observer.iter().map(|(n, v)| ("navigation", n.clone(), *v)));
        sets.push(ParameterSet { name, description, values });
    }
    for set in &sets {
        for (c, name, value) in &set.values {
            check_parameter(component(descriptions, c)?, name, *value)
                .map_err(|e| format!("parameter set {}: {c}.{e}", set.name))?;
        }
    }
    Ok(sets)
}

/// What the observer is told of the sensors, from the plant's description: each group's σ
/// (`sensor_sigma[1..5]`, the same groups in the same order) and the gyro's rate and bias walk
/// (the angular-rate group, `sensor_rate[5]`, `sensor_bias_walk[5]`), as odin-sim's
/// `observer_config` takes them from the plant's sensors.
fn observer_noise(plant: &Description) -> Result<Vec<(String, Value)>> {
    let start = |v: &Listed| {
        v.start.parse::<f64>().map(Value::Real).map_err(|_| {
            format!("{}: {} has no Real start ({:?})", plant.model_name, v.name, v.start)
        })
    };
    let sigma = plant.array("sensor_sigma")?;
    let mut out = Vec::new();
    for (i, v) in sigma.iter().enumerate() {
        out.push((format!("sensor_sigma[{}]", i + 1), start(v)?));
    }
    let gyro = sigma.len();
    out.push(("gyro_rate".into(), start(plant.variable(&format!("sensor_rate[{gyro}]"))?)?));
    out.push((
        "gyro_bias_walk".into(),
        start(plant.variable(&format!("sensor_bias_walk[{gyro}]"))?)?,
    ));
    Ok(out)
}

/// `value` suits the variable `name`: a parameter of that type, within its declared range.
fn check_parameter(d: &Description, name: &str, value: Value) -> Result<()> {
    let v =
        d.variable(name).map_err(|_| format!("{name}: {} has no such variable", d.model_name))?;
    if v.causality != "parameter" {
        return Err(format!("{name}: is a {} of {}, not a parameter", v.causality, d.model_name));
    }
    let (kind, x) = match value {
        Value::Real(x) => ("Real", x),
        Value::Integer(i) => ("Integer", f64::from(i)),
    };
    if v.kind != kind {
        return Err(format!("{name}: is a {} of {}, the set gives a {kind}", v.kind, d.model_name));
    }
    let min = v.min.parse::<f64>().unwrap_or(f64::NEG_INFINITY);
    let max = v.max.parse::<f64>().unwrap_or(f64::INFINITY);
    if !(min..=max).contains(&x) {
        return Err(format!("{name}: {x} is outside [{}, {}]", v.min, v.max));
    }
    Ok(())
}

/// One connector: a variable some link connects.
struct Connector<'a> {
    variable: &'a Listed,
    kind: &'static str,
}

/// The connections (element, connector, element, connector) and each component's connectors in
/// its description's order.
#[allow(clippy::type_complexity)]
fn wiring<'a>(
    descriptions: &[&'a Description], structure: &Structure,
) -> Result<(Vec<(&'static str, String, &'static str, String)>, Vec<Vec<Connector<'a>>>)> {
    let mut connections = Vec::new();
    let mut connectors: Vec<Vec<Connector>> = COMPONENTS.iter().map(|_| Vec::new()).collect();
    for link in structure.links {
        let (fc, fb) = link.from;
        let (tc, tb) = link.to;
        if let Some(c) = [fc, tc].into_iter().find(|c| !structure.components.contains(c)) {
            return Err(format!(
                "{}: a link names component {c}, which the structure does not hold",
                structure.ssd
            ));
        }
        let from = component(descriptions, fc)?.array(fb)?;
        let to = component(descriptions, tc)?.array(tb)?;
        if from.len() != to.len() {
            return Err(format!(
                "{fc}.{fb} has {} elements, {tc}.{tb} has {}",
                from.len(),
                to.len()
            ));
        }
        for (a, b) in from.iter().zip(&to) {
            let what = format!("{fc}.{} -> {tc}.{}", a.name, b.name);
            if a.causality != "output" || b.causality != "input" {
                return Err(format!(
                    "{what}: an output must feed an input, not {} -> {}",
                    a.causality, b.causality
                ));
            }
            if a.kind != b.kind {
                return Err(format!("{what}: {} -> {}", a.kind, b.kind));
            }
            if a.unit != b.unit {
                return Err(format!(
                    "{what}: unit {:?} -> {:?} (an SSP connection would convert)",
                    a.unit, b.unit
                ));
            }
            connections.push((fc, a.name.clone(), tc, b.name.clone()));
            for (c, v, kind) in [(fc, *a, "output"), (tc, *b, "input")] {
                let list = &mut connectors
                    [COMPONENTS.iter().position(|x| x.name == c).expect("a component")];
                if !list.iter().any(|k| k.variable.name == v.name) {
                    list.push(Connector { variable: v, kind });
                }
            }
        }
    }
    for (list, d) in connectors.iter_mut().zip(descriptions) {
        list.sort_by_key(|k| d.variables.iter().position(|v| v.name == k.variable.name));
    }
    Ok((connections, connectors))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

const HEADER: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- Generated by `cargo xtask fmu` (xtask/src/ssp.rs) from the \
                      model descriptions of the FMUs; do not edit. -->\n";
const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// `resources/<set>.<component>.ssv`
pub fn ssv_path(set: &str, component: &str) -> String {
    format!("resources/{set}.{component}.ssv")
}

fn ssv(set: &ParameterSet, component: &str) -> String {
    let mut x = String::from(HEADER);
    x += &format!(
        "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" version=\"1.0\" name=\"{}\" description=\"{}: {}\">\n  <ssv:Parameters>\n",
        escape(&set.name),
        escape(component),
        escape(&set.description)
    );
    for (c, name, value) in &set.values {
        if *c != component {
            continue;
        }
        let typed = match value {
            Value::Real(v) => format!("<ssv:Real value=\"{v}\"/>"),
            Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
        };
        x += &format!("    <ssv:Parameter name=\"{}\">{typed}</ssv:Parameter>\n", escape(name));
    }
    x += "  </ssv:Parameters>\n</ssv:ParameterSet>\n";
    x
}

/// The units the connectors use, each defined once (the FMUs must agree on a name's meaning).
fn units<'a>(
    descriptions: &[&'a Description], connectors: &[Vec<Connector>],
) -> Result<Vec<&'a UnitDef>> {
    let mut out: Vec<&UnitDef> = Vec::new();
    for (list, d) in connectors.iter().zip(descriptions) {
        for k in list.iter().filter(|k| !k.variable.unit.is_empty()) {
            let u = d.unit(&k.variable.unit)?;
            match out.iter().find(|o| o.name == u.name) {
                Some(o) if o.base != u.base => {
                    return Err(format!(
                        "unit {} is defined differently by the FMUs ({:?} and {:?})",
                        u.name, o.base, u.base
                    ))
                }
                Some(_) => {}
                None => out.push(u),
            }
        }
    }
    Ok(out)
}

/// The default experiment the FMUs agree on: (start, stop, step).
fn experiment(descriptions: &[&Description]) -> Result<(String, String, String)> {
    let first = descriptions.first().ok_or("no model descriptions")?;
    let e = (first.start_time.clone(), first.stop_time.clone(), first.step_size.clone());
    for d in descriptions {
        if (d.start_time.as_str(), d.stop_time.as_str(), d.step_size.as_str())
            != (e.0.as_str(), e.1.as_str(), e.2.as_str())
        {
            return Err(format!(
                "{} and {} declare different default experiments",
                first.model_name, d.model_name
            ));
        }
        e.2.parse::<f64>().map_err(|_| {
            format!("{}: DefaultExperiment stepSize {:?} is not a number", d.model_name, e.2)
        })?;
    }
    Ok(e)
}

/// Whether the structure holds component `c`.
fn holds(structure: &Structure, c: &Component) -> bool {
    structure.components.contains(&c.name)
}

fn ssd(
    descriptions: &[&Description], structure: &Structure, sets: &[ParameterSet],
) -> Result<String> {
    let (connections, connectors) = wiring(descriptions, structure)?;
    let units = units(descriptions, &connectors)?;
    let members: Vec<&Description> = COMPONENTS
        .iter()
        .zip(descriptions)
        .filter(|(c, _)| holds(structure, c))
        .map(|(_, d)| *d)
        .collect();
    let (start, stop, step) = experiment(&members)?;
    let mut x = String::from(HEADER);
    x += &format!(
        "<ssd:SystemStructureDescription xmlns:ssd=\"{NS_SSD}\" xmlns:ssc=\"{NS_SSC}\" xmlns:osp=\"{NS_OSP}\" version=\"1.0\" name=\"{}\" \
         generationTool=\"odin-region xtask {}\" description=\"{}\">\n",
        structure.name,
        env!("CARGO_PKG_VERSION"),
        escape(structure.description)
    );
    x += &format!("  <ssd:System name=\"{}\">\n    <ssd:Elements>\n", structure.name);
    for ((c, list), d) in COMPONENTS
        .iter()
        .zip(&connectors)
        .zip(descriptions)
        .filter(|((c, _), _)| holds(structure, c))
    {
        x += &format!(
            "      <ssd:Component name=\"{}\" source=\"{}\" implementation=\"CoSimulation\" description=\"{}\">\n        <ssd:Connectors>\n",
            c.name,
            c.source(),
            escape(&d.model_name)
        );
        for k in list {
            let unit = if k.variable.unit.is_empty() {
                String::new()
            } else {
                format!(" unit=\"{}\"", escape(&k.variable.unit))
            };
            let typed = if k.variable.kind == "Real" {
                format!("<ssc:Real{unit}/>")
            } else {
                format!("<ssc:{}/>", k.variable.kind)
            };
            x += &format!(
                "          <ssd:Connector name=\"{}\" kind=\"{}\">{typed}</ssd:Connector>\n",
                escape(&k.variable.name),
                k.kind
            );
        }
        x += "        </ssd:Connectors>\n        <ssd:ParameterBindings>\n";
        for set in sets.iter().filter(|s| s.values.iter().any(|(vc, _, _)| *vc == c.name)) {
            x += &format!(
                "          <ssd:ParameterBinding source=\"{}\"/>\n",
                ssv_path(&set.name, c.name)
            );
        }
        x += "        </ssd:ParameterBindings>\n      </ssd:Component>\n";
    }
    x += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for (a, ac, b, bc) in &connections {
        x += &format!("      <ssd:Connection startElement=\"{a}\" startConnector=\"{}\" endElement=\"{b}\" endConnector=\"{}\"/>\n", escape(ac), escape(bc));
    }
    x += "    </ssd:Connections>\n  </ssd:System>\n  <ssd:Units>\n";
    for u in units {
        let base: String = u.base.iter().map(|(k, v)| format!(" {k}=\"{}\"", escape(v))).collect();
        x += &format!(
            "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{base}/></ssc:Unit>\n",
            escape(&u.name)
        );
    }
    x += "  </ssd:Units>\n";
    // libcosim takes its base step from this annotation (CosimExecution.from_ssp_file without a step).
    x += &format!(
        "  <ssd:DefaultExperiment startTime=\"{start}\" stopTime=\"{stop}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        \
         <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{step}\"/></osp:Algorithm>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n"
    );
    x += "</ssd:SystemStructureDescription>\n";
    Ok(x)
}

/// The package's XML files: (path in the package, text); each structure's `.ssd` before its sets,
/// `SystemStructure.ssd` first.
pub fn files(descriptions: &[&Description]) -> Result<Vec<(String, String)>> {
    if descriptions.len() != COMPONENTS.len() {
        return Err(format!(
            "{} model descriptions for {} components",
            descriptions.len(),
            COMPONENTS.len()
        ));
    }
    let mut files = Vec::new();
    for structure in &STRUCTURES {
        let sets = parameter_sets(descriptions, structure)?;
        files.push((structure.ssd.to_string(), ssd(descriptions, structure, &sets)?));
        for set in &sets {
            for c in &COMPONENTS {
                if set.values.iter().any(|(vc, _, _)| *vc == c.name) {
                    files.push((ssv_path(&set.name, c.name), ssv(set, c.name)));
                }
            }
        }
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ssp::description::tests::toy;

    fn var(name: &str, causality: &str, typed: &str) -> String {
        let variability = if causality == "parameter" { " variability=\"fixed\"" } else { "" };
        format!("<ScalarVariable name=\"{name}\" valueReference=\"0\" causality=\"{causality}\"{variability}>{typed}</ScalarVariable>\n")
    }

    fn array(base: &str, n: usize, causality: &str, typed: &str) -> String {
        (1..=n).map(|i| var(&format!("{base}[{i}]"), causality, typed)).collect()
    }

    /// The plant and controller as small descriptions with the variables the structure uses.
    fn plant() -> String {
        let vars = array("F_th", 8, "input", "<Real start=\"0\"/>")
            + &array("eta", 2, "output", "<Real unit=\"m\"/>")
            + &array("nu", 2, "output", "<Real/>")
            + &var("fault_time", "parameter", "<Real start=\"0\" unit=\"s\"/>")
            + &array("fault_health", 8, "parameter", "<Real start=\"1\" min=\"0\" max=\"1\"/>")
            + &array("reported_health", 8, "output", "<Real/>")
            + &array("eta_measured", 2, "output", "<Real unit=\"m\"/>")
            + &array("nu_measured", 2, "output", "<Real/>")
            + &var("sensors_model", "parameter", "<Integer start=\"0\" min=\"0\" max=\"1\"/>")
            + &var("sensors_seed", "parameter", "<Integer start=\"0\"/>")
            + &array("sensor_count", 5, "output", "<Integer/>")
            + &array("sensor_sigma", 5, "parameter", "<Real start=\"0.5\" min=\"0\"/>")
            + &array("sensor_rate", 5, "parameter", "<Real start=\"200.0\"/>")
            + &array("sensor_bias_walk", 5, "parameter", "<Real start=\"0.0001\"/>")
            + &var("wave_model", "parameter", "<Integer start=\"0\" min=\"0\" max=\"1\"/>")
            + &var("wave_seed", "parameter", "<Integer start=\"0\"/>")
            + &["wave_height", "wave_period", "wave_direction", "wave_spreading"]
                .map(|n| var(n, "parameter", "<Real start=\"1\"/>"))
                .concat();
        toy("OdinPlant", &vars)
    }

    /// The observer with the variables the observer structure uses.
    fn navigation() -> String {
        let vars = array("eta_measured", 2, "input", "<Real start=\"0\" unit=\"m\"/>")
            + &array("nu_measured", 2, "input", "<Real start=\"0\"/>")
            + &array("sensor_count", 5, "input", "<Integer start=\"0\"/>")
            + &array("F_th", 8, "input", "<Real start=\"0\"/>")
            + &array("thruster_health", 8, "input", "<Real start=\"1\"/>")
            + &array("sensor_sigma", 5, "parameter", "<Real start=\"0.1\" min=\"0\"/>")
            + &["gyro_rate", "gyro_bias_walk", "wave_omega0"]
                .map(|n| var(n, "parameter", "<Real start=\"1\" min=\"0\"/>"))
                .concat()
            + &array("wave_sigma", 3, "parameter", "<Real start=\"0\" min=\"0\"/>")
            + &var("observer", "parameter", "<Integer start=\"2\" min=\"1\" max=\"2\"/>")
            + &array("eta_hat", 2, "output", "<Real unit=\"m\"/>")
            + &array("nu_hat", 2, "output", "<Real/>");
        toy("OdinNavigation", &vars)
    }

    fn controller() -> String {
        let vars = array("eta", 2, "input", "<Real start=\"0\" unit=\"m\"/>")
            + &array("nu", 2, "input", "<Real start=\"0\"/>")
            + &array("thruster_health", 8, "input", "<Real start=\"1\"/>")
            + &var("kappa_r", "parameter", "<Real start=\"0.25\" min=\"0\"/>")
            + &array("F_th", 8, "output", "<Real/>")
            + &var("reference", "parameter", "<Integer start=\"0\" min=\"0\" max=\"1\"/>")
            + &var("allocator", "parameter", "<Integer start=\"0\" min=\"0\" max=\"3\"/>")
            + &var("law", "parameter", "<Integer start=\"0\" min=\"0\" max=\"1\"/>")
            + &var("fade_band", "parameter", "<Real start=\"0.02\" min=\"0\"/>")
            + &array("K_v", 6, "parameter", "<Real start=\"1.08\" min=\"0\"/>")
            + &array("disturbance_gain", 3, "parameter", "<Real start=\"300\" min=\"0\"/>");
        toy("OdinRegionController", &vars)
    }

    fn generate(plant: &str, controller: &str) -> Result<Vec<(String, String)>> {
        generate3(plant, controller, &navigation())
    }

    fn generate3(plant: &str, controller: &str, navigation: &str) -> Result<Vec<(String, String)>> {
        let (p, c, n) = (
            Description::parse(plant)?,
            Description::parse(controller)?,
            Description::parse(navigation)?,
        );
        files(&[&p, &c, &n])
    }

    fn file<'a>(files: &'a [(String, String)], name: &str) -> &'a str {
        &files.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("no {name}")).1
    }

    #[test]
    fn the_loop_is_wired_from_the_descriptions() {
        let files = generate(&plant(), &controller()).unwrap();
        let ssd = file(&files, "SystemStructure.ssd");
        assert_eq!(files[0].0, "SystemStructure.ssd");
        // 2 + 2 + 8 + 8 connections, each element to the element of the same index.
        assert_eq!(ssd.matches("<ssd:Connection ").count(), 20);
        assert!(ssd.contains(r#"<ssd:Connection startElement="plant" startConnector="eta[2]" endElement="controller" endConnector="eta[2]"/>"#));
        assert!(ssd.contains(r#"<ssd:Connection startElement="controller" startConnector="F_th[8]" endElement="plant" endConnector="F_th[8]"/>"#));
        assert!(ssd.contains(r#"<ssd:Connection startElement="plant" startConnector="reported_health[5]" endElement="controller" endConnector="thruster_health[5]"/>"#));
        // Connectors: the connected variables only, typed, with their units (defined once).
        assert!(ssd.contains(
            r#"<ssd:Connector name="eta[1]" kind="output"><ssc:Real unit="m"/></ssd:Connector>"#
        ));
        assert!(ssd.contains(
            r#"<ssd:Connector name="eta[1]" kind="input"><ssc:Real unit="m"/></ssd:Connector>"#
        ));
        assert!(
            ssd.contains(r#"<ssd:Connector name="nu[1]" kind="input"><ssc:Real/></ssd:Connector>"#)
        );
        assert!(!ssd.contains(r#"name="fault_time""#) && !ssd.contains(r#"name="kappa_r""#));
        assert_eq!(ssd.matches("<ssc:Unit ").count(), 1);
        assert!(ssd.contains(r#"<ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>"#));
        assert!(
            ssd.contains(r#"<ssd:DefaultExperiment startTime="0.0" stopTime="300.0">"#)
                && ssd.contains(r#"baseStepSize="0.01""#)
        );
        // Runs: 2 cases x 2 controllers x laws 0, 1, then case 2 with allocators 1..3; each on both.
        let sets: Vec<&str> = ssd.matches("<ssd:ParameterBinding source=\"resources/").collect();
        assert_eq!(sets.len(), 2 * 11);
        // Then the noisy-sensor structure: its .ssd and 4 sets (law 1 only, no allocator runs) on
        // both, and the observer's: its .ssd and 4 sets on its three components.
        assert_eq!(files.len(), 1 + 2 * 11 + 1 + 2 * 4 + 1 + 3 * 4);
        // The observer is not a component of the structures without it.
        assert!(
            !ssd.contains("navigation")
                && !file(&files, "SystemStructureNoisySensors.ssd").contains("navigation")
        );
        let first = ssd.find("ParameterBinding source=").unwrap();
        assert!(
            ssd[first..]
                .starts_with("ParameterBinding source=\"resources/no_fault_region.plant.ssv\""),
            "libcosim's default is the first"
        );
        for name in [
            "no_fault_conventional",
            "fault_region",
            "fault_conventional_law1",
            "fault_region_allocator3",
        ] {
            file(&files, &ssv_path(name, "plant"));
            file(&files, &ssv_path(name, "controller"));
        }
        let fault = file(&files, "resources/fault_region.plant.ssv");
        assert!(fault.contains(r#"name="fault_region""#));
        assert!(fault.contains(
            r#"<ssv:Parameter name="fault_time"><ssv:Real value="120"/></ssv:Parameter>"#
        ));
        assert!(fault.contains(
            r#"<ssv:Parameter name="fault_health[1]"><ssv:Real value="0"/></ssv:Parameter>"#
        ));
        assert!(fault.contains(
            r#"<ssv:Parameter name="fault_health[2]"><ssv:Real value="1"/></ssv:Parameter>"#
        ));
        assert!(fault.contains(
            r#"<ssv:Parameter name="fault_health[5]"><ssv:Real value="0"/></ssv:Parameter>"#
        ));
        let conv = file(&files, "resources/fault_conventional_law1.controller.ssv");
        for p in [
            r#"<ssv:Parameter name="reference"><ssv:Integer value="1"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="kappa_r"><ssv:Real value="0.001"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="law"><ssv:Integer value="1"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="allocator"><ssv:Integer value="0"/></ssv:Parameter>"#,
        ] {
            assert!(conv.contains(p), "{p} in\n{conv}");
        }
        // Generated twice, the same bytes.
        assert_eq!(generate(&plant(), &controller()).unwrap(), files);
    }

    #[test]
    fn the_noisy_structure_feeds_the_measured_state_and_switches_the_sensors_on() {
        let files = generate(&plant(), &controller()).unwrap();
        let ssd = file(&files, "SystemStructureNoisySensors.ssd");
        assert!(ssd.contains(r#"name="OdinClosedLoopNoisySensors""#));
        assert_eq!(ssd.matches("<ssd:Connection ").count(), 20);
        for i in 1..=2 {
            assert!(ssd.contains(&format!(r#"<ssd:Connection startElement="plant" startConnector="eta_measured[{i}]" endElement="controller" endConnector="eta[{i}]"/>"#)));
            assert!(ssd.contains(&format!(r#"<ssd:Connection startElement="plant" startConnector="nu_measured[{i}]" endElement="controller" endConnector="nu[{i}]"/>"#)));
        }
        // The true state is not connected in this structure.
        assert!(
            !ssd.contains(r#"startConnector="eta[1]""#)
                && !ssd.contains(r#"<ssd:Connector name="eta[1]" kind="output">"#)
        );
        let first = ssd.find("ParameterBinding source=").unwrap();
        assert!(ssd[first..].starts_with(
            "ParameterBinding source=\"resources/noisy_no_fault_region_law1.plant.ssv\""
        ));
        assert!(!ssd.contains("allocator1"));
        assert_eq!(ssd.matches("<ssd:ParameterBinding ").count(), 2 * 4);
        assert!(file(&files, "resources/noisy_fault_conventional_law1.controller.ssv")
            .contains(r#"<ssv:Parameter name="law"><ssv:Integer value="1"/></ssv:Parameter>"#));
        let plant_set = file(&files, "resources/noisy_fault_region_law1.plant.ssv");
        assert!(plant_set.contains(
            r#"<ssv:Parameter name="sensors_model"><ssv:Integer value="1"/></ssv:Parameter>"#
        ));
        assert!(plant_set.contains(
            r#"<ssv:Parameter name="sensors_seed"><ssv:Integer value="1"/></ssv:Parameter>"#
        ));
        assert!(plant_set.contains(
            r#"<ssv:Parameter name="fault_time"><ssv:Real value="120"/></ssv:Parameter>"#
        ));
        // The default structure's sets leave the sensors alone.
        assert!(!file(&files, "resources/fault_region.plant.ssv").contains("sensors_model"));
        // A plant without measured outputs cannot have this structure: refused by name.
        let e = generate(&plant().replace("eta_measured", "eta_m"), &controller()).unwrap_err();
        assert!(e.contains("no variable eta_measured"), "{e}");
    }

    #[test]
    fn the_observer_structure_puts_the_observer_between_the_sensors_and_the_controller() {
        let files = generate(&plant(), &controller()).unwrap();
        let ssd = file(&files, "SystemStructureObserver.ssd");
        assert!(ssd
            .contains(r#"<ssd:Component name="navigation" source="resources/OdinNavigation.fmu""#));
        // 2 + 2 readings, 5 counts, 8 + 8 thrust and health to the observer; 2 + 2 estimate to the
        // controller; 8 + 8 thrust to the plant and health to the controller.
        assert_eq!(ssd.matches("<ssd:Connection ").count(), 2 + 2 + 5 + 8 + 8 + 2 + 2 + 8 + 8);
        for (from, to) in [
            (
                "plant\" startConnector=\"eta_measured[2]",
                "navigation\" endConnector=\"eta_measured[2]",
            ),
            (
                "plant\" startConnector=\"sensor_count[5]",
                "navigation\" endConnector=\"sensor_count[5]",
            ),
            ("controller\" startConnector=\"F_th[8]", "navigation\" endConnector=\"F_th[8]"),
            (
                "plant\" startConnector=\"reported_health[3]",
                "navigation\" endConnector=\"thruster_health[3]",
            ),
            ("navigation\" startConnector=\"eta_hat[1]", "controller\" endConnector=\"eta[1]"),
            ("navigation\" startConnector=\"nu_hat[2]", "controller\" endConnector=\"nu[2]"),
        ] {
            assert!(
                ssd.contains(&format!("startElement=\"{from}\" endElement=\"{to}\"")),
                "{from} -> {to}"
            );
        }
        assert!(ssd.contains(
            r#"<ssd:Connector name="sensor_count[1]" kind="input"><ssc:Integer/></ssd:Connector>"#
        ));
        // The plant's state reaches the controller only through the observer.
        assert!(!ssd.contains(
            r#"startElement="plant" startConnector="eta_measured[1]" endElement="controller""#
        ));
        let first = ssd.find("ParameterBinding source=").unwrap();
        assert!(ssd[first..].starts_with(
            "ParameterBinding source=\"resources/observer_no_fault_region_law1.plant.ssv\""
        ));
        assert_eq!(ssd.matches("<ssd:ParameterBinding ").count(), 3 * 4);
        // The observer is told the plant's sensors (the toy plant's sigma 0.5, its rate-gyro group
        // the fifth), the sea's wave model, wave_filter.
        let nav = file(&files, "resources/observer_fault_region_law1.navigation.ssv");
        for p in [
            r#"<ssv:Parameter name="sensor_sigma[5]"><ssv:Real value="0.5"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="gyro_rate"><ssv:Real value="200"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="gyro_bias_walk"><ssv:Real value="0.0001"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="observer"><ssv:Integer value="2"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="wave_sigma[3]"><ssv:Real value="0.07897447539173173"/></ssv:Parameter>"#,
        ] {
            assert!(nav.contains(p), "{p} in\n{nav}");
        }
        // Region control aims for the region shrunk by the wave margin; conventional keeps 0.001.
        let region = file(&files, "resources/observer_no_fault_region_law1.controller.ssv");
        assert!(region.contains(r#"<ssv:Parameter name="kappa_r"><ssv:Real value="0.16142695888492814"/></ssv:Parameter>"#));
        assert!(region
            .contains(r#"<ssv:Parameter name="K_v[1]"><ssv:Real value="200"/></ssv:Parameter>"#));
        assert!(region.contains(
            r#"<ssv:Parameter name="disturbance_gain[3]"><ssv:Real value="150"/></ssv:Parameter>"#
        ));
        assert!(file(&files, "resources/observer_no_fault_conventional_law1.controller.ssv")
            .contains(r#"<ssv:Real value="0.001"/>"#));
        let plant_set = file(&files, "resources/observer_no_fault_region_law1.plant.ssv");
        assert!(plant_set.contains(
            r#"<ssv:Parameter name="wave_model"><ssv:Integer value="1"/></ssv:Parameter>"#
        ));
        assert!(plant_set.contains(
            r#"<ssv:Parameter name="wave_height"><ssv:Real value="0.3"/></ssv:Parameter>"#
        ));
        // Refused by name: an observer without sensor counts, a plant without the gyro's rate.
        let e = generate3(&plant(), &controller(), &navigation().replace("sensor_count", "counts"))
            .unwrap_err();
        assert!(e.contains("OdinNavigation has no variable sensor_count"), "{e}");
        let e = generate(&plant().replace("sensor_rate[5]", "sensor_rate_gyro"), &controller())
            .unwrap_err();
        assert!(e.contains("no variable sensor_rate[5]"), "{e}");
    }

    #[test]
    fn region_control_is_the_controllers_default_kappa_r_and_no_fault_has_every_thruster() {
        let files =
            generate(&plant(), &controller().replace("start=\"0.25\"", "start=\"0.3\"")).unwrap();
        assert!(file(&files, "resources/no_fault_region.controller.ssv")
            .contains(r#"<ssv:Real value="0.3"/>"#));
        let healthy = file(&files, "resources/no_fault_region.plant.ssv");
        assert_eq!(healthy.matches(r#"<ssv:Real value="1"/>"#).count(), 8);
        assert!(healthy
            .contains(r#"<ssv:Parameter name="fault_time"><ssv:Real value="0"/></ssv:Parameter>"#));
    }

    #[test]
    fn a_wrong_description_is_refused_by_name() {
        let cases = [
            (plant().replace("reported_health", "health_out"), controller(), "no variable reported_health"),
            (
                plant(),
                controller().replace("name=\"eta[1]\" valueReference=\"0\" causality=\"input\"", "name=\"eta[1]\" valueReference=\"0\" causality=\"output\""),
                "plant.eta[1] -> controller.eta[1]: an output must feed an input",
            ),
            (plant(), controller().replace("<Real start=\"0\" unit=\"m\"/>", "<Real start=\"0\" unit=\"s\"/>"), "plant.eta[1] -> controller.eta[1]: unit \"m\" -> \"s\""),
            (plant().replace("name=\"nu[2]\"", "name=\"nu_x\""), controller(), "plant.nu has 1 elements, controller.nu has 2"),
            (
                plant(),
                controller().replace("name=\"F_th[3]\" valueReference=\"0\" causality=\"output\"><Real/>", "name=\"F_th[3]\" valueReference=\"0\" causality=\"output\"><Integer/>"),
                "controller.F_th[3] -> plant.F_th[3]: Integer -> Real",
            ),
            (
                plant(),
                controller().replace(
                    "name=\"law\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\"><Integer start=\"0\" min=\"0\" max=\"1\"/>",
                    "name=\"law\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\"><Integer start=\"0\"/>",
                ),
                "law declares no integer min",
            ),
            (
                plant(),
                controller()
                    .replace("name=\"kappa_r\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\"", "name=\"kappa_r\" valueReference=\"0\" causality=\"input\""),
                "controller.kappa_r: is a input of OdinRegionController, not a parameter",
            ),
            (plant().replace("min=\"0\" max=\"1\"", "min=\"0\" max=\"0.5\""), controller(), "parameter set no_fault_region: plant.fault_health[1]: 1 is outside [0, 0.5]"),
            (plant().replace("<Real start=\"0\" unit=\"s\"/>", "<Integer start=\"0\"/>"), controller(), "plant.fault_time: is a Integer of OdinPlant, the set gives a Real"),
            (plant(), controller().replace("stepSize=\"0.01\"", "stepSize=\"0.02\""), "OdinPlant and OdinRegionController declare different default experiments"),
        ];
        for (p, c, expected) in cases {
            let e = generate(&p, &c).unwrap_err();
            assert!(e.contains(expected), "expected {expected:?} in {e:?}");
        }
    }

    #[test]
    fn drift_check_the_checked_in_folder_holds_exactly_the_generated_files() {
        let dir = std::env::temp_dir().join(format!("xtask-ssp-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("resources")).unwrap();
        std::fs::write(dir.join("resources/gone.plant.ssv"), "old").unwrap();
        std::fs::write(dir.join("resources/OdinPlant.fmu"), "not ours to remove").unwrap();
        let files = generate(&plant(), &controller()).unwrap();
        crate::ssp::write_checked_in(&dir, &files).unwrap();
        assert!(!dir.join("resources/gone.plant.ssv").exists());
        assert!(dir.join("resources/OdinPlant.fmu").exists());
        for (name, text) in &files {
            assert_eq!(&std::fs::read_to_string(dir.join(name)).unwrap(), text, "{name}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
