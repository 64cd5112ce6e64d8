//! The instance abstraction: what the algorithm, the observers and the manipulators need of a
//! running model, whatever implements it (FMI 2.0 Co-Simulation in process today).
//!
//! Values travel in batches of value references, one call per type and instance; the step
//! loop makes one call through the trait object per instance and batch.

use crate::error::{Error, Result};

/// What a step returns: small (the error boxed), so that the step loop's fast path gets it
/// back in registers.
pub type StepOutcome = std::result::Result<StepResult, Box<Error>>;

/// How a step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepResult {
    Completed,
    /// The model ended the simulation (FMI 2.0: fmi2Discard with the terminated status), at
    /// this time.
    Terminated(f64),
}

/// The values of one kind a master exchanges with an instance at each step: the inputs it
/// sets before the step (value references and values) and the outputs it reads after it
/// (value references; the values go where the master keeps them).
#[derive(Debug, Clone, Default)]
pub struct Exchange<V> {
    pub in_vr: Vec<u32>,
    pub inputs: Vec<V>,
    pub out_vr: Vec<u32>,
}

/// A running model instance. Errors name the instance and the call.
pub trait Instance: Send {
    /// The instance name (as in the system).
    fn name(&self) -> &str;

    /// Tolerance (None: the model's own), start and stop time.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()>;
    fn enter_initialization_mode(&mut self) -> Result<()>;
    fn exit_initialization_mode(&mut self) -> Result<()>;
    fn terminate(&mut self) -> Result<()>;
    /// Back to the state right after instantiation (FMI 2.0 fmi2Reset), so that a parameter
    /// study reuses the instance. The default says it cannot: the caller instantiates anew.
    fn reset(&mut self) -> Result<()> {
        Err(Error::invalid(format!("{}: cannot be reset", self.name())))
    }

    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()>;
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()>;
    /// Integer and Enumeration variables.
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()>;
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()>;
    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()>;
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()>;
    /// Strings are copied out: `out[k]` is overwritten.
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()>;
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()>;

    /// One communication step from `t` to `t + h`.
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome;

    /// Rows between communication points that this instance asks for since the last
    /// [`Instance::clear_extra_rows`], in time order (a Model Exchange FMU with event rows:
    /// just before and just after each event). Most instances ask for none.
    fn extra_rows(&self) -> usize {
        0
    }
    /// Answer the getters with the values of extra row `k` (None: live values again); the
    /// row's time.
    fn replay_extra_row(&mut self, _k: Option<usize>) -> f64 {
        f64::NAN
    }
    fn clear_extra_rows(&mut self) {}
    /// Whether this instance can ever ask for extra rows (asked once per run, so that the
    /// sampler skips the others at every row). Only a Model Exchange instance can; the
    /// default says it may, so that a wrapper that forwards [`Instance::extra_rows`] is
    /// right without saying more.
    fn may_have_extra_rows(&self) -> bool {
        true
    }

    /// This instance as one the run loop steps without its trait object, for a run that
    /// exchanges `x` with it ([`crate::fmi::direct`]; an FMI 2.0 or 3.0 Co-Simulation
    /// instance in this process). None: through the trait object.
    fn direct(&mut self, _x: &Exchange<f64>) -> Option<crate::fmi::direct::Direct<'_>> {
        None
    }

    /// A master's whole step of an instance whose connections carry Reals only: set
    /// `inputs` on `in_vr`, step from `t` to `t + h`, read `out_vr` into `outputs` (a part
    /// with no value references is skipped). One call through the trait object per instance
    /// and step; the default (monomorphized for each implementation) calls the methods above.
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
        if !in_vr.is_empty() {
            self.set_real(in_vr, inputs).map_err(Box::new)?;
        }
        let result = self.do_step(t, h)?;
        if !out_vr.is_empty() {
            self.get_real(out_vr, outputs).map_err(Box::new)?;
        }
        Ok(result)
    }

    /// [`Instance::step_real`] with what the master exchanges with this instance in one
    /// place: the step loop's call, one pointer where three slices would be six arguments
    /// (and, past the sixth, stack pushes at every step). `outputs` has `x.out_vr.len()`
    /// elements.
    #[inline]
    fn step_exchange(
        &mut self,
        x: &Exchange<f64>,
        t: f64,
        h: f64,
        outputs: &mut [f64],
    ) -> StepOutcome {
        self.step_real(&x.in_vr, &x.inputs, t, h, &x.out_vr, outputs)
    }
}
