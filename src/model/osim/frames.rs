//! Component paths and the frames that sockets name: the ground, bodies and
//! `PhysicalOffsetFrame`s (chained to any depth).
//!
//! OpenSim names every component by its path from the model, e.g. `/bodyset/cerv7` or
//! `/jointset/auxt1jnt/spine_offset`; a socket's relative path is resolved against the path of
//! the component that owns the socket (so a joint's `spine_offset` is its own frame, and a
//! frame's `..` is its owner).

use std::collections::HashMap;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use super::xml::El;
use super::{Ctx, OsimError, wrap_object_set};

/// The frames of one model, by absolute component path.
pub(super) struct Frames<'a, 'i> {
    /// Body (or ground) frames: path → body name.
    bodies: HashMap<String, String>,
    /// Body names (and the ground's), for sockets that give a bare name.
    names: Vec<String>,
    /// `PhysicalOffsetFrame` elements: path → element.
    offsets: HashMap<String, El<'a, 'i>>,
}

/// A frame located on a body: the body's name and the frame's pose in the body frame.
pub(super) type BodyFrame = (String, Isometry3<f64>);

/// Deepest chain of offset frames followed before the chain is called a cycle.
const MAX_FRAME_DEPTH: usize = 64;

impl<'a, 'i> Frames<'a, 'i> {
    /// Indexes the ground, the bodies and every `PhysicalOffsetFrame` under `model`, checking
    /// each offset frame's elements.
    pub fn scan(
        model: El<'a, 'i>,
        ground_name: &str,
        body_names: &[String],
        ctx: &mut Ctx,
    ) -> Result<Self, OsimError> {
        let mut bodies = HashMap::new();
        bodies.insert(format!("/{ground_name}"), ground_name.to_string());
        for b in body_names {
            bodies.insert(format!("/bodyset/{b}"), b.clone());
        }
        let mut names = vec![ground_name.to_string()];
        names.extend(body_names.iter().cloned());
        let mut offsets = HashMap::new();
        for el in model
            .descendants()
            .filter(|e| e.tag() == "PhysicalOffsetFrame")
        {
            check_offset_frame(el, ctx)?;
            let path = component_path(el);
            if bodies.contains_key(&path) || offsets.insert(path.clone(), el).is_some() {
                return Err(el.invalid(format!("a second component at the path {path}")));
            }
        }
        Ok(Frames {
            bodies,
            names,
            offsets,
        })
    }

    /// The body and pose of the frame named by `socket`, whose path is relative to the
    /// component `owner`.
    pub fn resolve(&self, socket: El, owner: El) -> Result<BodyFrame, OsimError> {
        let text = socket.text();
        let unresolved = || OsimError::UnresolvedSocket {
            site: socket.site(),
            path: text.clone(),
            target: "frame",
        };
        if text.is_empty() {
            return Err(unresolved());
        }
        let path = join_path(&component_path(owner), &text).ok_or_else(unresolved)?;
        match self.resolve_path(&path, 0)? {
            Some(found) => Ok(found),
            // Some writers give a bare body name; accept it when nothing else matches.
            None if !text.contains('/') && self.names.contains(&text) => {
                Ok((text.clone(), Isometry3::identity()))
            }
            None => Err(unresolved()),
        }
    }

    fn resolve_path(&self, path: &str, depth: usize) -> Result<Option<BodyFrame>, OsimError> {
        if let Some(body) = self.bodies.get(path) {
            return Ok(Some((body.clone(), Isometry3::identity())));
        }
        let Some(frame) = self.offsets.get(path) else {
            return Ok(None);
        };
        if depth > MAX_FRAME_DEPTH {
            return Err(frame.invalid("offset frames form a cycle"));
        }
        let parent_socket = frame.require("socket_parent")?;
        let parent_text = parent_socket.text();
        let unresolved = || OsimError::UnresolvedSocket {
            site: parent_socket.site(),
            path: parent_text.clone(),
            target: "frame",
        };
        let parent_path = join_path(path, &parent_text).ok_or_else(unresolved)?;
        let (body, x_body_parent) = match self.resolve_path(&parent_path, depth + 1)? {
            Some(found) => found,
            None if !parent_text.contains('/') && self.names.contains(&parent_text) => {
                (parent_text.clone(), Isometry3::identity())
            }
            None => return Err(unresolved()),
        };
        Ok(Some((body, x_body_parent * offset_pose(*frame)?)))
    }
}

