//! Flies a chosen number of flights and nothing else, for an instruction count under callgrind
//! (the machine's load does not move it): the difference between two counts, divided by the
//! difference in flights, is the cost of one flight with the start-up taken out.
//!
//!     cargo bench -p hpr-engine --bench flight_counts --no-run
//!     valgrind --tool=callgrind target/release/deps/flight_counts-HASH calisto 11
//!
//! `calisto N`: N full Calisto flights (rail to ground, both parachutes), summary kept only, as
//! a Monte Carlo flies them; `calisto-recorded N`: the same with every row recorded;
//! `mc N`: a Monte Carlo of N dispersed Calisto flights as `speed_ratio_mc.py` flies it, on one
//! thread. A third argument `terminal` flies the descent at the terminal velocity
//! (`DescentModel::Terminal`). Under `cargo bench` (no arguments of its own) it flies one of each.

mod support;

use hpr_engine::flight::{fly_summary, DescentModel, Flight, FlightOptions, RailExit};
use hpr_engine::monte_carlo::{MonteCarlo, MonteCarloOptions};

fn main() {
    hpr_models::link();
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with("--")).collect();
    let what = args.first().map(String::as_str).unwrap_or("all");
    let count: usize = args.get(1).and_then(|n| n.parse().ok()).unwrap_or(1);
    let (rocket, environment, mut options) = support::calisto();
    if args.get(2).map(String::as_str) == Some("terminal") {
        options.descent = DescentModel::Terminal;
    }
    if matches!(what, "calisto" | "all") {
        for _ in 0..count {
            let flight = fly_summary(&rocket, &environment, 5.2, &options).expect("it flies");
            std::hint::black_box(flight);
        }
    }
    if matches!(what, "calisto-recorded" | "all") {
        for _ in 0..count {
            let flight = Flight::new(&rocket, &environment, 5.2, options.clone()).expect("it flies");
            std::hint::black_box(flight);
        }
    }
    if matches!(what, "mc" | "all") {
        let flight = FlightOptions { rail_exit: RailExit::AftGuide, ..options };
        let site = environment.with_constant_wind(5.0, 270.0).expect("the wind");
        let mc = MonteCarloOptions { runs: count, seed: 2026, dispersion: support::speed_ratio_dispersion(), flight };
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a pool");
        let run = pool.install(|| MonteCarlo::run(&rocket, &site, 5.2, &mc)).expect("the run flies");
        std::hint::black_box(run);
    }
}
