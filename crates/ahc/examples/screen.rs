//! The screen against the time domain (docs/seas.md §11): the tables of predicted and recorded
//! σ for the paper's rig in LC3 and a station at 1,000 m, JONSWAP Tp 8 s, 600 s records, with
//! the wall time of `measure`, `predict` and each record.
//!
//! `cargo run --release -p ahc --example screen`

use ahc::design::catalog::Catalog;
use ahc::design::screen::{self, Screen};
use ahc::params::{ControlMode, Params};
use ahc::pipeline::{self, Scenario};
use ahc::scenario::load_case::LoadCase;
use std::time::Instant;

const RECORD_S: f64 = 600.0;

fn table(name: &str, p: &Params, sheaves: u32, hs: &[f64], channels: &[&str]) -> ahc::Result<()> {
    let start = Instant::now();
    let screen: Screen = screen::measure(p, sheaves, LoadCase::Sea)?;
    println!(
        "{name}: measure {:.1} s wall, {} sines, {:.0} s simulated",
        start.elapsed().as_secs_f64(),
        screen.omega_rad_s.len() * screen.speeds_m_s.len(),
        screen.simulated_s
    );
    let head: Vec<String> = channels
        .iter()
        .map(|c| format!("{c} σ pred. / time domain / error"))
        .collect();
    println!(
        "| Hs [m] | {} | valve q90 pred. / max | flagged | predict | record |",
        head.join(" | ")
    );
    println!("|---|{}---|---|---|---|", "---|".repeat(channels.len()));
    for &h in hs {
        let mut q = p.clone();
        q.sea.significant_wave_height_m = h;
        let t = Instant::now();
        let prediction = screen.predict(&q, RECORD_S)?;
        let predict_s = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let record = screen::record(&q, sheaves, Some(RECORD_S))?;
        let record_s = t.elapsed().as_secs_f64();
        let cells: Vec<String> = channels
            .iter()
            .map(|c| {
                let (a, b) = (
                    prediction.channel(c).unwrap().sigma,
                    record.channel(c).unwrap().sigma,
                );
                format!("{a:.4e} / {b:.4e} / {:+.1} %", 100.0 * (a / b - 1.0))
            })
            .collect();
        let valve = prediction.channel("valve_stroke").unwrap();
        println!(
            "| {h} | {} | {:.2} / {:.2} | {} | {:.1} ms | {:.2} s |",
            cells.join(" | "),
            valve.mean.abs() + valve.quantile,
            record.channel("valve_stroke").unwrap().max_abs,
            if prediction.saturating { "yes" } else { "no" },
            1e3 * predict_s,
            record_s
        );
    }
    Ok(())
}

fn main() -> ahc::Result<()> {
    let catalog = Catalog::embedded();
    let mut rig = pipeline::drive(&Params::default(), &catalog, 7)?.0;
    rig.controller.mode = ControlMode::Continuous;
    let hs = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0];
    table(
        "LC3, 7 sheaves, continuous",
        &rig,
        7,
        &hs,
        &["residual_m", "valve_stroke"],
    )?;
    let mut p = Params::default();
    p.lift.station_depth_m = 1000.0;
    let station = pipeline::simulate(&p, &catalog, Scenario::Station, 3, Some(1.0), None)?.params;
    table(
        "station 1000 m, 3 sheaves, sampled",
        &station,
        3,
        &[1.0, 2.5, 4.0],
        &[
            "residual_m",
            "valve_stroke",
            "payload_tension_n",
            "top_tension_n",
        ],
    )
}
