//! LC2 lowering reference (docs/model.md §7): smooth from 0 to the seabed, arriving at a creep speed.
//!
//! The velocity is a chain of raised-cosine blends, `v = v_s + (v_e − v_s)(1 − cos(πτ/T))/2`,
//! so velocity, acceleration and jerk are bounded (peak acceleration `π |Δv| / 2T` = the
//! configured maximum): accelerate to the lowering speed, cruise, slow to the landing speed
//! `approach_gap` above the seabed, creep to contact, then slack off faster (`set_down_speed`)
//! and stop `set_down` below the seabed level.
//!
//! Why slack off faster after contact: on a stiff, lightly damped seabed the payload rebounds
//! at about its contact speed. If the drum then pays out slower than that, the wire lifts the
//! payload off again; paying out faster than the rebound keeps it down (the offshore practice
//! "land, then slack off"). For a seabed `k_sb` and a wire `k_w` the first rebound clears the
//! seabed unless `v_contact < v_set_down · (1 + 3π/2) k_w / (k_w + k_sb)` (linear contact
//! model, docs/model.md §2–4, `k_w = 1 / Σ 1/(n_f² k_j)`); with 3 sheaves (k_w ≈ 1.5e5 N/m) that needs
//! `v_set_down > 1.35 v_contact`: 0.083 m/s for its measured 0.061 m/s contact, under the 0.1 default.

use crate::params::Lowering;
use crate::{Error, Result};
use std::f64::consts::PI;

/// One blend segment starting at `t0` at position `x0`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    t0: f64,
    duration: f64,
    x0: f64,
    v_start: f64,
    v_end: f64,
}

impl Segment {
    fn at(&self, t: f64) -> (f64, f64, f64) {
        let tau = (t - self.t0).clamp(0.0, self.duration);
        let dv = self.v_end - self.v_start;
        if self.duration <= 0.0 {
            return (self.x0, self.v_end, 0.0);
        }
        let w = PI / self.duration;
        let x = self.x0 + self.v_start * tau + dv * (tau / 2.0 - (w * tau).sin() / (2.0 * w));
        let v = self.v_start + dv * (1.0 - (w * tau).cos()) / 2.0;
        let a = if (self.t0..=self.t0 + self.duration).contains(&t) {
            dv * w * (w * tau).sin() / 2.0
        } else {
            0.0
        };
        (x, v, a)
    }

    fn end(&self) -> (f64, f64) {
        (self.t0 + self.duration, self.at(self.t0 + self.duration).0)
    }
}

/// Reference payload position `x_ref(t)` (docs/model.md §7): 0 for LC1, the lowering profile for LC2.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    segments: Vec<Segment>,
}

impl Reference {
    /// Hold `x_ref = 0` (LC1).
    pub fn hold() -> Self {
        Reference {
            segments: Vec::new(),
        }
    }

    /// The LC2 lowering profile onto a seabed `depth` below the start (the paper's
    /// `−seabed.position_m`).
    pub fn lowering(l: &Lowering, depth: f64) -> Result<Self> {
        let (v, vl, vs, a) = (
            l.max_speed_m_s,
            l.landing_speed_m_s,
            l.set_down_speed_m_s,
            l.max_accel_m_s2,
        );
        let blend = |dv: f64| PI * dv.abs() / (2.0 * a);
        let (ta, td, tu, ts) = (blend(v), blend(v - vl), blend(vs - vl), blend(vs));
        let (da, dd) = (v * ta / 2.0, (v + vl) * td / 2.0);
        let (du, ds) = ((vl + vs) * tu / 2.0, vs * ts / 2.0);
        let cruise = depth - l.approach_gap_m - da - dd;
        let set_down = l.set_down_m - du - ds;
        if set_down < 0.0 {
            return Err(Error::invalid(
                "lowering.set_down_m",
                l.set_down_m,
                format!(
                    ">= {:.3} m: speeding up to lowering.set_down_speed_m_s and stopping take that",
                    du + ds
                ),
            ));
        }
        if cruise < 0.0 {
            return Err(Error::invalid(
                "lowering.max_speed_m_s",
                v,
                format!(
                    "a profile that fits {depth} m: speeding up, slowing down and the approach \
                     gap alone take {:.2} m",
                    da + dd + l.approach_gap_m
                ),
            ));
        }
        let mut segments = Vec::new();
        let mut push = |duration: f64, v_start: f64, v_end: f64| {
            let (t0, x0) = segments
                .last()
                .map_or((l.start_s, 0.0), |s: &Segment| s.end());
            segments.push(Segment {
                t0,
                duration,
                x0,
                v_start,
                v_end,
            });
        };
        push(ta, 0.0, -v);
        push(cruise / v, -v, -v);
        push(td, -v, -vl);
        push(l.approach_gap_m / vl, -vl, -vl);
        push(tu, -vl, -vs);
        push(set_down / vs, -vs, -vs);
        push(ts, -vs, 0.0);
        Ok(Reference { segments })
    }

