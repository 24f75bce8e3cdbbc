//! The one chart module of every plot: an x-y frame on an SVG page with
//! 1-2-5 ticks and labels of as many decimals as the step needs, axis ranges
//! from the data (zero-based when the caller says the quantity cannot be
//! negative), units in the axis titles (the caller's text), and polylines
//! and dot clouds reduced to what the pixels can show, so a long run does
//! not give a megabyte file.
//!
//! Ticks: the step is the smallest of 1, 2 or 5 times a power of ten that
//! gives at most [`MAX_INTERVALS`] intervals over the range (Heckbert,
//! "Nice numbers for graph labels", Graphics Gems I, 1990, pp. 61-63, with
//! the loose labelling replaced by ticks inside the data range, so the axis
//! shows the data's own bounds).

use super::svg::{Svg, CHAR_W, FONT, P};
use crate::numfmt::Quantity;

#[cfg(test)]
mod tests;

/// Largest number of tick intervals across an axis.
pub const MAX_INTERVALS: f64 = 5.0;

/// Whether an axis' quantity can go below zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// Any sign (transmission error, roll, a signed force).
    Free,
    /// Never negative (frequency, dynamic factor, pressure, stiffness,
    /// time): the axis starts at zero.
    NonNegative,
}

/// The ticks of one axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Ticks {
    /// Tick positions, in the axis' unit, ascending.
    pub values: Vec<f64>,
    /// Distance between ticks, in the axis' unit: `mantissa` x 10^`exponent`.
    pub step: f64,
    /// 1, 2 or 5 (0 for a range without a span).
    pub mantissa: u8,
    /// Power of ten of the step.
    pub exponent: i32,
}

impl Ticks {
    /// The ticks of `range`: multiples of a 1-2-5 step inside it.
    pub fn of(range: [f64; 2]) -> Ticks {
        let [lo, hi] = range;
        let span = hi - lo;
        if !(span.is_finite() && span > 0.0) {
            return Ticks {
                values: if lo.is_finite() { vec![lo] } else { vec![] },
                step: 0.0,
                mantissa: 0,
                exponent: 0,
            };
        }
        let raw = span / MAX_INTERVALS;
        let mut exponent = raw.log10().floor() as i32;
        let mag = 10f64.powi(exponent);
        let mantissa = [1u8, 2, 5, 10]
            .into_iter()
            .find(|m| f64::from(*m) * mag >= raw * (1.0 - 1e-9))
            .unwrap_or(10);
        let mantissa = if mantissa == 10 {
            exponent += 1;
            1
        } else {
            mantissa
        };
        let step = f64::from(mantissa) * 10f64.powi(exponent);
        // Integer multiples of the step, so 0.1 + 0.2 drift never shows;
        // a tick within 1e-9 steps of an end still counts as inside.
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        let values = (first..=last).map(|k| k as f64 * step).collect();
        Ticks {
            values,
            step,
            mantissa,
            exponent,
        }
    }

    /// Ticks at the given `values` (a heatmap's cell centres), labelled with
    /// the decimals of their smallest spacing (the values of a sweep grid
    /// are multiples of its step, so the labels show them exactly).
    pub fn at(values: &[f64]) -> Ticks {
        let gap = values
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .filter(|d| *d > 0.0)
            .fold(f64::INFINITY, f64::min);
        if !gap.is_finite() {
            return Ticks {
                values: values.to_vec(),
                ..Ticks::of([f64::NAN, f64::NAN])
            };
        }
        // The decimals of the gap: 0.25 -> 2, 5 -> 0, 0.1 -> 1.
        let mut exponent = gap.log10().floor() as i32;
        while exponent > -12
            && ((gap / 10f64.powi(exponent)).round() * 10f64.powi(exponent) - gap).abs()
                > 1e-9 * gap
        {
            exponent -= 1;
        }
        Ticks {
            values: values.to_vec(),
            step: gap,
            mantissa: 1,
            exponent,
        }
    }

    /// The label of tick `v`: as many decimals as the step has, no more
    /// ("0" for zero); scientific notation for steps of 10^5 and above or
    /// below 10^-4.
    pub fn label(&self, v: f64) -> String {
        if self.mantissa == 0 {
            return short(v);
        }
        if v.abs() < 1e-9 * self.step {
            return "0".into();
        }
        let e = self.exponent;
        if !(-4..5).contains(&e) {
            let digits = ((v.abs().log10() + 1e-9).floor() as i32 - e).max(0) as usize;
            return format!("{v:.digits$e}");
        }
        let decimals = (-e).max(0) as usize;
        format!("{v:.decimals$}")
    }
}

