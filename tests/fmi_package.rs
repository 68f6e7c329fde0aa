//! WheelTrack.fmu: its entries, deflate without zip64, the library check,
//! the generated documentation, and the atomic write.

use std::io::Read;
use std::path::{Path, PathBuf};
use wheeltrack::fmi2::model_description::model_description;
use wheeltrack::fmi2::package::{write_fmu, BINARY_PATH, DEBUG_FILE};
use wheeltrack::fmi2::variables::{guid, variables};

/// The cdylib cargo built for this test run (target/<profile>/deps/libwheeltrack.so).
fn library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let lib = exe.parent().unwrap().join("libwheeltrack.so");
    assert!(lib.exists(), "{} exists", lib.display());
    lib
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn entry(archive: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut file = archive.by_name(name).unwrap_or_else(|_| panic!("the FMU has {name}"));
    assert_eq!(file.compression(), zip::CompressionMethod::Deflated, "{name} is deflated");
    let mut data = Vec::new();
    file.read_to_end(&mut data).unwrap();
    data
}

fn leftovers(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).filter(|n| n.contains(".tmp-")).collect()
}

/// No zip64 structures: no zip64 end-of-central-directory locator before the
/// end record, and no zip64 extra field (header id 1) in any central entry.
/// (Scanning the whole file for the signatures would also hit compressed data.)
fn assert_no_zip64(bytes: &[u8]) {
    let u16_at = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]) as usize;
    let u32_at = |i: usize| u32::from_le_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]) as usize;
    let end = bytes.len() - 22;
    assert_eq!(&bytes[end..end + 4], b"PK\x05\x06", "end of central directory, without a comment");
    assert!(end < 20 || &bytes[end - 20..end - 16] != b"PK\x06\x07", "no zip64 locator");
    let (entries, mut at) = (u16_at(end + 10), u32_at(end + 16));
    for _ in 0..entries {
        assert_eq!(&bytes[at..at + 4], b"PK\x01\x02", "central directory entry");
        let (name, extra, comment) = (u16_at(at + 28), u16_at(at + 30), u16_at(at + 32));
        let mut field = at + 46 + name;
        while field < at + 46 + name + extra {
            assert_ne!(u16_at(field), 1, "zip64 extra field");
            field += 4 + u16_at(field + 2);
        }
        at += 46 + name + extra + comment;
    }
}

/// The section names and `(name, size)` of an ELF64 little-endian file
/// (the section header table and its string table; enough for this test).
fn elf_sections(elf: &[u8]) -> Vec<(String, Vec<u8>)> {
    assert!(elf.starts_with(b"\x7fELF") && elf[4] == 2 && elf[5] == 1, "an ELF64 little-endian file");
    let u16_at = |i: usize| u16::from_le_bytes([elf[i], elf[i + 1]]) as usize;
    let u64_at = |i: usize| u64::from_le_bytes(elf[i..i + 8].try_into().unwrap()) as usize;
    let (shoff, shentsize, shnum, shstrndx) = (u64_at(0x28), u16_at(0x3a), u16_at(0x3c), u16_at(0x3e));
    let header = |k: usize| shoff + k * shentsize;
    let strtab = u64_at(header(shstrndx) + 0x18);
    (0..shnum)
        .map(|k| {
            let h = header(k);
            let name_at = strtab + u32::from_le_bytes(elf[h..h + 4].try_into().unwrap()) as usize;
            let name_len = elf[name_at..].iter().position(|&b| b == 0).unwrap();
            let name = String::from_utf8(elf[name_at..name_at + name_len].to_vec()).unwrap();
            let (kind, offset, size) = (u32::from_le_bytes(elf[h + 4..h + 8].try_into().unwrap()), u64_at(h + 0x18), u64_at(h + 0x20));
            const SHT_NOBITS: u32 = 8;
            let data = if kind == SHT_NOBITS { Vec::new() } else { elf[offset..offset + size].to_vec() };
            (name, data)
        })
        .collect()
}

