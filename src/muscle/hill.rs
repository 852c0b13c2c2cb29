//! Rigid-tendon Hill muscle (Michaud et al. 2023, §2.3, eqs. 3–8 and 21) with the De Groote 2016
//! curves of [`super::curves`].
//!
//! With a rigid tendon the fibre state follows from the musculotendon length and speed alone:
//! the tendon keeps its slack length l_Ts, and pennation keeps the fibre's thickness constant
//! (the parallelogram model): `w = l_opt·sin α_opt`, `l_M = √((l_MT − l_Ts)² + w²)`,
//! `cos α = (l_MT − l_Ts)/l_M`, `v_M = v_MT·cos α` — as OpenSim's `DeGrooteFregly2016Muscle` with
//! `ignore_tendon_compliance` does.
//!
//! Forces along the tendon (eq. 3–5): `F = (a·f_L·f_V + f_PE)·F0·cos α`. With activation a ∈
//! [a_min, 1] and a fatigue capacity c = 1 − M_F that scales only the contractile part (eq. 21):
//! `F_min = (min(a_min, c)·f_L·f_V + f_PE)·F0·cos α` (eq. 6 with a = a_min instead of 0),
//! `F_max = (c·f_L·f_V + f_PE)·F0·cos α`, and the activation that produces a force F is
//! `a = (F/cos α − F0·f_PE)/(F0·f_L·f_V)` (eq. 8), relative to the fresh muscle.

use thiserror::Error;

use super::{curves, elementary};
use crate::model::Muscle;

/// What is wrong with a muscle's parameters or state, naming the muscle.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum HillError {
    /// A parameter is not finite or outside its allowed range.
    #[error("muscle {muscle}: {parameter} = {value} is outside its allowed range {range}")]
    Parameter {
        /// Muscle name.
        muscle: String,
        /// Parameter name.
        parameter: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, written out.
        range: &'static str,
    },
    /// A state input (length, speed, capacity) is not finite or out of range.
    #[error("muscle {muscle}: {quantity} = {value} is not finite or out of range")]
    State {
        /// Muscle name.
        muscle: String,
        /// Which input.
        quantity: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// Slices passed for a set of muscles differ in length.
    #[error("{what} has {got} entries, expected {expected} (one per muscle)")]
    Length {
        /// Which slice.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The number of muscles.
        expected: usize,
    },
}

/// The Hill parameters of one muscle, checked once.
#[derive(Debug, Clone, PartialEq)]
pub struct HillMuscle {
    /// Muscle name (for error messages).
    pub name: String,
    /// Maximum isometric force F0 (N).
    pub max_isometric_force: f64,
    /// Optimal fibre length l_opt (m).
    pub optimal_fiber_length: f64,
    /// Tendon slack length l_Ts (m) (the rigid tendon's length).
    pub tendon_slack_length: f64,
    /// Fibre thickness w = l_opt·sin α_opt, constant under pennation (m).
    pub fiber_width: f64,
    /// Maximum contraction velocity (m/s) (model value in l_opt/s times l_opt).
    pub max_contraction_velocity: f64,
    /// Lower bound on activation a_min (1).
    pub minimum_activation: f64,
}

/// Fibre length and velocity of a rigid-tendon muscle at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FibreKinematics {
    /// Fibre length l_M (m).
    pub length: f64,
    /// Fibre lengthening velocity v_M (m/s).
    pub velocity: f64,
    /// l̃ = l_M / l_opt (1).
    pub norm_length: f64,
    /// ṽ = v_M / (v_max·l_opt) (1).
    pub norm_velocity: f64,
    /// cos α, α the pennation angle (1).
    pub cos_pennation: f64,
}

