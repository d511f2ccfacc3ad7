//! How the master carries out one [`Op`].

use std::ffi::{c_char, CString};
use std::ptr::null_mut;

use flexible_link_piezo::*;
use fmi_sys::fmi2::*;

use super::master::Master;
use super::op::*;

impl Master {
    /// Carries out `op`, checking every call. An operation other than [`Op::Instantiate`] on
    /// an empty slot first makes a valid instance there, as a master would.
    pub fn run(&mut self, op: &Op) {
        let slot = op_slot(op);
        if !matches!(op, Op::Instantiate { .. }) && !self.is_live(slot) {
            self.instantiate_valid(slot);
        }
        match op {
            Op::Instantiate {
                arguments,
                resources,
                logging_on,
                ..
            } => {
                self.instantiate(slot, *arguments, *resources, *logging_on);
            }
            Op::FreeInstance { leave_states, .. } => {
                self.free_instance_leaving_states(slot, *leave_states)
            }
            Op::SetupExperiment {
                tolerance,
                start,
                stop_defined,
                stop,
                ..
            } => {
                let (tol, start, stop) = (tolerance.value(), start.value(), stop.value());
                let defined = *stop_defined as fmi2Boolean;
                let status = self.call(slot, "fmi2SetupExperiment", |c| unsafe {
                    fmi2SetupExperiment(c, 1, tol, start, defined, stop)
                });
                if status == Some(fmi2Status_fmi2OK) {
                    self.slots[slot].as_mut().expect("live").time = start;
                }
            }
            Op::EnterInitializationMode(_) => {
                self.call(slot, "fmi2EnterInitializationMode", |c| unsafe {
                    fmi2EnterInitializationMode(c)
                });
            }
            Op::ExitInitializationMode(_) => {
                self.call(slot, "fmi2ExitInitializationMode", |c| unsafe {
                    fmi2ExitInitializationMode(c)
                });
            }
            Op::SetReal(_, pairs) => {
                let vrs: Vec<u32> = pairs.iter().map(|p| p.0.value()).collect();
                let xs: Vec<f64> = pairs.iter().map(|p| p.1.value()).collect();
                self.call(slot, "fmi2SetReal", |c| unsafe {
                    fmi2SetReal(c, vrs.as_ptr(), vrs.len(), xs.as_ptr())
                });
            }
            Op::GetReal(_, vrs) => {
                let vrs: Vec<u32> = vrs.iter().map(|r| r.value()).collect();
                self.get_reals(slot, &vrs);
            }
            Op::SetInteger(_, pairs) => {
                let vrs: Vec<u32> = pairs.iter().map(|p| p.0.value()).collect();
                let xs: Vec<i32> = pairs.iter().map(|p| p.1.value()).collect();
                self.call(slot, "fmi2SetInteger", |c| unsafe {
                    fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), xs.as_ptr())
                });
            }
            Op::GetInteger(_, r) => {
                let (r, mut x) = (r.value(), 0);
                self.call(slot, "fmi2GetInteger", |c| unsafe {
                    fmi2GetInteger(c, &r, 1, &mut x)
                });
            }
            Op::SetBoolean(_, r, b) => {
                let r = r.value();
                self.call(slot, "fmi2SetBoolean", |c| unsafe {
                    fmi2SetBoolean(c, &r, 1, b)
                });
            }
            Op::GetBoolean(_, r) => {
                let (r, mut b) = (r.value(), 0);
                self.call(slot, "fmi2GetBoolean", |c| unsafe {
                    fmi2GetBoolean(c, &r, 1, &mut b)
                });
            }
            Op::DoStep {
                at,
                h,
                no_set_prior,
                ..
            } => {
                let h = h.value();
                let t = match at {
                    StepPoint::Now => self.current_time(slot),
                    StepPoint::JustAfter => self.current_time(slot) + 1e-12,
                    StepPoint::OneSecondLater => self.current_time(slot) + 1.0,
                    StepPoint::At(t) => t.value(),
                };
                let no_prior = *no_set_prior as fmi2Boolean;
                let status = self.call(slot, "fmi2DoStep", |c| unsafe {
                    fmi2DoStep(c, t, h, no_prior)
                });
                if status == Some(fmi2Status_fmi2OK) {
                    self.slots[slot].as_mut().expect("live").time = t + h;
                    self.get_outputs(slot);
                }
            }
            Op::GetState(_, reuse) => self.get_state(slot, reuse.map(usize::from)),
            Op::SetState(_, i) => {
                if let Some(i) = self.pick_state(*i) {
                    // A state of either instance (both are instances of this FMU).
                    self.set_state(slot, self.states[i].1);
                }
            }
            Op::FreeState(_, i) => {
                if let Some(i) = self.pick_state(*i) {
                    if self.is_live(self.states[i].0) {
                        self.free_state(i);
                    }
                }
            }
            Op::RoundTrip(_, i) => {
                if let Some(i) = self.pick_state(*i) {
                    let (owner, st) = self.states[i];
                    if self.is_live(owner) {
                        self.round_trip(owner, st);
                    }
                }
            }
            Op::Deserialize(_, StateBytes(bytes)) => {
                if let Some(st) = self.deserialize(slot, bytes) {
                    self.set_state(slot, st);
                }
            }
            Op::Reset(_) => {
                self.call(slot, "fmi2Reset", |c| unsafe { fmi2Reset(c) });
                if let Some(s) = self.slots[slot].as_mut() {
                    s.time = 0.0;
                }
            }
            Op::Terminate(_) => {
                self.call(slot, "fmi2Terminate", |c| unsafe { fmi2Terminate(c) });
            }
            Op::SetInputDerivative {
                vr, order, value, ..
            } => {
                let (r, order, x) = (vr.value(), order.value(), value.value());
                self.call(slot, "fmi2SetRealInputDerivatives", |c| unsafe {
                    fmi2SetRealInputDerivatives(c, &r, 1, &order, &x)
                });
            }
            Op::SetDebugLogging { on, categories, .. } => {
                let names: Vec<CString> = categories
                    .iter()
                    .map(|k| CString::new(k.name()).expect("no NUL in a category"))
                    .collect();
                let ptrs: Vec<*const c_char> = names.iter().map(|s| s.as_ptr()).collect();
                let on = *on as fmi2Boolean;
                self.call(slot, "fmi2SetDebugLogging", |c| unsafe {
                    fmi2SetDebugLogging(c, on, ptrs.len(), ptrs.as_ptr())
                });
            }
            Op::Strings(_, r) => self.strings(slot, r.value()),
            Op::StatusQueries(_, kind) => self.status_queries(slot, *kind),
            Op::Derivatives(_, r) => {
                let (r, order, mut x) = (r.value(), 1, 0.0);
                self.call(slot, "fmi2GetRealOutputDerivatives", |c| unsafe {
                    fmi2GetRealOutputDerivatives(c, &r, 1, &order, &mut x)
                });
                self.call(slot, "fmi2GetDirectionalDerivative", |c| unsafe {
                    fmi2GetDirectionalDerivative(c, &r, 1, &r, 1, &1.0, &mut x)
                });
            }
            Op::Initialize(_) => {
                self.initialize(slot);
            }
            Op::Run {
                steps, amplitude, ..
            } => self.run_steps(slot, 1 + *steps as usize % 16, amplitude.value()),
            Op::NullArguments(_) => self.null_arguments(slot),
            Op::GetOutputs(_) => self.get_outputs(slot),
        }
    }

    /// The index of the master's state `i % count`, if it holds any.
    fn pick_state(&self, i: u8) -> Option<usize> {
        (!self.states.is_empty()).then(|| i as usize % self.states.len())
    }

    fn strings(&mut self, slot: usize, r: u32) {
        let mut s: fmi2String = std::ptr::null();
        self.call(slot, "fmi2GetString", |c| unsafe {
            fmi2GetString(c, &r, 1, &mut s)
        });
        let v = c"text".as_ptr();
        self.call(slot, "fmi2SetString", |c| unsafe {
            fmi2SetString(c, &r, 1, &v)
        });
    }

    fn status_queries(&mut self, slot: usize, kind: u8) {
        let kind = fmi2StatusKind::from(kind % 5);
        let (mut st, mut x, mut i, mut b) = (0, 0.0, 0, 0);
        let mut s: fmi2String = std::ptr::null();
        self.call(slot, "fmi2GetStatus", |c| unsafe {
            fmi2GetStatus(c, kind, &mut st)
        });
        self.call(slot, "fmi2GetRealStatus", |c| unsafe {
            fmi2GetRealStatus(c, kind, &mut x)
        });
        self.call(slot, "fmi2GetIntegerStatus", |c| unsafe {
            fmi2GetIntegerStatus(c, kind, &mut i)
        });
        self.call(slot, "fmi2GetBooleanStatus", |c| unsafe {
            fmi2GetBooleanStatus(c, kind, &mut b)
        });
        self.call(slot, "fmi2GetStringStatus", |c| unsafe {
            fmi2GetStringStatus(c, kind, &mut s)
        });
        self.call(slot, "fmi2CancelStep", |c| unsafe { fmi2CancelStep(c) });
    }

    /// `n` steps of 1 ms with a varying input, as a simulation would make them.
    fn run_steps(&mut self, slot: usize, n: usize, amplitude: f64) {
        for k in 0..n {
            let a = amplitude * (k as f64 * 0.7).sin();
            let r = vr::MOTOR_ACCELERATION;
            self.call(slot, "fmi2SetReal", |c| unsafe {
                fmi2SetReal(c, &r, 1, &a)
            });
            if self.step(slot, 1e-3) != Some(fmi2Status_fmi2OK) {
                break;
            }
            self.get_outputs(slot);
        }
    }

    fn null_arguments(&mut self, slot: usize) {
        let r = vr::STRAIN;
        self.call(slot, "fmi2GetReal", |c| unsafe {
            fmi2GetReal(c, &r, 1, null_mut())
        });
        self.call(slot, "fmi2SetReal", |c| unsafe {
            fmi2SetReal(c, std::ptr::null(), 1, &0.0)
        });
        self.call(slot, "fmi2GetReal", |c| unsafe {
            fmi2GetReal(c, std::ptr::null(), 0, null_mut())
        });
        self.call(slot, "fmi2GetFMUstate", |c| unsafe {
            fmi2GetFMUstate(c, null_mut())
        });
        let mut none: fmi2FMUstate = null_mut();
        self.call(slot, "fmi2FreeFMUstate", |c| unsafe {
            fmi2FreeFMUstate(c, &mut none)
        });
        self.call(slot, "fmi2SetFMUstate", |c| unsafe {
            fmi2SetFMUstate(c, null_mut())
        });
    }
}

