//! `bevelforge ltca FILE`: validates the options, rates the pair's `[load]`
//! by loaded tooth contact analysis (crate::ltca) and writes
//! OUT/NAME/ltca/{ltca.json, positions.csv, pressure.csv, pressure.svg,
//! pressure_peak_position.svg, transmission_error.svg}.

use crate::design::stated::{design_spec, Trust};
use crate::export::csv_text;
use crate::export::folder::write_folder;
use crate::ltca::report::{json, text, LtcaReport};
use crate::ltca::{LtcaSetup, Options};
use crate::model::pair_models;
use crate::spec::{PairSpec, SpecError};
use crate::Error;
use std::path::Path;

/// What the user asked for on the command line.
#[derive(Debug, Clone, Copy)]
pub struct LtcaRequest {
    /// Options (mounting in mm, rad).
    pub opts: Options,
}

/// Parses `--grid NXxNY` (e.g. `40x20`).
pub fn parse_grid(s: &str) -> Result<(usize, usize), Error> {
    let allowed = "ALONGxACROSS, 4 to 200 cells along the face and 4 to 100 across (e.g. 40x20)";
    let mut it = s.split(['x', 'X']);
    let (a, b) = (it.next(), it.next());
    if it.next().is_some() {
        return Err(Error::out_of_range("--grid", s, allowed));
    }
    match (
        a.and_then(|v| v.trim().parse::<usize>().ok()),
        b.and_then(|v| v.trim().parse::<usize>().ok()),
    ) {
        (Some(nx), Some(ny)) if (4..=200).contains(&nx) && (4..=100).contains(&ny) => Ok((nx, ny)),
        _ => Err(Error::out_of_range("--grid", s, allowed)),
    }
}

/// Most cells per tooth pair: the influence matrix of the pairs in contact
/// grows with their square (2500 cells: 50 MB per pair).
pub const MAX_CELLS: usize = 2500;

/// Most positions x cells^2 per pair one run may take: the default, 20
/// positions of 40x20 cells (12.8 million), takes about 0.3 s, so this is
/// some 10 s of work.
pub const MAX_WORK: f64 = 4.0e8;

fn validate(o: &Options) -> Result<(), Error> {
    if !(1..=720).contains(&o.positions) {
        return Err(Error::out_of_range(
            "--positions",
            o.positions.to_string(),
            "1 to 720",
        ));
    }
    let cells = o.cells_along * o.cells_across;
    if cells > MAX_CELLS {
        return Err(Error::out_of_range(
            "--grid",
            format!("{}x{} ({cells} cells)", o.cells_along, o.cells_across),
            &format!("at most {MAX_CELLS} cells per tooth pair"),
        ));
    }
    let work = o.positions as f64 * (cells as f64).powi(2);
    if work > MAX_WORK {
        return Err(Error::Spec(SpecError::OverBudget {
            driver: "--positions, --grid".into(),
            estimate: format!("{} positions x {cells}^2 cells^2 = {work:.3e}", o.positions),
            limit: format!("{MAX_WORK:e} positions x cells^2"),
            advice: "take fewer positions or a coarser grid".into(),
        }));
    }
    o.mounting.check_errors()?;
    Ok(())
}

