//! Case identity: case `i` -> its parameters, a pure function of the spec. The blocks of
//! factors are combined as a cartesian product (the first block varying slowest, as nested
//! loops in the order the spec names them), so `i` decomposes in mixed radix into one row per
//! block. A Monte Carlo sample `j` is drawn from ChaCha12 seeded with the spec's seed on
//! stream `j`: the same numbers whichever worker, shard or order computes it, on any
//! platform (ChaCha is specified bit for bit; rand_distr's samplers are deterministic).

use super::spec::{Block, Dist, Param, Spec};
use crate::error::{Error, Result};
use rand::{Rng, SeedableRng};
use rand_distr::Distribution;

/// The cases of a study.
#[derive(Debug, Clone)]
pub struct Cases {
    blocks: Vec<Block>,
    /// the parameter names of a case, in block order
    pub names: Vec<String>,
    len: usize,
}

impl Cases {
    pub fn new(spec: &Spec) -> Result<Cases> {
        let mut len: usize = 1;
        for b in &spec.blocks {
            len = len
                .checked_mul(b.len())
                .ok_or_else(|| Error::invalid("the study has more cases than can be counted"))?;
        }
        if len == 0 {
            return Err(Error::invalid("the study has no cases"));
        }
        Ok(Cases {
            blocks: spec.blocks.clone(),
            names: spec.blocks.iter().flat_map(Block::names).collect(),
            len,
        })
    }

    /// The number of cases (1 when the spec varies nothing: the system as set).
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The values of case `i` (in the order of [`Cases::names`]).
    pub fn case(&self, i: usize) -> Vec<Param> {
        assert!(i < self.len, "case {i} of {}", self.len);
        // the row of each block, the last block varying fastest
        let mut rows = vec![0; self.blocks.len()];
        let mut rest = i;
        for (b, block) in self.blocks.iter().enumerate().rev() {
            rows[b] = rest % block.len();
            rest /= block.len();
        }
        let mut out = Vec::with_capacity(self.names.len());
        for (block, &r) in self.blocks.iter().zip(&rows) {
            match block {
                Block::Rows { rows, .. } => out.extend(rows[r].iter().cloned()),
                Block::MonteCarlo { seed, vars, .. } => out.extend(sample(*seed, r, vars)),
            }
        }
        out
    }

    /// The cases of shard `k` of `n` (0-based): every `n`-th case from `k` on, so that the
    /// shards share the slow and the fast parts of a grid alike.
    pub fn shard(&self, k: usize, n: usize) -> impl Iterator<Item = usize> {
        (k..self.len).step_by(n.max(1))
    }
}

/// Monte Carlo sample `j`: one draw per variable in the spec's order, on stream `j`.
fn sample(seed: u64, j: usize, vars: &[(String, Dist)]) -> Vec<Param> {
    let mut rng = rand_chacha::ChaCha12Rng::seed_from_u64(seed);
    rng.set_stream(j as u64);
    vars.iter()
        .map(|(_, d)| match d {
            Dist::Uniform { low, high } => Param::Real(rng.random_range(*low..*high)),
            Dist::Normal { mean, std } => Param::Real(
                rand_distr::Normal::new(*mean, *std)
                    .expect("checked when read")
                    .sample(&mut rng),
            ),
            Dist::LogNormal { mu, sigma } => Param::Real(
                rand_distr::LogNormal::new(*mu, *sigma)
                    .expect("checked when read")
                    .sample(&mut rng),
            ),
            Dist::Choice(values) => values[rng.random_range(0..values.len())].clone(),
        })
        .collect()
}

/// `K/N` (0 <= K < N).
pub fn parse_shard(text: &str) -> Result<(usize, usize)> {
    let bad = || Error::invalid(format!("--shard {text}: expected K/N with 0 <= K < N"));
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    let k: usize = k.trim().parse().map_err(|_| bad())?;
    let n: usize = n.trim().parse().map_err(|_| bad())?;
    check_shard(k, n)?;
    Ok((k, n))
}

pub fn check_shard(k: usize, n: usize) -> Result<()> {
    if n == 0 {
        return Err(Error::invalid("the shard count must be at least 1"));
    }
    if k >= n {
        return Err(Error::invalid(format!(
            "shard {k} is past the last of {n} shards (they are numbered 0 to {})",
            n - 1
        )));
    }
    Ok(())
}