/// The slot an operation acts on.
fn op_slot(op: &Op) -> usize {
    let slot = match op {
        Op::Instantiate { slot, .. }
        | Op::FreeInstance { slot, .. }
        | Op::SetupExperiment { slot, .. }
        | Op::DoStep { slot, .. }
        | Op::SetInputDerivative { slot, .. }
        | Op::SetDebugLogging { slot, .. }
        | Op::Run { slot, .. } => *slot,
        Op::EnterInitializationMode(s)
        | Op::ExitInitializationMode(s)
        | Op::SetReal(s, _)
        | Op::GetReal(s, _)
        | Op::SetInteger(s, _)
        | Op::GetInteger(s, _)
        | Op::SetBoolean(s, _, _)
        | Op::GetBoolean(s, _)
        | Op::GetState(s, _)
        | Op::SetState(s, _)
        | Op::FreeState(s, _)
        | Op::RoundTrip(s, _)
        | Op::Deserialize(s, _)
        | Op::Reset(s)
        | Op::Terminate(s)
        | Op::Strings(s, _)
        | Op::StatusQueries(s, _)
        | Op::Derivatives(s, _)
        | Op::Initialize(s)
        | Op::NullArguments(s)
        | Op::GetOutputs(s) => *s,
    };
    slot.index()
}
