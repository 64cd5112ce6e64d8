"""`cosim sweep` on a real Slurm cluster: a one-node cluster (scripts/slurm-local.sh: Debian's
slurmctld, slurmd and munge, started without systemd) runs the emitted `sbatch --array`
script; the merged shards must equal the study run locally in one go."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import tempfile

import pandas as pd
import pytest

from cosim_helpers import ROOT
from test_sweep import SMALL, sweep, system, write_spec

SCRIPT = ROOT / "scripts" / "slurm-local.sh"


@pytest.fixture(scope="module")
def slurm():
    if os.geteuid() != 0:
        pytest.skip("the one-node Slurm cluster needs root (daemons, apt-get): not root here")
    # not under pytest's tmp_path: munged runs as the munge user, who must reach its directory
    d = pathlib.Path(tempfile.mkdtemp(prefix="cosim-slurm-"))
    p = subprocess.run(["bash", str(SCRIPT), "start", str(d)], capture_output=True, text=True, timeout=600)
    try:
        assert p.returncode == 0, f"the Slurm cluster did not come up:\n{p.stderr}"
        yield {**os.environ, "SLURM_CONF": str(d / "slurm.conf")}
    finally:
        subprocess.run(["bash", str(SCRIPT), "stop", str(d)], timeout=60)
        shutil.rmtree(d, ignore_errors=True)


def test_slurm_job_array_equals_the_local_study(tmp_path, slurm):
    spec = write_spec(tmp_path, SMALL)
    local = tmp_path / "local"
    sweep(system(), "--spec", spec, "--output-dir", local)
    out = tmp_path / "cluster"
    script = tmp_path / "study.sbatch"
    script.write_text(
        sweep(system(), "--spec", spec, "--output-dir", out, "--emit", "slurm", "--shard-count", "3").stdout
    )
    assert "#SBATCH --array=0-2" in script.read_text()
    r = subprocess.run(["sbatch", "--wait", str(script)], capture_output=True, text=True, env=slurm, timeout=120)
    logs = "".join(p.read_text() for p in sorted(out.glob("slurm-*.out")))
    assert r.returncode == 0, r.stdout + r.stderr + logs
    # each array task ran its own shard, with the shard taken from SLURM_ARRAY_TASK_ID/COUNT
    assert sorted(p.name for p in out.glob("shard-*")) == [f"shard-{k}-of-3" for k in range(3)], logs
    m = sweep(system(), "--spec", spec, "--merge", out)
    assert "merged 3 shards: 30 cases" in m.stdout
    merged = pd.read_csv(out / "summary.csv").drop(columns="wall_time")
    ref = pd.read_csv(local / "summary.csv").drop(columns="wall_time")
    pd.testing.assert_frame_equal(merged, ref, check_exact=True)
