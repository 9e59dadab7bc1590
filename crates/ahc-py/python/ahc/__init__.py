"""ahc: active heave compensation of offshore draw-works — model, simulation and design.

The functions run the same pipelines as the ``ahc`` command line and return its documents as
dicts (and time series as numpy arrays): ``simulate``, ``static``, ``size``, ``optimize``,
``operability``, ``study``, ``default_config``. Bad input raises :class:`BadInput` (a ``ValueError`` with
``.key``, ``.value``, ``.allowed``); a failed run raises :class:`SolverFailed` (a
``RuntimeError`` with ``.t`` and ``.reason``). The model is described in docs/model.md, the seas in docs/seas.md.
"""

from ._ahc import (
    BadInput,
    Result,
    SolverFailed,
    __version__,
    default_config,
    operability,
    optimize,
    simulate,
    size,
    static,
    study,
)

__all__ = [
    "BadInput",
    "Result",
    "SolverFailed",
    "__version__",
    "default_config",
    "operability",
    "optimize",
    "simulate",
    "size",
    "static",
    "study",
]
