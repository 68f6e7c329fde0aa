//! The coupled wheel–rail–track system: state layout, right-hand side of the
//! first-order ODE, static equilibrium (model.md §6) and outputs (§8).
//!
//! State vector `y` (length `2·n_p + 1`):
//! positions `[q (n) | u (m) | b (m) | vehicle (0, 5, or 10 per car)]`, then the
//! velocities in the same order, then the distance travelled `s`; `u` and `b`
//! are the sleepers' and ballast's sine harmonics `Ŝ Z_s`, `Ŝ Z_b` (model.md
//! §2, [`crate::track::modal::TrackState`]).
//!
//! [`System`] composes the track, the vehicle and the contact patch with
//! its rooms: [`layout`](Layout) (where each block lives in the state),
//! `windows` (the moving track's windows that follow the vehicle),
//! `contact_set` (what evaluating the contact patch needs, and the
//! automatic bedding's growth), `sensors` (where the track holds each
//! wayside sensor) and `workspace` (the right-hand side's scratch). This
//! file holds the composition and the right-hand side; `statics` (the
//! static solve) and `observe` (the outputs) read the composed system, and
//! nothing here depends on them.

mod contact_set;
mod layout;
mod observe;
mod sensors;
mod statics;
mod windows;
mod workspace;

pub use crate::limits::MAX_WHEELS;
pub use contact_set::{PatchEvaluation, HIDDEN_LOAD_TOLERANCE};
pub use layout::Layout;
pub use statics::StaticStats;
pub use windows::{WindowMoves, MAX_WINDOWS};
pub use workspace::{WheelContact, Workspace};

use crate::contact::ContactPatch;
use crate::error::{Error, Result};
use crate::params::{Params, VehicleParams};
use crate::solver::{OdeSystem, Oscillators, SplitOdeSystem};
use crate::track::modal::ModalTrack;
use crate::track::window::TrackWindow;
use crate::vehicle::{ExternalLoads, Vehicle};
use crate::wheel::WheelTread;
use contact_set::ContactSet;
use sensors::Sensors;
use windows::Windows;

/// Time-varying inputs (co-simulation inputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Vehicle speed `v`, m/s.
    pub speed: f64,
    /// Rail surface irregularity under each wheel `r`, m (positive = dip).
    pub rail_irregularity: [f64; MAX_WHEELS],
    /// The forces from outside on the vehicle: the car body's `F_ext` and
    /// each bare wheelset's suspension force, N.
    pub loads: ExternalLoads,
}

/// The coupled system built from validated parameters: the track, the
/// vehicle and the contact patch, composed with the windows that follow the
/// vehicle, the contact set and the sensors.
#[derive(Debug, Clone)]
pub struct System {
    /// The modal rail and its supports.
    pub track: ModalTrack,
    /// The vehicle, or `None` for the moving force.
    pub vehicle: Option<Vehicle>,
    /// The contact points of each wheel.
    pub patch: ContactPatch,
    /// What evaluating the patch needs, and the automatic bedding's growth.
    contact: ContactSet,
    wheel_count: usize,
    radius: f64,
    /// Hertz constant `G`, m/N^(2/3), for the contact stiffness.
    hertz_constant: f64,
    start_position: f64,
    wheel_offsets: Vec<f64>,
    initial_angle: Vec<f64>,
    moving_force: f64,
    /// The vehicle parameters, for the static wheel load.
    vehicle_params: VehicleParams,
    /// Current inputs.
    pub inputs: Inputs,
    layout: Layout,
    oscillators: Oscillators,
    /// The wayside sensors and where the track holds them ([`Self::locate_sensors`]).
    sensors: Sensors,
    /// The moving track's windows and the wheels each carries.
    windows: Windows,
    /// Rail irregularity along the track (docs/model.md §5.1), if any.
    rail_profile: Option<std::sync::Arc<crate::rail::RailProfile>>,
}

impl System {
    /// Builds the system; `params` must have been validated.
    pub fn new(params: &Params) -> Self {
        Self::build(params, None)
    }

    /// The system on the stretch of a sensor passage (model.md §2.1): that
    /// of `params` (a moving track with one window, of the stretch's
    /// sleepers: [`Params::passage_params`]) on a window held with its left
    /// end at track sleeper `origin`.
    pub fn on_stretch(params: &Params, origin: i64) -> Self {
        Self::build(params, Some(origin))
    }

