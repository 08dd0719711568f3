//! The FMI 3.0 `modelDescription.xml` from the same [`ModelInfo`] and table as the FMI 2.0
//! one, through the array view of [`crate::fmi3::arrays`]: `fmiVersion="3.0"`, the GUID as
//! `instantiationToken`, typed variable elements (`Float64`, `Int32`, `Boolean`) with
//! `<Dimension>` for arrays, the independent variable `time`, and `<ModelStructure>` by
//! value reference. Deterministic, like the FMI 2.0 writer.

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::fmi3::arrays::{Fmi3Variable, View};
use crate::xml::{causality_name, effective_initial, empty, end, initial_name, real_text, start, unit, variability_name, W};
use crate::{Causality, Initial, Model, Start, Unit, VarType, Variable};

/// The `start` attribute: one value per element, space separated.
fn start_text(elements: &[Variable]) -> Option<String> {
    let texts: Option<Vec<String>> = elements
        .iter()
        .map(|e| match e.start {
            Start::Real(s) => s.map(real_text),
            Start::Integer(s) => s.map(|x| x.to_string()),
            Start::Boolean(s) => s.map(|b| b.to_string()),
        })
        .collect();
    texts.map(|t| t.join(" "))
}

fn variable(w: &mut W, table: &[Variable], fv: &Fmi3Variable, units: &[Unit]) {
    let elements = &table[fv.first..fv.first + fv.len];
    let v = &elements[0];
    let tag = match fv.var_type {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    };
    let mut attrs = vec![("name", fv.name.clone()), ("valueReference", fv.value_reference.to_string())];
    // Elements described one by one (thruster i, axis i) keep their words, numbered.
    let mut description = if elements.iter().all(|e| e.description == v.description) {
        v.description.clone()
    } else {
        elements.iter().enumerate().map(|(i, e)| format!("[{}] {}", i + 1, e.description)).collect::<Vec<_>>().join("; ")
    };
    if let Some(units) = &fv.mixed_units {
        description += &format!(" [element units: {}]", units.join(", "));
    }
    if !description.is_empty() {
        attrs.push(("description", description));
    }
    attrs.push(("causality", causality_name(v.causality).into()));
    attrs.push(("variability", variability_name(v.variability).into()));
    if let Some(i) = v.initial {
        attrs.push(("initial", initial_name(i).into()));
    }
    if let (VarType::Real, Some(u)) = (fv.var_type, fv.unit) {
        attrs.push(("unit", u.to_string()));
        if let Some(d) = Unit::display_of(units, u) {
            attrs.push(("displayUnit", d.name.to_string()));
        }
    }
    if let Some(s) = start_text(elements) {
        attrs.push(("start", s));
    }
    if fv.var_type != VarType::Boolean {
        let bound = |x: f64| if fv.var_type == VarType::Integer { format!("{}", x as i64) } else { real_text(x) };
        if let Some(m) = v.min {
            attrs.push(("min", bound(m)));
        }
        if let Some(m) = v.max {
            attrs.push(("max", bound(m)));
        }
    }
    if fv.is_array {
        start(w, tag, &attrs);
        empty(w, "Dimension", &[("start", fv.len.to_string())]);
        end(w, tag);
    } else {
        empty(w, tag, &attrs);
    }
}

fn model_structure(w: &mut W, table: &[Variable], view: &View) {
    let first = |fv: &Fmi3Variable| &table[fv.first];
    let inputs: Vec<String> = view.variables.iter().filter(|fv| first(fv).causality == Causality::Input).map(|fv| fv.value_reference.to_string()).collect();
    start(w, "ModelStructure", &[]);
    for fv in view.variables.iter().filter(|fv| first(fv).causality == Causality::Output) {
        let deps = if first(fv).feedthrough { inputs.join(" ") } else { String::new() };
        empty(w, "Output", &[("valueReference", fv.value_reference.to_string()), ("dependencies", deps)]);
    }
    for fv in &view.variables {
        let v = first(fv);
        let initial_unknown = match v.causality {
            Causality::Output => matches!(effective_initial(v), Some(Initial::Approx | Initial::Calculated)),
            Causality::CalculatedParameter => true,
            _ => false,
        };
        if initial_unknown {
            empty(w, "InitialUnknown", &[("valueReference", fv.value_reference.to_string())]);
        }
    }
    end(w, "ModelStructure");
}

/// The complete FMI 3.0 `modelDescription.xml` of `M`.
pub fn model_description3<M: Model>() -> String {
    let info = M::info();
    let table = M::variables();
    let view = View::of::<M>();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writing to a Vec cannot fail");
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "3.0".into()),
            ("modelName", info.model_name.into()),
            ("instantiationToken", info.guid.into()),
            ("description", info.description.into()),
            ("author", info.author.into()),
            ("version", info.version.into()),
            ("generationTool", info.generation_tool.into()),
            ("variableNamingConvention", "structured".into()),
        ],
    );
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.fmi3_identifier().into()),
            ("canGetAndSetFMUState", info.can_get_and_set_fmu_state.to_string()),
            ("canSerializeFMUState", info.can_serialize_fmu_state.to_string()),
            ("providesDirectionalDerivatives", "false".into()),
            ("providesAdjointDerivatives", "false".into()),
            ("providesPerElementDependencies", "false".into()),
            ("canHandleVariableCommunicationStepSize", "true".into()),
            ("maxOutputDerivativeOrder", "0".into()),
            ("providesIntermediateUpdate", "false".into()),
            ("mightReturnEarlyFromDoStep", "false".into()),
            ("canReturnEarlyAfterIntermediateUpdate", "false".into()),
            ("hasEventMode", "false".into()),
            ("providesEvaluateDiscreteStates", "false".into()),
        ],
    );
    // The added independent variable has unit s; declare it if the model does not.
    let seconds = Unit { name: "s", s: 1, ..Unit::default() };
    let add_seconds = view.time_vr.is_some() && !info.units.iter().any(|u| u.name == "s");
    if !info.units.is_empty() || add_seconds {
        start(&mut w, "UnitDefinitions", &[]);
        for u in info.units.iter().chain(add_seconds.then_some(&seconds)) {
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
    if let Some(vr) = view.time_vr {
        empty(
            &mut w,
            "Float64",
            &[
                ("name", "time".into()),
                ("valueReference", vr.to_string()),
                ("description", "Simulation time".into()),
                ("causality", "independent".into()),
                ("variability", "continuous".into()),
                ("unit", "s".into()),
            ],
        );
    }
    for fv in &view.variables {
        variable(&mut w, table, fv, info.units);
    }
    end(&mut w, "ModelVariables");
    model_structure(&mut w, table, view);
    end(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("the writer only writes UTF-8");
    text.push('\n');
    text
}
