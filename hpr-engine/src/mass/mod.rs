//! Mass properties of the rocket's parts: each part as a [`MassElement`] (mass, centre, inertia
//! about its own centre), summed with the parallel-axis theorem.
//!
//! Every solid of revolution (noses, shells, transitions) is cut into thin annular slices along
//! its length; tubes, rings and packed masses are single annular cylinders; fins are flat plates
//! integrated over their outline. Inertia formulas are the standard ones for a hollow circular
//! cylinder about its centre, `I_axial = m(r_o² + r_i²)/2`, `I_transverse = m((r_o² + r_i²)/4 +
//! L²/12)` (J. L. Meriam & L. G. Kraige, *Engineering Mechanics: Dynamics*, Appendix B), and
//! the parallel-axis theorem `I = I_c + m d²`. The rocket is taken as axisymmetric: one
//! transverse inertia stands for both lateral axes, exact for three or more fins or motors
//! spaced evenly, and their average for one or two.

mod element;
mod fins;

pub use element::{MassElement, MassSum};
pub(crate) use fins::fin_set_element;
