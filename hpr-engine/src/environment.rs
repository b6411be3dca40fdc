//! The launch site and the world a flight flies in: the site, the air, the wind and gravity.
//!
//! Each model is chosen by its registry name (`ussa1976`, `constant`, `ellipsoidal`, ...) or
//! given as a value (any `Arc<dyn ...>` of `hpr-api`'s traits, a user's own included). The
//! defaults are the 1976 standard atmosphere, calm air and `ellipsoidal` gravity.
//!
//! ```no_run
//! use hpr_engine::environment::Environment;
//!
//! let site = Environment::new(32.99, -106.97, 1400.0)?
//!     .with_constant_wind(5.0, 270.0)?
//!     .with_gravity("vertical_taylor")?;
//! assert_eq!(site.site().elevation_m, 1400.0);
//! # Ok::<(), hpr_api::HprError>(())
//! ```

use std::fmt;
use std::sync::Arc;

use hpr_api::{build_model, registry, AnyModel, Atmosphere, Gravity, HprError, ModelKind, Result, Site, Wind};
use hpr_models::atmosphere::ProfileAtmosphere;
use serde::{Deserialize, Serialize};
use serde_json::json;

/// The fastest constant wind a site may be given, m/s: the wind models' bound
/// ([`hpr_models::wind::MAX_WIND_SPEED_M_S`], the strongest gust measured at the ground and
/// then some).
pub const MAX_WIND_SPEED_M_S: f64 = hpr_models::wind::MAX_WIND_SPEED_M_S;

/// A launch site with its atmosphere, wind and gravity.
#[derive(Clone)]
pub struct Environment {
    site: Site,
    atmosphere: Arc<dyn Atmosphere>,
    wind: Arc<dyn Wind>,
    gravity: Arc<dyn Gravity>,
    gravity_name: String,
    wind_description: String,
    atmosphere_description: String,
    /// An ensemble's members, when the environment holds several to draw from.
    ensemble: Option<Ensemble>,
}

/// An ensemble's members (each a profile), and which of their air and wind still fly.
#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Ensemble {
    members: Arc<Vec<ProfileAtmosphere>>,
    air: bool,
    wind: bool,
}

impl fmt::Debug for Environment {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Environment")
            .field("site", &self.site)
            .field("atmosphere", &self.atmosphere)
            .field("wind", &self.wind)
            .field("gravity", &self.gravity)
            .finish()
    }
}

impl Environment {
    /// A site at a geodetic latitude (degrees north, −90 to 90), a longitude (degrees east,
    /// −180 to 360) and the pad's elevation above sea level (m), with the 1976 standard
    /// atmosphere, calm air and `ellipsoidal` gravity.
    pub fn new(latitude_deg: f64, longitude_deg: f64, elevation_m: f64) -> Result<Self> {
        let site = checked_site(latitude_deg, longitude_deg, elevation_m)?;
        hpr_models::link();
        let atmosphere = atmosphere_named("ussa1976")?;
        let wind = constant_wind(0.0, 0.0)?;
        let gravity = gravity_named("ellipsoidal")?;
        Ok(Self {
            site,
            atmosphere,
            wind,
            gravity,
            gravity_name: "ellipsoidal".into(),
            wind_description: "calm".into(),
            atmosphere_description: "ussa1976".into(),
            ensemble: None,
        })
    }

    /// A site with the models given as values, for models of one's own (or tests without the
    /// registry).
    pub fn from_models(
        site: Site,
        atmosphere: Arc<dyn Atmosphere>,
        wind: Arc<dyn Wind>,
        gravity: Arc<dyn Gravity>,
    ) -> Result<Self> {
        let site = checked_site(site.latitude_deg, site.longitude_deg, site.elevation_m)?;
        Ok(Self {
            site,
            atmosphere,
            wind,
            gravity,
            gravity_name: "a model given by value".into(),
            wind_description: "a model given by value".into(),
            atmosphere_description: "a model given by value".into(),
            ensemble: None,
        })
    }

    /// The same site with a wind of `speed_m_s` (zero or more) blowing from `from_deg`, clockwise
    /// from north, at every height.
    pub fn with_constant_wind(mut self, speed_m_s: f64, from_deg: f64) -> Result<Self> {
        hpr_api::require_non_negative("the wind speed", speed_m_s, "m/s")?;
        if speed_m_s > MAX_WIND_SPEED_M_S {
            return Err(HprError::invalid(format!(
                "the wind speed must be at most {MAX_WIND_SPEED_M_S} m/s, faster than any wind measured at the ground, got {} m/s",
                hpr_api::readable_number(speed_m_s)
            )));
        }
        require_direction("the wind direction", from_deg)?;
        self.wind = constant_wind(speed_m_s, from_deg)?;
        self.wind_description = format!("{speed_m_s} m/s from {from_deg}°");
        self.wind_replaced();
        Ok(self)
    }

