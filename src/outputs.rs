//! Outputs of the model (model.md §8) and the one list of their names,
//! units and descriptions, shared by CSV files, the FMI variable table and
//! the documentation.

pub use crate::limits::MAX_WHEELS;

/// Most bogies: two per full car.
pub const MAX_BOGIES: usize = MAX_WHEELS / 2;

/// Most car bodies: one per full car.
pub const MAX_BODIES: usize = MAX_WHEELS / 4;

/// Outputs of one bogie, `bogie[b].*`.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct BogieOutputs {
    /// `bogie[b].displacement`: bogie bounce `z_t`, m, downward.
    pub displacement: f64,
    /// `bogie[b].pitch`: bogie pitch `β_t`, rad, positive when the front end goes down.
    pub pitch: f64,
    /// `bogie[b].acceleration`: bogie bounce acceleration `z̈_t`, m/s²,
    /// downward, from the equations of motion at the output time.
    pub acceleration: f64,
}

/// Outputs of one car body, `body[c].*`.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct BodyOutputs {
    /// `body[c].displacement`: car body bounce `z_c`, m, downward.
    pub displacement: f64,
    /// `body[c].pitch`: car body pitch `β_c`, rad (0 for the half car, whose body does not pitch).
    pub pitch: f64,
    /// `body[c].acceleration`: car body bounce acceleration `z̈_c`, m/s²,
    /// downward, from the equations of motion at the output time.
    pub acceleration: f64,
}

/// Outputs of one wheel (model.md §8), named as the FMI variables `wheel[i].*`.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct WheelOutputs {
    /// `wheel[i].contact_force`: total contact force `F_c`, N.
    pub contact_force: f64,
    /// `wheel[i].force_ratio`: `F_c / P_w`, –; `P_w` is the static wheel
    /// load with the external force at initialization ([`crate::system::System::static_wheel_load`]).
    pub force_ratio: f64,
    /// `wheel[i].penetration`: largest penetration over the patch, m.
    pub penetration: f64,
    /// `wheel[i].in_contact`: whether the wheel carries load.
    pub in_contact: bool,
    /// `wheel[i].displacement`: wheel centre `z_w`, m, downward (the moving
    /// force: the rail's displacement under it).
    pub displacement: f64,
    /// `wheel[i].velocity`: wheel centre velocity `ż_w`, m/s, downward (the
    /// moving force: the rail's velocity under it).
    pub velocity: f64,
    /// `wheel[i].position`: contact point `x_c`, m.
    pub position: f64,
    /// `wheel[i].rail_displacement`: rail displacement under the wheel, m.
    pub rail_displacement: f64,
    /// `wheel[i].peak_contact_force`: largest contact force so far, N: the
    /// maximum of the integrated solution, located inside the steps
    /// ([`crate::step_control`]), not of the output samples.
    pub peak_contact_force: f64,
    /// `wheel[i].peak_force_ratio`: that peak over the same `P_w` as `force_ratio`, –.
    pub peak_force_ratio: f64,
    /// `wheel[i].peak_time`: when the peak occurred, s.
    pub peak_time: f64,
    /// `wheel[i].peak_position`: where the wheel stood on the rail at the peak, m.
    pub peak_position: f64,
    /// `wheel[i].acceleration`: wheel centre (axle box) acceleration `z̈_w`,
    /// m/s², downward, from the equations of motion at the output time (not
    /// differenced). The moving force: the rail's acceleration at the force,
    /// `Σ φ_k(x_P) q̈_k`.
    pub acceleration: f64,
}

pub use crate::params::MAX_SENSORS;

/// Outputs of one wayside sensor, named `sensor[k].*`. A sensor the
/// modelled track does not cover (the finite track: outside the rail `(0, L)`;
/// the moving track: outside its window less the end spans its moves taper,
/// or with sensor passages outside the sensor's passage or in its first two
/// spacings after the passage begins, model.md §2.1) reports 0 and `covered`
/// false.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct SensorOutputs {
    /// `sensor[k].rail_displacement`: rail displacement at the sensor, m, downward.
    pub rail_displacement: f64,
    /// `sensor[k].rail_acceleration`: rail vertical acceleration at the sensor, m/s², downward.
    pub rail_acceleration: f64,
    /// `sensor[k].railpad_force`: pad force of the sleeper nearest the sensor, N, compression positive.
    pub railpad_force: f64,
    /// `sensor[k].covered`: whether the modelled track covers the sensor.
    pub covered: bool,
    /// `sensor[k].gap_closed`: whether the sleeper nearest the sensor bears
    /// on its ballast: a hanging sleeper's gap closed (model.md §2.4), and
    /// always for a sleeper without a gap while the sensor is covered.
    pub gap_closed: bool,
}

