//! Model parameters: plain serde structs in SI units whose `Default` is the
//! table of `model.md` §2 (paper Table 1) and §3.1, with a `validate()` that
//! rejects every non-physical value, naming the parameter and its allowed range.

mod contact;
pub(crate) mod irregularity;
mod ranges;
mod sections;
mod solver;
mod track;
mod vehicle;
mod wheels;

pub use contact::*;
pub use irregularity::{Generation, IrregularitySpec, RailProfile, RailSpectrum};
pub use ranges::*;
pub use sections::{shear_between, SleeperSupport, SupportsAlong, TrackSection, TrackVoid, MAX_SECTIONS, MOVING_TRACK_EXTENT, VOID_GAP};
pub use solver::*;
pub use track::*;
pub use vehicle::*;
pub use wheels::*;

use crate::error::{Error, Result};
use crate::limits::{MAX_SUBSTEPS, MAX_WHEELS};
use ranges::within;
use serde::{Deserialize, Serialize};
use wheels::flat_type_name;

/// Everything a simulation needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// The track.
    pub track: TrackParams,
    /// The vehicle or moving force.
    pub vehicle: VehicleParams,
    /// Wheel–rail contact.
    pub contact: ContactParams,
    /// Defects of each wheel, wheel 1 (the front one) first; only the
    /// vehicle's [`VehicleParams::wheel_count`] wheels may have any.
    pub wheels: [WheelDefects; MAX_WHEELS],
    /// Time integration.
    pub solver: SolverParams,
    /// Initial speed `v`, m/s (an input in co-simulation). Default 120 km/h.
    pub speed: Speed,
    /// Observation point `x_obs` for the rail displacement, m; the pad force and
    /// sleeper displacement are taken at the nearest sleeper. Default 4.8 m (sleeper 8).
    pub observation_point: f64,
    /// Wayside sensors (at most [`MAX_SENSORS`]); default none.
    pub sensors: Vec<SensorParams>,
    /// Which force maxima count as impacts ([`crate::impacts`]).
    pub impacts: ImpactParams,
}

/// Impacts per passage of a defect (model.md §8.1, [`crate::impacts`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ImpactParams {
    /// Smallest passage peak that is an impact, as a ratio to the static
    /// wheel load `P_w`, –. Default 1.5; any finite value > 0.
    pub threshold: f64,
}

/// Default `impacts.threshold`: a passage peak of at least 1.5·P_w is an
/// impact ([`crate::impacts::DEFAULT_THRESHOLD`]).
pub const DEFAULT_IMPACT_THRESHOLD: f64 = 1.5;

impl Default for ImpactParams {
    fn default() -> Self {
        ImpactParams { threshold: DEFAULT_IMPACT_THRESHOLD }
    }
}

impl ImpactParams {
    /// Checks the threshold against [`IMPACT_THRESHOLD`].
    pub fn validate(&self) -> Result<()> {
        if !IMPACT_THRESHOLD.contains(self.threshold) {
            return Err(Error::invalid(
                "impacts.threshold",
                self.threshold,
                "finite and > 0 (a ratio to the static wheel load P_w; default 1.5)",
            ));
        }
        Ok(())
    }
}

/// Most wayside sensors a simulation has.
pub const MAX_SENSORS: usize = 16;

/// One wayside sensor at a fixed track position: it reports the rail
/// displacement and vertical acceleration there and the pad force of the
/// nearest sleeper. A sensor the modelled track does not cover (outside the
/// rail `(0, L)`; on the moving track outside its passage,
/// [`crate::outputs::SensorOutputs`]) reports 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorParams {
    /// Position along the track, m (any finite value).
    pub position: f64,
}

/// A speed in m/s; its own type so that scenario files can also say km/h.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Speed(pub f64);

impl Default for Speed {
    fn default() -> Self {
        Speed(120.0 / 3.6)
    }
}

impl Default for Params {
    fn default() -> Self {
        Params {
            track: TrackParams::default(),
            vehicle: VehicleParams::default(),
            contact: ContactParams::default(),
            wheels: Default::default(),
            solver: SolverParams::default(),
            speed: Speed::default(),
            observation_point: 4.8,
            sensors: Vec::new(),
            impacts: ImpactParams::default(),
        }
    }
}

