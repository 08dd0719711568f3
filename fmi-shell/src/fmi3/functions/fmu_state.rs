//! fmi3GetFMUState and friends. The copy and the byte format are the shared ones
//! ([`crate::shared::snapshot`], magic `FMISHEL3`, so a state of the FMI 2.0 FMU is refused
//! here); this file is only the C side. Refused when `ModelInfo` does not declare the
//! capability.

use super::with_instance;
use crate::fmi3::instance::{Core, Instance};
use crate::fmi3::state::{Call, State};
use crate::fmi3::types::*;
use crate::shared::ffi::{read_slice, write_slice};
use crate::shared::snapshot::{self, Header};
use crate::shared::{CallResult, Refusal};
use crate::{Model, Status};

type Snapshot<M> = snapshot::Snapshot<M, State>;

fn header<M: Model>() -> Header {
    Header { magic: b"FMISHEL3", model_identifier: M::info().fmi3_identifier() }
}

fn check_get_set<M: Model>(inst: &Instance<M>, call: Call) -> CallResult {
    inst.check_state(call)?;
    if !M::info().can_get_and_set_fmu_state {
        return Err(Refusal::error("not supported (canGetAndSetFMUState=\"false\")"));
    }
    Ok(())
}

fn check_serialize<M: Model>(inst: &Instance<M>) -> CallResult {
    check_get_set(inst, Call::UseFmuState)?;
    if !M::info().can_serialize_fmu_state {
        return Err(Refusal::error("not supported (canSerializeFMUState=\"false\")"));
    }
    Ok(())
}

/// The snapshot behind `s`, refusing NULL and pointers that are not snapshots of this model
/// and adapter (a state of the other FMI version is refused: its state byte means other states).
unsafe fn snapshot_mut<'a, M: Model>(s: fmi3FMUState) -> CallResult<&'a mut Snapshot<M>> {
    Snapshot::<M>::from_ptr(s as *mut Snapshot<M>, "FMUState")
}

/// Stores `core` in `*slot`: reuses the snapshot already there (the standard lets the
/// importer pass one back to be overwritten) or allocates a new one.
unsafe fn store<M: Model>(slot: *mut fmi3FMUState, core: Core<M>) -> CallResult {
    if slot.is_null() {
        return Err(Refusal::error("the FMUState pointer is NULL"));
    }
    if (*slot).is_null() {
        *slot = Box::into_raw(Box::new(Snapshot::new(core))) as fmi3FMUState;
    } else {
        snapshot_mut::<M>(*slot)?.core = core;
    }
    Ok(())
}

/// # Safety
/// `c` a live instance of this model; `state` NULL or valid for reads and writes.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with_instance::<M>(c, "fmi3GetFMUState", |inst| {
        check_get_set(inst, Call::GetFmuState)?;
        store(state, inst.core.clone())?;
        Ok(Status::Ok)
    })
}

/// Restores the instance, also out of `Error` (FMI 3.0, 2.2.3).
///
/// # Safety
/// `c` a live instance of this model; `state` NULL or an FMU state of this model.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    with_instance::<M>(c, "fmi3SetFMUState", |inst| {
        check_get_set(inst, Call::UseFmuState)?;
        inst.core = snapshot_mut::<M>(state)?.core.clone();
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live instance of this model; `state` NULL or pointing to NULL or to an FMU state.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with_instance::<M>(c, "fmi3FreeFMUState", |inst| {
        check_get_set(inst, Call::UseFmuState)?;
        if state.is_null() {
            return Err(Refusal::error("the FMUState pointer is NULL"));
        }
        if (*state).is_null() {
            return Ok(Status::Ok);
        }
        let snap = snapshot_mut::<M>(*state)?;
        snap.tag = 0;
        drop(Box::from_raw(snap as *mut Snapshot<M>));
        *state = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live instance of this model; `state` an FMU state; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi3Instance, state: fmi3FMUState, size: *mut usize) -> fmi3Status {
    with_instance::<M>(c, "fmi3SerializedFMUStateSize", |inst| {
        check_serialize(inst)?;
        let bytes = snapshot::serialize(&snapshot_mut::<M>(state)?.core, header::<M>())?;
        write_slice(size, 1, "size")?[0] = bytes.len();
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live instance of this model; `state` an FMU state; `out` valid for `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState, out: *mut fmi3Byte, size: usize) -> fmi3Status {
    with_instance::<M>(c, "fmi3SerializeFMUState", |inst| {
        check_serialize(inst)?;
        let bytes = snapshot::serialize(&snapshot_mut::<M>(state)?.core, header::<M>())?;
        if size < bytes.len() {
            return Err(Refusal::error(format!("size {size} is smaller than the serialized state ({} bytes)", bytes.len())));
        }
        write_slice(out, bytes.len(), "serializedState")?.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live instance of this model; `bytes` valid for `size` bytes; `state` writable.
pub unsafe fn deserialize_fmu_state<M: Model>(c: fmi3Instance, bytes: *const fmi3Byte, size: usize, state: *mut fmi3FMUState) -> fmi3Status {
    with_instance::<M>(c, "fmi3DeserializeFMUState", |inst| {
        check_serialize(inst)?;
        let data = read_slice(bytes, size, "serializedState")?;
        let core = snapshot::deserialize::<M, State>(data, header::<M>())?;
        store(state, core)?;
        Ok(Status::Ok)
    })
}
