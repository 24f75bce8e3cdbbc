//! The table of known keys: the single source of truth for names, units,
//! defaults, allowed ranges, meanings and where each value is stored. The
//! TOML reader, the CSV reader, `--help` and the README table all read it.

use super::build::Draft;
use super::types::{
    BearingMounting, ContactPattern, EndFaces, FileFormats, FileName, LoadUnits, MaterialId,
    Orientation, PrintFace, ProfileKind, ToothSystem,
};

/// One known key.
pub(crate) struct Key {
    /// Full dotted key, e.g. `pair.module`; top-level keys have no dot.
    pub name: &'static str,
    /// One line for the documentation.
    pub meaning: &'static str,
    pub kind: Kind,
}

/// What a key accepts, and the field it fills in the draft.
pub(crate) enum Kind {
    /// A real number in `unit`, stored in mm or rad. `default: None` means required.
    Real {
        unit: Unit,
        range: Range,
        default: Option<f64>,
        slot: fn(&mut Draft) -> &mut f64,
    },
    /// Like `Real`, but may be left out: `None` is decided later from the pair.
    MaybeReal {
        unit: Unit,
        range: Range,
        slot: fn(&mut Draft) -> &mut Option<f64>,
    },
    /// Like `MaybeReal`, or the text `fe:PATH` naming a table of stiffness
    /// against roll angle (`super::simulation::MeshStiffness`).
    MaybeStiffness {
        unit: Unit,
        range: Range,
        slot: fn(&mut Draft) -> &mut Option<super::simulation::MeshStiffness>,
    },
    /// A required whole number from `min` to `max` (tooth counts).
    Count {
        min: u32,
        max: u32,
        slot: fn(&mut Draft) -> &mut u32,
    },
    Flag {
        default: bool,
        slot: fn(&mut Draft) -> &mut bool,
    },
    /// One of `names`; `set` stores the matching enum value and says whether one matched.
    Choice {
        names: &'static [&'static str],
        default: &'static str,
        set: fn(&mut Draft, &str) -> bool,
    },
    /// A comma-separated, non-empty list of `names`; `set` stores it.
    List {
        names: &'static [&'static str],
        default: &'static str,
        set: fn(&mut Draft, &[&str]),
    },
    /// The output folder name (see [`NAME_RULE`]).
    Name {
        default: &'static str,
        slot: fn(&mut Draft) -> &mut String,
    },
    /// An expression of `time` (`crate::simcore::expr`), kept as text and
    /// parsed when a simulation starts; `unit` is its value's unit.
    Expr {
        unit: &'static str,
        default: &'static str,
        slot: fn(&mut Draft) -> &mut String,
    },
    /// Like `Expr`, but may be left out (`None`: what the key's meaning says).
    MaybeExpr {
        unit: &'static str,
        slot: fn(&mut Draft) -> &mut Option<String>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Unit {
    Mm,
    /// Degrees in the file, radians in the struct.
    Deg,
    /// A dimensionless coefficient, a multiple of the module.
    Coefficient,
    /// A dimensionless fraction (of a length the key names).
    Fraction,
    /// A dimensionless factor or ratio (load factors, Poisson's ratio).
    Factor,
    /// Torque: N*m, or lbf*in with `load.units = "us"` (stored as given).
    Torque,
    /// Speed, rpm.
    Rpm,
    /// Time, hours.
    Hours,
    /// Stress or modulus, MPa (N/mm^2).
    Mpa,
    /// Density, kg/m^3.
    Density,
    /// Roughness, um.
    Micrometre,
    /// Kinematic viscosity, mm^2/s (cSt).
    Viscosity,
    /// Time, s.
    Seconds,
    /// Stiffness, N/mm.
    NPerMm,
    /// Damping coefficient, N*s/mm.
    NsPerMm,
    /// Contact stiffness, N/mm^exponent.
    ContactStiffness,
    /// Speed, mm/s.
    MmPerS,
}

impl Unit {
    /// Written after a number in messages and ranges.
    pub fn suffix(self) -> &'static str {
        match self {
            Unit::Mm => " mm",
            Unit::Deg => " deg",
            Unit::Coefficient | Unit::Fraction => "",
            Unit::Factor | Unit::Torque => "",
            Unit::Rpm => " rpm",
            Unit::Hours => " h",
            Unit::Mpa => " MPa",
            Unit::Density => " kg/m^3",
            Unit::Micrometre => " um",
            Unit::Viscosity => " mm^2/s",
            Unit::Seconds => " s",
            Unit::NPerMm => " N/mm",
            Unit::NsPerMm => " N*s/mm",
            Unit::ContactStiffness => " N/mm^e",
            Unit::MmPerS => " mm/s",
        }
    }

    /// The unit column of the documentation.
    pub fn doc(self) -> &'static str {
        match self {
            Unit::Mm => "mm",
            Unit::Deg => "deg",
            Unit::Coefficient => "× module",
            Unit::Fraction => "fraction",
            Unit::Factor => "",
            Unit::Torque => "N*m (lbf*in if load.units = us)",
            Unit::Rpm => "rpm",
            Unit::Hours => "h",
            Unit::Mpa => "MPa",
            Unit::Density => "kg/m^3",
            Unit::Micrometre => "um",
            Unit::Viscosity => "mm^2/s",
            Unit::Seconds => "s",
            Unit::NPerMm => "N/mm",
            Unit::NsPerMm => "N*s/mm",
            Unit::ContactStiffness => "N/mm^e",
            Unit::MmPerS => "mm/s",
        }
    }

    pub fn to_internal(self, value: f64) -> f64 {
        match self {
            Unit::Deg => value.to_radians(),
            Unit::Mm | Unit::Coefficient | Unit::Fraction => value,
            // Stress-rating units are stored as the file gives them.
            Unit::Factor
            | Unit::Torque
            | Unit::Rpm
            | Unit::Hours
            | Unit::Mpa
            | Unit::Density
            | Unit::Micrometre
            | Unit::Viscosity => value,
            // Simulation units are stored as the file gives them.
            Unit::Seconds
            | Unit::NPerMm
            | Unit::NsPerMm
            | Unit::ContactStiffness
            | Unit::MmPerS => value,
        }
    }
}