#[test]
fn the_fmu_holds_the_description_the_library_and_the_documentation() {
    let dir = scratch("package");
    let out = dir.join("sub/WheelTrack.fmu");
    write_fmu(&out, &library()).unwrap();
    let bytes = std::fs::read(&out).unwrap();
    assert_no_zip64(&bytes);
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    let names: Vec<_> = archive.file_names().map(str::to_string).collect();
    assert_eq!(names.len(), 4, "{names:?}");
    let xml = entry(&mut archive, "modelDescription.xml");
    assert_eq!(String::from_utf8(xml).unwrap(), model_description().unwrap());
    // The binary is the library stripped: no debug sections and no static
    // symbol table (what `file` calls "stripped"), the dynamic symbols kept,
    // and a debug link to WheelTrack.so.debug, written beside the FMU.
    let so = entry(&mut archive, BINARY_PATH);
    let built = std::fs::read(library()).unwrap();
    let sections = elf_sections(&so);
    let names: Vec<&str> = sections.iter().map(|(n, _)| n.as_str()).collect();
    for gone in [".debug_info", ".debug_line", ".symtab", ".strtab"] {
        assert!(!names.contains(&gone), "the packaged binary has no {gone}: {names:?}");
    }
    for kept in [".dynsym", ".dynstr", ".text"] {
        assert!(names.contains(&kept), "the packaged binary keeps {kept}: {names:?}");
    }
    let dynstr = &sections.iter().find(|(n, _)| n == ".dynstr").unwrap().1;
    for export in ["fmi2Instantiate", "fmi2DoStep", "fmi2SerializeFMUstate", "wheeltrack_guid"] {
        let mut name = export.as_bytes().to_vec();
        name.push(0);
        assert!(dynstr.windows(name.len()).any(|w| w == name.as_slice()), "{export} is still exported");
    }
    let link = &sections.iter().find(|(n, _)| n == ".gnu_debuglink").expect("a .gnu_debuglink section").1;
    assert!(link.starts_with(format!("{DEBUG_FILE}\0").as_bytes()), "the debug link names {DEBUG_FILE}");
    assert!(so.len() * 4 < built.len(), "stripped: {} bytes of the built {}", so.len(), built.len());
    let debug = std::fs::read(out.parent().unwrap().join(DEBUG_FILE)).expect("WheelTrack.so.debug beside the FMU");
    assert!(elf_sections(&debug).iter().any(|(n, _)| n == ".debug_info"), "the debug file has .debug_info");
    assert!(bytes.len() < 3_000_000, "the FMU is smaller than 3 MB: {} bytes", bytes.len());
    assert!(elf_sections(&built).iter().any(|(n, _)| n == ".debug_info"), "the built library keeps its debug info");
    let html = String::from_utf8(entry(&mut archive, "documentation/index.html")).unwrap();
    assert!(!html.contains("{{"), "every template field is filled");
    assert!(html.contains(guid()));
    for v in variables() {
        let row = format!("<td><code>{}</code></td><td>{}</td>", v.name, v.value_reference);
        assert!(html.contains(&row), "the documentation lists {}", v.name);
    }
    assert!(html.contains("src=\"default_force_ratio.svg\""));
    the_documentation_says_what_the_model_is(&html);
    let svg = String::from_utf8(entry(&mut archive, "documentation/default_force_ratio.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    // The study figure of the CLI: both wheels' force ratio and the rail under the front wheel.
    for panel in ["wheel 1: contact force ratio", "wheel 2: contact force ratio", "rail displacement under wheel 1"] {
        assert!(svg.contains(panel), "the plot has the panel {panel:?}");
    }
    // One sample per output step of the default run, t = 0 included, per curve:
    // the three data curves are the polylines with that many points.
    let scenario = wheeltrack::scenario::Scenario::default_scenario();
    let samples = (scenario.duration / scenario.output_step).round() as usize + 1;
    let curves = svg
        .split("points=\"")
        .skip(1)
        .filter(|rest| rest.split('"').next().unwrap().split_whitespace().count() == samples)
        .count();
    assert_eq!(curves, 3, "three curves of {samples} samples");
    assert!(leftovers(out.parent().unwrap()).is_empty());
}

#[test]
fn a_failed_write_leaves_the_previous_fmu_untouched() {
    let dir = scratch("atomic");
    let out = dir.join("WheelTrack.fmu");
    std::fs::write(&out, b"previous").unwrap();
    let missing = dir.join("no-such-library.so");
    let e = write_fmu(&out, &missing).unwrap_err().to_string();
    assert!(e.contains("cannot read the shared library") && e.contains("cargo build --release"), "{e}");
    let not_elf = dir.join("text.so");
    std::fs::write(&not_elf, "not a library").unwrap();
    let e = write_fmu(&out, &not_elf).unwrap_err().to_string();
    assert!(e.contains("is not an ELF shared library"), "{e}");
    let libm = ["/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6", "/lib/aarch64-linux-gnu/libm.so.6"]
        .into_iter()
        .map(Path::new)
        .find(|p| p.exists());
    if let Some(libm) = libm {
        let e = write_fmu(&out, libm).unwrap_err().to_string();
        assert!(e.contains("does not export wheeltrack_guid"), "{e}");
    }
    assert_eq!(std::fs::read(&out).unwrap(), b"previous");
    assert!(leftovers(&dir).is_empty());
}

/// `wheeltrack fmu --resource FILE`: the file ships in `resources/` under its
/// name; a missing resource writes nothing.
#[test]
fn resources_are_packed_into_the_resources_folder() {
    let dir = scratch("resources");
    let profile = Path::new(env!("CARGO_MANIFEST_DIR")).join("profiles/worn_wheel.csv");
    let out = dir.join("WithProfile.fmu");
    wheeltrack::fmi2::package::write_fmu_with_resources(&out, &library(), std::slice::from_ref(&profile)).unwrap();
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    assert_eq!(entry(&mut archive, "resources/worn_wheel.csv"), std::fs::read(&profile).unwrap());
    let missing = dir.join("Missing.fmu");
    let err = wheeltrack::fmi2::package::write_fmu_with_resources(&missing, &library(), &[dir.join("nowhere.csv")]).unwrap_err();
    assert!(err.to_string().contains("nowhere.csv"), "{err}");
    assert!(!missing.exists() && leftovers(&dir).is_empty());
}

/// Issue 28: the documentation's model text comes from the enumerations, so
/// it names every vehicle model and track kind with its description, the
/// codes of every Enumeration with its Integer twins, what `auto` runs, and
/// the defect slots per wheel; the demonstrator's old wording is gone.
fn the_documentation_says_what_the_model_is(html: &str) {
    use wheeltrack::fmi2::variables::{defect_slots, ENUMERATIONS, INTEGRATION_METHOD, TRACK_KIND, VEHICLE_MODEL};
    let escaped = |t: &str| t.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;");
    for t in [&VEHICLE_MODEL, &TRACK_KIND] {
        for (name, value, description) in t.items {
            let item = format!("<code>{name}</code> ({value}): {}", escaped(description));
            assert!(html.contains(&item), "the documentation names {} {name}: {item}", t.name);
        }
    }
    for t in ENUMERATIONS {
        for (name, value, _) in t.items {
            assert!(html.contains(&format!("{value} <code>{name}</code>")), "the documentation gives {} code {value} {name}", t.name);
        }
    }
    for twin in ["vehicle.model_code", "track.kind_code", "solver.method_code", "wheel[i].flat[k].type_code", "track.irregularity.spectrum_code"] {
        assert!(html.contains(&format!("<code>{twin}</code>")), "the documentation names the twin {twin}");
    }
    let auto = INTEGRATION_METHOD.items.iter().find(|i| i.0 == "auto").unwrap().2;
    assert!(html.contains(&escaped(auto)), "the documentation says what auto runs");
    assert!(html.contains(&escaped(&defect_slots())));
    for stale in ["finite length", "a constant moving force or a 5-DOF half car", "0 moving force, 1 half car;", "up to 20 harmonics"] {
        assert!(!html.contains(stale), "the documentation still says {stale:?}");
    }
}
