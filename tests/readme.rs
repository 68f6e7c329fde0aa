//! The README and docs/ against the code: the README's shape (issue 30:
//! short, a contents list, the fmpy example early, the two set-up commands
//! verbatim, one timing per command); every parameter of `Params` in
//! docs/scenarios.md's tables with the default the code uses; the generated
//! blocks (README's default summary, docs/fmu.md's FMI variable list,
//! docs/validation.md's study summaries) equal to what the program prints;
//! and every section of docs/model.md that the code cites.

mod common;

use wheeltrack::Params;

fn read(path: &str) -> String {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn readme() -> String {
    read("README.md")
}

/// docs/scenarios.md: every scenario key, its default and range.
fn scenarios_doc() -> String {
    read("docs/scenarios.md")
}

/// The text between `begin` and `end`.
fn block<'a>(text: &'a str, begin: &str, end: &str, what: &str) -> &'a str {
    let start = text.find(begin).unwrap_or_else(|| panic!("{what}: no {begin:?}")) + begin.len();
    let stop = text[start..].find(end).unwrap_or_else(|| panic!("{what}: no {end:?}")) + start;
    &text[start..stop]
}

/// `(name, default)` of the parameter table rows.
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

/// Issue 30: at most 400 lines, a contents list, the sections in the order
/// a new user needs them, the fmpy example within the first 150 lines.
#[test]
fn the_readme_is_short_and_in_order() {
    let text = readme();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines.len() <= 400, "README.md has {} lines (at most 400)", lines.len());
    assert!(text.contains("**Contents:**"), "README has no contents list");
    let fmpy = lines.iter().position(|l| l.contains("<!-- readme-fmpy-example -->")).expect("fmpy example marker");
    assert!(fmpy < 150, "the fmpy example starts at line {} (within the first 150)", fmpy + 1);
    let headings: Vec<&str> = lines.iter().filter(|l| l.starts_with("## ")).copied().collect();
    assert_eq!(
        headings,
        [
            "## Set-up: two commands",
            "## The default result",
            "## Using the FMU",
            "## The command-line tool",
            "## Sweeps",
            "## Where everything else lives"
        ],
        "README sections"
    );
    let using = block(&text, "## Using the FMU\n", "\n## The command-line tool", "Using the FMU");
    let subsections: Vec<&str> = using.lines().filter(|l| l.starts_with("### ")).collect();
    assert_eq!(
        subsections,
        ["### From fmpy", "### Coupling your own vehicle (wheelsets)", "### From C", "### From Rust"],
        "the FMU's subsections"
    );
    let coupling = block(using, "### Coupling your own vehicle (wheelsets)\n", "\n### From C", "coupling");
    assert!(coupling.contains("examples/cosim/README.md") && coupling.contains("docs/fmu.md#coupling"), "{coupling}");
    assert!(read("docs/fmu.md").contains("\n## Coupling\n"), "docs/fmu.md#coupling");
    for doc in ["docs/model.md", "docs/validation.md", "docs/fmu.md", "docs/scenarios.md", "docs/sweeps.md"] {
        assert!(text.contains(&format!("({doc}")), "README does not point to {doc}");
    }
}

/// The two set-up commands exactly as they exist, each with one timing
/// line (written by `scripts/update-readme.py --time`), and `.ci/run` runs
/// the second.
#[test]
fn the_readme_gives_the_two_commands_with_one_timing_each() {
    let text = readme();
    let setup = block(&text, "## Set-up: two commands\n", "\n## ", "set-up");
    let commands = block(setup, "```sh\n", "```", "set-up commands");
    assert_eq!(
        commands,
        "./scripts/run-default.sh     # main job: build, package the FMU, run the default scenario natively and through the FMU\n\
         ./scripts/test.sh            # every test: clippy, cargo test --release, C examples under sanitizers, the C install, fmpy tests\n"
    );
    let timings = block(setup, "<!-- timings:begin -->\n", "<!-- timings:end -->", "timings");
    for command in ["./scripts/run-default.sh", "./scripts/test.sh"] {
        let lines: Vec<&str> = timings.lines().filter(|l| l.starts_with(&format!("- `{command}`: "))).collect();
        assert_eq!(lines.len(), 1, "one timing line for {command}: {timings}");
        assert!(lines[0].contains(" s**") && lines[0].contains("scripts/update-readme.py --time"), "{}", lines[0]);
    }
    assert_eq!(timings.lines().count(), 2, "only the two commands' timings: {timings}");
    assert!(!setup.contains("measured on 20"), "no dated timings outside the generated lines");
    assert!(read(".ci/run").lines().any(|l| l.trim() == "./scripts/test.sh"), ".ci/run runs the README's test command");
}

