//! The `[simulation]` section: drives, loads, bearings, mesh damping and
//! the integrator of `bevelforge simulate`. Expressions are kept as text
//! here and parsed when a simulation starts (`crate::simcore::expr`), so a
//! file that is only generated never fails on them.

use super::error::SpecError;
use super::file_name::FileName;
use serde::Serialize;

/// What `[simulation]` says. Units as in the file (s, N/mm, N s/mm, mm):
/// the simulation converts to SI.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulationSpec {
    /// Pinion speed as an expression of `time`, rad/s (`360d` = 360 deg/s = 60 rpm).
    pub input_speed: String,
    /// Load torque on the gear, against its rotation, as an expression of `time`, N m.
    pub load_torque: String,
    /// How the pinion is driven (unitless choice).
    pub drive: DriveKind,
    /// Torque on a torque-driven pinion, in its rotation direction, as an
    /// expression of `time`, N m; `None`: the reflected load `load_torque` z1/z2.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input_torque: Option<String>,
    /// How the gear is loaded (unitless choice).
    #[serde(skip_serializing_if = "LoadKind::is_torque")]
    pub load: LoadKind,
    /// Speed of a speed-driven gear (`load = "speed"`) as an expression of `time`, rad/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub output_speed: Option<String>,
    /// Simulated time, s.
    pub duration: f64,
    /// Interval of the written time history, s; `None`: duration / 4000.
    pub output_step: Option<f64>,
    /// Bearing stiffness of each member along its own x, y (radial) and z (axial), N/mm.
    pub bearing_stiffness: [f64; 3],
    /// Bearing damping along x, y, z, N s/mm.
    pub bearing_damping: [f64; 3],
    /// Mesh damping ratio zeta, c = 2 zeta sqrt(k m_e) (unitless).
    pub mesh_damping_ratio: f64,
    /// Mesh stiffness: one tooth pair's, N/mm, or an FE table against roll
    /// angle (`fe:PATH`); `None`: ISO 6336-1 method B on the virtual gears.
    pub mesh_stiffness: Option<MeshStiffness>,
    /// Integration method (unitless choice).
    pub integrator: IntegratorKind,
    /// Relative tolerance of the error-controlled integrator (unitless).
    pub rel_tolerance: f64,
    /// Absolute tolerance on displacements, mm (angles scaled by their arm, velocities by the highest natural frequency).
    pub abs_tolerance: f64,
    /// Steps per mesh period at least: the largest step is the mesh period over this (count, as a real).
    pub steps_per_mesh: f64,
    /// Fixed step of RK4, s; `None`: from the mesh period and the highest natural frequency.
    pub rk4_step: Option<f64>,
    /// Smallest step dopri5 may take, s (ADAMS's HMIN): a step rejected there stops the run.
    pub min_step: f64,
    /// Step budget of a run (count, as a real); `None`: the model's default
    /// (`simcore::budget`: 3 million lumped, 200 000 multibody).
    pub max_steps: Option<f64>,
    /// Multibody: rigid revolute joints, or each member's centre on bearing springs (unitless choice).
    pub bearings: BearingsKind,
    /// Multibody model: the contact force law (unitless choice).
    pub contact_law: ContactLawKind,
    /// Multibody: stiffness of one tooth pair's whole-face contact, N/mm^exponent; `None`: Hertz-derived.
    pub contact_stiffness: Option<f64>,
    /// Multibody: force exponent (IMPACT e, RecurDyn m1; the Hertz law uses 1.5) (unitless).
    pub contact_exponent: f64,
    /// Multibody: damping (IMPACT cmax, N s/mm; RecurDyn c, N s^m2/mm^(m2+m3)).
    pub contact_damping: f64,
    /// Multibody: IMPACT's penetration of full damping d, mm.
    pub contact_penetration: f64,
    /// Multibody: RecurDyn damping exponent m2 (unitless).
    pub contact_damping_exponent: f64,
    /// Multibody: RecurDyn indentation exponent m3 (unitless).
    pub contact_indentation_exponent: f64,
    /// Multibody: lengthwise slices per flank (a whole number, stored as a real).
    pub contact_slices: f64,
    /// Multibody: static friction coefficient (unitless).
    pub friction_static: f64,
    /// Multibody: dynamic friction coefficient (unitless).
    pub friction_dynamic: f64,
    /// Multibody: slip speed of full static friction, mm/s.
    pub stiction_velocity: f64,
    /// Multibody: slip speed from which the dynamic coefficient holds, mm/s.
    pub friction_transition_velocity: f64,
    /// Multibody: start of the window the summary's means cover, s; `None`: when drive and load settle.
    pub measure_from: Option<f64>,
}

