//! Scenarios: a named set of parameters plus how long to run and how often
//! to record, read from TOML scenario files (`scenarios/*.toml`), optionally
//! with several variants that a study compares.
//!
//! # File format
//!
//! Every table rejects unknown keys, and a table given as an array
//! (`solver = [5e-5]`, `[[solver]]`) is an error, not read by position; a
//! parse error names the file, the key and its line. Values a message
//! echoes are cut to 80 characters. The file (like every profile file it
//! names) is read only if it is a regular file of at most 64 MiB
//! ([`crate::input_file`]: a FIFO or device is refused before it is
//! opened); a leading UTF-8 byte-order mark is ignored. `name` and a
//! label's file-name form are at most 100 characters. Units are SI,
//! except where a key says otherwise (`speed_kmh`, `position_deg`,
//! `phase_deg`).
//!
//! ```toml
//! name = "my_study"            # output file stem; default: the file's stem
//! title = "One 1 mm CRF"       # one-line description
//! duration = 0.1               # simulated time, s
//! output_step = 1e-4           # output interval, s (default 1e-4)
//! speed_kmh = 120              # or `speed` in m/s (default 120 km/h)
//! observation_point = 4.8      # x_obs, m (default 4.8)
//!
//! [[sensors]]                  # wayside sensors (at most 16; default none)
//! position = 40.0              # m; outputs sensor[k].* (CSV columns only for these)
//!
//! [track]                      # any field of TrackParams (defaults: model.md §2)
//! [vehicle]                    # any field of VehicleParams, e.g. model = "moving_force"
//! [contact]                    # any field of ContactParams, e.g. model = "hertz";
//!                              #   bedding_half_length left out: the automatic bedding (model.md §5.2)
//! [solver]                     # step = 1e-4, method = "auto" (or "exponential_rk4", "exact_linear", "rk4")
//! [impacts]                    # threshold = 1.5: smallest passage peak F/P_w that is an impact (model.md §8.1)
//!
//! [[wheel1.flats]]             # front wheel (FMI wheel[1]); wheel2 the next, up to wheel32
//! type = "completely_rounded"  # new | partially_rounded | completely_rounded
//! depth = 1e-3                 # m
//! length = 0.095               # m (default: from the depth, paper eqs. 17–19)
//! position_deg = 90            # or `position` in rad
//! shape = "paper"              # paper | chord | raised_cosine (default paper)
//!
//! [[wheel1.harmonics]]
//! amplitude = 1e-4             # half amplitude A, m
//! order = 1
//! phase_deg = 0                # or `phase` in rad (default 0)
//!
//! [wheel1.profile]             # a measured profile (model.md §4.1); adds to harmonics and flats
//! file = "wheel.csv"           # angle_deg + deficit_m|deficit_mm|deviation_m|deviation_mm, relative to this file
//! max_order = 60               # low-pass by harmonic order (default: all, N/2)
//! remove_mean = true           # default true
//! remove_eccentricity = false  # drop order 1 (default false)
//!
//! [track.irregularity]         # rail irregularity along the track (model.md §5.1)
//! file = "rail.csv"            # position_m + dip_m|dip_mm|height_m|height_mm, relative to this file
//! # or: spectrum = "fra" (class = 1..6) | "german_low" | "german_high" | "iso3095",
//! #     seed = 1, min_wavelength, max_wavelength (m), start = 0, length = 200 (m),
//! #     spacing (m; 0 or left out: min_wavelength/10; negative or NaN: an error)
//! #     (the FMU: the parameters track.irregularity.spectrum, .class, .seed, …)
//!
//! [[variants]]                 # optional; each variant is one run
//! label = "80 km/h"            # legend text; its slug names the CSV file
//! speed_kmh = 80               # overrides: speed / speed_kmh, duration,
//! duration = 0.2               #   wheel1 / wheel2 harmonics and flats
//! [variants.wheel1]            # a list given here replaces the base list;
//! flats = []                   #   a list not given is kept from the base
//!
//! [output]                     # optional: the CSV columns after `time`
//! variables = ["wheel[*].contact_force", "rail.*"]   # globs over the output
//!                              #   names (`*` any characters, `?` one; `[`, `]`
//!                              #   literal), in the table's order; default: all
//!
//! [[plot.panels]]              # optional: the SVG's panels, top to bottom
//! variables = ["wheel[*].force_ratio"]  # globs as above, one line per output and run
//! label = "contact force ratios"        # caption (default: the patterns)
//! y_label = "F_c / P_w (-)"             # vertical axis (default: the unit)
//! scale = 1.0                           # factor on the values, e.g. 1e3 for m → mm
//! ```
//!
//! Without `[[plot.panels]]` the figure is the paper's: the force ratio of
//! each wheel and the rail displacement under wheel 1 in mm
//! ([`crate::report::plot::default_panels`]).
//!
//! A scenario with variants runs each variant (not the base case); one
//! without variants runs the base case.

use crate::error::{clip, clip_quoted, Error, Result};
use crate::params::{
    ContactParams, Flat, FlatShape, FlatType, Harmonic, ImpactParams, Params, SensorParams, SolverParams, Speed,
    TrackKind, TrackParams, VehicleModel, VehicleParams, WheelDefects,
};
use crate::outputs::{OutputVariable, MAX_WHEELS};
use crate::report::plot::Panel;
use serde::Deserialize;
use std::path::Path;

/// The default output interval, s.
pub const DEFAULT_OUTPUT_STEP: f64 = 1e-4;

/// Most output values (rows × columns, over all runs of a study) a scenario
/// may ask for: about 3.8 GB of CSV at the ~19 bytes a value takes (8.7
/// million rows of the half car's 23 columns).
pub const MAX_OUTPUT_VALUES: f64 = 2e8;

