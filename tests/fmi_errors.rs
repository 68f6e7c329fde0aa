//! Misuse through the exported C functions: every case returns the right
//! status with a logged message naming the problem, and nothing crashes.

mod fmi_support;
#[path = "common/hang_guard.rs"]
mod hang_guard;

use fmi_support::{vr, Args, Fmu};
use std::ffi::CString;
use std::ptr;
use wheeltrack::fmi2::exports::*;
use wheeltrack::fmi2::types::fmi2Status::{fmi2Discard, fmi2Error, fmi2OK};
use wheeltrack::fmi2::types::*;
use wheeltrack::fmi2::value_references::*;
use wheeltrack::fmi2::variables::{variables, Causality, VarType};

fn assert_logged(fmu: &Fmu, needles: &[&str]) {
    let text = fmu.log.text();
    for n in needles {
        assert!(text.contains(n), "log lacks {n:?}:\n{text}");
    }
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_message() {
    let cases: Vec<(Args, &str)> = vec![
        (Args { name: Some(c""), ..Args::default() }, "instanceName is empty"),
        (Args { name: None, ..Args::default() }, "instanceName is NULL"),
        (Args { guid: Some(CString::new("{00000000-0000-0000-0000-000000000000}").unwrap()), ..Args::default() }, "does not match"),
        (Args { guid: None, ..Args::default() }, "fmuGUID is NULL"),
        (Args { fmu_type: fmi2ModelExchange, ..Args::default() }, "Co-Simulation FMU only"),
        (Args { fmu_type: 7, ..Args::default() }, "fmuType = 7 is not an fmi2Type"),
        (Args { visible: 2, ..Args::default() }, "visible = 2 is not an fmi2Boolean"),
        (Args { logging_on: -1, ..Args::default() }, "loggingOn = -1 is not an fmi2Boolean"),
    ];
    for (args, needle) in cases {
        let fmu = Fmu::with(args);
        assert!(fmu.c.is_null(), "instantiated despite: {needle}");
        let messages = fmu.log.messages();
        assert_eq!(messages.len(), 1, "{needle}: {}", fmu.log.text());
        assert_eq!(messages[0].status, fmi2Error as i32);
        assert_eq!(messages[0].category, "logStatusError");
        assert!(messages[0].text.contains(needle), "{needle} not in {}", messages[0].text);
    }
    // Without a logger nothing can be said, and nothing crashes.
    let fmu = Fmu::with(Args { name: Some(c""), logger: false, ..Args::default() });
    assert!(fmu.c.is_null());
    let guid = CString::new(wheeltrack::fmi2::variables::guid()).unwrap();
    // SAFETY: NULL callbacks are refused before any use.
    let c = unsafe { fmi2Instantiate(c"x".as_ptr(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), ptr::null(), 0, 0) };
    assert!(c.is_null());
}

#[test]
fn resource_locations_null_and_both_file_uri_forms_are_accepted() {
    for resources in [None, Some(c"file:///tmp/x/resources"), Some(c"file:/tmp/x/resources"), Some(c"http://example.org/r")] {
        let fmu = Fmu::with(Args { resources, ..Args::default() });
        assert!(!fmu.c.is_null(), "{resources:?}: {}", fmu.log.text());
    }
}

#[test]
fn a_null_logger_never_crashes_even_on_errors() {
    let fmu = Fmu::with(Args { logger: false, logging_on: fmi2True, ..Args::default() });
    assert!(!fmu.c.is_null());
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    assert_eq!(fmu.do_step(5.0, 1e-4), fmi2Error);
    assert!(fmu.log.messages().is_empty());
}

#[test]
fn unknown_value_reference_and_wrong_type() {
    let fmu = Fmu::initialized("vr", None);
    let (status, _) = fmu.get_real(&[99_999]);
    assert_eq!(status, fmi2Error);
    assert_logged(&fmu, &["fmi2GetReal: unknown value reference 99999"]);
    let fmu = Fmu::initialized("type", None);
    let (status, _) = fmu.get_real(&[WT_VR_TRACK_SLEEPERS]);
    assert_eq!(status, fmi2Error);
    assert_logged(&fmu, &["is the Integer variable track.sleepers, not a Real"]);
    let fmu = Fmu::initialized("type2", None);
    let (status, _) = fmu.get_integer(&[WT_VR_SPEED]);
    assert_eq!(status, fmi2Error);
    let fmu = Fmu::initialized("string", None);
    let mut s: fmi2String = ptr::null();
    // SAFETY: arrays of length 1.
    let status = unsafe { fmi2GetString(fmu.c, &WT_VR_SPEED, 1, &mut s) };
    assert_eq!(status, fmi2Error);
    assert_logged(&fmu, &["is the Real variable speed, not a String"]);
}

#[test]
fn an_error_moves_the_instance_to_terminated_and_reset_recovers() {
    let fmu = Fmu::initialized("terminated", None);
    assert_eq!(fmu.get_real(&[42424]).0, fmi2Error);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Error);
    assert_logged(&fmu, &["fmi2DoStep is refused: the instance is in the error state since fmi2GetReal failed: unknown value reference 42424; restore a state (fmi2SetFMUstate) or call fmi2Reset"]);
    // Outputs can still be read for diagnosis.
    assert!(fmu.real("wheel[1].contact_force") > 0.0);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
}

#[test]
fn non_finite_and_out_of_range_inputs_are_refused() {
    for (name, bad, needle) in [
        ("speed", f64::NAN, "speed = NaN: the value must be finite"),
        ("speed", f64::INFINITY, "speed = inf: the value must be finite"),
        ("wheel[2].rail_irregularity", f64::NEG_INFINITY, "wheel[2].rail_irregularity = -inf"),
        ("body.external_force", f64::NAN, "body.external_force = NaN"),
        ("speed", 200.0, "invalid parameter speed = 200: allowed in [0, 150] m/s"),
        ("wheel[1].rail_irregularity", 0.2, "wheel[1].rail_irregularity = 0.2: allowed |r| < 0.05 m"),
    ] {
        let fmu = Fmu::initialized("inputs", None);
        assert_eq!(fmu.set(name, bad), fmi2Error, "{name} = {bad}");
        assert_logged(&fmu, &["fmi2SetReal: ", needle]);
    }
    // Non-finite also before initialization.
    let fmu = Fmu::new("early");
    assert_eq!(fmu.set("speed", f64::NAN), fmi2Error);
    assert_logged(&fmu, &["speed = NaN"]);
    // An out-of-range input set before initialization is named at fmi2ExitInitializationMode.
    let fmu = Fmu::new("late");
    assert_eq!(fmu.set("body.external_force", -5e7), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["fmi2ExitInitializationMode: invalid parameter body.external_force = -50000000"]);
    let fmu = Fmu::new("late2");
    assert_eq!(fmu.set("wheel[1].rail_irregularity", 0.2), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["fmi2ExitInitializationMode: invalid parameter wheel[1].rail_irregularity = 0.2"]);
}

