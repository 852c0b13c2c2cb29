//! Bodies, joints, coordinates and coordinate couplers, and their assembly into a tree in
//! topological order (ground first).

use std::collections::HashMap;

use nalgebra::{Matrix3, Unit, Vector3};

use super::frames::{BodyFrame, Frames, component_path, join_path};
use super::functions::{is_function_tag, read_function, read_wrapped};
use super::xml::El;
use super::{Ctx, OsimError, reason, skip_groups, wrap_object_set};
use crate::model::{
    Body, Coordinate, CouplerConstraint, Function, Joint, JointKind, MotionType, TransformAxis,
};

/// A body as read, before ordering.
pub(super) struct RawBody<'a, 'i> {
    el: El<'a, 'i>,
    pub name: String,
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

/// The `<Ground>` element: frames, display and wrapping only.
pub(super) fn check_ground(el: El, ctx: &mut Ctx) -> Result<(), OsimError> {
    for c in el.children() {
        match c.tag() {
            "WrapObjectSet" => {
                let ground = match el.name() {
                    "" => "ground",
                    n => n,
                };
                wrap_object_set(c, ctx, Some(ground))?
            }
            "components" => check_frame_components(c)?,
            _ => ctx.display_or_unsupported(c, "<Ground>")?,
        }
    }
    Ok(())
}

fn check_frame_components(c: El) -> Result<(), OsimError> {
    match c.children().find(|o| o.tag() != "PhysicalOffsetFrame") {
        Some(o) => Err(o.unsupported("only <PhysicalOffsetFrame> components are supported")),
        None => Ok(()),
    }
}

/// The bodies of a `<BodySet>`, in file order.
pub(super) fn read_bodies<'a, 'i>(
    set: El<'a, 'i>,
    ctx: &mut Ctx,
) -> Result<Vec<RawBody<'a, 'i>>, OsimError> {
    let mut bodies: Vec<RawBody> = Vec::new();
    for c in set.children() {
        match c.tag() {
            "objects" => {
                for b in c.children() {
                    if b.tag() != "Body" {
                        return Err(b.unsupported("only <Body> is expected in <BodySet>"));
                    }
                    let body = read_body(b, ctx)?;
                    if bodies.iter().any(|o| o.name == body.name) {
                        return Err(b.invalid("a second body with this name"));
                    }
                    bodies.push(body);
                }
            }
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported("unknown element in <BodySet>")),
        }
    }
    Ok(bodies)
}

fn read_body<'a, 'i>(el: El<'a, 'i>, ctx: &mut Ctx) -> Result<RawBody<'a, 'i>, OsimError> {
    if el.name().is_empty() {
        return Err(el.invalid("a body needs a name"));
    }
    let mut mass = None;
    let mut com = Vector3::zeros();
    let mut inertia = Matrix3::zeros();
    for c in el.children() {
        match c.tag() {
            "mass" => {
                let m = c.f64()?;
                if m < 0.0 {
                    return Err(c.invalid("mass must not be negative"));
                }
                mass = Some(m);
            }
            "mass_center" => com = c.vec3()?,
            "inertia" => {
                let v = c.f64_n(6, "six numbers (Ixx Iyy Izz Ixy Ixz Iyz)")?;
                inertia = Matrix3::new(v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]);
            }
            "WrapObjectSet" => wrap_object_set(c, ctx, Some(el.name()))?,
            "components" => check_frame_components(c)?,
            _ => ctx.display_or_unsupported(c, "<Body>")?,
        }
    }
    let mass = mass.ok_or_else(|| OsimError::Missing {
        site: el.site(),
        missing: "mass".into(),
    })?;
    Ok(RawBody {
        el,
        name: el.name().to_string(),
        mass,
        com,
        inertia,
    })
}

/// A coordinate as read.
struct RawCoordinate<'a, 'i> {
    el: El<'a, 'i>,
    name: String,
    default_value: f64,
    range: [f64; 2],
    clamped: bool,
    locked: bool,
}

/// One `TransformAxis` as read: its axis, the joint-local coordinate it takes, its function.
struct RawAxis {
    axis: Unit<Vector3<f64>>,
    coordinate: Option<String>,
    function: Function,
}

