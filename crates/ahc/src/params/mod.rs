//! Typed parameter set of the whole rig (docs/model.md §11 and the paper's Table 1), declared
//! one row per key ([`crate::schema`]), with a TOML overlay and cross-field validation. Plain
//! data: SI units inside, every key's unit in its name. It knows no domain beyond the integrator
//! settings below it.

mod overlay;

pub use crate::sim::Solver;
pub use overlay::{from_sources, from_toml_str, to_commented_toml};

use crate::schema::{KeyDoc, Rule, choice, closed, concat, count, positive, section};
use crate::sim::{MAX_SAMPLES, output_rows};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The complete parameter set: one section per table of the config file, in file order; the
/// schema is their keys in that order.
macro_rules! parameter_set {
    ($($field:ident: $section:ty,)*) => {
        /// The complete parameter set of one rig design and one study.
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
        #[serde(deny_unknown_fields)]
        pub struct Params {
            $(pub $field: $section,)*
            /// Data files the config names (`sea.file`, `vessel.rao`), as the front end read
            /// them: the library never opens a file.
            #[serde(skip)]
            pub files: Files,
        }

        const SECTIONS: &[&[KeyDoc]] = &[$(<$section>::KEYS,)*];

        /// Every config key in file order: meaning, source and allowed values.
        pub const SCHEMA: &[KeyDoc] = &concat::<{ count(SECTIONS) }>(SECTIONS);
    };
}

parameter_set! {
    rig: Rig,
    payload: Payload,
    travelling_block: TravellingBlock,
    sheave: Sheave,
    wire: Wire,
    compensator: Compensator,
    cost: LifeCycleCost,
    drum: Drum,
    seabed: Seabed,
    environment: Environment,
    line: Line,
    lift: Lift,
    heave: Heave,
    sea: Sea,
    vessel: Vessel,
    slip: Slip,
    hpu: Hpu,
    valve: Valve,
    motor: Motor,
    gearbox: Gearbox,
    lowering: Lowering,
    sizing: Sizing,
    controller: Controller,
    sensors: Sensors,
    load_cases: LoadCases,
    criteria: Criteria,
    plan: Plan,
    solver: Solver,
    hil: Hil,
}

/// The text of the data files a config names, read by the front end (relative to the config
/// file) and parsed where it is used ([`crate::environment::load_files`] checks it).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Files {
    /// `sea.file`, when `sea.kind = "time-series"`.
    pub sea_record: Option<Arc<str>>,
    /// `vessel.rao`, when it names a CSV file.
    pub vessel_rao: Option<Arc<str>>,
}

choice! {
    /// How the controller runs.
    pub enum ControlMode {
        /// Sampled at `sample_period_s` with zero-order hold, as a PLC runs it.
        Sampled = "sampled",
        /// The same law in continuous time (no sampling, noise or delay): for fast design
        /// sweeps, checked against the sampled mode by a test.
        Continuous = "continuous",
    }
}

impl ControlMode {
    /// The sampled controller when `sampled`, else the continuous one (the mode sweeps run by
    /// default, as `--sampled` and Python's `sampled=` choose).
    pub fn sampled_if(sampled: bool) -> ControlMode {
        if sampled {
            ControlMode::Sampled
        } else {
            ControlMode::Continuous
        }
    }
}

choice! {
    /// What the controller holds still (docs/model.md §13.4).
    pub enum Feedback {
        /// The hook (the block), from the MRU heave and the drum encoder.
        Hook = "hook",
        /// The hook, and the payload's slow drift from an acoustic position reading.
        Payload = "payload",
    }
}

choice! {
    /// Where the controller gains come from.
    pub enum GainSource {
        /// From the plant: hydraulic natural frequency, valve flow gain, inertias
        /// (docs/model.md §7).
        Derived = "derived",
        /// The `*_gain` keys of `[controller]`.
        Manual = "manual",
    }
}

choice! {
    /// Which hydraulic drive a closed-loop simulation uses.
    pub enum DriveSource {
        /// The cheapest catalogue drive for the sheave count (`ahc size`), replacing the
        /// `[gearbox]`, `[motor]`, `[valve]` and `[hpu]` ratings.
        Sized = "sized",
        /// The `[gearbox]`, `[motor]`, `[valve]` and `[hpu]` keys as written (defaults: the
        /// paper's Table 2, sized for 3 sheaves).
        Config = "config",
    }
}

choice! {
    /// How the amplitudes of an irregular sea's harmonics are drawn (docs/seas.md §2).
    pub enum Amplitudes {
        /// `a_k = sqrt(2 E_k)` exactly: every seed has the spectrum's `m0`; records vary by
        /// their phases only, a fifth less from seed to seed than a real sea's.
        Fixed = "fixed",
        /// Rayleigh-distributed `a_k` (complex Gaussian coefficients): the seed-to-seed spread of
        /// a real sea, for statistics over many seeds.
        Random = "random",
    }
}

choice! {
    /// What moves the rig (docs/seas.md).
    pub enum SeaKind {
        /// The `[heave]` sinusoid (paper eq 10).
        Sinusoid = "sinusoid",
        /// JONSWAP spectrum (DNV-RP-C205 §3.5.5).
        Jonswap = "jonswap",
        /// Pierson–Moskowitz spectrum.
        PiersonMoskowitz = "pierson-moskowitz",
        /// A measured record, `sea.file`.
        TimeSeries = "time-series",
    }
}

choice! {
    /// Which family of heave compensation the rig has (docs/model.md §15).
    pub enum CompensatorKind {
        /// The paper's active drum drive alone: no compensator at the crown.
        Active = "active",
        /// A passive compensator at the crown (gas spring), the drum only lowers and holds.
        Passive = "passive",
        /// The passive compensator at the crown and the active drum correcting what it leaves.
        SemiActive = "semi-active",
    }
}

section! {
    /// Reeving choice.
    pub struct Rig in "rig" {
        sheaves: u32 = 7, Rule::OddInt { min: 3, max: 41 }, "total sheave count n (crown + travelling block); falls = n - 1", "paper §6.2: 7 is the chosen design";
        drive: DriveSource = DriveSource::Sized, DriveSource::RULE, "hydraulic drive of simulations: sized (cheapest catalogue drive for the sheave count, as `ahc size`) or config (the [gearbox], [motor], [valve], [hpu] keys as written)", "docs/model.md (sizing): every sheave count gets a drive that fits it";
    }
}

