//! `cosim sweep`: the command line over `cosim::sweep` (list, run locally or one shard, emit
//! cluster job files, merge shards), with a progress bar of cases done and failed.

use clap::{Args, ValueEnum};
use cosim::sweep::{cases, emit, runner, summary, Spec, Status, Study};
use cosim::{Error, Result};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Emit {
    Slurm,
    K8s,
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// The system (.ssp, .ssd or directory) [default: the spec's `system`]
    pub system: Option<PathBuf>,
    /// The study spec (TOML): factors, metrics, run settings
    #[arg(long, value_name = "STUDY.toml")]
    pub spec: PathBuf,
    /// Where summary.csv, summary.parquet and cases/ go [default: the study's name]
    #[arg(long, value_name = "DIR")]
    pub output_dir: Option<PathBuf>,
    /// Print each case's parameters and its equivalent `cosim run` line; run nothing
    #[arg(long)]
    pub list: bool,
    /// Worker threads [default: every core]; with --emit, the CPUs of each shard [default: 1]
    #[arg(long, short, value_name = "N")]
    pub jobs: Option<usize>,
    /// Skip the cases already in the output directory's summary.csv
    #[arg(long)]
    pub resume: bool,
    /// Run the K-th of N deterministic slices (0 <= K < N) [default: from
    /// SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX with
    /// --shard-count]
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// The shard count when the index comes from JOB_COMPLETION_INDEX (Kubernetes); with
    /// --emit, the number of shards [default for --emit: 4]
    #[arg(long, value_name = "N")]
    pub shard_count: Option<usize>,
    /// Print a cluster job that runs the study in shards: an sbatch script (job array) or a
    /// Kubernetes Indexed Job manifest
    #[arg(long, value_enum)]
    pub emit: Option<Emit>,
    /// The container image of --emit k8s
    #[arg(long, default_value = "cosim:latest")]
    pub image: String,
    /// The PersistentVolumeClaim holding the study's files, mounted at /study (--emit k8s)
    #[arg(long, default_value = "cosim-study")]
    pub claim: String,
    /// Combine the shards' summaries in DIR, checking that every case is there once
    #[arg(long, value_name = "DIR")]
    pub merge: Option<PathBuf>,
    /// No progress bar
    #[arg(long, short)]
    pub quiet: bool,
    /// (--isolate) every case's FMUs in server processes: a crash or hang of an FMU fails
    /// its case, the study goes on
    #[command(flatten)]
    pub isolate: crate::cli::IsolateArgs,
    #[command(flatten)]
    pub limits: crate::cli::LimitArgs,
}

fn system_path(a: &SweepArgs, spec: &Spec) -> Result<PathBuf> {
    a.system
        .clone()
        .or_else(|| spec.system.clone())
        .ok_or_else(|| {
            Error::invalid(
                "name the system: cosim sweep SYSTEM --spec STUDY.toml (or system = in the spec)",
            )
        })
}

fn absolute(p: &Path) -> String {
    std::path::absolute(p)
        .unwrap_or_else(|_| p.to_path_buf())
        .display()
        .to_string()
}

pub fn sweep(a: SweepArgs) -> Result<String> {
    let spec = Spec::read(&a.spec)?;
    let system = system_path(&a, &spec)?;
    let out = a
        .output_dir
        .clone()
        .unwrap_or_else(|| PathBuf::from(&spec.name));
    if a.jobs == Some(0) {
        return Err(Error::invalid("--jobs 0: at least one worker"));
    }
    if a.shard_count == Some(0) {
        return Err(Error::invalid("--shard-count 0: at least one shard"));
    }
    let shard = match &a.shard {
        Some(s) => Some(cases::parse_shard(s)?),
        None if a.emit.is_none() => {
            cases::shard_from_env(|k| std::env::var(k).ok(), a.shard_count)?
        }
        None => None,
    };
    // only a run needs the binaries: listing, emitting and merging read the descriptions
    let load = !a.list && a.emit.is_none() && a.merge.is_none();
    a.limits.apply();
    let mut study = Study::open_with(&system, spec, load, &a.isolate.isolation(&a.limits)?)?;
    // the equivalent `cosim run` isolates as the study does
    if a.isolate.isolate {
        study.run_args.push("--isolate".into());
    }
    if let Some(t) = a.isolate.call_timeout {
        study
            .run_args
            .extend(["--call-timeout".into(), t.to_string()]);
    }
    if let Some((k, n)) = shard {
        // a shard past the cases would be empty: say so rather than write nothing
        if k >= study.cases.len() && a.merge.is_none() && a.emit.is_none() {
            return Err(Error::invalid(format!(
                "shard {k}/{n}: the study has only {} cases, so this shard has none",
                study.cases.len()
            )));
        }
    }
    if let Some(dir) = &a.merge {
        let (n, shards) = summary::merge(&study, dir)?;
        return Ok(format!(
            "merged {shards} shards: {n} cases, each once, into {}",
            dir.join("summary.csv").display()
        ));
    }
    if let Some(kind) = a.emit {
        let jobs = a.jobs.unwrap_or(1);
        let job = emit::Job {
            name: study.spec.name.clone(),
            program: std::env::current_exe()
                .map(|p| p.display().to_string())
                .unwrap_or_else(|_| "cosim".into()),
            system: absolute(&system),
            spec: absolute(&a.spec),
            output_dir: absolute(&out),
            shards: a.shard_count.unwrap_or(4).min(study.cases.len()),
            cpus: jobs,
            // the shards isolate their FMUs as asked here
            extra: study.run_args.clone(),
        };
        return Ok(match kind {
            Emit::Slurm => {
                // Slurm writes each task's log into the output directory: it must exist
                std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
                emit::slurm(&job)
            }
            Emit::K8s => {
                // inside the pod: the paths as given (relative to /study), cosim on the PATH
                let job = emit::Job {
                    program: "cosim".into(),
                    system: system.display().to_string(),
                    spec: a.spec.display().to_string(),
                    output_dir: out.display().to_string(),
                    ..job
                };
                emit::k8s(&job, &a.image, &a.claim)
            }
        });
    }
    let selected: Vec<usize> = match shard {
        Some((k, n)) => study.cases.shard(k, n).collect(),
        None => (0..study.cases.len()).collect(),
    };
    let case_dir = out.join("cases");
    if a.list {
        let mut s = String::new();
        for &i in &selected {
            let params = study.assignments(i)[study.spec.set.len()..].join(" ");
            s.push_str(&format!("case {i}: {params}\n"));
            let file = if study.spec.keep_csv {
                case_dir.join(study.case_file(i))
            } else {
                PathBuf::from(study.case_file(i))
            };
            s.push_str(&format!("  {}\n", study.run_line(i, &file)));
        }
        return Ok(s);
    }
    run_study(&a, &study, &out, shard, &selected)
}

