//! The six probes, each run in a child process: a handle the FMU did not hand out, or freed,
//! is refused with the message the probe expects, and nothing is read through it.

use fmi2_export::fmi_sys::fmi2::*;

// The C functions export_fmi2! defines in `clock`, and the helpers.
use crate::clock::*;

/// Probe `name`, in the child process: asserts the refusal and prints the message.
pub fn run_probe(name: &str) {
    unsafe {
        match name {
            // 1: the state itself where a pointer to it belongs (fmusim 0.0.39's
            // --final-fmu-state-file does this). The state stays live and usable.
            "free-state-handle-itself" => {
                let c = instance("a");
                let mut s = get_state(c);
                take_log();
                expect_refusal(
                    fmi2FreeFMUstate(c, s.cast()),
                    "a",
                    &format!(
                        "fmi2FreeFMUstate: FMUstate* = {:#x} is a live state handle, not a \
                         pointer to one: the master passed the state where a pointer to it \
                         belongs (the state is left as it was)",
                        s as usize
                    ),
                );
                assert_eq!(fmi2SetFMUstate(c, s), OK);
                assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
                assert!(s.is_null());
                fmi2FreeInstance(c);
            }
            // 2: a state already freed.
            "set-freed-state" => {
                let c = instance("a");
                let mut s = get_state(c);
                let freed = s;
                assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
                take_log();
                expect_refusal(
                    fmi2SetFMUstate(c, freed),
                    "a",
                    &format!(
                        "fmi2SetFMUstate: FMUstate {:#x} was freed (by fmi2FreeFMUstate or \
                         fmi2FreeInstance)",
                        freed as usize
                    ),
                );
                fmi2FreeInstance(c);
            }
            // 3: a pointer to 64 zero bytes.
            "set-zeros" => {
                let c = instance("a");
                let mut zeros = [0u8; 64];
                let p: fmi2FMUstate = zeros.as_mut_ptr().cast();
                take_log();
                expect_refusal(
                    fmi2SetFMUstate(c, p),
                    "a",
                    &format!(
                        "fmi2SetFMUstate: FMUstate {:#x} is not a state of this FMU (never \
                         handed out by it)",
                        p as usize
                    ),
                );
                assert_eq!(zeros, [0u8; 64], "nothing is written through it either");
                fmi2FreeInstance(c);
            }
            // 4: a pointer into unmapped memory.
            "set-unmapped" => {
                let c = instance("a");
                take_log();
                expect_refusal(
                    fmi2SetFMUstate(c, 0x10 as fmi2FMUstate),
                    "a",
                    "fmi2SetFMUstate: FMUstate 0x10 is not a state of this FMU (never handed \
                     out by it)",
                );
                fmi2FreeInstance(c);
            }
            // 5: a component that is no instance: the message goes through the live one's
            // logger.
            "step-unmapped" => {
                let c = instance("live");
                take_log();
                expect_refusal(
                    fmi2DoStep(0x10 as fmi2Component, 0.0, 1.0, 1),
                    "live",
                    "fmi2DoStep: component 0x10 is not an instance of this FMU (fmi2Instantiate \
                     never returned it); the call is refused",
                );
                assert_eq!(time(c), 0.0, "the live instance did not step");
                fmi2FreeInstance(c);
            }
            // 6: a freed component, while another instance is live (it carries the message).
            "step-freed" => {
                let old = instance("old");
                let live = instance("live");
                fmi2FreeInstance(old);
                take_log();
                expect_refusal(
                    fmi2DoStep(old, 0.0, 1.0, 1),
                    "live",
                    &format!(
                        "fmi2DoStep: component {:#x} was freed by fmi2FreeInstance; the call \
                         is refused",
                        old as usize
                    ),
                );
                fmi2FreeInstance(live);
            }
            // 6 with no live instance left: the message goes to standard error.
            "step-freed-alone" => {
                let c = instance("only");
                fmi2FreeInstance(c);
                take_log();
                assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), ERROR);
                assert_eq!(take_log(), []);
                println!("component {:#x}", c as usize);
            }
            // fmi2FreeInstance twice: the second is refused, nothing freed twice.
            "free-instance-twice" => {
                let c = instance("twice");
                let keep = instance("keep");
                let _left = get_state(c);
                fmi2FreeInstance(c);
                take_log();
                fmi2FreeInstance(c);
                assert_eq!(
                    take_log(),
                    [(
                        "keep".to_string(),
                        format!(
                            "fmi2FreeInstance: component {:#x} was freed by fmi2FreeInstance; \
                             the call is refused",
                            c as usize
                        )
                    )]
                );
                fmi2FreeInstance(keep);
            }
            other => panic!("no probe {other}"),
        }
    }
    println!("probe {name} passed");
}
