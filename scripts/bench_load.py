"""Benchmark: loading a large system is linear in the document, however it is laid out.

Generates an SSD of N Gain components chained u <- y (a connector pair and a connection
each), written once with one element per line and once on a single line (as machine-written
SSDs often are), and times `cosim info` on each (parse, resolve, describe; the FMU is opened
once), best of RUNS interleaved runs. A one-line SSD of 2000 components must load in under
0.5 s (issue 10); the two layouts should cost about the same.

usage: python scripts/bench_load.py [N...]   (after scripts/build.sh; run via scripts/bench.sh)
"""

import pathlib
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
COSIM = pathlib.Path(__import__("os").environ.get("COSIM", ROOT / "target" / "release" / "cosim"))
GAIN = ROOT / "target" / "fmus" / "Gain.fmu"
RUNS = 5


def ssd(n: int, sep: str) -> str:
    parts = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"'
        ' xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="chain" version="1.0">',
        '<ssd:System name="chain">',
        "<ssd:Elements>",
    ]
    for i in range(n):
        parts += [
            f'<ssd:Component name="g{i}" source="Gain.fmu">',
            "<ssd:Connectors>",
            '<ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>',
            '<ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>',
            "</ssd:Connectors>",
            "</ssd:Component>",
        ]
    parts += ["</ssd:Elements>", "<ssd:Connections>"]
    for i in range(1, n):
        parts.append(
            f'<ssd:Connection startElement="g{i - 1}" startConnector="y" endElement="g{i}" endConnector="u"/>'
        )
    parts += ["</ssd:Connections>", "</ssd:System>", "</ssd:SystemStructureDescription>"]
    return sep.join(parts) + "\n"


def load_time(path: pathlib.Path) -> tuple[float, float]:
    """(wall, CPU) seconds of `cosim info PATH`; CPU (user + system) is what a loaded shared
    machine does not inflate."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([COSIM, "info", path], check=True, capture_output=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main() -> None:
    sizes = [int(a) for a in sys.argv[1:]] or [1000, 2000, 4000]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        shutil.copy(GAIN, tmp / "Gain.fmu")
        print("loading an SSD of N chained Gain components (`cosim info`), best of "
              f"{RUNS} interleaved runs, seconds: wall clock (CPU)")
        print()
        print("| components | one element per line | one line | one line / per line (CPU) |")
        print("|---|---|---|---|")
        for n in sizes:
            files = {}
            for layout, sep in (("lines", "\n"), ("one", "")):
                f = tmp / f"chain_{n}_{layout}.ssd"
                f.write_text(ssd(n, sep))
                files[layout] = f
            wall = {k: float("inf") for k in files}
            cpu = {k: float("inf") for k in files}
            for _ in range(RUNS):
                for k, f in files.items():
                    w, c = load_time(f)
                    wall[k], cpu[k] = min(wall[k], w), min(cpu[k], c)
            ratio = cpu["one"] / cpu["lines"] if cpu["lines"] > 0 else float("nan")
            print(f"| {n} | {wall['lines']:.3f} ({cpu['lines']:.3f}) | {wall['one']:.3f} ({cpu['one']:.3f}) | "
                  f"{ratio:.2f} |")


if __name__ == "__main__":
    main()
