//! Every parameter of the FMU, in value-reference order: declared once,
//! each through its accessors into [`Config`](super::Config), with its unit,
//! description and fixed range; each Enumeration parameter followed by its
//! Integer twin.

use super::config::{count_setter, flat_slots, harmonic_slots, Access};
use super::enumerations::{CONTACT_MODEL, FLAT_SHAPE, FLAT_TYPE, INTEGRATION_METHOD, RAIL_BEAM, TRACK_KIND, VEHICLE_MODEL, WINDOW_PER};
use super::kinds::{FlatField, HarmonicField, TextField, VarType};
use super::proto::{integer, optional, real, zero_is_none, Proto};
use super::rail_spectrum::rail_generation_parameters;
use crate::outputs::{MAX_SENSORS, MAX_WHEELS};
use crate::params::{
    default_wheel_offset, ContactModel, RailBeam, SHEAR_COEFFICIENT, SHEAR_MODULUS, IntegrationMethod, Range, TrackKind, VehicleModel, WindowPer, ANGLE, AREA, BEDDING_MODULUS, CARS, CAR_SPACING,
    DAMPING, DENSITY, FLAT_DEPTH, FLAT_LENGTH, HALF_BOGIE_DISTANCE, HALF_WHEELBASE, HARMONIC_AMPLITUDE, HARMONIC_ORDER, HERTZ_CONSTANT,
    IMPACT_THRESHOLD, INERTIA, MAX_MODES, MAX_WHEEL_RADIUS, MAX_WINDOW_SLEEPERS, MOVING_FORCE, POISSON_RATIO, POSITION, RAIL_DAMPING_RATIO,
    SECOND_MOMENT, SHEAR_STIFFNESS, SLEEPERS, SLEEPER_SPACING, SPRINGS, STEP, STIFFNESS, TOLERANCE, TRACK_MASS, VEHICLE_MASS, WHEELSETS, WHEEL_OFFSET,
    WHEEL_RADIUS, WINDOW_MARGIN, YOUNGS_MODULUS,
};

macro_rules! real_field {
    ($name:literal, $unit:literal, $desc:literal, $($path:ident).+) => {
        real($name, $unit, $desc, |c| c.params.$($path).+, |c, v| c.params.$($path).+ = v)
    };
}

/// A Real parameter of an `Option<f64>` field: 0 reads and writes `None`
/// (the default the description names).
macro_rules! optional_field {
    ($name:literal, $unit:literal, $desc:literal, $($path:ident).+) => {
        real($name, $unit, $desc, |c| optional(c.params.$($path).+), |c, v| c.params.$($path).+ = zero_is_none(v))
    };
}

macro_rules! count_field {
    ($name:literal, $desc:literal, $($path:ident).+, $range:expr) => {
        integer($name, $desc, Some($range), |c| i32::try_from(c.params.$($path).+).unwrap_or(i32::MAX), |c, v| {
            c.params.$($path).+ = count_setter(v)?;
            Ok(())
        })
    };
}

/// An Integer parameter coding a Rust enum field, of enumeration type
/// `$enumeration`: each code with its variant and the message for any other
/// value. The range is that of the enumeration's items (`build` checks that
/// the setter accepts exactly those codes).
macro_rules! enum_field {
    ($name:literal, $desc:literal, $($path:ident).+, $enumeration:expr, $error:literal, [$($code:literal => $variant:path),+ $(,)?]) => {
        Proto { enumeration: Some(&$enumeration), ..integer(
            $name,
            $desc,
            Some($enumeration.range()),
            |c| match c.params.$($path).+ {
                $($variant => $code),+
            },
            |c, v| {
                c.params.$($path).+ = match v {
                    $($code => $variant,)+
                    _ => return Err($error.into()),
                };
                Ok(())
            },
        ) }
    };
}

/// The range of `sensors.count`.
pub(super) const SENSOR_COUNT: Range = Range::integers(0, MAX_SENSORS);

