//! One sweep point: the pair file with the point's parameter values set,
//! its analyses (check over a few mesh periods, stress, simulate), the
//! metrics, and the point's full result as JSON. A point that cannot be
//! built or analysed gets its error, never a panic.

use super::config::{
    Metric, SweepConfig, FACE_WIDTH_FRACTION, LOAD_TORQUE, PITCH_DIAMETER_PINION,
    SHAFT_ANGLE_SUPPLEMENT,
};
use crate::design::stated::{design_spec, Trust};
use crate::kinematics::{CheckOptions, Mounting};
use crate::mass::mass_properties;
use crate::model::pair_models;
use crate::spec::{PairSpec, SimulationSpec, SpecError};
use crate::stress::materials::member_densities;
use crate::Error;
use serde::{Deserialize, Serialize};
use serde_json::json;
use std::f64::consts::TAU;
use toml::Value;

/// A point's outcome.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatus {
    /// Every analysis ran.
    Ok,
    /// The point failed; `error` says why.
    Error,
}

/// One line of the sweep summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointLine {
    /// 1-based point number (row-major over the grid, first parameter slowest).
    pub point: usize,
    /// The swept parameters' values, in `[[sweep.parameter]]` order, file units.
    pub values: Vec<f64>,
    /// Ok or error.
    pub status: PointStatus,
    /// Why the point failed.
    pub error: Option<String>,
    /// The metrics in the summary's `metrics` order (units there); none for a failed point.
    pub metrics: Vec<Option<f64>>,
}

fn set(doc: &mut toml::Table, key: &str, value: Value) {
    match key.split_once('.') {
        Some((section, rest)) => {
            let entry = doc
                .entry(section.to_string())
                .or_insert_with(|| Value::Table(toml::Table::new()));
            if !entry.is_table() {
                *entry = Value::Table(toml::Table::new());
            }
            if let Value::Table(t) = entry {
                t.insert(rest.to_string(), value);
            }
        }
        None => {
            doc.insert(key.to_string(), value);
        }
    }
}

fn num(v: f64) -> Value {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        Value::Integer(v as i64)
    } else {
        Value::Float(v)
    }
}

fn parse(doc: &toml::Table) -> Result<PairSpec, SpecError> {
    let text = toml::to_string(doc).map_err(|e| SpecError::Inconsistent {
        keys: "sweep".into(),
        message: format!("the point's parameter file cannot be written: {e}"),
    })?;
    crate::spec::parse_toml(&text)
}

/// The pair of the point with `values`: plain keys first, then the derived
/// `pitch_diameter_pinion` (module = d / z1) and `load_torque`, then the
/// face width rule b = f Re with Re = m z1 / (2 sin delta1) (ISO 23509
/// pitch angle, `design::pitch_angles`).
pub fn point_spec(
    base: &toml::Table,
    config: &SweepConfig,
    values: &[f64],
) -> Result<PairSpec, SpecError> {
    let mut doc = base.clone();
    doc.remove("sweep");
    let mut fraction = config.face_width_fraction;
    let mut derived = vec![];
    for (p, &v) in config.parameters.iter().zip(values) {
        match p.key.as_str() {
            PITCH_DIAMETER_PINION | LOAD_TORQUE => derived.push((p.key.as_str(), v)),
            FACE_WIDTH_FRACTION => fraction = Some(v),
            SHAFT_ANGLE_SUPPLEMENT => set(&mut doc, "pair.shaft_angle", num(180.0 - v)),
            key => set(&mut doc, key, num(v)),
        }
    }
    for (key, v) in derived {
        if key == PITCH_DIAMETER_PINION {
            let z1 = parse(&doc)?.pair.teeth_pinion;
            set(&mut doc, "pair.module", Value::Float(v / z1 as f64));
        } else {
            if let Some(Value::Table(load)) = doc.get_mut("load") {
                load.remove("torque_pinion");
                load.remove("torque_gear");
            }
            // No load is a simulation case (seed 001's first); the rating
            // needs a torque and says so for that point.
            if v != 0.0 {
                set(&mut doc, "load.torque_gear", num(v));
            }
            let shape = load_shape(&parse(&doc)?.simulation)?;
            set(
                &mut doc,
                "simulation.load_torque",
                Value::String(match shape {
                    Some((text, end)) => format!("{}*({text})", v / end),
                    None => format!("{v}"),
                }),
            );
        }
    }
    let spec = parse(&doc)?;
    match fraction {
        None => Ok(spec),
        Some(f) => {
            let p = &spec.pair;
            let (d1, _) = crate::design::pitch_angles(p.shaft_angle, p.teeth_pinion, p.teeth_gear);
            let re = p.module * p.teeth_pinion as f64 / (2.0 * d1.sin());
            set(&mut doc, "pair.face_width", Value::Float(f * re));
            parse(&doc)
        }
    }
}

