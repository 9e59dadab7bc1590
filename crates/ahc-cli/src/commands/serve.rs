//! `ahc serve`: the plant in real time behind a Modbus TCP server (crates/ahc-hil), until the
//! duration or SIGINT/SIGTERM; then its time series, summary and manifest under `--out`.

use super::text::measured;
use crate::cli::Serve;
use crate::failure::print_json;
use ahc_hil::allow::AllowList;
use ahc_hil::report::Summary;
use ahc_hil::{Options, Server, render};
use ahc_io::Error;
use ahc_io::manifest::{entries_used_by, manifest};
use ahc_io::timeseries::timeseries_csv;
use ahc_io::{RunDir, lists, load, write_atomic, write_json};
use anyhow::Result;
use std::net::SocketAddr;

/// How `--allow` is spelled, in its errors.
const ALLOW_EXAMPLE: &str = "10.0.0.0/8,192.168.1.17/32";

/// A flag outside its range is bad input naming it.
fn in_range(flag: &str, v: f64, lo: f64, hi: f64) -> Result<f64> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Error::bad_value(flag, v, format!("{lo}..={hi}")).into())
    }
}

/// The server's options from the flags, checked before any work.
fn options(args: &Serve) -> Result<Options> {
    let bind: SocketAddr = args.bind.parse().map_err(|_| {
        Error::bad_value(
            "--bind",
            &args.bind,
            "IP:PORT, e.g. 127.0.0.1:5020 or [::1]:5020",
        )
    })?;
    let allow = args
        .allow
        .as_deref()
        .map(|a| {
            a.parse::<AllowList>().map_err(|e| {
                Error::bad_value(
                    "--allow",
                    a,
                    format!("CIDR[,CIDR…], e.g. {ALLOW_EXAMPLE} ({e})"),
                )
            })
        })
        .transpose()?;
    let options = Options {
        bind,
        allow,
        step_s: in_range("--step", args.step, 1e-4, 0.01)?,
        speed: in_range("--speed", args.speed, 0.01, 100.0)?,
        duration_s: args
            .duration
            .map(|d| in_range("--duration", d, args.step, 1e6))
            .transpose()?,
        external_heave: args.external_heave,
        signals: true,
    };
    options.check().map_err(failure)?;
    Ok(options)
}

/// The server's failures as the CLI's: an address it cannot bind is bad input (exit 2).
fn failure(e: ahc_hil::Error) -> anyhow::Error {
    match e {
        ahc_hil::Error::Bind { addr, source } => Error::bad_value(
            "--bind",
            addr,
            format!("an address this machine can listen on ({source})"),
        )
        .into(),
        ahc_hil::Error::Exposed { addr } => Error::BadInput {
            message: format!(
                "`--bind {addr}` is not loopback, so `--allow` must name the networks that may \
                 connect, e.g. `--allow {ALLOW_EXAMPLE}`: Modbus TCP has no authentication, and \
                 every host that reaches the port could enable the drive and move the valve"
            ),
            key: Some("--allow".into()),
            value: None,
            allowed: Some(format!("CIDR[,CIDR…], e.g. {ALLOW_EXAMPLE}")),
            file: None,
        }
        .into(),
        ahc_hil::Error::Plant(e) => e.into(),
        ahc_hil::Error::Io(e) => e.into(),
        e @ ahc_hil::Error::Thread(_) => Error::Internal(e.to_string()).into(),
    }
}

pub fn run(args: &Serve) -> Result<()> {
    let common = &args.common;
    if args.print_register_map {
        if common.json {
            print_json(&render::rows())?;
        } else {
            print!("{}", render::text());
        }
        return Ok(());
    }
    let sources = common.sources();
    let params = load::config(&sources)?;
    let sheaves = lists::single_sheave(args.sheaves.sheaves.as_deref(), &params)?;
    let catalog = load::catalog(&sources)?;
    let options = options(args)?;
    let dir = RunDir::prepare(&args.out)?;
    let (params, sizing) = ahc::pipeline::drive(&params, &catalog, sheaves)?;
    let allow = options.allow.clone();
    let server = Server::start(&params, sheaves, options).map_err(failure)?;
    eprintln!(
        "ahc serve: {sheaves} sheaves, step {} s at {}× real time, Modbus TCP on {} \
         (unit id 0, 1 or 255); SIGINT/SIGTERM stops and writes {}",
        args.step,
        args.speed,
        server.local_addr(),
        args.out.display()
    );
    if let Some(allow) = &allow {
        warn_exposed(server.local_addr(), allow);
    }
    let outcome = server.wait().map_err(failure)?;
    write_atomic(
        &dir.path().join("timeseries.csv"),
        &timeseries_csv(&outcome.run.samples)?,
    )?;
    write_json(&dir.path().join("summary.json"), &outcome.summary)?;
    let target = dir.target().to_path_buf();
    dir.commit(manifest(
        "serve",
        &sources,
        &params,
        entries_used_by(sizing.as_ref(), true),
    ))?;
    if common.json {
        print_json(&outcome.summary)?;
    } else {
        print_summary(&outcome.summary);
    }
    eprintln!(
        "wrote {}/ (timeseries.csv, summary.json, manifest.json)",
        target.display()
    );
    Ok(())
}

/// Beyond loopback every allowed host can drive the plant: say so where the operator looks.
fn warn_exposed(addr: SocketAddr, allow: &AllowList) {
    if !ahc_hil::allow::is_loopback(addr) {
        eprintln!(
            "ahc serve: warning: listening on {addr}, beyond loopback: Modbus TCP has no \
             authentication, every host in {allow} can enable the drive and move the valve"
        );
    }
}

fn print_summary(s: &Summary) {
    let l = &s.lateness;
    println!(
        "serve — {} sheaves, {} steps of {} s ({:.1} s simulated in {:.1} s wall, {}×)",
        s.sheaves, s.steps, s.step_s, s.simulated_time_s, s.wall_time_s, s.speed
    );
    println!(
        "  step lateness p50 / p99 / max   {:.0} / {:.0} / {:.0} µs, {} overruns",
        l.p50_us, l.p99_us, l.max_us, s.overruns
    );
    println!(
        "  CPU (share of one core)         plant thread {:.1} %, process {:.1} %",
        100.0 * s.cpu_share_of_one_core.plant_thread,
        100.0 * s.cpu_share_of_one_core.process
    );
    let m = &s.modbus;
    println!(
        "  Modbus                          {} connections ({} refused, {} evicted, {} timed out), \
         {} requests, {} exceptions",
        m.connections_accepted,
        m.connections_rejected,
        m.connections_evicted,
        m.connections_timed_out,
        m.requests,
        m.exceptions
    );
    println!(
        "  watchdog trips                  {} ({} valve commands)",
        s.watchdog_trips, s.valve_command_writes
    );
    println!(
        "  compensation efficiency         {}",
        measured(&s.window.compensation_efficiency, 100.0, 2, " %")
    );
}
