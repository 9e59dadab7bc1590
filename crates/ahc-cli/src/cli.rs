//! Command-line surface (docs/outputs.md).

use ahc_io::{Config, Sources};
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

#[derive(Debug, Parser)]
#[command(
    name = "ahc",
    version,
    about = "Model, simulate and dimension active heave compensation for offshore draw-works"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Options every command shares.
#[derive(Debug, Args, Clone, PartialEq)]
pub struct Common {
    /// TOML config; keys it names override the embedded default (the paper's rig).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Override one config key after `--config` (repeatable), e.g. `--set heave.amplitude_m=2`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Component catalogue (TOML with `[[gearbox]]`, `[[motor]]`, … lists); each list it has
    /// replaces the embedded one.
    #[arg(long, value_name = "FILE")]
    pub catalog: Option<PathBuf>,
    /// Print exactly one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// No progress on stderr (a bar on a terminal, a line every few seconds otherwise).
    #[arg(long)]
    pub quiet: bool,
}

impl Common {
    /// The inputs the flags name, for ahc-io to load and the manifest to record.
    pub fn sources(&self) -> Sources {
        Sources {
            config: self.config.clone().map(Config::File),
            sets: self.set.clone(),
            catalog: self.catalog.clone(),
        }
    }
}

/// `--sheaves` of the commands that run several configurations.
#[derive(Debug, Args, Clone, PartialEq)]
pub struct SheaveList {
    /// Sheave counts: one (`7`), a list (`3,5,7`) or an odd range (`3..13`); default 3..13.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub sheaves: Option<String>,
}

