//! Pilot assembly: the Mortensen et al. 2018 HYOID 1.2 neck (as read by [`super::osim`]) on a
//! trunk that sits in the aircraft seat, with a helmet on the skull, physically valid segment
//! inertias, a three-rotation torso joint, and the posture presets.
//!
//! What [`assemble_pilot`] changes in the neck model:
//! * **Seat.** The ground is the seat frame (x forward, y up along an upright seat back,
//!   z right). The seat back angle turns the trunk's parent frame about z: reclining
//!   (positive angle) tips the trunk's y axis back, to (−sin θ, cos θ, 0).
//! * **Torso joint.** The file's ground→`spine` CustomJoint (rotations Z, X, Y; then x, y, z
//!   translations; all locked) becomes the torso joint: its three rotations `gndpitch`,
//!   `gndroll`, `gndyaw` are unlocked (Zhou et al. drive such joints, which no muscle spans, by
//!   PD joint torques), its translations stay locked.
//! * **Trunk.** The `spine` body, 70 kg with I = 1 kg·m² in the file, gets the trunk mass and
//!   inertia of de Leva (1996) for a 70 kg male ([`anthropometry::trunk`]), its centre of mass
//!   51.38 % of the 0.603 m trunk length below the C7–T1 joint. The welded shoulder-girdle
//!   bodies (ribcage, scapulae, clavicles: 1 kg placeholders with I up to 1 kg·m²) become
//!   massless attachment frames, since de Leva's trunk segment contains them. The arms are
//!   not modelled.
//! * **Vertebrae.** The placeholder inertias of `cerv1`…`cerv7` (0.02, 0.08, 0.02 kg·m²,
//!   docs/models.md §4.1, which violate the triangle inequality) are replaced by
//!   [`anthropometry::cervical_segment`] of each segment's own mass and joint-to-joint height.
//! * **Helmet.** A body `helmet` welded to the skull, with the mass, centre of mass (skull
//!   frame) and principal inertia (skull axes) of [`PilotSettings::helmet`]; a zero mass is
//!   allowed.

use nalgebra::{Isometry3, Matrix3, UnitQuaternion, Vector3};

use super::anthropometry::{self, REFERENCE_BODY_MASS};
use super::{Body, JointKind, Model};
use thiserror::Error;

use crate::range::{OutOfRange, check_range};

/// Errors of the pilot assembly and the posture targets.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PilotError {
    /// A setting outside its allowed range, or not finite.
    #[error(transparent)]
    OutOfRange(#[from] OutOfRange),
    /// The neck model or a setting cannot be assembled into a pilot.
    #[error("{0}")]
    Model(String),
}

/// A helmet fixed on the skull.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helmet {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the skull frame (m).
    pub com: Vector3<f64>,
    /// Principal moments of inertia about the centre of mass, skull axes (kg·m²).
    pub inertia: Vector3<f64>,
}

impl Default for Helmet {
    /// HGU-68/P: 1.47 kg with oxygen hose (NAVAIR via Task & Purpose, docs/models.md §5). Its
    /// centre of mass and inertia are not published; the defaults assume a thin spherical shell of
    /// radius 0.14 m (I = 2/3·m·r²) centred 0.10 m above the skull origin.
    fn default() -> Self {
        let mass = 1.47;
        let i = 2.0 / 3.0 * mass * 0.14 * 0.14;
        Helmet {
            mass,
            com: Vector3::new(0.0, 0.10, 0.0),
            inertia: Vector3::new(i, i, i),
        }
    }
}

/// What [`assemble_pilot`] needs to seat the neck: the helmet and the seat back.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PilotSettings {
    /// Helmet on the skull.
    pub helmet: Helmet,
    /// Seat back angle from vertical, reclined positive (rad).
    pub seat_back_angle: f64,
}

/// Posture presets (docs/models.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PosturePreset {
    /// Seated upright, looking ahead.
    LookAhead = 0,
    /// Head turned and extended, torso turned, to look behind (check six; docs/postures.md).
    Check6 = 1,
    /// Targets taken from the posture inputs.
    Custom = 2,
}

crate::integer_codes!(PosturePreset: LookAhead, Check6, Custom);

