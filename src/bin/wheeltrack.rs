//! The `wheeltrack` command-line tool: studies (CSV + SVG), FMU packaging,
//! benchmark and variable listing.

use clap::{Parser, Subcommand};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};
use wheeltrack::scenario::Scenario;

#[derive(Parser)]
#[command(name = "wheeltrack", version, about = "Railway wheel-rail-track vertical dynamics with out-of-round wheels")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Package the FMI 2.0 (or, with --fmi 3, the FMI 3.0) Co-Simulation FMU.
    Fmu {
        /// Where to write the FMU [default: fmu/WheelTrack.fmu, with --fmi 3 fmu/WheelTrack-fmi3.fmu].
        #[arg(long)]
        out: Option<PathBuf>,
        /// The FMI version: 2 (FMI 2.0) or 3 (FMI 3.0, per-wheel variables as arrays); same library, same model.
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        fmi: u8,
        /// The built shared library (default: libwheeltrack.so next to this executable).
        #[arg(long)]
        library: Option<PathBuf>,
        /// A file to ship in the FMU's resources/ folder (repeatable), e.g. a
        /// measured profile that wheel[i].profile_file or
        /// track.irregularity_file names relative to it.
        #[arg(long = "resource", value_name = "FILE")]
        resources: Vec<PathBuf>,
    },
    /// Run a scenario file: every variant (or the base case) as CSV time
    /// histories, one SVG figure of all runs, and a summary table.
    ///
    /// Writes OUT/<name>.csv for a scenario without variants, else
    /// OUT/<name>-<variant>.csv per variant, and OUT/<name>.svg. These files
    /// of an earlier run are removed first; nothing is left of them in OUT
    /// when a run fails or is interrupted (SIGINT, SIGTERM: exit status
    /// 130, 143).
    Simulate {
        /// The scenario file (TOML), e.g. scenarios/default.toml.
        scenario: PathBuf,
        /// Output directory (created if missing).
        #[arg(long)]
        out: PathBuf,
        /// A second header row of units in every CSV (`s,N,-,0/1,…`; `-`
        /// dimensionless, `0/1` Boolean), e.g. for pandas:
        /// `pd.read_csv(f, header=[0, 1])` (columns are (name, unit) pairs).
        /// Without it the files have one header row, as before.
        #[arg(long)]
        units: bool,
        /// No progress lines (printed every 5 s, or every
        /// $WHEELTRACK_PROGRESS_INTERVAL seconds, when standard output is
        /// not a terminal: CI logs, notebooks, pipes).
        #[arg(long)]
        quiet: bool,
    },
    /// Run a parameter sweep (sweeps/*.toml): every point of its grid or
    /// random sample in parallel, one row per point in OUT/<name>.csv and the
    /// figure OUT/<name>.svg.
    ///
    /// The table does not depend on --jobs (bit for bit). A point that fails
    /// is a row with status "failed" and its error, and the sweep goes on.
    /// Exit status: 0 when every point ran; 100 + the number of failed points
    /// (at most 200) when some failed (the table is complete); 1 when the
    /// sweep could not run (a bad file or axis: nothing is run nor written);
    /// 130/143 when interrupted (no table is left).
    Sweep {
        /// The sweep file (TOML), e.g. sweeps/speed_depth.toml.
        sweep: PathBuf,
        /// Output directory (created if missing).
        #[arg(long, required_unless_present = "print_points")]
        out: Option<PathBuf>,
        /// Worker threads (default: every core).
        #[arg(long)]
        jobs: Option<usize>,
        /// Also write each point's time history, OUT/<name>-histories/point-<i>.csv.
        #[arg(long)]
        keep_histories: bool,
        /// Print the points as FMU start values (JSON, for python -m wheeltrack_sweep) and exit.
        #[arg(long, hide = true)]
        print_points: bool,
        /// No progress lines (printed every 5 s, or every
        /// $WHEELTRACK_PROGRESS_INTERVAL seconds, when standard output is
        /// not a terminal: CI logs, notebooks, pipes).
        #[arg(long)]
        quiet: bool,
    },
    /// List the output variables (name, unit, description) and print the
    /// default parameters as a scenario file.
    Describe {
        /// Print instead the FMU's variable table as Markdown (the README's list).
        #[arg(long)]
        fmi_variables: bool,
    },
    /// Print and plot the spectrum of a measured wheel or rail profile: for
    /// a wheel (header `angle_deg` and `deficit_m`/`_mm` or
    /// `deviation_m`/`_mm`) amplitude and phase per order and the level in
    /// dB re 1 µm per 1/3-octave wavelength band; for a rail (`position_m`
    /// and `dip_m`/`_mm` or `height_m`/`_mm`) the band levels. Writes the
    /// figure to --svg (default: FILE's name with the extension .svg in the
    /// current directory, not beside FILE: profiles/x.csv gives ./x.svg). When the
    /// reader of standard output goes away (`| head -3`) it stops quietly
    /// with exit status 141 (128 + SIGPIPE, as a shell reports a tool its
    /// pipe ended); the figure is written whole before any text.
    Profile {
        /// The profile file (CSV).
        file: PathBuf,
        /// Wheel radius R, m, for the wavelengths 2πR/f of a wheel's orders.
        #[arg(long, default_value_t = 0.46)]
        radius: f64,
        /// Orders printed and drawn (1..=N).
        #[arg(long, default_value_t = 30)]
        orders: usize,
        /// Print instead only the first K orders as [[wheel1.harmonics]]
        /// tables (a wheel), for a scenario file; no figure.
        #[arg(long, value_name = "K")]
        harmonics: Option<usize>,
        /// Where to write the SVG figure (default: ./<FILE's stem>.svg).
        #[arg(long)]
        svg: Option<PathBuf>,
    },
    /// The track's receptance (rail displacement per unit force, magnitude
    /// and phase) above a sleeper, at mid-span and from the sleeper to a
    /// point further on, in the frequency domain from the linear track (no
    /// vehicle): OUT/receptance.csv (`frequency_hz`, then
    /// `sleeper_magnitude_m_per_n`, `sleeper_phase_deg`, `midspan_…`,
    /// `transfer_…`) and OUT/receptance.svg, the resonances marked and
    /// printed. The track is a finite one of --sleepers sleepers with the
    /// properties of FILE's [track] (default: the default track), the points
    /// at its middle.
    Receptance {
        /// A scenario file whose [track] is the track (default: the default track).
        file: Option<PathBuf>,
        /// Output directory (created if missing).
        #[arg(long)]
        out: PathBuf,
        /// Sleepers of the finite track, 10..=200.
        #[arg(long, default_value_t = wheeltrack::receptance::DEFAULT_SLEEPERS)]
        sleepers: usize,
        /// Distance from the sleeper to the transfer point, m (default: 3 sleeper spacings).
        #[arg(long)]
        distance: Option<f64>,
        /// Lowest frequency, Hz.
        #[arg(long, default_value_t = 10.0)]
        from: f64,
        /// Highest frequency, Hz (at most 20 000).
        #[arg(long, default_value_t = 5000.0)]
        to: f64,
        /// Frequencies on the logarithmic grid, 2..=5000.
        #[arg(long, default_value_t = 200)]
        points: usize,
    },
    /// Run the benchmark reference cases R1–R4 and R6 in this process and print,
    /// per case, the real-time factor, right-hand-side evaluations per second
    /// and peak memory (R5, the FMU under fmpy: scripts/bench_fmu.py), then
    /// the start-up time of the default and the largest tracks (S1–S4).
    Bench {
        /// Fraction of each case's full simulated duration to run, in [0.001, 10].
        #[arg(long, default_value_t = 1.0)]
        scale: f64,
    },
}

