//! Load sharing on a model's generalized coordinates: the step's stage 5 around the solver.
//!
//! The rows of the problem are the reduced coordinates some muscle spans; the others (the
//! torso, which carries every neck muscle's origin and insertion) are driven by joint torques
//! equal to what they require, Zhou et al.'s joint torques where no muscle spans. Per step:
//! the problem from the required generalized forces, the muscles' reduced moment arms and their
//! force bounds; optionally the reserves' kinetic-energy metric ([`KineticMetric`]); the solve;
//! then the reserves, the generalized forces applied (Rᵀ·F on the rows, plus the reserves when
//! they act) and whether the muscles alone met the requirement.

use nalgebra::{DMatrix, DVector};

use super::{KineticMetric, LoadSharing, LoadSharingError};
use crate::muscle::hill::ForceBounds;

/// A row counts as held when its reserve is at most this fraction of the torque required there
/// (1) ...
pub const POSTURE_UNMET_FRACTION: f64 = 0.05;
/// ... plus this absolute allowance for round-off and near-zero requirements (N·m).
pub const POSTURE_UNMET_ALLOWANCE: f64 = 0.05;

/// The load sharing of one model, sized once; per step only values change.
#[derive(Debug)]
pub struct CoordinateSharing {
    sharing: LoadSharing,
    /// Reduced indices of the coordinates the muscles span (the problem's rows).
    rows: Vec<usize>,
    /// Reduced indices driven by joint torques directly.
    torque_rows: Vec<usize>,
    /// The reserves' kinetic-energy metric, when the reserves are not applied.
    metric: Option<KineticMetric>,
    /// Whether the reserves act on the body (else they only report what is missing).
    reserves_applied: bool,
    /// The reserve torque of each row this step (N·m).
    reserve: DVector<f64>,
    /// Generalized forces applied this step, reduced coordinates (N·m).
    applied: Vec<f64>,
    /// R·F on the rows this step (N·m).
    muscle_torque: DVector<f64>,
}

impl CoordinateSharing {
    /// Wraps `sharing` (built for `rows.len()` rows) for a model of `n_reduced` reduced
    /// coordinates. Without `reserves_applied` the reserves are measured in the kinetic-energy
    /// metric, which then needs the mass factor each step ([`Self::needs_mass_factor`]).
    pub fn new(
        sharing: LoadSharing,
        rows: Vec<usize>,
        torque_rows: Vec<usize>,
        n_reduced: usize,
        reserves_applied: bool,
    ) -> Self {
        let n_rows = rows.len();
        let n_muscles = sharing.problem().f_max.len();
        CoordinateSharing {
            sharing,
            metric: (!reserves_applied).then(|| KineticMetric::new(n_rows, n_muscles, n_reduced)),
            rows,
            torque_rows,
            reserves_applied,
            reserve: DVector::zeros(n_rows),
            applied: vec![0.0; n_reduced],
            muscle_torque: DVector::zeros(n_rows),
        }
    }

    /// Reduced indices of the rows.
    pub fn rows(&self) -> &[usize] {
        &self.rows
    }

    /// Whether [`Self::solve`] needs the lower Cholesky factor of the reduced mass matrix.
    pub fn needs_mass_factor(&self) -> bool {
        self.metric.is_some()
    }

    /// The solver, for its settings and problem values.
    pub fn load_sharing(&self) -> &LoadSharing {
        &self.sharing
    }

