//! The canopy types a parachute can be, with their drag coefficients.

use std::fmt;
use std::str::FromStr;

use hpr_api::HprError;
use serde::{Deserialize, Serialize};

use crate::normalise_choice;

/// A parachute canopy's construction, which sets its drag coefficient on its nominal area.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum Canopy {
    /// Flat circular: a flat disc of gores, the common hobby parachute.
    #[default]
    FlatCircular,
    /// Conical.
    Conical,
    /// Biconical.
    Biconical,
    /// Triconical (polyconical).
    Triconical,
    /// Extended skirt, 10 % flat.
    ExtendedSkirt10Flat,
    /// Extended skirt, 14.3 % full.
    ExtendedSkirt14Full,
    /// Hemispherical.
    Hemispherical,
    /// Annular.
    Annular,
    /// Cross (cruciform).
    Cross,
    /// Flat ribbon.
    FlatRibbon,
    /// Conical ribbon.
    ConicalRibbon,
    /// Ringslot.
    Ringslot,
    /// Ringsail.
    Ringsail,
}

/// What hpr knows of one canopy type.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CanopyInfo {
    /// The type.
    #[serde(skip)]
    pub canopy: Canopy,
    /// Its stable `snake_case` name.
    pub name: &'static str,
    /// A name for people.
    pub display_name: &'static str,
    /// The drag coefficient hpr uses, on the nominal area π D₀²/4.
    pub cd0: f64,
    /// The lowest C_D0 of Knacke's range.
    pub cd0_min: f64,
    /// The highest C_D0 of Knacke's range.
    pub cd0_max: f64,
}

// The table of `canopies`, in the spec's order.
const CANOPIES: [CanopyInfo; 13] = [
    info(Canopy::FlatCircular, "flat_circular", "Flat circular", 0.78, 0.75, 0.80),
    info(Canopy::Conical, "conical", "Conical", 0.83, 0.75, 0.90),
    info(Canopy::Biconical, "biconical", "Biconical", 0.84, 0.75, 0.92),
    info(Canopy::Triconical, "triconical", "Triconical (polyconical)", 0.88, 0.80, 0.96),
    info(Canopy::ExtendedSkirt10Flat, "extended_skirt10_flat", "Extended skirt, 10% flat", 0.83, 0.78, 0.87),
    info(Canopy::ExtendedSkirt14Full, "extended_skirt14_full", "Extended skirt, 14.3% full", 0.825, 0.75, 0.90),
    info(Canopy::Hemispherical, "hemispherical", "Hemispherical", 0.70, 0.62, 0.77),
    info(Canopy::Annular, "annular", "Annular", 0.90, 0.85, 0.95),
    info(Canopy::Cross, "cross", "Cross", 0.72, 0.60, 0.85),
    info(Canopy::FlatRibbon, "flat_ribbon", "Flat ribbon", 0.475, 0.45, 0.50),
    info(Canopy::ConicalRibbon, "conical_ribbon", "Conical ribbon", 0.525, 0.50, 0.55),
    info(Canopy::Ringslot, "ringslot", "Ringslot", 0.60, 0.56, 0.65),
    info(Canopy::Ringsail, "ringsail", "Ringsail", 0.825, 0.75, 0.90),
];

const fn info(
    canopy: Canopy,
    name: &'static str,
    display_name: &'static str,
    cd0: f64,
    cd0_min: f64,
    cd0_max: f64,
) -> CanopyInfo {
    CanopyInfo { canopy, name, display_name, cd0, cd0_min, cd0_max }
}