#[test]
fn fixed_parameters_and_outputs_cannot_be_set_after_initialization() {
    let fmu = Fmu::initialized("fixed", None);
    assert_eq!(fmu.set("track.railpad_stiffness", 2e8), fmi2Error);
    assert_logged(&fmu, &["track.railpad_stiffness is a fixed parameter: it can only be set before fmi2ExitInitializationMode (state is StepComplete)"]);
    let fmu = Fmu::initialized("fixed-int", None);
    assert_eq!(fmu.set_integer(&[WT_VR_TRACK_MODES], &[30]), fmi2Error);
    assert_logged(&fmu, &["track.modes is a fixed parameter"]);
    let fmu = Fmu::initialized("output", None);
    assert_eq!(fmu.set("wheel[1].contact_force", 1.0), fmi2Error);
    assert_logged(&fmu, &["wheel[1].contact_force is an output and cannot be set"]);
    // Inputs can be set in every settable state, including Instantiated.
    let fmu = Fmu::new("inputs-early");
    assert_eq!(fmu.set("speed", 20.0), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(fmu.real("speed"), 20.0);
    assert_eq!(fmu.set("speed", 25.0), fmi2OK);
}

#[test]
fn every_parameter_out_of_range_is_named_at_exit_initialization_mode() {
    // Values that break each Real parameter's rule (those that only need to be finite are skipped).
    let only_finite = ["vehicle.moving_force"];
    let mut checked = 0;
    for v in variables().iter().filter(|v| v.causality == Causality::Parameter && v.kind == VarType::Real) {
        if only_finite.contains(&v.name.as_str()) || v.name.ends_with(".initial_angle") || v.name.ends_with(".phase") || v.name.ends_with(".position") {
            continue;
        }
        // Only the slots that are in use are validated: use a flat slot of wheel 1 (in use) and
        // make harmonic slots active through their amplitude.
        if v.name.contains(".flat[") && !v.name.starts_with("wheel[1].flat[1]") && !v.name.starts_with("wheel[2].flat[6]") {
            continue;
        }
        if v.name.contains(".harmonic[") && !v.name.contains("harmonic[1].") && !v.name.contains("harmonic[20].") {
            continue;
        }
        let fmu = Fmu::new("range");
        assert_eq!(fmu.enter_init(), fmi2OK);
        if v.name.starts_with("wheel[2].flat[6]") {
            assert_eq!(fmu.set_integer(&[vr("wheel[2].flat[6].type")], &[2]), fmi2OK);
            assert_eq!(fmu.set("wheel[2].flat[6].depth", 1e-3), fmi2OK);
        }
        let bad = -1e30;
        assert_eq!(fmu.set_real(&[v.value_reference], &[bad]), fmi2OK, "{}", v.name);
        assert_eq!(fmu.exit_init(), fmi2Error, "{} = {bad} was accepted", v.name);
        let error = fmu.last_error();
        assert!(
            error.starts_with(&format!("fmi2ExitInitializationMode: invalid parameter {} = ", v.name)) && error.contains("allowed"),
            "{}: {error}",
            v.name
        );
        checked += 1;
    }
    // 40 scalars with a rule (impacts.threshold the 40th), the amplitude of harmonic slot 1 of all
    // 32 wheels and of slot 20 of wheels 1 and 2 (the others have 4 slots), the three ranged Real
    // fields of two flats, the five Real track.irregularity.* generation parameters (refused
    // off their start value without a spectrum) and the 32 wheelsets' offsets (checked whatever
    // the model, as every vehicle parameter), and the Timoshenko rail's shear modulus and
    // coefficient (checked whatever track.rail_beam says).
    assert_eq!(checked, 40 + 32 + 2 + 3 + 5 + 32 + 2, "Real parameters with a range checked");
}

#[test]
fn integer_parameters_and_codes_are_checked() {
    for (name, bad, at_set, needle) in [
        ("vehicle.model", 5, true, "invalid parameter vehicle.model = 5: allowed 0 (moving force), 1 (half car), 2 (full car), 3 (train) or 4 (wheelsets)"),
        ("contact.model", -1, true, "invalid parameter contact.model = -1: allowed 0 (Hertz) or 1 (Winkler)"),
        ("wheel[1].flat[2].type", 4, true, "invalid parameter wheel[1].flat[2].type = 4"),
        ("wheel[1].flat[2].shape", 3, true, "invalid parameter wheel[1].flat[2].shape = 3"),
        ("track.sleepers", -3, true, "invalid parameter track.sleepers = -3: allowed a non-negative integer"),
        ("track.sleepers", 0, false, "invalid parameter track.sleepers = 0: allowed an integer in 1..=2000"),
        ("track.modes", 29, false, "invalid parameter track.modes = 29: allowed at least 2 per span, 2·(track.sleepers + 1) = 30"),
        ("contact.springs", 2, false, "invalid parameter contact.springs = 2: allowed an integer in 3..=10000"),
    ] {
        let fmu = Fmu::new("codes");
        assert_eq!(fmu.enter_init(), fmi2OK);
        let status = fmu.set_integer(&[vr(name)], &[bad]);
        if at_set {
            assert_eq!(status, fmi2Error, "{name} = {bad}");
        } else {
            assert_eq!(status, fmi2OK);
            assert_eq!(fmu.exit_init(), fmi2Error, "{name} = {bad}");
        }
        assert_logged(&fmu, &[needle]);
    }
}

#[test]
fn validation_names_the_slot_not_the_compact_index() {
    // Slot 2 of wheel 1 emptied: the flat in slot 3 is the second one handed to the model,
    // yet the message must name slot 3.
    let fmu = Fmu::new("slots");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("wheel[1].flat[2].type")], &[0]), fmi2OK);
    assert_eq!(fmu.set("wheel[1].flat[3].depth", 0.5), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["invalid parameter wheel[1].flat[3].depth = 0.5: allowed in (0, R/4"]);
    let fmu = Fmu::new("harmonic-slots");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set("wheel[2].harmonic[7].amplitude", 1e-5), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("wheel[2].harmonic[7].order")], &[101]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["invalid parameter wheel[2].harmonic[7].order = 101: allowed an integer in 1..=100"]);
}

#[test]
fn do_step_checks_the_communication_point_the_step_and_the_stop_time() {
    let h = 1e-4;
    let fmu = Fmu::initialized("gap", None);
    assert_eq!(fmu.do_step(0.0, h), fmi2OK);
    // Rounding drift of the importer's time is tolerated ...
    assert_eq!(fmu.do_step(h * (1.0 + 1e-12), h), fmi2OK);
    // ... a real gap is not.
    assert_eq!(fmu.do_step(3.0 * h, h), fmi2Error);
    assert_logged(&fmu, &["fmi2DoStep: currentCommunicationPoint = 0.0003", "does not match the FMU time 0.0002 s"]);
    for bad in [-1e-4, 0.0, f64::NAN, f64::INFINITY] {
        let fmu = Fmu::initialized("step", None);
        assert_eq!(fmu.do_step(0.0, bad), fmi2Error, "h = {bad}");
        assert_logged(&fmu, &["communicationStepSize", "it must be > 0 and finite"]);
    }
    let fmu = Fmu::initialized("stop", Some(2.5e-4));
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    assert_eq!(fmu.do_step(1e-4, 1e-4), fmi2OK);
    assert_eq!(fmu.do_step(2e-4, 1e-4), fmi2Error);
    assert_logged(&fmu, &["past the stop time 0.00025 s"]);
    let fmu = Fmu::initialized("stop-exact", Some(3e-4));
    for k in 0..3 {
        assert_eq!(fmu.do_step(k as f64 * 1e-4, 1e-4), fmi2OK, "the step ending on the stop time is allowed");
    }
    // A stop time is honoured only when defined: none here, so 1 ms is fine.
    let fmu = Fmu::initialized("no-stop", None);
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2OK);
}

