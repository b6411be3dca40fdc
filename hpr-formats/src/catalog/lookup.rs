//! Finding catalogue motors by name.
//!
//! Rules, in order:
//! 1. A query naming a source file (`Cesaroni_G79_1.eng`, `bundles/RASAero_Motors.eng line 9`)
//!    picks the entry that holds it.
//! 2. A query of several words whose first words are a manufacturer (`Cesaroni H54`,
//!    `Cesaroni Technology Inc. 168H54-10A`) looks only among that manufacturer's motors, by
//!    the rest; if nothing there matches, the whole query is tried as a designation.
//! 3. A designation is compared with spaces, hyphens, underscores and case ignored: first with
//!    each entry's full designations (as written, without the delay, with the impulse figure
//!    and delay ThrustCurve.org style as in `168H54-10A`), then with common names (`H54`).
//! 4. Failing both (and only among a named manufacturer's motors, or with no manufacturer
//!    named), the common names in the query (`K445` of `1635K445-17A`, checked against the
//!    class of the impulse figure; `I65` of `HP-I65W`) are looked up, and of their motors those
//!    whose designation agrees longest with the rest of the query are kept (`M2500T-S` finds
//!    the `M2500T`, not the `M2500GG`).
//! 5. Entries that match and are one motor (same manufacturer, a designation without delay
//!    and impulse figure in common) resolve to its preferred curve: the one OpenRocket's
//!    examples flew, else a single-motor file's, else the bundle's. Matches among several
//!    motors are ambiguous and the error lists them.
//! 6. Nothing matching is an error naming the nearest names by edit distance.
//!
//! A query of 32 hexadecimal digits is OpenRocket's digest of a curve ([`find_by_digest`]), so
//! any one curve can be named exactly: by its source file (rule 1) or by its digest. Every curve
//! a name fits is [`catalog_matches`], the one taken first; [`choice_note`] says, when a name
//! fits several curves of one motor, which was taken and which were passed over.
//!
//! The motors of the design repositories' files (entries whose preferred source is one of the
//! motor corpus, [`super::generate::CORPUS_SOURCE_PREFIX`]) come after the ThrustCurve.org
//! files and RASAero's bundle: a name is looked up among those two collections first, by all
//! the rules above, and only when they have nothing for it among the corpus's motors. So the
//! corpus fills gaps (a team's own motor, a motor the 2018 data lacks) and never changes
//! what a name found before, nor makes a name ambiguous that was not; its other curves of a
//! known motor stay reachable by their file's name.

use hpr_api::{HprError, Result};
use hpr_models::motor::{impulse_class, ThrustCurveMotor};

use super::digest::openrocket_digest;
use super::generate::CORPUS_SOURCE_PREFIX;
use super::manufacturer::canonical_manufacturer;
use super::names::{
    class_groups, common_prefix_len, edit_distance, identity_key, normalise, normalise_designation, split_delay,
    split_impulse_prefix,
};
use super::{motors, CatalogEntry};

/// How many candidates an error lists at most.
const LISTED: usize = 12;
/// How many nearest names an unknown name's error gives.
const NEAREST: usize = 5;

/// An entry's names, normalised once when the catalogue is read.
#[derive(Debug, Clone)]
pub(super) struct Keys {
    pub(super) digest: String,
    manufacturer: String,
    designations: Vec<String>,
    common: String,
    /// The identity keys of the designation and the other names: entries of one manufacturer
    /// sharing one are curves of one motor.
    identities: Vec<String>,
    sources: Vec<String>,
    /// Lower is preferred among curves of one motor: flown by OpenRocket's examples, then a
    /// single-motor file (a base file before its `_1`, `_2` variants), then the bundle, then
    /// the motor corpus.
    preference: (bool, u8, u32),
    /// The preferred source is a file of the motor corpus (looked up last, see the rules).
    from_corpus: bool,
}

