//! Isolation: an FMU's instance in a child process of its own, so that a crash (a signal, an
//! `exit`) or a hang of the FMU ends in an error naming the call instead of taking the
//! master down (what libcosim's and ecos's `proxyfmu` do).
//!
//! [`IsolatedModel`] is a [`Model`] whose [`IsolatedInstance`]s forward every call of the
//! [`Instance`] trait, batched as the trait batches them, to a server process
//! ([`server::serve`]) that runs the in-process implementation; messages and statuses are
//! therefore the same as in process. The library does not know where a server program is:
//! the caller says how to start one ([`IsolateOptions`]; the `cosim` executable has a
//! hidden `cosim __fmu-server`).
//!
//! Process and channel: one child per instance, its standard input one end of a Unix
//! socket pair (requests and replies both travel on it, see [`protocol`]); its standard
//! output and error are the parent's. Each child gets a private `TMPDIR` (where it unpacks
//! the FMU), removed by the parent even when the child crashed. When the socket ends in the
//! middle of a call, the parent reaps the child and reports how it ended (signal number and
//! name, or exit code), naming the call (in its FMI version's terms, see [`calls`]) and
//! the time.

pub mod calls;
pub mod protocol;
pub mod server;

use crate::error::{Error, Result};
use crate::fmi::model_description::ModelDescription;
use crate::fmi::{Fmu, Instance, Model, StepOutcome, StepResult};
use calls::Calls;
use protocol::{level_from_u8, level_to_u8, read_frame, Reply, Request};
use std::borrow::Cow;
use std::ffi::OsString;
use std::io::{self, Write};
use std::os::fd::OwnedFd;
use std::os::unix::net::UnixStream;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// How to start an FMU server, and how long a call may take.
#[derive(Debug, Clone, PartialEq)]
pub struct IsolateOptions {
    /// The server executable (for the `cosim` CLI: itself).
    pub program: PathBuf,
    /// Its arguments (for the `cosim` CLI: `__fmu-server`).
    pub args: Vec<OsString>,
    /// A call that takes longer fails and its server is killed (None: wait as long as it
    /// takes).
    pub call_timeout: Option<Duration>,
}

/// An FMU whose instances run in server processes. The parent unpacks it too, to read its
/// description (with the same checks and messages as in process).
pub struct IsolatedModel {
    fmu: Fmu,
    options: IsolateOptions,
}

impl IsolatedModel {
    pub fn open(path: &Path, label: &str, options: &IsolateOptions) -> Result<IsolatedModel> {
        Ok(IsolatedModel {
            fmu: Fmu::open_unloaded_as(path, label)?,
            options: options.clone(),
        })
    }
}

impl Model for IsolatedModel {
    fn description(&self) -> &ModelDescription {
        &self.fmu.md
    }
    fn path(&self) -> &Path {
        &self.fmu.path
    }
    fn label(&self) -> &str {
        &self.fmu.label
    }
    fn instantiate(&self, name: &str, logging_on: bool) -> Result<Box<dyn Instance>> {
        Ok(Box::new(IsolatedInstance::start(
            &self.options,
            &self.fmu.md,
            &self.fmu.path,
            &self.fmu.label,
            name,
            logging_on,
        )?))
    }
}

/// An instance in a server process; dropping it frees the instance and ends the process.
pub struct IsolatedInstance {
    name: String,
    child: Child,
    writer: UnixStream,
    reader: protocol::Inbox,
    out: Vec<u8>,
    inbuf: Vec<u8>,
    timeout: Option<Duration>,
    /// the time of the call in progress (the step's start; before stepping the start time)
    time: f64,
    /// why the server is gone, once it is
    gone: Option<String>,
    /// how messages name the calls (the FMU's FMI version's functions)
    calls: Calls,
    /// the server's TMPDIR (removed after the server)
    _tmp: tempfile::TempDir,
}