section! {
    /// Submerged payload (paper Table 1; volume docs/model.md §11).
    pub struct Payload in "payload" {
        mass_kg: f64 = 10_000.0, closed(1.0, 1e6), "payload mass m_pl [kg]", "paper Table 1";
        volume_m3: f64 = 2.025, closed(0.0, 1e3), "displaced volume V_pl [m³]", "docs/model.md §11: reproduces Table 1's 40,940 N";
        area_m2: f64 = 1.5, closed(0.0, 1e3), "cross-section A_pl for drag [m²]", "paper Table 1";
        drag_coefficient: f64 = 1.8, closed(0.0, 10.0), "drag coefficient C_d [-]", "paper §3.2.2";
        height_m: f64 = 1.35, closed(0.01, 100.0), "height H_p, for the submerged share in the splash zone (with a lift line) [m]", "assumed: V_pl / A_pl of the paper's payload";
        added_mass_coefficient: f64 = 1.0, closed(0.0, 10.0), "added mass A33 = C_A ρ V_pl of the submerged payload, with a lift line (the paper's rigid payload has none) [-]", "assumed; DNV-RP-N103 Appendix A tabulates C_A by shape (a cube about 0.7, a flat plate more)";
        slamming_coefficient: f64 = 5.0, closed(0.0, 20.0), "slamming coefficient C_s of the payload's bottom entering the water, F = ½ ρ C_s A_pl v² [-]", "assumed: DNV-RP-N103 §3.2 asks C_s ≥ π for a flat bottom";
        slamming_depth_m: f64 = 0.1, closed(0.0, 10.0), "depth of the bottom below the surface over which slamming acts: the impulse is ½ ρ C_s A_pl v d_s [m]", "assumed";
    }
}

section! {
    /// Travelling block body (without its sheaves).
    pub struct TravellingBlock in "travelling_block" {
        mass_kg: f64 = 400.0, closed(0.0, 1e6), "travelling block body mass m_tb, sheaves excluded [kg]", "paper Table 1";
    }
}

section! {
    /// One sheave (all sheaves identical, paper Table 1).
    pub struct Sheave in "sheave" {
        mass_kg: f64 = 26.0, closed(0.1, 1e4), "mass of one sheave m_sh [kg]", "paper Table 1";
        outer_diameter_m: f64 = 0.525, closed(0.05, 5.0), "sheave tread diameter D_sh [m]", "paper Table 1";
        bore_diameter_m: f64 = 0.075, closed(0.005, 2.0), "bearing bore diameter D_sh_i; bearing radius R_b = D_sh_i/2 [m]", "paper Table 1, docs/model.md §11";
        bearing_friction: f64 = 0.1, closed(0.0, 1.0), "bearing-pin friction coefficient μ [-]", "paper §3.2.8";
        friction_velocity_m_s: f64 = 1e-3, closed(1e-5, 0.1), "tanh smoothing width v_ε of the Coulomb friction [m/s]", "docs/model.md §2–5 (paper appendix 'transitional slope')";
        locked: bool = false, Rule::Bool, "sheaves braked (no rotation): for verification against locked-sheave formulas", "modelling option, default off";
    }
}

section! {
    /// Wire rope (22 mm, docs/model.md §11).
    pub struct Wire in "wire" {
        diameter_m: f64 = 0.022, closed(0.002, 0.2), "rope diameter D_w [m]", "paper Table 1";
        mass_per_length_kg_m: f64 = 2.0, closed(0.01, 100.0), "rope mass per metre μ_w [kg/m]", "docs/model.md §11: 525 kg / 262.5 m";
        fall_length_m: f64 = 262.5, closed(1.0, 1e4), "length of one fall L_i (crown to travelling block) [m]", "docs/model.md §11";
        lead_length_m: f64 = 43.75, closed(0.5, 1e4), "length of the lead line and of the dead line L_o [m]", "docs/model.md §11";
        metallic_area_m2: f64 = 0.06 / 262.5, closed(1e-6, 0.05), "metallic cross-section A_m [m²]", "docs/model.md §11: V_w / L_i";
        modulus_pa: f64 = 1.0e11, closed(1e9, 3e11), "rope modulus E [Pa]", "docs/model.md §11";
        damping_time_s: f64 = 0.1, closed(0.0, 1.0), "damping time τ_c, c = τ_c·k [s]", "paper §3.2.3 ('10 % of the spring coefficient')";
        min_breaking_load_n: f64 = 340e3, closed(1e3, 1e8), "minimum breaking load MBL [N]", "docs/model.md §11 (catalogue, 22 mm rope)";
        design_safety_factor: f64 = 5.0, closed(1.0, 100.0), "required safety factor against MBL [-]", "docs/model.md §9 (assumed)";
        falls_submerged: bool = true, Rule::Bool, "falls are in water (buoyant wire); lead and dead line are in air", "docs/model.md §2–5 (assumed: the block hangs 260 m down)";
    }
}

section! {
    /// The crown-mounted passive compensator of the passive and semi-active families
    /// (docs/model.md §15.1); ignored when `kind = "active"`.
    pub struct Compensator in "compensator" {
        kind: CompensatorKind = CompensatorKind::Active, CompensatorKind::RULE, "compensation family: active (the paper's drum drive alone), passive (gas-spring cylinders under the crown, the drum only lowers and holds) or semi-active (both: the drum corrects what the cylinders leave)", "paper §1 weighs the three families; docs/model.md §15";
        cylinders: u32 = 2, Rule::Int { min: 1, max: 16 }, "compensator cylinders n_c carrying the crown, each with its own gas volume", "assumed: crown-mounted compensators carry the crown on a pair of cylinders";
        bore_m: f64 = 0.0, closed(0.0, 2.0), "piston bore of one cylinder; 0 = the smallest whose gas pressure at full stroke stays within compensator.pressure_rating_bar (a sized design takes the catalogue's next bore) [m]", "docs/model.md §15.2";
        stroke_m: f64 = 7.62, closed(0.1, 30.0), "cylinder stroke S, at least the design heave 2 × heave.amplitude_m; the static load sits at mid-stroke [m]", "assumed: 25 ft, a usual crown-mounted compensator stroke";
        pressure_rating_bar: f64 = 207.0, closed(10.0, 700.0), "rated pressure of cylinders and gas bottles [bar]", "assumed: 3,000 psi, a usual rating of such cylinders and bottles";
        spring_period_s: f64 = 30.0, closed(1.0, 1000.0), "undamped natural period of the load on the gas spring, T = 2π sqrt(M_eff / k), which sets the gas volume V_0 [s]", "assumed: three times the paper's 10 s heave period, well above resonance";
        gas_exponent: f64 = 1.3, closed(1.0, 1.4), "polytropic exponent n of the gas, 1.0 isothermal to 1.4 adiabatic nitrogen [-]", "assumed: large bottles cycled at wave periods are nearer adiabatic than isothermal";
        orifice_drop_bar: f64 = 1.0, closed(0.0, 200.0), "pressure drop of the orifice between cylinder and gas volume at a stroke speed of 1 m/s, Δp = K_or |q| q [bar]", "assumed: about 10 m of line and fittings sized for 2–3 m/s oil speed at 1 m/s stroke speed";
        seal_friction_share: f64 = 0.02, closed(0.0, 0.5), "Coulomb seal friction F_c of one cylinder as a share of its static load [-]", "assumed: cylinder seal friction is typically 1–3 % of the rated force";
        viscous_friction_n_s_m: f64 = 0.0, closed(0.0, 1e8), "viscous seal friction c_f of one cylinder [N s/m]", "assumed: in the orifice";
        friction_velocity_m_s: f64 = 1e-3, closed(1e-5, 0.1), "tanh smoothing width v_ε of the seal friction [m/s]", "as sheave.friction_velocity_m_s";
        end_stop_stiffness_n_m: f64 = 1e7, closed(1e3, 1e10), "stiffness of the end stops past either end of the stroke [N/m]", "assumed: stiff against the gas spring and the wire";
        crown_mass_kg: f64 = 2000.0, closed(0.0, 1e6), "mass of the moving crown frame on the cylinders, its sheaves excluded [kg]", "assumed";
        drum_share: f64 = 1.0, closed(0.05, 1.0), "semi-active: share of the rig's heave (from the MRU) the drum is sized for and compensates, the gas springs left the rest; 1 = the drum compensates the crown's whole motion (MRU and stroke sensor) [-]", "docs/model.md §15.5: below 1 the seals hold the crown and η follows the share";
        lock_for_landing: bool = true, Rule::Bool, "semi-active: close the cylinders' lock valve when load case 2's lowering starts, so that the drum alone lowers and sets the payload down on a crown fixed to the rig", "docs/model.md §15.3: on the seabed the gas springs would lift the crown and the drum, following it, pay out without end";
    }
}

