//! The plant's parameter blocks, each declared once as a table of [`Param`] rows: name, value
//! reference, unit, range, description, the field it sets and its place in the serialized state.
//! The model description, `get`/`set`, the range checks and the serialized state are all read
//! off these rows ([`rows`], [`Param::variables`], [`Param::check_real`], [`Block::write`]);
//! the start values are the blocks' `Default`s, read through the same fields.

mod current;
mod faults;
mod obstacles;
mod seabed;
mod sensors;
mod thrusters;
mod waves;

pub use current::CurrentParams;
pub use faults::FaultParams;
pub use obstacles::ObstacleParams;
pub use seabed::SeabedParams;
pub use sensors::SensorParams;
pub use thrusters::ThrusterParams;
pub use waves::WaveParams;

use fmi_shell::{
    Causality, Element, Initial, ModelError, ModelResult, Start, Table, Variability, Variable,
};
use plant_rapier::config::Num;
use plant_rapier::PlantError;
use std::sync::OnceLock;

/// Every parameter block of the FMU, as the model holds them.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Params {
    pub current: CurrentParams,
    pub thrusters: ThrusterParams,
    pub seabed: SeabedParams,
    pub sensors: SensorParams,
    pub waves: WaveParams,
    pub fault: FaultParams,
    pub obstacles: ObstacleParams,
}

/// The blocks of the serialized state's head, in its order (after the inputs, before the time).
pub(crate) const HEAD: [&Block; 6] = [
    &current::BLOCK,
    &thrusters::BLOCK,
    &seabed::BLOCK,
    &sensors::BLOCK,
    &waves::BLOCK,
    &faults::BLOCK,
];
/// The blocks added after the first layout, behind the plant's snapshot (the state's extension).
pub(crate) const EXTENSION: [&Block; 2] = [&thrusters::BESSA, &obstacles::BLOCK];

/// The field of [`Params`] a row reads and sets, element `i` of it.
#[derive(Clone, Copy)]
pub(crate) enum Field {
    Real(fn(&Params, usize) -> f64, fn(&mut Params, usize) -> &mut f64),
    Integer(fn(&Params, usize) -> i32, fn(&mut Params, usize) -> &mut i32),
}

/// `real!(|p, i| p.block.field[i])`: the Real field, read and set through one path.
macro_rules! real {
    (|$p:ident, $i:tt| $($path:tt)+) => {
        $crate::fmu::params::Field::Real(|$p, $i| $($path)+, |$p, $i| &mut $($path)+)
    };
}
/// As [`real!`], for an Integer field.
macro_rules! integer {
    (|$p:ident, $i:tt| $($path:tt)+) => {
        $crate::fmu::params::Field::Integer(|$p, $i| $($path)+, |$p, $i| &mut $($path)+)
    };
}
pub(crate) use {integer, real};

/// What the model refuses of a value when it is set, beyond fmi-shell's check of the row's
/// `[min, max]` (which it makes before the model sees the value); the words come from min/max.
#[derive(Clone, Copy)]
pub(crate) enum Check {
    /// Nothing more (no bound, or one the plant states: see [`Param::plant`]).
    Table,
    /// "{name}{name_note} must be >= min | > min (strict) | <= max | in [min, max]{bound_note}, got x".
    MustBe { strict: bool, name_note: &'static str, bound_note: &'static str },
    /// "{name} = x is outside [min, max]"; also checked by `set_real` (a health reaches the thrusters).
    Outside,
    /// An Integer choice: "{name} must be {words}, got v" outside [min, max].
    Choice(&'static str),
}

/// `>= min`, `<= max` or `in [min, max]`, as the row's bounds say.
pub(crate) const MUST_BE: Check = Check::MustBe { strict: false, name_note: "", bound_note: "" };
/// `> min`: the plant needs the value strictly positive, which min cannot say.
pub(crate) const ABOVE: Check = Check::MustBe { strict: true, name_note: "", bound_note: "" };

/// The plant's own check of element `i`, with the value already in place in the parameters.
pub(crate) type PlantCheck = fn(&Params, usize) -> Result<(), PlantError>;

/// Where element k of a row goes in its block's serialized numbers: `at + (k / group) * stride
/// + k % group` (a plain row: `at + k`; the obstacles interleave their slots).
#[derive(Clone, Copy)]
pub(crate) struct Slot {
    pub at: usize,
    pub group: usize,
    pub stride: usize,
}

impl Slot {
    pub fn position(&self, k: usize) -> usize {
        self.at + (k / self.group) * self.stride + k % self.group
    }
}

/// One parameter (or array of `n` of them, named `name[1]..name[n]`) of the FMU.
#[derive(Clone, Copy)]
pub(crate) struct Param {
    pub name: &'static str,
    pub vr: u32,
    pub n: usize,
    pub field: Field,
    /// None, one for every element, or one per element.
    pub units: &'static [&'static str],
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// How many leading elements `min`, `max` bound (all but `current_min`: its speed alone).
    pub bounded: usize,
    pub check: Check,
    /// The bound the plant states (so that it is stated once): refused as "{name} = x refused:
    /// {the plant's reason}".
    pub plant: Option<PlantCheck>,
    pub describe: fn(usize) -> String,
    pub slot: Slot,
}

