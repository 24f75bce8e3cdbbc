//! A small SVG writer for engineering drawings: lines, polygons, text and
//! dimensions (linear, aligned and angular) with arrowheads. Coordinates are
//! screen pixels (y down); numbers are written with fixed decimals so the
//! same drawing always gives the same text.
//!
//! The writer remembers every segment it draws and the box of every text,
//! so the labels of angular dimensions, placed when the page is finished,
//! go where they cross no line, arc or other text.

use std::fmt::Write;

/// A point on the page, px.
pub type P = [f64; 2];

/// An SVG document being written.
pub struct Svg {
    body: String,
    width: f64,
    height: f64,
    /// Every straight piece drawn (arcs as chords), px.
    segments: Vec<[P; 2]>,
    /// Boxes (min corner, max corner) of the texts written, px.
    boxes: Vec<[P; 2]>,
    /// Angle labels waiting for a clear place: arc centre, radius, start
    /// and end angles (rad, y down), text, id.
    pending: Vec<(P, f64, [f64; 2], String, String)>,
}

/// Where an angle label goes (see `Svg::place`).
struct Placed {
    /// The arc's middle point, px.
    from: P,
    /// The point the text box touches, px.
    to: P,
    /// The text's baseline point, px.
    at: P,
    anchor: &'static str,
    clear: bool,
}

/// Font size of the page, px (the `font-size` of [`Svg::finish`]).
pub const FONT: f64 = 11.0;
/// Width of a character of the sans-serif font at [`FONT`], an upper
/// estimate (the average is about 0.55 em), px.
pub const CHAR_W: f64 = 6.5;

/// Box of an unrotated text of `n` characters with its baseline at `at`, anchored `anchor`.
fn text_box(at: P, n: usize, anchor: &str) -> [P; 2] {
    let w = CHAR_W * n as f64;
    let x0 = match anchor {
        "end" => at[0] - w,
        "middle" => at[0] - 0.5 * w,
        _ => at[0],
    };
    // The white halo (stroke 3 px) and descenders: 2 px below the baseline.
    [[x0 - 1.5, at[1] - FONT], [x0 + w + 1.5, at[1] + 3.0]]
}

/// Whether segment a-b meets box `bx` (Liang-Barsky clipping).
fn segment_meets_box(a: P, b: P, bx: [P; 2]) -> bool {
    let d = sub(b, a);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for k in 0..2 {
        for (p, q) in [(-d[k], a[k] - bx[0][k]), (d[k], bx[1][k] - a[k])] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
    }
    t0 <= t1
}

fn boxes_meet(a: [P; 2], b: [P; 2]) -> bool {
    a[0][0] <= b[1][0] && b[0][0] <= a[1][0] && a[0][1] <= b[1][1] && b[0][1] <= a[1][1]
}

/// How a dimension's text is tagged, so tests and tools can find it.
pub struct Label<'a> {
    /// Machine-readable name (`data-dim` attribute), e.g. `outside_diameter`.
    pub id: &'a str,
    /// The text shown, with its unit.
    pub text: String,
}

fn f(v: f64) -> String {
    // Fixed decimals; "-0.00" would make equal drawings differ in text.
    let s = format!("{v:.2}");
    if s == "-0.00" {
        "0.00".into()
    } else {
        s
    }
}

fn pts(points: &[P]) -> String {
    points
        .iter()
        .map(|p| format!("{},{}", f(p[0]), f(p[1])))
        .collect::<Vec<_>>()
        .join(" ")
}

fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1]]
}

fn add(a: P, b: P, k: f64) -> P {
    [a[0] + k * b[0], a[1] + k * b[1]]
}

fn unit(v: P) -> P {
    let n = v[0].hypot(v[1]);
    if n > 0.0 {
        [v[0] / n, v[1] / n]
    } else {
        [1.0, 0.0]
    }
}

/// Text angle along direction `d`, turned so that it reads left to right or upward, deg.
fn reading_angle(d: P) -> f64 {
    let mut a = d[1].atan2(d[0]).to_degrees();
    if a > 90.0 + 1e-9 {
        a -= 180.0;
    } else if a <= -90.0 - 1e-9 {
        a += 180.0;
    }
    a
}

impl Svg {
    /// A page of `width` x `height` px.
    pub fn new(width: f64, height: f64) -> Self {
        Svg {
            body: String::new(),
            width,
            height,
            segments: vec![],
            boxes: vec![],
            pending: vec![],
        }
    }

