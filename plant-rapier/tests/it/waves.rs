//! ODIN in waves (docs/ocean.md): nearly neutrally buoyant (ρ∇ = 124.8 kg against m = 125 kg),
//! a sphere in a wave field moves with the water, since the Froude–Krylov and added-mass force
//! (ρ∇ + X_u̇) a_w accelerates its mass and added mass (m + X_u̇) nearly as the water, and the drag
//! pulls it the rest of the way. Without that force it would lag the orbital motion.

use plant_rapier::waves::{WaveConfig, Waves};
use plant_rapier::{PlantConfig, RapierPlant, Vec3, Vec6};

fn sea() -> WaveConfig {
    WaveConfig {
        significant_height: 1.0,
        peak_period: 6.0,
        gamma: 3.3,
        direction: 0.5,
        spreading: 0.0,
        components: 100,
        surface_z: -2.4,
        seed: 9,
    }
}

#[test]
fn a_nearly_neutral_sphere_moves_with_the_water_in_waves() {
    // Started with the water's velocity (level, so ν = v_w): started from rest it would keep the
    // difference for tens of seconds, as the purely quadratic drag takes a small slip out slowly.
    let waves = Waves::new(sea()).unwrap();
    let start = Vec3::new(0.0, 0.0, -1.2);
    let (v0, _) = waves.kinematics(&start, 0.0);
    let config = PlantConfig {
        eta0: Vec6::new(start.x, start.y, start.z, 0.0, 0.0, 0.0),
        nu0: Vec6::new(v0.x, v0.y, v0.z, 0.0, 0.0, 0.0),
        waves: Some(sea()),
        ..PlantConfig::default()
    };
    let mut plant = RapierPlant::new(config).unwrap();
    let (mut worst, mut largest) = (0.0f64, 0.0f64);
    for _ in 0..6000 {
        plant.step(0.01);
        let eta = plant.eta();
        let (v_water, _) = waves.kinematics(&Vec3::new(eta[0], eta[1], eta[2]), plant.time());
        // The vehicle's horizontal velocity in the earth frame (level attitude: ν's u, v rotated by ψ).
        let (s, c) = eta[5].sin_cos();
        let nu = plant.nu();
        let v = Vec3::new(c * nu[0] - s * nu[1], s * nu[0] + c * nu[1], 0.0);
        let w = Vec3::new(v_water.x, v_water.y, 0.0);
        worst = worst.max((v - w).norm());
        largest = largest.max(w.norm());
    }
    println!("orbital speed up to {largest:.3} m/s, the vehicle off it by at most {worst:.4} m/s");
    assert!(largest > 0.2, "the sea moves the water: {largest}");
    assert!(worst < 0.1 * largest, "the vehicle should move with the water: {worst} vs {largest}");
}

#[test]
fn a_neutral_sphere_in_waves_follows_a_particle_of_the_water() {
    // The force follows the water's own acceleration Dv/Dt, so a neutral body moves as a particle
    // of the water does: dx/dt = v(x, t), integrated here by RK4 on the field alone. Pushed by
    // ∂v/∂t at its moving position instead, it would feel −(ρ∇ + X_u̇)⟨(v·∇)v⟩ = (ρ∇ + X_u̇) k|v|²
    // downwards on average and sink away from the particle (4 m in these 2 minutes).
    let mut params = plant_rapier::PlantConfig::default().params;
    params.mass = params.buoyancy() / params.gravity;
    let start = Vec3::new(0.0, 0.0, -1.0);
    let sea = WaveConfig { significant_height: 0.5, peak_period: 5.0, ..sea() };
    let waves = Waves::new(sea).unwrap();
    let (v0, _) = waves.kinematics(&start, 0.0);
    let config = PlantConfig {
        params,
        eta0: Vec6::new(start.x, start.y, start.z, 0.0, 0.0, 0.0),
        nu0: Vec6::new(v0.x, v0.y, v0.z, 0.0, 0.0, 0.0),
        waves: Some(sea),
        ..PlantConfig::default()
    };
    let mut plant = RapierPlant::new(config).unwrap();
    let flow = |x: &Vec3, t: f64| waves.kinematics(x, t).0;
    let (mut particle, h) = (start, 0.01);
    let (mut worst, mut heave) = (0.0f64, 0.0f64);
    for k in 0..12_000 {
        let t = k as f64 * h;
        let k1 = flow(&particle, t);
        let k2 = flow(&(particle + k1 * (h / 2.0)), t + h / 2.0);
        let k3 = flow(&(particle + k2 * (h / 2.0)), t + h / 2.0);
        let k4 = flow(&(particle + k3 * h), t + h);
        particle += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        plant.step(h);
        let eta = plant.eta();
        worst = worst.max((Vec3::new(eta[0], eta[1], eta[2]) - particle).norm());
        heave = heave.max((particle.z - start.z).abs());
    }
    println!("over 120 s the water heaves up to {heave:.3} m; the sphere is off its particle by at most {worst:.4} m");
    assert!(heave > 0.1, "the waves heave the water: {heave}");
    // The quadratic drag holds a body against a mean force F only at the slip √(F/|d_t1|): what is
    // left (2 cm in 120 s, 0.2 mm/s, about 1e-5 N: the waves' third order and the pitch that the
    // offset centre of gravity lets them excite) is five orders below the force the old sum gave.
    assert!(worst < 0.05, "a neutral sphere should move with the water: {worst} m");
}

