//! How motor names are compared: normalised text, delays and impulse prefixes taken off a
//! designation, and the common name (`H54`) found in it.
//!
//! Designations follow `[total impulse N·s] CLASS average-thrust [propellant] - delay`
//! (Physics reference §7.4), with each maker's own habits: Cesaroni writes `168-H54-WH_LB-10A` or
//! `512I285`, AeroTech `K1000T-P`, Estes `B6-0`, HyperTEK `2800CC172L-L540`.

/// A manufacturer's name for comparing: lower case, letters and digits only.
pub fn normalise(text: &str) -> String {
    text.chars().filter(char::is_ascii_alphanumeric).map(|c| c.to_ascii_lowercase()).collect()
}

/// A designation for comparing: lower case, without spaces, hyphens or other punctuation
/// except `/` (of the `1/2A` and `1/4A` classes).
pub fn normalise_designation(text: &str) -> String {
    text.chars().filter(|c| c.is_ascii_alphanumeric() || *c == '/').map(|c| c.to_ascii_lowercase()).collect()
}

/// The designation without a trailing delay (`-10A`, `-0`, `-P`), and the delay taken off.
/// OpenRocket takes off `-<digits>` and `-P` the same way (OpenRocket reference §3.1); the `A` of an
/// adjustable Cesaroni delay goes with its digits.
pub fn split_delay(designation: &str) -> (&str, Option<&str>) {
    let trimmed = designation.trim();
    if let Some(dash) = trimmed.rfind('-') {
        let (head, tail) = (&trimmed[..dash], &trimmed[dash + 1..]);
        let digits = tail.trim_end_matches(['A', 'a']);
        let is_delay = tail.eq_ignore_ascii_case("p")
            || (!digits.is_empty() && digits.len() + 1 >= tail.len() && digits.bytes().all(|b| b.is_ascii_digit()));
        if is_delay && !head.is_empty() {
            return (head, Some(tail));
        }
    }
    (trimmed, None)
}

/// The designation without a leading total-impulse figure (`168-H54...` → `H54...`,
/// `512I285` → `I285`), and the figure taken off. A figure is taken off only when a class
/// letter and a digit follow it, so `1/2A3T` keeps its class.
pub fn split_impulse_prefix(designation: &str) -> (Option<&str>, &str) {
    let bytes = designation.as_bytes();
    let digits = bytes.iter().take_while(|b| b.is_ascii_digit()).count();
    if digits == 0 {
        return (None, designation);
    }
    let mut rest = digits;
    if bytes.get(rest) == Some(&b'-') {
        rest += 1;
    }
    let letter_then_digit =
        bytes.get(rest).is_some_and(u8::is_ascii_alphabetic) && bytes.get(rest + 1).is_some_and(u8::is_ascii_digit);
    if letter_then_digit {
        (Some(&designation[..digits]), &designation[rest..])
    } else {
        (None, designation)
    }
}

/// The common name, class and average thrust, as `H54`: the first class-and-digits group
/// in the designation whose class is `impulse_class` (the class of the curve's own impulse),
/// else the first such group at all, else the designation without its delay.
pub fn common_name(designation: &str, impulse_class: &str) -> String {
    let (bare, _) = split_delay(designation);
    let (_, bare) = split_impulse_prefix(bare);
    let groups = class_groups(bare);
    let chosen =
        groups.iter().find(|(_, class, _)| class.eq_ignore_ascii_case(impulse_class)).or_else(|| groups.first());
    match chosen {
        Some((_, class, digits)) => format!("{}{digits}", class.to_ascii_uppercase()),
        None => bare.to_ascii_uppercase(),
    }
}

