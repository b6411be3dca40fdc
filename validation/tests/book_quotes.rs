//! The book quotes sections of the validation reports (the Accuracy chapter's figures); each
//! quote must still equal its report's section, so a report written again with other numbers
//! fails here until the book says the same. `HPR_BLESS=1` copies the reports' sections into the
//! book instead of failing.

use std::path::{Path, PathBuf};

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A report's section: the lines after `heading` up to the next heading of any level, trimmed.
fn section(report: &str, heading: &str) -> Option<String> {
    let mut lines = report.lines().skip_while(|line| *line != heading);
    lines.next()?;
    let body: Vec<&str> = lines.take_while(|line| !line.starts_with('#')).collect();
    Some(body.join("\n").trim().to_string())
}

/// Each `<!-- quote PATH "HEADING" -->` ... `<!-- end quote -->` block of `page`, with the byte
/// range of its body.
fn quotes(page: &str) -> Vec<(String, String, std::ops::Range<usize>)> {
    let mut found = Vec::new();
    let mut rest = 0;
    while let Some(start) = page[rest..].find("<!-- quote ").map(|i| rest + i) {
        let open_end = start + page[start..].find("-->").expect("a quote marker closes") + 3;
        let marker = &page[start + "<!-- quote ".len()..open_end - 3].trim();
        let (path, heading) = marker.split_once(' ').expect("a quote names a report and a heading");
        let close = open_end + page[open_end..].find("<!-- end quote -->").expect("a quote ends");
        found.push((path.to_string(), heading.trim_matches('"').to_string(), open_end..close));
        rest = close;
    }
    found
}

#[test]
fn the_books_quotes_equal_the_reports_they_quote() {
    let bless = hpr_testing::bless();
    let pages = ["docs/src/accuracy.md"];
    let mut checked = 0;
    for page_path in pages {
        let path = repository().join(page_path);
        let mut page = std::fs::read_to_string(&path).unwrap();
        for (report_path, heading, body) in quotes(&page.clone()).into_iter().rev() {
            let report = std::fs::read_to_string(repository().join(&report_path)).unwrap();
            let expected = section(&report, &heading).unwrap_or_else(|| {
                panic!("{page_path} quotes `{heading}` of {report_path}, which has no such heading")
            });
            if bless {
                page.replace_range(body, &format!("\n{expected}\n"));
            } else {
                assert_eq!(
                    page[body].trim(),
                    expected,
                    "{page_path} quotes `{heading}` of {report_path}, and the report now says otherwise: \
                     run `HPR_BLESS=1 cargo test -p hpr-validation --test book_quotes` and read the change"
                );
            }
            checked += 1;
        }
        if bless {
            std::fs::write(&path, page).unwrap();
        }
    }
    assert!(checked >= 5, "the Accuracy chapter quotes its five report sections, found {checked}");
}
