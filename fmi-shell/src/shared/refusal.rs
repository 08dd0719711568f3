//! Why a call was refused, with the status to return. Both adapters log it as
//! `"<function>: <why>"` at their entry point and turn the status into their C enum.

use std::any::Any;
use std::ffi::CString;

use crate::{ModelError, Status};

#[derive(Debug)]
pub struct Refusal {
    pub status: Status,
    pub message: String,
}

impl Refusal {
    pub fn error(message: impl Into<String>) -> Self {
        Self { status: Status::Error, message: message.into() }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self { status: Status::Discard, message: message.into() }
    }
}

impl From<ModelError> for Refusal {
    fn from(e: ModelError) -> Self {
        // A model "error" with status OK would make the call look successful.
        let status = if e.status == Status::Ok { Status::Error } else { e.status };
        Self { status, message: e.message }
    }
}

pub type CallResult<T = ()> = Result<T, Refusal>;

/// A C string without interior NULs (they would truncate the message).
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// The text of a panic payload (`panic!` with a literal or a formatted message).
pub fn panic_text(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}
