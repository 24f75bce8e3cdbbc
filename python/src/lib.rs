//! `bevelforge._native`: the Rust side of the Python package.
//!
//! A thin layer over the bevelforge library: every function here calls the
//! same library function the command line calls and hands back its result
//! as Python text, bytes or numbers. Keyword handling, numpy arrays and the
//! `InputError` class live in the Python layer (`python/bevelforge/`), so
//! this file holds no gear logic at all.
//!
//! Long work (building solids, tessellating, rating, batches) runs with the
//! interpreter released (`Python::detach`), so other Python threads go on.

use bevelforge::design::stated::Trust;
use bevelforge::jobs::generate::{self, PairResult};
use bevelforge::spec::{PairSpec, SpecError};
use bevelforge::Error;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::path::PathBuf;

/// The `InputError(key, value, allowed, message)` of the Python layer, or a
/// plain `ValueError` if that module cannot be imported (it always can in an
/// installed package).
fn input_error(py: Python<'_>, key: &str, value: &str, allowed: &str, message: &str) -> PyErr {
    let made = py
        .import("bevelforge._errors")
        .and_then(|m| m.getattr("InputError"))
        .and_then(|cls| cls.call1((key, value, allowed, message)));
    match made {
        Ok(obj) => PyErr::from_value(obj),
        Err(_) => PyValueError::new_err(message.to_string()),
    }
}

/// The key, value and allowed range of a spec error, where it names them.
fn spec_fields(e: &SpecError) -> (String, String, String) {
    match e {
        SpecError::OutOfRange {
            key,
            value,
            allowed,
        } => (key.clone(), value.clone(), allowed.clone()),
        SpecError::WrongType {
            key,
            expected,
            found,
        } => (key.clone(), found.clone(), expected.to_string()),
        SpecError::UnknownKey { key, suggestion } => (
            key.clone(),
            String::new(),
            suggestion
                .as_ref()
                .map(|s| format!("a known key, such as `{s}`"))
                .unwrap_or_else(|| "a known key (bevelforge.keys())".into()),
        ),
        SpecError::Missing { key } => (key.clone(), String::new(), "a value".into()),
        // A refused combination: the first key it names.
        SpecError::Inconsistent { keys, message } => {
            let first = keys.split(',').next().unwrap_or_default().trim();
            (first.to_string(), String::new(), message.clone())
        }
        _ => (String::new(), String::new(), String::new()),
    }
}

/// Maps a library error to Python: bad input (the CLI's exit code 2) becomes
/// `InputError` with the CLI's text; an internal failure `RuntimeError`.
fn to_py(py: Python<'_>, e: Error) -> PyErr {
    let message = e.to_string();
    if e.exit_code() == 2 {
        let (key, value, allowed) = match &e {
            Error::Spec(s) => spec_fields(s),
            _ => (String::new(), String::new(), String::new()),
        };
        input_error(py, &key, &value, &allowed, &message)
    } else {
        PyRuntimeError::new_err(message)
    }
}

fn trust(stated: bool) -> Trust {
    if stated {
        Trust::Stated
    } else {
        Trust::Primary
    }
}

/// Parses a parameter file's text (TOML) into a spec.
fn parse(py: Python<'_>, text: &str) -> PyResult<PairSpec> {
    bevelforge::spec::parse_toml(text).map_err(|e| to_py(py, e.into()))
}

/// A keyword value that neither JSON nor TOML can hold (None inside a list,
/// a mixed array, ...), refused as bad input.
fn value_error(py: Python<'_>, e: impl std::fmt::Display) -> PyErr {
    let allowed = "numbers, strings, booleans, lists and tables";
    input_error(py, "", "", allowed, &e.to_string())
}

/// The nested dictionary of the Python layer (as JSON) written as TOML text,
/// so that it goes through exactly the parser a parameter file does.
#[pyfunction]
fn toml_from_json(py: Python<'_>, json: &str) -> PyResult<String> {
    let value: toml::Value = serde_json::from_str(json).map_err(|e| value_error(py, e))?;
    toml::to_string(&value).map_err(|e| value_error(py, e))
}