/// Most solver steps one run may take: about 4 h at the default scenario's
/// ~14 µs a step (BENCHMARKS.md R1). A stationary vehicle (speed 0) is not
/// bounded by the rail's length, and a longer run would not finish in useful time.
pub const MAX_RUN_STEPS: f64 = 1e9;

/// Most solver steps between two output rows: about 14 s at the default's
/// rate. `wheeltrack simulate` notices an interruption between rows.
pub const MAX_STEPS_PER_OUTPUT: f64 = 1e6;

/// Approximate CSV bytes per output value (shortest round-trip digits and a comma; at most 24).
const CSV_BYTES_PER_VALUE: f64 = 19.0;

/// Most characters of a scenario's `name` and of a variant label's
/// file-name form: `<name>-<label>-impacts.csv` stays within the 255 bytes
/// a file name may have.
pub const MAX_NAME_CHARS: usize = 100;

/// The shipped default scenario file, embedded.
pub const DEFAULT_SCENARIO_TOML: &str = include_str!("../scenarios/default.toml");

/// `scenarios/full_car.toml`, embedded for the benchmark (R7).
pub const FULL_CAR_SCENARIO_TOML: &str = include_str!("../scenarios/full_car.toml");

/// A simulation study: parameters, duration and output interval, and
/// optionally variants of them.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Short name, used for output file names.
    pub name: String,
    /// One-line description.
    pub title: String,
    /// The model parameters of the base case.
    pub params: Params,
    /// Simulated duration of the base case, s.
    pub duration: f64,
    /// Output (communication) interval, s.
    pub output_step: f64,
    /// Variants, each run on its own; empty: the base case is run.
    pub variants: Vec<Variant>,
    /// Which outputs go into the CSV files and the figure.
    pub output: OutputChoice,
}

/// The outputs a study writes: `[output] variables` and `[[plot.panels]]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OutputChoice {
    /// Glob patterns of the CSV columns ([`crate::outputs::glob_match`]);
    /// empty: every output of the vehicle.
    pub variables: Vec<String>,
    /// The figure's panels; empty: [`crate::report::plot::default_panels`].
    pub panels: Vec<PanelChoice>,
}

/// One `[[plot.panels]]` entry.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PanelChoice {
    /// Glob patterns of the outputs drawn.
    pub variables: Vec<String>,
    /// Caption; default: the patterns.
    pub label: Option<String>,
    /// Vertical axis label; default: the first output's unit.
    pub y_label: Option<String>,
    /// Factor applied to the values; default 1.
    pub scale: Option<f64>,
}

/// One variant of a scenario: the base parameters with some overrides.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// Legend text.
    pub label: String,
    /// The resolved parameters.
    pub params: Params,
    /// Simulated duration, s.
    pub duration: f64,
}

/// One run of a scenario: the base case or one variant.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The variant's label; `None` for the base case.
    pub label: Option<String>,
    /// File-name form of the label; `None` for the base case.
    pub slug: Option<String>,
    /// The parameters.
    pub params: Params,
    /// Simulated duration, s.
    pub duration: f64,
}

impl Run {
    /// The label, or `"base"` for the base case.
    pub fn display_label(&self) -> &str {
        self.label.as_deref().unwrap_or("base")
    }
}

impl Scenario {
    /// The shipped default: `scenarios/default.toml`, the paper's case 3,
    /// sequence 1 (NFF, PRF, CRF, 3 mm deep, 105/135/165 mm long at 90°,
    /// 210°, 330° on the front wheel), 120 km/h, 0.12 s.
    pub fn default_scenario() -> Self {
        Scenario::from_toml_str(DEFAULT_SCENARIO_TOML, "default.toml")
            .expect("the embedded scenarios/default.toml is valid (checked by tests/scenario_files.rs)")
    }

    /// Reads and validates a scenario file.
    pub fn load(path: &Path) -> Result<Self> {
        let file = path.display().to_string();
        let text = crate::input_file::read_text(path).map_err(|message| Error::Scenario { file: file.clone(), message })?;
        let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        Scenario::parse(&text, &file, &stem)
    }

