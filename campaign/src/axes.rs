//! The axes of a campaign, in one list ([`AXES`]): each entry is the key the campaign file spells,
//! how its values are read and checked (a refusal names the key: [`Refusal`]), its default, what
//! each value sets in a run ([`Point`]) and its results.csv columns. The campaign file
//! ([`crate::file`]) reads the keys of this list and no others, the expander ([`crate::plan`])
//! runs the cartesian product over it in its order, and results.csv, plan.json's runs and
//! schema.json's columns follow from it: adding an axis is adding an entry (and, for a run axis
//! with a value no run had before, the run's field that carries it). An ocean axis's entry also
//! says what its value changes in the ocean's scenario file and what the resolved ocean shows
//! ([`Part`]): its plan.json value and results cell follow from that, so adding one is adding its
//! entry.
//!
//! The list's order is the product's, the first axis varying slowest: it is the order of every
//! plan since the first campaigns, so that run order, plan.json and results.csv stay what they
//! were. The ocean's axes come last: their product is resolved into the distinct oceans, the
//! run product's last axis (file.rs).

use crate::ocean::{self, OceanRun};
use crate::point::{expand_sets, law_of, parse_start_offset, Level, OceanFile, Point};
use crate::run::Run;
use navigation::ObserverKind;
use plant_rapier::config::Num;
use scenario::{Allocator, Law};
use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::{json, Value};
use sim::experiment::ScenarioFile;
use std::ops::Range;
use std::sync::Arc;
use toml::Spanned;

mod kinds;
pub use kinds::{Axis, Cell, Column, Ctx, Group, Parse, Part, Raw, Refusal};

fn num(x: f64) -> String {
    // The parameters as they were always written (Display), but never longer than 17 significant
    // digits: 1e300 is "1e300", not its 301-digit decimal.
    Num(x).to_string()
}

const fn run_column(name: &'static str, cell: fn(&Run) -> String) -> Column {
    Column { name, cell: Cell::Run(cell) }
}

const fn ocean_column(name: &'static str, cell: fn(&OceanRun) -> String) -> Column {
    Column { name, cell: Cell::Ocean(cell) }
}

const fn value_column(name: &'static str) -> Column {
    Column { name, cell: Cell::Value }
}

/// A [`Part`]'s value as its type, or why it is not one.
fn given<T: DeserializeOwned>(v: Option<&Value>) -> Result<Option<T>, String> {
    v.map(|v| T::deserialize(v).map_err(|e| e.to_string())).transpose()
}

/// Sets a value (when the axis gives one) on a model (when it is on: `None` drops the value).
fn put<M, T: DeserializeOwned>(
    model: Option<&mut M>, v: Option<&Value>, set: impl FnOnce(&mut M, T),
) -> Result<(), String> {
    if let (Some(m), Some(x)) = (model, given(v)?) {
        set(m, x);
    }
    Ok(())
}

fn noisy(s: &ScenarioFile) -> bool {
    s.sensors == "noisy"
}

/// Hs (m): 0 removes the waves; a height on a calm sea makes waves of the scenario file's own
/// defaults but for Hs and Tp ([`ocean::DEFAULT_WAVE_PERIOD`]).
fn wave_height(s: &mut ScenarioFile, h: f64) -> Result<(), String> {
    if h == 0.0 {
        s.waves = None;
    } else if let Some(w) = &mut s.waves {
        w.significant_height = h;
    } else {
        s.waves = Some(
            serde_json::from_value(json!({"height": h, "period": ocean::DEFAULT_WAVE_PERIOD}))
                .map_err(|e| e.to_string())?,
        );
    }
    Ok(())
}

/// The level setter of an ocean axis: the run's ocean gets the value under the axis's key.
fn ocean_value<V: Serialize>(
    key: &'static str,
) -> impl Fn(&mut Point, V) + Copy + Send + Sync + 'static {
    move |p, v| p.overrides.set(key, json!(v))
}

/// A [`Cell::Value`] as results.csv writes it: null empty, text as it is, numbers as
/// [`num`] writes them (seeds as integers).
fn value_text(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        Value::Number(n) => {
            n.as_u64().map_or_else(|| num(n.as_f64().unwrap_or(f64::NAN)), |u| u.to_string())
        }
        other => other.to_string(),
    }
}