/// `--sheaves` of the commands that run one configuration.
#[derive(Debug, Args, Clone, PartialEq)]
pub struct OneSheave {
    /// One odd sheave count, 3..41 (default: `rig.sheaves` of the config, 7).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub sheaves: Option<String>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Write the full default config, every key commented (unit, meaning, source).
    Init {
        /// Target file (stdout when omitted).
        file: Option<PathBuf>,
        /// Overwrite an existing file.
        #[arg(long)]
        force: bool,
    },
    /// Static dimensioning, slip and bending checks (paper §3.1, Table 3).
    Static {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sheaves: SheaveList,
    },
    /// Hydraulic sizing: gearbox, motor, servo valves, HPUs (paper §4.1, Table 2).
    Size {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sheaves: SheaveList,
    },
    /// Tune the cascade gains for LC1 (Nelder–Mead; requirements and a 6 dB gain margin kept);
    /// prints them ready to paste into a config.
    Tune {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sheaves: OneSheave,
        /// Simplex iterations.
        #[arg(long, default_value_t = 40, allow_negative_numbers = true,
              value_parser = clap::value_parser!(u64).range(1..=10_000))]
        iterations: u64,
    },
    /// Simulate a scenario; writes DIR/timeseries.csv (or .parquet), summary.json, plots/ and
    /// manifest.json.
    Simulate {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sheaves: OneSheave,
        /// Scenario to run.
        #[arg(long, value_enum)]
        scenario: Scenario,
        /// Simulated time [s] (default: static-hold and heave 100 s, landing 60 s, drive-step 8 s);
        /// for sea the record after the run-in `load_cases.sea_settling_s` (default 1200 s after
        /// 60 s), as for `operability`. The load-case lengths are config keys.
        #[arg(long, value_name = "S", allow_negative_numbers = true)]
        duration: Option<f64>,
        /// drive-step: valve command of the steps, −1..1 (default 0.5).
        #[arg(long, value_name = "U", allow_hyphen_values = true)]
        command: Option<f64>,
        /// Time-series file: csv (timeseries.csv) or parquet (timeseries.parquet, columnar and
        /// compressed, about an eighth of the CSV; docs/outputs.md §4.2).
        #[arg(long, value_enum, default_value_t = Format::Csv)]
        format: Format,
        /// Output directory [default: out/<scenario>]; written whole, or left as it was.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Design optimization: size and simulate every candidate (derived gains), pick the cheapest that
    /// passes (paper §6.2, Table 4); writes DIR/optimize.json.
    Optimize {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sweep: OptimizeSweep,
        /// Output directory; written whole, or left as it was.
        #[arg(long, value_name = "DIR", default_value = "out/optimize")]
        out: PathBuf,
        /// Run only shard K of N (candidates i with i mod N = K − 1); `ahc merge` joins the
        /// shards' directories into the single-machine result.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        /// Size, simulate and cost each compensation family of the comma list (active, passive,
        /// semi-active) for every sheave count; the cheapest over its life that passes wins
        /// (docs/model.md §15.6); writes DIR/families.json, families.html and the efficiency
        /// figures under plots/.
        #[arg(long, value_name = "LIST", conflicts_with_all = ["shard", "space"])]
        families: Option<String>,
    },
    /// Join the directories of every shard of one sweep (`--shard K/N`) into the result one
    /// machine would have written; refuses shards of different inputs or an incomplete split.
    Merge {
        /// The shards' output directories, in any order.
        #[arg(required = true, value_name = "DIR")]
        dirs: Vec<PathBuf>,
        /// Output directory; written whole, or left as it was.
        #[arg(long, value_name = "DIR", default_value = "out/merged")]
        out: PathBuf,
        /// Print exactly one JSON document on stdout.
        #[arg(long)]
        json: bool,
    },
    /// Serve the plant in real time over Modbus TCP for hardware-in-the-loop tests of an outside
    /// controller; Ctrl-C (SIGINT) or SIGTERM stops it and writes DIR/timeseries.csv,
    /// summary.json and manifest.json.
    Serve(Serve),
    /// Operability: a grid of irregular sea states on one design, each an LC3 run; per cell
    /// η_rms and the failing requirement, with a scatter diagram the operability in %.
    ///
    /// Every cell is `simulate --scenario sea` of the configured rig, on the continuous
    /// controller unless `--sampled` (so `solver.method = "auto"` runs it with the BDF), in a JONSWAP sea
    /// (Pierson–Moskowitz with `--set sea.kind=pierson-moskowitz`) of its Hs and Tp:
    /// `load_cases.sea_settling_s` (60 s) of settling, then `--duration` of record, seed
    /// `sea.seed`, crane-tip motion through `vessel.rao`. A cell passes when η_rms ≥
    /// `load_cases.min_rms_efficiency` (95 %) and every LC1 limit holds; a cell steeper than
    /// 2π Hs / (g Tp²) = 0.1 is not run (the waves would break). Cells run in parallel and the
    /// result does not depend on the thread count.
    ///
    /// Writes DIR/operability.json (settings and every cell's verdict), operability.csv (one
    /// row per cell), plots/operability_eta.svg|png (heat map of η_rms over Hs × Tp) and
    /// manifest.json, and prints the Hs × Tp table. Exit 0 also when cells fail (they are the
    /// result), 2 for bad input, 3 when the run itself failed. See docs/outputs.md §10.
    Operability(OperabilityArgs),
    /// A subsea lift on one design: in air, the splash zone, stations at depth, the landing.
    ///
    /// In air, through the splash zone, holding at every station depth (with the hook's and
    /// the payload's feedback each), landing on the seabed at `environment.water_depth_m` —
    /// every phase on the lift line `[line]` that puts the payload
    /// where it starts, all on the drive the heaviest phase needs, in the configured sea
    /// (`sea.kind = "sinusoid"` reads as JONSWAP). The embedded catalogue sizes the default
    /// sea's lift drive for 3 sheaves (`--sheaves 3`), not for the rig's default 7.
    ///
    /// Writes DIR/lift.json (every phase's summary, line metrics and periods), lift.csv (one row
    /// per phase and feedback), plots/lift_period|lift_amplification|lift_tension.svg|png,
    /// lift.html and manifest.json, and prints the phase table. Exit 0 also when phases fail
    /// requirements (they are the result), 2 for bad input, 3 when a run failed. With
    /// `--shard K/N` it runs only that shard's phases (drive, period curve and sea band
    /// still from every phase) and `ahc merge` joins the shards' directories into the
    /// single-machine result; `ahc slurm lift` runs the shards as a job array. See
    /// docs/outputs.md §11 and docs/model.md §13.
    Lift(LiftArgs),
    /// A lift plan: per phase and peak period the largest Hs every criterion allows (OPLIM).
    ///
    /// Each phase (`--phases`: sea, in-air, splash, station, station:DEPTH_M, landing) runs on
    /// the lift line that puts the payload where it starts and on the lift's drive, as `ahc
    /// lift` runs it. At each sea state it runs `plan.seeds` seeds with random amplitudes over
    /// `load_cases.reference_period_s` (3 h) after the run-in, fits a Gumbel distribution to
    /// each response's maxima and judges the criteria (slack, DAF, line and wire capacity,
    /// snap loads, contact speed) on the most probable maxima; a search on Hs to
    /// `plan.resolution_m`, from the frequency-domain screen's estimate for a stationary phase
    /// and from the bottom otherwise, finds OPLIM. With an α table, OPWF = α·OPLIM; with a
    /// scatter diagram, the share of it in which the lift may start. The embedded catalogue
    /// sizes the default sea's lift drive for 3 sheaves (`--sheaves 3`).
    ///
    /// Writes DIR/plan.json (every sea state run: criteria, extremes, every seed's maxima),
    /// plan.csv (one row per phase and Tp), seeds.csv, plots/plan_oplim.svg|png, plan.html and
    /// manifest.json. Exit 0 also when a phase allows no sea state (OPLIM 0 is a result), 2
    /// for bad input, 3 when a run failed. See docs/plan.md and docs/outputs.md §12.
    Plan(PlanArgs),
    /// Write Slurm batch scripts that run a sweep as a job array of shards and merge them in a
    /// job that depends on it; `--submit` also submits them with sbatch.
    Slurm {
        #[command(subcommand)]
        sweep: SlurmSweep,
    },
    /// The paper's whole study in one run: static table, slip check, sizing, optimization, LC1
    /// and LC2 of the chosen design with the uncompensated reference, a 16-cell operability
    /// overview (120 s sea states), figures, DIR/report.html.
    Study {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sheaves: SheaveList,
        /// Output directory; written whole, or left as it was.
        #[arg(long, value_name = "DIR", default_value = "out/study")]
        out: PathBuf,
    },
    /// Export the plant as an FMI 2.0 FMU (Model Exchange and Co-Simulation in one file) for
    /// Simulink, OpenModelica, OSP, FMPy …; the drive is chosen as `simulate` chooses it
    /// (docs/interfaces.md).
    ExportFmu {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sheaves: OneSheave,
        /// The FMU file to write (a path ending in `.fmu`; an existing `.fmu` is replaced).
        #[arg(long, value_name = "FILE.fmu", default_value = "out/ahc.fmu")]
        out: PathBuf,
    },
}

