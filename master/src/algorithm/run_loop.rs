//! The run loop: the communication points ([`Clock`]), the steps between two rows or
//! progress reports taken in chunks (the hot path) by a [`Stepper`]: through the instances'
//! trait objects ([`Boxed`]), or, when every instance is an in-process FMI 2.0 or 3.0
//! Co-Simulation one and only Reals cross the connections, with their calls inlined
//! ([`DirectRun`], [`crate::fmi::direct`]); and [`run_to_end`], which drives them and hands
//! the rows to the observers.

use super::*;
use crate::fmi::direct::{ByPosition, Direct, DirectStep};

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
            (Mode::RealGaussSeidel, None) => self.chunk_with(clock, k, until, t, |run, t, h| {
                run.ports
                    .step_real_all(&mut run.instances, t, h, &mut run.ended)
                    .map_err(|e| *e)
            }),
            (_, None) => self.chunk_with(clock, k, until, t, |run, t, h| run.step(t, h)),
            (_, Some(m)) => self.chunk_with(clock, k, until, t, |run, t, h| {
                m.apply(t, &mut run.instances)?;
                run.step(t, h)
            }),
        }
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

/// What takes a run's steps between two rows and reads the instances for a row.
trait Stepper {
    /// Steps `k..until` from time `t` (`until` > `k`), as [`Run::chunk`].
    fn chunk(
        &mut self,
        clock: &Clock,
        k: usize,
        until: usize,
        t: f64,
    ) -> Result<(ChunkEnd, usize, f64)>;
    /// The rows at `t` ([`Sampler::sample_after_extra_rows`]).
    fn sample(
        &mut self,
        sampler: &mut Sampler,
        t: f64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()>;
}

/// Steps through the instances' trait objects (any system, any mode, a manipulator).
struct Boxed<'r, 'm> {
    run: &'r mut Run,
    manipulator: Option<&'r mut (dyn Manipulator + 'm)>,
}

impl Stepper for Boxed<'_, '_> {
    fn chunk(
        &mut self,
        clock: &Clock,
        k: usize,
        until: usize,
        t: f64,
    ) -> Result<(ChunkEnd, usize, f64)> {
        let m = self.manipulator.as_deref_mut();
        self.run.chunk(clock, k, until, t, m)
    }

    fn sample(
        &mut self,
        sampler: &mut Sampler,
        t: f64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        sampler.sample_after_extra_rows(t, &mut self.run.instances[..], observers)
    }
}

/// Steps direct instances (kept in step order), each instance's calls inlined in the loop
/// ([`ports::PortTable::step_real_all_direct`]): the same calls in the same order as
/// [`Boxed`] makes through the trait objects, taken out of their boxes once per run.
struct DirectRun<'a, D> {
    ports: &'a mut ports::PortTable,
    ended: &'a mut Option<(usize, f64)>,
    fast: Vec<D>,
}

impl<D: DirectStep> Stepper for DirectRun<'_, D> {
    #[inline(always)]
    fn chunk(
        &mut self,
        clock: &Clock,
        k: usize,
        until: usize,
        t: f64,
    ) -> Result<(ChunkEnd, usize, f64)> {
        direct_chunk(self.ports, &mut self.fast, self.ended, *clock, k, until, t)
    }

    fn sample(
        &mut self,
        sampler: &mut Sampler,
        t: f64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        let mut instances = ByPosition {
            fast: &mut self.fast,
            position: self.ports.positions(),
        };
        sampler.sample_after_extra_rows(t, &mut instances, observers)
    }
}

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
    sampler.sample(opts.start, &mut run.instances[..], observers)?;
    let started = Instant::now();
    let n = g.n;
    let clock = Clock {
        start: opts.start,
        step: opts.step,
        stop: opts.stop,
        n,
    };
    let end = if run.mode == Mode::RealGaussSeidel && manipulator.is_none() {
        drive_direct(
            &mut run,
            &mut sampler,
            &clock,
            g.every,
            opts.start,
            observers,
        )
    } else {
        None
    };
    let end = match end {
        Some(end) => end?,
        None => {
            let mut boxed = Boxed {
                run: &mut run,
                manipulator,
            };
            drive(
                &mut boxed,
                &mut sampler,
                &clock,
                g.every,
                opts.start,
                observers,
            )?
        }
    };
    let (t, interrupted) = (end.t, end.interrupted);
    let terminated_by = end
        .terminated
        .map(|(instance, at)| (sys.instances[instance].name.clone(), at));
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

