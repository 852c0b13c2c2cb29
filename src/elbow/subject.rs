//! The synthetic subject standing in for Michaud et al. 2023's (whose data are not public):
//! `data/subjects/michaud2023-synthetic/`, with `subject.csv` (every parameter with its unit and
//! source), and the measurements generated from it, `mvc_positions.csv` (isometric MVCs at four
//! elbow angles, for k1) and `mvc0.csv` (the MVC0 series: MVC0-1, rest, MVC0-2 until the force
//! has fallen to a stop fraction, rest, MVC0-3; for k2 and F, R, r). The generator is
//! [`SyntheticSubject::generate`]; tests/elbow_calibration.rs checks that the files are its output.
//!
//! How the measurements are made (all of it synthetic, none of it measured on a person):
//! * position MVCs: the moment of an actuator of force `actuator_force` with the 7M's flexor
//!   geometry, its moment arms corrected by the subject's `k1` (eq. 14), plus the extensors'
//!   passive moment — eq. 13 solved for Q ([`moment_from_actuator_force`]);
//! * MVC0: the force fraction is MA of a joint-level 3CCr with the subject's F, R, r under a
//!   maximal effort (TL = 1) in the pulls and TL = 0 in the rests, sampled every
//!   `sample_interval`; the moment is that fraction times the fresh MVC at `mvc_angle` from the
//!   same construction as the position MVCs.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::arm::ElbowArm;
use super::calibration::{PositionMvc, moment_from_actuator_force};
use super::error::ElbowError;
use super::model::{ElbowModel, ModelKind};
use crate::fatigue::{FatigueModel, MuscleFatigue, ThreeCcr};
use crate::load_sharing::Criterion;
use crate::model::packaged::data_dir;

/// The folder of the synthetic subject.
pub fn michaud2023_synthetic_dir() -> PathBuf {
    data_dir().join("subjects").join("michaud2023-synthetic")
}

/// The numbers of `subject.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct SubjectParameters {
    /// Age (y).
    pub age: f64,
    /// Height (m).
    pub height: f64,
    /// Body mass (kg).
    pub body_mass: f64,
    /// Elbow flexion of the MVC0s, the hold and the MVCs between cycles (deg).
    pub mvc_angle_deg: f64,
    /// Dumbbell weight as a share of the maximal rope force (1).
    pub dumbbell_share: f64,
    /// The subject's moment-arm correction k1 of eq. 14 (1).
    pub k1: f64,
    /// The subject's flexor actuator force (N) (eq. 13's F0, the same at every angle).
    pub actuator_force: f64,
    /// Elbow angles of the position MVCs (deg).
    pub position_angles_deg: Vec<f64>,
    /// MVC trials kept per angle.
    pub trials_per_position: u32,
    /// The subject's joint-level 3CCr fatigue rate F (1/s).
    pub fatigue_rate: f64,
    /// Recovery rate R (1/s).
    pub recovery_rate: f64,
    /// Rest multiplier r (1).
    pub rest_multiplier: f64,
    /// MVC0-1 duration (s).
    pub mvc01_duration: f64,
    /// Rest after MVC0-1 and after MVC0-2 (s).
    pub mvc0_rest: f64,
    /// MVC0-2 ends when the force has fallen to this fraction of fresh MVC (1).
    pub mvc02_stop_fraction: f64,
    /// MVC0-3 duration (s).
    pub mvc03_duration: f64,
    /// Sample interval of the generated MVC0 series (s).
    pub sample_interval: f64,
}

/// One sample of the MVC0 series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mvc0Sample {
    /// Time from the start of MVC0-1 (s).
    pub time: f64,
    /// Which effort: 1, 2, 3 for MVC0-1..3, 0 for a rest.
    pub effort: u32,
    /// Elbow flexion moment (N·m).
    pub moment: f64,
    /// Force as a fraction of the fresh MVC (1).
    pub fraction: f64,
}

/// The subject: its parameters and its (generated) measurements.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntheticSubject {
    /// `subject.csv`.
    pub parameters: SubjectParameters,
    /// `mvc_positions.csv`.
    pub positions: Vec<PositionMvc>,
    /// `mvc0.csv`.
    pub mvc0: Vec<Mvc0Sample>,
}

fn setting(name: &'static str, value: f64, range: &'static str) -> ElbowError {
    ElbowError::Setting { name, value, range }
}

fn io(path: &Path, e: impl std::fmt::Display) -> ElbowError {
    ElbowError::Data {
        file: path.display().to_string(),
        message: e.to_string(),
    }
}

