//! FMU states: a boxed copy of the instance's [`Core`], and its byte format for
//! fmi2SerializeFMUstate.
//!
//! Format (little endian): magic `FMISHELL`, format version (u32), model identifier and GUID
//! (each u32 length + UTF-8), time, start time (f64), stop time (u8 flag + f64), state (u8),
//! then the model's own bytes (u64 length + `M::serialize()`). The header lets
//! deserialization refuse bytes of another model, build or format instead of misreading them.

use super::instance::{CallResult, Core, Refusal};
use super::state::State;
use crate::Model;

pub(crate) const SNAPSHOT_TAG: u64 = 0x4f44_494e_5354_4154; // "ODINSTAT"
const MAGIC: &[u8; 8] = b"FMISHELL";
pub const FORMAT_VERSION: u32 = 1;

pub struct Snapshot<M> {
    pub(crate) tag: u64,
    pub core: Core<M>,
}

impl<M> Snapshot<M> {
    pub fn new(core: Core<M>) -> Self {
        Self { tag: SNAPSHOT_TAG, core }
    }
}

fn put_str(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

pub fn serialize<M: Model>(core: &Core<M>) -> CallResult<Vec<u8>> {
    let info = M::info();
    let model = core.model.serialize()?;
    let mut out = Vec::with_capacity(64 + model.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    put_str(&mut out, info.model_identifier);
    put_str(&mut out, info.guid);
    out.extend_from_slice(&core.time.to_le_bytes());
    out.extend_from_slice(&core.start_time.to_le_bytes());
    out.push(core.stop_time.is_some() as u8);
    out.extend_from_slice(&core.stop_time.unwrap_or(0.0).to_le_bytes());
    out.push(core.state.to_byte());
    out.extend_from_slice(&(model.len() as u64).to_le_bytes());
    out.extend_from_slice(&model);
    Ok(out)
}

struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> CallResult<&'a [u8]> {
        if self.bytes.len() < n {
            return Err(Refusal::error(format!("serialized FMU state is truncated (in {what})")));
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }
    fn array<const N: usize>(&mut self, what: &str) -> CallResult<[u8; N]> {
        Ok(self.take(N, what)?.try_into().expect("take returned N bytes"))
    }
    fn f64(&mut self, what: &str) -> CallResult<f64> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
    fn string(&mut self, what: &str) -> CallResult<String> {
        let n = u32::from_le_bytes(self.array(what)?) as usize;
        let b = self.take(n, what)?;
        String::from_utf8(b.to_vec()).map_err(|_| Refusal::error(format!("serialized FMU state: {what} is not UTF-8")))
    }
}

pub fn deserialize<M: Model>(bytes: &[u8]) -> CallResult<Core<M>> {
    let info = M::info();
    let mut r = Reader { bytes };
    if r.take(MAGIC.len(), "magic")? != MAGIC {
        return Err(Refusal::error("these bytes are not an FMU state serialized by fmi-shell (wrong magic)"));
    }
    let version = u32::from_le_bytes(r.array("format version")?);
    if version != FORMAT_VERSION {
        return Err(Refusal::error(format!("serialized FMU state has format version {version}, this FMU reads version {FORMAT_VERSION}")));
    }
    let id = r.string("model identifier")?;
    if id != info.model_identifier {
        return Err(Refusal::error(format!("serialized FMU state is of model {id}, not {}", info.model_identifier)));
    }
    let guid = r.string("GUID")?;
    if guid != info.guid {
        return Err(Refusal::error(format!("serialized FMU state is of GUID {guid}, this FMU is {}", info.guid)));
    }
    let time = r.f64("time")?;
    let start_time = r.f64("start time")?;
    let has_stop = r.array::<1>("stop time")?[0] != 0;
    let stop = r.f64("stop time")?;
    let state = State::from_byte(r.array::<1>("state")?[0]).ok_or_else(|| Refusal::error("serialized FMU state has an unknown state-machine state"))?;
    let n = u64::from_le_bytes(r.array("model length")?) as usize;
    let model_bytes = r.take(n, "model data")?;
    if !r.bytes.is_empty() {
        return Err(Refusal::error(format!("serialized FMU state has {} bytes after its end", r.bytes.len())));
    }
    if !time.is_finite() || !start_time.is_finite() {
        return Err(Refusal::error("serialized FMU state has a non-finite time"));
    }
    let model = M::deserialize(model_bytes)?;
    Ok(Core { model, time, start_time, stop_time: has_stop.then_some(stop), state })
}
