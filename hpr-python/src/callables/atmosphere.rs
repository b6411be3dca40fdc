//! A Python atmosphere function, `atmosphere(height_m) -> {"temperature_k": ..., "pressure_pa":
//! ...}`, as an `hpr_api::Atmosphere`.

use hpr_api::{AirState, Atmosphere, AtmosphereContext, HprError, Result};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyMapping;

use super::{kept_callable, refuse_serde, type_name, Failure};
use crate::errors::hpr_error;

/// The keys an atmosphere function's answer may hold: the two it must, then the three worked
/// out from them (dry air) where it leaves them out.
const KEYS: [&str; 5] = ["temperature_k", "pressure_pa", "density_kg_m3", "speed_of_sound_m_s", "viscosity_pa_s"];

/// A user's atmosphere function, asked at a geometric height above sea level, m. It answers a
/// mapping (a dict) with the keys `Environment.air` gives: `temperature_k` and `pressure_pa`
/// always; `density_kg_m3`, `speed_of_sound_m_s` and `viscosity_pa_s` where it has them, each
/// left out worked out from the temperature and pressure as dry air's
/// ([`hpr_models::atmosphere::dry_air`]). Every value must be finite and above zero. A flight
/// asks it at every height it passes, never interpolating between answers.
#[derive(Debug)]
pub struct PyAtmosphereFunction {
    function: Py<PyAny>,
    failure: Failure,
}

impl PyAtmosphereFunction {
    /// Wraps `function`, which must be callable; its exceptions go to `failure`.
    pub fn new(function: &Bound<'_, PyAny>, failure: Failure) -> PyResult<Self> {
        Ok(Self {
            function: kept_callable(
                function,
                "atmosphere must be an hpr.Atmosphere or a function atmosphere(height_m) -> dict",
            )?,
            failure,
        })
    }

    /// Calls the function with the GIL held, checking its answer.
    fn call(&self, py: Python<'_>, height_m: f64) -> PyResult<AirState> {
        let answer = self.function.bind(py).call1((height_m,))?;
        let mapping = answer.downcast::<PyMapping>().map_err(|_| {
            let type_name = type_name(&answer);
            PyTypeError::new_err(format!(
                "the atmosphere function must return a dict with temperature_k and pressure_pa, got a {type_name}"
            ))
        })?;
        let mut values = [None; 5];
        for key in mapping.keys()?.iter() {
            let name: String = key
                .extract()
                .map_err(|_| PyTypeError::new_err(format!("the atmosphere function's keys must be text, got {key}")))?;
            let Some(slot) = KEYS.iter().position(|k| *k == name) else {
                return Err(hpr_error(format!(
                    "the atmosphere function returned `{name}`, not one of {}",
                    KEYS.join(", ")
                )));
            };
            let value = mapping.get_item(&key)?;
            let number: f64 = value.extract().map_err(|_| {
                PyTypeError::new_err(format!("the atmosphere function's {name} must be a number, got {value}"))
            })?;
            if !(number.is_finite() && number > 0.0) {
                return Err(hpr_error(format!(
                    "the atmosphere function must return finite numbers above zero, got {name} {number} at height {height_m} m"
                )));
            }
            values[slot] = Some(number);
        }
        let [Some(temperature_k), Some(pressure_pa), density, sound, viscosity] = values else {
            let given: Vec<&str> = KEYS.iter().zip(values).filter(|(_, v)| v.is_some()).map(|(k, _)| *k).collect();
            return Err(hpr_error(format!(
                "the atmosphere function must return temperature_k and pressure_pa, got {} at height {height_m} m",
                if given.is_empty() { "none".to_owned() } else { given.join(", ") }
            )));
        };
        let dry = hpr_models::atmosphere::dry_air(temperature_k, pressure_pa);
        Ok(AirState {
            temperature_k,
            pressure_pa,
            density_kg_m3: density.unwrap_or(dry.density_kg_m3),
            speed_of_sound_m_s: sound.unwrap_or(dry.speed_of_sound_m_s),
            viscosity_pa_s: viscosity.unwrap_or(dry.viscosity_pa_s),
        })
    }
}

refuse_serde!(PyAtmosphereFunction);

#[typetag::serde(name = "python_atmosphere")]
impl Atmosphere for PyAtmosphereFunction {
    fn air(&self, context: &AtmosphereContext) -> Result<AirState> {
        if self.failure.is_set() {
            return Err(HprError::Callback("the atmosphere function raised an exception".to_owned()));
        }
        Python::with_gil(|py| {
            self.call(py, context.height_m).map_err(|error| {
                self.failure.record(error);
                HprError::Callback("the atmosphere function raised an exception".to_owned())
            })
        })
    }
}
