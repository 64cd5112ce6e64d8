//! The variable table a model declares (through `#[derive(ModelVariables)]`), and the rules
//! of FMI 2.0 that follow from causality, variability and initial.

/// FMI 2.0 `causality`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// An enumeration type (`TypeDefinitions/SimpleType/Enumeration`).
#[derive(Debug)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    /// (name, value, description) of each item.
    pub items: &'static [(&'static str, i32, &'static str)],
}

impl EnumType {
    pub fn item(&self, value: i32) -> Option<&'static str> {
        self.items.iter().find(|i| i.1 == value).map(|i| i.0)
    }
}

/// A Rust enum exposed as an FMI Enumeration variable; declare it with [`crate::enumeration!`]
/// (a `#[repr(i32)]` enum whose discriminants are the FMI values).
pub trait Enumeration: Copy {
    const TYPE: &'static EnumType;
    fn to_i32(self) -> i32;
    fn from_i32(value: i32) -> Option<Self>;
}

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration(&'static EnumType),
}

/// The get/set function family of a variable (`fmi2GetReal`, ...; enumerations are Integers).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    /// The get/set function family.
    #[inline]
    pub fn family(&self) -> Family {
        match self {
            VarType::Real => Family::Real,
            VarType::Integer | VarType::Enumeration(_) => Family::Integer,
            VarType::Boolean => Family::Boolean,
            VarType::String => Family::String,
        }
    }

    /// The name of the get/set function family (`fmi2GetReal` for Real, ...).
    pub fn fmi_name(&self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer | VarType::Enumeration(_) => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// A start value as declared.
#[derive(Debug, Clone, Copy)]
pub enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One ScalarVariable, as declared on a model field.
#[derive(Debug)]
pub struct VariableInfo {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    /// `None`: the FMI default for the causality and type (see [`VariableInfo::variability`]).
    pub variability: Option<Variability>,
    /// `None`: the FMI default for causality and variability (see [`VariableInfo::initial`]).
    pub initial: Option<Initial>,
    pub ty: VarType,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    pub start: Option<StartValue>,
    /// For outputs: the variables (names) it depends on directly. `None`: on every input.
    pub depends_on: Option<&'static [&'static str]>,
}

impl VariableInfo {
    /// The variability in force: the declared one, else fixed for parameters,
    /// continuous for Real signals and discrete for the others.
    pub fn variability(&self) -> Variability {
        self.variability.unwrap_or(match self.causality {
            Causality::Parameter | Causality::CalculatedParameter => Variability::Fixed,
            _ => match self.ty {
                VarType::Real => Variability::Continuous,
                _ => Variability::Discrete,
            },
        })
    }

    /// The `initial` in force (FMI 2.0 section 2.2.7, table of defaults); `None` where the
    /// attribute is not allowed (inputs, independent, constants carry no `initial`).
    pub fn initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        match (self.causality, self.variability()) {
            (Causality::Input | Causality::Independent, _) => None,
            (_, Variability::Constant) => None,
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter | Causality::Output | Causality::Local, _) => {
                Some(Initial::Calculated)
            }
        }
    }

    /// Whether `fmi2Set*` may set this variable in the Instantiated state (FMI 2.0 CS
    /// state table, note 1: variability != constant and initial exact or approx; inputs too).
    pub fn settable_instantiated(&self) -> bool {
        self.variability() != Variability::Constant
            && (self.causality == Causality::Input
                || matches!(self.initial(), Some(Initial::Exact | Initial::Approx)))
    }

    /// Whether it may be set in Initialization Mode (note 2: initial exact, or an input).
    pub fn settable_initialization(&self) -> bool {
        self.variability() != Variability::Constant
            && (self.causality == Causality::Input || self.initial() == Some(Initial::Exact))
    }

    /// Whether it may be set between steps (note 3: inputs and tunable parameters).
    pub fn settable_step(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter
                && self.variability() == Variability::Tunable)
    }

    /// FMI 2.0 value reference: the position in the declaration, from 1.
    pub fn value_reference(index: usize) -> u32 {
        (index + 1) as u32
    }
}

/// What `#[derive(ModelVariables)]` generates: the table and the typed dispatch.
/// `index` is the position in [`ModelVariables::variables`] (value reference - 1).
pub trait ModelVariables: Sized {
    fn variables() -> &'static [VariableInfo];
    /// A fresh model with every declared start value applied.
    fn from_start_values() -> Self;
    fn get_real(&self, index: usize) -> Option<f64>;
    fn set_real(&mut self, index: usize, value: f64) -> bool;
    fn get_integer(&self, index: usize) -> Option<i32>;
    /// `false` also for a value outside an enumeration's items.
    fn set_integer(&mut self, index: usize, value: i32) -> bool;
    fn get_boolean(&self, index: usize) -> Option<bool>;
    fn set_boolean(&mut self, index: usize, value: bool) -> bool;
    fn get_string(&self, index: usize) -> Option<&str>;
    fn set_string(&mut self, index: usize, value: &str) -> bool;

    /// Index of the variable called `name`.
    fn index_of(name: &str) -> Option<usize> {
        Self::variables().iter().position(|v| v.name == name)
    }
}
