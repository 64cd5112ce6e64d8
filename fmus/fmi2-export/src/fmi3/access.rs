//! The FMI 3.0 get/set functions: the checks FMI 3.0 adds (`nValues`, each value
//! reference's FMI 3.0 type, the read-only `time`) in front of the FMI 2.0 accessors of the
//! shared instance. One generic reader and one writer do the pointer and state checks; each
//! type adds only its conversion.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::abi::{with_instance, TIME_VR};
use super::ffi::*;
use crate::abi::{c_str, slice, slice_mut};
use crate::instance::{allowed, Instance, State};
use crate::model::Model;
use crate::variables::{VarType, VariableInfo};

/// The FMI 3.0 type a value reference must have for a get/set function.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Float64,
    Int32,
    /// Enumerations, accessed with `fmi3GetInt64`/`fmi3SetInt64`.
    Int64,
    Boolean,
    String,
}

impl Kind {
    fn of(ty: &VarType) -> Kind {
        match ty {
            VarType::Real => Kind::Float64,
            VarType::Integer => Kind::Int32,
            VarType::Enumeration(_) => Kind::Int64,
            VarType::Boolean => Kind::Boolean,
            VarType::String => Kind::String,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Float64 => "Float64",
            Kind::Int32 => "Int32",
            Kind::Int64 => "Int64 (Enumeration)",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// The FMI 3.0 type of `vr` as this FMU declares it (`time` included).
fn kind_of<M: Model>(vr: fmi3ValueReference) -> Option<(Kind, &'static str)> {
    if vr == TIME_VR {
        return Some((Kind::Float64, "time"));
    }
    let index = (vr as usize).checked_sub(1)?;
    let info: &VariableInfo = M::variables().get(index)?;
    Some((Kind::of(&info.ty), info.name))
}

/// The checks every get/set does before the state machine sees the call: the state, then
/// `nValues` (these FMUs have scalars only: one value per value reference), then each value
/// reference's FMI 3.0 type. `time` may be read, never set.
fn check_access<M: Model>(
    inst: &Instance<M>,
    function: &str,
    states: &[State],
    vrs: &[fmi3ValueReference],
    n_values: usize,
    kind: Kind,
    set: bool,
) -> Result<(), Status> {
    inst.check_state(function, states)?;
    if n_values != vrs.len() {
        return Err(inst.refuse(
            function,
            format!(
                "nValues = {n_values} but nValueReferences = {} (every variable of this FMU is a scalar)",
                vrs.len()
            ),
        ));
    }
    for &vr in vrs {
        match kind_of::<M>(vr) {
            None => {
                return Err(inst.refuse(
                    function,
                    format!(
                        "unknown value reference {vr} (this FMU has 0..={})",
                        M::variables().len()
                    ),
                ))
            }
            Some((k, name)) if k != kind => {
                return Err(inst.refuse(
                    function,
                    format!(
                        "value reference {vr} is \"{name}\", a {} variable, not {}",
                        k.name(),
                        kind.name()
                    ),
                ))
            }
            _ if set && vr == TIME_VR => {
                return Err(inst.refuse(
                    function,
                    "\"time\" (value reference 0) is the independent variable: it cannot be set",
                ))
            }
            _ => {}
        }
    }
    Ok(())
}

/// A refusal for the types none of these FMUs has (Float32, Int8..UInt64 but Int32/Int64,
/// Binary, Clock): after the state check, any value reference is one of another type.
fn refuse_type<M: Model>(
    inst: &Instance<M>,
    function: &str,
    states: &[State],
    vrs: &[fmi3ValueReference],
    type_name: &str,
) -> Status {
    if let Err(s) = inst.check_state(function, states) {
        return s;
    }
    match vrs.first() {
        None => Status::Ok,
        Some(&vr) => match kind_of::<M>(vr) {
            None => inst.refuse(
                function,
                format!(
                    "unknown value reference {vr} (this FMU has 0..={})",
                    M::variables().len()
                ),
            ),
            Some((k, name)) => inst.refuse(
                function,
                format!(
                    "value reference {vr} is \"{name}\", a {} variable, not {type_name} (this FMU has no {type_name} variables)",
                    k.name()
                ),
            ),
        },
    }
}

const NULL_ARRAY: &str = "valueReferences or values is NULL with nValueReferences > 0";

/// An `fmi3Get<Type>`: the arrays, the state and the types checked, then `read` (the
/// type's FMI 2.0 accessor and conversion) fills `values`.
unsafe fn get<M: Model, T>(
    c: fmi3Instance,
    function: &'static str,
    kind: Kind,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    read: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Status,
) -> Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n_vr), slice_mut(values, n_values)) else {
                return inst.refuse(function, NULL_ARRAY);
            };
            match check_access(inst, function, allowed::GET, vrs, n_values, kind, false) {
                Ok(()) => read(inst, vrs, out),
                Err(s) => s,
            }
        })
    }
}

