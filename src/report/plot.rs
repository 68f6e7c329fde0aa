//! SVG figure of a study against the distance travelled, every run of the
//! study in each panel, with a legend. By default as the paper draws its
//! results ([`default_panels`]): the force ratio `F_c/P_w` of wheel 1 (and
//! wheel 2 for the half car) and the rail displacement under wheel 1; a
//! scenario's `[[plot.panels]]` choose other outputs ([`Panel`]).

use crate::error::{Error, Result};
use crate::outputs::{output_variable, OutputVariable, Outputs};
use plotters::prelude::*;

/// One panel of the figure: outputs drawn against the distance travelled.
#[derive(Debug, Clone)]
pub struct Panel {
    /// Caption above the panel.
    pub caption: String,
    /// Label of the vertical axis.
    pub y_label: String,
    /// The outputs drawn, one line per output and run.
    pub variables: Vec<&'static OutputVariable>,
    /// Factor applied to every value before drawing (e.g. 1e3 for m → mm).
    pub scale: f64,
}

impl Panel {
    fn of(caption: &str, y_label: &str, variable: &str, scale: f64) -> Self {
        let v = output_variable(variable).expect("a default panel draws an existing output");
        Panel { caption: caption.to_string(), y_label: y_label.to_string(), variables: vec![v], scale }
    }
}

/// Today's figure: the force ratio of wheel 1 (and wheel 2 when `wheels` > 1)
/// and the rail displacement under wheel 1 in mm.
pub fn default_panels(wheels: usize) -> Vec<Panel> {
    let mut panels = vec![Panel::of("wheel 1: contact force ratio", "F_c / P_w (-)", "wheel[1].force_ratio", 1.0)];
    if wheels > 1 {
        panels.push(Panel::of("wheel 2: contact force ratio", "F_c / P_w (-)", "wheel[2].force_ratio", 1.0));
    }
    panels.push(Panel::of(
        "rail displacement under wheel 1 (downward positive)",
        "z_r (mm)",
        "wheel[1].rail_displacement",
        1e3,
    ));
    panels
}

/// The recorded lines of one run for a set of panels, in memory bounded
/// independently of the run's length: each line keeps at most 2002 points
/// (`MAX_POINTS` + 2, online min/max decimation as the samples arrive), so a
/// study of any length is drawn at constant memory.
#[derive(Debug, Clone)]
pub struct PanelSeries {
    /// Legend text.
    pub label: String,
    /// Distance travelled `s` of the first and the last sample, m.
    span: Option<(f64, f64)>,
    /// `lines[p][v]`: the decimated, scaled history of variable `v` of panel `p`.
    lines: Vec<Vec<Decimated>>,
}

impl PanelSeries {
    /// An empty series of one run for `panels` that will record `samples`
    /// output samples (the rows of the run's CSV), which sets the bucket size
    /// of the decimation; recording more than announced still stays bounded.
    pub fn new(label: &str, panels: &[Panel], samples: usize) -> Self {
        PanelSeries {
            label: label.to_string(),
            span: None,
            lines: panels.iter().map(|p| vec![Decimated::new(samples); p.variables.len()]).collect(),
        }
    }

    /// Records one output sample.
    pub fn record(&mut self, panels: &[Panel], outputs: &Outputs) {
        self.record_values(outputs.distance, |p, v| (panels[p].variables[v].read)(outputs) * panels[p].scale);
    }

    /// Records one sample at distance `distance` (m): `value(p, v)` is the
    /// scaled value of variable `v` of panel `p`.
    pub fn record_values(&mut self, distance: f64, mut value: impl FnMut(usize, usize) -> f64) {
        self.span = Some(match self.span {
            None => (distance, distance),
            Some((first, _)) => (first, distance),
        });
        for (p, lines) in self.lines.iter_mut().enumerate() {
            for (v, line) in lines.iter_mut().enumerate() {
                line.push(distance, value(p, v));
            }
        }
    }

    /// Distance travelled of the first and the last sample recorded, m.
    pub fn span(&self) -> Option<(f64, f64)> {
        self.span
    }

    /// The points `(distance, value)` drawn for variable `v` of panel `p`, in
    /// time order: every sample of a run of at most `MAX_POINTS` (2000) samples,
    /// else the first and last sample and each bucket's extremes.
    pub fn points(&self, p: usize, v: usize) -> Vec<(f64, f64)> {
        self.lines[p][v].points()
    }
}

