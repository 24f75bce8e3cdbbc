//! Reader of CalculiX's ASCII result file (.frd; CalculiX GraphiX manual
//! 2.20, "Result Format"): the node block (`    2C`) and the nodal result
//! blocks (`  100CL` header, `-4` name, `-5` components, `-1` values,
//! `-3` end). Values are fixed-width (node I10 after the 3-character key,
//! then E12.5 fields, which may touch), so the line is cut by columns, not
//! split on blanks. Pure: text in, typed results out.

use super::FeError;
use std::collections::HashMap;

/// One nodal result block of one increment.
#[derive(Debug, Clone)]
pub struct ResultBlock {
    /// Block name: DISP, STRESS, CONTACT, ERROR, ...
    pub name: String,
    /// Step number ccx wrote in the header (1-based; ccx 2.20 writes the
    /// output counter there, so the blocks of a multi-step deck's later
    /// increments go on counting up).
    pub step: usize,
    /// Step time of the increment.
    pub time: f64,
    /// Component names (D1, SXX, CPRESS, ...).
    pub components: Vec<String>,
    /// Values per node (0-based mesh index), in component order.
    pub values: HashMap<usize, Vec<f64>>,
}

impl ResultBlock {
    /// Index of a component by name.
    pub fn component(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c == name)
    }
}

/// The parsed file.
#[derive(Debug, Clone, Default)]
pub struct Frd {
    /// Node coordinates as ccx wrote them (0-based index = node number - 1), mm.
    pub nodes: HashMap<usize, [f64; 3]>,
    /// Every result block in file order.
    pub blocks: Vec<ResultBlock>,
}

impl Frd {
    /// The last block named `name` of step `step` (the converged end of the
    /// step), if written.
    pub fn last(&self, name: &str, step: usize) -> Option<&ResultBlock> {
        self.blocks
            .iter()
            .rev()
            .find(|b| b.name == name && b.step == step)
    }

    /// Number of distinct steps with results.
    pub fn steps(&self) -> usize {
        self.blocks.iter().map(|b| b.step).max().unwrap_or(0)
    }
}

fn bad(line: usize, why: &str) -> FeError {
    FeError::Read {
        file: ".frd".into(),
        why: format!("line {}: {why}", line + 1),
    }
}

fn field(s: &str, from: usize, len: usize, line: usize) -> Result<f64, FeError> {
    let t = s
        .get(from..(from + len).min(s.len()))
        .ok_or_else(|| bad(line, "line too short"))?
        .trim();
    let v = t
        .parse::<f64>()
        .map_err(|_| bad(line, &format!("not a number: `{t}`")))?;
    // ccx writes NaN or Inf where its solution diverged: refuse it here,
    // so no result (and no ordering of results) is ever made of it.
    if !v.is_finite() {
        return Err(bad(
            line,
            &format!("`{t}` is not a finite number (the solver's solution diverged)"),
        ));
    }
    Ok(v)
}

fn node_number(s: &str, line: usize) -> Result<usize, FeError> {
    let t = s
        .get(3..13)
        .ok_or_else(|| bad(line, "line too short"))?
        .trim();
    let n: usize = t
        .parse()
        .map_err(|_| bad(line, &format!("not a node number: `{t}`")))?;
    if n == 0 {
        return Err(bad(line, "node number 0"));
    }
    Ok(n - 1)
}

