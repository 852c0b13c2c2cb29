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
        Ok(self.assemble(kin.cos_pennation, [f_l, f_v, f_pe], capacity))
    }

    /// The bounds from the curve values `[f_L, f_V, f_PE]` (floored as in
    /// [`Self::force_bounds`]) at the fibre's `cos_pennation` (1), with a valid `capacity` (1).
    #[inline]
    fn assemble(&self, cos_pennation: f64, curves: [f64; 3], capacity: f64) -> ForceBounds {
        let [f_l, f_v, f_pe] = curves;
        let scale = self.max_isometric_force * cos_pennation;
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

/// Muscles per block of [`compute_bounds_in_passes`]: eight lanes are four SSE2 pairs, enough
/// independent chains to keep the floating-point units busy, and a block's values (about 1 kB)
/// stay in registers and on the stack.
const BLOCK: usize = 8;

/// [`compute_bounds`] in passes over blocks of eight muscles (`BLOCK`; the muscles left over
/// one at a time): the fibre states, the curves' exponents and logarithm arguments, every
/// exponential (four per muscle) and logarithm, then the curves and the bounds. Each pass goes
/// lane by lane over the block with no branch and a length fixed at compile time, which the
/// compiler vectorises ([`super::elementary`]); a block's values never leave the stack, where
/// passes over all muscles stored and re-read 13 values per muscle in buffers that the rest of
/// the step had evicted from the cache. The same arithmetic per muscle as
/// [`HillMuscle::bounds`], so the same bits, and the same first error (the blocks before it are
/// written). Allocates only when it fails.
pub fn compute_bounds_in_passes(
    muscles: &[HillMuscle],
    l_mt: &[f64],
    v_mt: &[f64],
    capacity: &[f64],
    out: &mut [ForceBounds],
) -> Result<(), HillError> {
    let n = muscles.len();
    check_lengths(n, l_mt, v_mt, capacity, out)?;
    let (muscle_blocks, muscles_left) = muscles.as_chunks::<BLOCK>();
    let (l_blocks, l_left) = l_mt.as_chunks::<BLOCK>();
    let (v_blocks, v_left) = v_mt.as_chunks::<BLOCK>();
    let (c_blocks, c_left) = capacity.as_chunks::<BLOCK>();
    let (out_blocks, out_left) = out.as_chunks_mut::<BLOCK>();
    let blocks = muscle_blocks.iter().zip(l_blocks).zip(v_blocks);
    for (((m, l), v), (c, o)) in blocks.zip(c_blocks.iter().zip(out_blocks)) {
        bounds_lanes(m, l, v, c, o)?;
    }
    let left = muscles_left.iter().zip(l_left).zip(v_left);
    for (((m, l), v), (c, o)) in left.zip(c_left.iter().zip(out_left)) {
        use std::array::{from_mut, from_ref};
        bounds_lanes(
            from_ref(m),
            from_ref(l),
            from_ref(v),
            from_ref(c),
            from_mut(o),
        )?;
    }
    Ok(())
}

/// The bounds of `N` muscles, lane by lane: [`HillMuscle::fibre_kinematics`] branch-free (both
/// of its cases computed, the slack one selected), then the curves and [`HillMuscle::assemble`].
#[inline(always)]
fn bounds_lanes<const N: usize>(
    muscles: &[HillMuscle; N],
    l_mt: &[f64; N],
    v_mt: &[f64; N],
    capacity: &[f64; N],
    out: &mut [ForceBounds; N],
) -> Result<(), HillError> {
    // The checks of `fibre_kinematics` and `force_bounds`, without a branch per muscle.
    let mut valid = true;
    for j in 0..N {
        let c = capacity[j];
        valid &= l_mt[j].is_finite() & v_mt[j].is_finite() & (0.0..=1.0).contains(&c);
    }
    if !valid {
        return Err(first_error(muscles, l_mt, v_mt, capacity));
    }
    let mut norm_length = [0.0; N];
    let mut norm_velocity = [0.0; N];
    let mut cos_pennation = [0.0; N];
    for j in 0..N {
        let h = &muscles[j];
        let along = l_mt[j] - h.tendon_slack_length;
        let slack = along <= 0.0;
        let length = (along * along + h.fiber_width * h.fiber_width).sqrt();
        let cos = along / length;
        let velocity = v_mt[j] * cos;
        let length = if slack { h.fiber_width } else { length };
        norm_length[j] = length / h.optimal_fiber_length;
        let v = velocity / h.max_contraction_velocity;
        norm_velocity[j] = if slack { 0.0 } else { v };
        cos_pennation[j] = if slack { 0.0 } else { cos };
    }
    let mut exponentials = [[0.0; N]; 4];
    let mut logarithms = [0.0; N];
    for j in 0..N {
        let l = norm_length[j];
        let [a, b, c] = curves::active_force_length_exponents(l);
        exponentials[0][j] = a;
        exponentials[1][j] = b;
        exponentials[2][j] = c;
        exponentials[3][j] = curves::passive_exponent(l);
        logarithms[j] = curves::force_velocity_log_argument(norm_velocity[j]);
    }
    for row in &mut exponentials {
        elementary::exp_lanes(row);
    }
    elementary::ln_lanes(&mut logarithms);
    for j in 0..N {
        let e = [exponentials[0][j], exponentials[1][j], exponentials[2][j]];
        let f_l = curves::active_force_length_from_exponentials(e);
        let f_v = curves::force_velocity_from_logarithm(norm_velocity[j], logarithms[j]);
        let f_pe = curves::passive_force_length_from_exponential(exponentials[3][j]);
        let values = [f_l, f_v.max(0.0), f_pe.max(0.0)];
        out[j] = muscles[j].assemble(cos_pennation[j], values, capacity[j]);
    }
    Ok(())
}

/// The error [`compute_bounds`] returns for the first muscle with a bad input.
#[cold]
#[inline(never)]
fn first_error(muscles: &[HillMuscle], l_mt: &[f64], v_mt: &[f64], capacity: &[f64]) -> HillError {
    for (i, h) in muscles.iter().enumerate() {
        if let Err(e) = h.bounds(l_mt[i], v_mt[i], capacity[i]) {
            return e;
        }
    }
    unreachable!("a block with a bad input has a muscle whose bounds fail")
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
