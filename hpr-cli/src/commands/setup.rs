//! What `hpr sim` and `hpr mc` share: the design to fly, the site, the rail, the wind, gravity
//! and a drag table, as flags, and how they become a rocket, an environment and flight options.
//!
//! Without a file, the bundled example rocket flies in its own conditions (the book's Python chapter's
//! first flight). With one, the conditions the file stores (an `.ork`'s simulation) are the
//! defaults, and where it stores none: a pad at 0° N, 0° E, 0 m, a vertical 1.5 m rail and calm
//! air, the same defaults as the Python classes' where they have them. A site file (`--site`)
//! wins over what the design file stores, and a flag always wins over both.

use std::path::PathBuf;
use std::sync::Arc;

use hpr_api::{Drag, HprError, ModelKind, Result};
use hpr_engine::environment::Environment;
use hpr_engine::flight::{DescentModel, FlightOptions};
use hpr_engine::rocket::Rocket;
use hpr_formats::example;
use hpr_formats::from_file::{motor_from_name_or_file, motor_name_note, rocket_from_file};
use hpr_formats::size_limit::{read_text_file, InputKind};
use hpr_formats::weather::with_weather;
use hpr_models::drag::DragTable;

use super::model_flag::{parse_model_flag, ModelChoice};
use super::reading::ReadingArgs;
use super::site_file::{read_site_file, SiteFile};

/// The rail length a design file flies from when it stores none and no flag gives one, m.
pub const DEFAULT_RAIL_LENGTH_M: f64 = 1.5;

/// The design and its launch, as flags.
#[derive(Debug, Clone, clap::Args)]
pub struct SetupArgs {
    /// A design file: OpenRocket `.ork`, hpr `.hpr`/`.hprz`, or a rocket's JSON; the bundled
    /// example rocket when left out.
    pub file: Option<PathBuf>,
    /// Which configuration, motor and recovery to fly the design with.
    #[command(flatten)]
    pub reading: ReadingArgs,
    /// The site's latitude, degrees north.
    #[arg(long, allow_negative_numbers = true)]
    pub latitude: Option<f64>,
    /// The site's longitude, degrees east.
    #[arg(long, allow_negative_numbers = true)]
    pub longitude: Option<f64>,
    /// The pad's elevation above sea level, m.
    #[arg(long, allow_negative_numbers = true)]
    pub elevation: Option<f64>,
    /// A site file, JSON or TOML (by a `.toml` extension): the tables `site` (latitude_deg,
    /// longitude_deg, elevation_m), `rail` (length_m, inclination_deg, heading_deg), `atmosphere`,
    /// `wind` and `gravity` (each `model = "NAME"` beside its parameters as `hpr models` lists
    /// them) and `weather` (file, time, ensemble_member), each optional; a flag wins over it.
    #[arg(long, value_name = "FILE")]
    pub site: Option<PathBuf>,
    /// The rail's length, m.
    #[arg(long)]
    pub rail: Option<f64>,
    /// The rail's angle above the horizon, degrees.
    #[arg(long)]
    pub inclination: Option<f64>,
    /// The rail's heading, degrees clockwise from north.
    #[arg(long, allow_negative_numbers = true)]
    pub heading: Option<f64>,
    /// The wind: a speed at every height, m/s (with --wind-from), or a wind model by name with
    /// its parameters, NAME or NAME:KEY=VALUE,KEY=VALUE (`power_law:reference_speed_m_s=4,from_deg=270`;
    /// `hpr models` lists every model's parameters).
    #[arg(long, value_name = "SPEED|NAME[:KEY=VALUE,...]", allow_negative_numbers = true)]
    pub wind: Option<String>,
    /// Where the wind blows from, degrees clockwise from north (with a --wind speed).
    #[arg(long = "wind-from", allow_negative_numbers = true)]
    pub wind_from: Option<f64>,
    /// Gravity by name with its parameters, NAME[:KEY=VALUE,...]: ellipsoidal (the default),
    /// vertical, vertical_taylor (RocketPy's), constant (`constant:g_m_s2=9.81`), ...
    #[arg(long, value_name = "NAME[:KEY=VALUE,...]")]
    pub gravity: Option<String>,
    /// The atmosphere by name with its parameters, NAME[:KEY=VALUE,...]; ussa1976 by default.
    #[arg(long, value_name = "NAME[:KEY=VALUE,...]")]
    pub atmosphere: Option<String>,
    /// A weather file to fly the day's air and wind from: an ERA5 or GFS netCDF file on
    /// pressure levels (netCDF-3 or netCDF-4), read at the site (bilinear) and --time; a
    /// University of Wyoming sounding list (TEXT:LIST; --time picks one of a page of several);
    /// or a CSV or JSON profile, its units in its column names (the book's Weather chapter).
    #[arg(long, value_name = "FILE")]
    pub weather: Option<PathBuf>,
    /// The launch time in the weather file, ISO 8601 in UTC (`2020-02-22T13:00Z`); between two
    /// of a netCDF file's times the air is interpolated linearly.
    #[arg(long, value_name = "ISO-8601")]
    pub time: Option<String>,
    /// The ensemble member of a weather file that holds several (0, 1, ...); `hpr mc` without
    /// it draws a member per flight (the column `ensemble_member`), and `hpr sim` needs it.
    #[arg(long = "ensemble-member", value_name = "N")]
    pub ensemble_member: Option<usize>,
    /// A drag table (RocketPy's two-column CSV: Mach, C_D) that replaces the rocket's own C_D0.
    #[arg(long = "drag-csv")]
    pub drag_csv: Option<PathBuf>,
    /// The drag table's power-on curve, flown while a motor burns (needs --drag-csv).
    #[arg(long = "drag-csv-on")]
    pub drag_csv_on: Option<PathBuf>,
    /// How the descent under canopy is flown: `terminal` (at the terminal velocity once the
    /// canopies hold the rocket there: under half the descent's steps; the book's
    /// Recovery chapter measures its landing) or `integrated` (its drag and gravity as they are).
    #[arg(long, value_name = "terminal|integrated", default_value = "terminal")]
    pub descent: String,
}

