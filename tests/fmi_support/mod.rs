//! Shared by the tests/fmi_*.rs tests: drives WheelTrack through its exported
//! C functions, exactly as an importer does, with a capturing logger.
//!
//! The logger is real variadic C (capture_logger.c, compiled here with gcc
//! and loaded with dlopen), since stable Rust cannot define a variadic
//! function; it formats the message with vsnprintf and passes it to a Rust sink.

#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};
use wheeltrack::fmi2::exports::*;
use wheeltrack::fmi2::types::*;
use wheeltrack::fmi2::variables::{guid, variables, Causality, VarType};

/// One message received by the logger.
#[derive(Debug, Clone)]
pub struct Message {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub text: String,
}

/// Everything a logger received.
#[derive(Debug, Default)]
pub struct Log {
    messages: Mutex<Vec<Message>>,
}

impl Log {
    pub fn messages(&self) -> Vec<Message> {
        self.messages.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.messages.lock().unwrap().clear();
    }
    /// All texts, one per line.
    pub fn text(&self) -> String {
        self.messages().iter().map(|m| format!("[{}|{}] {}", m.category, m.status, m.text)).collect::<Vec<_>>().join("\n")
    }
}

type Sink = extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

#[repr(C)]
struct CaptureEnv {
    sink: Sink,
    context: *const Log,
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        return "<NULL>".into();
    }
    // SAFETY: the C logger passes NUL-terminated strings.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

extern "C" fn sink(context: *mut c_void, instance: *const c_char, status: c_int, category: *const c_char, text: *const c_char) {
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: `context` is the Log kept alive by the Fmu that owns this environment.
        let log = unsafe { &*(context as *const Log) };
        log.messages.lock().unwrap().push(Message {
            instance: lossy(instance),
            status,
            category: lossy(category),
            text: lossy(text),
        });
    });
}

/// The variadic C logger, compiled once per test process.
pub fn capture_logger() -> fmi2CallbackLogger {
    static LOGGER: OnceLock<usize> = OnceLock::new();
    let address = *LOGGER.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let source = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fmi_support/capture_logger.c");
        let library = dir.join(format!("wt_capture_logger-{}.so", std::process::id()));
        let status = std::process::Command::new("gcc")
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-shared", "-fPIC", "-O1", "-o"])
            .arg(&library)
            .arg(&source)
            .status()
            .expect("gcc runs");
        assert!(status.success(), "compiling {}", source.display());
        let path = CString::new(library.to_str().unwrap()).unwrap();
        // SAFETY: loading a tiny C library just compiled; it has no initializers.
        let handle = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!handle.is_null(), "dlopen {}", library.display());
        let _ = std::fs::remove_file(&library);
        // SAFETY: live handle, NUL-terminated name.
        let symbol = unsafe { libc::dlsym(handle, c"wt_capture_logger".as_ptr()) };
        assert!(!symbol.is_null());
        symbol as usize
    });
    // SAFETY: the address of `wt_capture_logger`, whose C signature is exactly fmi2CallbackLogger.
    Some(unsafe { std::mem::transmute::<usize, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(address) })
}

/// Value references of every output, in table order.
pub fn output_vrs() -> Vec<u32> {
    variables().iter().filter(|v| v.causality == Causality::Output).map(|v| v.value_reference).collect()
}

pub fn vr(name: &str) -> u32 {
    wheeltrack::fmi2::variables::by_name(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

/// One instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Arc<Log>,
    _env: Box<CaptureEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

/// Arguments of fmi2Instantiate, to vary in error tests.
pub struct Args<'a> {
    pub name: Option<&'a CStr>,
    pub fmu_type: fmi2Type,
    pub guid: Option<CString>,
    pub resources: Option<&'a CStr>,
    pub logger: bool,
    pub logging_on: fmi2Boolean,
    pub visible: fmi2Boolean,
}

impl Default for Args<'_> {
    fn default() -> Self {
        Args {
            name: Some(c"test"),
            fmu_type: fmi2CoSimulation,
            guid: Some(CString::new(guid()).unwrap()),
            resources: Some(c"file:///tmp/wheeltrack/resources"),
            logger: true,
            logging_on: fmi2False,
            visible: fmi2False,
        }
    }
}

fn cstr_ptr(s: Option<&CStr>) -> *const c_char {
    s.map(|s| s.as_ptr()).unwrap_or(std::ptr::null())
}