    /// Parses and validates scenario text; `file` names it in errors, and its
    /// stem is the default `name`.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self> {
        let stem = Path::new(file).file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        Scenario::parse(text, file, &stem)
    }

    fn parse(text: &str, file: &str, stem: &str) -> Result<Self> {
        let scenario_error = |message: String| Error::Scenario { file: file.to_string(), message };
        let raw: ScenarioFile = crate::toml_tables::from_str(text).map_err(|e| scenario_error(describe_toml_error(text, &e)))?;
        // Profile files are named relative to the scenario file.
        let base = Path::new(file).parent().filter(|p| !p.as_os_str().is_empty());
        let scenario = raw.resolve(stem, base).map_err(|e| {
            let line = e.at.as_deref().and_then(|name| locate(text, name));
            scenario_error(match line {
                Some(line) => format!("line {line}: {}", e.message),
                None => e.message,
            })
        })?;
        scenario.validate().map_err(|e| {
            let line = match &e {
                Error::InvalidParameter { name, .. } => locate(text, name),
                _ => None,
            };
            scenario_error(match line {
                Some(line) => format!("line {line}: {e}"),
                None => e.to_string(),
            })
        })?;
        Ok(scenario)
    }

    /// The runs: one per variant, or the base case alone.
    pub fn runs(&self) -> Vec<Run> {
        if self.variants.is_empty() {
            vec![Run { label: None, slug: None, params: self.params.clone(), duration: self.duration }]
        } else {
            self.variants
                .iter()
                .map(|v| Run {
                    label: Some(v.label.clone()),
                    slug: Some(slug(&v.label)),
                    params: v.params.clone(),
                    duration: v.duration,
                })
                .collect()
        }
    }

    /// Number of output intervals of a run of `duration`: rows are written at
    /// `t = k·output_step` for `k = 0..=output_count(duration)`.
    pub fn output_count(&self, duration: f64) -> usize {
        let ratio = duration / self.output_step;
        let nearest = ratio.round();
        if (ratio - nearest).abs() <= 1e-9 * nearest.max(1.0) {
            nearest as usize
        } else {
            ratio.floor() as usize
        }
    }

    /// Checks the scenario-level fields and the parameters of every run.
    pub fn validate(&self) -> Result<()> {
        if self.name.is_empty()
            || !self.name.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
            || self.name.starts_with('.')
            || self.name.len() > MAX_NAME_CHARS
        {
            return Err(Error::invalid(
                "name",
                format!("{:?}", clip(&self.name)),
                &format!("a non-empty file name of at most {MAX_NAME_CHARS} letters, digits, '_', '-' and '.' (not starting with '.')"),
            ));
        }
        if !(self.output_step.is_finite() && self.output_step > 0.0) {
            return Err(Error::invalid("output_step", self.output_step, "> 0 s and finite"));
        }
        let mut slugs: Vec<String> = Vec::new();
        for run in self.runs() {
            let in_variant = |e: Error| match (&run.label, e) {
                (Some(label), Error::InvalidParameter { name, value, allowed }) => {
                    Error::InvalidParameter { name: format!("{name} (variant \"{}\")", clip(label)), value, allowed }
                }
                (_, e) => e,
            };
            if let Some(s) = &run.slug {
                if s.is_empty() {
                    return Err(Error::invalid(
                        "variants.label",
                        format!("{:?}", clip(run.display_label())),
                        "a label with at least one letter or digit",
                    ));
                }
                if s.len() > MAX_NAME_CHARS {
                    return Err(Error::invalid(
                        "variants.label",
                        format!("{:?}", clip(run.display_label())),
                        &format!("a label whose file-name form has at most {MAX_NAME_CHARS} characters (this one's has {})", s.len()),
                    ));
                }
                if slugs.contains(s) {
                    return Err(Error::invalid(
                        "variants.label",
                        format!("{:?}", clip(run.display_label())),
                        &format!("labels that differ in their letters and digits (file-name form \"{}\" is used twice)", clip(s)),
                    ));
                }
                slugs.push(s.clone());
            }
            moving_force_has_no_defects(&run.params).map_err(in_variant)?;
            run.params.validate().map_err(in_variant)?;
            self.check_run(&run.params, run.duration).map_err(in_variant)?;
        }
        // `<name>-<slug>-impacts.csv` is a run's impacts file.
        if let Some(s) = slugs.iter().find(|s| s.strip_suffix("-impacts").is_some_and(|base| slugs.iter().any(|o| o == base))) {
            let s = clip(s);
            return Err(Error::invalid(
                "variants.label",
                format!("the file-name form \"{s}\""),
                &format!("labels whose file names do not collide (\"{s}.csv\" is another variant's impacts file)"),
            ));
        }
        let wheels = self.params.vehicle.wheel_count();
        self.csv_columns(wheels)?;
        self.plot_panels(wheels)?;
        self.check_output_size()
    }

    /// Output columns of a run: `time` and the chosen outputs of its wheels.
    fn columns(&self, params: &Params) -> usize {
        1 + self.csv_columns(params.vehicle.wheel_count()).map_or(0, |c| c.len())
    }

    /// The CSV columns after `time` for a vehicle with `wheel_count` wheels:
    /// the outputs `[output] variables` match, or all of them; the
    /// `sensor[k].*` outputs only of the sensors the scenario defines.
    pub fn csv_columns(&self, wheel_count: usize) -> Result<Vec<&'static OutputVariable>> {
        let sensors = self.params.sensors.len();
        if self.output.variables.is_empty() {
            return Ok(crate::report::csv::columns_with_sensors(wheel_count, sensors));
        }
        crate::outputs::select_outputs_with_sensors(&self.output.variables, wheel_count, sensors)
            .map_err(|allowed| Error::invalid("output.variables", clip(&format!("{:?}", self.output.variables)), &allowed))
    }

    /// The figure's panels for a vehicle with `wheel_count` wheels.
    pub fn plot_panels(&self, wheel_count: usize) -> Result<Vec<Panel>> {
        if self.output.panels.is_empty() {
            return Ok(crate::report::plot::default_panels(wheel_count));
        }
        self.output
            .panels
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let key = |field: &str| format!("plot.panels[{}].{field}", k + 1);
                if p.variables.is_empty() {
                    return Err(Error::invalid(&key("variables"), "[]", "at least one pattern"));
                }
                let variables = crate::outputs::select_outputs_with_sensors(&p.variables, wheel_count, self.params.sensors.len())
                    .map_err(|allowed| Error::invalid(&key("variables"), clip(&format!("{:?}", p.variables)), &allowed))?;
                let scale = p.scale.unwrap_or(1.0);
                if !(scale.is_finite() && scale != 0.0) {
                    return Err(Error::invalid(&key("scale"), scale, "a finite, non-zero factor"));
                }
                let unit = variables[0].unit;
                let y_label = match &p.y_label {
                    Some(l) => l.clone(),
                    None if unit.is_empty() || unit == "1" => "(-)".to_string(),
                    None if scale == 1.0 => format!("({unit})"),
                    None => format!("({scale} {unit})"),
                };
                Ok(Panel { caption: p.label.clone().unwrap_or_else(|| p.variables.join(", ")), y_label, variables, scale })
            })
            .collect()
    }

    /// The whole study's output, rows × columns over all runs, within
    /// [`MAX_OUTPUT_VALUES`], checked before anything runs.
    fn check_output_size(&self) -> Result<()> {
        let runs = self.runs();
        let rows = |d: f64| (d / self.output_step).floor() + 1.0;
        let values: f64 = runs.iter().map(|r| rows(r.duration) * self.columns(&r.params) as f64).sum();
        if values <= MAX_OUTPUT_VALUES {
            return Ok(());
        }
        let total_rows: f64 = runs.iter().map(|r| rows(r.duration)).sum();
        // output_step ≥ Σ d·c / (cap − Σ c) keeps Σ (d/Δ + 1)·c within the cap.
        let weighted: f64 = runs.iter().map(|r| r.duration * self.columns(&r.params) as f64).sum();
        let fixed: f64 = runs.iter().map(|r| self.columns(&r.params) as f64).sum();
        let duration = if runs.len() == 1 { format!("duration = {} s", runs[0].duration) } else { format!("durations of {} runs", runs.len()) };
        Err(Error::invalid(
            "output_step",
            self.output_step,
            &format!(
                "at least {} s with {duration}: the output would be {total_rows:.0} rows, {values:.0} values \
                 (rows × columns over all runs, about {:.1} GB of CSV), above the limit of {MAX_OUTPUT_VALUES:e} values \
                 (about {:.1} GB); raise output_step or shorten duration",
                crate::error::compact_number(weighted / (MAX_OUTPUT_VALUES - fixed)),
                values * CSV_BYTES_PER_VALUE / 1e9,
                MAX_OUTPUT_VALUES * CSV_BYTES_PER_VALUE / 1e9,
            ),
        ))
    }

    /// Duration, output interval and the distance travelled of one run.
    fn check_run(&self, params: &Params, duration: f64) -> Result<()> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(Error::invalid("duration", duration, "> 0 s and finite"));
        }
        if self.output_step > duration * (1.0 + 1e-12) {
            return Err(Error::invalid("output_step", self.output_step, &format!("<= duration = {duration} s")));
        }
        // The moving track's window follows the vehicle: no rail to stay on,
        // only the limits on the steps below.
        if params.track.kind == TrackKind::Finite {
            Self::check_stays_on_the_rail(params, duration)?;
        }
        self.check_steps(params, duration)
    }

    /// The front wheel stays on the finite track's rail for `duration`.
    fn check_stays_on_the_rail(params: &Params, duration: f64) -> Result<()> {
        let v = params.speed.0;
        let length = params.track.rail_length();
        let start = params.vehicle.start_position(&params.track);
        let half = params.contact_half_length();
        let room = length - start - half;
        let travel = v * duration;
        let stays_on = match params.vehicle.model {
            VehicleModel::MovingForce => travel <= room,
            _ => travel < room,
        };
        if !stays_on {
            return Err(Error::invalid(
                "duration",
                duration,
                &format!(
                    "< {max:.6} s at speed = {v:.4} m/s ({kmh:.1} km/h): the front wheel starts at x = {start} m and \
                     must stay on the rail (L = {length} m, contact half-length {half} m), so it may travel at most \
                     {room:.4} m, but duration·speed = {travel:.4} m; shorten duration or lower speed",
                    max = room / v,
                    kmh = v * 3.6,
                ),
            ));
        }
        Ok(())
    }

    /// The run's steps: at most [`MAX_RUN_STEPS`] in all and
    /// [`MAX_STEPS_PER_OUTPUT`] between output rows.
    fn check_steps(&self, params: &Params, duration: f64) -> Result<()> {
        let h = params.solver.step;
        if duration / h > MAX_RUN_STEPS {
            return Err(Error::invalid(
                "duration",
                duration,
                &format!(
                    "<= {} s: at most {MAX_RUN_STEPS:e} steps of solver.step = {h} s (about 4 h at the default scenario's \
                     14 µs a step); this run would take {} steps",
                    crate::error::compact_number(MAX_RUN_STEPS * h),
                    crate::error::compact_number((duration / h).round()),
                ),
            ));
        }
        if self.output_step / h > MAX_STEPS_PER_OUTPUT {
            return Err(Error::invalid(
                "output_step",
                self.output_step,
                &format!(
                    "<= {} s: at most {MAX_STEPS_PER_OUTPUT:e} steps of solver.step = {h} s between output rows, \
                     so that a study can be interrupted",
                    crate::error::compact_number(MAX_STEPS_PER_OUTPUT * h),
                ),
            ));
        }
        Ok(())
    }
}

