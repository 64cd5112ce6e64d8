//! The variable table a model declares (through `#[derive(ModelVariables)]`), and the rules
//! of FMI 2.0 that follow from causality, variability and initial (from `fmi_standard`).

use fmi_standard::fmi2::{rules, Phase, ScalarType};
pub use fmi_standard::fmi2::{Causality, Initial, Variability};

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

impl VarType {
    /// The get/set function family (`fmi2GetReal`, ...; enumerations are Integers).
    #[inline]
    pub fn family(&self) -> ScalarType {
        self.scalar_type().function_type()
    }

    /// The type element of the modelDescription (`<Real>`, ..., `<Enumeration>`).
    #[inline]
    pub fn scalar_type(&self) -> ScalarType {
        match self {
            VarType::Real => ScalarType::Real,
            VarType::Integer => ScalarType::Integer,
            VarType::Boolean => ScalarType::Boolean,
            VarType::String => ScalarType::String,
            VarType::Enumeration(_) => ScalarType::Enumeration,
        }
    }

    /// The name of the get/set function family (`fmi2GetReal` for Real, ...).
    pub fn fmi_name(&self) -> &'static str {
        self.family().as_str()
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
    /// Model Exchange: this variable is the time derivative of the continuous state named
    /// here (`derivative_of = "x"` in the derive).
    pub derivative_of: Option<&'static str>,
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

    /// The `initial` in force: the declared one, else the FMI 2.0 default for causality and
    /// variability (section 2.2.7, [`rules::default_initial`]); `None` where the attribute is
    /// not allowed (inputs, independent).
    pub fn initial(&self) -> Option<Initial> {
        rules::effective_initial(self.causality, self.variability(), self.initial)
    }

    /// Whether the declaration is one FMI 2.0 allows ([`rules::check_variable`]): the
    /// causality × variability combination, a declared `initial`, continuous only for Reals.
    pub fn check(&self) -> Result<(), fmi_standard::fmi2::Violation> {
        rules::check_variable(
            self.ty.scalar_type(),
            self.causality,
            self.variability(),
            self.initial,
        )
    }

    /// Whether `fmi2Set*` may set this variable in `phase`: FMI 2.0's rule
    /// ([`rules::may_set`], the CS state table), and inputs also before initialization
    /// (FMI 2.0 leaves them out there, FMI 3.0 allows them; importers such as fmpy set
    /// input start values then).
    pub fn settable(&self, phase: Phase) -> bool {
        let variability = self.variability();
        rules::may_set(phase, self.causality, variability, self.initial())
            || (phase == Phase::Instantiated
                && self.causality == Causality::Input
                && variability != Variability::Constant)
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

/// A continuous state of a Model Exchange export: the indices (value reference - 1) of the
/// state variable and of its derivative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ContinuousState {
    pub state: usize,
    pub derivative: usize,
}

/// The continuous states the declaration names, in the order of their derivative variables
/// (the order of `ModelStructure/Derivatives`, of `fmi2GetContinuousStates` and
/// `fmi2GetDerivatives`). Empty for a model without `derivative_of`: Co-Simulation only.
pub fn continuous_states<M: ModelVariables>() -> Vec<ContinuousState> {
    let vars = M::variables();
    vars.iter()
        .enumerate()
        .filter_map(|(derivative, v)| {
            let state = M::index_of(v.derivative_of?).expect("checked by the derive");
            Some(ContinuousState { state, derivative })
        })
        .collect()
}
