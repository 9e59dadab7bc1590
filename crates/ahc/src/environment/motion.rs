//! The one rig-motion interface the plant takes as its explicit input (docs/seas.md §4;
//! docs/architecture.md §2): the offline run, the FMU and the HIL server all drive it.

use super::heave::Sinusoid;
use super::record::MotionRecord;
use super::spectrum::{Spectrum, dnv_gamma};
use super::table::MotionTable;
use super::vessel::{CraneTip, Rao, crane_tip_transfer};
use super::waves::Harmonics;
use crate::params::{Params, SeaKind};
use crate::{Error, Result};
use std::sync::Arc;

/// Rig heave at one instant, positive up: position [m], velocity [m/s], acceleration [m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct MotionSample {
    pub z: f64,
    pub zd: f64,
    pub zdd: f64,
}

/// The last `(t, sample)` a motion computed: the implicit methods evaluate the plant many
/// times at one stage time (Newton's iterations, a Jacobian's columns), and the sine or the
/// table's interpolation is worth computing once per time. NaN: none yet.
#[derive(Debug, Clone, Copy)]
pub struct Last(f64, MotionSample);

impl Default for Last {
    fn default() -> Self {
        Last(f64::NAN, MotionSample::default())
    }
}

impl Last {
    /// The sample at `t`: the remembered one, or `compute()` remembered.
    #[inline]
    fn at(&mut self, t: f64, compute: impl FnOnce() -> MotionSample) -> MotionSample {
        if self.0 != t {
            *self = Last(t, compute());
        }
        self.1
    }
}

/// Where the rig's heave comes from.
#[derive(Debug, Clone)]
pub enum RigMotion {
    /// The paper's sinusoid, evaluated exactly.
    Sinusoid(Sinusoid, Last),
    /// An irregular sea through the vessel, or a measured record, on a table.
    Table {
        table: MotionTable,
        /// The sea's peak period (records: the mean zero-up-crossing period) [s].
        period_s: f64,
        /// The table's heave at `t = 0`, subtracted: the rig's start position is the datum
        /// the plant's rest state assumes (without it, a sea starting at 0.2 m stretched the
        /// falls by `n_f · 0.2 m` at `t = 0`: twice the static tension and a relief spike).
        start_m: f64,
        last: Last,
        /// The water surface where the payload hangs (a spectral sea; none for a record).
        surface: Option<Box<Surface>>,
    },
    /// Set from outside between steps (an FMU input, a HIL client): held until set again.
    External(MotionSample),
}

/// The sea's surface above the payload: the wave itself, before the vessel's response
/// (docs/model.md §13.2). Its elevation comes from a table, like the rig's motion; the
/// harmonics give the water's motion at depth.
#[derive(Debug, Clone)]
pub struct Surface {
    pub wave: Arc<Harmonics>,
    table: MotionTable,
    last: Last,
    /// The water's vertical motion at one depth `z0` and its first two derivatives in depth,
    /// as tables in time ([`Surface::at_depth`]).
    depth: Option<(f64, [MotionTable; 3])>,
}

impl Surface {
    fn new(wave: Arc<Harmonics>) -> Surface {
        debug_assert!(
            wave.omega.windows(2).all(|w| w[0] <= w[1]),
            "the water's motion at depth leaves out the fastest components last"
        );
        Surface {
            table: MotionTable::of_harmonics(wave.clone()),
            wave,
            last: Last::default(),
            depth: None,
        }
    }

    /// Elevation `η`, its rate and acceleration at `t`.
    fn at(&mut self, t: f64) -> MotionSample {
        let table = &mut self.table;
        self.last.at(t, || table.at(t))
    }

