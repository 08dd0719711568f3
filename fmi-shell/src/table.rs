//! Building a model's variable table: value references handed out densely in table order, the
//! `initial` the standard expects for each causality, arrays as `name[1]..name[n]` scalars (the
//! FMI 3.0 adapter folds such runs back into array variables). Every FMU of the workspace builds
//! its table with this, so the conventions live in one place.

use crate::{Causality, Initial, Start, Unit, Variability, Variable};

/// What differs between the elements of an array.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// `None` for outputs (calculated).
    pub start: Option<f64>,
    pub unit: Option<&'static str>,
    pub description: String,
}

pub struct Table {
    vars: Vec<Variable>,
    next: u32,
    outputs_feed_through: bool,
}

impl Table {
    /// `outputs_feed_through`: whether the model's outputs depend directly on its inputs (listed
    /// as dependencies in `<ModelStructure>`); true for a controller, false for a plant whose
    /// outputs are its states.
    pub fn new(outputs_feed_through: bool) -> Self {
        Self { vars: Vec::new(), next: 0, outputs_feed_through }
    }

    /// The value reference the next variable gets.
    pub fn next_vr(&self) -> u32 {
        self.next
    }

    /// Leaves the next value reference unused: a published FMU gave it to something outside the
    /// table (the FMI 3.0 face's `time`), so the variables added after it must not take it.
    pub fn reserve(&mut self) -> u32 {
        self.next += 1;
        self.next - 1
    }

    /// One Real per element, named `name[i]` (1-based), or `name` for a single element; returns
    /// the value reference of the first.
    pub fn reals(
        &mut self, name: &str, causality: Causality, variability: Variability,
        elements: impl IntoIterator<Item = Element>,
    ) -> u32 {
        let first = self.next_vr();
        let elements: Vec<Element> = elements.into_iter().collect();
        let n = elements.len();
        for (i, e) in elements.into_iter().enumerate() {
            let name = if n == 1 { name.to_string() } else { format!("{name}[{}]", i + 1) };
            let initial = match causality {
                Causality::Parameter => Some(Initial::Exact),
                Causality::Output => Some(Initial::Calculated),
                _ => None,
            };
            self.next += 1;
            self.vars.push(Variable {
                name,
                value_reference: self.next - 1,
                causality,
                variability,
                initial,
                start: Start::Real(e.start),
                unit: e.unit,
                min: None,
                max: None,
                description: e.description,
                feedthrough: causality == Causality::Output && self.outputs_feed_through,
            });
        }
        first
    }