/// The plotted history of one run.
#[derive(Debug, Clone, Default)]
pub struct PlotSeries {
    /// Legend text.
    pub label: String,
    /// Distance travelled `s`, m.
    pub distance: Vec<f64>,
    /// Force ratio of wheel 1 and 2, –.
    pub force_ratio: [Vec<f64>; 2],
    /// Rail displacement under wheel 1 and 2, mm (downward positive).
    pub rail_displacement_mm: [Vec<f64>; 2],
}

impl PlotSeries {
    /// An empty series with this legend text.
    pub fn new(label: &str) -> Self {
        PlotSeries { label: label.to_string(), ..PlotSeries::default() }
    }
}

/// Most points drawn per line; longer histories keep each bucket's extremes:
/// 1000 buckets' minimum and maximum across a 1000 px figure. (4000 drew no
/// better and held a 30 s run's figure at twice a 2 s run's.)
const MAX_POINTS: usize = 2000;

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::Io(format!("cannot draw the plot: {e}"))
}

/// Keeps every point of a short history; of a long one, the first and last
/// point and the minimum and maximum of each of `MAX_POINTS / 2` buckets.
#[cfg(test)]
fn decimate(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    let mut line = Decimated::new(n);
    for (&x, &y) in x.iter().zip(y).take(n) {
        line.push(x, y);
    }
    line.points()
}

/// The extremes of one bucket of consecutive samples: the first sample of
/// the lowest and of the highest value, with their sample numbers (to keep
/// them in time order).
#[derive(Debug, Clone, Copy)]
struct Bucket {
    low: (u64, f64, f64),
    high: (u64, f64, f64),
}

impl Bucket {
    fn of(k: u64, x: f64, y: f64) -> Self {
        Bucket { low: (k, x, y), high: (k, x, y) }
    }

    /// Adds a later sample (or a later bucket's extremes): on a tie the
    /// earlier sample stays, as a scan in time order finds it.
    fn add(&mut self, later: &Bucket) {
        if later.low.2 < self.low.2 {
            self.low = later.low;
        }
        if later.high.2 > self.high.2 {
            self.high = later.high;
        }
    }

    fn push_points(&self, points: &mut Vec<(f64, f64)>) {
        let (a, b) = if self.low.0 <= self.high.0 { (self.low, self.high) } else { (self.high, self.low) };
        points.push((a.1, a.2));
        if b.0 != a.0 {
            points.push((b.1, b.2));
        }
    }
}

/// Online min/max decimation of one line, in memory independent of its
/// length. The bucket size is chosen up front from the announced number of
/// samples `n`: 1 (every sample kept) for `n` ≤ [`MAX_POINTS`], else
/// ⌈n / (MAX_POINTS/2)⌉ — the same buckets as decimating the whole history
/// at the end, so the figure does not change. Should more samples arrive
/// than announced, neighbouring buckets are merged pairwise (the bucket size
/// doubles) whenever the buckets are full, which keeps the bound.
#[derive(Debug, Clone)]
struct Decimated {
    /// Samples per bucket.
    bucket_size: u64,
    /// Buckets kept before the closed ones are merged pairwise.
    capacity: usize,
    /// The closed buckets, in time order.
    closed: Vec<Bucket>,
    /// The bucket being filled and its sample count.
    open: Option<(Bucket, u64)>,
    /// Samples pushed.
    count: u64,
    first: (f64, f64),
    last: (f64, f64),
}

impl Decimated {
    fn new(samples: usize) -> Self {
        let (bucket_size, capacity) = if samples <= MAX_POINTS {
            (1, MAX_POINTS)
        } else {
            (samples.div_ceil(MAX_POINTS / 2) as u64, MAX_POINTS / 2)
        };
        Decimated {
            bucket_size,
            capacity,
            closed: Vec::with_capacity(capacity),
            open: None,
            count: 0,
            first: (f64::NAN, f64::NAN),
            last: (f64::NAN, f64::NAN),
        }
    }

    fn push(&mut self, x: f64, y: f64) {
        let k = self.count;
        if k == 0 {
            self.first = (x, y);
        }
        self.last = (x, y);
        self.count += 1;
        let sample = Bucket::of(k, x, y);
        let filled = match &mut self.open {
            Some((bucket, filled)) => {
                bucket.add(&sample);
                *filled += 1;
                *filled
            }
            None => {
                // A new bucket: make room first, so that the closed and the
                // open buckets together never exceed the capacity.
                while self.closed.len() >= self.capacity {
                    self.merge_pairwise();
                }
                self.open = Some((sample, 1));
                1
            }
        };
        if filled == self.bucket_size {
            if let Some((bucket, _)) = self.open.take() {
                self.closed.push(bucket);
            }
        }
    }