#[test]
fn calls_in_the_wrong_state() {
    let fmu = Fmu::new("states");
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Error);
    assert_logged(&fmu, &["fmi2DoStep is not allowed in state Instantiated"]);
    let fmu = Fmu::new("states2");
    assert_eq!(fmu.get_real(&[WT_VR_SPEED]).0, fmi2Error);
    assert_logged(&fmu, &["fmi2GetReal is not allowed in state Instantiated"]);
    let fmu = Fmu::new("states3");
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["fmi2ExitInitializationMode is not allowed in state Instantiated (allowed in: InitializationMode)"]);
    let fmu = Fmu::new("states4");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2Error);
    assert_logged(&fmu, &["fmi2SetupExperiment is not allowed in state InitializationMode"]);
    let fmu = Fmu::initialized("states5", None);
    assert_eq!(fmu.enter_init(), fmi2Error);
    let fmu = Fmu::initialized("states6", None);
    assert_eq!(fmu.terminate(), fmi2OK);
    assert_eq!(fmu.terminate(), fmi2Error);
    assert_logged(&fmu, &["fmi2Terminate is not allowed in state Terminated"]);
}

#[test]
fn null_pointers_are_refused_and_null_components_are_harmless() {
    let fmu = Fmu::initialized("nulls", None);
    let mut x = 0.0;
    // SAFETY: NULL arrays with nvr > 0 are refused before any use.
    assert_eq!(unsafe { fmi2GetReal(fmu.c, ptr::null(), 1, &mut x) }, fmi2Error);
    assert_logged(&fmu, &["fmi2GetReal: vr is NULL, but its length is 1"]);
    let fmu = Fmu::initialized("nulls2", None);
    // SAFETY: as above.
    assert_eq!(unsafe { fmi2SetReal(fmu.c, &WT_VR_SPEED, 1, ptr::null()) }, fmi2Error);
    assert_logged(&fmu, &["fmi2SetReal: value is NULL"]);
    // nvr = 0 with NULL arrays is fine.
    let fmu = Fmu::initialized("nulls3", None);
    // SAFETY: nothing is read for nvr = 0.
    unsafe {
        assert_eq!(fmi2GetReal(fmu.c, ptr::null(), 0, ptr::null_mut()), fmi2OK);
        assert_eq!(fmi2SetReal(fmu.c, ptr::null(), 0, ptr::null()), fmi2OK);
        assert_eq!(fmi2GetBoolean(fmu.c, ptr::null(), 0, ptr::null_mut()), fmi2OK);
        assert_eq!(fmi2SetString(fmu.c, ptr::null(), 0, ptr::null()), fmi2OK);
        assert_eq!(fmi2GetFMUstate(fmu.c, ptr::null_mut()), fmi2Error);
    }
    assert_logged(&fmu, &["fmi2GetFMUstate: FMUstate is NULL"]);
    // SAFETY (every call below): a NULL component is refused before any use.
    let calls: [fn(fmi2Component) -> fmi2Status; 12] = [
        |c| unsafe { fmi2EnterInitializationMode(c) },
        |c| unsafe { fmi2ExitInitializationMode(c) },
        |c| unsafe { fmi2DoStep(c, 0.0, 1e-4, 0) },
        |c| unsafe { fmi2Terminate(c) },
        |c| unsafe { fmi2Reset(c) },
        |c| unsafe { fmi2SetDebugLogging(c, 1, 0, ptr::null()) },
        |c| unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) },
        |c| unsafe { fmi2GetReal(c, ptr::null(), 0, ptr::null_mut()) },
        |c| unsafe { fmi2SetFMUstate(c, ptr::null_mut()) },
        |c| unsafe { fmi2FreeFMUstate(c, ptr::null_mut()) },
        |c| unsafe { fmi2CancelStep(c) },
        |c| unsafe { fmi2GetStatus(c, 0, ptr::null_mut()) },
    ];
    for (i, call) in calls.iter().enumerate() {
        assert_eq!(call(ptr::null_mut()), fmi2Error, "call {i} with a NULL component");
    }
    // SAFETY: freeing NULL is a no-op.
    unsafe { fmi2FreeInstance(ptr::null_mut()) };
}

#[test]
fn unsupported_functions_say_why() {
    let fmu = Fmu::initialized("unsupported", None);
    let mut out = 0.0;
    // SAFETY: the arguments are never read for an unsupported function; valid anyway.
    let status = unsafe { fmi2GetDirectionalDerivative(fmu.c, &WT_VR_WHEEL1_CONTACT_FORCE, 1, &WT_VR_SPEED, 1, &1.0, &mut out) };
    assert_eq!(status, fmi2Error);
    assert_logged(&fmu, &["fmi2GetDirectionalDerivative: not supported: the FMU declares providesDirectionalDerivative=\"false\""]);
    for (call, needle) in [
        // SAFETY: valid one-element arrays.
        (Box::new(|c| unsafe { fmi2SetRealInputDerivatives(c, &WT_VR_SPEED, 1, &1, &0.0) }) as Box<dyn Fn(fmi2Component) -> fmi2Status>, "canInterpolateInputs"),
        // SAFETY: valid one-element arrays.
        (Box::new(|c| unsafe { fmi2GetRealOutputDerivatives(c, &WT_VR_SPEED, 1, &1, &mut 0.0) }), "maxOutputDerivativeOrder"),
        // SAFETY: a live instance.
        (Box::new(|c| unsafe { fmi2CancelStep(c) }), "canRunAsynchronuously"),
    ] {
        let fmu = Fmu::initialized("unsupported", None);
        assert_eq!(call(fmu.c), fmi2Error);
        assert_logged(&fmu, &["not supported", needle]);
    }
}

#[test]
fn status_queries() {
    let fmu = Fmu::initialized("status", None);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    let mut t = 0.0;
    let mut b = -1;
    let mut i = -1;
    let mut s = fmi2OK;
    // SAFETY: valid out-pointers.
    unsafe {
        assert_eq!(fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert_eq!(fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut b), fmi2OK);
        assert_eq!(fmi2GetStatus(fmu.c, fmi2DoStepStatus, &mut s), fmi2OK);
        assert_eq!(fmi2GetIntegerStatus(fmu.c, fmi2LastSuccessfulTime, &mut i), fmi2Discard);
    }
    assert_eq!((t, b, s), (1e-4, fmi2False, fmi2OK));
    assert_logged(&fmu, &["fmi2GetIntegerStatus: fmi2LastSuccessfulTime is not available"]);
    // Discard does not terminate: stepping goes on.
    assert_eq!(fmu.do_step(1e-4, 1e-4), fmi2OK);
    // SAFETY: valid out-pointer; the kind is checked.
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, 9, &mut t) }, fmi2Error);
    assert_logged(&fmu, &["s = 9 is not an fmi2StatusKind"]);
}

#[test]
fn do_step_status_reports_a_failed_step() {
    let fmu = Fmu::initialized("failed-step", None);
    let status = |fmu: &Fmu| {
        let mut s = fmi2OK;
        // SAFETY: a valid out-pointer.
        assert_eq!(unsafe { fmi2GetStatus(fmu.c, fmi2DoStepStatus, &mut s) }, fmi2OK);
        s
    };
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    assert_eq!(status(&fmu), fmi2OK);
    assert_eq!(fmu.do_step(5.0, 1e-4), fmi2Error);
    assert_eq!(status(&fmu), fmi2Error);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(status(&fmu), fmi2OK);
}