impl SubjectParameters {
    /// The subject's fatigue model (LD = LR = 10 1/s, rest while TL = 0).
    pub fn fatigue(&self) -> ThreeCcr {
        ThreeCcr::new(self.fatigue_rate, self.recovery_rate, self.rest_multiplier)
    }

    /// Reads `subject.csv` (columns name, value, unit, source).
    pub fn read(path: &Path) -> Result<Self, ElbowError> {
        let mut rdr = csv::Reader::from_path(path).map_err(|e| io(path, e))?;
        let mut map: HashMap<String, String> = HashMap::new();
        for row in rdr.records() {
            let row = row.map_err(|e| io(path, e))?;
            let name = row.get(0).unwrap_or_default().trim().to_string();
            let value = row.get(1).unwrap_or_default().trim().to_string();
            map.insert(name, value);
        }
        let text = |name: &str| {
            map.get(name)
                .cloned()
                .ok_or_else(|| io(path, format!("no row `{name}`")))
        };
        let num = |name: &str| -> Result<f64, ElbowError> {
            let t = text(name)?;
            t.parse::<f64>()
                .map_err(|_| io(path, format!("`{name}` = \"{t}\" is not a number")))
        };
        let angles = text("position_angles")?
            .split_whitespace()
            .map(|t| {
                t.parse::<f64>()
                    .map_err(|_| io(path, format!("position_angles: \"{t}\" is not a number")))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let p = SubjectParameters {
            age: num("age")?,
            height: num("height")?,
            body_mass: num("body_mass")?,
            mvc_angle_deg: num("mvc_angle")?,
            dumbbell_share: num("dumbbell_share")?,
            k1: num("k1")?,
            actuator_force: num("actuator_force")?,
            position_angles_deg: angles,
            trials_per_position: {
                let t = num("trials_per_position")?;
                if t.fract() != 0.0 || !(1.0..=100.0).contains(&t) {
                    return Err(setting("trials_per_position", t, "an integer in [1, 100]"));
                }
                t as u32
            },
            fatigue_rate: num("fatigue_rate")?,
            recovery_rate: num("recovery_rate")?,
            rest_multiplier: num("rest_multiplier")?,
            mvc01_duration: num("mvc01_duration")?,
            mvc0_rest: num("mvc0_rest")?,
            mvc02_stop_fraction: num("mvc02_stop_fraction")?,
            mvc03_duration: num("mvc03_duration")?,
            sample_interval: num("sample_interval")?,
        };
        p.validate()?;
        Ok(p)
    }

    /// Checks the ranges.
    pub fn validate(&self) -> Result<(), ElbowError> {
        let pos = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(setting(name, v, "(0, inf)"))
            }
        };
        pos("k1", self.k1)?;
        pos("actuator_force (N)", self.actuator_force)?;
        pos("mvc01_duration (s)", self.mvc01_duration)?;
        pos("mvc0_rest (s)", self.mvc0_rest)?;
        pos("mvc03_duration (s)", self.mvc03_duration)?;
        pos("sample_interval (s)", self.sample_interval)?;
        if !(self.dumbbell_share > 0.0 && self.dumbbell_share < 1.0) {
            return Err(setting("dumbbell_share", self.dumbbell_share, "(0, 1)"));
        }
        if !(self.mvc02_stop_fraction > 0.0 && self.mvc02_stop_fraction < 1.0) {
            return Err(setting(
                "mvc02_stop_fraction",
                self.mvc02_stop_fraction,
                "(0, 1)",
            ));
        }
        if self.trials_per_position < 1 {
            return Err(setting(
                "trials_per_position",
                self.trials_per_position as f64,
                ">= 1",
            ));
        }
        if self.position_angles_deg.len() < 2 {
            return Err(setting(
                "number of position angles",
                self.position_angles_deg.len() as f64,
                ">= 2",
            ));
        }
        self.fatigue().validate()?;
        Ok(())
    }
}

