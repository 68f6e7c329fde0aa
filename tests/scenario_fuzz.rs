//! Mutated scenario files (issue 9, "keep it so"): the shipped scenarios with
//! bytes flipped, lines deleted or duplicated, numbers replaced by extreme
//! values (NaN, inf, huge, tiny, negative, huge integers), values of the
//! wrong type, unknown keys and extra tables, arrays where tables belong,
//! table headers turned into arrays of tables (and back), 100 kB values,
//! keys and table names, a UTF-8 byte-order mark, parsed and validated through
//! the library, and every accepted one run for a few milliseconds. Asserted
//! for each: no panic; every error is one line with a non-empty reason after
//! its location that names something, with no number printed in full
//! (at most 25 digits in a row), no huge field echoed whole and no line over
//! 8 kB; a file with a BOM loads as the file without; every accepted scenario
//! gives finite outputs.
//!
//! Seeded and deterministic: 1 500 mutations by default (part of
//! `cargo test --release`); `WHEELTRACK_FUZZ_SCENARIOS=N` runs N, and
//! `WHEELTRACK_FUZZ_SEED=S` another sequence. `-- --nocapture` prints a summary.

mod common;
#[path = "common/rng.rs"]
mod rng;

use rng::Rng;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use wheeltrack::scenario::Scenario;
use wheeltrack::{output_variables, Driver, Error, Simulation};

/// Simulated time of each accepted run, s.
const RUN_TIME: f64 = 2e-3;

/// Values that replace a number (or any value): extreme, non-finite, of the
/// wrong type, and some ordinary ones that keep the file valid.
const REPLACEMENTS: &[&str] = &[
    "1e300", "-1e300", "1e-300", "-1e-300", "nan", "inf", "-inf", "-1", "0", "-0.0", "1", "2", "3.5", "0.5", "1e15",
    "1e-9", "9223372036854775807", "-9223372036854775808", "99999999999999999999", "4294967296", "true", "\"x\"",
    "\"\"", "[]", "{}", "[1, 2]", "1979-05-27", "0x10", "1_000",
];

/// Lines inserted anywhere: unknown keys, known keys with odd values, tables.
const INSERTIONS: &[&str] = &[
    "bogus_key = 1",
    "duration = 0.001",
    "output_step = 1e-9",
    "speed = 0",
    "speed_kmh = 539",
    "[track]\nsleepers = 100",
    "[track]\nsleepers = 1\nmodes = 1",
    "[track]\nsleepers = 3\nmodes = 7",
    "[track]\nmodes = 29",
    "[vehicle]\nmodel = \"moving_force\"",
    "[vehicle]\nmodel = \"rocket\"",
    "[contact]\nmodel = \"hertz\"",
    "[contact]\nsprings = 3\nbedding_half_length = 0.4",
    "[solver]\nmethod = \"rk4\"\nstep = 1e-3",
    "[solver]\nmethod = \"exact_linear\"",
    "[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-3\nposition = 0",
    "[[wheel2.harmonics]]\namplitude = 1e-4\norder = 0",
    "[[variants]]\nlabel = \"x\"",
    "[[variants]]\nlabel = \"...\"",
    "[wheel3]",
    "\0",
    "\r",
    "x = \"\u{1}\"",
    "[",
    "= 1",
    // Arrays where tables belong (issue 26): refused wherever they land.
    "solver = [5e-5]",
    "impacts = [2.5]",
    "contact = []",
    "track = []",
    "track = [1.0, 2.0]",
    "vehicle = [\"moving_force\"]",
    "sensors = [[40.0]]",
    "output = [[\"time\"]]",
    "wheel1 = { profile = [\"w.csv\"] }",
    "plot = { panels = [[\"*\"]] }",
    "[[solver]]\nstep = 1e-4",
    "[track.irregularity]\nspectrum = \"fra\"\nspacing = -5",
    "[track.irregularity]\nspectrum = \"fra\"\nspacing = nan",
];

