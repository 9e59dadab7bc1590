"""ahc: active heave compensation of offshore draw-works — model, simulation and design.

The functions run the same pipelines as the ``ahc`` command line and return its documents as
dicts (and time series as numpy arrays): ``simulate``, ``static``, ``size``, ``optimize``,
``optimize_families``, ``operability``, ``lift``, ``plan``, ``tune``, ``study``, ``export_fmu``,
``default_config``; ``help(ahc.simulate)`` says what each takes, in which units, and returns. Bad input raises :class:`BadInput` (a
``ValueError`` with ``.key``, ``.value``, ``.allowed``); a failed run raises
:class:`SolverFailed` (a ``RuntimeError`` with ``.t`` and ``.reason``); Ctrl-C stops a long
call at once. In a notebook, long calls show a progress bar and results show as tables.

Optional extras: ``pip install 'ahc[pandas]'`` for ``Result.to_pandas()``, ``'ahc[plot]'``
for ``Result.plot()``. The model is described in docs/model.md, the seas in docs/seas.md.
"""

from ._ahc import (
    BadInput,
    Result,
    SolverFailed,
    __version__,
    default_config,
    export_fmu,
    lift,
    plan,
    operability,
    optimize,
    optimize_families,
    simulate,
    size,
    static,
    study,
    tune,
)
from ._result import Summary

__all__ = [
    "BadInput",
    "Result",
    "SolverFailed",
    "Summary",
    "__version__",
    "default_config",
    "export_fmu",
    "lift",
    "plan",
    "operability",
    "optimize",
    "optimize_families",
    "simulate",
    "size",
    "static",
    "study",
    "tune",
]