/// The force range of one muscle at one instant, along the tendon.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForceBounds {
    /// Contractile force at full activation of the fresh muscle, F0·f_L·f_V·cos α (N).
    pub active_max: f64,
    /// Passive force F0·f_PE·cos α (N).
    pub passive: f64,
    /// Smallest force, at a = min(a_min, capacity) (N) (eq. 6).
    pub f_min: f64,
    /// Largest force, with fatigue (eq. 21) (N).
    pub f_max: f64,
}

impl ForceBounds {
    /// Musculotendon force (N) at activation `a` (1) (eq. 3–5).
    pub fn force_at_activation(&self, a: f64) -> f64 {
        self.passive + a * self.active_max
    }

    /// Activation (1) that produces musculotendon force `force` (N) (eq. 8), relative to the fresh
    /// muscle, clamped to [0, 1] against solver round-off; 0 if the muscle has no contractile
    /// force at this length and speed.
    pub fn activation(&self, force: f64) -> f64 {
        if self.active_max <= f64::MIN_POSITIVE {
            return 0.0;
        }
        ((force - self.passive) / self.active_max).clamp(0.0, 1.0)
    }
}

fn check(
    muscle: &str,
    parameter: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), HillError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(HillError::Parameter {
            muscle: muscle.to_string(),
            parameter,
            value,
            range,
        })
    }
}

impl HillMuscle {
    /// Checks and converts a model muscle's parameters. Whatever the muscle's OpenSim class, the
    /// De Groote 2016 curves are used.
    pub fn from_muscle(m: &Muscle) -> Result<Self, HillError> {
        let n = m.name.as_str();
        let f0 = m.max_isometric_force;
        check(n, "max_isometric_force", f0, f0 > 0.0, "(0, inf) N")?;
        let lo = m.optimal_fiber_length;
        check(n, "optimal_fiber_length", lo, lo > 0.0, "(0, inf) m")?;
        let lts = m.tendon_slack_length;
        check(n, "tendon_slack_length", lts, lts >= 0.0, "[0, inf) m")?;
        let alpha = m.pennation_angle_at_optimal;
        check(
            n,
            "pennation_angle_at_optimal",
            alpha,
            (0.0..std::f64::consts::FRAC_PI_2).contains(&alpha),
            "[0, pi/2) rad",
        )?;
        let vmax = m.max_contraction_velocity;
        check(
            n,
            "max_contraction_velocity",
            vmax,
            vmax > 0.0,
            "(0, inf) optimal fibre lengths/s",
        )?;
        let amin = m.minimum_activation;
        check(
            n,
            "minimum_activation",
            amin,
            (0.0..1.0).contains(&amin),
            "[0, 1)",
        )?;
        Ok(HillMuscle {
            name: m.name.clone(),
            max_isometric_force: f0,
            optimal_fiber_length: lo,
            tendon_slack_length: lts,
            fiber_width: lo * alpha.sin(),
            max_contraction_velocity: vmax * lo,
            minimum_activation: amin,
        })
    }

    /// Fibre length, velocity and pennation from musculotendon length `l_mt` (m) and lengthening
    /// speed `v_mt` (m/s) (rigid tendon, constant thickness).
    #[inline]
    pub fn fibre_kinematics(&self, l_mt: f64, v_mt: f64) -> Result<FibreKinematics, HillError> {
        if !l_mt.is_finite() {
            return Err(self.state_error("musculotendon length", l_mt));
        }
        if !v_mt.is_finite() {
            return Err(self.state_error("musculotendon speed", v_mt));
        }
        let along = l_mt - self.tendon_slack_length;
        if along <= 0.0 {
            // Shorter than its rigid tendon: the muscle is slack and can neither pull nor be
            // stretched (zero force bounds through cos α = 0). Reached when a head the muscles
            // cannot hold moves far (`FailureMode::HeadMoves`).
            let length = self.fiber_width;
            return Ok(FibreKinematics {
                length,
                velocity: 0.0,
                norm_length: length / self.optimal_fiber_length,
                norm_velocity: 0.0,
                cos_pennation: 0.0,
            });
        }
        // √(along² + w²) rather than `hypot` (half the instructions): lengths are far from
        // overflow, and the two differ by at most an ulp.
        let length = (along * along + self.fiber_width * self.fiber_width).sqrt();
        let cos_pennation = along / length;
        let velocity = v_mt * cos_pennation;
        Ok(FibreKinematics {
            length,
            velocity,
            norm_length: length / self.optimal_fiber_length,
            norm_velocity: velocity / self.max_contraction_velocity,
            cos_pennation,
        })
    }