/// The flags of `ahc lift`.
#[derive(Debug, Args, Clone)]
pub struct LiftArgs {
    #[command(flatten)]
    pub common: Common,
    #[command(flatten)]
    pub sweep: LiftSweep,
    /// Run only shard K of N (1-based) of the phases (in index order: in air, splash, each
    /// station with hook then payload feedback, landing; phase i with i mod N = K − 1);
    /// `ahc merge` joins the shards' directories into the single-machine result.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output directory; written whole, or left as it was.
    #[arg(long, value_name = "DIR", default_value = "out/lift")]
    pub out: PathBuf,
}

/// What a subsea lift runs (`ahc lift`, `ahc slurm lift`).
#[derive(Debug, Args, Clone, PartialEq)]
pub struct LiftSweep {
    #[command(flatten)]
    pub sheaves: OneSheave,
    /// Station depths [m below the mean water level]: a list (`100,1000`) or a range
    /// `a..b:step`; each above the seabed at `environment.water_depth_m` (3000 m by default,
    /// where the landing runs).
    #[arg(
        long,
        value_name = "LIST",
        default_value = "100,500,1000,2000",
        allow_hyphen_values = true
    )]
    pub depths: String,
    /// Record of every hold (in air, stations) after settling [s], 0 < S <= 2e4 (default
    /// `load_cases.sea_duration_s`, 1200 s).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
}

/// The flags of `ahc plan`.
#[derive(Debug, Args, Clone)]
pub struct PlanArgs {
    #[command(flatten)]
    pub common: Common,
    #[command(flatten)]
    pub sweep: PlanSweep,
    /// Run only shard K of N (1-based) of the phase × Tp cells; `ahc merge` joins the shards.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output directory; written whole, or left as it was.
    #[arg(long, value_name = "DIR", default_value = "out/plan")]
    pub out: PathBuf,
}

