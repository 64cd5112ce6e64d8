//! The port table: per instance, the outputs read after each step (connection sources) and
//! the inputs set before it, one table per value kind, written once generic over the kind.

use crate::error::Result;
use crate::fmi::model_description::VarType;
use crate::fmi::{Instance, StepOutcome};
use crate::system::System;
use crate::values::{BooleanKind, IntegerKind, RealKind, StringKind, ValueKind};

/// A source of a connection: which cached output and how to transform it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Source {
    inst: usize,
    index: usize,
    factor: f64,
    offset: f64,
}

/// How a value crosses a connection: Reals through `factor * v + offset`, others copied.
pub(super) trait Transfer: ValueKind {
    fn transfer(v: &Self::V, s: &Source) -> Self::V;
    fn table(p: &InstancePorts) -> &Ports<Self>
    where
        Self: Sized;
    fn table_mut(p: &mut InstancePorts) -> &mut Ports<Self>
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
            fn table(p: &InstancePorts) -> &Ports<Self> {
                &p.$field
            }
            #[inline(always)]
            fn table_mut(p: &mut InstancePorts) -> &mut Ports<Self> {
                &mut p.$field
            }
        }
    };
}
transfer!(RealKind, real, |v, s| s.factor * *v + s.offset);
transfer!(IntegerKind, integer, |v, _s| *v);
transfer!(BooleanKind, boolean, |v, _s| *v);
transfer!(StringKind, string, |v, _s| v.clone());

/// One kind's ports of one instance.
pub(super) struct Ports<K: ValueKind> {
    out_vr: Vec<u32>,
    out: Vec<K::V>,
    in_vr: Vec<u32>,
    input: Vec<K::V>,
    in_src: Vec<Source>,
}

impl<K: ValueKind> Default for Ports<K> {
    fn default() -> Self {
        Ports {
            out_vr: Vec::new(),
            out: Vec::new(),
            in_vr: Vec::new(),
            input: Vec::new(),
            in_src: Vec::new(),
        }
    }
}

impl<K: ValueKind> Ports<K> {
    /// The index of output `vr` in the cache (added once).
    fn output(&mut self, vr: u32) -> usize {
        match self.out_vr.iter().position(|&v| v == vr) {
            Some(i) => i,
            None => {
                self.out_vr.push(vr);
                self.out.push(K::V::default());
                self.out_vr.len() - 1
            }
        }
    }

    fn add_input(&mut self, vr: u32, src: Source) {
        self.in_vr.push(vr);
        self.input.push(K::V::default());
        self.in_src.push(src);
    }

    #[inline]
    fn read(&mut self, inst: &mut dyn Instance) -> Result<()> {
        if !self.out_vr.is_empty() {
            K::get(inst, &self.out_vr, &mut self.out)?;
        }
        Ok(())
    }
}

/// Every kind's ports of one instance.
#[derive(Default)]
pub(super) struct InstancePorts {
    real: Ports<RealKind>,
    integer: Ports<IntegerKind>,
    boolean: Ports<BooleanKind>,
    string: Ports<StringKind>,
    /// Whether there is anything to set / read at all (skipped otherwise).
    pub has_inputs: bool,
    pub has_outputs: bool,
    /// Whether only Reals cross this instance's connections (one call per step:
    /// [`step_real`]).
    pub real_only: bool,
}

impl InstancePorts {
    fn add<K: Transfer>(
        ports: &mut [InstancePorts],
        from: usize,
        vr_from: u32,
        src: Source,
        to: usize,
        vr_to: u32,
    ) {
        let index = K::table_mut(&mut ports[from]).output(vr_from);
        K::table_mut(&mut ports[to]).add_input(vr_to, Source { index, ..src });
    }

    /// The index of Real output `vr` among the cached outputs, if it is a connection's
    /// source.
    pub fn real_output_index(&self, vr: u32) -> Option<usize> {
        self.real.out_vr.iter().position(|&v| v == vr)
    }

    /// Cached Real output `index` (see [`InstancePorts::real_output_index`]).
    #[inline]
    pub fn real_output(&self, index: usize) -> f64 {
        self.real.out[index]
    }

    /// The index of Real input `vr` among the inputs set from connections.
    pub fn real_input_index(&self, vr: u32) -> Option<usize> {
        self.real.in_vr.iter().position(|&v| v == vr)
    }

    /// The value Real input `index` was last set to through the port table.
    #[inline]
    pub fn real_input(&self, index: usize) -> f64 {
        self.real.input[index]
    }

    /// Note that Real input `index` was set to `v` (by the loop solver).
    #[inline]
    pub fn note_real_input(&mut self, index: usize, v: f64) {
        self.real.input[index] = v;
    }

