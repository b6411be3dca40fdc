//! Reading a weather file and selecting a profile, as `hpr sim --weather FILE --time T` does:
//! each netCDF file of RocketPy's weather data (two netCDF-3 and three netCDF-4 ERA5 files),
//! read whole from the path and its profile taken between the two grid points nearest the
//! grid's middle and half an hour after its first time (bilinear in the site, linear in time).
//! The bound: under 50 ms a file. `cargo bench -p hpr-formats --bench weather_read`
//! prints the medians; without the shared data it says so and measures nothing.

use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion};
use hpr_formats::weather::netcdf::PressureLevelFile;
use hpr_formats::weather::{read_profile, time::format_utc};

/// Half way between the middle two values of a grid axis (the one value of an axis of one).
fn middle(axis: &[f64]) -> f64 {
    match axis.len() {
        0 => f64::NAN,
        1 => axis[0],
        n => 0.5 * (axis[n / 2 - 1] + axis[n / 2]),
    }
}

fn weather_read(c: &mut Criterion) {
    let Some(folder) = hpr_testing::shared_data("rocketpy/data/weather") else {
        eprintln!("weather_read: the shared data's weather files are not there; nothing measured");
        return;
    };
    let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
        .expect("the weather folder lists")
        .map(|entry| entry.expect("an entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "nc"))
        .collect();
    files.sort();
    for path in files {
        let file = PressureLevelFile::open(&path).expect("the file reads");
        let (latitude_deg, longitude_deg) = (middle(file.latitudes_deg()), middle(file.longitudes_deg()));
        let times = file.times_s();
        let time = format_utc(if times.len() > 1 { times[0] + 1_800.0 } else { times[0] });
        let member = (file.members() > 1).then_some(0);
        let name = path.file_stem().expect("a name").to_string_lossy().into_owned();
        c.bench_function(&format!("read_and_select_{name}"), |b| {
            b.iter(|| {
                read_profile(&path, latitude_deg, longitude_deg, Some(&time), member).expect("the profile is there")
            })
        });
    }
}

criterion_group!(benches, weather_read);
criterion_main!(benches);