/// The LTCA of `spec` under its `[load]` in memory: the files of
/// `NAME/ltca/` by name, and the summary to print. No file is touched.
pub fn ltca_outputs(
    spec: &PairSpec,
    trust: Trust,
    req: &LtcaRequest,
) -> Result<(crate::export::Files, String), Error> {
    validate(&req.opts)?;
    let rating = crate::stress::rate(spec, trust)?;
    let design = design_spec(spec, trust)?;
    let models = pair_models(&design, spec)?;
    let m = &rating.materials;
    let e_star = crate::stress::hertz::contact_modulus(
        m[0].elastic_modulus_mpa,
        m[0].poisson_ratio,
        m[1].elastic_modulus_mpa,
        m[1].poisson_ratio,
    );
    let setup = LtcaSetup::new(
        &design,
        &models,
        req.opts,
        rating.load.torque_gear_nm * 1000.0,
        e_star,
    );
    let positions = setup.cycle();
    let rep = LtcaReport::new(&setup, &rating, positions);
    let files = vec![
        ("ltca.json".to_string(), json(&rep).into_bytes()),
        (
            "positions.csv".to_string(),
            positions_csv(&rep).into_bytes(),
        ),
        ("pressure.csv".to_string(), pressure_csv(&rep).into_bytes()),
        (
            "pressure.svg".to_string(),
            crate::ltca::plot::pressure_svg(&rep, &models[0], &spec.name, None).into_bytes(),
        ),
        (
            "pressure_peak_position.svg".to_string(),
            crate::ltca::plot::pressure_svg(
                &rep,
                &models[0],
                &spec.name,
                Some(rep.summary.max_at_position),
            )
            .into_bytes(),
        ),
        (
            "transmission_error.svg".to_string(),
            crate::ltca::plot::te_svg(&rep, &spec.name).into_bytes(),
        ),
    ];
    Ok((files, text(&rep, &design)))
}

/// `bevelforge ltca`: rates the pair's `[load]` by LTCA and writes
/// `OUT/NAME/ltca/`; returns the summary to print.
pub fn ltca_job(
    spec: &PairSpec,
    trust: Trust,
    req: &LtcaRequest,
    out: &Path,
) -> Result<String, Error> {
    let (files, mut msg) = ltca_outputs(spec, trust, req)?;
    let written = write_folder(&out.join(&spec.name).join("ltca"), &files)?;
    for p in written {
        msg.push_str(&format!("wrote {}\n", p.display()));
    }
    Ok(msg)
}

/// One line per position and pair.
fn positions_csv(r: &LtcaReport) -> String {
    csv_text(
        "position,pinion_roll_rad,unloaded_te_rad,loaded_te_rad,pinion_tooth,force_n,load_share,max_pressure_mpa,max_at_t,max_at_distance_mm,max_line_load_n_mm",
        r.positions.iter().enumerate().flat_map(|(i, p)| {
            p.pairs.iter().map(move |q| {
                vec![
                    i.to_string(),
                    format!("{:.9}", p.pinion_roll_rad),
                    format!("{:.9e}", p.unloaded_te_rad),
                    format!("{:.9e}", p.loaded_te_rad),
                    (q.pinion_tooth + 1).to_string(),
                    format!("{:.4}", q.force_n),
                    format!("{:.6}", q.load_share),
                    format!("{:.3}", q.max_pressure_mpa),
                    format!("{:.4}", q.max_at_t),
                    format!("{:.4}", q.max_at_distance_mm),
                    format!("{:.4}", q.max_line_load_n_mm),
                ]
            })
        }),
    )
}

/// Every loaded cell.
fn pressure_csv(r: &LtcaReport) -> String {
    csv_text(
        "position,pinion_tooth,row,col,t,distance_mm,polar_rad,pressure_mpa",
        r.positions.iter().enumerate().flat_map(|(i, p)| {
            p.pairs.iter().flat_map(move |q| {
                q.cells.iter().map(move |c| {
                    vec![
                        i.to_string(),
                        (q.pinion_tooth + 1).to_string(),
                        c.row.to_string(),
                        c.col.to_string(),
                        format!("{:.5}", c.t),
                        format!("{:.5}", c.distance_mm),
                        format!("{:.8}", c.polar_rad),
                        format!("{:.3}", c.pressure_mpa),
                    ]
                })
            })
        }),
    )
}

#[cfg(test)]
mod tests {
    use super::parse_grid;

    #[test]
    fn grid_option_is_validated() {
        assert_eq!(parse_grid("40x20").unwrap(), (40, 20));
        for bad in ["40", "3x20", "40x0", "axb", "40x20x2", "500x20"] {
            let e = parse_grid(bad).unwrap_err().to_string();
            assert!(e.contains("--grid") && e.contains(bad), "{e}");
        }
    }
}
