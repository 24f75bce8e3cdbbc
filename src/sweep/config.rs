//! The `[sweep]` section of a parameter file: the swept parameters and
//! their grids, the analyses run per point, the metrics kept, the fitted
//! surfaces' degree, the objectives (weight, minimise or maximise) and the
//! Pareto metrics. Every refusal names the key, the value and what is
//! allowed (exit code 2).

use crate::spec::SpecError;
use serde::{Deserialize, Serialize};
use toml::Value;

/// Derived parameter: sets `pair.module` = d / `pair.teeth_pinion`, mm.
pub const PITCH_DIAMETER_PINION: &str = "pitch_diameter_pinion";
/// Derived parameter: sets `pair.face_width` = f * Re (outer cone distance), unitless.
pub const FACE_WIDTH_FRACTION: &str = "face_width_fraction";
/// Derived parameter: the output load on the gear, N*m; sets
/// `load.torque_gear` (and drops `load.torque_pinion`) and `simulation.load_torque`.
pub const LOAD_TORQUE: &str = "load_torque";

/// Derived parameter: seed 002's angle beta = 180 deg - shaft angle (its
/// "shaft angle" axis, 2 gamma_p = pi - beta), deg; sets `pair.shaft_angle`.
pub const SHAFT_ANGLE_SUPPLEMENT: &str = "shaft_angle_supplement";

/// Most points a sweep may have.
pub const MAX_POINTS: usize = 10_000;

/// One swept parameter: `key` from `from` to `to` by `step` (both ends included).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    /// A pair-file key (`pair.shaft_angle`, in the file's units: mm, deg,
    /// N*m, rpm) or a derived parameter (`pitch_diameter_pinion` mm,
    /// `face_width_fraction`, `load_torque` N*m, `shaft_angle_supplement` deg).
    pub key: String,
    /// The grid values, in the key's file unit.
    pub values: Vec<f64>,
}

impl Parameter {
    /// Smallest and largest grid value.
    pub fn range(&self) -> [f64; 2] {
        let lo = self.values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = self
            .values
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        [lo, hi]
    }
}

/// What is computed at every point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Analyses {
    /// Unloaded TCA (`kinematics::run`) over `check_mesh_periods` mesh periods.
    pub check: bool,
    /// ISO 10300 / AGMA 2003 / Hertz rating (`stress::rate`) under `[load]`.
    pub stress: bool,
    /// The lumped dynamics (`simulate --model lumped`) under `[simulation]`.
    pub simulate: bool,
    /// The multibody simulation (`simulate --model multibody`, nominal
    /// mounting) under `[simulation]`.
    #[serde(default)]
    pub multibody: bool,
}

/// A metric of a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Peak-to-peak angular transmission error of the gear, deg (check).
    TransmissionError,
    /// Contact ratio (check's mean pairs in contact; stress's ISO eps_va without check).
    ContactRatio,
    /// Meshing duration of one tooth pair: contact ratio x mesh period 60/(n1 z1), s.
    MeshingDuration,
    /// Largest contact force, N: simulate's largest mesh force, else the
    /// static normal force Fmt / cos(alpha) from stress.
    ContactForce,
    /// Largest ISO 10300 contact stress sigma_H of the two members, MPa (stress).
    ContactStress,
    /// Hertz peak pressure p0 on the exact flanks, load proportional to R, MPa (stress).
    HertzPressure,
    /// Mass of pinion plus gear (steel, analytic faces), kg.
    Mass,
    /// Multibody: mean gear speed over the measuring window, rad/s.
    MeanGearSpeed,
    /// Multibody: time-mean total normal contact force over the window, N.
    MeanContactForce,
    /// Multibody: peak-to-peak gear speed over the window, rad/s.
    GearSpeedRipple,
}

impl Metric {
    /// Every metric, in report order.
    pub const ALL: [Metric; 10] = [
        Metric::TransmissionError,
        Metric::ContactRatio,
        Metric::MeshingDuration,
        Metric::ContactForce,
        Metric::ContactStress,
        Metric::HertzPressure,
        Metric::Mass,
        Metric::MeanGearSpeed,
        Metric::MeanContactForce,
        Metric::GearSpeedRipple,
    ];

