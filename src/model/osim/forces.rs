//! The `<ForceSet>`: muscles with their `GeometryPath`s, and `BushingForce`s; `Ligament`s and
//! `CoordinateLimitForce`s are read (checked, sockets resolved, OpenSim's defaults for absent
//! properties) into [`Model::unapplied_forces`](crate::model::Model::unapplied_forces), which the
//! step does not apply.

use nalgebra::{Point3, Vector3};

use super::frames::Frames;
use super::functions::read_wrapped;
use super::joints::Tree;
use super::wrap::{RawPathWrap, read_path_wrap};
use super::xml::El;
use super::{Ctx, OsimError, reason, skip_groups};
use crate::model::{
    Bushing, Function, Muscle, MuscleKind, PathPoint, PathPointKind, UnappliedForce,
    UnappliedForceKind,
};

/// What a `<ForceSet>` gives the model.
pub(super) struct ForceSet {
    pub muscles: Vec<Muscle>,
    pub bushings: Vec<Bushing>,
    /// The muscles' path wraps, muscle by muscle in `PathWrapSet` order.
    pub path_wraps: Vec<RawPathWrap>,
    /// Ligaments and coordinate limit forces, in file order.
    pub unapplied: Vec<UnappliedForce>,
    /// The ligaments' path wraps (`muscle` is the index in `unapplied`).
    pub unapplied_wraps: Vec<RawPathWrap>,
}

/// Muscles, bushings and the muscles' path wraps of a `<ForceSet>`, in file order.
pub(super) fn read_forces(
    set: El,
    frames: &Frames,
    tree: &Tree,
    ctx: &mut Ctx,
) -> Result<ForceSet, OsimError> {
    let (mut muscles, mut bushings): (Vec<Muscle>, Vec<Bushing>) = (Vec::new(), Vec::new());
    let mut wraps = Vec::new();
    let (mut unapplied, mut unapplied_wraps) = (Vec::new(), Vec::new());
    for c in set.children() {
        match c.tag() {
            "objects" => {
                for f in c.children() {
                    if let Some(selected) = &ctx.options.only_forces
                        && !selected.iter().any(|n| n == f.name())
                    {
                        ctx.skip(f, reason::NOT_SELECTED);
                        continue;
                    }
                    if !applies_force(f)? {
                        ctx.skip(f, reason::NO_FORCE);
                        continue;
                    }
                    let kind = match f.tag() {
                        "Millard2012EquilibriumMuscle" => MuscleKind::Millard2012Equilibrium,
                        "Thelen2003Muscle" => MuscleKind::Thelen2003,
                        "DeGrooteFregly2016Muscle" => MuscleKind::DeGrooteFregly2016,
                        "BushingForce" => {
                            let b = read_bushing(f, frames, tree, ctx)?;
                            if bushings.iter().any(|o| o.name == b.name) {
                                return Err(f.invalid("a second bushing with this name"));
                            }
                            bushings.push(b);
                            continue;
                        }
                        "CoordinateLimitForce" | "Ligament" => {
                            if f.name().is_empty() {
                                return Err(f.invalid("a force needs a name"));
                            }
                            if unapplied
                                .iter()
                                .any(|o: &UnappliedForce| o.name == f.name())
                            {
                                return Err(f.invalid("a second force with this name"));
                            }
                            let kind = if f.tag() == "Ligament" {
                                let index = unapplied.len();
                                read_ligament(f, frames, tree, ctx, index, &mut unapplied_wraps)?
                            } else {
                                read_coordinate_limit(f, tree, ctx)?
                            };
                            unapplied.push(UnappliedForce {
                                name: f.name().to_string(),
                                line: f.line(),
                                kind,
                            });
                            continue;
                        }
                        _ => {
                            return Err(f.unsupported(
                                "this force type is not supported (Millard2012EquilibriumMuscle, \
                                 Thelen2003Muscle, DeGrooteFregly2016Muscle and BushingForce \
                                 are; Ligament and CoordinateLimitForce are read but not \
                                 applied; forces with appliesForce false are skipped)",
                            ));
                        }
                    };
                    let m = read_muscle(f, kind, frames, tree, ctx, muscles.len(), &mut wraps)?;
                    if muscles.iter().any(|o| o.name == m.name) {
                        return Err(f.invalid("a second muscle with this name"));
                    }
                    muscles.push(m);
                }
            }
            "groups" => skip_groups(c, ctx)?,
            _ => return Err(c.unsupported("unknown element in <ForceSet>")),
        }
    }
    if let Some(selected) = &ctx.options.only_forces
        && let Some(missing) = selected.iter().find(|n| {
            !muscles.iter().any(|m| &m.name == *n)
                && !bushings.iter().any(|b| &b.name == *n)
                && !unapplied.iter().any(|u| &u.name == *n)
        })
    {
        return Err(set.invalid(format!(
            "the selected force \"{missing}\" is not in the ForceSet (or applies no force)"
        )));
    }
    Ok(ForceSet {
        muscles,
        bushings,
        path_wraps: wraps,
        unapplied,
        unapplied_wraps,
    })
}

