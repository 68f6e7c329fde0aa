//! One FMU instance: the FMI 2.0 Co-Simulation state machine around a
//! [`Simulation`]. Safe Rust only; `exports.rs` turns C arguments into the
//! slices and strings these methods take.
//!
//! States and the functions allowed in each follow the FMI 2.0 standard
//! (§4.2.4) and the Reference-FMUs: one allowed-state mask per function,
//! checked on entry. `fmi2Error` moves the instance to `Terminated` (from
//! where `fmi2SetFMUstate`, `fmi2Reset` and `fmi2FreeInstance` remain; the
//! calls refused there name the function that failed and why);
//! `fmi2Fatal` (a caught defect) leaves it unusable.
//!
//! Time is kept as `anchor + count·H`: while the importer repeats the same
//! communication step `H` (to 1e-9 relative), the end of step `count` is
//! computed from the integer `count`, so it never drifts; a new `H` starts
//! a new anchor at the current time.

use super::fmu_state::SavedState;
use super::logger::{status_category, Logger, LOG_ALL, LOG_EVENTS};
use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, FmuType, StatusKind};
use super::variables::{
    by_value_reference, guid, read_impact_output, read_output, Access, Causality, Config, InputField, SlotMap, Value, VarType, Variable,
};
use crate::error::Error;
use crate::outputs::{Outputs, MAX_WHEELS};
use crate::simulation::{Driver, Simulation, MAX_SUBSTEPS};
use std::path::PathBuf;

// The state machine and the clock of an instance have rooms of their own
// (state_machine.rs, clock.rs); their names stay here too.
pub use super::clock::{Clock, Experiment, TIME_TOLERANCE};
pub use super::state_machine::{Function, Mode};

/// The capacity to reserve for `n` items counted by the importer: a garbage
/// count fails on its first bad entry, never aborts on allocation.
pub fn capacity_for(n: usize) -> usize {
    n.min(1024)
}

/// Why a function did not return `fmi2OK`.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// `fmi2Discard`, `fmi2Error` or `fmi2Fatal`.
    pub status: fmi2Status,
    /// What went wrong, for the log.
    pub message: String,
}

impl Failure {
    /// An `fmi2Error`.
    pub fn error(message: impl Into<String>) -> Self {
        Failure { status: fmi2Status::fmi2Error, message: message.into() }
    }
    /// An `fmi2Discard`.
    pub fn discard(message: impl Into<String>) -> Self {
        Failure { status: fmi2Status::fmi2Discard, message: message.into() }
    }
    /// An `fmi2Fatal`.
    pub fn fatal(message: impl Into<String>) -> Self {
        Failure { status: fmi2Status::fmi2Fatal, message: message.into() }
    }
}

/// The result of an instance method.
pub type Outcome<T> = Result<T, Failure>;

/// A file: URI turned into a path: `file:///a/b`, `file:/a/b` and
/// `file://localhost/a/b` all give `/a/b`; `%XX` escapes are decoded.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/')?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return None;
    }
    let bytes = path.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            decoded.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(decoded).ok()?))
}

/// Marks a live instance.
pub const INSTANCE_MAGIC: u64 = 0x5748_4c54_524b_4931; // "WHLTRKI1"

/// One FMU instance.
#[derive(Debug)]
pub struct Instance {
    magic: u64,
    /// The importer's logger and the logging switches.
    pub logger: Logger,
    mode: Mode,
    config: Config,
    experiment: Experiment,
    clock: Clock,
    simulation: Option<Simulation>,
    last_successful_time: f64,
    terminated: bool,
    last_step_status: fmi2Status,
    resources: Option<PathBuf>,
    /// The values of the last `fmi2GetString`, alive until the next call.
    strings: Vec<std::ffi::CString>,
    /// While the instance is in the error state (`Terminated` through an
    /// `fmi2Error`, not through `fmi2Terminate`): the function that failed
    /// and why, for the message of every call the state refuses. Not part
    /// of an FMU state: `fmi2SetFMUstate` and `fmi2Reset` clear it.
    error_cause: Option<(Function, String)>,
}

