//! The port table: per instance, the outputs read after each step (connection sources) and
//! the inputs set before it, one table per value kind, written once generic over the kind.
//!
//! The cached outputs of every instance of one kind are one array (the kind's bus), each
//! instance's a contiguous range of it; a connection's source is an index into it. So
//! gathering an input is one load, whichever instance it comes from, and a step's outputs
//! are read straight into the bus.

use crate::error::Result;
use crate::fmi::direct::{Direct, DirectStep};
use crate::fmi::model_description::VarType;
use crate::fmi::{Exchange, Instance, StepOutcome, StepResult};
use crate::system::System;
use crate::values::{BooleanKind, IntegerKind, RealKind, StringKind, ValueKind};

/// A source of a connection: which cached output (index into the kind's bus) and how to
/// transform it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Source {
    index: usize,
    factor: f64,
    offset: f64,
}

/// How a value crosses a connection: Reals through `factor * v + offset`, others copied.
pub(super) trait Transfer: ValueKind {
    fn transfer(v: &Self::V, s: &Source) -> Self::V;
    fn table_mut(p: &mut PortTable) -> &mut KindTable<Self>
    where
        Self: Sized;
}

macro_rules! transfer {
    ($kind:ty, $field:ident, |$v:ident, $s:ident| $e:expr) => {
        impl Transfer for $kind {
            #[inline(always)]
            fn transfer($v: &Self::V, $s: &Source) -> Self::V {
                $e
            }
            #[inline(always)]
            fn table_mut(p: &mut PortTable) -> &mut KindTable<Self> {
                &mut p.$field
            }
        }
    };
}
transfer!(RealKind, real, |v, s| s.factor * *v + s.offset);
transfer!(IntegerKind, integer, |v, _s| *v);
transfer!(BooleanKind, boolean, |v, _s| *v);
transfer!(StringKind, string, |v, _s| v.clone());

/// One kind's ports of one instance: what it exchanges (the inputs' values as last set),
/// where its outputs are in the bus and where its inputs come from (as `x.in_vr`).
pub(super) struct Ports<V> {
    x: Exchange<V>,
    out_start: usize,
    in_src: Vec<Source>,
}

impl<V> Ports<V> {
    fn new() -> Self {
        Ports {
            x: Exchange {
                in_vr: Vec::new(),
                inputs: Vec::new(),
                out_vr: Vec::new(),
            },
            out_start: 0,
            in_src: Vec::new(),
        }
    }

    /// The bus range of this instance's outputs.
    #[inline(always)]
    fn out_range(&self) -> std::ops::Range<usize> {
        self.out_start..self.out_start + self.x.out_vr.len()
    }
}

/// One kind's ports of every instance (by position in the step order), and its bus (the
/// outputs in that order too).
pub(super) struct KindTable<K: ValueKind> {
    ports: Vec<Ports<K::V>>,
    bus: Vec<K::V>,
}

impl<K: ValueKind> KindTable<K> {
    fn new(n: usize) -> Self {
        KindTable {
            ports: (0..n).map(|_| Ports::new()).collect(),
            bus: Vec::new(),
        }
    }

    /// The index of output `vr` among those at position `at` (added once).
    fn output(&mut self, at: usize, vr: u32) -> usize {
        let p = &mut self.ports[at];
        match p.x.out_vr.iter().position(|&v| v == vr) {
            Some(i) => i,
            None => {
                p.x.out_vr.push(vr);
                p.x.out_vr.len() - 1
            }
        }
    }

    /// Lay the outputs out in the bus; the sources' indices, local to their instance until
    /// now (`from` gives the position of each), become bus indices.
    fn lay_out(&mut self, from: &[Vec<usize>]) {
        let mut start = 0;
        for p in &mut self.ports {
            p.out_start = start;
            start += p.x.out_vr.len();
        }
        self.bus = vec![K::V::default(); start];
        for (i, from) in from.iter().enumerate() {
            for (k, &f) in from.iter().enumerate() {
                let start = self.ports[f].out_start;
                self.ports[i].in_src[k].index += start;
            }
            self.ports[i].x.inputs = vec![K::V::default(); from.len()];
        }
    }

    #[inline]
    fn read(&mut self, i: usize, inst: &mut dyn Instance) -> Result<()> {
        let p = &self.ports[i];
        if !p.x.out_vr.is_empty() {
            K::get(inst, &p.x.out_vr, &mut self.bus[p.out_range()])?;
        }
        Ok(())
    }

