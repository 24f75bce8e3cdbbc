//! Normal force laws of the penalty contact, in the units their sources
//! use: penetration x in mm, its rate x' in mm/s, force in N.
//!
//! - ADAMS IMPACT (MSC ADAMS/Solver function reference; SOLIDWORKS Motion
//!   help "IMPACT" and Altair MotionSolve "IMPACT" reproduce it; project
//!   reference sec. 4; `crate::simcore::expr::impact` is the same function
//!   of a distance): for x >= 0,
//!   `F = max(0, k x^e + STEP(x, 0, 0, d, cmax) x')`.
//! - RecurDyn (FunctionBay FAQ "What is the indentation effect of the
//!   Contact force?", functionbay.co.kr; project reference sec. 4):
//!   `F = k x^m1 + c (x'/|x'|) |x'|^m2 x^m3`, m1, m2, m3 the stiffness,
//!   damping and indentation exponents; clamped at 0 here (a contact does
//!   not pull; an indentation exponent above 1 makes that rare, as the FAQ says).
//! - Hertz: the IMPACT form with e = 3/2 and, unless given,
//!   `k = 4/3 E* sqrt(R)` (Johnson, *Contact Mechanics*, 1985, eq. 4.22
//!   for a point contact; seed 001 uses it for gears), R the relative
//!   radius of curvature of the flanks at the mean pitch point. A point
//!   contact law: kept for comparison, not the default.
//! - Line (the default): a tooth pair's slice is a line contact in series
//!   with the tooth's bending and foundation. The contact flattening of two
//!   cylinders under a line load p (N/mm) is Johnson's approach of their
//!   axes, delta_c = p / (pi E*) [ln(4 R1 / a) + ln(4 R2 / a) - 1], half-width
//!   a = sqrt(4 p R / (pi E*)), R = R1 R2 / (R1 + R2) (Johnson, *Contact
//!   Mechanics*, 1985, sec. 5.6, pp. 99-104, for like materials; the
//!   external-cylinder form reviewed by Pereira, Ramalho & Ambrosio,
//!   Nonlinear Dyn. 63, 2011, 681-697). Bending and foundation add q_b p,
//!   q_b a compliance per unit length; the slice's deflection is
//!   delta(f) = q_b f/L + delta_c(f/L) for a force f on its length L.
//!   q_b is a pair's ISO stiffness c_p less the flattening it already
//!   contains: 1/c_p = q_b + delta_c(p_ref)/p_ref at p_ref = 100 N/mm, the
//!   line load from which ISO takes its stiffness as load-independent (ISO
//!   6336-1:2006, 9.3). c_p is the pair's mean over its path of contact,
//!   c_ga / eps_a = c' (0.75 eps_a + 0.25) / eps_a (9.4: c_ga is the mesh's
//!   mean with eps_a pairs in mesh on average; c' is the single-contact
//!   peak, which a law that is the same all along the profile would
//!   overstate by about 10 %). So the law's stiffness is that at 100 N/mm,
//!   stiffer by the logarithm above it and softer below it (zero at zero
//!   load, as a line contact is).

use crate::simcore::expr::step;
use serde::Serialize;
use std::f64::consts::PI;

/// A normal force law with its constants (N, mm, s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "law", rename_all = "lowercase")]
pub enum ForceLaw {
    /// ADAMS IMPACT.
    Impact {
        /// Stiffness, N/mm^e.
        k: f64,
        /// Force exponent (unitless).
        e: f64,
        /// Largest damping coefficient, N s/mm.
        cmax: f64,
        /// Penetration of full damping, mm.
        d: f64,
    },
    /// Line contact in series with bending and foundation (module text).
    Line {
        /// Contact length, mm (the whole face; a slice's share when scaled).
        length: f64,
        /// Bending and foundation compliance q_b per unit length, mm^2/N.
        compliance: f64,
        /// Contact modulus E*, MPa.
        e_star: f64,
        /// Flank radii of curvature R1, R2 at the contact, mm.
        radii: [f64; 2],
        /// Largest damping coefficient, N s/mm (IMPACT's STEP, as `hertz`).
        cmax: f64,
        /// Penetration of full damping, mm.
        d: f64,
    },
    /// RecurDyn.
    Recurdyn {
        /// Stiffness, N/mm^m1.
        k: f64,
        /// Damping coefficient, N s^m2 / mm^(m2 + m3).
        c: f64,
        /// Stiffness exponent (unitless).
        m1: f64,
        /// Damping exponent (unitless).
        m2: f64,
        /// Indentation exponent (unitless).
        m3: f64,
    },
}

