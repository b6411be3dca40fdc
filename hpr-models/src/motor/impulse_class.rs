//! The letter class of a motor's total impulse.

/// The impulse class of a total impulse in N·s: `1/4A`, `1/2A`, `A` (1.26 to 2.5 N·s), then one
/// letter per doubling up to `O` (40 960 N·s), then `P` and beyond by the same doubling.
///
/// Source: the NAR/TRA classes as tabulated by Niskanen, *OpenRocket technical documentation*
/// (2013), Table 2.1 (Physics reference §7.4): each class's upper bound is twice the previous one's,
/// `A` ends at 2.5 N·s. A total impulse of zero or less, or not finite, has no class (`-`).
pub fn impulse_class(total_impulse_ns: f64) -> &'static str {
    const LETTERS: [&str; 26] = [
        "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O", "P", "Q", "R", "S", "T", "U", "V",
        "W", "X", "Y", "Z",
    ];
    if !total_impulse_ns.is_finite() || total_impulse_ns <= 0.0 {
        return "-";
    }
    if total_impulse_ns <= 0.625 {
        return "1/4A";
    }
    if total_impulse_ns <= 1.25 {
        return "1/2A";
    }
    // Class A tops out at 2.5 N·s and every class after it doubles the bound.
    let mut upper_ns = 2.5;
    for letter in LETTERS {
        if total_impulse_ns <= upper_ns {
            return letter;
        }
        upper_ns *= 2.0;
    }
    "Z+"
}

#[cfg(test)]
mod tests {
    use super::impulse_class;

    #[test]
    fn classes_follow_the_doubling_table() {
        assert_eq!(impulse_class(0.5), "1/4A");
        assert_eq!(impulse_class(1.0), "1/2A");
        assert_eq!(impulse_class(2.5), "A");
        assert_eq!(impulse_class(2.51), "B");
        assert_eq!(impulse_class(168.197), "H");
        assert_eq!(impulse_class(320.0), "H");
        assert_eq!(impulse_class(320.01), "I");
        assert_eq!(impulse_class(6026.35), "M");
        assert_eq!(impulse_class(40_960.0), "O");
        assert_eq!(impulse_class(50_000.0), "P");
    }

    #[test]
    fn no_class_without_impulse() {
        assert_eq!(impulse_class(0.0), "-");
        assert_eq!(impulse_class(f64::NAN), "-");
        assert_eq!(impulse_class(-3.0), "-");
    }
}
