//! FMI 2.0 import: unpack a `.fmu`, read its modelDescription, load the binary for this
//! platform, and drive instances through the C API ([`Fmi2Instance`], an [`Instance`]).
//! Co-Simulation is driven here; a Model Exchange instance is the same [`Fmi2Instance`] (the
//! functions common to both interfaces) that [`crate::fmi::me`] integrates. This, `me/functions.rs`
//! and `logger_shim.c` are the only places in the master that touch raw pointers.

use crate::error::{Error, Result};
use crate::fmi::instance::{Exchange, Instance, StepOutcome, StepResult};
use crate::fmi::me::functions::MeFunctions;
use crate::fmi::me::MeOptions;
use crate::fmi::model::Interface;
use crate::fmi::model_description::ModelDescription;
use crate::fmi::platform;
use fmi_standard::fmi2::ffi::{
    self, fmi2CallbackFunctions, fmi2CoSimulation, fmi2LastSuccessfulTime, fmi2ModelExchange,
    fmi2Terminated,
};
use fmi_standard::fmi2::Status;
use libloading::Library;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub(crate) use ffi::fmi2Component as Component;

extern "C" {
    fn cosim_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

pub(crate) const OK: c_int = Status::Ok as c_int;
const WARNING: c_int = Status::Warning as c_int;
const DISCARD: c_int = Status::Discard as c_int;
const FATAL: c_int = Status::Fatal as c_int;

/// Where the messages of FMUs go (the `log` target): a front end prints them as they are.
pub const LOG_TARGET: &str = "fmu";

/// A struct of required FMI 2.0 functions and its `load`, which resolves every one and names
/// a missing one (shared by the common, the CS and the ME functions).
macro_rules! fmi2_api {
    ($(#[$doc:meta])* $name:ident { $($field:ident : $sym:literal : $ty:path;)* }) => {
        $(#[$doc])*
        pub(crate) struct $name {
            $(pub(crate) $field: $ty,)*
        }
        impl $name {
            /// Resolve every function; a missing one is named in the error.
            pub(crate) fn load(lib: &libloading::Library, file: &str) -> $crate::error::Result<$name> {
                use $crate::error::Error;
                // SAFETY: the symbols are FMI 2.0 functions with exactly these signatures
                // (fmi2FunctionTypes.h, as fmi-standard spells them); the library outlives
                // the pointers (see `Api`).
                unsafe {
                    Ok($name {
                        $($field: *lib.get::<$ty>($sym)
                            .map_err(|_| Error::Fmu(format!(
                                "{}: the binary does not export {}",
                                file,
                                std::str::from_utf8(&$sym[..$sym.len() - 1]).unwrap_or("?")
                            )))?,)*
                    })
                }
            }
        }
    };
}
pub(crate) use fmi2_api;

fmi2_api! {
    /// The FMI 2.0 functions common to Co-Simulation and Model Exchange.
    Functions {
    get_version: b"fmi2GetVersion\0": ffi::fmi2GetVersionTYPE;
    instantiate: b"fmi2Instantiate\0": ffi::fmi2InstantiateTYPE;
    free_instance: b"fmi2FreeInstance\0": ffi::fmi2FreeInstanceTYPE;
    setup_experiment: b"fmi2SetupExperiment\0": ffi::fmi2SetupExperimentTYPE;
    enter_initialization_mode: b"fmi2EnterInitializationMode\0": ffi::fmi2EnterInitializationModeTYPE;
    exit_initialization_mode: b"fmi2ExitInitializationMode\0": ffi::fmi2ExitInitializationModeTYPE;
    terminate: b"fmi2Terminate\0": ffi::fmi2TerminateTYPE;
    get_real: b"fmi2GetReal\0": ffi::fmi2GetRealTYPE;
    get_integer: b"fmi2GetInteger\0": ffi::fmi2GetIntegerTYPE;
    get_boolean: b"fmi2GetBoolean\0": ffi::fmi2GetBooleanTYPE;
    get_string: b"fmi2GetString\0": ffi::fmi2GetStringTYPE;
    set_real: b"fmi2SetReal\0": ffi::fmi2SetRealTYPE;
    set_integer: b"fmi2SetInteger\0": ffi::fmi2SetIntegerTYPE;
    set_boolean: b"fmi2SetBoolean\0": ffi::fmi2SetBooleanTYPE;
    set_string: b"fmi2SetString\0": ffi::fmi2SetStringTYPE;
    }
}

fmi2_api! {
    /// The FMI 2.0 Co-Simulation functions used (besides the common ones).
    CsFunctions {
    do_step: b"fmi2DoStep\0": ffi::fmi2DoStepTYPE;
    }
}

/// Optional functions: only used when present.
pub(crate) struct Optional {
    get_boolean_status: Option<ffi::fmi2GetBooleanStatusTYPE>,
    get_real_status: Option<ffi::fmi2GetRealStatusTYPE>,
    /// fmi2Reset (required by the standard, but some exporters leave it out)
    reset: Option<ffi::fmi2ResetTYPE>,
    /// fmi2GetDirectionalDerivative, when the FMU says it provides it
    pub(crate) directional_derivative: Option<ffi::fmi2GetDirectionalDerivativeTYPE>,
}

/// A loaded binary. Field order matters: the library is unloaded before the unpacked
/// directory is removed.
pub(crate) struct Api {
    f: Functions,
    /// set for a Co-Simulation FMU
    cs: Option<CsFunctions>,
    /// set for a Model Exchange FMU
    pub(crate) me: Option<MeFunctions>,
    pub(crate) opt: Optional,
    /// Set when any instance returned fmi2Fatal: FMI 2.0 then forbids every further call to
    /// every instance of this FMU, fmi2FreeInstance included, so nothing is freed or unloaded.
    fatal: std::sync::atomic::AtomicBool,
    lib: std::mem::ManuallyDrop<Library>,
    _dir: tempfile::TempDir,
}

impl Drop for Api {
    fn drop(&mut self) {
        if !self.fatal.load(std::sync::atomic::Ordering::Relaxed) {
            // SAFETY: dropped once, after every instance (they hold the Arc).
            unsafe { std::mem::ManuallyDrop::drop(&mut self.lib) };
        }
    }
}

/// An imported FMU: unpacked and described, and (once [`Fmu::load`]ed) its binary loaded,
/// ready to instantiate (several times).
pub struct Fmu {
    pub md: ModelDescription,
    /// The `.fmu` it came from.
    pub path: PathBuf,
    /// How messages name it.
    pub label: String,
    model_identifier: String,
    /// The interface this FMU is run with.
    pub interface: Interface,
    /// How a Model Exchange FMU is integrated.
    pub me_options: MeOptions,
    resources_uri: String,
    /// The platforms the FMU has binaries for (`binaries/<platform>/` in the archive).
    platforms: Vec<String>,
    /// The unpacked files until the binary is loaded (then `Api` owns them).
    dir: Option<tempfile::TempDir>,
    api: Option<Arc<Api>>,
}

/// `file://` URI of a directory (the FMU's resources), as `fmi2Instantiate` takes it.
fn file_uri(path: &Path) -> Result<String> {
    url::Url::from_directory_path(path)
        .map(String::from)
        .map_err(|()| Error::invalid(format!("{}: not an absolute directory", path.display())))
}

impl Fmu {
    /// Read only the modelDescription of a `.fmu` (for `cosim info`), without loading it.
    pub fn read_model_description(path: &Path) -> Result<ModelDescription> {
        let shown = path.display().to_string();
        let xml = crate::archive::read_entry_text(path, &shown, "an FMU", "modelDescription.xml")?
            .ok_or_else(|| {
                Error::invalid(format!(
                    "{shown} is not an FMU: it has no modelDescription.xml"
                ))
            })?;
        ModelDescription::parse(&xml, &format!("{shown}/modelDescription.xml"))
    }

    /// Unpack a Co-Simulation FMU and read its description, without loading the binary
    /// ([`Fmu::load`] does), naming the FMU `label` in messages (e.g. its place in an SSP
    /// rather than the temporary file it was unpacked to). [`crate::fmi::open`] is the way in.
    pub fn open_unloaded_as(path: &Path, label: &str) -> Result<Fmu> {
        Fmu::open_unloaded_with(path, label, None, MeOptions::default())
    }

    /// [`Fmu::open_unloaded_as`] with the interface `want`ed (None: Co-Simulation when the FMU
    /// offers it, else Model Exchange), a Model Exchange FMU integrated as `me_options` say.
    pub fn open_unloaded_with(
        path: &Path,
        label: &str,
        want: Option<Interface>,
        me_options: MeOptions,
    ) -> Result<Fmu> {
        if !path.exists() {
            return Err(Error::invalid(format!("{}: no such file", label)));
        }
        let dir = tempfile::Builder::new()
            .prefix("cosim-fmu-")
            .tempdir()
            .map_err(|e| Error::io(std::env::temp_dir(), e))?;
        // only what is used: the description, this platform's binaries, the resources
        let this_platform = format!("binaries/{}/", platform::PLATFORM);
        let used = |name: &str| {
            name == "modelDescription.xml"
                || name.starts_with(&this_platform)
                || name.starts_with("resources/")
        };
        let names = crate::archive::extract_zip(path, label, dir.path(), "an FMU", &used)?;
        let mut platforms: Vec<String> = names
            .iter()
            .filter_map(|n| n.strip_prefix("binaries/")?.split_once('/'))
            .map(|(p, _)| p.to_string())
            .filter(|p| !p.is_empty())
            .collect();
        platforms.sort();
        platforms.dedup();
        let md_path = dir.path().join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path).map_err(|_| {
            Error::invalid(format!(
                "{} is not an FMU: it has no modelDescription.xml",
                label
            ))
        })?;
        let md = ModelDescription::parse(&xml, &format!("{}/modelDescription.xml", label))?;
        let cs = md.co_simulation.as_ref().map(|cs| &cs.model_identifier);
        let me = md.model_exchange.as_ref().map(|me| &me.model_identifier);
        let (interface, id) = match (want, cs, me) {
            (Some(Interface::ModelExchange), _, Some(me)) => (Interface::ModelExchange, me),
            (Some(Interface::ModelExchange), _, None) => {
                return Err(Error::invalid(format!(
                    "{label} offers no Model Exchange interface (only Co-Simulation); it cannot run as ME"
                )))
            }
            (Some(Interface::CoSimulation), None, _) => {
                return Err(Error::invalid(format!(
                    "{label} offers no Co-Simulation interface (only Model Exchange)"
                )))
            }
            (_, Some(cs), _) => (Interface::CoSimulation, cs),
            (None, None, Some(me)) => (Interface::ModelExchange, me),
            (None, None, None) => {
                return Err(Error::invalid(format!(
                    "{label} offers neither Co-Simulation nor Model Exchange"
                )))
            }
        };
        let id = id.clone();
        let resources_uri = file_uri(&dir.path().join("resources"))?;
        Ok(Fmu {
            md,
            path: path.to_path_buf(),
            label: label.to_string(),
            model_identifier: id,
            interface,
            me_options,
            resources_uri,
            platforms,
            dir: Some(dir),
            api: None,
        })
    }

    /// Load the binary for this platform (once).
    pub fn load(&mut self) -> Result<()> {
        if self.api.is_some() {
            return Ok(());
        }
        let Some(dir) = self.dir.as_ref().map(|d| d.path().to_path_buf()) else {
            return Err(Error::invalid(format!(
                "{}: unpacked files gone",
                self.label
            )));
        };
        let (label, id) = (&self.label, &self.model_identifier);
        let binary = platform::binary_path(id);
        let so = dir.join(&binary);
        if !so.is_file() {
            let platforms = &self.platforms;
            let has = if platforms.is_empty() {
                "it has no binaries".to_string()
            } else {
                format!("it has binaries for: {}", platforms.join(", "))
            };
            return Err(Error::invalid(format!(
                "{} has no binary for {} ({binary}); {has}",
                label,
                platform::PLATFORM
            )));
        }
        // The identifier is a C identifier (checked when the description was read); the
        // binary must still be a file inside the unpacked FMU once symbolic links are resolved.
        let so = so
            .canonicalize()
            .ok()
            .zip(dir.canonicalize().ok())
            .filter(|(so, dir)| so.starts_with(dir))
            .map(|(so, _)| so)
            .ok_or_else(|| {
                Error::invalid(format!(
                    "{label}: {binary} resolves outside the FMU; refusing to load it"
                ))
            })?;
        // A truncated or foreign file would be mapped past its end (SIGBUS) or not at all.
        #[cfg(target_os = "linux")]
        crate::fmi::elf::check(&so, &format!("{label}: {binary}")).map_err(Error::Fmu)?;
        // SAFETY: loading runs the library's initializers; that is what importing an FMU means.
        let lib = unsafe { Library::new(&so) }.map_err(|e| {
            let e = e.to_string();
            // pythonfmu binaries expect to live in a Python process (as in fmpy)
            let hint = if e.contains("undefined symbol: _Py") || e.contains("undefined symbol: Py")
            {
                " (it needs libpython loaded, e.g. LD_PRELOAD=/path/to/libpython3.x.so)"
            } else {
                ""
            };
            Error::Fmu(format!(
                "{label}: cannot load {id}{}: {e}{hint}",
                platform::LIBRARY_SUFFIX
            ))
        })?;
        let f = Functions::load(&lib, label)?;
        let (cs, me) = match self.interface {
            Interface::CoSimulation => (Some(CsFunctions::load(&lib, label)?), None),
            Interface::ModelExchange => (None, Some(MeFunctions::load(&lib, label)?)),
        };
        let provides_directional = match self.interface {
            Interface::CoSimulation => self
                .md
                .co_simulation
                .as_ref()
                .map(|c| c.provides_directional_derivative),
            Interface::ModelExchange => self
                .md
                .model_exchange
                .as_ref()
                .map(|m| m.provides_directional_derivative),
        } == Some(true);
        // SAFETY: optional symbols with their FMI 2.0 signatures.
        let opt = unsafe {
            Optional {
                get_boolean_status: lib.get(b"fmi2GetBooleanStatus\0").ok().map(|s| *s),
                get_real_status: lib.get(b"fmi2GetRealStatus\0").ok().map(|s| *s),
                reset: lib.get(b"fmi2Reset\0").ok().map(|s| *s),
                directional_derivative: if provides_directional {
                    lib.get(b"fmi2GetDirectionalDerivative\0").ok().map(|s| *s)
                } else {
                    None
                },
            }
        };
        // SAFETY: an FMI 2.0 function without arguments.
        let version = unsafe { (f.get_version)() };
        let version = if version.is_null() {
            return Err(Error::invalid(format!(
                "{label}: fmi2GetVersion returned NULL, not a version"
            )));
        } else {
            // SAFETY: checked non-null; fmi2GetVersion returns a static NUL-terminated string.
            unsafe { CStr::from_ptr(version) }
                .to_string_lossy()
                .into_owned()
        };
        if !version.starts_with("2.") {
            return Err(Error::invalid(format!(
                "{}: the binary implements FMI {version}, not 2.0",
                label
            )));
        }
        self.api = Some(Arc::new(Api {
            f,
            cs,
            me,
            opt,
            fatal: std::sync::atomic::AtomicBool::new(false),
            lib: std::mem::ManuallyDrop::new(lib),
            _dir: self.dir.take().expect("checked above"),
        }));
        Ok(())
    }

    /// Create an instance named `name` (for a Model Exchange FMU, integrated by
    /// [`crate::fmi::me::MeInstance`]).
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Box<dyn Instance>> {
        let inner = self.instantiate_fmi2(name, logging_on)?;
        Ok(match self.interface {
            Interface::CoSimulation => Box::new(inner),
            Interface::ModelExchange => Box::new(crate::fmi::me::MeInstance::new(
                Box::new(inner),
                &self.md,
                &self.me_options,
            )?),
        })
    }

    /// The bare FMI 2.0 instance, of this FMU's interface.
    pub(crate) fn instantiate_fmi2(&self, name: &str, logging_on: bool) -> Result<Fmi2Instance> {
        let Some(api) = &self.api else {
            return Err(Error::invalid(format!(
                "{}: the binary is not loaded",
                self.path.display()
            )));
        };
        let env = Box::new(LogEnv {
            sink,
            held: Mutex::new(Held::default()),
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(cosim_fmi2_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: &*env as *const LogEnv as *mut c_void,
        });
        let c_name = CString::new(name)
            .map_err(|_| Error::invalid(format!("instance name {name:?} contains NUL")))?;
        let guid = CString::new(self.md.guid.as_str()).unwrap_or_default();
        let uri = CString::new(self.resources_uri.as_str()).unwrap_or_default();
        let sites = crate::crash::sites(c_name.as_ptr());
        crate::crash::at(&sites[crate::crash::INSTANTIATE as usize]);
        // SAFETY: all pointers are valid NUL-terminated strings / our callback struct, which
        // lives (boxed) as long as the instance.
        let c = unsafe {
            (api.f.instantiate)(
                c_name.as_ptr(),
                match self.interface {
                    Interface::CoSimulation => fmi2CoSimulation,
                    Interface::ModelExchange => fmi2ModelExchange,
                },
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                logging_on as c_int,
            )
        };
        crate::crash::leave();
        if c.is_null() {
            let said = env.take_held();
            return Err(Error::Fmu(format!(
                "{name}: fmi2Instantiate of {} failed{said}",
                self.path.display()
            )));
        }
        Ok(Fmi2Instance {
            do_step: api.cs.as_ref().map(|cs| cs.do_step),
            api: api.clone(),
            c,
            name: name.to_string(),
            _c_name: c_name,
            sites,
            env,
            _callbacks: callbacks,
            booleans: Vec::new(),
            strings: Vec::new(),
        })
    }
}

/// The logger's environment: where an instance's messages go. Errors are held back and
/// reported with the failing call, so the user sees one line; the rest is printed at once.
#[repr(C)]
struct LogEnv {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    held: Mutex<Held>,
}

/// The most bytes of one FMU message kept or printed (the rest is cut, and said so).
pub const MAX_MESSAGE: usize = 2000;
/// The most bytes of error messages held back for one failing call (later ones are dropped,
/// and counted).
pub const MAX_HELD: usize = 8000;

/// Error messages held back until the failing call is reported, within [`MAX_HELD`].
#[derive(Default)]
struct Held {
    messages: Vec<String>,
    bytes: usize,
    dropped: usize,
    dropped_bytes: usize,
}

impl Held {
    fn push(&mut self, message: String, full_len: usize) {
        if self.bytes + message.len() > MAX_HELD {
            self.dropped += 1;
            self.dropped_bytes += full_len;
        } else {
            self.bytes += message.len();
            self.messages.push(message);
        }
    }
}

/// At most [`MAX_MESSAGE`] bytes of a message (cut at a character boundary), saying how
/// much was cut.
fn capped(bytes: &[u8]) -> String {
    if bytes.len() <= MAX_MESSAGE {
        return String::from_utf8_lossy(bytes).into_owned();
    }
    let mut end = MAX_MESSAGE;
    while end > 0 && (bytes[end] & 0xC0) == 0x80 {
        end -= 1;
    }
    format!(
        "{}... [{} more bytes cut]",
        String::from_utf8_lossy(&bytes[..end]),
        bytes.len() - end
    )
}

impl LogEnv {
    /// The held messages as ` (FMU said: ...)`, or nothing.
    fn take_held(&self) -> String {
        let mut held = self.held.lock().unwrap_or_else(|e| e.into_inner());
        let h = std::mem::take(&mut *held);
        if h.messages.is_empty() && h.dropped == 0 {
            String::new()
        } else {
            let mut s = format!(" (FMU said: {}", h.messages.join("; "));
            if h.dropped > 0 {
                s.push_str(&format!(
                    "; [{} more messages of {} bytes dropped]",
                    h.dropped, h.dropped_bytes
                ));
            }
            s.push(')');
            s
        }
    }
}

unsafe extern "C" fn sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: env is the LogEnv we registered; the strings come from the shim, non-NULL.
        let env = unsafe { &*(env as *const LogEnv) };
        let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        let (instance, category) = (text(instance), text(category));
        // SAFETY: as above.
        let full = unsafe { CStr::from_ptr(message) }.to_bytes();
        let message = capped(full).replace(['\n', '\r'], " ");
        if status >= Status::Error as c_int {
            env.held
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .push(message, full.len());
        } else {
            let level = if status == OK {
                log::Level::Info
            } else {
                log::Level::Warn
            };
            log::log!(target: LOG_TARGET, level, "[{instance}] {} {category}: {message}", Status::name_of_raw(status));
        }
    });
}

