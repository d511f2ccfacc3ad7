//! The fuzz harness, shared by the cargo-fuzz targets (fuzz/fuzz_targets/*.rs include this file
//! with `#[path]`) and by tests/fuzz_regression.rs, which replays the committed corpora under
//! plain `cargo test`. One piece of code: what the fuzzer checked is what CI replays.
//!
//! Both entry points act as a master that keeps the FMI 2.0 contract for pointers (it never
//! passes a freed instance or state, buffers are as long as it says) and breaks every other
//! rule it can: calls in any state, any value reference, any value (NaN, ±inf, huge, subnormal),
//! any step size and communication point. After every call they check:
//!
//! - the status is fmi2OK or fmi2Error (fmi2Fatal only comes from a caught internal panic, which
//!   is a defect; the fuzzer's panic hook aborts on the panic itself);
//! - every non-OK status came with at least one logStatusError/logStatusFatal message logged by
//!   that very call;
//! - every fmi2GetReal that returns fmi2OK gives finite values;
//! - an FMU state the FMU made serializes, and its bytes deserialize again (on the same
//!   instance) into a state that serializes to the same bytes.
//!
//! At the end of each input every state and instance is freed, so LeakSanitizer (on by default
//! under `cargo fuzz run`) sees any leak.
#![allow(dead_code)]

use std::ffi::{c_char, CString};
use std::ptr::null_mut;

use flexible_link_piezo::LOG_CATEGORIES;
use flexible_link_piezo::*;
use flexible_link_piezo::{vr, GUID, VARIABLES};
use flexible_link_piezo::{STATE_FORMAT_VERSION as FORMAT_VERSION, STATE_MAGIC as MAGIC};
use fmi_sys::fmi2::*;

use super::fmi_common::{callbacks, Recorder};

/// The fuzz input, read from the front; reads past its end give zeros.
pub struct Input<'a> {
    data: &'a [u8],
}

impl<'a> Input<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Input { data }
    }

    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    pub fn byte(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }

    pub fn bytes(&mut self, n: usize) -> &'a [u8] {
        let n = n.min(self.data.len());
        let (head, tail) = self.data.split_at(n);
        self.data = tail;
        head
    }

    fn array<const N: usize>(&mut self) -> [u8; N] {
        let mut a = [0u8; N];
        let b = self.bytes(N);
        a[..b.len()].copy_from_slice(b);
        a
    }

    /// A Real: mostly from a table of interesting values, else 8 raw bytes.
    pub fn real(&mut self) -> f64 {
        const TABLE: [f64; 16] = [
            0.0,
            -0.0,
            1e-3,
            1.0,
            -1.0,
            10.0,
            -250.0,
            1e-9,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e300,
            5e-324,
            f64::MAX,
            0.111,
        ];
        let b = self.byte();
        if b < 224 {
            TABLE[b as usize % TABLE.len()]
        } else {
            f64::from_le_bytes(self.array())
        }
    }

    /// A communication step size: mostly sensible, sometimes absurd.
    pub fn step_size(&mut self) -> f64 {
        const TABLE: [f64; 16] = [
            1e-3,
            1e-3,
            1e-4,
            1e-2,
            0.1,
            1.0,
            10.0,
            0.0,
            -1e-3,
            f64::NAN,
            f64::INFINITY,
            1e300,
            5e-324,
            1e-12,
            // Not 100 s: 400 000 substeps take ~20 s under ASan, slowing the campaign for no
            // new code; raw bytes below still reach every size (above 250 s: refused).
            0.5,
            2.5e-4,
        ];
        let b = self.byte();
        if b < 240 {
            TABLE[b as usize % TABLE.len()]
        } else {
            f64::from_le_bytes(self.array())
        }
    }

    pub fn integer(&mut self) -> i32 {
        const TABLE: [i32; 12] = [1, 2, 0, -1, 3, 20, 21, 50, 51, i32::MAX, i32::MIN, 1];
        let b = self.byte();
        if b < 240 {
            TABLE[b as usize % TABLE.len()]
        } else {
            i32::from_le_bytes(self.array())
        }
    }

    /// A value reference: mostly one of the description's (and a few that are not), else raw.
    pub fn value_reference(&mut self) -> u32 {
        const INVALID: [u32; 4] = [2, 99, 1000, u32::MAX];
        let b = self.byte();
        let n = VARIABLES.len() + INVALID.len();
        if b < 240 {
            let i = b as usize % n;
            match VARIABLES.get(i) {
                Some(v) => v.vr,
                None => INVALID[i - VARIABLES.len()],
            }
        } else {
            u32::from_le_bytes(self.array())
        }
    }
}

