"""The Python module against the CLI: the same numbers, files and refusals.

Run with the module installed (`maturin develop -m crates/ahc-py/Cargo.toml`) and the CLI built;
`AHC_CLI` names the binary (default: target/release/ahc, else target/debug/ahc).
"""

import csv
import json
import os
import pathlib
import subprocess
import sys
import threading

import numpy as np
import pytest

import ahc

ROOT = pathlib.Path(__file__).resolve().parents[3]


def cli():
    for candidate in [os.environ.get("AHC_CLI"), ROOT / "target/release/ahc", ROOT / "target/debug/ahc"]:
        if candidate and pathlib.Path(candidate).is_file():
            return str(candidate)
    pytest.skip("the ahc binary is not built")


def without_timing(v):
    """The summary without the fields that differ from run to run (wall time)."""
    if isinstance(v, dict):
        return {k: without_timing(x) for k, x in v.items() if k not in ("wall_time_s", "real_time_factor")}
    if isinstance(v, list):
        return [without_timing(x) for x in v]
    return v


@pytest.mark.parametrize(
    "scenario,args",
    [("heave", ["--sheaves", "3"]), ("landing", ["--sheaves", "7"]), ("static-hold", ["--duration", "60"])],
)
def test_summary_equals_the_clis_bit_for_bit(scenario, args, tmp_path):
    out = tmp_path / "run"
    done = subprocess.run(
        [cli(), "simulate", "--scenario", scenario, *args, "--json", "--out", str(out)],
        capture_output=True, check=False,
    )
    assert done.returncode == 0, done.stderr.decode()
    cli_summary = json.loads(done.stdout)
    kwargs = {"sheaves": int(args[1])} if args[0] == "--sheaves" else {"duration": float(args[1])}
    run = ahc.simulate(scenario, **kwargs)
    assert without_timing(run.summary) == without_timing(cli_summary)
    # Every float identical to the last bit, not just close.
    assert json.dumps(without_timing(run.summary), sort_keys=True) == json.dumps(
        without_timing(cli_summary), sort_keys=True
    )
    with open(out / "timeseries.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert list(run.timeseries) == header
    for j, name in enumerate(header):
        column = run.timeseries[name]
        assert isinstance(column, np.ndarray) and column.dtype == np.float64
        assert len(column) == len(body)
        assert np.array_equal(column, np.array([float(r[j]) for r in body]))


def test_bad_input_names_the_key():
    with pytest.raises(ahc.BadInput) as e:
        ahc.simulate("heave", set={"heave.amplitude_m": -1})
    assert e.value.key == "heave.amplitude_m" and "<=" in e.value.allowed
    assert isinstance(e.value, ValueError)
    with pytest.raises(ahc.BadInput) as e:
        ahc.simulate("heave", set=["payload.mas_kg=1"])
    assert "payload.mass_kg" in str(e.value)
    with pytest.raises(ahc.BadInput) as e:
        ahc.simulate("hover")
    assert e.value.key == "scenario"
    with pytest.raises(ahc.BadInput) as e:
        ahc.static(sheaves=4)
    assert e.value.key == "sheaves"
    with pytest.raises(ahc.BadInput) as e:
        ahc.simulate("heave", config={"payload": {"mass_kg": "heavy"}})
    assert e.value.key == "payload.mass_kg"


@pytest.mark.parametrize(
    "given, meant",
    [
        ("payload.mass", "payload.mass_kg"),
        ("wire.diameter", "wire.diameter_m"),
        ("valve.rated_flow", "valve.nominal_flow_l_min"),
    ],
)
def test_an_unknown_key_suggests_the_key_of_its_table_as_the_cli_does(given, meant):
    """A key without its unit suffix (or in other words) suggests the one key of its table it
    starts or shares a word with, in `.allowed`, as the CLI's "did you mean"; a dict config and
    `set=` alike."""
    section, leaf = given.split(".")
    for kwargs in ({"set": {given: 1}}, {"config": {section: {leaf: 1}}}):
        with pytest.raises(ahc.BadInput) as e:
            ahc.static(sheaves=7, **kwargs)
        assert e.value.key == given, kwargs
        assert e.value.allowed == meant, kwargs
        assert f"did you mean `{meant}`?" in str(e.value)


def test_solver_failure_carries_the_time():
    stiff = {"solver.method": "dopri5", "motor.bulk_modulus_bar": 25000, "motor.chamber_volume_l": 0.01}
    with pytest.raises(ahc.SolverFailed) as e:
        ahc.simulate("heave", duration=2.0, set=stiff)
    assert 0.0 < e.value.t < 2.0 and "step budget" in e.value.reason
    assert isinstance(e.value, RuntimeError)


def test_config_as_path_text_or_dict_is_the_same(tmp_path):
    text = "[heave]\namplitude_m = 1.5\n"
    path = tmp_path / "c.toml"
    path.write_text(text)
    runs = [
        ahc.simulate("static-hold", duration=60.0, config=c)
        for c in (str(path), path, text, {"heave": {"amplitude_m": 1.5}})
    ]
    first = without_timing(runs[0].summary)
    assert abs(first["heave_peak_to_peak_m"] - 3.0) < 1e-3
    for r in runs[1:]:
        assert without_timing(r.summary) == first


def test_threads_give_the_same_results_as_one_after_another():
    cases = [("heave", 3), ("heave", 7), ("landing", 5)]
    sequential = [without_timing(ahc.simulate(s, sheaves=n).summary) for s, n in cases]
    parallel = [None] * len(cases)

    def work(i):
        s, n = cases[i]
        parallel[i] = without_timing(ahc.simulate(s, sheaves=n).summary)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(cases))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert parallel == sequential


