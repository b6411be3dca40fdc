//! `reports/real-flights.md`: the suite's flights against the measured apogees, the logs and
//! RocketPy, and hpr's drag against the teams' curves term by term.

use std::fmt::Write;

use hpr_api::Result;
use serde_json::Value;

use hpr_formats::flight_log::{compare_ascent, fit_drag, value_at};

use super::evidence::{
    coast_drag, satellite_apogee_gain_m, top_speed_from_accelerometer, top_vertical_speed_from_altitude,
    top_vertical_speed_m_s, CoastDrag,
};
use super::log::read as read_log;
use super::rocket::{build, build_variant, Variant};
use super::spec::{RocketSpec, Suite};
use super::{fly, rocketpy_reference, team_drag, DragChoice, Setup};
use hpr_engine::aero::drag::BaseDrag;
use hpr_engine::rocket::REGULAR_PAINT_ROUGHNESS_M;

/// The same-inputs bound on the apogee, as a fraction of RocketPy's.
pub const SAME_INPUTS_APOGEE_BOUND: f64 = 0.005;
/// The same-inputs bound on the static margin, calibres.
pub const SAME_INPUTS_MARGIN_BOUND_CAL: f64 = 0.05;

/// One rocket's numbers.
#[derive(Debug, Clone)]
pub struct RocketRow {
    /// The rocket's name.
    pub name: String,
    /// Measured apogee, m.
    pub measured_m: f64,
    /// True when the measured apogee is a barometric altimeter's: hpr's is then judged as
    /// such an altimeter would read it ([`super::altimeter`]).
    pub barometric: bool,
    /// The instrument that measured it.
    pub instrument: String,
    /// hpr's apogees as a barometric altimeter would read them, m: own drag, team's drag.
    pub own_altimeter_m: f64,
    /// With the team's curve.
    pub team_altimeter_m: f64,
    /// RocketPy's, read in the same air.
    pub rocketpy_altimeter_m: Option<f64>,
    /// Each of [`VARIANTS`]'s own-drag apogee as the altimeter reads it, m.
    pub variant_altimeter_m: Vec<f64>,
    /// hpr's apogee with its own drag, and with the team's, m.
    pub own_m: f64,
    /// With the team's curve.
    pub team_m: f64,
    /// RocketPy's with the team's curve, when recorded.
    pub rocketpy_m: Option<f64>,
    /// hpr with RocketPy's inputs and conventions (the team's curve), m.
    pub same_inputs_m: f64,
    /// Static margins at launch, hpr and RocketPy, calibres.
    pub margin_cal: f64,
    /// RocketPy's.
    pub rocketpy_margin_cal: Option<f64>,
    /// Times to apogee: the log's (when there is one), hpr own, hpr team, s.
    pub log_apogee_time_s: Option<f64>,
    /// hpr own drag's.
    pub own_apogee_time_s: f64,
    /// hpr team drag's.
    pub team_apogee_time_s: f64,
    /// Top speeds, m/s: own, team, RocketPy.
    pub own_speed_m_s: f64,
    /// With the team's curve.
    pub team_speed_m_s: f64,
    /// RocketPy's.
    pub rocketpy_speed_m_s: Option<f64>,
    /// Altitude RMS against the log, m: own, team.
    pub own_rms_m: Option<f64>,
    /// With the team's curve.
    pub team_rms_m: Option<f64>,
    /// The top Mach number with hpr's own drag.
    pub own_max_mach: f64,
    /// The factor on hpr's own drag that best matches the log, its uncertainty, and the
    /// altitude RMS there, m.
    pub fitted_drag_scale: Option<[f64; 3]>,
    /// The same fitted to the log's altitude read back as geometric heights in the day's air
    /// ([`super::altimeter::geometric_gain_m`]): like with like, as the log is barometric.
    pub fitted_drag_scale_geometric: Option<[f64; 3]>,
    /// hpr's C_D0 breakdown against the team's curve, coasting, at Mach 0.3 and at top Mach.
    pub drag_rows: Vec<DragRow>,
    /// The log's barometric apogee and its satellite one, m, when the log has them.
    pub log_apogee_m: Option<f64>,
    /// The satellite's.
    pub satellite_apogee_m: Option<f64>,
    /// Top vertical speeds, m/s: the log's (when it has a speed column) and hpr's own drag's.
    pub log_top_vertical_speed_m_s: Option<f64>,
    /// hpr own drag's.
    pub own_top_vertical_speed_m_s: f64,
    /// The log's top vertical speed from its altitude (a local fit), m/s.
    pub log_altitude_top_speed_m_s: Option<f64>,
    /// The same from the log read back as geometric heights in the day's air, where the log is
    /// barometric: like with like against hpr's vertical speed.
    pub geometric_altitude_top_speed_m_s: Option<f64>,
    /// The log's top speed from its accelerometer, m/s, and whether it is along the axis (else
    /// vertical).
    pub accelerometer_top_speed_m_s: Option<(f64, bool)>,
    /// The coast's drag measured by the log's accelerometer, with hpr's and the team's there.
    pub coast_rows: Vec<CoastRow>,
    /// The own-drag apogee of each of [`VARIANTS`], m.
    pub variant_apogees_m: Vec<f64>,
    /// The own-drag top airspeed and top vertical speed of each of [`VARIANTS`], m/s.
    pub variant_top_speeds_m_s: Vec<(f64, f64)>,
}

impl RocketRow {
    /// `geometric` or `altimeter`, whichever is of the kind the measured apogee is.
    pub fn like_measured(&self, geometric: f64, altimeter: f64) -> f64 {
        if self.barometric {
            altimeter
        } else {
            geometric
        }
    }

    /// hpr's own-drag apogee as the measured one was measured, m.
    pub fn own_judged_m(&self) -> f64 {
        self.like_measured(self.own_m, self.own_altimeter_m)
    }