/// `text` (a parameter file) with the tables of `json` merged in, key by
/// key (a later value replaces an earlier one; tables merge), as TOML text.
#[pyfunction]
fn merge_toml(py: Python<'_>, text: &str, json: &str) -> PyResult<String> {
    // The file's own checks first, so a bad file is refused as the CLI refuses it.
    parse(py, text)?;
    let mut base: toml::Table = text
        .parse()
        .expect("a parsed parameter file is a TOML table");
    let extra: toml::Value = serde_json::from_str(json).map_err(|e| value_error(py, e))?;
    if let toml::Value::Table(extra) = extra {
        merge(&mut base, extra);
    }
    toml::to_string(&base).map_err(|e| value_error(py, e))
}

fn merge(base: &mut toml::Table, extra: toml::Table) {
    for (k, v) in extra {
        match (base.get_mut(&k), v) {
            (Some(toml::Value::Table(b)), toml::Value::Table(e)) => merge(b, e),
            (_, v) => {
                base.insert(k, v);
            }
        }
    }
}

/// Every parameter-file key with unit, default and allowed range, as JSON
/// (what `bevelforge keys --json` prints).
#[pyfunction]
fn keys_json() -> String {
    serde_json::to_string(bevelforge::spec::known_keys()).expect("the key table serialises")
}

/// The library's version.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// Every derived number of a parameter file, as `bevelforge explain --json`
/// prints it.
#[pyfunction]
#[pyo3(signature = (text, trust_stated = false))]
fn explain_json(py: Python<'_>, text: &str, trust_stated: bool) -> PyResult<String> {
    let spec = parse(py, text)?;
    let design = bevelforge::design::stated::design_spec(&spec, trust(trust_stated))
        .map_err(|e| to_py(py, e.into()))?;
    let numbers = bevelforge::design::explain::pair_numbers(&design);
    Ok(explain_text(&numbers))
}

fn explain_text(numbers: &bevelforge::design::explain::PairNumbers) -> String {
    let mut s = serde_json::to_string_pretty(numbers).expect("numbers serialise");
    s.push('\n');
    s
}

/// The stress rating of a parameter file (`bevelforge stress --json`).
#[pyfunction]
#[pyo3(signature = (text, trust_stated = false))]
fn stress_json(py: Python<'_>, text: &str, trust_stated: bool) -> PyResult<String> {
    let spec = parse(py, text)?;
    let t = trust(trust_stated);
    let rated = py.detach(|| bevelforge::stress::rate(&spec, t));
    let r = rated.map_err(|e| to_py(py, e))?;
    Ok(bevelforge::jobs::stress::json(&r))
}

/// Mounting errors as the command line's options give them (mm, deg).
fn mounting(
    offset: f64,
    pinion_axial: f64,
    gear_axial: f64,
    shaft_angle_error_deg: f64,
    phase_deg: f64,
) -> bevelforge::kinematics::Mounting {
    bevelforge::kinematics::Mounting {
        offset,
        pinion_axial,
        gear_axial,
        shaft_angle_error: shaft_angle_error_deg.to_radians(),
        phase: phase_deg.to_radians(),
    }
}

/// Files by name as Python bytes.
type PyFiles<'py> = Vec<(String, Bound<'py, PyBytes>)>;

fn files_to_py<'py>(py: Python<'py>, files: bevelforge::export::Files) -> PyFiles<'py> {
    files
        .into_iter()
        .map(|(n, b)| (n, PyBytes::new(py, &b)))
        .collect()
}

