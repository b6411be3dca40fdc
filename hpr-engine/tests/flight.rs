//! The flight's physics against closed forms, with idealised bodies (`flight_support`).
#![allow(clippy::unwrap_used)] // tests may unwrap

mod flight_support;

use std::sync::Arc;

use flight_support::{world, TestBody, UniformGravity, G_M_S2};
use hpr_api::{build_model, AnyModel, ModelKind, Site, Vector3};
use hpr_engine::airframe::Trigger;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{DescentModel, EventKind, Flight, FlightOptions};

fn options(inclination_deg: f64, heading_deg: f64) -> FlightOptions {
    FlightOptions { inclination_deg, heading_deg, coriolis: false, ..FlightOptions::default() }
}

/// The flight of a constant-thrust point mass in vacuum, worked by hand: the rail (travel
/// 1.9 m), the rest of the burn with gravity across the axis, then a parabola.
struct VacuumClosedForm {
    apogee_m: f64,
    apogee_time_s: f64,
    landing_time_s: f64,
    landing_range_m: f64,
    rail_exit_time_s: f64,
    rail_exit_speed_m_s: f64,
}

fn vacuum_closed_form(body: &TestBody, rail_m: f64, inclination_deg: f64) -> VacuumClosedForm {
    let theta = inclination_deg.to_radians();
    let axis = Vector3::new(0.0, theta.cos(), theta.sin());
    let m = body.dry_mass_kg;
    let travel = rail_m - (body.length_m - 0.9);
    let a_rail = body.thrust_n / m - G_M_S2 * theta.sin();
    let t_exit = (2.0 * travel / a_rail).sqrt();
    let v_exit = axis * a_rail * t_exit;
    let r_exit = axis * (body.length_m - body.cg_m + travel);
    let a_free = axis * body.thrust_n / m - Vector3::new(0.0, 0.0, G_M_S2);
    let tau = body.burn_time_s - t_exit;
    let r_b = r_exit + v_exit * tau + a_free * (0.5 * tau * tau);
    let v_b = v_exit + a_free * tau;
    let rise = v_b.z / G_M_S2;
    let fall = (v_b.z + (v_b.z * v_b.z + 2.0 * G_M_S2 * r_b.z).sqrt()) / G_M_S2;
    VacuumClosedForm {
        apogee_m: r_b.z + v_b.z * v_b.z / (2.0 * G_M_S2),
        apogee_time_s: body.burn_time_s + rise,
        landing_time_s: body.burn_time_s + fall,
        landing_range_m: r_b.y + v_b.y * fall,
        rail_exit_time_s: t_exit,
        rail_exit_speed_m_s: v_exit.norm(),
    }
}

#[test]
fn a_drag_free_flight_in_vacuum_follows_its_closed_form() {
    let body = TestBody::point_mass();
    for inclination_deg in [90.0, 80.0, 60.0] {
        let flight = Flight::new(&body, &world(0.0, 45.0, 0.0), 2.0, options(inclination_deg, 0.0)).unwrap();
        let expected = vacuum_closed_form(&body, 2.0, inclination_deg);
        let summary = flight.summary();
        let tol_m = 1e-6;
        let tol_s = 1e-8;
        assert!(
            (summary.apogee_m - expected.apogee_m).abs() < tol_m,
            "{inclination_deg}°: apogee {} vs {}",
            summary.apogee_m,
            expected.apogee_m
        );
        assert!((summary.apogee_time_s - expected.apogee_time_s).abs() < tol_s, "{inclination_deg}°: apogee time");
        assert!(
            (summary.rail_exit_time_s - expected.rail_exit_time_s).abs() < tol_s,
            "{inclination_deg}°: rail exit time"
        );
        assert!(
            (summary.rail_exit_speed_m_s - expected.rail_exit_speed_m_s).abs() < 1e-8,
            "{inclination_deg}°: rail exit speed"
        );
        assert!((flight.landing().time_s - expected.landing_time_s).abs() < tol_s, "{inclination_deg}°: landing time");
        assert!(
            (flight.landing().north_m - expected.landing_range_m).abs() < tol_m,
            "{inclination_deg}°: range {} vs {}",
            flight.landing().north_m,
            expected.landing_range_m
        );
        assert!(flight.landing().east_m.abs() < tol_m);
    }
}