section! {
    /// Life-cycle cost: the components' cost (docs/model.md §8.3) plus the HPU's energy over the
    /// service life, discounted (docs/model.md §15.6). Defaults are illustrative.
    pub struct LifeCycleCost in "cost" {
        operating_hours_per_year: f64 = 2000.0, closed(0.0, 8760.0), "hours a year the compensator works [h]", "illustrative: a vessel compensating about a quarter of the year";
        energy_price_per_kwh: f64 = 1.5e-5, closed(0.0, 1.0), "price of one kWh drawn by the HPU, in the cost model's units (the paper's Table 4 units) [1/kWh]", "illustrative: 0.15 per kWh at an assumed 10,000 per cost unit";
        years: f64 = 20.0, closed(0.0, 100.0), "service life over which the energy is counted [years]", "illustrative: a usual design life of offshore equipment";
        discount_rate: f64 = 0.08, closed(0.0, 1.0), "yearly rate that discounts later years' energy to today [-]", "illustrative";
    }
}

section! {
    /// Active drum (paper Table 1, Fig 2; wall thickness docs/model.md §11).
    pub struct Drum in "drum" {
        diameter_m: f64 = 0.44, closed(0.1, 10.0), "drum barrel diameter d_D [m]", "paper Table 1";
        width_m: f64 = 0.44, closed(0.05, 10.0), "drum barrel width B_d [m]", "paper Table 1";
        wall_thickness_m: f64 = 0.03, closed(0.002, 1.0), "barrel wall thickness h_D [m]", "docs/model.md §11 (Table 1's 320 mm cannot be a wall)";
        end_disk_diameter_m: f64 = 0.71, closed(0.1, 20.0), "end disk diameter d_DE [m]", "paper Table 1";
        end_disk_thickness_m: f64 = 0.03, closed(0.002, 1.0), "end disk thickness [m]", "docs/model.md §11";
        density_kg_m3: f64 = 7850.0, closed(1000.0, 20000.0), "drum material density [kg/m³]", "docs/model.md §11 (steel)";
    }
}

section! {
    /// One-sided seabed spring-damper (paper §3.2.2).
    pub struct Seabed in "seabed" {
        position_m: f64 = -5.0, closed(-1e3, 0.0), "seabed level x_sb below the initial payload position [m]", "paper §2 (5 m lowering)";
        stiffness_n_m: f64 = 1e6, closed(0.0, 1e10), "seabed spring k_sb [N/m]", "paper §3.2.2";
        damping_n_s_m: f64 = 1e2, closed(0.0, 1e8), "seabed damper c_sb [N s/m]", "paper §3.2.2";
    }
}

section! {
    /// Sea water and gravity.
    pub struct Environment in "environment" {
        water_density_kg_m3: f64 = 1027.0, closed(0.0, 1500.0), "sea water density ρ [kg/m³]", "paper §3.2.2";
        gravity_m_s2: f64 = 9.81, closed(1.0, 30.0), "gravity g [m/s²]", "docs/model.md §11";
        water_depth_m: f64 = 3000.0, closed(1.0, 1e4), "water depth d: the seabed of a lift at depth lies at −d below the mean water level (with a lift line; the paper's rig uses seabed.position_m) [m]", "assumed: the deepest station of docs/model.md §13";
        hook_height_m: f64 = 10.0, closed(-1e4, 1e3), "height of the hook (travelling block) above the mean water level at rest, with a lift line [m]", "assumed: a crane hook over the deck";
    }
}

section! {
    /// The lift line between the hook and the payload (docs/model.md §13.1).
    pub struct Line in "line" {
        length_m: f64 = 0.0, closed(0.0, 1e4), "unstretched length L of the lift line between hook and payload; 0 = the payload hangs from the block as in the paper [m]", "paper: no lift line";
        diameter_m: f64 = 0.022, closed(0.001, 1.0), "rope diameter d_w: its displaced area π d²/4 and its skin friction [m]", "the rig's 22 mm rope (paper Table 1)";
        mass_per_length_kg_m: f64 = 2.0, closed(0.01, 1000.0), "rope mass per metre μ [kg/m]", "the rig's rope (docs/model.md §11)";
        axial_stiffness_n: f64 = 2.2857e7, closed(1e4, 1e11), "axial stiffness EA [N]", "the rig's rope: E A_m = 1e11 Pa · 2.2857e-4 m² (docs/model.md §11)";
        damping_time_s: f64 = 0.05, closed(0.0, 1.0), "axial damping time τ_a, c = τ_a EA/ℓ [s]", "assumed: a few % of critical at the line's fundamental mode";
        tangential_drag_coefficient: f64 = 0.01, closed(0.0, 1.0), "tangential (skin-friction) drag coefficient C_t, ½ ρ C_t π d ℓ |v| v per element [-]", "assumed: wire ropes lie near 0.005–0.02";
        max_element_length_m: f64 = 50.0, closed(0.1, 1e4), "largest element length when line.elements = 0 [m]", "docs/model.md §13.1: results at 2,000 m change < 1 % from 40 to 80 elements";
        elements: u32 = 0, Rule::Int { min: 0, max: 1000 }, "element count K; 0 = the fewest of at most line.max_element_length_m", "docs/model.md §13.1";
        min_breaking_load_n: f64 = 340e3, closed(1e3, 1e9), "minimum breaking load of the lift line MBL [N]", "the rig's 22 mm rope (docs/model.md §11)";
        design_safety_factor: f64 = 3.0, closed(1.0, 100.0), "required safety factor of the lift line against its MBL [-]", "assumed: a lift line is rated nearer 3 than the rig wire's 5; set your line's (docs/plan.md §1)";
    }
}

