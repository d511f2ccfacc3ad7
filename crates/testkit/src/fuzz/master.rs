//! The fuzz master: up to two instances and the FMU states it holds, checking every call (see
//! the [module docs](super)).

use std::ffi::c_char;
use std::ffi::CString;
use std::ptr::null_mut;

use fmi_sys::fmi2::*;

use super::api::{Api, FuzzFmu};
use super::op::{InstanceArguments, ResourceLocation, Slot as SlotIndex};
use crate::recorder::{self, Message};

/// What the harness found wrong; the fuzz targets and the regression test panic with it.
pub(super) fn fail(what: String) -> ! {
    panic!("fuzz harness: {what}")
}

/// One instance as the master holds it.
pub(super) struct Slot {
    pub(super) c: fmi2Component,
    /// The unique instance name it logs under.
    name: String,
    /// The communication point the master believes the FMU is at.
    pub(super) time: f64,
    /// Test hook: the checks see no log messages (a logger that lost them).
    blind: bool,
}

impl Slot {
    /// Checks the status of a call made since `mark` (see the module docs).
    fn check(&self, func: &str, status: fmi2Status, mark: usize) -> fmi2Status {
        let fresh: Vec<Message> = if self.blind {
            Vec::new()
        } else {
            recorder::since(&self.name, mark)
        };
        match status {
            s if s == fmi2Status_fmi2OK => {
                // Keep the recorder small over long inputs.
                recorder::truncate(&self.name, mark);
            }
            s if s == fmi2Status_fmi2Error => {
                if !fresh.iter().any(|m| m.is_error() && !m.text.is_empty()) {
                    fail(format!(
                        "{func} returned fmi2Error without an error log line"
                    ));
                }
            }
            s if s == fmi2Status_fmi2Fatal => fail(format!(
                "{func} returned fmi2Fatal (an internal panic); log: {fresh:?}"
            )),
            s => fail(format!("{func} returned status {s}")),
        }
        status
    }
}

/// The harness master: up to two instances of one FMU and the FMU states it holds.
pub struct Master {
    /// The FMU.
    pub fmu: FuzzFmu,
    /// Its Real outputs, read after every step.
    outputs: Vec<u32>,
    pub(super) slots: [Option<Slot>; 2],
    /// States and the slot whose instance made them (the master frees them through it).
    pub(super) states: Vec<(usize, fmi2FMUstate)>,
    /// Every fmi2 call made, for a campaign's statistics.
    pub calls: usize,
}

impl Master {
    /// No instances of `fmu`, no states.
    pub fn new(fmu: FuzzFmu) -> Self {
        Master {
            fmu,
            outputs: fmu.outputs(),
            slots: [None, None],
            states: Vec::new(),
            calls: 0,
        }
    }

    /// The FMU's functions.
    pub(super) fn api(&self) -> Api {
        self.fmu.api
    }

    /// Whether the slot holds an instance.
    pub fn is_live(&self, slot: usize) -> bool {
        self.slots[slot].is_some()
    }

    /// How many states the master holds.
    pub fn state_count(&self) -> usize {
        self.states.len()
    }

