//! SVG plots of a sweep (with `drawing::svg`): a heatmap of a metric over
//! two parameters (grid values, or a fitted surface on a fine grid), a
//! metric against one parameter, and the Pareto front of two metrics.

use crate::drawing::chart::{range_of, Bound, Chart};
use crate::drawing::svg::Svg;

const W: f64 = 640.0;
const H: f64 = 480.0;
const MARGIN: [f64; 4] = [80.0, 130.0, 40.0, 60.0]; // left, right, top, bottom

/// Viridis-like colour of t in [0, 1] (five stops, linear between).
fn colour(t: f64) -> String {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let c: Vec<u8> = (0..3)
        .map(|k| (STOPS[i][k] + f * (STOPS[i + 1][k] - STOPS[i][k])).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// Frame, ticks, axis titles (with their units) and the plot's title.
fn draw(chart: &Chart, svg: &mut Svg, title: &str, x_label: &str, y_label: &str) {
    chart.axes(svg, x_label, y_label);
    svg.text([chart.centre_x(), 24.0], 0.0, title, None, "middle");
}

/// Cell edges around grid values (midpoints, ends extended by half a cell).
fn edges(v: &[f64]) -> Vec<f64> {
    if v.len() == 1 {
        return vec![v[0] - 0.5, v[0] + 0.5];
    }
    let mut e = vec![v[0] - 0.5 * (v[1] - v[0])];
    e.extend(v.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(v[v.len() - 1] + 0.5 * (v[v.len() - 1] - v[v.len() - 2]));
    e
}

/// The title note of a metric whose values span less than its
/// `resolution` (in `unit`): drawn as one constant value.
fn constant_note(lo: f64, hi: f64, resolution: f64, unit: &str) -> Option<String> {
    (lo.is_finite() && hi - lo < resolution)
        .then(|| format!(" - constant (within {resolution:.2e} {unit})"))
}

/// A heatmap: `z[i][j]` at (`xs[i]`, `ys[j]`), none for a missing point
/// (drawn crossed); `marks` are points drawn as dots (e.g. the optimum).
/// Ticks sit on the cell centres (the grid values). Values spanning less
/// than `resolution` (`unit`) are drawn in one colour, "constant" in the title.
#[allow(clippy::too_many_arguments)]
pub fn heatmap(
    title: &str,
    labels: [&str; 3],
    xs: &[f64],
    ys: &[f64],
    z: &[Vec<Option<f64>>],
    marks: &[[f64; 2]],
    resolution: f64,
    unit: &str,
) -> String {
    let (ex, ey) = (edges(xs), edges(ys));
    let axes = Chart {
        grid: false,
        at_values: [Some(xs.to_vec()), Some(ys.to_vec())],
        ..Chart::new(
            [W, H],
            MARGIN,
            [ex[0], ex[ex.len() - 1]],
            [ey[0], ey[ey.len() - 1]],
        )
    };
    let vals: Vec<f64> = z
        .iter()
        .flatten()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let flat = constant_note(lo, hi, resolution, unit);
    let (lo, hi) = if flat.is_some() {
        let mean = vals.iter().sum::<f64>() / vals.len() as f64;
        (mean, mean)
    } else {
        (lo, hi)
    };
    let title = format!("{title}{}", flat.unwrap_or_default());
    let title = title.as_str();
    let t = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
    let mut svg = Svg::new(W, H);
    for (i, row) in z.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            let a = axes.at(ex[i], ey[j]);
            let b = axes.at(ex[i + 1], ey[j + 1]);
            let cell = [a, [b[0], a[1]], b, [a[0], b[1]]];
            match v {
                Some(v) if v.is_finite() => svg.fill(&cell, &colour(t(*v))),
                _ => {
                    svg.fill(&cell, "#eeeeee");
                    svg.line(a, b, "thin");
                    svg.line([b[0], a[1]], [a[0], b[1]], "thin");
                }
            }
        }
    }
    for m in marks {
        svg.dot(axes.at(m[0], m[1]), 5.0, "mark");
    }
    draw(&axes, &mut svg, title, labels[0], labels[1]);
    if lo.is_finite() {
        axes.colour_bar(&mut svg, [lo, hi], labels[2], colour);
    }
    svg.finish(title)
}

/// A metric against one parameter: the points as dots, the surface as a
/// curve; `bound` says whether the metric can be negative. Values spanning
/// less than `resolution` (`unit`) are drawn flat at their mean, "constant"
/// in the title.
pub fn line(
    title: &str,
    labels: [&str; 2],
    pts: &[[f64; 2]],
    curve: &[[f64; 2]],
    bound: Bound,
    resolution: f64,
    unit: &str,
) -> String {
    let lo = pts.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
    let hi = pts.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
    let flat = constant_note(lo, hi, resolution, unit);
    let (pts, curve) = if flat.is_some() {
        let mean = pts.iter().map(|p| p[1]).sum::<f64>() / pts.len() as f64;
        let level = |v: &[[f64; 2]]| v.iter().map(|p| [p[0], mean]).collect::<Vec<_>>();
        (level(pts), level(curve))
    } else {
        (pts.to_vec(), curve.to_vec())
    };
    let (pts, curve) = (&pts[..], &curve[..]);
    let title = format!("{title}{}", flat.unwrap_or_default());
    let title = title.as_str();
    let all = || pts.iter().chain(curve);
    let axes = Chart::new(
        [W, H],
        MARGIN,
        range_of(all().map(|p| p[0]), Bound::Free, 0.0),
        range_of(all().map(|p| p[1]), bound, 0.05),
    );
    let mut svg = Svg::new(W, H);
    axes.line(&mut svg, curve.iter().map(|p| (p[0], p[1])), "curve");
    axes.dots(&mut svg, pts.iter().map(|p| (p[0], p[1])), 3.5, "mark");
    draw(&axes, &mut svg, title, labels[0], labels[1]);
    svg.finish(title)
}

/// Every point (small dots) and the front (large dots joined in order of
/// x); `bounds` say whether each metric can be negative.
pub fn pareto(
    title: &str,
    labels: [&str; 2],
    all: &[[f64; 2]],
    front: &[[f64; 2]],
    bounds: [Bound; 2],
) -> String {
    let axes = Chart::new(
        [W, H],
        MARGIN,
        range_of(all.iter().map(|p| p[0]), bounds[0], 0.05),
        range_of(all.iter().map(|p| p[1]), bounds[1], 0.05),
    );
    let mut svg = Svg::new(W, H);
    for p in all {
        let c = axes.at(p[0], p[1]);
        let d = 3.0;
        svg.fill(
            &[
                [c[0] - d, c[1]],
                [c[0], c[1] - d],
                [c[0] + d, c[1]],
                [c[0], c[1] + d],
            ],
            "#888888",
        );
    }
    let mut f = front.to_vec();
    f.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    axes.line(&mut svg, f.iter().map(|p| (p[0], p[1])), "curve");
    for p in &f {
        svg.dot(axes.at(p[0], p[1]), 4.5, "mark");
    }
    draw(&axes, &mut svg, title, labels[0], labels[1]);
    svg.finish(title)
}

#[cfg(test)]
mod tests {
    /// Seed 002's grid: pitch diameter 30 to 150 by 20 (7 cells across).
    /// Every x tick label is a grid value, placed at its cell's centre: the
    /// plot area 80 .. 510 px (640 - 130) is 7 cells of 430/7 px, cell i's
    /// centre at 80 + (i + 0.5) 430/7.
    #[test]
    fn heatmap_ticks_sit_on_cell_centres() {
        let xs = [30.0, 50.0, 70.0, 90.0, 110.0, 130.0, 150.0];
        let ys = [50.0, 55.0, 60.0];
        let z = vec![vec![Some(1.0), Some(2.0), Some(3.0)]; 7];
        let svg = super::heatmap("t", ["x", "y", "z"], &xs, &ys, &z, &[], 1e-9, "-");
        let bottom = format!("y=\"{:.2}\"", 480.0 - 60.0 + 16.0);
        let mut found = vec![];
        for t in svg.split("<text ").skip(1).filter(|t| t.contains(&bottom)) {
            let x: f64 = t[3..3 + t[3..].find('"').unwrap()].parse().unwrap();
            let label = &t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()];
            found.push((label.to_string(), x));
        }
        assert_eq!(found.len(), 7, "{found:?}");
        for (i, (label, x)) in found.iter().enumerate() {
            assert_eq!(label, &format!("{}", xs[i]));
            let centre = 80.0 + (i as f64 + 0.5) * 430.0 / 7.0;
            assert!((x - centre).abs() < 0.01, "{label} at {x}, centre {centre}");
        }
    }

    /// A metric spanning less than its resolution (seed 002's TE, 1.9e-14
    /// deg against 5.7e-8) is one colour with "constant" in the title.
    #[test]
    fn a_metric_below_its_resolution_is_drawn_constant() {
        let z = vec![
            vec![Some(1.0e-14), Some(2.9e-14)],
            vec![Some(0.0), Some(1.5e-14)],
        ];
        let svg = super::heatmap(
            "te",
            ["x", "y", "z"],
            &[1.0, 2.0],
            &[1.0, 2.0],
            &z,
            &[],
            5.73e-8,
            "deg",
        );
        assert!(svg.contains("te - constant (within 5.73e-8 deg)"), "{svg}");
        let fills: std::collections::BTreeSet<&str> =
            svg.split("fill=\"#").skip(1).map(|f| &f[..6]).collect();
        // One cell colour (plus the colour bar's 50 shades).
        let cells = svg
            .matches(&format!(
                "fill=\"#{}\"",
                super::colour(0.5).trim_start_matches('#')
            ))
            .count();
        assert!(cells >= 4, "{fills:?}");
    }
}
