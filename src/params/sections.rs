//! A track that varies along its length (model.md §2.4, issue 32):
//! `[[track.sections]]`, ranges of the track whose sleepers carry support
//! properties of their own, and `[[track.voids]]`, hanging sleepers whose
//! ballast carries no force until the gap under them has closed.
//!
//! Sections and voids are given on the track's own sleeper numbering,
//! sleeper `j` at `x = j·l` (`j = 1..m`; on the moving track every `j ≥ 1`,
//! up to 1000 km, [`MOVING_TRACK_EXTENT`]). Outside every section a sleeper
//! has the track's own values ([`super::TrackParams`]). What the track
//! models is [`SleeperSupport`], one per sleeper
//! ([`super::TrackParams::sleeper_supports`]), `None` where every sleeper
//! is the same and has no gap: then the supports' fast path (their sine
//! harmonics, model.md §2) runs unchanged.

use super::ranges::{within, Range, DAMPING, SHEAR_STIFFNESS, STIFFNESS, TRACK_MASS};
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Largest gap of a hanging sleeper, `track.voids[i].gap`: `[0, 0.05]` m.
pub const VOID_GAP: Range = Range::closed(0.0, 0.05);

/// How far along the moving track sections and voids may lie, m: its
/// sleepers `j·l` up to 1000 km (a run at 300 km/h covers 2.5 km in 30 s).
pub const MOVING_TRACK_EXTENT: f64 = 1e6;

/// Most entries of `[[track.sections]]` and of `[[track.voids]]` each.
pub const MAX_SECTIONS: usize = 1000;

/// One range of the track with support properties of its own
/// (`[[track.sections]]`). The sleepers `j` with `from ≤ j·l < to` take
/// every property given here; a property not given keeps the track's value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct TrackSection {
    /// Start of the range, m, on the track's sleeper numbering (sleeper `j`
    /// at `j·l`), included. Required; `0 ≤ from < to`.
    pub from: f64,
    /// End of the range, m, excluded. Required; at most the rail length
    /// `L = (m+1)·l`.
    pub to: f64,
    /// Rail pad stiffness `k_t` in the section, N/m. Default: the track's.
    #[serde(default)]
    pub railpad_stiffness: Option<f64>,
    /// Rail pad damping `c_t`, N·s/m. Default: the track's.
    #[serde(default)]
    pub railpad_damping: Option<f64>,
    /// Half sleeper mass `m_s`, kg. Default: the track's.
    #[serde(default)]
    pub sleeper_mass: Option<f64>,
    /// Ballast stiffness `k_s`, N/m. Default: the track's.
    #[serde(default)]
    pub ballast_stiffness: Option<f64>,
    /// Ballast damping `c_s`, N·s/m. Default: the track's.
    #[serde(default)]
    pub ballast_damping: Option<f64>,
    /// Ballast mass `m_b`, kg. Default: the track's.
    #[serde(default)]
    pub ballast_mass: Option<f64>,
    /// Subgrade stiffness `k_g`, N/m. Default: the track's.
    #[serde(default)]
    pub subgrade_stiffness: Option<f64>,
    /// Subgrade damping `c_g`, N·s/m. Default: the track's.
    #[serde(default)]
    pub subgrade_damping: Option<f64>,
    /// Ballast shear stiffness `k_b` of the sleepers in the section, N/m
    /// (the shear spring between two ballast blocks is half each block's:
    /// their values in series, model.md §2.4). Default: the track's.
    #[serde(default)]
    pub shear_stiffness: Option<f64>,
    /// Ballast shear damping `c_b`, N·s/m (in series as `k_b`). Default: the track's.
    #[serde(default)]
    pub shear_damping: Option<f64>,
}

