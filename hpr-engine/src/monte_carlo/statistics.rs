//! Spread summaries of a run: mean, standard deviation, percentiles, and landing ellipses.
//!
//! Failed flights carry NaN and are left out of every summary (they are counted elsewhere).

use serde::Serialize;

use super::outcomes::split_body_landing_column;
use super::run::MonteCarlo;

/// Mean, sample standard deviation and the 5, 50 and 95% points of one outcome.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    /// How many finite values went in.
    pub count: usize,
    /// Their mean.
    pub mean: f64,
    /// Their sample standard deviation (n − 1 in the denominator; NaN below two values).
    pub sd: f64,
    /// The 5% point.
    pub p05: f64,
    /// The median.
    pub p50: f64,
    /// The 95% point.
    pub p95: f64,
}

impl Spread {
    /// The spread of the finite values among `values`; NaN figures when there are none.
    pub fn of(values: &[f64]) -> Self {
        let mut finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        finite.sort_by(f64::total_cmp);
        let count = finite.len();
        let mean = if count == 0 { f64::NAN } else { finite.iter().sum::<f64>() / count as f64 };
        let sd = if count < 2 {
            f64::NAN
        } else {
            (finite.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (count - 1) as f64).sqrt()
        };
        Self {
            count,
            mean,
            sd,
            p05: percentile_sorted(&finite, 5.0),
            p50: percentile_sorted(&finite, 50.0),
            p95: percentile_sorted(&finite, 95.0),
        }
    }
}

/// The `percent` point of sorted values, interpolating linearly between order statistics (the
/// definition NumPy's `percentile` uses by default, Hyndman and Fan 1996 type 7).
pub fn percentile_sorted(sorted: &[f64], percent: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let rank = percent / 100.0 * (n - 1) as f64;
            let below = rank.floor() as usize;
            let above = (below + 1).min(n - 1);
            sorted[below] + (rank - below as f64) * (sorted[above] - sorted[below])
        }
    }
}

/// An ellipse on the ground around the mean landing point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Ellipse {
    /// What share of landings it is meant to hold (0.5, 0.95).
    pub probability: f64,
    /// Its centre east of the pad, m.
    pub center_east_m: f64,
    /// Its centre north of the pad, m.
    pub center_north_m: f64,
    /// Half its long axis, m.
    pub semi_major_m: f64,
    /// Half its short axis, m.
    pub semi_minor_m: f64,
    /// The long axis's direction, degrees clockwise from north, in [0, 180).
    pub major_axis_bearing_deg: f64,
}

impl Ellipse {
    /// Its outline as `points` steps round it, east and north of the pad, m, from the major
    /// axis's forward end (along its bearing) clockwise, the first point repeated last.
    pub fn outline_m(&self, points: usize) -> Vec<(f64, f64)> {
        let bearing = self.major_axis_bearing_deg.to_radians();
        // The major axis's unit vector (east, north), and the minor one's, 90° clockwise of it.
        let (major, minor) = ((bearing.sin(), bearing.cos()), (bearing.cos(), -bearing.sin()));
        (0..=points)
            .map(|i| {
                let angle = 2.0 * std::f64::consts::PI * i as f64 / points.max(1) as f64;
                let (a, b) = (self.semi_major_m * angle.cos(), self.semi_minor_m * angle.sin());
                (self.center_east_m + a * major.0 + b * minor.0, self.center_north_m + a * major.1 + b * minor.1)
            })
            .collect()
    }
}

/// One body's landings in a run: its name, each landing's flight, the points east and north of
/// the pad (m) and on the map (degrees), and its 1, 2 and 3 sigma ellipses.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyLandings {
    /// The body's name (`rocket` for a run whose rockets don't come apart).
    pub body: String,
    /// Each landing's flight, by its index in the run.
    pub flights: Vec<usize>,
    /// Each landing east of the pad, m.
    pub east_m: Vec<f64>,
    /// Each landing north of the pad, m.
    pub north_m: Vec<f64>,
    /// Each landing's latitude, degrees north.
    pub latitude_deg: Vec<f64>,
    /// Each landing's longitude, degrees east.
    pub longitude_deg: Vec<f64>,
    /// Its [`sigma_ellipses`], with three landings or more.
    pub sigma_ellipses: Option<[Ellipse; 3]>,
}

