//! Scenario files: every shipped scenario parses and validates, the study
//! cases say what model.md §11 says, the default file is the default
//! scenario, and each kind of bad input gives one clear error.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use wheeltrack::params::{Flat, FlatShape, FlatType, Params, Speed, VehicleModel};
use wheeltrack::scenario::{default_parameters_toml, Scenario};
use wheeltrack::{Error, Simulation};

fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")
}

fn load(name: &str) -> Scenario {
    let path = scenarios_dir().join(name);
    Scenario::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The error message of a scenario text that must be rejected.
fn rejected(text: &str) -> String {
    match Scenario::from_toml_str(text, "study.toml") {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            assert!(matches!(e, Error::Scenario { ref file, .. } if file == "study.toml"), "{e:?}");
            let m = e.to_string();
            assert!(!m.contains('\n'), "one line: {m}");
            assert!(m.starts_with("study.toml: "), "{m}");
            m
        }
    }
}

fn kmh(s: &Speed) -> f64 {
    s.0 * 3.6
}

#[test]
fn every_shipped_scenario_parses_validates_and_reaches_its_defects() {
    let mut names: Vec<String> = std::fs::read_dir(scenarios_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    let expected = [
        "case1_harmonic_orders.toml",
        "case2_runout_amplitudes.toml",
        "case3_flat_sequences.toml",
        "case4_flat_speeds.toml",
        "case5_harmonic_wheel.toml",
        "case6_combined_flats.toml",
        "case7_harmonic_plus_flats.toml",
        "default.toml",
        "detector_site.toml",
        "full_car.toml",
        "hanging_sleepers.toml",
        "long_run.toml",
        "measured_worn_wheel.toml",
        "rough_rail.toml",
        "train.toml",
        "transition.toml",
    ];
    assert_eq!(names, expected);
    for name in &names {
        let sc = load(name);
        assert_eq!(format!("{}.toml", sc.name), *name, "name matches the file");
        assert!(!sc.title.is_empty(), "{name}: has a title");
        for run in sc.runs() {
            let p = &run.params;
            let r = p.vehicle.wheel_radius;
            let travel = p.speed.0 * run.duration;
            let what = format!("{name} / {}", run.display_label());
            // Model.md §11: half car (rear wheel round), or a whole car or
            // train on the moving track (§3.2, §3.3), or on a finite track
            // with sections (§2.4) that holds its front wheel for the run;
            // Winkler contact.
            match p.vehicle.model {
                VehicleModel::HalfCar => assert!(p.wheels[1].is_round(), "{what}: rear wheel round"),
                VehicleModel::FullCar | VehicleModel::Train if p.track.kind == wheeltrack::params::TrackKind::Finite => {
                    assert!(!p.track.sections.is_empty(), "{what}: a whole car on the finite track runs over its sections");
                    let end = p.vehicle.start_position(&p.track) + travel;
                    assert!(end < p.track.rail_length() - p.track.sleeper_spacing, "{what}: front wheel ends at {end:.3} m, in the last span");
                }
                VehicleModel::FullCar | VehicleModel::Train => assert_eq!(p.track.kind, wheeltrack::params::TrackKind::Moving, "{what}"),
                VehicleModel::MovingForce => panic!("{what}: a vehicle with wheels"),
                VehicleModel::Wheelsets => panic!("{what}: a vehicle of its own (bare wheelsets need one outside)"),
            }
            assert_eq!(p.contact.model, wheeltrack::params::ContactModel::Winkler, "{what}");
            // Every flat passes the contact point completely at least once.
            for f in p.wheels.iter().flat_map(|w| &w.flats) {
                let centre = r * f.position.rem_euclid(2.0 * PI);
                let half = 0.5 * f.length.unwrap();
                assert!(centre + half < travel, "{what}: flat at {centre:.3} m not reached in {travel:.3} m");
                assert!(centre - half > 0.04, "{what}: flat at {centre:.3} m lies under the bedding at rest");
            }
            // A harmonic profile is seen over at least one whole revolution.
            if !p.wheels[0].harmonics.is_empty() {
                assert!(travel > 2.0 * PI * r, "{what}: travels {travel:.3} m < one revolution");
                // ... and away from the last span, where the pinned rail end
                // raises the force of a round wheel by more than small defects do.
                let end = p.vehicle.start_position(&p.track) + travel;
                let last_span = p.track.rail_length() - p.track.sleeper_spacing;
                assert!(end < last_span, "{what}: front wheel ends at {end:.3} m, in the last span");
            }
        }
    }
}

#[test]
fn default_file_is_the_default_scenario() {
    // The default scenario as it was defined in code before the file existed.
    let mut params = Params { speed: Speed(120.0 / 3.6), ..Params::default() };
    let flat = |kind, length: f64, deg: f64| Flat {
        kind,
        depth: 3e-3,
        length: Some(length),
        position: deg.to_radians(),
        shape: FlatShape::Paper,
    };
    params.wheels[0].flats = vec![
        flat(FlatType::New, 0.105, 90.0),
        flat(FlatType::PartiallyRounded, 0.135, 210.0),
        flat(FlatType::CompletelyRounded, 0.165, 330.0),
    ];
    let reference = Scenario {
        name: "default".into(),
        title: "Paper case 3, sequence 1: 3 mm NFF, PRF, CRF at 90°, 210°, 330°; 120 km/h".into(),
        params,
        duration: 0.12,
        output_step: 1e-4,
        variants: vec![],
        output: Default::default(),
    };
    assert_eq!(load("default.toml"), reference);
    assert_eq!(Scenario::default_scenario(), reference);
    assert_eq!(reference.output_count(reference.duration), 1200);
}

#[test]
fn study_cases_follow_model_md_section_11() {
    let mm = 1e-3;
    let c1 = load("case1_harmonic_orders.toml");
    let orders: Vec<u32> = c1.runs().iter().map(|r| r.params.wheels[0].harmonics[0].order).collect();
    assert_eq!(orders, [1, 2, 4, 8, 12]);
    assert!(c1.runs().iter().all(|r| r.params.wheels[0].harmonics.len() == 1
        && r.params.wheels[0].harmonics[0].amplitude == 0.1 * mm
        && (kmh(&r.params.speed) - 120.0).abs() < 1e-9));

    let c2 = load("case2_runout_amplitudes.toml");
    let amplitudes: Vec<f64> = c2.runs().iter().map(|r| r.params.wheels[0].harmonics[0].amplitude / mm).collect();
    assert_eq!(amplitudes.len(), 5);
    for (a, e) in amplitudes.iter().zip([0.05, 0.1, 0.5, 1.0, 2.0]) {
        assert!((a - e).abs() < 1e-12, "{a} vs {e}");
    }
    assert!(c2.runs().iter().all(|r| r.params.wheels[0].harmonics[0].order == 1));

    // Sequence 1 and 2: NFF and CRF swap places, PRF stays at 210°.
    let c3 = load("case3_flat_sequences.toml");
    let at = |r: &wheeltrack::scenario::Run, kind| {
        let f = r.params.wheels[0].flats.iter().find(|f| f.kind == kind).unwrap();
        (f.position.to_degrees(), f.length.unwrap(), f.depth)
    };
    let runs = c3.runs();
    assert_eq!(runs.len(), 2);
    let close = |a: (f64, f64, f64), b: (f64, f64, f64)| (a.0 - b.0).abs() < 1e-9 && a.1 == b.1 && a.2 == b.2;
    assert!(close(at(&runs[0], FlatType::New), (90.0, 0.105, 3.0 * mm)));
    assert!(close(at(&runs[0], FlatType::PartiallyRounded), (210.0, 0.135, 3.0 * mm)));
    assert!(close(at(&runs[0], FlatType::CompletelyRounded), (330.0, 0.165, 3.0 * mm)));
    assert!(close(at(&runs[1], FlatType::New), (330.0, 0.105, 3.0 * mm)));
    assert!(close(at(&runs[1], FlatType::PartiallyRounded), (210.0, 0.135, 3.0 * mm)));
    assert!(close(at(&runs[1], FlatType::CompletelyRounded), (90.0, 0.165, 3.0 * mm)));
    assert_eq!(runs[0].params, Scenario::default_scenario().params, "sequence 1 is the default scenario");

    let c4 = load("case4_flat_speeds.toml");
    let speeds: Vec<f64> = c4.runs().iter().map(|r| kmh(&r.params.speed)).collect();
    for (v, e) in speeds.iter().zip([80.0, 120.0, 160.0]) {
        assert!((v - e).abs() < 1e-9);
    }
    assert!(c4.runs().iter().all(|r| r.params.wheels[0] == runs[0].params.wheels[0]));

    // Case 5: the harmonic wheel against a round one; PI(ψ) at ψ = 0 is
    // 0.125 sin(3π/8) + 0.1 sin(7π/8) + 0.075 sin(−π/8) mm.
    let c5 = load("case5_harmonic_wheel.toml");
    let r5 = c5.runs();
    assert!(r5[0].params.wheels[0].is_round());
    let pi_at = |h: &[wheeltrack::params::Harmonic], psi: f64| -> f64 {
        h.iter().map(|h| h.amplitude * (h.order as f64 * psi + h.phase).sin()).sum()
    };
    let h = &r5[1].params.wheels[0].harmonics;
    let expected = |psi: f64| {
        mm * (0.125 * (psi + 3.0 * PI / 8.0).sin() + 0.1 * (psi + 7.0 * PI / 8.0).sin() + 0.075 * (psi - PI / 8.0).sin()
            + 0.025 * (4.0 * psi).sin()
            + 0.005 * (12.0 * psi).sin())
    };
    for k in 0..360 {
        let psi = (k as f64).to_radians();
        assert!((pi_at(h, psi) - expected(psi)).abs() < 1e-15, "ψ = {k}°");
    }

    // Case 6: ω = two 95 mm CRFs end to end (centres one length apart),
    // u = two overlapping by half a length.
    let c6 = load("case6_combined_flats.toml");
    let pair = &c6.runs()[1].params.wheels[0].flats;
    assert_eq!(pair.len(), 4);
    let r = 0.46;
    assert!(((pair[1].position - pair[0].position) * r - 0.095).abs() < 1e-9);
    assert!(((pair[3].position - pair[2].position) * r - 0.0475).abs() < 1e-9);
    assert!((0.5 * (pair[0].position + pair[1].position) - PI / 2.0).abs() < 1e-9);
    assert!((0.5 * (pair[2].position + pair[3].position) - 1.5 * PI).abs() < 1e-9);
    assert!(pair.iter().all(|f| f.depth == 1e-3 && f.length == Some(0.095) && f.kind == FlatType::CompletelyRounded));

    // Case 7: the flats sit at the extremes of case 5's profile (to 0.01°).
    let c7 = load("case7_harmonic_plus_flats.toml");
    let (argmax, argmin) = {
        let n = 360_000;
        let psis = (0..n).map(|k| 2.0 * PI * k as f64 / n as f64);
        let max = psis.clone().max_by(|a, b| expected(*a).total_cmp(&expected(*b))).unwrap();
        let min = psis.min_by(|a, b| expected(*a).total_cmp(&expected(*b))).unwrap();
        (max, min)
    };
    let r7 = c7.runs();
    assert_eq!(r7.len(), 4);
    assert!(r7[0].params.wheels[0].flats.is_empty());
    for (run, (d, l)) in r7[1..].iter().zip([(1.0, 95.0), (0.5, 67.0), (0.1, 30.0)]) {
        assert_eq!(&run.params.wheels[0].harmonics, h, "case 5's harmonic wheel");
        let f = &run.params.wheels[0].flats;
        assert_eq!(f.len(), 2);
        assert!((f[0].position - argmax).abs().to_degrees() < 0.01 && (f[1].position - argmin).abs().to_degrees() < 0.01);
        assert!(f.iter().all(|f| (f.depth - d * mm).abs() < 1e-15 && (f.length.unwrap() - l * mm).abs() < 1e-15));
    }
}

#[test]
fn units_degrees_and_overrides() {
    let sc = Scenario::from_toml_str(
        r#"
duration = 0.1
speed = 30
[[wheel1.flats]]
type = "new"
depth = 1e-3
position_deg = 90
[[wheel1.harmonics]]
amplitude = 1e-4
order = 2
phase_deg = 45
[[wheel2.flats]]
type = "completely_rounded"
depth = 5e-4
position = 1.0
shape = "raised_cosine"
[[variants]]
label = "base defects"
[[variants]]
label = "fast, no flats"
speed_kmh = 72
duration = 0.05
[variants.wheel1]
flats = []
"#,
        "units.toml",
    )
    .unwrap();
    assert_eq!(sc.name, "units", "name defaults to the file stem");
    assert_eq!(sc.output_step, 1e-4, "default output step");
    assert_eq!(sc.params.speed.0, 30.0);
    let f = &sc.params.wheels[0].flats[0];
    assert!((f.position - PI / 2.0).abs() < 1e-15 && f.length.is_none() && f.shape == FlatShape::Paper);
    assert!((sc.params.wheels[0].harmonics[0].phase - PI / 4.0).abs() < 1e-15);
    assert_eq!(sc.params.wheels[1].flats[0].position, 1.0);
    assert_eq!(sc.params.wheels[1].flats[0].shape, FlatShape::RaisedCosine);
    let runs = sc.runs();
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[0].params, sc.params);
    assert_eq!(runs[0].duration, 0.1);
    assert_eq!(runs[0].slug.as_deref(), Some("base-defects"));
    // The variant replaces wheel 1's flats, keeps its harmonics and wheel 2.
    let p = &runs[1].params;
    assert!((p.speed.0 - 20.0).abs() < 1e-12);
    assert_eq!(runs[1].duration, 0.05);
    assert!(p.wheels[0].flats.is_empty());
    assert_eq!(p.wheels[0].harmonics, sc.params.wheels[0].harmonics);
    assert_eq!(p.wheels[1], sc.params.wheels[1]);
    assert_eq!(runs[1].slug.as_deref(), Some("fast-no-flats"));
}

