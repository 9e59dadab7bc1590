//! Progress of a long command on stderr: indicatif's bar on a terminal; otherwise (a pipe, a log
//! file, a batch job) a plain line when it starts showing, every few seconds from a timer — also
//! while one slow candidate runs — and at the end, so a long run is never silent
//! (docs/outputs.md §3). Sweeps show it at once; a single run only once it has taken a second,
//! so a quick one prints nothing extra; `--quiet` shows nothing.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// Time between plain progress lines.
const LINE_INTERVAL: Duration = Duration::from_secs(3);
/// How long a single run goes before its progress shows.
const SINGLE_RUN_DELAY: Duration = Duration::from_secs(1);

/// When progress appears.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Show {
    /// From the start: a sweep, which is long by nature.
    Now,
    /// Once the run has taken a second.
    AfterASecond,
    /// Never (`--quiet`).
    Never,
}

impl Show {
    /// `self`, or [`Show::Never`] when `quiet`.
    pub fn unless(self, quiet: bool) -> Show {
        if quiet { Show::Never } else { self }
    }
}

/// What the timer thread reads.
struct Counter {
    label: String,
    unit: String,
    total: AtomicU64,
    done: AtomicU64,
    finished: AtomicBool,
    shown: AtomicBool,
    start: Instant,
}

impl Counter {
    fn line(&self) {
        eprintln!(
            "{}: {}/{} {}, {:.0} s",
            self.label,
            self.done.load(Ordering::SeqCst),
            self.total.load(Ordering::SeqCst),
            self.unit,
            self.start.elapsed().as_secs_f64()
        );
    }
}

pub struct Progress {
    counter: Arc<Counter>,
    bar: Option<ProgressBar>,
    timer: Mutex<Option<JoinHandle<()>>>,
}

impl Progress {
    /// A sweep's progress, shown at once: `total` items of `unit`.
    pub fn new(label: &str, total: u64, unit: &str) -> Self {
        Progress::start(Show::Now, label, total, unit)
    }

    /// Progress of `total` items of `unit`, shown as `show` says.
    pub fn start(show: Show, label: &str, total: u64, unit: &str) -> Self {
        let counter = Arc::new(Counter {
            label: label.to_string(),
            unit: unit.to_string(),
            total: AtomicU64::new(total),
            done: AtomicU64::new(0),
            finished: AtomicBool::new(false),
            shown: AtomicBool::new(show == Show::Now),
            start: Instant::now(),
        });
        if show == Show::Never {
            return Progress {
                counter,
                bar: None,
                timer: Mutex::new(None),
            };
        }
        let bar = std::io::stderr()
            .is_terminal()
            .then(|| bar(label, total, unit, show));
        if bar.is_none() && show == Show::Now {
            counter.line();
        }
        let timer = {
            let (c, b) = (counter.clone(), bar.clone());
            std::thread::spawn(move || tick(&c, b.as_ref()))
        };
        Progress {
            counter,
            bar,
            timer: Mutex::new(Some(timer)),
        }
    }

    /// One more item finished (callable from every rayon worker).
    pub fn inc(&self) {
        self.counter.done.fetch_add(1, Ordering::SeqCst);
        if let Some(b) = &self.bar {
            b.inc(1);
        }
    }

    /// `done` of `total` items finished.
    pub fn set(&self, done: u64, total: u64) {
        self.counter.done.store(done, Ordering::SeqCst);
        self.counter.total.store(total, Ordering::SeqCst);
        if let Some(b) = &self.bar {
            b.set_length(total);
            b.set_position(done);
        }
    }

    /// Stop the timer and print the last line (or clear the bar), if progress was shown.
    pub fn finish(&self) {
        self.counter.finished.store(true, Ordering::SeqCst);
        let timer = self.timer.lock().unwrap_or_else(|p| p.into_inner()).take();
        if let Some(t) = timer {
            let _ = t.join();
        }
        match &self.bar {
            Some(b) => b.finish_and_clear(),
            None if self.counter.shown.load(Ordering::SeqCst) => self.counter.line(),
            None => {}
        }
    }
}

/// The library's runs report to the progress: simulated seconds or search steps, whole ones.
impl ahc::watch::Watch for Progress {
    fn advanced(&self, done: f64, total: f64) {
        self.set(done as u64, total.ceil() as u64);
    }
    fn stop_requested(&self) -> bool {
        false
    }
}

/// indicatif's bar, drawn from the start for a sweep and hidden until the timer shows it for a
/// single run.
fn bar(label: &str, total: u64, unit: &str, show: Show) -> ProgressBar {
    let target = match show {
        Show::Now => ProgressDrawTarget::stderr(),
        _ => ProgressDrawTarget::hidden(),
    };
    let b = ProgressBar::with_draw_target(Some(total), target);
    b.set_style(
        ProgressStyle::with_template(&format!(
            "{{prefix}} [{{bar:40}}] {{pos}}/{{len}} {unit}, {{elapsed}}"
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    b.set_prefix(label.to_string());
    b
}

/// The timer: shows a delayed progress once its second is up, then (without a bar) a line every
/// [`LINE_INTERVAL`], until the run finishes.
fn tick(c: &Counter, bar: Option<&ProgressBar>) {
    let mut last = Instant::now();
    while !c.finished.load(Ordering::SeqCst) {
        std::thread::sleep(Duration::from_millis(50));
        if !c.shown.load(Ordering::SeqCst) {
            if c.start.elapsed() < SINGLE_RUN_DELAY {
                continue;
            }
            c.shown.store(true, Ordering::SeqCst);
            last = Instant::now();
            match bar {
                Some(b) => b.set_draw_target(ProgressDrawTarget::stderr()),
                None => c.line(),
            }
        } else if bar.is_none() && last.elapsed() >= LINE_INTERVAL {
            last = Instant::now();
            c.line();
        }
    }
}
