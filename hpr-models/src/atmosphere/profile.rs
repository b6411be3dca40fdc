//! The air of one day, given at levels (a sounding, a reanalysis or a forecast), `profile`.

use hpr_api::{require_finite, AirState, Atmosphere, AtmosphereContext, HprError, Parameter, Result};
use serde::{Deserialize, Serialize};

use super::Ussa1976;
use crate::bracket::{bracket, Bracket};
use crate::wind::ProfileWind;

/// One level of a [`ProfileAtmosphere`]: the air measured or forecast at one height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileLevel {
    /// Geometric height above sea level, m.
    pub height_m: f64,
    /// Static pressure, Pa.
    pub pressure_pa: f64,
    /// Temperature, K.
    pub temperature_k: f64,
    /// The air's velocity toward the east, m/s (a wind from the west is positive).
    pub wind_east_m_s: f64,
    /// The air's velocity toward the north, m/s (a wind from the south is positive).
    pub wind_north_m_s: f64,
    /// Specific humidity, kg of water vapour per kg of moist air, when the source gives it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub specific_humidity: Option<f64>,
}

/// The air of one day from a table of levels, each with its height, pressure, temperature and
/// wind, optionally its humidity: a radiosonde sounding, a reanalysis (ERA5) or a forecast
/// (GFS) at one place and time. Its wind is [`ProfileAtmosphere::wind`], a wind model of its own.
///
/// Between levels (the rules of the book's Weather chapter, `docs/src/weather.md`):
/// - pressure is interpolated log-linearly in height, which is the hypsometric equation for a
///   layer at its mean virtual temperature (Wallace & Hobbs, *Atmospheric Science*, 2nd ed.,
///   2006, eq. 3.29): hydrostatic between the levels and exact at both;
/// - temperature, specific humidity and wind linearly in height;
/// - density from the gas law on the virtual temperature, ρ = p/(R_d·T_v) with
///   T_v = T·(1 + q·(1/ε − 1)), ε = 0.621 98 (Wallace & Hobbs eq. 3.60; dry air T_v = T);
///   R_d = R*/M₀ = 287.053 07 J/(kg·K) and the speed of sound a = √(γ·R_d·T) and the viscosity
///   by Sutherland's law on T with the 1976 standard's constants (U.S. Standard Atmosphere,
///   1976, eqs. 42, 50, 51).
///
/// Beyond the levels the air blends into the U.S. Standard Atmosphere 1976: above the top level
/// at height z_t, the temperature is the standard's plus the top's difference from it,
/// T = T₇₆(z) + (T_t − T₇₆(z_t))·w, and the logarithm of pressure likewise,
/// ln p = ln p₇₆(z) + (ln p_t − ln p₇₆(z_t))·w, with w = exp(−(z − z_t)/[`BLEND_SCALE_M`]) and
/// the humidity q_t·w; below the lowest level the same with the distance below it. So the air is
/// continuous at the ends and within a percent of the standard's departure from it within a few
/// scale lengths, where a rocket past a reanalysis's top (1 hPa, 48 km) has no air to speak of.
///
/// Range: every height the 1976 standard answers (−5 km up). Units: m, Pa, K, kg/kg, m/s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ProfileConfig", into = "ProfileConfig")]
pub struct ProfileAtmosphere {
    source: String,
    levels: Vec<ProfileLevel>,
    heights_m: Vec<f64>,
    /// ln p at each level, worked out once so a call takes one exponential.
    log_pressures: Vec<f64>,
    /// The ends' departures from the standard: (ΔT, Δln p) at the lowest and the top level.
    below: (f64, f64),
    above: (f64, f64),
}

/// The distance over which the air beyond a profile's ends relaxes into the 1976 standard, m:
/// about one pressure scale height, long enough that the air's slope barely jumps at the end.
pub const BLEND_SCALE_M: f64 = 5_000.0;

/// The effective Earth radius of the 1976 standard between geometric and geopotential height, m.
const EARTH_RADIUS_M: f64 = 6_356_766.0;

/// The geometric height, m, of a geopotential height `geopotential_height_m` (geopotential over
/// g₀, as reanalyses and forecasts give their levels): Z = r₀·H/(r₀ − H), the inverse of the U.S.
/// Standard Atmosphere 1976's eq. 18 with its r₀ = 6 356 766 m. At 3 km the two differ by 1.4 m,
/// at 20 km by 63 m.
pub fn geometric_height_m(geopotential_height_m: f64) -> f64 {
    EARTH_RADIUS_M * geopotential_height_m / (EARTH_RADIUS_M - geopotential_height_m)
}

