//! Issue 12, cases 1, 9 and 10, from the command line: a flag's absurd value is refused where it
//! enters, naming the flag's quantity, with its number in a readable form (no 309-digit float),
//! and nothing a flag asks for is allocated before it is checked.

use std::process::{Command, Output};

fn hpr(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hpr")).args(args).output().expect("the hpr binary runs")
}

/// What `hpr sim` with `args` writes to its error stream, having failed.
fn refusal(args: &[&str]) -> String {
    let output = hpr(&[&["sim"], args].concat());
    assert!(!output.status.success(), "hpr sim {args:?} flew: {}", String::from_utf8_lossy(&output.stdout));
    String::from_utf8_lossy(&output.stderr).trim_end().to_string()
}

#[test]
fn a_direction_past_a_turn_is_refused_by_name() {
    assert_eq!(
        refusal(&["--wind-from", "1e308"]),
        "error: the wind direction must be from -360 to 360 degrees, got 1e308 deg"
    );
    assert_eq!(
        refusal(&["--heading", "-1e308"]),
        "error: the rail's heading must be from -360 to 360 degrees, got -1e308 deg"
    );
    // A turn either way still flies.
    assert!(hpr(&["sim", "--heading", "-360", "--wind-from", "360"]).status.success());
}

#[test]
fn a_rail_no_rocket_leaves_is_refused_not_flown_for_an_hour() {
    assert_eq!(
        refusal(&["--rail", "1e308"]),
        "error: the rail length must be at most 100 m, longer than any launch rail or tower, got 1e308 m"
    );
}

#[test]
fn a_site_and_rail_far_out_of_range_print_their_numbers_short() {
    assert_eq!(refusal(&["--latitude", "1e308"]), "error: the latitude must be from -90 to 90 degrees, got 1e308 deg");
    assert_eq!(
        refusal(&["--longitude", "-1e300"]),
        "error: the longitude must be from -180 to 360 degrees, got -1e300 deg"
    );
    assert_eq!(refusal(&["--elevation", "1e308"]), "error: the elevation must be from -500 to 9000 m, got 1e308 m");
    assert_eq!(
        refusal(&["--inclination", "1e308"]),
        "error: the rail's inclination must be above 0 and at most 90 degrees, got 1e308 deg"
    );
}

#[test]
fn a_repeat_of_a_trillion_flights_is_refused_before_anything_is_allocated() {
    // It aborted with "memory allocation of 8000000000000 bytes failed".
    assert_eq!(
        refusal(&["--repeat", "1000000000000"]),
        "error: --repeat must be 1 to 100000 flights, got 1000000000000"
    );
    assert_eq!(refusal(&["--repeat", "0"]), "error: --repeat must be 1 to 100000 flights, got 0");
}

#[test]
fn a_motor_query_of_no_letters_or_digits_lists_nothing_and_says_why() {
    // Issue 12, case 9: `hpr motors ÿþ` listed every motor (an empty name starts every name).
    for query in ["ÿþ", "--", " - "] {
        let output = hpr(&["motors", "--", query]);
        assert!(!output.status.success(), "hpr motors {query:?} listed: {}", String::from_utf8_lossy(&output.stdout));
        assert!(output.stdout.is_empty());
        assert_eq!(
            String::from_utf8_lossy(&output.stderr).trim_end(),
            format!("error: a motor's name must hold letters or digits, got `{query}`")
        );
    }
    assert!(hpr_formats::catalog::search("ÿþ").is_empty());
}

#[test]
fn a_named_winds_or_gravitys_absurd_parameter_is_refused_by_name() {
    // These flew on to "a Mach number must be a finite number, zero or more, got inf", or
    // printed a 309-digit number.
    assert_eq!(
        refusal(&["--wind", "power_law:reference_speed_m_s=1e308,from_deg=270"]),
        "error: the wind model `power_law`: the power_law wind's reference_speed_m_s must be at most 150 m/s, faster than any wind measured at the ground, got 1e308 m/s"
    );
    assert_eq!(
        refusal(&["--wind", "log_law:reference_speed_m_s=5,from_deg=1e308"]),
        "error: the wind model `log_law`: the log_law wind's from_deg must be from -360 to 360 degrees, got 1e308 deg"
    );
    assert_eq!(
        refusal(&["--gravity", "constant:g_m_s2=1e308"]),
        "error: the gravity model `constant`: the constant gravity's g_m_s2 must be from 1 to 30 m/s², got 1e308 m/s²"
    );
}
