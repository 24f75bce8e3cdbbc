//! The spherical involute: the curve on the unit sphere traced by a point of a
//! great circle that rolls without slip on a base cone of half angle `db`.
//! A straight bevel flank is the cone from the apex over this curve, so every
//! sphere about the apex cuts the flank in the same curve, scaled.
//!
//! Parametrised by the rolled arc `psi` (rad): the tracing point lies at arc
//! `psi` from the tangency point on the base circle, whose azimuth is
//! `t = psi / sin db` (the base circle's radius on the unit sphere is sin db).
//! Then (ref sec. 2; seed 000's equations with l = 1):
//!   x = sin t sin psi + cos t cos psi sin db,
//!   y = -cos t sin psi + sin t cos psi sin db,
//!   z = cos psi cos db,
//! so the polar angle g obeys cos g = cos psi cos db (right spherical
//! triangle: pole, tangency point, tracing point), and the azimuth is the
//! spherical involute function eta(g) = psi / sin db - atan(tan psi / sin db).

use crate::geom::V3;

/// A spherical involute whose cusp lies on the base circle at azimuth 0.
#[derive(Debug, Clone, Copy)]
pub struct SphericalInvolute {
    /// Base cone half angle db, rad.
    pub base_angle: f64,
    /// (sin db, cos db), kept: the contact analyses evaluate flank points
    /// millions of times, and this is one of the three sine-cosine pairs
    /// of each (the same bits as computing it every time).
    base_sin_cos: (f64, f64),
}

impl SphericalInvolute {
    /// The involute of base cone half angle `base_angle` (db, rad).
    pub fn new(base_angle: f64) -> SphericalInvolute {
        SphericalInvolute {
            base_angle,
            base_sin_cos: base_angle.sin_cos(),
        }
    }

    /// [`SphericalInvolute::point`] turned by `turn` (rad) about +Z: the
    /// point is R_z(t) (cos psi sin db, -sin psi, cos psi cos db) with
    /// t = psi / sin db, so the turn just adds to t.
    pub fn point_turned(&self, psi: f64, turn: f64) -> V3 {
        let (sb, cb) = self.base_sin_cos;
        let (st, ct) = (psi / sb + turn).sin_cos();
        let (sp, cp) = psi.sin_cos();
        let (a, b) = (cp * sb, -sp);
        V3::new(a * ct - b * st, a * st + b * ct, cp * cb)
    }

    /// Point on the unit sphere after rolling the arc `psi` (rad, >= 0).
    pub fn point(&self, psi: f64) -> V3 {
        let (sb, cb) = self.base_sin_cos;
        let t = psi / sb;
        let (st, ct) = t.sin_cos();
        let (sp, cp) = psi.sin_cos();
        V3::new(st * sp + ct * cp * sb, -ct * sp + st * cp * sb, cp * cb)
    }

    /// d point / d psi.
    pub fn tangent(&self, psi: f64) -> V3 {
        let (sb, cb) = self.base_sin_cos;
        let t = psi / sb;
        let (st, ct) = t.sin_cos();
        let (sp, cp) = psi.sin_cos();
        let dt = 1.0 / sb;
        V3::new(
            ct * dt * sp + st * cp - st * dt * cp * sb - ct * sp * sb,
            st * dt * sp - ct * cp + ct * dt * cp * sb - st * sp * sb,
            -sp * cb,
        )
    }

    /// Polar angle (from the cone axis) reached after rolling `psi`, rad.
    pub fn polar_at(&self, psi: f64) -> f64 {
        (psi.cos() * self.base_angle.cos()).acos()
    }

    /// The rolled arc at which the curve reaches polar angle `g` (g >= db).
    pub fn roll_at_polar(&self, g: f64) -> f64 {
        (g.cos() / self.base_angle.cos()).clamp(-1.0, 1.0).acos()
    }

    /// Spherical involute function eta(g): the curve's azimuth at polar angle g, rad.
    pub fn eta(&self, g: f64) -> f64 {
        let psi = self.roll_at_polar(g);
        let sb = self.base_angle.sin();
        psi / sb - (psi.tan() / sb).atan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{azimuth, polar};

    #[test]
    fn starts_on_the_base_circle() {
        let inv = SphericalInvolute::new(0.4);
        let p = inv.point(0.0);
        assert!((polar(&p) - 0.4).abs() < 1e-15);
        assert!(azimuth(&p).abs() < 1e-15);
    }

    #[test]
    fn polar_and_azimuth_follow_closed_forms() {
        // cos g = cos psi cos db and az = eta(g) (ref sec. 2), checked on the
        // parametric point.
        let inv = SphericalInvolute::new(0.35);
        for psi in [0.05, 0.2, 0.45, 0.7] {
            let p = inv.point(psi);
            assert!((p.norm() - 1.0).abs() < 1e-15);
            let g = polar(&p);
            assert!((g - inv.polar_at(psi)).abs() < 1e-14);
            assert!((azimuth(&p) - inv.eta(g)).abs() < 1e-13, "psi {psi}");
        }
    }

    #[test]
    fn small_base_cone_tends_to_the_planar_involute() {
        // For db -> 0 near the pole, the spherical involute of roll psi at
        // base radius sin db approaches the planar one: azimuth eta -> inv(a)
        // = tan a - a with cos a = (base radius)/(radius) (ref sec. 2).
        let db: f64 = 1e-4;
        let inv = SphericalInvolute::new(db);
        let a: f64 = 0.5; // pressure angle at the point
        let g = (db.sin() / a.cos()).asin(); // radius sin g = sin db / cos a
        let planar = a.tan() - a;
        assert!(
            (inv.eta(g) - planar).abs() < 1e-7,
            "{} vs {planar}",
            inv.eta(g)
        );
    }

    #[test]
    fn a_turned_point_is_the_point_rotated() {
        let inv = SphericalInvolute::new(0.45);
        for (psi, turn) in [(0.1, -0.3), (0.6, 0.2)] {
            let p = crate::geom::rotate_z(&inv.point(psi), turn);
            assert!((inv.point_turned(psi, turn) - p).norm() < 1e-15);
        }
    }

    #[test]
    fn tangent_matches_finite_difference() {
        let inv = SphericalInvolute::new(0.6);
        let h = 1e-6;
        let fd = (inv.point(0.3 + h) - inv.point(0.3 - h)) / (2.0 * h);
        assert!((fd - inv.tangent(0.3)).norm() < 1e-9);
    }

    #[test]
    fn hand_value_of_eta() {
        // db = 30 deg, g = 40 deg: psi = acos(cos 40 / cos 30) = 0.485264 rad,
        // eta = psi / 0.5 - atan(tan psi / 0.5) = 0.970528 - 0.811985 = 0.158542.
        let inv = SphericalInvolute::new(30f64.to_radians());
        assert!((inv.eta(40f64.to_radians()) - 0.158542).abs() < 1e-6);
    }
}
