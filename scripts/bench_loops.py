"""Benchmark: what an undeclared dependency costs. The braking TestRun
(systems/exp7_braking_oval.ssp: Vehicle <-> Driver at 1 kHz, 38.5 s simulated) as built, and
the same with the `dependencies` attributes removed from both FMUs' ModelStructure/Outputs
(as libcosim's example FMUs ship): by FMI 2.0 every output then depends on every input, the
Vehicle-Driver cycle becomes an algebraic loop, and Gauss-Seidel iterates it after every
step (outputs that do not move end it after one re-read). Also a Driver at 100 Hz (the OSP
StepSizeHint) over the 1 kHz Vehicle. Best of RUNS interleaved runs; the stepping time is
what `cosim run` reports.

usage: python scripts/bench_loops.py   (after scripts/build.sh; run via scripts/bench.sh)
"""

import pathlib
import re
import subprocess
import tempfile
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
COSIM = ROOT / "target" / "release" / "cosim"
SSP = ROOT / "systems" / "exp7_braking_oval.ssp"
RUNS = 9
SUMMARY = re.compile(r"t = ([0-9.]+).*stepping took ([0-9.]+) (ms|s)")
OSP = "http://opensimulationplatform.com/SSP/OSPAnnotations"


def strip_dependencies(fmu: pathlib.Path):
    """Rewrite the FMU without the dependencies(Kind) attributes of its outputs."""
    with zipfile.ZipFile(fmu) as z:
        members = {i.filename: z.read(i.filename) for i in z.infolist()}
    md = members["modelDescription.xml"].decode()
    outputs = re.search(r"<Outputs>.*?</Outputs>", md, re.S)
    stripped = re.sub(r'\s(dependencies|dependenciesKind)="[^"]*"', "", outputs.group(0))
    members["modelDescription.xml"] = (md[:outputs.start()] + stripped + md[outputs.end():]).encode()
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in members.items():
            z.writestr(name, data)


def run(system, out):
    p = subprocess.run([COSIM, "run", system, "--output", out, "--quiet"], check=True,
                       capture_output=True, text=True)
    m = SUMMARY.search(p.stdout)
    if not m:
        raise SystemExit(f"unexpected cosim output: {p.stdout!r}")
    return float(m.group(2)) * (1e-3 if m.group(3) == "ms" else 1.0), p.stderr


def main():
    tmp = pathlib.Path(tempfile.mkdtemp())
    systems = {}
    for name in ("declared", "undeclared", "driver100"):
        d = tmp / name
        with zipfile.ZipFile(SSP) as z:
            z.extractall(d)
        systems[name] = d
    for fmu in (systems["undeclared"] / "resources").glob("*.fmu"):
        strip_dependencies(fmu)
    ssd = systems["driver100"] / "SystemStructure.ssd"
    text = ssd.read_text()
    end = text.index("</ssd:Component>", text.index('<ssd:Component name="driver"'))
    ssd.write_text(text[:end] + '<ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">'
                   f'<osp:StepSizeHint xmlns:osp="{OSP}" value="0.01"/></ssc:Annotation>'
                   "</ssd:Annotations>" + text[end:])
    _, notice = run(systems["undeclared"], tmp / "o.csv")
    assert "algebraic loop" in notice, notice
    times = {name: [] for name in systems}
    for _ in range(RUNS):
        for name, d in systems.items():
            times[name].append(run(d, tmp / "o.csv")[0])
    labels = {
        "declared": "as built (dependencies declared: no loop)",
        "undeclared": "no dependencies declared (a loop, iterated every step)",
        "driver100": "dependencies declared, Driver at 100 Hz",
    }
    base = min(times["declared"])
    print(f"exp7_braking_oval (Vehicle <-> Driver, 1 kHz, 38.5 s), best of {RUNS} interleaved runs")
    print("| case | stepping ms | x as built |")
    print("|---|---|---|")
    for name, ts in times.items():
        print(f"| {labels[name]} | {min(ts) * 1e3:.1f} | {min(ts) / base:.2f} |")


if __name__ == "__main__":
    main()
