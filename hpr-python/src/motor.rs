//! `hpr.Motor`: a thrust-curve motor from the bundled catalogue or a RASP/RockSim file, with the
//! ejection delay the rocket flies it with.

use std::sync::Arc;

use hpr_api::{require_non_negative, HprError};
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use serde::{Deserialize, Serialize};

use crate::arrays::{read_only_array, ArrayPair};
use crate::errors::IntoPyResult;
use crate::pickling::{read_state, reduce_to, state_json};

/// What a pickled motor holds: its thrust curve and masses, its delay and its catalogue name.
#[derive(Serialize, Deserialize)]
struct MotorState {
    model: ThrustCurveMotor,
    delay_s: Option<f64>,
    catalog_name: Option<String>,
}

/// A rocket motor: its thrust curve and masses, and the ejection delay it is flown with.
///
/// Make one with ``Motor.from_catalog``, ``Motor.from_file``, ``Motor.from_eng``,
/// ``Motor.from_rse`` or ``Motor.from_thrust_curve``, and give it to a rocket with
/// ``Rocket.set_motor``.
#[pyclass(name = "Motor", module = "hpr", frozen)]
#[derive(Debug, Clone)]
pub struct PyMotor {
    model: Arc<ThrustCurveMotor>,
    delay_s: Option<f64>,
    /// The name it was found by in the bundled catalogue, which a design's JSON records.
    catalog_name: Option<String>,
}

impl PyMotor {
    fn new(model: ThrustCurveMotor, delay_s: Option<f64>) -> PyResult<Self> {
        if let Some(delay_s) = delay_s {
            require_non_negative("the ejection delay delay_s", delay_s, "s").py()?;
        }
        Ok(Self { model: Arc::new(model), delay_s, catalog_name: None })
    }

    /// The one motor of a file's motors, or an error naming them all.
    fn only(motors: Vec<ThrustCurveMotor>, file: &str, delay_s: Option<f64>) -> PyResult<Self> {
        let count = motors.len();
        let mut motors = motors.into_iter();
        match (motors.next(), count) {
            (Some(motor), 1) => Self::new(motor, delay_s),
            (None, _) => Err(HprError::invalid(format!("{file} holds no motor"))).py(),
            (Some(first), _) => {
                let names: Vec<String> =
                    std::iter::once(first).chain(motors).map(|motor| motor.spec().designation.clone()).collect();
                Err(HprError::invalid(format!(
                    "{file} holds {count} motors ({}); give a file of one motor",
                    names.join(", ")
                )))
                .py()
            }
        }
    }

    /// The thrust-curve model, shared with the rocket that flies it.
    pub fn model(&self) -> Arc<ThrustCurveMotor> {
        Arc::clone(&self.model)
    }

    /// The ejection delay, s, if one was given.
    pub fn delay(&self) -> Option<f64> {
        self.delay_s
    }

    /// The name it was found by in the catalogue, if it came from there.
    pub fn catalog_name(&self) -> Option<&str> {
        self.catalog_name.as_deref()
    }
}

#[pymethods]
impl PyMotor {
    /// Finds one of the bundled motors.
    ///
    /// Args:
    ///     name: its common name (``"H54"``), full designation (``"168H54-10A"``) or
    ///         manufacturer and name (``"Cesaroni H54"``); any case, spaces and hyphens ignored.
    ///     delay_s: the ejection delay, s, from burnout to the charge firing. Not taken from
    ///         the designation; a parachute opened by the motor (``trigger="motor_delay"``)
    ///         needs one.
    ///
    /// A name that fits several curves of one motor (``"G80"``: AeroTech's files hold two)
    /// takes the curve OpenRocket's examples flew, else a single-motor file's (the lowest
    /// numbered), else the bundle's; ``Motor.catalog_matches(name)`` lists them all, the one
    /// taken first, and a curve's source file (``"AeroTech_G80_3.eng"``) or OpenRocket digest
    /// names it exactly.
    ///
    /// Raises:
    ///     HprError: no bundled motor matches, or several motors do (the message lists them).
    #[staticmethod]
    #[pyo3(signature = (name, delay_s=None))]
    fn from_catalog(name: &str, delay_s: Option<f64>) -> PyResult<Self> {
        let mut motor = Self::new(hpr_formats::catalog::find_motor(name).py()?, delay_s)?;
        motor.catalog_name = Some(name.to_owned());
        Ok(motor)
    }

