//! XY plots of sweep results: labelled point series (optionally joined), with horizontal
//! reference lines (a force limit, a rating).

use super::{pad_range, PlotError, SERIES_COLOURS};
use plotters::prelude::*;

/// Size of an XY plot, pixels.
const SIZE_PX: (u32, u32) = (900, 600);

/// One series of points.
#[derive(Debug, Clone, PartialEq)]
pub struct XySeries {
    /// Legend label.
    pub label: String,
    /// Points `(x, y)`; non-finite ones are skipped.
    pub points: Vec<(f64, f64)>,
    /// Join the points (sorted by x) with a line.
    pub line: bool,
}

/// A horizontal reference line.
#[derive(Debug, Clone, PartialEq)]
pub struct HLine {
    /// Its y value.
    pub y: f64,
    /// Its legend label.
    pub label: String,
}

/// An XY plot.
#[derive(Debug, Clone, PartialEq)]
pub struct XyPlot {
    /// Title.
    pub title: String,
    /// X axis label with unit.
    pub x_label: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// The series.
    pub series: Vec<XySeries>,
    /// Reference lines.
    pub hlines: Vec<HLine>,
}

/// Renders `plot` to an SVG document.
pub fn render_xy(plot: &XyPlot) -> Result<String, PlotError> {
    let title = plot.title.as_str();
    let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in plot
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(finite)
    {
        x0 = x0.min(p.0);
        x1 = x1.max(p.0);
        y0 = y0.min(p.1);
        y1 = y1.max(p.1);
    }
    for h in plot.hlines.iter().filter(|h| h.y.is_finite()) {
        y0 = y0.min(h.y);
        y1 = y1.max(h.y);
    }
    if !(x0.is_finite() && y0.is_finite()) {
        return Err(PlotError::invalid(title, "no finite point to plot"));
    }
    let (x0, x1) = pad_range((x0, x1), 0.05);
    let (y0, y1) = pad_range((y0.min(0.0), y1), 0.05);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE).map_err(|e| PlotError::draw(title, e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| PlotError::draw(title, e))?;
        chart
            .configure_mesh()
            .x_desc(plot.x_label.as_str())
            .y_desc(plot.y_label.as_str())
            .draw()
            .map_err(|e| PlotError::draw(title, e))?;
        for (k, s) in plot.series.iter().enumerate() {
            let colour = SERIES_COLOURS[k % SERIES_COLOURS.len()];
            let mut pts: Vec<(f64, f64)> = s.points.iter().filter(finite).copied().collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            if s.line {
                chart
                    .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
                    .map_err(|e| PlotError::draw(title, e))?;
            }
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, colour.filled())))
                .map_err(|e| PlotError::draw(title, e))?
                .label(s.label.as_str())
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, colour.filled()));
        }
        for (k, h) in plot.hlines.iter().enumerate() {
            let colour = SERIES_COLOURS[(plot.series.len() + k) % SERIES_COLOURS.len()];
            chart
                .draw_series(LineSeries::new(
                    vec![(x0, h.y), (x1, h.y)],
                    colour.stroke_width(1),
                ))
                .map_err(|e| PlotError::draw(title, e))?
                .label(h.label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, None, title)?;
        root.present().map_err(|e| PlotError::draw(title, e))?;
    }
    Ok(svg)
}
