//! A front end's watch over a long run: how far it got, and whether to stop. A pipeline runs its
//! work inside [`watched`] (or [`simulated`]) on the calling thread; the integration loop then
//! reports each run's simulated time to the watch and asks it at every output sample whether to
//! go on. A progress bar thus moves and Ctrl-C stops a run within one output interval, while the
//! library neither prints nor knows about terminals or signals. Without a watch nothing is
//! reported and nothing stops, and a watched run computes the same numbers bit for bit.

use crate::{Error, Result};
use std::cell::RefCell;
use std::sync::Arc;

/// What a front end learns while a pipeline runs, and how it asks the run to stop.
pub trait Watch: Send + Sync {
    /// `done` of `total` units of work: simulated seconds of a scenario, iterations of a search.
    /// Called often (every output sample): it should only store the numbers.
    fn advanced(&self, done: f64, total: f64);
    /// Whether the caller wants the run to end; the run then fails with [`Error::Stopped`].
    fn stop_requested(&self) -> bool;
}

/// How the runs inside a scope count towards its watch.
#[derive(Debug, Clone, Copy)]
enum Count {
    /// Simulated seconds of every run, one after another, against the `total` expected.
    SimulatedTime { total: f64, finished: f64 },
    /// Runs only ask whether to stop; the pipeline reports its own progress.
    StopOnly,
}

struct Scope {
    watch: Arc<dyn Watch>,
    count: Count,
}

thread_local! {
    static SCOPES: RefCell<Vec<Scope>> = const { RefCell::new(Vec::new()) };
}

/// Removes its scope when the work ends, by return or by panic.
struct Installed;

impl Drop for Installed {
    fn drop(&mut self) {
        SCOPES.with_borrow_mut(|s| s.pop());
    }
}

fn within<T>(watch: Arc<dyn Watch>, count: Count, f: impl FnOnce() -> T) -> T {
    SCOPES.with_borrow_mut(|s| s.push(Scope { watch, count }));
    let _installed = Installed;
    f()
}

/// Run `f` with its runs asking `watch` whether to stop; a pipeline that counts its own work (a
/// search's iterations) reports it through [`current`].
pub fn watched<T>(watch: Arc<dyn Watch>, f: impl FnOnce() -> T) -> T {
    within(watch, Count::StopOnly, f)
}

/// [`watched`], and every run in `f` also tells `watch` its simulated seconds, one run after
/// another, against `total_s` (the sum of the runs' durations).
pub fn simulated<T>(watch: Arc<dyn Watch>, total_s: f64, f: impl FnOnce() -> T) -> T {
    let count = Count::SimulatedTime {
        total: total_s,
        finished: 0.0,
    };
    within(watch, count, f)
}

/// The watch of this thread, for a pipeline to report to or to hand to its worker threads.
pub fn current() -> Option<Arc<dyn Watch>> {
    SCOPES.with_borrow(|s| s.last().map(|scope| scope.watch.clone()))
}

/// `f` under [`watched`] when there is a `watch`: what each worker thread of a parallel sweep
/// does with the watch of the thread that started the sweep, so Ctrl-C stops every cell.
pub fn on_worker<T>(watch: Option<&Arc<dyn Watch>>, f: impl FnOnce() -> T) -> T {
    match watch {
        Some(w) => watched(w.clone(), f),
        None => f(),
    }
}

/// A run of this thread reached `elapsed_s` of simulated time (at `t`): tell the watch, and
/// stop when it asks to.
pub(crate) fn reached(t: f64, elapsed_s: f64) -> Result<()> {
    SCOPES.with_borrow(|s| {
        let Some(scope) = s.last() else {
            return Ok(());
        };
        if scope.watch.stop_requested() {
            return Err(Error::Stopped { t });
        }
        if let Count::SimulatedTime { total, finished } = scope.count {
            scope
                .watch
                .advanced((finished + elapsed_s).min(total), total);
        }
        Ok(())
    })
}

/// A run of this thread ended after `simulated_s`: the next one counts on from there.
pub(crate) fn finished(simulated_s: f64) {
    SCOPES.with_borrow_mut(|s| {
        if let Some(Scope {
            count: Count::SimulatedTime { finished, .. },
            ..
        }) = s.last_mut()
        {
            *finished += simulated_s;
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicBool, Ordering};

    #[derive(Default)]
    struct Log {
        seen: Mutex<Vec<(f64, f64)>>,
        stop: AtomicBool,
    }

    impl Watch for Log {
        fn advanced(&self, done: f64, total: f64) {
            self.seen.lock().unwrap().push((done, total));
        }
        fn stop_requested(&self) -> bool {
            self.stop.load(Ordering::SeqCst)
        }
    }

    #[test]
    fn runs_count_on_one_after_another_and_stop_when_asked() {
        let log = Arc::new(Log::default());
        simulated(log.clone(), 3.0, || {
            reached(0.0, 1.0).unwrap();
            finished(2.0);
            reached(0.0, 0.5).unwrap();
            assert!(current().is_some());
            // Inside a scope that does not count simulated time nothing is reported.
            watched(log.clone(), || reached(0.0, 9.0).unwrap());
            log.stop.store(true, Ordering::SeqCst);
            assert_eq!(reached(1.25, 0.6), Err(Error::Stopped { t: 1.25 }));
        });
        assert_eq!(*log.seen.lock().unwrap(), vec![(1.0, 3.0), (2.5, 3.0)]);
        assert!(current().is_none());
        // Outside every scope nothing stops.
        assert_eq!(reached(0.0, 1.0), Ok(()));
    }
}