    fn build(params: &Params, held_at: Option<i64>) -> Self {
        let track = ModalTrack::new(&params.modelled_track());
        let v = &params.vehicle;
        let vehicle = Vehicle::new(v);
        let vehicle_dofs = vehicle.as_ref().map_or(0, Vehicle::dofs);
        let wheel_count = v.wheel_count();
        let radius = v.wheel_radius;
        // The contact set and the patch it starts with: installed by `install_patch` below.
        let (contact, patch) = ContactSet::new(params);
        let start_position = v.start_position(&params.track);
        let windows = Windows::new(params, &track, start_position, held_at);
        let blocks = windows.blocks();
        let mut system = System {
            sensors: Sensors::new(params),
            windows,
            rail_profile: params.track.irregularity.as_ref().and_then(|spec| spec.profile.clone()),
            contact,
            patch: ContactPatch::point(),
            layout: Layout {
                modes: blocks * track.modes,
                sleepers: blocks * track.sleepers,
                vehicle: vehicle_dofs,
                blocks,
            },
            oscillators: {
                let (stiffness, damping) = track.mode_stiffness_and_damping();
                Oscillators {
                    positions: 0,
                    velocities: blocks * (track.modes + 2 * track.sleepers) + vehicle_dofs,
                    stiffness: stiffness.iter().map(|k| k / track.modal_mass).cycle().take(blocks * track.modes).collect(),
                    damping: damping.iter().map(|c| c / track.modal_mass).cycle().take(blocks * track.modes).collect(),
                }
            },
            track,
            vehicle,
            wheel_count,
            radius,
            hertz_constant: params.contact.hertz_constant_for(radius),
            start_position,
            wheel_offsets: (0..wheel_count).map(|c| params.wheel_offset(c)).collect(),
            initial_angle: v.initial_angle[..wheel_count].to_vec(),
            moving_force: v.moving_force,
            vehicle_params: v.clone(),
            inputs: Inputs {
                speed: params.speed.0,
                rail_irregularity: [0.0; MAX_WHEELS],
                loads: ExternalLoads { body: v.external_force, suspension: v.suspension_force },
            },
        };
        system.install_patch(patch);
        system.locate_sensors();
        system.refit_oscillators();
        system
    }

    /// Each block's rail modes' own stiffness and damping (the exactly
    /// propagated part, [`SplitOdeSystem::oscillators`]) from its
    /// supports: on the moving track over a varying one each window's
    /// follow the sleepers it stands on, so that every window is split as a
    /// finite track of its sleepers is (model.md §2.4); nothing to do
    /// elsewhere. Allocates nothing.
    fn refit_oscillators(&mut self) {
        if self.windows.all().is_empty() || !self.windows.any_varying_supports(&self.track) {
            return;
        }
        let n = self.track.modes;
        for b in 0..self.layout.blocks {
            let (stiffness, damping) = (&mut self.oscillators.stiffness[b * n..(b + 1) * n], &mut self.oscillators.damping[b * n..(b + 1) * n]);
            self.track.mode_stiffness_and_damping_on(self.windows.supports(b, &self.track), stiffness, damping);
            for (k, c) in stiffness.iter_mut().zip(damping.iter_mut()) {
                *k /= self.track.modal_mass;
                *c /= self.track.modal_mass;
            }
        }
    }

    /// Chooses how the rail under the contact patches is evaluated; the
    /// expansion is used only where it was built (a patch of finite length).
    pub fn set_patch_evaluation(&mut self, evaluation: PatchEvaluation) {
        self.contact.set_evaluation(evaluation);
    }

    /// Whether the Winkler bedding sizes itself (`contact.bedding_half_length`
    /// not given), so that [`Self::grow_patch`] may lengthen it.
    pub fn automatic_bedding(&self) -> bool {
        self.vehicle.is_some() && self.contact.is_automatic()
    }

