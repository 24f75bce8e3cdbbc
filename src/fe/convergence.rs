//! Discretisation error of an FE result from three systematically refined
//! meshes: Richardson extrapolation and Roache's grid convergence index
//! (GCI), by the procedure of Celik, Ghia, Roache et al., "Procedure for
//! Estimation and Reporting of Uncertainty Due to Discretization in CFD
//! Applications", J. Fluids Eng. 130 (2008) 078001, eqs. 1-10 (Roache,
//! *Verification and Validation in Computational Science and Engineering*,
//! 1998, ch. 5, for the index and its safety factor 1.25). Pure numbers in
//! and out.

use serde::Serialize;

/// The extrapolated value and its error estimate.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Richardson {
    /// Apparent order of convergence p, 1.
    pub order: f64,
    /// Richardson's extrapolation to zero element size (the estimate), in
    /// the unit of the values given.
    pub extrapolated: f64,
    /// Approximate relative error of the finest value against the next,
    /// |(phi1 - phi2) / phi1|, 1.
    pub relative_change: f64,
    /// Extrapolated relative error |(phi_ext - phi1) / phi_ext|, 1.
    pub extrapolated_error: f64,
    /// Fine-grid convergence index 1.25 e_a / (r21^p - 1), 1: the
    /// discretisation error band of the finest value.
    pub gci_fine: f64,
    /// Whether the three values converge monotonically (the sign of the
    /// two changes is the same); oscillating convergence gives no
    /// trustworthy order.
    pub monotone: bool,
}

/// Richardson extrapolation from values `phi` = [fine, medium, coarse] on
/// meshes of representative element size `h` = [fine, medium, coarse]
/// (any unit, h1 < h2 < h3). Celik et al. eqs. 3-6: the apparent order
/// from p = |ln|e32/e21| + q(p)| / ln r21, q(p) = ln((r21^p - s) /
/// (r32^p - s)), s = sign(e32/e21), by fixed-point iteration; then eqs.
/// 7-10. `None` where two values coincide (no change to extrapolate) or
/// the sizes are not refined.
pub fn richardson(phi: [f64; 3], h: [f64; 3]) -> Option<Richardson> {
    let (r21, r32) = (h[1] / h[0], h[2] / h[1]);
    if !(r21 > 1.0 && r32 > 1.0) {
        return None;
    }
    let e21 = phi[1] - phi[0];
    let e32 = phi[2] - phi[1];
    if e21 == 0.0 || e32 == 0.0 || !(e21.is_finite() && e32.is_finite()) {
        return None;
    }
    let s = (e32 / e21).signum();
    let mut p = ((e32 / e21).abs().ln() / r21.ln()).abs();
    for _ in 0..200 {
        let q = ((r21.powf(p) - s) / (r32.powf(p) - s)).ln();
        let next = (((e32 / e21).abs().ln() + q) / r21.ln()).abs();
        if !next.is_finite() {
            return None;
        }
        if (next - p).abs() < 1e-12 {
            p = next;
            break;
        }
        p = next;
    }
    let rp = r21.powf(p);
    let ext = (rp * phi[0] - phi[1]) / (rp - 1.0);
    let ea = (e21 / phi[0]).abs();
    Some(Richardson {
        order: p,
        extrapolated: ext,
        relative_change: ea,
        extrapolated_error: ((ext - phi[0]) / ext).abs(),
        gci_fine: 1.25 * ea / (rp - 1.0),
        monotone: s > 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Celik et al. (2008), Table 1, the worked example's phi = the
    /// reattachment length column: N = 18 000, 8 000, 4 500 cells
    /// (r21 = 1.5, r32 = 1.333 as h ~ N^(-1/2) in 2-D), phi = 6.063,
    /// 5.972, 5.863: p = 1.53, phi_ext = 6.1685, e_a = 1.5 %, e_ext =
    /// 1.7 %, GCI_fine = 2.2 %.
    #[test]
    fn celik_table_1() {
        let h = [18_000f64, 8_000.0, 4_500.0].map(|n| n.powf(-0.5));
        let r = richardson([6.063, 5.972, 5.863], h).unwrap();
        assert!((r.order - 1.53).abs() < 0.01, "{r:?}");
        assert!((r.extrapolated - 6.1685).abs() < 0.001, "{r:?}");
        assert!((r.relative_change - 0.015).abs() < 0.0005, "{r:?}");
        assert!((r.extrapolated_error - 0.017).abs() < 0.0005, "{r:?}");
        assert!((r.gci_fine - 0.022).abs() < 0.0005, "{r:?}");
        assert!(r.monotone);
    }

    /// A value that converges as exactly phi0 + C h^2 is extrapolated to
    /// phi0 with order 2 (Richardson's premise, any ratios).
    #[test]
    fn exact_second_order_is_recovered() {
        let h = [0.5, 1.0, 1.7];
        let phi = h.map(|x: f64| 100.0 + 3.0 * x * x);
        let r = richardson(phi, h).unwrap();
        assert!((r.order - 2.0).abs() < 1e-9 && (r.extrapolated - 100.0).abs() < 1e-9);
    }
}
