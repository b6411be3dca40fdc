//! `hpr issues [N] [--json]`: the known errors of hpr's drag and stability, a line each, or one
//! whole: its entry in the book's Known issues chapter and the message a flight that meets it
//! prints.

use clap::Args;
use hpr_api::{HprError, Result};
use hpr_engine::known_issues::{KnownIssue, Paragraph, KNOWN_ISSUES};

/// Arguments of `hpr issues`.
#[derive(Debug, Args)]
pub struct IssuesArgs {
    /// The issue to explain (its number); every issue, a line each, when left out.
    pub number: Option<u32>,
    /// Print JSON (the issues' numbers, kinds, book anchors and whole text) instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Lists the known issues or explains one.
pub fn run(args: &IssuesArgs) -> Result<String> {
    let chosen: Vec<&KnownIssue> = match args.number {
        None => KNOWN_ISSUES.iter().collect(),
        Some(number) => vec![KNOWN_ISSUES.iter().find(|issue| issue.number == number).ok_or_else(|| {
            HprError::NotFound(format!("expected a known issue's number, 1 to {}, found {number}", KNOWN_ISSUES.len()))
        })?],
    };
    if args.json {
        let list: Vec<serde_json::Value> = chosen
            .iter()
            .map(|issue| {
                serde_json::json!({
                    "issue": issue.number,
                    "kind": issue.kind.name(),
                    "fixed": issue.is_fixed(),
                    "url": issue.url(),
                    "text": issue.text(),
                })
            })
            .collect();
        return serde_json::to_string_pretty(&list)
            .map(|text| text + "\n")
            .map_err(|error| HprError::invalid(format!("the known issues would not serialize: {error}")));
    }
    Ok(match args.number {
        None => chosen.iter().map(|issue| format!("{}\n", one_line(issue))).collect(),
        Some(_) => explained(chosen[0]),
    })
}

/// An issue in a line: its number, kind, which way hpr's numbers lean and where to read.
pub fn one_line(issue: &KnownIssue) -> String {
    format!("known issue {} ({}): {}; see {}", issue.number, issue.kind.name(), issue.text().leans, issue.url())
}

/// An issue whole: its title, its entry's paragraphs and the message a flight that meets it
/// prints, each paragraph wrapped for a terminal.
fn explained(issue: &KnownIssue) -> String {
    let text = issue.text();
    let mut out = format!("known issue {}: {} ({})\n{}\n\n", issue.number, text.title, issue.kind.name(), issue.url());
    let mut paragraph = |words: &str| {
        out.push_str(&wrapped(&words.replace("**", ""), 96));
        out.push('\n');
    };
    paragraph(&text.met);
    if let Some(fixed) = &text.fixed {
        paragraph(&format!("Fixed. {fixed}"));
    }
    for part in &text.evidence {
        match part {
            Paragraph::Text(words) => paragraph(words),
            Paragraph::List(items) => {
                for item in items {
                    paragraph(&format!("- {item}"));
                }
            }
        }
    }
    paragraph(&format!("A flight that meets it says what it meets, then: {}", text.message));
    out
}

/// `words` in lines of at most `width` characters (a longer word stands alone).
fn wrapped(words: &str, width: usize) -> String {
    let mut out = String::new();
    let mut line = String::new();
    for word in words.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            out.push_str(&line);
            out.push('\n');
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    out.push_str(&line);
    out.push('\n');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_list_is_a_line_an_issue_and_each_explains_itself() {
        let list = run(&IssuesArgs { number: None, json: false }).unwrap();
        assert_eq!(list.lines().count(), KNOWN_ISSUES.len(), "{list}");
        for line in list.lines() {
            assert!(line.chars().count() <= 160, "{line}");
        }
        assert!(list.contains("known issue 4 (drag): hpr's C_D0 leans low under power"), "{list}");
        assert!(list.contains("see docs/src/known-issues.md#issue-8\n"), "{list}");
        let four = run(&IssuesArgs { number: Some(4), json: false }).unwrap();
        assert!(four.starts_with("known issue 4: Base drag under power below OpenRocket's (drag)\n"), "{four}");
        assert!(four.contains(&KNOWN_ISSUES[3].text().message[..40]), "{four}");
        assert!(four.lines().all(|line| line.chars().count() <= 96), "{four}");
        let one = run(&IssuesArgs { number: Some(1), json: true }).unwrap();
        let json: serde_json::Value = serde_json::from_str(&one).unwrap();
        assert_eq!(json[0]["fixed"], true);
        assert_eq!(json[0]["url"], "docs/src/known-issues.md#issue-1");
    }

    #[test]
    fn a_number_that_is_no_issue_says_which_are() {
        let error = run(&IssuesArgs { number: Some(99), json: false }).unwrap_err();
        assert_eq!(
            error.to_string(),
            format!("expected a known issue's number, 1 to {}, found 99", KNOWN_ISSUES.len())
        );
    }
}