/// Characters of the huge fields the fuzz writes: none of the shipped
/// scenarios holds a run of them, so a longer run than [`ECHO_CHARS`] in a
/// message is a huge field echoed whole.
const HUGE: char = 'Z';

/// Most characters of user text an error echoes (`wheeltrack::error::ECHO_CHARS`).
const ECHO_CHARS: usize = wheeltrack::error::ECHO_CHARS;

/// A field of `HUGE` characters, 100 kB: a value, a key, a table name.
fn huge_insertions() -> Vec<String> {
    let z = HUGE.to_string().repeat(100_000);
    vec![format!("title = \"{z}\""), format!("{z} = 1"), format!("[{z}]"), format!("name = \"{z}\""), format!("[[variants]]\nlabel = \"{z}\"")]
}

/// One mutation of `text`.
fn mutate(rng: &mut Rng, text: &[u8]) -> Vec<u8> {
    let mut bytes = text.to_vec();
    let lines = |b: &[u8]| -> Vec<Vec<u8>> { b.split(|&c| c == b'\n').map(<[u8]>::to_vec).collect() };
    match rng.below(10) {
        0 => {
            // Flip a byte to anything, including NUL, CR and invalid UTF-8.
            if !bytes.is_empty() {
                let i = rng.below(bytes.len());
                bytes[i] = match rng.below(4) {
                    0 => *rng.pick_ref(&[0u8, b'\r', 0xff, 0x01, b'"', b'[', b'=', b'\n']),
                    _ => rng.next() as u8,
                };
            }
        }
        1 | 2 => {
            // Delete or duplicate a line.
            let mut l = lines(&bytes);
            let i = rng.below(l.len());
            if rng.below(2) == 0 {
                l.remove(i);
            } else {
                let line = l[i].clone();
                l.insert(i, line);
            }
            bytes = l.join(&b'\n');
        }
        3 | 4 => {
            // Replace the value of a `key = value` line.
            let mut l = lines(&bytes);
            let candidates: Vec<usize> = (0..l.len()).filter(|&i| l[i].contains(&b'=') && !l[i].starts_with(b"#")).collect();
            if !candidates.is_empty() {
                let i = *rng.pick_ref(&candidates);
                let eq = l[i].iter().position(|&c| c == b'=').unwrap();
                let mut line = l[i][..=eq].to_vec();
                line.push(b' ');
                line.extend_from_slice(rng.pick_ref(REPLACEMENTS).as_bytes());
                l[i] = line;
            }
            bytes = l.join(&b'\n');
        }
        7 => {
            // A table header made an array of tables (`[solver]` →
            // `[[solver]]`: an array where a table belongs), or the reverse.
            let mut l = lines(&bytes);
            let headers: Vec<usize> = (0..l.len()).filter(|&i| l[i].starts_with(b"[")).collect();
            if !headers.is_empty() {
                let i = *rng.pick_ref(&headers);
                l[i] = match l[i].strip_prefix(b"[[").and_then(|h| h.strip_suffix(b"]]")) {
                    Some(inner) => [b"[", inner, b"]"].concat(),
                    None => [b"[", l[i].as_slice(), b"]"].concat(),
                };
            }
            bytes = l.join(&b'\n');
        }
        8 => {
            // A huge field somewhere, or a huge value for a key.
            let mut l = lines(&bytes);
            let i = rng.below(l.len() + 1);
            l.insert(i, rng.pick_ref(&huge_insertions()).as_bytes().to_vec());
            bytes = l.join(&b'\n');
        }
        9 => {
            // A UTF-8 byte-order mark: read through the file loader, which drops it.
            if !bytes.starts_with(BOM) {
                bytes = [BOM, bytes.as_slice()].concat();
            }
        }
        _ => {
            // Insert a line (or a table) somewhere.
            let mut l = lines(&bytes);
            let i = rng.below(l.len() + 1);
            l.insert(i, rng.pick_ref(INSERTIONS).as_bytes().to_vec());
            bytes = l.join(&b'\n');
        }
    }
    bytes
}

