//! `hpr.Rocket`: the builder's rocket, part by part from the nose back, or read from a file.

use std::path::PathBuf;

use hpr_pictures::rocket_drawing::draw_rocket;

use std::sync::Arc;

use hpr_api::{Drag, HprError};
use hpr_engine::airframe::Airframe;
use hpr_engine::motor::Motor;
use hpr_engine::rocket::{
    CrossSection, FinOptions, MassOptions, MotorTubeOptions, NoseOptions, NoseShape, ParachuteOptions, Placement,
    Position, Rocket, TransitionOptions, TubeOptions,
};
use hpr_formats::from_file::{rocket_from_file, FromFileOptions};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use serde::{Deserialize, Serialize};

use crate::errors::IntoPyResult;
use crate::exports::text_to;
use crate::motor::PyMotor;
use crate::pickling::{read_state, reduce_to, state_json};

/// What a pickled rocket holds: its design's JSON, the drag its design file set, and the motor
/// configuration the file was read in.
#[derive(Serialize, Deserialize)]
struct RocketState {
    design_json: String,
    file_drag: Option<Arc<dyn Drag>>,
    configuration: Option<String>,
}

/// A rocket, described part by part from the nose back: the nose, then tubes and transitions;
/// fins, a motor tube and masses go on or in the tube before them. Each part names its
/// material by an id of ``hpr.materials()`` and takes its mass from its shape and that
/// material's density.
///
/// Args:
///     name: the rocket's name.
///     diameter_m: the airframe's outside diameter, m.
///
/// Raises:
///     HprError: a diameter that is not a finite number above zero.
#[pyclass(name = "Rocket", module = "hpr")]
#[derive(Debug, Clone)]
pub struct PyRocket {
    inner: Rocket,
    /// The drag a design file sets for the whole rocket (a C_D override or a drag table), flown
    /// in place of hpr's own unless a flight gives its own.
    file_drag: Option<Arc<dyn Drag>>,
    /// The motor configuration a design file was read in.
    configuration: Option<String>,
}

impl PyRocket {
    /// The engine's rocket.
    pub fn inner(&self) -> &Rocket {
        &self.inner
    }

    /// A Python rocket around a rocket the engine built.
    fn built(inner: Rocket) -> Self {
        Self { inner, file_drag: None, configuration: None }
    }

    /// This rocket's file drag and configuration around another engine rocket (the same design
    /// changed: with ballast, a dimension solved for).
    pub fn with_inner(&self, inner: Rocket) -> Self {
        Self { inner, ..self.clone() }
    }

    /// The drag its design file sets, if it came from one that does.
    pub fn file_drag(&self) -> Option<Arc<dyn Drag>> {
        self.file_drag.clone()
    }
}

/// A choice given as text, parsed by the engine (any case, a space or hyphen for `_`).
fn choice<T: std::str::FromStr<Err = HprError>>(text: &str) -> PyResult<T> {
    text.parse::<T>().py()
}

/// A count or index given as a Python int, which must not be negative.
fn index(what: &str, value: i64) -> PyResult<usize> {
    usize::try_from(value).map_err(|_| HprError::invalid(format!("{what} must be 0 or more, got {value}"))).py()
}

#[pymethods]
impl PyRocket {
    #[new]
    #[pyo3(signature = (name, diameter_m))]
    fn py_new(name: &str, diameter_m: f64) -> PyResult<Self> {
        Ok(Self::built(Rocket::new(name, diameter_m).py()?))
    }

    /// Reads a design from a file: an hpr design (``.hpr`` or ``.hprz``), an OpenRocket
    /// ``.ork`` file, or a rocket's JSON (as ``design_json()`` writes it). It flies the motor
    /// configuration named, or the file's default one, or its only one, as ``hpr sim`` does;
    /// ``notes`` says what reading it passed over or interpreted.
    ///
    /// Args:
    ///     path: the file's path.
    ///     configuration: the motor configuration to fly: a ``.ork`` configuration's id, name,
    ///         label or 1-based number (the file's default or only one by default).
    ///     recovery: True to fly the recovery devices the file stores, each opening at its
    ///         event; without it the rocket has no parachute until ``add_parachute`` adds one.
    ///     motor: an ``hpr.Motor`` flown in every mount in place of the file's motors, with
    ///         its own ejection delay (as ``hpr sim --motor`` does): a way to fly a design
    ///         whose motor hpr can't find.
    ///
    /// Raises:
    ///     HprError: a file that can't be read, a configuration that isn't there, or one hpr
    ///         can't fly (a motor lit later than launch, a motor with no thrust curve), saying
    ///         why.
    #[staticmethod]
    #[pyo3(signature = (path, configuration=None, recovery=false, motor=None))]
    fn from_file(
        path: PathBuf,
        configuration: Option<String>,
        recovery: bool,
        motor: Option<PyRef<'_, PyMotor>>,
    ) -> PyResult<Self> {
        let motor_override = motor.map(|m| engine_motor(&m)).transpose()?;
        let options = FromFileOptions { configuration, recovery, motor_override };
        let loaded = rocket_from_file(&path, &options).py()?;
        let file_drag = loaded.drag().py()?;
        let configuration = loaded.source.configuration.clone();
        Ok(Self { inner: loaded.rocket, file_drag, configuration })
    }