impl Params {
    /// Default parameters with the moving force instead of the half car.
    pub fn moving_force() -> Self {
        let mut p = Params::default();
        p.vehicle.model = VehicleModel::MovingForce;
        p
    }

    /// Checks all parameters together, including the ones that depend on each other.
    pub fn validate(&self) -> Result<()> {
        self.track.validate()?;
        self.vehicle.validate()?;
        let radius = self.vehicle.wheel_radius;
        self.contact.validate(radius)?;
        if self.vehicle.model != VehicleModel::MovingForce {
            self.contact.check_bedding_size(radius, self.vehicle.wheel_count())?;
        }
        for (i, w) in self.wheels.iter().enumerate() {
            w.validate(i + 1, radius)?;
        }
        self.check_moving_force_has_no_defects()?;
        self.check_defects_on_wheels()?;
        self.check_window()?;
        self.solver.validate()?;
        self.impacts.validate()?;
        if self.solver.method == IntegrationMethod::ExactLinear {
            if self.vehicle.model != VehicleModel::MovingForce {
                return Err(Error::invalid(
                    "solver.method",
                    "exact_linear",
                    "rk4, exponential_rk4 or auto for vehicle.model = half_car (exact_linear needs the linear track under the moving force)",
                ));
            }
            if self.track.kind == TrackKind::Moving {
                return Err(Error::invalid(
                    "solver.method",
                    "exact_linear",
                    "rk4, exponential_rk4 or auto with track.kind = moving (the moving window moves and absorbs between Runge–Kutta steps)",
                ));
            }
            if self.track.rail_beam == RailBeam::Timoshenko {
                return Err(Error::invalid(
                    "solver.method",
                    "exact_linear",
                    "rk4, exponential_rk4 or auto with track.rail_beam = timoshenko (exact_linear's propagator is built for the Euler–Bernoulli rail; auto runs exponential_rk4, which integrates each Timoshenko mode exactly)",
                ));
            }
            if self.track.sleeper_supports().is_some() {
                return Err(Error::invalid(
                    "solver.method",
                    "exact_linear",
                    "rk4, exponential_rk4 or auto with track.sections or track.voids (exact_linear's blocks are the sine harmonics of identical sleepers; auto runs exponential_rk4 there)",
                ));
            }
            let t = &self.modelled_track();
            ExactLinearLimits::check(t.mode_count(), t.sleepers, t.rail_length(), self.solver.step)?;
        }
        let method = self.integration_method();
        if method == IntegrationMethod::ExactLinear {
            // A remainder shorter than solver.step runs exponential RK4 in
            // pieces within its own bound: their number must stay bounded.
            let limit = RK4_STABILITY_MARGIN / self.support_rate();
            let max_substeps = MAX_SUBSTEPS as f64;
            let pieces = self.solver.step / limit;
            if pieces.is_nan() || pieces > max_substeps {
                return Err(Error::invalid(
                    "solver.step",
                    self.solver.step,
                    &format!(
                        "<= {:.3e} s with solver.method = exact_linear: a remainder shorter than solver.step runs exponential_rk4 in at most {max_substeps:e} pieces of {limit:.3e} s (h·λ <= {RK4_STABILITY_MARGIN} for the sleepers and ballast: lower the track's ballast, subgrade, shear and railpad damping and stiffness, or raise sleeper_mass and ballast_mass)",
                        max_substeps * limit
                    ),
                ));
            }
        }
        let h_max = self.largest_stable_step();
        if self.solver.step > h_max {
            let name = method.name();
            return Err(Error::invalid(
                "solver.step",
                self.solver.step,
                &match method {
                    IntegrationMethod::Rk4 => format!(
                        "<= {h_max:.3e} s for track.modes = {} with solver.method = {name}: RK4 needs h·ω <= {RK4_STABILITY_MARGIN} for the highest rail mode and the coupling (exponential_rk4 is not bound by the rail modes)",
                        self.modelled_track().mode_count()
                    ),
                    _ => format!(
                        "<= {h_max:.3e} s for track.modes = {} with solver.method = {name} (runs exponential_rk4 here): h·λ <= {RK4_STABILITY_MARGIN} for the sleepers, ballast and the wheel on its contact spring",
                        self.modelled_track().mode_count()
                    ),
                },
            ));
        }
        let v = self.speed.0;
        if !SPEED.contains(v) {
            return Err(Error::invalid("speed", v, "in [0, 150] m/s (0 to 540 km/h)"));
        }
        if self.track.kind == TrackKind::Moving {
            // Any track position: the window reports what it covers.
            within("observation_point", self.observation_point, POSITION, "m (a position along the track)")?;
            within("vehicle.initial_position", self.vehicle.start_position(&self.track), POSITION, "m (a position along the track)")?;
            return self.check_sensors();
        }
        let length = self.track.rail_length();
        if !(POSITIVE.contains(self.observation_point) && self.observation_point < length) {
            return Err(Error::invalid(
                "observation_point",
                self.observation_point,
                &format!("inside the rail (0, L = {length} m)"),
            ));
        }
        self.check_sensors()?;
        let x0 = self.vehicle.start_position(&self.track);
        let half = self.contact_half_length();
        let rear = x0 - self.wheel_offset(self.vehicle.wheel_count() - 1);
        let (lo, hi) = (rear - half, x0 + half);
        let start_inside = if self.vehicle.model == VehicleModel::MovingForce {
            (0.0..length).contains(&x0)
        } else {
            lo > 0.0 && hi < length
        };
        // Cars and trains too (issue 27): a long finite rail is the
        // window-free reference of the moving track, wherever every wheel fits.
        if !start_inside {
            let span = self.wheel_offset(self.vehicle.wheel_count() - 1) + 2.0 * half;
            if span >= length {
                // No start fits: say so rather than blame the position.
                return Err(Error::invalid(
                    "track.sleepers",
                    self.track.sleepers,
                    &format!(
                        "enough for the vehicle on the finite rail: its wheels and bedding span {span:.4} m, longer than the {length} m rail \
                         (raise track.sleepers or use track.kind = moving)"
                    ),
                ));
            }
            return Err(Error::invalid(
                "vehicle.initial_position",
                x0,
                &format!(
                    "such that every wheel and bedding point lies inside the rail (0, {length} m); the vehicle spans {lo:.4} to {hi:.4} m"
                ),
            ));
        }
        Ok(())
    }

