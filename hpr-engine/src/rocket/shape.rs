//! The profiles of noses and transitions: which curve a part's radius follows along its length.

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

use hpr_api::{HprError, Result};
use serde::{Deserialize, Serialize};

/// The family of curve a nose or transition follows (the book's Shapes chapter).
///
/// Each is a profile `r(ξ)/R` for `ξ = x/L` from 0 (the tip, or a transition's small end) to 1
/// (the base), with one optional parameter (see [`Profile`]):
///
/// | shape | profile | parameter |
/// |---|---|---|
/// | `conical` | `ξ` | none |
/// | `ogive` | a circular arc through tip and base | radius ratio `p = L / x_c` ∈ (0, 1], 1 = tangent (default), → 0 = cone |
/// | `elliptical` | `√(ξ(2 − ξ))` | none |
/// | `power_series` | `ξⁿ` | exponent `n` ∈ (0, 1] (required) |
/// | `parabolic_series` | `ξ(2 − Kξ)/(2 − K)` | `K` ∈ [0, 1] (required) |
/// | `haack` | `√((θ − sin 2θ / 2 + C sin³θ)/π)`, `θ = acos(1 − 2ξ)` | `C` ∈ [0, 2/3], 0 = von Kármán (default), 1/3 = LV-Haack |
///
/// Sources: the curves as tabulated by Niskanen (OpenRocket technical documentation, 2013,
/// Appendix A) and Physics reference §4.1. The ogive's `x_c` is the axial position of the arc's
/// centre aft of the tip, so `p` means the same as OpenRocket's ogive shape parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NoseShape {
    /// A straight cone.
    Conical,
    /// A tangent or secant ogive.
    Ogive,
    /// Half an ellipse (an ellipsoid of revolution).
    Elliptical,
    /// A power series `ξⁿ`.
    PowerSeries,
    /// A parabolic series.
    ParabolicSeries,
    /// A Haack series (von Kármán, LV-Haack).
    Haack,
}

impl NoseShape {
    /// Every shape, in the order the docs list them.
    pub const ALL: [NoseShape; 6] = [
        NoseShape::Conical,
        NoseShape::Ogive,
        NoseShape::Elliptical,
        NoseShape::PowerSeries,
        NoseShape::ParabolicSeries,
        NoseShape::Haack,
    ];

    /// The shape's `snake_case` name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Conical => "conical",
            Self::Ogive => "ogive",
            Self::Elliptical => "elliptical",
            Self::PowerSeries => "power_series",
            Self::ParabolicSeries => "parabolic_series",
            Self::Haack => "haack",
        }
    }

    /// The parameter the shape takes when none is given, or `None` when it must be given
    /// (power and parabolic series) or has none (cone, ellipse: 0 is stored).
    pub fn default_parameter(self) -> Option<f64> {
        match self {
            Self::Conical | Self::Elliptical => Some(0.0),
            Self::Ogive => Some(1.0),
            Self::Haack => Some(0.0),
            Self::PowerSeries | Self::ParabolicSeries => None,
        }
    }
}

impl fmt::Display for NoseShape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for NoseShape {
    type Err = HprError;

    fn from_str(text: &str) -> Result<Self> {
        let wanted = hpr_models::normalise_choice(text);
        Self::ALL.into_iter().find(|shape| shape.name() == wanted).ok_or_else(|| {
            let names: Vec<_> = Self::ALL.iter().map(|shape| shape.name()).collect();
            HprError::invalid(format!("a shape must be one of {}, got `{text}`", names.join(", ")))
        })
    }
}

/// A shape with its parameter: the curve a nose or transition follows.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Profile {
    /// The family.
    pub shape: NoseShape,
    /// Its parameter (see [`NoseShape`]); 0 for shapes without one.
    pub parameter: f64,
}

impl Profile {
    /// The profile of `shape` with `parameter`, or the shape's default; refuses a parameter
    /// outside the shape's range or a missing one the shape needs.
    pub fn new(shape: NoseShape, parameter: Option<f64>) -> Result<Self> {
        let parameter = match (parameter, shape.default_parameter()) {
            (Some(value), _) => value,
            (None, Some(value)) => value,
            (None, None) => {
                let what = if shape == NoseShape::PowerSeries { "an exponent" } else { "a K" };
                return Err(HprError::invalid(format!(
                    "a {shape} shape needs a parameter ({what} from 0 to 1), got none"
                )));
            }
        };
        let profile = Self { shape, parameter };
        profile.check()?;
        Ok(profile)
    }

