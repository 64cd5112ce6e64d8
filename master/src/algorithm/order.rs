//! Ordering: the connections in dependency order for initialization (or the algebraic loop
//! that prevents it, by name) and the Gauss-Seidel order of the instances.

use crate::error::{Error, Result};
use crate::fmi::model_description::Causality;
use crate::system::{Endpoint, Link, System};

/// Whether output `out` of an instance depends directly on its input `input`.
fn feeds_through(sys: &System, out: Endpoint, input: Endpoint) -> bool {
    out.inst == input.inst
        && sys.variable(out).causality == Causality::Output
        && sys
            .md(out.inst)
            .output_dependencies(out.var)
            .contains(&input.var)
}

/// Connections in an order where each source is computed before it is read, or the loop of
/// direct feedthrough that makes this impossible, by name.
pub fn initialization_order(sys: &System) -> Result<Vec<usize>> {
    let n = sys.links.len();
    // edge i -> j: link j's source depends directly on link i's destination
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut indegree = vec![0usize; n];
    for (i, li) in sys.links.iter().enumerate() {
        for (j, lj) in sys.links.iter().enumerate() {
            if feeds_through(sys, lj.from, li.to) {
                after[i].push(j);
                indegree[j] += 1;
            }
        }
    }
    let mut order = Vec::with_capacity(n);
    let mut ready: Vec<usize> = (0..n).rev().filter(|&i| indegree[i] == 0).collect();
    while let Some(i) = ready.pop() {
        order.push(i);
        for &j in after[i].iter().rev() {
            indegree[j] -= 1;
            if indegree[j] == 0 {
                ready.push(j);
            }
        }
    }
    if order.len() == n {
        return Ok(order);
    }
    // Walk back along unresolved links to show one loop.
    let mut at = (0..n).find(|&j| indegree[j] > 0).expect("a link in a loop");
    let mut path = vec![at];
    loop {
        let prev = (0..n)
            .find(|&i| indegree[i] > 0 && after[i].contains(&at))
            .expect("a predecessor in the loop");
        if let Some(pos) = path.iter().position(|&p| p == prev) {
            path.drain(..pos);
            break;
        }
        path.push(prev);
        at = prev;
    }
    path.reverse();
    let names: Vec<String> = path
        .iter()
        .map(|&i| {
            let l = &sys.links[i];
            format!("{} -> {}", sys.qualified(l.from), sys.qualified(l.to))
        })
        .collect();
    Err(Error::invalid(format!(
        "algebraic loop through direct feedthrough: {}; cosim does not iterate loops: break it with a component without direct feedthrough",
        names.join(", ")
    )))
}

/// Gauss-Seidel order of the instances: sources before the instances they feed, cycles
/// entered where the fed input has no direct feedthrough.
pub fn step_order(sys: &System) -> Vec<usize> {
    let n = sys.instances.len();
    let strong = |l: &Link| {
        sys.md(l.to.inst)
            .variables
            .iter()
            .enumerate()
            .any(|(v, _)| {
                feeds_through(
                    sys,
                    Endpoint {
                        inst: l.to.inst,
                        var: v,
                    },
                    l.to,
                )
            })
    };
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let pending = |i: usize, only_strong: bool| {
            sys.links.iter().any(|l| {
                l.to.inst == i
                    && l.from.inst != i
                    && !done[l.from.inst]
                    && (!only_strong || strong(l))
            })
        };
        let next = (0..n)
            .find(|&i| !done[i] && !pending(i, false))
            .or_else(|| (0..n).find(|&i| !done[i] && !pending(i, true)))
            .or_else(|| (0..n).find(|&i| !done[i]))
            .expect("an instance left");
        done[next] = true;
        order.push(next);
    }
    order
}
