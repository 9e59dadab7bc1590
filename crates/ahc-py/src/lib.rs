//! `import ahc`: the library's pipelines from Python. The module converts — keyword arguments
//! to ahc-io's `Sources` and lists, results to dicts and numpy arrays, errors to exceptions — and
//! computes nothing itself: every number comes from `ahc::pipeline` on inputs ahc-io loads, as
//! the CLI's do, so a summary here equals the CLI's `summary.json` bit for bit, and
//! `study(out=...)` and `optimize_families(out=...)` write the CLI's files with the same
//! writers. Long calls run on a worker
//! thread without the interpreter (`watch`), so several may run from Python threads at once,
//! a notebook shows their progress, and Ctrl-C stops them at once.
//!
//! The docstrings are the Python reference (`help(ahc.simulate)`); `python/ahc/__init__.pyi`
//! types the same signatures.

mod convert;
mod errors;
mod inputs;
mod result;
mod watch;

use ahc::design::optimize::Document;
use ahc::design::sizing::SizingOutcome;
use ahc::params::{ControlMode, Params};
use ahc::pipeline::{self, Scenario};
use ahc::watch::Watch;
use ahc_io::load;
use convert::json_to_py;
use errors::{BadInput, SolverFailed, bad_argument, io_err, json_err, py_err};
use inputs::{Inputs, checked_list, inputs, sheave_counts};
use pyo3::prelude::*;
use result::RunResult;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use watch::Shown;

/// `value` as Python objects (dicts, lists, floats) through its JSON form.
fn py_of(py: Python<'_>, value: &impl serde::Serialize) -> PyResult<Py<PyAny>> {
    json_to_py(py, &serde_json::to_value(value).map_err(json_err)?)
}

/// A callback for a sweep's per-item hook: each finished item tells `watch` how many of
/// `total` are done.
fn counting(watch: &Arc<dyn Watch>, total: usize) -> impl Fn() + Sync + '_ {
    let done = AtomicU64::new(0);
    move || {
        let k = done.fetch_add(1, Ordering::SeqCst) + 1;
        watch.advanced(k as f64, total as f64);
    }
}

/// Simulate one scenario of one design, as ``ahc simulate`` does.
///
/// Parameters
/// ----------
/// scenario : str
///     ``"static-hold"`` (drum held: the uncompensated reference), ``"drive-step"`` (open-loop
///     valve steps in still water), ``"heave"`` (LC1: hold the payload under ±1 m heave),
///     ``"landing"`` (LC2: lower it 5 m onto the seabed), ``"sea"`` (LC3: hold it in the
///     configured irregular sea, e.g. ``set={"sea.kind": "jonswap"}``), ``"splash"`` (LC4:
///     lower it on its lift line from in air through the splash zone) or ``"station"`` (LC3 on
///     the lift line that hangs it at ``lift.station_depth_m``).
/// sheaves : int, optional
///     Odd sheave count 3 … 41 (default ``rig.sheaves`` of the config, 7).
/// config : str, path or dict, optional
///     A TOML file, TOML text, or a dict of tables (``{"heave": {"amplitude_m": 2}}``); keys it
///     leaves out keep the embedded default (the paper's rig).
/// set : dict or list of str, optional
///     Overrides after ``config``: ``{"heave.amplitude_m": 2}`` or ``["heave.amplitude_m=2"]``.
/// duration : float, optional
///     Simulated time [s], 0 < duration ≤ 20000 (default: static-hold and heave 100 s, landing
///     60 s, drive-step 8 s; for sea the record after ``load_cases.sea_settling_s``, 1200 s).
/// command : float, optional
///     drive-step only: the valve command of the steps, −1 … 1 (default 0.5).
/// catalog : str or path, optional
///     A component catalogue (TOML); each list it has replaces the embedded one.
/// progress : bool or callable, optional
///     Show progress (simulated seconds): ``None`` (default) shows a bar in a notebook once the
///     call has taken a second, ``True`` also elsewhere (on stderr), ``False`` never; a callable
///     is called as ``progress(done, total)``.
///
/// Returns
/// -------
/// ahc.Result
///     ``.summary`` (the keys of ``summary.json``), ``.timeseries`` (numpy arrays of the
///     ``timeseries.csv`` columns), ``.manifest``, ``.to_pandas()``, ``.plot()``.
///
/// Raises
/// ------
/// ahc.BadInput
///     A value out of range, an unknown key or scenario (``.key``, ``.value``, ``.allowed``).
/// ahc.SolverFailed
///     The integrator could not go on (``.t`` [s], ``.reason``).
/// KeyboardInterrupt
///     Ctrl-C: the run stops within a fifth of a second.
///
/// Examples
/// --------
/// >>> run = ahc.simulate("heave", sheaves=7, set={"heave.amplitude_m": 1.5})
/// >>> run.summary["compensation_efficiency"]
/// 0.9968...
/// >>> run.timeseries["payload_m"].max()
#[pyfunction]
#[pyo3(signature = (scenario, sheaves=None, config=None, set=None, duration=None, command=None, catalog=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn simulate(
    py: Python<'_>,
    scenario: &str,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    duration: Option<f64>,
    command: Option<f64>,
    catalog: Option<PathBuf>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<RunResult> {
    let scenario = Scenario::from_name(scenario).map_err(|e| py_err(py, e))?;
    let Inputs {
        params,
        catalog,
        sources,
    } = inputs(py, config, set, catalog)?;
    let n = sheaves.unwrap_or(params.rig.sheaves);
    let total = pipeline::simulated_seconds(&params, scenario, duration);
    let shown = Shown::new(
        py,
        progress,
        &format!("simulate {}", scenario.name()),
        "s simulated",
    )?;
    let run = watch::run(py, &shown, |w| {
        ahc::watch::simulated(w, total, || {
            pipeline::simulate(&params, &catalog, scenario, n, duration, command)
        })
    })?
    .map_err(|e| py_err(py, e))?;
    let manifest = ahc_io::manifest::scenario_manifest(
        &format!("ahc.simulate(\"{}\", sheaves={n})", scenario.name()),
        &sources,
        &params,
        &run,
    );
    RunResult::of(py, &run, &manifest)
}

