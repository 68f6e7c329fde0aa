//! The moving track (`track.kind = "moving"`, model.md §2.1): a window of
//! the discretely supported track of §2 that follows the vehicle.
//!
//! The window is the paper's pinned rail of `m` sleepers and length
//! `L = (m+1)·l`, placed on an unbounded track whose sleeper `j` stands at
//! `x = j·l` (as on the finite track): its left end is at `o·l` for an integer
//! origin `o`, its sleeper `i` (1-based) is the track's sleeper `o + i`.
//! The vehicle's centre (midway between its outer wheels) is kept within
//! half a spacing of the window's middle: when it passes `o·l + L/2 + l/2`,
//! the window moves on by one spacing (`o → o + 1`) and its state is carried
//! over exactly where the two windows overlap:
//!
//! - sleeper and ballast `i + 1` become `i`; the new last sleeper and its
//!   ballast enter at rest;
//! - the rail `w(x) = Σ q_k sin(kπx/L)` becomes, in the new coordinate
//!   `x' = x − l`, `w(x' + l)` on `[0, L − l]` and 0 on the new last span;
//!   its modal coordinates (and velocities) are the projection
//!   `q' = P q`, `P_kj = (2/L) ∫_0^{L−l} sin(jπ(x'+l)/L) sin(kπx'/L) dx'`.
//!
//! The one approximation is that the track beyond the window is at rest:
//! the pinned ends, the rail that leaves the window behind the vehicle and
//! the track that enters it ahead. With `track.window_margin` of track on
//! either side of the vehicle this is small, and it is measured against a
//! long finite track in tests/moving_track.rs.

use std::sync::Arc;

use crate::system::Layout;
use crate::params::SupportsAlong;
use crate::track::modal::{Branches, ModalTrack, SleeperSupports};

/// The window's place on the track and the projection that moves it.
#[derive(Debug, Clone)]
pub struct TrackWindow {
    /// Track sleeper index of the window's left end (the window spans
    /// `[origin·l, origin·l + L]`).
    origin: i64,
    spacing: f64,
    length: f64,
    modes: usize,
    /// `P`, row-major `n × n`: new modal coordinates from the old ones
    /// (the same for every window of a track: shared).
    projection: Arc<[f64]>,
    /// The modal coordinates being projected.
    scratch: Vec<f64>,
    /// The taper at each sleeper of the moved window.
    support_taper: Vec<f64>,
    /// `A` of [`absorber_blocks`], one step's absorption of the rail
    /// velocities in the absorbing end zones, `q̇ ← q̇ − A q̇`, as its two
    /// parity blocks: the zones lie symmetrically about the window's middle,
    /// where modes `k` and `j` of different parity are odd against each
    /// other, so `A_kj = 0` for odd `k + j`. Row-major, modes 1, 3, 5, …
    /// then modes 2, 4, 6, … (half the work, and small enough for the L1 cache).
    absorber: Arc<[Vec<f64>; 2]>,
    /// Width of each absorbing end zone, m.
    absorber_width: f64,
    /// The time one absorption covers ([`ABSORB_EVERY`] steps), s.
    absorber_step: f64,
    /// A passage stretch (model.md §2.1): it stays where it was placed.
    held: bool,
    /// The Timoshenko rail's rotation, moved and absorbed beside the
    /// deflection ([`Self::with_branches`]); `None`: Euler–Bernoulli.
    rotation: Option<Arc<RotationOperators>>,
    /// The supports of the window's sleepers where the track varies
    /// (model.md §2.4): they are the ground's, so they change as the window
    /// moves ([`Self::with_supports`]); `None`: every sleeper the track's own.
    supports: Option<WindowSupports>,
}

/// A moving window's sleepers' own supports and the track's they come from.
#[derive(Debug, Clone)]
struct WindowSupports {
    along: Arc<SupportsAlong>,
    sleepers: SleeperSupports,
}

/// What moves and absorbs the Timoshenko rail's cross-section rotation
/// `ψ = Σ r_k cos(kπx/L)` (model.md §2.3): the modes are taken apart into
/// deflection `q` and rotation `r` ([`Branches`]), each moved by its own
/// projection and absorbed by its own layer, and put together again.
#[derive(Debug)]
struct RotationOperators {
    branches: Branches,
    /// `P^c_kj = (2/L) ∫_0^{L−l} τ(x) cos(jπ(x+l)/L) cos(kπx/L) dx`, row-major `n × n`.
    projection: Vec<f64>,
    /// The absorbing layer on the rotation rates, as [`TrackWindow::absorber`].
    absorber: [Vec<f64>; 2],
}

impl TrackWindow {
    /// A window of `sleepers` sleepers at `spacing` with `modes` rail modes,
    /// placed so that the vehicle centre at `centre` (track coordinate, m)
    /// lies within half a spacing of its middle; `margin` is the least
    /// track kept beside the vehicle (the absorbing zones take at most half
    /// of it) and `step` the integration step the absorption is applied at.
    pub fn new(sleepers: usize, spacing: f64, modes: usize, centre: f64, margin: f64, step: f64) -> Self {
        let mut window = TrackWindow {
            projection: shift_projection(sleepers, modes, spacing, Shape::Sine).into(),
            support_taper: (1..=sleepers).map(|j| taper(j as f64 * spacing, sleepers as f64 * spacing, taper_width(spacing))).collect(),
            held: false,
            ..Self::held(sleepers, spacing, modes, 0, margin, step)
        };
        window.origin = window.origin_for(centre);
        window
    }