#[test]
fn energy_is_conserved_in_a_vacuum_coast_even_with_the_earth_turning() {
    let body = TestBody::point_mass();
    // Coriolis on: it turns the velocity but does no work.
    let flight = Flight::new(
        &body,
        &world(0.0, 45.0, 0.0),
        2.0,
        FlightOptions { inclination_deg: 75.0, interval_s: Some(0.05), ..FlightOptions::default() },
    )
    .unwrap();
    let time = flight.column("time_s").unwrap();
    let height = flight.column("height_above_ground_m").unwrap();
    let speed = flight.column("speed_m_s").unwrap();
    let energy: Vec<f64> = (0..time.len())
        .filter(|&i| time[i] > body.burn_time_s)
        .map(|i| 0.5 * speed[i] * speed[i] + G_M_S2 * height[i])
        .collect();
    assert!(energy.len() > 10, "the coast has {} rows", energy.len());
    let first = energy[0];
    let worst = energy.iter().map(|e| ((e - first) / first).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9, "specific energy drifts by {worst:e} of itself over the coast");
}

fn registry_atmosphere_and_gravity(gravity: &str) -> (Arc<dyn hpr_api::Atmosphere>, Arc<dyn hpr_api::Gravity>) {
    hpr_models::link();
    let AnyModel::Atmosphere(atmosphere) =
        build_model(ModelKind::Atmosphere, "ussa1976", serde_json::json!({})).unwrap()
    else {
        panic!()
    };
    let AnyModel::Gravity(gravity) = build_model(ModelKind::Gravity, gravity, serde_json::json!({})).unwrap() else {
        panic!()
    };
    (atmosphere, gravity)
}

#[test]
fn a_vertical_flight_in_calm_air_stays_vertical() {
    // At the pole the Earth's rotation is along the flight, so nothing pushes it sideways.
    let (atmosphere, gravity) = registry_atmosphere_and_gravity("ellipsoidal");
    let site = Site { latitude_deg: 90.0, longitude_deg: 0.0, elevation_m: 300.0 };
    let calm = Arc::new(flight_support::SteadyWind { east_m_s: 0.0, north_m_s: 0.0 });
    let environment = Environment::from_models(site, atmosphere, calm, gravity).unwrap();
    let body = TestBody::finned();
    let flight =
        Flight::new(&body, &environment, 2.0, FlightOptions { coriolis: true, ..FlightOptions::default() }).unwrap();
    let east = flight.column("position_east_m").unwrap();
    let north = flight.column("position_north_m").unwrap();
    let pitch = flight.column("pitch_deg").unwrap();
    let time = flight.column("time_s").unwrap();
    let apogee_s = flight.apogee_time_s();
    let tol_m = 1e-9;
    for i in 0..time.len() {
        assert!(
            east[i].abs() < tol_m && north[i].abs() < tol_m,
            "off the vertical at {} s: {} m east, {} m north",
            time[i],
            east[i],
            north[i]
        );
        if time[i] < apogee_s {
            assert!((pitch[i] - 90.0).abs() < 1e-9, "pitch {} at {} s", pitch[i], time[i]);
        }
    }
    assert!(flight.apogee_m() > 100.0);
}