    /// Checks the parameter against the shape's range.
    pub fn check(&self) -> Result<()> {
        let p = self.parameter;
        let (ok, range) = match self.shape {
            NoseShape::Conical | NoseShape::Elliptical => (p.is_finite(), "any number (it is not used)"),
            NoseShape::Ogive => (p > 0.0 && p <= 1.0, "a radius ratio above 0 and at most 1"),
            NoseShape::PowerSeries => (p > 0.0 && p <= 1.0, "an exponent above 0 and at most 1"),
            NoseShape::ParabolicSeries => ((0.0..=1.0).contains(&p), "a K from 0 to 1"),
            NoseShape::Haack => ((0.0..=2.0 / 3.0).contains(&p), "a C from 0 to 2/3"),
        };
        if ok {
            Ok(())
        } else {
            Err(HprError::invalid(format!("a {} shape's parameter must be {range}, got {p}", self.shape)))
        }
    }

    /// The radius as a fraction of the base radius at `xi` = x/L (0 at the tip, 1 at the
    /// base), for a part of fineness `length_over_radius` = L/R (only the ogive needs it).
    pub fn radius_fraction(&self, xi: f64, length_over_radius: f64) -> f64 {
        let xi = xi.clamp(0.0, 1.0);
        let fraction = match self.shape {
            NoseShape::Conical => xi,
            NoseShape::Ogive => ogive_fraction(xi, self.parameter, length_over_radius),
            NoseShape::Elliptical => (xi * (2.0 - xi)).sqrt(),
            NoseShape::PowerSeries => xi.powf(self.parameter),
            NoseShape::ParabolicSeries => {
                let k = self.parameter;
                xi * (2.0 - k * xi) / (2.0 - k)
            }
            NoseShape::Haack => {
                let theta = (1.0 - 2.0 * xi).clamp(-1.0, 1.0).acos();
                let s = theta.sin();
                ((theta - 0.5 * (2.0 * theta).sin() + self.parameter * s * s * s) / PI).max(0.0).sqrt()
            }
        };
        fraction.clamp(0.0, 1.0)
    }
}

/// A circular arc through the tip (0, 0) and the base (L, R) whose centre lies `L/p` aft of the
/// tip, below the axis. In units of R, with `l` = L/R: the centre is at (l/p, −y₀) with
/// y₀ = (2l²/p − l² − 1)/2 from the two points being on the circle; p = 1 puts the centre at
/// the base (the tangent ogive), p → 0 flattens the arc to the cone.
fn ogive_fraction(xi: f64, p: f64, l: f64) -> f64 {
    if p < 1e-3 {
        return xi;
    }
    let xc = l / p;
    let y0 = (2.0 * l * l / p - l * l - 1.0) / 2.0;
    let rho2 = xc * xc + y0 * y0;
    let dx = xc - xi * l;
    (rho2 - dx * dx).max(0.0).sqrt() - y0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_in_any_case_with_spaces_or_hyphens() {
        assert_eq!("Power Series".parse::<NoseShape>().unwrap(), NoseShape::PowerSeries);
        assert_eq!("parabolic-series".parse::<NoseShape>().unwrap(), NoseShape::ParabolicSeries);
        assert_eq!(" OGIVE ".parse::<NoseShape>().unwrap(), NoseShape::Ogive);
        let error = "bullet".parse::<NoseShape>().unwrap_err();
        assert_eq!(
            error.to_string(),
            "a shape must be one of conical, ogive, elliptical, power_series, parabolic_series, haack, got `bullet`"
        );
    }

    #[test]
    fn every_profile_runs_from_tip_to_base() {
        for shape in NoseShape::ALL {
            let profile = Profile::new(shape, Some(0.5)).unwrap();
            assert!(profile.radius_fraction(0.0, 6.0).abs() < 1e-9, "{shape}");
            assert!((profile.radius_fraction(1.0, 6.0) - 1.0).abs() < 1e-9, "{shape}");
        }
    }

    #[test]
    fn the_tangent_ogive_meets_the_base_at_zero_slope() {
        let profile = Profile::new(NoseShape::Ogive, None).unwrap();
        let l = 6.0;
        let near = profile.radius_fraction(1.0 - 1e-4, l);
        // Slope d(r/R)/dξ near the base is ~0 for a tangent ogive, so the fall is second order.
        assert!((1.0 - near) < 1e-6, "{near}");
        // Mid-length value of the tangent ogive: ρ = (R² + L²)/(2R), r = √(ρ² − (L − x)²) + R − ρ.
        let rho = (1.0 + l * l) / 2.0;
        let expected = (rho * rho - (l / 2.0) * (l / 2.0)).sqrt() + 1.0 - rho;
        assert!((profile.radius_fraction(0.5, l) - expected).abs() < 1e-12);
    }

    #[test]
    fn a_parameter_out_of_range_is_refused() {
        let error = Profile::new(NoseShape::Haack, Some(1.0)).unwrap_err();
        assert_eq!(error.to_string(), "a haack shape's parameter must be a C from 0 to 2/3, got 1");
        let error = Profile::new(NoseShape::PowerSeries, None).unwrap_err();
        assert_eq!(error.to_string(), "a power_series shape needs a parameter (an exponent from 0 to 1), got none");
    }
}