/// The unloaded check (`bevelforge check`): the files of `NAME/check/` by
/// name, in memory, and the summary text.
#[pyfunction]
#[pyo3(signature = (text, trust_stated, step_deg, range_deg, rows, offset, pinion_axial, gear_axial, shaft_angle_error_deg, phase_deg))]
#[allow(clippy::too_many_arguments)] // one Python keyword each, as the CLI's options
fn check_files<'py>(
    py: Python<'py>,
    text: &str,
    trust_stated: bool,
    step_deg: f64,
    range_deg: Option<f64>,
    rows: usize,
    offset: f64,
    pinion_axial: f64,
    gear_axial: f64,
    shaft_angle_error_deg: f64,
    phase_deg: f64,
) -> PyResult<(PyFiles<'py>, String)> {
    let spec = parse(py, text)?;
    let req = bevelforge::jobs::check::CheckRequest {
        step_deg,
        range_deg,
        rows,
        mounting: mounting(
            offset,
            pinion_axial,
            gear_axial,
            shaft_angle_error_deg,
            phase_deg,
        ),
    };
    let t = trust(trust_stated);
    let done = py.detach(|| bevelforge::jobs::check::check_outputs(&spec, t, &req));
    let (files, summary) = done.map_err(|e| to_py(py, e))?;
    Ok((files_to_py(py, files), summary))
}

/// The loaded tooth contact analysis (`bevelforge ltca`): the files of
/// `NAME/ltca/` by name, in memory, and the summary text.
#[pyfunction]
#[pyo3(signature = (text, trust_stated, positions, cells_along, cells_across, half_space_only, offset, pinion_axial, gear_axial, shaft_angle_error_deg))]
#[allow(clippy::too_many_arguments)] // one Python keyword each, as the CLI's options
fn ltca_files<'py>(
    py: Python<'py>,
    text: &str,
    trust_stated: bool,
    positions: usize,
    cells_along: usize,
    cells_across: usize,
    half_space_only: bool,
    offset: f64,
    pinion_axial: f64,
    gear_axial: f64,
    shaft_angle_error_deg: f64,
) -> PyResult<(PyFiles<'py>, String)> {
    let spec = parse(py, text)?;
    let req = bevelforge::jobs::ltca::LtcaRequest {
        opts: bevelforge::ltca::Options {
            positions,
            cells_along,
            cells_across,
            bending: !half_space_only,
            mounting: mounting(offset, pinion_axial, gear_axial, shaft_angle_error_deg, 0.0),
        },
    };
    let t = trust(trust_stated);
    let done = py.detach(|| bevelforge::jobs::ltca::ltca_outputs(&spec, t, &req));
    let (files, summary) = done.map_err(|e| to_py(py, e))?;
    Ok((files_to_py(py, files), summary))
}

/// The dynamics (`bevelforge simulate`): the files of `NAME/simulate/` by
/// name, in memory, the summary text (or, for a run the integrator could not
/// finish, why it stopped), and whether it finished.
#[pyfunction]
#[pyo3(signature = (text, trust_stated, multibody, sweep, offset, pinion_axial, gear_axial, shaft_angle_error_deg))]
#[allow(clippy::too_many_arguments)] // one Python keyword each, as the CLI's options
fn simulate_files<'py>(
    py: Python<'py>,
    text: &str,
    trust_stated: bool,
    multibody: bool,
    sweep: Option<&str>,
    offset: f64,
    pinion_axial: f64,
    gear_axial: f64,
    shaft_angle_error_deg: f64,
) -> PyResult<(PyFiles<'py>, String, bool)> {
    let spec = parse(py, text)?;
    let t = trust(trust_stated);
    let done = if multibody {
        let m = mounting(offset, pinion_axial, gear_axial, shaft_angle_error_deg, 0.0);
        py.detach(|| bevelforge::jobs::simulate_multibody::multibody_outputs(&spec, t, &m))
    } else {
        // The CLI's own reading of --sweep FROM:TO:N, checks included.
        let range = match sweep {
            None => None,
            Some(text) => Some(
                text.parse::<bevelforge::dynamics::sweep::SweepRange>()
                    .map_err(|why| {
                        input_error(
                            py,
                            "sweep",
                            text,
                            "(from_rpm, to_rpm, n)",
                            &format!("sweep: {why}"),
                        )
                    })?,
            ),
        };
        py.detach(|| bevelforge::jobs::simulate::lumped_outputs(&spec, t, range))
    };
    let outputs = done.map_err(|e| to_py(py, e))?;
    let (text, complete) = match outputs.outcome {
        Ok(text) => (text, true),
        Err(note) => (note.reason().to_string(), false),
    };
    Ok((files_to_py(py, outputs.files), text, complete))
}