    /// hpr's team's-drag apogee as the measured one was measured, m.
    pub fn team_judged_m(&self) -> f64 {
        self.like_measured(self.team_m, self.team_altimeter_m)
    }

    /// RocketPy's apogee as the measured one was measured, m.
    pub fn rocketpy_judged_m(&self) -> Option<f64> {
        Some(self.like_measured(self.rocketpy_m?, self.rocketpy_altimeter_m?))
    }

    /// Each variant's own-drag apogee as the measured one was measured, m.
    pub fn variant_judged_m(&self, k: usize) -> f64 {
        self.like_measured(self.variant_apogees_m[k], self.variant_altimeter_m[k])
    }

    /// The log's top speed the boost is judged by, m/s, and hpr's own-drag one to set against
    /// it: the accelerometer's where the log has one (along the axis against hpr's top airspeed,
    /// vertical against its top vertical speed), else the vertical speed from the altitude.
    pub fn boost_speeds_m_s(&self) -> Option<(f64, f64)> {
        self.boost_speeds_with((self.own_speed_m_s, self.own_top_vertical_speed_m_s))
    }

    /// [`Self::boost_speeds_m_s`] against a flight of `top` (airspeed, vertical speed), m/s.
    pub fn boost_speeds_with(&self, top: (f64, f64)) -> Option<(f64, f64)> {
        match (
            self.accelerometer_top_speed_m_s,
            self.geometric_altitude_top_speed_m_s.or(self.log_altitude_top_speed_m_s),
        ) {
            (Some((v, true)), _) => Some((v, top.0)),
            (Some((v, false)), _) | (None, Some(v)) => Some((v, top.1)),
            (None, None) => None,
        }
    }
}

/// One time of the coast: the accelerometer's C_D against hpr's own and the team's.
#[derive(Debug, Clone, Copy)]
pub struct CoastRow {
    /// What the log measured.
    pub measured: CoastDrag,
    /// hpr's coasting C_D0 at that Mach number.
    pub own_cd: f64,
    /// The team's.
    pub team_cd: f64,
    /// The sine of hpr's flight-path angle at that time (its vertical speed over its airspeed):
    /// the log's vertical speed over it is the airspeed along hpr's path.
    pub path_sine: f64,
    /// hpr's C_D0 and its terms at the Mach number along that path, in the day's air there.
    pub on_path: hpr_engine::aero::drag::DragBreakdown,
    /// The friction there with every surface hydraulically smooth (no roughness).
    pub smooth_friction: f64,
    /// Hoerner's base drag there on the reference area, from the smooth body's friction
    /// ([`hoerner_base_cd`]).
    pub hoerner_base: f64,
}

impl CoastRow {
    /// The Mach number along hpr's path.
    pub fn path_mach(&self) -> f64 {
        self.measured.mach / self.path_sine
    }

    /// The accelerometer's C_D with the airspeed along hpr's path: over ½ρv²A with the airspeed
    /// in place of the vertical speed it is smaller by the square of their ratio, and where the
    /// accelerometer reads only the drag's vertical part, larger by that ratio once.
    pub fn path_cd(&self) -> f64 {
        self.measured.measured_cd * self.path_sine.powi(self.measured.path_sine_power)
    }

    /// hpr's C_D0 on the path with a smooth surface's friction and Hoerner's base in place of
    /// its own friction and base.
    pub fn smooth_with_hoerner_base(&self) -> f64 {
        let h = self.on_path;
        h.total - h.friction - h.base + self.smooth_friction + self.hoerner_base
    }
}

/// Hoerner's subsonic base drag of a body of revolution on its frontal area,
/// `0.029 (d_base/d)³ / √C_Df`, with `C_Df` the forebody's friction drag on the same area: the
/// thicker the boundary layer arriving at the base, the higher the base pressure (Hoerner,
/// *Fluid-Dynamic Drag*, 1965, ch. 3, base drag of bodies). Incompressible: no Mach growth.
pub fn hoerner_base_cd(base_to_body_diameter: f64, forebody_friction_cd: f64) -> f64 {
    0.029 * base_to_body_diameter.powi(3) / forebody_friction_cd.sqrt()
}

/// Other designs of a suite rocket, to measure what each assumption moves: the finish and the
/// nozzle's pressure thrust ([`Variant`]).
pub const VARIANTS: [(&str, Variant); 6] = [
    ("smooth paint (20 µm)", Variant { roughness_m: 20e-6, ..SUITE }),
    ("hydraulically smooth", Variant { roughness_m: 0.0, ..SUITE }),
    ("nozzle's pressure thrust", Variant { nozzle_exit: true, ..SUITE }),
    ("smooth paint and the nozzle's thrust", Variant { roughness_m: 20e-6, nozzle_exit: true, ..SUITE }),
    ("Hoerner's base", Variant { base_drag: BaseDrag::Hoerner, ..SUITE }),
    ("Hoerner's base and smooth paint", Variant { base_drag: BaseDrag::Hoerner, roughness_m: 20e-6, ..SUITE }),
];

/// The suite's design ([`Variant::default`]), for [`VARIANTS`] to change one thing of.
const SUITE: Variant = Variant {
    roughness_m: REGULAR_PAINT_ROUGHNESS_M,
    nozzle_exit: false,
    fins: true,
    notebook_motor: false,
    base_drag: BaseDrag::OpenRocket,
};

/// hpr's C_D0 and its terms at one Mach number, against the team's curve.
#[derive(Debug, Clone, Copy)]
pub struct DragRow {
    /// Mach number.
    pub mach: f64,
    /// Thrusting or coasting.
    pub thrusting: bool,
    /// The team's C_D there.
    pub team: f64,
    /// hpr's terms.
    pub hpr: hpr_engine::aero::drag::DragBreakdown,
}

fn error_pct(value: f64, measured: f64) -> f64 {
    100.0 * (value - measured) / measured
}

