//! Local workers: `jobs` threads take the cases in order from a shared counter, each case on
//! a fresh clone of the system (cheap: the FMUs are shared and loaded once; their instances
//! are reused through fmi2Reset, see [`super::pool`]). Results come back to the caller's
//! thread as the cases finish, so it writes them at once. A case that fails (an FMU error, a
//! panic) is a result like any other; a signal stops every worker after its step.

use super::{CaseResult, Status, Study};
use crate::error::{Error, Result};
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

/// The default number of workers: every core this process may use.
pub fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Run the cases `todo` of `study` on `jobs` workers, handing each result to `done` as it
/// comes (on this thread). Per-case CSVs go to `case_dir` when given. Stops at the first
/// error of `done` or an interruption, after the running cases end.
pub fn run(
    study: &Study,
    todo: &[usize],
    jobs: usize,
    case_dir: Option<&Path>,
    mut done: impl FnMut(CaseResult) -> Result<()>,
) -> Result<()> {
    let jobs = jobs.clamp(1, todo.len().max(1));
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<Result<CaseResult>>();
    std::thread::scope(|scope| {
        for w in 0..jobs {
            let tx = tx.clone();
            let (next, stop) = (&next, &stop);
            std::thread::Builder::new()
                .name(format!("cosim-sweep-{w}"))
                .spawn_scoped(scope, move || loop {
                    // this worker's FMI calls are noted in a slot of its own (see crate::crash)
                    crate::crash::enter();
                    if stop.load(Ordering::Relaxed) {
                        break;
                    }
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&i) = todo.get(k) else { break };
                    let csv = case_dir.map(|d| d.join(study.case_file(i)));
                    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        study.run_case(i, csv.as_deref())
                    }))
                    .unwrap_or_else(|p| {
                        let what = p
                            .downcast_ref::<&str>()
                            .map(|s| s.to_string())
                            .or_else(|| p.downcast_ref::<String>().cloned())
                            .unwrap_or_else(|| "a panic".into());
                        Ok(CaseResult {
                            index: i,
                            status: Status::Failed(format!("panicked: {what}")),
                            metrics: Vec::new(),
                            wall: 0.0,
                        })
                    });
                    let end = r.is_err();
                    if tx.send(r).is_err() || end {
                        stop.store(true, Ordering::Relaxed);
                        break;
                    }
                })
                .map_err(|e| Error::invalid(format!("cannot start a worker thread: {e}")))?;
        }
        drop(tx);
        let mut first: Result<()> = Ok(());
        for r in rx {
            if first.is_err() {
                continue;
            }
            match r.and_then(&mut done) {
                Ok(()) => {}
                Err(e) => {
                    stop.store(true, Ordering::Relaxed);
                    first = Err(e);
                }
            }
        }
        first
    })
}
