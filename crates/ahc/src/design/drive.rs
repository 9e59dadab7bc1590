//! The drive a simulation ran (docs/model.md §8.2): where it came from, its components, and
//! the heave it was sized for. Under `rig.drive = "sized"` the drive follows the duty, so a
//! changed `[heave]` runs another machine; the record says so, and a run never measures a
//! drive it does not name.

use super::catalog::Catalog;
use super::sizing::{HydraulicSizing, size};
use crate::Result;
use crate::environment::design::design_heave;
use crate::params::{DriveSource, Heave, Params};
use serde::Serialize;

/// The drive of one run, as `summary.json` and the manifest record it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DriveUsed {
    /// `sized` (the catalogue drive for the sheave count, as `rig.drive = "sized"` and the
    /// study's candidates run) or `config` (the config's drive keys).
    pub source: DriveSource,
    pub sheaves: u32,
    pub gear_ratio: f64,
    /// The catalogue gearbox, when sized.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gearbox: Option<String>,
    pub valves: Valves,
    pub motors: Motors,
    pub hpus: Hpus,
    /// The duty the catalogue drive was sized for, when sized.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sized_for: Option<SizedFor>,
}

/// The servo valves of a drive.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Valves {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub count: u32,
    pub nominal_flow_l_min: f64,
}

/// The motors on the gearbox input.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Motors {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub count: u32,
    pub displacement_cm3: f64,
}

/// The hydraulic power units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Hpus {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub count: u32,
    pub supply_pressure_bar: f64,
}

/// The heave a sized drive follows (docs/model.md §8.2, step 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SizedFor {
    /// `[heave] A m at f Hz`, or the design sea of `[sizing]`.
    pub heave: String,
    pub heave_speed_m_s: f64,
    pub heave_accel_m_s2: f64,
    /// The lowering speed added to the heave speed (0 with `sizing.include_lowering = false`).
    pub lowering_speed_m_s: f64,
    /// The drive was sized for this run's own `[heave]`, not the default 1 m at 0.1 Hz (no design
    /// sea is set and `[heave]` differs from it): another heave runs another drive, and gains
    /// derived from it.
    pub this_runs_heave: bool,
    /// With `this_runs_heave`, the drive the default heave gives when it is another one (or why
    /// the catalogue has none for it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub default_heave_drive: Option<String>,
}

impl DriveUsed {
    /// The drive a run of `sheaves` simulated on `drive` (the parameters with the drive put in)
    /// from `params` (the config as given), with its `sizing` when `rig.drive = "sized"`;
    /// `catalog` sizes the default heave's drive to compare.
    pub fn of(
        params: &Params,
        catalog: &Catalog,
        sheaves: u32,
        drive: &Params,
        sizing: Option<&HydraulicSizing>,
    ) -> Result<DriveUsed> {
        let sized_for = match sizing {
            Some(s) => Some(sized_for(params, catalog, sheaves, s)?),
            None => None,
        };
        Ok(DriveUsed {
            source: if sizing.is_some() {
                DriveSource::Sized
            } else {
                DriveSource::Config
            },
            sheaves,
            gear_ratio: drive.gearbox.ratio,
            gearbox: sizing.map(|s| s.gearbox.name.clone()),
            valves: Valves {
                name: sizing.map(|s| s.valves.name.clone()),
                count: drive.valve.count,
                nominal_flow_l_min: drive.valve.nominal_flow_l_min,
            },
            motors: Motors {
                name: sizing.map(|s| s.motor.name.clone()),
                count: drive.motor.count,
                displacement_cm3: drive.motor.displacement_cm3,
            },
            hpus: Hpus {
                name: sizing.map(|s| s.hpu.name.clone()),
                count: drive.hpu.count,
                supply_pressure_bar: drive.hpu.supply_pressure_bar,
            },
            sized_for,
        })
    }