def test_the_pipelines_return_the_clis_documents():
    designs = ahc.static(sheaves=[3, 7])
    assert [d["sheaves"] for d in designs] == [3, 7]
    assert abs(designs[0]["fall_tension_n"] - 43212) < 1
    sizing = ahc.size(sheaves=3)[0]
    assert sizing["motor"]["displacement_per_motor_cm3"] > 0
    doc = ahc.optimize(sheaves=[3, 5])
    assert doc["best"]["sheaves"] == 3 and len(doc["candidates"]) == 2
    study = ahc.study(sheaves=[3])
    assert study["chosen"]["sheaves"] == 3 and study["failures"] == []
    assert study["chosen"]["lc1"]["compensation_efficiency"] >= 0.95
    config = ahc.default_config()
    assert config["rig"]["sheaves"] == 7 and config["heave"]["amplitude_m"] == 1.0
    run = ahc.simulate("static-hold", duration=60.0, set={"heave.amplitude_m": 2})
    assert run.manifest["config"]["heave"]["amplitude_m"] == 2.0
    assert run.manifest["set"] == ["heave.amplitude_m=2"]


def test_example_script_runs():
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples/python_lc1.py")], capture_output=True, text=True, check=False
    )
    assert done.returncode == 0, done.stderr
    assert "compensation efficiency" in done.stdout and "all pass" in done.stdout




def test_study_writes_the_clis_files(tmp_path):
    out = tmp_path / "study"
    doc = ahc.study(sheaves=[3], out=out)
    assert doc["out"] == str(out)
    for name in ("report.html", "manifest.json", "optimize.json", "static.json", "heave/summary.json",
                 "landing/plots/touchdown_zoom.svg"):
        assert (out / name).is_file(), name
    heave = json.loads((out / "heave/summary.json").read_text())
    assert without_timing(heave) == without_timing(doc["chosen"]["lc1"])
    mine = tmp_path / "mine.txt"
    mine.write_text("keep")
    with pytest.raises(ahc.BadInput) as e:
        ahc.study(sheaves=[3], out=mine)
    assert e.value.key == "--out" and mine.read_text() == "keep"


def test_operability_runs_the_grid_and_eta_falls_with_wave_height():
    doc = ahc.operability(sheaves=7, hs=[1.0, 4.0], tp=[9.0], duration=60.0)
    assert [(c["hs_m"], c["tp_s"]) for c in doc["cells"]] == [(1.0, 9.0), (4.0, 9.0)]
    eta = [c["measured"]["rms_efficiency"] for c in doc["cells"]]
    assert eta[0] > eta[1] + 0.01
    assert doc["cells"][0]["pass"] and not doc["cells"][1]["pass"]
    with pytest.raises(ahc.BadInput) as e:
        ahc.operability(sheaves=4)
    assert e.value.key == "sheaves"


def without_wall_times(v):
    """`v` without what depends on the wall clock (wall times and real-time factors)."""
    if isinstance(v, dict):
        return {k: without_wall_times(x) for k, x in v.items() if k not in ("wall_time_s", "real_time_factor")}
    if isinstance(v, list):
        return [without_wall_times(x) for x in v]
    return v