/// A lone value with at most four significant decimals, trailing zeros cut.
fn short(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// The axis range of `values` (the non-finite ones left out): their
/// bounds, widened by `pad` of the span on each side, the lower end at zero
/// for a [`Bound::NonNegative`] quantity. A single value (or none) gets a
/// range of 10 % of its size either side (1 either side of zero).
pub fn range_of(values: impl IntoIterator<Item = f64>, bound: Bound, pad: f64) -> [f64; 2] {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if bound == Bound::NonNegative {
        lo = 0.0;
        hi = hi.max(0.0);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        (lo, hi) = (0.0, 0.0);
    }
    if hi - lo <= 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        let c = 0.5 * (lo + hi);
        let d = if c == 0.0 { 1.0 } else { 0.1 * c.abs() };
        lo = c - d;
        hi = c + d;
    } else {
        let span = hi - lo;
        lo -= pad * span;
        hi += pad * span;
    }
    if bound == Bound::NonNegative {
        lo = lo.max(0.0);
    }
    [lo, hi]
}

/// A series levelled to its resolution: when the values' range (max - min)
/// is below `resolution` (in the values' unit), what varies is noise of the
/// computation, so every value is set to their mean and the curve is drawn
/// flat instead of auto-scaled onto the noise. Returns the title note
/// ("constant (within 0.001 urad)") when it levelled, else `None`.
pub fn level_below(values: &mut [f64], q: Quantity, unit: &str) -> Option<String> {
    let finite = || values.iter().copied().filter(|v| v.is_finite());
    let (lo, hi) = finite().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !(hi - lo).is_finite() || q.resolves(hi - lo) {
        return None;
    }
    let n = finite().count() as f64;
    let mean = finite().sum::<f64>() / n;
    // The mean itself may be noise around zero: show it as the formatter would.
    let mean = if q.resolves(mean) { mean } else { 0.0 };
    for v in values.iter_mut().filter(|v| v.is_finite()) {
        *v = mean;
    }
    Some(format!("constant (within {} {unit})", q.show(q.resolution)))
}

/// A polyline reduced to the pixel: of every run of points that fall in one
/// pixel column (page x rounded down), the first, the lowest, the highest and
/// the last are kept, in their order, so every column's extremes (a peak,
/// a dip) survive and the drawn line looks the same.
pub fn decimate(points: &[P]) -> Vec<P> {
    let mut out: Vec<P> = Vec::with_capacity(points.len().min(4096));
    let mut i = 0;
    while i < points.len() {
        let col = points[i][0].floor();
        let mut j = i;
        let (mut lo, mut hi) = (i, i);
        while j + 1 < points.len() && points[j + 1][0].floor() == col {
            j += 1;
            if points[j][1] < points[lo][1] {
                lo = j;
            }
            if points[j][1] > points[hi][1] {
                hi = j;
            }
        }
        let mut keep = [i, lo, hi, j];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(points[k]);
                last = k;
            }
        }
        i = j + 1;
    }
    out
}

/// Dots reduced to one per pixel (page position rounded), first come first
/// kept: a dot a pixel from another one adds nothing visible.
pub fn distinct_pixels(points: &[P]) -> Vec<P> {
    let mut seen = std::collections::BTreeSet::new();
    points
        .iter()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .filter(|p| seen.insert((p[0].round() as i64, p[1].round() as i64)))
        .copied()
        .collect()
}

/// Data ranges mapped onto the plot area of a page (inside its margins).
#[derive(Debug, Clone)]
pub struct Chart {
    /// Page width and height, px.
    pub page: [f64; 2],
    /// Margins left, right, top, bottom, px.
    pub margin: [f64; 4],
    /// Data range along x, in the x axis' unit.
    pub x: [f64; 2],
    /// Data range along y, in the y axis' unit.
    pub y: [f64; 2],
    /// Grid lines across the plot area at the ticks (off for heatmaps,
    /// whose cells the grid would hide: short tick marks outside instead).
    pub grid: bool,
    /// Tick positions along x and y given by the caller (a heatmap's cell
    /// centres, so each tick names a cell), in the axes' units; `None`: the
    /// 1-2-5 ticks of the range.
    pub at_values: [Option<Vec<f64>>; 2],
}

/// A range widened when it is empty or not finite, so a flat or missing
/// curve still maps to the page.
fn usable(r: [f64; 2]) -> [f64; 2] {
    if (r[1] - r[0]).is_finite() && r[1] - r[0] > 0.0 {
        r
    } else {
        range_of([r[0], r[1]], Bound::Free, 0.0)
    }
}

impl Chart {
    /// A chart of the ranges `x` and `y` on a `page` with `margin`, with a grid.
    pub fn new(page: [f64; 2], margin: [f64; 4], x: [f64; 2], y: [f64; 2]) -> Chart {
        Chart {
            page,
            margin,
            x: usable(x),
            y: usable(y),
            grid: true,
            at_values: [None, None],
        }
    }