/// Works out one rocket's row.
pub fn rocket_row(spec: &RocketSpec, reference: Option<&Value>) -> Result<RocketRow> {
    let rocket = build(spec)?;
    let own = fly(spec, &rocket, DragChoice::Own, Setup::Hpr)?;
    let team = fly(spec, &rocket, DragChoice::Team, Setup::Hpr)?;
    // RocketPy's inputs: the notebook's motor.
    let notebook = build_variant(spec, Variant { notebook_motor: true, ..Variant::default() })?;
    let same = fly(spec, &notebook, DragChoice::Team, Setup::AsRocketPy)?;
    let results = reference.map(|r| &r["rockets"][&spec.name]["results"]);
    let rp = |key: &str| results.and_then(|r| r[key].as_f64());
    let log = spec.log.as_ref().map(read_log).transpose()?;
    let own_log = log.as_ref().map(|l| compare_ascent(l, &own.ascent)).transpose()?;
    let team_log = log.as_ref().map(|l| compare_ascent(l, &team.ascent)).transpose()?;
    // The drag scale on hpr's own drag that best matches the log, as it is and read back as
    // geometric heights (a barometric log's readings turned into the heights gained).
    let (environment, options) = super::flight_inputs(spec, DragChoice::Own, Setup::Hpr)?;
    let read_back = match &log {
        Some(l) if spec.measured.barometric()? => {
            let samples = l
                .samples
                .iter()
                .map(|&[t, h]| Ok([t, super::altimeter::geometric_gain_m(&environment, own.start_asl_m, h)?]))
                .collect::<Result<Vec<_>>>()?;
            Some(hpr_formats::flight_log::FlightLog { samples, glitches: l.glitches })
        }
        _ => None,
    };
    let fit =
        log.as_ref().map(|l| fit_drag(&rocket, &environment, spec.launch.rail_length_m, &options, l)).transpose()?;
    let fit_geometric = read_back
        .as_ref()
        .map(|l| fit_drag(&rocket, &environment, spec.launch.rail_length_m, &options, l))
        .transpose()?;
    let table = team_drag(spec)?;
    let mut drag_rows = Vec::new();
    for (mach, thrusting) in [(0.3, false), (0.3, true), (own.flight.max_mach(), false)] {
        let hpr = rocket.drag_breakdown(mach, thrusting)?;
        drag_rows.push(DragRow { mach, thrusting, team: table.cd0_at(mach, thrusting)?, hpr });
    }
    let (environment, _) = super::flight_inputs(spec, DragChoice::Own, Setup::Hpr)?;
    let coast_mass_kg = own.flight.column("mass_kg")?.last().copied().unwrap_or(f64::NAN);
    let reference_area_m2 = std::f64::consts::PI * spec.radius_m.powi(2);
    let smooth = build_variant(spec, Variant { roughness_m: 0.0, ..Variant::default() })?;
    let smooth_body = build_variant(spec, Variant { roughness_m: 0.0, fins: false, ..Variant::default() })?;
    let base_radius_m = spec.transitions.last().map_or(spec.radius_m, |t| t.bottom_radius_m);
    let series = |name: &str| -> Result<Vec<[f64; 2]>> {
        Ok(own.flight.column("time_s")?.into_iter().zip(own.flight.column(name)?).map(|(t, v)| [t, v]).collect())
    };
    let (up, airspeed) = (series("velocity_up_m_s")?, series("airspeed_m_s")?);
    let mut coast_rows = Vec::new();
    for measured in coast_drag(spec, &environment, coast_mass_kg, reference_area_m2)? {
        let own_cd = rocket.drag_breakdown(measured.mach, false)?.total;
        let t = measured.time_s;
        let path_sine = value_at(&up, t) / value_at(&airspeed, t);
        let air = environment.atmosphere().air(&hpr_api::AtmosphereContext { height_m: measured.height_m })?;
        let mach = measured.mach / path_sine;
        let speed_m_s = mach * air.speed_of_sound_m_s;
        let on_path = rocket.drag_breakdown_in(mach, speed_m_s, &air, false)?;
        let smooth_friction = smooth.drag_breakdown_in(mach, speed_m_s, &air, false)?.friction;
        let body_friction = smooth_body.drag_breakdown_in(mach, speed_m_s, &air, false)?.friction;
        let hoerner_base = hoerner_base_cd(base_radius_m / spec.radius_m, body_friction);
        let team_cd = table.cd0_at(measured.mach, false)?;
        coast_rows.push(CoastRow { measured, own_cd, team_cd, path_sine, on_path, smooth_friction, hoerner_base });
    }
    let top_up = |flight: &hpr_engine::flight::Flight| -> Result<f64> {
        Ok(flight.column("velocity_up_m_s")?.into_iter().fold(f64::NEG_INFINITY, f64::max))
    };
    let own_top_vertical_speed_m_s = top_up(&own.flight)?;
    let (mut variant_apogees_m, mut variant_top_speeds_m_s, mut variant_altimeter_m) =
        (Vec::new(), Vec::new(), Vec::new());
    for (_, variant) in VARIANTS {
        let flown = fly(spec, &build_variant(spec, variant)?, DragChoice::Own, Setup::Hpr)?;
        variant_apogees_m.push(flown.apogee_gain_m);
        variant_altimeter_m.push(flown.altimeter_gain_m);
        variant_top_speeds_m_s.push((flown.flight.max_speed_m_s(), top_up(&flown.flight)?));
    }
    let rocketpy_altimeter_m = rp("apogee_agl_m")
        .map(|gain| super::altimeter::altimeter_gain_m(&environment, same.start_asl_m, gain))
        .transpose()?;
    let mut margin_rocket = notebook.clone();
    margin_rocket.set_body_lift(false);
    Ok(RocketRow {
        name: spec.name.clone(),
        measured_m: spec.measured.apogee_agl_m,
        barometric: spec.measured.barometric()?,
        instrument: spec.measured.instrument.clone(),
        own_altimeter_m: own.altimeter_gain_m,
        team_altimeter_m: team.altimeter_gain_m,
        rocketpy_altimeter_m,
        variant_altimeter_m,
        own_m: own.apogee_gain_m,
        team_m: team.apogee_gain_m,
        rocketpy_m: rp("apogee_agl_m"),
        same_inputs_m: same.apogee_gain_m,
        margin_cal: margin_rocket.static_margin_cal(0.0, 0.0)?,
        rocketpy_margin_cal: rp("static_margin_cal_t0"),
        log_apogee_time_s: own_log.map(|c| c.log_apogee_time_s),
        own_apogee_time_s: own.flight.apogee_time_s(),
        team_apogee_time_s: team.flight.apogee_time_s(),
        own_speed_m_s: own.flight.max_speed_m_s(),
        team_speed_m_s: team.flight.max_speed_m_s(),
        rocketpy_speed_m_s: rp("max_speed_m_s"),
        own_rms_m: own_log.map(|c| c.altitude_rms_m),
        team_rms_m: team_log.map(|c| c.altitude_rms_m),
        own_max_mach: own.flight.max_mach(),
        fitted_drag_scale: fit.map(|f| [f.scale, f.scale_sd, f.comparison.altitude_rms_m]),
        fitted_drag_scale_geometric: fit_geometric.map(|f| [f.scale, f.scale_sd, f.comparison.altitude_rms_m]),
        drag_rows,
        log_apogee_m: log.as_ref().map(|l| l.apogee()[1]),
        satellite_apogee_m: spec.log.as_ref().map(satellite_apogee_gain_m).transpose()?.flatten(),
        log_top_vertical_speed_m_s: spec.log.as_ref().map(top_vertical_speed_m_s).transpose()?.flatten(),
        own_top_vertical_speed_m_s,
        log_altitude_top_speed_m_s: log.as_ref().and_then(top_vertical_speed_from_altitude),
        geometric_altitude_top_speed_m_s: read_back.as_ref().and_then(top_vertical_speed_from_altitude),
        accelerometer_top_speed_m_s: match spec.log.as_ref() {
            Some(l) => top_speed_from_accelerometer(l)?
                .map(|v| (v, l.accelerometer.as_ref().is_some_and(|a| a.axis == "axial"))),
            None => None,
        },
        coast_rows,
        variant_apogees_m,
        variant_top_speeds_m_s,
    })
}