impl SimulationSpec {
    /// Placeholder values only: the spec builder overwrites every field
    /// that is not an `Option` with the given value or the key's default.
    pub(crate) fn placeholder() -> Self {
        SimulationSpec {
            input_speed: String::new(),
            load_torque: String::new(),
            drive: DriveKind::Speed,
            input_torque: None,
            load: LoadKind::Torque,
            output_speed: None,
            duration: 0.0,
            output_step: None,
            bearing_stiffness: [0.0; 3],
            bearing_damping: [0.0; 3],
            mesh_damping_ratio: 0.0,
            mesh_stiffness: None,
            integrator: IntegratorKind::Dopri5,
            rel_tolerance: 0.0,
            abs_tolerance: 0.0,
            steps_per_mesh: 0.0,
            rk4_step: None,
            min_step: 0.0,
            max_steps: None,
            bearings: BearingsKind::Rigid,
            contact_law: ContactLawKind::Line,
            contact_stiffness: None,
            contact_exponent: 0.0,
            contact_damping: 0.0,
            contact_penetration: 0.0,
            contact_damping_exponent: 0.0,
            contact_indentation_exponent: 0.0,
            contact_slices: 0.0,
            friction_static: 0.0,
            friction_dynamic: 0.0,
            stiction_velocity: 0.0,
            friction_transition_velocity: 0.0,
            measure_from: None,
        }
    }
}

impl SimulationSpec {
    /// The key table's defaults (a test checks they agree).
    pub fn defaults() -> Self {
        SimulationSpec {
            input_speed: "STEP(time, 0, 0, 0.5, 360d)".into(),
            load_torque: "0".into(),
            drive: DriveKind::Speed,
            input_torque: None,
            load: LoadKind::Torque,
            output_speed: None,
            duration: 1.0,
            output_step: None,
            bearing_stiffness: [500000.0, 500000.0, 200000.0],
            bearing_damping: [0.5; 3],
            mesh_damping_ratio: 0.05,
            mesh_stiffness: None,
            integrator: IntegratorKind::Dopri5,
            rel_tolerance: 1e-6,
            abs_tolerance: 1e-6,
            steps_per_mesh: 30.0,
            rk4_step: None,
            min_step: 1e-12,
            max_steps: None,
            bearings: BearingsKind::Rigid,
            contact_law: ContactLawKind::Line,
            contact_stiffness: None,
            contact_exponent: 1.5,
            contact_damping: 0.1,
            contact_penetration: 0.01,
            contact_damping_exponent: 1.0,
            contact_indentation_exponent: 2.0,
            contact_slices: 7.0,
            friction_static: 0.0,
            friction_dynamic: 0.0,
            stiction_velocity: 100.0,
            friction_transition_velocity: 1000.0,
            measure_from: None,
        }
    }

    /// True when no key of the section changed anything.
    pub fn is_default(&self) -> bool {
        *self == SimulationSpec::defaults()
    }
}