/// exact_linear (the moving force) with a support rate so high that a
/// remainder needed 1e13 exponential RK4 pieces: fmi2DoStep hung. Refused at
/// initialization, naming solver.step.
#[test]
fn a_support_rate_too_high_for_exact_linear_remainders_is_refused_at_initialization() {
    let fmu = Fmu::initializing("exact-remainder", None);
    assert_eq!(fmu.set_integer(&[vr("vehicle.model")], &[0]), fmi2OK);
    for k in 1..=6 {
        assert_eq!(fmu.set_integer(&[vr(&format!("wheel[1].flat[{k}].type"))], &[0]), fmi2OK);
    }
    // Within the declared ranges (damping <= 1e9 N·s/m): a light ballast.
    assert_eq!(fmu.set("track.ballast_damping", 1e9), fmi2OK);
    assert_eq!(fmu.set("track.ballast_mass", 1e-3), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["solver.step", "exact_linear"]);
}

/// A garbage count (far beyond the arrays) fails on the first bad entry;
/// reserving room for it aborted the process.
#[test]
fn a_huge_count_fails_on_its_first_entry_without_aborting() {
    const HUGE: usize = 1 << 44;
    let vrs = [777_777u32];
    let nulls = [ptr::null::<std::ffi::c_char>(); 1];
    let bad = [5 as fmi2Boolean];
    type Call = Box<dyn Fn(fmi2Component) -> fmi2Status>;
    let cases: Vec<(Call, &str)> = vec![
        // SAFETY (every case): deliberately wrong counts; only entry 0 is read before the error.
        (Box::new(move |c| unsafe { fmi2GetString(c, vrs.as_ptr(), HUGE, [ptr::null(); 1].as_mut_ptr()) }), "unknown value reference 777777"),
        (Box::new(move |c| unsafe { fmi2SetString(c, vrs.as_ptr(), HUGE, nulls.as_ptr()) }), "value[0] is NULL"),
        (Box::new(move |c| unsafe { fmi2SetBoolean(c, vrs.as_ptr(), HUGE, bad.as_ptr()) }), "value[0]"),
        (Box::new(move |c| unsafe { fmi2SetDebugLogging(c, fmi2True, HUGE, nulls.as_ptr()) }), "categories[0] is NULL"),
    ];
    for (call, needle) in cases {
        // Initialization mode: each of these functions may be called.
        let fmu = Fmu::initializing("huge", None);
        assert_eq!(call(fmu.c), fmi2Error);
        assert_logged(&fmu, &[needle]);
    }
}

#[test]
fn serialized_states_that_are_corrupted_truncated_or_foreign_are_refused() {
    let fmu = Fmu::initialized("blob", None);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    let mut state: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: valid pointers; the state is freed below.
    unsafe {
        assert_eq!(fmi2GetFMUstate(fmu.c, &mut state), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, state, &mut size), fmi2OK);
    }
    let mut blob = vec![0u8; size];
    // SAFETY: a buffer of `size` bytes.
    assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, state, blob.as_mut_ptr().cast(), size) }, fmi2OK);
    // SAFETY: a buffer one byte short is refused before writing.
    assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, state, blob.as_mut_ptr().cast(), size - 1) }, fmi2Error);
    assert_logged(&fmu, &["but this state serializes to"]);

    let guid = wheeltrack::fmi2::variables::guid();
    let mut corrupted = blob.clone();
    corrupted[size / 2] ^= 0x40;
    let mut foreign_guid = blob.clone();
    let at = foreign_guid.windows(guid.len()).position(|w| w == guid.as_bytes()).unwrap();
    foreign_guid[at + 1] = if foreign_guid[at + 1] == b'0' { b'1' } else { b'0' };
    let mut newer = blob.clone();
    newer[8] = 99;
    let cases: [(&[u8], &str); 7] = [
        (&blob[..size - 3], "truncated"),
        (&blob[..10], "truncated"),
        (&corrupted, "corrupted (checksum mismatch)"),
        (&foreign_guid, "belongs to another FMU"),
        (&newer, "format version 99"),
        (b"PK\x03\x04 definitely not a state of this FMU, just bytes", "not a serialized WheelTrack FMU state"),
        (&[blob.clone(), vec![0]].concat(), "trailing bytes"),
    ];
    for (bytes, needle) in cases {
        let fresh = Fmu::new("fresh");
        let mut restored: fmi2FMUstate = ptr::null_mut();
        // SAFETY: `bytes` has the stated length.
        let status = unsafe { fmi2DeSerializeFMUstate(fresh.c, bytes.as_ptr().cast(), bytes.len(), &mut restored) };
        assert_eq!(status, fmi2Error, "{needle}");
        assert!(restored.is_null());
        assert_logged(&fresh, &["fmi2DeSerializeFMUstate: ", needle]);
    }
    // The intact blob works in a fresh instance.
    let fresh = Fmu::new("fresh");
    let mut restored: fmi2FMUstate = ptr::null_mut();
    // SAFETY: valid blob and pointers; both states freed.
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr().cast(), size, &mut restored), fmi2OK);
        assert_eq!(fmi2SetFMUstate(fresh.c, restored), fmi2OK, "{}", fresh.log.text());
        assert_eq!(fmi2FreeFMUstate(fresh.c, &mut restored), fmi2OK);
        assert!(restored.is_null());
        assert_eq!(fmi2FreeFMUstate(fresh.c, &mut restored), fmi2OK, "freeing NULL is a no-op");
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), fmi2OK);
    }
    assert_eq!(fresh.do_step(1e-4, 1e-4), fmi2OK, "{}", fresh.log.text());
}

#[test]
fn logging_honours_logging_on_and_categories_with_a_fixed_format() {
    let quiet = Fmu::initialized("quiet", None);
    assert!(quiet.log.messages().is_empty(), "loggingOn = false: no debug messages: {}", quiet.log.text());
    let loud = Fmu::with(Args { logging_on: fmi2True, ..Args::default() });
    assert_eq!(loud.setup(0.0, None), fmi2OK);
    assert_eq!(loud.enter_init(), fmi2OK);
    assert_eq!(loud.exit_init(), fmi2OK);
    let messages = loud.log.messages();
    assert!(messages.iter().any(|m| m.category == "logEvents" && m.text.contains("static equilibrium found")));
    assert!(messages.iter().all(|m| m.instance == "test"));
    assert!(messages.iter().any(|m| m.category == "logEvents" && m.text.starts_with("fmi2Instantiate: WheelTrack")));
    // Only logStatusError: lifecycle events stop, errors still come.
    let names = [c"logStatusError".as_ptr()];
    // SAFETY: one valid category name.
    assert_eq!(unsafe { fmi2SetDebugLogging(loud.c, fmi2True, 1, names.as_ptr()) }, fmi2OK);
    loud.log.clear();
    assert_eq!(loud.terminate(), fmi2OK);
    assert!(loud.log.messages().is_empty(), "{}", loud.log.text());
    // A '%' in a message is printed, never interpreted: the format is always "%s".
    let evil = [c"%s%s%n%s".as_ptr()];
    // SAFETY: one valid (if odd) category name.
    assert_eq!(unsafe { fmi2SetDebugLogging(loud.c, fmi2True, 1, evil.as_ptr()) }, fmi2Error);
    assert_logged(&loud, &["unknown log category \"%s%s%n%s\""]);
    // Switching the status category off silences errors too.
    let silenced = Fmu::initialized("silenced", None);
    let off = [c"logStatusError".as_ptr()];
    // SAFETY: one valid category name.
    assert_eq!(unsafe { fmi2SetDebugLogging(silenced.c, fmi2False, 1, off.as_ptr()) }, fmi2OK);
    assert_eq!(silenced.get_real(&[777_777]).0, fmi2Error);
    assert!(silenced.log.messages().is_empty());
}