/// A hanging sleeper (`[[track.voids]]`): between it and its ballast a gap
/// that must close before the ballast carries any force.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct TrackVoid {
    /// The sleeper's index `j` (1-based, at `x = j·l`). Give this or `at`.
    #[serde(default)]
    pub sleeper: Option<usize>,
    /// The sleeper nearest this position, m. Give this or `sleeper`.
    #[serde(default)]
    pub at: Option<f64>,
    /// The gap `g` between the sleeper and its ballast at the unloaded
    /// track's datum, m: the ballast spring carries force only once the
    /// sleeper has moved down by `g` relative to the ballast. In
    /// [`VOID_GAP`]; `0` is a sleeper resting on the ballast that can lift
    /// off it (no tension). Required.
    pub gap: f64,
}

/// The supports of one sleeper as the track models them: the track's
/// values or its section's, and its gap if it hangs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SleeperSupport {
    /// `k_t`, N/m.
    pub railpad_stiffness: f64,
    /// `c_t`, N·s/m.
    pub railpad_damping: f64,
    /// `m_s`, kg.
    pub sleeper_mass: f64,
    /// `k_s`, N/m.
    pub ballast_stiffness: f64,
    /// `c_s`, N·s/m.
    pub ballast_damping: f64,
    /// `m_b`, kg.
    pub ballast_mass: f64,
    /// `k_g`, N/m.
    pub subgrade_stiffness: f64,
    /// `c_g`, N·s/m.
    pub subgrade_damping: f64,
    /// `k_b` of this sleeper's ballast block, N/m.
    pub shear_stiffness: f64,
    /// `c_b`, N·s/m.
    pub shear_damping: f64,
    /// The gap under a hanging sleeper, m; `None` for a sleeper on its ballast.
    pub gap: Option<f64>,
}

/// The shear spring (or damper) between two neighbouring ballast blocks
/// whose own values are `a` and `b`: half of each in series,
/// `2ab/(a+b)`, which is `a` where both are (exactly).
pub fn shear_between(a: f64, b: f64) -> f64 {
    if a == b {
        a
    } else if a + b > 0.0 {
        2.0 * a * b / (a + b)
    } else {
        0.0
    }
}