/// An `fmi3Set<Type>`: as [`get`], then `write` converts and sets `values`.
unsafe fn set<M: Model, T>(
    c: fmi3Instance,
    function: &'static str,
    kind: Kind,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    write: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Status,
) -> Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            let (Some(vrs), Some(v)) = (slice(vr, n_vr), slice(values, n_values)) else {
                return inst.refuse(function, NULL_ARRAY);
            };
            match check_access(inst, function, allowed::SET, vrs, n_values, kind, true) {
                Ok(()) => write(inst, vrs, v),
                Err(s) => s,
            }
        })
    }
}

/// `fmi3GetFloat64`: `time` is the core's, the others the model's.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut f64,
    n_values: usize,
) -> Status {
    let read = |inst: &mut Instance<M>, vrs: &[u32], out: &mut [f64]| {
        if !vrs.contains(&TIME_VR) {
            return inst.get_real(vrs, out);
        }
        let declared: Vec<u32> = vrs.iter().copied().filter(|&v| v != TIME_VR).collect();
        let mut got = vec![0.0; declared.len()];
        let s = inst.get_real(&declared, &mut got);
        if s != Status::Ok {
            return s;
        }
        let mut got = got.into_iter();
        for (o, &v) in out.iter_mut().zip(vrs) {
            *o = if v == TIME_VR {
                inst.time()
            } else {
                got.next().expect("one value per declared vr")
            };
        }
        Status::Ok
    };
    unsafe {
        get(
            c,
            "fmi3GetFloat64",
            Kind::Float64,
            vr,
            n_vr,
            values,
            n_values,
            read,
        )
    }
}

pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const f64,
    n_values: usize,
) -> Status {
    let write = |inst: &mut Instance<M>, vrs: &[u32], v: &[f64]| inst.set_real(vrs, v);
    unsafe {
        set(
            c,
            "fmi3SetFloat64",
            Kind::Float64,
            vr,
            n_vr,
            values,
            n_values,
            write,
        )
    }
}

pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut i32,
    n_values: usize,
) -> Status {
    let read = |inst: &mut Instance<M>, vrs: &[u32], out: &mut [i32]| inst.get_integer(vrs, out);
    unsafe {
        // (its FMI 2.0 worker serves Int32 and Int64 alike: names::SHARED)
        super::abi::as_fmi3::<M>(c, "fmi3GetInt32");
        get(
            c,
            "fmi3GetInt32",
            Kind::Int32,
            vr,
            n_vr,
            values,
            n_values,
            read,
        )
    }
}

pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const i32,
    n_values: usize,
) -> Status {
    let write = |inst: &mut Instance<M>, vrs: &[u32], v: &[i32]| inst.set_integer(vrs, v);
    unsafe {
        // (its FMI 2.0 worker serves Int32 and Int64 alike: names::SHARED)
        super::abi::as_fmi3::<M>(c, "fmi3SetInt32");
        set(
            c,
            "fmi3SetInt32",
            Kind::Int32,
            vr,
            n_vr,
            values,
            n_values,
            write,
        )
    }
}

