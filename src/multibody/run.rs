//! Running the multibody model: the time history at the output interval,
//! and the summary numbers over the measuring window (means by the
//! trapezoidal rule over every accepted step) and the whole run (peaks).
//! A run the integrator cannot finish keeps what it computed
//! ([`simulate_partial`], for `simcore::partial`).

use super::bearings::MultibodyState;
use super::contact::{centroid, ContactState};
use super::setup::MultibodyModel;
use crate::geom::V3;
use crate::simcore::drives::{Drives, TorqueMeans};
use crate::simcore::ode::{IntegrationError, Method, StepStats, Stop};
use crate::simcore::run::{run_model, Dynamic, RunPlan};
use crate::spec::{PairSpec, SpecError};
use serde::Serialize;

/// One row of the time history.
#[derive(Debug, Clone)]
pub struct MultibodySample {
    /// Time, s.
    pub t: f64,
    /// The whole state (layout of `bearings`; SI units).
    pub state: MultibodyState,
    /// Rotations th1, th2, rad.
    pub angle: [f64; 2],
    /// Speeds, rad/s.
    pub speed: [f64; 2],
    /// Contact.
    pub contact: ContactState,
    /// Torque on the pinion, N m in its rotation direction (a speed-driven pinion's: the reaction).
    pub drive_torque: f64,
    /// Torque on the gear, N m against its rotation (a speed-driven gear's: the reaction).
    pub load_torque: f64,
    /// Centre displacements of pinion and gear, own frames, m (zero on rigid joints).
    pub displacement: [V3; 2],
    /// What each bearing carries, K u + C u', own frames, N (zero on rigid joints).
    pub bearing_load: [V3; 2],
}

/// Bearing numbers of a run with compliant bearings (own frames: x, y radial, z axial).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct BearingStats {
    /// Time-mean load of each member's bearing over the window, N, [pinion, gear][x, y, z].
    pub mean_load_n: [[f64; 3]; 2],
    /// Largest |load| over the whole run, N.
    pub peak_load_n: [[f64; 3]; 2],
    /// Largest |displacement| of each centre over the whole run, um.
    pub peak_displacement_um: [[f64; 3]; 2],
}

/// Summary numbers over the measuring window and the whole run.
#[derive(Debug, Clone, Serialize)]
pub struct Stats {
    /// Start of the measuring window, s.
    pub measure_from_s: f64,
    /// Mean speeds over the window, (angle change) / (time), rad/s.
    pub mean_speed_rad_s: [f64; 2],
    /// Mean gear speed / mean pinion speed.
    pub speed_ratio: f64,
    /// z1 / z2.
    pub nominal_ratio: f64,
    /// Relative error of the measured ratio against z1/z2.
    pub ratio_error: f64,
    /// Peak-to-peak gear speed over the window, rad/s.
    pub gear_speed_ripple_rad_s: f64,
    /// The same over the mean gear speed.
    pub gear_speed_ripple_relative: f64,
    /// Time-weighted mean total normal force over the window, N.
    pub mean_normal_force_n: f64,
    /// RMS total normal force over the window, N.
    pub rms_normal_force_n: f64,
    /// Largest total normal force over the whole run, N, and when, s.
    pub peak_normal_force_n: f64,
    /// Time of the peak, s.
    pub peak_normal_force_time_s: f64,
    /// Largest total normal force within the window, N.
    pub peak_normal_force_in_window_n: f64,
    /// Mean total friction force over the window, N.
    pub mean_friction_force_n: f64,
    /// Largest penetration over the run, um.
    pub max_penetration_um: f64,
    /// Time-mean normal force of each lengthwise slice over the window,
    /// toe first (at `ModelInfo::slice_fractions`), summed over teeth and flanks, N.
    pub slice_mean_force_n: Vec<f64>,
    /// Where along the face the window's mean force acts: the slices'
    /// force-weighted mean fraction, 0 toe to 1 heel; null without contact.
    pub force_centroid: Option<f64>,
    /// Bearing loads (compliant bearings only).
    pub bearings: Option<BearingStats>,
    /// Time-mean torques on both members over the window (with
    /// `input_torque` or a speed-driven gear only: left out otherwise, so
    /// earlier files keep their summaries' bytes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub torques: Option<TorqueMeans>,
}