/// The largest contact force of one wheel so far, and when it occurred.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Peak {
    /// Contact force, N.
    pub force: f64,
    /// Time, s.
    pub time: f64,
    /// Distance travelled `s` at that time, m.
    pub distance: f64,
}

/// All outputs at one time (model.md §8).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct Outputs {
    /// Simulated time, s.
    pub time: f64,
    /// Distance travelled `s`, m.
    pub distance: f64,
    /// How many entries of `wheels` are used.
    pub wheel_count: usize,
    /// Per-wheel outputs; wheel 1 is the front wheel (or the moving force).
    pub wheels: [WheelOutputs; MAX_WHEELS],
    /// `rail.observed_displacement`: rail displacement at `x_obs`, m.
    pub rail_observed_displacement: f64,
    /// `sleeper.observed_displacement`: displacement of the sleeper nearest `x_obs`, m.
    pub sleeper_observed_displacement: f64,
    /// `railpad.observed_force`: pad force at the sleeper nearest `x_obs`, N.
    pub railpad_observed_force: f64,
    /// Each bogie, front first (bogie 1 of the half car is its only one); unused slots are 0.
    pub bogies: [BogieOutputs; MAX_BOGIES],
    /// Each car body, front car first; unused slots are 0.
    pub bodies: [BodyOutputs; MAX_BODIES],
    /// How many entries of `sensors` are used.
    pub sensor_count: usize,
    /// Wayside sensor outputs, `sensor[1]` first; unused slots are 0.
    pub sensors: [SensorOutputs; MAX_SENSORS],
}

impl Outputs {
    /// The name of the first output (or `time`, `distance`) that is not
    /// finite, if any.
    pub fn non_finite(&self) -> Option<&'static str> {
        if !self.time.is_finite() {
            return Some("time");
        }
        if !self.distance.is_finite() {
            return Some("distance");
        }
        all_output_variables(MAX_WHEELS, self.sensor_count)
            .find(|v| !(v.read)(self).is_finite())
            .map(|v| v.name)
    }
}

/// One output quantity: its FMI / CSV name, unit, description and how to read it.
#[derive(Debug, Clone, Copy)]
pub struct OutputVariable {
    /// Structured name, e.g. `wheel[1].contact_force`.
    pub name: &'static str,
    /// SI unit (empty for dimensionless and Boolean).
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Whether it is a Boolean (FMI type Boolean, 0/1 in CSV).
    pub boolean: bool,
    /// The wheel it belongs to (1-based), 0 for track outputs; a bogie's
    /// or body's output names the first wheel under it, so that a vehicle
    /// has the outputs whose `wheel` is at most its wheel count.
    pub wheel: usize,
    /// Reads it from the outputs.
    pub read: fn(&Outputs) -> f64,
}