/// Static dimensioning per sheave count (paper §3.1, Table 3), as ``ahc static --json``.
///
/// Parameters
/// ----------
/// sheaves : int or list of int, optional
///     Odd sheave counts 3 … 41 (default 3, 5, 7, 9, 11, 13).
/// config, set
///     As for :func:`simulate`.
///
/// Returns
/// -------
/// list of dict
///     Per count: ``sheaves``, ``falls``, wire tensions [N] (``fall_tension_n``,
///     ``lead_tension_n``, …), ``drum_torque_nm``, ``slip_limit_n``, ``slip_margin`` (≥ 1),
///     ``d_over_d``, ``wire_safety_factor`` and the paper's Table 3 values under ``paper``.
///
/// Raises
/// ------
/// ahc.BadInput
///     A sheave count that is even, out of range or given twice; a bad config value.
///
/// Examples
/// --------
/// >>> [round(d["fall_tension_n"]) for d in ahc.static(sheaves=[3, 7])]
/// [43212, ...]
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

/// Hydraulic sizing from the catalogues per sheave count (paper §4.1, Table 2), as
/// ``ahc size --json``.
///
/// Parameters
/// ----------
/// sheaves : int or list of int, optional
///     Odd sheave counts 3 … 41 (default 3, 5, 7, 9, 11, 13).
/// config, set, catalog
///     As for :func:`simulate`.
///
/// Returns
/// -------
/// list of dict
///     Per count the chain: ``gearbox`` (``name``, ``ratio``), ``motor`` (``count``,
///     ``displacement_per_motor_cm3``), ``valves``, ``hpu``, ``duty`` (speeds [m/s], drum
///     [rpm]), ``installed_power_kw``, ``hydraulic_cost``; ``{"sheaves", "error"}`` where the
///     catalogue has no drive that fits.
///
/// Raises
/// ------
/// ahc.BadInput
///     A bad sheave count, config value or catalogue.
///
/// Examples
/// --------
/// >>> ahc.size(sheaves=3)[0]["gearbox"]["ratio"]
/// 16.0
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None))]
fn size(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
) -> PyResult<Py<PyAny>> {
    let i = inputs(py, config, set, catalog)?;
    let sized = pipeline::sizings(&i.params, &i.catalog, &sheave_counts(py, sheaves)?);
    let rows: Vec<_> = sized
        .iter()
        .map(|(n, r)| SizingOutcome::of(*n, r))
        .collect();
    py_of(py, &rows)
}

