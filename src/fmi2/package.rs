//! Packaging of `WheelTrack.fmu`: a zip (deflate, no zip64) with
//!
//! ```text
//! modelDescription.xml                  from the variable table
//! binaries/linux64/WheelTrack.so        a copy of the built libwheeltrack.so
//! documentation/index.html              fmu/documentation/index.html, filled in
//! documentation/default_force_ratio.svg a run of the default scenario
//! ```
//!
//! The library is checked before it is packed: it must be an ELF shared
//! object whose `wheeltrack_guid()` returns the GUID written to the XML,
//! so that a stale build cannot be shipped with a newer modelDescription.xml.
//! The archive is written to a temporary file beside `out` and renamed over
//! it, so `out` is either the old FMU or the complete new one.

use super::model_description::model_description;
use super::variables::{format_value, guid, variables, Causality, Variable};
use crate::error::{Error, Result};
use crate::scenario::Scenario;
use crate::simulation::{Driver, Simulation};
use std::ffi::{c_char, CStr, CString};
use std::io::Write;
use std::path::Path;

/// The documentation template (fmu/documentation/index.html).
pub const INDEX_TEMPLATE: &str = include_str!("../../fmu/documentation/index.html");

/// Path of the shared library inside the FMU.
pub const BINARY_PATH: &str = "binaries/linux64/WheelTrack.so";

fn io(context: &str, e: impl std::fmt::Display) -> Error {
    Error::Io(format!("{context}: {e}"))
}

/// Writes the FMU archive to `out`, taking the shared library from `library`.
pub fn write_fmu(out: &Path, library: &Path) -> Result<()> {
    let binary = std::fs::read(library).map_err(|e| {
        io(&format!("cannot read the shared library {} (build it with `cargo build --release`)", library.display()), e)
    })?;
    if !binary.starts_with(b"\x7fELF") {
        return Err(Error::Io(format!("{} is not an ELF shared library", library.display())));
    }
    let library_guid = library_guid(library)?;
    if library_guid != guid() {
        return Err(Error::Io(format!(
            "{} has GUID {library_guid}, but this wheeltrack writes {}: the library is stale, rebuild both with `cargo build --release`",
            library.display(),
            guid()
        )));
    }
    let xml = model_description()?;
    let (svg, caption, scenario_text) = default_run_plot()?;
    let html = documentation(&caption, &scenario_text);

    let dir = out.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| io(&format!("cannot create {}", dir.display()), e))?;
    let file_name = out.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "WheelTrack.fmu".into());
    let temp = dir.join(format!(".{file_name}.tmp-{}", std::process::id()));
    let written = write_zip(&temp, &xml, &binary, &html, &svg).and_then(|()| {
        std::fs::rename(&temp, out).map_err(|e| io(&format!("cannot move {} to {}", temp.display(), out.display()), e))
    });
    if written.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    written
}

fn write_zip(path: &Path, xml: &str, binary: &[u8], html: &str, svg: &str) -> Result<()> {
    use zip::write::SimpleFileOptions;
    let file = std::fs::File::create(path).map_err(|e| io(&format!("cannot create {}", path.display()), e))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .large_file(false)
        .last_modified_time(zip::DateTime::default());
    let entries: [(&str, &[u8], u32); 4] = [
        ("modelDescription.xml", xml.as_bytes(), 0o644),
        (BINARY_PATH, binary, 0o755),
        ("documentation/index.html", html.as_bytes(), 0o644),
        ("documentation/default_force_ratio.svg", svg.as_bytes(), 0o644),
    ];
    for (name, data, mode) in entries {
        zip.start_file(name, options.unix_permissions(mode)).map_err(|e| io(&format!("zip entry {name}"), e))?;
        zip.write_all(data).map_err(|e| io(&format!("zip entry {name}"), e))?;
    }
    let file = zip.finish().map_err(|e| io("finishing the FMU archive", e))?;
    file.sync_all().map_err(|e| io("flushing the FMU archive", e))?;
    Ok(())
}