#[test]
fn the_default_parameters_template_round_trips() {
    let sc = Scenario::from_toml_str(&default_parameters_toml(), "defaults.toml").unwrap();
    assert_eq!(sc.params, Params::default());
    assert_eq!(sc.duration, 0.1);
}

#[test]
fn unknown_keys_name_file_key_and_line() {
    let m = rejected("duration = 0.1\n\n[contact]\nmodel = \"winkler\"\nbedding_halflength = 0.04\n");
    assert!(m.contains("study.toml") && m.contains("`bedding_halflength`") && m.contains("line 5"), "{m}");
    assert!(m.contains("[contact]") && m.contains("bedding_half_length"), "names the table and the right key: {m}");

    let m = rejected("duration = 0.1\n[[variants]]\nlabel = \"a\"\nspeed_kmhh = 80\n");
    assert!(m.contains("`speed_kmhh`") && m.contains("line 4") && m.contains("[[variants]]"), "{m}");

    let m = rejected("duration = 0.1\n[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-3\nposition_deg = 9\nangle = 3\n");
    assert!(m.contains("`angle`") && m.contains("line 6"), "{m}");

    let m = rejected("duration = 0.1\nsped = 3\n");
    assert!(m.contains("`sped`") && m.contains("line 2"), "{m}");
}