/// The base file's `simulation.load_torque` and its value at the end of
/// the run, when it ends away from 0: the derived `load_torque` then scales
/// it to end at the swept value, keeping its time shape (a STEP ramp stays
/// a ramp); otherwise (`None`) the swept load is held from time 0. A base
/// expression that does not parse is the point's error, named.
fn load_shape(sim: &SimulationSpec) -> Result<Option<(String, f64)>, SpecError> {
    let text = &sim.load_torque;
    let e = crate::simcore::drives::parse_key("simulation.load_torque", text)?;
    let end = e.eval(&[sim.duration]);
    Ok((end.is_finite() && end.abs() > 1e-12).then(|| (text.clone(), end)))
}

/// The metrics and the full result of one point.
pub struct Evaluated {
    /// In `config.metrics` order.
    pub metrics: Vec<Option<f64>>,
    /// The point's JSON file.
    pub json: serde_json::Value,
}

/// Runs the chosen analyses on `spec`.
pub fn evaluate(spec: &PairSpec, config: &SweepConfig) -> Result<Evaluated, Error> {
    let a = &config.analyses;
    let design = design_spec(spec, Trust::Primary)?;
    let models = pair_models(&design, spec)?;
    let density = member_densities(spec);
    let masses = [0, 1].map(|i| mass_properties(&models[i], density[i]));
    let mass = masses[0].mass + masses[1].mass;
    let z1 = design.pinion.teeth as f64;
    let mut full = json!({
        "input": spec,
        "design": crate::design::numbers::pair_numbers(&design),
        "mass": { "pinion": masses[0], "gear": masses[1], "total_kg": mass },
    });
    let mut te = None;
    let mut ratio = None;
    if a.check {
        // TE and contact are periodic with the mesh for these error-free
        // models: a few pinion pitches stand for the whole revolution.
        let opts = CheckOptions {
            step: config.check_step_deg.to_radians(),
            range: config.check_mesh_periods as f64 * TAU / z1,
            rows: CHECK_ROWS,
        };
        let report = crate::kinematics::run(&design, &models, Mounting::default(), opts);
        te = Some(report.summary.transmission_error_peak_to_peak.to_degrees());
        ratio = Some(report.summary.contact_ratio);
        full["check"] = json!({ "options": report.options, "summary": report.summary });
    }
    let mut force = None;
    let mut sigma_h = None;
    let mut p0 = None;
    if a.stress {
        let r = crate::stress::rate(spec, Trust::Primary)?;
        if ratio.is_none() {
            ratio = Some(r.iso10300.virtual_contact_ratio);
        }
        force = Some(r.hertz.normal_force_n);
        sigma_h = Some(r.iso10300.sigma_h_mpa[0].max(r.iso10300.sigma_h_mpa[1]));
        p0 = Some(r.hertz.peak_pressure_proportional_mpa);
        full["stress"] = serde_json::to_value(&r).expect("reports serialise");
    }
    if a.simulate {
        let (peaks, info) = simulate(spec)?;
        force = Some(peaks.max_force_n);
        full["simulate"] = json!({ "peaks": peaks });
        // With an FE table, which stiffness the point ran on (absent
        // otherwise, so sweeps without one write what they always wrote).
        if info.stiffness_source == "fe-table" {
            full["simulate"]["mesh_stiffness"] = json!({
                "source": info.stiffness_source,
                "mean_mesh_stiffness_n_per_um": info.mean_mesh_stiffness_n_per_um,
            });
        }
    }
    let mut multibody_stats = None;
    if a.multibody {
        let (stats, fe) = multibody(spec)?;
        if !a.simulate {
            force = Some(stats.peak_normal_force_in_window_n);
        }
        full["multibody"] = serde_json::to_value(&stats).expect("stats serialise");
        if let Some(fe) = fe {
            full["multibody"]["fe_stiffness"] = serde_json::to_value(&fe).expect("serialises");
        }
        multibody_stats = Some(stats);
    }
    let mb = |f: fn(&crate::multibody::run::Stats) -> f64| multibody_stats.as_ref().map(f);
    let needs_speed = config.metrics.contains(&Metric::MeshingDuration);
    let duration = match (ratio, spec.load.speed_pinion) {
        (Some(eps), Some(n1)) if n1 > 0.0 => Some(eps * 60.0 / (n1 * z1)),
        _ if needs_speed => {
            return Err(SpecError::Missing {
                key: "load.speed_pinion (meshing_duration = contact ratio x 60 / (n1 z1))".into(),
            }
            .into())
        }
        _ => None,
    };
    let metrics = config
        .metrics
        .iter()
        .map(|m| match m {
            Metric::TransmissionError => te,
            Metric::ContactRatio => ratio,
            Metric::MeshingDuration => duration,
            Metric::ContactForce => force,
            Metric::ContactStress => sigma_h,
            Metric::HertzPressure => p0,
            Metric::Mass => Some(mass),
            Metric::MeanGearSpeed => mb(|s| s.mean_speed_rad_s[1]),
            Metric::MeanContactForce => mb(|s| s.mean_normal_force_n),
            Metric::GearSpeedRipple => mb(|s| s.gear_speed_ripple_rad_s),
        })
        .collect::<Vec<_>>();
    full["metrics"] = serde_json::Value::Object(
        config
            .metrics
            .iter()
            .zip(&metrics)
            .map(|(m, v)| (format!("{}_{}", m.name(), unit_suffix(*m)), json!(v)))
            .collect(),
    );
    Ok(Evaluated {
        metrics,
        json: full,
    })
}