enum RawKind {
    Weld,
    Spatial(Box<[RawAxis; 6]>),
}

/// A joint as read, with its frames located on their bodies.
pub(super) struct RawJoint<'a, 'i> {
    el: El<'a, 'i>,
    name: String,
    parent: BodyFrame,
    child: BodyFrame,
    coordinates: Vec<RawCoordinate<'a, 'i>>,
    kind: RawKind,
}

/// The joints of a `<JointSet>`, in file order.
pub(super) fn read_joints<'a, 'i>(
    set: El<'a, 'i>,
    frames: &Frames,
    ctx: &mut Ctx,
) -> Result<Vec<RawJoint<'a, 'i>>, OsimError> {
    let mut joints: Vec<RawJoint> = Vec::new();
    for c in set.children() {
        match c.tag() {
            "objects" => {
                for j in c.children() {
                    let joint = match j.tag() {
                        "CustomJoint" | "WeldJoint" | "PinJoint" => read_joint(j, frames, ctx)?,
                        _ => {
                            return Err(j.unsupported(
                                "this joint type is not supported (CustomJoint, WeldJoint and \
                                 PinJoint are)",
                            ));
                        }
                    };
                    if joints.iter().any(|o| o.name == joint.name) {
                        return Err(j.invalid("a second joint with this name"));
                    }
                    joints.push(joint);
                }
            }
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported("unknown element in <JointSet>")),
        }
    }
    Ok(joints)
}

fn read_joint<'a, 'i>(
    el: El<'a, 'i>,
    frames: &Frames,
    ctx: &mut Ctx,
) -> Result<RawJoint<'a, 'i>, OsimError> {
    if el.name().is_empty() {
        return Err(el.invalid("a joint needs a name"));
    }
    let (mut parent_socket, mut child_socket, mut transform) = (None, None, None);
    let mut coordinates: Vec<RawCoordinate> = Vec::new();
    for c in el.children() {
        match c.tag() {
            "socket_parent_frame" => parent_socket = Some(c),
            "socket_child_frame" => child_socket = Some(c),
            "coordinates" => {
                for k in c.children() {
                    if k.tag() != "Coordinate" {
                        return Err(k.unsupported("only <Coordinate> is expected in <coordinates>"));
                    }
                    let coord = read_coordinate(k, ctx)?;
                    if coordinates.iter().any(|o| o.name == coord.name) {
                        return Err(k.invalid("a second coordinate with this name in the joint"));
                    }
                    coordinates.push(coord);
                }
            }
            // Checked and indexed by `Frames::scan`.
            "frames" => {
                if let Some(o) = c.children().find(|o| o.tag() != "PhysicalOffsetFrame") {
                    return Err(o.unsupported("only <PhysicalOffsetFrame> is expected in <frames>"));
                }
            }
            "SpatialTransform" if el.tag() == "CustomJoint" => transform = Some(c),
            "reverse" => {
                if c.bool()? {
                    return Err(c.unsupported("reversed joints are not supported"));
                }
            }
            _ => ctx.display_or_unsupported(c, &format!("<{}>", el.tag()))?,
        }
    }
    let missing = |what: &str| OsimError::Missing {
        site: el.site(),
        missing: what.into(),
    };
    let parent = frames.resolve(
        parent_socket.ok_or_else(|| missing("socket_parent_frame"))?,
        el,
    )?;
    let child = frames.resolve(
        child_socket.ok_or_else(|| missing("socket_child_frame"))?,
        el,
    )?;
    let kind = match el.tag() {
        "WeldJoint" => {
            if let Some(c) = coordinates.first() {
                return Err(c.el.invalid("a WeldJoint has no coordinates"));
            }
            RawKind::Weld
        }
        "PinJoint" => {
            if coordinates.len() != 1 {
                return Err(el.invalid(format!(
                    "a PinJoint has exactly one coordinate (found {})",
                    coordinates.len()
                )));
            }
            RawKind::Spatial(Box::new(pin_axes(&coordinates[0].name)))
        }
        _ => {
            let axes = match transform {
                Some(t) => read_spatial_transform(t)?,
                None => default_axes(),
            };
            RawKind::Spatial(Box::new(axes))
        }
    };
    if let RawKind::Spatial(axes) = &kind {
        for coord in &coordinates {
            if !axes
                .iter()
                .any(|a| a.coordinate.as_deref() == Some(&coord.name))
            {
                return Err(coord
                    .el
                    .invalid("no TransformAxis of the joint uses this coordinate"));
            }
        }
        for a in axes.iter() {
            if let Some(name) = &a.coordinate
                && !coordinates.iter().any(|c| &c.name == name)
            {
                return Err(el.invalid(format!(
                    "a TransformAxis uses coordinate \"{name}\", which the joint does not \
                     declare in <coordinates>"
                )));
            }
        }
    }
    Ok(RawJoint {
        el,
        name: el.name().to_string(),
        parent,
        child,
        coordinates,
        kind,
    })
}