impl std::fmt::Display for ForceLaw {
    /// The law and its constants as a reader wants them: names, values
    /// through `numfmt`, units (never the struct's Debug text).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::numfmt::{Quantity, LENGTH_MM, RATIO, STIFFNESS_N_MM, STRESS_MPA};
        let g = Quantity::new(4, 1e-12);
        match *self {
            ForceLaw::Impact { k, e, cmax, d } => write!(
                f,
                "IMPACT contact law: k {} N/mm^{}, exponent {}, c_max {} N*s/mm, full damping at {} mm",
                STIFFNESS_N_MM.of(k),
                RATIO.of(e),
                RATIO.of(e),
                g.of(cmax),
                LENGTH_MM.of(d)
            ),
            ForceLaw::Line {
                length,
                compliance,
                e_star,
                radii,
                cmax,
                d,
            } => write!(
                f,
                "line contact law: length {} mm, compliance {} mm^2/N, E* {} MPa, radii {} and {} mm, c_max {} N*s/mm, full damping at {} mm",
                LENGTH_MM.of(length),
                g.of(compliance),
                STRESS_MPA.of(e_star),
                LENGTH_MM.of(radii[0]),
                LENGTH_MM.of(radii[1]),
                g.of(cmax),
                LENGTH_MM.of(d)
            ),
            ForceLaw::Recurdyn { k, c, m1, m2, m3 } => write!(
                f,
                "RecurDyn contact law: k {} N/mm^{}, c {} (N*s^{} / mm^{}), exponents m1 {}, m2 {}, m3 {}",
                STIFFNESS_N_MM.of(k),
                RATIO.of(m1),
                g.of(c),
                RATIO.of(m2),
                RATIO.of(m2 + m3),
                RATIO.of(m1),
                RATIO.of(m2),
                RATIO.of(m3)
            ),
        }
    }
}

impl ForceLaw {
    /// The same law with stiffness and damping scaled by `s` (one slice's share).
    pub fn scaled(&self, s: f64) -> ForceLaw {
        self.with_parts(s, s)
    }

    /// The same law with its spring part scaled by `s` and its damping as
    /// it is: the spring force at any penetration times `s` (so its tangent
    /// stiffness too). For the line law that is a face `s` times as long
    /// with the same compliance per unit length: delta(F) = q_b F/(sL) +
    /// delta_c(F/(sL)) solves F = s f(x) where delta(f) = x on length L.
    /// The FE mesh stiffness table sets `s` (`fe_stiffness`).
    pub fn stiffened(&self, s: f64) -> ForceLaw {
        self.with_parts(s, 1.0)
    }

    /// The law with its spring part scaled by `spring` and its damping by
    /// `damping` (for the line law the spring part is the face length).
    fn with_parts(&self, spring: f64, damping: f64) -> ForceLaw {
        match *self {
            ForceLaw::Impact { k, e, cmax, d } => ForceLaw::Impact {
                k: k * spring,
                e,
                cmax: cmax * damping,
                d,
            },
            ForceLaw::Recurdyn { k, c, m1, m2, m3 } => ForceLaw::Recurdyn {
                k: k * spring,
                c: c * damping,
                m1,
                m2,
                m3,
            },
            ForceLaw::Line {
                length,
                compliance,
                e_star,
                radii,
                cmax,
                d,
            } => ForceLaw::Line {
                length: length * spring,
                compliance,
                e_star,
                radii,
                cmax: cmax * damping,
                d,
            },
        }
    }

    /// The line law for a face of length `length` (mm), ISO single stiffness
    /// `c_prime` (N/(mm um)), contact modulus `e_star` (MPa) and flank radii
    /// `radii` (mm): q_b from 1/c' less the flattening at 100 N/mm.
    pub fn line(
        length: f64,
        c_prime: f64,
        e_star: f64,
        radii: [f64; 2],
        cmax: f64,
        d: f64,
    ) -> Self {
        const P_REF: f64 = 100.0;
        let q_iso = 1e-3 / c_prime;
        let compliance = (q_iso - line_flattening(P_REF, e_star, radii) / P_REF).max(0.0);
        ForceLaw::Line {
            length,
            compliance,
            e_star,
            radii,
            cmax,
            d,
        }
    }