    /// An estimate of the work of one right-hand side evaluation, in
    /// multiply-adds: the state, the supports of each window (`m²`: their
    /// sine transforms), and each wheel's modes and bedding springs (each
    /// spring's tread, rail and force terms, about eight). It bounds the
    /// work of a communication step before it starts
    /// ([`crate::simulation::Simulation::work_per_substep`]).
    pub fn work_per_evaluation(&self) -> f64 {
        let blocks = self.windows.all().len().max(1) as f64;
        let (m, n) = (self.track.sleepers as f64, self.track.modes as f64);
        let wheels = self.wheel_count as f64;
        // Supports that differ from sleeper to sleeper go through the sleepers:
        // nine products with the DST-I, m²/2 each (model.md §2.4).
        let supports = if self.windows.any_varying_supports(&self.track) { 4.5 * m * m } else { 0.0 };
        self.layout.len() as f64 + blocks * m * m / 8.0 + wheels * (n + 8.0 * self.patch.len() as f64) + blocks * supports
    }

    /// The half-length the bedding springs span now, m (0 for a point contact).
    pub fn bedding_half_length(&self) -> f64 {
        self.patch.half_length()
    }

    /// Lengthens an automatic bedding by half its half-length (rounded up to
    /// whole springs, at the same spacing and stiffness, model.md §5) after
    /// a contact zone reached its outermost spring; at most to the last
    /// spring inside the wheel radius. Returns `false` (nothing changed)
    /// for an explicit bedding or one that cannot grow any more. Every
    /// workspace must then be refitted ([`Self::fit_workspace`]); the state
    /// does not depend on the patch.
    pub fn grow_patch(&mut self) -> bool {
        if !self.automatic_bedding() || self.patch.len() < 2 {
            return false;
        }
        let extra = self.contact.growth(&self.patch);
        if extra == 0 {
            return false;
        }
        self.rebuild_patch(self.contact.extension() + extra);
        true
    }

    /// Springs an automatic bedding has grown by on either side (0: as built).
    pub fn patch_extension(&self) -> usize {
        self.contact.extension()
    }

    /// The most springs an automatic bedding can grow by on either side
    /// (0 for an explicit one).
    pub fn max_patch_extension(&self) -> usize {
        match self.automatic_bedding() && self.patch.len() >= 2 {
            true => self.contact.max_extension(&self.patch),
            false => 0,
        }
    }

    /// Puts an automatic bedding back to `extension` springs on either side
    /// of its start (a restored state's, [`Self::patch_extension`]; at most
    /// [`Self::max_patch_extension`]). Every workspace must then be
    /// refitted ([`Self::fit_workspace`]).
    pub fn set_patch_extension(&mut self, extension: usize) {
        if extension != self.contact.extension() {
            self.rebuild_patch(extension);
        }
    }

    /// The bedding with `extension` springs added on either side of its start.
    fn rebuild_patch(&mut self, extension: usize) {
        let patch = self.contact.extended(extension);
        self.install_patch(patch);
    }

    /// `patch` as the bedding, with its expansion, treads and tables.
    fn install_patch(&mut self, patch: ContactPatch) {
        self.contact.install(&self.track, &patch);
        self.patch = patch;
    }

    /// Resizes the parts of `ws` that depend on the patch after
    /// [`Self::grow_patch`] (its caches of patch values are invalidated).
    pub fn fit_workspace(&self, ws: &mut Workspace) {
        self.contact.fit_workspace(ws, &self.patch, self.wheel_count);
    }

    /// The state layout.
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Number of wheels (1 for the moving force).
    pub fn wheel_count(&self) -> usize {
        self.wheel_count
    }

    /// The tread of wheel `c` (0-based).
    pub fn tread(&self, c: usize) -> &WheelTread {
        self.contact.tread(c)
    }

    /// A workspace sized for this system.
    pub fn workspace(&self) -> Workspace {
        let mut ws = Workspace {
            track: self.track.workspace(),
            shapes: vec![0.0; self.track.modes],
            modal_load: vec![0.0; self.layout.modes],
            load_at: f64::NAN,
            // The patch's parts: sized by `fit_workspace` below.
            patch: Vec::new(),
            point_shapes: vec![vec![0.0; self.track.modes]; self.wheel_count],
            point_shapes_at: vec![f64::NAN; self.wheel_count],
            deficits: Vec::new(),
            deficits_at: Vec::new(),
            lowest_deficit: vec![0.0; self.wheel_count],
            rail: Vec::new(),
            derivative: vec![0.0; self.layout.len()],
            observation_shapes: vec![0.0; self.track.modes],
            observation_point: f64::NAN,
            exhaustive: false,
            contact: vec![WheelContact::default(); self.wheel_count],
        };
        self.fit_workspace(&mut ws);
        ws
    }