#[test]
fn enabling_named_debug_categories_keeps_errors_logged() {
    let fmu = Fmu::initialized("events", None);
    let names = [c"logEvents".as_ptr()];
    // SAFETY: one valid category name.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, names.as_ptr()) }, fmi2OK);
    fmu.log.clear();
    assert_eq!(fmu.get_real(&[777_777]).0, fmi2Error);
    let messages = fmu.log.messages();
    assert!(
        messages.iter().any(|m| m.category == "logStatusError" && m.status == fmi2Error as i32),
        "the status categories stay on: {}",
        fmu.log.text()
    );
}

#[test]
fn no_warnings_in_normal_operation() {
    let fmu = Fmu::with(Args { logging_on: fmi2True, ..Args::default() });
    let all = [c"logAll".as_ptr()];
    // SAFETY: one valid category name.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, all.as_ptr()) }, fmi2OK);
    assert_eq!(fmu.setup(0.0, Some(0.01)), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    for k in 0..100 {
        assert_eq!(fmu.do_step(k as f64 * 1e-4, 1e-4), fmi2OK);
        fmu.outputs();
    }
    assert_eq!(fmu.terminate(), fmi2OK);
    let messages = fmu.log.messages();
    assert!(messages.iter().any(|m| m.category == "logAll" && m.text.starts_with("fmi2DoStep")), "logAll traces calls");
    assert!(messages.iter().all(|m| m.status == fmi2OK as i32), "{}", fmu.log.text());
}

#[test]
fn a_wheel_leaving_the_track_discards_the_step_and_asks_to_terminate() {
    let fmu = Fmu::new("runaway");
    assert_eq!(fmu.enter_init(), fmi2OK);
    // 9 m of rail; the front wheel starts 0.1 m before its end and runs at 33 m/s.
    assert_eq!(fmu.set("vehicle.initial_position", 8.9), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    let h = 1e-4;
    let mut k = 0;
    let status = loop {
        let s = fmu.do_step(k as f64 * h, h);
        if s != fmi2OK || k > 100 {
            break s;
        }
        k += 1;
    };
    assert_eq!(status, fmi2Discard, "{}", fmu.log.text());
    // Its bedding reaches the rail end x + delta_b = L after (9 - 0.04 - 8.9) m / 33.3 m/s = 1.8 ms:
    // the step from 1.7 ms (k = 17) is the one that fails.
    assert_eq!(k, 17, "left in step {k}");
    assert_logged(&fmu, &["fmi2DoStep: wheel[1] left the track", "fmi2GetBooleanStatus(fmi2Terminated) is true"]);
    let mut terminated = 0;
    let mut last = 0.0;
    // SAFETY: valid out-pointers.
    unsafe {
        assert_eq!(fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut terminated), fmi2OK);
        assert_eq!(fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut last), fmi2OK);
    }
    assert_eq!(terminated, fmi2True);
    assert!((last - k as f64 * h).abs() < 1e-12);
    // The outputs are those of the last good point, and the instance only terminates from here.
    assert!(fmu.real("wheel[1].position") < 9.0);
    assert_eq!(fmu.do_step(k as f64 * h, h), fmi2Error);
    assert_logged(&fmu, &["fmi2DoStep is not allowed in state StepFailed"]);
}

#[test]
fn an_unstable_step_is_refused_and_a_too_short_bedding_is_an_error_not_a_panic() {
    // A Hertz spring a hundred thousand times too stiff for the step would
    // diverge: the stability check refuses it at initialization, naming the step.
    let fmu = Fmu::new("diverges");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[WT_VR_CONTACT_MODEL], &[0]), fmi2OK);
    assert_eq!(fmu.set("contact.hertz_constant", 1e-13), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["fmi2ExitInitializationMode: invalid parameter solver.step", "the wheel on its contact spring"]);

    // A bedding of 12 mm carries the static load but not the first flat impact.
    let fmu = Fmu::new("bedding");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set("contact.bedding_half_length", 0.012), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    let status = (0..400).map(|k| fmu.do_step(k as f64 * 1e-4, 1e-4)).find(|s| *s != fmi2OK);
    assert_eq!(status, Some(fmi2Error));
    assert_logged(&fmu, &["contact.bedding_half_length = 0.012 m is too short for the contact zone of wheel[1]"]);
}

/// Issue 9, item 3: the moving force with the default flats (the start
/// values carry the default scenario's three flats on wheel 1) is refused at
/// ExitInitializationMode, naming the flat's slot; with the flats cleared it runs.
#[test]
fn the_moving_force_refuses_flats_and_harmonics() {
    let fmu = Fmu::new("moving-force-flats");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("vehicle.model")], &[0]), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("wheel[1].flat[1].type")], &[0]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["invalid parameter wheel[1].flat[2].type", "the moving force has no wheel"]);

    let fmu = Fmu::new("moving-force-harmonic");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("vehicle.model")], &[0]), fmi2OK);
    for k in 1..=6 {
        assert_eq!(fmu.set_integer(&[vr(&format!("wheel[1].flat[{k}].type"))], &[0]), fmi2OK);
    }
    assert_eq!(fmu.set("wheel[2].harmonic[4].amplitude", 1e-5), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["invalid parameter wheel[2].harmonic[4].amplitude = 0.00001", "the moving force has no wheel"]);

    let fmu = Fmu::new("moving-force-round");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("vehicle.model")], &[0]), fmi2OK);
    for k in 1..=6 {
        assert_eq!(fmu.set_integer(&[vr(&format!("wheel[1].flat[{k}].type"))], &[0]), fmi2OK);
    }
    assert_eq!(fmu.exit_init(), fmi2OK);
}

/// Issue 9, item 5: `fmi2DoStep(c, 0, DBL_MAX, fmi2True)` never returned
/// (H/h overflowed, the substep length became 0); at speed 0 a step of 1e6 s
/// meant 1e10 substeps. Both are refused at once, before any work, naming
/// communicationStepSize, solver.step and the cap (every output unchanged,
/// bit for bit; work is checked, not time: [`hang_guard`] aborts the run if
/// the call has not returned after a minute); after fmi2Reset the instance
/// runs again.
#[test]
fn do_step_with_a_step_of_more_than_1e7_substeps_returns_at_once_with_an_error() {
    for (speed, h) in [(120.0 / 3.6, f64::MAX), (0.0, 1e6), (0.0, 1e-4 * 1.0e7 * (1.0 + 1e-9)), (33.0, 1e300)] {
        let fmu = Fmu::new("huge");
        assert_eq!(fmu.set("speed", speed), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2OK);
        let bits = |o: Vec<f64>| o.into_iter().map(f64::to_bits).collect::<Vec<_>>();
        let outputs = bits(fmu.outputs());
        // SAFETY: a live instance.
        let status = hang_guard::returns(format!("fmi2DoStep(H = {h})"), || unsafe { fmi2DoStep(fmu.c, 0.0, h, fmi2True) });
        assert_eq!(status, fmi2Error, "H = {h}");
        assert_eq!(bits(fmu.outputs()), outputs, "H = {h}: an output changed, so work was done");
        assert_logged(
            &fmu,
            &[
                &format!("fmi2DoStep: communicationStepSize = {h:?} s needs"),
                "substeps of solver.step = h = 0.0001 s, but one fmi2DoStep takes at most 10000000",
                "communicationStepSize <= 1000 s",
                "nothing was done",
            ],
        );
        assert_eq!(fmu.real("wheel[1].position"), 3.7, "nothing moved");
        assert_eq!(fmu.reset(), fmi2OK);
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2OK);
        assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    }
    // Exactly the cap is allowed: checked with a cheap model (the moving
    // force at speed 0 and the largest step: 1e7 exact steps would be slow,
    // so only the refusal of one more is run, and the count at the cap).
    let sim = wheeltrack::Simulation::new(wheeltrack::Params::default()).unwrap();
    assert_eq!(sim.substeps(1e-4 * 1e7), 10_000_000);
    assert!(sim.check_substeps(1e-4 * 1e7).is_ok());
    assert!(sim.check_substeps(1e-4 * 1e7 * (1.0 + 1e-9)).is_err());
}

