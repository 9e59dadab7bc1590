//! Hydraulic sizing chain (paper §4.1, eqs 34–41; docs/model.md §6) from the catalogues: duty cycle →
//! gearbox → motor → servo valves → HPU, choosing the cheapest combination that meets it.

use super::catalog::{Catalog, GearboxEntry, HpuEntry, MotorEntry, ValveEntry};
use super::statics::static_design;
use crate::mechanics::Rig;
use crate::params::Params;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Speeds and accelerations the drive must deliver (paper §4.1.1, docs/model.md §6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DutyCycle {
    /// Largest heave speed `2π f A` (eq 34) and the LC2 lowering speed on top of it.
    pub heave_speed_m_s: f64,
    pub lowering_speed_m_s: f64,
    /// Payload speed relative to the rig the drive must reach: heave + lowering.
    pub duty_speed_m_s: f64,
    pub duty_accel_m_s2: f64,
    /// Drum speed `30 n_f v / (π r)` (eq 35), for the paper's heave-only duty and ours.
    pub drum_speed_heave_rpm: f64,
    pub drum_speed_rpm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GearboxChoice {
    pub name: String,
    pub ratio: f64,
    pub nominal_torque_nm: f64,
    /// `f_h = n_2 h_r` required (eq 39) and rated.
    pub duration_factor_required_rpm_h: f64,
    pub duration_factor_rpm_h: f64,
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
/// JSON names say per motor or total, so a per-motor displacement never reads as the drive's.
pub struct MotorChoice {
    pub name: String,
    /// Motors on the gearbox input (each with the displacement below).
    pub count: u32,
    /// Torque of one motor, `τ_drum / (i_g count)` (eq 38), plus the acceleration of its inertia.
    #[serde(rename = "torque_per_motor_nm")]
    pub torque_nm: f64,
    /// `D_min = 2π τ_m / (Δp_m η_hm)` (eq 40) and the catalogue size chosen.
    #[serde(rename = "displacement_min_per_motor_cm3")]
    pub displacement_min_cm3: f64,
    #[serde(rename = "displacement_per_motor_cm3")]
    pub displacement_cm3: f64,
    /// Pressure drop the chosen size needs for `τ_m`.
    pub working_pressure_bar: f64,
    pub speed_rpm: f64,
    pub speed_heave_rpm: f64,
    pub max_speed_rpm: f64,
    #[serde(rename = "total_cost")]
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ValveChoice {
    pub name: String,
    pub count: u32,
    #[serde(rename = "nominal_flow_per_valve_l_min")]
    pub nominal_flow_l_min: f64,
    /// `Q_M = D n_M / (1000 η_vm)` (eq 41), for our duty and for the paper's heave-only duty.
    #[serde(rename = "total_required_flow_l_min")]
    pub required_flow_l_min: f64,
    #[serde(rename = "total_required_flow_heave_l_min")]
    pub required_flow_heave_l_min: f64,
    /// Flow of all valves at full stroke and the sizing valve drop.
    #[serde(rename = "total_capacity_l_min")]
    pub capacity_l_min: f64,
    #[serde(rename = "total_cost")]
    pub cost: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HpuChoice {
    pub name: String,
    pub count: u32,
    /// `p_s ≥ Δp_motor + Δp_valve + margin` (paper §4.1.5).
    pub required_pressure_bar: f64,
    pub pressure_bar: f64,
    #[serde(rename = "total_required_flow_l_min")]
    pub required_flow_l_min: f64,
    #[serde(rename = "total_flow_l_min")]
    pub flow_l_min: f64,
    /// The pumps' (the accumulators' apart).
    #[serde(rename = "total_cost")]
    pub cost: f64,
    /// The accumulators that carry the peaks of a pump sized for the mean flow
    /// (`sizing.hpu_accumulator`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub accumulator: Option<AccumulatorChoice>,
}

/// Accumulators on the supply line (docs/model.md §8.2): the oil a heave period's peak draws
/// beyond the pumps, held between the HPU's setting and the motor and valve drops.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AccumulatorChoice {
    pub name: String,
    pub count: u32,
    /// Oil the peaks of one half heave period draw beyond the pumps [l].
    pub deficit_l: f64,
    /// Pressures the oil is held between: the HPU's setting less the pumps' droop, down to the
    /// motor and valve drops.
    pub max_pressure_bar: f64,
    pub min_pressure_bar: f64,
    pub precharge_bar: f64,
    /// Gas volume at pre-charge that gives the deficit within the band, and the bank's.
    pub required_volume_l: f64,
    #[serde(rename = "total_volume_l")]
    pub volume_l: f64,
    #[serde(rename = "total_cost")]
    pub cost: f64,
}

/// Oil a pump of flow `f · Q_h` (f ≥ 2/π, the mean) leaves short of a flow demand `Q_h |sin ωt|`
/// over half a period, `(Q_h/ω) (2 cos θ_1 − f (π − 2θ_1))` with `sin θ_1 = f` [m³]
/// (docs/model.md §8.2).
pub fn peak_deficit(peak_flow_m3_s: f64, omega_rad_s: f64, f: f64) -> f64 {
    if !(omega_rad_s > 0.0 && peak_flow_m3_s > 0.0) {
        return 0.0;
    }
    let f = f.clamp(2.0 / PI, 1.0);
    let t1 = f.asin();
    peak_flow_m3_s / omega_rad_s * (2.0 * t1.cos() - f * (PI - 2.0 * t1))
}

/// Gas volume at pre-charge `p_0` that gives up `deficit` of oil between `p_max` and `p_min`,
/// `ΔV / ((p_0/p_min)^{1/n} − (p_0/p_max)^{1/n})` (docs/model.md §8.2); `None` when the
/// pre-charge is not below `p_min`.
pub fn accumulator_volume(deficit: f64, p_max: f64, p_min: f64, p_0: f64, n: f64) -> Option<f64> {
    (p_0 < p_min && p_min < p_max)
        .then(|| deficit / ((p_0 / p_min).powf(1.0 / n) - (p_0 / p_max).powf(1.0 / n)))
}

/// The sized drive of one configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HydraulicSizing {
    pub sheaves: u32,
    pub falls: usize,
    /// Largest drum speed of the duty (eq 35).
    pub drum_speed_rpm: f64,
    /// Static drum torque (paper §3.1) and the design torque with the duty's accelerations.
    pub drum_torque_static_nm: f64,
    pub drum_torque_nm: f64,
    pub duty: DutyCycle,
    pub gearbox: GearboxChoice,
    pub motor: MotorChoice,
    pub valves: ValveChoice,
    pub hpu: HpuChoice,
    /// `p_s · Q` of the installed HPUs [kW].
    pub installed_power_kw: f64,
    pub hydraulic_cost: f64,
}

/// Minimum motor displacement (eq 40): `D_min = 2π τ_m / (Δp η_hm)` [m³/rev].
pub fn min_displacement(motor_torque_nm: f64, pressure_drop_pa: f64, eta_hm: f64) -> f64 {
    2.0 * PI * motor_torque_nm / (pressure_drop_pa * eta_hm)
}

/// Required motor flow (eq 41): `Q = D n / (1000 η_vm)` [l/min] for D in cm³ and n in rpm.
pub fn required_flow_l_min(displacement_cm3: f64, speed_rpm: f64, eta_vm: f64) -> f64 {
    displacement_cm3 * speed_rpm / (1000.0 * eta_vm)
}

/// Smallest catalogue motor not more than `tolerance` below `d_min_cm3` that reaches `speed_rpm`.
pub fn choose_motor(
    motors: &[MotorEntry],
    d_min_cm3: f64,
    speed_rpm: f64,
    tolerance: f64,
) -> Option<&MotorEntry> {
    motors
        .iter()
        .filter(|m| {
            m.displacement_cm3 >= d_min_cm3 * (1.0 - tolerance) && m.max_speed_rpm >= speed_rpm
        })
        .min_by(|a, b| a.displacement_cm3.total_cmp(&b.displacement_cm3))
}

/// Cheapest count × size whose capacity meets `flow`; fewer units win ties.
fn cheapest_bank<T>(
    entries: &[T],
    max_count: u32,
    flow: f64,
    capacity: impl Fn(&T) -> f64,
    cost: impl Fn(&T) -> f64,
) -> Option<(&T, u32)> {
    let mut best: Option<(&T, u32, f64)> = None;
    for e in entries {
        for k in 1..=max_count {
            if f64::from(k) * capacity(e) >= flow {
                let c = f64::from(k) * cost(e);
                if best.is_none_or(|(_, bk, bc)| c < bc - 1e-12 || (c <= bc + 1e-12 && k < bk)) {
                    best = Some((e, k, c));
                }
                break;
            }
        }
    }
    best.map(|(e, k, _)| (e, k))
}

/// Size the drive of `sheaves` sheaves from the catalogue: every feasible gearbox with its
/// motor, valves and HPUs is priced and the cheapest wins.
pub fn size(p: &Params, catalog: &Catalog, sheaves: u32) -> Result<HydraulicSizing> {
    let statics = static_design(p, sheaves)?;
    let rig = Rig::new(p, sheaves)?;
    let n_f = rig.reeving.falls() as f64;
    let r = rig.drum_radius;
    let design = crate::environment::design::design_heave(p)?;
    let v_heave = design.speed_m_s;
    // The design heave's angular frequency, `a/v` of its largest speed and acceleration: the
    // rate at which the accumulators cycle (docs/model.md §8.2).
    let heave_omega = if v_heave > 0.0 {
        design.accel_m_s2 / v_heave
    } else {
        1.0
    };
    let s = &p.sizing;
    let lowering = if s.include_lowering {
        p.lowering.max_speed_m_s
    } else {
        0.0
    };
    let v_duty = v_heave + lowering;
    let a_duty = design.accel_m_s2
        + if s.include_lowering {
            p.lowering.max_accel_m_s2
        } else {
            0.0
        };
    let rpm = |v: f64| 30.0 * n_f * v / (PI * r);
    let duty = DutyCycle {
        heave_speed_m_s: v_heave,
        lowering_speed_m_s: lowering,
        duty_speed_m_s: v_duty,
        duty_accel_m_s2: a_duty,
        drum_speed_heave_rpm: rpm(v_heave),
        drum_speed_rpm: rpm(v_duty),
    };
    // Accelerating the payload (its share per line) and the drum adds to the static torque.
    let drum_alpha = if s.include_acceleration {
        n_f * a_duty / r
    } else {
        0.0
    };
    let drum_torque = statics.drum_torque_nm
        + if s.include_acceleration {
            r * rig.payload_mass * a_duty / n_f + rig.drum_inertia * drum_alpha
        } else {
            0.0
        };
    let dp_motor = s.motor_pressure_drop_bar * 1e5;
    let required_pressure =
        s.motor_pressure_drop_bar + s.valve_pressure_drop_bar + s.pressure_margin_bar;
    let mut best: Option<HydraulicSizing> = None;
    // How far the search got, for the error when nothing fits: 0 no gearbox carries the torque,
    // 1 none lasts the life, 2 none takes the motor speed, 3 no motor, valves and HPUs fit.
    let mut reached = 0;
    let f_h_required = duty.drum_speed_rpm * s.life_h;
    for g in &catalog.gearbox {
        if g.nominal_torque_nm < drum_torque {
            continue;
        }
        reached = reached.max(1);
        if g.duration_factor_rpm_h < f_h_required {
            continue;
        }
        reached = reached.max(2);
        let motor_speed = g.ratio * duty.drum_speed_rpm;
        if motor_speed > g.max_input_speed_rpm {
            continue;
        }
        reached = reached.max(3);
        for motors in 1..=s.max_motors {
            let Some(candidate) = price(
                p,
                catalog,
                g,
                &duty,
                drum_torque,
                drum_alpha,
                motor_speed,
                dp_motor,
                required_pressure,
                f_h_required,
                motors,
                heave_omega,
            ) else {
                continue;
            };
            if best
                .as_ref()
                .is_none_or(|b| candidate.hydraulic_cost < b.hydraulic_cost - 1e-12)
            {
                best = Some(candidate);
            }
        }
    }
    let mut sized = best.ok_or_else(|| {
        let largest = |f: fn(&GearboxEntry) -> f64| catalog.gearbox.iter().map(f).fold(0.0, f64::max);
        let what = match reached {
            0 => format!(
                "no catalogue gearbox carries the {drum_torque:.0} N m drum torque (the largest: {:.0} N m)",
                largest(|g| g.nominal_torque_nm)
            ),
            1 => format!(
                "no gearbox that carries {drum_torque:.0} N m lasts sizing.life_h = {} h at {:.0} rpm",
                s.life_h, duty.drum_speed_rpm
            ),
            2 => format!(
                "no gearbox that carries {drum_torque:.0} N m takes the motor speed of {:.0} drum rpm",
                duty.drum_speed_rpm
            ),
            _ => format!(
                "no motors, valves and HPUs{} (sizing.max_motors = {}, sizing.max_valves = {}) \
                 drive {drum_torque:.0} N m at {:.2} m/s of wire",
                if s.hpu_accumulator {
                    " with accumulators (16 at most, rated for the HPU's pressure)"
                } else {
                    ""
                },
                s.max_motors,
                s.max_valves,
                v_duty * n_f
            ),
        };
        Error::invalid(
            "catalogue",
            format!("{sheaves} sheaves: {what}"),
            "a drive the catalogue can build: a lighter payload (payload.mass_kg), another sheave \
             count (rig.sheaves or --sheaves: more share the load, fewer slow the drum), a slower \
             duty (heave.*, sea.*, sizing.design_hs_m, lowering.max_speed_m_s, \
             sizing.include_lowering), larger parts (--catalog), or the drive as configured \
             (rig.drive = \"config\")",
        )
    })?;
    sized.sheaves = sheaves;
    sized.falls = rig.reeving.falls();
    sized.drum_torque_static_nm = statics.drum_torque_nm;
    sized.drum_torque_nm = drum_torque;
    Ok(sized)
}

/// The cheapest HPUs with accumulators for a flow of `q` [l/min] whose heave part `q_heave`
/// peaks once every half period of the heave's `omega` [rad/s]: pumps for the mean
/// `q − q_h + (2/π) q_h`, accumulators for the rest between the HPU's setting and `p_min_bar`
/// (docs/model.md §8.2).
fn accumulated_hpus<'a>(
    p: &Params,
    catalog: &Catalog,
    hpus: &'a [HpuEntry],
    q: f64,
    q_heave: f64,
    (p_min_bar, omega): (f64, f64),
) -> Option<(&'a HpuEntry, u32, Option<AccumulatorChoice>)> {
    let mean = q - q_heave + 2.0 / PI * q_heave;
    let priced = |h: &'a HpuEntry, nh: u32| -> Option<Option<AccumulatorChoice>> {
        let flow = f64::from(nh) * h.flow_l_min;
        if flow >= q || q_heave <= 0.0 {
            return Some(None);
        }
        let f = (flow - (q - q_heave)) / q_heave;
        let deficit = peak_deficit(q_heave / 60_000.0, omega, f);
        let hp = &p.hpu;
        // The pumps give their full flow only below the setting less the droop (§6.1).
        let top = (h.pressure_bar - hp.compensator_droop_bar) * 1e5;
        let volume = accumulator_volume(
            deficit,
            top,
            p_min_bar * 1e5,
            hp.accumulator_precharge_bar * 1e5,
            hp.accumulator_gas_exponent,
        )? * 1e3;
        let rated: Vec<_> = (catalog.accumulator.iter())
            .filter(|a| a.rated_pressure_bar >= h.pressure_bar)
            .cloned()
            .collect();
        let (a, na) = cheapest_bank(&rated, 16, volume, |a| a.volume_l, |a| a.cost)?;
        Some(Some(AccumulatorChoice {
            name: a.name.clone(),
            count: na,
            deficit_l: deficit * 1e3,
            max_pressure_bar: top / 1e5,
            min_pressure_bar: p_min_bar,
            precharge_bar: hp.accumulator_precharge_bar,
            required_volume_l: volume,
            volume_l: f64::from(na) * a.volume_l,
            cost: f64::from(na) * a.cost,
        }))
    };
    // Every pump count from the mean's to the peak's: one more pump may need fewer
    // accumulators.
    let mut best: Option<(&HpuEntry, u32, Option<AccumulatorChoice>, f64)> = None;
    for h in hpus {
        let counts = |flow: f64| (1..=8).find(|&n| f64::from(n) * h.flow_l_min >= flow);
        let Some(first) = counts(mean) else {
            continue;
        };
        for nh in first..=counts(q).unwrap_or(8) {
            let Some(accumulator) = priced(h, nh) else {
                continue;
            };
            let cost = f64::from(nh) * h.cost + accumulator.as_ref().map_or(0.0, |a| a.cost);
            if best.as_ref().is_none_or(|b| cost < b.3 - 1e-12) {
                best = Some((h, nh, accumulator, cost));
            }
        }
    }
    best.map(|(h, nh, a, _)| (h, nh, a))
}

/// Motor, valves and HPUs behind gearbox `g`, priced; `None` if the catalogue has none that fit.
#[allow(clippy::too_many_arguments)]
fn price(
    p: &Params,
    catalog: &Catalog,
    g: &GearboxEntry,
    duty: &DutyCycle,
    drum_torque: f64,
    drum_alpha: f64,
    motor_speed: f64,
    dp_motor: f64,
    required_pressure: f64,
    f_h_required: f64,
    motors: u32,
    heave_omega: f64,
) -> Option<HydraulicSizing> {
    let s = &p.sizing;
    let k = f64::from(motors);
    let motor_alpha = g.ratio * drum_alpha;
    // Motor inertia is part of the torque: size against the catalogue entry it would be.
    let base_torque = drum_torque / (g.ratio * k);
    let mut chosen: Option<(&MotorEntry, f64, f64)> = None;
    for _ in 0..3 {
        let inertia = chosen.map_or(0.0, |(m, _, _)| m.inertia_kg_m2) + g.input_inertia_kg_m2 / k;
        let torque = base_torque + inertia * motor_alpha;
        let eta = chosen.map_or(p.motor.hydromechanical_efficiency, |(m, _, _)| {
            m.hydromechanical_efficiency
        });
        let d_min = min_displacement(torque, dp_motor, eta) * 1e6;
        chosen = Some((
            choose_motor(&catalog.motor, d_min, motor_speed, s.displacement_tolerance)?,
            torque,
            d_min,
        ));
    }
    let (m, motor_torque, d_min) = chosen?;
    let q = k * required_flow_l_min(m.displacement_cm3, motor_speed, m.volumetric_efficiency);
    let q_heave = k * required_flow_l_min(
        m.displacement_cm3,
        g.ratio * duty.drum_speed_heave_rpm,
        m.volumetric_efficiency,
    );
    let valve_capacity = |v: &ValveEntry| {
        v.nominal_flow_l_min * (s.valve_pressure_drop_bar / v.nominal_pressure_drop_bar).sqrt()
    };
    let (v, nv) = cheapest_bank(&catalog.valve, s.max_valves, q, valve_capacity, |v| v.cost)?;
    let hpus: Vec<HpuEntry> = catalog
        .hpu
        .iter()
        .filter(|h| h.pressure_bar >= required_pressure)
        .cloned()
        .collect();
    let (h, nh, accumulator) = if s.hpu_accumulator {
        let band = (required_pressure - s.pressure_margin_bar, heave_omega);
        accumulated_hpus(p, catalog, &hpus, q, q_heave, band)?
    } else {
        let (h, nh) = cheapest_bank(&hpus, 8, q, |h| h.flow_l_min, |h| h.cost)?;
        (h, nh, None)
    };
    let valve_cost = f64::from(nv) * v.cost;
    let hpu_cost = f64::from(nh) * h.cost;
    let accumulator_cost = accumulator.as_ref().map_or(0.0, |a| a.cost);
    Some(HydraulicSizing {
        sheaves: 0,
        falls: 0,
        drum_speed_rpm: duty.drum_speed_rpm,
        drum_torque_static_nm: 0.0,
        drum_torque_nm: drum_torque,
        duty: duty.clone(),
        gearbox: GearboxChoice {
            name: g.name.clone(),
            ratio: g.ratio,
            nominal_torque_nm: g.nominal_torque_nm,
            duration_factor_required_rpm_h: f_h_required,
            duration_factor_rpm_h: g.duration_factor_rpm_h,
            cost: g.cost,
        },
        motor: MotorChoice {
            name: m.name.clone(),
            count: motors,
            torque_nm: motor_torque,
            displacement_min_cm3: d_min,
            displacement_cm3: m.displacement_cm3,
            working_pressure_bar: 2.0 * PI * motor_torque
                / (m.displacement_cm3 * 1e-6 * m.hydromechanical_efficiency)
                / 1e5,
            speed_rpm: motor_speed,
            speed_heave_rpm: g.ratio * duty.drum_speed_heave_rpm,
            max_speed_rpm: m.max_speed_rpm,
            cost: k * m.cost,
        },
        valves: ValveChoice {
            name: v.name.clone(),
            count: nv,
            nominal_flow_l_min: v.nominal_flow_l_min,
            required_flow_l_min: q,
            required_flow_heave_l_min: q_heave,
            capacity_l_min: f64::from(nv) * valve_capacity(v),
            cost: valve_cost,
        },
        hpu: HpuChoice {
            name: h.name.clone(),
            count: nh,
            required_pressure_bar: required_pressure,
            pressure_bar: h.pressure_bar,
            required_flow_l_min: q,
            flow_l_min: f64::from(nh) * h.flow_l_min,
            cost: hpu_cost,
            accumulator,
        },
        installed_power_kw: h.pressure_bar * 1e5 * f64::from(nh) * h.flow_l_min / 60_000.0 / 1e3,
        hydraulic_cost: g.cost + k * m.cost + valve_cost + hpu_cost + accumulator_cost,
    })
}

/// The parameters a drive is sized for: `p`; for the passive family `p` without heave, whose
/// drum only holds and lowers while the compensator takes the heave (docs/model.md §15.3); for
/// a semi-active drum with a share of the heave, that share of it (docs/model.md §15.5).
pub fn duty_params(p: &Params) -> std::borrow::Cow<'_, Params> {
    use crate::params::CompensatorKind;
    let share = match p.compensator.kind {
        CompensatorKind::Passive => 0.0,
        CompensatorKind::SemiActive => p.compensator.drum_share,
        CompensatorKind::Active => 1.0,
    };
    if share >= 1.0 {
        return std::borrow::Cow::Borrowed(p);
    }
    let mut q = p.clone();
    q.heave.amplitude_m *= share;
    q.sizing.design_hs_m *= share;
    std::borrow::Cow::Owned(q)
}