/// Checks `[[track.sections]]` and `[[track.voids]]` against a track of
/// `sleepers` sleepers at `spacing` (`None`: the moving track's unbounded
/// one, sleepers `j ≥ 1` counted from `x = 0`): every range inside the
/// rail and holding a sleeper, none overlapping another, every value in
/// its range, every void on an existing sleeper, named by one of `sleeper`
/// and `at`, with a gap in [`VOID_GAP`], one per sleeper.
pub(super) fn validate(sections: &[TrackSection], voids: &[TrackVoid], sleepers: Option<usize>, spacing: f64) -> Result<()> {
    let length = sleepers.map_or(MOVING_TRACK_EXTENT, |m| (m as f64 + 1.0) * spacing);
    let on_the_rail = match sleepers {
        Some(_) => "on the rail, L = (track.sleepers + 1)·track.sleeper_spacing",
        None => "on the moving track's first 1000 km, sleeper j at j·track.sleeper_spacing",
    };
    if sections.len() > MAX_SECTIONS {
        return Err(Error::invalid("track.sections", sections.len(), &format!("at most {MAX_SECTIONS} sections")));
    }
    if voids.len() > MAX_SECTIONS {
        return Err(Error::invalid("track.voids", voids.len(), &format!("at most {MAX_SECTIONS} voids")));
    }
    for (i, s) in sections.iter().enumerate() {
        let key = |field: &str| format!("track.sections[{}].{field}", i + 1);
        if !(s.from.is_finite() && s.from >= 0.0 && s.from < length) {
            return Err(Error::invalid(&key("from"), s.from, &format!("in [0, {length}) m: {on_the_rail}")));
        }
        if !(s.to.is_finite() && s.to > s.from && s.to <= length) {
            return Err(Error::invalid(&key("to"), s.to, &format!("in ({}, {length}] m: after `from`, {on_the_rail}", s.from)));
        }
        let (first, last) = section_run(s, spacing);
        if last < first.max(1) || sleepers.is_some_and(|m| sleepers_in(s, m, spacing).is_empty()) {
            return Err(Error::invalid(&key("to"), s.to, &format!("a range [from, to) that holds a sleeper (sleeper j at j·{spacing} m)")));
        }
        let checks: [(&str, Option<f64>, Range, &str); 10] = [
            ("railpad_stiffness", s.railpad_stiffness, STIFFNESS, "N/m"),
            ("railpad_damping", s.railpad_damping, DAMPING, "N·s/m"),
            ("sleeper_mass", s.sleeper_mass, TRACK_MASS, "kg"),
            ("ballast_stiffness", s.ballast_stiffness, STIFFNESS, "N/m"),
            ("ballast_damping", s.ballast_damping, DAMPING, "N·s/m"),
            ("ballast_mass", s.ballast_mass, TRACK_MASS, "kg"),
            ("subgrade_stiffness", s.subgrade_stiffness, STIFFNESS, "N/m"),
            ("subgrade_damping", s.subgrade_damping, DAMPING, "N·s/m"),
            ("shear_stiffness", s.shear_stiffness, SHEAR_STIFFNESS, "N/m"),
            ("shear_damping", s.shear_damping, DAMPING, "N·s/m"),
        ];
        for (field, value, range, unit) in checks {
            if let Some(v) = value {
                within(&key(field), v, range, unit)?;
            }
        }
    }
    let mut order: Vec<usize> = (0..sections.len()).collect();
    order.sort_by(|&a, &b| sections[a].from.total_cmp(&sections[b].from));
    for pair in order.windows(2) {
        let (a, b) = (&sections[pair[0]], &sections[pair[1]]);
        if b.from < a.to {
            return Err(Error::invalid(
                &format!("track.sections[{}].from", pair[1] + 1),
                b.from,
                &format!("at least {} m: outside track.sections[{}], [{}, {}) m (sections may not overlap)", a.to, pair[0] + 1, a.from, a.to),
            ));
        }
    }
    // On the moving track the last sleeper a section can hold, `j·l < 1000 km`.
    let last_sleeper = sleepers.unwrap_or((MOVING_TRACK_EXTENT / spacing).ceil() as usize - 1);
    let mut hanging = std::collections::BTreeSet::new();
    for (i, v) in voids.iter().enumerate() {
        let key = |field: &str| format!("track.voids[{}].{field}", i + 1);
        let j = match (v.sleeper, v.at) {
            (Some(_), Some(at)) => return Err(Error::invalid(&key("at"), at, "not given with `sleeper`: one of `sleeper` and `at`")),
            (None, None) => return Err(Error::invalid(&key("sleeper"), "missing", "a sleeper index or `at`, a position in m")),
            (Some(j), None) => {
                if !(1..=last_sleeper).contains(&j) {
                    return Err(Error::invalid(&key("sleeper"), j, &format!("an existing sleeper, 1..={last_sleeper}")));
                }
                j
            }
            (None, Some(at)) => {
                let nearest = (at / spacing).round();
                if !(at.is_finite() && nearest >= 1.0 && nearest <= last_sleeper as f64) {
                    return Err(Error::invalid(&key("at"), at, &format!("within half a spacing of a sleeper, in [{}, {}) m", 0.5 * spacing, (last_sleeper as f64 + 0.5) * spacing)));
                }
                nearest as usize
            }
        };
        in_gap_range(&key("gap"), v.gap)?;
        if !hanging.insert(j) {
            return Err(Error::invalid(&key("sleeper"), j, "a sleeper without another void (one gap per sleeper)"));
        }
    }
    Ok(())
}

fn in_gap_range(name: &str, gap: f64) -> Result<()> {
    within(name, gap, VOID_GAP, "m")
}

/// The sleepers (1-based) of section `s` on a track of `sleepers`
/// sleepers: `from ≤ j·l < to` (one contiguous run, empty if none), with
/// `j·l` the positions the rest of the track computes.
fn sleepers_in(s: &TrackSection, sleepers: usize, spacing: f64) -> std::ops::RangeInclusive<usize> {
    let (first, last) = section_run(s, spacing);
    // Empty where `last < first` (as `first..=first − 1` would be).
    let (first, last) = (first.max(1), last.min(sleepers as i64).max(0));
    first as usize..=last as usize
}

