//! Parameter bindings at every level of the hierarchy: each parameter of a set (its name
//! after the binding's `prefix`, through the binding's parameter mapping) names a variable of
//! the bound component, or from a system a connector of it, `component.variable` or
//! `subsystem.name` again. A value given to a system connector reaches every variable the
//! connector is connected to (transformations and units applied on the way). Inner levels
//! apply first, so the outer ones win (SSP 1.0: higher in the hierarchy takes precedence).

use super::flatten::{Flat, Owner, Port};
use super::mapping::{lookup, map_parameter};
use super::resolve::ConnectorUnits;
use super::units::{base_of, unit_conversion};
use super::{Endpoint, System};
use crate::error::{Error, Result};
use crate::fmi::model_description::VarType;
use crate::ssp::{self, ParameterValue, Transformation};
use crate::values::{parse_value, with_article, Value};

/// One value for one target, in the order they apply.
pub(super) struct Assignment<'a> {
    pub target: Port,
    pub value: ParameterValue,
    /// a mapping entry's LinearTransformation (factor, offset), applied in the target's unit
    pub linear: Option<(f64, f64)>,
    /// the mapping entry's suppressUnitConversion
    pub suppress_units: bool,
    /// given by a mapping entry (whose target must exist)
    pub from_mapping: bool,
    /// the parameter set's `ssv:Units`
    pub set_units: &'a [ssp::SspUnit],
    /// the SSD's `ssd:Units`
    pub ssd_units: &'a [ssp::SspUnit],
    /// `file:line: parameter "name"` for messages
    pub ctx: String,
}