pub(super) fn parameters() -> Vec<Proto> {
    let mut p = vec![
        real_field!("track.youngs_modulus", "N/m2", "Young's modulus of the rail E (> 0)", track.youngs_modulus).range(YOUNGS_MODULUS),
        real_field!("track.second_moment", "m4", "second moment of area of the rail I (> 0)", track.second_moment).range(SECOND_MOMENT),
        real_field!("track.area", "m2", "cross-section area of the rail S (> 0)", track.area).range(AREA),
        real_field!("track.density", "kg/m3", "rail density rho (> 0)", track.density).range(DENSITY),
        real_field!("track.poisson_ratio", "1", "Poisson's ratio of the rail nu, in (-1, 0.5) (unused by the Euler-Bernoulli rail)", track.poisson_ratio).range(POISSON_RATIO),
        real_field!("track.sleeper_spacing", "m", "sleeper spacing l (> 0); the rail has track.sleepers + 1 spans", track.sleeper_spacing).range(SLEEPER_SPACING),
        count_field!("track.sleepers", "number of sleepers m, in 1..=2000", track.sleepers, SLEEPERS),
        integer(
            "track.modes",
            "number of assumed sine modes of the rail n: 0 (the default) for 3 per span, 3*(track.sleepers + 1) (12 per span for track.rail_beam = 1, the Timoshenko rail); else at least 2 per span, 2*(track.sleepers + 1), and at most 6003",
            Some(Range::integers(0, MAX_MODES)),
            |c| c.params.track.modes.map_or(0, |n| i32::try_from(n).unwrap_or(i32::MAX)),
            |c, v| {
                c.params.track.modes = Some(count_setter(v)?).filter(|&n| n != 0);
                Ok(())
            },
        ),
        real_field!("track.railpad_stiffness", "N/m", "rail pad stiffness k_t (> 0)", track.railpad_stiffness).range(STIFFNESS),
        real_field!("track.railpad_damping", "N.s/m", "rail pad damping c_t (>= 0)", track.railpad_damping).range(DAMPING),
        real_field!("track.sleeper_mass", "kg", "half sleeper mass m_s (> 0)", track.sleeper_mass).range(TRACK_MASS),
        real_field!("track.ballast_stiffness", "N/m", "ballast stiffness k_s (> 0)", track.ballast_stiffness).range(STIFFNESS),
        real_field!("track.ballast_damping", "N.s/m", "ballast damping c_s (>= 0)", track.ballast_damping).range(DAMPING),
        real_field!("track.ballast_mass", "kg", "ballast mass under one sleeper m_b (> 0)", track.ballast_mass).range(TRACK_MASS),
        real_field!("track.subgrade_stiffness", "N/m", "subgrade stiffness k_g (> 0)", track.subgrade_stiffness).range(STIFFNESS),
        real_field!("track.subgrade_damping", "N.s/m", "subgrade damping c_g (>= 0)", track.subgrade_damping).range(DAMPING),
        real_field!("track.shear_stiffness", "N/m", "ballast shear stiffness k_b (>= 0)", track.shear_stiffness).range(SHEAR_STIFFNESS),
        real_field!("track.shear_damping", "N.s/m", "ballast shear damping c_b (>= 0)", track.shear_damping).range(DAMPING),
        real_field!("track.rail_damping_ratio", "1", "modal damping ratio of the rail zeta_r, in [0, 1)", track.rail_damping_ratio).range(RAIL_DAMPING_RATIO),
        enum_field!(
            "track.kind",
            "track: 0 the finite pinned rail of track.sleepers, 1 a moving window of the same track that follows the vehicle (no length limit)",
            track.kind,
            TRACK_KIND,
            "0 (finite) or 1 (moving)",
            [0 => TrackKind::Finite, 1 => TrackKind::Moving]
        ),
        real_field!(
            "track.window_margin",
            "m",
            "track.kind = 1: least track kept between every wheel's contact zone and each end of the moving window, in [0.6, 50]",
            track.window_margin
        )
        .range(WINDOW_MARGIN),
        integer(
            "track.window_sleepers",
            "track.kind = 1: sleepers in the moving window: 0 (the default) for the fewest that keep track.window_margin; else at most 400 and at least that number",
            Some(Range::integers(0, MAX_WINDOW_SLEEPERS)),
            |c| c.params.track.window_sleepers.map_or(0, |n| i32::try_from(n).unwrap_or(i32::MAX)),
            |c, v| {
                c.params.track.window_sleepers = Some(count_setter(v)?).filter(|&n| n != 0);
                Ok(())
            },
        ),
        enum_field!(
            "track.window_per",
            "track.kind = 1: 0 one window per group of bogies closer than track.window_margin to the next (the default), 1 one window for all wheels",
            track.window_per,
            WINDOW_PER,
            "0 (wheel_group) or 1 (vehicle)",
            [0 => WindowPer::WheelGroup, 1 => WindowPer::Vehicle]
        ),
        enum_field!(
            "vehicle.model",
            "load model: 0 moving constant force, 1 5-DOF half car, 2 10-DOF full car, 3 train of vehicle.cars full cars, 4 vehicle.wheelsets bare wheelsets under an outside vehicle (on the finite track, track.kind = 0, every wheel must fit on the rail: a full car spans 20.5 m)",
            vehicle.model,
            VEHICLE_MODEL,
            "0 (moving force), 1 (half car), 2 (full car), 3 (train) or 4 (wheelsets)",
            [0 => VehicleModel::MovingForce, 1 => VehicleModel::HalfCar, 2 => VehicleModel::FullCar, 3 => VehicleModel::Train, 4 => VehicleModel::Wheelsets]
        ),
        real_field!("vehicle.moving_force", "N", "moving constant load P (vehicle.model = 0), in (0, 1e7], downward", vehicle.moving_force).range(MOVING_FORCE),
        real_field!("vehicle.body_mass", "kg", "car body mass over one bogie, one rail m_c (> 0); for the full car and each train car M_c = 2 m_c (M_c has no parameter of its own)", vehicle.body_mass).range(VEHICLE_MASS),
        real_field!("vehicle.bogie_mass", "kg", "bogie frame mass, one rail m_t (> 0)", vehicle.bogie_mass).range(VEHICLE_MASS),
        real_field!("vehicle.bogie_inertia", "kg.m2", "bogie pitch inertia, one rail J_t (> 0)", vehicle.bogie_inertia).range(INERTIA),
        real_field!("vehicle.wheel_mass", "kg", "wheel (half wheelset) mass m_w (> 0)", vehicle.wheel_mass).range(VEHICLE_MASS),
        real_field!("vehicle.primary_stiffness", "N/m", "primary suspension stiffness per axle box k_1 (> 0)", vehicle.primary_stiffness).range(STIFFNESS),
        real_field!("vehicle.primary_damping", "N.s/m", "primary suspension damping per axle box c_1 (>= 0)", vehicle.primary_damping).range(DAMPING),
        real_field!("vehicle.secondary_stiffness", "N/m", "secondary suspension stiffness per bogie side k_2 (> 0)", vehicle.secondary_stiffness).range(STIFFNESS),
        real_field!("vehicle.secondary_damping", "N.s/m", "secondary suspension damping per bogie side c_2 (>= 0)", vehicle.secondary_damping).range(DAMPING),
        real_field!("vehicle.half_wheelbase", "m", "half of the bogie wheelbase l_t (> 0)", vehicle.half_wheelbase).range(HALF_WHEELBASE),
        real_field!("vehicle.body_inertia", "kg.m2", "car body pitch inertia, one rail J_c (> 0; full car and train, whose body has the mass 2*m_c)", vehicle.body_inertia).range(INERTIA),
        real_field!("vehicle.half_bogie_distance", "m", "half the distance between the bogie centres l_c, finite and > vehicle.half_wheelbase (full car and train)", vehicle.half_bogie_distance).range(HALF_BOGIE_DISTANCE),
        count_field!("vehicle.cars", "number of full cars of a train (vehicle.model = 3), in 1..=8", vehicle.cars, CARS),
        real_field!("vehicle.car_spacing", "m", "distance between neighbouring cars' centres (vehicle.model = 3), finite and > 2*l_c + 2*l_t", vehicle.car_spacing).range(CAR_SPACING),
        real_field!("wheel.radius", "m", "nominal wheel radius R (> 0), every wheel", vehicle.wheel_radius).range(WHEEL_RADIUS),
        real(
            "vehicle.initial_position",
            "m",
            "start position of the front wheel (or the moving force) along the rail; 0 = default: 0 for the moving force, else the last wheel at 2*l (2*l_t + 2*l for the half car); on the finite track every wheel and bedding point must lie inside the rail",
            |c| optional(c.params.vehicle.initial_position),
            |c, v| c.params.vehicle.initial_position = zero_is_none(v),
        )
        .range(POSITION),
    ];
    for w in 0..MAX_WHEELS {
        let which = match w {
            0 => " (the front wheel)".to_string(),
            _ => String::new(),
        };
        p.push(Proto {
            name: format!("wheel[{}].initial_angle", w + 1),
            kind: VarType::Real,
            unit: "rad",
            description: format!("initial rotation angle of wheel {}{which} theta_{}0, in [-1000, 1000]", w + 1, w + 1),
            range: Some(ANGLE),
            enumeration: None,
            access: Access::InitialAngle(w),
        });
    }
    p.extend([
        enum_field!(
            "contact.model",
            "contact law: 0 Hertz point contact, 1 Winkler bedding (the paper's non-Hertzian model)",
            contact.model,
            CONTACT_MODEL,
            "0 (Hertz) or 1 (Winkler)",
            [0 => ContactModel::Hertz, 1 => ContactModel::Winkler]
        ),
        real(
            "contact.hertz_constant",
            "m/N^(2/3)",
            "Hertz constant G (> 0); 0 = default 4.57e-8*R^(-0.149) (Zhai, conical tread)",
            |c| optional(c.params.contact.hertz_constant),
            |c, v| c.params.contact.hertz_constant = zero_is_none(v),
        )
        .range(Range::closed(0.0, HERTZ_CONSTANT.max.unwrap_or(0.0))),
        count_field!("contact.springs", "number of Winkler bedding springs n_c, in 3..=10000", contact.springs, SPRINGS),
        optional_field!(
            "contact.bedding_half_length",
            "m",
            "Winkler bedding half-length delta_b, in (0, R); 0 = automatic (starts at 0.04 and grows, same spring spacing and stiffness, where the contact zone reaches its outermost spring); an explicit one too short for the contact zone is an error",
            contact.bedding_half_length
        )
        .range(Range { min: Some(0.0), min_open: false, max: Some(MAX_WHEEL_RADIUS), max_open: true }),
        real(
            "contact.bedding_modulus",
            "N/m2",
            "Winkler bedding modulus K_W (> 0); 0 = default 3/(4*sqrt(2R)*G^(3/2)), which agrees with Hertz for a round wheel",
            |c| optional(c.params.contact.bedding_modulus),
            |c, v| c.params.contact.bedding_modulus = zero_is_none(v),
        )
        .range(Range::closed(0.0, BEDDING_MODULUS.max.unwrap_or(0.0))),
    ]);
    for w in 0..MAX_WHEELS {
        for j in 0..harmonic_slots(w) {
            let p0 = format!("wheel[{}].harmonic[{}]", w + 1, j + 1);
            let of = format!("harmonic {} of wheel {}", j + 1, w + 1);
            p.push(Proto {
                name: format!("{p0}.amplitude"),
                kind: VarType::Real,
                unit: "m",
                description: format!("half amplitude A of {of} (radius deficit A*sin(f*psi + chi)), |A| < 0.1*R; 0 = unused"),
                range: Some(HARMONIC_AMPLITUDE),
                enumeration: None,
                access: Access::Harmonic(w, j, HarmonicField::Amplitude),
            });
            p.push(Proto {
                name: format!("{p0}.order"),
                kind: VarType::Integer,
                unit: "",
                description: format!("order f (waves per revolution) of {of}, in 1..=100"),
                range: Some(HARMONIC_ORDER),
                enumeration: None,
                access: Access::Harmonic(w, j, HarmonicField::Order),
            });
            p.push(Proto {
                name: format!("{p0}.phase"),
                kind: VarType::Real,
                unit: "rad",
                description: format!("phase chi of {of}, in [-1000, 1000]"),
                range: Some(ANGLE),
                enumeration: None,
                access: Access::Harmonic(w, j, HarmonicField::Phase),
            });
        }
        for k in 0..flat_slots(w) {
            let p0 = format!("wheel[{}].flat[{}]", w + 1, k + 1);
            let of = format!("flat {} of wheel {}", k + 1, w + 1);
            let field = |name: &str, kind, unit, description: String, range, f| Proto {
                name: format!("{p0}.{name}"),
                kind,
                unit,
                description,
                range,
                enumeration: None,
                access: Access::Flat(w, k, f),
            };
            p.push(Proto { enumeration: Some(&FLAT_TYPE), ..field("type", VarType::Integer, "", format!("type of {of}: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF"), Some(FLAT_TYPE.range()), FlatField::Type) });
            p.push(field("depth", VarType::Real, "m", format!("depth d of {of}, in (0, R/4)"), Some(FLAT_DEPTH), FlatField::Depth));
            p.push(field("length", VarType::Real, "m", format!("length l_F of {of}, in (0, 2*pi*R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4*sqrt(Rd), PRF their mean)"), Some(FLAT_LENGTH), FlatField::Length));
            p.push(field("position", VarType::Real, "rad", format!("centre angle chi_F of {of} on the tread, in [-1000, 1000]"), Some(ANGLE), FlatField::Position));
            p.push(Proto { enumeration: Some(&FLAT_SHAPE), ..field("shape", VarType::Integer, "", format!("profile of {of}: 0 paper (d*cos(u*pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine"), Some(FLAT_SHAPE.range()), FlatField::Shape) });
        }
    }
    p.push(real_field!(
        "solver.step",
        "s",
        "internal step h of solver.method, in [1e-7, 1e-3] and within the method's stability bound (checked at initialization); a communication step H runs ceil(H/h) equal substeps, at most 1e7 (a longer step is refused) (exact linear: whole steps h, then exponential RK4 for a remainder)",
        solver.step
    )
    .range(STEP));
    p.push(real_field!(
        "solver.tolerance",
        "1",
        "largest accepted estimate of one step's contact force error relative to the static wheel load, in [1e-8, 1]; a step above it is split in halves down to solver.step/64 (not used by the exact linear method)",
        solver.tolerance
    )
    .range(TOLERANCE));
    p.push(enum_field!(
        "solver.method",
        "time integrator: 0 classical RK4 (the paper's method, the reference; h*omega_n <= 2.5 for the highest rail mode), 1 exponential RK4 (ETDRK4: the rail modes integrated exactly), 2 exact linear (the moving force on the finite track only: the whole track propagated exactly per step), 3 auto (the default: 2 for the moving force on the finite track, else 1; fmi2ExitInitializationMode logs the one that runs)",
        solver.method,
        INTEGRATION_METHOD,
        "0 (RK4), 1 (exponential RK4), 2 (exact linear) or 3 (auto)",
        [
            0 => IntegrationMethod::Rk4,
            1 => IntegrationMethod::ExponentialRk4,
            2 => IntegrationMethod::ExactLinear,
            3 => IntegrationMethod::Auto,
        ]
    ));
    p.push(real_field!(
        "observation_point",
        "m",
        "observation point x_obs inside the rail (0, L) for rail.observed_displacement; the pad force and sleeper displacement are taken at the nearest sleeper",
        observation_point
    )
    .range(POSITION));
    p.push(integer(
        "sensors.count",
        "number of active wayside sensors, in 0..=16: sensor[1] to sensor[sensors.count] report, the other slots output 0",
        Some(SENSOR_COUNT),
        |c| c.sensor_count,
        |c, v| {
            count_setter(v)?;
            c.sensor_count = v;
            Ok(())
        },
    ));
    for k in 0..MAX_SENSORS {
        p.push(Proto {
            name: format!("sensor[{}].position", k + 1),
            kind: VarType::Real,
            unit: "m",
            description: format!(
                "position of wayside sensor {} along the track, in [-1e7, 1e7] (used when sensors.count >= {}); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false",
                k + 1,
                k + 1
            ),
            range: Some(POSITION),
            enumeration: None,
            access: Access::SensorPosition(k),
        });
    }
    // Last, so that adding them kept every other value reference.
    for w in 0..MAX_WHEELS {
        p.push(Proto {
            name: format!("wheel[{}].profile_file", w + 1),
            kind: VarType::String,
            unit: "",
            description: format!(
                "measured profile of wheel {} (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none",
                w + 1
            ),
            range: None,
            enumeration: None,
            access: Access::Text(TextField::WheelProfile(w)),
        });
    }
    for w in 0..MAX_WHEELS {
        p.push(Proto {
            name: format!("wheel[{}].profile_max_order", w + 1),
            kind: VarType::Integer,
            unit: "",
            description: format!("highest harmonic order kept of wheel[{}].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples", w + 1),
            range: Some(Range::integers(0, crate::profile::MAX_WHEEL_SAMPLES / 2)),
            enumeration: None,
            access: Access::ProfileMaxOrder(w),
        });
    }
    p.push(Proto {
        name: "track.irregularity_file".into(),
        kind: VarType::String,
        unit: "",
        description: "rail irregularity along the track (docs/model.md 5.1): a CSV file with position_m and dip_m, dip_mm, height_m or height_mm, relative to the FMU's resources folder; every wheel meets it at its own track position and wheel[i].rail_irregularity adds to it; empty = none".into(),
        range: None,
        enumeration: None,
        access: Access::Text(TextField::RailProfile),
    });
    p.extend(rail_generation_parameters());
    // ----- Impact statistics (issue 13): the threshold the outputs
    // `wheel[i].impact_*` count with, so that a sweep point that sets it
    // runs through the FMU as natively. -----
    p.push(real_field!(
        "impacts.threshold",
        "1",
        "smallest passage peak F/P_w (P_w with body.external_force at initialization) that counts as an impact in wheel[i].impact_count, impact_min, impact_mean and impact_max (docs/model.md 8.1), finite and > 0",
        impacts.threshold
    )
    .range(IMPACT_THRESHOLD));
    // ----- Sensor passages (issue 10, model.md 2.1), after every earlier
    // parameter so that their value references stay. -----
    p.push(integer(
        "track.passage_sleepers",
        "track.kind = 1: sleepers of the stretch each sensor passage runs on, centred on its sensors (model.md 2.1): 0 for none (the sensors read from the moving window), else in 40..=400; used where it is at least twice one window for the whole vehicle (at the default margin 62 sleepers for the half car, 122 for the full car; default 159)",
        Some(Range::integers(0, MAX_WINDOW_SLEEPERS)),
        |c| i32::try_from(c.params.track.passage_sleepers).unwrap_or(i32::MAX),
        |c, v| {
            c.params.track.passage_sleepers = count_setter(v)?;
            Ok(())
        },
    ));
    // ----- Integer twins of the Enumeration parameters (issue 28), last so
    // that adding them kept every other value reference. -----
    let twins: Vec<Proto> = p.iter_mut().filter_map(integer_twin).collect();
    p.extend(twins);
    // ----- The wheelsets under an outside vehicle (issue 29, model.md 3.4),
    // after the twins so that every earlier value reference stays. -----
    p.push(count_field!(
        "vehicle.wheelsets",
        "vehicle.model = 4: number of bare wheelsets, in 1..=32, each of mass vehicle.wheel_mass at wheel[i].offset behind wheel 1 and pushed down by the input wheel[i].suspension_force",
        vehicle.wheelsets,
        WHEELSETS
    ));
    for w in 0..MAX_WHEELS {
        let rule = match w {
            0 => "0 (the offsets are measured from wheel 1)".to_string(),
            _ => format!("in [0, 2000] m, greater than wheel[{w}].offset for the wheelsets in use"),
        };
        p.push(Proto {
            name: format!("wheel[{}].offset", w + 1),
            kind: VarType::Real,
            unit: "m",
            description: format!(
                "vehicle.model = 4: distance of wheelset {} behind wheel 1 along the rail, {rule}; default {} m (2.5 m apart: two wheelsets stand as the half car's)",
                w + 1,
                default_wheel_offset(w)
            ),
            range: Some(if w == 0 { Range::closed(0.0, 0.0) } else { WHEEL_OFFSET }),
            enumeration: None,
            access: Access::WheelOffset(w),
        });
    }
    // ----- The Timoshenko rail (issue 31, model.md 2.3), after the
    // wheelsets so that every earlier value reference stays. -----
    let mut beam = enum_field!(
        "track.rail_beam",
        "beam theory of the rail: 0 Euler-Bernoulli (the paper's), 1 Timoshenko (shear deformation kappa*G*A and rotary inertia rho*I: two modes per wavenumber, track.modes of each branch)",
        track.rail_beam,
        RAIL_BEAM,
        "0 (euler_bernoulli) or 1 (timoshenko)",
        [0 => RailBeam::EulerBernoulli, 1 => RailBeam::Timoshenko]
    );
    let beam_twin = integer_twin(&mut beam);
    p.push(beam);
    p.extend(beam_twin);
    p.push(real_field!("track.shear_modulus", "N/m2", "track.rail_beam = 1: shear modulus of the rail G (> 0)", track.shear_modulus).range(SHEAR_MODULUS));
    p.push(real_field!("track.shear_coefficient", "1", "track.rail_beam = 1: shear coefficient kappa of the rail section, in (0, 1] (0.4 for a rail)", track.shear_coefficient).range(SHEAR_COEFFICIENT));
    // ----- A track that varies along its length (issue 32, model.md 2.4),
    // after the Timoshenko rail's. -----
    p.extend(track_section_parameters());
    p
}