/// Where the FMU's time cannot resolve the step (a start time of 1e300 s),
/// the step would have returned fmi2OK without advancing anything: refused.
#[test]
fn a_step_the_fmu_time_cannot_resolve_is_refused_not_silently_skipped() {
    let fmu = Fmu::new("far");
    assert_eq!(fmu.setup(1e300, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(fmu.do_step(1e300, 1e-4), fmi2Error);
    assert_logged(&fmu, &["communicationStepSize = 0.0001 s cannot be resolved at the FMU time 1e300 s", "would advance the simulation by 0.0 s"]);
    // A late but representable start works.
    let fmu = Fmu::new("late");
    assert_eq!(fmu.setup(1e4, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    for k in 0..3 {
        assert_eq!(fmu.do_step(1e4 + k as f64 * 1e-4, 1e-4), fmi2OK, "{}", fmu.log.text());
    }
}

/// Issue 9, item 4 through the FMU: solver.step = 1e-300 hung fmi2DoStep;
/// now fmi2ExitInitializationMode refuses it, naming the range.
#[test]
fn a_solver_step_below_1e_7_is_refused_at_exit_initialization_mode() {
    for tiny in [1e-300, 1e-9] {
        let fmu = Fmu::new("tiny");
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.set("solver.step", tiny), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2Error);
        assert_logged(&fmu, &[&format!("fmi2ExitInitializationMode: invalid parameter solver.step = {tiny:e}: allowed in [1e-7, 1e-3] s")]);
    }
}

/// A valid serialized state of an initialized instance after two steps, and
/// the decoded state, to be changed and serialized again (with a correct
/// checksum: what a crafted or buggy blob looks like).
fn decoded_state() -> (Fmu, wheeltrack::fmi2::fmu_state::SavedState) {
    let fmu = Fmu::initialized("source", None);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    assert_eq!(fmu.do_step(1e-4, 1e-4), fmi2OK);
    let (status, mut state) = fmu.get_state();
    assert_eq!(status, fmi2OK);
    let (status, blob) = fmu.serialize(state);
    assert_eq!(status, fmi2OK);
    assert_eq!(fmu.free_state(&mut state), fmi2OK);
    let saved = wheeltrack::fmi2::fmu_state::deserialize(&blob).unwrap();
    (fmu, saved)
}

/// Issue 9, item 7: fmi2DeSerializeFMUstate checked only `state` and
/// `time`; a NaN or infinite rail irregularity, external force, peak, clock
/// or last successful time was accepted, and fmi2OK then came with
/// penetration = -inf or a NaN force ratio. Every field is now checked and a
/// bad one refused with fmi2Error naming it; fmi2SetFMUstate applies the
/// same checks (and the model-dependent ones) to any handle.
#[test]
fn a_deserialized_state_with_a_non_finite_or_inconsistent_field_is_refused_naming_it() {
    use wheeltrack::fmi2::fmu_state::{serialize, SavedState};
    type Change = fn(&mut SavedState);
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let cases: Vec<(Change, &str)> = vec![
        (|s| s.simulation.as_mut().unwrap().rail_irregularity[0] = f64::NAN, "field simulation.rail_irregularity[1] = NaN: allowed |r| < 0.05 m"),
        (|s| s.simulation.as_mut().unwrap().rail_irregularity[1] = f64::NEG_INFINITY, "field simulation.rail_irregularity[2] = -inf"),
        (|s| s.simulation.as_mut().unwrap().rail_irregularity[0] = 0.2, "field simulation.rail_irregularity[1] = 0.2: allowed |r| < 0.05 m"),
        (|s| s.simulation.as_mut().unwrap().external_force = f64::INFINITY, "field simulation.external_force = inf: allowed |F| < 1e7 N"),
        (|s| s.simulation.as_mut().unwrap().peak[0].force = f64::NAN, "field simulation.peak[1].force = NaN: allowed finite and >= 0 N"),
        (|s| s.simulation.as_mut().unwrap().peak[1].force = -1.0, "field simulation.peak[2].force = -1"),
        (|s| s.simulation.as_mut().unwrap().peak[0].time = f64::INFINITY, "field simulation.peak[1].time = inf"),
        (|s| s.simulation.as_mut().unwrap().peak[0].distance = f64::NAN, "field simulation.peak[1].distance = NaN"),
        (|s| s.simulation.as_mut().unwrap().speed = 151.0, "field simulation.speed = 151: allowed in [0, 150] m/s"),
        (|s| s.simulation.as_mut().unwrap().time = f64::NAN, "field simulation.time = NaN"),
        (|s| s.simulation.as_mut().unwrap().time = 1.0, "field simulation.time = 1: allowed the communication time"),
        (|s| s.simulation.as_mut().unwrap().state[3] = f64::INFINITY, "field simulation.state[3] = inf: allowed finite"),
        (|s| s.clock.anchor = f64::NAN, "field clock.anchor = NaN: allowed finite"),
        (|s| s.clock.step = f64::INFINITY, "field clock.step = inf"),
        (|s| s.clock.count = 0, "field clock.count = 0: allowed 0 exactly when clock.step = 0"),
        (|s| s.clock.count = u64::MAX, "field simulation.time"),
        (|s| s.last_successful_time = f64::INFINITY, "field last_successful_time = inf"),
        (|s| s.last_successful_time = 1.0, "field last_successful_time = 1: allowed finite, in [experiment.start, communication time]"),
        (|s| s.experiment.start = f64::NAN, "field experiment.start = NaN"),
        (|s| s.experiment.stop = Some(1e-4), "field clock (communication time) = 0.0002 s: allowed <= experiment.stop"),
        (|s| s.experiment.tolerance = Some(-1.0), "field experiment.tolerance = -1"),
        (|s| s.config.inputs.speed = 20.0, "field simulation.speed = 33.33"),
        (|s| s.config.params.track.railpad_stiffness = f64::NAN, "field config: track.railpad_stiffness = NaN: allowed finite"),
        (|s| s.config.harmonics[0][3].order = -2, "config: invalid parameter wheel[1].harmonic[4].order = -2"),
        (|s| s.config.flats[1][0].kind = 9, "config: invalid parameter wheel[2].flat[1].type = 9"),
        (|s| s.config.sensor_count = 17, "field config: sensors.count = 17: allowed an integer in 0..=16"),
        (|s| s.terminated = true, "field terminated = true: allowed only in StepFailed or Terminated (mode is StepComplete)"),
        (|s| s.simulation = None, "field simulation = none: allowed a simulation in mode StepComplete"),
        (|s| s.mode = wheeltrack::fmi2::instance::Mode::InitializationMode, "field clock = 0.0002 s (last_successful_time 0.0002 s): allowed experiment.start = 0 s in mode InitializationMode"),
    ];
    let _ = (nan, inf);
    let (_source, saved) = decoded_state();
    for (change, needle) in cases {
        let mut bad = saved.clone();
        change(&mut bad);
        let blob = serialize(&bad).unwrap();
        let fresh = Fmu::new("fresh");
        let (status, state) = fresh.deserialize(&blob);
        assert_eq!(status, fmi2Error, "accepted: {needle}");
        assert!(state.is_null());
        assert_logged(&fresh, &["fmi2DeSerializeFMUstate: the serialized FMU state is refused: ", needle]);
    }
    // The unchanged state round-trips, and its outputs are finite.
    let fresh = Fmu::new("fresh");
    let (status, mut state) = fresh.deserialize(&serialize(&saved).unwrap());
    assert_eq!(status, fmi2OK, "{}", fresh.log.text());
    assert_eq!(fresh.set_state(state), fmi2OK, "{}", fresh.log.text());
    assert!(fresh.outputs().iter().all(|x| x.is_finite()));
    assert_eq!(fresh.free_state(&mut state), fmi2OK);
}

/// What only the instance can check, at fmi2SetFMUstate: a state vector of
/// another length, a vehicle off the rail, a finite state whose outputs
/// overflow. Refused with the field named, and nothing changes: the
/// instance keeps its time and outputs.
#[test]
fn set_fmu_state_refuses_a_state_that_does_not_fit_the_model_and_changes_nothing() {
    use wheeltrack::fmi2::fmu_state::{serialize, SavedState};
    type Change = fn(&mut SavedState);
    let cases: Vec<(Change, &str)> = vec![
        (|s| s.simulation.as_mut().unwrap().state.push(0.0), "field simulation.state = "),
        (
            |s| {
                let snap = s.simulation.as_mut().unwrap();
                *snap.state.last_mut().unwrap() = 50.0;
            },
            "field simulation.state (distance travelled) = 50 m: allowed a position with every wheel on the rail",
        ),
        (
            |s| {
                let snap = s.simulation.as_mut().unwrap();
                snap.state[0] = f64::MAX;
                snap.state[1] = f64::MAX;
            },
            "field simulation.state = a state whose output wheel[1].penetration is not finite: allowed a state with finite outputs",
        ),
    ];
    let (_source, saved) = decoded_state();
    for (change, needle) in cases {
        let mut bad = saved.clone();
        change(&mut bad);
        let fmu = Fmu::initialized("target", None);
        assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
        let before = fmu.outputs();
        let (status, mut state) = fmu.deserialize(&serialize(&bad).unwrap());
        assert_eq!(status, fmi2OK, "{needle}: only the model can refuse it: {}", fmu.log.text());
        assert_eq!(fmu.set_state(state), fmi2Error, "accepted: {needle}");
        assert_logged(&fmu, &["fmi2SetFMUstate: the FMU state is refused: ", needle]);
        assert_eq!(fmu.outputs(), before, "{needle}: the instance changed");
        assert_eq!(fmu.free_state(&mut state), fmi2OK);
    }
}

/// Found by tests/fmi_fuzz.rs (a mutated state): track.youngs_modulus =
/// 1.7e308 passed validation and the first fmi2DoStep never returned.
/// Now fmi2ExitInitializationMode refuses it, by its physical range (issue 26).
#[test]
fn a_track_whose_rail_modes_overflow_is_refused_at_initialization_not_hung_in_do_step() {
    let fmu = Fmu::new("stiff");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set("track.youngs_modulus", 1.7e308), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["fmi2ExitInitializationMode: invalid parameter track.youngs_modulus = 1.7e308: allowed > 0 and <= 10000000000000 N/m²"]);
}

#[test]
fn sensors_beyond_16_and_a_position_that_is_not_finite_are_named_at_exit_initialization_mode() {
    let fmu = Fmu::new("sensors");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[17]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert_logged(&fmu, &["fmi2ExitInitializationMode: invalid parameter sensors.count = 17: allowed an integer in 0..=16"]);
    let fmu = Fmu::new("sensors");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[-1]), fmi2Error);
    assert_logged(&fmu, &["invalid parameter sensors.count = -1: allowed a non-negative integer"]);
    let fmu = Fmu::new("sensors");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[3]), fmi2OK);
    // As for every Real variable, fmi2SetReal itself refuses a value that is not finite.
    assert_eq!(fmu.set("sensor[3].position", f64::NAN), fmi2Error);
    assert_logged(&fmu, &["sensor[3].position = NaN: the value must be finite"]);
    // 16 sensors, any finite positions (on and off the rail), initialize.
    let fmu = Fmu::new("sensors");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[16]), fmi2OK);
    assert_eq!(fmu.set("sensor[16].position", -1e6), fmi2OK);
    // Accepted; the sensors off the rail (all 16: the others start at 0) are
    // named in warnings (issue 27.7).
    assert_eq!(fmu.exit_init(), fmi2Status::fmi2Warning, "{}", fmu.log.text());
    assert!(fmu.log.text().contains("sensor[16].position = -1000000 m is off the finite track"), "{}", fmu.log.text());
}