#[test]
fn every_parameter_has_a_row_in_docs_scenarios() {
    let text = scenarios_doc();
    let table = defaults();
    let rows: Vec<String> = parameter_rows(&text).into_iter().map(|(name, _)| name).collect();
    for section in ["track", "vehicle", "contact", "solver", "impacts"] {
        let keys = table[section].as_table().expect("a section");
        for key in keys.keys() {
            let name = format!("{section}.{key}");
            assert!(rows.contains(&name), "docs/scenarios.md has no table row for `{name}`");
        }
    }
    // The keys whose default is derived (not serialised when absent).
    for name in [
        "track.modes",
        "track.window_sleepers",
        "vehicle.initial_position",
        "contact.hertz_constant",
        "contact.bedding_half_length",
        "contact.bedding_modulus",
    ] {
        assert!(rows.iter().any(|r| r == name), "docs/scenarios.md has no table row for `{name}`");
    }
}

#[test]
fn numeric_defaults_in_docs_scenarios_are_the_code_defaults() {
    let table = defaults();
    let mut checked = 0;
    for (name, default) in parameter_rows(&scenarios_doc()) {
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
        let stated: f64 = default.parse().unwrap_or_else(|_| panic!("{name}: docs/scenarios.md default {default:?} is not a number"));
        assert!((stated - code).abs() <= 1e-12 * code.abs(), "{name}: docs/scenarios.md says {stated}, code has {code}");
        checked += 1;
    }
    assert!(checked >= 45, "only {checked} defaults checked");
}

/// Issue 28: each parameter table row of a switch (an FMI Enumeration)
/// names every item of its enumeration, so the table cannot keep only the
/// paper's demonstrator (moving force and half car) again.
#[test]
fn the_rows_of_the_switches_name_every_item() {
    let text = scenarios_doc();
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("| `")).collect();
    let mut checked = 0;
    for v in wheeltrack::fmi2::variables::variables().iter().filter(|v| v.enumeration.is_some()) {
        let Some(row) = rows.iter().find(|r| r.starts_with(&format!("| `{}` |", v.name))) else { continue };
        let meaning = row.split('|').nth(3).unwrap();
        for (item, _, _) in v.enumeration.unwrap().items {
            assert!(meaning.contains(&format!("`{item}`")), "docs/scenarios.md's {} row lacks `{item}`: {row}", v.name);
        }
        checked += 1;
    }
    assert!(checked >= 5, "{checked} rows checked (vehicle.model, contact.model, solver.method, track.kind, track.window_per)");
}

/// Every shipped scenario file is in docs/scenarios.md's list.
#[test]
fn docs_scenarios_lists_every_shipped_scenario() {
    let text = scenarios_doc();
    for f in common::shipped_scenarios() {
        let name = format!("| `scenarios/{}` |", f.file_name().unwrap().to_string_lossy());
        assert!(text.contains(&name), "docs/scenarios.md does not list {name}");
    }
}

#[test]
fn the_fmu_variable_list_is_the_variable_table() {
    let text = read("docs/fmu.md");
    assert_eq!(
        block(&text, "<!-- fmi-variables:begin -->\n", "<!-- fmi-variables:end -->", "docs/fmu.md"),
        wheeltrack::fmi2::package::variable_list_markdown(),
        "docs/fmu.md's variable list is stale: run `python3 scripts/update-readme.py`"
    );
}

fn simulate(file: &std::path::Path, out: &std::path::Path) -> String {
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack"))
        .arg("simulate")
        .arg(file)
        .arg("--out")
        .arg(out)
        .output()
        .expect("run wheeltrack");
    assert!(run.status.success(), "{}: {}", file.display(), String::from_utf8_lossy(&run.stderr));
    String::from_utf8(run.stdout).unwrap()
}

fn out_dir(what: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("wheeltrack-readme-{what}-{}", std::process::id()))
}