/// Design optimization (paper §6.2, Table 4), as ``ahc optimize``: every candidate sized,
/// simulated in LC1 and LC2 and costed; the cheapest that passes wins.
///
/// Parameters
/// ----------
/// sheaves : int or list of int, optional
///     Odd sheave counts 3 … 41 (default 3, 5, 7, 9, 11, 13).
/// config, set, catalog
///     As for :func:`simulate`.
/// space : bool
///     Search sheave count × catalogue drum × gear ratio, not only the sheave counts.
/// sampled : bool
///     Simulate with the sampled 1 kHz controller (default: the continuous mode, faster).
/// progress : bool or callable, optional
///     As for :func:`simulate`, in candidates.
///
/// Returns
/// -------
/// dict
///     The document of ``optimize.json``: ``candidates`` (each with ``sheaves``, ``cost``,
///     ``feasible``, ``verdict``, ``lc1``/``lc2`` summaries), ``best``, ``wall_time_s``.
///
/// Raises
/// ------
/// ahc.BadInput
///     A bad sheave count, config value or catalogue.
/// KeyboardInterrupt
///     Ctrl-C stops every candidate.
///
/// Examples
/// --------
/// >>> ahc.optimize(sheaves=[3, 5])["best"]["sheaves"]
/// 3
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, space=false, sampled=false, progress=None))]
#[allow(clippy::too_many_arguments)]
fn optimize(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    space: bool,
    sampled: bool,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let i = inputs(py, config, set, catalog)?;
    let counts = sheave_counts(py, sheaves)?;
    let mode = ControlMode::sampled_if(sampled);
    let total = pipeline::design_sweep_len(&counts, space, &i.catalog, None);
    let shown = Shown::new(py, progress, "optimize", "candidates")?;
    let start = std::time::Instant::now();
    let o = watch::run(py, &shown, |w| {
        ahc::watch::watched(w.clone(), || {
            pipeline::design_sweep(
                &i.params,
                &i.catalog,
                &counts,
                space,
                mode,
                &counting(&w, total),
            )
        })
    })?;
    py_of(py, &Document::of(&o, start.elapsed().as_secs_f64()))
}

/// The compensation families side by side (docs/model.md §15.5–15.6), as
/// ``ahc optimize --families``: every family sized, tuned, simulated in LC1 and LC2 and costed
/// over its life (components plus the HPU's discounted energy) for every sheave count; the
/// cheapest that passes wins; then every family's LC1 efficiency against the heave amplitude
/// on the winner's sheave count.
///
/// Parameters
/// ----------
/// sheaves : int or list of int, optional
///     Odd sheave counts 3 … 41 (default 3, 5, 7, 9, 11, 13).
/// config, set, catalog
///     As for :func:`simulate`; ``[cost]`` sets the life-cycle cost, ``[compensator]`` the
///     passive and semi-active families' gas springs.
/// families : str or list of str, optional
///     ``"active"``, ``"passive"``, ``"semi-active"``, as a comma list or a list, each at most
///     once (default all three, ``"active,passive,semi-active"``).
/// sampled : bool
///     Simulate with the sampled 1 kHz controller (default: the continuous mode, faster).
/// out : str or path, optional
///     Also write the files of ``ahc optimize --families --out`` there — ``families.json``,
///     ``families.html``, ``plots/families_efficiency.svg|png``,
///     ``plots/families_efficiency_band.svg|png``, ``manifest.json`` — whole or not at all
///     (checked before any work).
/// progress : bool or callable, optional
///     As for :func:`simulate`, in candidates.
///
/// Returns
/// -------
/// dict
///     The document of ``families.json``: ``candidates`` (each an :func:`optimize` candidate
///     with ``family`` and ``life_cycle``: ``components``, ``energy_per_year``, ``energy``,
///     ``total``), ``best`` (the winner's index, or ``None`` with ``best_reason``),
///     ``efficiency_by_amplitude`` and ``efficiency_by_period`` (``sheaves``; ``points``,
///     each ``family``, ``amplitude_m`` [m], ``period_s`` [s], ``compensation_efficiency``
///     or ``None`` with its reason, ``hpu_mean_power_w`` [W]) and ``wall_time_s``.
///
/// Raises
/// ------
/// ahc.BadInput
///     An unknown family or one given twice (``.key`` ``"families"``), a bad sheave count,
///     config value or catalogue, or an ``out`` that is not a directory ahc may replace.
/// OSError
///     A file of ``out`` cannot be written.
/// KeyboardInterrupt
///     Ctrl-C stops every candidate.
///
/// Examples
/// --------
/// >>> doc = ahc.optimize_families(sheaves=3, families="active,passive")
/// >>> c = doc["candidates"][doc["best"]]
/// >>> c["family"], round(c["life_cycle"]["total"], 2)
/// ('active', 97.47)
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, families=None, sampled=false, out=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn optimize_families(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    families: Option<&Bound<'_, PyAny>>,
    sampled: bool,
    out: Option<PathBuf>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let kinds = family_kinds(py, families)?;
    let i = inputs(py, config, set, catalog)?;
    let counts = sheave_counts(py, sheaves)?;
    let dir = out
        .as_deref()
        .map(ahc_io::RunDir::prepare)
        .transpose()
        .map_err(|e| io_err(py, e))?;
    let mode = ControlMode::sampled_if(sampled);
    let shown = Shown::new(py, progress, "optimize families", "candidates")?;
    let start = std::time::Instant::now();
    let run = watch::run(py, &shown, |w| {
        ahc::watch::watched(w.clone(), || {
            let done = counting(&w, kinds.len() * counts.len());
            pipeline::families(&i.params, &i.catalog, &counts, &kinds, mode, &done)
        })
    })?
    .map_err(|e| py_err(py, e))?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(dir) = dir {
        py.detach(|| ahc_io::families::write_families(dir, &run, &i.params, &i.sources, wall))
            .map_err(|e| io_err(py, e))?;
    }
    let doc = ahc_io::families::families_document(&run, Some(wall)).map_err(|e| io_err(py, e))?;
    json_to_py(py, &doc)
}