    /// Force bounds at fibre state `kin` with fatigue capacity `capacity` = 1 − M_F (1) ∈ [0, 1].
    ///
    /// f_V is floored at 0 (beyond the maximum shortening speed a fibre cannot push) and f_PE at 0
    /// (below l̃ = 0.2 the curve would turn negative).
    #[inline]
    pub fn force_bounds(
        &self,
        kin: &FibreKinematics,
        capacity: f64,
    ) -> Result<ForceBounds, HillError> {
        if !(capacity.is_finite() && (0.0..=1.0).contains(&capacity)) {
            return Err(self.state_error("fatigue capacity", capacity));
        }
        let f_l = curves::active_force_length(kin.norm_length);
        let f_v = curves::force_velocity(kin.norm_velocity).max(0.0);
        let f_pe = curves::passive_force_length(kin.norm_length).max(0.0);
        Ok(self.assemble(kin, [f_l, f_v, f_pe], capacity))
    }

    /// The bounds from the curve values `[f_L, f_V, f_PE]` (floored as in
    /// [`Self::force_bounds`]) at `kin`, with a valid `capacity` (1).
    #[inline]
    fn assemble(&self, kin: &FibreKinematics, curves: [f64; 3], capacity: f64) -> ForceBounds {
        let [f_l, f_v, f_pe] = curves;
        let scale = self.max_isometric_force * kin.cos_pennation;
        let active_max = scale * f_l * f_v;
        let passive = scale * f_pe;
        let a_low = self.minimum_activation.min(capacity);
        ForceBounds {
            active_max,
            passive,
            f_min: passive + a_low * active_max,
            f_max: passive + capacity * active_max,
        }
    }

    /// [`Self::fibre_kinematics`] then [`Self::force_bounds`].
    ///
    /// Inlined into the caller's loop over the muscles (with its parts): the per-call frame and
    /// `Result` copies cost about a quarter of the arithmetic outside the exponentials.
    #[inline]
    pub fn bounds(&self, l_mt: f64, v_mt: f64, capacity: f64) -> Result<ForceBounds, HillError> {
        let kin = self.fibre_kinematics(l_mt, v_mt)?;
        self.force_bounds(&kin, capacity)
    }

    // The error constructors stay out of line: they allocate, and the step never takes them.
    #[cold]
    #[inline(never)]
    fn state_error(&self, quantity: &'static str, value: f64) -> HillError {
        HillError::State {
            muscle: self.name.clone(),
            quantity,
            value,
        }
    }
}

/// Per-muscle values between the passes of [`compute_bounds_in_passes`]; sized on first use.
#[derive(Debug, Clone, Default)]
pub struct BoundsScratch {
    kin: Vec<FibreKinematics>,
    /// Per muscle, f_L's three exponents and f_PE's, then their exponentials.
    exponentials: Vec<[f64; 4]>,
    /// Per muscle, the argument of f_V's logarithm, then the logarithm.
    logarithms: Vec<f64>,
    curves: Vec<[f64; 3]>,
}

