//! The U.S. Standard Atmosphere 1976 below 86 km, registered as `ussa1976`.

use std::sync::LazyLock;

use hpr_api::{AirState, Atmosphere, AtmosphereContext, HprError, Result};
use serde::{Deserialize, Serialize};

/// The U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562, Part 1), in its
/// defining equations: geopotential height H = r₀Z/(r₀ + Z) (eq. 18), molecular-scale
/// temperature linear in H in seven layers (eq. 23, Table 4), pressure from the hydrostatic
/// equation in each layer (eqs. 33a, 33b), density from the gas law (eq. 42), speed of sound
/// from T_M (eq. 50) and viscosity by Sutherland's law on the kinetic temperature (eq. 51). The
/// kinetic temperature is T = T_M·M/M₀, with M/M₀ linear between the rows of Table 8 from 80 to
/// 86 km and 1 below. The 1976 constants are used as adopted (R* = 8.31432 J/(mol·K), M₀ =
/// 0.0289644 kg/mol, g₀ = 9.80665 m/s², r₀ = 6 356 766 m), not the CODATA ones: with CODATA's
/// R* the pressure would drift by 2.6e-5 at 11 km. Layer-base temperatures and pressures are
/// derived by continuity from T₀ = 288.15 K and p₀ = 101 325 Pa, which reproduces the standard's
/// printed base pressures to 2e-7.
///
/// Range and what happens outside it, by geometric height Z above sea level:
/// - −5 km ≤ Z ≤ 86 km: the standard (below 0 m, layer 0's lapse rate carries on down, as
///   the standard's own tables below sea level do).
/// - Z > 86 km: the temperature is held at its 86 km value and the pressure decays
///   isothermally with geopotential height (an exponential with a scale height of about
///   5.5 km). The real atmosphere warms again above 90 km, so this is a documented stand-in,
///   chosen because it is continuous, positive and finite at every height: a rocket that gets
///   there sees essentially no air either way.
/// - Z < −5 km or not finite: an [`HprError::Model`].
///
/// Units: heights m, temperatures K, pressure Pa, density kg/m³, speed m/s, viscosity Pa·s.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ussa1976 {}

hpr_api::register_model! {
    Atmosphere, Ussa1976,
    name: "ussa1976",
    summary: "U.S. Standard Atmosphere 1976, 0 to 86 km geometric (isothermal above, layer 0 down to -5 km)",
    source: "NOAA/NASA/USAF, U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562, Part 1, eqs. 18, 23, 33a-b, 42, 50, 51, Tables 4 and 8",
    parameters: [],
    example: Ussa1976 {},
}

/// Universal gas constant as the 1976 standard adopted it, J/(mol·K).
const GAS_CONSTANT_J_MOL_K: f64 = 8.31432;
/// Standard gravity, m/s² (also m²/(s²·m′) for geopotential metres).
const STANDARD_GRAVITY_M_S2: f64 = 9.80665;
/// Sea-level mean molar mass of air, kg/mol.
const SEA_LEVEL_MOLAR_MASS_KG_MOL: f64 = 0.028_964_4;
/// The effective Earth radius the standard uses between geometric and geopotential height, m.
const EARTH_RADIUS_M: f64 = 6_356_766.0;
/// Ratio of specific heats of air.
const HEAT_CAPACITY_RATIO: f64 = 1.40;
/// Sutherland's β, kg/(s·m·K^½).
const SUTHERLAND_BETA: f64 = 1.458e-6;
/// Sutherland's constant S, K.
const SUTHERLAND_S_K: f64 = 110.4;
/// Sea-level temperature, K.
const SEA_LEVEL_TEMPERATURE_K: f64 = 288.15;
/// Sea-level pressure, Pa.
const SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;
/// The hydrostatic constant g₀M₀/R*, K/m′.
const HYDROSTATIC_K_PER_M: f64 = STANDARD_GRAVITY_M_S2 * SEA_LEVEL_MOLAR_MASS_KG_MOL / GAS_CONSTANT_J_MOL_K;
/// γR*/M₀, m²/(s²·K): the speed of sound squared per kelvin of T_M (eq. 50), folded into one
/// constant so a call does not divide.
const SOUND_SPEED_SQUARED_PER_K: f64 = HEAT_CAPACITY_RATIO * GAS_CONSTANT_J_MOL_K / SEA_LEVEL_MOLAR_MASS_KG_MOL;
/// Lowest geometric height answered, m.
const LOWEST_HEIGHT_M: f64 = -5_000.0;