    /// A polyline (closed when `closed`) of CSS class `class`.
    pub fn path(&mut self, points: &[P], class: &str, closed: bool) {
        self.segments
            .extend(points.windows(2).map(|w| [w[0], w[1]]));
        if closed && points.len() > 2 {
            self.segments.push([points[points.len() - 1], points[0]]);
        }
        let tag = if closed { "polygon" } else { "polyline" };
        let _ = writeln!(
            self.body,
            "<{tag} class=\"{class}\" points=\"{}\"/>",
            pts(points)
        );
    }

    /// A closed polygon filled with colour `fill` (e.g. `#ff8800`), no stroke
    /// (heatmap cells).
    pub fn filled(&mut self, points: &[P], fill: &str) {
        let _ = writeln!(
            self.body,
            "<polygon fill=\"{fill}\" stroke=\"none\" points=\"{}\"/>",
            pts(points)
        );
    }

    /// A closed polygon filled with `color` (`#rrggbb`), no stroke (plot cells).
    pub fn fill(&mut self, points: &[P], color: &str) {
        let _ = writeln!(
            self.body,
            "<polygon fill=\"{color}\" stroke=\"none\" points=\"{}\"/>",
            pts(points)
        );
    }

    /// A filled circle of radius `r` px, CSS class `class`.
    pub fn dot(&mut self, at: P, r: f64, class: &str) {
        let _ = writeln!(
            self.body,
            "<circle class=\"{class}\" cx=\"{}\" cy=\"{}\" r=\"{}\"/>",
            f(at[0]),
            f(at[1]),
            f(r)
        );
    }

    /// A straight line of CSS class `class`.
    pub fn line(&mut self, a: P, b: P, class: &str) {
        self.path(&[a, b], class, false);
    }

    /// Text at `at`, rotated by `angle_deg`, centred; `id` tags a dimension value.
    pub fn text(&mut self, at: P, angle_deg: f64, text: &str, id: Option<&str>, anchor: &str) {
        let bx = text_box(at, text.chars().count(), anchor);
        if angle_deg.abs() < 1e-9 {
            self.boxes.push(bx);
        } else {
            // A turned text: its box's edges, turned about `at`, as segments.
            let (s, c) = angle_deg.to_radians().sin_cos();
            let turn = |p: P| {
                let d = sub(p, at);
                [at[0] + c * d[0] - s * d[1], at[1] + s * d[0] + c * d[1]]
            };
            let k = [
                turn(bx[0]),
                turn([bx[1][0], bx[0][1]]),
                turn(bx[1]),
                turn([bx[0][0], bx[1][1]]),
            ];
            for i in 0..4 {
                self.segments.push([k[i], k[(i + 1) % 4]]);
            }
        }
        let tag = id.map_or(String::new(), |i| format!(" data-dim=\"{i}\""));
        let _ = writeln!(
            self.body,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"{anchor}\" transform=\"rotate({} {} {})\"{tag}>{}</text>",
            f(at[0]),
            f(at[1]),
            f(angle_deg),
            f(at[0]),
            f(at[1]),
            escape(text)
        );
    }

    /// A dimension between `a` and `b` measured along `dir` (unit, page
    /// coordinates), its line drawn `offset` px beside them along `normal`;
    /// extension lines run from the points to the dimension line.
    pub fn dimension(&mut self, a: P, b: P, dir: P, normal: P, offset: f64, label: Label) {
        let dir = unit(dir);
        let normal = unit(normal);
        // Feet of a and b on the dimension line.
        let fa = add(a, normal, offset);
        let fb = add(fa, dir, dot(sub(b, fa), dir));
        for (p, foot) in [(a, fa), (b, fb)] {
            let v = sub(foot, p);
            if v[0].hypot(v[1]) > 3.0 {
                let v = unit(v);
                self.line(add(p, v, 2.0), add(foot, v, 4.0), "ext");
            }
        }
        self.segments.push([fa, fb]);
        let _ = writeln!(
            self.body,
            "<polyline class=\"dim\" points=\"{}\" marker-start=\"url(#arrow)\" marker-end=\"url(#arrow)\"/>",
            pts(&[fa, fb])
        );
        // The text sits on the dimension line's outer side: glyphs rise from
        // the baseline along `up`, so a baseline on the inner side moves out
        // by the font height.
        let angle = reading_angle(dir);
        let up = [angle.to_radians().sin(), -angle.to_radians().cos()];
        let outward = [normal[0] * offset.signum(), normal[1] * offset.signum()];
        let mid = add(fa, sub(fb, fa), 0.5);
        let at = if dot(up, outward) >= 0.0 {
            add(mid, up, 3.0)
        } else {
            add(mid, up, -12.0)
        };
        self.text(at, angle, &label.text, Some(label.id), "middle");
    }

