//! FMI 3.0 `<Alias name= description= displayUnit=/>` (a child of a variable's element): another
//! name of the same variable. Each alias becomes a master variable of its own, appended after
//! every declared variable (as fmpy does), so that `--set`, `--record`, connections and
//! `cosim info` take its name: it is a copy of its variable (same FMU value reference, type,
//! causality, variability, start) with its own name, line and, where given, its own
//! description and displayUnit. An alias of an array is an alias of each element
//! (`alias[i]`). [`super::Fmi3Var::alias_of`] names the variable it stands for.
//!
//! `<ModelStructure>` lists value references, so it cannot tell a variable from its aliases:
//! an alias of an output is an output with the same dependencies, and every dependency on a
//! variable is also one on its aliases (an input reached by its alias name must still close an
//! algebraic loop).

use super::{Fmi3Var, ScalarVariable, Unknown, MAX_ELEMENTS};
use crate::error::Result;
use crate::xml::{Ctx, Element};
use std::collections::HashMap;

/// Append the aliases declared in `decls` (the variables' elements, in order) to `variables`
/// and `vars`. `first_of`: FMU value reference -> (first master index, element count);
/// `names`: every name taken so far -> its line.
#[allow(clippy::too_many_arguments)]
pub(super) fn add_aliases(
    cx: &Ctx,
    decls: &[&Element],
    decl_vrs: &[u32],
    first_of: &HashMap<u32, (usize, usize)>,
    names: &mut HashMap<String, usize>,
    variables: &mut Vec<ScalarVariable>,
    vars: &mut Vec<Fmi3Var>,
    structure: [&mut Vec<Unknown>; 3],
) -> Result<()> {
    let declared = variables.len();
    // master index of a declared variable -> its aliases' master indices
    let mut aliases_of: HashMap<usize, Vec<usize>> = HashMap::new();
    for (el, vr) in decls.iter().zip(decl_vrs) {
        let var_name = el.attr("name").unwrap_or("?");
        let &(first, count) = first_of.get(vr).expect("every declaration is mapped");
        for a in el.children_named("Alias") {
            let what = format!("<Alias> of variable \"{var_name}\"");
            let name = cx.required(a, "name", &what)?;
            // a hostile description could alias a large array many times over
            if count > MAX_ELEMENTS.saturating_sub(variables.len()) {
                return Err(cx.error(
                    a,
                    format!("{what} brings the elements of all variables past {MAX_ELEMENTS}, more than cosim takes"),
                ));
            }
            for k in first..first + count {
                // an array's element name is the variable's name and its index: keep the index
                let element = &variables[k].name;
                let alias_name = format!("{name}{}", &element[var_name.len().min(element.len())..]);
                if let Some(&line) = names.get(&alias_name) {
                    return Err(cx.error(
                        a,
                        format!("{what}: the name \"{alias_name}\" is taken (declared on line {line}); an alias needs a name of its own"),
                    ));
                }
                names.insert(alias_name.clone(), a.line);
                let index = variables.len();
                let mut v = variables[k].clone();
                v.name = alias_name;
                v.value_reference = index as u32;
                v.line = a.line;
                if let Some(d) = a.attr("description") {
                    v.description = Some(d.to_string());
                }
                if let Some(d) = a.attr("displayUnit") {
                    v.display_unit = Some(d.to_string());
                }
                variables.push(v);
                let mut x = vars[k].clone();
                x.alias_of = Some(k);
                vars.push(x);
                aliases_of.entry(k).or_default().push(index);
            }
        }
    }
    if variables.len() == declared {
        return Ok(());
    }
    let [outputs, initial_unknowns, derivatives] = structure;
    // dependencies are 1-based indices: a dependency on a variable is one on its aliases too
    for list in [&mut *outputs, &mut *initial_unknowns, &mut *derivatives] {
        for u in list.iter_mut() {
            if let Some(deps) = &mut u.dependencies {
                let extra: Vec<usize> = deps
                    .iter()
                    .filter_map(|d| d.checked_sub(1).and_then(|i| aliases_of.get(&i)))
                    .flatten()
                    .map(|i| i + 1)
                    .collect();
                deps.extend(extra);
            }
        }
    }
    // an alias of an output (or an initial unknown) is one as well; derivatives stay as they
    // are: each names one continuous state, which its alias does not double
    for list in [outputs, initial_unknowns] {
        let copies: Vec<Unknown> = list
            .iter()
            .flat_map(|u| {
                aliases_of
                    .get(&(u.index - 1))
                    .into_iter()
                    .flatten()
                    .map(|&i| Unknown {
                        index: i + 1,
                        dependencies: u.dependencies.clone(),
                    })
            })
            .collect();
        list.extend(copies);
    }
    Ok(())
}
