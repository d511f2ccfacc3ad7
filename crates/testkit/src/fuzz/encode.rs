//! The inverse of `arbitrary`'s decoding of [`Op`] sequences: the bytes that decode to given
//! operations, for writing seed and corpus files from readable lists of operations.
//!
//! It follows arbitrary 1.x's layout: an enum is a little-endian u32 `x` selecting variant
//! `(x · count) >> 32`, then its fields in order; integers and floats are their little-endian
//! bytes; a bool and an `Option` tag are a byte whose bit 0 is the value; a `Vec` is each element
//! behind a byte 1, ended by a byte 0. `tests` in this module check that decoding the encoding
//! gives the operations back, for every variant, so a change of that layout fails there.

use super::op::*;

/// Appends the bytes that `arbitrary` decodes to `self`.
pub trait Encode {
    /// Appends the encoding to `out`.
    fn encode(&self, out: &mut Vec<u8>);
}

/// The bytes of a `call_sequence` input that decodes to `ops`.
pub fn encode_ops(ops: &[Op]) -> Vec<u8> {
    let mut out = Vec::new();
    for op in ops {
        true.encode(&mut out);
        op.encode(&mut out);
    }
    out
}

/// Variant `index` of an enum of `count` variants.
fn variant(out: &mut Vec<u8>, index: u64, count: u64) {
    let x = (index << 32).div_ceil(count);
    out.extend_from_slice(&(x as u32).to_le_bytes());
}

impl Encode for bool {
    fn encode(&self, out: &mut Vec<u8>) {
        out.push(*self as u8);
    }
}

impl Encode for u8 {
    fn encode(&self, out: &mut Vec<u8>) {
        out.push(*self);
    }
}

macro_rules! le_bytes {
    ($($t:ty),*) => {$(
        impl Encode for $t {
            fn encode(&self, out: &mut Vec<u8>) {
                out.extend_from_slice(&self.to_le_bytes());
            }
        }
    )*};
}
le_bytes!(i32, u32, f64);

impl<T: Encode> Encode for Option<T> {
    fn encode(&self, out: &mut Vec<u8>) {
        self.is_some().encode(out);
        if let Some(x) = self {
            x.encode(out);
        }
    }
}

impl<T: Encode> Encode for Vec<T> {
    fn encode(&self, out: &mut Vec<u8>) {
        for x in self {
            true.encode(out);
            x.encode(out);
        }
        false.encode(out);
    }
}

impl<A: Encode, B: Encode> Encode for (A, B) {
    fn encode(&self, out: &mut Vec<u8>) {
        self.0.encode(out);
        self.1.encode(out);
    }
}

impl Encode for StateBytes {
    fn encode(&self, out: &mut Vec<u8>) {
        assert!(self.0.len() <= 255, "a state's bytes are at most 255");
        out.push(self.0.len() as u8);
        out.extend_from_slice(&self.0);
    }
}

/// Encode for a fieldless enum: its variant index.
macro_rules! unit_enum {
    ($($t:ty = $count:expr),*) => {$(
        impl Encode for $t {
            fn encode(&self, out: &mut Vec<u8>) {
                variant(out, *self as u64, $count);
            }
        }
    )*};
}
unit_enum!(Slot = 2, InstanceArguments = 5, ResourceLocation = 3);

/// Encode for an enum whose variants all have one field: index, then the field.
macro_rules! one_field_enum {
    ($t:ident { $($v:ident),* }) => {
        impl Encode for $t {
            fn encode(&self, out: &mut Vec<u8>) {
                let names = [$(stringify!($v)),*];
                let mut i = 0u64;
                $(
                    if let $t::$v(x) = self {
                        variant(out, i, names.len() as u64);
                        x.encode(out);
                        return;
                    }
                    i += 1;
                )*
                unreachable!("{} variants, {i} tried", names.len());
            }
        }
    };
}
one_field_enum!(Real { Interesting, Raw });
one_field_enum!(StepSize { Usual, Raw });
one_field_enum!(Integer { Usual, Raw });
one_field_enum!(Vr { Described, Unknown });

impl Encode for LogCategory {
    fn encode(&self, out: &mut Vec<u8>) {
        match self {
            LogCategory::Described(i) => {
                variant(out, 0, 2);
                i.encode(out);
            }
            LogCategory::Unknown => variant(out, 1, 2),
        }
    }
}

