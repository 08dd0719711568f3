//! FMU states of the FMI 2.0 adapter: [`crate::shared::snapshot`] with this adapter's
//! state type and magic (`FMISHELL`, the format's original magic, so bytes serialized
//! before the FMI 3.0 adapter existed still read back).

use super::instance::{CallResult, Core};
use super::state::State;
use crate::shared::snapshot::{self as shared, Header};
use crate::Model;

pub use shared::FORMAT_VERSION;

pub type Snapshot<M> = shared::Snapshot<M, State>;

fn header<M: Model>() -> Header {
    Header { magic: b"FMISHELL", model_identifier: M::info().model_identifier }
}

pub fn serialize<M: Model>(core: &Core<M>) -> CallResult<Vec<u8>> {
    shared::serialize(core, header::<M>())
}

pub fn deserialize<M: Model>(bytes: &[u8]) -> CallResult<Core<M>> {
    shared::deserialize(bytes, header::<M>())
}
