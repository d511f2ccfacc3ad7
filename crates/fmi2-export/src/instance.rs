//! One FMU instance: the glue's [`Context`], the model and the states it allocated, and its
//! handle in the process-wide table of live instances ([`crate::handles`]). Nothing of an
//! instance is shared with another but that table.

use std::sync::Arc;

use fmi_sys::fmi2::fmi2Component;

use crate::handles::{self, Kind, Refused, INSTANCES};
use crate::logger::{Category, Logger};
use crate::model::{Context, Model};
use crate::outcome::{refuse, Failure, Outcome};
use crate::phase::{Interface, Phase};
use crate::state::{Registry, Snapshot, StateBox};
use crate::stray;

/// How far a master's `currentCommunicationPoint` may be from the FMU's time, relative to
/// max(1, |t|): masters compute t(n+1) in their own arithmetic.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// What an `fmi2Component` stands for. The component is a handle of [`INSTANCES`], never the
/// address of this struct, so nothing is read through a component the glue did not hand out.
pub struct Instance<M: Model> {
    /// The glue's part: logger, phase, times.
    pub ctx: Context,
    /// The model.
    pub model: M,
    /// FMU states this instance allocated and the master has not freed yet.
    pub(crate) states: Arc<Registry>,
}

impl<M: Model> Instance<M> {
    /// A freshly instantiated instance of `interface`.
    pub fn new(logger: Logger, interface: Interface) -> Self {
        Instance {
            ctx: Context::new(logger, interface),
            model: M::default(),
            states: Arc::default(),
        }
    }

    /// The tag of `M`'s components.
    pub(crate) fn tag() -> u16 {
        // Computed at compile time: this is on every call's path.
        const { handles::tag(M::GUID, Kind::Instance) }
    }

    /// Hands the instance to the table of live instances: its component, or None (the
    /// instance dropped) if the table is full. `fallback` (a copy of the instance's logger)
    /// carries messages about components that are no live instance ([`crate::stray`]).
    pub(crate) fn register(self, fallback: Logger) -> Option<fmi2Component> {
        let p = Box::into_raw(Box::new(self));
        match INSTANCES.insert(Self::tag(), p.cast()) {
            Some(h) => {
                stray::register(h, fallback);
                Some(h as fmi2Component)
            }
            None => {
                // SAFETY: `p` was never handed out.
                let inst = unsafe { Box::from_raw(p) };
                inst.log(
                    Category::Error,
                    "fmi2Instantiate: too many live instances in this process",
                );
                None
            }
        }
    }

    /// The live instance behind `c`, looked up without reading through `c`.
    ///
    /// # Safety
    /// No other thread uses the same instance meanwhile (the standard's rule for masters).
    pub(crate) unsafe fn from_component<'a>(c: fmi2Component) -> Result<&'a mut Self, Refused> {
        let p = INSTANCES.get(Self::tag(), c as usize)?;
        // SAFETY: a live instance handle of `M`'s tag stands for a `Box<Instance<M>>`.
        Ok(&mut *p.cast::<Self>())
    }

    /// Frees the instance behind `c` and every state it allocated that is still live; a
    /// second free of the same component is refused, not a double free.
    ///
    /// # Safety
    /// `c`'s instance is not in use on another thread.
    pub(crate) unsafe fn free(c: fmi2Component) -> Result<(), Refused> {
        let p = INSTANCES.remove(Self::tag(), c as usize)?;
        stray::unregister(c as usize);
        // SAFETY: the table gave the object up: nobody else can reach it.
        let inst = Box::from_raw(p.cast::<Self>());
        StateBox::<M>::free_all(&inst.states);
        drop(inst);
        Ok(())
    }

    /// Logs `message` about the component `c`, which is no live instance: through the logger
    /// of a live instance of the same FMU, else to standard error ([`crate::stray`]).
    pub(crate) fn log_stray(function: &str, c: fmi2Component, why: Refused) {
        let what = match why {
            _ if c.is_null() => "is NULL".to_string(),
            Refused::Freed => format!("{:#x} was freed by fmi2FreeInstance", c as usize),
            Refused::Foreign => format!(
                "{:#x} is not an instance of this FMU (fmi2Instantiate never returned it)",
                c as usize
            ),
        };
        let message = format!("{function}: component {what}; the call is refused");
        let tag = Self::tag();
        stray::log(M::MODEL_IDENTIFIER, |h| INSTANCES.is_live(tag, h), &message);
    }