impl Keys {
    pub(super) fn new(
        manufacturer: &str,
        designation: &str,
        other_names: &[String],
        common_name: &str,
        motor: &ThrustCurveMotor,
        sources: &[String],
        flown_in_openrocket_examples: bool,
    ) -> Self {
        let common = normalise_designation(common_name);
        let rounded_impulse = format!("{:.0}", motor.total_impulse_ns());
        let mut designations = Vec::new();
        for name in std::iter::once(designation).chain(other_names.iter().map(String::as_str)) {
            designations.push(normalise_designation(name));
            let (bare, delay) = split_delay(name);
            designations.push(normalise_designation(bare));
            let (figure, rest) = split_impulse_prefix(bare);
            designations.push(normalise_designation(rest));
            // ThrustCurve.org writes Cesaroni motors as figure, common name, delay: `168H54-10A`.
            let figure = figure.unwrap_or(&rounded_impulse);
            designations.push(normalise_designation(&format!("{figure}{common_name}")));
            if let Some(delay) = delay {
                designations.push(normalise_designation(&format!("{figure}{common_name}{delay}")));
            }
        }
        designations.sort();
        designations.dedup();
        let mut source_keys = Vec::new();
        for source in sources {
            // `bundles/RASAero_Motors.eng line 9` is also `RASAero_Motors.eng line 9`.
            let lower = source.to_ascii_lowercase();
            source_keys.push(lower.rsplit('/').next().unwrap_or(&lower).to_owned());
            source_keys.push(lower);
        }
        let mut identities: Vec<String> =
            std::iter::once(designation).chain(other_names.iter().map(String::as_str)).map(identity_key).collect();
        identities.dedup();
        let first_source = sources.first().map(String::as_str).unwrap_or("");
        let from_corpus = first_source.starts_with(CORPUS_SOURCE_PREFIX);
        let collection = if from_corpus { 2 } else { u8::from(first_source.contains(" line ")) };
        let stem = first_source.rsplit_once('.').map_or(first_source, |(stem, _)| stem);
        let variant = stem.rsplit_once('_').and_then(|(_, n)| n.parse::<u32>().ok()).unwrap_or(0);
        Self {
            digest: openrocket_digest(motor),
            manufacturer: normalise(manufacturer),
            designations,
            common,
            identities,
            sources: source_keys,
            preference: (!flown_in_openrocket_examples, collection, variant),
            from_corpus,
        }
    }
}

/// The motor a name stands for (see the module's rules), ready to fly.
pub fn find_motor(query: &str) -> Result<ThrustCurveMotor> {
    find_entry(query).map(|entry| entry.motor().clone())
}

/// The catalogue entry a name stands for.
pub fn find_entry(query: &str) -> Result<&'static CatalogEntry> {
    find_in(motors(), query)
}

/// The motor a design file names by manufacturer and designation, as OpenRocket's `.ork`
/// files do (`AeroTech`, `H128W`; `Cesaroni Technology`, `1635K445-17A`). The manufacturer
/// is matched through its aliases (`AT`, `CTI`, ...); the designation by the rules of
/// [`find_motor`] among that manufacturer's motors only.
pub fn find_by_manufacturer_and_designation(manufacturer: &str, designation: &str) -> Result<ThrustCurveMotor> {
    let query = format!("{} {}", manufacturer.trim(), designation.trim());
    let pool: Vec<&CatalogEntry> = motors().iter().filter(|entry| made_by(entry, manufacturer)).collect();
    match resolve_corpus_last(&pool, designation) {
        Resolved::One(entry) => Ok(entry.motor().clone()),
        Resolved::Several(entries) => Err(ambiguous(&query, &entries)),
        Resolved::None if pool.is_empty() => Err(not_found(&query, motors().iter().collect())),
        Resolved::None => Err(not_found_near(&query, designation, pool)),
    }
}

/// Every curve `query` fits, the one [`find_entry`] takes first: each motor it names (one, or
/// the several of an ambiguous name) with all of that motor's curves, by rule 5's preference.
/// An unknown name is [`find_entry`]'s error.
pub fn catalog_matches(query: &str) -> Result<Vec<&'static CatalogEntry>> {
    let motors_named = match find_in_all(motors(), query)? {
        Found::One(entry) => vec![entry],
        Found::Several(entries) => entries,
    };
    let mut matches = Vec::new();
    for motor in motors_named {
        matches.push(motor);
        matches.extend(other_curves(motor));
    }
    Ok(matches)
}