    /// At most [`MAX_SENSORS`] sensors, each at a finite position.
    fn check_sensors(&self) -> Result<()> {
        if self.sensors.len() > MAX_SENSORS {
            return Err(Error::invalid("sensors", format!("{} sensors", self.sensors.len()), &format!("at most {MAX_SENSORS} sensors")));
        }
        for (k, s) in self.sensors.iter().enumerate() {
            within(&format!("sensors[{}].position", k + 1), s.position, POSITION, "m (a position along the track)")?;
        }
        Ok(())
    }

    /// The moving track's window: its margin in range, a given number of
    /// sleepers in range and long enough to keep the margin, and the modes
    /// of the window it makes.
    fn check_window(&self) -> Result<()> {
        if self.track.kind != TrackKind::Moving {
            return Ok(());
        }
        let t = &self.track;
        let least = self.least_window_sleepers();
        if let Some(given) = t.window_sleepers {
            if given < least {
                return Err(Error::invalid(
                    "track.window_sleepers",
                    given,
                    &format!(
                        "at least {least} for track.window_margin = {} m: the window must hold {} ({:.4} m from the first to the last contact zone end) \
                         with the margin on both sides and one sleeper spacing to move by; leave track.window_sleepers out for that least number",
                        t.window_margin,
                        if self.window_groups().len() > 1 { "each bogie's wheels (track.window_per = bogie)" } else { "the vehicle" },
                        self.window_groups().iter().map(|g| self.group_extent(g)).fold(0.0, f64::max)
                    ),
                ));
            }
        } else if least > MAX_WINDOW_SLEEPERS {
            return Err(Error::invalid(
                "track.window_margin",
                t.window_margin,
                &format!("at most a window of {MAX_WINDOW_SLEEPERS} sleepers (this margin needs {least}); lower track.window_margin"),
            ));
        }
        self.modelled_track().validate_modes()
    }

