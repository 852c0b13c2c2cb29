//! Reader for OpenSim 4 model files (`.osim`, `OpenSimDocument Version="40000"` and later).
//!
//! It reads what the bundled models use (`data/`): `Ground` and `Body`; `CustomJoint`
//! (a `SpatialTransform` whose `TransformAxis` functions are `LinearFunction`, `Constant`,
//! `SimmSpline`, `PiecewiseLinearFunction` or `MultiplierFunction`), `WeldJoint` and `PinJoint`;
//! `PhysicalOffsetFrame`s, chained to any depth; coordinates; `CoordinateCouplerConstraint`;
//! `BushingForce`; `Millard2012EquilibriumMuscle`, `Thelen2003Muscle` and
//! `DeGrooteFregly2016Muscle` with `GeometryPath`s of `PathPoint`, `ConditionalPathPoint` and
//! `MovingPathPoint`.
//!
//! Nothing is dropped silently. An element the reader does not know is an [`OsimError`] that
//! names the element, its `name`, the object it belongs to, the file and the line. Elements it
//! knows but deliberately does not use are listed in the [`ReadReport`] with the reason:
//! display-only elements (geometry, colours), markers, object groups, metadata, forces and
//! constraints that are switched off (`appliesForce`/`isEnforced` false), and muscle properties
//! the core's rigid-tendon muscle has no use for (Millard/Thelen curve shapes, tendon
//! compliance, initial states). Wrapping surfaces (`WrapCylinder`, `WrapSphere`,
//! `WrapEllipsoid`, `WrapTorus` in the `WrapObjectSet`s of bodies and ground) and each path's
//! `PathWrapSet` are read into [`Model::wrapping`](super::Model::wrapping); the `axial` method and
//! wrap objects on offset frames are errors, and [`ReadOptions::ignore_wrapping`] reads a model
//! without any wrapping. `Ligament` and `CoordinateLimitForce` are read into
//! [`Model::unapplied_forces`](super::Model::unapplied_forces), which the step does not apply
//! ([`Model::require_applied_forces`](super::Model::require_applied_forces) refuses them where a
//! model is put to use). Other force types, other joint types and other constraints are errors.
//!
//! Semantics follow OpenSim 4 (opensim-core and Simbody sources):
//! * `PhysicalOffsetFrame` `orientation` is a body-fixed x-y-z rotation sequence,
//!   R = Rx(a)·Ry(b)·Rz(c).
//! * A `CustomJoint` moves its child frame B relative to its parent frame P by
//!   R = R(θ₁, a₁)·R(θ₂, a₂)·R(θ₃, a₃) (successive, body-fixed: axis k is fixed in the frame
//!   left by rotations 1..k−1) and a translation Σ sₖ·tₖ along the translation axes
//!   expressed in P (Simbody `MobilizedBody::FunctionBased`). A `TransformAxis` without a
//!   function is the identity of its one coordinate, or the constant 0 without one.
//!   Collinear rotation (or translation) axes are rejected, as OpenSim does.
//! * `PinJoint` is one rotation about the common z axis of P and B.
//! * A coordinate's motion type is `Rotational` if it drives only rotation axes,
//!   `Translational` if only translation axes, `Coupled` if both. (OpenSim calls a coordinate
//!   that drives an axis through a non-unit function `Coupled` too; here the unit follows the
//!   axis, so the neck's independent coordinates are `Rotational`, in rad.)
//! * A `CoordinateCouplerConstraint` with a `scale_factor` s couples q_dep = s·f(q_ind).
//! * A `BushingForce` links two frames (bodies or offset frames) with stiffness and damping
//!   about/along the axes of its first frame; absent properties are 0. In the HYOID neck the
//!   frames are the two bodies' origins, parallel at the neutral pose, and the translational
//!   stiffness is 0 (docs/models.md §4.4), so each acts as a rotational spring in parallel with
//!   its joint.
//! * Muscle defaults when a property is absent are OpenSim's: `max_contraction_velocity`
//!   10 l_opt/s, pennation 0; activation/deactivation time constants 0.010/0.040 s
//!   (Millard2012Equilibrium), 0.015/0.050 s (Thelen2003), 0.015/0.060 s (DeGrooteFregly2016);
//!   `minimum_activation` 0.01 (Millard, Thelen) or the `min_control` (DeGroote, default 0).
//!
//! The resulting [`Model`] has the ground as body 0, then the other bodies in the order of
//! their joints, and the joints in topological order (each joint's parent is the ground or
//! the child of an earlier joint).

mod forces;
mod frames;
mod functions;
mod joints;
mod wrap;
mod xml;

