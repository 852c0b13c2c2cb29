//! Posture presets: named values of locked coordinates, so that a config need not spell out a
//! published posture (the config's `posture` key; its `[locked]` values override them).

use crate::model::elbow::ArmPosture;

/// A named set of coordinate values (rad or m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PosturePreset {
    /// The config name.
    pub name: &'static str,
    /// What it is and where it comes from.
    pub citation: &'static str,
    /// (coordinate, value) pairs; a controlled coordinate among them is left to the host.
    pub values: &'static [(&'static str, f64)],
}

const M: ArmPosture = ArmPosture::MICHAUD_2023;

/// Every preset.
pub const POSTURE_PRESETS: &[PosturePreset] = &[PosturePreset {
    name: "michaud-2023",
    citation: "MoBL-ARMS 41 coordinates at the posture of Michaud et al. 2023 (upper arm \
               horizontal forward, no humeral rotation, forearm in neutral pronation), as \
               model::elbow::ArmPosture::MICHAUD_2023 derives it",
    values: &[
        ("elv_angle", M.elevation_plane),
        ("shoulder_elv", M.shoulder_elevation),
        ("shoulder_rot", M.shoulder_rotation),
        ("pro_sup", M.pronation_supination),
    ],
}];