/// What the harness found wrong; the fuzz targets and the regression test panic with it.
fn fail(what: String) -> ! {
    panic!("fuzz harness: {what}")
}

/// One instance as the harness master holds it.
struct Slot {
    c: fmi2Component,
    recorder: Box<Recorder>,
    /// The communication point the master believes the FMU is at.
    time: f64,
    /// Test hook: the checks see no log messages (a logger that lost them).
    blind: bool,
}

impl Slot {
    fn log_len(&self) -> usize {
        self.recorder.messages.lock().unwrap().len()
    }

    fn messages_since(&self, mark: usize) -> Vec<String> {
        self.recorder.messages.lock().unwrap()[mark..]
            .iter()
            .map(|m| format!("[{} {}] {}", m.status, m.category, m.text))
            .collect()
    }

    /// Checks the status of a call made since `mark` (see the module docs).
    fn check(&self, func: &str, status: fmi2Status, mark: usize) -> fmi2Status {
        let all = self.recorder.messages.lock().unwrap();
        let fresh = if self.blind { &[][..] } else { &all[mark..] };
        match status {
            s if s == fmi2Status_fmi2OK => {}
            s if s == fmi2Status_fmi2Error => {
                let logged = fresh.iter().any(|m| {
                    m.status == fmi2Status_fmi2Error
                        && m.category == "logStatusError"
                        && !m.text.is_empty()
                });
                if !logged {
                    fail(format!(
                        "{func} returned fmi2Error without an error log line"
                    ));
                }
            }
            s if s == fmi2Status_fmi2Fatal => fail(format!(
                "{func} returned fmi2Fatal (an internal panic); log: {:?}",
                self.messages_since(mark)
            )),
            s => fail(format!("{func} returned status {s}")),
        }
        drop(all);
        // Keep the recorder small over long inputs.
        if status == fmi2Status_fmi2OK {
            self.recorder.messages.lock().unwrap().truncate(mark);
        }
        status
    }
}

/// The harness master: up to two instances and the FMU states it holds.
pub struct Master {
    slots: [Option<Slot>; 2],
    /// States and the slot whose instance made them (the master frees them through it).
    states: Vec<(usize, fmi2FMUstate)>,
    /// Every fmi2 call made, for the fuzz report's statistics.
    pub calls: usize,
}

impl Default for Master {
    fn default() -> Self {
        Self::new()
    }
}

impl Master {
    pub fn new() -> Self {
        Master {
            slots: [None, None],
            states: Vec::new(),
            calls: 0,
        }
    }

    /// Instantiates into `slot` (freeing what was there); returns whether it succeeded.
    pub fn instantiate(&mut self, slot: usize, variant: u8, logging_on: bool) -> bool {
        self.free_instance(slot);
        let recorder = Box::new(Recorder::default());
        let functions = callbacks(&recorder);
        let name = CString::new(format!("fuzz{slot}")).unwrap();
        let good_guid = CString::new(GUID).unwrap();
        let bad_guid = c"{00000000-0000-0000-0000-000000000000}";
        let (name_ptr, fmu_type, guid): (*const c_char, fmi2Type, *const c_char) = match variant % 8
        {
            0 => (null_mut(), fmi2Type_fmi2CoSimulation, good_guid.as_ptr()),
            1 => (
                name.as_ptr(),
                fmi2Type_fmi2ModelExchange,
                good_guid.as_ptr(),
            ),
            2 => (name.as_ptr(), fmi2Type_fmi2CoSimulation, bad_guid.as_ptr()),
            3 => (name.as_ptr(), fmi2Type_fmi2CoSimulation, null_mut()),
            _ => (name.as_ptr(), fmi2Type_fmi2CoSimulation, good_guid.as_ptr()),
        };
        let resources = match variant % 3 {
            0 => null_mut(),
            1 => c"file:///tmp/fuzz%20resources/".as_ptr(),
            _ => c"not a URI".as_ptr(),
        };
        self.calls += 1;
        let c = unsafe {
            fmi2Instantiate(
                name_ptr,
                fmu_type,
                guid,
                resources,
                &functions,
                1,
                logging_on as fmi2Boolean,
            )
        };
        let should_work = variant % 8 >= 4;
        if c.is_null() {
            let logged = recorder
                .messages
                .lock()
                .unwrap()
                .iter()
                .any(|m| m.status == fmi2Status_fmi2Error && !m.text.is_empty());
            if !logged {
                fail(format!(
                    "fmi2Instantiate (variant {variant}) failed without an error log line"
                ));
            }
            if should_work {
                fail("fmi2Instantiate refused valid arguments".into());
            }
            return false;
        }
        if !should_work {
            unsafe { fmi2FreeInstance(c) };
            fail(format!(
                "fmi2Instantiate (variant {variant}) accepted invalid arguments"
            ));
        }
        self.slots[slot] = Some(Slot {
            c,
            recorder,
            time: 0.0,
            blind: false,
        });
        true
    }

