//! OpenSim `BushingForce` (Simbody `Force::LinearBushing`): a linear spring–damper between a
//! frame F on body 1 and a frame M on body 2.
//!
//! The bushing's coordinates are the body-fixed x-y-z Euler angles of M in F, `θ`, and the
//! position of M's origin in F, `p`. Their rates come from the relative angular velocity through
//! the Euler kinematic matrix, `θ̇ = N(θ) ω_FM` (ω in M), and `ṗ` (in F). The generalized force
//! `f = −(k∘[θ; p] + c∘[θ̇; ṗ])` becomes a moment `Nᵀ f_θ` (in M) and a force `f_p` (in F) on
//! body 2 at M's origin, and the opposite on body 1 at the same point. This is the same mapping
//! Simbody uses (its source states it as `moment = ~N · qforce`), written out here.
//!
//! The HYOID neck has one rotational bushing per cervical joint (docs/models.md §4.4).

use nalgebra::{Matrix3, Vector3};

use crate::model::Model;
use crate::spatial::SpatialForce;

use super::DynamicsError;
use super::bushing_model::BushingModel;
use super::generalized::generalized_forces_core;
use super::kinematics::ensure_velocities;
use super::workspace::{DynamicsWorkspace, check_len};

/// Body-fixed x-y-z Euler angles (R = Rx(θ₀)·Ry(θ₁)·Rz(θ₂)) of a rotation matrix (rad).
pub fn body_fixed_xyz(r: &Matrix3<f64>) -> Vector3<f64> {
    body_fixed_xyz_of([r[(0, 0)], r[(0, 1)], r[(0, 2)], r[(1, 2)], r[(2, 2)]])
}

/// [`body_fixed_xyz`] from the only entries it reads, `[r₀₀, r₀₁, r₀₂, r₁₂, r₂₂]`.
#[inline]
fn body_fixed_xyz_of([r00, r01, r02, r12, r22]: [f64; 5]) -> Vector3<f64> {
    let sb = r02.clamp(-1.0, 1.0);
    let b = sb.atan2((r00 * r00 + r01 * r01).sqrt());
    let a = (-r12).atan2(r22);
    let c = (-r01).atan2(r00);
    Vector3::new(a, b, c)
}

/// Entry (i, j) of `aᵀ·b`, summed as nalgebra's `a.tr_mul(b)` does (column i of a dotted with
/// column j of b: `(a₀ᵢb₀ⱼ + a₁ᵢb₁ⱼ) + a₂ᵢb₂ⱼ`).
#[inline]
fn tr_mul_entry(a: &Matrix3<f64>, b: &Matrix3<f64>, i: usize, j: usize) -> f64 {
    a[(0, i)] * b[(0, j)] + a[(1, i)] * b[(1, j)] + a[(2, i)] * b[(2, j)]
}

/// N(θ) with θ̇ = N ω, ω the angular velocity in the rotated (body) frame, for body-fixed x-y-z
/// angles. Singular at θ₁ = ±90°.
pub fn body_fixed_xyz_n(theta: &Vector3<f64>) -> Matrix3<f64> {
    let (sb, cb) = theta[1].sin_cos();
    let (sc, cc) = theta[2].sin_cos();
    let cb = if cb.abs() < 1e-12 {
        1e-12f64.copysign(cb)
    } else {
        cb
    };
    Matrix3::new(
        cc / cb,
        -sc / cb,
        0.0,
        sc,
        cc,
        0.0,
        -sb * cc / cb,
        sb * sc / cb,
        1.0,
    )
}