    /// Instantiates into `slot` (freeing what was there); returns whether it succeeded.
    /// Fails the harness if valid arguments are refused, invalid ones accepted, or a refusal
    /// comes without an error message.
    pub fn instantiate(
        &mut self,
        slot: usize,
        arguments: InstanceArguments,
        resources: ResourceLocation,
        logging_on: bool,
    ) -> bool {
        self.free_instance(slot);
        let functions = recorder::callbacks();
        let name = recorder::unique_name(&format!("fuzz{slot}"));
        let c_name = CString::new(name.as_str()).expect("no NUL in a name");
        let good_guid = CString::new(self.fmu.description.guid).expect("no NUL in the GUID");
        let bad_guid = c"{00000000-0000-0000-0000-000000000000}";
        let co_simulation = fmi2Type_fmi2CoSimulation;
        let (name_ptr, fmu_type, guid): (*const c_char, fmi2Type, *const c_char) = match arguments {
            InstanceArguments::NullName => (null_mut(), co_simulation, good_guid.as_ptr()),
            InstanceArguments::ModelExchange => (
                c_name.as_ptr(),
                fmi2Type_fmi2ModelExchange,
                good_guid.as_ptr(),
            ),
            InstanceArguments::WrongGuid => (c_name.as_ptr(), co_simulation, bad_guid.as_ptr()),
            InstanceArguments::NullGuid => (c_name.as_ptr(), co_simulation, null_mut()),
            InstanceArguments::Valid => (c_name.as_ptr(), co_simulation, good_guid.as_ptr()),
        };
        let resources = match resources {
            ResourceLocation::Null => null_mut(),
            ResourceLocation::FileUri => c"file:///tmp/fuzz%20resources/".as_ptr(),
            ResourceLocation::NotUri => c"not a URI".as_ptr(),
        };
        let errors_before = recorder::errors_on_this_thread();
        self.calls += 1;
        let instantiate = self.api().instantiate;
        // SAFETY: valid strings (or NULL where the FMU must refuse) and callbacks.
        let c = unsafe {
            instantiate(
                name_ptr,
                fmu_type,
                guid,
                resources,
                &functions,
                1,
                logging_on as fmi2Boolean,
            )
        };
        let should_work = arguments == InstanceArguments::Valid
            || (arguments == InstanceArguments::ModelExchange
                && self.fmu.description.model_exchange);
        if c.is_null() {
            recorder::forget(&name);
            // Counted on this thread: with a NULL name the FMU logs under a name of its own.
            if recorder::errors_on_this_thread() == errors_before {
                fail(format!(
                    "fmi2Instantiate ({arguments:?}) failed without an error log line"
                ));
            }
            if should_work {
                fail("fmi2Instantiate refused valid arguments".into());
            }
            return false;
        }
        if arguments == InstanceArguments::ModelExchange && self.fmu.description.model_exchange {
            // Accepted, as it must be; the harness drives Co-Simulation instances only.
            // SAFETY: the instance just made.
            unsafe { (self.api().free_instance)(c) };
            recorder::forget(&name);
            return false;
        }
        if !should_work {
            // SAFETY: the instance just made.
            unsafe { (self.api().free_instance)(c) };
            recorder::forget(&name);
            fail(format!(
                "fmi2Instantiate ({arguments:?}) accepted invalid arguments"
            ));
        }
        self.slots[slot] = Some(Slot {
            c,
            name,
            time: 0.0,
            blind: false,
        });
        true
    }

    /// A valid instance with logging off, as a master makes one.
    pub fn instantiate_valid(&mut self, slot: usize) -> bool {
        self.instantiate(
            slot,
            InstanceArguments::Valid,
            ResourceLocation::FileUri,
            false,
        )
    }

    /// Test hook for the harness's own test: its checks no longer see the slot's log.
    pub fn drop_log_for_test(&mut self, slot: SlotIndex) {
        if let Some(s) = self.slots[slot.index()].as_mut() {
            s.blind = true;
        }
    }

    /// Frees the slot's instance, after freeing the states it made.
    pub fn free_instance(&mut self, slot: usize) {
        self.free_instance_leaving_states(slot, false);
    }

    /// Frees the slot's instance; with `leave_states`, its states are left for
    /// fmi2FreeInstance to free (FMI 2.0: it frees all memory the FMU allocated), and
    /// LeakSanitizer checks that it does.
    pub fn free_instance_leaving_states(&mut self, slot: usize, leave_states: bool) {
        let mine: Vec<usize> = (0..self.states.len())
            .filter(|&i| self.states[i].0 == slot)
            .collect();
        for i in mine.into_iter().rev() {
            if leave_states {
                self.states.swap_remove(i);
            } else {
                self.free_state(i);
            }
        }
        if let Some(s) = self.slots[slot].take() {
            self.calls += 1;
            // SAFETY: a live instance, freed once.
            unsafe { (self.fmu.api.free_instance)(s.c) };
            recorder::forget(&s.name);
        }
    }

    /// Frees the master's state `i` through the instance that made it.
    pub(super) fn free_state(&mut self, i: usize) {
        let (owner, mut st) = self.states.swap_remove(i);
        let status = self.call(owner, "fmi2FreeFMUstate", |api, c| unsafe {
            (api.free_fmu_state)(c, &mut st)
        });
        if status != Some(fmi2Status_fmi2OK) || !st.is_null() {
            fail("fmi2FreeFMUstate did not free a state the FMU made".into());
        }
    }