fn read_coordinate<'a, 'i>(
    el: El<'a, 'i>,
    ctx: &mut Ctx,
) -> Result<RawCoordinate<'a, 'i>, OsimError> {
    if el.name().is_empty() {
        return Err(el.invalid("a coordinate needs a name"));
    }
    // OpenSim's defaults (Coordinate::constructProperties).
    let mut coord = RawCoordinate {
        el,
        name: el.name().to_string(),
        default_value: 0.0,
        range: [-10.0, 10.0],
        clamped: false,
        locked: false,
    };
    let mut prescribed_function = None;
    for c in el.children() {
        match c.tag() {
            "default_value" => coord.default_value = c.f64()?,
            "default_speed_value" => {
                if c.f64()? != 0.0 {
                    ctx.skip(c, reason::INITIAL_SPEED);
                }
            }
            "range" => {
                let r = c.f64_n(2, "two numbers (min max)")?;
                if r[0] > r[1] {
                    return Err(c.invalid("range minimum exceeds its maximum"));
                }
                coord.range = [r[0], r[1]];
            }
            "clamped" => coord.clamped = c.bool()?,
            "locked" => coord.locked = c.bool()?,
            "prescribed" => {
                if c.bool()? {
                    return Err(c.unsupported("prescribed coordinates are not supported"));
                }
            }
            "prescribed_function" => prescribed_function = Some(c),
            "is_free_to_satisfy_constraints" => ctx.skip(c, reason::UNUSED_FLAG),
            _ => ctx.display_or_unsupported(c, "<Coordinate>")?,
        }
    }
    // A prescribed function does nothing unless `prescribed` is true (rejected above).
    if let Some(p) = prescribed_function
        && p.children().next().is_some()
    {
        ctx.skip(p, reason::UNUSED_FLAG);
    }
    Ok(coord)
}

const AXIS_NAMES: [&str; 6] = [
    "rotation1",
    "rotation2",
    "rotation3",
    "translation1",
    "translation2",
    "translation3",
];

/// OpenSim's default `SpatialTransform`: x, y, z rotations and translations, all constant 0.
fn default_axes() -> [RawAxis; 6] {
    let unit = [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()];
    std::array::from_fn(|k| RawAxis {
        axis: unit[k % 3],
        coordinate: None,
        function: Function::Constant(0.0),
    })
}

/// A `PinJoint`: one rotation about the common z axis of its frames.
fn pin_axes(coordinate: &str) -> [RawAxis; 6] {
    let mut axes = default_axes();
    // Independent rotation axes z, x, y; only the first moves.
    axes[0].axis = Vector3::z_axis();
    axes[0].coordinate = Some(coordinate.to_string());
    axes[0].function = Function::identity();
    axes[1].axis = Vector3::x_axis();
    axes[2].axis = Vector3::y_axis();
    axes
}