    /// The same site with a wind model of one's own (or any built-in one).
    pub fn with_wind_model(mut self, wind: Arc<dyn Wind>) -> Self {
        self.wind = wind;
        self.wind_description = "a wind model".into();
        self.wind_replaced();
        self
    }

    /// The same site with the gravity model named `name` with its defaults: `ellipsoidal`,
    /// `vertical`, `vertical_taylor` or `constant` (9.806 65 m/s²), or any other registered one
    /// (any case, a space or hyphen for the underscore).
    pub fn with_gravity(self, name: &str) -> Result<Self> {
        let normalised = hpr_models::normalise_choice(name);
        let names = model_names(ModelKind::Gravity);
        if !names.contains(&normalised.as_str()) {
            return Err(HprError::invalid(format!("gravity must be one of {}, got `{name}`", names.join(", "))));
        }
        self.with_gravity_named(&normalised, json!({}))
    }

    /// The same site with the registered gravity model `name` built from `parameters` (its JSON
    /// form without the `"model"` field, as `hpr models` lists its parameters).
    pub fn with_gravity_named(mut self, name: &str, parameters: serde_json::Value) -> Result<Self> {
        self.gravity = match build_model(ModelKind::Gravity, name, parameters.clone())? {
            AnyModel::Gravity(model) => model,
            other => return Err(wrong_kind(other.kind(), "gravity", name)),
        };
        self.gravity_name = describe_named(name, &parameters);
        Ok(self)
    }

    /// The same site with the registered wind model `name` built from `parameters`.
    pub fn with_wind_named(mut self, name: &str, parameters: serde_json::Value) -> Result<Self> {
        self.wind = match build_model(ModelKind::Wind, name, parameters.clone())? {
            AnyModel::Wind(model) => model,
            other => return Err(wrong_kind(other.kind(), "wind", name)),
        };
        self.wind_description = describe_named(name, &parameters);
        self.wind_replaced();
        Ok(self)
    }

    /// The same site with the registered atmosphere `name` built from `parameters`.
    pub fn with_atmosphere_named(mut self, name: &str, parameters: serde_json::Value) -> Result<Self> {
        self.atmosphere = match build_model(ModelKind::Atmosphere, name, parameters.clone())? {
            AnyModel::Atmosphere(model) => model,
            other => return Err(wrong_kind(other.kind(), "atmosphere", name)),
        };
        self.atmosphere_description = describe_named(name, &parameters);
        self.air_replaced();
        Ok(self)
    }

    /// The same site in the day's air of a weather profile: its atmosphere, and its wind in place
    /// of the site's (a sounding's, a reanalysis's or a forecast's, read by `hpr-formats`).
    pub fn with_profile(mut self, profile: ProfileAtmosphere) -> Self {
        self.atmosphere_description = format!("profile ({})", profile.describe());
        self.wind_description = format!("profile ({} levels of the same file)", profile.levels().len());
        self.wind = Arc::new(profile.wind());
        self.atmosphere = Arc::new(profile);
        self.ensemble = None;
        self
    }

    /// The same site holding an ensemble's `members` (a forecast's or a reanalysis's, each a
    /// profile, at least two) for a Monte Carlo run to draw one from per flight. Until a member
    /// is drawn or chosen ([`Environment::with_ensemble_member`]) the air is the first member's,
    /// and a single flight refuses the environment. A wind or an atmosphere given afterwards
    /// replaces the members' own (each member then brings only the other).
    pub fn with_ensemble(self, members: Vec<ProfileAtmosphere>) -> Result<Self> {
        if members.len() < 2 {
            return Err(HprError::invalid(format!("an ensemble needs at least two members, got {}", members.len())));
        }
        let mut environment = self.with_profile(members[0].clone());
        environment.atmosphere_description =
            format!("an ensemble of {} members, one drawn per flight ({})", members.len(), members[0].describe());
        environment.wind_description = "each ensemble member's own".into();
        environment.ensemble = Some(Ensemble { members: Arc::new(members), air: true, wind: true });
        Ok(environment)
    }

    /// The ensemble's members, when the environment holds several to draw from.
    pub fn ensemble(&self) -> Option<&[ProfileAtmosphere]> {
        self.ensemble.as_ref().map(|ensemble| ensemble.members.as_slice())
    }