/// The two String parameters, appended after every earlier parameter.
fn track_section_parameters() -> [Proto; 2] {
    [
        Proto {
            name: "track.sections".into(),
            kind: VarType::String,
            unit: "",
            description: "ranges of the track with support properties of their own (docs/model.md 2.4): a TOML inline array of tables with the keys of [[track.sections]], e.g. [{from = 30.0, to = 50.0, ballast_stiffness = 9.6e8}] (from, to in m on the sleeper numbering x = j*l; any of railpad_stiffness, railpad_damping, sleeper_mass, ballast_stiffness, ballast_damping, ballast_mass, subgrade_stiffness, subgrade_damping, shear_stiffness, shear_damping); empty = none".into(),
            range: None,
            enumeration: None,
            access: Access::Text(TextField::Sections),
        },
        Proto {
            name: "track.voids".into(),
            kind: VarType::String,
            unit: "",
            description: "hanging sleepers (docs/model.md 2.4): a TOML inline array of tables with the keys of [[track.voids]], e.g. [{sleeper = 7, gap = 1e-3}] (sleeper index j or at, a position in m; gap in [0, 0.05] m: the ballast carries no force until the sleeper has moved down by it); empty = none".into(),
            range: None,
            enumeration: None,
            access: Access::Text(TextField::Voids),
        },
    ]
}