    /// The name in files.
    pub fn name(self) -> &'static str {
        match self {
            Metric::TransmissionError => "transmission_error",
            Metric::ContactRatio => "contact_ratio",
            Metric::MeshingDuration => "meshing_duration",
            Metric::ContactForce => "contact_force",
            Metric::ContactStress => "contact_stress",
            Metric::HertzPressure => "hertz_pressure",
            Metric::Mass => "mass",
            Metric::MeanGearSpeed => "mean_gear_speed",
            Metric::MeanContactForce => "mean_contact_force",
            Metric::GearSpeedRipple => "gear_speed_ripple",
        }
    }

    /// Unit of the metric.
    pub fn unit(self) -> &'static str {
        match self {
            Metric::TransmissionError => "deg",
            Metric::ContactRatio => "-",
            Metric::MeshingDuration => "s",
            Metric::ContactForce | Metric::MeanContactForce => "N",
            Metric::ContactStress | Metric::HertzPressure => "MPa",
            Metric::Mass => "kg",
            Metric::MeanGearSpeed | Metric::GearSpeedRipple => "rad/s",
        }
    }

    /// The smallest difference of this metric its analysis tells from
    /// noise, in [`Metric::unit`]: a metric whose range over the grid is
    /// below it is constant as far as the sweep can tell. TE: 1 nrad
    /// (`numfmt::TE_URAD`, the check's solve tolerance is ~1e-12 rad) in
    /// deg; the rest as `numfmt` shows their quantities.
    pub fn resolution(self) -> f64 {
        match self {
            Metric::TransmissionError => (crate::numfmt::TE_URAD.resolution * 1e-6).to_degrees(),
            Metric::ContactRatio => crate::numfmt::RATIO.resolution,
            Metric::MeshingDuration => 1e-9,
            Metric::ContactForce | Metric::MeanContactForce => crate::numfmt::FORCE_N.resolution,
            Metric::ContactStress | Metric::HertzPressure => crate::numfmt::STRESS_MPA.resolution,
            Metric::Mass => 1e-6,
            Metric::MeanGearSpeed | Metric::GearSpeedRipple => 1e-6,
        }
    }

    /// The direction that is better when no objective says otherwise (seed 002).
    pub fn default_goal(self) -> Goal {
        match self {
            Metric::ContactRatio | Metric::MeshingDuration => Goal::Max,
            _ => Goal::Min,
        }
    }

    fn from_name(name: &str) -> Option<Metric> {
        Metric::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Whether the chosen analyses can give this metric.
    pub fn available(self, a: &Analyses) -> bool {
        match self {
            Metric::TransmissionError => a.check,
            Metric::ContactRatio | Metric::MeshingDuration => a.check || a.stress,
            Metric::ContactForce => a.simulate || a.multibody || a.stress,
            Metric::ContactStress | Metric::HertzPressure => a.stress,
            Metric::Mass => true,
            Metric::MeanGearSpeed | Metric::MeanContactForce | Metric::GearSpeedRipple => {
                a.multibody
            }
        }
    }
}

/// Minimise or maximise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Goal {
    /// Smaller is better.
    Min,
    /// Larger is better.
    Max,
}

impl Goal {
    /// The name in files and reports ("min", "max").
    pub fn name(self) -> &'static str {
        match self {
            Goal::Min => "min",
            Goal::Max => "max",
        }
    }
}

/// One weighted objective.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Objective {
    /// The metric.
    pub metric: Metric,
    /// Minimise or maximise.
    pub goal: Goal,
    /// Weight (> 0, unitless) of the metric's normalised value.
    pub weight: f64,
}

/// The whole `[sweep]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepConfig {
    /// One to three swept parameters (the first varies slowest).
    pub parameters: Vec<Parameter>,
    /// The analyses run per point.
    pub analyses: Analyses,
    /// The metrics kept and fitted.
    pub metrics: Vec<Metric>,
    /// Total degree of the fitted polynomials (1 to 4).
    pub degree: u32,
    /// Fixed face width rule b = f * Re for every point (unless swept), unitless.
    pub face_width_fraction: Option<f64>,
    /// Mesh periods (pinion pitches) the check rolls over (1 to 100).
    pub check_mesh_periods: u32,
    /// Pinion roll step of the check, deg.
    pub check_step_deg: f64,
    /// Weighted objectives of the optimum.
    pub objectives: Vec<Objective>,
    /// Metrics of the Pareto front (>= 2; the plot shows the first two).
    pub pareto: Vec<Metric>,
}

impl SweepConfig {
    /// The goal of `metric`: its objective's, else the default.
    pub fn goal(&self, metric: Metric) -> Goal {
        self.objectives
            .iter()
            .find(|o| o.metric == metric)
            .map_or(metric.default_goal(), |o| o.goal)
    }

