//! The parsed pair specification. Inside these structs lengths are mm and
//! angles are radians, whatever the file said.

use super::file_name::FileName;
use serde::Serialize;

/// Everything a parameter file says about one bevel gear pair.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairSpec {
    /// Output folder name, `[A-Za-z0-9_.-]+` (unitless).
    pub name: String,
    /// Parameters shared by pinion and gear (mm, rad).
    pub pair: PairParams,
    /// Blank of the pinion (mm).
    pub pinion: BlankSpec,
    /// Blank of the gear (mm).
    pub gear: BlankSpec,
    /// How the solids are written (mm).
    pub output: OutputSpec,
    /// Values a drawing lists that are normally derived, kept for checking (mm, rad).
    pub stated: StatedValues,
    /// The load case of `bevelforge stress` (N*m, rpm, h); left out of the
    /// JSON when untouched, so specs without a load hash as before.
    #[serde(skip_serializing_if = "LoadSpec::is_default")]
    pub load: LoadSpec,
    /// The pinion's material (MPa, kg/m^3); left out of the JSON when default.
    #[serde(skip_serializing_if = "MaterialSpec::is_default")]
    pub pinion_material: MaterialSpec,
    /// The gear's material (MPa, kg/m^3); left out of the JSON when default.
    #[serde(skip_serializing_if = "MaterialSpec::is_default")]
    pub gear_material: MaterialSpec,
    /// The `[simulation]` section of `bevelforge simulate` (s, N/mm, N*s/mm,
    /// mm); left out of the JSON when untouched, so specs hash as before.
    #[serde(skip_serializing_if = "super::simulation::SimulationSpec::is_default")]
    pub simulation: super::simulation::SimulationSpec,
    /// The `[fe]` section of `bevelforge fe` (unitless); left out of the
    /// JSON when untouched, so specs hash as before.
    #[serde(skip_serializing_if = "FeSpec::is_default")]
    pub fe: FeSpec,
    /// The keys the input gave a value (dotted names, in key-table order),
    /// so a report can say where a value came from (the file or the
    /// default) and a job can name a key it does not read. Not serialised:
    /// the spec's JSON (and its hash) is about values only.
    #[serde(skip)]
    pub given: Vec<&'static str>,
}

impl PairSpec {
    /// Whether the input gave `key` (a dotted name) a value.
    pub fn gave(&self, key: &str) -> bool {
        self.given.contains(&key)
    }
}

/// Settings of the finite-element contact analysis (`[fe]`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeSpec {
    /// Coulomb friction coefficient of the flank contact, 1 (0: frictionless).
    pub friction: f64,
}

impl FeSpec {
    /// The values a file without `[fe]` gets (the key table's defaults).
    pub fn defaults() -> FeSpec {
        FeSpec { friction: 0.0 }
    }

    /// True when nothing differs from [`FeSpec::defaults`].
    pub fn is_default(&self) -> bool {
        *self == FeSpec::defaults()
    }
}

/// The tooth-level parameters of the pair.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairParams {
    /// Angle between the shafts, rad.
    pub shaft_angle: f64,
    /// Number of pinion teeth (count).
    pub teeth_pinion: u32,
    /// Number of gear teeth (count).
    pub teeth_gear: u32,
    /// Outer transverse module, mm.
    pub module: f64,
    /// Pressure angle, rad.
    pub pressure_angle: f64,
    /// Face width, mm.
    pub face_width: f64,
    /// Addendum/dedendum system (unitless choice).
    pub tooth_system: ToothSystem,
    /// Profile shift coefficient x1 of the pinion; the gear gets -x1 (coefficient of the module).
    pub profile_shift: f64,
    /// Tangential (thickness) shift coefficient xs1 of the pinion; the gear gets -xs1 (coefficient of the module).
    pub thickness_change: f64,
    /// Gleason thickness factor K (coefficient of the module).
    pub thickness_factor: f64,
    /// Circumferential backlash at the outer pitch circle, mm.
    pub backlash: f64,
    /// Tool edge radius (coefficient of the module); `None`: the design
    /// derives c / (1 - sin a) from the clearance c.
    pub tool_edge_radius: Option<f64>,
    /// Flank form (unitless choice).
    pub profile: ProfileKind,
    /// Shape of the heel and toe faces (unitless choice).
    pub end_faces: EndFaces,
}