/// The pose of a `PhysicalOffsetFrame` in its parent frame: `translation` and `orientation`
/// (body-fixed x-y-z angles), both 0 when absent.
pub(super) fn offset_pose(frame: El) -> Result<Isometry3<f64>, OsimError> {
    let t = match frame.child("translation") {
        Some(e) => e.vec3()?,
        None => Vector3::zeros(),
    };
    let o = match frame.child("orientation") {
        Some(e) => e.vec3()?,
        None => Vector3::zeros(),
    };
    Ok(Isometry3::from_parts(
        Translation3::from(t),
        body_fixed_xyz(o),
    ))
}

/// R = Rx(a)·Ry(b)·Rz(c), OpenSim's body-fixed x-y-z sequence.
pub(super) fn body_fixed_xyz(angles: Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), angles.x)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), angles.y)
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), angles.z)
}

fn check_offset_frame(el: El, ctx: &mut Ctx) -> Result<(), OsimError> {
    for c in el.children() {
        match c.tag() {
            "socket_parent" | "translation" | "orientation" => {}
            "WrapObjectSet" => wrap_object_set(c, ctx, None)?,
            // Nested frames are indexed by the scan itself.
            "components" => {
                if let Some(o) = c.children().find(|o| o.tag() != "PhysicalOffsetFrame") {
                    return Err(
                        o.unsupported("only <PhysicalOffsetFrame> components are supported")
                    );
                }
            }
            _ => ctx.display_or_unsupported(c, "<PhysicalOffsetFrame>")?,
        }
    }
    Ok(())
}

/// Canonical path segment of the model's top-level sets (OpenSim fixes these names).
fn set_segment(tag: &str) -> Option<&'static str> {
    Some(match tag {
        "BodySet" => "bodyset",
        "JointSet" => "jointset",
        "ConstraintSet" => "constraintset",
        "ForceSet" => "forceset",
        "MarkerSet" => "markerset",
        "ContactGeometrySet" => "contactgeometryset",
        "ControllerSet" => "controllerset",
        "ComponentSet" => "componentset",
        "ProbeSet" => "probeset",
        _ => return None,
    })
}

/// The absolute component path of an element: the names of its named ancestors below
/// `<Model>` (and its own), e.g. `/jointset/auxt1jnt/spine_offset`.
pub(super) fn component_path(el: El) -> String {
    let mut segments: Vec<String> = Vec::new();
    for a in el.ancestors() {
        match a.tag() {
            "Model" | "OpenSimDocument" => break,
            tag => {
                if let Some(s) = set_segment(tag) {
                    segments.push(s.to_string());
                } else if !a.name().is_empty() {
                    segments.push(a.name().to_string());
                }
            }
        }
    }
    segments.reverse();
    format!("/{}", segments.join("/"))
}

/// `rel` resolved against the absolute path `base` (absolute `rel` stands alone); `.` and
/// `..` are applied. None if `..` climbs above the model.
pub(super) fn join_path(base: &str, rel: &str) -> Option<String> {
    let mut parts: Vec<&str> = Vec::new();
    let full: String = if rel.starts_with('/') {
        rel.to_string()
    } else {
        format!("{base}/{rel}")
    };
    for seg in full.split('/') {
        match seg {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            s => parts.push(s),
        }
    }
    Some(format!("/{}", parts.join("/")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_resolve_against_the_owner() {
        assert_eq!(
            join_path("/jointset/aux7jnt", "cerv7_offset").as_deref(),
            Some("/jointset/aux7jnt/cerv7_offset")
        );
        assert_eq!(
            join_path("/jointset/j/f", "../../../bodyset/b").as_deref(),
            Some("/bodyset/b")
        );
        assert_eq!(
            join_path("/x", "/bodyset/skull").as_deref(),
            Some("/bodyset/skull")
        );
        assert_eq!(join_path("/a", "../.."), None);
    }

    #[test]
    fn body_fixed_xyz_composes_about_moving_axes() {
        // Body-fixed x-y-z is the matrix product Rx·Ry·Rz (not the space-fixed Rz·Ry·Rx).
        let a = Vector3::new(0.3, -0.7, 1.1);
        let r = body_fixed_xyz(a).to_rotation_matrix();
        let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), a.x);
        let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), a.y);
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), a.z);
        let expected = rx * ry * rz;
        assert!((r.matrix() - expected.matrix()).norm() < 1e-14);
        // And not the space-fixed order.
        let space = rz * ry * rx;
        assert!((r.matrix() - space.matrix()).norm() > 0.1);
    }
}