/// The moving force has no wheel: `wheel1.flats`, `wheel1.harmonics` (and
/// wheel2's) given with it would be ignored, so they are refused, named as
/// the file names them ([`Params::validate`] names the FMU's variables).
fn moving_force_has_no_defects(params: &Params) -> Result<()> {
    if params.vehicle.model != VehicleModel::MovingForce {
        return Ok(());
    }
    for (i, w) in params.wheels.iter().enumerate() {
        for (list, count, one) in [("flats", w.flats.len(), "flat"), ("harmonics", w.harmonics.len(), "harmonic")] {
            if count > 0 {
                let value = if count == 1 { format!("1 {one}") } else { format!("{count} {list}") };
                let allowed = format!("none (no flats nor harmonics) {}", crate::params::MOVING_FORCE_HAS_NO_WHEEL);
                return Err(Error::invalid(&format!("wheel{}.{list}", i + 1), value, &allowed));
            }
        }
    }
    Ok(())
}

/// The default parameters as a scenario file (with `duration = 0.1`), for
/// `wheeltrack describe` and as a template: every key it lists may be set.
pub fn default_parameters_toml() -> String {
    #[derive(serde::Serialize)]
    struct Template<'a> {
        name: &'a str,
        title: &'a str,
        duration: f64,
        output_step: f64,
        speed: f64,
        observation_point: f64,
        track: &'a TrackParams,
        vehicle: &'a VehicleParams,
        contact: &'a ContactParams,
        solver: &'a SolverParams,
        impacts: &'a ImpactParams,
    }
    let p = Params::default();
    let template = Template {
        name: "defaults",
        title: "Default parameters (model.md §2, §3.1, §5, §7), round wheels",
        duration: 0.1,
        output_step: DEFAULT_OUTPUT_STEP,
        speed: p.speed.0,
        observation_point: p.observation_point,
        track: &p.track,
        vehicle: &p.vehicle,
        contact: &p.contact,
        solver: &p.solver,
        impacts: &p.impacts,
    };
    let body = toml::to_string(&template).unwrap_or_else(|e| format!("# cannot serialize the defaults: {e}\n"));
    format!(
        "# speed in m/s (or speed_kmh); track.modes (3 per span, 3·(track.sleepers + 1)),\n\
         # vehicle.initial_position, contact.hertz_constant and contact.bedding_modulus\n\
         # default to values derived from the others (model.md §2, §3, §5); contact.bedding_half_length\n\
         # left out is the automatic bedding (starts at 0.04 m, grows where the contact zone needs it, §5.2).\n\
         # Wheel defects: [[wheel1.flats]], [[wheel1.harmonics]] (and wheel2 to wheel32 for whole cars and trains), see scenarios/.\n{body}"
    )
}