    /// The same site in member `member` of its ensemble alone: the member's air and wind, less
    /// whichever was replaced after the ensemble was given.
    pub fn with_ensemble_member(mut self, member: usize) -> Result<Self> {
        let ensemble = self
            .ensemble
            .take()
            .ok_or_else(|| HprError::invalid("the environment holds no ensemble to choose a member of"))?;
        let count = ensemble.members.len();
        let profile = ensemble.members.get(member).ok_or_else(|| {
            HprError::invalid(format!(
                "ensemble member {member} asked for, but the ensemble holds {count} (0 to {})",
                count - 1
            ))
        })?;
        if ensemble.wind {
            self.wind = Arc::new(profile.wind());
            self.wind_description = format!("profile ({} levels of the same file)", profile.levels().len());
        }
        if ensemble.air {
            self.atmosphere_description = format!("profile ({})", profile.describe());
            self.atmosphere = Arc::new(profile.clone());
        }
        Ok(self)
    }

    /// Forgets that the wind is the ensemble's: a wind given after it replaces every member's.
    fn wind_replaced(&mut self) {
        if let Some(ensemble) = &mut self.ensemble {
            ensemble.wind = false;
        }
        self.drop_spent_ensemble();
    }

    /// Forgets that the air is the ensemble's: an atmosphere given after it replaces every member's.
    fn air_replaced(&mut self) {
        if let Some(ensemble) = &mut self.ensemble {
            ensemble.air = false;
        }
        self.drop_spent_ensemble();
    }

    fn drop_spent_ensemble(&mut self) {
        if self.ensemble.as_ref().is_some_and(|ensemble| !ensemble.air && !ensemble.wind) {
            self.ensemble = None;
        }
    }

    /// The same site with a gravity model given as a value.
    pub fn with_gravity_model(mut self, gravity: Arc<dyn Gravity>) -> Self {
        self.gravity = gravity;
        self.gravity_name = "a model given by value".into();
        self
    }

    /// The same site with an atmosphere given as a value.
    pub fn with_atmosphere_model(mut self, atmosphere: Arc<dyn Atmosphere>) -> Self {
        self.atmosphere = atmosphere;
        self.atmosphere_description = "a model given by value".into();
        self.air_replaced();
        self
    }

    /// The launch site.
    pub fn site(&self) -> Site {
        self.site
    }

    /// The atmosphere.
    pub fn atmosphere(&self) -> &Arc<dyn Atmosphere> {
        &self.atmosphere
    }

    /// The wind.
    pub fn wind(&self) -> &Arc<dyn Wind> {
        &self.wind
    }

    /// The gravity model.
    pub fn gravity(&self) -> &Arc<dyn Gravity> {
        &self.gravity
    }

    /// The gravity model's name, or a note that it was given as a value.
    pub fn gravity_name(&self) -> &str {
        &self.gravity_name
    }

    /// The wind in words (`5 m/s from 270°`, `calm`).
    pub fn wind_description(&self) -> &str {
        &self.wind_description
    }

    /// The atmosphere in words (`ussa1976`, or a profile's file, time, site and levels).
    pub fn atmosphere_description(&self) -> &str {
        &self.atmosphere_description
    }
}

/// The registered names of `kind`, sorted.
fn model_names(kind: ModelKind) -> Vec<&'static str> {
    hpr_models::link();
    registry().into_iter().filter(|d| d.kind == kind).map(|d| d.name).collect()
}

/// `name`, with its parameters when it has any (`power_law {"reference_speed_m_s":4,...}`).
fn describe_named(name: &str, parameters: &serde_json::Value) -> String {
    match parameters.as_object() {
        Some(fields) if !fields.is_empty() => format!("{name} {parameters}"),
        _ => name.to_string(),
    }
}

fn wrong_kind(kind: ModelKind, wanted: &str, name: &str) -> HprError {
    HprError::Model(format!("the registry gave a {kind} model for the {wanted} `{name}`"))
}

/// The environment as JSON: the site, each model by its registry name with its parameters, and
/// the words that name the gravity and the wind.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EnvironmentJson {
    site: Site,
    atmosphere: Arc<dyn Atmosphere>,
    wind: Arc<dyn Wind>,
    gravity: Arc<dyn Gravity>,
    gravity_name: String,
    wind_description: String,
    /// Absent from the JSON of an environment written before the words were kept.
    #[serde(default = "atmosphere_read_from_json")]
    atmosphere_description: String,
    /// An ensemble's members; absent for an environment of one air.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ensemble: Option<Ensemble>,
}

fn atmosphere_read_from_json() -> String {
    "an atmosphere read from JSON".into()
}

