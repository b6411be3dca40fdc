//! The pictures as a viewer sees them: each SVG holds the elements its kind must, renders to
//! pixels with a real renderer (resvg) that are not blank, and the rocket's outline lies where
//! its geometry says.
#![allow(clippy::unwrap_used)] // tests may unwrap

use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_engine::monte_carlo::{Dispersion, MonteCarlo, MonteCarloOptions};
use hpr_engine::rocket::Rocket;
use hpr_pictures::chart::{altitude_against_time, Marker, Series};
use hpr_pictures::flight_plots::{plot_flight, FlightPlot};
use hpr_pictures::monte_carlo_plots::{plot_monte_carlo, MonteCarloPlot};
use hpr_pictures::rocket_drawing::draw_rocket;
use resvg::tiny_skia::{Pixmap, Transform};

/// The bundled example rocket (the Python page's first): a 0.22 m ogive nose, a 0.9 m tube of
/// 56.3 mm, three fins (root 0.1 m, tip 0.04 m, span 0.045 m, sweep 0.05 m), an H54.
fn rocket() -> Rocket {
    hpr_models::link();
    hpr_formats::example::rocket().unwrap()
}

/// Whether the SVG holds a text element saying `text` (plotters writes it on its own line).
fn has_text(svg: &str, text: &str) -> bool {
    svg.contains(&format!(">\n{text}\n</text>")) || svg.contains(&format!(">{text}</text>"))
}

/// Renders an SVG to pixels.
fn render(svg: &str) -> Pixmap {
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default()).unwrap();
    let size = tree.size().to_int_size();
    let mut pixmap = Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, Transform::identity(), &mut pixmap.as_mut());
    pixmap
}

/// Whether the pixel at `(x, y)` is painted (not the white background).
fn painted(pixmap: &Pixmap, (x, y): (f64, f64)) -> bool {
    let pixel = pixmap.pixel(x.round() as u32, y.round() as u32).unwrap();
    pixel.alpha() > 0 && (pixel.red() < 235 || pixel.green() < 235 || pixel.blue() < 235)
}

/// The share of the image's pixels that are painted.
fn painted_share(pixmap: &Pixmap) -> f64 {
    let painted = pixmap
        .pixels()
        .iter()
        .filter(|p| p.alpha() > 0 && (p.red() < 235 || p.green() < 235 || p.blue() < 235))
        .count();
    painted as f64 / pixmap.pixels().len() as f64
}

#[test]
fn the_rocket_drawing_holds_each_part_and_its_outline_lies_where_its_geometry_says() {
    let rocket = rocket();
    let drawing = draw_rocket(&rocket).unwrap();
    for class in [
        "class=\"nose\"",
        "class=\"tube\"",
        "class=\"fin-plan\"",
        "class=\"inner-tube motor-mount\"",
        "class=\"mass mass-mass\"",
        "class=\"motor\"",
        "class=\"cg\"",
        "class=\"cp\"",
        "class=\"caption\"",
    ] {
        assert!(drawing.svg.contains(class), "no {class}");
    }
    // Three fins: one up in plan, two at ±120° projected below the body.
    assert_eq!(drawing.svg.matches("class=\"fin-plan\"").count(), 3);
    let pixmap = render(&drawing.svg);
    assert_eq!((pixmap.width() as f64, pixmap.height() as f64), drawing.size_px);
    let r = 0.0563 / 2.0;
    let pixel_m = 1.0 / drawing.px_per_m;
    // Along the tube ahead of the fins, just inside the outline is painted and just outside not.
    for x_m in [0.3, 0.6, 0.9] {
        assert!(painted(&pixmap, drawing.to_px(x_m, r - 2.0 * pixel_m)), "inside at {x_m} m");
        assert!(!painted(&pixmap, drawing.to_px(x_m, r + 3.0 * pixel_m)), "outside at {x_m} m");
        assert!(painted(&pixmap, drawing.to_px(x_m, -r + 2.0 * pixel_m)), "inside below at {x_m} m");
    }
    // The nose: nothing ahead of its tip, and at half its length the ogive's own radius.
    assert!(!painted(&pixmap, drawing.to_px(-3.0 * pixel_m, 0.0)));
    let half_nose_r = rocket.body_radius_at_m(0.11);
    assert!(half_nose_r > 0.0 && half_nose_r < r);
    assert!(painted(&pixmap, drawing.to_px(0.11, half_nose_r - 2.0 * pixel_m)));
    assert!(!painted(&pixmap, drawing.to_px(0.11, half_nose_r + 3.0 * pixel_m)));
    // The top fin's tip: the root's leading edge is 0.1 m ahead of the aft end; at the tip's
    // mid-chord (sweep 0.05 m + 0.02 m), just inside the span is painted, just past it not.
    let x_tip_m = rocket.body_length_m() - 0.1 + 0.05 + 0.02;
    assert!(painted(&pixmap, drawing.to_px(x_tip_m, r + 0.045 - 2.0 * pixel_m)));
    assert!(!painted(&pixmap, drawing.to_px(x_tip_m, r + 0.045 + 3.0 * pixel_m)));
}

