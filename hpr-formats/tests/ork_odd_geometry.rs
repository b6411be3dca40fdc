//! Geometry OpenRocket flies that hpr's own checks would refuse: each is flown as OpenRocket
//! flies it, with a note. Small designs are written here, in OpenRocket's format.

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use hpr_formats::ork::{read_ork_bytes, rocket_from_ork, OrkFlightDesign, OrkFlightOptions};

/// A nose, then `tube` (a body tube's element, whole), then a tube holding an AeroTech H128W
/// and `parts`.
fn design(tube: &str, parts: &str) -> Vec<u8> {
    format!(
        r#"<openrocket version="1.9" creator="hpr test"><rocket><name>t</name>
<motorconfiguration configid="c1" default="true"><stage number="0" active="true"/></motorconfiguration>
<subcomponents><stage><name>Sustainer</name><subcomponents>
<nosecone><name>Nose</name><material type="bulk" density="1050.0">ABS</material><length>0.2</length><thickness>0.002</thickness>
<shape>ogive</shape><shapeparameter>1.0</shapeparameter><aftradius>0.03</aftradius></nosecone>
{tube}
<bodytube><name>Tube</name><material type="bulk" density="1300.0">Blue tube</material><length>0.8</length><thickness>0.0015</thickness><radius>auto</radius>
<subcomponents>
<innertube><name>Mount</name><axialoffset method="bottom">0.0</axialoffset><material type="bulk" density="958.0">KP</material><length>0.25</length>
<outerradius>0.0155</outerradius><thickness>0.0008</thickness><clusterconfiguration>single</clusterconfiguration>
<motormount><ignitionevent>automatic</ignitionevent><ignitiondelay>0.0</ignitiondelay><overhang>0.0</overhang><motor configid="c1"><manufacturer>AeroTech</manufacturer><designation>H128W</designation><delay>6</delay></motor></motormount></innertube>
{parts}
</subcomponents></bodytube></subcomponents></stage></subcomponents></rocket></openrocket>"#
    )
    .into_bytes()
}

fn fly(bytes: &[u8]) -> OrkFlightDesign {
    let document = read_ork_bytes(bytes, "t.ork").unwrap();
    rocket_from_ork(&document, &OrkFlightOptions::default()).unwrap()
}

fn mass_kg(design: &OrkFlightDesign) -> f64 {
    design.rocket.structure_mass().mass_kg
}

fn has_note(design: &OrkFlightDesign, words: &str) -> bool {
    design.rocket.notes().iter().any(|note| note.contains(words))
}

const FINS: &str = r#"<trapezoidfinset><name>Fins</name><fincount>3</fincount><axialoffset method="bottom">0.0</axialoffset><material type="bulk" density="630.0">Ply</material>
<thickness>0.003</thickness><crosssection>square</crosssection><rootchord>0.12</rootchord><tipchord>0.05</tipchord><sweeplength>0.06</sweeplength><height>0.07</height></trapezoidfinset>"#;

#[test]
fn fins_thicker_than_their_chord_fly_as_blocks_with_a_note() {
    // An airbrake modelled as two aluminium "fins" 6.35 mm long and 76.2 mm thick.
    let blocks = r#"<trapezoidfinset><name>Drag Surfaces</name><fincount>2</fincount><axialoffset method="top">0.1</axialoffset>
<material type="bulk" density="2700.0">Aluminum</material><thickness>0.0762</thickness><crosssection>square</crosssection>
<rootchord>0.00635</rootchord><tipchord>0.00635</tipchord><sweeplength>0.0</sweeplength><height>0.03175</height></trapezoidfinset>"#;
    let with = fly(&design("", &format!("{FINS}{blocks}")));
    let without = fly(&design("", FINS));
    // Two blocks of 0.00635 × 0.03175 × 0.0762 m³ of aluminium.
    let blocks_kg = 2.0 * 0.00635 * 0.03175 * 0.0762 * 2700.0;
    let added = mass_kg(&with) - mass_kg(&without);
    assert!((added - blocks_kg).abs() < 1e-9, "added {added} kg, expected {blocks_kg} kg");
    assert!(has_note(&with, "thicker (0.07620 m) than their root chord (0.00635 m)"), "{:?}", with.rocket.notes());
    // Their faces add pressure drag: the blocks' frontal area, 2 × 0.0762 × 0.03175 m².
    let cd = |d: &OrkFlightDesign| d.rocket.drag_breakdown(0.3, false).unwrap().fin_pressure;
    assert!(cd(&with) > cd(&without) + 0.5, "{} against {}", cd(&with), cd(&without));
}

