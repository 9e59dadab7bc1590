"""The CLI's streamed time series (docs/outputs.md §4.1–4.2) read by pandas: the CSV is the
module's record to the last bit, the Parquet file the same columns with the time exact and the
signals as 32-bit floats.

Needs pandas and pyarrow (`pip install 'ahc[parquet]'`) and the CLI (`AHC_CLI`, as in
test_ahc.py).
"""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import ahc

pandas = pytest.importorskip("pandas")
pytest.importorskip("pyarrow")

ROOT = pathlib.Path(__file__).resolve().parents[3]


def cli():
    for candidate in [os.environ.get("AHC_CLI"), ROOT / "target/release/ahc", ROOT / "target/debug/ahc"]:
        if candidate and pathlib.Path(candidate).is_file():
            return str(candidate)
    pytest.skip("the ahc binary is not built")


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """One LC1 run of the CLI in both formats, and the module's run of the same inputs."""
    out = tmp_path_factory.mktemp("records")
    for fmt in ("csv", "parquet"):
        done = subprocess.run(
            [cli(), "simulate", "--scenario", "heave", "--duration", "30", "--quiet",
             "--format", fmt, "--out", str(out / fmt)],
            capture_output=True, check=False,
        )
        # Exit 1: a requirement failed (30 s is shorter than LC1's window); the files are written.
        assert done.returncode in (0, 1), done.stderr.decode()
    return out, ahc.simulate("heave", duration=30.0)


def test_pandas_reads_the_csv_as_the_modules_record(written):
    out, run = written
    df = pandas.read_csv(out / "csv" / "timeseries.csv")
    assert list(df.columns) == run.columns
    for name in run.columns:
        assert df[name].dtype == np.float64, name
        assert np.array_equal(df[name].to_numpy(), run.timeseries[name]), name


def test_pandas_reads_the_parquet_file_as_the_modules_record(written):
    out, run = written
    assert not (out / "parquet" / "timeseries.csv").exists()
    df = pandas.read_parquet(out / "parquet" / "timeseries.parquet")
    assert list(df.columns) == run.columns
    assert len(df) == len(run.timeseries["t_s"])
    assert df["t_s"].dtype == np.float64
    assert np.array_equal(df["t_s"].to_numpy(), run.timeseries["t_s"])
    for name in run.columns[1:]:
        assert df[name].dtype == np.float32, name
        assert np.array_equal(df[name].to_numpy(), run.timeseries[name].astype(np.float32)), name