impl PairParams {
    /// A standard-system pair with every optional parameter at its default
    /// (no shift, no backlash, derived edge radius, spherical involute, cone
    /// ends): teeth z1:z2, outer module `module` (mm), pressure angle and
    /// shaft angle (rad), face width (mm). Override fields with `..`.
    pub fn basic(
        z1: u32,
        z2: u32,
        module: f64,
        pressure_angle: f64,
        shaft_angle: f64,
        face_width: f64,
    ) -> PairParams {
        PairParams {
            shaft_angle,
            teeth_pinion: z1,
            teeth_gear: z2,
            module,
            pressure_angle,
            face_width,
            tooth_system: ToothSystem::Standard,
            profile_shift: 0.0,
            thickness_change: 0.0,
            thickness_factor: 0.0,
            backlash: 0.0,
            tool_edge_radius: None,
            profile: ProfileKind::SphericalInvolute,
            end_faces: EndFaces::Cone,
        }
    }
}

/// How addendum and dedendum are shared between pinion and gear.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ToothSystem {
    /// ha = m(1+x), hf = m(1.25-x).
    Standard,
    /// Unequal addenda, whole depth 2.188 m, uniform clearance.
    Gleason,
}

/// The flank surface family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ProfileKind {
    /// Exact spherical involute.
    SphericalInvolute,
    /// Octoid, as a planar generating crown gear cuts it.
    Octoid,
}

/// The shape of the heel and toe end faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum EndFaces {
    /// Back cone and front cone, as manufactured.
    Cone,
    /// Spherical heel and toe.
    Sphere,
}

/// One member's own section: its flank modifications and its blank (body). `None` means "derive it from the pair later".
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BlankSpec {
    /// Bore diameter, mm.
    pub bore: Option<f64>,
    /// Hub diameter, mm.
    pub hub_diameter: Option<f64>,
    /// Hub length behind the back face, mm.
    pub hub_length: f64,
    /// Distance from the cone apex to the back face, mm.
    pub mounting_distance: Option<f64>,
    /// Distance from the cone apex to the front (toe-side) face, mm.
    pub front_face: Option<f64>,
    /// Lengthwise crowning: thickness removed from each flank at each end of
    /// the face, along the pitch circle, mm (parabolic, 0 at mid-face).
    pub crowning: f64,
    /// Tip relief: thickness removed from each flank at the tip, mm.
    pub profile_relief: f64,
    /// Start of the tip relief, as a fraction of the addendum above the pitch cone.
    pub relief_start: f64,
    /// Axial thickness of the web between rim and hub, recessed from the back
    /// face, mm; `None`: a solid body.
    pub web_thickness: Option<f64>,
    /// Radial thickness of the rim around a web's recess, mm; `None`: 2 modules.
    pub rim_thickness: Option<f64>,
    /// Keyway in the bore, mm.
    pub keyway: Option<Keyway>,
}

/// A keyway cut into the hub from the bore.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Keyway {
    /// Width, mm.
    pub width: f64,
    /// Depth into the hub measured from the bore, mm.
    pub depth: f64,
}

/// Output settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputSpec {
    /// Chordal tolerance of the STL triangulation, mm.
    pub stl_tolerance: f64,
    /// Write ASCII STL instead of binary (flag).
    pub stl_ascii: bool,
    /// Pose of the STL meshes: the CAD frame (as the STEP) or resting on the
    /// print bed (the 3MF is always posed for print).
    pub orientation: Orientation,
    /// Refine the heel and toe edges onto the exact end faces (flag, default
    /// on; see `brep::EDGE_TARGET`).
    pub exact_edges: bool,
    /// The files `generate` writes (`generate --write` overrides it).
    pub formats: FileFormats,
    /// Overhang limit of the print pose: facets facing down more steeply
    /// than this from the vertical need support, rad.
    pub print_overhang: f64,
    /// The face each member (pinion, gear) is printed on: chosen by support
    /// ([`PrintFace::Auto`]) or forced.
    pub print_face: [PrintFace; 2],
}