/// The other curves of `entry`'s motor (same manufacturer, a designation in common), by rule
/// 5's preference: those a name that took `entry` passed over.
pub fn other_curves(entry: &'static CatalogEntry) -> Vec<&'static CatalogEntry> {
    let mut others: Vec<&CatalogEntry> =
        motors().iter().filter(|other| !std::ptr::eq(*other, entry) && same_motor(entry, other)).collect();
    others.sort_by_key(|other| other.keys.preference);
    others
}

/// What a note says when `query` took `entry` over other curves of its motor: which was taken
/// (its source and impulse), which were passed over, and how to name one; `None` when the motor
/// has one curve, or when the query names the curve itself (its file or its digest).
pub fn choice_note(query: &str, entry: &'static CatalogEntry) -> Option<String> {
    let others = other_curves(entry);
    let lower = query.trim().to_ascii_lowercase();
    if others.is_empty() || entry.keys.sources.contains(&lower) || entry.keys.digest == lower {
        return None;
    }
    let curve = |e: &CatalogEntry| {
        format!("{} ({:.1} N s)", e.sources.first().map_or("no file", String::as_str), e.info().total_impulse_ns)
    };
    let passed: Vec<String> = others.iter().map(|e| curve(e)).collect();
    Some(format!(
        "motor `{}` fits {} curves of {}: took {}, not {} (`hpr motors show` lists them; a file or digest names one)",
        query.trim(),
        others.len() + 1,
        entry.display_name(),
        curve(entry),
        passed.join(", ")
    ))
}

fn same_motor(a: &CatalogEntry, b: &CatalogEntry) -> bool {
    a.manufacturer == b.manufacturer && a.keys.identities.iter().any(|identity| b.keys.identities.contains(identity))
}

/// The entry whose curve has OpenRocket's motor digest `digest` (the `<digest>` of an `.ork`
/// file's `<motor>`, see [`super::digest`]), if any.
pub fn find_by_digest(digest: &str) -> Option<&'static CatalogEntry> {
    let digest = digest.trim().to_ascii_lowercase();
    let with_digest = |entry: &&CatalogEntry| entry.keys.digest == digest;
    // The corpus last, as for names: a curve the older collections hold answers as theirs.
    motors()
        .iter()
        .filter(|entry| !entry.keys.from_corpus)
        .find(with_digest)
        .or_else(|| motors().iter().filter(|entry| entry.keys.from_corpus).find(with_digest))
}

/// The motor a design file names, as OpenRocket resolves one (OpenRocket reference §3.1): the curve
/// whose digest is the stored one when the catalogue has it, else the motor its manufacturer
/// and designation name ([`find_by_manufacturer_and_designation`]).
pub fn find_for_design(manufacturer: &str, designation: &str, digest: Option<&str>) -> Result<ThrustCurveMotor> {
    find_entry_for_design(manufacturer, designation, digest).map(|(entry, _)| entry.motor().clone())
}

/// [`find_for_design`]'s entry, and its [`choice_note`] when the manufacturer and designation
/// (no digest of the catalogue's) fit several curves of the motor.
pub fn find_entry_for_design(
    manufacturer: &str,
    designation: &str,
    digest: Option<&str>,
) -> Result<(&'static CatalogEntry, Option<String>)> {
    if let Some(entry) = digest.and_then(find_by_digest) {
        return Ok((entry, None));
    }
    let query = format!("{} {}", manufacturer.trim(), designation.trim());
    let pool: Vec<&CatalogEntry> = motors().iter().filter(|entry| made_by(entry, manufacturer)).collect();
    match resolve_corpus_last(&pool, designation) {
        Resolved::One(entry) => Ok((entry, choice_note(&query, entry))),
        Resolved::Several(entries) => Err(ambiguous(&query, &entries)),
        Resolved::None if pool.is_empty() => Err(not_found(&query, motors().iter().collect())),
        Resolved::None => Err(not_found_near(&query, designation, pool)),
    }
}

