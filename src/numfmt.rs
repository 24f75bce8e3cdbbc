//! The one number formatter of everything printed or written as text
//! (reports, summaries, plot titles): each kind of quantity has its
//! significant digits and its resolution, the smallest difference the
//! computation behind it can tell from zero. A value within the resolution
//! prints as `0` (never `-0.0000`, never rounding noise like `5e-10`);
//! a value above it prints with the quantity's significant digits, but
//! never with more decimals than the resolution has.
//!
//! JSON is not written through here: it keeps every bit (serde_json's
//! shortest round-trip form).

use std::fmt;

/// How one kind of quantity is shown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// Significant digits shown (the value is rounded to them, integers too:
    /// 3 digits show 1234567 as 1230000).
    pub significant: i32,
    /// The smallest magnitude that is not zero, in the quantity's unit; it
    /// also caps the decimals (a resolution of 1e-4 shows at most 4).
    pub resolution: f64,
}

/// Lengths, mm: 6 digits, 0.1 um (the B-rep's fit tolerances are 1e-4 mm
/// and finer, so smaller lengths are not told apart).
pub const LENGTH_MM: Quantity = Quantity::new(6, 1e-4);
/// Angles, deg: 6 digits, 1e-4 deg.
pub const ANGLE_DEG: Quantity = Quantity::new(6, 1e-4);
/// Transmission error, urad of gear rotation: 4 digits, 1e-3 urad. The
/// check solves each roll position's contact to about 1e-12 rad (its Brent
/// tolerance, 1e-7 of a bracket of micro-radians); an exact pair's TE is
/// rounding noise near 1e-16 rad, so 1 nrad is far above the noise and far
/// below any manufactured pair's TE (micro-radians).
pub const TE_URAD: Quantity = Quantity::new(4, 1e-3);
/// Transmission error as a length, um: 4 digits, 1e-4 um.
pub const TE_UM: Quantity = Quantity::new(4, 1e-4);
/// Stresses and pressures, MPa: 4 digits, 0.1 MPa.
pub const STRESS_MPA: Quantity = Quantity::new(4, 0.1);
/// Stresses, psi: 4 digits, 1 psi.
pub const STRESS_PSI: Quantity = Quantity::new(4, 1.0);
/// Forces, N: 5 digits, 1e-3 N.
pub const FORCE_N: Quantity = Quantity::new(5, 1e-3);
/// Forces, lbf: 5 digits, 1e-3 lbf.
pub const FORCE_LBF: Quantity = Quantity::new(5, 1e-3);
/// Lengths, in: 5 digits, 1e-5 in (0.25 um).
pub const LENGTH_IN: Quantity = Quantity::new(5, 1e-5);
/// Line speeds (m/s, ft/min): 4 digits, 1e-3.
pub const SPEED: Quantity = Quantity::new(4, 1e-3);
/// Torques, N*m: 5 digits, 1e-4 N*m.
pub const TORQUE_NM: Quantity = Quantity::new(5, 1e-4);
/// Speeds, rpm: 5 digits, 1e-3 rpm.
pub const SPEED_RPM: Quantity = Quantity::new(5, 1e-3);
/// Power, kW: 4 digits, 1e-4 kW.
pub const POWER_KW: Quantity = Quantity::new(4, 1e-4);
/// Life, h: 3 digits (a rating's life is known to no better), 0.1 h.
pub const LIFE_H: Quantity = Quantity::new(3, 0.1);
/// Rating factors (K, Z, Y of ISO 10300 and AGMA 2003), unitless: 4
/// digits, 1e-4.
pub const FACTOR: Quantity = Quantity::new(4, 1e-4);
/// Safety factors, unitless: 3 digits, 1e-3 (the ratings' own accuracy
/// is a few per cent).
pub const SAFETY: Quantity = Quantity::new(3, 1e-3);
/// Fractions and normalised positions (0 toe to 1 heel, scores 0..1),
/// unitless: 3 digits, 1e-3.
pub const FRACTION: Quantity = Quantity::new(3, 1e-3);
/// Ratios (contact ratio, R^2), unitless: 4 digits, 1e-4.
pub const RATIO: Quantity = Quantity::new(4, 1e-4);
/// Stiffness, N/mm: 4 digits, 1e-3 N/mm.
pub const STIFFNESS_N_MM: Quantity = Quantity::new(4, 1e-3);
/// Load cycles: 3 digits, 1 cycle.
pub const CYCLES: Quantity = Quantity::new(3, 1.0);

impl Quantity {
    /// A quantity shown with `significant` digits and zero below `resolution`.
    pub const fn new(significant: i32, resolution: f64) -> Quantity {
        Quantity {
            significant,
            resolution,
        }
    }

    /// Whether `x` is told apart from zero (its magnitude reaches the resolution).
    pub fn resolves(&self, x: f64) -> bool {
        x.abs() >= self.resolution
    }