/// What `simulation.mesh_stiffness` gives.
#[derive(Debug, Clone, PartialEq)]
pub enum MeshStiffness {
    /// One tooth pair's stiffness, N/mm (times the pairs in contact).
    Given(f64),
    /// The mesh stiffness against pinion roll that `bevelforge fe` wrote
    /// (`mesh_stiffness.csv`): `path` as written after `fe:` (relative to
    /// the parameter file); `table` once the command has read it
    /// ([`parse_fe_stiffness`]), `None` straight after parsing the spec.
    Fe {
        /// The path after `fe:`, as the file gives it (relative to the parameter file).
        path: String,
        /// The table read from it by the job layer; `None` until then.
        table: Option<FeStiffnessTable>,
    },
}

/// Serialised as the file gives it: a number or `"fe:PATH"`.
impl Serialize for MeshStiffness {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            MeshStiffness::Given(k) => s.serialize_f64(*k),
            MeshStiffness::Fe { path, .. } => s.serialize_str(&format!("fe:{path}")),
        }
    }
}

/// An FE mesh stiffness table: rows sorted by roll, rolls distinct.
#[derive(Debug, Clone, PartialEq)]
pub struct FeStiffnessTable {
    /// Pinion roll angle of each row, rad.
    pub roll_rad: Vec<f64>,
    /// Mesh stiffness of the whole mesh (all pairs in contact) at each row, N/mm.
    pub stiffness_n_per_mm: Vec<f64>,
}

impl FeStiffnessTable {
    /// The rows' mean stiffness, N/mm.
    pub fn mean(&self) -> f64 {
        self.stiffness_n_per_mm.iter().sum::<f64>() / self.stiffness_n_per_mm.len() as f64
    }

    /// The stiffness at pinion roll `roll` (rad), N/mm: linear between the
    /// rows, periodic over `period` (the mesh cycle 2 pi / z1; the rows'
    /// rolls are taken modulo it, so a table over one cycle from any start
    /// works). One row: that value everywhere.
    pub fn at(&self, roll: f64, period: f64) -> f64 {
        let n = self.roll_rad.len();
        if n == 1 {
            return self.stiffness_n_per_mm[0];
        }
        let mut rows: Vec<(f64, f64)> = self
            .roll_rad
            .iter()
            .zip(&self.stiffness_n_per_mm)
            .map(|(&r, &k)| (r.rem_euclid(period), k))
            .collect();
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        let x = roll.rem_euclid(period);
        // The interval [rows[i], rows[i+1]] holding x, wrapping past the last row.
        let i = rows.iter().rposition(|r| r.0 <= x).unwrap_or(n - 1);
        let (x0, k0) = rows[i];
        let (x1, k1) = if i + 1 < n {
            rows[i + 1]
        } else {
            (rows[0].0 + period, rows[0].1)
        };
        let x = if x < x0 { x + period } else { x };
        let span = x1 - x0;
        if span <= 0.0 {
            return k0;
        }
        k0 + (k1 - k0) * (x - x0) / span
    }
}

/// Column headers an FE stiffness table must start with (what
/// `bevelforge fe` writes; more columns may follow).
pub const FE_STIFFNESS_COLUMNS: [&str; 2] = ["pinion_roll_deg", "mesh_stiffness_n_per_um"];

/// Most rows an FE stiffness table may have (`bevelforge fe` writes at most 24).
pub const FE_STIFFNESS_MAX_ROWS: usize = 10_000;

/// The stiffness an FE table may give, N/um. ISO 6336-1:2019 (9.2) puts a
/// steel tooth pair's single stiffness c' near 14 N/(mm um) of face width;
/// 0.01 to 1e6 N/um spans plastic gears of 0.05 mm module and 1 mm face
/// up to steel ones of 70 m face with room to spare. Outside it a table is
/// a units slip or garbage: 1e308 overflowed the mesh force to NaN at t = 0,
/// 1e-300 ran to a 0.0 Hz torsional mode.
pub const FE_STIFFNESS_RANGE_N_PER_UM: (f64, f64) = (0.01, 1e6);

