//! The command line: one argument struct per subcommand (clap derive), and
//! `run`, which the binary and the tests both call. It parses and hands
//! each subcommand to its job (`crate::jobs`); it computes nothing itself.

use crate::design::stated::Trust;
use crate::input::read_spec;
use crate::jobs;
use crate::jobs::generate::DEFAULT_TEMPLATE;
use crate::Error;
use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

/// Parses the command line; on a usage error prints clap's message with
/// the value at fault cut by [`crate::spec::clip`] (a 3000-character
/// `--write` is not echoed whole) and exits with clap's code (2).
pub fn parse_args() -> Cli {
    use clap::error::{ContextKind, ContextValue};
    match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            if let Some(ContextValue::String(value)) = e.get(ContextKind::InvalidValue) {
                let cut = crate::spec::clip(value);
                if cut.len() < value.len() {
                    eprint!("{}", e.render().to_string().replace(value.as_str(), &cut));
                    std::process::exit(e.exit_code());
                }
            }
            e.exit()
        }
    }
}

/// Exact straight bevel gear pairs: STEP, STL and reports from a parameter file.
#[derive(Debug, Parser)]
#[command(name = "bevelforge", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Build both members and write OUT/NAME/: pinion.step, gear.step,
    /// pair.step, pinion.stl, gear.stl, pair.3mf, report.json and the
    /// drawings pinion.svg and gear.svg (or the files --write names).
    Generate(GenerateArgs),
    /// Print the pair's derived numbers (cones, addenda, thickness, virtual gears).
    Explain(ExplainArgs),
    /// Print every parameter-file key with its unit, default and allowed range.
    Keys(KeysArgs),
    /// Roll the assembled pair on its exact flanks: contact, transmission
    /// error, backlash, clearances and interference; writes OUT/NAME/check/.
    Check(CheckArgs),
    /// Simulate the pair's dynamics under [simulation]'s drives and load
    /// (lumped 8-DOF model, or multibody with penalty contact on the exact
    /// flanks); writes OUT/NAME/simulate/.
    Simulate(SimulateArgs),
    /// Build every pair of a table (CSV rows or TOML [[row]] tables) in
    /// parallel into OUT/NAME/, with OUT/batch-summary.{csv,json}.
    Batch(BatchArgs),
    /// Rate the pair under its [load]: ISO 10300 method B, AGMA 2003 and
    /// Hertz on the exact flanks; with --out also writes OUT/NAME/stress.json.
    Stress(StressArgs),
    /// Loaded tooth contact analysis under [load]: pressure on the flanks,
    /// load sharing and loaded transmission error over one mesh cycle;
    /// writes OUT/NAME/ltca/.
    Ltca(LtcaArgs),
    /// Finite-element contact analysis under [load], solved by CalculiX
    /// (ccx): contact pressure, load sharing, root stress, loaded TE and mesh
    /// stiffness at roll positions over one mesh cycle; writes OUT/NAME/fe/.
    Fe(FeArgs),
    /// Sweep one to three parameters over a grid ([sweep]): every point's
    /// check / stress / simulate metrics, response surfaces, optimum and
    /// Pareto front; writes OUT/NAME/sweep/.
    Sweep(SweepArgs),
}

/// Arguments of `sweep`: either a parameter file to run, or `merge`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct SweepArgs {
    /// `merge`: join shard summaries.
    #[command(subcommand)]
    pub action: Option<SweepAction>,
    /// Parameter file (TOML) with a [sweep] section.
    #[arg(required = true)]
    pub file: Option<PathBuf>,
    /// Folder that receives NAME/sweep/.
    #[arg(long, default_value = "output")]
    pub out: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub jobs: Option<u32>,
    /// Run only shard I of N (1-based): points p (0-based) with p % N == I-1;
    /// `auto`: I and N from a Slurm array or a Kubernetes Indexed Job.
    #[arg(long, value_name = "I/N|auto")]
    pub shard: Option<crate::batch::ShardChoice>,
    /// Let paths inside the input (`simulation.mesh_stiffness = "fe:PATH"`)
    /// lead outside its folder (absolute, `..`, or a symbolic link out).
    #[arg(long)]
    pub allow_outside_paths: bool,
}