/// Every canopy type, in the order of the spec's list, with its drag coefficient C_D0 on the
/// nominal (constructed) area S₀ = π D₀²/4, from T. W. Knacke, *Parachute Recovery Systems
/// Design Manual*, NWC TP 6575 (1991), Tables 5-1 (solid textile canopies) and 5-2 (slotted
/// canopies), as Physics reference §6.1 transcribes them. The coefficient used is about the middle of
/// Knacke's range (the Physics reference's "typical"), not a value of his; the cross and ringslot ranges
/// could not be checked against the manual itself. Knacke's values are for steady descent at
/// low Mach number; porosity, suspension-line length and wear move a real canopy within (or
/// beyond) the range.
///
/// Hobby vendors often quote C_D on the inflated projected area, which is smaller, so their C_D
/// is larger: C_D,p = C_D0 (D₀/D_p)², and with D_p/D₀ ≈ 0.66 a hemispherical canopy's 0.70
/// becomes 1.6 (Physics reference §6.1; the ratio is unconfirmed). A vendor's number goes in
/// `drag_coefficient` only with the diameter that matches it.
pub fn canopies() -> &'static [CanopyInfo] {
    &CANOPIES
}

impl Canopy {
    /// What hpr knows of this type.
    pub fn info(self) -> &'static CanopyInfo {
        // Every variant has exactly one row; the test below walks them all.
        CANOPIES.iter().find(|row| row.canopy == self).unwrap_or(&CANOPIES[0])
    }

    /// The stable `snake_case` name.
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// The drag coefficient on the nominal area.
    pub fn cd0(self) -> f64 {
        self.info().cd0
    }

    /// The type named `text`, in any case, with spaces or hyphens for underscores.
    pub fn from_name(text: &str) -> Result<Self, HprError> {
        let wanted = normalise_choice(text);
        CANOPIES.iter().find(|row| row.name == wanted).map(|row| row.canopy).ok_or_else(|| {
            let names: Vec<&str> = CANOPIES.iter().map(|row| row.name).collect();
            HprError::NotFound(format!("no canopy named `{text}`; the canopies are: {}", names.join(", ")))
        })
    }
}

impl FromStr for Canopy {
    type Err = HprError;

    fn from_str(text: &str) -> Result<Self, HprError> {
        Self::from_name(text)
    }
}

impl TryFrom<String> for Canopy {
    type Error = HprError;

    fn try_from(text: String) -> Result<Self, HprError> {
        Self::from_name(&text)
    }
}

impl From<Canopy> for String {
    fn from(canopy: Canopy) -> Self {
        canopy.name().to_string()
    }
}

impl fmt::Display for Canopy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_type_has_one_row_with_its_coefficient_inside_its_range() {
        assert_eq!(canopies().len(), 13);
        for row in canopies() {
            assert_eq!(row.canopy.info().name, row.name);
            assert_eq!(Canopy::from_name(row.name).unwrap(), row.canopy);
            assert!(row.cd0_min <= row.cd0 && row.cd0 <= row.cd0_max, "{}", row.name);
            assert!((row.cd0 - 0.5 * (row.cd0_min + row.cd0_max)).abs() < 0.006, "{} is mid-range", row.name);
        }
    }

    #[test]
    fn the_spec_names_parse_in_any_case_with_spaces_or_hyphens() {
        let spec = [
            "flat_circular",
            "conical",
            "biconical",
            "triconical",
            "extended_skirt10_flat",
            "extended_skirt14_full",
            "hemispherical",
            "annular",
            "cross",
            "flat_ribbon",
            "conical_ribbon",
            "ringslot",
            "ringsail",
        ];
        for name in spec {
            assert_eq!(Canopy::from_name(name).unwrap().name(), name);
        }
        assert_eq!(Canopy::from_name("Flat Circular").unwrap(), Canopy::FlatCircular);
        assert_eq!(Canopy::from_name("EXTENDED-SKIRT14-FULL").unwrap(), Canopy::ExtendedSkirt14Full);
        assert_eq!(Canopy::Hemispherical.cd0(), 0.70);
    }

    #[test]
    fn an_unknown_name_lists_the_canopies() {
        let error = Canopy::from_name("drogue").unwrap_err().to_string();
        assert!(error.starts_with("no canopy named `drogue`; the canopies are: flat_circular, conical,"), "{error}");
    }
}
