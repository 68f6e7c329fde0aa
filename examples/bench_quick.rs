//! Quick benchmark: `cargo run --release --example bench_quick -- [scale]`
//! runs the in-process cases R1–R4 of `wheeltrack::bench` with their
//! simulated durations multiplied by `scale` (default 1) and prints the
//! Markdown table.

fn main() {
    let scale = std::env::args().nth(1).and_then(|a| a.parse::<f64>().ok()).unwrap_or(1.0);
    match wheeltrack::bench::run_all(scale) {
        Ok(results) => print!("{}", wheeltrack::bench::report(&results)),
        Err(e) => {
            eprintln!("bench failed: {e}");
            std::process::exit(1);
        }
    }
}
