//! `cosim`: a co-simulation master for FMI 2.0 Co-Simulation FMUs described in SSP 1.0, as a
//! library without a user interface (the command line is the `cosim-cli` crate).
//!
//! Layers, each in its own folder: parse ([`xml`], [`fmi::model_description`], [`ssp`]) ->
//! resolve ([`system`]: instances, connections, parameters, units) -> order and step
//! ([`algorithm`], over the [`fmi::Instance`] abstraction) -> observe ([`observer`]: CSV,
//! memory, summaries). [`manipulator`] feeds signals from outside (an input file). Messages
//! for the user go through the `log` facade (target [`fmi::fmi2::LOG_TARGET`] for what FMUs
//! say); errors are [`Error`]s, one line each.

pub mod algorithm;
pub mod archive;
pub mod crash;
pub mod error;
pub mod fmi;
pub mod manipulator;
pub mod observer;
pub mod ssp;
#[cfg(feature = "sweep")]
pub mod sweep;
pub mod system;
pub mod values;
pub mod xml;

pub use error::{Error, Result};
/// The model description, also under its former path.
pub use fmi::model_description;

/// Which log records the front ends (the CLI, the Python package) show: the master's and the
/// FMUs' up to the maximum level set (info; debug with the CLI's `COSIM_LOG=debug`), other
/// crates' (the ODE solver's statistics, say) only from warnings up.
pub fn log_shown(metadata: &log::Metadata) -> bool {
    let target = metadata.target();
    let own = target == fmi::fmi2::LOG_TARGET
        || target.starts_with("cosim")
        || target.starts_with("vdcosim");
    if own {
        metadata.level() <= log::max_level()
    } else {
        metadata.level() <= log::Level::Warn
    }
}
