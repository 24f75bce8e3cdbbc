//! Ticks, ranges and decimation against values worked by hand from the
//! 1-2-5 rule (step = smallest 1, 2 or 5 x 10^k giving at most five
//! intervals) and from the plots' physical bounds.

use super::{decimate, distinct_pixels, range_of, Bound, Ticks};

fn labels(range: [f64; 2]) -> Vec<String> {
    let t = Ticks::of(range);
    t.values.iter().map(|&v| t.label(v)).collect()
}

#[test]
fn a_roll_of_179_988_deg_gets_ticks_every_50() {
    // span 180 / 5 = 36 -> 50.
    assert_eq!(labels([0.0, 179.988]), ["0", "50", "100", "150"]);
}

#[test]
fn a_range_3010_to_3020_gets_whole_numbers() {
    // span 10 / 5 = 2 -> 2.
    assert_eq!(
        labels([3010.0, 3020.0]),
        ["3010", "3012", "3014", "3016", "3018", "3020"]
    );
}

#[test]
fn decimals_follow_the_step() {
    // 0..0.7: 0.14 -> 0.2, one decimal; 49.1..50.3: 0.24 -> 0.5.
    assert_eq!(labels([0.0, 0.7]), ["0", "0.2", "0.4", "0.6"]);
    assert_eq!(labels([49.1, 50.3]), ["49.5", "50.0"]);
    // No label ever carries more decimals than its step.
    for l in labels([0.0, 1.0]).iter().chain(&labels([-0.0123, 0.0456])) {
        assert!(!l.ends_with("00"), "{l}");
    }
}

#[test]
fn negative_ranges_tick_through_zero() {
    // -0.65..2.3: 0.59 -> 1.
    assert_eq!(labels([-0.65, 2.3]), ["0", "1", "2"]);
    // -37.2..-3.1: 6.82 -> 10.
    assert_eq!(labels([-37.2, -3.1]), ["-30", "-20", "-10"]);
    // Symmetric about zero: the zero label is "0", never "-0".
    assert_eq!(labels([-1.0, 1.0]), ["-1.0", "-0.5", "0", "0.5", "1.0"]);
}

#[test]
fn tiny_and_huge_ranges_use_powers_of_ten() {
    // 0..3e-6: 6e-7 -> 1e-6, scientific below 1e-4.
    assert_eq!(labels([0.0, 3e-6]), ["0", "1e-6", "2e-6", "3e-6"]);
    // 0..2.4e9: 4.8e8 -> 5e8.
    assert_eq!(
        labels([0.0, 2.4e9]),
        ["0", "5e8", "1.0e9", "1.5e9", "2.0e9"]
    );
    // 0.001..0.004: 6e-4 -> 1e-3, fixed with three decimals.
    assert_eq!(labels([0.001, 0.004]), ["0.001", "0.002", "0.003", "0.004"]);
}

#[test]
fn a_single_value_gets_a_range_around_it_and_one_tick() {
    assert_eq!(range_of([3015.0], Bound::Free, 0.05), [2713.5, 3316.5]);
    assert_eq!(range_of([0.0, 0.0], Bound::Free, 0.05), [-1.0, 1.0]);
    assert_eq!(range_of([], Bound::NonNegative, 0.05), [0.0, 1.0]);
    let t = Ticks::of([7.25, 7.25]);
    assert_eq!(t.values, [7.25]);
    assert_eq!(t.label(7.25), "7.25");
}

#[test]
fn non_negative_quantities_start_at_zero() {
    // Mesh frequency 180..3600 Hz, dynamic factor 0.98..1.6: the axes start
    // at zero, never below it, padded 5 % above.
    let f = range_of([180.0, 1200.0, 3600.0], Bound::NonNegative, 0.05);
    assert_eq!(f, [0.0, 3780.0]);
    let k = range_of([0.98, 1.6, f64::NAN], Bound::NonNegative, 0.05);
    assert_eq!(k[0], 0.0);
    assert!((k[1] - 1.68).abs() < 1e-12);
    assert_eq!(labels(f)[0], "0");
    // A signed quantity is padded both ways.
    assert_eq!(range_of([-2.0, 2.0], Bound::Free, 0.25), [-3.0, 3.0]);
}

#[test]
fn decimation_keeps_each_pixel_columns_extremes() {
    // 10 000 samples of a sine over 100 pixel columns with one spike of
    // height 50 in column 37: 100 columns x at most 4 points survive, and
    // every column's min and max (so the spike) are among them.
    let n = 10_000;
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let x = i as f64 / n as f64 * 100.0;
            let spike = if i == 3_712 { 50.0 } else { 0.0 };
            [x, (x * 0.3).sin() * 10.0 + spike]
        })
        .collect();
    let out = decimate(&pts);
    assert!(out.len() <= 400, "{}", out.len());
    for col in 0..100 {
        let of = |v: &[[f64; 2]]| -> (f64, f64) {
            v.iter()
                .filter(|p| p[0].floor() == col as f64)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                    (a.min(p[1]), b.max(p[1]))
                })
        };
        assert_eq!(of(&pts), of(&out), "column {col}");
    }
    assert!(out.contains(&pts[3_712]));
    // The ends stay, and the order of the kept points is the input's.
    assert_eq!(out[0], pts[0]);
    assert_eq!(out[out.len() - 1], pts[n - 1]);
    assert!(out.windows(2).all(|w| w[0][0] <= w[1][0]));
}

