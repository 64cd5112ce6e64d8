//! The wire protocol between a proxy instance (the parent) and its FMU server (the child):
//! frames of a little-endian `u32` length and a postcard-encoded [`Request`] or [`Reply`].
//!
//! One request, then any number of [`Reply::Log`] frames (what the FMU logged during the
//! call, in order), then the reply. Numbers travel as their bytes (`f64` bit for bit).

use crate::error::Error;
use crate::fmi::StepResult;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;
use std::io::{self, Read, Write};

/// What the parent asks. Borrowed when sent, owned when received.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Request<'a> {
    /// The first request: open `fmu` (named `label` in messages) and instantiate it as
    /// `name`; `log_level` is the parent's `log::max_level()` (0 off .. 5 trace).
    Instantiate {
        fmu: Cow<'a, str>,
        label: Cow<'a, str>,
        name: Cow<'a, str>,
        logging_on: bool,
        log_level: u8,
    },
    SetupExperiment {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    GetReal(Cow<'a, [u32]>),
    SetReal(Cow<'a, [u32]>, Cow<'a, [f64]>),
    GetInteger(Cow<'a, [u32]>),
    SetInteger(Cow<'a, [u32]>, Cow<'a, [i32]>),
    GetBoolean(Cow<'a, [u32]>),
    SetBoolean(Cow<'a, [u32]>, Cow<'a, [bool]>),
    GetString(Cow<'a, [u32]>),
    SetString(Cow<'a, [u32]>, Cow<'a, [String]>),
    DoStep {
        t: f64,
        h: f64,
    },
    /// [`crate::fmi::Instance::step_real`]: set, step, get in one round trip.
    StepReal {
        in_vr: Cow<'a, [u32]>,
        inputs: Cow<'a, [f64]>,
        t: f64,
        h: f64,
        out_vr: Cow<'a, [u32]>,
    },
    /// Free the instance (the server then exits).
    Free,
}

/// How a step ended, on the wire.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Step {
    Completed,
    Terminated(f64),
}

impl From<StepResult> for Step {
    fn from(r: StepResult) -> Self {
        match r {
            StepResult::Completed => Step::Completed,
            StepResult::Terminated(t) => Step::Terminated(t),
        }
    }
}

impl From<Step> for StepResult {
    fn from(r: Step) -> Self {
        match r {
            Step::Completed => StepResult::Completed,
            Step::Terminated(t) => StepResult::Terminated(t),
        }
    }
}

/// An [`Error`] on the wire: the same variant and message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum WireError {
    Io {
        path: String,
        message: String,
    },
    Parse {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    Invalid(String),
    Fmu(String),
    Interrupted {
        code: i32,
        message: String,
    },
}

impl From<&Error> for WireError {
    fn from(e: &Error) -> Self {
        match e {
            Error::Io { path, source } => WireError::Io {
                path: path.display().to_string(),
                message: source.to_string(),
            },
            Error::Parse {
                file,
                line,
                column,
                message,
            } => WireError::Parse {
                file: file.clone(),
                line: *line,
                column: *column,
                message: message.clone(),
            },
            Error::Invalid(m) => WireError::Invalid(m.clone()),
            Error::Fmu(m) => WireError::Fmu(m.clone()),
            Error::Interrupted { code, message } => WireError::Interrupted {
                code: *code,
                message: message.clone(),
            },
        }
    }
}

impl From<WireError> for Error {
    fn from(e: WireError) -> Self {
        match e {
            WireError::Io { path, message } => Error::io(path, io::Error::other(message)),
            WireError::Parse {
                file,
                line,
                column,
                message,
            } => Error::Parse {
                file,
                line,
                column,
                message,
            },
            WireError::Invalid(m) => Error::Invalid(m),
            WireError::Fmu(m) => Error::Fmu(m),
            WireError::Interrupted { code, message } => Error::Interrupted { code, message },
        }
    }
}

/// What the server answers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Reply {
    /// A `log` record of the server (the FMU's messages, target `fmu`), sent as it happens;
    /// `level` as `log::Level` (1 error .. 5 trace).
    Log {
        level: u8,
        target: String,
        message: String,
    },
    Done,
    Reals(Vec<f64>),
    Integers(Vec<i32>),
    Booleans(Vec<bool>),
    Strings(Vec<String>),
    Step(Step),
    StepReal(Step, Vec<f64>),
    Error(WireError),
}

fn invalid(e: postcard::Error) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, e)
}

/// Encode `message` as one frame into `buf` (cleared first), ready for one `write_all`.
pub fn encode<T: Serialize>(message: &T, buf: &mut Vec<u8>) -> io::Result<()> {
    buf.clear();
    buf.extend_from_slice(&[0; 4]);
    let mut out = postcard::to_extend(message, std::mem::take(buf)).map_err(invalid)?;
    let len = u32::try_from(out.len() - 4)
        .map_err(|_| io::Error::new(io::ErrorKind::InvalidData, "frame over 4 GiB"))?;
    out[..4].copy_from_slice(&len.to_le_bytes());
    *buf = out;
    Ok(())
}

