//! Manipulators: what sets inputs from outside the system before each step. Today the input
//! file of `cosim simulate` ([`input::InputTable`]); scenarios (timed value changes, faults)
//! plug in here later.

pub mod input;

pub use input::InputTable;

use crate::error::Result;
use crate::fmi::Instance;

/// Sets values on the instances before initialization (at the start time) and before each
/// step (at the step's start time).
pub trait Manipulator {
    fn apply(&mut self, t: f64, instances: &mut [Box<dyn Instance>]) -> Result<()>;
}