/// Posture targets relative to the aircraft seat (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PostureTarget {
    /// Head pitch relative to the trunk, flexion positive (rad).
    pub head_pitch: f64,
    /// Head roll relative to the trunk, right ear down positive (rad).
    pub head_roll: f64,
    /// Head yaw relative to the trunk, left turn positive (rad).
    pub head_yaw: f64,
    /// Torso pitch relative to the seat (rad).
    pub torso_pitch: f64,
    /// Torso roll relative to the seat (rad).
    pub torso_roll: f64,
    /// Torso yaw relative to the seat (rad).
    pub torso_yaw: f64,
}

/// The trunk body of the HYOID model.
pub const TRUNK_BODY: &str = "spine";
/// The skull body of the HYOID model.
pub const SKULL_BODY: &str = "skull";
/// The helmet body added by [`assemble_pilot`].
pub const HELMET_BODY: &str = "helmet";
/// The weld joint of the helmet on the skull.
pub const HELMET_JOINT: &str = "helmet_weld";
/// The torso joint's rotations (about z, x, y of the seat frame, in this order).
pub const TORSO_COORDINATES: [&str; 3] = ["gndpitch", "gndroll", "gndyaw"];
/// Independent neck coordinates for head pitch (about z): skull–C2, then C2–T1.
pub const HEAD_PITCH_COORDINATES: [&str; 2] = ["pitch1", "pitch2"];
/// Independent neck coordinates for head roll (about x): skull–C2, then C2–T1.
pub const HEAD_ROLL_COORDINATES: [&str; 2] = ["roll1", "roll2"];
/// Independent neck coordinates for head yaw (about y): skull–C2, then C2–T1.
pub const HEAD_YAW_COORDINATES: [&str; 2] = ["yaw1", "yaw2"];

/// The HYOID model's largest axial rotation of the head on T1, one side (rad): the upper limits
/// of `yaw1` (0.663225 rad) and `yaw2` (0.471239 rad) added, 65.0° (docs/models.md §4.2).
pub const MODEL_AXIAL_ROTATION_LIMIT: f64 = 0.663_225_115_758 + 0.471_238_898_038;

/// Netto & Burnett's check-6 head axial rotation as a fraction of the axial-rotation range of
/// motion (1) (Netto & Burnett 2006, Aviat Space Environ Med, 6 Hawk pilots: check-6 is the
/// posture closest to end range, 86 % of axial-rotation ROM; docs/models.md §5). The model
/// cannot hold it: see [`CHECK6_HEAD_YAW`].
pub const NETTO_BURNETT_CHECK6_AXIAL_ROTATION_FRACTION: f64 = 0.86;

/// Check-6 head yaw relative to the trunk (rad): 40°, to the left, 62 % of the model's 65°
/// axial-rotation range. A reconstruction within what a fresh neck of this model holds: the
/// largest yaw in 5° steps that it holds at 1 G with head extension (`aviator-neck posture-map`
/// finds no yaw beyond 43° held even at 1 G, since the stretched antagonists' passive forces,
/// the suprahyoid muscles' first, exceed what the rotators supply; docs/postures.md). Netto &
/// Burnett's pilots reached 86 % of their range.
pub const CHECK6_HEAD_YAW: f64 = 40.0 * std::f64::consts::PI / 180.0;

/// Check-6 head extension relative to the trunk (rad): 25°, 35 % of the model's 72° extension
/// range. A reconstruction: Zhou et al. describe check-6 with the head tilted and its moment as
/// forward, from the helmet and head centre of gravity moving behind the shoulders, and Netto &
/// Burnett found large rotations in every plane; 25° is the largest extension in 5° steps that
/// the neck holds with [`CHECK6_HEAD_YAW`] at 5 G with a margin (7.6 G; 30° holds only to
/// 5.1 G), and it puts the centre of gravity above C7–T1 behind the joint.
pub const CHECK6_HEAD_EXTENSION: f64 = 25.0 * std::f64::consts::PI / 180.0;

/// Check-6 torso yaw relative to the seat (rad): 45°, to the left, a reconstruction. No measured
/// value was obtained (Zhou et al. only say the torso turns too; docs/models.md §4.2, §7); with
/// [`CHECK6_HEAD_YAW`] the head faces 85° from the seat's forward direction.
pub const CHECK6_TORSO_YAW: f64 = std::f64::consts::FRAC_PI_4;

/// Name prefixes (case-insensitive) of the HYOID model's suprahyoid muscles, both sides: the
/// digastric (posterior and anterior bellies), geniohyoid, mylohyoid (posterior and anterior)
/// and stylohyoid (lateral and medial), 14 muscles (docs/models.md §4.3).
pub const SUPRAHYOID_PREFIXES: [&str; 4] = ["digastric", "geniohyoid", "mylohyoid", "stylohyoid"];