/// A run's landings body by body: a staged run's each body's own (its `{body}.landing_*`
/// columns, in the stack's order), any other run's the rocket's; the failed flights, which
/// have none, left out.
pub fn landings_by_body(run: &MonteCarlo) -> Vec<BodyLandings> {
    let mut bodies: Vec<&str> = Vec::new();
    for column in &run.outcome_columns {
        if let Some((body, _)) = split_body_landing_column(column) {
            if !bodies.contains(&body) {
                bodies.push(body);
            }
        }
    }
    if bodies.is_empty() {
        return vec![body_landings(run, "rocket", "")];
    }
    bodies.into_iter().map(|body| body_landings(run, body, &format!("{body}."))).collect()
}

/// The landings in the columns named `prefix` and the landing field, as body `body`'s.
fn body_landings(run: &MonteCarlo, body: &str, prefix: &str) -> BodyLandings {
    let column = |field: &str| run.column(&format!("{prefix}{field}")).unwrap_or_default();
    let (east, north) = (column("landing_east_m"), column("landing_north_m"));
    let (latitude, longitude) = (column("landing_latitude_deg"), column("landing_longitude_deg"));
    let index = run.column("flight").unwrap_or_default();
    let mut landings = BodyLandings {
        body: body.to_owned(),
        flights: Vec::new(),
        east_m: Vec::new(),
        north_m: Vec::new(),
        latitude_deg: Vec::new(),
        longitude_deg: Vec::new(),
        sigma_ellipses: None,
    };
    for (i, (&e, &n)) in east.iter().zip(&north).enumerate() {
        if !(e.is_finite() && n.is_finite()) {
            continue;
        }
        landings.flights.push(index.get(i).map_or(i, |&f| f as usize));
        landings.east_m.push(e);
        landings.north_m.push(n);
        landings.latitude_deg.push(latitude.get(i).copied().unwrap_or(f64::NAN));
        landings.longitude_deg.push(longitude.get(i).copied().unwrap_or(f64::NAN));
    }
    landings.sigma_ellipses = sigma_ellipses(&landings.east_m, &landings.north_m);
    landings
}

/// The landing ellipses of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LandingEllipses {
    /// Holds half of the landings, if they scatter as a bivariate normal.
    pub confidence_50: Ellipse,
    /// Holds 95% of the landings, if they scatter as a bivariate normal.
    pub confidence_95: Ellipse,
    /// Holds the next flight's landing with 95% probability, allowing for the mean and
    /// covariance being estimated from this run (Hotelling's T² prediction region).
    pub prediction_95: Ellipse,
}

impl LandingEllipses {
    /// The ellipses of the landings whose east and north are both finite; `None` below three.
    ///
    /// A bivariate normal's equal-density contour holding probability p is the Mahalanobis
    /// radius k with k² = −2 ln(1 − p) (the χ² law with 2 degrees of freedom). The prediction
    /// region for one more draw, with mean and covariance estimated from n draws, has
    /// k² = 2(n − 1)(n + 1) / (n(n − 2)) · F(2, n − 2; p), and the F quantile with 2 numerator
    /// degrees of freedom has the closed form F = (m/2)((1 − p)^(−2/m) − 1), m = n − 2
    /// (Chew 1966, J. Amer. Statist. Assoc. 61(315):605-617).
    pub fn of(east_m: &[f64], north_m: &[f64]) -> Option<Self> {
        let scatter = Scatter::of(east_m, north_m)?;
        let count = scatter.count as f64;
        let ellipse = |probability: f64, k_squared: f64| scatter.ellipse(probability, k_squared);
        let chi2 = |p: f64| -2.0 * (1.0 - p).ln();
        let m = count - 2.0;
        let f_quantile = 0.5 * m * ((1.0 - 0.95_f64).powf(-2.0 / m) - 1.0);
        let prediction_k2 = 2.0 * (count - 1.0) * (count + 1.0) / (count * (count - 2.0)) * f_quantile;
        Some(Self {
            confidence_50: ellipse(0.5, chi2(0.5)),
            confidence_95: ellipse(0.95, chi2(0.95)),
            prediction_95: ellipse(0.95, prediction_k2),
        })
    }
}