/// Parses .frd text.
pub fn parse(text: &str) -> Result<Frd, FeError> {
    let lines: Vec<&str> = text.lines().collect();
    let mut frd = Frd::default();
    let mut i = 0;
    while i < lines.len() {
        let l = lines[i];
        if l.starts_with("    2C") {
            i += 1;
            while i < lines.len() && !lines[i].starts_with(" -3") {
                let s = lines[i];
                if s.starts_with(" -1") {
                    let n = node_number(s, i)?;
                    let p = [
                        field(s, 13, 12, i)?,
                        field(s, 25, 12, i)?,
                        field(s, 37, 12, i)?,
                    ];
                    frd.nodes.insert(n, p);
                }
                i += 1;
            }
        } else if l.starts_with("  100C") {
            // "  100CL  101 TIME NUMNOD TEXT ICTYPE NUMSTEP ANALYS": blank-
            // separated (the text is empty in ccx output), so the time is
            // the third item and the step number the sixth.
            let items: Vec<&str> = l.split_whitespace().collect();
            let time: f64 = items
                .get(2)
                .and_then(|t| t.parse().ok())
                .ok_or_else(|| bad(i, "result header without a time"))?;
            let step: usize = items
                .get(5)
                .and_then(|t| t.parse().ok())
                .ok_or_else(|| bad(i, "result header without a step"))?;
            i += 1;
            let head = lines.get(i).ok_or_else(|| bad(i, "truncated block"))?;
            if !head.starts_with(" -4") {
                return Err(bad(i, "result block without a -4 name line"));
            }
            let name = head
                .split_whitespace()
                .nth(1)
                .ok_or_else(|| bad(i, "unnamed block"))?
                .to_string();
            let mut block = ResultBlock {
                name,
                step,
                time,
                components: Vec::new(),
                values: HashMap::new(),
            };
            i += 1;
            while i < lines.len() && !lines[i].starts_with(" -3") {
                let s = lines[i];
                if s.starts_with(" -5") {
                    let c = s
                        .split_whitespace()
                        .nth(1)
                        .ok_or_else(|| bad(i, "unnamed component"))?;
                    // "ALL" is the magnitude pseudo-component, not written.
                    if c != "ALL" {
                        block.components.push(c.to_string());
                    }
                } else if s.starts_with(" -1") {
                    let n = node_number(s, i)?;
                    let k = block.components.len();
                    let mut v = Vec::with_capacity(k);
                    for c in 0..k {
                        v.push(field(s, 13 + 12 * c, 12, i)?);
                    }
                    block.values.insert(n, v);
                } else if s.starts_with(" -2") {
                    // Continuation lines (more than 6 components) carry on
                    // after the 3-character key and a blank node field.
                    return Err(bad(i, "continuation lines (-2) are not read"));
                }
                i += 1;
            }
            frd.blocks.push(block);
        }
        i += 1;
    }
    if frd.nodes.is_empty() {
        return Err(FeError::Read {
            file: ".frd".into(),
            why: "no node block".into(),
        });
    }
    Ok(frd)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand-written file in ccx 2.20's layout: two nodes, one DISP block
    /// whose fields touch (negative values without a blank between them).
    const SNIPPET: &str = "\
    1C
    2C                             2                                     1
 -1         1 0.00000E+00 0.00000E+00 0.00000E+00
 -1         2 1.00000E+01-2.50000E+00 3.00000E-01
 -3
    1PSTEP                         1           1           1
  100CL  101 1.000000000           2                     0    1           1
 -4  DISP        4    1
 -5  D1          1    2    1    0
 -5  D2          1    2    2    0
 -5  D3          1    2    3    0
 -5  ALL         1    2    0    0    1ALL
 -1         1 0.00000E+00-1.32549E-03-8.25260E-04
 -1         2-3.55261E-03-2.25046E-03 8.31886E-04
 -3
  100CL  101 1.000000000           2                     0    2           1
 -4  CONTACT     6    1
 -5  COPEN       1    4    1    1
 -5  CSLIP1      1    4    2    2
 -5  CSLIP2      1    4    3    3
 -5  CPRESS      1    4    1    2
 -5  CSHEAR1     1    4    2    3
 -5  CSHEAR2     1    4    3    1
 -1         2-1.00000E-04 0.00000E+00 0.00000E+00 1.23400E+03 0.00000E+00 0.00000E+00
 -3
 9999
";

    #[test]
    fn reads_touching_fixed_width_fields() {
        let f = parse(SNIPPET).unwrap();
        assert_eq!(f.nodes[&1], [10.0, -2.5, 0.3]);
        let d = f.last("DISP", 1).unwrap();
        assert_eq!(d.components, ["D1", "D2", "D3"]);
        assert_eq!(d.values[&0], [0.0, -1.32549e-3, -8.25260e-4]);
        assert_eq!(d.values[&1], [-3.55261e-3, -2.25046e-3, 8.31886e-4]);
        let c = f.last("CONTACT", 2).unwrap();
        assert_eq!(c.values[&1][c.component("CPRESS").unwrap()], 1234.0);
        assert_eq!(f.steps(), 2);
        assert!(f.last("DISP", 2).is_none());
    }

    #[test]
    fn refuses_garbage_with_the_line() {
        let bad = SNIPPET.replace("-1.32549E-03", "-1.3x549E-03");
        let e = parse(&bad).unwrap_err().to_string();
        assert!(e.contains("line 13") && e.contains("not a number"), "{e}");
    }

    /// A diverged solve (ccx writes `NaN` in the fixed-width field) is a
    /// clear error naming the line, not a value.
    #[test]
    fn refuses_nan_from_a_diverged_solve() {
        for v in ["         NaN", "        -nan", "         inf"] {
            let bad = SNIPPET.replace("-1.32549E-03", v);
            let e = parse(&bad).unwrap_err().to_string();
            assert!(e.contains("line 13") && e.contains("diverged"), "{v}: {e}");
        }
    }
}