/// Every motor a design file's manufacturer and designation could stand for, by the rules of
/// [`find_by_manufacturer_and_designation`], one entry (the preferred curve) per motor, in
/// catalogue order: empty when none fits. For a reader that takes the first of several with a
/// warning, as OpenRocket does (OpenRocket reference §3.1).
pub fn candidates_by_manufacturer_and_designation(manufacturer: &str, designation: &str) -> Vec<&'static CatalogEntry> {
    let pool: Vec<&CatalogEntry> = motors().iter().filter(|entry| made_by(entry, manufacturer)).collect();
    match resolve_corpus_last(&pool, designation) {
        Resolved::One(entry) => vec![entry],
        Resolved::Several(entries) => entries,
        Resolved::None => Vec::new(),
    }
}

/// The entries a listing query selects: all for an empty query; a manufacturer's (`cesaroni`);
/// a class's (`H`, `1/2A`); else every entry one of whose names or common name starts with the
/// query, spaces and hyphens ignored (`H5` lists the H50 to H59 and the H500s; `Cesaroni H1`
/// the Cesaroni H100 to H199).
pub fn search(query: &str) -> Vec<&'static CatalogEntry> {
    let all = motors();
    let query = query.trim();
    if query.is_empty() {
        return all.iter().collect();
    }
    // Names are compared by their letters and digits: a query of none (`ÿþ`, `--`) names no
    // motor, where compared as empty text it would start every name.
    if normalise_designation(query).is_empty() {
        return Vec::new();
    }
    // A class before a manufacturer: `E` is the E class, not Estes (whose code it also is).
    let upper = query.to_ascii_uppercase();
    let is_class =
        upper == "1/4A" || upper == "1/2A" || (upper.len() == 1 && upper.chars().all(|c| c.is_ascii_alphabetic()));
    if is_class {
        return all.iter().filter(|entry| impulse_class(entry.info().total_impulse_ns) == upper).collect();
    }
    let by_maker: Vec<_> = all.iter().filter(|entry| made_by(entry, query)).collect();
    if !by_maker.is_empty() {
        return by_maker;
    }
    let all: Vec<&CatalogEntry> = all.iter().collect();
    let (pool, designation) = split_manufacturer(query, &all);
    let key = normalise_designation(designation);
    pool.into_iter()
        .filter(|entry| {
            entry.keys.common.starts_with(&key) || entry.keys.designations.iter().any(|d| d.starts_with(&key))
        })
        .collect()
}

/// The look-up of [`find_entry`] over any list of entries: by source file, then by name among
/// the older collections, then among the corpus.
fn find_in<'a>(entries: &'a [CatalogEntry], query: &str) -> Result<&'a CatalogEntry> {
    match find_in_all(entries, query)? {
        Found::One(entry) => Ok(entry),
        Found::Several(found) => Err(ambiguous(query.trim(), &found)),
    }
}

/// What a look-up found: one motor, or several (an ambiguous name).
enum Found<'a> {
    One(&'a CatalogEntry),
    Several(Vec<&'a CatalogEntry>),
}

/// [`find_in`]'s look-up, an ambiguous name's motors handed back rather than refused.
fn find_in_all<'a>(entries: &'a [CatalogEntry], query: &str) -> Result<Found<'a>> {
    let trimmed = query.trim();
    if normalise_designation(trimmed).is_empty() {
        return Err(HprError::invalid(format!("a motor's name must hold letters or digits, got `{query}`")));
    }
    let lower = trimmed.to_ascii_lowercase();
    if let Some(entry) = entries.iter().find(|entry| entry.keys.sources.contains(&lower)) {
        return Ok(Found::One(entry));
    }
    let (corpus, older): (Vec<&CatalogEntry>, Vec<&CatalogEntry>) =
        entries.iter().partition(|entry| entry.keys.from_corpus);
    // OpenRocket's digest of a curve names that curve (the older collections' first).
    if lower.len() == 32 && lower.bytes().all(|b| b.is_ascii_hexdigit()) {
        let with_digest = |entry: &&&CatalogEntry| entry.keys.digest == lower;
        if let Some(entry) = older.iter().find(with_digest).or_else(|| corpus.iter().find(with_digest)) {
            return Ok(Found::One(entry));
        }
    }
    let in_older = find_by_name(&older, trimmed);
    if !matches!(in_older, Err(HprError::NotFound(_))) || corpus.is_empty() {
        return in_older;
    }
    match find_by_name(&corpus, trimmed) {
        // Neither has it: the older collections' nearest names, unless the query names a
        // manufacturer only the corpus knows (`Fhehs Pioneer-6K`).
        Err(HprError::NotFound(message))
            if names_a_manufacturer(&corpus, trimmed) && !names_a_manufacturer(&older, trimmed) =>
        {
            Err(HprError::NotFound(message))
        }
        Err(HprError::NotFound(_)) => in_older,
        found => found,
    }
}

