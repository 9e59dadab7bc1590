//! How a number meets a reader: the display unit a metric key implies, its human name, clean
//! numbers for tables and chart ticks, and the verdict of a requirement.
//!
//! The library keeps SI with the unit in the key (`max_pressure_difference_pa`); every table,
//! report and chart renders through these helpers, so one key reads the same everywhere
//! (bar, kN, %, mm) and a change of the library's types touches one place.

use ahc::scenario::requirement::Requirement;

/// A display unit: multiply the SI value by `scale` and write `symbol` after it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub scale: f64,
    pub symbol: &'static str,
}

impl Unit {
    const fn new(scale: f64, symbol: &'static str) -> Self {
        Unit { scale, symbol }
    }
    /// `[symbol]` for an axis title, empty for a dimensionless quantity.
    pub fn bracket(&self) -> String {
        if self.symbol.is_empty() {
            String::new()
        } else {
            format!(" [{}]", self.symbol)
        }
    }
}

pub const BAR: Unit = Unit::new(1e-5, "bar");
pub const KN: Unit = Unit::new(1e-3, "kN");
pub const KNM: Unit = Unit::new(1e-3, "kN m");
pub const PERCENT: Unit = Unit::new(100.0, "%");
pub const MM: Unit = Unit::new(1e3, "mm");
pub const M: Unit = Unit::new(1.0, "m");
pub const SECOND: Unit = Unit::new(1.0, "s");
const L_MIN: Unit = Unit::new(60_000.0, "l/min");
const M_S: Unit = Unit::new(1.0, "m/s");
const RPM: Unit = Unit::new(30.0 / std::f64::consts::PI, "rpm");
const KW: Unit = Unit::new(1e-3, "kW");
const KG: Unit = Unit::new(1.0, "kg");
const NONE: Unit = Unit::new(1.0, "");

/// The key without a load-case prefix: `lc2.max_valve_stroke` → `max_valve_stroke`.
fn bare(key: &str) -> &str {
    key.rsplit('.').next().unwrap_or(key)
}

/// The display unit of `key`, chosen from its SI suffix; `magnitude` is the largest |value| that
/// will be shown in it (lengths below 1 m read in mm, longer ones in m).
///
/// Longer suffixes are tested first: `_m3_s` and `_m_s` both end in `_s`, `_nm` in `_m`.
pub fn unit(key: &str, magnitude: f64) -> Unit {
    let k = bare(key);
    if k.contains("efficiency") || k.contains("stroke") || k.ends_with("_ratio") {
        return PERCENT;
    }
    let suffixes: [(&str, Unit); 11] = [
        ("_m3_s", L_MIN),
        ("_rad_s", RPM),
        ("_m_s", M_S),
        ("_nm", KNM),
        ("_pa", BAR),
        ("_n", KN),
        ("_w", KW),
        ("_kg", KG),
        ("_s", SECOND),
        ("_bar", Unit::new(1.0, "bar")),
        ("_m", if magnitude.abs() < 1.0 { MM } else { M }),
    ];
    suffixes
        .into_iter()
        .find(|(s, _)| k.ends_with(s))
        .map_or(NONE, |(_, u)| u)
}

/// A number with about four significant digits, at most three decimals, no trailing zeros and
/// never "-0": `146.3`, `47.03`, `100`, `0.2`.
pub fn number(v: f64) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    let digits = if v == 0.0 {
        0
    } else {
        (3 - v.abs().log10().floor() as i32).clamp(0, 3) as usize
    };
    trimmed(&format!("{v:.digits$}"))
}

/// A small number in scientific notation with at most four significant digits: `1e-7`,
/// `5e-7` (not the `5.000000000000001e-7` a tenth of `5e-6` prints as), `2.5e-6`.
pub fn scientific(v: f64) -> String {
    let s = format!("{v:.3e}");
    match s.split_once('e') {
        Some((mantissa, exponent)) => format!("{}e{exponent}", trimmed(mantissa)),
        None => s,
    }
}

/// A chart tick: the shortest decimal that shows `v` (ticks sit on round values), never "-0".
pub fn tick(v: f64) -> String {
    trimmed(&format!("{v:.6}"))
}

/// `s` without needless trailing zeros and without the sign of a value that rounded to zero.
fn trimmed(s: &str) -> String {
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    };
    unsigned_zero(s.to_string())
}

/// `s` without the sign when it shows zero ("-0", "-0.00"): the sign there is rounding noise.
fn unsigned_zero(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// `v` with exactly `decimals` decimals (costs, which the paper prints with two), never "-0.00".
pub fn fixed(v: f64, decimals: usize) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    unsigned_zero(format!("{v:.decimals$}"))
}

