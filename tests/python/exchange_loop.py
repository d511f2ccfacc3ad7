"""MotionProfile -> plant, both in Model Exchange, in one integrator: what fmpy's `simulate_fmu`
cannot do (it runs one FMU), written out with fmpy's own pieces (FMU2Model, its CVode wrapper
and its event loop's order of calls), beside the same two FMUs connected in Co-Simulation.

The system's continuous states are the plant's alone (the profile has none: θ, θ̇ and θ̈ are
closed forms of time). At every right-hand-side evaluation the profile's θ̈ at the solver's
time is set as the plant's `motor_acceleration` before the plant's derivatives are read, so
the connection holds at every instant the integrator looks at; the profile's corners are its
time events (fmi2NewDiscreteStates' nextEventTime), where the loop stops the integrator, lets
both FMUs update, passes the value after the jump and restarts CVode.
"""

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.sundials import CVodeSolver

from flexlink_piezo import fmilog


class Instance:
    """One instance of a packed FMU (Model Exchange or Co-Simulation) with its own logger,
    kept alive as long as the instance (ctypes callbacks must outlive it), and its value
    references by name."""

    def __init__(self, path, kind, name, tmp_dir):
        md = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.nx = md.numberOfContinuousStates
        self.messages = []

        def log(_env, _instance, status, _category, message):
            self.messages.append((status, message.decode("utf-8", "replace")))

        # fmpy's message proxy is process-wide: registered through fmilog only (see there).
        self._callbacks = fmilog.callbacks(log)
        unzipped = fmpy.extract(str(path), str(tmp_dir / f"{name}-{kind}"))
        cls = FMU2Model if kind == "me" else FMU2Slave
        identifier = (md.modelExchange if kind == "me" else md.coSimulation).modelIdentifier
        self.fmu = cls(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=identifier,
                       instanceName=name)
        self.fmu.instantiate(callbacks=self._callbacks)

    def real(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def reals(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set_real(self, name, value):
        self.fmu.setReal([self.vr[name]], [float(value)])

    def initialize(self, start_values, stop):
        f = self.fmu
        f.setupExperiment(startTime=0.0, stopTime=stop)
        f.enterInitializationMode()
        for name, value in start_values.items():
            if isinstance(value, int):
                f.setInteger([self.vr[name]], [value])
            else:
                f.setReal([self.vr[name]], [float(value)])
        f.exitInitializationMode()

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def _settle(instance):
    """fmi2NewDiscreteStates until the FMU needs no more: its next time event, or None."""
    while True:
        needed, terminate, _, _, defined, next_time = instance.fmu.newDiscreteStates()
        assert not terminate, "the FMU asked to terminate"
        if not needed:
            return next_time if defined else None


class _NoInput:
    """fmpy's CVode wrapper applies its input table in the root function; the loop's one
    input is the connection, set in the right-hand side."""

    def apply(self, *_args, **_kwargs):
        pass


def model_exchange_loop(profile_path, plant_path, tmp_dir, stop, h, outputs, tolerance=1e-9,
                        plant_values=None):
    """Both FMUs in Model Exchange under fmpy's CVode (BDF, the plant's nominals times
    `tolerance` as the absolute tolerances, as `simulate_fmu` sets them), sampled every `h`.
    Returns (times, {output: values}, the time events the loop stopped at, the number of
    fmi2GetDerivatives calls)."""
    profile = Instance(profile_path, "me", "profile", tmp_dir)
    plant = Instance(plant_path, "me", "plant", tmp_dir)
    try:
        profile.initialize({}, stop)
        plant.initialize(plant_values or {}, stop)
        next_event = _settle(profile)
        plant.set_real("motor_acceleration", profile.real("motor_acceleration"))
        _settle(plant)
        for f in (profile, plant):
            f.fmu.enterContinuousTimeMode()
        calls = [0]

        def set_time(t):
            profile.fmu.setTime(t)
            plant.fmu.setTime(t)

        def derivatives(dx, nx):
            calls[0] += 1
            plant.set_real("motor_acceleration", profile.real("motor_acceleration"))
            return plant.fmu.getDerivatives(dx, nx)

        solver = CVodeSolver(
            nx=plant.nx, nz=0, get_x=plant.fmu.getContinuousStates,
            set_x=plant.fmu.setContinuousStates, get_dx=derivatives,
            get_z=plant.fmu.getEventIndicators,
            get_nominals=plant.fmu.getNominalsOfContinuousStates, set_time=set_time,
            input=_NoInput(), startTime=0.0, maxStep=stop / 50.0, relativeTolerance=tolerance)
        n = int(round(stop / h))
        times = np.arange(n + 1) * h
        rows = [plant.reals(outputs)]
        events = []
        t = 0.0
        for k in range(1, n + 1):
            while True:
                target = times[k]
                # An event within rounding of a sample is that sample's (as fmpy's isclose).
                event = next_event is not None and next_event <= target + 1e-12
                _, _, t = solver.step(t, next_event if event else target)
                set_time(t)
                plant.set_real("motor_acceleration", profile.real("motor_acceleration"))
                if not event:
                    break
                events.append(t)
                for f in (profile, plant):
                    f.fmu.enterEventMode()
                next_event = _settle(profile)
                # The value after the jump (the profile's once its update is done, in event
                # mode and in continuous-time mode alike), set before the plant's update.
                plant.set_real("motor_acceleration", profile.real("motor_acceleration"))
                _settle(plant)
                for f in (profile, plant):
                    f.fmu.enterContinuousTimeMode()
                solver.reset(t)
                if t >= target - 1e-12:
                    break
            for f in (profile, plant):
                f.fmu.completedIntegratorStep()
            rows.append(plant.reals(outputs))
        del solver
        traces = dict(zip(outputs, np.array(rows).T))
        return times, traces, events, calls[0]
    finally:
        profile.close()
        plant.close()


def co_simulation_loop(profile_path, plant_path, tmp_dir, stop, h, outputs, plant_values=None):
    """The same two FMUs in Co-Simulation at the fixed step `h`: the profile's mean θ̈ over
    each step (its Co-Simulation output) set as the plant's input, then both stepped. Returns
    (times, {output: values})."""
    profile = Instance(profile_path, "cs", "profile", tmp_dir)
    plant = Instance(plant_path, "cs", "plant", tmp_dir)
    try:
        profile.initialize({"communication_step": h}, stop)
        plant.initialize(plant_values or {}, stop)
        n = int(round(stop / h))
        times = np.arange(n + 1) * h
        rows = [plant.reals(outputs)]
        for k in range(n):
            plant.set_real("motor_acceleration", profile.real("motor_acceleration"))
            for f in (profile, plant):
                f.fmu.doStep(currentCommunicationPoint=times[k], communicationStepSize=h)
            rows.append(plant.reals(outputs))
        return times, dict(zip(outputs, np.array(rows).T))
    finally:
        profile.close()
        plant.close()