    /// A window that stays with its left end at track sleeper `origin`
    /// (a sensor passage's stretch, model.md §2.1): the absorbing ends of
    /// [`Self::new`], and no projection, as it never moves.
    pub fn held(sleepers: usize, spacing: f64, modes: usize, origin: i64, margin: f64, step: f64) -> Self {
        let absorber_width = ABSORBER_WIDTH.min(margin / 2.0);
        TrackWindow {
            origin,
            spacing,
            length: (sleepers as f64 + 1.0) * spacing,
            modes,
            projection: Arc::from(Vec::new()),
            absorber: Arc::new(absorber_blocks(sleepers, modes, spacing, absorber_width, ABSORB_EVERY as f64 * step, Shape::Sine)),
            absorber_width,
            absorber_step: ABSORB_EVERY as f64 * step,
            held: true,
            support_taper: Vec::new(),
            scratch: vec![0.0; (4 * modes).max(sleepers)],
            rotation: None,
            supports: None,
        }
    }

    /// This window on a track whose supports vary along it (`along`, model.md
    /// §2.4; `None`: they do not): its sleeper `i` takes the supports of
    /// track sleeper `origin + i`, wherever the window is placed or moved.
    pub fn with_supports(self, along: Option<Arc<SupportsAlong>>, track: &ModalTrack) -> Self {
        let supports = along.map(|along| {
            let sleepers = (1..=track.sleepers as i64).map(|i| along.at(self.origin + i)).collect();
            WindowSupports { sleepers: track.supports_of(sleepers), along }
        });
        TrackWindow { supports, ..self }
    }

    /// The supports of the window's sleepers where the track varies, `None`
    /// where every sleeper has the track's own.
    pub(crate) fn supports(&self) -> Option<&SleeperSupports> {
        self.supports.as_ref().map(|s| &s.sleepers)
    }

    /// The same window with every sleeper's and ballast block's mass the
    /// given ones, if its supports vary (the static solve's twin,
    /// [`crate::track::modal::ModalTrack::with_uniform_support_masses`]).
    pub(crate) fn with_support_masses(&self, sleeper_mass: f64, ballast_mass: f64) -> Option<Self> {
        let s = self.supports.as_ref().filter(|s| s.sleepers.has_varying_masses())?;
        let supports = Some(WindowSupports { along: s.along.clone(), sleepers: s.sleepers.with_masses(sleeper_mass, ballast_mass) });
        Some(TrackWindow { supports, ..self.clone() })
    }

    /// Gives each sleeper the supports of the track sleeper under it now.
    fn refit_supports(&mut self) {
        let origin = self.origin;
        if let Some(s) = &mut self.supports {
            let along = &s.along;
            s.sleepers.refill(|j| Some(along.at(origin + j as i64 + 1)));
        }
    }

    /// This window for the Timoshenko rail of `branches` (model.md §2.3):
    /// the rotation moves and is absorbed with the deflection.
    pub fn with_branches(self, branches: &Branches) -> Self {
        let (sleepers, n) = (((self.length / self.spacing).round() as usize).saturating_sub(1), self.modes);
        let step = self.absorber_step;
        let rotation = RotationOperators {
            branches: branches.clone(),
            projection: if self.held { Vec::new() } else { shift_projection(sleepers, n, self.spacing, Shape::Cosine) },
            absorber: absorber_blocks(sleepers, n, self.spacing, self.absorber_width, step, Shape::Cosine),
        };
        TrackWindow { rotation: Some(Arc::new(rotation)), ..self }
    }

    /// The same window (sharing its projection and absorber) placed for
    /// a vehicle centre at `centre` as [`Self::new`] places it.
    pub fn placed_for(&self, centre: f64) -> Self {
        self.placed_at(self.origin_for(centre))
    }

    /// The same window with its left end at track sleeper `origin`.
    pub fn placed_at(&self, origin: i64) -> Self {
        let mut window = TrackWindow { origin, ..self.clone() };
        window.refit_supports();
        window
    }

    /// The origin that keeps a vehicle centre at `centre` within half a
    /// spacing of the window's middle.
    fn origin_for(&self, centre: f64) -> i64 {
        ((centre - self.length / 2.0 + self.spacing / 2.0) / self.spacing).floor() as i64
    }

    /// Track sleeper index of the window's left end.
    pub fn origin(&self) -> i64 {
        self.origin
    }

    /// Track coordinate of the window's left end, m.
    pub fn origin_position(&self) -> f64 {
        self.origin as f64 * self.spacing
    }

    /// Puts the window's left end at track sleeper `origin` without moving
    /// any state (for restoring a snapshot, whose state is in that window).
    pub fn set_origin(&mut self, origin: i64) {
        self.origin = origin;
        self.refit_supports();
    }

    /// Distance from either end of the window within which it does not
    /// report the track, m: the absorbing zones, and at least the
    /// [`TAPER_SPANS`] spans its moves taper.
    pub fn inset(&self) -> f64 {
        taper_width(self.spacing).max(self.absorber_width)
    }

    /// Absorbs one step's share of the waves in the window's end zones:
    /// `q̇ ← q̇ − A q̇` on the rail's modal velocities (`velocities`, the
    /// track's modes), `scratch` of at least `n` values (`3n` for the
    /// Timoshenko rail, whose deflection and rotation rates are absorbed
    /// each by its own layer).
    pub fn absorb(&self, velocities: &mut [f64], scratch: &mut [f64]) {
        let n = self.modes;
        match &self.rotation {
            None => absorb_parity_blocks(&self.absorber, n, velocities, scratch),
            Some(rotation) => {
                let (q, rest) = scratch.split_at_mut(n);
                let (r, rest) = rest.split_at_mut(n);
                rotation.branches.deflection_of(velocities, q);
                rotation.branches.rotation_of(velocities, r);
                absorb_parity_blocks(&self.absorber, n, q, rest);
                absorb_parity_blocks(&rotation.absorber, n, r, rest);
                rotation.branches.modal_of(q, r, velocities);
            }
        }
    }