/// Every `CLASS digits` group in a designation, as `(byte offset, class, digits)`: `1/4A`,
/// `1/2A` or a letter, then digits.
pub fn class_groups(text: &str) -> Vec<(usize, &str, &str)> {
    let bytes = text.as_bytes();
    let mut groups = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        // Bytes, not `str` slices: a designation may hold non-ASCII characters.
        let rest = &bytes[i..];
        let class_len = if rest.len() >= 4
            && (rest[..4].eq_ignore_ascii_case(b"1/2a") || rest[..4].eq_ignore_ascii_case(b"1/4a"))
        {
            4
        } else if bytes[i].is_ascii_alphabetic() {
            1
        } else {
            0
        };
        if class_len > 0 {
            let digits = bytes[i + class_len..].iter().take_while(|b| b.is_ascii_digit()).count();
            if digits > 0 {
                groups.push((i, &text[i..i + class_len], &text[i + class_len..i + class_len + digits]));
                i += class_len + digits;
                continue;
            }
        }
        i += 1;
    }
    groups
}

/// How many leading characters two texts share.
pub fn common_prefix_len(a: &str, b: &str) -> usize {
    a.chars().zip(b.chars()).take_while(|(x, y)| x == y).count()
}

/// What makes two entries the same motor whatever their files call it: the normalised
/// designation without delay and impulse figure (`168-H54-WH_LB-10A` and `H54-WH_LB-10A` are
/// both `h54whlb`).
pub fn identity_key(designation: &str) -> String {
    let (bare, _) = split_delay(designation);
    let (_, bare) = split_impulse_prefix(bare);
    normalise_designation(bare)
}

/// The edit distance between two short texts (insertions, deletions and substitutions): the
/// one of `hpr-models`, re-exported for the catalogue's look-ups.
pub use hpr_models::edit_distance;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_come_off_the_end() {
        assert_eq!(split_delay("168-H54-WH_LB-10A"), ("168-H54-WH_LB", Some("10A")));
        assert_eq!(split_delay("B6-0"), ("B6", Some("0")));
        assert_eq!(split_delay("I59WN-P"), ("I59WN", Some("P")));
        assert_eq!(split_delay("M1670-BS"), ("M1670-BS", None));
        assert_eq!(split_delay("J350W-L"), ("J350W-L", None));
        assert_eq!(split_delay("H128W"), ("H128W", None));
        assert_eq!(split_delay("-10"), ("-10", None));
    }

    #[test]
    fn impulse_figures_come_off_the_front() {
        assert_eq!(split_impulse_prefix("168-H54-WH_LB"), (Some("168"), "H54-WH_LB"));
        assert_eq!(split_impulse_prefix("512I285"), (Some("512"), "I285"));
        assert_eq!(split_impulse_prefix("1/2A3T"), (None, "1/2A3T"));
        assert_eq!(split_impulse_prefix("2800CC172L-L540"), (None, "2800CC172L-L540"));
        assert_eq!(split_impulse_prefix("K1000T"), (None, "K1000T"));
    }

    #[test]
    fn common_names_pick_the_group_of_the_impulse_class() {
        assert_eq!(common_name("168-H54-WH_LB-10A", "H"), "H54");
        assert_eq!(common_name("2800CC172L-L540", "L"), "L540");
        assert_eq!(common_name("HP-I65W", "I"), "I65");
        assert_eq!(common_name("1/2A3T", "1/2A"), "1/2A3");
        assert_eq!(common_name("K1000T-P", "K"), "K1000");
        assert_eq!(common_name("G78", "G"), "G78");
        // A designation whose class is not the curve's keeps its own first group.
        assert_eq!(common_name("G80", "H"), "G80");
        assert_eq!(common_name("Pioneer", "M"), "PIONEER");
        assert_eq!(common_name("Ölfaß-H54", "H"), "H54");
    }

    #[test]
    fn the_same_motor_has_one_identity() {
        assert_eq!(identity_key("168-H54-WH_LB-10A"), identity_key("H54-WH_LB-10A"));
        assert_eq!(identity_key("I59WN-P"), "i59wn");
        assert_ne!(identity_key("G80T"), identity_key("G80"));
    }

    #[test]
    fn normalising_ignores_case_spaces_and_hyphens() {
        assert_eq!(normalise_designation("168 h54-10a"), normalise_designation("168H54-10A"));
        assert_eq!(normalise("RCS/Aerotech"), "rcsaerotech");
        assert_eq!(edit_distance("h54", "h45"), 2);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("k445", "k445"), 0);
    }
}