fn read_spatial_transform(el: El) -> Result<[RawAxis; 6], OsimError> {
    let mut axes = default_axes();
    let mut seen = [false; 6];
    for c in el.children() {
        if c.tag() != "TransformAxis" {
            return Err(c.unsupported("only <TransformAxis> is expected in <SpatialTransform>"));
        }
        let Some(k) = AXIS_NAMES.iter().position(|n| *n == c.name()) else {
            return Err(c.invalid("a TransformAxis is named rotation1..3 or translation1..3"));
        };
        if seen[k] {
            return Err(c.invalid("a second TransformAxis with this name"));
        }
        seen[k] = true;
        axes[k] = read_transform_axis(c)?;
    }
    // Simbody needs independent rotation axes and independent translation axes
    // (OpenSim's CustomJoint checks this with the same tolerance).
    for start in [0, 3] {
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            if axes[start + i].axis.cross(&axes[start + j].axis).norm() < 1e-5 {
                return Err(el.invalid(format!(
                    "{} and {} have collinear axes",
                    AXIS_NAMES[start + i],
                    AXIS_NAMES[start + j]
                )));
            }
        }
    }
    Ok(axes)
}

fn read_transform_axis(el: El) -> Result<RawAxis, OsimError> {
    let (mut coordinates, mut axis, mut function) = (Vec::new(), None, None);
    for c in el.children() {
        match c.tag() {
            "coordinates" => {
                coordinates = c.text().split_whitespace().map(str::to_string).collect();
            }
            "axis" => {
                let v = c.vec3()?;
                axis = Some(
                    Unit::try_new(v, 1e-12).ok_or_else(|| c.invalid("the axis has zero length"))?,
                );
            }
            "function" => function = Some(read_wrapped(c)?),
            tag if is_function_tag(tag) => function = Some(read_function(c)?),
            _ => return Err(c.unsupported("unknown element in <TransformAxis>")),
        }
    }
    let axis = axis.ok_or_else(|| OsimError::Missing {
        site: el.site(),
        missing: "axis".into(),
    })?;
    if coordinates.len() > 1 {
        return Err(el.unsupported("a TransformAxis driven by several coordinates"));
    }
    let coordinate = coordinates.pop();
    // OpenSim's defaults (SpatialTransform::connectToJoint).
    let function = function.unwrap_or(if coordinate.is_some() {
        Function::identity()
    } else {
        Function::Constant(0.0)
    });
    Ok(RawAxis {
        axis,
        coordinate,
        function,
    })
}

/// Bodies, joints and coordinates in topological order, with name lookups.
pub(super) struct Tree {
    pub bodies: Vec<Body>,
    pub joints: Vec<Joint>,
    pub coordinates: Vec<Coordinate>,
    body_index: HashMap<String, usize>,
    coordinate_index: HashMap<String, usize>,
    coordinate_paths: HashMap<String, usize>,
}

impl Tree {
    /// Index of a body (or the ground) by name.
    pub fn body(&self, name: &str) -> Option<usize> {
        self.body_index.get(name).copied()
    }

    /// Index of the coordinate a socket names, by path relative to `owner` or by bare name.
    pub fn resolve_coordinate(&self, socket: El, owner: El) -> Result<usize, OsimError> {
        let text = socket.text();
        let found = if text.contains('/') {
            join_path(&component_path(owner), &text).and_then(|p| self.coordinate_paths.get(&p))
        } else {
            self.coordinate_index.get(&text)
        };
        found.copied().ok_or_else(|| OsimError::UnresolvedSocket {
            site: socket.site(),
            path: text,
            target: "coordinate",
        })
    }

    /// Index of a coordinate by name, or an error at `el`.
    fn coordinate_named(&self, name: &str, el: El) -> Result<usize, OsimError> {
        self.coordinate_index
            .get(name)
            .copied()
            .ok_or_else(|| OsimError::UnresolvedSocket {
                site: el.site(),
                path: name.to_string(),
                target: "coordinate",
            })
    }
}