/// The geopotential height, m, of a geometric height `height_m`: H = r₀·Z/(r₀ + Z), the U.S.
/// Standard Atmosphere 1976's eq. 18, the inverse of [`geometric_height_m`].
pub fn geopotential_height_m(height_m: f64) -> f64 {
    EARTH_RADIUS_M * height_m / (EARTH_RADIUS_M + height_m)
}

/// R*/M₀ of the 1976 standard: the gas constant of dry air, J/(kg·K).
pub(super) const DRY_AIR_GAS_CONSTANT_J_KG_K: f64 = 8.31432 / 0.028_964_4;
/// The ratio of water vapour's molar mass to dry air's, 18.015/28.9644.
const VAPOUR_MOLAR_MASS_RATIO: f64 = 0.621_98;
/// Ratio of specific heats of air.
const HEAT_CAPACITY_RATIO: f64 = 1.40;
/// Sutherland's β, kg/(s·m·K^½), and S, K, as the 1976 standard adopted them.
const SUTHERLAND_BETA: f64 = 1.458e-6;
const SUTHERLAND_S_K: f64 = 110.4;

/// The serde form of a [`ProfileAtmosphere`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileConfig {
    /// Where the levels come from, in words (a file, a time, a site); empty when not said.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub source: String,
    /// The levels, heights strictly increasing, at least two.
    pub levels: Vec<ProfileLevel>,
}

hpr_api::register_model! {
    Atmosphere, ProfileAtmosphere,
    name: "profile",
    summary: "the day's air at levels (sounding, reanalysis, forecast): log-linear pressure, linear temperature, blended into ussa1976 beyond",
    source: "Wallace & Hobbs, Atmospheric Science, 2nd ed. (2006), eqs. 3.29 and 3.60; U.S. Standard Atmosphere, 1976, eqs. 42, 50, 51",
    parameters: [
        Parameter { name: "source", unit: "-", default: Some("\"\""), summary: "where the levels come from, in words" },
        Parameter { name: "levels", unit: "-", default: None, summary: "rows of {height_m, pressure_pa, temperature_k, wind_east_m_s, wind_north_m_s, specific_humidity?}, heights increasing" },
    ],
    example: ProfileAtmosphere::new("an example day", vec![
        ProfileLevel { height_m: 100.0, pressure_pa: 100_000.0, temperature_k: 285.0, wind_east_m_s: 2.0, wind_north_m_s: -1.0, specific_humidity: Some(0.006) },
        ProfileLevel { height_m: 1_500.0, pressure_pa: 85_000.0, temperature_k: 277.0, wind_east_m_s: 6.0, wind_north_m_s: 0.5, specific_humidity: Some(0.004) },
        ProfileLevel { height_m: 5_600.0, pressure_pa: 50_000.0, temperature_k: 252.0, wind_east_m_s: 15.0, wind_north_m_s: 3.0, specific_humidity: None },
    ])
    .expect("the example profile is valid"),
}

impl ProfileAtmosphere {
    /// The profile of `levels` (at least two, heights strictly increasing, pressures falling),
    /// with `source` saying where they come from.
    pub fn new(source: impl Into<String>, levels: Vec<ProfileLevel>) -> Result<Self> {
        Self::try_from(ProfileConfig { source: source.into(), levels })
    }

    /// The profile's wind: the levels' east and north velocities as a wind model of its own.
    pub fn wind(&self) -> ProfileWind {
        ProfileWind::from_levels(&self.levels)
    }

    /// The levels, as given.
    pub fn levels(&self) -> &[ProfileLevel] {
        &self.levels
    }

    /// Where the levels come from, in words.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// One line on the profile: its source, how many levels and the heights they span.
    pub fn describe(&self) -> String {
        let (lowest, top) = (self.heights_m[0], self.heights_m[self.heights_m.len() - 1]);
        let what = if self.source.is_empty() { "a profile".to_string() } else { self.source.clone() };
        format!("{what}: {} levels from {lowest:.0} m to {top:.0} m, ussa1976 beyond", self.levels.len())
    }

