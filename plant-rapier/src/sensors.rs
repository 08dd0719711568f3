//! What the vehicle's sensors report, beside the true state (docs/ocean.md): a USBL-like
//! position fix (x, y), a depth sensor (z), an IMU (attitude φ, θ, ψ, rates p, q, r and the
//! accelerometers' specific force) and a DVL (body velocity u, v, w). Each group has white noise
//! σ, a bias that walks (σ_b per √s) and its own sample rate; between samples the last reading is
//! held (sample and hold). The noise of the five groups of [η, ν] comes from stream 0 of a ChaCha8
//! generator seeded by `seed`, the accelerometers' from stream 1 of the same seed; the streams'
//! positions are part of the state, so a snapshot continues the same readings.
//!
//! Reading n of a group (n = 0, 1, …) is taken at its own instant n / rate, whatever the plant's
//! sub-step: [`Sensors::update`] takes every reading due in a sub-step (t₀, t₁], several when the
//! rate is above the sub-step rate, from the truth interpolated linearly between the sub-step's
//! start and end states (the plant knows the state only there; over a sub-step of 2.5 ms the
//! interpolation is off by about h²/8 times the state's second derivative), in the order of
//! their instants, so that each reading draws the same noise whatever the sub-step. Each group counts
//! its readings ([`Sensors::counts`]), so an observer can tell a new reading from a held one.
//!
//! The measured pose and velocity are η_m = [x, y, z, φ, θ, ψ] and ν_m = [u, v, w, p, q, r],
//! in the units and frames of η and ν.

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal, StandardUniform};
use vehicle::{Mat3, Vec3, Vec6};

use crate::error::PlantError;

/// One sensor group: white noise, bias random walk and sample rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensor {
    /// Standard deviation of each reading's white noise (the state's unit).
    pub sigma: f64,
    /// The bias walks by σ_b √Δt per sample (unit per √s).
    pub bias_walk: f64,
    /// Readings per second (Hz, in [[`MIN_SENSOR_RATE`], [`MAX_SENSOR_RATE`]]).
    pub rate: f64,
}

/// The slowest sample rate a group may have (Hz): one reading every 1000 s, already longer
/// than any run of the project (the paper's 300 s); slower, a group would hold its first
/// reading for the whole run (and its bias would walk by σ_b √(1/rate) in one jump), which is
/// a unit mistake (a period passed as a rate) rather than a sensor. It also keeps 1 / rate
/// finite (a rate of 5e-324 gives an infinite period and a NaN reading).
pub const MIN_SENSOR_RATE: f64 = 1e-3;
/// The fastest sample rate a group may have (Hz): every reading draws two normal numbers per
/// entry, so the cost grows with the rate; at 10 kHz a group already takes 25 readings per
/// default sub-step (2.5 ms), while the fastest real sensor modelled (the IMU's rates) reads at
/// 200 Hz.
pub const MAX_SENSOR_RATE: f64 = 1e4;

/// The five groups: which entries of [η, ν] (0..12) each measures.
pub const GROUPS: [(&str, &[usize]); 5] = [
    ("position", &[0, 1]),
    ("depth", &[2]),
    ("attitude", &[3, 4, 5]),
    ("velocity", &[6, 7, 8]),
    ("angular_rate", &[9, 10, 11]),
];

/// The IMU's accelerometers, a group of their own rather than three more entries of the angular
/// rate group: they measure no entry of [η, ν] (the specific force is the velocity's derivative
/// less gravity, [`specific_force`]), have their own unit, σ, bias walk and rate, and draw from
/// their own stream, so that the five groups' readings for a seed stay the same bit for bit
/// (the harbour scenario's noisy readings did not change when they came).
pub const ACCELEROMETER: &str = "accelerometer";
/// The ChaCha stream of the accelerometers' noise (the five groups draw from stream 0).
const ACCELEROMETER_STREAM: u64 = 1;

