//! modelDescription.xml agrees with the variable table, and the table's
//! start values are the shipped default scenario; its min/max are the ranges
//! the FMU refuses values outside of, and its enumerations the codes it takes.

mod fmi_support;

use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::{BTreeMap, HashSet};
use wheeltrack::fmi2::model_description::model_description;
use fmi_support::Fmu;
use wheeltrack::fmi2::types::fmi2Status;
use wheeltrack::fmi2::variables::{
    constant_name, guid, variables, Causality, Config, Value, VarType, Variable, ENUMERATIONS,
};
use wheeltrack::scenario::Scenario;

/// One XML element: name, attributes, and its parent's name.
#[derive(Debug, Clone)]
struct Element {
    name: String,
    parent: String,
    attributes: BTreeMap<String, String>,
}

fn elements(xml: &str) -> Vec<Element> {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        let event = reader.read_event().unwrap();
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let attributes = e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (String::from_utf8(a.key.as_ref().to_vec()).unwrap(), a.unescape_value().unwrap().into_owned())
            })
            .collect();
        out.push(Element { name: name.clone(), parent: stack.last().cloned().unwrap_or_default(), attributes });
        if !empty {
            stack.push(name);
        }
    }
    out
}

fn attr<'a>(e: &'a Element, key: &str) -> &'a str {
    e.attributes.get(key).map(String::as_str).unwrap_or_else(|| panic!("{} lacks {key}", e.name))
}

fn parse_start(kind: VarType, text: &str) -> Value {
    match kind {
        VarType::Real => Value::Real(text.parse().unwrap()),
        VarType::Integer => Value::Integer(text.parse().unwrap()),
        VarType::Boolean => Value::Boolean(text.parse().unwrap()),
        // The String parameters (profile files) start empty.
        VarType::String => {
            assert_eq!(text, "", "a String starts empty");
            Value::Text("")
        }
    }
}

