//! `import ahc`: the library's pipelines from Python. The module converts — keyword arguments
//! to ahc-io's `Sources` and lists, results to dicts and numpy arrays, errors to exceptions — and
//! computes nothing itself: every number comes from `ahc::pipeline` on inputs ahc-io loads, as
//! the CLI's do, so a summary here equals the CLI's `summary.json` bit for bit, and
//! `study(out=...)` writes the CLI's files with the same writers. Runs release the interpreter
//! (`Python::detach`), so several may run from Python threads at once.

mod convert;

use ahc::design::catalog::Catalog;
use ahc::design::optimize::Document;
use ahc::design::sizing::SizingOutcome;
use ahc::params::{ControlMode, Params};
use ahc::pipeline::{self, Scenario};
use ahc_io::{Sources, lists, load};
use convert::{config_of, json_to_py, sets_of, to_py};
use numpy::PyArray1;
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

create_exception!(
    ahc,
    BadInput,
    PyValueError,
    "Bad input: `.key`, `.value` and `.allowed` say what to change."
);
create_exception!(
    ahc,
    SolverFailed,
    PyRuntimeError,
    "The solver failed: `.t` is the simulated time [s], `.reason` why."
);

/// The Python exception of a library error, with its fields as attributes.
fn py_err(py: Python<'_>, e: ahc::Error) -> PyErr {
    let message = e.to_string();
    let (err, attrs): (PyErr, Vec<(&str, Py<PyAny>)>) = match e {
        ahc::Error::SolverFailed { t, reason } => (
            SolverFailed::new_err(message),
            vec![("t", to_py(py, t)), ("reason", to_py(py, reason))],
        ),
        ahc::Error::InvalidParameter {
            key,
            value,
            allowed,
        } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, key)),
                ("value", to_py(py, value)),
                ("allowed", to_py(py, allowed)),
            ],
        ),
        ahc::Error::UnknownKey { key, suggestion } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, key)),
                ("value", py.None()),
                ("allowed", to_py(py, suggestion.unwrap_or_default())),
            ],
        ),
        ahc::Error::WrongType {
            key,
            found,
            allowed,
            ..
        } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, key)),
                ("value", to_py(py, found)),
                ("allowed", to_py(py, allowed)),
            ],
        ),
        ahc::Error::Syntax { file, .. } | ahc::Error::Schema { file, .. } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, file)),
                ("value", py.None()),
                ("allowed", py.None()),
            ],
        ),
        ahc::Error::Stopped { .. } => (
            pyo3::exceptions::PyKeyboardInterrupt::new_err(message),
            vec![],
        ),
    };
    let value = err.value(py);
    for (name, v) in attrs {
        let _ = value.setattr(name, v);
    }
    err
}

/// Bad input of the Python call itself (an argument, not a config key).
fn bad_argument(py: Python<'_>, key: &str, value: String, allowed: &str) -> PyErr {
    py_err(py, ahc::Error::invalid(key, value, allowed))
}

/// The Python exception of an ahc-io failure: the library's error as [`py_err`] makes it, bad
/// input with its fields, and any other (a file that cannot be written, a figure that cannot be
/// drawn) as an `OSError` with every cause in its message.
fn io_err(py: Python<'_>, e: ahc_io::Error) -> PyErr {
    match e {
        ahc_io::Error::Ahc(lib) => py_err(py, lib),
        ahc_io::Error::In { source, .. } => py_err(py, *source),
        ahc_io::Error::BadInput {
            message,
            key,
            value,
            allowed,
        } => {
            let err = BadInput::new_err(message);
            let v = err.value(py);
            let _ = v.setattr("key", key);
            let _ = v.setattr("value", value);
            let _ = v.setattr("allowed", allowed);
            err
        }
        e => pyo3::exceptions::PyOSError::new_err(e.chain()),
    }
}

