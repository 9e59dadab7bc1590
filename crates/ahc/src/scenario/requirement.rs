//! A requirement as docs/outputs.md writes it: `{"limit", "value", "pass"}`, with a `reason` when the
//! metric could not be computed (docs/model.md §9.2: then `value` is `null` and the requirement fails) or
//! when a bare comparison would mislead (a saturated valve "equals" its limit of 100 %).

use serde::{Deserialize, Serialize};

/// A metric's value, or the reason it cannot be computed (docs/model.md §9.2: no contact, window too
/// short). Summaries write the value or `null`, and the reason next to it.
pub type Measured = Result<f64, String>;

/// A plain value or a [`Measured`] one, for the requirement constructors.
pub trait IntoMeasured {
    fn measured(self) -> Measured;
}
impl IntoMeasured for f64 {
    fn measured(self) -> Measured {
        Ok(self)
    }
}
impl IntoMeasured for Measured {
    fn measured(self) -> Measured {
        self
    }
}
impl IntoMeasured for &Measured {
    fn measured(self) -> Measured {
        self.clone()
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Requirement {
    pub limit: f64,
    pub value: Option<f64>,
    pub pass: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

impl Requirement {
    fn check(value: impl IntoMeasured, limit: f64, ok: impl Fn(f64, f64) -> bool) -> Self {
        match value.measured() {
            Ok(v) if v.is_finite() => Requirement {
                limit,
                value: Some(v),
                pass: ok(v, limit),
                reason: None,
            },
            Ok(v) => Requirement::absent(limit, format!("the metric is not finite ({v})")),
            Err(reason) => Requirement::absent(limit, reason),
        }
    }

    /// A requirement on a metric that could not be computed: it fails, and says why.
    pub fn absent(limit: f64, reason: impl Into<String>) -> Self {
        Requirement {
            limit,
            value: None,
            pass: false,
            reason: Some(reason.into()),
        }
    }

    /// `value ≤ limit`.
    pub fn at_most(value: impl IntoMeasured, limit: f64) -> Self {
        Self::check(value, limit, |v, l| v <= l)
    }
    /// `value < limit`.
    pub fn below(value: impl IntoMeasured, limit: f64) -> Self {
        Self::check(value, limit, |v, l| v < l)
    }
    /// `value ≥ limit`.
    pub fn at_least(value: impl IntoMeasured, limit: f64) -> Self {
        Self::check(value, limit, |v, l| v >= l)
    }

    /// Attach `reason` when the requirement fails (e.g. "saturated" for a valve at full stroke,
    /// which a comparison `1.0000 < 1.0000` does not make obvious).
    pub fn explained(mut self, reason: impl Into<String>) -> Self {
        if !self.pass && self.reason.is_none() {
            self.reason = Some(reason.into());
        }
        self
    }

    /// One line for a failure list: `name reason (value V, limit L)`, `name = V (limit L)` or
    /// `name: not computed (reason)`. Value and limit are written alike and far enough that a
    /// failing value never reads as its limit; a value exactly at a limit it must stay below
    /// says so.
    pub fn failure_text(&self, name: &str) -> String {
        let Some(v) = self.value else {
            let why = self.reason.as_deref().unwrap_or("no value");
            return format!("{name}: not computed ({why})");
        };
        let (value, limit) = distinct(v, self.limit);
        let against = if v == self.limit && !self.pass {
            format!("at its limit {limit}, which it must stay below")
        } else {
            format!("limit {limit}")
        };
        match &self.reason {
            Some(r) => format!("{name} {r} (value {value}, {against})"),
            None => format!("{name} = {value} ({against})"),
        }
    }
}

/// `value` and `limit` with the same decimals: four significant digits of the larger, and more
/// where fewer would show two different numbers as one (`0.97996` against `0.98` reads
/// `0.97996, 0.98000`, not `0.9800, 0.9800`); never `-0`.
pub fn distinct(value: f64, limit: f64) -> (String, String) {
    let magnitude = value.abs().max(limit.abs());
    let lead = if magnitude > 0.0 && magnitude.is_finite() {
        magnitude.log10().floor() as i32
    } else {
        0
    };
    let first = (3 - lead).max(0) as usize;
    let unsigned = |s: String| match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    };
    // 17 more decimals than four significant digits tell any two distinct doubles apart.
    let mut shown = (String::new(), String::new());
    for decimals in first..=first + 17 {
        shown = (
            unsigned(format!("{value:.decimals$}")),
            unsigned(format!("{limit:.decimals$}")),
        );
        if shown.0 != shown.1 || value == limit {
            break;
        }
    }
    shown
}

/// Write `(key, metric)` pairs as map entries: `key: value`, or `key: null` and
/// `key_reason: "…"` next to it (docs/model.md §9.2). A non-finite value is written as `null` with a
/// reason too, so no output ever holds a bare `null`, `inf` or `NaN`.
pub fn serialize_measured<S: serde::Serializer>(
    serializer: S,
    entries: &[(&str, &Measured)],
) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut map = serializer.serialize_map(None)?;
    measured_entries(&mut map, entries)?;
    map.end()
}

/// The entries of [`serialize_measured`] written into a map already open, for a document that
/// holds other keys beside its metrics.
pub fn measured_entries<M: serde::ser::SerializeMap>(
    map: &mut M,
    entries: &[(&str, &Measured)],
) -> Result<(), M::Error> {
    for (key, m) in entries {
        match m {
            Ok(v) if v.is_finite() => map.serialize_entry(key, v)?,
            Ok(v) => {
                map.serialize_entry(key, &None::<f64>)?;
                map.serialize_entry(&format!("{key}_reason"), &format!("not finite ({v})"))?;
            }
            Err(reason) => {
                map.serialize_entry(key, &None::<f64>)?;
                map.serialize_entry(&format!("{key}_reason"), reason)?;
            }
        }
    }
    Ok(())
}

/// A metric read back from a document: its value, or the reason written next to its `null`
/// (the inverse of [`serialize_measured`], which writes a non-finite value as `null` with a
/// reason too, so a value read back serializes to the same bytes).
pub fn measured_from(value: Option<f64>, reason: Option<String>) -> Measured {
    value.ok_or_else(|| reason.unwrap_or_else(|| "not computed (no reason given)".into()))
}

/// Read back the `(key, metric)` pairs [`serialize_measured`] wrote, in `keys`' order: `key`'s
/// number, or its `null` and the `key_reason` next to it. The map may hold any other keys (a
/// `#[serde(flatten)]` struct is handed every key its parent does not take): they are skipped.
/// A missing key is an error, so an optional flattened struct whose keys are absent reads
/// back as `None`.
pub fn deserialize_measured<'de, D: serde::Deserializer<'de>, const N: usize>(
    deserializer: D,
    keys: [&'static str; N],
) -> Result<[Measured; N], D::Error> {
    use serde::de::{Error, IgnoredAny, MapAccess, Visitor};
    struct Entries<const N: usize>([&'static str; N]);
    impl<'de, const N: usize> Visitor<'de> for Entries<N> {
        type Value = [Measured; N];
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            write!(f, "a map with the metrics {:?}", self.0)
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
            let mut values: [Option<Option<f64>>; N] = [None; N];
            let mut reasons: [Option<String>; N] = std::array::from_fn(|_| None);
            while let Some(key) = map.next_key::<String>()? {
                if let Some(i) = self.0.iter().position(|k| *k == key) {
                    values[i] = Some(map.next_value()?);
                } else if let Some(i) = key
                    .strip_suffix("_reason")
                    .and_then(|k| self.0.iter().position(|w| *w == k))
                {
                    reasons[i] = map.next_value()?;
                } else {
                    map.next_value::<IgnoredAny>()?;
                }
            }
            let mut out: [Measured; N] = std::array::from_fn(|_| Ok(0.0));
            for (i, key) in self.0.iter().enumerate() {
                let value = values[i].ok_or_else(|| A::Error::missing_field(key))?;
                out[i] = measured_from(value, reasons[i].take());
            }
            Ok(out)
        }
    }
    deserializer.deserialize_map(Entries(keys))
}

/// A metric that is always computed, read back from [`deserialize_measured`]: its number, or
/// the non-finite value whose `not finite (…)` reason [`serialize_measured`] wrote.
pub fn always_measured<E: serde::de::Error>(key: &str, m: Measured) -> Result<f64, E> {
    m.or_else(|reason| {
        reason
            .strip_prefix("not finite (")
            .and_then(|r| r.strip_suffix(')'))
            .and_then(|v| v.parse().ok())
            .ok_or_else(|| E::custom(format!("{key}: a number, not null ({reason})")))
    })
}

/// Names of the failed requirements of `entries`, each as [`Requirement::failure_text`].
pub fn failures<'a>(entries: impl IntoIterator<Item = (&'a str, &'a Requirement)>) -> Vec<String> {
    entries
        .into_iter()
        .filter(|(_, r)| !r.pass)
        .map(|(n, r)| r.failure_text(n))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/model.md §9.2: a metric that cannot be computed fails its requirement and says why; a
    /// non-finite value is never written as a number.
    #[test]
    fn absent_and_non_finite_metrics_fail_with_a_reason() {
        let r = Requirement::below(Err("no seabed contact".to_string()), 10.0);
        assert!(!r.pass && r.value.is_none());
        assert_eq!(r.reason.as_deref(), Some("no seabed contact"));
        let r = Requirement::at_most(f64::INFINITY, 1.0);
        assert!(!r.pass && r.value.is_none() && r.reason.is_some());
        let r = Requirement::at_least(0.99, 0.95);
        assert!(r.pass && r.reason.is_none());
        assert!(
            Requirement::below(1.0, 1.0)
                .explained("saturated")
                .failure_text("max_valve_stroke")
                .contains("saturated")
        );
    }

    /// A failing value never reads as its limit: a valve at its end stop says it sits at the
    /// limit it must stay below (two equal numbers alone read like a pass), a value just short
    /// of its limit gets the digits that show the difference, and both are written alike.
    #[test]
    fn a_failing_value_reads_apart_from_its_limit() {
        assert_eq!(
            Requirement::below(1.0, 1.0)
                .explained("saturated")
                .failure_text("lc3.max_valve_stroke"),
            "lc3.max_valve_stroke saturated (value 1.000, at its limit 1.000, which it must stay below)"
        );
        assert_eq!(
            Requirement::at_least(0.979996, 0.98).failure_text("compensation_efficiency"),
            "compensation_efficiency = 0.979996 (limit 0.980000)"
        );
        assert_eq!(
            Requirement::at_most(1.00004, 1.0).failure_text("x"),
            "x = 1.00004 (limit 1.00000)"
        );
        assert_eq!(
            Requirement::at_most(30.3e6, 28e6).failure_text("max_pressure_difference_pa"),
            "max_pressure_difference_pa = 30300000 (limit 28000000)"
        );
        assert_eq!(distinct(-1e-9, 0.5), ("0.0000".into(), "0.5000".into()));
        assert_eq!(
            Requirement::below(Err("no contact".to_string()), 1.0).failure_text("lift_offs"),
            "lift_offs: not computed (no contact)"
        );
        for (v, l) in [(0.1 + 0.2, 0.3), (1e-7, 1.0000001e-7), (2e9, 2e9 + 1.0)] {
            let (a, b) = distinct(v, l);
            assert_ne!(a, b, "{v} vs {l}");
        }
    }
}
