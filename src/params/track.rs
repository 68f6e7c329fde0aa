//! The track's parameters (model.md §2, §2.1, §2.2, paper Table 1): rail,
//! rail pads, sleepers, ballast and subgrade; which track the vehicle runs
//! on; the moving track's window and its sensor passages; the rail
//! irregularity along the track.

use super::irregularity::IrregularitySpec;
use super::sections::{SleeperSupport, SupportsAlong, TrackSection, TrackVoid};
use super::ranges::{
    count, in_range, within, Range, AREA, DAMPING, DENSITY, POISSON_RATIO, RAIL_DAMPING_RATIO, SECOND_MOMENT, SHEAR_STIFFNESS, SLEEPER_SPACING,
    STIFFNESS, TRACK_MASS, YOUNGS_MODULUS,
};
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Track: rail, rail pads, sleepers, ballast and subgrade (model.md §2, paper Table 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackParams {
    /// Young's modulus of the rail `E`, N/m². Default 210e9 (Table 1).
    pub youngs_modulus: f64,
    /// Second moment of area of the rail `I`, m⁴. Default 3.05e-5 (UIC60, Table 1).
    pub second_moment: f64,
    /// Cross-section area of the rail `S`, m². Default 0.007686 (UIC60, Table 1).
    pub area: f64,
    /// Rail density `ρ`, kg/m³. Default 7700 (Table 1).
    pub density: f64,
    /// Poisson's ratio `ν`, –. Default 0.3 (Table 1; unused by an Euler–Bernoulli rail).
    pub poisson_ratio: f64,
    /// Sleeper spacing `l`, m. Default 0.6 (Table 1).
    pub sleeper_spacing: f64,
    /// Number of sleepers `m`; the rail has `m + 1` spans. Default 14 (Table 1).
    pub sleepers: usize,
    /// Number of assumed sine modes `n`. Default `None` = three per span,
    /// `3·(m+1)` (45 on the default 14 sleepers; paper §2), twelve per span
    /// for the Timoshenko rail ([`DEFAULT_TIMOSHENKO_MODES_PER_SPAN`]): the modes follow
    /// the sleepers unless given ([`Self::mode_count`]). At least
    /// [`MIN_MODES_PER_SPAN`] per span, `2·(m+1)`, unless
    /// [`Self::allow_under_resolved_modes`].
    pub modes: Option<usize>,
    /// Rail pad stiffness `k_t`, N/m. Default 1.2e8 (Table 1).
    pub railpad_stiffness: f64,
    /// Rail pad damping `c_t`, N·s/m. Default 1.24e5 (Table 1).
    pub railpad_damping: f64,
    /// Half sleeper mass `m_s`, kg. Default 237 (Table 1).
    pub sleeper_mass: f64,
    /// Ballast stiffness `k_s`, N/m. Default 2.4e8 (Table 1).
    pub ballast_stiffness: f64,
    /// Ballast damping `c_s`, N·s/m. Default 5.88e4 (Table 1).
    pub ballast_damping: f64,
    /// Ballast mass `m_b`, kg. Default 683 (Table 1, as printed; see model.md §12).
    pub ballast_mass: f64,
    /// Subgrade stiffness `k_g`, N/m. Default 6.5e7 (Table 1).
    pub subgrade_stiffness: f64,
    /// Subgrade damping `c_g`, N·s/m. Default 3.12e4 (Table 1).
    pub subgrade_damping: f64,
    /// Ballast shear stiffness `k_b`, N/m. Default 7.84e7 (Table 1).
    pub shear_stiffness: f64,
    /// Ballast shear damping `c_b`, N·s/m. Default 8.0e4 (Table 1).
    pub shear_damping: f64,
    /// Modal damping ratio `ζ_r` of the rail, –. Default 0 (extension, not in the paper).
    pub rail_damping_ratio: f64,
    /// The rail's beam theory: `euler_bernoulli` (default, the paper's) or
    /// `timoshenko` (shear deformation and rotary inertia `ρI`; model.md §2.3).
    pub rail_beam: RailBeam,
    /// Shear modulus of the rail `G`, N/m², for the Timoshenko rail. Default
    /// 81e9 (rail steel, `E/(2(1+ν))` with ν = 0.3).
    pub shear_modulus: f64,
    /// Shear coefficient `κ` of the rail section, –, for the Timoshenko rail.
    /// Default 0.4 (a rail section; 5/6 is a rectangle's).
    pub shear_coefficient: f64,
    /// Which track the vehicle runs on: `finite` (default: the paper's
    /// pinned rail of `track.sleepers`) or `moving` (a window of the same
    /// track that follows the vehicle, so runs have no length limit;
    /// model.md §2.1, [`crate::track::window`]).
    pub kind: TrackKind,
    /// `moving` only: the least length of track kept between every wheel's
    /// contact zone and each end of the window, m. Default
    /// [`DEFAULT_WINDOW_MARGIN`]; in [`WINDOW_MARGIN`].
    pub window_margin: f64,
    /// `moving` only: sleepers in the window. Default `None`: the fewest that
    /// keep `track.window_margin` ([`Params::window_sleepers`](super::Params::window_sleepers)); a given
    /// number must keep it too.
    pub window_sleepers: Option<usize>,
    /// `moving` only: what one window follows: `wheel_group` (default: one
    /// window per group of wheels closer than `track.window_margin` to the
    /// next, model.md §2.2) or `vehicle` (one window for all wheels).
    pub window_per: WindowPer,
    /// `moving` only: sleepers of the stretch of track each sensor passage
    /// runs on (model.md §2.1, "Sensor passages"): while the vehicle passes
    /// a sensor it rides a stretch of this many sleepers centred on the
    /// sensor, which stays where it is, instead of the window that follows
    /// it. 0: no passages, the sensors are read from the window. Default
    /// [`DEFAULT_PASSAGE_SLEEPERS`]; 0 or in [`PASSAGE_SLEEPERS`]. Used where
    /// it is at least twice one window for the whole vehicle
    /// ([`Params::passage_sleepers`](super::Params::passage_sleepers)).
    pub passage_sleepers: usize,
    /// Rust API only (not in scenario files or the FMU): accept fewer than
    /// [`MIN_MODES_PER_SPAN`] modes per span, for convergence studies that
    /// show the under-resolution (V3 runs `n = 15` on 14 sleepers). Default false.
    #[serde(skip)]
    pub allow_under_resolved_modes: bool,
    /// Rail irregularity along the track (docs/model.md §5.1,
    /// `[track.irregularity]`); default none. Must be loaded
    /// ([`crate::rail::IrregularitySpec::load`]) before validation.
    pub irregularity: Option<IrregularitySpec>,
    /// Ranges of the track with support properties of their own
    /// (`[[track.sections]]`, model.md §2.4, [`TrackSection`]); default none.
    pub sections: Vec<TrackSection>,
    /// Hanging sleepers (`[[track.voids]]`, model.md §2.4, [`TrackVoid`]); default none.
    pub voids: Vec<TrackVoid>,
}

/// `track.sleepers`: `1..=MAX_SLEEPERS`.
pub const SLEEPERS: Range = Range::integers(1, MAX_SLEEPERS);

/// `track.modes` when given: `1..=MAX_MODES` (and at least [`MIN_MODES_PER_SPAN`] per span).
pub const MODES: Range = Range::integers(1, MAX_MODES);

/// Assumed modes per span when `track.modes` is not given (paper §2).
pub const DEFAULT_MODES_PER_SPAN: usize = 3;

/// Assumed modes (wavenumbers) per span of the Timoshenko rail when
/// `track.modes` is not given (model.md §2.3). Its deflection under a point
/// force has a kink (the shear force jumps), so its sine coefficients fall
/// only as `1/k²` and the series converges as `1/n`, where the
/// Euler–Bernoulli rail's converges as `1/n³`: on the default track the
/// static deflection under a point force at mid-span is 0.89 % low with 3
/// per span, 0.26 % with 12 (against the Timoshenko FE rail, 32 elements
/// per span), and the 1 mm CRF's peak at 120 km/h 4.3 % high with 3, 1.2 %
/// with 12 (against the modal rail at 24 per span and a tenth of the step;
/// tests/timoshenko_modal.rs, `study_crf_modes_per_span`).
pub const DEFAULT_TIMOSHENKO_MODES_PER_SPAN: usize = 12;

/// Fewest assumed modes per span `track.modes` may give. With fewer the rail
/// is under-resolved: the static deflection under a load at mid-span
/// (V1-style, against the FE rail with 16 elements per span) is 1.6–1.8 % low
/// with one mode per span, 0.32 % with two and 0.04 % with three, on 14 and
/// on 100 sleepers alike; 45 modes on 100 sleepers (0.45 per span) are 11.7 % low.
pub const MIN_MODES_PER_SPAN: usize = 2;

/// Most sleepers `track.sleepers` may give.
pub const MAX_SLEEPERS: usize = 2000;

/// Most assumed modes `track.modes` may give: the default three per span on
/// the longest track.
pub const MAX_MODES: usize = DEFAULT_MODES_PER_SPAN * (MAX_SLEEPERS + 1);

impl Default for TrackParams {
    fn default() -> Self {
        TrackParams {
            youngs_modulus: 210e9,
            second_moment: 3.05e-5,
            area: 0.007686,
            density: 7700.0,
            poisson_ratio: 0.3,
            sleeper_spacing: 0.6,
            sleepers: 14,
            modes: None,
            railpad_stiffness: 1.2e8,
            railpad_damping: 1.24e5,
            sleeper_mass: 237.0,
            ballast_stiffness: 2.4e8,
            ballast_damping: 5.88e4,
            ballast_mass: 683.0,
            subgrade_stiffness: 6.5e7,
            subgrade_damping: 3.12e4,
            shear_stiffness: 7.84e7,
            shear_damping: 8.0e4,
            rail_damping_ratio: 0.0,
            rail_beam: RailBeam::EulerBernoulli,
            shear_modulus: 81e9,
            shear_coefficient: 0.4,
            kind: TrackKind::Finite,
            window_margin: DEFAULT_WINDOW_MARGIN,
            window_sleepers: None,
            window_per: WindowPer::WheelGroup,
            passage_sleepers: DEFAULT_PASSAGE_SLEEPERS,
            allow_under_resolved_modes: false,
            irregularity: None,
            sections: Vec::new(),
            voids: Vec::new(),
        }
    }
}

impl TrackParams {
    /// Rail length `L = (m+1)·l`, m.
    pub fn rail_length(&self) -> f64 {
        (self.sleepers as f64 + 1.0) * self.sleeper_spacing
    }

    /// Number of assumed sine modes `n`: `track.modes` if given, else
    /// [`DEFAULT_MODES_PER_SPAN`] per span, `3·(m+1)`
    /// ([`DEFAULT_TIMOSHENKO_MODES_PER_SPAN`] for the Timoshenko rail).
    pub fn mode_count(&self) -> usize {
        let per_span = match self.rail_beam {
            RailBeam::EulerBernoulli => DEFAULT_MODES_PER_SPAN,
            RailBeam::Timoshenko => DEFAULT_TIMOSHENKO_MODES_PER_SPAN,
        };
        self.modes.unwrap_or_else(|| per_span.saturating_mul(self.sleepers.saturating_add(1)))
    }

    /// Rail mass per unit length `m_r = ρ·S`, kg/m.
    pub fn rail_mass_per_length(&self) -> f64 {
        self.density * self.area
    }

    /// Shear stiffness of the rail section `κGA`, N.
    pub fn section_shear_stiffness(&self) -> f64 {
        self.shear_coefficient * self.shear_modulus * self.area
    }

    /// Rotary inertia per unit length `ρI`, kg·m.
    pub fn rotary_inertia_per_length(&self) -> f64 {
        self.density * self.second_moment
    }

    /// Bending stiffness `EI`, N·m².
    pub fn bending_stiffness(&self) -> f64 {
        self.youngs_modulus * self.second_moment
    }

    /// Position of sleeper `j` (1-based), m.
    pub fn sleeper_position(&self, j: usize) -> f64 {
        j as f64 * self.sleeper_spacing
    }

    /// The supports of a sleeper outside every section (model.md §2 Table 1 values as given).
    pub fn own_support(&self) -> SleeperSupport {
        SleeperSupport {
            railpad_stiffness: self.railpad_stiffness,
            railpad_damping: self.railpad_damping,
            sleeper_mass: self.sleeper_mass,
            ballast_stiffness: self.ballast_stiffness,
            ballast_damping: self.ballast_damping,
            ballast_mass: self.ballast_mass,
            subgrade_stiffness: self.subgrade_stiffness,
            subgrade_damping: self.subgrade_damping,
            shear_stiffness: self.shear_stiffness,
            shear_damping: self.shear_damping,
            gap: None,
        }
    }

    /// Every sleeper's supports (sleeper `j` at index `j − 1`) with the
    /// sections and voids applied, or `None` where they are all
    /// [`Self::own_support`] (model.md §2.4): the finite track's. For
    /// validated parameters.
    pub fn sleeper_supports(&self) -> Option<Vec<SleeperSupport>> {
        if self.kind == TrackKind::Moving || self.sections.is_empty() && self.voids.is_empty() {
            return None;
        }
        super::sections::sleeper_supports(self.own_support(), &self.sections, &self.voids, self.sleepers, self.sleeper_spacing)
    }

    /// The supports of every sleeper of the moving track, which its windows
    /// take as they move (model.md §2.4), or `None` where they are all
    /// [`Self::own_support`] and none hangs, and on the finite track
    /// ([`Self::sleeper_supports`]).
    pub fn supports_along(&self) -> Option<SupportsAlong> {
        if self.kind == TrackKind::Finite {
            return None;
        }
        Some(SupportsAlong::new(self.own_support(), &self.sections, &self.voids, self.sleeper_spacing)).filter(|a| !a.is_uniform())
    }

    /// The stiffest, most damped and lightest supports of any sleeper, field
    /// by field (the track's own where it is uniform): what bounds the
    /// integrators' steps (`Params::support_rate`, `Params::coupling_rate`).
    pub fn bounding_support(&self) -> SleeperSupport {
        if let Some(along) = self.supports_along() {
            return along.bounding();
        }
        match self.sleeper_supports() {
            None => self.own_support(),
            Some(all) => super::sections::bounding(&all),
        }
    }

    /// Checks every field; the error names the first parameter out of range.
    pub fn validate(&self) -> Result<()> {
        within("track.youngs_modulus", self.youngs_modulus, YOUNGS_MODULUS, "N/m²")?;
        within("track.second_moment", self.second_moment, SECOND_MOMENT, "m⁴")?;
        within("track.area", self.area, AREA, "m²")?;
        within("track.density", self.density, DENSITY, "kg/m³")?;
        in_range("track.poisson_ratio", self.poisson_ratio, POISSON_RATIO, "in (-1, 0.5)")?;
        within("track.sleeper_spacing", self.sleeper_spacing, SLEEPER_SPACING, "m")?;
        count("track.sleepers", self.sleepers, SLEEPERS)?;
        if self.kind == TrackKind::Finite {
            // The moving track's modes are checked on its window (`Params::validate`).
            self.validate_modes()?;
        }
        within("track.railpad_stiffness", self.railpad_stiffness, STIFFNESS, "N/m")?;
        within("track.railpad_damping", self.railpad_damping, DAMPING, "N·s/m")?;
        within("track.sleeper_mass", self.sleeper_mass, TRACK_MASS, "kg")?;
        within("track.ballast_stiffness", self.ballast_stiffness, STIFFNESS, "N/m")?;
        within("track.ballast_damping", self.ballast_damping, DAMPING, "N·s/m")?;
        within("track.ballast_mass", self.ballast_mass, TRACK_MASS, "kg")?;
        within("track.subgrade_stiffness", self.subgrade_stiffness, STIFFNESS, "N/m")?;
        within("track.subgrade_damping", self.subgrade_damping, DAMPING, "N·s/m")?;
        within("track.shear_stiffness", self.shear_stiffness, SHEAR_STIFFNESS, "N/m")?;
        within("track.shear_damping", self.shear_damping, DAMPING, "N·s/m")?;
        in_range("track.rail_damping_ratio", self.rail_damping_ratio, RAIL_DAMPING_RATIO, "in [0, 1)")?;
        // Checked whatever the beam, so that a bad value never waits for `timoshenko`.
        within("track.shear_modulus", self.shear_modulus, SHEAR_MODULUS, "N/m²")?;
        in_range("track.shear_coefficient", self.shear_coefficient, SHEAR_COEFFICIENT, "in (0, 1]")?;
        // Checked whatever the kind, so that a bad value never waits for `moving`.
        in_range("track.window_margin", self.window_margin, WINDOW_MARGIN, "in [0.6, 50] m")?;
        if let Some(given) = self.window_sleepers {
            count("track.window_sleepers", given, WINDOW_SLEEPERS)?;
        }
        if self.passage_sleepers != 0 && !PASSAGE_SLEEPERS.contains(self.passage_sleepers as f64) {
            return Err(Error::invalid("track.passage_sleepers", self.passage_sleepers, &format!("0 (no sensor passages) or an integer in 40..={MAX_WINDOW_SLEEPERS}")));
        }
        // The moving track's sleepers go on beyond `track.sleepers`.
        let extent = (self.kind == TrackKind::Finite).then_some(self.sleepers);
        super::sections::validate(&self.sections, &self.voids, extent, self.sleeper_spacing)?;
        if let Some(spec) = &self.irregularity {
            spec.validate()?;
            match &spec.profile {
                None => {
                    return Err(Error::invalid("track.irregularity", "not loaded", "a loaded profile (IrregularitySpec::load)"))
                }
                Some(p) if p.values.iter().any(|r| r.is_nan() || r.abs() >= 0.05) => {
                    return Err(Error::invalid("track.irregularity", &p.source, "|r| < 0.05 m at every sample"))
                }
                Some(_) => {}
            }
        }
        Ok(())
    }

    /// A given `track.modes` within `1..=MAX_MODES` and at least
    /// [`MIN_MODES_PER_SPAN`] per span (the default, three per span, always is).
    pub(crate) fn validate_modes(&self) -> Result<()> {
        let Some(given) = self.modes else { return Ok(()) };
        let m = self.sleepers;
        let least = MIN_MODES_PER_SPAN * (m + 1);
        count("track.modes", given, MODES)?;
        if given < least && !self.allow_under_resolved_modes {
            return Err(Error::invalid(
                "track.modes",
                given,
                &format!(
                    "at least {MIN_MODES_PER_SPAN} per span, {MIN_MODES_PER_SPAN}·(track.sleepers + 1) = {least} for track.sleepers = {m}: \
                     fewer under-resolve the rail (its static deflection under a load at mid-span is 1.6–1.8 % low with 1 mode per span, \
                     0.3 % with 2 and 0.04 % with 3; the Timoshenko rail's converges more slowly, model.md §2.3); leave track.modes out for the default \
                     {DEFAULT_MODES_PER_SPAN} per span ({}; {DEFAULT_TIMOSHENKO_MODES_PER_SPAN} for the Timoshenko rail)",
                    DEFAULT_MODES_PER_SPAN * (m + 1)
                ),
            ));
        }
        Ok(())
    }
}

/// Which track the vehicle runs on (model.md §2, §2.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrackKind {
    /// The paper's pinned rail of `track.sleepers` sleepers (FMI code 0).
    Finite,
    /// A window of the track that follows the vehicle (FMI code 1).
    Moving,
}