/// [`DirectRun`]'s chunk: [`Run::chunk_with`]'s loop written out again, not shared through a
/// closure (which cost the direct path 16-30 instructions a step, the result coming back
/// through memory); a function of its own, so that its loop has the registers to itself, and with the table, the instances and the end as arguments, which tells the
/// compiler that the FMUs' calls cannot change them (it keeps them in registers).
#[inline(never)]
fn direct_chunk<D: DirectStep>(
    ports: &mut ports::PortTable,
    fast: &mut [D],
    ended: &mut Option<(usize, f64)>,
    clock: Clock,
    mut k: usize,
    until: usize,
    mut t: f64,
) -> Result<(ChunkEnd, usize, f64)> {
    loop {
        let next = clock.end_of(k);
        let end = ports
            .step_real_all_direct(fast, t, next - t)
            .map_err(|e| *e)?;
        if let Some((instance, at)) = end {
            *ended = end;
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

/// Where [`drive`] stopped.
struct End {
    t: f64,
    /// the instance that ended the simulation, and when
    terminated: Option<(usize, f64)>,
    /// the code of a stop request (0: none)
    interrupted: i32,
}

/// [`drive`] with the instances stepped directly, when every one can be
/// ([`ports::PortTable::direct`]; None otherwise): monomorphized for all FMI 2.0, all FMI
/// 3.0, and a mix.
fn drive_direct(
    run: &mut Run,
    sampler: &mut Sampler,
    clock: &Clock,
    every: usize,
    t: f64,
    observers: &mut [&mut dyn Observer],
) -> Option<Result<End>> {
    let Run {
        ports,
        instances,
        ended,
        ..
    } = run;
    let fast = ports.direct(instances)?;
    let (ports, ended) = (&mut *ports, &mut *ended);
    Some(if fast.iter().all(|d| matches!(d, Direct::Fmi2(_))) {
        let fast = fast.into_iter().filter_map(Direct::into_fmi2).collect();
        DirectRun { ports, ended, fast }.drive(sampler, clock, every, t, observers)
    } else if fast.iter().all(|d| matches!(d, Direct::Fmi3(_))) {
        let fast = fast.into_iter().filter_map(Direct::into_fmi3).collect();
        DirectRun { ports, ended, fast }.drive(sampler, clock, every, t, observers)
    } else {
        DirectRun { ports, ended, fast }.drive(sampler, clock, every, t, observers)
    })
}

impl<D: DirectStep> DirectRun<'_, D> {
    /// [`drive`], then the instances told where the run ended.
    fn drive(
        mut self,
        sampler: &mut Sampler,
        clock: &Clock,
        every: usize,
        t: f64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<End> {
        let end = drive(&mut self, sampler, clock, every, t, observers)?;
        for d in &mut self.fast {
            d.run_ended(end.t);
        }
        Ok(end)
    }
}

/// The steps of a run from `t` (step 0) to its end, a row every `every` steps: the master's
/// hot path. The steps between two rows or progress reports run in the stepper's chunk,
/// which only steps and checks for an end or a stop request.
fn drive<S: Stepper>(
    stepper: &mut S,
    sampler: &mut Sampler,
    clock: &Clock,
    every: usize,
    mut t: f64,
    observers: &mut [&mut dyn Observer],
) -> Result<End> {
    let n = clock.n;
    let mut until_row = every;
    let mut until_progress = PROGRESS_EVERY;
    let mut k = 0;
    while k < n {
        let chunk = until_row.min(until_progress).min(n - k);
        let (end, k1, t1) = stepper.chunk(clock, k, k + chunk, t)?;
        (k, t) = (k1, t1);
        match end {
            ChunkEnd::Done => {}
            ChunkEnd::Ended { instance, at, next } => {
                // a last row only for a step the FMU completed: it may have stopped at t
                // already
                if at > t + 1e-12 * t.abs().max(1.0) {
                    t = at.min(next);
                    stepper.sample(sampler, t, observers)?;
                }
                return Ok(End {
                    t,
                    terminated: Some((instance, at)),
                    interrupted: 0,
                });
            }
            ChunkEnd::Stopped(code) => {
                return Ok(End {
                    t,
                    terminated: None,
                    interrupted: code,
                });
            }
        }
        until_row -= chunk;
        if until_row == 0 || k == n {
            stepper.sample(sampler, t, observers)?;
            until_row = every;
        }
        let code = crate::crash::stop_requested();
        if code != 0 {
            return Ok(End {
                t,
                terminated: None,
                interrupted: code,
            });
        }
        until_progress -= chunk;
        if until_progress == 0 {
            until_progress = PROGRESS_EVERY;
            for o in observers.iter_mut() {
                o.progress(k, n);
            }
        }
    }
    Ok(End {
        t,
        terminated: None,
        interrupted: 0,
    })
}
