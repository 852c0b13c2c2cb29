//! The immutable musculoskeletal [`Model`]: bodies, joints, coordinates, couplers, muscles and
//! passive elements, built once (from an OpenSim file by [`osim`], then assembled into a pilot by
//! [`pilot`]) and passed as `&Model` everywhere.
//!
//! Frames follow OpenSim: x anterior, y superior, z right. Units are SI (m, kg, s, rad, N).
//! `x_a_b` is the pose of frame `b` expressed in frame `a` (so `p_a = x_a_b * p_b`).

pub mod anthropometry;
pub mod elbow;
pub mod function;
pub mod osim;
pub mod packaged;
pub mod pilot;

pub use function::Function;

use nalgebra::{Isometry3, Matrix3, Unit, Vector3};

/// Index of a body in [`Model::bodies`]; body 0 is always the ground (the aircraft seat frame).
pub type BodyIndex = usize;
/// Index of a coordinate in [`Model::coordinates`].
pub type CoordinateIndex = usize;

/// A whole musculoskeletal model.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Model name (the OpenSim `<Model name=...>`).
    pub name: String,
    /// Rigid bodies; `bodies[0]` is ground; every other body is the child of exactly one joint.
    pub bodies: Vec<Body>,
    /// Joints in topological order: a joint's parent body is ground or the child of an earlier joint.
    pub joints: Vec<Joint>,
    /// Generalized coordinates, owned by joints (see [`Joint::coordinates`]).
    pub coordinates: Vec<Coordinate>,
    /// Kinematic couplers: a dependent coordinate as a function of independent ones.
    pub couplers: Vec<CouplerConstraint>,
    /// Muscle-tendon actuators.
    pub muscles: Vec<Muscle>,
    /// Passive joint springs/dampers (OpenSim `BushingForce`).
    pub bushings: Vec<Bushing>,
    /// Wrapping surfaces and the muscle paths that wrap over them (empty for the neck).
    pub wrapping: Wrapping,
    /// Forces of the file that the step does not apply yet (MoBL-ARMS 41's `Ligament`s and
    /// `CoordinateLimitForce`s), read and checked but refused where a model is put to use
    /// ([`Model::require_applied_forces`]); empty for the neck.
    pub unapplied_forces: Vec<UnappliedForce>,
    /// Gravity in the ground frame (m/s²) (as in the file; the simulator replaces it by the
    /// aircraft's specific force).
    pub gravity: Vector3<f64>,
}

/// A rigid body.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Body name.
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the body frame (m).
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in body axes (kg·m²).
    pub inertia: Matrix3<f64>,
}

/// A joint between a parent and a child body.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// Joint name.
    pub name: String,
    /// Parent body.
    pub parent: BodyIndex,
    /// Child body.
    pub child: BodyIndex,
    /// Joint frame P on the parent, as a pose in the parent body frame.
    pub x_parent_p: Isometry3<f64>,
    /// Joint frame B on the child, as a pose in the child body frame.
    pub x_child_b: Isometry3<f64>,
    /// Coordinates this joint owns, in the file's order.
    pub coordinates: Vec<CoordinateIndex>,
    /// How P moves to B.
    pub kind: JointKind,
}

/// The motion a joint allows between its frames P and B.
// Joints are few and built once, so the unboxed Custom variant costs nothing that matters.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum JointKind {
    /// No relative motion (OpenSim `WeldJoint`).
    Weld,
    /// OpenSim `CustomJoint` `SpatialTransform` (also used for `PinJoint`, a rotation about z):
    /// three rotations applied in order, then three translations, each axis expressed in P and
    /// its amount a [`Function`] of the listed coordinates.
    ///
    /// Precisely (Simbody `MobilizedBody::FunctionBased`): the rotation of B in P is
    /// R = R(θ₁, a₁)·R(θ₂, a₂)·R(θ₃, a₃), so rotation k turns about its axis as fixed in the
    /// frame left by rotations 1..k−1 (successive, body-fixed); the origin of B in P is
    /// Σ sₖ·tₖ with the translation axes tₖ in P, unaffected by the rotations.
    Custom {
        /// rotation1, rotation2, rotation3.
        rotations: [TransformAxis; 3],
        /// translation1, translation2, translation3.
        translations: [TransformAxis; 3],
    },
}