/// Calls `wheeltrack_guid()` of the shared library at `library`.
fn library_guid(library: &Path) -> Result<String> {
    let path = CString::new(library.as_os_str().as_encoded_bytes())
        .map_err(|_| Error::Io(format!("{} contains a NUL byte", library.display())))?;
    // SAFETY: `path` is a NUL-terminated file name. Loading runs the
    // library's initializers, which for a Rust cdylib are the standard ones.
    let handle = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    if handle.is_null() {
        // SAFETY: dlerror returns NULL or a NUL-terminated message owned by libc.
        let reason = unsafe { libc::dlerror() };
        let reason = if reason.is_null() {
            "unknown reason".to_string()
        } else {
            // SAFETY: non-NULL, NUL-terminated (see above), copied at once.
            unsafe { CStr::from_ptr(reason) }.to_string_lossy().into_owned()
        };
        return Err(Error::Io(format!("cannot load {}: {reason}", library.display())));
    }
    // SAFETY: `handle` is a live handle from dlopen; the name is NUL-terminated.
    let symbol = unsafe { libc::dlsym(handle, c"wheeltrack_guid".as_ptr()) };
    let result = if symbol.is_null() {
        Err(Error::Io(format!("{} does not export wheeltrack_guid: not a wheeltrack library", library.display())))
    } else {
        // SAFETY: the symbol is `extern "C" fn() -> *const c_char` in this
        // crate (exports::wheeltrack_guid); a function pointer and a data
        // pointer have the same size on the supported platforms.
        let function: extern "C" fn() -> *const c_char = unsafe { std::mem::transmute(symbol) };
        let text = function();
        if text.is_null() {
            Err(Error::Io(format!("{}: wheeltrack_guid returned NULL", library.display())))
        } else {
            // SAFETY: a NUL-terminated string in the library's static memory, copied before dlclose.
            Ok(unsafe { CStr::from_ptr(text) }.to_string_lossy().into_owned())
        }
    };
    // SAFETY: `handle` came from dlopen and is closed once; nothing from the library is used afterwards.
    unsafe { libc::dlclose(handle) };
    result
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The variable table as an HTML table.
pub fn variable_table_html() -> String {
    let mut s = String::from(
        "<table>\n<thead><tr><th>#</th><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>unit</th><th>description</th></tr></thead>\n<tbody>\n",
    );
    for (i, v) in variables().iter().enumerate() {
        let class = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        s.push_str(&format!(
            "<tr class=\"{class}\"><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            i + 1,
            escape(&v.name),
            v.value_reference,
            v.kind.name(),
            v.causality.name(),
            v.variability.name(),
            v.start.map(format_value).unwrap_or_default(),
            escape(v.unit.unwrap_or("")),
            escape(&v.description)
        ));
    }
    s.push_str("</tbody>\n</table>");
    s
}

fn documentation(caption: &str, scenario_text: &str) -> String {
    INDEX_TEMPLATE
        .replace("{{VERSION}}", env!("CARGO_PKG_VERSION"))
        .replace("{{GUID}}", guid())
        .replace("{{SCENARIO}}", &escape(scenario_text))
        .replace("{{PLOT_CAPTION}}", &escape(caption))
        .replace("{{VARIABLE_COUNT}}", &variables().len().to_string())
        .replace("{{VARIABLES}}", &variable_table_html())
}

/// Runs the default scenario natively (the same code the FMU runs) and plots
/// the dimensionless contact force of both wheels.
fn default_run_plot() -> Result<(String, String, String)> {
    let scenario = Scenario::default_scenario();
    let mut sim = Simulation::new(scenario.params.clone())?;
    let n = (scenario.duration / scenario.output_step).round() as usize;
    let mut t = Vec::with_capacity(n + 1);
    let mut front = Vec::with_capacity(n + 1);
    let mut rear = Vec::with_capacity(n + 1);
    let mut record = |sim: &Simulation, time: f64| {
        let o = sim.outputs();
        t.push(time);
        front.push(o.wheels[0].force_ratio);
        rear.push(o.wheels[1].force_ratio);
    };
    record(&sim, 0.0);
    for k in 1..=n {
        let time = k as f64 * scenario.output_step;
        sim.step_to(time)?;
        record(&sim, time);
    }
    let peak = front.iter().copied().fold(f64::MIN, f64::max);
    let losses = front.windows(2).filter(|w| w[0] > 0.0 && w[1] <= 0.0).count();
    let svg = plot_svg(
        &t,
        &[("wheel[1].force_ratio (front, flats)", "#c0392b", &front), ("wheel[2].force_ratio (rear, round)", "#2471a3", &rear)],
        "time t [s]",
        "contact force / static wheel load [-]",
    );
    let caption = format!(
        "Dimensionless contact force F_c/P_w of both wheels in the default experiment, computed when this FMU was packaged by a native run of the same code (wheeltrack {}), sampled every {} s. Front wheel peak {:.3}; it lost contact {} time(s).",
        env!("CARGO_PKG_VERSION"),
        scenario.output_step,
        peak,
        losses
    );
    let text = format!(
        "{} — {} s simulated (DefaultExperiment stopTime), output every {} s (stepSize), RK4 step {} s.",
        scenario.title, scenario.duration, scenario.output_step, scenario.params.solver.step
    );
    Ok((svg, caption, text))
}

fn nice_step(range: f64, ticks: f64) -> f64 {
    let raw = (range / ticks).max(f64::MIN_POSITIVE);
    let magnitude = 10f64.powf(raw.log10().floor());
    let fraction = raw / magnitude;
    let nice = if fraction <= 1.0 {
        1.0
    } else if fraction <= 2.0 {
        2.0
    } else if fraction <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * magnitude
}

fn tick_label(x: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    format!("{x:.decimals$}")
}

/// A line plot as a self-contained SVG (no fonts or scripts needed).
pub fn plot_svg(t: &[f64], series: &[(&str, &str, &Vec<f64>)], x_label: &str, y_label: &str) -> String {
    let (width, height) = (800.0, 420.0);
    let (left, right, top, bottom) = (80.0, 20.0, 40.0, 60.0);
    let (pw, ph) = (width - left - right, height - top - bottom);
    let x0 = t.first().copied().unwrap_or(0.0);
    let x1 = t.last().copied().unwrap_or(1.0).max(x0 + f64::EPSILON);
    let values = series.iter().flat_map(|(_, _, v)| v.iter().copied()).filter(|v| v.is_finite());
    let (lo, hi) = values.fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (0.0, 1.0) };
    let y_step = nice_step((hi - lo).max(1e-9), 6.0);
    let (y0, y1) = ((lo / y_step).floor() * y_step, (hi / y_step).ceil() * y_step);
    let x_step = nice_step(x1 - x0, 8.0);
    let px = |x: f64| left + (x - x0) / (x1 - x0) * pw;
    let py = |y: f64| top + (y1 - y) / (y1 - y0) * ph;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    let mut k = (y0 / y_step).round() as i64;
    while (k as f64) * y_step <= y1 + 1e-9 * y_step {
        let y = k as f64 * y_step;
        s.push_str(&format!(
            "<line x1=\"{left}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"#ddd\"/><text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"end\">{}</text>\n",
            py(y),
            left + pw,
            py(y),
            left - 6.0,
            py(y) + 4.0,
            tick_label(y, y_step)
        ));
        k += 1;
    }
    let mut k = (x0 / x_step).ceil() as i64;
    while (k as f64) * x_step <= x1 + 1e-9 * x_step {
        let x = k as f64 * x_step;
        s.push_str(&format!(
            "<line x1=\"{:.2}\" y1=\"{top}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"#ddd\"/><text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{}</text>\n",
            px(x),
            px(x),
            top + ph,
            px(x),
            top + ph + 18.0,
            tick_label(x, x_step)
        ));
        k += 1;
    }
    s.push_str(&format!(
        "<rect x=\"{left}\" y=\"{top}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#333\"/>\n"
    ));
    for (i, (name, color, v)) in series.iter().enumerate() {
        let points: Vec<String> = t
            .iter()
            .zip(v.iter())
            .filter(|(_, y)| y.is_finite())
            .map(|(&x, &y)| format!("{:.2},{:.2}", px(x), py(y)))
            .collect();
        s.push_str(&format!(
            "<polyline fill=\"none\" stroke=\"{color}\" stroke-width=\"1.2\" points=\"{}\"/>\n",
            points.join(" ")
        ));
        let ly = top - 14.0;
        let lx = left + 10.0 + i as f64 * 330.0;
        s.push_str(&format!(
            "<line x1=\"{lx}\" y1=\"{ly}\" x2=\"{}\" y2=\"{ly}\" stroke=\"{color}\" stroke-width=\"2\"/><text x=\"{}\" y=\"{}\">{}</text>\n",
            lx + 24.0,
            lx + 30.0,
            ly + 4.0,
            escape(name)
        ));
    }
    s.push_str(&format!(
        "<text x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{}</text>\n<text transform=\"translate(18 {:.2}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n</svg>\n",
        left + pw / 2.0,
        height - 16.0,
        escape(x_label),
        top + ph / 2.0,
        escape(y_label)
    ));
    s
}