/// `p` with the drive a simulation of `sheaves` sheaves uses (`rig.drive`): the catalogue sizing
/// put in, or `p` as it is.
pub fn drive_params(p: &Params, catalog: &Catalog, sheaves: u32) -> Result<Params> {
    let mut q = match p.rig.drive {
        crate::params::DriveSource::Sized => {
            size(&duty_params(p), catalog, sheaves)?.apply(p, catalog)
        }
        crate::params::DriveSource::Config => p.clone(),
    };
    // A passive or semi-active family without a bore gets the catalogue's (docs/model.md §15.2).
    if q.compensator.bore_m == 0.0
        && let Some(c) = super::compensator::size_compensator(&q, catalog, sheaves)?
    {
        q = c.apply(&q);
    }
    q.rig.sheaves = sheaves;
    Ok(q)
}

/// The sizing of one sheave count as a document (`size --json`, Python's `ahc.size`): the
/// chain, or the count and why the catalogue has no drive for it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SizingOutcome<'a> {
    Sized(&'a HydraulicSizing),
    NotSized { sheaves: u32, error: String },
}

impl<'a> SizingOutcome<'a> {
    pub fn of(sheaves: u32, sizing: &'a Result<HydraulicSizing>) -> Self {
        match sizing {
            Ok(s) => SizingOutcome::Sized(s),
            Err(e) => SizingOutcome::NotSized {
                sheaves,
                error: e.to_string(),
            },
        }
    }
}