    /// Test hook for the harness's own test: its checks no longer see the slot's log.
    pub fn drop_log_for_test(&mut self, slot: usize) {
        if let Some(s) = self.slots[slot].as_mut() {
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
            unsafe { fmi2FreeInstance(s.c) };
        }
    }

    fn free_state(&mut self, i: usize) {
        let (owner, mut st) = self.states.swap_remove(i);
        let s = self.slots[owner]
            .as_ref()
            .expect("states are freed before their instance");
        let mark = s.log_len();
        self.calls += 1;
        let status = unsafe { fmi2FreeFMUstate(s.c, &mut st) };
        s.check("fmi2FreeFMUstate", status, mark);
        if status != fmi2Status_fmi2OK || !st.is_null() {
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

    fn slot(&self, slot: usize) -> Option<&Slot> {
        self.slots[slot].as_ref()
    }

    /// Runs `f` on the slot's instance (if any) and checks its status.
    fn call(
        &mut self,
        slot: usize,
        func: &str,
        f: impl FnOnce(fmi2Component) -> fmi2Status,
    ) -> Option<fmi2Status> {
        let s = self.slots[slot].as_ref()?;
        let mark = s.log_len();
        self.calls += 1;
        let status = f(s.c);
        Some(s.check(func, status, mark))
    }

    /// The FMU's time if it reports one, else the time the master tracked.
    fn current_time(&mut self, slot: usize) -> f64 {
        let tracked = self.slots[slot].as_ref().expect("a live slot").time;
        let mut t = f64::NAN;
        // Not allowed before initialisation; that refusal is checked like any other.
        let st = self.call(slot, "fmi2GetRealStatus", |c| unsafe {
            fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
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

    fn get_reals(&mut self, slot: usize, vrs: &[u32]) {
        let mut values = vec![f64::NAN; vrs.len()];
        let st = self.call(slot, "fmi2GetReal", |c| unsafe {
            fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        });
        if st == Some(fmi2Status_fmi2OK) {
            for (r, x) in vrs.iter().zip(&values) {
                if !x.is_finite() {
                    fail(format!("fmi2GetReal(vr {r}) returned fmi2OK with {x}"));
                }
            }
        }
    }

    /// Gets a state from the slot's instance and checks its serialized round trip.
    fn get_state(&mut self, slot: usize, reuse: Option<usize>) {
        let mut st: fmi2FMUstate = match reuse {
            Some(i) if self.states.get(i).is_some_and(|s| s.0 == slot) => self.states[i].1,
            _ => null_mut(),
        };
        let fresh = st.is_null();
        let status = self.call(slot, "fmi2GetFMUstate", |c| unsafe {
            fmi2GetFMUstate(c, &mut st)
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
    fn round_trip(&mut self, slot: usize, st: fmi2FMUstate) {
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

    fn serialize(&mut self, slot: usize, st: fmi2FMUstate) -> Option<Vec<u8>> {
        let mut n = 0usize;
        let status = self.call(slot, "fmi2SerializedFMUstateSize", |c| unsafe {
            fmi2SerializedFMUstateSize(c, st, &mut n)
        })?;
        if status != fmi2Status_fmi2OK {
            return None;
        }
        let mut bytes = vec![0u8; n];
        let status = self.call(slot, "fmi2SerializeFMUstate", |c| unsafe {
            fmi2SerializeFMUstate(c, st, bytes.as_mut_ptr().cast(), n)
        })?;
        // One byte short must be refused (with a log line, checked in `call`).
        if n > 0 {
            let short = self.call(slot, "fmi2SerializeFMUstate", |c| unsafe {
                fmi2SerializeFMUstate(c, st, bytes.as_mut_ptr().cast(), n - 1)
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
        let status = self.call(slot, "fmi2DeSerializeFMUstate", |c| unsafe {
            fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut st)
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

    pub fn set_state(&mut self, slot: usize, st: fmi2FMUstate) -> Option<fmi2Status> {
        self.call(slot, "fmi2SetFMUstate", |c| unsafe {
            fmi2SetFMUstate(c, st)
        })
    }

    /// Steps from the FMU's current time; returns the status (None without an instance).
    pub fn step(&mut self, slot: usize, h: f64) -> Option<fmi2Status> {
        self.slot(slot)?;
        let t = self.current_time(slot);
        let status = self.call(slot, "fmi2DoStep", |c| unsafe { fmi2DoStep(c, t, h, 0) });
        if status == Some(fmi2Status_fmi2OK) {
            self.slots[slot].as_mut().unwrap().time = t + h;
        }
        status
    }

    pub fn get_outputs(&mut self, slot: usize) {
        self.get_reals(
            slot,
            &[
                vr::STRAIN,
                vr::TIP_DEFLECTION,
                vr::MOTOR_ANGLE,
                vr::MOTOR_SPEED,
                vr::ACTUATOR_MOMENT,
            ],
        );
    }

    /// Setup, enter and exit initialisation with default parameters.
    pub fn initialize(&mut self, slot: usize) -> bool {
        let ok = |s: Option<fmi2Status>| s == Some(fmi2Status_fmi2OK);
        ok(self.call(slot, "fmi2SetupExperiment", |c| unsafe {
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)
        })) && ok(self.call(slot, "fmi2EnterInitializationMode", |c| unsafe {
            fmi2EnterInitializationMode(c)
        })) && ok(self.call(slot, "fmi2ExitInitializationMode", |c| unsafe {
            fmi2ExitInitializationMode(c)
        }))
    }

    /// One FMI call decoded from the input.
    pub fn op(&mut self, input: &mut Input) {
        let code = input.byte();
        let slot = (code >> 7) as usize;
        if self.slots[slot].is_none() && !code.is_multiple_of(32) {
            // Most operations need an instance: make one as a master would.
            self.instantiate(slot, 4, false);
        }
        match code % 32 {
            0 => {
                let variant = input.byte();
                self.instantiate(slot, variant, variant & 0x40 != 0);
            }
            1 => {
                let leave = input.byte() & 1 != 0;
                self.free_instance_leaving_states(slot, leave);
            }
            2 => {
                let (start, stop) = (input.real(), input.real());
                let defined = input.byte() & 1;
                let tol = input.real();
                let status = self.call(slot, "fmi2SetupExperiment", |c| unsafe {
                    fmi2SetupExperiment(c, 1, tol, start, defined as fmi2Boolean, stop)
                });
                if status == Some(fmi2Status_fmi2OK) {
                    self.slots[slot].as_mut().unwrap().time = start;
                }
            }
            3 => {
                self.call(slot, "fmi2EnterInitializationMode", |c| unsafe {
                    fmi2EnterInitializationMode(c)
                });
            }
            4 => {
                self.call(slot, "fmi2ExitInitializationMode", |c| unsafe {
                    fmi2ExitInitializationMode(c)
                });
            }
            5 | 6 => {
                let n = 1 + input.byte() as usize % 3;
                let vrs: Vec<u32> = (0..n).map(|_| input.value_reference()).collect();
                let values: Vec<f64> = (0..n).map(|_| input.real()).collect();
                self.call(slot, "fmi2SetReal", |c| unsafe {
                    fmi2SetReal(c, vrs.as_ptr(), n, values.as_ptr())
                });
            }
            7 => {
                let n = input.byte() as usize % 4;
                let vrs: Vec<u32> = (0..n).map(|_| input.value_reference()).collect();
                self.get_reals(slot, &vrs);
            }
            8 => {
                let n = 1 + input.byte() as usize % 2;
                let vrs: Vec<u32> = (0..n).map(|_| input.value_reference()).collect();
                let values: Vec<i32> = (0..n).map(|_| input.integer()).collect();
                self.call(slot, "fmi2SetInteger", |c| unsafe {
                    fmi2SetInteger(c, vrs.as_ptr(), n, values.as_ptr())
                });
            }
            9 => {
                let r = input.value_reference();
                let mut x = 0;
                self.call(slot, "fmi2GetInteger", |c| unsafe {
                    fmi2GetInteger(c, &r, 1, &mut x)
                });
            }
            10 => {
                let r = input.value_reference();
                let b = input.byte() as fmi2Boolean - 1;
                self.call(slot, "fmi2SetBoolean", |c| unsafe {
                    fmi2SetBoolean(c, &r, 1, &b)
                });
            }
            11 => {
                let r = input.value_reference();
                let mut b = 0;
                self.call(slot, "fmi2GetBoolean", |c| unsafe {
                    fmi2GetBoolean(c, &r, 1, &mut b)
                });
            }
            12..=15 => {
                // Steps at the FMU's time (the usual case) or at another point.
                let how = input.byte();
                let h = input.step_size();
                let t = match how % 8 {
                    0 => input.real(),
                    1 => self.current_time(slot) + 1e-12,
                    2 => self.current_time(slot) + 1.0,
                    _ => self.current_time(slot),
                };
                let status = self.call(slot, "fmi2DoStep", |c| unsafe {
                    fmi2DoStep(c, t, h, how as fmi2Boolean & 1)
                });
                if status == Some(fmi2Status_fmi2OK) {
                    self.slots[slot].as_mut().unwrap().time = t + h;
                    self.get_outputs(slot);
                }
            }
            16 => {
                let reuse = input.byte() as usize;
                self.get_state(slot, (reuse < 64).then_some(reuse % 8));
            }
            17 => {
                if !self.states.is_empty() {
                    let i = input.byte() as usize % self.states.len();
                    // A state of either instance (both are instances of this FMU).
                    self.set_state(slot, self.states[i].1);
                }
            }
            18 => {
                if !self.states.is_empty() {
                    let i = input.byte() as usize % self.states.len();
                    let owner = self.states[i].0;
                    if self.slots[owner].is_some() {
                        self.free_state(i);
                    }
                }
            }
            19 => {
                if !self.states.is_empty() {
                    let i = input.byte() as usize % self.states.len();
                    let (owner, st) = self.states[i];
                    if self.slots[owner].is_some() {
                        self.round_trip(owner, st);
                    }
                }
            }
            20 => {
                // Bytes from the input as a serialized state, then set it if accepted.
                let n = input.byte() as usize;
                let bytes = input.bytes(n).to_vec();
                if let Some(st) = self.deserialize(slot, &bytes) {
                    self.set_state(slot, st);
                }
            }
            21 => {
                self.call(slot, "fmi2Reset", |c| unsafe { fmi2Reset(c) });
                if let Some(s) = self.slots[slot].as_mut() {
                    s.time = 0.0;
                }
            }
            22 => {
                self.call(slot, "fmi2Terminate", |c| unsafe { fmi2Terminate(c) });
            }
            23 => {
                let r = input.value_reference();
                let order = input.integer();
                let x = input.real();
                self.call(slot, "fmi2SetRealInputDerivatives", |c| unsafe {
                    fmi2SetRealInputDerivatives(c, &r, 1, &order, &x)
                });
            }
            24 => {
                let on = input.byte();
                let n = input.byte() as usize % 3;
                let names: Vec<CString> = (0..n)
                    .map(|_| {
                        let b = input.byte() as usize;
                        match LOG_CATEGORIES.get(b % (LOG_CATEGORIES.len() + 1)) {
                            Some(name) => CString::new(*name).unwrap(),
                            None => CString::new("logNothing").unwrap(),
                        }
                    })
                    .collect();
                let ptrs: Vec<*const c_char> = names.iter().map(|s| s.as_ptr()).collect();
                self.call(slot, "fmi2SetDebugLogging", |c| unsafe {
                    fmi2SetDebugLogging(c, on as fmi2Boolean & 1, ptrs.len(), ptrs.as_ptr())
                });
            }
            25 => {
                let r = input.value_reference();
                let mut s: fmi2String = std::ptr::null();
                self.call(slot, "fmi2GetString", |c| unsafe {
                    fmi2GetString(c, &r, 1, &mut s)
                });
                let v = c"text".as_ptr();
                self.call(slot, "fmi2SetString", |c| unsafe {
                    fmi2SetString(c, &r, 1, &v)
                });
            }
            26 => {
                let kind = input.byte() as fmi2StatusKind % 5;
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
            27 => {
                let r = input.value_reference();
                let order = 1;
                let mut x = 0.0;
                self.call(slot, "fmi2GetRealOutputDerivatives", |c| unsafe {
                    fmi2GetRealOutputDerivatives(c, &r, 1, &order, &mut x)
                });
                self.call(slot, "fmi2GetDirectionalDerivative", |c| unsafe {
                    fmi2GetDirectionalDerivative(c, &r, 1, &r, 1, &1.0, &mut x)
                });
            }
            28 => {
                self.initialize(slot);
            }
            29 => {
                // A few steps with a varying input, as a simulation would make them.
                let n = 1 + input.byte() as usize % 16;
                let amplitude = input.real();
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
            30 => {
                // Null and zero-length arguments where the standard allows a caller to err.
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
            _ => self.get_outputs(slot),
        }
    }
}

/// Target `call_sequence`: the input is a sequence of FMI calls.
pub fn call_sequence(data: &[u8]) {
    let mut input = Input::new(data);
    let mut master = Master::new();
    let mut ops = 0;
    while !input.is_empty() && ops < 256 {
        master.op(&mut input);
        ops += 1;
    }
    master.finish();
}

/// The serialized-state header this FMU writes, for `payload`.
pub fn state_header(payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(GUID.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

/// Target `deserialize_state`: arbitrary bytes through fmi2DeSerializeFMUstate on an
/// initialised instance that has stepped; if accepted, the state is set and stepped.
///
/// First byte: bit 0 set = the rest is a payload behind a correct header (so the fuzzer
/// explores the postcard payload rather than the header); clear = the rest as it is.
/// Bit 1: the instance is Model I instead of Model II; bit 2: geometric stiffening.
pub fn deserialize_state(data: &[u8]) {
    let mut master = Master::new();
    let mode = data.first().copied().unwrap_or(0);
    let rest = data.get(1..).unwrap_or(&[]);
    assert!(master.instantiate(0, 4, mode & 8 != 0));
    let setup = |m: &mut Master| {
        let s = m.slots[0].as_ref().unwrap();
        let model: fmi2Integer = if mode & 2 != 0 { 1 } else { 2 };
        let stiff: fmi2Boolean = (mode & 4 != 0) as fmi2Boolean;
        unsafe {
            assert_eq!(
                fmi2SetInteger(s.c, &vr::MODEL, 1, &model),
                fmi2Status_fmi2OK
            );
            assert_eq!(
                fmi2SetBoolean(s.c, &vr::GEOMETRIC_STIFFENING, 1, &stiff),
                fmi2Status_fmi2OK
            );
        }
    };
    setup(&mut master);
    assert!(master.initialize(0), "default initialisation");
    let a = 30.0;
    master.call(0, "fmi2SetReal", |c| unsafe {
        fmi2SetReal(c, &vr::MOTOR_ACCELERATION, 1, &a)
    });
    for _ in 0..3 {
        assert_eq!(master.step(0, 1e-3), Some(fmi2Status_fmi2OK));
    }
    let bytes = if mode & 1 != 0 {
        state_header(rest)
    } else {
        rest.to_vec()
    };
    if let Some(st) = master.deserialize(0, &bytes) {
        // An accepted state round-trips and can be set; then the instance must behave.
        master.round_trip(0, st);
        if master.set_state(0, st) == Some(fmi2Status_fmi2OK) {
            master.get_outputs(0);
            for h in [1e-3, 1e-3, 0.01] {
                if master.step(0, h) != Some(fmi2Status_fmi2OK) {
                    break;
                }
                master.get_outputs(0);
            }
        }
    }
    master.finish();
}