/// The blank face a member is printed on (`output.print_face_pinion`,
/// `output.print_face_gear`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PrintFace {
    /// The planar face needing the least support.
    Auto,
    /// The back face (the locating face at the mounting distance).
    BackFace,
    /// The hub's end face behind the back face.
    HubEnd,
    /// The floor of the web's recess.
    WebFloor,
    /// The front (toe-side) face.
    FrontFace,
}

impl PrintFace {
    /// The face's role as the print pose names it; `None` for `Auto`.
    pub fn role(self) -> Option<&'static str> {
        match self {
            PrintFace::Auto => None,
            PrintFace::BackFace => Some("back_face"),
            PrintFace::HubEnd => Some("hub_end"),
            PrintFace::WebFloor => Some("web_floor"),
            PrintFace::FrontFace => Some("front_face"),
        }
    }
}

/// A choice of output files, by the names `output.formats` and `--write`
/// accept ([`FileFormats::NAMES`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct FileFormats {
    /// `pinion.step`, `gear.step`, `pair.step` (flag).
    pub step: bool,
    /// `pinion.stl`, `gear.stl` (flag).
    pub stl: bool,
    /// `pair.3mf` (flag).
    pub threemf: bool,
    /// `report.json` (flag).
    pub report: bool,
    /// `pinion.svg`, `gear.svg` (flag).
    pub drawing: bool,
}

impl FileFormats {
    /// The names, in the order of the fields.
    pub const NAMES: &'static [&'static str] = &["step", "stl", "3mf", "report", "drawing"];

    /// Every file.
    pub const ALL: FileFormats = FileFormats {
        step: true,
        stl: true,
        threemf: true,
        report: true,
        drawing: true,
    };

    /// The formats named in `names` (each one of [`Self::NAMES`]); `None`
    /// for an unknown name.
    pub fn from_names<'a>(names: impl IntoIterator<Item = &'a str>) -> Option<FileFormats> {
        let mut f = FileFormats {
            step: false,
            stl: false,
            threemf: false,
            report: false,
            drawing: false,
        };
        for name in names {
            *match name {
                "step" => &mut f.step,
                "stl" => &mut f.stl,
                "3mf" => &mut f.threemf,
                "report" => &mut f.report,
                "drawing" => &mut f.drawing,
                _ => return None,
            } = true;
        }
        Some(f)
    }
}

/// The pose of a member's mesh in its STL file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Orientation {
    /// The member's own frame: apex at the origin, axis +Z (as in the STEP).
    Cad,
    /// Resting at z = 0 on the planar face that needs the least support
    /// (or the one `output.print_face_*` forces).
    Print,
}

/// Values a drawing or paper states; `None` when not stated.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct StatedValues {
    /// Pitch cone angle of the pinion, rad.
    pub pitch_angle_pinion: Option<f64>,
    /// Pitch cone angle of the gear, rad.
    pub pitch_angle_gear: Option<f64>,
    /// Face (tip) cone angle of the pinion, rad.
    pub face_angle_pinion: Option<f64>,
    /// Face (tip) cone angle of the gear, rad.
    pub face_angle_gear: Option<f64>,
    /// Root cone angle of the pinion, rad.
    pub root_angle_pinion: Option<f64>,
    /// Root cone angle of the gear, rad.
    pub root_angle_gear: Option<f64>,
    /// Outer cone distance, mm.
    pub outer_cone_distance: Option<f64>,
    /// Mean cone distance, mm.
    pub mean_cone_distance: Option<f64>,
    /// Outer pitch diameter of the pinion, mm.
    pub pitch_diameter_pinion: Option<f64>,
    /// Outer pitch diameter of the gear, mm.
    pub pitch_diameter_gear: Option<f64>,
    /// Outside (tip) diameter of the pinion, mm.
    pub outside_diameter_pinion: Option<f64>,
    /// Outside (tip) diameter of the gear, mm.
    pub outside_diameter_gear: Option<f64>,
    /// Outer addendum of the pinion, mm.
    pub addendum_pinion: Option<f64>,
    /// Outer addendum of the gear, mm.
    pub addendum_gear: Option<f64>,
    /// Outer dedendum of the pinion, mm.
    pub dedendum_pinion: Option<f64>,
    /// Outer dedendum of the gear, mm.
    pub dedendum_gear: Option<f64>,
}

