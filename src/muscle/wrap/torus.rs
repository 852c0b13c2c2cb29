//! `WrapTorus`: the torus about the surface frame's z axis swept by a tube of radius `r` (m, the
//! `inner_radius`) along the circle of radius `R` (m, the `outer_radius`) in the xy plane.
//!
//! OpenSim 4.6 does not wrap over the torus itself. It finds a point c of the centre circle near
//! the segment, puts there a cylinder of radius r along the circle's tangent (10 km long), with
//! the quadrant that keeps the path on the side facing the torus axis (the hole), and wraps over
//! that cylinder ([`super::cylinder`], the multi-wrap refinement as for any cylinder). So the
//! length is a helix on that one cylinder, not a curve on the torus.
//!
//! c comes from a one-dimensional Levenberg–Marquardt search (MINPACK's `lmdif` with OpenSim's
//! settings: start at the segment's end, trust region factor 0.2, forward-difference slope with a
//! fixed step of 1e-5 m, stop when the trust radius falls below 1e-4 of the scaled parameter or
//! the reduction of the squared residual below 1e-4) along the segment's line for a zero of
//! `g(u) = 2(p₁·n) + 2u − 4R·ρ'(u)`, ρ(u) the distance of the line's point from the torus axis.
//! That is the stationary point of the distance to a circle of radius 2R, not R (OpenSim's
//! residual carries a factor 2 too many); reproduced as OpenSim computes it. It is run from each
//! end; the candidate nearer the true circle (radius R) wins, and c is its projection onto the
//! circle. Where the residual has a zero the search converges to it to ~1e-10 m; where it has
//! none it stops where its steps lead, so those are `lmdif`'s own, `lmpar`'s parameter search
//! included (an exact one-dimensional step instead left ECU and ECRL up to 2.8e-7 and 2.8e-6 m
//! from OpenSim).
//!
//! OpenSim's torus reports every segment as wrapped, even when the cylinder does not wrap: such a
//! wrap has no tangent points and never lengthens the path, but it counts as wrapped for the
//! wrap-order rule of [`super::path`] ([`Outcome::Reported`]).

use nalgebra::{Matrix3, Vector3};

use super::{Outcome, Wrap, cylinder, normalize_or_zero};
use crate::model::Quadrant;

/// OpenSim's `CYL_LENGTH`: the cylinder at c (m).
const CYLINDER_LENGTH: f64 = 10000.0;
/// The cylinder's quadrant: +x of its frame, towards the torus axis.
const TOWARDS_AXIS: Quadrant = Quadrant { axis: 0, sign: 1 };

/// Wraps `p1 → p2` (m, surface frame) over the torus of tube radius `inner` and centre-circle
/// radius `outer` (m) (OpenSim's quadrant of a torus is always `all` in practice; a constrained
/// one only restricts which candidate of c may be taken).
pub fn wrap(
    inner: f64,
    outer: f64,
    quadrant: Quadrant,
    single_wrap: bool,
    p1: &Vector3<f64>,
    p2: &Vector3<f64>,
) -> Outcome {
    let Some(c) = closest_circle_point(outer, quadrant, p1, p2) else {
        return Outcome::NoWrap;
    };
    // The cylinder's frame: x from c towards the axis, y = −z of the torus, z = x × y (along the
    // circle's tangent); its origin is c. `rows` maps torus axes to cylinder axes.
    let (x_axis, _) = normalize_or_zero(&(-c));
    let y_axis = Vector3::new(0.0, 0.0, -1.0);
    let z_axis = x_axis.cross(&y_axis);
    let rows = Matrix3::from_rows(&[x_axis.transpose(), y_axis.transpose(), z_axis.transpose()]);
    let origin = rows * (-c);
    let to_cylinder = |p: &Vector3<f64>| rows * p + origin;
    let to_torus = |p: &Vector3<f64>| rows.transpose() * (p - origin);
    match cylinder::wrap(
        inner,
        CYLINDER_LENGTH,
        TOWARDS_AXIS,
        single_wrap,
        &to_cylinder(p1),
        &to_cylinder(p2),
    ) {
        Outcome::Wrapped(w) | Outcome::Mandatory(w) => Outcome::Wrapped(Wrap {
            r1: to_torus(&w.r1),
            r2: to_torus(&w.r2),
            length: w.length,
        }),
        _ => Outcome::Reported,
    }
}