/// One axis of a `SpatialTransform`.
#[derive(Debug, Clone, PartialEq)]
pub struct TransformAxis {
    /// Unit axis, in the joint's parent frame P.
    pub axis: Unit<Vector3<f64>>,
    /// Coordinates the function takes (empty for a constant axis).
    pub coordinates: Vec<CoordinateIndex>,
    /// Rotation (rad) or translation (m) as a function of the coordinates.
    pub function: Function,
}

/// Whether a coordinate is an angle or a length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionType {
    /// (rad)
    Rotational,
    /// (m)
    Translational,
    /// A coupled coordinate (OpenSim `Coupled`), unit of its driver.
    Coupled,
}

/// A generalized coordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct Coordinate {
    /// Coordinate name.
    pub name: String,
    /// Joint that owns it (index into [`Model::joints`]).
    pub joint: usize,
    /// Angle or length.
    pub motion_type: MotionType,
    /// Default value (rad or m).
    pub default_value: f64,
    /// Allowed range (rad or m).
    pub range: [f64; 2],
    /// Whether the range is enforced.
    pub clamped: bool,
    /// Held at its default value.
    pub locked: bool,
}

/// `CoordinateCouplerConstraint`: `q[dependent] = function(q[independent...])`.
#[derive(Debug, Clone, PartialEq)]
pub struct CouplerConstraint {
    /// Constraint name.
    pub name: String,
    /// Independent coordinates (OpenSim allows several; the neck uses one).
    pub independent: Vec<CoordinateIndex>,
    /// The coordinate that is driven.
    pub dependent: CoordinateIndex,
    /// The coupling function.
    pub function: Function,
}

/// Which OpenSim muscle class the parameters came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MuscleKind {
    /// `Millard2012EquilibriumMuscle`
    Millard2012Equilibrium,
    /// `Thelen2003Muscle`
    Thelen2003,
    /// `DeGrooteFregly2016Muscle`
    DeGrooteFregly2016,
}

/// A Hill-type muscle-tendon unit with its path.
#[derive(Debug, Clone, PartialEq)]
pub struct Muscle {
    /// Muscle name.
    pub name: String,
    /// OpenSim class of origin.
    pub kind: MuscleKind,
    /// Maximum isometric force F0 (N).
    pub max_isometric_force: f64,
    /// Optimal fibre length (m).
    pub optimal_fiber_length: f64,
    /// Tendon slack length (m).
    pub tendon_slack_length: f64,
    /// Pennation angle at optimal fibre length (rad).
    pub pennation_angle_at_optimal: f64,
    /// Maximum contraction velocity (optimal fibre lengths/s).
    pub max_contraction_velocity: f64,
    /// Activation time constant (s).
    pub activation_time_constant: f64,
    /// Deactivation time constant (s).
    pub deactivation_time_constant: f64,
    /// Lower bound on activation (1).
    pub minimum_activation: f64,
    /// Path points from origin to insertion.
    pub path: Vec<PathPoint>,
}

/// A point of a muscle path, fixed on a body.
#[derive(Debug, Clone, PartialEq)]
pub struct PathPoint {
    /// Point name.
    pub name: String,
    /// Body it is attached to.
    pub body: BodyIndex,
    /// Location in the body frame (m) (for a moving point, its value at the default pose).
    pub location: Vector3<f64>,
    /// Plain, conditional or moving.
    pub kind: PathPointKind,
}

/// The OpenSim path-point variants.
#[derive(Debug, Clone, PartialEq)]
pub enum PathPointKind {
    /// `PathPoint`
    Fixed,
    /// `ConditionalPathPoint`: part of the path only while the coordinate is inside the range.
    Conditional {
        /// Coordinate tested.
        coordinate: CoordinateIndex,
        /// Active range (rad or m).
        range: [f64; 2],
    },
    /// `MovingPathPoint`: each component of the location a function of one coordinate.
    Moving {
        /// x, y, z location (m) as functions of (coordinate x, coordinate y, coordinate z).
        location: [Function; 3],
        /// The coordinate each component depends on.
        coordinates: [CoordinateIndex; 3],
    },
}

/// The wrapping surfaces of a model and which muscle paths wrap over them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Wrapping {
    /// Every wrap object of the file (OpenSim `WrapObjectSet` entries), active or not.
    pub surfaces: Vec<WrapSurface>,
    /// Every `PathWrap`, grouped by muscle in muscle order, each muscle's in the order of its
    /// `PathWrapSet` (the order OpenSim wraps them in).
    pub path_wraps: Vec<PathWrap>,
}