    /// The components in one phrase: `1 × SV-1000 valve (1000 l/min), 2 × BA-160 motors
    /// (160 cm³), gear ratio 16 (GB-16), 1 × HPU-250 (280 bar), 7 sheaves`.
    pub fn components(&self) -> String {
        let named = |name: &Option<String>, count: u32, what: &str| {
            let plural = if count == 1 { "" } else { "s" };
            match name {
                Some(n) => format!("{count} × {n} {what}{plural}"),
                None => format!("{count} × {what}{plural}"),
            }
        };
        let gearbox = self
            .gearbox
            .as_ref()
            .map(|g| format!(" ({g})"))
            .unwrap_or_default();
        format!(
            "{} ({} l/min), {} ({} cm³), gear ratio {}{gearbox}, {} ({} bar), {} sheaves",
            named(&self.valves.name, self.valves.count, "valve"),
            self.valves.nominal_flow_l_min,
            named(&self.motors.name, self.motors.count, "motor"),
            self.motors.displacement_cm3,
            self.gear_ratio,
            named(&self.hpus.name, self.hpus.count, "HPU"),
            self.hpus.supply_pressure_bar,
            self.sheaves
        )
    }
}

/// What the drive of `sizing` was sized for, and whether a default `[heave]` would have sized
/// another one.
fn sized_for(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    sizing: &HydraulicSizing,
) -> Result<SizedFor> {
    let design = design_heave(params)?;
    let s = &params.sizing;
    let heave = if s.design_hs_m > 0.0 {
        format!(
            "design sea Hs {} m, Tp {} s over {} s",
            s.design_hs_m, s.design_tp_s, s.design_duration_s
        )
    } else {
        format!(
            "[heave] {} m at {} Hz",
            params.heave.amplitude_m, params.heave.frequency_hz
        )
    };
    let default = Heave::default();
    let this_runs_heave = s.design_hs_m <= 0.0
        && (params.heave.amplitude_m != default.amplitude_m
            || params.heave.frequency_hz != default.frequency_hz);
    let default_heave_drive = if this_runs_heave {
        let mut q = params.clone();
        q.heave = default;
        match size(&q, catalog, sheaves) {
            Ok(d) if d.entries() == sizing.entries() => None,
            Ok(d) => {
                let drive = d.apply(&q, catalog);
                Some(DriveUsed::of(&q, catalog, sheaves, &drive, Some(&d))?.components())
            }
            Err(e) => Some(format!("none ({e})")),
        }
    } else {
        None
    };
    Ok(SizedFor {
        heave,
        heave_speed_m_s: design.speed_m_s,
        heave_accel_m_s2: design.accel_m_s2,
        lowering_speed_m_s: sizing.duty.lowering_speed_m_s,
        this_runs_heave,
        default_heave_drive,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::sizing::drive_params;

    fn used(params: &Params, sheaves: u32) -> DriveUsed {
        let catalog = Catalog::embedded();
        let sizing = match params.rig.drive {
            DriveSource::Sized => Some(size(params, &catalog, sheaves).unwrap()),
            DriveSource::Config => None,
        };
        let drive = drive_params(params, &catalog, sheaves).unwrap();
        DriveUsed::of(params, &catalog, sheaves, &drive, sizing.as_ref()).unwrap()
    }

    /// Source: docs/model.md §8.2. The default heave sizes the drive for itself and says nothing
    /// more; a doubled amplitude sizes another drive, says it was this run's heave and names the
    /// default heave's drive; the config's drive has no catalogue names and no sizing.
    #[test]
    fn a_changed_heave_says_it_sized_another_drive() {
        let p = Params::default();
        let d = used(&p, 7);
        let f = d.sized_for.as_ref().unwrap();
        assert_eq!(f.heave, "[heave] 1 m at 0.1 Hz");
        assert!(!f.this_runs_heave && f.default_heave_drive.is_none());
        assert!((f.heave_speed_m_s - 0.6283).abs() < 1e-4);
        assert!(d.gearbox.is_some() && d.valves.name.is_some());

        let mut big = p.clone();
        big.heave.amplitude_m = 1.5;
        let b = used(&big, 7);
        let f = b.sized_for.as_ref().unwrap();
        assert!(f.this_runs_heave, "{f:?}");
        assert_ne!(b.components(), d.components());
        assert_eq!(
            f.default_heave_drive.as_deref(),
            Some(d.components().as_str())
        );

        let mut config = p.clone();
        config.rig.drive = DriveSource::Config;
        let c = used(&config, 7);
        assert!(c.sized_for.is_none() && c.gearbox.is_none() && c.valves.name.is_none());
        assert_eq!(
            c.components(),
            "2 × valves (200 l/min), 1 × motor (250 cm³), gear ratio 23.2, 2 × HPUs (260 bar), 7 sheaves"
        );
    }
}
