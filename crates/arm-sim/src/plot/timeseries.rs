//! Time-series plots: stacked panels over one time axis (joint torque, spring twist, contact
//! force, …), each with its own unit and several labelled series.

use super::{PlotError, SERIES_COLOURS};
use plotters::prelude::*;

/// One curve of a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    /// Legend label.
    pub label: String,
    /// Values, one per sample of the plot's time axis.
    pub values: Vec<f64>,
}

/// One panel: a quantity with its unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Y axis label with its unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<TimeSeries>,
}

/// A figure of stacked panels.
#[derive(Debug, Clone, PartialEq)]
pub struct TimePlot {
    /// Title.
    pub title: String,
    /// Sample times, s.
    pub time_s: Vec<f64>,
    /// Panels, top to bottom.
    pub panels: Vec<Panel>,
}

/// Renders `plot` to an SVG document.
pub fn render_timeseries(plot: &TimePlot) -> Result<String, PlotError> {
    let title = plot.title.as_str();
    let n = plot.time_s.len();
    if n < 2 || plot.panels.is_empty() {
        return Err(PlotError::invalid(
            title,
            "need at least two samples and one panel",
        ));
    }
    for p in &plot.panels {
        for s in &p.series {
            if s.values.len() != n {
                return Err(PlotError::invalid(
                    title,
                    format!(
                        "series `{}` has {} values for {} times",
                        s.label,
                        s.values.len(),
                        n
                    ),
                ));
            }
        }
    }
    let (t0, t1) = (plot.time_s[0], plot.time_s[n - 1]);
    // Long runs are thinned for drawing only: every k-th sample, keeping the extremes of each
    // bucket so that short spikes (impacts) stay visible.
    let stride = (n / 4000).max(1);
    let height = 60 + 240 * plot.panels.len() as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| PlotError::draw(title, e))?;
        let root = root
            .titled(title, ("sans-serif", 22))
            .map_err(|e| PlotError::draw(title, e))?;
        let areas = root.split_evenly((plot.panels.len(), 1));
        for (panel, area) in plot.panels.iter().zip(areas.iter()) {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for s in &panel.series {
                for v in s.values.iter().filter(|v| v.is_finite()) {
                    lo = lo.min(*v);
                    hi = hi.max(*v);
                }
            }
            if !lo.is_finite() {
                lo = -1.0;
                hi = 1.0;
            }
            if hi - lo < 1e-12 {
                lo -= 0.5;
                hi += 0.5;
            }
            let pad = 0.05 * (hi - lo);
            let mut chart = ChartBuilder::on(area)
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(70)
                .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
                .map_err(|e| PlotError::draw(title, e))?;
            chart
                .configure_mesh()
                .x_desc("time (s)")
                .y_desc(panel.y_label.as_str())
                .draw()
                .map_err(|e| PlotError::draw(title, e))?;
            for (i, s) in panel.series.iter().enumerate() {
                let colour = SERIES_COLOURS[i % SERIES_COLOURS.len()];
                let mut points = Vec::with_capacity(2 * n / stride + 2);
                for start in (0..n).step_by(stride) {
                    let end = (start + stride).min(n);
                    let bucket = &s.values[start..end];
                    let (imin, imax) = bucket.iter().enumerate().fold((0, 0), |(a, b), (k, v)| {
                        (
                            if *v < bucket[a] { k } else { a },
                            if *v > bucket[b] { k } else { b },
                        )
                    });
                    let (first, second) = if imin <= imax {
                        (imin, imax)
                    } else {
                        (imax, imin)
                    };
                    for k in [first, second] {
                        let v = bucket[k];
                        if v.is_finite() {
                            points.push((plot.time_s[start + k], v));
                        }
                    }
                }
                chart
                    .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                    .map_err(|e| PlotError::draw(title, e))?
                    .label(s.label.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
            }
            super::draw_legend(&mut chart, SeriesLabelPosition::UpperRight, None, title)?;
        }
        root.present().map_err(|e| PlotError::draw(title, e))?;
    }
    Ok(svg)
}
