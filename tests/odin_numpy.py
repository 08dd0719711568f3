"""An independent numpy implementation of the paper's control law and allocation, written from the
paper and scenario.md for the tests; it shares no code with the Rust crates.

Where the Rust code writes derivatives out by hand, this file differentiates numerically by the
complex step (exact to rounding for analytic functions): d/dt J(η)^-1 a(t), and the regressor is
built as the model's response to unit parameter vectors (the model is linear in θ).
"""
import numpy as np

R_ODIN, MASS, Z_G, RHO_V, RHO, G = 0.31, 125.0, 0.05, 965.0, 1000.0, 9.81
D_T1, D_R1, D_R2 = -248.0, -280.0, -230.0
R_V, R_H = 0.381, 0.508

X_UDOT = 2.0 / 3.0 * np.pi * RHO * R_ODIN**3
INERTIA = 8.0 / 15.0 * np.pi * RHO_V * R_ODIN**5
WEIGHT = MASS * G
BUOYANCY = RHO * G * 4.0 / 3.0 * np.pi * R_ODIN**3
THETA = np.array([MASS + X_UDOT, MASS * Z_G, INERTIA, -D_T1, -D_R1, -D_R2, WEIGHT - BUOYANCY, Z_G * WEIGHT])

_s = np.sin(np.pi / 4)
E = np.array([
    [_s, -_s, -_s, _s, 0, 0, 0, 0],
    [_s, _s, -_s, -_s, 0, 0, 0, 0],
    [0, 0, 0, 0, -1, -1, -1, -1],
    [0, 0, 0, 0, R_V * _s, R_V * _s, -R_V * _s, -R_V * _s],
    [0, 0, 0, 0, R_V * _s, -R_V * _s, -R_V * _s, R_V * _s],
    [R_H, -R_H, R_H, -R_H, 0, 0, 0, 0],
], dtype=float)

DEFAULTS = dict(kappa_r=0.25, k_p=28.0, alpha=1.0, K_v=np.array([1.08, 1.08, 1.08, 1.1, 1.1, 1.1]))
THETA_HAT_0 = 0.85 * THETA
L_D = THETA_HAT_0**2


def skew(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]], dtype=a.dtype)


def jacobian(eta):
    phi, th, psi = eta[3], eta[4], eta[5]
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(th), np.sin(th), np.cos(psi), np.sin(psi)
    rx = np.array([[1, 0, 0], [0, cf, -sf], [0, sf, cf]])
    ry = np.array([[ct, 0, st], [0, 1, 0], [-st, 0, ct]])
    rz = np.array([[cp, -sp, 0], [sp, cp, 0], [0, 0, 1]])
    t = np.array([[1, sf * st / ct, cf * st / ct], [0, cf, -sf], [0, sf / ct, cf / ct]])
    j = np.zeros((6, 6), dtype=np.result_type(eta, float))
    j[:3, :3] = rz @ ry @ rx
    j[3:, 3:] = t
    return j


def mass_matrix(theta):
    """M = M_RB + M_A with r_G = (0, 0, z_G): θ₁ = m + X_u̇, θ₂ = m z_G, θ₃ = I."""
    m = np.zeros((6, 6))
    m[:3, :3] = theta[0] * np.eye(3)
    m[:3, 3:] = -theta[1] * skew(np.array([0.0, 0.0, 1.0]))
    m[3:, :3] = theta[1] * skew(np.array([0.0, 0.0, 1.0]))
    m[3:, 3:] = theta[2] * np.eye(3)
    return m


