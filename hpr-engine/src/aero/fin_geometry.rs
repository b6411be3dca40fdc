//! A fin's outline as a polygon, and the integrals over it that the aerodynamics and the mass
//! model need: area, mean aerodynamic chord, its position, sweep, moments.
//!
//! Any outline (trapezoid, ellipse, free-form) is a polygon in the fin's plane, `x` aft of the
//! root's leading edge and `y` out from the body surface. Integrals run over span-wise strips, as
//! OpenRocket's `FinSetCalc` does (Physics reference §4.2): at a height `y` the chord `c(y)` is the
//! total length of the outline's crossing with the line at that height, and its leading edge the
//! first crossing. Strip edges fall on every vertex's height and two-point Gauss–Legendre
//! quadrature is used inside each strip, so polynomials of degree three in `y` (every integral
//! here over a trapezoid) are integrated exactly; curved outlines converge with the number of
//! points that describe them.

use hpr_api::{HprError, Result};

use crate::rocket::component::Planform;

/// How many points describe an elliptical fin's half-ellipse.
const ELLIPSE_POINTS: usize = 97;
/// Extra, evenly spaced strip edges across the span (besides the vertices' heights).
const EVEN_STRIPS: usize = 64;

/// A fin outline's integrals. Positions are in the fin's plane: `x` aft of the root's leading
/// edge, `y` out from the body surface.
#[derive(Debug, Clone, PartialEq)]
pub struct FinGeometry {
    /// The outline, closed by the root chord.
    pub polygon_m: Vec<[f64; 2]>,
    /// Root chord, m.
    pub root_chord_m: f64,
    /// Span, m.
    pub span_m: f64,
    /// Area of one side of one fin, m².
    pub area_m2: f64,
    /// Mean aerodynamic chord c̄ = ∫c² dy / A, m.
    pub mac_length_m: f64,
    /// The MAC's leading edge, ∫x_LE c dy / A, m.
    pub mac_leading_edge_m: f64,
    /// The MAC's height, ∫y c dy / A, m.
    pub mac_span_position_m: f64,
    /// Mid-chord sweep Γ_c, rad: from the root's mid-chord to the tip's.
    pub midchord_sweep_rad: f64,
    /// Leading-edge sweep Γ_L, rad: from the root's leading edge to the tip's.
    pub leading_edge_sweep_rad: f64,
    /// ∫x dA, m³ (the area's centroid is this over the area).
    pub first_moment_x_m3: f64,
    /// ∫x² dA, m⁴.
    pub second_moment_x_m4: f64,
    /// ∫y dA, m³.
    pub first_moment_y_m3: f64,
    /// ∫y² dA, m⁴.
    pub second_moment_y_m4: f64,
}

impl FinGeometry {
    /// The integrals of a planform; refuses an outline with no area or one that is not a fin.
    pub fn new(planform: &Planform) -> Result<Self> {
        let polygon = polygon_of(planform)?;
        integrate(polygon)
    }

    /// ∫ c(y)(r + y)² dy over the span, m⁴: the roll damping sum of Physics reference §4.3 for a fin on
    /// a body of radius `body_radius_m` (y measured from the axis).
    pub fn roll_damping_sum_m4(&self, body_radius_m: f64) -> f64 {
        strip_integral(&self.polygon_m, self.span_m, |y, segments| {
            let chord: f64 = segments.iter().map(|(a, b)| b - a).sum();
            chord * (body_radius_m + y) * (body_radius_m + y)
        })
    }

    /// The aspect ratio of two fins joined at their roots, 2s²/A.
    pub fn aspect_ratio(&self) -> f64 {
        2.0 * self.span_m * self.span_m / self.area_m2
    }
}

fn polygon_of(planform: &Planform) -> Result<Vec<[f64; 2]>> {
    match planform {
        Planform::Trapezoidal { root_chord_m, tip_chord_m, span_m, sweep_m } => {
            for (name, value) in [("a fin's root chord", *root_chord_m), ("a fin's span", *span_m)] {
                hpr_api::require_positive(name, value, "m")?;
            }
            hpr_api::require_non_negative("a fin's tip chord", *tip_chord_m, "m")?;
            hpr_api::require_finite("a fin's sweep", *sweep_m, "m")?;
            Ok(vec![[0.0, 0.0], [*sweep_m, *span_m], [sweep_m + tip_chord_m, *span_m], [*root_chord_m, 0.0]])
        }
        Planform::Elliptical { root_chord_m, span_m } => {
            hpr_api::require_positive("a fin's root chord", *root_chord_m, "m")?;
            hpr_api::require_positive("a fin's span", *span_m, "m")?;
            Ok((0..ELLIPSE_POINTS)
                .map(|i| {
                    let phi = std::f64::consts::PI * i as f64 / (ELLIPSE_POINTS - 1) as f64;
                    [0.5 * root_chord_m * (1.0 - phi.cos()), span_m * phi.sin()]
                })
                .collect())
        }
        Planform::FreeForm { points_m } => {
            if points_m.len() < 3 {
                return Err(HprError::invalid(format!(
                    "a free-form fin needs at least 3 points, got {}",
                    points_m.len()
                )));
            }
            let first = points_m[0];
            let last = points_m[points_m.len() - 1];
            for (i, p) in points_m.iter().enumerate() {
                if !(p[0].is_finite() && p[1].is_finite()) || p[1] < -1e-12 {
                    return Err(HprError::invalid(format!(
                        "a free-form fin's point {i} must be finite with y zero or more, got ({}, {})",
                        p[0], p[1]
                    )));
                }
            }
            if first[1].abs() > 1e-12 || last[1].abs() > 1e-12 || last[0] <= first[0] {
                return Err(HprError::invalid(format!(
                    "a free-form fin must start and end on the root (y = 0) with the last point aft of the first, got ({}, {}) and ({}, {})",
                    first[0], first[1], last[0], last[1]
                )));
            }
            Ok(points_m.iter().map(|p| [p[0] - first[0], p[1].max(0.0)]).collect())
        }
    }
}

