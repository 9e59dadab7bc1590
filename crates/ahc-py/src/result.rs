//! `ahc.Result`, one simulated run: the data in Rust, its views in Python (`ahc._result`:
//! the pandas frame, the notebook's HTML table, the matplotlib figures), where pandas and
//! matplotlib are at home.

use crate::convert::json_to_py;
use crate::errors::json_err;
use ahc::pipeline::ScenarioRun;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// One simulated run.
///
/// Attributes
/// ----------
/// summary : ahc.Summary
///     The run's metrics and requirements: the keys of the CLI's ``summary.json``
///     (docs/outputs.md §5), a dict that shows as a table in a notebook.
/// timeseries : dict[str, numpy.ndarray]
///     The columns of ``timeseries.csv`` as float64 arrays, SI units in the names
///     (``t_s``, ``payload_m``, ``pressure_a_pa``, …), in the CSV's order.
/// manifest : dict
///     The CLI's ``manifest.json`` without output hashes: version, the call, config source,
///     ``set`` pairs, the resolved config, catalogue entries used, seeds.
/// scenario : str
///     ``"static-hold"``, ``"drive-step"``, ``"heave"``, ``"landing"`` or ``"sea"``.
/// columns : list[str]
///     The column names of ``timeseries``, in order.
#[pyclass(module = "ahc", frozen, name = "Result")]
pub struct RunResult {
    #[pyo3(get)]
    summary: Py<PyAny>,
    #[pyo3(get)]
    timeseries: Py<PyAny>,
    #[pyo3(get)]
    manifest: Py<PyAny>,
    #[pyo3(get)]
    scenario: String,
    #[pyo3(get)]
    columns: Vec<String>,
}

impl RunResult {
    /// The Python view of `run`, with `manifest` as the CLI would write it.
    pub fn of(py: Python<'_>, run: &ScenarioRun, manifest: &serde_json::Value) -> PyResult<Self> {
        let columns = ahc::scenario::timeseries::columns(&run.samples);
        let timeseries = PyDict::new(py);
        for c in &columns {
            let values: Vec<f64> = run.samples.iter().map(|s| c.of(s)).collect();
            timeseries.set_item(&c.name, PyArray1::from_vec(py, values))?;
        }
        let summary = json_to_py(py, &serde_json::to_value(&run.summary).map_err(json_err)?)?;
        Ok(RunResult {
            summary: views(py)?.call_method1("Summary", (summary,))?.unbind(),
            timeseries: timeseries.into_any().unbind(),
            manifest: json_to_py(py, manifest)?,
            scenario: run.scenario.name().to_string(),
            columns: columns.into_iter().map(|c| c.name).collect(),
        })
    }
}

/// The module of the Python views.
fn views(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    py.import("ahc._result")
}

#[pymethods]
impl RunResult {
    /// The time series as a pandas DataFrame indexed by time ``t_s`` [s], the other columns in
    /// the CSV's order.
    ///
    /// Returns
    /// -------
    /// pandas.DataFrame
    ///
    /// Raises
    /// ------
    /// ModuleNotFoundError
    ///     Without pandas: ``pip install 'ahc[pandas]'``.
    ///
    /// Examples
    /// --------
    /// >>> df = ahc.simulate("heave").to_pandas()
    /// >>> df.loc[70:100, "payload_m"].max()
    fn to_pandas(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        Ok(views(slf.py())?.call_method1("to_pandas", (slf,))?.unbind())
    }

    /// The scenario's key figures with matplotlib: payload and heave, what the scenario is
    /// judged on (the residual of LC1 and LC3, the seabed force of LC2), wire forces, valve
    /// stroke and pressures.
    ///
    /// Parameters
    /// ----------
    /// figsize : tuple[float, float], optional
    ///     Figure size in inches (default 11 × 7.5).
    ///
    /// Returns
    /// -------
    /// matplotlib.figure.Figure
    ///
    /// Raises
    /// ------
    /// ModuleNotFoundError
    ///     Without matplotlib: ``pip install 'ahc[plot]'``.
    ///
    /// Examples
    /// --------
    /// >>> ahc.simulate("landing").plot()
    #[pyo3(signature = (figsize=None))]
    fn plot(slf: &Bound<'_, Self>, figsize: Option<(f64, f64)>) -> PyResult<Py<PyAny>> {
        Ok(views(slf.py())?
            .call_method1("plot", (slf, figsize))?
            .unbind())
    }

    /// A compact HTML table for notebooks: the run, its headline numbers and requirements.
    fn _repr_html_(slf: &Bound<'_, Self>) -> PyResult<String> {
        views(slf.py())?
            .call_method1("result_html", (slf,))?
            .extract()
    }

    fn __repr__(&self) -> String {
        format!(
            "<ahc.Result {}, {} columns>",
            self.scenario,
            self.columns.len()
        )
    }
}