/// [`compute_bounds`] in passes over all muscles: the fibre states first, then the curves'
/// exponents and logarithm arguments, then every exponential (four per muscle) in one loop and
/// every logarithm in another — branch-free loops the compiler vectorises
/// ([`super::elementary`]) — then the curves and the bounds. The same arithmetic per muscle as
/// [`HillMuscle::bounds`], so the same bits, and the same first error. Allocates only when
/// `scratch` is first sized, or when it fails.
pub fn compute_bounds_in_passes(
    muscles: &[HillMuscle],
    l_mt: &[f64],
    v_mt: &[f64],
    capacity: &[f64],
    scratch: &mut BoundsScratch,
    out: &mut [ForceBounds],
) -> Result<(), HillError> {
    let n = muscles.len();
    check_lengths(n, l_mt, v_mt, capacity, out)?;
    let rest = FibreKinematics {
        length: 0.0,
        velocity: 0.0,
        norm_length: 1.0,
        norm_velocity: 0.0,
        cos_pennation: 1.0,
    };
    scratch.kin.resize(n, rest);
    scratch.exponentials.resize(n, [0.0; 4]);
    scratch.logarithms.resize(n, 0.0);
    scratch.curves.resize(n, [0.0; 3]);
    for (i, h) in muscles.iter().enumerate() {
        scratch.kin[i] = h.fibre_kinematics(l_mt[i], v_mt[i])?;
        if !(capacity[i].is_finite() && (0.0..=1.0).contains(&capacity[i])) {
            return Err(h.state_error("fatigue capacity", capacity[i]));
        }
    }
    for ((e, g), k) in scratch
        .exponentials
        .iter_mut()
        .zip(scratch.logarithms.iter_mut())
        .zip(scratch.kin.iter())
    {
        let [a, b, c] = curves::active_force_length_exponents(k.norm_length);
        *e = [a, b, c, curves::passive_exponent(k.norm_length)];
        *g = curves::force_velocity_log_argument(k.norm_velocity);
    }
    for x in scratch.exponentials.as_flattened_mut() {
        *x = elementary::exp(*x);
    }
    for x in scratch.logarithms.iter_mut() {
        *x = elementary::ln(*x);
    }
    let values = scratch.exponentials.iter().zip(&scratch.logarithms);
    for ((c, k), (&[a, b, e, p], &g)) in scratch.curves.iter_mut().zip(&scratch.kin).zip(values) {
        c[0] = curves::active_force_length_from_exponentials([a, b, e]);
        c[1] = curves::force_velocity_from_logarithm(k.norm_velocity, g).max(0.0);
        c[2] = curves::passive_force_length_from_exponential(p).max(0.0);
    }
    for (i, o) in out.iter_mut().enumerate() {
        *o = muscles[i].assemble(&scratch.kin[i], scratch.curves[i], capacity[i]);
    }
    Ok(())
}

fn check_lengths(
    n: usize,
    l_mt: &[f64],
    v_mt: &[f64],
    capacity: &[f64],
    out: &[ForceBounds],
) -> Result<(), HillError> {
    for (what, got) in [
        ("l_mt", l_mt.len()),
        ("v_mt", v_mt.len()),
        ("capacity", capacity.len()),
        ("out", out.len()),
    ] {
        if got != n {
            return Err(HillError::Length {
                what,
                got,
                expected: n,
            });
        }
    }
    Ok(())
}

/// Hill parameters of every muscle of a model, in the model's order.
pub fn hill_muscles(muscles: &[Muscle]) -> Result<Vec<HillMuscle>, HillError> {
    muscles.iter().map(HillMuscle::from_muscle).collect()
}

/// Force bounds of every muscle: `out[i]` from `l_mt[i]` (m), `v_mt[i]` (m/s) and `capacity[i]`
/// (1). Allocates nothing unless it fails.
pub fn compute_bounds(
    muscles: &[HillMuscle],
    l_mt: &[f64],
    v_mt: &[f64],
    capacity: &[f64],
    out: &mut [ForceBounds],
) -> Result<(), HillError> {
    let n = muscles.len();
    check_lengths(n, l_mt, v_mt, capacity, out)?;
    for i in 0..n {
        out[i] = muscles[i].bounds(l_mt[i], v_mt[i], capacity[i])?;
    }
    Ok(())
}