/// One instance of an FMI 2.0 Co-Simulation FMU. Freed on drop.
pub struct Fmi2Instance {
    pub(crate) api: Arc<Api>,
    pub(crate) c: Component,
    /// fmi2DoStep (Co-Simulation only)
    do_step: Option<ffi::fmi2DoStepTYPE>,
    name: String,
    /// The name for a crash report ([`crate::crash`]; the sites point into it), and the calls
    /// it names.
    _c_name: CString,
    pub(crate) sites: Box<crate::crash::Sites>,
    env: Box<LogEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
    /// fmi2Boolean values of the current boolean call (reused: no allocation per call)
    booleans: Vec<c_int>,
    /// the pointers of the current string call
    strings: Vec<*const c_char>,
}

// SAFETY: an instance is used by one thread at a time; FMI 2.0 allows moving it between
// threads (the raw pointers are the FMU's and ours, owned by this value).
unsafe impl Send for Fmi2Instance {}

impl Fmi2Instance {
    /// Map a status to a result; fmi2Error/fmi2Fatal/fmi2Pending name the instance and call.
    /// fmi2OK is the hot path (every call of every step): everything else is out of line.
    #[inline(always)]
    pub(crate) fn check(&self, call: &'static str, status: c_int) -> Result<c_int> {
        if status == OK {
            Ok(OK)
        } else {
            self.check_other(call, status)
        }
    }