impl Param {
    const fn new(
        name: &'static str, vr: u32, n: usize, field: Field, describe: fn(usize) -> String,
    ) -> Self {
        Self {
            name,
            vr,
            n,
            field,
            units: &[],
            min: None,
            max: None,
            bounded: n,
            check: Check::Table,
            plant: None,
            describe,
            slot: Slot { at: 0, group: n, stride: 0 },
        }
    }
    pub const fn real(
        name: &'static str, vr: u32, n: usize, field: Field, describe: fn(usize) -> String,
    ) -> Self {
        Self::new(name, vr, n, field, describe)
    }
    /// An Integer choice in [min, max], refused outside it with `words`.
    pub const fn choice(
        name: &'static str, vr: u32, n: usize, field: Field, (min, max): (i32, i32),
        words: &'static str, describe: fn(usize) -> String,
    ) -> Self {
        Self {
            min: Some(min as f64),
            max: Some(max as f64),
            check: Check::Choice(words),
            ..Self::new(name, vr, n, field, describe)
        }
    }
    /// An Integer seed: any value.
    pub const fn seed(
        name: &'static str, vr: u32, field: Field, describe: fn(usize) -> String,
    ) -> Self {
        Self::new(name, vr, 1, field, describe)
    }
    pub const fn units(self, units: &'static [&'static str]) -> Self {
        Self { units, ..self }
    }
    pub const fn bounds(self, min: Option<f64>, max: Option<f64>, check: Check) -> Self {
        Self { min, max, check, ..self }
    }
    pub const fn min(self, min: f64, check: Check) -> Self {
        self.bounds(Some(min), None, check)
    }
    /// A bound the plant states ([`plant_rapier::thrusters::Bound`]): its min or max, refused on
    /// set as `> min`, `>= min` or `<= max`.
    pub const fn plant_bound(self, b: plant_rapier::thrusters::Bound) -> Self {
        use plant_rapier::thrusters::BoundKind;
        match b.kind {
            BoundKind::Above => self.min(b.at, ABOVE),
            BoundKind::AtLeast => self.min(b.at, MUST_BE),
            BoundKind::AtMost => self.bounds(None, Some(b.at), MUST_BE),
        }
    }
    pub const fn first_bounded(self) -> Self {
        Self { bounded: 1, ..self }
    }
    pub const fn plant(self, check: PlantCheck) -> Self {
        Self { plant: Some(check), ..self }
    }
    pub const fn at(self, at: usize) -> Self {
        Self { slot: Slot { at, group: self.n, stride: 0 }, ..self }
    }
    /// Element k at `at + (k / group) * stride + k % group`.
    pub const fn interleaved(self, at: usize, group: usize, stride: usize) -> Self {
        Self { slot: Slot { at, group, stride }, ..self }
    }

    fn element_name(&self, i: usize) -> String {
        if self.n == 1 {
            self.name.to_string()
        } else {
            format!("{}[{}]", self.name, i + 1)
        }
    }

    fn unit(&self, i: usize) -> Option<&'static str> {
        match self.units {
            [] => None,
            [one] => Some(*one),
            per_element => Some(per_element[i]),
        }
    }

    fn bound(&self, i: usize) -> (Option<f64>, Option<f64>) {
        if i < self.bounded {
            (self.min, self.max)
        } else {
            (None, None)
        }
    }

    /// The row's variables of the model description, start values from the blocks' defaults.
    pub fn variables(&self) -> Vec<Variable> {
        let d = Params::default();
        match self.field {
            Field::Real(get, _) => {
                let mut t = Table::new(false);
                t.reals(
                    self.name,
                    Causality::Parameter,
                    Variability::Fixed,
                    (0..self.n).map(|i| Element {
                        start: Some(get(&d, i)),
                        unit: self.unit(i),
                        description: (self.describe)(i),
                    }),
                );
                t.bound(0, self.bounded, self.min, self.max);
                t.into_vec()
                    .into_iter()
                    .map(|v| Variable { value_reference: self.vr + v.value_reference, ..v })
                    .collect()
            }
            Field::Integer(get, _) => (0..self.n)
                .map(|i| Variable {
                    name: self.element_name(i),
                    value_reference: self.vr + i as u32,
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: Some(Initial::Exact),
                    start: Start::Integer(Some(get(&d, i))),
                    unit: None,
                    min: self.min,
                    max: self.max,
                    description: (self.describe)(i),
                    feedthrough: false,
                })
                .collect(),
        }
    }

    /// Element `i` as a number of the serialized state.
    pub fn number(&self, p: &Params, i: usize) -> f64 {
        match self.field {
            Field::Real(get, _) => get(p, i),
            Field::Integer(get, _) => f64::from(get(p, i)),
        }
    }

    /// Element `i` from a number of the serialized state (an Integer's cast: a state whose
    /// numbers do not come back the same is refused by the block).
    pub fn set_number(&self, p: &mut Params, i: usize, x: f64) {
        match self.field {
            Field::Real(_, set) => *set(p, i) = x,
            Field::Integer(_, set) => *set(p, i) = x as i32,
        }
    }

    /// Whether Real `value` may be set at element `i`: the row's [`Check`], then the plant's.
    pub fn check_real(&self, p: &Params, i: usize, value: f64) -> ModelResult<()> {
        // Printed with at most 17 significant digits (5e-324, not its 324-digit decimal).
        let shown = Num(value);
        let (min, max) = self.bound(i);
        let below = min.is_some_and(|m| {
            value < m || matches!(self.check, Check::MustBe { strict: true, .. }) && value <= m
        });
        let above = max.is_some_and(|m| value > m);
        if below || above {
            let name = self.element_name(i);
            let words = match (min, max) {
                (Some(lo), Some(hi)) => format!("in [{lo}, {hi}]"),
                (Some(lo), None) if matches!(self.check, Check::MustBe { strict: true, .. }) => {
                    format!("> {lo}")
                }
                (Some(lo), None) => format!(">= {lo}"),
                (_, hi) => format!("<= {}", hi.unwrap_or(f64::INFINITY)),
            };
            match self.check {
                Check::MustBe { name_note, bound_note, .. } => {
                    return Err(ModelError::error(format!(
                        "{name}{name_note} must be {words}{bound_note}, got {shown}"
                    )))
                }
                Check::Outside => {
                    return Err(ModelError::error(format!(
                        "{name} = {shown} is outside [{}, {}]",
                        min.unwrap_or(f64::NEG_INFINITY),
                        max.unwrap_or(f64::INFINITY)
                    )))
                }
                Check::Table | Check::Choice(_) => {}
            }
        }
        let Some(plant) = self.plant else { return Ok(()) };
        let mut with = *p;
        if let Field::Real(_, set) = self.field {
            *set(&mut with, i) = value;
        }
        plant(&with, i).map_err(|e| {
            ModelError::error(format!("{} = {shown} refused: {e}", self.element_name(i)))
        })
    }

    /// Whether Integer `value` may be set at element `i`.
    pub fn check_integer(&self, i: usize, value: i32) -> ModelResult<()> {
        let x = f64::from(value);
        let inside = !self.min.is_some_and(|m| x < m) && !self.max.is_some_and(|m| x > m);
        match self.check {
            Check::Choice(words) if !inside => Err(ModelError::error(format!(
                "{} must be {words}, got {value}",
                self.element_name(i)
            ))),
            _ => Ok(()),
        }
    }
}

