use super::*;

fn sea(seed: u64) -> WaveConfig {
    WaveConfig {
        significant_height: 0.5,
        peak_period: 5.0,
        gamma: 3.3,
        direction: 0.3,
        spreading: 0.0,
        components: 200,
        surface_z: -2.4,
        seed,
    }
}

#[test]
fn the_elevation_has_the_spectrums_variance_and_peak() {
    // 2 hours of ζ at one point, sampled at 0.1 s: variance Hs²/16 and the periodogram's
    // peak at ωₚ = 2π/Tp.
    let w = Waves::new(sea(1)).unwrap();
    let dt = 0.1;
    let z: Vec<f64> = (0..72_000).map(|k| w.elevation(0.0, 0.0, k as f64 * dt)).collect();
    let var = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
    assert!((var / (0.5f64 * 0.5 / 16.0) - 1.0).abs() < 0.1, "variance {var}");
    let omega_p = 2.0 * PI / 5.0;
    let power = |omega: f64| {
        let (mut re, mut im) = (0.0, 0.0);
        for (k, x) in z.iter().enumerate() {
            let (s, c) = (omega * k as f64 * dt).sin_cos();
            re += x * c;
            im += x * s;
        }
        re * re + im * im
    };
    // Smoothed over ±0.05 rad/s bands: the peak band beats bands well off the peak.
    let band = |omega: f64| (-5..=5).map(|j| power(omega + 0.01 * j as f64)).sum::<f64>();
    let peak = band(omega_p);
    assert!(
        peak > 2.0 * band(0.7 * omega_p) && peak > 2.0 * band(1.6 * omega_p),
        "the spectrum peaks at ωₚ"
    );
}

#[test]
fn one_component_decays_with_depth_as_the_closed_form_and_accelerates_as_the_water() {
    let c = WaveConfig { components: 1, surface_z: 0.0, ..sea(2) };
    let w = Waves::new(c).unwrap();
    let comp = &w.components[0];
    // Orbital speed amplitude a ω e^{−k d}: circles, |v| constant in time.
    for d in [0.0, 1.0, 3.0] {
        let p = Vec3::new(0.3, -0.2, d);
        let expected = comp.amplitude * comp.omega * (-comp.k * d).exp();
        for t in [0.0, 1.3, 7.7] {
            let (v, a) = w.kinematics(&p, t);
            assert!(
                (v.norm() - expected).abs() < 1e-12 * expected.max(1e-12),
                "d = {d}: |v| {} vs {expected}",
                v.norm()
            );
            // One component in deep water: (v·∇)v = ∇(|v|²/2), and |v|² = A² e^{−2kd}, so
            // Dv/Dt − ∂v/∂t = −k|v|² on the down axis (upwards) and nothing sideways.
            let h = 1e-6;
            let rate = (w.kinematics(&p, t + h).0 - w.kinematics(&p, t - h).0) / (2.0 * h);
            let convective = Vec3::new(0.0, 0.0, -comp.k * expected * expected);
            assert!(
                (a - rate - convective).norm() < 1e-6 * a.norm().max(1e-9),
                "d = {d}, t = {t}: a − ∂v/∂t = {:?}, closed form {convective:?}",
                a - rate
            );
        }
    }
    // The amplitude is Hs/(2√2)·... for one component: a²/2 = Hs²/16.
    assert!((comp.amplitude - 0.5 / 8f64.sqrt()).abs() < 1e-12);
    assert!(Waves::new(WaveConfig { peak_period: 0.0, ..sea(2) })
        .unwrap_err()
        .to_string()
        .contains("peak period"));
}