    /// Every bundled curve a name fits, the one ``from_catalog`` takes first: each a
    /// dictionary of ``manufacturer``, ``designation``, ``total_impulse_ns`` (N·s),
    /// ``burn_time_s`` (s), ``sources`` (its files, any of which names it exactly) and
    /// ``openrocket_digest`` (which names it too).
    ///
    /// Args:
    ///     name: as ``from_catalog`` takes it.
    ///
    /// Raises:
    ///     HprError: no bundled motor matches.
    #[staticmethod]
    fn catalog_matches(py: Python<'_>, name: &str) -> PyResult<PyObject> {
        let matches: Vec<serde_json::Value> = hpr_formats::catalog::catalog_matches(name)
            .py()?
            .into_iter()
            .map(|entry| {
                serde_json::json!({
                    "manufacturer": entry.manufacturer,
                    "designation": entry.designation,
                    "total_impulse_ns": entry.info().total_impulse_ns,
                    "burn_time_s": entry.info().burn_time_s,
                    "sources": entry.sources,
                    "openrocket_digest": entry.openrocket_digest(),
                })
            })
            .collect();
        crate::json_value::serialized_to_python(py, &matches)
    }

    /// Reads a motor from a RASP ``.eng`` or RockSim ``.rse`` file (chosen by the extension,
    /// else by the content). The file must hold one motor.
    ///
    /// Args:
    ///     path: the file's path.
    ///     delay_s: the ejection delay, s, from burnout to the charge firing.
    #[staticmethod]
    #[pyo3(signature = (path, delay_s=None))]
    fn from_file(path: std::path::PathBuf, delay_s: Option<f64>) -> PyResult<Self> {
        let motors = hpr_formats::motor_file::read_motor_file(&path).py()?;
        Self::only(motors, &path.display().to_string(), delay_s)
    }

    /// Reads a motor from the text of a RASP ``.eng`` file (dimensions in mm, masses in kg).
    /// The text must hold one motor.
    ///
    /// Args:
    ///     text: the file's text.
    ///     delay_s: the ejection delay, s, from burnout to the charge firing.
    #[staticmethod]
    #[pyo3(signature = (text, delay_s=None))]
    fn from_eng(text: &str, delay_s: Option<f64>) -> PyResult<Self> {
        Self::only(hpr_formats::eng::read(text, "<text>").py()?, "<text>", delay_s)
    }

    /// Reads a motor from the text of a RockSim ``.rse`` (XML) file. The text must hold one
    /// motor.
    ///
    /// Args:
    ///     text: the file's text.
    ///     delay_s: the ejection delay, s, from burnout to the charge firing.
    #[staticmethod]
    #[pyo3(signature = (text, delay_s=None))]
    fn from_rse(text: &str, delay_s: Option<f64>) -> PyResult<Self> {
        Self::only(hpr_formats::rse::read(text, "<text>").py()?, "<text>", delay_s)
    }

