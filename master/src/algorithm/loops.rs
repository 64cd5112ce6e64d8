//! Algebraic loops: a strongly connected set of direct-feedthrough connections is solved by
//! fixed-point iteration without stepping: set the loop's inputs, re-read its outputs
//! (no `fmi2DoStep`), until the inputs agree with what the outputs give them.
//!
//! The iteration is successive substitution accelerated by Aitken's dynamic relaxation
//! (Irons-Tuck; Küttler and Wall 2008), the factor kept in [`MIN_RELAXATION`, `MAX_RELAXATION`]:
//! positive, so that a loop whose fixed point repels the iteration (a loop gain above 1) is
//! reported rather than extrapolated to. The first evaluation is plain substitution: when
//! the outputs do not actually move with their inputs (an FMU that declares no
//! `dependencies` and so looks like a loop), the iteration ends after one re-read per
//! instance. Each evaluation is a Gauss-Seidel sweep: an instance's re-read outputs reach
//! the next instance's inputs in the same sweep.

use super::ports::PortTable;
use crate::error::{Error, Result};
use crate::fmi::model_description::VarType;
use crate::fmi::Instance;
use crate::system::System;
use crate::values::Value;

/// The relative tolerance of the loop residual unless told otherwise; the absolute part is
/// a hundredth of the relative one (1e-12).
pub const DEFAULT_LOOP_TOLERANCE: f64 = 1e-10;
/// The most evaluations (input sets and output re-reads) per loop and communication point.
pub const DEFAULT_LOOP_MAX_ITERATIONS: usize = 100;
/// Bounds of Aitken's relaxation factor.
pub const MIN_RELAXATION: f64 = 0.01;
pub const MAX_RELAXATION: f64 = 2.0;

/// How loops are solved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopLimits {
    /// Relative tolerance; the absolute one is `tolerance / 100`.
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl Default for LoopLimits {
    fn default() -> Self {
        LoopLimits {
            tolerance: DEFAULT_LOOP_TOLERANCE,
            max_iterations: DEFAULT_LOOP_MAX_ITERATIONS,
        }
    }
}

impl LoopLimits {
    pub fn check(&self) -> Result<()> {
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(Error::invalid(format!(
                "the loop tolerance must be a finite number > 0 (got {})",
                self.tolerance
            )));
        }
        if self.max_iterations == 0 {
            return Err(Error::invalid("the loop iterations must be at least 1"));
        }
        Ok(())
    }
}

/// A Real connection of a loop.
struct RealLink {
    from: usize,
    /// The destination and the input's index in its port table.
    to: usize,
    input: usize,
    /// Index of the source in the cached Real outputs (the bus).
    index: usize,
    factor: f64,
    offset: f64,
}

/// A non-Real connection of a loop: (instance, value reference) to (instance, value
/// reference).
struct DiscreteLink {
    from: (usize, u32),
    to: (usize, u32),
    ty: VarType,
    map: Option<std::sync::Arc<crate::system::LinkMap>>,
}

/// The current value of output `vr` of `inst`, of type `ty`.
pub(super) fn read_value(inst: &mut dyn Instance, vr: u32, ty: VarType) -> Result<Value> {
    Ok(match ty {
        VarType::Real => {
            let mut v = [0.0];
            inst.get_real(&[vr], &mut v)?;
            Value::Real(v[0])
        }
        VarType::Integer | VarType::Enumeration => {
            let mut v = [0];
            inst.get_integer(&[vr], &mut v)?;
            Value::Integer(v[0])
        }
        VarType::Boolean => {
            let mut v = [false];
            inst.get_boolean(&[vr], &mut v)?;
            Value::Boolean(v[0])
        }
        VarType::String => {
            let mut v = [String::new()];
            inst.get_string(&[vr], &mut v)?;
            let [v] = v;
            Value::String(v)
        }
    })
}

/// One algebraic loop, ready to iterate.
pub(super) struct Loop {
    /// `a.y -> b.u, b.y -> a.u`
    pub name: String,
    /// Every instance with an output or an input in the loop.
    pub instances: Vec<usize>,

    real: Vec<RealLink>,
    /// Per destination instance: the value references set and their positions in `x`;
    /// those whose outputs moved when re-read last time first (a sweep then hands their new
    /// outputs on to the rest, whose outputs may not move at all).
    dests: Vec<(usize, Vec<u32>, Vec<usize>)>,
    /// Whether a destination's re-read moved its outputs (by position in `dests`).
    moved: Vec<bool>,
    /// The Real connections out of each destination (by position in `dests`).
    outs: Vec<Vec<usize>>,
    /// Instances whose outputs are re-read after the inputs are set.
    sources: Vec<usize>,
    /// Non-Real connections (by substitution: converged when they no longer change).
    discrete: Vec<DiscreteLink>,
    last_discrete: Vec<Option<Value>>,
    x: Vec<f64>,
    r: Vec<f64>,
    r_prev: Vec<f64>,
    buf: Vec<f64>,
}

