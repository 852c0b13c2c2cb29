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
            }
            // Row `row` of R is column rows[row] of the muscles' reduced moment arms.
            let n_muscles = bounds.len();
            let r = p.moment_arms.as_mut_slice();
            match self.rows.len() {
                6 => transpose_rows::<6>(arms.as_slice(), n_muscles, &self.rows, r),
                24 => transpose_rows::<24>(arms.as_slice(), n_muscles, &self.rows, r),
                _ => {
                    for (row, &c) in self.rows.iter().enumerate() {
                        // One checked strided copy rather than an indexed, bounds-checked
                        // store per muscle.
                        p.moment_arms.row_mut(row).tr_copy_from(&arms.column(c));
                    }
                }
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

/// R (N × n_muscles, column-major) from the columns `rows` of the arms (n_muscles × n_reduced,
/// column-major), by blocks of two rows and two muscles, with the row indices known to be below
/// N: four values per turn of the loop and no bounds checks, where nalgebra's strided copy of
/// each row pays its iterator per value (5.3 k against 6.6 k instructions at N = 24). N is even;
/// an odd number of muscles leaves one column, copied by itself.
fn transpose_rows<const N: usize>(arms: &[f64], n_muscles: usize, rows: &[usize], r: &mut [f64]) {
    let rows: &[usize; N] = rows.try_into().expect("N rows");
    let (row_pairs, _) = rows.as_chunks::<2>();
    let (columns, _) = r.as_chunks_mut::<N>();
    let (column_pairs, last) = columns[..n_muscles].as_chunks_mut::<2>();
    for (p, &[r0, r1]) in row_pairs.iter().enumerate() {
        let a = &arms[r0 * n_muscles..][..n_muscles];
        let b = &arms[r1 * n_muscles..][..n_muscles];
        let (a_pairs, a_last) = a.as_chunks::<2>();
        let (b_pairs, b_last) = b.as_chunks::<2>();
        for ((out, x), y) in column_pairs.iter_mut().zip(a_pairs).zip(b_pairs) {
            out[0][2 * p] = x[0];
            out[0][2 * p + 1] = y[0];
            out[1][2 * p] = x[1];
            out[1][2 * p + 1] = y[1];
        }
        for ((out, x), y) in last.iter_mut().zip(a_last).zip(b_last) {
            out[2 * p] = *x;
            out[2 * p + 1] = *y;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The blocked transpose and the muscle-by-muscle R·F give what the row-by-row loops give,
    /// for both unrolled sizes and an odd number of muscles.
    #[test]
    fn blocked_copy_and_torque_match_the_row_by_row_loops() {
        let (n_muscles, n_reduced) = (7, 30);
        let arms = DMatrix::from_fn(n_muscles, n_reduced, |m, c| {
            ((m * 31 + c * 17) % 23) as f64 / 7.0 - 1.5
        });
        let force: Vec<f64> = (0..n_muscles).map(|m| 10.0 + 3.3 * m as f64).collect();
        for n in [6, 24] {
            let rows: Vec<usize> = (0..n).map(|k| (5 * k + 2) % n_reduced).collect();
            let mut expected = DMatrix::zeros(n, n_muscles);
            for (row, &c) in rows.iter().enumerate() {
                expected.row_mut(row).tr_copy_from(&arms.column(c));
            }
            let mut r = DMatrix::zeros(n, n_muscles);
            match n {
                6 => transpose_rows::<6>(arms.as_slice(), n_muscles, &rows, r.as_mut_slice()),
                _ => transpose_rows::<24>(arms.as_slice(), n_muscles, &rows, r.as_mut_slice()),
            }
            assert_eq!(r, expected, "n = {n}");
            let mut torque = vec![0.0; n];
            muscle_torque(r.as_slice(), &force, &mut torque);
            for (row, &c) in rows.iter().enumerate() {
                let by_row = arms
                    .column(c)
                    .iter()
                    .zip(&force)
                    .fold(0.0, |t, (a, f)| t + a * f);
                assert_eq!(
                    torque[row].to_bits(),
                    by_row.to_bits(),
                    "n = {n}, row {row}"
                );
            }
        }
    }
}