/// Exit status when the reader of standard output has gone (`| head`):
/// 128 + SIGPIPE, as a shell reports a tool its pipe ended.
const READER_GONE_STATUS: i32 = 141;

/// `say_part!` for every command: a reader that has gone (EPIPE, `| head -3`)
/// ends the program quietly with [`READER_GONE_STATUS`] instead of the
/// panic `say_part!` would make. Every command writes its files whole before
/// it prints about them, so nothing is left half written.
fn emit(text: std::fmt::Arguments) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_fmt(text).and_then(|()| out.flush()) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(READER_GONE_STATUS),
        Err(e) => {
            eprintln!("error: standard output: {e}");
            std::process::exit(1);
        }
    }
}

/// `say_part!` through [`emit`].
macro_rules! say_part {
    ($($arg:tt)*) => { emit(format_args!($($arg)*)) };
}

/// `say!` through [`emit`].
macro_rules! say {
    () => { emit(format_args!("\n")) };
    ($($arg:tt)*) => { emit(format_args!("{}\n", format_args!($($arg)*))) };
}

/// `wheeltrack profile`: everything is computed before anything is
/// written, and the figure is written whole (a temporary file renamed), so a
/// bad file leaves no partial output.
fn receptance(file: Option<&Path>, out: &Path, sleepers: usize, distance: Option<f64>, (from, to, points): (f64, f64, usize)) -> wheeltrack::Result<()> {
    use wheeltrack::params::RailBeam;
    use wheeltrack::receptance::{pinned_pinned_euler_bernoulli, pinned_pinned_timoshenko, receptance, ReceptanceSpec};
    let (params, source) = match file {
        Some(f) => (wheeltrack::scenario::Scenario::load(f)?.params, f.display().to_string()),
        None => (wheeltrack::Params::default(), "the default track".to_string()),
    };
    if !(from.is_finite() && from > 0.0) {
        return Err(wheeltrack::Error::invalid("--from", from, "> 0 Hz"));
    }
    if !(to.is_finite() && to > from && to <= 20e3) {
        return Err(wheeltrack::Error::invalid("--to", to, &format!("in ({from}, 20000] Hz (above --from)")));
    }
    if !(2..=5000).contains(&points) {
        return Err(wheeltrack::Error::invalid("--points", points, "an integer in 2..=5000"));
    }
    let spacing = params.track.sleeper_spacing;
    let spec = ReceptanceSpec {
        sleepers,
        distance: distance.unwrap_or(3.0 * spacing),
        frequencies: ReceptanceSpec::log_grid(from, to, points),
    };
    let r = receptance(&params, &spec)?;
    std::fs::create_dir_all(out).map_err(|e| wheeltrack::Error::Io(format!("{}: {e}", out.display())))?;
    let title = format!("receptance of {source} ({sleepers} sleepers, {spacing} m apart)");
    let files = [
        (out.join("receptance.csv"), wheeltrack::report::receptance::csv_text(&r)),
        (out.join("receptance.svg"), wheeltrack::report::receptance::svg(&r, &title)?),
    ];
    for (path, text) in &files {
        std::fs::write(path, text).map_err(|e| wheeltrack::Error::Io(format!("{}: {e}", path.display())))?;
    }
    say!("{title}");
    for x in &r.resonances {
        say!(
            "  {:<20} {:8.1} Hz  |H| = {:.3e} m/N  (kinetic energy: rail {:.0} %, sleepers {:.0} %, ballast {:.0} %)",
            x.kind,
            x.frequency,
            x.magnitude,
            100.0 * x.energy[0],
            100.0 * x.energy[1],
            100.0 * x.energy[2]
        );
    }
    // The same track's pinned–pinned resonance with the other beam, on a
    // coarse grid about it (the golden section refines it): both beams'
    // figures side by side, as measured receptances are compared with them.
    let mut other = params.clone();
    other.track.rail_beam = match params.track.rail_beam {
        RailBeam::EulerBernoulli => RailBeam::Timoshenko,
        RailBeam::Timoshenko => RailBeam::EulerBernoulli,
    };
    let coarse = ReceptanceSpec { frequencies: ReceptanceSpec::log_grid(300.0, 3000.0, 40), ..spec };
    let other_pinned = receptance(&other, &coarse)?.resonances.into_iter().find(|x| x.kind == "pinned-pinned");
    if let Some(x) = other_pinned {
        say!("  pinned-pinned with the {} rail instead: {:8.1} Hz", other.track.rail_beam.name(), x.frequency);
    }
    say!(
        "  free pinned-pinned span between rigid supports, closed form: Euler-Bernoulli {:.1} Hz, Timoshenko {:.1} Hz (this track's rail: {})",
        pinned_pinned_euler_bernoulli(&params),
        pinned_pinned_timoshenko(&params),
        params.track.rail_beam.name()
    );
    for (path, _) in &files {
        say!("wrote {}", path.display());
    }
    Ok(())
}