/// The load case of a strength rating (`[load]`). Torques stay in the unit
/// the file gives (N*m, or lbf*in with `units = Us`); the rating converts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadSpec {
    /// Units of the torque keys (choice).
    pub units: LoadUnits,
    /// Torque on the pinion, N*m (lbf*in with US units); `None`: not given.
    pub torque_pinion: Option<f64>,
    /// Torque on the gear, N*m (lbf*in with US units); `None`: not given.
    pub torque_gear: Option<f64>,
    /// Pinion speed, rpm; `None`: not given (the rating needs it).
    pub speed_pinion: Option<f64>,
    /// Required life, h.
    pub life: f64,
    /// Application (overload) factor KA = Ko (unitless).
    pub application_factor: f64,
    /// Minimum safety factor against pitting SHmin (unitless).
    pub min_safety_pitting: f64,
    /// Minimum safety factor against tooth root breakage SFmin (unitless).
    pub min_safety_bending: f64,
    /// Reliability for the AGMA factors KR and CR (fraction, 0.99 = 1 % failures).
    pub reliability: f64,
    /// How the members are mounted (choice).
    pub mounting: BearingMounting,
    /// How the contact pattern was checked (choice; ISO KHbeta-be row).
    pub contact_pattern: ContactPattern,
    /// Lengthwise crowned teeth (flag).
    pub crowned: bool,
    /// ISO 17485 accuracy grade B of both members, for the single pitch tolerance (unitless, 2 to 12).
    pub iso_accuracy_grade: f64,
    /// Single pitch deviation f_pt of the pinion, um; `None`: the ISO 17485 tolerance of the grade.
    pub pitch_deviation_pinion: Option<f64>,
    /// Single pitch deviation f_pt of the gear, um; `None`: the ISO 17485 tolerance of the grade.
    pub pitch_deviation_gear: Option<f64>,
    /// AGMA transmission accuracy number Qv (unitless, 5 to 11).
    pub agma_quality: f64,
    /// Kinematic viscosity of the oil at 40 deg C, mm^2/s.
    pub oil_viscosity: f64,
    /// Mean flank roughness Rz of both members, um.
    pub flank_roughness: f64,
    /// Mean root roughness Rz of both members, um.
    pub root_roughness: f64,
    /// AGMA pitting geometry factor I from a chart (unitless); `None`: computed (AGMA 2003 annex C).
    pub agma_geometry_i: Option<f64>,
    /// AGMA bending geometry factor J of the pinion from a chart (unitless); `None`: computed.
    pub agma_geometry_j_pinion: Option<f64>,
    /// AGMA bending geometry factor J of the gear from a chart (unitless); `None`: computed.
    pub agma_geometry_j_gear: Option<f64>,
}

impl LoadSpec {
    /// The values a file without `[load]` gets (the key table's defaults).
    pub fn defaults() -> LoadSpec {
        LoadSpec {
            units: LoadUnits::Si,
            torque_pinion: None,
            torque_gear: None,
            speed_pinion: None,
            life: 20000.0,
            application_factor: 1.0,
            min_safety_pitting: 1.0,
            min_safety_bending: 1.3,
            reliability: 0.99,
            mounting: BearingMounting::OneStraddle,
            contact_pattern: ContactPattern::LightLoad,
            pitch_deviation_pinion: None,
            pitch_deviation_gear: None,
            crowned: false,
            iso_accuracy_grade: 8.0,
            agma_quality: 7.0,
            oil_viscosity: 100.0,
            flank_roughness: 4.0,
            root_roughness: 10.0,
            agma_geometry_i: None,
            agma_geometry_j_pinion: None,
            agma_geometry_j_gear: None,
        }
    }