    /// Number of grid points.
    pub fn point_count(&self) -> usize {
        self.parameters.iter().map(|p| p.values.len()).product()
    }

    /// The parameter values of point `index` (row-major, first parameter slowest).
    pub fn point_values(&self, index: usize) -> Vec<f64> {
        let mut rest = index;
        let mut out = vec![0.0; self.parameters.len()];
        for (i, p) in self.parameters.iter().enumerate().rev() {
            out[i] = p.values[rest % p.values.len()];
            rest /= p.values.len();
        }
        out
    }
}

fn wrong(key: &str, expected: &'static str, found: &Value) -> SpecError {
    SpecError::WrongType {
        key: key.into(),
        expected,
        found: format!("{} `{found}`", found.type_str()),
    }
}

fn number(key: &str, v: &Value) -> Result<f64, SpecError> {
    match v {
        Value::Integer(i) => Ok(*i as f64),
        Value::Float(f) if f.is_finite() => Ok(*f),
        Value::Float(f) => Err(SpecError::out_of_range(key, f, "a finite number")),
        other => Err(wrong(key, "a number", other)),
    }
}

fn names<'a>(key: &str, v: &'a Value) -> Result<Vec<&'a str>, SpecError> {
    let Value::Array(items) = v else {
        return Err(wrong(key, "an array of strings", v));
    };
    items
        .iter()
        .map(|item| {
            item.as_str()
                .ok_or_else(|| wrong(key, "an array of strings", item))
        })
        .collect()
}

fn metric_names() -> String {
    Metric::ALL.map(Metric::name).join(", ")
}

fn metric(key: &str, name: &str) -> Result<Metric, SpecError> {
    Metric::from_name(name)
        .ok_or_else(|| SpecError::out_of_range(key, format!("\"{name}\""), &metric_names()))
}

const SWEEP_KEYS: &[&str] = &[
    "parameter",
    "analyses",
    "metrics",
    "degree",
    "face_width_fraction",
    "check_mesh_periods",
    "check_step_deg",
    "objective",
    "pareto",
];

fn unknown(key: String, known: &[&str], section: &str) -> SpecError {
    let last = key.rsplit('.').next().unwrap_or(&key).to_string();
    // A long name is near no key; comparing it would cost its length.
    let suggestion = (last.len() <= 64)
        .then_some(known)
        .into_iter()
        .flatten()
        .map(|k| (strsim::levenshtein(&last, k), *k))
        .min()
        .filter(|(d, _)| *d <= 3)
        .map(|(_, k)| format!("{section}.{k}"));
    SpecError::UnknownKey { key, suggestion }
}