use std::fmt;
use std::path::Path;

use nalgebra::Vector3;
use thiserror::Error;

use super::{Model, UnappliedForceKind};
use xml::{El, Source, is_display_only};

/// Where in a file an element is, for messages.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Site {
    /// File name (or the source name given to [`read_osim_str`]).
    pub file: String,
    /// 1-based line of the element's start tag.
    pub line: u32,
    /// 1-based column (bytes) of the element's start tag.
    pub column: u32,
    /// Element tag.
    pub element: String,
    /// The element's `name` attribute ("" if it has none).
    pub name: String,
    /// The closest named ancestor, e.g. `Body "cerv7"` ("" if none).
    pub within: String,
}

impl fmt::Display for Site {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: <{}",
            self.file, self.line, self.column, self.element
        )?;
        if !self.name.is_empty() {
            write!(f, " name=\"{}\"", self.name)?;
        }
        write!(f, ">")?;
        if !self.within.is_empty() {
            write!(f, " in {}", self.within)?;
        }
        Ok(())
    }
}

/// Why a model file could not be read. Every variant says which file; those about an
/// element name the element, its `name`, the object it belongs to and its line.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OsimError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {message}")]
    Io {
        /// File name.
        file: String,
        /// The operating system's message.
        message: String,
    },
    /// The text is not well-formed XML.
    #[error("{file}:{line}:{column}: not well-formed XML: {message}")]
    Xml {
        /// File name.
        file: String,
        /// 1-based line.
        line: u32,
        /// 1-based column.
        column: u32,
        /// The XML parser's message.
        message: String,
    },
    /// The document is not an OpenSim 4 model.
    #[error("{site}: {message}")]
    NotAModel {
        /// The offending element.
        site: Box<Site>,
        /// What is wrong.
        message: String,
    },
    /// An element this reader does not support (and that is not display-only).
    #[error("{site}: not supported: {reason}")]
    Unsupported {
        /// The element.
        site: Box<Site>,
        /// Why, and what to do.
        reason: String,
    },
    /// A property whose text is not a valid value (a malformed number, a wrong count).
    #[error("{site}: \"{text}\" is not {expected}")]
    BadValue {
        /// The property element.
        site: Box<Site>,
        /// Its text.
        text: String,
        /// What was expected.
        expected: &'static str,
    },
    /// A required child element is missing.
    #[error("{site}: missing <{missing}>")]
    Missing {
        /// The element that lacks the child.
        site: Box<Site>,
        /// Tag of the missing child.
        missing: String,
    },
    /// A socket names a frame, body or coordinate that does not exist.
    #[error("{site}: \"{path}\" does not name any {target} in the model")]
    UnresolvedSocket {
        /// The socket element.
        site: Box<Site>,
        /// The path it gives.
        path: String,
        /// What it should name ("frame", "coordinate").
        target: &'static str,
    },
    /// Well-formed content that does not make a valid model.
    #[error("{site}: {message}")]
    Invalid {
        /// The element.
        site: Box<Site>,
        /// What is wrong.
        message: String,
    },
}

/// Options of the reader.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ReadOptions<'a> {
    /// Read only these forces of the `ForceSet` (by name; each must exist), leaving out the
    /// others, listed in the [`ReadReport`], whatever their type; wrap objects of a type the
    /// reader does not support are then left out too (listed) unless a selected path wraps over
    /// one, which is the error. For a sub-model such as the 7 elbow muscles of MoBL-ARMS 41.
    pub only_forces: Option<&'a [&'a str]>,
    /// Read models by leaving out their wrapping surfaces (`WrapObjectSet` entries, `PathWrap`s),
    /// listed in the [`ReadReport`]: muscle paths then run straight between their points, so
    /// lengths and moment arms differ from OpenSim's where a path wraps. Off by default: the
    /// supported surfaces are then read and wrapped over, and others are errors.
    pub ignore_wrapping: bool,
}

/// The reader's options as the context keeps them.
struct Options {
    ignore_wrapping: bool,
    only_forces: Option<Vec<String>>,
}

/// An element the reader knows and deliberately did not use.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Skipped {
    /// 1-based line.
    pub line: u32,
    /// Element tag.
    pub element: String,
    /// The element's `name`, or that of the object it belongs to.
    pub name: String,
    /// Why it was left out.
    pub reason: &'static str,
}

/// What the reader left out, element by element (the "debug listing").
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ReadReport {
    /// Skipped elements in document order of discovery.
    pub skipped: Vec<Skipped>,
}