macro_rules! wheel_outputs {
    ($i:literal, $idx:literal) => {
        [
            OutputVariable { name: concat!("wheel[", $i, "].contact_force"), unit: "N", description: "total wheel-rail contact force F_c, compression positive", boolean: false, wheel: $i, read: |o| o.wheels[$idx].contact_force },
            OutputVariable { name: concat!("wheel[", $i, "].force_ratio"), unit: "1", description: "dimensionless contact force F_c / P_w (P_w: static wheel load with body.external_force at initialization, fixed for the run)", boolean: false, wheel: $i, read: |o| o.wheels[$idx].force_ratio },
            OutputVariable { name: concat!("wheel[", $i, "].in_contact"), unit: "", description: "true while the wheel carries load (false: loss of contact)", boolean: true, wheel: $i, read: |o| if o.wheels[$idx].in_contact { 1.0 } else { 0.0 } },
            OutputVariable { name: concat!("wheel[", $i, "].penetration"), unit: "m", description: "largest wheel-rail penetration over the contact patch (negative when separated)", boolean: false, wheel: $i, read: |o| o.wheels[$idx].penetration },
            OutputVariable { name: concat!("wheel[", $i, "].displacement"), unit: "m", description: "wheel centre displacement z_w, downward positive", boolean: false, wheel: $i, read: |o| o.wheels[$idx].displacement },
            OutputVariable { name: concat!("wheel[", $i, "].position"), unit: "m", description: "position of the contact point along the rail x_c", boolean: false, wheel: $i, read: |o| o.wheels[$idx].position },
            OutputVariable { name: concat!("wheel[", $i, "].rail_displacement"), unit: "m", description: "rail displacement under the wheel, downward positive", boolean: false, wheel: $i, read: |o| o.wheels[$idx].rail_displacement },
            OutputVariable { name: concat!("wheel[", $i, "].peak_contact_force"), unit: "N", description: "largest contact force so far, located inside the integration steps", boolean: false, wheel: $i, read: |o| o.wheels[$idx].peak_contact_force },
            OutputVariable { name: concat!("wheel[", $i, "].peak_force_ratio"), unit: "1", description: "largest contact force so far over P_w (the static wheel load with body.external_force at initialization)", boolean: false, wheel: $i, read: |o| o.wheels[$idx].peak_force_ratio },
            OutputVariable { name: concat!("wheel[", $i, "].peak_time"), unit: "s", description: "time of the largest contact force so far", boolean: false, wheel: $i, read: |o| o.wheels[$idx].peak_time },
            OutputVariable { name: concat!("wheel[", $i, "].peak_position"), unit: "m", description: "position of the contact point along the rail at the largest contact force so far", boolean: false, wheel: $i, read: |o| o.wheels[$idx].peak_position },
        ]
    };
}

/// Outputs per wheel.
pub const WHEEL_OUTPUTS: usize = 11;

static WHEELS: [[OutputVariable; WHEEL_OUTPUTS]; MAX_WHEELS] = [
    wheel_outputs!(1, 0),
    wheel_outputs!(2, 1),
    wheel_outputs!(3, 2),
    wheel_outputs!(4, 3),
    wheel_outputs!(5, 4),
    wheel_outputs!(6, 5),
    wheel_outputs!(7, 6),
    wheel_outputs!(8, 7),
    wheel_outputs!(9, 8),
    wheel_outputs!(10, 9),
    wheel_outputs!(11, 10),
    wheel_outputs!(12, 11),
    wheel_outputs!(13, 12),
    wheel_outputs!(14, 13),
    wheel_outputs!(15, 14),
    wheel_outputs!(16, 15),
    wheel_outputs!(17, 16),
    wheel_outputs!(18, 17),
    wheel_outputs!(19, 18),
    wheel_outputs!(20, 19),
    wheel_outputs!(21, 20),
    wheel_outputs!(22, 21),
    wheel_outputs!(23, 22),
    wheel_outputs!(24, 23),
    wheel_outputs!(25, 24),
    wheel_outputs!(26, 25),
    wheel_outputs!(27, 26),
    wheel_outputs!(28, 27),
    wheel_outputs!(29, 28),
    wheel_outputs!(30, 29),
    wheel_outputs!(31, 30),
    wheel_outputs!(32, 31),
];

macro_rules! bogie_outputs {
    ($b:literal, $idx:literal, $wheel:literal) => {
        [
            OutputVariable { name: concat!("bogie[", $b, "].displacement"), unit: "m", description: "bogie bounce z_t, downward positive", boolean: false, wheel: $wheel, read: |o| o.bogies[$idx].displacement },
            OutputVariable { name: concat!("bogie[", $b, "].pitch"), unit: "rad", description: "bogie pitch beta_t, positive when the front end goes down", boolean: false, wheel: $wheel, read: |o| o.bogies[$idx].pitch },
        ]
    };
}

