"""``vdcosim.plot``: a result drawn with matplotlib, with ``cosim plot``'s panel and glob
semantics: ``y`` globs drawn together in one panel, each of ``panels`` a stacked panel of
its own, else one panel per column; against ``time`` or the column ``x``."""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from ._vdcosim import SimulationError, glob_match

MAX_PANELS = 12


def _select(names: Sequence[str], pattern: str, flag: str) -> list:
    cols = [n for n in names if glob_match(pattern, n)]
    if not cols:
        raise SimulationError(f"{flag} {pattern}: matches no column (columns: {', '.join(names)})")
    return cols


def plot(
    result: np.ndarray,
    panels: Sequence[str] = (),
    y: Sequence[str] = (),
    x: Optional[str] = None,
    title: Optional[str] = None,
    units: Optional[dict] = None,
    filename: Optional[str] = None,
):
    """Draw ``result`` (a structured array of rows) and return the matplotlib Figure; with
    ``filename``, also save it there. ``units`` maps column names to units for the axes."""
    import matplotlib

    if filename is not None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    units = units or {}
    names = [n for n in result.dtype.names if n != "time"]
    if x is not None and x not in result.dtype.names:
        raise SimulationError(f"--x {x}: no such column (columns: {', '.join(result.dtype.names)})")
    layout = []  # (caption, columns)
    if y:
        cols: list = []
        for p in y:
            cols += [c for c in _select(names, p, "--y") if c not in cols]
        layout.append((", ".join(y), cols))
    for p in panels:
        cols = _select(names, p, "--panel")
        layout.append((_label(cols[0], units) if len(cols) == 1 else p, cols))
    if not layout:
        layout = [(_label(n, units), [n]) for n in names if n != x]
    if not layout:
        raise SimulationError("no columns to plot")
    if len(layout) > MAX_PANELS:
        raise SimulationError(
            f"{len(names)} columns would make {len(layout)} panels (at most {MAX_PANELS}): "
            "choose with y or panels"
        )
    fig, axes = plt.subplots(len(layout), 1, sharex=True, figsize=(10, 3 * len(layout)), squeeze=False)
    xs = result[x or "time"]
    for ax, (caption, cols) in zip(axes[:, 0], layout):
        for c in cols:
            ax.plot(xs, result[c], label=c)
        ax.set_title(caption)
        ax.grid(True)
        us = {units.get(c) for c in cols}
        if len(us) == 1 and None not in us and us != {"1"}:
            ax.set_ylabel(f"[{us.pop()}]")
        if len(cols) > 1:
            ax.legend()
    axes[-1, 0].set_xlabel("time [s]" if x is None else _label(x, units))
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    if filename is not None:
        fig.savefig(filename)
    return fig


def _label(name: str, units: dict) -> str:
    u = units.get(name)
    return f"{name} [{u}]" if u and u != "1" else name