/// The point c of the circle of `radius` (m) about the z axis nearest the line through `p1` and
/// `p2`, as OpenSim's `WrapTorus::findClosestPoint` finds it; `None` when a constrained quadrant
/// rejects both candidates.
fn closest_circle_point(
    radius: f64,
    quadrant: Quadrant,
    p1: &Vector3<f64>,
    p2: &Vector3<f64>,
) -> Option<Vector3<f64>> {
    let candidate = |from: &Vector3<f64>, to: &Vector3<f64>| {
        let n = (to - from) / (to - from).norm();
        let u = minimise_along_line(from, &n, radius);
        let a = from + n * u;
        let rho = (a.x * a.x + a.y * a.y).sqrt();
        let distance =
            (a.x * a.x + a.y * a.y + a.z * a.z + radius * radius - 2.0 * radius * rho).sqrt();
        (a, distance)
    };
    let (a1, d1) = candidate(p1, p2);
    let (a2, d2) = candidate(p2, p1);
    let first = if quadrant.sign != 0 {
        let on = |a: &Vector3<f64>| super::dsign(a[quadrant.axis]) == quadrant.sign;
        match (on(&a1), on(&a2)) {
            (true, true) => d1 < d2,
            (true, false) => true,
            (false, true) => false,
            (false, false) => return None,
        }
    } else {
        d1 < d2
    };
    let a = if first { a1 } else { a2 };
    let rho = (a.x * a.x + a.y * a.y).sqrt();
    Some(Vector3::new(a.x * radius / rho, a.y * radius / rho, 0.0))
}

/// OpenSim's residual along the line `p + u·n` (unit `n`) for a circle of `radius` (m).
fn residual(p: &Vector3<f64>, n: &Vector3<f64>, radius: f64, u: f64) -> f64 {
    let c2 = 2.0 * (p.x * n.x + p.y * n.y + p.z * n.z);
    let c3 = p.x * n.x + p.y * n.y;
    let c4 = n.x * n.x + n.y * n.y;
    let c5 = p.x * p.x + p.y * p.y;
    c2 + 2.0 * u
        - 2.0 * radius * (2.0 * c4 * u + 2.0 * c3) / (u * u * c4 + 2.0 * c3 * u + c5).sqrt()
}

/// The zero of [`residual`] that MINPACK's `lmdif` reaches from u = 0 with OpenSim's settings
/// (m along the line), or where it stops when the residual has no zero within reach.
///
/// With one variable and one residual, `lmdif`'s QR factorisation is the slope J itself, and the
/// Levenberg–Marquardt step for a parameter λ is −J·f/(J² + λ·D²), D the scale (the largest |J|
/// met). The trust region, its updates and the stopping tests are `lmdif`'s, and λ is found as
/// `lmpar` finds it (bounds and Newton corrections until the scaled step is within 10 % of the
/// radius, at most 10 tries), because where the residual has no zero the point it stops at
/// depends on those steps.
fn minimise_along_line(p: &Vector3<f64>, n: &Vector3<f64>, radius: f64) -> f64 {
    const FACTOR: f64 = 0.2;
    const TOLERANCE: f64 = 1e-4;
    const SLOPE_STEP: f64 = 1e-5;
    const MAX_EVALUATIONS: usize = 500;
    const MACHINE_EPSILON: f64 = 1.2e-16;
    let g = |u: f64| residual(p, n, radius, u);
    let mut x = 0.0;
    let mut f = g(x);
    let mut fnorm = f.abs();
    let mut evaluations = 1;
    let mut par = 0.0;
    let (mut delta, mut diag, mut xnorm) = (0.0, 0.0, 0.0);
    let mut first = true;
    loop {
        let jacobian = (g(x + SLOPE_STEP) - f) / SLOPE_STEP;
        let column_norm = jacobian.abs();
        if first {
            diag = if column_norm == 0.0 { 1.0 } else { column_norm };
            xnorm = (diag * x).abs();
            delta = FACTOR * xnorm;
            // OpenSim's edit of lmdif: a small initial radius is replaced by the factor.
            if delta.abs() <= 1e-4 {
                delta = FACTOR;
            }
        }
        // The scaled gradient's cosine is 1 for one residual unless the residual vanishes.
        if fnorm == 0.0 {
            return x;
        }
        diag = diag.max(column_norm);
        loop {
            let step;
            (step, par) = levenberg_marquardt_step(jacobian, f, diag, delta, par);
            let trial = x + step;
            let pnorm = (diag * step).abs();
            if first {
                delta = delta.min(pnorm);
            }
            let f1 = g(trial);
            evaluations += 1;
            let fnorm1 = f1.abs();
            let actual = if 0.1 * fnorm1 < fnorm {
                1.0 - (fnorm1 / fnorm).powi(2)
            } else {
                -1.0
            };
            let t1 = (jacobian * step).abs() / fnorm;
            let t2 = par.sqrt() * pnorm / fnorm;
            let predicted = t1 * t1 + t2 * t2 / 0.5;
            let directional = -(t1 * t1 + t2 * t2);
            let ratio = if predicted != 0.0 {
                actual / predicted
            } else {
                0.0
            };
            if ratio <= 0.25 {
                let mut temp = if actual >= 0.0 {
                    0.5
                } else {
                    0.5 * directional / (directional + 0.5 * actual)
                };
                if 0.1 * fnorm1 >= fnorm || temp < 0.1 {
                    temp = 0.1;
                }
                delta = temp * delta.min(pnorm / 0.1);
                par /= temp;
            } else if par == 0.0 || ratio >= 0.75 {
                delta = pnorm / 0.5;
                par *= 0.5;
            }
            if ratio >= 1e-4 {
                x = trial;
                f = f1;
                xnorm = (diag * x).abs();
                fnorm = fnorm1;
                first = false;
            }
            let small = |tolerance: f64| {
                actual.abs() <= tolerance && predicted <= tolerance && 0.5 * ratio <= 1.0
            };
            if small(TOLERANCE)
                || delta <= TOLERANCE * xnorm
                || evaluations >= MAX_EVALUATIONS
                || small(MACHINE_EPSILON)
                || delta <= MACHINE_EPSILON * xnorm
            {
                return x;
            }
            if ratio >= 1e-4 {
                break;
            }
        }
    }
}

