//! Line charts: one or more panels stacked in one SVG figure, each with its lines, a legend
//! when it has several, and vertical markers (a flight's events). Every flight plot is made of
//! these, and [`altitude_against_time`] draws any number of altitude series together (a
//! flight's log beside the model's, several bodies of one flight).

use std::ops::Range;

use hpr_api::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::drawing_error;

/// A figure's width, px.
pub const WIDTH_PX: u32 = 900;
/// One panel's height, px.
pub const PANEL_HEIGHT_PX: u32 = 320;

/// One line: its label (in the legend) and its points; a point that is not finite breaks
/// the line there.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// What it is, as the legend says.
    pub label: String,
    /// Its x values.
    pub x: Vec<f64>,
    /// Its y values, one per x.
    pub y: Vec<f64>,
}

impl Series {
    /// A series of `label` through the points `(x[i], y[i])`.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Self { label: label.into(), x, y }
    }

    /// Its points where both coordinates are finite, in runs broken where one is not.
    fn runs(&self) -> Vec<Vec<(f64, f64)>> {
        let mut runs = vec![Vec::new()];
        for (&x, &y) in self.x.iter().zip(&self.y) {
            if x.is_finite() && y.is_finite() {
                if let Some(run) = runs.last_mut() {
                    run.push((x, y));
                }
            } else if runs.last().is_some_and(|run| !run.is_empty()) {
                runs.push(Vec::new());
            }
        }
        runs.retain(|run| !run.is_empty());
        runs
    }
}

/// A vertical line at `x` with its label (an event at its time).
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// What happened there.
    pub label: String,
    /// Where, in the panel's x units.
    pub x: f64,
}

/// One chart of a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Its title, above it.
    pub title: String,
    /// The x axis's name with its unit.
    pub x_label: String,
    /// The y axis's name with its unit.
    pub y_label: String,
    /// Its lines.
    pub series: Vec<Series>,
    /// Its vertical markers.
    pub markers: Vec<Marker>,
}

impl Panel {
    /// A panel of `series` without markers.
    pub fn new(title: &str, x_label: &str, y_label: &str, series: Vec<Series>) -> Self {
        Self { title: title.into(), x_label: x_label.into(), y_label: y_label.into(), series, markers: Vec::new() }
    }

    /// The same panel with `markers`.
    pub fn with_markers(mut self, markers: Vec<Marker>) -> Self {
        self.markers = markers;
        self
    }
}

/// Several altitude-against-time series on one chart, with markers: a flight's log beside the
/// model's, or each body of a staged flight. Heights in m, times in s.
pub fn altitude_against_time(title: &str, series: Vec<Series>, markers: Vec<Marker>) -> Result<String> {
    let panel = Panel::new(title, "time, s", "height above the pad, m", series).with_markers(markers);
    figure(&[panel])
}

/// The panels stacked in one SVG figure, [`WIDTH_PX`] wide and [`PANEL_HEIGHT_PX`] a panel.
pub fn figure(panels: &[Panel]) -> Result<String> {
    let mut svg = String::new();
    let rows = panels.len().max(1);
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH_PX, PANEL_HEIGHT_PX * rows as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| drawing_error("figure", e))?;
        for (panel, area) in panels.iter().zip(root.split_evenly((rows, 1))) {
            draw_panel(panel, &area)?;
        }
        root.present().map_err(|e| drawing_error("figure", e))?;
    }
    Ok(svg)
}

/// The range of the finite values, widened by a twentieth each way (a unit about a single value).
pub(crate) fn padded_range(values: impl Iterator<Item = f64>) -> Range<f64> {
    let (low, high) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), v| (low.min(v), high.max(v)));
    if !low.is_finite() {
        return 0.0..1.0;
    }
    if high - low < 1e-9 * (1.0 + low.abs()) {
        return (low - 1.0)..(high + 1.0);
    }
    let pad = 0.05 * (high - low);
    (low - pad)..(high + pad)
}

fn draw_panel(panel: &Panel, area: &DrawingArea<SVGBackend<'_>, Shift>) -> Result<()> {
    let error = |e| drawing_error(&format!("chart `{}`", panel.title), e);
    let x_range = padded_range(panel.series.iter().flat_map(|s| s.x.iter().copied()));
    let y_range = padded_range(panel.series.iter().flat_map(|s| s.y.iter().copied()));
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x_range.clone(), y_range.clone())
        .map_err(error)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(error)?;
    for (index, series) in panel.series.iter().enumerate() {
        let colour = Palette99::pick(index).to_rgba();
        for (run_number, run) in series.runs().into_iter().enumerate() {
            let drawn = chart.draw_series(LineSeries::new(run, colour.stroke_width(2))).map_err(error)?;
            if run_number == 0 && panel.series.len() > 1 {
                drawn
                    .label(series.label.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
            }
        }
    }
    let grey = RGBColor(110, 110, 110);
    for marker in panel.markers.iter().filter(|m| x_range.contains(&m.x)) {
        let line = vec![(marker.x, y_range.start), (marker.x, y_range.end)];
        chart.draw_series(DashedLineSeries::new(line, 4, 4, grey.stroke_width(1))).map_err(error)?;
        let label =
            Text::new(marker.label.clone(), (marker.x, y_range.end), ("sans-serif", 12).into_font().color(&grey));
        chart.draw_series(std::iter::once(label)).map_err(error)?;
    }
    if panel.series.len() > 1 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(error)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_series_breaks_where_a_value_is_not_finite() {
        let series = Series::new("h", vec![0.0, 1.0, 2.0, 3.0, 4.0], vec![1.0, f64::NAN, 2.0, 3.0, f64::INFINITY]);
        assert_eq!(series.runs(), vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]);
    }

    #[test]
    fn a_range_is_padded_and_never_empty() {
        assert_eq!(padded_range([0.0, 10.0].into_iter()), -0.5..10.5);
        assert_eq!(padded_range([5.0, f64::NAN].into_iter()), 4.0..6.0);
        assert_eq!(padded_range(std::iter::empty()), 0.0..1.0);
    }
}