/// A `CoordinateLimitForce`, with OpenSim's defaults for absent properties.
fn read_coordinate_limit(
    el: El,
    tree: &Tree,
    ctx: &mut Ctx,
) -> Result<UnappliedForceKind, OsimError> {
    let mut coordinate = None;
    // upper stiffness, upper limit, lower stiffness, lower limit, damping, transition
    let mut v = [1.0, 0.0, 1.0, 0.0, 0.001, 0.1];
    for c in el.children() {
        let slot = match c.tag() {
            "appliesForce" | "isDisabled" => continue,
            "coordinate" => {
                coordinate = Some(tree.resolve_coordinate(c, el)?);
                continue;
            }
            "compute_dissipation_energy" => {
                c.bool()?;
                ctx.skip(c, reason::UNUSED_FLAG);
                continue;
            }
            "upper_stiffness" => 0,
            "upper_limit" => 1,
            "lower_stiffness" => 2,
            "lower_limit" => 3,
            "damping" => 4,
            "transition" => 5,
            _ => {
                ctx.display_or_unsupported(c, "<CoordinateLimitForce>")?;
                continue;
            }
        };
        let x = c.f64()?;
        let ok = match slot {
            1 | 3 => x.is_finite(),
            5 => x > 0.0 && x.is_finite(),
            _ => x >= 0.0 && x.is_finite(),
        };
        if !ok {
            return Err(c.invalid(if slot == 5 {
                "must be positive"
            } else if slot == 1 || slot == 3 {
                "must be finite"
            } else {
                "must not be negative"
            }));
        }
        v[slot] = x;
    }
    let coordinate = coordinate.ok_or_else(|| OsimError::Missing {
        site: el.site(),
        missing: "coordinate".into(),
    })?;
    if v[3] > v[1] {
        return Err(el.invalid(format!("lower_limit {} exceeds upper_limit {}", v[3], v[1])));
    }
    Ok(UnappliedForceKind::CoordinateLimit {
        coordinate,
        upper_stiffness: v[0],
        upper_limit: v[1],
        lower_stiffness: v[2],
        lower_limit: v[3],
        damping: v[4],
        transition: v[5],
    })
}

