//! SVG plots of a check: the transmission error over the roll, and the
//! contact path drawn on the pinion flank's developed outline.

use super::check::CheckReport;
use crate::drawing::chart::{level_below, range_of, Bound, Chart};
use crate::drawing::svg::{Svg, P};
use crate::model::GearModel;
use crate::numfmt::TE_URAD;

const W: f64 = 720.0;
const H: f64 = 420.0;
const MARGIN: [f64; 4] = [80.0, 30.0, 40.0, 60.0]; // left, right, top, bottom

/// Transmission error (urad of gear rotation, less its mean) against pinion roll (deg).
pub fn transmission_error_svg(r: &CheckReport, title: &str) -> String {
    let mean = r.summary.transmission_error_mean;
    let xs: Vec<f64> = r.steps.iter().map(|s| s.pinion_roll.to_degrees()).collect();
    let mut ys: Vec<f64> = r
        .steps
        .iter()
        .map(|s| (s.transmission_error - mean) * 1e6)
        .collect();
    // An exact pair's TE is rounding noise (1e-16 rad): drawn flat, not scaled up.
    let flat = level_below(&mut ys, TE_URAD, "urad");
    let pts: Vec<(f64, f64)> = xs.into_iter().zip(ys).collect();
    let x = [0.0, pts.last().map_or(1.0, |p| p.0)];
    let y = range_of(pts.iter().map(|p| p.1), Bound::Free, 0.1);
    let frame = Chart::new([W, H], MARGIN, x, y);
    let mut svg = Svg::new(W, H);
    frame.axes(
        &mut svg,
        "pinion roll, deg",
        "transmission error - mean, urad (gear)",
    );
    frame.line(&mut svg, pts.iter().copied(), "curve");
    let what = flat.unwrap_or_else(|| {
        format!(
            "peak to peak {} urad",
            TE_URAD.show(r.summary.transmission_error_peak_to_peak * 1e6)
        )
    });
    svg.text(
        [W / 2.0, 24.0],
        0.0,
        &format!("{title}: {what}"),
        None,
        "middle",
    );
    svg.finish(&format!("{title} transmission error"))
}

/// The pinion flank developed onto (distance from apex, height above the
/// pitch cone ~ distance x (polar - pitch angle)), mm, with every contact
/// point of the check marked.
pub fn contact_path_svg(r: &CheckReport, pinion: &GearModel, title: &str) -> String {
    let tooth = &pinion.tooth;
    let d = tooth.ends.pitch_angle;
    let map = |rho: f64, g: f64| (rho, rho * (g - d));
    // Outline: root-side junction line, tip line, heel and toe ends.
    let n = 20;
    let mut outline = vec![];
    let g_j = tooth.profile.junction_polar();
    for i in 0..=n {
        let t = i as f64 / n as f64;
        outline.push(map(tooth.ends.along(g_j, t), g_j));
    }
    for i in (0..=n).rev() {
        let t = i as f64 / n as f64;
        let tip = tooth.tip_at(t);
        outline.push(map(tip.distance, tip.polar));
    }
    let x = range_of(outline.iter().map(|p| p.0), Bound::Free, 0.04);
    let y = range_of(outline.iter().map(|p| p.1), Bound::Free, 0.08);
    let frame = Chart::new([W, H], MARGIN, x, y);
    let mut svg = Svg::new(W, H);
    frame.axes(
        &mut svg,
        "distance from the pinion apex, mm (toe left, heel right)",
        "height above the pitch cone, mm",
    );
    let pts: Vec<P> = outline.iter().map(|&(a, b)| frame.at(a, b)).collect();
    svg.path(&pts, "tooth", true);
    svg.line(frame.at(x[0], 0.0), frame.at(x[1], 0.0), "center");
    let contact = r
        .steps
        .iter()
        .flat_map(|s| &s.contact)
        .map(|c| map(c.distance, c.polar));
    frame.dots(&mut svg, contact, 1.6, "mark");
    svg.text(
        [W / 2.0, 24.0],
        0.0,
        &format!("{title}: contact on the pinion drive flank"),
        None,
        "middle",
    );
    svg.finish(&format!("{title} contact path"))
}