/// Layer bases in geopotential metres and their lapse rates, K/m′ (Table 4). The last base,
/// 84 852 m′ (86 km geometric), is the top of the standard; above it the model is isothermal.
const LAYERS: [(f64, f64); 8] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.0010),
    (32_000.0, 0.0028),
    (47_000.0, 0.0),
    (51_000.0, -0.0028),
    (71_000.0, -0.0020),
    (84_852.0, 0.0),
];

/// M/M₀ against geometric height from 80 to 86 km, Table 8 of the standard.
const MOLAR_MASS_RATIO: [(f64, f64); 13] = [
    (80_000.0, 1.000000),
    (80_500.0, 0.999996),
    (81_000.0, 0.999989),
    (81_500.0, 0.999971),
    (82_000.0, 0.999941),
    (82_500.0, 0.999909),
    (83_000.0, 0.999870),
    (83_500.0, 0.999829),
    (84_000.0, 0.999786),
    (84_500.0, 0.999741),
    (85_000.0, 0.999694),
    (85_500.0, 0.999641),
    (86_000.0, 0.999579),
];

/// One layer with its base state, derived once.
#[derive(Debug, Clone, Copy)]
struct Layer {
    base_height_m: f64,
    lapse_k_per_m: f64,
    base_temperature_k: f64,
    base_pressure_pa: f64,
    /// g₀M₀/(R*L), the power of eq. 33a, divided once here (unused where L = 0).
    pressure_exponent: f64,
}

/// The layers with base temperatures and pressures derived by continuity from sea level.
static DERIVED_LAYERS: LazyLock<[Layer; 8]> = LazyLock::new(|| {
    let mut layers = [Layer {
        base_height_m: 0.0,
        lapse_k_per_m: LAYERS[0].1,
        base_temperature_k: SEA_LEVEL_TEMPERATURE_K,
        base_pressure_pa: SEA_LEVEL_PRESSURE_PA,
        pressure_exponent: pressure_exponent(LAYERS[0].1),
    }; 8];
    for index in 1..LAYERS.len() {
        let below = layers[index - 1];
        let thickness_m = LAYERS[index].0 - below.base_height_m;
        layers[index] = Layer {
            base_height_m: LAYERS[index].0,
            lapse_k_per_m: LAYERS[index].1,
            base_temperature_k: below.base_temperature_k + below.lapse_k_per_m * thickness_m,
            base_pressure_pa: layer_pressure_pa(&below, thickness_m),
            pressure_exponent: pressure_exponent(LAYERS[index].1),
        };
    }
    layers
});

/// The power g₀M₀/(R*L) of eq. 33a for a layer of lapse rate `lapse_k_per_m` (0 when isothermal).
fn pressure_exponent(lapse_k_per_m: f64) -> f64 {
    if lapse_k_per_m == 0.0 {
        0.0
    } else {
        HYDROSTATIC_K_PER_M / lapse_k_per_m
    }
}

/// Pressure at `above_base_m` geopotential metres above the base of `layer` (eqs. 33a, 33b).
fn layer_pressure_pa(layer: &Layer, above_base_m: f64) -> f64 {
    if layer.lapse_k_per_m == 0.0 {
        layer.base_pressure_pa * (-HYDROSTATIC_K_PER_M * above_base_m / layer.base_temperature_k).exp()
    } else {
        let temperature_k = layer.base_temperature_k + layer.lapse_k_per_m * above_base_m;
        layer.base_pressure_pa * (layer.base_temperature_k / temperature_k).powf(layer.pressure_exponent)
    }
}

/// M/M₀ at geometric height `height_m`: 1 below 80 km, Table 8 interpolated linearly to 86 km,
/// held at its 86 km value above.
fn molar_mass_ratio(height_m: f64) -> f64 {
    let first = MOLAR_MASS_RATIO[0];
    let last = MOLAR_MASS_RATIO[MOLAR_MASS_RATIO.len() - 1];
    if height_m <= first.0 {
        return first.1;
    }
    if height_m >= last.0 {
        return last.1;
    }
    let upper = MOLAR_MASS_RATIO.partition_point(|row| row.0 < height_m);
    let (z0, r0) = MOLAR_MASS_RATIO[upper - 1];
    let (z1, r1) = MOLAR_MASS_RATIO[upper];
    r0 + (r1 - r0) * (height_m - z0) / (z1 - z0)
}