/// The inputs every function takes: the config (path, TOML text or dict), `set` overrides and
/// a catalogue file, loaded as the CLI loads its flags.
struct Inputs {
    params: Params,
    catalog: Catalog,
    /// Where the inputs came from, as the manifests record it.
    sources: Sources,
}

fn inputs(
    py: Python<'_>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<std::path::PathBuf>,
) -> PyResult<Inputs> {
    let sources = Sources {
        config: config.map(config_of).transpose()?,
        sets: set.map(sets_of).transpose()?.unwrap_or_default(),
        catalog,
    };
    let params = load::config(&sources).map_err(|e| io_err(py, e))?;
    let catalog = load::catalog(&sources).map_err(|e| io_err(py, e))?;
    Ok(Inputs {
        params,
        catalog,
        sources,
    })
}

/// Sheave counts of `sheaves` (an int or a list of ints; default the paper's 3 … 13), checked
/// as the CLI checks `--sheaves`.
fn sheave_counts(py: Python<'_>, sheaves: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<u32>> {
    let Some(s) = sheaves else {
        return Ok(ahc::paper::SHEAVES.to_vec());
    };
    let counts: Vec<u32> = match s.extract::<u32>() {
        Ok(n) => vec![n],
        Err(_) => s.extract::<Vec<u32>>().map_err(|_| {
            bad_argument(
                py,
                "sheaves",
                s.to_string(),
                "an odd int 3..41 or a list of them",
            )
        })?,
    };
    lists::check_sheaves("sheaves", &s.to_string(), counts).map_err(|e| io_err(py, e))
}

/// `values` of the list argument `name` (`hs`, `tp`), checked as the CLI checks `--hs`/`--tp`
/// against config key `key`.
fn checked_list(
    py: Python<'_>,
    name: &str,
    values: Option<Vec<f64>>,
    key: &str,
) -> PyResult<Option<Vec<f64>>> {
    values
        .map(|v| lists::check_list(name, &format!("{v:?}"), v, key).map_err(|e| io_err(py, e)))
        .transpose()
}

/// One simulated run: `.summary` (dict, the keys of `summary.json`), `.timeseries` (dict of
/// numpy arrays, the columns of `timeseries.csv`), `.manifest` (dict), `.to_pandas()`.
#[pyclass(module = "ahc", frozen, name = "Result")]
struct RunResult {
    #[pyo3(get)]
    summary: Py<PyAny>,
    #[pyo3(get)]
    timeseries: Py<PyAny>,
    #[pyo3(get)]
    manifest: Py<PyAny>,
    columns: Vec<String>,
}

#[pymethods]
impl RunResult {
    /// The time series as a pandas DataFrame, columns in the CSV's order (needs pandas).
    fn to_pandas(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let pandas = py.import("pandas")?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("columns", self.columns.clone())?;
        Ok(pandas
            .getattr("DataFrame")?
            .call((self.timeseries.bind(py),), Some(&kwargs))?
            .unbind())
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let s = self.summary.bind(py);
        let scenario = s
            .get_item("scenario")
            .map(|v| v.to_string())
            .unwrap_or_default();
        format!("<ahc.Result {scenario}, {} columns>", self.columns.len())
    }
}

