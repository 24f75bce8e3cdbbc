//! `bevelforge simulate FILE --model lumped`: sets up the lumped model of
//! the pair, runs `[simulation]` and (with `--sweep`) the speed sweep, and
//! writes OUT/NAME/simulate/{lumped.json, lumped.csv, mesh_force.svg,
//! sweep.csv, sweep.svg}.

use super::sim_folder::write_sim_outputs;
use crate::design::stated::Trust;
use crate::dynamics::lumped::{LumpedModel, LumpedState};
use crate::dynamics::plot::{force_svg, sweep_svg};
use crate::dynamics::run::{max_speed, method, simulate_partial, LumpedRun};
use crate::dynamics::setup::{setup, LumpedSetup};
use crate::dynamics::sweep::{sweep, SweepPoint, SweepRange};
use crate::export::csv_text;
use crate::simcore::budget::check_min_step;
use crate::simcore::drives::{Drives, Load, TorqueMeans};
use crate::simcore::partial::{history_file, integration_error, Completion, SimOutputs, StopNote};
use crate::simcore::run::{RunPlan, DEFAULT_ROWS};
use crate::spec::{PairSpec, SpecError};
use crate::Error;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::fmt::Write;
use std::io::IsTerminal;
use std::path::Path;

/// The summary numbers of the run.
#[derive(Debug, Clone, Serialize)]
struct RunSummary {
    duration_s: f64,
    output_step_s: f64,
    drive: crate::simcore::drives::Drive,
    input_speed: String,
    load_torque: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    input_torque: Option<String>,
    #[serde(skip_serializing_if = "Load::is_torque")]
    load: Load,
    #[serde(skip_serializing_if = "Option::is_none")]
    output_speed: Option<String>,
    integrator: crate::spec::IntegratorKind,
    steps: crate::simcore::ode::StepStats,
    /// |mesh load on the gear| at its largest over the run / l2, N
    /// (`Drives::mesh_gear_torque`: the load torque, or with a speed-driven
    /// gear the pinion's torque reflected; 0 with both speed-driven).
    static_mesh_force_n: f64,
    peaks: crate::dynamics::run::Peaks,
    /// Mean torques on both members (with input_torque or load = speed only).
    #[serde(skip_serializing_if = "Option::is_none")]
    mean_torques: Option<TorqueMeans>,
    /// Largest force on the loaded flanks / static (max F, or -min F under a
    /// negative static load); null without load.
    dynamic_factor: Option<f64>,
    mesh_frequency_at_end_hz: f64,
}

#[derive(Serialize)]
struct Summary<'a> {
    bevelforge: &'static str,
    model: &'static str,
    pair: &'a str,
    #[serde(flatten)]
    completion: Completion,
    setup: &'a crate::dynamics::setup::SetupInfo,
    run: RunSummary,
    sweep: Option<&'a [SweepPoint]>,
}

fn bar(len: u64, what: &str) -> Option<ProgressBar> {
    std::io::stderr().is_terminal().then(|| {
        let bar = ProgressBar::new(len);
        let style = ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {what}, {{elapsed}} elapsed, about {{eta}} left"
        ))
        .expect("the template is valid");
        bar.set_style(style);
        bar
    })
}

/// The dynamic model `simulate` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DynamicModel {
    /// The 8-DOF lumped-parameter model (`crate::dynamics`).
    Lumped,
    /// Two rigid gears with penalty contact on the exact flanks (`crate::multibody`).
    Multibody,
}

/// What `bevelforge simulate` was asked for beyond the parameter file.
#[derive(Debug, Clone, Copy)]
pub struct SimulateRequest {
    /// The model.
    pub model: DynamicModel,
    /// The speed sweep (lumped model only).
    pub sweep: Option<SweepRange>,
    /// Mounting errors, mm and rad (multibody model only).
    pub mounting: crate::kinematics::Mounting,
    /// Which values the geometry is built from.
    pub trust: Trust,
    /// Where the `fe:` path may lead (`--allow-outside-paths`).
    pub paths: crate::input::Paths,
}

