//! The run loop: the communication points ([`Clock`]), the steps between two rows or
//! progress reports taken in chunks (the hot path: through the instances' trait objects, or
//! with the FMI 2.0 Co-Simulation calls inlined, [`Run::chunk_fmi2`]) and [`run_to_end`],
//! which drives them and hands the rows to the observers.

use super::*;

/// The communication points of a run: `n` steps of `step` from `start`, the last ending at
/// `stop`.
#[derive(Debug, Clone, Copy)]
struct Clock {
    start: f64,
    step: f64,
    stop: f64,
    n: usize,
}

impl Clock {
    /// The end of step `k`.
    #[inline(always)]
    fn end_of(&self, k: usize) -> f64 {
        if k + 1 == self.n {
            self.stop
        } else {
            // (i64 -> f64 is one instruction; usize -> f64 is a dozen)
            self.start + (k as i64 + 1) as f64 * self.step
        }
    }
}

/// How a chunk of steps ended.
enum ChunkEnd {
    /// All taken.
    Done,
    /// An instance ended the simulation `at` in the step that was to end at `next`.
    Ended { instance: usize, at: f64, next: f64 },
    /// A stop was requested (the code given).
    Stopped(i32),
}

impl Run {
    /// Steps `k..until` from time `t` (`until` > `k`): what the run loop does between two
    /// rows or progress reports, and its hot path, so kept in a function of its own (its
    /// registers are its own). A stop request is looked at after every step but the last
    /// (the caller looks after writing that one's row). Returns how it ended, the steps
    /// done and the time reached.
    #[inline(never)]
    fn chunk<'m>(
        &mut self,
        clock: &Clock,
        k: usize,
        until: usize,
        t: f64,
        manipulator: Option<&mut (dyn Manipulator + 'm)>,
    ) -> Result<(ChunkEnd, usize, f64)> {
        // the kind of step chosen once per chunk, not per step: the walk over the Real ports
        // then has its table at hand (in registers) for the whole chunk
        match (self.mode, manipulator) {
            (Mode::RealGaussSeidel, None) => {
                if until - k >= FAST_MIN_STEPS {
                    if let Some(r) = self.chunk_fmi2(clock, k, until, t) {
                        return r;
                    }
                }
                self.chunk_with(clock, k, until, t, |run, t, h| {
                    run.ports
                        .step_real_all(&mut run.instances, t, h, &mut run.ended)
                        .map_err(|e| *e)
                })
            }
            (_, None) => self.chunk_with(clock, k, until, t, |run, t, h| run.step(t, h)),
            (_, Some(m)) => self.chunk_with(clock, k, until, t, |run, t, h| {
                m.apply(t, &mut run.instances)?;
                run.step(t, h)
            }),
        }
    }

    /// [`Run::chunk`] of instances that are all FMI 2.0 Co-Simulation ones in this process
    /// (None when they are not, or too many): their steps inlined in the loop, the same
    /// calls in the same order ([`ports::PortTable::step_real_all_fmi2`]). Out of line, so
    /// that the other kinds of chunk keep their registers.
    #[inline(never)]
    fn chunk_fmi2(
        &mut self,
        clock: &Clock,
        mut k: usize,
        until: usize,
        mut t: f64,
    ) -> Option<Result<(ChunkEnd, usize, f64)>> {
        let mut fast: [Option<&mut Fmi2Instance>; FAST_MAX] = Default::default();
        if !self.ports.fmi2_positions(&mut self.instances, &mut fast) {
            return None;
        }
        let clock = *clock;
        let (ports, ended) = (&mut self.ports, &mut self.ended);
        Some(loop {
            let next = clock.end_of(k);
            if let Err(e) = ports.step_real_all_fmi2(&mut fast, t, next - t, ended) {
                break Err(*e);
            }
            if let Some((instance, at)) = *ended {
                break Ok((ChunkEnd::Ended { instance, at, next }, k, t));
            }
            t = next;
            k += 1;
            if k == until {
                break Ok((ChunkEnd::Done, k, t));
            }
            let code = crate::crash::stop_requested();
            if code != 0 {
                break Ok((ChunkEnd::Stopped(code), k, t));
            }
        })
    }

