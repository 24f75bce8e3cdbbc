//! `bevelforge simulate FILE --model multibody`: sets up the model, runs
//! `[simulation]` and writes OUT/NAME/simulate/{multibody.json,
//! multibody.csv, multibody.svg}; a run the integrator cannot finish writes
//! multibody.json (`"complete": false`) and multibody.partial.csv instead
//! (`simcore::partial`) and fails with exit code 2.

use super::sim_folder::write_sim_outputs;
use crate::design::stated::Trust;
use crate::export::csv_text;
use crate::kinematics::Mounting;
use crate::multibody::bearings::MultibodyState;
use crate::multibody::run::{run_settings, simulate_partial, MultibodyRun, Stats};
use crate::multibody::setup::{setup_mounted, ModelInfo, MultibodyModel};
use crate::simcore::drives::Load;
use crate::simcore::ode::StepStats;
use crate::simcore::partial::{history_file, Completion, SimOutputs, StopNote};
use crate::spec::PairSpec;
use crate::Error;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::fmt::Write;
use std::io::IsTerminal;
use std::path::Path;

#[derive(Serialize)]
struct Summary<'a> {
    bevelforge: &'static str,
    model: &'static str,
    pair: &'a str,
    #[serde(flatten)]
    completion: Completion,
    setup: &'a ModelInfo,
    duration_s: f64,
    output_step_s: f64,
    drive: crate::simcore::drives::Drive,
    input_speed: &'a str,
    load_torque: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    input_torque: Option<&'a str>,
    #[serde(skip_serializing_if = "Load::is_torque")]
    load: Load,
    #[serde(skip_serializing_if = "Option::is_none")]
    output_speed: Option<&'a str>,
    integrator: crate::spec::IntegratorKind,
    steps: StepStats,
    results: &'a Stats,
}

/// Runs the multibody simulation of `spec` in `mounting` and writes its
/// folder under `out`; returns the text to print.
pub fn multibody_job(
    spec: &PairSpec,
    trust: Trust,
    mounting: &Mounting,
    out: &Path,
) -> Result<String, Error> {
    let outputs = multibody_outputs(spec, trust, mounting)?;
    write_sim_outputs(outputs, &out.join(&spec.name).join("simulate"))
}

