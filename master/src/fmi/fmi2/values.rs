//! An FMI 2.0 instance's values: fmi2Get/fmi2Set of each type, one call per batch of value
//! references (Booleans converted to and from fmi2Boolean, Strings copied).

use super::Fmi2Instance;
use crate::error::{Error, Result};
use std::ffi::{c_char, c_int, CStr, CString};

impl Fmi2Instance {
    #[inline(always)]
    pub(super) fn fmi2_get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        crate::crash::at(&self.sites[crate::crash::GET_REAL as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe { (self.api.f.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s).map(drop)
    }

    #[inline(always)]
    pub(super) fn fmi2_set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        crate::crash::at(&self.sites[crate::crash::SET_REAL as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe { (self.api.f.set_real)(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s).map(drop)
    }

    pub(super) fn fmi2_get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        crate::crash::at(&self.sites[crate::crash::GET_INTEGER as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s =
            unsafe { (self.api.f.get_integer)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        crate::crash::leave();
        self.check("fmi2GetInteger", s).map(drop)
    }

    pub(super) fn fmi2_set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        crate::crash::at(&self.sites[crate::crash::SET_INTEGER as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe { (self.api.f.set_integer)(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) };
        crate::crash::leave();
        self.check("fmi2SetInteger", s).map(drop)
    }

    pub(super) fn fmi2_get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        self.booleans.resize(vr.len(), 0);
        crate::crash::at(&self.sites[crate::crash::GET_BOOLEAN as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe {
            (self.api.f.get_boolean)(self.c, vr.as_ptr(), vr.len(), self.booleans.as_mut_ptr())
        };
        crate::crash::leave();
        self.check("fmi2GetBoolean", s)?;
        for (o, &b) in out.iter_mut().zip(&self.booleans) {
            *o = b != 0;
        }
        Ok(())
    }

    pub(super) fn fmi2_set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        self.booleans.clear();
        self.booleans.extend(values.iter().map(|&b| b as c_int));
        crate::crash::at(&self.sites[crate::crash::SET_BOOLEAN as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe {
            (self.api.f.set_boolean)(self.c, vr.as_ptr(), vr.len(), self.booleans.as_ptr())
        };
        crate::crash::leave();
        self.check("fmi2SetBoolean", s).map(drop)
    }

    pub(super) fn fmi2_get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        self.strings.clear();
        self.strings.resize(vr.len(), std::ptr::null());
        crate::crash::at(&self.sites[crate::crash::GET_STRING as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe {
            (self.api.f.get_string)(self.c, vr.as_ptr(), vr.len(), self.strings.as_mut_ptr())
        };
        crate::crash::leave();
        self.check("fmi2GetString", s)?;
        for ((o, &p), r) in out.iter_mut().zip(&self.strings).zip(vr) {
            if p.is_null() {
                return Err(Error::Fmu(format!(
                    "{}: fmi2GetString returned NULL for value reference {r}, not a string",
                    self.name
                )));
            }
            o.clear();
            // SAFETY: the FMU returned NUL-terminated strings valid until its next call
            // (checked non-null above).
            o.push_str(&unsafe { CStr::from_ptr(p) }.to_string_lossy());
        }
        Ok(())
    }

    pub(super) fn fmi2_set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(v.as_str()))
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| Error::invalid(format!("{}: a string value contains NUL", self.name)))?;
        let ptrs: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        crate::crash::at(&self.sites[crate::crash::SET_STRING as usize]);
        // SAFETY: both arrays hold vr.len() elements; the strings live until the call returns.
        let s = unsafe { (self.api.f.set_string)(self.c, vr.as_ptr(), vr.len(), ptrs.as_ptr()) };
        crate::crash::leave();
        self.check("fmi2SetString", s).map(drop)
    }
}
