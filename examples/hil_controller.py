"""The project's cascade controller running outside the plant, over Modbus TCP (pymodbus 3.x).

Start the plant, then this controller:

    ahc serve --bind 127.0.0.1:5020                    # real time, until Ctrl-C
    python examples/hil_controller.py --port 5020      # 100 Hz, holds the payload at 0

It reads the sensors and the drive constants from the input registers, computes the cascade of
docs/model.md §7 (outer P on motor angle with heave feed-forward, inner PI on motor speed,
valve-flow feed-forward with leakage, back-calculation anti-windup) and writes the valve command.
`--speed K` paces it K times faster, for a server started with the same `--speed`;
`--extra-delay-samples N` feeds the law readings N samples old (network-side latency).
"""

import argparse
import collections
import math
import struct
import sys
import time

from pymodbus.client import ModbusTcpClient

# Input registers this controller uses (float32, high word first); the test suite checks them
# against `ahc serve --print-register-map --json`.
INPUTS = {
    "time_s": 0,
    "motor_angle_rad": 8,
    "motor_speed_rad_s": 10,
    "mru_heave_m": 12,
    "mru_heave_velocity_m_s": 14,
    "pressure_a_pa": 16,
    "pressure_b_pa": 18,
    "ratio_rad_m": 53,
    "displacement_m3_rad": 55,
    "valve_gain": 57,
    "tank_pressure_pa": 59,
    "leakage_speed_rad_s_pa": 61,
    "position_gain_1_s": 63,
    "speed_loop_gain": 65,
    "speed_integral_time_s": 67,
    "anti_windup_time_s": 69,
    "supply_set_pressure_pa": 71,
}
INPUT_COUNT = 73
VALVE_COMMAND = 0  # holding register
PAYLOAD_REFERENCE = 2  # holding register
ENABLE = 0  # coil


def words_to_float(hi, lo):
    return struct.unpack(">f", struct.pack(">HH", hi, lo))[0]


def float_to_words(v):
    return list(struct.unpack(">HH", struct.pack(">f", v)))


def decode(registers):
    return {name: words_to_float(registers[a], registers[a + 1]) for name, a in INPUTS.items()}


class Cascade:
    """The cascade P-PI of crates/ahc/src/control/cascade.rs, with the constants the server publishes."""

    def __init__(self, c):
        self.c = c
        self.integral = 0.0

    def speed_per_stroke(self, direction, load):
        c = self.c
        edge = 0.5 * (c["supply_set_pressure_pa"] - c["tank_pressure_pa"] - math.copysign(1.0, direction) * load)
        return c["valve_gain"] * math.sqrt(max(edge, 5e5)) / c["displacement_m3_rad"]

    def step(self, x_ref, m, dt):
        c = self.c
        angle_ref = c["ratio_rad_m"] * (x_ref - m["mru_heave_m"])
        speed_ref = c["ratio_rad_m"] * (0.0 - m["mru_heave_velocity_m_s"]) + c["position_gain_1_s"] * (
            angle_ref - m["motor_angle_rad"]
        )
        e = speed_ref - m["motor_speed_rad_s"]
        k_w, t_i = c["speed_loop_gain"], c["speed_integral_time_s"]
        load = m["pressure_a_pa"] - m["pressure_b_pa"]
        demand = speed_ref + k_w * (e + self.integral / t_i) + c["leakage_speed_rad_s_pa"] * load
        per_stroke = self.speed_per_stroke(demand, load)
        raw = demand / per_stroke
        command = max(-1.0, min(1.0, raw))
        self.integral += dt * (e + (command - raw) * per_stroke / (k_w * c["anti_windup_time_s"]))
        return command


def run(host, port, rate_hz=100.0, speed=1.0, duration_s=None, extra_delay_samples=0, reference_m=0.0):
    """Close the loop until `duration_s` of simulated time (or the server closes); returns the
    number of commands written."""
    client = ModbusTcpClient(host, port=port, timeout=5)
    if not client.connect():
        raise SystemExit(f"cannot connect to {host}:{port}")
    client.write_registers(PAYLOAD_REFERENCE, float_to_words(reference_m))
    first = decode(client.read_input_registers(0, count=INPUT_COUNT).registers)
    law = Cascade(first)
    client.write_coil(ENABLE, True)
    history = collections.deque(maxlen=extra_delay_samples + 1)
    period = 1.0 / (rate_hz * speed)
    start, last_t, commands = time.perf_counter(), first["time_s"], 0
    k = 0
    while True:
        try:
            rr = client.read_input_registers(0, count=INPUT_COUNT)
        except Exception:  # the server stopped
            break
        if rr.isError():
            break
        m = decode(rr.registers)
        if duration_s is not None and m["time_s"] >= duration_s:
            break
        history.append(m)
        u = law.step(reference_m, history[0], max(m["time_s"] - last_t, 0.0))
        last_t = m["time_s"]
        try:
            client.write_registers(VALVE_COMMAND, float_to_words(u))
        except Exception:
            break
        commands += 1
        k += 1
        pause = start + k * period - time.perf_counter()
        if pause > 0:
            time.sleep(pause)
    client.close()
    return commands


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=5020)
    ap.add_argument("--rate", type=float, default=100.0, help="controller rate in simulated time [Hz]")
    ap.add_argument("--speed", type=float, default=1.0, help="the server's --speed")
    ap.add_argument("--duration", type=float, default=None, help="stop at this simulated time [s]")
    ap.add_argument("--extra-delay-samples", type=int, default=0)
    ap.add_argument("--reference", type=float, default=0.0, help="payload reference [m]")
    a = ap.parse_args()
    n = run(a.host, a.port, a.rate, a.speed, a.duration, a.extra_delay_samples, a.reference)
    print(f"wrote {n} valve commands", file=sys.stderr)


if __name__ == "__main__":
    main()
