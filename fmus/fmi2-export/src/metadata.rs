//! The FMU's own description of itself, for the packager: `export_fmu!` exports
//! [`SYMBOL`], which hands the modelIdentifier, `modelDescription.xml` (FMI 2.0 and FMI 3.0) and
//! `documentation/index.html` to a callback. The built shared library is thus the one source
//! of truth for the `.fmu` around it (`fmus/fmu-package` reads it). No FMI importer calls it.

use crate::model::Model;
use crate::{docs, xml};
use std::ffi::c_void;
use std::os::raw::c_int;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The exported function's name (a C identifier outside FMI's `fmi2` namespace).
pub const SYMBOL: &str = "vdcosim_fmu_metadata";

/// Document kinds handed to the sink.
pub const MODEL_IDENTIFIER: c_int = 0;
pub const MODEL_DESCRIPTION: c_int = 1;
pub const DOCUMENTATION: c_int = 2;
/// The FMI 3.0 `modelDescription.xml` (of the same library's `fmi3*` functions).
pub const MODEL_DESCRIPTION_FMI3: c_int = 3;

/// Receives one document: `kind`, then `len` bytes of UTF-8 at `data`, valid only during
/// the call. `ctx` is the caller's, passed through.
pub type Sink = unsafe extern "C" fn(ctx: *mut c_void, kind: c_int, data: *const u8, len: usize);

/// The signature of [`SYMBOL`]: calls `sink` once per document kind; 0 on success, -1 if
/// generating the documents panicked (nothing is handed over then).
pub type MetadataFn = unsafe extern "C" fn(sink: Sink, ctx: *mut c_void) -> c_int;

/// The body of [`SYMBOL`] for model `M`.
///
/// # Safety
/// `sink` must be a function of the [`Sink`] signature that accepts `ctx`.
pub unsafe fn export<M: Model>(sink: Sink, ctx: *mut c_void) -> c_int {
    let documents = catch_unwind(|| {
        [
            (MODEL_IDENTIFIER, M::MODEL_IDENTIFIER.to_string()),
            (MODEL_DESCRIPTION, xml::model_description::<M>()),
            (DOCUMENTATION, docs::index_html::<M>()),
            (
                MODEL_DESCRIPTION_FMI3,
                crate::fmi3::xml::model_description::<M>(),
            ),
        ]
    });
    let Ok(documents) = documents else {
        return -1;
    };
    let handed = catch_unwind(AssertUnwindSafe(|| {
        for (kind, text) in &documents {
            // SAFETY: the caller vouches for `sink` and `ctx`; `text` outlives the call.
            unsafe { sink(ctx, *kind, text.as_ptr(), text.len()) }
        }
    }));
    if handed.is_ok() {
        0
    } else {
        -1
    }
}
