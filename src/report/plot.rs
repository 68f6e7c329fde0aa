//! SVG figure of a study, as the paper draws its results: the force ratio
//! `F_c/P_w` of wheel 1 (and wheel 2 for the half car) and the rail
//! displacement under wheel 1 against the distance travelled, every run of
//! the study in each panel, with a legend.

use crate::error::{Error, Result};
use plotters::prelude::*;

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

/// Most points drawn per line; longer histories keep each bucket's extremes.
const MAX_POINTS: usize = 4000;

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

struct Panel {
    caption: &'static str,
    y_desc: &'static str,
    values: fn(&PlotSeries) -> &[f64],
}

fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::Io(format!("cannot draw the plot: {e}"))
}

/// Keeps every point of a short history; of a long one, the first and last
/// point and the minimum and maximum of each of `MAX_POINTS / 2` buckets.
fn decimate(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    if n <= MAX_POINTS {
        return x.iter().copied().zip(y.iter().copied()).take(n).collect();
    }
    let bucket = n.div_ceil(MAX_POINTS / 2);
    let mut points = Vec::with_capacity(MAX_POINTS + 2);
    points.push((x[0], y[0]));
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

/// Renders the figure as SVG text; `wheels` is 1 (moving force) or 2 (half car).
pub fn render_svg(title: &str, series: &[PlotSeries], wheels: usize) -> Result<String> {
    let mut panels = vec![Panel {
        caption: "wheel 1: contact force ratio",
        y_desc: "F_c / P_w (-)",
        values: |s| &s.force_ratio[0],
    }];
    if wheels > 1 {
        panels.push(Panel { caption: "wheel 2: contact force ratio", y_desc: "F_c / P_w (-)", values: |s| &s.force_ratio[1] });
    }
    panels.push(Panel {
        caption: "rail displacement under wheel 1 (downward positive)",
        y_desc: "z_r (mm)",
        values: |s| &s.rail_displacement_mm[0],
    });
    let (width, height) = (1000u32, 60 + 340 * panels.len() as u32);
    let (x_lo, x_hi) = {
        let lo = series.iter().filter_map(|s| s.distance.first().copied()).fold(f64::INFINITY, f64::min);
        let hi = series.iter().filter_map(|s| s.distance.last().copied()).fold(f64::NEG_INFINITY, f64::max);
        if lo.is_finite() && hi > lo { (lo, hi) } else { (0.0, 1.0) }
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(plot_error)?;
        for (area, panel) in root.split_evenly((panels.len(), 1)).iter().zip(&panels) {
            let (y_lo, y_hi) = range(series.iter().flat_map(|s| (panel.values)(s).iter().copied()), series.len());
            let mut chart = ChartBuilder::on(area)
                .caption(panel.caption, ("sans-serif", 15))
                .margin(12)
                .x_label_area_size(45)
                .y_label_area_size(70)
                .build_cartesian_2d(x_lo..x_hi, y_lo..y_hi)
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc("distance travelled s (m)")
                .y_desc(panel.y_desc)
                .label_style(("sans-serif", 13))
                .light_line_style(RGBColor(238, 238, 238))
                .draw()
                .map_err(plot_error)?;
            for (k, s) in series.iter().enumerate() {
                let color = PALETTE[k % PALETTE.len()];
                chart
                    .draw_series(LineSeries::new(decimate(&s.distance, (panel.values)(s)), color.stroke_width(1)))
                    .map_err(plot_error)?
                    .label(s.label.as_str())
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
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
