//! `hpr.Motor`: a thrust-curve motor from the bundled catalogue or a RASP/RockSim file, with the
//! ejection delay the rocket flies it with.

use std::sync::Arc;

use hpr_api::{require_non_negative, HprError, MotorInfo};
use hpr_models::motor::{HybridMotor, HybridSpec, ThrustCurveMotor, ThrustCurveSpec};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use serde::{Deserialize, Serialize};

use crate::arrays::{read_only_array, ArrayPair};
use crate::errors::IntoPyResult;
use crate::pickling::{read_state, reduce_to, state_json};

/// What a pickled motor holds: its model, its delay and its catalogue name.
#[derive(Serialize, Deserialize)]
struct MotorState {
    model: Model,
    delay_s: Option<f64>,
    catalog_name: Option<String>,
}

/// The motor models a Python motor can be: a thrust curve, or a hybrid (or liquid) motor
/// whose tanks and grains hold its propellant.
#[derive(Debug, Clone, Serialize, Deserialize)]
enum Model {
    Curve(Arc<ThrustCurveMotor>),
    Hybrid(Arc<HybridMotor>),
}

impl Model {
    fn info(&self) -> &MotorInfo {
        match self {
            Self::Curve(m) => m.info(),
            Self::Hybrid(m) => hpr_api::Motor::info(m.as_ref()),
        }
    }

    fn points(&self) -> &[[f64; 2]] {
        match self {
            Self::Curve(m) => m.points(),
            Self::Hybrid(m) => m.points(),
        }
    }

    fn nozzle_exit_diameter_m(&self) -> Option<f64> {
        match self {
            Self::Curve(m) => m.spec().nozzle_exit_diameter_m,
            Self::Hybrid(m) => m.spec().nozzle_exit_diameter_m,
        }
    }

    fn shared(&self) -> Arc<dyn hpr_api::Motor> {
        match self {
            Self::Curve(m) => Arc::clone(m) as Arc<dyn hpr_api::Motor>,
            Self::Hybrid(m) => Arc::clone(m) as Arc<dyn hpr_api::Motor>,
        }
    }
}

/// A rocket motor: its thrust curve and masses, and the ejection delay it is flown with.
///
/// Make one with ``Motor.from_catalog``, ``Motor.from_file``, ``Motor.from_eng``,
/// ``Motor.from_rse``, ``Motor.from_thrust_curve`` or ``Motor.hybrid``, and give it to a
/// rocket with ``Rocket.set_motor``.
#[pyclass(name = "Motor", module = "hpr", frozen)]
#[derive(Debug, Clone)]
pub struct PyMotor {
    model: Model,
    delay_s: Option<f64>,
    /// The name it was found by in the bundled catalogue, which a design's JSON records.
    catalog_name: Option<String>,
}

impl PyMotor {
    fn new(model: ThrustCurveMotor, delay_s: Option<f64>) -> PyResult<Self> {
        Self::of(Model::Curve(Arc::new(model)), delay_s)
    }