    /// Normal force, N, at penetration `x` (mm) approaching at `xdot` (mm/s); 0 for x <= 0.
    pub fn force(&self, x: f64, xdot: f64) -> f64 {
        if x <= 0.0 {
            return 0.0;
        }
        let f = match *self {
            ForceLaw::Impact { k, e, cmax, d } => k * x.powf(e) + step(x, 0.0, 0.0, d, cmax) * xdot,
            ForceLaw::Line { cmax, d, .. } => {
                self.line_force(x) + step(x, 0.0, 0.0, d, cmax) * xdot
            }
            ForceLaw::Recurdyn { k, c, m1, m2, m3 } => {
                let damp = if xdot == 0.0 {
                    0.0
                } else {
                    xdot.signum() * xdot.abs().powf(m2) * x.powf(m3)
                };
                k * x.powf(m1) + c * damp
            }
        };
        f.max(0.0)
    }

    /// Elastic energy of the spring part at penetration `x` (mm), N mm:
    /// k x^(e+1) / (e+1).
    pub fn energy(&self, x: f64) -> f64 {
        if x <= 0.0 {
            return 0.0;
        }
        let (k, e) = match *self {
            ForceLaw::Impact { k, e, .. } => (k, e),
            ForceLaw::Recurdyn { k, m1, .. } => (k, m1),
            ForceLaw::Line {
                length,
                compliance,
                e_star,
                radii,
                ..
            } => {
                // f x less the complementary energy int delta df (by parts):
                // q_b f^2/(2L) + L/(pi E*) [p^2/2 ln(C/p) - p^2/4], delta_c =
                // p/(pi E*) (ln(C/p) - 1), C = 16 R1 R2 pi E* / (4 R).
                let f = self.line_force(x);
                let p = f / length;
                let c = line_constant(e_star, radii);
                let comp = compliance * f * f / (2.0 * length)
                    + length / (PI * e_star) * (p * p / 2.0 * (c / p).ln() - p * p / 4.0);
                return f * x - comp;
            }
        };
        k * x.powf(e + 1.0) / (e + 1.0)
    }

    /// Spring stiffness dF/dx at penetration `x` (mm), N/mm.
    pub fn tangent_stiffness(&self, x: f64) -> f64 {
        let (k, e) = match *self {
            ForceLaw::Impact { k, e, .. } => (k, e),
            ForceLaw::Recurdyn { k, m1, .. } => (k, m1),
            ForceLaw::Line { length, .. } => {
                let f = self.line_force(x);
                return if f <= 0.0 {
                    0.0
                } else {
                    1.0 / self.line_compliance_rate(f / length)
                };
            }
        };
        k * e * x.max(0.0).powf(e - 1.0)
    }

    /// The penetration (mm) at which the spring part carries `f` (N).
    pub fn penetration_for(&self, f: f64) -> f64 {
        let (k, e) = match *self {
            ForceLaw::Impact { k, e, .. } => (k, e),
            ForceLaw::Recurdyn { k, m1, .. } => (k, m1),
            ForceLaw::Line { .. } => return self.line_deflection(f),
        };
        if f <= 0.0 || k <= 0.0 {
            0.0
        } else {
            (f / k).powf(1.0 / e)
        }
    }
}

impl ForceLaw {
    /// Line law: deflection (mm) under force `f` (N); 0 for f <= 0.
    fn line_deflection(&self, f: f64) -> f64 {
        let ForceLaw::Line {
            length,
            compliance,
            e_star,
            radii,
            ..
        } = *self
        else {
            return 0.0;
        };
        if f <= 0.0 {
            return 0.0;
        }
        let p = f / length;
        compliance * p + line_flattening(p, e_star, radii)
    }

    /// Line law: d delta / df (mm/N) at line load `p` (N/mm).
    fn line_compliance_rate(&self, p: f64) -> f64 {
        let ForceLaw::Line {
            length,
            compliance,
            e_star,
            radii,
            ..
        } = *self
        else {
            return 0.0;
        };
        let c = line_constant(e_star, radii);
        (compliance + ((c / p).ln() - 2.0) / (PI * e_star)) / length
    }

