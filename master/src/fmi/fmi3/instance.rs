//! One instance of an FMI 3.0 Co-Simulation FMU behind the master's [`Instance`].
//!
//! The master's value references are positions in the description's variables; each names an
//! FMU variable (or one element of an array) of an exact FMI 3.0 type
//! ([`Fmi3Var`]). Values cross in the master's four kinds: a Float32 is widened exactly on
//! get and rounded to the nearest Float32 on set; integers narrower than 32 bits are
//! range-checked on set; UInt32/Int64/UInt64 cross as decimal text and Binary as hexadecimal
//! text. A value that does not fit is refused with the variable, its type's range and the time.

use super::ffi::{self, Vr, DISCARD, FATAL, OK, WARNING};
use super::Api;
use crate::error::{Error, Result};
use crate::fmi::instance::{Instance, StepOutcome, StepResult};
use crate::fmi::model_description::fmi3::{Fmi3Extra, Fmi3Type, Fmi3Var};
use crate::fmi::model_description::{ModelDescription, StartValue};
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::{Arc, Mutex};

/// Where an instance's messages go: errors are held back and reported with the failing call.
struct LogEnv {
    name: String,
    held: Mutex<Vec<String>>,
}

/// The most bytes of one message kept.
const MAX_MESSAGE: usize = 2000;
/// The most messages held for one failing call.
const MAX_HELD: usize = 8;

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: ffi::Status,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env is the LogEnv registered with this instance, alive as long as it.
        let env = unsafe { &*(env as *const LogEnv) };
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: a NUL-terminated string from the FMU, checked non-null.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let mut message = text(message).replace(['\n', '\r'], " ");
        if message.len() > MAX_MESSAGE {
            let mut end = MAX_MESSAGE;
            while !message.is_char_boundary(end) {
                end -= 1;
            }
            message.truncate(end);
            message.push_str("... [cut]");
        }
        if status >= ffi::ERROR {
            let mut held = env.held.lock().unwrap_or_else(|e| e.into_inner());
            if held.len() < MAX_HELD {
                held.push(message);
            }
        } else {
            let level = if status == OK {
                log::Level::Info
            } else {
                log::Level::Warn
            };
            log::log!(target: crate::fmi::fmi2::LOG_TARGET, level, "[{}] {} {}: {message}", env.name, ffi::status_name(status), text(category));
        }
    });
}

impl LogEnv {
    fn take_held(&self) -> String {
        let mut held = self.held.lock().unwrap_or_else(|e| e.into_inner());
        let h = std::mem::take(&mut *held);
        if h.is_empty() {
            String::new()
        } else {
            format!(" (FMU said: {})", h.join("; "))
        }
    }
}

/// One instance of an FMI 3.0 Co-Simulation FMU. Freed on drop.
pub struct Fmi3Instance {
    api: Arc<Api>,
    c: ffi::Instance,
    name: String,
    _c_name: CString,
    env: Box<LogEnv>,
    md: Arc<ModelDescription>,
    extra: Arc<Fmi3Extra>,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
    /// The time of the last communication point (for messages).
    time: f64,
    /// FMU value references of the current all-Float64 call (reused).
    vrs: Vec<Vr>,
}

// SAFETY: an instance is used by one thread at a time; FMI 3.0 allows that from any thread.
unsafe impl Send for Fmi3Instance {}

impl Fmi3Instance {
    pub(super) fn new(
        api: Arc<Api>,
        md: Arc<ModelDescription>,
        c_name: CString,
        token: &CStr,
        resources: &CStr,
        logging_on: bool,
    ) -> Result<Fmi3Instance> {
        let name = c_name.to_string_lossy().into_owned();
        let extra = md
            .fmi3
            .clone()
            .ok_or_else(|| Error::invalid(format!("{name}: not an FMI 3.0 description")))?;
        let env = Box::new(LogEnv {
            name: name.clone(),
            held: Mutex::new(Vec::new()),
        });
        // SAFETY: valid NUL-terminated strings; the environment lives (boxed) as long as the
        // instance; no intermediate variables, no intermediate-update callback.
        let c = unsafe {
            (api.f.instantiate)(
                c_name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                logging_on,
                false,
                false,
                std::ptr::null(),
                0,
                &*env as *const LogEnv as *mut c_void,
                Some(log_message),
                None,
            )
        };
        if c.is_null() {
            return Err(Error::Fmu(format!(
                "{name}: fmi3InstantiateCoSimulation failed{}",
                env.take_held()
            )));
        }
        Ok(Fmi3Instance {
            api,
            c,
            name,
            _c_name: c_name,
            env,
            md,
            extra,
            tolerance: None,
            start: 0.0,
            stop: None,
            time: 0.0,
            vrs: Vec::new(),
        })
    }

