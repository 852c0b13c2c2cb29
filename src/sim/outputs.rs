//! The simulator's outputs, declared once. Each [`Output`] is one entry of [`Output::spec`]:
//! its extent (per cervical level, per muscle, per controlled coordinate, three angles, or one
//! value), unit, bounds, name and meaning. The values of a step live in one flat buffer
//! ([`Outputs::values`]) at the offsets of an [`OutputLayout`], as MuJoCo keeps its sensor data;
//! the FMI layer names each value from the spec and reads it at its offset, and a saved FMU state
//! copies the buffer. A new output is one variant here, one arm of [`Output::spec`], and the
//! stage that writes it.
//!
//! Two loads are reported at each cervical level, both on the upper vertebra from the lower
//! one, in the lower vertebra's axes (x anterior, y superior, z right), about the joint centre:
//! * the **net intersegmental load** (`level.*.net.*`, [`Output::LevelNetForce`]): the resultant force and moment that
//!   everything above the level needs from everything below it to move as it does under the
//!   load factor: inverse dynamics with no force element applied. It is what the muscles,
//!   the passive tissues and the bones together transmit, and what Zhou et al. plot as the
//!   joint moment requirement (its z component is the flexion–extension moment);
//! * the **joint reaction** (`level.*.reaction.*`, [`Output::LevelReactionForce`]): what the joint itself transmits once every
//!   muscle (as point forces along its path) and bushing is applied to the bodies, as
//!   OpenSim's JointReaction analysis: bone-on-bone load plus any reserve torque. Its
//!   compression is the disc load; its moment is small and changes sign along the spine,
//!   because the muscles carry the moment.

use std::ops::Range;

use nalgebra::Vector3;

use super::{CERVICAL_LEVELS, POSTURE_UNMET_ALLOWANCE, POSTURE_UNMET_FRACTION};
use crate::units::Unit;

/// Every output quantity, in the order of the FMU's variables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Output {
    /// Net intersegmental force at each level (N): what everything above the level needs from
    /// below it (inverse dynamics with no force element applied).
    LevelNetForce,
    /// Net intersegmental moment at each level (N·m); z positive is extension.
    LevelNetMoment,
    /// Joint reaction force at each level (N), every muscle and bushing applied (OpenSim's
    /// JointReaction); y positive is compression.
    LevelReactionForce,
    /// Joint reaction moment at each level (N·m).
    LevelReactionMoment,
    /// Tendon force of each muscle (N).
    MuscleForce,
    /// Activation of each muscle (1).
    MuscleActivation,
    /// Active fraction MA of each muscle's motor units (1).
    MuscleActive,
    /// Fatigued fraction MF of each muscle's motor units (1).
    MuscleFatigued,
    /// Unmet (reserve) torque per controlled coordinate of the coupled model (N·m).
    UnmetTorque,
    /// Whether the muscles alone hold the posture (1 true, 0 false in the buffer).
    PostureHeld,
    /// Head orientation relative to the seat: pitch, roll, yaw (rad).
    HeadOrientation,
    /// Head orientation minus its target, each angle wrapped to (−π, π] (rad).
    HeadOrientationError,
    /// Angle of the rotation from the head's target orientation to its actual one (rad).
    PostureError,
}

/// How many values an output has and what they are indexed by.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extent {
    /// x, y, z at each of the [`CERVICAL_LEVELS`], in the lower vertebra's frame (x anterior,
    /// y superior, z right), level by level.
    PerLevel,
    /// One per muscle of the model.
    PerMuscle,
    /// One per controlled coordinate.
    PerCoordinate,
    /// Pitch, roll and yaw.
    Angles,
    /// One value.
    Scalar,
}

impl Extent {
    /// Whether its values belong to elements of the model (levels, muscles, coordinates):
    /// the FMU lists consecutive outputs of such an extent element by element.
    pub fn is_per_element(self) -> bool {
        matches!(
            self,
            Extent::PerLevel | Extent::PerMuscle | Extent::PerCoordinate
        )
    }
}

/// What kind of value an output is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A Real with its unit and physical bounds, if any.
    Real {
        /// Unit.
        unit: Unit,
        /// Lower bound.
        min: Option<f64>,
        /// Upper bound.
        max: Option<f64>,
    },
    /// A Boolean, 1 or 0 in the buffer.
    Boolean,
}