#[test]
fn bad_values_give_one_clear_error() {
    let flat = |extra: &str| format!("duration = 0.1\n[[wheel1.flats]]\ntype = \"new\"\nposition_deg = 90\n{extra}\n");
    let m = rejected(&flat("depth = -1e-3"));
    assert!(m.contains("line 5: invalid parameter wheel[1].flat[1].depth = -0.001") && m.contains("(0, R/4"), "{m}");
    let m = rejected(&flat("depth = 1e-3\nlength = 3.0"));
    assert!(m.contains("line 6: invalid parameter wheel[1].flat[1].length = 3") && m.contains("circumference"), "{m}");
    let m = rejected("duration = 0.1\nspeed = -3\n");
    assert!(m.contains("line 2: invalid parameter speed = -3") && m.contains("[0, 150] m/s"), "{m}");
    let m = rejected("duration = 0.1\nspeed_kmh = -10\n");
    assert!(m.contains("speed_kmh = -10") && m.contains("km/h"), "{m}");
    let m = rejected("duration = 0.1\nspeed = 3\nspeed_kmh = 10\n");
    assert!(m.contains("speed") && m.contains("not both"), "{m}");
    let m = rejected(&flat("depth = 1e-3\nposition = 1.0"));
    assert!(m.contains("wheel1.flats[1]") && m.contains("not both"), "{m}");
    let m = rejected("duration = 0.1\n[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-3\n");
    assert!(m.contains("wheel1.flats[1]") && m.contains("position_deg"), "{m}");
    let m = rejected("duration = 0\n");
    assert!(m.contains("line 1: invalid parameter duration = 0") && m.contains("> 0"), "{m}");
    let m = rejected("duration = 0.01\noutput_step = 0.02\n");
    assert!(m.contains("output_step = 0.02") && m.contains("<= duration"), "{m}");
    let m = rejected("duration = 0.01\noutput_step = -1e-4\n");
    assert!(m.contains("output_step = -0.0001"), "{m}");
    let m = rejected("duration = 0.1\n[[wheel1.harmonics]]\namplitude = 1e-4\norder = -2\n");
    assert!(m.contains("line 4") && m.contains("-2"), "{m}");
    let m = rejected("duration = 0.1\n[[variants]]\nlabel = \"a b\"\n[[variants]]\nlabel = \"a-b\"\n");
    assert!(m.contains("variants.label") && m.contains("a-b"), "{m}");
    // A variant's own values are checked, and the error names the variant.
    let m = rejected("duration = 0.1\n[[variants]]\nlabel = \"deep\"\n[[variants.wheel1.flats]]\ntype = \"new\"\ndepth = 0.2\nposition = 1\n");
    assert!(m.contains("line 6: invalid parameter wheel[1].flat[1].depth (variant \"deep\") = 0.2"), "{m}");
    // Lines are found in tables and in the right one of several variants.
    let m = rejected("duration = 0.1\n[track]\nsleepers = 14\n\n[contact]\nsprings = 1\n");
    assert!(m.contains("line 6: invalid parameter contact.springs = 1"), "{m}");
    let m = rejected(
        "duration = 0.1\n[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-3\nposition = 1\n[[variants]]\nlabel = \"a\"\n\
         [[variants]]\nlabel = \"b\"\nspeed = 200\n[[variants.wheel1.flats]]\ntype = \"new\"\ndepth = 1e-3\nposition = 1\n\
         [[variants.wheel1.flats]]\ntype = \"new\"\nposition = 1\ndepth = 1\n",
    );
    assert!(m.contains("line 18: invalid parameter wheel[1].flat[2].depth (variant \"b\") = 1"), "{m}");
    let m = rejected("duration = 0.1\n[[variants]]\nlabel = \"a\"\n[[variants]]\nlabel = \"b\"\nspeed = 200\n");
    assert!(m.contains("line 6: invalid parameter speed (variant \"b\") = 200"), "{m}");
}