    /// Read instance `inst`'s cached outputs.
    #[inline]
    pub fn read_outputs(&mut self, inst: &mut dyn Instance) -> Result<()> {
        self.real.read(inst)?;
        self.integer.read(inst)?;
        self.boolean.read(inst)?;
        self.string.read(inst)
    }
}

/// The port tables of a system's instances.
pub(super) fn build(sys: &System) -> Vec<InstancePorts> {
    let mut ports: Vec<InstancePorts> = (0..sys.instances.len())
        .map(|_| InstancePorts::default())
        .collect();
    for l in &sys.links {
        let vr_from = sys.variable(l.from).value_reference;
        let vr_to = sys.variable(l.to).value_reference;
        let src = Source {
            inst: l.from.inst,
            index: 0,
            factor: l.factor,
            offset: l.offset,
        };
        let (from, to) = (l.from.inst, l.to.inst);
        match l.ty {
            VarType::Real => {
                InstancePorts::add::<RealKind>(&mut ports, from, vr_from, src, to, vr_to)
            }
            VarType::Integer | VarType::Enumeration => {
                InstancePorts::add::<IntegerKind>(&mut ports, from, vr_from, src, to, vr_to)
            }
            VarType::Boolean => {
                InstancePorts::add::<BooleanKind>(&mut ports, from, vr_from, src, to, vr_to)
            }
            VarType::String => {
                InstancePorts::add::<StringKind>(&mut ports, from, vr_from, src, to, vr_to)
            }
        }
    }
    for p in &mut ports {
        p.has_inputs = !(p.real.in_vr.is_empty()
            && p.integer.in_vr.is_empty()
            && p.boolean.in_vr.is_empty()
            && p.string.in_vr.is_empty());
        p.real_only = p.integer.in_vr.is_empty()
            && p.integer.out_vr.is_empty()
            && p.boolean.in_vr.is_empty()
            && p.boolean.out_vr.is_empty()
            && p.string.in_vr.is_empty()
            && p.string.out_vr.is_empty();
        p.has_outputs = !(p.real.out_vr.is_empty()
            && p.integer.out_vr.is_empty()
            && p.boolean.out_vr.is_empty()
            && p.string.out_vr.is_empty());
    }
    ports
}

/// Instance `i`'s Gauss-Seidel step when only Reals cross its connections: inputs gathered
/// from the cached outputs of their sources, then one call that sets them, steps and reads
/// the outputs.
#[inline(always)]
pub(super) fn step_real(
    ports: &mut [InstancePorts],
    i: usize,
    inst: &mut dyn Instance,
    t: f64,
    h: f64,
) -> StepOutcome {
    gather::<RealKind>(ports, i);
    let p = &mut ports[i].real;
    inst.step_real(&p.in_vr, &p.input, t, h, &p.out_vr, &mut p.out)
}

/// Gather instance `i`'s inputs of one kind from the cached outputs of their sources (a
/// self-connection reads this instance's own cached outputs); false when it has none.
#[inline(always)]
fn gather<K: Transfer>(ports: &mut [InstancePorts], i: usize) -> bool {
    let (before, rest) = ports.split_at_mut(i);
    let (p, after) = rest.split_first_mut().expect("instance index");
    let own = K::table_mut(p);
    if own.in_vr.is_empty() {
        return false;
    }
    for k in 0..own.in_src.len() {
        let s = own.in_src[k];
        let v = if s.inst == i {
            K::transfer(&own.out[s.index], &s)
        } else if s.inst < i {
            K::transfer(&K::table(&before[s.inst]).out[s.index], &s)
        } else {
            K::transfer(&K::table(&after[s.inst - i - 1]).out[s.index], &s)
        };
        own.input[k] = v;
    }
    true
}

/// Gather instance `i`'s inputs of one kind and set them.
#[inline]
fn write_kind<K: Transfer>(
    ports: &mut [InstancePorts],
    i: usize,
    inst: &mut dyn Instance,
) -> Result<()> {
    if gather::<K>(ports, i) {
        let own = K::table(&ports[i]);
        K::set(inst, &own.in_vr, &own.input)?;
    }
    Ok(())
}

/// Set instance `i`'s inputs from the cached outputs of their sources.
#[inline]
pub(super) fn write_inputs(
    ports: &mut [InstancePorts],
    i: usize,
    inst: &mut dyn Instance,
) -> Result<()> {
    write_kind::<RealKind>(ports, i, inst)?;
    write_kind::<IntegerKind>(ports, i, inst)?;
    write_kind::<BooleanKind>(ports, i, inst)?;
    write_kind::<StringKind>(ports, i, inst)
}
