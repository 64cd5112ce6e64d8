//! Event rows (`cosim simulate --event-rows`, as fmpy's `record_events`): the values of every
//! Real, Integer/Enumeration and Boolean variable just before and just after each event,
//! kept until the run records them between its communication-point rows
//! ([`crate::fmi::Instance::extra_rows`]).

use crate::error::Result;
use crate::fmi::me::fmu::MeFmu;
use crate::fmi::model_description::{ModelDescription, VarType};
use std::collections::HashMap;

/// The values of one row.
struct Snapshot {
    time: f64,
    real: Vec<f64>,
    integer: Vec<i32>,
    boolean: Vec<bool>,
}

/// The rows taken since the run last recorded them, and which one the getters answer with.
pub struct EventRows {
    real_vrs: Vec<u32>,
    integer_vrs: Vec<u32>,
    boolean_vrs: Vec<u32>,
    /// value reference -> position in the lists above, per type
    real_at: HashMap<u32, usize>,
    integer_at: HashMap<u32, usize>,
    boolean_at: HashMap<u32, usize>,
    rows: Vec<Snapshot>,
    replaying: Option<usize>,
}

fn unique(mut vrs: Vec<u32>) -> (Vec<u32>, HashMap<u32, usize>) {
    vrs.sort_unstable();
    vrs.dedup();
    let at = vrs.iter().enumerate().map(|(i, &vr)| (vr, i)).collect();
    (vrs, at)
}

impl EventRows {
    pub fn new(md: &ModelDescription) -> Self {
        let of = |want: &dyn Fn(&VarType) -> bool| {
            unique(
                md.variables
                    .iter()
                    .filter(|v| want(&v.ty))
                    .map(|v| v.value_reference)
                    .collect(),
            )
        };
        let (real_vrs, real_at) = of(&|t| matches!(t, VarType::Real));
        let (integer_vrs, integer_at) =
            of(&|t| matches!(t, VarType::Integer | VarType::Enumeration));
        let (boolean_vrs, boolean_at) = of(&|t| matches!(t, VarType::Boolean));
        EventRows {
            real_vrs,
            integer_vrs,
            boolean_vrs,
            real_at,
            integer_at,
            boolean_at,
            rows: Vec::new(),
            replaying: None,
        }
    }

    /// A row of the FMU's values now, at `time`.
    pub fn take(&mut self, fmu: &mut dyn MeFmu, time: f64) -> Result<()> {
        let mut s = Snapshot {
            time,
            real: vec![0.0; self.real_vrs.len()],
            integer: vec![0; self.integer_vrs.len()],
            boolean: vec![false; self.boolean_vrs.len()],
        };
        if !s.real.is_empty() {
            fmu.get_real(&self.real_vrs, &mut s.real)?;
        }
        if !s.integer.is_empty() {
            fmu.get_integer(&self.integer_vrs, &mut s.integer)?;
        }
        if !s.boolean.is_empty() {
            fmu.get_boolean(&self.boolean_vrs, &mut s.boolean)?;
        }
        self.rows.push(s);
        Ok(())
    }

    pub fn len(&self) -> usize {
        self.rows.len()
    }

    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Answer with row `k` (None: with the FMU again); the row's time.
    pub fn replay(&mut self, k: Option<usize>) -> f64 {
        self.replaying = k.filter(|&k| k < self.rows.len());
        self.replaying.map_or(f64::NAN, |k| self.rows[k].time)
    }

    pub fn clear(&mut self) {
        self.rows.clear();
        self.replaying = None;
    }

    fn answer<T: Copy>(values: &[T], at: &HashMap<u32, usize>, vr: &[u32], out: &mut [T]) -> bool {
        vr.iter().zip(out.iter_mut()).all(|(v, o)| match at.get(v) {
            Some(&i) => {
                *o = values[i];
                true
            }
            None => false,
        })
    }

    /// The Reals of the row being replayed; false: none is (or a variable is not in it).
    pub fn real(&self, vr: &[u32], out: &mut [f64]) -> bool {
        self.replaying
            .is_some_and(|k| Self::answer(&self.rows[k].real, &self.real_at, vr, out))
    }
    pub fn integer(&self, vr: &[u32], out: &mut [i32]) -> bool {
        self.replaying
            .is_some_and(|k| Self::answer(&self.rows[k].integer, &self.integer_at, vr, out))
    }
    pub fn boolean(&self, vr: &[u32], out: &mut [bool]) -> bool {
        self.replaying
            .is_some_and(|k| Self::answer(&self.rows[k].boolean, &self.boolean_at, vr, out))
    }
}
