//! The figures only LC3 (`simulate --scenario sea`) has: the crane-tip heave spectrum, target
//! against realized (Welch of the record, from the library), with `spectrum.csv`; and the
//! histogram of the residual payload motion with ± the significant residual marked.

use crate::Result;
use crate::display::{self, MM, PERCENT};
use crate::figures::{Run, within};
use crate::plots::{Chart, Histogram, Marker, PALETTE, Series, Stroke, write_chart};
use crate::timeseries::csv_number;
use ahc::params::Params;
use ahc::plant::Sample;
use ahc::scenario::sea::{self, SeaMetrics, SeaSpectra};
use plotters::style::RGBColor;
use std::path::Path;

/// Length of the time zoom [s].
const ZOOM_S: f64 = 60.0;
/// Bins of the residual histogram.
const BINS: usize = 61;
/// Decades the spectrum shows below its peak.
const DECADES: f64 = 4.0;

/// The figure kind of an LC3 run: its sea, the 60 s around the largest residual of the
/// record, the significant residual.
pub fn run_kind(params: &Params, samples: &[Sample], m: &SeaMetrics) -> Run {
    let record = within(samples, (m.record_start_s, f64::INFINITY));
    let worst = record
        .iter()
        .max_by(|a, b| sea::residual(a).abs().total_cmp(&sea::residual(b).abs()))
        .map_or(m.record_start_s, |s| s.t);
    let (first, last) = (
        record.first().map_or(0.0, |s| s.t),
        record.last().map_or(0.0, |s| s.t),
    );
    let a = (worst - ZOOM_S / 2.0).clamp(first, (last - ZOOM_S).max(first));
    Run::Sea {
        kind: params.sea.kind,
        hs_m: params.sea.significant_wave_height_m,
        tp_s: params.sea.peak_period_s,
        crane_tip_hs_m: (params.vessel.rao != "unit").then_some(m.heave_significant_m),
        zoom_s: (a, (a + ZOOM_S).min(last)),
        significant_residual_m: m.significant_residual_m,
        record_start_s: m.record_start_s,
    }
}

/// `DIR/spectrum.csv` and `DIR/plots/heave_spectrum.*`, `DIR/plots/residual_histogram.*`: the
/// spectra of the whole record, the histogram of the kept samples.
pub fn write_sea_figures(
    dir: &Path,
    run: Run,
    spectra: &SeaSpectra,
    samples: &[Sample],
    m: &SeaMetrics,
) -> Result<()> {
    crate::write_atomic(&dir.join("spectrum.csv"), &spectrum_csv(spectra)?)?;
    let plots = dir.join("plots");
    let title = |what: &str| format!("{}: {what}", run.title());
    write_chart(&plots, "heave_spectrum", &spectrum_chart(spectra, &title))?;
    write_chart(
        &plots,
        "residual_histogram",
        &histogram_chart(samples, m, &title),
    )
}

/// `omega_rad_s, realized_m2_s_rad[, target_m2_s_rad]`, one row per frequency.
fn spectrum_csv(s: &SeaSpectra) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["omega_rad_s", "realized_m2_s_rad"];
    if s.target_m2_s_rad.is_some() {
        header.push("target_m2_s_rad");
    }
    w.write_record(&header)?;
    for (k, (om, re)) in s.omega_rad_s.iter().zip(&s.realized_m2_s_rad).enumerate() {
        let mut row = vec![csv_number(*om), csv_number(*re)];
        if let Some(t) = &s.target_m2_s_rad {
            row.push(csv_number(t[k]));
        }
        w.write_record(&row)?;
    }
    Ok(w.into_inner()?)
}

/// Target (dashed) and realized (solid) spectrum on a log axis, from 0 to five times the
/// realized peak frequency (2…10 rad/s), four decades below the highest value.
fn spectrum_chart(s: &SeaSpectra, title: &impl Fn(&str) -> String) -> Chart {
    let pairs = |v: &[f64]| -> Vec<(f64, f64)> {
        s.omega_rad_s
            .iter()
            .copied()
            .zip(v.iter().copied())
            .collect()
    };
    let peak = s
        .omega_rad_s
        .iter()
        .zip(&s.realized_m2_s_rad)
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(1.0, |p| *p.0);
    let x_max = (5.0 * peak).clamp(2.0, 10.0);
    let top = s
        .realized_m2_s_rad
        .iter()
        .chain(s.target_m2_s_rad.iter().flatten())
        .fold(0.0_f64, |a, b| a.max(*b))
        .max(1e-12);
    let mut series = vec![Series {
        name: match s.components {
            Some((n, lo, hi)) => {
                format!("realized (Welch of the record: {n} components in {lo:.2}–{hi:.2} rad/s)")
            }
            None => "realized (Welch of the record)".into(),
        },
        points: pairs(&s.realized_m2_s_rad),
        color: PALETTE[0],
        stroke: Stroke::Solid,
    }];
    if let Some(t) = &s.target_m2_s_rad {
        series.push(Series {
            name: "target S(ω)·|RAO(ω)|²".into(),
            points: pairs(t),
            color: PALETTE[1],
            stroke: Stroke::Dashed,
        });
    }
    Chart {
        title: title("crane-tip heave spectrum"),
        x_label: "wave frequency ω [rad/s]".into(),
        y_label: "S(ω) [m² s/rad]".into(),
        series,
        x_range: Some((0.0, x_max)),
        y_range: Some((top * 10f64.powf(-DECADES), top * 2.0)),
        log_y: true,
        ..Chart::default()
    }
}

/// Share of the record's samples per residual bin [%] on a log axis, so the tail beyond ± the
/// significant residual (4σ), a few samples in a thousand, shows beside the peak's tens of %.
fn histogram_chart(samples: &[Sample], m: &SeaMetrics, title: &impl Fn(&str) -> String) -> Chart {
    let record = within(samples, (m.record_start_s, f64::INFINITY));
    let res: Vec<f64> = record.iter().map(|s| MM.scale * sea::residual(s)).collect();
    let sig = MM.scale * m.significant_residual_m;
    let half = res.iter().fold(sig, |a, r| a.max(r.abs())).max(1e-6) * 1.05;
    let width = 2.0 * half / BINS as f64;
    let mut counts = [0usize; BINS];
    for r in &res {
        let i = ((r + half) / width).floor().clamp(0.0, (BINS - 1) as f64) as usize;
        counts[i] += 1;
    }
    let n = res.len().max(1) as f64;
    let bins: Vec<(f64, f64, f64)> = counts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let a = -half + i as f64 * width;
            (a, a + width, PERCENT.scale * *c as f64 / n)
        })
        .collect();
    // From the decade below one sample's share (the rarest bin) to twice the peak.
    let one = PERCENT.scale / n;
    let peak = bins.iter().fold(one, |a, b| a.max(b.2));
    let y_range = (10f64.powf(one.log10().floor() - 1.0), 2.0 * peak);
    let name = format!("± significant residual (4σ) {} mm", display::number(sig));
    Chart {
        title: title("residual x − x_ref"),
        x_label: "residual x − x_ref [mm]".into(),
        y_label: "share of the record [%], log".into(),
        histogram: Some(Histogram {
            name: format!(
                "{} samples after {} s settling",
                res.len(),
                display::tick(m.record_start_s)
            ),
            bins,
            color: PALETTE[0],
        }),
        markers: [sig, -sig]
            .into_iter()
            .map(|x| Marker {
                name: name.clone(),
                x,
                color: RGBColor(214, 39, 40),
            })
            .collect(),
        y_range: Some(y_range),
        log_y: true,
        ..Chart::default()
    }
}