    #[cold]
    #[inline(never)]
    fn check_other(&self, call: &'static str, status: c_int) -> Result<c_int> {
        if status == FATAL {
            self.api
                .fatal
                .store(true, std::sync::atomic::Ordering::Relaxed);
        }
        match status {
            WARNING => Ok(status),
            DISCARD if call == "fmi2DoStep" => Ok(status),
            _ => Err(Error::Fmu(format!(
                "{}: {call} returned {}{}",
                self.name,
                Status::name_of_raw(status),
                self.env.take_held()
            ))),
        }
    }

    /// What a non-OK status of fmi2DoStep means.
    #[cold]
    #[inline(never)]
    fn step_outcome(&mut self, status: c_int, t: f64, h: f64) -> Result<StepResult> {
        if self.check("fmi2DoStep", status)? != DISCARD {
            return Ok(StepResult::Completed);
        }
        self.ended(t, h)
    }

    /// After fmi2Discard: did the FMU end the simulation (and when), or refuse the step?
    fn ended(&mut self, t: f64, h: f64) -> Result<StepResult> {
        let mut end = t;
        if let Some(f) = self.api.opt.get_real_status {
            let mut last = t;
            crate::crash::at(&self.sites[crate::crash::GET_STATUS as usize]);
            // SAFETY: valid instance; `last` is a valid fmi2Real to write.
            let status = unsafe { f(self.c, fmi2LastSuccessfulTime, &mut last) };
            crate::crash::leave();
            if status == OK && last.is_finite() {
                end = last;
            }
        }
        if let Some(f) = self.api.opt.get_boolean_status {
            let mut terminated: c_int = 0;
            // A Discard without fmi2Terminated means the step could not be completed.
            crate::crash::at(&self.sites[crate::crash::GET_STATUS as usize]);
            // SAFETY: valid instance; `terminated` is a valid fmi2Boolean to write.
            let status = unsafe { f(self.c, fmi2Terminated, &mut terminated) };
            crate::crash::leave();
            if status == OK && terminated == 0 {
                return Err(Error::Fmu(format!(
                    "{}: fmi2DoStep returned fmi2Discard at t = {t} (step size {h} refused){}",
                    self.name,
                    self.env.take_held()
                )));
            }
        }
        // Messages held back with a Discard are worth showing.
        let said = self.env.take_held();
        if !said.is_empty() {
            log::warn!(target: LOG_TARGET, "[{}] simulation ended by the FMU{said}", self.name);
        }
        Ok(StepResult::Terminated(end))
    }
}