    /// The water's vertical velocity at elevation `z0 ≤ 0` and its first two derivatives in
    /// depth, each with its time derivative (docs/model.md §13.2): `w_j(t) = −Σ a_k ω_k k_k^j
    /// e^{k_k z0} sin θ_k`, `k = ω²/g`, tabulated in time like the rig's motion, so that a run
    /// holding the payload near `z0` pays one interpolation per evaluation instead of a sum
    /// over every component. Built at the first call for a depth.
    pub fn at_depth(&mut self, t: f64, z0: f64, g: f64) -> [MotionSample; 3] {
        if self.depth.as_ref().is_none_or(|(d, _)| *d != z0) {
            let wave = &self.wave;
            let table = |order: i32| {
                let mut h = Harmonics::default();
                for k in 0..wave.omega.len() {
                    let w = wave.omega[k];
                    let wavenumber = w * w / g;
                    h.amplitude.push(
                        wave.amplitude[k] * w * wavenumber.powi(order) * (wavenumber * z0).exp(),
                    );
                    h.omega.push(w);
                    h.phase.push(wave.phase[k] + std::f64::consts::FRAC_PI_2);
                }
                MotionTable::of_harmonics(Arc::new(h))
            };
            self.depth = Some((z0, [table(0), table(1), table(2)]));
        }
        let (_, tables) = self.depth.as_mut().expect("just built");
        [tables[0].at(t), tables[1].at(t), tables[2].at(t)]
    }
}

impl RigMotion {
    /// The motion `p` configures (`[sea]`, `[vessel]`, `[heave]`).
    pub fn from_params(p: &Params) -> Result<RigMotion> {
        let sea = &p.sea;
        if sea.kind == SeaKind::Sinusoid {
            return Ok(RigMotion::Sinusoid(
                Sinusoid::new(&p.heave),
                Last::default(),
            ));
        }
        let Some(spectrum) = spectrum(p) else {
            let text = p.files.sea_record.as_ref().ok_or_else(|| {
                Error::invalid(
                    "sea.file",
                    format!("\"{}\"", sea.file),
                    "a record loaded by the front end (environment::load_files)",
                )
            })?;
            let record = MotionRecord::from_csv(text, "sea.file")?;
            let mut table = MotionTable::of_nodes(record.step_s, record.nodes.clone());
            let period_s = mean_up_crossing_period(record.step_s, &record.nodes)
                .unwrap_or(record.duration_s());
            let start_m = table.at(0.0).z;
            return Ok(RigMotion::Table {
                table,
                period_s,
                start_m,
                last: Last::default(),
                surface: None,
            });
        };
        let wave = Arc::new(wave_harmonics(p, &spectrum));
        let mut table = MotionTable::of_harmonics(Arc::new(crane_tip_response(p, &wave)?));
        Ok(RigMotion::Table {
            start_m: table.at(0.0).z,
            table,
            period_s: spectrum.peak_period_s(),
            last: Last::default(),
            surface: Some(Box::new(Surface::new(wave))),
        })
    }

    /// Motion set from outside, starting at `start`.
    pub fn external(start: MotionSample) -> RigMotion {
        RigMotion::External(start)
    }

    /// Heave at `t` (a table grows its nodes as the run reaches them).
    pub fn at(&mut self, t: f64) -> MotionSample {
        match self {
            RigMotion::Sinusoid(s, last) => last.at(t, || {
                let (z, zd, zdd) = s.at(t);
                MotionSample { z, zd, zdd }
            }),
            RigMotion::Table {
                table,
                start_m,
                last,
                ..
            } => last.at(t, || {
                let m = table.at(t);
                MotionSample {
                    z: m.z - *start_m,
                    ..m
                }
            }),
            RigMotion::External(m) => *m,
        }
    }

    /// The sea surface above the payload at `t` and the wave's harmonics, for a spectral sea;
    /// `None` (still water) for the sinusoid, a record or external motion.
    pub fn surface(&mut self, t: f64) -> Option<(MotionSample, &mut Surface)> {
        match self {
            RigMotion::Table {
                surface: Some(s), ..
            } => Some((s.at(t), s)),
            _ => None,
        }
    }

    /// Set the held motion of [`RigMotion::External`]; `false` (and no effect) otherwise.
    pub fn set(&mut self, sample: MotionSample) -> bool {
        match self {
            RigMotion::External(m) => {
                *m = sample;
                true
            }
            _ => false,
        }
    }

    /// The held motion of [`RigMotion::External`] (`None` for the others, which are functions
    /// of time).
    pub fn held(&self) -> Option<MotionSample> {
        match self {
            RigMotion::External(m) => Some(*m),
            _ => None,
        }
    }

    /// The period metrics windows are counted in: the sinusoid's, the sea's peak period, a
    /// record's mean zero-up-crossing period; `fallback_s` for external motion.
    pub fn period_s(&self, fallback_s: f64) -> f64 {
        match self {
            RigMotion::Sinusoid(s, _) => s.period_s(),
            RigMotion::Table { period_s, .. } => *period_s,
            RigMotion::External(_) => fallback_s,
        }
    }