    /// The air at geometric height `height_m` above sea level.
    pub fn air_at(&self, height_m: f64) -> Result<AirState> {
        if !height_m.is_finite() {
            return Err(HprError::Model(format!("the profile atmosphere needs a finite height, got {height_m} m")));
        }
        let (temperature_k, pressure_pa, specific_humidity) = match bracket(&self.heights_m, height_m) {
            Bracket::Inside(row) => {
                let (z0, z1) = (self.heights_m[row], self.heights_m[row + 1]);
                let fraction = (height_m - z0) / (z1 - z0);
                let (lower, upper) = (&self.levels[row], &self.levels[row + 1]);
                let linear = |a: f64, b: f64| a + (b - a) * fraction;
                let log_pressure = linear(self.log_pressures[row], self.log_pressures[row + 1]);
                let humidity = match (lower.specific_humidity, upper.specific_humidity) {
                    (Some(a), Some(b)) => linear(a, b),
                    _ => 0.0,
                };
                (linear(lower.temperature_k, upper.temperature_k), log_pressure.exp(), humidity)
            }
            Bracket::First => {
                let level = &self.levels[0];
                self.blended(height_m, self.heights_m[0] - height_m, self.below, level)?
            }
            Bracket::Last => {
                let level = &self.levels[self.levels.len() - 1];
                self.blended(height_m, height_m - self.heights_m[self.heights_m.len() - 1], self.above, level)?
            }
        };
        Ok(moist_air(temperature_k, pressure_pa, specific_humidity))
    }

    /// Temperature, pressure and humidity `distance_m` beyond the end `level`, whose departures
    /// from the standard are `departure` (ΔT, Δln p).
    fn blended(
        &self,
        height_m: f64,
        distance_m: f64,
        departure: (f64, f64),
        level: &ProfileLevel,
    ) -> Result<(f64, f64, f64)> {
        let standard = Ussa1976::air_at(height_m)?;
        let weight = (-distance_m / BLEND_SCALE_M).exp();
        let temperature_k = standard.temperature_k + departure.0 * weight;
        let pressure_pa = (standard.pressure_pa.ln() + departure.1 * weight).exp();
        Ok((temperature_k, pressure_pa, level.specific_humidity.unwrap_or(0.0) * weight))
    }
}

/// Dry air of temperature `temperature_k` and pressure `pressure_pa`: density by the gas law,
/// sound speed as √(γRT), viscosity by Sutherland's law, with the 1976 standard's constants (its
/// eqs. 42, 50 and 51), as the profile's levels are completed.
pub fn dry_air(temperature_k: f64, pressure_pa: f64) -> AirState {
    moist_air(temperature_k, pressure_pa, 0.0)
}

/// The air of temperature `temperature_k`, pressure `pressure_pa` and specific humidity
/// `specific_humidity`: density on the virtual temperature, sound speed and viscosity on T.
fn moist_air(temperature_k: f64, pressure_pa: f64, specific_humidity: f64) -> AirState {
    let virtual_temperature_k = temperature_k * (1.0 + specific_humidity * (1.0 / VAPOUR_MOLAR_MASS_RATIO - 1.0));
    AirState {
        temperature_k,
        pressure_pa,
        density_kg_m3: pressure_pa / (DRY_AIR_GAS_CONSTANT_J_KG_K * virtual_temperature_k),
        speed_of_sound_m_s: (HEAT_CAPACITY_RATIO * DRY_AIR_GAS_CONSTANT_J_KG_K * temperature_k).sqrt(),
        viscosity_pa_s: SUTHERLAND_BETA * temperature_k * temperature_k.sqrt() / (temperature_k + SUTHERLAND_S_K),
    }
}

impl TryFrom<ProfileConfig> for ProfileAtmosphere {
    type Error = HprError;

    fn try_from(config: ProfileConfig) -> Result<Self> {
        let levels = config.levels;
        if levels.len() < 2 {
            return Err(HprError::invalid(format!(
                "the profile atmosphere needs at least two levels, got {}",
                levels.len()
            )));
        }
        for (index, level) in levels.iter().enumerate() {
            let name = |field: &str| format!("the profile atmosphere's level {index}'s {field}");
            require_finite(&name("height_m"), level.height_m, "m")?;
            hpr_api::require_positive(&name("pressure_pa"), level.pressure_pa, "Pa")?;
            hpr_api::require_positive(&name("temperature_k"), level.temperature_k, "K")?;
            require_finite(&name("wind_east_m_s"), level.wind_east_m_s, "m/s")?;
            require_finite(&name("wind_north_m_s"), level.wind_north_m_s, "m/s")?;
            if let Some(humidity) = level.specific_humidity {
                if !(humidity.is_finite() && (0.0..1.0).contains(&humidity)) {
                    return Err(HprError::invalid(format!(
                        "{} must be from 0 to 1 kg/kg, got {humidity}",
                        name("specific_humidity")
                    )));
                }
            }
            if let Some(previous) = index.checked_sub(1).map(|before| &levels[before]) {
                if level.height_m <= previous.height_m {
                    return Err(HprError::invalid(format!(
                        "the profile atmosphere's heights must increase from level to level, got {} m after {} m at level {index}",
                        level.height_m, previous.height_m
                    )));
                }
                if level.pressure_pa >= previous.pressure_pa {
                    return Err(HprError::invalid(format!(
                        "the profile atmosphere's pressure must fall as the height rises, got {} Pa at {} m above {} Pa at {} m (level {index})",
                        level.pressure_pa, level.height_m, previous.pressure_pa, previous.height_m
                    )));
                }
            }
        }
        let departure = |level: &ProfileLevel| -> Result<(f64, f64)> {
            let standard = Ussa1976::air_at(level.height_m)?;
            Ok((level.temperature_k - standard.temperature_k, level.pressure_pa.ln() - standard.pressure_pa.ln()))
        };
        let below = departure(&levels[0])?;
        let above = departure(&levels[levels.len() - 1])?;
        Ok(Self {
            source: config.source,
            heights_m: levels.iter().map(|level| level.height_m).collect(),
            log_pressures: levels.iter().map(|level| level.pressure_pa.ln()).collect(),
            levels,
            below,
            above,
        })
    }
}