    /// Contact point of wheel `c` after travelling `s`, m, in track
    /// coordinates (sleeper `j` at `j·l`; on the finite track the rail's own).
    pub fn wheel_position(&self, c: usize, s: f64) -> f64 {
        self.start_position - self.wheel_offsets[c] + s
    }

    /// Contact point of wheel `c` after travelling `s` on its own block's
    /// rail `[0, L]`, m: [`Self::wheel_position`] less its window's origin.
    pub fn rail_position(&self, c: usize, s: f64) -> f64 {
        self.wheel_position(c, s) - self.block_origin(self.windows.block_of(c))
    }

    /// Track coordinate of block `b`'s rail's left end, m: 0 on the finite
    /// track, the window's origin on the moving track.
    pub fn block_origin(&self, b: usize) -> f64 {
        self.windows.block_origin(b)
    }

    /// The moving track's windows, one per track block; empty on the finite track.
    pub fn windows(&self) -> &[TrackWindow] {
        self.windows.all()
    }

    /// The moving track's first window, `None` on the finite track.
    pub fn window(&self) -> Option<&TrackWindow> {
        self.windows.all().first()
    }

    /// The centre of block `b`'s wheels (midway between its outer ones)
    /// after travelling `s`, track coordinate, m: what its window follows.
    pub fn group_centre(&self, b: usize, s: f64) -> f64 {
        self.windows.group_centre(b, s)
    }

    /// How far the vehicle travels from `s` before a window moves on, m
    /// (infinite on the finite track).
    pub fn distance_to_next_move(&self, s: f64) -> f64 {
        self.windows.distance_to_next_move(s)
    }

    /// Moves each window of the moving track on while its wheels' centre
    /// has passed its next shift point, carrying the state over
    /// ([`TrackWindow::shift`]); returns by how many spacings each moved
    /// (none on the finite track).
    pub fn follow_vehicle(&mut self, y: &mut [f64]) -> WindowMoves {
        let moves = self.windows.follow(y, self.layout, &self.track);
        if moves.any() {
            self.locate_sensors();
            self.refit_oscillators();
        }
        moves
    }

    /// Carries another state of the windows on by `moves`, as
    /// [`Self::follow_vehicle`] did to the current one (the accuracy
    /// control's earlier samples, from which its peak search integrates).
    pub fn carry_over(&mut self, y: &mut [f64], moves: WindowMoves) {
        self.windows.carry_over(y, moves, self.layout, &self.track);
    }

    /// Puts each window where a snapshot's state was taken (`origins`, the
    /// track sleeper index of each window's left end); the finite track
    /// has only `[0]`.
    pub fn set_window_origins(&mut self, origins: &[i64]) -> Result<()> {
        if self.windows.set_origins(origins)? {
            self.locate_sensors();
            self.refit_oscillators();
        }
        Ok(())
    }

    /// The moving track's absorbing layers, once per step of `solver.step`
    /// ([`TrackWindow::absorb`]): nothing on the finite track. `scratch`
    /// holds at least `n` values.
    pub fn absorb(&self, y: &mut [f64], scratch: &mut [f64]) {
        self.windows.absorb(y, scratch, self.layout);
    }

    /// Each window's origin (track sleeper index); `[0]` on the finite track.
    pub fn window_origins(&self) -> Vec<i64> {
        self.windows.origins()
    }

    /// The first window's origin (track sleeper index), or 0 on the finite track.
    pub fn window_origin(&self) -> i64 {
        self.windows.origin()
    }

    /// Block `b`'s sleeper (0-based) nearest the track position `x`,
    /// rounded in track coordinates so that the finite and the moving track
    /// (whatever its origin) pick the same track sleeper.
    fn nearest_sleeper(&self, b: usize, x: f64) -> usize {
        self.windows.nearest_sleeper(b, x, &self.track)
    }

    /// The supports of block `b`'s sleepers where they vary (model.md §2.4):
    /// its window's on the moving track, the track's own on the finite one.
    fn block_supports(&self, b: usize) -> Option<&crate::track::modal::SleeperSupports> {
        self.windows.supports(b, &self.track)
    }