    /// An angular dimension: an arc of radius `r` px about `c` from page
    /// angle `a0` to `a1` (rad, y down), text beyond its middle.
    pub fn angle(&mut self, c: P, r: f64, a0: f64, a1: f64, label: Label) {
        let at = |a: f64| [c[0] + r * a.cos(), c[1] + r * a.sin()];
        let (p0, p1) = (at(a0), at(a1));
        let large = if (a1 - a0).abs() > std::f64::consts::PI {
            1
        } else {
            0
        };
        let sweep = if a1 > a0 { 1 } else { 0 };
        let _ = writeln!(
            self.body,
            "<path class=\"dim\" d=\"M{},{} A{},{} 0 {large} {sweep} {},{}\" marker-start=\"url(#arrow)\" marker-end=\"url(#arrow)\"/>",
            f(p0[0]),
            f(p0[1]),
            f(r),
            f(r),
            f(p1[0]),
            f(p1[1])
        );
        // The arc as chords, for the labels placed later to keep clear of.
        let n = 24;
        let chords: Vec<P> = (0..=n)
            .map(|i| at(a0 + (a1 - a0) * i as f64 / n as f64))
            .collect();
        self.segments
            .extend(chords.windows(2).map(|w| [w[0], w[1]]));
        self.pending
            .push((c, r, [a0, a1], label.text, label.id.to_string()));
    }

    /// The place of an angle label: the nearest clear box around the
    /// arc's middle point. Candidates lie on rings of 6 px steps (out to
    /// 360 px) about that point, in 24 directions tried from the arc's
    /// outward bisector round both ways; each box touches its candidate
    /// point with the side facing the arc. The first box that crosses
    /// nothing drawn and stays on the page wins, else the one crossing the
    /// fewest. Returns the arc's middle point, the candidate point, the
    /// baseline point, the anchor and whether the box is clear.
    fn place(&self, c: P, r: f64, arc: [f64; 2], n: usize) -> Placed {
        let am = 0.5 * (arc[0] + arc[1]);
        let m = [c[0] + r * am.cos(), c[1] + r * am.sin()];
        let mut best: Option<(usize, Placed)> = None;
        for step in 0..61 {
            let rho = 8.0 + 6.0 * step as f64;
            for k in 0..24 {
                // 0, +15, -15, +30, ... deg from the bisector.
                let turn = (k + 1) / 2 * if k % 2 == 1 { 1 } else { -1 };
                let a = am + (turn as f64 * 15.0).to_radians();
                let (u, v) = (a.cos(), a.sin());
                let q = [m[0] + rho * u, m[1] + rho * v];
                let anchor = if u > 0.3 {
                    "start"
                } else if u < -0.3 {
                    "end"
                } else {
                    "middle"
                };
                let at = if v > 0.0 {
                    [q[0], q[1] + FONT]
                } else {
                    [q[0], q[1] - 3.0]
                };
                let hits = self.hits(text_box(at, n, anchor));
                let placed = Placed {
                    from: m,
                    to: q,
                    at,
                    anchor,
                    clear: hits == 0,
                };
                if hits == 0 {
                    return placed;
                }
                if best.as_ref().is_none_or(|b| hits < b.0) {
                    best = Some((hits, placed));
                }
            }
        }
        best.map(|b| b.1).unwrap_or(Placed {
            from: m,
            to: m,
            at: m,
            anchor: "start",
            clear: false,
        })
    }

    /// How many drawn segments and texts box `bx` meets, plus one when it
    /// leaves the page.
    fn hits(&self, bx: [P; 2]) -> usize {
        let off_page =
            bx[0][0] < 0.0 || bx[0][1] < 0.0 || bx[1][0] > self.width || bx[1][1] > self.height;
        usize::from(off_page)
            + self
                .segments
                .iter()
                .filter(|s| segment_meets_box(s[0], s[1], bx))
                .count()
            + self.boxes.iter().filter(|b| boxes_meet(**b, bx)).count()
    }

    /// Places the pending angle labels, each clear of everything drawn
    /// and of the labels placed before it; the number that found no clear place.
    fn place_labels(&mut self) -> usize {
        let mut blocked = 0;
        for (c, r, arc, text, id) in std::mem::take(&mut self.pending) {
            let p = self.place(c, r, arc, text.chars().count());
            if !p.clear {
                blocked += 1;
            }
            // A label away from its arc gets a leader from the arc's middle.
            if sub(p.to, p.from)[0].hypot(sub(p.to, p.from)[1]) > 12.0 {
                self.line(p.from, p.to, "ext");
            }
            self.text(p.at, 0.0, &text, Some(&id), p.anchor);
        }
        blocked
    }

