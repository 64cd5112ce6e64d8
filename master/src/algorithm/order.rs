//! Ordering: the connections in dependency order for initialization, with the algebraic
//! loops (strongly connected sets of direct-feedthrough connections) as blocks that
//! [`super::loops`] iterates; and the Gauss-Seidel order of the instances, each loop's
//! instances kept together.

use crate::fmi::model_description::Causality;
use crate::system::{Endpoint, System};

/// Whether output `out` of an instance depends directly on its input `input`.
fn feeds_through(sys: &System, out: Endpoint, input: Endpoint) -> bool {
    out.inst == input.inst
        && sys.variable(out).causality == Causality::Output
        && sys
            .md(out.inst)
            .output_dependencies(out.var)
            .contains(&input.var)
}

/// The link graph: `after[i]` holds the links whose source depends directly on link `i`'s
/// destination (so link `i` must be transferred before them).
fn link_graph(sys: &System) -> Vec<Vec<usize>> {
    let n = sys.links.len();
    // links by source instance, so that each link looks only at its destination's outputs
    let mut from: Vec<Vec<usize>> = vec![Vec::new(); sys.instances.len()];
    for (j, l) in sys.links.iter().enumerate() {
        from[l.from.inst].push(j);
    }
    let mut deps: std::collections::HashMap<Endpoint, Vec<usize>> = Default::default();
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, li) in sys.links.iter().enumerate() {
        for &j in &from[li.to.inst] {
            let out = sys.links[j].from;
            if sys.variable(out).causality != Causality::Output {
                continue;
            }
            let d = deps
                .entry(out)
                .or_insert_with(|| sys.md(out.inst).output_dependencies(out.var));
            if d.contains(&li.to.var) {
                after[i].push(j);
            }
        }
    }
    after
}

/// Strongly connected components of the link graph (Tarjan, iterative), each as its links.
fn components(after: &[Vec<usize>]) -> Vec<Vec<usize>> {
    let n = after.len();
    const NONE: usize = usize::MAX;
    let mut index = vec![NONE; n];
    let mut low = vec![0usize; n];
    let mut on_stack = vec![false; n];
    let mut stack = Vec::new();
    let mut sccs = Vec::new();
    let mut next = 0;
    for root in 0..n {
        if index[root] != NONE {
            continue;
        }
        // (node, position in its successor list)
        let mut call = vec![(root, 0usize)];
        index[root] = next;
        low[root] = next;
        next += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (v, ref mut k)) = call.last_mut() {
            if let Some(&w) = after[v].get(*k) {
                *k += 1;
                if index[w] == NONE {
                    index[w] = next;
                    low[w] = next;
                    next += 1;
                    stack.push(w);
                    on_stack[w] = true;
                    call.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
                continue;
            }
            call.pop();
            if let Some(&(parent, _)) = call.last() {
                low[parent] = low[parent].min(low[v]);
            }
            if low[v] == index[v] {
                let mut scc = Vec::new();
                loop {
                    let w = stack.pop().expect("tarjan stack");
                    on_stack[w] = false;
                    scc.push(w);
                    if w == v {
                        break;
                    }
                }
                scc.sort_unstable();
                sccs.push(scc);
            }
        }
    }
    sccs
}

/// One step of initialization: transfer a connection, or solve an algebraic loop.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum InitStep {
    /// Index into `System::links`.
    Link(usize),
    /// Index into [`Ordering::loops`].
    Loop(usize),
}

/// The dependency structure of a system's connections.
#[derive(Debug, Clone)]
pub struct Ordering {
    /// The algebraic loops: each a strongly connected set of direct-feedthrough connections
    /// (indices into `System::links`), in the order the initialization meets them.
    pub loops: Vec<Vec<usize>>,
    /// The connections (and loops) in an order where each source is computed before it is
    /// read.
    pub init: Vec<InitStep>,
}