/// Every rocket's row, in the suite's order.
pub fn rows() -> Result<(Suite, Vec<RocketRow>)> {
    let suite = Suite::load()?;
    let reference = rocketpy_reference().ok();
    let rows = suite.rockets.iter().map(|spec| rocket_row(spec, reference.as_ref())).collect::<Result<Vec<_>>>()?;
    Ok((suite, rows))
}

fn mean_abs(values: impl Iterator<Item = f64>) -> (f64, usize) {
    let v: Vec<f64> = values.collect();
    (v.iter().map(|x| x.abs()).sum::<f64>() / v.len().max(1) as f64, v.len())
}

fn opt(value: Option<f64>, digits: usize) -> String {
    value.map_or("—".into(), |v| format!("{v:.digits$}"))
}

/// The mean absolute apogee error with hpr's own drag over the suite, %, and the largest: each
/// apogee as the measured one was measured ([`RocketRow::own_judged_m`]).
pub fn own_drag_error(rows: &[RocketRow]) -> (f64, f64) {
    let errors: Vec<f64> = rows.iter().map(|r| error_pct(r.own_judged_m(), r.measured_m)).collect();
    (mean_abs(errors.iter().copied()).0, errors.iter().fold(0.0, |m: f64, e| m.max(e.abs())))
}

