//! How a flight's cost grows, in wall-clock time on this machine (its load printed beside):
//! per flight against the flight's duration (Calisto's main made smaller or larger, the descent
//! integrated and at the terminal velocity), the number of components (the first rocket's body
//! tube in 1 to 16 tubes) and the recording interval; and a Monte Carlo's time against its runs
//! (1,000, 10,000 and 100,000 dispersed Calisto flights on all cores), with the constant of the
//! straight line through them. The book's Performance chapter quotes what it prints:
//!
//!     cargo bench -p hpr-engine --bench cost_growth [-- mc]
//!
//! (`mc`: the Monte Carlo runs alone). Beside each run's wall time it prints the CPU time its
//! threads took (the process's, from `/proc/self/stat`) and how many cores that kept busy: on a
//! shared machine the wall time is the load's as much as the run's, the CPU time much less so.
//!
//! Each single-flight figure is the median of 9 timings of a batch of flights (about 0.2 s each);
//! the instruction counts the chapter sets beside them come from
//! `scripts/instructions-per-flight.sh`, which the load does not move.

mod support;

use std::time::Instant;

use hpr_engine::flight::{DescentModel, FlightOptions, RailExit};
use hpr_engine::monte_carlo::{MonteCarlo, MonteCarloOptions};

/// The median time of one flight of `case`, s.
fn median_flight_s(case: &support::Case) -> f64 {
    let start = Instant::now();
    case.fly();
    let once_s = start.elapsed().as_secs_f64();
    let batch = ((0.2 / once_s) as usize).clamp(1, 2000);
    let mut times: Vec<f64> = (0..9)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..batch {
                std::hint::black_box(case.fly());
            }
            start.elapsed().as_secs_f64() / batch as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[4]
}

fn row(label: &str, name: &str, descent: DescentModel) {
    let case = support::Case::named(name, descent).expect("a case");
    let landing_s = case.fly();
    let rows = case.rows();
    let time_s = median_flight_s(&case);
    let rows = if rows > 0 { format!("{rows:>6} rows") } else { "summary".to_string() };
    println!("{label:<44} {:>7.1} s flight  {rows:>11}  {:>8.3} ms a flight", landing_s, 1e3 * time_s);
}

fn main() {
    hpr_models::link();
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    println!("load average before: {}", support::load_average());
    if !std::env::args().skip(1).any(|a| a == "mc") {
        single_flights();
    }
    monte_carlo_runs();
    println!("load average after: {}", support::load_average());
}

/// How one flight's time grows with its duration, its components and its recording.
fn single_flights() {
    println!("-- per flight against its duration (Calisto's main, summary only)");
    for area in ["2.5", "5", "10", "20", "40"] {
        for (descent, how) in [(DescentModel::Integrated, "integrated"), (DescentModel::Terminal, "terminal")] {
            row(&format!("main {area} m², descent {how}"), &format!("main:{area}"), descent);
        }
    }
    println!("-- per flight against the components (the first rocket's body tube in K tubes)");
    for tubes in [1, 4, 16] {
        row(&format!("{tubes} body tubes"), &format!("tubes:{tubes}"), DescentModel::Terminal);
    }
    println!("-- per flight against the recording interval (Calisto, every row recorded)");
    row("summary only (a Monte Carlo's flight)", "calisto", DescentModel::Terminal);
    row("a row every step", "calisto-recorded", DescentModel::Terminal);
    for interval in ["1", "0.1", "0.01", "0.001"] {
        row(&format!("a row every {interval} s"), &format!("interval:{interval}"), DescentModel::Terminal);
    }
}

/// A Monte Carlo run's time against its runs, and the straight line through them.
fn monte_carlo_runs() {
    println!("-- a Monte Carlo run against its runs (dispersed Calisto, all cores)");
    let (rocket, environment, options) = support::calisto();
    let site = environment.with_constant_wind(5.0, 270.0).expect("the wind");
    let flight = FlightOptions { rail_exit: RailExit::AftGuide, ..options };
    let mut points = Vec::new();
    for runs in [1_000, 10_000, 100_000] {
        let mc = MonteCarloOptions {
            runs,
            seed: 2026,
            dispersion: support::speed_ratio_dispersion(),
            flight: flight.clone(),
        };
        let (start, cpu_start_s) = (Instant::now(), support::process_cpu_s());
        let run = MonteCarlo::run(&rocket, &site, 5.2, &mc).expect("the run flies");
        let total_s = start.elapsed().as_secs_f64();
        let cpu_s = support::process_cpu_s() - cpu_start_s;
        std::hint::black_box(run);
        println!(
            "{runs:>7} runs  {total_s:>8.2} s  {:>7.3} ms a flight  CPU {cpu_s:>8.2} s  {:>7.3} ms a flight  {:.2} cores busy  (load {})",
            1e3 * total_s / runs as f64,
            1e3 * cpu_s / runs as f64,
            cpu_s / total_s,
            support::load_average()
        );
        points.push((runs as f64, total_s, cpu_s));
    }
    let wall: Vec<(f64, f64)> = points.iter().map(|&(runs, wall_s, _)| (runs, wall_s)).collect();
    let cpu: Vec<(f64, f64)> = points.iter().map(|&(runs, _, cpu_s)| (runs, cpu_s)).collect();
    print_line("wall", &wall);
    print_line("CPU", &cpu);
}

/// The least-squares line through `points` (runs, seconds): time = fixed + per_flight × runs.
fn print_line(what: &str, points: &[(f64, f64)]) {
    let n = points.len() as f64;
    let (sx, sy) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let sxx: f64 = points.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    let sxy: f64 = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let per_flight_s = sxy / sxx;
    let fixed_s = my - per_flight_s * mx;
    let worst = points.iter().map(|(x, y)| ((fixed_s + per_flight_s * x) - y).abs() / y).fold(0.0, f64::max);
    println!(
        "{what} line: {fixed_s:.3} s + {:.4} ms × runs (worst point {:.1}% off the line), {} threads",
        1e3 * per_flight_s,
        100.0 * worst,
        rayon::current_num_threads()
    );
}