/// `lmpar` for one variable: the step (m) and the parameter λ for slope `j`, residual `f`, scale
/// `d` and trust radius `delta`, starting from `par`.
fn levenberg_marquardt_step(j: f64, f: f64, d: f64, delta: f64, par: f64) -> (f64, f64) {
    const DWARF: f64 = 1.0e-38;
    let gauss_newton = -f / j;
    let mut dxnorm = (d * gauss_newton).abs();
    let mut fp = dxnorm - delta;
    if fp <= 0.1 * delta {
        return (gauss_newton, 0.0);
    }
    // Lower bound from the Newton step of φ(λ) = |D·x(λ)| − Δ at λ = 0, upper from the gradient.
    let temp = d / j.abs();
    let mut lower = fp / delta / temp / temp;
    let gnorm = (j * f).abs() / d;
    let mut upper = gnorm / delta;
    if upper == 0.0 {
        upper = DWARF / delta.min(0.1);
    }
    let mut par = par.max(lower).min(upper);
    if par == 0.0 {
        par = gnorm / dxnorm;
    }
    let mut step;
    let mut tries = 0;
    loop {
        tries += 1;
        if par == 0.0 {
            par = DWARF.max(0.001 * upper);
        }
        let denominator = j * j + par * d * d;
        step = -j * f / denominator;
        dxnorm = (d * step).abs();
        let previous = fp;
        fp = dxnorm - delta;
        if fp.abs() <= 0.1 * delta
            || (lower == 0.0 && fp <= previous && previous < 0.0)
            || tries == 10
        {
            return (step, par);
        }
        let temp = d / denominator.sqrt();
        let correction = fp / delta / temp / temp;
        if fp > 0.0 {
            lower = lower.max(par);
        }
        if fp < 0.0 {
            upper = upper.min(par);
        }
        par = lower.max(par + correction);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The search finds the zero of OpenSim's residual (the stationary point of the distance to
    /// the circle of twice the radius), to far below the lengths' tolerance.
    #[test]
    fn the_search_reaches_a_zero_of_the_residual() {
        let p = Vector3::new(0.03, 0.01, -0.05);
        let n = Vector3::new(-0.2, 0.1, 1.0).normalize();
        let u = minimise_along_line(&p, &n, 0.02);
        assert!(residual(&p, &n, 0.02, u).abs() < 1e-9, "{u}");
        // By hand: the squared distance to the circle of radius 2R is stationary there.
        let d2 = |u: f64| {
            let a = p + n * u;
            let rho = (a.x * a.x + a.y * a.y).sqrt();
            a.norm_squared() + 0.04 * 0.04 - 2.0 * 0.04 * rho
        };
        let h = 1e-6;
        assert!(((d2(u + h) - d2(u - h)) / (2.0 * h)).abs() < 1e-8);
    }

    /// A segment through the hole along the axis, offset towards +x: it wraps over the tube on
    /// the side of the hole, a helix on the cylinder at c = (R, 0, 0) of radius r; seen along the
    /// tangent (y) it is the planar tangent construction in the xz plane.
    #[test]
    fn a_segment_through_the_hole_wraps_the_inner_side_of_the_tube() {
        let (r, big) = (0.01, 0.03);
        let h = 0.005;
        // In the plane y = 0: from (R − r + h… ) past the tube's inner side at x = R − r.
        let p1 = Vector3::new(big - r + h - 0.0, 0.0, -0.1);
        let p2 = Vector3::new(big - r + h, 0.0, 0.1);
        let w = wrap(r, big, Quadrant::ALL, true, &p1, &p2);
        let Outcome::Wrapped(w) = w else {
            panic!("{w:?}")
        };
        // The planar construction about the tube's centre (R, 0, 0), ends at ±0.1 along z and
        // r − h inside the tube's centre line towards the axis.
        let (_, _, arc, tangent) = super::super::planar_wrap_by_hand(r, 0.1, r - h);
        assert!((w.length - arc).abs() < 1e-9, "{} vs {arc}", w.length);
        assert!(((w.r1 - p1).norm() - tangent).abs() < 1e-9);
        // On the tube, on the hole's side of its centre line.
        for t in [w.r1, w.r2] {
            assert!(((t - Vector3::new(big, 0.0, 0.0)).norm() - r).abs() < 1e-9);
            assert!(t.x < big);
        }
    }

    #[test]
    fn a_segment_away_from_the_tube_is_reported_but_not_wrapped() {
        let p1 = Vector3::new(0.0, 0.0, -0.1);
        let p2 = Vector3::new(0.001, 0.0, 0.1);
        assert_eq!(
            wrap(0.01, 0.03, Quadrant::ALL, true, &p1, &p2),
            Outcome::Reported
        );
    }
}
