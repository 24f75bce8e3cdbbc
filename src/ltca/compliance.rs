//! Influence coefficients: the normal approach of the two flanks at one cell
//! under unit pressure on another, as the sum of
//!
//! - the **Boussinesq half-space** of both members: the surface deflection
//!   under uniform pressure p on a rectangle |x| <= a, |y| <= b (Love 1929;
//!   Johnson, *Contact Mechanics*, 1985, sec. 3.3, eq. 3.25 and Fig. 3.4),
//!   u(x, y) = p / (pi E*) [ (x + a) ln F(y + b, y - b, x + a) +
//!   (y + b) ln F(x + a, x - a, y + b) + (x - a) ln F(y - b, y + b, x - a) +
//!   (y - b) ln F(x - a, x + a, y - b) ], F(s1, s2, q) = (s1 + sqrt(s1^2 + q^2)) /
//!   (s2 + sqrt(s2^2 + q^2)), with 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 for
//!   the two bodies together; at the centre of a square of side 2a this is
//!   8 ln(1 + sqrt 2) p a / (pi E*) = 2.244 p a / E* (Johnson's 2.24);
//! - **tooth bending** of both members, a slice model along the face: the
//!   deflection at x under a line load f(xi) is int k(x - xi) f(xi) dxi with
//!   k(s) = sech(pi s / (2 h)) / (2 h c') (int k = 1 / c'), c' the single tooth
//!   pair stiffness per unit face width of ISO 6336-1:2006 sec. 9 (method B,
//!   c'th from the virtual spur gears' numbers of teeth, times CM = 0.8,
//!   CR = 1 and CB for the basic rack), h the whole depth at the mean
//!   section. The sech shape is the cantilever plate's load spread (Wellauer
//!   & Seireg, ASME J. Eng. Ind. 82, 1960, moment image method; its decay
//!   length, of the order of the tooth height, is taken as h here: a choice,
//!   not the paper's fitted value). Slices near the toe and heel lack
//!   neighbours on one side; they get the missing part of 1/c' as their own
//!   compliance, so a uniform line load deflects the whole face by f / c',
//!   which is what c' means. c' is the whole pair's stiffness (both members,
//!   tooth and body); ISO's value also contains some contact flattening, so
//!   the compliance is somewhat high.
//!
//! Units: mm, MPa (N/mm^2); coefficients in mm per MPa.

use std::f64::consts::PI;

/// s + sqrt(s^2 + q^2) without cancellation for s < 0.
fn s_plus_root(s: f64, q: f64) -> f64 {
    let r = s.hypot(q);
    if s >= 0.0 {
        s + r
    } else {
        q * q / (r - s)
    }
}

/// Normal deflection (mm) at (x, y) of both half-spaces together under a
/// uniform pressure of 1 MPa on the rectangle |x| <= a, |y| <= b (mm),
/// contact modulus `e_star` (MPa): Love's formula (module docs).
pub fn love_rectangle(x: f64, y: f64, a: f64, b: f64, e_star: f64) -> f64 {
    let term = |c: f64, s1: f64, s2: f64| {
        if c == 0.0 {
            0.0
        } else {
            c * (s_plus_root(s1, c) / s_plus_root(s2, c)).ln()
        }
    };
    let (xp, xm, yp, ym) = (x + a, x - a, y + b, y - b);
    (term(xp, yp, ym) + term(yp, xp, xm) + term(xm, ym, yp) + term(ym, xm, xp)) / (PI * e_star)
}

/// The half-space influence kernel of a regular grid of cells dx x dy:
/// entry [(di + nx - 1) (2 ny - 1) + dj + ny - 1] is the deflection at a cell
/// centre offset (di dx, dj dy) from a cell under 1 MPa (Toeplitz: it depends
/// on the offset only).
#[derive(Debug, Clone)]
pub struct HalfSpace {
    /// Cells along the face.
    pub nx: usize,
    /// Cells across the profile.
    pub ny: usize,
    /// Kernel values, mm/MPa.
    pub k: Vec<f64>,
}

impl HalfSpace {
    /// The kernel for cells `dx` (along the face) by `dy` (across), mm.
    pub fn new(nx: usize, ny: usize, dx: f64, dy: f64, e_star: f64) -> HalfSpace {
        let (wx, wy) = (2 * nx - 1, 2 * ny - 1);
        let mut k = vec![0.0; wx * wy];
        for di in 0..wx {
            for dj in 0..wy {
                let x = (di as f64 - (nx as f64 - 1.0)) * dx;
                let y = (dj as f64 - (ny as f64 - 1.0)) * dy;
                k[di * wy + dj] = love_rectangle(x, y, 0.5 * dx, 0.5 * dy, e_star);
            }
        }
        HalfSpace { nx, ny, k }
    }

