//! Placing the pair: each member's own frame into the pair frame, with the
//! mounting errors of bevel practice and the members' rotations.
//!
//! Pair frame (as in pair.step): the pinion axis is +Z, the gear axis lies in
//! the XZ plane at the shaft angle from +Z, both apexes at the origin, a
//! pinion tooth on +X facing a gear tooth space. Mounting errors (Gleason's
//! V, H, G and the shaft angle error, e.g. Stadtfeld, Handbook of Bevel and
//! Hypoid Gears, ch. 6):
//! - `offset` (V): the pinion axis moved along +Y, off the gear axis, mm;
//! - `pinion_axial` (H): the pinion moved along its axis away from the
//!   crossing point (+Z), mm;
//! - `gear_axial` (G): the gear moved along its axis away from the crossing
//!   point, mm;
//! - `shaft_angle_error` (J here; Gleason's Sigma error): the gear axis turned
//!   about the common perpendicular (+Y), rad.
//!
//! Positive H, G and shaft angle error open the mesh (more backlash).

use crate::geom::V3;
use crate::numfmt::{ANGLE_DEG, LENGTH_MM};
use nalgebra::{Rotation3, Vector3};
use serde::Serialize;

/// Mounting errors and the gear's phase.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Mounting {
    /// Shaft offset V along +Y, mm.
    pub offset: f64,
    /// Pinion axial shift H, away from the crossing point, mm.
    pub pinion_axial: f64,
    /// Gear axial shift G, away from the crossing point, mm.
    pub gear_axial: f64,
    /// Shaft angle error, rad (the gear axis at shaft angle + error).
    pub shaft_angle_error: f64,
    /// Extra rotation of the gear about its axis at pinion roll 0, rad.
    pub phase: f64,
}

impl Mounting {
    /// The errors that are set, as (name, value with unit), for reports.
    pub fn active(&self) -> Vec<(&'static str, String)> {
        let mut v = vec![];
        if self.offset != 0.0 {
            v.push(("offset", format!("{} mm", LENGTH_MM.of(self.offset))));
        }
        if self.pinion_axial != 0.0 {
            v.push((
                "pinion_axial",
                format!("{} mm", LENGTH_MM.of(self.pinion_axial)),
            ));
        }
        if self.gear_axial != 0.0 {
            v.push((
                "gear_axial",
                format!("{} mm", LENGTH_MM.of(self.gear_axial)),
            ));
        }
        if self.shaft_angle_error != 0.0 {
            v.push((
                "shaft_angle_error",
                format!("{} deg", ANGLE_DEG.of(self.shaft_angle_error.to_degrees())),
            ));
        }
        v
    }
}

impl Mounting {
    /// Refuses mounting errors that are not finite or beyond 5 mm / 5 deg
    /// (the range `check`, `ltca` and `simulate` accept), naming the
    /// command-line option, its value and the range.
    pub fn check_errors(&self) -> Result<(), crate::spec::SpecError> {
        for (key, v, unit) in [
            ("--offset", self.offset, "mm"),
            ("--pinion-axial", self.pinion_axial, "mm"),
            ("--gear-axial", self.gear_axial, "mm"),
            (
                "--shaft-angle-error",
                self.shaft_angle_error.to_degrees(),
                "deg",
            ),
        ] {
            if !(v.is_finite() && v.abs() <= 5.0) {
                return Err(crate::spec::SpecError::OutOfRange {
                    key: key.into(),
                    value: format!("{v} {unit}"),
                    allowed: format!("-5 to 5 {unit}"),
                });
            }
        }
        Ok(())
    }
}

/// Rotation of the gear about its own axis that puts a tooth space on the
/// pinion's tooth at +X. The tilt R_y(S) carries the gear's own azimuth pi
/// (turned by the spin) to the mesh; the gear's own azimuth pi/z2 is the
/// middle of a space, so the spin is pi - pi/z2 for any z2.
pub fn gear_spin(z2: u32) -> f64 {
    let pi = std::f64::consts::PI;
    pi - pi / z2 as f64
}

/// Rigid placements of both members for given rotations.
#[derive(Debug, Clone, Copy)]
pub struct Placement {
    pinion_rot: Rotation3<f64>,
    pinion_at: V3,
    gear_rot: Rotation3<f64>,
    gear_at: V3,
}

impl Placement {
    /// Pinion turned by `phi1` about its axis, gear by `phi2` about its own
    /// (beyond the spin that meshes them at rest), rad.
    pub fn new(shaft_angle: f64, z2: u32, m: &Mounting, phi1: f64, phi2: f64) -> Placement {
        let pinion_rot = Rotation3::from_axis_angle(&Vector3::z_axis(), phi1);
        let sigma = shaft_angle + m.shaft_angle_error;
        let tilt = Rotation3::from_axis_angle(&Vector3::y_axis(), sigma);
        let gear_rot =
            tilt * Rotation3::from_axis_angle(&Vector3::z_axis(), gear_spin(z2) + m.phase + phi2);
        Placement {
            pinion_rot,
            pinion_at: V3::new(0.0, m.offset, m.pinion_axial),
            gear_rot,
            gear_at: tilt * V3::new(0.0, 0.0, m.gear_axial),
        }
    }

    /// A pinion-frame point in the gear's frame.
    pub fn pinion_to_gear(&self, x: &V3) -> V3 {
        let world = self.pinion_rot * x + self.pinion_at;
        self.gear_rot.inverse() * (world - self.gear_at)
    }

    /// A gear-frame point in the pinion's frame.
    pub fn gear_to_pinion(&self, x: &V3) -> V3 {
        let world = self.gear_rot * x + self.gear_at;
        self.pinion_rot.inverse() * (world - self.pinion_at)
    }

    /// A pinion-frame point in the pair frame.
    pub fn pinion_to_world(&self, x: &V3) -> V3 {
        self.pinion_rot * x + self.pinion_at
    }

    /// A gear-frame point in the pair frame.
    pub fn gear_to_world(&self, x: &V3) -> V3 {
        self.gear_rot * x + self.gear_at
    }

    /// A pinion-frame vector (direction) in the gear's frame.
    pub fn pinion_dir_to_gear(&self, v: &V3) -> V3 {
        self.gear_rot.inverse() * (self.pinion_rot * v)
    }
}