    /// Frees everything: every state, then every instance.
    pub fn finish(&mut self) {
        for slot in 0..2 {
            self.free_instance(slot);
        }
        assert!(self.states.is_empty());
    }

    /// Runs `f` on the slot's instance (if any) and checks its status.
    pub(super) fn call(
        &mut self,
        slot: usize,
        func: &str,
        f: impl FnOnce(Api, fmi2Component) -> fmi2Status,
    ) -> Option<fmi2Status> {
        let s = self.slots[slot].as_ref()?;
        let mark = recorder::count(&s.name);
        self.calls += 1;
        let status = f(self.fmu.api, s.c);
        Some(s.check(func, status, mark))
    }

    /// The FMU's time if it reports one, else the time the master tracked.
    pub(super) fn current_time(&mut self, slot: usize) -> f64 {
        let tracked = self.slots[slot].as_ref().expect("a live slot").time;
        let mut t = f64::NAN;
        // Not allowed before initialisation; that refusal is checked like any other.
        let st = self.call(slot, "fmi2GetRealStatus", |api, c| unsafe {
            (api.get_real_status)(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
        });
        if st == Some(fmi2Status_fmi2OK) {
            if !t.is_finite() {
                fail(format!("fmi2GetRealStatus gave a non-finite time {t}"));
            }
            t
        } else {
            tracked
        }
    }

    /// fmi2GetReal of `vrs`; values returned with fmi2OK must be finite.
    pub(super) fn get_reals(&mut self, slot: usize, vrs: &[u32]) {
        let mut values = vec![f64::NAN; vrs.len()];
        let st = self.call(slot, "fmi2GetReal", |api, c| unsafe {
            (api.get_real)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        });
        if st == Some(fmi2Status_fmi2OK) {
            for (r, x) in vrs.iter().zip(&values) {
                if !x.is_finite() {
                    fail(format!("fmi2GetReal(vr {r}) returned fmi2OK with {x}"));
                }
            }
        }
    }

    /// Every output, checked finite.
    pub fn get_outputs(&mut self, slot: usize) {
        let outputs = std::mem::take(&mut self.outputs);
        self.get_reals(slot, &outputs);
        self.outputs = outputs;
    }

    /// Gets a state from the slot's instance and checks its serialized round trip.
    pub(super) fn get_state(&mut self, slot: usize, reuse: Option<usize>) {
        let mut st: fmi2FMUstate = match reuse {
            Some(i) if self.states.get(i).is_some_and(|s| s.0 == slot) => self.states[i].1,
            _ => null_mut(),
        };
        let fresh = st.is_null();
        let status = self.call(slot, "fmi2GetFMUstate", |api, c| unsafe {
            (api.get_fmu_state)(c, &mut st)
        });
        if status == Some(fmi2Status_fmi2OK) && fresh {
            self.states.push((slot, st));
        }
        if status == Some(fmi2Status_fmi2OK) {
            self.round_trip(slot, st);
        }
    }

    /// Serializes `st`, deserializes the bytes on the same instance and checks the copy
    /// serializes to the same bytes; the copy is kept among the master's states.
    pub(super) fn round_trip(&mut self, slot: usize, st: fmi2FMUstate) {
        let Some(bytes) = self.serialize(slot, st) else {
            fail("a state the FMU made does not serialize".into());
        };
        let Some(copy) = self.deserialize(slot, &bytes) else {
            fail("the FMU refused to deserialize its own serialized state".into());
        };
        let again = self.serialize(slot, copy);
        if again.as_deref() != Some(&bytes[..]) {
            fail("a deserialized state serializes to other bytes".into());
        }
    }

    /// The slot's current state, serialized (a new state is got, serialized and freed).
    ///
    /// # Panics
    /// If the FMU refuses any of it, naming the FMU.
    pub fn serialized_state(&mut self, slot: usize) -> Vec<u8> {
        let before = self.states.len();
        self.get_state(slot, None);
        assert_eq!(
            self.states.len(),
            before + 2,
            "{}: fmi2GetFMUstate refused (or its round trip kept no copy)",
            self.fmu.model_identifier()
        );
        let (_, st) = self.states[before];
        let bytes = self.serialize(slot, st).unwrap_or_else(|| {
            fail(format!(
                "{}: a state does not serialize",
                self.fmu.model_identifier()
            ))
        });
        // Free the state and its round-trip copy, newest first.
        self.free_state(before + 1);
        self.free_state(before);
        bytes
    }

    fn serialize(&mut self, slot: usize, st: fmi2FMUstate) -> Option<Vec<u8>> {
        let mut n = 0usize;
        let status = self.call(slot, "fmi2SerializedFMUstateSize", |api, c| unsafe {
            (api.serialized_fmu_state_size)(c, st, &mut n)
        })?;
        if status != fmi2Status_fmi2OK {
            return None;
        }
        let mut bytes = vec![0u8; n];
        let status = self.call(slot, "fmi2SerializeFMUstate", |api, c| unsafe {
            (api.serialize_fmu_state)(c, st, bytes.as_mut_ptr().cast(), n)
        })?;
        // One byte short must be refused (with a log line, checked in `call`).
        if n > 0 {
            let short = self.call(slot, "fmi2SerializeFMUstate", |api, c| unsafe {
                (api.serialize_fmu_state)(c, st, bytes.as_mut_ptr().cast(), n - 1)
            });
            if short == Some(fmi2Status_fmi2OK) {
                fail("fmi2SerializeFMUstate accepted a buffer one byte short".into());
            }
        }
        (status == fmi2Status_fmi2OK).then_some(bytes)
    }

    /// Deserializes `bytes` into a new state (kept by the master) if the FMU accepts them.
    pub fn deserialize(&mut self, slot: usize, bytes: &[u8]) -> Option<fmi2FMUstate> {
        let mut st: fmi2FMUstate = null_mut();
        let status = self.call(slot, "fmi2DeSerializeFMUstate", |api, c| unsafe {
            (api.deserialize_fmu_state)(c, bytes.as_ptr().cast(), bytes.len(), &mut st)
        })?;
        if status != fmi2Status_fmi2OK {
            if !st.is_null() {
                fail("fmi2DeSerializeFMUstate failed but wrote a state".into());
            }
            return None;
        }
        self.states.push((slot, st));
        Some(st)
    }

    /// fmi2SetFMUstate; None without an instance.
    pub(super) fn set_state(&mut self, slot: usize, st: fmi2FMUstate) -> Option<fmi2Status> {
        self.call(slot, "fmi2SetFMUstate", |api, c| unsafe {
            (api.set_fmu_state)(c, st)
        })
    }

    /// Steps from the FMU's current time; returns the status (None without an instance).
    pub fn step(&mut self, slot: usize, h: f64) -> Option<fmi2Status> {
        self.slots[slot].as_ref()?;
        let t = self.current_time(slot);
        let status = self.call(slot, "fmi2DoStep", |api, c| unsafe {
            (api.do_step)(c, t, h, 0)
        });
        if status == Some(fmi2Status_fmi2OK) {
            self.slots[slot].as_mut().expect("live").time = t + h;
        }
        status
    }

    /// fmi2Terminate; None without an instance.
    pub fn terminate(&mut self, slot: usize) -> Option<fmi2Status> {
        self.call(slot, "fmi2Terminate", |api, c| unsafe {
            (api.terminate)(c)
        })
    }

    /// Setup, enter and exit initialisation with default parameters.
    pub fn initialize(&mut self, slot: usize) -> bool {
        let ok = |s: Option<fmi2Status>| s == Some(fmi2Status_fmi2OK);
        ok(self.call(slot, "fmi2SetupExperiment", |api, c| unsafe {
            (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0)
        })) && ok(
            self.call(slot, "fmi2EnterInitializationMode", |api, c| unsafe {
                (api.enter_initialization_mode)(c)
            }),
        ) && ok(
            self.call(slot, "fmi2ExitInitializationMode", |api, c| unsafe {
                (api.exit_initialization_mode)(c)
            }),
        )
    }
}
