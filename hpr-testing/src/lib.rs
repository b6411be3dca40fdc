//! What every crate's tests share, so that each rule is written once:
//!
//! - **Where the shared data is.** Some tests read third-party files (thrust curves, `.ork`
//!   designs, weather files, flight logs) that are not in the repository. `HPR_SHARED_DATA` names
//!   their folder; without it, `shared/data` beside the repository is looked for.
//! - **Saying a test did not run.** A test that needs those files and finds them absent passes, so
//!   that a clone without them still tests, but it prints why and, where `HPR_SKIP_LOG` names a
//!   file, adds a line to it: `scripts/test.sh` counts those lines at its end.
//! - **Rewriting what was recorded.** `HPR_BLESS` set (to anything) makes every test that
//!   compares with a recorded output write the new one instead.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The folder of the shared data: `$HPR_SHARED_DATA`, else `shared/data` beside the repository.
pub fn shared_data_dir() -> PathBuf {
    match std::env::var_os("HPR_SHARED_DATA") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data"),
    }
}

/// `relative` inside the shared data when it is there; otherwise the test is noted as skipped
/// (see [`skip`]) and `None` is returned, so the test can return.
pub fn shared_data(relative: &str) -> Option<PathBuf> {
    let path = shared_data_dir().join(relative);
    if path.exists() {
        Some(path)
    } else {
        skip(&format!("{} is not there (the shared data)", path.display()));
        None
    }
}

/// Notes that the running test skipped for `reason`: printed, and logged where `HPR_SKIP_LOG`
/// names a file. The test's name is its thread's, which is how the Rust test harness names them.
pub fn skip(reason: &str) {
    let test = std::thread::current().name().unwrap_or("a test").to_string();
    println!("skipped: {reason}");
    if let Some(log) = std::env::var_os("HPR_SKIP_LOG") {
        // A log that cannot be written must not pass for a clean run: it is worth a failed test.
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&log)
            .unwrap_or_else(|error| panic!("HPR_SKIP_LOG {}: {error}", Path::new(&log).display()));
        writeln!(file, "{test}: {reason}").unwrap_or_else(|error| panic!("HPR_SKIP_LOG: {error}"));
    }
}

/// Whether the tests rewrite their recorded outputs (`HPR_BLESS` set) rather than compare.
pub fn bless() -> bool {
    std::env::var_os("HPR_BLESS").is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_file_is_skipped_and_logged_with_the_tests_name() {
        let log = std::env::temp_dir().join(format!("hpr-testing-{}.log", std::process::id()));
        // Only this test sets the variable, and the harness names the thread after the test.
        std::env::set_var("HPR_SKIP_LOG", &log);
        assert_eq!(shared_data("no such folder/no such file"), None);
        std::env::remove_var("HPR_SKIP_LOG");
        let logged = std::fs::read_to_string(&log).unwrap();
        std::fs::remove_file(&log).unwrap();
        assert!(logged.starts_with("tests::a_missing_file_is_skipped_and_logged_with_the_tests_name: "), "{logged}");
        assert!(logged.contains("no such file is not there"), "{logged}");
    }
}
