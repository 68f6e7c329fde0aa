//! The figure of a sweep, `OUT/<name>.svg`, of the largest peak force ratio
//! `F/P_w` over the wheels of each point:
//! - a grid over two numeric axes: a heat map (first axis across, second up)
//!   with contour lines of the peak (marching squares on the grid points);
//! - any other grid: the peak against the first numeric axis, one line per
//!   value (combination) of the other axes (at most [`MAX_LINES`]);
//! - a random sweep: the histogram and the empirical CDF of the peak, with
//!   the threshold and the share of points above it.
//!
//! Failed points are left out (grey cells in the heat map).

use super::{value_text, Design, Sweep};
use crate::error::{Error, Result};
use plotters::prelude::*;

/// Most lines of a line plot; further combinations are left out (and said so).
pub const MAX_LINES: usize = 12;

const PALETTE: [RGBColor; 6] =
    [RGBColor(31, 119, 180), RGBColor(214, 39, 40), RGBColor(44, 160, 44), RGBColor(148, 103, 189), RGBColor(255, 127, 14), RGBColor(23, 190, 207)];

/// The label of the peak force ratio's axis and colour bar.
pub const PEAK_LABEL: &str = "peak F/P_w (-)";

/// An axis's label: its scenario key and, when known, its unit,
/// e.g. `wheel1.flats[1].depth (m)`, `speed_kmh (km/h)`.
pub fn axis_label(name: &str) -> String {
    match axis_unit(name) {
        Some(unit) => format!("{name} ({unit})"),
        None => name.to_string(),
    }
}

/// The unit of a scenario key: from its suffix (`_kmh`, `_deg`), else that
/// of the FMU variable of the same quantity (the scenario's
/// `wheel1.flats[1].depth` is the FMU's `wheel[1].flat[1].depth`); `None`
/// for a dimensionless, enumerated or unknown key.
fn axis_unit(name: &str) -> Option<&'static str> {
    if name.ends_with("_kmh") {
        return Some("km/h");
    }
    if name.ends_with("_deg") {
        return Some("deg");
    }
    if matches!(name, "duration" | "output_step") {
        return Some("s");
    }
    let fmi = fmi_name(name);
    crate::fmi2::variables::by_name(&fmi).and_then(|v| v.unit).filter(|u| !u.is_empty() && *u != "1")
}

/// The FMU's name of a scenario key: `wheelN.flats[k].x` → `wheel[N].flat[k].x`
/// (and harmonics alike); other keys are named alike in both.
fn fmi_name(name: &str) -> String {
    let Some((wheel, rest)) = name.strip_prefix("wheel").and_then(|r| r.split_once('.')) else { return name.to_string() };
    if wheel.parse::<usize>().is_err() {
        return name.to_string();
    }
    let rest = rest.replacen("flats[", "flat[", 1).replacen("harmonics[", "harmonic[", 1);
    format!("wheel[{wheel}].{rest}")
}

/// A tick value with 3 significant digits in the table's number form
/// (`2.64e-3`, `120`), not every digit a range step has (`0.0026375`).
fn tick_text(v: f64) -> String {
    let rounded: f64 = format!("{v:.2e}").parse().unwrap_or(v);
    let mut s = String::new();
    crate::report::csv::write_number(&mut s, rounded);
    s
}

fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::Io(format!("cannot draw the sweep figure: {e}"))
}

/// The SVG text; `peaks[i]` is point `i`'s largest peak force ratio (None: failed).
pub fn render(sweep: &Sweep, peaks: &[Option<f64>]) -> Result<String> {
    let title = if sweep.title.is_empty() { sweep.name.clone() } else { sweep.title.clone() };
    match sweep.design {
        Design::Random { .. } => distribution(sweep, &title, peaks),
        Design::Grid => {
            let numeric: Vec<usize> = (0..sweep.axes.len()).filter(|&a| sweep.axes[a].numbers().is_some()).collect();
            if sweep.axes.len() == 2 && numeric.len() == 2 && sweep.axes.iter().all(|a| a.len() >= 2) {
                heat_map(sweep, &title, peaks)
            } else {
                lines(sweep, &title, peaks, numeric.first().copied())
            }
        }
    }
}

/// A finite range around `values`, padded by 5 %.
fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1.0) };
    (lo - pad, hi + pad)
}

/// One line of a line plot: the other axes' indices and its points.
type Line = (Vec<usize>, Vec<(f64, f64)>);