/// `bevelforge simulate FILE`: refuses options the chosen model cannot
/// take, runs it and writes `out/NAME/simulate/`; returns the text to print.
pub fn simulate_job(file: &Path, req: &SimulateRequest, out: &Path) -> Result<String, Error> {
    let spec = crate::input::read_spec(file)?;
    crate::input::require_section(file, "simulation", "simulate")?;
    let spec = crate::input::read_fe_stiffness(spec, file, req.paths)?;
    match req.model {
        DynamicModel::Lumped => {
            if !req.mounting.active().is_empty() {
                let names: Vec<String> = req
                    .mounting
                    .active()
                    .iter()
                    .map(|(k, v)| format!("--{} {v}", k.replace('_', "-")))
                    .collect();
                return Err(SpecError::Inconsistent {
                    keys: "--offset, --pinion-axial, --gear-axial, --shaft-angle-error, --model".into(),
                    message: format!(
                        "the lumped model has the nominal mounting only ({} given); use --model multibody or drop them",
                        names.join(", ")
                    ),
                }
                .into());
            }
            lumped_job(&spec, req.trust, req.sweep, out)
        }
        DynamicModel::Multibody => match req.sweep {
            Some(_) => Err(SpecError::Inconsistent {
                keys: "--sweep, --model".into(),
                message: "--sweep runs the lumped model only; drop it or use --model lumped".into(),
            }
            .into()),
            None => super::simulate_multibody::multibody_job(&spec, req.trust, &req.mounting, out),
        },
    }
}

/// Runs the lumped simulation of `spec` and writes its folder under `out`;
/// returns the text to print.
pub fn lumped_job(
    spec: &PairSpec,
    trust: Trust,
    sweep_range: Option<SweepRange>,
    out: &Path,
) -> Result<String, Error> {
    let outputs = lumped_outputs(spec, trust, sweep_range)?;
    write_sim_outputs(outputs, &out.join(&spec.name).join("simulate"))
}