fn profile(file: &Path, radius: f64, orders: usize, harmonics: Option<usize>, svg: Option<PathBuf>) -> wheeltrack::Result<()> {
    use wheeltrack::report::spectrum::{harmonics_toml, report_svg, report_text, MeasuredProfile};
    if !(radius.is_finite() && radius > 0.0 && radius <= 10.0) {
        return Err(wheeltrack::Error::invalid("--radius", radius, "in (0, 10] m"));
    }
    let source = file.display().to_string();
    let measured = MeasuredProfile::read(file)?;
    if let Some(k) = harmonics {
        let MeasuredProfile::Wheel(_, spectrum) = &measured else {
            return Err(wheeltrack::Error::invalid("--harmonics", k, "a wheel profile (the file is a rail profile)"));
        };
        say_part!("{}", harmonics_toml(spectrum, k, &source));
        return Ok(());
    }
    let text = report_text(&measured, &source, radius, orders);
    let figure = report_svg(&measured, &source, radius, orders)?;
    // In the working directory, not beside the input: a profile shipped in
    // the source tree (profiles/) must not get a generated file next to it.
    let svg = svg.unwrap_or_else(|| PathBuf::from(file.file_name().unwrap_or(file.as_os_str())).with_extension("svg"));
    let temporary = svg.with_extension(format!("svg.tmp{}", std::process::id()));
    std::fs::write(&temporary, figure).and_then(|()| std::fs::rename(&temporary, &svg)).map_err(|e| {
        let _ = std::fs::remove_file(&temporary);
        wheeltrack::Error::Io(format!("{}: {e}", svg.display()))
    })?;
    say!("{text}\nwrote {}", svg.display());
    Ok(())
}

