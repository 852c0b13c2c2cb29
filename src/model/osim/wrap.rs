//! Wrap objects (`WrapCylinder`, `WrapSphere`, `WrapEllipsoid`, `WrapTorus` in a body's
//! `WrapObjectSet`) and the `PathWrap`s of a `GeometryPath`, with OpenSim 4's property defaults:
//! cylinder radius and length 1 m, sphere radius 0.05 m, torus inner and outer radii 0.01 and
//! 0.05 m, no translation or rotation, `quadrant` "all", `method` "hybrid", `range` −1 −1. The
//! `axial` method and wrap objects on offset frames are refused with the element's name and line.

use nalgebra::{Isometry3, Translation3, Vector3};

use super::frames::body_fixed_xyz;
use super::joints::Tree;
use super::xml::El;
use super::{Ctx, OsimError, Site};
use crate::model::{PathWrap, Quadrant, WrapMethod, WrapShape, WrapSurface, Wrapping};

/// A wrap object as read, before the bodies are indexed.
pub(super) struct RawSurface {
    pub name: String,
    /// Name of the body (or ground) whose `WrapObjectSet` holds it.
    pub owner: String,
    pub line: u32,
    pub surface: WrapSurface,
}

/// A wrap object's name and surface (its body still unset).
pub(super) struct ReadSurface {
    pub name: String,
    pub surface: WrapSurface,
}

/// Whether the reader reads wrap objects of this element type.
pub(super) fn is_supported(tag: &str) -> bool {
    matches!(
        tag,
        "WrapCylinder" | "WrapSphere" | "WrapEllipsoid" | "WrapTorus"
    )
}

/// One entry of a `WrapObjectSet`.
pub(super) fn read_surface(w: El, ctx: &mut Ctx) -> Result<ReadSurface, OsimError> {
    let tag = w.tag();
    if !is_supported(tag) {
        return Err(w.unsupported(
            "this wrap object type is not supported (WrapCylinder, WrapSphere, WrapEllipsoid and \
             WrapTorus are); ReadOptions::ignore_wrapping reads the model without wrapping",
        ));
    }
    if w.name().is_empty() {
        return Err(w.invalid("a wrap object needs a name"));
    }
    let (mut active, mut rotation, mut translation) = (true, Vector3::zeros(), Vector3::zeros());
    let mut quadrant = Quadrant::ALL;
    let (mut radius, mut length, mut radii) = (None, None, None);
    let (mut inner, mut outer) = (None, None);
    let positive = |c: El| -> Result<f64, OsimError> {
        let v = c.f64()?;
        if v > 0.0 && v.is_finite() {
            Ok(v)
        } else {
            Err(c.invalid("must be positive"))
        }
    };
    for c in w.children() {
        match (c.tag(), tag) {
            ("active", _) => active = c.bool()?,
            ("xyz_body_rotation", _) => rotation = c.vec3()?,
            ("translation", _) => translation = c.vec3()?,
            ("quadrant", _) => quadrant = read_quadrant(c)?,
            ("radius", "WrapCylinder" | "WrapSphere") => radius = Some(positive(c)?),
            ("length", "WrapCylinder") => length = Some(positive(c)?),
            ("inner_radius", "WrapTorus") => inner = Some(positive(c)?),
            ("outer_radius", "WrapTorus") => outer = Some(positive(c)?),
            ("dimensions", "WrapEllipsoid") => {
                let v = c.vec3()?;
                if !v.iter().all(|x| *x > 0.0) {
                    return Err(c.invalid("the ellipsoid's radii must be positive"));
                }
                radii = Some(v);
            }
            _ => ctx.display_or_unsupported(c, &format!("<{tag}>"))?,
        }
    }
    let shape = match tag {
        "WrapCylinder" => WrapShape::Cylinder {
            radius: radius.unwrap_or(1.0),
            length: length.unwrap_or(1.0),
        },
        "WrapSphere" => WrapShape::Sphere {
            radius: radius.unwrap_or(0.05),
        },
        "WrapTorus" => {
            let inner = inner.unwrap_or(0.01);
            let outer = outer.unwrap_or(0.05);
            if outer <= inner {
                return Err(w.invalid(format!(
                    "the torus's outer_radius {outer} m must exceed its inner_radius {inner} m"
                )));
            }
            WrapShape::Torus { inner, outer }
        }
        _ => WrapShape::Ellipsoid {
            radii: radii.ok_or_else(|| OsimError::Missing {
                site: w.site(),
                missing: "dimensions".into(),
            })?,
        },
    };
    Ok(ReadSurface {
        name: w.name().to_string(),
        surface: WrapSurface {
            name: w.name().to_string(),
            body: 0,
            x_body_surface: Isometry3::from_parts(
                Translation3::from(translation),
                body_fixed_xyz(rotation),
            ),
            shape,
            quadrant,
            active,
        },
    })
}

/// OpenSim's quadrant names: "all" (or absent), or "x", "+x", "-x", … in either case.
fn read_quadrant(c: El) -> Result<Quadrant, OsimError> {
    let t = c.text();
    if matches!(t.as_str(), "all" | "ALL" | "All" | "Unassigned") {
        return Ok(Quadrant::ALL);
    }
    let (sign, axis) = match t.strip_prefix('-') {
        Some(rest) => (-1, rest),
        None => (1, t.strip_prefix('+').unwrap_or(&t)),
    };
    let axis = match axis {
        "x" | "X" => 0,
        "y" | "Y" => 1,
        "z" | "Z" => 2,
        _ => {
            return Err(c.invalid(format!(
                "quadrant \"{t}\" is not all, x, +x, -x, y, +y, -y, z, +z or -z"
            )));
        }
    };
    Ok(Quadrant { axis, sign })
}