/// Lines of the peak against axis `x` (its values' index when none is numeric).
fn lines(sweep: &Sweep, title: &str, peaks: &[Option<f64>], x: Option<usize>) -> Result<String> {
    let x_axis = x.unwrap_or(0);
    let xs: Vec<f64> = sweep.axes[x_axis].numbers().unwrap_or_else(|| (0..sweep.axes[x_axis].len()).map(|k| k as f64).collect());
    // One line per combination of the other axes' indices.
    let mut groups: Vec<Line> = Vec::new();
    for (i, peak) in peaks.iter().enumerate() {
        let mut index = sweep.grid_index(i);
        let k = index[x_axis];
        index[x_axis] = 0;
        let line = match groups.iter().position(|(g, _)| *g == index) {
            Some(p) => p,
            None => {
                groups.push((index, Vec::new()));
                groups.len() - 1
            }
        };
        if let Some(p) = peak {
            groups[line].1.push((xs[k], *p));
        }
    }
    let left_out = groups.len().saturating_sub(MAX_LINES);
    groups.truncate(MAX_LINES);
    let label = |index: &[usize]| -> String {
        let values = sweep.values(grid_point(sweep, index));
        sweep.axes.iter().zip(&values).enumerate().filter(|(a, _)| *a != x_axis).map(|(_, (a, v))| format!("{} = {}", a.name, value_text(v))).collect::<Vec<_>>().join(", ")
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 640)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(plot_error)?;
        let (x_lo, x_hi) = span(xs.iter().copied());
        let (y_lo, y_hi) = span(groups.iter().flat_map(|g| g.1.iter().map(|p| p.1)).chain([sweep.threshold]));
        let caption = if left_out > 0 { format!("largest peak F/P_w over the wheels ({left_out} more lines not drawn)") } else { "largest peak F/P_w over the wheels".to_string() };
        let mut chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 15))
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x_lo..x_hi, y_lo..y_hi)
            .map_err(plot_error)?;
        let x_desc = if x.is_some() { axis_label(&sweep.axes[x_axis].name) } else { format!("{} (index)", sweep.axes[x_axis].name) };
        chart.configure_mesh().x_desc(x_desc).y_desc(PEAK_LABEL).label_style(("sans-serif", 13)).light_line_style(RGBColor(238, 238, 238)).draw().map_err(plot_error)?;
        chart
            .draw_series(LineSeries::new([(x_lo, sweep.threshold), (x_hi, sweep.threshold)], BLACK.mix(0.5).stroke_width(1)))
            .map_err(plot_error)?
            .label(format!("threshold {} P_w", sweep.threshold))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK.mix(0.5).stroke_width(1)));
        let several = sweep.axes.len() > 1;
        for (k, (index, points)) in groups.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let legend = if several { label(index) } else { "largest peak".to_string() };
            chart
                .draw_series(LineSeries::new(points.iter().copied(), color.stroke_width(2)))
                .map_err(plot_error)?
                .label(legend)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2)));
            chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled()))).map_err(plot_error)?;
        }
        chart.configure_series_labels().position(SeriesLabelPosition::UpperLeft).background_style(WHITE.mix(0.85)).border_style(BLACK).label_font(("sans-serif", 13)).draw().map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// The point of grid index `index`.
fn grid_point(sweep: &Sweep, index: &[usize]) -> usize {
    index.iter().zip(&sweep.axes).fold(0, |i, (&k, a)| i * a.len() + k)
}

/// A colour of the viridis map at `f` in [0, 1].
fn viridis(f: f64) -> RGBColor {
    const ANCHORS: [(f64, f64, f64); 5] = [(68.0, 1.0, 84.0), (59.0, 82.0, 139.0), (33.0, 145.0, 140.0), (94.0, 201.0, 98.0), (253.0, 231.0, 37.0)];
    let f = if f.is_finite() { f.clamp(0.0, 1.0) } else { 0.0 } * (ANCHORS.len() - 1) as f64;
    let k = (f.floor() as usize).min(ANCHORS.len() - 2);
    let t = f - k as f64;
    let (a, b) = (ANCHORS[k], ANCHORS[k + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * t).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Contour levels: about 6 round numbers strictly inside (lo, hi).
fn levels(lo: f64, hi: f64) -> Vec<f64> {
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return Vec::new();
    }
    let raw = (hi - lo) / 6.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * magnitude).find(|&s| s >= raw).unwrap_or(10.0 * magnitude);
    let mut v = (lo / step).floor() * step + step;
    let mut out = Vec::new();
    while v < hi && out.len() < 20 {
        if v > lo {
            out.push(v);
        }
        v += step;
    }
    out
}