fn library_next_to_exe() -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_else(|_| PathBuf::from("wheeltrack"));
    exe.parent().map(|d| d.join("libwheeltrack.so")).unwrap_or_else(|| PathBuf::from("libwheeltrack.so"))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Fmu { out, fmi, library, resources } => {
            let library = library.unwrap_or_else(library_next_to_exe);
            let out = out.unwrap_or_else(|| PathBuf::from(if fmi == 3 { "fmu/WheelTrack-fmi3.fmu" } else { "fmu/WheelTrack.fmu" }));
            let written = if fmi == 3 {
                wheeltrack::fmi3::package::write_fmu3(&out, &library, &resources)
            } else {
                wheeltrack::fmi2::package::write_fmu_with_resources(&out, &library, &resources)
            };
            written.map(|()| say!("wrote {}", out.display()))
        }
        Command::Simulate { scenario, out, units, quiet } => simulate(&scenario, &out, units, quiet),
        Command::Describe { fmi_variables } => {
            if fmi_variables {
                say_part!("{}", wheeltrack::fmi2::package::variable_list_markdown());
            } else {
                describe();
            }
            Ok(())
        }
        Command::Bench { scale } => bench(scale),
        Command::Sweep { sweep: file, out, jobs, keep_histories, print_points, quiet } => {
            return match sweep(&file, out.as_deref(), jobs, keep_histories, print_points, quiet) {
                Ok(code) => code,
                Err(e) => {
                    eprintln!("error: {e}");
                    match e {
                        wheeltrack::Error::Interrupted { .. } => ExitCode::from(128 + stop::signal() as u8),
                        _ => ExitCode::FAILURE,
                    }
                }
            };
        }
        Command::Profile { file, radius, orders, harmonics, svg } => profile(&file, radius, orders, harmonics, svg),
        Command::Receptance { file, out, sleepers, distance, from, to, points } => {
            receptance(file.as_deref(), &out, sleepers, distance, (from, to, points))
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            match e {
                // 128 + the signal, as a shell reports a process it ended: 130 SIGINT, 143 SIGTERM.
                wheeltrack::Error::Interrupted { .. } => ExitCode::from(128 + stop::signal() as u8),
                _ => ExitCode::FAILURE,
            }
        }
    }
}

/// Stopping a study on SIGINT (Ctrl-C) or SIGTERM (`kill`, a timeout): the
/// handler only records the signal; the study checks it after every output
/// row and returns [`wheeltrack::Error::Interrupted`], which removes its
/// temporary files (`.NAME.csv.tmpPID`) and exits with 128 + the signal.
/// The handler is reset when it runs (`SA_RESETHAND`), so a second signal
/// ends the process at once. libc (already a dependency for the FMI types)
/// rather than a crate like `ctrlc`: the exit status needs the signal's number.
#[cfg(unix)]
mod stop {
    use std::sync::atomic::{AtomicI32, Ordering};