    /// The wheels each window of the track carries (model.md §2.2): on the
    /// moving track with `track.window_per = wheel_group`, each run of
    /// bogies less than `track.window_margin` from the next (one bogie's two
    /// wheels, or the four at a joint of two cars; the half car is one
    /// bogie); otherwise one window, every wheel. Each window keeps the margin beyond its outer wheels, so no
    /// wheel ever stands inside another group's window (model.md §2.2).
    pub fn window_groups(&self) -> Vec<std::ops::Range<usize>> {
        let wheels = self.vehicle.wheel_count();
        if !(self.track.kind == TrackKind::Moving && self.track.window_per == WindowPer::WheelGroup) {
            return std::iter::once(0..wheels).collect();
        }
        // Bogies stay whole: the half car (and the moving force) is one group.
        let bogie = match self.vehicle.model {
            _ if self.vehicle.model.is_full_car() => 2,
            VehicleModel::Wheelsets => 1,
            _ => wheels,
        };
        let mut groups: Vec<std::ops::Range<usize>> = std::iter::once(0..bogie.min(wheels)).collect();
        for first in (bogie..wheels).step_by(bogie) {
            let gap = self.wheel_offset(first) - self.wheel_offset(first - 1);
            let last = (first + bogie).min(wheels);
            match gap < self.track.window_margin {
                true => groups.last_mut().expect("one group at least").end = last,
                false => groups.push(first..last),
            }
        }
        groups
    }

    /// From the first to the last contact zone end of the wheels `group`, m.
    fn group_extent(&self, group: &std::ops::Range<usize>) -> f64 {
        self.wheel_offset(group.end - 1) - self.wheel_offset(group.start) + 2.0 * self.contact_half_length()
    }

    /// Fewest window sleepers that keep `track.window_margin` on both sides
    /// of the vehicle wherever the window puts it: `L ≥ extent + 2·margin + l`
    /// (the vehicle centre moves over one spacing before the window moves on).
    fn least_window_sleepers(&self) -> usize {
        let l = self.track.sleeper_spacing;
        let extent = self.window_groups().iter().map(|g| self.group_extent(g)).fold(0.0, f64::max);
        let needed = (extent + 2.0 * self.track.window_margin + l) / l;
        let spans = (needed * (1.0 - 1e-12)).ceil().max(2.0);
        if spans.is_finite() && spans < (usize::MAX / 4) as f64 { spans as usize - 1 } else { usize::MAX / 4 }
    }

    /// Sleepers in the moving track's window: `track.window_sleepers`, or the
    /// fewest that keep `track.window_margin`. `None` for the finite track.
    pub fn window_sleepers(&self) -> Option<usize> {
        (self.track.kind == TrackKind::Moving).then(|| self.track.window_sleepers.unwrap_or_else(|| self.least_window_sleepers()))
    }

    /// Sleepers of the stretch the sensor passages run on (model.md §2.1),
    /// `None` where there are none: the finite track, no sensors,
    /// `track.passage_sleepers = 0`, or a stretch shorter than twice one
    /// window for the whole vehicle ([`Self::vehicle_window_sleepers`]).
    /// That window holds the vehicle and the margin on either side; twice it,
    /// the vehicle on the stretch travels as far again, from its front wheel
    /// a margin before the sensors to its last a margin past them.
    pub fn passage_sleepers(&self) -> Option<usize> {
        let window = self.vehicle_window_sleepers()?;
        let stretch = self.track.passage_sleepers;
        (!self.sensors.is_empty() && stretch != 0 && 2 * window <= stretch).then_some(stretch)
    }

    /// Sleepers of one moving-track window for the whole vehicle (what a
    /// passage's stretch must hold, model.md §2.1): with one window, that
    /// window's ([`Self::window_sleepers`]); with one per group of bogies
    /// (§2.2), the fewest that keep the margin beyond the outer wheels, or
    /// more where the groups' windows, from the first group's centre to the
    /// last's, reach farther. `None` for the finite track.
    pub fn vehicle_window_sleepers(&self) -> Option<usize> {
        let window = self.window_sleepers()?;
        let groups = self.window_groups();
        let (Some(first), Some(last)) = (groups.first(), groups.last()) else { return Some(window) };
        if groups.len() == 1 {
            return Some(window);
        }
        let mut whole = self.clone();
        whole.track.window_per = WindowPer::Vehicle;
        whole.track.window_sleepers = None;
        let least = whole.window_sleepers()?;
        let centre = |g: &std::ops::Range<usize>| (self.wheel_offset(g.start) + self.wheel_offset(g.end - 1)) / 2.0;
        let reach = ((centre(last) - centre(first)) / self.track.sleeper_spacing * (1.0 - 1e-12)).ceil().max(0.0) as usize;
        Some(least.max(window + reach))
    }

