//! How an isolated instance names the FMI call a request runs in its server: in the terms of
//! the FMU's FMI version, as the in-process instance would name it (its crash reports and
//! messages: [`crate::crash`]), so that an FMI 3.0 FMU's crash reads `fmi3DoStep`, not
//! `fmi2DoStep`.
//!
//! A name is only needed when a call fails (the server died, hung or broke the protocol), so
//! it is worked out then, from the request. An FMI 3.0 value request names the functions the
//! server calls for its variables' types (a Float32 output is read with fmi3GetFloat32, an
//! Int8 one with fmi3GetInt8; an array element is set by reading the array first); a request
//! over several types names each, in order, joined by "or": the server cannot say which
//! of them it was in.

use super::protocol::Request;
use crate::crash::fmi3 as c3;
use crate::fmi::model_description::fmi3::{Fmi3Extra, Fmi3Type};
use crate::fmi::model_description::ModelDescription;
use std::borrow::Cow;
use std::sync::Arc;

/// FMI 3.0 has no fmi2SetupExperiment: its values are arguments of
/// fmi3EnterInitializationMode, and the server only keeps them.
pub const FMI3_SETUP_EXPERIMENT: &str = "the experiment setup (no FMI 3.0 call)";

/// An FMI 3.0 Model Exchange step is the integrator's calls (the server cannot say which).
pub const FMI3_ME_STEP: &str = "a Model Exchange step (fmi3SetTime .. fmi3CompletedIntegratorStep)";

/// The FMU's FMI version, and what naming its calls needs.
pub enum Calls {
    Fmi2,
    Fmi3 {
        extra: Arc<Fmi3Extra>,
        /// whether the server runs the FMU as Co-Simulation (its default when offered)
        co_simulation: bool,
    },
}

impl Calls {
    /// The calls of the FMU `md` describes.
    pub fn of(md: &ModelDescription) -> Calls {
        match &md.fmi3 {
            Some(extra) => Calls::Fmi3 {
                extra: extra.clone(),
                co_simulation: md.co_simulation.is_some(),
            },
            None => Calls::Fmi2,
        }
    }

    /// The FMI function(s) `request` runs in the server.
    pub fn name(&self, request: &Request) -> Cow<'static, str> {
        match self {
            Calls::Fmi2 => Cow::Borrowed(fmi2(request)),
            Calls::Fmi3 {
                extra,
                co_simulation,
            } => fmi3(extra, *co_simulation, request),
        }
    }
}

fn fmi2(request: &Request) -> &'static str {
    match request {
        Request::Instantiate { .. } => "fmi2Instantiate",
        Request::SetupExperiment { .. } => "fmi2SetupExperiment",
        Request::EnterInitializationMode => "fmi2EnterInitializationMode",
        Request::ExitInitializationMode => "fmi2ExitInitializationMode",
        Request::Terminate => "fmi2Terminate",
        Request::GetReal(_) => "fmi2GetReal",
        Request::SetReal(..) => "fmi2SetReal",
        Request::GetInteger(_) => "fmi2GetInteger",
        Request::SetInteger(..) => "fmi2SetInteger",
        Request::GetBoolean(_) => "fmi2GetBoolean",
        Request::SetBoolean(..) => "fmi2SetBoolean",
        Request::GetString(_) => "fmi2GetString",
        Request::SetString(..) => "fmi2SetString",
        // a batched step too: the server cannot say which of set, step and get it was in
        Request::DoStep { .. } | Request::StepReal { .. } => "fmi2DoStep",
        Request::Free => "fmi2FreeInstance",
    }
}