    /// Gather the inputs at position `i` from the bus; false when it has none.
    #[inline(always)]
    fn gather(&mut self, i: usize) -> bool
    where
        K: Transfer,
    {
        gather::<K>(&mut self.ports[i], &self.bus)
    }

    /// Gather the inputs at position `i` and set them.
    #[inline]
    fn write(&mut self, i: usize, inst: &mut dyn Instance) -> Result<()>
    where
        K: Transfer,
    {
        if self.gather(i) {
            let p = &self.ports[i];
            K::set(inst, &p.x.in_vr, &p.x.inputs)?;
        }
        Ok(())
    }
}

/// Gather one instance's inputs of one kind from the bus; false when it has none.
#[inline(always)]
fn gather<K: Transfer>(p: &mut Ports<K::V>, bus: &[K::V]) -> bool {
    if p.in_src.is_empty() {
        return false;
    }
    for (x, s) in p.x.inputs.iter_mut().zip(&p.in_src) {
        *x = K::transfer(&bus[s.index], s);
    }
    true
}

/// What an instance has to exchange at all (the rest is skipped).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Flags {
    pub has_inputs: bool,
    pub has_outputs: bool,
    /// Only Reals cross this instance's connections (one call per step: [`PortTable::step_real`]).
    pub real_only: bool,
}

/// Every kind's ports of a system's instances, kept in the Gauss-Seidel step order (what a
/// step walks through); the methods take instance indices.
pub(super) struct PortTable {
    real: KindTable<RealKind>,
    integer: KindTable<IntegerKind>,
    boolean: KindTable<BooleanKind>,
    string: KindTable<StringKind>,
    /// By position: the instance and what it exchanges.
    steps: Vec<(usize, Flags)>,
    /// By instance: its position.
    at: Vec<usize>,
    /// Every instance exchanges Reals only ([`PortTable::step_real_all`]).
    pub all_real: bool,
    /// The connections through a mapping transformation (see [`Mapped`]).
    mapped: Vec<Mapped>,
}

/// A connection through a mapping transformation (Integer, Enumeration or Boolean): not an
/// input of the kind's table, but set by [`PortTable::write_mapped`] after the instance's
/// other inputs, which only the general step calls (a system with one runs that step, so
/// the other steps pay nothing for mappings).
struct Mapped {
    /// the destination's position, and its input's value reference
    at: usize,
    vr: u32,
    /// the source in the Integer or Boolean bus
    index: usize,
    map: std::sync::Arc<crate::system::LinkMap>,
}

impl PortTable {
    /// What instance `i` exchanges.
    #[inline(always)]
    pub fn flags(&self, i: usize) -> Flags {
        self.steps[self.at[i]].1
    }

    /// The bus index of instance `inst`'s Real output `vr`, if it is a connection's source.
    pub fn real_output_index(&self, inst: usize, vr: u32) -> Option<usize> {
        let p = &self.real.ports[self.at[inst]];
        p.x.out_vr
            .iter()
            .position(|&v| v == vr)
            .map(|k| p.out_start + k)
    }

    /// Cached Real output at bus `index` (see [`PortTable::real_output_index`]).
    #[inline]
    pub fn real_output(&self, index: usize) -> f64 {
        self.real.bus[index]
    }

    /// The index of instance `inst`'s Real input `vr` among its inputs set from connections.
    pub fn real_input_index(&self, inst: usize, vr: u32) -> Option<usize> {
        self.real.ports[self.at[inst]]
            .x
            .in_vr
            .iter()
            .position(|&v| v == vr)
    }

    /// The value Real input `index` of instance `inst` was last set to through the table.
    #[inline]
    pub fn real_input(&self, inst: usize, index: usize) -> f64 {
        self.real.ports[self.at[inst]].x.inputs[index]
    }

    /// Note that Real input `index` of instance `inst` was set to `v` (by the loop solver).
    #[inline]
    pub fn note_real_input(&mut self, inst: usize, index: usize, v: f64) {
        let at = self.at[inst];
        self.real.ports[at].x.inputs[index] = v;
    }

    /// Whether any connection goes through a mapping transformation.
    pub fn has_mapped(&self) -> bool {
        !self.mapped.is_empty()
    }