/// Simulate `scenario` ("static-hold", "drive-step", "heave", "landing") for `sheaves`.
#[pyfunction]
#[pyo3(signature = (scenario, sheaves=None, config=None, set=None, duration=None, command=None, catalog=None))]
#[allow(clippy::too_many_arguments)]
fn simulate(
    py: Python<'_>,
    scenario: &str,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    duration: Option<f64>,
    command: Option<f64>,
    catalog: Option<std::path::PathBuf>,
) -> PyResult<RunResult> {
    let scenario = Scenario::from_name(scenario).map_err(|e| py_err(py, e))?;
    let Inputs {
        params,
        catalog,
        sources,
    } = inputs(py, config, set, catalog)?;
    let n = sheaves.unwrap_or(params.rig.sheaves);
    let run = py
        .detach(|| pipeline::simulate(&params, &catalog, scenario, n, duration, command))
        .map_err(|e| py_err(py, e))?;
    let columns = ahc::scenario::timeseries::columns(&run.samples);
    let timeseries = PyDict::new(py);
    for c in &columns {
        let values: Vec<f64> = run.samples.iter().map(|s| c.of(s)).collect();
        timeseries.set_item(&c.name, PyArray1::from_vec(py, values))?;
    }
    let manifest = ahc_io::manifest::manifest(
        &format!("ahc.simulate(\"{}\", sheaves={n})", scenario.name()),
        &sources,
        &params,
        ahc_io::manifest::entries_used(&run),
    );
    Ok(RunResult {
        summary: json_to_py(py, &serde_json::to_value(&run.summary).map_err(json_err)?)?,
        timeseries: timeseries.into_any().unbind(),
        manifest: json_to_py(py, &manifest)?,
        columns: columns.into_iter().map(|c| c.name).collect(),
    })
}

fn json_err(e: serde_json::Error) -> PyErr {
    PyRuntimeError::new_err(format!("internal: {e}"))
}

/// `value` as Python objects (dicts, lists, floats) through its JSON form.
fn py_of(py: Python<'_>, value: &impl serde::Serialize) -> PyResult<Py<PyAny>> {
    json_to_py(py, &serde_json::to_value(value).map_err(json_err)?)
}

/// Static dimensioning for `sheaves` (paper §3.1, Table 3): a list of dicts.
#[pyfunction]
#[pyo3(name = "static", signature = (sheaves=None, config=None, set=None))]
fn static_(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let p = inputs(py, config, set, None)?.params;
    let designs = pipeline::statics(&p, &sheave_counts(py, sheaves)?).map_err(|e| py_err(py, e))?;
    py_of(py, &designs)
}

/// Hydraulic sizing for `sheaves` (paper §4.1): a list of dicts, `{"sheaves", "error"}` for a
/// count the catalogue cannot size.
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None))]
fn size(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<std::path::PathBuf>,
) -> PyResult<Py<PyAny>> {
    let i = inputs(py, config, set, catalog)?;
    let sized = pipeline::sizings(&i.params, &i.catalog, &sheave_counts(py, sheaves)?);
    let rows: Vec<_> = sized
        .iter()
        .map(|(n, r)| SizingOutcome::of(*n, r))
        .collect();
    py_of(py, &rows)
}

/// Design optimization (paper §6.2): the document of `optimize.json` as a dict.
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, space=false, sampled=false))]
fn optimize(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<std::path::PathBuf>,
    space: bool,
    sampled: bool,
) -> PyResult<Py<PyAny>> {
    let i = inputs(py, config, set, catalog)?;
    let counts = sheave_counts(py, sheaves)?;
    let mode = ControlMode::sampled_if(sampled);
    let start = std::time::Instant::now();
    let o =
        py.detach(|| pipeline::design_sweep(&i.params, &i.catalog, &counts, space, mode, &|| {}));
    py_of(py, &Document::of(&o, start.elapsed().as_secs_f64()))
}

