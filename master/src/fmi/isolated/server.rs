//! The FMU server: the child process of an isolated instance. It reads [`Request`]s from its
//! standard input (one end of a socket pair, see [`super`]), runs them on the in-process
//! FMI implementation ([`crate::fmi::open`]) and writes the [`Reply`]s back on the same
//! socket; what the FMU logs travels back as [`Reply::Log`] frames as it happens.

use super::protocol::{level_from_u8, level_to_u8, read_frame, write_frame, Reply, Request, Step};
use crate::error::Error;
use crate::fmi;
use std::io::{self, Write};
use std::os::fd::AsFd;
use std::os::unix::net::UnixStream;
use std::path::Path;
use std::sync::{Mutex, OnceLock};

/// The socket's writing side, shared by the server loop and the logger.
struct Out {
    stream: UnixStream,
    buf: Vec<u8>,
}

static OUT: OnceLock<Mutex<Out>> = OnceLock::new();

fn send(reply: &Reply) -> io::Result<()> {
    let Some(out) = OUT.get() else {
        return Err(io::Error::other("not serving"));
    };
    let mut out = out.lock().unwrap_or_else(|e| e.into_inner());
    let Out { stream, buf } = &mut *out;
    write_frame(stream, reply, buf)?;
    stream.flush()
}

/// Forwards every `log` record to the parent.
struct Forward;

impl log::Log for Forward {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::max_level()
    }
    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            let _ = send(&Reply::Log {
                level: level_to_u8(record.level()),
                target: record.target().to_string(),
                message: record.args().to_string(),
            });
        }
    }
    fn flush(&self) {}
}

static FORWARD: Forward = Forward;

fn done<T>(r: crate::Result<T>, ok: impl FnOnce(T) -> Reply) -> Reply {
    match r {
        Ok(v) => ok(v),
        Err(e) => Reply::Error((&e).into()),
    }
}

fn step(r: fmi::StepOutcome) -> crate::Result<Step> {
    r.map(Step::from).map_err(|e| *e)
}

/// Serve one instance on standard input (a socket), until [`Request::Free`] or the end of
/// the stream. This is the whole of a server program (`cosim __fmu-server` calls it; a
/// binding can ship its own executable that does): it installs a logger of its own, so the
/// caller must not have installed one. Returns when the instance is freed.
pub fn serve() -> io::Result<()> {
    let fd = io::stdin().as_fd().try_clone_to_owned()?;
    let stream = UnixStream::from(fd);
    let reader_side = stream.try_clone()?;
    OUT.set(Mutex::new(Out {
        stream,
        buf: Vec::new(),
    }))
    .map_err(|_| io::Error::other("serve() called twice"))?;
    log::set_logger(&FORWARD).map_err(|_| io::Error::other("a logger is already installed"))?;
    let mut reader = super::protocol::Inbox::new(reader_side);
    let mut inbuf = Vec::new();

    let first: Request = read_frame(&mut reader, &mut inbuf)?;
    let Request::Instantiate {
        fmu,
        label,
        name,
        logging_on,
        log_level,
    } = first
    else {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            "the first request must be Instantiate",
        ));
    };
    log::set_max_level(match log_level {
        0 => log::LevelFilter::Off,
        l => level_from_u8(l).to_level_filter(),
    });
    let opened = fmi::open(Path::new(&*fmu), &label, true)
        .and_then(|model| model.instantiate(&name, logging_on).map(|i| (model, i)));
    let (_model, mut inst) = match opened {
        Ok(v) => v,
        Err(e) => return send(&Reply::Error((&e).into())),
    };
    send(&Reply::Done)?;

    let mut reals = Vec::new();
    loop {
        reader.await_frame(super::protocol::SPIN)?;
        let request: Request = match read_frame(&mut reader, &mut inbuf) {
            Ok(r) => r,
            // the parent went away: free the instance and end
            Err(e) if e.kind() == io::ErrorKind::UnexpectedEof => break,
            Err(e) => return Err(e),
        };
        let reply = match request {
            Request::Free => break,
            Request::Instantiate { .. } => {
                Reply::Error((&Error::invalid(format!("{name}: already instantiated"))).into())
            }
            Request::SetupExperiment {
                tolerance,
                start,
                stop,
            } => done(inst.setup_experiment(tolerance, start, stop), |()| {
                Reply::Done
            }),
            Request::EnterInitializationMode => {
                done(inst.enter_initialization_mode(), |()| Reply::Done)
            }
            Request::ExitInitializationMode => {
                done(inst.exit_initialization_mode(), |()| Reply::Done)
            }
            Request::Terminate => done(inst.terminate(), |()| Reply::Done),
            Request::GetReal(vr) => {
                let mut out = vec![0.0; vr.len()];
                done(inst.get_real(&vr, &mut out), |()| Reply::Reals(out))
            }
            Request::SetReal(vr, v) => done(inst.set_real(&vr, &v), |()| Reply::Done),
            Request::GetInteger(vr) => {
                let mut out = vec![0; vr.len()];
                done(inst.get_integer(&vr, &mut out), |()| Reply::Integers(out))
            }
            Request::SetInteger(vr, v) => done(inst.set_integer(&vr, &v), |()| Reply::Done),
            Request::GetBoolean(vr) => {
                let mut out = vec![false; vr.len()];
                done(inst.get_boolean(&vr, &mut out), |()| Reply::Booleans(out))
            }
            Request::SetBoolean(vr, v) => done(inst.set_boolean(&vr, &v), |()| Reply::Done),
            Request::GetString(vr) => {
                let mut out = vec![String::new(); vr.len()];
                done(inst.get_string(&vr, &mut out), |()| Reply::Strings(out))
            }
            Request::SetString(vr, v) => done(inst.set_string(&vr, &v), |()| Reply::Done),
            Request::DoStep { t, h } => done(step(inst.do_step(t, h)), Reply::Step),
            Request::StepReal {
                in_vr,
                inputs,
                t,
                h,
                out_vr,
            } => {
                reals.clear();
                reals.resize(out_vr.len(), 0.0);
                let r = step(inst.step_real(&in_vr, &inputs, t, h, &out_vr, &mut reals));
                done(r, |s| Reply::StepReal(s, std::mem::take(&mut reals)))
            }
        };
        send(&reply)?;
        if let Reply::StepReal(_, v) = reply {
            reals = v; // keep the allocation
        }
    }
    // free the instance (its held messages are logged, so forwarded) before answering
    drop(inst);
    send(&Reply::Done)
}
