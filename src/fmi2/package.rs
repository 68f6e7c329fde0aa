//! Packaging of `WheelTrack.fmu`: a zip (deflate, no zip64) with
//!
//! ```text
//! modelDescription.xml                  from the variable table
//! binaries/linux64/WheelTrack.so        the built libwheeltrack.so, stripped
//! documentation/index.html              fmu/documentation/index.html, filled in
//! documentation/default_force_ratio.svg a run of the default scenario
//! ```
//!
//! The library is checked before it is packed: it must be an ELF shared
//! object whose `wheeltrack_guid()` returns the GUID written to the XML,
//! so that a stale build cannot be shipped with a newer modelDescription.xml.
//! The archive is written to a temporary file beside `out` and renamed over
//! it, so `out` is either the old FMU or the complete new one.
//!
//! The binary in the FMU is stripped (binutils `strip --strip-unneeded`: no
//! debug sections, no static symbol table; the dynamic symbols, i.e. the FMI
//! exports, stay): about 1.6 MB instead of the 18 MB of the release build
//! with its line tables. Its debug information is kept beside the FMU, not
//! inside, as `WheelTrack.so.debug` (`objcopy --only-keep-debug`), and the
//! packaged binary names it in a `.gnu_debuglink` section, so gdb and
//! backtraces find it when it sits next to the unzipped binary or in a debug
//! directory. The stripped copy is the one whose GUID is checked.

use super::model_description::model_description;
use super::variables::{
    defect_slots, format_value, guid, variables, Causality, EnumerationType, Variable, ENUMERATIONS, INTEGRATION_METHOD, TRACK_KIND,
    TWIN_SUFFIX, VEHICLE_MODEL,
};
use crate::error::{Error, Result};
use crate::report::plot::{render_svg, PlotSeries};
use crate::scenario::Scenario;
use crate::simulation::{Driver, Simulation};
use std::ffi::{c_char, CStr, CString};
use std::io::Write;
use std::path::Path;

/// The documentation template (fmu/documentation/index.html).
pub const INDEX_TEMPLATE: &str = include_str!("../../fmu/documentation/index.html");

/// Path of the shared library inside the FMU.
pub const BINARY_PATH: &str = "binaries/linux64/WheelTrack.so";

/// File name of the packaged binary's debug information, written beside the FMU.
pub const DEBUG_FILE: &str = "WheelTrack.so.debug";

fn io(context: &str, e: impl std::fmt::Display) -> Error {
    Error::Io(format!("{context}: {e}"))
}

/// Writes the FMU archive to `out`, taking the shared library from `library`.
pub fn write_fmu(out: &Path, library: &Path) -> Result<()> {
    write_fmu_with_resources(out, library, &[])
}

/// [`write_fmu`] with `resources`: files copied into the FMU's `resources/`
/// folder under their file names (e.g. measured profiles, which the String
/// parameters `wheel[i].profile_file` and `track.irregularity_file` name
/// relative to it). Each is read before anything is written.
pub fn write_fmu_with_resources(out: &Path, library: &Path, resources: &[std::path::PathBuf]) -> Result<()> {
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for path in resources {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .ok_or_else(|| Error::Io(format!("--resource {}: not a file name", path.display())))?;
        if files.iter().any(|(n, _)| *n == name) {
            return Err(Error::Io(format!("--resource {}: a second resource named {name}", path.display())));
        }
        let data = std::fs::read(path).map_err(|e| io(&format!("cannot read the resource {}", path.display()), e))?;
        files.push((name, data));
    }
    let binary = std::fs::read(library).map_err(|e| {
        io(&format!("cannot read the shared library {} (build it with `cargo build --release`)", library.display()), e)
    })?;
    if !binary.starts_with(b"\x7fELF") {
        return Err(Error::Io(format!("{} is not an ELF shared library", library.display())));
    }
    check_guid(library)?;
    let xml = model_description()?;
    let (svg, caption, scenario_text) = default_run_plot()?;
    let html = documentation(&caption, &scenario_text);

    let dir = out.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| io(&format!("cannot create {}", dir.display()), e))?;
    let file_name = out.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "WheelTrack.fmu".into());
    let temp = dir.join(format!(".{file_name}.tmp-{}", std::process::id()));
    let work = dir.join(format!(".{file_name}.tmp-{}.d", std::process::id()));
    let written = strip_into(library, &work).and_then(|(stripped, debug)| {
        check_guid(&stripped)?;
        let binary = std::fs::read(&stripped).map_err(|e| io(&format!("cannot read {}", stripped.display()), e))?;
        write_zip(&temp, &xml, &binary, &html, &svg, &files)?;
        std::fs::rename(&temp, out).map_err(|e| io(&format!("cannot move {} to {}", temp.display(), out.display()), e))?;
        let debug_out = dir.join(DEBUG_FILE);
        std::fs::rename(&debug, &debug_out)
            .map_err(|e| io(&format!("cannot move {} to {}", debug.display(), debug_out.display()), e))
    });
    let _ = std::fs::remove_file(&temp);
    let _ = std::fs::remove_dir_all(&work);
    written
}