section! {
    /// The phases of a subsea lift (`ahc lift`, docs/model.md §13.3).
    pub struct Lift in "lift" {
        clearance_m: f64 = 5.0, closed(0.1, 100.0), "in air, the payload's bottom this far above the mean water level; after the splash zone, its top this far below it [m]", "assumed: clear of the wave crests of a lift's sea state";
        splash_speed_m_s: f64 = 0.5, closed(0.01, 5.0), "lowering speed through the splash zone [m/s]", "assumed: a usual crane speed through the splash zone";
        splash_accel_m_s2: f64 = 0.2, closed(0.01, 5.0), "largest acceleration of the lowering through the splash zone [m/s²]", "assumed";
        landing_height_m: f64 = 5.0, closed(0.5, 100.0), "height of the payload's bottom above the seabed when the landing at depth starts [m]", "paper §2: a 5 m lowering";
        station_depth_m: f64 = 1000.0, closed(1.0, 1e4), "depth of the payload's bottom below the mean water level in `simulate --scenario station`, above the seabed [m]", "assumed: a mid-depth station of docs/model.md §13";
    }
}

section! {
    /// Rig heave `z = A sin(2π f t)` (paper eq 10).
    pub struct Heave in "heave" {
        amplitude_m: f64 = 1.0, closed(0.0, 20.0), "rig heave amplitude A [m]", "paper eq 10";
        frequency_hz: f64 = 0.1, closed(0.01, 2.0), "rig heave frequency f [Hz]; up to 2 Hz, past the resonances of 9 sheaves and more", "paper eq 10";
    }
}

section! {
    /// The sea state (docs/seas.md; docs/seas.md).
    pub struct Sea in "sea" {
        kind: SeaKind = SeaKind::Sinusoid, SeaKind::RULE, "what moves the rig: the [heave] sinusoid, a JONSWAP or Pierson–Moskowitz sea, or a measured time series (sea.file)", "paper eq 10 (sinusoid); docs/seas.md";
        significant_wave_height_m: f64 = 2.5, closed(0.05, 20.0), "significant wave height Hs [m]", "docs/seas.md §1";
        peak_period_s: f64 = 8.0, closed(2.0, 30.0), "spectral peak period Tp [s]", "docs/seas.md §1";
        gamma: f64 = 0.0, Rule::Real { min: 0.0, max: 10.0, open_min: false }, "JONSWAP peak enhancement γ: 0 = DNV-RP-C205's rule from Hs and Tp, else 1 ≤ γ ≤ 10 (0 < γ < 1 is refused)", "DNV-RP-C205 §3.5.5";
        components: u32 = 300, Rule::Int { min: 10, max: 5000 }, "harmonic components of the irregular sea", "docs/seas.md §2: 300 equal-energy bins";
        seed: u64 = 1, Rule::Int { min: 0, max: i64::MAX }, "seed of the random frequencies, phases and amplitudes, each from its own stream (same seed, same sea)", "any";
        amplitudes: Amplitudes = Amplitudes::Fixed, Amplitudes::RULE, "fixed (a_k = sqrt(2 E_k): every record has the spectrum's m0) or random (Rayleigh a_k: a real sea's seed-to-seed spread, for statistics over seeds)", "docs/seas.md §2";
        file: String = String::new(), Rule::Text, "measured rig motion for kind = \"time-series\": CSV t_s,heave_m[,heave_velocity_m_s[,heave_accel_m_s2]], relative to the config file", "docs/seas.md §5";
    }
}

section! {
    /// The vessel that carries the rig (docs/seas.md §3).
    pub struct Vessel in "vessel" {
        rao: String = "unit".into(), Rule::Text, "vessel response: \"unit\" (the rig follows the wave), \"example-supply\" (shipped, illustrative) or a CSV RAO table", "docs/seas.md §3";
        crane_tip_x_m: f64 = 0.0, closed(-500.0, 500.0), "crane tip's longitudinal offset from the motion reference point x_t [m]", "docs/seas.md §3";
        crane_tip_y_m: f64 = 0.0, closed(-200.0, 200.0), "crane tip's transverse offset y_t [m]", "docs/seas.md §3";
        heading_deg: f64 = 180.0, closed(0.0, 360.0), "wave heading β: 180 head seas, 90 beam seas [deg]", "docs/seas.md §3";
    }
}

section! {
    /// Slip (Eytelwein, paper eq 33) and bending (paper §3.1) checks.
    pub struct Slip in "slip" {
        wire_sheave_friction: f64 = 0.25, closed(0.01, 1.0), "wire-sheave friction μ_wsh [-]", "paper eq 33";
        wrap_angle_rad: f64 = std::f64::consts::PI, closed(0.1, 20.0), "wrap angle β [rad]", "paper eq 33";
        min_d_over_d: f64 = 24.0, closed(0.0, 200.0), "required sheave-to-wire diameter ratio D_sh/D_w [-]", "paper §3.1";
    }
}

section! {
    /// Hydraulic power units (paper Table 2, docs/model.md §6): pressure-compensated pumps on a supply line.
    pub struct Hpu in "hpu" {
        count: u32 = 2, Rule::Int { min: 1, max: 20 }, "number of hydraulic power units in parallel", "paper Table 2";
        supply_pressure_bar: f64 = 260.0, closed(10.0, 700.0), "supply pressure setting p_s [bar]", "paper §4.1.5: 150 + 70 + 40";
        tank_pressure_bar: f64 = 1.0, closed(0.5, 20.0), "tank (return) pressure p_T, absolute [bar]", "docs/model.md §6 (assumed)";
        max_flow_l_min: f64 = 0.0, closed(0.0, 1e5), "largest flow of one unit [l/min]; 0 = unlimited", "catalogue; 0 = ideal source";
        compensator_droop_bar: f64 = 5.0, closed(0.1, 100.0), "pressure-compensator droop at full flow [bar]", "assumed: a stiff compensator";
        line_volume_l: f64 = 10.0, closed(0.1, 1e4), "supply line oil volume [l]", "assumed";
        accumulator_volume_l: f64 = 0.0, closed(0.0, 1e4), "gas volume V_0 of the supply line's accumulators at their pre-charge; 0 = none (a drive sized with sizing.hpu_accumulator sets it) [l]", "docs/model.md §6.1";
        accumulator_precharge_bar: f64 = 198.0, closed(1.0, 700.0), "gas pre-charge p_0 of the accumulators, below the lowest working pressure [bar]", "rule of thumb: 90 % of the lowest working pressure, here the 220 bar of motor and valve drops (paper §4.1.5)";
        accumulator_gas_exponent: f64 = 1.4, closed(1.0, 1.4), "polytropic exponent of the accumulators' gas, 1.0 isothermal to 1.4 adiabatic nitrogen [-]", "assumed: a bladder cycled at wave periods is near adiabatic";
        oil_mass_kg: f64 = 1000.0, closed(1.0, 1e6), "oil in the tank and circuit that the drive's heat warms [kg]", "assumed: a tank of three minutes of the paper's 2 × 200 l/min, at 0.87 kg/l";
        oil_specific_heat_j_kg_k: f64 = 1900.0, closed(500.0, 5000.0), "specific heat of the oil [J/(kg K)]", "mineral hydraulic oil, about 1.9 kJ/(kg K)";
        cooler_power_kw: f64 = 0.0, closed(0.0, 1e5), "heat the oil cooler removes [kW]; 0 = no cooler", "docs/model.md §15.4";
    }
}