/// Reads `[sweep]` from the parsed file; `None` if the file has none.
pub fn read(document: &toml::Table) -> Result<Option<SweepConfig>, SpecError> {
    let Some(section) = document.get("sweep") else {
        return Ok(None);
    };
    let Value::Table(t) = section else {
        return Err(wrong("sweep", "a table", section));
    };
    for k in t.keys() {
        if !SWEEP_KEYS.contains(&k.as_str()) {
            return Err(unknown(format!("sweep.{k}"), SWEEP_KEYS, "sweep"));
        }
    }
    let parameters = read_parameters(t.get("parameter"))?;
    let analyses = match t.get("analyses") {
        None => Analyses {
            check: true,
            stress: true,
            simulate: false,
            multibody: false,
        },
        Some(v) => {
            let mut a = Analyses {
                check: false,
                stress: false,
                simulate: false,
                multibody: false,
            };
            for n in names("sweep.analyses", v)? {
                match n {
                    "check" => a.check = true,
                    "stress" => a.stress = true,
                    "simulate" => a.simulate = true,
                    "multibody" => a.multibody = true,
                    _ => {
                        return Err(SpecError::out_of_range(
                            "sweep.analyses",
                            format!("\"{n}\""),
                            "check, stress, simulate, multibody",
                        ))
                    }
                }
            }
            a
        }
    };
    let metrics = match t.get("metrics") {
        None => Metric::ALL
            .into_iter()
            .filter(|m| m.available(&analyses))
            .collect(),
        Some(v) => {
            let mut out: Vec<Metric> = vec![];
            for n in names("sweep.metrics", v)? {
                let m = metric("sweep.metrics", n)?;
                if !m.available(&analyses) {
                    return Err(SpecError::Inconsistent {
                        keys: "sweep.metrics, sweep.analyses".into(),
                        message: format!("metric \"{n}\" needs {} in sweep.analyses", needs(m)),
                    });
                }
                if !out.contains(&m) {
                    out.push(m);
                }
            }
            out
        }
    };
    if metrics.is_empty() {
        return Err(SpecError::out_of_range(
            "sweep.metrics",
            "[]",
            &format!("one or more of {}", metric_names()),
        ));
    }
    let degree = match t.get("degree") {
        None => 3,
        Some(v) => {
            let d = number("sweep.degree", v)?;
            if !(d.fract() == 0.0 && (1.0..=4.0).contains(&d)) {
                return Err(SpecError::out_of_range(
                    "sweep.degree",
                    d,
                    "a whole number 1 to 4",
                ));
            }
            d as u32
        }
    };
    let face_width_fraction = match t.get("face_width_fraction") {
        None => None,
        Some(v) => {
            let f = number("sweep.face_width_fraction", v)?;
            check_fraction("sweep.face_width_fraction", f)?;
            Some(f)
        }
    };
    let check_mesh_periods = match t.get("check_mesh_periods") {
        None => 2,
        Some(v) => {
            let n = number("sweep.check_mesh_periods", v)?;
            if !(n.fract() == 0.0 && (1.0..=100.0).contains(&n)) {
                return Err(SpecError::out_of_range(
                    "sweep.check_mesh_periods",
                    n,
                    "a whole number 1 to 100",
                ));
            }
            n as u32
        }
    };
    let check_step_deg = match t.get("check_step_deg") {
        None => 0.1,
        Some(v) => {
            let s = number("sweep.check_step_deg", v)?;
            if !(s > 0.0 && s <= 2.0) {
                return Err(SpecError::out_of_range(
                    "sweep.check_step_deg",
                    format!("{s} deg"),
                    "above 0 and at most 2 deg",
                ));
            }
            s
        }
    };
    let objectives = read_objectives(t.get("objective"), &metrics)?;
    let pareto = match t.get("pareto") {
        None if objectives.len() >= 2 => objectives.iter().map(|o| o.metric).collect(),
        None => metrics.iter().copied().take(2).collect(),
        Some(v) => {
            let mut out = vec![];
            for n in names("sweep.pareto", v)? {
                let m = metric("sweep.pareto", n)?;
                if !metrics.contains(&m) {
                    return Err(SpecError::Inconsistent {
                        keys: "sweep.pareto, sweep.metrics".into(),
                        message: format!("\"{n}\" is not among the sweep's metrics"),
                    });
                }
                if !out.contains(&m) {
                    out.push(m);
                }
            }
            if out.len() < 2 {
                return Err(SpecError::out_of_range(
                    "sweep.pareto",
                    format!("{} metric(s)", out.len()),
                    "two or more metrics",
                ));
            }
            out
        }
    };
    let config = SweepConfig {
        parameters,
        analyses,
        metrics,
        degree,
        face_width_fraction,
        check_mesh_periods,
        check_step_deg,
        objectives,
        pareto,
    };
    if config.point_count() > MAX_POINTS {
        return Err(SpecError::out_of_range(
            "sweep.parameter",
            format!("{} points", config.point_count()),
            &format!("at most {MAX_POINTS} points (the product of the grid sizes)"),
        ));
    }
    Ok(Some(config))
}

fn needs(m: Metric) -> &'static str {
    match m {
        Metric::TransmissionError => "\"check\"",
        Metric::ContactRatio | Metric::MeshingDuration => "\"check\" or \"stress\"",
        Metric::ContactForce => "\"simulate\", \"multibody\" or \"stress\"",
        Metric::ContactStress | Metric::HertzPressure => "\"stress\"",
        Metric::Mass => "nothing",
        Metric::MeanGearSpeed | Metric::MeanContactForce | Metric::GearSpeedRipple => {
            "\"multibody\""
        }
    }
}

fn check_fraction(key: &str, f: f64) -> Result<(), SpecError> {
    if f > 0.0 && f <= 0.5 {
        Ok(())
    } else {
        Err(SpecError::out_of_range(
            key,
            f,
            "above 0 and at most 0.5 (b <= Re/3 is the usual rule: 0.333)",
        ))
    }
}

const PARAMETER_KEYS: &[&str] = &["key", "from", "to", "step", "values"];