/// Issue 11: a defect on a wheel the vehicle does not have, and a whole car
/// on a finite track too short for it, are refused at initialization naming
/// the variable; a finite track it fits on takes it (issue 27).
#[test]
fn a_wheel_beyond_the_vehicle_and_a_full_car_on_a_short_finite_track_are_named() {
    let fmu = Fmu::new("wheel5");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("wheel[5].flat[1].type")], &[3]), fmi2OK);
    assert_eq!(fmu.set("wheel[5].flat[1].depth", 1e-3), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    let error = fmu.last_error();
    assert!(error.contains("invalid parameter wheel[5].flat[1].type") && error.contains("has 2 wheels"), "{error}");

    // The default finite rail is shorter than the car: named, with what fits.
    let fmu = Fmu::new("full-car-finite");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("vehicle.model")], &[2]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    let error = fmu.last_error();
    assert!(error.contains("invalid parameter track.sleepers") && error.contains("track.kind = moving"), "{error}");

    // A finite rail the car fits on takes it (issue 27).
    let fmu = Fmu::new("full-car-long-finite");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("vehicle.model"), vr("track.sleepers")], &[2, 239]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.last_error());
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2OK);
    let ratio = fmu.real("wheel[4].force_ratio");
    assert!((ratio - 1.0).abs() < 1e-2, "wheel[4].force_ratio = {ratio} on the finite track");

    let fmu = Fmu::new("full-car-moving");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("vehicle.model"), vr("track.kind")], &[2, 1]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.last_error());
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2OK);
    let ratio = fmu.real("wheel[4].force_ratio");
    println!("wheel[4].force_ratio = {ratio}, wheel[1] {}", fmu.real("wheel[1].force_ratio"));
    assert!((ratio - 1.0).abs() < 1e-2, "wheel[4].force_ratio = {ratio}");
}