/// Orders joints so that each parent precedes its child (stable: file order where possible),
/// numbers the bodies after the ground in that order, and the coordinates joint by joint.
pub(super) fn assemble(
    ground_name: &str,
    raw_bodies: Vec<RawBody>,
    raw_joints: Vec<RawJoint>,
) -> Result<Tree, OsimError> {
    // Structural checks first, so each message names the offending element.
    let mut child_joint: HashMap<&str, &str> = HashMap::new();
    for j in &raw_joints {
        let child = j.child.0.as_str();
        if child == ground_name {
            return Err(j.el.unsupported(
                "a joint whose child is the ground (a reversed joint) is not supported",
            ));
        }
        if child == j.parent.0 {
            return Err(j
                .el
                .invalid("the joint's parent and child are the same body"));
        }
        if let Some(other) = child_joint.insert(child, &j.name) {
            return Err(j.el.invalid(format!(
                "body \"{child}\" is already the child of joint \"{other}\"; closed kinematic \
                 loops are not supported"
            )));
        }
    }
    for b in &raw_bodies {
        if b.name == ground_name {
            return Err(b.el.invalid("a body with the ground's name"));
        }
        if !child_joint.contains_key(b.name.as_str()) {
            return Err(b.el.invalid(
                "no joint connects this body to the model (OpenSim would add a free joint, \
                 which this reader does not): add a joint",
            ));
        }
    }
    let mut body_index: HashMap<String, usize> = HashMap::new();
    body_index.insert(ground_name.to_string(), 0);
    let mut order: Vec<usize> = Vec::new();
    let mut placed = vec![false; raw_joints.len()];
    loop {
        let mut progress = false;
        for (k, j) in raw_joints.iter().enumerate() {
            if !placed[k] && body_index.contains_key(&j.parent.0) {
                placed[k] = true;
                body_index.insert(j.child.0.clone(), order.len() + 1);
                order.push(k);
                progress = true;
            }
        }
        if !progress {
            break;
        }
    }
    if let Some(k) = placed.iter().position(|p| !p) {
        let j = &raw_joints[k];
        return Err(j.el.invalid(format!(
            "its parent body \"{}\" is not connected to the ground through joints (a loop or a \
             missing joint)",
            j.parent.0
        )));
    }
    let mut raw_bodies: HashMap<String, RawBody> = raw_bodies
        .into_iter()
        .map(|b| (b.name.clone(), b))
        .collect();
    let mut bodies = vec![Body {
        name: ground_name.to_string(),
        mass: 0.0,
        com: Vector3::zeros(),
        inertia: Matrix3::zeros(),
    }];
    let mut joints = Vec::with_capacity(order.len());
    let mut coordinates: Vec<Coordinate> = Vec::new();
    let mut coordinate_index = HashMap::new();
    let mut coordinate_paths = HashMap::new();
    let mut raw_joints: Vec<Option<RawJoint>> = raw_joints.into_iter().map(Some).collect();
    for (joint_number, &k) in order.iter().enumerate() {
        let j = raw_joints[k].take().expect("each joint is placed once");
        let Some(b) = raw_bodies.remove(&j.child.0) else {
            // `Frames` only resolves to bodies it knows, so this is a frame on the ground.
            return Err(j.el.invalid("the child frame is not on a body"));
        };
        bodies.push(Body {
            name: b.name,
            mass: b.mass,
            com: b.com,
            inertia: b.inertia,
        });
        let first = coordinates.len();
        for c in &j.coordinates {
            let index = coordinates.len();
            if coordinate_index.insert(c.name.clone(), index).is_some() {
                return Err(c
                    .el
                    .invalid("a second coordinate with this name in the model"));
            }
            coordinate_paths.insert(format!("/jointset/{}/{}", j.name, c.name), index);
            coordinates.push(Coordinate {
                name: c.name.clone(),
                joint: joint_number,
                motion_type: motion_type(&j.kind, &c.name),
                default_value: c.default_value,
                range: c.range,
                clamped: c.clamped,
                locked: c.locked,
            });
        }
        let local = |name: &Option<String>| -> Vec<usize> {
            name.iter()
                .map(|n| first + j.coordinates.iter().position(|c| &c.name == n).unwrap_or(0))
                .collect()
        };
        let kind = match &j.kind {
            RawKind::Weld => JointKind::Weld,
            RawKind::Spatial(axes) => {
                let make = |a: &RawAxis| TransformAxis {
                    axis: a.axis,
                    coordinates: local(&a.coordinate),
                    function: a.function.clone(),
                };
                JointKind::Custom {
                    rotations: [make(&axes[0]), make(&axes[1]), make(&axes[2])],
                    translations: [make(&axes[3]), make(&axes[4]), make(&axes[5])],
                }
            }
        };
        joints.push(Joint {
            name: j.name.clone(),
            parent: body_index[&j.parent.0],
            child: body_index[&j.child.0],
            x_parent_p: j.parent.1,
            x_child_b: j.child.1,
            coordinates: (first..coordinates.len()).collect(),
            kind,
        });
    }
    Ok(Tree {
        bodies,
        joints,
        coordinates,
        body_index,
        coordinate_index,
        coordinate_paths,
    })
}

