//! The Dormand–Prince 5(4) embedded Runge–Kutta pair with its continuous extension.
//!
//! Source: J. R. Dormand and P. J. Prince, "A family of embedded Runge–Kutta formulae",
//! J. Comput. Appl. Math. 6 (1980) 19–26 (the tableau, Physics reference §8.1); the 4th-order dense
//! output is Shampine's (L. F. Shampine, "Some practical Runge–Kutta formulas", Math. Comp. 46
//! (1986) 135–150) in the form of Hairer, Nørsett and Wanner, *Solving Ordinary Differential
//! Equations I*, 2nd ed., §II.6. Step-size control as §II.4 and Physics reference §8.1: a mixed
//! absolute/relative RMS error norm, a safety factor of 0.9 and growth limited to [0.2, 10].
//!
//! The stepper works on fixed-size arrays so a step allocates nothing. It knows nothing of
//! rockets: the flight gives it a right-hand side and keeps the phases and events.

use hpr_api::{HprError, Result};

/// The number of state components (position, velocity, quaternion, body rates).
pub const STATE_LEN: usize = 13;

/// A state vector.
pub type StateVector = [f64; STATE_LEN];

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;

const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
// The 5th-order weights are the last row of the tableau (FSAL).
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Error weights: 5th-order minus 4th-order weights.
const E1: f64 = B1 - 5179.0 / 57600.0;
const E3: f64 = B3 - 7571.0 / 16695.0;
const E4: f64 = B4 - 393.0 / 640.0;
const E5: f64 = B5 - -92097.0 / 339200.0;
const E6: f64 = B6 - 187.0 / 2100.0;
const E7: f64 = -1.0 / 40.0;
// Shampine's continuous-extension weights (Hairer et al. §II.6, the `d` row).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// An error norm below which 0.9·norm^(−1/5) exceeds the growth cap of 10 (its bound is
/// 0.09⁵ = 5.9049e-6; this one, a hundredth lower, is far past the power's rounding).
const GROWTH_CAPPED_BELOW: f64 = 5.9e-6;

/// Error tolerances: a relative one for every component and an absolute one per component.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub relative: f64,
    /// Absolute tolerance of each component, in its own unit.
    pub absolute: StateVector,
}

/// One accepted step: its ends, its derivatives and the coefficients of its interpolant.
/// [`attempt_step`] writes it in place (a flight keeps two and writes each step over the
/// older), so a step is neither allocated nor copied; the default is an empty one to write over.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Step {
    /// The step's start time, s.
    pub t0: f64,
    /// Its length, s.
    pub h: f64,
    /// The state at the start.
    pub y0: StateVector,
    /// The state at the end.
    pub y1: StateVector,
    /// The derivative at the end (the next step's first stage).
    pub f1: StateVector,
    /// The stages k1, k3, k4, k5 and k6 (k2 has no weight, k7 is `f1`): the continuous
    /// extension is made from them when a time inside the step is asked, which few steps are.
    stages: [StateVector; 5],
}

impl Step {
    /// The step's end time, s.
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// The state at `t` inside the step, from the 4th-order continuous extension.
    pub fn interpolate(&self, t: f64) -> StateVector {
        let theta = if self.h == 0.0 { 1.0 } else { ((t - self.t0) / self.h).clamp(0.0, 1.0) };
        let one_minus = 1.0 - theta;
        let h = self.h;
        let [k1, k3, k4, k5, k6] = &self.stages;
        let k7 = &self.f1;
        let mut y = [0.0; STATE_LEN];
        for (i, value) in y.iter_mut().enumerate() {
            let r2 = self.y1[i] - self.y0[i];
            let r3 = h * k1[i] - r2;
            let r4 = r2 - h * k7[i] - r3;
            let r5 = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
            *value = self.y0[i] + theta * (r2 + one_minus * (r3 + theta * (r4 + one_minus * r5)));
        }
        y
    }
}

/// What one attempt at a step came to.
#[derive(Debug)]
pub enum Attempt {
    /// The step met the tolerance and is written in the [`Step`] given; the next step should
    /// try `next_h`.
    Accepted {
        /// The suggested next step length, s.
        next_h: f64,
    },
    /// The error was too large; retry with `retry_h`.
    Rejected {
        /// The step length to retry with, s.
        retry_h: f64,
    },
}

/// How many components lead the state vector that move when the attitude is held (on the rail
/// and under canopy): the position and the velocity.
pub const TRANSLATION_LEN: usize = 6;

/// How many components lead the state vector that move when the velocity is held as well (at
/// the terminal velocity under canopy, where the velocity is set from the position): the
/// position.
pub const POSITION_LEN: usize = 3;

