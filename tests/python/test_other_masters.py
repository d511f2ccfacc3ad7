"""FlexibleLinkPiezo.fmu through fmi-sim (rust-fmi's command-line simulator, installed from
crates.io with `cargo install fmi-sim --locked`) and through fmpy, fed the same input CSV: the
strain traces must agree within the cross-check tolerance.

The tolerance, |strain_fmi_sim - strain_fmpy| <= 1e-6 x max|strain_fmpy| at every communication
point: both masters run the same binary on the same input samples, so what is left is rounding.
The two masters compute their step sizes differently (fmi-sim always passes h = 0.001, fmpy
(n + 1) h - n h), and the FMU's exact propagator is a function of h's bits: this moves the strain
by ~1e-9 of its peak. Handling the inputs differently -- a sample one step late, as at an input
jump below -- moves it by ~1e-2 of the peak. 1e-6 sits in between, three decades from each.

The one known difference between the two: at an input jump exactly on a communication point,
fmi-sim applies the value before the jump (its co-simulation loop interpolates with
after_event = false), fmpy the value after it. The move below is continuous, so it does not
arise there; test_a_jump_on_a_communication_point_is_read_one_step_later_by_fmi_sim shows it.

Without fmi-sim on PATH (or in $CARGO_HOME/bin, ~/.cargo/bin by default) these tests skip and
say so, unless FLEXIBLE_LINK_PIEZO_REQUIRE_FMI_SIM=1 (set by scripts/test.sh), where they fail
instead.
"""

import os
import shutil
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.util import read_csv

from conftest import H, THETA_F, cycloidal_acceleration

STOP = 2.0  # s: the 0.5 s move, then free vibration
TOL = 1e-6  # of the peak
OUTPUTS = ["strain", "tip_deflection", "motor_angle", "motor_speed", "actuator_moment"]


def fmi_sim_path():
    found = shutil.which("fmi-sim")
    if found:
        return found
    # Where `cargo install` puts it when ~/.cargo/bin is not on PATH.
    cargo_home = Path(os.environ.get("CARGO_HOME", Path.home() / ".cargo"))
    installed = cargo_home / "bin" / "fmi-sim"
    return str(installed) if installed.is_file() else None


@pytest.fixture(scope="module")
def fmi_sim():
    path = fmi_sim_path()
    if path is None:
        message = (
            "fmi-sim is not installed (`cargo install fmi-sim --version 0.7.0 --locked`; "
            "scripts/test.sh installs it): the fmi-sim comparison did not run"
        )
        if os.environ.get("FLEXIBLE_LINK_PIEZO_REQUIRE_FMI_SIM") == "1":
            pytest.fail(message)
        pytest.skip(message)
    return path


def write_table(path, columns):
    """An input CSV by the cross-check rules: quoted names, time first, floats as repr() (so
    that fmi-sim, which infers column types, reads every column as Float64)."""
    names = list(columns)
    rows = zip(*(columns[n] for n in names))
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for row in rows:
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    return path


def run_fmi_sim(fmi_sim, fmu_file, input_csv, out_csv, stop=STOP, step=H, init_values=()):
    """fmi-sim co-simulation from 0 to `stop` with communication step `step`; returns the output
    table (time and every output) as fmpy reads CSV files."""
    cmd = [fmi_sim, "--model", str(fmu_file), "-i", str(input_csv), "-o", str(out_csv),
           "co-simulation", "-s", "0", "-f", repr(stop), "--output-interval", repr(step)]
    for name, value in init_values:
        cmd += ["--init-values", f"{name}={value}"]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{' '.join(cmd)} failed:\n{done.stdout}\n{done.stderr}"
    return read_csv(str(out_csv))


def run_fmpy(fmu_file, input_csv, stop=STOP, step=H, start_values=None):
    return fmpy.simulate_fmu(
        str(fmu_file),
        start_time=0.0,
        stop_time=stop,
        output_interval=step,
        input=read_csv(str(input_csv)),
        start_values=start_values or {},
        output=OUTPUTS,
    )


def difference_over_peak(a, b, name, rows=slice(None)):
    """max |a - b| / max |b| of column `name` over `rows`, the time axes checked equal first."""
    assert len(a) == len(b), (len(a), len(b))
    assert np.max(np.abs(a["time"] - b["time"])) < 1e-9
    peak = np.max(np.abs(b[name]))
    assert peak > 0, f"{name} is identically zero: nothing to compare"
    return np.max(np.abs(a[name][rows] - b[name][rows])) / peak


