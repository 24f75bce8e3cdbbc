//! Reader of CalculiX's printed results (.dat; written by *NODE PRINT):
//! blocks headed `displacements (vx,vy,vz) for set REF and time  T` or
//! `forces (fx,fy,fz) for set REF and time  T`, then one line per node
//! `node v1 v2 v3`. Pure: text in, typed rows out.

use super::FeError;

/// One printed block.
#[derive(Debug, Clone)]
pub struct DatBlock {
    /// What was printed: `displacements`, `forces`, ...
    pub quantity: String,
    /// The node set, upper case as ccx prints it.
    pub set: String,
    /// Total time at the increment (step k of unit period ends at k).
    pub time: f64,
    /// (0-based node, values).
    pub rows: Vec<(usize, Vec<f64>)>,
}

impl DatBlock {
    /// The values of one node.
    pub fn node(&self, n: usize) -> Option<&[f64]> {
        self.rows
            .iter()
            .find(|(m, _)| *m == n)
            .map(|(_, v)| v.as_slice())
    }
}

/// Parses .dat text into its blocks, in file order.
pub fn parse(text: &str) -> Result<Vec<DatBlock>, FeError> {
    let mut out: Vec<DatBlock> = Vec::new();
    let bad = |i: usize, why: String| FeError::Read {
        file: ".dat".into(),
        why: format!("line {}: {why}", i + 1),
    };
    let mut current: Option<DatBlock> = None;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        if let Some(pos) = t.find(" for set ") {
            if let Some(b) = current.take() {
                out.push(b);
            }
            let quantity = t.split_whitespace().next().unwrap_or("").to_string();
            let rest = &t[pos + 9..];
            let set = rest.split_whitespace().next().unwrap_or("").to_string();
            let time = rest
                .rsplit_once("time")
                .and_then(|(_, v)| v.trim().parse::<f64>().ok())
                .ok_or_else(|| bad(i, format!("no time in `{t}`")))?;
            current = Some(DatBlock {
                quantity,
                set,
                time,
                rows: Vec::new(),
            });
        } else if let Some(b) = current.as_mut() {
            let mut it = t.split_whitespace();
            let first = it.next().unwrap_or("");
            match first.parse::<usize>() {
                Ok(n) if n > 0 => {
                    let vals: Result<Vec<f64>, _> = it.map(|v| v.parse::<f64>()).collect();
                    let vals = vals.map_err(|_| bad(i, format!("not numbers: `{t}`")))?;
                    // NaN or Inf: the solver's solution diverged.
                    if vals.iter().any(|v| !v.is_finite()) {
                        return Err(bad(
                            i,
                            format!("not finite numbers (the solver's solution diverged): `{t}`"),
                        ));
                    }
                    b.rows.push((n - 1, vals));
                }
                // Another kind of block (a header we do not read): close.
                _ => {
                    out.push(current.take().expect("open block"));
                }
            }
        }
    }
    if let Some(b) = current {
        out.push(b);
    }
    Ok(out)
}

/// The last block of `quantity` for `set` at the end of step `step`
/// (total time = step, each step of unit period).
pub fn at_step_end<'a>(
    blocks: &'a [DatBlock],
    quantity: &str,
    set: &str,
    step: usize,
) -> Option<&'a DatBlock> {
    blocks.iter().rev().find(|b| {
        b.quantity == quantity
            && b.set.eq_ignore_ascii_case(set)
            && (b.time - step as f64).abs() < 1e-6
    })
}

/// Every block of `quantity` for `set`, in file (time) order: a dynamic
/// step prints one per increment, at its total time.
pub fn series<'a>(blocks: &'a [DatBlock], quantity: &str, set: &str) -> Vec<&'a DatBlock> {
    blocks
        .iter()
        .filter(|b| b.quantity == quantity && b.set.eq_ignore_ascii_case(set))
        .collect()
}

/// ccx's statistics of one contact pair (*CONTACT PRINT with CF, User's
/// Manual 2.20 sec. 7.30): the sums of the contact forces it applies at
/// the slave surface's integration points, not an integral of the nodal
/// CPRESS field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactTotals {
    /// Total force on the slave surface, N (pair frame).
    pub force: [f64; 3],
    /// Its moment about the origin, N*mm.
    pub moment: [f64; 3],
    /// Area in contact, mm^2.
    pub area_mm2: f64,
    /// Normal force, N (negative: compression, ccx's sign).
    pub normal_force_n: f64,
    /// Size of the summed tangential (friction) force, N; 0 frictionless
    /// up to round-off.
    pub shear_force_n: f64,
}

/// The last `statistics for slave set ...` block of the .dat text, if any:
/// the six numbers after `total surface force ...` and the three after
/// `area, normal force (+ = tension) and shear force (size)`.
pub fn contact_totals(text: &str) -> Option<ContactTotals> {
    contact_totals_series(text).pop().map(|(_, c)| c)
}