    /// True when nothing differs from [`LoadSpec::defaults`].
    pub fn is_default(&self) -> bool {
        *self == LoadSpec::defaults()
    }
}

/// Units of the load keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LoadUnits {
    /// Torques in N*m.
    Si,
    /// Torques in lbf*in (US customary, as AGMA 2003 writes them).
    Us,
}

/// Bearing arrangement: AGMA 2003 Kmb, ISO 10300-1 KHbeta-be.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum BearingMounting {
    /// Both members straddle mounted (1.00).
    BothStraddle,
    /// One member straddle mounted (1.10).
    OneStraddle,
    /// Neither member straddle mounted (1.25).
    NeitherStraddle,
}

/// How the contact pattern was checked: the rows of ISO 10300-1 Table 4
/// (mounting factor KHbeta-be).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactPattern {
    /// Checked under full load on every gear set in its housing.
    FullLoad,
    /// Checked under a light test load on every gear set.
    LightLoad,
    /// Checked under a light test load on sample gear sets only.
    SampleLightLoad,
}

/// A gear material from the table of `stress::materials`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum MaterialId {
    /// Case-hardened 18CrNiMo7-6.
    #[serde(rename = "18CrNiMo7-6")]
    CaseHardened18CrNiMo76,
    /// Case-hardened 17CrNiMo6 (the older name of the same steel family).
    #[serde(rename = "17CrNiMo6")]
    CaseHardened17CrNiMo6,
    /// Through-hardened (quenched and tempered) 42CrMo4.
    #[serde(rename = "42CrMo4")]
    ThroughHardened42CrMo4,
    /// Gas-nitrided 31CrMoV9.
    #[serde(rename = "31CrMoV9-nitrided")]
    Nitrided31CrMoV9,
    /// Grey cast iron EN-GJL-250.
    #[serde(rename = "EN-GJL-250")]
    GreyIron,
    /// Nodular (ductile) cast iron EN-GJS-700-2.
    #[serde(rename = "EN-GJS-700-2")]
    NodularIron,
    /// Acetal (POM) homopolymer, as molded or printed.
    #[serde(rename = "POM")]
    Pom,
}

/// One member's material: a table entry and the values that override it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MaterialSpec {
    /// The table entry (choice).
    pub material: MaterialId,
    /// Young's modulus E, MPa; `None`: the table's.
    pub elastic_modulus: Option<f64>,
    /// Poisson's ratio (unitless); `None`: the table's.
    pub poisson_ratio: Option<f64>,
    /// Density, kg/m^3; `None`: the table's.
    pub density: Option<f64>,
    /// Allowable contact stress number sigma_Hlim (ISO 6336-5), MPa; `None`: the table's.
    pub sigma_hlim: Option<f64>,
    /// Nominal bending stress number sigma_Flim (ISO 6336-5), MPa; `None`: the table's.
    pub sigma_flim: Option<f64>,
    /// AGMA 2003 allowable contact stress number s_ac, MPa; `None`: the table's.
    pub agma_sac: Option<f64>,
    /// AGMA 2003 allowable bending stress number s_at, MPa; `None`: the table's.
    pub agma_sat: Option<f64>,
}

impl MaterialSpec {
    /// The default material: case-hardened 18CrNiMo7-6, nothing overridden.
    pub fn defaults() -> MaterialSpec {
        MaterialSpec {
            material: MaterialId::CaseHardened18CrNiMo76,
            elastic_modulus: None,
            poisson_ratio: None,
            density: None,
            sigma_hlim: None,
            sigma_flim: None,
            agma_sac: None,
            agma_sat: None,
        }
    }