/// The rail's beam theory (model.md §2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RailBeam {
    /// Euler–Bernoulli: bending only, one sine mode per wavenumber (FMI
    /// code 0; the paper's rail).
    EulerBernoulli,
    /// Timoshenko: shear deformation (`κGA`) and rotary inertia (`ρI`), two
    /// modes per wavenumber, the bending and the shear branch (FMI code 1).
    Timoshenko,
}

impl RailBeam {
    /// The name used in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            RailBeam::EulerBernoulli => "euler_bernoulli",
            RailBeam::Timoshenko => "timoshenko",
        }
    }
}

/// `track.shear_modulus`: `(0, 1e13]` N/m².
pub const SHEAR_MODULUS: Range = super::ranges::positive_up_to(1e13);

/// `track.shear_coefficient`: `(0, 1]`.
pub const SHEAR_COEFFICIENT: Range = Range { min: Some(0.0), min_open: true, max: Some(1.0), max_open: false };

/// What one window of the moving track follows (model.md §2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WindowPer {
    /// One window per group of wheels closer than `track.window_margin` to
    /// the next (FMI code 0): a bogie, or the two bogies at a joint of two
    /// cars; the half car and the moving force are one group. The cost of a
    /// wheel does not grow with the train.
    WheelGroup,
    /// One window for the whole vehicle (FMI code 1).
    Vehicle,
}