    /// Logs `message` under `category`.
    pub fn log(&self, category: Category, message: &str) {
        self.ctx.log(category, message);
    }

    /// Moves the state machine, logging the change under `logEvents`.
    pub fn set_phase(&mut self, phase: Phase) {
        self.ctx.set_phase(phase);
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        if !start.is_finite() {
            return refuse(format!("startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return refuse(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start}"
                ));
            }
        }
        self.ctx.start_time = start;
        self.ctx.stop_time = stop;
        self.ctx.time = start;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.ctx.time = self.ctx.start_time;
        self.set_phase(Phase::InitializationMode);
        Ok(())
    }

    /// fmi2ExitInitializationMode, to `StepComplete` (Co-Simulation) or `EventMode` (Model
    /// Exchange, where the master then makes the initial event iteration). The model's refusal (parameters it cannot start from, all
    /// of them named) leaves the instance in initialization mode, so the master can set other
    /// values and call again, or free it; the model's failure puts it in `Error` (the guard's
    /// handling of a [`Failure::Failed`]).
    pub fn exit_initialization_mode(&mut self) -> Outcome {
        match self.model.exit_initialization(&self.ctx) {
            Ok(()) => {
                self.set_phase(match self.ctx.interface {
                    Interface::CoSimulation => Phase::StepComplete,
                    Interface::ModelExchange => Phase::EventMode,
                });
                Ok(())
            }
            // Values the master can still change: the phase stays InitializationMode.
            Err(refusal @ Failure::Refused(_)) => Err(refusal),
            // The model cannot go on from here: the guard puts the instance in Error.
            Err(failure @ Failure::Failed(_)) => Err(failure),
        }
    }

    /// fmi2DoStep: checks the step against the FMU's time and the stop time, then steps.
    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        if !(h.is_finite() && h > 0.0) {
            return refuse(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ));
        }
        let time = self.ctx.time;
        let tol = TIME_TOLERANCE * time.abs().max(1.0);
        if !(t.is_finite() && (t - time).abs() <= tol) {
            return refuse(format!(
                "currentCommunicationPoint = {t} disagrees with the FMU's time {time} \
                 (tolerance {tol:e})"
            ));
        }
        if let Some(stop) = self.ctx.stop_time {
            if t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return refuse(format!(
                    "a step to {} goes beyond stopTime = {stop} set in fmi2SetupExperiment",
                    t + h
                ));
            }
        }
        self.model.do_step(&self.ctx, t, h)?;
        // Time from the master's communication point, never accumulated by repeated addition.
        self.ctx.time = t + h;
        Ok(())
    }

    /// fmi2Reset: back to the state after fmi2Instantiate. The logging settings are kept
    /// (they are the master's, not the model's).
    pub fn reset(&mut self) {
        self.model.reset(&self.ctx);
        self.ctx.time = 0.0;
        self.ctx.start_time = 0.0;
        self.ctx.stop_time = None;
        self.set_phase(Phase::Instantiated);
    }

    /// The instance's state now (refused in Error and Fatal).
    pub fn capture(&self) -> Outcome<Snapshot<M::Snapshot>> {
        if matches!(self.ctx.phase, Phase::Error | Phase::Fatal) {
            return refuse("an instance in the error state has no state worth saving");
        }
        Ok(Snapshot {
            phase: self.ctx.phase,
            time: self.ctx.time,
            start_time: self.ctx.start_time,
            stop_time: self.ctx.stop_time,
            model: self.model.snapshot(&self.ctx),
        })
    }

    /// Puts the instance in the state `s` (also from `Error`); unchanged if the model refuses
    /// or if `s` was taken in a state of the other interface.
    pub fn restore(&mut self, s: &Snapshot<M::Snapshot>) -> Outcome {
        if let Some(other) = s.phase.interface().filter(|&i| i != self.ctx.interface) {
            return refuse(format!(
                "the state was taken in {:?}, a state of a {other:?} instance; this instance \
                 was made for {:?}",
                s.phase, self.ctx.interface
            ));
        }
        self.model.restore(&self.ctx, s)?;
        self.ctx.time = s.time;
        self.ctx.start_time = s.start_time;
        self.ctx.stop_time = s.stop_time;
        self.set_phase(s.phase);
        Ok(())
    }
}
