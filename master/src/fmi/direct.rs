//! Instances the run loop steps without their trait objects: the in-process FMI 2.0 and FMI
//! 3.0 Co-Simulation ones ([`Direct`]). A run whose instances are all of these takes them
//! out of their boxes once ([`Instance::direct`]) and makes their calls inlined in its loop,
//! the same calls in the same order as through the trait objects, only without a call
//! through a vtable per instance and step (and, for FMI 3.0, with the value references
//! translated once per run instead of on every step).

use super::fmi2::Fmi2Instance;
use super::fmi3::Fmi3Direct;
use super::instance::{Exchange, Instance, StepOutcome};

/// What a direct instance is still used as between its steps (the sampler, observers).
pub trait AsInstance {
    fn instance(&mut self) -> &mut dyn Instance;
}

impl AsInstance for Box<dyn Instance> {
    #[inline(always)]
    fn instance(&mut self) -> &mut dyn Instance {
        self.as_mut()
    }
}

/// A run's instances as the sampler reads them, by instance index: the boxed ones, or a
/// run's direct ones ([`ByPosition`]).
pub trait Instances {
    fn count(&self) -> usize;
    fn at(&mut self, i: usize) -> &mut dyn Instance;
}

impl<I: AsInstance> Instances for [I] {
    #[inline(always)]
    fn count(&self) -> usize {
        self.len()
    }
    #[inline(always)]
    fn at(&mut self, i: usize) -> &mut dyn Instance {
        self[i].instance()
    }
}

/// Direct instances kept in step order (so that the step loop walks them beside the port
/// table), read by instance index: instance `i` is `fast[position[i]]`.
pub struct ByPosition<'a, D> {
    pub fast: &'a mut [D],
    pub position: &'a [usize],
}

impl<D: AsInstance> Instances for ByPosition<'_, D> {
    #[inline(always)]
    fn count(&self) -> usize {
        self.position.len()
    }
    #[inline(always)]
    fn at(&mut self, i: usize) -> &mut dyn Instance {
        self.fast[self.position[i]].instance()
    }
}

/// A master's whole step of an instance, called without a trait object (see
/// [`Instance::step_exchange`], which it equals).
pub trait DirectStep: AsInstance {
    fn step_exchange(&mut self, x: &Exchange<f64>, t: f64, h: f64, out: &mut [f64]) -> StepOutcome;
    /// The run's steps are over at `t` (for what the instance keeps of the time; its steps
    /// need not keep it).
    fn run_ended(&mut self, _t: f64) {}
}

/// An in-process Co-Simulation instance of either FMI version, borrowed for a run.
pub enum Direct<'a> {
    Fmi2(&'a mut Fmi2Instance),
    Fmi3(Fmi3Direct<'a>),
}

impl<'a> Direct<'a> {
    pub fn into_fmi2(self) -> Option<&'a mut Fmi2Instance> {
        match self {
            Direct::Fmi2(f) => Some(f),
            Direct::Fmi3(_) => None,
        }
    }

    pub fn into_fmi3(self) -> Option<Fmi3Direct<'a>> {
        match self {
            Direct::Fmi2(_) => None,
            Direct::Fmi3(f) => Some(f),
        }
    }
}

impl AsInstance for &mut Fmi2Instance {
    #[inline(always)]
    fn instance(&mut self) -> &mut dyn Instance {
        &mut **self
    }
}

impl DirectStep for &mut Fmi2Instance {
    #[inline(always)]
    fn step_exchange(&mut self, x: &Exchange<f64>, t: f64, h: f64, out: &mut [f64]) -> StepOutcome {
        self.real_step(&x.in_vr, &x.inputs, t, h, &x.out_vr, out)
    }
}

impl AsInstance for Direct<'_> {
    #[inline(always)]
    fn instance(&mut self) -> &mut dyn Instance {
        match self {
            Direct::Fmi2(f) => &mut **f,
            Direct::Fmi3(f) => f.instance(),
        }
    }
}

impl DirectStep for Direct<'_> {
    /// (a system mixing FMI 2.0 and FMI 3.0 instances: one well-predicted branch per
    /// instance and step)
    #[inline(always)]
    fn step_exchange(&mut self, x: &Exchange<f64>, t: f64, h: f64, out: &mut [f64]) -> StepOutcome {
        match self {
            Direct::Fmi2(f) => f.step_exchange(x, t, h, out),
            Direct::Fmi3(f) => f.step_exchange(x, t, h, out),
        }
    }

    fn run_ended(&mut self, t: f64) {
        match self {
            Direct::Fmi2(f) => f.run_ended(t),
            Direct::Fmi3(f) => f.run_ended(t),
        }
    }
}