/// The families of `families`: a comma list or a list of names (default all three), checked
/// as the CLI checks `--families`.
fn family_kinds(
    py: Python<'_>,
    families: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<ahc::params::CompensatorKind>> {
    use ahc::params::CompensatorKind;
    let spec = match families {
        None => CompensatorKind::NAMES.join(","),
        Some(f) => match f.extract::<String>() {
            Ok(s) => s,
            Err(_) => f
                .extract::<Vec<String>>()
                .map_err(|_| {
                    bad_argument(
                        py,
                        "families",
                        f.to_string(),
                        "a comma list or a list of active, passive, semi-active",
                    )
                })?
                .join(","),
        },
    };
    ahc::design::families::parse_families(&spec, "families").map_err(|e| py_err(py, e))
}

/// Operability (docs/seas.md §9), as ``ahc operability``: every (Hs, Tp) cell a load case 3
/// run on one design; per cell η_rms and the first failed requirement.
///
/// Parameters
/// ----------
/// sheaves : int, optional
///     One odd sheave count (default ``rig.sheaves``, 7).
/// config, set, catalog
///     As for :func:`simulate`.
/// hs : list of float, optional
///     Significant wave heights [m], each 0.05 … 20 (default 0.5 … 4 by 0.5, or the scatter's).
/// tp : list of float, optional
///     Peak periods [s], each 2 … 30 (default 4 … 16 by 2, or the scatter's).
/// duration : float, optional
///     Record of every cell after settling [s] (default ``load_cases.sea_duration_s``, 1200).
/// scatter : str or path, optional
///     A wave scatter diagram, CSV ``hs_m,tp_s,probability``: weights the passing cells into
///     ``operability_percent``.
/// sampled : bool
///     Simulate with the sampled 1 kHz controller (default: the continuous mode).
/// progress : bool or callable, optional
///     As for :func:`simulate`, in sea states.
///
/// Returns
/// -------
/// dict
///     The document of ``operability.json``: settings, ``cells`` (``hs_m``, ``tp_s``,
///     ``simulated``, ``pass``, ``measured`` with ``rms_efficiency`` …, ``failing``), and
///     ``operability_percent`` with a scatter.
///
/// Raises
/// ------
/// ahc.BadInput
///     A bad sheave count, Hs or Tp list, duration, scatter file or config value.
/// KeyboardInterrupt
///     Ctrl-C stops every cell.
///
/// Examples
/// --------
/// >>> doc = ahc.operability(sheaves=7, hs=[1.0, 4.0], tp=[9.0], duration=60.0)
/// >>> [c["pass"] for c in doc["cells"]]
/// [True, False]
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, hs=None, tp=None, duration=None, scatter=None, sampled=false, progress=None))]
#[allow(clippy::too_many_arguments)]
fn operability(
    py: Python<'_>,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    hs: Option<Vec<f64>>,
    tp: Option<Vec<f64>>,
    duration: Option<f64>,
    scatter: Option<PathBuf>,
    sampled: bool,
    progress: Option<&Bound<'_, PyAny>>,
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
    let run = pipeline::OperabilityRun {
        grid: &grid,
        duration_s: duration,
        mode: ControlMode::sampled_if(sampled),
        scatter: scatter.as_ref(),
        shard: None,
    };
    let shown = Shown::new(py, progress, "operability", "sea states")?;
    let o = watch::run(py, &shown, |w| {
        ahc::watch::watched(w.clone(), || {
            let cells = counting(&w, grid.cells());
            pipeline::operability(&i.params, &i.catalog, n, &run, &cells)
        })
    })?
    .map_err(|e| py_err(py, e))?;
    py_of(py, &o)
}