/// True when the query's first words name a manufacturer of some of the entries.
fn names_a_manufacturer(entries: &[&CatalogEntry], query: &str) -> bool {
    split_manufacturer(query, entries).0.len() < entries.len()
}

/// Rules 2 to 6 over some entries, for a trimmed, non-empty query.
fn find_by_name<'a>(entries: &[&'a CatalogEntry], trimmed: &str) -> Result<Found<'a>> {
    let all: Vec<&CatalogEntry> = entries.to_vec();
    let (pool, designation) = split_manufacturer(trimmed, entries);
    let by_maker = pool.len() < all.len();
    if by_maker {
        match resolve(&pool, designation, true) {
            Resolved::One(entry) => return Ok(Found::One(entry)),
            Resolved::Several(found) => return Ok(Found::Several(found)),
            Resolved::None => {}
        }
    }
    // The whole query as a designation. Rule 4 only for a single word: after a manufacturer
    // hpr knows, its motors' common names were tried already, and after one it does not
    // (`Klima D9`) another maker's D9 is not what was asked for.
    let one_word = !trimmed.contains(char::is_whitespace);
    match resolve(&all, trimmed, !by_maker && one_word) {
        Resolved::One(entry) => Ok(Found::One(entry)),
        Resolved::Several(found) => Ok(Found::Several(found)),
        // A manufacturer named: the nearest of its motors to the rest of the query.
        Resolved::None if by_maker => Err(not_found_near(trimmed, designation, pool)),
        Resolved::None => Err(not_found(trimmed, all)),
    }
}

/// The entries of the manufacturer the query's first words name, and the rest of the query;
/// or every entry and the whole query.
fn split_manufacturer<'a, 'q>(query: &'q str, entries: &[&'a CatalogEntry]) -> (Vec<&'a CatalogEntry>, &'q str) {
    let words: Vec<(usize, &str)> =
        query.split_whitespace().map(|w| (w.as_ptr() as usize - query.as_ptr() as usize, w)).collect();
    for split in (1..words.len()).rev() {
        let maker_end = words[split - 1].0 + words[split - 1].1.len();
        let maker = &query[..maker_end];
        let pool: Vec<&CatalogEntry> = entries.iter().copied().filter(|entry| made_by(entry, maker)).collect();
        if !pool.is_empty() {
            return (pool, query[words[split].0..].trim());
        }
    }
    (entries.to_vec(), query)
}

fn made_by(entry: &CatalogEntry, maker: &str) -> bool {
    match canonical_manufacturer(maker) {
        Some(canonical) => entry.manufacturer == canonical,
        None => {
            let key = normalise(maker);
            !key.is_empty() && (entry.keys.manufacturer == key || normalise(&entry.manufacturer_in_file) == key)
        }
    }
}

enum Resolved<'a> {
    One(&'a CatalogEntry),
    Several(Vec<&'a CatalogEntry>),
    None,
}

/// [`resolve`] (with rule 4) among a pool's older collections, and among its corpus motors
/// only when those have nothing.
fn resolve_corpus_last<'a>(pool: &[&'a CatalogEntry], designation: &str) -> Resolved<'a> {
    let (corpus, older): (Vec<&CatalogEntry>, Vec<&CatalogEntry>) =
        pool.iter().copied().partition(|entry| entry.keys.from_corpus);
    match resolve(&older, designation, true) {
        Resolved::None => resolve(&corpus, designation, true),
        found => found,
    }
}