impl System {
    /// Every value the bindings give, mappings applied, in the order they apply. Parameters
    /// that name nothing are ignored with a warning (SSP 1.0); a mapping entry whose target
    /// names nothing is an error (an explicit statement, not a set written for many uses).
    pub(super) fn assignments<'a>(&self, flat: &'a Flat) -> Result<Vec<Assignment<'a>>> {
        let mut out = Vec::new();
        for fb in &flat.bindings {
            let b = fb.binding;
            let Some(set) = &b.values else { continue };
            let file = b.source.as_deref().unwrap_or(&fb.file);
            let prefix = b.prefix.as_deref().unwrap_or("");
            let ssd_units = match fb.owner {
                Owner::Component(i) => flat.components[i].units,
                Owner::System(s) => flat.systems[s].units,
            };
            let resolve = |name: &str| match fb.owner {
                Owner::Component(i) => Some(Port::Var(i, name.to_string())),
                Owner::System(s) => flat.target(s, name),
            };
            let owner_label = match fb.owner {
                Owner::Component(i) => format!("component \"{}\"", flat.components[i].path),
                Owner::System(s) => flat.systems[s].label(),
            };
            let entries = b.mapping.as_ref().and_then(|m| m.entries.as_deref());
            // as the .ssv is named: the source as written (the SSD when inline)
            let map_file = b
                .mapping
                .as_ref()
                .and_then(|m| m.source.clone())
                .unwrap_or_else(|| fb.file.clone());
            if let Some(entries) = entries {
                for e in entries {
                    let known = set.parameters.iter().any(|p| {
                        p.name == e.source || p.name.strip_prefix(prefix) == Some(&e.source)
                    });
                    if !known {
                        log::warn!(
                            "{map_file}:{}: mapping entry source \"{}\" is not a parameter of {file}; the entry maps nothing",
                            e.line, e.source
                        );
                    }
                }
            }
            for p in &set.parameters {
                let name = p.name.strip_prefix(prefix).unwrap_or(&p.name);
                let ctx = format!("{file}:{}: parameter \"{}\"", p.line, p.name);
                let mapped: Vec<&ssp::MappingEntry> = entries
                    .into_iter()
                    .flatten()
                    .filter(|e| e.source == name || e.source == p.name)
                    .collect();
                if mapped.is_empty() {
                    // not in the mapping: applied under its own name
                    match resolve(name) {
                        Some(target) => out.push(Assignment {
                            target,
                            value: p.value.clone(),
                            linear: None,
                            suppress_units: false,
                            from_mapping: false,
                            set_units: &set.units,
                            ssd_units,
                            ctx,
                        }),
                        None => log::warn!(
                            "{ctx}: {owner_label} has no connector, component or system for \"{name}\"; ignored"
                        ),
                    }
                    continue;
                }
                for e in mapped {
                    let ectx = format!(
                        "{map_file}:{}: mapping entry \"{}\" -> \"{}\"",
                        e.line, e.source, e.target
                    );
                    let Some(target) = resolve(&e.target) else {
                        return Err(Error::invalid(format!(
                            "{ectx}: the target \"{}\" names no parameter of {owner_label}",
                            e.target
                        )));
                    };
                    let (value, linear) = map_value(&p.value, e.transformation.as_ref(), &ectx)?;
                    out.push(Assignment {
                        target,
                        value,
                        linear,
                        suppress_units: e.suppress_unit_conversion,
                        from_mapping: true,
                        set_units: &set.units,
                        ssd_units,
                        ctx: ectx,
                    });
                }
            }
        }
        Ok(out)
    }

    /// The start values the assignments give, each to its variable, or through a system
    /// connector to every variable connected to it.
    pub(super) fn apply_assignments(
        &mut self,
        flat: &Flat,
        units: &ConnectorUnits,
        assignments: &[Assignment],
    ) -> Result<()> {
        for a in assignments {
            let (value, unit) = self.value_at_port(flat, units, a)?;
            match &a.target {
                Port::Var(i, v) => {
                    let e = match self.var_endpoint(*i, v, &a.ctx) {
                        Ok(e) => e,
                        Err(err) if !a.from_mapping => {
                            // SSP 1.0: parameters that match no variable are ignored; say so
                            log::warn!("{err}; ignored");
                            continue;
                        }
                        Err(err) => return Err(err),
                    };
                    let v = self.start_value(e, &value, unit.as_deref(), a, &a.ctx)?;
                    self.start_values.push((e, v));
                }
                Port::Sys(..) => {
                    let reached = self.propagate(flat, units, &a.target, value, unit, a, 0)?;
                    if reached == 0 {
                        log::warn!(
                            "{}: the connector {} is connected to no variable; the value is not used",
                            a.ctx,
                            flat.port_name(&a.target)
                        );
                    }
                }
            }
        }
        Ok(())
    }

    /// The assignment's value at its target port: unit converted into the port's unit when
    /// both are known, then the mapping's LinearTransformation (SSP 1.0: in the target unit).
    /// Returns the value and the unit it is in (None: take it as the target's).
    fn value_at_port(
        &self,
        flat: &Flat,
        units: &ConnectorUnits,
        a: &Assignment,
    ) -> Result<(ParameterValue, Option<String>)> {
        let ParameterValue::Real { value, unit } = &a.value else {
            if a.linear.is_some() {
                return Err(Error::invalid(format!(
                    "{}: a LinearTransformation needs a Real parameter, the set gives {}",
                    a.ctx, a.value
                )));
            }
            return Ok((a.value.clone(), None));
        };
        let target = self.port_unit(flat, units, &a.target);
        let (mut v, mut u) = (*value, unit.clone());
        if a.suppress_units {
            u = None;
        } else if let (Some(pu), Some(tu)) = (u.as_deref(), target.as_deref()) {
            let inst = match &a.target {
                Port::Var(i, _) => Some(*i),
                Port::Sys(..) => None,
            };
            let from = (
                pu,
                self.unit_base(a.set_units, inst, pu)
                    .or_else(|| self.unit_base(a.ssd_units, inst, pu)),
            );
            let to = (tu, self.unit_base(a.ssd_units, inst, tu));
            let (uf, uo) = unit_conversion(from, to, &a.ctx)?;
            v = uf * v + uo;
            u = Some(tu.to_string());
        }
        if let Some((f, o)) = a.linear {
            v = f * v + o;
        }
        Ok((
            ParameterValue::Real {
                value: v,
                unit: u.clone(),
            },
            u,
        ))
    }

    /// Send a value from a system connector along its connections; returns how many
    /// variables it reached.
    #[allow(clippy::too_many_arguments)]
    fn propagate(
        &mut self,
        flat: &Flat,
        units: &ConnectorUnits,
        from: &Port,
        value: ParameterValue,
        unit: Option<String>,
        a: &Assignment,
        depth: usize,
    ) -> Result<usize> {
        // system connectors form no cycle (checked with the connections); this only bounds
        if depth > flat.connections.len() {
            return Ok(0);
        }
        let mut reached = 0;
        for (k, fc) in flat.connections.iter().enumerate() {
            if fc.from != *from {
                continue;
            }
            let ctx = format!(
                "{} (through {})",
                a.ctx,
                flat.connection_context(fc.sys, fc.conn)
            );
            let mut cur = unit.clone();
            let next = match &value {
                ParameterValue::Real { value: x, .. } => {
                    let (f, o) = self.hop(flat, units, k, true, &mut cur, &ctx)?;
                    ParameterValue::Real {
                        value: f * x + o,
                        unit: cur.clone(),
                    }
                }
                other => {
                    self.hop(flat, units, k, false, &mut cur, &ctx)?;
                    match &fc.conn.transformation {
                        Some(t) if !matches!(t, Transformation::Linear { .. }) => {
                            map_parameter(other, t, &ctx)?
                        }
                        _ => other.clone(),
                    }
                }
            };
            match &fc.to {
                Port::Var(i, v) => {
                    let e = self.var_endpoint(*i, v, &ctx)?;
                    // a consumer driven by a variable gets this as its start value only
                    let val = self.start_value(e, &next, cur.as_deref(), a, &ctx)?;
                    self.start_values.push((e, val));
                    reached += 1;
                }
                Port::Sys(..) => {
                    reached += self.propagate(flat, units, &fc.to, next, cur, a, depth + 1)?;
                }
            }
        }
        Ok(reached)
    }

    /// The start value a parameter value gives the variable `e` (unit conversion from `unit`,
    /// type checks).
    fn start_value(
        &self,
        e: Endpoint,
        value: &ParameterValue,
        unit: Option<&str>,
        a: &Assignment,
        ctx: &str,
    ) -> Result<Value> {
        self.check_settable(e, ctx)?;
        let var = self.variable(e);
        let mismatch = |want: &str| {
            Error::invalid(format!(
                "{ctx}: {} is {} variable, the binding gives {want}",
                self.qualified(e),
                with_article(var.ty)
            ))
        };
        Ok(match (value, var.ty) {
            (ParameterValue::Real { value, .. }, VarType::Real) => {
                let (f, o) = match (unit, &var.unit) {
                    (Some(pu), Some(vu)) => {
                        let md = self.md(e.inst);
                        let from = (
                            pu,
                            base_of(md, a.set_units, pu).or_else(|| base_of(md, a.ssd_units, pu)),
                        );
                        let to = (vu.as_str(), base_of(md, a.ssd_units, vu));
                        unit_conversion(from, to, ctx)?
                    }
                    _ => (1.0, 0.0),
                };
                Value::Real(f * value + o)
            }
            (ParameterValue::Integer(v), VarType::Integer | VarType::Enumeration) => {
                Value::Integer(i32::try_from(*v).map_err(|_| mismatch("an out-of-range integer"))?)
            }
            (ParameterValue::Integer(v), VarType::Real) => Value::Real(*v as f64),
            (ParameterValue::Boolean(b), VarType::Boolean) => Value::Boolean(*b),
            (ParameterValue::String(s), VarType::String) => Value::String(s.clone()),
            (ParameterValue::Enumeration(s), VarType::Enumeration) => {
                parse_value(var, s).map_err(|err| Error::invalid(format!("{ctx}: {err}")))?
            }
            (v, _) => return Err(mismatch(&v.to_string())),
        })
    }
}

