//! The moving track's windows that follow the vehicle (model.md §2.1,
//! §2.2): one per group of wheels, each a copy of the same track that moves
//! on by whole sleeper spacings as its wheels' centre passes; which window
//! carries each wheel; placing them, holding one, and carrying a state from
//! one set of windows to another. The finite track has none: one block at
//! its own place.

use super::layout::Layout;
use crate::error::{Error, Result};
use crate::limits::MAX_WHEELS;
use crate::params::{Params, TrackKind};
use crate::track::modal::{ModalTrack, SleeperSupports};
use crate::track::window::{project, smooth_step, Block, TrackWindow};

/// By how many sleeper spacings each window moved ([`super::System::follow_vehicle`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct WindowMoves {
    /// Moves of window `b` (at most [`MAX_WINDOWS`]).
    pub by: [u32; MAX_WINDOWS],
}

impl WindowMoves {
    /// Whether any window moved.
    pub fn any(&self) -> bool {
        self.by.iter().any(|&m| m > 0)
    }
}

/// Most windows of the moving track: one per bogie of the longest train.
pub const MAX_WINDOWS: usize = MAX_WHEELS / 2;

/// Spans over which one window's share of a rail carried by several rises
/// to the next ([`super::System::carry_state_to`]).
const SHARE_SPANS: usize = 2;

/// The moving track's windows, one per track block, and the wheels each
/// carries; no window on the finite track (one block at its own place).
#[derive(Debug, Clone)]
pub(super) struct Windows {
    /// The moving track's windows, one per track block (empty: the finite track).
    windows: Vec<TrackWindow>,
    /// Each wheel's track block.
    wheel_block: Vec<usize>,
    /// Each group's centre (midway between its outer wheels): its distance behind the front wheel, m.
    group_centre_offsets: Vec<f64>,
    /// Where the front wheel starts, m (track coordinate).
    start_position: f64,
}

impl Windows {
    /// The windows for `params` (validated) on `track`, its modelled track,
    /// with the vehicle's front wheel starting at `start_position`: one
    /// following each group of wheels, or one held with its left end at
    /// track sleeper `held_at` (a sensor passage's stretch).
    pub(super) fn new(params: &Params, track: &ModalTrack, start_position: f64, held_at: Option<i64>) -> Self {
        let groups = params.window_groups();
        let group_centre_offsets: Vec<f64> = groups.iter().map(|g| (params.wheel_offset(g.start) + params.wheel_offset(g.end - 1)) / 2.0).collect();
        // The ground's supports, which each window takes as it moves (model.md §2.4).
        let along = params.track.supports_along().map(std::sync::Arc::new);
        let windows: Vec<TrackWindow> = match params.track.kind {
            TrackKind::Moving if held_at.is_some() => {
                let origin = held_at.unwrap_or_default();
                let held = TrackWindow::held(track.sleepers, track.spacing, track.wavenumbers, origin, params.track.window_margin, params.solver.step);
                vec![with_rotation(held, track).with_supports(along, track)]
            }
            TrackKind::Moving => {
                let (margin, step) = (params.track.window_margin, params.solver.step);
                // All windows are the same track: one projection and absorber, shared.
                let first = TrackWindow::new(track.sleepers, track.spacing, track.wavenumbers, start_position - group_centre_offsets[0], margin, step);
                let first = with_rotation(first, track).with_supports(along, track);
                group_centre_offsets.iter().map(|&offset| first.placed_for(start_position - offset)).collect()
            }
            TrackKind::Finite => Vec::new(),
        };
        let mut wheel_block = vec![0; params.vehicle.wheel_count()];
        for (b, g) in groups.iter().enumerate() {
            wheel_block[g.clone()].fill(b);
        }
        Windows { windows, wheel_block, group_centre_offsets, start_position }
    }

    /// The supports of block `b`'s sleepers where they vary (model.md
    /// §2.4): its window's on the moving track, the track's own on the
    /// finite one; `None` where every sleeper has the track's values.
    pub(super) fn supports<'a>(&'a self, b: usize, track: &'a ModalTrack) -> Option<&'a SleeperSupports> {
        match self.windows.get(b) {
            Some(window) => window.supports(),
            None => track.own_supports(),
        }
    }

    /// Whether any block's supports vary ([`Self::supports`]).
    pub(super) fn any_varying_supports(&self, track: &ModalTrack) -> bool {
        (0..self.blocks()).any(|b| self.supports(b, track).is_some())
    }

    /// The windows with every sleeper's and ballast block's mass the given
    /// ones, if any window's supports vary in them (the static solve's twin).
    pub(super) fn with_support_masses(&self, sleeper_mass: f64, ballast_mass: f64) -> Option<Self> {
        let changed: Vec<Option<TrackWindow>> = self.windows.iter().map(|w| w.with_support_masses(sleeper_mass, ballast_mass)).collect();
        if changed.iter().all(Option::is_none) {
            return None;
        }
        let windows = changed.into_iter().zip(&self.windows).map(|(c, w)| c.unwrap_or_else(|| w.clone())).collect();
        Some(Windows { windows, ..self.clone() })
    }