#[test]
fn a_hand_built_fin_thicker_than_its_chord_is_still_refused() {
    use hpr_engine::rocket::{FinOptions, NoseOptions, NoseShape, Rocket, TubeOptions};
    let mut rocket = Rocket::new("r", 0.06).unwrap();
    rocket.add_nose(NoseShape::Ogive, 0.2, "abs", NoseOptions::default()).unwrap();
    rocket.add_tube(0.5, 0.001, "kraft_phenolic", TubeOptions::default()).unwrap();
    let error =
        rocket.add_fins(3, FinOptions::trapezoidal(0.002, 0.001, 0.04, 0.0, 0.003, "birch_plywood")).unwrap_err();
    assert_eq!(
        error.to_string(),
        "the fin set `fins`'s thickness must be less than its root chord of 0.002 m, got 0.003 m"
    );
}

#[test]
fn parts_inside_a_solid_tube_fly_as_masses_of_their_weight() {
    // A tube as thick as its radius (an airbrake housing modelled solid) with a coupler in it.
    let solid = |coupler: &str| {
        format!(
            r#"<bodytube><name>Brake</name><material type="bulk" density="100.0">Foam</material><length>0.02</length><thickness>0.03</thickness><radius>auto</radius>
<subcomponents>{coupler}</subcomponents></bodytube>"#
        )
    };
    let coupler = r#"<tubecoupler><name>Brake Shoulder</name><axialoffset method="top">-0.08</axialoffset><material type="bulk" density="680.0">Card</material>
<length>0.18</length><outerradius>0.028</outerradius><thickness>0.0025</thickness></tubecoupler>"#;
    let with = fly(&design(&solid(coupler), FINS));
    let without = fly(&design(&solid(""), FINS));
    let coupler_kg = std::f64::consts::PI * (0.028f64.powi(2) - 0.0255f64.powi(2)) * 0.18 * 680.0;
    let added = mass_kg(&with) - mass_kg(&without);
    assert!((added - coupler_kg).abs() < 1e-9, "added {added} kg, expected {coupler_kg} kg");
    assert!(has_note(&with, "inside a body tube as thick as its radius"), "{:?}", with.rocket.notes());
    // Its weight sits over its own length: 0.08 m ahead of the brake's front (0.2 m) to 0.10 m
    // aft of it, centred at 0.21 m from the tip.
    let moment = |d: &OrkFlightDesign| {
        let m = d.rocket.structure_mass();
        m.mass_kg * m.cg_m
    };
    let cg_m = (moment(&with) - moment(&without)) / added;
    assert!((cg_m - 0.21).abs() < 1e-9, "{cg_m}");
}

