//! FMU states of the FMI 2.0 adapter: [`crate::shared::snapshot`] with this adapter's
//! state type and header ([`Fmi2::snapshot_header`]).

use super::instance::{CallResult, Core, Fmi2};
use super::state::State;
use crate::shared::snapshot as shared;
use crate::shared::Fmi;
use crate::Model;

pub use shared::FORMAT_VERSION;

pub type Snapshot<M> = shared::Snapshot<M, State>;

pub fn serialize<M: Model>(core: &Core<M>) -> CallResult<Vec<u8>> {
    shared::serialize(core, Fmi2::snapshot_header::<M>())
}

pub fn deserialize<M: Model>(bytes: &[u8]) -> CallResult<Core<M>> {
    shared::deserialize(bytes, Fmi2::snapshot_header::<M>())
}