impl Ussa1976 {
    /// The air at geometric height `height_m` above sea level (see the type's documentation
    /// for the range).
    pub fn air_at(height_m: f64) -> Result<AirState> {
        if !height_m.is_finite() || height_m < LOWEST_HEIGHT_M {
            return Err(HprError::Model(format!(
                "the ussa1976 atmosphere covers heights from {LOWEST_HEIGHT_M} m up, got {height_m} m"
            )));
        }
        let geopotential_m = EARTH_RADIUS_M * height_m / (EARTH_RADIUS_M + height_m);
        let layers = &*DERIVED_LAYERS;
        // Layer 0 also serves below sea level; the last layer serves everything above 86 km.
        let index = layers.partition_point(|layer| layer.base_height_m <= geopotential_m).saturating_sub(1);
        let layer = &layers[index];
        let above_base_m = geopotential_m - layer.base_height_m;
        let molecular_temperature_k = layer.base_temperature_k + layer.lapse_k_per_m * above_base_m;
        let pressure_pa = layer_pressure_pa(layer, above_base_m);
        let temperature_k = molecular_temperature_k * molar_mass_ratio(height_m);
        Ok(AirState {
            temperature_k,
            pressure_pa,
            density_kg_m3: pressure_pa * SEA_LEVEL_MOLAR_MASS_KG_MOL / (GAS_CONSTANT_J_MOL_K * molecular_temperature_k),
            speed_of_sound_m_s: (SOUND_SPEED_SQUARED_PER_K * molecular_temperature_k).sqrt(),
            // T^1.5 as T·√T: the same number to an ulp, without a general power.
            viscosity_pa_s: SUTHERLAND_BETA * temperature_k * temperature_k.sqrt() / (temperature_k + SUTHERLAND_S_K),
        })
    }
}

#[typetag::serde(name = "ussa1976")]
impl Atmosphere for Ussa1976 {
    fn air(&self, context: &AtmosphereContext) -> Result<AirState> {
        Self::air_at(context.height_m)
    }

