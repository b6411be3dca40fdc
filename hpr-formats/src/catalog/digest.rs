//! The motor digest OpenRocket stores in a design file's `<motor>` next to its name, so a
//! design can say which of several curves of one motor it flew.
//!
//! OpenRocket's `MotorDigest`: an MD5 over big-endian 32-bit
//! integers, block after block, each block its order number, its count of values, then each
//! value times the block's multiplier, rounded. A RASP-style motor has three blocks: its times
//! (order 0, ×1000), its loaded and burnt-out masses in kg (order 1, ×10 000) and its thrusts
//! (order 5, ×1000). The arrays are the curve after loading, with its `(0, 0)` point.
//!
//! hpr's curves are OpenRocket's for every file without two points at one time; where a file
//! has them, the two readers tidy differently (see [`crate::motor_file`]) and the digests
//! differ. A RockSim file that carries its own mass and centre-of-mass columns
//! (`auto-calc-mass="0"`) is digested by OpenRocket over those too; hpr does not read them, so
//! such a file's digest differs as well.

use hpr_models::motor::ThrustCurveMotor;

use md5::{Digest, Md5};

/// OpenRocket's digest of a motor's curve and masses, 32 lower-case hexadecimal digits.
pub fn openrocket_digest(motor: &ThrustCurveMotor) -> String {
    let info = motor.info();
    let times_s: Vec<f64> = motor.points().iter().map(|p| p[0]).collect();
    let thrusts_n: Vec<f64> = motor.points().iter().map(|p| p[1]).collect();
    let masses_kg = [info.total_mass_kg, info.total_mass_kg - info.propellant_mass_kg];
    let mut bytes = Vec::new();
    for (order, multiplier, values) in
        [(0, 1000.0, &times_s[..]), (1, 10_000.0, &masses_kg[..]), (5, 1000.0, &thrusts_n[..])]
    {
        push_int(&mut bytes, order);
        push_int(&mut bytes, i32::try_from(values.len()).unwrap_or(i32::MAX));
        for value in values {
            push_int(&mut bytes, java_round(value * multiplier));
        }
    }
    md5_hex(&bytes)
}

/// The MD5 digest (RFC 1321) of `message` as 32 lower-case hexadecimal digits, as OpenRocket writes it.
fn md5_hex(message: &[u8]) -> String {
    Md5::digest(message).iter().map(|byte| format!("{byte:02x}")).collect()
}

fn push_int(bytes: &mut Vec<u8>, value: i32) {
    bytes.extend_from_slice(&value.to_be_bytes());
}

/// Rounding half up, as Java's `Math.round` does, to a 32-bit integer (saturating).
fn java_round(value: f64) -> i32 {
    // `as` saturates at the bounds and takes NaN to 0, which no checked motor has.
    (value + 0.5).floor() as i32
}

#[cfg(test)]
mod tests {
    use super::{java_round, md5_hex};

    #[test]
    fn the_digest_is_written_as_rfc_1321_prints_it() {
        // RFC 1321, appendix A.5.
        assert_eq!(md5_hex(b""), "d41d8cd98f00b204e9800998ecf8427e");
        assert_eq!(md5_hex(b"message digest"), "f96b697d7cb7938d525a2f31aaf161d0");
    }

    #[test]
    fn rounding_is_half_up() {
        assert_eq!(java_round(17.000000000000004), 17);
        assert_eq!(java_round(2.5), 3);
        assert_eq!(java_round(-2.5), -2);
        assert_eq!(java_round(1e12), i32::MAX);
    }
}
