//! Native reference for the FMU tests: runs the default scenario with
//! `Simulation::step_to(k·interval)` and writes `DIR/default.csv` with the
//! header `time,<output names in all_output_variables() order, no sensors>` (the same columns as the file
//! `wheeltrack simulate scenarios/default.toml --out DIR` writes).
//!
//! Usage: `cargo run --release --example native_csv -- DIR [INTERVAL]`;
//! INTERVAL defaults to the scenario's output step. Values are written with
//! Rust's shortest round-trip formatting, so they read back exactly.

use std::io::Write;
use wheeltrack::scenario::Scenario;
use wheeltrack::outputs::{all_output_variables, MAX_WHEELS};
use wheeltrack::{Driver, Simulation};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = std::path::PathBuf::from(args.next().unwrap_or_else(|| "out".into()));
    let scenario = Scenario::default_scenario();
    let interval: f64 = match args.next() {
        Some(s) => s.parse()?,
        None => scenario.output_step,
    };
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("default.csv");
    let mut out = std::io::BufWriter::new(std::fs::File::create(&path)?);
    // Every wheel's columns (the accelerations too), as the FMU declares them.
    let columns: Vec<_> = all_output_variables(MAX_WHEELS, 0).collect();
    let names: Vec<_> = columns.iter().map(|v| v.name).collect();
    writeln!(out, "time,{}", names.join(","))?;
    let mut sim = Simulation::new(scenario.params.clone())?;
    let n = (scenario.duration / interval).round() as usize;
    for k in 0..=n {
        let t = k as f64 * interval;
        if k > 0 {
            sim.step_to(t)?;
        }
        let o = sim.outputs();
        let row: Vec<String> = columns.iter().map(|v| format!("{}", (v.read)(&o))).collect();
        writeln!(out, "{t},{}", row.join(","))?;
    }
    out.flush()?;
    println!("wrote {} ({} rows)", path.display(), n + 1);
    Ok(())
}
