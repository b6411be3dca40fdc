//! Manufacturers' canonical names and the short codes and spellings motor files use for them.

use super::names::normalise;

/// Canonical name and the spellings that stand for it. Matching ignores case and anything
/// but letters and digits, so `RCS/Aerotech`, `rcs-aerotech` and `RCS AeroTech` are one.
/// The codes are the ones found in ThrustCurve.org's files and OpenRocket's designs and the
/// aliases OpenRocket accepts (OpenRocket reference §3.1), gathered into hpr's own table.
const MANUFACTURERS: &[(&str, &[&str])] = &[
    ("AeroTech", &["A", "AT", "AERO", "AEROT", "AEROTECH", "ISP"]),
    ("Cesaroni Technology", &["CES", "CESARONI", "CTI", "CS", "CSR", "PRO38", "ABC", "Cesaroni Technology Inc"]),
    ("Estes", &["E", "ES", "ESTES"]),
    ("HyperTEK", &["H", "HT", "HYPER", "HYPERTEK"]),
    ("Quest", &["Q", "QU", "QUEST"]),
    ("Animal Motor Works", &["AMW", "ANIMAL", "AMW/ProX"]),
    ("Loki Research", &["LR", "LOKI"]),
    ("Contrail Rockets", &["CONTRAIL"]),
    ("Gorilla Rocket Motors", &["GM", "GORILLA"]),
    ("Kosdon by AeroTech", &["KBA", "KOSDON"]),
    ("Ellis Mountain", &["EM", "ELLIS"]),
    ("Sky Ripper Systems", &["SRS", "SKYRIPPER"]),
    ("Apogee Components", &["AP", "APOGEE"]),
    ("RATTWorks", &["RTW", "RATT"]),
    ("Roadrunner Rocketry", &["RR", "ROADRUNNER"]),
    ("Rocketvision", &["RV"]),
    ("Public Missiles", &["PML"]),
    ("West Coast Hybrids", &["WCH"]),
];

/// AeroTech's codes also come with its product lines around them (`AT-RMS`, `RCS-AT`,
/// `AeroTech-Apogee`), as OpenRocket accepts them.
const AEROTECH_BASES: &[&str] = &["A", "AT", "AERO", "AEROT", "AEROTECH"];

/// The canonical name of a manufacturer written `name` in a file or a query, or `None` when
/// hpr does not know it.
pub fn canonical_manufacturer(name: &str) -> Option<&'static str> {
    let key = normalise(name);
    if key.is_empty() {
        return None;
    }
    for (canonical, aliases) in MANUFACTURERS {
        if normalise(canonical) == key || aliases.iter().any(|alias| normalise(alias) == key) {
            return Some(canonical);
        }
    }
    let is_aerotech_line = AEROTECH_BASES.iter().any(|base| {
        let base = normalise(base);
        ["rms", "rcs", "apogee"].iter().any(|line| key == format!("{base}{line}") || key == format!("{line}{base}"))
    });
    is_aerotech_line.then_some("AeroTech")
}

/// Every canonical name hpr knows.
pub fn known_manufacturers() -> impl Iterator<Item = &'static str> {
    MANUFACTURERS.iter().map(|(canonical, _)| *canonical)
}

#[cfg(test)]
mod tests {
    use super::canonical_manufacturer;

    #[test]
    fn codes_and_spellings_find_one_name() {
        for alias in ["AT", "Aerotech", "AeroTech", "AERO", "A", "AT-RMS", "RCS/Aerotech", "aerotech-apogee", "RCS-AT"]
        {
            assert_eq!(canonical_manufacturer(alias), Some("AeroTech"), "{alias}");
        }
        for alias in ["CTI", "Cesaroni", "Pro38", "Cesaroni Technology Inc.", "Cesaroni Technology", "cti"] {
            assert_eq!(canonical_manufacturer(alias), Some("Cesaroni Technology"), "{alias}");
        }
        assert_eq!(canonical_manufacturer("E"), Some("Estes"));
        assert_eq!(canonical_manufacturer("HT"), Some("HyperTEK"));
        assert_eq!(canonical_manufacturer("QU"), Some("Quest"));
        assert_eq!(canonical_manufacturer("Loki Research"), Some("Loki Research"));
        assert_eq!(canonical_manufacturer("Nobody"), None);
        assert_eq!(canonical_manufacturer(""), None);
    }
}
