//! The master's Model Exchange calls on an [`Fmu`] made with fmi2ModelExchange, and a small
//! event-driven run ([`Fmu::run_me`]) for models without continuous states or with the
//! explicit Euler rule, enough for tests that compare an FMU's two interfaces.

use fmi_sys::fmi2::*;

use crate::master::{Fmu, OK};

/// The fmi2EventInfo of a discrete update.
pub type EventInfo = fmi2EventInfo;

/// Time events closer than this (relative to max(1, |t|)) to a sample time are the same
/// instant: masters compute both in their own arithmetic.
const SAME_INSTANT: f64 = 1e-12;

impl Fmu {
    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&self) -> fmi2Status {
        let api = self.api;
        // SAFETY: a live instance.
        unsafe { fmi!(api.fmi2EnterEventMode)(self.c) }
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&self) -> fmi2Status {
        let api = self.api;
        // SAFETY: a live instance.
        unsafe { fmi!(api.fmi2EnterContinuousTimeMode)(self.c) }
    }

    /// fmi2NewDiscreteStates: its status and the event info it wrote.
    pub fn new_discrete_states(&self) -> (fmi2Status, EventInfo) {
        let api = self.api;
        let mut info = EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: f64::NAN,
        };
        // SAFETY: a live instance and a struct to fill.
        let s = unsafe { fmi!(api.fmi2NewDiscreteStates)(self.c, &mut info) };
        (s, info)
    }

    /// fmi2CompletedIntegratorStep: its status and whether the FMU asks for an event.
    pub fn completed_integrator_step(&self) -> (fmi2Status, bool) {
        let api = self.api;
        let (mut enter, mut terminate) = (0, 0);
        // SAFETY: a live instance and two flags to fill.
        let s =
            unsafe { fmi!(api.fmi2CompletedIntegratorStep)(self.c, 1, &mut enter, &mut terminate) };
        (s, enter != 0)
    }

    /// fmi2SetTime.
    pub fn set_time(&self, t: f64) -> fmi2Status {
        let api = self.api;
        // SAFETY: a live instance.
        unsafe { fmi!(api.fmi2SetTime)(self.c, t) }
    }

    /// fmi2SetContinuousStates of `x`.
    pub fn set_continuous_states(&self, x: &[f64]) -> fmi2Status {
        let api = self.api;
        // SAFETY: an array of x.len() elements.
        unsafe { fmi!(api.fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }

    /// fmi2GetContinuousStates of `n` states: the status and the values.
    pub fn continuous_states(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let api = self.api;
        let mut x = vec![f64::NAN; n];
        // SAFETY: an array of n elements.
        let s = unsafe { fmi!(api.fmi2GetContinuousStates)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }

    /// fmi2GetDerivatives of `n` states: the status and the values.
    pub fn derivatives(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let api = self.api;
        let mut x = vec![f64::NAN; n];
        // SAFETY: an array of n elements.
        let s = unsafe { fmi!(api.fmi2GetDerivatives)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }

    /// fmi2GetEventIndicators of `n` indicators: the status and the values.
    pub fn event_indicators(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let api = self.api;
        let mut x = vec![f64::NAN; n];
        // SAFETY: an array of n elements.
        let s = unsafe { fmi!(api.fmi2GetEventIndicators)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }

    /// fmi2GetNominalsOfContinuousStates of `n` states: the status and the values.
    pub fn nominals(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let api = self.api;
        let mut x = vec![f64::NAN; n];
        // SAFETY: an array of n elements.
        let s = unsafe { fmi!(api.fmi2GetNominalsOfContinuousStates)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }

    /// fmi2GetDirectionalDerivative of `unknowns` along `seed` over `knowns` (one seed per
    /// known): the status and J·seed.
    ///
    /// # Panics
    /// If `seed` and `knowns` differ in length.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> (fmi2Status, Vec<f64>) {
        assert_eq!(knowns.len(), seed.len(), "one seed per known");
        let api = self.api;
        let mut out = vec![f64::NAN; unknowns.len()];
        // SAFETY: arrays of the lengths passed.
        let s = unsafe {
            fmi!(api.fmi2GetDirectionalDerivative)(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }

    /// The event iteration at the current time: fmi2NewDiscreteStates until no new update is
    /// needed (asserting fmi2OK); the next time event, if any.
    #[track_caller]
    pub fn event_iteration(&self) -> Option<f64> {
        for _ in 0..100 {
            let (s, info) = self.new_discrete_states();
            assert_eq!(s, OK, "fmi2NewDiscreteStates: {:?}", self.messages());
            if info.newDiscreteStatesNeeded == 0 {
                return (info.nextEventTimeDefined != 0).then_some(info.nextEventTime);
            }
        }
        panic!("the event iteration did not end in 100 updates")
    }

    /// Runs an initialised Model Exchange instance (in event mode, at t = 0) to `stop` with
    /// `n` continuous states, integrating them with explicit Euler of step `h` (exact for a
    /// model without states) and stopping at every time event; before each evaluation
    /// `inputs(t)` gives the Real inputs to set, as (vr, value) pairs. Returns the values of
    /// `outputs` at t = 0, h, 2h, … ≤ stop (read after the event iteration at an event).
    #[track_caller]
    pub fn run_me(
        &self,
        n: usize,
        stop: f64,
        h: f64,
        outputs: &[u32],
        inputs: &dyn Fn(f64) -> Vec<(u32, f64)>,
    ) -> Vec<Vec<f64>> {
        let set_inputs = |t: f64| {
            for (vr, x) in inputs(t) {
                assert_eq!(self.set_real(vr, x), OK, "vr {vr}: {:?}", self.messages());
            }
        };
        set_inputs(0.0);
        let mut next_event = self.event_iteration();
        assert_eq!(
            self.enter_continuous_time_mode(),
            OK,
            "{:?}",
            self.messages()
        );
        let mut rows = vec![self.get_reals(outputs)];
        let (s, mut x) = self.continuous_states(n);
        assert_eq!(s, OK, "fmi2GetContinuousStates: {:?}", self.messages());
        let mut t = 0.0;
        let mut k = 1usize;
        while (k as f64) * h <= stop * (1.0 + 1e-12) {
            let out_time = k as f64 * h;
            let same = |a: f64, b: f64| (a - b).abs() <= SAME_INSTANT * a.abs().max(1.0);
            let target = match next_event {
                Some(te) if te < out_time && !same(te, out_time) => te,
                _ => out_time,
            };
            let (s, dx) = self.derivatives(n);
            assert_eq!(s, OK, "fmi2GetDerivatives: {:?}", self.messages());
            for (xi, d) in x.iter_mut().zip(&dx) {
                *xi += (target - t) * d;
            }
            t = target;
            assert_eq!(self.set_time(t), OK, "{:?}", self.messages());
            set_inputs(t);
            assert_eq!(self.set_continuous_states(&x), OK, "{:?}", self.messages());
            let (s, step_event) = self.completed_integrator_step();
            assert_eq!(s, OK, "{:?}", self.messages());
            if step_event || next_event.is_some_and(|te| same(te, t) || te < t) {
                assert_eq!(self.enter_event_mode(), OK, "{:?}", self.messages());
                next_event = self.event_iteration();
                assert_eq!(
                    self.enter_continuous_time_mode(),
                    OK,
                    "{:?}",
                    self.messages()
                );
                let (s, xe) = self.continuous_states(n);
                assert_eq!(s, OK, "{:?}", self.messages());
                x = xe;
            }
            if same(t, out_time) {
                rows.push(self.get_reals(outputs));
                k += 1;
            }
        }
        rows
    }
}