/// A parameter file's text, read as the command line reads it (one bounded
/// reader for every input; refusals name the file).
#[pyfunction]
fn read_input(py: Python<'_>, path: PathBuf) -> PyResult<String> {
    py.detach(|| generate::read_text(&path))
        .map_err(|e| to_py(py, e))
}

/// Whether a parameter file's text sets the top-level key `key`.
#[pyfunction]
fn has_key(text: &str, key: &str) -> bool {
    has_section(text, key)
}

/// Whether a parameter file's text has the table `[section]`.
#[pyfunction]
fn has_section(text: &str, section: &str) -> bool {
    text.parse::<toml::Table>()
        .map(|t| t.contains_key(section))
        .unwrap_or(false)
}

/// A built pair: both members' exact models, B-reps, meshes and mass
/// properties, as `bevelforge generate` builds them.
#[pyclass(frozen, module = "bevelforge._native")]
struct NativePair {
    result: PairResult,
    trust_stated: bool,
}

fn member_index(m: usize) -> PyResult<usize> {
    if m < 2 {
        Ok(m)
    } else {
        Err(PyValueError::new_err(format!(
            "member = {m}: allowed 0 (pinion) or 1 (gear)"
        )))
    }
}

#[pymethods]
impl NativePair {
    /// Builds the pair of a parameter file's text.
    #[new]
    #[pyo3(signature = (text, trust_stated = false))]
    fn new(py: Python<'_>, text: &str, trust_stated: bool) -> PyResult<Self> {
        let spec = parse(py, text)?;
        let t = trust(trust_stated);
        let built = py.detach(|| generate::build_pair_trusting(&spec, t));
        let result = built.map_err(|e| to_py(py, e))?;
        Ok(NativePair {
            result,
            trust_stated,
        })
    }

    /// The pair's name (its output folder).
    #[getter]
    fn name(&self) -> String {
        self.result.spec.name.clone()
    }

    /// Whether the pair was built from its stated values.
    #[getter]
    fn trust_stated(&self) -> bool {
        self.trust_stated
    }

    /// `report.json` as `generate` writes it.
    fn report_json(&self) -> String {
        generate::report_json(&self.result)
    }

    /// The derived numbers as `explain --json` prints them.
    fn design_json(&self) -> String {
        explain_text(&bevelforge::design::explain::pair_numbers(
            &self.result.design,
        ))
    }

    /// The design's warnings (face width above Re/3, thin top land, ...).
    fn warnings(&self) -> Vec<String> {
        self.result.design.warnings.clone()
    }

    /// One member's STEP text (`pinion.step` or `gear.step`).
    fn step(&self, py: Python<'_>, member: usize) -> PyResult<String> {
        let m = member_index(member)?;
        Ok(py.detach(|| generate::member_step_text(&self.result.members[m])))
    }

    /// `pair.step`: both members, the gear in mesh position.
    fn assembly_step(&self, py: Python<'_>) -> String {
        py.detach(|| generate::assembly_step_text(&self.result))
    }