    #[inline(always)]
    fn check(&self, call: &str, status: ffi::Status) -> Result<ffi::Status> {
        if status == OK {
            Ok(OK)
        } else {
            self.check_other(call, status)
        }
    }

    #[cold]
    #[inline(never)]
    fn check_other(&self, call: &str, status: ffi::Status) -> Result<ffi::Status> {
        if status == FATAL {
            self.api
                .fatal
                .store(true, std::sync::atomic::Ordering::Relaxed);
        }
        match status {
            WARNING => Ok(status),
            DISCARD if call == "fmi3DoStep" => Ok(status),
            _ => Err(Error::Fmu(format!(
                "{}: {call} returned {}{}",
                self.name,
                ffi::status_name(status),
                self.env.take_held()
            ))),
        }
    }

    fn var(&self, vr: u32) -> Result<&Fmi3Var> {
        self.extra.vars.get(vr as usize).ok_or_else(|| {
            Error::invalid(format!(
                "{}: no variable has value reference {vr}",
                self.name
            ))
        })
    }

    fn var_name(&self, vr: u32) -> &str {
        self.md
            .variables
            .get(vr as usize)
            .map(|v| v.name.as_str())
            .unwrap_or("?")
    }

    /// All values of `var`'s FMU variable (one, or every element of its array).
    fn get_all<T: Copy + Default>(
        &self,
        f: ffi::Get<T>,
        call: &str,
        var: &Fmi3Var,
    ) -> Result<Vec<T>> {
        let n = var.element.map_or(1, |(_, n)| n);
        let mut out = vec![T::default(); n];
        // SAFETY: one value reference, `n` values to write.
        let s = unsafe { f(self.c, &var.vr, 1, out.as_mut_ptr(), n) };
        self.check(call, s)?;
        Ok(out)
    }

    /// One value of `var` (its element of the array).
    fn get_one<T: Copy + Default>(&self, f: ffi::Get<T>, call: &str, var: &Fmi3Var) -> Result<T> {
        let all = self.get_all(f, call, var)?;
        Ok(all[var.element.map_or(0, |(k, _)| k)])
    }

    /// Set one value of `var`: an array element by reading the array, changing it, writing it.
    fn set_one<T: Copy + Default>(
        &self,
        get: ffi::Get<T>,
        set: ffi::Set<T>,
        call: (&str, &str),
        var: &Fmi3Var,
        value: T,
    ) -> Result<()> {
        let mut all = match var.element {
            Some(_) => self.get_all(get, call.0, var)?,
            None => vec![value],
        };
        if let Some((k, _)) = var.element {
            all[k] = value;
        }
        // SAFETY: one value reference, all.len() values to read.
        let s = unsafe { set(self.c, &var.vr, 1, all.as_ptr(), all.len()) };
        self.check(call.1, s).map(drop)
    }

    /// A structural parameter keeps its start value: a change would resize arrays (or need
    /// configuration mode, which cosim does not use).
    fn structural(&self, vr: u32, var: &Fmi3Var, value: &str) -> Result<bool> {
        if !var.structural {
            return Ok(false);
        }
        let start = match &self.md.variables[vr as usize].start {
            Some(StartValue::Integer(i)) => Some(i.to_string()),
            Some(StartValue::String(s)) => Some(s.clone()),
            Some(StartValue::Real(x)) => Some(x.to_string()),
            Some(StartValue::Boolean(b)) => Some(b.to_string()),
            None => None,
        };
        if start.as_deref() == Some(value) {
            return Ok(true); // unchanged: nothing to set
        }
        let name = self.var_name(vr);
        let why = if var.sizes.is_empty() {
            "cosim does not change structural parameters (no configuration mode)".to_string()
        } else {
            format!(
                "it gives the dimension of {}, and cosim runs FMI 3.0 arrays with fixed dimensions",
                var.sizes.join(", ")
            )
        };
        Err(Error::invalid(format!(
            "{}: cannot set the structural parameter {name} to {value} (start {}): {why}",
            self.name,
            start.as_deref().unwrap_or("none")
        )))
    }