fn check_guid(library: &Path) -> Result<()> {
    let library_guid = library_guid(library)?;
    if library_guid != guid() {
        return Err(Error::Io(format!(
            "{} has GUID {library_guid}, but this wheeltrack writes {}: the library is stale, rebuild both with `cargo build --release`",
            library.display(),
            guid()
        )));
    }
    Ok(())
}

/// Runs a binutils tool; a missing tool or a failure is an error that says so.
fn binutils(tool: &str, args: &[&std::ffi::OsStr]) -> Result<()> {
    let output = std::process::Command::new(tool).args(args).output().map_err(|e| {
        io(&format!("cannot run `{tool}` to strip the FMU's binary (it is part of binutils: `apt-get install binutils`)"), e)
    })?;
    if !output.status.success() {
        return Err(Error::Io(format!(
            "`{tool} {}` failed ({}): {}",
            args.iter().map(|a| a.to_string_lossy()).collect::<Vec<_>>().join(" "),
            output.status,
            String::from_utf8_lossy(&output.stderr).trim()
        )));
    }
    Ok(())
}

/// Writes into the new folder `work` the stripped copy `WheelTrack.so` of
/// `library` and its debug information `WheelTrack.so.debug`, which the copy
/// names in its `.gnu_debuglink` section. Returns both paths.
fn strip_into(library: &Path, work: &Path) -> Result<(std::path::PathBuf, std::path::PathBuf)> {
    let _ = std::fs::remove_dir_all(work);
    std::fs::create_dir(work).map_err(|e| io(&format!("cannot create {}", work.display()), e))?;
    let stripped = work.join("WheelTrack.so");
    let debug = work.join(DEBUG_FILE);
    binutils("objcopy", &["--only-keep-debug".as_ref(), library.as_os_str(), debug.as_os_str()])?;
    binutils("strip", &["--strip-unneeded".as_ref(), "-o".as_ref(), stripped.as_os_str(), library.as_os_str()])?;
    // objcopy records the debug file's base name (DEBUG_FILE) and its CRC.
    let link = std::ffi::OsString::from(format!("--add-gnu-debuglink={}", debug.display()));
    binutils("objcopy", &[link.as_os_str(), stripped.as_os_str()])?;
    Ok((stripped, debug))
}

fn write_zip(path: &Path, xml: &str, binary: &[u8], html: &str, svg: &str, resources: &[(String, Vec<u8>)]) -> Result<()> {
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
    let resources = resources.iter().map(|(name, data)| (format!("resources/{name}"), data.as_slice(), 0o644));
    for (name, data, mode) in entries.into_iter().map(|(n, d, m)| (n.to_string(), d, m)).chain(resources) {
        zip.start_file(name.as_str(), options.unix_permissions(mode)).map_err(|e| io(&format!("zip entry {name}"), e))?;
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
        "<table>\n<thead><tr><th>#</th><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>range</th><th>unit</th><th>description</th></tr></thead>\n<tbody>\n",
    );
    for (i, v) in variables().iter().enumerate() {
        let class = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        s.push_str(&format!(
            "<tr class=\"{class}\"><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            i + 1,
            escape(&v.name),
            v.value_reference,
            v.type_label(),
            v.causality.name(),
            v.variability.name(),
            v.start.map(format_value).unwrap_or_default(),
            escape(&v.range_text()),
            escape(v.unit.unwrap_or("")),
            escape(&v.description)
        ));
    }
    s.push_str("</tbody>\n</table>");
    s
}