#[test]
fn a_fall_from_apogee_under_canopy_follows_the_tanh_law() {
    // Physics reference §8.3: from rest, v = v_t tanh(g t / v_t), fall = (v_t²/g) ln cosh(g t / v_t).
    let terminal_m_s = 5.0;
    let density = 1.225;
    let body = TestBody::point_mass();
    let cd_s_m2 = 2.0 * body.dry_mass_kg * G_M_S2 / (density * terminal_m_s * terminal_m_s);
    let body = body.with_parachute(cd_s_m2, Trigger::Apogee, 0.0);
    // At the default 1 mm absolute tolerance the transient as the canopy opens leaves the fall
    // about a millimetre out; at a micrometre the fall must match to a microsecond. The law is
    // the integrated descent's (the terminal one skips the last of the transient).
    let tight = FlightOptions { absolute_tolerance: 1e-6, descent: DescentModel::Integrated, ..options(90.0, 0.0) };
    let flight = Flight::new(&body, &world(density, 90.0, 0.0), 2.0, tight).unwrap();
    let (t_apogee, height) = (flight.apogee_time_s(), flight.apogee_m());
    // The drag before apogee is zero (no C_D0), so the apogee is the vacuum one.
    let expected = vacuum_closed_form(&TestBody::point_mass(), 2.0, 90.0);
    assert!((height - expected.apogee_m).abs() < 1e-6);
    let fall_s = terminal_m_s / G_M_S2 * (height * G_M_S2 / (terminal_m_s * terminal_m_s)).exp().acosh();
    let landing = flight.landing();
    let tol_s = 1e-6;
    assert!(
        (landing.time_s - (t_apogee + fall_s)).abs() < tol_s,
        "landing {} s, expected {} s",
        landing.time_s,
        t_apogee + fall_s
    );
    let rate = terminal_m_s * (G_M_S2 * fall_s / terminal_m_s).tanh();
    // The velocity is held to 1e-6 m/s a step.
    assert!(
        (landing.descent_rate_m_s - rate).abs() < 1e-5,
        "descent {} m/s, expected {rate}",
        landing.descent_rate_m_s
    );
}

#[test]
fn a_steady_descent_in_the_standard_atmosphere_reaches_the_rate_its_drag_area_predicts() {
    let (atmosphere, _) = registry_atmosphere_and_gravity("vertical");
    let site = Site { latitude_deg: 32.99, longitude_deg: -106.97, elevation_m: 1400.0 };
    let calm = Arc::new(flight_support::SteadyWind { east_m_s: 0.0, north_m_s: 0.0 });
    let environment =
        Environment::from_models(site, atmosphere, calm, Arc::new(UniformGravity { g_m_s2: G_M_S2 })).unwrap();
    let cd_s_m2 = 1.0;
    let body = TestBody::finned().with_parachute(cd_s_m2, Trigger::Apogee, 0.0);
    // Tight tolerances: at the default 1 mm/s the step controller rides the explicit method's
    // stability bound under canopy and the rate wanders by about that much (the descent
    // integrated, whose lag behind the thickening air the tolerance below allows for).
    let tight = FlightOptions { absolute_tolerance: 1e-6, descent: DescentModel::Integrated, ..options(90.0, 0.0) };
    let flight = Flight::new(&body, &environment, 2.0, tight).unwrap();
    // Physics reference §1.5: ρ = 1.06865 kg/m³ at 1400 m; v = √(2 m g / (ρ C_D S)).
    let predicted = (2.0 * body.dry_mass_kg * G_M_S2 / (1.06865 * cd_s_m2)).sqrt();
    // The density rises 0.01% per 10 m of fall; the body's half-second response lags that
    // by ~1e-4 of the rate, and ρ's printed digits are good to 5e-6.
    let tolerance = 3e-4;
    let rate = flight.landing().descent_rate_m_s;
    assert!(((rate - predicted) / predicted).abs() < tolerance, "descent {rate} m/s, predicted {predicted} m/s");
}