/// The getter and setter of an FMI 3.0 type (as [`crate::fmi::fmi3`]'s values use them).
fn accessors(ty: Fmi3Type) -> (usize, usize) {
    match ty {
        Fmi3Type::Float32 => (c3::GET_FLOAT32, c3::SET_FLOAT32),
        Fmi3Type::Float64 => (c3::GET_FLOAT64, c3::SET_FLOAT64),
        Fmi3Type::Int8 => (c3::GET_INT8, c3::SET_INT8),
        Fmi3Type::UInt8 => (c3::GET_UINT8, c3::SET_UINT8),
        Fmi3Type::Int16 => (c3::GET_INT16, c3::SET_INT16),
        Fmi3Type::UInt16 => (c3::GET_UINT16, c3::SET_UINT16),
        Fmi3Type::Int32 => (c3::GET_INT32, c3::SET_INT32),
        Fmi3Type::UInt32 => (c3::GET_UINT32, c3::SET_UINT32),
        // an Enumeration is an Int64
        Fmi3Type::Int64 | Fmi3Type::Enumeration => (c3::GET_INT64, c3::SET_INT64),
        Fmi3Type::UInt64 => (c3::GET_UINT64, c3::SET_UINT64),
        Fmi3Type::Boolean => (c3::GET_BOOLEAN, c3::SET_BOOLEAN),
        Fmi3Type::String => (c3::GET_STRING, c3::SET_STRING),
        Fmi3Type::Binary => (c3::GET_BINARY, c3::SET_BINARY),
    }
}

/// Which values a request moves, for the types it may read or write.
#[derive(Clone, Copy)]
enum Kind {
    Real,
    Integer,
    Boolean,
    /// Strings, Binaries, and integers too wide for an i32 (as text)
    String,
}

impl Kind {
    fn carries(self, ty: Fmi3Type) -> bool {
        match self {
            Kind::Real => matches!(ty, Fmi3Type::Float32 | Fmi3Type::Float64),
            Kind::Integer => ty.int_range().is_some(),
            Kind::Boolean => ty == Fmi3Type::Boolean,
            Kind::String => {
                matches!(ty, Fmi3Type::String | Fmi3Type::Binary) || ty.is_wide_integer()
            }
        }
    }

    /// What a request of this kind calls when it finds none of its variables.
    fn default_calls(self) -> (usize, usize) {
        match self {
            Kind::Real => (c3::GET_FLOAT64, c3::SET_FLOAT64),
            Kind::Integer => (c3::GET_INT32, c3::SET_INT32),
            Kind::Boolean => (c3::GET_BOOLEAN, c3::SET_BOOLEAN),
            Kind::String => (c3::GET_STRING, c3::SET_STRING),
        }
    }
}

/// The functions a get (`set: false`) or set of `vr` calls, in order, each once.
fn value_calls(extra: &Fmi3Extra, kind: Kind, set: bool, vr: &[u32]) -> Cow<'static, str> {
    let mut calls: Vec<usize> = Vec::new();
    let mut add = |c: usize| {
        if !calls.contains(&c) {
            calls.push(c);
        }
    };
    for var in vr.iter().filter_map(|&r| extra.vars.get(r as usize)) {
        if !kind.carries(var.ty) {
            continue; // refused with a message before any call
        }
        let (get, put) = accessors(var.ty);
        if !set {
            add(get);
            continue;
        }
        // an array element is set by reading the array, changing it and writing it (a
        // Binary array element is refused)
        if var.element.is_some() && var.ty != Fmi3Type::Binary {
            add(get);
        }
        add(put);
    }
    let (get, put) = kind.default_calls();
    match calls.as_slice() {
        [] => Cow::Borrowed(c3::name(if set { put } else { get })),
        [one] => Cow::Borrowed(c3::name(*one)),
        many => Cow::Owned(
            many.iter()
                .map(|&c| c3::name(c))
                .collect::<Vec<_>>()
                .join(" or "),
        ),
    }
}