/// File-name form of a label: lower-case letters and digits, other runs of
/// characters replaced by one `-`, e.g. `"f = 12"` → `"f-12"`.
pub fn slug(label: &str) -> String {
    let mut s = String::new();
    for c in label.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if c == '.' && s.chars().last().is_some_and(|l| l.is_ascii_digit()) {
            s.push('.');
        } else if !s.is_empty() && !s.ends_with('-') {
            s.push('-');
        }
    }
    while s.ends_with('-') || s.ends_with('.') {
        s.pop();
    }
    s
}

/// The line (1-based) of the key in `text` that sets parameter `name` (as
/// [`Params::validate`] names it, optionally followed by ` (variant "label")`),
/// when it is written as `key = value` under a `[table]` header.
fn locate(text: &str, name: &str) -> Option<usize> {
    locate_key(text, name).or_else(|| {
        // `wheel1.flats` / `wheel1.harmonics` written as `[[wheel1.flats]]`.
        let list = name.strip_prefix("wheel").and_then(|r| r.split_once('.')).filter(|(w, l)| {
            w.parse::<usize>().is_ok() && matches!(*l, "flats" | "harmonics")
        })?;
        let header = format!("[[wheel{}.{}]]", list.0, list.1);
        text.lines().position(|l| l.trim_start().starts_with(&header)).map(|i| i + 1)
    })
    .or_else(|| {
        // Too many flats or harmonics, as validate names them
        // (`wheel[1].flats`): the first `[[wheel1.flats]]` beyond the last allowed.
        let (wheel, list) = name.strip_prefix("wheel[")?.split_once("].")?;
        let (list, most) = match list {
            "flats" => ("flats", crate::params::MAX_FLATS),
            "harmonics" => ("harmonics", crate::params::MAX_HARMONICS),
            _ => return None,
        };
        let header = format!("[[wheel{wheel}.{list}]]");
        let headers: Vec<usize> =
            text.lines().enumerate().filter(|(_, l)| l.trim_start().starts_with(&header)).map(|(i, _)| i + 1).collect();
        headers.get(most).or(headers.first()).copied()
    })
    .or_else(|| {
        // The finite track of the default 14 sleepers: a vehicle too long
        // for it is refused as track.sleepers, which the file then usually
        // sets nowhere; the key that made it wrong is vehicle.model.
        matches!(name, "track.kind" | "track.sleepers").then_some(())?;
        locate_key(text, "vehicle.model")
    })
    .or_else(|| {
        // Too many sensors: the first `[[sensors]]` beyond the last allowed.
        (name == "sensors").then_some(())?;
        let headers: Vec<usize> =
            text.lines().enumerate().filter(|(_, l)| l.trim_start().starts_with("[[sensors]]")).map(|(i, _)| i + 1).collect();
        headers.get(crate::params::MAX_SENSORS).or(headers.first()).copied()
    })
}