impl Environment {
    /// The environment as JSON text, every model with its parameters (a model that can't be
    /// written, such as a Python function's adapter, is refused with why).
    pub fn to_json(&self) -> Result<String> {
        let json = EnvironmentJson {
            site: self.site,
            atmosphere: Arc::clone(&self.atmosphere),
            wind: Arc::clone(&self.wind),
            gravity: Arc::clone(&self.gravity),
            gravity_name: self.gravity_name.clone(),
            wind_description: self.wind_description.clone(),
            atmosphere_description: self.atmosphere_description.clone(),
            ensemble: self.ensemble.clone(),
        };
        serde_json::to_string(&json)
            .map_err(|error| HprError::Model(format!("an environment would not serialize: {error}")))
    }

    /// The environment [`Environment::to_json`] wrote, its models rebuilt from the registry.
    pub fn from_json(text: &str) -> Result<Self> {
        hpr_models::link();
        let json: EnvironmentJson = serde_json::from_str(text).map_err(|error| HprError::Parse {
            file: "<environment json>".into(),
            line: error.line(),
            message: error.to_string(),
        })?;
        let site = checked_site(json.site.latitude_deg, json.site.longitude_deg, json.site.elevation_m)?;
        Ok(Self {
            site,
            atmosphere: json.atmosphere,
            wind: json.wind,
            gravity: json.gravity,
            gravity_name: json.gravity_name,
            wind_description: json.wind_description,
            atmosphere_description: json.atmosphere_description,
            ensemble: json.ensemble,
        })
    }
}

fn checked_site(latitude_deg: f64, longitude_deg: f64, elevation_m: f64) -> Result<Site> {
    if !(latitude_deg.is_finite() && (-90.0..=90.0).contains(&latitude_deg)) {
        return Err(HprError::invalid(format!(
            "the latitude must be from -90 to 90 degrees, got {} deg",
            hpr_api::readable_number(latitude_deg)
        )));
    }
    if !(longitude_deg.is_finite() && (-180.0..=360.0).contains(&longitude_deg)) {
        return Err(HprError::invalid(format!(
            "the longitude must be from -180 to 360 degrees, got {} deg",
            hpr_api::readable_number(longitude_deg)
        )));
    }
    if !(elevation_m.is_finite() && (-500.0..=9000.0).contains(&elevation_m)) {
        return Err(HprError::invalid(format!(
            "the elevation must be from -500 to 9000 m, got {} m",
            hpr_api::readable_number(elevation_m)
        )));
    }
    Ok(Site { latitude_deg, longitude_deg, elevation_m })
}

fn atmosphere_named(name: &str) -> Result<Arc<dyn Atmosphere>> {
    match build_model(ModelKind::Atmosphere, name, json!({}))? {
        AnyModel::Atmosphere(model) => Ok(model),
        other => {
            Err(HprError::Model(format!("the registry gave a {} model for the atmosphere `{name}`", other.kind())))
        }
    }
}

fn gravity_named(name: &str) -> Result<Arc<dyn Gravity>> {
    match build_model(ModelKind::Gravity, name, json!({}))? {
        AnyModel::Gravity(model) => Ok(model),
        other => Err(HprError::Model(format!("the registry gave a {} model for the gravity `{name}`", other.kind()))),
    }
}

/// Checks that `value` is a compass direction in degrees, -360 to 360 (a turn either way), naming
/// it otherwise: past that it is no direction anyone meant, and its printed form would be as long
/// as the number.
pub fn require_direction(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value.abs() <= 360.0 {
        Ok(value)
    } else {
        Err(HprError::invalid(format!(
            "{name} must be from -360 to 360 degrees, got {} deg",
            hpr_api::readable_number(value)
        )))
    }
}

fn constant_wind(speed_m_s: f64, from_deg: f64) -> Result<Arc<dyn Wind>> {
    match build_model(ModelKind::Wind, "constant", json!({ "speed_m_s": speed_m_s, "from_deg": from_deg }))? {
        AnyModel::Wind(model) => Ok(model),
        other => Err(HprError::Model(format!("the registry gave a {} model for the wind `constant`", other.kind()))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_site_out_of_range_is_refused_with_its_value() {
        let error = checked_site(91.0, 0.0, 0.0).unwrap_err();
        assert_eq!(error.to_string(), "the latitude must be from -90 to 90 degrees, got 91 deg");
        let error = checked_site(0.0, f64::NAN, 0.0).unwrap_err();
        assert_eq!(error.to_string(), "the longitude must be from -180 to 360 degrees, got NaN deg");
    }
}
