//! The figures of one run (the paper's Figs 14–22 for the load cases), written under
//! `DIR/plots/`. Every title names the run, values are in display units (kN, bar, %), and what
//! went wrong is marked on the chart: limits as dashed levels, slack / relief / cavitation /
//! end-stop time as shaded spans.

use crate::Result;
use crate::display::{self, BAR, KN, KNM, M, MM, PERCENT, Unit};
use crate::plots::{Band, Chart, Level, Marker, PALETTE, Series, Stroke, write_chart};
use ahc::paper;
use ahc::params::{Params, SeaKind};
use ahc::plant::{HydraulicSample, Sample};
use plotters::style::RGBColor;
use std::path::Path;

const GREY: RGBColor = RGBColor(120, 120, 120);
const BROWN: RGBColor = RGBColor(120, 80, 40);
const BLACK: RGBColor = RGBColor(0, 0, 0);
const DARK_GREY: RGBColor = RGBColor(60, 60, 60);

/// Most points a curve keeps: a 960-pixel-wide chart shows no more, and the report stays small.
const MAX_POINTS: usize = 2400;

/// Which run the figures show: it sets the titles and decides which figures and marks apply
/// (the paper's ±10 mm band belongs to LC1 only, the seabed to LC2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Run {
    /// LC1: position stabilization under heave, with the drum-held run for contrast.
    Heave,
    /// LC2: lowering onto the seabed; the touchdown time centres the zoom, the seabed force
    /// figure draws the requirement's limit on the peak force when there is one.
    Landing {
        touchdown_s: f64,
        seabed_limit_n: Option<f64>,
    },
    /// Open-loop valve steps to ±`command` (−1…1), heave off.
    DriveStep { command: f64 },
    /// Drum held, rig heaving: the uncompensated reference.
    StaticHold,
    /// LC3: holding in the sea `kind` (Hs, Tp for a spectral one); the zoom shows 60 s,
    /// the residual figure marks ±`significant_residual_m`.
    Sea {
        kind: SeaKind,
        hs_m: f64,
        tp_s: f64,
        /// `4σ` of the recorded crane-tip heave when a vessel's RAO filters the waves (the
        /// title then shows it next to the waves' Hs).
        crane_tip_hs_m: Option<f64>,
        zoom_s: (f64, f64),
        significant_residual_m: f64,
        /// Start of the evaluated record; the settling before it is shaded.
        record_start_s: f64,
    },
}

impl Run {
    /// The run as a title prefix.
    pub fn title(&self) -> String {
        self.name()
    }

    fn name(&self) -> String {
        match self {
            Run::Heave => "LC1 heave, AHC on".into(),
            Run::Landing { .. } => "LC2 landing, AHC on".into(),
            // The profile steps the valve to +command, then to −command, then closes it.
            Run::DriveStep { command } => format!(
                "Drive step ±{}, open loop",
                display::in_unit(PERCENT, command.abs())
            ),
            Run::StaticHold => "Static hold, drum held".into(),
            Run::Sea {
                kind,
                hs_m,
                tp_s,
                crane_tip_hs_m,
                ..
            } => format!(
                "LC3 sea, AHC on ({})",
                match kind {
                    SeaKind::Sinusoid => "the [heave] sinusoid".to_string(),
                    SeaKind::TimeSeries => "measured record".to_string(),
                    SeaKind::Jonswap | SeaKind::PiersonMoskowitz => format!(
                        "{} Hs {} m, Tp {} s{}",
                        if *kind == SeaKind::Jonswap {
                            "JONSWAP"
                        } else {
                            "PM"
                        },
                        display::tick(*hs_m),
                        display::tick(*tp_s),
                        crane_tip_hs_m
                            .map_or(String::new(), |h| format!("; crane tip Hs {h:.2} m"))
                    ),
                }
            ),
        }
    }

    /// Name of the rig-motion curve of this run.
    fn heave(&self) -> &'static str {
        match self {
            Run::Sea { .. } => "crane-tip heave z",
            _ => "rig heave z",
        }
    }

    /// Name of the payload curve of this run.
    fn payload(&self) -> &'static str {
        match self {
            Run::Heave | Run::Landing { .. } | Run::Sea { .. } => "payload x (AHC)",
            Run::DriveStep { .. } => "payload x",
            Run::StaticHold => "payload x (drum held)",
        }
    }
}