/// Subcommands of `sweep`.
#[derive(Debug, Subcommand)]
pub enum SweepAction {
    /// Merge shard summaries (summary.shard-I-of-N.json) and write the
    /// summary, surfaces, plots and report.
    Merge(SweepMergeArgs),
}

/// Arguments of `sweep merge`.
#[derive(Debug, clap::Args)]
pub struct SweepMergeArgs {
    /// The shards' summaries.
    #[arg(required = true, value_name = "SUMMARY.json")]
    pub summaries: Vec<PathBuf>,
    /// Folder that receives the merged files (default: the first summary's folder).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Arguments of `ltca`.
#[derive(Debug, clap::Args)]
pub struct LtcaArgs {
    /// Parameter file (TOML) with a [load] section.
    pub file: PathBuf,
    /// Folder that receives NAME/ltca/.
    #[arg(long, default_value = "output")]
    pub out: PathBuf,
    /// Roll positions over one mesh cycle (one pinion pitch).
    #[arg(long, default_value_t = 20)]
    pub positions: usize,
    /// Cells per tooth pair, ALONGxACROSS (face x profile).
    #[arg(long, default_value = "40x20", value_name = "NXxNY")]
    pub grid: String,
    /// The half-space alone, without tooth bending (as Hertz theory).
    #[arg(long)]
    pub half_space_only: bool,
    /// Mounting errors.
    #[command(flatten)]
    pub mounting: MountingArgs,
    /// Use the stated values instead of refusing a contradicting table.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
}

/// Arguments of `fe`.
#[derive(Debug, clap::Args)]
pub struct FeArgs {
    /// Parameter file (TOML) with a [load] section.
    pub file: PathBuf,
    /// Folder that receives NAME/fe/.
    #[arg(long, default_value = "output")]
    pub out: PathBuf,
    /// Teeth per member around the contact.
    #[arg(long, default_value_t = 3)]
    pub teeth: usize,
    /// Roll positions over one mesh cycle (one pinion pitch).
    #[arg(long, default_value_t = 5)]
    pub positions: usize,
    /// Solve one position at this pinion roll, degrees (the roll of the
    /// TCA and of `--positions`, whose first position is 0), instead of
    /// `--positions`.
    #[arg(
        long,
        value_name = "DEG",
        conflicts_with = "positions",
        allow_hyphen_values = true
    )]
    pub roll: Option<f64>,
    /// Mesh level: coarse, medium or fine (element counts in the README).
    #[arg(long, default_value = "medium")]
    pub mesh: String,
    /// Also keep each position's .inp and ccx's .frd and .dat.
    #[arg(long)]
    pub keep: bool,
    /// Coulomb friction coefficient of the contact, 0 to 0.5 (overrides
    /// the file's fe.friction).
    #[arg(long, value_name = "MU")]
    pub friction: Option<f64>,
    /// Transient run: the static step at the first position, then one
    /// *DYNAMIC step over the positions at load.speed_pinion (README, FE).
    #[arg(long)]
    pub dynamic: bool,
    /// Increments of the transient at full speed (default: --positions,
    /// one mesh cycle).
    #[arg(long, value_name = "N")]
    pub dynamic_increments: Option<usize>,
    /// Elements up each fillet: the mesh level's count times N, 1 to 4,
    /// independent of the contact band (root stress convergence).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub fillet_refine: usize,
    /// Root stress study: the first position also at 2 and 4 times the
    /// fillet's elements, Richardson's extrapolation and the grid
    /// convergence index (fe.json `root_stress_gci`).
    #[arg(long)]
    pub root_study: bool,
    /// Mounting errors.
    #[command(flatten)]
    pub mounting: MountingArgs,
    /// Use the stated values instead of refusing a contradicting table.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
}