#[test]
fn events_come_in_order_and_each_has_its_row() {
    let body = TestBody { delay_s: Some(2.0), ..TestBody::finned() }.with_parachute(
        0.5,
        Trigger::MotorDelay { motor: 0 },
        0.5,
    );
    for interval_s in [None, Some(0.01)] {
        let flight = Flight::new(
            &body,
            &world(1.2, 30.0, 3.0),
            2.0,
            FlightOptions { inclination_deg: 85.0, heading_deg: 90.0, interval_s, ..FlightOptions::default() },
        )
        .unwrap();
        let kinds: Vec<EventKind> = flight.events().iter().map(|e| e.kind).collect();
        assert_eq!(kinds.first(), Some(&EventKind::Liftoff));
        assert_eq!(kinds.last(), Some(&EventKind::GroundHit));
        for kind in
            [EventKind::RailExit, EventKind::Burnout, EventKind::Apogee, EventKind::Trigger, EventKind::Deployment]
        {
            assert_eq!(kinds.iter().filter(|&&k| k == kind).count(), 1, "{kind:?} in {kinds:?}");
        }
        let position = |kind| kinds.iter().position(|&k| k == kind).unwrap();
        assert!(position(EventKind::RailExit) < position(EventKind::Burnout));
        assert!(position(EventKind::Trigger) < position(EventKind::Deployment));
        let times: Vec<f64> = flight.events().iter().map(|e| e.time_s).collect();
        assert!(times.windows(2).all(|w| w[0] <= w[1]), "event times {times:?}");
        let trigger = &flight.events()[position(EventKind::Trigger)];
        assert_eq!(trigger.time_s, body.burn_time_s + 2.0);
        assert_eq!(trigger.index, Some(0));
        assert_eq!(flight.events()[position(EventKind::Deployment)].time_s, trigger.time_s + 0.5);
        // Every event's state is a row of the recording, and the rows run forward in time.
        for event in flight.events() {
            let same = |row: &hpr_engine::flight::Sample| {
                row.0.iter().zip(event.sample.0.iter()).all(|(a, b)| a.to_bits() == b.to_bits())
            };
            assert!(flight.recording().rows().iter().any(same), "{:?} at {} s has no row", event.kind, event.time_s);
            assert_eq!(event.sample.get("time_s"), Some(event.time_s));
        }
        let time = flight.column("time_s").unwrap();
        assert!(time.windows(2).all(|w| w[0] <= w[1]));
        if let Some(interval) = interval_s {
            // Besides the events' rows, one row at each multiple of the interval.
            let end_s = flight.landing().time_s;
            assert_eq!(time.len(), (end_s / interval).floor() as usize + flight.events().len());
        }
        assert_eq!(flight.columns().len(), 30);
        // The idealised motor's thrust stops at once, from full thrust to none, and is noted.
        assert_eq!(flight.notes().len(), 1, "{:?}", flight.notes());
        assert!(flight.notes()[0].starts_with("the thrust curve ends at "), "{:?}", flight.notes());
    }
}

#[test]
fn the_apogee_is_where_the_climb_stops() {
    let body = TestBody::finned();
    let flight = Flight::new(
        &body,
        &world(1.2, 30.0, 2.0),
        2.0,
        FlightOptions { inclination_deg: 85.0, interval_s: Some(0.001), ..FlightOptions::default() },
    )
    .unwrap();
    let apogee = flight.events().iter().find(|e| e.kind == EventKind::Apogee).unwrap();
    assert!(apogee.sample.get("velocity_up_m_s").unwrap().abs() < 1e-9);
    let highest = flight.column("height_above_ground_m").unwrap().into_iter().fold(f64::MIN, f64::max);
    assert!(highest <= flight.apogee_m() + 1e-9, "a row is {highest} m, above the apogee {} m", flight.apogee_m());
    assert!(flight.apogee_m() - highest < 1e-4, "the rows' highest is {highest} m, apogee {} m", flight.apogee_m());
}

#[test]
fn a_rocket_without_a_parachute_falls_unslowed_and_says_so() {
    let body = TestBody::finned();
    let flight = Flight::new(&body, &world(1.2, 30.0, 0.0), 2.0, FlightOptions::default()).unwrap();
    // Its idealised motor's thrust stops at once (noted first), and it has no parachute.
    assert_eq!(flight.notes().len(), 2, "{:?}", flight.notes());
    assert!(flight.notes()[1].contains("no parachute"), "{:?}", flight.notes());
    assert!(flight.landing().descent_rate_m_s > 30.0);
}

