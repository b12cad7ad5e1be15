"""Scenario sweeps: ``impctl sweep``'s engine from Python, on this machine's threads or on a Dask
distributed cluster (docs/sweeps.md).

The grid's points are numbered row-major (the last axis fastest); a point's rows depend on its
index alone, so any split of the points over threads, processes or machines gives the same rows,
byte for byte, as ``impctl sweep`` writes them.
"""
from __future__ import annotations

import io
from dataclasses import dataclass
from typing import List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _impctl

Grid = Union[Mapping[str, Tuple[float, float, int]], Sequence[str]]


def _grid_texts(grid: Grid) -> List[str]:
    if isinstance(grid, Mapping):
        return [f"{k}={float(a)!r}:{float(b)!r}:{int(n)}" for k, (a, b, n) in grid.items()]
    return [str(g) for g in grid]


@dataclass
class SweepTable:
    """The rows of a sweep: one per point and method, as ``impctl sweep --csv`` writes them."""
    signature: str   #: the "# impctl sweep: ..." line
    header: str      #: the column names, comma-separated
    rows: List[str]  #: the CSV lines, in point order

    @property
    def columns(self) -> List[str]:
        return self.header.split(",")

    def csv(self) -> str:
        """The file impctl sweep writes (signature, header, rows)."""
        return self.signature + "\n" + self.header + "\n" + "".join(r + "\n" for r in self.rows)

    def column(self, name: str) -> np.ndarray:
        """One column as numbers (NaN where a row has none) or, for status, method and fault, text."""
        import csv
        i = self.columns.index(name)
        values = [r[i] for r in csv.reader(io.StringIO("\n".join(self.rows)))]
        if name in ("status", "method", "fault"):
            return np.array(values, dtype=object)
        return np.array([float(v) if v else np.nan for v in values])


def _sweep_chunk(scenario: str, sets: List[str], grid: List[str], controller: str, plant: str,
                 first: int, last: int, points: str = "") -> List[str]:
    """One task of a distributed sweep: points [first, last) by the C++ engine on one thread."""
    from impctl import _impctl as engine  # imported on the worker
    return [r.rstrip("\n") for r in engine.sweep_rows(scenario, sets, grid, controller, plant, first, last, 1,
                                                        points)]


def sweep_scenarios(scenario: str, grid: Optional[Grid] = None, controller: str = "all",
                    set: Optional[Mapping[str, object]] = None, plant: str = "builtin", client=None,
                    points_per_task: Optional[int] = None, jobs: int = 0, points: Optional[str] = None) -> SweepTable:
    """A contact scenario over a grid of its keys, every method: ``impctl sweep`` from Python.

    Args:
        scenario: a scenario file (``configs/paper-2d-nominal.yaml``, ``configs/panda-wall.yaml``);
            relative paths, in it and of it, are the working directory's (on a cluster: every
            worker's, so run them where the same paths hold, e.g. a shared file system).
        grid: ``{"controller_model.end_mass": (2, 8, 50), "wall.stiffness": (2e4, 2e5, 50)}`` or
            ``["controller_model.end_mass=2:8:50", ...]``; any numeric scenario key.
        points: instead of a grid, a points file (``impctl sweep --points``: a YAML list of
            variants, each a mapping of scenario keys to values with an optional label); the
            workers of a cluster read it at the same path.
        controller: ``"db"``, ``"pb"``, ``"im"`` or ``"all"``.
        set: fixed overrides for every point.
        plant: ``"builtin"`` or ``"mujoco"``.
        client: a ``dask.distributed.Client``: the points are split into tasks of
            ``points_per_task`` consecutive points (default: four tasks per worker thread), each
            computed by the C++ engine on a worker, and gathered in order. None: this process, on
            ``jobs`` threads (0: every core).

    Returns:
        A :class:`SweepTable` whose rows equal ``impctl sweep``'s, byte for byte.
    """
    from . import _call, _sets
    sets = _sets(set)
    texts = _grid_texts(grid) if grid is not None else []
    points = str(points) if points is not None else ""
    info = _call(_impctl.sweep_info, str(scenario), sets, texts, controller, plant, points)
    count = int(info["points"])
    if client is None:
        if not jobs:
            import os
            jobs = os.cpu_count() or 1
        rows = [r.rstrip("\n") for r in _call(_impctl.sweep_rows, str(scenario), sets, texts, controller, plant, 0,
                                                   count, int(jobs), points)]
    else:
        if points_per_task is None:
            threads = sum(client.nthreads().values()) or 1
            points_per_task = max(1, -(-count // (4 * threads)))
        bounds = [(a, min(count, a + points_per_task)) for a in range(0, count, points_per_task)]
        futures = client.map(_sweep_chunk, [str(scenario)] * len(bounds), [sets] * len(bounds),
                             [texts] * len(bounds), [controller] * len(bounds), [plant] * len(bounds),
                             [a for a, _ in bounds], [b for _, b in bounds], [points] * len(bounds), pure=False)
        rows = [r for chunk in client.gather(futures) for r in chunk]
    return SweepTable(signature=info["signature"].rstrip("\n"), header=info["header"].rstrip("\n"), rows=rows)