/// The ocean axes with a [`Part`], in the list's order (the order they apply in and an
/// [`OceanRun`]'s values have), with the part and the name of its value (its column's).
pub fn parts() -> impl Iterator<Item = (&'static Axis, &'static Part, &'static str)> {
    AXES.iter().filter_map(|a| a.part.as_ref().map(|p| (a, p, a.columns[0].name)))
}

/// The axes, in the product's order.
pub const AXES: &[Axis] = &[
    Axis {
        key: "faults",
        group: Group::Faults,
        default: None,
        parse: |c, _| faults(c),
        part: None,
        columns: &[
            run_column("faults", |r| {
                if r.fault_set.is_empty() {
                    "none".into()
                } else {
                    r.fault_set.iter().map(|t| t.to_string()).collect::<Vec<_>>().join("+")
                }
            }),
            run_column("fault_time", |r| r.fault_time.map(num).unwrap_or_default()),
        ],
    },
    Axis {
        key: "kappa_r",
        group: Group::Run,
        default: Some(|| toml::Value::Float(scenario::cases::KAPPA_REGION)),
        parse: |_, raw| reals(raw, |k| k > 0.0, "a positive kappa_r", |p, k| p.kappa_r = k),
        part: None,
        columns: &[run_column("kappa_r", |r| num(r.kappa_r))],
    },
    Axis {
        key: "theta_hat_fraction",
        group: Group::Run,
        default: Some(|| toml::Value::Float(0.85)),
        parse: |_, raw| {
            reals(raw, |f| f > 0.0, "a positive fraction", |p, f| p.theta_hat_fraction = f)
        },
        part: None,
        columns: &[run_column("theta_hat_fraction", |r| num(r.theta_hat_fraction))],
    },
    Axis {
        key: "current_speed",
        group: Group::Run,
        default: Some(|| toml::Value::Float(0.0)),
        parse: |_, raw| reals(raw, |v| v >= 0.0, "a speed >= 0", |p, v| p.current_speed = v),
        part: None,
        columns: &[run_column("current_speed", |r| num(r.current_speed))],
    },
    Axis {
        // Degrees clockwise from north the current flows to (NED: 90 = east).
        key: "current_direction_deg",
        group: Group::Run,
        default: Some(|| toml::Value::Float(0.0)),
        parse: |_, raw| reals(raw, |_| true, "finite", |p, d| p.current_direction_deg = d),
        part: None,
        columns: &[run_column("current_direction_deg", |r| num(r.current_direction_deg))],
    },
    Axis {
        // The plant saturates every thruster there and the saturation-aware allocators are told it.
        key: "f_max",
        group: Group::Run,
        default: Some(|| toml::Value::Float(plant_rapier::config::DEFAULT_F_MAX)),
        parse: |_, raw| reals(raw, |f| f > 0.0, "a positive force", |p, f| p.f_max = f),
        part: None,
        columns: &[run_column("f_max", |r| num(r.f_max))],
    },
    Axis {
        // By number or name; a bad one is refused by the allocator's own serde message.
        key: "allocator",
        group: Group::Run,
        default: Some(|| toml::Value::Integer(Allocator::Pseudoinverse.index() as i64)),
        parse: |_, raw| each(raw, |a: Allocator, _| Ok(a), |p, a| p.allocator = a),
        // The FMU's number, as results.csv has always held it.
        part: None,
        columns: &[run_column("allocator", |r| r.allocator.index().to_string())],
    },
    Axis {
        key: "law",
        group: Group::Run,
        default: Some(|| toml::Value::Integer(Law::Paper.index() as i64)),
        // By number, as campaign files give it.
        parse: |_, raw| each(raw, |v: i64, _| law_of(v), |p, l| p.law = l),
        part: None,
        columns: &[run_column("law", |r| r.law.index().to_string())],
    },
    Axis {
        key: "start_offset",
        group: Group::Run,
        default: Some(|| toml::Value::String("0".into())),
        parse: |_, raw| each(raw, |s: String, _| parse_start_offset(&s), |p, o| p.start_offset = o),
        part: None,
        columns: &[run_column("start_offset", |r| r.start_offset.clone())],
    },
    Axis {
        // "calm" or scenario files relative to the campaign file, whose ocean tables apply.
        key: "ocean",
        group: Group::Ocean,
        default: Some(|| toml::Value::String(ocean::CALM.into())),
        parse: |c, raw| {
            each(
                raw,
                |name: String, span| ocean_file(c, name.trim(), span),
                |p, f| p.ocean_file = Some(f),
            )
        },
        part: None,
        columns: &[ocean_column("ocean", |o| o.name.clone())],
    },
    Axis {
        key: "sensors",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| {
            let model = |s: String, _: &Range<usize>| match s.as_str() {
                "ideal" | "noisy" => Ok(s),
                other => Err(format!("'{other}' is not a sensor model (\"ideal\" or \"noisy\")")),
            };
            each(raw, model, ocean_value(c.key))
        },
        part: Some(Part {
            apply: |s, v| put(Some(s), v, |s, m| s.sensors = m),
            read: |s| json!(s.sensors),
            absent: None,
        }),
        columns: &[value_column("sensors")],
    },
    Axis {
        key: "sensor_seed",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| seeds(raw, ocean_value(c.key)),
        part: Some(Part {
            // After `sensors`: a seed means nothing on ideal sensors, so that their runs are one.
            apply: |s, v| {
                let seed = given(v)?;
                s.sensor_seed = if noisy(s) { seed.unwrap_or(s.sensor_seed) } else { 0 };
                Ok(())
            },
            read: |s| json!(noisy(s).then_some(s.sensor_seed)),
            absent: None,
        }),
        columns: &[value_column("sensor_seed")],
    },
    Axis {
        // Hs (m); 0 removes the waves.
        key: "wave_height",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| reals(raw, |h| h >= 0.0, "a height >= 0 m", ocean_value(c.key)),
        part: Some(Part {
            apply: |s, v| given(v)?.map_or(Ok(()), |h| wave_height(s, h)),
            read: |s| json!(s.waves.as_ref().map_or(0.0, |w| w.significant_height)),
            absent: None,
        }),
        columns: &[value_column("wave_height_m")],
    },
    Axis {
        key: "wave_period",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| reals(raw, |t| t > 0.0, "a positive period", ocean_value(c.key)),
        part: Some(Part {
            // Only on waves (after `wave_height`, which may have switched them on or off).
            apply: |s, v| put(s.waves.as_mut(), v, |w, t| w.peak_period = t),
            read: |s| json!(s.waves.as_ref().map(|w| w.peak_period)),
            absent: None,
        }),
        columns: &[value_column("wave_period_s")],
    },
    Axis {
        key: "wave_seed",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| seeds(raw, ocean_value(c.key)),
        part: Some(Part {
            apply: |s, v| put(s.waves.as_mut(), v, |w, seed| w.seed = seed),
            read: |s| json!(s.waves.as_ref().map(|w| w.seed)),
            absent: None,
        }),
        columns: &[value_column("wave_seed")],
    },
    Axis {
        // The stationary σ of the [current_process]'s speed (m/s); nothing without one.
        key: "current_sigma",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| {
            reals(raw, |s| s >= 0.0, "a standard deviation >= 0 m/s", ocean_value(c.key))
        },
        part: Some(Part {
            apply: |s, v| put(s.current_process.as_mut(), v, |c, sigma| c.speed.sigma = sigma),
            read: |s| json!(s.current_process.as_ref().map_or(0.0, |c| c.speed.sigma)),
            absent: None,
        }),
        columns: &[value_column("current_sigma_mps")],
    },
    Axis {
        key: "current_seed",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| seeds(raw, ocean_value(c.key)),
        part: Some(Part {
            apply: |s, v| put(s.current_process.as_mut(), v, |c, seed| c.seed = seed),
            read: |s| json!(s.current_process.as_ref().map(|c| c.seed)),
            absent: None,
        }),
        columns: &[value_column("current_seed")],
    },
    Axis {
        // What stands between the sensors and the controller (docs/navigation.md).
        key: "observer",
        group: Group::Ocean,
        default: None,
        parse: |c, raw| each(raw, |o: String, _| o.parse::<ObserverKind>(), ocean_value(c.key)),
        part: Some(Part {
            apply: |s, v| put(Some(s), v, |s, o| s.observer = o),
            read: |s| json!(s.observer),
            // Plans written before the axis have no observer: none.
            absent: Some(|| json!(ObserverKind::None)),
        }),
        columns: &[value_column("observer")],
    },
];