/// A run, finished or stopped.
pub struct MultibodyRun {
    /// The time history (a stopped run's ends with its last accepted step).
    pub samples: Vec<MultibodySample>,
    /// Step statistics.
    pub steps: StepStats,
    /// Summary.
    pub stats: Stats,
    /// Where and why the run stopped before its end; `None`: it reached it.
    pub stop: Option<Stop>,
}

/// When the drives settle: the last of 2001 samples over the run where an
/// acting drive expression (`Drives::acting`: input_speed and load_torque,
/// or those of the chosen drives) still differs from its final value; half
/// the run if that leaves less than a tenth of it.
pub fn settle_time(drives: &Drives, duration: f64) -> f64 {
    let n = 2000;
    let mut last = 0.0;
    for e in drives.acting() {
        let end = e.eval(&[duration]);
        for i in 0..=n {
            let t = duration * i as f64 / n as f64;
            if (e.eval(&[t]) - end).abs() > 1e-12 * end.abs().max(1.0) {
                last = f64::max(last, duration * (i + 1) as f64 / n as f64);
            }
        }
    }
    if duration - last < 0.1 * duration {
        duration / 2.0
    } else {
        last
    }
}

/// How a run of `model` under `spec`'s `[simulation]` is stepped and
/// measured: the output interval (s; default the duration over
/// `DEFAULT_ROWS`, at most 2 million rows), the start of the measuring
/// window (s; `simulation.measure_from`, below the duration, or when the
/// drives settle) and the integrator (whose `min_step` must stay below its
/// largest step). Errors name the key, the value and what is allowed.
pub fn run_settings(
    spec: &PairSpec,
    model: &MultibodyModel,
) -> Result<(f64, f64, Method), SpecError> {
    let sim = &spec.simulation;
    let duration = sim.duration;
    let output_step = sim
        .output_step
        .unwrap_or(duration / crate::simcore::run::DEFAULT_ROWS);
    if duration / output_step > 2.0e6 {
        return Err(SpecError::OutOfRange {
            key: "simulation.output_step".into(),
            value: format!("{output_step} s"),
            allowed: format!("at least duration / 2000000 ({} s)", duration / 2.0e6),
        });
    }
    let measure_from = match sim.measure_from {
        Some(t) if t < duration => t,
        Some(t) => {
            return Err(SpecError::OutOfRange {
                key: "simulation.measure_from".into(),
                value: format!("{t} s"),
                allowed: format!("below simulation.duration ({duration} s)"),
            })
        }
        None => settle_time(&model.drives, duration),
    };
    let m = crate::simcore::budget::with_budget(super::setup::method(spec, model), sim);
    crate::simcore::budget::check_steps(
        &m,
        sim,
        super::setup::fastest_mode(model),
        &crate::simcore::budget::CostKeys {
            // With friction, the damping rate includes the friction law's
            // slope, mu N / stiction_velocity (`contact_damping_rate`): a
            // tiny stiction velocity is what makes the mode fast.
            stiffness: if sim.friction_static > 0.0 || sim.friction_dynamic > 0.0 {
                "simulation.contact_stiffness, simulation.contact_damping, simulation.stiction_velocity, simulation.bearing_stiffness_*"
            } else {
                "simulation.contact_stiffness, simulation.contact_damping, simulation.bearing_stiffness_*"
            },
        },
    )?;
    crate::simcore::budget::check_min_step(&m, sim)?;
    Ok((output_step, measure_from, m))
}

/// Trapezoidal time integrals of a vector of quantities.
struct Integrals {
    last: Option<(f64, Vec<f64>)>,
    sum: Vec<f64>,
}