/// The multibody simulation of `spec` in `mounting`, in memory: the files
/// of `NAME/simulate/` and the text to print (or why the run stopped).
pub fn multibody_outputs(
    spec: &PairSpec,
    trust: Trust,
    mounting: &Mounting,
) -> Result<SimOutputs, Error> {
    let sim = &spec.simulation;
    mounting.check_errors()?;
    let model = setup_mounted(spec, trust, mounting)?;
    let duration = sim.duration;
    let (output_step, measure_from, m) = run_settings(spec, &model)?;
    let progress = std::io::stderr().is_terminal().then(|| {
        let bar = ProgressBar::new(1000);
        bar.set_style(
            ProgressStyle::with_template(
                "{bar:40} {pos}/{len} of the run (per mille), {elapsed} elapsed, about {eta} left",
            )
            .expect("the template is valid"),
        );
        bar
    });
    let tick = |t: f64| {
        if let Some(b) = &progress {
            b.set_position((t / duration * 1000.0) as u64);
        }
    };
    let result = simulate_partial(
        &model,
        m,
        model.initial_state(),
        duration,
        output_step,
        measure_from,
        &tick,
    );
    if let Some(b) = &progress {
        b.finish_and_clear();
    }
    let compliant = model.bearings.is_some();
    let state = result.stop.as_ref().map(|s| stop_state(&model, s.t, &s.y));
    let completion = match (&result.stop, &state) {
        (Some(s), Some(state)) => Completion::stopped(&s.reason, sim, s.t, state),
        _ => Completion::complete(),
    };
    let complete = completion.complete;
    let summary = Summary {
        bevelforge: env!("CARGO_PKG_VERSION"),
        model: if compliant {
            "multibody-compliant-bearings"
        } else {
            "multibody-rigid-revolute"
        },
        pair: &spec.name,
        completion,
        setup: &model.info,
        duration_s: duration,
        output_step_s: output_step,
        drive: model.drives.drive,
        input_speed: model.drives.input_speed.text(),
        load_torque: model.drives.load_torque.text(),
        input_torque: model.drives.input_torque.as_ref().map(|e| e.text()),
        load: model.drives.load,
        output_speed: model.drives.output_speed.as_ref().map(|e| e.text()),
        integrator: sim.integrator,
        steps: result.steps,
        results: &result.stats,
    };
    let mut json = serde_json::to_string_pretty(&summary).expect("summary serialises");
    json.push('\n');
    let slots = model.table.slots();
    let csv_name = history_file("multibody", complete);
    let mut files = vec![
        ("multibody.json".to_string(), json.into_bytes()),
        (
            csv_name.clone(),
            csv(&result, slots, compliant, &model.table.fractions).into_bytes(),
        ),
    ];
    if complete {
        files.push((
            "multibody.svg".to_string(),
            crate::multibody::plot::speed_force_svg(&result, &spec.name).into_bytes(),
        ));
    }
    if let (Some(stop), Some(state)) = (&result.stop, &state) {
        let note = StopNote::new(
            &spec.name,
            stop,
            sim,
            state,
            result.samples.len(),
            &csv_name,
            "multibody.json",
        );
        return Ok(SimOutputs {
            files,
            outcome: Err(note),
        });
    }
    let s = &result.stats;
    let st = &result.steps;
    let mut msg = String::new();
    let _ = writeln!(
        msg,
        "{}: multibody, 2 rigid gears on {}, {} slices per flank, {}",
        spec.name,
        if compliant {
            "compliant bearings"
        } else {
            "revolute joints"
        },
        model.info.slices,
        model.info.force_law
    );
    if let Some(fe) = &model.info.fe_stiffness {
        let _ = writeln!(
            msg,
            "mesh stiffness from the FE table {}: mean {:.1} N/um (the contact's own {:.1}) at {:.4} N*m on the gear, spring factor {:.3} to {:.3} over {} rolls",
            fe.table,
            fe.table_mean_n_per_um,
            fe.own_mean_n_per_um,
            fe.reference_torque_n_m,
            fe.factor_range[0],
            fe.factor_range[1],
            fe.nodes
        );
    }
    let active = mounting.active();
    if !active.is_empty() {
        let list: Vec<String> = active.iter().map(|(k, v)| format!("{k} {v}")).collect();
        let _ = writeln!(
            msg,
            "mounting: {}; normal backlash {:.3} um",
            list.join(", "),
            model.info.normal_backlash_um
        );
    }
    let _ = writeln!(
        msg,
        "from {:.3} s: mean speeds {:.4} / {:.4} rad/s, ratio {:.6} (z1/z2 {:.6}, error {:.2e}), gear speed ripple {:.4} rad/s",
        s.measure_from_s,
        s.mean_speed_rad_s[0],
        s.mean_speed_rad_s[1],
        s.speed_ratio,
        s.nominal_ratio,
        s.ratio_error,
        s.gear_speed_ripple_rad_s
    );
    let _ = writeln!(
        msg,
        "normal force: mean {:.3} N, RMS {:.3} N, peak {:.3} N at {:.4} s; friction mean {:.3} N; max penetration {:.3} um",
        s.mean_normal_force_n,
        s.rms_normal_force_n,
        s.peak_normal_force_n,
        s.peak_normal_force_time_s,
        s.mean_friction_force_n,
        s.max_penetration_um
    );
    let slices: Vec<String> = s
        .slice_mean_force_n
        .iter()
        .map(|f| format!("{f:.3}"))
        .collect();
    let _ = writeln!(
        msg,
        "mean force per slice, toe to heel: {} N; centroid along the face {}",
        slices.join(" "),
        s.force_centroid
            .map_or("- (no contact)".to_string(), |c| format!(
                "{c:.3} (0 toe, 1 heel)"
            ))
    );
    if let Some(b) = &s.bearings {
        let fmt = |v: &[f64; 3]| format!("{:.3} / {:.3} / {:.3}", v[0], v[1], v[2]);
        let _ = writeln!(
            msg,
            "bearing loads x / y / z (own frames): mean pinion {} N, gear {} N; peak pinion {} N, gear {} N",
            fmt(&b.mean_load_n[0]),
            fmt(&b.mean_load_n[1]),
            fmt(&b.peak_load_n[0]),
            fmt(&b.peak_load_n[1])
        );
    }
    if let Some(t) = &s.torques {
        let _ = writeln!(
            msg,
            "mean torques: pinion {:.6} N*m (in its rotation direction), gear {:.6} N*m (against its rotation)",
            t.drive_torque_n_m, t.load_torque_n_m
        );
    }
    let _ = writeln!(
        msg,
        "steps: {} accepted, {} rejected, {} evaluations, step {:.3e} to {:.3e} s",
        st.accepted, st.rejected, st.evaluations, st.min_step_s, st.max_step_s
    );
    Ok(SimOutputs {
        files,
        outcome: Ok(msg),
    })
}

