//! The 7M elbow (MoBL-ARMS 41's seven elbow muscles, elbow flexion free, the rest locked) loads,
//! and its muscles' lengths and moment arms over 0–130° of flexion are those of a wrapped path:
//! moment arms −∂l/∂q (against a central difference with another step), flexors positive,
//! extensors negative, and BRA's conditional points switching at 0.813 rad.

use aviator_neck::dynamics::DynamicsWorkspace;
use aviator_neck::model::elbow::{ELBOW_FLEXION, ELBOW_MUSCLES, mobl_elbow};
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};

#[test]
fn seven_muscle_elbow_lengths_and_moment_arms_over_flexion() {
    let (model, report) = mobl_elbow().unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = model.muscles.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names.len(), 7);
    assert!(ELBOW_MUSCLES.iter().all(|m| names.contains(m)), "{names:?}");
    assert!(report.skipped.iter().any(|s| s.element == "Ligament"));
    assert!(
        report
            .skipped
            .iter()
            .any(|s| s.element == "CoordinateLimitForce")
    );
    let elbow = model.coordinate_index(ELBOW_FLEXION).unwrap();
    for (i, c) in model.coordinates.iter().enumerate() {
        assert_eq!(c.locked, i != elbow, "{}", c.name);
    }
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut pws = PathWorkspace::new(&model, &ws, None).unwrap();
    let q0: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
    let qd = vec![0.0; q0.len()];
    let h = 1e-5;
    let length_at = |x: f64, ws: &mut DynamicsWorkspace, pws: &mut PathWorkspace| {
        let mut q = q0.clone();
        q[elbow] = x;
        muscle_paths(&model, &q, &qd, ws, pws).unwrap();
        (
            pws.length.clone(),
            pws.moment_arm
                .column(elbow)
                .iter()
                .copied()
                .collect::<Vec<_>>(),
        )
    };
    let bra = names.iter().position(|n| *n == "BRA").unwrap();
    let mut bra_lengths = Vec::new();
    for deg in (0..=130).step_by(5) {
        let x = f64::from(deg).to_radians();
        let (l, r) = length_at(x, &mut ws, &mut pws);
        let (lp, _) = length_at(x + h, &mut ws, &mut pws);
        let (lm, _) = length_at(x - h, &mut ws, &mut pws);
        for m in 0..7 {
            let fd = -(lp[m] - lm[m]) / (2.0 * h);
            assert!(
                (fd - r[m]).abs() < 1e-6,
                "{} at {deg}°: {} vs {fd}",
                names[m],
                r[m]
            );
            assert!(
                l[m] > 0.05 && l[m] < 0.6,
                "{} at {deg}°: {} m",
                names[m],
                l[m]
            );
            let extensor = names[m].starts_with("TRI");
            // Away from full extension, where the flexors' lines pass close to the joint.
            if deg >= 20 {
                assert_eq!(
                    r[m] < 0.0,
                    extensor,
                    "{} at {deg}°: moment arm {}",
                    names[m],
                    r[m]
                );
            }
        }
        bra_lengths.push((x, l[bra]));
    }
    // BRA shortens with flexion throughout, its conditional points dropping out at 0.813 rad.
    assert!(
        bra_lengths.windows(2).all(|w| w[1].1 < w[0].1),
        "{bra_lengths:?}"
    );
}

#[test]
fn a_selected_muscle_over_a_torus_reads_and_a_missing_one_is_an_error() {
    use aviator_neck::model::WrapShape;
    use aviator_neck::model::osim::{ReadOptions, read_osim_file_with};
    use aviator_neck::model::packaged::PackagedModel;
    let path = PackagedModel::MoblArms41.osim();
    let read = |forces: &[&str]| {
        let options = ReadOptions {
            only_forces: Some(forces),
            ..Default::default()
        };
        read_osim_file_with(&path, &options).map(|(m, _)| m)
    };
    // DELT3 wraps over the torus Delt3 first.
    let m = read(&["DELT3"]).unwrap_or_else(|e| panic!("{e}"));
    let first = m.wrapping.of_muscle(0).next().unwrap();
    assert!(matches!(
        m.wrapping.surfaces[first.surface].shape,
        WrapShape::Torus { .. }
    ));
    let e = read(&["BRA", "NOSUCH"]).unwrap_err();
    assert!(e.to_string().contains("NOSUCH"), "{e}");
    assert_eq!(read(&["BRA"]).unwrap().muscles.len(), 1);
}
