//! Issue 12, case 3: every reader refuses an input past its size with the limit in the message,
//! having read no more than the limit: `hpr sim /dev/zero` read gigabytes, and an `.hprz` entry
//! of 300 MiB was cut at 256 MiB in silence and failed as a JSON error at column 268426634.

use std::io::Write as _;

use hpr_formats::from_file::{rocket_from_bytes, rocket_from_file, FromFileOptions};
use hpr_formats::motor_file::read_motor_file;
use hpr_formats::size_limit::{read_text_file, InputKind};

#[cfg(unix)]
#[test]
fn an_endless_device_is_refused_at_each_readers_limit() {
    let error = rocket_from_file("/dev/zero", &FromFileOptions::default()).unwrap_err();
    assert_eq!(error.to_string(), "/dev/zero: expected a design file of at most 64 MiB, found more");
    let error = read_motor_file("/dev/zero").unwrap_err();
    assert_eq!(error.to_string(), "/dev/zero: expected a motor file of at most 64 MiB, found more");
    let error = read_text_file("/dev/zero", InputKind::DragTable).unwrap_err();
    assert_eq!(error.to_string(), "/dev/zero: expected a drag table of at most 16 MiB, found more");
}

#[test]
fn a_regular_file_past_the_limit_is_refused_by_its_length() {
    let path = std::env::temp_dir().join(format!("hpr-issue-12-long-{}.csv", std::process::id()));
    let file = std::fs::File::create(&path).unwrap();
    file.set_len(InputKind::DragTable.limit_bytes() + 1).unwrap();
    let error = read_text_file(&path, InputKind::DragTable).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    assert!(error.to_string().ends_with(": expected a drag table of at most 16 MiB, found more"), "{error}");
}

#[test]
fn an_hprz_entry_past_the_limit_says_so() {
    // 65 MiB of spaces deflate to a few hundred kB.
    let mut bytes = std::io::Cursor::new(Vec::new());
    let mut writer = zip::ZipWriter::new(&mut bytes);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    writer.start_file("design.hpr", options).unwrap();
    let spaces = vec![b' '; 1024 * 1024];
    for _ in 0..65 {
        writer.write_all(&spaces).unwrap();
    }
    writer.finish().unwrap();
    let error = rocket_from_bytes(bytes.get_ref(), "big.hprz", &FromFileOptions::default()).unwrap_err();
    assert_eq!(
        error.to_string(),
        "big.hprz:design.hpr: expected an archive's entries unpacked together of at most 64 MiB, found more"
    );
}
