"""Fixtures for the fmpy-driven tests of FlexibleLinkPiezo.fmu.

The FMU is target/fmu/FlexibleLinkPiezo.fmu (or $FLEXIBLE_LINK_PIEZO_FMU); scripts/test.sh packs
it with `cargo fmu build` before pytest runs, and the fixture packs it itself if it is missing.
"""

import os
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

from flexlink_piezo import fmilog
from flexlink_piezo.moves import CycloidalMove

REPO = Path(__file__).resolve().parents[2]

# The closed-loop scenario of the paper: P control E = (Kp / d1) * strain at 1 kHz.
KP = 600.0  # N.m per unit strain
D1 = 1e-3  # N.m/V, the FMU's default piezo_constant
H = 1e-3  # s
MOVE_TIME = 0.5  # s
THETA_F = np.pi / 2


#: The tests' move: the package's one cycloid (flexlink_piezo.moves, itself tested against the
#: motion crate's in test_moves.py).
CYCLOID = CycloidalMove(THETA_F, MOVE_TIME)


def cycloidal_acceleration(t):
    """theta''(t) of the cycloidal quarter turn in MOVE_TIME, at one time or an array of them."""
    return CYCLOID.accelerations(np.asarray(t, dtype=float))


def cycloidal_speed(t):
    """theta'(t) of the same move."""
    return CYCLOID.speeds(np.asarray(t, dtype=float))


def _target_dir():
    d = os.environ.get("CARGO_TARGET_DIR")
    if d:
        return Path(d) if Path(d).is_absolute() else REPO / d
    return REPO / "target"


@pytest.fixture(scope="session")
def fmu_file():
    given = os.environ.get("FLEXIBLE_LINK_PIEZO_FMU")
    if given:
        return Path(given)
    path = _target_dir() / "fmu" / "FlexibleLinkPiezo.fmu"
    if not path.is_file():
        subprocess.run(["cargo", "fmu", "build"], cwd=REPO, check=True)
    assert path.is_file(), f"{path} was not written by `cargo fmu build`"
    return path


@pytest.fixture(scope="session")
def unzipdir(fmu_file, tmp_path_factory):
    return fmpy.extract(str(fmu_file), unzipdir=str(tmp_path_factory.mktemp("fmu")))


@pytest.fixture(scope="session")
def md(fmu_file):
    return fmpy.read_model_description(str(fmu_file))


@pytest.fixture(scope="session")
def vr(md):
    """Value reference of each variable name, from the packed description."""
    return {v.name: v.valueReference for v in md.modelVariables}


class Slave:
    """An FMU2Slave with its own logger, which keeps every message the FMU sends."""

    def __init__(self, unzipdir, md, guid=None, name="instance", logging_on=False):
        self.messages = []

        def log(_env, _instance, status, category, message):
            text = lambda b: b.decode("utf-8", "replace") if b else ""
            self.messages.append((status, text(category), text(message)))

        # Kept as an attribute: ctypes callbacks must outlive the instance. Through the
        # package's fmilog, never a proxy of its own: fmpy's proxy is process-wide, and one
        # registered per Slave would dangle once the Slave is collected (see fmilog).
        self._callbacks = fmilog.callbacks(log)

        self.fmu = FMU2Slave(
            guid=md.guid if guid is None else guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        try:
            self.fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        except Exception:
            self.fmu.freeLibrary()
            raise
        self.free = False

    def log_text(self):
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.messages)

    def error_lines(self):
        """Messages logged with status fmi2Error or fmi2Fatal."""
        return [m for s, _, m in self.messages if s >= 3]

    def init(self, start_values=None, vr=None, stop_time=None):
        """setupExperiment, enterInitializationMode, the start values, exitInitializationMode."""
        f = self.fmu
        f.setupExperiment(startTime=0.0, stopTime=stop_time)
        f.enterInitializationMode()
        for name, value in (start_values or {}).items():
            set_value(f, vr, name, value)
        f.exitInitializationMode()

    def close(self):
        if not self.free:
            self.free = True
            self.fmu.freeInstance()


def set_value(fmu, vr, name, value):
    if isinstance(value, bool):
        fmu.setBoolean([vr[name]], [value])
    elif isinstance(value, int):
        fmu.setInteger([vr[name]], [value])
    else:
        fmu.setReal([vr[name]], [float(value)])


@pytest.fixture
def slave(unzipdir, md):
    """A factory of logged instances; frees every one at the end of the test."""
    made = []

    def make(**kwargs):
        s = Slave(unzipdir, md, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        s.close()
