//! Values of an FMI 3.0 instance in the master's four kinds.
//!
//! The master's value references are positions in the description's variables; each names an
//! FMU variable (or one element of an array) of an exact FMI 3.0 type
//! ([`Fmi3Var`]). Values cross in the master's four kinds: a Float32 is widened exactly on
//! get and rounded to the nearest Float32 on set; integers narrower than 32 bits are
//! range-checked on set; UInt32/Int64/UInt64 cross as decimal text and Binary as hexadecimal
//! text. A value that does not fit is refused with the variable, its type's range and the time.

use super::ffi;
use super::instance::Fmi3Instance;
use super::instance::NOT_FLOAT64;
use crate::crash::fmi3 as calls;
use crate::error::{Error, Result};
use crate::fmi::model_description::fmi3::{Fmi3Type, Fmi3Var};
use crate::fmi::model_description::StartValue;
use std::ffi::{c_char, CStr, CString};

/// The largest Binary value read from an FMU (its size is the FMU's word).
const MAX_BINARY: usize = 16 << 20;

/// `$body` with the getter, setter, their calls (in [`crate::crash::fmi3`]: sites and
/// names) and the Rust type of the integer FMI 3.0 type `$ty` (an Enumeration is an Int64);
/// `$other` for the types that are not integers.
macro_rules! with_int_type {
    ($f:expr, $ty:expr, $other:expr, |$get:ident, $set:ident, $calls:ident, $t:ident| $body:expr) => {
        with_int_type!(@ $f, $ty, $other, $get, $set, $calls, $t, $body;
            Int8 => get_int8, set_int8, GET_INT8, SET_INT8, i8;
            UInt8 => get_uint8, set_uint8, GET_UINT8, SET_UINT8, u8;
            Int16 => get_int16, set_int16, GET_INT16, SET_INT16, i16;
            UInt16 => get_uint16, set_uint16, GET_UINT16, SET_UINT16, u16;
            Int32 => get_int32, set_int32, GET_INT32, SET_INT32, i32;
            UInt32 => get_uint32, set_uint32, GET_UINT32, SET_UINT32, u32;
            Int64 | Enumeration => get_int64, set_int64, GET_INT64, SET_INT64, i64;
            UInt64 => get_uint64, set_uint64, GET_UINT64, SET_UINT64, u64;
        )
    };
    (@ $f:expr, $ty:expr, $other:expr, $get:ident, $set:ident, $calls:ident, $t:ident, $body:expr;
        $($($variant:ident)|+ => $g:ident, $s:ident, $gn:ident, $sn:ident, $rt:ty;)*) => {
        match $ty {
            $($(Fmi3Type::$variant)|+ => {
                #[allow(unused_variables)]
                let ($get, $set, $calls) =
                    ($f.$g, $f.$s, (crate::crash::fmi3::$gn, crate::crash::fmi3::$sn));
                #[allow(dead_code)]
                type $t = $rt;
                $body
            })*
            _ => $other,
        }
    };
}

impl Fmi3Instance {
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

    /// All values of `var`'s FMU variable (one, or every element of its array); `call` is
    /// `f`'s, one of [`crate::crash::fmi3`]'s.
    fn get_all<T: Copy + Default>(
        &self,
        f: ffi::Get<T>,
        call: usize,
        var: &Fmi3Var,
    ) -> Result<Vec<T>> {
        let n = var.element.map_or(1, |(_, n)| n);
        let mut out = vec![T::default(); n];
        crate::crash::at(&self.sites[call]);
        // SAFETY: one value reference, `n` values to write.
        let s = unsafe { f(self.c, &var.vr, 1, out.as_mut_ptr(), n) };
        crate::crash::leave();
        self.check(calls::name(call), s)?;
        Ok(out)
    }

    /// One value of `var` (its element of the array).
    fn get_one<T: Copy + Default>(&self, f: ffi::Get<T>, call: usize, var: &Fmi3Var) -> Result<T> {
        let all = self.get_all(f, call, var)?;
        Ok(all[var.element.map_or(0, |(k, _)| k)])
    }

    /// Set one value of `var`: an array element by reading the array, changing it, writing it.
    fn set_one<T: Copy + Default>(
        &self,
        get: ffi::Get<T>,
        set: ffi::Set<T>,
        call: (usize, usize),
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
        crate::crash::at(&self.sites[call.1]);
        // SAFETY: one value reference, all.len() values to read.
        let s = unsafe { set(self.c, &var.vr, 1, all.as_ptr(), all.len()) };
        crate::crash::leave();
        self.check(calls::name(call.1), s).map(drop)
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
        with_int_type!(
            self.api.f,
            var.ty,
            Err(self.wrong_kind(vr, var, "an integer")),
            |get, set, calls, T| self.set_one(get, set, calls, var, v as T)
        )
    }

    /// An integer of any width.
    fn get_int(&self, vr: u32, var: &Fmi3Var) -> Result<i128> {
        with_int_type!(
            self.api.f,
            var.ty,
            Err(self.wrong_kind(vr, var, "an integer")),
            |get, _set, calls, T| self.get_one(get, calls.0, var).map(i128::from)
        )
    }