/// Index of the position group in [`GROUPS`] (the USBL fix, whose outliers and latency
/// [`SensorsConfig`] can set).
const POSITION: usize = 0;
/// Index of the velocity group in [`GROUPS`] (the DVL, whose noise can grow with speed).
const VELOCITY: usize = 3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorsConfig {
    /// In the order of [`GROUPS`]: position, depth, attitude, velocity (DVL), angular rate.
    pub groups: [Sensor; 5],
    pub seed: u64,
    /// The DVL's noise grows with speed: each velocity reading has σ = groups[3].sigma +
    /// this × |(u, v, w)| (dimensionless; Stonefish's DVL: 0.003, 0.3 % of the speed). 0, the
    /// default: a constant σ.
    pub velocity_noise_per_speed: f64,
    /// Probability (in [0, 1]) that a position fix is an outlier: x and y then carry an extra
    /// error of `position_outlier_sigma` × n (n standard normal, one per entry), the wrong
    /// acoustic path of a USBL. 0, the default: no outliers (and no draw for them).
    pub position_outlier_probability: f64,
    /// Standard deviation of an outlier's extra error (m, >= 0).
    pub position_outlier_sigma: f64,
    /// A position fix arrives this long (s) after the instant it measures (the USBL's acoustic
    /// travel and processing): fix n reports the position at n / rate and is held from
    /// n / rate + latency on; in [0, 1 / rate) so that a fix arrives before the next is taken.
    /// The first fix (t = 0) is there from the start. 0, the default: no delay.
    pub position_latency: f64,
    /// The IMU's accelerometers: σ (m/s²), bias walk (m/s² per √s) and rate of the specific
    /// force readings ([`Sensors::accelerometer`]).
    pub accelerometer: Sensor,
}

impl Default for SensorsConfig {
    /// Figures of the kind marine simulators use (HoloOcean's DVL σ ≈ 0.026 m/s at 20 Hz and IMU
    /// σ ≈ 0.0012 rad/s at 200 Hz with a bias random walk): a USBL fix of 0.1 m at 1 Hz, a
    /// depth sensor of 0.01 m at 10 Hz, attitude to 0.005 rad at 100 Hz, and accelerometers of a
    /// MEMS IMU read with the rates at 200 Hz (HoloOcean's IMU rate), σ = 0.02 m/s² and a bias
    /// that walks by 1e-3 m/s² per √s (a few mm/s² over a 300 s run).
    fn default() -> Self {
        Self {
            groups: [
                Sensor { sigma: 0.1, bias_walk: 0.0, rate: 1.0 },
                Sensor { sigma: 0.01, bias_walk: 0.0, rate: 10.0 },
                Sensor { sigma: 0.005, bias_walk: 1e-4, rate: 100.0 },
                Sensor { sigma: 0.026, bias_walk: 0.0, rate: 20.0 },
                Sensor { sigma: 0.0012, bias_walk: 1e-4, rate: 200.0 },
            ],
            seed: 0,
            velocity_noise_per_speed: 0.0,
            position_outlier_probability: 0.0,
            position_outlier_sigma: 0.0,
            position_latency: 0.0,
            accelerometer: Sensor { sigma: 0.02, bias_walk: 1e-3, rate: 200.0 },
        }
    }
}

/// [η, ν] as the sensors' truth: the 12 values in the order of [`GROUPS`]' entries.
pub fn truth(eta: &Vec6, nu: &Vec6) -> [f64; 12] {
    std::array::from_fn(|i| if i < 6 { eta[i] } else { nu[i - 6] })
}

/// What the accelerometers read at pose `eta` without acceleration: −R(Θ)ᵀ gⁿ (m/s², body
/// frame), the plant's specific force at t = 0, before a sub-step has given it an acceleration.
pub fn unaccelerated_specific_force(eta: &Vec6, gravity: f64) -> [f64; 3] {
    let r =
        *crate::frames::quaternion_from_euler(eta[3], eta[4], eta[5]).to_rotation_matrix().matrix();
    specific_force(&r, &Vec3::zeros(), &r, &Vec3::zeros(), 1.0, gravity)
}

