//! Absolute-deadline pacing of the plant thread, and CPU clocks.
//!
//! `thread::sleep` on a shared VM wakes tens of µs to milliseconds late; the deadlines stay
//! absolute (step k is due at `start + k · step / speed`, so lateness never accumulates), the
//! thread sleeps until [`SPIN_US`] before a deadline and spins the rest. On Linux the thread's
//! timer slack is set to 1 ns first (the default 50 µs slack alone makes every sleep late).

use std::time::{Duration, Instant};

/// Time before a deadline that the thread spins instead of sleeping [µs].
pub const SPIN_US: u64 = 60;

/// Paces one thread to absolute deadlines.
pub struct Pacer {
    start: Instant,
    period: Duration,
}

impl Pacer {
    /// Deadlines every `period` from now; call on the thread that is paced.
    pub fn new(period: Duration) -> Pacer {
        tighten_timer_slack();
        Pacer {
            start: Instant::now(),
            period,
        }
    }

    /// Deadline of step `k`.
    pub fn deadline(&self, k: u64) -> Instant {
        let nanos = self.period.as_nanos().saturating_mul(u128::from(k));
        self.start + Duration::from_nanos(u64::try_from(nanos).unwrap_or(u64::MAX))
    }

    /// Wait for step `k`'s deadline; returns how late the thread woke [µs] (0 or more).
    pub fn wait(&self, k: u64) -> f64 {
        let deadline = self.deadline(k);
        let spin = Duration::from_micros(SPIN_US);
        let now = Instant::now();
        if deadline > now + spin {
            std::thread::sleep(deadline - now - spin);
        }
        while Instant::now() < deadline {
            std::hint::spin_loop();
        }
        Instant::now().duration_since(deadline).as_secs_f64() * 1e6
    }

    /// Wall time since the start.
    pub fn elapsed(&self) -> Duration {
        self.start.elapsed()
    }

    pub fn period(&self) -> Duration {
        self.period
    }
}

#[cfg(target_os = "linux")]
fn tighten_timer_slack() {
    // SAFETY: prctl(PR_SET_TIMERSLACK) takes plain integers and only changes this thread.
    unsafe {
        libc::prctl(libc::PR_SET_TIMERSLACK, 1 as libc::c_ulong, 0, 0, 0);
    }
}

#[cfg(not(target_os = "linux"))]
fn tighten_timer_slack() {}

/// CPU time of a clock [s] (`CLOCK_THREAD_CPUTIME_ID`, `CLOCK_PROCESS_CPUTIME_ID`).
fn cpu_s(clock: libc::clockid_t) -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec.
    let ok = unsafe { libc::clock_gettime(clock, &mut ts) } == 0;
    if ok {
        ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
    } else {
        0.0
    }
}

/// CPU time of the calling thread [s].
pub fn thread_cpu_s() -> f64 {
    cpu_s(libc::CLOCK_THREAD_CPUTIME_ID)
}

/// CPU time of the whole process [s].
pub fn process_cpu_s() -> f64 {
    cpu_s(libc::CLOCK_PROCESS_CPUTIME_ID)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deadlines_are_absolute_and_waits_are_not_early() {
        let p = Pacer::new(Duration::from_micros(500));
        assert_eq!(p.deadline(4) - p.deadline(2), Duration::from_millis(1));
        for k in 1..=20 {
            let late = p.wait(k);
            assert!(late >= 0.0);
            assert!(Instant::now() >= p.deadline(k));
        }
        assert!(thread_cpu_s() > 0.0 && process_cpu_s() >= thread_cpu_s());
    }
}
