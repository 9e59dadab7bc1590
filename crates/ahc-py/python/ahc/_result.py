"""Python views of ``ahc.Result`` and its summary: the pandas frame indexed by time, the
compact HTML tables a notebook shows, and the scenario's key figures with matplotlib.

pandas and matplotlib are optional (``pip install 'ahc[pandas]'``, ``'ahc[plot]'``): they are
imported only when a view needs them, with the line that installs them in the error.
"""

from __future__ import annotations

import html
import importlib
import math
from typing import Any, Optional

#: Display unit of a key by the SI suffix of its name: (suffix, unit, factor).
_UNITS = [
    ("_rad_s", "rpm", 30.0 / math.pi),
    ("_m3_s", "l/min", 60_000.0),
    ("_m_s", "m/s", 1.0),
    ("_nm", "kN m", 1e-3),
    ("_pa", "bar", 1e-5),
    ("_kg", "kg", 1.0),
    ("_mm", "mm", 1.0),
    ("_n", "kN", 1e-3),
    ("_w", "kW", 1e-3),
    ("_j", "kWh", 1.0 / 3.6e6),
    ("_m", "m", 1.0),
    ("_s", "s", 1.0),
]

#: Keys of the headline row block, in order, when a summary has them.
_HEADLINE = [
    "compensation_efficiency",
    "rms_efficiency",
    "payload_peak_to_peak_m",
    "heave_peak_to_peak_m",
    "significant_residual_m",
    "max_residual_m",
    "lowering_time_s",
    "landing_speed_m_s",
    "peak_seabed_force_n",
    "max_wire_force_n",
    "min_wire_force_n",
    "max_drum_torque_nm",
    "max_pressure_difference_pa",
    "max_valve_stroke",
    "max_motor_speed_rad_s",
    "cavitation_time_s",
]


def require(module: str, extra: str, what: str) -> Any:
    """``import module``, or a ModuleNotFoundError that says how to install it."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as e:
        raise ModuleNotFoundError(
            f"{what} needs {module}: pip install 'ahc[{extra}]' (or pip install {module})", name=module
        ) from e


def quantity(key: str, value: Any) -> str:
    """``value`` of ``key`` in its display unit: ``"18.3 kN"``, ``"99.72 %"``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return html.escape(str(value))
    if not math.isfinite(value):
        return "–"
    if "efficiency" in key or key in ("max_valve_stroke", "min_tension_ratio"):
        return f"{100.0 * value:.2f} %"
    for suffix, unit, factor in _UNITS:
        if key.endswith(suffix):
            return f"{value * factor:.4g} {unit}"
    return f"{value:.4g}"


def _row(cells: list[str], head: bool = False) -> str:
    tag = "th" if head else "td"
    return "<tr>" + "".join(f'<{tag} style="text-align:left;padding:1px 8px">{c}</{tag}>' for c in cells) + "</tr>"


def summary_html(summary: dict) -> str:
    """The headline numbers and every requirement (✓ / ✗) of a summary as two small tables."""
    rows = [_row([html.escape(k), quantity(k, summary[k])]) for k in _HEADLINE if k in summary and summary[k] is not None]
    out = []
    if rows:
        out.append('<table style="display:inline-block;vertical-align:top;margin-right:1.5em">' + "".join(rows) + "</table>")
    reqs = summary.get("requirements") or {}
    if reqs:
        body = [_row(["requirement", "value", "limit", ""], head=True)]
        for k, r in reqs.items():
            verdict = '<span style="color:#1a7f37">✓</span>' if r.get("pass") else '<b style="color:#cf222e">✗</b>'
            body.append(_row([html.escape(k), quantity(k, r.get("value")), quantity(k, r.get("limit")), verdict]))
        out.append('<table style="display:inline-block;vertical-align:top">' + "".join(body) + "</table>")
    return "<div>" + "".join(out) + "</div>"


class Summary(dict):
    """A run's summary: the keys of ``summary.json`` (a dict), shown as a table in a notebook."""

    def _repr_html_(self) -> str:
        return summary_html(self)