impl From<ProfileAtmosphere> for ProfileConfig {
    fn from(model: ProfileAtmosphere) -> Self {
        Self { source: model.source, levels: model.levels }
    }
}

#[typetag::serde(name = "profile")]
impl Atmosphere for ProfileAtmosphere {
    fn air(&self, context: &AtmosphereContext) -> Result<AirState> {
        self.air_at(context.height_m)
    }

    /// No: temperature and wind are linear between levels a few hundred metres apart, so the
    /// air's slope kinks at every level, which an interpolation across tens of metres would
    /// blur; asked exactly, a call is one search of the levels and one exponential.
    fn may_be_interpolated(&self) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn level(height_m: f64, pressure_pa: f64, temperature_k: f64) -> ProfileLevel {
        ProfileLevel {
            height_m,
            pressure_pa,
            temperature_k,
            wind_east_m_s: 0.0,
            wind_north_m_s: 0.0,
            specific_humidity: None,
        }
    }

    fn two_levels() -> ProfileAtmosphere {
        ProfileAtmosphere::new("test", vec![level(0.0, 100_000.0, 290.0), level(1_000.0, 88_000.0, 284.0)]).unwrap()
    }

    #[test]
    fn pressure_is_log_linear_and_temperature_linear_between_levels() {
        let profile = two_levels();
        let middle = profile.air_at(500.0).unwrap();
        // The geometric mean of the two pressures, the arithmetic mean of the temperatures.
        assert!((middle.pressure_pa - (100_000.0_f64 * 88_000.0).sqrt()).abs() < 1e-9, "{middle:?}");
        assert!((middle.temperature_k - 287.0).abs() < 1e-12);
        let quarter = profile.air_at(250.0).unwrap();
        let expected_pa = 100_000.0 * (88_000.0_f64 / 100_000.0).powf(0.25);
        assert!((quarter.pressure_pa / expected_pa - 1.0).abs() < 1e-14, "{quarter:?}");
        // At a level, the level itself.
        let top = profile.air_at(1_000.0).unwrap();
        assert!((top.pressure_pa - 88_000.0).abs() < 1e-9 && (top.temperature_k - 284.0).abs() < 1e-12);
    }

    #[test]
    fn density_follows_the_gas_law_and_humidity_thins_the_air() {
        let dry = two_levels().air_at(0.0).unwrap();
        assert!((dry.density_kg_m3 * 287.053_07 * 290.0 / 100_000.0 - 1.0).abs() < 1e-8, "{dry:?}");
        // Sound speed √(γ R T) and Sutherland's viscosity on T, the standard's constants: its
        // sea-level values at 288.15 K.
        let standard = moist_air(288.15, 101_325.0, 0.0);
        let sea_level = AirState::sea_level_standard();
        assert!((standard.speed_of_sound_m_s - sea_level.speed_of_sound_m_s).abs() < 1e-3);
        assert!((standard.viscosity_pa_s / sea_level.viscosity_pa_s - 1.0).abs() < 1e-4);
        assert!((standard.density_kg_m3 - sea_level.density_kg_m3).abs() < 1e-5);
        // 10 g/kg of vapour: T_v = T·(1 + 0.01·0.6078) so the air is 0.604% thinner.
        let moist = moist_air(290.0, 100_000.0, 0.01);
        let ratio = moist.density_kg_m3 / dry.density_kg_m3;
        assert!((ratio - 1.0 / (1.0 + 0.01 * (1.0 / 0.621_98 - 1.0))).abs() < 1e-12 && (ratio - 0.993_96).abs() < 1e-5);
        assert_eq!(moist.speed_of_sound_m_s, dry.speed_of_sound_m_s);
    }

