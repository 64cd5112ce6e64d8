//! FMI import: the model description, the model and instance abstractions the system and the
//! algorithm drive ([`Model`], [`Instance`]), and one implementation per FMI version and
//! interface, chosen by [`open`] (today FMI 2.0 Co-Simulation, loaded in
//! process; Model Exchange, FMI 3.0 and out-of-process instances plug in beside it).

pub mod elf;
pub mod fmi2;
pub mod instance;
pub mod model;
pub mod model_description;
pub mod platform;

pub use fmi2::Fmu;
pub use instance::{Instance, StepOutcome, StepResult};
pub use model::{open, Model};
