//! One FMU instance: the glue's [`Context`], the model and the states it allocated. Nothing
//! here is shared between instances (no statics).

use std::sync::Arc;

use fmi_sys::fmi2::fmi2Component;

use crate::logger::{Category, Logger};
use crate::model::{Context, Model};
use crate::outcome::{refuse, Failure, Outcome};
use crate::phase::Phase;
use crate::state::{Registry, Snapshot, StateBox};

/// How far a master's `currentCommunicationPoint` may be from the FMU's time, relative to
/// max(1, |t|): masters compute t(n+1) in their own arithmetic.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// What an `fmi2Component` points to. `repr(C)` puts the magic first whatever `M` is, so a
/// pointer to another FMU's instance is told apart too.
#[repr(C)]
pub struct Instance<M: Model> {
    magic: u64,
    /// The glue's part: logger, phase, times.
    pub ctx: Context,
    /// The model.
    pub model: M,
    /// FMU states this instance allocated and the master has not freed yet.
    pub(crate) states: Arc<Registry>,
}

/// The handle tag of `M`'s instances: its state magic's first four bytes, then `INST`.
fn instance_tag<M: Model>() -> u64 {
    let m = M::STATE_MAGIC;
    u64::from_be_bytes([m[0], m[1], m[2], m[3], b'I', b'N', b'S', b'T'])
}

impl<M: Model> Instance<M> {
    /// A freshly instantiated instance.
    pub fn new(logger: Logger) -> Self {
        Instance {
            magic: instance_tag::<M>(),
            ctx: Context::new(logger),
            model: M::default(),
            states: Arc::default(),
        }
    }

    /// The instance behind `c`, if `c` is one of `M`'s (the magic tells it from a stray
    /// pointer).
    ///
    /// # Safety
    /// `c` must be null or point to readable memory at least a `u64` long.
    pub(crate) unsafe fn from_component<'a>(c: fmi2Component) -> Option<&'a mut Self> {
        let magic = c.cast::<u64>().as_ref()?;
        if *magic != instance_tag::<M>() {
            return None;
        }
        c.cast::<Self>().as_mut()
    }

    /// Frees the instance behind `c` and every state it allocated that is still live.
    ///
    /// # Safety
    /// `c` must come from [`Instance::from_component`] and not be used afterwards.
    pub(crate) unsafe fn free(c: fmi2Component) {
        let p = c.cast::<Self>();
        // A second free of the same pointer is then ignored, not UB-prone.
        (*p).magic = 0;
        StateBox::<M>::free_all(&(*p).states);
        drop(Box::from_raw(p));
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

    /// fmi2ExitInitializationMode. The model's refusal (parameters it cannot start from, all
    /// of them named) leaves the instance in initialization mode, so the master can set other
    /// values and call again, or free it; the model's failure puts it in `Error` (the guard's
    /// handling of a [`Failure::Failed`]).
    pub fn exit_initialization_mode(&mut self) -> Outcome {
        match self.model.exit_initialization(&self.ctx) {
            Ok(()) => {
                self.set_phase(Phase::StepComplete);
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

    /// Puts the instance in the state `s` (also from `Error`); unchanged if the model refuses.
    pub fn restore(&mut self, s: &Snapshot<M::Snapshot>) -> Outcome {
        self.model.restore(&self.ctx, s)?;
        self.ctx.time = s.time;
        self.ctx.start_time = s.start_time;
        self.ctx.stop_time = s.stop_time;
        self.set_phase(s.phase);
        Ok(())
    }
}
