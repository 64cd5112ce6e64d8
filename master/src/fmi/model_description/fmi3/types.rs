//! The FMI 3.0 value types and what an FMI 3.0 description adds to [`super::ModelDescription`].

use super::VarType;

/// The value types of FMI 3.0 (section 2.4.7), as the XML spells them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Fmi3Type {
    Float32,
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Enumeration,
}

impl Fmi3Type {
    pub const ALL: [Fmi3Type; 14] = [
        Fmi3Type::Float32,
        Fmi3Type::Float64,
        Fmi3Type::Int8,
        Fmi3Type::UInt8,
        Fmi3Type::Int16,
        Fmi3Type::UInt16,
        Fmi3Type::Int32,
        Fmi3Type::UInt32,
        Fmi3Type::Int64,
        Fmi3Type::UInt64,
        Fmi3Type::Boolean,
        Fmi3Type::String,
        Fmi3Type::Binary,
        Fmi3Type::Enumeration,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            Fmi3Type::Float32 => "Float32",
            Fmi3Type::Float64 => "Float64",
            Fmi3Type::Int8 => "Int8",
            Fmi3Type::UInt8 => "UInt8",
            Fmi3Type::Int16 => "Int16",
            Fmi3Type::UInt16 => "UInt16",
            Fmi3Type::Int32 => "Int32",
            Fmi3Type::UInt32 => "UInt32",
            Fmi3Type::Int64 => "Int64",
            Fmi3Type::UInt64 => "UInt64",
            Fmi3Type::Boolean => "Boolean",
            Fmi3Type::String => "String",
            Fmi3Type::Binary => "Binary",
            Fmi3Type::Enumeration => "Enumeration",
        }
    }

    pub(super) fn from_name(name: &str) -> Option<Fmi3Type> {
        Fmi3Type::ALL.into_iter().find(|t| t.as_str() == name)
    }

    /// The master's kind that holds every value of this type exactly.
    pub fn carrier(self) -> VarType {
        match self {
            Fmi3Type::Float32 | Fmi3Type::Float64 => VarType::Real,
            Fmi3Type::Int8
            | Fmi3Type::UInt8
            | Fmi3Type::Int16
            | Fmi3Type::UInt16
            | Fmi3Type::Int32 => VarType::Integer,
            Fmi3Type::Enumeration => VarType::Enumeration,
            Fmi3Type::UInt32 | Fmi3Type::Int64 | Fmi3Type::UInt64 => VarType::String,
            Fmi3Type::Boolean => VarType::Boolean,
            Fmi3Type::String | Fmi3Type::Binary => VarType::String,
        }
    }

    /// The range of an integer type (Enumeration: FMI 3.0's Int64 base, narrowed to the
    /// master's Integer), else None.
    pub fn int_range(self) -> Option<(i128, i128)> {
        Some(match self {
            Fmi3Type::Int8 => (i8::MIN as i128, i8::MAX as i128),
            Fmi3Type::UInt8 => (0, u8::MAX as i128),
            Fmi3Type::Int16 => (i16::MIN as i128, i16::MAX as i128),
            Fmi3Type::UInt16 => (0, u16::MAX as i128),
            Fmi3Type::Int32 | Fmi3Type::Enumeration => (i32::MIN as i128, i32::MAX as i128),
            Fmi3Type::UInt32 => (0, u32::MAX as i128),
            Fmi3Type::Int64 => (i64::MIN as i128, i64::MAX as i128),
            Fmi3Type::UInt64 => (0, u64::MAX as i128),
            _ => return None,
        })
    }

    /// Whether values travel as decimal text (the integers wider than the master's Integer).
    pub fn is_wide_integer(self) -> bool {
        matches!(self, Fmi3Type::UInt32 | Fmi3Type::Int64 | Fmi3Type::UInt64)
    }
}

impl std::fmt::Display for Fmi3Type {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One master variable of an FMI 3.0 FMU: a scalar, or one element of an array.
#[derive(Debug, Clone)]
pub struct Fmi3Var {
    pub ty: Fmi3Type,
    /// The FMU's value reference.
    pub vr: u32,
    /// 0-based element and the number of elements of its array (None: a scalar).
    pub element: Option<(usize, usize)>,
    /// `causality="structuralParameter"` (mapped to `Parameter` in the variable).
    pub structural: bool,
    /// For a structural parameter: the arrays whose dimension it gives.
    pub sizes: Vec<String>,
    /// An `<Alias>`: the master index of the variable (element) it is another name of.
    pub alias_of: Option<usize>,
}

/// The `<CoSimulation>` and `<ModelExchange>` capabilities of FMI 3.0 that FMI 2.0 has no word
/// for.
#[derive(Debug, Clone, Default)]
pub struct Fmi3Capabilities {
    pub has_event_mode: bool,
    pub provides_intermediate_update: bool,
    pub might_return_early_from_do_step: bool,
    pub can_return_early_after_intermediate_update: bool,
    pub provides_evaluate_discrete_states: bool,
    pub fixed_internal_step_size: Option<f64>,
    pub recommended_intermediate_input_smoothness: i32,
    pub provides_adjoint_derivatives: bool,
    pub has_model_exchange: bool,
    /// `<ModelExchange providesEvaluateDiscreteStates>` (cosim does not call it)
    pub me_provides_evaluate_discrete_states: bool,
    /// `<ModelExchange providesAdjointDerivatives>` (cosim does not use them)
    pub me_provides_adjoint_derivatives: bool,
}

/// What an FMI 3.0 description says beyond FMI 2.0's vocabulary.
#[derive(Debug, Clone, Default)]
pub struct Fmi3Extra {
    /// Parallel to [`ModelDescription::variables`].
    pub vars: Vec<Fmi3Var>,
    pub capabilities: Fmi3Capabilities,
    /// The number of arrays (variables with dimensions) among the FMU's variables.
    pub arrays: usize,
}