/// The lumped simulation of `spec` in memory: the files of `NAME/simulate/`
/// and the text to print (or why the run stopped). No file is touched.
pub fn lumped_outputs(
    spec: &PairSpec,
    trust: Trust,
    sweep_range: Option<SweepRange>,
) -> Result<SimOutputs, Error> {
    let sim = &spec.simulation;
    let LumpedSetup {
        pair,
        drives,
        info,
        design: _,
    } = setup(spec, trust)?;
    let duration = sim.duration;
    let output_step = sim.output_step.unwrap_or(duration / DEFAULT_ROWS);
    let rows = duration / output_step;
    if rows > 2.0e6 {
        return Err(SpecError::OutOfRange {
            key: "simulation.output_step".into(),
            value: format!("{output_step} s"),
            allowed: format!("at least duration / 2000000 ({} s)", duration / 2.0e6),
        }
        .into());
    }
    if let Some(range) = &sweep_range {
        sweep_applies(&drives)?;
        crate::dynamics::sweep::check_budget(
            &pair,
            sim,
            &drives,
            drives.load_torque.eval(&[duration]),
            range,
            info.torsional_frequency_hz,
        )?;
    }
    let w_max = max_speed(&drives, &pair, duration);
    let m = crate::simcore::budget::with_budget(
        method(sim, &pair, drives.held(), w_max, duration),
        sim,
    );
    crate::simcore::budget::check_steps(
        &m,
        sim,
        crate::dynamics::run::fastest_mode(&pair, drives.held()),
        &crate::simcore::budget::CostKeys {
            stiffness: "simulation.mesh_stiffness",
        },
    )?;
    check_min_step(&m, sim)?;
    let model = LumpedModel {
        pair: &pair,
        drives: &drives,
    };
    let y0 = model.initial_state();
    let progress = bar(1000, "of the run (per mille)");
    let tick = |t: f64| {
        if let Some(b) = &progress {
            b.set_position((t / duration * 1000.0) as u64);
        }
    };
    let plan = RunPlan {
        method: m,
        duration,
        output_step,
        keep_history: true,
    };
    let result: LumpedRun = simulate_partial(&pair, &drives, y0, &plan, 0.0, &tick);
    if let Some(b) = &progress {
        b.finish_and_clear();
    }
    let signed_static = static_mesh_force(&drives, &pair, duration);
    let static_force = signed_static.abs();
    let w_end = model.pinion_speed(duration, &result.samples.last().map_or(y0, |s| s.y));
    let summary_run = RunSummary {
        duration_s: duration,
        output_step_s: output_step,
        drive: drives.drive,
        input_speed: drives.input_speed.text().into(),
        load_torque: drives.load_torque.text().into(),
        input_torque: drives.input_torque.as_ref().map(|e| e.text().into()),
        load: drives.load,
        output_speed: drives.output_speed.as_ref().map(|e| e.text().into()),
        integrator: sim.integrator,
        steps: result.stats,
        static_mesh_force_n: static_force,
        peaks: result.peaks,
        mean_torques: result.torques,
        dynamic_factor: (static_force > 0.0).then(|| {
            // The loaded flanks' largest force: the coast flanks' when the
            // static load is negative (a gear driving the pinion).
            if signed_static < 0.0 {
                -result.peaks.min_force_n / static_force
            } else {
                result.peaks.max_force_n / static_force
            }
        }),
        mesh_frequency_at_end_hz: pair.pinion_teeth as f64 * w_end.abs() / std::f64::consts::TAU,
    };

    if let Some(stop) = &result.stop {
        // Keep what was computed: the history up to the last accepted step,
        // marked partial, and the summary saying where and why it stopped.
        let state = stop_state(&model, stop.t, &stop.y);
        let summary = Summary {
            bevelforge: env!("CARGO_PKG_VERSION"),
            model: "lumped-8dof",
            pair: &spec.name,
            completion: Completion::stopped(&stop.reason, sim, stop.t, &state),
            setup: &info,
            run: summary_run,
            sweep: None,
        };
        let mut json = serde_json::to_string_pretty(&summary).expect("summary serialises");
        json.push('\n');
        let csv_name = history_file("lumped", false);
        let files = vec![
            ("lumped.json".to_string(), json.into_bytes()),
            (csv_name.clone(), history_csv(&result).into_bytes()),
        ];
        let note = StopNote::new(
            &spec.name,
            stop,
            sim,
            &state,
            result.samples.len(),
            &csv_name,
            "lumped.json",
        );
        return Ok(SimOutputs {
            files,
            outcome: Err(note),
        });
    }

    let points = match &sweep_range {
        Some(range) => {
            let load = drives.load_torque.eval(&[duration]);
            if load == 0.0 {
                return Err(SpecError::OutOfRange {
                    key: "simulation.load_torque".into(),
                    value: format!("\"{}\" (0 N*m at the end of the run)", drives.load_torque.text()),
                    allowed: "a non-zero load at time = simulation.duration for --sweep (the dynamic factor divides by the static mesh force)".into(),
                }
                .into());
            }
            let progress = bar(range.points as u64, "speeds");
            let tick = || {
                if let Some(b) = &progress {
                    b.inc(1);
                }
            };
            let points = sweep(
                &pair,
                sim,
                &drives,
                load,
                range,
                info.torsional_frequency_hz,
                &tick,
            )
            .map_err(|e| integration_error(e, sim))?;
            if let Some(b) = &progress {
                b.finish_and_clear();
            }
            Some(points)
        }
        None => None,
    };

    let summary = Summary {
        bevelforge: env!("CARGO_PKG_VERSION"),
        model: "lumped-8dof",
        pair: &spec.name,
        completion: Completion::complete(),
        setup: &info,
        run: summary_run.clone(),
        sweep: points.as_deref(),
    };
    let mut json = serde_json::to_string_pretty(&summary).expect("summary serialises");
    json.push('\n');
    let mut files = vec![
        ("lumped.json".to_string(), json.into_bytes()),
        (
            history_file("lumped", true),
            history_csv(&result).into_bytes(),
        ),
        (
            "mesh_force.svg".to_string(),
            force_svg(&result.samples, static_force, &spec.name).into_bytes(),
        ),
    ];
    if let Some(p) = &points {
        files.push(("sweep.csv".to_string(), sweep_csv(p).into_bytes()));
        files.push((
            "sweep.svg".to_string(),
            sweep_svg(p, info.torsional_frequency_hz, &spec.name).into_bytes(),
        ));
    }
    let mut msg = String::new();
    let r = &summary_run;
    let _ = writeln!(
        msg,
        "{}: lumped 8-DOF, mesh stiffness {:.1} N/um per pair ({}), mean {:.1} N/um, contact ratio {:.3}, torsional mode {:.1} Hz",
        spec.name,
        info.pair_stiffness_n_per_um,
        info.stiffness_source,
        info.mean_mesh_stiffness_n_per_um,
        info.contact_ratio_measured,
        info.torsional_frequency_hz
    );
    let _ = writeln!(
        msg,
        "mesh force: max {:.2} N, min {:.2} N, mean {:.2} N; static {:.2} N; dynamic factor {}",
        r.peaks.max_force_n,
        r.peaks.min_force_n,
        r.peaks.mean_force_n,
        r.static_mesh_force_n,
        r.dynamic_factor
            .map_or("- (no load)".to_string(), |k| format!("{k:.4}"))
    );
    let _ = writeln!(
        msg,
        "steps: {} accepted, {} rejected, {} evaluations, step {:.3e} to {:.3e} s",
        r.steps.accepted,
        r.steps.rejected,
        r.steps.evaluations,
        r.steps.min_step_s,
        r.steps.max_step_s
    );
    if let Some(p) = &points {
        if let Some(peak) = p
            .iter()
            .max_by(|a, b| a.dynamic_factor.total_cmp(&b.dynamic_factor))
        {
            let _ = writeln!(
                msg,
                "sweep: {} speeds, largest dynamic factor {:.3} at {:.0} rpm (mesh {:.1} Hz)",
                p.len(),
                peak.dynamic_factor,
                peak.speed_rpm,
                peak.mesh_frequency_hz
            );
        }
    }
    if let Some(t) = &r.mean_torques {
        let _ = writeln!(
            msg,
            "mean torques: pinion {:.6} N*m (in its rotation direction), gear {:.6} N*m (against its rotation)",
            t.drive_torque_n_m, t.load_torque_n_m
        );
    }
    Ok(SimOutputs {
        files,
        outcome: Ok(msg),
    })
}