    /// Track blocks: one per group of wheels, at least one.
    pub(super) fn blocks(&self) -> usize {
        self.group_centre_offsets.len()
    }

    /// Wheel `c`'s track block.
    pub(super) fn block_of(&self, c: usize) -> usize {
        self.wheel_block[c]
    }

    /// Track coordinate of block `b`'s rail's left end, m: 0 on the finite
    /// track, the window's origin on the moving track.
    pub(super) fn block_origin(&self, b: usize) -> f64 {
        self.windows.get(b).map_or(0.0, TrackWindow::origin_position)
    }

    /// The windows, one per track block; empty on the finite track.
    pub(super) fn all(&self) -> &[TrackWindow] {
        &self.windows
    }

    /// The centre of block `b`'s wheels (midway between its outer ones)
    /// after travelling `s`, track coordinate, m: what its window follows.
    pub(super) fn group_centre(&self, b: usize, s: f64) -> f64 {
        self.start_position - self.group_centre_offsets[b] + s
    }

    /// How far the vehicle travels from `s` before a window moves on, m
    /// (infinite on the finite track).
    pub(super) fn distance_to_next_move(&self, s: f64) -> f64 {
        self.windows.iter().enumerate().map(|(b, w)| w.next_shift_at() - self.group_centre(b, s)).fold(f64::INFINITY, f64::min)
    }

    /// Moves each window on while its wheels' centre has passed its next
    /// shift point, carrying the state `y` (of `layout`, on `track`) over
    /// ([`TrackWindow::shift`]); returns by how many spacings each moved.
    pub(super) fn follow(&mut self, y: &mut [f64], layout: Layout, track: &ModalTrack) -> WindowMoves {
        let s = y[layout.distance()];
        let mut moves = WindowMoves::default();
        for b in 0..self.windows.len() {
            let centre = self.group_centre(b, s);
            while centre >= self.windows[b].next_shift_at() {
                self.windows[b].shift(y, layout, track, b);
                moves.by[b] += 1;
            }
        }
        moves
    }

    /// Carries another state `y` of the windows on by `moves` ([`Self::follow`]).
    pub(super) fn carry_over(&mut self, y: &mut [f64], moves: WindowMoves, layout: Layout, track: &ModalTrack) {
        for (b, window) in self.windows.iter_mut().enumerate() {
            for _ in 0..moves.by[b] {
                window.carry_over(y, layout, track, b);
            }
        }
    }

    /// Puts each window where a snapshot's state was taken (`origins`, the
    /// track sleeper index of each window's left end); the finite track
    /// has only `[0]`. Whether any window was placed.
    pub(super) fn set_origins(&mut self, origins: &[i64]) -> Result<bool> {
        if self.windows.is_empty() {
            return match origins {
                [0] => Ok(false),
                _ => Err(Error::invalid("snapshot.window_origins", format!("{origins:?}"), "[0] on the finite track")),
            };
        }
        if origins.len() != self.windows.len() {
            return Err(Error::invalid(
                "snapshot.window_origins",
                format!("{} origins", origins.len()),
                &format!("one per window: {}", self.windows.len()),
            ));
        }
        for (window, &origin) in self.windows.iter_mut().zip(origins) {
            window.set_origin(origin);
        }
        Ok(true)
    }

    /// The absorbing layers of every window on the modal velocities of `y` ([`TrackWindow::absorb`]).
    pub(super) fn absorb(&self, y: &mut [f64], scratch: &mut [f64], layout: Layout) {
        let np = layout.positions();
        for (b, window) in self.windows.iter().enumerate() {
            let modal = layout.modal_range(b);
            window.absorb(&mut y[np + modal.start..np + modal.end], scratch);
        }
    }

    /// Each window's origin (track sleeper index); `[0]` on the finite track.
    pub(super) fn origins(&self) -> Vec<i64> {
        match self.windows.is_empty() {
            true => vec![0],
            false => self.windows.iter().map(TrackWindow::origin).collect(),
        }
    }

    /// The first window's origin (track sleeper index), or 0 on the finite track.
    pub(super) fn origin(&self) -> i64 {
        self.windows.first().map_or(0, TrackWindow::origin)
    }

    /// Block `b`'s sleeper (0-based) nearest the track position `x`,
    /// rounded in track coordinates so that the finite and the moving track
    /// (whatever its origin) pick the same track sleeper.
    pub(super) fn nearest_sleeper(&self, b: usize, x: f64, track: &ModalTrack) -> usize {
        let origin = self.windows.get(b).map_or(0, TrackWindow::origin);
        let j = (x / track.spacing).round() as i64 - origin;
        (j.clamp(1, track.sleepers as i64) - 1) as usize
    }