/// [`locate`] for a `key = value` line.
fn locate_key(text: &str, name: &str) -> Option<usize> {
    let (name, variant) = match name.split_once(" (variant \"") {
        Some((n, rest)) => (n, Some(rest.strip_suffix("\")")?)),
        None => (name, None),
    };
    // (table, occurrence of the table, keys that may set it)
    let indexed = |s: &str, what: &str| -> Option<(usize, String)> {
        let rest = s.strip_prefix(what)?.strip_prefix('[')?;
        let (k, field) = rest.split_once("].")?;
        Some((k.parse().ok()?, field.to_string()))
    };
    let (table, occurrence, key) = if let Some(rest) = name.strip_prefix("wheel[") {
        let (i, rest) = rest.split_once("].")?;
        if let Some((k, field)) = indexed(rest, "flat") {
            (format!("wheel{i}.flats"), k, field)
        } else if let Some((k, field)) = indexed(rest, "harmonic") {
            (format!("wheel{i}.harmonics"), k, field)
        } else if rest == "initial_angle" {
            ("vehicle".to_string(), 1, rest.to_string())
        } else {
            return None;
        }
    } else if let Some((k, field)) = indexed(name, "sensors") {
        ("sensors".to_string(), k, field)
    } else if name == "wheel.radius" {
        ("vehicle".to_string(), 1, "wheel_radius".to_string())
    } else if let Some(key) = name.strip_prefix("body.") {
        ("vehicle".to_string(), 1, key.to_string())
    } else if let Some((table, key)) = name.split_once('.') {
        (table.to_string(), 1, key.to_string())
    } else {
        (String::new(), 1, name.to_string())
    };
    let keys = [key.clone(), format!("{key}_deg"), format!("{key}_kmh")];
    let lines: Vec<&str> = text.lines().collect();
    let header = |l: &str| -> Option<String> {
        let t = l.trim();
        t.starts_with('[').then(|| t.split('#').next().unwrap_or(t).trim().trim_matches(|c| c == '[' || c == ']').trim().to_string())
    };
    let sets_key = |l: &str| {
        let t = l.trim_start();
        keys.iter().any(|k| t.strip_prefix(k.as_str()).is_some_and(|r| r.trim_start().starts_with('=')))
    };
    // The block to search: the whole file, or the variant's `[[variants]]` block.
    let (range, table) = match variant {
        None => (0..lines.len(), table),
        Some(label) => {
            let starts: Vec<usize> = (0..lines.len()).filter(|&i| header(lines[i]).as_deref() == Some("variants")).collect();
            let block = starts.iter().enumerate().map(|(j, &a)| a..starts.get(j + 1).copied().unwrap_or(lines.len())).find(|r| {
                lines[r.clone()].iter().any(|l| {
                    let t = l.trim_start();
                    t.strip_prefix("label").is_some_and(|r| r.trim_start().strip_prefix('=').is_some_and(|v| {
                        v.trim().trim_matches('"') == label
                    }))
                })
            })?;
            let table = if table.is_empty() { "variants".to_string() } else { format!("variants.{table}") };
            (block, table)
        }
    };
    let mut current = if variant.is_some() { None } else { Some(String::new()) };
    let mut seen = if table.is_empty() || (variant.is_some() && table == "variants") { 1 } else { 0 };
    for i in range {
        if let Some(h) = header(lines[i]) {
            if h == table {
                seen += usize::from(!(variant.is_some() && h == "variants"));
            }
            current = Some(h);
            continue;
        }
        if current.as_deref() == Some(table.as_str()) && seen == occurrence && sets_key(lines[i]) {
            return Some(i + 1);
        }
    }
    None
}

/// One line: `line L, column C (in [table]): message`.
pub(crate) fn describe_toml_error(text: &str, e: &toml::de::Error) -> String {
    // toml and serde quote the offending value or key whole: clipped, after
    // a long number in it is compacted (serde writes 1e300 in 301 digits).
    let mut message = clip_quoted(&crate::error::compact_numbers(e.message().trim())).replace('\n', " ");
    let Some(span) = e.span() else {
        return if message.is_empty() { "not a valid TOML file".to_string() } else { message };
    };
    let mut start = span.start.min(text.len());
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    // toml's parser says little (or nothing) about a control character: name it.
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    if let Some(c) = control_character(&text[line_start..line_end]) {
        let detail = if message.is_empty() { String::new() } else { format!(" ({message})") };
        message = format!("{c} is not allowed in a scenario file (TOML allows only tab and line breaks){detail}");
    } else if message.is_empty() {
        message = "not valid TOML here".to_string();
    }
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    let error_line = text.lines().nth(line - 1).unwrap_or("").trim();
    let table = if error_line.starts_with('[') {
        None
    } else {
        text.lines().take(line - 1).filter(|l| l.trim_start().starts_with('[')).last().map(|l| {
            let header = l.trim();
            clip(header.split('#').next().unwrap_or(header).trim())
        })
    };
    match table {
        Some(t) => format!("line {line}, column {column} (in {t}): {message}"),
        None => format!("line {line}, column {column}: {message}"),
    }
}

/// The first control character of `line` TOML does not allow, named: any
/// of U+0000–U+001F and U+007F except tab, and a carriage return not
/// followed by a line feed.
fn control_character(line: &str) -> Option<String> {
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        let allowed = c == '\t' || !c.is_control() || (c == '\r' && chars.peek() == Some(&'\n'));
        if allowed {
            continue;
        }
        return Some(match c {
            '\0' => "the control character U+0000 (NUL)".to_string(),
            '\r' => "a carriage return (U+000D) without a line feed".to_string(),
            c => format!("the control character U+{:04X}", c as u32),
        });
    }
    None
}

// ----- The file format (deserialized, then resolved into a Scenario). -----