impl Wrapping {
    /// Whether no path wraps.
    pub fn is_empty(&self) -> bool {
        self.path_wraps.is_empty()
    }

    /// The path wraps of muscle `m`, in their `PathWrapSet` order.
    pub fn of_muscle(&self, m: usize) -> impl Iterator<Item = &PathWrap> {
        self.path_wraps.iter().filter(move |w| w.muscle == m)
    }
}

/// A wrap object fixed to a body (OpenSim `WrapCylinder`, `WrapSphere`, `WrapEllipsoid`,
/// `WrapTorus`).
#[derive(Debug, Clone, PartialEq)]
pub struct WrapSurface {
    /// Wrap object name.
    pub name: String,
    /// Body it is fixed to.
    pub body: BodyIndex,
    /// Pose of the surface's own frame in the body frame (`translation`, body-fixed x-y-z
    /// `xyz_body_rotation`).
    pub x_body_surface: Isometry3<f64>,
    /// Shape and size.
    pub shape: WrapShape,
    /// The half-space the path must wrap in, if any (OpenSim `quadrant`).
    pub quadrant: Quadrant,
    /// Whether OpenSim considers it (`active`); an inactive surface is never wrapped over.
    pub active: bool,
}

/// The geometry of a wrap object, in its own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WrapShape {
    /// Circular cylinder along the frame's z axis, centred on the origin: radius and length (m).
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Length along z (m).
        length: f64,
    },
    /// Sphere about the origin (m).
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// Ellipsoid about the origin with semi-axes along x, y, z (m).
    Ellipsoid {
        /// Semi-axes (m).
        radii: Vector3<f64>,
    },
    /// Torus about the frame's z axis, centred on the origin: the circle of radius `outer` (m)
    /// in the xy plane swept by a tube of radius `inner` (m) (OpenSim `WrapTorus`).
    Torus {
        /// Tube radius (m).
        inner: f64,
        /// Radius of the tube's centre circle (m).
        outer: f64,
    },
}

/// OpenSim's `quadrant` of a wrap object: `all`, or one signed axis of the surface frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quadrant {
    /// 0, 1 or 2 for x, y, z (unused for `all`).
    pub axis: usize,
    /// +1 or −1 for the wrapped half, 0 for all quadrants.
    pub sign: i32,
}

impl Quadrant {
    /// Every side (`all`, OpenSim's default).
    pub const ALL: Quadrant = Quadrant { axis: 0, sign: 0 };
}

/// How the ellipsoid's wrapping plane is found (OpenSim `PathWrap::method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WrapMethod {
    /// `hybrid` (the default): Frans' axial technique blended with the fan technique.
    Hybrid,
    /// `midpoint`: the plane through the closest surface point to the chord's midpoint.
    Midpoint,
}

/// One entry of a muscle's `PathWrapSet`.
#[derive(Debug, Clone, PartialEq)]
pub struct PathWrap {
    /// Name of the `PathWrap`.
    pub name: String,
    /// The muscle whose path wraps.
    pub muscle: usize,
    /// Index into [`Wrapping::surfaces`].
    pub surface: usize,
    /// Ellipsoid plane method.
    pub method: WrapMethod,
    /// First and last path point (1-based, into the muscle's path) between which the path may
    /// wrap; a value below 1 means the first (or last) point (OpenSim `range`, default −1 −1).
    pub range: [i32; 2],
}

/// `BushingForce` between two bodies (the neck's passive intervertebral stiffness).
#[derive(Debug, Clone, PartialEq)]
pub struct Bushing {
    /// Force name.
    pub name: String,
    /// First body.
    pub body1: BodyIndex,
    /// Bushing frame on body 1, in body 1's frame.
    pub x_body1_frame: Isometry3<f64>,
    /// Second body.
    pub body2: BodyIndex,
    /// Bushing frame on body 2, in body 2's frame.
    pub x_body2_frame: Isometry3<f64>,
    /// Rotational stiffness about the frame's x, y, z (N·m/rad).
    pub rotational_stiffness: Vector3<f64>,
    /// Rotational damping (N·m·s/rad).
    pub rotational_damping: Vector3<f64>,
    /// Translational stiffness (N/m).
    pub translational_stiffness: Vector3<f64>,
    /// Translational damping (N·s/m).
    pub translational_damping: Vector3<f64>,
}