/// A design ready to fly.
#[derive(Debug, Clone)]
pub struct Setup {
    /// The rocket.
    pub rocket: Rocket,
    /// The site, its air, wind and gravity.
    pub environment: Environment,
    /// The rail's length, m.
    pub rail_length_m: f64,
    /// The rail's direction and the drag override.
    pub options: FlightOptions,
    /// What reading the file said, and where the conditions came from.
    pub notes: Vec<String>,
    /// True when the air and wind come from a weather file (a flag's or the site file's).
    pub flies_weather: bool,
}

impl SetupArgs {
    /// The rocket, environment, rail and options the flags and the file give.
    pub fn setup(&self) -> Result<Setup> {
        let (rocket, launch, file_drag, mut notes, defaults) = match &self.file {
            None => {
                let mut rocket = example::rocket()?;
                if let Some(motor) = &self.reading.motor {
                    rocket.set_motor(motor_from_name_or_file(motor, Some(example::DELAY_S))?)?;
                }
                (rocket, None, None, Vec::new(), Defaults::example())
            }
            Some(path) => {
                let loaded = rocket_from_file(path, &self.reading.options()?)?;
                let drag = loaded.drag()?;
                let notes = loaded.rocket.notes().to_vec();
                (loaded.rocket, loaded.launch, drag, notes, Defaults::design_file())
            }
        };
        // A --motor name that fits several curves of its motor says which it took.
        notes.extend(self.reading.motor.as_deref().and_then(motor_name_note));
        if self.file.is_none() && self.reading.config.is_some() {
            return Err(HprError::invalid("--config picks a configuration of a design file, and no file was given"));
        }
        let launch = launch.unwrap_or_default();
        let site = match &self.site {
            Some(path) => read_site_file(path)?,
            None => SiteFile::default(),
        };
        let pick = |flag: Option<f64>, stored: Option<f64>, default: f64| flag.or(stored).unwrap_or(default);
        let gravity = match &self.gravity {
            Some(text) => parse_model_flag(ModelKind::Gravity, text)?,
            None => site
                .gravity
                .clone()
                .unwrap_or(ModelChoice { name: "ellipsoidal".to_owned(), parameters: serde_json::json!({}) }),
        };
        let environment = Environment::new(
            pick(self.latitude.or(site.latitude_deg), launch.latitude_deg, defaults.latitude_deg),
            pick(self.longitude.or(site.longitude_deg), launch.longitude_deg, defaults.longitude_deg),
            pick(self.elevation.or(site.elevation_m), launch.elevation_m, defaults.elevation_m),
        )?
        .with_gravity_named(&gravity.name, gravity.parameters)?;
        // A number is a speed (the constant wind); anything else names a model.
        let (wind_speed_m_s, wind_model) = match self.wind.as_deref().map(str::trim) {
            None => (None, site.wind.clone()),
            Some(text) => match text.parse::<f64>() {
                Ok(speed_m_s) => (Some(speed_m_s), None),
                Err(_) => (None, Some(parse_model_flag(ModelKind::Wind, text)?)),
            },
        };
        if self.wind_from.is_some() && wind_model.is_some() {
            return Err(HprError::invalid(
                "--wind-from goes with a --wind speed; a wind model takes its from_deg as a parameter",
            ));
        }
        if self.wind_from.is_some()
            && wind_speed_m_s.is_none()
            && launch.wind_speed_m_s.is_none()
            && self.file.is_some()
        {
            return Err(HprError::invalid("--wind-from needs a --wind speed, got none"));
        }
        let mut environment = environment.with_constant_wind(
            pick(wind_speed_m_s, launch.wind_speed_m_s, defaults.wind_speed_m_s),
            pick(self.wind_from, launch.wind_from_deg, defaults.wind_from_deg),
        )?;
        let weather = self.weather.as_ref().or(site.weather.as_ref());
        let time = self.time.as_deref().or(site.time.as_deref());
        let ensemble_member = self.ensemble_member.or(site.ensemble_member);
        if let Some(weather) = weather {
            environment = with_weather(environment, weather, time, ensemble_member)?;
            // A wind speed given by flag replaces the file's wind, as a wind model does.
            if let Some(speed_m_s) = wind_speed_m_s {
                environment = environment.with_constant_wind(
                    speed_m_s,
                    pick(self.wind_from, launch.wind_from_deg, defaults.wind_from_deg),
                )?;
            }
        } else if self.time.is_some() || self.ensemble_member.is_some() {
            return Err(HprError::invalid(
                "--time and --ensemble-member pick from a --weather file, and none was given",
            ));
        }
        let atmosphere = match &self.atmosphere {
            Some(text) => Some(parse_model_flag(ModelKind::Atmosphere, text)?),
            None => site.atmosphere.clone(),
        };
        if let Some(atmosphere) = atmosphere {
            environment = environment.with_atmosphere_named(&atmosphere.name, atmosphere.parameters)?;
        }
        if let Some(wind) = wind_model {
            environment = environment.with_wind_named(&wind.name, wind.parameters)?;
        }
        let drag = match self.drag_table()? {
            Some(table) => Some(table),
            None => file_drag,
        };
        // A heading is checked where it enters (a flag, a site file, a design): a flight takes any
        // finite one, as a Monte Carlo draw round a heading near north may pass 360.
        let heading_deg = pick(self.heading.or(site.heading_deg), launch.heading_deg, defaults.heading_deg);
        hpr_engine::environment::require_direction("the rail's heading", heading_deg)?;
        Ok(Setup {
            rocket,
            environment,
            rail_length_m: pick(self.rail.or(site.rail_length_m), launch.rail_length_m, defaults.rail_length_m),
            options: FlightOptions {
                inclination_deg: pick(
                    self.inclination.or(site.inclination_deg),
                    launch.inclination_deg,
                    defaults.inclination_deg,
                ),
                heading_deg,
                drag,
                descent: descent_model(&self.descent)?,
                ..FlightOptions::default()
            },
            notes,
            flies_weather: weather.is_some(),
        })
    }

