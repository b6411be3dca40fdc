//! hpr's air, wind and flight from the same ERA5 files RocketPy reads (`rocketpy/weather.py`
//! recorded RocketPy's side): the air at ten heights within 0.1%, the wind within 0.05 m/s, and
//! Calisto's apogee with the same drag curve within 0.5%. With `HPR_BLESS=1` the test rewrites
//! `reports/rocketpy-weather.md`; otherwise the report must be what it would write.

use std::fmt::Write as _;
use std::path::PathBuf;

use hpr_api::{Wind, WindContext};
use hpr_engine::flight::{JetDamping, MomentReference};
use hpr_validation::rocketpy::{fly_in, validation_dir, Reference};

const DAYS: [&str; 3] = ["bella-lui-2020", "ndrt-2020", "euroc-2022-window"];
const AIR_TOLERANCE: f64 = 1e-3;
const WIND_TOLERANCE_M_S: f64 = 0.05;
const APOGEE_TOLERANCE: f64 = 5e-3;

fn shared_weather() -> Option<PathBuf> {
    hpr_testing::shared_data("rocketpy/data/weather")
}

#[test]
fn air_wind_and_apogee_agree_with_rocketpy_on_the_same_era5_days_shared_data() {
    let Some(folder) = shared_weather() else { return };
    let mut report = String::from(
        "# hpr and RocketPy on the same ERA5 days\n\n\
         Written by `HPR_BLESS=1 cargo test -p hpr-validation --test weather`, from RocketPy's values in\n\
         `rocketpy/reference/weather-*.json` (recorded by `rocketpy/weather.py`, RocketPy 1.13.0) and hpr's\n\
         reading of the same files. Each day: the largest relative difference over ten heights from the pad\n\
         and the file's lowest level to 5 km above them (or the file's top) of pressure, temperature, density and speed of sound, the\n\
         largest wind difference, and Calisto's apogee with RocketPy's drag curve. Bounds: 0.1%, 0.05 m/s, 0.5%.\n\n\
         | day | file, time | pressure | temperature | density | sound speed | wind m/s | apogee hpr m | RocketPy m | apogee |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for day in DAYS {
        let reference = Reference::load_weather_day(day).unwrap();
        let spec = &reference.json["day"];
        let file = folder.join(spec["file"].as_str().unwrap());
        let time = spec["time_utc"].as_str().unwrap();
        let (latitude_deg, longitude_deg) =
            (spec["latitude_deg"].as_f64().unwrap(), spec["longitude_deg"].as_f64().unwrap());
        let profile = hpr_formats::weather::read_profile(&file, latitude_deg, longitude_deg, Some(time), None).unwrap();
        let wind = profile.wind();
        let mut worst = [0.0_f64; 5];
        for row in reference.json["air"].as_array().unwrap() {
            let height_m = row["height_m"].as_f64().unwrap();
            let air = profile.air_at(height_m).unwrap();
            let velocity =
                wind.velocity_enu_m_s(&WindContext { time_s: 0.0, height_m, ground_elevation_m: 0.0 }).unwrap();
            let relative = |ours: f64, key: &str| (ours / row[key].as_f64().unwrap() - 1.0).abs();
            let differences = [
                relative(air.pressure_pa, "pressure_pa"),
                relative(air.temperature_k, "temperature_k"),
                relative(air.density_kg_m3, "density_kg_m3"),
                relative(air.speed_of_sound_m_s, "speed_of_sound_m_s"),
                (velocity.x - row["wind_east_m_s"].as_f64().unwrap())
                    .hypot(velocity.y - row["wind_north_m_s"].as_f64().unwrap()),
            ];
            for (slot, difference) in worst.iter_mut().zip(differences) {
                *slot = slot.max(difference);
            }
        }
        // RocketPy 1.13's rotational equations, as the suite's other flights fly them.
        let flown = fly_in(
            &reference,
            |environment| Ok(environment.with_profile(profile.clone())),
            |options| {
                options.moment_reference = MomentReference::RocketPy113;
                options.jet_damping = JetDamping::RocketPy;
            },
        )
        .unwrap();
        let apogee_m = flown.flight.summary().apogee_m - flown.start_height_m;
        let rocketpy_m = reference.json["metrics"]["apogee_agl_m"].as_f64().unwrap();
        let apogee = (apogee_m / rocketpy_m - 1.0).abs();
        let _ = writeln!(
            report,
            "| {day} | {} {time} | {:.3}% | {:.3}% | {:.3}% | {:.3}% | {:.3} | {apogee_m:.1} | {rocketpy_m:.1} | {:+.3}% |",
            spec["file"].as_str().unwrap(),
            100.0 * worst[0],
            100.0 * worst[1],
            100.0 * worst[2],
            100.0 * worst[3],
            worst[4],
            100.0 * (apogee_m / rocketpy_m - 1.0)
        );
        assert!(worst[..4].iter().all(|w| *w <= AIR_TOLERANCE), "{day}: air differs by {worst:?}");
        assert!(worst[4] <= WIND_TOLERANCE_M_S, "{day}: wind differs by {} m/s", worst[4]);
        assert!(apogee <= APOGEE_TOLERANCE, "{day}: apogee {apogee_m} m against RocketPy's {rocketpy_m} m");
    }
    let path = validation_dir().join("reports/rocketpy-weather.md");
    if hpr_testing::bless() {
        std::fs::write(&path, &report).unwrap();
    } else {
        let recorded = std::fs::read_to_string(&path).unwrap_or_default();
        assert_eq!(
            recorded, report,
            "the report is not what the test writes now; rerun with HPR_BLESS=1 if this is meant"
        );
    }
    print!("{report}");
}
