//! `modelDescription.xml` from a model's [`ModelInfo`] and variable table. The output is
//! deterministic (no generation date) so that a checked-in copy can be compared byte for
//! byte.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use crate::{Causality, Initial, Model, Start, Unit, Variability, Variable};

/// A Real as the shortest text that reads back to the same f64 (xs:double spelling for the
/// non-finite values).
pub fn real_text(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "INF".into()
        } else {
            "-INF".into()
        }
    } else {
        format!("{x:?}")
    }
}

pub(crate) fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub(crate) fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// `initial` as the standard defaults it when the attribute is left out (FMI 2.0 table in
/// section 2.2.7); None where the attribute is not allowed (inputs, independent).
pub fn effective_initial(v: &Variable) -> Option<Initial> {
    if v.initial.is_some() {
        return v.initial;
    }
    match (v.causality, v.variability) {
        (Causality::Input | Causality::Independent, _) => None,
        (_, Variability::Constant) => Some(Initial::Exact),
        (Causality::Parameter, _) => Some(Initial::Exact),
        (Causality::CalculatedParameter | Causality::Output | Causality::Local, _) => Some(Initial::Calculated),
    }
}

pub(crate) type W = Writer<Vec<u8>>;

pub(crate) fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e)).expect("writing to a Vec cannot fail");
}

pub(crate) fn start(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e)).expect("writing to a Vec cannot fail");
}

pub(crate) fn end(w: &mut W, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name))).expect("writing to a Vec cannot fail");
}

pub(crate) fn unit(w: &mut W, u: &Unit) {
    start(w, "Unit", &[("name", u.name.to_string())]);
    let exps: Vec<(&str, String)> = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)].into_iter().filter(|(_, e)| *e != 0).map(|(k, e)| (k, e.to_string())).collect();
    empty(w, "BaseUnit", &exps);
    if let Some(d) = u.display {
        empty(w, "DisplayUnit", &[("name", d.name.to_string()), ("factor", real_text(d.factor))]);
    }
    end(w, "Unit");
}

fn variable(w: &mut W, v: &Variable, units: &[Unit]) {
    let mut attrs = vec![("name", v.name.clone()), ("valueReference", v.value_reference.to_string())];
    if !v.description.is_empty() {
        attrs.push(("description", v.description.clone()));
    }
    attrs.push(("causality", causality_name(v.causality).into()));
    attrs.push(("variability", variability_name(v.variability).into()));
    if let Some(i) = v.initial {
        attrs.push(("initial", initial_name(i).into()));
    }
    start(w, "ScalarVariable", &attrs);
    let mut t = Vec::new();
    let (tag, start_text) = match v.start {
        Start::Real(s) => {
            if let Some(u) = v.unit {
                t.push(("unit", u.to_string()));
                if let Some(d) = Unit::display_of(units, u) {
                    t.push(("displayUnit", d.name.to_string()));
                }
            }
            ("Real", s.map(real_text))
        }
        Start::Integer(s) => ("Integer", s.map(|x| x.to_string())),
        Start::Boolean(s) => ("Boolean", s.map(|b| b.to_string())),
    };
    if let Some(s) = start_text {
        t.push(("start", s));
    }
    let bound = |x: f64| match v.start {
        Start::Integer(_) => format!("{}", x as i64),
        _ => real_text(x),
    };
    if !matches!(v.start, Start::Boolean(_)) {
        if let Some(m) = v.min {
            t.push(("min", bound(m)));
        }
        if let Some(m) = v.max {
            t.push(("max", bound(m)));
        }
    }
    empty(w, tag, &t);
    end(w, "ScalarVariable");
}

fn model_structure(w: &mut W, vars: &[Variable]) {
    let index = |i: usize| (i + 1).to_string();
    let inputs: Vec<String> = vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Input).map(|(i, _)| index(i)).collect();
    start(w, "ModelStructure", &[]);
    let outputs: Vec<(usize, &Variable)> = vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        start(w, "Outputs", &[]);
        for (i, v) in &outputs {
            let deps = if v.feedthrough { inputs.join(" ") } else { String::new() };
            empty(w, "Unknown", &[("index", index(*i)), ("dependencies", deps)]);
        }
        end(w, "Outputs");
    }
    let initial: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| match v.causality {
            Causality::Output => matches!(effective_initial(v), Some(Initial::Approx | Initial::Calculated)),
            Causality::CalculatedParameter => true,
            _ => false,
        })
        .map(|(i, _)| i)
        .collect();
    if !initial.is_empty() {
        start(w, "InitialUnknowns", &[]);
        for i in initial {
            empty(w, "Unknown", &[("index", index(i))]);
        }
        end(w, "InitialUnknowns");
    }
    end(w, "ModelStructure");
}

/// The complete `modelDescription.xml` of `M`.
pub fn model_description<M: Model>() -> String {
    let info = M::info();
    let vars = M::variables();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writing to a Vec cannot fail");
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", info.model_name.into()),
            ("guid", info.guid.into()),
            ("description", info.description.into()),
            ("author", info.author.into()),
            ("version", info.version.into()),
            ("generationTool", info.generation_tool.into()),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.model_identifier.into()),
            ("canHandleVariableCommunicationStepSize", "true".into()),
            ("canGetAndSetFMUstate", info.can_get_and_set_fmu_state.to_string()),
            ("canSerializeFMUstate", info.can_serialize_fmu_state.to_string()),
            ("canNotUseMemoryManagementFunctions", "true".into()),
            ("providesDirectionalDerivative", "false".into()),
        ],
    );
    if !info.units.is_empty() {
        start(&mut w, "UnitDefinitions", &[]);
        for u in info.units {
            unit(&mut w, u);
        }
        end(&mut w, "UnitDefinitions");
    }
    start(&mut w, "LogCategories", &[]);
    for (name, description) in crate::logging::CATEGORIES {
        empty(&mut w, "Category", &[("name", name.to_string()), ("description", description.to_string())]);
    }
    end(&mut w, "LogCategories");
    let (t0, t1, dt) = info.default_experiment;
    empty(&mut w, "DefaultExperiment", &[("startTime", real_text(t0)), ("stopTime", real_text(t1)), ("stepSize", real_text(dt))]);
    start(&mut w, "ModelVariables", &[]);
    for v in vars {
        variable(&mut w, v, info.units);
    }
    end(&mut w, "ModelVariables");
    model_structure(&mut w, vars);
    end(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("the writer only writes UTF-8");
    text.push('\n');
    text
}
