"""Every FMU's FMI 3.0 archive through rust-fmi's fmi-sim 0.7.0, against the FMI 2.0 archive
through the same fmi-sim: Co-Simulation on the default experiment for each, and Model Exchange
where the description declares it.

fmi-sim 0.7.0 reads FMI 3.0 descriptions with fmi-schema 0.8.0, whose `<BaseUnit>` knows the
ampere and kelvin exponents as `a` and `k` where the FMI 3.0 standard writes `A` and `K`, and
refuses an unknown attribute: an archive with a unit of the ampere (the volt, N.m/V: the plant
and the controller) fails at load with `unknown field "A" in element "BaseUnit"`. That is
fmi-sim's bug, not the archive's (fmpy validates it), and the archives keep their units. For
those archives the test asserts that very error, so that it fails, and says so, once fmi-sim
reads them. Which archives are which is read from each archive's own description (only the
plant is named, as one that needs the ampere).

The truth of a run is the FMI 2.0 run: both archives carry one library, so the numbers may
differ only where fmi-sim drives the two versions differently. Its FMI 3.0 Co-Simulation loop
steps by `start + (n + 1) h - t` where its FMI 2.0 loop passes `h` itself, which moves the
results by rounding (measured: 2.5e-14 of the peak for the motion profile's acceleration, its
mean over the step; 8e-19 for the servo's torque): 1e-9 of the peak allows that and no more
(an input sample one step late moves them by ~1e-2).
Its Model Exchange loop is the same for both versions, so those runs must agree bit for bit.

Without fmi-sim these tests skip and say so (test_other_masters.py's fixture, which fails
instead when FLEXIBLE_LINK_PIEZO_REQUIRE_FMI_SIM=1).
"""

import os
import re
import subprocess
import zipfile

import fmpy
import numpy as np
import pytest

from test_every_fmu import MODELS, experiment, inputs_table
from test_fmi3 import archives  # noqa: F401 (a fixture)
from test_fmi_sim_model_exchange import run_model_exchange
from test_other_masters import fmi_sim, run_fmi_sim, write_table  # noqa: F401 (fmi_sim: a fixture)

TOL = 1e-9  # of the peak, Co-Simulation (see above)
UPSTREAM_ERROR = re.compile(r'unknown field "([AK])" in element "BaseUnit"')


def upstream_bug(fmi3):
    """The FMI 3.0 BaseUnit exponent fmi-schema 0.8.0 refuses (`A` or `K`) that the archive's
    description uses, or None."""
    with zipfile.ZipFile(fmi3) as z:
        xml = z.read("modelDescription.xml").decode()
    found = re.findall(r"<BaseUnit\b[^>]*\s([AK])=", xml)
    return found[0] if found else None


def compare(sim2, sim3, outputs, tol, what):
    assert len(sim3) == len(sim2), what
    assert np.array_equal(sim3["time"], sim2["time"]), what
    worst = {}
    for name in outputs:
        peak = np.max(np.abs(sim2[name]))
        d = np.max(np.abs(sim3[name] - sim2[name]))
        worst[name] = d / peak if peak > 0 else d
        assert worst[name] <= tol, f"{what}: {name} differs by {worst[name]:.2e} of the peak"
    print(what, "max |FMI 3.0 - FMI 2.0| / peak:", {k: f"{v:.1e}" for k, v in worst.items()})


def test_some_fmi3_archive_runs_in_fmi_sim_and_the_refused_ones_need_the_ampere(archives):
    runnable = [m for m, (_, p3) in archives.items() if upstream_bug(p3) is None]
    assert runnable, "no FMI 3.0 archive is free of A and K: nothing would be compared"
    assert upstream_bug(archives["FlexibleLinkPiezo"][1]) == "A"  # the volt of its actuator


@pytest.mark.parametrize("model", MODELS)
def test_fmi_sim_runs_the_fmi3_archive_as_the_fmi2_one(fmi_sim, archives, model, tmp_path):
    fmi2, fmi3 = archives[model]
    md = fmpy.read_model_description(str(fmi2))
    start, stop, step = experiment(md)
    t = np.round(np.arange(start, stop + step / 2, step), 12)
    table = write_table(tmp_path / "in.csv", inputs_table(md, t))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    exponent = upstream_bug(fmi3)
    if exponent is not None:
        for interface in ["co-simulation", "model-exchange"]:
            cmd = [fmi_sim, "--model", str(fmi3), "-i", str(table), "-o",
                   str(tmp_path / "out.csv"), interface, "-s", "0", "-f", repr(stop)]
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=300,
                                  env=dict(os.environ, RUST_BACKTRACE="0",
                                           RUST_LIB_BACKTRACE="0"))
            message = done.stdout + done.stderr
            assert done.returncode != 0, (
                f"fmi-sim now loads {fmi3} (BaseUnit {exponent}=): compare its run with the "
                f"FMI 2.0 archive's instead of expecting the upstream error"
            )
            assert UPSTREAM_ERROR.search(message), f"{model}: another failure:\n{message}"
        return
    sim2 = run_fmi_sim(fmi_sim, fmi2, table, tmp_path / "cs2.csv", stop=stop, step=step)
    sim3 = run_fmi_sim(fmi_sim, fmi3, table, tmp_path / "cs3.csv", stop=stop, step=step)
    assert len(sim2) == round((stop - start) / step) + 1
    assert any(np.any(sim2[n] != sim2[n][0]) for n in outputs), f"{model}: no output moved"
    compare(sim2, sim3, outputs, TOL, f"{model} Co-Simulation")
    if md.modelExchange is not None:
        me2, me3 = (
            run_model_exchange(fmi_sim, p, tmp_path / f"me{k}.csv", stop, step, table)
            for k, p in [(2, fmi2), (3, fmi3)]
        )
        compare(me2, me3, outputs, 0.0, f"{model} Model Exchange")