macro_rules! body_outputs {
    ($c:literal, $idx:literal, $wheel:literal) => {
        [
            OutputVariable { name: concat!("body[", $c, "].displacement"), unit: "m", description: "car body bounce z_c, downward positive", boolean: false, wheel: $wheel, read: |o| o.bodies[$idx].displacement },
            OutputVariable { name: concat!("body[", $c, "].pitch"), unit: "rad", description: "car body pitch beta_c, positive when the front end goes down (0 for the half car)", boolean: false, wheel: $wheel, read: |o| o.bodies[$idx].pitch },
        ]
    };
}

const BOGIES: [[OutputVariable; 2]; MAX_BOGIES] = [
    bogie_outputs!(1, 0, 1),
    bogie_outputs!(2, 1, 3),
    bogie_outputs!(3, 2, 5),
    bogie_outputs!(4, 3, 7),
    bogie_outputs!(5, 4, 9),
    bogie_outputs!(6, 5, 11),
    bogie_outputs!(7, 6, 13),
    bogie_outputs!(8, 7, 15),
    bogie_outputs!(9, 8, 17),
    bogie_outputs!(10, 9, 19),
    bogie_outputs!(11, 10, 21),
    bogie_outputs!(12, 11, 23),
    bogie_outputs!(13, 12, 25),
    bogie_outputs!(14, 13, 27),
    bogie_outputs!(15, 14, 29),
    bogie_outputs!(16, 15, 31),
];

const BODIES: [[OutputVariable; 2]; MAX_BODIES] = [
    body_outputs!(1, 0, 1),
    body_outputs!(2, 1, 5),
    body_outputs!(3, 2, 9),
    body_outputs!(4, 3, 13),
    body_outputs!(5, 4, 17),
    body_outputs!(6, 5, 21),
    body_outputs!(7, 6, 25),
    body_outputs!(8, 7, 29),
];

const TRACK: [OutputVariable; 3] = [
    OutputVariable { name: "rail.observed_displacement", unit: "m", description: "rail displacement at the observation point x_obs, downward positive", boolean: false, wheel: 0, read: |o| o.rail_observed_displacement },
    OutputVariable { name: "sleeper.observed_displacement", unit: "m", description: "displacement of the sleeper nearest x_obs, downward positive", boolean: false, wheel: 0, read: |o| o.sleeper_observed_displacement },
    OutputVariable { name: "railpad.observed_force", unit: "N", description: "rail pad force at the sleeper nearest x_obs, compression positive", boolean: false, wheel: 0, read: |o| o.railpad_observed_force },
];

macro_rules! wheel_acceleration {
    ($i:literal, $idx:literal) => {
        OutputVariable { name: concat!("wheel[", $i, "].acceleration"), unit: "m/s2", description: "wheel centre (axle box) acceleration, downward positive, from the equations of motion at the output time (the moving force: the rail's acceleration at the force)", boolean: false, wheel: $i, read: |o| o.wheels[$idx].acceleration }
    };
}

macro_rules! bogie_acceleration {
    ($b:literal, $idx:literal, $wheel:literal) => {
        OutputVariable { name: concat!("bogie[", $b, "].acceleration"), unit: "m/s2", description: "bogie bounce acceleration (of the frame centre), downward positive, from the equations of motion at the output time", boolean: false, wheel: $wheel, read: |o| o.bogies[$idx].acceleration }
    };
}

macro_rules! body_acceleration {
    ($c:literal, $idx:literal, $wheel:literal) => {
        OutputVariable { name: concat!("body[", $c, "].acceleration"), unit: "m/s2", description: "car body bounce acceleration, downward positive, from the equations of motion at the output time", boolean: false, wheel: $wheel, read: |o| o.bodies[$idx].acceleration }
    };
}