    /// Track position the vehicle centre reaches when the window moves on
    /// (never, for a held one).
    pub fn next_shift_at(&self) -> f64 {
        match self.held {
            true => f64::INFINITY,
            false => self.origin_position() + self.length / 2.0 + self.spacing / 2.0,
        }
    }

    /// The origin at which this window would hold a vehicle centre at
    /// `centre` ([`Self::new`]'s placement).
    pub fn origin_holding(&self, centre: f64) -> i64 {
        self.origin_for(centre)
    }

    /// Whether a window with its left end at track sleeper `origin` holds
    /// the vehicle centre at `centre` where this one keeps it: within
    /// `[L/2 − l/2, L/2 + l/2)` of the left end (up to rounding), or up to
    /// one spacing beyond, where the state is that of a window whose move
    /// is due and is made at the start of the next step (model.md §2.1:
    /// the outputs at a communication point come before the move).
    pub fn holds(&self, origin: i64, centre: f64) -> bool {
        if self.held {
            return origin == self.origin;
        }
        let u = centre - origin as f64 * self.spacing;
        let slack = 1e-9 * self.spacing;
        u >= self.length / 2.0 - self.spacing / 2.0 - slack && u < self.length / 2.0 + 1.5 * self.spacing + slack
    }

    /// Moves the window on by one sleeper spacing, carrying the track part
    /// of the state `y` (positions and velocities) over.
    pub fn shift(&mut self, y: &mut [f64], layout: Layout, track: &ModalTrack, block: usize) {
        self.carry_over(y, layout, track, block);
        self.origin += 1;
        if let Some(s) = &mut self.supports {
            s.sleepers.shift(s.along.at(self.origin + track.sleepers as i64));
        }
    }

    /// Carries a state of the window over to the window one spacing on
    /// (without moving this one): for states kept beside the current one.
    /// `block` is the window's block of the state ([`Layout::modal_range`]).
    pub fn carry_over(&mut self, y: &mut [f64], layout: Layout, track: &ModalTrack, block: usize) {
        let np = layout.positions();
        let n = self.modes;
        for offset in [0, np] {
            let modal = layout.modal_range(block);
            let q = &mut y[offset + modal.start..offset + modal.end];
            match &self.rotation {
                None => {
                    let old = &mut self.scratch[..n];
                    old.copy_from_slice(q);
                    for (k, out) in q.iter_mut().enumerate() {
                        *out = crate::track::modal::dot(&self.projection[k * n..(k + 1) * n], old);
                    }
                }
                Some(rotation) => {
                    let (old, new) = self.scratch.split_at_mut(2 * n);
                    let (old_q, old_r) = old.split_at_mut(n);
                    let (new_q, new_r) = new[..2 * n].split_at_mut(n);
                    rotation.branches.deflection_of(q, old_q);
                    rotation.branches.rotation_of(q, old_r);
                    for k in 0..n {
                        new_q[k] = crate::track::modal::dot(&self.projection[k * n..(k + 1) * n], old_q);
                        new_r[k] = crate::track::modal::dot(&rotation.projection[k * n..(k + 1) * n], old_r);
                    }
                    rotation.branches.modal_of(new_q, new_r, q);
                }
            }
            for range in [layout.sleeper_range(block), layout.ballast_range(block)] {
                // The supports move at the sleepers, not in their harmonics.
                let harmonics = &mut y[offset + range.start..offset + range.end];
                let m = harmonics.len();
                let at_sleepers = &mut self.scratch[..m];
                track.support_transform(harmonics, at_sleepers);
                at_sleepers.copy_within(1.., 0);
                if let Some(last) = at_sleepers.last_mut() {
                    *last = 0.0;
                }
                // The supports are tapered with the rail above them, so that
                // no pad or ballast spring is strained by the move.
                for (j, value) in at_sleepers.iter_mut().enumerate() {
                    *value *= self.support_taper[j];
                }
                track.support_transform(at_sleepers, harmonics);
            }
        }
    }
}

/// One track block of a state: its window, the track it is a window of,
/// the state's layout and the block's index in it.
#[derive(Debug, Clone, Copy)]
pub struct Block<'a> {
    /// Where the block's track lies.
    pub window: &'a TrackWindow,
    /// The track (its modes and sleepers) the window is of.
    pub track: &'a ModalTrack,
    /// The state's layout.
    pub layout: Layout,
    /// The block's index in it.
    pub index: usize,
}

