//! The figure of `ahc optimize --families` (docs/outputs.md §6): LC1's compensation efficiency
//! of every family against the heave amplitude, beside the paper's quoted figures for passive
//! compensation (docs/model.md §15.5).

use crate::Result;
use crate::display::PERCENT;
use crate::plots::{Chart, Level, PALETTE, Series, Stroke, write_chart};
use ahc::design::families::FamilyPoint;
use ahc::params::CompensatorKind;
use std::path::Path;

/// Name of the figure under `plots/`.
pub const EFFICIENCY_FIGURE: &str = "families_efficiency";

/// η against heave amplitude, one curve per family; an amplitude a family has no value for
/// (no catalogue drive for that heave) is left out of its curve.
pub fn efficiency_chart(points: &[FamilyPoint], sheaves: u32) -> Chart {
    let mut kinds: Vec<_> = points.iter().map(|p| p.kind).collect();
    kinds.dedup();
    let series = kinds
        .iter()
        .enumerate()
        .map(|(i, kind)| Series {
            name: kind.name().to_string(),
            points: (points.iter())
                .filter(|p| p.kind == *kind)
                .filter_map(|p| {
                    let eta = p.compensation_efficiency.clone().ok()?;
                    Some((p.amplitude_m, PERCENT.scale * eta))
                })
                .collect(),
            color: PALETTE[i % PALETTE.len()],
            // Active and semi-active lie on one another near 100 %: the active wide and pale
            // below, the semi-active dashed over it.
            stroke: match kind {
                CompensatorKind::Active => Stroke::Wide,
                CompensatorKind::Passive => Stroke::Solid,
                CompensatorKind::SemiActive => Stroke::Dashed,
            },
        })
        .collect();
    Chart {
        title: format!("LC1 compensation efficiency against heave amplitude, {sheaves} sheaves"),
        x_label: "heave amplitude [m]".into(),
        y_label: "compensation efficiency η [%]".into(),
        series,
        levels: vec![
            Level {
                name: "paper: passive ≈ 85 % when heave > ~4 m".into(),
                y: 85.0,
                color: PALETTE[5],
            },
            Level {
                name: "paper: passive ≈ 40 % when heave < ~2 m".into(),
                y: 40.0,
                color: PALETTE[6],
            },
        ],
        y_range: Some((0.0, 105.0)),
        ..Chart::default()
    }
}

/// `plots/families_efficiency.svg|png` in `dir`.
pub fn write_efficiency(dir: &Path, points: &[FamilyPoint], sheaves: u32) -> Result<()> {
    write_chart(
        &dir.join("plots"),
        EFFICIENCY_FIGURE,
        &efficiency_chart(points, sheaves),
    )
}
