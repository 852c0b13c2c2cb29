//! A fatigue model prepared for steps of one fixed length, as the simulation core takes them.
//!
//! The exact step of a 3CC-family law integrates each controller regime in closed form; the
//! exponentials of that closed form depend only on the regime's matrix and the step length. The
//! core steps every muscle with the same length each internal step, so [`FixedStepFatigue`]
//! computes them once per regime and [`MuscleFatigue::step_fixed`] reuses them. The numbers are
//! the ones [`MuscleFatigue::step`] gives with that length, bit for bit.

use super::compartmental::close_sum;
use super::compartments::Compartments;
use super::error::{FatigueError, check_range};
use super::exact_step::{XiaFixedStep, step_xia_fixed};
use super::fibre::FibreSplit;
use super::model::FatigueModel;
use super::muscle::{MAX_STEP, MuscleFatigue};

/// A [`FatigueModel`] with its exact-step propagators for one step length. `Copy`, no
/// allocation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedStepFatigue {
    model: FatigueModel,
    step: f64,
    tables: Tables,
    /// φ of the model ([`FatigueModel::fraction_a`]) (1).
    fraction_a: f64,
}

/// The propagator tables of a model, chosen once so that a step dispatches on one tag.
// Held once per simulator; inline (not boxed) so that the step reads them with no indirection
// and `FixedStepFatigue` stays `Copy`.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
enum Tables {
    /// No table (no fatigue, Liu's model): steps go through [`MuscleFatigue::step`].
    None,
    /// The whole muscle's law (3CC, 3CCr, Zhou Z-A); group B stays as it is.
    Whole(XiaFixedStep),
    /// A fibre split: the split and the tables of groups A and B.
    Split(FibreSplit, XiaFixedStep, XiaFixedStep),
}

impl FixedStepFatigue {
    /// Prepares `model` (validated) for steps of `step` (s), in (0, [`MAX_STEP`]].
    pub fn new(model: FatigueModel, step: f64) -> Result<Self, FatigueError> {
        model.validate()?;
        check_range("dt", step, f64::MIN_POSITIVE, MAX_STEP, " s")?;
        let table = |law| XiaFixedStep::new(law, step);
        let tables = match &model {
            FatigueModel::ThreeCc(p) => Tables::Whole(table(p.law())),
            FatigueModel::ThreeCcr(p) => Tables::Whole(table(p.law())),
            FatigueModel::Zhou(p) => Tables::Whole(table(p.law())),
            FatigueModel::FibreSplit(s) => {
                Tables::Split(*s, table(s.group_a.law()), table(s.group_b.law()))
            }
            FatigueModel::None | FatigueModel::Liu(_) => Tables::None,
        };
        Ok(FixedStepFatigue {
            model,
            step,
            tables,
            fraction_a: model.fraction_a(),
        })
    }

    /// The model.
    pub fn model(&self) -> &FatigueModel {
        &self.model
    }

    /// The step length (s).
    pub fn step(&self) -> f64 {
        self.step
    }
}

impl FixedStepFatigue {
    /// One muscle's step over this step length with `target` (1) held, on its values in the
    /// simulator's state ([`MuscleFatigue::write_values`] order, written by this library or
    /// checked by [`MuscleFatigue::read_values`]), in place. Returns the muscle's active and
    /// fatigued fractions after the step ([`MuscleFatigue::active`],
    /// [`MuscleFatigue::fatigued`]). The same numbers as reading the values with
    /// [`MuscleFatigue::read_trusted_values`], [`MuscleFatigue::step_fixed`] and writing them
    /// back, without building the muscle.
    #[inline]
    pub fn step_values(
        &self,
        values: &mut [f64; MuscleFatigue::N_VALUES],
        target: f64,
    ) -> Result<(f64, f64), FatigueError> {
        check_target(target)?;
        if let Tables::Whole(t) = &self.tables {
            return Ok(step_whole(t, values, target));
        }
        let a = Compartments::from_trusted_values(values[0], values[1], values[2]);
        let b = Compartments::from_trusted_values(values[3], values[4], values[5]);
        let (a, b) = match self.step_groups(a, b, target) {
            Some(ab) => ab,
            None => {
                let mut m = MuscleFatigue::from_groups(&self.model, a, b);
                m.step(&self.model, target, self.step)?;
                (m.group_a(), m.group_b())
            }
        };
        let [a0, a1, a2] = a.values();
        let [b0, b1, b2] = b.values();
        *values = [a0, a1, a2, b0, b1, b2];
        let m = MuscleFatigue::from_groups(&self.model, a, b);
        Ok((m.active(), m.fatigued()))
    }