    /// One member's STL bytes at the pair's tolerance (`None`) or another
    /// chordal tolerance, mm; binary unless `ascii`.
    #[pyo3(signature = (member, tolerance = None, ascii = false))]
    fn stl<'py>(
        &self,
        py: Python<'py>,
        member: usize,
        tolerance: Option<f64>,
        ascii: bool,
    ) -> PyResult<Bound<'py, PyBytes>> {
        let m = member_index(member)?;
        let mesh = self.mesh_at(py, m, tolerance)?;
        let bytes = py.detach(|| {
            let mesh = mesh.as_ref().unwrap_or(&self.result.members[m].mesh);
            generate::member_stl_bytes(&self.result.spec, &self.result.members[m], mesh, ascii)
        });
        Ok(PyBytes::new(py, &bytes))
    }

    /// One member's mesh as raw little-endian arrays: vertices (f64, n x 3,
    /// mm) and triangles (u32, m x 3, counter-clockwise seen from outside).
    #[pyo3(signature = (member, tolerance = None))]
    fn mesh_arrays<'py>(
        &self,
        py: Python<'py>,
        member: usize,
        tolerance: Option<f64>,
    ) -> PyResult<(Bound<'py, PyBytes>, Bound<'py, PyBytes>)> {
        let m = member_index(member)?;
        let mesh = self.mesh_at(py, m, tolerance)?;
        let mesh = mesh.as_ref().unwrap_or(&self.result.members[m].mesh);
        let mut v = Vec::with_capacity(mesh.vertices.len() * 24);
        for p in &mesh.vertices {
            for c in [p.x, p.y, p.z] {
                v.extend_from_slice(&c.to_le_bytes());
            }
        }
        let mut f = Vec::with_capacity(mesh.triangles.len() * 12);
        for t in &mesh.triangles {
            for i in t {
                f.extend_from_slice(&i.to_le_bytes());
            }
        }
        Ok((PyBytes::new(py, &v), PyBytes::new(py, &f)))
    }

    /// One member's mass properties as JSON (mm^3, kg, kg/mm^3, mm, kg mm^2).
    fn mass_json(&self, member: usize) -> PyResult<String> {
        let m = member_index(member)?;
        Ok(serde_json::to_string(&self.result.members[m].mass).expect("mass serialises"))
    }

    /// Where the gear sits in the pair frame (the pinion's frame, the frame
    /// of `pair.step`): the 4x4 homogeneous matrix, row-major, mm; the same
    /// numbers as report.json's `gear_placement_in_pair_frame`.
    fn gear_placement(&self) -> Vec<f64> {
        let m = generate::gear_placement(&self.result.design);
        // cgmath stores columns: m[j][i] is row i, column j.
        (0..16).map(|k| m[k % 4][k / 4]).collect()
    }

    /// One member's dimensioned axial-section drawing (`pinion.svg` or
    /// `gear.svg` as `generate` writes it).
    fn drawing_svg(&self, py: Python<'_>, member: usize) -> PyResult<String> {
        let m = member_index(member)?;
        let r = &self.result;
        let model = &r.members[m].model;
        let md = r.design.member(model.member);
        Ok(py.detach(|| bevelforge::drawing::member_svg(&r.design, md, model, &r.spec.name)))
    }

    /// The member's name, `pinion` or `gear`.
    fn member_name_of(&self, member: usize) -> PyResult<&'static str> {
        Ok(self.member_name(member_index(member)?))
    }

    /// Writes the pair's files into `directory/NAME/` as `generate` does
    /// (replacing only the files `generate` writes); `formats` chooses among
    /// step, stl, 3mf, report, drawing.
    /// Returns the paths written.
    fn write(
        &self,
        py: Python<'_>,
        directory: PathBuf,
        formats: Vec<String>,
    ) -> PyResult<Vec<PathBuf>> {
        let outputs = outputs(py, &formats)?;
        let written = py.detach(|| {
            let files = generate::output_files_selected(&self.result, &outputs);
            // As generate: NAME/ may hold other jobs' folders (check/, ...).
            let owned = bevelforge::batch::owned_files();
            generate::write_folder_owning(
                &directory.join(&self.result.spec.name),
                &files,
                generate::Owned::Names(&owned),
            )
        });
        written.map_err(|e| to_py(py, e))
    }
}