    #[test]
    fn beyond_the_levels_the_air_blends_continuously_into_the_standard() {
        let profile = two_levels();
        for (end_m, outward_m) in [(1_000.0, 1.0), (0.0, -1.0)] {
            let at_end = profile.air_at(end_m).unwrap();
            let just_past = profile.air_at(end_m + outward_m * 1e-6).unwrap();
            assert!((just_past.pressure_pa / at_end.pressure_pa - 1.0).abs() < 1e-9, "{end_m}");
            assert!((just_past.temperature_k - at_end.temperature_k).abs() < 1e-8, "{end_m}");
        }
        // Far above, the standard's own air; one scale length above, e^-1 of the departure.
        let far = profile.air_at(60_000.0).unwrap();
        let standard = Ussa1976::air_at(60_000.0).unwrap();
        assert!(
            (far.temperature_k - standard.temperature_k).abs() < 1e-3
                && (far.pressure_pa / standard.pressure_pa - 1.0).abs() < 1e-5
        );
        let top_departure_k = 284.0 - Ussa1976::air_at(1_000.0).unwrap().temperature_k;
        let one_scale = profile.air_at(1_000.0 + BLEND_SCALE_M).unwrap();
        let expected_k =
            Ussa1976::air_at(1_000.0 + BLEND_SCALE_M).unwrap().temperature_k + top_departure_k / std::f64::consts::E;
        assert!((one_scale.temperature_k - expected_k).abs() < 1e-9);
        // Below the lowest level, the same blend downward.
        let below = profile.air_at(-200.0).unwrap();
        assert!(below.pressure_pa > 100_000.0 && below.temperature_k > 290.0, "{below:?}");
    }

    #[test]
    fn bad_levels_are_refused_with_what_was_found() {
        let message = |levels: Vec<ProfileLevel>| ProfileAtmosphere::new("", levels).unwrap_err().to_string();
        assert_eq!(message(vec![level(0.0, 1e5, 290.0)]), "the profile atmosphere needs at least two levels, got 1");
        assert_eq!(
            message(vec![level(0.0, 1e5, 290.0), level(0.0, 9e4, 290.0)]),
            "the profile atmosphere's heights must increase from level to level, got 0 m after 0 m at level 1"
        );
        assert_eq!(
            message(vec![level(0.0, 1e5, 290.0), level(10.0, 1e5, 290.0)]),
            "the profile atmosphere's pressure must fall as the height rises, got 100000 Pa at 10 m above 100000 Pa at 0 m (level 1)"
        );
        assert_eq!(
            message(vec![level(0.0, 1e5, -1.0), level(10.0, 9e4, 290.0)]),
            "the profile atmosphere's level 0's temperature_k must be a finite number above zero, got -1 K"
        );
        let mut wet = level(10.0, 9e4, 290.0);
        wet.specific_humidity = Some(1.5);
        assert_eq!(
            message(vec![level(0.0, 1e5, 290.0), wet]),
            "the profile atmosphere's level 1's specific_humidity must be from 0 to 1 kg/kg, got 1.5"
        );
        assert!(two_levels().air_at(f64::NAN).is_err());
    }

    #[test]
    fn geopotential_heights_become_geometric_as_the_standard_says() {
        // The standard's layer bases: 11 000 m′ is 11 019.1 m, 20 000 m′ is 20 063.1 m.
        assert!((geometric_height_m(11_000.0) - 11_019.07).abs() < 0.01);
        assert!((geometric_height_m(20_000.0) - 20_063.12).abs() < 0.01);
        assert_eq!(geometric_height_m(0.0), 0.0);
        // The Weather chapter's figures: 1.4 m at 3 km, 63 m at 20 km.
        assert!((geometric_height_m(3_000.0) - 3_000.0 - 1.4).abs() < 0.05);
        assert!((geometric_height_m(20_000.0) - 20_000.0 - 63.0).abs() < 0.5);
    }

    #[test]
    fn it_round_trips_through_its_json() {
        let profile = two_levels();
        let json = serde_json::to_string(&(Box::new(profile.clone()) as Box<dyn Atmosphere>)).unwrap();
        assert!(json.starts_with(r#"{"model":"profile","source":"test","levels":[{"height_m":0.0"#), "{json}");
        let back: Box<dyn Atmosphere> = serde_json::from_str(&json).unwrap();
        assert_eq!(back.air(&AtmosphereContext { height_m: 321.0 }).unwrap(), profile.air_at(321.0).unwrap());
    }
}
