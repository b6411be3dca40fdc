//! The few pieces of SVG the hand-written drawing needs: text escaped, numbers short.

use std::fmt::Write as _;

/// `text` safe inside an SVG element or attribute.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// A pixel coordinate to a hundredth of a pixel.
pub fn px(value: f64) -> String {
    let text = format!("{value:.2}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_owned()
    } else {
        text.to_owned()
    }
}

/// A closed path through `points`, px.
pub fn polygon(class: &str, points: &[(f64, f64)], style: &str) -> String {
    let mut path = String::new();
    for (i, (x, y)) in points.iter().enumerate() {
        let _ = write!(path, "{}{},{} ", if i == 0 { "M" } else { "L" }, px(*x), px(*y));
    }
    path.push('Z');
    format!("<path class=\"{class}\" d=\"{path}\" style=\"{style}\"/>\n")
}

/// A rectangle from `(x0, y0)` to `(x1, y1)`, px, in either order.
pub fn rectangle(class: &str, (x0, y0): (f64, f64), (x1, y1): (f64, f64), style: &str) -> String {
    format!(
        "<rect class=\"{class}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" style=\"{style}\"/>\n",
        px(x0.min(x1)),
        px(y0.min(y1)),
        px((x1 - x0).abs()),
        px((y1 - y0).abs())
    )
}

/// A line of text at `(x, y)`, px.
pub fn text(class: &str, (x, y): (f64, f64), size_px: f64, anchor: &str, content: &str) -> String {
    format!(
        "<text class=\"{class}\" x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{}\" text-anchor=\"{anchor}\">{}</text>\n",
        px(x),
        px(y),
        px(size_px),
        escape(content)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_text_is_escaped() {
        assert_eq!(px(12.5), "12.5");
        assert_eq!(px(3.0), "3");
        assert_eq!(px(-0.001), "0");
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
