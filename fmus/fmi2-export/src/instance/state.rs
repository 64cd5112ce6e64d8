//! The FMU state of an instance: the snapshots `fmi2GetFMUstate` takes, the tag that tells
//! ours from any other pointer, and the serialized form with its header and checks.

use super::Instance;
use super::State::{self, *};
use crate::model::Model;
use serde::{Deserialize, Serialize};

/// The FMU state saved by `fmi2GetFMUstate` and serialized by `fmi2SerializeFMUstate`.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    model: M,
    state: State,
    time: f64,
    dirty: bool,
    terminated: bool,
}

/// Serialized FMU states start with this magic, the format version, the model identifier
/// and the GUID (each length-prefixed), so another FMU's bytes are refused.
const SNAPSHOT_MAGIC: &[u8; 6] = b"FMI2RS";
/// The version of the serialized format (and of the in-memory state tag).
const STATE_FORMAT_VERSION: u16 = 2;
/// The first word of every in-memory FMU state of this core.
const STATE_MAGIC: u64 = u64::from_le_bytes(*b"vdcFMUst");

/// What an `fmi2FMUstate` of this core points to: a tag, checked before the snapshot is used,
/// then the snapshot.
#[repr(C)]
pub(crate) struct StateBox<M> {
    tag: StateTag,
    pub(crate) snap: Snapshot<M>,
}

/// The type, version and size of a state; a state of another model (or of this model built
/// differently) has another tag.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq)]
struct StateTag {
    magic: u64,
    /// FNV-1a of the model identifier and the GUID.
    model: u64,
    version: u32,
    size: u32,
}

fn fnv1a(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in parts {
        for &b in part.iter().chain(std::iter::once(&0xff)) {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

impl<M: Model> StateBox<M> {
    fn tag(guid: &str) -> StateTag {
        StateTag {
            magic: STATE_MAGIC,
            model: fnv1a(&[M::MODEL_IDENTIFIER.as_bytes(), guid.as_bytes()]),
            version: STATE_FORMAT_VERSION as u32,
            size: std::mem::size_of::<StateBox<M>>() as u32,
        }
    }
}

/// Appends `bytes` with a u16 length prefix.
fn put_field(out: &mut Vec<u8>, bytes: &[u8]) {
    out.extend_from_slice(&(bytes.len().min(u16::MAX as usize) as u16).to_le_bytes());
    out.extend_from_slice(&bytes[..bytes.len().min(u16::MAX as usize)]);
}

/// Takes a u16-length-prefixed field from the front of `bytes`.
fn take_field<'a>(bytes: &mut &'a [u8]) -> Option<&'a [u8]> {
    let (len, rest) = bytes.split_first_chunk::<2>()?;
    let len = u16::from_le_bytes(*len) as usize;
    let field = rest.get(..len)?;
    *bytes = &rest[len..];
    Some(field)
}

impl<M: Model> Instance<M> {
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            dirty: self.dirty,
            terminated: self.terminated,
        }
    }

    pub fn restore(&mut self, s: &Snapshot<M>) {
        self.model = s.model.clone();
        self.state = s.state;
        self.time = s.time;
        self.dirty = s.dirty;
        self.terminated = s.terminated;
    }

    /// A new tagged state holding `snap` (the caller registers its address).
    pub(crate) fn new_state(&self, snap: Snapshot<M>) -> Box<StateBox<M>> {
        Box::new(StateBox {
            tag: StateBox::<M>::tag(&self.guid),
            snap,
        })
    }

    /// `Err(message)` unless `b` carries this model's tag (type, version and size).
    pub(crate) fn check_tag(&self, b: &StateBox<M>) -> Result<(), String> {
        if b.tag == StateBox::<M>::tag(&self.guid) {
            Ok(())
        } else {
            Err(format!(
                "the FMUstate is not a state of {} (type, version or size tag mismatch)",
                M::MODEL_IDENTIFIER
            ))
        }
    }

    pub fn serialize(&self, s: &Snapshot<M>) -> Result<Vec<u8>, String> {
        let mut out = SNAPSHOT_MAGIC.to_vec();
        out.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
        put_field(&mut out, M::MODEL_IDENTIFIER.as_bytes());
        put_field(&mut out, self.guid.as_bytes());
        postcard::to_extend(s, out).map_err(|e| format!("cannot serialize the FMU state: {e}"))
    }

    /// Decode serialized bytes and check them as `fmi2SetReal` checks values: every Real
    /// finite, the model's own `validate` on the parameters.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let not_ours = |what: String| {
            format!(
                "the bytes are not a serialized state of {} (GUID {}): {what}",
                M::MODEL_IDENTIFIER,
                self.guid
            )
        };
        let Some(mut rest) = bytes.strip_prefix(SNAPSHOT_MAGIC.as_slice()) else {
            return Err(not_ours("no FMI2RS header".into()));
        };
        let Some((version, tail)) = rest.split_first_chunk::<2>() else {
            return Err(not_ours("truncated header".into()));
        };
        let version = u16::from_le_bytes(*version);
        if version != STATE_FORMAT_VERSION {
            return Err(not_ours(format!(
                "format version {version}, this FMU writes {STATE_FORMAT_VERSION}"
            )));
        }
        rest = tail;
        let (Some(model), Some(guid)) = (take_field(&mut rest), take_field(&mut rest)) else {
            return Err(not_ours("truncated header".into()));
        };
        if model != M::MODEL_IDENTIFIER.as_bytes() || guid != self.guid.as_bytes() {
            return Err(not_ours(format!(
                "they are of model {} (GUID {})",
                String::from_utf8_lossy(model),
                String::from_utf8_lossy(guid)
            )));
        }
        let (snap, extra): (Snapshot<M>, _) = postcard::take_from_bytes(rest)
            .map_err(|e| format!("corrupt serialized FMU state: {e}"))?;
        if !extra.is_empty() {
            return Err(format!(
                "corrupt serialized FMU state: {} bytes after its end",
                extra.len()
            ));
        }
        if !snap.time.is_finite() {
            return Err(format!(
                "serialized FMU state refused: time = {} is not finite",
                snap.time
            ));
        }
        for (index, info) in M::variables().iter().enumerate() {
            if let Some(v) = snap.model.get_real(index) {
                if !v.is_finite() {
                    return Err(format!(
                        "serialized FMU state refused: \"{}\" = {v}: values must be finite",
                        info.name
                    ));
                }
            }
        }
        // before initialization ends, parameters may still be invalid: fmi2ExitInitializationMode
        // checks them
        if !matches!(snap.state, Instantiated | InitializationMode) {
            snap.model
                .validate()
                .map_err(|e| format!("serialized FMU state refused: {e}"))?;
        }
        Ok(snap)
    }
}