#[test]
fn bad_flight_settings_are_refused_with_what_was_given() {
    let body = TestBody::point_mass();
    let site = world(1.2, 30.0, 0.0);
    let error = Flight::new(&body, &site, 2.0, options(95.0, 0.0)).unwrap_err();
    assert_eq!(error.to_string(), "the rail's inclination must be above 0 and at most 90 degrees, got 95 deg");
    let error = Flight::new(&body, &site, -1.0, options(90.0, 0.0)).unwrap_err();
    assert_eq!(error.to_string(), "the rail length must be a finite number above zero, got -1 m");
    let error = Flight::new(&body, &site, 2.0, FlightOptions { interval_s: Some(0.0001), ..FlightOptions::default() })
        .unwrap_err();
    assert_eq!(error.to_string(), "the recording interval must be at least 0.001 s, got 0.0001 s");
    let weak = TestBody { thrust_n: 5.0, ..TestBody::point_mass() };
    let error = Flight::new(&weak, &site, 2.0, FlightOptions::default()).unwrap_err();
    assert!(
        error.to_string().starts_with("the motor's thrust never exceeds the rocket's weight along the rail"),
        "{error}"
    );
    let no_delay = TestBody::point_mass().with_parachute(1.0, Trigger::MotorDelay { motor: 0 }, 0.0);
    let error = Flight::new(&no_delay, &site, 2.0, FlightOptions::default()).unwrap_err();
    assert_eq!(
        error.to_string(),
        "parachute `parachute 0` opens at motor 0's ejection charge, but that motor has no delay"
    );
    let flight = Flight::new(&body, &site, 2.0, FlightOptions::default()).unwrap();
    let error = flight.column("height_m").unwrap_err();
    assert!(
        error.to_string().starts_with("no column named `height_m`; the columns are: time_s, position_east_m"),
        "{error}"
    );
}

#[test]
fn the_whole_record_is_json_with_every_column() {
    let body = TestBody::finned().with_parachute(0.3, Trigger::Apogee, 1.0);
    let flight = Flight::new(
        &body,
        &world(1.2, 30.0, 4.0),
        2.0,
        FlightOptions { inclination_deg: 84.0, heading_deg: 45.0, ..FlightOptions::default() },
    )
    .unwrap();
    let json: serde_json::Value = serde_json::from_str(&flight.to_json().unwrap()).unwrap();
    assert_eq!(json["summary"]["apogee_m"].as_f64(), Some(flight.apogee_m()));
    assert_eq!(json["recording"]["columns"].as_array().unwrap().len(), 30);
    assert_eq!(json["recording"]["rows"].as_array().unwrap().len(), flight.recording().len());
    assert_eq!(json["events"][0]["kind"], "liftoff");
    assert_eq!(json["events"][0]["sample"]["time_s"].as_f64(), Some(flight.events()[0].time_s));
    assert!(json["hpr_version"].is_string());
}

/// `Flight::from_json` gives back the flight `to_json` wrote, every number to the bit (a NaN,
/// written as null, back as NaN); so does `Environment::from_json`, and the environment read
/// back flies the same flight.
#[test]
fn a_flight_and_its_environment_read_back_from_their_json_are_the_same_to_the_bit() {
    let body = TestBody::finned().with_parachute(0.3, Trigger::Apogee, 1.0);
    let site = Environment::new(32.99, -106.97, 1400.0).unwrap().with_constant_wind(4.0, 250.0).unwrap();
    let options = || FlightOptions { inclination_deg: 84.0, heading_deg: 45.0, ..FlightOptions::default() };
    let flight = Flight::new(&body, &site, 2.0, options()).unwrap();
    let text = flight.to_json().unwrap();
    let read = Flight::from_json(&text).unwrap();
    assert_eq!(read.to_json().unwrap(), text);
    let bits = |f: &Flight| -> Vec<u64> { f.recording().rows().iter().flat_map(|r| r.0.map(f64::to_bits)).collect() };
    let nan = f64::NAN.to_bits();
    let same = bits(&flight).iter().zip(bits(&read)).all(|(a, b)| *a == b || (f64::from_bits(*a).is_nan() && b == nan));
    assert!(same && bits(&flight).len() == bits(&read).len());
    assert_eq!(read.events().len(), flight.events().len());
    assert_eq!(read.summary().apogee_m.to_bits(), flight.summary().apogee_m.to_bits());

    let site_read = Environment::from_json(&site.to_json().unwrap()).unwrap();
    assert_eq!(site_read.wind_description(), site.wind_description());
    assert_eq!(site_read.gravity_name(), "ellipsoidal");
    let again = Flight::new(&body, &site_read, 2.0, options()).unwrap();
    assert_eq!(again.to_json().unwrap(), text);
}

