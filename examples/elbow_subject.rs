//! Regenerates the synthetic subject's measurements (`mvc_positions.csv`, `mvc0.csv`) from its
//! `subject.csv` on the 7M geometry at the paper's posture:
//! `cargo run --release --example elbow_subject [DIR]` (default
//! `data/subjects/michaud2023-synthetic`). tests/elbow_calibration.rs checks that the files in
//! the repository are what this writes.

use std::path::PathBuf;

use aviator_neck::elbow::{
    ElbowArm, SubjectParameters, SyntheticSubject, michaud2023_synthetic_dir,
};
use aviator_neck::model::elbow::ArmPosture;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(michaud2023_synthetic_dir);
    let parameters = SubjectParameters::read(&dir.join("subject.csv"))?;
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023)?;
    let subject = SyntheticSubject::generate(parameters, &mut arm)?;
    subject.write_measurements(&dir)?;
    println!(
        "{}: {} position MVCs, {} MVC0 samples; fresh MVC {:.3} N·m at {}°, MVC0-2 decay {:.4}",
        dir.display(),
        subject.positions.len(),
        subject.mvc0.len(),
        subject.measured_mvc(),
        subject.parameters.mvc_angle_deg,
        subject.mvc02_decay()
    );
    Ok(())
}