    /// The signal received, 0 for none.
    static SIGNAL: AtomicI32 = AtomicI32::new(0);

    extern "C" fn record(signal: libc::c_int) {
        // A lock-free atomic store is async-signal-safe.
        SIGNAL.store(signal, Ordering::SeqCst);
    }

    /// Installs the handler for SIGINT and SIGTERM.
    pub fn install() {
        for signal in [libc::SIGINT, libc::SIGTERM] {
            // SAFETY: `action` is zero-initialised (a valid `sigaction`: no
            // flags, empty mask) before its fields are set; `record` is an
            // `extern "C" fn(c_int)` that only stores to an atomic, which is
            // async-signal-safe; the old action is not asked for (NULL).
            unsafe {
                let mut action: libc::sigaction = std::mem::zeroed();
                action.sa_sigaction = record as extern "C" fn(libc::c_int) as libc::sighandler_t;
                action.sa_flags = libc::SA_RESETHAND | libc::SA_RESTART;
                libc::sigemptyset(&mut action.sa_mask);
                libc::sigaction(signal, &action, std::ptr::null_mut());
            }
        }
    }

    /// The signal received, 0 for none.
    pub fn signal() -> i32 {
        SIGNAL.load(Ordering::SeqCst)
    }

    /// An [`wheeltrack::Error::Interrupted`] once a signal was received.
    pub fn check() -> wheeltrack::Result<()> {
        let name = match signal() {
            0 => return Ok(()),
            libc::SIGINT => "SIGINT (Ctrl-C)",
            libc::SIGTERM => "SIGTERM",
            _ => "a signal",
        };
        Err(wheeltrack::Error::Interrupted { signal: name.to_string() })
    }
}

fn bench(scale: f64) -> wheeltrack::Result<()> {
    // Below 1e-3 the long-run memory case is shorter than its output step
    // and failed at the end, after printing nonsense figures (issue 34).
    if !(scale.is_finite() && (1e-3..=10.0).contains(&scale)) {
        return Err(wheeltrack::Error::invalid("--scale", scale, "in [0.001, 10]"));
    }
    let results = wheeltrack::bench::run_all(scale)?;
    say_part!("{}", wheeltrack::bench::report(&results));
    say_part!("{}", wheeltrack::bench::alternating_report(&wheeltrack::bench::r1_r6_alternating(scale)?, scale));
    say_part!("{}", wheeltrack::bench::late_report(&wheeltrack::bench::r6_late_alternating(scale)?, scale));
    let this = std::env::current_exe().map_err(|e| wheeltrack::Error::Io(format!("the path of this executable, for the memory runs: {e}")))?;
    say_part!("{}", wheeltrack::bench::memory_report(wheeltrack::bench::long_run_memory(&this, scale)?, scale));
    let start_up = wheeltrack::bench::start_up()?;
    say_part!("\nStart-up (Simulation::new: validation, build, static equilibrium; fastest of {}):\n\n{}", wheeltrack::bench::REPEATS, wheeltrack::bench::start_up_report(&start_up));
    Ok(())
}

/// A progress bar that appears only when stdout is a terminal and the study
/// has already taken more than a second: rows written (and percent), the run
/// under way and its distance travelled, and the estimated time left. The
/// bar is kept hidden from the first row on, so that its elapsed time and
/// its rate estimate (the ETA) cover the whole study, not just the part
/// after it appeared.
struct Progress {
    start: Instant,
    terminal: bool,
    /// Off a terminal: a line every few seconds instead of the bar.
    lines: ProgressLines,
    bar: Option<indicatif::ProgressBar>,
    /// Whether the bar is drawn yet.
    visible: bool,
    /// When the distance shown was last updated.
    shown: Instant,
}

/// How often the distance shown is updated (the bar redraws at 20 Hz).
const MESSAGE_INTERVAL: Duration = Duration::from_millis(100);

impl Progress {
    fn new(lines: ProgressLines) -> Self {
        let now = Instant::now();
        Progress { start: now, terminal: std::io::stdout().is_terminal(), lines, bar: None, visible: false, shown: now }
    }

