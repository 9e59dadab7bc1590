"""Type stubs of the ahc module (the extension ahc._ahc)."""

from os import PathLike
from typing import Any, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

Config = Union[str, "PathLike[str]", Mapping[str, Any], None]
"""A config: a path to a TOML file, TOML text, or a dict of tables (``{"heave": {"amplitude_m": 2}}``)."""
Set = Union[Mapping[str, Any], Sequence[str], None]
"""Overrides after the config: ``{"heave.amplitude_m": 2}`` or ``["heave.amplitude_m=2"]``."""
Sheaves = Union[int, Sequence[int], None]

class BadInput(ValueError):
    """Bad input: which key, the value given, and what is allowed."""

    key: str
    value: Any
    allowed: Any

class SolverFailed(RuntimeError):
    """The solver failed at simulated time ``t`` [s] for ``reason``."""

    t: float
    reason: str

class Result:
    """One simulated run."""

    @property
    def summary(self) -> dict[str, Any]:
        """The run's summary: the keys of ``summary.json``."""
    @property
    def timeseries(self) -> dict[str, npt.NDArray[np.float64]]:
        """The columns of ``timeseries.csv`` as float arrays, SI units in the names."""
    @property
    def manifest(self) -> dict[str, Any]:
        """The CLI's manifest.json without output hashes: version, the call, config, overrides, catalogue entries, seeds."""
    def to_pandas(self) -> Any:
        """The time series as a pandas DataFrame (needs pandas)."""

def simulate(
    scenario: str,
    sheaves: int | None = None,
    config: Config = None,
    set: Set = None,
    duration: float | None = None,
    command: float | None = None,
    catalog: "str | PathLike[str] | None" = None,
) -> Result:
    """Simulate ``"static-hold"``, ``"drive-step"``, ``"heave"`` (LC1) or ``"landing"`` (LC2)."""

def static(sheaves: Sheaves = None, config: Config = None, set: Set = None) -> list[dict[str, Any]]:
    """Static dimensioning per sheave count (paper §3.1, Table 3)."""

def size(
    sheaves: Sheaves = None,
    config: Config = None,
    set: Set = None,
    catalog: "str | PathLike[str] | None" = None,
) -> list[dict[str, Any]]:
    """Hydraulic sizing per sheave count (paper §4.1); ``{"sheaves", "error"}`` where none fits."""

def optimize(
    sheaves: Sheaves = None,
    config: Config = None,
    set: Set = None,
    catalog: "str | PathLike[str] | None" = None,
    space: bool = False,
    sampled: bool = False,
) -> dict[str, Any]:
    """Design optimization (paper §6.2): the document of ``optimize.json``."""

def operability(
    sheaves: int | None = None,
    config: Config = None,
    set: Set = None,
    catalog: "str | PathLike[str] | None" = None,
    hs: "list[float] | None" = None,
    tp: "list[float] | None" = None,
    duration: float | None = None,
    scatter: "str | PathLike[str] | None" = None,
    sampled: bool = False,
) -> dict[str, Any]:
    """Operability (docs/seas.md §9): each (Hs, Tp) cell a load-case-3 run of ``duration`` s
    (default ``load_cases.sea_duration_s``); the document of ``operability.json``."""

def study(
    sheaves: Sheaves = None,
    config: Config = None,
    set: Set = None,
    catalog: "str | PathLike[str] | None" = None,
    out: "str | PathLike[str] | None" = None,
) -> dict[str, Any]:
    """The whole study: static, sizing, optimization, the chosen design's LC1/LC2 summaries;
    with ``out`` also the files of ``ahc study --out`` (figures, report.html, manifest.json)."""

def default_config() -> dict[str, Any]:
    """The embedded default config (the paper's rig), every key."""
