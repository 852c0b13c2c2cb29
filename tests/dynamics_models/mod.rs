#![allow(dead_code)]
//! Small models built in code for the dynamics tests.

pub mod hyoid_csv;

use aviator_neck::model::{
    Body, Coordinate, CouplerConstraint, Function, Joint, JointKind, Model, MotionType, Muscle,
    MuscleKind, PathPoint, PathPointKind, TransformAxis,
};
use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};

pub const G: f64 = 9.80665;

/// Deterministic pseudo-random numbers (xorshift64*), so tests are reproducible.
pub struct Rng(u64);
impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
    pub fn vec(&mut self, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(lo, hi)).collect()
    }
}

pub fn iso(t: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(t[0], t[1], t[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

pub fn ground() -> Body {
    Body {
        name: "ground".into(),
        mass: 0.0,
        com: Vector3::zeros(),
        inertia: Matrix3::zeros(),
    }
}

pub fn body(name: &str, mass: f64, com: [f64; 3], inertia: [f64; 3]) -> Body {
    Body {
        name: name.into(),
        mass,
        com: Vector3::from(com),
        inertia: Matrix3::from_diagonal(&Vector3::from(inertia)),
    }
}

pub fn coordinate(name: &str, joint: usize) -> Coordinate {
    Coordinate {
        name: name.into(),
        joint,
        motion_type: MotionType::Rotational,
        default_value: 0.0,
        range: [-3.0, 3.0],
        clamped: false,
        locked: false,
    }
}

pub fn axis(a: [f64; 3], coordinate: Option<usize>, function: Function) -> TransformAxis {
    TransformAxis {
        axis: Unit::new_normalize(Vector3::from(a)),
        coordinates: coordinate.into_iter().collect(),
        function,
    }
}

pub fn zero_axis(a: [f64; 3]) -> TransformAxis {
    axis(a, None, Function::Constant(0.0))
}

/// A pin about z of P (OpenSim PinJoint as a CustomJoint).
pub fn pin(
    name: &str,
    parent: usize,
    child: usize,
    coord: usize,
    x_parent_p: Isometry3<f64>,
    x_child_b: Isometry3<f64>,
) -> Joint {
    Joint {
        name: name.into(),
        parent,
        child,
        x_parent_p,
        x_child_b,
        coordinates: vec![coord],
        kind: JointKind::Custom {
            rotations: [
                axis([0.0, 0.0, 1.0], Some(coord), Function::identity()),
                zero_axis([1.0, 0.0, 0.0]),
                zero_axis([0.0, 1.0, 0.0]),
            ],
            translations: [
                zero_axis([1.0, 0.0, 0.0]),
                zero_axis([0.0, 1.0, 0.0]),
                zero_axis([0.0, 0.0, 1.0]),
            ],
        },
    }
}

pub fn empty_model(name: &str) -> Model {
    Model {
        name: name.into(),
        bodies: vec![ground()],
        joints: vec![],
        coordinates: vec![],
        couplers: vec![],
        muscles: vec![],
        bushings: vec![],
        wrapping: Default::default(),
        unapplied_forces: Vec::new(),
        gravity: Vector3::new(0.0, -G, 0.0),
    }
}

/// A point-mass pendulum: mass `m` at distance `l` below a pin about z at the ground origin.
pub fn pendulum(m: f64, l: f64) -> Model {
    let mut model = empty_model("pendulum");
    model
        .bodies
        .push(body("bob", m, [0.0, -l, 0.0], [0.0, 0.0, 0.0]));
    model.coordinates.push(coordinate("theta", 0));
    model.joints.push(pin(
        "pin",
        0,
        1,
        0,
        Isometry3::identity(),
        Isometry3::identity(),
    ));
    model
}

pub fn muscle(name: &str, path: Vec<PathPoint>) -> Muscle {
    Muscle {
        name: name.into(),
        kind: MuscleKind::DeGrooteFregly2016,
        max_isometric_force: 100.0,
        optimal_fiber_length: 0.1,
        tendon_slack_length: 0.1,
        pennation_angle_at_optimal: 0.0,
        max_contraction_velocity: 10.0,
        activation_time_constant: 0.01,
        deactivation_time_constant: 0.04,
        minimum_activation: 0.01,
        path,
    }
}

pub fn point(name: &str, body: usize, loc: [f64; 3]) -> PathPoint {
    PathPoint {
        name: name.into(),
        body,
        location: Vector3::from(loc),
        kind: PathPointKind::Fixed,
    }
}

/// A three-body chain exercising every joint feature: a 3-rotation joint with non-unit and
/// nonlinear (spline) axis functions, a constant offset rotation, a coordinate-driven
/// translation, a two-rotation joint with offset frames, and a weld. Asymmetric inertias.
pub fn chain() -> Model {
    let mut model = empty_model("chain");
    model.gravity = Vector3::new(0.3, -G, 0.2);
    model.bodies.push(Body {
        name: "a".into(),
        mass: 1.3,
        com: Vector3::new(0.02, -0.15, 0.01),
        inertia: Matrix3::new(
            0.011, 0.001, 0.0005, 0.001, 0.006, 0.0007, 0.0005, 0.0007, 0.013,
        ),
    });
    model
        .bodies
        .push(body("b", 0.8, [0.01, 0.12, -0.02], [0.004, 0.003, 0.005]));
    model
        .bodies
        .push(body("c", 0.4, [0.05, 0.0, 0.03], [0.001, 0.002, 0.0015]));
    let spline = Function::SimmSpline {
        x: vec![-2.0, -0.5, 0.3, 1.0, 2.5],
        y: vec![-1.5, -0.4, 0.35, 0.8, 2.0],
    };
    for (i, n) in ["q0", "q1", "q2", "q3", "q4", "q5"].iter().enumerate() {
        let j = if i < 4 { 0 } else { 1 };
        model.coordinates.push(coordinate(n, j));
    }
    model.joints.push(Joint {
        name: "j0".into(),
        parent: 0,
        child: 1,
        x_parent_p: iso([0.05, 0.3, -0.02], [0.1, -0.2, 0.3]),
        x_child_b: iso([0.0, 0.04, 0.01], [-0.1, 0.05, 0.2]),
        coordinates: vec![0, 1, 2, 3],
        kind: JointKind::Custom {
            rotations: [
                axis(
                    [0.0, 0.0, 1.0],
                    Some(0),
                    Function::Linear {
                        slope: 0.7,
                        intercept: 0.1,
                    },
                ),
                axis([1.0, 0.2, 0.0], Some(1), spline.clone()),
                axis([0.0, 1.0, 0.3], Some(2), Function::identity()),
            ],
            translations: [
                axis(
                    [1.0, 0.0, 0.0],
                    Some(3),
                    Function::Linear {
                        slope: 0.05,
                        intercept: 0.0,
                    },
                ),
                axis([0.0, 1.0, 0.0], None, Function::Constant(0.02)),
                zero_axis([0.0, 0.0, 1.0]),
            ],
        },
    });
    model.joints.push(Joint {
        name: "j1".into(),
        parent: 1,
        child: 2,
        x_parent_p: iso([0.01, -0.3, 0.02], [0.0, 0.3, 0.0]),
        x_child_b: iso([0.02, 0.05, 0.0], [0.2, 0.0, -0.1]),
        coordinates: vec![4, 5],
        kind: JointKind::Custom {
            rotations: [
                axis([1.0, 0.0, 0.0], Some(4), Function::identity()),
                axis([0.0, 0.0, 1.0], None, Function::Constant(0.25)),
                axis(
                    [0.0, 1.0, 0.0],
                    Some(5),
                    Function::Multiplier {
                        scale: 1.5,
                        inner: Box::new(spline),
                    },
                ),
            ],
            translations: [
                zero_axis([1.0, 0.0, 0.0]),
                zero_axis([0.0, 1.0, 0.0]),
                zero_axis([0.0, 0.0, 1.0]),
            ],
        },
    });
    model.joints.push(Joint {
        name: "weld".into(),
        parent: 2,
        child: 3,
        x_parent_p: iso([0.0, -0.1, 0.05], [0.3, 0.1, 0.0]),
        x_child_b: iso([0.01, 0.0, 0.0], [0.0, 0.0, 0.4]),
        coordinates: vec![],
        kind: JointKind::Weld,
    });
    model
}

/// [`chain`] plus muscles with via points, a conditional point and a moving point.
pub fn chain_with_muscles() -> Model {
    let mut model = chain();
    model.muscles.push(muscle(
        "m_ground_c",
        vec![
            point("o", 0, [0.1, 0.2, 0.05]),
            point("v1", 1, [0.05, -0.1, 0.04]),
            point("v2", 2, [0.03, 0.02, 0.06]),
            point("i", 3, [0.02, -0.05, 0.0]),
        ],
    ));
    model.muscles.push(muscle(
        "m_conditional",
        vec![
            point("o", 0, [-0.1, 0.35, 0.0]),
            PathPoint {
                name: "cond".into(),
                body: 1,
                location: Vector3::new(-0.06, 0.0, 0.02),
                kind: PathPointKind::Conditional {
                    coordinate: 1,
                    range: [-0.5, 5.0],
                },
            },
            point("i", 2, [-0.03, -0.04, 0.01]),
        ],
    ));
    model.muscles.push(muscle(
        "m_moving",
        vec![
            point("o", 1, [0.04, 0.1, -0.03]),
            PathPoint {
                name: "mov".into(),
                body: 2,
                location: Vector3::new(0.0, 0.0, 0.0),
                kind: PathPointKind::Moving {
                    location: [
                        Function::SimmSpline {
                            x: vec![-2.0, 0.0, 1.0, 2.0],
                            y: vec![0.01, 0.03, 0.02, 0.05],
                        },
                        Function::Linear {
                            slope: 0.01,
                            intercept: -0.05,
                        },
                        Function::Constant(0.02),
                    ],
                    coordinates: [4, 0, 5],
                },
            },
        ],
    ));
    model
}

/// Two pins in a chain, the second driven by a linear coupler from the first (q1 = 0.5 q0 + 0.1),
/// plus a locked third pin.
pub fn coupled_chain() -> Model {
    let mut model = empty_model("coupled");
    model
        .bodies
        .push(body("a", 1.0, [0.0, -0.2, 0.0], [0.01, 0.01, 0.01]));
    model
        .bodies
        .push(body("b", 0.7, [0.02, -0.15, 0.0], [0.005, 0.004, 0.006]));
    model
        .bodies
        .push(body("c", 0.3, [0.0, -0.1, 0.02], [0.002, 0.002, 0.002]));
    model.coordinates.push(coordinate("q0", 0));
    model.coordinates.push(coordinate("q1", 1));
    let mut locked = coordinate("q2", 2);
    locked.locked = true;
    locked.default_value = 0.3;
    model.coordinates.push(locked);
    model.joints.push(pin(
        "p0",
        0,
        1,
        0,
        Isometry3::identity(),
        Isometry3::identity(),
    ));
    model.joints.push(pin(
        "p1",
        1,
        2,
        1,
        iso([0.0, -0.4, 0.0], [0.2, 0.0, 0.0]),
        Isometry3::identity(),
    ));
    model.joints.push(pin(
        "p2",
        2,
        3,
        2,
        iso([0.0, -0.3, 0.0], [0.0, 0.0, 0.0]),
        Isometry3::identity(),
    ));
    model.couplers.push(CouplerConstraint {
        name: "q1_from_q0".into(),
        independent: vec![0],
        dependent: 1,
        function: Function::SimmSpline {
            x: vec![-1.0, 1.0],
            y: vec![-0.4, 0.6],
        },
    });
    model
}