/// Reads the text of an FE `mesh_stiffness.csv` (`pinion_roll_deg,
/// mesh_stiffness_n_per_um[,...]`). Errors name `simulation.mesh_stiffness`,
/// the value as written (`shown`: `"fe:PATH"` and where it was looked for)
/// and what is allowed: the header, at least one row, numbers, finite rolls
/// and a stiffness within [`FE_STIFFNESS_RANGE_N_PER_UM`], distinct rolls.
/// A refusal never echoes the file's text (the path may name any readable
/// file): it gives the line and column at fault and what was expected.
pub fn parse_fe_stiffness(shown: &str, text: &str) -> Result<FeStiffnessTable, SpecError> {
    let refuse = |why: String| {
        SpecError::OutOfRange {
        key: "simulation.mesh_stiffness".into(),
        value: format!("{shown}: {why}"),
        allowed: format!(
            "a csv with the columns {} (N/um) and at least one row, as `bevelforge fe` writes mesh_stiffness.csv",
            FE_STIFFNESS_COLUMNS.join(",")
        ),
    }
    };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(refuse("the file is empty".into()));
    };
    let names: Vec<&str> = header
        .trim_start_matches('\u{feff}')
        .split(',')
        .map(str::trim)
        .collect();
    if names.len() < 2 || names[..2] != FE_STIFFNESS_COLUMNS {
        return Err(refuse(format!(
            "line 1 is not the header {}",
            FE_STIFFNESS_COLUMNS.join(",")
        )));
    }
    let mut rows: Vec<(f64, f64)> = Vec::new();
    for (i, line) in lines {
        if rows.len() == FE_STIFFNESS_MAX_ROWS {
            return Err(refuse(format!("more than {FE_STIFFNESS_MAX_ROWS} rows")));
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let number = |c: usize| -> Result<f64, SpecError> {
            let cell = cells.get(c).copied().unwrap_or("");
            cell.parse::<f64>().map_err(|_| {
                refuse(format!(
                    "line {}: {} is not a number",
                    i + 1,
                    FE_STIFFNESS_COLUMNS[c],
                ))
            })
        };
        let (roll, k) = (number(0)?, number(1)?);
        if !roll.is_finite() {
            return Err(refuse(format!(
                "line {}: pinion_roll_deg is {}",
                i + 1,
                crate::spec::error::clip_number(roll)
            )));
        }
        let (k_min, k_max) = FE_STIFFNESS_RANGE_N_PER_UM;
        if !(k_min..=k_max).contains(&k) {
            return Err(refuse(format!(
                "line {}: mesh_stiffness_n_per_um is {} (must be {k_min} to {k_max} N/um)",
                i + 1,
                crate::spec::error::clip_number(k)
            )));
        }
        rows.push((roll, k));
    }
    if rows.is_empty() {
        return Err(refuse("the file has a header but no rows".into()));
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    if let Some(w) = rows.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(refuse(format!(
            "pinion_roll_deg {} appears twice",
            crate::spec::error::clip_number(w[0].0)
        )));
    }
    Ok(FeStiffnessTable {
        roll_rad: rows.iter().map(|r| r.0.to_radians()).collect(),
        // N/um to N/mm.
        stiffness_n_per_mm: rows.iter().map(|r| r.1 * 1e3).collect(),
    })
}

/// How the pinion is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DriveKind {
    /// The pinion follows `input_speed` exactly.
    Speed,
    /// The pinion's rotation is free: it gets `input_torque`, or without
    /// it the load torque reflected.
    Torque,
}

impl FileName for DriveKind {
    const NAMES: &'static [&'static str] = &["speed", "torque"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "speed" => Some(Self::Speed),
            "torque" => Some(Self::Torque),
            _ => None,
        }
    }
}

/// How the gear is loaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LoadKind {
    /// The gear carries `load_torque` against its rotation.
    Torque,
    /// The gear follows `output_speed` exactly; its torque is an output.
    Speed,
}

