//! Static stability: where the centre of pressure is against the centre of gravity.

use hpr_api::Result;
use serde::Serialize;

use super::Rocket;

/// The static margin at one time and Mach number, at zero angle of attack.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margin {
    /// Time since launch, s.
    pub time_s: f64,
    /// Mach number.
    pub mach: f64,
    /// Centre of pressure aft of the nose tip, m (NaN for a rocket whose parts give no normal
    /// force at all, which has no centre of pressure).
    pub cp_m: f64,
    /// Centre of gravity aft of the nose tip, m.
    pub cg_m: f64,
    /// The whole rocket's normal-force slope on the reference area, per rad.
    pub cn_alpha_per_rad: f64,
    /// (CP − CG) over the reference diameter, calibres.
    pub margin_cal: f64,
}

impl Rocket {
    /// The margin at `time_s` since launch and `mach`: Barrowman's CP of every lifting part
    /// (Physics reference §4: X_cp = Σ X_i C_Nα,i / Σ C_Nα,i at α = 0, so without body lift) against the
    /// centre of gravity then.
    pub fn margin(&self, time_s: f64, mach: f64) -> Result<Margin> {
        hpr_api::require_non_negative("a Mach number", mach, "")?;
        let mass = self.mass_properties(time_s)?;
        let mut surfaces = Vec::new();
        self.lifting_surfaces(mach, 0.0, &mut surfaces);
        let cn: f64 = surfaces.iter().map(|s| s.cn_alpha_per_rad).sum();
        let moment: f64 = surfaces.iter().map(|s| s.cn_alpha_per_rad * s.cp_m).sum();
        let cp_m = if cn.abs() > 1e-12 { moment / cn } else { f64::NAN };
        Ok(Margin {
            time_s,
            mach,
            cp_m,
            cg_m: mass.cg_m,
            cn_alpha_per_rad: cn,
            margin_cal: (cp_m - mass.cg_m) / self.reference_diameter_m(),
        })
    }

    /// The static margin in calibres at `time_s` and `mach` (the book's Python chapter's
    /// `static_margin_cal(0.0, 0.3)`).
    pub fn static_margin_cal(&self, time_s: f64, mach: f64) -> Result<f64> {
        Ok(self.margin(time_s, mach)?.margin_cal)
    }
}