/// Arguments of `fmi2Instantiate`, already read from C.
#[derive(Debug)]
pub struct InstantiateArgs<'a> {
    /// `instanceName`.
    pub name: Option<&'a str>,
    /// `fmuType`.
    pub fmu_type: Result<FmuType, String>,
    /// `fmuGUID`.
    pub guid: Option<&'a str>,
    /// `fmuResourceLocation`.
    pub resource_location: Option<&'a str>,
    /// `functions->logger`.
    pub logger: fmi2CallbackLogger,
    /// `functions->componentEnvironment`.
    pub environment: fmi2ComponentEnvironment,
    /// `visible`.
    pub visible: Result<bool, String>,
    /// `loggingOn`.
    pub logging_on: Result<bool, String>,
}

impl Instance {
    /// `fmi2Instantiate`; the error is the message to log.
    pub fn instantiate(args: InstantiateArgs<'_>) -> Result<Instance, (Logger, String)> {
        let name = args.name.unwrap_or("");
        let logger = Logger::new(args.logger, args.environment, name, *args.logging_on.as_ref().unwrap_or(&false));
        let fail = |logger, message: String| Err((logger, format!("fmi2Instantiate: {message}")));
        if args.name.is_none() {
            return fail(logger, "instanceName is NULL".into());
        }
        if name.is_empty() {
            return fail(logger, "instanceName is empty".into());
        }
        let logging_on = match args.logging_on {
            Ok(b) => b,
            Err(e) => return fail(logger, e),
        };
        if let Err(e) = args.visible {
            return fail(logger, e);
        }
        match args.fmu_type {
            Ok(FmuType::CoSimulation) => {}
            Ok(FmuType::ModelExchange) => {
                return fail(logger, "fmuType = fmi2ModelExchange, but WheelTrack is a Co-Simulation FMU only (fmuType must be fmi2CoSimulation = 1)".into())
            }
            Err(e) => return fail(logger, e),
        }
        match args.guid {
            None => return fail(logger, "fmuGUID is NULL".into()),
            Some(g) if g != guid() => {
                return fail(
                    logger,
                    format!("fmuGUID {g} does not match this FMU's GUID {}: the modelDescription.xml belongs to another build", guid()),
                )
            }
            Some(_) => {}
        }
        let resources = match args.resource_location {
            None => None,
            Some(uri) => resource_path(uri),
        };
        let instance = Instance {
            magic: INSTANCE_MAGIC,
            logger: Logger::new(args.logger, args.environment, name, logging_on),
            mode: Mode::Instantiated,
            config: Config::default_scenario(),
            experiment: Experiment::default(),
            clock: Clock::at(0.0),
            simulation: None,
            last_successful_time: 0.0,
            terminated: false,
            last_step_status: fmi2Status::fmi2OK,
            resources,
            strings: Vec::new(),
            error_cause: None,
        };
        let location = match (args.resource_location, &instance.resources) {
            (None, _) => "no resource location".to_string(),
            (Some(_), Some(p)) => format!("resources at {}", p.display()),
            (Some(uri), None) => format!("resource location {uri} (not a file: URI; unused)"),
        };
        instance.event(&format!("fmi2Instantiate: WheelTrack {} instantiated, {location}", guid()));
        Ok(instance)
    }

