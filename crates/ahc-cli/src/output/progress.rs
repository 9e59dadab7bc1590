//! Progress of a sweep on stderr: indicatif's bar on a terminal; otherwise (a pipe, a log file,
//! a batch job) a plain line every few seconds, so a long run is never silent (DESIGN).

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Time between plain progress lines.
const LINE_INTERVAL: Duration = Duration::from_secs(3);

pub struct Progress {
    label: String,
    unit: String,
    total: u64,
    done: AtomicU64,
    start: Instant,
    bar: Option<ProgressBar>,
    last_line: Mutex<Instant>,
}

impl Progress {
    pub fn new(label: &str, total: u64, unit: &str) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(total);
            b.set_style(
                ProgressStyle::with_template(&format!(
                    "{{prefix}} [{{bar:40}}] {{pos}}/{{len}} {unit}, {{elapsed}}"
                ))
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            b.set_prefix(label.to_string());
            b
        });
        if bar.is_none() {
            eprintln!("{label}: 0/{total} {unit}");
        }
        Progress {
            label: label.to_string(),
            unit: unit.to_string(),
            total,
            done: AtomicU64::new(0),
            start: Instant::now(),
            bar,
            last_line: Mutex::new(Instant::now()),
        }
    }

    /// One more item finished (callable from every rayon worker).
    pub fn inc(&self) {
        let done = self.done.fetch_add(1, Ordering::SeqCst) + 1;
        if let Some(b) = &self.bar {
            b.inc(1);
            return;
        }
        let mut last = self.last_line.lock().unwrap_or_else(|p| p.into_inner());
        if last.elapsed() >= LINE_INTERVAL || done == self.total {
            *last = Instant::now();
            eprintln!(
                "{}: {done}/{} {}, {:.0} s",
                self.label,
                self.total,
                self.unit,
                self.start.elapsed().as_secs_f64()
            );
        }
    }

    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
