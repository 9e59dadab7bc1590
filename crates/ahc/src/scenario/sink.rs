//! Where a run's samples go as the integrator produces them (docs/outputs.md §4.1): a front
//! end's writer, a store that keeps them for figures and arrays, or nowhere. A run's summary is
//! computed from the same stream by its own accumulators, so no run needs its samples kept.

use crate::Result;
use crate::plant::Sample;

/// Takes every output sample of a run, in time order; an error stops the run.
pub trait Sink {
    /// One output sample.
    fn push(&mut self, s: &Sample) -> Result<()>;
}

/// Throws every sample away: a run wanted for its summary alone (sweeps, seeds).
pub struct Discard;

impl Sink for Discard {
    fn push(&mut self, _s: &Sample) -> Result<()> {
        Ok(())
    }
}

/// Keeps every `every`-th sample from the first on: all of a short run, a thinned record of a
/// long one whose memory stays bounded.
#[derive(Debug, Clone)]
pub struct Keep {
    every: usize,
    seen: usize,
    pub samples: Vec<Sample>,
}

impl Keep {
    /// Every sample, room reserved for `expected`.
    pub fn all(expected: usize) -> Keep {
        Keep {
            every: 1,
            seen: 0,
            samples: Vec::with_capacity(expected),
        }
    }

    /// At most `most` of a run that records `expected` samples: every one while they fit, else
    /// every `⌈expected / most⌉`-th.
    pub fn at_most(most: usize, expected: usize) -> Keep {
        let every = expected.div_ceil(most.max(1)).max(1);
        Keep {
            every,
            seen: 0,
            samples: Vec::with_capacity(expected.div_ceil(every)),
        }
    }

    /// How many samples the kept ones stand for each (1: the whole record).
    pub fn every(&self) -> usize {
        self.every
    }
}

impl Sink for Keep {
    fn push(&mut self, s: &Sample) -> Result<()> {
        if self.seen.is_multiple_of(self.every) {
            self.samples.push(s.clone());
        }
        self.seen += 1;
        Ok(())
    }
}

/// Every sample to both sinks, the first first.
pub struct Tee<'a>(pub &'a mut dyn Sink, pub &'a mut dyn Sink);

impl Sink for Tee<'_> {
    fn push(&mut self, s: &Sample) -> Result<()> {
        self.0.push(s)?;
        self.1.push(s)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn at(t: f64) -> Sample {
        Sample {
            t,
            heave: 0.0,
            heave_velocity: 0.0,
            payload: 0.0,
            payload_velocity: 0.0,
            wire_force: vec![],
            wire_tension: vec![],
            drum_torque: 0.0,
            seabed_force: 0.0,
            slip_margin: 1.0,
            hydraulic: None,
            control: None,
            line: None,
            compensator: None,
        }
    }

    /// A thinned store keeps the first sample and every k-th after it, never more than asked.
    #[test]
    fn keep_thins_to_at_most_the_asked_count() {
        for (most, n) in [(10, 10), (10, 11), (10, 95), (3, 1000), (100, 7)] {
            let mut keep = Keep::at_most(most, n);
            for i in 0..n {
                keep.push(&at(i as f64)).unwrap();
            }
            assert!(keep.samples.len() <= most, "{most} of {n}");
            assert_eq!(keep.samples[0].t, 0.0);
            assert_eq!(keep.samples[1].t, keep.every() as f64, "{most} of {n}");
        }
        let mut all = Keep::all(4);
        for i in 0..4 {
            all.push(&at(i as f64)).unwrap();
        }
        assert_eq!(all.samples.len(), 4);
    }
}