def model_terms(theta, eta, nu, nu_r, nu_r_dot):
    """M(θ) ν̇_r + C(ν; θ) ν_r + D(ν; θ) ν_r + g(η; θ), straight from Fossen's matrices."""
    m = mass_matrix(theta)
    a1 = m[:3, :3] @ nu[:3] + m[:3, 3:] @ nu[3:]
    a2 = m[3:, :3] @ nu[:3] + m[3:, 3:] @ nu[3:]
    c = np.zeros((6, 6))
    c[:3, 3:] = -skew(a1)
    c[3:, :3] = -skew(a1)
    c[3:, 3:] = -skew(a2)
    d = np.diag(np.concatenate([theta[3] * np.abs(nu[:3]), theta[4] * np.abs(nu[3:]) + theta[5]]))
    phi, th = eta[3], eta[4]
    g = np.array([
        theta[6] * np.sin(th), -theta[6] * np.cos(th) * np.sin(phi), -theta[6] * np.cos(th) * np.cos(phi),
        theta[7] * np.cos(th) * np.sin(phi), theta[7] * np.sin(th), 0.0,
    ])
    return m @ nu_r_dot + c @ nu_r + d @ nu_r + g


def rates(eta, nu, tau):
    """(η̇, ν̇) of (A.1) for ODIN's true parameters: M ν̇ = τ − C(ν)ν − D(ν)ν − g(η)."""
    rest = model_terms(THETA, eta, nu, nu, np.zeros(6))
    return jacobian(eta) @ nu, np.linalg.solve(mass_matrix(THETA), tau - rest)


def regressor(eta, nu, nu_r, nu_r_dot):
    return np.column_stack([model_terms(np.eye(8)[k], eta, nu, nu_r, nu_r_dot) for k in range(8)])


def scenario_path(t):
    w, wz = 2 * np.pi / 100, 2 * np.pi / 150
    pos = np.array([1.5 * np.cos(w * t), 1.5 * np.sin(w * t), -1.2 + 0.25 * (1 - np.cos(wz * t)), 0, 0, 0])
    vel = np.array([-1.5 * w * np.sin(w * t), 1.5 * w * np.cos(w * t), 0.25 * wz * np.sin(wz * t), 0, 0, 0])
    acc = np.array([-1.5 * w**2 * np.cos(w * t), -1.5 * w**2 * np.sin(w * t), 0.25 * wz**2 * np.cos(wz * t), 0, 0, 0])
    return pos, vel, acc


def _nu_r(eta, eta_d, eta_d_dot, s, s_dot, kappa_r, k_p, alpha):
    delta = eta - eta_d
    f = np.sum(s * delta**2) - kappa_r**2
    active = f if np.real(f) > 0 else 0.0
    e = 2 * k_p * active * delta
    a = eta_d_dot - 0.5 * s_dot / s * delta - alpha * e / s
    return np.linalg.solve(jacobian(eta), a), e, f


def law(eta, nu, ref, theta_hat, kappa_r, k_p, alpha, K_v):
    """τ, r, Y, f and θ̂̇ of the law. ref = (eta_d, eta_d_dot, eta_d_ddot, s, s_dot, s_ddot)."""
    eta_d, eta_d_dot, eta_d_ddot, s, s_dot, s_ddot = ref
    nu_r, e, f = _nu_r(eta, eta_d, eta_d_dot, s, s_dot, kappa_r, k_p, alpha)
    # ν̇_r by the complex step along the motion: η(t) = η + t J ν, η_d(t) = η_d + t η̇_d, ...
    h = 1e-30
    eta_dot = jacobian(eta) @ nu
    nu_r_c, _, _ = _nu_r(eta + 1j * h * eta_dot, eta_d + 1j * h * eta_d_dot, eta_d_dot + 1j * h * eta_d_ddot,
                         s + 1j * h * s_dot, s_dot + 1j * h * s_ddot, kappa_r, k_p, alpha)
    nu_r_dot = np.imag(nu_r_c) / h
    r = nu - nu_r
    y = regressor(eta, nu, nu_r, nu_r_dot)
    tau = -alpha * jacobian(eta).T @ (s * e) - K_v * r + y @ theta_hat
    return dict(tau=tau, r=r, Y=y, f=f, theta_hat_dot=-L_D * (y.T @ r))


def allocate(tau, health):
    e_h = E * np.asarray(health)[None, :]
    forces = np.linalg.pinv(e_h, rcond=1e-9) @ tau
    return forces, e_h @ forces