/// A `Ligament`: its path (points and wraps, as a muscle's), resting length, PCSA force and
/// force–length curve.
fn read_ligament(
    el: El,
    frames: &Frames,
    tree: &Tree,
    ctx: &mut Ctx,
    index: usize,
    wraps: &mut Vec<RawPathWrap>,
) -> Result<UnappliedForceKind, OsimError> {
    let (mut path, mut resting_length, mut pcsa_force, mut curve) = (None, None, 0.0, None);
    for c in el.children() {
        match c.tag() {
            "appliesForce" | "isDisabled" => {}
            "GeometryPath" => path = Some(read_path(c, frames, tree, ctx, index, wraps)?),
            "resting_length" => {
                let v = c.f64()?;
                if !(v > 0.0 && v.is_finite()) {
                    return Err(c.invalid("must be positive"));
                }
                resting_length = Some(v);
            }
            "pcsa_force" => {
                let v = c.f64()?;
                if !(v >= 0.0 && v.is_finite()) {
                    return Err(c.invalid("must not be negative"));
                }
                pcsa_force = v;
            }
            "force_length_curve" => curve = Some(read_wrapped(c)?),
            tag if super::functions::is_function_tag(tag) && c.name() == "force_length_curve" => {
                curve = Some(super::functions::read_function(c)?);
            }
            _ => ctx.display_or_unsupported(c, "<Ligament>")?,
        }
    }
    let missing = |what: &str| OsimError::Missing {
        site: el.site(),
        missing: what.into(),
    };
    Ok(UnappliedForceKind::Ligament {
        path: path.ok_or_else(|| missing("GeometryPath"))?,
        path_wraps: Vec::new(),
        resting_length: resting_length.ok_or_else(|| missing("resting_length"))?,
        pcsa_force,
        force_length_curve: curve.ok_or_else(|| missing("force_length_curve"))?,
    })
}

/// `appliesForce` (default true), or the pre-4.0 `isDisabled`.
fn applies_force(f: El) -> Result<bool, OsimError> {
    if let Some(a) = f.child("appliesForce") {
        return a.bool();
    }
    if let Some(d) = f.child("isDisabled") {
        return Ok(!d.bool()?);
    }
    Ok(true)
}

/// Muscle properties the rigid-tendon model does not use: Millard and Thelen curve shapes
/// (the core uses the DeGroote et al. 2016 curves for every muscle), tendon compliance,
/// fibre damping, and initial states.
const UNUSED_MUSCLE_PROPERTIES: [&str; 26] = [
    "max_control",
    "optimal_force",
    "ignore_tendon_compliance",
    "ignore_activation_dynamics",
    "default_activation",
    "default_fiber_length",
    "default_norm_fiber_length",
    "default_normalized_fiber_length",
    "default_normalized_tendon_force",
    "fiber_damping",
    "use_fiber_damping",
    "maximum_pennation_angle",
    "ActiveForceLengthCurve",
    "ForceVelocityCurve",
    "ForceVelocityInverseCurve",
    "FiberForceLengthCurve",
    "TendonForceLengthCurve",
    "FmaxTendonStrain",
    "FmaxMuscleStrain",
    "KshapeActive",
    "KshapePassive",
    "Af",
    "Flen",
    "fv_linear_extrap_threshold",
    "tendon_strain_at_one_norm_force",
    "tendon_compliance_dynamics_mode",
];