/// Whether `muscle` is a suprahyoid muscle ([`SUPRAHYOID_PREFIXES`]).
pub fn is_suprahyoid(muscle: &str) -> bool {
    let lower = muscle.to_ascii_lowercase();
    SUPRAHYOID_PREFIXES.iter().any(|p| lower.starts_with(p))
}

/// One preset angle, its value and where the value comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleSource {
    /// Field of [`PostureTarget`].
    pub angle: &'static str,
    /// Value (rad) (signs as in [`PostureTarget`]).
    pub value: f64,
    /// Provenance of the value.
    pub source: &'static str,
}

const NEUTRAL: &str = "neutral: seated straight, looking ahead (Zhou et al., look-ahead posture)";
const NOT_GIVEN: &str = "0: Netto & Burnett 2006 report large rotations in the other planes too \
                         but the values were not obtained";
const TORSO_TILT: &str = "0: Zhou et al. say the torso is tilted but give no direction or angle; \
                          a forward lean would move the head's centre of gravity forward, \
                          against Zhou's forward check-6 moment, and the seat back stops a lean \
                          back (reconstruction, docs/postures.md)";

/// Each angle of a preset with its source. `Custom` has no angles of its own (all 0; the
/// simulator takes the posture inputs instead).
pub fn posture_sources(preset: PosturePreset) -> [AngleSource; 6] {
    let a = |angle, value, source| AngleSource {
        angle,
        value,
        source,
    };
    match preset {
        PosturePreset::LookAhead => [
            a("head_pitch", 0.0, NEUTRAL),
            a("head_roll", 0.0, NEUTRAL),
            a("head_yaw", 0.0, NEUTRAL),
            a("torso_pitch", 0.0, NEUTRAL),
            a("torso_roll", 0.0, NEUTRAL),
            a("torso_yaw", 0.0, NEUTRAL),
        ],
        PosturePreset::Check6 => [
            a(
                "head_pitch",
                -CHECK6_HEAD_EXTENSION,
                "-25° (extension), reconstruction: Zhou et al.: head tilted, the helmet and \
                 head centre of gravity behind the shoulders (forward moment); Netto & Burnett \
                 2006: large rotations in every plane; the largest 5° step a fresh neck holds \
                 at 5 G with a margin (docs/postures.md)",
            ),
            a("head_roll", 0.0, NOT_GIVEN),
            a(
                "head_yaw",
                CHECK6_HEAD_YAW,
                "40° to the left, reconstruction: 62 % of the model's 65° axial-rotation range \
                 (docs/models.md §4.2), the largest 5° step the model holds (Netto & Burnett \
                 2006 measured 86 % of ROM, which the model cannot hold even at 1 G; \
                 docs/postures.md)",
            ),
            a("torso_pitch", 0.0, TORSO_TILT),
            a("torso_roll", 0.0, TORSO_TILT),
            a(
                "torso_yaw",
                CHECK6_TORSO_YAW,
                "45° to the left, reconstruction: Zhou et al. turn the torso too, no measured \
                 value obtained (docs/models.md §7)",
            ),
        ],
        PosturePreset::Custom => {
            let c = "custom: taken from the posture inputs";
            [
                a("head_pitch", 0.0, c),
                a("head_roll", 0.0, c),
                a("head_yaw", 0.0, c),
                a("torso_pitch", 0.0, c),
                a("torso_roll", 0.0, c),
                a("torso_yaw", 0.0, c),
            ]
        }
    }
}

/// The posture targets of a preset (values of [`posture_sources`]).
pub fn posture_targets(preset: PosturePreset) -> PostureTarget {
    let v = posture_sources(preset).map(|s| s.value);
    PostureTarget {
        head_pitch: v[0],
        head_roll: v[1],
        head_yaw: v[2],
        torso_pitch: v[3],
        torso_roll: v[4],
        torso_yaw: v[5],
    }
}