/// The shard a cluster scheduler gave this process: Slurm's job array
/// (`SLURM_ARRAY_TASK_ID` from `SLURM_ARRAY_TASK_MIN`, of `SLURM_ARRAY_TASK_COUNT`), or a
/// Kubernetes Indexed Job's `JOB_COMPLETION_INDEX` of `count` (the shard count given on the
/// command line, or `COSIM_SHARD_COUNT`). None outside both.
pub fn shard_from_env(
    get: impl Fn(&str) -> Option<String>,
    count: Option<usize>,
) -> Result<Option<(usize, usize)>> {
    let num = |name: &str| -> Result<Option<usize>> {
        match get(name) {
            None => Ok(None),
            Some(v) => v
                .trim()
                .parse()
                .map(Some)
                .map_err(|_| Error::invalid(format!("{name}={v} is not a whole number"))),
        }
    };
    if let Some(id) = num("SLURM_ARRAY_TASK_ID")? {
        let n = num("SLURM_ARRAY_TASK_COUNT")?.ok_or_else(|| {
            Error::invalid("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not")
        })?;
        let min = num("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
        let k = id.checked_sub(min).ok_or_else(|| {
            Error::invalid(format!(
                "SLURM_ARRAY_TASK_ID {id} is below SLURM_ARRAY_TASK_MIN {min}"
            ))
        })?;
        check_shard(k, n)?;
        return Ok(Some((k, n)));
    }
    if let Some(k) = num("JOB_COMPLETION_INDEX")? {
        let n = match count {
            Some(n) => n,
            None => num("COSIM_SHARD_COUNT")?.ok_or_else(|| {
                Error::invalid(
                    "JOB_COMPLETION_INDEX is set: give the shard count with --shard-count N \
                     (or COSIM_SHARD_COUNT)",
                )
            })?,
        };
        check_shard(k, n)?;
        return Ok(Some((k, n)));
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn cases(text: &str) -> Cases {
        Cases::new(&Spec::parse(text, Path::new(""), "t").unwrap()).unwrap()
    }

    #[test]
    fn cartesian_product_first_block_slowest() {
        let c = cases("[grid]\n\"a.x\" = [1, 2]\n\"a.y\" = [10, 20, 30]\n");
        assert_eq!(c.len(), 6);
        assert_eq!(c.names, ["a.x", "a.y"]);
        let all: Vec<Vec<Param>> = (0..6).map(|i| c.case(i)).collect();
        assert_eq!(all[0], [Param::Int(1), Param::Int(10)]);
        assert_eq!(all[1], [Param::Int(1), Param::Int(20)]);
        assert_eq!(all[3], [Param::Int(2), Param::Int(10)]);
        assert_eq!(all[5], [Param::Int(2), Param::Int(30)]);
    }

    #[test]
    fn montecarlo_is_a_pure_function_of_seed_and_sample() {
        let text = "[montecarlo]\nn = 500\nseed = 7\n\"a.u\" = { dist = \"uniform\", low = 2, high = 3 }\n\"a.n\" = { dist = \"normal\", mean = 10, std = 2 }\n\"a.l\" = { dist = \"lognormal\", mu = 0, sigma = 0.5 }\n\"a.c\" = { dist = \"choice\", values = [\"Snow\", \"Ice\"] }\n";
        let c = cases(text);
        let forward: Vec<Vec<Param>> = (0..500).map(|i| c.case(i)).collect();
        // the same case again, in another order, from another Cases: the same values
        let c2 = cases(text);
        for i in (0..500).rev() {
            assert_eq!(c2.case(i), forward[i]);
        }
        let col = |k: usize| -> Vec<f64> {
            forward
                .iter()
                .map(|r| match &r[k] {
                    Param::Real(v) => *v,
                    _ => panic!(),
                })
                .collect()
        };
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let u = col(0);
        assert!(u.iter().all(|x| (2.0..3.0).contains(x)));
        assert!((mean(&u) - 2.5).abs() < 0.05, "{}", mean(&u));
        let n = col(1);
        let m = mean(&n);
        let sd = (n.iter().map(|x| (x - m).powi(2)).sum::<f64>() / 499.0).sqrt();
        // 500 samples: the mean within 3 standard errors, the spread within 10 %
        assert!((m - 10.0).abs() < 3.0 * 2.0 / 500f64.sqrt(), "{m}");
        assert!((sd - 2.0).abs() < 0.2, "{sd}");
        let l: Vec<f64> = col(2).iter().map(|x| x.ln()).collect();
        assert!(mean(&l).abs() < 3.0 * 0.5 / 500f64.sqrt());
        let snow = forward
            .iter()
            .filter(|r| r[3] == Param::Text("Snow".into()))
            .count();
        assert!((200..300).contains(&snow), "{snow}");
        // another seed, other numbers
        let other = cases(&text.replace("seed = 7", "seed = 8"));
        assert_ne!(other.case(0), forward[0]);
    }

    #[test]
    fn shards_partition_the_study() {
        let c =
            cases("[grid]\n\"a.x\" = \"0:1:7\"\n\"a.y\" = [1, 2, 3]\n\"a.z\" = [1, 2, 3, 4, 5]\n");
        for n in [1, 2, 3, 4, 7, 16, 105, 200] {
            let mut seen = vec![0; c.len()];
            for k in 0..n {
                for i in c.shard(k, n) {
                    seen[i] += 1;
                }
            }
            assert!(seen.iter().all(|&s| s == 1), "n = {n}");
        }
    }

    #[test]
    fn shard_text_and_environment() {
        assert_eq!(parse_shard("2/5").unwrap(), (2, 5));
        assert!(parse_shard("5/5")
            .unwrap_err()
            .to_string()
            .contains("past the last"));
        assert!(parse_shard("1/0").is_err());
        assert!(parse_shard("x").is_err());
        fn env(pairs: &'static [(&'static str, &'static str)]) -> impl Fn(&str) -> Option<String> {
            move |k: &str| {
                pairs
                    .iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        }
        const SLURM: &[(&str, &str)] = &[
            ("SLURM_ARRAY_TASK_ID", "4"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ];
        assert_eq!(shard_from_env(env(SLURM), None).unwrap(), Some((3, 4)));
        const K8S: &[(&str, &str)] = &[("JOB_COMPLETION_INDEX", "2")];
        assert_eq!(shard_from_env(env(K8S), Some(3)).unwrap(), Some((2, 3)));
        assert!(shard_from_env(env(K8S), None).is_err());
        assert!(shard_from_env(env(K8S), Some(2)).is_err());
        assert_eq!(shard_from_env(env(&[]), None).unwrap(), None);
    }
}
