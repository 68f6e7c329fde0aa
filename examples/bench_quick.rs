fn main() {
    let scale: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let r = wheeltrack::bench::run_all(scale).unwrap();
    println!("{}", wheeltrack::bench::report(&r));
}