/// The declaration of one output.
#[derive(Debug, Clone, Copy)]
pub struct OutputSpec {
    /// What it is indexed by.
    pub extent: Extent,
    /// Real (with unit and bounds) or Boolean.
    pub value: Value,
    /// First part of each value's FMU name (`level`, `muscle`, `head_orientation`).
    pub group: &'static str,
    /// Part of the name after the element's (`net.force` in `level.C4_C5.net.force.x`,
    /// `force` in `muscle.SCM_R.force`), if any.
    pub suffix: Option<&'static str>,
    /// The meaning of the value for an element (a level's, muscle's or coordinate's name; empty
    /// for the other extents) and a component (axis or angle, 0–2; 0 for the others), without
    /// the unit.
    pub describe: fn(element: &str, component: usize) -> String,
}

/// The names of the three components of a level's vector.
pub const AXES: [&str; 3] = ["x", "y", "z"];
/// The names of the three head angles.
pub const ANGLES: [&str; 3] = ["pitch", "roll", "yaw"];

const NET: &str = "what everything above the level needs from below it (inverse dynamics, no \
                   muscle, bushing or reserve applied; muscles, tissues and bone together \
                   transmit it)";
const REACTION: &str = "what the joint itself transmits once every muscle and bushing is applied \
                        (OpenSim JointReaction: bone-on-bone load plus any reserve torque)";

/// The meaning of one component of a force (`moment` false) or moment at a level.
fn level_text(what: &str, meaning: &str, moment: bool, level: &str, axis: usize) -> String {
    let lower = level.rsplit('_').next().unwrap_or(level);
    let a = AXES[axis];
    let frame = format!(
        "{a} axis of the lower vertebra's ({lower}) frame (x anterior, y superior, z right)"
    );
    if moment {
        let sign = [
            "; positive bends to the right",
            "; positive turns to the left",
            "; positive is extension",
        ][axis];
        format!(
            "{what} moment at {level} on the upper vertebra from the lower one, about the \
             {frame}, at the joint centre: {meaning}{sign}"
        )
    } else {
        let sign = if axis == 1 {
            "; positive is compression"
        } else {
            ""
        };
        format!(
            "{what} force at {level} on the upper vertebra from the lower one, {frame}: \
             {meaning}{sign}"
        )
    }
}

const fn real(unit: Unit, min: Option<f64>, max: Option<f64>) -> Value {
    Value::Real { unit, min, max }
}

impl Output {
    /// Every output, in the order of the FMU's variables and of the buffer.
    pub const ALL: [Output; 13] = [
        Output::LevelNetForce,
        Output::LevelNetMoment,
        Output::LevelReactionForce,
        Output::LevelReactionMoment,
        Output::MuscleForce,
        Output::MuscleActivation,
        Output::MuscleActive,
        Output::MuscleFatigued,
        Output::UnmetTorque,
        Output::PostureHeld,
        Output::HeadOrientation,
        Output::HeadOrientationError,
        Output::PostureError,
    ];