/// The name of a signal, as `kill -l` spells it.
pub fn signal_name(signal: i32) -> &'static str {
    match signal {
        1 => "SIGHUP",
        2 => "SIGINT",
        3 => "SIGQUIT",
        4 => "SIGILL",
        5 => "SIGTRAP",
        6 => "SIGABRT",
        7 => "SIGBUS",
        8 => "SIGFPE",
        9 => "SIGKILL",
        10 => "SIGUSR1",
        11 => "SIGSEGV",
        12 => "SIGUSR2",
        13 => "SIGPIPE",
        14 => "SIGALRM",
        15 => "SIGTERM",
        24 => "SIGXCPU",
        25 => "SIGXFSZ",
        31 => "SIGSYS",
        _ => "unknown signal",
    }
}

/// How a server's end reads in a message about `call`.
pub fn describe_end(status: ExitStatus, call: &str) -> String {
    if let Some(s) = status.signal() {
        format!("the FMU crashed in {call} (signal {s} {})", signal_name(s))
    } else {
        match status.code() {
            Some(c) => format!("the FMU process exited with code {c} in {call}"),
            None => format!("the FMU process ended ({status}) in {call}"),
        }
    }
}

impl IsolatedInstance {
    /// Start a server and instantiate the FMU (described by `md`) in it.
    pub fn start(
        options: &IsolateOptions,
        md: &ModelDescription,
        fmu: &Path,
        label: &str,
        name: &str,
        logging_on: bool,
    ) -> Result<IsolatedInstance> {
        let fmu_abs = std::path::absolute(fmu).map_err(|e| Error::io(fmu, e))?;
        let tmp = tempfile::Builder::new()
            .prefix("cosim-isolated-")
            .tempdir()
            .map_err(|e| Error::io(std::env::temp_dir(), e))?;
        let (ours, theirs) = UnixStream::pair().map_err(|e| Error::io("socketpair", e))?;
        let program = &options.program;
        let child = Command::new(program)
            .args(&options.args)
            .env("TMPDIR", tmp.path())
            .stdin(Stdio::from(OwnedFd::from(theirs)))
            .stdout(Stdio::inherit())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| {
                Error::Fmu(format!(
                    "{name}: cannot start the FMU server {}: {e}",
                    program.display()
                ))
            })?;
        let reader = ours.try_clone().map_err(|e| Error::io("socket", e))?;
        if let Some(t) = options.call_timeout {
            reader
                .set_read_timeout(Some(t.max(Duration::from_millis(1))))
                .map_err(|e| Error::io("socket", e))?;
        }
        let mut inst = IsolatedInstance {
            name: name.to_string(),
            child,
            writer: ours,
            reader: protocol::Inbox::new(reader),
            out: Vec::new(),
            inbuf: Vec::new(),
            timeout: options.call_timeout,
            time: 0.0,
            gone: None,
            calls: Calls::of(md),
            _tmp: tmp,
        };
        let fmu_str = fmu_abs.to_str().ok_or_else(|| {
            Error::invalid(format!("{}: the path is not UTF-8", fmu_abs.display()))
        })?;
        let level = match log::max_level().to_level() {
            Some(l) => level_to_u8(l),
            None => 0,
        };
        let request = Request::Instantiate {
            fmu: Cow::Borrowed(fmu_str),
            label: Cow::Borrowed(label),
            name: Cow::Borrowed(name),
            logging_on,
            log_level: level,
        };
        match inst.call(&request)? {
            Reply::Done => Ok(inst),
            other => Err(inst.unexpected(&request, &other)),
        }
    }

    /// The server answered `request` with the wrong reply.
    #[cold]
    fn unexpected(&mut self, request: &Request, reply: &Reply) -> Error {
        let call = self.calls.name(request);
        let kind = match reply {
            Reply::Log { .. } => "Log",
            Reply::Done => "Done",
            Reply::Reals(_) => "Reals",
            Reply::Integers(_) => "Integers",
            Reply::Booleans(_) => "Booleans",
            Reply::Strings(_) => "Strings",
            Reply::Step(_) => "Step",
            Reply::StepReal(..) => "StepReal",
            Reply::Error(_) => "Error",
        };
        let m = format!(
            "{}: the FMU server answered {call} with {kind} (a protocol error)",
            self.name
        );
        self.kill();
        self.gone = Some(m.clone());
        Error::Fmu(m)
    }

    fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// The server ended (or broke the protocol) during `request`: reap it and say how,
    /// naming the call.
    #[cold]
    #[inline(never)]
    fn lost(&mut self, request: &Request, e: io::Error, started: Option<Instant>) -> Error {
        let call = self.calls.name(request);
        let timed_out = matches!(
            e.kind(),
            io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut
        ) || started
            .zip(self.timeout)
            .is_some_and(|(s, t)| s.elapsed() >= t);
        let t = self.time;
        let m = if timed_out {
            self.kill();
            let secs = self.timeout.map_or(0.0, |d| d.as_secs_f64());
            format!(
                "{}: {call} did not return within {secs} s (call timeout) at t = {t}; the FMU process was killed",
                self.name
            )
        } else {
            // a broken stream without the process ending (it closed the socket) still ends it
            let ended = match self.child.try_wait() {
                Ok(Some(s)) => Some(s),
                _ => {
                    let deadline = Instant::now() + Duration::from_secs(2);
                    loop {
                        match self.child.try_wait() {
                            Ok(Some(s)) => break Some(s),
                            Ok(None) if Instant::now() < deadline => {
                                std::thread::sleep(Duration::from_millis(1))
                            }
                            _ => {
                                self.kill();
                                break None;
                            }
                        }
                    }
                }
            };
            match ended {
                Some(s) => format!("{}: {} at t = {t}", self.name, describe_end(s, &call)),
                None => format!(
                    "{}: the FMU server broke off in {call} at t = {t} ({e}); the FMU process was killed",
                    self.name
                ),
            }
        };
        self.gone = Some(m.clone());
        Error::Fmu(m)
    }

    /// Send one request and wait for its reply, forwarding the log records before it.
    fn call(&mut self, request: &Request) -> Result<Reply> {
        if let Some(m) = &self.gone {
            return Err(Error::Fmu(format!(
                "{}: {} not called: the FMU process is gone ({m})",
                self.name,
                self.calls.name(request)
            )));
        }
        let started = self.timeout.map(|_| Instant::now());
        if let Err(e) =
            protocol::encode(request, &mut self.out).and_then(|()| self.writer.write_all(&self.out))
        {
            return Err(self.lost(request, e, started));
        }
        loop {
            if let Err(e) = self.reader.await_frame(protocol::SPIN) {
                return Err(self.lost(request, e, started));
            }
            let reply: Reply = match read_frame(&mut self.reader, &mut self.inbuf) {
                Ok(r) => r,
                Err(e) => return Err(self.lost(request, e, started)),
            };
            match reply {
                Reply::Log {
                    level,
                    target,
                    message,
                } => {
                    log::log!(target: &target, level_from_u8(level), "{message}");
                    if let (Some(s), Some(t)) = (started, self.timeout) {
                        if s.elapsed() >= t {
                            let e = io::Error::from(io::ErrorKind::TimedOut);
                            return Err(self.lost(request, e, started));
                        }
                    }
                }
                Reply::Error(e) => return Err(e.into()),
                other => return Ok(other),
            }
        }
    }

    fn unit(&mut self, request: &Request) -> Result<()> {
        match self.call(request)? {
            Reply::Done => Ok(()),
            other => Err(self.unexpected(request, &other)),
        }
    }
}

