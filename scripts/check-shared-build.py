#!/usr/bin/env python3
"""Check that the Python extension's build reuses what the cosim CLI's build compiled.

scripts/build.sh runs `cargo build --release -p cosim-cli`, then maturin builds the extension
(`-p vdcosim-python`) in the same target/. Cargo turns on the features of a dependency that
the packages of *one* invocation ask for, so when the two ask for different features of a
shared crate (bytemuck, flate2, syn...), that crate and everything above it (the cosim
library, arrow, parquet, diffsol, faer, nalgebra) is compiled a second time: minutes of CI.
python/Cargo.toml and master/cli/Cargo.toml list the crates whose features they align; after
a dependency change this script names the packages that differ again.

It compares cargo's unit graphs (`--unit-graph`, an unstable option of cargo: read with
RUSTC_BOOTSTRAP=1, as scripts/fuzz.sh does for cargo-fuzz; nothing is compiled). A unit is
the same when its package, target, mode, features, profile and dependencies are: then cargo
gives it the same hash and compiles it once. Exit status 1 when a shared package differs
(0, with a note, when cargo cannot print unit graphs).
"""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
FIRST, SECOND = "cosim-cli", "vdcosim-python"


def unit_signatures(package: str) -> dict[str, set[str]]:
    """package id -> signatures of its units in `cargo build --release -p package`."""
    # a target directory of its own: nothing is built, and a build running in target/ (whose
    # lock cargo would wait for) does not hold this up
    with tempfile.TemporaryDirectory() as scratch:
        out = subprocess.run(
            ["cargo", "build", "--release", "--locked", "-p", package, "--unit-graph", "-Z", "unstable-options"],
            cwd=ROOT, capture_output=True, text=True,
            env={**os.environ, "RUSTC_BOOTSTRAP": "1", "CARGO_TARGET_DIR": scratch})
    if out.returncode != 0:
        # an unstable option: should a later cargo drop it, say so rather than fail the suite
        print(f"check-shared-build: skipped (cargo --unit-graph for {package} failed):\n{out.stderr}", file=sys.stderr)
        sys.exit(0)
    units = json.loads(out.stdout)["units"]
    memo: dict[int, str] = {}

    def signature(i: int) -> str:
        if i not in memo:
            u = units[i]
            deps = sorted(signature(d["index"]) for d in u["dependencies"])
            memo[i] = json.dumps([u["pkg_id"], u["target"]["name"], u["target"]["kind"], u["mode"], u["features"],
                                  u["platform"], u["profile"], deps], sort_keys=True)
        return memo[i]

    sigs: dict[str, set[str]] = {}
    for i, u in enumerate(units):
        sigs.setdefault(u["pkg_id"], set()).add(signature(i))
    return sigs


def name(pkg_id: str, sigs: set[str]) -> str:
    """`name@version` of a package id (that of a workspace member may carry only the version:
    then the name of its target, the library's)."""
    tail = pkg_id.rpartition("#")[2]
    return tail if "@" in tail else f"{min(json.loads(s)[1] for s in sigs)}@{tail}"


def features(sig: str) -> str:
    return ",".join(json.loads(sig)[4]) or "(none)"


def main() -> int:
    a, b = unit_signatures(FIRST), unit_signatures(SECOND)
    shared = sorted(set(a) & set(b))
    differ = [p for p in shared if not (a[p] & b[p])]
    if not differ:
        print(f"check-shared-build: {SECOND} reuses all {len(shared)} packages it shares with {FIRST}")
        return 0
    print(f"error: {len(differ)} of the {len(shared)} packages {FIRST} and {SECOND} share would be compiled "
          f"twice by scripts/build.sh (different features); align them in python/Cargo.toml and "
          f"master/cli/Cargo.toml:", file=sys.stderr)
    for p in differ:
        fa = sorted({features(s) for s in a[p]})
        fb = sorted({features(s) for s in b[p]})
        note = f"features {FIRST}: {' | '.join(fa)}; {SECOND}: {' | '.join(fb)}" if fa != fb else "a dependency differs"
        print(f"  {name(p, a[p])}: {note}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
