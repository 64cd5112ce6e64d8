//! Multi-rate components: an instance with a step size of its own (an integer multiple `d`
//! of the base step) steps once per `d` base steps, its inputs and outputs held in between.
//!
//! Its window `[t_k, t_k+d]` begins at a base step `k` that is a multiple of `d`. It steps
//! over the whole window at the window's last base step; right after, its inputs for the
//! next window are set (from the newest outputs: Gauss-Seidel's, or the previous
//! communication point's with Jacobi, which is then the window's beginning) and its outputs
//! read again. So between its steps it sits at `t_k` with the inputs of `t_k`: the others and
//! the result rows see its values change only at its own communication points (a zero-order
//! hold, libcosim's decimation). The first window's inputs are those initialization set;
//! the last window ends at the stop time.
//!
//! This general step (also used when algebraic loops are iterated) is kept off the hot path:
//! a single-rate system without loops steps as before.

use super::{Algorithm, Run};
use crate::error::{Error, Result};
use crate::fmi::StepResult;
use crate::system::System;

/// Each instance's step as a number of base steps `step`: 1 for those without a step size of
/// their own; an error names a step size that is not an integer multiple of `step`.
pub fn factors(sys: &System, step: f64) -> Result<Vec<usize>> {
    let mut out = Vec::with_capacity(sys.instances.len());
    for d in &sys.instances {
        let Some(s) = d.step_size else {
            out.push(1);
            continue;
        };
        let mut b1 = ryu::Buffer::new();
        let mut b2 = ryu::Buffer::new();
        let (sf, bf) = (
            crate::values::format_real(s, &mut b1),
            crate::values::format_real(step, &mut b2),
        );
        if !(s.is_finite() && s > 0.0) {
            return Err(Error::invalid(format!(
                "component \"{}\": its step size {sf} s must be a finite number > 0",
                d.name
            )));
        }
        let ratio = s / step;
        let whole = ratio.round();
        if !(whole >= 1.0 && (ratio - whole).abs() <= 1e-9 * whole) || whole > u32::MAX as f64 {
            return Err(Error::invalid(format!(
                "component \"{}\": its step size {sf} s is not an integer multiple of the base \
                 step {bf} s (non-integer rate)",
                d.name
            )));
        }
        out.push(whole as usize);
    }
    Ok(out)
}

impl Run {
    /// One base step from `t` to `t + h` with multi-rate instances and/or iterated loops.
    pub(super) fn step_general(&mut self, t: f64, h: f64) -> Result<()> {
        let j = self.step_index;
        self.step_index += 1;
        let last = j + 1 >= self.steps;
        let end = t + h;
        match self.algorithm {
            Algorithm::GaussSeidel => {
                for p in 0..self.order.len() {
                    let i = self.order[p];
                    let d = self.factors[i];
                    if d == 1 {
                        if self.ports.flags(i).has_inputs {
                            self.write_inputs_at(i, t)?;
                        }
                        self.advance(i, t, h)?;
                        if self.ports.flags(i).has_outputs {
                            self.read_outputs(i)?;
                        }
                    } else if (j + 1).is_multiple_of(d) || last {
                        let ws = self.window_start[i];
                        let ended = self.advance_window(i, ws, end - ws)?;
                        self.next_window(i, end, ended)?;
                    }
                    for q in 0..self.solve_after[p].len() {
                        let k = self.solve_after[p][q];
                        // an instance that ended the simulation takes no more inputs
                        if let Some((e, _)) = self.ended {
                            if self.loops[k].instances.contains(&e) {
                                continue;
                            }
                        }
                        // a member with a step size of its own takes the loop's values at
                        // its own communication points only, its outputs held in between
                        let factors = &self.factors;
                        let held = |i: usize| {
                            let d = factors[i];
                            d > 1 && !((j + 1).is_multiple_of(d) || last)
                        };
                        self.loops[k].solve(
                            &mut self.instances,
                            &mut self.ports,
                            end,
                            false,
                            &self.limits,
                            &held,
                        )?;
                    }
                }
            }
            Algorithm::Jacobi => {
                let n = self.instances.len();
                for i in 0..n {
                    if self.factors[i] == 1 && self.ports.flags(i).has_inputs {
                        self.write_inputs_at(i, t)?;
                    }
                }
                for i in 0..n {
                    let d = self.factors[i];
                    if d == 1 {
                        self.advance(i, t, h)?;
                    } else if (j + 1).is_multiple_of(d) || last {
                        let ws = self.window_start[i];
                        if self.advance_window(i, ws, end - ws)? {
                            // it ended the simulation: no next window
                            self.window_start[i] = f64::NAN;
                        }
                    }
                }
                let stepped = |d: usize| d == 1 || (j + 1).is_multiple_of(d) || last;
                for i in 0..n {
                    if stepped(self.factors[i]) && self.ports.flags(i).has_outputs {
                        self.read_outputs(i)?;
                    }
                }
                // then the multi-rate ones' next windows, from every output at `end`
                for i in 0..n {
                    if self.factors[i] > 1 && stepped(self.factors[i]) {
                        let ended = self.window_start[i].is_nan();
                        self.next_window(i, end, ended)?;
                    }
                }
            }
        }
        Ok(())
    }

    /// A multi-rate instance `i` has stepped to `end`: its next window begins with the
    /// newest inputs (also at the stop time, so that the last row shows it as every other
    /// communication point of its own), and its outputs are read again.
    /// (An instance that `ended` the simulation only has its outputs read.)
    fn next_window(&mut self, i: usize, end: f64, ended: bool) -> Result<()> {
        self.window_start[i] = end;
        if !ended && self.ports.flags(i).has_inputs {
            self.write_inputs_at(i, end)?;
        }
        if self.ports.flags(i).has_outputs {
            self.read_outputs(i)?;
        }
        Ok(())
    }

    /// Set instance `i`'s inputs for a step from `t`, those through mapping transformations
    /// too.
    #[inline]
    fn write_inputs_at(&mut self, i: usize, t: f64) -> Result<()> {
        self.write_inputs(i)?;
        if self.ports.has_mapped() {
            self.ports.write_mapped(i, self.instances[i].as_mut(), t)?;
        }
        Ok(())
    }

    /// Step instance `i` over its window; true when it ended the simulation.
    fn advance_window(&mut self, i: usize, t: f64, h: f64) -> Result<bool> {
        match self.instances[i].do_step(t, h).map_err(|e| *e)? {
            StepResult::Terminated(at) => {
                self.ended.get_or_insert((i, at));
                Ok(true)
            }
            StepResult::Completed => Ok(false),
        }
    }
}
