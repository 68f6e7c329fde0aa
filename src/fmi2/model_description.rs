//! `modelDescription.xml`, written with quick-xml from the variable table
//! ([`super::variables`]): capabilities, units, log categories, the default
//! experiment (the default scenario's duration and output step), the
//! enumeration types of the Integer codes, every variable with the fixed
//! range its value is checked against (`min`/`max`), and the ModelStructure (outputs and initial unknowns, by their
//! 1-based index in `ModelVariables`).

use super::logger::CATEGORIES;
use super::variables::{format_real, format_value, guid, model_summary, variables, Causality, VarType, Variable, ENUMERATIONS, UNITS};
use crate::error::{Error, Result};
use crate::scenario::Scenario;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::collections::BTreeSet;
use std::io;

/// `modelName` and the Co-Simulation `modelIdentifier`.
pub const MODEL_NAME: &str = "WheelTrack";

/// The Co-Simulation capability flags, as written to the XML.
pub const CAPABILITIES: [(&str, &str); 10] = [
    ("modelIdentifier", MODEL_NAME),
    ("needsExecutionTool", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("canInterpolateInputs", "false"),
    ("maxOutputDerivativeOrder", "0"),
    ("canRunAsynchronuously", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
];

/// 1-based indices (in `ModelVariables`) of the outputs.
pub fn output_indices() -> Vec<usize> {
    variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect()
}

/// 1-based indices of the initial unknowns: in Co-Simulation, the outputs
/// (all have `initial="calculated"`); there are no calculated parameters.
pub fn initial_unknown_indices() -> Vec<usize> {
    output_indices()
}

fn io_error(e: io::Error) -> Error {
    Error::Io(format!("writing modelDescription.xml: {e}"))
}

/// The text of `modelDescription.xml`.
pub fn model_description() -> Result<String> {
    write().map_err(io_error)
}

fn write() -> io::Result<String> {
    let guid = guid();
    let description = format!(
        "{}. min/max are inclusive as FMI 2.0 has them; where a variable's description says > 0 or a range with an open end, the FMU also refuses the limit itself",
        model_summary()
    );
    let root = [("fmiVersion", "2.0"), ("modelName", MODEL_NAME), ("guid", guid), ("description", description.as_str())];
    write_document(&root, &[("numberOfEventIndicators", "0")], |w| {
        w.create_element("CoSimulation").with_attributes(CAPABILITIES).write_empty()?;
        write_units(w)?;
        write_types(w)?;
        write_log_categories(w, |text| text.into())?;
        write_default_experiment(w)?;
        write_variables(w)?;
        w.create_element("ModelStructure").write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                for i in output_indices() {
                    w.create_element("Unknown").with_attribute(("index", i.to_string().as_str())).write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("InitialUnknowns").write_inner_content(|w| {
                for i in initial_unknown_indices() {
                    w.create_element("Unknown").with_attribute(("index", i.to_string().as_str())).write_empty()?;
                }
                Ok(())
            })?;
            Ok(())
        })?;
        Ok(())
    })
}

/// A whole `modelDescription.xml` of either FMI version: the declaration
/// and the root `fmiModelDescription` with the attributes `root` (version,
/// name, token, description), then the library's version and generation
/// tool, the structured naming convention and `trailing`, around what
/// `inner` writes.
pub(crate) fn write_document(
    root: &[(&str, &str)],
    trailing: &[(&str, &str)],
    inner: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>,
) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    let generation = format!("wheeltrack {version}");
    let common = [("version", version), ("generationTool", generation.as_str()), ("variableNamingConvention", "structured")];
    w.create_element("fmiModelDescription")
        .with_attributes(root.iter().chain(&common).chain(trailing).copied())
        .write_inner_content(inner)?;
    let mut text = String::from_utf8(w.into_inner()).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    text.push('\n');
    Ok(text)
}