    /// Reads a rocket's JSON, as ``design_json()`` writes it.
    ///
    /// Args:
    ///     text: the JSON text.
    #[staticmethod]
    #[pyo3(signature = (text))]
    fn from_json(text: &str) -> PyResult<Self> {
        Ok(Self::built(Rocket::from_json(text).py()?))
    }

    /// The nose, the first part.
    ///
    /// Args:
    ///     shape: ``"conical"``, ``"ogive"``, ``"elliptical"``, ``"power_series"``,
    ///         ``"parabolic_series"`` or ``"haack"``.
    ///     length_m: its length, m.
    ///     material: a material id of ``hpr.materials()``, such as ``"abs"``.
    ///     wall_m: the wall's thickness, m, for a hollow nose; solid without.
    ///     parameter: an ogive's radius ratio (1, a tangent ogive, by default), a Haack series'
    ///         C (0, the von Kármán, by default), a power series' exponent or a parabolic
    ///         series' K (which those two need); refused on a conical or elliptical nose.
    ///     shoulder_length_m: the shoulder's length, m; no shoulder without.
    ///     shoulder_wall_m: the shoulder's wall, m (the nose's wall, or 2 mm for a solid nose,
    ///         by default).
    ///     capped_shoulder: True to close the shoulder's aft end with a disc.
    ///     name: the part's name (``"nose"`` by default).
    #[pyo3(signature = (shape, length_m, material, wall_m=None, parameter=None, shoulder_length_m=None, shoulder_wall_m=None, capped_shoulder=false, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn add_nose(
        &mut self,
        shape: &str,
        length_m: f64,
        material: &str,
        wall_m: Option<f64>,
        parameter: Option<f64>,
        shoulder_length_m: Option<f64>,
        shoulder_wall_m: Option<f64>,
        capped_shoulder: bool,
        name: Option<String>,
    ) -> PyResult<()> {
        let shape: NoseShape = choice(shape)?;
        let options = NoseOptions { wall_m, parameter, shoulder_length_m, shoulder_wall_m, capped_shoulder, name };
        self.inner.add_nose(shape, length_m, material, options).py()?;
        Ok(())
    }

    /// A body tube behind the part before it.
    ///
    /// Args:
    ///     length_m: its length, m.
    ///     wall_m: its wall's thickness, m.
    ///     material: a material id of ``hpr.materials()``, such as ``"kraft_phenolic"``.
    ///     diameter_m: its outside diameter, m (the part before it's aft diameter by default).
    ///     name: the part's name (``"tube"`` by default).
    #[pyo3(signature = (length_m, wall_m, material, diameter_m=None, name=None))]
    fn add_tube(
        &mut self,
        length_m: f64,
        wall_m: f64,
        material: &str,
        diameter_m: Option<f64>,
        name: Option<String>,
    ) -> PyResult<()> {
        self.inner.add_tube(length_m, wall_m, material, TubeOptions { diameter_m, name }).py()?;
        Ok(())
    }

    /// A transition, a shoulder or boattail, from the part before it to another diameter.
    ///
    /// Args:
    ///     length_m: its length, m.
    ///     aft_diameter_m: its aft end's diameter, m.
    ///     wall_m: its wall's thickness, m (ignored when solid).
    ///     material: a material id of ``hpr.materials()``.
    ///     shape: its shape, as a nose's (``"conical"`` by default).
    ///     parameter: the shape's parameter, as a nose's.
    ///     solid: True for a solid transition.
    ///     name: the part's name (``"transition"`` by default).
    #[pyo3(signature = (length_m, aft_diameter_m, wall_m, material, shape="conical", parameter=None, solid=false, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn add_transition(
        &mut self,
        length_m: f64,
        aft_diameter_m: f64,
        wall_m: f64,
        material: &str,
        shape: &str,
        parameter: Option<f64>,
        solid: bool,
        name: Option<String>,
    ) -> PyResult<()> {
        let options = TransitionOptions { shape: Some(choice(shape)?), parameter, solid, name };
        self.inner.add_transition(length_m, aft_diameter_m, wall_m, material, options).py()?;
        Ok(())
    }

    /// A set of trapezoidal fins on the tube (or transition) before them. The lengths have no
    /// default and are given by name, so two can't swap unseen. Fins on a transition (a
    /// boattail) stand on its radius at their middle, their root taken as along a cylinder of
    /// that radius.
    ///
    /// Args:
    ///     count: how many fins, spaced evenly round the tube.
    ///     root_chord_m: the root chord, along the tube, m.
    ///     tip_chord_m: the tip chord, m.
    ///     span_m: the span, from the tube out to the tip, m.
    ///     sweep_m: how far aft of the root's leading edge the tip's leading edge is, m.
    ///     thickness_m: the fins' thickness, m.
    ///     material: a material id of ``hpr.materials()`` (``"birch_plywood"`` by default).
    ///     cross_section: ``"square"`` (the default), ``"rounded"`` or ``"airfoil"``.
    ///     cant_deg: the fins' cant, degrees (0 by default).
    ///     position: ``"top"``, ``"middle"``, ``"bottom"`` (the default: flush with the
    ///         tube's aft end) or ``"after"`` the tube, then ``offset_m`` aft of that.
    ///     offset_m: how far aft of the position, m (negative is forward).
    ///     name: the part's name (``"fins"`` by default).
    #[pyo3(signature = (count, *, root_chord_m, tip_chord_m, span_m, sweep_m, thickness_m, material="birch_plywood", cross_section="square", cant_deg=0.0, position="bottom", offset_m=0.0, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn add_fins(
        &mut self,
        count: i64,
        root_chord_m: f64,
        tip_chord_m: f64,
        span_m: f64,
        sweep_m: f64,
        thickness_m: f64,
        material: &str,
        cross_section: &str,
        cant_deg: f64,
        position: &str,
        offset_m: f64,
        name: Option<String>,
    ) -> PyResult<()> {
        let count = fin_count(count)?;
        let options = FinOptions {
            root_chord_m,
            tip_chord_m,
            span_m,
            sweep_m,
            thickness_m,
            material: material.to_owned(),
            cross_section: choice::<CrossSection>(cross_section)?,
            cant_deg,
            position: choice::<Position>(position)?,
            offset_m,
            name,
        };
        self.inner.add_fins(count, options).py()?;
        Ok(())
    }

    /// A set of free-form fins on the tube (or transition) before them, each fin's outline
    /// given by its points, as a fin drawn on graph paper.
    ///
    /// Args:
    ///     count: how many fins, spaced evenly round the tube.
    ///     points_m: the outline's ``(x, y)`` points, m: ``x`` aft along the body from the
    ///         root's leading edge, ``y`` out from the body; from the root's leading edge
    ///         ``(0, 0)`` round to its trailing edge ``(c, 0)``, at least three, every ``y``
    ///         zero or more (the root chord closes the outline).
    ///     thickness_m: the fins' thickness, m.
    ///     material: a material id of ``hpr.materials()`` (``"birch_plywood"`` by default).
    ///     cross_section: ``"square"`` (the default), ``"rounded"`` or ``"airfoil"``.
    ///     cant_deg: the fins' cant, degrees (0 by default).
    ///     position: ``"top"``, ``"middle"``, ``"bottom"`` (the default) or ``"after"`` the
    ///         tube, then ``offset_m`` aft of that.
    ///     offset_m: how far aft of the position, m (negative is forward).
    ///     name: the part's name (``"fins"`` by default).
    ///
    /// Raises:
    ///     HprError: fewer than three points, an outline that does not start and end on the
    ///         root, a ``y`` below zero, or a fin as thick as its root.
    #[pyo3(signature = (count, *, points_m, thickness_m, material="birch_plywood", cross_section="square", cant_deg=0.0, position="bottom", offset_m=0.0, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn add_free_form_fins(
        &mut self,
        count: i64,
        points_m: Vec<[f64; 2]>,
        thickness_m: f64,
        material: &str,
        cross_section: &str,
        cant_deg: f64,
        position: &str,
        offset_m: f64,
        name: Option<String>,
    ) -> PyResult<()> {
        let count = fin_count(count)?;
        let options = FinOptions {
            thickness_m,
            material: material.to_owned(),
            cross_section: choice::<CrossSection>(cross_section)?,
            cant_deg,
            position: choice::<Position>(position)?,
            offset_m,
            name,
            ..FinOptions::default()
        };
        self.inner.add_free_form_fins(count, points_m, options).py()?;
        Ok(())
    }

    /// The motor tube, inside the tube before it.
    ///
    /// Args:
    ///     length_m: its length, m.
    ///     inner_diameter_m: its bore, the motor's diameter, m.
    ///     wall_m: its wall's thickness, m.
    ///     material: a material id of ``hpr.materials()``.
    ///     overhang_m: how far the motor sticks out of its aft end, m (0 by default).
    ///     position: where it sits in the tube: ``"bottom"`` (the default, flush with the
    ///         tube's aft end), ``"top"``, ``"middle"`` or ``"after"``.
    ///     offset_m: how far aft of the position, m.
    ///     name: the part's name (``"motor tube"`` by default).
    #[pyo3(signature = (length_m, inner_diameter_m, wall_m, material, overhang_m=0.0, position="bottom", offset_m=0.0, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn add_motor_tube(
        &mut self,
        length_m: f64,
        inner_diameter_m: f64,
        wall_m: f64,
        material: &str,
        overhang_m: f64,
        position: &str,
        offset_m: f64,
        name: Option<String>,
    ) -> PyResult<()> {
        let options = MotorTubeOptions { overhang_m, position: choice(position)?, offset_m, name };
        self.inner.add_motor_tube(length_m, inner_diameter_m, wall_m, material, options).py()?;
        Ok(())
    }

    /// A mass in the part before it, at a point or packed in a cylinder.
    ///
    /// Args:
    ///     mass_kg: its mass, kg.
    ///     position: ``"top"`` (the default), ``"middle"``, ``"bottom"`` or ``"after"`` the
    ///         part it is in, then ``offset_m`` aft of that.
    ///     offset_m: how far aft of the position, m.
    ///     packed_length_m: the length of the cylinder it fills, m, from its position aft; a
    ///         point mass without.
    ///     packed_diameter_m: that cylinder's diameter, m (the part's inside by default).
    ///     name: the part's name (``"mass"`` by default).
    #[pyo3(signature = (mass_kg, position="top", offset_m=0.0, packed_length_m=None, packed_diameter_m=None, name=None))]
    fn add_mass(
        &mut self,
        mass_kg: f64,
        position: &str,
        offset_m: f64,
        packed_length_m: Option<f64>,
        packed_diameter_m: Option<f64>,
        name: Option<String>,
    ) -> PyResult<()> {
        let options = MassOptions { position: choice(position)?, offset_m, packed_length_m, packed_diameter_m, name };
        self.inner.add_mass(mass_kg, options).py()?;
        Ok(())
    }

    /// A launch lug on the tube before it, a rail guide (the aft-most guide leaving the rail
    /// ends the rail phase).
    ///
    /// Args:
    ///     length_m: its length, m.
    ///     outer_diameter_m: its outside diameter, m.
    ///     inner_diameter_m: its bore, m.
    ///     material: a material id of ``hpr.materials()``.
    ///     position: ``"top"`` (the default), ``"middle"``, ``"bottom"`` or ``"after"`` the
    ///         tube, then ``offset_m`` aft of that.
    ///     offset_m: how far aft of the position, m.
    #[pyo3(signature = (length_m, outer_diameter_m, inner_diameter_m, material, position="top", offset_m=0.0))]
    fn add_launch_lug(
        &mut self,
        length_m: f64,
        outer_diameter_m: f64,
        inner_diameter_m: f64,
        material: &str,
        position: &str,
        offset_m: f64,
    ) -> PyResult<()> {
        let placement = Placement { position: choice(position)?, offset_m };
        self.inner.add_launch_lug(length_m, outer_diameter_m, inner_diameter_m, material, placement).py()?;
        Ok(())
    }

    /// A rail button on the tube before it, a rail guide (the aft-most guide leaving the rail
    /// ends the rail phase; ``Flight(..., rail_exit="forward_guide")`` ends it at the forward
    /// one, as RocketPy does).
    ///
    /// Args:
    ///     outer_diameter_m: its outside diameter, m.
    ///     height_m: how far it stands off the tube, m.
    ///     mass_kg: its mass, kg.
    ///     position: ``"top"`` (the default), ``"middle"``, ``"bottom"`` or ``"after"`` the
    ///         tube, then ``offset_m`` aft of that.
    ///     offset_m: how far aft of the position, m.
    #[pyo3(signature = (outer_diameter_m, height_m, mass_kg, position="top", offset_m=0.0))]
    fn add_rail_button(
        &mut self,
        outer_diameter_m: f64,
        height_m: f64,
        mass_kg: f64,
        position: &str,
        offset_m: f64,
    ) -> PyResult<()> {
        let placement = Placement { position: choice(position)?, offset_m };
        self.inner.add_rail_button(outer_diameter_m, height_m, mass_kg, placement).py()?;
        Ok(())
    }

    /// Puts a motor in the last motor tube added, replacing any motor there.
    ///
    /// Args:
    ///     motor: an ``hpr.Motor``, with the ejection delay it flies with.
    ///     ignition: when it lights: ``"launch"`` (the default); ``"burnout_below"``, at the
    ///         burnout of the stage below; ``"ejection_below"``, at the ejection charge of the
    ///         stage below (see Stages).
    ///     ignition_delay_s: seconds after that event (an air start), 0 by default. Named apart
    ///         from the motor's own ``delay_s``, its ejection delay.
    #[pyo3(signature = (motor, *, ignition="launch", ignition_delay_s=0.0))]
    fn set_motor(&mut self, motor: &PyMotor, ignition: &str, ignition_delay_s: f64) -> PyResult<()> {
        let event = choice::<hpr_engine::rocket::IgnitionEvent>(ignition)?;
        self.inner.set_motor(engine_motor(motor)?).py()?;
        let index = self.inner.motors().len() - 1;
        self.inner.set_ignition(index, hpr_engine::rocket::Ignition { event, delay_s: ignition_delay_s }).py()
    }

    /// Starts a new stage below the parts so far: the parts, motors and parachutes added next
    /// are in it. The first call makes the parts before it the top stage, ``"sustainer"``.
    /// The new stage separates when the stage above lights until ``separate`` says otherwise.
    /// Returns the stage's number, 0 at the top.
    ///
    /// Args:
    ///     name: the stage's name, its body's name in ``flight.bodies``.
    #[pyo3(signature = (name))]
    fn add_stage(&mut self, name: &str) -> PyResult<usize> {
        self.inner.add_stage(name).py()
    }

    /// Starts a stage flown beside the stage before it: ``count`` boosters (or pods) round the
    /// axis, each copy's axis ``radial_m`` off the rocket's and the first at ``angle_deg``,
    /// from ``forward_end_m`` aft of the nose tip. The parts, motors and parachutes added next
    /// are each copy's (a tube or a nose first). It separates at its own motors' burnout until
    /// ``separate`` says otherwise (``at="never"`` for pods that stay on); its copies drop as
    /// one body. Returns the stage's number.
    ///
    /// Args:
    ///     name: the stage's name, its body's name in ``flight.bodies``.
    ///     count: how many copies, 1 or more.
    ///     radial_m: each copy's axis from the rocket's, m.
    ///     forward_end_m: the copies' forward end aft of the nose tip, m.
    ///     angle_deg: the first copy's angle round the axis, degrees (0 by default).
    #[pyo3(signature = (name, *, count, radial_m, forward_end_m, angle_deg=0.0))]
    fn add_beside_stage(
        &mut self,
        name: &str,
        count: u32,
        radial_m: f64,
        forward_end_m: f64,
        angle_deg: f64,
    ) -> PyResult<usize> {
        let beside = hpr_engine::rocket::Beside { count, radial_m, angle_rad: angle_deg.to_radians(), forward_end_m };
        self.inner.add_beside_stage(name, beside).py()
    }

    /// Sets when a stage lets go of the stack above it.
    ///
    /// Args:
    ///     stage: the stage's name.
    ///     at: ``"upper_ignition"`` (the default), when the stage above lights; ``"burnout"``
    ///         or ``"ejection"``, its own motors' burnout or ejection charge; ``"ignition"``,
    ///         its own first ignition; ``"launch"`` (with ``delay_s``, a time); ``"never"``.
    ///     delay_s: seconds after that event, 0 by default.
    #[pyo3(signature = (stage, *, at="upper_ignition", delay_s=0.0))]
    fn separate(&mut self, stage: &str, at: &str, delay_s: f64) -> PyResult<()> {
        let event = choice::<hpr_engine::rocket::SeparationEvent>(at)?;
        self.inner.separate(stage, hpr_engine::rocket::Separation { event, delay_s }).py()
    }

    /// The stages, top first: each a dictionary of its ``name``, ``first_component`` and
    /// ``separation`` (``event`` and ``delay_s``), and for a stage beside the stack its
    /// ``beside`` (``count``, ``radial_m``, ``angle_rad``, ``forward_end_m``); empty for a rocket
    /// of one stage.
    #[getter]
    fn stages(&self, py: Python<'_>) -> PyResult<PyObject> {
        crate::json_value::serialized_to_python(py, &self.inner.stages())
    }

    /// A parachute: either a canopy ``diameter_m`` across, with its type's drag coefficient or
    /// ``drag_coefficient``, or a drag area ``cd_s_m2`` (RocketPy's ``cd_s``). Returns its
    /// number, counted from 0 in the order parachutes are added (for ``released_by``).
    ///
    /// Args:
    ///     name: its name.
    ///     canopy: the canopy's type, ``"flat_circular"`` by default (see Recovery).
    ///     diameter_m: the canopy's nominal diameter, m.
    ///     drag_coefficient: a drag coefficient on the canopy's area, instead of its type's.
    ///     cd_s_m2: a drag area, the drag coefficient times its area, m², instead of a canopy.
    ///     trigger: when its charge fires: ``"apogee"`` (the default); ``"altitude"``, on the
    ///         way down past ``altitude_m`` above the pad; ``"time"``, ``time_s`` after launch;
    ///         ``"motor_delay"``, at motor ``motor``'s burnout plus its ejection delay.
    ///     altitude_m: the height above the pad, m, for ``trigger="altitude"``.
    ///     time_s: the time after launch, s, for ``trigger="time"``.
    ///     motor: the motor's number, for ``trigger="motor_delay"`` (0, the first, by default).
    ///     lag_s: from the charge firing to fully open, s (0 by default).
    ///     released_by: another parachute's number: this one is cut away once that one is
    ///         fully open (as RocketPy flies one parachute at a time). One added already or
    ///         the next one to be added (a drogue cut away by the main added after it).
    ///
    /// Raises:
    ///     HprError: a value out of range; ``altitude_m``, ``time_s`` or ``motor`` beside a
    ///         trigger that does not use it; a ``released_by`` naming itself or a parachute
    ///         past the next one to be added.
    #[pyo3(signature = (name, *, canopy=None, diameter_m=None, drag_coefficient=None, cd_s_m2=None, trigger="apogee", altitude_m=None, time_s=None, motor=0, lag_s=0.0, released_by=None))]
    #[allow(clippy::too_many_arguments)]
    fn add_parachute(
        &mut self,
        name: &str,
        canopy: Option<String>,
        diameter_m: Option<f64>,
        drag_coefficient: Option<f64>,
        cd_s_m2: Option<f64>,
        trigger: &str,
        altitude_m: Option<f64>,
        time_s: Option<f64>,
        motor: i64,
        lag_s: f64,
        released_by: Option<i64>,
    ) -> PyResult<usize> {
        let options = ParachuteOptions {
            canopy,
            diameter_m,
            drag_coefficient,
            cd_s_m2,
            trigger: trigger.to_owned(),
            altitude_m,
            time_s,
            motor: index("a parachute's motor", motor)?,
            lag_s,
            released_by: released_by.map(|number| index("a parachute's released_by", number)).transpose()?,
        };
        self.inner.add_parachute(name, options).py()
    }

    /// Overrides the structure's (the rocket without its motors) mass, centre of gravity and
    /// inertia, as a team that weighed and swung its rocket knows them (RocketPy's ``mass``,
    /// ``center_of_mass_without_motor`` and ``inertia``). Each figure left out is worked out
    /// from the parts; a mass alone scales the worked-out inertia with it. Each call replaces
    /// the overrides before it; ``set_overrides()`` clears them.
    ///
    /// Args:
    ///     mass_kg: the structure's mass, kg.
    ///     cg_m: its centre of gravity aft of the nose tip, m.
    ///     inertia_axial_kg_m2: its inertia about the body's axis, kg·m².
    ///     inertia_transverse_kg_m2: about a transverse axis through its centre of gravity,
    ///         kg·m².
    ///
    /// Raises:
    ///     HprError: a mass or inertia that is not above zero, or a centre that is not finite.
    #[pyo3(signature = (*, mass_kg=None, cg_m=None, inertia_axial_kg_m2=None, inertia_transverse_kg_m2=None))]
    fn set_overrides(
        &mut self,
        mass_kg: Option<f64>,
        cg_m: Option<f64>,
        inertia_axial_kg_m2: Option<f64>,
        inertia_transverse_kg_m2: Option<f64>,
    ) -> PyResult<()> {
        let overrides =
            hpr_engine::rocket::RocketOverrides { mass_kg, cg_m, inertia_axial_kg_m2, inertia_transverse_kg_m2 };
        self.inner.set_overrides(overrides).py()
    }

    /// The structure's overrides: a dictionary of ``mass_kg``, ``cg_m``,
    /// ``inertia_axial_kg_m2`` and ``inertia_transverse_kg_m2``, each None when worked out
    /// from the parts.
    #[getter]
    fn overrides<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let o = self.inner.overrides();
        let d = PyDict::new(py);
        d.set_item("mass_kg", o.mass_kg)?;
        d.set_item("cg_m", o.cg_m)?;
        d.set_item("inertia_axial_kg_m2", o.inertia_axial_kg_m2)?;
        d.set_item("inertia_transverse_kg_m2", o.inertia_transverse_kg_m2)?;
        Ok(d)
    }

    /// The mass, centre of gravity and inertia at a time since launch (motors light at 0 s): a
    /// dictionary of ``mass_kg`` (kg), ``mass_flow_kg_s`` (kg/s), ``cg_m`` (aft of the nose
    /// tip, m), ``inertia_axial_kg_m2`` and ``inertia_transverse_kg_m2`` (about the centre of
    /// gravity, kg·m²).
    ///
    /// Args:
    ///     time_s: time since launch, s (0, at ignition, by default).
    #[pyo3(signature = (time_s=0.0))]
    fn mass_properties<'py>(&self, py: Python<'py>, time_s: f64) -> PyResult<Bound<'py, PyDict>> {
        let mass = self.inner.mass_properties(time_s).py()?;
        let dict = PyDict::new(py);
        dict.set_item("mass_kg", mass.mass_kg)?;
        dict.set_item("mass_flow_kg_s", mass.mass_flow_kg_s)?;
        dict.set_item("cg_m", mass.cg_m)?;
        dict.set_item("inertia_axial_kg_m2", mass.inertia_axial_kg_m2)?;
        dict.set_item("inertia_transverse_kg_m2", mass.inertia_transverse_kg_m2)?;
        Ok(dict)
    }

    /// The static margin, the distance from the centre of gravity back to the centre of
    /// pressure in body diameters (calibres), at a time since launch and a Mach number.
    ///
    /// Args:
    ///     time_s: time since launch, s (0, at ignition, by default).
    ///     mach: the Mach number (0.3 by default).
    #[pyo3(signature = (time_s=0.0, mach=0.3))]
    fn static_margin_cal(&self, time_s: f64, mach: f64) -> PyResult<f64> {
        self.inner.static_margin_cal(time_s, mach).py()
    }

    /// The margin and what makes it: a dictionary of ``time_s`` (s), ``mach``, ``cp_m`` and
    /// ``cg_m`` (aft of the nose tip, m), ``cn_alpha_per_rad`` (the normal-force slope on the
    /// reference area, per rad) and ``margin_cal`` (calibres).
    ///
    /// Args:
    ///     time_s: time since launch, s (0, at ignition, by default).
    ///     mach: the Mach number (0.3 by default).
    #[pyo3(signature = (time_s=0.0, mach=0.3))]
    fn margin<'py>(&self, py: Python<'py>, time_s: f64, mach: f64) -> PyResult<Bound<'py, PyDict>> {
        let margin = self.inner.margin(time_s, mach).py()?;
        let dict = PyDict::new(py);
        dict.set_item("time_s", margin.time_s)?;
        dict.set_item("mach", margin.mach)?;
        dict.set_item("cp_m", margin.cp_m)?;
        dict.set_item("cg_m", margin.cg_m)?;
        dict.set_item("cn_alpha_per_rad", margin.cn_alpha_per_rad)?;
        dict.set_item("margin_cal", margin.margin_cal)?;
        Ok(dict)
    }

    /// hpr's own zero-lift drag coefficient C_D0 of the whole rocket, on its reference area
    /// (the drag a flight flies without ``drag_table`` or ``drag``).
    ///
    /// Args:
    ///     mach: the Mach number.
    ///     thrusting: True while a motor burns (the base drag falls).
    #[pyo3(signature = (mach, thrusting=false))]
    fn cd0(&self, mach: f64, thrusting: bool) -> PyResult<f64> {
        hpr_api::require_non_negative("a Mach number", mach, "").py()?;
        self.inner.cd0(mach, thrusting).py()
    }

    /// The dry rocket's centre of gravity, aft of the nose tip, m: the structure with its
    /// motors burnt out (the point RocketPy follows).
    #[getter]
    fn dry_cg_m(&self) -> f64 {
        Airframe::dry_cg_m(&self.inner)
    }

    /// The whole design as JSON text: parts, materials, motors, parachutes and overrides.
    /// ``Rocket.from_json`` (and ``Rocket.from_file`` on a ``.json`` file) reads it back.
    fn design_json(&self) -> PyResult<String> {
        self.inner.design_json().py()
    }

    /// The rocket's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_owned()
    }

    /// The airframe's outside diameter, m, as given.
    #[getter]
    fn diameter_m(&self) -> f64 {
        self.inner.diameter_m()
    }

    /// The reference diameter, m: the body's largest; the reference area is its circle.
    #[getter]
    fn reference_diameter_m(&self) -> f64 {
        self.inner.reference_diameter_m()
    }

    /// From the nose tip to the aft end, m.
    #[getter]
    fn length_m(&self) -> f64 {
        self.inner.body_length_m()
    }

    /// The motor configuration a design file was read in, or None.
    #[getter]
    fn configuration(&self) -> Option<String> {
        self.configuration.clone().or_else(|| self.inner.configuration().map(str::to_owned))
    }

    /// What reading a design file said: warnings, what isn't flown.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.inner.notes().to_vec()
    }

    /// The rocket drawn to scale from the side as SVG text (also written to ``path`` when
    /// given): the body's outline, each fin at its roll angle, inner tubes, motors, rings and
    /// masses dashed inside, lugs and buttons, the centre of gravity and centre of pressure at
    /// launch (Mach 0.3), and a caption with its length, diameter and static margin.
    ///
    /// Args:
    ///     path: a file to write the SVG to.
    #[pyo3(signature = (path=None))]
    fn draw(&self, path: Option<PathBuf>) -> PyResult<String> {
        text_to(path, draw_rocket(&self.inner).py()?.svg)
    }

    /// The drawing, for Jupyter.
    fn _repr_svg_(&self) -> PyResult<String> {
        Ok(draw_rocket(&self.inner).py()?.svg)
    }

    /// Pickles (and `copy.deepcopy`) through the design's JSON, so the rocket rebuilt flies
    /// the same flight to the bit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let rocket = slf.borrow();
        let state = RocketState {
            design_json: rocket.inner.design_json().py()?,
            file_drag: rocket.file_drag.clone(),
            configuration: rocket.configuration.clone(),
        };
        reduce_to(slf.get_type().as_any(), "_from_pickle", (state_json("a rocket", &state)?,))
    }

    /// The rocket `__reduce__` pickled.
    #[staticmethod]
    fn _from_pickle(state: &str) -> PyResult<Self> {
        let state: RocketState = read_state("a rocket", state)?;
        let inner = Rocket::from_json(&state.design_json).py()?;
        Ok(Self { inner, file_drag: state.file_drag, configuration: state.configuration })
    }

    fn __repr__(&self) -> String {
        let motors: Vec<&str> = self.inner.motors().iter().map(|mounted| mounted.motor.designation()).collect();
        format!(
            "Rocket({:?}, {} parts, {:.3} m long, {:.4} m across, motor {})",
            self.inner.name(),
            self.inner.components().len(),
            self.inner.body_length_m(),
            self.inner.diameter_m(),
            if motors.is_empty() { "none".to_owned() } else { motors.join(" + ") }
        )
    }
}

/// The engine's motor for a Python one, keeping the catalogue name a design's JSON records.
fn engine_motor(motor: &PyMotor) -> PyResult<Motor> {
    let mut engine_motor = Motor::new(motor.model(), motor.delay()).py()?;
    if let Some(name) = motor.catalog_name() {
        engine_motor = engine_motor.with_catalog_name(name);
    }
    Ok(engine_motor)
}

/// A fin set's count as Python gives it (any int), as the builder takes it.
fn fin_count(count: i64) -> PyResult<u32> {
    u32::try_from(count).map_err(|_| HprError::invalid(format!("a fin set needs at least one fin, got {count}"))).py()
}