/// `fmi3GetInt64`: the Enumeration variables (FMI 3.0 accesses them as Int64).
pub unsafe fn get_int64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut i64,
    n_values: usize,
) -> Status {
    let read = |inst: &mut Instance<M>, vrs: &[u32], out: &mut [i64]| {
        let mut got = vec![0i32; vrs.len()];
        let s = inst.get_integer(vrs, &mut got);
        if s == Status::Ok {
            for (o, g) in out.iter_mut().zip(got) {
                *o = g as i64;
            }
        }
        s
    };
    unsafe {
        // (its FMI 2.0 worker serves Int32 and Int64 alike: names::SHARED)
        super::abi::as_fmi3::<M>(c, "fmi3GetInt64");
        get(
            c,
            "fmi3GetInt64",
            Kind::Int64,
            vr,
            n_vr,
            values,
            n_values,
            read,
        )
    }
}

/// `fmi3SetInt64`: the Enumeration variables; a value outside the items (or outside i32) is
/// refused like `fmi2SetInteger` refuses it.
pub unsafe fn set_int64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const i64,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3SetInt64";
    let write = |inst: &mut Instance<M>, vrs: &[u32], v: &[i64]| {
        let mut narrow = Vec::with_capacity(v.len());
        for (&vr, &x) in vrs.iter().zip(v) {
            match i32::try_from(x) {
                Ok(x) => narrow.push(x),
                Err(_) => {
                    let name = kind_of::<M>(vr).map_or("?", |k| k.1);
                    return inst.refuse(F, format!("\"{name}\" = {x} is out of range"));
                }
            }
        }
        inst.set_integer(vrs, &narrow)
    };
    unsafe {
        // (its FMI 2.0 worker serves Int32 and Int64 alike: names::SHARED)
        super::abi::as_fmi3::<M>(c, F);
        set(c, F, Kind::Int64, vr, n_vr, values, n_values, write)
    }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> Status {
    let read = |inst: &mut Instance<M>, vrs: &[u32], out: &mut [bool]| inst.get_boolean(vrs, out);
    unsafe {
        get(
            c,
            "fmi3GetBoolean",
            Kind::Boolean,
            vr,
            n_vr,
            values,
            n_values,
            read,
        )
    }
}

/// `fmi3SetBoolean`, read as bytes: a C `bool` from the importer that is not 0 or 1 is not
/// UB here.
pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const u8,
    n_values: usize,
) -> Status {
    let write = |inst: &mut Instance<M>, vrs: &[u32], v: &[u8]| {
        let b: Vec<bool> = v.iter().map(|&x| x != 0).collect();
        inst.set_boolean(vrs, &b)
    };
    unsafe {
        set(
            c,
            "fmi3SetBoolean",
            Kind::Boolean,
            vr,
            n_vr,
            values,
            n_values,
            write,
        )
    }
}

pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> Status {
    let read =
        |inst: &mut Instance<M>, vrs: &[u32], out: &mut [fmi3String]| match inst.get_string(vrs) {
            Ok(strings) => {
                for (o, s) in out.iter_mut().zip(strings) {
                    *o = s.as_ptr();
                }
                Status::Ok
            }
            Err(s) => s,
        };
    unsafe {
        get(
            c,
            "fmi3GetString",
            Kind::String,
            vr,
            n_vr,
            values,
            n_values,
            read,
        )
    }
}

pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3SetString";
    let write = |inst: &mut Instance<M>, vrs: &[u32], v: &[fmi3String]| {
        let mut strings = Vec::with_capacity(v.len());
        for &p in v {
            // SAFETY: NUL-terminated strings from the importer (FMI contract).
            match unsafe { c_str(p) } {
                Some(s) => strings.push(s),
                None => return inst.refuse(F, "a value is NULL or not UTF-8"),
            }
        }
        inst.set_string(vrs, &strings)
    };
    unsafe { set(c, F, Kind::String, vr, n_vr, values, n_values, write) }
}

/// `fmi3Get*`/`fmi3Set*` of a type none of these FMUs has.
pub unsafe fn access_absent_type<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    type_name: &'static str,
    set: bool,
    vr: *const fmi3ValueReference,
    n_vr: usize,
) -> Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            let Some(vrs) = slice(vr, n_vr) else {
                return inst.refuse(
                    function,
                    "valueReferences is NULL with nValueReferences > 0",
                );
            };
            let states = if set { allowed::SET } else { allowed::GET };
            refuse_type(inst, function, states, vrs, type_name)
        })
    }
}