    /// The finished document and the number of angle labels that found no
    /// place clear of the lines, arcs and texts.
    pub fn finish_counted(mut self, title: &str) -> (String, usize) {
        let blocked = self.place_labels();
        (self.finish_placed(title), blocked)
    }

    /// The finished document.
    pub fn finish(self, title: &str) -> String {
        self.finish_counted(title).0
    }

    fn finish_placed(self, title: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
        let _ = writeln!(
            s,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"11\">",
            w = f(self.width),
            h = f(self.height)
        );
        let _ = writeln!(s, "<title>{}</title>", escape(title));
        s.push_str(
            "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M0,1 L10,5 L0,9 z\" fill=\"#000\"/></marker></defs>\n",
        );
        s.push_str(
            "<style>.outline{fill:#dde6ef;stroke:#000;stroke-width:1.2}.tooth{fill:#c4d3e3;stroke:#000;stroke-width:1.2}.center{fill:none;stroke:#000;stroke-width:0.5;stroke-dasharray:14 3 2 3}.thin{fill:none;stroke:#555;stroke-width:0.5;stroke-dasharray:5 3}.dim{fill:none;stroke:#000;stroke-width:0.6}.ext{fill:none;stroke:#000;stroke-width:0.4}.curve{fill:none;stroke:#1f5fa8;stroke-width:1.4}.grid{fill:none;stroke:#ccc;stroke-width:0.5}.mark{fill:#c0392b;stroke:none}text{fill:#000;paint-order:stroke;stroke:#fff;stroke-width:3px;stroke-linejoin:round}</style>\n",
        );
        let _ = writeln!(
            s,
            "<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#fff\"/>",
            f(self.width),
            f(self.height)
        );
        s.push_str(&self.body);
        s.push_str("</svg>\n");
        s
    }
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::{segment_meets_box, Label, Svg};

    #[test]
    fn segments_and_boxes_meet_as_drawn_by_hand() {
        let bx = [[0.0, 0.0], [10.0, 5.0]];
        assert!(segment_meets_box([-5.0, 2.0], [15.0, 2.0], bx)); // through
        assert!(segment_meets_box([2.0, 2.0], [3.0, 3.0], bx)); // inside
        assert!(!segment_meets_box([-5.0, 6.0], [15.0, 6.0], bx)); // below
        assert!(!segment_meets_box([11.0, -1.0], [20.0, 8.0], bx)); // right
        assert!(segment_meets_box([-1.0, 4.0], [4.0, -1.0], bx)); // corner cut
    }

    #[test]
    fn an_angle_label_next_to_a_crossing_line_moves_clear() {
        // An arc of radius 100 px about (200, 300) from -60 deg to 0 (page
        // y down: upper right), and a vertical line at x = 300 that the
        // label's first place (8 px out from the arc's middle at (286.6,
        // 250), running right) would cross: the label's box ends up clear
        // of the line and of the arc.
        let mut svg = Svg::new(800.0, 600.0);
        svg.line([300.0, 0.0], [300.0, 600.0], "thin");
        let text = "pitch angle 30.0000 deg";
        svg.angle(
            [200.0, 300.0],
            100.0,
            -std::f64::consts::FRAC_PI_3,
            0.0,
            Label {
                id: "a",
                text: text.into(),
            },
        );
        let (out, blocked) = svg.finish_counted("t");
        assert_eq!(blocked, 0);
        let line = out.lines().find(|l| l.contains("data-dim=\"a\"")).unwrap();
        let num = |key: &str| -> f64 {
            let s = &line[line.find(key).unwrap() + key.len()..];
            s[..s.find('"').unwrap()].parse().unwrap()
        };
        let (x, y) = (num(" x=\""), num(" y=\""));
        let w = 6.5 * text.chars().count() as f64;
        let x0 = if line.contains("anchor=\"start\"") {
            x
        } else if line.contains("anchor=\"end\"") {
            x - w
        } else {
            x - w / 2.0
        };
        let (y0, y1) = (y - 11.0, y + 3.0);
        // Clear of the line: wholly on one side of x = 300.
        assert!(x0 > 300.0 || x0 + w < 300.0, "x {x0}..{}", x0 + w);
        // Clear of the arc: no point of it (1000 samples) inside the box.
        for i in 0..=1000 {
            let a = -std::f64::consts::FRAC_PI_3 * (1.0 - i as f64 / 1000.0);
            let p = [200.0 + 100.0 * a.cos(), 300.0 + 100.0 * a.sin()];
            assert!(
                !(p[0] > x0 && p[0] < x0 + w && p[1] > y0 && p[1] < y1),
                "{p:?}"
            );
        }
    }
}