    /// Whether block `b`'s rail holds the track point `x` more than `inset` from its ends.
    fn block_holds(&self, b: usize, x: f64, inset: f64) -> bool {
        self.windows.block_holds(b, x, inset, &self.track)
    }

    /// Whether the track covers the point `x` (track coordinate): some
    /// block's rail holds it outside that window's [`TrackWindow::inset`]
    /// (on the finite track: inside `(0, L)`).
    fn covers(&self, x: f64) -> bool {
        self.windows.covers(x, self.layout.blocks, &self.track)
    }

    /// Each sensor's blocks, mode shapes and nearest sleepers ([`Sensors::locate`]).
    fn locate_sensors(&mut self) {
        self.sensors.locate(&self.track, &self.windows, self.layout.blocks);
    }

    /// Puts the moving track's one window with its left end at track
    /// sleeper `origin`, without moving any state (a sensor passage's track
    /// taking over, model.md §2.1).
    pub fn place_window(&mut self, origin: i64) {
        self.windows.place_first(origin);
        self.locate_sensors();
        self.refit_oscillators();
    }

    /// Puts each moving-track window where it follows its group of bogies
    /// after travelling `s` ([`TrackWindow::new`]'s placement), without moving
    /// any state (the windows taking over after a sensor passage, model.md §2.1).
    pub fn place_windows_for(&mut self, s: f64) {
        self.windows.place_for(s);
        self.locate_sensors();
        self.refit_oscillators();
    }

    /// Carries a state `y` of this system into `out`, a state of `to`: the
    /// same track and vehicle on other windows of the moving track
    /// (model.md §2.1, sensor passages), by the rule of a move
    /// ([`crate::track::window::project`]) where the windows overlap. From
    /// several windows (one per group of bogies, §2.2) onto one, their rails
    /// and supports add up; from one onto several, each takes its share of
    /// the one, split midway between neighbouring groups' centres. The
    /// vehicle and the distance travelled are taken as they are.
    pub fn carry_state_to(&self, y: &[f64], to: &System, out: &mut [f64]) {
        self.windows.carry_state_to(y, self.layout, &self.track, &to.windows, to.layout, &to.track, out);
    }

    /// Carries a state `y` of this system's one window over to the same
    /// window with its left end at track sleeper `origin` (from one sensor
    /// passage's stretch to the next, model.md §2.1), in place; the vehicle
    /// and the distance stay as they are. Does not move the window
    /// ([`Self::place_window`]).
    pub fn move_held_window(&self, y: &mut [f64], origin: i64) {
        self.windows.move_held(y, origin, self.layout, &self.track);
    }

    /// Reports sensor `k` only where `which[k]` (model.md §2.1, sensor
    /// passages: the window that follows the vehicle reports none, each
    /// passage's stretch its own sensors).
    pub fn read_sensors(&mut self, which: &[bool]) {
        self.sensors.read(which);
        self.locate_sensors();
    }

    /// Index of wheel `c`'s displacement `z_w` in the state vector.
    #[inline]
    pub fn wheel_index(&self, c: usize) -> usize {
        self.layout.vehicle_start() + self.vehicle.as_ref().map_or(0, |v| v.wheel_dof(c))
    }

    /// Rotation angle of wheel `c` after travelling `s`, rad.
    pub fn wheel_angle(&self, c: usize, s: f64) -> f64 {
        self.initial_angle[c] + s / self.radius
    }

    /// Rail irregularity `r` under wheel `c` after travelling `s`, m: the
    /// rail profile at the wheel's track position (§5.1) plus the input
    /// `wheel[i].rail_irregularity`.
    pub fn rail_irregularity(&self, c: usize, s: f64) -> f64 {
        let along = self.rail_profile.as_ref().map_or(0.0, |p| p.value(self.wheel_position(c, s)));
        along + self.inputs.rail_irregularity[c]
    }

    /// Writes what the wheel's surface and the rail profile take from the
    /// penetration at every patch point, `e(θ + ξ_i/R) + r_profile(x + ξ_i)`
    /// (the input `wheel[i].rail_irregularity` is added by the caller):
    /// both are functions of the distance travelled alone.
    fn surface_deficits(&self, c: usize, s: f64, angle: f64, out: &mut [f64]) {
        self.contact.patch_tread(c).deficits(angle, out);
        if let Some(profile) = &self.rail_profile {
            profile.add_under_patch(self.wheel_position(c, s), &self.patch.offsets, out);
        }
    }