/// Carries the track part of block `from` of the state `from_y` into block
/// `to` of `to_y`, positions and velocities: the rule of a move (module
/// doc) for any two windows of the same track construction whose sleepers
/// are the same track's, at any origins and of any lengths. Where the two
/// windows overlap, the rail and the supports are tapered over
/// [`TAPER_SPANS`] spans at both ends of the overlap, multiplied by
/// `share(x)` (track coordinate `x`: a window's share of a rail that several
/// carry, model.md §2.2; 1 otherwise) and projected on `to`'s modes; the
/// rest of `to` is at rest. `add`: added to what `to_y` holds there (one
/// track from several), else in its place. A window projected one spacing
/// on, onto itself, is [`TrackWindow::shift`]. Allocates (it runs when a
/// sensor passage begins or ends, model.md §2.1).
pub fn project(from: Block<'_>, from_y: &[f64], to: Block<'_>, to_y: &mut [f64], share: &dyn Fn(f64) -> f64, add: bool) {
    let l = from.window.spacing;
    let (from_window, to_window) = (from.window, to.window);
    // The overlap, in whole spans: track sleeper indices of its ends.
    let start = from_window.origin.max(to_window.origin);
    let end = (from_window.origin + from.track.sleepers as i64 + 1).min(to_window.origin + to.track.sleepers as i64 + 1);
    let spans = (end - start).max(0) as usize;
    let extent = spans as f64 * l;
    let (nodes, weights) = gauss_legendre(POINTS_PER_SPAN);
    let (from_np, to_np) = (from.layout.positions(), to.layout.positions());
    let (from_modes, to_modes) = (from.layout.modal_range(from.index), to.layout.modal_range(to.index));
    let n_to = to_window.modes;
    for (from_offset, to_offset) in [(0, 0), (from_np, to_np)] {
        let q_from = &from_y[from_offset + from_modes.start..from_offset + from_modes.end];
        // The deflection on `to`'s sines and, for the Timoshenko rail, the
        // rotation on its cosines.
        let mut q_to = vec![0.0; n_to];
        let mut r_to = vec![0.0; if to.track.branches.is_some() { n_to } else { 0 }];
        let (mut sines, mut cosines) = (vec![0.0; n_to], vec![0.0; n_to]);
        for span in 0..spans {
            for (&u, &w) in nodes.iter().zip(&weights) {
                let local = (span as f64 + (u + 1.0) / 2.0) * l;
                let x = start as f64 * l + local;
                let weight = w * l / 2.0 * taper(local, extent, taper_width(l)) * share(x) * 2.0 / to_window.length;
                if weight == 0.0 {
                    continue;
                }
                let rail = from.track.displacement_at(q_from, x - from_window.origin_position());
                crate::track::modal::sin_cos_series(x - to_window.origin_position(), to_window.length, &mut sines, &mut cosines);
                for (out, phi) in q_to.iter_mut().zip(&sines) {
                    *out += weight * rail * phi;
                }
                if !r_to.is_empty() {
                    let rotation = from.track.rotation_at(q_from, x - from_window.origin_position());
                    for (out, c) in r_to.iter_mut().zip(&cosines) {
                        *out += weight * rotation * c;
                    }
                }
            }
        }
        if let Some(branches) = &to.track.branches {
            let mut modal = vec![0.0; to.track.modes];
            branches.modal_of(&q_to, &r_to, &mut modal);
            q_to = modal;
        }
        let target = &mut to_y[to_offset + to_modes.start..to_offset + to_modes.end];
        for (t, q) in target.iter_mut().zip(&q_to) {
            *t = if add { *t + q } else { *q };
        }
        let ranges = [
            (from.layout.sleeper_range(from.index), to.layout.sleeper_range(to.index)),
            (from.layout.ballast_range(from.index), to.layout.ballast_range(to.index)),
        ];
        for (from_range, to_range) in ranges {
            let mut at_from = vec![0.0; from.track.sleepers];
            from.track.support_transform(&from_y[from_offset + from_range.start..from_offset + from_range.end], &mut at_from);
            let mut at_to = vec![0.0; to.track.sleepers];
            for (i, value) in at_to.iter_mut().enumerate() {
                // `to`'s sleeper i + 1 is the track's sleeper to.origin + i + 1.
                let track_sleeper = to_window.origin + i as i64 + 1;
                let j = track_sleeper - from_window.origin - 1;
                if (0..from.track.sleepers as i64).contains(&j) && track_sleeper > start && track_sleeper < end {
                    let x = track_sleeper as f64 * l;
                    *value = at_from[j as usize] * taper((track_sleeper - start) as f64 * l, extent, taper_width(l)) * share(x);
                }
            }
            let mut harmonics = vec![0.0; to.track.sleepers];
            to.track.support_transform(&at_to, &mut harmonics);
            let target = &mut to_y[to_offset + to_range.start..to_offset + to_range.end];
            for (t, h) in target.iter_mut().zip(&harmonics) {
                *t = if add { *t + h } else { *h };
            }
        }
    }
}

/// A smooth step: 0 for `u ≤ 0`, 1 for `u ≥ 1`, between them
/// `f(u)/(f(u) + f(1−u))`, `f(u) = e^{−1/u}` (all derivatives 0 at both ends).
pub fn smooth_step(u: f64) -> f64 {
    let f = |u: f64| if u <= 0.0 { 0.0 } else { (-1.0 / u).exp() };
    let u = u.clamp(0.0, 1.0);
    let (a, b) = (f(u), f(1.0 - u));
    a / (a + b)
}

/// Gauss–Legendre points per span of the projection's quadrature: its
/// integrands are the products of two rail modes (at most six half waves
/// per span with three modes per span) and the taper, integrated to about
/// 1e-12 with 16 points.
const POINTS_PER_SPAN: usize = 16;

/// Spans at each end of the shifted rail over which [`taper`] takes it to 0.
pub const TAPER_SPANS: usize = 3;