/// Defines the file's top table with one `wheelN` table per wheel
/// (`wheel1` to `wheel32`), and the same overrides in a variant.
macro_rules! scenario_file {
    ($($wheel:ident),+) => {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct ScenarioFile {
            name: Option<String>,
            title: Option<String>,
            duration: f64,
            output_step: Option<f64>,
            speed: Option<f64>,
            speed_kmh: Option<f64>,
            observation_point: Option<f64>,
            #[serde(default)]
            sensors: Vec<SensorParams>,
            #[serde(default)]
            track: TrackParams,
            #[serde(default)]
            vehicle: VehicleParams,
            #[serde(default)]
            contact: ContactParams,
            #[serde(default)]
            solver: SolverParams,
            #[serde(default)]
            impacts: ImpactParams,
            $(
                #[serde(default)]
                $wheel: WheelFile,
            )+
            #[serde(default)]
            variants: Vec<VariantFile>,
            #[serde(default)]
            output: OutputFile,
            #[serde(default)]
            plot: PlotFile,
        }

        impl ScenarioFile {
            /// Each wheel's table, wheel 1 first.
            fn wheels(&self) -> [&WheelFile; MAX_WHEELS] {
                [$(&self.$wheel),+]
            }
        }

        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct VariantFile {
            label: String,
            duration: Option<f64>,
            speed: Option<f64>,
            speed_kmh: Option<f64>,
            $($wheel: Option<WheelOverride>,)+
        }

        impl VariantFile {
            /// Each wheel's overrides, wheel 1 first.
            fn wheels(&self) -> [&Option<WheelOverride>; MAX_WHEELS] {
                [$(&self.$wheel),+]
            }
        }
    };
}

scenario_file!(wheel1, wheel2, wheel3, wheel4, wheel5, wheel6, wheel7, wheel8, wheel9, wheel10, wheel11, wheel12, wheel13, wheel14, wheel15, wheel16, wheel17, wheel18, wheel19, wheel20, wheel21, wheel22, wheel23, wheel24, wheel25, wheel26, wheel27, wheel28, wheel29, wheel30, wheel31, wheel32);


#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct OutputFile {
    variables: Option<Vec<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct PlotFile {
    panels: Option<Vec<PanelChoice>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct WheelFile {
    #[serde(default)]
    harmonics: Vec<HarmonicFile>,
    #[serde(default)]
    flats: Vec<FlatFile>,
    profile: Option<ProfileFile>,
}

/// `[wheel1.profile]`: a measured wheel profile (docs/model.md §4.1).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileFile {
    file: String,
    max_order: Option<u32>,
    remove_mean: Option<bool>,
    remove_eccentricity: Option<bool>,
}

