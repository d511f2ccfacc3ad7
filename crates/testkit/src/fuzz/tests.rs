//! The encoder is the inverse of `arbitrary`'s decoding, for every operation.

use super::*;

/// One operation of every kind, with every field away from its zero encoding where it has one.
fn one_of_each() -> Vec<Op> {
    let s = Slot::Second;
    let r = Real::Raw(-2.5);
    let i = Real::Interesting(9);
    vec![
        Op::Instantiate {
            slot: s,
            arguments: InstanceArguments::NullGuid,
            resources: ResourceLocation::NotUri,
            logging_on: true,
        },
        Op::FreeInstance {
            slot: s,
            leave_states: true,
        },
        Op::SetupExperiment {
            slot: s,
            tolerance: i,
            start: r,
            stop_defined: true,
            stop: Real::Raw(f64::NAN),
        },
        Op::EnterInitializationMode(s),
        Op::ExitInitializationMode(s),
        Op::SetReal(s, vec![(Vr::Described(7), r), (Vr::Unknown(99), i)]),
        Op::GetReal(s, vec![Vr::Unknown(u32::MAX), Vr::Described(255)]),
        Op::SetInteger(s, vec![(Vr::Described(3), Integer::Raw(-7))]),
        Op::GetInteger(s, Vr::Described(1)),
        Op::SetBoolean(s, Vr::Unknown(2), -1),
        Op::GetBoolean(s, Vr::Described(2)),
        Op::DoStep {
            slot: s,
            at: StepPoint::At(r),
            h: StepSize::Raw(5e153),
            no_set_prior: true,
        },
        Op::DoStep {
            slot: s,
            at: StepPoint::OneSecondLater,
            h: StepSize::Usual(3),
            no_set_prior: false,
        },
        Op::GetState(s, Some(3)),
        Op::GetState(s, None),
        Op::SetState(s, 200),
        Op::FreeState(s, 5),
        Op::RoundTrip(s, 6),
        Op::Deserialize(s, StateBytes(vec![1, 2, 3, 255])),
        Op::Reset(s),
        Op::Terminate(s),
        Op::SetInputDerivative {
            slot: s,
            vr: Vr::Described(4),
            order: Integer::Usual(5),
            value: i,
        },
        Op::SetDebugLogging {
            slot: s,
            on: true,
            categories: vec![LogCategory::Described(2), LogCategory::Unknown],
        },
        Op::Strings(s, Vr::Unknown(1000)),
        Op::StatusQueries(s, 4),
        Op::Derivatives(s, Vr::Described(0)),
        Op::Initialize(s),
        Op::Run {
            slot: s,
            steps: 15,
            amplitude: r,
        },
        Op::NullArguments(s),
        Op::GetOutputs(Slot::First),
    ]
}

#[test]
fn decoding_the_encoding_gives_every_operation_back() {
    let ops = one_of_each();
    let bytes = encode_ops(&ops);
    let back = decode_ops(&bytes);
    // Debug shows every field (f64 too, NaN included), so equal texts are equal operations.
    assert_eq!(format!("{back:?}"), format!("{ops:?}"));
    assert_eq!(encode_ops(&back), bytes);
}

#[test]
fn every_variant_index_is_its_own_inverse() {
    // Direct check of the enum selector against arbitrary's rule (x · count) >> 32.
    for count in [2u64, 3, 4, 5, 28, 1000] {
        for index in 0..count {
            let mut out = Vec::new();
            encode::variant_for_test(&mut out, index, count);
            let x = u32::from_le_bytes(out.try_into().unwrap()) as u64;
            assert_eq!((x * count) >> 32, index, "variant {index} of {count}");
        }
    }
}

#[test]
fn a_sequence_ends_at_a_clear_bit_or_the_end() {
    let one = encode_ops(&[Op::Initialize(Slot::First)]);
    assert_eq!(decode_ops(&one).len(), 1);
    let mut stopped = one.clone();
    stopped.push(0);
    stopped.extend_from_slice(&one);
    assert_eq!(decode_ops(&stopped).len(), 1);
    assert!(decode_ops(&[]).is_empty());
    let many: Vec<u8> = std::iter::repeat_n(one, MAX_OPS + 5).flatten().collect();
    assert_eq!(decode_ops(&many).len(), MAX_OPS);
}