/// A subsea lift on one design, as ``ahc lift`` (docs/model.md §13.3): in air, through the
/// splash zone, holding at every station depth with the hook's and the payload's feedback,
/// and landing on the seabed at ``environment.water_depth_m`` — every phase on the lift line
/// that puts the payload where it starts, all on the drive the heaviest phase needs, in the
/// configured sea.
///
/// Parameters
/// ----------
/// sheaves : int, optional
///     One odd sheave count (default ``rig.sheaves``, 7; the embedded catalogue sizes the
///     default sea's lift drive for 3).
/// config, set, catalog
///     As for :func:`simulate`.
/// depths : list of float
///     Station depths [m below the mean water level], each above the seabed (default
///     100, 500, 1000, 2000).
/// duration : float, optional
///     Record of every hold after its settling [s] (default ``load_cases.sea_duration_s``).
/// progress : bool or callable, optional
///     As for :func:`simulate`, in phases.
///
/// Returns
/// -------
/// dict
///     The document of ``lift.json``: ``sizing``, ``phases`` (each with ``label``,
///     ``feedback``, ``line_length_m``, ``natural_period_s``, ``lumped_period_s`` and its
///     load case's ``summary`` with the ``line`` block), ``period_curve``, ``wave_band_s``,
///     ``peak_period_s``.
///
/// Raises
/// ------
/// ahc.BadInput
///     A bad sheave count, a station at or below the seabed, a bad duration or config value.
/// ahc.SolverFailed
///     A phase's simulation failed (with the time and the reason).
/// KeyboardInterrupt
///     Ctrl-C stops every phase.
///
/// Examples
/// --------
/// >>> doc = ahc.lift(sheaves=3, depths=[500.0], duration=60.0)
/// >>> [(p["label"], p["feedback"]) for p in doc["phases"]][2]
/// ('station 500 m', 'hook')
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, depths=None, duration=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn lift(
    py: Python<'_>,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    depths: Option<Vec<f64>>,
    duration: Option<f64>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let i = inputs(py, config, set, catalog)?;
    let n = sheaves.unwrap_or(i.params.rig.sheaves);
    let depths = depths.unwrap_or_else(|| vec![100.0, 500.0, 1000.0, 2000.0]);
    let phases = 3 + 2 * depths.len();
    let shown = Shown::new(py, progress, "lift", "phases")?;
    let run = watch::run(py, &shown, |w| {
        ahc::watch::watched(w.clone(), || {
            let done = counting(&w, phases);
            pipeline::lift(&i.params, &i.catalog, n, &depths, duration, &done)
        })
    })?
    .map_err(|e| py_err(py, e))?;
    py_of(py, &run)
}