/// What `./scripts/run-all-scenarios.sh` prints of the summaries: each
/// scenario's heading and its table, without the per-run file lines.
fn study_summaries() -> String {
    let dir = out_dir("studies");
    let mut text = String::new();
    for f in common::shipped_scenarios() {
        for line in simulate(&f, &dir).lines() {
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
fn the_study_tables_are_what_the_program_prints() {
    let text = read("docs/validation.md");
    assert_eq!(
        block(&text, "<!-- study-summaries:begin -->\n```\n", "```\n<!-- study-summaries:end -->", "docs/validation.md"),
        study_summaries(),
        "docs/validation.md's study tables are stale: run `python3 scripts/update-readme.py`"
    );
}

/// The README's default result is what `wheeltrack simulate
/// scenarios/default.toml` prints from its first table on, impact list
/// included.
#[test]
fn the_readme_default_result_is_what_the_program_prints() {
    let dir = out_dir("default");
    let printed = simulate(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/default.toml"), &dir);
    let _ = std::fs::remove_dir_all(&dir);
    let first = printed.find("\nrun ").expect("a summary table") + 1;
    let expected: String = printed[first..].lines().filter(|l| !l.is_empty()).map(|l| format!("{l}\n")).collect();
    let text = readme();
    assert_eq!(
        block(&text, "<!-- default-summary:begin -->\n```\n", "```\n<!-- default-summary:end -->", "README"),
        expected,
        "README's default result is stale: run `python3 scripts/update-readme.py`"
    );
}

/// Every section of docs/model.md that the code, the tests and the Python
/// driver cite (`model.md §2.1`, `model.md 8.1`, `model.md §2, §3.1`) is a
/// heading of docs/model.md with that number, and every section of
/// docs/validation.md that model.md cites is one of its headings.
#[test]
fn every_cited_model_md_section_exists() {
    let model = read("docs/model.md");
    let has = |number: &str| {
        model.lines().any(|l| {
            if number.contains('.') {
                l.starts_with(&format!("### {number} "))
            } else {
                l.starts_with(&format!("## {number}. "))
            }
        })
    };
    let mut cited = std::collections::BTreeSet::new();
    let mut files = Vec::new();
    for dir in ["src", "tests", "python"] {
        let mut stack = vec![std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir)];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|x| x == "rs" || x == "py") {
                    files.push(p);
                }
            }
        }
    }
    assert!(files.len() > 50, "{} source files", files.len());
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for line in text.lines() {
            let mut rest = line;
            while let Some(at) = rest.find("model.md") {
                rest = &rest[at + "model.md".len()..];
                // `§2, §3.1, §5` or `8.1`: numbers separated by `, ` or ` and `, each with an optional `§`.
                let mut s = rest.trim_start();
                loop {
                    let t = s.strip_prefix('§').unwrap_or(s).trim_start();
                    let n: String = t.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
                    let n = n.trim_end_matches('.');
                    if n.is_empty() || !n.starts_with(|c: char| c.is_ascii_digit()) {
                        break;
                    }
                    cited.insert((n.to_string(), f.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap().display().to_string()));
                    let after = &t[n.len()..];
                    match after.strip_prefix(", ").or_else(|| after.strip_prefix(" and ")) {
                        Some(next) if next.trim_start().starts_with('§') => s = next,
                        _ => break,
                    }
                }
            }
        }
    }
    assert!(cited.iter().any(|(n, _)| n == "2.1") && cited.iter().any(|(n, _)| n == "8.1"), "{cited:?}");
    for (number, file) in &cited {
        assert!(has(number), "{file} cites model.md §{number}, which docs/model.md has no heading for");
    }
    let validation = read("docs/validation.md");
    let mut rest = model.as_str();
    while let Some(at) = rest.find("validation.md §") {
        rest = &rest[at + "validation.md §".len()..];
        let n: String = rest.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
        let n = n.trim_end_matches('.');
        assert!(validation.lines().any(|l| l.starts_with(&format!("## §{n} "))), "model.md cites validation.md §{n}");
    }
}

