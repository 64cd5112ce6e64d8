//! What a run records: the variables whose names match `--record` globs, or every output.

use super::Column;
use crate::error::{Error, Result};
use crate::fmi::model_description::Causality;
use crate::system::{Endpoint, System};

/// A `--record` / `--panel` pattern: `*` any run of characters, `?` any one character,
/// everything else literal (`[`, `{` and `\` too: variable names such as `x[1]` are common).
pub struct Pattern {
    matcher: globset::GlobMatcher,
}

impl Pattern {
    pub fn new(pattern: &str) -> Result<Pattern> {
        let mut glob = String::with_capacity(pattern.len() + 8);
        for c in pattern.chars() {
            match c {
                '[' | ']' | '{' | '}' | '\\' | ',' => {
                    glob.push('[');
                    glob.push(c);
                    glob.push(']');
                }
                // a run of `*` is one `*` (globset reserves `**` for path components)
                '*' if glob.ends_with('*') => {}
                c => glob.push(c),
            }
        }
        let matcher = globset::GlobBuilder::new(&glob)
            .literal_separator(false)
            .backslash_escape(false)
            .build()
            .map_err(|e| Error::invalid(format!("pattern \"{pattern}\": {e}")))?
            .compile_matcher();
        Ok(Pattern { matcher })
    }

    pub fn matches(&self, text: &str) -> bool {
        self.matcher.is_match(text)
    }
}

/// Whether `text` matches the pattern `pattern` (see [`Pattern`]).
pub fn glob_match(pattern: &str, text: &str) -> bool {
    Pattern::new(pattern).is_ok_and(|p| p.matches(text))
}

/// The columns recorded: `patterns` (globs on `instance.variable`, or on `variable` when not
/// `qualified`) or every output. Patterns also match the system connectors a variable drives
/// (`sub.out`, see [`crate::system::SystemConnector`]), after the variables.
pub fn columns(sys: &System, patterns: &[String], qualified: bool) -> Result<Vec<Column>> {
    let compiled: Vec<Pattern> = patterns
        .iter()
        .map(|p| Pattern::new(p))
        .collect::<Result<_>>()?;
    let mut cols = Vec::new();
    let mut used = vec![false; patterns.len()];
    for (i, _) in sys.instances.iter().enumerate() {
        for (v, var) in sys.md(i).variables.iter().enumerate() {
            let e = Endpoint { inst: i, var: v };
            let name = name_of(sys, e, qualified);
            let take = if patterns.is_empty() {
                var.causality == Causality::Output
            } else {
                let mut any = false;
                for (k, p) in compiled.iter().enumerate() {
                    if p.matches(&name) {
                        used[k] = true;
                        any = true;
                    }
                }
                any
            };
            if take {
                cols.push(Column {
                    name,
                    inst: i,
                    vr: var.value_reference,
                    ty: var.ty,
                    scale: None,
                });
            }
        }
    }
    // system connectors (`sub.out`), only when a pattern names them (and qualified names
    // are in use): a run records nothing for them otherwise
    if qualified && !patterns.is_empty() {
        for c in &sys.connectors {
            let mut any = false;
            for (k, p) in compiled.iter().enumerate() {
                if p.matches(&c.name) {
                    used[k] = true;
                    any = true;
                }
            }
            if any {
                let var = sys.variable(c.source);
                cols.push(Column {
                    name: c.name.clone(),
                    inst: c.source.inst,
                    vr: var.value_reference,
                    ty: var.ty,
                    scale: (var.ty == crate::fmi::model_description::VarType::Real
                        && (c.factor != 1.0 || c.offset != 0.0))
                        .then_some((c.factor, c.offset)),
                });
            }
        }
    }
    if let Some(k) = used.iter().position(|u| !u) {
        return Err(Error::invalid(format!(
            "--record {}: matches no variable",
            patterns[k]
        )));
    }
    Ok(cols)
}

fn name_of(sys: &System, e: Endpoint, qualified: bool) -> String {
    if qualified {
        sys.qualified(e)
    } else {
        sys.variable(e).name.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::glob_match;

    #[test]
    fn glob_patterns() {
        assert!(glob_match("car.*", "car.zs"));
        assert!(glob_match("*.zs", "car.zs"));
        assert!(glob_match("c?r.z*", "car.zu"));
        assert!(glob_match("*", "anything"));
        assert!(!glob_match("car.*", "road.y"));
        assert!(!glob_match("car.z", "car.zs"));
        assert!(glob_match("a*b*c", "aXXbYYc"));
        assert!(!glob_match("a*b*c", "aXXbYY"));
    }

    #[test]
    fn brackets_braces_and_slashes_are_literal() {
        assert!(glob_match("x[1]", "x[1]"));
        assert!(!glob_match("x[1]", "x1"));
        assert!(glob_match("m.x[*]", "m.x[12]"));
        assert!(glob_match("{a,b}", "{a,b}"));
        assert!(!glob_match("{a,b}", "a"));
        assert!(glob_match("a\\b", "a\\b"));
        assert!(glob_match("*", "a/b"));
        assert!(glob_match("a?b", "a/b"));
        assert!(glob_match("car.**", "car.Car.v"));
        assert!(glob_match("**x", "ax"));
    }
}