def result_html(result: Any) -> str:
    """The notebook view of a Result: what ran, its size, and its summary's tables."""
    s = result.summary
    n = len(result.timeseries.get("t_s", []))
    head = (
        f"<b>ahc.Result</b> {html.escape(result.scenario)} — {s.get('sheaves', '?')} sheaves, "
        f"{quantity('duration_s', s.get('duration_s', float('nan')))}, {n} samples × {len(result.columns)} columns"
    )
    failed = [k for k, r in (s.get("requirements") or {}).items() if not r.get("pass")]
    verdict = (
        f' — <b style="color:#cf222e">fails {html.escape(", ".join(failed))}</b>'
        if failed
        else (' — <span style="color:#1a7f37">all requirements pass</span>' if s.get("requirements") else "")
    )
    return f"<div>{head}{verdict}</div>" + summary_html(s)


def to_pandas(result: Any) -> Any:
    """The time series as a DataFrame indexed by ``t_s`` [s]."""
    pandas = require("pandas", "pandas", "Result.to_pandas()")
    frame = pandas.DataFrame(result.timeseries, columns=result.columns)
    return frame.set_index("t_s")


def plot(result: Any, figsize: Optional[tuple] = None) -> Any:
    """The scenario's key figures on a 2 × 2 grid (see ``Result.plot``)."""
    require("matplotlib", "plot", "Result.plot()")
    import matplotlib.pyplot as plt

    ts, s = result.timeseries, result.summary
    t = ts["t_s"]
    fig, axes = plt.subplots(2, 2, figsize=figsize or (11, 7.5), sharex=True, layout="constrained")
    title = f"{result.scenario}, {s.get('sheaves', '?')} sheaves"
    fig.suptitle(title)

    ax = axes[0][0]
    # The heave wide and pale underneath, so the payload drawn on it never hides it.
    ax.plot(t, ts["heave_m"], color="0.6", lw=4, alpha=0.5, label="rig heave z")
    ax.plot(t, ts["payload_m"], color="C0", lw=1.2, label="payload x")
    if "payload_ref_m" in ts:
        ax.plot(t, ts["payload_ref_m"], color="C2", lw=1, ls="--", label="payload reference")
    ax.set_ylabel("position [m]")
    ax.legend(loc="best", fontsize=8)

    ax = axes[0][1]
    if result.scenario == "landing":
        ax.plot(t, ts["seabed_force_n"] / 1e3, color="C5", label="seabed force")
        ax.set_ylabel("seabed force [kN]")
    elif "payload_ref_m" in ts:
        ax.plot(t, (ts["payload_m"] - ts["payload_ref_m"]) * 1e3, color="C0", label="x − x_ref")
        ax.set_ylabel("residual [mm]")
    else:
        ax.plot(t, ts["drum_torque_nm"] / 1e3, color="C0", label="drum torque")
        ax.set_ylabel("drum torque [kN m]")
    ax.legend(loc="best", fontsize=8)

    ax = axes[1][0]
    wires = [c for c in result.columns if c.startswith("wire_tension_top_")]
    for j, c in enumerate(wires):
        name = "lead line" if j == 0 else ("dead line" if j == len(wires) - 1 else f"fall {j}")
        ax.plot(t, ts[c] / 1e3, lw=0.9, label=name)
    ax.set_ylabel("wire force [kN]")
    ax.set_xlabel("time [s]")
    ax.legend(loc="best", fontsize=7, ncol=2)

    ax = axes[1][1]
    if "valve_stroke" in ts:
        ax.plot(t, ts["valve_stroke"] * 100, color="C0", lw=1, label="valve stroke")
        ax.plot(t, ts["valve_command"] * 100, color="C1", lw=0.8, ls="--", label="command")
        ax.set_ylabel("valve [%]")
        ax.legend(loc="upper left", fontsize=8)
        ax2 = ax.twinx()
        ax2.plot(t, (ts["pressure_a_pa"] - ts["pressure_b_pa"]) / 1e5, color="C4", lw=0.8, alpha=0.6, label="p_A − p_B")
        ax2.set_ylabel("load pressure [bar]", color="C4")
    else:
        ax.plot(t, ts["slip_margin"], color="C0", label="slip margin")
        ax.set_ylabel("slip margin [-]")
        ax.legend(loc="best", fontsize=8)
    ax.set_xlabel("time [s]")
    return fig