/// The connections in dependency order, the algebraic loops as blocks.
pub fn ordering(sys: &System) -> Ordering {
    let after = link_graph(sys);
    let sccs = components(&after);
    let n = after.len();
    // Kahn's algorithm on the condensation, the smallest link first among the ready ones
    // (for a system without loops: the order of the links themselves)
    let mut node = vec![0usize; n];
    let mut sccs = sccs;
    sccs.sort_unstable_by_key(|s| s[0]);
    for (c, scc) in sccs.iter().enumerate() {
        for &l in scc {
            node[l] = c;
        }
    }
    let m = sccs.len();
    let mut succ: Vec<Vec<usize>> = vec![Vec::new(); m];
    let mut indegree = vec![0usize; m];
    for (i, targets) in after.iter().enumerate() {
        for &j in targets {
            let (a, b) = (node[i], node[j]);
            if a != b && !succ[a].contains(&b) {
                succ[a].push(b);
                indegree[b] += 1;
            }
        }
    }
    let is_loop = |c: usize| sccs[c].len() > 1 || after[sccs[c][0]].contains(&sccs[c][0]);
    let mut ready: Vec<usize> = (0..m).rev().filter(|&c| indegree[c] == 0).collect();
    let mut init = Vec::with_capacity(m);
    let mut loops = Vec::new();
    while let Some(c) = ready.pop() {
        if is_loop(c) {
            init.push(InitStep::Loop(loops.len()));
            loops.push(sccs[c].clone());
        } else {
            init.push(InitStep::Link(sccs[c][0]));
        }
        for &d in succ[c].iter().rev() {
            indegree[d] -= 1;
            if indegree[d] == 0 {
                ready.push(d);
            }
        }
    }
    debug_assert_eq!(init.len(), m);
    Ordering { loops, init }
}

/// Gauss-Seidel order of the instances: sources before the instances they feed, cycles
/// entered where the fed input has no direct feedthrough. The instances of an algebraic
/// loop (of loops sharing an instance) follow each other, so that the loop can be iterated
/// once they have all stepped.
pub fn step_order(sys: &System) -> Vec<usize> {
    step_order_with(sys, &ordering(sys).loops)
}

/// [`step_order`] for the `loops` of [`ordering`].
pub fn step_order_with(sys: &System, loops: &[Vec<usize>]) -> Vec<usize> {
    let n = sys.instances.len();
    // groups: union-find over the instances of each loop
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for lp in loops {
        for &l in lp {
            let link = &sys.links[l];
            let (a, b) = (
                root(&mut parent, link.from.inst),
                root(&mut parent, link.to.inst),
            );
            if a != b {
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    let group: Vec<usize> = (0..n).map(|i| root(&mut parent, i)).collect();
    // whether the destination of a link has an output depending directly on it
    let mut strong_input: std::collections::HashMap<Endpoint, bool> = Default::default();
    for l in &sys.links {
        strong_input.entry(l.to).or_insert_with(|| {
            let md = sys.md(l.to.inst);
            (0..md.variables.len()).any(|v| {
                feeds_through(
                    sys,
                    Endpoint {
                        inst: l.to.inst,
                        var: v,
                    },
                    l.to,
                )
            })
        });
    }
    let members = {
        let mut m: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (i, &g) in group.iter().enumerate() {
            m[g].push(i);
        }
        m
    };
    // per group: the links into it from instances outside it not stepped yet (all, and those
    // into an input with direct feedthrough); per instance: its links out of its group
    let mut pending_all = vec![0usize; n];
    let mut pending_strong = vec![0usize; n];
    let mut leaving: Vec<Vec<(usize, bool)>> = vec![Vec::new(); n];
    for l in &sys.links {
        let (from, to) = (group[l.from.inst], group[l.to.inst]);
        if from == to {
            continue;
        }
        let strong = strong_input[&l.to];
        pending_all[to] += 1;
        if strong {
            pending_strong[to] += 1;
        }
        leaving[l.from.inst].push((to, strong));
    }
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = (0..n)
            .find(|&i| !done[i] && pending_all[group[i]] == 0)
            .or_else(|| (0..n).find(|&i| !done[i] && pending_strong[group[i]] == 0))
            .or_else(|| (0..n).find(|&i| !done[i]))
            .expect("an instance left");
        for &i in &members[group[next]] {
            done[i] = true;
            order.push(i);
            for &(g, strong) in &leaving[i] {
                pending_all[g] -= 1;
                if strong {
                    pending_strong[g] -= 1;
                }
            }
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::components;

    #[test]
    fn strongly_connected_components_of_the_link_graph() {
        // 0 -> 1 -> 2 -> 0 a cycle, 2 -> 3 a chain out of it, 4 -> 4 a self-loop, 5 alone
        let after = vec![vec![1], vec![2], vec![0, 3], vec![], vec![4], vec![]];
        let mut sccs = components(&after);
        sccs.sort();
        assert_eq!(sccs, vec![vec![0, 1, 2], vec![3], vec![4], vec![5]]);
        // a long chain: no recursion to overflow
        let n = 100_000;
        let chain: Vec<Vec<usize>> = (0..n)
            .map(|i| if i + 1 < n { vec![i + 1] } else { vec![0] })
            .collect();
        assert_eq!(components(&chain).len(), 1);
    }
}
