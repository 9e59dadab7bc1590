//! The command watchdog (docs/interfaces.md §4, "Watchdog"): while enabled, a valve command must arrive within the
//! timeout (simulated time, so `--speed` scales it with the plant), or the valve goes to 0 and
//! a fault latches until the reset coil is written.

/// Watchdog state, fed once per plant step.
#[derive(Debug, Clone)]
pub struct Watchdog {
    timeout_s: f64,
    last_command_s: f64,
    command_writes: u64,
    reset_requests: u64,
    enabled: bool,
    tripped: bool,
    trips: u64,
}

impl Watchdog {
    pub fn new(timeout_s: f64) -> Watchdog {
        Watchdog {
            timeout_s,
            last_command_s: 0.0,
            command_writes: 0,
            reset_requests: 0,
            enabled: false,
            tripped: false,
            trips: 0,
        }
    }

    /// Update at simulated time `t` with the clients' counters; returns whether the valve may
    /// follow the command register.
    pub fn update(
        &mut self,
        t: f64,
        enabled: bool,
        command_writes: u64,
        reset_requests: u64,
    ) -> bool {
        if command_writes != self.command_writes {
            self.command_writes = command_writes;
            self.last_command_s = t;
        }
        if reset_requests != self.reset_requests {
            self.reset_requests = reset_requests;
            self.tripped = false;
            self.last_command_s = t;
        }
        if enabled && !self.enabled {
            // Arming starts the clock.
            self.last_command_s = t;
        }
        self.enabled = enabled;
        if enabled && !self.tripped && t - self.last_command_s > self.timeout_s + 1e-12 {
            self.tripped = true;
            self.trips += 1;
        }
        enabled && !self.tripped
    }

    pub fn tripped(&self) -> bool {
        self.tripped
    }

    pub fn trips(&self) -> u64 {
        self.trips
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trips_without_commands_and_latches_until_reset() {
        let mut w = Watchdog::new(0.1);
        assert!(!w.update(0.0, false, 0, 0), "disabled: valve at 0");
        assert!(w.update(1.0, true, 0, 0), "arming starts the clock");
        assert!(w.update(1.05, true, 1, 0));
        assert!(w.update(1.15, true, 1, 0), "0.1 s after the last command");
        assert!(!w.update(1.151, true, 1, 0));
        assert!(w.tripped());
        assert!(
            !w.update(1.2, true, 2, 0),
            "a command does not clear the latch"
        );
        assert!(w.update(1.3, true, 2, 1), "the reset does");
        assert_eq!(w.trips(), 1);
        assert!(!w.update(1.5, true, 2, 1));
        assert_eq!(w.trips(), 2);
    }

    #[test]
    fn disabled_never_trips() {
        let mut w = Watchdog::new(0.1);
        for k in 0..100 {
            w.update(k as f64, false, 0, 0);
        }
        assert_eq!(w.trips(), 0);
    }
}