    /// Lower by `distance_m` from `start_s` at `speed` with raised-cosine blends of at most
    /// `accel` at both ends (the splash zone's steady crossing, docs/model.md §13.3); the
    /// speed is lowered if the distance is too short to reach it.
    pub fn descent(start_s: f64, distance_m: f64, speed: f64, accel: f64) -> Self {
        let blend = |v: f64| PI * v / (2.0 * accel);
        // Each blend covers v·T/2; both together v·T, which must fit in the distance.
        let v = speed.min((2.0 * accel * distance_m / PI).sqrt());
        let t_blend = blend(v);
        let cruise = (distance_m - v * t_blend).max(0.0);
        let mut segments: Vec<Segment> = Vec::new();
        for (duration, v_start, v_end) in
            [(t_blend, 0.0, -v), (cruise / v, -v, -v), (t_blend, -v, 0.0)]
        {
            let (t0, x0) = segments.last().map_or((start_s, 0.0), |s| s.end());
            segments.push(Segment {
                t0,
                duration,
                x0,
                v_start,
                v_end,
            });
        }
        Reference { segments }
    }

    /// The drum-side reference `(x_ref + τ² ẍ_ref, ẋ_ref)` for a payload hanging on a
    /// compliance `τ² = m_c / k_eff` [s²]: accelerating the payload stretches the falls by
    /// `m_c ẍ / k_eff`, so the drum must lead by as much or the payload overshoots every speed
    /// change by centimetres and rings at the wire's mode — it then touches down faster than the
    /// creep speed and bounces. Quasi-static inversion of the wire spring (docs/model.md §2). The
    /// offset's rate (τ² times the jerk) is left to the position loop: the raised-cosine blends'
    /// jerk steps at their ends, and a stepped speed reference saturates the valves.
    pub fn drum_side(&self, t: f64, compliance_s2: f64) -> (f64, f64) {
        let (x, v, a) = self.at(t);
        (x + compliance_s2 * a, v)
    }

    /// `(x_ref, ẋ_ref, ẍ_ref)` at `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        match self.segments.iter().rev().find(|s| t >= s.t0) {
            Some(s) => s.at(t),
            None => (0.0, 0.0, 0.0),
        }
    }

    /// Time the profile reaches its end, if it moves at all.
    pub fn end_time(&self) -> Option<f64> {
        self.segments.last().map(|s| s.end().0)
    }

    /// Start of the lowering, if any.
    pub fn start_time(&self) -> Option<f64> {
        self.segments.first().map(|s| s.t0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The profile ends `set_down` below the seabed at rest, never exceeds its speed and
    /// acceleration limits, is continuous, and reaches the seabed at the landing speed.
    #[test]
    fn lowering_profile_is_smooth_and_bounded() {
        let (l, sb) = (Lowering::default(), crate::params::Seabed::default());
        let r = Reference::lowering(&l, -sb.position_m).unwrap();
        let end = r.end_time().unwrap();
        let (x, v, _) = r.at(end + 1.0);
        assert!((x - (sb.position_m - l.set_down_m)).abs() < 1e-9 && v == 0.0);
        // Below the seabed level it slacks off at the set-down speed, faster than the creep.
        let below = (0..((end + 1.0) / 1e-3) as usize)
            .map(|k| r.at(k as f64 * 1e-3))
            .filter(|(x, _, _)| *x < sb.position_m)
            .fold(0.0, |m: f64, (_, v, _)| m.max(v.abs()));
        assert!((below - l.set_down_speed_m_s).abs() < 1e-9, "{below}");
        let mut prev = r.at(0.0);
        let dt = 1e-3;
        let mut contact_speed = None;
        for k in 1..((end + 1.0) / dt) as usize {
            let now = r.at(k as f64 * dt);
            assert!(now.1.abs() <= l.max_speed_m_s + 1e-9);
            assert!(now.2.abs() <= l.max_accel_m_s2 + 1e-9);
            assert!(
                (now.0 - prev.0).abs() < l.max_speed_m_s * dt * 1.01,
                "position jumps at {k}"
            );
            if contact_speed.is_none() && now.0 <= sb.position_m {
                contact_speed = Some(now.1.abs());
            }
            prev = now;
        }
        // The blend to the set-down speed starts at the seabed level: one 1 ms sample later the
        // speed has grown by well under 1e-4 m/s.
        assert!((contact_speed.unwrap() - l.landing_speed_m_s).abs() < 1e-4);
    }

    /// A descent reaches its distance at rest, at its speed between the blends and within its
    /// acceleration; a distance too short for the speed is covered at a lower one.
    #[test]
    fn a_descent_covers_its_distance() {
        let r = Reference::descent(2.0, 10.0, 0.5, 0.2);
        let end = r.end_time().unwrap();
        let (x, v, _) = r.at(end + 1.0);
        assert!((x + 10.0).abs() < 1e-9 && v == 0.0);
        let (_, cruise, _) = r.at(0.5 * (2.0 + end));
        assert!((cruise + 0.5).abs() < 1e-12);
        for k in 0..((end + 1.0) / 1e-3) as usize {
            let (_, v, a) = r.at(k as f64 * 1e-3);
            assert!(v.abs() <= 0.5 + 1e-12 && a.abs() <= 0.2 + 1e-12);
        }
        let short = Reference::descent(0.0, 0.1, 0.5, 0.2);
        let (x, _, _) = short.at(100.0);
        assert!((x + 0.1).abs() < 1e-9);
    }

    #[test]
    fn too_fast_a_profile_for_the_depth_is_refused() {
        let l = Lowering {
            max_speed_m_s: 5.0,
            ..Lowering::default()
        };
        assert!(Reference::lowering(&l, 5.0).is_err());
    }
}