#[test]
fn waves_with_the_same_seed_repeat_and_the_default_sea_is_flat() {
    let run = |waves: Option<WaveConfig>| {
        let mut p = RapierPlant::new(PlantConfig { waves, ..PlantConfig::default() }).unwrap();
        for _ in 0..500 {
            p.step(0.01);
        }
        p.eta()
    };
    assert_eq!(run(Some(sea())), run(Some(sea())));
    assert_ne!(run(Some(sea())), run(Some(WaveConfig { seed: 10, ..sea() })));
    // A flat sea, no thrust, no current: nothing moves ODIN sideways (it only sinks by its 2 N).
    let still = run(None);
    assert_eq!((still[0], still[1]), (1.5, 0.0));
    let wavy = run(Some(sea()));
    assert!((wavy[0] - 1.5).hypot(wavy[1]) > 0.05, "the waves move it: {wavy}");
}

// Linear (Airy) theory against the field at arbitrary points: ζ = Σ aᵢ cos θᵢ (up) and the NED
// velocity u_h = Σ Aᵢ cos θᵢ [cos βᵢ, sin βᵢ], w = −Σ Aᵢ sin θᵢ, Aᵢ = aᵢ ωᵢ e^{−kᵢ d}, is the
// gradient of a potential with ∇²φ = 0, and the free surface moves with the water.

/// g as the wave model takes it (deep water: k = ω²/g, phase speed ω/k = g/ω).
const G: f64 = 9.81;

/// A few long-crested components and a short-crested sea of many: the checks below hold for any sea.
fn seas() -> [WaveConfig; 2] {
    let few = WaveConfig {
        significant_height: 0.6,
        peak_period: 4.0,
        components: 5,
        direction: 0.9,
        seed: 21,
        ..sea()
    };
    let spread = WaveConfig {
        significant_height: 0.5,
        peak_period: 5.0,
        components: 150,
        direction: -0.4,
        spreading: 0.5,
        seed: 22,
        ..sea()
    };
    [few, spread]
}

/// Points and times to check at, `depth` below the mean surface.
fn samples(surface_z: f64, depth: f64) -> impl Iterator<Item = (Vec3, f64)> {
    [(0.0, 0.0, 0.0), (3.7, -1.2, 13.1), (-20.0, 8.5, 101.7), (55.0, 40.0, 777.7)]
        .into_iter()
        .map(move |(x, y, t)| (Vec3::new(x, y, surface_z + depth), t))
}

#[test]
fn at_the_surface_the_water_rises_as_the_elevation_does() {
    // NED w is down, ζ up: at d = 0 the kinematic surface condition is w = −∂ζ/∂t. ∂ζ/∂t by a
    // central difference in time (error h² ω³ a/6 ≈ 10⁻¹⁰ m/s, rounding ≈ 10⁻¹² m/s).
    let h = 1e-4;
    for config in seas() {
        let waves = Waves::new(config).unwrap();
        let mut largest = 0.0f64;
        for (p, t) in samples(config.surface_z, 0.0) {
            let w = waves.kinematics(&p, t).0.z;
            let rate =
                (waves.elevation(p.x, p.y, t + h) - waves.elevation(p.x, p.y, t - h)) / (2.0 * h);
            assert!(
                (w + rate).abs() < 1e-8,
                "seed {}: w = {w} against −∂ζ/∂t = {}",
                config.seed,
                -rate
            );
            largest = largest.max(w.abs());
        }
        // The check has teeth: the surface moves by far more than the tolerance.
        assert!(largest > 0.05, "seed {}: the surface hardly moves ({largest} m/s)", config.seed);
    }
}