/// A lift plan, as ``ahc plan``: per phase and peak period the largest Hs at which every
/// criterion (slack, dynamic amplification, line and wire capacity, snap loads, contact speed)
/// holds on its most probable maximum over many seeds (OPLIM, docs/plan.md).
///
/// Parameters
/// ----------
/// sheaves : int, optional
///     One odd sheave count (default ``rig.sheaves``, 7; the embedded catalogue sizes the
///     default sea's lift drive for 3).
/// config, set, catalog
///     As for :func:`simulate`.
/// phases : list of str
///     ``"sea"`` (load case 3 on the rig), ``"in-air"``, ``"splash"``, ``"station"`` (at
///     ``lift.station_depth_m``), ``"station:DEPTH_M"``, ``"landing"`` (default splash, station,
///     landing).
/// tp : list of float
///     Peak periods [s], each 2 … 30 (default 6, 8, 10).
/// hs : list of float, optional
///     Run only these Hs [m] instead of the bisection.
/// seeds : int, optional
///     Seeds per sea state, at least 5 (default ``plan.seeds``, 20).
/// duration : float, optional
///     Reference period of a stationary phase [s] (default
///     ``load_cases.reference_period_s``, 10800), at least 10 zero-crossing periods.
/// alpha : str or path, optional
///     α table CSV ``planned_duration_h,hs_m,alpha``: OPWF = α·OPLIM.
/// planned_hours : float, optional
///     Planned duration the α table is read at [h] (default ``plan.planned_duration_h``).
/// scatter : str or path, optional
///     Wave scatter diagram CSV ``hs_m,tp_s,probability``: the share of it in which the lift
///     may start (``workable_percent``).
/// sampled : bool
///     The sampled 1 kHz controller (default ``False``: its continuous equivalent).
/// screen : bool
///     Start each stationary phase's search from the frequency-domain screen (default
///     ``plan.screen``, true).
/// early_stop : bool
///     Run each sea state's seeds in batches of 5 and stop once every criterion's verdict is
///     decided by its interval; ``seeds`` is then the most (default ``plan.early_stop``,
///     false).
/// progress : bool or callable, optional
///     As for :func:`simulate`, in seed runs.
///
/// Returns
/// -------
/// dict
///     The document of ``plan.json``: ``settings``, ``lift_sizing``/``sea_sizing``, and
///     ``cells`` (one per phase and Tp: ``oplim_hs_m``, ``governing``, ``opwf_hs_m`` with an α
///     table, and every sea state run with its ``criteria``, ``extremes`` and ``seeds``).
///
/// Raises
/// ------
/// ahc.BadInput
///     A bad phase, peak period, seed count, reference period shorter than 10 zero-crossing
///     periods, an α table that does not cover the planned duration, or a bad config value.
/// ahc.SolverFailed
///     A seed's simulation failed (with the time and the reason).
/// KeyboardInterrupt
///     Ctrl-C stops every seed.
///
/// Examples
/// --------
/// >>> doc = ahc.plan(sheaves=7, phases=["sea"], tp=[8.0], hs=[1.0], seeds=5, duration=120.0)
/// >>> doc["cells"][0]["evaluations"][0]["criteria"]["statistic"]
/// "most probable maximum (Gumbel mode) of 5 seeds' maxima over 120 s"
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, phases=None, tp=None, hs=None, seeds=None, duration=None, alpha=None, planned_hours=None, scatter=None, sampled=false, screen=None, early_stop=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn plan(
    py: Python<'_>,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    phases: Option<Vec<String>>,
    tp: Option<Vec<f64>>,
    hs: Option<Vec<f64>>,
    seeds: Option<u32>,
    duration: Option<f64>,
    alpha: Option<PathBuf>,
    planned_hours: Option<f64>,
    scatter: Option<PathBuf>,
    sampled: bool,
    screen: Option<bool>,
    early_stop: Option<bool>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    use ahc::design::plan::PlanPhase;
    let mut i = inputs(py, config, set, catalog)?;
    let bad = |e: ahc::Error| py_err(py, e);
    let p = &mut i.params;
    ahc::design::plan::Overrides {
        seeds: seeds.map(|n| (n, "seeds")),
        reference_period_s: duration.map(|d| (d, "duration")),
        planned_duration_h: planned_hours.map(|h| (h, "planned_hours")),
        sampled,
        screen,
        early_stop,
    }
    .apply(p)
    .map_err(bad)?;
    let n = sheaves.unwrap_or(p.rig.sheaves);
    let names = phases.unwrap_or_else(|| {
        (ahc::design::plan::DEFAULT_PHASES.split(','))
            .map(String::from)
            .collect()
    });
    let phases = names
        .iter()
        .map(|t| PlanPhase::parse(t, p, "phases"))
        .collect::<ahc::Result<Vec<_>>>()
        .map_err(bad)?;
    let tp = tp.unwrap_or_else(|| {
        (ahc::design::plan::DEFAULT_TP_S.split(','))
            .map(|t| t.parse().expect("the default peak periods are numbers"))
            .collect()
    });
    let alpha = load::plan_alpha(&i.sources, p, alpha.as_deref().map(|a| (a, "alpha")))
        .map_err(|e| io_err(py, e))?;
    let scatter = scatter
        .map(|path| load::scatter(&path, "scatter").map_err(|e| io_err(py, e)))
        .transpose()?;
    let params = i.params.clone();
    let total =
        ahc::design::plan::seed_runs_at_most(&params, phases.len() * tp.len(), &tp, hs.as_deref());
    let shown = Shown::new(py, progress, "plan", "seed runs")?;
    let run = watch::run(py, &shown, |w| {
        ahc::watch::watched(w.clone(), || {
            let done = counting(&w, total);
            pipeline::plan(
                &params,
                &i.catalog,
                n,
                &phases,
                &tp,
                hs.as_deref(),
                alpha.as_ref(),
                scatter.as_ref(),
                None,
                ahc::design::plan::Hooks::progress(&done),
            )
        })
    })?
    .map_err(|e| py_err(py, e))?;
    py_of(py, &run)
}

