//! The modal track's methods about supports that differ from sleeper to
//! sleeper (model.md §2.4): which path runs, each sleeper's values, the
//! hanging sleepers' gaps and their freezing for the static solve. The
//! supports themselves are [`SleeperSupports`] (`supports`).

use super::supports::SleeperSupports;
use super::{ModalTrack, TrackState, TrackWorkspace};

impl TrackWorkspace {
    /// The gaps its evaluations take as frozen closed (`true`) or open
    /// (module doc), `None`: as the state has them.
    pub(crate) fn frozen_gaps(&mut self) -> &mut Option<Vec<bool>> {
        &mut self.supports.frozen
    }
}

impl ModalTrack {
    /// Whether the supports differ from sleeper to sleeper or any sleeper
    /// hangs (model.md §2.4): then the right-hand side goes through the
    /// sleepers' physical values ([`SleeperSupports`]), not the fast path.
    pub fn has_varying_supports(&self) -> bool {
        self.supports.is_some()
    }

    /// The track's own per-sleeper supports (the finite track's), `None`
    /// on the fast path; a moving window carries its own
    /// ([`crate::track::window::TrackWindow::supports`]).
    pub(crate) fn own_supports(&self) -> Option<&SleeperSupports> {
        self.supports.as_deref()
    }

    /// Supports of `sleepers`, one per sleeper of this track (the finite
    /// track's, or a moving window's, model.md §2.4).
    pub(crate) fn supports_of(&self, sleepers: Vec<crate::params::SleeperSupport>) -> SleeperSupports {
        SleeperSupports::new(self.delta.clone(), self.wavenumbers, sleepers)
    }

    /// Whether the gap under sleeper `j` (0-based) is closed in state `pos`
    /// (always for a sleeper without one).
    pub fn gap_closed(&self, pos: TrackState<'_>, j: usize) -> bool {
        self.gap_closed_on(self.own_supports(), pos, j)
    }

    /// [`Self::gap_closed`] on `supports` (a moving window's, or the track's own).
    pub(crate) fn gap_closed_on(&self, supports: Option<&SleeperSupports>, pos: TrackState<'_>, j: usize) -> bool {
        match supports {
            Some(s) if s.sleepers[j].gap.is_some() => s.gap_closed(j, self.sleeper_displacement(pos, j) - self.ballast_displacement(pos, j)),
            _ => true,
        }
    }

    /// Each gap of `supports` closed or open as it is in state `pos`
    /// (module doc), `None` where no sleeper hangs: what
    /// [`TrackWorkspace::frozen_gaps`] takes to make the forces linear in
    /// the state, the derivative of the unfrozen ones at `pos`.
    pub(crate) fn gaps_closed_on(&self, supports: Option<&SleeperSupports>, pos: TrackState<'_>) -> Option<Vec<bool>> {
        supports.filter(|s| s.has_gaps).map(|s| (0..self.sleepers).map(|j| self.gap_closed_on(Some(s), pos, j)).collect())
    }

    /// The same track with every sleeper's mass and every ballast block's
    /// the track's own, if they differ: the static equilibrium does not
    /// depend on them, and its residuals are weighed by one mass per layer.
    pub(crate) fn with_uniform_support_masses(&self) -> Option<ModalTrack> {
        let s = self.supports.as_ref()?;
        if !s.has_varying_masses() {
            return None;
        }
        let mut t = self.clone();
        t.supports = Some(Box::new(s.with_masses(self.layers.sleeper_mass, self.layers.ballast_mass)));
        Some(t)
    }
}