#[test]
fn the_acceleration_is_the_material_derivative_by_finite_differences() {
    // A short-crested sea of many components: Dv/Dt = ∂v/∂t + (v·∇)v with every derivative
    // taken by central differences of the velocity alone.
    let w = Waves::new(WaveConfig { spreading: 0.4, ..sea(5) }).unwrap();
    let vel = |p: Vec3, t: f64| w.kinematics(&p, t).0;
    let (h, dx) = (1e-5, 1e-5);
    let mut largest_convective = 0.0f64;
    for (k, t) in [0.0, 3.1, 40.7, 123.4].into_iter().enumerate() {
        let p = Vec3::new(0.7 * k as f64, -0.4, -1.2 + 0.3 * k as f64);
        let (v, a) = w.kinematics(&p, t);
        let rate = (vel(p, t + h) - vel(p, t - h)) / (2.0 * h);
        let mut convective = Vec3::zeros();
        for (axis, speed) in v.iter().enumerate() {
            let mut e = Vec3::zeros();
            e[axis] = dx;
            convective += (vel(p + e, t) - vel(p - e, t)) / (2.0 * dx) * *speed;
        }
        assert!(
            (a - rate - convective).norm() < 1e-7,
            "t = {t}: a {a:?}, ∂v/∂t + (v·∇)v {:?}",
            rate + convective
        );
        largest_convective = largest_convective.max(convective.norm());
    }
    // The convective term is there to be checked.
    assert!(largest_convective > 1e-3, "{largest_convective}");
}

/// The remainder of [`LocalWaves`] against the components summed at (p, t), bounded term by
/// term: with ρ_t = ω|s| and ρ_s = k(|Δp_h| + |Δd|), a component A e^{iθ₀} e^{z_t + z_s}
/// (z_t = −iωs, z_s its phase and decay change in space) is expanded as 1 + z_t + z_t²/2 + z_s,
/// which leaves at most ρ_t³/6 e^{ρ_s} + (ρ_t + ρ_t²/2) ρ_s e^{ρ_s} + ρ_s²/2 e^{ρ_s} of A (times ω
/// for ∂v/∂t). The convective term's gradient, kept to first order in time and zeroth in
/// space, leaves at most r_g = |e^{z} − 1 − z_t| ≤ ρ²/2 e^{ρ} + ρ_s (ρ = ρ_t + ρ_s) of kA per
/// entry; with |u·∇v| ≤ √3 |u| Σ kA, (v·∇)v is off by at most √3 (|v| Σ kA r_g + |Δv| Σ kA (1 + ρ_t)).
fn remainder_bound(w: &Waves, p0: &Vec3, t0: f64, p: &Vec3, t: f64) -> (f64, f64) {
    let d0 = (p0.z - w.config.surface_z).max(0.0);
    let dd = ((p.z - w.config.surface_z).max(0.0) - d0).abs();
    let dh = (p.x - p0.x).hypot(p.y - p0.y);
    let (mut bv, mut ba, mut grad_rem, mut grad) = (0.0, 0.0, 0.0, 0.0);
    for c in &w.components {
        let (rt, rs) = (c.omega * (t - t0).abs(), c.k * (dh + dd));
        let r = (rt.powi(3) / 6.0 + (rt + rt * rt / 2.0) * rs + rs * rs / 2.0) * rs.exp();
        let amp = c.amplitude * c.omega * (-c.k * d0).exp();
        bv += amp * r;
        ba += amp * c.omega * r;
        let rho = rt + rs;
        grad_rem += c.k * amp * (rho * rho / 2.0 * rho.exp() + rs);
        grad += c.k * amp * (1.0 + rt);
    }
    let v = w.kinematics(p, t).0.norm();
    (bv, ba + 3f64.sqrt() * (v * grad_rem + bv * grad))
}