/// The sleepers `first..=last` of section `s` on the unbounded numbering
/// (sleeper `j` at `j·l` for every integer `j`): `from ≤ j·l < to`, at the
/// rounding of `j as f64 · l`; `last < first` where none is inside.
fn section_run(s: &TrackSection, spacing: f64) -> (i64, i64) {
    let at = |j: i64| j as f64 * spacing;
    let mut first = (s.from / spacing).floor() as i64 - 1;
    while at(first) < s.from {
        first += 1;
    }
    let mut last = (s.to / spacing).ceil() as i64 + 1;
    while at(last) >= s.to {
        last -= 1;
    }
    (first, last)
}

/// The supports of every sleeper of the track, finite or unbounded (the
/// moving track's windows take their sleepers' from it as they move,
/// model.md §2.4): the track's own values, each section's over its run of
/// sleepers, the voids' gaps. Built from validated parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportsAlong {
    base: SleeperSupport,
    /// Each section's sleepers `first..=last` and their supports, in order along the track.
    runs: Vec<(i64, i64, SleeperSupport)>,
    /// Each hanging sleeper and its gap, in order along the track.
    gaps: Vec<(i64, f64)>,
}

impl SupportsAlong {
    /// The supports of the track whose own values are `base`, with
    /// `sections` and `voids` on sleepers at `spacing`.
    pub fn new(base: SleeperSupport, sections: &[TrackSection], voids: &[TrackVoid], spacing: f64) -> Self {
        let mut runs: Vec<(i64, i64, SleeperSupport)> = sections.iter().map(|s| {
            // Sleepers count from j = 1 (validate), on the moving track too.
            let (first, last) = section_run(s, spacing);
            let first = first.max(1);
            let pick = |given: Option<f64>, own: f64| given.unwrap_or(own);
            let t = SleeperSupport {
                railpad_stiffness: pick(s.railpad_stiffness, base.railpad_stiffness),
                railpad_damping: pick(s.railpad_damping, base.railpad_damping),
                sleeper_mass: pick(s.sleeper_mass, base.sleeper_mass),
                ballast_stiffness: pick(s.ballast_stiffness, base.ballast_stiffness),
                ballast_damping: pick(s.ballast_damping, base.ballast_damping),
                ballast_mass: pick(s.ballast_mass, base.ballast_mass),
                subgrade_stiffness: pick(s.subgrade_stiffness, base.subgrade_stiffness),
                subgrade_damping: pick(s.subgrade_damping, base.subgrade_damping),
                shear_stiffness: pick(s.shear_stiffness, base.shear_stiffness),
                shear_damping: pick(s.shear_damping, base.shear_damping),
                gap: None,
            };
            (first, last, t)
        }).filter(|(first, last, _)| first <= last).collect();
        runs.sort_by_key(|r| r.0);
        let mut gaps: Vec<(i64, f64)> = voids.iter().map(|v| (v.sleeper.map_or_else(|| (v.at.unwrap_or(0.0) / spacing).round() as i64, |j| j as i64), v.gap)).collect();
        gaps.sort_by_key(|g| g.0);
        SupportsAlong { base, runs, gaps }
    }

    /// The supports of track sleeper `j`.
    pub fn at(&self, j: i64) -> SleeperSupport {
        let after = self.runs.partition_point(|r| r.0 <= j);
        let mut s = match after.checked_sub(1).map(|i| &self.runs[i]) {
            Some(&(_, last, t)) if j <= last => t,
            _ => self.base,
        };
        if let Ok(i) = self.gaps.binary_search_by_key(&j, |g| g.0) {
            s.gap = Some(self.gaps[i].1);
        }
        s
    }

    /// Whether every sleeper has the track's own values and none hangs (a
    /// section that repeats the track's values changes nothing).
    pub fn is_uniform(&self) -> bool {
        self.gaps.is_empty() && self.runs.iter().all(|r| r.2 == self.base)
    }