/// Operability (docs/seas.md §9): every (Hs, Tp) cell an LC3 run; the document of
/// `operability.json` as a dict. `sheaves` one count (default `rig.sheaves`); `hs`, `tp` lists
/// (default Hs 0.5…4 by 0.5, Tp 4…16 by 2, or the scatter's); `scatter` a CSV path.
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, hs=None, tp=None, duration=None, scatter=None, sampled=false))]
#[allow(clippy::too_many_arguments)]
fn operability(
    py: Python<'_>,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<std::path::PathBuf>,
    hs: Option<Vec<f64>>,
    tp: Option<Vec<f64>>,
    duration: Option<f64>,
    scatter: Option<std::path::PathBuf>,
    sampled: bool,
) -> PyResult<Py<PyAny>> {
    use ahc::design::operability::Grid;
    let i = inputs(py, config, set, catalog)?;
    let n = sheaves.unwrap_or(i.params.rig.sheaves);
    let scatter = scatter
        .map(|path| load::scatter(&path, "scatter").map_err(|e| io_err(py, e)))
        .transpose()?;
    let hs = checked_list(py, "hs", hs, "sea.significant_wave_height_m")?;
    let tp = checked_list(py, "tp", tp, "sea.peak_period_s")?;
    let grid = Grid::of(hs, tp, scatter.as_ref());
    let mode = ControlMode::sampled_if(sampled);
    let run = pipeline::OperabilityRun {
        grid: &grid,
        duration_s: duration,
        mode,
        scatter: scatter.as_ref(),
        shard: None,
    };
    let o = py
        .detach(|| pipeline::operability(&i.params, &i.catalog, n, &run, &|| {}))
        .map_err(|e| py_err(py, e))?;
    py_of(py, &o)
}

/// The paper's whole study as data: static designs, sizings, the optimization and the chosen
/// design's LC1 and LC2 summaries with the sampled controller (`chosen_reason` instead of
/// `chosen` when no candidate passes). With `out`, also every file of `ahc study --out` —
/// figures, `report.html`, `manifest.json` — under that directory (checked before any work).
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, out=None))]
fn study(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<std::path::PathBuf>,
    out: Option<std::path::PathBuf>,
) -> PyResult<Py<PyAny>> {
    let i = inputs(py, config, set, catalog)?;
    let counts = sheave_counts(py, sheaves)?;
    let dir = out
        .as_deref()
        .map(ahc_io::RunDir::prepare)
        .transpose()
        .map_err(|e| io_err(py, e))?;
    let start = std::time::Instant::now();
    let r = py
        .detach(|| pipeline::study(&i.params, &i.catalog, &counts, &|| {}))
        .map_err(|e| py_err(py, e))?;
    if let Some(dir) = dir {
        let wall = start.elapsed().as_secs_f64();
        py.detach(|| ahc_io::study::write_study(dir, &r, &i.params, &i.sources, wall))
            .map_err(|e| io_err(py, e))?;
    }
    let sizings: Vec<_> = r
        .sizings
        .iter()
        .map(|(n, s)| SizingOutcome::of(*n, s))
        .collect();
    let mut doc = serde_json::json!({
        "static": r.statics,
        "sizing": sizings,
        "optimization": Document::of(&r.optimization, start.elapsed().as_secs_f64()),
        "failures": r.failures(),
    });
    if let Some(out) = &out {
        doc["out"] = out.display().to_string().into();
    }
    match &r.chosen {
        Some(c) => {
            doc["chosen"] = serde_json::json!({
                "sheaves": c.lc1.sheaves,
                "lc1": c.lc1(),
                "lc2": c.lc2(),
                "reference": c.reference(),
            })
        }
        None => doc["chosen_reason"] = "no candidate passes every requirement".into(),
    }
    json_to_py(py, &doc)
}

/// The embedded default config (the paper's rig) as a dict, every key.
#[pyfunction]
fn default_config(py: Python<'_>) -> PyResult<Py<PyAny>> {
    py_of(py, &Params::default())
}

#[pymodule]
fn _ahc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("BadInput", m.py().get_type::<BadInput>())?;
    m.add("SolverFailed", m.py().get_type::<SolverFailed>())?;
    m.add_class::<RunResult>()?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(static_, m)?)?;
    m.add_function(wrap_pyfunction!(size, m)?)?;
    m.add_function(wrap_pyfunction!(optimize, m)?)?;
    m.add_function(wrap_pyfunction!(operability, m)?)?;
    m.add_function(wrap_pyfunction!(study, m)?)?;
    m.add_function(wrap_pyfunction!(default_config, m)?)?;
    Ok(())
}
