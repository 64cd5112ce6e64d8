//! Instances kept between the cases of a study: a [`Pooled`] model hands out an instance that
//! an earlier case has finished with, brought back with fmi2Reset, instead of a new one
//! (instantiation unpacks nothing here, but the FMU's own set-up, tables and allocations are
//! paid once per worker rather than once per case). An instance that failed any call, or
//! whose reset fails, is freed, and a new one is instantiated.

use crate::error::Result;
use crate::fmi::model_description::ModelDescription;
use crate::fmi::{Exchange, Instance, Model, StepOutcome};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

#[derive(Default)]
struct Shelf {
    free: Mutex<Vec<Box<dyn Instance>>>,
    instantiated: AtomicUsize,
    reused: AtomicUsize,
}

/// A model whose instances are reused (see the module).
pub struct Pooled {
    inner: Arc<dyn Model>,
    shelf: Arc<Shelf>,
}

impl Pooled {
    pub fn new(inner: Arc<dyn Model>) -> Pooled {
        Pooled {
            inner,
            shelf: Arc::default(),
        }
    }

    /// (instances made, instances reused) so far.
    pub fn counts(&self) -> (usize, usize) {
        (
            self.shelf.instantiated.load(Ordering::Relaxed),
            self.shelf.reused.load(Ordering::Relaxed),
        )
    }
}

impl Model for Pooled {
    fn description(&self) -> &ModelDescription {
        self.inner.description()
    }
    fn path(&self) -> &Path {
        self.inner.path()
    }
    fn label(&self) -> &str {
        self.inner.label()
    }
    fn instantiate(&self, name: &str, logging_on: bool) -> Result<Box<dyn Instance>> {
        loop {
            let shelved = {
                let mut free = self.shelf.free.lock().unwrap_or_else(|e| e.into_inner());
                let at = free.iter().position(|i| i.name() == name);
                at.map(|k| free.swap_remove(k))
            };
            let Some(mut inst) = shelved else { break };
            if inst.reset().is_ok() {
                self.shelf.reused.fetch_add(1, Ordering::Relaxed);
                return Ok(Box::new(Lent {
                    inner: Some(inst),
                    failed: false,
                    shelf: self.shelf.clone(),
                }));
            }
            // cannot reset: freed here; try the next, else instantiate
        }
        let inst = self.inner.instantiate(name, logging_on)?;
        self.shelf.instantiated.fetch_add(1, Ordering::Relaxed);
        Ok(Box::new(Lent {
            inner: Some(inst),
            failed: false,
            shelf: self.shelf.clone(),
        }))
    }
}

/// An instance lent to one case; back on the shelf when the case drops it, unless a call
/// failed (then freed).
struct Lent {
    inner: Option<Box<dyn Instance>>,
    failed: bool,
    shelf: Arc<Shelf>,
}

impl Lent {
    #[inline(always)]
    fn i(&mut self) -> &mut dyn Instance {
        self.inner.as_deref_mut().expect("present until dropped")
    }

    #[inline(always)]
    fn note<T>(&mut self, r: Result<T>) -> Result<T> {
        if r.is_err() {
            self.failed = true;
        }
        r
    }
}

impl Drop for Lent {
    fn drop(&mut self) {
        if let Some(inst) = self.inner.take() {
            if !self.failed {
                self.shelf
                    .free
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .push(inst);
            }
        }
    }
}

impl Instance for Lent {
    fn name(&self) -> &str {
        self.inner.as_deref().map_or("", |i| i.name())
    }
    fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> Result<()> {
        let r = self.i().setup_experiment(tol, start, stop);
        self.note(r)
    }
    fn enter_initialization_mode(&mut self) -> Result<()> {
        let r = self.i().enter_initialization_mode();
        self.note(r)
    }
    fn exit_initialization_mode(&mut self) -> Result<()> {
        let r = self.i().exit_initialization_mode();
        self.note(r)
    }
    fn terminate(&mut self) -> Result<()> {
        let r = self.i().terminate();
        self.note(r)
    }
    fn reset(&mut self) -> Result<()> {
        let r = self.i().reset();
        self.note(r)
    }
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        let r = self.i().get_real(vr, out);
        self.note(r)
    }
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        let r = self.i().set_real(vr, values);
        self.note(r)
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        let r = self.i().get_integer(vr, out);
        self.note(r)
    }
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        let r = self.i().set_integer(vr, values);
        self.note(r)
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        let r = self.i().get_boolean(vr, out);
        self.note(r)
    }
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        let r = self.i().set_boolean(vr, values);
        self.note(r)
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        let r = self.i().get_string(vr, out);
        self.note(r)
    }
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        let r = self.i().set_string(vr, values);
        self.note(r)
    }
    /// (a system offers no event rows, and this wrapper forwards none)
    fn may_have_extra_rows(&self) -> bool {
        false
    }
    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        let r = self.i().do_step(t, h);
        if r.is_err() {
            self.failed = true;
        }
        r
    }
    #[inline]
    fn step_real(
        &mut self,
        in_vr: &[u32],
        inputs: &[f64],
        t: f64,
        h: f64,
        out_vr: &[u32],
        outputs: &mut [f64],
    ) -> StepOutcome {
        let r = self.i().step_real(in_vr, inputs, t, h, out_vr, outputs);
        if r.is_err() {
            self.failed = true;
        }
        r
    }
    #[inline]
    fn step_exchange(
        &mut self,
        x: &Exchange<f64>,
        t: f64,
        h: f64,
        outputs: &mut [f64],
    ) -> StepOutcome {
        let r = self.i().step_exchange(x, t, h, outputs);
        if r.is_err() {
            self.failed = true;
        }
        r
    }
}