/// The accelerometers' truth over a sub-step of `h` s: the specific force f_b = R(Θ)ᵀ (dvⁿ/dt −
/// gⁿ) at the body origin (m/s², body frame), gⁿ = [0, 0, `gravity`] (NED, down), from the
/// sub-step's start (R0, v0) and end (R1, v1): R the body-to-earth rotation, v the body velocity
/// [u, v, w]. dvⁿ/dt is the difference of the origin's earth-frame velocity Rv over the sub-step,
/// the mean acceleration rapier's integration gave it, contacts included (a sum of the forces set
/// before the step would miss the contact impulses and the origin's rotational terms); a real
/// accelerometer also averages over its sample (it integrates the specific force into a velocity
/// increment). The projection is the mean of the two ends' Rᵀ, off by O((ω h)²) from the midpoint's.
/// With R0 = R1 and v0 = v1 (any h > 0): −Rᵀ gⁿ, what a vehicle at rest reads ([0, 0, −g] level).
pub fn specific_force(
    r0: &Mat3, v0: &Vec3, r1: &Mat3, v1: &Vec3, h: f64, gravity: f64,
) -> [f64; 3] {
    let a = (r1 * v1 - r0 * v0) / h;
    let f = 0.5 * (r0 + r1).transpose() * (a - Vec3::new(0.0, 0.0, gravity));
    [f.x, f.y, f.z]
}

impl Sensor {
    /// Checks one group's numbers; `group` (a name of [`GROUPS`]) is named in the error. The one
    /// check of a sensor's numbers: the plant's configuration, the scenario files and the plant
    /// FMU's parameters all end here.
    pub fn validate(&self, group: &str) -> Result<(), PlantError> {
        let bad = |what: &str, value: f64, expected: &'static str| {
            Err(PlantError::Invalid { what: format!("{group} sensor {what}"), value, expected })
        };
        if !(self.sigma.is_finite() && self.sigma >= 0.0) {
            return bad("sigma", self.sigma, "finite and >= 0");
        }
        if !(self.bias_walk.is_finite() && self.bias_walk >= 0.0) {
            return bad("bias walk", self.bias_walk, "finite and >= 0");
        }
        if !(MIN_SENSOR_RATE..=MAX_SENSOR_RATE).contains(&self.rate) {
            return bad("rate", self.rate, "in [0.001, 10000] Hz (slower reads nothing after t = 0 in a run; faster costs two random draws per entry and reading)");
        }
        Ok(())
    }
}

impl SensorsConfig {
    pub fn validate(&self) -> Result<(), PlantError> {
        for (s, (name, _)) in self.groups.iter().zip(GROUPS) {
            s.validate(name)?;
        }
        self.accelerometer.validate(ACCELEROMETER)?;
        let bad = |what: &'static str, value: f64, expected: &'static str| {
            Err(PlantError::OutOfRange { what, value, expected })
        };
        let k = self.velocity_noise_per_speed;
        if !(k.is_finite() && k >= 0.0) {
            return bad("velocity_noise_per_speed", k, "finite and >= 0");
        }
        if !(0.0..=1.0).contains(&self.position_outlier_probability) {
            return bad(
                "position_outlier_probability",
                self.position_outlier_probability,
                "in [0, 1]",
            );
        }
        let s = self.position_outlier_sigma;
        if !(s.is_finite() && s >= 0.0) {
            return bad("position_outlier_sigma", s, "finite and >= 0");
        }
        let l = self.position_latency;
        if !(l >= 0.0 && l * self.groups[POSITION].rate < 1.0) {
            return bad("position_latency", l, "in [0, 1 / the position sensor's rate) s");
        }
        Ok(())
    }
}