/// A force of the file that the step does not apply yet, as read.
#[derive(Debug, Clone, PartialEq)]
pub struct UnappliedForce {
    /// Force name.
    pub name: String,
    /// 1-based line of its element in the file.
    pub line: u32,
    /// What it is.
    pub kind: UnappliedForceKind,
}

/// The forces the reader reads but the step does not apply.
#[derive(Debug, Clone, PartialEq)]
pub enum UnappliedForceKind {
    /// OpenSim `CoordinateLimitForce`: a generalized force on one coordinate, stiff beyond its
    /// limits and damped, blended in over `transition`.
    CoordinateLimit {
        /// The coordinate.
        coordinate: CoordinateIndex,
        /// Stiffness above the upper limit, as OpenSim reads it: per degree for a rotational
        /// coordinate (N·m/°), per metre for a translational one (N/m).
        upper_stiffness: f64,
        /// Upper limit (° for a rotational coordinate, m for a translational one).
        upper_limit: f64,
        /// Stiffness below the lower limit (N·m/° or N/m).
        lower_stiffness: f64,
        /// Lower limit (° or m).
        lower_limit: f64,
        /// Damping (N·m·s/° or N·s/m).
        damping: f64,
        /// Width over which the stiffness is blended in beyond a limit (° or m).
        transition: f64,
    },
    /// OpenSim `Ligament`: a tension along a path, `pcsa_force · f(l / resting_length)`.
    Ligament {
        /// Path points, origin to insertion.
        path: Vec<PathPoint>,
        /// Its path wraps, in `PathWrapSet` order (`muscle` is the index of this force in
        /// [`Model::unapplied_forces`]).
        path_wraps: Vec<PathWrap>,
        /// Resting length (m).
        resting_length: f64,
        /// Force scale (N).
        pcsa_force: f64,
        /// Normalized force against normalized length (1).
        force_length_curve: Function,
    },
}

impl UnappliedForceKind {
    /// The OpenSim class name.
    pub fn class(&self) -> &'static str {
        match self {
            UnappliedForceKind::CoordinateLimit { .. } => "CoordinateLimitForce",
            UnappliedForceKind::Ligament { .. } => "Ligament",
        }
    }
}

/// A model put to use with forces the step would not apply.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "model '{model}': the step does not apply {} (first: {}), read from its file; select the \
     forces to use (osim::ReadOptions::only_forces) or remove these",
    summary.join(", "),
    first
)]
pub struct UnappliedForcesError {
    /// Model name.
    pub model: String,
    /// "N Ligament", "M CoordinateLimitForce".
    pub summary: Vec<String>,
    /// The first such force: its class, name and line.
    pub first: String,
}

impl Model {
    /// Refuses a model that carries forces the step does not apply
    /// ([`Model::unapplied_forces`]), naming them; every consumer that steps a model calls it.
    pub fn require_applied_forces(&self) -> Result<(), UnappliedForcesError> {
        let Some(first) = self.unapplied_forces.first() else {
            return Ok(());
        };
        let mut summary: Vec<String> = Vec::new();
        for class in ["Ligament", "CoordinateLimitForce"] {
            let n = self
                .unapplied_forces
                .iter()
                .filter(|f| f.kind.class() == class)
                .count();
            if n > 0 {
                summary.push(format!("{n} {class}"));
            }
        }
        Err(UnappliedForcesError {
            model: self.name.clone(),
            summary,
            first: format!(
                "{} \"{}\" at line {}",
                first.kind.class(),
                first.name,
                first.line
            ),
        })
    }

    /// Index of the body with this name.
    pub fn body_index(&self, name: &str) -> Option<BodyIndex> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Index of the coordinate with this name.
    pub fn coordinate_index(&self, name: &str) -> Option<CoordinateIndex> {
        self.coordinates.iter().position(|c| c.name == name)
    }

    /// Index of the muscle with this name.
    pub fn muscle_index(&self, name: &str) -> Option<usize> {
        self.muscles.iter().position(|m| m.name == name)
    }

    /// Index of the joint whose child is `body`.
    pub fn parent_joint(&self, body: BodyIndex) -> Option<usize> {
        self.joints.iter().position(|j| j.child == body)
    }
}
