//! The HYOID 1.2 neck built from the CSV tables in `data/mortensen2018-hyoid-neck/csv`
//! (derived from the .osim file, MIT Use Agreement), independently of the OpenSim reader, for
//! tests and benchmarks. The CSV tables lack the functions of the two joints that own the
//! independent coordinates; their 2-point SimmSpline ordinates (at x = ±1.74533) are taken from
//! the .osim file (`auxt1jnt`, `aux2jnt` `SpatialTransform`s).
#![allow(dead_code)]

use std::path::PathBuf;

use aviator_neck::model::packaged::PackagedModel;

use aviator_neck::model::{
    Body, Bushing, Coordinate, CouplerConstraint, Function, Joint, JointKind, Model, MotionType,
    Muscle, MuscleKind, PathPoint, PathPointKind, TransformAxis,
};
use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};

/// `data/mortensen2018-hyoid-neck` in the repository.
pub fn data_dir() -> PathBuf {
    PackagedModel::HyoidNeck.dir()
}

/// The HYOID 1.2 neck as the OpenSim reader reads its .osim file (what the simulator and the FMU
/// use).
pub fn osim_model() -> Model {
    let path = PackagedModel::HyoidNeck.osim();
    aviator_neck::model::osim::read_osim_file(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn rows(name: &str) -> Vec<Vec<String>> {
    let path = data_dir().join("csv").join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect()
}

fn v3(s: &str) -> Vector3<f64> {
    let v: Vec<f64> = s.split_whitespace().map(|x| x.parse().unwrap()).collect();
    Vector3::new(v[0], v[1], v[2])
}

/// OpenSim frame offset: translation and body-fixed x-y-z orientation.
fn offset(t: &str, r: &str) -> Isometry3<f64> {
    let r = v3(r);
    let q = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), r[0])
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), r[1])
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), r[2]);
    let t = v3(t);
    Isometry3::from_parts(Translation3::new(t[0], t[1], t[2]), q)
}

fn body_name(path: &str) -> &str {
    path.rsplit('/').next().unwrap()
}

/// Own-axis spline ordinate at x = 1.74533 for the independent coordinates (from the .osim).
fn own_axis_y(coordinate: &str) -> Option<f64> {
    Some(match coordinate {
        "pitch2" => 0.172788,
        "roll2" => 0.136136,
        "yaw2" => 0.109956,
        "pitch1" => 0.774926,
        "roll1" => 0.872665,
        "yaw1" => 1.5516,
        _ => return None,
    })
}