    /// Halves the closed buckets by merging neighbours and doubles the
    /// bucket size (and, after single samples, halves the capacity: a bucket
    /// of several samples draws two points).
    fn merge_pairwise(&mut self) {
        let merged = self.closed.len().div_ceil(2);
        for i in 0..merged {
            let mut b = self.closed[2 * i];
            if let Some(later) = self.closed.get(2 * i + 1) {
                b.add(later);
            }
            self.closed[i] = b;
        }
        self.closed.truncate(merged);
        if self.bucket_size == 1 {
            self.capacity = MAX_POINTS / 2;
        }
        self.bucket_size *= 2;
    }

    fn points(&self) -> Vec<(f64, f64)> {
        let mut points = Vec::with_capacity(MAX_POINTS + 2);
        let whole = self.bucket_size == 1;
        if !whole && self.count > 0 {
            points.push(self.first);
        }
        for b in self.closed.iter().chain(self.open.as_ref().map(|(b, _)| b)) {
            b.push_points(&mut points);
        }
        if !whole && self.count > 0 {
            points.push(self.last);
        }
        points
    }
}

/// The range of `values`, padded by 5 % below and, to leave room for the
/// legend of `entries` lines, more above.
fn range(values: impl Iterator<Item = f64>, entries: usize) -> (f64, f64) {
    let (lo, hi) = values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = if hi > lo { hi - lo } else { hi.abs().max(1e-9) };
    (lo - 0.05 * span, hi + (0.08 + 0.06 * entries as f64) * span)
}

/// Renders the default figure ([`default_panels`]) as SVG text; `wheels` is
/// 1 (moving force) or 2 (half car).
pub fn render_svg(title: &str, series: &[PlotSeries], wheels: usize) -> Result<String> {
    let panels = default_panels(wheels);
    let general: Vec<PanelSeries> = series
        .iter()
        .map(|s| {
            let mut lines = vec![&s.force_ratio[0]];
            if wheels > 1 {
                lines.push(&s.force_ratio[1]);
            }
            lines.push(&s.rail_displacement_mm[0]);
            let mut general = PanelSeries::new(&s.label, &panels, s.distance.len());
            for (k, &distance) in s.distance.iter().enumerate() {
                general.record_values(distance, |p, _| lines[p][k]);
            }
            general
        })
        .collect();
    render_panels(title, &panels, &general)
}

/// Renders `panels` of every run in `series` (each recorded for these
/// panels, [`PanelSeries::record`]) as SVG text. A panel of one output has
/// one line per run, named by the run; a panel of several outputs names its
/// lines by the output (and the run, when there are several).
pub fn render_panels(title: &str, panels: &[Panel], series: &[PanelSeries]) -> Result<String> {
    render_panels_with_impacts(title, panels, series, &[])
}

/// The impact peaks of one run, per wheel, for the impacts panel of
/// [`render_panels_with_impacts`].
#[derive(Debug, Clone)]
pub struct ImpactSeries {
    /// Legend text.
    pub label: String,
    /// `wheels[c]`: wheel `c + 1`'s impacts as (distance travelled m, peak `F/P_w`), by distance.
    pub wheels: Vec<Vec<(f64, f64)>>,
    /// `bays[c]`: the same impacts as (bay fraction, peak `F/P_w`).
    pub bays: Vec<Vec<(f64, f64)>>,
}