    /// True when nothing differs from [`MaterialSpec::defaults`].
    pub fn is_default(&self) -> bool {
        *self == MaterialSpec::defaults()
    }
}

impl FileName for LoadUnits {
    const NAMES: &'static [&'static str] = &["si", "us"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "si" => Some(Self::Si),
            "us" => Some(Self::Us),
            _ => None,
        }
    }
}

impl FileName for BearingMounting {
    const NAMES: &'static [&'static str] = &["both-straddle", "one-straddle", "neither-straddle"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "both-straddle" => Some(Self::BothStraddle),
            "one-straddle" => Some(Self::OneStraddle),
            "neither-straddle" => Some(Self::NeitherStraddle),
            _ => None,
        }
    }
}

impl FileName for ContactPattern {
    const NAMES: &'static [&'static str] = &["full-load", "light-load", "sample-light-load"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "full-load" => Some(Self::FullLoad),
            "light-load" => Some(Self::LightLoad),
            "sample-light-load" => Some(Self::SampleLightLoad),
            _ => None,
        }
    }
}

impl FileName for MaterialId {
    const NAMES: &'static [&'static str] = &[
        "18CrNiMo7-6",
        "17CrNiMo6",
        "42CrMo4",
        "31CrMoV9-nitrided",
        "EN-GJL-250",
        "EN-GJS-700-2",
        "POM",
    ];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "18CrNiMo7-6" => Some(Self::CaseHardened18CrNiMo76),
            "17CrNiMo6" => Some(Self::CaseHardened17CrNiMo6),
            "42CrMo4" => Some(Self::ThroughHardened42CrMo4),
            "31CrMoV9-nitrided" => Some(Self::Nitrided31CrMoV9),
            "EN-GJL-250" => Some(Self::GreyIron),
            "EN-GJS-700-2" => Some(Self::NodularIron),
            "POM" => Some(Self::Pom),
            _ => None,
        }
    }
}

impl FileName for ToothSystem {
    const NAMES: &'static [&'static str] = &["standard", "gleason"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "standard" => Some(Self::Standard),
            "gleason" => Some(Self::Gleason),
            _ => None,
        }
    }
}

impl FileName for ProfileKind {
    const NAMES: &'static [&'static str] = &["spherical-involute", "octoid"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "spherical-involute" => Some(Self::SphericalInvolute),
            "octoid" => Some(Self::Octoid),
            _ => None,
        }
    }
}

impl FileName for Orientation {
    const NAMES: &'static [&'static str] = &["cad", "print"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "cad" => Some(Self::Cad),
            "print" => Some(Self::Print),
            _ => None,
        }
    }
}

impl FileName for PrintFace {
    const NAMES: &'static [&'static str] =
        &["auto", "back_face", "hub_end", "web_floor", "front_face"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "auto" => Some(Self::Auto),
            "back_face" => Some(Self::BackFace),
            "hub_end" => Some(Self::HubEnd),
            "web_floor" => Some(Self::WebFloor),
            "front_face" => Some(Self::FrontFace),
            _ => None,
        }
    }
}

impl FileName for EndFaces {
    const NAMES: &'static [&'static str] = &["cone", "sphere"];
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "cone" => Some(Self::Cone),
            "sphere" => Some(Self::Sphere),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The names the parser accepts must be the names the report echoes.
    fn assert_names_round_trip<T: FileName + Serialize>() {
        for name in T::NAMES {
            let value = T::from_name(name).expect("every listed name parses");
            assert_eq!(
                toml::Value::try_from(value).ok(),
                Some(toml::Value::from(*name))
            );
        }
        assert!(T::from_name("no-such-name").is_none());
    }

    #[test]
    fn enum_names_parse_and_serialize_alike() {
        assert_names_round_trip::<ToothSystem>();
        assert_names_round_trip::<ProfileKind>();
        assert_names_round_trip::<EndFaces>();
        assert_names_round_trip::<LoadUnits>();
        assert_names_round_trip::<BearingMounting>();
        assert_names_round_trip::<MaterialId>();
    }
}