/// After an fmi2Error the calls the error state refuses say which call
/// failed and why, not "not allowed in state Terminated" (which the user
/// never asked for with fmi2Terminate); the first error stays the cause
/// however many calls are refused after it; fmi2SetFMUstate and fmi2Reset
/// leave the error state, and after fmi2Terminate the old message stands.
/// Which calls are allowed is the same in both ways into Terminated.
#[test]
fn after_an_error_refused_calls_name_the_call_that_failed_and_why() {
    let fmu = Fmu::initialized("error-state", None);
    let (status, saved) = fmu.get_state();
    assert_eq!(status, fmi2OK);
    assert_eq!(fmu.set_real(&[WT_VR_SPEED], &[-1.0]), fmi2Error);
    let cause = fmu.last_error();
    assert!(cause.starts_with("fmi2SetReal: ") && cause.contains("speed"), "{cause}");
    let reason = cause.strip_prefix("fmi2SetReal: ").unwrap();
    let refused = |function: &str| {
        format!("{function} is refused: the instance is in the error state since fmi2SetReal failed: {reason}; restore a state (fmi2SetFMUstate) or call fmi2Reset")
    };
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Error);
    assert_eq!(fmu.last_error(), refused("fmi2DoStep"));
    assert_eq!(fmu.set_real(&[WT_VR_SPEED], &[10.0]), fmi2Error);
    assert_eq!(fmu.last_error(), refused("fmi2SetReal"), "the first error stays the cause");
    assert_eq!(fmu.terminate(), fmi2Error);
    assert_eq!(fmu.last_error(), refused("fmi2Terminate"));
    assert!(!fmu.log.text().contains("not allowed in state Terminated"), "{}", fmu.log.text());
    // Restoring a state leaves the error state.
    assert_eq!(fmu.set_state(saved), fmi2OK, "{}", fmu.log.text());
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK, "{}", fmu.log.text());
    let mut saved = saved;
    assert_eq!(fmu.free_state(&mut saved), fmi2OK);
    // A new error after the restore is the new cause.
    assert_eq!(fmu.do_step(5.0, 1e-4), fmi2Error);
    let cause = fmu.last_error();
    let reason = cause.strip_prefix("fmi2DoStep: ").unwrap_or_else(|| panic!("{cause}"));
    assert_eq!(fmu.get_integer(&[WT_VR_TRACK_SLEEPERS]).0, fmi2OK, "getters stay allowed in the error state");
    assert_eq!(fmu.set_integer(&[WT_VR_TRACK_SLEEPERS], &[20]), fmi2Error);
    assert_eq!(
        fmu.last_error(),
        format!("fmi2SetInteger is refused: the instance is in the error state since fmi2DoStep failed: {reason}; restore a state (fmi2SetFMUstate) or call fmi2Reset")
    );
    // fmi2Reset leaves it too; after fmi2Terminate the message is the state's.
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(fmu.terminate(), fmi2OK);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Error);
    assert_eq!(fmu.last_error(), "fmi2DoStep is not allowed in state Terminated (allowed in: StepComplete)");
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Error);
    assert_eq!(fmu.last_error(), "fmi2DoStep is not allowed in state Terminated (allowed in: StepComplete)", "a refused call after fmi2Terminate is no new cause");

    // The same calls are allowed and refused whichever way Terminated was reached.
    type Call = fn(&Fmu) -> fmi2Status;
    let calls: [(&str, Call); 9] = [
        ("fmi2DoStep", |f| f.do_step(0.0, 1e-4)),
        ("fmi2SetReal", |f| f.set_real(&[WT_VR_SPEED], &[10.0])),
        ("fmi2SetInteger", |f| f.set_integer(&[WT_VR_TRACK_SLEEPERS], &[14])),
        ("fmi2GetReal", |f| f.get_real(&[WT_VR_SPEED]).0),
        ("fmi2GetInteger", |f| f.get_integer(&[WT_VR_TRACK_SLEEPERS]).0),
        ("fmi2Terminate", |f| f.terminate()),
        ("fmi2EnterInitializationMode", |f| f.enter_init()),
        ("fmi2ExitInitializationMode", |f| f.exit_init()),
        ("fmi2SetupExperiment", |f| f.setup(0.0, None)),
    ];
    for (name, call) in calls {
        let by_error = Fmu::initialized("by-error", None);
        assert_eq!(by_error.get_real(&[42424]).0, fmi2Error);
        let by_terminate = Fmu::initialized("by-terminate", None);
        assert_eq!(by_terminate.terminate(), fmi2OK);
        let (a, b) = (call(&by_error), call(&by_terminate));
        assert_eq!(a, b, "{name}: the same status after an error and after fmi2Terminate");
        if a == fmi2Error {
            assert!(by_error.last_error().contains("in the error state since fmi2GetReal failed: unknown value reference 42424"), "{name}: {}", by_error.last_error());
            assert!(by_terminate.last_error().contains("is not allowed in state Terminated"), "{name}: {}", by_terminate.last_error());
        }
    }
}

/// fmi2ExitInitializationMode names the integrator that runs, not the one
/// the parameter asked for: `auto` gives exact_linear for the moving force on
/// the finite track and exponential_rk4 for the half car; rk4 is rk4.
#[test]
fn exit_initialization_logs_the_integrator_that_runs() {
    for (model, method, expected) in [
        (0, None, "integrator exact_linear (solver.method = auto)"),
        (1, None, "integrator exponential_rk4 (solver.method = auto)"),
        (1, Some(0), "integrator rk4 (solver.method = rk4)"),
        (0, Some(1), "integrator exponential_rk4 (solver.method = exponential_rk4)"),
    ] {
        let fmu = Fmu::with(Args { logging_on: fmi2True, ..Args::default() });
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.set_integer(&[WT_VR_VEHICLE_MODEL], &[model]), fmi2OK);
        if model == 0 {
            // the moving force has no wheel: the default scenario's three flats go
            let flats = [WT_VR_WHEEL1_FLAT1_TYPE, WT_VR_WHEEL1_FLAT2_TYPE, WT_VR_WHEEL1_FLAT3_TYPE];
            assert_eq!(fmu.set_integer(&flats, &[0; 3]), fmi2OK);
        }
        if let Some(method) = method {
            assert_eq!(fmu.set_integer(&[WT_VR_SOLVER_METHOD], &[method]), fmi2OK);
            // within RK4's stability bound (3.08e-5 s on the default track)
            assert_eq!(fmu.set_real(&[WT_VR_SOLVER_STEP], &[2e-5]), fmi2OK);
        }
        assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
        let line = fmu.log.messages().into_iter().find(|m| m.text.starts_with("fmi2ExitInitializationMode: static equilibrium found")).unwrap();
        assert!(line.text.contains(expected), "vehicle.model {model}, solver.method {method:?}: {}", line.text);
        assert!(!line.text.contains("RK4 step"), "{}", line.text);
    }
}

/// A state taken in the error state of a failed initialization (a
/// parameter out of its declared range, which the setter accepts and
/// initialization refuses) is restored, serialized or not, into the same
/// error state: before, fmi2SetFMUstate and fmi2DeSerializeFMUstate
/// refused the FMU's own state (found by tests/fmi_fuzz.rs, seeds 4 to 6,
/// issue 34). fmi2Reset then starts over.
#[test]
fn a_state_of_a_failed_initialization_restores_to_its_error_state() {
    let fmu = Fmu::new("failed-init");
    assert_eq!(fmu.set("wheel[29].flat[2].length", -8.5e-5), fmi2OK, "the setter defers the range check");
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    let (status, mut state) = fmu.get_state();
    assert_eq!(status, fmi2OK);
    let (status, blob) = fmu.serialize(state);
    assert_eq!(status, fmi2OK);
    fmu.log.clear();
    assert_eq!(fmu.set_state(state), fmi2OK, "{}", fmu.log.text());
    assert_eq!(fmu.free_state(&mut state), fmi2OK);
    let fresh = Fmu::new("fresh");
    let (status, mut restored) = fresh.deserialize(&blob);
    assert_eq!(status, fmi2OK, "{}", fresh.log.text());
    assert_eq!(fresh.set_state(restored), fmi2OK, "{}", fresh.log.text());
    assert_eq!(fresh.free_state(&mut restored), fmi2OK);
    for f in [&fmu, &fresh] {
        // Still the error state: no step, and Reset leaves it.
        assert_eq!(f.do_step(0.0, 1e-4), fmi2Error);
        assert_eq!(f.reset(), fmi2OK, "{}", f.log.text());
        assert_eq!(f.setup(0.0, None), fmi2OK);
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.exit_init(), fmi2OK, "{}", f.log.text());
    }
}