/// Tune the cascade gains of one design for LC1, as ``ahc tune``: Nelder–Mead on the three
/// gains, keeping every LC1 requirement and a 6 dB gain margin (the doubled gains must pass).
///
/// Parameters
/// ----------
/// sheaves : int, optional
///     One odd sheave count (default ``rig.sheaves``, 7).
/// config, set, catalog
///     As for :func:`simulate`.
/// iterations : int
///     Simplex steps, 1 … 10000 (default 40; each step is one or two LC1 runs).
/// progress : bool or callable, optional
///     As for :func:`simulate`, in simplex steps.
///
/// Returns
/// -------
/// dict
///     ``sheaves``; ``derived`` and ``tuned`` gains (``position_gain_1_s`` [1/s],
///     ``speed_loop_gain`` [-], ``speed_integral_time_s`` [s], ``anti_windup_time_s`` [s]);
///     ``derived_efficiency``, ``tuned_efficiency``, ``doubled_gain_efficiency`` (LC1 η);
///     ``evaluations`` (LC1 runs). Put the tuned gains in a config with
///     ``controller.gains = "manual"``.
///
/// Raises
/// ------
/// ahc.BadInput
///     A bad sheave count, iteration count, config value or catalogue.
/// KeyboardInterrupt
///     Ctrl-C stops the search.
///
/// Examples
/// --------
/// >>> t = ahc.tune(sheaves=3, iterations=10)
/// >>> t["tuned_efficiency"] >= t["derived_efficiency"]
/// True
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, iterations=40, progress=None))]
#[allow(clippy::too_many_arguments)]
fn tune(
    py: Python<'_>,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    iterations: u64,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    if !(1..=10_000).contains(&iterations) {
        return Err(bad_argument(
            py,
            "iterations",
            iterations.to_string(),
            "1 <= iterations <= 10000",
        ));
    }
    let i = inputs(py, config, set, catalog)?;
    let n = sheaves.unwrap_or(i.params.rig.sheaves);
    Params::check_sheaves("sheaves", n).map_err(|e| py_err(py, e))?;
    let label = format!("tune {n} sheaves (LC1 runs)");
    let shown = Shown::new(py, progress, &label, "simplex steps")?;
    let t = watch::run(py, &shown, |w| {
        ahc::watch::watched(w, || {
            pipeline::tune(&i.params, &i.catalog, n, iterations, &|| {})
        })
    })?
    .map_err(|e| py_err(py, e))?;
    py_of(py, &t)
}

/// Export the plant of one design as an FMI 2.0 FMU (Model Exchange and Co-Simulation in one
/// file), as ``ahc export-fmu``; the drive is chosen as :func:`simulate` chooses it.
///
/// Parameters
/// ----------
/// out : str or path
///     The FMU file to write, ending in ``.fmu`` (an existing one is replaced, whole).
/// sheaves : int, optional
///     One odd sheave count (default ``rig.sheaves``, 7).
/// config, set, catalog
///     As for :func:`simulate`; the config becomes the FMU's parameters.
/// binary : str or path, optional
///     The FMU's shared library ``libahc_fmu.so`` (default: ``$AHC_FMU_LIBRARY``, else next to
///     the ``ahc`` command on ``PATH`` or in its ``deps/``, where ``cargo build --release -p
///     ahc-cli`` puts it).
///
/// Returns
/// -------
/// dict
///     ``fmu`` (the path), ``guid``, ``sheaves``, ``variables``, ``continuous_states``,
///     ``binary``, ``size_bytes`` — what ``ahc export-fmu --json`` prints.
///
/// Raises
/// ------
/// ahc.BadInput
///     ``out`` not ending in ``.fmu``, no shared library found, a bad config value.
/// OSError
///     The file cannot be written.
///
/// Examples
/// --------
/// >>> ahc.export_fmu("out/ahc.fmu", sheaves=7)["variables"]
/// 175
#[pyfunction]
#[pyo3(signature = (out, sheaves=None, config=None, set=None, catalog=None, binary=None))]
fn export_fmu(
    py: Python<'_>,
    out: PathBuf,
    sheaves: Option<u32>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    binary: Option<PathBuf>,
) -> PyResult<Py<PyAny>> {
    use ahc_io::fmu;
    fmu::check_out(&out).map_err(|e| io_err(py, e))?;
    let i = inputs(py, config, set, catalog)?;
    let n = sheaves.unwrap_or(i.params.rig.sheaves);
    let binary = match binary {
        Some(b) if b.is_file() => b,
        Some(b) => {
            let shown = b.display().to_string();
            return Err(bad_argument(
                py,
                "binary",
                shown,
                "the path of libahc_fmu.so",
            ));
        }
        None => fmu_binary(py)?,
    };
    let library = fmu::Library::File(binary);
    let exported = py
        .detach(|| fmu::export(&i.params, &i.catalog, n, &out, &library))
        .map_err(|e| io_err(py, e))?;
    json_to_py(py, &exported.document(&out, &library))
}