/// The crossings of the closed polygon with the line at height `y`, as sorted (start, end)
/// segments inside it.
///
/// `xs` is scratch space for the crossings, kept by the caller so the many strips of an
/// integral allocate nothing.
fn segments_at(polygon: &[[f64; 2]], y: f64, out: &mut Vec<(f64, f64)>, xs: &mut Vec<f64>) {
    out.clear();
    xs.clear();
    let n = polygon.len();
    for i in 0..n {
        let [x1, y1] = polygon[i];
        let [x2, y2] = polygon[(i + 1) % n];
        // Half-open rule so a vertex on the line is counted once.
        if (y1 <= y && y < y2) || (y2 <= y && y < y1) {
            xs.push(x1 + (y - y1) * (x2 - x1) / (y2 - y1));
        }
    }
    xs.sort_by(f64::total_cmp);
    for pair in xs.chunks_exact(2) {
        out.push((pair[0], pair[1]));
    }
}

/// ∫₀ˢ f(y, segments(y)) dy by two-point Gauss–Legendre on strips whose edges include every
/// vertex's height.
fn strip_integral(polygon: &[[f64; 2]], span: f64, f: impl Fn(f64, &[(f64, f64)]) -> f64) -> f64 {
    let [total] = strip_integrals(polygon, span, |y, segments| [f(y, segments)]);
    total
}

/// [`strip_integral`] of `N` integrands at once: the strips and their segments are found once
/// for all of them, and each sum is taken in the same order as alone.
fn strip_integrals<const N: usize>(
    polygon: &[[f64; 2]],
    span: f64,
    f: impl Fn(f64, &[(f64, f64)]) -> [f64; N],
) -> [f64; N] {
    let mut edges: Vec<f64> = polygon.iter().map(|p| p[1]).filter(|y| *y > 0.0 && *y < span).collect();
    edges.extend((0..=EVEN_STRIPS).map(|i| span * i as f64 / EVEN_STRIPS as f64));
    edges.sort_by(f64::total_cmp);
    edges.dedup_by(|a, b| (*a - *b).abs() < 1e-15 * span.max(1.0));
    let g = 0.5 / 3f64.sqrt();
    let mut segments = Vec::new();
    let mut crossings = Vec::with_capacity(8);
    let mut totals = [0.0; N];
    for w in edges.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (mid, half) = (0.5 * (a + b), b - a);
        for y in [mid - g * half, mid + g * half] {
            segments_at(polygon, y, &mut segments, &mut crossings);
            for (total, value) in totals.iter_mut().zip(f(y, &segments)) {
                *total += 0.5 * half * value;
            }
        }
    }
    totals
}