    /// Solves the step's problem: `required` generalized forces (reduced, N·m), the muscles'
    /// reduced moment arms `arms` (n_muscles × n_reduced, m), their `bounds`, and the mass
    /// factor when [`Self::needs_mass_factor`]. Returns whether every row's reserve is within
    /// [`POSTURE_UNMET_FRACTION`] of its requirement plus [`POSTURE_UNMET_ALLOWANCE`].
    pub fn solve(
        &mut self,
        required: &[f64],
        arms: &DMatrix<f64>,
        bounds: &[ForceBounds],
        mass_factor: Option<&DMatrix<f64>>,
    ) -> Result<bool, LoadSharingError> {
        {
            let p = self.sharing.problem_mut();
            for (row, &r) in self.rows.iter().enumerate() {
                p.tau[row] = required[r];
                // Row `row` of R is column r of the muscles' reduced moment arms (one checked
                // strided copy rather than an indexed, bounds-checked store per muscle).
                p.moment_arms.row_mut(row).tr_copy_from(&arms.column(r));
            }
            let f_min = p.f_min.as_mut_slice().iter_mut();
            for ((lo, hi), b) in f_min.zip(p.f_max.as_mut_slice()).zip(bounds) {
                *lo = b.f_min;
                *hi = b.f_max;
            }
        }
        // Warm-started: the fast solver recomputes its answer from the final active set, so a
        // warm and a cold start give bit-identical forces and restored FMU states continue
        // exactly (tests/fmi_cosim.rs, tests/load_sharing_fast_vs_clarabel.rs).
        if let Some(metric) = &mut self.metric {
            let factor = mass_factor
                .ok_or_else(|| LoadSharingError::Metric("the mass factor was not given".into()))?;
            metric.set_metric(factor, &self.rows)?;
            let p = self.sharing.problem_mut();
            metric.transform_rows(&mut p.moment_arms, &mut p.tau);
        }
        self.sharing.solve()?;
        let solution = self.sharing.solution();
        match &self.metric {
            Some(metric) => metric.reserves(&solution.reserve, &mut self.reserve),
            None => self.reserve.copy_from(&solution.reserve),
        }

        // Rᵀ F (muscles in order, as a row-by-row sum adds them); the torque rows have no
        // moment arms and are set below.
        self.applied.fill(0.0);
        let force = solution.force.as_slice();
        if self.metric.is_none() {
            // The problem's R holds these very arms: muscle by muscle down its columns, each
            // row's sum takes the same terms in the same order, with the rows side by side
            // (vector lanes) rather than one strided pass per row.
            let torque = self.muscle_torque.as_mut_slice();
            muscle_torque(self.sharing.problem().moment_arms.as_slice(), force, torque);
            for (&r, &t) in self.rows.iter().zip(torque.iter()) {
                self.applied[r] = t;
            }
        } else {
            let n_muscles = bounds.len();
            let arms_by_column = arms.as_slice();
            for &r in &self.rows {
                let column = &arms_by_column[r * n_muscles..(r + 1) * n_muscles];
                self.applied[r] = column
                    .iter()
                    .zip(force)
                    .fold(0.0, |t, (arm, f)| t + arm * f);
            }
        }
        let mut held = true;
        for (row, &r) in self.rows.iter().enumerate() {
            let reserve = self.reserve[row];
            if self.reserves_applied {
                self.applied[r] += reserve;
            }
            let required = required[r].abs();
            held &= reserve.abs() <= POSTURE_UNMET_FRACTION * required + POSTURE_UNMET_ALLOWANCE;
        }
        for &r in &self.torque_rows {
            self.applied[r] = required[r];
        }
        Ok(held)
    }

    /// The muscle forces of the last solve (N).
    pub fn forces(&self) -> &DVector<f64> {
        &self.sharing.solution().force
    }

    /// The reserve torque of each row at the last solve (N·m).
    pub fn reserve(&self) -> &DVector<f64> {
        &self.reserve
    }

    /// The generalized forces applied at the last solve, reduced coordinates (N·m).
    pub fn applied(&self) -> &[f64] {
        &self.applied
    }
}

/// `out` = R·F for R column-major with `out.len()` rows, muscle by muscle (each row's sum from
/// +0 in muscle order, as `fold(0.0, |t, (a, f)| t + a·f)` along the row gives it). The neck's
/// sizes (6 coupled rows, 24 independent) keep the sums in registers.
fn muscle_torque(r: &[f64], force: &[f64], out: &mut [f64]) {
    match out.len() {
        6 => muscle_torque_fixed::<6>(r, force, out),
        24 => muscle_torque_fixed::<24>(r, force, out),
        n => {
            out.fill(0.0);
            for (column, &f) in r.chunks_exact(n).zip(force) {
                for (t, arm) in out.iter_mut().zip(column) {
                    *t += arm * f;
                }
            }
        }
    }
}

fn muscle_torque_fixed<const N: usize>(r: &[f64], force: &[f64], out: &mut [f64]) {
    let (columns, _) = r.as_chunks::<N>();
    let mut acc = [0.0f64; N];
    for (column, &f) in columns.iter().zip(force) {
        for (t, arm) in acc.iter_mut().zip(column) {
            *t += arm * f;
        }
    }
    out.copy_from_slice(&acc);
}