    /// The parameters of the stretch the sensor passages run on: these,
    /// with its sleepers for the window's.
    pub fn passage_params(&self) -> Option<Params> {
        let stretch = self.passage_sleepers()?;
        let window = self.window_sleepers()?;
        let mut p = self.clone();
        // One stretch for the whole vehicle.
        p.track.window_per = WindowPer::Vehicle;
        p.track.window_sleepers = Some(stretch);
        // Given modes keep their number per span.
        p.track.modes = self.track.modes.map(|n| (n * (stretch + 1)).div_ceil(window + 1));
        Some(p)
    }

    /// The track the modal model is built on: the finite track as given,
    /// or the moving track's window (its sleepers, its default modes).
    pub fn modelled_track(&self) -> TrackParams {
        let mut t = self.track.clone();
        if let Some(m) = self.window_sleepers() {
            t.sleepers = m;
        }
        t
    }

    /// A wheel beyond the vehicle's wheels with a flat or harmonic: refused,
    /// named as the FMU names it (the moving force: [`Self::check_moving_force_has_no_defects`]).
    fn check_defects_on_wheels(&self) -> Result<()> {
        if self.vehicle.model == VehicleModel::MovingForce {
            return Ok(());
        }
        let wheels = self.vehicle.wheel_count();
        for (i, w) in self.wheels.iter().enumerate().skip(wheels) {
            let wheel = i + 1;
            let model = match self.vehicle.model {
                VehicleModel::HalfCar => "half_car",
                VehicleModel::FullCar => "full_car",
                VehicleModel::Wheelsets => "wheelsets",
                _ => "train",
            };
            let allowed = format!("no defects: the vehicle (vehicle.model = {model}) has {wheels} wheels, wheel[1] to wheel[{wheels}]");
            if let Some(f) = w.flats.first() {
                return Err(Error::invalid(&format!("wheel[{wheel}].flat[1].type"), flat_type_name(&f.kind), &allowed));
            }
            if let Some(h) = w.harmonics.first() {
                return Err(Error::invalid(&format!("wheel[{wheel}].harmonic[1].amplitude"), h.amplitude, &allowed));
            }
        }
        Ok(())
    }

    /// The moving force has no wheel: a flat or harmonic given with it would
    /// be ignored, so it is refused, named as the FMU names it
    /// (`wheel[i].flat[k].type`, `wheel[i].harmonic[j].amplitude`).
    fn check_moving_force_has_no_defects(&self) -> Result<()> {
        if self.vehicle.model != VehicleModel::MovingForce {
            return Ok(());
        }
        for (i, w) in self.wheels.iter().enumerate() {
            let wheel = i + 1;
            if let Some(f) = w.flats.first() {
                let allowed = format!("0 (no flat; no flats nor harmonics) {MOVING_FORCE_HAS_NO_WHEEL}");
                return Err(Error::invalid(&format!("wheel[{wheel}].flat[1].type"), flat_type_name(&f.kind), &allowed));
            }
            if let Some(h) = w.harmonics.first() {
                let allowed = format!("0 (no harmonic; no flats nor harmonics) {MOVING_FORCE_HAS_NO_WHEEL}");
                return Err(Error::invalid(&format!("wheel[{wheel}].harmonic[1].amplitude"), h.amplitude, &allowed));
            }
            if let Some(p) = &w.profile {
                let allowed = format!("none (no wheel profile) {MOVING_FORCE_HAS_NO_WHEEL}");
                return Err(Error::invalid(&format!("wheel[{wheel}].profile"), &p.file, &allowed));
            }
        }
        if let Some(spec) = &self.track.irregularity {
            let what = spec.file.clone().unwrap_or_else(|| "a generated profile".into());
            let allowed = format!("none (no rail irregularity: the moving force has no contact) {MOVING_FORCE_HAS_NO_WHEEL}");
            return Err(Error::invalid("track.irregularity", what, &allowed));
        }
        Ok(())
    }