impl ReadReport {
    /// Skipped elements counted by (tag, reason), sorted by tag: a short summary.
    pub fn summary(&self) -> Vec<(String, &'static str, usize)> {
        let mut out: Vec<(String, &'static str, usize)> = Vec::new();
        for s in &self.skipped {
            match out
                .iter_mut()
                .find(|(t, r, _)| *t == s.element && *r == s.reason)
            {
                Some(entry) => entry.2 += 1,
                None => out.push((s.element.clone(), s.reason, 1)),
            }
        }
        out.sort_by(|a, b| a.0.cmp(&b.0));
        out
    }
}

/// Reasons for skipping, shared by the submodules.
mod reason {
    pub const DISPLAY: &str = "display only";
    pub const METADATA: &str = "metadata";
    pub const MARKER: &str = "marker (experimental data, no dynamics)";
    pub const GROUP: &str = "object group (naming only)";
    pub const NO_FORCE: &str = "appliesForce is false: applies no force";
    pub const NOT_ENFORCED: &str = "isEnforced is false: no constraint";
    pub const INACTIVE_WRAP: &str = "PathWrap not active";
    pub const WRAP_IGNORED: &str = "wrapping ignored (ReadOptions::ignore_wrapping)";
    pub const NOT_SELECTED: &str = "force not selected (ReadOptions::only_forces)";
    pub const UNSUPPORTED_UNSELECTED: &str =
        "wrap object type not supported; no selected path wraps over it";
    pub const MUSCLE_UNUSED: &str =
        "muscle property unused by the rigid-tendon model (curve shape, tendon, initial state)";
    pub const INITIAL_SPEED: &str = "initial speed (the simulator sets its own state)";
    pub const PROBE: &str = "probe (output only)";
    pub const TEMPLATE: &str = "object templates (not part of the model)";
    pub const UNUSED_FLAG: &str = "flag without effect on the model's mechanics";
}

/// Reads an OpenSim 4 model file.
pub fn read_osim_file(path: &Path) -> Result<Model, OsimError> {
    read_osim_file_with(path, &ReadOptions::default()).map(|(m, _)| m)
}

/// Reads an OpenSim 4 model file with options; also returns what was skipped.
pub fn read_osim_file_with(
    path: &Path,
    options: &ReadOptions,
) -> Result<(Model, ReadReport), OsimError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| OsimError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    read_osim_str_with(&text, &file, options)
}

/// Reads an OpenSim 4 model from a string; `source_name` stands for the file in messages.
pub fn read_osim_str(xml: &str, source_name: &str) -> Result<Model, OsimError> {
    read_osim_str_with(xml, source_name, &ReadOptions::default()).map(|(m, _)| m)
}

/// Reads an OpenSim 4 model from a string with options; also returns what was skipped.
pub fn read_osim_str_with(
    xml: &str,
    source_name: &str,
    options: &ReadOptions,
) -> Result<(Model, ReadReport), OsimError> {
    let src = Source::new(source_name, xml);
    let doc = roxmltree::Document::parse(xml).map_err(|e| {
        let p = e.pos();
        OsimError::Xml {
            file: source_name.to_string(),
            line: p.row,
            column: p.col,
            message: e.to_string(),
        }
    })?;
    let mut ctx = Ctx {
        options: Options {
            ignore_wrapping: options.ignore_wrapping,
            only_forces: options
                .only_forces
                .map(|f| f.iter().map(|n| n.to_string()).collect()),
        },
        unsupported_surfaces: Vec::new(),
        report: ReadReport::default(),
        surfaces: Vec::new(),
    };
    let root = El::new(doc.root_element(), &src);
    let model_el = document_model(root)?;
    let model = read_model(model_el, &mut ctx)?;
    Ok((model, ctx.report))
}

/// State shared while reading one document.
struct Ctx {
    options: Options,
    report: ReadReport,
    /// Wrap objects read so far, with the name of the body they are on.
    surfaces: Vec<wrap::RawSurface>,
    /// Wrap objects of unsupported types left out while forces are selected, with the error a
    /// selected path that wraps over one gets.
    unsupported_surfaces: Vec<(String, OsimError)>,
}

impl Ctx {
    /// Lists an element as skipped.
    fn skip(&mut self, el: El, reason: &'static str) {
        self.report.skipped.push(Skipped {
            line: el.line(),
            element: el.tag().to_string(),
            name: el.owner_name().to_string(),
            reason,
        });
    }

    /// Skips a display-only element, or fails with "not supported" for any other.
    fn display_or_unsupported(&mut self, el: El, what: &str) -> Result<(), OsimError> {
        if is_display_only(el.tag()) {
            self.skip(el, reason::DISPLAY);
            Ok(())
        } else {
            Err(el.unsupported(format!("unknown element in {what}")))
        }
    }
}