fn flight() -> Flight {
    hpr_models::link();
    hpr_formats::example::fly().unwrap()
}

#[test]
fn each_flight_plot_holds_its_lines_and_events_and_is_not_blank() {
    let flight = flight();
    for kind in FlightPlot::ALL {
        let svg = plot_flight(&flight, kind).unwrap();
        assert!(svg.starts_with("<svg"), "{}", kind.name());
        assert!(svg.matches("<polyline").count() >= 2, "{}", kind.name());
        if matches!(kind, FlightPlot::AltitudeSpeed | FlightPlot::Stability) {
            assert!(has_text(&svg, "apogee") && has_text(&svg, "liftoff"), "{}", kind.name());
        }
        let share = painted_share(&render(&svg));
        assert!(share > 0.01, "{} is blank: {share}", kind.name());
    }
}

#[test]
fn several_altitude_series_share_one_chart_with_a_legend() {
    let a = Series::new("log", vec![0.0, 1.0, 2.0], vec![0.0, 50.0, 80.0]);
    let b = Series::new("model", vec![0.0, 1.0, 2.0], vec![0.0, 55.0, 85.0]);
    let svg =
        altitude_against_time("Log and model", vec![a, b], vec![Marker { label: "apogee".into(), x: 2.0 }]).unwrap();
    assert!(has_text(&svg, "log") && has_text(&svg, "model") && has_text(&svg, "apogee"));
    assert!(svg.matches("<polyline").count() >= 2);
}

#[test]
fn the_runs_pictures_hold_their_marks_and_are_not_blank() {
    let site = Environment::new(32.99, -106.97, 1400.0).unwrap().with_constant_wind(5.0, 270.0).unwrap();
    let options = MonteCarloOptions {
        runs: 30,
        seed: 1,
        dispersion: Dispersion { wind_sd_fraction: 0.2, wind_from_sd_deg: 20.0, ..Dispersion::default() },
        flight: FlightOptions { inclination_deg: 85.0, heading_deg: 270.0, ..FlightOptions::default() },
    };
    let run = MonteCarlo::run(&rocket(), &site, 1.8, &options).unwrap();
    let landing = plot_monte_carlo(&run, MonteCarloPlot::Landing).unwrap();
    assert!(landing.matches("<circle").count() >= run.flown());
    assert!(has_text(&landing, "N") && landing.contains("rocket: 1 sigma") && landing.contains("rocket: 3 sigma"));
    assert!(painted_share(&render(&landing)) > 0.01);
    let histogram = plot_monte_carlo(&run, MonteCarloPlot::Apogee).unwrap();
    assert!(histogram.contains("<rect") && histogram.contains("mean"));
    assert!(painted_share(&render(&histogram)) > 0.01);
}

