"""`cosim sweep`: parameter studies.

The references are independent of the sweep's code: each case is run alone with the
`cosim run` line that `--list` prints (a separate process, fresh instances) and must give the
same CSV byte for byte; the metrics are recomputed with numpy from that CSV; the summary's
Parquet file is read by pandas/pyarrow and compared with the CSV; shards are merged and
compared with the whole study run at once.
"""

from __future__ import annotations

import os
import pathlib
import shlex
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from cosim_helpers import ROOT, cosim_path

SYSTEM = ROOT / "systems" / "exp2_vibration.ssp"


def system() -> pathlib.Path:
    if not SYSTEM.is_file():
        pytest.fail(f"{SYSTEM} missing: build the lab systems with scripts/build.sh", pytrace=False)
    return SYSTEM


def sweep(*args, cwd=None, env=None, check=True) -> subprocess.CompletedProcess:
    p = subprocess.run(
        [str(cosim_path()), "sweep", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        timeout=120,
    )
    if check and p.returncode != 0:
        raise AssertionError(f"cosim sweep {args} failed ({p.returncode}):\n{p.stderr}")
    return p


def write_spec(tmp: pathlib.Path, text: str, name="study.toml") -> pathlib.Path:
    p = tmp / name
    p.write_text(text)
    return p


IDENTITY = """
name = "identity"
keep_csv = true
[run]
stop_time = 4.0
[grid]
under.c = { start = 500, stop = 20000, count = 3, scale = "log" }
[montecarlo]
n = 2
seed = 11
"under.k" = { dist = "normal", mean = 26519, std = 2000 }
[metrics]
xmax = { of = "under.x", stat = "max" }
xmin = { of = "under.x", stat = "min", from = 0.5 }
xfinal = { of = "under.x", stat = "final" }
xmean = { of = "under.x", stat = "mean", from = 0.5, to = 1.5 }
arms = { of = "under.a", stat = "rms" }
xint = { of = "under.x", stat = "integral" }
cross = { of = "under.x", stat = "crossing", level = 0.02, direction = "rising" }
settle = { of = "over.x", stat = "settling", target = 0.0, band = 0.05, from = 1.0 }
"""


def listed(out: str) -> list[tuple[int, list[str]]]:
    """(case, argv of its cosim run line) from `--list`."""
    lines = out.splitlines()
    cases = []
    for head, cmd in zip(lines[0::2], lines[1::2]):
        assert head.startswith("case "), head
        cases.append((int(head.split()[1].rstrip(":")), shlex.split(cmd)))
    return cases


def reference_metrics(t: np.ndarray, cols: dict) -> dict:
    """The metrics of IDENTITY, recomputed with numpy from a case's CSV."""
    x, a, over = cols["under.x"], cols["under.a"], cols["over.x"]
    w = (t >= 0.5)
    w2 = (t >= 0.5) & (t <= 1.5)
    # the first rising crossing of 0.02, interpolated
    k = np.nonzero((x[:-1] - 0.02 < 0) & (x[1:] - 0.02 >= 0))[0][0]
    cross = t[k] + (t[k + 1] - t[k]) * (0.02 - x[k]) / (x[k + 1] - x[k])
    ws = t >= 1.0
    ts, ys = t[ws], over[ws]
    tol = 0.05 * np.max(np.abs(ys))
    outside = np.nonzero(np.abs(ys) > tol)[0]
    if not len(outside):
        settle = ts[0]
    elif outside[-1] + 1 < len(ts):
        settle = ts[outside[-1] + 1]
    else:
        settle = np.nan
    return {
        "xmax": x.max(),
        "xmin": x[w].min(),
        "xfinal": x[-1],
        "xmean": x[w2].mean(),
        "arms": np.sqrt(np.mean(a * a)),
        "xint": np.trapezoid(x, t),
        "cross": cross,
        "settle": settle,
    }


def test_cases_equal_single_runs_bit_for_bit(tmp_path):
    spec = write_spec(tmp_path, IDENTITY)
    out = tmp_path / "out"
    p = sweep(system(), "--spec", spec, "--output-dir", out, "--jobs", "2")
    assert "6 cases" in p.stdout and "6 ok" in p.stdout, p.stdout
    # the instances were made once per worker and reused
    made = int(p.stdout.split(" instances made")[0].split()[-1])
    assert made <= 2 * 4, p.stdout
    summary = pd.read_csv(out / "summary.csv")
    assert list(summary["index"]) == list(range(6))
    assert (summary["status"] == "ok").all()
    cases = listed(sweep(system(), "--spec", spec, "--output-dir", out, "--list").stdout)
    assert [i for i, _ in cases] == list(range(6))
    for i, argv in cases:
        assert argv[:2] == ["cosim", "run"]
        alone = tmp_path / f"alone-{i}.csv"
        k = argv.index("--output")
        argv[k + 1] = str(alone)
        r = subprocess.run([str(cosim_path()), *argv[1:]], capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        kept = out / "cases" / f"case-{i}.csv"
        assert kept.read_bytes() == alone.read_bytes(), f"case {i} differs from its cosim run"
        data = np.genfromtxt(alone, delimiter=",", names=True, deletechars="")
        cols = {n: data[n] for n in data.dtype.names}
        ref = reference_metrics(cols["time"], cols)
        row = summary.iloc[i]
        # the order statistics are exact; sums differ from numpy's pairwise summation in the
        # last bits only
        for m in ("xmax", "xmin", "xfinal", "settle"):
            assert row[m] == ref[m], (i, m, row[m], ref[m])
        for m in ("xmean", "arms", "xint", "cross"):
            assert row[m] == pytest.approx(ref[m], rel=1e-11, abs=1e-15), (i, m)
    # the parameters in the summary are those of the run lines
    for i, argv in cases:
        sets = dict(argv[j + 1].split("=", 1) for j in range(len(argv)) if argv[j] == "--set")
        assert float(sets["under.c"]) == summary.iloc[i]["under.c"]
        assert float(sets["under.k"]) == summary.iloc[i]["under.k"]


def test_order_and_workers_do_not_change_results(tmp_path):
    spec = write_spec(tmp_path, IDENTITY.replace("keep_csv = true", "keep_csv = false"))
    one = tmp_path / "one"
    two = tmp_path / "two"
    sweep(system(), "--spec", spec, "--output-dir", one, "--jobs", "1")
    sweep(system(), "--spec", spec, "--output-dir", two, "--jobs", "2")
    a = pd.read_csv(one / "summary.csv").drop(columns="wall_time")
    b = pd.read_csv(two / "summary.csv").drop(columns="wall_time")
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    # a shard computes its cases in another order, on other workers: the same values
    sweep(system(), "--spec", spec, "--output-dir", tmp_path / "sh", "--shard", "1/2", "--jobs", "1")
    c = pd.read_csv(tmp_path / "sh" / "shard-1-of-2" / "summary.csv").drop(columns="wall_time")
    pd.testing.assert_frame_equal(c.reset_index(drop=True), a.iloc[1::2].reset_index(drop=True), check_exact=True)


def test_parquet_equals_csv(tmp_path):
    spec = write_spec(
        tmp_path,
        IDENTITY.replace("keep_csv = true", "keep_csv = false")
        + '\n[[list]]\n"under.m" = 450\n[[list]]\n"under.m" = -1.0\n',
    )
    out = tmp_path / "out"
    sweep(system(), "--spec", spec, "--output-dir", out)
    csv = pd.read_csv(out / "summary.csv", keep_default_na=False, na_values={"": None})
    pq = pd.read_parquet(out / "summary.parquet")
    assert list(pq.columns) == list(csv.columns)
    assert len(pq) == len(csv) == 12
    assert str(pq["index"].dtype) == "int64"
    for c in pq.columns:
        if pq[c].dtype.kind in "fi":
            x = pd.to_numeric(csv[c], errors="coerce").to_numpy(float)
            assert np.array_equal(pq[c].to_numpy(float), x, equal_nan=True), c
        else:
            assert list(pq[c].fillna("")) == list(csv[c].astype(str).replace("nan", "")), c
    # the failed cases (m = -1) have no metrics
    failed = pq[pq["status"] == "failed"]
    assert len(failed) == 6 and failed["xmax"].isna().all()


def test_failing_case_is_recorded_and_the_others_finish(tmp_path):
    spec = write_spec(
        tmp_path,
        """
keep_csv = true
[run]
stop_time = 1.0
[grid]
"under.m" = [450.0, -1.0, 400.0]
[metrics]
xmax = { of = "under.x", stat = "max" }
""",
    )
    out = tmp_path / "out"
    p = sweep(system(), "--spec", spec, "--output-dir", out, "--jobs", "1")
    assert "2 ok, 1 failed" in p.stdout, p.stdout
    s = pd.read_csv(out / "summary.csv")
    assert list(s["status"]) == ["ok", "failed", "ok"]
    assert "m = -1 kg is invalid" in s["message"][1]
    assert np.isnan(s["xmax"][1]) and s["xmax"][2] > 0
    # the case after the failure ran on reset instances: still the single run's numbers
    cases = listed(sweep(system(), "--spec", spec, "--output-dir", out, "--list").stdout)
    argv = cases[2][1]
    argv[argv.index("--output") + 1] = str(tmp_path / "alone.csv")
    subprocess.run([str(cosim_path()), *argv[1:]], check=True, capture_output=True, timeout=60)
    assert (out / "cases" / "case-2.csv").read_bytes() == (tmp_path / "alone.csv").read_bytes()


def test_resume_skips_finished_cases(tmp_path):
    spec = write_spec(tmp_path, IDENTITY.replace("keep_csv = true", "keep_csv = false"))
    out = tmp_path / "out"
    sweep(system(), "--spec", spec, "--output-dir", out)
    full = pd.read_csv(out / "summary.csv")
    # as if interrupted: the header, three whole rows and a row cut short
    lines = (out / "summary.csv").read_text().splitlines(keepends=True)
    (out / "summary.csv").write_text("".join(lines[:4]) + lines[4][:15])
    (out / "summary.parquet").unlink()
    refused = sweep(system(), "--spec", spec, "--output-dir", out, check=False)
    assert refused.returncode == 1 and "--resume" in refused.stderr
    again = sweep(system(), "--spec", spec, "--output-dir", out, "--resume")
    assert "ran 3 (3 ok, 0 failed)" in again.stdout and "3 already done" in again.stdout, again.stdout
    resumed = pd.read_csv(out / "summary.csv")
    pd.testing.assert_frame_equal(
        resumed.drop(columns="wall_time"), full.drop(columns="wall_time"), check_exact=True
    )
    # the finished cases were not run again: their rows are the ones kept
    assert list(resumed["wall_time"][:3]) == list(full["wall_time"][:3])
    assert len(pd.read_parquet(out / "summary.parquet")) == 6


SMALL = """
name = "small"
[run]
stop_time = 0.5
[grid]
"under.c" = "1000:5000:5"
"under.m" = [400, 450]
[[zip]]
"over.c" = [12000, 15000, 18000]
"over.m" = [420, 450, 480]
[metrics]
xmax = { of = "under.x", stat = "max" }
omax = { of = "over.x", stat = "max" }
"""


@pytest.mark.parametrize(
    "spec, args, says",
    [
        ('[grid]\n"under.nope" = [1.0]\n', [], 'has no variable "nope"'),
        ('[grid]\n"nobody.c" = [1.0]\n', [], 'no component "nobody"'),
        ('[grid]\n"under.c" = "500:20000:0"\n', [], "empty range"),
        ('[grid]\n"under.c" = { start = 500, stop = 900, count = -4 }\n', [], "negative"),
        ('[montecarlo]\nn = -5\n"under.c" = { dist = "uniform", low = 1, high = 2 }\n', [], "negative"),
        ('[grid]\n"under.c" = [1.0, 2.0]\n', ["--shard", "2/2"], "past the last of 2 shards"),
        ('[grid]\n"under.c" = ["soft"]\n', [], "not a number"),
        ('[metrics]\nm = { of = "under.nope", stat = "max" }\n', [], "no variable under.nope"),
        ('[grid\n', [], "TOML syntax at line 1"),
    ],
)
def test_bad_specs_get_one_error_line(tmp_path, spec, args, says):
    p = sweep(system(), "--spec", write_spec(tmp_path, spec), "--output-dir", tmp_path / "o", *args, check=False)
    assert p.returncode == 1, p
    lines = p.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
    assert says in lines[0], lines[0]
    assert not (tmp_path / "o" / "summary.csv").exists()


def run_shards(tmp, spec, n, out, env_of=None):
    for k in range(n):
        if env_of is None:
            sweep(system(), "--spec", spec, "--output-dir", out, "--shard", f"{k}/{n}", "--jobs", "1")
        else:
            sweep(system(), "--spec", spec, "--output-dir", out, "--jobs", "1", *env_of(k, n)[1],
                  env={**os.environ, **env_of(k, n)[0]})


def test_shards_union_is_the_study(tmp_path):
    spec = write_spec(tmp_path, SMALL)
    whole = tmp_path / "whole"
    sweep(system(), "--spec", spec, "--output-dir", whole)
    ref = pd.read_csv(whole / "summary.csv").drop(columns="wall_time")
    assert len(ref) == 5 * 2 * 3
    slurm = lambda k, n: ({"SLURM_ARRAY_TASK_ID": str(k + 1), "SLURM_ARRAY_TASK_MIN": "1",
                           "SLURM_ARRAY_TASK_COUNT": str(n)}, [])
    k8s = lambda k, n: ({"JOB_COMPLETION_INDEX": str(k)}, ["--shard-count", str(n)])
    for n, how in [(1, None), (2, None), (3, slurm), (7, None), (30, k8s)]:
        out = tmp_path / f"n{n}"
        run_shards(tmp_path, spec, n, out, how)
        parts = [pd.read_csv(out / f"shard-{k}-of-{n}" / "summary.csv") for k in range(n)]
        indices = sorted(i for p in parts for i in p["index"])
        assert indices == list(range(30)), n
        m = sweep(system(), "--spec", spec, "--merge", out)
        assert f"merged {n} shards: 30 cases" in m.stdout
        merged = pd.read_csv(out / "summary.csv").drop(columns="wall_time")
        pd.testing.assert_frame_equal(merged, ref, check_exact=True)
        assert len(pd.read_parquet(out / "summary.parquet")) == 30
    # a shard twice, or one missing: refused with the cases named
    out = tmp_path / "n2"
    shutil.copytree(out / "shard-0-of-2", out / "shard-0-of-2-copy")
    p = sweep(system(), "--spec", spec, "--merge", out, check=False)
    assert p.returncode == 1 and "more than one shard: 0, 2, 4" in p.stderr, p.stderr
    shutil.rmtree(out / "shard-0-of-2-copy")
    shutil.rmtree(out / "shard-1-of-2")
    p = sweep(system(), "--spec", spec, "--merge", out, check=False)
    assert p.returncode == 1 and "missing from the shards: 1, 3, 5" in p.stderr, p.stderr


def test_k8s_manifest_is_a_valid_job(tmp_path):
    spec = write_spec(tmp_path, SMALL)
    # the paths in the manifest are as given (relative to the volume): emit beside the system
    shutil.copy(system(), tmp_path / "exp2_vibration.ssp")
    p = sweep("exp2_vibration.ssp", "--spec", spec.name, "--emit", "k8s", "--shard-count", "3",
              "--jobs", "2", cwd=tmp_path)
    manifest = tmp_path / "job.yaml"
    manifest.write_text(p.stdout)
    import yaml

    job = yaml.safe_load(p.stdout)
    assert job["kind"] == "Job" and job["spec"]["completionMode"] == "Indexed"
    assert job["spec"]["completions"] == 3 == job["spec"]["parallelism"]
    args = job["spec"]["template"]["spec"]["containers"][0]["args"]
    assert args[:2] == ["sweep", "exp2_vibration.ssp"] and "--shard-count" in args
    try:
        import kubernetes_validate
    except ImportError:
        pytest.skip("kubernetes-validate did not install: the Job schema check is skipped")
    # against the Job schema of a current Kubernetes release (strict: unknown fields fail)
    r = subprocess.run(
        [str(pathlib.Path(os.sys.executable).parent / "kubernetes-validate"), "--strict",
         "--kubernetes-version", "1.33", str(manifest)],
        capture_output=True, text=True, timeout=60,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    # and a broken manifest is caught by the same check (the check can fail)
    manifest.write_text(p.stdout.replace("completionMode: Indexed", "completionMode: 7"))
    r = subprocess.run(
        [str(pathlib.Path(os.sys.executable).parent / "kubernetes-validate"), "--strict",
         "--kubernetes-version", "1.33", str(manifest)],
        capture_output=True, text=True, timeout=60,
    )
    assert r.returncode != 0


def test_plot_a_summary(tmp_path):
    spec = write_spec(tmp_path, SMALL)
    out = tmp_path / "out"
    sweep(system(), "--spec", spec, "--output-dir", out)
    plot = lambda *a: subprocess.run([str(cosim_path()), "plot", str(out / "summary.csv"), *map(str, a)],
                                     capture_output=True, text=True, timeout=60)
    for args, says in [
        (["--x", "under.c", "--y", "xmax", "--group", "under.m", "-o", tmp_path / "f.png"], "xmax against under.c, 30 cases"),
        (["--x", "xmax", "--y", "omax", "--pareto", "-o", tmp_path / "p.svg"], "omax against xmax"),
        (["--hist", "xmax", "--bins", "8", "-o", tmp_path / "h.png"], "a histogram of xmax"),
    ]:
        r = plot(*args)
        assert r.returncode == 0 and says in r.stdout, r.stderr
    assert (tmp_path / "f.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "h.png").stat().st_size > 5000
    # the Pareto front of the scatter is drawn as a path in the SVG
    assert "Pareto front" in (tmp_path / "p.svg").read_text()
    r = plot("--x", "under.c", "--y", "nope", "-o", tmp_path / "x.png")
    assert r.returncode == 1 and r.stderr.startswith("error: --y nope: no such column")


STUDIES = ROOT / "systems" / "studies"


@pytest.mark.parametrize(
    "study, cases",
    [("exp2_damping", 40), ("exp4_mass_surface", 36), ("exp5_iso_seeds", 200), ("exp10_lqr", 81), ("exp9_rollover", 11)],
)
def test_lab_studies_resolve(study, cases):
    # every value of every case is checked against the system when the study is opened
    p = sweep("--spec", STUDIES / f"{study}.toml", "--list")
    assert len(listed(p.stdout)) == cases


def test_exp2_settling_is_shortest_near_critical_damping(tmp_path):
    """The 2 % settling time of a second-order system is shortest at a damping ratio of about
    0.7-0.8 (a textbook property of the step response), and the peak falls as c rises."""
    out = tmp_path / "exp2"
    sweep("--spec", STUDIES / "exp2_damping.toml", "--output-dir", out)
    s = pd.read_csv(out / "summary.csv")
    c_crit = 2 * np.sqrt(26519 * 450)
    best = s.loc[s["settling_time"].idxmin(), "under.c"]
    assert 0.6 < best / c_crit < 1.0, best / c_crit
    assert (np.diff(s["peak_x"]) < 0).all()


def test_interrupted_study_keeps_whole_rows_and_resumes(tmp_path):
    import signal
    import time

    ssp = ROOT / "systems" / "exp5_road_iso8608.ssp"
    spec = write_spec(tmp_path, '[seeds]\n"road.seed" = 40\n[metrics]\nrms = { of = "car.acc_s", stat = "rms" }\n')
    out = tmp_path / "out"
    p = subprocess.Popen([str(cosim_path()), "sweep", str(ssp), "--spec", str(spec), "--output-dir", str(out),
                          "--jobs", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # stop it once some cases are written, before all are
    deadline = time.time() + 60
    while time.time() < deadline:
        f = out / "summary.csv"
        if f.exists() and f.read_text().count("\n") >= 4:
            break
        time.sleep(0.02)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert err.startswith("error: interrupted by SIGINT") and "--resume" in err, err
    rows = pd.read_csv(out / "summary.csv")
    assert 3 <= len(rows) < 40 and (rows["status"] == "ok").all()
    done = len(rows)
    again = sweep(ssp, "--spec", spec, "--output-dir", out, "--resume")
    assert f"{done} already done" in again.stdout and f"ran {40 - done} " in again.stdout, again.stdout
    full = pd.read_csv(out / "summary.csv")
    assert list(full["index"]) == list(range(40))
    # the rows written before the interruption are the ones kept
    kept = full.set_index("index").loc[rows["index"]]
    assert list(kept["rms"]) == list(rows["rms"])


BRAKING = ROOT / "systems" / "exp7_braking_oval.ssp"


def test_testrun_summary_quantities_join_the_study(tmp_path):
    """A study over a TestRun (exp7: braking from 25 m/s on the oval's straight) gets the
    system's summary quantities as columns without declaring them: each case's stopping
    distance, mean deceleration and max ay equal those its `cosim run` writes to
    <output>.summary.csv, and the stopping distance grows as the friction falls."""
    if not BRAKING.is_file():
        pytest.fail(f"{BRAKING} missing: build the lab systems with scripts/build.sh", pytrace=False)
    spec = write_spec(
        tmp_path,
        """
name = "braking"
[grid]
"car.surface" = ["DryTarmac", "WetTarmac"]
[metrics]
v_top = { of = "car.Car.v", stat = "max" }
""",
    )
    out = tmp_path / "out"
    p = sweep(BRAKING, "--spec", spec, "--output-dir", out, "--jobs", "2")
    assert "2 ok" in p.stdout, p.stdout
    s = pd.read_csv(out / "summary.csv")
    quantities = ["stopping_distance", "mean_deceleration", "max_ay"]
    assert list(s.columns) == [
        "index", "car.surface", "v_top", *quantities, "status", "message", "wall_time"
    ]
    assert list(pd.read_parquet(out / "summary.parquet").columns) == list(s.columns)
    for i, argv in listed(sweep(BRAKING, "--spec", spec, "--output-dir", out, "--list").stdout):
        alone = tmp_path / f"alone-{i}.csv"
        argv[argv.index("--output") + 1] = str(alone)
        r = subprocess.run([str(cosim_path()), *argv[1:]], capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        ref = pd.read_csv(alone.with_suffix(".summary.csv")).set_index("quantity")["value"]
        for q in quantities:
            assert s[q][i] == ref[q], (i, q, s[q][i], ref[q])
    dry, wet = s.iloc[0], s.iloc[1]
    g = 9.80665
    # the mean deceleration is bounded by the tyre's peak friction (D = 1 dry, 0.82 wet) and
    # reaches most of it under full braking; the distance is about v0^2 / (2 a)
    for row, d in ((dry, 1.0), (wet, 0.82)):
        assert 0.75 * d * g < row["mean_deceleration"] <= 1.02 * d * g, row
        assert row["v_top"] == pytest.approx(25.0, rel=0.02)
        assert row["stopping_distance"] == pytest.approx(
            row["v_top"] ** 2 / (2 * row["mean_deceleration"]), rel=0.1
        )
    assert wet["stopping_distance"] > 1.1 * dry["stopping_distance"]
    # a spec can leave them out
    spec2 = write_spec(
        tmp_path, spec.read_text().replace('name = "braking"', "summary = false"), name="no.toml"
    )
    sweep(BRAKING, "--spec", spec2, "--output-dir", tmp_path / "out2", "--jobs", "1")
    s2 = pd.read_csv(tmp_path / "out2" / "summary.csv")
    assert "stopping_distance" not in s2.columns and s2["v_top"].equals(s["v_top"])


def test_isolate_a_crashing_fmu_fails_its_case_only(tmp_path):
    """--isolate: every case's FMUs in server processes. A case whose FMU segfaults or aborts
    is failed with the crash's line and the study goes on; the other cases equal their `cosim
    run` lines (which isolate too). Without --isolate the crash ends the study, whole rows
    kept."""
    from cosim_helpers import Comp, make_ssp
    from hostile_fmus import BEHAVIOUR, build_hostile_fmu

    (tmp_path / "fmu").mkdir()
    hostile = build_hostile_fmu(tmp_path / "fmu")
    ssp = make_ssp(tmp_path / "hostile.ssp", [Comp("h", hostile, [("y", "output", "Real")],
                                                  params={"trigger": 0.5})])
    b = BEHAVIOUR
    spec = write_spec(
        tmp_path,
        f"""
keep_csv = true
[run]
stop_time = 1.0
step_size = 0.01
[grid]
"h.behaviour" = [{b["none"]}, {b["segfault"]}, {b["none"]}, {b["abort"]}, {b["none"]}]
[metrics]
yfinal = {{ of = "h.y", stat = "final" }}
""",
    )
    out = tmp_path / "out"
    p = sweep(ssp, "--spec", spec, "--output-dir", out, "--isolate", "--jobs", "2")
    assert "3 ok, 2 failed" in p.stdout, p.stdout
    s = pd.read_csv(out / "summary.csv")
    assert list(s["status"]) == ["ok", "failed", "ok", "failed", "ok"]
    assert s["message"][1].startswith("h: the FMU crashed in fmi2DoStep (signal 11 SIGSEGV) at t = 0.5"), s["message"][1]
    assert "signal 6 SIGABRT" in s["message"][3], s["message"][3]
    assert list(s["yfinal"][[0, 2, 4]]) == [1.0, 1.0, 1.0]  # y = t
    assert s["yfinal"][[1, 3]].isna().all()
    for i, argv in listed(sweep(ssp, "--spec", spec, "--output-dir", out, "--isolate", "--list").stdout):
        assert "--isolate" in argv
        if i in (0, 4):
            alone = tmp_path / f"alone-{i}.csv"
            argv[argv.index("--output") + 1] = str(alone)
            subprocess.run([str(cosim_path()), *argv[1:]], check=True, capture_output=True, timeout=60)
            assert (out / "cases" / f"case-{i}.csv").read_bytes() == alone.read_bytes()
    # in process, the segfault ends the study with one line; the file keeps whole rows (the
    # first case's, when it was written before the worker crashed in the second)
    p = sweep(ssp, "--spec", spec, "--output-dir", tmp_path / "inproc", "--jobs", "1", check=False)
    assert p.returncode == 1, p
    errors = [line for line in p.stderr.splitlines() if line.startswith("error:")]
    assert len(errors) == 1 and "SIGSEGV" in errors[0], p.stderr
    rows = pd.read_csv(tmp_path / "inproc" / "summary.csv")
    assert set(rows["index"]) <= {0} and (rows["status"] == "ok").all()
    # a hang: the call times out, its server is killed, the case fails and the next one runs
    hang = write_spec(tmp_path, spec.read_text().replace(
        f'[{b["none"]}, {b["segfault"]}, {b["none"]}, {b["abort"]}, {b["none"]}]',
        f'[{b["hang"]}, {b["none"]}]'), name="hang.toml")
    p = sweep(ssp, "--spec", hang, "--output-dir", tmp_path / "hang", "--isolate", "--call-timeout", "1",
              "--jobs", "1")
    s = pd.read_csv(tmp_path / "hang" / "summary.csv")
    assert list(s["status"]) == ["failed", "ok"], s
    assert "fmi2DoStep" in s["message"][0] and "1 s" in s["message"][0], s["message"][0]
    assert s["yfinal"][1] == 1.0