    /// Whether block `b`'s rail holds the track point `x` more than `inset` from its ends.
    pub(super) fn block_holds(&self, b: usize, x: f64, inset: f64, track: &ModalTrack) -> bool {
        let u = x - self.block_origin(b);
        u > inset && u < track.length - inset
    }

    /// Distance from a window's ends within which it does not report the
    /// track (0 on the finite track): [`TrackWindow::inset`].
    fn inset(&self) -> f64 {
        self.windows.first().map_or(0.0, TrackWindow::inset)
    }

    /// Whether the track covers the point `x` (track coordinate): some
    /// block's rail holds it outside that window's [`TrackWindow::inset`]
    /// (on the finite track: inside `(0, L)`), among the first `blocks`.
    pub(super) fn covers(&self, x: f64, blocks: usize, track: &ModalTrack) -> bool {
        let inset = self.inset();
        (0..blocks).any(|b| self.block_holds(b, x, inset, track))
    }

    /// Puts the one window with its left end at track sleeper `origin`, without moving any state.
    pub(super) fn place_first(&mut self, origin: i64) {
        if let Some(window) = self.windows.first_mut() {
            window.set_origin(origin);
        }
    }

    /// Puts each window where it follows its group of bogies after travelling `s`, without moving any state.
    pub(super) fn place_for(&mut self, s: f64) {
        for b in 0..self.windows.len() {
            let origin = self.windows[b].origin_holding(self.group_centre(b, s));
            self.windows[b].set_origin(origin);
        }
    }

    /// Carries a state `y` (of `layout`, on `track`) of these windows into
    /// `out`, a state of `to` (of `to_layout`, on `to_track`): the rule of
    /// [`super::System::carry_state_to`].
    #[allow(clippy::too_many_arguments)]
    pub(super) fn carry_state_to(&self, y: &[f64], layout: Layout, track: &ModalTrack, to: &Windows, to_layout: Layout, to_track: &ModalTrack, out: &mut [f64]) {
        let s = y[layout.distance()];
        let from_block = |index: usize| Block { window: &self.windows[index], track, layout, index };
        let to_block = |index: usize| Block { window: &to.windows[index], track: to_track, layout: to_layout, index };
        match (self.windows.len(), to.windows.len()) {
            (0, _) | (_, 0) => return,
            (1, _) => {
                for b in 0..to.windows.len() {
                    project(from_block(0), y, to_block(b), out, &|x| to.group_share(b, s, x, to_track.spacing), false);
                }
            }
            (from_count, 1) => {
                for b in 0..from_count {
                    project(from_block(b), y, to_block(0), out, &|_| 1.0, b > 0);
                }
            }
            // Several onto several does not arise: a passage's stretch is one window.
            _ => return,
        }
        let from_layout = layout;
        let n = from_layout.vehicle;
        for (from, to) in [(from_layout.vehicle_start(), to_layout.vehicle_start()), (from_layout.positions() + from_layout.vehicle_start(), to_layout.positions() + to_layout.vehicle_start())] {
            out[to..to + n].copy_from_slice(&y[from..from + n]);
        }
        out[to_layout.distance()] = y[from_layout.distance()];
    }

    /// Window `b`'s share (`spacing` the track's sleeper spacing) of a rail that all of this system's windows carry
    /// together, at track position `x` after travelling `s`: 1 around its
    /// group of bogies, 0 around the others, rising and falling smoothly over
    /// [`SHARE_SPANS`] spans centred midway between its group's centre and
    /// each neighbour's; the shares add up to 1 everywhere.
    fn group_share(&self, b: usize, s: f64, x: f64, spacing: f64) -> f64 {
        let width = SHARE_SPANS as f64 * spacing;
        // The part of the rail ahead of the boundary behind group `g` (groups front to back).
        let ahead = |g: usize| match g + 1 < self.windows.len() {
            true => smooth_step((x - (self.group_centre(g, s) + self.group_centre(g + 1, s)) / 2.0) / width + 0.5),
            false => 1.0,
        };
        ahead(b) - if b == 0 { 0.0 } else { ahead(b - 1) }
    }

    /// Carries a state `y` of the one window over to the same window with
    /// its left end at track sleeper `origin`, in place ([`super::System::move_held_window`]).
    pub(super) fn move_held(&self, y: &mut [f64], origin: i64, layout: Layout, track: &ModalTrack) {
        let Some(window) = self.windows.first() else { return };
        let from = y.to_vec();
        let moved = window.placed_at(origin);
        let block = |window| Block { window, track, layout, index: 0 };
        project(block(window), &from, block(&moved), y, &|_| 1.0, false);
    }
}

/// The window for `track`'s rail: with the Timoshenko rail's rotation
/// ([`TrackWindow::with_branches`]), else as it is.
fn with_rotation(window: TrackWindow, track: &ModalTrack) -> TrackWindow {
    match &track.branches {
        Some(branches) => window.with_branches(branches),
        None => window,
    }
}