/// Each value read as a `T` (serde's message where it is not one), checked by `check` and made
/// a level that gives a run the checked value through `set`.
fn each<T: DeserializeOwned, V: Clone + Send + Sync + 'static>(
    raw: &[Raw], check: impl Fn(T, &Range<usize>) -> Result<V, String>,
    set: impl Fn(&mut Point, V) + Copy + Send + Sync + 'static,
) -> Result<Vec<Level>, Refusal> {
    raw.iter()
        .map(|r| {
            let refuse = |message| Refusal { key: None, span: r.span(), message };
            let value =
                T::deserialize(r.get_ref().clone()).map_err(|e| refuse(e.message().to_string()))?;
            let v = check(value, &r.span()).map_err(refuse)?;
            Ok(Level::new(r.get_ref().to_string(), move |p| set(p, v.clone())))
        })
        .collect()
}

/// Finite numbers for which `ok` holds (`rule` says what it asks for).
fn reals(
    raw: &[Raw], ok: fn(f64) -> bool, rule: &'static str,
    set: impl Fn(&mut Point, f64) + Copy + Send + Sync + 'static,
) -> Result<Vec<Level>, Refusal> {
    each(
        raw,
        |x: f64, _| {
            if x.is_finite() && ok(x) {
                Ok(x)
            } else {
                Err(format!("{} is not {rule}", Num(x)))
            }
        },
        set,
    )
}