const BOM: &[u8] = b"\xEF\xBB\xBF";

/// The longest run of `c` in `text`.
fn longest_run(text: &str, c: char) -> usize {
    text.split(|d: char| d != c).map(|r| r.chars().count()).max().unwrap_or(0)
}

/// The longest run of digits in `text`.
fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0)
}

/// What is wrong with the message of `e`, if anything: it must be one line,
/// have a reason after its location (`file: line L, column C (in [t]): `)
/// that names something (a word of three letters or more), and print no
/// number in full.
fn message_problem(e: &Error) -> Option<String> {
    let m = e.to_string();
    let reason = match e {
        Error::Scenario { message, .. } => {
            let mut r = message.as_str();
            if let Some(rest) = r.strip_prefix("line ") {
                r = rest.split_once(": ").map_or("", |(_, reason)| reason);
            }
            r.to_string()
        }
        _ => m.clone(),
    };
    let names_something = reason.split(|c: char| !c.is_alphabetic()).any(|w| w.chars().count() >= 3);
    if m.contains('\n') {
        Some(format!("more than one line: {m:?}"))
    } else if reason.trim().is_empty() || !names_something {
        Some(format!("no reason: {m:?}"))
    } else if longest_digit_run(&m) > 25 {
        Some(format!("a number printed in full: {m:?}"))
    } else if longest_run(&m, HUGE) > ECHO_CHARS {
        Some(format!("a huge field echoed whole: {:?}…", m.chars().take(300).collect::<String>()))
    } else if m.len() > 8000 {
        Some(format!("{} bytes: {:?}…", m.len(), m.chars().take(300).collect::<String>()))
    } else {
        None
    }
}

#[derive(Default, Debug)]
struct Tally {
    mutations: usize,
    rejected: usize,
    accepted: usize,
    runs: usize,
    run_errors: usize,
    invalid_utf8: usize,
    with_bom: usize,
    problems: Vec<String>,
}

/// Parses, validates and (if accepted) runs one mutated file.
fn check(bytes: &[u8], scratch: &Path, tally: &mut Tally) {
    let parsed = match std::str::from_utf8(bytes) {
        Ok(text) if !bytes.starts_with(BOM) => Scenario::from_toml_str(text, "mutated.toml"),
        Ok(_) => {
            // A BOM: the loader drops it; the rest reads as it would alone.
            std::fs::write(scratch, bytes).unwrap();
            let loaded = Scenario::load(scratch);
            let alone = Scenario::from_toml_str(std::str::from_utf8(&bytes[BOM.len()..]).unwrap(), &scratch.display().to_string());
            if loaded.as_ref().ok() != alone.as_ref().ok() || loaded.is_ok() != alone.is_ok() {
                tally.problems.push(format!("with a BOM {:?}, without {:?}", loaded.as_ref().err(), alone.as_ref().err()));
            }
            tally.with_bom += 1;
            loaded
        }
        Err(_) => {
            tally.invalid_utf8 += 1;
            std::fs::write(scratch, bytes).unwrap();
            Scenario::load(scratch)
        }
    };
    let scenario = match parsed {
        Ok(s) => s,
        Err(e) => {
            tally.rejected += 1;
            if let Some(p) = message_problem(&e) {
                tally.problems.push(p);
            }
            return;
        }
    };
    tally.accepted += 1;
    for run in scenario.runs() {
        tally.runs += 1;
        let wheels = run.params.vehicle.wheel_count();
        let mut non_finite = None;
        let result = Simulation::new(run.params.clone()).and_then(|mut sim| {
            let end = run.duration.min(RUN_TIME);
            for k in 0..=4 {
                sim.step_to(end * k as f64 / 4.0)?;
                let o = sim.outputs();
                if let Some(v) = output_variables().filter(|v| v.wheel <= wheels).find(|v| !(v.read)(&o).is_finite()) {
                    non_finite = Some(format!("{} = {} at t = {} in an accepted run", v.name, (v.read)(&o), sim.time()));
                    break;
                }
            }
            Ok(())
        });
        tally.problems.extend(non_finite);
        if let Err(e) = result {
            tally.run_errors += 1;
            if let Some(p) = message_problem(&e) {
                tally.problems.push(p);
            }
        }
    }
}

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