#[test]
fn the_header_says_fmi_2_co_simulation_with_the_declared_capabilities() {
    let xml = model_description().unwrap();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    let all = elements(&xml);
    let root = &all[0];
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(attr(root, "fmiVersion"), "2.0");
    assert_eq!(attr(root, "modelName"), "WheelTrack");
    assert_eq!(attr(root, "guid"), guid());
    assert_eq!(attr(root, "variableNamingConvention"), "structured");
    let cs = all.iter().find(|e| e.name == "CoSimulation").unwrap();
    for (k, v) in [
        ("modelIdentifier", "WheelTrack"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("providesDirectionalDerivative", "false"),
    ] {
        let got = cs.attributes.get(k).map(String::as_str).unwrap_or("false");
        assert_eq!(got, v, "CoSimulation {k}");
    }
    assert!(all.iter().all(|e| e.name != "ModelExchange"));
    let categories: Vec<_> = all.iter().filter(|e| e.name == "Category").map(|e| attr(e, "name").to_string()).collect();
    assert_eq!(
        categories,
        [
            "logEvents", "logSingularLinearSystems", "logNonlinearSystems", "logDynamicsStateChanges", "logStatusWarning",
            "logStatusDiscard", "logStatusError", "logStatusFatal", "logStatusPending", "logAll"
        ]
    );
    let experiment = all.iter().find(|e| e.name == "DefaultExperiment").unwrap();
    let scenario = Scenario::default_scenario();
    assert_eq!(attr(experiment, "startTime").parse::<f64>().unwrap(), 0.0);
    assert_eq!(attr(experiment, "stopTime").parse::<f64>().unwrap(), scenario.duration);
    assert_eq!(attr(experiment, "stepSize").parse::<f64>().unwrap(), scenario.output_step);
}

#[test]
fn every_scalar_variable_is_the_table_entry() {
    let xml = model_description().unwrap();
    let all = elements(&xml);
    let scalars: Vec<_> = all.iter().enumerate().filter(|(_, e)| e.name == "ScalarVariable").collect();
    assert_eq!(scalars.len(), variables().len());
    let units: HashSet<_> = all.iter().filter(|e| e.name == "Unit").map(|e| attr(e, "name").to_string()).collect();
    for ((i, e), v) in scalars.iter().zip(variables()) {
        assert_eq!(attr(e, "name"), v.name);
        assert_eq!(attr(e, "valueReference").parse::<u32>().unwrap(), v.value_reference);
        assert_eq!(attr(e, "causality"), v.causality.name());
        assert_eq!(attr(e, "variability"), v.variability.name());
        assert_eq!(attr(e, "description"), v.description);
        assert_eq!(e.attributes.get("initial").map(String::as_str), v.initial());
        let typed = &all[i + 1];
        assert_eq!(typed.parent, "ScalarVariable");
        assert_eq!(typed.name, v.type_name(), "{}", v.name);
        assert_eq!(typed.attributes.get("declaredType").map(String::as_str), v.enumeration.map(|t| t.name), "{}", v.name);
        let start = typed.attributes.get("start").map(|s| parse_start(v.kind, s));
        assert_eq!(start, v.start, "{}: the start value reads back exactly", v.name);
        assert_eq!(typed.attributes.get("unit").map(String::as_str), v.unit, "{}", v.name);
        if let Some(u) = v.unit {
            assert!(units.contains(u), "unit {u} of {} is defined", v.name);
        }
        match v.causality {
            Causality::Parameter => assert!(v.start.is_some() && v.initial() == Some("exact")),
            Causality::Input => assert!(v.start.is_some() && v.initial().is_none()),
            Causality::Output => assert!(v.start.is_none() && v.initial().is_none()),
        }
        if v.kind == VarType::Boolean {
            assert_ne!(v.variability.name(), "continuous", "{}: a Boolean cannot be continuous", v.name);
        }
    }
    let names: HashSet<_> = variables().iter().map(|v| v.name.as_str()).collect();
    let vrs: HashSet<_> = variables().iter().map(|v| v.value_reference).collect();
    let constants: HashSet<_> = variables().iter().map(|v| constant_name(&v.name)).collect();
    assert_eq!(names.len(), variables().len());
    assert_eq!(vrs.len(), variables().len());
    assert_eq!(constants.len(), variables().len());
    for v in variables() {
        assert!(structured(&v.name), "{} follows the structured naming convention", v.name);
    }
}

fn structured(name: &str) -> bool {
    name.split('.').all(|part| {
        let (ident, index) = match part.split_once('[') {
            Some((i, rest)) => (i, Some(rest)),
            None => (part, None),
        };
        let ident_ok = !ident.is_empty()
            && ident.chars().next().unwrap().is_ascii_lowercase()
            && ident.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
        let index_ok = index.is_none_or(|r| r.strip_suffix(']').is_some_and(|n| n.parse::<u32>().is_ok_and(|n| n >= 1)));
        ident_ok && index_ok
    })
}

#[test]
fn outputs_are_exactly_the_crate_outputs_and_the_model_structure_lists_them() {
    let xml = model_description().unwrap();
    let all = elements(&xml);
    let scalars: Vec<_> = all.iter().filter(|e| e.name == "ScalarVariable").collect();
    let output_names: Vec<_> = scalars.iter().filter(|e| attr(e, "causality") == "output").map(|e| attr(e, "name")).collect();
    // Every crate output, then the outputs of all 16 sensor slots, then the
    // accelerations and the velocities of every slot, then each wheel slot's impact statistics.
    let mut crate_names: Vec<String> = wheeltrack::outputs::fmu_output_variables().map(|o| o.name.to_string()).collect();
    for w in 1..=wheeltrack::outputs::MAX_WHEELS {
        crate_names.extend(["impact_count", "impact_min", "impact_mean", "impact_max"].map(|f| format!("wheel[{w}].{f}")));
    }
    assert_eq!(output_names, crate_names);
    let counts: Vec<&Variable> = variables().iter().filter(|v| v.name.ends_with(".impact_count")).collect();
    assert!(counts.iter().all(|v| v.kind == VarType::Integer && v.variability.name() == "discrete"), "a count is a discrete Integer");
    let in_contact: Vec<&Variable> = variables().iter().filter(|v| v.name.ends_with(".in_contact")).collect();
    assert_eq!(in_contact.len(), wheeltrack::outputs::MAX_WHEELS);
    assert!(in_contact.iter().all(|v| v.kind == VarType::Boolean));
    let indices = |parent: &str| -> Vec<usize> {
        all.iter().filter(|e| e.name == "Unknown" && e.parent == parent).map(|e| attr(e, "index").parse().unwrap()).collect()
    };
    let expected: Vec<usize> =
        scalars.iter().enumerate().filter(|(_, e)| attr(e, "causality") == "output").map(|(i, _)| i + 1).collect();
    assert_eq!(indices("Outputs"), expected, "1-based indices of the outputs");
    assert_eq!(indices("InitialUnknowns"), expected, "initial unknowns: the calculated outputs");
    assert!(all.iter().all(|e| e.name != "Derivatives"));
}

#[test]
fn the_start_values_are_the_default_scenario() {
    // Apply every start value of the XML to a configuration made from other
    // parameters: the result must be exactly the default scenario.
    let xml = model_description().unwrap();
    let all = elements(&xml);
    let mut other = wheeltrack::Params::default();
    other.track.railpad_stiffness *= 2.0;
    other.speed.0 = 1.0;
    other.wheels[1].flats.clear();
    let mut config = Config::from_params(&other);
    for (i, e) in all.iter().enumerate().filter(|(_, e)| e.name == "ScalarVariable") {
        let v = wheeltrack::fmi2::variables::by_name(attr(e, "name")).unwrap();
        if let Some(start) = all[i + 1].attributes.get("start") {
            config.set(v, parse_start(v.kind, start)).unwrap();
        }
    }
    let (params, _) = config.to_params().unwrap();
    let scenario = Scenario::default_scenario();
    assert_eq!(params, scenario.params);
    assert_eq!(params.speed.0, 120.0 / 3.6);
    assert_eq!(params.wheels[0].flats.len(), 3, "the three flats on wheel 1");
    assert!(params.wheels[1].flats.is_empty() && params.wheels[1].harmonics.is_empty());
}

#[test]
fn the_guid_is_a_stable_name_based_uuid() {
    let g = guid();
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
    let u = uuid::Uuid::parse_str(&g[1..37]).unwrap();
    assert_eq!(u.get_version_num(), 5);
    assert_eq!(g, wheeltrack::fmi2::variables::guid());
}

/// The `min`/`max` of every typed element, by variable name, as numbers.
fn declared_ranges(all: &[Element]) -> Vec<(&'static Variable, Option<f64>, Option<f64>)> {
    let scalars: Vec<_> = all.iter().enumerate().filter(|(_, e)| e.name == "ScalarVariable").collect();
    scalars
        .iter()
        .zip(variables())
        .map(|((i, _), v)| {
            let typed = &all[i + 1];
            let bound = |k: &str| typed.attributes.get(k).map(|x| x.parse::<f64>().unwrap());
            (v, bound("min"), bound("max"))
        })
        .collect()
}

#[test]
fn min_max_are_the_validation_ranges_and_the_enumerations_are_declared() {
    let xml = model_description().unwrap();
    let all = elements(&xml);
    for (v, min, max) in declared_ranges(&all) {
        assert_eq!(min, v.range.and_then(|r| r.min), "{} min", v.name);
        assert_eq!(max, v.range.and_then(|r| r.max), "{} max", v.name);
        if let Some(s) = v.start {
            let x = match s {
                Value::Real(x) => x,
                Value::Integer(i) => f64::from(i),
                Value::Boolean(_) | Value::Text(_) => continue,
            };
            assert!(min.is_none_or(|m| x >= m) && max.is_none_or(|m| x <= m), "{}: start {x} inside [{min:?}, {max:?}]", v.name);
        }
    }
    let declared = |name: &str| declared_ranges(&all).into_iter().find(|(v, _, _)| v.name == name).map(|(_, a, b)| (a, b)).unwrap();
    assert_eq!(declared("solver.step"), (Some(wheeltrack::params::MIN_STEP), Some(wheeltrack::params::MAX_STEP)));
    assert_eq!(declared("speed"), (Some(0.0), Some(150.0)));
    assert_eq!(declared("track.sleepers"), (Some(1.0), Some(wheeltrack::params::MAX_SLEEPERS as f64)));
    // Every parameter has a finite physical range (issue 26).
    assert_eq!(declared("track.sleeper_mass"), (Some(0.0), Some(1e5)));
    assert_eq!(declared("wheel.radius"), (Some(0.05), Some(1.5)));
    assert_eq!(declared("observation_point"), (Some(-1e7), Some(1e7)));
    for (v, min, max) in declared_ranges(&all) {
        if matches!(v.kind, VarType::Real | VarType::Integer) && v.causality == wheeltrack::fmi2::variables::Causality::Parameter {
            assert!(min.is_some_and(f64::is_finite) && max.is_some_and(f64::is_finite), "{} has a finite min and max: {min:?} {max:?}", v.name);
        }
    }
    // TypeDefinitions: one SimpleType per enumeration, its items in order, and
    // the variables that use it are exactly the Integer codes of its range.
    let types: Vec<_> = all.iter().filter(|e| e.name == "SimpleType").map(|e| attr(e, "name").to_string()).collect();
    assert_eq!(types, ["TrackKind", "WindowPer", "VehicleModel", "ContactModel", "IntegrationMethod", "FlatType", "FlatShape", "RailSpectrum", "RailBeam"]);
    let items: Vec<_> = all.iter().filter(|e| e.name == "Item").map(|e| (attr(e, "name").to_string(), attr(e, "value").parse::<i32>().unwrap())).collect();
    let expected: Vec<_> = ENUMERATIONS.iter().flat_map(|t| t.items.iter().map(|(n, v, _)| (n.to_string(), *v))).collect();
    assert_eq!(items, expected);
    for t in ENUMERATIONS {
        let values: Vec<i32> = t.items.iter().map(|i| i.1).collect();
        let first = values[0];
        assert_eq!(values, (first..first + values.len() as i32).collect::<Vec<_>>(), "{} items are consecutive", t.name);
    }
    let mut enumerated: Vec<_> = variables().iter().filter_map(|v| v.enumeration.map(|t| (v.name.as_str(), t.name))).collect();
    enumerated.retain(|(n, _)| !n.starts_with("wheel[") || n.starts_with("wheel[1].flat[1]."));
    assert_eq!(
        enumerated,
        [
            ("track.kind", "TrackKind"),
            ("track.window_per", "WindowPer"),
            ("vehicle.model", "VehicleModel"),
            ("contact.model", "ContactModel"),
            ("wheel[1].flat[1].type", "FlatType"),
            ("wheel[1].flat[1].shape", "FlatShape"),
            ("solver.method", "IntegrationMethod"),
            ("track.irregularity.spectrum", "RailSpectrum"), ("track.rail_beam", "RailBeam"),
        ]
    );
    let root = &all[0];
    assert!(!attr(root, "description").ends_with("RK4"), "the model description names the current integrators");
    assert!(attr(root, "description").contains("exponential RK4"));
}

/// Issue 28: the model description's `description` is built from the
/// enumerations, so it names every vehicle model, track kind, contact law
/// and integrator with its description; `auto` says what it runs for every
/// vehicle model and track kind; and the item texts match the model.
#[test]
fn the_description_names_every_vehicle_model_track_kind_and_integrator() {
    use wheeltrack::fmi2::variables::{defect_slots, CONTACT_MODEL, INTEGRATION_METHOD, TRACK_KIND, VEHICLE_MODEL};
    let xml = model_description().unwrap();
    let all = elements(&xml);
    let description = attr(&all[0], "description");
    for t in [&VEHICLE_MODEL, &TRACK_KIND, &CONTACT_MODEL, &INTEGRATION_METHOD] {
        for (name, value, text) in t.items {
            assert!(description.contains(&format!("{value} {name} = {text}")), "the description names {} {name}: {description}", t.name);
        }
    }
    assert!(description.contains(&defect_slots()) && description.contains("_code"), "{description}");
    for stale in ["5-DOF half car or moving force", "for the half car, classical"] {
        assert!(!description.contains(stale), "{description}");
    }
    let auto = INTEGRATION_METHOD.items.iter().find(|i| i.0 == "auto").unwrap().2;
    for (name, _, _) in VEHICLE_MODEL.items.iter().chain(TRACK_KIND.items) {
        let words = name.replace('_', " ");
        assert!(auto.contains(&words), "auto says what it runs for {words}: {auto}");
    }
    // What auto says is what Params::integration_method gives.
    use wheeltrack::params::{IntegrationMethod, TrackKind, VehicleModel};
    for (model, kind, runs) in [
        (VehicleModel::MovingForce, TrackKind::Finite, "exact_linear"),
        (VehicleModel::MovingForce, TrackKind::Moving, "exponential_rk4"),
        (VehicleModel::HalfCar, TrackKind::Finite, "exponential_rk4"),
        (VehicleModel::FullCar, TrackKind::Moving, "exponential_rk4"),
        (VehicleModel::Train, TrackKind::Moving, "exponential_rk4"),
        (VehicleModel::Wheelsets, TrackKind::Finite, "exponential_rk4"),
    ] {
        let mut p = wheeltrack::Params::default();
        p.vehicle.model = model;
        p.track.kind = kind;
        p.solver.method = IntegrationMethod::Auto;
        assert_eq!(p.integration_method().name(), runs, "{model:?} on {kind:?}");
    }
}

/// Whether `error` refuses a parameter other than `name` (and its Integer
/// twin), named as a declared variable: "invalid parameter OTHER = ".
fn names_another_parameter(error: &str, name: &str) -> bool {
    let Some(rest) = error.split("invalid parameter ").nth(1) else { return false };
    let Some(other) = rest.split(" = ").next() else { return false };
    let base = |n: &str| n.strip_suffix("_code").unwrap_or(n).to_string();
    base(other) != base(name) && wheeltrack::fmi2::variables::by_name(other).is_some()
}

/// Whether the FMU, with `set` applied to the start values, refuses them
/// (at the setter or at `fmi2ExitInitializationMode`); the error text if so.
fn refused(set: impl Fn(&Fmu) -> fmi2Status) -> Option<String> {
    let fmu = Fmu::new("range");
    assert_eq!(fmu.setup(0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2Status::fmi2OK);
    if set(&fmu) != fmi2Status::fmi2OK {
        return Some(fmu.last_error());
    }
    // fmi2Warning accepts (e.g. a sensor slot left at position 0, off the track).
    let status = fmu.exit_init();
    (!matches!(status, fmi2Status::fmi2OK | fmi2Status::fmi2Warning)).then(|| fmu.last_error())
}

/// For a slot field: make the slot take part, so that its fields are checked.
fn activate_slot(fmu: &Fmu, name: &str) {
    if let Some(prefix) = name.strip_suffix(".order") {
        assert_eq!(fmu.set(&format!("{prefix}.amplitude"), 1e-5), fmi2Status::fmi2OK);
    }
    if let Some(prefix) = name.strip_suffix(".depth").or_else(|| name.strip_suffix(".length")).filter(|p| p.starts_with("wheel[")) {
        assert_eq!(fmu.set_integer(&[fmi_support::vr(&format!("{prefix}.type"))], &[1]), fmi2Status::fmi2OK);
    }
}

/// The XML's min/max tie to the code: for every parameter and input with a
/// declared bound (the slot fields on wheel 1, slot 1), a value just outside
/// it is refused and names the variable; the bound itself (nudged inward
/// where the description says the end is open) is not refused on account of
/// this variable. And every Enumeration item's value is taken.
#[test]
fn the_fmu_refuses_just_outside_the_declared_range_and_takes_just_inside() {
    let xml = model_description().unwrap();
    let all = elements(&xml);
    let mut checked = 0;
    let mut unexpected = Vec::new();
    for (v, min, max) in declared_ranges(&all) {
        if v.name.starts_with("wheel[") && !v.name.starts_with("wheel[1].harmonic[1].") && !v.name.starts_with("wheel[1].flat[1].") {
            continue;
        }
        let Some(range) = v.range else { continue };
        let ends = [(min, range.min_open, -1.0), (max, range.max_open, 1.0)];
        for (bound, open, outward) in ends {
            let Some(b) = bound else { continue };
            let (outside, inside) = match v.kind {
                VarType::Real => {
                    let step = |x: f64, dir: f64| fmi_support::next_float(x, dir > 0.0);
                    let outside = if open { b } else { step(b, outward) };
                    let inside = if open {
                        // a small step in from the limit (the next float from 0 is a denormal no physics accepts)
                        if b == 0.0 { -outward * 1e-9 } else { b - outward * b.abs() * 1e-9 }
                    } else {
                        b
                    };
                    (outside, inside)
                }
                _ => (b + outward, b),
            };
            let set = |x: f64| {

                move |fmu: &Fmu| {
                    activate_slot(fmu, &v.name);
                    match v.kind {
                        VarType::Real => fmu.set_real(&[v.value_reference], &[x]),
                        _ => fmu.set_integer(&[v.value_reference], &[x as i32]),
                    }
                }
            };
            let error = refused(set(outside)).unwrap_or_else(|| panic!("{} = {outside} (just outside {b}) is refused", v.name));
            assert!(error.contains(&v.name), "{} = {outside}: the error names it: {error}", v.name);
            if let Some(error) = refused(set(inside)) {
                // Bounds checked together with other parameters may still
                // refuse the limit: say which, so that this list stays short.
                let known = (v.name == "body.external_force" && error.contains("press on the rail"))
                    || (v.name == "vehicle.half_bogie_distance" && error.contains("the bogies must not overlap"))
                    || (v.name == "vehicle.car_spacing" && error.contains("must not overlap the next"))
                    || (matches!(v.name.as_str(), "vehicle.initial_position" | "observation_point") && (error.contains("inside the rail (0, 9 m)") || error.contains("inside the rail (0, L = 9 m)")))
                    // declared for the largest wheel, checked against this one's radius
                    || (error.contains("R = 0.46 m") || error.contains("R/4 = ") || error.contains("2πR = ") || error.contains("0.1·R = "))
                    || (v.name.starts_with("track.irregularity.") && error.contains("while track.irregularity.spectrum = 0 (none)"))
                    // Issue 34: no longer any refusal not worded "invalid parameter <this> =":
                    // the limit may make another parameter's default invalid (named), or leave
                    // no static equilibrium (a spring of stiffness ~0, a modulus ~0).
                    || names_another_parameter(&error, &v.name)
                    || error.contains("no static equilibrium: the static iteration did not converge");
                if !known {
                    unexpected.push(format!("{} = {inside} (at the declared bound {b}): {error}", v.name));
                }
            }
            checked += 1;
        }
    }
    assert!(unexpected.is_empty(), "refused at the declared bound, for no listed reason:\n{}", unexpected.join("\n"));
    assert!(checked >= 40, "{checked} bounds checked");
    for v in variables().iter().filter(|v| v.enumeration.is_some() && !v.name.starts_with("wheel[2]")) {
        for (item, value, _) in v.enumeration.unwrap().items {
            let fmu = Fmu::new("enumeration");
            assert_eq!(fmu.set_integer(&[v.value_reference], &[*value]), fmi2Status::fmi2OK, "{} = {value} ({item})", v.name);
        }
    }
}

/// Issue 28: every Enumeration parameter has an Integer twin `<name>_code`
/// for masters that see no Enumeration variables (libcosim): declared as
/// `<Integer>` with the enumeration's codes as min/max and the same start,
/// after every other parameter (so no earlier value reference moved), and
/// a second name of the same value: setting either sets it, getting either
/// returns it. Both descriptions say so.
#[test]
fn every_enumeration_parameter_has_an_integer_twin_of_the_same_value() {
    use wheeltrack::fmi2::variables::{by_name, TWIN_SUFFIX};
    let xml = model_description().unwrap();
    let all = elements(&xml);
    let typed: BTreeMap<String, &Element> = all
        .iter()
        .enumerate()
        .filter(|(_, e)| e.name == "ScalarVariable")
        .map(|(i, e)| (attr(e, "name").to_string(), &all[i + 1]))
        .collect();
    let enumerated: Vec<&Variable> = variables().iter().filter(|v| v.enumeration.is_some()).collect();
    assert_eq!(enumerated.len(), 211, "the 211 Enumeration variables libcosim skips");
    let parameters: Vec<&Variable> = variables().iter().filter(|v| v.causality == Causality::Parameter).collect();
    let (others, twins): (Vec<&Variable>, Vec<&Variable>) =
        parameters.iter().partition(|v| !(v.name.ends_with(TWIN_SUFFIX) && by_name(v.name.strip_suffix(TWIN_SUFFIX).unwrap()).is_some_and(|e| e.enumeration.is_some())));
    assert_eq!(twins.len(), enumerated.len());
    // The parameters before the twins keep value references 1..=N (the
    // passage sleepers, the last before issue 28, at 1163), the twins
    // follow, then the wheelsets' (issue 29): vehicle.wheelsets and the 32
    // offsets, then the Timoshenko rail's (issue 31): track.rail_beam, its
    // twin, track.shear_modulus and track.shear_coefficient, then the
    // varying track's (issue 32): track.sections, track.voids.
    let (others, sections) = others.split_at(others.len() - 2);
    assert_eq!(sections.iter().map(|v| (v.name.as_str(), v.value_reference)).collect::<Vec<_>>(), [("track.sections", 1411), ("track.voids", 1412)]);
    let (others, beam) = others.split_at(others.len() - 3);
    let beam: Vec<(&str, u32)> = beam.iter().map(|v| (v.name.as_str(), v.value_reference)).collect();
    assert_eq!(beam, [("track.rail_beam", 1407), ("track.shear_modulus", 1409), ("track.shear_coefficient", 1410)]);
    let (twins, beam_twin) = twins.split_at(twins.len() - 1);
    assert_eq!((beam_twin[0].name.as_str(), beam_twin[0].value_reference), ("track.rail_beam_code", 1408));
    let (earlier, wheelsets) = others.split_at(others.len() - 33);
    assert!(earlier.iter().enumerate().all(|(i, v)| v.value_reference == 1 + i as u32));
    assert_eq!(earlier.last().unwrap().name, "track.passage_sleepers");
    assert_eq!(earlier.last().unwrap().value_reference, 1163);
    assert!(twins.iter().enumerate().all(|(i, v)| v.value_reference == 1164 + i as u32));
    assert_eq!((wheelsets[0].name.as_str(), wheelsets[0].value_reference), ("vehicle.wheelsets", 1374));
    assert!(wheelsets[1..].iter().enumerate().all(|(i, v)| v.name == format!("wheel[{}].offset", i + 1) && v.value_reference == 1375 + i as u32));
    for e in &enumerated {
        let t = by_name(&format!("{}{TWIN_SUFFIX}", e.name)).unwrap_or_else(|| panic!("{} has no twin", e.name));
        let items = e.enumeration.unwrap().items;
        assert_eq!((t.kind, t.enumeration.is_none(), t.causality, t.variability), (VarType::Integer, true, Causality::Parameter, e.variability), "{}", t.name);
        assert_eq!(t.range, Some(e.enumeration.unwrap().range()), "{}", t.name);
        assert_eq!(t.start, e.start, "{}", t.name);
        assert_eq!(typed[&t.name].name, "Integer", "{} is declared as <Integer>", t.name);
        assert!(!typed[&t.name].attributes.contains_key("declaredType"), "{}", t.name);
        assert_eq!(typed[&t.name].attributes["min"], items[0].1.to_string());
        assert_eq!(typed[&t.name].attributes["max"], items[items.len() - 1].1.to_string());
        assert_eq!(typed[&e.name].name, "Enumeration", "{} stays an Enumeration for fmpy", e.name);
        let one_value = "setting either sets it";
        assert!(e.description.contains(&t.name) && e.description.contains(one_value), "{}: {}", e.name, e.description);
        assert!(t.description.contains(&format!("Enumeration {} ", e.name)) && t.description.contains(one_value), "{}: {}", t.name, t.description);
        for (item, value, _) in items {
            assert!(t.description.contains(&format!("{value} {item}")), "{} names code {value} {item}", t.name);
        }
    }
    // One value: each code set through either name reads back through both,
    // on the scalar switches, wheel 1's first flat and a slot of wheel 3.
    let fmu = Fmu::initializing("twins", None);
    for e in enumerated.iter().filter(|v| !v.name.starts_with("wheel[") || v.name.starts_with("wheel[1].flat[1].") || v.name.starts_with("wheel[3].flat[2].")) {
        let t = by_name(&format!("{}{TWIN_SUFFIX}", e.name)).unwrap();
        for (item, value, _) in e.enumeration.unwrap().items {
            for (set, other) in [(*e, t), (t, *e)] {
                assert_eq!(fmu.set_integer(&[set.value_reference], &[*value]), fmi2Status::fmi2OK, "{} = {value} ({item})", set.name);
                assert_eq!(fmu.get_integer(&[other.value_reference, set.value_reference]), (fmi2Status::fmi2OK, vec![*value, *value]), "{} after {} = {value}", other.name, set.name);
            }
        }
        // Outside the codes: refused through the twin, naming the twin.
        let last = e.enumeration.unwrap().items.last().unwrap().1;
        let bad = Fmu::initializing("twin-range", None);
        assert_eq!(bad.set_integer(&[t.value_reference], &[last + 1]), fmi2Status::fmi2Error, "{}", t.name);
        assert!(bad.last_error().contains(&t.name), "{}", bad.last_error());
    }
}