fn run_study(
    a: &SweepArgs,
    study: &Study,
    out: &Path,
    shard: Option<(usize, usize)>,
    selected: &[usize],
) -> Result<String> {
    crate::guard::install();
    let dir = match shard {
        Some((k, n)) => summary::shard_dir(out, k, n),
        None => out.to_path_buf(),
    };
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    let case_dir = out.join("cases");
    if study.spec.keep_csv {
        std::fs::create_dir_all(&case_dir).map_err(|e| Error::io(&case_dir, e))?;
    }
    let live_path = dir.join("summary.csv");
    let mut table = summary::Summary::new(study);
    if live_path.exists() {
        if !a.resume {
            return Err(Error::invalid(format!(
                "{} exists: continue the study with --resume, or remove it",
                live_path.display()
            )));
        }
        table.read_rows(&live_path)?;
    }
    let resumed = table.rows.len();
    let todo: Vec<usize> = selected
        .iter()
        .copied()
        .filter(|i| !table.rows.contains_key(i))
        .collect();
    let mut live = summary::LiveCsv::open(&live_path, &table.header)?;
    let jobs = a.jobs.unwrap_or_else(runner::default_jobs);
    let bar = (!a.quiet && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new(todo.len() as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} cases{msg} {elapsed} (eta {eta})",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    });
    let started = std::time::Instant::now();
    let (mut ok, mut failed) = (0usize, 0usize);
    let keep = study.spec.keep_csv.then_some(case_dir.as_path());
    let result = runner::run(study, &todo, jobs, keep, |r| {
        match r.status {
            Status::Ok => ok += 1,
            Status::Failed(_) => failed += 1,
        }
        let cells = summary::Summary::cells(study, &r);
        live.append(&cells)?;
        table.rows.insert(r.index, cells);
        if let Some(b) = &bar {
            if failed > 0 {
                b.set_message(format!(", {failed} failed"));
            }
            b.inc(1);
        }
        Ok(())
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if let Err(e) = result {
        let saved = format!(
            "{} cases are in {}; continue with --resume",
            table.rows.len(),
            live_path.display()
        );
        return Err(match e {
            Error::Interrupted { code, .. } => Error::Interrupted {
                code,
                message: format!(
                    "interrupted by {}; {saved}",
                    crate::guard::signal_name(code)
                ),
            },
            other => Error::invalid(format!("{other}; {saved}")),
        });
    }
    table.write(&dir)?;
    let secs = started.elapsed().as_secs_f64();
    let ran = ok + failed;
    let mut s = format!(
        "wrote {} and summary.parquet: {} cases",
        live_path.display(),
        table.rows.len()
    );
    if let Some((k, n)) = shard {
        s.push_str(&format!(" (shard {k}/{n})"));
    }
    s.push_str(&format!(
        "; ran {ran} ({ok} ok, {failed} failed) in {secs:.2} s on {} workers",
        jobs.min(todo.len().max(1))
    ));
    if ran > 0 && secs > 0.0 {
        s.push_str(&format!(", {:.1} cases/s", ran as f64 / secs));
    }
    let (made, reused) = study.instance_counts();
    s.push_str(&format!(
        "; {made} instances made, {reused} reused through fmi2Reset"
    ));
    if resumed > 0 {
        s.push_str(&format!("; {resumed} already done"));
    }
    if failed > 0 {
        s.push_str("; the failed cases' messages are in the summary's message column");
    }
    Ok(s)
}
