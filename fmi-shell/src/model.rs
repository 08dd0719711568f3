//! The contract between a model core and the FMI adapters: a model is a table of variables
//! plus a handful of functions over its own data (the Reference FMUs' split). The adapters
//! own the standard's state machine, argument checks and logging; a model never sees a
//! value reference that is not in its table, a value of the wrong type, a non-finite Real,
//! or a call in a state where the standard forbids it.

/// FMI status a model may report. Only the adapter turns it into `fmi2Status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Type and start value of a variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    Real(Option<f64>),
    Integer(Option<i32>),
    Boolean(Option<bool>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// One scalar variable of the model; the table of these is the single source of truth for
/// the value references, the checks of the adapters and `modelDescription.xml`.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `eta[3]`.
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` leaves the attribute out (the standard's default for the combination).
    pub initial: Option<Initial>,
    pub start: Start,
    /// Name of a unit declared in [`ModelInfo::units`].
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    /// For outputs: whether the output depends directly on the inputs (direct feedthrough).
    /// Listed as explicit `dependencies` in `<ModelStructure>`.
    pub feedthrough: bool,
}

impl Variable {
    pub fn var_type(&self) -> VarType {
        match self.start {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
        }
    }
}

/// An SI unit for `<UnitDefinitions>`: exponents of the base units, and the unit users read it
/// in, if not this one (degrees for radians): importers show the variables of this unit in it.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display: Option<DisplayUnit>,
}

/// `<DisplayUnit>`: shown value = factor × value (+ 0: no unit here needs an offset).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
}

/// Degrees for radians (per second, per second squared): factor 180/π.
pub const DEGREES: f64 = 180.0 / std::f64::consts::PI;

/// The generationTool of every FMU of the workspace.
pub const GENERATION_TOOL: &str = concat!("odin-region fmi-shell ", env!("CARGO_PKG_VERSION"));

impl Unit {
    /// kg^kg m^m s^s rad^rad, shown as it is.
    pub const fn si(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Unit {
        Unit { name, kg, m, s, rad, display: None }
    }

    /// An angle unit, rad s^s, shown in degrees (`display`: "deg", "deg/s", ...).
    pub const fn degrees(name: &'static str, s: i32, display: &'static str) -> Unit {
        Unit {
            display: Some(DisplayUnit { name: display, factor: DEGREES }),
            ..Unit::si(name, 0, 0, s, 1)
        }
    }

    /// The unit's display unit for a unit name of `units`, if it has one.
    pub fn display_of(units: &[Unit], name: &str) -> Option<DisplayUnit> {
        units.iter().find(|u| u.name == name).and_then(|u| u.display)
    }
}

/// Everything `modelDescription.xml` says besides the variables.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    /// Name of the shared library in `binaries/linux64/` (without `.so`).
    pub model_identifier: &'static str,
    /// `{...}` GUID; fmi2Instantiate refuses any other.
    pub guid: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub generation_tool: &'static str,
    pub units: &'static [Unit],
    /// DefaultExperiment: start, stop, step size.
    pub default_experiment: (f64, f64, f64),
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    /// `modelIdentifier` of the FMI 3.0 FMU (its shared library in `binaries/x86_64-linux/`),
    /// when it differs from the FMI 2.0 one: the same library can then be shipped in both
    /// FMUs without two files of one name. None: the same identifier.
    pub fmi3_model_identifier: Option<&'static str>,
}

impl ModelInfo {
    /// What the FMUs of this workspace declare alike, the base of each one's struct update
    /// (`ModelInfo { model_name: "...", ..ModelInfo::WORKSPACE }`): the author, fmi-shell's
    /// generationTool, FMU state get/set and serialization, a 300 s experiment at 0.01 s, the
    /// FMI 3.0 identifier the FMI 2.0 one. The name, identifier, GUID, description, version and
    /// units are empty here: each FMU states its own.
    pub const WORKSPACE: ModelInfo = ModelInfo {
        model_name: "",
        model_identifier: "",
        guid: "",
        description: "",
        author: "odin-region",
        version: "",
        generation_tool: GENERATION_TOOL,
        units: &[],
        default_experiment: (0.0, 300.0, 0.01),
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        fmi3_model_identifier: None,
    };

    /// The FMI 3.0 `modelIdentifier`.
    pub fn fmi3_identifier(&self) -> &'static str {
        self.fmi3_model_identifier.unwrap_or(self.model_identifier)
    }
}

/// A log message a model wants the environment to see (through the callback).
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    pub status: Status,
    /// One of the categories declared in the model description (e.g. "logStatusWarning").
    pub category: &'static str,
    pub text: String,
}

/// An error of a model function: the status to return and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub status: Status,
    pub message: String,
}

impl ModelError {
    pub fn error(message: impl Into<String>) -> Self {
        Self { status: Status::Error, message: message.into() }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self { status: Status::Discard, message: message.into() }
    }
}

pub type ModelResult<T> = Result<T, ModelError>;

/// [`Model::check_integer`] by a trial on a copy: exactly what `set_integer` would refuse, for a
/// model whose Integers are parameters (set rarely, so that the copy costs nothing that matters).
pub fn check_integer_on_copy<M: Model>(model: &M, vr: u32, value: i32) -> ModelResult<()> {
    model.clone().set_integer(vr, value)
}

/// [`Model::info`] and [`Model::variables`] of a model whose description and table are statics
/// (`$info` a [`ModelInfo`], `$variables` anything that derefs to `[Variable]`), written inside
/// its `impl Model`.
#[macro_export]
macro_rules! model_statics {
    ($info:path, $variables:path) => {
        fn info() -> &'static $crate::ModelInfo {
            &$info
        }

        fn variables() -> &'static [$crate::Variable] {
            &$variables
        }
    };
}

/// A model core. Value references passed in are guaranteed by the adapter to be in
/// [`Model::variables`] with the matching type; Reals are finite.
pub trait Model: Clone + Send + 'static {
    fn info() -> &'static ModelInfo;
    /// The variable table, sorted by value reference.
    fn variables() -> &'static [Variable];

    /// The value reference of the independent variable `time` that the FMI 3.0 face adds (FMI 3.0
    /// wants one; FMI 2.0 descriptions have none). None: one past the largest in
    /// [`Model::variables`]. A published FMU names it, so that adding a variable later does not
    /// move `time`: importers keep value references, and a model description changes only by
    /// what is added.
    fn fmi3_time_value_reference() -> Option<u32> {
        None
    }

    /// A fresh instance with every start value applied (used by instantiate and reset).
    fn new() -> Self;

    fn get_real(&mut self, vr: u32) -> ModelResult<f64>;
    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult<()>;
    fn get_integer(&mut self, vr: u32) -> ModelResult<i32> {
        Err(ModelError::error(format!("no Integer variable with value reference {vr}")))
    }
    fn set_integer(&mut self, vr: u32, _value: i32) -> ModelResult<()> {
        Err(ModelError::error(format!("no Integer variable with value reference {vr}")))
    }
    fn get_boolean(&mut self, vr: u32) -> ModelResult<bool> {
        Err(ModelError::error(format!("no Boolean variable with value reference {vr}")))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> ModelResult<()> {
        Err(ModelError::error(format!("no Boolean variable with value reference {vr}")))
    }

    /// Whether [`Model::set_real`] would accept `value` for `vr`, without applying it. The
    /// adapters call it for every element of a Set call before they apply the first one, so a
    /// refused call changes nothing. Default: every (finite, in-range) value is accepted.
    fn check_real(&self, _vr: u32, _value: f64) -> ModelResult<()> {
        Ok(())
    }
    /// As [`Model::check_real`], for [`Model::set_integer`].
    fn check_integer(&self, _vr: u32, _value: i32) -> ModelResult<()> {
        Ok(())
    }

    /// The longest communication step the model takes (s). A longer `h` is refused by
    /// fmi2DoStep / fmi3DoStep as an argument error, before the model sees it: the instance
    /// keeps its state and time and stays usable. Default: no bound.
    fn max_step_size(&self) -> f64 {
        f64::INFINITY
    }

    /// Called by fmi2ExitInitializationMode / fmi3ExitInitializationMode: check parameters,
    /// compute the initial outputs.
    fn exit_initialization(&mut self, start_time: f64) -> ModelResult<()>;

    /// Advance from `t` to `t + h` (h > 0, checked by the adapter) with the inputs held.
    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()>;

    /// Hand over the messages queued since the last call (the adapter logs them).
    fn drain_messages(&mut self, _sink: &mut dyn FnMut(Message)) {}

    /// Bytes that [`Model::deserialize`] turns back into this state (for fmi2SerializeFMUstate
    /// and fmi3SerializeFMUState).
    fn serialize(&self) -> ModelResult<Vec<u8>> {
        Err(ModelError::error("serialization of the FMU state is not supported"))
    }
    fn deserialize(_bytes: &[u8]) -> ModelResult<Self> {
        Err(ModelError::error("serialization of the FMU state is not supported"))
    }
}