    /// Whether this is a live instance (its magic is intact).
    pub fn is_live(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    /// Clears the magic before the instance is dropped.
    pub fn retire(&mut self) {
        self.magic = 0;
    }

    /// The current state.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Logs a lifecycle event (category logEvents).
    pub fn event(&self, message: &str) {
        self.logger.log(fmi2Status::fmi2OK, LOG_EVENTS, message);
    }

    /// Logs a function call (category logAll) if that category is on.
    pub fn trace(&self, function: Function, details: impl FnOnce() -> String) {
        if self.logger.emits(LOG_ALL) {
            self.logger.log(fmi2Status::fmi2OK, LOG_ALL, &format!("{}({})", function.name(), details()));
        }
    }

    /// Checks the state machine; the failure names the function and the state.
    pub fn check_state(&self, function: Function) -> Outcome<()> {
        if function.allowed_in(self.mode) {
            Ok(())
        } else if self.mode == Mode::Fatal {
            Err(Failure::error(format!(
                "{} called after an earlier fmi2Fatal: this instance is unusable, only fmi2FreeInstance is allowed",
                function.name()
            )))
        } else if let (Mode::Terminated, Some((failed, reason))) = (self.mode, &self.error_cause) {
            Err(Failure::error(format!(
                "{} is refused: the instance is in the error state since {} failed: {reason}; restore a state (fmi2SetFMUstate) or call fmi2Reset",
                function.name(),
                failed.name()
            )))
        } else {
            Err(Failure::error(format!(
                "{} is not allowed in state {} (allowed in: {})",
                function.name(),
                self.mode.name(),
                function.allowed_states()
            )))
        }
    }

    /// Logs a failure of `function` and applies its consequence for the state machine.
    pub fn fail(&mut self, function: Function, failure: Failure) -> fmi2Status {
        let message = if failure.message.starts_with(function.name()) {
            failure.message
        } else {
            format!("{}: {}", function.name(), failure.message)
        };
        self.logger.log(failure.status, status_category(failure.status), &message);
        match failure.status {
            fmi2Status::fmi2Error if self.mode != Mode::Fatal => {
                // The first error is the cause; a call refused afterwards
                // (or after fmi2Terminate) keeps the message it had.
                if self.mode != Mode::Terminated {
                    let prefix = format!("{}: ", function.name());
                    let reason = message.strip_prefix(&prefix).unwrap_or(&message).to_string();
                    self.error_cause = Some((function, reason));
                }
                self.mode = Mode::Terminated;
            }
            fmi2Status::fmi2Fatal => self.mode = Mode::Fatal,
            _ => {}
        }
        failure.status
    }

    /// Marks the instance unusable.
    pub fn make_fatal(&mut self) {
        self.mode = Mode::Fatal;
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Outcome<fmi2Status> {
        self.logger.set_debug_logging(on, categories).map_err(Failure::error)?;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Outcome<fmi2Status> {
        if !start.is_finite() {
            return Err(Failure::error(format!("startTime = {start} is not finite")));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(Failure::error(format!("stopTime = {stop} must be finite and >= startTime = {start}")));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(Failure::error(format!("tolerance = {tol} must be finite and > 0")));
            }
        }
        self.experiment = Experiment { start, stop, tolerance };
        self.clock = Clock::at(start);
        self.last_successful_time = start;
        let stop_text = stop.map(|s| format!("{s} s")).unwrap_or_else(|| "undefined".into());
        self.event(&format!(
            "fmi2SetupExperiment: start {start} s, stop {stop_text}{}",
            if tolerance.is_some() { " (the tolerance argument is not used: the accuracy control follows the parameter solver.tolerance)" } else { "" }
        ));
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Outcome<fmi2Status> {
        self.mode = Mode::InitializationMode;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2ExitInitializationMode`: builds the simulation (validation and static equilibrium).
    pub fn exit_initialization_mode(&mut self) -> Outcome<fmi2Status> {
        self.ensure_simulation()?;
        self.clock = Clock::at(self.experiment.start);
        self.last_successful_time = self.experiment.start;
        self.terminated = false;
        self.last_step_status = fmi2Status::fmi2OK;
        self.mode = Mode::StepComplete;
        let mut status = fmi2Status::fmi2OK;
        if let Some(sim) = &self.simulation {
            let o = sim.outputs();
            self.event(&format!(
                "fmi2ExitInitializationMode: static equilibrium found, wheel[1].contact_force = {:.6e} N, integrator {} (solver.method = {}), step {} s",
                o.wheels[0].contact_force,
                sim.integration_method().name(),
                self.config.params.solver.method.name(),
                sim.step_size()
            ));
            // A sensor the track never covers reads 0 all run: say so (the CLI warns the same).
            let unloaded = sim.params().vehicle.unloaded_wheelsets_warning();
            for warning in crate::sensor_coverage::warnings(sim.params(), crate::sensor_coverage::fmi_name).into_iter().chain(unloaded) {
                self.logger.log(fmi2Status::fmi2Warning, crate::fmi2::logger::LOG_STATUS_WARNING, &format!("fmi2ExitInitializationMode: {warning}"));
                status = fmi2Status::fmi2Warning;
            }
        }
        Ok(status)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Outcome<fmi2Status> {
        self.mode = Mode::Terminated;
        self.event("fmi2Terminate: terminated");
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2Reset`: back to the instantiated state with the start values.
    pub fn reset(&mut self) -> Outcome<fmi2Status> {
        self.mode = Mode::Instantiated;
        self.error_cause = None;
        self.config = Config::default_scenario();
        self.experiment = Experiment::default();
        self.clock = Clock::at(0.0);
        self.simulation = None;
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.last_step_status = fmi2Status::fmi2OK;
        self.event("fmi2Reset: back to the start values");
        Ok(fmi2Status::fmi2OK)
    }

    fn rename(error: Error, map: &SlotMap) -> String {
        match error {
            Error::InvalidParameter { name, value, allowed } => {
                Error::InvalidParameter { name: map.variable_name(&name), value, allowed }.to_string()
            }
            other => other.to_string(),
        }
    }

    /// The simulation a configuration describes, in static equilibrium at t = 0.
    fn build_simulation(config: &Config, resources: Option<&std::path::Path>) -> Outcome<Simulation> {
        let (mut params, map) = config.to_params().map_err(Failure::error)?;
        config.load_profiles(&mut params, resources).map_err(Failure::error)?;
        // The parameters in use first, with their own messages; then every
        // slot, used or not, against the min/max the XML declares.
        params.validate().map_err(|e| Failure::error(Self::rename(e, &map)))?;
        config.check_declared_ranges().map_err(Failure::error)?;
        let mut sim = Simulation::new(params).map_err(|e| Failure::error(Self::rename(e, &map)))?;
        let inputs = config.inputs;
        for w in 0..MAX_WHEELS {
            sim.set_rail_irregularity(w, inputs.rail_irregularity[w]).map_err(|e| Failure::error(e.to_string()))?;
        }
        sim.set_external_force(inputs.external_force).map_err(|e| Failure::error(e.to_string()))?;
        for (w, &f) in inputs.suspension_force.iter().enumerate() {
            sim.set_suspension_force(w, f).map_err(|e| Failure::error(e.to_string()))?;
        }
        Ok(sim)
    }

    /// Builds the simulation from the configuration unless it is built already.
    fn ensure_simulation(&mut self) -> Outcome<&mut Simulation> {
        if self.simulation.is_none() {
            self.simulation = Some(Self::build_simulation(&self.config, self.resources.as_deref())?);
        }
        match self.simulation.as_mut() {
            Some(sim) => Ok(sim),
            None => Err(Failure::fatal("the simulation vanished while being built")),
        }
    }

    fn outputs(&mut self) -> Outcome<Outputs> {
        Ok(self.output_simulation()?.outputs())
    }

    /// The simulation whose outputs are read: built in initialization mode if need be.
    fn output_simulation(&mut self) -> Outcome<&Simulation> {
        match self.mode {
            Mode::InitializationMode => Ok(self.ensure_simulation()?),
            _ => match &self.simulation {
                Some(sim) => Ok(sim),
                None => Err(Failure::error(
                    "no outputs: the simulation was never initialized (fmi2ExitInitializationMode did not succeed)",
                )),
            },
        }
    }

    fn variable(vr: u32, kind: VarType) -> Outcome<&'static Variable> {
        let v = by_value_reference(vr).ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
        if v.kind != kind {
            return Err(Failure::error(format!(
                "value reference {vr} is the {} variable {}, not a {}",
                v.kind.name(),
                v.name,
                kind.name()
            )));
        }
        Ok(v)
    }

    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`: `write(i, value)` stores result `i`.
    pub fn get_values(&mut self, vrs: &[u32], kind: VarType, mut write: impl FnMut(usize, Value)) -> Outcome<fmi2Status> {
        let mut outputs = None;
        let mut impacts = None;
        for (i, &vr) in vrs.iter().enumerate() {
            let v = Self::variable(vr, kind)?;
            let value = match v.access {
                Access::Output(output) => {
                    if outputs.is_none() {
                        outputs = Some(self.outputs()?);
                    }
                    match &outputs {
                        Some(o) => read_output(output, o),
                        None => return Err(Failure::fatal("outputs vanished")),
                    }
                }
                Access::Impacts(wheel, field) => {
                    if impacts.is_none() {
                        impacts = Some(self.output_simulation()?.impact_statistics());
                    }
                    match &impacts {
                        Some(statistics) => read_impact_output(field, &statistics[wheel]),
                        None => return Err(Failure::fatal("impact statistics vanished")),
                    }
                }
                access => self.config.get(&access).ok_or_else(|| Failure::error(format!("{} cannot be read", v.name)))?,
            };
            write(i, value);
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetString`: the values, as C strings kept by the instance
    /// until its next `fmi2GetString`.
    pub fn get_strings(&mut self, vrs: &[u32]) -> Outcome<&[std::ffi::CString]> {
        let mut strings = Vec::with_capacity(capacity_for(vrs.len()));
        for &vr in vrs {
            let v = Self::variable(vr, VarType::String)?;
            let Access::Text(field) = v.access else { return Err(Failure::fatal(format!("{} has no text", v.name))) };
            let text = std::ffi::CString::new(self.config.text(field))
                .map_err(|_| Failure::error(format!("{} holds a NUL character", v.name)))?;
            strings.push(text);
        }
        self.strings = strings;
        Ok(&self.strings)
    }

    /// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`: `read(i)` is value `i`.
    pub fn set_values(&mut self, vrs: &[u32], kind: VarType, read: impl Fn(usize) -> Value) -> Outcome<fmi2Status> {
        for (i, &vr) in vrs.iter().enumerate() {
            let v = Self::variable(vr, kind)?;
            let value = read(i);
            if let Value::Real(x) = value {
                if !x.is_finite() {
                    return Err(Failure::error(format!("{} = {x}: the value must be finite", v.name)));
                }
            }
            match v.causality {
                Causality::Output => return Err(Failure::error(format!("{} is an output and cannot be set", v.name))),
                Causality::Parameter => {
                    if !matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
                        return Err(Failure::error(format!(
                            "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode (state is {})",
                            v.name,
                            self.mode.name()
                        )));
                    }
                    self.config.set(v, value).map_err(Failure::error)?;
                    self.simulation = None;
                }
                Causality::Input => {
                    if matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
                        // Before the end of initialization an input may change the static
                        // equilibrium (the external force does): rebuild when next needed.
                        self.simulation = None;
                    }
                    // The running simulation first: a value it refuses is not kept
                    // in the configuration either, so fmi2GetReal never reports an
                    // input the simulation does not run with.
                    if let (Some(sim), Access::Input(input), Value::Real(x)) = (self.simulation.as_mut(), v.access, value) {
                        let applied = match input {
                            InputField::Speed => sim.set_speed(x),
                            InputField::RailIrregularity(w) => sim.set_rail_irregularity(w, x),
                            InputField::ExternalForce => sim.set_external_force(x),
                            InputField::SuspensionForce(w) => sim.set_suspension_force(w, x),
                        };
                        applied.map_err(|e| Failure::error(e.to_string()))?;
                    }
                    self.config.set(v, value).map_err(Failure::error)?;
                }
            }
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetString`: `values[i]` is value `i` (already read from C, UTF-8).
    /// Every value is checked before any is kept.
    pub fn set_strings(&mut self, vrs: &[u32], values: &[&str]) -> Outcome<fmi2Status> {
        let mut fields = Vec::with_capacity(capacity_for(vrs.len()));
        for &vr in vrs {
            let v = Self::variable(vr, VarType::String)?;
            let Access::Text(field) = v.access else { return Err(Failure::fatal(format!("{} has no text", v.name))) };
            if !matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
                return Err(Failure::error(format!(
                    "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode (state is {})",
                    v.name,
                    self.mode.name()
                )));
            }
            fields.push(field);
        }
        for (field, value) in fields.into_iter().zip(values) {
            self.config.set_text(field, value.to_string());
            self.simulation = None;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2DoStep`. Everything that could make the call not finish, or
    /// finish with a wrong time, is refused before any work: a step that is
    /// not finite and > 0, one of more than [`MAX_SUBSTEPS`] substeps or of
    /// more work than [`crate::simulation::MAX_STEP_WORK`] (at speed 0
    /// nothing else bounds it), a wrong communication point, a step
    /// past the stop time, and one that the FMU's time cannot resolve (at
    /// t = 1e300 a step of 1e-4 s would not advance the time at all).
    pub fn do_step(&mut self, current: f64, h: f64) -> Outcome<fmi2Status> {
        let outcome = self.try_step(current, h);
        // fmi2GetStatus(fmi2DoStepStatus) reports the failed step, not the one before.
        if let Err(Failure { status: fmi2Status::fmi2Error, .. }) = outcome {
            self.last_step_status = fmi2Status::fmi2Error;
        }
        outcome
    }

    fn try_step(&mut self, current: f64, h: f64) -> Outcome<fmi2Status> {
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!("communicationStepSize = {h} s: it must be > 0 and finite")));
        }
        let solver_step = match self.simulation.as_ref() {
            Some(sim) => sim.step_size(),
            None => return Err(Failure::fatal("fmi2DoStep in StepComplete without a simulation")),
        };
        let substeps = (h / solver_step).ceil();
        if !(substeps.is_finite() && substeps <= MAX_SUBSTEPS as f64) {
            return Err(Failure::error(format!(
                "communicationStepSize = {h:?} s needs {substeps:e} substeps of solver.step = h = {solver_step} s, but one fmi2DoStep takes at most {MAX_SUBSTEPS} (communicationStepSize <= {} s); nothing was done: use shorter communication steps",
                MAX_SUBSTEPS as f64 * solver_step
            )));
        }
        if let Some(Err(e)) = self.simulation.as_ref().map(|sim| sim.check_work(h)) {
            let why = match e {
                Error::InvalidParameter { allowed, .. } => allowed,
                other => other.to_string(),
            };
            return Err(Failure::error(format!(
                "communicationStepSize = {h:?} s is more than one fmi2DoStep takes: {why}; nothing was done: use shorter communication steps"
            )));
        }
        let now = self.clock.now();
        if !current.is_finite() || (current - now).abs() > TIME_TOLERANCE * h {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {current} s does not match the FMU time {now} s (a gap of {:.3e} s; tolerated: {:.1e}·communicationStepSize)",
                current - now,
                TIME_TOLERANCE
            )));
        }
        let next = self.clock.advanced(h);
        let end = next.now();
        if let Some(stop) = self.experiment.stop {
            if end > stop + TIME_TOLERANCE * h {
                return Err(Failure::error(format!(
                    "the step from {now} s by {h} s would end at {end} s, past the stop time {stop} s"
                )));
            }
        }
        let start = self.experiment.start;
        let sim = match self.simulation.as_mut() {
            Some(sim) => sim,
            None => return Err(Failure::fatal("fmi2DoStep in StepComplete without a simulation")),
        };
        let advance = (end - start) - sim.time();
        if !(end.is_finite() && (advance - h).abs() <= 1e-3 * h) {
            return Err(Failure::error(format!(
                "communicationStepSize = {h:?} s cannot be resolved at the FMU time {now:?} s (start time {start:?} s): the step would advance the simulation by {advance:?} s; nothing was done"
            )));
        }
        let before = sim.snapshot();
        let unresolved = sim.step_statistics().unresolved;
        // A finite state can still overflow an output: never fmi2OK with it.
        let outcome = sim.step_to(end - start).and_then(|()| match sim.outputs().non_finite() {
            None => Ok(()),
            Some(_) => Err(Error::NonFinite { t: end - start }),
        });
        match outcome {
            Ok(()) => {
                self.clock = next;
                self.last_successful_time = end;
                // The impacts themselves are no outputs (FMI 2.0 has no
                // lists; their statistics are counted by the simulation):
                // drop them, so that the list does not grow over a long run.
                drop(sim.take_impacts());
                let statistics = sim.step_statistics();
                let status = if statistics.unresolved > unresolved {
                    self.logger.log(
                        fmi2Status::fmi2Warning,
                        crate::fmi2::logger::LOG_STATUS_WARNING,
                        &format!(
                            "fmi2DoStep from {now} s: {} piece(s) of solver.step/64 still exceed solver.tolerance (largest estimate {:.3e} of the static wheel load): the contact force may be inaccurate here; lower solver.step",
                            statistics.unresolved - unresolved,
                            statistics.worst_unresolved
                        ),
                    );
                    fmi2Status::fmi2Warning
                } else {
                    fmi2Status::fmi2OK
                };
                self.last_step_status = status;
                Ok(status)
            }
            Err(error) => {
                let restored = sim.restore(&before);
                let message = format!(
                    "{error}; the FMU stays at t = {now} s{}",
                    if restored.is_err() { " (but its state could not be restored)" } else { "" }
                );
                match error {
                    Error::LeftTrack { .. } => {
                        self.mode = Mode::StepFailed;
                        self.terminated = true;
                        self.last_step_status = fmi2Status::fmi2Discard;
                        Err(Failure::discard(format!(
                            "{message}; the simulation must end here (fmi2GetBooleanStatus(fmi2Terminated) is true)"
                        )))
                    }
                    _ => Err(Failure::error(message)),
                }
            }
        }
    }

    /// `fmi2GetStatus`.
    pub fn status(&self, kind: StatusKind) -> Outcome<fmi2Status> {
        match kind {
            StatusKind::DoStep => Ok(self.last_step_status),
            other => Err(Self::status_unavailable("fmi2GetStatus", other)),
        }
    }

    /// `fmi2GetRealStatus`.
    pub fn real_status(&self, kind: StatusKind) -> Outcome<f64> {
        match kind {
            StatusKind::LastSuccessfulTime => Ok(self.last_successful_time),
            other => Err(Self::status_unavailable("fmi2GetRealStatus", other)),
        }
    }

    /// `fmi2GetBooleanStatus`.
    pub fn boolean_status(&self, kind: StatusKind) -> Outcome<bool> {
        match kind {
            StatusKind::Terminated => Ok(self.terminated),
            other => Err(Self::status_unavailable("fmi2GetBooleanStatus", other)),
        }
    }

    /// Status information a function cannot give: `fmi2Discard` (FMI 2.0 §4.2.3).
    pub fn status_unavailable(function: &str, kind: StatusKind) -> Failure {
        Failure::discard(format!(
            "{function}: {} is not available from this function (available: fmi2GetStatus(fmi2DoStepStatus), fmi2GetRealStatus(fmi2LastSuccessfulTime), fmi2GetBooleanStatus(fmi2Terminated))",
            kind.name()
        ))
    }

    /// `fmi2GetFMUstate`: a pointer-free copy of everything that evolves.
    pub fn save(&self) -> SavedState {
        SavedState {
            mode: self.mode,
            config: self.config.clone(),
            experiment: self.experiment,
            clock: self.clock,
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
            last_step_discarded: self.last_step_status == fmi2Status::fmi2Discard,
            simulation: self.simulation.as_ref().map(|s| s.snapshot()),
        }
    }

    /// `fmi2SetFMUstate`: all or nothing. The state is checked field by
    /// field ([`super::fmu_state::validate`]: a handle from
    /// `fmi2DeSerializeFMUstate` was checked already, but one may come from
    /// another instance), then against its simulation (state length, wheels
    /// on the rail, finite outputs); only then does anything change.
    pub fn restore(&mut self, saved: &SavedState) -> Outcome<fmi2Status> {
        super::fmu_state::validate(saved).map_err(|e| Failure::error(format!("the FMU state is refused: {e}")))?;
        let same_model = self.config.params == saved.config.params
            && self.config.harmonics == saved.config.harmonics
            && self.config.flats == saved.config.flats
            && self.config.profile_files == saved.config.profile_files
            && self.config.rail_file == saved.config.rail_file
            && self.config.sections_text == saved.config.sections_text
            && self.config.voids_text == saved.config.voids_text
            && self.config.profile_max_order == saved.config.profile_max_order
            && self.config.sensor_count == saved.config.sensor_count
            && self.config.sensor_positions == saved.config.sensor_positions;
        let refused = |e| Failure::error(format!("the FMU state is refused: {}", super::fmu_state::snapshot_field(e)));
        match &saved.simulation {
            Some(snapshot) => match self.simulation.as_mut().filter(|_| same_model) {
                Some(sim) => sim.restore(snapshot).map_err(refused)?,
                None => {
                    let mut sim = Self::build_simulation(&saved.config, self.resources.as_deref())
                        .map_err(|f| Failure { message: format!("the FMU state is refused: {}", f.message), ..f })?;
                    sim.restore(snapshot).map_err(refused)?;
                    self.simulation = Some(sim);
                }
            },
            None => self.simulation = None,
        }
        self.config = saved.config.clone();
        self.mode = saved.mode;
        self.error_cause = None;
        self.experiment = saved.experiment;
        self.clock = saved.clock;
        self.last_successful_time = saved.last_successful_time;
        self.terminated = saved.terminated;
        self.last_step_status = if saved.last_step_discarded { fmi2Status::fmi2Discard } else { fmi2Status::fmi2OK };
        self.event(&format!("fmi2SetFMUstate: state {} at t = {} s restored", self.mode.name(), self.clock.now()));
        Ok(fmi2Status::fmi2OK)
    }

    /// Where the resources are, if the importer gave a file: URI.
    pub fn resources(&self) -> Option<&std::path::Path> {
        self.resources.as_deref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_file_uri_forms_give_the_same_path() {
        let want = Some(PathBuf::from("/tmp/a b/resources"));
        assert_eq!(resource_path("file:///tmp/a%20b/resources"), want);
        assert_eq!(resource_path("file:/tmp/a%20b/resources"), want);
        assert_eq!(resource_path("file://localhost/tmp/a%20b/resources"), want);
        assert_eq!(resource_path("file://otherhost/tmp"), None);
        assert_eq!(resource_path("http://example.org/x"), None);
        assert_eq!(resource_path("file:relative"), None);
        assert_eq!(resource_path("file:///bad%2"), None);
    }

    #[test]
    fn clock_repeats_a_step_from_an_integer_count() {
        let mut clock = Clock::at(0.0);
        let h = 1e-4;
        for n in 1..=1500u64 {
            let now = clock.now();
            // the importer's own step: the difference of its points, which wobbles by ulps
            let step = n as f64 * h - (n - 1) as f64 * h;
            assert!((now - (n - 1) as f64 * h).abs() <= 1e-15);
            clock = clock.advanced(step);
            assert_eq!(clock.now(), clock.anchor + n as f64 * clock.step);
        }
        assert_eq!(clock.count, 1500);
        assert_eq!(clock.now(), 1500.0 * h);
        let c2 = clock.advanced(5e-5);
        assert_eq!((c2.anchor, c2.count), (clock.now(), 1));
    }

    #[test]
    fn clock_with_a_full_count_re_anchors() {
        let clock = Clock { anchor: 1.0, step: 1e-300, count: u64::MAX };
        let next = clock.advanced(1e-300);
        assert_eq!((next.anchor, next.step, next.count), (clock.now(), 1e-300, 1));
    }

    #[test]
    fn masks_follow_the_standard() {
        assert!(Function::DoStep.allowed_in(Mode::StepComplete));
        assert!(!Function::DoStep.allowed_in(Mode::Instantiated));
        assert!(Function::SetReal.allowed_in(Mode::Instantiated));
        assert!(!Function::GetReal.allowed_in(Mode::Instantiated));
        assert!(!Function::SetReal.allowed_in(Mode::Terminated));
        assert!(Function::SetFMUstate.allowed_in(Mode::Terminated));
        assert!(Function::FreeInstance.allowed_in(Mode::Fatal));
        assert!(!Function::Reset.allowed_in(Mode::Fatal));
        assert_eq!(Function::ExitInitializationMode.allowed_states(), "InitializationMode");
    }
}