/// The report's Markdown.
pub fn markdown(suite: &Suite, rows: &[RocketRow]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# Real flights\n");
    let _ = writeln!(
        out,
        "Written by `cargo run -p hpr-validation --bin real-flights` from `validation/real-flights/flights.json` (the eight rockets of RocketPy's real-flight notebooks, with their sources and assumptions: `validation/real-flights/README.md`) and RocketPy 1.13's flights of the same inputs (`validation/rocketpy/reference/real-flights.json`, recorded by `validation/rocketpy/real_flights.py`); `validation/tests/real_flights_shared_data.rs` holds it to the code. The thrust curves, the teams' drag curves and the logs are RocketPy's data files (MIT licence).\n"
    );
    let _ = writeln!(out, "Every flight here flies the day's air (`validation/real-flights/weather/`: the ERA5 reanalysis of the launch hour where the data has it; at Spaceport America, whose files are not in the data, the flight's own sounding, the pad's pressure from the log and the air column's mean temperature from the log's pressure against its satellite heights; Valetudo, with neither, the standard atmosphere). hpr's apogee is the centre of mass's geometric height gained from the pad. Every measured apogee is a barometric altimeter's (the instrument of each: `validation/real-flights/README.md`), which turns pressure into height with the standard atmosphere's temperature and so reads low in warm air, so each of hpr's and RocketPy's apogees is set beside it as such an altimeter riding along would read it in the day's air: the U.S. Standard Atmosphere 1976's pressure altitude at the apogee's pressure less the pad's (`validation/src/real_flights/altimeter.rs`).\n");
    let _ = writeln!(out, "## Apogee against the measured one\n");
    let _ = writeln!(out, "| rocket | measured (m) | hpr, own drag (m) | as the altimeter reads it (m) | error | hpr, team's drag, as read (m) | error | RocketPy, team's drag, as read (m) | error |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let _ = writeln!(
            out,
            "| {} | {:.0} | {:.0} | {:.0} | {:+.1}% | {:.0} | {:+.1}% | {} | {} |",
            r.name,
            r.measured_m,
            r.own_m,
            r.own_judged_m(),
            error_pct(r.own_judged_m(), r.measured_m),
            r.team_judged_m(),
            error_pct(r.team_judged_m(), r.measured_m),
            opt(r.rocketpy_judged_m(), 0),
            r.rocketpy_judged_m().map_or("—".into(), |v| format!("{:+.1}%", error_pct(v, r.measured_m))),
        );
    }
    let (own_mae, own_max) = own_drag_error(rows);
    let (team_mae, _) = mean_abs(rows.iter().map(|r| error_pct(r.team_judged_m(), r.measured_m)));
    let (rp_mae, rp_n) =
        mean_abs(rows.iter().filter_map(|r| r.rocketpy_judged_m().map(|v| error_pct(v, r.measured_m))));
    let _ = writeln!(
        out,
        "| **mean absolute error** | | | | **{own_mae:.1}%** | | **{team_mae:.1}%** | | **{}** |\n",
        if rp_n > 0 { format!("{rp_mae:.1}%") } else { "—".into() }
    );
    let _ = writeln!(
        out,
        "hpr's own drag: mean absolute error {own_mae:.1}% over {} rockets, the largest {own_max:.1}% (each apogee as the measured one was measured).\n",
        rows.len()
    );
    geometric_against_measured(&mut out, rows);
    barometric_and_satellite(&mut out, rows);
    boost_and_coast(&mut out, rows);
    variants(&mut out, rows);
    let _ = writeln!(out, "## Against the logs\n");
    let _ = writeln!(out, "Times from ignition; the log's ignition is put where the log and the flight each first pass 10 m. The RMS is of hpr's altitude less the log's over the log's ascent. The fitted scale is `hpr_formats::flight_log::fit_drag`'s (`hpr compare DESIGN LOG --fit`): the factor on hpr's own C_D0 that makes the flight's altitude nearest the log's, with its uncertainty from the RMS's curvature (a lower bound: a log's errors are correlated in time); fitted to the log as it is (barometric readings against hpr's geometric heights, as `hpr compare` does), and to the log read back as geometric heights in the day's air (each reading turned into the height gained at which the air's pressure is the one the altimeter read): like with like.\n");
    let _ = writeln!(out, "| rocket | time to apogee, log (s) | hpr own (s) | hpr team (s) | top speed, hpr own (m/s) | hpr team (m/s) | RocketPy (m/s) | altitude RMS, own (m) | team (m) | own drag scale fitted to the log | RMS there (m) | fitted to the log read as geometric heights | RMS there (m) |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let _ = writeln!(
            out,
            "| {} | {} | {:.1} | {:.1} | {:.0} | {:.0} | {} | {} | {} | {} | {} | {} | {} |",
            r.name,
            opt(r.log_apogee_time_s, 1),
            r.own_apogee_time_s,
            r.team_apogee_time_s,
            r.own_speed_m_s,
            r.team_speed_m_s,
            opt(r.rocketpy_speed_m_s, 0),
            opt(r.own_rms_m, 0),
            opt(r.team_rms_m, 0),
            r.fitted_drag_scale.map_or("—".into(), |[k, sd, _]| format!("{k:.3} ± {sd:.3}")),
            opt(r.fitted_drag_scale.map(|f| f[2]), 0),
            r.fitted_drag_scale_geometric.map_or("—".into(), |[k, sd, _]| format!("{k:.3} ± {sd:.3}")),
            opt(r.fitted_drag_scale_geometric.map(|f| f[2]), 0),
        );
    }
    let (own_rms, n) = mean_abs(rows.iter().filter_map(|r| r.own_rms_m));
    let (team_rms, _) = mean_abs(rows.iter().filter_map(|r| r.team_rms_m));
    let (time_err, _) = mean_abs(rows.iter().filter_map(|r| r.log_apogee_time_s.map(|t| r.own_apogee_time_s - t)));
    let _ = writeln!(out, "| **mean over the {n} logs** | | mean abs. difference {time_err:.1} s | | | | | **{own_rms:.0}** | **{team_rms:.0}** | | | | |\n");
    let _ = writeln!(out, "## Same inputs as RocketPy\n");
    let _ = writeln!(out, "hpr flying RocketPy's inputs and conventions: the team's curve, the same mass and motor, no body lift, RocketPy's gravity and rotational equations (RocketPy-Team/RocketPy#1186), the rail left at the forward button. Bounds: apogee within {:.1}%, static margin within {:.2} calibres.\n", 100.0 * SAME_INPUTS_APOGEE_BOUND, SAME_INPUTS_MARGIN_BOUND_CAL);
    let _ = writeln!(out, "| rocket | RocketPy apogee (m) | hpr (m) | difference | RocketPy margin (cal) | hpr (cal) | difference | within bounds |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
    for r in rows {
        let apogee_diff = r.rocketpy_m.map(|v| (r.same_inputs_m - v) / v);
        let margin_diff = r.rocketpy_margin_cal.map(|v| r.margin_cal - v);
        let within = match (apogee_diff, margin_diff) {
            (Some(a), Some(m)) => {
                if a.abs() <= SAME_INPUTS_APOGEE_BOUND && m.abs() <= SAME_INPUTS_MARGIN_BOUND_CAL {
                    "yes"
                } else {
                    "**no**"
                }
            }
            _ => "—",
        };
        let _ = writeln!(
            out,
            "| {} | {} | {:.1} | {} | {} | {:.3} | {} | {within} |",
            r.name,
            opt(r.rocketpy_m, 1),
            r.same_inputs_m,
            apogee_diff.map_or("—".into(), |d| format!("{:+.2}%", 100.0 * d)),
            opt(r.rocketpy_margin_cal, 3),
            r.margin_cal,
            margin_diff.map_or("—".into(), |d| format!("{d:+.3}")),
        );
    }
    let _ = writeln!(out, "\n## hpr's C_D0 against the team's curve\n");
    let _ = writeln!(out, "hpr's own zero-lift drag of each design in sea-level standard air, term by term, at Mach 0.3 coasting and burning and at the flight's top Mach number coasting, against the team's curve there.\n");
    let _ = writeln!(out, "| rocket | Mach | motor | team's C_D | hpr's C_D0 | friction | body pressure | fin pressure | base | buttons | hpr − team |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        for d in &r.drag_rows {
            let h = d.hpr;
            let _ = writeln!(
                out,
                "| {} | {:.2} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:+.0}% |",
                r.name,
                d.mach,
                if d.thrusting { "burning" } else { "off" },
                d.team,
                h.total,
                h.friction,
                h.body_pressure,
                h.fin_pressure,
                h.base,
                h.protrusions,
                100.0 * (h.total - d.team) / d.team
            );
        }
    }
    let _ = writeln!(out, "\n## Assumptions shared by every rocket\n");
    for a in &suite.common_assumptions {
        let _ = writeln!(out, "- {a}");
    }
    out
}

