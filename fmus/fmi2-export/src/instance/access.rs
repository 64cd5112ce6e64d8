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
    /// Check a whole `fmi2Set*` request before changing anything, so a refused call sets nothing.
    fn check_set(&self, function: &str, vrs: &[u32], family: VarType) -> Result<bool, Status> {
        self.check_state(function, allowed::SET)?;
        let mut parameters = false;
        for &vr in vrs {
            let Some((_, info)) = lookup::<M>(vr) else {
                return Err(self.refuse(
                    function,
                    format!(
                        "unknown value reference {vr} (this FMU has 1..={})",
                        M::variables().len()
                    ),
                ));
            };
            if !same_family(&info.ty, &family) {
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

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        const F: &str = "fmi2SetReal";
        let parameters = match self.check_set(F, vrs, VarType::Real) {
            Ok(p) => p,
            Err(s) => return s,
        };
        for (&vr, &v) in vrs.iter().zip(values) {
            let (_, info) = lookup::<M>(vr).expect("checked");
            if !v.is_finite() {
                return self.refuse(
                    F,
                    format!("\"{}\" = {v} refused: values must be finite", info.name),
                );
            }
            if info.min.is_some_and(|min| v < min) || info.max.is_some_and(|max| v > max) {
                return self.refuse(
                    F,
                    format!(
                        "\"{}\" = {v} is outside its range [{}, {}]",
                        info.name,
                        info.min.unwrap_or(f64::NEG_INFINITY),
                        info.max.unwrap_or(f64::INFINITY)
                    ),
                );
            }
        }
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_real(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        const F: &str = "fmi2SetInteger";
        let parameters = match self.check_set(F, vrs, VarType::Integer) {
            Ok(p) => p,
            Err(s) => return s,
        };
        for (&vr, &v) in vrs.iter().zip(values) {
            let (_, info) = lookup::<M>(vr).expect("checked");
            let out_of_range = match info.ty {
                VarType::Enumeration(e) => e.item(v).is_none(),
                _ => {
                    info.min.is_some_and(|min| (v as f64) < min)
                        || info.max.is_some_and(|max| (v as f64) > max)
                }
            };
            if out_of_range {
                return self.refuse(F, format!("\"{}\" = {v} is out of range", info.name));
            }
        }
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_integer(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        const F: &str = "fmi2SetBoolean";
        let parameters = match self.check_set(F, vrs, VarType::Boolean) {
            Ok(p) => p,
            Err(s) => return s,
        };
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_boolean(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        const F: &str = "fmi2SetString";
        let parameters = match self.check_set(F, vrs, VarType::String) {
            Ok(p) => p,
            Err(s) => return s,
        };
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_string(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    /// Common part of every `fmi2Get*`: state, freshness, and each value reference's type.
    fn check_get(&mut self, function: &str, vrs: &[u32], family: VarType) -> Result<(), Status> {
        self.check_state(function, allowed::GET)?;
        for &vr in vrs {
            match lookup::<M>(vr) {
                None => {
                    return Err(self.refuse(
                        function,
                        format!(
                            "unknown value reference {vr} (this FMU has 1..={})",
                            M::variables().len()
                        ),
                    ))
                }
                Some((_, info)) if !same_family(&info.ty, &family) => {
                    return Err(self.refuse(
                        function,
                        format!(
                            "value reference {vr} is \"{}\", a {} variable, not {}",
                            info.name,
                            info.ty.fmi_name(),
                            family.fmi_name()
                        ),
                    ))
                }
                _ => {}
            }
        }
        self.refresh(function)?;
        self.model.outputs_requested(vrs);
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        if let Err(s) = self.check_get("fmi2GetReal", vrs, VarType::Real) {
            return s;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.model.get_real(vr as usize - 1).expect("checked");
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        if let Err(s) = self.check_get("fmi2GetInteger", vrs, VarType::Integer) {
            return s;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.model.get_integer(vr as usize - 1).expect("checked");
        }
        Status::Ok
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        if let Err(s) = self.check_get("fmi2GetBoolean", vrs, VarType::Boolean) {
            return s;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.model.get_boolean(vr as usize - 1).expect("checked");
        }
        Status::Ok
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