/// The items of `t` in words: `<code>name</code> (code): description`,
/// the last after "or".
fn items_html(t: &EnumerationType) -> String {
    let items: Vec<String> =
        t.items.iter().map(|(name, value, description)| format!("<code>{name}</code> ({value}): {}", escape(description))).collect();
    match items.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{}, or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// Every enumeration with the variables it types (by index pattern, with
/// their Integer twins) and its codes: `0 <code>finite</code>, 1 <code>moving</code>`.
pub fn enumeration_codes_html() -> String {
    let mut s = String::from(
        "Every switch is an FMI Enumeration (fmpy and most importers show its item names; it is set and read with fmi2SetInteger/fmi2GetInteger), and each Enumeration parameter has an Integer twin <code>&lt;name&gt;_code</code> that holds the same value (setting either sets it, getting either returns it), for masters that do not support Enumeration variables, such as libcosim. The codes:",
    );
    let mut parts = Vec::new();
    for t in ENUMERATIONS {
        let mut names: Vec<String> = Vec::new();
        for v in variables().iter().filter(|v| v.enumeration.is_some_and(|e| std::ptr::eq(e, t))) {
            let pattern = index_pattern(&v.name);
            if !names.contains(&pattern) {
                names.push(pattern);
            }
        }
        let variables: Vec<String> = names.iter().map(|n| format!("<code>{}</code> / <code>{}{TWIN_SUFFIX}</code>", escape(n), escape(n))).collect();
        let codes: Vec<String> = t.items.iter().map(|(name, value, _)| format!("{value} <code>{name}</code>")).collect();
        parts.push(format!(" {} ({}) {}", variables.join(", "), t.name, codes.join(", ")));
    }
    s.push_str(&parts.join(";"));
    s.push('.');
    s
}

fn documentation(caption: &str, scenario_text: &str) -> String {
    let auto = INTEGRATION_METHOD.items.iter().find(|i| i.0 == "auto").map_or("", |i| i.2);
    INDEX_TEMPLATE
        .replace("{{TRACK_KINDS}}", &items_html(&TRACK_KIND))
        .replace("{{VEHICLE_MODELS}}", &items_html(&VEHICLE_MODEL))
        .replace("{{DEFECT_SLOTS}}", &escape(&defect_slots()))
        .replace("{{AUTO_METHOD}}", &escape(auto))
        .replace("{{ENUMERATION_CODES}}", &enumeration_codes_html())
        .replace("{{VERSION}}", env!("CARGO_PKG_VERSION"))
        .replace("{{GUID}}", guid())
        .replace("{{SCENARIO}}", &escape(scenario_text))
        .replace("{{PLOT_CAPTION}}", &escape(caption))
        .replace("{{VARIABLE_COUNT}}", &variables().len().to_string())
        .replace("{{VARIABLES}}", &variable_table_html())
}

/// Runs the default scenario natively (the same code the FMU runs) and draws
/// it with the study plot of the CLI ([`render_svg`]): force ratio of both
/// wheels and rail displacement under the front wheel against distance.
fn default_run_plot() -> Result<(String, String, String)> {
    let scenario = Scenario::default_scenario();
    let mut sim = Simulation::new(scenario.params.clone())?;
    let n = (scenario.duration / scenario.output_step).round() as usize;
    let mut series = PlotSeries::new("default experiment");
    let mut record = |sim: &Simulation| {
        let o = sim.outputs();
        series.distance.push(o.distance);
        for (c, w) in o.wheels.iter().enumerate().take(o.wheel_count.min(series.force_ratio.len())) {
            series.force_ratio[c].push(w.force_ratio);
            series.rail_displacement_mm[c].push(w.rail_displacement * 1e3);
        }
    };
    record(&sim);
    for k in 1..=n {
        sim.step_to(k as f64 * scenario.output_step)?;
        record(&sim);
    }
    let front = &series.force_ratio[0];
    let peak = front.iter().copied().fold(f64::MIN, f64::max);
    let losses = front.windows(2).filter(|w| w[0] > 0.0 && w[1] <= 0.0).count();
    let svg = render_svg(&scenario.title, std::slice::from_ref(&series), sim.system().wheel_count())?;
    let caption = format!(
        "Dimensionless contact force F_c/P_w of both wheels and rail displacement under the front wheel against the distance travelled in the default experiment, computed when this FMU was packaged by a native run of the same code (wheeltrack {}), sampled every {} s. Front wheel peak {:.3}; it lost contact {} time(s).",
        env!("CARGO_PKG_VERSION"),
        scenario.output_step,
        peak,
        losses
    );
    let text = format!(
        "{} — {} s simulated (DefaultExperiment stopTime), output every {} s (stepSize), integration step {} s ({:?}).",
        scenario.title, scenario.duration, scenario.output_step, scenario.params.solver.step, scenario.params.solver.method
    );
    Ok((svg, caption, text))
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
    let mut s = String::from(
        "| name | value references | type | causality | start | range | unit | description |\n|---|---|---|---|---|---|---|---|\n",
    );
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
            "| `{pattern}` | {refs} | {} | {} | {start} | {} | {} | {} |\n",
            first.type_label(),
            first.causality.name(),
            first.range_text(),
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
        .replace("wheel[1].flat[1].", "wheel[i].flat[k].")
}