#[test]
fn mutated_scenario_files_never_panic_and_always_explain() {
    let count = env_number("WHEELTRACK_FUZZ_SCENARIOS", 1500) as usize;
    let seed = env_number("WHEELTRACK_FUZZ_SEED", 9);
    let files = common::shipped_scenarios();
    let corpus: Vec<Vec<u8>> = files.iter().map(|f| std::fs::read(f).unwrap()).collect();
    assert!(corpus.len() >= 8, "the shipped scenarios");
    let scratch = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("scenario-fuzz-{}.toml", std::process::id()));
    let mut rng = Rng(seed);
    let mut tally = Tally::default();
    let started = std::time::Instant::now();
    for i in 0..count {
        let mut bytes = rng.pick_ref(&corpus).clone();
        for _ in 0..=rng.below(3) {
            bytes = mutate(&mut rng, &bytes);
        }
        tally.mutations += 1;
        let before = tally.problems.len();
        if catch_unwind(AssertUnwindSafe(|| check(&bytes, &scratch, &mut tally))).is_err() {
            tally.problems.push("panicked".to_string());
        }
        for p in &mut tally.problems[before..] {
            *p = format!("mutation {i} (seed {seed}): {p}\n--- file ---\n{}\n---", String::from_utf8_lossy(&bytes).escape_debug());
        }
    }
    let _ = std::fs::remove_file(&scratch);
    eprintln!(
        "scenario fuzz: {} mutations (seed {seed}) in {:.2?}: {} rejected, {} accepted ({} runs of {RUN_TIME} s, {} stopped with an error), {} not UTF-8; {} problems",
        tally.mutations,
        started.elapsed(),
        tally.rejected,
        tally.accepted,
        tally.runs,
        tally.run_errors,
        tally.invalid_utf8,
        tally.problems.len()
    );
    eprintln!("  {} with a byte-order mark", tally.with_bom
    );
    assert!(tally.problems.is_empty(), "{} problems, the first:\n{}", tally.problems.len(), tally.problems[..tally.problems.len().min(3)].join("\n"));
    assert!(tally.accepted > count / 20 && tally.rejected > count / 4, "the mutations reach both sides: {tally:?}");
}

/// Issue 26: every table of every shipped scenario, its header made an
/// array of tables (`[solver]` → `[[solver]]`), is refused naming the key:
/// serde's derived structs took arrays by position.
#[test]
fn every_table_given_as_an_array_is_refused() {
    let mut checked = 0;
    for file in common::shipped_scenarios() {
        let text = std::fs::read_to_string(&file).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            let Some(header) = line.trim().strip_prefix('[').and_then(|h| h.strip_suffix(']')).filter(|h| !h.starts_with('[')) else { continue };
            let mut mutated = lines.clone();
            let array = format!("[[{header}]]");
            mutated[i] = &array;
            let m = match Scenario::from_toml_str(&mutated.join("\n"), "mutated.toml") {
                Ok(_) => panic!("{}: {array} accepted", file.display()),
                Err(e) => e.to_string(),
            };
            let key = header.rsplit('.').next().unwrap();
            assert!(m.contains(&format!("{key}: expected a table, found an array")), "{}: {array}: {m}", file.display());
            checked += 1;
        }
    }
    assert!(checked >= 20, "{checked} tables");
}