section! {
    /// Servo valves: `count` identical critically lapped 4/3 valves in parallel (docs/model.md §6).
    pub struct Valve in "valve" {
        count: u32 = 2, Rule::Int { min: 1, max: 20 }, "servo valves in parallel, all driven by the same command n_sv", "paper Table 2";
        nominal_flow_l_min: f64 = 200.0, closed(1.0, 1e4), "catalogue flow of one valve at the nominal drop, full stroke [l/min]", "paper Table 2";
        nominal_pressure_drop_bar: f64 = 70.0, closed(1.0, 350.0), "catalogue total valve drop of the nominal flow (both edges) [bar]", "paper §4.1.5";
        natural_frequency_hz: f64 = 40.0, closed(1.0, 1000.0), "spool natural frequency ω_v/2π [Hz]", "docs/model.md §6 (assumed)";
        damping_ratio: f64 = 0.7, closed(0.05, 5.0), "spool damping ratio ζ_v [-]", "docs/model.md §6 (assumed)";
        regularization_bar: f64 = 1.0, closed(0.01, 20.0), "width of the regularized square root near Δp = 0 [bar]", "docs/model.md §6 (Modelica regRoot); < 1 % error above 5× this";
    }
}

section! {
    /// Hydraulic motor with its two chambers and hoses (docs/model.md §6).
    pub struct Motor in "motor" {
        count: u32 = 1, Rule::Int { min: 1, max: 16 }, "identical motors on the gearbox input, sharing torque and flow", "paper Table 2: one";
        displacement_cm3: f64 = 250.0, closed(1.0, 1e4), "displacement D_m of one motor [cm³/rev]", "paper Table 2";
        hydromechanical_efficiency: f64 = 0.92, closed(0.3, 1.0), "hydromechanical efficiency η_hm [-]", "paper Table 2";
        volumetric_efficiency: f64 = 0.95, closed(0.3, 1.0), "volumetric efficiency η_vm at the sizing pressure drop and max speed [-]", "docs/model.md §6 (assumed)";
        max_speed_rpm: f64 = 2500.0, closed(10.0, 2e4), "largest permitted speed [rpm]; also where η_vm is rated", "catalogue (bent-axis 250 cm³)";
        external_leakage_share: f64 = 0.0, closed(0.0, 1.0), "share of the leakage that goes to the case drain (external) [-]", "assumed: all internal";
        viscous_friction_nm_s_rad: f64 = 0.0, closed(0.0, 1e5), "viscous loss b_m beyond η_hm [N m s/rad]", "assumed: in η_hm";
        inertia_kg_m2: f64 = 0.061, closed(0.0, 100.0), "rotor inertia J_motor [kg m²]", "docs/model.md §11 catalogue hint (0.061 at 250 cm³)";
        chamber_volume_l: f64 = 1.5, closed(0.01, 1e3), "oil volume of each side V_0 (motor half + hose) [l]", "docs/model.md §6 (assumed)";
        bulk_modulus_bar: f64 = 10_000.0, closed(1000.0, 25000.0), "effective bulk modulus β [bar]", "docs/model.md §6 (assumed 1.0e9 Pa)";
        relief_pressure_bar: f64 = 280.0, closed(10.0, 700.0), "cross-port relief cracking pressure difference [bar]", "docs/model.md §6 (assumed)";
        relief_gain_l_min_bar: f64 = 40.0, closed(0.1, 1e4), "relief flow per bar above cracking [l/min/bar]", "assumed: 400 l/min at 10 bar override";
        vapour_pressure_bar: f64 = 0.1, closed(0.001, 1.0), "absolute pressure where the oil cavitates [bar]", "assumed (air release and vapour)";
        cavitation_zone_bar: f64 = 0.5, closed(0.01, 20.0), "pressure band above the vapour pressure where the bulk modulus fades [bar]", "assumed; keeps pressures above vapour";
        loss_direction_speed_rpm: f64 = 1.0, closed(0.01, 100.0), "speed over which the hydromechanical losses of motor and gearbox switch smoothly between motoring (τ = η D Δp) and pumping (τ = D Δp / η) [rpm]", "docs/model.md §6.3 (assumed: the Coulomb-like losses' smoothing, as the sheaves' v_ε)";
    }
}

section! {
    /// Gearbox between motor and drum (paper Table 2).
    pub struct Gearbox in "gearbox" {
        ratio: f64 = 23.2, closed(1.0, 500.0), "reduction ratio i_g (motor speed / drum speed) [-]", "paper Table 2";
        efficiency: f64 = 0.95, closed(0.3, 1.0), "gearbox efficiency η_g [-]", "docs/model.md §6 (assumed)";
        input_inertia_kg_m2: f64 = 0.0, closed(0.0, 100.0), "gearbox inertia at its input shaft J_gear_in [kg m²]", "assumed: small";
    }
}

section! {
    /// Load case 2 lowering profile (docs/model.md §7) and the duty the sizing assumes.
    pub struct Lowering in "lowering" {
        start_s: f64 = 5.0, closed(0.0, 1000.0), "time load case 2 starts lowering [s]", "assumed: after the compensation has settled";
        max_speed_m_s: f64 = 1.0, closed(0.01, 5.0), "largest payload lowering speed in load case 2 [m/s]", "assumed: 5 m well inside 10 s";
        max_accel_m_s2: f64 = 0.6, closed(0.01, 5.0), "largest payload lowering acceleration (raised-cosine ramps bound the jerk too) [m/s²]", "assumed";
        landing_speed_m_s: f64 = 0.05, closed(0.001, 1.0), "creep speed through seabed contact [m/s]", "assumed: half the soft-landing limit";
        approach_gap_m: f64 = 0.05, closed(0.0, 10.0), "height above the seabed where the creep starts [m]", "assumed";
        set_down_m: f64 = 0.1, closed(0.0, 1.0), "final reference below the seabed level: the seabed takes part of the weight, the wire keeps tension [m]", "assumed: the seabed takes 15–55 % of the weight (3–13 sheaves, k_sb = 1e6 N/m)";
        set_down_speed_m_s: f64 = 0.1, closed(0.001, 1.0), "pay-out speed from the seabed level down to the set-down depth: faster than the contact speed so the payload cannot rebound (docs/model.md, LC2)", "assumed: twice the creep speed";
    }
}