fn fmi3(extra: &Fmi3Extra, co_simulation: bool, request: &Request) -> Cow<'static, str> {
    let named = |call: usize| Cow::Borrowed(c3::name(call));
    match request {
        Request::Instantiate { .. } if co_simulation => named(c3::INSTANTIATE_CO_SIMULATION),
        Request::Instantiate { .. } => named(c3::INSTANTIATE_MODEL_EXCHANGE),
        Request::SetupExperiment { .. } => Cow::Borrowed(FMI3_SETUP_EXPERIMENT),
        Request::EnterInitializationMode => named(c3::ENTER_INITIALIZATION_MODE),
        Request::ExitInitializationMode => named(c3::EXIT_INITIALIZATION_MODE),
        Request::Terminate => named(c3::TERMINATE),
        Request::GetReal(vr) => value_calls(extra, Kind::Real, false, vr),
        Request::SetReal(vr, _) => value_calls(extra, Kind::Real, true, vr),
        Request::GetInteger(vr) => value_calls(extra, Kind::Integer, false, vr),
        Request::SetInteger(vr, _) => value_calls(extra, Kind::Integer, true, vr),
        Request::GetBoolean(vr) => value_calls(extra, Kind::Boolean, false, vr),
        Request::SetBoolean(vr, _) => value_calls(extra, Kind::Boolean, true, vr),
        Request::GetString(vr) => value_calls(extra, Kind::String, false, vr),
        Request::SetString(vr, _) => value_calls(extra, Kind::String, true, vr),
        // a batched step too: the server cannot say which of set, step and get it was in
        Request::DoStep { .. } | Request::StepReal { .. } if co_simulation => named(c3::DO_STEP),
        Request::DoStep { .. } | Request::StepReal { .. } => Cow::Borrowed(FMI3_ME_STEP),
        Request::Free => named(c3::FREE_INSTANCE),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD3: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{t}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <Float64 name="x" valueReference="1" causality="output" variability="continuous"/>
    <Float32 name="f" valueReference="2" causality="output" variability="continuous"/>
    <Int8 name="i8" valueReference="3" causality="output" variability="discrete"/>
    <Int32 name="i32" valueReference="4" causality="output" variability="discrete"/>
    <UInt64 name="u64" valueReference="5" causality="output" variability="discrete"/>
    <Boolean name="b" valueReference="6" causality="output" variability="discrete"/>
    <String name="s" valueReference="7" causality="parameter" variability="fixed"><Start value="a"/></String>
    <Binary name="bin" valueReference="8" causality="parameter" variability="fixed"><Start value="00"/></Binary>
    <Float64 name="a" valueReference="9" causality="parameter" variability="tunable" start="1 2">
      <Dimension start="2"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/><Output valueReference="2"/><Output valueReference="3"/>
    <Output valueReference="4"/><Output valueReference="5"/><Output valueReference="6"/>
  </ModelStructure>
</fmiModelDescription>"#;

    fn calls3(xml: &str) -> (Calls, ModelDescription) {
        let md = ModelDescription::parse(xml, "m.fmu/modelDescription.xml").unwrap();
        (Calls::of(&md), md)
    }

    /// The master's value reference of the variable named `name`.
    fn vr(md: &ModelDescription, name: &str) -> u32 {
        md.variables.iter().position(|v| v.name == name).unwrap() as u32
    }

    #[test]
    fn fmi3_calls_are_named_as_fmi3_names_them() {
        let (calls, md) = calls3(MD3);
        let name = |r: &Request| calls.name(r).into_owned();
        assert_eq!(name(&Request::DoStep { t: 0.0, h: 0.1 }), "fmi3DoStep");
        let x = [vr(&md, "x")];
        let step = Request::StepReal {
            in_vr: Cow::Borrowed(&[]),
            inputs: Cow::Borrowed(&[]),
            t: 0.0,
            h: 0.1,
            out_vr: Cow::Borrowed(&x),
        };
        assert_eq!(name(&step), "fmi3DoStep");
        let inst = Request::Instantiate {
            fmu: "m.fmu".into(),
            label: "m".into(),
            name: "m".into(),
            logging_on: false,
            log_level: 0,
        };
        assert_eq!(name(&inst), "fmi3InstantiateCoSimulation");
        assert_eq!(
            name(&Request::EnterInitializationMode),
            "fmi3EnterInitializationMode"
        );
        assert_eq!(
            name(&Request::ExitInitializationMode),
            "fmi3ExitInitializationMode"
        );
        assert_eq!(name(&Request::Terminate), "fmi3Terminate");
        assert_eq!(name(&Request::Free), "fmi3FreeInstance");
        let setup = Request::SetupExperiment {
            tolerance: None,
            start: 0.0,
            stop: None,
        };
        assert_eq!(name(&setup), FMI3_SETUP_EXPERIMENT);
        assert!(!name(&setup).contains("fmi2"));
    }

    #[test]
    fn fmi3_value_calls_are_the_getters_and_setters_of_their_types() {
        let (calls, md) = calls3(MD3);
        let name = |r: &Request| calls.name(r).into_owned();
        let v = |names: &[&str]| names.iter().map(|n| vr(&md, n)).collect::<Vec<u32>>();
        let get_real = |names: &[&str]| name(&Request::GetReal(Cow::Owned(v(names))));
        let set_real = |names: &[&str]| {
            let vr = v(names);
            let values = vec![0.0; vr.len()];
            name(&Request::SetReal(Cow::Owned(vr), Cow::Owned(values)))
        };
        assert_eq!(get_real(&["x"]), "fmi3GetFloat64");
        assert_eq!(set_real(&["x"]), "fmi3SetFloat64");
        assert_eq!(get_real(&["f"]), "fmi3GetFloat32");
        assert_eq!(
            get_real(&["x", "f", "x"]),
            "fmi3GetFloat64 or fmi3GetFloat32"
        );
        // an array element: read the array, then write it
        assert_eq!(get_real(&["a[1]"]), "fmi3GetFloat64");
        assert_eq!(set_real(&["a[2]"]), "fmi3GetFloat64 or fmi3SetFloat64");
        // no variable known: what a Real's request calls first
        assert_eq!(get_real(&[]), "fmi3GetFloat64");
        assert_eq!(
            name(&Request::GetReal(Cow::Owned(vec![999]))),
            "fmi3GetFloat64"
        );

        let get_int = |names: &[&str]| name(&Request::GetInteger(Cow::Owned(v(names))));
        assert_eq!(get_int(&["i32"]), "fmi3GetInt32");
        assert_eq!(get_int(&["i8", "i32"]), "fmi3GetInt8 or fmi3GetInt32");
        let vr8 = v(&["i8"]);
        let set8 = Request::SetInteger(Cow::Owned(vr8), Cow::Owned(vec![1]));
        assert_eq!(name(&set8), "fmi3SetInt8");
        let b = Request::GetBoolean(Cow::Owned(v(&["b"])));
        assert_eq!(name(&b), "fmi3GetBoolean");
        let s = Request::GetString(Cow::Owned(v(&["s", "bin", "u64"])));
        assert_eq!(name(&s), "fmi3GetString or fmi3GetBinary or fmi3GetUInt64");
        let set_s = Request::SetString(Cow::Owned(v(&["bin"])), Cow::Owned(vec!["00".into()]));
        assert_eq!(name(&set_s), "fmi3SetBinary");
    }

    #[test]
    fn an_fmi3_model_exchange_fmu_names_its_instantiation_and_step() {
        let xml = MD3.replace(
            r#"<CoSimulation modelIdentifier="m"/>"#,
            r#"<ModelExchange modelIdentifier="m"/>"#,
        );
        let (calls, _) = calls3(&xml);
        let inst = Request::Instantiate {
            fmu: "m.fmu".into(),
            label: "m".into(),
            name: "m".into(),
            logging_on: false,
            log_level: 0,
        };
        assert_eq!(calls.name(&inst), "fmi3InstantiateModelExchange");
        assert_eq!(
            calls.name(&Request::DoStep { t: 0.0, h: 0.1 }),
            FMI3_ME_STEP
        );
    }

    #[test]
    fn fmi2_calls_keep_their_fmi2_names() {
        let name = |r: &Request| Calls::Fmi2.name(r).into_owned();
        assert_eq!(name(&Request::DoStep { t: 0.0, h: 0.1 }), "fmi2DoStep");
        let step = Request::StepReal {
            in_vr: Cow::Borrowed(&[]),
            inputs: Cow::Borrowed(&[]),
            t: 0.0,
            h: 0.1,
            out_vr: Cow::Borrowed(&[]),
        };
        assert_eq!(name(&step), "fmi2DoStep");
        assert_eq!(name(&Request::GetReal(Cow::Borrowed(&[1]))), "fmi2GetReal");
        let setup = Request::SetupExperiment {
            tolerance: None,
            start: 0.0,
            stop: None,
        };
        assert_eq!(name(&setup), "fmi2SetupExperiment");
        assert_eq!(name(&Request::Free), "fmi2FreeInstance");
    }
}
