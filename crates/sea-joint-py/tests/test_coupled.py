import numpy as np
import pytest

import sea_joint as sj
from sea_helpers import DT, bits


def test_one_joint_coupled_step_equals_step_coupled(preset):
    a = sj.SeaJoint(preset, seed=1)
    b = sj.SeaJoint(preset, seed=1)
    for j in (a, b):
        j.set_command(sj.Position(0.2))
    coupler = sj.Coupler()
    q, qd, w = 0.0, 1.0, 25.0
    for _ in range(200):
        ta = coupler.step([a], DT, 1, [q], [qd], np.array([[w]]), [0.0])
        tb = b.step_coupled(DT, q, qd, w)
        assert bits(ta) == bits([tb])
        qd += DT * w * tb
        q += DT * qd
    assert coupler.steps == 200 and coupler.unconverged_steps == 0
    rep = coupler.last_report
    assert rep["predicted"] and not rep["unconverged"]


def test_two_coupled_dofs_conserve_energy(preset):
    # Two lossless passive SEAs on a 2-DOF body with a full (symmetric, positive definite)
    # inverse mass matrix, integrated by symplectic Euler: kinetic + stored energy is kept.
    p = preset.without_losses().passive()
    joints = [sj.SeaJoint(p), sj.SeaJoint(p)]
    m = np.array([[0.08, 0.02], [0.02, 0.05]])
    w = np.linalg.inv(m)
    q = np.zeros(2)
    qd = np.array([2.0, -1.0])
    for j, v in zip(joints, qd):
        j.reset(load_velocity_rad_s=float(v))

    def energy():
        return 0.5 * qd @ m @ qd + sum(j.stored_energy_j for j in joints)

    e0 = energy()
    worst = 0.0
    coupler = sj.Coupler()
    out = np.empty(2)
    for _ in range(5000):
        tau = coupler.step(joints, DT, 1, q, qd, w, None, out=out)
        assert tau is out
        qd = qd + DT * (w @ tau)
        q = q + DT * qd
        worst = max(worst, abs(energy() - e0) / e0)
    assert worst < 1e-6, worst
    assert coupler.unconverged_steps == 0


def test_coupled_step_function_and_errors(preset):
    a, b = sj.SeaJoint(preset), sj.SeaJoint(preset)
    w = np.eye(2) * 20.0
    tau = sj.coupled_step([a, b], DT, 1, np.zeros(2), np.zeros(2), w, np.zeros(2))
    assert tau.shape == (2,) and tau.dtype == np.float64
    with pytest.raises(ValueError, match="twice"):
        sj.coupled_step([a, a], DT, 1, np.zeros(2), np.zeros(2), w)
    with pytest.raises(ValueError, match="inverse_mass"):
        sj.coupled_step([a, b], DT, 1, np.zeros(2), np.zeros(2), np.eye(3))
    with pytest.raises(ValueError):
        sj.coupled_step([a, b], DT, 1, np.zeros(3), np.zeros(2), w)
    with pytest.raises(ValueError):
        sj.coupled_step([a, b], DT, 0, np.zeros(2), np.zeros(2), w)
    with pytest.raises(ValueError):
        sj.coupled_step([a, b], float("nan"), 1, np.zeros(2), np.zeros(2), w)
    with pytest.raises(ValueError):
        sj.coupled_step([a, b], DT, 1, np.array([0.0, np.nan]), np.zeros(2), w)
    with pytest.raises(ValueError):
        sj.coupled_step([a, b], DT, 1, np.zeros(2), np.zeros(2), w * np.nan)
    with pytest.raises(TypeError):
        sj.coupled_step([a, "b"], DT, 1, np.zeros(2), np.zeros(2), w)
    with pytest.raises(ValueError):
        sj.Coupler("sideways")
    assert sj.Coupler("explicit").coupling == "explicit"