/// The accelerations (issue 27): added after the other outputs and the
/// sensors' (CSV columns and FMI value references), so that none of theirs
/// moves: every wheel's, then every bogie's, then every body's.
static ACCELERATIONS: [OutputVariable; MAX_WHEELS + MAX_BOGIES + MAX_BODIES] = [
    wheel_acceleration!(1, 0),
    wheel_acceleration!(2, 1),
    wheel_acceleration!(3, 2),
    wheel_acceleration!(4, 3),
    wheel_acceleration!(5, 4),
    wheel_acceleration!(6, 5),
    wheel_acceleration!(7, 6),
    wheel_acceleration!(8, 7),
    wheel_acceleration!(9, 8),
    wheel_acceleration!(10, 9),
    wheel_acceleration!(11, 10),
    wheel_acceleration!(12, 11),
    wheel_acceleration!(13, 12),
    wheel_acceleration!(14, 13),
    wheel_acceleration!(15, 14),
    wheel_acceleration!(16, 15),
    wheel_acceleration!(17, 16),
    wheel_acceleration!(18, 17),
    wheel_acceleration!(19, 18),
    wheel_acceleration!(20, 19),
    wheel_acceleration!(21, 20),
    wheel_acceleration!(22, 21),
    wheel_acceleration!(23, 22),
    wheel_acceleration!(24, 23),
    wheel_acceleration!(25, 24),
    wheel_acceleration!(26, 25),
    wheel_acceleration!(27, 26),
    wheel_acceleration!(28, 27),
    wheel_acceleration!(29, 28),
    wheel_acceleration!(30, 29),
    wheel_acceleration!(31, 30),
    wheel_acceleration!(32, 31),
    bogie_acceleration!(1, 0, 1),
    bogie_acceleration!(2, 1, 3),
    bogie_acceleration!(3, 2, 5),
    bogie_acceleration!(4, 3, 7),
    bogie_acceleration!(5, 4, 9),
    bogie_acceleration!(6, 5, 11),
    bogie_acceleration!(7, 6, 13),
    bogie_acceleration!(8, 7, 15),
    bogie_acceleration!(9, 8, 17),
    bogie_acceleration!(10, 9, 19),
    bogie_acceleration!(11, 10, 21),
    bogie_acceleration!(12, 11, 23),
    bogie_acceleration!(13, 12, 25),
    bogie_acceleration!(14, 13, 27),
    bogie_acceleration!(15, 14, 29),
    bogie_acceleration!(16, 15, 31),
    body_acceleration!(1, 0, 1),
    body_acceleration!(2, 1, 5),
    body_acceleration!(3, 2, 9),
    body_acceleration!(4, 3, 13),
    body_acceleration!(5, 4, 17),
    body_acceleration!(6, 5, 21),
    body_acceleration!(7, 6, 25),
    body_acceleration!(8, 7, 29),
];

/// The acceleration outputs `wheel[i].acceleration`, `bogie[b].acceleration`
/// and `body[c].acceleration` of every slot (filter by
/// [`OutputVariable::wheel`] for a vehicle's). They are not among
/// [`output_variables`]: added later, they come after the sensors' outputs
/// in CSV files and in the FMU's value references ([`all_output_variables`]),
/// so that every earlier column and value reference stays where it was.
pub fn acceleration_output_variables() -> impl Iterator<Item = &'static OutputVariable> {
    ACCELERATIONS.iter()
}

macro_rules! wheel_velocity {
    ($i:literal, $idx:literal) => {
        OutputVariable { name: concat!("wheel[", $i, "].velocity"), unit: "m/s", description: "wheel centre velocity, downward positive (the moving force: the rail's velocity under it); with wheel[i].displacement what an outside vehicle's suspension acts on (vehicle.model = wheelsets)", boolean: false, wheel: $i, read: |o| o.wheels[$idx].velocity }
    };
}

/// The wheel velocities (issue 29): added after the accelerations (CSV
/// columns and FMI value references), so that none of theirs moves.
static VELOCITIES: [OutputVariable; MAX_WHEELS] = [
    wheel_velocity!(1, 0),
    wheel_velocity!(2, 1),
    wheel_velocity!(3, 2),
    wheel_velocity!(4, 3),
    wheel_velocity!(5, 4),
    wheel_velocity!(6, 5),
    wheel_velocity!(7, 6),
    wheel_velocity!(8, 7),
    wheel_velocity!(9, 8),
    wheel_velocity!(10, 9),
    wheel_velocity!(11, 10),
    wheel_velocity!(12, 11),
    wheel_velocity!(13, 12),
    wheel_velocity!(14, 13),
    wheel_velocity!(15, 14),
    wheel_velocity!(16, 15),
    wheel_velocity!(17, 16),
    wheel_velocity!(18, 17),
    wheel_velocity!(19, 18),
    wheel_velocity!(20, 19),
    wheel_velocity!(21, 20),
    wheel_velocity!(22, 21),
    wheel_velocity!(23, 22),
    wheel_velocity!(24, 23),
    wheel_velocity!(25, 24),
    wheel_velocity!(26, 25),
    wheel_velocity!(27, 26),
    wheel_velocity!(28, 27),
    wheel_velocity!(29, 28),
    wheel_velocity!(30, 29),
    wheel_velocity!(31, 30),
    wheel_velocity!(32, 31),
];