/// `<LogCategories>`: every category of the logger, its description as
/// `describe` words it for the FMI version.
pub(crate) fn write_log_categories(w: &mut Writer<Vec<u8>>, describe: impl Fn(&str) -> String) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for c in CATEGORIES {
            let name = c.name.to_string_lossy();
            let description = describe(c.description);
            w.create_element("Category").with_attributes([("name", name.as_ref()), ("description", description.as_str())]).write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `<DefaultExperiment>`: the default scenario's duration and output step.
pub(crate) fn write_default_experiment(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let scenario = Scenario::default_scenario();
    let (stop, step) = (format_real(scenario.duration), format_real(scenario.output_step));
    w.create_element("DefaultExperiment")
        .with_attributes([("startTime", "0"), ("stopTime", stop.as_str()), ("stepSize", step.as_str())])
        .write_empty()?;
    Ok(())
}

/// `<UnitDefinitions>`: the units any variable of the table uses.
pub(crate) fn write_units(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let used: BTreeSet<&str> = variables().iter().filter_map(|v| v.unit).collect();
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for (name, exponents) in UNITS.iter().filter(|(n, _)| used.contains(n)) {
            let unit = w.create_element("Unit").with_attribute(("name", *name));
            match exponents {
                None => {
                    unit.write_empty()?;
                }
                Some(e) => {
                    unit.write_inner_content(|w| {
                        let names = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
                        let values: Vec<String> = e.iter().map(|x| x.to_string()).collect();
                        let attributes: Vec<(&str, &str)> =
                            names.iter().zip(&values).zip(e).filter(|(_, x)| **x != 0).map(|((n, v), _)| (*n, v.as_str())).collect();
                        w.create_element("BaseUnit").with_attributes(attributes).write_empty()?;
                        Ok(())
                    })?;
                }
            }
        }
        Ok(())
    })?;
    Ok(())
}

fn write_types(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for t in ENUMERATIONS {
            w.create_element("SimpleType")
                .with_attributes([("name", t.name), ("description", t.description)])
                .write_inner_content(|w| {
                    w.create_element("Enumeration").write_inner_content(|w| {
                        for (name, value, description) in t.items {
                            let value = value.to_string();
                            w.create_element("Item")
                                .with_attributes([("name", *name), ("value", value.as_str()), ("description", *description)])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// A bound as its type writes it: an integer for Integer and Enumeration.
fn format_bound(v: &Variable, x: f64) -> String {
    match v.kind {
        VarType::Real => format_real(x),
        _ => format!("{}", x as i64),
    }
}

fn write_variables(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("ModelVariables").write_inner_content(|w| {
        for (index, v) in variables().iter().enumerate() {
            w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(" index {} ", index + 1))))?;
            let vr = v.value_reference.to_string();
            let mut attributes = vec![
                ("name", v.name.as_str()),
                ("valueReference", vr.as_str()),
                ("description", v.description.as_str()),
                ("causality", v.causality.name()),
                ("variability", v.variability.name()),
            ];
            if let Some(initial) = v.initial() {
                attributes.push(("initial", initial));
            }
            w.create_element("ScalarVariable").with_attributes(attributes).write_inner_content(|w| {
                let start = v.start.map(format_value);
                let min = v.range.and_then(|r| r.min).map(|m| format_bound(v, m));
                let max = v.range.and_then(|r| r.max).map(|m| format_bound(v, m));
                let mut typed: Vec<(&str, &str)> = Vec::new();
                if let Some(t) = v.enumeration {
                    typed.push(("declaredType", t.name));
                }
                if let (VarType::Real, Some(unit)) = (v.kind, v.unit) {
                    typed.push(("unit", unit));
                }
                if let Some(m) = &min {
                    typed.push(("min", m));
                }
                if let Some(m) = &max {
                    typed.push(("max", m));
                }
                if let Some(s) = &start {
                    typed.push(("start", s));
                }
                w.create_element(v.type_name()).with_attributes(typed).write_empty()?;
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}