/// The projection `P` of the rail shifted by one spacing onto the modes
/// (module doc), row-major `n × n`, with the shifted shape tapered to 0 over
/// the [`TAPER_SPANS`] outermost spans at both ends:
/// `P_kj = (2/L) ∫_0^{L−l} τ(x) sin(jπ(x+l)/L) sin(kπx/L) dx`.
///
/// The taper is what keeps the projection from ringing: the shifted rail
/// does not vanish at the new left end (it is the old rail at sleeper 1)
/// and has a kink where the new last span starts; projected as they are,
/// both leave coefficients that decay only like `1/k` and `1/k²`, and the
/// highest modes (whose accelerations weigh `ω_k² ∝ k⁴`) then ring through
/// the whole window. Tapered with a function all of whose derivatives
/// vanish at its ends, the coefficients decay faster than any power, and
/// what changes is the rail within three spans of the window's ends, where
/// the window takes the track to be at rest anyway.
fn shift_projection(sleepers: usize, modes: usize, spacing: f64, shape: Shape) -> Vec<f64> {
    let length = (sleepers as f64 + 1.0) * spacing;
    let (nodes, weights) = gauss_legendre(POINTS_PER_SPAN);
    let shifted_length = sleepers as f64 * spacing;
    let points = sleepers * POINTS_PER_SPAN;
    // new[k, i] = weight_i τ(x_i) sin(kπx_i/L) (2/L), old[i, j] = sin(jπ(x_i + l)/L).
    let mut new = nalgebra::DMatrix::<f64>::zeros(modes, points);
    let mut old = nalgebra::DMatrix::<f64>::zeros(points, modes);
    for span in 0..sleepers {
        for (p, (&u, &w)) in nodes.iter().zip(&weights).enumerate() {
            let i = span * POINTS_PER_SPAN + p;
            let x = (span as f64 + (u + 1.0) / 2.0) * spacing;
            let weight = w * spacing / 2.0 * taper(x, shifted_length, taper_width(spacing)) * 2.0 / length;
            for k in 0..modes {
                let beta = (k + 1) as f64 * std::f64::consts::PI / length;
                new[(k, i)] = weight * shape.at(beta * x);
                old[(i, k)] = shape.at(beta * (x + spacing));
            }
        }
    }
    let product = new * old;
    let mut p = vec![0.0; modes * modes];
    for k in 0..modes {
        for j in 0..modes {
            p[k * modes + j] = product[(k, j)];
        }
    }
    p
}

/// The absorbing layer acts once every this many steps, with that many
/// steps' absorption: a quarter of the cost of every step (its `n × n`
/// product was 9 % of a long run's time every second step). The layer's
/// diffusivity was chosen at this interval: every step or every second step
/// moves the errors of model.md §2.1 by up to 0.07 % of their peaks (the
/// top modes cross a 3 m zone in 0.3 ms, less than four steps), every 8th
/// step raises the rail acceleration's by 0.1–0.5 %.
pub const ABSORB_EVERY: u64 = 4;

/// Width of the absorbing zone at each end of the window, m (at most half
/// `track.window_margin`): about two bending wavelengths of the rail at
/// 1 kHz (1.4 m).
pub const ABSORBER_WIDTH: f64 = 3.0;

/// Largest diffusivity of the absorbing layer, at the window's ends, m²/s:
/// a wave of wavenumber `β` there is damped at the rate `D β²`, 1000 1/s at
/// 5 rad/m (1.3 kHz on the default rail), 9900 1/s at the top mode of three
/// per span (15.7 rad/m, 12.8 kHz): the short waves, which cross the 3 m
/// zones in a fraction of a millisecond (10 km/s at 12.8 kHz), are taken as
/// well as the long ones, which a steep rate would reflect. Chosen by the
/// window error of tests/moving_track.rs (model.md §2.1): 0.7 or 1.5 times
/// as much leaves the mid-bay rail acceleration error 0.1–0.4 % of its peak
/// higher.
pub const ABSORBER_DIFFUSIVITY: f64 = 40.0;

/// The absorbing layer: between steps, over the time `t` of
/// [`ABSORB_EVERY`] steps, the rail velocity follows
/// `∂v/∂t = ∂/∂ξ (D(ξ) ∂v/∂ξ)` in the zones within `W` of either end,
/// `D = D_max ((W − d)/W)²` (`d` the distance to the end, `D_max` =
/// [`ABSORBER_DIFFUSIVITY`]) and 0 between them: a wave of wavenumber `β` is
/// damped at `D β²`. On the modes this is `q̇ ← e^{−tΣ} q̇`, applied as
/// `q̇ ← q̇ − A q̇` with `A = I − e^{−tΣ}` and the rate operator
/// `Σ_kj = β_k β_j (2/L) ∫ D cos(β_k ξ) cos(β_j ξ) dξ` (Galerkin, by parts:
/// the modes vanish at both ends). `Σ = CᵀC` with `C` the `p × n` matrix of
/// the quadrature points in the zones, so `A` comes from the eigenvalues of
/// the smaller of `CCᵀ` (`p × p`: `A = Cᵀ h(CCᵀ) C`, `h(x) = (1 − e^{−tx})/x`)
/// and `CᵀC` (`n × n`: `A = V (1 − e^{−tΛ}) Vᵀ`), exact at any `t`. `Σ` is
/// symmetric and positive semi-definite, so `e^{−tΣ}` is a contraction: the
/// layer never adds energy. Modes of different parity do not couple (the
/// zones are symmetric about the middle, where `cos(β_k ξ)` is odd for odd
/// `k` and even for even `k`): `A` is computed and returned as its two
/// parity blocks, `[modes 1, 3, …; modes 2, 4, …]`, each row-major.
fn absorber_blocks(sleepers: usize, modes: usize, spacing: f64, width: f64, step: f64, shape: Shape) -> [Vec<f64>; 2] {
    let c = absorber_points(sleepers, modes, spacing, width, shape);
    std::array::from_fn(|parity| {
        let part = c.select_columns(&(parity..modes).step_by(2).collect::<Vec<_>>());
        // Small spacings put more points in the zones than there are modes.
        let block = one_minus_exponential(&part, step, part.nrows() < part.ncols());
        // Row-major (nalgebra stores columns; the block is symmetric anyway).
        block.transpose().as_slice().to_vec()
    })
}

