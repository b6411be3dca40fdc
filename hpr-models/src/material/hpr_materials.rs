//! Materials common in high-power rocketry that OpenRocket's built-in list lacks, each with
//! where its density comes from.

use super::{Material, MaterialKind};

/// One ounce per square yard in kg/m²: 0.028 349 523 125 kg / 0.836 127 36 m².
const OUNCE_PER_SQUARE_YARD_KG_M2: f64 = 0.028_349_523_125 / 0.836_127_36;

const fn hpr(
    id: &'static str,
    name: &'static str,
    kind: MaterialKind,
    density: f64,
    group: &'static str,
    source: &'static str,
    aliases: &'static [&'static str],
) -> Material {
    Material { id, name, kind, density, group, source, aliases }
}

/// hpr's additions. Composite densities vary with the resin content a maker or builder gets;
/// where designs in the `.ork` reference corpus store measured values, the spread is named.
pub(super) const MATERIALS: [Material; 15] = [
    hpr(
        "fiberglass_g10",
        "Fiberglass, G10 (glass-epoxy laminate)",
        MaterialKind::Bulk,
        1820.0,
        "Composites",
        "NEMA LI-1 grade G-10 glass-epoxy laminate, specific gravity 1.82 (ASTM D792) in makers' data sheets (K-Mac Plastics, CCT Precision)",
        &["g10", "g10_fiberglass", "fr4"],
    ),
    hpr(
        "fiberglass_g12",
        "Fiberglass, G12 filament-wound tube",
        MaterialKind::Bulk,
        1820.0,
        "Composites",
        "OpenRocket component database material `Fiberglass, G12, filament wound tube, bulk`, the G12 entry most used in the .ork reference corpus; builders who weighed Wildman and Madcow tubes stored 2059 and 2162 kg/m3",
        &["g12", "g12_fiberglass"],
    ),
    hpr(
        "carbon_fiber_laminate",
        "Carbon fibre-epoxy laminate (60% fibre by volume)",
        MaterialKind::Bulk,
        1540.0,
        "Composites",
        "rule of mixtures at 60% fibre volume: 0.6 x 1780 kg/m3 (OpenRocket's carbon fiber) + 0.4 x 1180 kg/m3 (a cured laminating epoxy)",
        &["carbon_fibre_laminate", "cfrp"],
    ),
    hpr(
        "aluminium_6061",
        "Aluminium 6061",
        MaterialKind::Bulk,
        2700.0,
        "Metals",
        "6061 alloy, 2.70 g/cm3 (Aluminum Association; ASM Handbook vol. 2)",
        &["aluminum_6061", "al_6061"],
    ),
    hpr(
        "aluminium_7075",
        "Aluminium 7075",
        MaterialKind::Bulk,
        2810.0,
        "Metals",
        "7075 alloy, 2.81 g/cm3 (Aluminum Association; ASM Handbook vol. 2)",
        &["aluminum_7075", "al_7075"],
    ),
    hpr(
        "stainless_steel_304",
        "Stainless steel 304",
        MaterialKind::Bulk,
        8000.0,
        "Metals",
        "AISI 304 stainless steel, 8.00 g/cm3 (ASM Handbook vol. 1)",
        &["stainless_steel", "ss_304"],
    ),
    hpr(
        "baltic_birch_plywood",
        "Plywood, Baltic birch",
        MaterialKind::Bulk,
        680.0,
        "Woods",
        "OpenRocket component database material `Plywood, Baltic birch, bulk`, as stored in the .ork reference corpus",
        &[],
    ),
    hpr(
        "aircraft_plywood",
        "Aircraft plywood (LOC)",
        MaterialKind::Bulk,
        724.996,
        "Woods",
        "OpenRocket component database material `Aircraft plywood (LOC)`, 724.996 kg/m3 (45.26 lb/ft3), as stored in the .ork reference corpus",
        &["aircraft_plywood_loc"],
    ),
    hpr(
        "spiral_kraft_paper",
        "Paper, spiral kraft glassine (Estes average)",
        MaterialKind::Bulk,
        894.4,
        "PaperProducts",
        "OpenRocket example designs' material `Paper, spiral kraft glassine, Estes avg, bulk` (hpr's book, OpenRocket reference §2.1)",
        &["kraft_paper", "paper_tube"],
    ),
    hpr(
        "vulcanized_fiber",
        "Vulcanized fiber",
        MaterialKind::Bulk,
        1250.0,
        "PaperProducts",
        "OpenRocket example designs' material `Vulcanized Fiber` (hpr's book, OpenRocket reference §2.1)",
        &["vulcanized_fibre"],
    ),
    hpr(
        "fiberglass_cloth_6oz",
        "Fiberglass cloth, 6 oz/yd2 (dry)",
        MaterialKind::Surface,
        6.0 * OUNCE_PER_SQUARE_YARD_KG_M2,
        "Composites",
        "areal weight as sold, 6 oz/yd2 = 203.4 g/m2 (exact unit conversion); add the resin's mass separately",
        &["fibreglass_cloth_6oz"],
    ),
    hpr(
        "fiberglass_cloth_2oz",
        "Fiberglass cloth, 2 oz/yd2 (dry)",
        MaterialKind::Surface,
        2.0 * OUNCE_PER_SQUARE_YARD_KG_M2,
        "Composites",
        "areal weight as sold, 2 oz/yd2 = 67.8 g/m2 (exact unit conversion); add the resin's mass separately",
        &["fibreglass_cloth_2oz"],
    ),
    hpr(
        "carbon_cloth_5_7oz",
        "Carbon fibre cloth, 5.7 oz/yd2 (dry)",
        MaterialKind::Surface,
        5.7 * OUNCE_PER_SQUARE_YARD_KG_M2,
        "Composites",
        "areal weight as sold, 5.7 oz/yd2 = 193.3 g/m2 (the common 3K plain weave; exact unit conversion)",
        &["carbon_fibre_cloth_5_7oz"],
    ),
    hpr(
        "ripstop_nylon_1_1oz",
        "Ripstop nylon, 1.1 oz/yd2",
        MaterialKind::Surface,
        1.1 * OUNCE_PER_SQUARE_YARD_KG_M2,
        "Fabrics",
        "areal weight as sold, 1.1 oz/yd2 = 37.3 g/m2 (exact unit conversion), the light canopy fabric of hobby parachutes",
        &[],
    ),
    hpr(
        "ripstop_nylon_1_9oz",
        "Ripstop nylon, 1.9 oz/yd2",
        MaterialKind::Surface,
        1.9 * OUNCE_PER_SQUARE_YARD_KG_M2,
        "Fabrics",
        "areal weight as sold, 1.9 oz/yd2 = 64.4 g/m2 (exact unit conversion); corpus designs that weighed theirs stored 58.9 g/m2",
        &[],
    ),
];