/// The catalogue entries a sized drive uses, by list (for manifests).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CatalogueEntries {
    pub gearbox: String,
    pub motor: NamedCount,
    pub valve: NamedCount,
    pub hpu: NamedCount,
}

/// An entry's name and how many of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedCount {
    pub name: String,
    pub count: u32,
}

impl HydraulicSizing {
    /// The catalogue entries this drive uses.
    pub fn entries(&self) -> CatalogueEntries {
        let named = |name: &str, count| NamedCount {
            name: name.to_string(),
            count,
        };
        CatalogueEntries {
            gearbox: self.gearbox.name.clone(),
            motor: named(&self.motor.name, self.motor.count),
            valve: named(&self.valves.name, self.valves.count),
            hpu: named(&self.hpu.name, self.hpu.count),
        }
    }

    /// `p` with this drive's components put in (for simulating the sized design).
    pub fn apply(&self, p: &Params, catalog: &Catalog) -> Params {
        let mut q = p.clone();
        q.rig.sheaves = self.sheaves;
        if let Some(g) = catalog.gearbox.iter().find(|g| g.name == self.gearbox.name) {
            q.gearbox.ratio = g.ratio;
            q.gearbox.efficiency = g.efficiency;
            q.gearbox.input_inertia_kg_m2 = g.input_inertia_kg_m2;
        }
        if let Some(m) = catalog.motor.iter().find(|m| m.name == self.motor.name) {
            q.motor.count = self.motor.count;
            q.motor.displacement_cm3 = m.displacement_cm3;
            q.motor.max_speed_rpm = m.max_speed_rpm;
            q.motor.inertia_kg_m2 = m.inertia_kg_m2;
            q.motor.hydromechanical_efficiency = m.hydromechanical_efficiency;
            q.motor.volumetric_efficiency = m.volumetric_efficiency;
        }
        if let Some(v) = catalog.valve.iter().find(|v| v.name == self.valves.name) {
            q.valve.count = self.valves.count;
            q.valve.nominal_flow_l_min = v.nominal_flow_l_min;
            q.valve.nominal_pressure_drop_bar = v.nominal_pressure_drop_bar;
            q.valve.natural_frequency_hz = v.natural_frequency_hz;
            q.valve.damping_ratio = v.damping_ratio;
        }
        if let Some(h) = catalog.hpu.iter().find(|h| h.name == self.hpu.name) {
            q.hpu.count = self.hpu.count;
            q.hpu.supply_pressure_bar = h.pressure_bar;
            q.hpu.max_flow_l_min = h.flow_l_min;
            // The sized drive's accumulators are the bill's: none without them.
            q.hpu.accumulator_volume_l = self.hpu.accumulator.as_ref().map_or(0.0, |a| a.volume_l);
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the rectified sine's integral (docs/model.md §8.2). The half-period deficit of a
    /// pump of `f Q_h` under `Q_h |sin ωt|` equals a 100,000-step midpoint sum to 1e-6; at the
    /// mean `f = 2/π` it is `0.421 Q_h/ω`, at the peak nothing.
    #[test]
    fn the_peak_deficit_is_the_flow_above_the_pump() {
        let (q, w) = (6e-3, 0.628);
        for f in [2.0 / PI, 0.8, 0.95] {
            let n = 100_000;
            let dt = PI / w / n as f64;
            let sum: f64 = (0..n)
                .map(|i| (q * (w * (i as f64 + 0.5) * dt).sin() - f * q).max(0.0) * dt)
                .sum();
            let d = peak_deficit(q, w, f);
            assert!((d / sum - 1.0).abs() < 1e-6, "f {f}: {d} against {sum}");
        }
        assert!((peak_deficit(q, w, 2.0 / PI) * w / q - 0.4211).abs() < 1e-4);
        assert!(peak_deficit(q, w, 1.0).abs() < 1e-15);
    }

    /// Source: Boyle's law (docs/model.md §8.2). An isothermal accumulator of the sized volume
    /// gives up exactly the deficit between the two pressures: `p V_g = p_0 V_0`.
    #[test]
    fn the_accumulator_volume_gives_the_deficit_in_the_band() {
        let (p_max, p_min, p_0) = (260e5, 220e5, 198e5);
        let v0 = accumulator_volume(1e-3, p_max, p_min, p_0, 1.0).unwrap();
        let oil = |p: f64| v0 - p_0 * v0 / p;
        assert!(((oil(p_max) - oil(p_min)) / 1e-3 - 1.0).abs() < 1e-12);
        assert!(accumulator_volume(1e-3, p_max, p_min, 230e5, 1.4).is_none());
    }

    /// Source: paper §4.1 and Table 2. With the paper's drum torque 12,880 N m, i_g = 23.2,
    /// 150 bar and η_hm = 0.92, eq 40 gives D_min ≈ 253 cm³ (±1 cm³) and the 250 cm³ class is
    /// chosen; 2 falls at 0.628 m/s need ≈ 333 l/min (eq 41), which two 200 l/min valves carry.
    #[test]
    fn papers_three_sheave_sizing() {
        let d_min = min_displacement(12_880.0 / 23.2, 150e5, 0.92) * 1e6;
        assert!((d_min - 253.0).abs() < 1.0, "{d_min}");
        let catalog = Catalog::embedded();
        let drum_rpm = 30.0 * 2.0 * 0.628 / (PI * 0.22);
        let motor_rpm = 23.2 * drum_rpm;
        let m = choose_motor(
            &catalog.motor,
            d_min,
            motor_rpm,
            Params::default().sizing.displacement_tolerance,
        )
        .unwrap();
        assert_eq!(m.displacement_cm3, 250.0);
        let q = required_flow_l_min(250.0, motor_rpm, 0.95);
        assert!((q - 333.0).abs() < 3.0, "{q}");
        assert!(q <= 2.0 * 200.0);
    }

    /// Every paper configuration can be sized from the embedded catalogue, for the paper's
    /// heave-only duty and for the real one (13 sheaves spin the 440 mm drum at 830 rpm: that
    /// takes several motors on the gearbox; with one allowed, the error says no catalogue
    /// combination fits); every choice meets its own constraints.
    #[test]
    fn paper_configurations_are_sized_consistently() {
        let c = Catalog::embedded();
        let mut paper_duty = Params::default();
        paper_duty.sizing.include_lowering = false;
        paper_duty.sizing.include_acceleration = false;
        for (p, counts) in [
            (Params::default(), &crate::paper::SHEAVES[..]),
            (paper_duty, &crate::paper::SHEAVES[..]),
        ] {
            for &n in counts {
                let s = size(&p, &c, n).unwrap();
                assert!(s.gearbox.nominal_torque_nm >= s.drum_torque_nm);
                assert!(
                    s.gearbox.duration_factor_rpm_h >= s.gearbox.duration_factor_required_rpm_h
                );
                assert!(s.motor.displacement_cm3 >= s.motor.displacement_min_cm3 * 0.98);
                assert!(s.motor.speed_rpm <= s.motor.max_speed_rpm);
                assert!(s.valves.capacity_l_min >= s.valves.required_flow_l_min);
                assert!(
                    s.hpu.flow_l_min >= s.hpu.required_flow_l_min && s.hpu.pressure_bar >= 260.0
                );
            }
        }
        let mut one_motor = Params::default();
        one_motor.sizing.max_motors = 1;
        let e = size(&one_motor, &c, 13).unwrap_err().to_string();
        assert!(
            e.contains("catalogue") && e.contains("sizing.max_motors = 1"),
            "{e}"
        );
        // A payload no gearbox can carry: the message names the torque, the largest gearbox
        // and the keys that would change it.
        let mut heavy = Params::default();
        heavy.payload.mass_kg = 200_000.0;
        let e = size(&heavy, &c, 7).unwrap_err().to_string();
        for part in [
            "no catalogue gearbox carries",
            "the largest",
            "payload.mass_kg",
            "rig.sheaves",
        ] {
            assert!(e.contains(part), "{part}: {e}");
        }
    }
}
