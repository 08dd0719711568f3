//! The rules `export_fmi2!` and `export_fmi3!` generate their `#[no_mangle] extern "C"` symbols
//! with, so that each C signature is written once and the forwarding around it not at all. They
//! expand inside the exports module, where `f` (the interface's `functions`), `M` (the model)
//! and the C types are in scope.

/// C functions that pass their arguments on, in order, to the generic function `f::$to::<M>`.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward_exports {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? => $to:ident;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            f::$to::<M>($($arg),*)
        }
    )*};
}

/// Functions of the instance alone: the instance parameter and the status type, then
/// `name => function`.
#[doc(hidden)]
#[macro_export]
macro_rules! __instance_exports {
    ($c:ident: $instance:ty, $status:ty; $($name:ident => $to:ident),* $(,)?) => {
        $crate::__forward_exports! { $($name($c: $instance) -> $status => $to;)* }
    };
}

/// The six FMU-state functions, the same in FMI 2.0 and 3.0 but for their names and types: the
/// instance and state parameters (`$c`, `$s`), the byte type, the status, the six names, and the
/// generic function of the last (`de_serialize_fmu_state` / `deserialize_fmu_state`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmu_state_exports {
    (
        $c:ident: $instance:ty, $s:ident: $state:ty, $byte:ty, $status:ty;
        $get:ident, $set:ident, $free:ident, $size:ident, $serialize:ident,
        $deserialize:ident => $deserialize_fn:ident
    ) => {
        $crate::__forward_exports! {
            $get($c: $instance, $s: *mut $state) -> $status => get_fmu_state;
            $set($c: $instance, $s: $state) -> $status => set_fmu_state;
            $free($c: $instance, $s: *mut $state) -> $status => free_fmu_state;
            $size($c: $instance, $s: $state, size: *mut usize) -> $status
                => serialized_fmu_state_size;
            $serialize($c: $instance, $s: $state, serializedState: *mut $byte, size: usize)
                -> $status => serialize_fmu_state;
            $deserialize($c: $instance, serializedState: *const $byte, size: usize, $s: *mut $state)
                -> $status => $deserialize_fn;
        }
    };
}

/// fmi2SetDebugLogging / fmi3SetDebugLogging, alike but for the names of their types.
#[doc(hidden)]
#[macro_export]
macro_rules! __set_debug_logging_export {
    ($name:ident($c:ident: $instance:ty, $boolean:ty, $string:ty) -> $status:ty) => {
        $crate::__forward_exports! {
            $name(
                $c: $instance, loggingOn: $boolean, nCategories: usize, categories: *const $string,
            ) -> $status => set_debug_logging;
        }
    };
}