    /// Reals that share one description, with a start value each (or none for outputs) and the
    /// units given per element (missing ones: no unit).
    fn reals_with(
        &mut self, name: &str, causality: Causality, variability: Variability,
        starts: &[Option<f64>], units: &[&'static str], description: &str,
    ) -> u32 {
        let elements = starts.iter().enumerate().map(|(i, s)| Element {
            start: *s,
            unit: units.get(i).copied(),
            description: description.to_string(),
        });
        self.reals(name, causality, variability, elements)
    }

    /// Continuous Real inputs, one per start value.
    pub fn inputs(
        &mut self, name: &str, starts: &[f64], units: &[&'static str], description: &str,
    ) -> u32 {
        let starts: Vec<Option<f64>> = starts.iter().map(|s| Some(*s)).collect();
        self.reals_with(
            name,
            Causality::Input,
            Variability::Continuous,
            &starts,
            units,
            description,
        )
    }

    /// Fixed Real parameters, one per start value.
    pub fn parameters(
        &mut self, name: &str, starts: &[f64], units: &[&'static str], description: &str,
    ) -> u32 {
        let starts: Vec<Option<f64>> = starts.iter().map(|s| Some(*s)).collect();
        self.reals_with(name, Causality::Parameter, Variability::Fixed, &starts, units, description)
    }

    /// `n` continuous Real outputs (calculated: no start value).
    pub fn outputs(
        &mut self, name: &str, n: usize, units: &[&'static str], description: &str,
    ) -> u32 {
        self.reals_with(
            name,
            Causality::Output,
            Variability::Continuous,
            &vec![None; n],
            units,
            description,
        )
    }

    /// A variable as given (an Integer or Boolean, say), with the next value reference.
    pub fn push(&mut self, mut v: Variable) -> u32 {
        v.value_reference = self.next;
        self.next += 1;
        self.vars.push(v);
        self.next - 1
    }

    /// Sets min and max of the `n` variables from value reference `first` on.
    pub fn bound(&mut self, first: u32, n: usize, min: Option<f64>, max: Option<f64>) {
        let span = u64::from(first)..u64::from(first) + n as u64;
        for v in self.vars.iter_mut().filter(|v| span.contains(&u64::from(v.value_reference))) {
            v.min = min;
            v.max = max;
        }
    }

    pub fn into_vec(self) -> Vec<Variable> {
        self.vars
    }
}

/// The Real start values by value reference, in `n` slots (0 where no Real has a start: the
/// outputs', and the value references of other types): the vector a model keeps its Reals in.
pub fn real_starts(vars: &[Variable], n: usize) -> Vec<f64> {
    let mut reals = vec![0.0; n];
    for v in vars {
        if let Start::Real(Some(s)) = v.start {
            reals[v.value_reference as usize] = s;
        }
    }
    reals
}

/// An Integer variable for [`Table::push`]: a parameter is fixed with an exact start, any other
/// causality (an input) discrete; no unit, and no output depends on it directly.
pub fn integer(
    name: impl Into<String>, causality: Causality, start: i32, min: Option<f64>, max: Option<f64>,
    description: impl Into<String>,
) -> Variable {
    let parameter = causality == Causality::Parameter;
    Variable {
        name: name.into(),
        value_reference: 0,
        causality,
        variability: if parameter { Variability::Fixed } else { Variability::Discrete },
        initial: parameter.then_some(Initial::Exact),
        start: Start::Integer(Some(start)),
        unit: None,
        min,
        max,
        description: description.into(),
        feedthrough: false,
    }
}

/// What is wrong with a model's table against its value-reference constants: each `(name, vr)`
/// of `named` must be the variable `name` with that value reference, and every unit a variable
/// uses must be declared in `units`. One line per fault; empty when the table agrees. For the
/// FMU crates' tests, which state the constants a second time by hand.
pub fn faults(vars: &[Variable], units: &[Unit], named: &[(&str, u32)]) -> Vec<String> {
    let mut faults = Vec::new();
    for &(name, vr) in named {
        match vars.iter().find(|v| v.name == name) {
            None => faults.push(format!("no variable {name}")),
            Some(v) if v.value_reference != vr => faults.push(format!(
                "{name}: value reference {}, the constant says {vr}",
                v.value_reference
            )),
            Some(_) => {}
        }
    }
    for v in vars {
        if let Some(u) = v.unit.filter(|u| !units.iter().any(|d| d.name == *u)) {
            faults.push(format!("{}: unit {u} is not declared", v.name));
        }
    }
    faults
}

/// Panics, listing them, on the [`faults`] of `named` and when the value references are not
/// `0..n_vr` in table order but for `reserved` (those a published FMU gave to something outside
/// the table, see [`Table::reserve`]). The FMU crates' tests state their constants with this.
pub fn assert_agrees(
    vars: &[Variable], units: &[Unit], named: &[(&str, u32)], n_vr: usize, reserved: &[u32],
) {
    let mut faults = faults(vars, units, named);
    let expected = (0..n_vr as u32).filter(|r| !reserved.contains(r));
    if !vars.iter().map(|v| v.value_reference).eq(expected) {
        faults.push(format!("value references are not 0..{n_vr} in order but for {reserved:?}"));
    }
    assert!(faults.is_empty(), "{faults:#?}");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_are_dense_names_indexed_and_initial_follows_causality() {
        let mut t = Table::new(true);
        let e = |s: Option<f64>| Element { start: s, unit: Some("m"), description: "d".into() };
        assert_eq!(
            t.reals("x", Causality::Input, Variability::Continuous, [e(Some(1.0)), e(Some(2.0))]),
            0
        );
        assert_eq!(t.reals("k", Causality::Parameter, Variability::Fixed, [e(Some(3.0))]), 2);
        assert_eq!(t.outputs("y", 3, &["N"], "out"), 3);
        assert_eq!(t.inputs("u", &[4.0], &[], "in"), 6);
        assert_eq!(t.parameters("p", &[5.0, 6.0], &[], "par"), 7);
        t.bound(0, 2, Some(0.0), Some(5.0));
        let v = t.into_vec();
        let names: Vec<&str> = v.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["x[1]", "x[2]", "k", "y[1]", "y[2]", "y[3]", "u", "p[1]", "p[2]"]);
        assert_eq!(
            (v[6].start, v[8].start, v[4].start),
            (Start::Real(Some(4.0)), Start::Real(Some(6.0)), Start::Real(None))
        );
        assert_eq!(
            (v[6].causality, v[6].variability, v[8].variability),
            (Causality::Input, Variability::Continuous, Variability::Fixed)
        );
        assert!(v.iter().enumerate().all(|(i, v)| v.value_reference == i as u32));
        assert_eq!(
            (v[0].initial, v[2].initial, v[3].initial),
            (None, Some(Initial::Exact), Some(Initial::Calculated))
        );
        assert_eq!((v[1].min, v[1].max, v[2].min), (Some(0.0), Some(5.0), None));
        assert_eq!((v[3].unit, v[4].unit), (Some("N"), None));
        assert!(v[3].feedthrough && !v[0].feedthrough);
        let mut plant = Table::new(false);
        plant.outputs("eta", 1, &[], "");
        assert!(!plant.into_vec()[0].feedthrough);
    }

    #[test]
    fn faults_name_each_wrong_constant_missing_variable_and_undeclared_unit() {
        let mut t = Table::new(true);
        t.inputs("x", &[0.0; 2], &["m", "m"], "");
        t.outputs("y", 1, &["N"], "");
        let vars = t.into_vec();
        let m = [Unit { name: "m", m: 1, ..Unit::default() }];
        assert_eq!(faults(&vars, &m, &[("x[1]", 0), ("x[2]", 1)]), ["y: unit N is not declared"]);
        let mn = [m[0], Unit { name: "N", kg: 1, m: 1, s: -2, ..Unit::default() }];
        assert!(faults(&vars, &mn, &[("x[1]", 0), ("y", 2)]).is_empty());
        assert_eq!(
            faults(&vars, &mn, &[("x[2]", 0), ("z", 3)]),
            ["x[2]: value reference 1, the constant says 0", "no variable z"]
        );
    }

    #[test]
    fn real_starts_put_each_real_start_at_its_value_reference() {
        let mut t = Table::new(true);
        t.inputs("x", &[1.5, -2.0], &[], "");
        t.push(integer("i", Causality::Parameter, 7, None, None, ""));
        t.outputs("y", 1, &[], "");
        t.parameters("p", &[4.0], &[], "");
        assert_eq!(real_starts(&t.into_vec(), 6), [1.5, -2.0, 0.0, 0.0, 4.0, 0.0]);
    }

    #[test]
    fn an_integer_parameter_is_fixed_and_exact_an_integer_input_discrete() {
        let p = integer("p", Causality::Parameter, 2, Some(1.0), Some(3.0), "d");
        assert_eq!(
            (p.variability, p.initial, p.start),
            (Variability::Fixed, Some(Initial::Exact), Start::Integer(Some(2)))
        );
        assert_eq!(
            (p.name.as_str(), p.min, p.max, p.unit, p.feedthrough),
            ("p", Some(1.0), Some(3.0), None, false)
        );
        let u = integer(String::from("u"), Causality::Input, 0, None, None, String::from("e"));
        assert_eq!(
            (u.variability, u.initial, u.description.as_str()),
            (Variability::Discrete, None, "e")
        );
    }

    /// A table of `x` (vr 0), a reserved vr 1, and `y` (vr 2), with the unit it uses declared.
    fn gapped() -> (Vec<Variable>, [Unit; 1]) {
        let mut t = Table::new(true);
        t.inputs("x", &[0.0], &["m"], "");
        t.reserve();
        t.outputs("y", 1, &[], "");
        (t.into_vec(), [Unit { name: "m", m: 1, ..Unit::default() }])
    }

    #[test]
    fn assert_agrees_accepts_a_table_dense_but_for_its_reserved_references() {
        let (vars, m) = gapped();
        assert_agrees(&vars, &m, &[("x", 0), ("y", 2)], 3, &[1]);
    }

    #[test]
    #[should_panic(expected = "value references are not 0..3 in order but for []")]
    fn assert_agrees_refuses_a_gap_it_was_not_told_of() {
        let (vars, m) = gapped();
        assert_agrees(&vars, &m, &[("x", 0), ("y", 2)], 3, &[]);
    }

    #[test]
    #[should_panic(expected = "y: value reference 2, the constant says 1")]
    fn assert_agrees_refuses_a_wrong_constant() {
        let (vars, m) = gapped();
        assert_agrees(&vars, &m, &[("y", 1)], 3, &[1]);
    }
}
