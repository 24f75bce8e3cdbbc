//! The FE run's plots, SVG text built in memory: contact pressure along the
//! path toe to heel, and pressure maps of the loaded pinion flanks.

use super::report::FeReport;
use crate::drawing::chart::Chart;
use crate::drawing::svg::{Svg, P};

/// Pressure along the loaded pinion flanks, toe (0) to heel (1), one curve
/// per loaded flank and position (the seed's plot).
pub fn path_svg(r: &FeReport) -> String {
    const W: f64 = 760.0;
    const H: f64 = 440.0;
    let hi = r.peak_contact_pressure_mpa.max(1.0);
    let frame = Chart::new(
        [W, H],
        [80.0, 40.0, 40.0, 60.0],
        [0.0, 1.0],
        [0.0, 1.1 * hi],
    );
    let mut svg = Svg::new(W, H);
    frame.axes(
        &mut svg,
        "lengthwise fraction, toe 0 to heel 1",
        "largest contact pressure across the profile, MPa",
    );
    for pos in &r.positions {
        for path in &pos.paths {
            let pts: Vec<P> = path
                .t
                .iter()
                .zip(&path.pressure_mpa)
                .map(|(&t, &p)| frame.at(t, p))
                .collect();
            svg.path(&pts, "curve", false);
        }
    }
    svg.text(
        [W / 2.0, 24.0],
        0.0,
        &format!(
            "{}: FE contact pressure along the path ({} positions, peak {:.0} MPa)",
            r.name,
            r.positions.len(),
            r.peak_contact_pressure_mpa
        ),
        None,
        "middle",
    );
    svg.finish(&format!("{} FE path pressure", r.name))
}

/// A blue-to-red ramp for v in 0..1.
fn ramp(v: f64) -> String {
    let v = v.clamp(0.0, 1.0);
    let r = (255.0 * v).round() as u8;
    let b = (255.0 * (1.0 - v)).round() as u8;
    let g = (255.0 * (1.0 - (2.0 * v - 1.0).abs())).round() as u8;
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// Pressure on the loaded pinion drive flanks over the developed flank
/// (lengthwise fraction t across, height fraction h up, fillet top to
/// tip), one panel per position and loaded tooth side by side: every
/// flank node a cell coloured by its pressure (blue 0, red the peak).
pub fn flank_svg(r: &FeReport) -> String {
    let panels: Vec<(usize, i64)> = r
        .positions
        .iter()
        .enumerate()
        .flat_map(|(i, p)| p.paths.iter().map(move |q| (i, q.tooth)))
        .collect();
    let (pw, ph, gap) = (220.0, 200.0, 30.0);
    let w = 60.0 + panels.len().max(1) as f64 * (pw + gap);
    let h = ph + 110.0;
    let mut svg = Svg::new(w, h);
    let peak = r.peak_contact_pressure_mpa.max(1e-9);
    for (j, (i, tooth)) in panels.iter().enumerate() {
        let x0 = 40.0 + j as f64 * (pw + gap);
        let y0 = 60.0;
        let pos = &r.positions[*i];
        let pts: Vec<&(i64, f64, f64, f64)> =
            pos.flank_map.iter().filter(|c| c.0 == *tooth).collect();
        let hmin = pts.iter().map(|c| c.2).fold(f64::INFINITY, f64::min);
        let hspan = (1.0 - hmin).max(1e-9);
        svg.path(
            &[[x0, y0], [x0 + pw, y0], [x0 + pw, y0 + ph], [x0, y0 + ph]],
            "dim",
            true,
        );
        for c in pts {
            let x = x0 + c.1 * pw;
            let y = y0 + ph - (c.2 - hmin) / hspan * ph;
            let d = 3.0;
            svg.fill(
                &[
                    [x - d, y - d],
                    [x + d, y - d],
                    [x + d, y + d],
                    [x - d, y + d],
                ],
                &ramp(c.3 / peak),
            );
        }
        svg.text(
            [x0 + pw / 2.0, y0 - 10.0],
            0.0,
            &format!(
                "roll {:.2} deg, tooth {tooth}",
                pos.pinion_roll_rad.to_degrees()
            ),
            None,
            "middle",
        );
        svg.text([x0, y0 + ph + 18.0], 0.0, "toe", None, "start");
        svg.text([x0 + pw, y0 + ph + 18.0], 0.0, "heel", None, "end");
    }
    svg.text(
        [w / 2.0, 24.0],
        0.0,
        &format!(
            "{}: FE pressure on the pinion drive flanks (fillet top to tip upward), red = {:.0} MPa",
            r.name, peak
        ),
        None,
        "middle",
    );
    svg.finish(&format!("{} FE flank pressure", r.name))
}