/// The suffix of an Enumeration parameter's Integer twin ([`integer_twin`]).
pub const TWIN_SUFFIX: &str = "_code";

/// For an Enumeration parameter: its Integer twin `<name>_code`, for masters
/// that see only Real, Integer, Boolean and String variables (libcosim warns
/// "FMI 2.0 Enumeration variable type not supported" and skips them). The
/// twin has the same access, so it is a second name of the same value:
/// setting either sets it, getting either returns it; its range is the
/// enumeration's codes. Both descriptions say so (the Enumeration's is
/// extended here).
pub(super) fn integer_twin(proto: &mut Proto) -> Option<Proto> {
    let enumeration = proto.enumeration?;
    let twin = format!("{}{TWIN_SUFFIX}", proto.name);
    let codes: Vec<String> = enumeration.items.iter().map(|(name, value, _)| format!("{value} {name}")).collect();
    let description = format!(
        "{}; the Integer twin of the Enumeration {} (codes {}) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it",
        proto.description,
        proto.name,
        codes.join(", ")
    );
    proto.description = format!(
        "{}; the same value as the Integer {twin} (for masters without Enumeration variables): setting either sets it, getting either returns it",
        proto.description
    );
    Some(Proto {
        name: twin,
        kind: VarType::Integer,
        unit: "",
        description,
        range: Some(enumeration.range()),
        enumeration: None,
        access: proto.access,
    })
}