/// What a lift plan runs (`ahc plan`, `ahc slurm plan`).
#[derive(Debug, Args, Clone, PartialEq)]
pub struct PlanSweep {
    #[command(flatten)]
    pub sheaves: OneSheave,
    /// Phases, comma-separated: sea (load case 3 on the rig), in-air, splash, station (at
    /// `lift.station_depth_m`), station:DEPTH_M, landing (at `environment.water_depth_m`).
    #[arg(long, value_name = "LIST", default_value = ahc::design::plan::DEFAULT_PHASES)]
    pub phases: String,
    /// Peak periods [s]: a list (`6,8,10`) or a range `a..b:step`.
    #[arg(
        long,
        value_name = "LIST",
        default_value = ahc::design::plan::DEFAULT_TP_S,
        allow_hyphen_values = true
    )]
    pub tp: String,
    /// Run only these Hs [m] (a list or a range) at every phase and Tp instead of the
    /// bisection: the seed sweep of given sea states.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub hs: Option<String>,
    /// Seeds per sea state, at least 5 (default `plan.seeds`, 20).
    #[arg(long, value_name = "N")]
    pub seeds: Option<u32>,
    /// Reference period of a stationary phase [s] (default
    /// `load_cases.reference_period_s`, 10800 s), at least 10 zero-crossing periods.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// α table CSV `planned_duration_h,hs_m,alpha` for OPWF = α·OPLIM (default
    /// `plan.alpha_file`; none shipped).
    #[arg(long, value_name = "CSV")]
    pub alpha: Option<PathBuf>,
    /// Planned duration of the operation the α table is read at [h] (default
    /// `plan.planned_duration_h`).
    #[arg(long, value_name = "H", allow_negative_numbers = true)]
    pub planned_hours: Option<f64>,
    /// Wave scatter diagram CSV `hs_m,tp_s,probability`: the share of it in which the lift
    /// may start.
    #[arg(long, value_name = "CSV")]
    pub scatter: Option<PathBuf>,
    /// Run the sampled 1 kHz controller (default: its continuous equivalent, as sweeps run;
    /// a phase with the payload's feedback always runs sampled).
    #[arg(long)]
    pub sampled: bool,
    /// Search every phase from the bottom, without the frequency-domain screen's estimate
    /// (sets `plan.screen = false`).
    #[arg(long)]
    pub no_screen: bool,
    /// Run each sea state's seeds in batches of 5 and stop once every criterion's verdict is
    /// decided by its interval; `--seeds` is then the most (sets `plan.early_stop = true`).
    #[arg(long)]
    pub early_stop: bool,
    /// Also write every seed's full record, streamed as it runs, under
    /// DIR/records/<phase>/tp-<Tp>/hs-<Hs>/seed-<k>/ (3 h of one seed is ~700 MB of CSV).
    #[arg(long)]
    pub records: bool,
    /// Format of `--records`: `csv` or `parquet` (about an eighth of the CSV).
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
}

/// The flags of `ahc operability`.
#[derive(Debug, Args, Clone)]
pub struct OperabilityArgs {
    #[command(flatten)]
    pub common: Common,
    #[command(flatten)]
    pub sweep: OperabilitySweep,
    /// Output directory; written whole, or left as it was.
    #[arg(long, value_name = "DIR", default_value = "out/operability")]
    pub out: PathBuf,
    /// Run only shard K of N (cells i, Hs-major, with i mod N = K − 1); `ahc merge` joins the
    /// shards' directories into the single-machine result.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
}

/// What `operability` runs; `ahc slurm operability` passes the same flags to every shard.
#[derive(Debug, Args, Clone, PartialEq)]
pub struct OperabilitySweep {
    #[command(flatten)]
    pub sheaves: OneSheave,
    /// Significant wave heights [m]: a list (`1,2,3`) or a range `a..b:step` (`0.5..4:0.5`);
    /// each 0.05..20 m. Default 0.5..4:0.5, or the scatter's Hs values with `--scatter`.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub hs: Option<String>,
    /// Peak periods [s]: a list (`6,8,10`) or a range `a..b:step` (`4..16:2`); each 2..30 s.
    /// Default 4..16:2, or the scatter's Tp values with `--scatter`.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub tp: Option<String>,
    /// Wave scatter diagram, CSV `hs_m,tp_s,probability` (`#` comments; probabilities are
    /// normalized; see data/seas/example-scatter.csv): weights the passing cells into the
    /// operability in %. Without --hs/--tp the grid is the scatter's.
    #[arg(long, value_name = "CSV")]
    pub scatter: Option<PathBuf>,
    /// Evaluated record of every cell after settling [s], 0 < S <= 2e4 (default
    /// `load_cases.sea_duration_s`, 1200 s; settling `load_cases.sea_settling_s` comes first).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Simulate the cells with the sampled 1 kHz controller (default: the faster continuous mode,
    /// as `optimize`).
    #[arg(long)]
    pub sampled: bool,
}

/// What `optimize` sweeps; `ahc slurm optimize` passes the same flags to every shard.
#[derive(Debug, Args, Clone, PartialEq)]
pub struct OptimizeSweep {
    #[command(flatten)]
    pub sheaves: SheaveList,
    /// Search sheave count × catalogue drum × gear ratio, not only the sheave counts.
    #[arg(long)]
    pub space: bool,
    /// Simulate candidates with the sampled controller (default: the continuous mode).
    #[arg(long)]
    pub sampled: bool,
}