/// Segments of the contour at `level` of `z[i][j]` (i across, j up) in index coordinates.
fn contour(z: &[Vec<Option<f64>>], level: f64) -> Vec<[(f64, f64); 2]> {
    let mut segments = Vec::new();
    let nx = z.len();
    let ny = z.first().map_or(0, Vec::len);
    for i in 0..nx.saturating_sub(1) {
        for j in 0..ny.saturating_sub(1) {
            let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let Some(values) = corners.iter().map(|&(a, b)| z[a][b]).collect::<Option<Vec<f64>>>() else { continue };
            // Crossings on the four edges (corner k to k+1).
            let mut crossings = Vec::new();
            for k in 0..4 {
                let (a, b) = (values[k], values[(k + 1) % 4]);
                if (a < level) != (b < level) {
                    let t = (level - a) / (b - a);
                    let (p, q) = (corners[k], corners[(k + 1) % 4]);
                    crossings.push((p.0 as f64 + t * (q.0 as f64 - p.0 as f64), p.1 as f64 + t * (q.1 as f64 - p.1 as f64)));
                }
            }
            match crossings.len() {
                2 => segments.push([crossings[0], crossings[1]]),
                4 => {
                    // A saddle: pair the crossings by the cell's mean.
                    let centre_above = values.iter().sum::<f64>() / 4.0 >= level;
                    if centre_above == (values[0] >= level) {
                        segments.push([crossings[0], crossings[3]]);
                        segments.push([crossings[1], crossings[2]]);
                    } else {
                        segments.push([crossings[0], crossings[1]]);
                        segments.push([crossings[2], crossings[3]]);
                    }
                }
                _ => {}
            }
        }
    }
    segments
}

