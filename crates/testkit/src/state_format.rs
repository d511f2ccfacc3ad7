//! The plant's serialized FMU state, read and written independently of the FMU's own code, so
//! tests can spoil one field of a real state and see the FMU refuse it.
//!
//! Format version [`STATE_FORMAT_VERSION`] (little-endian):
//! `STATE_MAGIC (8 bytes) | version (u32) | GUID | payload length (u64) | payload`, the payload
//! being postcard's encoding of [`SerializedState`]'s fields in order.

use flexible_link_piezo::model::{Inputs, LinkState, Parameters};
use flexible_link_piezo::{GUID, STATE_FORMAT_VERSION, STATE_MAGIC};
use serde::{Deserialize, Serialize};

/// The payload of a serialized state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SerializedState {
    /// The phase's index in the FMU's phase enum (postcard writes an enum's variant index as
    /// the same varint as a u32).
    pub phase: u32,
    /// The communication point [s].
    pub time: f64,
    /// The experiment's start time [s].
    pub start_time: f64,
    /// The stop time, if the master defined one.
    pub stop_time: Option<f64>,
    /// Every parameter of the model.
    pub params: Parameters,
    /// The plant's own parameter, how many modes Model Exchange makes states.
    pub me_modes: i32,
    /// The plant's other own parameter, whether Model Exchange adds the static correction.
    pub me_static_correction: bool,
    /// The inputs last set.
    pub inputs: Inputs,
    /// The model's dynamic state, once the model is built.
    pub link: Option<LinkState>,
}

/// The header this FMU writes before a payload of `payload.len()` bytes, then the payload.
pub fn with_header(payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(&STATE_MAGIC);
    out.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(GUID.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

/// The length of the header [`with_header`] writes.
pub fn header_len() -> usize {
    with_header(&[]).len()
}

/// Serialized bytes as the FMU writes them.
pub fn encode(state: &SerializedState) -> Vec<u8> {
    with_header(&postcard::to_stdvec(state).expect("plain data serializes"))
}

/// The payload of bytes the FMU wrote, or why they are not such bytes.
pub fn decode(bytes: &[u8]) -> Result<SerializedState, String> {
    let head = header_len();
    if bytes.len() < head || bytes[..head - 8] != with_header(&[])[..head - 8] {
        return Err("not a serialized state of this FMU and format version".into());
    }
    let payload = &bytes[head..];
    let len = u64::from_le_bytes(bytes[head - 8..head].try_into().expect("8 bytes"));
    if len != payload.len() as u64 {
        return Err(format!(
            "the header declares {len} bytes of payload, there are {}",
            payload.len()
        ));
    }
    let (state, rest) = postcard::take_from_bytes(payload).map_err(|e| e.to_string())?;
    if !rest.is_empty() {
        return Err(format!("{} bytes after the payload", rest.len()));
    }
    Ok(state)
}