impl SyntheticSubject {
    /// Reads the subject in `dir` (the three files).
    pub fn read(dir: &Path) -> Result<Self, ElbowError> {
        let parameters = SubjectParameters::read(&dir.join("subject.csv"))?;
        let path = dir.join("mvc_positions.csv");
        let mut rdr = csv::Reader::from_path(&path).map_err(|e| io(&path, e))?;
        let mut positions = Vec::new();
        for row in rdr.deserialize::<(f64, u32, f64)>() {
            let (angle_deg, trial, moment) = row.map_err(|e| io(&path, e))?;
            positions.push(PositionMvc {
                angle_deg,
                trial,
                moment,
            });
        }
        let path = dir.join("mvc0.csv");
        let mut rdr = csv::Reader::from_path(&path).map_err(|e| io(&path, e))?;
        let mut mvc0 = Vec::new();
        for row in rdr.deserialize::<(f64, u32, f64, f64)>() {
            let (time, effort, moment, fraction) = row.map_err(|e| io(&path, e))?;
            mvc0.push(Mvc0Sample {
                time,
                effort,
                moment,
                fraction,
            });
        }
        Ok(SyntheticSubject {
            parameters,
            positions,
            mvc0,
        })
    }

    /// The measurements of a subject with `parameters`, on the 7M geometry of `arm`.
    pub fn generate(parameters: SubjectParameters, arm: &mut ElbowArm) -> Result<Self, ElbowError> {
        parameters.validate()?;
        let p = &parameters;
        let muscles = arm.state(p.mvc_angle_deg.to_radians(), 0.0, 0.0)?.muscles;
        let flexor = muscles.iter().map(|a| a.is_flexor()).collect();
        let truth = ElbowModel::new(
            ModelKind::SevenMuscle,
            p.k1,
            1.0,
            arm.moment_arms_at_extension()?,
            flexor,
            p.fatigue(),
            None,
            Criterion::SumForceSquared,
        )?;
        let mut moment_at = |deg: f64| -> Result<f64, ElbowError> {
            let m = arm.state(deg.to_radians(), 0.0, 0.0)?.muscles;
            moment_from_actuator_force(&truth.actuators(&m)?, p.actuator_force)
        };
        let mut positions = Vec::new();
        for &deg in &p.position_angles_deg {
            let moment = moment_at(deg)?;
            for trial in 1..=p.trials_per_position {
                positions.push(PositionMvc {
                    angle_deg: deg,
                    trial,
                    moment,
                });
            }
        }
        let fresh = moment_at(p.mvc_angle_deg)?;
        let model = FatigueModel::ThreeCcr(p.fatigue());
        let mut m = MuscleFatigue::rested(&model);
        let dt = p.sample_interval;
        let mut mvc0 = Vec::new();
        let mut step = 0u64;
        let mut push = |m: &MuscleFatigue, step: u64, effort: u32| {
            mvc0.push(Mvc0Sample {
                time: step as f64 * dt,
                effort,
                moment: m.active() * fresh,
                fraction: m.active(),
            })
        };
        push(&m, step, 1);
        let n = |t: f64| (t / dt).round() as u64;
        let run = |m: &mut MuscleFatigue,
                   step: &mut u64,
                   effort: u32,
                   steps: Option<u64>,
                   push: &mut dyn FnMut(&MuscleFatigue, u64, u32)|
         -> Result<(), ElbowError> {
            let tl = if effort > 0 { 1.0 } else { 0.0 };
            let (mut k, mut peak) = (0, 0.0f64);
            loop {
                m.step(&model, tl, dt)?;
                *step += 1;
                k += 1;
                push(m, *step, effort);
                peak = peak.max(m.active());
                match steps {
                    Some(s) if k >= s => return Ok(()),
                    // Falling from above the stop fraction, not rising towards it.
                    None if peak > p.mvc02_stop_fraction && m.active() <= p.mvc02_stop_fraction => {
                        return Ok(());
                    }
                    None if k > 1_000_000 => {
                        return Err(setting(
                            "mvc02_stop_fraction",
                            p.mvc02_stop_fraction,
                            "a fraction the maximal effort reaches",
                        ));
                    }
                    _ => {}
                }
            }
        };
        run(&mut m, &mut step, 1, Some(n(p.mvc01_duration)), &mut push)?;
        run(&mut m, &mut step, 0, Some(n(p.mvc0_rest)), &mut push)?;
        run(&mut m, &mut step, 2, None, &mut push)?;
        run(&mut m, &mut step, 0, Some(n(p.mvc0_rest)), &mut push)?;
        run(&mut m, &mut step, 3, Some(n(p.mvc03_duration)), &mut push)?;
        Ok(SyntheticSubject {
            parameters,
            positions,
            mvc0,
        })
    }