    fn update(&mut self, at: &wheeltrack::report::StudyProgress) {
        if !self.terminal {
            self.lines.tick(|| {
                let percent = 100.0 * at.rows_done as f64 / at.rows_total.max(1) as f64;
                format!("{} of {} rows ({percent:.0} %), {}", at.rows_done, at.rows_total, distance_message(at))
            });
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let bar = indicatif::ProgressBar::with_draw_target(Some(at.rows_total), indicatif::ProgressDrawTarget::hidden());
            // The bar takes the width the rest of the line leaves.
            if let Ok(style) =
                indicatif::ProgressStyle::with_template("{elapsed_precise} [{wide_bar}] {percent:>3}% of {human_len} rows, {msg}, eta {eta}")
            {
                bar.set_style(style.progress_chars("=> "));
            }
            bar
        });
        if !self.visible && self.start.elapsed() > Duration::from_secs(1) && at.rows_done < at.rows_total {
            self.visible = true;
            self.shown = self.start;
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
        if self.visible && self.shown.elapsed() >= MESSAGE_INTERVAL {
            self.shown = Instant::now();
            bar.set_message(distance_message(at));
        }
        bar.set_position(at.rows_done);
    }

    fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

/// Progress as a line on standard error every [`PROGRESS_LINE_INTERVAL`]
/// (or [`PROGRESS_INTERVAL_VARIABLE`]) when standard output is not a terminal (CI logs and notebooks show no
/// bar), unless `--quiet`.
struct ProgressLines {
    enabled: bool,
    interval: Duration,
    start: Instant,
    last: std::sync::Mutex<Instant>,
}

/// How often a progress line is printed off a terminal, unless
/// [`PROGRESS_INTERVAL_VARIABLE`] says otherwise.
const PROGRESS_LINE_INTERVAL: Duration = Duration::from_secs(5);

/// The environment variable that sets the progress lines' interval, in
/// seconds (e.g. 60 for a quieter CI log; the tests use 0.2 so that a short
/// run prints several lines).
const PROGRESS_INTERVAL_VARIABLE: &str = "WHEELTRACK_PROGRESS_INTERVAL";

/// The progress lines' interval: [`PROGRESS_INTERVAL_VARIABLE`] if set, else
/// [`PROGRESS_LINE_INTERVAL`]; a value that is not seconds in [0, 86400] is
/// an error rather than ignored (a typo would otherwise go unnoticed).
fn progress_line_interval() -> wheeltrack::Result<Duration> {
    let Some(text) = std::env::var_os(PROGRESS_INTERVAL_VARIABLE) else {
        return Ok(PROGRESS_LINE_INTERVAL);
    };
    let text = text.to_string_lossy();
    match text.trim().parse::<f64>() {
        Ok(s) if s.is_finite() && (0.0..=86_400.0).contains(&s) => Ok(Duration::from_secs_f64(s)),
        _ => Err(wheeltrack::Error::invalid(
            PROGRESS_INTERVAL_VARIABLE,
            format!("{:?}", wheeltrack::error::clip(&text)),
            "seconds in [0, 86400] (the environment variable; default 5)",
        )),
    }
}

impl ProgressLines {
    fn new(quiet: bool) -> wheeltrack::Result<Self> {
        let now = Instant::now();
        Ok(ProgressLines {
            enabled: !quiet && !std::io::stdout().is_terminal(),
            interval: progress_line_interval()?,
            start: now,
            last: std::sync::Mutex::new(now),
        })
    }

