//! A Monte Carlo run's pictures ([`MonteCarloPlot`]): the landing points on a map of the ground
//! round the pad, with each body's 1, 2 and 3 standard-deviation ellipses, a scale bar and a
//! north arrow (north is up, east right, one metre as long both ways); and the apogee's
//! histogram with its mean. A failed flight has no landing and no apogee and is left out of
//! both; the caption counts them.

use hpr_api::{HprError, Result};
use hpr_engine::monte_carlo::statistics::landings_by_body;
use hpr_engine::monte_carlo::MonteCarlo;
use plotters::prelude::*;

use crate::chart::padded_range;
use crate::drawing_error;

/// The map's size, px.
const MAP_PX: (u32, u32) = (820, 820);
/// The histogram's size, px.
const HISTOGRAM_PX: (u32, u32) = (900, 480);
/// The space the axes' labels take, px (left, bottom), and the margin, px.
const LABEL_AREA_PX: (u32, u32) = (80, 50);
const MARGIN_PX: u32 = 14;
const CAPTION_PX: u32 = 40;

/// The kinds of Monte Carlo picture.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MonteCarloPlot {
    /// The landing points with their sigma ellipses, a scale bar and a north arrow.
    Landing,
    /// The apogee's histogram.
    Apogee,
}

impl MonteCarloPlot {
    /// Every kind, in the order `hpr mc --plot` writes them.
    pub const ALL: [MonteCarloPlot; 2] = [Self::Landing, Self::Apogee];

    /// The kind's name and its file's stem (`landing.svg`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Landing => "landing",
            Self::Apogee => "apogee",
        }
    }
}

impl std::str::FromStr for MonteCarloPlot {
    type Err = HprError;

    fn from_str(text: &str) -> Result<Self> {
        let wanted = hpr_engine::rocket::normalise_choice(text);
        Self::ALL
            .into_iter()
            .find(|kind| kind.name() == wanted)
            .ok_or_else(|| HprError::invalid(format!("a Monte Carlo plot is one of landing, apogee, got `{text}`")))
    }
}

/// The SVG of one kind of picture of `run`.
pub fn plot_monte_carlo(run: &MonteCarlo, kind: MonteCarloPlot) -> Result<String> {
    match kind {
        MonteCarloPlot::Landing => landing_map(run),
        MonteCarloPlot::Apogee => apogee_histogram(run),
    }
}

/// A length of 1, 2 or 5 times a power of ten near `about`.
pub fn round_length(about: f64) -> f64 {
    if !(about.is_finite() && about > 0.0) {
        return 1.0;
    }
    let power = 10f64.powf(about.log10().floor());
    [5.0, 2.0, 1.0].into_iter().map(|f| f * power).find(|&length| length <= about).unwrap_or(power)
}