/// `C` of [`absorber_blocks`]: `C_ik = sqrt(w_i D(ξ_i) 2/L) β_k cos(β_k ξ_i)`
/// over the quadrature points `ξ_i` (weights `w_i`) of the spans that reach
/// into a zone.
fn absorber_points(sleepers: usize, modes: usize, spacing: f64, width: f64, shape: Shape) -> nalgebra::DMatrix<f64> {
    let length = (sleepers as f64 + 1.0) * spacing;
    let (nodes, weights) = gauss_legendre(POINTS_PER_SPAN);
    let spans = sleepers + 1;
    // Only the spans that reach into a zone contribute.
    let zone_spans: Vec<usize> = (0..spans).filter(|&i| (i as f64) * spacing < width || ((i + 1) as f64) * spacing > length - width).collect();
    let points = zone_spans.len() * POINTS_PER_SPAN;
    let mut c = nalgebra::DMatrix::<f64>::zeros(points, modes);
    for (z, &span) in zone_spans.iter().enumerate() {
        for (p, (&u, &w)) in nodes.iter().zip(&weights).enumerate() {
            let i = z * POINTS_PER_SPAN + p;
            let x = (span as f64 + (u + 1.0) / 2.0) * spacing;
            let d = x.min(length - x);
            let diffusivity = if d < width { ABSORBER_DIFFUSIVITY * ((width - d) / width).powi(2) } else { 0.0 };
            let root = (w * spacing / 2.0 * diffusivity * 2.0 / length).sqrt();
            for k in 0..modes {
                let beta = (k + 1) as f64 * std::f64::consts::PI / length;
                c[(i, k)] = root * beta * shape.slope_at(beta * x);
            }
        }
    }
    c
}

/// `I − e^{−t CᵀC}` for a `p × n` matrix `C`, through the eigenvalues of
/// `CCᵀ` (`through_points`: `Cᵀ h(CCᵀ) C`, `h(x) = (1 − e^{−tx})/x`) or of
/// `CᵀC`; the same matrix either way, the cheaper when `p < n` or `p > n`.
fn one_minus_exponential(c: &nalgebra::DMatrix<f64>, t: f64, through_points: bool) -> nalgebra::DMatrix<f64> {
    if through_points {
        let small = nalgebra::SymmetricEigen::new(c * c.transpose());
        let h = small.eigenvalues.map(|x| if x * t > 1e-12 { -(-x * t).exp_m1() / x } else { t });
        c.transpose() * (&small.eigenvectors * nalgebra::DMatrix::from_diagonal(&h) * small.eigenvectors.transpose()) * c
    } else {
        let whole = nalgebra::SymmetricEigen::new(c.transpose() * c);
        let decay = whole.eigenvalues.map(|x| -(-x.max(0.0) * t).exp_m1());
        &whole.eigenvectors * nalgebra::DMatrix::from_diagonal(&decay) * whole.eigenvectors.transpose()
    }
}

/// The functions a field on the window is a series of: the deflection's
/// sines, the Timoshenko rotation's cosines (model.md §2.3).
#[derive(Debug, Clone, Copy)]
enum Shape {
    Sine,
    Cosine,
}

impl Shape {
    fn at(self, angle: f64) -> f64 {
        match self {
            Shape::Sine => angle.sin(),
            Shape::Cosine => angle.cos(),
        }
    }

    /// The derivative's shape (its sign is squared away in the absorber's `CᵀC`):
    /// `cos` for the sines, `sin` for the cosines, which vanish at the
    /// window's ends, where the absorber's integration by parts needs it.
    fn slope_at(self, angle: f64) -> f64 {
        match self {
            Shape::Sine => angle.cos(),
            Shape::Cosine => angle.sin(),
        }
    }
}

/// `v ← v − A v` for the absorber `A` of [`absorber_blocks`] given by its
/// parity blocks, on the `n` values `v`; `scratch` of at least `⌈n/2⌉`.
fn absorb_parity_blocks(absorber: &[Vec<f64>; 2], n: usize, velocities: &mut [f64], scratch: &mut [f64]) {
    for (parity, block) in absorber.iter().enumerate() {
        // Modes parity + 1, parity + 3, …: gathered, multiplied, scattered back.
        let size = (n - parity).div_ceil(2);
        let (gathered, _) = scratch.split_at_mut(size);
        for (g, v) in gathered.iter_mut().zip(velocities[parity..n].iter().step_by(2)) {
            *g = *v;
        }
        for (row, v) in velocities[parity..n].iter_mut().step_by(2).enumerate() {
            *v -= crate::track::modal::dot(&block[row * size..(row + 1) * size], gathered);
        }
    }
}

/// Length over which the moved rail is tapered at each end, m.
fn taper_width(spacing: f64) -> f64 {
    TAPER_SPANS as f64 * spacing
}

/// 1 inside `[width, extent − width]`, rising from 0 at `x = 0` and falling
/// to 0 at `x = extent` through the smooth step `f(u)/(f(u) + f(1−u))`,
/// `f(u) = e^{−1/u}`, whose derivatives all vanish at both ends.
fn taper(x: f64, extent: f64, width: f64) -> f64 {
    smooth_step(x.min(extent - x) / width)
}