    fn drag_table(&self) -> Result<Option<Arc<dyn Drag>>> {
        let Some(power_off) = &self.drag_csv else {
            if self.drag_csv_on.is_some() {
                return Err(HprError::invalid("--drag-csv-on needs a --drag-csv power-off table, got none"));
            }
            return Ok(None);
        };
        let read = |path: &PathBuf| read_text_file(path, InputKind::DragTable);
        let name = |path: &PathBuf| path.display().to_string();
        let mut table = DragTable::from_rocketpy_csv(&read(power_off)?, &name(power_off))?;
        if let Some(power_on) = &self.drag_csv_on {
            let on = DragTable::from_rocketpy_csv(&read(power_on)?, &name(power_on))?;
            table = table.with_power_on(on.power_off().rows())?;
        }
        Ok(Some(Arc::new(table)))
    }
}

/// The descent model `--descent` names.
fn descent_model(name: &str) -> Result<DescentModel> {
    match name {
        "integrated" => Ok(DescentModel::Integrated),
        "terminal" => Ok(DescentModel::Terminal),
        other => Err(HprError::invalid(format!("--descent must be `terminal` or `integrated`, got `{other}`"))),
    }
}

/// Conditions used where neither a flag nor the file gives one.
struct Defaults {
    latitude_deg: f64,
    longitude_deg: f64,
    elevation_m: f64,
    rail_length_m: f64,
    inclination_deg: f64,
    heading_deg: f64,
    wind_speed_m_s: f64,
    wind_from_deg: f64,
}

impl Defaults {
    /// The bundled example's own: the book's Python chapter's first flight.
    fn example() -> Self {
        Self {
            latitude_deg: example::LATITUDE_DEG,
            longitude_deg: example::LONGITUDE_DEG,
            elevation_m: example::ELEVATION_M,
            rail_length_m: example::RAIL_LENGTH_M,
            inclination_deg: example::INCLINATION_DEG,
            heading_deg: example::HEADING_DEG,
            wind_speed_m_s: example::WIND_SPEED_M_S,
            wind_from_deg: example::WIND_FROM_DEG,
        }
    }

    /// A design file's, where it stores none.
    fn design_file() -> Self {
        Self {
            latitude_deg: 0.0,
            longitude_deg: 0.0,
            elevation_m: 0.0,
            rail_length_m: DEFAULT_RAIL_LENGTH_M,
            inclination_deg: 90.0,
            heading_deg: 0.0,
            wind_speed_m_s: 0.0,
            wind_from_deg: 270.0,
        }
    }
}