    /// Line law: the force (N) at deflection `x` (mm), by Newton's method on
    /// the increasing, concave-up delta(f) from the linear-law guess.
    fn line_force(&self, x: f64) -> f64 {
        let ForceLaw::Line {
            length, compliance, ..
        } = *self
        else {
            return 0.0;
        };
        if x <= 0.0 {
            return 0.0;
        }
        // Start from the bending-only force x L / q_b (above the root, since
        // the flattening adds deflection); delta(f) is concave, so the first
        // Newton step lands below the root and the rest climb monotonically.
        let mut f = x * length / compliance.max(1e-12);
        for _ in 0..60 {
            let g = self.line_deflection(f) - x;
            let step = g / self.line_compliance_rate(f / length);
            f -= step;
            if f <= 0.0 {
                f = 1e-30;
            }
            if step.abs() <= 1e-13 * f {
                break;
            }
        }
        f
    }
}

/// C = 16 R1 R2 / (a^2 / p) = 4 pi E* R1 R2 / R of the line flattening, N/mm.
fn line_constant(e_star: f64, radii: [f64; 2]) -> f64 {
    let [r1, r2] = radii;
    let r = r1 * r2 / (r1 + r2);
    4.0 * PI * e_star * r1 * r2 / r
}

/// Johnson's line-contact approach delta_c(p), mm, at line load `p` (N/mm):
/// p / (pi E*) (ln(16 R1 R2 / a^2) - 1) = p / (pi E*) (ln(C / p) - 1).
pub fn line_flattening(p: f64, e_star: f64, radii: [f64; 2]) -> f64 {
    if p <= 0.0 {
        return 0.0;
    }
    p / (PI * e_star) * ((line_constant(e_star, radii) / p).ln() - 1.0)
}