/// A parameter value through a mapping entry's transformation: the mapping tables apply
/// here; a LinearTransformation is returned to apply in the target's unit. A value the table
/// does not list passes unchanged (the table maps what it names).
fn map_value(
    value: &ParameterValue,
    t: Option<&Transformation>,
    ctx: &str,
) -> Result<(ParameterValue, Option<(f64, f64)>)> {
    let wrong = |t: &Transformation| {
        Error::invalid(format!(
            "{ctx}: ssc:{} does not apply to {value}",
            t.element_name()
        ))
    };
    Ok(match (t, value) {
        (None, v) => (v.clone(), None),
        (Some(Transformation::Linear { factor, offset }), ParameterValue::Real { .. }) => {
            (value.clone(), Some((*factor, *offset)))
        }
        (Some(Transformation::BooleanMapping(m)), ParameterValue::Boolean(b)) => {
            (ParameterValue::Boolean(lookup(m, b).unwrap_or(*b)), None)
        }
        (Some(Transformation::IntegerMapping(m)), ParameterValue::Integer(i)) => {
            (ParameterValue::Integer(lookup(m, i).unwrap_or(*i)), None)
        }
        (Some(Transformation::EnumerationMapping(m)), ParameterValue::Enumeration(s)) => (
            ParameterValue::Enumeration(lookup(m, s).unwrap_or_else(|| s.clone())),
            None,
        ),
        (Some(Transformation::Other(name)), _) => {
            return Err(Error::invalid(format!(
                "{ctx}: ssc:{name} is not a transformation of SSP 1.0"
            )))
        }
        (Some(t), _) => return Err(wrong(t)),
    })
}
