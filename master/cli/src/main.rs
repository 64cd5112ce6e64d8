//! `cosim` command line: a thin layer over the `cosim` library (see `cli.rs`): the commands,
//! `info` as text, `plot`, the progress bar, and the library's log messages on stderr.

mod cli;
mod guard;
mod info;
mod plot;
mod plot_summary;
mod plot_track;
mod progress;
mod sweep;

use clap::Parser;
use std::io::Write;
use std::process::ExitCode;

/// The library's messages on stderr: what FMUs say as they say it (`[car] fmi2Warning ...`),
/// the master's own warnings as `warning: ...`.
struct StderrLogger;

impl log::Log for StderrLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        cosim::log_shown(metadata)
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        if record.target() == cosim::fmi::fmi2::LOG_TARGET {
            eprintln!("{}", record.args());
        } else {
            match record.level() {
                log::Level::Error => eprintln!("error: {}", record.args()),
                log::Level::Warn => eprintln!("warning: {}", record.args()),
                _ => eprintln!("{}", record.args()),
            }
        }
    }

    fn flush(&self) {}
}

static LOGGER: StderrLogger = StderrLogger;

fn main() -> ExitCode {
    // an isolated FMU's process (see cosim::fmi::isolated): before anything else is set up
    if std::env::args_os().nth(1).as_deref() == Some(std::ffi::OsStr::new(cli::SERVER_COMMAND)) {
        // Ctrl-C and a hang-up reach the whole process group: the parent handles them (stops
        // after the step, then terminates its servers), so a server must not die of them
        // first and be reported as a crash. The flag is never read: registering replaces the
        // default action.
        let ignored = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGHUP] {
            let _ = signal_hook::flag::register(sig, ignored.clone());
        }
        let rest: Vec<std::ffi::OsString> = std::env::args_os().skip(2).collect();
        match cli::server_limits(&rest) {
            Some(limits) => cosim::archive::set_limits(limits),
            None if rest.is_empty() => {}
            None => {
                eprintln!("error: cosim {}: expected SIZE RATIO", cli::SERVER_COMMAND);
                return ExitCode::FAILURE;
            }
        }
        return match cosim::fmi::isolated::server::serve() {
            Ok(()) => ExitCode::SUCCESS,
            // the parent went away (it ended, or died of its FMU's crash): nothing to say
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::BrokenPipe | std::io::ErrorKind::UnexpectedEof
                ) =>
            {
                ExitCode::FAILURE
            }
            Err(e) => {
                eprintln!("error: cosim {}: {e}", cli::SERVER_COMMAND);
                ExitCode::FAILURE
            }
        };
    }
    // A bug must still end in one readable line, not a backtrace.
    std::panic::set_hook(Box::new(|info| {
        eprintln!(
            "error: internal error (please report): {}",
            info.to_string().replace('\n', " ")
        );
    }));
    if log::set_logger(&LOGGER).is_ok() {
        // COSIM_LOG=debug: the master's debug messages too (a Model Exchange FMU's solver
        // statistics, for one)
        log::set_max_level(match std::env::var("COSIM_LOG").as_deref() {
            Ok("debug") => log::LevelFilter::Debug,
            _ => log::LevelFilter::Info,
        });
    }
    let cli = cli::Cli::parse();
    match cli::run(cli) {
        Ok(mut out) => {
            if !out.ends_with('\n') {
                out.push('\n');
            }
            let mut stdout = std::io::stdout().lock();
            match stdout
                .write_all(out.as_bytes())
                .and_then(|()| stdout.flush())
            {
                Ok(()) => ExitCode::SUCCESS,
                // the reader stopped reading (`| head`): nobody is left to tell
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: cannot write to the standard output: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Err(e) => {
            eprintln!("error: {}", e.to_string().replace('\n', " "));
            match e {
                // interrupted by a signal: 128 + its number, as a shell reports it
                cosim::Error::Interrupted { code, .. } if (1..128).contains(&code) => {
                    ExitCode::from(128 + code as u8)
                }
                _ => ExitCode::FAILURE,
            }
        }
    }
}