    /// Largest step of `solver.method` that keeps the integration stable, s:
    /// `h·λ ≤ 2.5` for the fastest rate `λ` the method treats explicitly.
    ///
    /// - `rk4`: the highest rail mode `ω_n = (nπ/L)²·sqrt(EI/ρS)` (by far the
    ///   tightest), and the coupling of the rail to pads and wheel
    ///   ([`Self::coupling_rate`]).
    /// - `exponential_rk4`: the rail modes, each with its own share of the
    ///   pads, are propagated exactly, so only the sleepers, the ballast and
    ///   the wheel on its contact spring remain ([`Self::support_rate`]).
    /// - `exact_linear`: none (infinite); the whole track is propagated
    ///   exactly (a remainder shorter than `h` runs the exponential RK4 in
    ///   pieces within its own bound; [`ExactLinearLimits::check`]
    ///   limits the step through the load's series instead).
    /// - `auto`: that of the method it resolves to ([`Self::integration_method`]).
    ///   The moving force on the default track is stable at this bound
    ///   (2.0e-3 s) and unstable at 1.3 times it (tests/integrator_exponential.rs).
    ///   Well below the bound, the step is set by accuracy (V6), not stability.
    pub fn largest_stable_step(&self) -> f64 {
        match self.integration_method() {
            IntegrationMethod::Rk4 => {
                RK4_STABILITY_MARGIN / self.highest_rail_frequency().max(self.coupling_rate())
            }
            IntegrationMethod::ExactLinear => f64::INFINITY,
            _ => RK4_STABILITY_MARGIN / self.support_rate(),
        }
    }

    /// The integrator `solver.method` runs for these parameters: `auto`
    /// resolved to `exact_linear` (the moving force, where
    /// [`ExactLinearLimits::check`] allows it: at most
    /// [`MAX_BLOCK_MODES`] modes per sleeper harmonic and
    /// a step its load series covers) or `exponential_rk4`.
    pub fn integration_method(&self) -> IntegrationMethod {
        match self.solver.method {
            IntegrationMethod::Auto => {
                let t = &self.modelled_track();
                let applies = ExactLinearLimits::check(t.mode_count(), t.sleepers, t.rail_length(), self.solver.step).is_ok();
                // The moving track's window moves and absorbs between the
                // steps of a Runge–Kutta integrator (model.md §2.1).
                let euler_bernoulli = self.track.rail_beam == RailBeam::EulerBernoulli;
                // Per-sleeper supports break its blocks (model.md §2.4).
                let uniform = self.track.sections.is_empty() && self.track.voids.is_empty() || self.track.sleeper_supports().is_none();
                if self.vehicle.model == VehicleModel::MovingForce && applies && self.track.kind == TrackKind::Finite && euler_bernoulli && uniform {
                    IntegrationMethod::ExactLinear
                } else {
                    IntegrationMethod::ExponentialRk4
                }
            }
            method => method,
        }
    }

    /// Fastest rate of the supports and the wheel on their own, 1/s: the
    /// larger of the sleeper on pad and ballast, `sqrt((k_t + k_s)/m_s)` and
    /// `(c_t + c_s)/m_s`; the ballast on ballast, subgrade and shear
    /// (Gershgorin bound of `K`: 4), `sqrt((k_s + k_g + 4k_b)/m_b)` and
    /// `(c_s + c_g + 4c_b)/m_b`; and the wheel on its contact spring at 8
    /// static wheel loads, `sqrt(k_c/m_w)` ([`Self::contact_stiffness`]).
    pub fn support_rate(&self) -> f64 {
        let t = &self.track.bounding_support();
        let sleeper = ((t.railpad_stiffness + t.ballast_stiffness) / t.sleeper_mass)
            .sqrt()
            .max((t.railpad_damping + t.ballast_damping) / t.sleeper_mass);
        let ballast = ((t.ballast_stiffness + t.subgrade_stiffness + 4.0 * t.shear_stiffness) / t.ballast_mass)
            .sqrt()
            .max((t.ballast_damping + t.subgrade_damping + 4.0 * t.shear_damping) / t.ballast_mass);
        let wheel = match self.vehicle.model {
            VehicleModel::MovingForce => 0.0,
            _ => (self.contact_stiffness() / self.vehicle.wheel_mass).sqrt(),
        };
        sleeper.max(ballast).max(wheel)
    }

