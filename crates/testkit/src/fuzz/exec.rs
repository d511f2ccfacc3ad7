//! How the master carries out one [`Op`].

use std::ffi::{c_char, CString};
use std::ptr::null_mut;

use fmi2_export::{Causality, Type};
use fmi_sys::fmi2::*;

use super::master::Master;
use super::op::*;

impl Master {
    /// Carries out `op`, checking every call. An operation other than [`Op::Instantiate`] on
    /// an empty slot first makes a valid instance there, as a master would.
    pub fn run(&mut self, op: &Op) {
        let slot = op_slot(op);
        let fmu = self.fmu;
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
                let status = self.call(slot, "fmi2SetupExperiment", |api, c| unsafe {
                    (api.setup_experiment)(c, 1, tol, start, defined, stop)
                });
                if status == Some(fmi2Status_fmi2OK) {
                    self.slots[slot].as_mut().expect("live").time = start;
                }
            }
            Op::EnterInitializationMode(_) => {
                self.call(slot, "fmi2EnterInitializationMode", |api, c| unsafe {
                    (api.enter_initialization_mode)(c)
                });
            }
            Op::ExitInitializationMode(_) => {
                self.call(slot, "fmi2ExitInitializationMode", |api, c| unsafe {
                    (api.exit_initialization_mode)(c)
                });
            }
            Op::SetReal(_, pairs) => {
                let vrs: Vec<u32> = pairs.iter().map(|p| p.0.value(&fmu)).collect();
                let xs: Vec<f64> = pairs.iter().map(|p| p.1.value()).collect();
                self.call(slot, "fmi2SetReal", |api, c| unsafe {
                    (api.set_real)(c, vrs.as_ptr(), vrs.len(), xs.as_ptr())
                });
            }
            Op::GetReal(_, vrs) => {
                let vrs: Vec<u32> = vrs.iter().map(|r| r.value(&fmu)).collect();
                self.get_reals(slot, &vrs);
            }
            Op::SetInteger(_, pairs) => {
                let vrs: Vec<u32> = pairs.iter().map(|p| p.0.value(&fmu)).collect();
                let xs: Vec<i32> = pairs.iter().map(|p| p.1.value()).collect();
                self.call(slot, "fmi2SetInteger", |api, c| unsafe {
                    (api.set_integer)(c, vrs.as_ptr(), vrs.len(), xs.as_ptr())
                });
            }
            Op::GetInteger(_, r) => {
                let (r, mut x) = (r.value(&fmu), 0);
                self.call(slot, "fmi2GetInteger", |api, c| unsafe {
                    (api.get_integer)(c, &r, 1, &mut x)
                });
            }
            Op::SetBoolean(_, r, b) => {
                let r = r.value(&fmu);
                self.call(slot, "fmi2SetBoolean", |api, c| unsafe {
                    (api.set_boolean)(c, &r, 1, b)
                });
            }
            Op::GetBoolean(_, r) => {
                let (r, mut b) = (r.value(&fmu), 0);
                self.call(slot, "fmi2GetBoolean", |api, c| unsafe {
                    (api.get_boolean)(c, &r, 1, &mut b)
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
                let status = self.call(slot, "fmi2DoStep", |api, c| unsafe {
                    (api.do_step)(c, t, h, no_prior)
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
                self.call(slot, "fmi2Reset", |api, c| unsafe { (api.reset)(c) });
                if let Some(s) = self.slots[slot].as_mut() {
                    s.time = 0.0;
                }
            }
            Op::Terminate(_) => {
                self.call(slot, "fmi2Terminate", |api, c| unsafe {
                    (api.terminate)(c)
                });
            }
            Op::SetInputDerivative {
                vr, order, value, ..
            } => {
                let (r, order, x) = (vr.value(&fmu), order.value(), value.value());
                self.call(slot, "fmi2SetRealInputDerivatives", |api, c| unsafe {
                    (api.set_real_input_derivatives)(c, &r, 1, &order, &x)
                });
            }
            Op::SetDebugLogging { on, categories, .. } => {
                let names: Vec<CString> = categories
                    .iter()
                    .map(|k| CString::new(k.name(&fmu)).expect("no NUL in a category"))
                    .collect();
                let ptrs: Vec<*const c_char> = names.iter().map(|s| s.as_ptr()).collect();
                let on = *on as fmi2Boolean;
                self.call(slot, "fmi2SetDebugLogging", |api, c| unsafe {
                    (api.set_debug_logging)(c, on, ptrs.len(), ptrs.as_ptr())
                });
            }
            Op::Strings(_, r) => self.strings(slot, r.value(&fmu)),
            Op::StatusQueries(_, kind) => self.status_queries(slot, *kind),
            Op::Derivatives(_, r) => {
                let (r, order, mut x) = (r.value(&fmu), 1, 0.0);
                self.call(slot, "fmi2GetRealOutputDerivatives", |api, c| unsafe {
                    (api.get_real_output_derivatives)(c, &r, 1, &order, &mut x)
                });
                self.call(slot, "fmi2GetDirectionalDerivative", |api, c| unsafe {
                    (api.get_directional_derivative)(c, &r, 1, &r, 1, &1.0, &mut x)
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
        self.call(slot, "fmi2GetString", |api, c| unsafe {
            (api.get_string)(c, &r, 1, &mut s)
        });
        let v = c"text".as_ptr();
        self.call(slot, "fmi2SetString", |api, c| unsafe {
            (api.set_string)(c, &r, 1, &v)
        });
    }

    fn status_queries(&mut self, slot: usize, kind: u8) {
        let kind = fmi2StatusKind::from(kind % 5);
        let (mut st, mut x, mut i, mut b) = (0, 0.0, 0, 0);
        let mut s: fmi2String = std::ptr::null();
        self.call(slot, "fmi2GetStatus", |api, c| unsafe {
            (api.get_status)(c, kind, &mut st)
        });
        self.call(slot, "fmi2GetRealStatus", |api, c| unsafe {
            (api.get_real_status)(c, kind, &mut x)
        });
        self.call(slot, "fmi2GetIntegerStatus", |api, c| unsafe {
            (api.get_integer_status)(c, kind, &mut i)
        });
        self.call(slot, "fmi2GetBooleanStatus", |api, c| unsafe {
            (api.get_boolean_status)(c, kind, &mut b)
        });
        self.call(slot, "fmi2GetStringStatus", |api, c| unsafe {
            (api.get_string_status)(c, kind, &mut s)
        });
        self.call(slot, "fmi2CancelStep", |api, c| unsafe {
            (api.cancel_step)(c)
        });
    }

    /// `n` steps of 1 ms (every FMU's default step size, a whole number of the controller's
    /// default samples) with every Real input varying, as a simulation would make them.
    fn run_steps(&mut self, slot: usize, n: usize, amplitude: f64) {
        let inputs = self.fmu.vrs(Type::Real, Causality::Input);
        for k in 0..n {
            // Each input its own phase, so no two move in step.
            let xs: Vec<f64> = (0..inputs.len())
                .map(|j| amplitude * (k as f64 * 0.7 + j as f64).sin())
                .collect();
            if !inputs.is_empty() {
                self.call(slot, "fmi2SetReal", |api, c| unsafe {
                    (api.set_real)(c, inputs.as_ptr(), inputs.len(), xs.as_ptr())
                });
            }
            if self.step(slot, 1e-3) != Some(fmi2Status_fmi2OK) {
                break;
            }
            self.get_outputs(slot);
        }
    }

    fn null_arguments(&mut self, slot: usize) {
        // Any described vr: the NULL value array must be refused before it is looked up.
        let r = self.fmu.variables().first().map_or(0, |v| v.vr);
        self.call(slot, "fmi2GetReal", |api, c| unsafe {
            (api.get_real)(c, &r, 1, null_mut())
        });
        self.call(slot, "fmi2SetReal", |api, c| unsafe {
            (api.set_real)(c, std::ptr::null(), 1, &0.0)
        });
        self.call(slot, "fmi2GetReal", |api, c| unsafe {
            (api.get_real)(c, std::ptr::null(), 0, null_mut())
        });
        self.call(slot, "fmi2GetFMUstate", |api, c| unsafe {
            (api.get_fmu_state)(c, null_mut())
        });
        let mut none: fmi2FMUstate = null_mut();
        self.call(slot, "fmi2FreeFMUstate", |api, c| unsafe {
            (api.free_fmu_state)(c, &mut none)
        });
        self.call(slot, "fmi2SetFMUstate", |api, c| unsafe {
            (api.set_fmu_state)(c, null_mut())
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