impl NativePair {
    fn member_name(&self, m: usize) -> &'static str {
        self.result.members[m].model.member.name()
    }

    /// A fresh mesh at `tolerance` (checked as `output.stl_tolerance` is), or
    /// `None` for the pair's own mesh.
    fn mesh_at(
        &self,
        py: Python<'_>,
        m: usize,
        tolerance: Option<f64>,
    ) -> PyResult<Option<bevelforge::mesh::Mesh>> {
        let Some(tol) = tolerance else {
            return Ok(None);
        };
        if !(tol.is_finite() && (0.0005..=1.0).contains(&tol)) {
            return Err(input_error(
                py,
                "tolerance",
                &format!("{tol} mm"),
                "0.0005..1 mm",
                &format!("tolerance = {tol} mm: allowed 0.0005..1 mm"),
            ));
        }
        if tol == self.result.spec.output.stl_tolerance {
            return Ok(None);
        }
        let model = &self.result.members[m].model;
        Ok(Some(py.detach(|| bevelforge::mesh::mesh_gear(model, tol))))
    }
}

/// The output selection from format names, each refused by name if unknown.
fn outputs(py: Python<'_>, formats: &[String]) -> PyResult<generate::Outputs> {
    let mut o = generate::Outputs {
        step: false,
        stl: false,
        threemf: false,
        report: false,
        drawing: false,
    };
    for f in formats {
        match f.as_str() {
            "step" => o.step = true,
            "stl" => o.stl = true,
            "3mf" => o.threemf = true,
            "report" => o.report = true,
            "drawing" => o.drawing = true,
            other => {
                return Err(input_error(
                    py,
                    "formats",
                    other,
                    "step, stl, 3mf, report, drawing",
                    &format!(
                    "formats: `{other}` is not a format (allowed: step, stl, 3mf, report, drawing)"
                ),
                ))
            }
        }
    }
    Ok(o)
}

/// Builds every parameter text of `texts` in parallel (rayon, all cores),
/// with the interpreter released; each item is the pair or the error's
/// (key, value, allowed, message, is_input_error).
#[pyfunction]
#[pyo3(signature = (texts, trust_stated = false))]
fn build_many(py: Python<'_>, texts: Vec<String>, trust_stated: bool) -> PyResult<Vec<Py<PyAny>>> {
    use rayon::prelude::*;
    let t = trust(trust_stated);
    let results: Vec<Result<PairResult, Error>> = py.detach(|| {
        texts
            .par_iter()
            .map(|text| {
                let spec = bevelforge::spec::parse_toml(text)?;
                generate::build_pair_trusting(&spec, t)
            })
            .collect()
    });
    results
        .into_iter()
        .map(|r| match r {
            Ok(result) => Ok(Py::new(
                py,
                NativePair {
                    result,
                    trust_stated,
                },
            )?
            .into_any()),
            Err(e) => Ok(to_py(py, e).into_value(py).into_any()),
        })
        .collect()
}

/// The module `bevelforge._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativePair>()?;
    m.add_function(wrap_pyfunction!(toml_from_json, m)?)?;
    m.add_function(wrap_pyfunction!(merge_toml, m)?)?;
    m.add_function(wrap_pyfunction!(keys_json, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(explain_json, m)?)?;
    m.add_function(wrap_pyfunction!(stress_json, m)?)?;
    m.add_function(wrap_pyfunction!(build_many, m)?)?;
    m.add_function(wrap_pyfunction!(check_files, m)?)?;
    m.add_function(wrap_pyfunction!(ltca_files, m)?)?;
    m.add_function(wrap_pyfunction!(simulate_files, m)?)?;
    m.add_function(wrap_pyfunction!(has_section, m)?)?;
    m.add_function(wrap_pyfunction!(has_key, m)?)?;
    m.add_function(wrap_pyfunction!(read_input, m)?)?;
    Ok(())
}