/// The 1, 2 and 3 standard-deviation ellipses of the landings whose east and north are both
/// finite (Mahalanobis radius k = 1, 2, 3 of their covariance; a bivariate normal puts
/// 1 − exp(−k²/2) of its landings inside each: 39.3%, 86.5% and 98.9%); `None` below three.
pub fn sigma_ellipses(east_m: &[f64], north_m: &[f64]) -> Option<[Ellipse; 3]> {
    let scatter = Scatter::of(east_m, north_m)?;
    Some([1.0, 2.0, 3.0].map(|k: f64| scatter.ellipse(1.0 - (-0.5 * k * k).exp(), k * k)))
}

/// Landing points' mean and the axes of their covariance.
struct Scatter {
    count: usize,
    mean_east_m: f64,
    mean_north_m: f64,
    major_variance_m2: f64,
    minor_variance_m2: f64,
    bearing_deg: f64,
}

impl Scatter {
    /// The scatter of the points whose east and north are both finite; `None` below three.
    fn of(east_m: &[f64], north_m: &[f64]) -> Option<Self> {
        let points: Vec<(f64, f64)> =
            east_m.iter().zip(north_m).map(|(&e, &n)| (e, n)).filter(|(e, n)| e.is_finite() && n.is_finite()).collect();
        let n = points.len();
        if n < 3 {
            return None;
        }
        let count = n as f64;
        let mean_e = points.iter().map(|p| p.0).sum::<f64>() / count;
        let mean_n = points.iter().map(|p| p.1).sum::<f64>() / count;
        let (mut see, mut snn, mut sen) = (0.0, 0.0, 0.0);
        for (e, north) in &points {
            see += (e - mean_e).powi(2);
            snn += (north - mean_n).powi(2);
            sen += (e - mean_e) * (north - mean_n);
        }
        let (cee, cnn, cen) = (see / (count - 1.0), snn / (count - 1.0), sen / (count - 1.0));
        // Eigenvalues of the symmetric 2×2 covariance, and the major axis's angle.
        let half_trace = 0.5 * (cee + cnn);
        let root = (0.25 * (cee - cnn).powi(2) + cen * cen).sqrt();
        // Angle of the major axis from east, counter-clockwise; turned into a bearing from north.
        let angle_from_east = 0.5 * (2.0 * cen).atan2(cee - cnn);
        Some(Self {
            count: n,
            mean_east_m: mean_e,
            mean_north_m: mean_n,
            major_variance_m2: half_trace + root,
            minor_variance_m2: (half_trace - root).max(0.0),
            bearing_deg: (90.0 - angle_from_east.to_degrees()).rem_euclid(180.0),
        })
    }