/// The sensors' state: the held readings, the biases, how many readings each group has taken,
/// the position fix on its way (with a latency), the stream, and the accelerometers'.
#[derive(Clone, Debug)]
pub struct Sensors {
    config: SensorsConfig,
    reading: [f64; 12],
    bias: [f64; 12],
    /// Readings each group has delivered, the first (t = 0) included: reading n is taken at
    /// n / rate, so `count[g]` is also the number of the next one.
    count: [u64; 5],
    /// With a position latency: the fix taken at count[0] / rate, held from then + latency on.
    pending: Option<[f64; 2]>,
    rng: ChaCha8Rng,
    accel: Accelerometer,
}

/// The accelerometers' state, as a group's: held reading, bias, count (reading n at n / rate)
/// and their own stream.
#[derive(Clone, Debug)]
struct Accelerometer {
    reading: [f64; 3],
    bias: [f64; 3],
    count: u64,
    rng: ChaCha8Rng,
}

impl Accelerometer {
    fn new(seed: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(ACCELEROMETER_STREAM);
        Self { reading: [0.0; 3], bias: [0.0; 3], count: 0, rng }
    }

    /// Takes and holds the next reading of the specific force `f`.
    fn read(&mut self, sensor: &Sensor, f: &[f64; 3]) {
        let step = sensor.bias_walk * (1.0 / sensor.rate).sqrt();
        for ((x, bias), truth) in self.reading.iter_mut().zip(&mut self.bias).zip(f) {
            *x = noisy(&mut self.rng, bias, step, sensor.sigma, *truth);
        }
        self.count += 1;
    }
}

/// One entry's reading: its bias walks by `step` n₁, then truth + bias + σ n₂ (n₁, n₂ standard
/// normal, drawn in this order).
fn noisy(rng: &mut ChaCha8Rng, bias: &mut f64, step: f64, sigma: f64, truth: f64) -> f64 {
    let walk: f64 = StandardNormal.sample(rng);
    let noise: f64 = StandardNormal.sample(rng);
    *bias += step * walk;
    truth + *bias + sigma * noise
}

/// The end of the readings due by t1: a reading a rounding error after t1 (t1 summed from
/// steps, n / rate divided) is taken now rather than a sub-step late; relative slack of 1e-9,
/// as the plant's sub-step count. The varying current's sample grid counts its instants by it
/// too (`ocean::CURRENT_SAMPLE_INTERVAL`).
pub(crate) fn due_by(t1: f64) -> f64 {
    t1 + 1e-9 * t1.abs().max(1.0)
}

/// Numbers in a snapshot: readings, biases, the readings' counts, whether a position fix is on
/// its way and its x, y, the stream's word position; then the accelerometers' reading, bias,
/// count and word position.
pub const SENSORS_SNAPSHOT_LEN: usize = 12 + 12 + 5 + 3 + 1 + (3 + 3 + 1 + 1);

/// The largest integer an f64 holds exactly with all below it (counts and word positions).
const EXACT_INTEGERS: f64 = 9_007_199_254_740_992.0;

impl Sensors {
    /// The first readings are taken at t = 0 from `truth` and the specific force `f0` there.
    pub fn new(
        config: SensorsConfig, truth: &[f64; 12], f0: &[f64; 3],
    ) -> Result<Self, PlantError> {
        config.validate()?;
        let rng = ChaCha8Rng::seed_from_u64(config.seed);
        let mut s = Self {
            config,
            reading: *truth,
            bias: [0.0; 12],
            count: [0; 5],
            pending: None,
            rng,
            accel: Accelerometer::new(config.seed),
        };
        for g in 0..GROUPS.len() {
            let x = s.read(g, truth);
            s.deliver(g, &x);
        }
        s.accel.read(&config.accelerometer, f0);
        Ok(s)
    }

    /// Takes every accelerometer reading due in (t0, t1] (each at its own instant n / rate) from
    /// `f`, the specific force over that sub-step ([`specific_force`]: one mean value per
    /// sub-step, the accelerometers' truth is not interpolated).
    pub fn update_accelerometer(&mut self, t1: f64, f: &[f64; 3]) {
        let (end, period) = (due_by(t1), 1.0 / self.config.accelerometer.rate);
        while self.accel.count as f64 * period <= end {
            self.accel.read(&self.config.accelerometer, f);
        }
    }