#[test]
fn dots_in_one_pixel_are_drawn_once() {
    let pts = [
        [1.2, 1.1],
        [1.4, 0.9],
        [2.6, 1.0],
        [1.0, 1.0],
        [f64::NAN, 0.0],
    ];
    assert_eq!(distinct_pixels(&pts), [[1.2, 1.1], [2.6, 1.0]]);
}

/// A text of the SVG: baseline point, angle (deg), anchor, content.
fn texts(svg: &str) -> Vec<([f64; 2], f64, String, String)> {
    let attr = |t: &str, name: &str| -> String {
        let k = t.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
        t[k..k + t[k..].find('"').unwrap()].to_string()
    };
    svg.split("<text ")
        .skip(1)
        .map(|t| {
            let rot = attr(t, "transform");
            let angle: f64 = rot["rotate(".len()..]
                .split(' ')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            let content = t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()].to_string();
            (
                [attr(t, "x").parse().unwrap(), attr(t, "y").parse().unwrap()],
                angle,
                attr(t, "text-anchor"),
                content,
            )
        })
        .collect()
}

/// The page box of a text, by the SVG writer's estimate (CHAR_W px a
/// character, FONT px high, 3 px below the baseline), turned by its angle
/// (0 or -90 here).
fn page_box(at: [f64; 2], angle: f64, anchor: &str, n: usize) -> [[f64; 2]; 2] {
    use crate::drawing::svg::{CHAR_W, FONT};
    let w = CHAR_W * n as f64;
    let along = match anchor {
        "end" => [-w, 0.0],
        "middle" => [-0.5 * w, 0.5 * w],
        _ => [0.0, w],
    };
    if angle == 0.0 {
        [
            [at[0] + along[0], at[1] - FONT],
            [at[0] + along[1], at[1] + 3.0],
        ]
    } else {
        // Turned -90: the text runs upwards, its glyphs left of the baseline.
        assert_eq!(angle, -90.0);
        [
            [at[0] - FONT, at[1] - along[1]],
            [at[0] + 3.0, at[1] - along[0]],
        ]
    }
}

fn overlap(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> bool {
    a[0][0] < b[1][0] && b[0][0] < a[1][0] && a[0][1] < b[1][1] && b[0][1] < a[1][1]
}

/// The colour bar's title never touches a tick label, however long either
/// is: a long title (issue 28's "transmission_error (deg)") over ticks from
/// 0 to the top of the bar, and scientific labels of a tiny range.
#[test]
fn colour_bar_title_and_ticks_never_overlap() {
    use super::Chart;
    use crate::drawing::svg::Svg;
    for (range, unit) in [
        ([0.0, 1.0], "transmission_error (deg)"),
        ([1.0e-14, 2.9e-14], "MPa"),
        ([-3765.0, 12000.0], "contact_stress (MPa)"),
    ] {
        let chart = Chart::new(
            [640.0, 480.0],
            [80.0, 130.0, 40.0, 60.0],
            [0.0, 1.0],
            [0.0, 1.0],
        );
        let mut svg = Svg::new(640.0, 480.0);
        chart.colour_bar(&mut svg, range, unit, |_| "#000000".into());
        let page = svg.finish("t");
        let t = texts(&page);
        assert!(t.len() >= 3, "{page}");
        let boxes: Vec<_> = t
            .iter()
            .map(|(at, a, anchor, c)| (page_box(*at, *a, anchor, c.chars().count()), c))
            .collect();
        for (i, (a, ta)) in boxes.iter().enumerate() {
            assert!(a[1][0] <= 640.0, "{ta} leaves the page: {a:?}");
            for (b, tb) in &boxes[i + 1..] {
                assert!(!overlap(*a, *b), "{ta} {a:?} overlaps {tb} {b:?}");
            }
        }
    }
}

/// Given tick values (a heatmap's cell centres) are the ticks, labelled
/// with the decimals of their spacing: 30, 50 .. 150 whole; 0.25 steps
/// with two decimals.
#[test]
fn ticks_at_given_values_keep_them_and_their_decimals() {
    let t = super::Ticks::at(&[30.0, 50.0, 70.0, 150.0]);
    assert_eq!(t.values, [30.0, 50.0, 70.0, 150.0]);
    let l: Vec<String> = t.values.iter().map(|&v| t.label(v)).collect();
    assert_eq!(l, ["30", "50", "70", "150"]);
    let t = super::Ticks::at(&[0.25, 0.5, 0.75]);
    let l: Vec<String> = t.values.iter().map(|&v| t.label(v)).collect();
    assert_eq!(l, ["0.25", "0.50", "0.75"]);
}