#[test]
fn a_free_form_fin_drawn_as_a_closed_loop_flies_its_outline() {
    // OpenRocket holds this outline as a loop from (0, 0) forward and back to (0, 0): a fin of
    // no length whose area lies ahead of its reference point.
    let points = [(0.0, 0.0), (-0.03, 0.004), (-0.09, 0.07), (-0.15, 0.07), (-0.2, 0.01), (-0.03, 0.00399), (0.0, 0.0)];
    let point_xml: String = points.iter().map(|(x, y)| format!(r#"<point x="{x}" y="{y}"/>"#)).collect();
    let looped = format!(
        r#"<freeformfinset><name>Loop</name><fincount>4</fincount><axialoffset method="bottom">0.0</axialoffset><material type="bulk" density="680.0">Card</material>
<thickness>0.004</thickness><crosssection>square</crosssection><finpoints>{point_xml}</finpoints></freeformfinset>"#
    );
    let with = fly(&design("", &looped));
    let without = fly(&design("", ""));
    assert!(has_note(&with, "does not run forward to aft along the root"), "{:?}", with.rocket.notes());
    // The loop's area by the shoelace formula, four fins of it at 4 mm of card.
    let shoelace: f64 = points.windows(2).map(|w| w[0].0 * w[1].1 - w[1].0 * w[0].1).sum::<f64>().abs() / 2.0;
    let fins_kg = 4.0 * shoelace * 0.004 * 680.0;
    let added = mass_kg(&with) - mass_kg(&without);
    assert!((added - fins_kg).abs() < 1e-6 * fins_kg, "added {added} kg, expected {fins_kg} kg");
    // The fin lies ahead of the tube's aft end (1.0 m from the tip): its centre of mass too.
    let moment = |d: &OrkFlightDesign| {
        let m = d.rocket.structure_mass();
        m.mass_kg * m.cg_m
    };
    let cg_m = (moment(&with) - moment(&without)) / added;
    assert!(cg_m > 1.0 - 0.2 && cg_m < 1.0 - 0.03, "{cg_m}");
}

#[test]
fn a_ring_held_by_the_motor_tube_is_weighed_round_it() {
    // OpenRocket files often hold the centering rings inside the motor tube they surround: a
    // ring wider than that tube but within the body tube, weighed as the file gives it.
    let with_ring = |ring: &str| {
        let xml = String::from_utf8(design("", FINS)).unwrap();
        xml.replace(
            "</motormount></innertube>",
            &format!("</motormount><subcomponents>{ring}</subcomponents></innertube>"),
        )
    };
    let ring = |mass: &str| {
        format!(
            r#"<centeringring><name>Ring</name><axialoffset method="top">0.0</axialoffset>{mass}<material type="bulk" density="700.0">Ply</material>
<length>0.006</length><outerradius>0.0285</outerradius><innerradius>0.0155</innerradius></centeringring>"#
        )
    };
    let plain = fly(&design("", FINS));
    let by_shape = fly(with_ring(&ring("")).as_bytes());
    let shape_kg = std::f64::consts::PI * (0.0285f64.powi(2) - 0.0155f64.powi(2)) * 0.006 * 700.0;
    let added = mass_kg(&by_shape) - mass_kg(&plain);
    assert!((added - shape_kg).abs() < 1e-9, "added {added} kg, expected {shape_kg} kg");
    // Wider than the body's bore, with the file's mass: flown at the bore, and its mass kept.
    let wide = ring("<overridemass>0.1075</overridemass>").replace("0.0285", "0.0762");
    let by_override = fly(with_ring(&wide).as_bytes());
    let added = mass_kg(&by_override) - mass_kg(&plain);
    assert!((added - 0.1075).abs() < 1e-9, "added {added} kg");
    assert!(has_note(&by_override, "wider than the room inside its body part"), "{:?}", by_override.rocket.notes());
}

/// A design whose nose is filled and holds `nose_parts`.
fn design_with_filled_nose(nose_parts: &str, parts: &str) -> Vec<u8> {
    let xml = String::from_utf8(design("", parts)).unwrap();
    assert!(xml.contains("<thickness>0.002</thickness>\n<shape>ogive"), "the nose's wall, to fill");
    xml.replace("<thickness>0.002</thickness>\n<shape>ogive", "<thickness>filled</thickness>\n<shape>ogive")
        .replace(
            "<aftradius>0.03</aftradius></nosecone>",
            &format!("<aftradius>0.03</aftradius><subcomponents>{nose_parts}</subcomponents></nosecone>"),
        )
        .into_bytes()
}

#[test]
fn a_coupler_at_a_filled_noses_base_takes_openrockets_automatic_radius() {
    // A nose shoulder drawn as a coupler of automatic radius at the filled nose's base:
    // OpenRocket gives it the nose's aft radius less the 2 mm wall it keeps for a filled part.
    let coupler = r#"<tubecoupler><name>Shoulder</name><axialoffset method="absolute">0.2</axialoffset><material type="bulk" density="424.0">PETG</material>
<length>0.1</length><outerradius>auto</outerradius><thickness>0.02</thickness></tubecoupler>"#;
    let with = fly(&design_with_filled_nose(coupler, FINS));
    let without = fly(&design_with_filled_nose("", FINS));
    let shoulder_kg = std::f64::consts::PI * (0.028f64.powi(2) - 0.008f64.powi(2)) * 0.1 * 424.0;
    let added = mass_kg(&with) - mass_kg(&without);
    assert!((added - shoulder_kg).abs() < 1e-9, "added {added} kg, expected {shoulder_kg} kg");
}

#[test]
fn a_coupler_narrowed_to_fit_weighs_what_openrocket_weighs() {
    // Wider than the tube's bore (0.0285 m): flown at the bore, weighed as the file draws it.
    let coupler = r#"<tubecoupler><name>Wide</name><axialoffset method="top">0.1</axialoffset><material type="bulk" density="424.0">PETG</material>
<length>0.1</length><outerradius>0.04</outerradius><thickness>0.02</thickness></tubecoupler>"#;
    let with = fly(&design("", &format!("{FINS}{coupler}")));
    let without = fly(&design("", FINS));
    let file_kg = std::f64::consts::PI * (0.04f64.powi(2) - 0.02f64.powi(2)) * 0.1 * 424.0;
    let added = mass_kg(&with) - mass_kg(&without);
    assert!((added - file_kg).abs() < 1e-9, "added {added} kg, expected {file_kg} kg");
    assert!(has_note(&with, "wider than the room inside its body part"), "{:?}", with.rocket.notes());
}

#[test]
fn a_pods_nose_weighs_its_curved_shell_and_its_shoulder() {
    // One pod: a solid conical nose (its volume is exact: πr²L/3) with a solid shoulder.
    let pod = |shoulder: &str| {
        format!(
            r#"<podset><name>Pods</name><instancecount>1</instancecount><axialoffset method="top">0.1</axialoffset>
<subcomponents><nosecone><name>Pod nose</name><material type="bulk" density="1000.0">Plastic</material><length>0.03</length>
<thickness>filled</thickness><shape>conical</shape><aftradius>0.007</aftradius>{shoulder}</nosecone></subcomponents></podset>"#
        )
    };
    let plain = fly(&design("", FINS));
    let bare = fly(&design("", &format!("{FINS}{}", pod(""))));
    let shouldered = pod(
        "<aftshoulderradius>0.0065</aftshoulderradius><aftshoulderlength>0.006</aftshoulderlength><aftshoulderthickness>0.0065</aftshoulderthickness><aftshouldercapped>false</aftshouldercapped>",
    );
    let with_shoulder = fly(&design("", &format!("{FINS}{shouldered}")));
    let cone_kg = std::f64::consts::PI * 0.007f64.powi(2) * 0.03 / 3.0 * 1000.0;
    let shoulder_kg = std::f64::consts::PI * 0.0065f64.powi(2) * 0.006 * 1000.0;
    let cone = mass_kg(&bare) - mass_kg(&plain);
    // The revolved slices of a cone: within a part in ten thousand of its volume.
    assert!((cone - cone_kg).abs() < 1e-4 * cone_kg, "{cone} kg against {cone_kg} kg");
    let shoulder = mass_kg(&with_shoulder) - mass_kg(&bare);
    assert!((shoulder - shoulder_kg).abs() < 1e-12, "{shoulder} kg against {shoulder_kg} kg");
}

#[test]
fn a_tube_of_no_wall_holds_a_part_as_wide_as_it_and_a_wall_as_thick_as_the_radius_is_solid() {
    // A tube of no wall (hpr keeps a micron) and a coupler of its full radius inside.
    let bare = r#"<bodytube><name>Skin</name><material type="bulk" density="1300.0">Blue tube</material><length>0.2</length><thickness>0.0</thickness><radius>auto</radius>
<subcomponents><tubecoupler><name>Sleeve</name><axialoffset method="top">0.0</axialoffset><material type="bulk" density="680.0">Card</material>
<length>0.1</length><outerradius>0.03</outerradius><thickness>0.001</thickness></tubecoupler></subcomponents></bodytube>"#;
    let design_ = fly(&design(bare, FINS));
    assert!(design_.rocket.components().iter().any(|c| c.name == "Sleeve"));
    // A nose whose wall is its radius flies as the solid it is, with a note.
    let xml = String::from_utf8(design("", FINS))
        .unwrap()
        .replace("<thickness>0.002</thickness>\n<shape>ogive", "<thickness>0.03</thickness>\n<shape>ogive");
    let solid = fly(xml.as_bytes());
    assert!(has_note(&solid, "as thick as its radius; flown solid"), "{:?}", solid.rocket.notes());
    let filled = fly(design_with_filled_nose("", FINS).as_slice());
    assert!((mass_kg(&solid) - mass_kg(&filled)).abs() < 1e-12);
}

#[test]
fn a_motor_wider_than_the_whole_rocket_is_refused_for_not_fitting() {
    // A 29 mm motor in a rocket of 24 mm: the mount is not widened through the body's wall, and
    // no design file's leniency flies a motor wider than the rocket.
    let xml = String::from_utf8(design("", FINS))
        .unwrap()
        .replace("<aftradius>0.03</aftradius>", "<aftradius>0.012</aftradius>")
        .replace("<outerradius>0.0155</outerradius>", "<outerradius>0.01</outerradius>");
    let document = read_ork_bytes(xml.as_bytes(), "t.ork").unwrap();
    let error = rocket_from_ork(&document, &OrkFlightOptions::default()).unwrap_err().to_string();
    assert!(
        error.contains("must be no wider than the rocket's widest body of 0.024 m, got a diameter of 0.029 m"),
        "{error}"
    );
}

#[test]
fn a_motor_wider_than_its_body_tube_flies_as_openrocket_flies_it_with_a_note() {
    // A 29 mm motor in a 24 mm tube behind a 60 mm nose: OpenRocket flies it without a check.
    let xml = String::from_utf8(design("", FINS))
        .unwrap()
        .replace(
            "<length>0.8</length><thickness>0.0015</thickness><radius>auto</radius>",
            "<length>0.8</length><thickness>0.0015</thickness><radius>0.012</radius>",
        )
        .replace("<outerradius>0.0155</outerradius>", "<outerradius>0.01</outerradius>");
    let flown = fly(xml.as_bytes());
    assert!(
        has_note(&flown, "is wider than the bore of the body tube it sits in (0.0210 m); flown as it is, as OpenRocket flies it without checking the fit"),
        "{:?}",
        flown.rocket.notes()
    );
    assert!(flown.rocket.design().unchecked.motor_fit);
    assert!(!flown.rocket.design().unchecked.placement);
    // The same design written by hand, with the check, is refused.
    let mut checked = flown.rocket.design().clone();
    checked.unchecked = Default::default();
    let error = hpr_engine::rocket::Rocket::from_design(checked).unwrap_err().to_string();
    assert!(error.contains("must fit its motor tube's bore"), "{error}");
}

/// A mass of 0.1 kg placed `offset_m` behind the aft end of the design's last tube.
fn mass_behind(offset_m: f64) -> String {
    format!(
        r#"<masscomponent><name>Eyebolt</name><axialoffset method="bottom">{offset_m}</axialoffset><packedlength>0.02</packedlength><packedradius>0.005</packedradius><mass>0.1</mass></masscomponent>"#
    )
}

#[test]
fn a_mass_well_past_the_aft_end_flies_where_the_file_puts_it_with_a_note() {
    // The rocket runs 1.0 m; a mass 0.5 m behind its end (a misplaced eyebolt, as real files
    // have) moves the CG aft as OpenRocket's sum has it.
    let near = fly(&design("", &format!("{FINS}{}", mass_behind(0.0))));
    let far = fly(&design("", &format!("{FINS}{}", mass_behind(0.5))));
    assert!(!near.rocket.design().unchecked.placement);
    assert!(far.rocket.design().unchecked.placement);
    assert!(
        has_note(&far, "the mass `Eyebolt` lies from 1.480 to 1.500 m aft of the nose tip, on a rocket 1.000 m long: flown there, as OpenRocket flies it without checking"),
        "{:?}",
        far.rocket.notes()
    );
    let cg = |d: &OrkFlightDesign| d.rocket.structure_mass().cg_m;
    let total = mass_kg(&far);
    assert!((cg(&far) - cg(&near) - 0.1 * 0.5 / total).abs() < 1e-9, "{} {}", cg(&far), cg(&near));
}

#[test]
fn a_mass_a_rocket_length_past_the_aft_end_is_on_no_rocket() {
    let document = read_ork_bytes(&design("", &format!("{FINS}{}", mass_behind(1.5))), "t.ork").unwrap();
    let error = rocket_from_ork(&document, &OrkFlightOptions::default()).unwrap_err().to_string();
    assert!(
        error.contains("the mass `Eyebolt` must be on the rocket, which runs 1.000 m from the nose tip, got it from 2.480 to 2.500 m"),
        "{error}"
    );
}