/// Bushing forces at (q, q̇): the wrench on every body into `ws.bushing_wrench` (ground
/// coordinates about the ground origin), and the equivalent generalized forces `tau_passive`
/// (N·m or N) (full coordinate vector, overwritten).
pub fn bushing_forces(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    ws: &mut DynamicsWorkspace,
    tau_passive: &mut [f64],
) -> Result<(), DynamicsError> {
    ws.check_model(model)?;
    let n = ws.n_coordinates();
    check_len("q", q.len(), n)?;
    check_len("qd", qd.len(), n)?;
    check_len("tau_passive", tau_passive.len(), n)?;
    ensure_velocities(ws, q, qd);
    for w in ws.bushing_wrench.iter_mut() {
        *w = SpatialForce::zero();
    }
    for bm in &ws.bushings {
        let (f1, f2) = bushing_wrenches(bm, ws);
        ws.bushing_wrench[bm.body1] += f1;
        ws.bushing_wrench[bm.body2] += f2;
    }
    let DynamicsWorkspace {
        joints,
        joint_kinematics,
        subtree_wrench,
        bushing_wrench,
        ..
    } = ws;
    generalized_forces_core(
        joints,
        joint_kinematics,
        bushing_wrench,
        subtree_wrench,
        tau_passive,
    );
    Ok(())
}

/// The wrenches (body 1, body 2) in ground coordinates about the ground origin.
fn bushing_wrenches(bm: &BushingModel, ws: &DynamicsWorkspace) -> (SpatialForce, SpatialForce) {
    let x_g_b1 = &ws.x_ground_body[bm.body1];
    let x_g_b2 = &ws.x_ground_body[bm.body2];
    // Composing with an identity frame gives the body pose itself (1·x + 0·y + 0·z = x), so
    // the pose is borrowed, not copied.
    let (composed_f, composed_m);
    let x_g_f = if bm.f_is_body1 {
        x_g_b1
    } else {
        composed_f = x_g_b1.compose(&bm.x_body1_f);
        &composed_f
    };
    let x_g_m = if bm.m_is_body2 {
        x_g_b2
    } else {
        composed_m = x_g_b2.compose(&bm.x_body2_m);
        &composed_m
    };
    // R_FM = R_Fᵀ·R_M, only the five entries the angles read.
    let (r_f, r_m) = (&x_g_f.rotation, &x_g_m.rotation);
    let theta = body_fixed_xyz_of([
        tr_mul_entry(r_f, r_m, 0, 0),
        tr_mul_entry(r_f, r_m, 0, 1),
        tr_mul_entry(r_f, r_m, 0, 2),
        tr_mul_entry(r_f, r_m, 1, 2),
        tr_mul_entry(r_f, r_m, 2, 2),
    ]);
    // Velocities relative to ground, in ground axes, of the two frames' origins.
    let w1 = x_g_b1.transform_vector(&ws.v_body[bm.body1].angular);
    let w2 = x_g_b2.transform_vector(&ws.v_body[bm.body2].angular);
    let w_fm_m = x_g_m.rotation.tr_mul(&(w2 - w1));
    let n = body_fixed_xyz_n(&theta);
    let thetad = n * w_fm_m;
    let f_rot = -(bm.k_rot.component_mul(&theta) + bm.c_rot.component_mul(&thetad));
    let moment_g = x_g_m.rotation * n.tr_mul(&f_rot);
    let on_2 = if bm.translational {
        let p_fm_g = x_g_m.translation - x_g_f.translation;
        let p_f_m = x_g_f.rotation.tr_mul(&p_fm_g);
        let v_fo = ws.point_velocity_in_ground(bm.body1, &bm.x_body1_f.translation);
        let v_mo = ws.point_velocity_in_ground(bm.body2, &bm.x_body2_m.translation);
        let pdot_f = x_g_f.rotation.tr_mul(&(v_mo - v_fo - w1.cross(&p_fm_g)));
        let f_tr = -(bm.k_trans.component_mul(&p_f_m) + bm.c_trans.component_mul(&pdot_f));
        let force_g = x_g_f.rotation * f_tr;
        SpatialForce::new(moment_g + x_g_m.translation.cross(&force_g), force_g)
    } else {
        SpatialForce::new(moment_g, Vector3::zeros())
    };
    (-on_2, on_2)
}