    /// [`FixedStepFatigue::step_values`] for each muscle m of the shortest of the slices: its
    /// values `values[m]` stepped with `targets[m]` held, its active and fatigued fractions
    /// after the step into `active[m]` and `fatigued[m]`. On an error, the index of the muscle
    /// (the muscles before it are stepped). One loop over the muscles, with the model's tables
    /// chosen once: per muscle, a call of [`FixedStepFatigue::step_values`] and its result
    /// through memory cost about as much as the step itself.
    pub fn step_all_values(
        &self,
        values: &mut [[f64; MuscleFatigue::N_VALUES]],
        targets: &[f64],
        active: &mut [f64],
        fatigued: &mut [f64],
    ) -> Result<(), (usize, FatigueError)> {
        let muscles = values
            .iter_mut()
            .zip(targets)
            .zip(active.iter_mut().zip(fatigued.iter_mut()))
            .enumerate();
        let Tables::Whole(t) = &self.tables else {
            for (m, ((v, &target), (a, f))) in muscles {
                (*a, *f) = self.step_values(v, target).map_err(|e| (m, e))?;
            }
            return Ok(());
        };
        for (m, ((v, &target), (a, f))) in muscles {
            // `step_values` with these tables.
            check_target(target).map_err(|e| (m, e))?;
            (*a, *f) = step_whole(t, v, target);
        }
        Ok(())
    }

    /// [`MuscleFatigue::capacity`] of the muscle whose state values are `values` (as for
    /// [`FixedStepFatigue::step_values`]) (1).
    #[inline]
    pub fn capacity_of_values(&self, values: &[f64; MuscleFatigue::N_VALUES]) -> f64 {
        let a = Compartments::from_trusted_values(values[0], values[1], values[2]);
        if self.fraction_a >= 1.0 {
            // Group B does not enter the capacity then.
            return a.capacity();
        }
        let b = Compartments::from_trusted_values(values[3], values[4], values[5]);
        MuscleFatigue::from_groups(&self.model, a, b).capacity()
    }

    /// Both groups stepped through the tables, or `None` for a model without them.
    #[inline]
    fn step_groups(
        &self,
        a: Compartments,
        b: Compartments,
        target: f64,
    ) -> Option<(Compartments, Compartments)> {
        match &self.tables {
            Tables::Whole(t) => Some((step_xia_fixed(t, a, target), b)),
            Tables::Split(split, ta, tb) => {
                let (target_a, target_b) = split.targets(target, a.capacity());
                Some((
                    step_xia_fixed(ta, a, target_a),
                    step_xia_fixed(tb, b, target_b),
                ))
            }
            Tables::None => None,
        }
    }
}

/// A step of [`Tables::Whole`] on a muscle's `values` (trusted, with `target` checked), in
/// place, as `from_trusted_values`, the step and `values()` would give; the muscle's active and
/// fatigued fractions after it. Group B is not stepped, and with φ = 1 the muscle's fractions
/// are group A's (as [`MuscleFatigue::active`] and [`MuscleFatigue::fatigued`] take them).
#[inline]
fn step_whole(
    t: &XiaFixedStep,
    values: &mut [f64; MuscleFatigue::N_VALUES],
    target: f64,
) -> (f64, f64) {
    let a = Compartments::from_trusted_values(values[0], values[1], values[2]);
    let [a0, a1, a2] = step_xia_fixed(t, a, target).values();
    [values[0], values[1], values[2]] = [a0, a1, a2];
    // Group B is not stepped: its values are written back only when `from_trusted_values`
    // would change them (three stores less).
    let b = [values[3], values[4], values[5]];
    if Compartments::drifted(b) {
        [values[3], values[4], values[5]] = close_sum(b);
    }
    (a0, a2)
}

/// The check of [`MuscleFatigue::step`] on the target, with the test written so that the
/// accepted case costs two comparisons.
#[inline]
fn check_target(target: f64) -> Result<(), FatigueError> {
    if (0.0..=1.0).contains(&target) {
        Ok(())
    } else {
        check_range("target", target, 0.0, 1.0, "")
    }
}

impl MuscleFatigue {
    /// [`MuscleFatigue::step`] with `fixed`'s model over `fixed`'s step length, with `target` (1)
    /// held: the same result, computed from the precomputed propagators.
    #[inline]
    pub fn step_fixed(
        &mut self,
        fixed: &FixedStepFatigue,
        target: f64,
    ) -> Result<(), FatigueError> {
        check_target(target)?;
        match fixed.step_groups(self.group_a(), self.group_b(), target) {
            Some((a, b)) => *self = MuscleFatigue::from_groups(&fixed.model, a, b),
            None => return self.step(&fixed.model, target, fixed.step),
        }
        Ok(())
    }
}
