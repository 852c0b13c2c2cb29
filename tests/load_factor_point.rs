//! `Parameters::load_factor_point` (FMU `load_factor_point.*`): a load factor measured away from
//! the seat is moved to the seat by the rigid-body transfer from the angular inputs. Checked
//! analytically: a simulator told where the load factor was measured, given the load factor a
//! point at r feels, must do exactly what a simulator given the seat's load factor does.

mod dynamics_models;

use aviator_neck::fatigue::FatigueModelKind;
use aviator_neck::sim::{Inputs, Parameters, STANDARD_GRAVITY, Simulator};
use dynamics_models::hyoid_csv::osim_model as neck;
use nalgebra::Vector3;

fn run(point: Vector3<f64>, inputs: Inputs) -> Simulator {
    let mut p = Parameters {
        load_factor_point: point,
        ..Parameters::default()
    };
    p.fatigue.model = FatigueModelKind::None;
    let mut sim = Simulator::new(neck(), p, 0.0).unwrap();
    sim.set_inputs(inputs).unwrap();
    sim.advance(0.2).unwrap();
    sim
}

fn assert_same(a: &Simulator, b: &Simulator, tol: f64) {
    let (a, b) = (a.outputs(), b.outputs());
    for k in 0..8 {
        let d = (a.level_net_force(k) - b.level_net_force(k)).norm()
            + (a.level_reaction_force(k) - b.level_reaction_force(k)).norm();
        assert!(
            d <= tol * (1.0 + a.level_reaction_force(k).norm()),
            "level {k}: {d} N"
        );
    }
}

#[test]
fn without_rotation_the_point_does_not_matter() {
    let inputs = Inputs {
        load_factor: Vector3::new(0.3, -0.2, -4.0),
        ..Inputs::default()
    };
    let seat = run(Vector3::zeros(), inputs);
    let eye = run(Vector3::new(0.1, 0.05, -0.749), inputs);
    assert_eq!(seat.outputs(), eye.outputs());
}

#[test]
fn centripetal_and_tangential_terms_are_removed() {
    let (x0, w, alpha) = (4.0, 0.8, 2.0); // m forward; yaw rate rad/s; yaw acceleration rad/s²
    let n_seat = Vector3::new(0.0, 0.0, -3.0);
    let rates = |n| Inputs {
        load_factor: n,
        angular_velocity: Vector3::new(0.0, 0.0, w),
        angular_acceleration: Vector3::new(0.0, 0.0, alpha),
        ..Inputs::default()
    };
    // At r = x0·x̂ with ω = ω·ẑ: ω × (ω × r) = −ω²·x0·x̂ and ω̇ × r = α·x0·ŷ.
    let n_point = n_seat + Vector3::new(-w * w * x0, alpha * x0, 0.0) / STANDARD_GRAVITY;
    let seat = run(Vector3::zeros(), rates(n_seat));
    let point = run(Vector3::new(x0, 0.0, 0.0), rates(n_point));
    assert_same(&seat, &point, 1e-9);
    // Given at the point but read as the seat's, the loads differ (the transfer is not nil).
    let naive = run(Vector3::zeros(), rates(n_point));
    let d = (naive.outputs().level_net_force(7) - seat.outputs().level_net_force(7)).norm();
    assert!(d > 1.0, "{d} N");
}