/// Every `statistics for slave set ... and time T` block of the .dat text
/// with its total time T (a dynamic step prints one per increment).
pub fn contact_totals_series(text: &str) -> Vec<(f64, ContactTotals)> {
    let numbers = |l: &str| -> Option<Vec<f64>> {
        l.split_whitespace()
            // A NaN or Inf (a diverged solve) is not a number here: the
            // block is then missing and the reader says so.
            .map(|v| v.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect()
    };
    let mut out = Vec::new();
    let mut fm: Option<Vec<f64>> = None;
    let mut time = f64::NAN;
    let mut want = "";
    for line in text.lines() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        if t.starts_with("statistics for slave set") {
            fm = None;
            want = "";
            time = t
                .rsplit_once("time")
                .and_then(|(_, v)| v.trim().parse::<f64>().ok())
                .unwrap_or(f64::NAN);
        } else if t.starts_with("total surface force") {
            want = "force";
        } else if t.starts_with("area,") {
            want = "area";
        } else if let Some(v) = numbers(t) {
            match (want, v.len()) {
                ("force", 6) => fm = Some(v),
                ("area", 3) => {
                    if let Some(f) = &fm {
                        out.push((
                            time,
                            ContactTotals {
                                force: [f[0], f[1], f[2]],
                                moment: [f[3], f[4], f[5]],
                                area_mm2: v[0],
                                normal_force_n: v[1],
                                shear_force_n: v[2],
                            },
                        ));
                    }
                }
                _ => {}
            }
            want = "";
        } else {
            want = "";
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ccx 2.20's *CONTACT PRINT CF block (from a Gleason 20:40 run),
    /// after a printed node block that it must not disturb.
    #[test]
    fn reads_contact_statistics() {
        let text = " forces (fx,fy,fz) for set REFS and time  0.1000000E+01

     17539  6.038830E+02  1.964560E+03 -3.907878E+02

 statistics for slave set PFLANK, master set GFLANK and time  0.1000000E+01

   total surface force (fx,fy,fz) and moment about the origin (mx,my,mz)

   -6.038830E+02 -1.964560E+03  3.907878E+02  9.999408E+04 -4.068271E+04 -4.999996E+04

   center of gravity and mean normal

    2.620728E+01  2.042386E+00  5.075043E+01  2.886544E-01  9.390339E-01 -1.867946E-01

   moment about the center of gravity(mx,my,mz)

   -5.063059E+02  2.061020E+02  2.524525E+02

   area,  normal force (+ = tension) and shear force (size)

    3.421231E+00 -2.092099E+03  1.408612E-02
";
        let c = contact_totals(text).unwrap();
        assert_eq!(c.force, [-6.038830e2, -1.964560e3, 3.907878e2]);
        assert_eq!(c.moment[2], -4.999996e4);
        assert_eq!((c.area_mm2, c.normal_force_n), (3.421231, -2.092099e3));
        assert_eq!(c.shear_force_n, 1.408612e-2);
        assert_eq!(parse(text).unwrap()[0].rows.len(), 1);
        assert_eq!(contact_totals_series(text)[0].0, 1.0);
        assert!(contact_totals(SNIPPET).is_none());
    }

    /// ccx 2.20's layout, from a two-step run of a rigid body's nodes.
    const SNIPPET: &str = "
 displacements (vx,vy,vz) for set REF and time  0.1000000E+01

       684  4.163954E-15 -9.604161E-01  3.069039E-11
       685  1.904527E-13 -9.024318E-13 -2.857713E-02

 forces (fx,fy,fz) for set REF and time  0.1000000E+01

       684  1.304188E+01 -5.000000E+01  1.124795E-14
       685 -9.116319E-14  1.008068E-13  1.548456E+02

 displacements (vx,vy,vz) for set REF and time  0.2000000E+01

       684  1.0E+00 -2.0E+00  3.0E+00
       685  0.0E+00  0.0E+00 -5.0E-02
";

    /// A diverged solve prints NaN: a clear error naming the line.
    #[test]
    fn refuses_nan_from_a_diverged_solve() {
        let bad = SNIPPET.replace("-9.604161E-01", "NaN");
        let e = parse(&bad).unwrap_err().to_string();
        assert!(e.contains("line 4") && e.contains("diverged"), "{e}");
    }

    #[test]
    fn reads_blocks_by_step_end() {
        let b = parse(SNIPPET).unwrap();
        assert_eq!(b.len(), 3);
        let d1 = at_step_end(&b, "displacements", "REF", 1).unwrap();
        assert_eq!(d1.node(683).unwrap()[1], -9.604161e-1);
        let f1 = at_step_end(&b, "forces", "ref", 1).unwrap();
        assert_eq!(f1.node(684).unwrap()[2], 1.548456e2);
        let d2 = at_step_end(&b, "displacements", "REF", 2).unwrap();
        assert_eq!(d2.node(684).unwrap(), [0.0, 0.0, -5.0e-2]);
        assert!(at_step_end(&b, "forces", "REF", 2).is_none());
    }
}