    fn of(model: Model, delay_s: Option<f64>) -> PyResult<Self> {
        if let Some(delay_s) = delay_s {
            require_non_negative("the ejection delay delay_s", delay_s, "s").py()?;
        }
        Ok(Self { model, delay_s, catalog_name: None })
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
                    std::iter::once(first).chain(motors).map(|motor| motor.info().designation.clone()).collect();
                Err(HprError::invalid(format!(
                    "{file} holds {count} motors ({}); give a file of one motor",
                    names.join(", ")
                )))
                .py()
            }
        }
    }

    /// The motor's model, shared with the rocket that flies it.
    pub fn model(&self) -> Arc<dyn hpr_api::Motor> {
        self.model.shared()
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
        let points = curve_points(times_s, thrust_n)?;
        require_non_negative("a motor's dry_kg", dry_kg, "kg").py()?;
        let spec = ThrustCurveSpec {
            manufacturer: manufacturer.to_owned(),
            designation: designation.to_owned(),
            diameter_m,
            length_m,
            delays_s: Vec::new(),
            propellant_mass_kg: propellant_kg,
            total_mass_kg: propellant_kg + dry_kg,
            points,
            source: Some("arrays (Motor.from_thrust_curve)".to_owned()),
            nozzle_exit_diameter_m,
        };
        Self::new(ThrustCurveMotor::new(spec).py()?, delay_s)
    }

    /// A motor from a thrust-curve file that gives no masses or sizes, read as it is: a RASP
    /// ``.eng`` with no header line (or its header in a comment), or a two-column CSV of time
    /// and thrust (a header line allowed), as teams and RocketPy keep their static fires. The
    /// rest as ``from_thrust_curve`` takes it; a file with its header is better read by
    /// ``from_file``, which takes its masses from it.
    ///
    /// Args:
    ///     path: the file's path.
    ///     propellant_kg: the propellant's mass at ignition, kg (more than 0).
    ///     dry_kg: the casing's and hardware's mass, kg (0 when the airframe holds it).
    ///     diameter_m: the casing's diameter, m.
    ///     length_m: the casing's length, m.
    ///     designation: the motor's name (the file's name without its extension by default).
    ///     manufacturer: who made it (``""`` by default).
    ///     delay_s: the ejection delay, s, from burnout to the charge firing.
    ///     nozzle_exit_diameter_m: the nozzle exit's diameter, m, when known.
    ///
    /// Raises:
    ///     HprError: a file that can't be read, a line after the first point that is not a
    ///         time and a thrust (the message names the line), or what ``from_thrust_curve``
    ///         refuses.
    #[staticmethod]
    #[pyo3(signature = (path, *, propellant_kg, dry_kg, diameter_m, length_m, designation=None, manufacturer="", delay_s=None, nozzle_exit_diameter_m=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_thrust_file(
        path: std::path::PathBuf,
        propellant_kg: f64,
        dry_kg: f64,
        diameter_m: f64,
        length_m: f64,
        designation: Option<String>,
        manufacturer: &str,
        delay_s: Option<f64>,
        nozzle_exit_diameter_m: Option<f64>,
    ) -> PyResult<Self> {
        let bytes = hpr_formats::size_limit::read_file(&path, hpr_formats::size_limit::InputKind::Motor).py()?;
        let text = String::from_utf8_lossy(&bytes);
        let points = hpr_formats::thrust_points::read_thrust_points(&text, &path.display().to_string()).py()?;
        let name = designation.unwrap_or_else(|| {
            path.file_stem().map_or_else(|| "custom".to_owned(), |stem| stem.to_string_lossy().into_owned())
        });
        let (times_s, thrust_n) = points.into_iter().map(|[t, f]| (t, f)).unzip();
        let mut motor = Self::from_thrust_curve(
            times_s,
            thrust_n,
            propellant_kg,
            dry_kg,
            diameter_m,
            length_m,
            &name,
            manufacturer,
            delay_s,
            nozzle_exit_diameter_m,
        )?;
        if let Model::Curve(curve) = &motor.model {
            let mut spec = curve.spec().clone();
            spec.source = Some(path.display().to_string());
            motor.model = Model::Curve(Arc::new(ThrustCurveMotor::new(spec).py()?));
        }
        Ok(motor)
    }

    /// A hybrid or liquid motor from its thrust curve and where its propellant is: tanks of
    /// liquid drained at their own flow and solid fuel grains burnt in proportion to the
    /// impulse, each at its place, so the motor's centre of mass moves as the tanks drain (the
    /// book's Motors chapter, "Hybrid and liquid motors"). Every position is forward of the
    /// nozzle exit, the motor's aft end.
    ///
    /// Args:
    ///     times_s: the thrust curve's times from ignition, s, increasing.
    ///     thrust_n: the thrust at each time, N, none negative.
    ///     diameter_m: the diameter it takes in its mount, m.
    ///     length_m: from the nozzle exit to its forward end, m; every part lies within it.
    ///     dry_kg: all but the propellant (casing, plumbing, valves, nozzle), kg; 0 when the
    ///         airframe's mass holds it.
    ///     dry_cg_m: the dry mass's centre forward of the nozzle exit, m.
    ///     dry_inertia_axial_kg_m2: the dry mass's inertia about the motor's axis, kg·m² (0).
    ///     dry_inertia_transverse_kg_m2: its inertia about a transverse axis through its
    ///         centre, kg·m² (0).
    ///     tanks: the tanks, each a dictionary: ``centre_m``, ``radius_m`` and ``height_m``
    ///         (inside), ``liquid_density_kg_m3``, ``liquid_mass_kg`` at ignition, and its flow
    ///         out as ``mass_flow_points`` (``[(time_s, kg_s), ...]``, linear between them, none
    ///         after the last) or a steady ``mass_flow_kg_s`` over ``flow_time_s`` from
    ///         ignition; ``name`` optional.
    ///     grains: the fuel grains, each a dictionary: ``centre_m``, ``outer_radius_m``,
    ///         ``inner_radius_m`` (the port at ignition), ``height_m``, ``density_kg_m3``.
    ///     designation: the motor's name (``"custom"`` by default).
    ///     manufacturer: who made it (``""`` by default).
    ///     delay_s: the ejection delay, s, from burnout to the charge firing.
    ///     nozzle_exit_diameter_m: the nozzle exit's diameter, m, when known (as for
    ///         ``from_thrust_curve``).
    ///
    /// Raises:
    ///     HprError: a key a tank or grain does not take or lacks, a size or mass out of range,
    ///         a part past either end, a tank too small for its liquid or drained of more than
    ///         it holds, a thrust curve as ``from_thrust_curve`` refuses, or no propellant.
    #[staticmethod]
    #[pyo3(signature = (times_s, thrust_n, *, diameter_m, length_m, dry_kg, dry_cg_m, dry_inertia_axial_kg_m2=0.0, dry_inertia_transverse_kg_m2=0.0, tanks=Vec::new(), grains=Vec::new(), designation="custom", manufacturer="", delay_s=None, nozzle_exit_diameter_m=None))]
    #[allow(clippy::too_many_arguments)]
    fn hybrid(
        times_s: Vec<f64>,
        thrust_n: Vec<f64>,
        diameter_m: f64,
        length_m: f64,
        dry_kg: f64,
        dry_cg_m: f64,
        dry_inertia_axial_kg_m2: f64,
        dry_inertia_transverse_kg_m2: f64,
        tanks: Vec<Bound<'_, pyo3::types::PyDict>>,
        grains: Vec<Bound<'_, pyo3::types::PyDict>>,
        designation: &str,
        manufacturer: &str,
        delay_s: Option<f64>,
        nozzle_exit_diameter_m: Option<f64>,
    ) -> PyResult<Self> {
        let spec = HybridSpec {
            manufacturer: manufacturer.to_owned(),
            designation: designation.to_owned(),
            diameter_m,
            length_m,
            delays_s: Vec::new(),
            points: curve_points(times_s, thrust_n)?,
            dry_mass_kg: dry_kg,
            dry_cg_m,
            dry_inertia_axial_kg_m2,
            dry_inertia_transverse_kg_m2,
            tanks: crate::hybrid_parts::tanks(tanks)?,
            grains: crate::hybrid_parts::grains(grains)?,
            source: Some("arrays (Motor.hybrid)".to_owned()),
            nozzle_exit_diameter_m,
        };
        Self::of(Model::Hybrid(Arc::new(HybridMotor::new(spec).py()?)), delay_s)
    }

    /// ``"thrust_curve"`` or ``"hybrid"``: the motor model it flies (the book's Motors chapter).
    #[getter(model)]
    fn model_name(&self) -> &'static str {
        match self.model {
            Model::Curve(_) => "thrust_curve",
            Model::Hybrid(_) => "hybrid",
        }
    }

    /// The motor's mass properties at a time since ignition: ``mass_kg``, ``cg_m`` (its
    /// centre of mass aft of its forward end), ``inertia_axial_kg_m2`` and
    /// ``inertia_transverse_kg_m2`` (about that centre), ``thrust_n`` and ``mass_flow_kg_s``.
    ///
    /// Args:
    ///     time_s: seconds since ignition (full before 0 s).
    fn state(&self, py: Python<'_>, time_s: f64) -> PyResult<PyObject> {
        let state = self.model.shared().state(&hpr_api::MotorContext { time_s }).py()?;
        let value = serde_json::json!({
            "thrust_n": state.thrust_n,
            "mass_kg": state.mass_kg,
            "mass_flow_kg_s": state.mass_flow_kg_s,
            "cg_m": state.cg_from_forward_end_m,
            "inertia_axial_kg_m2": state.inertia_axial_kg_m2,
            "inertia_transverse_kg_m2": state.inertia_transverse_kg_m2,
        });
        crate::json_value::to_python(py, &value)
    }

    /// The nozzle exit's diameter, m, when it was given (``None`` for a motor file's).
    #[getter]
    fn nozzle_exit_diameter_m(&self) -> Option<f64> {
        self.model.nozzle_exit_diameter_m()
    }

    /// The same motor with another ejection delay.
    ///
    /// Args:
    ///     delay_s: the ejection delay, s, from burnout to the charge firing (None for none).
    #[pyo3(signature = (delay_s))]
    fn with_delay(&self, delay_s: Option<f64>) -> PyResult<Self> {
        let mut motor = Self::of(self.model.clone(), delay_s)?;
        motor.catalog_name = self.catalog_name.clone();
        Ok(motor)
    }

    /// The designation, as its file gives it (``"H54"``, ``"168H54-10A"``).
    #[getter]
    fn designation(&self) -> String {
        self.model.info().designation.clone()
    }

    /// The manufacturer, as its file gives it.
    #[getter]
    fn manufacturer(&self) -> String {
        self.model.info().manufacturer.clone()
    }

    /// The casing's diameter, m.
    #[getter]
    fn diameter_m(&self) -> f64 {
        self.model.info().diameter_m
    }

    /// The casing's length, m.
    #[getter]
    fn length_m(&self) -> f64 {
        self.model.info().length_m
    }

    /// The ejection delay the motor is flown with, s, or None.
    #[getter]
    fn delay_s(&self) -> Option<f64> {
        self.delay_s
    }

    /// The delays the motor is sold with, s (empty for a plugged motor or none listed).
    #[getter]
    fn delays_s(&self) -> Vec<f64> {
        self.model.info().delays_s.clone()
    }

    /// The total impulse, the thrust curve's integral, N·s.
    #[getter]
    fn total_impulse_ns(&self) -> f64 {
        self.model.info().total_impulse_ns
    }

    /// The propellant's mass at ignition, kg.
    #[getter]
    fn propellant_mass_kg(&self) -> f64 {
        self.model.info().propellant_mass_kg
    }

    /// The loaded motor's mass at ignition, kg.
    #[getter]
    fn total_mass_kg(&self) -> f64 {
        self.model.info().total_mass_kg
    }

    /// The burn time, from ignition to the curve's last point, s.
    #[getter]
    fn burn_time_s(&self) -> f64 {
        self.model.info().burn_time_s
    }

    /// The average thrust over the burn, N.
    #[getter]
    fn average_thrust_n(&self) -> f64 {
        self.model.info().total_impulse_ns / self.model.info().burn_time_s
    }

    /// The impulse class, a letter (``"H"``).
    #[getter]
    fn impulse_class(&self) -> &'static str {
        hpr_models::motor::impulse_class(self.model.info().total_impulse_ns)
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
        let state =
            MotorState { model: motor.model.clone(), delay_s: motor.delay_s, catalog_name: motor.catalog_name.clone() };
        reduce_to(slf.get_type().as_any(), "_from_pickle", (state_json("a motor", &state)?,))
    }

    /// The motor `__reduce__` pickled.
    #[staticmethod]
    fn _from_pickle(state: &str) -> PyResult<Self> {
        let state: MotorState = read_state("a motor", state)?;
        let mut motor = Self::of(state.model, state.delay_s)?;
        motor.catalog_name = state.catalog_name;
        Ok(motor)
    }

    fn __repr__(&self) -> String {
        let spec = self.model.info();
        match self.delay_s {
            Some(delay_s) => format!("Motor({} {}, delay_s={delay_s})", spec.manufacturer, spec.designation),
            None => format!("Motor({} {})", spec.manufacturer, spec.designation),
        }
    }
}

/// A curve's points from its two arrays, which must be as long as each other.
fn curve_points(times_s: Vec<f64>, thrust_n: Vec<f64>) -> PyResult<Vec<[f64; 2]>> {
    if times_s.len() != thrust_n.len() {
        return Err(HprError::invalid(format!(
            "a thrust curve needs as many thrusts as times, got {} times and {} thrusts",
            times_s.len(),
            thrust_n.len()
        )))
        .py();
    }
    Ok(times_s.into_iter().zip(thrust_n).map(|(t, f)| [t, f]).collect())
}