fn resolve<'a>(pool: &[&'a CatalogEntry], designation: &str, by_common_names_in_it: bool) -> Resolved<'a> {
    let key = normalise_designation(designation);
    if key.is_empty() {
        return Resolved::None;
    }
    let by_designation: Vec<&CatalogEntry> =
        pool.iter().copied().filter(|entry| entry.keys.designations.contains(&key)).collect();
    let matched = if !by_designation.is_empty() {
        by_designation
    } else {
        let by_common: Vec<&CatalogEntry> = pool.iter().copied().filter(|entry| entry.keys.common == key).collect();
        if by_common.is_empty() && by_common_names_in_it {
            closest_by_common_names(pool, designation)
        } else {
            by_common
        }
    };
    // One motor may have several curves: one group per motor (same manufacturer, a shared
    // identity), each answered by its preferred curve.
    let mut motors: Vec<&CatalogEntry> = Vec::new();
    for entry in matched {
        match motors.iter_mut().find(|kept| same_motor(kept, entry)) {
            Some(kept) if entry.keys.preference < kept.keys.preference => *kept = entry,
            Some(_) => {}
            None => motors.push(entry),
        }
    }
    match motors.len() {
        0 => Resolved::None,
        1 => Resolved::One(motors[0]),
        _ => Resolved::Several(motors),
    }
}

/// Rule 4: the entries of the common names in `designation` whose names agree longest with
/// the query from its common name on.
fn closest_by_common_names<'a>(pool: &[&'a CatalogEntry], designation: &str) -> Vec<&'a CatalogEntry> {
    let (bare, _) = split_delay(designation);
    let (figure, bare) = split_impulse_prefix(bare);
    let figure_class = figure.and_then(|figure| figure.parse::<f64>().ok()).map(impulse_class);
    let mut best: Vec<&CatalogEntry> = Vec::new();
    let mut best_score = 0;
    for (start, class, digits) in class_groups(bare) {
        if figure_class.is_some_and(|figure_class| !class.eq_ignore_ascii_case(figure_class)) {
            continue;
        }
        let common = normalise_designation(&format!("{class}{digits}"));
        let core = normalise_designation(&bare[start..]);
        for entry in pool.iter().copied().filter(|entry| entry.keys.common == common) {
            let score = entry
                .keys
                .designations
                .iter()
                .chain(&entry.keys.identities)
                .map(|name| common_prefix_len(&core, name))
                .max()
                .unwrap_or(0);
            if score > best_score {
                best = vec![entry];
                best_score = score;
            } else if score == best_score && score > 0 {
                best.push(entry);
            }
        }
    }
    best
}

fn ambiguous(query: &str, entries: &[&CatalogEntry]) -> HprError {
    let mut names: Vec<String> = entries.iter().take(LISTED).map(|entry| entry.display_name()).collect();
    if entries.len() > LISTED {
        names.push(format!("and {} more", entries.len() - LISTED));
    }
    HprError::InvalidInput(format!(
        "`{query}` matches {} motors with bundled thrust curves: {}; name one by its manufacturer and full designation",
        entries.len(),
        names.join(", ")
    ))
}

fn not_found(query: &str, pool: Vec<&CatalogEntry>) -> HprError {
    not_found_near(query, query, pool)
}

/// The error for `query`, with the entries of `pool` nearest to `name`.
fn not_found_near(query: &str, name: &str, pool: Vec<&CatalogEntry>) -> HprError {
    let key = normalise_designation(name);
    let mut scored: Vec<(usize, usize, &CatalogEntry)> = pool
        .into_iter()
        .enumerate()
        .map(|(order, entry)| {
            let by_common = edit_distance(&key, &entry.keys.common);
            let by_designation = edit_distance(&key, &normalise_designation(&entry.designation));
            (by_common.min(by_designation), order, entry)
        })
        .collect();
    scored.sort_by_key(|(distance, order, _)| (*distance, *order));
    let mut nearest: Vec<String> = Vec::new();
    for (_, _, entry) in scored {
        let name = entry.display_name();
        if !nearest.contains(&name) {
            nearest.push(name);
        }
        if nearest.len() == NEAREST {
            break;
        }
    }
    HprError::NotFound(format!(
        "no motor with a bundled thrust curve matches `{query}`; nearest: {}",
        nearest.join(", ")
    ))
}
