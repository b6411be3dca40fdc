//! The pictures the book's Pictures and maps chapter shows, made here from the bundled example
//! so they can't rot: each file under `docs/src/pictures/` must be what the code draws today.
//! `HPR_BLESS=1` rewrites them after a deliberate change.
#![allow(clippy::unwrap_used)] // tests may unwrap

use std::path::PathBuf;

use hpr_engine::monte_carlo::{Dispersion, MonteCarlo, MonteCarloOptions};
use hpr_formats::example;
use hpr_pictures::flight_plots::{plot_flight, FlightPlot};
use hpr_pictures::monte_carlo_plots::{plot_monte_carlo, MonteCarloPlot};
use hpr_pictures::rocket_drawing::draw_rocket;

fn folder() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/src/pictures")
}

fn check(name: &str, svg: &str) {
    let path = folder().join(name);
    if hpr_testing::bless() {
        std::fs::create_dir_all(folder()).unwrap();
        std::fs::write(&path, svg).unwrap();
    }
    let shown = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(shown == svg, "{} is not what the code draws today; rerun with HPR_BLESS=1", path.display());
}

#[test]
fn the_books_pictures_are_what_the_code_draws() {
    hpr_models::link();
    let rocket = example::rocket().unwrap();
    check("rocket.svg", &draw_rocket(&rocket).unwrap().svg);
    let flight = example::fly().unwrap();
    for kind in FlightPlot::ALL {
        check(&format!("{}.svg", kind.name()), &plot_flight(&flight, kind).unwrap());
    }
    // The chapter's run: `hpr mc --runs 200 --seed 1 --wind-sd 0.2 --wind-from-sd 15 --mass-sd 0.03`.
    let options = MonteCarloOptions {
        runs: 200,
        seed: 1,
        dispersion: Dispersion {
            wind_sd_fraction: 0.2,
            wind_from_sd_deg: 15.0,
            mass_sd_fraction: 0.03,
            ..Dispersion::default()
        },
        flight: example::flight_options(),
    };
    let run = MonteCarlo::run(&rocket, &example::environment().unwrap(), example::RAIL_LENGTH_M, &options).unwrap();
    for kind in MonteCarloPlot::ALL {
        check(&format!("mc-{}.svg", kind.name()), &plot_monte_carlo(&run, kind).unwrap());
    }
}