/// Tries one step of length `h` from `(t0, y0)` whose derivative there is `f0`, its arithmetic
/// on the first `MOVING` components: [`STATE_LEN`] moves them all; [`TRANSLATION_LEN`] is for a
/// state whose components from there on have a derivative of exactly +0 at every stage (`rhs`
/// writes 0.0 there and `f0` holds 0.0, as on the rail and under canopy): their arithmetic is
/// left out and what it would give is written instead (each such component plus +0, no
/// error), so the step is the same bit for bit as with [`STATE_LEN`]. The count is a constant
/// so the loops unroll.
///
/// `rhs(t, y, dy)` writes the derivative; an error from it (a model that refused) ends the
/// flight, as a trial step's answers are part of the flight's. The stages are worked out in
/// `out`, which holds the step when it is accepted (and is left part-written otherwise).
pub fn attempt_step<const MOVING: usize, F>(
    rhs: &mut F,
    t0: f64,
    y0: &StateVector,
    f0: &StateVector,
    h: f64,
    tolerances: &Tolerances,
    out: &mut Step,
) -> Result<Attempt>
where
    F: FnMut(f64, &StateVector, &mut StateVector) -> Result<()>,
{
    // A count past the state's length is refused when the program is compiled.
    const { assert!(MOVING <= STATE_LEN, "a step moves at most the state's components") };
    if !(h.is_finite() && h > 0.0) {
        return Err(HprError::Integration(format!("the step length must be a positive number, got {h} s at {t0} s")));
    }
    let mut k2 = [0.0; STATE_LEN];
    let mut y = [0.0; STATE_LEN];
    let Step { y1, f1: k7, stages, .. } = out;
    let [k1, k3, k4, k5, k6] = stages;
    *k1 = *f0;

    combine::<1, MOVING>(&mut y, y0, h, [A21], [&*k1]);
    rhs(t0 + C2 * h, &y, &mut k2)?;
    combine::<2, MOVING>(&mut y, y0, h, [A31, A32], [&*k1, &k2]);
    rhs(t0 + C3 * h, &y, k3)?;
    combine::<3, MOVING>(&mut y, y0, h, [A41, A42, A43], [&*k1, &k2, &*k3]);
    rhs(t0 + C4 * h, &y, k4)?;
    combine::<4, MOVING>(&mut y, y0, h, [A51, A52, A53, A54], [&*k1, &k2, &*k3, &*k4]);
    rhs(t0 + C5 * h, &y, k5)?;
    combine::<5, MOVING>(&mut y, y0, h, [A61, A62, A63, A64, A65], [&*k1, &k2, &*k3, &*k4, &*k5]);
    rhs(t0 + h, &y, k6)?;
    combine::<5, MOVING>(y1, y0, h, [B1, B3, B4, B5, B6], [&*k1, &*k3, &*k4, &*k5, &*k6]);
    rhs(t0 + h, y1, k7)?;

    // A held component's error is h·Σ e_j·0 = ±0, whose square adds nothing to the sum.
    let mut sum = 0.0;
    for i in 0..MOVING {
        let error = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        let scale = tolerances.absolute[i] + tolerances.relative * y0[i].abs().max(y1[i].abs());
        let ratio = error / scale;
        sum += ratio * ratio;
    }
    let norm = (sum / STATE_LEN as f64).sqrt();
    if !norm.is_finite() {
        return Err(HprError::Integration(format!(
            "the state stopped being finite in the step from {t0} s to {} s",
            t0 + h
        )));
    }
    if norm > 1.0 {
        let factor = (0.9 * norm.powf(-0.2)).clamp(0.2, 1.0);
        return Ok(Attempt::Rejected { retry_h: h * factor });
    }
    // Below `GROWTH_CAPPED_BELOW` the factor is the cap whatever the power gives, and the power
    // (a tenth of the stepper's own time) is left out.
    let factor = if norm < GROWTH_CAPPED_BELOW { 10.0 } else { (0.9 * norm.powf(-0.2)).clamp(0.2, 10.0) };

    out.t0 = t0;
    out.h = h;
    out.y0 = *y0;
    Ok(Attempt::Accepted { next_h: h * factor })
}