/// Allowed values of a real number, in the file's unit. Never contains nan or inf.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Range {
    /// `> low`
    Above(f64),
    /// `>= low`
    AtLeast(f64),
    /// `low <= v <= high`
    Between(f64, f64),
    /// `low < v < high`
    Within(f64, f64),
    /// `0 <= v < pair.module`; the upper end is checked once the module is known.
    BelowModule,
}

impl Range {
    pub fn contains(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Range::Above(low) => v > low,
                Range::AtLeast(low) => v >= low,
                Range::Between(low, high) => low <= v && v <= high,
                Range::Within(low, high) => low < v && v < high,
                Range::BelowModule => v >= 0.0,
            }
    }

    pub fn describe(self, unit: Unit) -> String {
        let u = unit.suffix();
        match self {
            Range::Above(low) => format!("> {low}{u}"),
            Range::AtLeast(low) => format!(">= {low}{u}"),
            Range::Between(low, high) => format!("{low} to {high}{u}"),
            Range::Within(low, high) => format!("> {low}{u} and < {high}{u}"),
            Range::BelowModule => format!(">= 0{u} and < pair.module"),
        }
    }
}

/// What `name` allows, as the user reads it.
pub(crate) const NAME_RULE: &str = "1 to 255 of A-Z a-z 0-9 _ . - (not only dots)";

pub(crate) fn is_valid_name(name: &str) -> bool {
    // Only dots would be `.` or `..` or similar: the output would land outside its folder.
    (1..=255).contains(&name.len())
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-'))
        && !name.chars().all(|c| c == '.')
}

/// Longest name "did you mean" looks at, bytes (the longest key is about 45).
const MAX_SUGGESTED_LEN: usize = 64;

pub(crate) fn count_rule(min: u32, max: u32) -> String {
    format!("integers from {min} to {max}")
}

/// Most teeth a member may have. The solid, the check and the contact
/// tables grow with the tooth count (a 5000-tooth gear took minutes before
/// any refusal); 400 covers face widths and ratios of the bevel gears in
/// the sources (Gleason's tables stop at 100 gear teeth).
pub const MAX_TEETH: u32 = 400;

/// What a key falls back to when the input does not give it.
pub(crate) enum Fallback {
    Required,
    /// Stays `None`.
    Unset,
    /// Read exactly as if a CSV cell held this text, so defaults obey the same rules.
    Text(String),
}

impl Key {
    /// The part before the first dot, if any.
    pub fn section(&self) -> Option<&'static str> {
        self.name.split_once('.').map(|(section, _)| section)
    }

    pub fn fallback(&self) -> Fallback {
        match self.kind {
            Kind::Real {
                default: Some(v), ..
            } => Fallback::Text(v.to_string()),
            Kind::Real { default: None, .. } | Kind::Count { .. } => Fallback::Required,
            Kind::MaybeReal { .. } | Kind::MaybeStiffness { .. } | Kind::MaybeExpr { .. } => {
                Fallback::Unset
            }
            Kind::Flag { default, .. } => Fallback::Text(default.to_string()),
            Kind::Choice { default, .. }
            | Kind::List { default, .. }
            | Kind::Name { default, .. }
            | Kind::Expr { default, .. } => Fallback::Text(default.into()),
        }
    }
}

/// The key's position in the table and the key.
pub(crate) fn find(name: &str) -> Option<(usize, &'static Key)> {
    KEYS.iter().enumerate().find(|(_, key)| key.name == name)
}

pub(crate) fn is_section(name: &str) -> bool {
    KEYS.iter().any(|key| key.section() == Some(name))
}

/// The known key (or section) an unknown `name` most likely meant.
///
/// In a known section: its keys by their last part (`pair.modul`), then any
/// key by its last part (`pair.bore` -> `pinion.bore`). In an unknown section:
/// whole keys (`pinon.bore` -> `pinion.bore`). Without a dot: top-level keys
/// and sections (`pinon` -> `pinion`), then any key by its last part
/// (`module` -> `pair.module`).
pub(crate) fn suggest(name: &str) -> Option<String> {
    // No key is near a long name, and comparing one costs its length
    // squared per key (a 1 MB key took 18 s).
    if name.len() > MAX_SUGGESTED_LEN {
        return None;
    }
    let by_leaf = |key: &'static Key| (key.name.rsplit('.').next().unwrap_or(key.name), key.name);
    let any_leaf = || KEYS.iter().map(by_leaf);
    let found = match name.split_once('.') {
        Some((section, leaf)) if is_section(section) => closest(
            leaf,
            KEYS.iter()
                .filter(|key| key.section() == Some(section))
                .map(by_leaf),
        )
        .or_else(|| closest(leaf, any_leaf())),
        Some(_) => closest(name, KEYS.iter().map(|key| (key.name, key.name))),
        None => {
            let top_level = KEYS
                .iter()
                .filter(|key| key.section().is_none())
                .map(|key| (key.name, key.name));
            let sections = KEYS
                .iter()
                .filter_map(|key| key.section())
                .map(|section| (section, section));
            closest(name, top_level.chain(sections)).or_else(|| closest(name, any_leaf()))
        }
    };
    found.map(str::to_string)
}

/// The candidate whose compared text is nearest to `typed`, if near enough to be a typo.
fn closest(
    typed: &str,
    candidates: impl Iterator<Item = (&'static str, &'static str)>,
) -> Option<&'static str> {
    // Jaro-Winkler favours a shared beginning, which is how typos of these
    // names usually look; 0.85 keeps `modul`, `pinon` and `pressure` in and
    // unrelated words out.
    const NEAR_ENOUGH: f64 = 0.85;
    let mut best: Option<(f64, &'static str)> = None;
    for (compared, answer) in candidates {
        let score = strsim::jaro_winkler(typed, compared);
        // Strictly greater: on a tie the earlier key in the table wins, deterministically.
        if score >= NEAR_ENOUGH && best.is_none_or(|(best_score, _)| score > best_score) {
            best = Some((score, answer));
        }
    }
    best.map(|(_, answer)| answer)
}

