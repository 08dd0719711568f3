"""The controller FMU's l-infinity (allocator 2) and box-constrained (allocator 3) allocations
against scipy's independent solvers: linprog (HiGHS) for the minimax LP and lsq_linear (BVLS) for
the bounded least squares, within 1e-6, on a few hundred demands with faults and infeasible ones.

The demands are the FMU's own control law tau for random poses; E is rebuilt here from (A.4).
"""
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from scipy.optimize import linprog, lsq_linear

import odin_numpy

F_MAX = 3.0
E = odin_numpy.E  # ODIN's thruster matrix (A.4), written independently of the Rust code
GROUPS = (([0, 1, 5], [0, 1, 2, 3]), ([2, 3, 4], [4, 5, 6, 7]))


def healths(rng, n):
    cases = [np.ones(8)]
    for i in range(8):
        h = np.ones(8)
        h[i] = 0
        cases.append(h)
        for j in range(i + 1, 8):
            h2 = h.copy()
            h2[j] = 0
            cases.append(h2)
    out = [cases[k % len(cases)] for k in range(n)]
    for k in range(0, n, 7):
        out[k] = rng.uniform(0.2, 1.0, 8)
    return out


class Controller:
    def __init__(self, path, allocator):
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"alloc{allocator}")
        self.fmu.instantiate(loggingOn=False)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.setInteger([self.vr["allocator"]], [allocator])
        self.fmu.setReal([self.vr["F_max"]], [F_MAX])
        self.fmu.exitInitializationMode()

    def vrs(self, name, n):
        return [self.vr[f"{name}[{i}]"] for i in range(1, n + 1)]

    def case(self, eta, nu, health):
        self.fmu.setReal(self.vrs("eta", 6) + self.vrs("nu", 6) + self.vrs("thruster_health", 8), list(eta) + list(nu) + list(health))
        tau = np.array(self.fmu.getReal(self.vrs("tau", 6)))
        forces = np.array(self.fmu.getReal(self.vrs("F_th", 8)))
        status = self.fmu.getInteger([self.vr["allocation_status"]])[0]
        err = self.fmu.getReal([self.vr["allocation_wrench_error"]])[0]
        return tau, forces, status, err

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def demands(ctrl, n, seed):
    rng = np.random.default_rng(seed)
    for k, h in enumerate(healths(rng, n)):
        # Alternate small and large pose errors so about half the demands exceed F_MAX.
        scale = 0.05 if k % 2 else 0.6
        eta = rng.normal(0, scale, 6) * np.array([1, 1, 1, 0.2, 0.2, 1])
        nu = rng.normal(0, 0.1, 6)
        yield h, ctrl.case(eta, nu, h)


def linprog_minimax(e_g, tau_g):
    """min t s.t. e_g F = tau_g (projected onto the range), |F_i| <= t; returns (F, t)."""
    tau_g = e_g @ np.linalg.lstsq(e_g, tau_g, rcond=None)[0]
    m = e_g.shape[1]
    c = np.r_[np.zeros(m), 1.0]
    a_ub = np.block([[np.eye(m), -np.ones((m, 1))], [-np.eye(m), -np.ones((m, 1))]])
    a_eq = np.c_[e_g, np.zeros(len(tau_g))]
    res = linprog(c, A_ub=a_ub, b_ub=np.zeros(2 * m), A_eq=a_eq, b_eq=tau_g, bounds=[(None, None)] * m + [(0, None)], method="highs")
    assert res.status == 0, res.message
    return res.x[:m], res.x[m]


@pytest.fixture(scope="module")
def minimax(controller_fmu):
    c = Controller(controller_fmu, 2)
    yield c
    c.close()


@pytest.fixture(scope="module")
def boxed(controller_fmu):
    c = Controller(controller_fmu, 3)
    yield c
    c.close()


def test_minimax_matches_linprog(minimax):
    above = 0
    for h, (tau, f, status, err) in demands(minimax, 300, 1):
        assert np.all(f[h == 0] == 0.0)
        e_h = E * h
        for rows, cols in GROUPS:
            cols = [c for c in cols if h[c] > 0]
            if not cols:
                continue
            f_ref, t_ref = linprog_minimax(e_h[np.ix_(rows, cols)], tau[rows])
            assert abs(np.abs(f[cols]).max() - t_ref) < 1e-6
            # ODIN's minimiser is unique (every null-space entry is nonzero), so F itself matches.
            np.testing.assert_allclose(f[cols], f_ref, atol=1e-6)
        rank = np.linalg.matrix_rank(e_h, tol=1e-9 * np.linalg.norm(e_h, 2))
        if rank < 6:
            assert status == 2
        else:
            assert np.linalg.norm(e_h @ f - tau) < 1e-9 * (1 + np.linalg.norm(tau))
            above += np.abs(f).max() > F_MAX
            assert status == (1 if np.abs(f).max() >= F_MAX * (1 - 1e-9) else 0)
        assert abs(err - np.linalg.norm(e_h @ f - tau)) < 1e-9
    assert above > 30, "too few demands beyond F_max to test the infeasible case"


def test_box_matches_lsq_linear(boxed):
    infeasible = 0
    eps = 1e-10 * np.linalg.eigvalsh(E.T @ E).max()
    for h, (tau, f, status, err) in demands(boxed, 300, 2):
        assert np.all(f[h == 0] == 0.0)
        assert np.abs(f).max() <= F_MAX * (1 + 1e-12)
        cols = np.flatnonzero(h > 0)
        e_h = (E * h)[:, cols]
        a = np.vstack([e_h, np.sqrt(eps) * np.eye(len(cols))])
        b = np.r_[tau, np.zeros(len(cols))]
        ref = lsq_linear(a, b, bounds=(-F_MAX, F_MAX), method="bvls", tol=1e-14, lsmr_tol=None)
        np.testing.assert_allclose(f[cols], ref.x, atol=1e-6)
        residual = np.linalg.norm(e_h @ f[cols] - tau)
        assert abs(err - residual) < 1e-9
        rank = np.linalg.matrix_rank(e_h, tol=1e-9 * np.linalg.norm(e_h, 2))
        if rank < 6:
            assert status == 2
        elif residual > 1e-6:
            infeasible += 1
            assert status == 1
    assert infeasible > 30, "too few infeasible demands"