/// `out = y + h Σ a_j k_j`, the sum taken in the order given, on the first `MOVING`
/// components; on the rest, whose k are +0, the sum is +0 (0 plus each a_j·0, a zero of either
/// sign) and h·0 is +0, so `out` is `y + 0.0` (a −0 turned +0, as the full sum turns it). The
/// numbers of terms and components are constants, so the loops unroll: this runs six times a
/// step.
fn combine<const N: usize, const MOVING: usize>(
    out: &mut StateVector,
    y: &StateVector,
    h: f64,
    a: [f64; N],
    k: [&StateVector; N],
) {
    for i in 0..MOVING {
        let mut sum = 0.0;
        for j in 0..N {
            sum += a[j] * k[j][i];
        }
        out[i] = y[i] + h * sum;
    }
    for i in MOVING..STATE_LEN {
        out[i] = y[i] + 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What an attempt came to, with the step it wrote when it was accepted.
    #[derive(Debug)]
    enum Tried {
        Accepted { step: Box<Step>, next_h: f64 },
        Rejected { retry_h: f64 },
    }

    fn try_step<const MOVING: usize, F>(
        rhs: &mut F,
        t0: f64,
        y0: &StateVector,
        f0: &StateVector,
        h: f64,
        tolerances: &Tolerances,
    ) -> Result<Tried>
    where
        F: FnMut(f64, &StateVector, &mut StateVector) -> Result<()>,
    {
        let mut step = Box::<Step>::default();
        Ok(match attempt_step::<MOVING, F>(rhs, t0, y0, f0, h, tolerances, &mut step)? {
            Attempt::Accepted { next_h } => Tried::Accepted { step, next_h },
            Attempt::Rejected { retry_h } => Tried::Rejected { retry_h },
        })
    }

    fn exponential(_t: f64, y: &StateVector, dy: &mut StateVector) -> Result<()> {
        for i in 0..STATE_LEN {
            dy[i] = y[i] * (1.0 + i as f64 * 0.1);
        }
        Ok(())
    }

    fn loose() -> Tolerances {
        Tolerances { relative: 1.0, absolute: [1.0; STATE_LEN] }
    }

    #[test]
    fn one_step_is_fifth_order_and_the_interpolant_fourth() {
        let y0 = [1.0; STATE_LEN];
        let mut f0 = [0.0; STATE_LEN];
        exponential(0.0, &y0, &mut f0).unwrap();
        let mut errors = Vec::new();
        let mut mid_errors = Vec::new();
        for h in [0.2, 0.1] {
            let Tried::Accepted { step, .. } =
                try_step::<STATE_LEN, _>(&mut exponential, 0.0, &y0, &f0, h, &loose()).unwrap()
            else {
                panic!("a loose tolerance accepts")
            };
            errors.push((step.y1[0] - h.exp()).abs());
            mid_errors.push((step.interpolate(0.37 * h)[0] - (0.37 * h).exp()).abs());
        }
        // Local error of a 5th-order step falls as h⁶; the interpolant's as h⁵.
        let step_order = (errors[0] / errors[1]).log2();
        let dense_order = (mid_errors[0] / mid_errors[1]).log2();
        assert!(step_order > 5.5, "step order {step_order}");
        assert!(dense_order > 4.5, "dense order {dense_order}");
        assert!(mid_errors[1] < 1e-8, "interpolant error {}", mid_errors[1]);
    }

    #[test]
    fn the_interpolant_meets_both_ends() {
        let y0 = [2.0; STATE_LEN];
        let mut f0 = [0.0; STATE_LEN];
        exponential(0.0, &y0, &mut f0).unwrap();
        let Tried::Accepted { step, .. } =
            try_step::<STATE_LEN, _>(&mut exponential, 1.0, &y0, &f0, 0.3, &loose()).unwrap()
        else {
            panic!("a loose tolerance accepts")
        };
        assert_eq!(step.interpolate(1.0), y0);
        for i in 0..STATE_LEN {
            assert!((step.interpolate(1.3)[i] - step.y1[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn below_the_capped_norm_the_power_gives_the_cap_too() {
        for norm in [GROWTH_CAPPED_BELOW, 0.999 * GROWTH_CAPPED_BELOW, 1e-9, 1e-300] {
            assert_eq!((0.9 * f64::powf(norm, -0.2)).clamp(0.2, 10.0), 10.0, "{norm}");
        }
        // and just above the true bound the power is below the cap, so the constant is not loose.
        assert!(0.9 * f64::powf(1.001 * 5.9049e-6, -0.2) < 10.0);
    }

    /// Position and velocity move; the attitude and rates are held (derivative +0), one of
    /// them at −0 to start.
    fn held_attitude(_t: f64, y: &StateVector, dy: &mut StateVector) -> Result<()> {
        for i in 0..TRANSLATION_LEN {
            dy[i] = -0.3 * y[i] + (i as f64) * y[(i + 3) % TRANSLATION_LEN].sin();
        }
        for d in dy.iter_mut().skip(TRANSLATION_LEN) {
            *d = 0.0;
        }
        Ok(())
    }

    #[test]
    fn a_translation_step_is_the_full_step_bit_for_bit() {
        let mut y0 = [0.0; STATE_LEN];
        for (i, v) in y0.iter_mut().enumerate() {
            *v = 0.7 + 0.13 * i as f64;
        }
        y0[8] = -0.0;
        let mut f0 = [0.0; STATE_LEN];
        held_attitude(0.0, &y0, &mut f0).unwrap();
        let tolerances = Tolerances { relative: 1e-8, absolute: [1e-6; STATE_LEN] };
        for h in [1e-3, 0.05, 0.4, 3.0] {
            let full = try_step::<STATE_LEN, _>(&mut held_attitude, 0.5, &y0, &f0, h, &tolerances).unwrap();
            let held = try_step::<TRANSLATION_LEN, _>(&mut held_attitude, 0.5, &y0, &f0, h, &tolerances).unwrap();
            match (full, held) {
                (Tried::Accepted { step: a, next_h: ha }, Tried::Accepted { step: b, next_h: hb }) => {
                    assert_eq!(ha.to_bits(), hb.to_bits(), "h {h}");
                    let bits = |s: &Step| {
                        let mut all: Vec<u64> = s.y1.iter().chain(&s.f1).map(|v| v.to_bits()).collect();
                        for t in [0.1, 0.5, 0.9] {
                            all.extend(s.interpolate(s.t0 + t * s.h).iter().map(|v| v.to_bits()));
                        }
                        all
                    };
                    assert_eq!(bits(&a), bits(&b), "h {h}");
                }
                (Tried::Rejected { retry_h: a }, Tried::Rejected { retry_h: b }) => {
                    assert_eq!(a.to_bits(), b.to_bits(), "h {h}")
                }
                (a, b) => panic!("h {h}: {a:?} against {b:?}"),
            }
        }
    }

    /// Only the position moves; the velocity, attitude and rates are held (derivative +0).
    fn held_velocity(_t: f64, y: &StateVector, dy: &mut StateVector) -> Result<()> {
        for i in 0..POSITION_LEN {
            dy[i] = -0.3 * y[i] + (i as f64) * y[(i + 1) % POSITION_LEN].sin() + y[POSITION_LEN + i];
        }
        for d in dy.iter_mut().skip(POSITION_LEN) {
            *d = 0.0;
        }
        Ok(())
    }

    #[test]
    fn a_position_step_is_the_full_step_bit_for_bit() {
        let mut y0 = [0.0; STATE_LEN];
        for (i, v) in y0.iter_mut().enumerate() {
            *v = 0.4 + 0.11 * i as f64;
        }
        y0[4] = -0.0;
        let mut f0 = [0.0; STATE_LEN];
        held_velocity(0.0, &y0, &mut f0).unwrap();
        let tolerances = Tolerances { relative: 1e-8, absolute: [1e-6; STATE_LEN] };
        for h in [1e-3, 0.05, 0.4, 3.0] {
            let full = try_step::<STATE_LEN, _>(&mut held_velocity, 0.5, &y0, &f0, h, &tolerances).unwrap();
            let held = try_step::<POSITION_LEN, _>(&mut held_velocity, 0.5, &y0, &f0, h, &tolerances).unwrap();
            match (full, held) {
                (Tried::Accepted { step: a, next_h: ha }, Tried::Accepted { step: b, next_h: hb }) => {
                    assert_eq!(ha.to_bits(), hb.to_bits(), "h {h}");
                    let bits = |s: &Step| s.y1.iter().chain(&s.f1).map(|v| v.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&a), bits(&b), "h {h}");
                }
                (Tried::Rejected { retry_h: a }, Tried::Rejected { retry_h: b }) => {
                    assert_eq!(a.to_bits(), b.to_bits(), "h {h}")
                }
                (a, b) => panic!("h {h}: {a:?} against {b:?}"),
            }
        }
    }

    #[test]
    fn a_tight_tolerance_rejects_a_long_step() {
        let y0 = [1.0; STATE_LEN];
        let mut f0 = [0.0; STATE_LEN];
        exponential(0.0, &y0, &mut f0).unwrap();
        let tight = Tolerances { relative: 1e-10, absolute: [1e-10; STATE_LEN] };
        match try_step::<STATE_LEN, _>(&mut exponential, 0.0, &y0, &f0, 1.0, &tight).unwrap() {
            Tried::Rejected { retry_h } => assert!((0.2..1.0).contains(&retry_h)),
            Tried::Accepted { .. } => panic!("a 1 s step of e^t at 1e-10 must be rejected"),
        }
    }
}