section! {
    /// Hydraulic sizing rules (paper §4.1).
    pub struct Sizing in "sizing" {
        motor_pressure_drop_bar: f64 = 150.0, closed(10.0, 500.0), "working pressure drop across the motor Δp_m [bar]", "paper §4.1.5";
        valve_pressure_drop_bar: f64 = 70.0, closed(1.0, 350.0), "pressure drop across the servo valves at full flow [bar]", "paper §4.1.5";
        pressure_margin_bar: f64 = 40.0, closed(0.0, 1000.0), "reserve on top of motor and valve drops [bar]", "paper §4.1.5: 260 − 150 − 70";
        life_h: f64 = 500.0, closed(1.0, 1e6), "gearbox life duration h_r [h]", "paper Table 2";
        displacement_tolerance: f64 = 0.02, closed(0.0, 0.2), "a catalogue motor may fall this share below D_min (its pressure then rises within the margin) [-]", "paper picks 250 cm³ for D_min = 253 cm³";
        max_valves: u32 = 4, Rule::Int { min: 1, max: 20 }, "most servo valves in parallel the sizing may choose", "assumed";
        max_motors: u32 = 4, Rule::Int { min: 1, max: 16 }, "most motors on one gearbox the sizing may choose", "assumed (draw-works use 1–4)";
        include_lowering: bool = true, Rule::Bool, "size for heave + LC2 lowering speed (false: heave only, as the paper)", "docs/model.md §6: the real duty";
        hpu_accumulator: bool = false, Rule::Bool, "size the HPUs for the heave's mean flow and accumulators for its peaks (false: HPUs for the peak flow, as the paper)", "docs/model.md §8.2";
        include_acceleration: bool = true, Rule::Bool, "add payload and drum acceleration torque (false: static torque, as the paper's eq 38)", "docs/model.md §6";
        design_hs_m: f64 = 0.0, closed(0.0, 20.0), "size for this sea state's expected largest heave speed and acceleration, Hs [m]; 0 = for the [heave] sinusoid", "docs/seas.md §8";
        design_tp_s: f64 = 10.0, closed(2.0, 30.0), "design sea state's peak period Tp [s]", "docs/seas.md §8";
        design_duration_s: f64 = 10_800.0, closed(60.0, 1e6), "duration over which the design sea state's maxima are expected [s]", "docs/seas.md §8: 3 h storm";
    }
}

section! {
    /// Cascade P-PI controller (paper §5, docs/model.md §7).
    pub struct Controller in "controller" {
        mode: ControlMode = ControlMode::Sampled, ControlMode::RULE, "sampled (zero-order hold, as a PLC) or continuous (the same law without sampling, for sweeps)", "docs/model.md §7";
        sample_period_s: f64 = 1e-3, closed(1e-4, 0.1), "controller period [s]", "docs/model.md §7: 1 ms";
        gains: GainSource = GainSource::Derived, GainSource::RULE, "derived (from the plant, docs/model.md §7) or manual (the keys below)", "docs/model.md (controller)";
        position_gain_1_s: f64 = 10.0, closed(0.0, 1e4), "outer P gain K_θ on motor angle, manual gains only [1/s]", "`ahc tune` prints values";
        speed_loop_gain: f64 = 1.0, closed(1e-3, 100.0), "inner PI loop gain K_ω on motor speed, manual gains only [-]", "`ahc tune`";
        speed_integral_time_s: f64 = 0.05, closed(1e-4, 1e4), "inner PI integral time T_i, manual gains only [s]", "`ahc tune`";
        flow_feedforward: bool = true, Rule::Bool, "valve command feed-forward from the reference speed and the measured load pressure (false: the paper's plain cascade)", "docs/model.md §7";
        anti_windup_time_s: f64 = 0.05, closed(1e-4, 1e3), "back-calculation time constant of the PI anti-windup [s]", "assumed";
        payload_feedback_time_s: f64 = 30.0, closed(1.0, 1e4), "time constant of the payload feedback's drift correction, at least 4 times its acoustic delay (controller.feedback = payload) [s]", "docs/model.md §13.4: slow against the waves, so it leaves their motion to the hook's loop";
        feedback: Feedback = Feedback::Hook, Feedback::RULE, "hook: hold the hook (the block) still from the MRU and the drum encoder, as real AHC does; payload: also correct the payload's slow drift from an acoustic position reading (sampled controller; docs/model.md §13.4)", "docs/model.md §13.4";
    }
}

section! {
    /// Sensor imperfections (docs/model.md §7), all off by default.
    pub struct Sensors in "sensors" {
        delay_s: f64 = 0.0, closed(0.0, 2.0), "delay of every measurement [s]", "docs/model.md §7: off";
        mru_noise_m: f64 = 0.0, closed(0.0, 10.0), "white noise (standard deviation) on the MRU heave position [m]", "off";
        mru_velocity_noise_m_s: f64 = 0.0, closed(0.0, 10.0), "white noise on the MRU heave velocity [m/s]", "off";
        mru_bias_m: f64 = 0.0, closed(-10.0, 10.0), "constant MRU position bias [m]", "off";
        encoder_noise_rad: f64 = 0.0, closed(0.0, 100.0), "white noise on the motor angle [rad]", "off";
        pressure_noise_bar: f64 = 0.0, closed(0.0, 100.0), "white noise on the chamber pressures [bar]", "off";
        seed: u64 = 1, Rule::Int { min: 0, max: i64::MAX }, "seed of the noise generator (runs are reproducible)", "any";
        mru_highpass_hz: f64 = 0.0, closed(0.0, 0.5), "corner of the MRU's second-order high-pass heave filter (sampled controller) [Hz]; 0 = off", "docs/seas.md §6: real MRUs filter drift, typically 0.01–0.03 Hz";
        mru_delay_s: f64 = 0.0, closed(0.0, 1.0), "the MRU's own latency on the heave readings, on top of sensors.delay_s [s]", "docs/seas.md §6: off (MRUs quote 5–50 ms)";
        mru_prediction: bool = false, Rule::Bool, "extrapolate the MRU heave over sensors.mru_delay_s (position, velocity and the acceleration over the latency) to recover its loss", "docs/seas.md §6: off";
        acoustic_update_s: f64 = 1.0, closed(0.0, 60.0), "update period of the acoustic payload position (controller.feedback = payload); 0 = no such sensor [s]", "assumed: a USBL system's 1 Hz";
        acoustic_noise_m: f64 = 0.05, closed(0.0, 10.0), "white noise on the acoustic payload position [m]", "assumed: USBL accuracy of a few cm at short range";
        sound_speed_m_s: f64 = 1500.0, closed(1000.0, 2000.0), "speed of sound in sea water: an acoustic reading from depth d is 2 d / c old [s]", "sea water near 1,500 m/s";
    }
}

section! {
    /// Load cases and their requirements (paper §2, §6.3; docs/model.md §9).
    pub struct LoadCases in "load_cases" {
        heave_duration_s: f64 = 100.0, closed(1.0, 2e4), "load case 1 length: ≥ 6 heave periods [s]", "docs/model.md §9";
        landing_duration_s: f64 = 60.0, closed(1.0, 2e4), "load case 2 length [s]", "assumed: lowering plus settling on the seabed";
        min_compensation_efficiency: f64 = 0.95, closed(0.0, 1.0), "LC1 requirement η ≥ [-]", "paper §2: 95 %";
        max_lowering_time_s: f64 = 10.0, positive(1e4), "LC2 requirement: from lowering start to first contact < [s]", "paper §2";
        max_landing_speed_m_s: f64 = 0.1, positive(10.0), "LC2 requirement: contact speed ≤ [m/s]", "docs/model.md §9 (assumed soft landing)";
        sea_duration_s: f64 = 1200.0, closed(10.0, 2e4), "load case 3 (irregular sea): evaluated record after settling [s]", "docs/seas.md §7: 20 min";
        sea_settling_s: f64 = 60.0, closed(0.0, 2e3), "load case 3: run-in before the evaluated record [s]", "docs/seas.md §7";
        min_rms_efficiency: f64 = 0.95, closed(0.0, 1.0), "LC3 requirement η_rms ≥ [-]", "docs/seas.md §7: 95 %";
        reference_period_s: f64 = 10800.0, closed(60.0, 2e4), "reference period T over which a lift plan takes each seed's maxima in a stationary phase (station, load case 3), after the run-in [s]", "docs/plan.md §2: 3 h, the usual duration of a design sea state";
    }
}