    /// Coefficient between cells (i, j) and (i2, j2).
    pub fn at(&self, i: usize, j: usize, i2: usize, j2: usize) -> f64 {
        let di = i + self.nx - 1 - i2;
        let dj = j + self.ny - 1 - j2;
        self.k[di * (2 * self.ny - 1) + dj]
    }

    /// u += C p on one grid (nx x ny, row-major by face row), skipping zero
    /// pressures.
    pub fn apply_add(&self, p: &[f64], u: &mut [f64]) {
        // Most of an LTCA's time is this loop. With AVX it runs four lanes
        // wide instead of two; the sums are the same bits, as each lane does
        // the same IEEE multiply and add, in the same order (AVX alone has
        // no fused multiply-add).
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU has AVX, just checked.
            return unsafe { self.apply_add_avx(p, u) };
        }
        self.apply_add_any(p, u)
    }

    /// [`HalfSpace::apply_add`] compiled for AVX.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    fn apply_add_avx(&self, p: &[f64], u: &mut [f64]) {
        self.apply_add_any(p, u)
    }

    /// [`HalfSpace::apply_add`] for any CPU (inlined into each version).
    #[inline(always)]
    fn apply_add_any(&self, p: &[f64], u: &mut [f64]) {
        let (nx, ny) = (self.nx, self.ny);
        let wy = 2 * ny - 1;
        for i2 in 0..nx {
            for j2 in 0..ny {
                let q = p[i2 * ny + j2];
                if q == 0.0 {
                    continue;
                }
                for i in 0..nx {
                    let base = (i + nx - 1 - i2) * wy + (ny - 1 - j2);
                    let krow = &self.k[base..base + ny];
                    let urow = &mut u[i * ny..(i + 1) * ny];
                    for (uu, kk) in urow.iter_mut().zip(krow) {
                        *uu += q * kk;
                    }
                }
            }
        }
    }
}

/// Single tooth pair stiffness per unit face width c', N/(mm um), ISO
/// 6336-1:2006 eq. (sec. 9.3, method B): 1/c'th = q' = 0.04723 + 0.15551/zn1 +
/// 0.25791/zn2 - 0.00635 x1 - 0.11654 x1/zn1 - 0.00193 x2 - 0.24188 x2/zn2 +
/// 0.00529 x1^2 + 0.00182 x2^2, c' = c'th CM CR CB with CM = 0.8, CR = 1
/// (solid blanks), CB = (1 + 0.5 (1.2 - hfp/mn)) (1 - 0.02 (20 deg - alpha)).
/// For a bevel pair zn are the virtual (Tredgold) numbers of teeth (ISO
/// 10300-1 uses its virtual cylindrical gears the same way).
pub fn iso_single_stiffness(zn: [f64; 2], x: [f64; 2], hfp_over_m: f64, alpha: f64) -> f64 {
    let q = 0.04723 + 0.15551 / zn[0] + 0.25791 / zn[1]
        - 0.00635 * x[0]
        - 0.11654 * x[0] / zn[0]
        - 0.00193 * x[1]
        - 0.24188 * x[1] / zn[1]
        + 0.00529 * x[0] * x[0]
        + 0.00182 * x[1] * x[1];
    let cb = (1.0 + 0.5 * (1.2 - hfp_over_m)) * (1.0 - 0.02 * (20.0 - alpha.to_degrees()));
    0.8 * cb / q
}

/// The bending part along the face: an nx x nx matrix (mm per N of force on
/// the source slice) for slices of width `dx` (mm), decay length `h` (mm),
/// stiffness `c_prime` (N/mm per mm of face, i.e. N/mm^2) (module docs).
pub fn bending_matrix(nx: usize, dx: f64, h: f64, c_prime: f64) -> Vec<f64> {
    let k = |s: f64| 1.0 / ((PI * s / (2.0 * h)).cosh() * 2.0 * h * c_prime);
    let mut m = vec![0.0; nx * nx];
    for i in 0..nx {
        let mut sum = 0.0;
        for i2 in 0..nx {
            let v = k((i as f64 - i2 as f64) * dx);
            m[i * nx + i2] = v;
            sum += v * dx;
        }
        // The missing neighbours' share as the slice's own compliance.
        m[i * nx + i] += (1.0 / c_prime - sum).max(0.0) / dx;
    }
    m
}
