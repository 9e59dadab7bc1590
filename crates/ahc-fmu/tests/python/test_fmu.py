"""The FMU under FMPy, the tool users have (docs/interfaces.md §4): it validates, and its
Co-Simulation and Model Exchange runs give the native numbers (docs/interfaces.md §3)."""

import time

import numpy as np
from fmpy import dump, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy import extract
from fmpy.validation import validate_fmu

LC1_S = 100.0
PERIOD_S = 10.0


def efficiency(t, payload, heave):
    """docs/model.md §9.2: η = 1 − pp(x)/pp(z) over the last 3 heave periods."""
    t = np.asarray(t)
    w = t >= t[-1] - 3 * PERIOD_S - 1e-9
    pp = lambda v: np.ptp(np.asarray(v)[w])
    return 1.0 - pp(payload) / pp(heave)


def on_grid(result, t_grid):
    """Rows of an FMPy result at the native output times."""
    idx = np.searchsorted(result["time"], np.asarray(t_grid) - 1e-9)
    assert np.allclose(result["time"][idx], t_grid, atol=1e-9)
    return result[idx]


def test_dump_and_validate(fmu, capsys):
    dump(fmu)
    assert "valve_command" in capsys.readouterr().out
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    assert md.coSimulation is not None and md.modelExchange is not None
    names = {v.name for v in md.modelVariables}
    for name in ["payload.mass_kg", "hpu.supply_pressure_bar", "internal_controller",
                 "external_heave", "heave_m", "payload_m", "wire_tension_top_0_n"]:
        assert name in names, name


def test_co_simulation_matches_the_native_load_case_1(fmu, native_sampled):
    summary, series = native_sampled
    start = time.perf_counter()
    r = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=LC1_S, output_interval=1e-3,
                     output=["payload_m", "rig_heave_m"])
    wall = time.perf_counter() - start
    g = on_grid(r, series["t_s"])
    diff = g["payload_m"] - np.asarray(series["payload_m"])
    rms = float(np.sqrt(np.mean(diff**2)))
    eta = efficiency(g["time"], g["payload_m"], g["rig_heave_m"])
    print(f"\nCS LC1 100 s at 1 ms: payload RMS diff {rms:.2e} m, η {eta:.5f} "
          f"(native {summary['compensation_efficiency']:.5f}), wall {wall:.2f} s, "
          f"real-time factor {LC1_S / wall:.1f}")
    assert rms <= 1e-4
    assert abs(eta - summary["compensation_efficiency"]) <= 1e-3


def test_model_exchange_with_cvode_matches_the_native_continuous_run(fmu, native_continuous):
    summary, series = native_continuous
    start = time.perf_counter()
    r = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", stop_time=LC1_S,
                     relative_tolerance=1e-6, output_interval=0.01, output=["payload_m"])
    wall = time.perf_counter() - start
    g = on_grid(r, series["t_s"])
    worst = float(np.max(np.abs(g["payload_m"] - np.asarray(series["payload_m"]))))
    native_wall = summary["solver"]["wall_time_s"]
    print(f"\nME + CVODE (rtol 1e-6) LC1 100 s: largest payload diff {worst:.2e} m, "
          f"wall {wall:.2f} s; native {native_wall:.3f} s: native {wall / native_wall:.0f}x faster")
    assert worst <= 1e-3


def test_a_python_controller_drives_the_valve(fmu):
    """An external controller in Python (docs/model.md §7, the cascade's feed-forward and
    outer P loop) at 1 ms through Co-Simulation holds the payload: η ≥ 0.95."""
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: v.start for v in md.modelVariables}
    ratio = float(start["gearbox.ratio"]) * (int(start["sheaves"]) - 1) / (
        0.5 * float(start["drum.diameter_m"]))  # G = i_g n_f / r_d, motor rad per payload m

    def run(internal, controller, duration):
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="py")
        slave.instantiate()
        slave.setBoolean([vr["internal_controller"]], [internal])
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        out = [vr[n] for n in ["rig_heave_m", "payload_m", "motor_angle_rad",
                               "motor_speed_rad_s", "valve_command_applied"]]
        h, t, rows, state = 1e-3, 0.0, [], {}
        for k in range(int(round(duration / h))):
            z, x, theta, omega, u = slave.getReal(out)
            rows.append((t, z, x, omega, u))
            if controller:
                slave.setReal([vr["valve_command"]], [controller(t, z, theta, omega, state)])
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t = (k + 1) * h
        slave.terminate()
        slave.freeInstance()
        return np.array(rows)

    unzipped = extract(fmu)
    # Identify the valve gain (motor speed per unit command) from a run of the FMU's own
    # controller, as a commissioning engineer would.
    ident = run(True, None, 2.0)
    moving = np.abs(ident[:, 4]) > 0.05
    gain = float(np.median(ident[moving, 3] / ident[moving, 4]))

    def cascade(t, z, theta, omega, s):
        zd = (z - s.get("z", z)) / 1e-3
        s["z"] = z
        theta_ref = ratio * (0.0 - z)
        omega_ref = ratio * (0.0 - zd) + 20.0 * (theta_ref - theta)
        return float(np.clip(omega_ref / gain + 0.1 * (omega_ref - omega) / gain, -1, 1))

    rows = run(False, cascade, 60.0)
    eta = efficiency(rows[:, 0], rows[:, 2], rows[:, 1])
    print(f"\nPython cascade through CS: valve gain {gain:.1f} rad/s, η {eta:.4f}")
    assert eta >= 0.95


def test_model_exchange_with_the_fmus_jacobian(fmu, native_continuous):
    """CVODE with the FMU's directional derivatives as its Jacobian (cvode_jacobian.py) gives
    the native continuous run, as CVODE's own difference quotients do, without their
    fmi2GetDerivatives calls; CPU time of both printed."""
    import gc
    from cvode_jacobian import jacobian_cvode
    summary, series = native_continuous
    md = read_model_description(fmu)
    runs = {}
    for use in (False, True):
        with jacobian_cvode(md, use) as stats:
            start = time.process_time()
            r = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", stop_time=LC1_S,
                             relative_tolerance=1e-6, output_interval=0.01,
                             output=["payload_m"])
            cpu = time.process_time() - start
            gc.collect()
        g = on_grid(r, series["t_s"])
        worst = float(np.max(np.abs(g["payload_m"] - np.asarray(series["payload_m"]))))
        runs[use] = (cpu, worst, dict(stats))
        print(f"\nME + CVODE, {'FMU Jacobian' if use else 'CVODE differences'}: largest "
              f"payload diff {worst:.2e} m, CPU {cpu:.2f} s, {stats}")
        assert worst <= 1e-3
    assert runs[True][2]["NumLinRhsEvals"] == 0
    assert runs[True][2]["NumJacEvals"] > 0
    assert runs[False][2]["NumLinRhsEvals"] > 0