section! {
    /// The lift-planning criteria judged on a run's extremes (docs/plan.md §1).
    pub struct Criteria in "criteria" {
        weight_tolerance: f64 = 0.05, closed(0.0, 0.5), "uncertainty of the static weight: F_static,min = (1 − tol) F_static for slack, F_static,max = (1 + tol) F_static for capacity [-]", "docs/plan.md §1: ±5 % (assumed weight and buoyancy estimate)";
        max_hydrodynamic_share: f64 = 0.9, closed(0.1, 1.0), "slack criterion: the largest fall of tension below static at most this share of the minimum static weight [-]", "DNV-RP-N103 §5.1: 90 % (docs/plan.md §1)";
        design_daf: f64 = 1.3, closed(1.0, 10.0), "dynamic amplification factor the rigging is designed for: max tension / static at most this [-]", "illustrative: set the rigging's design DAF (docs/plan.md §1)";
    }
}

section! {
    /// Extremes over seeds and allowable sea states (`ahc plan`, docs/plan.md).
    pub struct Plan in "plan" {
        seeds: u32 = 20, Rule::Int { min: 5, max: 10000 }, "seeds per sea state: each a record with random amplitudes, its maxima fitted by a Gumbel distribution (at least 5)", "docs/plan.md §2";
        quantile: f64 = 0.9, Rule::Real { min: 0.5, max: 0.999, open_min: false }, "quantile of the maximum stated beside the most probable one [-]", "docs/plan.md §2";
        confidence: f64 = 0.9, Rule::Real { min: 0.5, max: 0.999, open_min: false }, "confidence level of the bootstrap intervals [-]", "docs/plan.md §2";
        resamples: u32 = 1000, Rule::Int { min: 100, max: 100000 }, "bootstrap resamples of the maxima", "docs/plan.md §2";
        early_stop: bool = false, Rule::Bool, "run a sea state's seeds in batches of 5 and stop once every criterion's bootstrap interval of its most probable maximum (at the confidence level shared among the batches) lies on one side of its limit; plan.seeds is then the most", "docs/plan.md §2";
        hs_max_m: f64 = 6.0, closed(0.2, 20.0), "largest Hs the bisection for the allowable sea state tries [m]", "docs/plan.md §3";
        resolution_m: f64 = 0.1, closed(0.01, 1.0), "Hs step of the allowable sea state's bisection [m]", "docs/plan.md §3: 0.1 m";
        screen: bool = true, Rule::Bool, "start each stationary phase's search from the frequency-domain screen's estimate (measured once per phase); the time domain decides every verdict", "docs/plan.md §3, docs/seas.md §11";
        alpha_file: String = String::new(), Rule::Text, "α table for the forecast limit OPWF = α·OPLIM: CSV planned_duration_h,hs_m,alpha, relative to the config file; empty = no OPWF", "docs/plan.md §3 (DNV-ST-N001 tabulates α; none shipped)";
        planned_duration_h: f64 = 3.0, closed(0.1, 1000.0), "planned operation period T_POP the α table is read at [h]", "docs/plan.md §3";
    }
}

section! {
    /// The real-time plant server `ahc serve` (docs/interfaces.md, HIL).
    pub struct Hil in "hil" {
        watchdog_ms: u64 = 100, Rule::Int { min: 1, max: 60_000 }, "ahc serve: no valve command (holding register) within this time sets the valve to 0 and latches the watchdog fault until the reset coil [ms]", "assumed: 10 periods of a 100 Hz PLC";
        idle_timeout_s: f64 = 5.0, closed(0.1, 3600.0), "ahc serve: a connection that completes no request within this wall-clock time (idle, or stalled in a partial frame) is closed, so that stalled clients cannot hold the 32 connection slots [s]", "assumed: 500 periods of a 100 Hz PLC, and a stalled client's slot free within seconds";
    }
}

/// ` (line L, column C)` of a byte span in `text`, for parse errors; empty without a span.
pub fn position(text: &str, span: Option<std::ops::Range<usize>>) -> String {
    let Some(at) = span.map(|s| s.start.min(text.len())) else {
        return String::new();
    };
    let before = &text.as_bytes()[..at];
    let line = before.iter().filter(|b| **b == b'\n').count() + 1;
    let column = at
        - before
            .iter()
            .rposition(|b| *b == b'\n')
            .map_or(0, |i| i + 1)
        + 1;
    format!(" (line {line}, column {column})")
}