fn copy_into<T: Clone>(out: &mut [T], got: &[T]) -> bool {
    if out.len() == got.len() {
        out.clone_from_slice(got);
        true
    } else {
        false
    }
}

impl Instance for IsolatedInstance {
    fn name(&self) -> &str {
        &self.name
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        self.time = start;
        self.unit(&Request::SetupExperiment {
            tolerance,
            start,
            stop,
        })
    }

    fn enter_initialization_mode(&mut self) -> Result<()> {
        self.unit(&Request::EnterInitializationMode)
    }

    fn exit_initialization_mode(&mut self) -> Result<()> {
        self.unit(&Request::ExitInitializationMode)
    }

    fn terminate(&mut self) -> Result<()> {
        self.unit(&Request::Terminate)
    }

    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let request = Request::GetReal(Cow::Borrowed(vr));
        match self.call(&request)? {
            Reply::Reals(v) if copy_into(out, &v) => Ok(()),
            other => Err(self.unexpected(&request, &other)),
        }
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        self.unit(&Request::SetReal(Cow::Borrowed(vr), Cow::Borrowed(values)))
    }

    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let request = Request::GetInteger(Cow::Borrowed(vr));
        match self.call(&request)? {
            Reply::Integers(v) if copy_into(out, &v) => Ok(()),
            other => Err(self.unexpected(&request, &other)),
        }
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        self.unit(&Request::SetInteger(
            Cow::Borrowed(vr),
            Cow::Borrowed(values),
        ))
    }

    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let request = Request::GetBoolean(Cow::Borrowed(vr));
        match self.call(&request)? {
            Reply::Booleans(v) if copy_into(out, &v) => Ok(()),
            other => Err(self.unexpected(&request, &other)),
        }
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        self.unit(&Request::SetBoolean(
            Cow::Borrowed(vr),
            Cow::Borrowed(values),
        ))
    }

    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        assert_eq!(vr.len(), out.len());
        let request = Request::GetString(Cow::Borrowed(vr));
        match self.call(&request)? {
            Reply::Strings(v) if v.len() == out.len() => {
                for (o, s) in out.iter_mut().zip(v) {
                    *o = s;
                }
                Ok(())
            }
            other => Err(self.unexpected(&request, &other)),
        }
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        self.unit(&Request::SetString(
            Cow::Borrowed(vr),
            Cow::Borrowed(values),
        ))
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        self.time = t;
        let request = Request::DoStep { t, h };
        match self.call(&request) {
            Ok(Reply::Step(s)) => Ok(s.into()),
            Ok(other) => Err(Box::new(self.unexpected(&request, &other))),
            Err(e) => Err(Box::new(e)),
        }
    }

    /// One round trip for the whole step. Should the server die in it, the call named is
    /// the step's (fmi2DoStep, fmi3DoStep: the child cannot say which of the three it was
    /// in).
    fn step_real(
        &mut self,
        in_vr: &[u32],
        inputs: &[f64],
        t: f64,
        h: f64,
        out_vr: &[u32],
        outputs: &mut [f64],
    ) -> StepOutcome {
        assert_eq!(in_vr.len(), inputs.len());
        assert_eq!(out_vr.len(), outputs.len());
        self.time = t;
        let request = Request::StepReal {
            in_vr: Cow::Borrowed(in_vr),
            inputs: Cow::Borrowed(inputs),
            t,
            h,
            out_vr: Cow::Borrowed(out_vr),
        };
        match self.call(&request) {
            Ok(Reply::StepReal(s, v)) if copy_into(outputs, &v) => Ok(StepResult::from(s)),
            Ok(other) => Err(Box::new(self.unexpected(&request, &other))),
            Err(e) => Err(Box::new(e)),
        }
    }
}

impl Drop for IsolatedInstance {
    fn drop(&mut self) {
        if self.gone.is_none() {
            // free the instance (forwarding what it logs), then let the server end
            let _ = self.call(&Request::Free);
        }
        let _ = self.writer.shutdown(std::net::Shutdown::Both);
        if self.gone.is_none() {
            let _ = self.child.wait();
        } else {
            let _ = self.child.try_wait();
        }
    }
}