/// Stores a file name into an enum field; false when the name is not one of `T::NAMES`.
fn set_choice<T: FileName>(field: &mut T, name: &str) -> bool {
    T::from_name(name).map(|value| *field = value).is_some()
}

const fn key(name: &'static str, meaning: &'static str, kind: Kind) -> Key {
    Key {
        name,
        meaning,
        kind,
    }
}

/// Marks a real key with no default.
const REQUIRED: Option<f64> = None;

use Kind::{Choice, Count, Flag, MaybeReal, Name, Real};
use Range::{Above, AtLeast, BelowModule, Between, Within};
use Unit::{Coefficient, Deg, Fraction, Mm};
use Unit::{Density, Factor, Hours, Micrometre, Mpa, Rpm, Torque, Viscosity};

/// Every known key, in documentation order (which is also the order in
/// which missing keys are reported).
#[rustfmt::skip]
pub(crate) static KEYS: &[Key] = &[
    key("name", "output folder name",
        Name { default: "bevel_pair", slot: |d| &mut d.spec.name }),

    key("pair.shaft_angle", "angle between the shafts",
        Real { unit: Deg, range: Between(1.0, 179.0), default: Some(90.0), slot: |d| &mut d.spec.pair.shaft_angle }),
    key("pair.teeth_pinion", "number of pinion teeth",
        Count { min: 5, max: MAX_TEETH, slot: |d| &mut d.spec.pair.teeth_pinion }),
    key("pair.teeth_gear", "number of gear teeth",
        Count { min: 5, max: MAX_TEETH, slot: |d| &mut d.spec.pair.teeth_gear }),
    key("pair.module", "outer transverse module (0.05 to 100 mm: watch gears to the largest cut bevel gears; beyond, the solid and mesh sizes outgrow the fit tolerance and the budgets)",
        Real { unit: Mm, range: Between(0.05, 100.0), default: REQUIRED, slot: |d| &mut d.spec.pair.module }),
    key("pair.pressure_angle", "pressure angle; the tool tooth's tip (the tooth space's width pi m - s - 2 hf tan a at the dedendum) must stay wider than 0, which ends the range near 32 deg for hf = 1.25 m",
        Real { unit: Deg, range: Between(10.0, 35.0), default: Some(20.0), slot: |d| &mut d.spec.pair.pressure_angle }),
    key("pair.face_width", "face width",
        Real { unit: Mm, range: Above(0.0), default: REQUIRED, slot: |d| &mut d.spec.pair.face_width }),
    key("pair.tooth_system", "standard: ha = m(1+x), hf = m(1.25-x); gleason: unequal addenda, whole depth 2.188 m, uniform clearance",
        Choice { names: ToothSystem::NAMES, default: "standard", set: |d, v| set_choice(&mut d.spec.pair.tooth_system, v) }),
    key("pair.profile_shift", "profile shift x1 of the pinion; the gear gets -x1",
        Real { unit: Coefficient, range: Between(-1.0, 1.0), default: Some(0.0), slot: |d| &mut d.spec.pair.profile_shift }),
    key("pair.thickness_change", "tangential (thickness) shift xs1 of the pinion; the gear gets -xs1",
        Real { unit: Coefficient, range: Between(-0.5, 0.5), default: Some(0.0), slot: |d| &mut d.spec.pair.thickness_change }),
    key("pair.thickness_factor", "Gleason thickness factor K: s2 = pi m/2 - (ha1-ha2) tan a - K m; only with tooth_system = gleason",
        Real { unit: Coefficient, range: Between(0.0, 0.2), default: Some(0.0), slot: |d| &mut d.spec.pair.thickness_factor }),
    key("pair.backlash", "circumferential backlash at the outer pitch circle",
        Real { unit: Mm, range: BelowModule, default: Some(0.0), slot: |d| &mut d.spec.pair.backlash }),
    key("pair.tool_edge_radius", "edge radius of the cutting tool; none: c / (1 - sin a), the largest radius that keeps the flank's working depth (0.38 for c = 0.25 m at 20 deg), at most 0.9 of the full radius where the tool tip's two corners meet",
        MaybeReal { unit: Coefficient, range: Within(0.0, 0.6), slot: |d| &mut d.spec.pair.tool_edge_radius }),
    key("pair.profile", "flank form",
        Choice { names: ProfileKind::NAMES, default: "spherical-involute", set: |d, v| set_choice(&mut d.spec.pair.profile, v) }),
    key("pair.end_faces", "cone: back and front cones, as manufactured; sphere: spherical heel and toe",
        Choice { names: EndFaces::NAMES, default: "cone", set: |d, v| set_choice(&mut d.spec.pair.end_faces, v) }),

    key("pinion.bore", "bore diameter; none: derived from the pair",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.pinion.bore }),
    key("pinion.hub_diameter", "hub diameter; none: derived",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.pinion.hub_diameter }),
    key("pinion.hub_length", "hub length behind the back face",
        Real { unit: Mm, range: AtLeast(0.0), default: Some(0.0), slot: |d| &mut d.spec.pinion.hub_length }),
    key("pinion.mounting_distance", "cone apex to back face; none: derived",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.pinion.mounting_distance }),
    key("pinion.crowning", "lengthwise crowning: thickness removed from each flank at each end of the face (toe and heel), parabolic from 0 at mid-face, measured along the pitch circle",
        Real { unit: Mm, range: BelowModule, default: Some(0.0), slot: |d| &mut d.spec.pinion.crowning }),
    key("pinion.profile_relief", "tip relief: thickness removed from each flank at the tip, parabolic from the relief start, measured along the circle through the point",
        Real { unit: Mm, range: BelowModule, default: Some(0.0), slot: |d| &mut d.spec.pinion.profile_relief }),
    key("pinion.relief_start", "where the tip relief starts: fraction of the addendum above the pitch cone (0 at the pitch cone, 1 at the tip)",
        Real { unit: Fraction, range: Between(0.0, 0.95), default: Some(0.5), slot: |d| &mut d.spec.pinion.relief_start }),
    key("pinion.front_face", "cone apex to front (toe-side) face; none: derived",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.pinion.front_face }),
    key("pinion.web_thickness", "axial thickness of a web between rim and hub, recessed from the back face; none: solid body",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.pinion.web_thickness }),
    key("pinion.rim_thickness", "with a web: radial thickness of the rim inside the smaller of the back and front rim radii; none: 2 modules",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.pinion.rim_thickness }),
    key("pinion.keyway_width", "keyway width; give width and depth, or neither",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.pinion_keyway.width }),
    key("pinion.keyway_depth", "keyway depth into the hub from the bore",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.pinion_keyway.depth }),

    key("gear.bore", "bore diameter; none: derived from the pair",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.gear.bore }),
    key("gear.hub_diameter", "hub diameter; none: derived",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.gear.hub_diameter }),
    key("gear.hub_length", "hub length behind the back face",
        Real { unit: Mm, range: AtLeast(0.0), default: Some(0.0), slot: |d| &mut d.spec.gear.hub_length }),
    key("gear.mounting_distance", "cone apex to back face; none: derived",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.gear.mounting_distance }),
    key("gear.crowning", "lengthwise crowning: thickness removed from each flank at each end of the face (toe and heel), parabolic from 0 at mid-face, measured along the pitch circle",
        Real { unit: Mm, range: BelowModule, default: Some(0.0), slot: |d| &mut d.spec.gear.crowning }),
    key("gear.profile_relief", "tip relief: thickness removed from each flank at the tip, parabolic from the relief start, measured along the circle through the point",
        Real { unit: Mm, range: BelowModule, default: Some(0.0), slot: |d| &mut d.spec.gear.profile_relief }),
    key("gear.relief_start", "where the tip relief starts: fraction of the addendum above the pitch cone (0 at the pitch cone, 1 at the tip)",
        Real { unit: Fraction, range: Between(0.0, 0.95), default: Some(0.5), slot: |d| &mut d.spec.gear.relief_start }),
    key("gear.front_face", "cone apex to front (toe-side) face; none: derived",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.gear.front_face }),
    key("gear.web_thickness", "axial thickness of a web between rim and hub, recessed from the back face; none: solid body",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.gear.web_thickness }),
    key("gear.rim_thickness", "with a web: radial thickness of the rim inside the smaller of the back and front rim radii; none: 2 modules",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.gear.rim_thickness }),
    key("gear.keyway_width", "keyway width; give width and depth, or neither",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.gear_keyway.width }),
    key("gear.keyway_depth", "keyway depth into the hub from the bore",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.gear_keyway.depth }),

    key("output.stl_tolerance", "chordal tolerance of the STL triangulation",
        Real { unit: Mm, range: Between(0.0005, 1.0), default: Some(0.01), slot: |d| &mut d.spec.output.stl_tolerance }),
    key("output.stl_ascii", "write ASCII STL instead of binary",
        Flag { default: false, slot: |d| &mut d.spec.output.stl_ascii }),
    key("output.orientation", "pose of the STL meshes: cad, the member's frame as in the STEP; print, resting at z = 0 on the planar blank face needing the least support (the 3MF is always print)",
        Choice { names: Orientation::NAMES, default: "cad", set: |d, v| set_choice(&mut d.spec.output.orientation, v) }),
    key("output.print_overhang_deg", "print pose: facets facing down more steeply than this from the vertical need support",
        Real { unit: Deg, range: Within(0.0, 90.0), default: Some(45.0), slot: |d| &mut d.spec.output.print_overhang }),
    key("output.print_face_pinion", "the pinion's face on the print bed: auto (least overhang among the faces that stand on the bed, ties by largest contact), or back_face, hub_end, web_floor, front_face",
        Choice { names: PrintFace::NAMES, default: "auto", set: |d, v| set_choice(&mut d.spec.output.print_face[0], v) }),
    key("output.print_face_gear", "the gear's face on the print bed: auto, back_face, hub_end, web_floor, front_face",
        Choice { names: PrintFace::NAMES, default: "auto", set: |d, v| set_choice(&mut d.spec.output.print_face[1], v) }),
    key("output.exact_edges", "refine the heel and toe edges to within 5e-8 mm of the exact end faces, so OpenCascade's curve-on-surface check passes; false: only the faces to the fit target (STEP files 25 to 50 % smaller)",
        Flag { default: true, slot: |d| &mut d.spec.output.exact_edges }),
    key("output.formats", "the files generate writes, comma-separated (generate --write overrides it)",
        Kind::List { names: FileFormats::NAMES, default: "step,stl,3mf,report,drawing", set: |d, v| {
            d.spec.output.formats = FileFormats::from_names(v.iter().copied()).expect("names checked against FileFormats::NAMES");
        } }),

    key("stated.pitch_angle_pinion", "pitch cone angle of the pinion, as stated",
        MaybeReal { unit: Deg, range: Within(0.0, 180.0), slot: |d| &mut d.spec.stated.pitch_angle_pinion }),
    key("stated.pitch_angle_gear", "pitch cone angle of the gear, as stated",
        MaybeReal { unit: Deg, range: Within(0.0, 180.0), slot: |d| &mut d.spec.stated.pitch_angle_gear }),
    key("stated.face_angle_pinion", "face (tip) cone angle of the pinion, as stated",
        MaybeReal { unit: Deg, range: Within(-90.0, 180.0), slot: |d| &mut d.spec.stated.face_angle_pinion }),
    key("stated.face_angle_gear", "face (tip) cone angle of the gear, as stated",
        MaybeReal { unit: Deg, range: Within(-90.0, 180.0), slot: |d| &mut d.spec.stated.face_angle_gear }),
    key("stated.root_angle_pinion", "root cone angle of the pinion, as stated",
        MaybeReal { unit: Deg, range: Within(-90.0, 180.0), slot: |d| &mut d.spec.stated.root_angle_pinion }),
    key("stated.root_angle_gear", "root cone angle of the gear, as stated",
        MaybeReal { unit: Deg, range: Within(-90.0, 180.0), slot: |d| &mut d.spec.stated.root_angle_gear }),
    key("stated.outer_cone_distance", "outer cone distance, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.outer_cone_distance }),
    key("stated.mean_cone_distance", "mean cone distance, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.mean_cone_distance }),
    key("stated.pitch_diameter_pinion", "outer pitch diameter of the pinion, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.pitch_diameter_pinion }),
    key("stated.pitch_diameter_gear", "outer pitch diameter of the gear, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.pitch_diameter_gear }),
    key("stated.outside_diameter_pinion", "outside (tip) diameter of the pinion, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.outside_diameter_pinion }),
    key("stated.outside_diameter_gear", "outside (tip) diameter of the gear, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.outside_diameter_gear }),
    key("stated.addendum_pinion", "outer addendum of the pinion, as stated",
        MaybeReal { unit: Mm, range: AtLeast(0.0), slot: |d| &mut d.spec.stated.addendum_pinion }),
    key("stated.addendum_gear", "outer addendum of the gear, as stated",
        MaybeReal { unit: Mm, range: AtLeast(0.0), slot: |d| &mut d.spec.stated.addendum_gear }),
    key("stated.dedendum_pinion", "outer dedendum of the pinion, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.dedendum_pinion }),
    key("stated.dedendum_gear", "outer dedendum of the gear, as stated",
        MaybeReal { unit: Mm, range: Above(0.0), slot: |d| &mut d.spec.stated.dedendum_gear }),

    key("load.units", "units of the torque keys: si (N*m) or us (lbf*in); the rating prints both",
        Choice { names: LoadUnits::NAMES, default: "si", set: |d, v| set_choice(&mut d.spec.load.units, v) }),
    key("load.torque_pinion", "torque on the pinion (`stress` needs this or load.torque_gear, not both)",
        MaybeReal { unit: Torque, range: Above(0.0), slot: |d| &mut d.spec.load.torque_pinion }),
    key("load.torque_gear", "torque on the gear; the pinion's is torque_gear z1/z2 (no losses)",
        MaybeReal { unit: Torque, range: Above(0.0), slot: |d| &mut d.spec.load.torque_gear }),
    key("load.speed_pinion", "pinion speed (`stress` needs it); the gear turns at speed_pinion z1/z2",
        MaybeReal { unit: Rpm, range: Within(0.0, 1.0e6), slot: |d| &mut d.spec.load.speed_pinion }),
    key("load.life", "required life; load cycles N = 60 life n per member",
        Real { unit: Hours, range: Within(0.0, 1.0e7), default: Some(20000.0), slot: |d| &mut d.spec.load.life }),
    key("load.application_factor", "application (overload) factor KA = Ko (ISO 6336-6 Table / AGMA 2003 annex A)",
        Real { unit: Factor, range: Between(1.0, 4.0), default: Some(1.0), slot: |d| &mut d.spec.load.application_factor }),
    key("load.min_safety_pitting", "minimum safety factor against pitting SHmin (ISO) and SH (AGMA)",
        Real { unit: Factor, range: Between(0.5, 5.0), default: Some(1.0), slot: |d| &mut d.spec.load.min_safety_pitting }),
    key("load.min_safety_bending", "minimum safety factor against tooth root breakage SFmin (ISO) and SF (AGMA)",
        Real { unit: Factor, range: Between(0.5, 5.0), default: Some(1.3), slot: |d| &mut d.spec.load.min_safety_bending }),
    key("load.reliability", "reliability of the AGMA rating (KR, CR); ISO limits are for 1 % failures (0.99)",
        Real { unit: Fraction, range: Between(0.9, 0.9999), default: Some(0.99), slot: |d| &mut d.spec.load.reliability }),
    key("load.mounting", "bearing arrangement: AGMA Kmb 1.00 / 1.10 / 1.25; the column of ISO 10300-1 Table 4 (KHbeta-be)",
        Choice { names: BearingMounting::NAMES, default: "one-straddle", set: |d, v| set_choice(&mut d.spec.load.mounting, v) }),
    key("load.crowned", "teeth lengthwise crowned (AGMA Cxc 1.5 instead of 2.0)",
        Flag { default: false, slot: |d| &mut d.spec.load.crowned }),
    key("load.contact_pattern", "how the contact pattern is checked: full-load, light-load or sample-light-load (the row of ISO 10300-1 Table 4, KHbeta-be)",
        Choice { names: ContactPattern::NAMES, default: "light-load", set: |d, v| set_choice(&mut d.spec.load.contact_pattern, v) }),
    key("load.iso_accuracy_grade", "ISO 17485 accuracy grade B of both members: the single pitch tolerance f_pt for Kv and KHalpha when load.pitch_deviation_* are not given",
        Real { unit: Factor, range: Between(2.0, 12.0), default: Some(8.0), slot: |d| &mut d.spec.load.iso_accuracy_grade }),
    key("load.pitch_deviation_pinion", "single pitch deviation f_pt of the pinion (ISO Kv, KHalpha); none: the ISO 17485 tolerance of load.iso_accuracy_grade",
        MaybeReal { unit: Micrometre, range: Within(0.0, 1000.0), slot: |d| &mut d.spec.load.pitch_deviation_pinion }),
    key("load.pitch_deviation_gear", "single pitch deviation f_pt of the gear; none: the ISO 17485 tolerance of load.iso_accuracy_grade",
        MaybeReal { unit: Micrometre, range: Within(0.0, 1000.0), slot: |d| &mut d.spec.load.pitch_deviation_gear }),
    key("load.agma_quality", "AGMA transmission accuracy number Qv for Kv",
        Real { unit: Factor, range: Between(5.0, 11.0), default: Some(7.0), slot: |d| &mut d.spec.load.agma_quality }),
    key("load.oil_viscosity", "kinematic viscosity of the oil at 40 deg C (ISO ZL, Zv)",
        Real { unit: Viscosity, range: Between(5.0, 5000.0), default: Some(100.0), slot: |d| &mut d.spec.load.oil_viscosity }),
    key("load.flank_roughness", "mean peak-to-valley flank roughness Rz of both members (ISO ZR)",
        Real { unit: Micrometre, range: Between(0.1, 40.0), default: Some(4.0), slot: |d| &mut d.spec.load.flank_roughness }),
    key("load.root_roughness", "mean peak-to-valley root roughness Rz of both members (ISO YRrelT)",
        Real { unit: Micrometre, range: Between(1.0, 40.0), default: Some(10.0), slot: |d| &mut d.spec.load.root_roughness }),
    key("load.agma_geometry_i", "AGMA 2003 pitting geometry factor I read off its chart (AGMA 2003 annex D, Shigley Fig. 15-6), overriding the computed one; none: computed from the geometry (AGMA 2003 annex C)",
        MaybeReal { unit: Factor, range: Within(0.0, 1.0), slot: |d| &mut d.spec.load.agma_geometry_i }),
    key("load.agma_geometry_j_pinion", "AGMA 2003 bending geometry factor J of the pinion read off its chart (AGMA 2003 annex D, Shigley Fig. 15-7), overriding the computed one; none: computed from the geometry (AGMA 2003 annex C)",
        MaybeReal { unit: Factor, range: Within(0.0, 1.0), slot: |d| &mut d.spec.load.agma_geometry_j_pinion }),
    key("load.agma_geometry_j_gear", "AGMA 2003 bending geometry factor J of the gear read off its chart, overriding the computed one; none: computed from the geometry (AGMA 2003 annex C)",
        MaybeReal { unit: Factor, range: Within(0.0, 1.0), slot: |d| &mut d.spec.load.agma_geometry_j_gear }),

    key("pinion.material", "material from the table in src/stress/materials.rs (README, Stress); the keys below override its values",
        Choice { names: MaterialId::NAMES, default: "18CrNiMo7-6", set: |d, v| set_choice(&mut d.spec.pinion_material.material, v) }),
    key("pinion.elastic_modulus", "Young's modulus E; none: the material's",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.pinion_material.elastic_modulus }),
    key("pinion.poisson_ratio", "Poisson's ratio; none: the material's",
        MaybeReal { unit: Factor, range: Within(0.0, 0.5), slot: |d| &mut d.spec.pinion_material.poisson_ratio }),
    key("pinion.density", "density of the mass properties and both dynamic models; none: the material's",
        MaybeReal { unit: Density, range: Above(0.0), slot: |d| &mut d.spec.pinion_material.density }),
    key("pinion.sigma_hlim", "allowable contact stress number sigma_Hlim (ISO 6336-5); none: the material's",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.pinion_material.sigma_hlim }),
    key("pinion.sigma_flim", "nominal bending stress number sigma_Flim (ISO 6336-5, = sigma_FE / 2); none: the material's",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.pinion_material.sigma_flim }),
    key("pinion.agma_sac", "AGMA 2003 allowable contact stress number s_ac; none: the material's (if tabled)",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.pinion_material.agma_sac }),
    key("pinion.agma_sat", "AGMA 2003 allowable bending stress number s_at; none: the material's (if tabled)",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.pinion_material.agma_sat }),

    key("gear.material", "material from the table in src/stress/materials.rs (README, Stress); the keys below override its values",
        Choice { names: MaterialId::NAMES, default: "18CrNiMo7-6", set: |d, v| set_choice(&mut d.spec.gear_material.material, v) }),
    key("gear.elastic_modulus", "Young's modulus E; none: the material's",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.gear_material.elastic_modulus }),
    key("gear.poisson_ratio", "Poisson's ratio; none: the material's",
        MaybeReal { unit: Factor, range: Within(0.0, 0.5), slot: |d| &mut d.spec.gear_material.poisson_ratio }),
    key("gear.density", "density of the mass properties and both dynamic models; none: the material's",
        MaybeReal { unit: Density, range: Above(0.0), slot: |d| &mut d.spec.gear_material.density }),
    key("gear.sigma_hlim", "allowable contact stress number sigma_Hlim (ISO 6336-5); none: the material's",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.gear_material.sigma_hlim }),
    key("gear.sigma_flim", "nominal bending stress number sigma_Flim (ISO 6336-5, = sigma_FE / 2); none: the material's",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.gear_material.sigma_flim }),
    key("gear.agma_sac", "AGMA 2003 allowable contact stress number s_ac; none: the material's (if tabled)",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.gear_material.agma_sac }),
    key("gear.agma_sat", "AGMA 2003 allowable bending stress number s_at; none: the material's (if tabled)",
        MaybeReal { unit: Mpa, range: Above(0.0), slot: |d| &mut d.spec.gear_material.agma_sat }),
    key("simulation.input_speed", "pinion speed as an expression of time (ADAMS functions; `360d` = 360 deg/s = 60 rpm): followed exactly with drive = speed; with drive = torque its value at time 0 starts the run (not with load = speed)",
        Kind::Expr { unit: "rad/s", default: "STEP(time, 0, 0, 0.5, 360d)", slot: |d| &mut d.spec.simulation.input_speed }),
    key("simulation.load_torque", "load torque on the gear against its rotation, an expression of time (load = torque only)",
        Kind::Expr { unit: "N*m", default: "0", slot: |d| &mut d.spec.simulation.load_torque }),
    key("simulation.drive", "speed: the pinion follows input_speed (its torque an output); torque: its rotation is free under input_torque (none: load_torque z1/z2) and starts at input_speed(0), or output_speed(0) z2/z1 with load = speed",
        Choice { names: super::simulation::DriveKind::NAMES, default: "speed", set: |d, v| set_choice(&mut d.spec.simulation.drive, v) }),
    key("simulation.input_torque", "torque on the pinion in its rotation direction, an expression of time (drive = torque only; required with load = speed); none: load_torque z1/z2, the reflected load",
        Kind::MaybeExpr { unit: "N*m", slot: |d| &mut d.spec.simulation.input_torque }),
    key("simulation.load", "torque: the gear carries load_torque; speed: the gear follows output_speed exactly (its torque an output; with drive = speed too both speeds are prescribed, a stiffness rig)",
        Choice { names: super::simulation::LoadKind::NAMES, default: "torque", set: |d, v| set_choice(&mut d.spec.simulation.load, v) }),
    key("simulation.output_speed", "gear speed as an expression of time (load = speed only, and required then)",
        Kind::MaybeExpr { unit: "rad/s", slot: |d| &mut d.spec.simulation.output_speed }),
    key("simulation.duration", "simulated time",
        Real { unit: Unit::Seconds, range: Range::Within(0.0, 10000.0), default: Some(1.0), slot: |d| &mut d.spec.simulation.duration }),
    key("simulation.output_step", "interval of the written time history; none: duration / 4000",
        MaybeReal { unit: Unit::Seconds, range: Range::Above(0.0), slot: |d| &mut d.spec.simulation.output_step }),
    key("simulation.bearing_stiffness_x", "bearing stiffness of each member along its own x (radial; lumped, and multibody with bearings = compliant)",
        Real { unit: Unit::NPerMm, range: Range::Above(0.0), default: Some(500000.0), slot: |d| &mut d.spec.simulation.bearing_stiffness[0] }),
    key("simulation.bearing_stiffness_y", "bearing stiffness along its own y (radial)",
        Real { unit: Unit::NPerMm, range: Range::Above(0.0), default: Some(500000.0), slot: |d| &mut d.spec.simulation.bearing_stiffness[1] }),
    key("simulation.bearing_stiffness_z", "bearing stiffness along its own axis z",
        Real { unit: Unit::NPerMm, range: Range::Above(0.0), default: Some(200000.0), slot: |d| &mut d.spec.simulation.bearing_stiffness[2] }),
    key("simulation.bearing_damping_x", "bearing damping along its own x",
        Real { unit: Unit::NsPerMm, range: Range::AtLeast(0.0), default: Some(0.5), slot: |d| &mut d.spec.simulation.bearing_damping[0] }),
    key("simulation.bearing_damping_y", "bearing damping along its own y",
        Real { unit: Unit::NsPerMm, range: Range::AtLeast(0.0), default: Some(0.5), slot: |d| &mut d.spec.simulation.bearing_damping[1] }),
    key("simulation.bearing_damping_z", "bearing damping along its own axis z",
        Real { unit: Unit::NsPerMm, range: Range::AtLeast(0.0), default: Some(0.5), slot: |d| &mut d.spec.simulation.bearing_damping[2] }),
    key("simulation.mesh_damping_ratio", "mesh damping ratio zeta: c = 2 zeta sqrt(k_mean m_e)",
        Real { unit: Unit::Factor, range: Range::Between(0.0, 1.0), default: Some(0.05), slot: |d| &mut d.spec.simulation.mesh_damping_ratio }),
    key("simulation.mesh_stiffness", "single tooth-pair stiffness, or \"fe:PATH\": the mesh stiffness against roll from an FE mesh_stiffness.csv (path relative to this file; the lumped model interpolates it periodically over the mesh cycle, the multibody model fits its contact springs to it, sweep reads it for every point); none: ISO 6336-1 method B on the virtual cylindrical gears",
        Kind::MaybeStiffness { unit: Unit::NPerMm, range: Range::Above(0.0), slot: |d| &mut d.spec.simulation.mesh_stiffness }),
    key("simulation.integrator", "dopri5: Dormand-Prince 5(4) with error control; rk4: classical Runge-Kutta, fixed step",
        Choice { names: super::simulation::IntegratorKind::NAMES, default: "dopri5", set: |d, v| set_choice(&mut d.spec.simulation.integrator, v) }),
    key("simulation.rel_tolerance", "relative tolerance of dopri5",
        Real { unit: Unit::Factor, range: Range::Between(1e-12, 0.01), default: Some(1e-6), slot: |d| &mut d.spec.simulation.rel_tolerance }),
    key("simulation.abs_tolerance", "absolute tolerance of dopri5 on displacements (velocities scaled by the highest natural frequency)",
        Real { unit: Unit::Mm, range: Range::Between(1e-12, 0.01), default: Some(1e-6), slot: |d| &mut d.spec.simulation.abs_tolerance }),
    key("simulation.steps_per_mesh", "fewest steps per mesh period: the largest step is the mesh period over this",
        Real { unit: Unit::Factor, range: Range::Between(4.0, 10000.0), default: Some(30.0), slot: |d| &mut d.spec.simulation.steps_per_mesh }),
    key("simulation.rk4_step", "fixed step of rk4; none: from the mesh period and the highest natural frequency",
        MaybeReal { unit: Unit::Seconds, range: Range::Above(0.0), slot: |d| &mut d.spec.simulation.rk4_step }),
    key("simulation.min_step", "smallest step dopri5 may take (ADAMS HMIN): a step rejected at it stops the run, which then writes what it computed as *.partial.csv",
        Real { unit: Unit::Seconds, range: Range::Between(0.0, 1.0), default: Some(1e-12), slot: |d| &mut d.spec.simulation.min_step }),
    key("simulation.max_steps", "step budget of a run: one estimated to need more is refused before it starts, one that needs more stops there and writes what it computed as *.partial.csv; none: 3000000 lumped, 200000 multibody",
        MaybeReal { unit: Unit::Factor, range: Range::Between(1000.0, 1e10), slot: |d| &mut d.spec.simulation.max_steps }),
    key("simulation.bearings", "multibody: rigid (revolute joints fixed in space) or compliant (each member's centre on the bearing_stiffness_* / bearing_damping_* springs in its own x, y, z)",
        Choice { names: super::simulation::BearingsKind::NAMES, default: "rigid", set: |d, v| set_choice(&mut d.spec.simulation.bearings, v) }),
    key("simulation.contact_law", "multibody contact force law: impact (ADAMS), recurdyn, hertz (point contact: impact form, exponent 1.5, stiffness 4/3 E* sqrt(R) unless given), or line (Johnson line contact in series with ISO 6336-1 c' bending)",
        Choice { names: super::simulation::ContactLawKind::NAMES, default: "line", set: |d, v| set_choice(&mut d.spec.simulation.contact_law, v) }),
    key("simulation.contact_stiffness", "multibody: stiffness k of one tooth pair's whole-face contact (split over the slices; for line, a pair's mean stiffness times b, N/mm); none: Hertz-derived, or ISO 6336-1 for line",
        MaybeReal { unit: Unit::ContactStiffness, range: Range::Above(0.0), slot: |d| &mut d.spec.simulation.contact_stiffness }),
    key("simulation.contact_exponent", "multibody: force exponent (IMPACT e, RecurDyn m1; ignored by hertz, which uses 1.5)",
        Real { unit: Unit::Factor, range: Range::Between(0.5, 5.0), default: Some(1.5), slot: |d| &mut d.spec.simulation.contact_exponent }),
    key("simulation.contact_damping", "multibody: contact damping (IMPACT/hertz cmax in N*s/mm; RecurDyn c in N*s^m2/mm^(m2+m3)), per tooth pair",
        Real { unit: Unit::NsPerMm, range: Range::AtLeast(0.0), default: Some(0.1), slot: |d| &mut d.spec.simulation.contact_damping }),
    key("simulation.contact_penetration", "multibody: IMPACT penetration d at which the full damping acts",
        Real { unit: Unit::Mm, range: Range::Between(1e-6, 1.0), default: Some(0.01), slot: |d| &mut d.spec.simulation.contact_penetration }),
    key("simulation.contact_damping_exponent", "multibody: RecurDyn damping exponent m2",
        Real { unit: Unit::Factor, range: Range::Between(0.0, 5.0), default: Some(1.0), slot: |d| &mut d.spec.simulation.contact_damping_exponent }),
    key("simulation.contact_indentation_exponent", "multibody: RecurDyn indentation exponent m3 (above 1 keeps the damping from pulling at first touch)",
        Real { unit: Unit::Factor, range: Range::Between(0.0, 5.0), default: Some(2.0), slot: |d| &mut d.spec.simulation.contact_indentation_exponent }),
    key("simulation.contact_slices", "multibody: lengthwise slices per flank, toe to heel (a whole number)",
        Real { unit: Unit::Factor, range: Range::Between(2.0, 41.0), default: Some(7.0), slot: |d| &mut d.spec.simulation.contact_slices }),
    key("simulation.friction_static", "multibody: static Coulomb friction coefficient (0 with friction_dynamic 0: no friction)",
        Real { unit: Unit::Factor, range: Range::Between(0.0, 2.0), default: Some(0.0), slot: |d| &mut d.spec.simulation.friction_static }),
    key("simulation.friction_dynamic", "multibody: dynamic Coulomb friction coefficient",
        Real { unit: Unit::Factor, range: Range::Between(0.0, 2.0), default: Some(0.0), slot: |d| &mut d.spec.simulation.friction_dynamic }),
    key("simulation.stiction_velocity", "multibody: slip speed at which the static coefficient is reached (ADAMS stiction transition velocity)",
        Real { unit: Unit::MmPerS, range: Range::Above(0.0), default: Some(100.0), slot: |d| &mut d.spec.simulation.stiction_velocity }),
    key("simulation.friction_transition_velocity", "multibody: slip speed from which the dynamic coefficient holds (above stiction_velocity)",
        Real { unit: Unit::MmPerS, range: Range::Above(0.0), default: Some(1000.0), slot: |d| &mut d.spec.simulation.friction_transition_velocity }),
    key("simulation.measure_from", "multibody: start of the window of the summary's means; none: when the drive expressions that act settle (input_speed and load_torque, or those of the chosen drives; else half the run)",
        MaybeReal { unit: Unit::Seconds, range: Range::AtLeast(0.0), slot: |d| &mut d.spec.simulation.measure_from }),
    key("fe.friction", "Coulomb friction coefficient of the flank contact in `bevelforge fe` (CalculiX *FRICTION, stick slope 1/100 of the penalty slope); 0: frictionless; --friction overrides it",
        Real { unit: Factor, range: Between(0.0, 0.5), default: Some(0.0), slot: |d| &mut d.spec.fe.friction }),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_names_are_unique() {
        for (i, key) in KEYS.iter().enumerate() {
            assert_eq!(
                find(key.name).map(|(at, _)| at),
                Some(i),
                "{} listed twice",
                key.name
            );
        }
    }

    #[test]
    fn suggestions_for_typos() {
        assert_eq!(suggest("pair.modul").as_deref(), Some("pair.module"));
        assert_eq!(suggest("pinon").as_deref(), Some("pinion"));
        assert_eq!(suggest("pinon.bore").as_deref(), Some("pinion.bore"));
        assert_eq!(
            suggest("pair.pressure").as_deref(),
            Some("pair.pressure_angle")
        );
        assert_eq!(suggest("pair.bore").as_deref(), Some("pinion.bore"));
        assert_eq!(suggest("outptu").as_deref(), Some("output"));
        assert_eq!(suggest("module").as_deref(), Some("pair.module"));
        assert!(suggest("pair.teeth").is_some_and(|s| s.starts_with("pair.teeth_")));
        assert_eq!(suggest("colour"), None);
        assert_eq!(suggest("pair.zzz"), None);
    }

    #[test]
    fn names() {
        for good in ["seed001_17x35", "bevel_pair", "a.b-c", "x"] {
            assert!(is_valid_name(good), "{good}");
        }
        for bad in ["", ".", "..", "a b", "a/b", "ä", &"x".repeat(256)] {
            assert!(!is_valid_name(bad), "{bad}");
        }
    }

    #[test]
    fn ranges_reject_non_finite() {
        for range in [
            Above(0.0),
            AtLeast(0.0),
            Between(0.0, 1.0),
            Within(-1.0, 1.0),
            BelowModule,
        ] {
            assert!(!range.contains(f64::NAN));
            assert!(!range.contains(f64::INFINITY));
        }
    }
}