    /// [`Run::chunk`] with `step` taking each step.
    #[inline(always)]
    fn chunk_with(
        &mut self,
        clock: &Clock,
        mut k: usize,
        until: usize,
        mut t: f64,
        mut step: impl FnMut(&mut Run, f64, f64) -> Result<()>,
    ) -> Result<(ChunkEnd, usize, f64)> {
        let clock = *clock;
        loop {
            let next = clock.end_of(k);
            step(self, t, next - t)?;
            if let Some((instance, at)) = self.ended {
                return Ok((ChunkEnd::Ended { instance, at, next }, k, t));
            }
            t = next;
            k += 1;
            if k == until {
                return Ok((ChunkEnd::Done, k, t));
            }
            let code = crate::crash::stop_requested();
            if code != 0 {
                return Ok((ChunkEnd::Stopped(code), k, t));
            }
        }
    }
}

/// The most instances whose steps [`Run::chunk_fmi2`] inlines (their references in an array
/// on the stack, filled once per chunk); a larger system steps through the trait objects.
const FAST_MAX: usize = 8;

/// The fewest steps of a chunk for which [`Run::chunk`] finds the FMI 2.0 instances (one
/// call through the trait object each, and the array): with a row every step a chunk is one
/// step, which steps through the trait objects as before.
const FAST_MIN_STEPS: usize = 4;

/// Steps between two progress reports to the observers.
const PROGRESS_EVERY: usize = 4096;

pub(super) fn run_to_end(
    sys: &System,
    opts: &RunOptions,
    columns: &[Column],
    observers: &mut [&mut dyn Observer],
    mut manipulator: Option<&mut dyn Manipulator>,
) -> Result<RunSummary> {
    let g = grid(opts)?;
    let mut sampler = Sampler::new(columns, sys.instances.len());
    let mut run = Run::initialize(sys, opts, manipulator.as_deref_mut())?;
    run.steps = g.n;
    sampler.sample(opts.start, &mut run.instances, observers)?;
    let started = Instant::now();
    let n = g.n;
    let clock = Clock {
        start: opts.start,
        step: opts.step,
        stop: opts.stop,
        n,
    };
    let mut t = opts.start;
    // this loop is the master's hot path: the steps between two rows or progress reports
    // run in the inner loop, which only steps and checks for an end or a stop request
    let mut until_row = g.every;
    let mut until_progress = PROGRESS_EVERY;
    let mut terminated_by = None;
    let mut interrupted = 0;
    let mut k = 0;
    'run: while k < n {
        let chunk = until_row.min(until_progress).min(n - k);
        let (end, k1, t1) = run.chunk(&clock, k, k + chunk, t, manipulator.as_deref_mut())?;
        (k, t) = (k1, t1);
        match end {
            ChunkEnd::Done => {}
            ChunkEnd::Ended { instance, at, next } => {
                // a last row only for a step the FMU completed: it may have stopped at t
                // already
                if at > t + 1e-12 * t.abs().max(1.0) {
                    t = at.min(next);
                    sampler.sample_after_extra_rows(t, &mut run.instances, observers)?;
                }
                terminated_by = Some((sys.instances[instance].name.clone(), at));
                break 'run;
            }
            ChunkEnd::Stopped(code) => {
                interrupted = code;
                break 'run;
            }
        }
        until_row -= chunk;
        if until_row == 0 || k == n {
            sampler.sample_after_extra_rows(t, &mut run.instances, observers)?;
            until_row = g.every;
        }
        let code = crate::crash::stop_requested();
        if code != 0 {
            interrupted = code;
            break;
        }
        until_progress -= chunk;
        if until_progress == 0 {
            until_progress = PROGRESS_EVERY;
            for o in observers.iter_mut() {
                o.progress(k, n);
            }
        }
    }
    let stepping = started.elapsed();
    // also when an FMU asked to end the simulation: end it on every instance (as fmpy does)
    run.terminate()?;
    if interrupted != 0 {
        let mut b = ryu::Buffer::new();
        return Err(Error::Interrupted {
            code: interrupted,
            message: format!(
                "interrupted at t = {} after {} rows",
                crate::values::format_real(t, &mut b),
                sampler.rows()
            ),
        });
    }
    Ok(RunSummary {
        rows: sampler.rows(),
        end_time: t,
        terminated_by,
        stepping,
    })
}