    /// The page point of data point (x, y).
    pub fn at(&self, x: f64, y: f64) -> P {
        let [w, h] = self.page;
        let [l, r, t, b] = self.margin;
        let u = (x - self.x[0]) / (self.x[1] - self.x[0]);
        let v = (y - self.y[0]) / (self.y[1] - self.y[0]);
        [l + u * (w - l - r), h - b - v * (h - t - b)]
    }

    /// Horizontal centre of the plot area, px.
    pub fn centre_x(&self) -> f64 {
        (self.page[0] - self.margin[1] + self.margin[0]) / 2.0
    }

    /// A data polyline drawn in CSS class `class`, reduced to the pixel.
    pub fn line(&self, svg: &mut Svg, data: impl IntoIterator<Item = (f64, f64)>, class: &str) {
        let pts: Vec<P> = data.into_iter().map(|(x, y)| self.at(x, y)).collect();
        if pts.len() > 1 {
            svg.path(&decimate(&pts), class, false);
        }
    }

    /// Data points drawn as dots of radius `r` px, one per pixel.
    pub fn dots(
        &self,
        svg: &mut Svg,
        data: impl IntoIterator<Item = (f64, f64)>,
        r: f64,
        class: &str,
    ) {
        let pts: Vec<P> = data.into_iter().map(|(x, y)| self.at(x, y)).collect();
        for p in distinct_pixels(&pts) {
            svg.dot(p, r, class);
        }
    }

    /// Grid (or tick marks), tick labels, outline and axis titles; the
    /// titles carry the unit (`"time, s"`).
    pub fn axes(&self, svg: &mut Svg, x_label: &str, y_label: &str) {
        let ticks = |k: usize, range: [f64; 2]| match &self.at_values[k] {
            Some(v) => Ticks::at(v),
            None => Ticks::of(range),
        };
        let (tx, ty) = (ticks(0, self.x), ticks(1, self.y));
        for &v in &tx.values {
            let (a, b) = (self.at(v, self.y[0]), self.at(v, self.y[1]));
            if self.grid {
                svg.line(a, b, "grid");
            } else {
                svg.line(a, [a[0], a[1] + 5.0], "dim");
            }
            svg.text([a[0], a[1] + 16.0], 0.0, &tx.label(v), None, "middle");
        }
        for &v in &ty.values {
            let (a, b) = (self.at(self.x[0], v), self.at(self.x[1], v));
            if self.grid {
                svg.line(a, b, "grid");
            } else {
                svg.line(a, [a[0] - 5.0, a[1]], "dim");
            }
            svg.text([a[0] - 7.0, a[1] + 4.0], 0.0, &ty.label(v), None, "end");
        }
        let corners = [
            self.at(self.x[0], self.y[0]),
            self.at(self.x[1], self.y[0]),
            self.at(self.x[1], self.y[1]),
            self.at(self.x[0], self.y[1]),
        ];
        svg.path(&corners, "dim", true);
        let bottom = self.page[1] - self.margin[3];
        svg.text(
            [self.centre_x(), bottom + 40.0],
            0.0,
            x_label,
            None,
            "middle",
        );
        let middle = 0.5 * (self.margin[2] + bottom);
        svg.text([18.0, middle], -90.0, y_label, None, "middle");
    }

    /// A vertical colour bar right of the plot area for values `range`
    /// (`colour` maps 0..1 to a CSS colour), with ticks and the unit on top.
    pub fn colour_bar(
        &self,
        svg: &mut Svg,
        range: [f64; 2],
        unit: &str,
        colour: impl Fn(f64) -> String,
    ) {
        let x0 = self.page[0] - self.margin[1] + 20.0;
        let (y0, y1) = (self.margin[2], self.page[1] - self.margin[3]);
        let n = 50;
        for i in 0..n {
            let (v0, v1) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            let (ya, yb) = (y1 - v0 * (y1 - y0), y1 - v1 * (y1 - y0));
            svg.filled(
                &[[x0, ya], [x0 + 16.0, ya], [x0 + 16.0, yb], [x0, yb]],
                &colour(0.5 * (v0 + v1)),
            );
        }
        let r = usable(range);
        let ticks = Ticks::of(r);
        let mut widest = 0;
        for &v in &ticks.values {
            let y = y1 - (v - r[0]) / (r[1] - r[0]) * (y1 - y0);
            svg.line([x0 + 16.0, y], [x0 + 20.0, y], "dim");
            let label = ticks.label(v);
            widest = widest.max(label.chars().count());
            svg.text([x0 + 23.0, y + 4.0], 0.0, &label, None, "start");
        }
        // The title runs up the bar's right side, beyond the widest tick
        // label (CHAR_W px a character), so no tick can run into it
        // however long either is; centred on the bar.
        let x = x0 + 23.0 + CHAR_W * widest as f64 + FONT + 3.0;
        svg.text([x, 0.5 * (y0 + y1)], -90.0, unit, None, "middle");
    }
}
