//! The seven-muscle elbow of Michaud et al. 2023 ("7M") from MoBL-ARMS 41 (Saul et al. 2015,
//! McFarland et al. 2019): the file's bodies, joints and couplers with only its seven elbow
//! muscles (TRIlong, TRImed, TRIlat, BIClong, BICshort, BRD, BRA), elbow flexion free and every
//! other coordinate locked.
//!
//! What is left out of the file, listed in the [`ReadReport`]: the other 43 muscles, the
//! Ligaments and CoordinateLimitForces, and the WrapTorus surfaces (only other muscles wrap over
//! them). [`mobl_elbow`] locks the other coordinates at the file's default pose;
//! [`ArmPosture::apply`] sets a posture, such as the paper's ([`ArmPosture::MICHAUD_2023`]).

use super::Model;
use super::osim::{OsimError, ReadOptions, ReadReport, read_osim_file_with};
use super::packaged::PackagedModel;

/// The seven muscles, in the order of the paper's Table 1.
pub const ELBOW_MUSCLES: [&str; 7] = [
    "TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA", "BRD",
];

/// The free coordinate (rad, 0 extended to 2.269 flexed).
pub const ELBOW_FLEXION: &str = "elbow_flexion";

/// The locked coordinates of the arm that set where the elbow is and how the forearm is turned
/// (MoBL-ARMS 41 coordinate names; the shoulder girdle follows `shoulder_elv` through the file's
/// couplers, the thorax and wrist stay at the file's defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmPosture {
    /// Plane of elevation `elv_angle` (rad): 0 abduction in the frontal plane, π/2 forward
    /// flexion in the sagittal plane.
    pub elevation_plane: f64,
    /// Humerus elevation from the trunk `shoulder_elv` (rad): 0 hanging, π/2 horizontal.
    pub shoulder_elevation: f64,
    /// Humeral axial rotation `shoulder_rot` (rad).
    pub shoulder_rotation: f64,
    /// Forearm rotation `pro_sup` (rad): 0 neutral (thumb up in a hammer curl).
    pub pronation_supination: f64,
}

impl ArmPosture {
    /// The paper's posture (Michaud et al. 2023 §2.1, Fig. 1). Fig. 1 itself is not in the
    /// project's copy of the paper, so the values come from its text:
    ///
    /// * the subject sat "with his elbow secured to an armrest" (§2.1) and, in the hammer curl,
    ///   the forearm "got closer to the horizontal position (end of the elbow extension)" (§4):
    ///   a forearm horizontal at full extension needs a horizontal upper arm, so the humerus lies
    ///   forward on the armrest, elevated π/2 (`shoulder_elv`) in the sagittal plane
    ///   (`elv_angle` = π/2, also the file's default);
    /// * no humeral rotation (`shoulder_rot` = 0): the elbow then flexes in a vertical plane —
    ///   at 0, 50° and 90° of flexion the hand's centre of mass is 2.6°, 51.8° and 80.1° above
    ///   the elbow centre's horizontal (tests/elbow_posture.rs);
    /// * the hand "in a neutral pronation/supination position when holding the dumbbell"
    ///   (§2.1.2): `pro_sup` = 0, where the distal radius lies anterior to the forearm's
    ///   rotation axis (neither lateral, supinated, nor medial, pronated: the same test).
    pub const MICHAUD_2023: ArmPosture = ArmPosture {
        elevation_plane: std::f64::consts::FRAC_PI_2,
        shoulder_elevation: std::f64::consts::FRAC_PI_2,
        shoulder_rotation: 0.0,
        pronation_supination: 0.0,
    };
}

/// The 7M elbow from the packaged MoBL-ARMS 41, with what the reader left out; the other
/// coordinates locked at the file's default pose.
pub fn mobl_elbow() -> Result<(Model, ReadReport), OsimError> {
    mobl_elbow_from(&PackagedModel::MoblArms41.osim())
}

/// As [`mobl_elbow`], from the MoBL-ARMS 41 file at `path` (the ElbowFatigue FMU reads its
/// copy in `resources/`).
pub fn mobl_elbow_from(path: &std::path::Path) -> Result<(Model, ReadReport), OsimError> {
    let options = ReadOptions {
        only_forces: Some(&ELBOW_MUSCLES),
        ..Default::default()
    };
    let (mut model, report) = read_osim_file_with(path, &options)?;
    for c in &mut model.coordinates {
        c.locked = c.name != ELBOW_FLEXION;
    }
    Ok((model, report))
}

impl ArmPosture {
    /// Sets `model`'s default values (where its locked coordinates are held) to this posture:
    /// its four coordinates, then every coupler's dependent coordinate (the shoulder girdle's,
    /// `shoulder1_r2`, the wrist's) from its independent one, as OpenSim assembles a pose.
    /// Errors with the name of a coordinate the model lacks.
    pub fn apply(&self, model: &mut Model) -> Result<(), &'static str> {
        let set = [
            ("elv_angle", self.elevation_plane),
            ("shoulder_elv", self.shoulder_elevation),
            ("shoulder_rot", self.shoulder_rotation),
            ("pro_sup", self.pronation_supination),
        ];
        for (name, value) in set {
            let c = model
                .coordinates
                .iter_mut()
                .find(|c| c.name == name)
                .ok_or(name)?;
            c.default_value = value;
        }
        // A coupler may drive another's independent coordinate: one pass per coupler settles
        // any chain.
        for _ in 0..model.couplers.len() {
            for cc in &model.couplers {
                let x = model.coordinates[cc.independent[0]].default_value;
                model.coordinates[cc.dependent].default_value = cc.function.value(x);
            }
        }
        Ok(())
    }
}