    /// The accelerometers' held reading of the specific force (m/s², body frame).
    pub fn accelerometer(&self) -> [f64; 3] {
        self.accel.reading
    }

    /// How many readings the accelerometers have delivered, the first at t = 0 included (apart
    /// from [`Self::counts`], whose five groups are those of [η, ν]).
    pub fn accelerometer_count(&self) -> u64 {
        self.accel.count
    }

    /// Takes every reading due in (t0, t1], each at its own instant n / rate, from the truth
    /// interpolated linearly between `truth0` at t0 and `truth1` at t1 (a sub-step's start and
    /// end states); the held reading is the latest.
    ///
    /// The readings are taken in the order of their instants, and at one instant in the order of
    /// [`GROUPS`], whichever sub-step holds them. The five groups draw from one stream, so the
    /// order of the draws is which noise each reading gets: taking a group's readings of a
    /// sub-step together, group by group, gave the readings other draws at a sub-step holding
    /// two of a group (the 200 Hz rates at 0.01 s) than at one holding one, another noise
    /// realization for another `max_substep`.
    pub fn update(&mut self, t0: f64, truth0: &[f64; 12], t1: f64, truth1: &[f64; 12]) {
        let end = due_by(t1);
        let at = |t: f64| -> [f64; 12] {
            let s = if t1 > t0 { ((t - t0) / (t1 - t0)).clamp(0.0, 1.0) } else { 1.0 };
            std::array::from_fn(|i| truth0[i] + s * (truth1[i] - truth0[i]))
        };
        let latency = self.config.position_latency;
        let mut next: [f64; 5] = std::array::from_fn(|g| self.next_instant(g));
        loop {
            // The fix on its way arrives before the next is taken (latency < period); arriving
            // draws nothing, so it is delivered as soon as it is due.
            if let Some(x) = self.pending {
                if next[POSITION] + latency <= end {
                    self.pending = None;
                    self.deliver(POSITION, &x);
                    next[POSITION] = self.next_instant(POSITION);
                }
            }
            // The group whose next reading is due first. A later group goes first only at an
            // instant clearly earlier, not a rounding error of n / rate away (`due_by`'s slack):
            // at one instant the order is that of GROUPS.
            let mut first: Option<usize> = None;
            for (g, &t) in next.iter().enumerate() {
                let waiting = g == POSITION && self.pending.is_some();
                if !waiting && t <= end && first.is_none_or(|f| due_by(t) < next[f]) {
                    first = Some(g);
                }
            }
            let Some(g) = first else { break };
            let x = self.read(g, &at(next[g]));
            match g == POSITION && latency > 0.0 {
                true => self.pending = Some([x[0], x[1]]),
                false => {
                    self.deliver(g, &x);
                    next[g] = self.next_instant(g);
                }
            }
        }
    }

    /// The instant of group g's next reading, n / rate with n the readings it has delivered.
    fn next_instant(&self, g: usize) -> f64 {
        self.count[g] as f64 * (1.0 / self.config.groups[g].rate)
    }

    /// One reading of group g from `truth`: its entries' truth + bias + noise (the bias walks
    /// first), in the order of the group's entries; unused entries are 0.
    fn read(&mut self, g: usize, truth: &[f64; 12]) -> [f64; 3] {
        let sensor = self.config.groups[g];
        let entries = GROUPS[g].1;
        let sigma = if g == VELOCITY {
            sensor.sigma
                + self.config.velocity_noise_per_speed
                    * entries.iter().map(|&i| truth[i] * truth[i]).sum::<f64>().sqrt()
        } else {
            sensor.sigma
        };
        let step = sensor.bias_walk * (1.0 / sensor.rate).sqrt();
        let mut x = [0.0; 3];
        for (k, &i) in entries.iter().enumerate() {
            x[k] = noisy(&mut self.rng, &mut self.bias[i], step, sigma, truth[i]);
        }
        // Drawn only where outliers are on, so that without them the stream is the same.
        if g == POSITION && self.config.position_outlier_probability > 0.0 {
            let u: f64 = StandardUniform.sample(&mut self.rng);
            if u < self.config.position_outlier_probability {
                for xk in x.iter_mut().take(entries.len()) {
                    let n: f64 = StandardNormal.sample(&mut self.rng);
                    *xk += self.config.position_outlier_sigma * n;
                }
            }
        }
        x
    }