/// Write one frame.
pub fn write_frame<T: Serialize>(
    w: &mut impl Write,
    message: &T,
    buf: &mut Vec<u8>,
) -> io::Result<()> {
    encode(message, buf)?;
    w.write_all(buf)
}

/// How long a reader spins before it blocks (see [`Inbox::await_frame`]).
pub const SPIN: std::time::Duration = std::time::Duration::from_micros(100);

/// The receiving side of a socket, buffered, that can wait for data by spinning on
/// non-blocking receives (`MSG_DONTWAIT`, which leaves the socket itself blocking: its
/// writing twin shares the file status flags, and toggling them cost two syscalls a call).
pub struct Inbox {
    stream: std::os::unix::net::UnixStream,
    buf: Box<[u8]>,
    pos: usize,
    end: usize,
}

impl Inbox {
    pub fn new(stream: std::os::unix::net::UnixStream) -> Inbox {
        Inbox {
            stream,
            buf: vec![0; 64 * 1024].into_boxed_slice(),
            pos: 0,
            end: 0,
        }
    }

    /// Wait for the next frame, polling non-blocking receives for up to `spin` (yielding
    /// between tries) before the next read blocks. A blocked reader is woken by the
    /// scheduler, which on an idle machine costs tens of µs per call, far more than a call
    /// of a lab FMU; a short spin answers in a few µs. Data received while spinning goes
    /// straight into the buffer, so a call costs no syscall beyond the reads themselves.
    pub fn await_frame(&mut self, spin: std::time::Duration) -> io::Result<()> {
        use rustix::io::Errno;
        use rustix::net::{recv, RecvFlags};
        if self.pos < self.end {
            return Ok(());
        }
        let start = std::time::Instant::now();
        loop {
            match recv(&self.stream, &mut self.buf[..], RecvFlags::DONTWAIT) {
                // data, or the end of the stream (0), which the next read reports
                Ok((n, _)) => {
                    self.pos = 0;
                    self.end = n;
                    return Ok(());
                }
                Err(Errno::AGAIN) => {
                    if start.elapsed() >= spin {
                        return Ok(());
                    }
                    // give the core away when another process is runnable (on a machine
                    // with fewer cores than servers the one that must answer may be
                    // waiting for it)
                    std::thread::yield_now();
                }
                Err(Errno::INTR) => {}
                Err(e) => return Err(e.into()),
            }
        }
    }
}

impl io::BufRead for Inbox {
    fn fill_buf(&mut self) -> io::Result<&[u8]> {
        if self.pos >= self.end {
            self.end = (&self.stream).read(&mut self.buf)?;
            self.pos = 0;
        }
        Ok(&self.buf[self.pos..self.end])
    }

    fn consume(&mut self, n: usize) {
        self.pos = (self.pos + n).min(self.end);
    }
}

impl Read for Inbox {
    fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
        use io::BufRead;
        // large reads bypass the buffer, as std's BufReader does
        if self.pos >= self.end && out.len() >= self.buf.len() {
            return (&self.stream).read(out);
        }
        let n = {
            let avail = self.fill_buf()?;
            let n = avail.len().min(out.len());
            out[..n].copy_from_slice(&avail[..n]);
            n
        };
        self.consume(n);
        Ok(n)
    }
}

/// Read one frame into `buf` and decode it (borrowing from `buf`). A clean end of the
/// stream before a frame starts is `UnexpectedEof`.
pub fn read_frame<'b, T: Deserialize<'b>>(
    r: &mut impl Read,
    buf: &'b mut Vec<u8>,
) -> io::Result<T> {
    let mut len = [0u8; 4];
    r.read_exact(&mut len)?;
    let len = u32::from_le_bytes(len) as usize;
    buf.clear();
    buf.resize(len, 0);
    r.read_exact(buf)?;
    postcard::from_bytes(buf).map_err(invalid)
}

/// `log::Level` as a number and back.
pub fn level_to_u8(l: log::Level) -> u8 {
    l as usize as u8
}