    // Smooth within each layer; at a layer's base, where the temperature's slope changes, the
    // interpolation is off by up to 1e-4 K within 20 m of it.
    fn may_be_interpolated(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Geometric height (m), T (K), p (Pa), ρ (kg/m³), a (m/s), μ (Pa·s), printed to 13 digits
    /// by an independent script of the standard's equations (the rows of Physics reference §1.5, then heights
    /// the table does not hold; the rows below 0 m extend layer 0 with the same equations).
    const REFERENCE: [(f64, f64, f64, f64, f64, f64); 22] = [
        (0.0, 2.881500000000e+02, 1.013250000000e+05, 1.224999155888e+00, 3.402941077869e+02, 1.789380278078e-05),
        (500.0, 2.849002556130e+02, 9.546128949695e+04, 1.167272512324e+00, 3.383697549146e+02, 1.773657203777e-05),
        (1000.0, 2.816510223717e+02, 8.987628518727e+04, 1.111658985056e+00, 3.364347005048e+02, 1.757850477566e-05),
        (1400.0, 2.790520037225e+02, 8.560201248533e+04, 1.068652806434e+00, 3.348788271916e+02, 1.745144124042e-05),
        (2000.0, 2.751540888437e+02, 7.950142464167e+04, 1.006553216979e+00, 3.325317384618e+02, 1.725981622001e-05),
        (5000.0, 2.556755432218e+02, 5.404828614576e+04, 7.364284207800e-01, 3.205455196704e+02, 1.628248135362e-05),
        (11000.0, 2.167735127045e+02, 2.269996073923e+04, 3.648015641866e-01, 2.951536953256e+02, 1.422291812244e-05),
        (15000.0, 2.166500000000e+02, 1.211182569809e+04, 1.947550464440e-01, 2.950695973539e+02, 1.421613079641e-05),
        (20000.0, 2.166500000000e+02, 5.529311892299e+03, 8.890991508889e-02, 2.950695973539e+02, 1.421613079641e-05),
        (32000.0, 2.284897186562e+02, 8.890644172017e+02, 1.355515122238e-02, 3.030249922696e+02, 1.485932648745e-05),
        (47000.0, 2.696841308536e+02, 1.158511137653e+02, 1.496520334956e-03, 3.292098442353e+02, 1.698872843672e-05),
        (51000.0, 2.706500000000e+02, 7.045800902839e+01, 9.069015338673e-04, 3.297988470710e+02, 1.703678352543e-05),
        (71000.0, 2.168459106788e+02, 4.479563246198e+00, 7.196515035503e-05, 2.952029788970e+02, 1.422689579652e-05),
        (84852.0, 1.891261627031e+02, 4.574415762393e-01, 8.423546036605e-06, 2.757302142135e+02, 1.266048018223e-05),
        (-1000.0, 2.946510226934e+02, 1.139311614397e+05, 1.347014816674e+00, 3.441114263496e+02, 1.820579801652e-05),
        (-5000.0, 3.206755834362e+02, 1.777615004815e+05, 1.931121570261e+00, 3.589864564272e+02, 1.942240203880e-05),
        (3000.0, 2.686591984516e+02, 7.012116223643e+04, 9.092539408451e-01, 3.285836690235e+02, 1.693764616800e-05),
        (25000.0, 2.215520647263e+02, 2.549222992376e+03, 4.008388671808e-02, 2.983891437658e+02, 1.448424466779e-05),
        (60000.0, 2.470208847728e+02, 2.195866613970e+01, 3.096778076475e-04, 3.150735554872e+02, 1.583718930004e-05),
        (80500.0, 1.976625640844e+02, 9.676102019288e-01, 1.705344314695e-05, 2.818436135379e+02, 1.315240686833e-05),
        (83250.0, 1.922734017524e+02, 6.049494419406e-01, 1.095903477709e-05, 2.779952692952e+02, 1.284286984322e-05),
        (85999.0, 1.868691734081e+02, 3.734468909161e-01, 6.958989190820e-06, 2.740976808302e+02, 1.252893468719e-05),
    ];

    fn assert_relative(name: &str, height_m: f64, got: f64, expected: f64, tolerance: f64) {
        let relative = (got / expected - 1.0).abs();
        assert!(
            relative <= tolerance,
            "{name} at {height_m} m: got {got}, expected {expected} (relative {relative:e})"
        );
    }

    #[test]
    fn every_reference_row_agrees_to_1e_9() {
        // The script's digits are the same equations in double precision, so far tighter than
        // the 1e-5 holds; 1e-9 leaves room only for the order of operations.
        for (height_m, t, p, rho, a, mu) in REFERENCE {
            let air = Ussa1976::air_at(height_m).unwrap();
            assert_relative("temperature", height_m, air.temperature_k, t, 1e-9);
            assert_relative("pressure", height_m, air.pressure_pa, p, 1e-9);
            assert_relative("density", height_m, air.density_kg_m3, rho, 1e-9);
            assert_relative("speed of sound", height_m, air.speed_of_sound_m_s, a, 1e-9);
            assert_relative("viscosity", height_m, air.viscosity_pa_s, mu, 1e-9);
        }
    }

    #[test]
    fn the_printed_reference_table_agrees_to_1e_5() {
        // Physics reference §1.5 as printed: p, ρ, a and T to six digits (μ has only five, so it is
        // checked against the script's digits above).
        let printed = [
            (0.0, 288.150, 101_325.0, 1.22500, 340.294),
            (500.0, 284.900, 95_461.3, 1.16727, 338.370),
            (1_000.0, 281.651, 89_876.3, 1.11166, 336.435),
            (1_400.0, 279.052, 85_602.0, 1.06865, 334.879),
            (2_000.0, 275.154, 79_501.4, 1.00655, 332.532),
            (5_000.0, 255.676, 54_048.3, 0.736428, 320.546),
            (11_000.0, 216.774, 22_700.0, 0.364802, 295.154),
            (15_000.0, 216.650, 12_111.8, 0.194755, 295.070),
            (20_000.0, 216.650, 5_529.31, 0.0889099, 295.070),
            (32_000.0, 228.490, 889.064, 0.0135552, 303.025),
            (47_000.0, 269.684, 115.851, 1.49652e-3, 329.210),
            (51_000.0, 270.650, 70.4580, 9.06902e-4, 329.799),
            (71_000.0, 216.846, 4.47956, 7.19652e-5, 295.203),
            (84_852.0, 189.126, 0.457442, 8.42355e-6, 275.730),
        ];
        for (height_m, t, p, rho, a) in printed {
            let air = Ussa1976::air_at(height_m).unwrap();
            assert_relative("temperature", height_m, air.temperature_k, t, 1e-5);
            assert_relative("pressure", height_m, air.pressure_pa, p, 1e-5);
            assert_relative("density", height_m, air.density_kg_m3, rho, 1e-5);
            assert_relative("speed of sound", height_m, air.speed_of_sound_m_s, a, 1e-5);
        }
    }

    #[test]
    fn an_independent_printed_table_agrees_within_its_rounding() {
        // R. L. Carmichael, "A Table of the Standard Atmosphere to 86 km in SI units" (Public
        // Domain Aeronautical Software), printed to four significant figures: T, p, ρ, a, μ.
        let printed = [
            (0.0, 288.1, 1.013e5, 1.225, 340.3, 17.89e-6),
            (20_000.0, 216.6, 5.529e3, 8.891e-2, 295.1, 14.22e-6),
            (32_000.0, 228.5, 8.890e2, 1.355e-2, 303.0, 14.86e-6),
            (84_000.0, 190.8, 5.308e-1, 9.690e-6, 276.9, 12.76e-6),
        ];
        // Half a unit in the fourth figure of the smallest mantissa printed (1.013).
        let rounding = 5e-4;
        for (height_m, t, p, rho, a, mu) in printed {
            let air = Ussa1976::air_at(height_m).unwrap();
            assert_relative("temperature", height_m, air.temperature_k, t, rounding);
            assert_relative("pressure", height_m, air.pressure_pa, p, rounding);
            assert_relative("density", height_m, air.density_kg_m3, rho, rounding);
            assert_relative("speed of sound", height_m, air.speed_of_sound_m_s, a, rounding);
            assert_relative("viscosity", height_m, air.viscosity_pa_s, mu, rounding);
        }
    }

    #[test]
    fn derived_base_pressures_match_the_printed_standard() {
        let printed_pa = [101_325.0, 22_632.06, 5_474.889, 868.0187, 110.9063, 66.93887, 3.956420, 0.3733836];
        for (layer, expected) in DERIVED_LAYERS.iter().zip(printed_pa) {
            assert_relative("base pressure", layer.base_height_m, layer.base_pressure_pa, expected, 2e-7);
        }
    }

    #[test]
    fn above_86_km_the_air_is_isothermal_and_thins_without_nan() {
        let top = Ussa1976::air_at(86_000.0).unwrap();
        let mut previous = top;
        for height_m in [86_000.001, 87_000.0, 90_000.0, 120_000.0, 300_000.0, 1.0e7] {
            let air = Ussa1976::air_at(height_m).unwrap();
            assert_eq!(air.temperature_k, top.temperature_k, "held temperature at {height_m} m");
            assert!(air.pressure_pa > 0.0 && air.pressure_pa < previous.pressure_pa, "pressure falls at {height_m} m");
            assert!(air.density_kg_m3.is_finite() && air.viscosity_pa_s.is_finite());
            previous = air;
        }
        // Isothermal decay with geopotential height: the scale height R*T_M/(g₀M₀).
        let h = |z: f64| EARTH_RADIUS_M * z / (EARTH_RADIUS_M + z);
        let scale_height_m = DERIVED_LAYERS[7].base_temperature_k / HYDROSTATIC_K_PER_M;
        let expected = top.pressure_pa * (-(h(90_000.0) - h(86_000.0)) / scale_height_m).exp();
        assert_relative("pressure", 90_000.0, Ussa1976::air_at(90_000.0).unwrap().pressure_pa, expected, 1e-12);
    }

    #[test]
    fn the_86_km_boundary_is_continuous() {
        let below = Ussa1976::air_at(86_000.0 - 1e-6).unwrap();
        let above = Ussa1976::air_at(86_000.0 + 1e-6).unwrap();
        assert_relative("pressure", 86_000.0, above.pressure_pa, below.pressure_pa, 1e-9);
        assert_relative("temperature", 86_000.0, above.temperature_k, below.temperature_k, 1e-9);
    }

    #[test]
    fn heights_below_5_km_under_sea_level_or_not_finite_are_refused() {
        let error = Ussa1976::air_at(-5_001.0).unwrap_err();
        assert_eq!(error.to_string(), "the ussa1976 atmosphere covers heights from -5000 m up, got -5001 m");
        assert!(Ussa1976::air_at(f64::NAN).is_err());
        assert!(Ussa1976::air_at(f64::INFINITY).is_err());
    }

    #[test]
    fn the_trait_answers_as_the_function_does() {
        let model: Box<dyn Atmosphere> = Box::new(Ussa1976 {});
        let air = model.air(&AtmosphereContext { height_m: 1_400.0 }).unwrap();
        assert_eq!(air, Ussa1976::air_at(1_400.0).unwrap());
    }
}