    /// Holds `x` (a reading of group g, from [`Self::read`]) and counts it.
    fn deliver(&mut self, g: usize, x: &[f64]) {
        for (k, &i) in GROUPS[g].1.iter().enumerate() {
            self.reading[i] = x[k];
        }
        self.count[g] += 1;
    }

    /// The held readings as (η_m, ν_m).
    pub fn measured(&self) -> (Vec6, Vec6) {
        (Vec6::from_column_slice(&self.reading[..6]), Vec6::from_column_slice(&self.reading[6..]))
    }

    /// How many readings each group (in the order of [`GROUPS`]) has delivered, the first at
    /// t = 0 included: a count that has not moved means the reading is the one held before.
    pub fn counts(&self) -> [u64; 5] {
        self.count
    }

    pub fn snapshot(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(SENSORS_SNAPSHOT_LEN);
        v.extend(self.reading);
        v.extend(self.bias);
        // Counts and word positions stay far below 2^53: an f64 holds them exactly.
        v.extend(self.count.map(|c| c as f64));
        let [px, py] = self.pending.unwrap_or([0.0; 2]);
        v.extend([f64::from(u8::from(self.pending.is_some())), px, py]);
        v.push(self.rng.get_word_pos() as f64);
        let a = &self.accel;
        v.extend(a.reading.iter().chain(&a.bias));
        v.extend([a.count as f64, a.rng.get_word_pos() as f64]);
        v
    }

    pub fn from_snapshot(config: SensorsConfig, s: &[f64]) -> Result<Self, PlantError> {
        config.validate()?;
        if s.len() != SENSORS_SNAPSHOT_LEN || s.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::OutOfRange {
                what: "sensors snapshot",
                value: s.len() as f64,
                expected: "SENSORS_SNAPSHOT_LEN finite numbers",
            });
        }
        let integer = |what: &'static str, x: f64| {
            if (0.0..=EXACT_INTEGERS).contains(&x) && x.fract() == 0.0 {
                Ok(x)
            } else {
                Err(PlantError::OutOfRange { what, value: x, expected: "an integer in [0, 2^53]" })
            }
        };
        let mut count = [0; 5];
        for (c, &x) in count.iter_mut().zip(&s[24..29]) {
            *c = integer("sensors snapshot reading count", x)? as u64;
        }
        let pending = match s[29] {
            0.0 => None,
            1.0 if config.position_latency > 0.0 => Some([s[30], s[31]]),
            flag => {
                return Err(PlantError::OutOfRange {
                    what: "sensors snapshot fix on its way",
                    value: flag,
                    expected: "0, or 1 with a position latency",
                })
            }
        };
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        rng.set_word_pos(integer("sensors snapshot word position", s[32])? as u128);
        let mut accel = Accelerometer::new(config.seed);
        accel.reading = std::array::from_fn(|i| s[33 + i]);
        accel.bias = std::array::from_fn(|i| s[36 + i]);
        accel.count = integer("sensors snapshot accelerometer count", s[39])? as u64;
        accel
            .rng
            .set_word_pos(integer("sensors snapshot accelerometer word position", s[40])? as u128);
        let arr = |a: usize| -> [f64; 12] { std::array::from_fn(|i| s[a + i]) };
        Ok(Self { config, reading: arr(0), bias: arr(12), count, pending, rng, accel })
    }
}

#[cfg(test)]
mod tests;