fn motion_type(kind: &RawKind, coordinate: &str) -> MotionType {
    let RawKind::Spatial(axes) = kind else {
        return MotionType::Rotational;
    };
    let uses = |range: std::ops::Range<usize>| {
        axes[range]
            .iter()
            .any(|a| a.coordinate.as_deref() == Some(coordinate))
    };
    match (uses(0..3), uses(3..6)) {
        (true, false) => MotionType::Rotational,
        (false, true) => MotionType::Translational,
        _ => MotionType::Coupled,
    }
}

/// The `CoordinateCouplerConstraint`s of a `<ConstraintSet>`.
pub(super) fn read_constraints(
    set: El,
    tree: &Tree,
    ctx: &mut Ctx,
) -> Result<Vec<CouplerConstraint>, OsimError> {
    let mut out = Vec::new();
    for c in set.children() {
        match c.tag() {
            "objects" => {
                for k in c.children() {
                    if k.tag() != "CoordinateCouplerConstraint" {
                        return Err(k.unsupported(
                            "this constraint type is not supported (CoordinateCouplerConstraint is)",
                        ));
                    }
                    if let Some(coupler) = read_coupler(k, tree, ctx)? {
                        out.push(coupler);
                    }
                }
            }
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported("unknown element in <ConstraintSet>")),
        }
    }
    Ok(out)
}

fn read_coupler(
    el: El,
    tree: &Tree,
    ctx: &mut Ctx,
) -> Result<Option<CouplerConstraint>, OsimError> {
    let (mut enforced, mut scale) = (true, 1.0);
    let (mut function, mut independent, mut dependent) = (None, None, None);
    for c in el.children() {
        match c.tag() {
            "isEnforced" => enforced = c.bool()?,
            "coupled_coordinates_function" => function = Some(read_wrapped(c)?),
            "independent_coordinate_names" => independent = Some(c),
            "dependent_coordinate_name" => dependent = Some(c),
            "scale_factor" => scale = c.f64()?,
            _ => ctx.display_or_unsupported(c, "<CoordinateCouplerConstraint>")?,
        }
    }
    if !enforced {
        ctx.skip(el, reason::NOT_ENFORCED);
        return Ok(None);
    }
    let missing = |what: &str| OsimError::Missing {
        site: el.site(),
        missing: what.into(),
    };
    let function = function.ok_or_else(|| missing("coupled_coordinates_function"))?;
    let independent_el = independent.ok_or_else(|| missing("independent_coordinate_names"))?;
    let dependent_el = dependent.ok_or_else(|| missing("dependent_coordinate_name"))?;
    let names: Vec<String> = independent_el
        .text()
        .split_whitespace()
        .map(str::to_string)
        .collect();
    if names.len() != 1 {
        return Err(independent_el.unsupported(format!(
            "couplers with exactly one independent coordinate are supported (found {})",
            names.len()
        )));
    }
    let independent = vec![tree.coordinate_named(&names[0], independent_el)?];
    let dependent = tree.coordinate_named(&dependent_el.text(), dependent_el)?;
    if independent[0] == dependent {
        return Err(el.invalid("a coordinate coupled to itself"));
    }
    let function = if scale == 1.0 {
        function
    } else {
        Function::Multiplier {
            scale,
            inner: Box::new(function),
        }
    };
    Ok(Some(CouplerConstraint {
        name: el.name().to_string(),
        independent,
        dependent,
        function,
    }))
}