    /// Tangent stiffness of the contact at 8 static wheel loads (the range
    /// of V4), N/m: `dF/dδ` of the Hertz law, or of the continuous Winkler
    /// bedding `F = (4/3)·sqrt(2R)·K_W·δ^(3/2)`.
    pub fn contact_stiffness(&self) -> f64 {
        let radius = self.vehicle.wheel_radius;
        let load = 8.0 * self.vehicle.largest_static_wheel_load().abs();
        match self.contact.model {
            ContactModel::Hertz => 1.5 * load.cbrt() / self.contact.hertz_constant_for(radius),
            ContactModel::Winkler => {
                let k_w = self.contact.bedding_modulus_for(radius);
                let root = (2.0 * radius).sqrt();
                let delta = (0.75 * load / (root * k_w)).powf(2.0 / 3.0);
                2.0 * root * k_w * delta.sqrt()
            }
        }
    }

    /// Highest unsupported rail mode `ω_n = (nπ/L)²·sqrt(EI/ρS)`, rad/s.
    pub fn highest_rail_frequency(&self) -> f64 {
        let t = &self.modelled_track();
        let beta = t.mode_count() as f64 * std::f64::consts::PI / t.rail_length();
        match t.rail_beam {
            RailBeam::EulerBernoulli => beta * beta * (t.bending_stiffness() / t.rail_mass_per_length()).sqrt(),
            // The shear branch's ω² at the top wavenumber is below the sum
            // of both branches' (the trace of M⁻¹K), which bounds it
            // without the eigenvalues (track::modal::Branches).
            RailBeam::Timoshenko => {
                let (s, b2) = (t.section_shear_stiffness(), beta * beta);
                (s * b2 / t.rail_mass_per_length() + (t.bending_stiffness() * b2 + s) / t.rotary_inertia_per_length()).sqrt()
            }
        }
    }

    /// Fastest rate of the coupling between the rail modes and the rest,
    /// 1/s, as classical RK4 sees it: the larger of
    ///
    /// - the rail pads: damping rate `c_t (λ/M + 1/m_s)` and frequency
    ///   `sqrt(k_t (λ/M + 1/m_s))`, where `M = m_r L/2` is the modal mass and
    ///   `λ = ⌈n/(m+1)⌉·(m+1)/2 ≥ ‖Δ Δᵀ‖` (the modes alias on the sleepers
    ///   with period `2(m+1)` in `k`);
    /// - the contact spring ([`Self::contact_stiffness`]) between the wheel
    ///   and the rail's point mass `m_r L/n`: `sqrt(k_c (n/(m_r L) + 1/m_w))`;
    /// - [`Self::support_rate`].
    pub fn coupling_rate(&self) -> f64 {
        let t = &self.modelled_track();
        let spans = t.sleepers as f64 + 1.0;
        let aliasing = (t.mode_count() as f64 / spans).ceil() * spans / 2.0;
        let modal_mass = t.rail_mass_per_length() * t.rail_length() / 2.0;
        let s = self.track.bounding_support();
        let pad_inverse_mass = aliasing / modal_mass + 1.0 / s.sleeper_mass;
        let pad = (s.railpad_damping * pad_inverse_mass).max((s.railpad_stiffness * pad_inverse_mass).sqrt());
        let contact = match self.vehicle.model {
            VehicleModel::MovingForce => 0.0,
            _ => {
                let inverse_mass = t.mode_count() as f64 / (t.rail_mass_per_length() * t.rail_length()) + 1.0 / self.vehicle.wheel_mass;
                (self.contact_stiffness() * inverse_mass).sqrt()
            }
        };
        pad.max(contact).max(self.support_rate())
    }

    /// Distance of wheel `i` (0-based) behind the front wheel, m.
    pub fn wheel_offset(&self, i: usize) -> f64 {
        self.vehicle.wheel_offset(i)
    }

    /// Half-length of the zone a wheel acts on at the start: the bedding's
    /// (initial, [`ContactParams::initial_half_length`]) half-length for the
    /// Winkler model, 0 for a point contact.
    pub fn contact_half_length(&self) -> f64 {
        match (self.vehicle.model, self.contact.model) {
            (VehicleModel::MovingForce, _) => 0.0,
            (_, ContactModel::Winkler) => self.contact.initial_half_length(self.vehicle.wheel_radius),
            _ => 0.0,
        }
    }
}

/// Why wheel defects are refused with the moving force.
pub const MOVING_FORCE_HAS_NO_WHEEL: &str =
    "with vehicle.model = moving_force: the moving force has no wheel, so they would be ignored; remove them or use vehicle.model = half_car";