    /// Writes `mvc_positions.csv` and `mvc0.csv` into `dir` (`subject.csv` is written by hand,
    /// with the sources).
    pub fn write_measurements(&self, dir: &Path) -> Result<(), ElbowError> {
        let path = dir.join("mvc_positions.csv");
        let mut w = csv::Writer::from_path(&path).map_err(|e| io(&path, e))?;
        w.write_record(["angle_deg", "trial", "moment_Nm"])
            .map_err(|e| io(&path, e))?;
        for x in &self.positions {
            w.write_record([
                format!("{}", x.angle_deg),
                x.trial.to_string(),
                format!("{:.9}", x.moment),
            ])
            .map_err(|e| io(&path, e))?;
        }
        w.flush().map_err(|e| io(&path, e))?;
        let path = dir.join("mvc0.csv");
        let mut w = csv::Writer::from_path(&path).map_err(|e| io(&path, e))?;
        w.write_record(["time_s", "effort", "moment_Nm", "fraction_of_fresh_mvc"])
            .map_err(|e| io(&path, e))?;
        for s in &self.mvc0 {
            w.write_record([
                format!("{:.3}", s.time),
                s.effort.to_string(),
                format!("{:.9}", s.moment),
                format!("{:.12}", s.fraction),
            ])
            .map_err(|e| io(&path, e))?;
        }
        w.flush().map_err(|e| io(&path, e))
    }

    /// What the synthetic subject would measure in the MVCs of the training session: per pull,
    /// (cycle, pull, the moment at each step of `dt` (s)). The subject is the joint-level 3CCr
    /// it was generated with, TL = required moment / its isometric MVC at the angle (capped at 1)
    /// in the curls, 1 in the pulls, 0 at rest; the pulls measure MA × fresh MVC at the MVC
    /// angle. The models are never shown these values: they are what Tables 2–3 compare with.
    pub fn session_mvcs(
        &self,
        arm: &mut ElbowArm,
        dumbbell: f64,
        protocol: &super::session::SessionProtocol,
        dt: f64,
    ) -> Result<Vec<(u32, u32, Vec<f64>)>, ElbowError> {
        use super::session::SessionPhase;
        let p = &self.parameters;
        let muscles = arm.state(p.mvc_angle_deg.to_radians(), 0.0, 0.0)?.muscles;
        let truth = ElbowModel::new(
            ModelKind::SevenMuscle,
            p.k1,
            1.0,
            arm.moment_arms_at_extension()?,
            muscles.iter().map(|a| a.is_flexor()).collect(),
            p.fatigue(),
            None,
            Criterion::SumForceSquared,
        )?;
        let strength = |arm: &mut ElbowArm, angle: f64| -> Result<f64, ElbowError> {
            let m = arm.state(angle, 0.0, 0.0)?.muscles;
            moment_from_actuator_force(&truth.actuators(&m)?, p.actuator_force)
        };
        let fresh = strength(arm, p.mvc_angle_deg.to_radians())?;
        let model = FatigueModel::ThreeCcr(p.fatigue());
        let mut m = MuscleFatigue::rested(&model);
        let mut out = Vec::new();
        for (phase, duration, cycle, index) in protocol.segments() {
            let steps = (duration / dt).round() as u64;
            arm.set_dumbbell(if phase == SessionPhase::Curl {
                dumbbell
            } else {
                0.0
            })?;
            let mut pull = Vec::new();
            for k in 0..steps {
                let tl = match phase {
                    SessionPhase::Curl => {
                        let (q, qd, qdd) = protocol.curl_kinematics(k as f64 * dt);
                        let required = arm.state(q, qd, qdd)?.required;
                        (required / strength(arm, q)?).clamp(0.0, 1.0)
                    }
                    SessionPhase::Rest => 0.0,
                    SessionPhase::Mvc => {
                        pull.push(m.active() * fresh);
                        1.0
                    }
                };
                m.step(&model, tl, dt)?;
            }
            if phase == SessionPhase::Mvc {
                out.push((cycle, index, pull));
            }
        }
        Ok(out)
    }

    /// The fresh MVC at the MVC angle as measured (N·m): the largest MVC0 moment.
    pub fn measured_mvc(&self) -> f64 {
        self.mvc0
            .iter()
            .map(|s| s.moment)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// %decay of eqs. 22–23 as a fraction (1): the force lost over MVC0-2, 1 − last/first of its
    /// samples (the first one after the rise, its largest).
    pub fn mvc02_decay(&self) -> f64 {
        let two: Vec<f64> = self
            .mvc0
            .iter()
            .filter(|s| s.effort == 2)
            .map(|s| s.fraction)
            .collect();
        let peak = two.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let last = two.last().copied().unwrap_or(peak);
        1.0 - last / peak
    }
}
