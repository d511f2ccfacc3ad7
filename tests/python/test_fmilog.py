"""flexlink_piezo.fmilog: FMU messages reach the logger of the instance that sent them, and an
instance made with fmpy's default callbacks still logs after instances with their own logger
were freed and after `fmpy.simulate_fmu(logger=…)` (fmpy's message proxy is process-wide: a
per-instance callback registered there leaves it pointing at freed memory, and the next
message crashes the process)."""

import subprocess
import sys

import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import REPO, _target_dir
from flexlink_piezo import fmilog

# Run in a child process: what this guards against is a segmentation fault, which would
# end the whole pytest run instead of failing one test.
CHILD = r"""
import gc, sys
import fmpy
from fmpy.fmi2 import FMU2Slave
import flexlink_piezo as fl
from flexlink_piezo import fmilog

plant_fmu, controller_fmu, tmp = sys.argv[1:4]
for _ in range(3):  # instances with a logger of their own, made and collected
    plant = fl.Plant(plant_fmu)
    with plant.instance("plant") as inst:
        pass
    plant.close()
    del inst, plant
    gc.collect()
fmpy.simulate_fmu(controller_fmu, stop_time=0.01, logger=lambda *message: None)
gc.collect()
if "--no-repoint" not in sys.argv:
    fmilog.repoint_fmpy_proxy()  # simulate_fmu left the proxy on its freed logger
md = fmpy.read_model_description(controller_fmu)
unzipdir = fmpy.extract(controller_fmu, unzipdir=tmp)
fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName="c")
fmu.instantiate()  # fmpy's default callbacks
try:
    fmu.terminate()  # refused before initialisation: the FMU logs an error
except Exception as e:
    print("raised:", e, flush=True)
fmu.freeInstance()
"""


def test_fmpy_s_default_logger_works_after_own_loggers_were_freed(tmp_path):
    fmus = _target_dir() / "fmu"
    done = subprocess.run(
        [sys.executable, "-X", "faulthandler", "-c", CHILD, str(fmus / "FlexibleLinkPiezo.fmu"),
         str(fmus / "FlexibleLinkController.fmu"), str(tmp_path)],
        cwd=REPO, capture_output=True, text=True, timeout=120,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    # fmpy's printer got the message: it was neither lost nor sent to a freed callback.
    assert "fmi2Terminate: not allowed in state Instantiated" in done.stdout, done.stdout


def test_each_instance_s_logger_gets_its_own_messages(unzipdir, md):
    """Two live instances, each refusing fmi2Terminate once: each logger gets one message,
    sent under its own instance's name."""
    got = {"a": [], "b": []}
    fmus = {}
    keep = {}
    try:
        for name in got:
            keep[name] = fmilog.callbacks(
                lambda _env, instance, status, _cat, message, name=name:
                got[name].append((instance.decode(), status, message.decode())))
            fmus[name] = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                                   modelIdentifier=md.coSimulation.modelIdentifier,
                                   instanceName=name)
            fmus[name].instantiate(callbacks=keep[name])
        for fmu in fmus.values():
            with pytest.raises(Exception):
                fmu.terminate()  # refused: the instance is not initialised
    finally:
        for fmu in fmus.values():
            fmu.freeInstance()
    for name, messages in got.items():
        assert [(i, s) for i, s, _ in messages] == [(name, 3)], messages  # 3: fmi2Error
        assert "fmi2Terminate" in messages[0][2]