/// Arguments of `stress`.
#[derive(Debug, clap::Args)]
pub struct StressArgs {
    /// Parameter file (TOML) with a [load] section.
    pub file: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Folder that receives NAME/stress.json.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Use the stated values instead of refusing a contradicting table.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
}

/// Arguments of `batch`: either a table to run, or `merge`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct BatchArgs {
    /// `merge`: join shard summaries.
    #[command(subcommand)]
    pub action: Option<BatchAction>,
    /// The table: a .csv file (header = parameter keys such as pair.module)
    /// or a .toml file of [[row]] tables.
    #[arg(required = true)]
    pub table: Option<PathBuf>,
    /// Folder that receives one folder per row and the summary.
    #[arg(long, default_value = "output")]
    pub out: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub jobs: Option<u32>,
    /// Skip rows whose folder is up to date with their input.
    #[arg(long)]
    pub resume: bool,
    /// Run only shard I of N (1-based): rows at positions p with p % N == I-1;
    /// `auto`: I and N from a Slurm array (SLURM_ARRAY_TASK_ID, _COUNT or
    /// _MIN/_MAX) or a Kubernetes Indexed Job (JOB_COMPLETION_INDEX with
    /// BEVELFORGE_SHARD_COUNT).
    #[arg(long, value_name = "I/N|auto")]
    pub shard: Option<crate::batch::ShardChoice>,
    /// Files to write per row, comma-separated.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "step,stl,3mf,report,drawing"
    )]
    pub write: Vec<WriteKind>,
    /// Build every row from its stated values instead of refusing a row
    /// whose `stated.*` values contradict its primary parameters.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
    /// Let paths inside the input (`simulation.mesh_stiffness = "fe:PATH"`)
    /// lead outside its folder (absolute, `..`, or a symbolic link out).
    #[arg(long)]
    pub allow_outside_paths: bool,
}

/// Subcommands of `batch`.
#[derive(Debug, Subcommand)]
pub enum BatchAction {
    /// Merge shard summaries (batch-summary.shard-I-of-N.json) into one.
    Merge(BatchMergeArgs),
}

/// Arguments of `batch merge`.
#[derive(Debug, clap::Args)]
pub struct BatchMergeArgs {
    /// The shards' JSON summaries.
    #[arg(required = true, value_name = "SUMMARY.json")]
    pub summaries: Vec<PathBuf>,
    /// The merged summary; written as this .json and the .csv beside it.
    #[arg(long, value_name = "FILE", default_value = "output/batch-summary.json")]
    pub out: PathBuf,
}

/// A kind of file `generate --write` and `batch --write` can choose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum WriteKind {
    /// pinion.step, gear.step, pair.step.
    Step,
    /// pinion.stl, gear.stl.
    Stl,
    /// pair.3mf (both members posed for print on one plate).
    #[value(name = "3mf")]
    ThreeMf,
    /// report.json.
    Report,
    /// pinion.svg, gear.svg (axial-section drawings).
    Drawing,
}

/// What `--orient` may name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OrientArg {
    /// The member's own frame, as in the STEP.
    Cad,
    /// Resting on its back plane (back face or hub end) at z = 0, teeth up.
    Print,
}

/// What `--trust` may name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TrustArg {
    /// Build from the `stated.*` values where they define the geometry
    /// (pitch, face and root angles, cone distance, addenda, dedenda).
    Stated,
}

fn trust(t: Option<TrustArg>) -> Trust {
    match t {
        Some(TrustArg::Stated) => Trust::Stated,
        None => Trust::Primary,
    }
}