fn series(
    name: &str,
    samples: &[Sample],
    color: RGBColor,
    stroke: Stroke,
    f: impl Fn(&Sample) -> Option<f64>,
) -> Series {
    let points: Vec<(f64, f64)> = samples
        .iter()
        .filter_map(|s| f(s).map(|v| (s.t, v)))
        .collect();
    Series {
        name: name.to_string(),
        points: envelope(&points, MAX_POINTS),
        color,
        stroke,
    }
}

/// At most `max` points that keep every extreme: each of `max / 2` buckets gives its smallest
/// and largest value in time order (every k-th sample would miss the peaks a 20 min record's
/// headline numbers are about).
fn envelope(points: &[(f64, f64)], max: usize) -> Vec<(f64, f64)> {
    if points.len() <= max {
        return points.to_vec();
    }
    let bucket = points.len().div_ceil(max / 2);
    points
        .chunks(bucket)
        .flat_map(|c| {
            let lo = c.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1));
            let hi = c.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1));
            match (lo, hi) {
                (Some(l), Some(h)) if l.0 <= h.0 => vec![l, h],
                (Some(l), Some(h)) => vec![h, l],
                _ => vec![],
            }
        })
        .collect()
}

/// A hydraulic quantity of every sample, scaled to `u`.
fn hydraulic(
    name: &str,
    samples: &[Sample],
    color: RGBColor,
    stroke: Stroke,
    u: Unit,
    f: impl Fn(&HydraulicSample) -> f64,
) -> Series {
    series(name, samples, color, stroke, |s| {
        s.hydraulic.as_ref().map(|h| u.scale * f(h))
    })
}

fn chart(title: String, quantity: &str, u: Unit, series: Vec<Series>) -> Chart {
    Chart {
        title,
        x_label: "time [s]".into(),
        y_label: format!("{quantity}{}", u.bracket()),
        series,
        ..Chart::default()
    }
}

/// Add the limit `y` when the chart's data come near it (within a quarter of their own span):
/// a far limit would squash the curves into a thin strip and says nothing a table does not.
fn limit(c: &mut Chart, name: &str, y: f64, color: RGBColor) {
    let ys = c.series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let reach = 0.25 * (hi - lo);
    if lo.is_finite() && y >= lo - reach && y <= hi + reach {
        c.levels.push(Level {
            name: name.to_string(),
            y,
            color,
        });
    }
}