/// Values for every coordinate of the pilot `model` that realise `target`, with the dependent
/// cervical coordinates set by the model's couplers (rad or m).
///
/// * Head angles are shared between the skull–C2 group (`…1`) and the C2–T1 group (`…2`) in
///   proportion to each group's range on the side the head turns to, so both reach their
///   limits together (a reconstruction; each group's coordinate is the small-angle sum of
///   its levels' rotations, docs/models.md §4.2). The couplers then spread each group over its
///   levels.
/// * Signs: the model's pitch is about z (right), positive = extension, so
///   `head_pitch`/`torso_pitch` (flexion, forward lean positive) enter negated; roll about x
///   (anterior) positive = right ear/shoulder down; yaw about y (up) positive = turn left.
/// * Torso angles go to the torso joint's rotations, relative to the (reclined) seat back.
/// * Values outside a coordinate's range are clamped to it; other coordinates keep their
///   defaults.
pub fn coordinate_targets(model: &Model, target: &PostureTarget) -> Result<Vec<f64>, PilotError> {
    let index = |name: &str| {
        model
            .coordinate_index(name)
            .ok_or_else(|| PilotError::Model(format!("the model has no coordinate \"{name}\"")))
    };
    let mut q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
    let clamp = |i: usize, v: f64| {
        let r = model.coordinates[i].range;
        v.clamp(r[0], r[1])
    };
    for (names, total) in [
        (HEAD_PITCH_COORDINATES, -target.head_pitch),
        (HEAD_ROLL_COORDINATES, target.head_roll),
        (HEAD_YAW_COORDINATES, target.head_yaw),
    ] {
        let (i1, i2) = (index(names[0])?, index(names[1])?);
        let side = |i: usize| {
            let r = model.coordinates[i].range;
            if total >= 0.0 { r[1] } else { -r[0] }.max(0.0)
        };
        let (l1, l2) = (side(i1), side(i2));
        let share = if l1 + l2 > 0.0 { l1 / (l1 + l2) } else { 0.5 };
        q[i1] = clamp(i1, total * share);
        q[i2] = clamp(i2, total * (1.0 - share));
    }
    for (name, value) in
        TORSO_COORDINATES
            .iter()
            .zip([-target.torso_pitch, target.torso_roll, target.torso_yaw])
    {
        let i = index(name)?;
        q[i] = clamp(i, value);
    }
    for c in &model.couplers {
        let Some(&independent) = c.independent.first() else {
            continue;
        };
        q[c.dependent] = c.function.value(q[independent]);
    }
    Ok(q)
}

/// Largest helmet mass (kg), above the heaviest helmet load of docs/models.md (4.09 kg, the
/// Wright State endurance experiments).
pub const HELMET_MASS_MAX: f64 = 5.0;
/// Allowed range of each component of the helmet's centre of mass in the skull frame (m).
pub const HELMET_COM_LIMIT: f64 = 0.3;
/// Largest principal moment of inertia of the helmet about its centre of mass (kg·m²).
pub const HELMET_INERTIA_MAX: f64 = 0.5;
/// Allowed seat back angle from vertical, reclined positive (rad).
pub const SEAT_BACK_ANGLE_RANGE: (f64, f64) = (-0.2, 1.2);

