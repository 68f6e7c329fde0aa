// Generated from the variable table (src/fmi2/variables.rs); do not edit.
// Regenerate: WHEELTRACK_BLESS=1 cargo test --release --test header_up_to_date
//! Value references of every FMI variable, as C constants for `include/wheeltrack.h`.

use super::types::fmi2ValueReference;

/// `track.youngs_modulus` (parameter Real, N/m2): Young's modulus of the rail E (> 0)
pub const WT_VR_TRACK_YOUNGS_MODULUS: fmi2ValueReference = 1;
/// `track.second_moment` (parameter Real, m4): second moment of area of the rail I (> 0)
pub const WT_VR_TRACK_SECOND_MOMENT: fmi2ValueReference = 2;
/// `track.area` (parameter Real, m2): cross-section area of the rail S (> 0)
pub const WT_VR_TRACK_AREA: fmi2ValueReference = 3;
/// `track.density` (parameter Real, kg/m3): rail density rho (> 0)
pub const WT_VR_TRACK_DENSITY: fmi2ValueReference = 4;
/// `track.poisson_ratio` (parameter Real, 1): Poisson's ratio of the rail nu, in (-1, 0.5) (unused by the Euler-Bernoulli rail)
pub const WT_VR_TRACK_POISSON_RATIO: fmi2ValueReference = 5;
/// `track.sleeper_spacing` (parameter Real, m): sleeper spacing l (> 0); the rail has track.sleepers + 1 spans
pub const WT_VR_TRACK_SLEEPER_SPACING: fmi2ValueReference = 6;
/// `track.sleepers` (parameter Integer): number of sleepers m, in 1..=2000
pub const WT_VR_TRACK_SLEEPERS: fmi2ValueReference = 7;
/// `track.modes` (parameter Integer): number of assumed sine modes of the rail n: 0 (the default) for 3 per span, 3·(track.sleepers + 1) (12 per span for track.rail_beam = 1, the Timoshenko rail); else at least 2 per span, 2·(track.sleepers + 1), and at most 6003
pub const WT_VR_TRACK_MODES: fmi2ValueReference = 8;
/// `track.railpad_stiffness` (parameter Real, N/m): rail pad stiffness k_t (> 0)
pub const WT_VR_TRACK_RAILPAD_STIFFNESS: fmi2ValueReference = 9;
/// `track.railpad_damping` (parameter Real, N.s/m): rail pad damping c_t (>= 0)
pub const WT_VR_TRACK_RAILPAD_DAMPING: fmi2ValueReference = 10;
/// `track.sleeper_mass` (parameter Real, kg): half sleeper mass m_s (> 0)
pub const WT_VR_TRACK_SLEEPER_MASS: fmi2ValueReference = 11;
/// `track.ballast_stiffness` (parameter Real, N/m): ballast stiffness k_s (> 0)
pub const WT_VR_TRACK_BALLAST_STIFFNESS: fmi2ValueReference = 12;
/// `track.ballast_damping` (parameter Real, N.s/m): ballast damping c_s (>= 0)
pub const WT_VR_TRACK_BALLAST_DAMPING: fmi2ValueReference = 13;
/// `track.ballast_mass` (parameter Real, kg): ballast mass under one sleeper m_b (> 0)
pub const WT_VR_TRACK_BALLAST_MASS: fmi2ValueReference = 14;
/// `track.subgrade_stiffness` (parameter Real, N/m): subgrade stiffness k_g (> 0)
pub const WT_VR_TRACK_SUBGRADE_STIFFNESS: fmi2ValueReference = 15;
/// `track.subgrade_damping` (parameter Real, N.s/m): subgrade damping c_g (>= 0)
pub const WT_VR_TRACK_SUBGRADE_DAMPING: fmi2ValueReference = 16;
/// `track.shear_stiffness` (parameter Real, N/m): ballast shear stiffness k_b (>= 0)
pub const WT_VR_TRACK_SHEAR_STIFFNESS: fmi2ValueReference = 17;
/// `track.shear_damping` (parameter Real, N.s/m): ballast shear damping c_b (>= 0)
pub const WT_VR_TRACK_SHEAR_DAMPING: fmi2ValueReference = 18;
/// `track.rail_damping_ratio` (parameter Real, 1): modal damping ratio of the rail zeta_r, in [0, 1)
pub const WT_VR_TRACK_RAIL_DAMPING_RATIO: fmi2ValueReference = 19;
/// `track.kind` (parameter Integer): track: 0 the finite pinned rail of track.sleepers, 1 a moving window of the same track that follows the vehicle (no length limit); the same value as the Integer track.kind_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_TRACK_KIND: fmi2ValueReference = 20;
/// `track.window_margin` (parameter Real, m): track.kind = 1: least track kept between every wheel's contact zone and each end of the moving window, in [0.6, 50]
pub const WT_VR_TRACK_WINDOW_MARGIN: fmi2ValueReference = 21;
/// `track.window_sleepers` (parameter Integer): track.kind = 1: sleepers in the moving window: 0 (the default) for the fewest that keep track.window_margin; else at most 400 and at least that number
pub const WT_VR_TRACK_WINDOW_SLEEPERS: fmi2ValueReference = 22;
/// `track.window_per` (parameter Integer): track.kind = 1: 0 one window per group of bogies closer than track.window_margin to the next (the default), 1 one window for all wheels; the same value as the Integer track.window_per_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_TRACK_WINDOW_PER: fmi2ValueReference = 23;
/// `vehicle.model` (parameter Integer): load model: 0 moving constant force, 1 5-DOF half car, 2 10-DOF full car, 3 train of vehicle.cars full cars, 4 vehicle.wheelsets bare wheelsets under an outside vehicle (on the finite track, track.kind = 0, every wheel must fit on the rail: a full car spans 20.5 m); the same value as the Integer vehicle.model_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_VEHICLE_MODEL: fmi2ValueReference = 24;
/// `vehicle.moving_force` (parameter Real, N): moving constant load P (vehicle.model = 0), in (0, 1e7], downward
pub const WT_VR_VEHICLE_MOVING_FORCE: fmi2ValueReference = 25;
/// `vehicle.body_mass` (parameter Real, kg): car body mass over one bogie, one rail m_c (> 0); for the full car and each train car M_c = 2 m_c (M_c has no parameter of its own)
pub const WT_VR_VEHICLE_BODY_MASS: fmi2ValueReference = 26;
/// `vehicle.bogie_mass` (parameter Real, kg): bogie frame mass, one rail m_t (> 0)
pub const WT_VR_VEHICLE_BOGIE_MASS: fmi2ValueReference = 27;
/// `vehicle.bogie_inertia` (parameter Real, kg.m2): bogie pitch inertia, one rail J_t (> 0)
pub const WT_VR_VEHICLE_BOGIE_INERTIA: fmi2ValueReference = 28;
/// `vehicle.wheel_mass` (parameter Real, kg): wheel (half wheelset) mass m_w (> 0)
pub const WT_VR_VEHICLE_WHEEL_MASS: fmi2ValueReference = 29;
/// `vehicle.primary_stiffness` (parameter Real, N/m): primary suspension stiffness per axle box k_1 (> 0)
pub const WT_VR_VEHICLE_PRIMARY_STIFFNESS: fmi2ValueReference = 30;
/// `vehicle.primary_damping` (parameter Real, N.s/m): primary suspension damping per axle box c_1 (>= 0)
pub const WT_VR_VEHICLE_PRIMARY_DAMPING: fmi2ValueReference = 31;
/// `vehicle.secondary_stiffness` (parameter Real, N/m): secondary suspension stiffness per bogie side k_2 (> 0)
pub const WT_VR_VEHICLE_SECONDARY_STIFFNESS: fmi2ValueReference = 32;
/// `vehicle.secondary_damping` (parameter Real, N.s/m): secondary suspension damping per bogie side c_2 (>= 0)
pub const WT_VR_VEHICLE_SECONDARY_DAMPING: fmi2ValueReference = 33;
/// `vehicle.half_wheelbase` (parameter Real, m): half of the bogie wheelbase l_t (> 0)
pub const WT_VR_VEHICLE_HALF_WHEELBASE: fmi2ValueReference = 34;
/// `vehicle.body_inertia` (parameter Real, kg.m2): car body pitch inertia, one rail J_c (> 0; full car and train, whose body has the mass 2·m_c)
pub const WT_VR_VEHICLE_BODY_INERTIA: fmi2ValueReference = 35;
/// `vehicle.half_bogie_distance` (parameter Real, m): half the distance between the bogie centres l_c, finite and > vehicle.half_wheelbase (full car and train)
pub const WT_VR_VEHICLE_HALF_BOGIE_DISTANCE: fmi2ValueReference = 36;
/// `vehicle.cars` (parameter Integer): number of full cars of a train (vehicle.model = 3), in 1..=8
pub const WT_VR_VEHICLE_CARS: fmi2ValueReference = 37;
/// `vehicle.car_spacing` (parameter Real, m): distance between neighbouring cars' centres (vehicle.model = 3), finite and > 2·l_c + 2·l_t
pub const WT_VR_VEHICLE_CAR_SPACING: fmi2ValueReference = 38;
/// `wheel.radius` (parameter Real, m): nominal wheel radius R (> 0), every wheel
pub const WT_VR_WHEEL_RADIUS: fmi2ValueReference = 39;
/// `vehicle.initial_position` (parameter Real, m): start position of the front wheel (or the moving force) along the rail; 0 = default: 0 for the moving force, else the last wheel at 2·l (2·l_t + 2·l for the half car); on the finite track every wheel and bedding point must lie inside the rail
pub const WT_VR_VEHICLE_INITIAL_POSITION: fmi2ValueReference = 40;
/// `wheel[1].initial_angle` (parameter Real, rad): initial rotation angle of wheel 1 (the front wheel) theta_10, in [-1000, 1000]
pub const WT_VR_WHEEL1_INITIAL_ANGLE: fmi2ValueReference = 41;
/// `wheel[2].initial_angle` (parameter Real, rad): initial rotation angle of wheel 2 theta_20, in [-1000, 1000]
pub const WT_VR_WHEEL2_INITIAL_ANGLE: fmi2ValueReference = 42;
/// `wheel[3].initial_angle` (parameter Real, rad): initial rotation angle of wheel 3 theta_30, in [-1000, 1000]
pub const WT_VR_WHEEL3_INITIAL_ANGLE: fmi2ValueReference = 43;
/// `wheel[4].initial_angle` (parameter Real, rad): initial rotation angle of wheel 4 theta_40, in [-1000, 1000]
pub const WT_VR_WHEEL4_INITIAL_ANGLE: fmi2ValueReference = 44;
/// `wheel[5].initial_angle` (parameter Real, rad): initial rotation angle of wheel 5 theta_50, in [-1000, 1000]
pub const WT_VR_WHEEL5_INITIAL_ANGLE: fmi2ValueReference = 45;
/// `wheel[6].initial_angle` (parameter Real, rad): initial rotation angle of wheel 6 theta_60, in [-1000, 1000]
pub const WT_VR_WHEEL6_INITIAL_ANGLE: fmi2ValueReference = 46;
/// `wheel[7].initial_angle` (parameter Real, rad): initial rotation angle of wheel 7 theta_70, in [-1000, 1000]
pub const WT_VR_WHEEL7_INITIAL_ANGLE: fmi2ValueReference = 47;
/// `wheel[8].initial_angle` (parameter Real, rad): initial rotation angle of wheel 8 theta_80, in [-1000, 1000]
pub const WT_VR_WHEEL8_INITIAL_ANGLE: fmi2ValueReference = 48;
/// `wheel[9].initial_angle` (parameter Real, rad): initial rotation angle of wheel 9 theta_90, in [-1000, 1000]
pub const WT_VR_WHEEL9_INITIAL_ANGLE: fmi2ValueReference = 49;
/// `wheel[10].initial_angle` (parameter Real, rad): initial rotation angle of wheel 10 theta_100, in [-1000, 1000]
pub const WT_VR_WHEEL10_INITIAL_ANGLE: fmi2ValueReference = 50;
/// `wheel[11].initial_angle` (parameter Real, rad): initial rotation angle of wheel 11 theta_110, in [-1000, 1000]
pub const WT_VR_WHEEL11_INITIAL_ANGLE: fmi2ValueReference = 51;
/// `wheel[12].initial_angle` (parameter Real, rad): initial rotation angle of wheel 12 theta_120, in [-1000, 1000]
pub const WT_VR_WHEEL12_INITIAL_ANGLE: fmi2ValueReference = 52;
/// `wheel[13].initial_angle` (parameter Real, rad): initial rotation angle of wheel 13 theta_130, in [-1000, 1000]
pub const WT_VR_WHEEL13_INITIAL_ANGLE: fmi2ValueReference = 53;
/// `wheel[14].initial_angle` (parameter Real, rad): initial rotation angle of wheel 14 theta_140, in [-1000, 1000]
pub const WT_VR_WHEEL14_INITIAL_ANGLE: fmi2ValueReference = 54;
/// `wheel[15].initial_angle` (parameter Real, rad): initial rotation angle of wheel 15 theta_150, in [-1000, 1000]
pub const WT_VR_WHEEL15_INITIAL_ANGLE: fmi2ValueReference = 55;
/// `wheel[16].initial_angle` (parameter Real, rad): initial rotation angle of wheel 16 theta_160, in [-1000, 1000]
pub const WT_VR_WHEEL16_INITIAL_ANGLE: fmi2ValueReference = 56;
/// `wheel[17].initial_angle` (parameter Real, rad): initial rotation angle of wheel 17 theta_170, in [-1000, 1000]
pub const WT_VR_WHEEL17_INITIAL_ANGLE: fmi2ValueReference = 57;
/// `wheel[18].initial_angle` (parameter Real, rad): initial rotation angle of wheel 18 theta_180, in [-1000, 1000]
pub const WT_VR_WHEEL18_INITIAL_ANGLE: fmi2ValueReference = 58;
/// `wheel[19].initial_angle` (parameter Real, rad): initial rotation angle of wheel 19 theta_190, in [-1000, 1000]
pub const WT_VR_WHEEL19_INITIAL_ANGLE: fmi2ValueReference = 59;
/// `wheel[20].initial_angle` (parameter Real, rad): initial rotation angle of wheel 20 theta_200, in [-1000, 1000]
pub const WT_VR_WHEEL20_INITIAL_ANGLE: fmi2ValueReference = 60;
/// `wheel[21].initial_angle` (parameter Real, rad): initial rotation angle of wheel 21 theta_210, in [-1000, 1000]
pub const WT_VR_WHEEL21_INITIAL_ANGLE: fmi2ValueReference = 61;
/// `wheel[22].initial_angle` (parameter Real, rad): initial rotation angle of wheel 22 theta_220, in [-1000, 1000]
pub const WT_VR_WHEEL22_INITIAL_ANGLE: fmi2ValueReference = 62;
/// `wheel[23].initial_angle` (parameter Real, rad): initial rotation angle of wheel 23 theta_230, in [-1000, 1000]
pub const WT_VR_WHEEL23_INITIAL_ANGLE: fmi2ValueReference = 63;
/// `wheel[24].initial_angle` (parameter Real, rad): initial rotation angle of wheel 24 theta_240, in [-1000, 1000]
pub const WT_VR_WHEEL24_INITIAL_ANGLE: fmi2ValueReference = 64;
/// `wheel[25].initial_angle` (parameter Real, rad): initial rotation angle of wheel 25 theta_250, in [-1000, 1000]
pub const WT_VR_WHEEL25_INITIAL_ANGLE: fmi2ValueReference = 65;
/// `wheel[26].initial_angle` (parameter Real, rad): initial rotation angle of wheel 26 theta_260, in [-1000, 1000]
pub const WT_VR_WHEEL26_INITIAL_ANGLE: fmi2ValueReference = 66;
/// `wheel[27].initial_angle` (parameter Real, rad): initial rotation angle of wheel 27 theta_270, in [-1000, 1000]
pub const WT_VR_WHEEL27_INITIAL_ANGLE: fmi2ValueReference = 67;
/// `wheel[28].initial_angle` (parameter Real, rad): initial rotation angle of wheel 28 theta_280, in [-1000, 1000]
pub const WT_VR_WHEEL28_INITIAL_ANGLE: fmi2ValueReference = 68;
/// `wheel[29].initial_angle` (parameter Real, rad): initial rotation angle of wheel 29 theta_290, in [-1000, 1000]
pub const WT_VR_WHEEL29_INITIAL_ANGLE: fmi2ValueReference = 69;
/// `wheel[30].initial_angle` (parameter Real, rad): initial rotation angle of wheel 30 theta_300, in [-1000, 1000]
pub const WT_VR_WHEEL30_INITIAL_ANGLE: fmi2ValueReference = 70;
/// `wheel[31].initial_angle` (parameter Real, rad): initial rotation angle of wheel 31 theta_310, in [-1000, 1000]
pub const WT_VR_WHEEL31_INITIAL_ANGLE: fmi2ValueReference = 71;
/// `wheel[32].initial_angle` (parameter Real, rad): initial rotation angle of wheel 32 theta_320, in [-1000, 1000]
pub const WT_VR_WHEEL32_INITIAL_ANGLE: fmi2ValueReference = 72;
/// `contact.model` (parameter Integer): contact law: 0 Hertz point contact, 1 Winkler bedding (the paper's non-Hertzian model); the same value as the Integer contact.model_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_CONTACT_MODEL: fmi2ValueReference = 73;
/// `contact.hertz_constant` (parameter Real, m/N^(2/3)): Hertz constant G (> 0); 0 = default 4.57e-8·R^(-0.149) (Zhai, conical tread)
pub const WT_VR_CONTACT_HERTZ_CONSTANT: fmi2ValueReference = 74;
/// `contact.springs` (parameter Integer): number of Winkler bedding springs n_c, in 3..=10000
pub const WT_VR_CONTACT_SPRINGS: fmi2ValueReference = 75;
/// `contact.bedding_half_length` (parameter Real, m): Winkler bedding half-length delta_b, in (0, R); 0 = automatic (starts at 0.04 and grows, same spring spacing and stiffness, where the contact zone reaches its outermost spring); an explicit one too short for the contact zone is an error
pub const WT_VR_CONTACT_BEDDING_HALF_LENGTH: fmi2ValueReference = 76;
/// `contact.bedding_modulus` (parameter Real, N/m2): Winkler bedding modulus K_W (> 0); 0 = default 3/(4·sqrt(2R)·G^(3/2)), which agrees with Hertz for a round wheel
pub const WT_VR_CONTACT_BEDDING_MODULUS: fmi2ValueReference = 77;
/// `wheel[1].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC1_AMPLITUDE: fmi2ValueReference = 78;
/// `wheel[1].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC1_ORDER: fmi2ValueReference = 79;
/// `wheel[1].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC1_PHASE: fmi2ValueReference = 80;
/// `wheel[1].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC2_AMPLITUDE: fmi2ValueReference = 81;
/// `wheel[1].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC2_ORDER: fmi2ValueReference = 82;
/// `wheel[1].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC2_PHASE: fmi2ValueReference = 83;
/// `wheel[1].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC3_AMPLITUDE: fmi2ValueReference = 84;
/// `wheel[1].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC3_ORDER: fmi2ValueReference = 85;
/// `wheel[1].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC3_PHASE: fmi2ValueReference = 86;
/// `wheel[1].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC4_AMPLITUDE: fmi2ValueReference = 87;
/// `wheel[1].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC4_ORDER: fmi2ValueReference = 88;
/// `wheel[1].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC4_PHASE: fmi2ValueReference = 89;
/// `wheel[1].harmonic[5].amplitude` (parameter Real, m): half amplitude A of harmonic 5 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC5_AMPLITUDE: fmi2ValueReference = 90;
/// `wheel[1].harmonic[5].order` (parameter Integer): order f (waves per revolution) of harmonic 5 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC5_ORDER: fmi2ValueReference = 91;
/// `wheel[1].harmonic[5].phase` (parameter Real, rad): phase chi of harmonic 5 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC5_PHASE: fmi2ValueReference = 92;
/// `wheel[1].harmonic[6].amplitude` (parameter Real, m): half amplitude A of harmonic 6 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC6_AMPLITUDE: fmi2ValueReference = 93;
/// `wheel[1].harmonic[6].order` (parameter Integer): order f (waves per revolution) of harmonic 6 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC6_ORDER: fmi2ValueReference = 94;
/// `wheel[1].harmonic[6].phase` (parameter Real, rad): phase chi of harmonic 6 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC6_PHASE: fmi2ValueReference = 95;
/// `wheel[1].harmonic[7].amplitude` (parameter Real, m): half amplitude A of harmonic 7 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC7_AMPLITUDE: fmi2ValueReference = 96;
/// `wheel[1].harmonic[7].order` (parameter Integer): order f (waves per revolution) of harmonic 7 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC7_ORDER: fmi2ValueReference = 97;
/// `wheel[1].harmonic[7].phase` (parameter Real, rad): phase chi of harmonic 7 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC7_PHASE: fmi2ValueReference = 98;
/// `wheel[1].harmonic[8].amplitude` (parameter Real, m): half amplitude A of harmonic 8 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC8_AMPLITUDE: fmi2ValueReference = 99;
/// `wheel[1].harmonic[8].order` (parameter Integer): order f (waves per revolution) of harmonic 8 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC8_ORDER: fmi2ValueReference = 100;
/// `wheel[1].harmonic[8].phase` (parameter Real, rad): phase chi of harmonic 8 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC8_PHASE: fmi2ValueReference = 101;
/// `wheel[1].harmonic[9].amplitude` (parameter Real, m): half amplitude A of harmonic 9 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC9_AMPLITUDE: fmi2ValueReference = 102;
/// `wheel[1].harmonic[9].order` (parameter Integer): order f (waves per revolution) of harmonic 9 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC9_ORDER: fmi2ValueReference = 103;
/// `wheel[1].harmonic[9].phase` (parameter Real, rad): phase chi of harmonic 9 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC9_PHASE: fmi2ValueReference = 104;
/// `wheel[1].harmonic[10].amplitude` (parameter Real, m): half amplitude A of harmonic 10 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC10_AMPLITUDE: fmi2ValueReference = 105;
/// `wheel[1].harmonic[10].order` (parameter Integer): order f (waves per revolution) of harmonic 10 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC10_ORDER: fmi2ValueReference = 106;
/// `wheel[1].harmonic[10].phase` (parameter Real, rad): phase chi of harmonic 10 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC10_PHASE: fmi2ValueReference = 107;
/// `wheel[1].harmonic[11].amplitude` (parameter Real, m): half amplitude A of harmonic 11 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC11_AMPLITUDE: fmi2ValueReference = 108;
/// `wheel[1].harmonic[11].order` (parameter Integer): order f (waves per revolution) of harmonic 11 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC11_ORDER: fmi2ValueReference = 109;
/// `wheel[1].harmonic[11].phase` (parameter Real, rad): phase chi of harmonic 11 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC11_PHASE: fmi2ValueReference = 110;
/// `wheel[1].harmonic[12].amplitude` (parameter Real, m): half amplitude A of harmonic 12 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC12_AMPLITUDE: fmi2ValueReference = 111;
/// `wheel[1].harmonic[12].order` (parameter Integer): order f (waves per revolution) of harmonic 12 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC12_ORDER: fmi2ValueReference = 112;
/// `wheel[1].harmonic[12].phase` (parameter Real, rad): phase chi of harmonic 12 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC12_PHASE: fmi2ValueReference = 113;
/// `wheel[1].harmonic[13].amplitude` (parameter Real, m): half amplitude A of harmonic 13 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC13_AMPLITUDE: fmi2ValueReference = 114;
/// `wheel[1].harmonic[13].order` (parameter Integer): order f (waves per revolution) of harmonic 13 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC13_ORDER: fmi2ValueReference = 115;
/// `wheel[1].harmonic[13].phase` (parameter Real, rad): phase chi of harmonic 13 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC13_PHASE: fmi2ValueReference = 116;
/// `wheel[1].harmonic[14].amplitude` (parameter Real, m): half amplitude A of harmonic 14 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC14_AMPLITUDE: fmi2ValueReference = 117;
/// `wheel[1].harmonic[14].order` (parameter Integer): order f (waves per revolution) of harmonic 14 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC14_ORDER: fmi2ValueReference = 118;
/// `wheel[1].harmonic[14].phase` (parameter Real, rad): phase chi of harmonic 14 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC14_PHASE: fmi2ValueReference = 119;
/// `wheel[1].harmonic[15].amplitude` (parameter Real, m): half amplitude A of harmonic 15 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC15_AMPLITUDE: fmi2ValueReference = 120;
/// `wheel[1].harmonic[15].order` (parameter Integer): order f (waves per revolution) of harmonic 15 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC15_ORDER: fmi2ValueReference = 121;
/// `wheel[1].harmonic[15].phase` (parameter Real, rad): phase chi of harmonic 15 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC15_PHASE: fmi2ValueReference = 122;
/// `wheel[1].harmonic[16].amplitude` (parameter Real, m): half amplitude A of harmonic 16 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC16_AMPLITUDE: fmi2ValueReference = 123;
/// `wheel[1].harmonic[16].order` (parameter Integer): order f (waves per revolution) of harmonic 16 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC16_ORDER: fmi2ValueReference = 124;
/// `wheel[1].harmonic[16].phase` (parameter Real, rad): phase chi of harmonic 16 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC16_PHASE: fmi2ValueReference = 125;
/// `wheel[1].harmonic[17].amplitude` (parameter Real, m): half amplitude A of harmonic 17 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC17_AMPLITUDE: fmi2ValueReference = 126;
/// `wheel[1].harmonic[17].order` (parameter Integer): order f (waves per revolution) of harmonic 17 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC17_ORDER: fmi2ValueReference = 127;
/// `wheel[1].harmonic[17].phase` (parameter Real, rad): phase chi of harmonic 17 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC17_PHASE: fmi2ValueReference = 128;
/// `wheel[1].harmonic[18].amplitude` (parameter Real, m): half amplitude A of harmonic 18 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC18_AMPLITUDE: fmi2ValueReference = 129;
/// `wheel[1].harmonic[18].order` (parameter Integer): order f (waves per revolution) of harmonic 18 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC18_ORDER: fmi2ValueReference = 130;
/// `wheel[1].harmonic[18].phase` (parameter Real, rad): phase chi of harmonic 18 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC18_PHASE: fmi2ValueReference = 131;
/// `wheel[1].harmonic[19].amplitude` (parameter Real, m): half amplitude A of harmonic 19 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC19_AMPLITUDE: fmi2ValueReference = 132;
/// `wheel[1].harmonic[19].order` (parameter Integer): order f (waves per revolution) of harmonic 19 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC19_ORDER: fmi2ValueReference = 133;
/// `wheel[1].harmonic[19].phase` (parameter Real, rad): phase chi of harmonic 19 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC19_PHASE: fmi2ValueReference = 134;
/// `wheel[1].harmonic[20].amplitude` (parameter Real, m): half amplitude A of harmonic 20 of wheel 1 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL1_HARMONIC20_AMPLITUDE: fmi2ValueReference = 135;
/// `wheel[1].harmonic[20].order` (parameter Integer): order f (waves per revolution) of harmonic 20 of wheel 1, in 1..=100
pub const WT_VR_WHEEL1_HARMONIC20_ORDER: fmi2ValueReference = 136;
/// `wheel[1].harmonic[20].phase` (parameter Real, rad): phase chi of harmonic 20 of wheel 1, in [-1000, 1000]
pub const WT_VR_WHEEL1_HARMONIC20_PHASE: fmi2ValueReference = 137;
/// `wheel[1].flat[1].type` (parameter Integer): type of flat 1 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[1].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT1_TYPE: fmi2ValueReference = 138;
/// `wheel[1].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 1, in (0, R/4)
pub const WT_VR_WHEEL1_FLAT1_DEPTH: fmi2ValueReference = 139;
/// `wheel[1].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 1, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL1_FLAT1_LENGTH: fmi2ValueReference = 140;
/// `wheel[1].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 1 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL1_FLAT1_POSITION: fmi2ValueReference = 141;
/// `wheel[1].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[1].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT1_SHAPE: fmi2ValueReference = 142;
/// `wheel[1].flat[2].type` (parameter Integer): type of flat 2 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[1].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT2_TYPE: fmi2ValueReference = 143;
/// `wheel[1].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 1, in (0, R/4)
pub const WT_VR_WHEEL1_FLAT2_DEPTH: fmi2ValueReference = 144;
/// `wheel[1].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 1, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL1_FLAT2_LENGTH: fmi2ValueReference = 145;
/// `wheel[1].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 1 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL1_FLAT2_POSITION: fmi2ValueReference = 146;
/// `wheel[1].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[1].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT2_SHAPE: fmi2ValueReference = 147;
/// `wheel[1].flat[3].type` (parameter Integer): type of flat 3 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[1].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT3_TYPE: fmi2ValueReference = 148;
/// `wheel[1].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 1, in (0, R/4)
pub const WT_VR_WHEEL1_FLAT3_DEPTH: fmi2ValueReference = 149;
/// `wheel[1].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 1, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL1_FLAT3_LENGTH: fmi2ValueReference = 150;
/// `wheel[1].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 1 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL1_FLAT3_POSITION: fmi2ValueReference = 151;
/// `wheel[1].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[1].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT3_SHAPE: fmi2ValueReference = 152;
/// `wheel[1].flat[4].type` (parameter Integer): type of flat 4 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[1].flat[4].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT4_TYPE: fmi2ValueReference = 153;
/// `wheel[1].flat[4].depth` (parameter Real, m): depth d of flat 4 of wheel 1, in (0, R/4)
pub const WT_VR_WHEEL1_FLAT4_DEPTH: fmi2ValueReference = 154;
/// `wheel[1].flat[4].length` (parameter Real, m): length l_F of flat 4 of wheel 1, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL1_FLAT4_LENGTH: fmi2ValueReference = 155;
/// `wheel[1].flat[4].position` (parameter Real, rad): centre angle chi_F of flat 4 of wheel 1 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL1_FLAT4_POSITION: fmi2ValueReference = 156;
/// `wheel[1].flat[4].shape` (parameter Integer): profile of flat 4 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[1].flat[4].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT4_SHAPE: fmi2ValueReference = 157;
/// `wheel[1].flat[5].type` (parameter Integer): type of flat 5 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[1].flat[5].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT5_TYPE: fmi2ValueReference = 158;
/// `wheel[1].flat[5].depth` (parameter Real, m): depth d of flat 5 of wheel 1, in (0, R/4)
pub const WT_VR_WHEEL1_FLAT5_DEPTH: fmi2ValueReference = 159;
/// `wheel[1].flat[5].length` (parameter Real, m): length l_F of flat 5 of wheel 1, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL1_FLAT5_LENGTH: fmi2ValueReference = 160;
/// `wheel[1].flat[5].position` (parameter Real, rad): centre angle chi_F of flat 5 of wheel 1 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL1_FLAT5_POSITION: fmi2ValueReference = 161;
/// `wheel[1].flat[5].shape` (parameter Integer): profile of flat 5 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[1].flat[5].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT5_SHAPE: fmi2ValueReference = 162;
/// `wheel[1].flat[6].type` (parameter Integer): type of flat 6 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[1].flat[6].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT6_TYPE: fmi2ValueReference = 163;
/// `wheel[1].flat[6].depth` (parameter Real, m): depth d of flat 6 of wheel 1, in (0, R/4)
pub const WT_VR_WHEEL1_FLAT6_DEPTH: fmi2ValueReference = 164;
/// `wheel[1].flat[6].length` (parameter Real, m): length l_F of flat 6 of wheel 1, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL1_FLAT6_LENGTH: fmi2ValueReference = 165;
/// `wheel[1].flat[6].position` (parameter Real, rad): centre angle chi_F of flat 6 of wheel 1 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL1_FLAT6_POSITION: fmi2ValueReference = 166;
/// `wheel[1].flat[6].shape` (parameter Integer): profile of flat 6 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[1].flat[6].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL1_FLAT6_SHAPE: fmi2ValueReference = 167;
/// `wheel[2].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC1_AMPLITUDE: fmi2ValueReference = 168;
/// `wheel[2].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC1_ORDER: fmi2ValueReference = 169;
/// `wheel[2].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC1_PHASE: fmi2ValueReference = 170;
/// `wheel[2].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC2_AMPLITUDE: fmi2ValueReference = 171;
/// `wheel[2].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC2_ORDER: fmi2ValueReference = 172;
/// `wheel[2].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC2_PHASE: fmi2ValueReference = 173;
/// `wheel[2].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC3_AMPLITUDE: fmi2ValueReference = 174;
/// `wheel[2].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC3_ORDER: fmi2ValueReference = 175;
/// `wheel[2].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC3_PHASE: fmi2ValueReference = 176;
/// `wheel[2].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC4_AMPLITUDE: fmi2ValueReference = 177;
/// `wheel[2].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC4_ORDER: fmi2ValueReference = 178;
/// `wheel[2].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC4_PHASE: fmi2ValueReference = 179;
/// `wheel[2].harmonic[5].amplitude` (parameter Real, m): half amplitude A of harmonic 5 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC5_AMPLITUDE: fmi2ValueReference = 180;
/// `wheel[2].harmonic[5].order` (parameter Integer): order f (waves per revolution) of harmonic 5 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC5_ORDER: fmi2ValueReference = 181;
/// `wheel[2].harmonic[5].phase` (parameter Real, rad): phase chi of harmonic 5 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC5_PHASE: fmi2ValueReference = 182;
/// `wheel[2].harmonic[6].amplitude` (parameter Real, m): half amplitude A of harmonic 6 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC6_AMPLITUDE: fmi2ValueReference = 183;
/// `wheel[2].harmonic[6].order` (parameter Integer): order f (waves per revolution) of harmonic 6 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC6_ORDER: fmi2ValueReference = 184;
/// `wheel[2].harmonic[6].phase` (parameter Real, rad): phase chi of harmonic 6 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC6_PHASE: fmi2ValueReference = 185;
/// `wheel[2].harmonic[7].amplitude` (parameter Real, m): half amplitude A of harmonic 7 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC7_AMPLITUDE: fmi2ValueReference = 186;
/// `wheel[2].harmonic[7].order` (parameter Integer): order f (waves per revolution) of harmonic 7 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC7_ORDER: fmi2ValueReference = 187;
/// `wheel[2].harmonic[7].phase` (parameter Real, rad): phase chi of harmonic 7 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC7_PHASE: fmi2ValueReference = 188;
/// `wheel[2].harmonic[8].amplitude` (parameter Real, m): half amplitude A of harmonic 8 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC8_AMPLITUDE: fmi2ValueReference = 189;
/// `wheel[2].harmonic[8].order` (parameter Integer): order f (waves per revolution) of harmonic 8 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC8_ORDER: fmi2ValueReference = 190;
/// `wheel[2].harmonic[8].phase` (parameter Real, rad): phase chi of harmonic 8 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC8_PHASE: fmi2ValueReference = 191;
/// `wheel[2].harmonic[9].amplitude` (parameter Real, m): half amplitude A of harmonic 9 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC9_AMPLITUDE: fmi2ValueReference = 192;
/// `wheel[2].harmonic[9].order` (parameter Integer): order f (waves per revolution) of harmonic 9 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC9_ORDER: fmi2ValueReference = 193;
/// `wheel[2].harmonic[9].phase` (parameter Real, rad): phase chi of harmonic 9 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC9_PHASE: fmi2ValueReference = 194;
/// `wheel[2].harmonic[10].amplitude` (parameter Real, m): half amplitude A of harmonic 10 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC10_AMPLITUDE: fmi2ValueReference = 195;
/// `wheel[2].harmonic[10].order` (parameter Integer): order f (waves per revolution) of harmonic 10 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC10_ORDER: fmi2ValueReference = 196;
/// `wheel[2].harmonic[10].phase` (parameter Real, rad): phase chi of harmonic 10 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC10_PHASE: fmi2ValueReference = 197;
/// `wheel[2].harmonic[11].amplitude` (parameter Real, m): half amplitude A of harmonic 11 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC11_AMPLITUDE: fmi2ValueReference = 198;
/// `wheel[2].harmonic[11].order` (parameter Integer): order f (waves per revolution) of harmonic 11 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC11_ORDER: fmi2ValueReference = 199;
/// `wheel[2].harmonic[11].phase` (parameter Real, rad): phase chi of harmonic 11 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC11_PHASE: fmi2ValueReference = 200;
/// `wheel[2].harmonic[12].amplitude` (parameter Real, m): half amplitude A of harmonic 12 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC12_AMPLITUDE: fmi2ValueReference = 201;
/// `wheel[2].harmonic[12].order` (parameter Integer): order f (waves per revolution) of harmonic 12 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC12_ORDER: fmi2ValueReference = 202;
/// `wheel[2].harmonic[12].phase` (parameter Real, rad): phase chi of harmonic 12 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC12_PHASE: fmi2ValueReference = 203;
/// `wheel[2].harmonic[13].amplitude` (parameter Real, m): half amplitude A of harmonic 13 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC13_AMPLITUDE: fmi2ValueReference = 204;
/// `wheel[2].harmonic[13].order` (parameter Integer): order f (waves per revolution) of harmonic 13 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC13_ORDER: fmi2ValueReference = 205;
/// `wheel[2].harmonic[13].phase` (parameter Real, rad): phase chi of harmonic 13 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC13_PHASE: fmi2ValueReference = 206;
/// `wheel[2].harmonic[14].amplitude` (parameter Real, m): half amplitude A of harmonic 14 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC14_AMPLITUDE: fmi2ValueReference = 207;
/// `wheel[2].harmonic[14].order` (parameter Integer): order f (waves per revolution) of harmonic 14 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC14_ORDER: fmi2ValueReference = 208;
/// `wheel[2].harmonic[14].phase` (parameter Real, rad): phase chi of harmonic 14 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC14_PHASE: fmi2ValueReference = 209;
/// `wheel[2].harmonic[15].amplitude` (parameter Real, m): half amplitude A of harmonic 15 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC15_AMPLITUDE: fmi2ValueReference = 210;
/// `wheel[2].harmonic[15].order` (parameter Integer): order f (waves per revolution) of harmonic 15 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC15_ORDER: fmi2ValueReference = 211;
/// `wheel[2].harmonic[15].phase` (parameter Real, rad): phase chi of harmonic 15 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC15_PHASE: fmi2ValueReference = 212;
/// `wheel[2].harmonic[16].amplitude` (parameter Real, m): half amplitude A of harmonic 16 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC16_AMPLITUDE: fmi2ValueReference = 213;
/// `wheel[2].harmonic[16].order` (parameter Integer): order f (waves per revolution) of harmonic 16 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC16_ORDER: fmi2ValueReference = 214;
/// `wheel[2].harmonic[16].phase` (parameter Real, rad): phase chi of harmonic 16 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC16_PHASE: fmi2ValueReference = 215;
/// `wheel[2].harmonic[17].amplitude` (parameter Real, m): half amplitude A of harmonic 17 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC17_AMPLITUDE: fmi2ValueReference = 216;
/// `wheel[2].harmonic[17].order` (parameter Integer): order f (waves per revolution) of harmonic 17 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC17_ORDER: fmi2ValueReference = 217;
/// `wheel[2].harmonic[17].phase` (parameter Real, rad): phase chi of harmonic 17 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC17_PHASE: fmi2ValueReference = 218;
/// `wheel[2].harmonic[18].amplitude` (parameter Real, m): half amplitude A of harmonic 18 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC18_AMPLITUDE: fmi2ValueReference = 219;
/// `wheel[2].harmonic[18].order` (parameter Integer): order f (waves per revolution) of harmonic 18 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC18_ORDER: fmi2ValueReference = 220;
/// `wheel[2].harmonic[18].phase` (parameter Real, rad): phase chi of harmonic 18 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC18_PHASE: fmi2ValueReference = 221;
/// `wheel[2].harmonic[19].amplitude` (parameter Real, m): half amplitude A of harmonic 19 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC19_AMPLITUDE: fmi2ValueReference = 222;
/// `wheel[2].harmonic[19].order` (parameter Integer): order f (waves per revolution) of harmonic 19 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC19_ORDER: fmi2ValueReference = 223;
/// `wheel[2].harmonic[19].phase` (parameter Real, rad): phase chi of harmonic 19 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC19_PHASE: fmi2ValueReference = 224;
/// `wheel[2].harmonic[20].amplitude` (parameter Real, m): half amplitude A of harmonic 20 of wheel 2 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL2_HARMONIC20_AMPLITUDE: fmi2ValueReference = 225;
/// `wheel[2].harmonic[20].order` (parameter Integer): order f (waves per revolution) of harmonic 20 of wheel 2, in 1..=100
pub const WT_VR_WHEEL2_HARMONIC20_ORDER: fmi2ValueReference = 226;
/// `wheel[2].harmonic[20].phase` (parameter Real, rad): phase chi of harmonic 20 of wheel 2, in [-1000, 1000]
pub const WT_VR_WHEEL2_HARMONIC20_PHASE: fmi2ValueReference = 227;
/// `wheel[2].flat[1].type` (parameter Integer): type of flat 1 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[2].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT1_TYPE: fmi2ValueReference = 228;
/// `wheel[2].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 2, in (0, R/4)
pub const WT_VR_WHEEL2_FLAT1_DEPTH: fmi2ValueReference = 229;
/// `wheel[2].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 2, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL2_FLAT1_LENGTH: fmi2ValueReference = 230;
/// `wheel[2].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 2 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL2_FLAT1_POSITION: fmi2ValueReference = 231;
/// `wheel[2].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[2].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT1_SHAPE: fmi2ValueReference = 232;
/// `wheel[2].flat[2].type` (parameter Integer): type of flat 2 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[2].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT2_TYPE: fmi2ValueReference = 233;
/// `wheel[2].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 2, in (0, R/4)
pub const WT_VR_WHEEL2_FLAT2_DEPTH: fmi2ValueReference = 234;
/// `wheel[2].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 2, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL2_FLAT2_LENGTH: fmi2ValueReference = 235;
/// `wheel[2].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 2 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL2_FLAT2_POSITION: fmi2ValueReference = 236;
/// `wheel[2].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[2].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT2_SHAPE: fmi2ValueReference = 237;
/// `wheel[2].flat[3].type` (parameter Integer): type of flat 3 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[2].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT3_TYPE: fmi2ValueReference = 238;
/// `wheel[2].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 2, in (0, R/4)
pub const WT_VR_WHEEL2_FLAT3_DEPTH: fmi2ValueReference = 239;
/// `wheel[2].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 2, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL2_FLAT3_LENGTH: fmi2ValueReference = 240;
/// `wheel[2].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 2 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL2_FLAT3_POSITION: fmi2ValueReference = 241;
/// `wheel[2].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[2].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT3_SHAPE: fmi2ValueReference = 242;
/// `wheel[2].flat[4].type` (parameter Integer): type of flat 4 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[2].flat[4].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT4_TYPE: fmi2ValueReference = 243;
/// `wheel[2].flat[4].depth` (parameter Real, m): depth d of flat 4 of wheel 2, in (0, R/4)
pub const WT_VR_WHEEL2_FLAT4_DEPTH: fmi2ValueReference = 244;
/// `wheel[2].flat[4].length` (parameter Real, m): length l_F of flat 4 of wheel 2, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL2_FLAT4_LENGTH: fmi2ValueReference = 245;
/// `wheel[2].flat[4].position` (parameter Real, rad): centre angle chi_F of flat 4 of wheel 2 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL2_FLAT4_POSITION: fmi2ValueReference = 246;
/// `wheel[2].flat[4].shape` (parameter Integer): profile of flat 4 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[2].flat[4].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT4_SHAPE: fmi2ValueReference = 247;
/// `wheel[2].flat[5].type` (parameter Integer): type of flat 5 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[2].flat[5].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT5_TYPE: fmi2ValueReference = 248;
/// `wheel[2].flat[5].depth` (parameter Real, m): depth d of flat 5 of wheel 2, in (0, R/4)
pub const WT_VR_WHEEL2_FLAT5_DEPTH: fmi2ValueReference = 249;
/// `wheel[2].flat[5].length` (parameter Real, m): length l_F of flat 5 of wheel 2, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL2_FLAT5_LENGTH: fmi2ValueReference = 250;
/// `wheel[2].flat[5].position` (parameter Real, rad): centre angle chi_F of flat 5 of wheel 2 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL2_FLAT5_POSITION: fmi2ValueReference = 251;
/// `wheel[2].flat[5].shape` (parameter Integer): profile of flat 5 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[2].flat[5].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT5_SHAPE: fmi2ValueReference = 252;
/// `wheel[2].flat[6].type` (parameter Integer): type of flat 6 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[2].flat[6].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT6_TYPE: fmi2ValueReference = 253;
/// `wheel[2].flat[6].depth` (parameter Real, m): depth d of flat 6 of wheel 2, in (0, R/4)
pub const WT_VR_WHEEL2_FLAT6_DEPTH: fmi2ValueReference = 254;
/// `wheel[2].flat[6].length` (parameter Real, m): length l_F of flat 6 of wheel 2, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL2_FLAT6_LENGTH: fmi2ValueReference = 255;
/// `wheel[2].flat[6].position` (parameter Real, rad): centre angle chi_F of flat 6 of wheel 2 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL2_FLAT6_POSITION: fmi2ValueReference = 256;
/// `wheel[2].flat[6].shape` (parameter Integer): profile of flat 6 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[2].flat[6].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL2_FLAT6_SHAPE: fmi2ValueReference = 257;
/// `wheel[3].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 3 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL3_HARMONIC1_AMPLITUDE: fmi2ValueReference = 258;
/// `wheel[3].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 3, in 1..=100
pub const WT_VR_WHEEL3_HARMONIC1_ORDER: fmi2ValueReference = 259;
/// `wheel[3].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 3, in [-1000, 1000]
pub const WT_VR_WHEEL3_HARMONIC1_PHASE: fmi2ValueReference = 260;
/// `wheel[3].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 3 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL3_HARMONIC2_AMPLITUDE: fmi2ValueReference = 261;
/// `wheel[3].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 3, in 1..=100
pub const WT_VR_WHEEL3_HARMONIC2_ORDER: fmi2ValueReference = 262;
/// `wheel[3].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 3, in [-1000, 1000]
pub const WT_VR_WHEEL3_HARMONIC2_PHASE: fmi2ValueReference = 263;
/// `wheel[3].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 3 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL3_HARMONIC3_AMPLITUDE: fmi2ValueReference = 264;
/// `wheel[3].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 3, in 1..=100
pub const WT_VR_WHEEL3_HARMONIC3_ORDER: fmi2ValueReference = 265;
/// `wheel[3].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 3, in [-1000, 1000]
pub const WT_VR_WHEEL3_HARMONIC3_PHASE: fmi2ValueReference = 266;
/// `wheel[3].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 3 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL3_HARMONIC4_AMPLITUDE: fmi2ValueReference = 267;
/// `wheel[3].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 3, in 1..=100
pub const WT_VR_WHEEL3_HARMONIC4_ORDER: fmi2ValueReference = 268;
/// `wheel[3].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 3, in [-1000, 1000]
pub const WT_VR_WHEEL3_HARMONIC4_PHASE: fmi2ValueReference = 269;
/// `wheel[3].flat[1].type` (parameter Integer): type of flat 1 of wheel 3: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[3].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL3_FLAT1_TYPE: fmi2ValueReference = 270;
/// `wheel[3].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 3, in (0, R/4)
pub const WT_VR_WHEEL3_FLAT1_DEPTH: fmi2ValueReference = 271;
/// `wheel[3].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 3, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL3_FLAT1_LENGTH: fmi2ValueReference = 272;
/// `wheel[3].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 3 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL3_FLAT1_POSITION: fmi2ValueReference = 273;
/// `wheel[3].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 3: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[3].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL3_FLAT1_SHAPE: fmi2ValueReference = 274;
/// `wheel[3].flat[2].type` (parameter Integer): type of flat 2 of wheel 3: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[3].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL3_FLAT2_TYPE: fmi2ValueReference = 275;
/// `wheel[3].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 3, in (0, R/4)
pub const WT_VR_WHEEL3_FLAT2_DEPTH: fmi2ValueReference = 276;
/// `wheel[3].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 3, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL3_FLAT2_LENGTH: fmi2ValueReference = 277;
/// `wheel[3].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 3 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL3_FLAT2_POSITION: fmi2ValueReference = 278;
/// `wheel[3].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 3: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[3].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL3_FLAT2_SHAPE: fmi2ValueReference = 279;
/// `wheel[3].flat[3].type` (parameter Integer): type of flat 3 of wheel 3: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[3].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL3_FLAT3_TYPE: fmi2ValueReference = 280;
/// `wheel[3].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 3, in (0, R/4)
pub const WT_VR_WHEEL3_FLAT3_DEPTH: fmi2ValueReference = 281;
/// `wheel[3].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 3, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL3_FLAT3_LENGTH: fmi2ValueReference = 282;
/// `wheel[3].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 3 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL3_FLAT3_POSITION: fmi2ValueReference = 283;
/// `wheel[3].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 3: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[3].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL3_FLAT3_SHAPE: fmi2ValueReference = 284;
/// `wheel[4].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 4 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL4_HARMONIC1_AMPLITUDE: fmi2ValueReference = 285;
/// `wheel[4].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 4, in 1..=100
pub const WT_VR_WHEEL4_HARMONIC1_ORDER: fmi2ValueReference = 286;
/// `wheel[4].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 4, in [-1000, 1000]
pub const WT_VR_WHEEL4_HARMONIC1_PHASE: fmi2ValueReference = 287;
/// `wheel[4].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 4 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL4_HARMONIC2_AMPLITUDE: fmi2ValueReference = 288;
/// `wheel[4].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 4, in 1..=100
pub const WT_VR_WHEEL4_HARMONIC2_ORDER: fmi2ValueReference = 289;
/// `wheel[4].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 4, in [-1000, 1000]
pub const WT_VR_WHEEL4_HARMONIC2_PHASE: fmi2ValueReference = 290;
/// `wheel[4].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 4 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL4_HARMONIC3_AMPLITUDE: fmi2ValueReference = 291;
/// `wheel[4].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 4, in 1..=100
pub const WT_VR_WHEEL4_HARMONIC3_ORDER: fmi2ValueReference = 292;
/// `wheel[4].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 4, in [-1000, 1000]
pub const WT_VR_WHEEL4_HARMONIC3_PHASE: fmi2ValueReference = 293;
/// `wheel[4].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 4 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL4_HARMONIC4_AMPLITUDE: fmi2ValueReference = 294;
/// `wheel[4].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 4, in 1..=100
pub const WT_VR_WHEEL4_HARMONIC4_ORDER: fmi2ValueReference = 295;
/// `wheel[4].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 4, in [-1000, 1000]
pub const WT_VR_WHEEL4_HARMONIC4_PHASE: fmi2ValueReference = 296;
/// `wheel[4].flat[1].type` (parameter Integer): type of flat 1 of wheel 4: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[4].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL4_FLAT1_TYPE: fmi2ValueReference = 297;
/// `wheel[4].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 4, in (0, R/4)
pub const WT_VR_WHEEL4_FLAT1_DEPTH: fmi2ValueReference = 298;
/// `wheel[4].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 4, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL4_FLAT1_LENGTH: fmi2ValueReference = 299;
/// `wheel[4].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 4 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL4_FLAT1_POSITION: fmi2ValueReference = 300;
/// `wheel[4].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 4: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[4].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL4_FLAT1_SHAPE: fmi2ValueReference = 301;
/// `wheel[4].flat[2].type` (parameter Integer): type of flat 2 of wheel 4: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[4].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL4_FLAT2_TYPE: fmi2ValueReference = 302;
/// `wheel[4].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 4, in (0, R/4)
pub const WT_VR_WHEEL4_FLAT2_DEPTH: fmi2ValueReference = 303;
/// `wheel[4].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 4, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL4_FLAT2_LENGTH: fmi2ValueReference = 304;
/// `wheel[4].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 4 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL4_FLAT2_POSITION: fmi2ValueReference = 305;
/// `wheel[4].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 4: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[4].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL4_FLAT2_SHAPE: fmi2ValueReference = 306;
/// `wheel[4].flat[3].type` (parameter Integer): type of flat 3 of wheel 4: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[4].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL4_FLAT3_TYPE: fmi2ValueReference = 307;
/// `wheel[4].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 4, in (0, R/4)
pub const WT_VR_WHEEL4_FLAT3_DEPTH: fmi2ValueReference = 308;
/// `wheel[4].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 4, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL4_FLAT3_LENGTH: fmi2ValueReference = 309;
/// `wheel[4].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 4 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL4_FLAT3_POSITION: fmi2ValueReference = 310;
/// `wheel[4].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 4: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[4].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL4_FLAT3_SHAPE: fmi2ValueReference = 311;
/// `wheel[5].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 5 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL5_HARMONIC1_AMPLITUDE: fmi2ValueReference = 312;
/// `wheel[5].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 5, in 1..=100
pub const WT_VR_WHEEL5_HARMONIC1_ORDER: fmi2ValueReference = 313;
/// `wheel[5].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 5, in [-1000, 1000]
pub const WT_VR_WHEEL5_HARMONIC1_PHASE: fmi2ValueReference = 314;
/// `wheel[5].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 5 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL5_HARMONIC2_AMPLITUDE: fmi2ValueReference = 315;
/// `wheel[5].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 5, in 1..=100
pub const WT_VR_WHEEL5_HARMONIC2_ORDER: fmi2ValueReference = 316;
/// `wheel[5].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 5, in [-1000, 1000]
pub const WT_VR_WHEEL5_HARMONIC2_PHASE: fmi2ValueReference = 317;
/// `wheel[5].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 5 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL5_HARMONIC3_AMPLITUDE: fmi2ValueReference = 318;
/// `wheel[5].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 5, in 1..=100
pub const WT_VR_WHEEL5_HARMONIC3_ORDER: fmi2ValueReference = 319;
/// `wheel[5].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 5, in [-1000, 1000]
pub const WT_VR_WHEEL5_HARMONIC3_PHASE: fmi2ValueReference = 320;
/// `wheel[5].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 5 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL5_HARMONIC4_AMPLITUDE: fmi2ValueReference = 321;
/// `wheel[5].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 5, in 1..=100
pub const WT_VR_WHEEL5_HARMONIC4_ORDER: fmi2ValueReference = 322;
/// `wheel[5].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 5, in [-1000, 1000]
pub const WT_VR_WHEEL5_HARMONIC4_PHASE: fmi2ValueReference = 323;
/// `wheel[5].flat[1].type` (parameter Integer): type of flat 1 of wheel 5: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[5].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL5_FLAT1_TYPE: fmi2ValueReference = 324;
/// `wheel[5].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 5, in (0, R/4)
pub const WT_VR_WHEEL5_FLAT1_DEPTH: fmi2ValueReference = 325;
/// `wheel[5].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 5, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL5_FLAT1_LENGTH: fmi2ValueReference = 326;
/// `wheel[5].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 5 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL5_FLAT1_POSITION: fmi2ValueReference = 327;
/// `wheel[5].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 5: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[5].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL5_FLAT1_SHAPE: fmi2ValueReference = 328;
/// `wheel[5].flat[2].type` (parameter Integer): type of flat 2 of wheel 5: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[5].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL5_FLAT2_TYPE: fmi2ValueReference = 329;
/// `wheel[5].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 5, in (0, R/4)
pub const WT_VR_WHEEL5_FLAT2_DEPTH: fmi2ValueReference = 330;
/// `wheel[5].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 5, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL5_FLAT2_LENGTH: fmi2ValueReference = 331;
/// `wheel[5].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 5 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL5_FLAT2_POSITION: fmi2ValueReference = 332;
/// `wheel[5].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 5: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[5].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL5_FLAT2_SHAPE: fmi2ValueReference = 333;
/// `wheel[5].flat[3].type` (parameter Integer): type of flat 3 of wheel 5: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[5].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL5_FLAT3_TYPE: fmi2ValueReference = 334;
/// `wheel[5].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 5, in (0, R/4)
pub const WT_VR_WHEEL5_FLAT3_DEPTH: fmi2ValueReference = 335;
/// `wheel[5].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 5, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL5_FLAT3_LENGTH: fmi2ValueReference = 336;
/// `wheel[5].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 5 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL5_FLAT3_POSITION: fmi2ValueReference = 337;
/// `wheel[5].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 5: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[5].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL5_FLAT3_SHAPE: fmi2ValueReference = 338;
/// `wheel[6].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 6 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL6_HARMONIC1_AMPLITUDE: fmi2ValueReference = 339;
/// `wheel[6].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 6, in 1..=100
pub const WT_VR_WHEEL6_HARMONIC1_ORDER: fmi2ValueReference = 340;
/// `wheel[6].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 6, in [-1000, 1000]
pub const WT_VR_WHEEL6_HARMONIC1_PHASE: fmi2ValueReference = 341;
/// `wheel[6].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 6 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL6_HARMONIC2_AMPLITUDE: fmi2ValueReference = 342;
/// `wheel[6].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 6, in 1..=100
pub const WT_VR_WHEEL6_HARMONIC2_ORDER: fmi2ValueReference = 343;
/// `wheel[6].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 6, in [-1000, 1000]
pub const WT_VR_WHEEL6_HARMONIC2_PHASE: fmi2ValueReference = 344;
/// `wheel[6].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 6 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL6_HARMONIC3_AMPLITUDE: fmi2ValueReference = 345;
/// `wheel[6].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 6, in 1..=100
pub const WT_VR_WHEEL6_HARMONIC3_ORDER: fmi2ValueReference = 346;
/// `wheel[6].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 6, in [-1000, 1000]
pub const WT_VR_WHEEL6_HARMONIC3_PHASE: fmi2ValueReference = 347;
/// `wheel[6].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 6 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL6_HARMONIC4_AMPLITUDE: fmi2ValueReference = 348;
/// `wheel[6].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 6, in 1..=100
pub const WT_VR_WHEEL6_HARMONIC4_ORDER: fmi2ValueReference = 349;
/// `wheel[6].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 6, in [-1000, 1000]
pub const WT_VR_WHEEL6_HARMONIC4_PHASE: fmi2ValueReference = 350;
/// `wheel[6].flat[1].type` (parameter Integer): type of flat 1 of wheel 6: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[6].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL6_FLAT1_TYPE: fmi2ValueReference = 351;
/// `wheel[6].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 6, in (0, R/4)
pub const WT_VR_WHEEL6_FLAT1_DEPTH: fmi2ValueReference = 352;
/// `wheel[6].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 6, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL6_FLAT1_LENGTH: fmi2ValueReference = 353;
/// `wheel[6].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 6 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL6_FLAT1_POSITION: fmi2ValueReference = 354;
/// `wheel[6].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 6: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[6].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL6_FLAT1_SHAPE: fmi2ValueReference = 355;
/// `wheel[6].flat[2].type` (parameter Integer): type of flat 2 of wheel 6: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[6].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL6_FLAT2_TYPE: fmi2ValueReference = 356;
/// `wheel[6].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 6, in (0, R/4)
pub const WT_VR_WHEEL6_FLAT2_DEPTH: fmi2ValueReference = 357;
/// `wheel[6].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 6, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL6_FLAT2_LENGTH: fmi2ValueReference = 358;
/// `wheel[6].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 6 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL6_FLAT2_POSITION: fmi2ValueReference = 359;
/// `wheel[6].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 6: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[6].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL6_FLAT2_SHAPE: fmi2ValueReference = 360;
/// `wheel[6].flat[3].type` (parameter Integer): type of flat 3 of wheel 6: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[6].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL6_FLAT3_TYPE: fmi2ValueReference = 361;
/// `wheel[6].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 6, in (0, R/4)
pub const WT_VR_WHEEL6_FLAT3_DEPTH: fmi2ValueReference = 362;
/// `wheel[6].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 6, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL6_FLAT3_LENGTH: fmi2ValueReference = 363;
/// `wheel[6].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 6 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL6_FLAT3_POSITION: fmi2ValueReference = 364;
/// `wheel[6].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 6: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[6].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL6_FLAT3_SHAPE: fmi2ValueReference = 365;
/// `wheel[7].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 7 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL7_HARMONIC1_AMPLITUDE: fmi2ValueReference = 366;
/// `wheel[7].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 7, in 1..=100
pub const WT_VR_WHEEL7_HARMONIC1_ORDER: fmi2ValueReference = 367;
/// `wheel[7].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 7, in [-1000, 1000]
pub const WT_VR_WHEEL7_HARMONIC1_PHASE: fmi2ValueReference = 368;
/// `wheel[7].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 7 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL7_HARMONIC2_AMPLITUDE: fmi2ValueReference = 369;
/// `wheel[7].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 7, in 1..=100
pub const WT_VR_WHEEL7_HARMONIC2_ORDER: fmi2ValueReference = 370;
/// `wheel[7].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 7, in [-1000, 1000]
pub const WT_VR_WHEEL7_HARMONIC2_PHASE: fmi2ValueReference = 371;
/// `wheel[7].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 7 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL7_HARMONIC3_AMPLITUDE: fmi2ValueReference = 372;
/// `wheel[7].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 7, in 1..=100
pub const WT_VR_WHEEL7_HARMONIC3_ORDER: fmi2ValueReference = 373;
/// `wheel[7].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 7, in [-1000, 1000]
pub const WT_VR_WHEEL7_HARMONIC3_PHASE: fmi2ValueReference = 374;
/// `wheel[7].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 7 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL7_HARMONIC4_AMPLITUDE: fmi2ValueReference = 375;
/// `wheel[7].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 7, in 1..=100
pub const WT_VR_WHEEL7_HARMONIC4_ORDER: fmi2ValueReference = 376;
/// `wheel[7].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 7, in [-1000, 1000]
pub const WT_VR_WHEEL7_HARMONIC4_PHASE: fmi2ValueReference = 377;
/// `wheel[7].flat[1].type` (parameter Integer): type of flat 1 of wheel 7: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[7].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL7_FLAT1_TYPE: fmi2ValueReference = 378;
/// `wheel[7].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 7, in (0, R/4)
pub const WT_VR_WHEEL7_FLAT1_DEPTH: fmi2ValueReference = 379;
/// `wheel[7].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 7, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL7_FLAT1_LENGTH: fmi2ValueReference = 380;
/// `wheel[7].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 7 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL7_FLAT1_POSITION: fmi2ValueReference = 381;
/// `wheel[7].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 7: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[7].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL7_FLAT1_SHAPE: fmi2ValueReference = 382;
/// `wheel[7].flat[2].type` (parameter Integer): type of flat 2 of wheel 7: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[7].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL7_FLAT2_TYPE: fmi2ValueReference = 383;
/// `wheel[7].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 7, in (0, R/4)
pub const WT_VR_WHEEL7_FLAT2_DEPTH: fmi2ValueReference = 384;
/// `wheel[7].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 7, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL7_FLAT2_LENGTH: fmi2ValueReference = 385;
/// `wheel[7].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 7 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL7_FLAT2_POSITION: fmi2ValueReference = 386;
/// `wheel[7].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 7: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[7].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL7_FLAT2_SHAPE: fmi2ValueReference = 387;
/// `wheel[7].flat[3].type` (parameter Integer): type of flat 3 of wheel 7: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[7].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL7_FLAT3_TYPE: fmi2ValueReference = 388;
/// `wheel[7].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 7, in (0, R/4)
pub const WT_VR_WHEEL7_FLAT3_DEPTH: fmi2ValueReference = 389;
/// `wheel[7].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 7, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL7_FLAT3_LENGTH: fmi2ValueReference = 390;
/// `wheel[7].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 7 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL7_FLAT3_POSITION: fmi2ValueReference = 391;
/// `wheel[7].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 7: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[7].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL7_FLAT3_SHAPE: fmi2ValueReference = 392;
/// `wheel[8].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 8 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL8_HARMONIC1_AMPLITUDE: fmi2ValueReference = 393;
/// `wheel[8].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 8, in 1..=100
pub const WT_VR_WHEEL8_HARMONIC1_ORDER: fmi2ValueReference = 394;
/// `wheel[8].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 8, in [-1000, 1000]
pub const WT_VR_WHEEL8_HARMONIC1_PHASE: fmi2ValueReference = 395;
/// `wheel[8].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 8 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL8_HARMONIC2_AMPLITUDE: fmi2ValueReference = 396;
/// `wheel[8].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 8, in 1..=100
pub const WT_VR_WHEEL8_HARMONIC2_ORDER: fmi2ValueReference = 397;
/// `wheel[8].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 8, in [-1000, 1000]
pub const WT_VR_WHEEL8_HARMONIC2_PHASE: fmi2ValueReference = 398;
/// `wheel[8].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 8 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL8_HARMONIC3_AMPLITUDE: fmi2ValueReference = 399;
/// `wheel[8].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 8, in 1..=100
pub const WT_VR_WHEEL8_HARMONIC3_ORDER: fmi2ValueReference = 400;
/// `wheel[8].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 8, in [-1000, 1000]
pub const WT_VR_WHEEL8_HARMONIC3_PHASE: fmi2ValueReference = 401;
/// `wheel[8].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 8 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL8_HARMONIC4_AMPLITUDE: fmi2ValueReference = 402;
/// `wheel[8].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 8, in 1..=100
pub const WT_VR_WHEEL8_HARMONIC4_ORDER: fmi2ValueReference = 403;
/// `wheel[8].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 8, in [-1000, 1000]
pub const WT_VR_WHEEL8_HARMONIC4_PHASE: fmi2ValueReference = 404;
/// `wheel[8].flat[1].type` (parameter Integer): type of flat 1 of wheel 8: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[8].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL8_FLAT1_TYPE: fmi2ValueReference = 405;
/// `wheel[8].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 8, in (0, R/4)
pub const WT_VR_WHEEL8_FLAT1_DEPTH: fmi2ValueReference = 406;
/// `wheel[8].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 8, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL8_FLAT1_LENGTH: fmi2ValueReference = 407;
/// `wheel[8].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 8 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL8_FLAT1_POSITION: fmi2ValueReference = 408;
/// `wheel[8].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 8: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[8].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL8_FLAT1_SHAPE: fmi2ValueReference = 409;
/// `wheel[8].flat[2].type` (parameter Integer): type of flat 2 of wheel 8: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[8].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL8_FLAT2_TYPE: fmi2ValueReference = 410;
/// `wheel[8].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 8, in (0, R/4)
pub const WT_VR_WHEEL8_FLAT2_DEPTH: fmi2ValueReference = 411;
/// `wheel[8].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 8, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL8_FLAT2_LENGTH: fmi2ValueReference = 412;
/// `wheel[8].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 8 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL8_FLAT2_POSITION: fmi2ValueReference = 413;
/// `wheel[8].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 8: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[8].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL8_FLAT2_SHAPE: fmi2ValueReference = 414;
/// `wheel[8].flat[3].type` (parameter Integer): type of flat 3 of wheel 8: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[8].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL8_FLAT3_TYPE: fmi2ValueReference = 415;
/// `wheel[8].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 8, in (0, R/4)
pub const WT_VR_WHEEL8_FLAT3_DEPTH: fmi2ValueReference = 416;
/// `wheel[8].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 8, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL8_FLAT3_LENGTH: fmi2ValueReference = 417;
/// `wheel[8].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 8 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL8_FLAT3_POSITION: fmi2ValueReference = 418;
/// `wheel[8].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 8: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[8].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL8_FLAT3_SHAPE: fmi2ValueReference = 419;
/// `wheel[9].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 9 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL9_HARMONIC1_AMPLITUDE: fmi2ValueReference = 420;
/// `wheel[9].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 9, in 1..=100
pub const WT_VR_WHEEL9_HARMONIC1_ORDER: fmi2ValueReference = 421;
/// `wheel[9].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 9, in [-1000, 1000]
pub const WT_VR_WHEEL9_HARMONIC1_PHASE: fmi2ValueReference = 422;
/// `wheel[9].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 9 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL9_HARMONIC2_AMPLITUDE: fmi2ValueReference = 423;
/// `wheel[9].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 9, in 1..=100
pub const WT_VR_WHEEL9_HARMONIC2_ORDER: fmi2ValueReference = 424;
/// `wheel[9].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 9, in [-1000, 1000]
pub const WT_VR_WHEEL9_HARMONIC2_PHASE: fmi2ValueReference = 425;
/// `wheel[9].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 9 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL9_HARMONIC3_AMPLITUDE: fmi2ValueReference = 426;
/// `wheel[9].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 9, in 1..=100
pub const WT_VR_WHEEL9_HARMONIC3_ORDER: fmi2ValueReference = 427;
/// `wheel[9].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 9, in [-1000, 1000]
pub const WT_VR_WHEEL9_HARMONIC3_PHASE: fmi2ValueReference = 428;
/// `wheel[9].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 9 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL9_HARMONIC4_AMPLITUDE: fmi2ValueReference = 429;
/// `wheel[9].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 9, in 1..=100
pub const WT_VR_WHEEL9_HARMONIC4_ORDER: fmi2ValueReference = 430;
/// `wheel[9].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 9, in [-1000, 1000]
pub const WT_VR_WHEEL9_HARMONIC4_PHASE: fmi2ValueReference = 431;
/// `wheel[9].flat[1].type` (parameter Integer): type of flat 1 of wheel 9: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[9].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL9_FLAT1_TYPE: fmi2ValueReference = 432;
/// `wheel[9].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 9, in (0, R/4)
pub const WT_VR_WHEEL9_FLAT1_DEPTH: fmi2ValueReference = 433;
/// `wheel[9].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 9, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL9_FLAT1_LENGTH: fmi2ValueReference = 434;
/// `wheel[9].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 9 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL9_FLAT1_POSITION: fmi2ValueReference = 435;
/// `wheel[9].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 9: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[9].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL9_FLAT1_SHAPE: fmi2ValueReference = 436;
/// `wheel[9].flat[2].type` (parameter Integer): type of flat 2 of wheel 9: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[9].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL9_FLAT2_TYPE: fmi2ValueReference = 437;
/// `wheel[9].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 9, in (0, R/4)
pub const WT_VR_WHEEL9_FLAT2_DEPTH: fmi2ValueReference = 438;
/// `wheel[9].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 9, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL9_FLAT2_LENGTH: fmi2ValueReference = 439;
/// `wheel[9].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 9 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL9_FLAT2_POSITION: fmi2ValueReference = 440;
/// `wheel[9].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 9: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[9].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL9_FLAT2_SHAPE: fmi2ValueReference = 441;
/// `wheel[9].flat[3].type` (parameter Integer): type of flat 3 of wheel 9: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[9].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL9_FLAT3_TYPE: fmi2ValueReference = 442;
/// `wheel[9].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 9, in (0, R/4)
pub const WT_VR_WHEEL9_FLAT3_DEPTH: fmi2ValueReference = 443;
/// `wheel[9].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 9, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL9_FLAT3_LENGTH: fmi2ValueReference = 444;
/// `wheel[9].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 9 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL9_FLAT3_POSITION: fmi2ValueReference = 445;
/// `wheel[9].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 9: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[9].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL9_FLAT3_SHAPE: fmi2ValueReference = 446;
/// `wheel[10].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 10 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL10_HARMONIC1_AMPLITUDE: fmi2ValueReference = 447;
/// `wheel[10].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 10, in 1..=100
pub const WT_VR_WHEEL10_HARMONIC1_ORDER: fmi2ValueReference = 448;
/// `wheel[10].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 10, in [-1000, 1000]
pub const WT_VR_WHEEL10_HARMONIC1_PHASE: fmi2ValueReference = 449;
/// `wheel[10].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 10 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL10_HARMONIC2_AMPLITUDE: fmi2ValueReference = 450;
/// `wheel[10].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 10, in 1..=100
pub const WT_VR_WHEEL10_HARMONIC2_ORDER: fmi2ValueReference = 451;
/// `wheel[10].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 10, in [-1000, 1000]
pub const WT_VR_WHEEL10_HARMONIC2_PHASE: fmi2ValueReference = 452;
/// `wheel[10].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 10 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL10_HARMONIC3_AMPLITUDE: fmi2ValueReference = 453;
/// `wheel[10].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 10, in 1..=100
pub const WT_VR_WHEEL10_HARMONIC3_ORDER: fmi2ValueReference = 454;
/// `wheel[10].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 10, in [-1000, 1000]
pub const WT_VR_WHEEL10_HARMONIC3_PHASE: fmi2ValueReference = 455;
/// `wheel[10].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 10 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL10_HARMONIC4_AMPLITUDE: fmi2ValueReference = 456;
/// `wheel[10].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 10, in 1..=100
pub const WT_VR_WHEEL10_HARMONIC4_ORDER: fmi2ValueReference = 457;
/// `wheel[10].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 10, in [-1000, 1000]
pub const WT_VR_WHEEL10_HARMONIC4_PHASE: fmi2ValueReference = 458;
/// `wheel[10].flat[1].type` (parameter Integer): type of flat 1 of wheel 10: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[10].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL10_FLAT1_TYPE: fmi2ValueReference = 459;
/// `wheel[10].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 10, in (0, R/4)
pub const WT_VR_WHEEL10_FLAT1_DEPTH: fmi2ValueReference = 460;
/// `wheel[10].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 10, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL10_FLAT1_LENGTH: fmi2ValueReference = 461;
/// `wheel[10].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 10 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL10_FLAT1_POSITION: fmi2ValueReference = 462;
/// `wheel[10].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 10: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[10].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL10_FLAT1_SHAPE: fmi2ValueReference = 463;
/// `wheel[10].flat[2].type` (parameter Integer): type of flat 2 of wheel 10: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[10].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL10_FLAT2_TYPE: fmi2ValueReference = 464;
/// `wheel[10].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 10, in (0, R/4)
pub const WT_VR_WHEEL10_FLAT2_DEPTH: fmi2ValueReference = 465;
/// `wheel[10].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 10, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL10_FLAT2_LENGTH: fmi2ValueReference = 466;
/// `wheel[10].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 10 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL10_FLAT2_POSITION: fmi2ValueReference = 467;
/// `wheel[10].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 10: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[10].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL10_FLAT2_SHAPE: fmi2ValueReference = 468;
/// `wheel[10].flat[3].type` (parameter Integer): type of flat 3 of wheel 10: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[10].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL10_FLAT3_TYPE: fmi2ValueReference = 469;
/// `wheel[10].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 10, in (0, R/4)
pub const WT_VR_WHEEL10_FLAT3_DEPTH: fmi2ValueReference = 470;
/// `wheel[10].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 10, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL10_FLAT3_LENGTH: fmi2ValueReference = 471;
/// `wheel[10].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 10 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL10_FLAT3_POSITION: fmi2ValueReference = 472;
/// `wheel[10].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 10: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[10].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL10_FLAT3_SHAPE: fmi2ValueReference = 473;
/// `wheel[11].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 11 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL11_HARMONIC1_AMPLITUDE: fmi2ValueReference = 474;
/// `wheel[11].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 11, in 1..=100
pub const WT_VR_WHEEL11_HARMONIC1_ORDER: fmi2ValueReference = 475;
/// `wheel[11].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 11, in [-1000, 1000]
pub const WT_VR_WHEEL11_HARMONIC1_PHASE: fmi2ValueReference = 476;
/// `wheel[11].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 11 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL11_HARMONIC2_AMPLITUDE: fmi2ValueReference = 477;
/// `wheel[11].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 11, in 1..=100
pub const WT_VR_WHEEL11_HARMONIC2_ORDER: fmi2ValueReference = 478;
/// `wheel[11].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 11, in [-1000, 1000]
pub const WT_VR_WHEEL11_HARMONIC2_PHASE: fmi2ValueReference = 479;
/// `wheel[11].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 11 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL11_HARMONIC3_AMPLITUDE: fmi2ValueReference = 480;
/// `wheel[11].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 11, in 1..=100
pub const WT_VR_WHEEL11_HARMONIC3_ORDER: fmi2ValueReference = 481;
/// `wheel[11].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 11, in [-1000, 1000]
pub const WT_VR_WHEEL11_HARMONIC3_PHASE: fmi2ValueReference = 482;
/// `wheel[11].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 11 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL11_HARMONIC4_AMPLITUDE: fmi2ValueReference = 483;
/// `wheel[11].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 11, in 1..=100
pub const WT_VR_WHEEL11_HARMONIC4_ORDER: fmi2ValueReference = 484;
/// `wheel[11].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 11, in [-1000, 1000]
pub const WT_VR_WHEEL11_HARMONIC4_PHASE: fmi2ValueReference = 485;
/// `wheel[11].flat[1].type` (parameter Integer): type of flat 1 of wheel 11: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[11].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL11_FLAT1_TYPE: fmi2ValueReference = 486;
/// `wheel[11].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 11, in (0, R/4)
pub const WT_VR_WHEEL11_FLAT1_DEPTH: fmi2ValueReference = 487;
/// `wheel[11].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 11, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL11_FLAT1_LENGTH: fmi2ValueReference = 488;
/// `wheel[11].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 11 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL11_FLAT1_POSITION: fmi2ValueReference = 489;
/// `wheel[11].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 11: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[11].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL11_FLAT1_SHAPE: fmi2ValueReference = 490;
/// `wheel[11].flat[2].type` (parameter Integer): type of flat 2 of wheel 11: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[11].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL11_FLAT2_TYPE: fmi2ValueReference = 491;
/// `wheel[11].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 11, in (0, R/4)
pub const WT_VR_WHEEL11_FLAT2_DEPTH: fmi2ValueReference = 492;
/// `wheel[11].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 11, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL11_FLAT2_LENGTH: fmi2ValueReference = 493;
/// `wheel[11].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 11 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL11_FLAT2_POSITION: fmi2ValueReference = 494;
/// `wheel[11].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 11: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[11].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL11_FLAT2_SHAPE: fmi2ValueReference = 495;
/// `wheel[11].flat[3].type` (parameter Integer): type of flat 3 of wheel 11: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[11].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL11_FLAT3_TYPE: fmi2ValueReference = 496;
/// `wheel[11].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 11, in (0, R/4)
pub const WT_VR_WHEEL11_FLAT3_DEPTH: fmi2ValueReference = 497;
/// `wheel[11].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 11, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL11_FLAT3_LENGTH: fmi2ValueReference = 498;
/// `wheel[11].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 11 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL11_FLAT3_POSITION: fmi2ValueReference = 499;
/// `wheel[11].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 11: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[11].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL11_FLAT3_SHAPE: fmi2ValueReference = 500;
/// `wheel[12].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 12 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL12_HARMONIC1_AMPLITUDE: fmi2ValueReference = 501;
/// `wheel[12].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 12, in 1..=100
pub const WT_VR_WHEEL12_HARMONIC1_ORDER: fmi2ValueReference = 502;
/// `wheel[12].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 12, in [-1000, 1000]
pub const WT_VR_WHEEL12_HARMONIC1_PHASE: fmi2ValueReference = 503;
/// `wheel[12].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 12 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL12_HARMONIC2_AMPLITUDE: fmi2ValueReference = 504;
/// `wheel[12].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 12, in 1..=100
pub const WT_VR_WHEEL12_HARMONIC2_ORDER: fmi2ValueReference = 505;
/// `wheel[12].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 12, in [-1000, 1000]
pub const WT_VR_WHEEL12_HARMONIC2_PHASE: fmi2ValueReference = 506;
/// `wheel[12].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 12 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL12_HARMONIC3_AMPLITUDE: fmi2ValueReference = 507;
/// `wheel[12].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 12, in 1..=100
pub const WT_VR_WHEEL12_HARMONIC3_ORDER: fmi2ValueReference = 508;
/// `wheel[12].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 12, in [-1000, 1000]
pub const WT_VR_WHEEL12_HARMONIC3_PHASE: fmi2ValueReference = 509;
/// `wheel[12].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 12 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL12_HARMONIC4_AMPLITUDE: fmi2ValueReference = 510;
/// `wheel[12].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 12, in 1..=100
pub const WT_VR_WHEEL12_HARMONIC4_ORDER: fmi2ValueReference = 511;
/// `wheel[12].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 12, in [-1000, 1000]
pub const WT_VR_WHEEL12_HARMONIC4_PHASE: fmi2ValueReference = 512;
/// `wheel[12].flat[1].type` (parameter Integer): type of flat 1 of wheel 12: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[12].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL12_FLAT1_TYPE: fmi2ValueReference = 513;
/// `wheel[12].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 12, in (0, R/4)
pub const WT_VR_WHEEL12_FLAT1_DEPTH: fmi2ValueReference = 514;
/// `wheel[12].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 12, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL12_FLAT1_LENGTH: fmi2ValueReference = 515;
/// `wheel[12].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 12 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL12_FLAT1_POSITION: fmi2ValueReference = 516;
/// `wheel[12].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 12: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[12].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL12_FLAT1_SHAPE: fmi2ValueReference = 517;
/// `wheel[12].flat[2].type` (parameter Integer): type of flat 2 of wheel 12: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[12].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL12_FLAT2_TYPE: fmi2ValueReference = 518;
/// `wheel[12].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 12, in (0, R/4)
pub const WT_VR_WHEEL12_FLAT2_DEPTH: fmi2ValueReference = 519;
/// `wheel[12].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 12, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL12_FLAT2_LENGTH: fmi2ValueReference = 520;
/// `wheel[12].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 12 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL12_FLAT2_POSITION: fmi2ValueReference = 521;
/// `wheel[12].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 12: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[12].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL12_FLAT2_SHAPE: fmi2ValueReference = 522;
/// `wheel[12].flat[3].type` (parameter Integer): type of flat 3 of wheel 12: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[12].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL12_FLAT3_TYPE: fmi2ValueReference = 523;
/// `wheel[12].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 12, in (0, R/4)
pub const WT_VR_WHEEL12_FLAT3_DEPTH: fmi2ValueReference = 524;
/// `wheel[12].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 12, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL12_FLAT3_LENGTH: fmi2ValueReference = 525;
/// `wheel[12].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 12 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL12_FLAT3_POSITION: fmi2ValueReference = 526;
/// `wheel[12].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 12: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[12].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL12_FLAT3_SHAPE: fmi2ValueReference = 527;
/// `wheel[13].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 13 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL13_HARMONIC1_AMPLITUDE: fmi2ValueReference = 528;
/// `wheel[13].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 13, in 1..=100
pub const WT_VR_WHEEL13_HARMONIC1_ORDER: fmi2ValueReference = 529;
/// `wheel[13].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 13, in [-1000, 1000]
pub const WT_VR_WHEEL13_HARMONIC1_PHASE: fmi2ValueReference = 530;
/// `wheel[13].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 13 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL13_HARMONIC2_AMPLITUDE: fmi2ValueReference = 531;
/// `wheel[13].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 13, in 1..=100
pub const WT_VR_WHEEL13_HARMONIC2_ORDER: fmi2ValueReference = 532;
/// `wheel[13].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 13, in [-1000, 1000]
pub const WT_VR_WHEEL13_HARMONIC2_PHASE: fmi2ValueReference = 533;
/// `wheel[13].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 13 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL13_HARMONIC3_AMPLITUDE: fmi2ValueReference = 534;
/// `wheel[13].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 13, in 1..=100
pub const WT_VR_WHEEL13_HARMONIC3_ORDER: fmi2ValueReference = 535;
/// `wheel[13].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 13, in [-1000, 1000]
pub const WT_VR_WHEEL13_HARMONIC3_PHASE: fmi2ValueReference = 536;
/// `wheel[13].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 13 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL13_HARMONIC4_AMPLITUDE: fmi2ValueReference = 537;
/// `wheel[13].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 13, in 1..=100
pub const WT_VR_WHEEL13_HARMONIC4_ORDER: fmi2ValueReference = 538;
/// `wheel[13].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 13, in [-1000, 1000]
pub const WT_VR_WHEEL13_HARMONIC4_PHASE: fmi2ValueReference = 539;
/// `wheel[13].flat[1].type` (parameter Integer): type of flat 1 of wheel 13: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[13].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL13_FLAT1_TYPE: fmi2ValueReference = 540;
/// `wheel[13].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 13, in (0, R/4)
pub const WT_VR_WHEEL13_FLAT1_DEPTH: fmi2ValueReference = 541;
/// `wheel[13].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 13, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL13_FLAT1_LENGTH: fmi2ValueReference = 542;
/// `wheel[13].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 13 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL13_FLAT1_POSITION: fmi2ValueReference = 543;
/// `wheel[13].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 13: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[13].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL13_FLAT1_SHAPE: fmi2ValueReference = 544;
/// `wheel[13].flat[2].type` (parameter Integer): type of flat 2 of wheel 13: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[13].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL13_FLAT2_TYPE: fmi2ValueReference = 545;
/// `wheel[13].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 13, in (0, R/4)
pub const WT_VR_WHEEL13_FLAT2_DEPTH: fmi2ValueReference = 546;
/// `wheel[13].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 13, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL13_FLAT2_LENGTH: fmi2ValueReference = 547;
/// `wheel[13].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 13 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL13_FLAT2_POSITION: fmi2ValueReference = 548;
/// `wheel[13].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 13: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[13].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL13_FLAT2_SHAPE: fmi2ValueReference = 549;
/// `wheel[13].flat[3].type` (parameter Integer): type of flat 3 of wheel 13: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[13].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL13_FLAT3_TYPE: fmi2ValueReference = 550;
/// `wheel[13].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 13, in (0, R/4)
pub const WT_VR_WHEEL13_FLAT3_DEPTH: fmi2ValueReference = 551;
/// `wheel[13].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 13, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL13_FLAT3_LENGTH: fmi2ValueReference = 552;
/// `wheel[13].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 13 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL13_FLAT3_POSITION: fmi2ValueReference = 553;
/// `wheel[13].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 13: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[13].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL13_FLAT3_SHAPE: fmi2ValueReference = 554;
/// `wheel[14].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 14 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL14_HARMONIC1_AMPLITUDE: fmi2ValueReference = 555;
/// `wheel[14].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 14, in 1..=100
pub const WT_VR_WHEEL14_HARMONIC1_ORDER: fmi2ValueReference = 556;
/// `wheel[14].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 14, in [-1000, 1000]
pub const WT_VR_WHEEL14_HARMONIC1_PHASE: fmi2ValueReference = 557;
/// `wheel[14].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 14 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL14_HARMONIC2_AMPLITUDE: fmi2ValueReference = 558;
/// `wheel[14].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 14, in 1..=100
pub const WT_VR_WHEEL14_HARMONIC2_ORDER: fmi2ValueReference = 559;
/// `wheel[14].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 14, in [-1000, 1000]
pub const WT_VR_WHEEL14_HARMONIC2_PHASE: fmi2ValueReference = 560;
/// `wheel[14].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 14 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL14_HARMONIC3_AMPLITUDE: fmi2ValueReference = 561;
/// `wheel[14].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 14, in 1..=100
pub const WT_VR_WHEEL14_HARMONIC3_ORDER: fmi2ValueReference = 562;
/// `wheel[14].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 14, in [-1000, 1000]
pub const WT_VR_WHEEL14_HARMONIC3_PHASE: fmi2ValueReference = 563;
/// `wheel[14].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 14 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL14_HARMONIC4_AMPLITUDE: fmi2ValueReference = 564;
/// `wheel[14].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 14, in 1..=100
pub const WT_VR_WHEEL14_HARMONIC4_ORDER: fmi2ValueReference = 565;
/// `wheel[14].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 14, in [-1000, 1000]
pub const WT_VR_WHEEL14_HARMONIC4_PHASE: fmi2ValueReference = 566;
/// `wheel[14].flat[1].type` (parameter Integer): type of flat 1 of wheel 14: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[14].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL14_FLAT1_TYPE: fmi2ValueReference = 567;
/// `wheel[14].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 14, in (0, R/4)
pub const WT_VR_WHEEL14_FLAT1_DEPTH: fmi2ValueReference = 568;
/// `wheel[14].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 14, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL14_FLAT1_LENGTH: fmi2ValueReference = 569;
/// `wheel[14].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 14 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL14_FLAT1_POSITION: fmi2ValueReference = 570;
/// `wheel[14].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 14: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[14].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL14_FLAT1_SHAPE: fmi2ValueReference = 571;
/// `wheel[14].flat[2].type` (parameter Integer): type of flat 2 of wheel 14: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[14].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL14_FLAT2_TYPE: fmi2ValueReference = 572;
/// `wheel[14].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 14, in (0, R/4)
pub const WT_VR_WHEEL14_FLAT2_DEPTH: fmi2ValueReference = 573;
/// `wheel[14].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 14, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL14_FLAT2_LENGTH: fmi2ValueReference = 574;
/// `wheel[14].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 14 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL14_FLAT2_POSITION: fmi2ValueReference = 575;
/// `wheel[14].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 14: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[14].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL14_FLAT2_SHAPE: fmi2ValueReference = 576;
/// `wheel[14].flat[3].type` (parameter Integer): type of flat 3 of wheel 14: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[14].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL14_FLAT3_TYPE: fmi2ValueReference = 577;
/// `wheel[14].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 14, in (0, R/4)
pub const WT_VR_WHEEL14_FLAT3_DEPTH: fmi2ValueReference = 578;
/// `wheel[14].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 14, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL14_FLAT3_LENGTH: fmi2ValueReference = 579;
/// `wheel[14].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 14 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL14_FLAT3_POSITION: fmi2ValueReference = 580;
/// `wheel[14].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 14: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[14].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL14_FLAT3_SHAPE: fmi2ValueReference = 581;
/// `wheel[15].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 15 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL15_HARMONIC1_AMPLITUDE: fmi2ValueReference = 582;
/// `wheel[15].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 15, in 1..=100
pub const WT_VR_WHEEL15_HARMONIC1_ORDER: fmi2ValueReference = 583;
/// `wheel[15].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 15, in [-1000, 1000]
pub const WT_VR_WHEEL15_HARMONIC1_PHASE: fmi2ValueReference = 584;
/// `wheel[15].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 15 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL15_HARMONIC2_AMPLITUDE: fmi2ValueReference = 585;
/// `wheel[15].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 15, in 1..=100
pub const WT_VR_WHEEL15_HARMONIC2_ORDER: fmi2ValueReference = 586;
/// `wheel[15].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 15, in [-1000, 1000]
pub const WT_VR_WHEEL15_HARMONIC2_PHASE: fmi2ValueReference = 587;
/// `wheel[15].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 15 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL15_HARMONIC3_AMPLITUDE: fmi2ValueReference = 588;
/// `wheel[15].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 15, in 1..=100
pub const WT_VR_WHEEL15_HARMONIC3_ORDER: fmi2ValueReference = 589;
/// `wheel[15].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 15, in [-1000, 1000]
pub const WT_VR_WHEEL15_HARMONIC3_PHASE: fmi2ValueReference = 590;
/// `wheel[15].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 15 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL15_HARMONIC4_AMPLITUDE: fmi2ValueReference = 591;
/// `wheel[15].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 15, in 1..=100
pub const WT_VR_WHEEL15_HARMONIC4_ORDER: fmi2ValueReference = 592;
/// `wheel[15].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 15, in [-1000, 1000]
pub const WT_VR_WHEEL15_HARMONIC4_PHASE: fmi2ValueReference = 593;
/// `wheel[15].flat[1].type` (parameter Integer): type of flat 1 of wheel 15: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[15].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL15_FLAT1_TYPE: fmi2ValueReference = 594;
/// `wheel[15].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 15, in (0, R/4)
pub const WT_VR_WHEEL15_FLAT1_DEPTH: fmi2ValueReference = 595;
/// `wheel[15].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 15, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL15_FLAT1_LENGTH: fmi2ValueReference = 596;
/// `wheel[15].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 15 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL15_FLAT1_POSITION: fmi2ValueReference = 597;
/// `wheel[15].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 15: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[15].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL15_FLAT1_SHAPE: fmi2ValueReference = 598;
/// `wheel[15].flat[2].type` (parameter Integer): type of flat 2 of wheel 15: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[15].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL15_FLAT2_TYPE: fmi2ValueReference = 599;
/// `wheel[15].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 15, in (0, R/4)
pub const WT_VR_WHEEL15_FLAT2_DEPTH: fmi2ValueReference = 600;
/// `wheel[15].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 15, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL15_FLAT2_LENGTH: fmi2ValueReference = 601;
/// `wheel[15].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 15 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL15_FLAT2_POSITION: fmi2ValueReference = 602;
/// `wheel[15].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 15: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[15].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL15_FLAT2_SHAPE: fmi2ValueReference = 603;
/// `wheel[15].flat[3].type` (parameter Integer): type of flat 3 of wheel 15: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[15].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL15_FLAT3_TYPE: fmi2ValueReference = 604;
/// `wheel[15].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 15, in (0, R/4)
pub const WT_VR_WHEEL15_FLAT3_DEPTH: fmi2ValueReference = 605;
/// `wheel[15].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 15, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL15_FLAT3_LENGTH: fmi2ValueReference = 606;
/// `wheel[15].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 15 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL15_FLAT3_POSITION: fmi2ValueReference = 607;
/// `wheel[15].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 15: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[15].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL15_FLAT3_SHAPE: fmi2ValueReference = 608;
/// `wheel[16].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 16 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL16_HARMONIC1_AMPLITUDE: fmi2ValueReference = 609;
/// `wheel[16].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 16, in 1..=100
pub const WT_VR_WHEEL16_HARMONIC1_ORDER: fmi2ValueReference = 610;
/// `wheel[16].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 16, in [-1000, 1000]
pub const WT_VR_WHEEL16_HARMONIC1_PHASE: fmi2ValueReference = 611;
/// `wheel[16].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 16 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL16_HARMONIC2_AMPLITUDE: fmi2ValueReference = 612;
/// `wheel[16].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 16, in 1..=100
pub const WT_VR_WHEEL16_HARMONIC2_ORDER: fmi2ValueReference = 613;
/// `wheel[16].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 16, in [-1000, 1000]
pub const WT_VR_WHEEL16_HARMONIC2_PHASE: fmi2ValueReference = 614;
/// `wheel[16].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 16 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL16_HARMONIC3_AMPLITUDE: fmi2ValueReference = 615;
/// `wheel[16].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 16, in 1..=100
pub const WT_VR_WHEEL16_HARMONIC3_ORDER: fmi2ValueReference = 616;
/// `wheel[16].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 16, in [-1000, 1000]
pub const WT_VR_WHEEL16_HARMONIC3_PHASE: fmi2ValueReference = 617;
/// `wheel[16].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 16 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL16_HARMONIC4_AMPLITUDE: fmi2ValueReference = 618;
/// `wheel[16].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 16, in 1..=100
pub const WT_VR_WHEEL16_HARMONIC4_ORDER: fmi2ValueReference = 619;
/// `wheel[16].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 16, in [-1000, 1000]
pub const WT_VR_WHEEL16_HARMONIC4_PHASE: fmi2ValueReference = 620;
/// `wheel[16].flat[1].type` (parameter Integer): type of flat 1 of wheel 16: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[16].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL16_FLAT1_TYPE: fmi2ValueReference = 621;
/// `wheel[16].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 16, in (0, R/4)
pub const WT_VR_WHEEL16_FLAT1_DEPTH: fmi2ValueReference = 622;
/// `wheel[16].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 16, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL16_FLAT1_LENGTH: fmi2ValueReference = 623;
/// `wheel[16].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 16 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL16_FLAT1_POSITION: fmi2ValueReference = 624;
/// `wheel[16].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 16: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[16].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL16_FLAT1_SHAPE: fmi2ValueReference = 625;
/// `wheel[16].flat[2].type` (parameter Integer): type of flat 2 of wheel 16: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[16].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL16_FLAT2_TYPE: fmi2ValueReference = 626;
/// `wheel[16].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 16, in (0, R/4)
pub const WT_VR_WHEEL16_FLAT2_DEPTH: fmi2ValueReference = 627;
/// `wheel[16].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 16, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL16_FLAT2_LENGTH: fmi2ValueReference = 628;
/// `wheel[16].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 16 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL16_FLAT2_POSITION: fmi2ValueReference = 629;
/// `wheel[16].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 16: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[16].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL16_FLAT2_SHAPE: fmi2ValueReference = 630;
/// `wheel[16].flat[3].type` (parameter Integer): type of flat 3 of wheel 16: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[16].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL16_FLAT3_TYPE: fmi2ValueReference = 631;
/// `wheel[16].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 16, in (0, R/4)
pub const WT_VR_WHEEL16_FLAT3_DEPTH: fmi2ValueReference = 632;
/// `wheel[16].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 16, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL16_FLAT3_LENGTH: fmi2ValueReference = 633;
/// `wheel[16].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 16 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL16_FLAT3_POSITION: fmi2ValueReference = 634;
/// `wheel[16].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 16: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[16].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL16_FLAT3_SHAPE: fmi2ValueReference = 635;
/// `wheel[17].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 17 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL17_HARMONIC1_AMPLITUDE: fmi2ValueReference = 636;
/// `wheel[17].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 17, in 1..=100
pub const WT_VR_WHEEL17_HARMONIC1_ORDER: fmi2ValueReference = 637;
/// `wheel[17].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 17, in [-1000, 1000]
pub const WT_VR_WHEEL17_HARMONIC1_PHASE: fmi2ValueReference = 638;
/// `wheel[17].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 17 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL17_HARMONIC2_AMPLITUDE: fmi2ValueReference = 639;
/// `wheel[17].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 17, in 1..=100
pub const WT_VR_WHEEL17_HARMONIC2_ORDER: fmi2ValueReference = 640;
/// `wheel[17].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 17, in [-1000, 1000]
pub const WT_VR_WHEEL17_HARMONIC2_PHASE: fmi2ValueReference = 641;
/// `wheel[17].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 17 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL17_HARMONIC3_AMPLITUDE: fmi2ValueReference = 642;
/// `wheel[17].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 17, in 1..=100
pub const WT_VR_WHEEL17_HARMONIC3_ORDER: fmi2ValueReference = 643;
/// `wheel[17].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 17, in [-1000, 1000]
pub const WT_VR_WHEEL17_HARMONIC3_PHASE: fmi2ValueReference = 644;
/// `wheel[17].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 17 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL17_HARMONIC4_AMPLITUDE: fmi2ValueReference = 645;
/// `wheel[17].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 17, in 1..=100
pub const WT_VR_WHEEL17_HARMONIC4_ORDER: fmi2ValueReference = 646;
/// `wheel[17].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 17, in [-1000, 1000]
pub const WT_VR_WHEEL17_HARMONIC4_PHASE: fmi2ValueReference = 647;
/// `wheel[17].flat[1].type` (parameter Integer): type of flat 1 of wheel 17: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[17].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL17_FLAT1_TYPE: fmi2ValueReference = 648;
/// `wheel[17].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 17, in (0, R/4)
pub const WT_VR_WHEEL17_FLAT1_DEPTH: fmi2ValueReference = 649;
/// `wheel[17].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 17, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL17_FLAT1_LENGTH: fmi2ValueReference = 650;
/// `wheel[17].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 17 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL17_FLAT1_POSITION: fmi2ValueReference = 651;
/// `wheel[17].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 17: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[17].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL17_FLAT1_SHAPE: fmi2ValueReference = 652;
/// `wheel[17].flat[2].type` (parameter Integer): type of flat 2 of wheel 17: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[17].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL17_FLAT2_TYPE: fmi2ValueReference = 653;
/// `wheel[17].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 17, in (0, R/4)
pub const WT_VR_WHEEL17_FLAT2_DEPTH: fmi2ValueReference = 654;
/// `wheel[17].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 17, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL17_FLAT2_LENGTH: fmi2ValueReference = 655;
/// `wheel[17].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 17 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL17_FLAT2_POSITION: fmi2ValueReference = 656;
/// `wheel[17].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 17: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[17].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL17_FLAT2_SHAPE: fmi2ValueReference = 657;
/// `wheel[17].flat[3].type` (parameter Integer): type of flat 3 of wheel 17: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[17].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL17_FLAT3_TYPE: fmi2ValueReference = 658;
/// `wheel[17].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 17, in (0, R/4)
pub const WT_VR_WHEEL17_FLAT3_DEPTH: fmi2ValueReference = 659;
/// `wheel[17].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 17, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL17_FLAT3_LENGTH: fmi2ValueReference = 660;
/// `wheel[17].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 17 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL17_FLAT3_POSITION: fmi2ValueReference = 661;
/// `wheel[17].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 17: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[17].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL17_FLAT3_SHAPE: fmi2ValueReference = 662;
/// `wheel[18].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 18 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL18_HARMONIC1_AMPLITUDE: fmi2ValueReference = 663;
/// `wheel[18].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 18, in 1..=100
pub const WT_VR_WHEEL18_HARMONIC1_ORDER: fmi2ValueReference = 664;
/// `wheel[18].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 18, in [-1000, 1000]
pub const WT_VR_WHEEL18_HARMONIC1_PHASE: fmi2ValueReference = 665;
/// `wheel[18].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 18 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL18_HARMONIC2_AMPLITUDE: fmi2ValueReference = 666;
/// `wheel[18].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 18, in 1..=100
pub const WT_VR_WHEEL18_HARMONIC2_ORDER: fmi2ValueReference = 667;
/// `wheel[18].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 18, in [-1000, 1000]
pub const WT_VR_WHEEL18_HARMONIC2_PHASE: fmi2ValueReference = 668;
/// `wheel[18].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 18 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL18_HARMONIC3_AMPLITUDE: fmi2ValueReference = 669;
/// `wheel[18].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 18, in 1..=100
pub const WT_VR_WHEEL18_HARMONIC3_ORDER: fmi2ValueReference = 670;
/// `wheel[18].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 18, in [-1000, 1000]
pub const WT_VR_WHEEL18_HARMONIC3_PHASE: fmi2ValueReference = 671;
/// `wheel[18].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 18 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL18_HARMONIC4_AMPLITUDE: fmi2ValueReference = 672;
/// `wheel[18].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 18, in 1..=100
pub const WT_VR_WHEEL18_HARMONIC4_ORDER: fmi2ValueReference = 673;
/// `wheel[18].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 18, in [-1000, 1000]
pub const WT_VR_WHEEL18_HARMONIC4_PHASE: fmi2ValueReference = 674;
/// `wheel[18].flat[1].type` (parameter Integer): type of flat 1 of wheel 18: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[18].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL18_FLAT1_TYPE: fmi2ValueReference = 675;
/// `wheel[18].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 18, in (0, R/4)
pub const WT_VR_WHEEL18_FLAT1_DEPTH: fmi2ValueReference = 676;
/// `wheel[18].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 18, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL18_FLAT1_LENGTH: fmi2ValueReference = 677;
/// `wheel[18].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 18 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL18_FLAT1_POSITION: fmi2ValueReference = 678;
/// `wheel[18].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 18: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[18].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL18_FLAT1_SHAPE: fmi2ValueReference = 679;
/// `wheel[18].flat[2].type` (parameter Integer): type of flat 2 of wheel 18: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[18].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL18_FLAT2_TYPE: fmi2ValueReference = 680;
/// `wheel[18].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 18, in (0, R/4)
pub const WT_VR_WHEEL18_FLAT2_DEPTH: fmi2ValueReference = 681;
/// `wheel[18].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 18, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL18_FLAT2_LENGTH: fmi2ValueReference = 682;
/// `wheel[18].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 18 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL18_FLAT2_POSITION: fmi2ValueReference = 683;
/// `wheel[18].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 18: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[18].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL18_FLAT2_SHAPE: fmi2ValueReference = 684;
/// `wheel[18].flat[3].type` (parameter Integer): type of flat 3 of wheel 18: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[18].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL18_FLAT3_TYPE: fmi2ValueReference = 685;
/// `wheel[18].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 18, in (0, R/4)
pub const WT_VR_WHEEL18_FLAT3_DEPTH: fmi2ValueReference = 686;
/// `wheel[18].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 18, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL18_FLAT3_LENGTH: fmi2ValueReference = 687;
/// `wheel[18].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 18 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL18_FLAT3_POSITION: fmi2ValueReference = 688;
/// `wheel[18].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 18: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[18].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL18_FLAT3_SHAPE: fmi2ValueReference = 689;
/// `wheel[19].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 19 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL19_HARMONIC1_AMPLITUDE: fmi2ValueReference = 690;
/// `wheel[19].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 19, in 1..=100
pub const WT_VR_WHEEL19_HARMONIC1_ORDER: fmi2ValueReference = 691;
/// `wheel[19].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 19, in [-1000, 1000]
pub const WT_VR_WHEEL19_HARMONIC1_PHASE: fmi2ValueReference = 692;
/// `wheel[19].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 19 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL19_HARMONIC2_AMPLITUDE: fmi2ValueReference = 693;
/// `wheel[19].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 19, in 1..=100
pub const WT_VR_WHEEL19_HARMONIC2_ORDER: fmi2ValueReference = 694;
/// `wheel[19].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 19, in [-1000, 1000]
pub const WT_VR_WHEEL19_HARMONIC2_PHASE: fmi2ValueReference = 695;
/// `wheel[19].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 19 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL19_HARMONIC3_AMPLITUDE: fmi2ValueReference = 696;
/// `wheel[19].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 19, in 1..=100
pub const WT_VR_WHEEL19_HARMONIC3_ORDER: fmi2ValueReference = 697;
/// `wheel[19].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 19, in [-1000, 1000]
pub const WT_VR_WHEEL19_HARMONIC3_PHASE: fmi2ValueReference = 698;
/// `wheel[19].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 19 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL19_HARMONIC4_AMPLITUDE: fmi2ValueReference = 699;
/// `wheel[19].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 19, in 1..=100
pub const WT_VR_WHEEL19_HARMONIC4_ORDER: fmi2ValueReference = 700;
/// `wheel[19].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 19, in [-1000, 1000]
pub const WT_VR_WHEEL19_HARMONIC4_PHASE: fmi2ValueReference = 701;
/// `wheel[19].flat[1].type` (parameter Integer): type of flat 1 of wheel 19: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[19].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL19_FLAT1_TYPE: fmi2ValueReference = 702;
/// `wheel[19].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 19, in (0, R/4)
pub const WT_VR_WHEEL19_FLAT1_DEPTH: fmi2ValueReference = 703;
/// `wheel[19].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 19, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL19_FLAT1_LENGTH: fmi2ValueReference = 704;
/// `wheel[19].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 19 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL19_FLAT1_POSITION: fmi2ValueReference = 705;
/// `wheel[19].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 19: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[19].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL19_FLAT1_SHAPE: fmi2ValueReference = 706;
/// `wheel[19].flat[2].type` (parameter Integer): type of flat 2 of wheel 19: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[19].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL19_FLAT2_TYPE: fmi2ValueReference = 707;
/// `wheel[19].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 19, in (0, R/4)
pub const WT_VR_WHEEL19_FLAT2_DEPTH: fmi2ValueReference = 708;
/// `wheel[19].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 19, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL19_FLAT2_LENGTH: fmi2ValueReference = 709;
/// `wheel[19].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 19 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL19_FLAT2_POSITION: fmi2ValueReference = 710;
/// `wheel[19].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 19: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[19].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL19_FLAT2_SHAPE: fmi2ValueReference = 711;
/// `wheel[19].flat[3].type` (parameter Integer): type of flat 3 of wheel 19: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[19].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL19_FLAT3_TYPE: fmi2ValueReference = 712;
/// `wheel[19].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 19, in (0, R/4)
pub const WT_VR_WHEEL19_FLAT3_DEPTH: fmi2ValueReference = 713;
/// `wheel[19].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 19, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL19_FLAT3_LENGTH: fmi2ValueReference = 714;
/// `wheel[19].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 19 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL19_FLAT3_POSITION: fmi2ValueReference = 715;
/// `wheel[19].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 19: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[19].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL19_FLAT3_SHAPE: fmi2ValueReference = 716;
/// `wheel[20].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 20 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL20_HARMONIC1_AMPLITUDE: fmi2ValueReference = 717;
/// `wheel[20].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 20, in 1..=100
pub const WT_VR_WHEEL20_HARMONIC1_ORDER: fmi2ValueReference = 718;
/// `wheel[20].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 20, in [-1000, 1000]
pub const WT_VR_WHEEL20_HARMONIC1_PHASE: fmi2ValueReference = 719;
/// `wheel[20].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 20 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL20_HARMONIC2_AMPLITUDE: fmi2ValueReference = 720;
/// `wheel[20].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 20, in 1..=100
pub const WT_VR_WHEEL20_HARMONIC2_ORDER: fmi2ValueReference = 721;
/// `wheel[20].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 20, in [-1000, 1000]
pub const WT_VR_WHEEL20_HARMONIC2_PHASE: fmi2ValueReference = 722;
/// `wheel[20].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 20 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL20_HARMONIC3_AMPLITUDE: fmi2ValueReference = 723;
/// `wheel[20].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 20, in 1..=100
pub const WT_VR_WHEEL20_HARMONIC3_ORDER: fmi2ValueReference = 724;
/// `wheel[20].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 20, in [-1000, 1000]
pub const WT_VR_WHEEL20_HARMONIC3_PHASE: fmi2ValueReference = 725;
/// `wheel[20].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 20 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL20_HARMONIC4_AMPLITUDE: fmi2ValueReference = 726;
/// `wheel[20].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 20, in 1..=100
pub const WT_VR_WHEEL20_HARMONIC4_ORDER: fmi2ValueReference = 727;
/// `wheel[20].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 20, in [-1000, 1000]
pub const WT_VR_WHEEL20_HARMONIC4_PHASE: fmi2ValueReference = 728;
/// `wheel[20].flat[1].type` (parameter Integer): type of flat 1 of wheel 20: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[20].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL20_FLAT1_TYPE: fmi2ValueReference = 729;
/// `wheel[20].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 20, in (0, R/4)
pub const WT_VR_WHEEL20_FLAT1_DEPTH: fmi2ValueReference = 730;
/// `wheel[20].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 20, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL20_FLAT1_LENGTH: fmi2ValueReference = 731;
/// `wheel[20].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 20 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL20_FLAT1_POSITION: fmi2ValueReference = 732;
/// `wheel[20].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 20: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[20].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL20_FLAT1_SHAPE: fmi2ValueReference = 733;
/// `wheel[20].flat[2].type` (parameter Integer): type of flat 2 of wheel 20: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[20].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL20_FLAT2_TYPE: fmi2ValueReference = 734;
/// `wheel[20].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 20, in (0, R/4)
pub const WT_VR_WHEEL20_FLAT2_DEPTH: fmi2ValueReference = 735;
/// `wheel[20].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 20, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL20_FLAT2_LENGTH: fmi2ValueReference = 736;
/// `wheel[20].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 20 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL20_FLAT2_POSITION: fmi2ValueReference = 737;
/// `wheel[20].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 20: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[20].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL20_FLAT2_SHAPE: fmi2ValueReference = 738;
/// `wheel[20].flat[3].type` (parameter Integer): type of flat 3 of wheel 20: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[20].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL20_FLAT3_TYPE: fmi2ValueReference = 739;
/// `wheel[20].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 20, in (0, R/4)
pub const WT_VR_WHEEL20_FLAT3_DEPTH: fmi2ValueReference = 740;
/// `wheel[20].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 20, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL20_FLAT3_LENGTH: fmi2ValueReference = 741;
/// `wheel[20].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 20 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL20_FLAT3_POSITION: fmi2ValueReference = 742;
/// `wheel[20].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 20: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[20].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL20_FLAT3_SHAPE: fmi2ValueReference = 743;
/// `wheel[21].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 21 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL21_HARMONIC1_AMPLITUDE: fmi2ValueReference = 744;
/// `wheel[21].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 21, in 1..=100
pub const WT_VR_WHEEL21_HARMONIC1_ORDER: fmi2ValueReference = 745;
/// `wheel[21].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 21, in [-1000, 1000]
pub const WT_VR_WHEEL21_HARMONIC1_PHASE: fmi2ValueReference = 746;
/// `wheel[21].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 21 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL21_HARMONIC2_AMPLITUDE: fmi2ValueReference = 747;
/// `wheel[21].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 21, in 1..=100
pub const WT_VR_WHEEL21_HARMONIC2_ORDER: fmi2ValueReference = 748;
/// `wheel[21].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 21, in [-1000, 1000]
pub const WT_VR_WHEEL21_HARMONIC2_PHASE: fmi2ValueReference = 749;
/// `wheel[21].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 21 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL21_HARMONIC3_AMPLITUDE: fmi2ValueReference = 750;
/// `wheel[21].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 21, in 1..=100
pub const WT_VR_WHEEL21_HARMONIC3_ORDER: fmi2ValueReference = 751;
/// `wheel[21].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 21, in [-1000, 1000]
pub const WT_VR_WHEEL21_HARMONIC3_PHASE: fmi2ValueReference = 752;
/// `wheel[21].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 21 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL21_HARMONIC4_AMPLITUDE: fmi2ValueReference = 753;
/// `wheel[21].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 21, in 1..=100
pub const WT_VR_WHEEL21_HARMONIC4_ORDER: fmi2ValueReference = 754;
/// `wheel[21].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 21, in [-1000, 1000]
pub const WT_VR_WHEEL21_HARMONIC4_PHASE: fmi2ValueReference = 755;
/// `wheel[21].flat[1].type` (parameter Integer): type of flat 1 of wheel 21: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[21].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL21_FLAT1_TYPE: fmi2ValueReference = 756;
/// `wheel[21].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 21, in (0, R/4)
pub const WT_VR_WHEEL21_FLAT1_DEPTH: fmi2ValueReference = 757;
/// `wheel[21].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 21, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL21_FLAT1_LENGTH: fmi2ValueReference = 758;
/// `wheel[21].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 21 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL21_FLAT1_POSITION: fmi2ValueReference = 759;
/// `wheel[21].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 21: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[21].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL21_FLAT1_SHAPE: fmi2ValueReference = 760;
/// `wheel[21].flat[2].type` (parameter Integer): type of flat 2 of wheel 21: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[21].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL21_FLAT2_TYPE: fmi2ValueReference = 761;
/// `wheel[21].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 21, in (0, R/4)
pub const WT_VR_WHEEL21_FLAT2_DEPTH: fmi2ValueReference = 762;
/// `wheel[21].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 21, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL21_FLAT2_LENGTH: fmi2ValueReference = 763;
/// `wheel[21].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 21 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL21_FLAT2_POSITION: fmi2ValueReference = 764;
/// `wheel[21].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 21: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[21].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL21_FLAT2_SHAPE: fmi2ValueReference = 765;
/// `wheel[21].flat[3].type` (parameter Integer): type of flat 3 of wheel 21: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[21].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL21_FLAT3_TYPE: fmi2ValueReference = 766;
/// `wheel[21].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 21, in (0, R/4)
pub const WT_VR_WHEEL21_FLAT3_DEPTH: fmi2ValueReference = 767;
/// `wheel[21].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 21, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL21_FLAT3_LENGTH: fmi2ValueReference = 768;
/// `wheel[21].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 21 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL21_FLAT3_POSITION: fmi2ValueReference = 769;
/// `wheel[21].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 21: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[21].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL21_FLAT3_SHAPE: fmi2ValueReference = 770;
/// `wheel[22].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 22 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL22_HARMONIC1_AMPLITUDE: fmi2ValueReference = 771;
/// `wheel[22].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 22, in 1..=100
pub const WT_VR_WHEEL22_HARMONIC1_ORDER: fmi2ValueReference = 772;
/// `wheel[22].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 22, in [-1000, 1000]
pub const WT_VR_WHEEL22_HARMONIC1_PHASE: fmi2ValueReference = 773;
/// `wheel[22].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 22 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL22_HARMONIC2_AMPLITUDE: fmi2ValueReference = 774;
/// `wheel[22].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 22, in 1..=100
pub const WT_VR_WHEEL22_HARMONIC2_ORDER: fmi2ValueReference = 775;
/// `wheel[22].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 22, in [-1000, 1000]
pub const WT_VR_WHEEL22_HARMONIC2_PHASE: fmi2ValueReference = 776;
/// `wheel[22].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 22 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL22_HARMONIC3_AMPLITUDE: fmi2ValueReference = 777;
/// `wheel[22].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 22, in 1..=100
pub const WT_VR_WHEEL22_HARMONIC3_ORDER: fmi2ValueReference = 778;
/// `wheel[22].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 22, in [-1000, 1000]
pub const WT_VR_WHEEL22_HARMONIC3_PHASE: fmi2ValueReference = 779;
/// `wheel[22].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 22 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL22_HARMONIC4_AMPLITUDE: fmi2ValueReference = 780;
/// `wheel[22].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 22, in 1..=100
pub const WT_VR_WHEEL22_HARMONIC4_ORDER: fmi2ValueReference = 781;
/// `wheel[22].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 22, in [-1000, 1000]
pub const WT_VR_WHEEL22_HARMONIC4_PHASE: fmi2ValueReference = 782;
/// `wheel[22].flat[1].type` (parameter Integer): type of flat 1 of wheel 22: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[22].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL22_FLAT1_TYPE: fmi2ValueReference = 783;
/// `wheel[22].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 22, in (0, R/4)
pub const WT_VR_WHEEL22_FLAT1_DEPTH: fmi2ValueReference = 784;
/// `wheel[22].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 22, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL22_FLAT1_LENGTH: fmi2ValueReference = 785;
/// `wheel[22].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 22 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL22_FLAT1_POSITION: fmi2ValueReference = 786;
/// `wheel[22].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 22: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[22].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL22_FLAT1_SHAPE: fmi2ValueReference = 787;
/// `wheel[22].flat[2].type` (parameter Integer): type of flat 2 of wheel 22: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[22].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL22_FLAT2_TYPE: fmi2ValueReference = 788;
/// `wheel[22].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 22, in (0, R/4)
pub const WT_VR_WHEEL22_FLAT2_DEPTH: fmi2ValueReference = 789;
/// `wheel[22].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 22, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL22_FLAT2_LENGTH: fmi2ValueReference = 790;
/// `wheel[22].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 22 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL22_FLAT2_POSITION: fmi2ValueReference = 791;
/// `wheel[22].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 22: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[22].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL22_FLAT2_SHAPE: fmi2ValueReference = 792;
/// `wheel[22].flat[3].type` (parameter Integer): type of flat 3 of wheel 22: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[22].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL22_FLAT3_TYPE: fmi2ValueReference = 793;
/// `wheel[22].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 22, in (0, R/4)
pub const WT_VR_WHEEL22_FLAT3_DEPTH: fmi2ValueReference = 794;
/// `wheel[22].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 22, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL22_FLAT3_LENGTH: fmi2ValueReference = 795;
/// `wheel[22].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 22 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL22_FLAT3_POSITION: fmi2ValueReference = 796;
/// `wheel[22].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 22: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[22].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL22_FLAT3_SHAPE: fmi2ValueReference = 797;
/// `wheel[23].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 23 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL23_HARMONIC1_AMPLITUDE: fmi2ValueReference = 798;
/// `wheel[23].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 23, in 1..=100
pub const WT_VR_WHEEL23_HARMONIC1_ORDER: fmi2ValueReference = 799;
/// `wheel[23].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 23, in [-1000, 1000]
pub const WT_VR_WHEEL23_HARMONIC1_PHASE: fmi2ValueReference = 800;
/// `wheel[23].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 23 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL23_HARMONIC2_AMPLITUDE: fmi2ValueReference = 801;
/// `wheel[23].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 23, in 1..=100
pub const WT_VR_WHEEL23_HARMONIC2_ORDER: fmi2ValueReference = 802;
/// `wheel[23].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 23, in [-1000, 1000]
pub const WT_VR_WHEEL23_HARMONIC2_PHASE: fmi2ValueReference = 803;
/// `wheel[23].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 23 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL23_HARMONIC3_AMPLITUDE: fmi2ValueReference = 804;
/// `wheel[23].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 23, in 1..=100
pub const WT_VR_WHEEL23_HARMONIC3_ORDER: fmi2ValueReference = 805;
/// `wheel[23].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 23, in [-1000, 1000]
pub const WT_VR_WHEEL23_HARMONIC3_PHASE: fmi2ValueReference = 806;
/// `wheel[23].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 23 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL23_HARMONIC4_AMPLITUDE: fmi2ValueReference = 807;
/// `wheel[23].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 23, in 1..=100
pub const WT_VR_WHEEL23_HARMONIC4_ORDER: fmi2ValueReference = 808;
/// `wheel[23].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 23, in [-1000, 1000]
pub const WT_VR_WHEEL23_HARMONIC4_PHASE: fmi2ValueReference = 809;
/// `wheel[23].flat[1].type` (parameter Integer): type of flat 1 of wheel 23: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[23].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL23_FLAT1_TYPE: fmi2ValueReference = 810;
/// `wheel[23].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 23, in (0, R/4)
pub const WT_VR_WHEEL23_FLAT1_DEPTH: fmi2ValueReference = 811;
/// `wheel[23].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 23, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL23_FLAT1_LENGTH: fmi2ValueReference = 812;
/// `wheel[23].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 23 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL23_FLAT1_POSITION: fmi2ValueReference = 813;
/// `wheel[23].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 23: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[23].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL23_FLAT1_SHAPE: fmi2ValueReference = 814;
/// `wheel[23].flat[2].type` (parameter Integer): type of flat 2 of wheel 23: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[23].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL23_FLAT2_TYPE: fmi2ValueReference = 815;
/// `wheel[23].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 23, in (0, R/4)
pub const WT_VR_WHEEL23_FLAT2_DEPTH: fmi2ValueReference = 816;
/// `wheel[23].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 23, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL23_FLAT2_LENGTH: fmi2ValueReference = 817;
/// `wheel[23].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 23 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL23_FLAT2_POSITION: fmi2ValueReference = 818;
/// `wheel[23].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 23: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[23].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL23_FLAT2_SHAPE: fmi2ValueReference = 819;
/// `wheel[23].flat[3].type` (parameter Integer): type of flat 3 of wheel 23: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[23].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL23_FLAT3_TYPE: fmi2ValueReference = 820;
/// `wheel[23].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 23, in (0, R/4)
pub const WT_VR_WHEEL23_FLAT3_DEPTH: fmi2ValueReference = 821;
/// `wheel[23].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 23, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL23_FLAT3_LENGTH: fmi2ValueReference = 822;
/// `wheel[23].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 23 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL23_FLAT3_POSITION: fmi2ValueReference = 823;
/// `wheel[23].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 23: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[23].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL23_FLAT3_SHAPE: fmi2ValueReference = 824;
/// `wheel[24].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 24 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL24_HARMONIC1_AMPLITUDE: fmi2ValueReference = 825;
/// `wheel[24].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 24, in 1..=100
pub const WT_VR_WHEEL24_HARMONIC1_ORDER: fmi2ValueReference = 826;
/// `wheel[24].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 24, in [-1000, 1000]
pub const WT_VR_WHEEL24_HARMONIC1_PHASE: fmi2ValueReference = 827;
/// `wheel[24].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 24 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL24_HARMONIC2_AMPLITUDE: fmi2ValueReference = 828;
/// `wheel[24].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 24, in 1..=100
pub const WT_VR_WHEEL24_HARMONIC2_ORDER: fmi2ValueReference = 829;
/// `wheel[24].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 24, in [-1000, 1000]
pub const WT_VR_WHEEL24_HARMONIC2_PHASE: fmi2ValueReference = 830;
/// `wheel[24].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 24 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL24_HARMONIC3_AMPLITUDE: fmi2ValueReference = 831;
/// `wheel[24].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 24, in 1..=100
pub const WT_VR_WHEEL24_HARMONIC3_ORDER: fmi2ValueReference = 832;
/// `wheel[24].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 24, in [-1000, 1000]
pub const WT_VR_WHEEL24_HARMONIC3_PHASE: fmi2ValueReference = 833;
/// `wheel[24].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 24 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL24_HARMONIC4_AMPLITUDE: fmi2ValueReference = 834;
/// `wheel[24].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 24, in 1..=100
pub const WT_VR_WHEEL24_HARMONIC4_ORDER: fmi2ValueReference = 835;
/// `wheel[24].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 24, in [-1000, 1000]
pub const WT_VR_WHEEL24_HARMONIC4_PHASE: fmi2ValueReference = 836;
/// `wheel[24].flat[1].type` (parameter Integer): type of flat 1 of wheel 24: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[24].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL24_FLAT1_TYPE: fmi2ValueReference = 837;
/// `wheel[24].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 24, in (0, R/4)
pub const WT_VR_WHEEL24_FLAT1_DEPTH: fmi2ValueReference = 838;
/// `wheel[24].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 24, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL24_FLAT1_LENGTH: fmi2ValueReference = 839;
/// `wheel[24].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 24 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL24_FLAT1_POSITION: fmi2ValueReference = 840;
/// `wheel[24].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 24: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[24].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL24_FLAT1_SHAPE: fmi2ValueReference = 841;
/// `wheel[24].flat[2].type` (parameter Integer): type of flat 2 of wheel 24: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[24].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL24_FLAT2_TYPE: fmi2ValueReference = 842;
/// `wheel[24].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 24, in (0, R/4)
pub const WT_VR_WHEEL24_FLAT2_DEPTH: fmi2ValueReference = 843;
/// `wheel[24].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 24, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL24_FLAT2_LENGTH: fmi2ValueReference = 844;
/// `wheel[24].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 24 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL24_FLAT2_POSITION: fmi2ValueReference = 845;
/// `wheel[24].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 24: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[24].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL24_FLAT2_SHAPE: fmi2ValueReference = 846;
/// `wheel[24].flat[3].type` (parameter Integer): type of flat 3 of wheel 24: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[24].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL24_FLAT3_TYPE: fmi2ValueReference = 847;
/// `wheel[24].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 24, in (0, R/4)
pub const WT_VR_WHEEL24_FLAT3_DEPTH: fmi2ValueReference = 848;
/// `wheel[24].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 24, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL24_FLAT3_LENGTH: fmi2ValueReference = 849;
/// `wheel[24].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 24 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL24_FLAT3_POSITION: fmi2ValueReference = 850;
/// `wheel[24].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 24: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[24].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL24_FLAT3_SHAPE: fmi2ValueReference = 851;
/// `wheel[25].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 25 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL25_HARMONIC1_AMPLITUDE: fmi2ValueReference = 852;
/// `wheel[25].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 25, in 1..=100
pub const WT_VR_WHEEL25_HARMONIC1_ORDER: fmi2ValueReference = 853;
/// `wheel[25].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 25, in [-1000, 1000]
pub const WT_VR_WHEEL25_HARMONIC1_PHASE: fmi2ValueReference = 854;
/// `wheel[25].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 25 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL25_HARMONIC2_AMPLITUDE: fmi2ValueReference = 855;
/// `wheel[25].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 25, in 1..=100
pub const WT_VR_WHEEL25_HARMONIC2_ORDER: fmi2ValueReference = 856;
/// `wheel[25].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 25, in [-1000, 1000]
pub const WT_VR_WHEEL25_HARMONIC2_PHASE: fmi2ValueReference = 857;
/// `wheel[25].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 25 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL25_HARMONIC3_AMPLITUDE: fmi2ValueReference = 858;
/// `wheel[25].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 25, in 1..=100
pub const WT_VR_WHEEL25_HARMONIC3_ORDER: fmi2ValueReference = 859;
/// `wheel[25].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 25, in [-1000, 1000]
pub const WT_VR_WHEEL25_HARMONIC3_PHASE: fmi2ValueReference = 860;
/// `wheel[25].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 25 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL25_HARMONIC4_AMPLITUDE: fmi2ValueReference = 861;
/// `wheel[25].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 25, in 1..=100
pub const WT_VR_WHEEL25_HARMONIC4_ORDER: fmi2ValueReference = 862;
/// `wheel[25].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 25, in [-1000, 1000]
pub const WT_VR_WHEEL25_HARMONIC4_PHASE: fmi2ValueReference = 863;
/// `wheel[25].flat[1].type` (parameter Integer): type of flat 1 of wheel 25: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[25].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL25_FLAT1_TYPE: fmi2ValueReference = 864;
/// `wheel[25].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 25, in (0, R/4)
pub const WT_VR_WHEEL25_FLAT1_DEPTH: fmi2ValueReference = 865;
/// `wheel[25].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 25, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL25_FLAT1_LENGTH: fmi2ValueReference = 866;
/// `wheel[25].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 25 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL25_FLAT1_POSITION: fmi2ValueReference = 867;
/// `wheel[25].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 25: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[25].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL25_FLAT1_SHAPE: fmi2ValueReference = 868;
/// `wheel[25].flat[2].type` (parameter Integer): type of flat 2 of wheel 25: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[25].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL25_FLAT2_TYPE: fmi2ValueReference = 869;
/// `wheel[25].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 25, in (0, R/4)
pub const WT_VR_WHEEL25_FLAT2_DEPTH: fmi2ValueReference = 870;
/// `wheel[25].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 25, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL25_FLAT2_LENGTH: fmi2ValueReference = 871;
/// `wheel[25].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 25 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL25_FLAT2_POSITION: fmi2ValueReference = 872;
/// `wheel[25].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 25: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[25].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL25_FLAT2_SHAPE: fmi2ValueReference = 873;
/// `wheel[25].flat[3].type` (parameter Integer): type of flat 3 of wheel 25: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[25].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL25_FLAT3_TYPE: fmi2ValueReference = 874;
/// `wheel[25].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 25, in (0, R/4)
pub const WT_VR_WHEEL25_FLAT3_DEPTH: fmi2ValueReference = 875;
/// `wheel[25].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 25, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL25_FLAT3_LENGTH: fmi2ValueReference = 876;
/// `wheel[25].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 25 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL25_FLAT3_POSITION: fmi2ValueReference = 877;
/// `wheel[25].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 25: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[25].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL25_FLAT3_SHAPE: fmi2ValueReference = 878;
/// `wheel[26].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 26 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL26_HARMONIC1_AMPLITUDE: fmi2ValueReference = 879;
/// `wheel[26].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 26, in 1..=100
pub const WT_VR_WHEEL26_HARMONIC1_ORDER: fmi2ValueReference = 880;
/// `wheel[26].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 26, in [-1000, 1000]
pub const WT_VR_WHEEL26_HARMONIC1_PHASE: fmi2ValueReference = 881;
/// `wheel[26].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 26 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL26_HARMONIC2_AMPLITUDE: fmi2ValueReference = 882;
/// `wheel[26].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 26, in 1..=100
pub const WT_VR_WHEEL26_HARMONIC2_ORDER: fmi2ValueReference = 883;
/// `wheel[26].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 26, in [-1000, 1000]
pub const WT_VR_WHEEL26_HARMONIC2_PHASE: fmi2ValueReference = 884;
/// `wheel[26].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 26 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL26_HARMONIC3_AMPLITUDE: fmi2ValueReference = 885;
/// `wheel[26].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 26, in 1..=100
pub const WT_VR_WHEEL26_HARMONIC3_ORDER: fmi2ValueReference = 886;
/// `wheel[26].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 26, in [-1000, 1000]
pub const WT_VR_WHEEL26_HARMONIC3_PHASE: fmi2ValueReference = 887;
/// `wheel[26].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 26 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL26_HARMONIC4_AMPLITUDE: fmi2ValueReference = 888;
/// `wheel[26].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 26, in 1..=100
pub const WT_VR_WHEEL26_HARMONIC4_ORDER: fmi2ValueReference = 889;
/// `wheel[26].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 26, in [-1000, 1000]
pub const WT_VR_WHEEL26_HARMONIC4_PHASE: fmi2ValueReference = 890;
/// `wheel[26].flat[1].type` (parameter Integer): type of flat 1 of wheel 26: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[26].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL26_FLAT1_TYPE: fmi2ValueReference = 891;
/// `wheel[26].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 26, in (0, R/4)
pub const WT_VR_WHEEL26_FLAT1_DEPTH: fmi2ValueReference = 892;
/// `wheel[26].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 26, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL26_FLAT1_LENGTH: fmi2ValueReference = 893;
/// `wheel[26].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 26 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL26_FLAT1_POSITION: fmi2ValueReference = 894;
/// `wheel[26].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 26: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[26].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL26_FLAT1_SHAPE: fmi2ValueReference = 895;
/// `wheel[26].flat[2].type` (parameter Integer): type of flat 2 of wheel 26: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[26].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL26_FLAT2_TYPE: fmi2ValueReference = 896;
/// `wheel[26].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 26, in (0, R/4)
pub const WT_VR_WHEEL26_FLAT2_DEPTH: fmi2ValueReference = 897;
/// `wheel[26].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 26, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL26_FLAT2_LENGTH: fmi2ValueReference = 898;
/// `wheel[26].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 26 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL26_FLAT2_POSITION: fmi2ValueReference = 899;
/// `wheel[26].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 26: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[26].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL26_FLAT2_SHAPE: fmi2ValueReference = 900;
/// `wheel[26].flat[3].type` (parameter Integer): type of flat 3 of wheel 26: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[26].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL26_FLAT3_TYPE: fmi2ValueReference = 901;
/// `wheel[26].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 26, in (0, R/4)
pub const WT_VR_WHEEL26_FLAT3_DEPTH: fmi2ValueReference = 902;
/// `wheel[26].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 26, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL26_FLAT3_LENGTH: fmi2ValueReference = 903;
/// `wheel[26].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 26 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL26_FLAT3_POSITION: fmi2ValueReference = 904;
/// `wheel[26].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 26: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[26].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL26_FLAT3_SHAPE: fmi2ValueReference = 905;
/// `wheel[27].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 27 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL27_HARMONIC1_AMPLITUDE: fmi2ValueReference = 906;
/// `wheel[27].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 27, in 1..=100
pub const WT_VR_WHEEL27_HARMONIC1_ORDER: fmi2ValueReference = 907;
/// `wheel[27].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 27, in [-1000, 1000]
pub const WT_VR_WHEEL27_HARMONIC1_PHASE: fmi2ValueReference = 908;
/// `wheel[27].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 27 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL27_HARMONIC2_AMPLITUDE: fmi2ValueReference = 909;
/// `wheel[27].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 27, in 1..=100
pub const WT_VR_WHEEL27_HARMONIC2_ORDER: fmi2ValueReference = 910;
/// `wheel[27].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 27, in [-1000, 1000]
pub const WT_VR_WHEEL27_HARMONIC2_PHASE: fmi2ValueReference = 911;
/// `wheel[27].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 27 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL27_HARMONIC3_AMPLITUDE: fmi2ValueReference = 912;
/// `wheel[27].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 27, in 1..=100
pub const WT_VR_WHEEL27_HARMONIC3_ORDER: fmi2ValueReference = 913;
/// `wheel[27].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 27, in [-1000, 1000]
pub const WT_VR_WHEEL27_HARMONIC3_PHASE: fmi2ValueReference = 914;
/// `wheel[27].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 27 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL27_HARMONIC4_AMPLITUDE: fmi2ValueReference = 915;
/// `wheel[27].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 27, in 1..=100
pub const WT_VR_WHEEL27_HARMONIC4_ORDER: fmi2ValueReference = 916;
/// `wheel[27].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 27, in [-1000, 1000]
pub const WT_VR_WHEEL27_HARMONIC4_PHASE: fmi2ValueReference = 917;
/// `wheel[27].flat[1].type` (parameter Integer): type of flat 1 of wheel 27: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[27].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL27_FLAT1_TYPE: fmi2ValueReference = 918;
/// `wheel[27].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 27, in (0, R/4)
pub const WT_VR_WHEEL27_FLAT1_DEPTH: fmi2ValueReference = 919;
/// `wheel[27].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 27, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL27_FLAT1_LENGTH: fmi2ValueReference = 920;
/// `wheel[27].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 27 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL27_FLAT1_POSITION: fmi2ValueReference = 921;
/// `wheel[27].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 27: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[27].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL27_FLAT1_SHAPE: fmi2ValueReference = 922;
/// `wheel[27].flat[2].type` (parameter Integer): type of flat 2 of wheel 27: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[27].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL27_FLAT2_TYPE: fmi2ValueReference = 923;
/// `wheel[27].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 27, in (0, R/4)
pub const WT_VR_WHEEL27_FLAT2_DEPTH: fmi2ValueReference = 924;
/// `wheel[27].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 27, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL27_FLAT2_LENGTH: fmi2ValueReference = 925;
/// `wheel[27].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 27 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL27_FLAT2_POSITION: fmi2ValueReference = 926;
/// `wheel[27].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 27: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[27].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL27_FLAT2_SHAPE: fmi2ValueReference = 927;
/// `wheel[27].flat[3].type` (parameter Integer): type of flat 3 of wheel 27: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[27].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL27_FLAT3_TYPE: fmi2ValueReference = 928;
/// `wheel[27].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 27, in (0, R/4)
pub const WT_VR_WHEEL27_FLAT3_DEPTH: fmi2ValueReference = 929;
/// `wheel[27].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 27, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL27_FLAT3_LENGTH: fmi2ValueReference = 930;
/// `wheel[27].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 27 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL27_FLAT3_POSITION: fmi2ValueReference = 931;
/// `wheel[27].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 27: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[27].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL27_FLAT3_SHAPE: fmi2ValueReference = 932;
/// `wheel[28].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 28 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL28_HARMONIC1_AMPLITUDE: fmi2ValueReference = 933;
/// `wheel[28].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 28, in 1..=100
pub const WT_VR_WHEEL28_HARMONIC1_ORDER: fmi2ValueReference = 934;
/// `wheel[28].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 28, in [-1000, 1000]
pub const WT_VR_WHEEL28_HARMONIC1_PHASE: fmi2ValueReference = 935;
/// `wheel[28].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 28 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL28_HARMONIC2_AMPLITUDE: fmi2ValueReference = 936;
/// `wheel[28].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 28, in 1..=100
pub const WT_VR_WHEEL28_HARMONIC2_ORDER: fmi2ValueReference = 937;
/// `wheel[28].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 28, in [-1000, 1000]
pub const WT_VR_WHEEL28_HARMONIC2_PHASE: fmi2ValueReference = 938;
/// `wheel[28].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 28 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL28_HARMONIC3_AMPLITUDE: fmi2ValueReference = 939;
/// `wheel[28].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 28, in 1..=100
pub const WT_VR_WHEEL28_HARMONIC3_ORDER: fmi2ValueReference = 940;
/// `wheel[28].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 28, in [-1000, 1000]
pub const WT_VR_WHEEL28_HARMONIC3_PHASE: fmi2ValueReference = 941;
/// `wheel[28].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 28 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL28_HARMONIC4_AMPLITUDE: fmi2ValueReference = 942;
/// `wheel[28].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 28, in 1..=100
pub const WT_VR_WHEEL28_HARMONIC4_ORDER: fmi2ValueReference = 943;
/// `wheel[28].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 28, in [-1000, 1000]
pub const WT_VR_WHEEL28_HARMONIC4_PHASE: fmi2ValueReference = 944;
/// `wheel[28].flat[1].type` (parameter Integer): type of flat 1 of wheel 28: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[28].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL28_FLAT1_TYPE: fmi2ValueReference = 945;
/// `wheel[28].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 28, in (0, R/4)
pub const WT_VR_WHEEL28_FLAT1_DEPTH: fmi2ValueReference = 946;
/// `wheel[28].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 28, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL28_FLAT1_LENGTH: fmi2ValueReference = 947;
/// `wheel[28].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 28 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL28_FLAT1_POSITION: fmi2ValueReference = 948;
/// `wheel[28].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 28: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[28].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL28_FLAT1_SHAPE: fmi2ValueReference = 949;
/// `wheel[28].flat[2].type` (parameter Integer): type of flat 2 of wheel 28: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[28].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL28_FLAT2_TYPE: fmi2ValueReference = 950;
/// `wheel[28].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 28, in (0, R/4)
pub const WT_VR_WHEEL28_FLAT2_DEPTH: fmi2ValueReference = 951;
/// `wheel[28].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 28, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL28_FLAT2_LENGTH: fmi2ValueReference = 952;
/// `wheel[28].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 28 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL28_FLAT2_POSITION: fmi2ValueReference = 953;
/// `wheel[28].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 28: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[28].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL28_FLAT2_SHAPE: fmi2ValueReference = 954;
/// `wheel[28].flat[3].type` (parameter Integer): type of flat 3 of wheel 28: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[28].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL28_FLAT3_TYPE: fmi2ValueReference = 955;
/// `wheel[28].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 28, in (0, R/4)
pub const WT_VR_WHEEL28_FLAT3_DEPTH: fmi2ValueReference = 956;
/// `wheel[28].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 28, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL28_FLAT3_LENGTH: fmi2ValueReference = 957;
/// `wheel[28].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 28 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL28_FLAT3_POSITION: fmi2ValueReference = 958;
/// `wheel[28].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 28: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[28].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL28_FLAT3_SHAPE: fmi2ValueReference = 959;
/// `wheel[29].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 29 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL29_HARMONIC1_AMPLITUDE: fmi2ValueReference = 960;
/// `wheel[29].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 29, in 1..=100
pub const WT_VR_WHEEL29_HARMONIC1_ORDER: fmi2ValueReference = 961;
/// `wheel[29].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 29, in [-1000, 1000]
pub const WT_VR_WHEEL29_HARMONIC1_PHASE: fmi2ValueReference = 962;
/// `wheel[29].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 29 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL29_HARMONIC2_AMPLITUDE: fmi2ValueReference = 963;
/// `wheel[29].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 29, in 1..=100
pub const WT_VR_WHEEL29_HARMONIC2_ORDER: fmi2ValueReference = 964;
/// `wheel[29].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 29, in [-1000, 1000]
pub const WT_VR_WHEEL29_HARMONIC2_PHASE: fmi2ValueReference = 965;
/// `wheel[29].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 29 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL29_HARMONIC3_AMPLITUDE: fmi2ValueReference = 966;
/// `wheel[29].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 29, in 1..=100
pub const WT_VR_WHEEL29_HARMONIC3_ORDER: fmi2ValueReference = 967;
/// `wheel[29].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 29, in [-1000, 1000]
pub const WT_VR_WHEEL29_HARMONIC3_PHASE: fmi2ValueReference = 968;
/// `wheel[29].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 29 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL29_HARMONIC4_AMPLITUDE: fmi2ValueReference = 969;
/// `wheel[29].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 29, in 1..=100
pub const WT_VR_WHEEL29_HARMONIC4_ORDER: fmi2ValueReference = 970;
/// `wheel[29].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 29, in [-1000, 1000]
pub const WT_VR_WHEEL29_HARMONIC4_PHASE: fmi2ValueReference = 971;
/// `wheel[29].flat[1].type` (parameter Integer): type of flat 1 of wheel 29: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[29].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL29_FLAT1_TYPE: fmi2ValueReference = 972;
/// `wheel[29].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 29, in (0, R/4)
pub const WT_VR_WHEEL29_FLAT1_DEPTH: fmi2ValueReference = 973;
/// `wheel[29].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 29, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL29_FLAT1_LENGTH: fmi2ValueReference = 974;
/// `wheel[29].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 29 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL29_FLAT1_POSITION: fmi2ValueReference = 975;
/// `wheel[29].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 29: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[29].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL29_FLAT1_SHAPE: fmi2ValueReference = 976;
/// `wheel[29].flat[2].type` (parameter Integer): type of flat 2 of wheel 29: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[29].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL29_FLAT2_TYPE: fmi2ValueReference = 977;
/// `wheel[29].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 29, in (0, R/4)
pub const WT_VR_WHEEL29_FLAT2_DEPTH: fmi2ValueReference = 978;
/// `wheel[29].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 29, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL29_FLAT2_LENGTH: fmi2ValueReference = 979;
/// `wheel[29].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 29 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL29_FLAT2_POSITION: fmi2ValueReference = 980;
/// `wheel[29].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 29: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[29].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL29_FLAT2_SHAPE: fmi2ValueReference = 981;
/// `wheel[29].flat[3].type` (parameter Integer): type of flat 3 of wheel 29: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[29].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL29_FLAT3_TYPE: fmi2ValueReference = 982;
/// `wheel[29].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 29, in (0, R/4)
pub const WT_VR_WHEEL29_FLAT3_DEPTH: fmi2ValueReference = 983;
/// `wheel[29].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 29, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL29_FLAT3_LENGTH: fmi2ValueReference = 984;
/// `wheel[29].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 29 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL29_FLAT3_POSITION: fmi2ValueReference = 985;
/// `wheel[29].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 29: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[29].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL29_FLAT3_SHAPE: fmi2ValueReference = 986;
/// `wheel[30].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 30 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL30_HARMONIC1_AMPLITUDE: fmi2ValueReference = 987;
/// `wheel[30].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 30, in 1..=100
pub const WT_VR_WHEEL30_HARMONIC1_ORDER: fmi2ValueReference = 988;
/// `wheel[30].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 30, in [-1000, 1000]
pub const WT_VR_WHEEL30_HARMONIC1_PHASE: fmi2ValueReference = 989;
/// `wheel[30].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 30 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL30_HARMONIC2_AMPLITUDE: fmi2ValueReference = 990;
/// `wheel[30].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 30, in 1..=100
pub const WT_VR_WHEEL30_HARMONIC2_ORDER: fmi2ValueReference = 991;
/// `wheel[30].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 30, in [-1000, 1000]
pub const WT_VR_WHEEL30_HARMONIC2_PHASE: fmi2ValueReference = 992;
/// `wheel[30].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 30 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL30_HARMONIC3_AMPLITUDE: fmi2ValueReference = 993;
/// `wheel[30].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 30, in 1..=100
pub const WT_VR_WHEEL30_HARMONIC3_ORDER: fmi2ValueReference = 994;
/// `wheel[30].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 30, in [-1000, 1000]
pub const WT_VR_WHEEL30_HARMONIC3_PHASE: fmi2ValueReference = 995;
/// `wheel[30].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 30 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL30_HARMONIC4_AMPLITUDE: fmi2ValueReference = 996;
/// `wheel[30].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 30, in 1..=100
pub const WT_VR_WHEEL30_HARMONIC4_ORDER: fmi2ValueReference = 997;
/// `wheel[30].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 30, in [-1000, 1000]
pub const WT_VR_WHEEL30_HARMONIC4_PHASE: fmi2ValueReference = 998;
/// `wheel[30].flat[1].type` (parameter Integer): type of flat 1 of wheel 30: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[30].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL30_FLAT1_TYPE: fmi2ValueReference = 999;
/// `wheel[30].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 30, in (0, R/4)
pub const WT_VR_WHEEL30_FLAT1_DEPTH: fmi2ValueReference = 1000;
/// `wheel[30].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 30, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL30_FLAT1_LENGTH: fmi2ValueReference = 1001;
/// `wheel[30].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 30 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL30_FLAT1_POSITION: fmi2ValueReference = 1002;
/// `wheel[30].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 30: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[30].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL30_FLAT1_SHAPE: fmi2ValueReference = 1003;
/// `wheel[30].flat[2].type` (parameter Integer): type of flat 2 of wheel 30: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[30].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL30_FLAT2_TYPE: fmi2ValueReference = 1004;
/// `wheel[30].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 30, in (0, R/4)
pub const WT_VR_WHEEL30_FLAT2_DEPTH: fmi2ValueReference = 1005;
/// `wheel[30].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 30, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL30_FLAT2_LENGTH: fmi2ValueReference = 1006;
/// `wheel[30].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 30 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL30_FLAT2_POSITION: fmi2ValueReference = 1007;
/// `wheel[30].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 30: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[30].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL30_FLAT2_SHAPE: fmi2ValueReference = 1008;
/// `wheel[30].flat[3].type` (parameter Integer): type of flat 3 of wheel 30: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[30].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL30_FLAT3_TYPE: fmi2ValueReference = 1009;
/// `wheel[30].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 30, in (0, R/4)
pub const WT_VR_WHEEL30_FLAT3_DEPTH: fmi2ValueReference = 1010;
/// `wheel[30].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 30, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL30_FLAT3_LENGTH: fmi2ValueReference = 1011;
/// `wheel[30].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 30 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL30_FLAT3_POSITION: fmi2ValueReference = 1012;
/// `wheel[30].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 30: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[30].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL30_FLAT3_SHAPE: fmi2ValueReference = 1013;
/// `wheel[31].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 31 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL31_HARMONIC1_AMPLITUDE: fmi2ValueReference = 1014;
/// `wheel[31].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 31, in 1..=100
pub const WT_VR_WHEEL31_HARMONIC1_ORDER: fmi2ValueReference = 1015;
/// `wheel[31].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 31, in [-1000, 1000]
pub const WT_VR_WHEEL31_HARMONIC1_PHASE: fmi2ValueReference = 1016;
/// `wheel[31].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 31 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL31_HARMONIC2_AMPLITUDE: fmi2ValueReference = 1017;
/// `wheel[31].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 31, in 1..=100
pub const WT_VR_WHEEL31_HARMONIC2_ORDER: fmi2ValueReference = 1018;
/// `wheel[31].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 31, in [-1000, 1000]
pub const WT_VR_WHEEL31_HARMONIC2_PHASE: fmi2ValueReference = 1019;
/// `wheel[31].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 31 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL31_HARMONIC3_AMPLITUDE: fmi2ValueReference = 1020;
/// `wheel[31].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 31, in 1..=100
pub const WT_VR_WHEEL31_HARMONIC3_ORDER: fmi2ValueReference = 1021;
/// `wheel[31].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 31, in [-1000, 1000]
pub const WT_VR_WHEEL31_HARMONIC3_PHASE: fmi2ValueReference = 1022;
/// `wheel[31].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 31 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL31_HARMONIC4_AMPLITUDE: fmi2ValueReference = 1023;
/// `wheel[31].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 31, in 1..=100
pub const WT_VR_WHEEL31_HARMONIC4_ORDER: fmi2ValueReference = 1024;
/// `wheel[31].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 31, in [-1000, 1000]
pub const WT_VR_WHEEL31_HARMONIC4_PHASE: fmi2ValueReference = 1025;
/// `wheel[31].flat[1].type` (parameter Integer): type of flat 1 of wheel 31: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[31].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL31_FLAT1_TYPE: fmi2ValueReference = 1026;
/// `wheel[31].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 31, in (0, R/4)
pub const WT_VR_WHEEL31_FLAT1_DEPTH: fmi2ValueReference = 1027;
/// `wheel[31].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 31, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL31_FLAT1_LENGTH: fmi2ValueReference = 1028;
/// `wheel[31].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 31 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL31_FLAT1_POSITION: fmi2ValueReference = 1029;
/// `wheel[31].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 31: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[31].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL31_FLAT1_SHAPE: fmi2ValueReference = 1030;
/// `wheel[31].flat[2].type` (parameter Integer): type of flat 2 of wheel 31: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[31].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL31_FLAT2_TYPE: fmi2ValueReference = 1031;
/// `wheel[31].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 31, in (0, R/4)
pub const WT_VR_WHEEL31_FLAT2_DEPTH: fmi2ValueReference = 1032;
/// `wheel[31].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 31, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL31_FLAT2_LENGTH: fmi2ValueReference = 1033;
/// `wheel[31].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 31 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL31_FLAT2_POSITION: fmi2ValueReference = 1034;
/// `wheel[31].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 31: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[31].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL31_FLAT2_SHAPE: fmi2ValueReference = 1035;
/// `wheel[31].flat[3].type` (parameter Integer): type of flat 3 of wheel 31: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[31].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL31_FLAT3_TYPE: fmi2ValueReference = 1036;
/// `wheel[31].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 31, in (0, R/4)
pub const WT_VR_WHEEL31_FLAT3_DEPTH: fmi2ValueReference = 1037;
/// `wheel[31].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 31, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL31_FLAT3_LENGTH: fmi2ValueReference = 1038;
/// `wheel[31].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 31 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL31_FLAT3_POSITION: fmi2ValueReference = 1039;
/// `wheel[31].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 31: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[31].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL31_FLAT3_SHAPE: fmi2ValueReference = 1040;
/// `wheel[32].harmonic[1].amplitude` (parameter Real, m): half amplitude A of harmonic 1 of wheel 32 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL32_HARMONIC1_AMPLITUDE: fmi2ValueReference = 1041;
/// `wheel[32].harmonic[1].order` (parameter Integer): order f (waves per revolution) of harmonic 1 of wheel 32, in 1..=100
pub const WT_VR_WHEEL32_HARMONIC1_ORDER: fmi2ValueReference = 1042;
/// `wheel[32].harmonic[1].phase` (parameter Real, rad): phase chi of harmonic 1 of wheel 32, in [-1000, 1000]
pub const WT_VR_WHEEL32_HARMONIC1_PHASE: fmi2ValueReference = 1043;
/// `wheel[32].harmonic[2].amplitude` (parameter Real, m): half amplitude A of harmonic 2 of wheel 32 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL32_HARMONIC2_AMPLITUDE: fmi2ValueReference = 1044;
/// `wheel[32].harmonic[2].order` (parameter Integer): order f (waves per revolution) of harmonic 2 of wheel 32, in 1..=100
pub const WT_VR_WHEEL32_HARMONIC2_ORDER: fmi2ValueReference = 1045;
/// `wheel[32].harmonic[2].phase` (parameter Real, rad): phase chi of harmonic 2 of wheel 32, in [-1000, 1000]
pub const WT_VR_WHEEL32_HARMONIC2_PHASE: fmi2ValueReference = 1046;
/// `wheel[32].harmonic[3].amplitude` (parameter Real, m): half amplitude A of harmonic 3 of wheel 32 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL32_HARMONIC3_AMPLITUDE: fmi2ValueReference = 1047;
/// `wheel[32].harmonic[3].order` (parameter Integer): order f (waves per revolution) of harmonic 3 of wheel 32, in 1..=100
pub const WT_VR_WHEEL32_HARMONIC3_ORDER: fmi2ValueReference = 1048;
/// `wheel[32].harmonic[3].phase` (parameter Real, rad): phase chi of harmonic 3 of wheel 32, in [-1000, 1000]
pub const WT_VR_WHEEL32_HARMONIC3_PHASE: fmi2ValueReference = 1049;
/// `wheel[32].harmonic[4].amplitude` (parameter Real, m): half amplitude A of harmonic 4 of wheel 32 (radius deficit A·sin(f·psi + chi)), |A| < 0.1·R; 0 = unused
pub const WT_VR_WHEEL32_HARMONIC4_AMPLITUDE: fmi2ValueReference = 1050;
/// `wheel[32].harmonic[4].order` (parameter Integer): order f (waves per revolution) of harmonic 4 of wheel 32, in 1..=100
pub const WT_VR_WHEEL32_HARMONIC4_ORDER: fmi2ValueReference = 1051;
/// `wheel[32].harmonic[4].phase` (parameter Real, rad): phase chi of harmonic 4 of wheel 32, in [-1000, 1000]
pub const WT_VR_WHEEL32_HARMONIC4_PHASE: fmi2ValueReference = 1052;
/// `wheel[32].flat[1].type` (parameter Integer): type of flat 1 of wheel 32: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[32].flat[1].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL32_FLAT1_TYPE: fmi2ValueReference = 1053;
/// `wheel[32].flat[1].depth` (parameter Real, m): depth d of flat 1 of wheel 32, in (0, R/4)
pub const WT_VR_WHEEL32_FLAT1_DEPTH: fmi2ValueReference = 1054;
/// `wheel[32].flat[1].length` (parameter Real, m): length l_F of flat 1 of wheel 32, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL32_FLAT1_LENGTH: fmi2ValueReference = 1055;
/// `wheel[32].flat[1].position` (parameter Real, rad): centre angle chi_F of flat 1 of wheel 32 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL32_FLAT1_POSITION: fmi2ValueReference = 1056;
/// `wheel[32].flat[1].shape` (parameter Integer): profile of flat 1 of wheel 32: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[32].flat[1].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL32_FLAT1_SHAPE: fmi2ValueReference = 1057;
/// `wheel[32].flat[2].type` (parameter Integer): type of flat 2 of wheel 32: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[32].flat[2].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL32_FLAT2_TYPE: fmi2ValueReference = 1058;
/// `wheel[32].flat[2].depth` (parameter Real, m): depth d of flat 2 of wheel 32, in (0, R/4)
pub const WT_VR_WHEEL32_FLAT2_DEPTH: fmi2ValueReference = 1059;
/// `wheel[32].flat[2].length` (parameter Real, m): length l_F of flat 2 of wheel 32, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL32_FLAT2_LENGTH: fmi2ValueReference = 1060;
/// `wheel[32].flat[2].position` (parameter Real, rad): centre angle chi_F of flat 2 of wheel 32 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL32_FLAT2_POSITION: fmi2ValueReference = 1061;
/// `wheel[32].flat[2].shape` (parameter Integer): profile of flat 2 of wheel 32: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[32].flat[2].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL32_FLAT2_SHAPE: fmi2ValueReference = 1062;
/// `wheel[32].flat[3].type` (parameter Integer): type of flat 3 of wheel 32: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the same value as the Integer wheel[32].flat[3].type_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL32_FLAT3_TYPE: fmi2ValueReference = 1063;
/// `wheel[32].flat[3].depth` (parameter Real, m): depth d of flat 3 of wheel 32, in (0, R/4)
pub const WT_VR_WHEEL32_FLAT3_DEPTH: fmi2ValueReference = 1064;
/// `wheel[32].flat[3].length` (parameter Real, m): length l_F of flat 3 of wheel 32, in (0, 2·pi·R); 0 = from the depth by the paper's eqs. 17-19 (NFF sqrt(8Rd - 4d^2), CRF 4·sqrt(Rd), PRF their mean)
pub const WT_VR_WHEEL32_FLAT3_LENGTH: fmi2ValueReference = 1065;
/// `wheel[32].flat[3].position` (parameter Real, rad): centre angle chi_F of flat 3 of wheel 32 on the tread, in [-1000, 1000]
pub const WT_VR_WHEEL32_FLAT3_POSITION: fmi2ValueReference = 1066;
/// `wheel[32].flat[3].shape` (parameter Integer): profile of flat 3 of wheel 32: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the same value as the Integer wheel[32].flat[3].shape_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_WHEEL32_FLAT3_SHAPE: fmi2ValueReference = 1067;
/// `solver.step` (parameter Real, s): internal step h of solver.method, in [1e-7, 1e-3] and within the method's stability bound (checked at initialization); a communication step H runs ceil(H/h) equal substeps, at most 1e7 (a longer step is refused) (exact linear: whole steps h, then exponential RK4 for a remainder)
pub const WT_VR_SOLVER_STEP: fmi2ValueReference = 1068;
/// `solver.tolerance` (parameter Real, 1): largest accepted estimate of one step's contact force error relative to the static wheel load, in [1e-8, 1]; a step above it is split in halves down to solver.step/64 (not used by the exact linear method)
pub const WT_VR_SOLVER_TOLERANCE: fmi2ValueReference = 1069;
/// `solver.method` (parameter Integer): time integrator: 0 classical RK4 (the paper's method, the reference; h·omega_n <= 2.5 for the highest rail mode), 1 exponential RK4 (ETDRK4: the rail modes integrated exactly), 2 exact linear (the moving force on the finite track only: the whole track propagated exactly per step), 3 auto (the default: 2 for the moving force on the finite track, else 1; fmi2ExitInitializationMode logs the one that runs); the same value as the Integer solver.method_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_SOLVER_METHOD: fmi2ValueReference = 1070;
/// `observation_point` (parameter Real, m): observation point x_obs inside the rail (0, L) for rail.observed_displacement; the pad force and sleeper displacement are taken at the nearest sleeper
pub const WT_VR_OBSERVATION_POINT: fmi2ValueReference = 1071;
/// `sensors.count` (parameter Integer): number of active wayside sensors, in 0..=16: sensor[1] to sensor[sensors.count] report, the other slots output 0
pub const WT_VR_SENSORS_COUNT: fmi2ValueReference = 1072;
/// `sensor[1].position` (parameter Real, m): position of wayside sensor 1 along the track, in [-1e7, 1e7] (used when sensors.count >= 1); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR1_POSITION: fmi2ValueReference = 1073;
/// `sensor[2].position` (parameter Real, m): position of wayside sensor 2 along the track, in [-1e7, 1e7] (used when sensors.count >= 2); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR2_POSITION: fmi2ValueReference = 1074;
/// `sensor[3].position` (parameter Real, m): position of wayside sensor 3 along the track, in [-1e7, 1e7] (used when sensors.count >= 3); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR3_POSITION: fmi2ValueReference = 1075;
/// `sensor[4].position` (parameter Real, m): position of wayside sensor 4 along the track, in [-1e7, 1e7] (used when sensors.count >= 4); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR4_POSITION: fmi2ValueReference = 1076;
/// `sensor[5].position` (parameter Real, m): position of wayside sensor 5 along the track, in [-1e7, 1e7] (used when sensors.count >= 5); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR5_POSITION: fmi2ValueReference = 1077;
/// `sensor[6].position` (parameter Real, m): position of wayside sensor 6 along the track, in [-1e7, 1e7] (used when sensors.count >= 6); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR6_POSITION: fmi2ValueReference = 1078;
/// `sensor[7].position` (parameter Real, m): position of wayside sensor 7 along the track, in [-1e7, 1e7] (used when sensors.count >= 7); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR7_POSITION: fmi2ValueReference = 1079;
/// `sensor[8].position` (parameter Real, m): position of wayside sensor 8 along the track, in [-1e7, 1e7] (used when sensors.count >= 8); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR8_POSITION: fmi2ValueReference = 1080;
/// `sensor[9].position` (parameter Real, m): position of wayside sensor 9 along the track, in [-1e7, 1e7] (used when sensors.count >= 9); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR9_POSITION: fmi2ValueReference = 1081;
/// `sensor[10].position` (parameter Real, m): position of wayside sensor 10 along the track, in [-1e7, 1e7] (used when sensors.count >= 10); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR10_POSITION: fmi2ValueReference = 1082;
/// `sensor[11].position` (parameter Real, m): position of wayside sensor 11 along the track, in [-1e7, 1e7] (used when sensors.count >= 11); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR11_POSITION: fmi2ValueReference = 1083;
/// `sensor[12].position` (parameter Real, m): position of wayside sensor 12 along the track, in [-1e7, 1e7] (used when sensors.count >= 12); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR12_POSITION: fmi2ValueReference = 1084;
/// `sensor[13].position` (parameter Real, m): position of wayside sensor 13 along the track, in [-1e7, 1e7] (used when sensors.count >= 13); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR13_POSITION: fmi2ValueReference = 1085;
/// `sensor[14].position` (parameter Real, m): position of wayside sensor 14 along the track, in [-1e7, 1e7] (used when sensors.count >= 14); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR14_POSITION: fmi2ValueReference = 1086;
/// `sensor[15].position` (parameter Real, m): position of wayside sensor 15 along the track, in [-1e7, 1e7] (used when sensors.count >= 15); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR15_POSITION: fmi2ValueReference = 1087;
/// `sensor[16].position` (parameter Real, m): position of wayside sensor 16 along the track, in [-1e7, 1e7] (used when sensors.count >= 16); where the modelled track does not cover it (finite track: outside the rail (0, L); moving track: outside its sensor passage or in that passage's first two sleeper spacings, model.md 2.1, or where there are no passages outside the windows less their absorbing end zones) it reports 0 and covered = false
pub const WT_VR_SENSOR16_POSITION: fmi2ValueReference = 1088;
/// `wheel[1].profile_file` (parameter String): measured profile of wheel 1 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL1_PROFILE_FILE: fmi2ValueReference = 1089;
/// `wheel[2].profile_file` (parameter String): measured profile of wheel 2 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL2_PROFILE_FILE: fmi2ValueReference = 1090;
/// `wheel[3].profile_file` (parameter String): measured profile of wheel 3 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL3_PROFILE_FILE: fmi2ValueReference = 1091;
/// `wheel[4].profile_file` (parameter String): measured profile of wheel 4 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL4_PROFILE_FILE: fmi2ValueReference = 1092;
/// `wheel[5].profile_file` (parameter String): measured profile of wheel 5 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL5_PROFILE_FILE: fmi2ValueReference = 1093;
/// `wheel[6].profile_file` (parameter String): measured profile of wheel 6 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL6_PROFILE_FILE: fmi2ValueReference = 1094;
/// `wheel[7].profile_file` (parameter String): measured profile of wheel 7 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL7_PROFILE_FILE: fmi2ValueReference = 1095;
/// `wheel[8].profile_file` (parameter String): measured profile of wheel 8 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL8_PROFILE_FILE: fmi2ValueReference = 1096;
/// `wheel[9].profile_file` (parameter String): measured profile of wheel 9 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL9_PROFILE_FILE: fmi2ValueReference = 1097;
/// `wheel[10].profile_file` (parameter String): measured profile of wheel 10 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL10_PROFILE_FILE: fmi2ValueReference = 1098;
/// `wheel[11].profile_file` (parameter String): measured profile of wheel 11 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL11_PROFILE_FILE: fmi2ValueReference = 1099;
/// `wheel[12].profile_file` (parameter String): measured profile of wheel 12 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL12_PROFILE_FILE: fmi2ValueReference = 1100;
/// `wheel[13].profile_file` (parameter String): measured profile of wheel 13 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL13_PROFILE_FILE: fmi2ValueReference = 1101;
/// `wheel[14].profile_file` (parameter String): measured profile of wheel 14 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL14_PROFILE_FILE: fmi2ValueReference = 1102;
/// `wheel[15].profile_file` (parameter String): measured profile of wheel 15 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL15_PROFILE_FILE: fmi2ValueReference = 1103;
/// `wheel[16].profile_file` (parameter String): measured profile of wheel 16 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL16_PROFILE_FILE: fmi2ValueReference = 1104;
/// `wheel[17].profile_file` (parameter String): measured profile of wheel 17 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL17_PROFILE_FILE: fmi2ValueReference = 1105;
/// `wheel[18].profile_file` (parameter String): measured profile of wheel 18 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL18_PROFILE_FILE: fmi2ValueReference = 1106;
/// `wheel[19].profile_file` (parameter String): measured profile of wheel 19 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL19_PROFILE_FILE: fmi2ValueReference = 1107;
/// `wheel[20].profile_file` (parameter String): measured profile of wheel 20 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL20_PROFILE_FILE: fmi2ValueReference = 1108;
/// `wheel[21].profile_file` (parameter String): measured profile of wheel 21 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL21_PROFILE_FILE: fmi2ValueReference = 1109;
/// `wheel[22].profile_file` (parameter String): measured profile of wheel 22 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL22_PROFILE_FILE: fmi2ValueReference = 1110;
/// `wheel[23].profile_file` (parameter String): measured profile of wheel 23 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL23_PROFILE_FILE: fmi2ValueReference = 1111;
/// `wheel[24].profile_file` (parameter String): measured profile of wheel 24 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL24_PROFILE_FILE: fmi2ValueReference = 1112;
/// `wheel[25].profile_file` (parameter String): measured profile of wheel 25 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL25_PROFILE_FILE: fmi2ValueReference = 1113;
/// `wheel[26].profile_file` (parameter String): measured profile of wheel 26 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL26_PROFILE_FILE: fmi2ValueReference = 1114;
/// `wheel[27].profile_file` (parameter String): measured profile of wheel 27 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL27_PROFILE_FILE: fmi2ValueReference = 1115;
/// `wheel[28].profile_file` (parameter String): measured profile of wheel 28 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL28_PROFILE_FILE: fmi2ValueReference = 1116;
/// `wheel[29].profile_file` (parameter String): measured profile of wheel 29 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL29_PROFILE_FILE: fmi2ValueReference = 1117;
/// `wheel[30].profile_file` (parameter String): measured profile of wheel 30 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL30_PROFILE_FILE: fmi2ValueReference = 1118;
/// `wheel[31].profile_file` (parameter String): measured profile of wheel 31 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL31_PROFILE_FILE: fmi2ValueReference = 1119;
/// `wheel[32].profile_file` (parameter String): measured profile of wheel 32 (docs/model.md 4.1): a CSV file with angle_deg and deficit_m, deficit_mm, deviation_m or deviation_mm, relative to the FMU's resources folder; adds to the harmonics and flats; empty = none
pub const WT_VR_WHEEL32_PROFILE_FILE: fmi2ValueReference = 1120;
/// `wheel[1].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[1].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL1_PROFILE_MAX_ORDER: fmi2ValueReference = 1121;
/// `wheel[2].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[2].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL2_PROFILE_MAX_ORDER: fmi2ValueReference = 1122;
/// `wheel[3].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[3].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL3_PROFILE_MAX_ORDER: fmi2ValueReference = 1123;
/// `wheel[4].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[4].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL4_PROFILE_MAX_ORDER: fmi2ValueReference = 1124;
/// `wheel[5].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[5].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL5_PROFILE_MAX_ORDER: fmi2ValueReference = 1125;
/// `wheel[6].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[6].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL6_PROFILE_MAX_ORDER: fmi2ValueReference = 1126;
/// `wheel[7].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[7].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL7_PROFILE_MAX_ORDER: fmi2ValueReference = 1127;
/// `wheel[8].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[8].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL8_PROFILE_MAX_ORDER: fmi2ValueReference = 1128;
/// `wheel[9].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[9].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL9_PROFILE_MAX_ORDER: fmi2ValueReference = 1129;
/// `wheel[10].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[10].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL10_PROFILE_MAX_ORDER: fmi2ValueReference = 1130;
/// `wheel[11].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[11].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL11_PROFILE_MAX_ORDER: fmi2ValueReference = 1131;
/// `wheel[12].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[12].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL12_PROFILE_MAX_ORDER: fmi2ValueReference = 1132;
/// `wheel[13].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[13].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL13_PROFILE_MAX_ORDER: fmi2ValueReference = 1133;
/// `wheel[14].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[14].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL14_PROFILE_MAX_ORDER: fmi2ValueReference = 1134;
/// `wheel[15].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[15].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL15_PROFILE_MAX_ORDER: fmi2ValueReference = 1135;
/// `wheel[16].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[16].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL16_PROFILE_MAX_ORDER: fmi2ValueReference = 1136;
/// `wheel[17].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[17].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL17_PROFILE_MAX_ORDER: fmi2ValueReference = 1137;
/// `wheel[18].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[18].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL18_PROFILE_MAX_ORDER: fmi2ValueReference = 1138;
/// `wheel[19].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[19].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL19_PROFILE_MAX_ORDER: fmi2ValueReference = 1139;
/// `wheel[20].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[20].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL20_PROFILE_MAX_ORDER: fmi2ValueReference = 1140;
/// `wheel[21].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[21].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL21_PROFILE_MAX_ORDER: fmi2ValueReference = 1141;
/// `wheel[22].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[22].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL22_PROFILE_MAX_ORDER: fmi2ValueReference = 1142;
/// `wheel[23].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[23].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL23_PROFILE_MAX_ORDER: fmi2ValueReference = 1143;
/// `wheel[24].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[24].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL24_PROFILE_MAX_ORDER: fmi2ValueReference = 1144;
/// `wheel[25].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[25].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL25_PROFILE_MAX_ORDER: fmi2ValueReference = 1145;
/// `wheel[26].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[26].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL26_PROFILE_MAX_ORDER: fmi2ValueReference = 1146;
/// `wheel[27].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[27].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL27_PROFILE_MAX_ORDER: fmi2ValueReference = 1147;
/// `wheel[28].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[28].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL28_PROFILE_MAX_ORDER: fmi2ValueReference = 1148;
/// `wheel[29].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[29].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL29_PROFILE_MAX_ORDER: fmi2ValueReference = 1149;
/// `wheel[30].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[30].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL30_PROFILE_MAX_ORDER: fmi2ValueReference = 1150;
/// `wheel[31].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[31].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL31_PROFILE_MAX_ORDER: fmi2ValueReference = 1151;
/// `wheel[32].profile_max_order` (parameter Integer): highest harmonic order kept of wheel[32].profile_file (a low-pass; each order costs two multiply-adds per patch point); 0 = all, N/2 of its N samples
pub const WT_VR_WHEEL32_PROFILE_MAX_ORDER: fmi2ValueReference = 1152;
/// `track.irregularity_file` (parameter String): rail irregularity along the track (docs/model.md 5.1): a CSV file with position_m and dip_m, dip_mm, height_m or height_mm, relative to the FMU's resources folder; every wheel meets it at its own track position and wheel[i].rail_irregularity adds to it; empty = none
pub const WT_VR_TRACK_IRREGULARITY_FILE: fmi2ValueReference = 1153;
/// `track.irregularity.spectrum` (parameter Integer): generate the rail irregularity along the track (docs/model.md 5.1) from a published spectrum with a seed: 0 none, 1 FRA class track.irregularity.class, 2 German low, 3 German high disturbance, 4 ISO 3095:2013 limit roughness; not with track.irregularity_file; every wheel meets it at its own track position and wheel[i].rail_irregularity adds to it; the same value as the Integer track.irregularity.spectrum_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_TRACK_IRREGULARITY_SPECTRUM: fmi2ValueReference = 1154;
/// `track.irregularity.class` (parameter Integer): FRA track class of track.irregularity.spectrum = 1, in 1..=6 (6 the best track)
pub const WT_VR_TRACK_IRREGULARITY_CLASS: fmi2ValueReference = 1155;
/// `track.irregularity.seed` (parameter Integer): seed of the random phases of the generated rail, in 0..=2147483647 (the same seed gives the same rail bit for bit)
pub const WT_VR_TRACK_IRREGULARITY_SEED: fmi2ValueReference = 1156;
/// `track.irregularity.min_wavelength` (parameter Real, m): shortest wavelength generated, at least the spectrum's shortest (FRA and German 0.5 m, ISO 3095 the 3.15 mm band's lower edge 2.8e-3 m) and below track.irregularity.max_wavelength; 0 = the spectrum's default (1 m; ISO 3095 0.01 m)
pub const WT_VR_TRACK_IRREGULARITY_MIN_WAVELENGTH: fmi2ValueReference = 1157;
/// `track.irregularity.max_wavelength` (parameter Real, m): longest wavelength generated, at most the spectrum's longest (FRA and German 300 m, ISO 3095 the 40 cm band's upper edge 0.447 m); 0 = the spectrum's default (30 m; ISO 3095 0.25 m)
pub const WT_VR_TRACK_IRREGULARITY_MAX_WAVELENGTH: fmi2ValueReference = 1158;
/// `track.irregularity.start` (parameter Real, m): track coordinate where the generated rail starts, in [-1e7, 1e7]; outside it the rail is smooth
pub const WT_VR_TRACK_IRREGULARITY_START: fmi2ValueReference = 1159;
/// `track.irregularity.length` (parameter Real, m): least length of the generated rail, in [track.irregularity.max_wavelength, 1e5] (rounded up to 2^p samples, at most 2^24)
pub const WT_VR_TRACK_IRREGULARITY_LENGTH: fmi2ValueReference = 1160;
/// `track.irregularity.spacing` (parameter Real, m): sample spacing of the generated rail, in (0, min_wavelength/4]; 0 = min_wavelength/10
pub const WT_VR_TRACK_IRREGULARITY_SPACING: fmi2ValueReference = 1161;
/// `impacts.threshold` (parameter Real, 1): smallest passage peak F/P_w (P_w with body.external_force at initialization) that counts as an impact in wheel[i].impact_count, impact_min, impact_mean and impact_max (docs/model.md 8.1), finite and > 0
pub const WT_VR_IMPACTS_THRESHOLD: fmi2ValueReference = 1162;
/// `track.passage_sleepers` (parameter Integer): track.kind = 1: sleepers of the stretch each sensor passage runs on, centred on its sensors (model.md 2.1): 0 for none (the sensors read from the moving window), else in 40..=400; used where it is at least twice one window for the whole vehicle (at the default margin 62 sleepers for the half car, 122 for the full car; default 159)
pub const WT_VR_TRACK_PASSAGE_SLEEPERS: fmi2ValueReference = 1163;
/// `track.kind_code` (parameter Integer): track: 0 the finite pinned rail of track.sleepers, 1 a moving window of the same track that follows the vehicle (no length limit); the Integer twin of the Enumeration track.kind (codes 0 finite, 1 moving) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_TRACK_KIND_CODE: fmi2ValueReference = 1164;
/// `track.window_per_code` (parameter Integer): track.kind = 1: 0 one window per group of bogies closer than track.window_margin to the next (the default), 1 one window for all wheels; the Integer twin of the Enumeration track.window_per (codes 0 wheel_group, 1 vehicle) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_TRACK_WINDOW_PER_CODE: fmi2ValueReference = 1165;
/// `vehicle.model_code` (parameter Integer): load model: 0 moving constant force, 1 5-DOF half car, 2 10-DOF full car, 3 train of vehicle.cars full cars, 4 vehicle.wheelsets bare wheelsets under an outside vehicle (on the finite track, track.kind = 0, every wheel must fit on the rail: a full car spans 20.5 m); the Integer twin of the Enumeration vehicle.model (codes 0 moving_force, 1 half_car, 2 full_car, 3 train, 4 wheelsets) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_VEHICLE_MODEL_CODE: fmi2ValueReference = 1166;
/// `contact.model_code` (parameter Integer): contact law: 0 Hertz point contact, 1 Winkler bedding (the paper's non-Hertzian model); the Integer twin of the Enumeration contact.model (codes 0 hertz, 1 winkler) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_CONTACT_MODEL_CODE: fmi2ValueReference = 1167;
/// `wheel[1].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[1].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT1_TYPE_CODE: fmi2ValueReference = 1168;
/// `wheel[1].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[1].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT1_SHAPE_CODE: fmi2ValueReference = 1169;
/// `wheel[1].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[1].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT2_TYPE_CODE: fmi2ValueReference = 1170;
/// `wheel[1].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[1].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT2_SHAPE_CODE: fmi2ValueReference = 1171;
/// `wheel[1].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[1].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT3_TYPE_CODE: fmi2ValueReference = 1172;
/// `wheel[1].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[1].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT3_SHAPE_CODE: fmi2ValueReference = 1173;
/// `wheel[1].flat[4].type_code` (parameter Integer): type of flat 4 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[1].flat[4].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT4_TYPE_CODE: fmi2ValueReference = 1174;
/// `wheel[1].flat[4].shape_code` (parameter Integer): profile of flat 4 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[1].flat[4].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT4_SHAPE_CODE: fmi2ValueReference = 1175;
/// `wheel[1].flat[5].type_code` (parameter Integer): type of flat 5 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[1].flat[5].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT5_TYPE_CODE: fmi2ValueReference = 1176;
/// `wheel[1].flat[5].shape_code` (parameter Integer): profile of flat 5 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[1].flat[5].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT5_SHAPE_CODE: fmi2ValueReference = 1177;
/// `wheel[1].flat[6].type_code` (parameter Integer): type of flat 6 of wheel 1: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[1].flat[6].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT6_TYPE_CODE: fmi2ValueReference = 1178;
/// `wheel[1].flat[6].shape_code` (parameter Integer): profile of flat 6 of wheel 1: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[1].flat[6].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL1_FLAT6_SHAPE_CODE: fmi2ValueReference = 1179;
/// `wheel[2].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[2].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT1_TYPE_CODE: fmi2ValueReference = 1180;
/// `wheel[2].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[2].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT1_SHAPE_CODE: fmi2ValueReference = 1181;
/// `wheel[2].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[2].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT2_TYPE_CODE: fmi2ValueReference = 1182;
/// `wheel[2].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[2].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT2_SHAPE_CODE: fmi2ValueReference = 1183;
/// `wheel[2].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[2].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT3_TYPE_CODE: fmi2ValueReference = 1184;
/// `wheel[2].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[2].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT3_SHAPE_CODE: fmi2ValueReference = 1185;
/// `wheel[2].flat[4].type_code` (parameter Integer): type of flat 4 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[2].flat[4].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT4_TYPE_CODE: fmi2ValueReference = 1186;
/// `wheel[2].flat[4].shape_code` (parameter Integer): profile of flat 4 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[2].flat[4].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT4_SHAPE_CODE: fmi2ValueReference = 1187;
/// `wheel[2].flat[5].type_code` (parameter Integer): type of flat 5 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[2].flat[5].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT5_TYPE_CODE: fmi2ValueReference = 1188;
/// `wheel[2].flat[5].shape_code` (parameter Integer): profile of flat 5 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[2].flat[5].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT5_SHAPE_CODE: fmi2ValueReference = 1189;
/// `wheel[2].flat[6].type_code` (parameter Integer): type of flat 6 of wheel 2: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[2].flat[6].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT6_TYPE_CODE: fmi2ValueReference = 1190;
/// `wheel[2].flat[6].shape_code` (parameter Integer): profile of flat 6 of wheel 2: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[2].flat[6].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL2_FLAT6_SHAPE_CODE: fmi2ValueReference = 1191;
/// `wheel[3].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 3: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[3].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL3_FLAT1_TYPE_CODE: fmi2ValueReference = 1192;
/// `wheel[3].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 3: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[3].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL3_FLAT1_SHAPE_CODE: fmi2ValueReference = 1193;
/// `wheel[3].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 3: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[3].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL3_FLAT2_TYPE_CODE: fmi2ValueReference = 1194;
/// `wheel[3].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 3: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[3].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL3_FLAT2_SHAPE_CODE: fmi2ValueReference = 1195;
/// `wheel[3].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 3: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[3].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL3_FLAT3_TYPE_CODE: fmi2ValueReference = 1196;
/// `wheel[3].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 3: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[3].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL3_FLAT3_SHAPE_CODE: fmi2ValueReference = 1197;
/// `wheel[4].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 4: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[4].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL4_FLAT1_TYPE_CODE: fmi2ValueReference = 1198;
/// `wheel[4].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 4: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[4].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL4_FLAT1_SHAPE_CODE: fmi2ValueReference = 1199;
/// `wheel[4].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 4: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[4].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL4_FLAT2_TYPE_CODE: fmi2ValueReference = 1200;
/// `wheel[4].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 4: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[4].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL4_FLAT2_SHAPE_CODE: fmi2ValueReference = 1201;
/// `wheel[4].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 4: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[4].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL4_FLAT3_TYPE_CODE: fmi2ValueReference = 1202;
/// `wheel[4].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 4: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[4].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL4_FLAT3_SHAPE_CODE: fmi2ValueReference = 1203;
/// `wheel[5].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 5: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[5].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL5_FLAT1_TYPE_CODE: fmi2ValueReference = 1204;
/// `wheel[5].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 5: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[5].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL5_FLAT1_SHAPE_CODE: fmi2ValueReference = 1205;
/// `wheel[5].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 5: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[5].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL5_FLAT2_TYPE_CODE: fmi2ValueReference = 1206;
/// `wheel[5].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 5: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[5].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL5_FLAT2_SHAPE_CODE: fmi2ValueReference = 1207;
/// `wheel[5].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 5: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[5].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL5_FLAT3_TYPE_CODE: fmi2ValueReference = 1208;
/// `wheel[5].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 5: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[5].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL5_FLAT3_SHAPE_CODE: fmi2ValueReference = 1209;
/// `wheel[6].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 6: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[6].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL6_FLAT1_TYPE_CODE: fmi2ValueReference = 1210;
/// `wheel[6].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 6: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[6].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL6_FLAT1_SHAPE_CODE: fmi2ValueReference = 1211;
/// `wheel[6].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 6: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[6].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL6_FLAT2_TYPE_CODE: fmi2ValueReference = 1212;
/// `wheel[6].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 6: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[6].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL6_FLAT2_SHAPE_CODE: fmi2ValueReference = 1213;
/// `wheel[6].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 6: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[6].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL6_FLAT3_TYPE_CODE: fmi2ValueReference = 1214;
/// `wheel[6].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 6: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[6].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL6_FLAT3_SHAPE_CODE: fmi2ValueReference = 1215;
/// `wheel[7].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 7: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[7].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL7_FLAT1_TYPE_CODE: fmi2ValueReference = 1216;
/// `wheel[7].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 7: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[7].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL7_FLAT1_SHAPE_CODE: fmi2ValueReference = 1217;
/// `wheel[7].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 7: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[7].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL7_FLAT2_TYPE_CODE: fmi2ValueReference = 1218;
/// `wheel[7].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 7: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[7].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL7_FLAT2_SHAPE_CODE: fmi2ValueReference = 1219;
/// `wheel[7].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 7: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[7].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL7_FLAT3_TYPE_CODE: fmi2ValueReference = 1220;
/// `wheel[7].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 7: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[7].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL7_FLAT3_SHAPE_CODE: fmi2ValueReference = 1221;
/// `wheel[8].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 8: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[8].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL8_FLAT1_TYPE_CODE: fmi2ValueReference = 1222;
/// `wheel[8].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 8: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[8].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL8_FLAT1_SHAPE_CODE: fmi2ValueReference = 1223;
/// `wheel[8].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 8: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[8].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL8_FLAT2_TYPE_CODE: fmi2ValueReference = 1224;
/// `wheel[8].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 8: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[8].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL8_FLAT2_SHAPE_CODE: fmi2ValueReference = 1225;
/// `wheel[8].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 8: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[8].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL8_FLAT3_TYPE_CODE: fmi2ValueReference = 1226;
/// `wheel[8].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 8: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[8].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL8_FLAT3_SHAPE_CODE: fmi2ValueReference = 1227;
/// `wheel[9].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 9: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[9].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL9_FLAT1_TYPE_CODE: fmi2ValueReference = 1228;
/// `wheel[9].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 9: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[9].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL9_FLAT1_SHAPE_CODE: fmi2ValueReference = 1229;
/// `wheel[9].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 9: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[9].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL9_FLAT2_TYPE_CODE: fmi2ValueReference = 1230;
/// `wheel[9].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 9: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[9].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL9_FLAT2_SHAPE_CODE: fmi2ValueReference = 1231;
/// `wheel[9].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 9: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[9].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL9_FLAT3_TYPE_CODE: fmi2ValueReference = 1232;
/// `wheel[9].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 9: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[9].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL9_FLAT3_SHAPE_CODE: fmi2ValueReference = 1233;
/// `wheel[10].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 10: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[10].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL10_FLAT1_TYPE_CODE: fmi2ValueReference = 1234;
/// `wheel[10].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 10: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[10].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL10_FLAT1_SHAPE_CODE: fmi2ValueReference = 1235;
/// `wheel[10].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 10: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[10].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL10_FLAT2_TYPE_CODE: fmi2ValueReference = 1236;
/// `wheel[10].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 10: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[10].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL10_FLAT2_SHAPE_CODE: fmi2ValueReference = 1237;
/// `wheel[10].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 10: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[10].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL10_FLAT3_TYPE_CODE: fmi2ValueReference = 1238;
/// `wheel[10].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 10: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[10].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL10_FLAT3_SHAPE_CODE: fmi2ValueReference = 1239;
/// `wheel[11].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 11: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[11].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL11_FLAT1_TYPE_CODE: fmi2ValueReference = 1240;
/// `wheel[11].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 11: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[11].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL11_FLAT1_SHAPE_CODE: fmi2ValueReference = 1241;
/// `wheel[11].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 11: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[11].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL11_FLAT2_TYPE_CODE: fmi2ValueReference = 1242;
/// `wheel[11].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 11: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[11].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL11_FLAT2_SHAPE_CODE: fmi2ValueReference = 1243;
/// `wheel[11].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 11: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[11].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL11_FLAT3_TYPE_CODE: fmi2ValueReference = 1244;
/// `wheel[11].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 11: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[11].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL11_FLAT3_SHAPE_CODE: fmi2ValueReference = 1245;
/// `wheel[12].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 12: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[12].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL12_FLAT1_TYPE_CODE: fmi2ValueReference = 1246;
/// `wheel[12].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 12: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[12].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL12_FLAT1_SHAPE_CODE: fmi2ValueReference = 1247;
/// `wheel[12].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 12: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[12].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL12_FLAT2_TYPE_CODE: fmi2ValueReference = 1248;
/// `wheel[12].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 12: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[12].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL12_FLAT2_SHAPE_CODE: fmi2ValueReference = 1249;
/// `wheel[12].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 12: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[12].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL12_FLAT3_TYPE_CODE: fmi2ValueReference = 1250;
/// `wheel[12].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 12: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[12].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL12_FLAT3_SHAPE_CODE: fmi2ValueReference = 1251;
/// `wheel[13].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 13: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[13].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL13_FLAT1_TYPE_CODE: fmi2ValueReference = 1252;
/// `wheel[13].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 13: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[13].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL13_FLAT1_SHAPE_CODE: fmi2ValueReference = 1253;
/// `wheel[13].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 13: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[13].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL13_FLAT2_TYPE_CODE: fmi2ValueReference = 1254;
/// `wheel[13].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 13: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[13].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL13_FLAT2_SHAPE_CODE: fmi2ValueReference = 1255;
/// `wheel[13].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 13: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[13].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL13_FLAT3_TYPE_CODE: fmi2ValueReference = 1256;
/// `wheel[13].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 13: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[13].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL13_FLAT3_SHAPE_CODE: fmi2ValueReference = 1257;
/// `wheel[14].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 14: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[14].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL14_FLAT1_TYPE_CODE: fmi2ValueReference = 1258;
/// `wheel[14].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 14: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[14].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL14_FLAT1_SHAPE_CODE: fmi2ValueReference = 1259;
/// `wheel[14].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 14: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[14].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL14_FLAT2_TYPE_CODE: fmi2ValueReference = 1260;
/// `wheel[14].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 14: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[14].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL14_FLAT2_SHAPE_CODE: fmi2ValueReference = 1261;
/// `wheel[14].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 14: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[14].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL14_FLAT3_TYPE_CODE: fmi2ValueReference = 1262;
/// `wheel[14].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 14: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[14].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL14_FLAT3_SHAPE_CODE: fmi2ValueReference = 1263;
/// `wheel[15].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 15: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[15].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL15_FLAT1_TYPE_CODE: fmi2ValueReference = 1264;
/// `wheel[15].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 15: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[15].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL15_FLAT1_SHAPE_CODE: fmi2ValueReference = 1265;
/// `wheel[15].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 15: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[15].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL15_FLAT2_TYPE_CODE: fmi2ValueReference = 1266;
/// `wheel[15].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 15: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[15].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL15_FLAT2_SHAPE_CODE: fmi2ValueReference = 1267;
/// `wheel[15].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 15: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[15].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL15_FLAT3_TYPE_CODE: fmi2ValueReference = 1268;
/// `wheel[15].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 15: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[15].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL15_FLAT3_SHAPE_CODE: fmi2ValueReference = 1269;
/// `wheel[16].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 16: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[16].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL16_FLAT1_TYPE_CODE: fmi2ValueReference = 1270;
/// `wheel[16].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 16: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[16].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL16_FLAT1_SHAPE_CODE: fmi2ValueReference = 1271;
/// `wheel[16].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 16: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[16].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL16_FLAT2_TYPE_CODE: fmi2ValueReference = 1272;
/// `wheel[16].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 16: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[16].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL16_FLAT2_SHAPE_CODE: fmi2ValueReference = 1273;
/// `wheel[16].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 16: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[16].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL16_FLAT3_TYPE_CODE: fmi2ValueReference = 1274;
/// `wheel[16].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 16: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[16].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL16_FLAT3_SHAPE_CODE: fmi2ValueReference = 1275;
/// `wheel[17].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 17: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[17].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL17_FLAT1_TYPE_CODE: fmi2ValueReference = 1276;
/// `wheel[17].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 17: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[17].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL17_FLAT1_SHAPE_CODE: fmi2ValueReference = 1277;
/// `wheel[17].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 17: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[17].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL17_FLAT2_TYPE_CODE: fmi2ValueReference = 1278;
/// `wheel[17].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 17: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[17].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL17_FLAT2_SHAPE_CODE: fmi2ValueReference = 1279;
/// `wheel[17].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 17: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[17].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL17_FLAT3_TYPE_CODE: fmi2ValueReference = 1280;
/// `wheel[17].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 17: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[17].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL17_FLAT3_SHAPE_CODE: fmi2ValueReference = 1281;
/// `wheel[18].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 18: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[18].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL18_FLAT1_TYPE_CODE: fmi2ValueReference = 1282;
/// `wheel[18].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 18: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[18].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL18_FLAT1_SHAPE_CODE: fmi2ValueReference = 1283;
/// `wheel[18].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 18: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[18].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL18_FLAT2_TYPE_CODE: fmi2ValueReference = 1284;
/// `wheel[18].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 18: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[18].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL18_FLAT2_SHAPE_CODE: fmi2ValueReference = 1285;
/// `wheel[18].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 18: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[18].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL18_FLAT3_TYPE_CODE: fmi2ValueReference = 1286;
/// `wheel[18].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 18: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[18].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL18_FLAT3_SHAPE_CODE: fmi2ValueReference = 1287;
/// `wheel[19].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 19: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[19].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL19_FLAT1_TYPE_CODE: fmi2ValueReference = 1288;
/// `wheel[19].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 19: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[19].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL19_FLAT1_SHAPE_CODE: fmi2ValueReference = 1289;
/// `wheel[19].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 19: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[19].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL19_FLAT2_TYPE_CODE: fmi2ValueReference = 1290;
/// `wheel[19].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 19: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[19].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL19_FLAT2_SHAPE_CODE: fmi2ValueReference = 1291;
/// `wheel[19].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 19: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[19].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL19_FLAT3_TYPE_CODE: fmi2ValueReference = 1292;
/// `wheel[19].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 19: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[19].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL19_FLAT3_SHAPE_CODE: fmi2ValueReference = 1293;
/// `wheel[20].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 20: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[20].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL20_FLAT1_TYPE_CODE: fmi2ValueReference = 1294;
/// `wheel[20].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 20: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[20].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL20_FLAT1_SHAPE_CODE: fmi2ValueReference = 1295;
/// `wheel[20].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 20: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[20].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL20_FLAT2_TYPE_CODE: fmi2ValueReference = 1296;
/// `wheel[20].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 20: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[20].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL20_FLAT2_SHAPE_CODE: fmi2ValueReference = 1297;
/// `wheel[20].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 20: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[20].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL20_FLAT3_TYPE_CODE: fmi2ValueReference = 1298;
/// `wheel[20].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 20: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[20].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL20_FLAT3_SHAPE_CODE: fmi2ValueReference = 1299;
/// `wheel[21].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 21: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[21].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL21_FLAT1_TYPE_CODE: fmi2ValueReference = 1300;
/// `wheel[21].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 21: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[21].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL21_FLAT1_SHAPE_CODE: fmi2ValueReference = 1301;
/// `wheel[21].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 21: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[21].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL21_FLAT2_TYPE_CODE: fmi2ValueReference = 1302;
/// `wheel[21].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 21: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[21].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL21_FLAT2_SHAPE_CODE: fmi2ValueReference = 1303;
/// `wheel[21].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 21: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[21].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL21_FLAT3_TYPE_CODE: fmi2ValueReference = 1304;
/// `wheel[21].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 21: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[21].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL21_FLAT3_SHAPE_CODE: fmi2ValueReference = 1305;
/// `wheel[22].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 22: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[22].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL22_FLAT1_TYPE_CODE: fmi2ValueReference = 1306;
/// `wheel[22].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 22: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[22].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL22_FLAT1_SHAPE_CODE: fmi2ValueReference = 1307;
/// `wheel[22].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 22: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[22].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL22_FLAT2_TYPE_CODE: fmi2ValueReference = 1308;
/// `wheel[22].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 22: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[22].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL22_FLAT2_SHAPE_CODE: fmi2ValueReference = 1309;
/// `wheel[22].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 22: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[22].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL22_FLAT3_TYPE_CODE: fmi2ValueReference = 1310;
/// `wheel[22].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 22: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[22].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL22_FLAT3_SHAPE_CODE: fmi2ValueReference = 1311;
/// `wheel[23].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 23: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[23].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL23_FLAT1_TYPE_CODE: fmi2ValueReference = 1312;
/// `wheel[23].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 23: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[23].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL23_FLAT1_SHAPE_CODE: fmi2ValueReference = 1313;
/// `wheel[23].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 23: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[23].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL23_FLAT2_TYPE_CODE: fmi2ValueReference = 1314;
/// `wheel[23].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 23: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[23].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL23_FLAT2_SHAPE_CODE: fmi2ValueReference = 1315;
/// `wheel[23].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 23: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[23].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL23_FLAT3_TYPE_CODE: fmi2ValueReference = 1316;
/// `wheel[23].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 23: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[23].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL23_FLAT3_SHAPE_CODE: fmi2ValueReference = 1317;
/// `wheel[24].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 24: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[24].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL24_FLAT1_TYPE_CODE: fmi2ValueReference = 1318;
/// `wheel[24].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 24: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[24].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL24_FLAT1_SHAPE_CODE: fmi2ValueReference = 1319;
/// `wheel[24].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 24: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[24].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL24_FLAT2_TYPE_CODE: fmi2ValueReference = 1320;
/// `wheel[24].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 24: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[24].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL24_FLAT2_SHAPE_CODE: fmi2ValueReference = 1321;
/// `wheel[24].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 24: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[24].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL24_FLAT3_TYPE_CODE: fmi2ValueReference = 1322;
/// `wheel[24].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 24: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[24].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL24_FLAT3_SHAPE_CODE: fmi2ValueReference = 1323;
/// `wheel[25].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 25: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[25].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL25_FLAT1_TYPE_CODE: fmi2ValueReference = 1324;
/// `wheel[25].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 25: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[25].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL25_FLAT1_SHAPE_CODE: fmi2ValueReference = 1325;
/// `wheel[25].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 25: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[25].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL25_FLAT2_TYPE_CODE: fmi2ValueReference = 1326;
/// `wheel[25].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 25: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[25].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL25_FLAT2_SHAPE_CODE: fmi2ValueReference = 1327;
/// `wheel[25].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 25: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[25].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL25_FLAT3_TYPE_CODE: fmi2ValueReference = 1328;
/// `wheel[25].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 25: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[25].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL25_FLAT3_SHAPE_CODE: fmi2ValueReference = 1329;
/// `wheel[26].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 26: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[26].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL26_FLAT1_TYPE_CODE: fmi2ValueReference = 1330;
/// `wheel[26].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 26: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[26].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL26_FLAT1_SHAPE_CODE: fmi2ValueReference = 1331;
/// `wheel[26].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 26: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[26].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL26_FLAT2_TYPE_CODE: fmi2ValueReference = 1332;
/// `wheel[26].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 26: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[26].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL26_FLAT2_SHAPE_CODE: fmi2ValueReference = 1333;
/// `wheel[26].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 26: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[26].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL26_FLAT3_TYPE_CODE: fmi2ValueReference = 1334;
/// `wheel[26].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 26: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[26].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL26_FLAT3_SHAPE_CODE: fmi2ValueReference = 1335;
/// `wheel[27].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 27: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[27].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL27_FLAT1_TYPE_CODE: fmi2ValueReference = 1336;
/// `wheel[27].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 27: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[27].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL27_FLAT1_SHAPE_CODE: fmi2ValueReference = 1337;
/// `wheel[27].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 27: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[27].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL27_FLAT2_TYPE_CODE: fmi2ValueReference = 1338;
/// `wheel[27].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 27: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[27].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL27_FLAT2_SHAPE_CODE: fmi2ValueReference = 1339;
/// `wheel[27].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 27: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[27].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL27_FLAT3_TYPE_CODE: fmi2ValueReference = 1340;
/// `wheel[27].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 27: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[27].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL27_FLAT3_SHAPE_CODE: fmi2ValueReference = 1341;
/// `wheel[28].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 28: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[28].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL28_FLAT1_TYPE_CODE: fmi2ValueReference = 1342;
/// `wheel[28].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 28: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[28].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL28_FLAT1_SHAPE_CODE: fmi2ValueReference = 1343;
/// `wheel[28].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 28: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[28].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL28_FLAT2_TYPE_CODE: fmi2ValueReference = 1344;
/// `wheel[28].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 28: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[28].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL28_FLAT2_SHAPE_CODE: fmi2ValueReference = 1345;
/// `wheel[28].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 28: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[28].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL28_FLAT3_TYPE_CODE: fmi2ValueReference = 1346;
/// `wheel[28].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 28: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[28].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL28_FLAT3_SHAPE_CODE: fmi2ValueReference = 1347;
/// `wheel[29].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 29: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[29].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL29_FLAT1_TYPE_CODE: fmi2ValueReference = 1348;
/// `wheel[29].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 29: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[29].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL29_FLAT1_SHAPE_CODE: fmi2ValueReference = 1349;
/// `wheel[29].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 29: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[29].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL29_FLAT2_TYPE_CODE: fmi2ValueReference = 1350;
/// `wheel[29].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 29: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[29].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL29_FLAT2_SHAPE_CODE: fmi2ValueReference = 1351;
/// `wheel[29].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 29: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[29].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL29_FLAT3_TYPE_CODE: fmi2ValueReference = 1352;
/// `wheel[29].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 29: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[29].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL29_FLAT3_SHAPE_CODE: fmi2ValueReference = 1353;
/// `wheel[30].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 30: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[30].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL30_FLAT1_TYPE_CODE: fmi2ValueReference = 1354;
/// `wheel[30].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 30: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[30].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL30_FLAT1_SHAPE_CODE: fmi2ValueReference = 1355;
/// `wheel[30].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 30: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[30].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL30_FLAT2_TYPE_CODE: fmi2ValueReference = 1356;
/// `wheel[30].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 30: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[30].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL30_FLAT2_SHAPE_CODE: fmi2ValueReference = 1357;
/// `wheel[30].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 30: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[30].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL30_FLAT3_TYPE_CODE: fmi2ValueReference = 1358;
/// `wheel[30].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 30: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[30].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL30_FLAT3_SHAPE_CODE: fmi2ValueReference = 1359;
/// `wheel[31].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 31: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[31].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL31_FLAT1_TYPE_CODE: fmi2ValueReference = 1360;
/// `wheel[31].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 31: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[31].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL31_FLAT1_SHAPE_CODE: fmi2ValueReference = 1361;
/// `wheel[31].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 31: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[31].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL31_FLAT2_TYPE_CODE: fmi2ValueReference = 1362;
/// `wheel[31].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 31: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[31].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL31_FLAT2_SHAPE_CODE: fmi2ValueReference = 1363;
/// `wheel[31].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 31: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[31].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL31_FLAT3_TYPE_CODE: fmi2ValueReference = 1364;
/// `wheel[31].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 31: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[31].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL31_FLAT3_SHAPE_CODE: fmi2ValueReference = 1365;
/// `wheel[32].flat[1].type_code` (parameter Integer): type of flat 1 of wheel 32: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[32].flat[1].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL32_FLAT1_TYPE_CODE: fmi2ValueReference = 1366;
/// `wheel[32].flat[1].shape_code` (parameter Integer): profile of flat 1 of wheel 32: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[32].flat[1].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL32_FLAT1_SHAPE_CODE: fmi2ValueReference = 1367;
/// `wheel[32].flat[2].type_code` (parameter Integer): type of flat 2 of wheel 32: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[32].flat[2].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL32_FLAT2_TYPE_CODE: fmi2ValueReference = 1368;
/// `wheel[32].flat[2].shape_code` (parameter Integer): profile of flat 2 of wheel 32: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[32].flat[2].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL32_FLAT2_SHAPE_CODE: fmi2ValueReference = 1369;
/// `wheel[32].flat[3].type_code` (parameter Integer): type of flat 3 of wheel 32: 0 none (slot unused), 1 new flat NFF, 2 partially rounded PRF, 3 completely rounded CRF; the Integer twin of the Enumeration wheel[32].flat[3].type (codes 0 none, 1 new, 2 partially_rounded, 3 completely_rounded) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL32_FLAT3_TYPE_CODE: fmi2ValueReference = 1370;
/// `wheel[32].flat[3].shape_code` (parameter Integer): profile of flat 3 of wheel 32: 0 paper (d·cos(u·pi/Phi), eq. 22), 1 exact circle chord, 2 raised cosine; the Integer twin of the Enumeration wheel[32].flat[3].shape (codes 0 paper, 1 chord, 2 raised_cosine) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_WHEEL32_FLAT3_SHAPE_CODE: fmi2ValueReference = 1371;
/// `solver.method_code` (parameter Integer): time integrator: 0 classical RK4 (the paper's method, the reference; h·omega_n <= 2.5 for the highest rail mode), 1 exponential RK4 (ETDRK4: the rail modes integrated exactly), 2 exact linear (the moving force on the finite track only: the whole track propagated exactly per step), 3 auto (the default: 2 for the moving force on the finite track, else 1; fmi2ExitInitializationMode logs the one that runs); the Integer twin of the Enumeration solver.method (codes 0 rk4, 1 exponential_rk4, 2 exact_linear, 3 auto) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_SOLVER_METHOD_CODE: fmi2ValueReference = 1372;
/// `track.irregularity.spectrum_code` (parameter Integer): generate the rail irregularity along the track (docs/model.md 5.1) from a published spectrum with a seed: 0 none, 1 FRA class track.irregularity.class, 2 German low, 3 German high disturbance, 4 ISO 3095:2013 limit roughness; not with track.irregularity_file; every wheel meets it at its own track position and wheel[i].rail_irregularity adds to it; the Integer twin of the Enumeration track.irregularity.spectrum (codes 0 none, 1 fra, 2 german_low, 3 german_high, 4 iso3095) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_TRACK_IRREGULARITY_SPECTRUM_CODE: fmi2ValueReference = 1373;
/// `vehicle.wheelsets` (parameter Integer): vehicle.model = 4: number of bare wheelsets, in 1..=32, each of mass vehicle.wheel_mass at wheel[i].offset behind wheel 1 and pushed down by the input wheel[i].suspension_force
pub const WT_VR_VEHICLE_WHEELSETS: fmi2ValueReference = 1374;
/// `wheel[1].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 1 behind wheel 1 along the rail, 0 (the offsets are measured from wheel 1); default 0 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL1_OFFSET: fmi2ValueReference = 1375;
/// `wheel[2].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 2 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[1].offset for the wheelsets in use; default 2.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL2_OFFSET: fmi2ValueReference = 1376;
/// `wheel[3].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 3 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[2].offset for the wheelsets in use; default 5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL3_OFFSET: fmi2ValueReference = 1377;
/// `wheel[4].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 4 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[3].offset for the wheelsets in use; default 7.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL4_OFFSET: fmi2ValueReference = 1378;
/// `wheel[5].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 5 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[4].offset for the wheelsets in use; default 10 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL5_OFFSET: fmi2ValueReference = 1379;
/// `wheel[6].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 6 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[5].offset for the wheelsets in use; default 12.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL6_OFFSET: fmi2ValueReference = 1380;
/// `wheel[7].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 7 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[6].offset for the wheelsets in use; default 15 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL7_OFFSET: fmi2ValueReference = 1381;
/// `wheel[8].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 8 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[7].offset for the wheelsets in use; default 17.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL8_OFFSET: fmi2ValueReference = 1382;
/// `wheel[9].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 9 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[8].offset for the wheelsets in use; default 20 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL9_OFFSET: fmi2ValueReference = 1383;
/// `wheel[10].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 10 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[9].offset for the wheelsets in use; default 22.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL10_OFFSET: fmi2ValueReference = 1384;
/// `wheel[11].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 11 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[10].offset for the wheelsets in use; default 25 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL11_OFFSET: fmi2ValueReference = 1385;
/// `wheel[12].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 12 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[11].offset for the wheelsets in use; default 27.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL12_OFFSET: fmi2ValueReference = 1386;
/// `wheel[13].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 13 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[12].offset for the wheelsets in use; default 30 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL13_OFFSET: fmi2ValueReference = 1387;
/// `wheel[14].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 14 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[13].offset for the wheelsets in use; default 32.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL14_OFFSET: fmi2ValueReference = 1388;
/// `wheel[15].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 15 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[14].offset for the wheelsets in use; default 35 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL15_OFFSET: fmi2ValueReference = 1389;
/// `wheel[16].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 16 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[15].offset for the wheelsets in use; default 37.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL16_OFFSET: fmi2ValueReference = 1390;
/// `wheel[17].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 17 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[16].offset for the wheelsets in use; default 40 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL17_OFFSET: fmi2ValueReference = 1391;
/// `wheel[18].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 18 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[17].offset for the wheelsets in use; default 42.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL18_OFFSET: fmi2ValueReference = 1392;
/// `wheel[19].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 19 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[18].offset for the wheelsets in use; default 45 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL19_OFFSET: fmi2ValueReference = 1393;
/// `wheel[20].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 20 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[19].offset for the wheelsets in use; default 47.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL20_OFFSET: fmi2ValueReference = 1394;
/// `wheel[21].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 21 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[20].offset for the wheelsets in use; default 50 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL21_OFFSET: fmi2ValueReference = 1395;
/// `wheel[22].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 22 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[21].offset for the wheelsets in use; default 52.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL22_OFFSET: fmi2ValueReference = 1396;
/// `wheel[23].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 23 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[22].offset for the wheelsets in use; default 55 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL23_OFFSET: fmi2ValueReference = 1397;
/// `wheel[24].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 24 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[23].offset for the wheelsets in use; default 57.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL24_OFFSET: fmi2ValueReference = 1398;
/// `wheel[25].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 25 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[24].offset for the wheelsets in use; default 60 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL25_OFFSET: fmi2ValueReference = 1399;
/// `wheel[26].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 26 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[25].offset for the wheelsets in use; default 62.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL26_OFFSET: fmi2ValueReference = 1400;
/// `wheel[27].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 27 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[26].offset for the wheelsets in use; default 65 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL27_OFFSET: fmi2ValueReference = 1401;
/// `wheel[28].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 28 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[27].offset for the wheelsets in use; default 67.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL28_OFFSET: fmi2ValueReference = 1402;
/// `wheel[29].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 29 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[28].offset for the wheelsets in use; default 70 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL29_OFFSET: fmi2ValueReference = 1403;
/// `wheel[30].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 30 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[29].offset for the wheelsets in use; default 72.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL30_OFFSET: fmi2ValueReference = 1404;
/// `wheel[31].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 31 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[30].offset for the wheelsets in use; default 75 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL31_OFFSET: fmi2ValueReference = 1405;
/// `wheel[32].offset` (parameter Real, m): vehicle.model = 4: distance of wheelset 32 behind wheel 1 along the rail, in [0, 2000] m, greater than wheel[31].offset for the wheelsets in use; default 77.5 m (2.5 m apart: two wheelsets stand as the half car's)
pub const WT_VR_WHEEL32_OFFSET: fmi2ValueReference = 1406;
/// `track.rail_beam` (parameter Integer): beam theory of the rail: 0 Euler-Bernoulli (the paper's), 1 Timoshenko (shear deformation kappa·G·A and rotary inertia rho·I: two modes per wavenumber, track.modes of each branch); the same value as the Integer track.rail_beam_code (for masters without Enumeration variables): setting either sets it, getting either returns it
pub const WT_VR_TRACK_RAIL_BEAM: fmi2ValueReference = 1407;
/// `track.rail_beam_code` (parameter Integer): beam theory of the rail: 0 Euler-Bernoulli (the paper's), 1 Timoshenko (shear deformation kappa·G·A and rotary inertia rho·I: two modes per wavenumber, track.modes of each branch); the Integer twin of the Enumeration track.rail_beam (codes 0 euler_bernoulli, 1 timoshenko) for masters without Enumeration variables (e.g. libcosim): one value under two names, setting either sets it and getting either returns it
pub const WT_VR_TRACK_RAIL_BEAM_CODE: fmi2ValueReference = 1408;
/// `track.shear_modulus` (parameter Real, N/m2): track.rail_beam = 1: shear modulus of the rail G (> 0)
pub const WT_VR_TRACK_SHEAR_MODULUS: fmi2ValueReference = 1409;
/// `track.shear_coefficient` (parameter Real, 1): track.rail_beam = 1: shear coefficient kappa of the rail section, in (0, 1] (0.4 for a rail)
pub const WT_VR_TRACK_SHEAR_COEFFICIENT: fmi2ValueReference = 1410;
/// `track.sections` (parameter String): ranges of the track with support properties of their own (docs/model.md 2.4): a TOML inline array of tables with the keys of [[track.sections]], e.g. [{from = 30.0, to = 50.0, ballast_stiffness = 9.6e8}] (from, to in m on the sleeper numbering x = j·l; any of railpad_stiffness, railpad_damping, sleeper_mass, ballast_stiffness, ballast_damping, ballast_mass, subgrade_stiffness, subgrade_damping, shear_stiffness, shear_damping); empty = none
pub const WT_VR_TRACK_SECTIONS: fmi2ValueReference = 1411;
/// `track.voids` (parameter String): hanging sleepers (docs/model.md 2.4): a TOML inline array of tables with the keys of [[track.voids]], e.g. [{sleeper = 7, gap = 1e-3}] (sleeper index j or at, a position in m; gap in [0, 0.05] m: the ballast carries no force until the sleeper has moved down by it); empty = none
pub const WT_VR_TRACK_VOIDS: fmi2ValueReference = 1412;
/// `speed` (input Real, m/s): vehicle speed v, in [0, 150] m/s; may change at every communication point
pub const WT_VR_SPEED: fmi2ValueReference = 10001;
/// `wheel[1].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 1, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL1_RAIL_IRREGULARITY: fmi2ValueReference = 10002;
/// `wheel[2].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 2, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL2_RAIL_IRREGULARITY: fmi2ValueReference = 10003;
/// `wheel[3].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 3, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL3_RAIL_IRREGULARITY: fmi2ValueReference = 10004;
/// `wheel[4].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 4, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL4_RAIL_IRREGULARITY: fmi2ValueReference = 10005;
/// `wheel[5].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 5, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL5_RAIL_IRREGULARITY: fmi2ValueReference = 10006;
/// `wheel[6].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 6, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL6_RAIL_IRREGULARITY: fmi2ValueReference = 10007;
/// `wheel[7].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 7, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL7_RAIL_IRREGULARITY: fmi2ValueReference = 10008;
/// `wheel[8].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 8, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL8_RAIL_IRREGULARITY: fmi2ValueReference = 10009;
/// `wheel[9].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 9, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL9_RAIL_IRREGULARITY: fmi2ValueReference = 10010;
/// `wheel[10].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 10, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL10_RAIL_IRREGULARITY: fmi2ValueReference = 10011;
/// `wheel[11].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 11, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL11_RAIL_IRREGULARITY: fmi2ValueReference = 10012;
/// `wheel[12].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 12, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL12_RAIL_IRREGULARITY: fmi2ValueReference = 10013;
/// `wheel[13].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 13, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL13_RAIL_IRREGULARITY: fmi2ValueReference = 10014;
/// `wheel[14].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 14, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL14_RAIL_IRREGULARITY: fmi2ValueReference = 10015;
/// `wheel[15].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 15, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL15_RAIL_IRREGULARITY: fmi2ValueReference = 10016;
/// `wheel[16].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 16, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL16_RAIL_IRREGULARITY: fmi2ValueReference = 10017;
/// `wheel[17].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 17, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL17_RAIL_IRREGULARITY: fmi2ValueReference = 10018;
/// `wheel[18].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 18, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL18_RAIL_IRREGULARITY: fmi2ValueReference = 10019;
/// `wheel[19].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 19, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL19_RAIL_IRREGULARITY: fmi2ValueReference = 10020;
/// `wheel[20].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 20, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL20_RAIL_IRREGULARITY: fmi2ValueReference = 10021;
/// `wheel[21].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 21, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL21_RAIL_IRREGULARITY: fmi2ValueReference = 10022;
/// `wheel[22].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 22, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL22_RAIL_IRREGULARITY: fmi2ValueReference = 10023;
/// `wheel[23].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 23, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL23_RAIL_IRREGULARITY: fmi2ValueReference = 10024;
/// `wheel[24].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 24, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL24_RAIL_IRREGULARITY: fmi2ValueReference = 10025;
/// `wheel[25].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 25, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL25_RAIL_IRREGULARITY: fmi2ValueReference = 10026;
/// `wheel[26].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 26, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL26_RAIL_IRREGULARITY: fmi2ValueReference = 10027;
/// `wheel[27].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 27, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL27_RAIL_IRREGULARITY: fmi2ValueReference = 10028;
/// `wheel[28].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 28, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL28_RAIL_IRREGULARITY: fmi2ValueReference = 10029;
/// `wheel[29].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 29, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL29_RAIL_IRREGULARITY: fmi2ValueReference = 10030;
/// `wheel[30].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 30, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL30_RAIL_IRREGULARITY: fmi2ValueReference = 10031;
/// `wheel[31].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 31, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL31_RAIL_IRREGULARITY: fmi2ValueReference = 10032;
/// `wheel[32].rail_irregularity` (input Real, m): rail surface irregularity r under wheel 32, positive = a dip (downward), |r| < 0.05 m; the static equilibrium at initialization is solved for r = 0
pub const WT_VR_WHEEL32_RAIL_IRREGULARITY: fmi2ValueReference = 10033;
/// `body.external_force` (input Real, N): external vertical force on the car body F_ext, positive down, |F| < 1e7 N; its value at initialization enters the static equilibrium and the static wheel load P_w every ratio output divides by (later changes leave P_w as it was)
pub const WT_VR_BODY_EXTERNAL_FORCE: fmi2ValueReference = 10034;
/// `wheel[1].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 1 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL1_SUSPENSION_FORCE: fmi2ValueReference = 10035;
/// `wheel[2].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 2 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL2_SUSPENSION_FORCE: fmi2ValueReference = 10036;
/// `wheel[3].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 3 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL3_SUSPENSION_FORCE: fmi2ValueReference = 10037;
/// `wheel[4].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 4 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL4_SUSPENSION_FORCE: fmi2ValueReference = 10038;
/// `wheel[5].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 5 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL5_SUSPENSION_FORCE: fmi2ValueReference = 10039;
/// `wheel[6].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 6 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL6_SUSPENSION_FORCE: fmi2ValueReference = 10040;
/// `wheel[7].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 7 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL7_SUSPENSION_FORCE: fmi2ValueReference = 10041;
/// `wheel[8].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 8 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL8_SUSPENSION_FORCE: fmi2ValueReference = 10042;
/// `wheel[9].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 9 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL9_SUSPENSION_FORCE: fmi2ValueReference = 10043;
/// `wheel[10].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 10 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL10_SUSPENSION_FORCE: fmi2ValueReference = 10044;
/// `wheel[11].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 11 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL11_SUSPENSION_FORCE: fmi2ValueReference = 10045;
/// `wheel[12].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 12 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL12_SUSPENSION_FORCE: fmi2ValueReference = 10046;
/// `wheel[13].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 13 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL13_SUSPENSION_FORCE: fmi2ValueReference = 10047;
/// `wheel[14].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 14 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL14_SUSPENSION_FORCE: fmi2ValueReference = 10048;
/// `wheel[15].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 15 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL15_SUSPENSION_FORCE: fmi2ValueReference = 10049;
/// `wheel[16].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 16 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL16_SUSPENSION_FORCE: fmi2ValueReference = 10050;
/// `wheel[17].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 17 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL17_SUSPENSION_FORCE: fmi2ValueReference = 10051;
/// `wheel[18].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 18 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL18_SUSPENSION_FORCE: fmi2ValueReference = 10052;
/// `wheel[19].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 19 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL19_SUSPENSION_FORCE: fmi2ValueReference = 10053;
/// `wheel[20].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 20 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL20_SUSPENSION_FORCE: fmi2ValueReference = 10054;
/// `wheel[21].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 21 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL21_SUSPENSION_FORCE: fmi2ValueReference = 10055;
/// `wheel[22].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 22 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL22_SUSPENSION_FORCE: fmi2ValueReference = 10056;
/// `wheel[23].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 23 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL23_SUSPENSION_FORCE: fmi2ValueReference = 10057;
/// `wheel[24].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 24 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL24_SUSPENSION_FORCE: fmi2ValueReference = 10058;
/// `wheel[25].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 25 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL25_SUSPENSION_FORCE: fmi2ValueReference = 10059;
/// `wheel[26].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 26 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL26_SUSPENSION_FORCE: fmi2ValueReference = 10060;
/// `wheel[27].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 27 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL27_SUSPENSION_FORCE: fmi2ValueReference = 10061;
/// `wheel[28].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 28 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL28_SUSPENSION_FORCE: fmi2ValueReference = 10062;
/// `wheel[29].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 29 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL29_SUSPENSION_FORCE: fmi2ValueReference = 10063;
/// `wheel[30].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 30 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL30_SUSPENSION_FORCE: fmi2ValueReference = 10064;
/// `wheel[31].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 31 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL31_SUSPENSION_FORCE: fmi2ValueReference = 10065;
/// `wheel[32].suspension_force` (input Real, N): vehicle.model = 4: force of the outside vehicle on wheelset 32 (its primary suspension's, the static share of the sprung weight included), positive down, finite, |F| <= 1e7 N; 0 for every other model; held constant over each communication step (zero-order hold); its value at initialization enters the static equilibrium and the static wheel load P_w = m_w·g + F (0: the wheelset carries only its own weight)
pub const WT_VR_WHEEL32_SUSPENSION_FORCE: fmi2ValueReference = 10066;
/// `wheel[1].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL1_CONTACT_FORCE: fmi2ValueReference = 20001;
/// `wheel[1].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL1_FORCE_RATIO: fmi2ValueReference = 20002;
/// `wheel[1].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL1_IN_CONTACT: fmi2ValueReference = 20003;
/// `wheel[1].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL1_PENETRATION: fmi2ValueReference = 20004;
/// `wheel[1].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL1_DISPLACEMENT: fmi2ValueReference = 20005;
/// `wheel[1].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL1_POSITION: fmi2ValueReference = 20006;
/// `wheel[1].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL1_RAIL_DISPLACEMENT: fmi2ValueReference = 20007;
/// `wheel[1].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL1_PEAK_CONTACT_FORCE: fmi2ValueReference = 20008;
/// `wheel[1].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL1_PEAK_FORCE_RATIO: fmi2ValueReference = 20009;
/// `wheel[1].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL1_PEAK_TIME: fmi2ValueReference = 20010;
/// `wheel[1].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL1_PEAK_POSITION: fmi2ValueReference = 20011;
/// `wheel[2].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL2_CONTACT_FORCE: fmi2ValueReference = 20012;
/// `wheel[2].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL2_FORCE_RATIO: fmi2ValueReference = 20013;
/// `wheel[2].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL2_IN_CONTACT: fmi2ValueReference = 20014;
/// `wheel[2].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL2_PENETRATION: fmi2ValueReference = 20015;
/// `wheel[2].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL2_DISPLACEMENT: fmi2ValueReference = 20016;
/// `wheel[2].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL2_POSITION: fmi2ValueReference = 20017;
/// `wheel[2].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL2_RAIL_DISPLACEMENT: fmi2ValueReference = 20018;
/// `wheel[2].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL2_PEAK_CONTACT_FORCE: fmi2ValueReference = 20019;
/// `wheel[2].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL2_PEAK_FORCE_RATIO: fmi2ValueReference = 20020;
/// `wheel[2].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL2_PEAK_TIME: fmi2ValueReference = 20021;
/// `wheel[2].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL2_PEAK_POSITION: fmi2ValueReference = 20022;
/// `wheel[3].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL3_CONTACT_FORCE: fmi2ValueReference = 20023;
/// `wheel[3].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL3_FORCE_RATIO: fmi2ValueReference = 20024;
/// `wheel[3].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL3_IN_CONTACT: fmi2ValueReference = 20025;
/// `wheel[3].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL3_PENETRATION: fmi2ValueReference = 20026;
/// `wheel[3].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL3_DISPLACEMENT: fmi2ValueReference = 20027;
/// `wheel[3].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL3_POSITION: fmi2ValueReference = 20028;
/// `wheel[3].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL3_RAIL_DISPLACEMENT: fmi2ValueReference = 20029;
/// `wheel[3].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL3_PEAK_CONTACT_FORCE: fmi2ValueReference = 20030;
/// `wheel[3].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL3_PEAK_FORCE_RATIO: fmi2ValueReference = 20031;
/// `wheel[3].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL3_PEAK_TIME: fmi2ValueReference = 20032;
/// `wheel[3].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL3_PEAK_POSITION: fmi2ValueReference = 20033;
/// `wheel[4].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL4_CONTACT_FORCE: fmi2ValueReference = 20034;
/// `wheel[4].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL4_FORCE_RATIO: fmi2ValueReference = 20035;
/// `wheel[4].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL4_IN_CONTACT: fmi2ValueReference = 20036;
/// `wheel[4].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL4_PENETRATION: fmi2ValueReference = 20037;
/// `wheel[4].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL4_DISPLACEMENT: fmi2ValueReference = 20038;
/// `wheel[4].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL4_POSITION: fmi2ValueReference = 20039;
/// `wheel[4].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL4_RAIL_DISPLACEMENT: fmi2ValueReference = 20040;
/// `wheel[4].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL4_PEAK_CONTACT_FORCE: fmi2ValueReference = 20041;
/// `wheel[4].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL4_PEAK_FORCE_RATIO: fmi2ValueReference = 20042;
/// `wheel[4].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL4_PEAK_TIME: fmi2ValueReference = 20043;
/// `wheel[4].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL4_PEAK_POSITION: fmi2ValueReference = 20044;
/// `wheel[5].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL5_CONTACT_FORCE: fmi2ValueReference = 20045;
/// `wheel[5].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL5_FORCE_RATIO: fmi2ValueReference = 20046;
/// `wheel[5].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL5_IN_CONTACT: fmi2ValueReference = 20047;
/// `wheel[5].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL5_PENETRATION: fmi2ValueReference = 20048;
/// `wheel[5].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL5_DISPLACEMENT: fmi2ValueReference = 20049;
/// `wheel[5].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL5_POSITION: fmi2ValueReference = 20050;
/// `wheel[5].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL5_RAIL_DISPLACEMENT: fmi2ValueReference = 20051;
/// `wheel[5].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL5_PEAK_CONTACT_FORCE: fmi2ValueReference = 20052;
/// `wheel[5].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL5_PEAK_FORCE_RATIO: fmi2ValueReference = 20053;
/// `wheel[5].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL5_PEAK_TIME: fmi2ValueReference = 20054;
/// `wheel[5].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL5_PEAK_POSITION: fmi2ValueReference = 20055;
/// `wheel[6].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL6_CONTACT_FORCE: fmi2ValueReference = 20056;
/// `wheel[6].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL6_FORCE_RATIO: fmi2ValueReference = 20057;
/// `wheel[6].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL6_IN_CONTACT: fmi2ValueReference = 20058;
/// `wheel[6].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL6_PENETRATION: fmi2ValueReference = 20059;
/// `wheel[6].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL6_DISPLACEMENT: fmi2ValueReference = 20060;
/// `wheel[6].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL6_POSITION: fmi2ValueReference = 20061;
/// `wheel[6].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL6_RAIL_DISPLACEMENT: fmi2ValueReference = 20062;
/// `wheel[6].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL6_PEAK_CONTACT_FORCE: fmi2ValueReference = 20063;
/// `wheel[6].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL6_PEAK_FORCE_RATIO: fmi2ValueReference = 20064;
/// `wheel[6].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL6_PEAK_TIME: fmi2ValueReference = 20065;
/// `wheel[6].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL6_PEAK_POSITION: fmi2ValueReference = 20066;
/// `wheel[7].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL7_CONTACT_FORCE: fmi2ValueReference = 20067;
/// `wheel[7].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL7_FORCE_RATIO: fmi2ValueReference = 20068;
/// `wheel[7].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL7_IN_CONTACT: fmi2ValueReference = 20069;
/// `wheel[7].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL7_PENETRATION: fmi2ValueReference = 20070;
/// `wheel[7].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL7_DISPLACEMENT: fmi2ValueReference = 20071;
/// `wheel[7].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL7_POSITION: fmi2ValueReference = 20072;
/// `wheel[7].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL7_RAIL_DISPLACEMENT: fmi2ValueReference = 20073;
/// `wheel[7].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL7_PEAK_CONTACT_FORCE: fmi2ValueReference = 20074;
/// `wheel[7].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL7_PEAK_FORCE_RATIO: fmi2ValueReference = 20075;
/// `wheel[7].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL7_PEAK_TIME: fmi2ValueReference = 20076;
/// `wheel[7].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL7_PEAK_POSITION: fmi2ValueReference = 20077;
/// `wheel[8].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL8_CONTACT_FORCE: fmi2ValueReference = 20078;
/// `wheel[8].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL8_FORCE_RATIO: fmi2ValueReference = 20079;
/// `wheel[8].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL8_IN_CONTACT: fmi2ValueReference = 20080;
/// `wheel[8].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL8_PENETRATION: fmi2ValueReference = 20081;
/// `wheel[8].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL8_DISPLACEMENT: fmi2ValueReference = 20082;
/// `wheel[8].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL8_POSITION: fmi2ValueReference = 20083;
/// `wheel[8].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL8_RAIL_DISPLACEMENT: fmi2ValueReference = 20084;
/// `wheel[8].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL8_PEAK_CONTACT_FORCE: fmi2ValueReference = 20085;
/// `wheel[8].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL8_PEAK_FORCE_RATIO: fmi2ValueReference = 20086;
/// `wheel[8].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL8_PEAK_TIME: fmi2ValueReference = 20087;
/// `wheel[8].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL8_PEAK_POSITION: fmi2ValueReference = 20088;
/// `wheel[9].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL9_CONTACT_FORCE: fmi2ValueReference = 20089;
/// `wheel[9].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL9_FORCE_RATIO: fmi2ValueReference = 20090;
/// `wheel[9].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL9_IN_CONTACT: fmi2ValueReference = 20091;
/// `wheel[9].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL9_PENETRATION: fmi2ValueReference = 20092;
/// `wheel[9].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL9_DISPLACEMENT: fmi2ValueReference = 20093;
/// `wheel[9].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL9_POSITION: fmi2ValueReference = 20094;
/// `wheel[9].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL9_RAIL_DISPLACEMENT: fmi2ValueReference = 20095;
/// `wheel[9].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL9_PEAK_CONTACT_FORCE: fmi2ValueReference = 20096;
/// `wheel[9].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL9_PEAK_FORCE_RATIO: fmi2ValueReference = 20097;
/// `wheel[9].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL9_PEAK_TIME: fmi2ValueReference = 20098;
/// `wheel[9].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL9_PEAK_POSITION: fmi2ValueReference = 20099;
/// `wheel[10].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL10_CONTACT_FORCE: fmi2ValueReference = 20100;
/// `wheel[10].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL10_FORCE_RATIO: fmi2ValueReference = 20101;
/// `wheel[10].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL10_IN_CONTACT: fmi2ValueReference = 20102;
/// `wheel[10].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL10_PENETRATION: fmi2ValueReference = 20103;
/// `wheel[10].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL10_DISPLACEMENT: fmi2ValueReference = 20104;
/// `wheel[10].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL10_POSITION: fmi2ValueReference = 20105;
/// `wheel[10].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL10_RAIL_DISPLACEMENT: fmi2ValueReference = 20106;
/// `wheel[10].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL10_PEAK_CONTACT_FORCE: fmi2ValueReference = 20107;
/// `wheel[10].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL10_PEAK_FORCE_RATIO: fmi2ValueReference = 20108;
/// `wheel[10].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL10_PEAK_TIME: fmi2ValueReference = 20109;
/// `wheel[10].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL10_PEAK_POSITION: fmi2ValueReference = 20110;
/// `wheel[11].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL11_CONTACT_FORCE: fmi2ValueReference = 20111;
/// `wheel[11].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL11_FORCE_RATIO: fmi2ValueReference = 20112;
/// `wheel[11].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL11_IN_CONTACT: fmi2ValueReference = 20113;
/// `wheel[11].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL11_PENETRATION: fmi2ValueReference = 20114;
/// `wheel[11].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL11_DISPLACEMENT: fmi2ValueReference = 20115;
/// `wheel[11].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL11_POSITION: fmi2ValueReference = 20116;
/// `wheel[11].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL11_RAIL_DISPLACEMENT: fmi2ValueReference = 20117;
/// `wheel[11].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL11_PEAK_CONTACT_FORCE: fmi2ValueReference = 20118;
/// `wheel[11].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL11_PEAK_FORCE_RATIO: fmi2ValueReference = 20119;
/// `wheel[11].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL11_PEAK_TIME: fmi2ValueReference = 20120;
/// `wheel[11].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL11_PEAK_POSITION: fmi2ValueReference = 20121;
/// `wheel[12].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL12_CONTACT_FORCE: fmi2ValueReference = 20122;
/// `wheel[12].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL12_FORCE_RATIO: fmi2ValueReference = 20123;
/// `wheel[12].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL12_IN_CONTACT: fmi2ValueReference = 20124;
/// `wheel[12].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL12_PENETRATION: fmi2ValueReference = 20125;
/// `wheel[12].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL12_DISPLACEMENT: fmi2ValueReference = 20126;
/// `wheel[12].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL12_POSITION: fmi2ValueReference = 20127;
/// `wheel[12].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL12_RAIL_DISPLACEMENT: fmi2ValueReference = 20128;
/// `wheel[12].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL12_PEAK_CONTACT_FORCE: fmi2ValueReference = 20129;
/// `wheel[12].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL12_PEAK_FORCE_RATIO: fmi2ValueReference = 20130;
/// `wheel[12].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL12_PEAK_TIME: fmi2ValueReference = 20131;
/// `wheel[12].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL12_PEAK_POSITION: fmi2ValueReference = 20132;
/// `wheel[13].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL13_CONTACT_FORCE: fmi2ValueReference = 20133;
/// `wheel[13].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL13_FORCE_RATIO: fmi2ValueReference = 20134;
/// `wheel[13].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL13_IN_CONTACT: fmi2ValueReference = 20135;
/// `wheel[13].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL13_PENETRATION: fmi2ValueReference = 20136;
/// `wheel[13].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL13_DISPLACEMENT: fmi2ValueReference = 20137;
/// `wheel[13].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL13_POSITION: fmi2ValueReference = 20138;
/// `wheel[13].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL13_RAIL_DISPLACEMENT: fmi2ValueReference = 20139;
/// `wheel[13].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL13_PEAK_CONTACT_FORCE: fmi2ValueReference = 20140;
/// `wheel[13].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL13_PEAK_FORCE_RATIO: fmi2ValueReference = 20141;
/// `wheel[13].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL13_PEAK_TIME: fmi2ValueReference = 20142;
/// `wheel[13].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL13_PEAK_POSITION: fmi2ValueReference = 20143;
/// `wheel[14].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL14_CONTACT_FORCE: fmi2ValueReference = 20144;
/// `wheel[14].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL14_FORCE_RATIO: fmi2ValueReference = 20145;
/// `wheel[14].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL14_IN_CONTACT: fmi2ValueReference = 20146;
/// `wheel[14].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL14_PENETRATION: fmi2ValueReference = 20147;
/// `wheel[14].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL14_DISPLACEMENT: fmi2ValueReference = 20148;
/// `wheel[14].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL14_POSITION: fmi2ValueReference = 20149;
/// `wheel[14].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL14_RAIL_DISPLACEMENT: fmi2ValueReference = 20150;
/// `wheel[14].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL14_PEAK_CONTACT_FORCE: fmi2ValueReference = 20151;
/// `wheel[14].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL14_PEAK_FORCE_RATIO: fmi2ValueReference = 20152;
/// `wheel[14].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL14_PEAK_TIME: fmi2ValueReference = 20153;
/// `wheel[14].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL14_PEAK_POSITION: fmi2ValueReference = 20154;
/// `wheel[15].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL15_CONTACT_FORCE: fmi2ValueReference = 20155;
/// `wheel[15].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL15_FORCE_RATIO: fmi2ValueReference = 20156;
/// `wheel[15].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL15_IN_CONTACT: fmi2ValueReference = 20157;
/// `wheel[15].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL15_PENETRATION: fmi2ValueReference = 20158;
/// `wheel[15].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL15_DISPLACEMENT: fmi2ValueReference = 20159;
/// `wheel[15].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL15_POSITION: fmi2ValueReference = 20160;
/// `wheel[15].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL15_RAIL_DISPLACEMENT: fmi2ValueReference = 20161;
/// `wheel[15].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL15_PEAK_CONTACT_FORCE: fmi2ValueReference = 20162;
/// `wheel[15].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL15_PEAK_FORCE_RATIO: fmi2ValueReference = 20163;
/// `wheel[15].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL15_PEAK_TIME: fmi2ValueReference = 20164;
/// `wheel[15].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL15_PEAK_POSITION: fmi2ValueReference = 20165;
/// `wheel[16].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL16_CONTACT_FORCE: fmi2ValueReference = 20166;
/// `wheel[16].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL16_FORCE_RATIO: fmi2ValueReference = 20167;
/// `wheel[16].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL16_IN_CONTACT: fmi2ValueReference = 20168;
/// `wheel[16].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL16_PENETRATION: fmi2ValueReference = 20169;
/// `wheel[16].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL16_DISPLACEMENT: fmi2ValueReference = 20170;
/// `wheel[16].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL16_POSITION: fmi2ValueReference = 20171;
/// `wheel[16].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL16_RAIL_DISPLACEMENT: fmi2ValueReference = 20172;
/// `wheel[16].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL16_PEAK_CONTACT_FORCE: fmi2ValueReference = 20173;
/// `wheel[16].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL16_PEAK_FORCE_RATIO: fmi2ValueReference = 20174;
/// `wheel[16].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL16_PEAK_TIME: fmi2ValueReference = 20175;
/// `wheel[16].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL16_PEAK_POSITION: fmi2ValueReference = 20176;
/// `wheel[17].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL17_CONTACT_FORCE: fmi2ValueReference = 20177;
/// `wheel[17].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL17_FORCE_RATIO: fmi2ValueReference = 20178;
/// `wheel[17].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL17_IN_CONTACT: fmi2ValueReference = 20179;
/// `wheel[17].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL17_PENETRATION: fmi2ValueReference = 20180;
/// `wheel[17].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL17_DISPLACEMENT: fmi2ValueReference = 20181;
/// `wheel[17].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL17_POSITION: fmi2ValueReference = 20182;
/// `wheel[17].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL17_RAIL_DISPLACEMENT: fmi2ValueReference = 20183;
/// `wheel[17].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL17_PEAK_CONTACT_FORCE: fmi2ValueReference = 20184;
/// `wheel[17].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL17_PEAK_FORCE_RATIO: fmi2ValueReference = 20185;
/// `wheel[17].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL17_PEAK_TIME: fmi2ValueReference = 20186;
/// `wheel[17].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL17_PEAK_POSITION: fmi2ValueReference = 20187;
/// `wheel[18].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL18_CONTACT_FORCE: fmi2ValueReference = 20188;
/// `wheel[18].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL18_FORCE_RATIO: fmi2ValueReference = 20189;
/// `wheel[18].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL18_IN_CONTACT: fmi2ValueReference = 20190;
/// `wheel[18].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL18_PENETRATION: fmi2ValueReference = 20191;
/// `wheel[18].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL18_DISPLACEMENT: fmi2ValueReference = 20192;
/// `wheel[18].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL18_POSITION: fmi2ValueReference = 20193;
/// `wheel[18].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL18_RAIL_DISPLACEMENT: fmi2ValueReference = 20194;
/// `wheel[18].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL18_PEAK_CONTACT_FORCE: fmi2ValueReference = 20195;
/// `wheel[18].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL18_PEAK_FORCE_RATIO: fmi2ValueReference = 20196;
/// `wheel[18].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL18_PEAK_TIME: fmi2ValueReference = 20197;
/// `wheel[18].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL18_PEAK_POSITION: fmi2ValueReference = 20198;
/// `wheel[19].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL19_CONTACT_FORCE: fmi2ValueReference = 20199;
/// `wheel[19].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL19_FORCE_RATIO: fmi2ValueReference = 20200;
/// `wheel[19].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL19_IN_CONTACT: fmi2ValueReference = 20201;
/// `wheel[19].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL19_PENETRATION: fmi2ValueReference = 20202;
/// `wheel[19].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL19_DISPLACEMENT: fmi2ValueReference = 20203;
/// `wheel[19].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL19_POSITION: fmi2ValueReference = 20204;
/// `wheel[19].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL19_RAIL_DISPLACEMENT: fmi2ValueReference = 20205;
/// `wheel[19].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL19_PEAK_CONTACT_FORCE: fmi2ValueReference = 20206;
/// `wheel[19].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL19_PEAK_FORCE_RATIO: fmi2ValueReference = 20207;
/// `wheel[19].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL19_PEAK_TIME: fmi2ValueReference = 20208;
/// `wheel[19].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL19_PEAK_POSITION: fmi2ValueReference = 20209;
/// `wheel[20].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL20_CONTACT_FORCE: fmi2ValueReference = 20210;
/// `wheel[20].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL20_FORCE_RATIO: fmi2ValueReference = 20211;
/// `wheel[20].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL20_IN_CONTACT: fmi2ValueReference = 20212;
/// `wheel[20].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL20_PENETRATION: fmi2ValueReference = 20213;
/// `wheel[20].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL20_DISPLACEMENT: fmi2ValueReference = 20214;
/// `wheel[20].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL20_POSITION: fmi2ValueReference = 20215;
/// `wheel[20].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL20_RAIL_DISPLACEMENT: fmi2ValueReference = 20216;
/// `wheel[20].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL20_PEAK_CONTACT_FORCE: fmi2ValueReference = 20217;
/// `wheel[20].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL20_PEAK_FORCE_RATIO: fmi2ValueReference = 20218;
/// `wheel[20].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL20_PEAK_TIME: fmi2ValueReference = 20219;
/// `wheel[20].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL20_PEAK_POSITION: fmi2ValueReference = 20220;
/// `wheel[21].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL21_CONTACT_FORCE: fmi2ValueReference = 20221;
/// `wheel[21].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL21_FORCE_RATIO: fmi2ValueReference = 20222;
/// `wheel[21].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL21_IN_CONTACT: fmi2ValueReference = 20223;
/// `wheel[21].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL21_PENETRATION: fmi2ValueReference = 20224;
/// `wheel[21].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL21_DISPLACEMENT: fmi2ValueReference = 20225;
/// `wheel[21].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL21_POSITION: fmi2ValueReference = 20226;
/// `wheel[21].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL21_RAIL_DISPLACEMENT: fmi2ValueReference = 20227;
/// `wheel[21].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL21_PEAK_CONTACT_FORCE: fmi2ValueReference = 20228;
/// `wheel[21].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL21_PEAK_FORCE_RATIO: fmi2ValueReference = 20229;
/// `wheel[21].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL21_PEAK_TIME: fmi2ValueReference = 20230;
/// `wheel[21].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL21_PEAK_POSITION: fmi2ValueReference = 20231;
/// `wheel[22].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL22_CONTACT_FORCE: fmi2ValueReference = 20232;
/// `wheel[22].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL22_FORCE_RATIO: fmi2ValueReference = 20233;
/// `wheel[22].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL22_IN_CONTACT: fmi2ValueReference = 20234;
/// `wheel[22].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL22_PENETRATION: fmi2ValueReference = 20235;
/// `wheel[22].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL22_DISPLACEMENT: fmi2ValueReference = 20236;
/// `wheel[22].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL22_POSITION: fmi2ValueReference = 20237;
/// `wheel[22].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL22_RAIL_DISPLACEMENT: fmi2ValueReference = 20238;
/// `wheel[22].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL22_PEAK_CONTACT_FORCE: fmi2ValueReference = 20239;
/// `wheel[22].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL22_PEAK_FORCE_RATIO: fmi2ValueReference = 20240;
/// `wheel[22].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL22_PEAK_TIME: fmi2ValueReference = 20241;
/// `wheel[22].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL22_PEAK_POSITION: fmi2ValueReference = 20242;
/// `wheel[23].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL23_CONTACT_FORCE: fmi2ValueReference = 20243;
/// `wheel[23].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL23_FORCE_RATIO: fmi2ValueReference = 20244;
/// `wheel[23].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL23_IN_CONTACT: fmi2ValueReference = 20245;
/// `wheel[23].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL23_PENETRATION: fmi2ValueReference = 20246;
/// `wheel[23].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL23_DISPLACEMENT: fmi2ValueReference = 20247;
/// `wheel[23].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL23_POSITION: fmi2ValueReference = 20248;
/// `wheel[23].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL23_RAIL_DISPLACEMENT: fmi2ValueReference = 20249;
/// `wheel[23].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL23_PEAK_CONTACT_FORCE: fmi2ValueReference = 20250;
/// `wheel[23].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL23_PEAK_FORCE_RATIO: fmi2ValueReference = 20251;
/// `wheel[23].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL23_PEAK_TIME: fmi2ValueReference = 20252;
/// `wheel[23].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL23_PEAK_POSITION: fmi2ValueReference = 20253;
/// `wheel[24].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL24_CONTACT_FORCE: fmi2ValueReference = 20254;
/// `wheel[24].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL24_FORCE_RATIO: fmi2ValueReference = 20255;
/// `wheel[24].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL24_IN_CONTACT: fmi2ValueReference = 20256;
/// `wheel[24].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL24_PENETRATION: fmi2ValueReference = 20257;
/// `wheel[24].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL24_DISPLACEMENT: fmi2ValueReference = 20258;
/// `wheel[24].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL24_POSITION: fmi2ValueReference = 20259;
/// `wheel[24].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL24_RAIL_DISPLACEMENT: fmi2ValueReference = 20260;
/// `wheel[24].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL24_PEAK_CONTACT_FORCE: fmi2ValueReference = 20261;
/// `wheel[24].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL24_PEAK_FORCE_RATIO: fmi2ValueReference = 20262;
/// `wheel[24].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL24_PEAK_TIME: fmi2ValueReference = 20263;
/// `wheel[24].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL24_PEAK_POSITION: fmi2ValueReference = 20264;
/// `wheel[25].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL25_CONTACT_FORCE: fmi2ValueReference = 20265;
/// `wheel[25].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL25_FORCE_RATIO: fmi2ValueReference = 20266;
/// `wheel[25].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL25_IN_CONTACT: fmi2ValueReference = 20267;
/// `wheel[25].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL25_PENETRATION: fmi2ValueReference = 20268;
/// `wheel[25].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL25_DISPLACEMENT: fmi2ValueReference = 20269;
/// `wheel[25].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL25_POSITION: fmi2ValueReference = 20270;
/// `wheel[25].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL25_RAIL_DISPLACEMENT: fmi2ValueReference = 20271;
/// `wheel[25].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL25_PEAK_CONTACT_FORCE: fmi2ValueReference = 20272;
/// `wheel[25].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL25_PEAK_FORCE_RATIO: fmi2ValueReference = 20273;
/// `wheel[25].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL25_PEAK_TIME: fmi2ValueReference = 20274;
/// `wheel[25].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL25_PEAK_POSITION: fmi2ValueReference = 20275;
/// `wheel[26].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL26_CONTACT_FORCE: fmi2ValueReference = 20276;
/// `wheel[26].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL26_FORCE_RATIO: fmi2ValueReference = 20277;
/// `wheel[26].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL26_IN_CONTACT: fmi2ValueReference = 20278;
/// `wheel[26].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL26_PENETRATION: fmi2ValueReference = 20279;
/// `wheel[26].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL26_DISPLACEMENT: fmi2ValueReference = 20280;
/// `wheel[26].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL26_POSITION: fmi2ValueReference = 20281;
/// `wheel[26].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL26_RAIL_DISPLACEMENT: fmi2ValueReference = 20282;
/// `wheel[26].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL26_PEAK_CONTACT_FORCE: fmi2ValueReference = 20283;
/// `wheel[26].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL26_PEAK_FORCE_RATIO: fmi2ValueReference = 20284;
/// `wheel[26].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL26_PEAK_TIME: fmi2ValueReference = 20285;
/// `wheel[26].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL26_PEAK_POSITION: fmi2ValueReference = 20286;
/// `wheel[27].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL27_CONTACT_FORCE: fmi2ValueReference = 20287;
/// `wheel[27].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL27_FORCE_RATIO: fmi2ValueReference = 20288;
/// `wheel[27].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL27_IN_CONTACT: fmi2ValueReference = 20289;
/// `wheel[27].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL27_PENETRATION: fmi2ValueReference = 20290;
/// `wheel[27].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL27_DISPLACEMENT: fmi2ValueReference = 20291;
/// `wheel[27].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL27_POSITION: fmi2ValueReference = 20292;
/// `wheel[27].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL27_RAIL_DISPLACEMENT: fmi2ValueReference = 20293;
/// `wheel[27].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL27_PEAK_CONTACT_FORCE: fmi2ValueReference = 20294;
/// `wheel[27].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL27_PEAK_FORCE_RATIO: fmi2ValueReference = 20295;
/// `wheel[27].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL27_PEAK_TIME: fmi2ValueReference = 20296;
/// `wheel[27].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL27_PEAK_POSITION: fmi2ValueReference = 20297;
/// `wheel[28].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL28_CONTACT_FORCE: fmi2ValueReference = 20298;
/// `wheel[28].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL28_FORCE_RATIO: fmi2ValueReference = 20299;
/// `wheel[28].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL28_IN_CONTACT: fmi2ValueReference = 20300;
/// `wheel[28].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL28_PENETRATION: fmi2ValueReference = 20301;
/// `wheel[28].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL28_DISPLACEMENT: fmi2ValueReference = 20302;
/// `wheel[28].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL28_POSITION: fmi2ValueReference = 20303;
/// `wheel[28].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL28_RAIL_DISPLACEMENT: fmi2ValueReference = 20304;
/// `wheel[28].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL28_PEAK_CONTACT_FORCE: fmi2ValueReference = 20305;
/// `wheel[28].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL28_PEAK_FORCE_RATIO: fmi2ValueReference = 20306;
/// `wheel[28].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL28_PEAK_TIME: fmi2ValueReference = 20307;
/// `wheel[28].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL28_PEAK_POSITION: fmi2ValueReference = 20308;
/// `wheel[29].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL29_CONTACT_FORCE: fmi2ValueReference = 20309;
/// `wheel[29].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL29_FORCE_RATIO: fmi2ValueReference = 20310;
/// `wheel[29].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL29_IN_CONTACT: fmi2ValueReference = 20311;
/// `wheel[29].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL29_PENETRATION: fmi2ValueReference = 20312;
/// `wheel[29].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL29_DISPLACEMENT: fmi2ValueReference = 20313;
/// `wheel[29].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL29_POSITION: fmi2ValueReference = 20314;
/// `wheel[29].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL29_RAIL_DISPLACEMENT: fmi2ValueReference = 20315;
/// `wheel[29].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL29_PEAK_CONTACT_FORCE: fmi2ValueReference = 20316;
/// `wheel[29].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL29_PEAK_FORCE_RATIO: fmi2ValueReference = 20317;
/// `wheel[29].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL29_PEAK_TIME: fmi2ValueReference = 20318;
/// `wheel[29].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL29_PEAK_POSITION: fmi2ValueReference = 20319;
/// `wheel[30].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL30_CONTACT_FORCE: fmi2ValueReference = 20320;
/// `wheel[30].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL30_FORCE_RATIO: fmi2ValueReference = 20321;
/// `wheel[30].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL30_IN_CONTACT: fmi2ValueReference = 20322;
/// `wheel[30].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL30_PENETRATION: fmi2ValueReference = 20323;
/// `wheel[30].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL30_DISPLACEMENT: fmi2ValueReference = 20324;
/// `wheel[30].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL30_POSITION: fmi2ValueReference = 20325;
/// `wheel[30].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL30_RAIL_DISPLACEMENT: fmi2ValueReference = 20326;
/// `wheel[30].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL30_PEAK_CONTACT_FORCE: fmi2ValueReference = 20327;
/// `wheel[30].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL30_PEAK_FORCE_RATIO: fmi2ValueReference = 20328;
/// `wheel[30].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL30_PEAK_TIME: fmi2ValueReference = 20329;
/// `wheel[30].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL30_PEAK_POSITION: fmi2ValueReference = 20330;
/// `wheel[31].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL31_CONTACT_FORCE: fmi2ValueReference = 20331;
/// `wheel[31].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL31_FORCE_RATIO: fmi2ValueReference = 20332;
/// `wheel[31].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL31_IN_CONTACT: fmi2ValueReference = 20333;
/// `wheel[31].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL31_PENETRATION: fmi2ValueReference = 20334;
/// `wheel[31].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL31_DISPLACEMENT: fmi2ValueReference = 20335;
/// `wheel[31].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL31_POSITION: fmi2ValueReference = 20336;
/// `wheel[31].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL31_RAIL_DISPLACEMENT: fmi2ValueReference = 20337;
/// `wheel[31].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL31_PEAK_CONTACT_FORCE: fmi2ValueReference = 20338;
/// `wheel[31].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL31_PEAK_FORCE_RATIO: fmi2ValueReference = 20339;
/// `wheel[31].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL31_PEAK_TIME: fmi2ValueReference = 20340;
/// `wheel[31].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL31_PEAK_POSITION: fmi2ValueReference = 20341;
/// `wheel[32].contact_force` (output Real, N): total wheel-rail contact force F_c, compression positive
pub const WT_VR_WHEEL32_CONTACT_FORCE: fmi2ValueReference = 20342;
/// `wheel[32].force_ratio` (output Real, 1): dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)
pub const WT_VR_WHEEL32_FORCE_RATIO: fmi2ValueReference = 20343;
/// `wheel[32].in_contact` (output Boolean): true while the wheel carries load (false: loss of contact)
pub const WT_VR_WHEEL32_IN_CONTACT: fmi2ValueReference = 20344;
/// `wheel[32].penetration` (output Real, m): largest wheel-rail penetration over the contact patch (negative when separated)
pub const WT_VR_WHEEL32_PENETRATION: fmi2ValueReference = 20345;
/// `wheel[32].displacement` (output Real, m): wheel centre displacement z_w, downward positive
pub const WT_VR_WHEEL32_DISPLACEMENT: fmi2ValueReference = 20346;
/// `wheel[32].position` (output Real, m): position of the contact point along the rail x_c
pub const WT_VR_WHEEL32_POSITION: fmi2ValueReference = 20347;
/// `wheel[32].rail_displacement` (output Real, m): rail displacement under the wheel, downward positive
pub const WT_VR_WHEEL32_RAIL_DISPLACEMENT: fmi2ValueReference = 20348;
/// `wheel[32].peak_contact_force` (output Real, N): largest contact force so far, located inside the integration steps
pub const WT_VR_WHEEL32_PEAK_CONTACT_FORCE: fmi2ValueReference = 20349;
/// `wheel[32].peak_force_ratio` (output Real, 1): largest contact force so far over P_w (the static wheel load with body.external_force at initialization)
pub const WT_VR_WHEEL32_PEAK_FORCE_RATIO: fmi2ValueReference = 20350;
/// `wheel[32].peak_time` (output Real, s): time of the largest contact force so far
pub const WT_VR_WHEEL32_PEAK_TIME: fmi2ValueReference = 20351;
/// `wheel[32].peak_position` (output Real, m): position of the contact point along the rail at the largest contact force so far
pub const WT_VR_WHEEL32_PEAK_POSITION: fmi2ValueReference = 20352;
/// `rail.observed_displacement` (output Real, m): rail displacement at the observation point x_obs, downward positive
pub const WT_VR_RAIL_OBSERVED_DISPLACEMENT: fmi2ValueReference = 20353;
/// `sleeper.observed_displacement` (output Real, m): displacement of the sleeper nearest x_obs, downward positive
pub const WT_VR_SLEEPER_OBSERVED_DISPLACEMENT: fmi2ValueReference = 20354;
/// `railpad.observed_force` (output Real, N): rail pad force at the sleeper nearest x_obs, compression positive
pub const WT_VR_RAILPAD_OBSERVED_FORCE: fmi2ValueReference = 20355;
/// `bogie[1].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE1_DISPLACEMENT: fmi2ValueReference = 20356;
/// `bogie[1].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE1_PITCH: fmi2ValueReference = 20357;
/// `bogie[2].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE2_DISPLACEMENT: fmi2ValueReference = 20358;
/// `bogie[2].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE2_PITCH: fmi2ValueReference = 20359;
/// `bogie[3].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE3_DISPLACEMENT: fmi2ValueReference = 20360;
/// `bogie[3].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE3_PITCH: fmi2ValueReference = 20361;
/// `bogie[4].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE4_DISPLACEMENT: fmi2ValueReference = 20362;
/// `bogie[4].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE4_PITCH: fmi2ValueReference = 20363;
/// `bogie[5].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE5_DISPLACEMENT: fmi2ValueReference = 20364;
/// `bogie[5].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE5_PITCH: fmi2ValueReference = 20365;
/// `bogie[6].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE6_DISPLACEMENT: fmi2ValueReference = 20366;
/// `bogie[6].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE6_PITCH: fmi2ValueReference = 20367;
/// `bogie[7].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE7_DISPLACEMENT: fmi2ValueReference = 20368;
/// `bogie[7].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE7_PITCH: fmi2ValueReference = 20369;
/// `bogie[8].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE8_DISPLACEMENT: fmi2ValueReference = 20370;
/// `bogie[8].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE8_PITCH: fmi2ValueReference = 20371;
/// `bogie[9].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE9_DISPLACEMENT: fmi2ValueReference = 20372;
/// `bogie[9].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE9_PITCH: fmi2ValueReference = 20373;
/// `bogie[10].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE10_DISPLACEMENT: fmi2ValueReference = 20374;
/// `bogie[10].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE10_PITCH: fmi2ValueReference = 20375;
/// `bogie[11].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE11_DISPLACEMENT: fmi2ValueReference = 20376;
/// `bogie[11].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE11_PITCH: fmi2ValueReference = 20377;
/// `bogie[12].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE12_DISPLACEMENT: fmi2ValueReference = 20378;
/// `bogie[12].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE12_PITCH: fmi2ValueReference = 20379;
/// `bogie[13].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE13_DISPLACEMENT: fmi2ValueReference = 20380;
/// `bogie[13].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE13_PITCH: fmi2ValueReference = 20381;
/// `bogie[14].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE14_DISPLACEMENT: fmi2ValueReference = 20382;
/// `bogie[14].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE14_PITCH: fmi2ValueReference = 20383;
/// `bogie[15].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE15_DISPLACEMENT: fmi2ValueReference = 20384;
/// `bogie[15].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE15_PITCH: fmi2ValueReference = 20385;
/// `bogie[16].displacement` (output Real, m): bogie bounce z_t, downward positive
pub const WT_VR_BOGIE16_DISPLACEMENT: fmi2ValueReference = 20386;
/// `bogie[16].pitch` (output Real, rad): bogie pitch beta_t, positive when the front end goes down
pub const WT_VR_BOGIE16_PITCH: fmi2ValueReference = 20387;
/// `body[1].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY1_DISPLACEMENT: fmi2ValueReference = 20388;
/// `body[1].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY1_PITCH: fmi2ValueReference = 20389;
/// `body[2].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY2_DISPLACEMENT: fmi2ValueReference = 20390;
/// `body[2].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY2_PITCH: fmi2ValueReference = 20391;
/// `body[3].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY3_DISPLACEMENT: fmi2ValueReference = 20392;
/// `body[3].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY3_PITCH: fmi2ValueReference = 20393;
/// `body[4].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY4_DISPLACEMENT: fmi2ValueReference = 20394;
/// `body[4].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY4_PITCH: fmi2ValueReference = 20395;
/// `body[5].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY5_DISPLACEMENT: fmi2ValueReference = 20396;
/// `body[5].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY5_PITCH: fmi2ValueReference = 20397;
/// `body[6].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY6_DISPLACEMENT: fmi2ValueReference = 20398;
/// `body[6].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY6_PITCH: fmi2ValueReference = 20399;
/// `body[7].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY7_DISPLACEMENT: fmi2ValueReference = 20400;
/// `body[7].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY7_PITCH: fmi2ValueReference = 20401;
/// `body[8].displacement` (output Real, m): car body bounce z_c, downward positive
pub const WT_VR_BODY8_DISPLACEMENT: fmi2ValueReference = 20402;
/// `body[8].pitch` (output Real, rad): car body pitch beta_c, positive when the front end goes down (0 for the half car)
pub const WT_VR_BODY8_PITCH: fmi2ValueReference = 20403;
/// `sensor[1].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR1_RAIL_DISPLACEMENT: fmi2ValueReference = 20404;
/// `sensor[1].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR1_RAIL_ACCELERATION: fmi2ValueReference = 20405;
/// `sensor[1].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR1_RAILPAD_FORCE: fmi2ValueReference = 20406;
/// `sensor[1].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR1_COVERED: fmi2ValueReference = 20407;
/// `sensor[2].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR2_RAIL_DISPLACEMENT: fmi2ValueReference = 20408;
/// `sensor[2].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR2_RAIL_ACCELERATION: fmi2ValueReference = 20409;
/// `sensor[2].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR2_RAILPAD_FORCE: fmi2ValueReference = 20410;
/// `sensor[2].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR2_COVERED: fmi2ValueReference = 20411;
/// `sensor[3].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR3_RAIL_DISPLACEMENT: fmi2ValueReference = 20412;
/// `sensor[3].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR3_RAIL_ACCELERATION: fmi2ValueReference = 20413;
/// `sensor[3].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR3_RAILPAD_FORCE: fmi2ValueReference = 20414;
/// `sensor[3].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR3_COVERED: fmi2ValueReference = 20415;
/// `sensor[4].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR4_RAIL_DISPLACEMENT: fmi2ValueReference = 20416;
/// `sensor[4].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR4_RAIL_ACCELERATION: fmi2ValueReference = 20417;
/// `sensor[4].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR4_RAILPAD_FORCE: fmi2ValueReference = 20418;
/// `sensor[4].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR4_COVERED: fmi2ValueReference = 20419;
/// `sensor[5].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR5_RAIL_DISPLACEMENT: fmi2ValueReference = 20420;
/// `sensor[5].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR5_RAIL_ACCELERATION: fmi2ValueReference = 20421;
/// `sensor[5].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR5_RAILPAD_FORCE: fmi2ValueReference = 20422;
/// `sensor[5].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR5_COVERED: fmi2ValueReference = 20423;
/// `sensor[6].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR6_RAIL_DISPLACEMENT: fmi2ValueReference = 20424;
/// `sensor[6].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR6_RAIL_ACCELERATION: fmi2ValueReference = 20425;
/// `sensor[6].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR6_RAILPAD_FORCE: fmi2ValueReference = 20426;
/// `sensor[6].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR6_COVERED: fmi2ValueReference = 20427;
/// `sensor[7].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR7_RAIL_DISPLACEMENT: fmi2ValueReference = 20428;
/// `sensor[7].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR7_RAIL_ACCELERATION: fmi2ValueReference = 20429;
/// `sensor[7].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR7_RAILPAD_FORCE: fmi2ValueReference = 20430;
/// `sensor[7].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR7_COVERED: fmi2ValueReference = 20431;
/// `sensor[8].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR8_RAIL_DISPLACEMENT: fmi2ValueReference = 20432;
/// `sensor[8].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR8_RAIL_ACCELERATION: fmi2ValueReference = 20433;
/// `sensor[8].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR8_RAILPAD_FORCE: fmi2ValueReference = 20434;
/// `sensor[8].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR8_COVERED: fmi2ValueReference = 20435;
/// `sensor[9].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR9_RAIL_DISPLACEMENT: fmi2ValueReference = 20436;
/// `sensor[9].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR9_RAIL_ACCELERATION: fmi2ValueReference = 20437;
/// `sensor[9].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR9_RAILPAD_FORCE: fmi2ValueReference = 20438;
/// `sensor[9].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR9_COVERED: fmi2ValueReference = 20439;
/// `sensor[10].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR10_RAIL_DISPLACEMENT: fmi2ValueReference = 20440;
/// `sensor[10].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR10_RAIL_ACCELERATION: fmi2ValueReference = 20441;
/// `sensor[10].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR10_RAILPAD_FORCE: fmi2ValueReference = 20442;
/// `sensor[10].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR10_COVERED: fmi2ValueReference = 20443;
/// `sensor[11].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR11_RAIL_DISPLACEMENT: fmi2ValueReference = 20444;
/// `sensor[11].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR11_RAIL_ACCELERATION: fmi2ValueReference = 20445;
/// `sensor[11].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR11_RAILPAD_FORCE: fmi2ValueReference = 20446;
/// `sensor[11].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR11_COVERED: fmi2ValueReference = 20447;
/// `sensor[12].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR12_RAIL_DISPLACEMENT: fmi2ValueReference = 20448;
/// `sensor[12].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR12_RAIL_ACCELERATION: fmi2ValueReference = 20449;
/// `sensor[12].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR12_RAILPAD_FORCE: fmi2ValueReference = 20450;
/// `sensor[12].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR12_COVERED: fmi2ValueReference = 20451;
/// `sensor[13].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR13_RAIL_DISPLACEMENT: fmi2ValueReference = 20452;
/// `sensor[13].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR13_RAIL_ACCELERATION: fmi2ValueReference = 20453;
/// `sensor[13].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR13_RAILPAD_FORCE: fmi2ValueReference = 20454;
/// `sensor[13].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR13_COVERED: fmi2ValueReference = 20455;
/// `sensor[14].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR14_RAIL_DISPLACEMENT: fmi2ValueReference = 20456;
/// `sensor[14].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR14_RAIL_ACCELERATION: fmi2ValueReference = 20457;
/// `sensor[14].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR14_RAILPAD_FORCE: fmi2ValueReference = 20458;
/// `sensor[14].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR14_COVERED: fmi2ValueReference = 20459;
/// `sensor[15].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR15_RAIL_DISPLACEMENT: fmi2ValueReference = 20460;
/// `sensor[15].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR15_RAIL_ACCELERATION: fmi2ValueReference = 20461;
/// `sensor[15].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR15_RAILPAD_FORCE: fmi2ValueReference = 20462;
/// `sensor[15].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR15_COVERED: fmi2ValueReference = 20463;
/// `sensor[16].rail_displacement` (output Real, m): rail displacement at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR16_RAIL_DISPLACEMENT: fmi2ValueReference = 20464;
/// `sensor[16].rail_acceleration` (output Real, m/s2): rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)
pub const WT_VR_SENSOR16_RAIL_ACCELERATION: fmi2ValueReference = 20465;
/// `sensor[16].railpad_force` (output Real, N): rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)
pub const WT_VR_SENSOR16_RAILPAD_FORCE: fmi2ValueReference = 20466;
/// `sensor[16].covered` (output Boolean): true while the modelled track covers the sensor (see sensor[k].position)
pub const WT_VR_SENSOR16_COVERED: fmi2ValueReference = 20467;
/// `wheel[1].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL1_ACCELERATION: fmi2ValueReference = 20468;
/// `wheel[2].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL2_ACCELERATION: fmi2ValueReference = 20469;
/// `wheel[3].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL3_ACCELERATION: fmi2ValueReference = 20470;
/// `wheel[4].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL4_ACCELERATION: fmi2ValueReference = 20471;
/// `wheel[5].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL5_ACCELERATION: fmi2ValueReference = 20472;
/// `wheel[6].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL6_ACCELERATION: fmi2ValueReference = 20473;
/// `wheel[7].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL7_ACCELERATION: fmi2ValueReference = 20474;
/// `wheel[8].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL8_ACCELERATION: fmi2ValueReference = 20475;
/// `wheel[9].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL9_ACCELERATION: fmi2ValueReference = 20476;
/// `wheel[10].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL10_ACCELERATION: fmi2ValueReference = 20477;
/// `wheel[11].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL11_ACCELERATION: fmi2ValueReference = 20478;
/// `wheel[12].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL12_ACCELERATION: fmi2ValueReference = 20479;
/// `wheel[13].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL13_ACCELERATION: fmi2ValueReference = 20480;
/// `wheel[14].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL14_ACCELERATION: fmi2ValueReference = 20481;
/// `wheel[15].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL15_ACCELERATION: fmi2ValueReference = 20482;
/// `wheel[16].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL16_ACCELERATION: fmi2ValueReference = 20483;
/// `wheel[17].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL17_ACCELERATION: fmi2ValueReference = 20484;
/// `wheel[18].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL18_ACCELERATION: fmi2ValueReference = 20485;
/// `wheel[19].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL19_ACCELERATION: fmi2ValueReference = 20486;
/// `wheel[20].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL20_ACCELERATION: fmi2ValueReference = 20487;
/// `wheel[21].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL21_ACCELERATION: fmi2ValueReference = 20488;
/// `wheel[22].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL22_ACCELERATION: fmi2ValueReference = 20489;
/// `wheel[23].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL23_ACCELERATION: fmi2ValueReference = 20490;
/// `wheel[24].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL24_ACCELERATION: fmi2ValueReference = 20491;
/// `wheel[25].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL25_ACCELERATION: fmi2ValueReference = 20492;
/// `wheel[26].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL26_ACCELERATION: fmi2ValueReference = 20493;
/// `wheel[27].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL27_ACCELERATION: fmi2ValueReference = 20494;
/// `wheel[28].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL28_ACCELERATION: fmi2ValueReference = 20495;
/// `wheel[29].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL29_ACCELERATION: fmi2ValueReference = 20496;
/// `wheel[30].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL30_ACCELERATION: fmi2ValueReference = 20497;
/// `wheel[31].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL31_ACCELERATION: fmi2ValueReference = 20498;
/// `wheel[32].acceleration` (output Real, m/s2): wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)
pub const WT_VR_WHEEL32_ACCELERATION: fmi2ValueReference = 20499;
/// `bogie[1].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE1_ACCELERATION: fmi2ValueReference = 20500;
/// `bogie[2].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE2_ACCELERATION: fmi2ValueReference = 20501;
/// `bogie[3].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE3_ACCELERATION: fmi2ValueReference = 20502;
/// `bogie[4].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE4_ACCELERATION: fmi2ValueReference = 20503;
/// `bogie[5].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE5_ACCELERATION: fmi2ValueReference = 20504;
/// `bogie[6].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE6_ACCELERATION: fmi2ValueReference = 20505;
/// `bogie[7].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE7_ACCELERATION: fmi2ValueReference = 20506;
/// `bogie[8].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE8_ACCELERATION: fmi2ValueReference = 20507;
/// `bogie[9].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE9_ACCELERATION: fmi2ValueReference = 20508;
/// `bogie[10].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE10_ACCELERATION: fmi2ValueReference = 20509;
/// `bogie[11].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE11_ACCELERATION: fmi2ValueReference = 20510;
/// `bogie[12].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE12_ACCELERATION: fmi2ValueReference = 20511;
/// `bogie[13].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE13_ACCELERATION: fmi2ValueReference = 20512;
/// `bogie[14].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE14_ACCELERATION: fmi2ValueReference = 20513;
/// `bogie[15].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE15_ACCELERATION: fmi2ValueReference = 20514;
/// `bogie[16].acceleration` (output Real, m/s2): bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time
pub const WT_VR_BOGIE16_ACCELERATION: fmi2ValueReference = 20515;
/// `body[1].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY1_ACCELERATION: fmi2ValueReference = 20516;
/// `body[2].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY2_ACCELERATION: fmi2ValueReference = 20517;
/// `body[3].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY3_ACCELERATION: fmi2ValueReference = 20518;
/// `body[4].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY4_ACCELERATION: fmi2ValueReference = 20519;
/// `body[5].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY5_ACCELERATION: fmi2ValueReference = 20520;
/// `body[6].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY6_ACCELERATION: fmi2ValueReference = 20521;
/// `body[7].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY7_ACCELERATION: fmi2ValueReference = 20522;
/// `body[8].acceleration` (output Real, m/s2): car body bounce acceleration, downward positive, from the equations of motion at the output time
pub const WT_VR_BODY8_ACCELERATION: fmi2ValueReference = 20523;
/// `wheel[1].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL1_VELOCITY: fmi2ValueReference = 20524;
/// `wheel[2].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL2_VELOCITY: fmi2ValueReference = 20525;
/// `wheel[3].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL3_VELOCITY: fmi2ValueReference = 20526;
/// `wheel[4].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL4_VELOCITY: fmi2ValueReference = 20527;
/// `wheel[5].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL5_VELOCITY: fmi2ValueReference = 20528;
/// `wheel[6].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL6_VELOCITY: fmi2ValueReference = 20529;
/// `wheel[7].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL7_VELOCITY: fmi2ValueReference = 20530;
/// `wheel[8].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL8_VELOCITY: fmi2ValueReference = 20531;
/// `wheel[9].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL9_VELOCITY: fmi2ValueReference = 20532;
/// `wheel[10].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL10_VELOCITY: fmi2ValueReference = 20533;
/// `wheel[11].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL11_VELOCITY: fmi2ValueReference = 20534;
/// `wheel[12].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL12_VELOCITY: fmi2ValueReference = 20535;
/// `wheel[13].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL13_VELOCITY: fmi2ValueReference = 20536;
/// `wheel[14].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL14_VELOCITY: fmi2ValueReference = 20537;
/// `wheel[15].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL15_VELOCITY: fmi2ValueReference = 20538;
/// `wheel[16].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL16_VELOCITY: fmi2ValueReference = 20539;
/// `wheel[17].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL17_VELOCITY: fmi2ValueReference = 20540;
/// `wheel[18].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL18_VELOCITY: fmi2ValueReference = 20541;
/// `wheel[19].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL19_VELOCITY: fmi2ValueReference = 20542;
/// `wheel[20].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL20_VELOCITY: fmi2ValueReference = 20543;
/// `wheel[21].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL21_VELOCITY: fmi2ValueReference = 20544;
/// `wheel[22].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL22_VELOCITY: fmi2ValueReference = 20545;
/// `wheel[23].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL23_VELOCITY: fmi2ValueReference = 20546;
/// `wheel[24].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL24_VELOCITY: fmi2ValueReference = 20547;
/// `wheel[25].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL25_VELOCITY: fmi2ValueReference = 20548;
/// `wheel[26].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL26_VELOCITY: fmi2ValueReference = 20549;
/// `wheel[27].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL27_VELOCITY: fmi2ValueReference = 20550;
/// `wheel[28].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL28_VELOCITY: fmi2ValueReference = 20551;
/// `wheel[29].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL29_VELOCITY: fmi2ValueReference = 20552;
/// `wheel[30].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL30_VELOCITY: fmi2ValueReference = 20553;
/// `wheel[31].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL31_VELOCITY: fmi2ValueReference = 20554;
/// `wheel[32].velocity` (output Real, m/s): wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)
pub const WT_VR_WHEEL32_VELOCITY: fmi2ValueReference = 20555;
/// `sensor[1].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR1_GAP_CLOSED: fmi2ValueReference = 20556;
/// `sensor[2].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR2_GAP_CLOSED: fmi2ValueReference = 20557;
/// `sensor[3].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR3_GAP_CLOSED: fmi2ValueReference = 20558;
/// `sensor[4].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR4_GAP_CLOSED: fmi2ValueReference = 20559;
/// `sensor[5].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR5_GAP_CLOSED: fmi2ValueReference = 20560;
/// `sensor[6].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR6_GAP_CLOSED: fmi2ValueReference = 20561;
/// `sensor[7].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR7_GAP_CLOSED: fmi2ValueReference = 20562;
/// `sensor[8].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR8_GAP_CLOSED: fmi2ValueReference = 20563;
/// `sensor[9].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR9_GAP_CLOSED: fmi2ValueReference = 20564;
/// `sensor[10].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR10_GAP_CLOSED: fmi2ValueReference = 20565;
/// `sensor[11].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR11_GAP_CLOSED: fmi2ValueReference = 20566;
/// `sensor[12].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR12_GAP_CLOSED: fmi2ValueReference = 20567;
/// `sensor[13].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR13_GAP_CLOSED: fmi2ValueReference = 20568;
/// `sensor[14].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR14_GAP_CLOSED: fmi2ValueReference = 20569;
/// `sensor[15].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR15_GAP_CLOSED: fmi2ValueReference = 20570;
/// `sensor[16].gap_closed` (output Boolean): true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)
pub const WT_VR_SENSOR16_GAP_CLOSED: fmi2ValueReference = 20571;
/// `wheel[1].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL1_IMPACT_COUNT: fmi2ValueReference = 30001;
/// `wheel[1].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL1_IMPACT_MIN: fmi2ValueReference = 30002;
/// `wheel[1].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL1_IMPACT_MEAN: fmi2ValueReference = 30003;
/// `wheel[1].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL1_IMPACT_MAX: fmi2ValueReference = 30004;
/// `wheel[2].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL2_IMPACT_COUNT: fmi2ValueReference = 30005;
/// `wheel[2].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL2_IMPACT_MIN: fmi2ValueReference = 30006;
/// `wheel[2].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL2_IMPACT_MEAN: fmi2ValueReference = 30007;
/// `wheel[2].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL2_IMPACT_MAX: fmi2ValueReference = 30008;
/// `wheel[3].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL3_IMPACT_COUNT: fmi2ValueReference = 30009;
/// `wheel[3].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL3_IMPACT_MIN: fmi2ValueReference = 30010;
/// `wheel[3].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL3_IMPACT_MEAN: fmi2ValueReference = 30011;
/// `wheel[3].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL3_IMPACT_MAX: fmi2ValueReference = 30012;
/// `wheel[4].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL4_IMPACT_COUNT: fmi2ValueReference = 30013;
/// `wheel[4].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL4_IMPACT_MIN: fmi2ValueReference = 30014;
/// `wheel[4].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL4_IMPACT_MEAN: fmi2ValueReference = 30015;
/// `wheel[4].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL4_IMPACT_MAX: fmi2ValueReference = 30016;
/// `wheel[5].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL5_IMPACT_COUNT: fmi2ValueReference = 30017;
/// `wheel[5].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL5_IMPACT_MIN: fmi2ValueReference = 30018;
/// `wheel[5].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL5_IMPACT_MEAN: fmi2ValueReference = 30019;
/// `wheel[5].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL5_IMPACT_MAX: fmi2ValueReference = 30020;
/// `wheel[6].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL6_IMPACT_COUNT: fmi2ValueReference = 30021;
/// `wheel[6].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL6_IMPACT_MIN: fmi2ValueReference = 30022;
/// `wheel[6].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL6_IMPACT_MEAN: fmi2ValueReference = 30023;
/// `wheel[6].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL6_IMPACT_MAX: fmi2ValueReference = 30024;
/// `wheel[7].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL7_IMPACT_COUNT: fmi2ValueReference = 30025;
/// `wheel[7].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL7_IMPACT_MIN: fmi2ValueReference = 30026;
/// `wheel[7].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL7_IMPACT_MEAN: fmi2ValueReference = 30027;
/// `wheel[7].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL7_IMPACT_MAX: fmi2ValueReference = 30028;
/// `wheel[8].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL8_IMPACT_COUNT: fmi2ValueReference = 30029;
/// `wheel[8].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL8_IMPACT_MIN: fmi2ValueReference = 30030;
/// `wheel[8].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL8_IMPACT_MEAN: fmi2ValueReference = 30031;
/// `wheel[8].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL8_IMPACT_MAX: fmi2ValueReference = 30032;
/// `wheel[9].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL9_IMPACT_COUNT: fmi2ValueReference = 30033;
/// `wheel[9].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL9_IMPACT_MIN: fmi2ValueReference = 30034;
/// `wheel[9].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL9_IMPACT_MEAN: fmi2ValueReference = 30035;
/// `wheel[9].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL9_IMPACT_MAX: fmi2ValueReference = 30036;
/// `wheel[10].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL10_IMPACT_COUNT: fmi2ValueReference = 30037;
/// `wheel[10].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL10_IMPACT_MIN: fmi2ValueReference = 30038;
/// `wheel[10].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL10_IMPACT_MEAN: fmi2ValueReference = 30039;
/// `wheel[10].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL10_IMPACT_MAX: fmi2ValueReference = 30040;
/// `wheel[11].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL11_IMPACT_COUNT: fmi2ValueReference = 30041;
/// `wheel[11].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL11_IMPACT_MIN: fmi2ValueReference = 30042;
/// `wheel[11].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL11_IMPACT_MEAN: fmi2ValueReference = 30043;
/// `wheel[11].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL11_IMPACT_MAX: fmi2ValueReference = 30044;
/// `wheel[12].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL12_IMPACT_COUNT: fmi2ValueReference = 30045;
/// `wheel[12].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL12_IMPACT_MIN: fmi2ValueReference = 30046;
/// `wheel[12].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL12_IMPACT_MEAN: fmi2ValueReference = 30047;
/// `wheel[12].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL12_IMPACT_MAX: fmi2ValueReference = 30048;
/// `wheel[13].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL13_IMPACT_COUNT: fmi2ValueReference = 30049;
/// `wheel[13].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL13_IMPACT_MIN: fmi2ValueReference = 30050;
/// `wheel[13].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL13_IMPACT_MEAN: fmi2ValueReference = 30051;
/// `wheel[13].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL13_IMPACT_MAX: fmi2ValueReference = 30052;
/// `wheel[14].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL14_IMPACT_COUNT: fmi2ValueReference = 30053;
/// `wheel[14].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL14_IMPACT_MIN: fmi2ValueReference = 30054;
/// `wheel[14].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL14_IMPACT_MEAN: fmi2ValueReference = 30055;
/// `wheel[14].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL14_IMPACT_MAX: fmi2ValueReference = 30056;
/// `wheel[15].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL15_IMPACT_COUNT: fmi2ValueReference = 30057;
/// `wheel[15].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL15_IMPACT_MIN: fmi2ValueReference = 30058;
/// `wheel[15].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL15_IMPACT_MEAN: fmi2ValueReference = 30059;
/// `wheel[15].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL15_IMPACT_MAX: fmi2ValueReference = 30060;
/// `wheel[16].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL16_IMPACT_COUNT: fmi2ValueReference = 30061;
/// `wheel[16].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL16_IMPACT_MIN: fmi2ValueReference = 30062;
/// `wheel[16].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL16_IMPACT_MEAN: fmi2ValueReference = 30063;
/// `wheel[16].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL16_IMPACT_MAX: fmi2ValueReference = 30064;
/// `wheel[17].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL17_IMPACT_COUNT: fmi2ValueReference = 30065;
/// `wheel[17].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL17_IMPACT_MIN: fmi2ValueReference = 30066;
/// `wheel[17].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL17_IMPACT_MEAN: fmi2ValueReference = 30067;
/// `wheel[17].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL17_IMPACT_MAX: fmi2ValueReference = 30068;
/// `wheel[18].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL18_IMPACT_COUNT: fmi2ValueReference = 30069;
/// `wheel[18].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL18_IMPACT_MIN: fmi2ValueReference = 30070;
/// `wheel[18].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL18_IMPACT_MEAN: fmi2ValueReference = 30071;
/// `wheel[18].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL18_IMPACT_MAX: fmi2ValueReference = 30072;
/// `wheel[19].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL19_IMPACT_COUNT: fmi2ValueReference = 30073;
/// `wheel[19].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL19_IMPACT_MIN: fmi2ValueReference = 30074;
/// `wheel[19].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL19_IMPACT_MEAN: fmi2ValueReference = 30075;
/// `wheel[19].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL19_IMPACT_MAX: fmi2ValueReference = 30076;
/// `wheel[20].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL20_IMPACT_COUNT: fmi2ValueReference = 30077;
/// `wheel[20].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL20_IMPACT_MIN: fmi2ValueReference = 30078;
/// `wheel[20].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL20_IMPACT_MEAN: fmi2ValueReference = 30079;
/// `wheel[20].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL20_IMPACT_MAX: fmi2ValueReference = 30080;
/// `wheel[21].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL21_IMPACT_COUNT: fmi2ValueReference = 30081;
/// `wheel[21].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL21_IMPACT_MIN: fmi2ValueReference = 30082;
/// `wheel[21].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL21_IMPACT_MEAN: fmi2ValueReference = 30083;
/// `wheel[21].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL21_IMPACT_MAX: fmi2ValueReference = 30084;
/// `wheel[22].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL22_IMPACT_COUNT: fmi2ValueReference = 30085;
/// `wheel[22].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL22_IMPACT_MIN: fmi2ValueReference = 30086;
/// `wheel[22].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL22_IMPACT_MEAN: fmi2ValueReference = 30087;
/// `wheel[22].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL22_IMPACT_MAX: fmi2ValueReference = 30088;
/// `wheel[23].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL23_IMPACT_COUNT: fmi2ValueReference = 30089;
/// `wheel[23].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL23_IMPACT_MIN: fmi2ValueReference = 30090;
/// `wheel[23].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL23_IMPACT_MEAN: fmi2ValueReference = 30091;
/// `wheel[23].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL23_IMPACT_MAX: fmi2ValueReference = 30092;
/// `wheel[24].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL24_IMPACT_COUNT: fmi2ValueReference = 30093;
/// `wheel[24].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL24_IMPACT_MIN: fmi2ValueReference = 30094;
/// `wheel[24].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL24_IMPACT_MEAN: fmi2ValueReference = 30095;
/// `wheel[24].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL24_IMPACT_MAX: fmi2ValueReference = 30096;
/// `wheel[25].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL25_IMPACT_COUNT: fmi2ValueReference = 30097;
/// `wheel[25].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL25_IMPACT_MIN: fmi2ValueReference = 30098;
/// `wheel[25].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL25_IMPACT_MEAN: fmi2ValueReference = 30099;
/// `wheel[25].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL25_IMPACT_MAX: fmi2ValueReference = 30100;
/// `wheel[26].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL26_IMPACT_COUNT: fmi2ValueReference = 30101;
/// `wheel[26].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL26_IMPACT_MIN: fmi2ValueReference = 30102;
/// `wheel[26].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL26_IMPACT_MEAN: fmi2ValueReference = 30103;
/// `wheel[26].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL26_IMPACT_MAX: fmi2ValueReference = 30104;
/// `wheel[27].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL27_IMPACT_COUNT: fmi2ValueReference = 30105;
/// `wheel[27].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL27_IMPACT_MIN: fmi2ValueReference = 30106;
/// `wheel[27].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL27_IMPACT_MEAN: fmi2ValueReference = 30107;
/// `wheel[27].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL27_IMPACT_MAX: fmi2ValueReference = 30108;
/// `wheel[28].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL28_IMPACT_COUNT: fmi2ValueReference = 30109;
/// `wheel[28].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL28_IMPACT_MIN: fmi2ValueReference = 30110;
/// `wheel[28].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL28_IMPACT_MEAN: fmi2ValueReference = 30111;
/// `wheel[28].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL28_IMPACT_MAX: fmi2ValueReference = 30112;
/// `wheel[29].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL29_IMPACT_COUNT: fmi2ValueReference = 30113;
/// `wheel[29].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL29_IMPACT_MIN: fmi2ValueReference = 30114;
/// `wheel[29].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL29_IMPACT_MEAN: fmi2ValueReference = 30115;
/// `wheel[29].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL29_IMPACT_MAX: fmi2ValueReference = 30116;
/// `wheel[30].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL30_IMPACT_COUNT: fmi2ValueReference = 30117;
/// `wheel[30].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL30_IMPACT_MIN: fmi2ValueReference = 30118;
/// `wheel[30].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL30_IMPACT_MEAN: fmi2ValueReference = 30119;
/// `wheel[30].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL30_IMPACT_MAX: fmi2ValueReference = 30120;
/// `wheel[31].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL31_IMPACT_COUNT: fmi2ValueReference = 30121;
/// `wheel[31].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL31_IMPACT_MIN: fmi2ValueReference = 30122;
/// `wheel[31].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL31_IMPACT_MEAN: fmi2ValueReference = 30123;
/// `wheel[31].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL31_IMPACT_MAX: fmi2ValueReference = 30124;
/// `wheel[32].impact_count` (output Integer): impacts so far (model.md 8.1): passages of a defect whose peak contact force reached impacts.threshold·P_w (P_w with body.external_force at initialization), the passage in progress counted once its peak so far reaches it (as at the end of a run); at most 2147483647
pub const WT_VR_WHEEL32_IMPACT_COUNT: fmi2ValueReference = 30125;
/// `wheel[32].impact_min` (output Real, 1): smallest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL32_IMPACT_MIN: fmi2ValueReference = 30126;
/// `wheel[32].impact_mean` (output Real, 1): mean peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL32_IMPACT_MEAN: fmi2ValueReference = 30127;
/// `wheel[32].impact_max` (output Real, 1): largest peak F/P_w of the impacts counted by impact_count (P_w with body.external_force at initialization); 0 while there are none
pub const WT_VR_WHEEL32_IMPACT_MAX: fmi2ValueReference = 30128;
/// Number of FMI variables.
pub const WT_VARIABLE_COUNT: usize = 2177;
/// Stop time of the default experiment (the default scenario's duration), s.
pub const WT_DEFAULT_STOP_TIME: f64 = 0.12;
/// Communication step of the default experiment (the default scenario's output step), s.
pub const WT_DEFAULT_STEP_SIZE: f64 = 0.0001;
