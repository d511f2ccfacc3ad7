//! Which FMI 2.0 variables become one FMI 3.0 array variable (see [`super`] for the rule),
//! and the value reference of `time`.

use std::collections::HashSet;

use crate::description::{ModelDescription, Variable};

/// One array variable of the FMI 3.0 description: the FMI 2.0 variables `first..first + len`
/// (document positions) with value references `vr..vr + len`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Array {
    /// The array's name (the elements' common base, `natural_frequency`).
    pub name: String,
    /// Its value reference: the first element's.
    pub vr: u32,
    /// How many elements.
    pub len: usize,
    /// The document position of the first element in the FMI 2.0 description.
    pub first: usize,
}

/// How the FMI 2.0 variables map to FMI 3.0 ones.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Plan {
    /// The value reference of `time`, the independent variable.
    pub time_vr: u32,
    /// The arrays, in document order.
    pub arrays: Vec<Array>,
}

impl Plan {
    /// The array that the FMI 2.0 variable at document position `i` is an element of.
    pub fn array_of(&self, i: usize) -> Option<&Array> {
        self.arrays
            .iter()
            .find(|a| (a.first..a.first + a.len).contains(&i))
    }
}

/// `base[k]` → `(base, k)`, for a base without brackets of its own.
pub(crate) fn element(name: &str) -> Option<(&str, usize)> {
    let open = name.find('[')?;
    let inner = name[open + 1..].strip_suffix(']')?;
    let base = &name[..open];
    let k: usize = inner.parse().ok()?;
    (!base.is_empty() && !base.contains(['(', ')']) && inner.bytes().all(|b| b.is_ascii_digit()))
        .then_some((base, k))
}

/// `text` with the whole-word number `k` replaced by `k` the letter (None if `k` does not
/// occur as a word).
pub(crate) fn generic(text: &str, k: usize) -> Option<String> {
    let k = k.to_string();
    let mut out = String::new();
    let mut found = false;
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < text.len() {
        let word = text[i..].starts_with(&k)
            && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric())
            && bytes
                .get(i + k.len())
                .is_none_or(|b| !b.is_ascii_alphanumeric() && *b != b'.');
        if word {
            out.push('k');
            i += k.len();
            found = true;
        } else {
            let c = text[i..].chars().next().expect("in bounds");
            out.push(c);
            i += c.len_utf8();
        }
    }
    found.then_some(out)
}

/// Document positions (0-based) of the variables that take part in the continuous states.
fn state_positions(md: &ModelDescription) -> HashSet<usize> {
    let mut out = HashSet::new();
    for (i, v) in md.variables.iter().enumerate() {
        if let Some(d) = v
            .derivative
            .as_deref()
            .and_then(|d| d.trim().parse::<usize>().ok())
        {
            out.insert(i);
            out.insert(d.wrapping_sub(1));
        }
    }
    for d in &md.derivatives {
        if let Ok(k) = d.trim().parse::<usize>() {
            out.insert(k.wrapping_sub(1));
        }
    }
    out
}

/// The mapping of a description that passed [`crate::check_for_export`].
pub fn plan(md: &ModelDescription) -> Plan {
    let states = state_positions(md);
    let mut arrays = Vec::new();
    let mut i = 0;
    while i < md.variables.len() {
        let first = &md.variables[i];
        let run = match element(&first.name) {
            Some((base, 1)) if !states.contains(&i) && first.start.is_none() => {
                let same = |v: &Variable| {
                    v.type_name == first.type_name
                        && v.causality == first.causality
                        && v.variability == first.variability
                        && v.initial == first.initial
                        && v.unit == first.unit
                        && v.min == first.min
                        && v.max == first.max
                        && v.start.is_none()
                        && v.derivative.is_none()
                };
                let text = generic(&first.description, 1);
                let mut n = 0;
                while let Some(v) = md.variables.get(i + n) {
                    let k = n + 1;
                    let fits = element(&v.name) == Some((base, k))
                        && v.value_reference == first.value_reference + n as u32
                        && same(v)
                        && !states.contains(&(i + n))
                        && text.is_some()
                        && generic(&v.description, k) == text;
                    if !fits {
                        break;
                    }
                    n += 1;
                }
                (n >= 2).then(|| Array {
                    name: base.to_string(),
                    vr: first.value_reference,
                    len: n,
                    first: i,
                })
            }
            _ => None,
        };
        match run {
            Some(a) => {
                i += a.len;
                arrays.push(a);
            }
            None => i += 1,
        }
    }
    let time_vr = md
        .variables
        .iter()
        .map(|v| v.value_reference)
        .max()
        .map_or(0, |m| m + 1);
    Plan { time_vr, arrays }
}
