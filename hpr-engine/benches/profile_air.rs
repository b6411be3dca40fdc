//! A flight in the day's air against one in the 1976 standard: the bundled example rocket (the
//! book's Python chapter's first flight) at Bella Lui's pad on 22 February 2020 at 13:00 UTC, in
//! `ussa1976` with a constant wind, in that day's ERA5 profile with the same constant wind (the
//! air alone), and in the profile's air and wind (the whole day). Without the shared data it
//! flies our CSV fixture's profile at the example's own site instead, and says so. The issue's
//! bound: a flight in a profile costs at most 1.5 times one in the standard.
//! `cargo bench -p hpr-engine --bench profile_air` prints the medians.

use criterion::{criterion_group, criterion_main, Criterion};
use hpr_engine::environment::Environment;
use hpr_engine::flight::Flight;
use hpr_formats::example;
use hpr_formats::weather::read_profile;

fn profile_air(c: &mut Criterion) {
    hpr_models::link();
    let bella_lui = hpr_testing::shared_data("rocketpy/data/weather/bella_lui_weather_data_ERA5.nc");
    let ((latitude_deg, longitude_deg, elevation_m), profile) = match &bella_lui {
        Some(path) => (
            (47.213476, 9.003336, 407.0),
            read_profile(path, 47.213476, 9.003336, Some("2020-02-22T13:00Z"), None).expect("the ERA5 day reads"),
        ),
        None => {
            eprintln!("profile_air: no shared data; flying the CSV fixture's profile at the example's site");
            let csv = concat!(env!("CARGO_MANIFEST_DIR"), "/../hpr-formats/tests/fixtures/weather/profile.csv");
            (
                (example::LATITUDE_DEG, example::LONGITUDE_DEG, example::ELEVATION_M),
                read_profile(csv, 0.0, 0.0, None, None).expect("the fixture reads"),
            )
        }
    };
    let rocket = example::rocket().expect("the example builds");
    let options = example::flight_options();
    let standard = Environment::new(latitude_deg, longitude_deg, elevation_m)
        .and_then(|site| site.with_constant_wind(example::WIND_SPEED_M_S, example::WIND_FROM_DEG))
        .expect("the site");
    let profile_air_only = standard
        .clone()
        .with_profile(profile.clone())
        .with_constant_wind(example::WIND_SPEED_M_S, example::WIND_FROM_DEG)
        .expect("the wind");
    let whole_day = standard.clone().with_profile(profile);
    for (name, environment) in [
        ("ussa1976_constant_wind", &standard),
        ("profile_air_constant_wind", &profile_air_only),
        ("profile_air_and_wind", &whole_day),
    ] {
        c.bench_function(&format!("first_flight_{name}"), |b| {
            b.iter(|| Flight::new(&rocket, environment, example::RAIL_LENGTH_M, options.clone()).expect("it flies"))
        });
    }
}

criterion_group!(benches, profile_air);
criterion_main!(benches);
