//! The variable accessors of an instance (`fmi2Get*`/`fmi2Set*`): every request checked
//! whole (state, value references, types, settability, ranges) before anything changes.

use super::State::*;
use super::{allowed, Instance};
use crate::ffi::Status;
use crate::model::Model;
use crate::variables::{Causality, VarType, VariableInfo};
use fmi_standard::fmi2::Phase;
use std::ffi::CString;

/// Where a value reference points: its index in the table and its declaration.
fn lookup<M: Model>(vr: u32) -> Option<(usize, &'static VariableInfo)> {
    let index = (vr as usize).checked_sub(1)?;
    M::variables().get(index).map(|v| (index, v))
}

#[inline]
fn family_is_real(ty: &VarType) -> bool {
    matches!(ty, VarType::Real)
}

#[inline]
fn same_family(a: &VarType, b: &VarType) -> bool {
    a.family() == b.family()
}

impl<M: Model> Instance<M> {
    /// The declaration behind `vr`, refused when there is none or it is not of `family`.
    fn declared(
        &self,
        function: &str,
        vr: u32,
        family: &VarType,
    ) -> Result<&'static VariableInfo, Status> {
        let Some((_, info)) = lookup::<M>(vr) else {
            return Err(self.refuse(
                function,
                format!(
                    "unknown value reference {vr} (this FMU has 1..={})",
                    M::variables().len()
                ),
            ));
        };
        if !same_family(&info.ty, family) {
            return Err(self.refuse(
                function,
                format!(
                    "value reference {vr} is \"{}\", a {} variable, not {}",
                    info.name,
                    info.ty.fmi_name(),
                    family.fmi_name()
                ),
            ));
        }
        Ok(info)
    }

    /// Check a whole `fmi2Set*` request before changing anything, so a refused call sets nothing.
    fn check_set(&self, function: &str, vrs: &[u32], family: VarType) -> Result<bool, Status> {
        self.check_state(function, allowed::SET)?;
        let mut parameters = false;
        for &vr in vrs {
            let info = self.declared(function, vr, &family)?;
            let phase = match self.state {
                Instantiated => Phase::Instantiated,
                InitializationMode => Phase::InitializationMode,
                _ => Phase::StepMode,
            };
            if !info.settable(phase) {
                return Err(self.refuse(
                    function,
                    format!(
                        "\"{}\" ({:?}, {:?}) cannot be set in state {:?}",
                        info.name,
                        info.causality,
                        info.variability(),
                        self.state
                    ),
                ));
            }
            // FMI 2.0 ME: in Continuous-Time Mode only continuous inputs change
            if self.state == ContinuousTimeMode
                && !(info.causality == Causality::Input && family_is_real(&info.ty))
            {
                return Err(self.refuse(
                    function,
                    format!(
                        "\"{}\" ({:?}) cannot be set in ContinuousTimeMode (only continuous inputs; enter Event Mode first)",
                        info.name, info.causality
                    ),
                ));
            }
            parameters |= info.causality == Causality::Parameter;
        }
        Ok(parameters)
    }

    /// After new parameter values between steps: keep them only if the model accepts them.
    fn commit_set(&mut self, function: &str, backup: Option<M>) -> Status {
        self.dirty = true;
        if let Some(backup) = backup {
            if let Err(e) = self.model.validate() {
                self.model = backup;
                return self.refuse(function, e);
            }
        }
        Status::Ok
    }

    fn backup_if(&self, parameters: bool) -> Option<M> {
        (parameters && matches!(self.state, StepComplete | EventMode)).then(|| self.model.clone())
    }

    /// An `fmi2Set*` of `family`: the request checked whole ([`Self::check_set`]), then each
    /// value (`refusal`: why it is refused, if it is), and only then set.
    fn set_values<T: Copy>(
        &mut self,
        function: &str,
        family: VarType,
        vrs: &[u32],
        values: &[T],
        refusal: impl Fn(&VariableInfo, T) -> Option<String>,
        set: impl Fn(&mut M, usize, T) -> bool,
    ) -> Status {
        let parameters = match self.check_set(function, vrs, family) {
            Ok(p) => p,
            Err(s) => return s,
        };
        for (&vr, &v) in vrs.iter().zip(values) {
            let (_, info) = lookup::<M>(vr).expect("checked");
            if let Some(why) = refusal(info, v) {
                return self.refuse(function, why);
            }
        }
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            set(&mut self.model, vr as usize - 1, v);
        }
        self.commit_set(function, backup)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let refusal = |info: &VariableInfo, v: f64| {
            if !v.is_finite() {
                Some(format!(
                    "\"{}\" = {v} refused: values must be finite",
                    info.name
                ))
            } else if info.min.is_some_and(|min| v < min) || info.max.is_some_and(|max| v > max) {
                Some(format!(
                    "\"{}\" = {v} is outside its range [{}, {}]",
                    info.name,
                    info.min.unwrap_or(f64::NEG_INFINITY),
                    info.max.unwrap_or(f64::INFINITY)
                ))
            } else {
                None
            }
        };
        self.set_values(
            "fmi2SetReal",
            VarType::Real,
            vrs,
            values,
            refusal,
            M::set_real,
        )
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let refusal = |info: &VariableInfo, v: i32| {
            let out_of_range = match info.ty {
                VarType::Enumeration(e) => e.item(v).is_none(),
                _ => {
                    info.min.is_some_and(|min| (v as f64) < min)
                        || info.max.is_some_and(|max| (v as f64) > max)
                }
            };
            out_of_range.then(|| format!("\"{}\" = {v} is out of range", info.name))
        };
        self.set_values(
            "fmi2SetInteger",
            VarType::Integer,
            vrs,
            values,
            refusal,
            M::set_integer,
        )
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        self.set_values(
            "fmi2SetBoolean",
            VarType::Boolean,
            vrs,
            values,
            |_, _| None,
            M::set_boolean,
        )
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        self.set_values(
            "fmi2SetString",
            VarType::String,
            vrs,
            values,
            |_, _| None,
            M::set_string,
        )
    }

    /// Common part of every `fmi2Get*`: state, freshness, and each value reference's type.
    fn check_get(&mut self, function: &str, vrs: &[u32], family: VarType) -> Result<(), Status> {
        self.check_state(function, allowed::GET)?;
        for &vr in vrs {
            self.declared(function, vr, &family)?;
        }
        self.refresh(function)?;
        self.model.outputs_requested(vrs);
        Ok(())
    }

    /// An `fmi2Get*` of `family`: each value read by `get`.
    fn get_values<T>(
        &mut self,
        function: &str,
        family: VarType,
        vrs: &[u32],
        out: &mut [T],
        get: impl Fn(&M, usize) -> Option<T>,
    ) -> Status {
        if let Err(s) = self.check_get(function, vrs, family) {
            return s;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = get(&self.model, vr as usize - 1).expect("checked");
        }
        Status::Ok
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get_values("fmi2GetReal", VarType::Real, vrs, out, M::get_real)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values("fmi2GetInteger", VarType::Integer, vrs, out, M::get_integer)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        self.get_values("fmi2GetBoolean", VarType::Boolean, vrs, out, M::get_boolean)
    }

    /// The returned pointers stay valid until the next `fmi2GetString` on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[CString], Status> {
        self.check_get("fmi2GetString", vrs, VarType::String)?;
        self.strings.clear();
        for &vr in vrs {
            let s = self.model.get_string(vr as usize - 1).expect("checked");
            self.strings
                .push(CString::new(s.replace('\0', " ")).expect("no NUL"));
        }
        Ok(&self.strings)
    }
}
