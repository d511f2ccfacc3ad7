//! Seeds of the `call_sequence` target, written as operations (`write_seeds` in
//! tests/fuzz_regression.rs turns them into fuzz/seeds/call_sequence/), and helpers to write
//! operations readably.

use flexible_link_piezo::{vr, VARIABLES};

use super::op::*;

/// The value reference `r` as the description's variable it is.
///
/// # Panics
/// If no variable has it.
pub fn var(r: u32) -> Vr {
    let i = VARIABLES
        .iter()
        .position(|v| v.vr == r)
        .expect("a described vr");
    Vr::Described(i as u8)
}

/// `x` as one of the interesting Reals.
///
/// # Panics
/// If `x` is not in [`Real::TABLE`].
pub fn real(x: f64) -> Real {
    let i = Real::TABLE.iter().position(|t| t.to_bits() == x.to_bits());
    Real::Interesting(i.expect("a tabled value") as u8)
}

/// fmi2DoStep at the FMU's time.
pub fn step_now(slot: Slot, h: StepSize) -> Op {
    Op::DoStep {
        slot,
        at: StepPoint::Now,
        h,
        no_set_prior: true,
    }
}

/// Short call sequences a campaign starts from: the usual lifecycle, rollback, two instances,
/// Model I, absurd steps, non-finite inputs and a spin-up to divergence.
pub fn call_sequence_seeds() -> Vec<(&'static str, Vec<Op>)> {
    use Slot::{First as A, Second as B};
    let run = |slot, steps, amplitude| Op::Run {
        slot,
        steps,
        amplitude: real(amplitude),
    };
    let ms = StepSize::Usual(0);
    vec![
        (
            "init-run",
            vec![Op::Initialize(A), run(A, 15, 1.0), Op::GetOutputs(A)],
        ),
        (
            "state-rollback",
            vec![
                Op::Initialize(A),
                run(A, 8, 1.0),
                Op::GetState(A, Some(0)),
                run(A, 8, 1.0),
                Op::SetState(A, 0),
                run(A, 4, 1.0),
                Op::RoundTrip(A, 0),
                Op::FreeState(A, 0),
            ],
        ),
        (
            "two-instances",
            vec![
                Op::Initialize(A),
                Op::Initialize(B),
                run(A, 8, 1.0),
                run(B, 8, 10.0),
                Op::GetState(A, Some(0)),
                Op::SetState(B, 0),
                Op::SetState(A, 0),
                Op::FreeInstance {
                    slot: A,
                    leave_states: true,
                },
            ],
        ),
        (
            "params-model-i",
            vec![
                Op::SetInteger(A, vec![(var(vr::MODEL), Integer::Usual(0))]),
                Op::SetBoolean(A, var(vr::GEOMETRIC_STIFFENING), 1),
                Op::Initialize(A),
                run(A, 15, 10.0),
                Op::Terminate(A),
                Op::GetOutputs(A),
                Op::Reset(A),
                Op::Initialize(A),
            ],
        ),
        (
            "bad-steps",
            [8, 9, 10, 11]
                .map(|i| step_now(A, StepSize::Usual(i)))
                .into_iter()
                .chain([
                    Op::Initialize(A),
                    Op::DoStep {
                        slot: A,
                        at: StepPoint::At(real(-1e300)),
                        h: StepSize::Usual(8),
                        no_set_prior: false,
                    },
                    step_now(A, StepSize::Raw(5e153)),
                ])
                .collect(),
        ),
        (
            "nan-inputs",
            vec![
                Op::Initialize(A),
                Op::SetReal(A, vec![(var(vr::MOTOR_ACCELERATION), real(f64::NAN))]),
                Op::SetReal(A, vec![(var(vr::ACTUATOR_VOLTAGE), real(f64::INFINITY))]),
                Op::SetInputDerivative {
                    slot: A,
                    vr: var(vr::MOTOR_ACCELERATION),
                    order: Integer::Usual(0),
                    value: real(1.0),
                },
                Op::SetInputDerivative {
                    slot: A,
                    vr: var(vr::ACTUATOR_VOLTAGE),
                    order: Integer::Usual(0),
                    value: real(f64::NAN),
                },
                step_now(A, ms),
            ],
        ),
        (
            "spin-divergence",
            vec![
                Op::Initialize(A),
                Op::SetReal(A, vec![(var(vr::MOTOR_ACCELERATION), real(-250.0))]),
                run(A, 15, 10.0),
                run(A, 15, 10.0),
                Op::GetState(A, Some(0)),
                step_now(A, ms),
            ],
        ),
        (
            "lifecycle",
            vec![
                Op::Instantiate {
                    slot: A,
                    arguments: InstanceArguments::Valid,
                    resources: ResourceLocation::FileUri,
                    logging_on: true,
                },
                Op::SetupExperiment {
                    slot: A,
                    tolerance: real(1.0),
                    start: real(0.0),
                    stop_defined: true,
                    stop: real(10.0),
                },
                Op::ExitInitializationMode(A),
                Op::Terminate(A),
                Op::Reset(A),
                Op::EnterInitializationMode(A),
                Op::ExitInitializationMode(A),
                run(A, 4, 1.0),
                Op::FreeInstance {
                    slot: A,
                    leave_states: false,
                },
                Op::Initialize(A),
            ],
        ),
    ]
}