    /// Last time the motion is defined (a measured record's end), `None` if unbounded.
    pub fn end_s(&self) -> Option<f64> {
        match self {
            RigMotion::Table { table, .. } => table.end_s(),
            _ => None,
        }
    }
}

/// The wave spectrum of a spectral `[sea]` (`None` for the sinusoid and a measured record).
pub fn spectrum(p: &Params) -> Option<Spectrum> {
    let (hs_m, tp_s) = (p.sea.significant_wave_height_m, p.sea.peak_period_s);
    match p.sea.kind {
        SeaKind::PiersonMoskowitz => Some(Spectrum::PiersonMoskowitz { hs_m, tp_s }),
        SeaKind::Jonswap => Some(Spectrum::jonswap(hs_m, tp_s, jonswap_gamma(p))),
        SeaKind::Sinusoid | SeaKind::TimeSeries => None,
    }
}

/// Crane-tip heave spectrum `S(ω) |H(ω)|²` of a spectral sea at `omega` [m² s/rad].
pub fn crane_tip_spectrum(p: &Params, omega: &[f64]) -> Option<Result<Vec<f64>>> {
    let s = spectrum(p)?;
    let tip = crane_tip(p);
    Some(rao(p).map(|rao| {
        omega
            .iter()
            .map(|w| s.density(*w) * crane_tip_transfer(&rao, &tip, *w).0.powi(2))
            .collect()
    }))
}

fn crane_tip(p: &Params) -> CraneTip {
    CraneTip {
        x_m: p.vessel.crane_tip_x_m,
        y_m: p.vessel.crane_tip_y_m,
        heading_rad: p.vessel.heading_deg.to_radians(),
    }
}

/// `sea.gamma`, or DNV-RP-C205's rule when it is 0.
pub fn jonswap_gamma(p: &Params) -> f64 {
    match p.sea.gamma {
        g if g > 0.0 => g,
        _ => dnv_gamma(p.sea.significant_wave_height_m, p.sea.peak_period_s),
    }
}

/// The RAO table `vessel.rao` names.
pub fn rao(p: &Params) -> Result<Rao> {
    match p.vessel.rao.as_str() {
        "unit" => Ok(Rao::unit()),
        "example-supply" => Rao::from_csv(super::vessel::EXAMPLE_SUPPLY, "vessel.rao"),
        path => match &p.files.vessel_rao {
            Some(text) => Rao::from_csv(text, "vessel.rao"),
            None => Err(Error::invalid(
                "vessel.rao",
                format!("\"{path}\""),
                "unit, example-supply, or a CSV loaded by the front end (environment::load_files)",
            )),
        },
    }
}

/// The wave of `spectrum`, seeded by `sea.seed` (docs/seas.md §2).
pub fn wave_harmonics(p: &Params, spectrum: &Spectrum) -> Harmonics {
    let sea = &p.sea;
    Harmonics::discretize(spectrum, sea.components as usize, sea.seed, sea.amplitudes)
}

/// The crane tip's heave answering `wave` through the vessel (docs/seas.md §3).
pub fn crane_tip_response(p: &Params, wave: &Harmonics) -> Result<Harmonics> {
    let rao = rao(p)?;
    let tip = crane_tip(p);
    Ok(wave.through(|w| crane_tip_transfer(&rao, &tip, w)))
}

/// The wave of `spectrum` (seeded by `sea.seed`) as crane-tip heave harmonics.
pub fn crane_tip_harmonics(p: &Params, spectrum: &Spectrum) -> Result<Harmonics> {
    crane_tip_response(p, &wave_harmonics(p, spectrum))
}

/// Mean zero-up-crossing period of uniformly sampled motion (`None` with fewer than two).
fn mean_up_crossing_period(step_s: f64, nodes: &[super::MotionSample]) -> Option<f64> {
    let mean = nodes.iter().map(|n| n.z).sum::<f64>() / nodes.len() as f64;
    let ups: Vec<usize> = (1..nodes.len())
        .filter(|&i| nodes[i - 1].z < mean && nodes[i].z >= mean)
        .collect();
    (ups.len() >= 2).then(|| (ups[ups.len() - 1] - ups[0]) as f64 * step_s / (ups.len() - 1) as f64)
}