fn landing_map(run: &MonteCarlo) -> Result<String> {
    let bodies = landings_by_body(run);
    let error = |e| drawing_error("landing map", e);
    // The map holds the pad, every landing and every ellipse, one metre the same both ways.
    let mut east: Vec<f64> = vec![0.0];
    let mut north: Vec<f64> = vec![0.0];
    for body in &bodies {
        east.extend(&body.east_m);
        north.extend(&body.north_m);
        for ellipse in body.sigma_ellipses.iter().flatten() {
            let outline = ellipse.outline_m(72);
            east.extend(outline.iter().map(|p| p.0));
            north.extend(outline.iter().map(|p| p.1));
        }
    }
    let (x_range, y_range) = (padded_range(east.into_iter()), padded_range(north.into_iter()));
    let half = 0.5 * (x_range.end - x_range.start).max(y_range.end - y_range.start);
    let (cx, cy) = (0.5 * (x_range.start + x_range.end), 0.5 * (y_range.start + y_range.end));
    let (x_range, y_range) = ((cx - half)..(cx + half), (cy - half)..(cy + half));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, MAP_PX).into_drawing_area();
        root.fill(&WHITE).map_err(error)?;
        let failed = run.failed();
        let caption = format!("Landings of {} flights ({} failed, left out)", run.runs, failed);
        // The plotting area is square: the label areas and margins are the same size both ways.
        let mut chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 18))
            .margin(MARGIN_PX)
            .margin_right(MARGIN_PX + LABEL_AREA_PX.0 - LABEL_AREA_PX.1 + CAPTION_PX)
            .x_label_area_size(LABEL_AREA_PX.0)
            .y_label_area_size(LABEL_AREA_PX.0)
            .build_cartesian_2d(x_range.clone(), y_range.clone())
            .map_err(error)?;
        chart
            .configure_mesh()
            .x_desc("east of the pad, m")
            .y_desc("north of the pad, m")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(error)?;
        for (index, body) in bodies.iter().enumerate() {
            let colour = Palette99::pick(index).to_rgba();
            let points = body.east_m.iter().zip(&body.north_m).map(|(&e, &n)| Circle::new((e, n), 2, colour.filled()));
            chart
                .draw_series(points)
                .map_err(error)?
                .label(format!("{}: {} landings", body.body, body.east_m.len()))
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, colour.filled()));
            for (k, ellipse) in body.sigma_ellipses.iter().flatten().enumerate() {
                let style = colour.mix(1.0 - 0.25 * k as f64).stroke_width(2);
                chart
                    .draw_series(LineSeries::new(ellipse.outline_m(144), style))
                    .map_err(error)?
                    .label(format!("{}: {} sigma ({:.1}%)", body.body, k + 1, 100.0 * ellipse.probability))
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
            }
        }
        let pad = vec![Cross::new((0.0, 0.0), 8, BLACK.stroke_width(2))];
        chart.draw_series(pad).map_err(error)?.label("pad").legend(|(x, y)| Cross::new((x + 10, y), 5, BLACK));
        // The scale bar, a round length near a fifth of the map, at the bottom left.
        let width = x_range.end - x_range.start;
        let bar_m = round_length(width / 5.0);
        let (bx, by) = (x_range.start + 0.05 * width, y_range.start + 0.05 * width);
        let bar = vec![(bx, by), (bx + bar_m, by)];
        chart.draw_series(std::iter::once(PathElement::new(bar, BLACK.stroke_width(3)))).map_err(error)?;
        let ticks = [bx, bx + bar_m]
            .map(|x| PathElement::new(vec![(x, by - 0.01 * width), (x, by + 0.01 * width)], BLACK.stroke_width(2)));
        chart.draw_series(ticks).map_err(error)?;
        let bar_label = Text::new(format!("{} m", bar_m), (bx, by + 0.045 * width), ("sans-serif", 14).into_font());
        chart.draw_series(std::iter::once(bar_label)).map_err(error)?;
        // The north arrow at the top left: a shaft, its head and an N.
        let (ax, ay) = (x_range.start + 0.07 * width, y_range.end - 0.2 * width);
        let shaft = PathElement::new(vec![(ax, ay), (ax, ay + 0.1 * width)], BLACK.stroke_width(3));
        let head = Polygon::new(
            vec![
                (ax, ay + 0.13 * width),
                (ax - 0.02 * width, ay + 0.09 * width),
                (ax + 0.02 * width, ay + 0.09 * width),
            ],
            BLACK.filled(),
        );
        chart.draw_series(std::iter::once(shaft)).map_err(error)?;
        chart.draw_series(std::iter::once(head)).map_err(error)?;
        let n = Text::new("N", (ax - 0.012 * width, ay - 0.015 * width), ("sans-serif", 20).into_font());
        chart.draw_series(std::iter::once(n)).map_err(error)?;
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(error)?;
        root.present().map_err(error)?;
    }
    Ok(svg)
}

fn apogee_histogram(run: &MonteCarlo) -> Result<String> {
    let error = |e| drawing_error("apogee histogram", e);
    let apogees: Vec<f64> = run.column("apogee_m").unwrap_or_default().into_iter().filter(|a| a.is_finite()).collect();
    let spread = run.apogee_spread();
    let x_range = padded_range(apogees.iter().copied());
    // About the square root of the count of bins, 5 to 40 of them.
    let bins = ((apogees.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
    let width_m = (x_range.end - x_range.start) / bins as f64;
    let mut counts = vec![0usize; bins];
    for apogee in &apogees {
        let bin = (((apogee - x_range.start) / width_m).floor() as usize).min(bins - 1);
        counts[bin] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(0).max(1) as f64 * 1.12;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, HISTOGRAM_PX).into_drawing_area();
        root.fill(&WHITE).map_err(error)?;
        let caption = format!(
            "Apogee of {} flights: mean {:.1} m, sd {:.1} m ({} failed, left out)",
            apogees.len(),
            spread.mean,
            spread.sd,
            run.failed()
        );
        let mut chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 18))
            .margin(MARGIN_PX)
            .x_label_area_size(LABEL_AREA_PX.1)
            .y_label_area_size(LABEL_AREA_PX.0)
            .build_cartesian_2d(x_range.clone(), 0.0..top)
            .map_err(error)?;
        chart
            .configure_mesh()
            .x_desc("apogee above the pad, m")
            .y_desc("flights")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(error)?;
        let bars = counts.iter().enumerate().map(|(i, &count)| {
            let x0 = x_range.start + i as f64 * width_m;
            Rectangle::new([(x0, 0.0), (x0 + width_m, count as f64)], BLUE.mix(0.55).filled())
        });
        chart.draw_series(bars).map_err(error)?;
        if spread.mean.is_finite() {
            let mean = vec![(spread.mean, 0.0), (spread.mean, top)];
            chart
                .draw_series(DashedLineSeries::new(mean, 6, 4, RED.stroke_width(2)))
                .map_err(error)?
                .label(format!("mean {:.1} m", spread.mean))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
            chart
                .configure_series_labels()
                .border_style(BLACK)
                .background_style(WHITE.mix(0.85))
                .draw()
                .map_err(error)?;
        }
        root.present().map_err(error)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_round_length_is_one_two_or_five_times_a_power_of_ten() {
        assert_eq!(round_length(730.0), 500.0);
        assert_eq!(round_length(0.3), 0.2);
        assert_eq!(round_length(100.0), 100.0);
        assert_eq!(round_length(f64::NAN), 1.0);
    }
}
