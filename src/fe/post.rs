//! Post-processing shared by every FE model: contact pressure at chosen
//! nodes, the half-width of a Hertz-like strip, principal stresses.
//! Pure: parsed results in, numbers out. Units: mm, MPa.

use super::frd::Frd;

/// (node, position in mm, contact pressure in MPa) at the end of `step`
/// for the given slave nodes; nodes ccx wrote no contact value for have
/// pressure 0.
pub fn contact_pressures(
    frd: &Frd,
    step: usize,
    nodes: &[usize],
    positions: &[[f64; 3]],
) -> Vec<(usize, [f64; 3], f64)> {
    let block = frd.last("CONTACT", step);
    let k = block.and_then(|b| b.component("CPRESS"));
    nodes
        .iter()
        .map(|&n| {
            let p = match (block, k) {
                (Some(b), Some(k)) => b.values.get(&n).map(|v| v[k]).unwrap_or(0.0),
                _ => 0.0,
            };
            (n, positions[n], p.max(0.0))
        })
        .collect()
}

/// The half-width b of a strip whose pressure is Hertzian,
/// p^2 = p0^2 (1 - x^2 / b^2) (Johnson, *Contact Mechanics*, 1985, eq. 4.43):
/// the least-squares line of p^2 against x^2 over the points above
/// `fraction` of the largest pressure, extrapolated to p = 0. `x` is the
/// distance from the strip's centre line, mm. `None` with fewer than 3 such
/// points or a profile that does not fall off.
pub fn hertz_half_width(points: &[(f64, f64)], fraction: f64) -> Option<f64> {
    let pmax = points.iter().map(|p| p.1).fold(0.0, f64::max);
    let sel: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.1 > fraction * pmax)
        .map(|p| (p.0 * p.0, p.1 * p.1))
        .collect();
    if sel.len() < 3 {
        return None;
    }
    let n = sel.len() as f64;
    let (sx, sy) = sel.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, my) = (sx / n, sy / n);
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for (x, y) in &sel {
        sxx += (x - mx) * (x - mx);
        sxy += (x - mx) * (y - my);
    }
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    (slope < 0.0 && intercept > 0.0).then(|| (-intercept / slope).sqrt())
}

/// The mean of the Hertz line-contact pressure p0 sqrt(1 - x^2/b^2) over a
/// width `h` centred on the strip, MPa: what a mesh reports whose contact
/// pressure is a nodal force over a nodal area of width h across the strip
/// (or an element average). Closed form of the integral (Johnson,
/// *Contact Mechanics*, 1985, eq. 4.43): with a = min(h/2, b),
/// p_h = p0 [a sqrt(1 - a^2/b^2) + b asin(a/b)] / h; p_h -> p0 as h -> 0
/// and p_h = (pi/2) p0 b / h = w / h once h >= 2b (the whole load w per
/// unit length on one width).
pub fn strip_average(p0: f64, b: f64, h: f64) -> f64 {
    if h <= 0.0 {
        return p0;
    }
    let a = (0.5 * h).min(b);
    let r = (a / b).min(1.0);
    p0 * (a * (1.0 - r * r).sqrt() + b * r.asin()) / h
}

/// Principal stresses (descending) of the symmetric tensor given as
/// (SXX, SYY, SZZ, SXY, SYZ, SZX), MPa, by the closed-form roots of the
/// characteristic cubic (trigonometric solution; Timoshenko & Goodier,
/// *Theory of Elasticity*, 3rd ed., sec. 77).
pub fn principal(s: &[f64]) -> [f64; 3] {
    let (xx, yy, zz, xy, yz, zx) = (s[0], s[1], s[2], s[3], s[4], s[5]);
    let i1 = xx + yy + zz;
    let mean = i1 / 3.0;
    let (a, b, c) = (xx - mean, yy - mean, zz - mean);
    // J2 and J3 of the deviator.
    let j2 = 0.5 * (a * a + b * b + c * c) + xy * xy + yz * yz + zx * zx;
    let j3 = a * (b * c - yz * yz) - xy * (xy * c - yz * zx) + zx * (xy * yz - b * zx);
    if j2 <= 1e-30 {
        return [mean; 3];
    }
    let r = 2.0 * (j2 / 3.0).sqrt();
    let cos3 = (4.0 * j3 / (r * r * r)).clamp(-1.0, 1.0);
    let t = cos3.acos() / 3.0;
    let tau = 2.0 * std::f64::consts::PI / 3.0;
    let mut p = [
        mean + r * t.cos(),
        mean + r * (t - tau).cos(),
        mean + r * (t + tau).cos(),
    ];
    p.sort_by(|x, y| y.total_cmp(x));
    p
}

/// Von Mises equivalent stress of (SXX, SYY, SZZ, SXY, SYZ, SZX), MPa.
pub fn von_mises(s: &[f64]) -> f64 {
    let (xx, yy, zz, xy, yz, zx) = (s[0], s[1], s[2], s[3], s[4], s[5]);
    (0.5 * ((xx - yy).powi(2) + (yy - zz).powi(2) + (zz - xx).powi(2))
        + 3.0 * (xy * xy + yz * yz + zx * zx))
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An exact Hertz profile sampled at 41 points gives back its b.
    #[test]
    fn half_width_of_an_exact_profile() {
        let b = 0.332;
        let pts: Vec<(f64, f64)> = (0..41)
            .map(|i| {
                let x = i as f64 * 0.01;
                (x, 1900.0 * (1.0 - (x / b).powi(2)).max(0.0).sqrt())
            })
            .collect();
        let got = hertz_half_width(&pts, 0.2).unwrap();
        assert!((got - b).abs() < 1e-9, "{got}");
    }

    /// The strip average's analytic limits: p0 as h -> 0, w / h = (pi/2)
    /// p0 b / h for h >= 2b, and continuous at h = 2b.
    #[test]
    fn strip_average_limits() {
        let (p0, b) = (1337.0, 0.16);
        assert!((strip_average(p0, b, 1e-9) - p0).abs() < 1e-6 * p0);
        let w = std::f64::consts::FRAC_PI_2 * p0 * b;
        for h in [0.32, 0.5, 0.75, 2.0] {
            assert!((strip_average(p0, b, h) - w / h).abs() < 1e-9 * p0, "{h}");
        }
        let below = strip_average(p0, b, 0.32 - 1e-9);
        assert!((below - w / 0.32).abs() < 1e-4 * p0);
    }

    /// Pure shear tau on xy: principal +tau, 0, -tau; von Mises sqrt(3) tau
    /// (Timoshenko & Goodier sec. 77; von Mises' criterion).
    #[test]
    fn principal_and_von_mises_of_pure_shear_and_uniaxial() {
        let p = principal(&[0.0, 0.0, 0.0, 50.0, 0.0, 0.0]);
        assert!((p[0] - 50.0).abs() < 1e-9 && p[1].abs() < 1e-9 && (p[2] + 50.0).abs() < 1e-9);
        assert!((von_mises(&[0.0, 0.0, 0.0, 50.0, 0.0, 0.0]) - 50.0 * 3f64.sqrt()).abs() < 1e-9);
        let p = principal(&[0.0, 0.0, 120.0, 0.0, 0.0, 0.0]);
        assert!((p[0] - 120.0).abs() < 1e-9 && p[2].abs() < 1e-9);
        assert!((von_mises(&[0.0, 0.0, 120.0, 0.0, 0.0, 0.0]) - 120.0).abs() < 1e-9);
    }
}