/// The variable table as a compact Markdown table for the README: the
/// per-wheel and per-slot variables folded into one row each
/// (`wheel[i].flat[k].depth`, i = 1..2, k = 1..6).
pub fn variable_list_markdown() -> String {
    // (pattern, members) in first-appearance order
    let mut groups: Vec<(String, Vec<&Variable>)> = Vec::new();
    for v in variables() {
        let pattern = index_pattern(&v.name);
        match groups.iter_mut().find(|(p, _)| *p == pattern) {
            Some((_, members)) => members.push(v),
            None => groups.push((pattern, vec![v])),
        }
    }
    let mut s = String::from("| name | value references | type | causality | start | unit | description |\n|---|---|---|---|---|---|---|\n");
    for (pattern, members) in &groups {
        let first = members[0];
        let refs = match members.len() {
            1 => first.value_reference.to_string(),
            2 => format!("{}, {}", first.value_reference, members[1].value_reference),
            n => format!("{}, {}, …, {} ({n})", first.value_reference, members[1].value_reference, members[n - 1].value_reference),
        };
        let starts: Vec<String> = members.iter().map(|v| v.start.map(format_value).unwrap_or_default()).collect();
        let start = if starts.iter().all(|x| *x == starts[0]) { starts[0].clone() } else { "per slot".to_string() };
        s.push_str(&format!(
            "| `{pattern}` | {refs} | {} | {} | {start} | {} | {} |\n",
            first.kind.name(),
            first.causality.name(),
            first.unit.unwrap_or(""),
            generic_description(&first.description).replace('|', "\\|")
        ));
    }
    s
}

/// `wheel[2].flat[3].depth` → `wheel[i].flat[k].depth`.
fn index_pattern(name: &str) -> String {
    let mut out = String::new();
    let mut rest = name;
    while let Some(open) = rest.find('[') {
        let Some(close) = rest[open..].find(']').map(|c| open + c) else { break };
        let head = &rest[..open];
        let letter = if head.ends_with("wheel") {
            "i"
        } else if head.ends_with("harmonic") {
            "j"
        } else {
            "k"
        };
        out.push_str(head);
        out.push('[');
        out.push_str(letter);
        out.push(']');
        rest = &rest[close + 1..];
    }
    out.push_str(rest);
    out
}

/// The description of the first member of a group, its indices made generic.
fn generic_description(text: &str) -> String {
    text.replace("wheel 1 (front) theta_10", "wheel i (1 front, 2 rear) theta_i0")
        .replace("of wheel 1", "of wheel i")
        .replace("harmonic 1 ", "harmonic j ")
        .replace("flat 1 ", "flat k ")
        .replace("under wheel 1", "under wheel i")
}