    /// Wheel `c`'s surface deficits under the patch at angle `angle` into
    /// the workspace ([`Self::surface_deficits`]) with their lowest.
    fn refresh_deficits(&self, c: usize, s: f64, angle: f64, ws: &mut Workspace) {
        self.surface_deficits(c, s, angle, &mut ws.deficits[c]);
        ws.deficits_at[c] = angle;
        // A rail raised under the patch lowers the deficits below the
        // tread's own bound: the scan for loaded springs needs the lowest.
        ws.lowest_deficit[c] = match self.rail_profile {
            Some(_) => ws.deficits[c].iter().copied().fold(f64::INFINITY, f64::min),
            None => self.contact.patch_tread(c).lowest_deficit(),
        };
    }

    /// The static load `P_w` of wheel `c` (model.md §3) with the external
    /// loads as they were at initialization, N: the load every ratio output
    /// divides by. Fixed for the run, so that a ratio recorded at one time
    /// keeps its meaning whatever `body.external_force` or
    /// `wheel[i].suspension_force` do later (issue 27).
    pub fn static_wheel_load(&self, c: usize) -> f64 {
        self.vehicle_params.static_wheel_load(c)
    }

    /// The external loads `P_w` is defined with ([`Self::static_wheel_load`]), N.
    pub fn initial_loads(&self) -> ExternalLoads {
        ExternalLoads { body: self.vehicle_params.external_force, suspension: self.vehicle_params.suspension_force }
    }

    /// Sets the external loads `P_w` is defined with (a restored snapshot's).
    pub(crate) fn set_initial_loads(&mut self, loads: &ExternalLoads) {
        self.vehicle_params.external_force = loads.body;
        self.vehicle_params.suspension_force = loads.suspension;
    }

    /// Static load of wheel `c` with the current external loads, N: what
    /// the static equilibrium balances (not the ratios' `P_w`).
    fn current_static_load(&self, c: usize) -> f64 {
        let loads = &self.inputs.loads;
        self.vehicle_params.static_wheel_load_with(loads.body, loads.suspension[c])
    }

    /// The largest of the wheels' [`Self::current_static_load`], N (the
    /// static solve's force scale).
    fn largest_current_static_load(&self) -> f64 {
        (0..self.wheel_count).map(|c| self.current_static_load(c)).fold(f64::NEG_INFINITY, f64::max)
    }

    /// Contact stiffness `dF/dδ = 1.5·F^{1/3}/G` of the Hertz law at force
    /// `force`, N/m; the bedding follows the same curve (V4).
    pub fn contact_stiffness(&self, force: f64) -> f64 {
        1.5 * force.max(0.0).cbrt() / self.hertz_constant
    }

    /// Embedded error estimate of each wheel's penetration `z_w − z_r(x_c)`
    /// after a Runge–Kutta step `h` that ended at `y`, m: `h/6` times the
    /// difference of the penetration rates of the step's last stage
    /// (`last_stage`) and of `y` ([`crate::step_control`]). Zero for the
    /// moving force, whose load does not depend on the state.
    pub fn penetration_errors(&self, y: &[f64], last_stage: &[f64], h: f64, ws: &Workspace) -> [f64; MAX_WHEELS] {
        let mut errors = [0.0; MAX_WHEELS];
        if self.vehicle.is_none() {
            return errors;
        }
        let lay = self.layout;
        let np = lay.positions();
        let s = y[lay.distance()];
        for (c, error) in errors.iter_mut().enumerate().take(self.wheel_count) {
            let x = self.rail_position(c, s);
            let modal = lay.modal_range(self.windows.block_of(c));
            let (modal_end, modal_stage) = (&y[np + modal.start..np + modal.end], &last_stage[np + modal.start..np + modal.end]);
            // The last stage stood where the step ends: its mode shapes at
            // the wheel are usually still in the workspace.
            let rail = match ws.mode_shapes_near(c, x) {
                Some(shapes) => shapes.iter().zip(modal_stage.iter().zip(modal_end)).map(|(phi, (a, b))| phi * (a - b)).sum(),
                None => self.track.displacement_difference_at(modal_stage, modal_end, x),
            };
            let w = np + self.wheel_index(c);
            *error = h / 6.0 * ((last_stage[w] - y[w]) - rail).abs();
        }
        errors
    }