/// The geometric apogees against the barometric measured ones, as the reports before the
/// altimeter's reading compared them.
fn geometric_against_measured(out: &mut String, rows: &[RocketRow]) {
    let _ = writeln!(out, "Geometric apogees against the barometric measured ones, as this report compared them before it read hpr's apogee as an altimeter does, and what the altimeter's reading is of the geometric gain:\n");
    let _ = writeln!(out, "| rocket | measured (m) | hpr, own drag, geometric (m) | error | hpr, team's drag, geometric (m) | error | RocketPy, geometric (m) | error | altimeter's reading over the geometric gain, own drag |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let _ = writeln!(
            out,
            "| {} | {:.0} | {:.0} | {:+.1}% | {:.0} | {:+.1}% | {} | {} | {:.3} |",
            r.name,
            r.measured_m,
            r.own_m,
            error_pct(r.own_m, r.measured_m),
            r.team_m,
            error_pct(r.team_m, r.measured_m),
            opt(r.rocketpy_m, 0),
            r.rocketpy_m.map_or("—".into(), |v| format!("{:+.1}%", error_pct(v, r.measured_m))),
            r.own_altimeter_m / r.own_m,
        );
    }
    let (own, _) = mean_abs(rows.iter().map(|r| error_pct(r.own_m, r.measured_m)));
    let (team, _) = mean_abs(rows.iter().map(|r| error_pct(r.team_m, r.measured_m)));
    let (rp, _) = mean_abs(rows.iter().filter_map(|r| r.rocketpy_m.map(|v| error_pct(v, r.measured_m))));
    let _ = writeln!(out, "| **mean absolute error** | | | **{own:.1}%** | | **{team:.1}%** | | **{rp:.1}%** | |\n");
}

/// The satellite apogees beside the barometric ones, and hpr's against them.
fn barometric_and_satellite(out: &mut String, rows: &[RocketRow]) {
    let _ = writeln!(out, "## Barometric and satellite heights\n");
    let _ = writeln!(out, "A barometric altimeter turns pressure into height with the standard atmosphere's temperature (U.S. Standard Atmosphere 1976): in air warmer than standard the pressure falls more slowly with height and it reads low. hpr's apogee is geometric, as a satellite receiver's height is. Where a log also holds a satellite altitude, the two apogees and hpr's against the satellite's:\n");
    let _ = writeln!(out, "| rocket | log, barometric (m) | satellite (m) | satellite over barometric | hpr, own drag (m) | error | hpr, team's drag (m) | error |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
    for r in rows {
        let (Some(baro), Some(sat)) = (r.log_apogee_m, r.satellite_apogee_m) else { continue };
        let _ = writeln!(
            out,
            "| {} | {baro:.0} | {sat:.0} | {:+.1}% | {:.0} | {:+.1}% | {:.0} | {:+.1}% |",
            r.name,
            error_pct(sat, baro),
            r.own_m,
            error_pct(r.own_m, sat),
            r.team_m,
            error_pct(r.team_m, sat),
        );
    }
    let geometric = |r: &RocketRow| r.satellite_apogee_m.unwrap_or(r.measured_m);
    let (own, _) = mean_abs(rows.iter().map(|r| error_pct(r.own_m, geometric(r))));
    let (team, _) = mean_abs(rows.iter().map(|r| error_pct(r.team_m, geometric(r))));
    let n = rows.iter().filter(|r| r.satellite_apogee_m.is_some()).count();
    let _ = writeln!(out, "\nWith the satellite apogee in place of the measured one for these {n}, the mean absolute error over the {} rockets is {own:.1}% with hpr's own drag and {team:.1}% with the teams' curves.\n", rows.len());
}

/// The top vertical speed (the boost) against the log's, and the coast's drag from the
/// accelerometer.
fn boost_and_coast(out: &mut String, rows: &[RocketRow]) {
    let _ = writeln!(out, "## Boost and coast\n");
    let _ = writeln!(out, "The top speed comes at burnout: it says how well the motor and the mass are flown, before the coast says how well the drag is. A log's speed column, where it has one, is its instrument's (a barometer's derivative, or an accelerometer's integral corrected by the barometer); \"from the altitude\" is the largest slope of a least-squares parabola through each second of the log's altitude (a barometer's noise averaged out; a log at one sample a second has none), of its barometric readings as they are and read back as geometric heights in the day's air (like with like); \"from the accelerometer\" is the log's accelerometer less its reading on the pad, integrated from the pad: along the rocket's axis (a speed along the path, set against hpr's top airspeed) or, for a flight computer's vertical acceleration, vertical. The difference is against the accelerometer's where there is one, else the altitude's read as geometric heights:\n");
    let _ = writeln!(
        out,
        "| rocket | log's speed column (m/s) | from the altitude (m/s) | from the altitude read as geometric heights (m/s) | from the accelerometer (m/s) | hpr, own drag (m/s) | difference | apogee error, own drag |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
    for r in rows {
        let Some((log, own)) = r.boost_speeds_m_s() else { continue };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {own:.0}{} | {:+.1}% | {:+.1}% |",
            r.name,
            opt(r.log_top_vertical_speed_m_s, 0),
            opt(r.log_altitude_top_speed_m_s, 0),
            opt(r.geometric_altitude_top_speed_m_s, 0),
            r.accelerometer_top_speed_m_s
                .map_or("—".into(), |(v, axial)| format!("{v:.0} ({})", if axial { "axial" } else { "vertical" })),
            if matches!(r.accelerometer_top_speed_m_s, Some((_, true))) { " (airspeed)" } else { " (vertical)" },
            error_pct(own, log),
            error_pct(r.own_judged_m(), r.measured_m),
        );
    }
    let _ = writeln!(out, "\n### The coast's drag, from the accelerometer\n");
    let _ = writeln!(out, "On the coast an accelerometer zeroed on the pad reads the drag over the mass less its pad reading g sin θ_rail, so C_D = m (−a − g sin θ_rail) / (½ ρ v² A_ref), with the mass hpr flies after burnout, ρ from the log's static pressure (else the day's air's at the log's height) and the day's temperature, and the log's speed. That speed is vertical, below the airspeed on a leaning path, so that C_D is an upper bound (and the Mach number a lower one); divided by the sine of hpr's own flight-path angle at that time (sin γ, hpr's vertical speed over its airspeed), the speed is the airspeed along hpr's path, and the C_D falls by sin² γ. A flight computer's vertical acceleration a_z (Halcyon's) is gravity and the drag's vertical part: C_D = m (−a_z − g) / (½ ρ v² A_ref) with g as it reads at apogee (where the drag's vertical part is nought) and the vertical speed from the altitude, an upper bound that falls by sin γ along the path. hpr's C_D0 and its terms are at the Mach number along the path, coasting, in the day's air at the log's height; \"smooth\" is its friction with every surface hydraulically smooth (no roughness); Hoerner's base is 0.029 (d_base/d)³/√C_Df (Fluid-Dynamic Drag, 1965, ch. 3) with C_Df the smooth body's friction without its fins, and the last column is hpr's C_D0 with those two in place of its friction and base. The team's C_D is at the vertical speed's Mach number.\n");
    let _ = writeln!(out, "| rocket | time (s) | Mach, vertical | C_D, vertical speed (at most) | sin γ, hpr | Mach on the path | C_D on the path | hpr's C_D0 | friction | friction, smooth | base | base, Hoerner | fin pressure | buttons | team's C_D | smooth, Hoerner's base |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        for c in &r.coast_rows {
            let (m, h) = (c.measured, c.on_path);
            let _ = writeln!(
                out,
                "| {} | {:.0} | {:.2} | {:.3} | {:.3} | {:.2} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
                r.name,
                m.time_s,
                m.mach,
                m.measured_cd,
                c.path_sine,
                c.path_mach(),
                c.path_cd(),
                h.total,
                h.friction,
                c.smooth_friction,
                h.base,
                c.hoerner_base,
                h.fin_pressure,
                h.protrusions,
                c.team_cd,
                c.smooth_with_hoerner_base()
            );
        }
        coast_summary(out, r);
    }
    let _ = writeln!(out);
}