/// The velocity outputs `wheel[i].velocity` of every slot, after the
/// accelerations ([`all_output_variables`]).
pub fn velocity_output_variables() -> impl Iterator<Item = &'static OutputVariable> {
    VELOCITIES.iter()
}

macro_rules! sensor_gap {
    ($k:literal, $idx:literal) => {
        OutputVariable { name: concat!("sensor[", $k, "].gap_closed"), unit: "", description: "true while the sleeper nearest the wayside sensor bears on its ballast: a hanging sleeper's gap closed (track.voids), always for a sleeper without a gap (false when not covered)", boolean: true, wheel: 0, read: |o| if o.sensors[$idx].gap_closed { 1.0 } else { 0.0 } }
    };
}

/// The sensors' gap states (issue 32): added after the velocities (CSV
/// columns and FMI value references), so that none of theirs moves.
static SENSOR_GAPS: [OutputVariable; MAX_SENSORS] = [
    sensor_gap!(1, 0),
    sensor_gap!(2, 1),
    sensor_gap!(3, 2),
    sensor_gap!(4, 3),
    sensor_gap!(5, 4),
    sensor_gap!(6, 5),
    sensor_gap!(7, 6),
    sensor_gap!(8, 7),
    sensor_gap!(9, 8),
    sensor_gap!(10, 9),
    sensor_gap!(11, 10),
    sensor_gap!(12, 11),
    sensor_gap!(13, 12),
    sensor_gap!(14, 13),
    sensor_gap!(15, 14),
    sensor_gap!(16, 15),
];

/// The outputs `sensor[k].gap_closed` of the first `count` sensors, after
/// the velocities ([`all_output_variables`]).
pub fn sensor_gap_output_variables(count: usize) -> impl Iterator<Item = &'static OutputVariable> {
    SENSOR_GAPS[..count.min(MAX_SENSORS)].iter()
}

/// Every slot of every output, in the FMU's value reference order: the
/// outputs, every sensor slot's, the accelerations, the velocities, the
/// sensors' gap states.
pub fn fmu_output_variables() -> impl Iterator<Item = &'static OutputVariable> {
    output_variables()
        .chain(sensor_output_variables(MAX_SENSORS))
        .chain(acceleration_output_variables())
        .chain(velocity_output_variables())
        .chain(sensor_gap_output_variables(MAX_SENSORS))
}

/// Every output of a vehicle with `wheel_count` wheels and of the first
/// `sensor_count` sensors, in CSV column order: [`output_variables`], then
/// the sensors' ([`sensor_output_variables`]), then the accelerations
/// ([`acceleration_output_variables`]), then the wheels' velocities
/// ([`velocity_output_variables`]).
pub fn all_output_variables(wheel_count: usize, sensor_count: usize) -> impl Iterator<Item = &'static OutputVariable> {
    let vehicle = move |v: &&'static OutputVariable| v.wheel <= wheel_count;
    output_variables()
        .filter(vehicle)
        .chain(sensor_output_variables(sensor_count))
        .chain(acceleration_output_variables().filter(vehicle))
        .chain(velocity_output_variables().filter(vehicle))
        .chain(sensor_gap_output_variables(sensor_count))
}