fn read_parameters(v: Option<&Value>) -> Result<Vec<Parameter>, SpecError> {
    let key = "sweep.parameter";
    let Some(v) = v else {
        return Err(SpecError::Missing { key: key.into() });
    };
    let Value::Array(items) = v else {
        return Err(wrong(key, "an array of tables ([[sweep.parameter]])", v));
    };
    if items.is_empty() || items.len() > 3 {
        return Err(SpecError::out_of_range(
            key,
            format!("{} parameters", items.len()),
            "one to three [[sweep.parameter]] tables",
        ));
    }
    let mut out: Vec<Parameter> = vec![];
    for item in items {
        let Value::Table(t) = item else {
            return Err(wrong(key, "an array of tables ([[sweep.parameter]])", item));
        };
        for k in t.keys() {
            if !PARAMETER_KEYS.contains(&k.as_str()) {
                return Err(unknown(format!("{key}.{k}"), PARAMETER_KEYS, key));
            }
        }
        let name = match t.get("key") {
            Some(Value::String(s)) => s.clone(),
            Some(other) => return Err(wrong("sweep.parameter.key", "a string", other)),
            None => {
                return Err(SpecError::Missing {
                    key: "sweep.parameter.key".into(),
                })
            }
        };
        check_parameter_key(&name)?;
        if out.iter().any(|p| p.key == name) {
            return Err(SpecError::out_of_range(
                "sweep.parameter.key",
                format!("\"{name}\""),
                "each key swept once",
            ));
        }
        let values = match (t.get("values"), t.get("from"), t.get("to"), t.get("step")) {
            (Some(list), None, None, None) => {
                let Value::Array(list) = list else {
                    return Err(wrong("sweep.parameter.values", "an array of numbers", list));
                };
                let vals = list
                    .iter()
                    .map(|x| number("sweep.parameter.values", x))
                    .collect::<Result<Vec<f64>, _>>()?;
                if vals.is_empty() {
                    return Err(SpecError::out_of_range(
                        "sweep.parameter.values",
                        "[]",
                        "one or more numbers",
                    ));
                }
                vals
            }
            (None, Some(from), Some(to), Some(step)) => {
                let from = number("sweep.parameter.from", from)?;
                let to = number("sweep.parameter.to", to)?;
                let step = number("sweep.parameter.step", step)?;
                grid(&name, from, to, step)?
            }
            _ => {
                return Err(SpecError::Inconsistent {
                    keys: format!("sweep.parameter ({name})"),
                    message: "give either from, to and step, or values = [...]".into(),
                })
            }
        };
        if name == FACE_WIDTH_FRACTION {
            for f in &values {
                check_fraction("sweep.parameter.values (face_width_fraction)", *f)?;
            }
        }
        out.push(Parameter { key: name, values });
    }
    Ok(out)
}

/// from, from + step, ..., to (to must be reached within 1e-9 of a step).
fn grid(name: &str, from: f64, to: f64, step: f64) -> Result<Vec<f64>, SpecError> {
    if step.is_nan() || step <= 0.0 {
        return Err(SpecError::out_of_range(
            &format!("sweep.parameter.step ({name})"),
            step,
            "above 0",
        ));
    }
    if to < from {
        return Err(SpecError::out_of_range(
            &format!("sweep.parameter.to ({name})"),
            to,
            &format!("at least from = {from}"),
        ));
    }
    let n = (to - from) / step;
    if n.is_nan() || n > MAX_POINTS as f64 {
        return Err(SpecError::out_of_range(
            &format!("sweep.parameter.from, sweep.parameter.to, sweep.parameter.step ({name})"),
            format!("from {from} to {to} in steps of {step}"),
            &format!("at most {MAX_POINTS} values ((to - from) / step + 1)"),
        ));
    }
    let whole = n.round();
    if (n - whole).abs() > 1e-9 * n.max(1.0) {
        return Err(SpecError::out_of_range(
            &format!("sweep.parameter.step ({name})"),
            step,
            &format!("a step that divides to - from = {} evenly", to - from),
        ));
    }
    Ok((0..=whole as usize)
        .map(|i| from + step * i as f64)
        .collect())
}

/// Whether sweeping `key` leaves the solids and their materials as the
/// base file has them, so that an FE mesh stiffness table of the base
/// design (`simulation.mesh_stiffness = "fe:PATH"`) still holds at every
/// point: the drives and the integrator (`simulation.*`), the rating's
/// load and factors (`load.*`, the derived `load_torque`; the table is
/// taken as load-independent, as the lumped model takes it) and the output
/// settings (`output.*`). Every other key (`pair.*`, `pinion.*`, `gear.*`,
/// `stated.*`, the derived `pitch_diameter_pinion`, `face_width_fraction`,
/// `shaft_angle_supplement`) changes the teeth, their blanks or their
/// material, and with them the stiffness the FE solved for.
pub fn keeps_geometry(key: &str) -> bool {
    key == LOAD_TORQUE
        || ["simulation.", "load.", "output."]
            .iter()
            .any(|p| key.starts_with(p))
}