/// `deg`, `s`, `n`, `mpa`, `kg` or `1` for use in field names.
pub fn unit_suffix(m: Metric) -> &'static str {
    match m.unit() {
        "-" => "1",
        "N" => "n",
        "MPa" => "mpa",
        "rad/s" => "rad_s",
        u => u,
    }
}

/// The multibody simulation of `[simulation]` at nominal mounting, its
/// summary only (no time history), and the FE table's fit when it has one;
/// a run that stops early is this point's error.
fn multibody(
    spec: &PairSpec,
) -> Result<
    (
        crate::multibody::run::Stats,
        Option<crate::multibody::fe_stiffness::FeStiffnessInfo>,
    ),
    Error,
> {
    use crate::multibody::run::{run_settings, simulate};
    let sim = &spec.simulation;
    let model = crate::multibody::setup::setup(spec, Trust::Primary)?;
    let (output_step, measure_from, m) = run_settings(spec, &model)?;
    let r = simulate(
        &model,
        m,
        model.initial_state(),
        sim.duration,
        output_step,
        measure_from,
        &|_| {},
    )
    .map_err(|e| crate::simcore::partial::integration_error(e, sim))?;
    Ok((r.stats, model.info.fe_stiffness.clone()))
}

/// Lengthwise rows the sweep's check samples per flank.
pub const CHECK_ROWS: usize = 5;

/// The lumped simulation of `[simulation]`, peaks only (no time history),
/// and where the model's numbers came from.
fn simulate(
    spec: &PairSpec,
) -> Result<
    (
        crate::dynamics::run::Peaks,
        crate::dynamics::setup::SetupInfo,
    ),
    Error,
> {
    use crate::dynamics::lumped::LumpedModel;
    use crate::dynamics::run::{max_speed, method};
    use crate::simcore::partial::integration_error;
    use crate::simcore::run::RunPlan;
    use crate::simcore::run::DEFAULT_ROWS;
    let sim = &spec.simulation;
    let s = crate::dynamics::setup::setup(spec, Trust::Primary)?;
    let duration = sim.duration;
    let output_step = sim.output_step.unwrap_or(duration / DEFAULT_ROWS);
    let w_max = max_speed(&s.drives, &s.pair, duration);
    let m = crate::simcore::budget::with_budget(
        method(sim, &s.pair, s.drives.held(), w_max, duration),
        sim,
    );
    crate::simcore::budget::check_steps(
        &m,
        sim,
        crate::dynamics::run::fastest_mode(&s.pair, s.drives.held()),
        &crate::simcore::budget::CostKeys {
            stiffness: "simulation.mesh_stiffness",
        },
    )?;
    crate::simcore::budget::check_min_step(&m, sim)?;
    let model = LumpedModel {
        pair: &s.pair,
        drives: &s.drives,
    };
    let y0 = model.initial_state();
    let plan = RunPlan {
        method: m,
        duration,
        output_step,
        keep_history: false,
    };
    let r = crate::dynamics::run::simulate(&s.pair, &s.drives, y0, &plan, 0.0, &|_| {})
        .map_err(|e| Error::Spec(integration_error(e, sim)))?;
    Ok((r.peaks, s.info))
}
