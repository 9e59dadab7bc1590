"""Load case 1 from Python: hold the payload still under 1 m heave, print what the AHC achieves.

Run after installing the module (README, "Python"): python examples/python_lc1.py
"""

import ahc

run = ahc.simulate("heave", sheaves=7)
s = run.summary
ts = run.timeseries
print(f"ahc {ahc.__version__}: LC1, 7 sheaves, {s['controller']}")
print(f"compensation efficiency {100 * s['compensation_efficiency']:.2f} % "
      f"(drum held: {100 * s['uncompensated']['compensation_efficiency']:.2f} %)")
print(f"payload peak-to-peak {1e3 * s['payload_peak_to_peak_m']:.1f} mm "
      f"for a heave of {s['heave_peak_to_peak_m']:.2f} m")
print(f"largest wire tension {ts['wire_tension_top_1_n'].max() / 1e3:.1f} kN over {len(ts['t_s'])} samples")
failed = [k for k, r in s["requirements"].items() if not r["pass"]]
print("requirements:", "all pass" if not failed else "failed: " + ", ".join(failed))
