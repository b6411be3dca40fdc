//! RocketPy's drag-curve CSV files: one `mach,cd` row a line.

use hpr_api::{HprError, Result};

use super::curve::check_row;

/// Reads a drag curve from the text of a two-column CSV file in the form RocketPy ships its
/// drag curves (`data/rockets/calisto/powerOffDragCurve.csv`: lines of `mach,cd`). Blank lines
/// are skipped, fields may carry spaces around them and lines may end in `\r`. One header line
/// (fields that are not numbers, such as `mach,cd`) is allowed before the first row. Every row
/// must have exactly two numbers, a finite Mach number zero or more, strictly above the row
/// before (RocketPy would sort and merge; hpr says where the file is out of order and how to
/// mend it instead: a file out of order may be two curves pasted together), and a
/// finite drag coefficient zero or more. Errors are [`HprError::Parse`] naming `file_name` and
/// the 1-based line.
pub fn read_drag_curve_csv(text: &str, file_name: &str) -> Result<Vec<[f64; 2]>> {
    read_rows(text, file_name, true)
}

/// Reads a drag-curve CSV as [`read_drag_curve_csv`] does, but takes the rows in any order:
/// they are sorted by Mach number, and rows with the same Mach number are merged into one whose
/// drag coefficient is their mean. Several of RocketPy's example curves are written this way
/// (descending, or with repeated Mach numbers from a simulator's output); RocketPy's own
/// `Function` sorts them. Use it knowingly: a file out of order may also be two curves pasted
/// together, which the strict reader would have caught.
pub fn read_drag_curve_csv_any_order(text: &str, file_name: &str) -> Result<Vec<[f64; 2]>> {
    let mut rows = read_rows(text, file_name, false)?;
    rows.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut merged: Vec<[f64; 2]> = Vec::with_capacity(rows.len());
    let mut group = (rows[0], 1.0);
    for &row in &rows[1..] {
        if row[0] == group.0[0] {
            group = ([row[0], group.0[1] + row[1]], group.1 + 1.0);
        } else {
            merged.push([group.0[0], group.0[1] / group.1]);
            group = (row, 1.0);
        }
    }
    merged.push([group.0[0], group.0[1] / group.1]);
    Ok(merged)
}