impl Integrals {
    fn new(n: usize) -> Integrals {
        Integrals {
            last: None,
            sum: vec![0.0; n],
        }
    }

    fn add(&mut self, t: f64, values: Vec<f64>) {
        if let Some((t0, v0)) = &self.last {
            let h = t - t0;
            for ((s, v), w) in self.sum.iter_mut().zip(&values).zip(v0) {
                *s += 0.5 * (v + w) * h;
            }
        }
        self.last = Some((t, values));
    }
}

/// Runs `model` from `y0` over [0, duration]; an error if the integrator
/// could not reach the end ([`simulate_partial`] keeps what it did).
pub fn simulate(
    model: &MultibodyModel,
    method: Method,
    y0: MultibodyState,
    duration: f64,
    output_step: f64,
    measure_from: f64,
    progress: &dyn Fn(f64),
) -> Result<MultibodyRun, IntegrationError> {
    let r = simulate_partial(
        model,
        method,
        y0,
        duration,
        output_step,
        measure_from,
        progress,
    );
    match r.stop {
        Some(stop) => Err(stop.reason),
        None => Ok(r),
    }
}

/// [`simulate`], returning what was computed also when the integrator
/// stops early: the history (ending with the last accepted step) and the
/// numbers up to there, with [`MultibodyRun::stop`] saying where and why.
pub fn simulate_partial(
    model: &MultibodyModel,
    method: Method,
    y0: MultibodyState,
    duration: f64,
    output_step: f64,
    measure_from: f64,
    progress: &dyn Fn(f64),
) -> MultibodyRun {
    let rows = model.table.rows;
    let compliant = model.bearings.is_some();
    let mut st = Stats {
        measure_from_s: measure_from,
        mean_speed_rad_s: [0.0; 2],
        speed_ratio: 0.0,
        nominal_ratio: model.table.ratio,
        ratio_error: 0.0,
        gear_speed_ripple_rad_s: 0.0,
        gear_speed_ripple_relative: 0.0,
        mean_normal_force_n: 0.0,
        rms_normal_force_n: 0.0,
        peak_normal_force_n: 0.0,
        peak_normal_force_time_s: 0.0,
        peak_normal_force_in_window_n: 0.0,
        mean_friction_force_n: 0.0,
        max_penetration_um: 0.0,
        slice_mean_force_n: vec![0.0; rows],
        force_centroid: None,
        bearings: None,
        torques: None,
    };
    let mut peak_load = [[0.0f64; 3]; 2];
    let mut peak_disp = [[0.0f64; 3]; 2];
    let (mut w_lo, mut w_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    // Integrated over the window: F, F^2, friction, the slices, the 6
    // bearing loads and, with extended drives, the 2 torques.
    let extended = model.drives.extended();
    let mut window = Integrals::new(3 + rows + 6 + if extended { 2 } else { 0 });
    let mut start_angles: Option<(f64, [f64; 2])> = None;
    let mut end_angles = (0.0, [0.0; 2]);
    let plan = RunPlan {
        method,
        duration,
        output_step,
        keep_history: true,
    };
    let traj = run_model(
        model,
        &plan,
        &y0,
        &mut |t, y, c| {
            let y = layout(y);
            let f = c.normal_force;
            if f > st.peak_normal_force_n {
                st.peak_normal_force_n = f;
                st.peak_normal_force_time_s = t;
            }
            st.max_penetration_um = st.max_penetration_um.max(c.max_penetration_um);
            let (loads, disp) = model.bearing_loads(y);
            if compliant {
                for i in 0..2 {
                    for r in 0..3 {
                        peak_load[i][r] = peak_load[i][r].max(loads[i][r].abs());
                        peak_disp[i][r] = peak_disp[i][r].max(disp[i][r].abs() * 1e6);
                    }
                }
            }
            if t >= measure_from - 1e-12 {
                let th1 = y[0];
                if start_angles.is_none() {
                    start_angles = Some((t, [th1, y[1]]));
                }
                end_angles = (t, [th1, y[1]]);
                let w2 = model.speeds(t, y)[1];
                w_lo = w_lo.min(w2);
                w_hi = w_hi.max(w2);
                st.peak_normal_force_in_window_n = st.peak_normal_force_in_window_n.max(f);
                let mut values = vec![f, f * f, c.friction_force];
                values.extend_from_slice(&c.slice_force);
                values.extend(loads.iter().flat_map(|l| [l.x, l.y, l.z]));
                if extended {
                    values.extend([model.drive_torque(t, c), model.load_torque(t, c)]);
                }
                window.add(t, values);
            }
        },
        progress,
    );
    let mut mean_loads = [[0.0; 3]; 2];
    if let Some((t0, a0)) = start_angles {
        let span = end_angles.0 - t0;
        if span > 0.0 {
            let a1 = end_angles.1;
            let sum = &window.sum;
            st.mean_speed_rad_s = [(a1[0] - a0[0]) / span, (a1[1] - a0[1]) / span];
            st.mean_normal_force_n = sum[0] / span;
            st.rms_normal_force_n = (sum[1] / span).sqrt();
            st.mean_friction_force_n = sum[2] / span;
            st.slice_mean_force_n = sum[3..3 + rows].iter().map(|s| s / span).collect();
            for (k, s) in sum[3 + rows..3 + rows + 6].iter().enumerate() {
                mean_loads[k / 3][k % 3] = s / span;
            }
            if extended {
                st.torques = Some(TorqueMeans {
                    drive_torque_n_m: sum[3 + rows + 6] / span,
                    load_torque_n_m: sum[3 + rows + 7] / span,
                });
            }
        }
    }
    st.force_centroid = centroid(&st.slice_mean_force_n, &model.table.fractions);
    if compliant {
        st.bearings = Some(BearingStats {
            mean_load_n: mean_loads,
            peak_load_n: peak_load,
            peak_displacement_um: peak_disp,
        });
    }
    let [m1, m2] = st.mean_speed_rad_s;
    if m1 != 0.0 {
        st.speed_ratio = m2 / m1;
        st.ratio_error = st.speed_ratio / model.table.ratio - 1.0;
    }
    if w_hi >= w_lo {
        st.gear_speed_ripple_rad_s = w_hi - w_lo;
        if m2 != 0.0 {
            st.gear_speed_ripple_relative = (w_hi - w_lo) / m2.abs();
        }
    }
    MultibodyRun {
        samples: traj.rows,
        steps: traj.steps,
        stats: st,
        stop: traj.stop,
    }
}

/// The multibody layout of a state the core passes as a slice.
fn layout(y: &[f64]) -> &MultibodyState {
    y.try_into()
        .expect("the core passes states of the model's length")
}

/// The multibody model for the shared run loop: its point evaluation is
/// the contact with details, its row a [`MultibodySample`].
impl Dynamic for MultibodyModel {
    type Point = ContactState;
    type Row = MultibodySample;

    fn dim(&self) -> usize {
        super::bearings::STATE_LEN
    }

    fn deriv(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let dy: &mut MultibodyState = dy
            .try_into()
            .expect("the core passes states of the model's length");
        self.derivative(t, layout(y), dy)
    }

    fn point(&self, t: f64, y: &[f64]) -> ContactState {
        self.contact_at(t, layout(y))
    }

    fn row(&self, t: f64, y: &[f64], c: ContactState) -> MultibodySample {
        let y = layout(y);
        let (bearing_load, displacement) = self.bearing_loads(y);
        MultibodySample {
            t,
            state: *y,
            angle: [y[0], y[1]],
            speed: self.speeds(t, y),
            drive_torque: self.drive_torque(t, &c),
            load_torque: self.load_torque(t, &c),
            contact: c,
            displacement,
            bearing_load,
        }
    }
}