/// The mounting errors `check`, `ltca` and `simulate --model multibody`
/// take (Gleason's V, H, G and the shaft angle error; see kinematics::mounting).
#[derive(Debug, clap::Args)]
pub struct MountingArgs {
    /// Shaft offset V: the pinion axis moved along +Y, mm.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "MM",
        allow_negative_numbers = true,
        help_heading = "Mounting"
    )]
    pub offset: f64,
    /// Pinion axial shift H, away from the crossing point (+ opens the mesh), mm.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "MM",
        allow_negative_numbers = true,
        help_heading = "Mounting"
    )]
    pub pinion_axial: f64,
    /// Gear axial shift G, away from the crossing point (+ opens the mesh), mm.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "MM",
        allow_negative_numbers = true,
        help_heading = "Mounting"
    )]
    pub gear_axial: f64,
    /// Shaft angle error: the gear axis at shaft angle + this (+ opens the mesh), deg.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "DEG",
        allow_negative_numbers = true,
        help_heading = "Mounting"
    )]
    pub shaft_angle_error: f64,
}

impl MountingArgs {
    /// The mounting, with the gear turned by `phase_deg` at pinion roll 0.
    fn mounting(&self, phase_deg: f64) -> crate::kinematics::Mounting {
        crate::kinematics::Mounting {
            offset: self.offset,
            pinion_axial: self.pinion_axial,
            gear_axial: self.gear_axial,
            shaft_angle_error: self.shaft_angle_error.to_radians(),
            phase: phase_deg.to_radians(),
        }
    }
}

/// Arguments of `check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// Parameter file (TOML); or give `--step PINION.step GEAR.step`.
    #[arg(required_unless_present = "step")]
    pub file: Option<PathBuf>,
    /// Mesh-based cross-check of two STEP solids (each in its own frame: apex
    /// at the origin, axis +Z) instead of the analytic check of FILE.
    #[arg(long, num_args = 2, value_names = ["PINION", "GEAR"], conflicts_with = "file", requires_all = ["shaft_angle", "teeth"], help_heading = "Mesh check")]
    pub step: Option<Vec<PathBuf>>,
    /// With --step: shaft angle, deg.
    #[arg(
        long,
        value_name = "DEG",
        help_heading = "Mesh check",
        allow_negative_numbers = true
    )]
    pub shaft_angle: Option<f64>,
    /// With --step: tooth counts, Z1:Z2.
    #[arg(long, value_name = "Z1:Z2", help_heading = "Mesh check")]
    pub teeth: Option<String>,
    /// With --step: tessellation tolerance, mm.
    #[arg(
        long,
        default_value_t = 0.01,
        value_name = "MM",
        help_heading = "Mesh check",
        allow_negative_numbers = true
    )]
    pub tolerance: f64,
    /// With --step: roll positions over the range (default range: one pinion pitch).
    #[arg(
        long,
        default_value_t = 12,
        value_name = "N",
        help_heading = "Mesh check"
    )]
    pub positions: usize,
    /// Folder that receives NAME/check/.
    #[arg(long, default_value = "output")]
    pub out: PathBuf,
    /// Pinion roll step, deg.
    #[arg(
        long,
        default_value_t = 0.05,
        value_name = "DEG",
        allow_negative_numbers = true
    )]
    pub step_deg: f64,
    /// Pinion roll range, deg (default: one full gear revolution).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub range_deg: Option<f64>,
    /// Lengthwise rows sampled on every flank, toe to heel.
    #[arg(long, default_value_t = 5)]
    pub rows: usize,
    /// Mounting errors.
    #[command(flatten)]
    pub mounting: MountingArgs,
    /// Extra rotation of the gear at pinion roll 0, deg.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "DEG",
        allow_negative_numbers = true,
        help_heading = "Mounting"
    )]
    pub phase: f64,
    /// Use the stated values instead of refusing a contradicting table.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
}

/// Which dynamic model `simulate` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// 8-DOF lumped parameters: per member 3 translations and 1 rotation,
    /// one mesh spring-damper on the line of action (seed 002).
    Lumped,
    /// Two rigid gears on revolute joints or compliant bearings
    /// (simulation.bearings) with penalty contact between the exact flanks
    /// (ADAMS IMPACT / RecurDyn / Hertz; seeds 000, 001), in the mounting
    /// the options give.
    Multibody,
}