def move_table(tmp_path):
    t = np.round(np.arange(0.0, STOP + H / 2, H), 12)
    return write_table(tmp_path / "move_in.csv", {"time": t, "motor_acceleration": cycloidal_acceleration(t)})


@pytest.mark.parametrize("model", [1, 2])
def test_fmi_sim_agrees_with_fmpy_on_the_ninety_degree_move(fmi_sim, fmu_file, tmp_path, model):
    """The cycloidal move (continuous: zero acceleration at both ends) in Model I and Model II,
    the preset passed to both masters as a start value."""
    table = move_table(tmp_path)
    sim = run_fmi_sim(fmi_sim, fmu_file, table, tmp_path / "fmi_sim_out.csv", init_values=[("model", model)])
    ref = run_fmpy(fmu_file, table, start_values={"model": model})
    assert len(sim) == round(STOP / H) + 1
    figures = {n: difference_over_peak(sim, ref, n) for n in OUTPUTS if np.any(ref[n] != 0)}
    shown = {k: f"{v:.1e}" for k, v in figures.items()}
    print(f"Model {model}, fmi-sim vs fmpy, max |difference| / peak:", shown)
    assert figures["strain"] <= TOL
    for name, d in figures.items():
        assert d <= TOL, f"{name}: fmi-sim and fmpy differ by {d:.2e} of the peak"
    # The run is the move: the motor ends at rest near pi/2 in both.
    assert sim["motor_angle"][-1] == pytest.approx(THETA_F, abs=1e-4)
    assert np.max(np.abs(ref["strain"])) > 1e-5
    # The models differ (Model II adds the actuator's mass and stiffness): the preset was applied.
    if model == 1:
        other = run_fmpy(fmu_file, table, start_values={"model": 2})
        assert difference_over_peak(sim, other, "strain") > 100 * TOL


def test_a_jump_on_a_communication_point_is_read_one_step_later_by_fmi_sim(fmi_sim, fmu_file, tmp_path):
    """A 50 V step of actuator_voltage exactly at t = 1.0 s, a communication point (two rows at
    t = 1.0: 0 V, then 50 V). fmpy sets 50 V for the step from 1.0 s, fmi-sim sets 0 V (the value
    before the jump) and 50 V only from 1.001 s. So fmi-sim's run is fmpy's run of a table whose
    voltage rises from 0 V at 1.0 s to 50 V at 1.001 s: that is demonstrated here, and the
    difference from fmpy's reading of the jump is far beyond the tolerance."""
    stop = 1.5
    t = np.round(np.arange(0.0, stop + H / 2, H), 12)
    i = int(round(1.0 / H))
    v = np.where(t >= 1.0, 50.0, 0.0)
    jump = write_table(
        tmp_path / "jump_in.csv",
        {"time": np.insert(t, i, 1.0), "actuator_voltage": np.insert(v, i, 0.0)},
    )
    rise = np.where(t > 1.0, 50.0, 0.0)
    late = write_table(tmp_path / "late_in.csv", {"time": t, "actuator_voltage": rise})
    sim = run_fmi_sim(fmi_sim, fmu_file, jump, tmp_path / "fmi_sim_out.csv", stop=stop)
    fmpy_jump = run_fmpy(fmu_file, jump, stop=stop)
    fmpy_late = run_fmpy(fmu_file, late, stop=stop)

    # After the step from 1.0 s: fmpy's moment is d1 x 50 V, fmi-sim's still 0.
    k = i + 1  # the row at 1.001 s
    assert sim["time"][k] == pytest.approx(1.001) and fmpy_jump["time"][k] == pytest.approx(1.001)
    assert fmpy_jump["actuator_moment"][k] == pytest.approx(50 * 1e-3)
    assert sim["actuator_moment"][k] == 0.0
    assert sim["actuator_moment"][k + 1] == pytest.approx(50 * 1e-3)

    before = slice(0, k)  # up to 1.0 s both ran on 0 V
    assert difference_over_peak(sim, fmpy_jump, "strain", before) <= TOL
    d_jump = difference_over_peak(sim, fmpy_jump, "strain")
    d_late = difference_over_peak(sim, fmpy_late, "strain")
    print(f"voltage jump at 1.0 s: fmi-sim vs fmpy {d_jump:.2e} of the peak; "
          f"vs fmpy with the rise one step later {d_late:.2e}")
    assert d_jump > 100 * TOL
    assert d_late <= TOL
