//! One error type for the master: every failure is a one-line message a user can act on.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// Malformed XML or content that breaks the schema, with where it is.
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// Anything else wrong with the input (unknown names, bad values, unsupported features).
    #[error("{0}")]
    Invalid(String),
    /// An FMU returned fmi2Error/fmi2Fatal (or failed to load), or the run failed otherwise
    /// on the way (an algebraic loop that did not converge).
    #[error("{0}")]
    Fmu(String),
    /// The run was asked to stop ([`crate::crash::request_stop`] with `code`, e.g. a
    /// signal number) and stopped after a whole step.
    #[error("{message}")]
    Interrupted { code: i32, message: String },
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }

    pub fn invalid(message: impl Into<String>) -> Self {
        Error::Invalid(message.into())
    }
}