impl ImpactSeries {
    /// The series of run `label` with `wheels` wheels and these impacts.
    pub fn new(label: &str, wheels: usize, impacts: &[crate::impacts::Impact]) -> Self {
        let mut points = vec![Vec::new(); wheels];
        let mut bays = vec![Vec::new(); wheels];
        for i in impacts {
            if let (Some(p), Some(b)) = (points.get_mut(i.wheel - 1), bays.get_mut(i.wheel - 1)) {
                p.push((i.distance, i.peak_force_ratio));
                b.push((i.bay_fraction, i.peak_force_ratio));
            }
        }
        for p in &mut points {
            p.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        ImpactSeries { label: label.to_string(), wheels: points, bays }
    }

    fn is_empty(&self) -> bool {
        self.wheels.iter().all(Vec::is_empty)
    }

    /// Whether some wheel has struck at least [`BAY_PANEL_IMPACTS`] times.
    fn is_long(&self) -> bool {
        self.wheels.iter().any(|w| w.len() >= BAY_PANEL_IMPACTS)
    }
}

/// Caption of the impacts panel.
pub const IMPACT_PANEL_CAPTION: &str = "impact peak against distance travelled";

/// Caption of the panel of impact peaks by their place in the sleeper bay.
pub const BAY_PANEL_CAPTION: &str = "impact peak against its position in the sleeper bay (0 and 1: over a sleeper)";

/// Impacts of one wheel from which on a run also gets the bay panel
/// ([`BAY_PANEL_CAPTION`]): a long run, whose impacts fall all over the bay.
pub const BAY_PANEL_IMPACTS: usize = 8;

/// [`render_panels`], and below them, when any run has impacts, the panel
/// [`IMPACT_PANEL_CAPTION`]: each impact's peak `F/P_w` at the distance
/// travelled, one marked line per run and wheel.
pub fn render_panels_with_impacts(title: &str, panels: &[Panel], series: &[PanelSeries], impacts: &[ImpactSeries]) -> Result<String> {
    let impact_panel = impacts.iter().any(|s| !s.is_empty());
    let bay_panel = impacts.iter().any(ImpactSeries::is_long);
    let areas = panels.len().max(1) + usize::from(impact_panel) + usize::from(bay_panel);
    let (width, height) = (1000u32, 60 + 340 * areas as u32);
    let (x_lo, x_hi) = {
        let lo = series.iter().filter_map(|s| s.span().map(|(first, _)| first)).fold(f64::INFINITY, f64::min);
        let hi = series.iter().filter_map(|s| s.span().map(|(_, last)| last)).fold(f64::NEG_INFINITY, f64::max);
        if lo.is_finite() && hi > lo { (lo, hi) } else { (0.0, 1.0) }
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(plot_error)?;
        let split = root.split_evenly((areas, 1));
        for (p, (area, panel)) in split.iter().zip(panels).enumerate() {
            let lines: Vec<(String, Vec<(f64, f64)>)> = series
                .iter()
                .flat_map(|s| {
                    panel.variables.iter().enumerate().map(move |(n, v)| {
                        let legend = match (panel.variables.len(), series.len()) {
                            (1, _) => s.label.clone(),
                            (_, 1) => v.name.to_string(),
                            _ => format!("{}: {}", s.label, v.name),
                        };
                        (legend, s.points(p, n))
                    })
                })
                .collect();
            let (y_lo, y_hi) = range(lines.iter().flat_map(|l| l.1.iter().map(|&(_, y)| y)), lines.len());
            let mut chart = ChartBuilder::on(area)
                .caption(panel.caption.as_str(), ("sans-serif", 15))
                .margin(12)
                .x_label_area_size(45)
                .y_label_area_size(70)
                .build_cartesian_2d(x_lo..x_hi, y_lo..y_hi)
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc("distance travelled s (m)")
                .y_desc(panel.y_label.as_str())
                .label_style(("sans-serif", 13))
                .light_line_style(RGBColor(238, 238, 238))
                .draw()
                .map_err(plot_error)?;
            for (k, (legend, points)) in lines.iter().enumerate() {
                let color = PALETTE[k % PALETTE.len()];
                chart
                    .draw_series(LineSeries::new(points.iter().copied(), color.stroke_width(1)))
                    .map_err(plot_error)?
                    .label(legend.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2)));
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(plot_error)?;
        }
        let mut extra = split.iter().skip(panels.len().max(1));
        if let (true, Some(area)) = (impact_panel, extra.next()) {
            draw_impacts(area, (x_lo, x_hi), impacts, ImpactAxis::Distance)?;
        }
        if let (true, Some(area)) = (bay_panel, extra.next()) {
            draw_impacts(area, (0.0, 1.0), impacts, ImpactAxis::Bay)?;
        }
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// What an impacts panel plots the peaks against.
#[derive(Clone, Copy, PartialEq)]
enum ImpactAxis {
    /// The distance travelled: one marked line per run and wheel.
    Distance,
    /// The bay fraction: markers only.
    Bay,
}

/// An impacts panel on `area`, per run and wheel with impacts.
fn draw_impacts<DB: DrawingBackend>(area: &DrawingArea<DB, plotters::coord::Shift>, x: (f64, f64), impacts: &[ImpactSeries], axis: ImpactAxis) -> Result<()> {
    let (caption, x_desc) = match axis {
        ImpactAxis::Distance => (IMPACT_PANEL_CAPTION, "distance travelled s (m)"),
        ImpactAxis::Bay => (BAY_PANEL_CAPTION, "bay fraction x/l - floor(x/l) (-)"),
    };
    let lines: Vec<(String, &[(f64, f64)])> = impacts
        .iter()
        .flat_map(|s| {
            let points = if axis == ImpactAxis::Bay { &s.bays } else { &s.wheels };
            points.iter().enumerate().filter(|(_, p)| !p.is_empty()).map(move |(c, p)| {
                let legend = if impacts.len() == 1 { format!("wheel {}", c + 1) } else { format!("{}: wheel {}", s.label, c + 1) };
                (legend, p.as_slice())
            })
        })
        .collect();
    let (y_lo, y_hi) = range(lines.iter().flat_map(|l| l.1.iter().map(|p| p.1)), lines.len());
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 15))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x.0..x.1, y_lo..y_hi)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("impact peak F_c / P_w (-)")
        .label_style(("sans-serif", 13))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()
        .map_err(plot_error)?;
    for (k, (legend, points)) in lines.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        if axis == ImpactAxis::Distance {
            chart.draw_series(LineSeries::new(points.iter().copied(), color.mix(0.5).stroke_width(1))).map_err(plot_error)?;
        }
        chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled())))
            .map_err(plot_error)?
            .label(legend.as_str())
            .legend(move |(x, y)| Circle::new((x + 12, y), 3, color.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(plot_error)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The decimation as it was done on the whole history at the end: the
    /// online one must choose the same points.
    fn decimate_whole_history(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
        let n = x.len().min(y.len());
        if n <= MAX_POINTS {
            return x.iter().copied().zip(y.iter().copied()).take(n).collect();
        }
        let bucket = n.div_ceil(MAX_POINTS / 2);
        let mut points = vec![(x[0], y[0])];
        for start in (0..n).step_by(bucket) {
            let end = (start + bucket).min(n);
            let (mut lo, mut hi) = (start, start);
            for i in start..end {
                if y[i] < y[lo] {
                    lo = i;
                }
                if y[i] > y[hi] {
                    hi = i;
                }
            }
            let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
            points.push((x[a], y[a]));
            if b != a {
                points.push((x[b], y[b]));
            }
        }
        points.push((x[n - 1], y[n - 1]));
        points
    }

    #[test]
    fn decimation_keeps_the_extremes() {
        let x: Vec<f64> = (0..100_000).map(|i| i as f64).collect();
        let mut y = vec![0.0; x.len()];
        y[12_345] = 7.0;
        y[67_890] = -3.0;
        let p = decimate(&x, &y);
        assert!(p.len() <= MAX_POINTS + 2);
        assert!(p.contains(&(12_345.0, 7.0)) && p.contains(&(67_890.0, -3.0)));
        assert!(p.windows(2).all(|w| w[0].0 <= w[1].0), "points stay in order");
        assert_eq!(p.first(), Some(&(0.0, 0.0)));
        assert_eq!(p.last(), Some(&(99_999.0, 0.0)));
    }

    #[test]
    fn online_decimation_chooses_the_points_of_the_whole_history() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        for n in [0, 1, 2, 3_999, 4_000, 4_001, 4_002, 12_345, 100_000, 300_001] {
            let x: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
            let y: Vec<f64> = (0..n)
                .map(|_| {
                    seed ^= seed << 13;
                    seed ^= seed >> 7;
                    seed ^= seed << 17;
                    // Few distinct values, so that ties are frequent.
                    (seed % 17) as f64
                })
                .collect();
            assert_eq!(decimate(&x, &y), decimate_whole_history(&x, &y), "{n} samples");
        }
    }

    #[test]
    fn more_samples_than_announced_stay_bounded_and_keep_the_extremes() {
        for announced in [0, 10_000] {
            let mut line = Decimated::new(announced);
            let n = 1_000_003u64;
            for k in 0..n {
                let y = match k {
                    123_457 => 5.0,
                    876_543 => -2.0,
                    _ => (k as f64 * 1e-3).sin(),
                };
                line.push(k as f64, y);
                assert!(line.closed.len() + usize::from(line.open.is_some()) <= MAX_POINTS, "{announced}: {k}");
            }
            let p = line.points();
            assert!(p.len() <= MAX_POINTS + 2, "{announced}: {} points", p.len());
            assert!(p.len() > MAX_POINTS / 2, "{announced}: only {} points", p.len());
            assert!(p.contains(&(123_457.0, 5.0)) && p.contains(&(876_543.0, -2.0)));
            assert!(p.windows(2).all(|w| w[0].0 <= w[1].0), "points stay in order");
            assert_eq!(p.first(), Some(&(0.0, 0.0)));
            assert_eq!(p.last().map(|l| l.0), Some((n - 1) as f64));
        }
    }
}
