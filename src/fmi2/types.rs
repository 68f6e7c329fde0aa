//! The C types of the FMI 2.0 standard (`fmi2TypesPlatform.h`,
//! `fmi2FunctionTypes.h`), spelled so that cbindgen writes the same names
//! into `include/wheeltrack.h`.
//!
//! Enums that the importer passes *in* (`fmi2Type`, `fmi2StatusKind`) and
//! booleans are plain `int`s on this side and are converted with a check
//! ([`fmu_type`], [`status_kind`], [`boolean`]); only [`fmi2Status`], which
//! the FMU itself produces, is a Rust enum.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// An instance of the FMU, as handed to the importer by `fmi2Instantiate`.
pub type fmi2Component = *mut c_void;
/// The importer's own pointer, passed back to its callbacks untouched.
pub type fmi2ComponentEnvironment = *mut c_void;
/// A saved FMU state (`fmi2GetFMUstate`).
pub type fmi2FMUstate = *mut c_void;
/// A value reference: the handle of one variable in `modelDescription.xml`.
pub type fmi2ValueReference = c_uint;
/// FMI Real.
pub type fmi2Real = f64;
/// FMI Integer.
pub type fmi2Integer = c_int;
/// FMI Boolean: `fmi2True` (1) or `fmi2False` (0).
pub type fmi2Boolean = c_int;
/// FMI character.
pub type fmi2Char = c_char;
/// FMI string: a NUL-terminated, UTF-8 encoded C string.
pub type fmi2String = *const fmi2Char;
/// FMI byte, for serialized FMU states.
pub type fmi2Byte = c_char;
/// The kind of FMU asked for in `fmi2Instantiate` (`fmi2ModelExchange` or `fmi2CoSimulation`).
pub type fmi2Type = c_int;
/// The status asked for in `fmi2Get*Status`.
pub type fmi2StatusKind = c_int;

/// `fmi2Boolean` true.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2Boolean` false.
pub const fmi2False: fmi2Boolean = 0;
/// `fmi2Type`: Model Exchange (not offered by this FMU).
pub const fmi2ModelExchange: fmi2Type = 0;
/// `fmi2Type`: Co-Simulation.
pub const fmi2CoSimulation: fmi2Type = 1;
/// `fmi2StatusKind`: status of an asynchronous `fmi2DoStep`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// `fmi2StatusKind`: description of a pending `fmi2DoStep`.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// `fmi2StatusKind`: end time of the last successful communication step.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// `fmi2StatusKind`: whether the slave wants the simulation to end.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// Status returned by every FMI function.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// All well.
    fmi2OK = 0,
    /// Things are not quite right, but the computation can continue (never returned in normal operation).
    fmi2Warning = 1,
    /// The step could not be completed; see `fmi2GetBooleanStatus(fmi2Terminated)`.
    fmi2Discard = 2,
    /// This instance cannot continue; it is now terminated.
    fmi2Error = 3,
    /// This instance is unusable (a defect was caught); only `fmi2FreeInstance` remains.
    fmi2Fatal = 4,
    /// An asynchronous step is running (never returned).
    fmi2Pending = 5,
}

impl fmi2Status {
    /// The status name as the standard spells it.
    pub fn name(self) -> &'static str {
        match self {
            fmi2Status::fmi2OK => "fmi2OK",
            fmi2Status::fmi2Warning => "fmi2Warning",
            fmi2Status::fmi2Discard => "fmi2Discard",
            fmi2Status::fmi2Error => "fmi2Error",
            fmi2Status::fmi2Fatal => "fmi2Fatal",
            fmi2Status::fmi2Pending => "fmi2Pending",
        }
    }
}

/// The importer's message sink. It is variadic in C: the FMU always calls it
/// with the fixed format `"%s"` and the preformatted message as the one extra argument.
/// NULL (`None`) means no logging.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// The importer's allocator (unused: `canNotUseMemoryManagementFunctions="true"`).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// The importer's deallocator (unused).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// Completion callback of an asynchronous `fmi2DoStep` (unused: steps are synchronous).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status)>;

/// The callbacks handed to `fmi2Instantiate`. Every function pointer may be NULL.
#[repr(C)]
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Message sink, or NULL for silence.
    pub logger: fmi2CallbackLogger,
    /// Allocator (ignored).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Deallocator (ignored).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Asynchronous step completion (ignored).
    pub stepFinished: fmi2StepFinished,
    /// Passed back as the first argument of `logger`.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// Converts an `fmi2Boolean` argument, which must be 0 or 1.
pub fn boolean(value: fmi2Boolean, what: &str) -> Result<bool, String> {
    match value {
        fmi2False => Ok(false),
        fmi2True => Ok(true),
        other => Err(format!("{what} = {other} is not an fmi2Boolean (fmi2False = 0 or fmi2True = 1)")),
    }
}

/// The two kinds of FMU an importer may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmuType {
    /// `fmi2ModelExchange`.
    ModelExchange,
    /// `fmi2CoSimulation`.
    CoSimulation,
}

/// Converts the `fmuType` argument of `fmi2Instantiate`.
pub fn fmu_type(value: fmi2Type) -> Result<FmuType, String> {
    match value {
        fmi2ModelExchange => Ok(FmuType::ModelExchange),
        fmi2CoSimulation => Ok(FmuType::CoSimulation),
        other => Err(format!(
            "fmuType = {other} is not an fmi2Type (fmi2ModelExchange = 0 or fmi2CoSimulation = 1)"
        )),
    }
}

/// The status kinds of `fmi2Get*Status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    /// `fmi2DoStepStatus`.
    DoStep,
    /// `fmi2PendingStatus`.
    Pending,
    /// `fmi2LastSuccessfulTime`.
    LastSuccessfulTime,
    /// `fmi2Terminated`.
    Terminated,
}

impl StatusKind {
    /// The name as the standard spells it.
    pub fn name(self) -> &'static str {
        match self {
            StatusKind::DoStep => "fmi2DoStepStatus",
            StatusKind::Pending => "fmi2PendingStatus",
            StatusKind::LastSuccessfulTime => "fmi2LastSuccessfulTime",
            StatusKind::Terminated => "fmi2Terminated",
        }
    }
}

/// Converts an `fmi2StatusKind` argument.
pub fn status_kind(value: fmi2StatusKind) -> Result<StatusKind, String> {
    match value {
        fmi2DoStepStatus => Ok(StatusKind::DoStep),
        fmi2PendingStatus => Ok(StatusKind::Pending),
        fmi2LastSuccessfulTime => Ok(StatusKind::LastSuccessfulTime),
        fmi2Terminated => Ok(StatusKind::Terminated),
        other => Err(format!("s = {other} is not an fmi2StatusKind (0 to 3)")),
    }
}

/// `fmi2GetTypesPlatform()`.
///
/// cbindgen:ignore
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2GetVersion()`.
///
/// cbindgen:ignore
pub const VERSION: &std::ffi::CStr = c"2.0";