    /// Checks that every wheel and bedding point lies inside the rail at `s`.
    pub fn check_on_track(&self, s: f64, t: f64) -> Result<()> {
        let half = self.patch.offsets.last().copied().unwrap_or(0.0);
        for c in 0..self.wheel_count {
            let x = self.rail_position(c, s);
            let inside = if self.vehicle.is_some() {
                x - half > 0.0 && x + half < self.track.length
            } else {
                (0.0..=self.track.length).contains(&x)
            };
            if !inside {
                let what = if self.vehicle.is_some() { format!("wheel[{}]", c + 1) } else { "the moving force".into() };
                let reach = if self.vehicle.is_some() { half } else { 0.0 };
                return Err(Error::LeftTrack { what, position: x, reach, rail_length: self.track.length, t });
            }
        }
        Ok(())
    }

    /// Contact of wheel `c` at state `y`: adds its load to `ws.modal_load`
    /// and records the result in `ws.contact[c]`.
    fn wheel_contact(&self, c: usize, y: &[f64], ws: &mut Workspace) {
        let lay = self.layout;
        let s = y[lay.distance()];
        let own = lay.modal_range(self.windows.block_of(c));
        let modal = &y[own.clone()];
        let x_c = self.rail_position(c, s);
        let Some(_) = self.vehicle else {
            // Moving force: a prescribed load at one point.
            self.track.mode_shapes(x_c, &mut ws.shapes);
            for (l, phi) in ws.modal_load[own].iter_mut().zip(&ws.shapes) {
                *l += self.moving_force * phi;
            }
            ws.contact[c] = WheelContact { force: self.moving_force, penetration: 0.0, edge_loaded: false, rail_displacement: f64::NAN };
            return;
        };
        let z_w = y[self.wheel_index(c)];
        // Everything in the penetration but the rail: δ_i = base_i − z_r(x_c + ξ_i).
        let angle = self.wheel_angle(c, s);
        if angle.to_bits() != ws.deficits_at[c].to_bits() {
            self.refresh_deficits(c, s, angle, ws);
        }
        let approach = z_w - self.inputs.rail_irregularity[c];
        self.contact.wheel_contact(c, &self.patch, &self.track, x_c, approach, modal, own, ws);
    }

    /// The contact of every wheel at state `y` into `ws.contact` (and their
    /// loads into the workspace's modal load), without the rest of the
    /// right-hand side.
    pub fn evaluate_contacts(&self, y: &[f64], ws: &mut Workspace) {
        ws.load_at = f64::NAN;
        ws.modal_load.fill(0.0);
        for c in 0..self.wheel_count {
            self.wheel_contact(c, y, ws);
        }
    }
}

impl System {
    /// The right-hand side, with (`rail_bending`) or without the rail modes'
    /// own stiffness and damping; without, the modal position rates are zero.
    fn evaluate(&self, y: &[f64], dy: &mut [f64], ws: &mut Workspace, rail_bending: bool) {
        let lay = self.layout;
        let np = lay.positions();
        if rail_bending {
            dy[..np].copy_from_slice(&y[np..2 * np]);
        } else {
            dy[..lay.modes].fill(0.0);
            dy[lay.modes..np].copy_from_slice(&y[np + lay.modes..2 * np]);
        }
        if self.vehicle.is_none() {
            // The moving force's load depends on its position only: the
            // same bits give the same load.
            let x = self.rail_position(0, y[lay.distance()]);
            if x.to_bits() != ws.load_at.to_bits() {
                ws.modal_load.fill(0.0);
                self.wheel_contact(0, y, ws);
                ws.load_at = x;
            }
        } else {
            ws.load_at = f64::NAN;
            ws.modal_load.fill(0.0);
            for c in 0..self.wheel_count {
                self.wheel_contact(c, y, ws);
            }
        }
        let (_, acc) = dy.split_at_mut(np);
        let (acc, rest) = acc.split_at_mut(lay.vehicle_start());
        for b in 0..lay.blocks {
            self.track.accelerations_on(
                self.block_supports(b),
                self.layout.block_state(y, 0, b),
                self.layout.block_state(y, np, b),
                &ws.modal_load[lay.modal_range(b)],
                &mut ws.track,
                self.layout.block_accelerations(acc, b),
                rail_bending,
            );
        }
        if let Some(vehicle) = &self.vehicle {
            let (v0, n) = (lay.vehicle_start(), lay.vehicle);
            let contact = &ws.contact;
            vehicle.accelerations(
                &y[v0..v0 + n],
                &y[np + v0..np + v0 + n],
                |c| contact[c].force,
                &self.inputs.loads,
                &mut rest[..n],
            );
        }
        dy[lay.distance()] = self.inputs.speed;
    }
}