/// The `<Model>` element of an `<OpenSimDocument>` of version 4.0 or later.
fn document_model<'a, 'i>(root: El<'a, 'i>) -> Result<El<'a, 'i>, OsimError> {
    let not_a_model = |el: El, message: String| OsimError::NotAModel {
        site: el.site(),
        message,
    };
    if root.tag() != "OpenSimDocument" {
        return Err(not_a_model(
            root,
            "the root element is not <OpenSimDocument>".into(),
        ));
    }
    let version = root.attribute("Version").unwrap_or("");
    match version.trim().parse::<u32>() {
        Ok(v) if v >= 40000 => {}
        _ => {
            return Err(not_a_model(
                root,
                format!(
                    "document Version \"{version}\" is older than OpenSim 4.0 (40000) or missing; \
                     open and save the model in OpenSim 4 first"
                ),
            ));
        }
    }
    let mut model = None;
    for c in root.children() {
        match c.tag() {
            "Model" if model.is_none() => model = Some(c),
            "Model" => return Err(c.unsupported("a second <Model> in one document")),
            _ => return Err(c.unsupported("unknown element in <OpenSimDocument>")),
        }
    }
    model.ok_or_else(|| OsimError::Missing {
        site: root.site(),
        missing: "Model".into(),
    })
}

/// The sections of `<Model>`, checked for unknown elements.
#[derive(Default)]
struct Sections<'a, 'i> {
    ground: Option<El<'a, 'i>>,
    bodies: Option<El<'a, 'i>>,
    joints: Option<El<'a, 'i>>,
    constraints: Option<El<'a, 'i>>,
    forces: Option<El<'a, 'i>>,
    gravity: Option<Vector3<f64>>,
}

fn read_model(model_el: El, ctx: &mut Ctx) -> Result<Model, OsimError> {
    let mut s = Sections::default();
    for c in model_el.children() {
        match c.tag() {
            "Ground" => s.ground = Some(c),
            "BodySet" => s.bodies = Some(c),
            "JointSet" => s.joints = Some(c),
            "ConstraintSet" => s.constraints = Some(c),
            "ForceSet" => s.forces = Some(c),
            "gravity" => s.gravity = Some(c.vec3()?),
            "credits" | "publications" => ctx.skip(c, reason::METADATA),
            "length_units" => {
                if !matches!(c.text().as_str(), "meters" | "m" | "meter") {
                    return Err(c.unsupported("only lengths in meters are supported"));
                }
            }
            "force_units" => {
                if !matches!(c.text().as_str(), "N" | "newtons" | "Newtons" | "newton") {
                    return Err(c.unsupported("only forces in newtons are supported"));
                }
            }
            "MarkerSet" => skip_set(c, ctx, "Marker", reason::MARKER)?,
            "ProbeSet" => skip_set_any(c, ctx, reason::PROBE)?,
            "ContactGeometrySet" | "ControllerSet" | "ComponentSet" => require_empty_set(c, ctx)?,
            "defaults" => ctx.skip(c, reason::TEMPLATE),
            _ => ctx.display_or_unsupported(c, "<Model>")?,
        }
    }
    let ground_el = s.ground.ok_or_else(|| OsimError::Missing {
        site: model_el.site(),
        missing: "Ground".into(),
    })?;
    let ground_name = match ground_el.name() {
        "" => "ground".to_string(),
        n => n.to_string(),
    };
    joints::check_ground(ground_el, ctx)?;

    let raw_bodies = match s.bodies {
        Some(b) => joints::read_bodies(b, ctx)?,
        None => Vec::new(),
    };
    let body_names: Vec<String> = raw_bodies.iter().map(|b| b.name.clone()).collect();
    let frames = frames::Frames::scan(model_el, &ground_name, &body_names, ctx)?;
    let raw_joints = match s.joints {
        Some(j) => joints::read_joints(j, &frames, ctx)?,
        None => Vec::new(),
    };
    let tree = joints::assemble(&ground_name, raw_bodies, raw_joints)?;
    let couplers = match s.constraints {
        Some(c) => joints::read_constraints(c, &tree, ctx)?,
        None => Vec::new(),
    };
    let forces::ForceSet {
        muscles,
        bushings,
        path_wraps,
        mut unapplied,
        unapplied_wraps,
    } = match s.forces {
        Some(f) => forces::read_forces(f, &frames, &tree, ctx)?,
        None => forces::ForceSet {
            muscles: Vec::new(),
            bushings: Vec::new(),
            path_wraps: Vec::new(),
            unapplied: Vec::new(),
            unapplied_wraps: Vec::new(),
        },
    };
    let (wrapping, ligament_wraps) = wrap::resolve(
        std::mem::take(&mut ctx.surfaces),
        path_wraps,
        unapplied_wraps,
        &tree,
        model_el,
        &mut ctx.unsupported_surfaces,
    )?;
    for w in ligament_wraps {
        if let UnappliedForceKind::Ligament { path_wraps, .. } = &mut unapplied[w.muscle].kind {
            path_wraps.push(w);
        }
    }
    Ok(Model {
        name: model_el.name().to_string(),
        bodies: tree.bodies,
        joints: tree.joints,
        coordinates: tree.coordinates,
        couplers,
        muscles,
        bushings,
        wrapping,
        unapplied_forces: unapplied,
        gravity: s.gravity.unwrap_or(Vector3::new(0.0, -9.80665, 0.0)),
    })
}

