//! Surface finishes and their roughness, for the skin-friction roughness limit.

use hpr_api::{HprError, Result};
use serde::Serialize;

use crate::normalise_choice;

/// A surface finish: how rough a component's outside is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Finish {
    /// Its stable `snake_case` id.
    pub id: &'static str,
    /// Its name for people (OpenRocket's).
    pub name: &'static str,
    /// The value an `.ork` file writes for it (`normal`, `finishpolished`).
    pub openrocket_xml: &'static str,
    /// The equivalent sand-grain roughness ε, m.
    pub roughness_m: f64,
}

/// OpenRocket's surface finishes (`ExternalComponent.Finish`; OpenRocket reference §2.2), roughest
/// first. The roughness is the equivalent sand-grain height ε that OpenRocket's roughness-limited
/// skin friction C_f = 0.032 (ε/L)^0.2 uses (Niskanen 2009, §3.4); Niskanen's
/// table gives 5 µm for optimum spray paint, 20 µm for mass-production paint and 500 µm for raw
/// wood, the values the finishes of the same names carry.
const FINISHES: [Finish; 9] = [
    Finish { id: "rough", name: "Rough", openrocket_xml: "rough", roughness_m: 500e-6 },
    Finish { id: "rough_unfinished", name: "Rough unfinished", openrocket_xml: "roughunfinished", roughness_m: 250e-6 },
    Finish { id: "unfinished", name: "Unfinished", openrocket_xml: "unfinished", roughness_m: 150e-6 },
    Finish { id: "regular_paint", name: "Regular paint", openrocket_xml: "normal", roughness_m: 60e-6 },
    Finish { id: "smooth_paint", name: "Smooth paint", openrocket_xml: "smooth", roughness_m: 20e-6 },
    Finish { id: "optimum_paint", name: "Optimum paint", openrocket_xml: "optimum", roughness_m: 5e-6 },
    Finish { id: "polished", name: "Aircraft sheet-metal", openrocket_xml: "polished", roughness_m: 2e-6 },
    Finish {
        id: "finish_polished",
        name: "Finished/polished surface",
        openrocket_xml: "finishpolished",
        roughness_m: 0.5e-6,
    },
    Finish { id: "mirror", name: "Mirror surface", openrocket_xml: "mirror", roughness_m: 0.0 },
];

/// Every finish, roughest first. OpenRocket's default is `regular_paint` (60 µm).
pub fn finishes() -> &'static [Finish] {
    &FINISHES
}

impl Finish {
    /// OpenRocket's default finish, regular paint.
    pub fn default_finish() -> &'static Finish {
        &FINISHES[3]
    }
}

/// The finish named `name`: its id, its `.ork` value or its name for people, in any case, with
/// spaces or hyphens for underscores. An unknown one is an [`HprError::NotFound`] listing the ids.
pub fn find_finish(name: &str) -> Result<&'static Finish> {
    let wanted = normalise_choice(name);
    FINISHES
        .iter()
        .find(|finish| {
            finish.id == wanted || finish.openrocket_xml == wanted || normalise_choice(finish.name) == wanted
        })
        .ok_or_else(|| {
            let ids: Vec<&str> = FINISHES.iter().map(|finish| finish.id).collect();
            HprError::NotFound(format!("no surface finish named `{name}`; the finishes are: {}", ids.join(", ")))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_ork_values_and_names_all_find_their_finish() {
        for finish in finishes() {
            assert_eq!(find_finish(finish.id).unwrap(), finish);
            assert_eq!(find_finish(finish.openrocket_xml).unwrap(), finish);
            assert_eq!(find_finish(finish.name).unwrap(), finish);
        }
        assert_eq!(find_finish("normal").unwrap().roughness_m, 60e-6);
        assert_eq!(find_finish("Regular Paint").unwrap().id, "regular_paint");
        assert_eq!(find_finish("finishpolished").unwrap().roughness_m, 0.5e-6);
        assert_eq!(Finish::default_finish().openrocket_xml, "normal");
    }

    #[test]
    fn roughest_first_and_an_unknown_name_lists_the_ids() {
        assert!(finishes().windows(2).all(|pair| pair[0].roughness_m > pair[1].roughness_m));
        let error = find_finish("glossy").unwrap_err().to_string();
        assert_eq!(
            error,
            "no surface finish named `glossy`; the finishes are: rough, rough_unfinished, unfinished, regular_paint, \
             smooth_paint, optimum_paint, polished, finish_polished, mirror"
        );
    }
}
