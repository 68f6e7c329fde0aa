//! The finite element reference rail (model.md §9): mesh convergence of the
//! static deflection, the static state kept at rest, and its outputs.
//!
//! `cargo test --release --test fe_convergence -- --nocapture` prints the figures.

use wheeltrack::params::{Params, Speed};
use wheeltrack::track::fe::{hermite_shape_functions, FeTrack};
use wheeltrack::track::{static_deflection_under_load, FeSimulation};
use wheeltrack::Driver;

/// Static deflection under 250 kN at x = L/2 + l/3 = 4.7 m (a third of the
/// way into a span, so on no node for any of the meshes) for n_elt = 4, 8,
/// 16, 32: it changes monotonically and by less than 0.5 % from 16 to 32.
///
/// Hermite elements with consistent loads give exact nodal values for a
/// beam on discrete springs; what remains is the cubic interpolation inside
/// the loaded element, which misses the shear jump under the load and so
/// underestimates the deflection, by a term of order `l_e³`.
#[test]
fn static_deflection_converges_with_elements_per_span() {
    let p = Params::moving_force();
    let x = p.track.rail_length() / 2.0 + p.track.sleeper_spacing / 3.0;
    let load = p.vehicle.moving_force;
    let meshes = [4, 8, 16, 32];
    let deflections: Vec<f64> = meshes
        .iter()
        .map(|&n| static_deflection_under_load(&p, x, load, n).unwrap())
        .collect();
    for (n, w) in meshes.iter().zip(&deflections) {
        eprintln!("FE static: n_elt = {n:2}: w({x:.3} m) = {:.9} mm", w * 1e3);
    }
    let steps: Vec<f64> = deflections.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(
        steps.iter().all(|&d| d > 0.0) || steps.iter().all(|&d| d < 0.0),
        "not monotonic: {deflections:?}"
    );
    let change = (deflections[3] - deflections[2]).abs() / deflections[3];
    eprintln!("FE static: change 16 -> 32: {:.3e} %", 100.0 * change);
    assert!(change < 0.005, "change from 16 to 32 elements per span: {:.4} %", 100.0 * change);
    // docs/validation.md states 2.8e-4 % (measured 2.843e-6); bound 1e-5 (issue 34).
    assert!(change < 1e-5, "change from 16 to 32 elements per span: {change:.3e}");
    // The error is of order l_e³: halving the element shrinks the change about eightfold.
    let ratio = steps[1] / steps[2];
    assert!(ratio > 4.0 && ratio < 16.0, "successive changes shrink by {ratio}, expected about 8");
}

/// The consistent load vector and the interpolation use the same cubic
/// Hermite shape functions: they form a partition of unity and interpolate
/// the nodal values and slopes.
#[test]
fn hermite_shape_functions_interpolate_end_values() {
    let le = 0.075;
    for xi in [0.0, 0.2, 0.5, 0.9, 1.0] {
        let n = hermite_shape_functions(xi, le);
        assert!((n[0] + n[2] - 1.0).abs() < 1e-15, "rigid translation");
        // A rigid rotation w = x·θ with θ = 1 is reproduced: N₂ + N₃·l_e + N₄ = ξ·l_e.
        assert!((n[1] + n[2] * le + n[3] - xi * le).abs() < 1e-15, "rigid rotation");
    }
    assert_eq!(hermite_shape_functions(0.0, le), [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(hermite_shape_functions(1.0, le), [0.0, 0.0, 1.0, 0.0]);
}

/// At speed 0 the FE rail stays in its static equilibrium under the force
/// (the Newmark step starts from K u = f with zero velocity and
/// acceleration), and its outputs are those of the static solution.
#[test]
fn fe_static_state_is_kept_at_rest() {
    let mut p = Params::moving_force();
    let x = p.track.rail_length() / 2.0;
    p.vehicle.initial_position = Some(x);
    p.speed = Speed(0.0);
    let mut sim = FeSimulation::new(&p, 8, 1e-5).unwrap();
    let start = sim.outputs();
    let static_w = static_deflection_under_load(&p, x, p.vehicle.moving_force, 8).unwrap();
    assert!((start.wheels[0].rail_displacement / static_w - 1.0).abs() < 1e-12);
    sim.step_to(0.01).unwrap();
    assert_eq!(sim.steps(), 1000);
    let end = sim.outputs();
    for (a, b) in [
        (start.wheels[0].rail_displacement, end.wheels[0].rail_displacement),
        (start.rail_observed_displacement, end.rail_observed_displacement),
        (start.sleeper_observed_displacement, end.sleeper_observed_displacement),
        (start.railpad_observed_force, end.railpad_observed_force),
    ] {
        assert!((a - b).abs() <= 1e-9 * a.abs(), "{a} drifted to {b}");
    }
    // Outputs: the moving force, its position, and a loaded pad under it.
    assert_eq!(end.wheel_count, 1);
    assert_eq!(end.wheels[0].contact_force, 250e3);
    assert_eq!(end.wheels[0].position, x);
    assert_eq!(end.time, 0.01);
    assert!(end.railpad_observed_force > 0.0 && end.railpad_observed_force < 250e3);
    assert!(end.sleeper_observed_displacement > 0.0 && end.sleeper_observed_displacement < end.rail_observed_displacement);
    assert_eq!((end.bodies[0].displacement, end.bogies[0].displacement, end.bogies[0].pitch), (0.0, 0.0, 0.0));
}

/// Vertical equilibrium of the static FE solution: the pad forces plus the
/// reactions at the pinned rail ends carry the load, and each pad's force
/// reaches the subgrade through its sleeper and ballast unchanged up to the
/// shear coupling (the subgrade forces sum to the pad forces).
#[test]
fn fe_static_solution_is_in_vertical_equilibrium() {
    let p = Params::moving_force();
    let fe = FeTrack::new(&p.track, 8).unwrap();
    let load = 250e3;
    let x = 4.5;
    let u = fe.static_solution(x, load).unwrap();
    let zero = vec![0.0; u.len()];
    let pads: f64 = (0..fe.sleepers()).map(|j| fe.railpad_force(&u, &zero, j)).sum();
    let subgrade: f64 = (0..fe.sleepers()).map(|j| p.track.subgrade_stiffness * u[fe.sleeper_dofs(j).ballast]).sum();
    assert!((subgrade / pads - 1.0).abs() < 1e-9, "pads {pads} N, subgrade {subgrade} N");
    // Far from the ends almost all the load goes into the pads.
    assert!(pads > 0.99 * load && pads <= load * (1.0 + 1e-9), "pads carry {pads} N of {load} N");
}
