"""Long calls report progress while they run and stop at once on Ctrl-C."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import ahc


def test_progress_reaches_the_total_in_order():
    seen = []
    ahc.simulate("heave", sheaves=3, progress=lambda done, total: seen.append((done, total)))
    assert seen, "no progress reported"
    totals = {t for _, t in seen}
    assert totals == {200.0}, totals  # LC1's 100 s and its drum-held reference
    done = [d for d, _ in seen]
    assert done == sorted(done) and 0 < done[-1] <= 200.0
    cells = []
    ahc.operability(sheaves=7, hs=[1.0, 2.0], tp=[9.0], duration=30.0, progress=lambda d, t: cells.append((d, t)))
    assert all(t == 2.0 for _, t in cells)


def test_progress_outside_a_notebook_is_off_by_default_and_a_line_when_asked(capfd):
    ahc.simulate("static-hold", duration=60.0)
    assert capfd.readouterr().err == ""
    # Long enough to outlast the second a call runs before its progress shows, on a fast host.
    ahc.simulate("sea", set={"sea.kind": "jonswap"}, duration=6000.0, progress=True)
    err = capfd.readouterr().err
    assert "simulate sea: " in err and "/6060 s simulated" in err


def test_ctrl_c_stops_a_long_call_within_a_fifth_of_a_second():
    child = textwrap.dedent(
        """
        import sys, time, ahc
        print("calling", flush=True)
        try:
            ahc.simulate("sea", set={"sea.kind": "jonswap"}, duration=5000.0)
        except KeyboardInterrupt:
            print("interrupted", time.time(), flush=True)
            sys.exit(0)
        print("finished", flush=True)
        sys.exit(1)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "calling"
    time.sleep(1.0)
    sent = time.time()
    os.kill(p.pid, signal.SIGINT)
    line = p.stdout.readline().split()
    p.wait(timeout=30)
    assert line and line[0] == "interrupted", line
    latency = float(line[1]) - sent
    assert p.returncode == 0 and latency < 0.2, latency