/// docs/model.md §2.2/§3.3's train numbers are the program's: neighbouring
/// cars' nearest wheels 4.0 m apart (`d − 2 l_c − 2 l_t`), and the default
/// start with the last wheel two sleeper spacings in (46.2 m for 2 cars,
/// 119.7 m for 5).
#[test]
fn model_md_train_spacing_and_start_are_the_programs() {
    let text = read("docs/model.md");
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

/// A test function found in the sources: where, whether it is ignored
/// (`#[ignore]` among its attributes, `@pytest.mark.skip` above a Python
/// test), and whether its body asserts anything (Rust: an `assert` in it,
/// of its own or a helper's `assert_…`).
struct FoundTest {
    file: String,
    ignored: bool,
    asserts: bool,
}

/// Every `fn NAME(` in tests/ and src/ and every `def NAME(` in
/// tests/python, by name.
fn test_functions() -> std::collections::HashMap<String, Vec<FoundTest>> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut found: std::collections::HashMap<String, Vec<FoundTest>> = Default::default();
    let mut stack = vec![root.join("src"), root.join("tests")];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
                continue;
            }
            let python = p.extension().is_some_and(|x| x == "py");
            if !python && p.extension().is_none_or(|x| x != "rs") {
                continue;
            }
            let text = std::fs::read_to_string(&p).unwrap();
            let lines: Vec<&str> = text.lines().collect();
            for (i, line) in lines.iter().enumerate() {
                let trimmed = line.trim_start();
                let rest = if python { trimmed.strip_prefix("def ") } else { trimmed.strip_prefix("fn ") };
                let Some(name) = rest.and_then(|r| r.split_once('(')).map(|(n, _)| n) else { continue };
                if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                    continue;
                }
                // The attributes, decorators and comments above it.
                let above = lines[..i].iter().rev().map(|l| l.trim_start()).take_while(|l| l.starts_with("#[") || l.starts_with("//") || l.starts_with('@'));
                let ignored = above.clone().any(|l| l.starts_with("#[ignore") || l.starts_with("@pytest.mark.skip"));
                let indent = &line[..line.len() - trimmed.len()];
                let body = lines[i + 1..].iter().take_while(|l| python || **l != format!("{indent}}}"));
                let asserts = python || body.clone().any(|l| l.contains("assert"));
                found.entry(name.to_string()).or_default().push(FoundTest { file: p.strip_prefix(root).unwrap().display().to_string(), ignored, asserts });
            }
        }
    }
    found
}

/// Names of other things that docs/validation.md quotes and that look like
/// test names: libcosimpy's function.
const NOT_TESTS: [&str; 1] = ["from_ssp_file"];

/// The test names a table row gives (backticked identifiers of at least
/// three words, `v4_bedding_modulus_default_is_the_hertz_calibration`),
/// and its study commands (`cargo test --release --test FILE -- --ignored
/// … FILTER`) as (FILE, FILTER).
fn named_tests(row: &str) -> (Vec<String>, Vec<(String, String)>) {
    let (mut names, mut commands) = (Vec::new(), Vec::new());
    for (k, quoted) in row.split('`').enumerate() {
        if k % 2 == 0 {
            continue;
        }
        if quoted.starts_with("cargo test") && quoted.contains("--ignored") {
            let words: Vec<&str> = quoted.split_whitespace().collect();
            let file = words.iter().position(|w| *w == "--test").map(|i| words[i + 1].to_string()).unwrap_or_default();
            commands.push((file, words.last().unwrap().to_string()));
        } else if !NOT_TESTS.contains(&quoted) && quoted.split('_').count() >= 3 && quoted.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_') {
            names.push(quoted.to_string());
        }
    }
    (names, commands)
}

/// What is wrong with the tests `text`'s table rows name: a test that
/// does not exist, or is ignored or asserts nothing where the row does not
/// say it is a study, or a study's command that runs no ignored test.
fn table_test_problems(text: &str, tests: &std::collections::HashMap<String, Vec<FoundTest>>) -> Vec<String> {
    let mut problems = Vec::new();
    for row in text.lines().filter(|l| l.starts_with('|') && !l.starts_with("|---") && !l.starts_with("| ---")) {
        let study = row.contains("study");
        let (names, commands) = named_tests(row);
        for name in names {
            match tests.get(&name) {
                None => problems.push(format!("{name}: no such test (row {row:?})")),
                Some(found) if !study => {
                    for f in found.iter().filter(|f| f.ignored || !f.asserts) {
                        let what = if f.ignored { "ignored" } else { "asserts nothing" };
                        problems.push(format!("{name} ({}) is {what}, but the row does not call it a study: {row:?}", f.file));
                    }
                }
                Some(_) => {}
            }
        }
        for (file, filter) in commands {
            let runs = tests.iter().any(|(name, found)| name.contains(&filter) && found.iter().any(|f| f.ignored && f.file == format!("tests/{file}.rs")));
            if !runs {
                problems.push(format!("`--test {file} -- --ignored {filter}` runs no ignored test of tests/{file}.rs: {row:?}"));
            }
        }
    }
    problems
}