/// Arguments of `simulate`.
#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// Parameter file (TOML) with a [simulation] section.
    pub file: PathBuf,
    /// The dynamic model.
    #[arg(long, value_enum, default_value = "lumped")]
    pub model: ModelArg,
    /// Folder that receives NAME/simulate/.
    #[arg(long, default_value = "output")]
    pub out: PathBuf,
    /// Also sweep the pinion speed: N steady runs from RPM_FROM to RPM_TO
    /// at the load the run ends with (dynamic factor against mesh frequency).
    #[arg(long, value_name = "RPM_FROM:RPM_TO:N")]
    pub sweep: Option<crate::dynamics::sweep::SweepRange>,
    /// Mounting errors (multibody model only: its contact table is built
    /// on the misaligned mesh).
    #[command(flatten)]
    pub mounting: MountingArgs,
    /// Use the stated values instead of refusing a contradicting table.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
    /// Let paths inside the input (`simulation.mesh_stiffness = "fe:PATH"`)
    /// lead outside its folder (absolute, `..`, or a symbolic link out).
    #[arg(long)]
    pub allow_outside_paths: bool,
}

/// Arguments of `keys`.
#[derive(Debug, clap::Args)]
pub struct KeysArgs {
    /// Print JSON instead of a Markdown table.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `generate`.
#[derive(Debug, clap::Args)]
pub struct GenerateArgs {
    /// Parameter file (TOML); without it, the documented default pair
    /// (templates/seed001_17x35.toml).
    pub file: Option<PathBuf>,
    /// Folder that receives the pair's folder.
    #[arg(long, default_value = "output")]
    pub out: PathBuf,
    /// Chordal tolerance of the STL meshes, mm (overrides output.stl_tolerance).
    #[arg(
        long,
        value_name = "MM",
        help_heading = "Output",
        allow_negative_numbers = true
    )]
    pub stl_tolerance: Option<f64>,
    /// Write ASCII STL instead of binary.
    #[arg(long, help_heading = "Output")]
    pub ascii: bool,
    /// Pose of the STL meshes (overrides output.orientation): cad, the
    /// member's frame as in the STEP; print, on its back plane at z = 0.
    #[arg(long, value_enum, value_name = "POSE", help_heading = "Output")]
    pub orient: Option<OrientArg>,
    /// Files to write, comma-separated (overrides output.formats; default
    /// all five: step,stl,3mf,report,drawing).
    #[arg(long, value_enum, value_delimiter = ',', help_heading = "Output")]
    pub write: Option<Vec<WriteKind>>,
    /// Build from the stated values instead of refusing a table whose
    /// `stated.*` values contradict its primary parameters.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
}

/// Arguments of `explain`.
#[derive(Debug, clap::Args)]
pub struct ExplainArgs {
    /// Parameter file (TOML).
    pub file: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Use the stated values instead of refusing a contradicting table.
    #[arg(long, value_enum, value_name = "WHAT")]
    pub trust: Option<TrustArg>,
    /// Also write the axial-section drawings DIR/pinion.svg and DIR/gear.svg.
    #[arg(long, value_name = "DIR")]
    pub drawing: Option<PathBuf>,
}