/// A count of parts: an integer prints without decimals (the catalogue stores counts as f64).
pub fn count(v: f64) -> String {
    number(v)
}

/// `si_value` of metric `key` in its display unit, with the unit: `146.3 bar`, `47.03 kN`.
pub fn quantity(key: &str, si_value: f64) -> String {
    in_unit(unit(key, si_value), si_value)
}

/// `si_value` written in `u`.
pub fn in_unit(u: Unit, si_value: f64) -> String {
    let n = number(si_value * u.scale);
    match u.symbol {
        "" => n,
        s => format!("{n} {s}"),
    }
}

/// A human name of metric `key`; the key itself when none is known.
pub fn label(key: &str) -> &str {
    match key {
        "compensation_efficiency" => "compensation efficiency",
        "rms_efficiency" => "RMS compensation efficiency η_rms",
        "lowering_time_s" => "lowering time",
        "landing_speed_m_s" => "landing speed",
        "peak_seabed_force_n" => "peak seabed force",
        "min_wire_force_n" => "smallest wire tension",
        "min_tension_ratio" => "smallest tension / static (never slack)",
        "lift_offs" => "lift-offs after touchdown (soft landing)",
        "start_deviation_m" => "start transient |x − x_ref|",
        "settling_time_s" => "settled within ±10 mm from",
        "max_wire_force_n" => "largest wire force (MBL / safety factor)",
        "min_slip_margin" => "slip margin (no slip)",
        "max_valve_stroke" => "largest valve stroke",
        "max_pressure_difference_pa" => "load pressure |p_A − p_B| (below relief)",
        "cavitation_time_s" => "time in the cavitation zone",
        "max_pressure_pa" => "largest chamber pressure",
        "min_pressure_pa" => "smallest chamber pressure",
        "max_drum_torque_nm" => "largest drum torque",
        "payload_peak_to_peak_m" => "payload peak-to-peak",
        "heave_peak_to_peak_m" => "heave peak-to-peak",
        "speed_tracking_rms_rad_s" => "motor speed tracking error (RMS)",
        "max_relief_flow_m3_s" => "largest relief flow",
        "max_hpu_flow_m3_s" => "largest HPU flow",
        "max_hpu_power_w" => "largest HPU power",
        "max_motor_speed_rad_s" => "largest motor speed",
        other => other,
    }
}

/// A name of requirement `key` short enough for a heat-map cell (`slack`, `relief`), when
/// there is one.
pub fn short_label(key: &str) -> Option<&'static str> {
    Some(match bare(key) {
        "rms_efficiency" => "η_rms",
        "compensation_efficiency" => "η",
        "min_tension_ratio" => "slack",
        "max_wire_force_n" => "wire MBL",
        "min_slip_margin" => "slip",
        "max_valve_stroke" => "saturated",
        "max_pressure_difference_pa" => "relief",
        "cavitation_time_s" => "cavitation",
        "lowering_time_s" => "lowering",
        "landing_speed_m_s" => "landing",
        "peak_seabed_force_n" => "seabed",
        "lift_offs" => "lift-off",
        "max_motor_speed_rad_s" => "over-speed",
        _ => return None,
    })
}

/// [`label`] of a key that may carry a load-case prefix: `lc2.max_valve_stroke` → `LC2 largest
/// valve stroke`.
pub fn case_label(key: &str) -> String {
    match key.split_once('.') {
        Some((case, k)) => format!("{} {}", case.to_uppercase(), label(k)),
        None => label(key).to_string(),
    }
}

/// The value and limit of requirement `key`, both in one unit (picked from the larger); `–`
/// for a value that could not be computed.
pub fn requirement_values(key: &str, r: &Requirement) -> (String, String) {
    let value = r.value.unwrap_or(0.0);
    let u = unit(key, value.abs().max(r.limit.abs()));
    let shown = r.value.map_or("–".to_string(), |v| in_unit(u, v));
    (shown, in_unit(u, r.limit))
}

/// A failed valve-stroke requirement at its end stop: "1.0 (limit 1.0)" reads like a pass, so
/// this says what happened.
fn saturated(key: &str, r: &Requirement) -> bool {
    !r.pass && bare(key).contains("stroke") && r.value.is_some_and(|v| v >= 1.0 - 1e-9)
}