/// Hertz point-contact stiffness 4/3 E* sqrt(R), N/mm^1.5, for the contact
/// modulus `e_star` (MPa) and relative radius `r` (mm) (Johnson 1985, eq. 4.22:
/// F = 4/3 E* R^(1/2) delta^(3/2)).
pub fn hertz_stiffness(e_star: f64, r: f64) -> f64 {
    4.0 / 3.0 * e_star * r.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn impact_against_its_definition() {
        let law = ForceLaw::Impact {
            k: 1.0e5,
            e: 2.2,
            cmax: 100.0,
            d: 0.01,
        };
        // Half the damping depth: STEP = cmax * 0.5^2 (3 - 1) = 50.
        let x: f64 = 0.005;
        let want = 1.0e5 * x.powf(2.2) + 50.0 * 3.0;
        assert!((law.force(x, 3.0) - want).abs() < 1e-12 * want);
        // Past d: full damping; separating fast: clamped at 0.
        assert!((law.force(0.02, -0.1) - (1.0e5 * 0.02f64.powf(2.2) - 10.0)).abs() < 1e-9);
        assert_eq!(law.force(0.001, -1.0e3), 0.0);
        assert_eq!(law.force(-0.001, 5.0), 0.0);
        // The same as the expression language's IMPACT of a distance.
        let via_expr = crate::simcore::expr::impact(1.0 - x, -3.0, 1.0, 1.0e5, 2.2, 100.0, 0.01);
        assert!((law.force(x, 3.0) - via_expr).abs() < 1e-9);
    }

    #[test]
    fn recurdyn_against_its_definition() {
        // Seed 001: k 10000, c 1, m1 1.6, m2 1, m3 2.
        let law = ForceLaw::Recurdyn {
            k: 1.0e4,
            c: 1.0,
            m1: 1.6,
            m2: 1.0,
            m3: 2.0,
        };
        let x: f64 = 0.004;
        assert!((law.force(x, 0.0) - 1.0e4 * x.powf(1.6)).abs() < 1e-12);
        let want = 1.0e4 * x.powf(1.6) + 1.0 * 50.0 * x * x;
        assert!((law.force(x, 50.0) - want).abs() < 1e-12);
        let nl = ForceLaw::Recurdyn {
            k: 2.0,
            c: 3.0,
            m1: 1.0,
            m2: 2.0,
            m3: 1.0,
        };
        // 2 * 0.5 + 3 * (-1) * 4 * 0.5 = 1 - 6 < 0: clamped.
        assert_eq!(nl.force(0.5, -2.0), 0.0);
        // 2 * 0.5 + 3 * 4 * 0.5 = 7.
        assert!((nl.force(0.5, 2.0) - 7.0).abs() < 1e-12);
    }

    #[test]
    fn hertz_and_helpers() {
        // E* = 113,187 MPa (steel pair), R = 9 mm: k = 4/3 * 113187 * 3.
        assert!((hertz_stiffness(113187.0, 9.0) - 452748.0).abs() < 1e-6);
        let law = ForceLaw::Impact {
            k: 4.0e5,
            e: 1.5,
            cmax: 0.0,
            d: 0.01,
        };
        let x = law.penetration_for(10.0);
        assert!((law.force(x, 0.0) - 10.0).abs() < 1e-9);
        assert!((law.energy(x) - 4.0e5 * x.powf(2.5) / 2.5).abs() < 1e-12);
        let h = 1e-9;
        let num = (law.energy(x + h) - law.energy(x - h)) / (2.0 * h);
        assert!((num - 10.0).abs() < 1e-5);
        assert!((law.scaled(0.5).force(x, 0.0) - 5.0).abs() < 1e-9);
    }

    /// Johnson's approach of two steel cylinders (E 206 GPa, nu 0.3, so
    /// E* = 113 187 MPa; R1 = R2 = 10 mm) at 300 N/mm, by hand: a^2 = 4 p R /
    /// (pi E*) = 0.016874 mm^2, delta = p/(pi E*) (ln(16 R1 R2 / a^2) - 1) =
    /// 8.8247e-3 mm. At the 100 N/mm reference the law's secant stiffness is
    /// c' (here 12 N/(mm um)): 1 kN on 10 mm deflects 1000/(12 x 10) um.
    #[test]
    fn line_law_against_johnson_and_iso() {
        let e_star = 113_186.813;
        assert!((line_flattening(300.0, e_star, [10.0, 10.0]) - 8.8247e-3).abs() < 5e-8);
        let law = ForceLaw::line(10.0, 12.0, e_star, [10.0, 10.0], 0.0, 0.01);
        let x = law.penetration_for(1000.0);
        assert!((x - 1000.0 / 120.0 * 1e-3).abs() < 1e-12, "{x}");
        for f in [1.0, 300.0, 1000.0, 5000.0] {
            let x = law.penetration_for(f);
            assert!((law.force(x, 0.0) - f).abs() < 1e-9 * f, "{f}");
            let h = 1e-7 * x;
            let de = (law.energy(x + h) - law.energy(x - h)) / (2.0 * h);
            assert!((de - f).abs() < 1e-5 * f, "energy' {de} vs {f}");
            let df = (law.force(x + h, 0.0) - law.force(x - h, 0.0)) / (2.0 * h);
            assert!((law.tangent_stiffness(x) - df).abs() < 1e-5 * df);
        }
        // A line contact has no stiffness at zero load and softens below
        // the reference; a slice carries its share of the length.
        assert_eq!(law.force(0.0, 1.0), 0.0);
        let half = law.scaled(0.5);
        assert!((half.force(x * 1.0, 0.0) - 500.0).abs() < 1e-6);
    }

    /// `stiffened(s)` is F = s f(x) for the spring and leaves the damping:
    /// for each law, at a penetration in the damped range, the force at
    /// x' = 0 is s times the law's, and the damped part F(x, x') - F(x, 0)
    /// is the law's own.
    #[test]
    fn stiffened_scales_the_spring_only() {
        let laws = [
            ForceLaw::Impact {
                k: 1e5,
                e: 1.5,
                cmax: 2.0,
                d: 0.01,
            },
            ForceLaw::Recurdyn {
                k: 1e4,
                c: 1.0,
                m1: 1.6,
                m2: 1.0,
                m3: 2.0,
            },
            ForceLaw::line(12.0, 12.0, 113_186.813, [10.0, 45.0], 1.0, 0.01),
        ];
        let (x, v, s) = (0.004, 30.0, 1.7);
        for law in laws {
            let st = law.stiffened(s);
            let f = law.force(x, 0.0);
            assert!((st.force(x, 0.0) - s * f).abs() < 1e-9 * s * f, "{law:?}");
            let damp = law.force(x, v) - f;
            let damp_st = st.force(x, v) - st.force(x, 0.0);
            assert!(
                (damp_st - damp).abs() < 1e-9 * damp.abs().max(1.0),
                "{law:?}"
            );
        }
    }
}