/// The names of a loop's connections.
pub fn loop_name(sys: &System, links: &[usize]) -> String {
    links
        .iter()
        .map(|&i| {
            let l = &sys.links[i];
            format!("{} -> {}", sys.qualified(l.from), sys.qualified(l.to))
        })
        .collect::<Vec<_>>()
        .join(", ")
}

impl Loop {
    pub(super) fn new(sys: &System, links: &[usize], ports: &PortTable) -> Loop {
        let mut real = Vec::new();
        let mut dests: Vec<(usize, Vec<u32>, Vec<usize>)> = Vec::new();
        let mut sources = Vec::new();
        let mut discrete = Vec::new();
        let mut instances = Vec::new();
        for &i in links {
            let l = &sys.links[i];
            for inst in [l.from.inst, l.to.inst] {
                if !instances.contains(&inst) {
                    instances.push(inst);
                }
            }
            if l.ty != VarType::Real {
                discrete.push(DiscreteLink {
                    from: (l.from.inst, sys.variable(l.from).value_reference),
                    to: (l.to.inst, sys.variable(l.to).value_reference),
                    ty: l.ty,
                    map: l.map.clone(),
                });
                continue;
            }
            let vr_from = sys.variable(l.from).value_reference;
            let index = ports
                .real_output_index(l.from.inst, vr_from)
                .expect("a connection's source is a cached output");
            let k = real.len();
            let vr_to = sys.variable(l.to).value_reference;
            real.push(RealLink {
                from: l.from.inst,
                to: l.to.inst,
                input: ports
                    .real_input_index(l.to.inst, vr_to)
                    .expect("a connection's destination is a port input"),
                index,
                factor: l.factor,
                offset: l.offset,
            });
            match dests.iter_mut().find(|d| d.0 == l.to.inst) {
                Some(d) => {
                    d.1.push(vr_to);
                    d.2.push(k);
                }
                None => dests.push((l.to.inst, vec![vr_to], vec![k])),
            }
            if !sources.contains(&l.from.inst) {
                sources.push(l.from.inst);
            }
        }
        for l in &discrete {
            if !sources.contains(&l.from.0) {
                sources.push(l.from.0);
            }
        }
        instances.sort_unstable();
        let n = real.len();
        let outs = dests
            .iter()
            .map(|d| (0..n).filter(|&k| real[k].from == d.0).collect())
            .collect();
        Loop {
            moved: vec![false; dests.len()],
            outs,
            name: loop_name(sys, links),
            instances,
            real,
            dests,
            sources,
            last_discrete: vec![None; discrete.len()],
            discrete,
            x: vec![0.0; n],
            r: vec![0.0; n],
            r_prev: vec![0.0; n],
            buf: Vec::new(),
        }
    }

    /// The instances whose outputs the loop reads.
    pub(super) fn sources(&self) -> &[usize] {
        &self.sources
    }

    /// What the outputs cached in `ports` give the loop's Real inputs.
    #[inline]
    fn substitute(&self, ports: &PortTable, k: usize) -> f64 {
        let l = &self.real[k];
        l.factor * ports.real_output(l.index) + l.offset
    }