/// The rows of a drag-curve CSV, checked row by row, and for increasing Mach when `in_order`.
fn read_rows(text: &str, file_name: &str, in_order: bool) -> Result<Vec<[f64; 2]>> {
    let error = |line: usize, message: String| HprError::Parse { file: file_name.to_string(), line, message };
    let mut rows: Vec<[f64; 2]> = Vec::new();
    let mut previous_line = 0;
    let mut seen_content = false;
    for (index, raw) in text.lines().enumerate() {
        let line_number = index + 1;
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let numbers: Vec<Option<f64>> = fields.iter().map(|field| field.parse::<f64>().ok()).collect();
        let is_header = numbers.iter().all(Option::is_none) && line.chars().any(char::is_alphabetic);
        if !seen_content && is_header {
            // The header: names, not numbers, and only before the first row.
            seen_content = true;
            continue;
        }
        seen_content = true;
        if fields.len() != 2 {
            return Err(error(
                line_number,
                format!("expected two comma-separated columns (mach, cd), found {}: `{line}`", fields.len()),
            ));
        }
        let (Some(mach), Some(cd)) = (numbers[0], numbers[1]) else {
            let bad = if numbers[0].is_none() { fields[0] } else { fields[1] };
            return Err(error(line_number, format!("expected a number, found `{bad}`")));
        };
        check_row(mach, cd).map_err(|problem| error(line_number, problem))?;
        if let (true, Some(&[previous_mach, _])) = (in_order, rows.last()) {
            if mach <= previous_mach {
                return Err(error(
                    line_number,
                    format!(
                        "mach must increase from row to row, got {mach} after {previous_mach} on line {previous_line}; sort the rows by Mach number, one row a Mach number, or read the file in any order (Python's `DragTable.from_csv(..., any_order=True)` sorts it and averages repeated rows)"
                    ),
                ));
            }
        }
        rows.push([mach, cd]);
        previous_line = line_number;
    }
    if rows.is_empty() {
        return Err(error(0, "expected at least one `mach,cd` row, found none".to_string()));
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_header_blank_lines_and_carriage_returns() {
        let text = "mach, cd\r\n\r\n0.0, 0.5\r\n0.5,0.55\n 1.0 , 0.7 \n";
        assert_eq!(read_drag_curve_csv(text, "drag.csv").unwrap(), vec![[0.0, 0.5], [0.5, 0.55], [1.0, 0.7]]);
        assert_eq!(read_drag_curve_csv("0.01,01.05", "x.csv").unwrap(), vec![[0.01, 1.05]]);
    }

    #[test]
    fn any_order_sorts_and_merges_repeated_mach_numbers() {
        let text = "1.0,0.7\n0.5,0.5\n0.5,0.6\n0.0,0.4\n";
        assert_eq!(read_drag_curve_csv_any_order(text, "x.csv").unwrap(), vec![[0.0, 0.4], [0.5, 0.55], [1.0, 0.7]]);
        assert!(read_drag_curve_csv(text, "x.csv").is_err());
        assert_eq!(
            read_drag_curve_csv_any_order("0.5,nan\n", "x.csv").unwrap_err().to_string(),
            "x.csv line 1: the drag coefficient must be a finite number, zero or more, got NaN"
        );
        assert!(read_drag_curve_csv_any_order("", "x.csv").is_err());
    }

    #[test]
    fn random_text_gives_rows_or_an_error_never_a_panic() {
        // A fixed xorshift stream of bytes biased toward the characters a CSV is made of.
        let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
        let alphabet = b"0123456789.,-+eE \r\nnaNinfx#";
        for _ in 0..2_000 {
            let mut bytes = Vec::new();
            for _ in 0..(state % 60) {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let pick = (state >> 32) as usize;
                bytes.push(if pick % 10 == 0 { (pick >> 8) as u8 } else { alphabet[pick % alphabet.len()] });
            }
            let text = String::from_utf8_lossy(&bytes);
            for result in [read_drag_curve_csv(&text, "fuzz.csv"), read_drag_curve_csv_any_order(&text, "fuzz.csv")] {
                match result {
                    Ok(rows) => assert!(!rows.is_empty() && rows.windows(2).all(|pair| pair[0][0] < pair[1][0])),
                    Err(error) => {
                        let text = error.to_string();
                        assert!(text.starts_with("fuzz.csv line ") || text.starts_with("fuzz.csv: "), "{error}");
                        assert!(!text.contains("line 0"), "{error}");
                    }
                }
            }
        }
    }

    #[test]
    fn errors_name_the_file_and_the_line() {
        let message = |text: &str| read_drag_curve_csv(text, "drag.csv").unwrap_err().to_string();
        assert_eq!(message(""), "drag.csv: expected at least one `mach,cd` row, found none");
        assert_eq!(message("mach,cd\n"), "drag.csv: expected at least one `mach,cd` row, found none");
        assert_eq!(
            message("0.1,0.5\n0.2,0.5,7\n"),
            "drag.csv line 2: expected two comma-separated columns (mach, cd), found 3: `0.2,0.5,7`"
        );
        assert_eq!(message("0.1,0.5\n0.2,abc\n"), "drag.csv line 2: expected a number, found `abc`");
        assert_eq!(message("0.1,0.5\nmach,cd\n"), "drag.csv line 2: expected a number, found `mach`");
        assert_eq!(
            message("0.1,0.5\n\n0.1,0.6\n"),
            "drag.csv line 3: mach must increase from row to row, got 0.1 after 0.1 on line 1; sort the rows by Mach number, one row a Mach number, or read the file in any order (Python's `DragTable.from_csv(..., any_order=True)` sorts it and averages repeated rows)"
        );
        assert_eq!(
            message("0.1,-0.5\n"),
            "drag.csv line 1: the drag coefficient must be a finite number, zero or more, got -0.5"
        );
        assert_eq!(
            message("0.1 0.5\n"),
            "drag.csv line 1: expected two comma-separated columns (mach, cd), found 1: `0.1 0.5`"
        );
    }
}