#[test]
fn a_flight_json_that_is_not_one_is_refused_saying_why() {
    let error = Flight::from_json("{\"hpr_version\": \"0.1.0\"}").unwrap_err().to_string();
    assert!(error.contains("missing field"), "{error}");
    let body = TestBody::finned();
    let flight = Flight::new(&body, &world(0.0, 30.0, 0.0), 2.0, options(90.0, 0.0)).unwrap();
    let text = flight.to_json().unwrap().replacen("\"time_s\"", "\"time_h\"", 1);
    let error = Flight::from_json(&text).unwrap_err().to_string();
    assert!(error.contains("missing field `time_s`"), "{error}");
}

#[test]
fn the_recording_interval_does_not_change_the_flight() {
    let body = TestBody::finned().with_parachute(0.3, Trigger::Apogee, 1.0);
    let site = world(1.2, 30.0, 4.0);
    let stepped =
        Flight::new(&body, &site, 2.0, FlightOptions { inclination_deg: 84.0, ..FlightOptions::default() }).unwrap();
    let gridded = Flight::new(
        &body,
        &site,
        2.0,
        FlightOptions { inclination_deg: 84.0, interval_s: Some(0.01), ..FlightOptions::default() },
    )
    .unwrap();
    let relative = |a: f64, b: f64| ((a - b) / b).abs();
    assert!(relative(gridded.apogee_m(), stepped.apogee_m()) < 1e-12, "{} {}", gridded.apogee_m(), stepped.apogee_m());
    assert!(relative(gridded.landing().time_s, stepped.landing().time_s) < 1e-12);
    assert!(relative(gridded.landing().east_m, stepped.landing().east_m) < 1e-12);
}

/// Sea-level air below `step_m` above sea level and air of half its density above: a user's
/// model with a step, which no smooth patch could follow.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
struct SteppedAir {
    step_m: f64,
}

impl SteppedAir {
    const BELOW_KG_M3: f64 = 1.2;
    const ABOVE_KG_M3: f64 = 0.6;
}

#[typetag::serde(name = "test_stepped_air")]
impl hpr_api::Atmosphere for SteppedAir {
    fn air(&self, context: &hpr_api::AtmosphereContext) -> hpr_api::Result<hpr_api::AirState> {
        let density_kg_m3 = if context.height_m < self.step_m { Self::BELOW_KG_M3 } else { Self::ABOVE_KG_M3 };
        Ok(hpr_api::AirState { density_kg_m3, ..hpr_api::AirState::sea_level_standard() })
    }
}

#[test]
fn a_users_atmosphere_with_a_step_in_density_is_seen_where_the_step_is() {
    let step_m = 100.0;
    let environment = Environment::from_models(
        Site { latitude_deg: 30.0, longitude_deg: 0.0, elevation_m: 0.0 },
        Arc::new(SteppedAir { step_m }),
        Arc::new(flight_support::SteadyWind { east_m_s: 0.0, north_m_s: 0.0 }),
        Arc::new(UniformGravity { g_m_s2: G_M_S2 }),
    )
    .unwrap();
    let body = TestBody::finned().with_parachute(0.3, Trigger::Apogee, 1.0);
    for interval_s in [None, Some(0.01)] {
        let flight = Flight::new(&body, &environment, 2.0, FlightOptions { interval_s, ..options(85.0, 0.0) }).unwrap();
        assert!(flight.apogee_m() > 3.0 * step_m, "the flight climbs well past the step: {}", flight.apogee_m());
        let altitude_m = flight.column("altitude_m").unwrap();
        let density_kg_m3 = flight.column("air_density_kg_m3").unwrap();
        let mut near_the_step = 0;
        for (altitude_m, density_kg_m3) in altitude_m.iter().zip(&density_kg_m3) {
            // Every row sees the air the model gives at its own height, to the bit.
            let expected = if *altitude_m < step_m { SteppedAir::BELOW_KG_M3 } else { SteppedAir::ABOVE_KG_M3 };
            assert_eq!(*density_kg_m3, expected, "at {altitude_m} m ({interval_s:?})");
            if (altitude_m - step_m).abs() < 20.0 {
                near_the_step += 1;
            }
        }
        // Rows within the 20 m a quadratic patch of the air would have spanned across the step.
        assert!(near_the_step >= 4, "{near_the_step} rows within 20 m of the step ({interval_s:?})");
    }
}
