//! `timeseries.csv` (DESIGN.md "Outputs"): one row per output sample, SI units in the header.

use ahc::plant::Sample;
use anyhow::Result;

/// CSV text of `samples`; `payload_ref` gives the reference position at each time.
pub fn timeseries_csv(samples: &[Sample], payload_ref: impl Fn(f64) -> f64) -> Result<Vec<u8>> {
    let sections = samples.first().map_or(0, |s| s.wire_force.len());
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = [
        "t_s",
        "heave_m",
        "payload_m",
        "payload_ref_m",
        "payload_velocity_m_s",
    ]
    .map(String::from)
    .to_vec();
    header.extend((0..sections).map(|j| format!("wire_force_{j}_n")));
    header.extend(["drum_torque_nm", "seabed_force_n", "slip_margin"].map(String::from));
    w.write_record(&header)?;
    for s in samples {
        let mut row = vec![
            s.t,
            s.heave,
            s.payload,
            payload_ref(s.t),
            s.payload_velocity,
        ];
        row.extend(&s.wire_force);
        row.extend([s.drum_torque, s.seabed_force, s.slip_margin]);
        w.write_record(row.iter().map(|v| v.to_string()))?;
    }
    w.into_inner().map_err(|e| anyhow::anyhow!("csv: {e}"))
}
