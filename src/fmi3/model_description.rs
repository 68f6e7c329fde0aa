//! The FMI 3.0 `modelDescription.xml`, written with quick-xml from the FMI
//! 3.0 view ([`super::variables`]) of the one variable table: the same
//! units, enumeration types (`<EnumerationType>`), log categories, default
//! experiment, ranges and start values as the 2.0 description; arrays with
//! a `<Dimension start="n"/>` and one start value per element; the
//! ModelStructure lists every output as `<Output>` and, as the standard
//! requires, every output (all `initial="calculated"`) as `<InitialUnknown>`.

use super::variables::{instantiation_token, variables3, Kind, Variable3};
use crate::error::{Error, Result};
use crate::fmi2::model_description::{write_default_experiment, write_document, write_log_categories, write_units, MODEL_NAME};
use crate::fmi2::variables::{format_real, format_value, model_summary, Causality, Value, VarType, ENUMERATIONS};
use quick_xml::Writer;
use std::io;

/// The Co-Simulation capability flags, as written to the XML.
pub const CAPABILITIES: [(&str, &str); 14] = [
    ("modelIdentifier", MODEL_NAME),
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "false"),
    ("providesAdjointDerivatives", "false"),
    ("providesPerElementDependencies", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("maxOutputDerivativeOrder", "0"),
    ("providesIntermediateUpdate", "false"),
    ("mightReturnEarlyFromDoStep", "false"),
    ("canReturnEarlyAfterIntermediateUpdate", "false"),
    ("hasEventMode", "false"),
];

fn io_error(e: io::Error) -> Error {
    Error::Io(format!("writing the FMI 3.0 modelDescription.xml: {e}"))
}

/// The text of the FMI 3.0 `modelDescription.xml`.
pub fn model_description() -> Result<String> {
    write().map_err(io_error)
}

/// The value references of the outputs, in `ModelVariables` order.
pub fn output_value_references() -> Vec<u32> {
    variables3().iter().filter(|v| v.causality() == Some(Causality::Output)).map(|v| v.value_reference).collect()
}

fn write() -> io::Result<String> {
    let token = instantiation_token();
    let description = format!(
        "{}. FMI 3.0 Co-Simulation from the same library and variable table as the FMI 2.0 WheelTrack.fmu; per-wheel, per-bogie, per-body and per-sensor variables are fixed-size arrays over the slots. min/max are inclusive; where a variable's description says > 0 or a range with an open end, the FMU also refuses the limit itself",
        model_summary()
    );
    let root = [("fmiVersion", "3.0"), ("modelName", MODEL_NAME), ("instantiationToken", token), ("description", description.as_str())];
    write_document(&root, &[], |w| {
        w.create_element("CoSimulation").with_attributes(CAPABILITIES).write_empty()?;
        write_units(w)?;
        write_types(w)?;
        write_log_categories(w, |text| text.replace("fmi2", "fmi3"))?;
        write_default_experiment(w)?;
        w.create_element("ModelVariables").write_inner_content(|w| {
            for v in variables3() {
                write_variable(w, v)?;
            }
            Ok(())
        })?;
        w.create_element("ModelStructure").write_inner_content(|w| {
            let outputs = output_value_references();
            for vr in &outputs {
                w.create_element("Output").with_attribute(("valueReference", vr.to_string().as_str())).write_empty()?;
            }
            for vr in &outputs {
                w.create_element("InitialUnknown").with_attribute(("valueReference", vr.to_string().as_str())).write_empty()?;
            }
            Ok(())
        })?;
        Ok(())
    })
}

fn write_types(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for t in ENUMERATIONS {
            w.create_element("EnumerationType")
                .with_attributes([("name", t.name), ("description", t.description)])
                .write_inner_content(|w| {
                    for (name, value, description) in t.items {
                        let value = value.to_string();
                        w.create_element("Item")
                            .with_attributes([("name", *name), ("value", value.as_str()), ("description", *description)])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// A start value as FMI 3.0 writes it (Booleans `true`/`false`, as in 2.0).
fn start_text(value: Value) -> String {
    format_value(value)
}

fn write_variable(w: &mut Writer<Vec<u8>>, v: &Variable3) -> io::Result<()> {
    let vr = v.value_reference.to_string();
    let mut attributes: Vec<(&str, String)> =
        vec![("name", v.name.clone()), ("valueReference", vr), ("description", v.description.clone())];
    let Some(first) = v.first() else {
        attributes.push(("causality", "independent".into()));
        attributes.push(("variability", "continuous".into()));
        attributes.push(("unit", "s".into()));
        return w.create_element("Float64").with_attributes(attributes.iter().map(|(k, x)| (*k, x.as_str()))).write_empty().map(|_| ());
    };
    attributes.push(("causality", first.causality.name().into()));
    attributes.push(("variability", first.variability.name().into()));
    match first.causality {
        Causality::Output => attributes.push(("initial", "calculated".into())),
        Causality::Parameter => attributes.push(("initial", "exact".into())),
        Causality::Input => {}
    }
    if let Some(t) = first.enumeration {
        attributes.push(("declaredType", t.name.into()));
    }
    if let (VarType::Real, Some(unit)) = (first.kind, first.unit) {
        attributes.push(("unit", unit.into()));
    }
    let bound = |x: f64| if first.kind == VarType::Real { format_real(x) } else { format!("{}", x as i64) };
    if let Some(m) = v.range.and_then(|r| r.min) {
        attributes.push(("min", bound(m)));
    }
    if let Some(m) = v.range.and_then(|r| r.max) {
        attributes.push(("max", bound(m)));
    }
    let starts: Option<Vec<Value>> = v.elements.iter().map(|e| e.start).collect();
    let string_starts = if v.kind == Kind::String { starts.clone() } else { None };
    if let (Some(starts), false) = (&starts, v.kind == Kind::String) {
        let text: Vec<String> = starts.iter().map(|s| start_text(*s)).collect();
        attributes.push(("start", text.join(" ")));
    }
    let element = w.create_element(v.kind.element()).with_attributes(attributes.iter().map(|(k, x)| (*k, x.as_str())));
    if !v.array && string_starts.is_none() {
        element.write_empty()?;
        return Ok(());
    }
    element.write_inner_content(|w| {
        if v.array {
            w.create_element("Dimension").with_attribute(("start", v.len().to_string().as_str())).write_empty()?;
        }
        if let Some(starts) = &string_starts {
            for s in starts {
                w.create_element("Start").with_attribute(("value", start_text(*s).as_str())).write_empty()?;
            }
        }
        Ok(())
    })?;
    Ok(())
}