pub fn level_from_u8(l: u8) -> log::Level {
    match l {
        0 | 1 => log::Level::Error,
        2 => log::Level::Warn,
        3 => log::Level::Info,
        4 => log::Level::Debug,
        _ => log::Level::Trace,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip_request(r: &Request) -> Request<'static> {
        let mut buf = Vec::new();
        encode(r, &mut buf).unwrap();
        assert_eq!(
            u32::from_le_bytes(buf[..4].try_into().unwrap()) as usize,
            buf.len() - 4
        );
        let mut inbuf = Vec::new();
        let got: Request = read_frame(&mut &buf[..], &mut inbuf).unwrap();
        // owned: independent of the buffer
        match got {
            Request::StepReal {
                in_vr,
                inputs,
                t,
                h,
                out_vr,
            } => Request::StepReal {
                in_vr: Cow::Owned(in_vr.into_owned()),
                inputs: Cow::Owned(inputs.into_owned()),
                t,
                h,
                out_vr: Cow::Owned(out_vr.into_owned()),
            },
            Request::SetReal(v, x) => {
                Request::SetReal(Cow::Owned(v.into_owned()), Cow::Owned(x.into_owned()))
            }
            Request::SetString(v, x) => {
                Request::SetString(Cow::Owned(v.into_owned()), Cow::Owned(x.into_owned()))
            }
            Request::Instantiate {
                fmu,
                label,
                name,
                logging_on,
                log_level,
            } => Request::Instantiate {
                fmu: Cow::Owned(fmu.into_owned()),
                label: Cow::Owned(label.into_owned()),
                name: Cow::Owned(name.into_owned()),
                logging_on,
                log_level,
            },
            Request::DoStep { t, h } => Request::DoStep { t, h },
            other => panic!("not covered here: {other:?}"),
        }
    }

    #[test]
    fn requests_round_trip_bit_for_bit() {
        let odd = [
            f64::NAN,
            -0.0,
            f64::MIN_POSITIVE / 2.0,
            f64::INFINITY,
            1e-300,
            0.1 + 0.2,
        ];
        let nan_payload = f64::from_bits(0x7ff8_0000_dead_beef);
        let inputs: Vec<f64> = odd.iter().copied().chain([nan_payload]).collect();
        let vr: Vec<u32> = (0..inputs.len() as u32)
            .map(|k| k * 1000 + u32::MAX / 3)
            .collect();
        let r = Request::StepReal {
            in_vr: Cow::Borrowed(&vr),
            inputs: Cow::Borrowed(&inputs),
            t: 0.1 + 0.2,
            h: 1e-4,
            out_vr: Cow::Borrowed(&[7, 8]),
        };
        let Request::StepReal { inputs: got, t, .. } = round_trip_request(&r) else {
            unreachable!()
        };
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&got), bits(&inputs));
        assert_eq!(t.to_bits(), (0.1f64 + 0.2).to_bits());
        for r in [
            Request::SetReal(Cow::Borrowed(&[1, 2]), Cow::Borrowed(&[1.5, -2.5])),
            Request::SetString(
                Cow::Borrowed(&[3]),
                Cow::Owned(vec!["ünïcode; with \n newline".to_string()]),
            ),
            Request::Instantiate {
                fmu: "/tmp/a b.fmu".into(),
                label: "resources/car.fmu".into(),
                name: "car".into(),
                logging_on: true,
                log_level: 3,
            },
            Request::DoStep { t: 1.0, h: 0.5 },
        ] {
            assert_eq!(round_trip_request(&r), r);
        }
    }

    #[test]
    fn replies_round_trip_and_frames_follow_each_other() {
        let replies = vec![
            Reply::Log {
                level: 2,
                target: "fmu".into(),
                message: "[car] fmi2Warning logAll: careful".into(),
            },
            Reply::Done,
            Reply::Reals(vec![0.1, f64::NEG_INFINITY]),
            Reply::Integers(vec![i32::MIN, 3]),
            Reply::Booleans(vec![true, false]),
            Reply::Strings(vec![String::new(), "x".into()]),
            Reply::Step(Step::Terminated(2.5)),
            Reply::StepReal(Step::Completed, vec![1.0, 2.0]),
            Reply::Error(WireError::Fmu(
                "car: fmi2DoStep returned fmi2Error (FMU said: no)".into(),
            )),
        ];
        let mut stream = Vec::new();
        let mut buf = Vec::new();
        for r in &replies {
            write_frame(&mut stream, r, &mut buf).unwrap();
        }
        let mut reader = &stream[..];
        let mut inbuf = Vec::new();
        for r in &replies {
            let got: Reply = read_frame(&mut reader, &mut inbuf).unwrap();
            assert_eq!(&got, r);
        }
        let end = read_frame::<Reply>(&mut reader, &mut inbuf).unwrap_err();
        assert_eq!(end.kind(), io::ErrorKind::UnexpectedEof);
    }

    #[test]
    fn errors_keep_their_variant_and_message() {
        let errors = [
            Error::Fmu("car: fmi2SetReal returned fmi2Error".into()),
            Error::invalid("component \"car\": bad"),
            Error::Parse {
                file: "a.xml".into(),
                line: 3,
                column: 4,
                message: "m".into(),
            },
            Error::io("/x/y", io::Error::other("gone")),
        ];
        for e in &errors {
            let back = Error::from(WireError::from(e));
            assert_eq!(back.to_string(), e.to_string());
            assert_eq!(std::mem::discriminant(&back), std::mem::discriminant(e));
        }
    }

    #[test]
    fn a_truncated_frame_is_an_error_not_a_value() {
        let mut buf = Vec::new();
        encode(&Reply::Reals(vec![1.0, 2.0]), &mut buf).unwrap();
        let mut inbuf = Vec::new();
        let cut = &buf[..buf.len() - 3];
        assert!(read_frame::<Reply>(&mut &cut[..], &mut inbuf).is_err());
    }
}