    /// Prints `text()` if a line is due (callable from worker threads).
    fn tick(&self, text: impl FnOnce() -> String) {
        if !self.enabled {
            return;
        }
        let Ok(mut last) = self.last.lock() else { return };
        if last.elapsed() >= self.interval {
            *last = Instant::now();
            eprintln!("progress: {:.0} s: {}", self.start.elapsed().as_secs_f64(), text());
        }
    }
}

/// The run under way (when there are several) and its distance travelled.
fn distance_message(at: &wheeltrack::report::StudyProgress) -> String {
    let distance = distance_text(at.distance);
    if at.runs > 1 {
        format!("run {}/{} at {distance}", at.run, at.runs)
    } else {
        format!("at {distance}")
    }
}

/// A distance travelled for the progress bar: in m, in km from 1 km on.
fn distance_text(metres: f64) -> String {
    if metres.abs() >= 1e3 {
        format!("{:.3} km", metres / 1e3)
    } else {
        format!("{metres:.1} m")
    }
}

fn simulate(path: &Path, out: &Path, units: bool, quiet: bool) -> wheeltrack::Result<()> {
    let scenario = Scenario::load(path)?;
    let runs = scenario.runs();
    let title = if scenario.title.is_empty() { String::new() } else { format!(": {}", scenario.title) };
    say!(
        "{}{title} ({} run{}, output every {} s)",
        scenario.name,
        runs.len(),
        if runs.len() == 1 { "" } else { "s" },
        scenario.output_step
    );
    // A sensor the track never covers reads 0 all run: say so before it runs.
    // Variants change speed, duration and wheels only, not the track or sensors.
    let unloaded = scenario.params.vehicle.unloaded_wheelsets_warning();
    for warning in wheeltrack::sensor_coverage::warnings(&scenario.params, wheeltrack::sensor_coverage::scenario_name).into_iter().chain(unloaded) {
        eprintln!("warning: {}: {warning}", path.display());
    }
    let mut progress = Progress::new(ProgressLines::new(quiet)?);
    stop::install();
    let options = wheeltrack::report::StudyOptions { units };
    let result = wheeltrack::report::simulate_with(&scenario, &path.display().to_string(), out, &options, &mut |at| {
        progress.update(at);
        stop::check()
    });
    progress.finish();
    let report = result?;
    for (run, r) in runs.iter().zip(&report.runs) {
        say!(
            "  {:<w$}  {:.1} km/h, {} s, {} rows -> {}",
            r.label,
            run.params.speed.0 * 3.6,
            run.duration,
            r.rows,
            r.csv.display(),
            w = report.runs.iter().map(|r| r.label.chars().count()).max().unwrap_or(0)
        );
    }
    for r in &report.runs {
        say!("  impacts ({}) -> {}", r.impacts.len(), r.impacts_csv.display());
    }
    say!("  figure -> {}", report.svg.display());
    say!();
    say_part!("{}", report.table());
    for r in &report.runs {
        if r.steps.unresolved > 0 {
            eprintln!(
                "warning: {}: {} piece(s) of solver.step/64 still exceeded solver.tolerance (largest estimate {:.3e} of the static wheel load); lower solver.step",
                r.label, r.steps.unresolved, r.steps.worst_unresolved
            );
        }
    }
    Ok(())
}

/// `wheeltrack sweep`: see the command's help for the exit status.
fn sweep(file: &Path, out: Option<&Path>, jobs: Option<usize>, keep_histories: bool, print_points: bool, quiet: bool) -> wheeltrack::Result<ExitCode> {
    let started = Instant::now();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let jobs = match jobs {
        Some(0) => return Err(wheeltrack::Error::invalid("--jobs", 0, "at least 1 thread")),
        Some(j) => j,
        None => cores,
    };
    // Every point is checked before anything runs, on the sweep's threads.
    let checking = ProgressLines::new(quiet || print_points)?;
    let on_checked = move |checked: usize, points: usize| checking.tick(|| format!("checked {checked}/{points} points before running them"));
    let sweep = wheeltrack::sweep::Sweep::load_with_jobs_reporting(file, jobs, &on_checked)?;
    if print_points {
        say_part!("{}", wheeltrack::sweep::fmi::points_json(&sweep)?);
        return Ok(ExitCode::SUCCESS);
    }
    let Some(out) = out else {
        return Err(wheeltrack::Error::invalid("--out", "none", "an output directory"));
    };
    let points = sweep.len();
    let design = match sweep.design {
        wheeltrack::sweep::Design::Grid => {
            let sizes: Vec<String> = sweep.axes.iter().map(|a| a.len().to_string()).collect();
            format!("grid {}", sizes.join(" x "))
        }
        wheeltrack::sweep::Design::Random { samples, seed, latin_hypercube } => {
            format!("{samples} random points ({}, seed {seed})", if latin_hypercube { "Latin hypercube" } else { "independent" })
        }
    };
    let title = if sweep.title.is_empty() { String::new() } else { format!(": {}", sweep.title) };
    say!("{}{title} ({design}: {points} point{}, {jobs} thread{})", sweep.name, if points == 1 { "" } else { "s" }, if jobs == 1 { "" } else { "s" });
    let bar = indicatif::ProgressBar::with_draw_target(Some(points as u64), indicatif::ProgressDrawTarget::hidden());
    if std::io::stdout().is_terminal() {
        if let Ok(style) = indicatif::ProgressStyle::with_template("{elapsed_precise} [{wide_bar}] {pos}/{len} points, eta {eta}") {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
    }
    stop::install();
    let options = wheeltrack::sweep::run::Options { jobs, keep_histories };
    let lines = ProgressLines::new(quiet)?;
    let on_point = |done: usize| {
        bar.set_position(done as u64);
        lines.tick(|| format!("{done}/{points} points ({:.0} %)", 100.0 * done as f64 / points.max(1) as f64));
    };
    let result = wheeltrack::sweep::run::run(&sweep, out, &options, &on_point, &stop::check);
    bar.finish_and_clear();
    let report = result?;
    let seconds = started.elapsed().as_secs_f64();
    say!("  {} points in {seconds:.2} s -> {}", report.points, report.table.display());
    say!("  figure -> {}", report.svg.display());
    if let Some(h) = &report.histories {
        say!("  histories -> {}/", h.display());
    }
    let ok = report.points - report.failed;
    if ok > 0 {
        say!(
            "  largest peak F/P_w above {}: {} of {ok} points ({:.1} %)",
            sweep.threshold,
            report.exceeding,
            100.0 * report.exceeding as f64 / ok as f64
        );
    }
    if report.failed == 0 {
        return Ok(ExitCode::SUCCESS);
    }
    eprintln!("error: {} of {} points failed (rows with status \"failed\" and their error in {}):", report.failed, report.points, report.table.display());
    for (i, message) in &report.first_failures {
        eprintln!("  point {i} ({}): {message}", sweep.describe(&sweep.values(*i)));
    }
    if report.failed > report.first_failures.len() {
        eprintln!("  … and {} more", report.failed - report.first_failures.len());
    }
    Ok(ExitCode::from(100 + report.failed.min(100) as u8))
}

fn describe() {
    say!("Output variables (CSV columns after `time`; wheel[2].* only for the half car):");
    let width = wheeltrack::output_variables().map(|v| v.name.len()).max().unwrap_or(0);
    for v in wheeltrack::output_variables() {
        let unit = wheeltrack::report::csv::unit_text(v);
        say!("  {:<width$}  {:<4} {}", v.name, unit, v.description);
    }
    say!();
    say!("Wayside sensor outputs, for each [[sensors]] position = X (k = 1..16; columns only for the defined sensors):");
    for v in wheeltrack::outputs::sensor_output_variables(1) {
        let unit = if v.boolean { "0/1" } else { v.unit };
        say!("  {:<width$}  {:<4} {}", v.name.replace("[1]", "[k]"), unit, v.description);
    }
    say!();
    say!("Accelerations (CSV columns after the sensors'; the vehicle's wheels, bogies and bodies), then the wheels' velocities (the last columns):");
    for v in wheeltrack::outputs::acceleration_output_variables().chain(wheeltrack::outputs::velocity_output_variables()) {
        say!("  {:<width$}  {:<4} {}", v.name, v.unit, v.description);
    }
    say!();
    say!("Each sensor's gap state (the last columns, for each defined sensor):");
    for v in wheeltrack::outputs::sensor_gap_output_variables(1) {
        say!("  {:<width$}  {:<4} {}", v.name.replace("[1]", "[k]"), "0/1", v.description);
    }
    say!();
    say!("Default parameters, as a scenario file (every key optional except duration):");
    say!();
    say_part!("{}", wheeltrack::scenario::default_parameters_toml());
}

/// Elsewhere than Unix, no handler: an interruption ends the process.
#[cfg(not(unix))]
mod stop {
    pub fn install() {}

    pub fn signal() -> i32 {
        0
    }

    pub fn check() -> wheeltrack::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn distances_are_shown_in_m_below_1_km_and_in_km_above() {
        assert_eq!(super::distance_text(0.0), "0.0 m");
        assert_eq!(super::distance_text(999.94), "999.9 m");
        assert_eq!(super::distance_text(1000.0), "1.000 km");
        assert_eq!(super::distance_text(12_345.6), "12.346 km");
    }
}