#[test]
fn the_local_expansion_is_the_sum_of_the_components_to_its_remainder() {
    // The harbour's sea (Tp 4 s, short-crested), 1.2 m deep.
    let w = Waves::new(WaveConfig {
        significant_height: 0.3,
        peak_period: 4.0,
        spreading: 0.2,
        components: 100,
        ..sea(3)
    })
    .unwrap();
    let p0 = Vec3::new(3.0, -1.0, -1.2);
    for t0 in [0.0, 17.3, 250.01] {
        let l = w.local(&p0, t0);
        let (v0, a0) = w.kinematics(&p0, t0);
        let (lv, la) = l.kinematics(&p0, t0, w.config.surface_z);
        assert!(
            (lv - v0).norm() < 1e-14 && (la - a0).norm() < 1e-13,
            "at its point the expansion is the sum"
        );
        // Offsets as in a 0.01 s step of 4 sub-steps (s up to 7.5 ms) and beyond, at up to
        // 1 m/s: in time alone, in space alone (the gradients), and both.
        let mut worst = (0.0f64, 0.0f64);
        for (s, dp) in [
            (0.0075, Vec3::zeros()),
            (-0.005, Vec3::zeros()),
            (0.02, Vec3::zeros()),
            (0.0, Vec3::new(0.006, 0.0, 0.0)),
            (0.0, Vec3::new(0.0, -0.006, 0.0)),
            (0.0, Vec3::new(0.0, 0.0, 0.006)),
            (0.0, Vec3::new(0.0, 0.0, -0.006)),
            (0.0025, Vec3::new(0.002, 0.001, -0.001)),
            (0.0075, Vec3::new(-0.005, 0.004, 0.003)),
        ] {
            let (p, t) = (p0 + dp, t0 + s);
            let (v, a) = w.kinematics(&p, t);
            let (ev, ea) = l.kinematics(&p, t, w.config.surface_z);
            let (bv, ba) = remainder_bound(&w, &p0, t0, &p, t);
            let (dv, da) = ((ev - v).norm(), (ea - a).norm());
            assert!(
                dv <= bv + 1e-15 && da <= ba + 1e-14,
                "s = {s}, Δp = {dp:?}: |Δv| {dv:e} > {bv:e} or |Δa| {da:e} > {ba:e}"
            );
            // A wrong first-order term would be off by ρ |v|, far beyond the bound: the check has teeth.
            if s.abs() <= 0.0075 {
                worst = (worst.0.max(dv / v.norm()), worst.1.max(da / a.norm()));
            }
        }
        println!(
            "t0 = {t0}: worst relative error within a step: velocity {:.1e}, acceleration {:.1e}",
            worst.0, worst.1
        );
        assert!(worst.0 < 1e-4 && worst.1 < 1e-3, "{worst:?}");
    }
}

#[test]
fn a_step_expands_once_and_again_beyond_its_reach() {
    let mut w = Waves::new(WaveConfig { peak_period: 4.0, components: 50, ..sea(4) }).unwrap();
    let p0 = Vec3::new(0.5, 0.2, -1.0);
    w.start_step();
    let first = w.kinematics_in_step(&p0, 10.0);
    let direct = w.kinematics(&p0, 10.0);
    assert!((first.0 - direct.0).norm() < 1e-14 && (first.1 - direct.1).norm() < 1e-13);
    // Within reach: the expansion about (p0, 10.0), not a new one.
    let p1 = p0 + Vec3::new(0.001, 0.0, 0.0);
    assert_eq!(
        w.kinematics_in_step(&p1, 10.0025),
        w.local(&p0, 10.0).kinematics(&p1, 10.0025, -2.4)
    );
    // 0.1 s later is beyond ω_max · 0.1 s = 0.47 rad: expanded afresh there, so the sum itself.
    let late = w.kinematics_in_step(&p1, 10.1);
    let direct = w.kinematics(&p1, 10.1);
    assert!((late.0 - direct.0).norm() < 1e-14 && (late.1 - direct.1).norm() < 1e-13);
    // So is a position beyond k_max · 2 cm.
    let far = p1 + Vec3::new(0.0, 0.0, 0.05);
    let at_far = w.kinematics_in_step(&far, 10.1);
    assert!((at_far.0 - w.kinematics(&far, 10.1).0).norm() < 1e-14);
    // start_step forgets: the same call after it is the expansion about the new point.
    w.start_step();
    assert_eq!(
        w.kinematics_in_step(&p1, 10.0025),
        w.local(&p1, 10.0025).kinematics(&p1, 10.0025, -2.4)
    );
}