    /// The ellipse of Mahalanobis radius √`k_squared`, said to hold `probability`.
    fn ellipse(&self, probability: f64, k_squared: f64) -> Ellipse {
        Ellipse {
            probability,
            center_east_m: self.mean_east_m,
            center_north_m: self.mean_north_m,
            semi_major_m: (k_squared * self.major_variance_m2).sqrt(),
            semi_minor_m: (k_squared * self.minor_variance_m2).sqrt(),
            major_axis_bearing_deg: self.bearing_deg,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::monte_carlo::draws::FlightRng;

    #[test]
    fn percentiles_match_numpys_default() {
        // numpy.percentile([1, 2, 3, 4], [5, 50, 95]) = [1.15, 2.5, 3.85]
        let values = [4.0, 1.0, 3.0, 2.0, f64::NAN];
        let spread = Spread::of(&values);
        assert_eq!(spread.count, 4);
        assert!((spread.p05 - 1.15).abs() < 1e-12);
        assert!((spread.p50 - 2.5).abs() < 1e-12);
        assert!((spread.p95 - 3.85).abs() < 1e-12);
        assert!((spread.mean - 2.5).abs() < 1e-12);
        assert!((spread.sd - (5.0_f64 / 3.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn an_empty_spread_is_nan_not_a_panic() {
        let spread = Spread::of(&[f64::NAN]);
        assert_eq!(spread.count, 0);
        assert!(spread.mean.is_nan() && spread.p50.is_nan());
    }

    #[test]
    fn ellipses_hold_the_share_of_landings_they_claim() {
        // Landings scattered 100 m along a bearing of 30° and 40 m across it.
        let mut rng = FlightRng::new(9, 0);
        let bearing = 30.0_f64.to_radians();
        let (along, across) = (bearing.sin(), bearing.cos());
        let n = 4000;
        let (mut east, mut north) = (Vec::new(), Vec::new());
        for _ in 0..n {
            let (a, c) = (100.0 * rng.standard_normal(), 40.0 * rng.standard_normal());
            // The cross-axis unit vector is the along-axis one turned 90° clockwise.
            east.push(500.0 + a * along + c * across);
            north.push(-200.0 + a * across - c * along);
        }
        let ellipses = LandingEllipses::of(&east, &north).unwrap();
        let e95 = ellipses.confidence_95;
        assert!((e95.center_east_m - 500.0).abs() < 5.0);
        assert!((e95.major_axis_bearing_deg - 30.0).abs() < 2.0, "bearing {}", e95.major_axis_bearing_deg);
        let k95 = (-2.0 * 0.05_f64.ln()).sqrt();
        assert!((e95.semi_major_m / (100.0 * k95) - 1.0).abs() < 0.05);
        assert!((e95.semi_minor_m / (40.0 * k95) - 1.0).abs() < 0.05);
        for (ellipse, share) in [(ellipses.confidence_50, 0.5), (e95, 0.95)] {
            let inside = east.iter().zip(&north).filter(|(&e, &no)| inside_ellipse(&ellipse, e, no)).count();
            let measured = inside as f64 / n as f64;
            assert!((measured - share).abs() < 0.025, "{share}: {measured}");
        }
        assert!(ellipses.prediction_95.semi_major_m > e95.semi_major_m);
    }

    #[test]
    fn an_outline_reaches_its_axes_ends_and_the_sigma_ellipses_grow_by_one_sigma() {
        let ellipse = Ellipse {
            probability: 0.39,
            center_east_m: 100.0,
            center_north_m: -50.0,
            semi_major_m: 30.0,
            semi_minor_m: 10.0,
            major_axis_bearing_deg: 90.0,
        };
        let outline = ellipse.outline_m(4);
        // Bearing 90°: the major axis runs east; the first point is its east end, then south.
        assert!((outline[0].0 - 130.0).abs() < 1e-9 && (outline[0].1 + 50.0).abs() < 1e-9);
        assert!((outline[1].0 - 100.0).abs() < 1e-9 && (outline[1].1 + 60.0).abs() < 1e-9);
        assert_eq!(outline.len(), 5);
        let (east, north) = ([0.0, 2.0, 0.0, 2.0], [0.0, 0.0, 1.0, 1.0]);
        let [one, two, three] = sigma_ellipses(&east, &north).unwrap();
        assert!((two.semi_major_m - 2.0 * one.semi_major_m).abs() < 1e-12);
        assert!((three.semi_minor_m - 3.0 * one.semi_minor_m).abs() < 1e-12);
        assert!((one.probability - 0.393_469).abs() < 1e-6 && (three.probability - 0.988_891).abs() < 1e-6);
    }

    fn inside_ellipse(ellipse: &Ellipse, east: f64, north: f64) -> bool {
        let bearing = ellipse.major_axis_bearing_deg.to_radians();
        let (de, dn) = (east - ellipse.center_east_m, north - ellipse.center_north_m);
        let along = de * bearing.sin() + dn * bearing.cos();
        let across = de * bearing.cos() - dn * bearing.sin();
        (along / ellipse.semi_major_m).powi(2) + (across / ellipse.semi_minor_m).powi(2) <= 1.0
    }
}