fn integrate(polygon: Vec<[f64; 2]>) -> Result<FinGeometry> {
    let span = polygon.iter().map(|p| p[1]).fold(0.0, f64::max);
    let root = polygon.iter().filter(|p| p[1].abs() < 1e-12).map(|p| p[0]).fold(0.0, f64::max);
    if span <= 0.0 || root <= 0.0 {
        return Err(HprError::invalid(format!(
            "a fin needs a span and a root chord above zero, got {span} m and {root} m"
        )));
    }
    let chord = |s: &[(f64, f64)]| s.iter().map(|(a, b)| b - a).sum::<f64>();
    // Seven integrals over the same strips: the area, ∫c², the leading edge's and the span's
    // moments, and the chordwise moments.
    let [area, c2, le, yc, y2, x1, x2] = strip_integrals(&polygon, span, |y, s| {
        let c = chord(s);
        [
            c,
            c.powi(2),
            s.first().map_or(0.0, |f| f.0) * c,
            y * c,
            y * y * c,
            s.iter().map(|(a, b)| 0.5 * (b * b - a * a)).sum(),
            s.iter().map(|(a, b)| (b.powi(3) - a.powi(3)) / 3.0).sum(),
        ]
    });
    if area <= 1e-12 * span * root {
        return Err(HprError::invalid(format!("a fin's outline must enclose an area, got {area} m²")));
    }
    // The tip: the outline's points at the full span (one point for a pointed tip).
    let tip: Vec<f64> = polygon.iter().filter(|p| p[1] >= span * (1.0 - 1e-9)).map(|p| p[0]).collect();
    let tip_le = tip.iter().copied().fold(f64::INFINITY, f64::min);
    let tip_te = tip.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let midchord_sweep = ((0.5 * (tip_le + tip_te) - 0.5 * root) / span).atan();
    let leading_edge_sweep = (tip_le / span).atan();
    Ok(FinGeometry {
        root_chord_m: root,
        span_m: span,
        area_m2: area,
        mac_length_m: c2 / area,
        mac_leading_edge_m: le / area,
        mac_span_position_m: yc / area,
        midchord_sweep_rad: midchord_sweep,
        leading_edge_sweep_rad: leading_edge_sweep,
        first_moment_x_m3: x1,
        second_moment_x_m4: x2,
        first_moment_y_m3: yc,
        second_moment_y_m4: y2,
        polygon_m: polygon,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn worked_example_fin() -> FinGeometry {
        // Physics reference §4.5: C_r 0.20, C_t 0.10, s 0.10, X_t 0.10.
        FinGeometry::new(&Planform::Trapezoidal { root_chord_m: 0.2, tip_chord_m: 0.1, span_m: 0.1, sweep_m: 0.1 })
            .unwrap()
    }

    #[test]
    fn the_worked_example_fin_has_the_sheets_geometry() {
        let fin = worked_example_fin();
        let tol = 1e-9;
        assert!((fin.area_m2 - 0.015).abs() < tol);
        assert!((fin.aspect_ratio() - 1.333333333).abs() < 1e-8);
        assert!((fin.midchord_sweep_rad.to_degrees() - 26.5651).abs() < 1e-4);
        assert!((fin.mac_span_position_m - 0.044444444).abs() < 1e-8);
        assert!((fin.mac_length_m - 0.155555556).abs() < 1e-8);
        // Quarter-MAC point = Barrowman's X_f = 0.083333 m.
        assert!((fin.mac_leading_edge_m + 0.25 * fin.mac_length_m - 0.0833333333).abs() < 1e-8);
        assert!((fin.roll_damping_sum_m4(0.05) - 1.458333e-4).abs() < 1e-9);
    }

    #[test]
    fn the_alpha_iii_fin_cp_is_barrowmans() {
        let fin = FinGeometry::new(&Planform::Trapezoidal {
            root_chord_m: 0.05,
            tip_chord_m: 0.03,
            span_m: 0.05,
            sweep_m: 0.02,
        })
        .unwrap();
        assert!((fin.mac_leading_edge_m + 0.25 * fin.mac_length_m - 0.019375).abs() < 1e-9);
    }

    #[test]
    fn a_free_form_trapezoid_equals_the_trapezoid() {
        let trapezoid = worked_example_fin();
        let free =
            FinGeometry::new(&Planform::FreeForm { points_m: vec![[0.0, 0.0], [0.1, 0.1], [0.2, 0.1], [0.2, 0.0]] })
                .unwrap();
        assert!((free.area_m2 - trapezoid.area_m2).abs() < 1e-12);
        assert!((free.mac_length_m - trapezoid.mac_length_m).abs() < 1e-12);
        assert!((free.second_moment_x_m4 - trapezoid.second_moment_x_m4).abs() < 1e-12);
    }

    #[test]
    fn an_elliptical_fin_has_the_ellipse_area() {
        let fin = FinGeometry::new(&Planform::Elliptical { root_chord_m: 0.1, span_m: 0.06 }).unwrap();
        let exact = std::f64::consts::PI * 0.05 * 0.06 / 2.0;
        assert!((fin.area_m2 - exact).abs() / exact < 2e-3, "{}", fin.area_m2);
        assert!(fin.midchord_sweep_rad.abs() < 1e-9);
    }

    #[test]
    fn a_bad_outline_is_refused_with_what_was_given() {
        let error = FinGeometry::new(&Planform::FreeForm { points_m: vec![[0.0, 0.0], [0.1, 0.1]] }).unwrap_err();
        assert_eq!(error.to_string(), "a free-form fin needs at least 3 points, got 2");
        let error =
            FinGeometry::new(&Planform::Trapezoidal { root_chord_m: 0.0, tip_chord_m: 0.1, span_m: 0.1, sweep_m: 0.0 })
                .unwrap_err();
        assert_eq!(error.to_string(), "a fin's root chord must be a finite number above zero, got 0 m");
    }
}