    /// The stiffest, most damped and lightest supports of any sleeper of the
    /// unbounded track, field by field ([`bounding`]).
    pub fn bounding(&self) -> SleeperSupport {
        let all: Vec<SleeperSupport> = std::iter::once(self.base).chain(self.runs.iter().map(|r| r.2)).collect();
        bounding(&all)
    }
}

/// The supports of every sleeper (`j = 1..m` at index `j − 1`) given the
/// track's own values `base`, or `None` where every sleeper has them and
/// no sleeper hangs (a section that repeats the track's values changes
/// nothing). For validated parameters.
pub(super) fn sleeper_supports(base: SleeperSupport, sections: &[TrackSection], voids: &[TrackVoid], sleepers: usize, spacing: f64) -> Option<Vec<SleeperSupport>> {
    let along = SupportsAlong::new(base, sections, voids, spacing);
    let supports: Vec<SleeperSupport> = (1..=sleepers as i64).map(|j| along.at(j)).collect();
    if supports.iter().all(|s| *s == base) {
        None
    } else {
        Some(supports)
    }
}

/// Field by field the largest stiffness and damping and the smallest
/// masses of `all` (not empty); no gap.
pub(super) fn bounding(all: &[SleeperSupport]) -> SleeperSupport {
    let mut b = all[0];
    for s in &all[1..] {
        b.railpad_stiffness = b.railpad_stiffness.max(s.railpad_stiffness);
        b.railpad_damping = b.railpad_damping.max(s.railpad_damping);
        b.sleeper_mass = b.sleeper_mass.min(s.sleeper_mass);
        b.ballast_stiffness = b.ballast_stiffness.max(s.ballast_stiffness);
        b.ballast_damping = b.ballast_damping.max(s.ballast_damping);
        b.ballast_mass = b.ballast_mass.min(s.ballast_mass);
        b.subgrade_stiffness = b.subgrade_stiffness.max(s.subgrade_stiffness);
        b.subgrade_damping = b.subgrade_damping.max(s.subgrade_damping);
        b.shear_stiffness = b.shear_stiffness.max(s.shear_stiffness);
        b.shear_damping = b.shear_damping.max(s.shear_damping);
    }
    b.gap = None;
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section(from: f64, to: f64) -> TrackSection {
        TrackSection { from, to, ballast_stiffness: Some(1e9), ..Default::default() }
    }

    /// `from ≤ j·l < to`, at the rounding of positions that are multiples of the spacing.
    #[test]
    fn a_section_holds_the_sleepers_from_its_start_up_to_before_its_end() {
        assert_eq!(sleepers_in(&section(1.2, 3.0), 14, 0.6), 2..=4);
        assert_eq!(sleepers_in(&section(1.1, 3.01), 14, 0.6), 2..=5);
        assert_eq!(sleepers_in(&section(0.0, 9.0), 14, 0.6), 1..=14);
        assert_eq!(sleepers_in(&section(0.3, 0.9), 14, 0.6), 1..=1);
        assert!(sleepers_in(&section(0.65, 1.1), 14, 0.6).is_empty());
        // 0.1·3 is 0.30000000000000004: still sleeper 3 of spacing 0.1 from 0.3.
        assert_eq!(sleepers_in(&section(0.3, 0.4), 14, 0.1), 3..=3);
    }

    #[test]
    fn bad_sections_and_voids_are_refused_naming_the_key() {
        let err = |s: &[TrackSection], v: &[TrackVoid]| validate(s, v, Some(14), 0.6).unwrap_err().to_string();
        assert!(err(&[section(3.0, 2.0)], &[]).contains("track.sections[1].to"));
        assert!(err(&[section(-1.0, 2.0)], &[]).contains("track.sections[1].from"));
        assert!(err(&[section(1.0, 9.5)], &[]).contains("track.sections[1].to"));
        assert!(err(&[section(f64::NAN, 2.0)], &[]).contains("track.sections[1].from"));
        assert!(err(&[section(0.65, 1.1)], &[]).contains("holds a sleeper"));
        assert!(err(&[section(4.0, 6.0), section(1.0, 4.5)], &[]).contains("track.sections[1].from"));
        let bad_value = TrackSection { from: 1.0, to: 2.0, railpad_stiffness: Some(-1.0), ..Default::default() };
        assert!(err(&[bad_value], &[]).contains("track.sections[1].railpad_stiffness"));
        let void = |sleeper, at, gap| TrackVoid { sleeper, at, gap };
        assert!(err(&[], &[void(Some(15), None, 1e-3)]).contains("track.voids[1].sleeper"));
        assert!(err(&[], &[void(Some(0), None, 1e-3)]).contains("track.voids[1].sleeper"));
        assert!(err(&[], &[void(None, Some(0.2), 1e-3)]).contains("track.voids[1].at"));
        assert!(err(&[], &[void(Some(3), Some(1.8), 1e-3)]).contains("track.voids[1].at"));
        assert!(err(&[], &[void(None, None, 1e-3)]).contains("track.voids[1].sleeper"));
        assert!(err(&[], &[void(Some(3), None, -1e-3)]).contains("track.voids[1].gap"));
        assert!(err(&[], &[void(Some(3), None, f64::NAN)]).contains("track.voids[1].gap"));
        assert!(err(&[], &[void(Some(3), None, 1e-3), void(None, Some(1.75), 2e-3)]).contains("track.voids[2].sleeper"));
        // Adjacent sections touch without overlapping; a void anywhere on the track.
        validate(&[section(1.2, 3.0), section(3.0, 4.0)], &[void(Some(14), None, 0.0), void(None, Some(0.31), 1e-3)], Some(14), 0.6).unwrap();
    }

    /// On the moving track's unbounded numbering: a section from 0 starts at
    /// sleeper 1, as the validation counts; a void and a section reach the
    /// same last sleeper below 1000 km; any sleeper outside takes the track's.
    #[test]
    fn the_supports_along_the_moving_track_are_those_validated() {
        let base = default_support();
        let along = SupportsAlong::new(base, &[section(0.0, 1.5), section(999_999.0, MOVING_TRACK_EXTENT)], &[TrackVoid { sleeper: Some(1_666_666), at: None, gap: 1e-3 }], 0.6);
        assert_eq!((along.at(0), along.at(-5), along.at(3)), (base, base, base));
        assert_eq!((along.at(1).ballast_stiffness, along.at(2).ballast_stiffness), (1e9, 1e9));
        assert_eq!((along.at(1_666_666).ballast_stiffness, along.at(1_666_666).gap), (1e9, Some(1e-3)));
        assert!(!along.is_uniform());
        validate(&[section(999_999.0, MOVING_TRACK_EXTENT)], &[TrackVoid { sleeper: Some(1_666_666), at: None, gap: 1e-3 }], None, 0.6).unwrap();
        let too_far = validate(&[], &[TrackVoid { sleeper: Some(1_666_667), at: None, gap: 1e-3 }], None, 0.6).unwrap_err().to_string();
        assert!(too_far.contains("track.voids[1].sleeper"), "{too_far}");
    }

    /// The default track's supports.
    fn default_support() -> SleeperSupport {
        SleeperSupport {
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
            gap: None,
        }
    }

    #[test]
    fn sections_that_repeat_the_tracks_values_leave_it_uniform() {
        let base = default_support();
        let same = TrackSection { from: 1.0, to: 5.0, ballast_stiffness: Some(base.ballast_stiffness), railpad_damping: Some(base.railpad_damping), ..Default::default() };
        assert!(sleeper_supports(base, &[same], &[], 14, 0.6).is_none());
        let soft = sleeper_supports(base, &[section(1.2, 3.0)], &[], 14, 0.6).unwrap();
        assert_eq!(soft.iter().filter(|s| s.ballast_stiffness == 1e9).count(), 3);
        assert_eq!(soft[0], base);
        let hanging = sleeper_supports(base, &[], &[TrackVoid { sleeper: None, at: Some(4.1), gap: 0.0 }], 14, 0.6).unwrap();
        assert_eq!(hanging[6].gap, Some(0.0));
    }
}
