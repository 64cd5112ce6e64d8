//! FMI import: the model description, the model and instance abstractions the system and the
//! algorithm drive ([`Model`], [`Instance`]), and one implementation per FMI version and
//! interface, chosen by [`open`] (FMI 2.0 and FMI 3.0 Co-Simulation, loaded in process, or in
//! a child process of its own: [`isolated`]; FMI 2.0 Model Exchange, integrated by the
//! master: [`me`]).

pub mod direct;
pub mod elf;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod isolated;
pub mod me;
pub mod model;
pub mod model_description;
pub mod platform;
mod symbols;
mod unpack;

pub use fmi2::Fmu;
pub use instance::{Exchange, Instance, StepOutcome, StepResult};
pub use isolated::IsolateOptions;
pub use me::{MeOptions, Solver};
pub use model::{open, open_as, open_with, Interface, Model};