macro_rules! sensor_outputs {
    ($k:literal, $idx:literal) => {
        [
            OutputVariable { name: concat!("sensor[", $k, "].rail_displacement"), unit: "m", description: "rail displacement at the wayside sensor, downward positive (0 when not covered)", boolean: false, wheel: 0, read: |o| o.sensors[$idx].rail_displacement },
            OutputVariable { name: concat!("sensor[", $k, "].rail_acceleration"), unit: "m/s2", description: "rail vertical acceleration at the wayside sensor, downward positive (0 when not covered)", boolean: false, wheel: 0, read: |o| o.sensors[$idx].rail_acceleration },
            OutputVariable { name: concat!("sensor[", $k, "].railpad_force"), unit: "N", description: "rail pad force at the sleeper nearest the wayside sensor, compression positive (0 when not covered)", boolean: false, wheel: 0, read: |o| o.sensors[$idx].railpad_force },
            OutputVariable { name: concat!("sensor[", $k, "].covered"), unit: "", description: "true while the modelled track covers the sensor (see sensor[k].position)", boolean: true, wheel: 0, read: |o| if o.sensors[$idx].covered { 1.0 } else { 0.0 } },
        ]
    };
}

/// Outputs per sensor.
pub const SENSOR_OUTPUTS: usize = 4;

const SENSORS: [[OutputVariable; SENSOR_OUTPUTS]; MAX_SENSORS] = [
    sensor_outputs!(1, 0),
    sensor_outputs!(2, 1),
    sensor_outputs!(3, 2),
    sensor_outputs!(4, 3),
    sensor_outputs!(5, 4),
    sensor_outputs!(6, 5),
    sensor_outputs!(7, 6),
    sensor_outputs!(8, 7),
    sensor_outputs!(9, 8),
    sensor_outputs!(10, 9),
    sensor_outputs!(11, 10),
    sensor_outputs!(12, 11),
    sensor_outputs!(13, 12),
    sensor_outputs!(14, 13),
    sensor_outputs!(15, 14),
    sensor_outputs!(16, 15),
];

/// The outputs `sensor[k].*` of the first `count` sensors (at most
/// [`MAX_SENSORS`]), sensor 1 first. They are not among
/// [`output_variables`]: CSV files have them only for the sensors a
/// scenario defines.
pub fn sensor_output_variables(count: usize) -> impl Iterator<Item = &'static OutputVariable> {
    SENSORS[..count.min(MAX_SENSORS)].iter().flatten()
}

/// Every output but the sensors' and the accelerations: wheel 1 first,
/// then the other wheels in order, then the track's, the bogies' and the car
/// bodies' ([`all_output_variables`]: with the sensors' and the
/// accelerations, in CSV column order).
pub fn output_variables() -> impl Iterator<Item = &'static OutputVariable> {
    WHEELS.iter().flatten().chain(TRACK.iter()).chain(BOGIES.iter().flatten()).chain(BODIES.iter().flatten())
}

/// The output with this name (a sensor's too).
pub fn output_variable(name: &str) -> Option<&'static OutputVariable> {
    all_output_variables(MAX_WHEELS, MAX_SENSORS).find(|v| v.name == name)
}

/// Whether `name` matches the glob `pattern`: `*` stands for any run of
/// characters (also none), `?` for exactly one; every other character,
/// `[` and `]` included, stands for itself (so `wheel[*].contact_force`
/// matches both wheels' contact forces).
pub fn glob_match(pattern: &str, name: &str) -> bool {
    let (p, n): (Vec<char>, Vec<char>) = (pattern.chars().collect(), name.chars().collect());
    // Iterative matching with one backtrack point (the last `*`): linear in
    // practice, never exponential.
    let (mut i, mut j) = (0, 0);
    let mut star: Option<(usize, usize)> = None;
    while j < n.len() {
        if i < p.len() && (p[i] == '?' || (p[i] != '*' && p[i] == n[j])) {
            i += 1;
            j += 1;
        } else if i < p.len() && p[i] == '*' {
            star = Some((i, j));
            i += 1;
        } else if let Some((si, sj)) = star {
            i = si + 1;
            j = sj + 1;
            star = Some((si, sj + 1));
        } else {
            return false;
        }
    }
    p[i..].iter().all(|&c| c == '*')
}

/// The outputs of a vehicle with `wheel_count` wheels that match any of
/// `patterns` ([`glob_match`]), in the order of [`output_variables`], each
/// once. A pattern that matches none of them is an error naming it.
pub fn select_outputs(patterns: &[String], wheel_count: usize) -> Result<Vec<&'static OutputVariable>, String> {
    select_outputs_with_sensors(patterns, wheel_count, 0)
}