fn read_muscle(
    el: El,
    kind: MuscleKind,
    frames: &Frames,
    tree: &Tree,
    ctx: &mut Ctx,
    index: usize,
    wraps: &mut Vec<RawPathWrap>,
) -> Result<Muscle, OsimError> {
    if el.name().is_empty() {
        return Err(el.invalid("a muscle needs a name"));
    }
    // OpenSim's class defaults (constructProperties of each muscle class).
    let (tau_act, tau_deact, min_act) = match kind {
        MuscleKind::Millard2012Equilibrium => (0.010, 0.040, 0.01),
        MuscleKind::Thelen2003 => (0.015, 0.050, 0.01),
        MuscleKind::DeGrooteFregly2016 => (0.015, 0.060, 0.0),
    };
    let mut m = Muscle {
        name: el.name().to_string(),
        kind,
        max_isometric_force: f64::NAN,
        optimal_fiber_length: f64::NAN,
        tendon_slack_length: f64::NAN,
        pennation_angle_at_optimal: 0.0,
        max_contraction_velocity: 10.0,
        activation_time_constant: tau_act,
        deactivation_time_constant: tau_deact,
        minimum_activation: min_act,
        path: Vec::new(),
    };
    let mut path = None;
    let degroote = kind == MuscleKind::DeGrooteFregly2016;
    for c in el.children() {
        let positive = |c: El| -> Result<f64, OsimError> {
            let v = c.f64()?;
            if v > 0.0 {
                Ok(v)
            } else {
                Err(c.invalid("must be positive"))
            }
        };
        match c.tag() {
            "appliesForce" | "isDisabled" => {}
            "GeometryPath" => path = Some(read_path(c, frames, tree, ctx, index, wraps)?),
            "max_isometric_force" => m.max_isometric_force = positive(c)?,
            "optimal_fiber_length" => m.optimal_fiber_length = positive(c)?,
            "tendon_slack_length" => {
                let v = c.f64()?;
                if v < 0.0 {
                    return Err(c.invalid("must not be negative"));
                }
                m.tendon_slack_length = v;
            }
            "pennation_angle_at_optimal" => {
                let v = c.f64()?;
                if !(0.0..std::f64::consts::FRAC_PI_2).contains(&v) {
                    return Err(c.invalid("must be in [0, π/2) rad"));
                }
                m.pennation_angle_at_optimal = v;
            }
            "max_contraction_velocity" => m.max_contraction_velocity = positive(c)?,
            "activation_time_constant" => m.activation_time_constant = positive(c)?,
            "deactivation_time_constant" => m.deactivation_time_constant = positive(c)?,
            "minimum_activation" | "activation_minimum_value" if !degroote => {
                m.minimum_activation = activation_bound(c)?;
            }
            "min_control" if degroote => m.minimum_activation = activation_bound(c)?,
            "min_control" => ctx.skip(c, reason::MUSCLE_UNUSED),
            // These change the DeGroote curves themselves; only the published values are
            // implemented, so anything else would silently change the muscle.
            "active_force_width_scale" if degroote => require_value(c, 1.0)?,
            "passive_fiber_strain_at_one_norm_force" if degroote => require_value(c, 0.6)?,
            "ignore_passive_fiber_force" if degroote => {
                if c.bool()? {
                    return Err(c.unsupported("ignoring the passive fibre force"));
                }
            }
            tag if UNUSED_MUSCLE_PROPERTIES.contains(&tag) => ctx.skip(c, reason::MUSCLE_UNUSED),
            _ => ctx.display_or_unsupported(c, &format!("<{}>", el.tag()))?,
        }
    }
    for (value, tag) in [
        (m.max_isometric_force, "max_isometric_force"),
        (m.optimal_fiber_length, "optimal_fiber_length"),
        (m.tendon_slack_length, "tendon_slack_length"),
    ] {
        if value.is_nan() {
            return Err(OsimError::Missing {
                site: el.site(),
                missing: tag.into(),
            });
        }
    }
    m.path = path.ok_or_else(|| OsimError::Missing {
        site: el.site(),
        missing: "GeometryPath".into(),
    })?;
    Ok(m)
}

fn activation_bound(c: El) -> Result<f64, OsimError> {
    let v = c.f64()?;
    if (0.0..1.0).contains(&v) {
        Ok(v)
    } else {
        Err(c.invalid("must be in [0, 1)"))
    }
}

fn require_value(c: El, expected: f64) -> Result<(), OsimError> {
    if c.f64()? == expected {
        Ok(())
    } else {
        Err(c.unsupported(format!(
            "only the published value {expected} is implemented"
        )))
    }
}

