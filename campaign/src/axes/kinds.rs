//! What an axis of [`super::AXES`] is made of: its entry ([`Axis`]), the parser's context and
//! refusals, the ocean part it changes and its results.csv columns.

use crate::ocean::OceanRun;
use crate::point::Level;
use crate::run::Run;
use serde_json::Value;
use sim::experiment::ScenarioFile;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// One value of an axis as the campaign file gives it, with where it is.
pub type Raw = Spanned<toml::Value>;

/// A refused value: where, why, and the key when it is not the axis's own (the fault axis reads
/// `faults.sets` and `faults.times`).
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    pub key: Option<&'static str>,
    pub span: Range<usize>,
    pub message: String,
}

/// What an axis's parser may read besides its values.
#[derive(Clone, Copy)]
pub struct Ctx<'a> {
    /// The axis's own key: an ocean axis's levels give the ocean their value under it.
    pub key: &'static str,
    /// The campaign file's folder: ocean files are relative to it.
    pub dir: &'a Path,
    /// The run's duration (s): no fault after it.
    pub duration: f64,
    /// The `[faults]` table.
    pub fault_sets: &'a [Spanned<String>],
    pub fault_times: &'a [Spanned<f64>],
}

/// Where an axis's key is and what it sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// The `[faults]` table's sets x times, one axis: a fault-free set has no time.
    Faults,
    /// A `[parameters]` key that sets the run.
    Run,
    /// A `[parameters]` key that sets the ocean. A file that names any of them has ocean axes:
    /// its runs carry an ocean and results.csv the ocean's columns; one that names none has the
    /// runs and columns it always had.
    Ocean,
}

/// A results.csv cell of a run: from the run, or (ocean axes) from its ocean.
#[derive(Clone, Copy)]
pub enum Cell {
    Run(fn(&Run) -> String),
    Ocean(fn(&OceanRun) -> String),
    /// The value of the axis's [`Part`] in the resolved ocean (its `read`), under this column's
    /// name in plan.json too.
    Value,
}

/// A results.csv column of an axis. The run's columns are in the list's order, then
/// `lost_rank`, then (ocean axes) the ocean's, in the list's order too.
#[derive(Clone, Copy)]
pub struct Column {
    pub name: &'static str,
    pub cell: Cell,
}

/// Reads the values of an axis (the file's, or its default) into levels.
pub type Parse = fn(&Ctx, &[Raw]) -> Result<Vec<Level>, Refusal>;

/// What an ocean axis changes in the ocean. An ocean is resolved by applying every part, in the
/// list's order, to a clone of its file's [`ScenarioFile`] (ocean.rs), then reading each back.
#[derive(Clone, Copy)]
pub struct Part {
    /// Puts the run's value of the axis (None: the axis gives none) into the ocean. A value that
    /// means nothing there (a wave period without waves) is dropped, so that those runs are one.
    pub apply: fn(&mut ScenarioFile, Option<&Value>) -> Result<(), String>,
    /// What the resolved ocean has, whichever axis or file gave it (null: nothing to set): the
    /// results cell, plan.json's value, and the value `--run-json` resolves the tables with again.
    pub read: fn(&ScenarioFile) -> Value,
    /// What a plan written before the axis means (it has no such key): left out of plan.json when
    /// the ocean has it, so that those plans keep their bytes.
    pub absent: Option<fn() -> Value>,
}

/// One axis of a campaign.
pub struct Axis {
    /// The key as the campaign file spells it under `[parameters]` ("faults": the `[faults]` table).
    pub key: &'static str,
    pub group: Group,
    /// The value of a run when the file names none; None: the ocean file's own (nothing is set),
    /// or, for the faults, the `[faults]` table, which every file has.
    pub default: Option<fn() -> toml::Value>,
    pub parse: Parse,
    /// An ocean axis that changes one part of the ocean (its one column is a [`Cell::Value`]).
    pub part: Option<Part>,
    pub columns: &'static [Column],
}

impl Axis {
    /// The axis as messages name it.
    pub fn name(&self) -> String {
        match self.group {
            Group::Faults => "faults.sets x faults.times".into(),
            _ => format!("parameters.{}", self.key),
        }
    }
}