/// The sweeps `ahc slurm` can spread over a cluster.
#[derive(Debug, Subcommand)]
pub enum SlurmSweep {
    /// `ahc optimize` as a job array (its flags are passed to every shard).
    Optimize {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sweep: OptimizeSweep,
        #[command(flatten)]
        slurm: SlurmFlags,
    },
    /// `ahc operability` as a job array (its flags are passed to every shard).
    Operability {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sweep: OperabilitySweep,
        #[command(flatten)]
        slurm: SlurmFlags,
    },
    /// `ahc plan` as a job array of its phase × Tp cells (its flags are passed to every
    /// shard).
    Plan {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sweep: PlanSweep,
        #[command(flatten)]
        slurm: SlurmFlags,
    },
    /// `ahc lift` as a job array of its phases (its flags are passed to every shard).
    Lift {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        sweep: LiftSweep,
        #[command(flatten)]
        slurm: SlurmFlags,
    },
}

/// How `ahc slurm` lays out and submits the jobs.
#[derive(Debug, Args, Clone, PartialEq)]
pub struct SlurmFlags {
    /// Number of shards, one array task each.
    #[arg(long, value_name = "N", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub shards: u32,
    /// Directory of the scripts, the logs, the shards (`shard-K`) and the merged result
    /// (`merged`); written whole, or left as it was.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Slurm partition of both jobs (default: the cluster's default partition).
    #[arg(long, value_name = "P")]
    pub partition: Option<String>,
    /// Time limit of each shard, in a form sbatch takes (`30`, `2:00:00`, `1-12`).
    #[arg(long, value_name = "T")]
    pub time: Option<String>,
    /// CPUs of each shard (its candidates run in parallel on them).
    #[arg(long, value_name = "C", default_value_t = 1, allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub cpus_per_task: u32,
    /// Submit the jobs with sbatch after writing the scripts.
    #[arg(long)]
    pub submit: bool,
}

/// `simulate --format`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// timeseries.csv: one text row per sample.
    Csv,
    /// timeseries.parquet: Parquet, time as doubles and signals as floats, zstd-compressed.
    Parquet,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Scenario {
    /// Drum held, rig heaving: the uncompensated reference.
    StaticHold,
    /// Open-loop valve steps on the hydraulic drive in still water.
    DriveStep,
    /// Load case 1: hold the submerged payload still under heave (AHC on).
    Heave,
    /// Load case 2: lower the payload 5 m onto the seabed and keep compensating.
    Landing,
    /// Load case 3: hold the payload in the configured sea (`[sea]`, e.g. `--set sea.kind=jonswap`).
    Sea,
    /// Load case 4: lower the payload on its lift line from in air through the splash zone at
    /// `lift.splash_speed_m_s`, in the configured sea.
    Splash,
    /// Load case 3 on the lift line that hangs the payload at `lift.station_depth_m`.
    Station,
}

/// `ahc serve` (docs/interfaces.md, "HIL").
#[derive(Debug, Args, Clone)]
pub struct Serve {
    #[command(flatten)]
    pub common: Common,
    #[command(flatten)]
    pub sheaves: OneSheave,
    /// Address to listen on (port 0: any free port, printed on stderr). Beyond loopback it
    /// needs `--allow`: Modbus TCP has no authentication.
    #[arg(long, value_name = "ADDR", default_value = "127.0.0.1:5020")]
    pub bind: String,
    /// Networks that may connect, e.g. 10.0.0.0/8,192.168.1.17/32; other peers are closed at
    /// accept and counted. Required when `--bind` is not loopback.
    #[arg(long, value_name = "CIDR[,CIDR…]")]
    pub allow: Option<String>,
    /// Plant step [s], 1e-4..0.01: simulated time per real-time tick.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.001,
        allow_negative_numbers = true
    )]
    pub step: f64,
    /// Pace K times faster than real time, 0.01..100 (tests).
    #[arg(
        long,
        value_name = "K",
        default_value_t = 1.0,
        allow_negative_numbers = true
    )]
    pub speed: f64,
    /// Stop after this simulated time [s] (default: run until SIGINT/SIGTERM).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// The rig heave comes from the heave holding registers, not from the config.
    #[arg(long)]
    pub external_heave: bool,
    /// Print the register map (address, type, word order, scale, unit, direction) and exit.
    #[arg(long)]
    pub print_register_map: bool,
    /// Output directory; written whole when the server stops, or left as it was.
    #[arg(long, value_name = "DIR", default_value = "out/serve")]
    pub out: PathBuf,
}
