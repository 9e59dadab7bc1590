"""What a notebook user sees: the time series as a frame indexed by time, results as compact
HTML tables, the scenario's figures, and the extras named when they are missing."""

import sys

import numpy as np
import pytest

import ahc


@pytest.fixture(scope="module")
def heave():
    return ahc.simulate("heave", sheaves=3, progress=False)


def test_to_pandas_is_indexed_by_time(heave):
    pandas = pytest.importorskip("pandas")
    df = heave.to_pandas()
    assert isinstance(df, pandas.DataFrame)
    assert df.index.name == "t_s"
    assert np.array_equal(df.index.to_numpy(), heave.timeseries["t_s"])
    assert list(df.columns) == heave.columns[1:] and heave.columns[0] == "t_s"
    # Engineers slice by time: the last 30 s of LC1.
    assert df.loc[70.0:100.0, "payload_m"].size == 3001


def test_a_missing_extra_is_named(heave, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ModuleNotFoundError, match=r"pip install 'ahc\[pandas\]'"):
        heave.to_pandas()
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(ModuleNotFoundError, match=r"pip install 'ahc\[plot\]'"):
        heave.plot()


def test_results_render_as_compact_html(heave):
    assert isinstance(heave.summary, ahc.Summary) and isinstance(heave.summary, dict)
    page = heave._repr_html_()
    assert page.startswith("<div><b>ahc.Result</b> heave — 3 sheaves")
    assert "all requirements pass" in page and "<table" in page
    table = heave.summary._repr_html_()
    # Display units, a row per requirement, a verdict each.
    assert "compensation_efficiency" in table and " %" in table and " kN" in table
    assert table.count("✓") == len(heave.summary["requirements"])
    weak = {"controller.gains": "manual", "controller.position_gain_1_s": 0.05}
    failing = ahc.simulate("heave", sheaves=3, set=weak, progress=False)
    failed = failing._repr_html_().split("fails ")[1].split("</b>")[0]
    assert "compensation_efficiency" in failed.split(", ")
    assert "✗" in failing.summary._repr_html_()


def test_plot_draws_the_key_figures(heave):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    fig = heave.plot()
    axes = fig.get_axes()
    assert len(axes) >= 4
    labels = [line.get_label() for line in axes[0].get_lines()]
    assert labels[:2] == ["rig heave z", "payload x"]
    # The heave is drawn wide underneath: the payload on top never hides it.
    heave_line, payload_line = axes[0].get_lines()[:2]
    assert heave_line.get_linewidth() > payload_line.get_linewidth()
    assert axes[1].get_ylabel() == "residual [mm]"
    landing = ahc.simulate("landing", sheaves=3, progress=False).plot()
    assert landing.get_axes()[1].get_ylabel() == "seabed force [kN]"