/// The HYOID neck as a seated pilot with a helmet (see the module documentation).
pub fn assemble_pilot(neck: &Model, params: &PilotSettings) -> Result<Model, PilotError> {
    neck.require_applied_forces()
        .map_err(|e| PilotError::Model(e.to_string()))?;
    let (seat_min, seat_max) = SEAT_BACK_ANGLE_RANGE;
    check_range(
        "seat_back_angle",
        params.seat_back_angle,
        seat_min,
        seat_max,
        "rad",
    )?;
    let helmet = &params.helmet;
    check_range("helmet.mass", helmet.mass, 0.0, HELMET_MASS_MAX, "kg")?;
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        let (c, l) = (helmet.com[k], HELMET_COM_LIMIT);
        check_range(&format!("helmet.com.{axis}"), c, -l, l, "m")?;
        let i = helmet.inertia[k];
        check_range(
            &format!("helmet.inertia.{axis}"),
            i,
            0.0,
            HELMET_INERTIA_MAX,
            "kg.m2",
        )?;
    }
    let helmet_inertia = Matrix3::from_diagonal(&helmet.inertia);
    if !anthropometry::is_physical_inertia(&helmet_inertia, 0.0) {
        return Err(PilotError::Model(format!(
            "helmet principal moments of inertia ({}, {}, {}) kg·m² violate the triangle \
             inequality (each must not exceed the sum of the other two)",
            helmet.inertia.x, helmet.inertia.y, helmet.inertia.z
        )));
    }
    let missing = |what: &str| PilotError::Model(format!("the neck model has no {what}"));
    if neck.body_index(HELMET_BODY).is_some() {
        return Err(PilotError::Model(format!(
            "the model already has a body \"{HELMET_BODY}\" (assemble the neck only once)"
        )));
    }
    let mut m = neck.clone();
    let trunk = m
        .body_index(TRUNK_BODY)
        .ok_or_else(|| missing("body \"spine\""))?;
    let skull = m
        .body_index(SKULL_BODY)
        .ok_or_else(|| missing("body \"skull\""))?;

    // Torso joint: the ground→trunk joint, reclined with the seat, rotations unlocked.
    let torso = m
        .parent_joint(trunk)
        .ok_or_else(|| missing("joint above the trunk"))?;
    if m.joints[torso].parent != 0 {
        return Err(PilotError::Model(
            "the trunk's joint does not attach it to the ground (seat)".into(),
        ));
    }
    let recline = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), params.seat_back_angle);
    let j = &mut m.joints[torso];
    j.x_parent_p = Isometry3::from_parts(Default::default(), recline) * j.x_parent_p;
    let JointKind::Custom {
        rotations,
        translations,
    } = &j.kind
    else {
        return Err(PilotError::Model(
            "the trunk's joint is not a CustomJoint with rotations".into(),
        ));
    };
    let rotation_coordinates: Vec<usize> = rotations
        .iter()
        .flat_map(|a| a.coordinates.iter().copied())
        .collect();
    let translation_coordinates: Vec<usize> = translations
        .iter()
        .flat_map(|a| a.coordinates.iter().copied())
        .collect();
    for name in TORSO_COORDINATES {
        let i = m
            .coordinate_index(name)
            .ok_or_else(|| missing(&format!("torso coordinate \"{name}\"")))?;
        if !rotation_coordinates.contains(&i) {
            return Err(PilotError::Model(format!(
                "\"{name}\" is not a rotation of the trunk's joint"
            )));
        }
        m.coordinates[i].locked = false;
    }
    for i in translation_coordinates {
        m.coordinates[i].locked = true;
    }

    // Trunk from de Leva (1996); its centre of mass below the C7–T1 joint.
    let t1 = m
        .joints
        .iter()
        .find(|j| j.parent == trunk && !matches!(j.kind, JointKind::Weld))
        .ok_or_else(|| missing("joint from the trunk to C7"))?
        .x_parent_p
        .translation
        .vector;
    let segment = anthropometry::trunk(REFERENCE_BODY_MASS);
    let below = anthropometry::TRUNK_COM_FRACTION * anthropometry::TRUNK_LENGTH;
    m.bodies[trunk].mass = segment.mass;
    m.bodies[trunk].inertia = segment.inertia;
    m.bodies[trunk].com = Vector3::new(0.0, t1.y - below, 0.0);
    // The shoulder girdle welded to the trunk is part of de Leva's trunk segment.
    for k in 0..m.joints.len() {
        let j = &m.joints[k];
        if j.parent == trunk && matches!(j.kind, JointKind::Weld) {
            let b = &mut m.bodies[j.child];
            b.mass = 0.0;
            b.inertia = Matrix3::zeros();
        }
    }

    // Cervical segments: inertia from their mass and joint-to-joint height.
    for b in 0..m.bodies.len() {
        if !m.bodies[b].name.starts_with("cerv") {
            continue;
        }
        let below = m
            .parent_joint(b)
            .ok_or_else(|| missing(&format!("joint below {}", m.bodies[b].name)))?;
        let above = m
            .joints
            .iter()
            .find(|j| j.parent == b && !matches!(j.kind, JointKind::Weld))
            .ok_or_else(|| missing(&format!("joint above {}", m.bodies[b].name)))?;
        let height = (above.x_parent_p.translation.vector
            - m.joints[below].x_child_b.translation.vector)
            .norm();
        m.bodies[b].inertia = anthropometry::cervical_segment(m.bodies[b].mass, height);
    }

    // Helmet welded to the skull; its frame is the skull's.
    let helmet_body = m.bodies.len();
    m.bodies.push(Body {
        name: HELMET_BODY.to_string(),
        mass: helmet.mass,
        com: helmet.com,
        inertia: helmet_inertia,
    });
    m.joints.push(super::Joint {
        name: HELMET_JOINT.to_string(),
        parent: skull,
        child: helmet_body,
        x_parent_p: Isometry3::identity(),
        x_child_b: Isometry3::identity(),
        coordinates: Vec::new(),
        kind: JointKind::Weld,
    });
    m.name = format!("{} pilot", neck.name);
    Ok(m)
}