    /// Set instance `i`'s inputs that arrive through mapping transformations, from the
    /// cached outputs of their sources, at time `t` (for the message of a value the table
    /// does not list).
    pub fn write_mapped(&mut self, i: usize, inst: &mut dyn Instance, t: f64) -> Result<()> {
        let at = self.at[i];
        for m in self.mapped.iter().filter(|m| m.at == at) {
            match &m.map.map {
                crate::system::ValueMap::Integer(_) => {
                    let v = m.map.integer(self.integer.bus[m.index], t)?;
                    inst.set_integer(&[m.vr], &[v])?;
                }
                crate::system::ValueMap::Boolean(_) => {
                    let v = m.map.boolean(self.boolean.bus[m.index], t)?;
                    inst.set_boolean(&[m.vr], &[v])?;
                }
            }
        }
        Ok(())
    }

    /// Read instance `i`'s cached outputs.
    #[inline]
    pub fn read_outputs(&mut self, i: usize, inst: &mut dyn Instance) -> Result<()> {
        let at = self.at[i];
        self.real.read(at, inst)?;
        self.integer.read(at, inst)?;
        self.boolean.read(at, inst)?;
        self.string.read(at, inst)
    }

    /// Set instance `i`'s inputs from the cached outputs of their sources.
    #[inline]
    pub fn write_inputs(&mut self, i: usize, inst: &mut dyn Instance) -> Result<()> {
        let at = self.at[i];
        self.real.write(at, inst)?;
        self.integer.write(at, inst)?;
        self.boolean.write(at, inst)?;
        self.string.write(at, inst)
    }

    /// Instance `i`'s Gauss-Seidel step when only Reals cross its connections: inputs
    /// gathered from the bus, then one call that sets them, steps and reads the outputs
    /// into the bus.
    #[inline]
    pub fn step_real(&mut self, i: usize, inst: &mut dyn Instance, t: f64, h: f64) -> StepOutcome {
        let r = &mut self.real;
        let p = &mut r.ports[self.at[i]];
        step_one(p, &mut r.bus, inst, t, h)
    }

    /// A whole Gauss-Seidel step of a system whose connections all carry Reals
    /// ([`PortTable::all_real`]): every instance in order, as [`PortTable::step_real`]. The
    /// first instance that ends the simulation is noted in `ended`. This is the master's
    /// hot path: one walk over the positions, nothing looked up.
    #[inline(always)]
    pub fn step_real_all(
        &mut self,
        instances: &mut [Box<dyn Instance>],
        t: f64,
        h: f64,
        ended: &mut Option<(usize, f64)>,
    ) -> std::result::Result<(), Box<crate::error::Error>> {
        let bus = &mut self.real.bus;
        for (p, &(i, _)) in self.real.ports.iter_mut().zip(&self.steps) {
            let r = step_one(p, bus, instances[i].as_mut(), t, h)?;
            if let StepResult::Terminated(at) = r {
                ended.get_or_insert((i, at));
            }
        }
        Ok(())
    }
}

impl PortTable {
    /// Every instance as one the run loop steps directly ([`Instance::direct`]), in step
    /// order (by position); None when one is not (the run then steps through the trait
    /// objects).
    pub fn direct<'a>(&self, instances: &'a mut [Box<dyn Instance>]) -> Option<Vec<Direct<'a>>> {
        let mut by_instance = instances
            .iter_mut()
            .zip(&self.at)
            .map(|(inst, &k)| inst.direct(&self.real.ports[k].x).map(Some))
            .collect::<Option<Vec<_>>>()?;
        self.steps
            .iter()
            .map(|&(i, _)| by_instance[i].take())
            .collect()
    }

    /// By instance: its position in the step order.
    pub fn positions(&self) -> &[usize] {
        &self.at
    }

    /// [`PortTable::step_real_all`] of direct instances (`fast`, by position,
    /// [`PortTable::direct`]): the same calls in the same order, each instance's step inlined
    /// here (no call through the trait object, no result through memory). Returns the first
    /// instance that ended the simulation, and when.
    #[inline(always)]
    pub fn step_real_all_direct<D: DirectStep>(
        &mut self,
        fast: &mut [D],
        t: f64,
        h: f64,
    ) -> std::result::Result<Option<(usize, f64)>, Box<crate::error::Error>> {
        let bus = &mut self.real.bus;
        let mut ended = None;
        for ((p, &(i, _)), f) in self.real.ports.iter_mut().zip(&self.steps).zip(fast) {
            gather::<RealKind>(p, bus);
            let out = &mut bus[p.out_range()];
            let r = f.step_exchange(&p.x, t, h, out)?;
            if let StepResult::Terminated(at) = r {
                ended.get_or_insert((i, at));
            }
        }
        Ok(ended)
    }
}

