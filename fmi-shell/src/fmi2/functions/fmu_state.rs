//! fmi2GetFMUstate and friends, over [`Snapshot`]; refused when `ModelInfo` does not declare
//! the capability.

use super::{read_slice, with_instance, write_slice};
use crate::fmi2::instance::{CallResult, Instance, Refusal};
use crate::fmi2::snapshot::{self, Snapshot};
use crate::fmi2::state::Call;
use crate::fmi2::types::*;
use crate::{Model, Status};

fn check_get_set<M: Model>(inst: &Instance<M>) -> CallResult {
    inst.check_state(Call::FmuState)?;
    if !M::info().can_get_and_set_fmu_state {
        return Err(Refusal::error("not supported (canGetAndSetFMUstate=\"false\")"));
    }
    Ok(())
}

fn check_serialize<M: Model>(inst: &Instance<M>) -> CallResult {
    check_get_set(inst)?;
    if !M::info().can_serialize_fmu_state {
        return Err(Refusal::error("not supported (canSerializeFMUstate=\"false\")"));
    }
    Ok(())
}

/// The snapshot behind `s`, refusing NULL and pointers that are not snapshots of this model
/// and adapter (a state of the other FMI version is refused: its state byte means other states).
unsafe fn snapshot_mut<'a, M: Model>(s: fmi2FMUstate) -> CallResult<&'a mut Snapshot<M>> {
    Snapshot::<M>::from_ptr(s as *mut Snapshot<M>, "FMUstate")
}

/// Stores `core` in `*slot`: reuses the snapshot already there (the standard lets the
/// environment pass one back to be overwritten) or allocates a new one.
unsafe fn store<M: Model>(slot: *mut fmi2FMUstate, core: crate::fmi2::instance::Core<M>) -> CallResult {
    if slot.is_null() {
        return Err(Refusal::error("the FMUstate pointer is NULL"));
    }
    if (*slot).is_null() {
        *slot = Box::into_raw(Box::new(Snapshot::new(core))) as fmi2FMUstate;
    } else {
        snapshot_mut::<M>(*slot)?.core = core;
    }
    Ok(())
}

/// # Safety
/// `c` a live component of this model; `state` NULL or valid for reads and writes.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetFMUstate", |inst| {
        check_get_set(inst)?;
        store(state, inst.core.clone())?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live component of this model; `state` NULL or an FMU state of this model.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetFMUstate", |inst| {
        check_get_set(inst)?;
        inst.core = snapshot_mut::<M>(state)?.core.clone();
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live component of this model; `state` NULL or pointing to NULL or to an FMU state.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2FreeFMUstate", |inst| {
        check_get_set(inst)?;
        if state.is_null() {
            return Err(Refusal::error("the FMUstate pointer is NULL"));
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
/// `c` a live component of this model; `state` an FMU state; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        check_serialize(inst)?;
        let bytes = snapshot::serialize(&snapshot_mut::<M>(state)?.core)?;
        *write_slice(size, 1, "size")?.first_mut().expect("one element") = bytes.len();
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live component of this model; `state` an FMU state; `out` valid for `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate, out: *mut fmi2Byte, size: usize) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializeFMUstate", |inst| {
        check_serialize(inst)?;
        let bytes = snapshot::serialize(&snapshot_mut::<M>(state)?.core)?;
        if size < bytes.len() {
            return Err(Refusal::error(format!("size {size} is smaller than the serialized state ({} bytes)", bytes.len())));
        }
        let dest = write_slice(out as *mut u8, bytes.len(), "serializedState")?;
        dest.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live component of this model; `bytes` valid for `size` bytes; `state` writable.
pub unsafe fn de_serialize_fmu_state<M: Model>(c: fmi2Component, bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        check_serialize(inst)?;
        let data = read_slice(bytes as *const u8, size, "serializedState")?;
        let core = snapshot::deserialize::<M>(data)?;
        store(state, core)?;
        Ok(Status::Ok)
    })
}