    #[cold]
    fn out_of_range(&self, vr: u32, ty: Fmi3Type, value: impl std::fmt::Display) -> Error {
        let range = match ty.int_range() {
            Some((lo, hi)) => format!("{lo}..={hi}"),
            None => format!("±{:e}", f32::MAX),
        };
        Error::invalid(format!(
            "{}: {value} does not fit {} ({ty}, {range}) at t = {}; refused",
            self.name,
            self.var_name(vr),
            self.time
        ))
    }

    #[cold]
    fn wrong_kind(&self, vr: u32, var: &Fmi3Var, kind: &str) -> Error {
        Error::invalid(format!(
            "{}: {} is {} variable, not read or written as {kind}",
            self.name,
            self.var_name(vr),
            crate::values::with_article(var.ty)
        ))
    }

    /// Set an integer of any width from its value (checked against the type's range).
    fn set_int(&self, vr: u32, var: &Fmi3Var, v: i128) -> Result<()> {
        let f = &self.api.f;
        let (lo, hi) = var
            .ty
            .int_range()
            .ok_or_else(|| self.wrong_kind(vr, var, "an integer"))?;
        if !(lo..=hi).contains(&v) {
            return Err(self.out_of_range(vr, var.ty, v));
        }
        if self.structural(vr, var, &v.to_string())? {
            return Ok(());
        }
        match var.ty {
            Fmi3Type::Int8 => self.set_one(
                f.get_int8,
                f.set_int8,
                ("fmi3GetInt8", "fmi3SetInt8"),
                var,
                v as i8,
            ),
            Fmi3Type::UInt8 => self.set_one(
                f.get_uint8,
                f.set_uint8,
                ("fmi3GetUInt8", "fmi3SetUInt8"),
                var,
                v as u8,
            ),
            Fmi3Type::Int16 => self.set_one(
                f.get_int16,
                f.set_int16,
                ("fmi3GetInt16", "fmi3SetInt16"),
                var,
                v as i16,
            ),
            Fmi3Type::UInt16 => self.set_one(
                f.get_uint16,
                f.set_uint16,
                ("fmi3GetUInt16", "fmi3SetUInt16"),
                var,
                v as u16,
            ),
            Fmi3Type::Int32 => self.set_one(
                f.get_int32,
                f.set_int32,
                ("fmi3GetInt32", "fmi3SetInt32"),
                var,
                v as i32,
            ),
            Fmi3Type::UInt32 => self.set_one(
                f.get_uint32,
                f.set_uint32,
                ("fmi3GetUInt32", "fmi3SetUInt32"),
                var,
                v as u32,
            ),
            Fmi3Type::Int64 | Fmi3Type::Enumeration => self.set_one(
                f.get_int64,
                f.set_int64,
                ("fmi3GetInt64", "fmi3SetInt64"),
                var,
                v as i64,
            ),
            Fmi3Type::UInt64 => self.set_one(
                f.get_uint64,
                f.set_uint64,
                ("fmi3GetUInt64", "fmi3SetUInt64"),
                var,
                v as u64,
            ),
            _ => Err(self.wrong_kind(vr, var, "an integer")),
        }
    }

    /// An integer of any width.
    fn get_int(&self, vr: u32, var: &Fmi3Var) -> Result<i128> {
        let f = &self.api.f;
        Ok(match var.ty {
            Fmi3Type::Int8 => self.get_one(f.get_int8, "fmi3GetInt8", var)? as i128,
            Fmi3Type::UInt8 => self.get_one(f.get_uint8, "fmi3GetUInt8", var)? as i128,
            Fmi3Type::Int16 => self.get_one(f.get_int16, "fmi3GetInt16", var)? as i128,
            Fmi3Type::UInt16 => self.get_one(f.get_uint16, "fmi3GetUInt16", var)? as i128,
            Fmi3Type::Int32 => self.get_one(f.get_int32, "fmi3GetInt32", var)? as i128,
            Fmi3Type::UInt32 => self.get_one(f.get_uint32, "fmi3GetUInt32", var)? as i128,
            Fmi3Type::Int64 | Fmi3Type::Enumeration => {
                self.get_one(f.get_int64, "fmi3GetInt64", var)? as i128
            }
            Fmi3Type::UInt64 => self.get_one(f.get_uint64, "fmi3GetUInt64", var)? as i128,
            _ => return Err(self.wrong_kind(vr, var, "an integer")),
        })
    }