/// Nodes and weights of the `n`-point Gauss–Legendre rule on `[−1, 1]`
/// (Newton's method on the Legendre polynomial from the usual cosine guesses).
fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut derivative = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            derivative = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / derivative;
            x -= dx;
            if dx.abs() < 1e-15 {
                break;
            }
        }
        nodes[i] = x;
        weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
    (nodes, weights)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::modal::TrackState;

    /// `P` against the integral done by the midpoint rule.
    #[test]
    fn the_projection_is_the_tapered_shifted_rail_on_the_modes() {
        let (m, n, l) = (9usize, 30usize, 0.6);
        let p = shift_projection(m, n, l, Shape::Sine);
        let length = (m as f64 + 1.0) * l;
        let c = length - l;
        let pieces = 400_000;
        for (k, j) in [(1, 1), (3, 7), (30, 29), (12, 12), (5, 25)] {
            let dx = c / pieces as f64;
            let integral: f64 = (0..pieces)
                .map(|i| {
                    let x = (i as f64 + 0.5) * dx;
                    let shapes = (j as f64 * std::f64::consts::PI * (x + l) / length).sin() * (k as f64 * std::f64::consts::PI * x / length).sin();
                    taper(x, c, taper_width(l)) * shapes
                })
                .sum::<f64>()
                * dx
                * 2.0
                / length;
            let got = p[(k - 1) * n + (j - 1)];
            assert!((got - integral).abs() < 1e-9, "P[{k},{j}] = {got}, integral {integral}");
        }
    }

    /// The absorber leaves a rail bent only in the middle alone, takes a
    /// share of one bent in an end zone, more of short waves than of long
    /// ones, and never adds energy.
    #[test]
    fn the_absorber_acts_in_the_end_zones_only() {
        let (m, n, l, h) = (29usize, 90usize, 0.6, 1e-4);
        let length = (m as f64 + 1.0) * l;
        let t = ABSORB_EVERY as f64 * h;
        // The whole A, from its parity blocks and from all modes at once:
        // the modes of different parity do not couple (the all-modes
        // eigenproblem's rounding is well under 1e-12 of the largest entry).
        let blocks = absorber_blocks(m, n, l, ABSORBER_WIDTH, t, Shape::Sine);
        let mut a = vec![0.0; n * n];
        for (parity, block) in blocks.iter().enumerate() {
            let size = (n - parity).div_ceil(2);
            for r in 0..size {
                for q in 0..size {
                    a[(parity + 2 * r) * n + parity + 2 * q] = block[r * size + q];
                }
            }
        }
        let all_at_once = one_minus_exponential(&absorber_points(m, n, l, ABSORBER_WIDTH, Shape::Sine), t, true);
        // Modal coordinates of a wave packet of wavenumber `beta` about
        // `centre` (0.7 m wide; cut at the top mode, its series reaches
        // 6 m away at about 1e-8).
        let packet = |centre: f64, beta: f64| -> Vec<f64> {
            let pieces = 20_000;
            let dx = length / pieces as f64;
            (1..=n)
                .map(|k| {
                    (0..pieces)
                        .map(|i| {
                            let x = (i as f64 + 0.5) * dx;
                            let shape = (-((x - centre) / 0.7).powi(2)).exp() * (beta * (x - centre)).cos();
                            shape * (k as f64 * std::f64::consts::PI * x / length).sin()
                        })
                        .sum::<f64>()
                        * dx
                        * 2.0
                        / length
                })
                .collect()
        };
        let norm = |q: &[f64]| crate::track::modal::dot(q, q).sqrt();
        let times_a = |q: &[f64]| -> Vec<f64> { (0..n).map(|k| crate::track::modal::dot(&a[k * n..(k + 1) * n], q)).collect() };
        let absorbed = |q: &[f64]| norm(&times_a(q)) / norm(q);
        let largest = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for k in 0..n {
            for j in k..n {
                assert!((a[k * n + j] - a[j * n + k]).abs() < 1e-13, "A symmetric");
                let whole = all_at_once[(k, j)];
                assert!((a[k * n + j] - whole).abs() < 1e-12 * largest, "A[{k},{j}] = {:e} by parity, {whole:e} from all modes (largest {largest:e})", a[k * n + j]);
            }
        }
        // The parity blocks give the same product as the whole matrix.
        let window = TrackWindow::new(m, l, n, length / 2.0, 9.0, h);
        let q = packet(1.0, 4.0);
        let mut v = q.clone();
        window.absorb(&mut v, &mut vec![0.0; n]);
        for k in 0..n {
            let whole = q[k] - crate::track::modal::dot(&a[k * n..(k + 1) * n], &q);
            assert!((v[k] - whole).abs() <= 1e-12 * q.iter().fold(0.0f64, |m, x| m.max(x.abs())), "mode {}", k + 1);
        }
        let middle = absorbed(&packet(length / 2.0, 4.0));
        assert!(middle < 1e-7, "middle: {middle:e}");
        // Short waves (12 rad/m) are damped at (12/2)² = 36 times the rate of
        // long ones (2 rad/m); the packets' spread in wavenumber and the zone's
        // ramp leave some of that.
        let (long, short) = (absorbed(&packet(1.0, 2.0)), absorbed(&packet(1.0, 12.0)));
        assert!(long > 1e-3 && short > 5.0 * long, "absorbed: long {long:e}, short {short:e}");
        // The short packet about the diffusivity at its centre, 1 m from the
        // end: 1 − e^{−t D β²} (its spread over the ramp and in wavenumber
        // keeps it within some 15 %).
        let local = -(-t * ABSORBER_DIFFUSIVITY * ((ABSORBER_WIDTH - 1.0) / ABSORBER_WIDTH).powi(2) * 144.0).exp_m1();
        assert!((short / local - 1.0).abs() < 0.15, "short packet: {short} against about {local}");
        // A contraction: A symmetric with eigenvalues in [0, 1].
        let whole = nalgebra::DMatrix::from_row_slice(n, n, &a);
        let eigenvalues = nalgebra::SymmetricEigen::new(whole).eigenvalues;
        assert!(eigenvalues.iter().all(|&e| (-1e-12..=1.0 + 1e-12).contains(&e)), "eigenvalues of A: {eigenvalues}");
    }

    /// `I − e^{−tCᵀC}` is the same through either eigenproblem.
    #[test]
    fn both_ways_to_the_absorber_agree() {
        for (p, n) in [(7usize, 12usize), (12, 7)] {
            let c = nalgebra::DMatrix::<f64>::from_fn(p, n, |i, k| ((i * 31 + k * 17) % 13) as f64 / 6.0 - 1.0);
            let t = 0.05;
            let (a, b) = (one_minus_exponential(&c, t, true), one_minus_exponential(&c, t, false));
            let largest = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(largest > 0.1 && (a - b).amax() < 1e-13 * largest.max(1.0), "p = {p}, n = {n}");
        }
    }

    #[test]
    fn gauss_legendre_integrates_degree_31_exactly() {
        let (x, w) = gauss_legendre(16);
        for degree in [0, 7, 30, 31] {
            let got: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(degree)).sum();
            let exact = if degree % 2 == 1 { 0.0 } else { 2.0 / (degree as f64 + 1.0) };
            assert!((got - exact).abs() < 1e-14, "x^{degree}: {got} against {exact}");
        }
    }

    #[test]
    fn the_taper_is_smooth_and_one_inside() {
        assert_eq!(taper(0.0, 10.0, 1.2), 0.0);
        assert_eq!(taper(10.0, 10.0, 1.2), 0.0);
        assert_eq!(taper(1.2, 10.0, 1.2), 1.0);
        assert_eq!(taper(5.0, 10.0, 1.2), 1.0);
        assert!((taper(0.6, 10.0, 1.2) - 0.5).abs() < 1e-15);
    }

    /// A window with fewer rail modes than sleepers (allowed through the
    /// Rust API's `allow_under_resolved_modes`) moves: the supports use
    /// scratch beyond the modes.
    #[test]
    fn a_window_with_fewer_modes_than_sleepers_moves() {
        let (m, n, spacing) = (31usize, 15usize, 0.6);
        let length = (m as f64 + 1.0) * spacing;
        let track = ModalTrack::new(&crate::params::TrackParams { sleepers: m, modes: Some(n), sleeper_spacing: spacing, ..Default::default() });
        let layout = Layout { modes: n, sleepers: m, vehicle: 0, blocks: 1 };
        let mut y = vec![0.0; layout.len()];
        let range = layout.sleeper_range(0);
        let at_sleepers: Vec<f64> = (1..=m).map(|j| if j == m / 2 { 1e-3 } else { 0.0 }).collect();
        track.support_transform(&at_sleepers, &mut y[range.clone()]);
        let mut window = TrackWindow::new(m, spacing, n, length / 2.0, 9.0, 1e-4);
        window.shift(&mut y, layout, &track, 0);
        let positions = TrackState { modal: &y[..n], sleepers: &y[range], ballast: &y[n + m..n + 2 * m] };
        for j in 0..m {
            let expected = if j + 2 == m / 2 { 1e-3 } else { 0.0 };
            assert!((track.sleeper_displacement(positions, j) - expected).abs() < 1e-15, "sleeper {j}");
        }
    }

    /// A rail bent only far from the window's left end moves left by one
    /// spacing with its shape: a smooth bump well inside the window; and its
    /// sleepers and ballast (kept in their harmonics) one sleeper each.
    #[test]
    fn a_bump_in_the_middle_moves_by_one_spacing() {
        let (m, n) = (29usize, 90usize);
        let spacing = 0.6;
        let length = (m as f64 + 1.0) * spacing;
        let bump = |x: f64| (-((x - 10.0) / 1.0).powi(2)).exp();
        // Modal coordinates of the bump by the midpoint rule.
        let pieces = 20_000;
        let dx = length / pieces as f64;
        let q: Vec<f64> = (1..=n)
            .map(|k| {
                (0..pieces)
                    .map(|i| {
                        let x = (i as f64 + 0.5) * dx;
                        bump(x) * (k as f64 * std::f64::consts::PI * x / length).sin()
                    })
                    .sum::<f64>()
                    * dx
                    * 2.0
                    / length
            })
            .collect();
        let layout = Layout { modes: n, sleepers: m, vehicle: 0, blocks: 1 };
        let mut y = vec![0.0; layout.len()];
        y[..n].copy_from_slice(&q);
        let track = ModalTrack::new(&crate::params::TrackParams { sleepers: m, modes: Some(n), sleeper_spacing: spacing, ..Default::default() });
        let support = |j: usize, part: usize| bump(j as f64 * spacing) * (1.0 + part as f64);
        let np = layout.positions();
        for (part, range) in [layout.sleeper_range(0), layout.ballast_range(0)].into_iter().enumerate() {
            let at_sleepers: Vec<f64> = (1..=m).map(|j| support(j, part)).collect();
            track.support_transform(&at_sleepers, &mut y[np + range.start..np + range.end]);
        }
        let mut window = TrackWindow::new(m, spacing, n, length / 2.0, 9.0, 1e-4);
        assert!(window.holds(window.origin(), length / 2.0));
        assert!(!window.holds(window.origin() + 1, length / 2.0));
        // A move due at the next step: the window before it holds the centre.
        assert!(window.holds(window.origin() - 1, length / 2.0));
        assert!(!window.holds(window.origin() - 2, length / 2.0));
        window.shift(&mut y, layout, &track, 0);
        for x in [8.0, 9.4, 10.0, 11.3] {
            let w: f64 = (1..=n).map(|k| y[k - 1] * (k as f64 * std::f64::consts::PI * x / length).sin()).sum();
            assert!((w - bump(x + spacing)).abs() < 1e-6, "w({x}) = {w}, bump {}", bump(x + spacing));
        }
        // Velocities of sleeper and ballast j + 1 are those of j now (the
        // bump is 1 inside the taper), the last at rest.
        let velocities = TrackState { modal: &y[np..np + n], sleepers: &y[np + n..np + n + m], ballast: &y[np + n + m..np + n + 2 * m] };
        for j in 0..m {
            let expected = |part| if j + 1 < m { support(j + 2, part) } else { 0.0 };
            let (sleeper, ballast) = (track.sleeper_displacement(velocities, j), track.ballast_displacement(velocities, j));
            assert!((sleeper - expected(0)).abs() < 1e-12 && (ballast - expected(1)).abs() < 1e-12, "sleeper {j}: {sleeper} {ballast}");
        }
    }
}
