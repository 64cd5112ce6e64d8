//! Cluster job files that run a study in shards on the scheduler a user already has: a Slurm
//! job array (one array task per shard; the task reads its shard from `SLURM_ARRAY_TASK_ID`
//! and `SLURM_ARRAY_TASK_COUNT`) and a Kubernetes Indexed Job (one completion index per
//! shard, read from `JOB_COMPLETION_INDEX` with `--shard-count`). Each shard writes
//! `shard-K-of-N/` in the output directory; `cosim sweep --merge DIR` combines them.

use super::shell_quote;

/// What a job runs: the `cosim` program, the system, the spec, the output directory (as the
/// job's machines see them), how many shards, how many workers each.
#[derive(Debug, Clone)]
pub struct Job {
    pub name: String,
    pub program: String,
    pub system: String,
    pub spec: String,
    pub output_dir: String,
    pub shards: usize,
    pub cpus: usize,
    /// More options of each shard's `cosim sweep` (e.g. `--isolate`).
    pub extra: Vec<String>,
}

/// An `sbatch` script: `--array=0-(N-1)`, `--cpus-per-task` the workers of each shard.
pub fn slurm(job: &Job) -> String {
    let q = |s: &str| shell_quote(s);
    format!(
        "#!/bin/bash\n\
         # cosim sweep {name}: {shards} shards as a Slurm job array. Submit with `sbatch FILE`;\n\
         # when every task has ended, combine the shards with\n\
         #   {program} sweep {system} --spec {spec} --merge {out}\n\
         #SBATCH --job-name={jobname}\n\
         #SBATCH --array=0-{last}\n\
         #SBATCH --cpus-per-task={cpus}\n\
         #SBATCH --ntasks=1\n\
         #SBATCH --output={out_log}/slurm-%A_%a.out\n\
         set -euo pipefail\n\
         # the shard comes from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT\n\
         exec {program} sweep {system} --spec {spec} --output-dir {out} --jobs \"${{SLURM_CPUS_PER_TASK:-{cpus}}}\" --quiet{extra}\n",
        name = job.name,
        jobname = q(&job.name),
        shards = job.shards,
        last = job.shards.saturating_sub(1),
        cpus = job.cpus,
        program = q(&job.program),
        system = q(&job.system),
        spec = q(&job.spec),
        out = q(&job.output_dir),
        // sbatch does not unquote #SBATCH lines: the path as it is
        out_log = job.output_dir,
        extra = job.extra.iter().map(|a| format!(" {}", q(a))).collect::<String>(),
    )
}

/// A name Kubernetes accepts (RFC 1123 label: lower case, digits, '-', at most 63).
fn dns_label(s: &str) -> String {
    let mut out: String = s
        .to_ascii_lowercase()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    out = out.trim_matches('-').to_string();
    out.truncate(52);
    let out = out.trim_end_matches('-');
    if out.is_empty() {
        "cosim-sweep".into()
    } else {
        format!("cosim-sweep-{out}")
    }
}

fn yaml_str(s: &str) -> String {
    // a double-quoted YAML scalar: JSON string escapes are valid YAML
    let mut out = String::from('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A Kubernetes Indexed Job (batch/v1): `completions` = `parallelism` = the shards, each pod
/// running one shard with `cpus` workers, the study's files on the volume `claim` mounted
/// at `/study` (the paths of `job` relative to it, or absolute inside the image).
pub fn k8s(job: &Job, image: &str, claim: &str) -> String {
    let cpus = job.cpus.to_string();
    let shards = job.shards.to_string();
    let fixed = [
        "sweep",
        &job.system,
        "--spec",
        &job.spec,
        "--output-dir",
        &job.output_dir,
        "--shard-count",
        &shards,
        "--jobs",
        &cpus,
        "--quiet",
    ];
    let args = fixed
        .into_iter()
        .chain(job.extra.iter().map(String::as_str));
    let mut y = String::new();
    y.push_str("apiVersion: batch/v1\nkind: Job\nmetadata:\n");
    y.push_str(&format!("  name: {}\n", dns_label(&job.name)));
    y.push_str("  labels:\n    app.kubernetes.io/name: cosim-sweep\n");
    y.push_str("spec:\n  completionMode: Indexed\n");
    y.push_str(&format!(
        "  completions: {}\n  parallelism: {}\n  backoffLimitPerIndex: 1\n",
        job.shards, job.shards
    ));
    y.push_str("  template:\n    spec:\n      restartPolicy: Never\n      containers:\n");
    y.push_str(&format!(
        "        - name: cosim\n          image: {}\n          workingDir: /study\n",
        yaml_str(image)
    ));
    y.push_str(&format!(
        "          command: [{}]\n",
        yaml_str(&job.program)
    ));
    y.push_str("          args:\n");
    for a in args {
        y.push_str(&format!("            - {}\n", yaml_str(a)));
    }
    y.push_str(&format!(
        "          resources:\n            requests:\n              cpu: {}\n            limits:\n              cpu: {}\n",
        yaml_str(&job.cpus.to_string()),
        yaml_str(&job.cpus.to_string())
    ));
    y.push_str(
        "          volumeMounts:\n            - name: study\n              mountPath: /study\n",
    );
    y.push_str("      volumes:\n        - name: study\n          persistentVolumeClaim:\n");
    y.push_str(&format!("            claimName: {}\n", yaml_str(claim)));
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job() -> Job {
        Job {
            name: "Damping study".into(),
            program: "/opt/cosim".into(),
            system: "sys dir/x.ssp".into(),
            spec: "s.toml".into(),
            output_dir: "/out".into(),
            shards: 4,
            cpus: 2,
            extra: vec!["--isolate".into()],
        }
    }

    #[test]
    fn slurm_array_covers_the_shards() {
        let s = slurm(&job());
        assert!(s.starts_with("#!/bin/bash\n"));
        assert!(s.contains("#SBATCH --array=0-3\n"), "{s}");
        assert!(s.contains("#SBATCH --cpus-per-task=2\n"));
        assert!(s.contains("'sys dir/x.ssp'"));
        assert!(s.contains(" --quiet --isolate\n"), "{s}");
    }

    #[test]
    fn k8s_names_are_labels() {
        let y = k8s(&job(), "cosim:1", "pvc");
        assert!(y.contains("name: cosim-sweep-damping-study\n"), "{y}");
        assert!(y.contains("completionMode: Indexed"));
        assert!(y.contains("completions: 4"));
        assert!(
            y.contains("- \"--quiet\"\n            - \"--isolate\"\n"),
            "{y}"
        );
        assert_eq!(dns_label("!!!"), "cosim-sweep");
    }
}
