"""The lab's FMUs and systems, shipped inside the package (``scripts/build.sh`` packs them
into the wheel): ``vdcosim.lab.system("exp3_quarter_car")`` is the path of the packed
``.ssp``, ``vdcosim.lab.fmu("QuarterCar")`` that of the ``.fmu``."""

from __future__ import annotations

import pathlib

# filled by scripts/build.sh before the wheel is built (not in git)
DATA = pathlib.Path(__file__).resolve().parent / "data"


def _find(kind: str, name: str, ext: str) -> str:
    path = DATA / kind / f"{name}{ext}"
    if path.is_file():
        return str(path)
    there = sorted(p.stem for p in (DATA / kind).glob(f"*{ext}"))
    if not there:
        raise FileNotFoundError(
            f"this vdcosim package has no lab {kind} (build the wheel with scripts/build.sh, "
            "which packs target/fmus/*.fmu and systems/*.ssp into it)"
        )
    raise FileNotFoundError(f"no lab {kind[:-1]} {name!r} (there are: {', '.join(there)})")


def system(name: str) -> str:
    """The path of the lab system ``name`` (e.g. ``"exp7_braking_oval"``), a packed .ssp."""
    return _find("systems", name, ".ssp")


def fmu(name: str) -> str:
    """The path of the lab FMU ``name`` (its model identifier, e.g. ``"QuarterCar"``)."""
    return _find("fmus", name, ".fmu")


def systems() -> list:
    """The names of the lab systems in this package."""
    return sorted(p.stem for p in (DATA / "systems").glob("*.ssp"))


def fmus() -> list:
    """The names of the lab FMUs in this package."""
    return sorted(p.stem for p in (DATA / "fmus").glob("*.fmu"))