/// The time spans during which `pred` holds (from every sample, not the thinned curves), gaps
/// shorter than 0.2 % of the run merged so chatter makes one span.
fn spans(samples: &[Sample], pred: impl Fn(&Sample) -> bool) -> Vec<(f64, f64)> {
    let (Some(first), Some(last)) = (samples.first(), samples.last()) else {
        return vec![];
    };
    let gap = 0.002 * (last.t - first.t);
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut start = None;
    for s in samples {
        match (pred(s), start) {
            (true, None) => start = Some(s.t),
            (false, Some(a)) => {
                out.push((a, s.t));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(a) = start {
        out.push((a, last.t));
    }
    out.into_iter().fold(Vec::new(), |mut m, (a, b)| {
        match m.last_mut() {
            Some(prev) if a - prev.1 <= gap => prev.1 = b,
            _ => m.push((a, b)),
        }
        m
    })
}

fn band(name: &str, spans: Vec<(f64, f64)>, color: RGBColor) -> Band {
    Band {
        name: name.to_string(),
        spans,
        color,
    }
}

/// Every figure of a run. `params` gives the limits drawn (relief and vapour pressure, seabed);
/// `reference` is the drum-held run for contrast (LC1). Returns the figure names written.
pub fn write_figures(
    dir: &Path,
    run: Run,
    params: &Params,
    samples: &[Sample],
    reference: Option<&[Sample]>,
) -> Result<Vec<String>> {
    let name = run.name();
    let title = |what: &str| format!("{name}: {what}");
    let mut names = Vec::new();
    let mut put = |name: &str, c: Chart| -> Result<()> {
        write_chart(dir, name, &c)?;
        names.push(name.to_string());
        Ok(())
    };

    let heaving = samples.iter().any(|s| s.heave != 0.0);
    let position = position_series(run, samples, reference);
    let payload_ref = |s: &Sample| s.control.map(|c| c.payload_ref);
    let what = if heaving {
        if matches!(run, Run::Sea { .. }) {
            "payload position and crane-tip heave"
        } else {
            "payload position and rig heave"
        }
    } else {
        "payload position"
    };
    let mut pos = chart(title(what), "position", M, position);

    match run {
        Run::Landing {
            touchdown_s,
            seabed_limit_n,
        } => {
            let seabed = params.seabed.position_m;
            pos.levels.push(seabed_level(seabed));
            put("payload_position", pos)?;
            // The instant the summary's landing metrics are taken at (its touchdown time).
            let contact = ahc::scenario::metrics::first_contact(samples).map(|s| Marker {
                name: format!("first contact {} s", display::fixed(s.t, 2)),
                x: s.t,
                color: DARK_GREY,
            });
            let mut zoom = chart(
                title("touchdown (zoom)"),
                "position",
                M,
                vec![
                    series("payload x (AHC)", samples, PALETTE[0], Stroke::Solid, |s| {
                        Some(s.payload)
                    }),
                    series(
                        "payload reference",
                        samples,
                        PALETTE[2],
                        Stroke::Dashed,
                        payload_ref,
                    ),
                ],
            );
            zoom.levels.push(seabed_level(seabed));
            zoom.markers.extend(contact.clone());
            zoom.x_range = Some((touchdown_s - 2.0, touchdown_s + 3.0));
            put("touchdown_zoom", zoom)?;
            let mut force = chart(
                title("seabed force"),
                "force",
                KN,
                vec![series("seabed force", samples, BROWN, Stroke::Solid, |s| {
                    Some(KN.scale * s.seabed_force)
                })],
            );
            // Drawn however far above the curve it lies: how far is the margin the figure shows.
            if let Some(n) = seabed_limit_n {
                force.levels.push(Level {
                    name: format!(
                        "limit: the payload's submerged weight {}",
                        display::in_unit(KN, n)
                    ),
                    y: KN.scale * n,
                    color: PALETTE[1],
                });
            }
            force.markers.extend(contact);
            put("seabed_force", force)?;
        }
        Run::Heave => {
            put("payload_position", pos)?;
            let mut residual = chart(
                title("remaining payload motion"),
                "position",
                MM,
                vec![series(
                    "payload x (AHC)",
                    samples,
                    PALETTE[0],
                    Stroke::Solid,
                    |s| Some(MM.scale * s.payload),
                )],
            );
            let band_mm = MM.scale * paper::LC1_PAYLOAD_AMPLITUDE_M;
            let name = format!("paper Fig 16: ±{} mm", display::tick(band_mm));
            for y in [band_mm, -band_mm] {
                residual.levels.push(Level {
                    name: name.clone(),
                    y,
                    color: GREY,
                });
            }
            put("payload_residual", residual)?;
        }
        Run::Sea {
            zoom_s,
            significant_residual_m,
            record_start_s,
            ..
        } => {
            let settling = || {
                band(
                    "settling (not evaluated)",
                    vec![(0.0, record_start_s)],
                    GREY,
                )
            };
            pos.bands.push(settling());
            let zoom = Chart {
                title: title(&format!(
                    "{} s around the largest residual",
                    display::tick(zoom_s.1 - zoom_s.0)
                )),
                x_range: Some(zoom_s),
                // The samples of the window alone, so the curves keep their full resolution.
                series: position_series(run, within(samples, zoom_s), None),
                ..chart(String::new(), "position", M, vec![])
            };
            put("payload_position", pos)?;
            put("payload_position_zoom", zoom)?;
            let mut residual = chart(
                title("residual payload motion x − x_ref"),
                "residual",
                MM,
                vec![series(
                    "x − x_ref (AHC)",
                    samples,
                    PALETTE[0],
                    Stroke::Solid,
                    |s| Some(MM.scale * ahc::scenario::sea::residual(s)),
                )],
            );
            let band_mm = MM.scale * significant_residual_m;
            let name = format!(
                "± significant residual (4σ) {} mm",
                display::number(band_mm)
            );
            for y in [band_mm, -band_mm] {
                residual.levels.push(Level {
                    name: name.clone(),
                    y,
                    color: GREY,
                });
            }
            residual.bands.push(settling());
            put("payload_residual", residual)?;
        }
        Run::DriveStep { .. } | Run::StaticHold => put("payload_position", pos)?,
    }

    let sections = samples.first().map_or(0, |s| s.wire_tension.len());
    let wires = (0..sections)
        .map(|j| {
            let name = match j {
                0 => "lead line (0)".to_string(),
                j if j + 1 == sections => format!("dead line ({j})"),
                j => format!("fall {j}"),
            };
            series(
                &name,
                samples,
                PALETTE[j % PALETTE.len()],
                Stroke::Solid,
                move |s| Some(KN.scale * s.wire_tension[j]),
            )
        })
        .collect();
    let mut wires = chart(title("wire force of every section"), "force", KN, wires);
    limit(&mut wires, "slack (0 kN)", 0.0, BLACK);
    wires.bands.push(band(
        "a section slack",
        spans(samples, |s| s.wire_force.iter().any(|w| *w <= 0.0)),
        PALETTE[1],
    ));
    put("wire_forces", wires)?;

    put(
        "drum_torque",
        chart(
            title("drum torque"),
            "torque",
            KNM,
            vec![series(
                "drum torque",
                samples,
                PALETTE[0],
                Stroke::Solid,
                |s| Some(KNM.scale * s.drum_torque),
            )],
        ),
    )?;

    if samples.first().is_some_and(|s| s.hydraulic.is_some()) {
        hydraulic_figures(&mut put, &title, params, samples)?;
    }
    Ok(names)
}

/// The curves of the position chart: heave (when the rig moves), the drum-held payload of
/// `reference`, the payload and its reference (with a controller).
fn position_series(run: Run, samples: &[Sample], reference: Option<&[Sample]>) -> Vec<Series> {
    let mut position = Vec::new();
    // The drum-held payload follows the heave within a few per cent: it goes wide and pale
    // underneath and the heave as a thin dark line on top, so both stay visible. Without it
    // the heave is the wide curve the payload is compared with.
    if samples.iter().any(|s| s.heave != 0.0) {
        let (color, stroke) = match reference {
            Some(_) => (DARK_GREY, Stroke::Solid),
            None => (GREY, Stroke::Wide),
        };
        position.push(series(run.heave(), samples, color, stroke, |s| {
            Some(s.heave)
        }));
    }
    if let Some(r) = reference {
        position.push(series(
            "payload x (drum held)",
            r,
            PALETTE[1],
            Stroke::Wide,
            |s| Some(s.payload),
        ));
    }
    position.push(series(
        run.payload(),
        samples,
        PALETTE[0],
        Stroke::Solid,
        |s| Some(s.payload),
    ));
    if samples.iter().any(|s| s.control.is_some()) {
        position.push(series(
            "payload reference",
            samples,
            PALETTE[2],
            Stroke::Dashed,
            |s| s.control.map(|c| c.payload_ref),
        ));
    }
    position
}

/// The samples with `window.0 <= t <= window.1` (samples are in time order).
pub fn within(samples: &[Sample], window: (f64, f64)) -> &[Sample] {
    let a = samples.partition_point(|s| s.t < window.0);
    let b = samples.partition_point(|s| s.t <= window.1);
    &samples[a..b.max(a)]
}

fn seabed_level(y: f64) -> Level {
    Level {
        name: "seabed".into(),
        y,
        color: BROWN,
    }
}

/// Motor speed, valve stroke and pressures of a run with the hydraulic drive.
fn hydraulic_figures(
    put: &mut impl FnMut(&str, Chart) -> Result<()>,
    title: &impl Fn(&str) -> String,
    params: &Params,
    samples: &[Sample],
) -> Result<()> {
    let rpm = display::unit("motor_speed_rad_s", 1.0);
    let mut speed = vec![hydraulic(
        "motor",
        samples,
        PALETTE[0],
        Stroke::Solid,
        rpm,
        |h| h.motor_speed,
    )];
    let controlled = samples.iter().any(|s| s.control.is_some());
    if controlled {
        // Dashed on top: the solid motor speed shows through the gaps where they agree.
        speed.push(series(
            "reference",
            samples,
            PALETTE[1],
            Stroke::Dashed,
            |s| s.control.map(|c| rpm.scale * c.motor_speed_ref),
        ));
    }
    let what = if controlled {
        "motor speed and its reference"
    } else {
        "motor speed"
    };
    put("motor_speed", chart(title(what), "speed", rpm, speed))?;

    let mut stroke = chart(
        title("relative valve stroke (all valves)"),
        "stroke",
        PERCENT,
        vec![
            hydraulic("spool", samples, PALETTE[0], Stroke::Solid, PERCENT, |h| {
                h.valve_stroke
            }),
            hydraulic(
                "command",
                samples,
                PALETTE[1],
                Stroke::Dashed,
                PERCENT,
                |h| h.valve_command,
            ),
        ],
    );
    for y in [100.0, -100.0] {
        stroke.levels.push(Level {
            name: "end stop ±100 %".into(),
            y,
            color: GREY,
        });
    }
    stroke.bands.push(band(
        "spool at its end stop (saturated)",
        spans(samples, |s| {
            s.hydraulic
                .as_ref()
                .is_some_and(|h| h.valve_stroke.abs() >= 1.0 - 1e-9)
        }),
        PALETTE[3],
    ));
    put("valve_stroke", stroke)?;

    let mut pressures = chart(
        title("motor chamber, load and supply pressures"),
        "pressure",
        BAR,
        vec![
            hydraulic("supply", samples, GREY, Stroke::Solid, BAR, |h| {
                h.supply_pressure
            }),
            hydraulic("chamber A", samples, PALETTE[0], Stroke::Solid, BAR, |h| {
                h.pressure_a
            }),
            hydraulic("chamber B", samples, PALETTE[2], Stroke::Solid, BAR, |h| {
                h.pressure_b
            }),
            // The cross-port relief acts on this difference, so it is what its limit is drawn
            // against.
            hydraulic(
                "load p_A − p_B",
                samples,
                PALETTE[4],
                Stroke::Dashed,
                BAR,
                |h| h.pressure_a - h.pressure_b,
            ),
        ],
    );
    let relief = params.motor.relief_pressure_bar;
    let relief_name = format!("relief ±{} bar", display::tick(relief));
    limit(&mut pressures, &relief_name, relief, PALETTE[1]);
    limit(&mut pressures, &relief_name, -relief, PALETTE[1]);
    let vapour = params.motor.vapour_pressure_bar;
    limit(
        &mut pressures,
        &format!("vapour {} bar", display::tick(vapour)),
        vapour,
        BLACK,
    );
    pressures.bands.push(band(
        "relief open",
        spans(samples, |s| {
            s.hydraulic.as_ref().is_some_and(|h| h.relief_flow != 0.0)
        }),
        PALETTE[1],
    ));
    pressures.bands.push(band(
        "cavitating",
        spans(samples, |s| {
            s.hydraulic.as_ref().is_some_and(|h| h.cavitating)
        }),
        PALETTE[7],
    ));
    put("pressures", pressures)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t: f64, slack: bool) -> Sample {
        Sample {
            t,
            heave: 0.0,
            heave_velocity: 0.0,
            payload: 0.0,
            payload_velocity: 0.0,
            wire_force: vec![if slack { 0.0 } else { 1.0 }],
            wire_tension: vec![if slack { 0.0 } else { 1.0 }],
            drum_torque: 0.0,
            seabed_force: 0.0,
            slip_margin: 1.0,
            hydraulic: None,
            control: None,
            line: None,
            compensator: None,
        }
    }

    #[test]
    fn spans_cover_the_slack_time_and_merge_chatter() {
        let pattern = [
            false, true, true, false, true, false, false, false, false, true,
        ];
        let samples: Vec<Sample> = (0..1000)
            .map(|i| {
                at(
                    f64::from(i) * 0.01,
                    (100..110).contains(&i) && pattern[i as usize - 100],
                )
            })
            .collect();
        let s = spans(&samples, |s| s.wire_force[0] <= 0.0);
        let want = [(1.01, 1.05), (1.09, 1.1)];
        assert_eq!(s.len(), want.len(), "{s:?}");
        for (got, want) in s.iter().zip(want) {
            assert!(
                (got.0 - want.0).abs() < 1e-9 && (got.1 - want.1).abs() < 1e-9,
                "{s:?}"
            );
        }
    }

    #[test]
    fn titles_name_the_run() {
        assert_eq!(
            Run::DriveStep { command: 0.5 }.name(),
            "Drive step ±50 %, open loop"
        );
        assert_eq!(Run::StaticHold.payload(), "payload x (drum held)");
    }
}