/// ∂v/∂x, ∂v/∂y, ∂v/∂z at p by central differences (in NED; z moves the depth d = z − surface_z).
fn velocity_gradient(waves: &Waves, p: &Vec3, t: f64, h: f64) -> [Vec3; 3] {
    let axis = |e: Vec3| {
        (waves.kinematics(&(p + e * h), t).0 - waves.kinematics(&(p - e * h), t).0) / (2.0 * h)
    };
    [axis(Vec3::x()), axis(Vec3::y()), axis(Vec3::z())]
}

#[test]
fn below_the_surface_the_flow_is_incompressible_and_irrotational() {
    // Central differences with h = 10⁻⁴ m: the truncation is (k h)²/6 ≈ 10⁻⁸ of each derivative,
    // the rounding ε|v|/h ≈ 10⁻¹² m/s. Each sum of derivatives is compared with the sum of its
    // terms' magnitudes: with w's sign flipped, ∂w/∂z and ∂u/∂x + ∂v/∂y add instead of cancel,
    // as do ∂u/∂z and −∂w/∂x, and the ratio is of order 1.
    let h = 1e-4;
    for config in seas() {
        let waves = Waves::new(config).unwrap();
        for depth in [0.3, 1.2, 3.0] {
            for (p, t) in samples(config.surface_z, depth) {
                let [dx, dy, dz] = velocity_gradient(&waves, &p, t, h);
                let check = |what: &str, terms: [f64; 3]| {
                    let (sum, scale) =
                        (terms.iter().sum::<f64>(), terms.iter().map(|x| x.abs()).sum::<f64>());
                    assert!(sum.abs() <= 1e-6 * scale + 1e-11, "seed {}, d = {depth}, t = {t}: {what} = {sum:e} against terms of {scale:e}", config.seed);
                };
                check("∇·v", [dx.x, dy.y, dz.z]);
                check("(∇×v)_x", [dy.z, -dz.y, 0.0]);
                check("(∇×v)_y", [dz.x, -dx.z, 0.0]);
                check("(∇×v)_z", [dx.y, -dy.x, 0.0]);
            }
        }
    }
}

#[test]
fn a_long_crested_component_travels_along_its_direction_at_the_phase_speed() {
    // One component heading β: its crests move at c = ω/k = g/ω along [cos β, sin β], so
    // ζ(x + c t cos β, y + c t sin β, t) = ζ(x, y, 0). Over 100 s the phase runs ~150 rad: a k off by
    // 10⁻⁴ (g = 9.80665 for 9.81) would be 0.015 rad, 0.015 a, out.
    let beta: f64 = 0.7;
    let config = WaveConfig { components: 1, direction: beta, seed: 23, ..sea() };
    let waves = Waves::new(config).unwrap();
    let omega = waves.frequencies().next().unwrap();
    let c = G / omega;
    let a = 1.0 / 8f64.sqrt(); // one component: a²/2 = Hs²/16
                               // The largest |ζ(x + s t cos b, y + s t sin b, t) − ζ(x, y, 0)| over the points and times.
    let drift = |speed: f64, b: f64| {
        let mut worst = 0.0f64;
        for (x, y) in [(0.0, 0.0), (4.3, -7.1), (-30.0, 12.0)] {
            for t in [0.37, 5.0, 23.9, 100.0] {
                let moved = waves.elevation(x + speed * t * b.cos(), y + speed * t * b.sin(), t);
                worst = worst.max((moved - waves.elevation(x, y, 0.0)).abs());
            }
        }
        worst
    };
    assert!(
        drift(c, beta) < 1e-9 * a,
        "riding the crest at c = g/ω along β: ζ off by {:e} m",
        drift(c, beta)
    );
    // Riding at the group speed c/2, or across the crests, does not keep the phase: the check can fail.
    assert!(
        drift(0.5 * c, beta) > 0.1 * a && drift(c, beta + 0.5 * std::f64::consts::PI) > 0.1 * a
    );
}