impl Fmu {
    /// Instantiates with `args`; the Fmu holds NULL when instantiation failed.
    pub fn with(args: Args<'_>) -> Fmu {
        let log = Arc::new(Log::default());
        let env = Box::new(CaptureEnv { sink, context: Arc::as_ptr(&log) });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: if args.logger { capture_logger() } else { None },
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*env as *const CaptureEnv as *mut c_void,
        });
        // SAFETY: every pointer is NULL or valid for the call; the callbacks
        // and their environment live as long as the instance (dropped after it).
        let c = unsafe {
            fmi2Instantiate(
                cstr_ptr(args.name),
                args.fmu_type,
                cstr_ptr(args.guid.as_deref()),
                cstr_ptr(args.resources),
                &*callbacks,
                args.visible,
                args.logging_on,
            )
        };
        Fmu { c, log, _env: env, _callbacks: callbacks }
    }

    pub fn new(name: &str) -> Fmu {
        let name = CString::new(name).unwrap();
        let fmu = Fmu::with(Args { name: Some(&name), ..Args::default() });
        assert!(!fmu.c.is_null(), "instantiate failed: {}", fmu.log.text());
        fmu
    }

    /// Instantiated, set up for [0, stop] and in initialization mode, for
    /// parameters to be set.
    pub fn initializing(name: &str, stop: Option<f64>) -> Fmu {
        let fmu = Fmu::new(name);
        assert_eq!(fmu.setup(0.0, stop), fmi2Status::fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2Status::fmi2OK);
        fmu
    }

    /// Instantiated, set up for [0, stop], initialized with the start values.
    pub fn initialized(name: &str, stop: Option<f64>) -> Fmu {
        let fmu = Fmu::initializing(name, stop);
        assert_eq!(fmu.exit_init(), fmi2Status::fmi2OK, "{}", fmu.log.text());
        fmu
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe {
            fmi2SetupExperiment(self.c, fmi2False, 0.0, start, if stop.is_some() { fmi2True } else { fmi2False }, stop.unwrap_or(0.0))
        }
    }
    pub fn enter_init(&self) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2Terminate(self.c) }
    }
    pub fn reset(&self) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2Reset(self.c) }
    }
    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of the stated length.
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    /// Sets the String variable `name` to `value`.
    pub fn set_string(&self, name: &str, value: &str) -> fmi2Status {
        let text = CString::new(value).unwrap();
        let pointer: fmi2String = text.as_ptr();
        // SAFETY: arrays of length 1 with a live C string.
        unsafe { fmi2SetString(self.c, &vr(name), 1, &pointer) }
    }
    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of the stated length.
        unsafe { fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_real(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of the stated length.
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }
    pub fn get_integer(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![i32::MIN; vrs.len()];
        // SAFETY: arrays of the stated length.
        let status = unsafe { fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }
    pub fn get_boolean(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![-1; vrs.len()];
        // SAFETY: arrays of the stated length.
        let status = unsafe { fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }
    /// One Real, asserting fmi2OK.
    pub fn real(&self, name: &str) -> f64 {
        let (status, v) = self.get_real(&[vr(name)]);
        assert_eq!(status, fmi2Status::fmi2OK, "get {name}: {}", self.log.text());
        v[0]
    }
    pub fn set(&self, name: &str, value: f64) -> fmi2Status {
        self.set_real(&[vr(name)], &[value])
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2DoStep(self.c, t, h, fmi2False) }
    }
    /// Every output as f64 (Booleans as 0/1, Integers exactly), in table order.
    pub fn outputs(&self) -> Vec<f64> {
        variables()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| match v.kind {
                VarType::Boolean => {
                    let (s, b) = self.get_boolean(&[v.value_reference]);
                    assert_eq!(s, fmi2Status::fmi2OK);
                    b[0] as f64
                }
                VarType::Integer => {
                    let (s, i) = self.get_integer(&[v.value_reference]);
                    assert_eq!(s, fmi2Status::fmi2OK, "{}", self.log.text());
                    f64::from(i[0])
                }
                _ => {
                    let (s, x) = self.get_real(&[v.value_reference]);
                    assert_eq!(s, fmi2Status::fmi2OK, "{}", self.log.text());
                    x[0]
                }
            })
            .collect()
    }
    /// `fmi2GetFMUstate` into a new state.
    pub fn get_state(&self) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a live instance and a writable state pointer.
        let status = unsafe { fmi2GetFMUstate(self.c, &mut state) };
        (status, state)
    }
    /// `fmi2SetFMUstate`.
    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a state from this library (or NULL, which is refused).
        unsafe { fmi2SetFMUstate(self.c, state) }
    }
    /// `fmi2FreeFMUstate`; the pointer becomes NULL.
    pub fn free_state(&self, state: &mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: a state from this library, or NULL (a no-op).
        unsafe { fmi2FreeFMUstate(self.c, state) }
    }
    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate`.
    pub fn serialize(&self, state: fmi2FMUstate) -> (fmi2Status, Vec<u8>) {
        let mut size = 0usize;
        // SAFETY: a state from this library and a writable size.
        let status = unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) };
        if status != fmi2Status::fmi2OK {
            return (status, Vec::new());
        }
        let mut blob = vec![0u8; size];
        // SAFETY: a buffer of `size` bytes.
        let status = unsafe { fmi2SerializeFMUstate(self.c, state, blob.as_mut_ptr().cast(), size) };
        (status, blob)
    }
    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `bytes` has the stated length; a writable state pointer.
        let status = unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
        (status, state)
    }
    /// The text of the last message with status fmi2Error (3) or worse.
    pub fn last_error(&self) -> String {
        self.log.messages().iter().rev().find(|m| m.status >= 2).map(|m| m.text.clone()).unwrap_or_default()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: the instance (or NULL) created by this Fmu, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Runs `steps` communication steps of `h` from t = 0; returns the outputs after each.
pub fn run(fmu: &Fmu, steps: usize, h: f64) -> Vec<Vec<f64>> {
    (0..steps)
        .map(|k| {
            let status = fmu.do_step(k as f64 * h, h);
            assert_eq!(status, fmi2Status::fmi2OK, "step {k}: {}", fmu.log.text());
            fmu.outputs()
        })
        .collect()
}

/// The next float past `x` upward or downward (`f64::next_up`/`next_down`
/// need Rust 1.86, above this crate's MSRV).
#[allow(dead_code)]
pub fn next_float(x: f64, upward: bool) -> f64 {
    if x.is_nan() || (x.is_infinite() && (x > 0.0) == upward) {
        return x;
    }
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if upward { tiny } else { -tiny };
    }
    let bits = x.to_bits();
    f64::from_bits(if (x > 0.0) == upward { bits + 1 } else { bits - 1 })
}