/// A `*Set` whose `objects` may only hold `kind` elements, each skipped for `why`.
fn skip_set(set: El, ctx: &mut Ctx, kind: &str, why: &'static str) -> Result<(), OsimError> {
    for c in set.children() {
        match c.tag() {
            "objects" => {
                for o in c.children() {
                    if o.tag() == kind {
                        ctx.skip(o, why);
                    } else {
                        return Err(o.unsupported(format!("only <{kind}> is expected here")));
                    }
                }
            }
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported(format!("unknown element in <{}>", set.tag()))),
        }
    }
    Ok(())
}

/// A `*Set` whose entries, of any type, are all skipped for `why`.
fn skip_set_any(set: El, ctx: &mut Ctx, why: &'static str) -> Result<(), OsimError> {
    for c in set.children() {
        match c.tag() {
            "objects" => c.children().for_each(|o| ctx.skip(o, why)),
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported(format!("unknown element in <{}>", set.tag()))),
        }
    }
    Ok(())
}

/// A `*Set` that must be empty: any entry is an unsupported element.
fn require_empty_set(set: El, ctx: &mut Ctx) -> Result<(), OsimError> {
    for c in set.children() {
        match c.tag() {
            "objects" => {
                if let Some(o) = c.children().next() {
                    return Err(
                        o.unsupported(format!("entries of <{}> are not supported", set.tag()))
                    );
                }
            }
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported(format!("unknown element in <{}>", set.tag()))),
        }
    }
    Ok(())
}

/// `<groups>` of a set: `ObjectGroup`s only name members; they are skipped.
fn skip_groups(groups: El, ctx: &mut Ctx) -> Result<(), OsimError> {
    for g in groups.children() {
        if g.tag() == "ObjectGroup" {
            ctx.skip(g, reason::GROUP);
        } else {
            return Err(g.unsupported("only <ObjectGroup> is expected in <groups>"));
        }
    }
    Ok(())
}

/// A `WrapObjectSet` of the body (or ground) `owner`, or of an offset frame (`None`): its
/// surfaces are read into the context, skipped if wrapping is ignored.
fn wrap_object_set(set: El, ctx: &mut Ctx, owner: Option<&str>) -> Result<(), OsimError> {
    for c in set.children() {
        match c.tag() {
            "objects" => {
                for w in c.children() {
                    if ctx.options.ignore_wrapping {
                        ctx.skip(w, reason::WRAP_IGNORED);
                        continue;
                    }
                    let Some(owner) = owner else {
                        return Err(w.unsupported(
                            "wrap objects on an offset frame are not supported (put them on \
                             the body); ReadOptions::ignore_wrapping reads the model without \
                             wrapping",
                        ));
                    };
                    let surface = match wrap::read_surface(w, ctx) {
                        Ok(s) => s,
                        Err(e)
                            if ctx.options.only_forces.is_some()
                                && !wrap::is_supported(w.tag()) =>
                        {
                            ctx.skip(w, reason::UNSUPPORTED_UNSELECTED);
                            ctx.unsupported_surfaces.push((w.name().to_string(), e));
                            continue;
                        }
                        Err(e) => return Err(e),
                    };
                    if ctx.surfaces.iter().any(|s| s.name == surface.name) {
                        return Err(w.invalid("a second wrap object with this name"));
                    }
                    ctx.surfaces.push(wrap::RawSurface {
                        name: surface.name,
                        owner: owner.to_string(),
                        line: w.line(),
                        surface: surface.surface,
                    });
                }
            }
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported("unknown element in <WrapObjectSet>")),
        }
    }
    Ok(())
}