/// The verdict of requirement `key`: `pass`, `FAIL`, or `saturated (100 %)` for a valve that hit
/// its end stop.
pub fn verdict(key: &str, r: &Requirement) -> String {
    if r.pass {
        "pass".into()
    } else if saturated(key, r) {
        format!("saturated ({})", in_unit(PERCENT, r.value.unwrap_or(1.0)))
    } else {
        "FAIL".into()
    }
}

/// One failed requirement in a sentence: `LC2 largest valve stroke saturated (100 %)`,
/// `LC1 compensation efficiency 97.2 % (limit 98.0 %)`.
pub fn failure(key: &str, r: &Requirement) -> String {
    if r.value.is_none() {
        let why = r.reason.as_deref().unwrap_or("no value");
        format!("{}: not computed ({why})", case_label(key))
    } else if saturated(key, r) {
        format!("{} {}", case_label(key), verdict(key, r))
    } else {
        let (v, l) = requirement_values(key, r);
        format!("{} {v} (limit {l})", case_label(key))
    }
}

/// A number with thousands grouping for tables (`43,211`).
pub fn grouped(v: f64) -> String {
    let s = format!("{:.0}", v.abs());
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    if v < -0.5 { format!("-{out}") } else { out }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_follow_the_key_suffix() {
        assert_eq!(
            quantity("max_pressure_difference_pa", 14_632_879.335_9),
            "146.3 bar"
        );
        assert_eq!(quantity("max_wire_force_n", 47_032.0), "47.03 kN");
        assert_eq!(quantity("max_drum_torque_nm", 12_880.0), "12.88 kN m");
        assert_eq!(quantity("max_relief_flow_m3_s", 0.005), "300 l/min");
        assert_eq!(quantity("compensation_efficiency", 0.99123), "99.12 %");
        assert_eq!(quantity("max_valve_stroke", 1.0), "100 %");
        assert_eq!(quantity("lowering_time_s", 12.345), "12.35 s");
        assert_eq!(quantity("landing_speed_m_s", 0.2), "0.2 m/s");
        assert_eq!(quantity("payload_peak_to_peak_m", 0.0213), "21.3 mm");
        assert_eq!(quantity("position_m", 5.0), "5 m");
        assert_eq!(quantity("min_slip_margin", 2.1933), "2.193");
        assert_eq!(quantity("lc2.max_valve_stroke", 0.5), "50 %");
    }

    #[test]
    fn numbers_are_clean() {
        assert_eq!(number(-1e-9), "0");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(47_000.0), "47000");
        assert_eq!(number(f64::NAN), "–");
        assert_eq!(tick(-0.0), "0");
        assert_eq!(tick(-1e-12), "0");
        assert_eq!(tick(47.0), "47");
        assert_eq!(tick(0.30000000000000004), "0.3");
        assert_eq!(tick(-2.5), "-2.5");
        assert_eq!(count(3.0), "3");
        assert_eq!(count(1.0), "1");
        assert_eq!(count(1.5), "1.5");
        assert_eq!(fixed(-0.001, 2), "0.00");
        assert_eq!(fixed(5.3, 2), "5.30");
    }

    #[test]
    fn labels_are_human_and_keep_the_load_case() {
        assert_eq!(label("max_valve_stroke"), "largest valve stroke");
        assert_eq!(
            case_label("lc2.max_valve_stroke"),
            "LC2 largest valve stroke"
        );
        assert_eq!(label("something_new_n"), "something_new_n");
        assert_eq!(short_label("max_pressure_difference_pa"), Some("relief"));
        assert_eq!(short_label("something_new_n"), None);
    }

    #[test]
    fn a_saturated_valve_does_not_read_like_a_pass() {
        let r = Requirement::below(1.0, 1.0);
        assert_eq!(verdict("lc2.max_valve_stroke", &r), "saturated (100 %)");
        assert_eq!(
            failure("lc2.max_valve_stroke", &r),
            "LC2 largest valve stroke saturated (100 %)"
        );
        let dp = Requirement::below(30.3e6, 28e6);
        assert_eq!(verdict("max_pressure_difference_pa", &dp), "FAIL");
        assert_eq!(
            requirement_values("max_pressure_difference_pa", &dp),
            ("303 bar".into(), "280 bar".into())
        );
        assert_eq!(verdict("x", &Requirement::at_least(2.0, 1.0)), "pass");
    }

    /// Source: the notation a tolerance is written in the config.
    #[test]
    fn tolerances_print_as_written() {
        assert_eq!(scientific(1e-6 * 0.1), "1e-7");
        assert_eq!(scientific(5e-6 * 0.1), "5e-7");
        assert_eq!(scientific(2.5e-6), "2.5e-6");
        assert_eq!(scientific(1e-12), "1e-12");
    }
}