/// One rocket's coast in a sentence: how far hpr's C_D0 is above the accelerometer's, and how
/// much of it the roughness and the base are.
fn coast_summary(out: &mut String, r: &RocketRow) {
    if r.coast_rows.is_empty() {
        return;
    }
    let range = |f: &dyn Fn(&CoastRow) -> f64| -> (f64, f64) {
        r.coast_rows.iter().map(f).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)))
    };
    let mach = range(&|c| c.path_mach());
    let measured = range(&|c| c.path_cd());
    let own = range(&|c| c.on_path.total);
    let excess = range(&|c| c.on_path.total - c.path_cd());
    let roughness = range(&|c| c.on_path.friction - c.smooth_friction);
    let base = range(&|c| c.on_path.base);
    let above = r.coast_rows.iter().filter(|c| c.smooth_friction + c.on_path.base > c.path_cd()).count();
    let rebuilt = range(&|c| c.smooth_with_hoerner_base() / c.path_cd() - 1.0);
    let _ = writeln!(
        out,
        "\n{}: from Mach {:.2} to {:.2} along hpr's path the accelerometer's C_D is {:.3} to {:.3} and hpr's C_D0 {:.3} to {:.3}, higher by {:.3} to {:.3} ({:.0}% to {:.0}%). Of hpr's, the roughness of regular paint (its friction less a smooth surface's) is {:.3} to {:.3} and the base {:.3} to {:.3}; a smooth surface's friction and hpr's base alone exceed the measured C_D at {above} of the {} times. With a smooth surface and Hoerner's base, hpr's C_D0 is {:+.0}% to {:+.0}% of the measured one.",
        r.name,
        mach.0,
        mach.1,
        measured.0,
        measured.1,
        own.0,
        own.1,
        excess.0,
        excess.1,
        100.0 * range(&|c| c.on_path.total / c.path_cd() - 1.0).0,
        100.0 * range(&|c| c.on_path.total / c.path_cd() - 1.0).1,
        roughness.0,
        roughness.1,
        base.0,
        base.1,
        r.coast_rows.len(),
        100.0 * rebuilt.0,
        100.0 * rebuilt.1
    );
}

