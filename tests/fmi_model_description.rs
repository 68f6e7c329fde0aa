//! modelDescription.xml agrees with the variable table, and the table's
//! start values are the shipped default scenario.

use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::{BTreeMap, HashSet};
use wheeltrack::fmi2::model_description::model_description;
use wheeltrack::fmi2::variables::{constant_name, guid, variables, Causality, Config, Value, VarType, Variable};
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
        assert_eq!(typed.name, v.kind.name(), "{}", v.name);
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
    let crate_names: Vec<_> = wheeltrack::output_variables().map(|o| o.name).collect();
    assert_eq!(output_names, crate_names);
    let in_contact: Vec<&Variable> = variables().iter().filter(|v| v.name.ends_with(".in_contact")).collect();
    assert_eq!(in_contact.len(), 2);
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