    /// Its declaration.
    pub fn spec(self) -> OutputSpec {
        use Extent::*;
        let unit_interval = real(Unit::One, Some(0.0), Some(1.0));
        let s = |extent, value, group, suffix, describe| OutputSpec {
            extent,
            value,
            group,
            suffix,
            describe,
        };
        match self {
            Output::LevelNetForce => s(
                PerLevel,
                real(Unit::Newton, None, None),
                "level",
                Some("net.force"),
                |l, a| level_text("Net intersegmental", NET, false, l, a),
            ),
            Output::LevelNetMoment => s(
                PerLevel,
                real(Unit::NewtonMetre, None, None),
                "level",
                Some("net.moment"),
                |l, a| level_text("Net intersegmental", NET, true, l, a),
            ),
            Output::LevelReactionForce => s(
                PerLevel,
                real(Unit::Newton, None, None),
                "level",
                Some("reaction.force"),
                |l, a| level_text("Joint reaction", REACTION, false, l, a),
            ),
            Output::LevelReactionMoment => s(
                PerLevel,
                real(Unit::NewtonMetre, None, None),
                "level",
                Some("reaction.moment"),
                |l, a| level_text("Joint reaction", REACTION, true, l, a),
            ),
            Output::MuscleForce => s(
                PerMuscle,
                real(Unit::Newton, Some(0.0), None),
                "muscle",
                Some("force"),
                |m, _| format!("Tendon force of muscle {m}"),
            ),
            Output::MuscleActivation => s(
                PerMuscle,
                unit_interval,
                "muscle",
                Some("activation"),
                |m, _| format!("Activation of muscle {m}"),
            ),
            Output::MuscleActive => s(
                PerMuscle,
                unit_interval,
                "muscle",
                Some("active"),
                |m, _| {
                    format!("Active fraction MA of the motor units of muscle {m} (fatigue model)")
                },
            ),
            Output::MuscleFatigued => s(
                PerMuscle,
                unit_interval,
                "muscle",
                Some("fatigued"),
                |m, _| {
                    format!("Fatigued fraction MF of the motor units of muscle {m} (fatigue model)")
                },
            ),
            Output::UnmetTorque => s(
                PerCoordinate,
                real(Unit::NewtonMetre, None, None),
                "unmet_torque",
                None,
                |c, _| {
                    format!(
                        "Torque about coordinate {c} that the muscles could not supply (carried \
                         by the reserve actuator)"
                    )
                },
            ),
            Output::PostureHeld => s(Scalar, Value::Boolean, "posture_held", None, |_, _| {
                format!(
                    "True while the muscles alone hold the posture: every unmet torque within {} \
                     % of the torque required there plus {} N.m",
                    POSTURE_UNMET_FRACTION * 100.0,
                    POSTURE_UNMET_ALLOWANCE
                )
            }),
            Output::HeadOrientation => s(
                Angles,
                real(Unit::Radian, None, None),
                "head_orientation",
                None,
                |_, k| {
                    format!(
                        "Head (skull) {} relative to the seat, about the model {} axis (rotation \
                         R = Rz Rx Ry)",
                        ANGLES[k],
                        ["z (right)", "x (anterior)", "y (superior)"][k]
                    )
                },
            ),
            Output::HeadOrientationError => s(
                Angles,
                real(Unit::Radian, None, None),
                "head_orientation_error",
                None,
                |_, k| {
                    format!(
                        "head_orientation.{} minus its value at the posture target, wrapped to \
                         (-pi, pi]; nonzero when the head leaves the posture (failure_mode 1)",
                        ANGLES[k]
                    )
                },
            ),
            Output::PostureError => s(
                Scalar,
                real(Unit::Radian, Some(0.0), None),
                "posture_error",
                None,
                |_, _| {
                    "Angle of the rotation from the head's target orientation to its actual one; \
                     0 while the posture is held exactly"
                        .to_string()
                },
            ),
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// Where each output's values sit in the buffer, for a model's muscles and coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputLayout {
    n_muscles: usize,
    n_coordinates: usize,
    start: [usize; Output::ALL.len() + 1],
}

impl OutputLayout {
    /// The layout for `n_muscles` muscles and `n_coordinates` controlled coordinates.
    pub fn new(n_muscles: usize, n_coordinates: usize) -> Self {
        let mut start = [0; Output::ALL.len() + 1];
        for (k, o) in Output::ALL.iter().enumerate() {
            let n = match o.spec().extent {
                Extent::PerLevel => 3 * CERVICAL_LEVELS.len(),
                Extent::PerMuscle => n_muscles,
                Extent::PerCoordinate => n_coordinates,
                Extent::Angles => 3,
                Extent::Scalar => 1,
            };
            start[k + 1] = start[k] + n;
        }
        OutputLayout {
            n_muscles,
            n_coordinates,
            start,
        }
    }

    /// Number of muscles.
    pub fn n_muscles(&self) -> usize {
        self.n_muscles
    }

    /// Number of controlled coordinates.
    pub fn n_coordinates(&self) -> usize {
        self.n_coordinates
    }

    /// Length of the buffer.
    pub fn len(&self) -> usize {
        self.start[Output::ALL.len()]
    }

    /// Whether the buffer is empty (never: the scalars are always there).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The buffer range of `output`.
    pub fn range(&self, output: Output) -> Range<usize> {
        let k = output.index();
        self.start[k]..self.start[k + 1]
    }

    /// The offset of an output's value for `element` (level, muscle or coordinate index; 0 for
    /// the angles and scalars) and `component` (axis or angle; 0 for one value per element).
    pub fn offset(&self, output: Output, element: usize, component: usize) -> usize {
        let width = match output.spec().extent {
            Extent::PerLevel | Extent::Angles => 3,
            _ => 1,
        };
        self.start[output.index()] + width * element + component
    }
}

/// The outputs of the last completed step, in one flat buffer.
#[derive(Debug, PartialEq)]
pub struct Outputs {
    values: Vec<f64>,
    layout: OutputLayout,
}

impl Clone for Outputs {
    fn clone(&self) -> Self {
        Outputs {
            values: self.values.clone(),
            layout: self.layout,
        }
    }

    /// A memcpy into the buffer already there (the FMU copies the outputs after every
    /// `fmi2DoStep`): no allocation when the layouts agree.
    fn clone_from(&mut self, source: &Self) {
        self.values.clone_from(&source.values);
        self.layout = source.layout;
    }
}

impl Outputs {
    /// Zero outputs of `layout`, the posture held.
    pub fn new(layout: OutputLayout) -> Self {
        let mut o = Outputs {
            values: vec![0.0; layout.len()],
            layout,
        };
        o.set_posture_held(true);
        o
    }

    /// The layout.
    pub fn layout(&self) -> &OutputLayout {
        &self.layout
    }

    /// Every value, at the layout's offsets.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Every value, to write.
    pub fn values_mut(&mut self) -> &mut [f64] {
        &mut self.values
    }

    /// The values of one output.
    pub fn get(&self, output: Output) -> &[f64] {
        &self.values[self.layout.range(output)]
    }

    /// The values of one output, to write.
    pub fn get_mut(&mut self, output: Output) -> &mut [f64] {
        let r = self.layout.range(output);
        &mut self.values[r]
    }

    /// The values of two different outputs, to write side by side.
    pub fn get_pair_mut(&mut self, first: Output, second: Output) -> (&mut [f64], &mut [f64]) {
        let (r1, r2) = (self.layout.range(first), self.layout.range(second));
        if r1.start <= r2.start {
            let (low, high) = self.values.split_at_mut(r2.start);
            (&mut low[r1], &mut high[..r2.len()])
        } else {
            let (low, high) = self.values.split_at_mut(r1.start);
            (&mut high[..r1.len()], &mut low[r2])
        }
    }

    /// The vector of a per-level output at `level`, or of an angles output (`element` 0).
    pub fn vector(&self, output: Output, element: usize) -> Vector3<f64> {
        let k = self.layout.offset(output, element, 0);
        Vector3::from_column_slice(&self.values[k..k + 3])
    }

    /// Writes the vector of a per-level output at `level`, or of an angles output (`element` 0).
    pub fn set_vector(&mut self, output: Output, element: usize, v: &Vector3<f64>) {
        let k = self.layout.offset(output, element, 0);
        self.values[k..k + 3].copy_from_slice(v.as_slice());
    }

    /// Joint reaction force at level `k` of [`CERVICAL_LEVELS`] (N).
    pub fn level_reaction_force(&self, k: usize) -> Vector3<f64> {
        self.vector(Output::LevelReactionForce, k)
    }

    /// Joint reaction moment at level `k` (N·m).
    pub fn level_reaction_moment(&self, k: usize) -> Vector3<f64> {
        self.vector(Output::LevelReactionMoment, k)
    }

    /// Net intersegmental force at level `k` (N).
    pub fn level_net_force(&self, k: usize) -> Vector3<f64> {
        self.vector(Output::LevelNetForce, k)
    }

    /// Net intersegmental moment at level `k` (N·m); z positive is extension.
    pub fn level_net_moment(&self, k: usize) -> Vector3<f64> {
        self.vector(Output::LevelNetMoment, k)
    }

    /// Muscle force per muscle (N).
    pub fn muscle_force(&self) -> &[f64] {
        self.get(Output::MuscleForce)
    }

    /// Muscle activation per muscle (1).
    pub fn muscle_activation(&self) -> &[f64] {
        self.get(Output::MuscleActivation)
    }

    /// Active fraction MA per muscle (1).
    pub fn muscle_active(&self) -> &[f64] {
        self.get(Output::MuscleActive)
    }

    /// Fatigued fraction MF per muscle (1).
    pub fn muscle_fatigued(&self) -> &[f64] {
        self.get(Output::MuscleFatigued)
    }

    /// Unmet (reserve) torque per controlled coordinate of the coupled model (N·m); with
    /// [`crate::dynamics::CouplingMode::AllIndependent`] the reserves on the individual
    /// rotations are mapped onto them as generalized forces (Cᵀ·τ of the model's couplers).
    pub fn unmet_torque(&self) -> &[f64] {
        self.get(Output::UnmetTorque)
    }

    /// Whether the muscles alone still hold the posture.
    pub fn posture_held(&self) -> bool {
        self.get(Output::PostureHeld)[0] != 0.0
    }

    /// Sets [`Outputs::posture_held`].
    pub fn set_posture_held(&mut self, held: bool) {
        self.get_mut(Output::PostureHeld)[0] = f64::from(u8::from(held));
    }

    /// Head orientation relative to the seat: pitch, roll, yaw (rad).
    pub fn head_orientation(&self) -> Vector3<f64> {
        self.vector(Output::HeadOrientation, 0)
    }

    /// Head orientation minus its target orientation, each angle wrapped to (−π, π] (rad).
    pub fn head_orientation_error(&self) -> Vector3<f64> {
        self.vector(Output::HeadOrientationError, 0)
    }

    /// Angle of the rotation from the target head orientation to the actual one (rad): 0 while
    /// the posture is held exactly.
    pub fn posture_error(&self) -> f64 {
        self.get(Output::PostureError)[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_layout_tiles_the_buffer_without_gaps_or_overlaps() {
        let l = OutputLayout::new(72, 6);
        let mut next = 0;
        for o in Output::ALL {
            let r = l.range(o);
            assert_eq!(r.start, next, "{o:?}");
            next = r.end;
        }
        assert_eq!(next, l.len());
        assert_eq!(l.len(), 4 * 24 + 4 * 72 + 6 + 1 + 3 + 3 + 1);
        assert_eq!(l.offset(Output::LevelNetMoment, 7, 2), 24 + 23);
        assert_eq!(l.offset(Output::MuscleActive, 5, 0), 96 + 2 * 72 + 5);
    }

    #[test]
    fn a_pair_of_outputs_is_their_own_ranges_in_either_order() {
        let mut o = Outputs::new(OutputLayout::new(3, 2));
        let nonzero = |o: &Outputs| o.values().iter().filter(|v| **v != 0.0).count();
        let before = nonzero(&o);
        let (a, f) = o.get_pair_mut(Output::MuscleActive, Output::MuscleFatigued);
        a.fill(1.0);
        f.fill(2.0);
        let (f, a) = o.get_pair_mut(Output::MuscleFatigued, Output::MuscleActive);
        assert_eq!((a.len(), f.len()), (3, 3));
        f[0] = 3.0;
        a[2] = 4.0;
        assert_eq!(o.get(Output::MuscleActive), [1.0, 1.0, 4.0]);
        assert_eq!(o.get(Output::MuscleFatigued), [3.0, 2.0, 2.0]);
        assert_eq!(nonzero(&o), before + 6, "nothing outside the two ranges");
    }

    #[test]
    fn accessors_read_what_was_written_at_the_offsets() {
        let mut o = Outputs::new(OutputLayout::new(3, 2));
        assert!(o.posture_held());
        o.set_vector(Output::LevelNetMoment, 4, &Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(o.level_net_moment(4), Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(o.level_net_moment(3), Vector3::zeros());
        let k = o.layout().offset(Output::LevelNetMoment, 4, 2);
        assert_eq!(o.values()[k], 3.0);
        o.get_mut(Output::MuscleFatigued)[2] = 0.25;
        assert_eq!(o.muscle_fatigued(), &[0.0, 0.0, 0.25]);
        o.set_posture_held(false);
        assert!(!o.posture_held());
        assert_eq!(o.values().iter().filter(|v| **v != 0.0).count(), 4);
    }
}