/// A `PathWrap` as read, its wrap object still a name.
pub(super) struct RawPathWrap {
    pub site: Box<Site>,
    pub wrap: PathWrap,
    pub surface_name: String,
    /// Number of points of the path (to check the range).
    pub n_points: usize,
}

/// One `PathWrap` of muscle `muscle` (its path's points not yet counted).
pub(super) fn read_path_wrap(
    w: El,
    ctx: &mut Ctx,
    muscle: usize,
) -> Result<RawPathWrap, OsimError> {
    let (mut surface_name, mut method, mut range) = (None, WrapMethod::Hybrid, [-1, -1]);
    for c in w.children() {
        match c.tag() {
            "wrap_object" => surface_name = Some(c.text()),
            "method" => {
                method = match c.text().as_str() {
                    "hybrid" | "Hybrid" | "HYBRID" | "Unassigned" => WrapMethod::Hybrid,
                    "midpoint" | "Midpoint" | "MIDPOINT" => WrapMethod::Midpoint,
                    "axial" | "Axial" | "AXIAL" => {
                        return Err(
                            c.unsupported("the axial wrap method (hybrid and midpoint are)")
                        );
                    }
                    t => {
                        return Err(
                            c.invalid(format!("method \"{t}\" is not hybrid, midpoint or axial"))
                        );
                    }
                }
            }
            "range" => {
                let v = c.f64_n(2, "two integers (first and last path point)")?;
                if v.iter().any(|x| x.fract() != 0.0 || x.abs() > 1e6) {
                    return Err(c.invalid("the range must be two integers"));
                }
                range = [v[0] as i32, v[1] as i32];
            }
            _ => ctx.display_or_unsupported(c, "<PathWrap>")?,
        }
    }
    let surface_name = surface_name.ok_or_else(|| OsimError::Missing {
        site: w.site(),
        missing: "wrap_object".into(),
    })?;
    Ok(RawPathWrap {
        site: w.site(),
        wrap: PathWrap {
            name: w.name().to_string(),
            muscle,
            surface: 0,
            method,
            range,
        },
        surface_name,
        n_points: 0,
    })
}

/// The model's wrapping: surfaces on their bodies, the muscles' path wraps on their surfaces;
/// and the ligaments' path wraps, on the same surfaces, in the order given.
pub(super) fn resolve(
    raw: Vec<RawSurface>,
    raw_wraps: Vec<RawPathWrap>,
    raw_other_wraps: Vec<RawPathWrap>,
    tree: &Tree,
    model_el: El,
    unsupported: &mut Vec<(String, OsimError)>,
) -> Result<(Wrapping, Vec<PathWrap>), OsimError> {
    let mut surfaces = Vec::with_capacity(raw.len());
    for r in raw {
        let body = tree.body(&r.owner).ok_or_else(|| OsimError::Invalid {
            site: Box::new(Site {
                line: r.line,
                element: "WrapObject".into(),
                name: r.name.clone(),
                ..*model_el.site()
            }),
            message: format!("its body \"{}\" is not part of the model's tree", r.owner),
        })?;
        surfaces.push(WrapSurface { body, ..r.surface });
    }
    let path_wraps = resolve_wraps(raw_wraps, &surfaces, unsupported)?;
    let other = resolve_wraps(raw_other_wraps, &surfaces, unsupported)?;
    Ok((
        Wrapping {
            surfaces,
            path_wraps,
        },
        other,
    ))
}

/// Path wraps on their surfaces, their ranges checked.
fn resolve_wraps(
    raw_wraps: Vec<RawPathWrap>,
    surfaces: &[WrapSurface],
    unsupported: &mut Vec<(String, OsimError)>,
) -> Result<Vec<PathWrap>, OsimError> {
    let mut path_wraps = Vec::with_capacity(raw_wraps.len());
    for w in raw_wraps {
        let Some(surface) = surfaces.iter().position(|s| s.name == w.surface_name) else {
            // A surface of an unsupported type: its own error.
            if let Some(k) = unsupported.iter().position(|u| u.0 == w.surface_name) {
                return Err(unsupported.swap_remove(k).1);
            }
            return Err(OsimError::UnresolvedSocket {
                site: w.site.clone(),
                path: w.surface_name.clone(),
                target: "wrap object",
            });
        };
        let n = w.n_points as i32;
        if w.wrap.range.iter().any(|&r| r > n)
            || (w.wrap.range[0] >= 1 && w.wrap.range[1] >= 1 && w.wrap.range[0] > w.wrap.range[1])
        {
            return Err(OsimError::Invalid {
                site: w.site,
                message: format!(
                    "range {} {} is not within the path's {n} points (1-based; below 1 means \
                     the first or last point)",
                    w.wrap.range[0], w.wrap.range[1]
                ),
            });
        }
        path_wraps.push(PathWrap { surface, ..w.wrap });
    }
    Ok(path_wraps)
}