#[test]
fn the_orbits_turn_forward_under_a_crest_and_down_behind_it() {
    // One component heading north (β = 0): at a fixed point θ = θ₀ − ω t, so with A = a ω e^{−k d}
    // the NED velocity is (A cos θ, 0, −A sin θ): under the crest (θ = 0) the water moves forward
    // (+u), a quarter period later (θ = −π/2, the surface falling) down (+w), then back under the
    // trough and up. The velocity turns from +x towards +z: v × dv/dt = (0, −A² ω, 0) (heading × down).
    // θ₀ from the elevation alone: ζ(0) = a cos θ₀, ζ(T/4) = a sin θ₀.
    let config = WaveConfig { components: 1, direction: 0.0, surface_z: 0.0, seed: 24, ..sea() };
    let waves = Waves::new(config).unwrap();
    let omega = waves.frequencies().next().unwrap();
    let (k, period) = (omega * omega / G, 2.0 * std::f64::consts::PI / omega);
    let (x, y, depth) = (2.0, -1.0, 1.5);
    let (z0, z1) = (waves.elevation(x, y, 0.0), waves.elevation(x, y, period / 4.0));
    let crest = z1.atan2(z0).rem_euclid(2.0 * std::f64::consts::PI) / omega;
    let speed = z0.hypot(z1) * omega * (-k * depth).exp();
    let p = Vec3::new(x, y, depth);
    let v_at = |quarter: f64| waves.kinematics(&p, crest + quarter * period / 4.0).0 / speed;
    assert!((waves.elevation(x, y, crest) - z0.hypot(z1)).abs() < 1e-12, "the crest is there");
    for (quarter, expected) in
        [(0.0, Vec3::x()), (1.0, Vec3::z()), (2.0, -Vec3::x()), (3.0, -Vec3::z())]
    {
        let v = v_at(quarter);
        assert!(
            (v - expected).norm() < 1e-9,
            "{quarter} quarters after the crest: v/A = {v:?}, expected {expected:?}"
        );
    }
    let h = 1e-5;
    for t in [0.0, 0.3, 1.1, 2.9, 4.4] {
        let rate = (waves.kinematics(&p, t + h).0 - waves.kinematics(&p, t - h).0) / (2.0 * h);
        let turn = waves.kinematics(&p, t).0.cross(&rate);
        let expected = Vec3::new(0.0, -speed * speed * omega, 0.0);
        assert!(
            (turn - expected).norm() < 1e-6 * expected.norm(),
            "t = {t}: v × dv/dt = {turn:?}, expected {expected:?}"
        );
    }
}

/// JONSWAP written out (Fossen 2011, §8.2) and normalised as the model normalises it: the
/// variance Hs²/16 over the components' band [0.5 ωₚ, 3 ωₚ].
struct Jonswap {
    omega_p: f64,
    gamma: f64,
    scale: f64,
}

impl Jonswap {
    fn new(hs: f64, tp: f64, gamma: f64) -> Self {
        let omega_p = 2.0 * std::f64::consts::PI / tp;
        let mut s = Jonswap { omega_p, gamma, scale: 1.0 };
        s.scale = hs * hs / 16.0 / s.integral(0.5 * omega_p, 3.0 * omega_p);
        s
    }

