//! The weather readers against the real ERA5 files RocketPy ships (`../shared/data`), and against
//! fixtures of our own (`tests/fixtures/weather`, made by its `make_fixtures.py`).

use std::path::PathBuf;

use hpr_formats::weather::netcdf::PressureLevelFile;
use hpr_formats::weather::time::parse_iso8601_utc;

fn shared_weather() -> Option<PathBuf> {
    hpr_testing::shared_data("rocketpy/data/weather")
}

/// Each of the five files, a site inside its grid and a time inside its span.
const FILES: [(&str, f64, f64, &str); 5] = [
    ("bella_lui_weather_data_ERA5.nc", 47.213476, 9.003336, "2020-02-22T13:00Z"),
    ("ndrt_2020_weather_data_ERA5.nc", 41.775447, -86.572467, "2020-02-23T16:00Z"),
    ("euroc_2022_all_windows.nc", 39.388692, -8.287814, "2022-10-13T15:00Z"),
    ("euroc_2023_all_windows.nc", 39.388692, -8.287814, "2023-10-13T13:00Z"),
    ("hedy_euroc_2025_weather_data.nc", 39.3897, -8.2889639, "2025-10-12T16:30Z"),
];

#[test]
fn every_rocketpy_weather_file_reads_and_gives_a_profile_shared_data() {
    let Some(folder) = shared_weather() else { return };
    for (name, latitude_deg, longitude_deg, time) in FILES {
        let file = PressureLevelFile::open(folder.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let first = hpr_formats::weather::time::format_utc(file.times_s()[0]);
        let last = hpr_formats::weather::time::format_utc(*file.times_s().last().unwrap());
        let profile = file
            .profile(latitude_deg, longitude_deg, parse_iso8601_utc(time).unwrap(), None)
            .unwrap_or_else(|e| panic!("{name} ({first} to {last}): {e}"));
        println!("{name}: {} times {first} to {last}; {}", file.times_s().len(), profile.describe());
        let levels = profile.levels();
        assert_eq!(levels.len(), file.levels_pa().len());
        for level in levels {
            assert!((180.0..330.0).contains(&level.temperature_k), "{name}: {level:?}");
            assert!(level.wind_east_m_s.abs() < 150.0 && level.wind_north_m_s.abs() < 150.0, "{name}: {level:?}");
        }
        // The lowest level sits near the ground, the highest far up.
        assert!(levels[0].height_m < 1_500.0 && levels[0].pressure_pa >= 85_000.0, "{name}: {:?}", levels[0]);
    }
}

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/weather")).join(name)
}

/// What `make_fixtures.py` wrote at level `base` for a site and hours after the first time.
fn linear(base: f64, latitude_deg: f64, longitude_deg: f64, hours: f64) -> f64 {
    base + 0.5 * latitude_deg + 0.25 * longitude_deg + 2.0 * hours
}

#[test]
fn a_site_between_grid_points_and_a_time_between_file_times_are_interpolated() {
    // Both formats, the classic one packed into shorts (so good to its packing's step).
    for (name, tolerance) in [("era5_like_netcdf4.nc", 1e-9), ("era5_like_classic.nc", 2e-3)] {
        let file = PressureLevelFile::open(fixture(name)).unwrap();
        let (latitude_deg, longitude_deg) = (47.3, 9.1);
        let profile =
            file.profile(latitude_deg, longitude_deg, parse_iso8601_utc("2020-02-22T03:00Z").unwrap(), None).unwrap();
        let levels = profile.levels();
        // Sorted upward: 1000, 925, 850, 700 hPa.
        let expected = [
            (100.0, 285.0, 1.0, 1.0, 100_000.0),
            (750.0, 280.0, 3.0, 0.0, 92_500.0),
            (1450.0, 275.0, 6.0, -2.0, 85_000.0),
            (3000.0, 265.0, 12.0, -4.0, 70_000.0),
        ];
        for (level, (height, t, u, v, p)) in levels.iter().zip(expected) {
            let height_m = hpr_models::atmosphere::geometric_height_m(linear(height, latitude_deg, longitude_deg, 3.0));
            assert!((level.height_m - height_m).abs() < tolerance * 10.0, "{name}: {level:?} against {height_m}");
            assert!(
                (level.temperature_k - linear(t, latitude_deg, longitude_deg, 3.0)).abs() < tolerance,
                "{name}: {level:?}"
            );
            assert!(
                (level.wind_east_m_s - linear(u, latitude_deg, longitude_deg, 3.0)).abs() < tolerance,
                "{name}: {level:?}"
            );
            assert!(
                (level.wind_north_m_s - linear(v, latitude_deg, longitude_deg, 3.0)).abs() < tolerance,
                "{name}: {level:?}"
            );
            assert_eq!(level.pressure_pa, p);
        }
        assert!(profile.source().starts_with(&format!("{name} at 2020-02-22T03:00Z")), "{}", profile.source());
    }
}