fn seeds(
    raw: &[Raw], set: impl Fn(&mut Point, u64) + Copy + Send + Sync + 'static,
) -> Result<Vec<Level>, Refusal> {
    each(
        raw,
        |s: i64, _| u64::try_from(s).map_err(|_| format!("{s} is not a seed (an integer >= 0)")),
        set,
    )
}

/// An ocean file of the `ocean` axis, read and checked once ([`ocean::read`]).
fn ocean_file(c: &Ctx, name: &str, span: &Range<usize>) -> Result<Arc<OceanFile>, String> {
    let base = if name == ocean::CALM {
        sim::experiment::ScenarioFile::default()
    } else {
        let path = c.dir.join(name);
        let what = "an ocean is \"calm\" or a scenario file, relative to the campaign file";
        if path.is_dir() {
            return Err(format!("{} is a folder, not a scenario file: {what}", path.display()));
        }
        if !path.is_file() {
            return Err(format!("{} not found: {what}", path.display()));
        }
        ocean::read(&path)?
    };
    Ok(Arc::new(OceanFile { name: name.to_string(), span: span.clone(), base }))
}

/// The fault axis: every set of `faults.sets` at every time of `faults.times` (a fault-free set
/// once, without a time).
fn faults(c: &Ctx) -> Result<Vec<Level>, Refusal> {
    let refuse = |key, span, message| Refusal { key: Some(key), span, message };
    let mut sets = Vec::new();
    for s in c.fault_sets {
        sets.extend(expand_sets(s.get_ref()).map_err(|m| refuse("faults.sets", s.span(), m))?);
    }
    if sets.is_empty() {
        return Err(refuse(
            "faults.sets",
            0..0,
            "needs at least one fault set (\"none\" runs without faults)".into(),
        ));
    }
    if c.fault_times.is_empty() && sets.iter().any(|s| !s.is_empty()) {
        return Err(refuse(
            "faults.times",
            0..0,
            "needs at least one fault time when a set has faults".into(),
        ));
    }
    for t in c.fault_times {
        let x = *t.get_ref();
        if !(x.is_finite() && x >= 0.0) {
            return Err(refuse(
                "faults.times",
                t.span(),
                format!("{} is not a time >= 0 s", Num(x)),
            ));
        }
    }
    if let Some(x) = c.fault_times.iter().find(|x| *x.get_ref() > c.duration) {
        return Err(refuse(
            "faults.times",
            x.span(),
            format!("{} s is after the end of the run ({} s)", x.get_ref(), c.duration),
        ));
    }
    let mut levels = Vec::new();
    for set in sets {
        if set.is_empty() {
            levels.push(Level::new("none", |p| (p.fault_set, p.fault_time) = (Vec::new(), None)));
            continue;
        }
        for &t in c.fault_times.iter().map(Spanned::get_ref) {
            let set = set.clone();
            levels.push(Level::new(format!("{set:?}@{t}"), move |p| {
                (p.fault_set, p.fault_time) = (set.clone(), Some(t))
            }));
        }
    }
    Ok(levels)
}