/// The state at time `t`, named as the history's columns.
fn stop_state(model: &MultibodyModel, t: f64, y: &[f64]) -> Vec<(&'static str, f64)> {
    let y: &MultibodyState = y
        .try_into()
        .expect("a stopped run keeps the multibody state");
    let c = model.contact_at(t, y);
    let [w1, w2] = model.speeds(t, y);
    let mut v = vec![
        ("pinion_angle_rad", y[0]),
        ("gear_angle_rad", y[1]),
        ("pinion_speed_rad_s", w1),
        ("gear_speed_rad_s", w2),
        ("normal_force_n", c.normal_force),
        ("max_penetration_um", c.max_penetration_um),
    ];
    if model.bearings.is_some() {
        let (_, u) = model.bearing_loads(y);
        for (name, value) in DISPLACEMENT_COLUMNS
            .iter()
            .zip(u.iter().flat_map(|u| [u.x, u.y, u.z]))
        {
            v.push((name, value * 1e6));
        }
    }
    v
}

/// Centre displacement columns (own frames), um.
const DISPLACEMENT_COLUMNS: [&str; 6] = [
    "pinion_x_um",
    "pinion_y_um",
    "pinion_z_um",
    "gear_x_um",
    "gear_y_um",
    "gear_z_um",
];

/// Bearing load columns (K u + C u', own frames), N.
const BEARING_COLUMNS: [&str; 6] = [
    "pinion_bearing_x_n",
    "pinion_bearing_y_n",
    "pinion_bearing_z_n",
    "gear_bearing_x_n",
    "gear_bearing_y_n",
    "gear_bearing_z_n",
];

fn csv(r: &MultibodyRun, slots: usize, compliant: bool, fractions: &[f64]) -> String {
    let mut header = String::from(
        "time_s,pinion_angle_rad,gear_angle_rad,pinion_speed_rad_s,gear_speed_rad_s,normal_force_n,friction_force_n,friction_torque_pinion_n_m,friction_torque_gear_n_m",
    );
    if compliant {
        for c in DISPLACEMENT_COLUMNS.iter().chain(&BEARING_COLUMNS) {
            let _ = write!(header, ",{c}");
        }
    } else {
        header.push_str(",gear_joint_reaction_x_n,gear_joint_reaction_y_n,gear_joint_reaction_z_n");
    }
    header.push_str(",max_penetration_um,drive_torque_n_m,load_torque_n_m,force_centroid");
    for j in 0..slots {
        let _ = write!(header, ",pair{j}_pinion_tooth,pair{j}_force_n");
    }
    csv_text(
        &header,
        r.samples.iter().map(|x| {
            let c = &x.contact;
            let mut row: Vec<String> = [
                x.t,
                x.angle[0],
                x.angle[1],
                x.speed[0],
                x.speed[1],
                c.normal_force,
                c.friction_force,
                c.friction_torque[0],
                c.friction_torque[1],
            ]
            .iter()
            .map(f64::to_string)
            .collect();
            if compliant {
                for u in &x.displacement {
                    row.extend([u.x * 1e6, u.y * 1e6, u.z * 1e6].map(|v| v.to_string()));
                }
                for f in &x.bearing_load {
                    row.extend([f.x, f.y, f.z].map(|v| v.to_string()));
                }
            } else {
                // The gear's joint holds it against the pinion's push (rigid joint, centroid on the axis).
                let reaction = -c.force_on_gear;
                row.extend([reaction.x, reaction.y, reaction.z].map(|v| v.to_string()));
            }
            row.extend(
                [c.max_penetration_um, x.drive_torque, x.load_torque].map(|v| v.to_string()),
            );
            row.push(
                c.force_centroid(fractions)
                    .map_or(String::new(), |t| t.to_string()),
            );
            for j in 0..slots {
                match c.pairs.get(j) {
                    Some((k, f)) => row.extend([k.to_string(), f.to_string()]),
                    None => row.extend([String::new(), String::new()]),
                }
            }
            row
        }),
    )
}
