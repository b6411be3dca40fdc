//! The flight's state vector and the attitude algebra on it.
//!
//! State order (RocketPy's, Physics reference §3.2): position of the centre of mass in the launch
//! east-north-up frame (m), its velocity (m/s), the attitude quaternion body → launch (scalar
//! first) and the body rates ω₁, ω₂, ω₃ (rad/s, body axes, b₃ toward the nose).

use hpr_api::Vector3;
use nalgebra::Matrix3;

use super::integrator::StateVector;

/// Index of the first position component.
pub const POSITION: usize = 0;
/// Index of the first velocity component.
pub const VELOCITY: usize = 3;
/// Index of the quaternion's scalar part.
pub const QUATERNION: usize = 6;
/// Index of the first body rate.
pub const RATES: usize = 10;

/// The position, m (launch ENU).
pub fn position(y: &StateVector) -> Vector3 {
    Vector3::new(y[POSITION], y[POSITION + 1], y[POSITION + 2])
}

/// The velocity, m/s (launch ENU).
pub fn velocity(y: &StateVector) -> Vector3 {
    Vector3::new(y[VELOCITY], y[VELOCITY + 1], y[VELOCITY + 2])
}

/// The body rates, rad/s (body axes).
pub fn rates(y: &StateVector) -> Vector3 {
    Vector3::new(y[RATES], y[RATES + 1], y[RATES + 2])
}

/// The quaternion (e₀, e₁, e₂, e₃), normalised (the state's own drifts slightly off unit length
/// between renormalisations, as RocketPy's does).
pub fn quaternion(y: &StateVector) -> [f64; 4] {
    let q = [y[QUATERNION], y[QUATERNION + 1], y[QUATERNION + 2], y[QUATERNION + 3]];
    let norm = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    if norm > 0.0 {
        [q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm]
    } else {
        [1.0, 0.0, 0.0, 0.0]
    }
}

/// The rotation matrix K, body → launch, of a unit quaternion (Physics reference §3.1).
pub fn body_to_launch(e: &[f64; 4]) -> Matrix3<f64> {
    let [e0, e1, e2, e3] = *e;
    Matrix3::new(
        1.0 - 2.0 * (e2 * e2 + e3 * e3),
        2.0 * (e1 * e2 - e0 * e3),
        2.0 * (e1 * e3 + e0 * e2),
        2.0 * (e1 * e2 + e0 * e3),
        1.0 - 2.0 * (e1 * e1 + e3 * e3),
        2.0 * (e2 * e3 - e0 * e1),
        2.0 * (e1 * e3 - e0 * e2),
        2.0 * (e2 * e3 + e0 * e1),
        1.0 - 2.0 * (e1 * e1 + e2 * e2),
    )
}

/// ė = ½ e ⊗ (0, ω) (Physics reference §3.1).
pub fn quaternion_rate(e: &[f64; 4], omega: &Vector3) -> [f64; 4] {
    let [e0, e1, e2, e3] = *e;
    let (w1, w2, w3) = (omega.x, omega.y, omega.z);
    [
        -0.5 * (w1 * e1 + w2 * e2 + w3 * e3),
        0.5 * (w1 * e0 + w3 * e2 - w2 * e3),
        0.5 * (w2 * e0 - w3 * e1 + w1 * e3),
        0.5 * (w3 * e0 + w2 * e1 - w1 * e2),
    ]
}

/// The attitude of a rail at `inclination_rad` above the horizon toward `heading_rad` (clockwise
/// from north): a turn about east by (inclination − 90°) that tips the axis north, then about up
/// by −heading. Its body axis b₃ is (cos i sin h, cos i cos h, sin i) in ENU.
pub fn rail_attitude(inclination_rad: f64, heading_rad: f64) -> [f64; 4] {
    let tilt = 0.5 * (inclination_rad - std::f64::consts::FRAC_PI_2);
    let turn = -0.5 * heading_rad;
    // q_z(turn) ⊗ q_x(tilt) with q_x = (cos, sin, 0, 0) and q_z = (cos, 0, 0, sin).
    let (ct, st) = (tilt.cos(), tilt.sin());
    let (cz, sz) = (turn.cos(), turn.sin());
    [cz * ct, cz * st, sz * st, sz * ct]
}

/// The attitude's pitch above the horizon and heading clockwise from north, rad, of the body axis.
pub fn axis_angles(k: &Matrix3<f64>) -> (f64, f64) {
    let axis = k.column(2);
    let pitch = axis[2].clamp(-1.0, 1.0).asin();
    let heading = axis[0].atan2(axis[1]).rem_euclid(std::f64::consts::TAU);
    (pitch, heading)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rail_attitude_points_the_axis_along_the_rail() {
        for (inclination_deg, heading_deg) in [(85.0, 90.0), (80.0, 0.0), (90.0, 0.0), (60.0, 217.0)] {
            let (i, h) = (f64::to_radians(inclination_deg), f64::to_radians(heading_deg));
            let k = body_to_launch(&rail_attitude(i, h));
            let axis = k.column(2);
            let expected = [i.cos() * h.sin(), i.cos() * h.cos(), i.sin()];
            for c in 0..3 {
                assert!((axis[c] - expected[c]).abs() < 1e-12, "{inclination_deg} {heading_deg}: {axis:?}");
            }
            assert!((k.determinant() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn the_quaternion_rate_turns_about_the_body_axis() {
        // A spin about b₃ at 1 rad/s for a short time rotates b₁ toward b₂.
        let e = [1.0, 0.0, 0.0, 0.0];
        let rate = quaternion_rate(&e, &Vector3::new(0.0, 0.0, 1.0));
        let dt = 1e-6;
        let moved = [e[0] + rate[0] * dt, e[1] + rate[1] * dt, e[2] + rate[2] * dt, e[3] + rate[3] * dt];
        let b1 = body_to_launch(&moved).column(0).into_owned();
        assert!((b1.y - dt).abs() < 1e-12, "{b1:?}");
    }
}
