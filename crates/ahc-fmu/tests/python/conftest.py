"""Fixtures: the FMU as `ahc export-fmu` writes it, and native runs of the same CLI.

`AHC_CLI` names the release `ahc` binary (`.ci/run` sets it); default target/release/ahc.
`AHC_FMU_EMBEDDED=1` asks that the export used the shared library the binary carries (`.ci/run`
runs the suite with the binary copied alone into an empty directory, as `cargo install` leaves it).
"""

import csv
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[4]
CLI = os.environ.get("AHC_CLI", str(ROOT / "target" / "release" / "ahc"))
SHEAVES = 7


def ahc(*args):
    """Run the CLI, return its JSON document."""
    done = subprocess.run([CLI, *args, "--json"], capture_output=True, text=True)
    assert done.returncode in (0, 1), done.stderr
    return json.loads(done.stdout)


@pytest.fixture(scope="session")
def fmu(tmp_path_factory):
    path = tmp_path_factory.mktemp("fmu") / "ahc.fmu"
    doc = ahc("export-fmu", "--sheaves", str(SHEAVES), "--out", str(path))
    if os.environ.get("AHC_FMU_EMBEDDED") == "1":
        assert doc["binary"] == f"(embedded in {CLI})", doc
        assert not (pathlib.Path(CLI).parent / "libahc_fmu.so").exists()
    return str(path)


def native(tmp_path_factory, name, *sets):
    """LC1 (`simulate --scenario heave`) natively: its summary and its time series."""
    out = tmp_path_factory.mktemp(name) / "run"
    set_args = [a for s in sets for a in ("--set", s)]
    summary = ahc("simulate", "--scenario", "heave", "--sheaves", str(SHEAVES),
                  "--out", str(out), *set_args)
    with open(out / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    series = {k: [float(r[k]) for r in rows] for k in rows[0]}
    return summary, series


@pytest.fixture(scope="session")
def native_sampled(tmp_path_factory):
    return native(tmp_path_factory, "sampled")


@pytest.fixture(scope="session")
def native_continuous(tmp_path_factory):
    return native(tmp_path_factory, "continuous", "controller.mode=continuous")