/// One instance's Real step: gather, then set, step and read into the bus in one call.
#[inline(always)]
fn step_one(
    p: &mut Ports<f64>,
    bus: &mut [f64],
    inst: &mut dyn Instance,
    t: f64,
    h: f64,
) -> StepOutcome {
    gather::<RealKind>(p, bus);
    let out = &mut bus[p.out_range()];
    inst.step_exchange(&p.x, t, h, out)
}

/// The port table of a system's instances, stepped in `order` (every instance once).
pub(super) fn build(sys: &System, order: &[usize]) -> PortTable {
    let n = sys.instances.len();
    let mut at = vec![usize::MAX; n];
    for (k, &i) in order.iter().enumerate() {
        at[i] = k;
    }
    assert!(
        order.len() == n && at.iter().all(|&k| k < n),
        "the step order has every instance once"
    );
    let mut t = PortTable {
        real: KindTable::new(n),
        integer: KindTable::new(n),
        boolean: KindTable::new(n),
        string: KindTable::new(n),
        steps: order.iter().map(|&i| (i, Flags::default())).collect(),
        at,
        all_real: false,
        mapped: Vec::new(),
    };
    // mapped connections: (destination position, vr, source position, kind, local index)
    let mut mapped = Vec::new();
    // per kind and destination position: the position of each input's source
    let mut from: [Vec<Vec<usize>>; 4] = std::array::from_fn(|_| vec![Vec::new(); n]);
    fn add<K: Transfer>(
        t: &mut PortTable,
        from: &mut [Vec<usize>],
        l: &crate::system::Link,
        vr_from: u32,
        vr_to: u32,
    ) {
        let (src, dst) = (t.at[l.from.inst], t.at[l.to.inst]);
        let table = K::table_mut(t);
        let index = table.output(src, vr_from);
        let p = &mut table.ports[dst];
        p.x.in_vr.push(vr_to);
        p.in_src.push(Source {
            index,
            factor: l.factor,
            offset: l.offset,
        });
        from[dst].push(src);
    }
    for l in &sys.links {
        let vr_from = sys.variable(l.from).value_reference;
        let vr_to = sys.variable(l.to).value_reference;
        if let Some(map) = &l.map {
            let (src, dst) = (t.at[l.from.inst], t.at[l.to.inst]);
            let local = match l.ty {
                VarType::Boolean => t.boolean.output(src, vr_from),
                _ => t.integer.output(src, vr_from),
            };
            mapped.push((
                dst,
                vr_to,
                src,
                l.ty == VarType::Boolean,
                local,
                map.clone(),
            ));
            continue;
        }
        match l.ty {
            VarType::Real => add::<RealKind>(&mut t, &mut from[0], l, vr_from, vr_to),
            VarType::Integer | VarType::Enumeration => {
                add::<IntegerKind>(&mut t, &mut from[1], l, vr_from, vr_to)
            }
            VarType::Boolean => add::<BooleanKind>(&mut t, &mut from[2], l, vr_from, vr_to),
            VarType::String => add::<StringKind>(&mut t, &mut from[3], l, vr_from, vr_to),
        }
    }
    t.real.lay_out(&from[0]);
    t.integer.lay_out(&from[1]);
    t.boolean.lay_out(&from[2]);
    t.string.lay_out(&from[3]);
    for (at, vr, src, boolean, local, map) in mapped {
        let start = if boolean {
            t.boolean.ports[src].out_start
        } else {
            t.integer.ports[src].out_start
        };
        t.mapped.push(Mapped {
            at,
            vr,
            index: start + local,
            map,
        });
    }
    fn ins<V>(p: &Ports<V>) -> bool {
        !p.x.in_vr.is_empty()
    }
    fn outs<V>(p: &Ports<V>) -> bool {
        !p.x.out_vr.is_empty()
    }
    for k in 0..n {
        let (r, i, b, s) = (
            &t.real.ports[k],
            &t.integer.ports[k],
            &t.boolean.ports[k],
            &t.string.ports[k],
        );
        let mapped_in = t.mapped.iter().any(|m| m.at == k);
        t.steps[k].1 = Flags {
            has_inputs: ins(r) || ins(i) || ins(b) || ins(s) || mapped_in,
            has_outputs: outs(r) || outs(i) || outs(b) || outs(s),
            real_only: !(ins(i) || outs(i) || ins(b) || outs(b) || ins(s) || outs(s) || mapped_in),
        };
    }
    t.all_real = t.steps.iter().all(|s| s.1.real_only);
    t
}