    /// Iterate until the loop's inputs agree with its outputs; the outputs cached in
    /// `ports` are then the loop's solution. An error names the loop, `t` and the residual.
    ///
    /// Each iteration is a Gauss-Seidel sweep over the instances taking loop inputs: their
    /// inputs from the outputs as they are now (relaxed), set, and their outputs re-read, the
    /// next instance seeing them at once. The first sweep substitutes every input; later
    /// ones touch only the instances whose inputs are out of tolerance, and the loop is
    /// solved when a sweep finds none.
    ///
    /// The instances `held` names (multi-rate members between their own communication
    /// points) keep their inputs: the rest of the loop is solved with their outputs held.
    pub(super) fn solve(
        &mut self,
        instances: &mut [Box<dyn Instance>],
        ports: &mut PortTable,
        t: f64,
        initializing: bool,
        limits: &LoopLimits,
        held: &dyn Fn(usize) -> bool,
    ) -> Result<()> {
        let (rtol, atol) = (limits.tolerance, limits.tolerance * 1e-2);
        let mut omega = 1.0;
        let mut residual = f64::NAN;
        for it in 1..=limits.max_iterations {
            let first = it == 1;
            let mut converged = true;
            residual = 0.0;
            for d in 0..self.dests.len() {
                let (inst, ref vrs, ref at) = self.dests[d];
                if held(inst) {
                    continue;
                }
                let mut within = true;
                for &k in at {
                    let f = self.substitute(ports, k);
                    let r = f - self.x[k];
                    self.r[k] = if first { 0.0 } else { r };
                    let scale = rtol * self.x[k].abs().max(f.abs()) + atol;
                    // the first sweep sets what changed since the inputs were last set (at
                    // initialization, everything)
                    let l = &self.real[k];
                    let unchanged =
                        !initializing && f.to_bits() == ports.real_input(l.to, l.input).to_bits();
                    if first {
                        self.x[k] = f;
                        if !unchanged {
                            within = false;
                        }
                    } else if r.abs() > scale || r.is_nan() {
                        within = false;
                    }
                    residual = if r.is_nan() || residual.is_nan() {
                        f64::NAN
                    } else {
                        residual.max(r.abs())
                    };
                }
                if within {
                    continue;
                }
                converged = false;
                self.buf.clear();
                for &k in at {
                    // the first sweep substitutes; later ones relax
                    let v = if first {
                        self.substitute(ports, k)
                    } else {
                        self.x[k] + omega * self.r[k]
                    };
                    self.x[k] = v;
                    self.buf.push(v);
                    let l = &self.real[k];
                    ports.note_real_input(l.to, l.input, v);
                }
                instances[inst].set_real(vrs, &self.buf)?;
                if self.sources.contains(&inst) {
                    self.buf.clear();
                    for &k in &self.outs[d] {
                        self.buf.push(self.substitute(ports, k));
                    }
                    ports.read_outputs(inst, instances[inst].as_mut())?;
                    let outs = &self.outs[d];
                    self.moved[d] = (0..outs.len()).any(|q| {
                        self.substitute(ports, outs[q]).to_bits() != self.buf[q].to_bits()
                    });
                }
            }
            for (k, l) in self.discrete.iter().enumerate() {
                if held(l.to.0) {
                    continue;
                }
                let v = read_value(instances[l.from.0].as_mut(), l.from.1, l.ty)?;
                if self.last_discrete[k].as_ref() != Some(&v) {
                    converged = false;
                    let mapped = match &l.map {
                        Some(m) => m.value(v.clone(), t)?,
                        None => v.clone(),
                    };
                    mapped.apply(instances[l.to.0].as_mut(), l.to.1)?;
                    if self.sources.contains(&l.to.0) {
                        ports.read_outputs(l.to.0, instances[l.to.0].as_mut())?;
                    }
                    self.last_discrete[k] = Some(v);
                }
            }
            if converged {
                if !self.moved.windows(2).all(|w| w[0] >= w[1]) {
                    // the moving ones first, next time
                    let mut order: Vec<usize> = (0..self.dests.len()).collect();
                    order.sort_by_key(|&d| !self.moved[d]);
                    self.dests = order.iter().map(|&d| self.dests[d].clone()).collect();
                    self.outs = order.iter().map(|&d| self.outs[d].clone()).collect();
                    self.moved = order.iter().map(|&d| self.moved[d]).collect();
                }
                return Ok(());
            }
            if it > 2 {
                // Aitken: omega <- -omega (r_prev . (r - r_prev)) / |r - r_prev|^2
                let (mut num, mut den) = (0.0, 0.0);
                for k in 0..self.r.len() {
                    let dr = self.r[k] - self.r_prev[k];
                    num += self.r_prev[k] * dr;
                    den += dr * dr;
                }
                if den > 0.0 && den.is_finite() {
                    let w = -omega * num / den;
                    if w.is_finite() {
                        omega = w.clamp(MIN_RELAXATION, MAX_RELAXATION);
                    }
                }
            }
            self.r_prev.copy_from_slice(&self.r);
        }
        let mut b = ryu::Buffer::new();
        let at = crate::values::format_real(t, &mut b).to_string();
        let when = if initializing {
            " (initialization)"
        } else {
            ""
        };
        Err(Error::Fmu(format!(
            "the algebraic loop {} did not converge at t = {at}{when}: largest residual {residual:.3e} \
             after {} iterations (tolerance {:e} relative + {:e} absolute; see \
             --loop-tolerance, --loop-max-iterations)",
            self.name,
            limits.max_iterations,
            rtol,
            atol
        )))
    }
}