impl Fmi2Instance {
    /// A master's whole step of this instance (see [`Instance::step_real`]): fmi2SetReal,
    /// fmi2DoStep and fmi2GetReal with nothing between them but the status checks; every
    /// status other than fmi2OK is handled out of line.
    #[inline(always)]
    fn real_step(
        &mut self,
        in_vr: &[u32],
        inputs: &[f64],
        t: f64,
        h: f64,
        out_vr: &[u32],
        outputs: &mut [f64],
    ) -> StepOutcome {
        assert!(in_vr.len() == inputs.len() && out_vr.len() == outputs.len());
        if !in_vr.is_empty() {
            crate::crash::at(&self.sites[crate::crash::SET_REAL as usize]);
            // SAFETY: both arrays hold in_vr.len() elements.
            let s = unsafe {
                (self.api.f.set_real)(self.c, in_vr.as_ptr(), in_vr.len(), inputs.as_ptr())
            };
            if s != OK {
                self.check("fmi2SetReal", s).map_err(Box::new)?;
            }
        }
        let Some(do_step) = self.do_step else {
            return Err(Box::new(Error::invalid(format!(
                "{}: a Model Exchange instance has no fmi2DoStep",
                self.name
            ))));
        };
        crate::crash::at_time(&self.sites[crate::crash::DO_STEP as usize], t);
        // SAFETY: valid instance; plain values.
        let status = unsafe { do_step(self.c, t, h, 1) };
        let result = if status == OK {
            StepResult::Completed
        } else {
            self.step_outcome(status, t, h).map_err(Box::new)?
        };
        if !out_vr.is_empty() {
            crate::crash::at(&self.sites[crate::crash::GET_REAL as usize]);
            // SAFETY: both arrays hold out_vr.len() elements.
            let s = unsafe {
                (self.api.f.get_real)(self.c, out_vr.as_ptr(), out_vr.len(), outputs.as_mut_ptr())
            };
            if s != OK {
                self.check("fmi2GetReal", s).map_err(Box::new)?;
            }
        }
        Ok(result)
    }
}