fn heat_map(sweep: &Sweep, title: &str, peaks: &[Option<f64>]) -> Result<String> {
    let (ax, ay) = (&sweep.axes[0], &sweep.axes[1]);
    let (nx, ny) = (ax.len(), ay.len());
    let xs = ax.numbers().unwrap_or_default();
    let ys = ay.numbers().unwrap_or_default();
    let z: Vec<Vec<Option<f64>>> = (0..nx).map(|i| (0..ny).map(|j| peaks[i * ny + j]).collect()).collect();
    let (lo, hi) = peaks.iter().flatten().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let (lo, hi) = if lo.is_finite() && hi > lo { (lo, hi) } else if lo.is_finite() { (lo - 0.5, lo + 0.5) } else { (0.0, 1.0) };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(plot_error)?;
        let (map_area, bar_area) = root.split_horizontally(880);
        let label_of = |values: &[f64], v: f64| -> String {
            let k = v.round();
            if (v - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < values.len() {
                tick_text(values[k as usize])
            } else {
                String::new()
            }
        };
        let mut chart = ChartBuilder::on(&map_area)
            .caption("largest peak F/P_w over the wheels, contours labelled", ("sans-serif", 15))
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(nx.min(17))
            .y_labels(ny.min(17))
            .x_label_formatter(&|v| label_of(&xs, *v))
            .y_label_formatter(&|v| label_of(&ys, *v))
            .x_desc(axis_label(&ax.name))
            .y_desc(axis_label(&ay.name))
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(plot_error)?;
        chart
            .draw_series((0..nx).flat_map(|i| (0..ny).map(move |j| (i, j))).map(|(i, j)| {
                let color = match z[i][j] {
                    Some(v) => viridis((v - lo) / (hi - lo)).filled(),
                    None => RGBColor(190, 190, 190).filled(),
                };
                Rectangle::new([(i as f64 - 0.5, j as f64 - 0.5), (i as f64 + 0.5, j as f64 + 0.5)], color)
            }))
            .map_err(plot_error)?;
        for level in levels(lo, hi) {
            let segments = contour(&z, level);
            let style = if (level - sweep.threshold).abs() < 1e-12 { RED.stroke_width(3) } else { WHITE.stroke_width(1) };
            for s in &segments {
                chart.draw_series(LineSeries::new(s.iter().copied(), style)).map_err(plot_error)?;
            }
            if let Some(s) = segments.get(segments.len() / 2) {
                chart.draw_series([Text::new(format!("{level}"), s[0], ("sans-serif", 12).into_font().color(&WHITE))]).map_err(plot_error)?;
            }
        }
        // The threshold's contour, in red, when it lies inside the range.
        if sweep.threshold > lo && sweep.threshold < hi {
            for s in contour(&z, sweep.threshold) {
                chart.draw_series(LineSeries::new(s.iter().copied(), RED.stroke_width(2))).map_err(plot_error)?;
            }
        }
        // Colour bar.
        let mut bar = ChartBuilder::on(&bar_area)
            .margin_top(40)
            .margin_bottom(60)
            .margin_right(10)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, lo..hi)
            .map_err(plot_error)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(8)
            .y_desc(PEAK_LABEL)
            .y_label_formatter(&|v| tick_text(*v))
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(plot_error)?;
        let steps = 100;
        bar.draw_series((0..steps).map(|k| {
            let a = lo + (hi - lo) * k as f64 / steps as f64;
            let b = lo + (hi - lo) * (k + 1) as f64 / steps as f64;
            Rectangle::new([(0.0, a), (1.0, b)], viridis((k as f64 + 0.5) / steps as f64).filled())
        }))
        .map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

fn distribution(sweep: &Sweep, title: &str, peaks: &[Option<f64>]) -> Result<String> {
    let mut values: Vec<f64> = peaks.iter().flatten().copied().filter(|v| v.is_finite()).collect();
    values.sort_by(f64::total_cmp);
    let n = values.len();
    let above = values.iter().filter(|&&v| v > sweep.threshold).count();
    let share = if n > 0 { above as f64 / n as f64 } else { 0.0 };
    let (lo, hi) = span(values.iter().copied().chain([sweep.threshold]));
    let bins = ((n as f64).sqrt().round() as usize).clamp(10, 60);
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0usize; bins];
    for &v in &values {
        counts[(((v - lo) / width) as usize).min(bins - 1)] += 1;
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 820)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(plot_error)?;
        let areas = root.split_evenly((2, 1));
        let top = counts.iter().copied().max().unwrap_or(1).max(1) as f64 * 1.1;
        let mut hist = ChartBuilder::on(&areas[0])
            .caption(format!("histogram of the largest peak F/P_w over the wheels, {n} points"), ("sans-serif", 15))
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(lo..hi, 0.0..top)
            .map_err(plot_error)?;
        hist.configure_mesh().x_desc(PEAK_LABEL).y_desc("points").label_style(("sans-serif", 13)).light_line_style(RGBColor(238, 238, 238)).draw().map_err(plot_error)?;
        hist.draw_series(counts.iter().enumerate().map(|(k, &c)| {
            let a = lo + k as f64 * width;
            Rectangle::new([(a, 0.0), (a + width, c as f64)], PALETTE[0].mix(0.7).filled())
        }))
        .map_err(plot_error)?;
        hist.draw_series(LineSeries::new([(sweep.threshold, 0.0), (sweep.threshold, top)], RED.stroke_width(2))).map_err(plot_error)?;
        let mut cdf = ChartBuilder::on(&areas[1])
            .caption(
                format!("empirical CDF; share above {} P_w: {:.1} % ({above} of {n})", sweep.threshold, 100.0 * share),
                ("sans-serif", 15),
            )
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(lo..hi, 0.0..1.0)
            .map_err(plot_error)?;
        cdf.configure_mesh().x_desc(PEAK_LABEL).y_desc("share of points at or below").label_style(("sans-serif", 13)).light_line_style(RGBColor(238, 238, 238)).draw().map_err(plot_error)?;
        let steps = values.iter().enumerate().flat_map(|(k, &v)| [(v, k as f64 / n as f64), (v, (k + 1) as f64 / n as f64)]);
        cdf.draw_series(LineSeries::new(std::iter::once((lo, 0.0)).chain(steps).chain([(hi, 1.0)]), PALETTE[0].stroke_width(2))).map_err(plot_error)?;
        cdf.draw_series(LineSeries::new([(sweep.threshold, 0.0), (sweep.threshold, 1.0)], RED.stroke_width(2)))
            .map_err(plot_error)?
            .label(format!("threshold {} P_w", sweep.threshold))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], RED.stroke_width(2)));
        cdf.configure_series_labels().position(SeriesLabelPosition::LowerRight).background_style(WHITE.mix(0.85)).border_style(BLACK).label_font(("sans-serif", 13)).draw().map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_contour_crosses_a_ramp_where_it_should() {
        let z = vec![vec![Some(0.0), Some(0.0)], vec![Some(2.0), Some(2.0)]];
        let s = contour(&z, 1.0);
        assert_eq!(s.len(), 1);
        assert!(s[0].iter().all(|p| (p.0 - 0.5).abs() < 1e-12));
        assert_eq!(levels(1.0, 4.0), vec![1.5, 2.0, 2.5, 3.0, 3.5]);
    }
}