/// The mesh load on the gear at its largest |value| over 2001 samples of
/// the run (the first such), / l2, N: negative when it loads the coast flanks.
fn static_mesh_force(drives: &Drives, pair: &crate::dynamics::lumped::Pair, duration: f64) -> f64 {
    let ratio = pair.arm[0] / pair.arm[1];
    (0..=2000)
        .map(|i| drives.mesh_gear_torque(duration * i as f64 / 2000.0, ratio, pair.inertia))
        .fold(
            0.0,
            |best: f64, q| if q.abs() > best.abs() { q } else { best },
        )
        / pair.arm[1]
}

/// Refuses `--sweep` for drives it cannot hold steady: each point runs at
/// a constant pinion speed under the load the run ends with, which needs a
/// torque-loaded gear and, for a torque-driven pinion, the reflected load.
fn sweep_applies(drives: &Drives) -> Result<(), SpecError> {
    let refuse = |keys: &str, message: &str| {
        Err(SpecError::Inconsistent {
            keys: keys.into(),
            message: message.into(),
        })
    };
    if drives.gear_motion().is_some() {
        return refuse(
            "--sweep, simulation.load",
            "the speed sweep loads the gear with load_torque at each pinion speed; with load = \"speed\" it has no load to hold (drop --sweep or set load = \"torque\")",
        );
    }
    if drives.input_torque.is_some() {
        return refuse(
            "--sweep, simulation.input_torque",
            "the speed sweep holds each pinion speed steady under the reflected load; an input_torque would speed it up or slow it down (drop --sweep or input_torque)",
        );
    }
    Ok(())
}

/// The state at time `t`, named as the history's columns.
fn stop_state(model: &LumpedModel, t: f64, y: &[f64]) -> Vec<(&'static str, f64)> {
    let y: &LumpedState = y.try_into().expect("a stopped run keeps the lumped state");
    let w = model.speeds(t, y);
    let m = model.pair.mesh_state(y, w);
    vec![
        ("pinion_roll_deg", y[3].to_degrees()),
        ("gear_roll_deg", y[7].to_degrees()),
        ("pinion_speed_rad_s", w[0]),
        ("gear_speed_rad_s", w[1]),
        ("mesh_force_n", m.force),
        ("mesh_deflection_um", m.delta * 1e6),
        ("pinion_x_um", y[0] * 1e6),
        ("pinion_y_um", y[1] * 1e6),
        ("pinion_z_um", y[2] * 1e6),
        ("gear_x_um", y[4] * 1e6),
        ("gear_y_um", y[5] * 1e6),
        ("gear_z_um", y[6] * 1e6),
    ]
}

fn history_csv(r: &LumpedRun) -> String {
    csv_text(
        "time_s,pinion_roll_deg,pinion_speed_rad_s,gear_speed_rad_s,mesh_force_n,dte_um,mesh_deflection_um,mesh_stiffness_n_per_um,te_excitation_um,pinion_x_um,pinion_y_um,pinion_z_um,gear_x_um,gear_y_um,gear_z_um,drive_torque_n_m,load_torque_n_m",
        r.samples.iter().map(|x| {
            let y = &x.y;
            [
                x.t,
                y[3].to_degrees(),
                x.w1,
                x.w2,
                x.force,
                x.dte * 1e6,
                x.delta * 1e6,
                x.stiffness * 1e-6,
                x.excitation * 1e6,
                y[0] * 1e6,
                y[1] * 1e6,
                y[2] * 1e6,
                y[4] * 1e6,
                y[5] * 1e6,
                y[6] * 1e6,
                x.drive_torque,
                x.load_torque,
            ]
            .iter()
            .map(f64::to_string)
            .collect()
        }),
    )
}

fn sweep_csv(points: &[SweepPoint]) -> String {
    csv_text(
        "speed_rpm,mesh_frequency_hz,dynamic_factor,max_force_n,min_force_n,dte_peak_to_peak_um,settle_s,window_s,steps",
        points.iter().map(|p| {
            vec![
                p.speed_rpm.to_string(),
                p.mesh_frequency_hz.to_string(),
                p.dynamic_factor.to_string(),
                p.max_force_n.to_string(),
                p.min_force_n.to_string(),
                p.dte_peak_to_peak_um.to_string(),
                p.settle_s.to_string(),
                p.window_s.to_string(),
                p.steps.to_string(),
            ]
        }),
    )
}