def test_lift_gives_the_clis_document(tmp_path):
    doc = ahc.lift(sheaves=3, depths=[200.0], duration=10.0, progress=False)
    done = subprocess.run(
        [cli(), "lift", "--sheaves", "3", "--depths", "200", "--duration", "10", "--json", "--out", str(tmp_path / "lift")],
        capture_output=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr.decode()
    assert without_wall_times(doc) == without_wall_times(json.loads(done.stdout))
    assert [p["feedback"] for p in doc["phases"]] == ["hook", "hook", "hook", "payload", "hook"]
    with pytest.raises(ahc.BadInput) as e:
        ahc.lift(sheaves=3, depths=[5000.0])
    assert e.value.key == "depths"


def test_plan_gives_the_clis_document(tmp_path):
    args = dict(sheaves=7, phases=["sea"], tp=[8.0], hs=[1.0], seeds=5, duration=120.0)
    doc = ahc.plan(**args, progress=False)
    done = subprocess.run(
        [cli(), "plan", "--sheaves", "7", "--phases", "sea", "--tp", "8", "--hs", "1", "--seeds", "5",
         "--duration", "120", "--json", "--out", str(tmp_path / "plan")],
        capture_output=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr.decode()
    assert without_wall_times(doc) == without_wall_times(json.loads(done.stdout))
    assert len(doc["cells"][0]["evaluations"][0]["seeds"]) == 5
    with pytest.raises(ahc.BadInput) as e:
        ahc.plan(**{**args, "seeds": 3})
    assert e.value.key == "seeds"
    # Stopped early: Hs 1 m passes the first batch of 5 of 10 seeds by far (docs/plan.md §2).
    early = ahc.plan(**{**args, "seeds": 10}, early_stop=True, progress=False)
    done = subprocess.run(
        [cli(), "plan", "--sheaves", "7", "--phases", "sea", "--tp", "8", "--hs", "1", "--seeds", "10",
         "--duration", "120", "--early-stop", "--json", "--out", str(tmp_path / "early")],
        capture_output=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr.decode()
    assert without_wall_times(early) == without_wall_times(json.loads(done.stdout))
    assert early["settings"]["early_stop"] is True
    assert len(early["cells"][0]["evaluations"][0]["seeds"]) == 5


def test_optimize_families_gives_the_clis_document_and_files(tmp_path):
    doc = ahc.optimize_families(sheaves=3, families=["active", "passive"], out=tmp_path / "py", progress=False)
    done = subprocess.run(
        [cli(), "optimize", "--families", "active,passive", "--sheaves", "3", "--json", "--quiet",
         "--out", str(tmp_path / "cli")],
        capture_output=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr.decode()
    assert without_wall_times(doc) == without_wall_times(json.loads(done.stdout))
    written = json.loads((tmp_path / "py" / "families.json").read_text())
    assert without_wall_times(written) == without_wall_times(doc)
    # The page holds no wall time: both front ends write it with the same writer, byte for byte.
    page = (tmp_path / "py" / "families.html").read_bytes()
    assert page == (tmp_path / "cli" / "families.html").read_bytes()
    assert (tmp_path / "py" / "plots" / "families_efficiency.svg").is_file()
    assert [c["family"] for c in doc["candidates"]] == ["active", "passive"]
    assert doc["candidates"][doc["best"]]["family"] == "active"
    assert doc["efficiency_by_amplitude"]["sheaves"] == 3
    for bad in ("foo", "active,active", ["active", 3]):
        with pytest.raises(ahc.BadInput) as e:
            ahc.optimize_families(sheaves=3, families=bad)
        assert e.value.key == "families", bad


def test_tune_and_export_fmu_take_the_clis_arguments(tmp_path):
    doc = ahc.tune(sheaves=3, iterations=3, progress=False)
    done = subprocess.run(
        [cli(), "tune", "--sheaves", "3", "--iterations", "3", "--json"], capture_output=True, check=False
    )
    assert done.returncode == 0, done.stderr.decode()
    assert doc == json.loads(done.stdout)
    with pytest.raises(ahc.BadInput) as e:
        ahc.tune(iterations=0)
    assert e.value.key == "iterations"

    binary = pathlib.Path(cli()).parent / "deps" / "libahc_fmu.so"
    if not binary.is_file():
        binary = pathlib.Path(cli()).parent / "libahc_fmu.so"
    out = tmp_path / "ahc.fmu"
    fmu = ahc.export_fmu(out, sheaves=7, binary=binary)
    done = subprocess.run(
        [cli(), "export-fmu", "--sheaves", "7", "--out", str(tmp_path / "cli.fmu"), "--json"],
        capture_output=True, check=False,
    )
    assert done.returncode == 0, done.stderr.decode()
    theirs = json.loads(done.stdout)
    assert out.is_file() and fmu["fmu"] == str(out)
    for key in ("guid", "sheaves", "variables", "continuous_states"):
        assert fmu[key] == theirs[key], key
    with pytest.raises(ahc.BadInput) as e:
        ahc.export_fmu(tmp_path / "ahc.zip")
    assert e.value.key == "--out"