/// What each of [`VARIANTS`] moves: the own-drag apogee errors and their mean, and the top
/// vertical speed against the log's.
fn variants(out: &mut String, rows: &[RocketRow]) {
    let _ = writeln!(out, "## What the finish, the nozzle and the base drag move\n");
    let _ = writeln!(out, "hpr's own drag with each design assumption changed in turn: every surface smooth paint (20 µm, OpenRocket's \"smooth paint\") or hydraulically smooth in place of regular paint (60 µm), and the nozzle's pressure thrust (the thrust curve taken as measured at the standard sea-level pressure, gaining (p_test − p) A_exit in the air flown, the exit the notebook's nozzle radius; Bella Lui's, wider than its motor, is left out); and the base drag as Hoerner's (`BaseDrag::Hoerner`: the base pressure following the boundary layer the body's friction leaves at the base, 0.029 (d_base/d)³/√C_Df on the frontal area, grown with Mach number as OpenRocket's 0.12 + 0.13 M² grows) in place of OpenRocket's, which hpr flies by default. Apogee errors against the measured apogees, each as the measured one was measured:\n");
    let mut header = "| rocket | as flown |".to_string();
    let mut rule = "|---|---|".to_string();
    for (name, _) in VARIANTS {
        header.push_str(&format!(" {name} |"));
        rule.push_str("---|");
    }
    let _ = writeln!(out, "{header}\n{rule}");
    for r in rows {
        let mut line = format!("| {} | {:+.1}% |", r.name, error_pct(r.own_judged_m(), r.measured_m));
        for k in 0..r.variant_apogees_m.len() {
            line.push_str(&format!(" {:+.1}% |", error_pct(r.variant_judged_m(k), r.measured_m)));
        }
        let _ = writeln!(out, "{line}");
    }
    let mut line = format!("| **mean absolute error** | **{:.1}%** |", own_drag_error(rows).0);
    for k in 0..VARIANTS.len() {
        let (mae, _) = mean_abs(rows.iter().map(|r| error_pct(r.variant_judged_m(k), r.measured_m)));
        line.push_str(&format!(" **{mae:.1}%** |"));
    }
    let _ = writeln!(out, "{line}\n");
    let nozzle = VARIANTS.iter().position(|(_, v)| *v == Variant { nozzle_exit: true, ..SUITE });
    let Some(k) = nozzle else { return };
    let _ = writeln!(
        out,
        "The boost with and without the nozzle's pressure thrust, top speed against the log's (as in the boost table above):\n"
    );
    let _ = writeln!(
        out,
        "| rocket | log (m/s) | as flown (m/s) | difference | with the nozzle's thrust (m/s) | difference |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|");
    for r in rows {
        let (Some((log, own)), Some((_, with))) =
            (r.boost_speeds_m_s(), r.boost_speeds_with(r.variant_top_speeds_m_s[k]))
        else {
            continue;
        };
        let _ = writeln!(
            out,
            "| {} | {log:.0} | {own:.0} | {:+.1}% | {with:.0} | {:+.1}% |",
            r.name,
            error_pct(own, log),
            error_pct(with, log),
        );
    }
    let _ = writeln!(out);
}

/// `real-flights/README.md`: each rocket's sources and every assumption, from `flights.json`.
pub fn readme(suite: &Suite) -> String {
    let mut out = String::from("# Real flights: the suite\n\n");
    let _ = writeln!(out, "Written by `cargo run -p hpr-validation --bin real-flights` from `flights.json`; the report is `../reports/real-flights.md`.\n");
    let _ = writeln!(out, "{}\n", suite.about);
    let _ = writeln!(out, "Files: `flights.json` (the inputs), `<rocket>.hpr` (hpr's design of each, read by `hpr sim` and `hpr.Rocket.from_file`), `weather/<rocket>.json` (the day's air, written by `weather.py`), `../rocketpy/real_flights.py` (RocketPy 1.13 flying the same inputs, its record in `../rocketpy/reference/real-flights.json`).\n");
    let _ = writeln!(out, "A drag table whose Mach rows are out of order or repeat (Andromeda's, Astra's) is read sorted, the rows of one Mach number averaged (`hpr_models::drag::read_drag_curve_csv_any_order`, as RocketPy's `Function` sorts them); hpr's strict reader (`read_drag_curve_csv`, `hpr sim --drag-csv`) refuses such a file and says which line is out of order.\n");
    let _ = writeln!(out, "## Every rocket\n");
    for a in &suite.common_assumptions {
        let _ = writeln!(out, "- {a}");
    }
    for r in &suite.rockets {
        let _ = writeln!(out, "\n## {} (`{}.hpr`)\n", r.name, r.file);
        let _ = writeln!(
            out,
            "- Team and flight: {}, {}; launched {} UTC from {:.6}, {:.6}, {} m, rail {} m at {}° heading {}°.",
            r.team,
            r.event,
            r.launch.date_utc,
            r.launch.latitude_deg,
            r.launch.longitude_deg,
            r.launch.elevation_m,
            r.launch.rail_length_m,
            r.launch.inclination_deg,
            r.launch.heading_deg
        );
        let _ = writeln!(out, "- Source: RocketPy's `docs/examples/{}`.", r.notebook);
        let _ = writeln!(
            out,
            "- Motor: RocketPy `data/{}` ({}).",
            r.rocketpy_motor["thrust_source"].as_str().unwrap_or(""),
            r.rocketpy_motor["class"].as_str().unwrap_or("")
        );
        if let Some(flown) = &r.flown_motor {
            let _ = writeln!(
                out,
                "- Motor hpr flies: RocketPy `data/{}`, {}",
                r.motor_definition(false)["thrust_source"].as_str().unwrap_or(""),
                flown.why
            );
        }
        let _ = writeln!(out, "- The team's drag: {}.", r.drag.source);
        let _ = writeln!(
            out,
            "- Measured apogee: {} m, {}; {}: {}.",
            r.measured.apogee_agl_m, r.measured.source, r.measured.kind, r.measured.instrument
        );
        match &r.log {
            Some(log) => {
                let _ = writeln!(
                    out,
                    "- Log: RocketPy `data/{}`, columns `{}` (s) and `{}` ({}): {}.",
                    log.file, log.time_column, log.altitude_column, log.altitude_unit, log.what
                );
            }
            None => {
                let _ = writeln!(out, "- Log: none.");
            }
        }
        if let Some(a) = r.log.as_ref().and_then(|l| l.accelerometer.as_ref()) {
            let _ = writeln!(
                out,
                "- Accelerometer: columns `{}` (s) and `{}` ({}, {}): {}.",
                a.time_column, a.column, a.unit, a.axis, a.what
            );
        }
        for a in &r.assumptions {
            let _ = writeln!(out, "- Assumed: {a}");
        }
    }
    out
}