/// Runs a parsed command line; returns what to print on success.
pub fn run(cli: Cli) -> Result<String, Error> {
    check_outputs(&cli.command)?;
    match cli.command {
        Command::Generate(a) => {
            let spec = load(&a.file)?;
            crate::export::folder::check_name_fits(&a.out, &spec.name)?;
            let req = jobs::generate::GenerateRequest {
                stl_tolerance: a.stl_tolerance,
                ascii: a.ascii,
                orientation: a.orient.map(|o| match o {
                    OrientArg::Cad => crate::spec::Orientation::Cad,
                    OrientArg::Print => crate::spec::Orientation::Print,
                }),
                outputs: a.write.as_deref().map(outputs),
                trust: trust(a.trust),
            };
            jobs::generate::generate_job(spec, &req, &a.out)
        }
        Command::Explain(a) => {
            let spec = read_spec(&a.file)?;
            jobs::explain::explain_job(&spec, trust(a.trust), a.json, a.drawing.as_deref())
        }
        Command::Batch(a) => batch(a),
        Command::Sweep(a) => match a.action {
            Some(SweepAction::Merge(m)) => {
                jobs::sweep::sweep_merge_job(&m.summaries, m.out.as_deref())
            }
            None => jobs::sweep::sweep_job(&crate::sweep::SweepOptions {
                file: a.file.expect("clap requires FILE without a subcommand"),
                out: a.out,
                jobs: a.jobs.map(|n| n as usize),
                shard: shard(a.shard)?,
                paths: paths(a.allow_outside_paths),
            }),
        },
        Command::Stress(a) => {
            let spec = read_spec(&a.file)?;
            if let Some(out) = &a.out {
                crate::export::folder::check_name_fits(out, &spec.name)?;
            }
            jobs::stress::stress_job(&spec, trust(a.trust), a.json, a.out.as_deref())
        }
        Command::Simulate(a) => {
            let req = jobs::simulate::SimulateRequest {
                model: match a.model {
                    ModelArg::Lumped => jobs::simulate::DynamicModel::Lumped,
                    ModelArg::Multibody => jobs::simulate::DynamicModel::Multibody,
                },
                sweep: a.sweep,
                mounting: a.mounting.mounting(0.0),
                trust: trust(a.trust),
                paths: paths(a.allow_outside_paths),
            };
            jobs::simulate::simulate_job(&a.file, &req, &a.out)
        }
        Command::Ltca(a) => {
            let spec = read_spec(&a.file)?;
            crate::export::folder::check_name_fits(&a.out, &spec.name)?;
            let (nx, ny) = jobs::ltca::parse_grid(&a.grid)?;
            let req = jobs::ltca::LtcaRequest {
                opts: crate::ltca::Options {
                    positions: a.positions,
                    cells_along: nx,
                    cells_across: ny,
                    bending: !a.half_space_only,
                    mounting: a.mounting.mounting(0.0),
                },
            };
            jobs::ltca::ltca_job(&spec, trust(a.trust), &req, &a.out)
        }
        Command::Fe(a) => {
            let spec = read_spec(&a.file)?;
            crate::input::require_section(&a.file, "load", "fe")?;
            crate::export::folder::check_name_fits(&a.out, &spec.name)?;
            let req = jobs::fe::FeRequest {
                positions: if a.roll.is_some() { 1 } else { a.positions },
                roll_deg: a.roll,
                teeth: a.teeth,
                level: jobs::fe::parse_level(&a.mesh)?,
                mounting: a.mounting.mounting(0.0),
                keep: a.keep,
                friction: a.friction,
                dynamic: a.dynamic,
                dynamic_increments: a.dynamic_increments,
                fillet_refine: a.fillet_refine,
                root_study: a.root_study,
            };
            jobs::fe::fe_job(&spec, trust(a.trust), &req, &a.out)
        }
        Command::Check(a) => {
            if let Some(files) = &a.step {
                let req = jobs::meshcheck::MeshCheckRequest {
                    files: [files[0].clone(), files[1].clone()],
                    shaft_angle_deg: a.shaft_angle.unwrap_or(f64::NAN),
                    teeth: a.teeth.clone().unwrap_or_default(),
                    tolerance: a.tolerance,
                    positions: a.positions,
                    range_deg: a.range_deg,
                    phase_deg: a.phase,
                };
                return jobs::meshcheck::mesh_check_job(&req, &a.out);
            }
            let file = a.file.as_ref().expect("clap requires FILE without --step");
            let spec = read_spec(file)?;
            crate::export::folder::check_name_fits(&a.out, &spec.name)?;
            let req = jobs::check::CheckRequest {
                step_deg: a.step_deg,
                range_deg: a.range_deg,
                rows: a.rows,
                mounting: a.mounting.mounting(a.phase),
            };
            jobs::check::check_job(&spec, trust(a.trust), &req, &a.out)
        }
        Command::Keys(a) => Ok(jobs::keys::keys_job(a.json)),
    }
}

