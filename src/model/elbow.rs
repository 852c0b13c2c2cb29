//! The seven-muscle elbow of Michaud et al. 2023 ("7M") from MoBL-ARMS 41 (Saul et al. 2015,
//! McFarland et al. 2019): the file's bodies, joints and couplers with only its seven elbow
//! muscles (TRIlong, TRImed, TRIlat, BIClong, BICshort, BRD, BRA), elbow flexion free and every
//! other coordinate locked at its default value.
//!
//! What is left out of the file, listed in the [`ReadReport`]: the other 43 muscles, the
//! Ligaments and CoordinateLimitForces, and the WrapTorus surfaces (only other muscles wrap over
//! them). The locked posture is the file's default pose; the paper's posture (shoulder as in its
//! Fig. 1, forearm in neutral pronation for the hammer curl) is still to be set (issue 11 item 2).

use super::Model;
use super::osim::{OsimError, ReadOptions, ReadReport, read_osim_file_with};
use super::packaged::PackagedModel;

/// The seven muscles, in the order of the paper's Table 1.
pub const ELBOW_MUSCLES: [&str; 7] = [
    "TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA", "BRD",
];

/// The free coordinate (rad, 0 extended to 2.269 flexed).
pub const ELBOW_FLEXION: &str = "elbow_flexion";

/// The 7M elbow from the packaged MoBL-ARMS 41, with what the reader left out.
pub fn mobl_elbow() -> Result<(Model, ReadReport), OsimError> {
    let options = ReadOptions {
        only_forces: Some(&ELBOW_MUSCLES),
        ..Default::default()
    };
    let (mut model, report) = read_osim_file_with(&PackagedModel::MoblArms41.osim(), &options)?;
    for c in &mut model.coordinates {
        c.locked = c.name != ELBOW_FLEXION;
    }
    Ok((model, report))
}