#[test]
fn a_staged_rocket_is_drawn_with_its_stages_and_its_flight_plots_every_body() {
    hpr_models::link();
    let rocket = hpr_formats::example::two_stage_rocket().unwrap();
    let drawing = draw_rocket(&rocket).unwrap();
    assert_eq!(drawing.svg.matches("class=\"stage-joint\"").count(), 1);
    assert!(has_text(&drawing.svg, "sustainer") && has_text(&drawing.svg, "booster"));
    assert!(drawing.svg.contains("; stages sustainer, booster"));
    // The joint lies where the booster's tube begins: the stack above is the single-stage rocket.
    let single = hpr_formats::example::rocket().unwrap();
    let joint_x = drawing.to_px(single.body_length_m(), 0.0).0;
    let x1: f64 =
        drawing.svg.split("class=\"stage-joint\" x1=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
    assert!((x1 - joint_x).abs() < 0.01, "the joint is drawn at {x1} px, the booster begins at {joint_x} px");
    let pixmap = render(&drawing.svg);
    let r = 0.0563 / 2.0;
    let booster_middle_m = single.body_length_m() + hpr_formats::example::BOOSTER_TUBE_M / 2.0;
    assert!(painted(&pixmap, drawing.to_px(booster_middle_m, r - 2.0 / drawing.px_per_m)));

    let flight = Flight::new(
        &rocket,
        &hpr_formats::example::environment().unwrap(),
        hpr_formats::example::RAIL_LENGTH_M,
        hpr_formats::example::flight_options(),
    )
    .unwrap();
    assert_eq!(flight.bodies().len(), 2);
    let trajectory = plot_flight(&flight, FlightPlot::Trajectory).unwrap();
    // Three panels, each a line a body, and the legend names both.
    assert!(trajectory.matches("<polyline").count() >= 6);
    assert!(has_text(&trajectory, "sustainer") && has_text(&trajectory, "booster"));
    let altitude = plot_flight(&flight, FlightPlot::AltitudeSpeed).unwrap();
    assert!(has_text(&altitude, "booster: height") && has_text(&altitude, "sustainer: height"));
    assert!(painted_share(&render(&trajectory)) > 0.01);
}

#[test]
fn a_staged_run_keeps_each_bodys_landing_and_maps_each_bodys_ellipses() {
    hpr_models::link();
    let rocket = hpr_formats::example::two_stage_rocket().unwrap();
    let environment = hpr_formats::example::environment().unwrap();
    let rail_m = hpr_formats::example::RAIL_LENGTH_M;
    let flight = hpr_formats::example::flight_options();
    let nominal = Flight::new(&rocket, &environment, rail_m, flight.clone()).unwrap();
    // With nothing scattered every flight is the nominal one: each body's columns hold its own
    // landing, bit for bit, and the sustainer's are the run's own landing columns.
    let still = MonteCarloOptions { runs: 3, seed: 1, dispersion: Dispersion::default(), flight: flight.clone() };
    let run = MonteCarlo::run(&rocket, &environment, rail_m, &still).unwrap();
    for body in nominal.bodies() {
        for (field, expected) in [
            ("landing_east_m", body.summary.landing.east_m),
            ("landing_north_m", body.summary.landing.north_m),
            ("landing_latitude_deg", body.summary.landing.latitude_deg),
        ] {
            let column = run.column(&format!("{}.{field}", body.name)).unwrap();
            assert!(column.iter().all(|v| v.to_bits() == expected.to_bits()), "{}.{field}: {column:?}", body.name);
        }
    }
    assert_eq!(run.column("sustainer.landing_east_m"), run.column("landing_east_m"));
    assert_ne!(run.column("booster.landing_east_m"), run.column("landing_east_m"));

    let scattered = MonteCarloOptions {
        runs: 12,
        seed: 2,
        dispersion: Dispersion { wind_sd_fraction: 0.3, wind_from_sd_deg: 20.0, ..Dispersion::default() },
        flight,
    };
    let run = MonteCarlo::run(&rocket, &environment, rail_m, &scattered).unwrap();
    let bodies = hpr_engine::monte_carlo::statistics::landings_by_body(&run);
    let names: Vec<&str> = bodies.iter().map(|b| b.body.as_str()).collect();
    assert_eq!(names, ["sustainer", "booster"]);
    for body in &bodies {
        assert_eq!(body.east_m.len(), run.flown());
        let ellipses = body.sigma_ellipses.unwrap();
        let mean_east = body.east_m.iter().sum::<f64>() / body.east_m.len() as f64;
        assert!((ellipses[0].center_east_m - mean_east).abs() < 1e-9, "{}", body.body);
    }
    // The bodies land apart: their ellipses' centres differ.
    let centre = |k: usize| bodies[k].sigma_ellipses.unwrap()[0].center_east_m;
    assert!((centre(0) - centre(1)).abs() > 1.0);
    let landing = plot_monte_carlo(&run, MonteCarloPlot::Landing).unwrap();
    assert!(landing.contains("sustainer: 1 sigma") && landing.contains("booster: 3 sigma"));
    let kml = hpr_formats::kml::monte_carlo_kml(&run, &environment.site(), "staged");
    assert_eq!(kml.matches("<Polygon>").count(), 6);
    assert_eq!(kml.matches("<Point>").count(), 2 * run.flown());
    assert!(kml.contains("<name>flight 0 booster</name>"));
}