    /// Whether every value reference is a scalar Float64 (the fast path: one call).
    fn all_float64(&mut self, vr: &[u32]) -> bool {
        self.vrs.clear();
        for &r in vr {
            match self.extra.vars.get(r as usize) {
                Some(v) if v.ty == Fmi3Type::Float64 && v.element.is_none() && !v.structural => {
                    self.vrs.push(v.vr)
                }
                _ => return false,
            }
        }
        true
    }

    /// Why a step ended other than fmi3OK with nothing set.
    #[cold]
    #[inline(never)]
    fn step_outcome(
        &mut self,
        status: ffi::Status,
        t: f64,
        h: f64,
        terminate: bool,
        early: bool,
        last: f64,
    ) -> Result<StepResult> {
        self.check("fmi3DoStep", status)?;
        let end = if last.is_finite() { last } else { t };
        if terminate {
            let said = self.env.take_held();
            if !said.is_empty() {
                log::warn!(target: crate::fmi::fmi2::LOG_TARGET, "[{}] simulation ended by the FMU{said}", self.name);
            }
            self.time = end;
            return Ok(StepResult::Terminated(end));
        }
        if status == DISCARD {
            return Err(Error::Fmu(format!(
                "{}: fmi3DoStep returned fmi3Discard at t = {t} (step size {h} refused, last successful time {last}){}",
                self.name,
                self.env.take_held()
            )));
        }
        if early && end < t + h {
            return Err(Error::Fmu(format!(
                "{}: fmi3DoStep returned early at t = {end} (step from {t} to {}), although early return was not allowed",
                self.name,
                t + h
            )));
        }
        self.time = t + h;
        Ok(StepResult::Completed)
    }
}

fn to_hex(bytes: &[u8]) -> String {
    let mut s = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        s.push_str(&format!("{b:02x}"));
    }
    s
}

fn from_hex(text: &str) -> Option<Vec<u8>> {
    let t = text.trim();
    let t = t.strip_prefix("0x").unwrap_or(t);
    if !t.len().is_multiple_of(2) {
        return None;
    }
    (0..t.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(t.get(i..i + 2)?, 16).ok())
        .collect()
}

impl Instance for Fmi3Instance {
    fn name(&self) -> &str {
        &self.name
    }

