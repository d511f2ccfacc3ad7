//! Seeds of both targets for any FMU: `call_sequence` ones written as operations, and real
//! serialized states for `deserialize_state` (`write_seeds` in tests/fuzz_regression.rs turns
//! them into fuzz/seeds/<package>/<target>/), and helpers to write operations readably.

use fmi2_export::{Causality, Type};

use super::api::FuzzFmu;
use super::master::Master;
use super::op::*;
use super::{set_inputs, set_parameters};

/// The variable named `name` of `fmu` as a described value reference.
///
/// # Panics
/// If `fmu` declares no such variable.
pub fn var(fmu: &FuzzFmu, name: &str) -> Vr {
    let i = fmu
        .variables()
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("{} declares no variable {name:?}", fmu.model_identifier()));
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

/// The described variables of `fmu` of this type and causality, as operation arguments.
fn described(fmu: &FuzzFmu, ty: Type, causality: Causality) -> Vec<Vr> {
    (0..fmu.variables().len())
        .filter(|&i| fmu.variables()[i].ty == ty && fmu.variables()[i].causality == causality)
        .map(|i| Vr::Described(i as u8))
        .collect()
}

/// Short call sequences a campaign on `fmu` starts from: the usual lifecycle, rollback, two
/// instances, parameters at their bounds, absurd steps, non-finite inputs and a hard drive.
pub fn call_sequence_seeds(fmu: &FuzzFmu) -> Vec<(&'static str, Vec<Op>)> {
    use Slot::{First as A, Second as B};
    let run = |slot, steps, amplitude| Op::Run {
        slot,
        steps,
        amplitude: real(amplitude),
    };
    let ms = StepSize::Usual(0);
    let inputs = described(fmu, Type::Real, Causality::Input);
    let set_inputs = |x: f64| Op::SetReal(A, inputs.iter().map(|&r| (r, real(x))).collect());
    // Every Integer parameter at its bounds (table entries 0..=8 cover 0, ±1, 2, 3 and the
    // plant's mesh bounds), every Boolean parameter on.
    let integers = described(fmu, Type::Integer, Causality::Parameter);
    let booleans = described(fmu, Type::Boolean, Causality::Parameter);
    let mut params: Vec<Op> = integers
        .iter()
        .map(|&r| Op::SetInteger(A, vec![(r, Integer::Usual(0))]))
        .chain(booleans.iter().map(|&r| Op::SetBoolean(A, r, 1)))
        .collect();
    params.extend([
        Op::Initialize(A),
        run(A, 15, 10.0),
        Op::Terminate(A),
        Op::GetOutputs(A),
        Op::Reset(A),
        Op::Initialize(A),
    ]);
    let mut nan_inputs = vec![
        Op::Initialize(A),
        set_inputs(f64::NAN),
        set_inputs(f64::INFINITY),
    ];
    for &r in &inputs {
        nan_inputs.push(Op::SetInputDerivative {
            slot: A,
            vr: r,
            order: Integer::Usual(0),
            value: real(f64::NAN),
        });
    }
    nan_inputs.push(step_now(A, ms));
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
        ("params-at-bounds", params),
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
                    step_now(A, StepSize::Usual(2)),
                ])
                .collect(),
        ),
        ("nan-inputs", nan_inputs),
        (
            "hard-drive",
            vec![
                Op::Initialize(A),
                set_inputs(-250.0),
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

/// Real serialized states of `fmu` in every phase (instantiated, initialising, stepped,
/// terminated), for each parameter choice of `deserialize_state`'s mode bits 1 and 2; each
/// with the mode byte it was made under.
pub fn state_seeds(fmu: FuzzFmu) -> Vec<(u8, Vec<u8>)> {
    let mut out = Vec::new();
    for mode in [0u8, 2, 4, 6] {
        let mut m = Master::new(fmu);
        assert!(
            m.instantiate_valid(0),
            "{}: fmi2Instantiate",
            fmu.model_identifier()
        );
        set_parameters(&mut m, 0, mode);
        out.push((mode, m.serialized_state(0)));
        assert!(
            m.initialize(0),
            "{}: initialisation",
            fmu.model_identifier()
        );
        out.push((mode, m.serialized_state(0)));
        set_inputs(&mut m, 0, 40.0);
        for _ in 0..20 {
            m.step(0, 1e-3);
        }
        out.push((mode, m.serialized_state(0)));
        m.terminate(0);
        out.push((mode, m.serialized_state(0)));
        m.finish();
    }
    out
}