/// Default `track.window_margin`, m: against a 144 m finite track
/// (tests/moving_track.rs) the contact force history stays within 0.29 % of
/// the peak with it, the sensors' rail displacement and pad force within
/// 0.60 % (0.43 % and 0.82 % at 6 m, 0.20 % and 0.46 % at 9 m; model.md §2.1).
pub const DEFAULT_WINDOW_MARGIN: f64 = 8.0;

/// `track.window_margin`: `[0.6, 50]` m.
pub const WINDOW_MARGIN: Range = Range::closed(0.6, 50.0);

/// Most sleepers in the moving track's window: 400 (240 m at the default
/// spacing), enough for a train of 8 full cars (192 m from the first to the last wheel) with the
/// default margin (351 sleepers). Its shift projection is `n × n` and built
/// by a quadrature of `16·m` points, `O(n² m)`: 0.5 s and 3 MB at 200
/// sleepers with three modes per span, about 8 times that at 400.
pub const MAX_WINDOW_SLEEPERS: usize = 400;

/// Default `track.passage_sleepers`: 159 (96 m). On a passage entered on
/// the way every sensor signal, the rail acceleration too, is within 0.52 %
/// of its peak on a 959-sleeper finite track with the rail damped by
/// `ζ_r` = 0.001 (0.89 % over other starts and flat angles); undamped, all
/// but the rail acceleration a third of a bay on (the CRF's 0.27–1.37 %, the
/// round wheel's 1.6–2.2 %, which no finite track pins down: it depends on
/// where the run started); the window's
/// alone: 1.30–1.52 % for the CRF. model.md §2.1.
pub const DEFAULT_PASSAGE_SLEEPERS: usize = 159;

/// `track.passage_sleepers` other than 0: `40..=MAX_WINDOW_SLEEPERS`.
pub const PASSAGE_SLEEPERS: Range = Range::integers(40, MAX_WINDOW_SLEEPERS);

/// `track.window_sleepers` when given: `1..=MAX_WINDOW_SLEEPERS`.
pub const WINDOW_SLEEPERS: Range = Range::integers(1, MAX_WINDOW_SLEEPERS);