impl Encode for StepPoint {
    fn encode(&self, out: &mut Vec<u8>) {
        match self {
            StepPoint::Now => variant(out, 0, 4),
            StepPoint::JustAfter => variant(out, 1, 4),
            StepPoint::OneSecondLater => variant(out, 2, 4),
            StepPoint::At(t) => {
                variant(out, 3, 4);
                t.encode(out);
            }
        }
    }
}

/// The number of [`Op`] variants.
const OPS: u64 = 28;

impl Encode for Op {
    fn encode(&self, out: &mut Vec<u8>) {
        let v = |out: &mut Vec<u8>, i| variant(out, i, OPS);
        match self {
            Op::Instantiate {
                slot,
                arguments,
                resources,
                logging_on,
            } => {
                v(out, 0);
                (*slot, *arguments).encode(out);
                (*resources, *logging_on).encode(out);
            }
            Op::FreeInstance { slot, leave_states } => {
                v(out, 1);
                (*slot, *leave_states).encode(out);
            }
            Op::SetupExperiment {
                slot,
                tolerance,
                start,
                stop_defined,
                stop,
            } => {
                v(out, 2);
                (*slot, *tolerance).encode(out);
                (*start, *stop_defined).encode(out);
                stop.encode(out);
            }
            Op::EnterInitializationMode(s) => {
                v(out, 3);
                s.encode(out)
            }
            Op::ExitInitializationMode(s) => {
                v(out, 4);
                s.encode(out)
            }
            Op::SetReal(s, xs) => {
                v(out, 5);
                s.encode(out);
                xs.encode(out)
            }
            Op::GetReal(s, rs) => {
                v(out, 6);
                s.encode(out);
                rs.encode(out)
            }
            Op::SetInteger(s, xs) => {
                v(out, 7);
                s.encode(out);
                xs.encode(out)
            }
            Op::GetInteger(s, r) => {
                v(out, 8);
                s.encode(out);
                r.encode(out)
            }
            Op::SetBoolean(s, r, b) => {
                v(out, 9);
                (*s, *r).encode(out);
                b.encode(out);
            }
            Op::GetBoolean(s, r) => {
                v(out, 10);
                s.encode(out);
                r.encode(out)
            }
            Op::DoStep {
                slot,
                at,
                h,
                no_set_prior,
            } => {
                v(out, 11);
                (*slot, *at).encode(out);
                (*h, *no_set_prior).encode(out);
            }
            Op::GetState(s, i) => {
                v(out, 12);
                s.encode(out);
                i.encode(out)
            }
            Op::SetState(s, i) => {
                v(out, 13);
                s.encode(out);
                i.encode(out)
            }
            Op::FreeState(s, i) => {
                v(out, 14);
                s.encode(out);
                i.encode(out)
            }
            Op::RoundTrip(s, i) => {
                v(out, 15);
                s.encode(out);
                i.encode(out)
            }
            Op::Deserialize(s, b) => {
                v(out, 16);
                s.encode(out);
                b.encode(out)
            }
            Op::Reset(s) => {
                v(out, 17);
                s.encode(out)
            }
            Op::Terminate(s) => {
                v(out, 18);
                s.encode(out)
            }
            Op::SetInputDerivative {
                slot,
                vr,
                order,
                value,
            } => {
                v(out, 19);
                (*slot, *vr).encode(out);
                (*order, *value).encode(out);
            }
            Op::SetDebugLogging {
                slot,
                on,
                categories,
            } => {
                v(out, 20);
                (*slot, *on).encode(out);
                categories.encode(out);
            }
            Op::Strings(s, r) => {
                v(out, 21);
                s.encode(out);
                r.encode(out)
            }
            Op::StatusQueries(s, k) => {
                v(out, 22);
                s.encode(out);
                k.encode(out)
            }
            Op::Derivatives(s, r) => {
                v(out, 23);
                s.encode(out);
                r.encode(out)
            }
            Op::Initialize(s) => {
                v(out, 24);
                s.encode(out)
            }
            Op::Run {
                slot,
                steps,
                amplitude,
            } => {
                v(out, 25);
                (*slot, *steps).encode(out);
                amplitude.encode(out);
            }
            Op::NullArguments(s) => {
                v(out, 26);
                s.encode(out)
            }
            Op::GetOutputs(s) => {
                v(out, 27);
                s.encode(out)
            }
        }
    }
}

/// [`variant`], for the module's tests.
#[cfg(test)]
pub(super) fn variant_for_test(out: &mut Vec<u8>, index: u64, count: u64) {
    variant(out, index, count);
}