impl LoadKind {
    /// For serde: the default is left out of serialised specs, so files
    /// without the key keep the bytes of their earlier outputs.
    fn is_torque(&self) -> bool {
        *self == LoadKind::Torque
    }
}

impl FileName for LoadKind {
    const NAMES: &'static [&'static str] = &["torque", "speed"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "torque" => Some(Self::Torque),
            "speed" => Some(Self::Speed),
            _ => None,
        }
    }
}

/// Refuses drive and load keys that do not apply to the chosen drives, or
/// a drive that lacks its expression: each combination that is refused
/// names every key involved (exit code 2), as `pair.thickness_factor` with
/// a standard tooth system is. `given(key)` says whether the input gave a
/// key that has a default (`input_speed`, `load_torque`): a default that
/// does not apply is no error, a given value is.
pub(crate) fn check_drives(
    sim: &SimulationSpec,
    given: &dyn Fn(&str) -> bool,
) -> Result<(), SpecError> {
    let refuse = |keys: &str, message: String| {
        Err(SpecError::Inconsistent {
            keys: keys.into(),
            message,
        })
    };
    let pinion_free = sim.drive == DriveKind::Torque;
    let gear_driven = sim.load == LoadKind::Speed;
    if !pinion_free && sim.input_torque.is_some() {
        return refuse(
            "simulation.input_torque, simulation.drive",
            "input_torque acts on a torque-driven pinion only; with drive = \"speed\" the pinion follows input_speed and its torque is an output (drop input_torque or set drive = \"torque\")".into(),
        );
    }
    if !gear_driven && sim.output_speed.is_some() {
        return refuse(
            "simulation.output_speed, simulation.load",
            "output_speed drives a speed-driven gear only; with load = \"torque\" the gear carries load_torque (drop output_speed or set load = \"speed\")".into(),
        );
    }
    if !gear_driven {
        return Ok(());
    }
    if sim.output_speed.is_none() {
        return refuse(
            "simulation.output_speed, simulation.load",
            "load = \"speed\" needs output_speed, the gear's speed (rad/s, an expression of time)"
                .into(),
        );
    }
    if given("simulation.load_torque") {
        return refuse(
            "simulation.load_torque, simulation.load",
            "with load = \"speed\" the gear follows output_speed and its torque is an output: load_torque does not apply (drop it or set load = \"torque\")".into(),
        );
    }
    if pinion_free && sim.input_torque.is_none() {
        return refuse(
            "simulation.input_torque, simulation.drive, simulation.load",
            "a torque-driven pinion against a speed-driven gear needs input_torque (N*m, an expression of time): there is no load_torque to reflect".into(),
        );
    }
    if pinion_free && given("simulation.input_speed") {
        return refuse(
            "simulation.input_speed, simulation.drive, simulation.load",
            "with drive = \"torque\" and load = \"speed\" the pinion starts at output_speed(0) z2/z1: input_speed does not apply (drop it)".into(),
        );
    }
    Ok(())
}

/// How the multibody model holds each member.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum BearingsKind {
    /// Revolute joints fixed in space: the rotations are the only freedoms.
    Rigid,
    /// Each member's centre on springs and dampers along its own x, y, z
    /// (`bearing_stiffness_*`, `bearing_damping_*`), as the lumped model's.
    Compliant,
}

impl FileName for BearingsKind {
    const NAMES: &'static [&'static str] = &["rigid", "compliant"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "rigid" => Some(Self::Rigid),
            "compliant" => Some(Self::Compliant),
            _ => None,
        }
    }
}

/// Contact force law of the multibody model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactLawKind {
    /// ADAMS IMPACT: k x^e + STEP(x, 0, 0, d, cmax) x'.
    Impact,
    /// RecurDyn: k x^m1 + c sign(x') |x'|^m2 x^m3.
    Recurdyn,
    /// IMPACT form with e = 1.5 and k from Hertz (4/3 E* sqrt(R)) unless given.
    Hertz,
    /// Line contact (Johnson) in series with ISO 6336-1's bending and
    /// foundation compliance, per slice (`multibody::forces`).
    Line,
}