impl OdeSystem for System {
    type Workspace = Workspace;

    fn rhs(&self, y: &[f64], dy: &mut [f64], ws: &mut Workspace) {
        self.evaluate(y, dy, ws, true);
    }

    /// The distance travelled: its rate is the step's speed.
    fn clock(&self) -> Option<usize> {
        Some(self.layout.distance())
    }
}

impl SplitOdeSystem for System {
    /// Each rail mode on its own: bending plus the pads' diagonal share,
    /// `ω_k² = (EI (kπ/L)⁴ L/2 + k_t d_k)/(m_r L/2)`, `c_k = (2 ζ_r ω_k m_r L/2 + c_t d_k)/(m_r L/2)`
    /// (`d_k = Σ_j Δ_jk²`). Keeping the pad damping in the exactly propagated
    /// part damps every mode inside the propagator, which removes the
    /// resonances of an exponential integrator at `h·ω_k ≈ 2π`.
    fn oscillators(&self) -> &Oscillators {
        &self.oscillators
    }

    fn nonlinear_rhs(&self, y: &[f64], dy: &mut [f64], ws: &mut Workspace) {
        self.evaluate(y, dy, ws, false);
    }
}

#[cfg(test)]
mod tests {
    use crate::track::window::{project, Block, TrackWindow};

    /// [`project`] onto the same window one spacing on is the move, and a
    /// held stretch that holds a window takes its rail as it is there (a
    /// test of `track::window` that needs the system above it, so it lives
    /// here).
    #[test]
    fn projecting_one_spacing_on_is_the_move() {
        let mut p = crate::params::Params::default();
        p.track.kind = crate::params::TrackKind::Moving;
        p.vehicle.initial_position = Some(30.0);
        let system = crate::system::System::new(&p);
        let (layout, track) = (system.layout(), &system.track);
        let window = system.window().unwrap().clone();
        let mut y: Vec<f64> = (0..layout.len()).map(|i| ((i * 7919) % 1000) as f64 * 1e-6 - 5e-4).collect();
        let mut moved = window.clone();
        let mut shifted = y.clone();
        moved.shift(&mut shifted, layout, track, 0);
        let mut projected = y.clone();
        let block = |window| Block { window, track, layout, index: 0 };
        project(block(&window), &y, block(&moved), &mut projected, &|_| 1.0, false);
        let worst = shifted.iter().zip(&projected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-12, "projection and move differ by {worst:e}");
        // Into a held stretch of 61 sleepers that holds the window: the rail
        // over the window's middle and its sleepers there are the same.
        let mut q = p.clone();
        q.track.window_sleepers = Some(61);
        let stretch_system = crate::system::System::new(&q);
        let stretch = TrackWindow::held(61, 0.6, stretch_system.track.modes, window.origin() - 15, 8.0, 1e-4);
        let mut z = vec![0.0; stretch_system.layout().len()];
        y[layout.modal_range(0)].iter_mut().enumerate().for_each(|(k, v)| *v = 1e-4 / (1.0 + k as f64).powi(3));
        let into = Block { window: &stretch, track: &stretch_system.track, layout: stretch_system.layout(), index: 0 };
        project(block(&window), &y, into, &mut z, &|_| 1.0, false);
        for x in [window.origin_position() + 5.0, window.origin_position() + 9.9, window.origin_position() + 14.0] {
            let a = track.displacement_at(&y[layout.modal_range(0)], x - window.origin_position());
            let b = stretch_system.track.displacement_at(&z[stretch_system.layout().modal_range(0)], x - stretch.origin_position());
            // To the stretch's modal resolution (the same per metre as the window's).
            assert!((a - b).abs() < 1e-4 * a.abs(), "rail at {x}: {a} in the window, {b} in the stretch");
        }
    }
}
