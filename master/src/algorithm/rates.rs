//! Multi-rate components: an instance with a step size of its own (an integer multiple `d`
//! of the base step) steps once per `d` base steps, its inputs and outputs held in between.
//!
//! Its window `[t_k, t_k+d]` begins at a base step `k` that is a multiple of `d`: its inputs
//! are set then (from the newest outputs, like any instance's) and its outputs read again
//! (a direct feedthrough shows the new inputs at once). It steps over the whole window at
//! the window's last base step, so that between its steps it sits at `t_k`: the others
//! and the recorded rows see its values at `t_k` until the window ends (a zero-order hold,
//! libcosim's decimation). The last window ends at the stop time.
//!
//! This general step (also used when algebraic loops are iterated) is kept off the hot path:
//! a single-rate system without loops steps as before.

use super::{Algorithm, Run};
use crate::error::{Error, Result};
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
                        if self.ports[i].has_inputs {
                            self.write_inputs(i)?;
                        }
                        self.advance(i, t, h)?;
                        if self.ports[i].has_outputs {
                            self.read_outputs(i)?;
                        }
                    } else {
                        self.slow_begin(i, j, t)?;
                        if (j + 1) % d == 0 || last {
                            let ws = self.window_start[i];
                            self.advance(i, ws, end - ws)?;
                            if self.ports[i].has_outputs {
                                self.read_outputs(i)?;
                            }
                        }
                    }
                    for q in 0..self.solve_after[p].len() {
                        let k = self.solve_after[p][q];
                        self.loops[k].solve(
                            &mut self.instances,
                            &mut self.ports,
                            end,
                            false,
                            &self.limits,
                        )?;
                    }
                }
            }
            Algorithm::Jacobi => {
                let n = self.instances.len();
                for i in 0..n {
                    let d = self.factors[i];
                    if d == 1 {
                        if self.ports[i].has_inputs {
                            self.write_inputs(i)?;
                        }
                    } else if j % d == 0 {
                        self.window_start[i] = t;
                        if self.ports[i].has_inputs {
                            self.write_inputs(i)?;
                        }
                    }
                }
                for i in 0..n {
                    let d = self.factors[i];
                    if d == 1 {
                        self.advance(i, t, h)?;
                    } else if (j + 1) % d == 0 || last {
                        let ws = self.window_start[i];
                        self.advance(i, ws, end - ws)?;
                    }
                }
                for i in 0..n {
                    let d = self.factors[i];
                    let due = d == 1 || j % d == 0 || (j + 1) % d == 0 || last;
                    if due && self.ports[i].has_outputs {
                        self.read_outputs(i)?;
                    }
                }
            }
        }
        Ok(())
    }

    /// A multi-rate instance at base step `j` (Gauss-Seidel): at a window's beginning its
    /// inputs are set and its outputs read again.
    fn slow_begin(&mut self, i: usize, j: usize, t: f64) -> Result<()> {
        if j % self.factors[i] == 0 {
            self.window_start[i] = t;
            if self.ports[i].has_inputs {
                self.write_inputs(i)?;
                if self.ports[i].has_outputs {
                    self.read_outputs(i)?;
                }
            }
        }
        Ok(())
    }
}