impl FileName for ContactLawKind {
    const NAMES: &'static [&'static str] = &["impact", "recurdyn", "hertz", "line"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "impact" => Some(Self::Impact),
            "recurdyn" => Some(Self::Recurdyn),
            "hertz" => Some(Self::Hertz),
            "line" => Some(Self::Line),
            _ => None,
        }
    }
}

/// Integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntegratorKind {
    /// Dormand-Prince 5(4), error-controlled.
    Dopri5,
    /// Classical 4th-order Runge-Kutta, fixed step.
    Rk4,
}

impl FileName for IntegratorKind {
    const NAMES: &'static [&'static str] = &["dopri5", "rk4"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "dopri5" => Some(Self::Dopri5),
            "rk4" => Some(Self::Rk4),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_the_key_tables() {
        let spec = crate::spec::parse_toml(
            "[pair]\nteeth_pinion = 12\nteeth_gear = 12\nmodule = 5\nface_width = 10\n",
        )
        .unwrap();
        assert!(spec.simulation.is_default(), "{:?}", spec.simulation);
        let given = crate::spec::parse_toml(
            "[pair]\nteeth_pinion = 12\nteeth_gear = 12\nmodule = 5\nface_width = 10\n[simulation]\nload_torque = 50\ninput_speed = \" 60*6d \"\ndrive = \"torque\"\n",
        )
        .unwrap();
        assert_eq!(given.simulation.load_torque, "50");
        assert_eq!(given.simulation.input_speed, "60*6d");
        assert_eq!(given.simulation.drive, DriveKind::Torque);
        assert!(!given.simulation.is_default());
    }

    #[test]
    fn each_member_may_be_speed_or_torque_driven() {
        let parse = |sim: &str| {
            crate::spec::parse_toml(&format!(
                "[pair]\nteeth_pinion = 12\nteeth_gear = 24\nmodule = 5\nface_width = 10\n[simulation]\n{sim}"
            ))
        };
        // The four combinations, each with the keys it needs.
        for sim in [
            "drive = \"speed\"\nload_torque = \"5\"",
            "drive = \"torque\"\ninput_torque = \"3\"\nload_torque = \"5\"",
            "drive = \"torque\"\ninput_torque = \"-3\"\nload = \"speed\"\noutput_speed = \"10\"",
            "drive = \"speed\"\ninput_speed = \"20\"\nload = \"speed\"\noutput_speed = \"10\"",
        ] {
            let spec = parse(sim).unwrap_or_else(|e| panic!("{sim}: {e}"));
            assert!(!spec.simulation.is_default());
        }
        let given = parse(
            "drive = \"torque\"\ninput_torque = \" 3*time \"\nload = \"speed\"\noutput_speed = 10",
        )
        .unwrap();
        assert_eq!(given.simulation.input_torque.as_deref(), Some("3*time"));
        assert_eq!(given.simulation.output_speed.as_deref(), Some("10"));
        assert_eq!(given.simulation.load, LoadKind::Speed);
        // A key that does not apply is refused naming it and the choice.
        for (sim, keys) in [
            (
                "input_torque = \"3\"",
                "simulation.input_torque, simulation.drive",
            ),
            (
                "output_speed = \"3\"",
                "simulation.output_speed, simulation.load",
            ),
            (
                "load = \"speed\"",
                "simulation.output_speed, simulation.load",
            ),
            (
                "load = \"speed\"\noutput_speed = \"3\"\nload_torque = \"0\"",
                "simulation.load_torque, simulation.load",
            ),
        ] {
            match parse(sim) {
                Err(SpecError::Inconsistent { keys: k, .. }) => assert_eq!(k, keys, "{sim}"),
                other => panic!("{sim}: {other:?}"),
            }
        }
    }
}