#[test]
fn ensemble_members_are_each_a_profile() {
    let file = PressureLevelFile::open(fixture("ensemble_netcdf4.nc")).unwrap();
    assert_eq!(file.members(), 2);
    let time_s = parse_iso8601_utc("2020-02-22T06:00Z").unwrap();
    let first = file.profile(47.5, 9.0, time_s, Some(0)).unwrap();
    let second = file.profile(47.5, 9.0, time_s, Some(1)).unwrap();
    // The script offsets member m by 10 m, K and m/s.
    assert!((second.levels()[0].temperature_k - first.levels()[0].temperature_k - 10.0).abs() < 1e-9);
    assert!(second.source().ends_with("ensemble member 1"), "{}", second.source());
    let message = |member| file.profile(47.5, 9.0, time_s, member).unwrap_err().to_string();
    assert_eq!(
        message(None),
        "ensemble_netcdf4.nc: the file holds 2 ensemble members; choose one from 0 to 1 (ensemble_member)"
    );
    assert_eq!(message(Some(2)), "ensemble_netcdf4.nc: ensemble member 2 asked for, but the file holds 2 (0 to 1)");
}

#[test]
fn a_time_or_site_outside_the_file_is_refused_with_its_bounds() {
    let file = PressureLevelFile::open(fixture("era5_like_classic.nc")).unwrap();
    let noon = parse_iso8601_utc("2020-02-22T12:00Z").unwrap();
    let message = |latitude_deg, longitude_deg, time_s| {
        file.profile(latitude_deg, longitude_deg, time_s, None).unwrap_err().to_string()
    };
    assert_eq!(
        message(47.5, 9.0, noon + 60.0),
        "era5_like_classic.nc: the time 2020-02-22T12:01Z is outside the file's, from 2020-02-22T00:00Z to 2020-02-22T12:00Z"
    );
    assert_eq!(
        message(46.9, 9.0, noon),
        "era5_like_classic.nc: the site's latitude 46.9° is outside the file's grid, from 48° to 47°"
    );
    assert_eq!(
        message(47.5, 9.6, noon),
        "era5_like_classic.nc: the site's longitude 9.6° is outside the file's grid, from 8.5° to 9.5°"
    );
    // A longitude given 360° round is the same place.
    assert_eq!(
        file.profile(47.5, 369.0, noon, None).unwrap().levels(),
        file.profile(47.5, 9.0, noon, None).unwrap().levels()
    );
}

#[test]
fn a_file_that_is_not_weather_is_refused() {
    let not_netcdf =
        hpr_formats::weather::netcdf::PressureLevelFile::from_bytes(b"CDF\x01 broken", "broken.nc").unwrap_err();
    assert!(
        not_netcdf
            .to_string()
            .starts_with("broken.nc: expected a netCDF-3 or netCDF-4 file, found what netCDF could not read: "),
        "{not_netcdf}"
    );
    let no_time =
        hpr_formats::weather::read_profile(fixture("era5_like_classic.nc"), 47.5, 9.0, None, None).unwrap_err();
    assert_eq!(
        no_time.to_string(),
        "era5_like_classic.nc is a netCDF weather file of many times: give the launch time (ISO 8601 in UTC, such as 2020-02-22T13:00Z)"
    );
    let text = hpr_formats::weather::read_profile(fixture("make_fixtures.py"), 47.5, 9.0, None, None).unwrap_err();
    assert_eq!(
        text.to_string(),
        "make_fixtures.py: expected a weather file: netCDF (ERA5, GFS), a University of Wyoming sounding list (TEXT:LIST), or a CSV or JSON profile; found text that is none of them"
    );
}

#[test]
fn an_environment_from_an_ensemble_file_holds_every_member_unless_one_is_chosen() {
    use hpr_engine::environment::Environment;
    use hpr_formats::weather::with_weather;
    let site = || Environment::new(47.5, 9.0, 400.0).unwrap();
    let time = Some("2020-02-22T06:00Z");
    let all = with_weather(site(), fixture("ensemble_netcdf4.nc"), time, None).unwrap();
    let members = all.ensemble().expect("an ensemble");
    assert_eq!(members.len(), 2);
    let file = PressureLevelFile::open(fixture("ensemble_netcdf4.nc")).unwrap();
    let time_s = parse_iso8601_utc("2020-02-22T06:00Z").unwrap();
    for (m, member) in members.iter().enumerate() {
        assert_eq!(*member, file.profile(47.5, 9.0, time_s, Some(m)).unwrap());
    }
    assert!(all
        .atmosphere_description()
        .starts_with("an ensemble of 2 members, one drawn per flight (ensemble_netcdf4.nc"));
    let chosen = with_weather(site(), fixture("ensemble_netcdf4.nc"), time, Some(1)).unwrap();
    assert!(chosen.ensemble().is_none());
    assert!(chosen.atmosphere_description().contains("ensemble member 1"), "{}", chosen.atmosphere_description());
    let single = with_weather(site(), fixture("era5_like_netcdf4.nc"), time, None).unwrap();
    assert!(single.ensemble().is_none());
}