/// Issue 34: docs/validation.md's tables (its figures and the tests behind
/// them, and the list "Figures and their bounds") name tests that exist; a
/// figure stated as tested rests on a test that runs in the test command
/// (not ignored) and asserts; a study's command runs an ignored test. Shown
/// to find each kind of problem on rows made up for it.
#[test]
fn the_tests_docs_validation_names_exist_and_run() {
    let tests = test_functions();
    assert!(tests.len() > 300 && tests["the_readme_is_short_and_in_order"].len() == 1, "{} functions found", tests.len());
    let made_up = "| a figure | 1 % | `no_such_test_anywhere` |\n\
                   | a figure | 2 % | `where_the_flat_strikes` |\n\
                   | a figure | 3 % | study: `cargo test --release --test moving_track -- --ignored --nocapture no_such_study` |\n\
                   | a figure | 4 % | study: `cargo test --release --test moving_track -- --ignored --nocapture where_the_flat` |\n";
    let found = table_test_problems(made_up, &tests);
    assert_eq!(found.len(), 3, "{found:#?}");
    assert!(found[0].contains("no such test") && found[1].contains("is ignored") && found[2].contains("no_such_study"), "{found:#?}");
    let validation = read("docs/validation.md");
    let ledger = &validation[validation.find("## Figures and their bounds").expect("docs/validation.md: the list of figures")..];
    let listed: usize = ledger.lines().filter(|l| l.starts_with('|')).map(|l| named_tests(l).0.len()).sum();
    assert!(listed > 20, "the list names {listed} tests");
    let problems = table_test_problems(&validation, &tests);
    assert!(problems.is_empty(), "docs/validation.md:\n  {}", problems.join("\n  "));
}

/// Issue 34: the hand-written table of the paper's cases in
/// docs/validation.md ("The study cases and every shipped scenario") holds
/// the figures of the generated study tables below it, which
/// `the_study_tables_are_what_the_program_prints` keeps equal to what the
/// program prints: every peak F/Pw (four decimals) and every time without
/// contact (ms, two decimals) of a case row is one of the generated block's.
#[test]
fn the_table_of_the_papers_cases_quotes_the_generated_study_tables() {
    let text = read("docs/validation.md");
    let generated = block(&text, "<!-- study-summaries:begin -->\n```\n", "```\n<!-- study-summaries:end -->", "docs/validation.md");
    // The generated numbers with their decimals.
    let printed: Vec<(f64, usize)> = generated
        .split_whitespace()
        .filter_map(|t| Some((t.parse::<f64>().ok()?, t.split_once('.')?.1.len())))
        .collect();
    // A figure of `decimals` decimals is a printed number of as many or more, rounded.
    let quotes = |figure: &str, decimals: usize| {
        let x: f64 = figure.parse().unwrap();
        printed.iter().any(|&(p, d)| d >= decimals && (p - x).abs() <= 0.5 * 10f64.powi(-(decimals as i32)) + 1e-12)
    };
    let table = block(&text, "| case | variant | peak F/Pw |", "\n\n", "docs/validation.md's table of the cases");
    let mut checked = 0;
    for row in table.lines().filter(|l| l.starts_with("| ") && !l.starts_with("|---")) {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        // | case | variant | peak F/Pw | contact losses | time without contact (ms) |
        for (cell, decimals) in [(cells[3], 4), (cells[5], 2)] {
            for figure in cell.split(" / ").map(str::trim).filter(|f| f.split_once('.').is_some_and(|(_, d)| d.len() == decimals)) {
                assert!(quotes(figure, decimals), "docs/validation.md's case table: {figure} is in no generated study table (row {row:?})");
                checked += 1;
            }
        }
    }
    // 5 + 5 + 1 + 1 + 3 + 2 + 1 + 1 + 4 peaks, and the nonzero times.
    assert!(checked >= 30, "{checked} figures checked");
}