impl Params {
    /// Cross-field checks that a per-key range cannot express.
    pub fn validate(&self) -> Result<()> {
        if self.sheave.bore_diameter_m >= self.sheave.outer_diameter_m {
            return Err(Error::invalid(
                "sheave.bore_diameter_m",
                self.sheave.bore_diameter_m,
                format!(
                    "< sheave.outer_diameter_m = {}",
                    self.sheave.outer_diameter_m
                ),
            ));
        }
        if 2.0 * self.drum.wall_thickness_m >= self.drum.diameter_m {
            return Err(Error::invalid(
                "drum.wall_thickness_m",
                self.drum.wall_thickness_m,
                format!("< drum.diameter_m / 2 = {}", self.drum.diameter_m / 2.0),
            ));
        }
        if self.drum.end_disk_diameter_m < self.drum.diameter_m {
            return Err(Error::invalid(
                "drum.end_disk_diameter_m",
                self.drum.end_disk_diameter_m,
                format!(">= drum.diameter_m = {}", self.drum.diameter_m),
            ));
        }
        if self.motor.relief_pressure_bar <= self.hpu.tank_pressure_bar {
            return Err(Error::invalid(
                "motor.relief_pressure_bar",
                self.motor.relief_pressure_bar,
                format!("> hpu.tank_pressure_bar = {}", self.hpu.tank_pressure_bar),
            ));
        }
        if self.hpu.supply_pressure_bar <= self.hpu.tank_pressure_bar {
            return Err(Error::invalid(
                "hpu.supply_pressure_bar",
                self.hpu.supply_pressure_bar,
                format!("> hpu.tank_pressure_bar = {}", self.hpu.tank_pressure_bar),
            ));
        }
        if self.hpu.accumulator_volume_l > 0.0
            && self.hpu.accumulator_precharge_bar >= self.hpu.supply_pressure_bar
        {
            return Err(Error::invalid(
                "hpu.accumulator_precharge_bar",
                self.hpu.accumulator_precharge_bar,
                format!(
                    "< hpu.supply_pressure_bar = {} (a gas charged above the supply holds no oil)",
                    self.hpu.supply_pressure_bar
                ),
            ));
        }
        let lowest_working =
            self.sizing.motor_pressure_drop_bar + self.sizing.valve_pressure_drop_bar;
        if self.sizing.hpu_accumulator && self.hpu.accumulator_precharge_bar >= lowest_working {
            return Err(Error::invalid(
                "hpu.accumulator_precharge_bar",
                self.hpu.accumulator_precharge_bar,
                format!(
                    "< sizing.motor_pressure_drop_bar + sizing.valve_pressure_drop_bar = \
                     {lowest_working} (the lowest pressure the accumulators work down to)"
                ),
            ));
        }
        if self.motor.vapour_pressure_bar >= self.hpu.tank_pressure_bar {
            return Err(Error::invalid(
                "motor.vapour_pressure_bar",
                self.motor.vapour_pressure_bar,
                format!("< hpu.tank_pressure_bar = {}", self.hpu.tank_pressure_bar),
            ));
        }
        if self.load_cases.heave_duration_s < 6.0 / self.heave.frequency_hz {
            return Err(Error::invalid(
                "load_cases.heave_duration_s",
                self.load_cases.heave_duration_s,
                format!(
                    ">= 6 heave periods = {} s (3 to settle, 3 evaluated)",
                    6.0 / self.heave.frequency_hz
                ),
            ));
        }
        let c = &self.compensator;
        if c.kind != CompensatorKind::Active && c.stroke_m < 2.0 * self.heave.amplitude_m {
            return Err(Error::invalid(
                "compensator.stroke_m",
                c.stroke_m,
                format!(
                    ">= the design heave, 2 × heave.amplitude_m = {} m (docs/model.md §15.2)",
                    2.0 * self.heave.amplitude_m
                ),
            ));
        }
        if self.sea.gamma > 0.0 && self.sea.gamma < 1.0 {
            return Err(Error::invalid(
                "sea.gamma",
                self.sea.gamma,
                "0 (DNV-RP-C205's rule) or 1 <= γ <= 10",
            ));
        }
        if self.sea.kind == SeaKind::TimeSeries && self.sea.file.trim().is_empty() {
            return Err(Error::invalid(
                "sea.file",
                "\"\"",
                "a CSV file of rig motion when sea.kind = \"time-series\"",
            ));
        }
        if self.lowering.landing_speed_m_s > self.lowering.max_speed_m_s {
            return Err(Error::invalid(
                "lowering.landing_speed_m_s",
                self.lowering.landing_speed_m_s,
                format!(
                    "<= lowering.max_speed_m_s = {}",
                    self.lowering.max_speed_m_s
                ),
            ));
        }
        if self.controller.feedback == Feedback::Payload {
            if self.sensors.acoustic_update_s <= 0.0 {
                return Err(Error::invalid(
                    "sensors.acoustic_update_s",
                    self.sensors.acoustic_update_s,
                    "> 0 s: controller.feedback = \"payload\" reads the payload's position from an acoustic sensor",
                ));
            }
            if self.controller.mode != ControlMode::Sampled {
                return Err(Error::invalid(
                    "controller.feedback",
                    "\"payload\"",
                    "\"hook\" under controller.mode = \"continuous\": the acoustic reading is sampled, so payload feedback runs with the sampled controller",
                ));
            }
        }
        if self.solver.method.is_fixed()
            && 1.0 / self.solver.fixed_step_s > self.solver.max_steps_per_s
        {
            return Err(Error::invalid(
                "solver.fixed_step_s",
                self.solver.fixed_step_s,
                format!(
                    ">= 1 / solver.max_steps_per_s = {:.3e} s (or raise solver.max_steps_per_s)",
                    1.0 / self.solver.max_steps_per_s
                ),
            ));
        }
        if self.controller.mode == ControlMode::Sampled
            && 1.0 / self.controller.sample_period_s > self.solver.max_steps_per_s
        {
            return Err(Error::invalid(
                "controller.sample_period_s",
                self.controller.sample_period_s,
                format!(
                    ">= 1 / solver.max_steps_per_s = {:.3e} s: every sample ends a step",
                    1.0 / self.solver.max_steps_per_s
                ),
            ));
        }
        // The load cases' sample counts depend on the config alone: check them here, so every
        // command refuses them alike (exit 2), not only `simulate`.
        let longest = self
            .load_cases
            .heave_duration_s
            .max(self.load_cases.landing_duration_s);
        if output_rows(longest, self.solver.output_interval_s) > MAX_SAMPLES {
            return Err(Error::invalid(
                "solver.output_interval_s",
                self.solver.output_interval_s,
                format!(
                    ">= {:.3e} s: the load cases run {longest} s and record at most {:.0} samples",
                    longest / (MAX_SAMPLES - 1.0),
                    MAX_SAMPLES
                ),
            ));
        }
        if self.solver.output_interval_s < self.solver.fixed_step_s && self.solver.method.is_fixed()
        {
            return Err(Error::invalid(
                "solver.output_interval_s",
                self.solver.output_interval_s,
                format!(">= solver.fixed_step_s = {}", self.solver.fixed_step_s),
            ));
        }
        Ok(())
    }

    /// Check a sheave count given outside the config (e.g. on the command line).
    pub fn check_sheaves(key: &str, n: u32) -> Result<()> {
        Self::check_as("rig.sheaves", key, &toml::Value::Integer(n as i64))
    }

    /// Check a value given outside the config (a flag, a row of an input file) against the
    /// rule of config key `schema_key`; errors name `key`.
    pub fn check_as(schema_key: &str, key: &str, value: &toml::Value) -> Result<()> {
        match SCHEMA.iter().find(|k| k.key == schema_key).map(|k| k.rule) {
            Some(rule) => rule.check(key, value),
            None => Ok(()),
        }
    }

    /// The largest value a real key's rule allows, from its one declaration.
    pub fn upper_bound(schema_key: &str) -> Option<f64> {
        match SCHEMA.iter().find(|k| k.key == schema_key)?.rule {
            crate::schema::Rule::Real { max, .. } => Some(max),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the declarations. Every section's keys start with its name in `Params`, in the
    /// order the serialized defaults list them, and every default satisfies its own rule.
    #[test]
    fn schema_is_the_sections_in_file_order() {
        let table = toml::Value::try_from(Params::default()).unwrap();
        let table = table.as_table().unwrap();
        let from_defaults: Vec<String> = table
            .iter()
            .flat_map(|(section, keys)| {
                let keys = keys.as_table().unwrap();
                keys.keys().map(move |k| format!("{section}.{k}"))
            })
            .collect();
        let declared: Vec<&str> = SCHEMA.iter().map(|d| d.key).collect();
        assert_eq!(from_defaults, declared);
        for doc in SCHEMA {
            let (section, key) = doc.key.split_once('.').unwrap();
            doc.rule.check(doc.key, &table[section][key]).unwrap();
        }
    }
}