/// The FMU's shared library as the CLI finds it, with the `ahc` command on `PATH` as the
/// executable it looks next to.
fn fmu_binary(py: Python<'_>) -> PyResult<PathBuf> {
    let on_path = std::env::var_os("PATH")
        .map(|paths| {
            std::env::split_paths(&paths)
                .map(|d| d.join("ahc"))
                .find(|p| p.is_file())
        })
        .unwrap_or_default();
    let exe = on_path.unwrap_or_else(|| PathBuf::from("ahc"));
    ahc_io::fmu::locate_binary(&exe).map_err(|e| io_err(py, e))
}

/// The paper's whole study as data, as ``ahc study``: static designs, sizings, the
/// optimization, and the chosen design's LC1 and LC2 with the sampled controller.
///
/// Parameters
/// ----------
/// sheaves : int or list of int, optional
///     Odd sheave counts 3 … 41 (default 3, 5, 7, 9, 11, 13).
/// config, set, catalog
///     As for :func:`simulate`.
/// out : str or path, optional
///     Also write every file of ``ahc study --out`` there — figures, ``report.html``,
///     ``manifest.json`` — whole or not at all (checked before any work).
/// progress : bool or callable, optional
///     As for :func:`simulate`, in candidates.
///
/// Returns
/// -------
/// dict
///     ``static``, ``sizing``, ``optimization`` (``optimize.json``), ``failures``, and
///     ``chosen`` (``sheaves``, ``lc1``, ``lc2``, ``reference`` summaries) or
///     ``chosen_reason``; ``out`` with ``out``.
///
/// Raises
/// ------
/// ahc.BadInput
///     Bad input, or an ``out`` that is not a directory ahc may replace.
/// ahc.SolverFailed
///     A chosen run failed.
/// OSError
///     A file of ``out`` cannot be written.
/// KeyboardInterrupt
///     Ctrl-C stops the study.
///
/// Examples
/// --------
/// >>> ahc.study(sheaves=[3], out="out/study")["chosen"]["lc1"]["compensation_efficiency"]
#[pyfunction]
#[pyo3(signature = (sheaves=None, config=None, set=None, catalog=None, out=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn study(
    py: Python<'_>,
    sheaves: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    catalog: Option<PathBuf>,
    out: Option<PathBuf>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let i = inputs(py, config, set, catalog)?;
    let counts = sheave_counts(py, sheaves)?;
    let dir = out
        .as_deref()
        .map(ahc_io::RunDir::prepare)
        .transpose()
        .map_err(|e| io_err(py, e))?;
    let start = std::time::Instant::now();
    let shown = Shown::new(py, progress, "study", "candidates")?;
    let r = watch::run(py, &shown, |w| {
        ahc::watch::watched(w.clone(), || {
            let candidates = counting(&w, counts.len());
            pipeline::study(&i.params, &i.catalog, &counts, &candidates)
        })
    })?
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
            // The documents of `heave/summary.json` and `landing/summary.json`, drive included.
            let summary = |run: &pipeline::ScenarioRun| {
                ahc_io::scenario_files::summary_document(run).map_err(|e| io_err(py, e))
            };
            doc["chosen"] = serde_json::json!({
                "sheaves": c.lc1.sheaves,
                "lc1": summary(&c.lc1)?,
                "lc2": summary(&c.lc2)?,
                "reference": c.reference(),
            })
        }
        None => doc["chosen_reason"] = "no candidate passes every requirement".into(),
    }
    json_to_py(py, &doc)
}

/// The embedded default config (the paper's rig), as ``ahc init`` writes it.
///
/// Returns
/// -------
/// dict
///     Every key, by section: ``{"rig": {"sheaves": 7, …}, "heave": {"amplitude_m": 1.0, …}}``;
///     ``ahc.ConfigKey`` (in the stubs) lists the keys with their meaning and unit.
///
/// Examples
/// --------
/// >>> ahc.default_config()["payload"]["mass_kg"]
/// 10000.0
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
    m.add_function(wrap_pyfunction!(optimize_families, m)?)?;
    m.add_function(wrap_pyfunction!(operability, m)?)?;
    m.add_function(wrap_pyfunction!(lift, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(tune, m)?)?;
    m.add_function(wrap_pyfunction!(export_fmu, m)?)?;
    m.add_function(wrap_pyfunction!(study, m)?)?;
    m.add_function(wrap_pyfunction!(default_config, m)?)?;
    Ok(())
}
