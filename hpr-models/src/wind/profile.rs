//! The wind of one day's profile, its east and north components at levels, `profile`.

use hpr_api::{require_finite, HprError, Parameter, Result, Vector3, Wind, WindContext};
use serde::{Deserialize, Serialize};

use crate::atmosphere::ProfileLevel;
use crate::bracket::{bracket, Bracket};

/// One level of a [`ProfileWind`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileWindLevel {
    /// Geometric height above sea level, m.
    pub height_m: f64,
    /// The air's velocity toward the east, m/s.
    pub east_m_s: f64,
    /// The air's velocity toward the north, m/s.
    pub north_m_s: f64,
}

/// The wind of a sounding, reanalysis or forecast profile: the air's east and north velocity at
/// levels of geometric height above sea level, as the weather file gives them (ERA5's `u` and
/// `v`), interpolated linearly in height between levels and held at the end levels' values
/// beyond them. It is the wind half of a [`crate::atmosphere::ProfileAtmosphere`], made with
/// [`crate::atmosphere::ProfileAtmosphere::wind`], so air and wind come from one file but plug in
/// as the two models they are.
///
/// Source: linear interpolation of the file's components in height, as the book's Weather chapter
/// (`docs/src/weather.md`) describes; the components rather than speed and direction, so a
/// wind that turns through 180° between levels passes through calm. Range: any height. Units: m,
/// m/s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ProfileWindConfig", into = "ProfileWindConfig")]
pub struct ProfileWind {
    levels: Vec<ProfileWindLevel>,
    heights_m: Vec<f64>,
}

/// The serde form of a [`ProfileWind`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileWindConfig {
    /// The levels, heights above sea level strictly increasing, at least one.
    pub levels: Vec<ProfileWindLevel>,
}

hpr_api::register_model! {
    Wind, ProfileWind,
    name: "profile",
    summary: "the day's wind at levels (east and north components), linear in height, held beyond the ends",
    source: "a sounding's, reanalysis's or forecast's u and v, interpolated linearly in height",
    parameters: [
        Parameter { name: "levels", unit: "-", default: None, summary: "rows of {height_m, east_m_s, north_m_s}, heights above sea level increasing" },
    ],
    example: ProfileWind::new(vec![
        ProfileWindLevel { height_m: 100.0, east_m_s: 2.0, north_m_s: -1.0 },
        ProfileWindLevel { height_m: 1_500.0, east_m_s: 6.0, north_m_s: 0.5 },
        ProfileWindLevel { height_m: 5_600.0, east_m_s: 15.0, north_m_s: 3.0 },
    ])
    .expect("the example wind is valid"),
}

impl ProfileWind {
    /// The wind of `levels` (at least one, heights strictly increasing).
    pub fn new(levels: Vec<ProfileWindLevel>) -> Result<Self> {
        Self::try_from(ProfileWindConfig { levels })
    }

    /// The wind of an atmosphere's levels (already checked by the atmosphere).
    pub(crate) fn from_levels(levels: &[ProfileLevel]) -> Self {
        let levels: Vec<_> = levels
            .iter()
            .map(|level| ProfileWindLevel {
                height_m: level.height_m,
                east_m_s: level.wind_east_m_s,
                north_m_s: level.wind_north_m_s,
            })
            .collect();
        Self { heights_m: levels.iter().map(|level| level.height_m).collect(), levels }
    }

    /// The levels, as given.
    pub fn levels(&self) -> &[ProfileWindLevel] {
        &self.levels
    }

    /// The air's velocity at `height_m` above sea level, m/s east-north-up.
    pub fn velocity_at_enu_m_s(&self, height_m: f64) -> Vector3 {
        let at = |level: &ProfileWindLevel| Vector3::new(level.east_m_s, level.north_m_s, 0.0);
        match bracket(&self.heights_m, height_m) {
            Bracket::First => at(&self.levels[0]),
            Bracket::Last => at(&self.levels[self.levels.len() - 1]),
            Bracket::Inside(row) => {
                let (lower, upper) = (&self.levels[row], &self.levels[row + 1]);
                let fraction = (height_m - lower.height_m) / (upper.height_m - lower.height_m);
                at(lower) * (1.0 - fraction) + at(upper) * fraction
            }
        }
    }
}

impl TryFrom<ProfileWindConfig> for ProfileWind {
    type Error = HprError;

    fn try_from(config: ProfileWindConfig) -> Result<Self> {
        if config.levels.is_empty() {
            return Err(HprError::invalid("the profile wind needs at least one level, got none"));
        }
        for (index, level) in config.levels.iter().enumerate() {
            let name = |field: &str| format!("the profile wind's level {index}'s {field}");
            require_finite(&name("height_m"), level.height_m, "m")?;
            require_finite(&name("east_m_s"), level.east_m_s, "m/s")?;
            require_finite(&name("north_m_s"), level.north_m_s, "m/s")?;
            if index > 0 && level.height_m <= config.levels[index - 1].height_m {
                return Err(HprError::invalid(format!(
                    "the profile wind's heights must increase from level to level, got {} m after {} m at level {index}",
                    level.height_m,
                    config.levels[index - 1].height_m
                )));
            }
        }
        Ok(Self { heights_m: config.levels.iter().map(|level| level.height_m).collect(), levels: config.levels })
    }
}

impl From<ProfileWind> for ProfileWindConfig {
    fn from(model: ProfileWind) -> Self {
        Self { levels: model.levels }
    }
}

#[typetag::serde(name = "profile")]
impl Wind for ProfileWind {
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
        if !context.height_m.is_finite() {
            return Err(HprError::Model(format!("the profile wind needs a finite height, got {} m", context.height_m)));
        }
        Ok(self.velocity_at_enu_m_s(context.height_m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn level(height_m: f64, east_m_s: f64, north_m_s: f64) -> ProfileWindLevel {
        ProfileWindLevel { height_m, east_m_s, north_m_s }
    }

    #[test]
    fn components_are_linear_in_height_and_held_beyond_the_ends() {
        let wind = ProfileWind::new(vec![level(100.0, 4.0, 0.0), level(1_100.0, -4.0, 2.0)]).unwrap();
        let ask = |height_m: f64| {
            wind.velocity_enu_m_s(&WindContext { time_s: 3.0, height_m, ground_elevation_m: 50.0 }).unwrap()
        };
        // Half way the west wind has turned through calm: the components' mean.
        assert_eq!(ask(600.0), Vector3::new(0.0, 1.0, 0.0));
        assert_eq!(ask(350.0), Vector3::new(2.0, 0.5, 0.0));
        assert_eq!(ask(0.0), Vector3::new(4.0, 0.0, 0.0));
        assert_eq!(ask(9_000.0), Vector3::new(-4.0, 2.0, 0.0));
        assert!(wind
            .velocity_enu_m_s(&WindContext { time_s: 0.0, height_m: f64::NAN, ground_elevation_m: 0.0 })
            .is_err());
    }

    #[test]
    fn bad_levels_are_refused() {
        let message = |levels: Vec<ProfileWindLevel>| ProfileWind::new(levels).unwrap_err().to_string();
        assert_eq!(message(vec![]), "the profile wind needs at least one level, got none");
        assert_eq!(
            message(vec![level(5.0, 0.0, 0.0), level(5.0, 1.0, 0.0)]),
            "the profile wind's heights must increase from level to level, got 5 m after 5 m at level 1"
        );
        assert_eq!(
            message(vec![level(5.0, f64::NAN, 0.0)]),
            "the profile wind's level 0's east_m_s must be a finite number, got NaN m/s"
        );
    }
}