/// [`select_outputs`] among the outputs of the vehicle and of the first
/// `sensor_count` sensors (after them).
pub fn select_outputs_with_sensors(patterns: &[String], wheel_count: usize, sensor_count: usize) -> Result<Vec<&'static OutputVariable>, String> {
    let available: Vec<&'static OutputVariable> = all_output_variables(wheel_count, sensor_count).collect();
    if let Some(p) = patterns.iter().find(|p| !available.iter().any(|v| glob_match(p, v.name))) {
        let names: Vec<&str> = available.iter().map(|v| v.name).collect();
        return Err(format!(
            "the pattern {:?} matches no output (`*` any characters, `?` one, everything else literal); the outputs are: {}",
            crate::error::clip(p),
            names.join(", ")
        ));
    }
    Ok(available.into_iter().filter(|v| patterns.iter().any(|p| glob_match(p, v.name))).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn globs_treat_brackets_literally() {
        assert!(glob_match("wheel[*].contact_force", "wheel[1].contact_force"));
        assert!(glob_match("wheel[?].*", "wheel[2].peak_time"));
        assert!(glob_match("*", "body[1].displacement"));
        assert!(glob_match("*displacement", "body[1].displacement"));
        assert!(glob_match("b*y[1].*", "body[1].displacement"));
        assert!(!glob_match("wheel[1].contact_force", "wheel[2].contact_force"));
        assert!(!glob_match("wheel[12]*", "wheel[1].contact_force"));
        assert!(!glob_match("wheel?1].*", "wheel[2].position"));
        assert!(!glob_match("*.pitch?", "bogie[1].pitch"));
        assert!(glob_match("", "") && !glob_match("", "x"));
    }

    #[test]
    fn a_vehicle_has_the_outputs_of_its_wheels_bogies_and_bodies() {
        let names = |wheels: usize| -> Vec<&str> { output_variables().filter(|v| v.wheel <= wheels).map(|v| v.name).collect() };
        let half = names(2);
        assert!(half.contains(&"bogie[1].pitch") && half.contains(&"body[1].pitch") && !half.contains(&"bogie[2].pitch"));
        let train = names(16);
        assert!(train.contains(&"bogie[8].displacement") && train.contains(&"body[4].pitch") && !train.contains(&"body[5].pitch"));
        assert_eq!(output_variables().count(), MAX_WHEELS * WHEEL_OUTPUTS + 3 + 2 * MAX_BOGIES + 2 * MAX_BODIES);
        // The accelerations after the sensors, each slot's with the wheel of
        // its displacement; the velocities, then the sensors' gap states, last.
        let last: Vec<&str> = all_output_variables(2, 1).map(|v| v.name).collect();
        let n = last.len() - 1;
        assert_eq!(last[n], "sensor[1].gap_closed");
        assert_eq!(last[n - 6..n - 2], ["wheel[1].acceleration", "wheel[2].acceleration", "bogie[1].acceleration", "body[1].acceleration"]);
        assert_eq!(last[n - 7], "sensor[1].covered");
        assert_eq!(last[n - 2..n], ["wheel[1].velocity", "wheel[2].velocity"]);
        for a in acceleration_output_variables() {
            let displacement = a.name.replace(".acceleration", ".displacement");
            assert_eq!(output_variables().find(|v| v.name == displacement).map(|v| v.wheel), Some(a.wheel), "{}", a.name);
        }
        assert_eq!(acceleration_output_variables().count(), MAX_WHEELS + MAX_BOGIES + MAX_BODIES);
    }

    #[test]
    fn selection_keeps_table_order_and_names_a_pattern_matching_nothing() {
        let picked = select_outputs(&["body[*].displacement".into(), "wheel[*].contact_force".into(), "wheel[1].*force".into()], 2).unwrap();
        let names: Vec<&str> = picked.iter().map(|v| v.name).collect();
        assert_eq!(names, ["wheel[1].contact_force", "wheel[1].peak_contact_force", "wheel[2].contact_force", "body[1].displacement"]);
        let e = select_outputs(&["wheel[2].*".into()], 1).unwrap_err();
        assert!(e.contains("\"wheel[2].*\"") && e.contains("wheel[1].contact_force"), "{e}");
    }
}
