//! The README's parameter tables against the code: every parameter of
//! `Params` is listed, and every numeric default the README states is the
//! default the code uses.

mod common;

use wheeltrack::Params;

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).expect("README.md")
}

/// `(name, default)` of the README's parameter table rows.
fn parameter_rows(text: &str) -> Vec<(String, String)> {
    text.lines()
        .filter(|l| l.starts_with("| `"))
        .filter_map(|l| {
            let cols: Vec<&str> = l.split('|').map(str::trim).collect();
            let name = cols.get(1)?.trim_matches('`').to_string();
            let default = cols.get(4)?.to_string();
            Some((name, default))
        })
        .collect()
}

fn defaults() -> toml::Table {
    toml::Table::try_from(Params::default()).expect("params serialise")
}

fn lookup<'a>(table: &'a toml::Table, dotted: &str) -> Option<&'a toml::Value> {
    let mut parts = dotted.split('.');
    let first = table.get(parts.next()?)?;
    parts.try_fold(first, |v, key| v.get(key))
}

#[test]
fn every_parameter_is_in_the_readme() {
    let text = readme();
    let table = defaults();
    for section in ["track", "vehicle", "contact", "solver"] {
        let keys = table[section].as_table().expect("a section");
        for key in keys.keys() {
            let name = format!("`{section}.{key}`");
            assert!(text.contains(&name), "README does not list {name}");
        }
    }
}

#[test]
fn numeric_defaults_in_the_readme_are_the_code_defaults() {
    let table = defaults();
    let mut checked = 0;
    let text = readme();
    let parameters = &text[..text.find("## The FMU").expect("FMU section")];
    for (name, default) in parameter_rows(parameters) {
        if !name.contains(".") {
            continue; // speed and observation_point are stated with their units
        }
        let Some(value) = lookup(&table, &name) else { continue };
        let code = match value {
            toml::Value::Float(f) => *f,
            toml::Value::Integer(i) => *i as f64,
            toml::Value::String(s) => {
                assert_eq!(&default, s, "{name}");
                checked += 1;
                continue;
            }
            _ => continue,
        };
        let stated: f64 = default.parse().unwrap_or_else(|_| panic!("{name}: README default {default:?} is not a number"));
        assert!((stated - code).abs() <= 1e-12 * code.abs(), "{name}: README says {stated}, code has {code}");
        checked += 1;
    }
    assert!(checked >= 35, "only {checked} defaults checked");
}

#[test]
fn the_readme_variable_list_is_the_variable_table() {
    let text = readme();
    let begin = "<!-- fmi-variables:begin -->\n";
    let start = text.find(begin).expect("begin marker") + begin.len();
    let end = text.find("<!-- fmi-variables:end -->").expect("end marker");
    assert_eq!(
        &text[start..end],
        wheeltrack::fmi2::package::variable_list_markdown(),
        "README variable list is stale: paste `target/release/wheeltrack describe --fmi-variables` between the markers"
    );
}

/// What `./scripts/run-all-scenarios.sh` prints of the summaries: each
/// scenario's heading and its table, without the per-run file lines.
fn study_summaries() -> String {
    let dir = std::env::temp_dir().join(format!("wheeltrack-readme-{}", std::process::id()));
    let mut text = String::new();
    for f in common::shipped_scenarios() {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack"))
            .arg("simulate")
            .arg(&f)
            .arg("--out")
            .arg(&dir)
            .output()
            .expect("run wheeltrack");
        assert!(out.status.success(), "{}: {}", f.display(), String::from_utf8_lossy(&out.stderr));
        for line in String::from_utf8(out.stdout).unwrap().lines() {
            if !(line.is_empty() || line.starts_with("  ")) {
                text.push_str(line);
                text.push('\n');
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    text
}

#[test]
fn the_readme_study_tables_are_what_the_program_prints() {
    let text = readme();
    let begin = "<!-- study-summaries:begin -->\n```\n";
    let start = text.find(begin).expect("begin marker") + begin.len();
    let end = text.find("```\n<!-- study-summaries:end -->").expect("end marker");
    assert_eq!(
        &text[start..end],
        study_summaries(),
        "README study tables are stale: paste the summaries of ./scripts/run-all-scenarios.sh"
    );
}

/// Issue 28: each parameter table row of a switch (an FMI Enumeration)
/// names every item of its enumeration, so the table cannot keep only the
/// paper's demonstrator (moving force and half car) again.
#[test]
fn the_readme_rows_of_the_switches_name_every_item() {
    let text = readme();
    let parameters = &text[..text.find("## The FMU").expect("FMU section")];
    let rows: Vec<&str> = parameters.lines().filter(|l| l.starts_with("| `")).collect();
    let mut checked = 0;
    for v in wheeltrack::fmi2::variables::variables().iter().filter(|v| v.enumeration.is_some()) {
        let Some(row) = rows.iter().find(|r| r.starts_with(&format!("| `{}` |", v.name))) else { continue };
        let meaning = row.split('|').nth(3).unwrap();
        for (item, _, _) in v.enumeration.unwrap().items {
            assert!(meaning.contains(&format!("`{item}`")), "README's {} row lacks `{item}`: {row}", v.name);
        }
        checked += 1;
    }
    assert!(checked >= 3, "{checked} rows checked (vehicle.model, contact.model, solver.method)");
}

/// docs/model.md §2.2/§3.3's train numbers are the program's: neighbouring
/// cars' nearest wheels 4.0 m apart (`d − 2 l_c − 2 l_t`), and the default
/// start with the last wheel two sleeper spacings in (46.2 m for 2 cars,
/// 119.7 m for 5).
#[test]
fn model_md_train_spacing_and_start_are_the_programs() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/model.md")).expect("docs/model.md");
    assert!(!text.contains("4.5 m apart"), "the stale 4.5 m is gone");
    let mut p = Params::default();
    p.vehicle.model = wheeltrack::params::VehicleModel::Train;
    for (cars, start) in [(2, "46.2 m for 2 cars"), (5, "119.7 m for 5")] {
        p.vehicle.cars = cars;
        // Wheel 4 is car 1's last, wheel 5 car 2's first.
        let gap = p.vehicle.wheel_offset(4) - p.vehicle.wheel_offset(3);
        assert!((gap - 4.0).abs() < 1e-12, "{gap}");
        let x = p.vehicle.start_position(&p.track);
        let stated: f64 = start.split(' ').next().unwrap().parse().unwrap();
        assert!((x - stated).abs() < 1e-9, "{cars} cars: start {x} m, model.md says {start}");
        assert!(text.contains(start), "{start}");
    }
    assert!(text.contains("= 4.0 m` apart"));
}