/// The points of a `GeometryPath`, origin to insertion; its `PathWrap`s are appended to `wraps`
/// (in `PathWrapSet` order), unless wrapping is ignored.
fn read_path(
    el: El,
    frames: &Frames,
    tree: &Tree,
    ctx: &mut Ctx,
    muscle: usize,
    wraps: &mut Vec<RawPathWrap>,
) -> Result<Vec<PathPoint>, OsimError> {
    let mut points = Vec::new();
    let first_wrap = wraps.len();
    for c in el.children() {
        match c.tag() {
            "PathPointSet" => {
                for s in c.children() {
                    match s.tag() {
                        "objects" => {
                            for p in s.children() {
                                points.push(read_path_point(p, frames, tree, ctx)?);
                            }
                        }
                        "groups" => skip_groups(s, ctx)?,
                        _ => return Err(s.unsupported("unknown element in <PathPointSet>")),
                    }
                }
            }
            "PathWrapSet" => {
                for s in c.children() {
                    match s.tag() {
                        "objects" => {
                            for w in s.children() {
                                if w.tag() != "PathWrap" {
                                    return Err(w.unsupported("only <PathWrap> is expected here"));
                                }
                                if let Some(active) = w.child("active")
                                    && !active.bool()?
                                {
                                    ctx.skip(w, reason::INACTIVE_WRAP);
                                } else if ctx.options.ignore_wrapping {
                                    ctx.skip(w, reason::WRAP_IGNORED);
                                } else {
                                    wraps.push(read_path_wrap(w, ctx, muscle)?);
                                }
                            }
                        }
                        "groups" => skip_groups(s, ctx)?,
                        _ => return Err(s.unsupported("unknown element in <PathWrapSet>")),
                    }
                }
            }
            _ => ctx.display_or_unsupported(c, "<GeometryPath>")?,
        }
    }
    if points.len() < 2 {
        return Err(el.invalid(format!(
            "a path needs at least two points (has {})",
            points.len()
        )));
    }
    for w in &mut wraps[first_wrap..] {
        w.n_points = points.len();
    }
    Ok(points)
}

fn read_path_point(
    el: El,
    frames: &Frames,
    tree: &Tree,
    ctx: &mut Ctx,
) -> Result<PathPoint, OsimError> {
    let tag = el.tag();
    if !matches!(
        tag,
        "PathPoint" | "ConditionalPathPoint" | "MovingPathPoint"
    ) {
        return Err(el.unsupported(
            "this path point type is not supported (PathPoint, ConditionalPathPoint and \
             MovingPathPoint are)",
        ));
    }
    let (mut frame, mut location, mut range) = (None, None, None);
    let (mut coordinate, mut axis_coordinates) = (None, [None, None, None]);
    let mut functions: [Option<Function>; 3] = [None, None, None];
    let moving = tag == "MovingPathPoint";
    for c in el.children() {
        match c.tag() {
            "socket_parent_frame" => frame = Some(frames.resolve(c, el)?),
            "location" if !moving => location = Some(c.vec3()?),
            "socket_coordinate" if tag == "ConditionalPathPoint" => {
                coordinate = Some(tree.resolve_coordinate(c, el)?);
            }
            "range" if tag == "ConditionalPathPoint" => {
                let r = c.f64_n(2, "two numbers (min max)")?;
                if r[0] > r[1] {
                    return Err(c.invalid("range minimum exceeds its maximum"));
                }
                range = Some([r[0], r[1]]);
            }
            "socket_x_coordinate" | "socket_y_coordinate" | "socket_z_coordinate" if moving => {
                let k = axis_index(c.tag());
                axis_coordinates[k] = Some(tree.resolve_coordinate(c, el)?);
            }
            "x_location" | "y_location" | "z_location" if moving => {
                functions[axis_index(c.tag())] = Some(read_wrapped(c)?);
            }
            _ => ctx.display_or_unsupported(c, &format!("<{tag}>"))?,
        }
    }
    let missing = |what: &str| OsimError::Missing {
        site: el.site(),
        missing: what.into(),
    };
    let (body_name, x_body_frame) = frame.ok_or_else(|| missing("socket_parent_frame"))?;
    let body = tree
        .body(&body_name)
        .ok_or_else(|| el.invalid(format!("body \"{body_name}\" is not in the model")))?;
    let name = el.name().to_string();
    if moving {
        if x_body_frame != nalgebra::Isometry3::identity() {
            return Err(el.unsupported("a MovingPathPoint on an offset frame"));
        }
        let axes = ["x", "y", "z"];
        let mut coords = [0; 3];
        let mut funcs: Vec<Function> = Vec::with_capacity(3);
        for k in 0..3 {
            coords[k] = axis_coordinates[k]
                .ok_or_else(|| missing(&format!("socket_{}_coordinate", axes[k])))?;
            funcs.push(
                functions[k]
                    .take()
                    .ok_or_else(|| missing(&format!("{}_location", axes[k])))?,
            );
        }
        let at_default = |k: usize| funcs[k].value(tree.coordinates[coords[k]].default_value);
        let location = Vector3::new(at_default(0), at_default(1), at_default(2));
        let [fx, fy, fz]: [Function; 3] = funcs.try_into().expect("three functions");
        return Ok(PathPoint {
            name,
            body,
            location,
            kind: PathPointKind::Moving {
                location: [fx, fy, fz],
                coordinates: coords,
            },
        });
    }
    let location = location.ok_or_else(|| missing("location"))?;
    let location = (x_body_frame * Point3::from(location)).coords;
    let kind = if tag == "ConditionalPathPoint" {
        PathPointKind::Conditional {
            coordinate: coordinate.ok_or_else(|| missing("socket_coordinate"))?,
            range: range.ok_or_else(|| missing("range"))?,
        }
    } else {
        PathPointKind::Fixed
    };
    Ok(PathPoint {
        name,
        body,
        location,
        kind,
    })
}