/// Rows serialized together, and how a restored block is refused.
pub(crate) struct Block {
    pub rows: &'static [Param],
    /// The refusal of a restored block whose numbers do not come back the same (an Integer that
    /// is not one, a NaN) or whose `choices` are outside their range; None: its values are
    /// checked with the FMU's own (the fault's, by name).
    pub refusal: Option<&'static str>,
    /// The Integer choices a restored block is held to.
    pub choices: &'static [u32],
}

impl Block {
    /// How many numbers the block serializes.
    pub const fn len(&self) -> usize {
        let mut n = 0;
        let mut k = 0;
        while k < self.rows.len() {
            n += self.rows[k].n;
            k += 1;
        }
        n
    }

    pub fn write(&self, p: &Params, out: &mut Vec<f64>) {
        let start = out.len();
        out.resize(start + self.len(), 0.0);
        for row in self.rows {
            for i in 0..row.n {
                out[start + row.slot.position(i)] = row.number(p, i);
            }
        }
    }

    pub fn read(&self, p: &mut Params, numbers: &[f64]) {
        for row in self.rows {
            for i in 0..row.n {
                row.set_number(p, i, numbers[row.slot.position(i)]);
            }
        }
    }

    /// `numbers` into `p`, refused by [`Self::refusal`] where they do not come back the same or
    /// a choice is out of range.
    pub fn restore(&self, p: &mut Params, numbers: &[f64]) -> ModelResult<()> {
        self.read(p, numbers);
        let Some(refusal) = self.refusal else { return Ok(()) };
        let mut back = Vec::new();
        self.write(p, &mut back);
        let chosen = self.choices.iter().all(|&vr| {
            lookup(vr).is_some_and(|(row, i)| row.check_integer(i, get_integer(row, p, i)).is_ok())
        });
        if back != numbers || !chosen {
            return Err(ModelError::error(format!(
                "OdinPlant: serialized state refused: {refusal}"
            )));
        }
        Ok(())
    }
}

