//! The paper's figures for one run (Figs 14–22), written under `DIR/plots/`.

use super::plots::{Chart, PALETTE, Series, write_chart};
use ahc::plant::Sample;
use anyhow::Result;
use plotters::style::RGBColor;
use std::path::Path;

const GREY: RGBColor = RGBColor(150, 150, 150);
const BROWN: RGBColor = RGBColor(120, 80, 40);

/// Most points a curve keeps: a 960-pixel-wide chart shows no more, and the report stays small.
const MAX_POINTS: usize = 2400;

fn series<'a>(
    name: &'a str,
    samples: &[Sample],
    color: RGBColor,
    f: impl Fn(&Sample) -> Option<f64>,
) -> Series<'a> {
    let step = samples.len().div_ceil(MAX_POINTS).max(1);
    Series {
        name,
        points: samples
            .iter()
            .step_by(step)
            .filter_map(|s| f(s).map(|v| (s.t, v)))
            .collect(),
        color,
    }
}

fn chart<'a>(title: &'a str, y_label: &'a str, series: Vec<Series<'a>>) -> Chart<'a> {
    Chart {
        title,
        x_label: "time [s]",
        y_label,
        series,
        hlines: vec![],
        x_range: None,
    }
}

/// Every figure of a run; `reference` is the uncompensated run for contrast (LC1), `seabed` the
/// seabed level (LC2). Returns the figure names written.
pub fn write_figures(
    dir: &Path,
    samples: &[Sample],
    reference: Option<&[Sample]>,
    seabed: Option<(f64, f64)>,
) -> Result<Vec<String>> {
    let mut names = Vec::new();
    let mut put = |name: &str, c: Chart| -> Result<()> {
        write_chart(dir, name, &c)?;
        names.push(name.to_string());
        Ok(())
    };
    let mut position = vec![
        series("rig heave z", samples, GREY, |s| Some(s.heave)),
        series("payload x (AHC)", samples, PALETTE[0], |s| Some(s.payload)),
        series("payload reference", samples, PALETTE[2], |s| {
            s.control.map(|c| c.payload_ref)
        }),
    ];
    if let Some(r) = reference {
        position.insert(
            1,
            series("payload x (drum held)", r, PALETTE[1], |s| Some(s.payload)),
        );
    }
    let mut pos = chart("Payload position and rig heave", "position [m]", position);
    if let Some((level, touchdown)) = seabed {
        pos.hlines.push(("seabed", level, BROWN));
        put("payload_position", pos)?;
        let mut zoom = chart(
            "Touchdown (zoom)",
            "position [m]",
            vec![
                series("payload x", samples, PALETTE[0], |s| Some(s.payload)),
                series("payload reference", samples, PALETTE[2], |s| {
                    s.control.map(|c| c.payload_ref)
                }),
            ],
        );
        zoom.hlines.push(("seabed", level, BROWN));
        zoom.x_range = Some((touchdown - 2.0, touchdown + 3.0));
        put("touchdown_zoom", zoom)?;
        put(
            "seabed_force",
            chart(
                "Seabed force",
                "force [N]",
                vec![series("seabed force", samples, BROWN, |s| {
                    Some(s.seabed_force)
                })],
            ),
        )?;
    } else {
        put("payload_position", pos)?;
        let mut residual = chart(
            "Payload motion with AHC",
            "position [mm]",
            vec![series("payload x (AHC)", samples, PALETTE[0], |s| {
                Some(1e3 * s.payload)
            })],
        );
        residual.hlines = vec![("+10 mm", 10.0, GREY), ("−10 mm", -10.0, GREY)];
        put("payload_residual", residual)?;
    }
    let sections = samples.first().map_or(0, |s| s.wire_force.len());
    let names_w: Vec<String> = (0..sections)
        .map(|j| match j {
            0 => "lead line (0)".to_string(),
            j if j + 1 == sections => format!("dead line ({j})"),
            j => format!("fall {j}"),
        })
        .collect();
    let wires = (0..sections)
        .map(|j| {
            series(&names_w[j], samples, PALETTE[j % PALETTE.len()], move |s| {
                Some(s.wire_force[j])
            })
        })
        .collect();
    put(
        "wire_forces",
        chart("Wire force of every section", "force [N]", wires),
    )?;
    put(
        "drum_torque",
        chart(
            "Drum torque",
            "torque [N m]",
            vec![series("drum torque", samples, PALETTE[0], |s| {
                Some(s.drum_torque)
            })],
        ),
    )?;
    if samples.first().is_some_and(|s| s.hydraulic.is_some()) {
        put(
            "motor_speed",
            chart(
                "Motor speed and its reference",
                "speed [rad/s]",
                vec![
                    series("reference", samples, PALETTE[1], |s| {
                        s.control.map(|c| c.motor_speed_ref)
                    }),
                    series("motor", samples, PALETTE[0], |s| {
                        s.hydraulic.as_ref().map(|h| h.motor_speed)
                    }),
                ],
            ),
        )?;
        let mut stroke = chart(
            "Relative valve stroke (all valves)",
            "stroke [%]",
            vec![
                series("command", samples, PALETTE[1], |s| {
                    s.hydraulic.as_ref().map(|h| 100.0 * h.valve_command)
                }),
                series("spool", samples, PALETTE[0], |s| {
                    s.hydraulic.as_ref().map(|h| 100.0 * h.valve_stroke)
                }),
            ],
        );
        stroke.hlines = vec![("±100 %", 100.0, GREY), ("", -100.0, GREY)];
        put("valve_stroke", stroke)?;
        put(
            "pressures",
            chart(
                "Motor chamber and supply pressures",
                "pressure [bar]",
                vec![
                    series("chamber A", samples, PALETTE[0], |s| {
                        s.hydraulic.as_ref().map(|h| h.pressure_a / 1e5)
                    }),
                    series("chamber B", samples, PALETTE[1], |s| {
                        s.hydraulic.as_ref().map(|h| h.pressure_b / 1e5)
                    }),
                    series("supply", samples, GREY, |s| {
                        s.hydraulic.as_ref().map(|h| h.supply_pressure / 1e5)
                    }),
                ],
            ),
        )?;
    }
    Ok(names)
}
