//! Long calls from Python: the pipeline runs on a worker thread under an [`ahc::watch`] while the
//! calling thread, between short waits without the interpreter, checks Python's signals and
//! shows progress. Ctrl-C thus raises `KeyboardInterrupt` within one wait (the watch stops the
//! run at its next output sample) instead of when the run ends, and a notebook's progress bar
//! moves while the run computes.

use ahc::watch::Watch;
use pyo3::prelude::*;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

/// How long the calling thread waits between looks at signals and progress.
const POLL: Duration = Duration::from_millis(50);
/// How often, within [`POLL`], it looks whether the run has ended.
const NAP: Duration = Duration::from_millis(2);

/// The latest progress for the calling thread to show, and the stop Ctrl-C sets.
#[derive(Default)]
struct Shared {
    done: AtomicU64,
    total: AtomicU64,
    stop: AtomicBool,
    ended: AtomicBool,
}

impl Watch for Shared {
    fn advanced(&self, done: f64, total: f64) {
        self.done.store(done.to_bits(), Ordering::Relaxed);
        self.total.store(total.to_bits(), Ordering::Relaxed);
    }
    fn stop_requested(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

impl Shared {
    fn progress(&self) -> (f64, f64) {
        (
            f64::from_bits(self.done.load(Ordering::Relaxed)),
            f64::from_bits(self.total.load(Ordering::Relaxed)),
        )
    }
}

/// What a call shows while it runs: `ahc._progress.reporter(progress, label, unit)` makes it
/// from the call's `progress=` argument (None: a bar in a notebook only; True, False, or a
/// callable `f(done, total)`).
pub struct Shown<'py> {
    reporter: Option<Bound<'py, PyAny>>,
}

impl<'py> Shown<'py> {
    pub fn new(
        py: Python<'py>,
        progress: Option<&Bound<'py, PyAny>>,
        label: &str,
        unit: &str,
    ) -> PyResult<Self> {
        let reporter = py.import("ahc._progress")?.call_method1(
            "reporter",
            (
                progress.map_or_else(|| py.None().into_bound(py), Clone::clone),
                label,
                unit,
            ),
        )?;
        Ok(Shown {
            reporter: (!reporter.is_none()).then_some(reporter),
        })
    }

    fn show(&self, (done, total): (f64, f64)) -> PyResult<()> {
        match &self.reporter {
            Some(r) if total > 0.0 => r.call1((done, total)).map(|_| ()),
            _ => Ok(()),
        }
    }

    fn close(&self) -> PyResult<()> {
        match &self.reporter {
            Some(r) if r.hasattr("close")? => r.call_method0("close").map(|_| ()),
            _ => Ok(()),
        }
    }
}

/// Run `work` with a watch on a worker thread; meanwhile show its progress through `shown`
/// and answer signals. A signal's exception (Ctrl-C's `KeyboardInterrupt`) stops the run and
/// is raised once the worker has ended.
pub fn run<T: Send>(
    py: Python<'_>,
    shown: &Shown<'_>,
    work: impl FnOnce(Arc<dyn Watch>) -> T + Send,
) -> PyResult<T> {
    let shared = Arc::new(Shared::default());
    let outcome = std::thread::scope(|scope| {
        let (watch, ended) = (shared.clone(), shared.clone());
        let worker = scope.spawn(move || {
            let out = work(watch);
            ended.ended.store(true, Ordering::SeqCst);
            out
        });
        let mut interrupted = None;
        while !shared.ended.load(Ordering::SeqCst) {
            py.detach(|| {
                let mut waited = Duration::ZERO;
                while waited < POLL && !shared.ended.load(Ordering::SeqCst) {
                    std::thread::sleep(NAP);
                    waited += NAP;
                }
            });
            if let Err(e) = py.check_signals() {
                shared.stop.store(true, Ordering::SeqCst);
                interrupted = Some(e);
                break;
            }
            if let Err(e) = shown.show(shared.progress()) {
                shared.stop.store(true, Ordering::SeqCst);
                interrupted = Some(e);
                break;
            }
        }
        let out = py.detach(|| worker.join());
        (out, interrupted)
    });
    let closed = shown.close();
    match outcome {
        (_, Some(signal)) => Err(signal),
        (Ok(out), None) => closed.map(|()| out),
        (Err(panic), None) => std::panic::resume_unwind(panic),
    }
}