    /// Decimals the resolution allows (1e-4: 4; 0.5: 1; 1 and above: 0).
    fn max_decimals(&self) -> i32 {
        if self.resolution >= 1.0 {
            0
        } else {
            // 1e-4.log10() is -4 up to rounding: the 1e-9 keeps it from becoming 5.
            (-self.resolution.log10() - 1e-9).ceil() as i32
        }
    }

    /// `x` as text: `0` within the resolution, else rounded to the
    /// significant digits with at most the resolution's decimals.
    pub fn show(&self, x: f64) -> String {
        if x.is_nan() {
            return "NaN".into();
        }
        if x.is_infinite() {
            return if x > 0.0 { "inf" } else { "-inf" }.into();
        }
        if !self.resolves(x) {
            return "0".into();
        }
        let sig = self.significant.max(1);
        let mut e = x.abs().log10().floor() as i32;
        // Rounding to `sig` digits may carry into the next power (9.996 -> 10.0).
        let scaled = (x.abs() / 10f64.powi(e + 1 - sig)).round();
        if scaled >= 10f64.powi(sig) {
            e += 1;
        } else if scaled < 10f64.powi(sig - 1) {
            // log10 a hair low just above a power of ten.
            e -= 1;
        }
        let decimals = sig - 1 - e;
        let text = if decimals >= 0 {
            let d = decimals.min(self.max_decimals()) as usize;
            format!("{x:.d$}")
        } else {
            let unit = 10f64.powi(-decimals);
            format!("{:.0}", (x / unit).round() * unit)
        };
        if text.bytes().all(|b| matches!(b, b'-' | b'0' | b'.')) {
            "0".into()
        } else {
            text
        }
    }

    /// `x` as a `Display` value, for `format!` (padding and alignment apply).
    pub fn of(self, x: f64) -> Shown {
        Shown(self, x)
    }
}

/// A value with its quantity, shown by [`Quantity::show`].
#[derive(Debug, Clone, Copy)]
pub struct Shown(Quantity, f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(&self.0.show(self.1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Every expected text below is worked by hand from the rule in the
    // module doc, not printed by the code.

    #[test]
    fn zero_and_noise_print_as_zero() {
        // The exact pair's backlash: -3e-17 mm is rounding noise.
        assert_eq!(LENGTH_MM.show(-3.0e-17), "0");
        assert_eq!(LENGTH_MM.show(0.0), "0");
        assert_eq!(LENGTH_MM.show(-0.0), "0");
        // 5e-10 urad of TE is below 1e-3 urad.
        assert_eq!(TE_URAD.show(-5.0e-10), "0");
        // Just below the resolution.
        assert_eq!(LENGTH_MM.show(9.99e-5), "0");
        // At the resolution it shows.
        assert_eq!(LENGTH_MM.show(-1.0e-4), "-0.0001");
    }

    #[test]
    fn significant_digits_by_quantity() {
        // Seed 000's safety factors, 3 digits.
        assert_eq!(SAFETY.show(0.712_345), "0.712");
        assert_eq!(SAFETY.show(0.901_8), "0.902");
        assert_eq!(SAFETY.show(1.3), "1.30");
        // 277.777... h at 3 digits is 278 h; 20000 h stays 20000.
        assert_eq!(LIFE_H.show(277.777_777_777_777_8), "278");
        assert_eq!(LIFE_H.show(20_000.0), "20000");
        // 3 digits of 1234567 round the integer part.
        assert_eq!(LIFE_H.show(1_234_567.0), "1230000");
        // 3765.43 MPa at 4 digits.
        assert_eq!(STRESS_MPA.show(3765.43), "3765");
        assert_eq!(STRESS_MPA.show(712.345), "712.3");
        // Lengths: 6 digits but at most 4 decimals.
        assert_eq!(LENGTH_MM.show(61.237_243_6), "61.2372");
        assert_eq!(LENGTH_MM.show(0.05), "0.0500");
        assert_eq!(LENGTH_MM.show(1_234.567_89), "1234.57");
    }

    #[test]
    fn rounding_carries_into_the_next_power() {
        // 9.9996 at 4 digits is 10.00, not 9.9996 or 10.000.
        assert_eq!(FACTOR.show(9.9996), "10.00");
        assert_eq!(SAFETY.show(0.9996), "1.00");
        assert_eq!(SAFETY.show(1000.0), "1000");
        assert_eq!(SAFETY.show(100.0), "100");
    }

    #[test]
    fn display_pads_and_non_finite_values_are_named() {
        assert_eq!(format!("[{:>6}]", SAFETY.of(1.3)), "[  1.30]");
        assert_eq!(SAFETY.show(f64::NAN), "NaN");
        assert_eq!(SAFETY.show(f64::INFINITY), "inf");
        assert!(TE_URAD.resolves(2e-3) && !TE_URAD.resolves(5e-10));
    }
}