/// How many columns of the run (`ocean` false) or of the ocean the axes have.
const fn count(ocean: bool) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < AXES.len() {
        let mut j = 0;
        while j < AXES[i].columns.len() {
            n += (!matches!(AXES[i].columns[j].cell, Cell::Run(_)) == ocean) as usize;
            j += 1;
        }
        i += 1;
    }
    n
}

/// The columns of the run (`ocean` false) or of the ocean, in the list's order.
const fn columns<const N: usize>(ocean: bool) -> [&'static Column; N] {
    let mut out = [&AXES[0].columns[0]; N];
    let (mut k, mut i) = (0, 0);
    while i < AXES.len() {
        let mut j = 0;
        while j < AXES[i].columns.len() {
            let c = &AXES[i].columns[j];
            if !matches!(c.cell, Cell::Run(_)) == ocean {
                out[k] = c;
                k += 1;
            }
            j += 1;
        }
        i += 1;
    }
    out
}

const RUN_AXIS_COLUMNS: [&Column; count(false)] = columns(false);
const OCEAN_AXIS_COLUMNS: [&Column; count(true)] = columns(true);

const fn names<const N: usize, const M: usize>(
    cols: [&'static Column; M], first: &'static str, last: &'static str,
) -> [&'static str; N] {
    let mut out = [""; N];
    let mut k = 0;
    if !first.is_empty() {
        out[0] = first;
        k = 1;
    }
    let mut i = 0;
    while i < M {
        out[k] = cols[i].name;
        k += 1;
        i += 1;
    }
    if !last.is_empty() {
        out[k] = last;
        k += 1;
    }
    assert!(k == N, "the names fill the array");
    out
}

/// results.csv's first columns: the run's id, what the run was (the axes' run columns), and
/// whether its healthy thrusters span the 6 DOF ([`crate::results::row`] fills them).
pub const RUN_COLUMNS: [&str; count(false) + 2] = names(RUN_AXIS_COLUMNS, "id", "lost_rank");

/// The results.csv columns of a campaign with ocean axes, after `lost_rank`.
pub const OCEAN_COLUMNS: [&str; count(true)] = names(OCEAN_AXIS_COLUMNS, "", "");

/// The cells of [`RUN_COLUMNS`] of a run.
pub fn run_cells(run: &Run) -> Vec<String> {
    let mut cells = vec![run.id.clone()];
    cells.extend(RUN_AXIS_COLUMNS.iter().filter_map(|c| match c.cell {
        Cell::Run(f) => Some(f(run)),
        Cell::Ocean(_) | Cell::Value => None,
    }));
    cells.push(run.lost_rank.to_string());
    cells
}

impl OceanRun {
    /// Its results row's cells, in [`OCEAN_COLUMNS`] order; numbers as `Num` writes them (at most
    /// 17 significant digits).
    pub fn cells(&self) -> Vec<String> {
        // The k-th value column is the k-th part's: each part axis has that one column.
        let mut values = self.values.iter();
        OCEAN_AXIS_COLUMNS
            .iter()
            .filter_map(|c| match c.cell {
                Cell::Ocean(f) => Some(f(self)),
                Cell::Value => Some(values.next().map(value_text).unwrap_or_default()),
                Cell::Run(_) => None,
            })
            .collect()
    }
}

/// The list as JSON, for schema.json: each axis's key, table, default and columns.
pub fn schema() -> serde_json::Value {
    let axes: Vec<serde_json::Value> = AXES
        .iter()
        .map(|a| {
            serde_json::json!({
                "key": a.key,
                "table": if a.group == Group::Faults { "faults" } else { "parameters" },
                "ocean": a.group == Group::Ocean,
                "default": a.default.map(|d| serde_json::to_value(d()).unwrap_or_default()),
                "columns": a.columns.iter().map(|c| c.name).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::Value::Array(axes)
}

#[cfg(test)]
mod tests;