impl ProfileFile {
    fn load(&self, base: Option<&Path>, prefix: &str) -> std::result::Result<crate::profile::WheelProfile, String> {
        let defaults = crate::profile::ProfileOptions::default();
        if self.max_order == Some(0) {
            return Err(format!("{prefix}.profile.max_order = 0: allowed an order >= 1 (leave it out for all)"));
        }
        let options = crate::profile::ProfileOptions {
            max_order: self.max_order,
            remove_mean: self.remove_mean.unwrap_or(defaults.remove_mean),
            remove_eccentricity: self.remove_eccentricity.unwrap_or(defaults.remove_eccentricity),
        };
        let path = Path::new(&self.file);
        let path = match base {
            Some(b) if path.is_relative() => b.join(path),
            _ => path.to_path_buf(),
        };
        crate::profile::WheelProfile::read(&path, &options).map_err(|e| format!("{prefix}.profile: {e}"))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WheelOverride {
    harmonics: Option<Vec<HarmonicFile>>,
    flats: Option<Vec<FlatFile>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct HarmonicFile {
    amplitude: f64,
    order: u32,
    phase: Option<f64>,
    phase_deg: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FlatFile {
    #[serde(rename = "type")]
    kind: FlatType,
    depth: f64,
    length: Option<f64>,
    position: Option<f64>,
    position_deg: Option<f64>,
    shape: Option<FlatShape>,
}


/// An error of resolving the file into a [`Scenario`], and the parameter it
/// is about as [`locate`] takes it (e.g. `wheel[1].flat[2].position`,
/// `speed (variant "x")`), so that the message can give its line.
struct ResolveError {
    message: String,
    at: Option<String>,
}

impl From<String> for ResolveError {
    fn from(message: String) -> Self {
        ResolveError { message, at: None }
    }
}

impl From<&str> for ResolveError {
    fn from(message: &str) -> Self {
        ResolveError { message: message.to_string(), at: None }
    }
}

/// `message` about parameter `at` ([`ResolveError`]).
fn located(message: String, at: String) -> ResolveError {
    ResolveError { message, at: Some(at) }
}

/// `name` as [`locate`] takes it, in `variant` when given.
fn in_variant(name: String, variant: Option<&str>) -> String {
    match variant {
        Some(label) => format!("{name} (variant \"{label}\")"),
        None => name,
    }
}

/// An angle given in rad (`key`) or degrees (`key_deg`), not both.
fn angle(rad: Option<f64>, deg: Option<f64>, what: &str, key: &str, required: bool) -> std::result::Result<f64, String> {
    match (rad, deg) {
        (Some(_), Some(_)) => Err(format!("{what}: give either {key} (rad) or {key}_deg, not both")),
        (Some(r), None) => Ok(r),
        (None, Some(d)) => {
            if d.is_finite() {
                Ok(d.to_radians())
            } else {
                Err(format!("{what}.{key}_deg = {d}: allowed a finite number"))
            }
        }
        (None, None) if required => Err(format!("{what}: missing {key} (rad) or {key}_deg")),
        (None, None) => Ok(0.0),
    }
}

/// A speed given in m/s (`speed`) or km/h (`speed_kmh`), not both.
fn speed(ms: Option<f64>, kmh: Option<f64>, what: &str) -> std::result::Result<Option<Speed>, String> {
    match (ms, kmh) {
        (Some(_), Some(_)) => Err(format!("{what}give either speed (m/s) or speed_kmh, not both")),
        (Some(v), None) => Ok(Some(Speed(v))),
        (None, Some(k)) => {
            if k.is_finite() && (0.0..=540.0).contains(&k) {
                Ok(Some(Speed(k / 3.6)))
            } else {
                Err(format!("{what}invalid parameter speed_kmh = {k}: allowed in [0, 540] km/h"))
            }
        }
        (None, None) => Ok(None),
    }
}

impl HarmonicFile {
    fn resolve(&self, what: &str) -> std::result::Result<Harmonic, String> {
        Ok(Harmonic { amplitude: self.amplitude, order: self.order, phase: angle(self.phase, self.phase_deg, what, "phase", false)? })
    }
}

impl FlatFile {
    fn resolve(&self, what: &str) -> std::result::Result<Flat, String> {
        Ok(Flat {
            kind: self.kind,
            depth: self.depth,
            length: self.length,
            position: angle(self.position, self.position_deg, what, "position", true)?,
            shape: self.shape.unwrap_or_default(),
        })
    }
}

/// Wheel `wheel`'s harmonics (`prefix`: how messages name the wheel's table).
fn harmonics(list: &[HarmonicFile], prefix: &str, wheel: usize, variant: Option<&str>) -> std::result::Result<Vec<Harmonic>, ResolveError> {
    list.iter()
        .enumerate()
        .map(|(j, h)| {
            h.resolve(&format!("{prefix}.harmonics[{}]", j + 1)).map_err(|message| ResolveError {
                message,
                at: Some(in_variant(format!("wheel[{wheel}].harmonic[{}].phase", j + 1), variant)),
            })
        })
        .collect()
}

/// Wheel `wheel`'s flats (`prefix`: how messages name the wheel's table).
fn flats(list: &[FlatFile], prefix: &str, wheel: usize, variant: Option<&str>) -> std::result::Result<Vec<Flat>, ResolveError> {
    list.iter()
        .enumerate()
        .map(|(k, f)| {
            f.resolve(&format!("{prefix}.flats[{}]", k + 1)).map_err(|message| ResolveError {
                message,
                at: Some(in_variant(format!("wheel[{wheel}].flat[{}].position", k + 1), variant)),
            })
        })
        .collect()
}

impl ScenarioFile {
    fn resolve(self, stem: &str, base: Option<&Path>) -> std::result::Result<Scenario, ResolveError> {
        let mut wheels = Vec::with_capacity(MAX_WHEELS);
        for (i, w) in self.wheels().into_iter().enumerate() {
            let prefix = format!("wheel{}", i + 1);
            let profile = match &w.profile {
                Some(p) => Some(p.load(base, &prefix)?),
                None => None,
            };
            wheels.push(WheelDefects {
                harmonics: harmonics(&w.harmonics, &prefix, i + 1, None)?,
                flats: flats(&w.flats, &prefix, i + 1, None)?,
                profile,
            });
        }
        let variables = match self.output.variables {
            Some(v) if v.is_empty() => {
                return Err("output.variables = []: give at least one pattern (leave [output] out for every output)".into())
            }
            v => v.unwrap_or_default(),
        };
        let panels = match self.plot.panels {
            Some(p) if p.is_empty() => {
                return Err("plot.panels = []: give at least one panel (leave [plot] out for the default figure)".into())
            }
            p => p.unwrap_or_default(),
        };
        let mut params = Params {
            track: self.track,
            vehicle: self.vehicle,
            contact: self.contact,
            solver: self.solver,
            impacts: self.impacts,
            ..Params::default()
        };
        if let Some(x) = self.observation_point {
            params.observation_point = x;
        }
        params.sensors = self.sensors;
        if let Some(v) = speed(self.speed, self.speed_kmh, "").map_err(|e| located(e, "speed".to_string()))? {
            params.speed = v;
        }
        for (i, w) in wheels.into_iter().enumerate() {
            params.wheels[i] = w;
        }
        if let Some(spec) = &mut params.track.irregularity {
            spec.load(base).map_err(|e| format!("track.irregularity: {e}"))?;
        }
        let mut variants = Vec::with_capacity(self.variants.len());
        for (k, v) in self.variants.iter().enumerate() {
            let what = format!("variants[{}] (\"{}\")", k + 1, clip(&v.label));
            let mut p = params.clone();
            let at = in_variant("speed".to_string(), Some(&v.label));
            if let Some(s) = speed(v.speed, v.speed_kmh, &format!("{what}: ")).map_err(|e| located(e, at))? {
                p.speed = s;
            }
            for (i, w) in v.wheels().into_iter().enumerate() {
                let Some(w) = w else { continue };
                let prefix = format!("{what}.wheel{}", i + 1);
                if let Some(h) = &w.harmonics {
                    p.wheels[i].harmonics = harmonics(h, &prefix, i + 1, Some(&v.label))?;
                }
                if let Some(f) = &w.flats {
                    p.wheels[i].flats = flats(f, &prefix, i + 1, Some(&v.label))?;
                }
            }
            variants.push(Variant { label: v.label.clone(), params: p, duration: v.duration.unwrap_or(self.duration) });
        }
        Ok(Scenario {
            name: self.name.unwrap_or_else(|| stem.to_string()),
            title: self.title.unwrap_or_default(),
            params,
            duration: self.duration,
            output_step: self.output_step.unwrap_or(DEFAULT_OUTPUT_STEP),
            variants,
            output: OutputChoice { variables, panels },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slugs_are_file_names() {
        assert_eq!(slug("f = 12"), "f-12");
        assert_eq!(slug("A = 0.05 mm"), "a-0.05-mm");
        assert_eq!(slug("Sequence 2 (NFF <-> CRF)"), "sequence-2-nff-crf");
        assert_eq!(slug("160 km/h"), "160-km-h");
        assert_eq!(slug("..."), "");
    }
}