    /// Whether every value reference is a scalar Float64 (the fast path: one call).
    /// (Through [`Fmi3Instance::float64_vr`]: four bytes per variable rather than its
    /// [`Fmi3Var`], on every step.)
    #[inline]
    fn all_float64(&mut self, vr: &[u32]) -> bool {
        self.vrs.clear();
        for &r in vr {
            match self.float64_vr.get(r as usize) {
                Some(&v) if v != NOT_FLOAT64 => self.vrs.push(v),
                _ => return false,
            }
        }
        true
    }

    #[inline]
    pub(super) fn read_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        if self.all_float64(vr) {
            crate::crash::at(&self.sites[calls::GET_FLOAT64]);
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
        self.read_real_mixed(vr, out)
    }

    /// [`Fmi3Instance::read_real`] of anything but scalar Float64s only.
    #[inline(never)]
    fn read_real_mixed(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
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
                            let values = self.get_all(f.get_float64, calls::GET_FLOAT64, var)?;
                            let v = values[k];
                            array = Some((var.vr, values));
                            v
                        }
                    }
                }
                Fmi3Type::Float64 => self.get_one(f.get_float64, calls::GET_FLOAT64, var)?,
                Fmi3Type::Float32 => {
                    f64::from(self.get_one(f.get_float32, calls::GET_FLOAT32, var)?)
                }
                _ => return Err(self.wrong_kind(r, var, "a Real")),
            };
        }
        Ok(())
    }

    #[inline]
    pub(super) fn write_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        if self.all_float64(vr) {
            crate::crash::at(&self.sites[calls::SET_FLOAT64]);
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
        self.write_real_mixed(vr, values)
    }

    /// [`Fmi3Instance::write_real`] of anything but scalar Float64s only.
    #[inline(never)]
    fn write_real_mixed(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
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
                    (calls::GET_FLOAT64, calls::SET_FLOAT64),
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
                        (calls::GET_FLOAT32, calls::SET_FLOAT32),
                        var,
                        x,
                    )?
                }
                _ => return Err(self.wrong_kind(r, var, "a Real")),
            }
        }
        Ok(())
    }

    pub(super) fn read_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.var(r)?;
            let v = self.get_int(r, var)?;
            *o = i32::try_from(v).map_err(|_| self.out_of_range(r, Fmi3Type::Int32, v))?;
        }
        Ok(())
    }

    pub(super) fn write_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        for (&r, &v) in vr.iter().zip(values) {
            let var = self.var(r)?;
            self.set_int(r, var, v as i128)?;
        }
        Ok(())
    }

    pub(super) fn read_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let f = &self.api.f;
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.var(r)?;
            if var.ty != Fmi3Type::Boolean {
                return Err(self.wrong_kind(r, var, "a Boolean"));
            }
            *o = self.get_one(f.get_boolean, calls::GET_BOOLEAN, var)? != 0;
        }
        Ok(())
    }

    pub(super) fn write_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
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
                (calls::GET_BOOLEAN, calls::SET_BOOLEAN),
                var,
                v as u8,
            )?;
        }
        Ok(())
    }

    pub(super) fn read_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let f = &self.api.f;
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = self.var(r)?;
            o.clear();
            match var.ty {
                Fmi3Type::String => {
                    let p = self.get_one(f.get_string, calls::GET_STRING, var)?;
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
                    crate::crash::at(&self.sites[calls::GET_BINARY]);
                    // SAFETY: one value reference, n sizes and pointers to write.
                    let s = unsafe {
                        (f.get_binary)(self.c, &var.vr, 1, sizes.as_mut_ptr(), ptrs.as_mut_ptr(), n)
                    };
                    crate::crash::leave();
                    self.check("fmi3GetBinary", s)?;
                    let k = var.element.map_or(0, |(k, _)| k);
                    // The pointer and size come from the FMU: bounded and checked before
                    // the bytes are read.
                    if sizes[k] > MAX_BINARY {
                        return Err(Error::Fmu(format!(
                            "{}: fmi3GetBinary returned {} bytes for {}, more than the {} MiB cosim reads",
                            self.name,
                            sizes[k],
                            self.var_name(r),
                            MAX_BINARY >> 20
                        )));
                    }
                    if ptrs[k].is_null() && sizes[k] > 0 {
                        return Err(Error::Fmu(format!(
                            "{}: fmi3GetBinary returned NULL for the {} bytes of {}",
                            self.name,
                            sizes[k],
                            self.var_name(r)
                        )));
                    }
                    if sizes[k] > 0 {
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

    pub(super) fn write_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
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
                        let all = self.get_all(f.get_string, calls::GET_STRING, var)?;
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
                        crate::crash::at(&self.sites[calls::SET_STRING]);
                        // SAFETY: one value reference, ptrs.len() strings alive during the call.
                        let s = unsafe {
                            (f.set_string)(self.c, &var.vr, 1, ptrs.as_ptr(), ptrs.len())
                        };
                        crate::crash::leave();
                        self.check("fmi3SetString", s)?;
                    } else {
                        let p = c.as_ptr();
                        crate::crash::at(&self.sites[calls::SET_STRING]);
                        // SAFETY: one value reference, one string alive during the call.
                        let s = unsafe { (f.set_string)(self.c, &var.vr, 1, &p, 1) };
                        crate::crash::leave();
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
                    crate::crash::at(&self.sites[calls::SET_BINARY]);
                    // SAFETY: one value reference, one buffer of `size` bytes alive during the call.
                    let s = unsafe { (f.set_binary)(self.c, &var.vr, 1, &size, &p, 1) };
                    crate::crash::leave();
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