fn get_integer(row: &Param, p: &Params, i: usize) -> i32 {
    match row.field {
        Field::Integer(get, _) => get(p, i),
        Field::Real(get, _) => get(p, i) as i32,
    }
}

/// Every row of every block.
pub(crate) fn rows() -> impl Iterator<Item = &'static Param> {
    HEAD.into_iter().chain(EXTENSION).flat_map(|b| b.rows.iter())
}

/// The row holding value reference `vr`, and the element it is.
pub(crate) fn lookup(vr: u32) -> Option<(&'static Param, usize)> {
    static INDEX: OnceLock<Vec<Option<&'static Param>>> = OnceLock::new();
    let index = INDEX.get_or_init(|| {
        let mut index = Vec::new();
        for row in rows() {
            for i in 0..row.n {
                let k = (row.vr as usize) + i;
                index.resize(index.len().max(k + 1), None);
                index[k] = Some(row);
            }
        }
        index
    });
    index.get(vr as usize).copied().flatten().map(|row| (row, (vr - row.vr) as usize))
}

impl Params {
    pub fn real(&self, vr: u32) -> Option<f64> {
        match lookup(vr)? {
            (Param { field: Field::Real(get, _), .. }, i) => Some(get(self, i)),
            _ => None,
        }
    }

    pub fn real_mut(&mut self, vr: u32) -> Option<&mut f64> {
        match lookup(vr)? {
            (Param { field: Field::Real(_, set), .. }, i) => Some(set(self, i)),
            _ => None,
        }
    }

    pub fn integer(&self, vr: u32) -> Option<i32> {
        match lookup(vr)? {
            (Param { field: Field::Integer(get, _), .. }, i) => Some(get(self, i)),
            _ => None,
        }
    }

    pub fn integer_mut(&mut self, vr: u32) -> Option<&mut i32> {
        match lookup(vr)? {
            (Param { field: Field::Integer(_, set), .. }, i) => Some(set(self, i)),
            _ => None,
        }
    }

    /// Whether Real `value` may be set at `vr` (Ok for a value reference of no row).
    pub fn check_real(&self, vr: u32, value: f64) -> ModelResult<()> {
        lookup(vr).map_or(Ok(()), |(row, i)| row.check_real(self, i, value))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each block's elements fill its serialized numbers exactly once: no gap, no overlap.
    #[test]
    fn every_block_serializes_each_element_once() {
        for block in HEAD.into_iter().chain(EXTENSION) {
            let mut seen = vec![0; block.len()];
            for row in block.rows {
                for i in 0..row.n {
                    seen[row.slot.position(i)] += 1;
                }
            }
            assert!(
                seen.iter().all(|&c| c == 1),
                "{:?}: {seen:?}",
                block.rows.iter().map(|r| r.name).collect::<Vec<_>>()
            );
        }
    }

    /// Each field a row names is its own: setting one element through it changes that element
    /// alone, and reading it back gives it (a row with a wrong path would move another number).
    #[test]
    fn each_row_reads_and_sets_its_own_element() {
        for row in rows() {
            for i in 0..row.n {
                let mut p = Params::default();
                let mut before = Vec::new();
                HEAD.into_iter().chain(EXTENSION).for_each(|b| b.write(&p, &mut before));
                let x = 1000.0 + row.number(&p, i).abs().floor() + 7.0;
                row.set_number(&mut p, i, x);
                assert_eq!(row.number(&p, i), x, "{}[{i}]", row.name);
                let mut after = Vec::new();
                HEAD.into_iter().chain(EXTENSION).for_each(|b| b.write(&p, &mut after));
                assert_eq!(
                    before.iter().zip(&after).filter(|(a, b)| a != b).count(),
                    1,
                    "{}[{i}]",
                    row.name
                );
            }
        }
    }
}