    /// FMI 3.0 takes these with fmi3EnterInitializationMode: kept until then.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        self.tolerance = tolerance;
        self.start = start;
        self.stop = stop;
        self.time = start;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: valid instance; plain values.
        let s = unsafe {
            (self.api.f.enter_initialization_mode)(
                self.c,
                self.tolerance.is_some(),
                self.tolerance.unwrap_or(0.0),
                self.start,
                self.stop.is_some(),
                self.stop.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", s).map(drop)
    }

    fn exit_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.exit_initialization_mode)(self.c) };
        self.check("fmi3ExitInitializationMode", s).map(drop)
    }

    fn terminate(&mut self) -> Result<()> {
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.terminate)(self.c) };
        self.check("fmi3Terminate", s).map(drop)
    }

    fn reset(&mut self) -> Result<()> {
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.reset)(self.c) };
        self.time = self.start;
        self.check("fmi3Reset", s).map(drop)
    }

    #[inline]
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        if self.all_float64(vr) {
            // SAFETY: both arrays hold vr.len() elements (scalars: one value each).
            let s = unsafe {
                (self.api.f.get_float64)(
                    self.c,
                    self.vrs.as_ptr(),
                    self.vrs.len(),
                    out.as_mut_ptr(),
                    out.len(),
                )
            };
            return self.check("fmi3GetFloat64", s).map(drop);
        }
        let f = &self.api.f;
        // the elements of one array come one after another: read the array once for them
        let mut array: Option<(u32, Vec<f64>)> = None;
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.var(r)?;
            *o = match var.ty {
                Fmi3Type::Float64 if var.element.is_some() => {
                    let k = var.element.map_or(0, |(k, _)| k);
                    match &array {
                        Some((avr, values)) if *avr == var.vr => values[k],
                        _ => {
                            let values = self.get_all(f.get_float64, "fmi3GetFloat64", var)?;
                            let v = values[k];
                            array = Some((var.vr, values));
                            v
                        }
                    }
                }
                Fmi3Type::Float64 => self.get_one(f.get_float64, "fmi3GetFloat64", var)?,
                Fmi3Type::Float32 => {
                    f64::from(self.get_one(f.get_float32, "fmi3GetFloat32", var)?)
                }
                _ => return Err(self.wrong_kind(r, var, "a Real")),
            };
        }
        Ok(())
    }

    #[inline]
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        if self.all_float64(vr) {
            // SAFETY: both arrays hold vr.len() elements (scalars: one value each).
            let s = unsafe {
                (self.api.f.set_float64)(
                    self.c,
                    self.vrs.as_ptr(),
                    self.vrs.len(),
                    values.as_ptr(),
                    values.len(),
                )
            };
            return self.check("fmi3SetFloat64", s).map(drop);
        }
        let f = &self.api.f;
        for (&r, &v) in vr.iter().zip(values) {
            let var = self.var(r)?;
            if self.structural(r, var, &v.to_string())? {
                continue;
            }
            match var.ty {
                Fmi3Type::Float64 => self.set_one(
                    f.get_float64,
                    f.set_float64,
                    ("fmi3GetFloat64", "fmi3SetFloat64"),
                    var,
                    v,
                )?,
                Fmi3Type::Float32 => {
                    // rounded to the nearest Float32 (ties to even)
                    let x = v as f32;
                    if x.is_infinite() && v.is_finite() {
                        return Err(self.out_of_range(r, var.ty, v));
                    }
                    self.set_one(
                        f.get_float32,
                        f.set_float32,
                        ("fmi3GetFloat32", "fmi3SetFloat32"),
                        var,
                        x,
                    )?
                }
                _ => return Err(self.wrong_kind(r, var, "a Real")),
            }
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.var(r)?;
            let v = self.get_int(r, var)?;
            *o = i32::try_from(v).map_err(|_| self.out_of_range(r, Fmi3Type::Int32, v))?;
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        for (&r, &v) in vr.iter().zip(values) {
            let var = self.var(r)?;
            self.set_int(r, var, v as i128)?;
        }
        Ok(())
    }

    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let f = &self.api.f;
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.var(r)?;
            if var.ty != Fmi3Type::Boolean {
                return Err(self.wrong_kind(r, var, "a Boolean"));
            }
            *o = self.get_one(f.get_boolean, "fmi3GetBoolean", var)? != 0;
        }
        Ok(())
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let f = &self.api.f;
        for (&r, &v) in vr.iter().zip(values) {
            let var = self.var(r)?;
            if var.ty != Fmi3Type::Boolean {
                return Err(self.wrong_kind(r, var, "a Boolean"));
            }
            if self.structural(r, var, &v.to_string())? {
                continue;
            }
            self.set_one(
                f.get_boolean,
                f.set_boolean,
                ("fmi3GetBoolean", "fmi3SetBoolean"),
                var,
                v as u8,
            )?;
        }
        Ok(())
    }

    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let f = &self.api.f;
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.var(r)?;
            o.clear();
            match var.ty {
                Fmi3Type::String => {
                    let p = self.get_one(f.get_string, "fmi3GetString", var)?;
                    if p.is_null() {
                        return Err(Error::Fmu(format!(
                            "{}: fmi3GetString returned NULL for {}, not a string",
                            self.name,
                            self.var_name(r)
                        )));
                    }
                    // SAFETY: checked non-null; valid until the FMU's next call.
                    o.push_str(&unsafe { CStr::from_ptr(p) }.to_string_lossy());
                }
                Fmi3Type::Binary => {
                    let n = var.element.map_or(1, |(_, n)| n);
                    let mut sizes = vec![0usize; n];
                    let mut ptrs = vec![std::ptr::null::<u8>(); n];
                    // SAFETY: one value reference, n sizes and pointers to write.
                    let s = unsafe {
                        (f.get_binary)(self.c, &var.vr, 1, sizes.as_mut_ptr(), ptrs.as_mut_ptr(), n)
                    };
                    self.check("fmi3GetBinary", s)?;
                    let k = var.element.map_or(0, |(k, _)| k);
                    if !ptrs[k].is_null() && sizes[k] > 0 {
                        // SAFETY: the FMU returned sizes[k] bytes at ptrs[k], valid until its next call.
                        let bytes = unsafe { std::slice::from_raw_parts(ptrs[k], sizes[k]) };
                        o.push_str(&to_hex(bytes));
                    }
                }
                t if t.is_wide_integer() => {
                    let v = self.get_int(r, var)?;
                    o.push_str(&v.to_string());
                }
                _ => return Err(self.wrong_kind(r, var, "a String")),
            }
        }
        Ok(())
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let f = &self.api.f;
        for (&r, v) in vr.iter().zip(values) {
            let var = self.var(r)?;
            match var.ty {
                Fmi3Type::String => {
                    if self.structural(r, var, v)? {
                        continue;
                    }
                    let c = CString::new(v.as_str()).map_err(|_| {
                        Error::invalid(format!("{}: a string value contains NUL", self.name))
                    })?;
                    if var.element.is_some() {
                        // keep the other elements: copy them out first
                        let all = self.get_all(f.get_string, "fmi3GetString", var)?;
                        let owned: Vec<CString> = all
                            .iter()
                            // SAFETY: strings from the FMU, copied before the next call.
                            .map(|&p| {
                                if p.is_null() {
                                    CString::default()
                                } else {
                                    unsafe { CStr::from_ptr(p) }.to_owned()
                                }
                            })
                            .collect();
                        let mut ptrs: Vec<*const c_char> =
                            owned.iter().map(|s| s.as_ptr()).collect();
                        ptrs[var.element.map_or(0, |(k, _)| k)] = c.as_ptr();
                        // SAFETY: one value reference, ptrs.len() strings alive during the call.
                        let s = unsafe {
                            (f.set_string)(self.c, &var.vr, 1, ptrs.as_ptr(), ptrs.len())
                        };
                        self.check("fmi3SetString", s)?;
                    } else {
                        let p = c.as_ptr();
                        // SAFETY: one value reference, one string alive during the call.
                        let s = unsafe { (f.set_string)(self.c, &var.vr, 1, &p, 1) };
                        self.check("fmi3SetString", s)?;
                    }
                }
                Fmi3Type::Binary => {
                    let bytes = from_hex(v).ok_or_else(|| {
                        Error::invalid(format!(
                            "{}: \"{v}\" is not hexadecimal bytes (the value of {}, a Binary variable)",
                            self.name,
                            self.var_name(r)
                        ))
                    })?;
                    if var.element.is_some() {
                        return Err(Error::invalid(format!(
                            "{}: {} is an element of a Binary array; cosim sets Binary scalars only",
                            self.name,
                            self.var_name(r)
                        )));
                    }
                    let (size, p) = (bytes.len(), bytes.as_ptr());
                    // SAFETY: one value reference, one buffer of `size` bytes alive during the call.
                    let s = unsafe { (f.set_binary)(self.c, &var.vr, 1, &size, &p, 1) };
                    self.check("fmi3SetBinary", s)?;
                }
                t if t.is_wide_integer() => {
                    let n = v.trim().parse::<i128>().map_err(|_| {
                        Error::invalid(format!(
                            "{}: \"{v}\" is not an integer (the value of {}, {} variable)",
                            self.name,
                            self.var_name(r),
                            crate::values::with_article(t)
                        ))
                    })?;
                    self.set_int(r, var, n)?;
                }
                _ => return Err(self.wrong_kind(r, var, "a String")),
            }
        }
        Ok(())
    }

    /// fmi3DoStep; only a status other than fmi3OK or a flag set leaves the fast path.
    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, t + h);
        // SAFETY: valid instance; the flags are valid places to write.
        let status = unsafe {
            (self.api.f.do_step)(
                self.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if status == OK && terminate == 0 && early == 0 {
            self.time = t + h;
            Ok(StepResult::Completed)
        } else {
            self.step_outcome(status, t, h, terminate != 0, early != 0, last)
                .map_err(Box::new)
        }
    }
}

impl Drop for Fmi3Instance {
    fn drop(&mut self) {
        if !self.api.fatal.load(std::sync::atomic::Ordering::Relaxed) {
            // SAFETY: created by fmi3InstantiateCoSimulation, freed exactly once.
            unsafe { (self.api.f.free_instance)(self.c) };
        }
        let said = self.env.take_held();
        if !said.is_empty() {
            log::warn!(target: crate::fmi::fmi2::LOG_TARGET, "[{}]{said}", self.name);
        }
    }
}