/// Refuses an output folder no file can go into, before any computation.
fn check_outputs(command: &Command) -> Result<(), Error> {
    let out = match command {
        Command::Generate(a) => Some(("--out", &a.out)),
        Command::Batch(a) if a.action.is_none() => Some(("--out", &a.out)),
        Command::Sweep(a) if a.action.is_none() => Some(("--out", &a.out)),
        Command::Stress(a) => a.out.as_ref().map(|o| ("--out", o)),
        Command::Simulate(a) => Some(("--out", &a.out)),
        Command::Ltca(a) => Some(("--out", &a.out)),
        Command::Check(a) => Some(("--out", &a.out)),
        Command::Fe(a) => Some(("--out", &a.out)),
        Command::Explain(a) => a.drawing.as_ref().map(|o| ("--drawing", o)),
        _ => None,
    };
    match out {
        Some((option, dir)) => Ok(crate::export::folder::check_out_dir(option, dir)?),
        None => Ok(()),
    }
}

fn batch(a: BatchArgs) -> Result<String, Error> {
    if let Some(BatchAction::Merge(m)) = a.action {
        return jobs::batch::batch_merge_job(&m.summaries, &m.out);
    }
    let options = crate::batch::BatchOptions {
        table: a.table.expect("clap requires TABLE without a subcommand"),
        out: a.out,
        jobs: a.jobs.map(|n| n as usize),
        resume: a.resume,
        shard: shard(a.shard)?,
        outputs: outputs(&a.write),
        trust: trust(a.trust),
        paths: paths(a.allow_outside_paths),
    };
    jobs::batch::batch_job(&options)
}

/// Where paths inside an input may lead (`--allow-outside-paths`).
fn paths(allow_outside: bool) -> crate::input::Paths {
    if allow_outside {
        crate::input::Paths::Anywhere
    } else {
        crate::input::Paths::Below
    }
}

/// `--shard`, `auto` read from this process's environment (before any work).
fn shard(choice: Option<crate::batch::ShardChoice>) -> Result<Option<crate::batch::Shard>, Error> {
    choice
        .map(|c| c.resolve(|name| std::env::var(name).ok()))
        .transpose()
        .map_err(|m| Error::Batch(crate::batch::BatchError::Shard(m)))
}

/// The files a `--write` list selects.
fn outputs(write: &[WriteKind]) -> crate::pair::Outputs {
    let chosen = |kind| write.contains(&kind);
    crate::pair::Outputs {
        step: chosen(WriteKind::Step),
        stl: chosen(WriteKind::Stl),
        threemf: chosen(WriteKind::ThreeMf),
        report: chosen(WriteKind::Report),
        drawing: chosen(WriteKind::Drawing),
    }
}

fn load(file: &Option<PathBuf>) -> Result<crate::spec::PairSpec, Error> {
    match file {
        Some(p) => Ok(read_spec(p)?),
        None => Ok(crate::spec::parse_toml(DEFAULT_TEMPLATE)?),
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::CommandFactory;

    /// `generate --help` names every file generate can write (the list the
    /// writer itself keeps, `Outputs::ALL.file_names()`).
    #[test]
    fn generate_help_names_every_file_it_writes() {
        let mut cli = Cli::command();
        let help = cli
            .find_subcommand_mut("generate")
            .unwrap()
            .render_long_help()
            .to_string();
        let names = crate::pair::Outputs::ALL.file_names();
        assert!(names.len() >= 9, "{names:?}");
        for name in names {
            assert!(help.contains(name), "{name} missing from:\n{help}");
        }
    }
}
