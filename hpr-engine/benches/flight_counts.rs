//! Flies a chosen number of flights and nothing else, for an instruction count under callgrind
//! (the machine's load does not move it): the difference between two counts, divided by the
//! difference in flights, is the cost of one flight with the start-up taken out.
//! `scripts/instructions-per-flight.sh` does that for the Performance chapter's cases.
//!
//!     flight_counts CASE N [integrated] [unscattered] [threads:T]
//!
//! CASE is one of `support::Case`'s (`calisto`, `calisto-recorded`, `interval:S`, `main:A`,
//! `tubes:K`, `first`, `two-stage`), flown N times, or `mc`: a Monte Carlo of N dispersed Calisto flights as
//! `validation/rocketpy/speed_ratio_mc.py` flies it, on one thread (on T with `threads:T`, on
//! every core with `threads:0`, to time it with `/usr/bin/time` and see both cores busy).
//! `unscattered` flies that run with nothing scattered (each flight its nominal one, through the
//! same path), so the difference is what scattering costs a flight. The descent is flown at the
//! terminal velocity (`DescentModel::Terminal`, the default); `integrated` flies it integrated
//! (`DescentModel::Integrated`). Under `cargo bench` (no arguments of its own) it flies Calisto
//! once.

mod support;

use hpr_engine::flight::{DescentModel, FlightOptions, RailExit};
use hpr_engine::monte_carlo::{MonteCarlo, MonteCarloOptions};

fn main() {
    hpr_models::link();
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with("--")).collect();
    let what = args.first().map(String::as_str).unwrap_or("calisto");
    let count: usize = args.get(1).and_then(|n| n.parse().ok()).unwrap_or(1);
    let flag = |name: &str| args.iter().skip(2).any(|a| a == name);
    let descent = if flag("integrated") { DescentModel::Integrated } else { DescentModel::Terminal };
    let unscattered = flag("unscattered");
    let threads: usize =
        args.iter().skip(2).find_map(|a| a.strip_prefix("threads:")).map_or(1, |t| t.parse().expect("threads:T"));
    if what == "mc" {
        let (rocket, environment, options) = support::calisto();
        let flight = FlightOptions { rail_exit: RailExit::AftGuide, descent, ..options };
        let site = environment.with_constant_wind(5.0, 270.0).expect("the wind");
        let mc = MonteCarloOptions { runs: count, seed: 2026, dispersion: support::speed_ratio_dispersion(), flight };
        let mc = if unscattered { MonteCarloOptions { dispersion: Default::default(), ..mc } } else { mc };
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a pool");
        let run = pool.install(|| MonteCarlo::run(&rocket, &site, 5.2, &mc)).expect("the run flies");
        std::hint::black_box(run);
        return;
    }
    let case = support::Case::named(what, descent).unwrap_or_else(|| panic!("no case `{what}`"));
    // What the flight is, for the script's slopes (both counts it takes include this alike).
    println!("landing_s {:.1} rows {}", case.fly(), case.rows());
    for _ in 0..count {
        std::hint::black_box(case.fly());
    }
}