/// 0, 1, 2 for the x, y, z variants of `socket_?_coordinate` and `?_location`.
fn axis_index(tag: &str) -> usize {
    match tag.trim_start_matches("socket_").as_bytes().first() {
        Some(b'x') => 0,
        Some(b'y') => 1,
        _ => 2,
    }
}

fn read_bushing(el: El, frames: &Frames, tree: &Tree, ctx: &mut Ctx) -> Result<Bushing, OsimError> {
    let (mut frame1, mut frame2) = (None, None);
    let mut k = [Vector3::zeros(); 4];
    for c in el.children() {
        let nonnegative = |c: El| -> Result<Vector3<f64>, OsimError> {
            let v = c.vec3()?;
            if v.iter().all(|x| *x >= 0.0) {
                Ok(v)
            } else {
                Err(c.invalid("stiffness and damping must not be negative"))
            }
        };
        match c.tag() {
            "appliesForce" | "isDisabled" => {}
            "socket_frame1" => frame1 = Some(frames.resolve(c, el)?),
            "socket_frame2" => frame2 = Some(frames.resolve(c, el)?),
            "rotational_stiffness" => k[0] = nonnegative(c)?,
            "rotational_damping" => k[1] = nonnegative(c)?,
            "translational_stiffness" => k[2] = nonnegative(c)?,
            "translational_damping" => k[3] = nonnegative(c)?,
            // Checked and indexed by `Frames::scan`.
            "frames" => {
                if let Some(o) = c.children().find(|o| o.tag() != "PhysicalOffsetFrame") {
                    return Err(o.unsupported("only <PhysicalOffsetFrame> is expected in <frames>"));
                }
            }
            _ => ctx.display_or_unsupported(c, "<BushingForce>")?,
        }
    }
    let missing = |what: &str| OsimError::Missing {
        site: el.site(),
        missing: what.into(),
    };
    let (b1, x1) = frame1.ok_or_else(|| missing("socket_frame1"))?;
    let (b2, x2) = frame2.ok_or_else(|| missing("socket_frame2"))?;
    let body = |name: &str| {
        tree.body(name)
            .ok_or_else(|| el.invalid(format!("body \"{name}\" is not in the model")))
    };
    let (body1, body2) = (body(&b1)?, body(&b2)?);
    if body1 == body2 {
        return Err(el.invalid("both frames of the bushing are on the same body"));
    }
    Ok(Bushing {
        name: el.name().to_string(),
        body1,
        x_body1_frame: x1,
        body2,
        x_body2_frame: x2,
        rotational_stiffness: k[0],
        rotational_damping: k[1],
        translational_stiffness: k[2],
        translational_damping: k[3],
    })
}