pub fn hyoid_from_csv() -> Model {
    let mut model = Model {
        name: "HYOID_1.2_csv".into(),
        bodies: vec![Body {
            name: "ground".into(),
            mass: 0.0,
            com: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }],
        joints: vec![],
        coordinates: vec![],
        couplers: vec![],
        muscles: vec![],
        bushings: vec![],
        wrapping: Default::default(),
        unapplied_forces: Vec::new(),
        gravity: Vector3::new(0.0, -9.80665, 0.0),
    };
    for r in rows("hyoid12_bodies.csv") {
        let f: Vec<f64> = r[1..].iter().map(|x| x.parse().unwrap()).collect();
        let inertia = Matrix3::new(f[4], f[7], f[8], f[7], f[5], f[9], f[8], f[9], f[6]);
        model.bodies.push(Body {
            name: r[0].clone(),
            mass: f[0],
            com: Vector3::new(f[1], f[2], f[3]),
            inertia,
        });
    }
    let index = |m: &Model, name: &str| m.body_index(body_name(name)).unwrap_or(0);
    let joint_rows = rows("hyoid12_joints.csv");
    let mut names: Vec<String> = Vec::new();
    for r in &joint_rows {
        if !names.contains(&r[0]) {
            names.push(r[0].clone());
        }
    }
    for name in names {
        let jr: Vec<&Vec<String>> = joint_rows.iter().filter(|r| r[0] == name).collect();
        let r0 = jr[0];
        let j = model.joints.len();
        let parent = index(&model, &r0[2]);
        let child = index(&model, &r0[5]);
        let x_parent_p = offset(&r0[3], &r0[4]);
        let x_child_b = offset(&r0[6], &r0[7]);
        if r0[1] == "WeldJoint" {
            model.joints.push(Joint {
                name,
                parent,
                child,
                x_parent_p,
                x_child_b,
                coordinates: vec![],
                kind: JointKind::Weld,
            });
            continue;
        }
        let zero = |a: [f64; 3]| TransformAxis {
            axis: Unit::new_normalize(Vector3::from(a)),
            coordinates: vec![],
            function: Function::Constant(0.0),
        };
        let mut rotations = [
            zero([0.0, 0.0, 1.0]),
            zero([1.0, 0.0, 0.0]),
            zero([0.0, 1.0, 0.0]),
        ];
        let mut translations = [
            zero([1.0, 0.0, 0.0]),
            zero([0.0, 1.0, 0.0]),
            zero([0.0, 0.0, 1.0]),
        ];
        let mut coordinates = vec![];
        for r in &jr {
            let c = model.coordinates.len();
            let range = v3(&format!("{} 0", r[12]));
            let translational = r[8].starts_with("translation");
            model.coordinates.push(Coordinate {
                name: r[10].clone(),
                joint: j,
                motion_type: if translational {
                    MotionType::Translational
                } else {
                    MotionType::Rotational
                },
                default_value: r[11].parse().unwrap(),
                range: [range[0], range[1]],
                clamped: range[1] < 1000.0,
                locked: r[13] == "true",
            });
            coordinates.push(c);
            let function = match own_axis_y(&r[10]) {
                Some(y) => Function::SimmSpline {
                    x: vec![-1.74533, 1.74533],
                    y: vec![-y, y],
                },
                None => Function::identity(),
            };
            let axis = TransformAxis {
                axis: Unit::new_normalize(v3(&r[9])),
                coordinates: vec![c],
                function,
            };
            let k: usize = r[8][r[8].len() - 1..].parse::<usize>().unwrap() - 1;
            if translational {
                translations[k] = axis;
            } else {
                rotations[k] = axis;
            }
        }
        model.joints.push(Joint {
            name,
            parent,
            child,
            x_parent_p,
            x_child_b,
            coordinates,
            kind: JointKind::Custom {
                rotations,
                translations,
            },
        });
    }
    for r in rows("hyoid12_coordinate_couplers.csv") {
        let x: Vec<f64> = r[4]
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect();
        let y: Vec<f64> = r[5]
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect();
        model.couplers.push(CouplerConstraint {
            name: r[0].clone(),
            independent: vec![model.coordinate_index(&r[1]).unwrap()],
            dependent: model.coordinate_index(&r[2]).unwrap(),
            function: Function::SimmSpline { x, y },
        });
    }
    let point_rows = rows("hyoid12_muscle_path_points.csv");
    for r in rows("hyoid12_muscles.csv") {
        let f = |i: usize| r[i].parse::<f64>().unwrap();
        let mut pts: Vec<&Vec<String>> = point_rows.iter().filter(|p| p[0] == r[0]).collect();
        pts.sort_by_key(|p| p[1].parse::<usize>().unwrap());
        let path = pts
            .iter()
            .map(|p| PathPoint {
                name: p[2].clone(),
                body: model.body_index(&p[4]).unwrap(),
                location: Vector3::new(
                    p[5].parse().unwrap(),
                    p[6].parse().unwrap(),
                    p[7].parse().unwrap(),
                ),
                kind: PathPointKind::Fixed,
            })
            .collect();
        model.muscles.push(Muscle {
            name: r[0].clone(),
            kind: MuscleKind::Millard2012Equilibrium,
            max_isometric_force: f(2),
            optimal_fiber_length: f(3),
            tendon_slack_length: f(4),
            pennation_angle_at_optimal: f(5),
            max_contraction_velocity: 10.0,
            activation_time_constant: 0.01,
            deactivation_time_constant: 0.04,
            minimum_activation: 0.01,
            path,
        });
    }
    for r in rows("hyoid12_other_forces.csv") {
        if r[1] != "BushingForce" {
            continue;
        }
        let field = |key: &str| -> String {
            r[2].split(';')
                .map(str::trim)
                .find_map(|kv| kv.strip_prefix(&format!("{key}=")))
                .unwrap()
                .to_string()
        };
        model.bushings.push(Bushing {
            name: r[0].clone(),
            body1: index(&model, &field("socket_frame1")),
            x_body1_frame: Isometry3::identity(),
            body2: index(&model, &field("socket_frame2")),
            x_body2_frame: Isometry3::identity(),
            rotational_stiffness: v3(&field("rotational_stiffness")),
            rotational_damping: v3(&field("rotational_damping")),
            translational_stiffness: v3(&field("translational_stiffness")),
            translational_damping: v3(&field("translational_damping")),
        });
    }
    model
}

/// Replaces the placeholder vertebra inertias (docs/models.md §4.1) by a 3 cm-radius solid
/// sphere's, so that dynamics tests use physically valid bodies.
pub fn with_plausible_vertebra_inertia(mut model: Model) -> Model {
    for b in model
        .bodies
        .iter_mut()
        .filter(|b| b.name.starts_with("cerv"))
    {
        let i = 0.4 * b.mass * 0.03 * 0.03;
        b.inertia = Matrix3::from_diagonal_element(i);
    }
    model
}
