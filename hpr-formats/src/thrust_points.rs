//! A thrust curve's points read from a file as teams and RocketPy keep them: a RASP `.eng`
//! whose header line is missing or sits in a comment, or a two-column CSV of time and thrust.
//! Such a file gives no masses or sizes; whoever reads it gives those.

use hpr_api::{HprError, Result};

/// The `[time_s, thrust_n]` points of `text` (`file` names it in errors): text after `;` is a
/// comment, fields are split on commas or blanks, lines that are not two numbers before the
/// first point (a header, a RASP header line) are skipped, and one after it is refused with its
/// line. A byte-order mark is ignored.
pub fn read_thrust_points(text: &str, file: &str) -> Result<Vec<[f64; 2]>> {
    let mut points: Vec<[f64; 2]> = Vec::new();
    for (index, raw) in text.trim_start_matches('\u{feff}').lines().enumerate() {
        let line = raw.split(';').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(|c: char| c == ',' || c.is_whitespace()).filter(|f| !f.is_empty()).collect();
        let numbers: Vec<f64> = fields.iter().filter_map(|f| f.parse().ok()).collect();
        if fields.len() != 2 || numbers.len() != 2 {
            if points.is_empty() {
                continue;
            }
            return Err(HprError::Parse {
                file: file.into(),
                line: index + 1,
                message: format!("expected a time and a thrust, found `{line}`"),
            });
        }
        points.push([numbers[0], numbers[1]]);
    }
    if points.is_empty() {
        return Err(HprError::Parse {
            file: file.into(),
            line: 0,
            message: "expected thrust points, found none".into(),
        });
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::read_thrust_points;

    #[test]
    fn an_eng_without_its_header_a_headed_one_and_a_csv_read() {
        let bare = "\u{feff}0 0\n0.003 281.69\n0.05 1436.62\n";
        assert_eq!(read_thrust_points(bare, "m.eng").unwrap(), vec![[0.0, 0.0], [0.003, 281.69], [0.05, 1436.62]]);
        let in_comment = ";L1395-BS 75 621 0 2.475 4.323 CTI \n0.02 100\n0.04 1400\n3.45 0";
        assert_eq!(read_thrust_points(in_comment, "x.eng").unwrap(), vec![[0.02, 100.0], [0.04, 1400.0], [3.45, 0.0]]);
        let headed = "; c\nK828FJ  54.0 579.00 6-10-14-18 1.45000 2.25500 AT\n   0.01    1112.06 \n 2.5 0.0\n";
        assert_eq!(read_thrust_points(headed, "k.eng").unwrap(), vec![[0.01, 1112.06], [2.5, 0.0]]);
        assert_eq!(
            read_thrust_points("time,thrust\n0,3.8\n0.022,4.24\n", "c.csv").unwrap(),
            vec![[0.0, 3.8], [0.022, 4.24]]
        );
    }

    #[test]
    fn a_line_that_is_not_a_point_after_the_first_is_refused_with_its_line() {
        let error = read_thrust_points("0,1\n1,2\nbad line here\n", "c.csv").unwrap_err().to_string();
        assert_eq!(error, "c.csv line 3: expected a time and a thrust, found `bad line here`");
        assert!(read_thrust_points("; nothing\n", "e.eng").is_err());
    }
}