fn check_parameter_key(name: &str) -> Result<(), SpecError> {
    if [
        PITCH_DIAMETER_PINION,
        FACE_WIDTH_FRACTION,
        LOAD_TORQUE,
        SHAFT_ANGLE_SUPPLEMENT,
    ]
    .contains(&name)
    {
        return Ok(());
    }
    crate::spec::check_key(name).map_err(|_| {
        SpecError::out_of_range(
            "sweep.parameter.key",
            format!("\"{name}\""),
            "a numeric pair-file key (see `bevelforge keys`, e.g. pair.shaft_angle) or pitch_diameter_pinion, face_width_fraction, load_torque, shaft_angle_supplement",
        )
    })?;
    if !crate::spec::is_numeric_key(name) {
        return Err(SpecError::out_of_range(
            "sweep.parameter.key",
            format!("\"{name}\""),
            "a key that takes a number (this one takes a name, a choice or a flag; see `bevelforge keys`)",
        ));
    }
    if name.starts_with("simulation.")
        && !name.starts_with("simulation.bearing")
        && !name.starts_with("simulation.mesh")
        && name != "simulation.duration"
    {
        return Err(SpecError::out_of_range(
            "sweep.parameter.key",
            format!("\"{name}\""),
            "a numeric key: sweep the load with the derived parameter load_torque",
        ));
    }
    Ok(())
}

const OBJECTIVE_KEYS: &[&str] = &["metric", "goal", "weight"];

fn read_objectives(v: Option<&Value>, metrics: &[Metric]) -> Result<Vec<Objective>, SpecError> {
    let key = "sweep.objective";
    let Some(v) = v else {
        // Seed 002's three criteria where available, equally weighted.
        return Ok([
            Metric::TransmissionError,
            Metric::MeshingDuration,
            Metric::ContactForce,
        ]
        .into_iter()
        .filter(|m| metrics.contains(m))
        .map(|m| Objective {
            metric: m,
            goal: m.default_goal(),
            weight: 1.0,
        })
        .collect());
    };
    let Value::Array(items) = v else {
        return Err(wrong(key, "an array of tables ([[sweep.objective]])", v));
    };
    let mut out: Vec<Objective> = vec![];
    for item in items {
        let Value::Table(t) = item else {
            return Err(wrong(key, "an array of tables ([[sweep.objective]])", item));
        };
        for k in t.keys() {
            if !OBJECTIVE_KEYS.contains(&k.as_str()) {
                return Err(unknown(format!("{key}.{k}"), OBJECTIVE_KEYS, key));
            }
        }
        let m = match t.get("metric") {
            Some(Value::String(s)) => metric("sweep.objective.metric", s)?,
            Some(other) => return Err(wrong("sweep.objective.metric", "a string", other)),
            None => {
                return Err(SpecError::Missing {
                    key: "sweep.objective.metric".into(),
                })
            }
        };
        if !metrics.contains(&m) {
            return Err(SpecError::Inconsistent {
                keys: "sweep.objective.metric, sweep.metrics".into(),
                message: format!("\"{}\" is not among the sweep's metrics", m.name()),
            });
        }
        if out.iter().any(|o| o.metric == m) {
            return Err(SpecError::out_of_range(
                "sweep.objective.metric",
                format!("\"{}\"", m.name()),
                "each metric once",
            ));
        }
        let goal = match t.get("goal") {
            None => m.default_goal(),
            Some(Value::String(s)) if s == "min" => Goal::Min,
            Some(Value::String(s)) if s == "max" => Goal::Max,
            Some(other) => {
                return Err(SpecError::out_of_range(
                    "sweep.objective.goal",
                    other,
                    "\"min\" or \"max\"",
                ))
            }
        };
        let weight = match t.get("weight") {
            None => 1.0,
            Some(w) => {
                let w = number("sweep.objective.weight", w)?;
                if !(w > 0.0 && w <= 1e6) {
                    return Err(SpecError::out_of_range(
                        "sweep.objective.weight",
                        w,
                        "above 0 and at most 1e6",
                    ));
                }
                w
            }
        };
        out.push(Objective {
            metric: m,
            goal,
            weight,
        });
    }
    Ok(out)
}