    fn density(&self, omega: f64) -> f64 {
        let wp = self.omega_p;
        let sigma = if omega <= wp { 0.07 } else { 0.09 };
        let r = (-(omega - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp();
        self.scale * omega.powi(-5) * (-1.25 * (wp / omega).powi(4)).exp() * self.gamma.powf(r)
    }

    /// ∫ S dω over [lo, hi] by Simpson's rule (2000 intervals: the peak's width σ ωₚ spans hundreds).
    fn integral(&self, lo: f64, hi: f64) -> f64 {
        let n = 2000;
        let h = (hi - lo) / n as f64;
        let f = |i: usize| {
            self.density(lo + i as f64 * h)
                * if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                }
        };
        (0..=n).map(f).sum::<f64>() * h / 3.0
    }
}

/// The energy of ζ(t) at the origin in each band [edges[j], edges[j+1]) from a Hann-windowed
/// periodogram of `n` samples `dt` apart: one-sided P(ωₘ) = |Σ wₙ ζₙ e^{−iωₘ tₙ}|² dt / (π Σ wₙ²) at
/// ωₘ = 2π m / (n dt), so that a line of amplitude a gives Σ P Δω = a²/2.
fn band_energies(waves: &Waves, n: usize, dt: f64, edges: &[f64]) -> Vec<f64> {
    let window: Vec<f64> =
        (0..n).map(|i| (std::f64::consts::PI * i as f64 / n as f64).sin().powi(2)).collect();
    let x: Vec<f64> =
        (0..n).map(|i| window[i] * waves.elevation(0.0, 0.0, i as f64 * dt)).collect();
    let d_omega = 2.0 * std::f64::consts::PI / (n as f64 * dt);
    let norm = dt / (std::f64::consts::PI * window.iter().map(|w| w * w).sum::<f64>());
    let power = |m: usize| {
        // e^{−iωₘ tₙ} by rotation: cheaper than a sin_cos per sample, and 10⁻¹³ off over the record.
        let (rs, rc) = (-(m as f64) * d_omega * dt).sin_cos();
        let (mut zr, mut zi, mut re, mut im) = (1.0, 0.0, 0.0, 0.0);
        for xi in &x {
            re += xi * zr;
            im += xi * zi;
            (zr, zi) = (zr * rc - zi * rs, zr * rs + zi * rc);
        }
        (re * re + im * im) * norm
    };
    edges
        .windows(2)
        .map(|e| {
            ((e[0] / d_omega).ceil() as usize..(e[1] / d_omega).ceil() as usize)
                .map(power)
                .sum::<f64>()
                * d_omega
        })
        .collect()
}

#[test]
fn the_elevations_periodogram_is_the_jonswap_spectrum_band_by_band() {
    // 250 components (bins of 0.01 ωₚ) and 34 min of ζ at 0.5 s (Nyquist 6.3 rad/s > 3 ωₚ), 16
    // seeds averaged; bands of 0.1 ωₚ from 0.7 to 2.5 ωₚ, their edges on the components' bins so
    // that a component's random place in its bin does not move it between bands. What is left
    // is the periodogram's own scatter (neighbouring lines beat within a record): 4.4 % at worst
    // here, 7 % with 4 seeds, so the 10 % bound is about twice the scatter. Each band's
    // energy against ∫ S dω of the closed form, normalised as the model is (Hs²/16 over
    // [0.5, 3] ωₚ). γ = 3.3 puts about twice γ = 1's energy in the bands about the peak and about a
    // third less in the tails: each periodogram must match its own γ and miss the other near ωₚ.
    let (hs, tp, seeds) = (1.0, 5.0, 16);
    let omega_p = 2.0 * std::f64::consts::PI / tp;
    let edges: Vec<f64> = (7..=25).map(|j| 0.1 * j as f64 * omega_p).collect();
    let measured = |gamma: f64| {
        let mut sum = vec![0.0; edges.len() - 1];
        for seed in 1..=seeds {
            let config = WaveConfig {
                significant_height: hs,
                peak_period: tp,
                gamma,
                components: 250,
                seed,
                ..sea()
            };
            for (s, e) in
                sum.iter_mut().zip(band_energies(&Waves::new(config).unwrap(), 4096, 0.5, &edges))
            {
                *s += e / seeds as f64;
            }
        }
        sum
    };
    let expected = |gamma: f64| {
        let s = Jonswap::new(hs, tp, gamma);
        edges.windows(2).map(|e| s.integral(e[0], e[1])).collect::<Vec<_>>()
    };
    let (m33, m1, e33, e1) = (measured(3.3), measured(1.0), expected(3.3), expected(1.0));
    let mut worst = 0.0f64;
    for j in 0..e33.len() {
        let band = (edges[j] / omega_p, edges[j + 1] / omega_p);
        for (gamma, m, e) in [(3.3, m33[j], e33[j]), (1.0, m1[j], e1[j])] {
            worst = worst.max((m / e - 1.0).abs());
            assert!(
                (m / e - 1.0).abs() < 0.1,
                "γ = {gamma}, band {band:.1?} ωₚ: {m:.4e} m² against {e:.4e}"
            );
        }
        // About the peak the two spectra differ by far more than the tolerance.
        if (0.85..1.05).contains(&band.0) {
            println!("band {band:.1?} ωₚ: γ = 3.3's periodogram / γ = 1's S {:.3}, γ = 1's / γ = 3.3's S {:.3}", m33[j] / e1[j], m1[j] / e33[j]);
            assert!(
                m33[j] / e1[j] > 1.5 && m1[j] / e33[j] < 0.7,
                "band {band:.1?} ωₚ: γ = 3.3 and 1 cannot be told apart"
            );
        }
    }
    println!("periodogram against JONSWAP: worst band off by {:.1} %", 100.0 * worst);
}