impl Instance for Fmi2Instance {
    fn name(&self) -> &str {
        &self.name
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::SETUP_EXPERIMENT as usize]);
        // SAFETY: valid instance; plain values.
        let s = unsafe {
            (self.api.f.setup_experiment)(
                self.c,
                tolerance.is_some() as c_int,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        crate::crash::leave();
        self.check("fmi2SetupExperiment", s).map(drop)
    }

    fn enter_initialization_mode(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::ENTER_INITIALIZATION_MODE as usize]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.enter_initialization_mode)(self.c) };
        crate::crash::leave();
        self.check("fmi2EnterInitializationMode", s).map(drop)
    }

    fn exit_initialization_mode(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::EXIT_INITIALIZATION_MODE as usize]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.exit_initialization_mode)(self.c) };
        crate::crash::leave();
        self.check("fmi2ExitInitializationMode", s).map(drop)
    }

    fn terminate(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::TERMINATE as usize]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.terminate)(self.c) };
        crate::crash::leave();
        self.check("fmi2Terminate", s).map(drop)
    }

    fn reset(&mut self) -> Result<()> {
        let Some(f) = self.api.opt.reset else {
            return Err(Error::invalid(format!(
                "{}: the FMU has no fmi2Reset",
                self.name
            )));
        };
        crate::crash::at(&self.sites[crate::crash::RESET as usize]);
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        crate::crash::leave();
        self.check("fmi2Reset", s).map(drop)
    }

    #[inline]
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        crate::crash::at(&self.sites[crate::crash::GET_REAL as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe { (self.api.f.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s).map(drop)
    }

    #[inline]
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        crate::crash::at(&self.sites[crate::crash::SET_REAL as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe { (self.api.f.set_real)(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s).map(drop)
    }

    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        crate::crash::at(&self.sites[crate::crash::GET_INTEGER as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s =
            unsafe { (self.api.f.get_integer)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        crate::crash::leave();
        self.check("fmi2GetInteger", s).map(drop)
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        crate::crash::at(&self.sites[crate::crash::SET_INTEGER as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe { (self.api.f.set_integer)(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) };
        crate::crash::leave();
        self.check("fmi2SetInteger", s).map(drop)
    }

    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        self.booleans.resize(vr.len(), 0);
        crate::crash::at(&self.sites[crate::crash::GET_BOOLEAN as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe {
            (self.api.f.get_boolean)(self.c, vr.as_ptr(), vr.len(), self.booleans.as_mut_ptr())
        };
        crate::crash::leave();
        self.check("fmi2GetBoolean", s)?;
        for (o, &b) in out.iter_mut().zip(&self.booleans) {
            *o = b != 0;
        }
        Ok(())
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        self.booleans.clear();
        self.booleans.extend(values.iter().map(|&b| b as c_int));
        crate::crash::at(&self.sites[crate::crash::SET_BOOLEAN as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe {
            (self.api.f.set_boolean)(self.c, vr.as_ptr(), vr.len(), self.booleans.as_ptr())
        };
        crate::crash::leave();
        self.check("fmi2SetBoolean", s).map(drop)
    }

    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        self.strings.clear();
        self.strings.resize(vr.len(), std::ptr::null());
        crate::crash::at(&self.sites[crate::crash::GET_STRING as usize]);
        // SAFETY: both arrays hold vr.len() elements.
        let s = unsafe {
            (self.api.f.get_string)(self.c, vr.as_ptr(), vr.len(), self.strings.as_mut_ptr())
        };
        crate::crash::leave();
        self.check("fmi2GetString", s)?;
        for ((o, &p), r) in out.iter_mut().zip(&self.strings).zip(vr) {
            if p.is_null() {
                return Err(Error::Fmu(format!(
                    "{}: fmi2GetString returned NULL for value reference {r}, not a string",
                    self.name
                )));
            }
            o.clear();
            // SAFETY: the FMU returned NUL-terminated strings valid until its next call
            // (checked non-null above).
            o.push_str(&unsafe { CStr::from_ptr(p) }.to_string_lossy());
        }
        Ok(())
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(v.as_str()))
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| Error::invalid(format!("{}: a string value contains NUL", self.name)))?;
        let ptrs: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        crate::crash::at(&self.sites[crate::crash::SET_STRING as usize]);
        // SAFETY: both arrays hold vr.len() elements; the strings live until the call returns.
        let s = unsafe { (self.api.f.set_string)(self.c, vr.as_ptr(), vr.len(), ptrs.as_ptr()) };
        crate::crash::leave();
        self.check("fmi2SetString", s).map(drop)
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
        self.real_step(in_vr, inputs, t, h, out_vr, outputs)
    }

    #[inline]
    fn step_exchange(
        &mut self,
        x: &Exchange<f64>,
        t: f64,
        h: f64,
        outputs: &mut [f64],
    ) -> StepOutcome {
        self.real_step(&x.in_vr, &x.inputs, t, h, &x.out_vr, outputs)
    }

    /// fmi2DoStep; only a status other than fmi2OK leaves the fast path.
    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        let Some(do_step) = self.do_step else {
            return Err(Box::new(Error::invalid(format!(
                "{}: a Model Exchange instance has no fmi2DoStep",
                self.name
            ))));
        };
        crate::crash::at_time(&self.sites[crate::crash::DO_STEP as usize], t);
        // SAFETY: valid instance; plain values.
        let status = unsafe { do_step(self.c, t, h, 1) };
        if status == OK {
            Ok(StepResult::Completed)
        } else {
            self.step_outcome(status, t, h).map_err(Box::new)
        }
    }
}

impl Drop for Fmi2Instance {
    fn drop(&mut self) {
        if !self.api.fatal.load(std::sync::atomic::Ordering::Relaxed) {
            crate::crash::at(&self.sites[crate::crash::FREE_INSTANCE as usize]);
            // SAFETY: created by fmi2Instantiate, freed exactly once.
            unsafe { (self.api.f.free_instance)(self.c) };
            crate::crash::leave();
        }
        let said = self.env.take_held();
        if !said.is_empty() {
            log::warn!(target: LOG_TARGET, "[{}]{said}", self.name);
        }
    }
}