#[test]
fn the_vehicle_must_stay_on_the_rail_for_the_whole_duration() {
    // Half car from x = 3.7 m on the 9 m rail with a 40 mm bedding: 5.26 m of room.
    let room: f64 = 9.0 - 0.04 - 3.7;
    let v = 120.0 / 3.6;
    let ok = format!("duration = {}\nspeed_kmh = 120\n", 0.999 * room / v);
    assert!(Scenario::from_toml_str(&ok, "study.toml").is_ok());
    let m = rejected(&format!("duration = {}\nspeed_kmh = 120\n", 1.001 * room / v));
    assert!(m.contains("invalid parameter duration") && m.contains("speed = 33.3333 m/s") && m.contains("5.2600 m"), "{m}");
    // A variant at a higher speed runs off the rail where the base case does not.
    let m = rejected("duration = 0.15\nspeed_kmh = 120\n[[variants]]\nlabel = \"fast\"\nspeed_kmh = 160\n");
    assert!(m.contains("duration (variant \"fast\") = 0.15") && m.contains("160.0 km/h"), "{m}");
    // The moving force starts at 0 and may cross the whole rail.
    let mf = |t: f64| format!("duration = {t}\nspeed = 10\n[vehicle]\nmodel = \"moving_force\"\n");
    assert!(Scenario::from_toml_str(&mf(0.89), "study.toml").is_ok());
    assert!(rejected(&mf(0.91)).contains("duration"));
    // The moving track has no rail to leave, but the same limits on steps
    // (they were skipped there: 1e16 steps with no row between, so Ctrl-C
    // was never looked at).
    let moving = |duration: &str, step: &str| format!("duration = {duration}
output_step = {step}
[track]
kind = \"moving\"
");
    assert!(Scenario::from_toml_str(&moving("1000", "1e-3"), "study.toml").is_ok(), "33 km at 120 km/h");
    let m = rejected(&moving("1e12", "1e12"));
    assert!(m.contains("invalid parameter duration = 1000000000000") && m.contains("1e16 steps"), "{m}");
    let m = rejected(&moving("1e4", "1e3"));
    assert!(m.contains("invalid parameter output_step = 1000") && m.contains("between output rows"), "{m}");
}

#[test]
fn a_bedding_shorter_than_the_contact_zone_is_reported() {
    // The static contact zone of the round wheel is about ±9 mm; a ±3 mm
    // bedding loads its outermost spring already at rest.
    let sc = Scenario::from_toml_str("duration = 0.01\n[contact]\nbedding_half_length = 0.003\n", "study.toml").unwrap();
    match Simulation::new(sc.params.clone()) {
        Err(Error::BeddingTooShort { wheel: 1, half_length, automatic: false, t }) => {
            assert_eq!(half_length, 0.003);
            assert_eq!(t, 0.0);
        }
        other => panic!("expected BeddingTooShort for wheel 1, got {other:?}"),
    }
    // The default 40 mm bedding holds the same wheel.
    let sc = Scenario::from_toml_str("duration = 0.01\n", "study.toml").unwrap();
    assert!(Simulation::new(sc.params).is_ok());
}

/// Issue 9, item 3: `track.sleepers` alone brings its three modes per span;
/// `track.modes` given is kept; fewer than two per span are refused with the reason.
#[test]
fn track_modes_follow_the_sleepers_unless_given() {
    let s = Scenario::from_toml_str("duration = 0.01\n[track]\nsleepers = 100\n", "long.toml").unwrap();
    assert_eq!(s.params.track.mode_count(), 303);
    let s = Scenario::from_toml_str("duration = 0.01\n[track]\nsleepers = 100\nmodes = 250\n", "long.toml").unwrap();
    assert_eq!(s.params.track.mode_count(), 250);
    let m = rejected("duration = 0.01\n[track]\nsleepers = 100\nmodes = 45\n");
    assert!(m.contains("line 4: invalid parameter track.modes = 45: allowed at least 2 per span"), "{m}");
    assert!(m.contains("under-resolve the rail") && m.contains("default 3 per span (303; 12 for the Timoshenko rail)"), "{m}");
}

/// Issue 9, item 3: flats or harmonics with the moving force are refused,
/// naming the list and its line, in the base case and in a variant.
#[test]
fn the_moving_force_refuses_wheel_defects() {
    let base = "duration = 0.01\nspeed = 10\n[vehicle]\nmodel = \"moving_force\"\n";
    let m = rejected(&format!("{base}[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-3\nposition = 0\n"));
    assert!(m.contains("line 5: invalid parameter wheel1.flats = 1 flat: allowed none (no flats nor harmonics) with vehicle.model = moving_force"), "{m}");
    assert!(m.contains("the moving force has no wheel"), "{m}");
    let m = rejected(&format!("{base}[[wheel2.harmonics]]\namplitude = 1e-4\norder = 2\n[[wheel2.harmonics]]\namplitude = 1e-4\norder = 3\n"));
    assert!(m.contains("invalid parameter wheel2.harmonics = 2 harmonics"), "{m}");
    let m = rejected(&format!("{base}[[variants]]\nlabel = \"flat\"\n[variants.wheel1]\nflats = [{{ type = \"new\", depth = 1e-3, position = 0 }}]\n"));
    assert!(m.contains("line 8: invalid parameter wheel1.flats (variant \"flat\") = 1 flat"), "{m}");
    Scenario::from_toml_str(base, "round.toml").unwrap();
}

/// Issue 9, item 9: a NUL, another control character or a lone carriage
/// return gets a reason (a lone CR at the start gave `line 1, column 1: `),
/// and huge or tiny numbers print compactly (1e300 gave 301 digits).
#[test]
fn control_characters_and_huge_numbers_give_readable_reasons() {
    for (text, needle) in [
        ("\rduration = 0.1\n", "a carriage return (U+000D) without a line feed is not allowed"),
        ("dur\0ation = 0.1\n", "the control character U+0000 (NUL) is not allowed"),
        ("duration = 0.1\u{1}\n", "the control character U+0001 is not allowed"),
        ("duration = 0.1\nspeed = 10\rx = 1\n", "carriage return"),
    ] {
        let m = rejected(text);
        let reason = m.split_once(": ").and_then(|(_, r)| r.split_once(": ")).map_or("", |(_, r)| r);
        assert!(!reason.trim().is_empty(), "no reason: {m:?}");
        assert!(m.contains(needle), "{m:?}");
    }
    for (text, needle) in [
        ("duration = 0.1\nspeed_kmh = 1e300\n", "speed_kmh = 1e300: allowed in [0, 540] km/h"),
        ("duration = 0.1\n[track]\nsleepers = 1e300\n", "invalid type: floating point `1e300`, expected usize"),
        ("duration = 0.1\noutput_step = 1e-300\n", "output_step = 1e-300: allowed at least"),
        ("duration = 1e300\n", "duration = 1e300: allowed < 0.157800 s"),
        ("duration = 0.1\nspeed = -1.5e200\n", "speed = -1.5e200"),
    ] {
        let m = rejected(text);
        assert!(m.contains(needle) && m.len() < 600, "{m:?}");
    }
}

/// A run that cannot finish is refused (the issue: "nor wait on a call that
/// cannot finish"): a stationary vehicle is not bounded by the rail, so
/// `duration = 1e300` at speed 0 with one output row every 1e296 s was
/// accepted and would have run for ever, uninterruptible between rows.
#[test]
fn runs_that_cannot_finish_are_refused() {
    let m = rejected("duration = 1e300\nspeed = 0\noutput_step = 1e296\n");
    assert!(m.contains("line 1: invalid parameter duration = 1e300: allowed <= 100000 s: at most 1e9 steps of solver.step = 0.0001 s"), "{m}");
    let m = rejected("duration = 1e4\nspeed = 0\noutput_step = 1e3\n");
    assert!(m.contains("line 3: invalid parameter output_step = 1000: allowed <= 100 s: at most 1e6 steps"), "{m}");
    Scenario::from_toml_str("duration = 1e4\nspeed = 0\noutput_step = 100\n", "still.toml").unwrap();
}

/// Issue 26: serde's derived structs took an array by position
/// (`solver = [5e-5]` set the step, `track = [1.0, 2.0]` E = 1 Pa), past
/// the unknown-key check. Every table key, nested ones and those of a
/// variant, now refuses an array, naming the key and its line.
#[test]
fn an_array_where_a_table_belongs_is_refused_naming_the_key() {
    for (line, key) in [
        ("solver = [5e-5]", "solver"),
        ("impacts = [2.5]", "impacts"),
        ("contact = []", "contact"),
        ("track = []", "track"),
        ("track = [1.0, 2.0]", "track"),
        ("vehicle = [\"moving_force\"]", "vehicle"),
        ("wheel1 = []", "wheel1"),
        ("output = [[\"time\"]]", "output"),
        ("plot = [[]]", "plot"),
        ("sensors = [[40.0]]", "sensors[1]"),
        ("track = { irregularity = [\"fra\"] }", "track.irregularity"),
        ("wheel2 = { profile = [\"w.csv\"] }", "wheel2.profile"),
        ("wheel1 = { flats = [[\"new\", 1e-3, 0.1, 1.0]] }", "wheel1.flats[1]"),
        ("wheel1 = { harmonics = [{ amplitude = 1e-5, order = 1 }, [1e-5, 2]] }", "wheel1.harmonics[2]"),
        ("plot = { panels = [[[\"wheel[*].force_ratio\"]]] }", "plot.panels[1]"),
    ] {
        let m = rejected(&format!("duration = 0.1\n{line}\n"));
        assert!(m.starts_with("study.toml: line 2, column "), "{line}: {m}");
        assert!(m.ends_with(&format!(": {key}: expected a table, found an array")), "{line}: {m}");
    }
    // An array of tables where one table belongs, and inside [[variants]].
    let m = rejected("duration = 0.1\n[[solver]]\nstep = 5e-5\n");
    assert!(m.starts_with("study.toml: line 2, column 1: solver: expected a table, found an array"), "{m}");
    let m = rejected("duration = 0.1\n[[variants]]\nlabel = \"a\"\nwheel1 = [[]]\n");
    assert!(m.contains("line 4, column ") && m.ends_with("variants[1].wheel1: expected a table, found an array"), "{m}");
    let m = rejected("duration = 0.1\n[[variants]]\nlabel = \"a\"\n[[variants.wheel1]]\n");
    assert!(m.ends_with("variants[1].wheel1: expected a table, found an array"), "{m}");
    // Written as tables, the same values are read as before.
    let s = Scenario::from_toml_str("duration = 0.1\nsolver = { step = 5e-5 }\nimpacts = { threshold = 2.5 }\n", "study.toml").unwrap();
    assert_eq!((s.params.solver.step, s.params.impacts.threshold), (5e-5, 2.5));
}

/// Issue 26: any spacing <= 0, NaN included, silently became the default
/// min_wavelength/10. Now only 0 does (documented); negative and NaN are
/// refused, and so are negative or NaN wavelengths and lengths, by name.
#[test]
fn negative_or_nan_irregularity_keys_are_refused() {
    let rail = |extra: &str| format!("duration = 0.01\n[track.irregularity]\nspectrum = \"fra\"\n{extra}\n");
    for spacing in ["-5", "nan", "-nan", "-1.8e308", "-inf", "inf", "-1e-300"] {
        let m = rejected(&rail(&format!("spacing = {spacing}")));
        assert!(m.contains("invalid parameter track.irregularity.spacing = "), "{spacing}: {m}");
        assert!(m.contains("allowed in (0, min_wavelength/4] m, or 0 for min_wavelength/10"), "{spacing}: {m}");
    }
    for (key, value) in [("min_wavelength", "nan"), ("min_wavelength", "-1"), ("max_wavelength", "nan"), ("max_wavelength", "-3"), ("length", "nan"), ("length", "-200"), ("start", "nan")] {
        let m = rejected(&rail(&format!("{key} = {value}")));
        assert!(m.contains(&format!("invalid parameter track.irregularity.{key} = ")), "{key} = {value}: {m}");
    }
    // 0 is the default: the same rail as the spacing left out.
    let profile = |text: &str| Scenario::from_toml_str(text, "study.toml").unwrap().params.track.irregularity.unwrap().profile.unwrap();
    let (zero, default) = (profile(&rail("spacing = 0")), profile(&rail("")));
    assert_eq!(zero.spacing, 0.1, "min_wavelength/10 of the default 1 m");
    assert_eq!(zero, default);
}

/// Issue 26: a 10 MB value, key or table name is echoed clipped to 80
/// characters and "…", a file name to 240 (it was echoed whole: a 10 MB
/// error line).
#[test]
fn huge_values_and_keys_are_echoed_clipped() {
    let huge = "a".repeat(10_000_000);
    for (text, reason) in [
        (format!("duration = \"{huge}\"\n"), "expected f64"),
        (format!("duration = 0.1\n{huge} = 1\n"), "unknown field"),
        (format!("duration = 0.1\n[{huge}]\n"), "unknown field"),
        (format!("duration = 0.1\n[track]\n{huge} = 1\n"), "unknown field"),
        (format!("duration = 0.1\nname = \"{huge}\"\n"), "at most 100 letters"),
        (format!("duration = 0.1\n[[variants]]\nlabel = \"{huge}\"\n"), "at most 100 characters"),
        (format!("duration = 0.1\n[output]\nvariables = [\"{huge}\"]\n"), "matches no output"),
        (format!("duration = 0.1\n[wheel1.profile]\nfile = \"{huge}\"\n"), "cannot read"),
    ] {
        let m = rejected(&text);
        let head: String = text.chars().take(40).collect();
        let kept = if reason == "cannot read" { 240 } else { 80 };
        let clipped = format!("{}…", "a".repeat(kept));
        assert!(m.contains(&clipped) && !m.contains(&"a".repeat(kept + 1)), "{head}…: {}", m.chars().take(300).collect::<String>());
        assert!(m.contains(reason), "{head}…: {m}");
        assert!(m.len() < 1200, "{head}…: {} bytes: {m}", m.len());
    }
    // Where no list of allowed keys follows, the whole line stays short.
    let m = rejected(&format!("duration = \"{huge}\"\n"));
    assert!(m.len() < 300, "{} bytes: {m}", m.len());
    // A long title is a title: accepted.
    assert!(Scenario::from_toml_str(&format!("duration = 0.01\ntitle = \"{huge}\"\n"), "study.toml").is_ok());
}

/// Issue 26: a scenario saved with a UTF-8 byte-order mark reads the same
/// as without; what is not a regular file, or is over 64 MiB, is refused
/// before it is read (a FIFO would block at open, /dev/zero fill memory).
#[test]
fn scenario_files_are_read_only_if_regular_and_within_64_mib() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("scenario-files-input-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for path in [scenarios_dir().join("default.toml"), scenarios_dir().join("train.toml")] {
        let bom = dir.join(path.file_name().unwrap());
        std::fs::write(&bom, [b"\xEF\xBB\xBF".as_slice(), &std::fs::read(&path).unwrap()].concat()).unwrap();
        let (with, without) = (Scenario::load(&bom).unwrap(), Scenario::load(&path).unwrap());
        assert_eq!(with, without, "{}", path.display());
    }
    let refused = |path: &Path| match Scenario::load(path) {
        Ok(_) => panic!("{} accepted", path.display()),
        Err(e) => e.to_string(),
    };
    let m = refused(Path::new("/dev/zero"));
    assert_eq!(m, "/dev/zero: cannot read: not a regular file but a character device");
    let m = refused(&dir);
    assert!(m.ends_with("cannot read: not a regular file but a directory"), "{m}");
    let fifo = dir.join("fifo.toml");
    let status = std::process::Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(status.success(), "mkfifo");
    // Opening a FIFO for reading blocks until a writer comes: refused
    // from its metadata, this returns (a hang would be this test's timeout).
    let m = refused(&fifo);
    assert!(m.ends_with("cannot read: not a regular file but a FIFO (named pipe)"), "{m}");
    let sparse = dir.join("sparse.toml");
    std::fs::File::create(&sparse).unwrap().set_len(65 * 1024 * 1024).unwrap();
    let m = refused(&sparse);
    assert!(m.ends_with("cannot read: 68157440 bytes, larger than the 64 MiB (67108864 bytes) an input file may have"), "{m}");
    std::fs::remove_dir_all(&dir).unwrap();
}