    /// A motor from a thrust curve given as arrays, as a team's static fire or a solver gives
    /// one: the thrust interpolated linearly between the points, the propellant burning in
    /// proportion to the impulse (the book's Motors chapter, "The motor model").
    ///
    /// Args:
    ///     times_s: the curve's times from ignition, s, increasing (a first time above 0 gets
    ///         a ``(0 s, 0 N)`` point in front, as a RASP file implies).
    ///     thrust_n: the thrust at each time, N, none negative.
    ///     propellant_kg: the propellant's mass at ignition, kg (more than 0).
    ///     dry_kg: the casing's and hardware's mass, kg (0 for a motor whose casing is weighed
    ///         with the airframe).
    ///     diameter_m: the casing's diameter, m.
    ///     length_m: the casing's length, m.
    ///     designation: the motor's name (``"custom"`` by default).
    ///     manufacturer: who made it (``""`` by default).
    ///     delay_s: the ejection delay, s, from burnout to the charge firing.
    ///     nozzle_exit_diameter_m: the nozzle exit's diameter, m, when known: the thrust then
    ///         gains (p_test − p) A_exit in air thinner than the standard sea-level pressure
    ///         the curve is taken to be measured at.
    ///
    /// Raises:
    ///     HprError: the arrays differ in length, a time does not increase, a thrust is
    ///         negative or the curve delivers no impulse, or a size or mass is out of range.
    #[staticmethod]
    #[pyo3(signature = (times_s, thrust_n, *, propellant_kg, dry_kg, diameter_m, length_m, designation="custom", manufacturer="", delay_s=None, nozzle_exit_diameter_m=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_thrust_curve(
        times_s: Vec<f64>,
        thrust_n: Vec<f64>,
        propellant_kg: f64,
        dry_kg: f64,
        diameter_m: f64,
        length_m: f64,
        designation: &str,
        manufacturer: &str,
        delay_s: Option<f64>,
        nozzle_exit_diameter_m: Option<f64>,
    ) -> PyResult<Self> {
        if times_s.len() != thrust_n.len() {
            return Err(HprError::invalid(format!(
                "a thrust curve needs as many thrusts as times, got {} times and {} thrusts",
                times_s.len(),
                thrust_n.len()
            )))
            .py();
        }
        require_non_negative("a motor's dry_kg", dry_kg, "kg").py()?;
        let spec = ThrustCurveSpec {
            manufacturer: manufacturer.to_owned(),
            designation: designation.to_owned(),
            diameter_m,
            length_m,
            delays_s: Vec::new(),
            propellant_mass_kg: propellant_kg,
            total_mass_kg: propellant_kg + dry_kg,
            points: times_s.into_iter().zip(thrust_n).map(|(t, f)| [t, f]).collect(),
            source: Some("arrays (Motor.from_thrust_curve)".to_owned()),
            nozzle_exit_diameter_m,
        };
        Self::new(ThrustCurveMotor::new(spec).py()?, delay_s)
    }

    /// The nozzle exit's diameter, m, when it was given (``None`` for a motor file's).
    #[getter]
    fn nozzle_exit_diameter_m(&self) -> Option<f64> {
        self.model.spec().nozzle_exit_diameter_m
    }

    /// The same motor with another ejection delay.
    ///
    /// Args:
    ///     delay_s: the ejection delay, s, from burnout to the charge firing (None for none).
    #[pyo3(signature = (delay_s))]
    fn with_delay(&self, delay_s: Option<f64>) -> PyResult<Self> {
        let mut motor = Self::new((*self.model).clone(), delay_s)?;
        motor.catalog_name = self.catalog_name.clone();
        Ok(motor)
    }

    /// The designation, as its file gives it (``"H54"``, ``"168H54-10A"``).
    #[getter]
    fn designation(&self) -> String {
        self.model.spec().designation.clone()
    }

    /// The manufacturer, as its file gives it.
    #[getter]
    fn manufacturer(&self) -> String {
        self.model.spec().manufacturer.clone()
    }

    /// The casing's diameter, m.
    #[getter]
    fn diameter_m(&self) -> f64 {
        self.model.spec().diameter_m
    }

    /// The casing's length, m.
    #[getter]
    fn length_m(&self) -> f64 {
        self.model.spec().length_m
    }

    /// The ejection delay the motor is flown with, s, or None.
    #[getter]
    fn delay_s(&self) -> Option<f64> {
        self.delay_s
    }

    /// The delays the motor is sold with, s (empty for a plugged motor or none listed).
    #[getter]
    fn delays_s(&self) -> Vec<f64> {
        self.model.spec().delays_s.clone()
    }

    /// The total impulse, the thrust curve's integral, N·s.
    #[getter]
    fn total_impulse_ns(&self) -> f64 {
        self.model.total_impulse_ns()
    }

    /// The propellant's mass at ignition, kg.
    #[getter]
    fn propellant_mass_kg(&self) -> f64 {
        self.model.spec().propellant_mass_kg
    }

    /// The loaded motor's mass at ignition, kg.
    #[getter]
    fn total_mass_kg(&self) -> f64 {
        self.model.spec().total_mass_kg
    }

    /// The burn time, from ignition to the curve's last point, s.
    #[getter]
    fn burn_time_s(&self) -> f64 {
        self.model.burn_time_s()
    }

    /// The average thrust over the burn, N.
    #[getter]
    fn average_thrust_n(&self) -> f64 {
        self.model.average_thrust_n()
    }

    /// The impulse class, a letter (``"H"``).
    #[getter]
    fn impulse_class(&self) -> &'static str {
        self.model.impulse_class()
    }

    /// The thrust curve's points: two arrays, time since ignition (s) and thrust (N).
    fn thrust_curve<'py>(&self, py: Python<'py>) -> PyResult<ArrayPair<'py>> {
        let points = self.model.points();
        let time_s = read_only_array(py, points.iter().map(|point| point[0]).collect())?;
        let thrust_n = read_only_array(py, points.iter().map(|point| point[1]).collect())?;
        Ok((time_s, thrust_n))
    }

    /// Pickles (and `copy.deepcopy`) through the motor's JSON.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let motor = slf.get();
        let state = MotorState {
            model: (*motor.model).clone(),
            delay_s: motor.delay_s,
            catalog_name: motor.catalog_name.clone(),
        };
        reduce_to(slf.get_type().as_any(), "_from_pickle", (state_json("a motor", &state)?,))
    }

    /// The motor `__reduce__` pickled.
    #[staticmethod]
    fn _from_pickle(state: &str) -> PyResult<Self> {
        let state: MotorState = read_state("a motor", state)?;
        let mut motor = Self::new(state.model, state.delay_s)?;
        motor.catalog_name = state.catalog_name;
        Ok(motor)
    }

    fn __repr__(&self) -> String {
        let spec = self.model.spec();
        match self.delay_s {
            Some(delay_s) => format!("Motor({} {}, delay_s={delay_s})", spec.manufacturer, spec.designation),
            None => format!("Motor({} {})", spec.manufacturer, spec.designation),
        }
    }
}
