import copy
import pickle

import numpy as np
import pytest

import sea_joint as sj
from sea_helpers import DT, bits, load_path, run_explicit, same_bits

E, J = 3, 4


def bank_inputs(k, shape=(E, J)):
    q, qd = load_path(k)
    # Each joint its own load: offsets keep the columns apart.
    off = np.arange(shape[0] * shape[1], dtype=float).reshape(shape) * 1e-3
    return np.full(shape, q) + off, np.full(shape, qd)


def run_bank(bank, steps, start=0):
    out = []
    for k in range(start, start + steps):
        q, qd = bank_inputs(k, bank.shape)
        out.append(bank.step(DT, q, qd))
    return np.array(out)


def test_seeds_layout_and_column_equals_seajoint(preset):
    bank = sj.SeaBank(preset, (E, J), seed=100)
    assert bank.shape == (E, J) and bank.size == len(bank) == E * J
    assert np.array_equal(bank.seeds(), 100 + np.arange(E * J).reshape(E, J))
    bank.set_torque(0.8)
    torques = run_bank(bank, 200)
    for e, j in [(0, 0), (1, 2), (2, 3)]:
        joint = sj.SeaJoint(preset, seed=100 + e * J + j)
        joint.set_command(sj.Torque(0.8))
        ref = []
        for k in range(200):
            q, qd = bank_inputs(k)
            ref.append(joint.step(DT, q[e, j], qd[e, j]))
        assert bits(torques[:, e, j]) == bits(ref)
    b2 = sj.SeaBank(preset, (E, J), seed=101)
    b2.set_torque(0.8)
    assert bits(run_bank(b2, 200)[:, 0, 0]) != bits(torques[:, 0, 0])


def test_parallel_equals_sequential(preset):
    shape = (16, 32)  # 512 joints: above the parallel threshold
    a = sj.SeaBank(preset, shape, seed=3, parallel=True)
    b = sj.SeaBank(preset, shape, seed=3, parallel=False)
    for bank in (a, b):
        bank.set_position(np.linspace(-0.2, 0.2, 512).reshape(shape))
    ra, rb = run_bank(a, 60), run_bank(b, 60)
    assert bits(ra.ravel()) == bits(rb.ravel())
    w = np.full(shape, 20.0)
    q = np.zeros(shape)
    qd = np.ones(shape)
    ca = a.step_coupled(DT, q, qd, w, 0.0)
    cb = b.step_coupled(DT, q, qd, w, 0.0)
    assert bits(ca.ravel()) == bits(cb.ravel())


def test_step_coupled_equals_joint_step_coupled(preset):
    bank = sj.SeaBank(preset, (2, 2), seed=8)
    bank.set_position(0.3)
    joint = bank.get_joint(1, 0)
    w = np.array([[10.0, 20.0], [30.0, 40.0]])
    dv = np.array([[0.0, 1e-3], [-2e-3, 0.0]])
    q = np.zeros((2, 2))
    qd = np.ones((2, 2))
    for _ in range(100):
        tau = bank.step_coupled(DT, q, qd, w, dv)
        ref = joint.step_coupled(DT, q[1, 0], qd[1, 0], w[1, 0], dv[1, 0])
        assert bits([tau[1, 0]]) == bits([ref])
        qd = qd + DT * (tau * w) + dv
        q = q + DT * qd


def test_out_argument(preset):
    bank = sj.SeaBank(preset, (E, J))
    bank.set_torque(1.0)
    out = np.empty((E, J))
    q, qd = bank_inputs(0)
    res = bank.step(DT, q, qd, out=out)
    assert res is out
    ref = bank.copy()
    r2 = bank.step_coupled(DT, q, qd, 20.0, out=out)
    assert r2 is out
    assert np.array_equal(out, ref.step_coupled(DT, q, qd, 20.0))
    with pytest.raises(ValueError):
        bank.step(DT, q, qd, out=np.empty((J, E)))
    with pytest.raises(ValueError):
        bank.step(DT, q, qd, out=q)  # aliasing an input
    with pytest.raises(TypeError):
        bank.step(DT, q, qd, out=np.empty((E, J), dtype=np.float32))


def test_wrong_arrays_are_refused(preset):
    bank = sj.SeaBank(preset, (E, J))
    q, qd = bank_inputs(0)
    before = bank.get_state()
    with pytest.raises(ValueError, match=r"shape \(4, 3\), expected \(3, 4\)"):
        bank.step(DT, q.T.copy(), qd)
    with pytest.raises(ValueError, match="C-contiguous"):
        bank.step(DT, np.asfortranarray(q), qd)
    with pytest.raises(ValueError, match="C-contiguous"):
        bank.step(DT, np.zeros((E, 2 * J))[:, ::2], qd)
    with pytest.raises(TypeError):
        bank.step(DT, q.astype(np.float32), qd)
    with pytest.raises(TypeError):
        bank.step(DT, q.ravel(), qd)
    with pytest.raises(TypeError):
        bank.step(DT, q.tolist(), qd)
    bad = q.copy()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"q\[2, 1\]"):
        bank.step(DT, bad, qd)
    with pytest.raises(ValueError):
        bank.step(float("nan"), q, qd)
    with pytest.raises(ValueError):
        bank.step_coupled(DT, q, qd, -1.0)
    with pytest.raises(ValueError):
        bank.step_coupled(DT, q, qd, np.ones((E, J + 1)))
    with pytest.raises(ValueError):
        bank.step_coupled(DT, q, qd, 1.0, substeps=0)
    with pytest.raises(TypeError):
        bank.step_coupled(DT, q, qd, "heavy")
    # Nothing moved.
    assert same_bits(bank.get_state(), before)


def test_commands_by_arrays_and_masks(preset):
    bank = sj.SeaBank(preset, (2, 3))
    t = np.arange(6, dtype=float).reshape(2, 3)
    bank.set_torque(t)
    assert bank.command(1, 2) == sj.Torque(5.0)
    mask = np.array([[True, False, False], [False, False, True]])
    bank.set_off(mask=mask)
    assert bank.command(0, 0) == sj.Off() and bank.command(1, 2) == sj.Off()
    assert bank.command(0, 1) == sj.Torque(1.0)
    bank.set_position(0.5, velocity_rad_s=t, mask=~mask)
    assert bank.command(0, 1) == sj.Position(0.5, 1.0, 0.0)
    assert bank.command(-1, -1) == sj.Off()
    bank.set_impedance(10.0, 1.0, equilibrium_rad=t)
    assert bank.command(1, 0) == sj.Impedance(10.0, 1.0, 3.0, 0.0)
    bank.set_motor_torque(0.25)
    assert bank.command(0, 0) == sj.MotorTorque(0.25)
    bank.set_command(sj.Torque(2.0), mask=mask)
    assert bank.command(1, 2) == sj.Torque(2.0) and bank.command(1, 1) == sj.MotorTorque(0.25)
    with pytest.raises(ValueError):
        bank.set_torque(np.full((2, 3), np.nan))
    assert bank.command(0, 1) == sj.MotorTorque(0.25)  # all or nothing
    with pytest.raises(ValueError):
        bank.set_torque(np.ones((3, 2)))
    with pytest.raises(TypeError):
        bank.set_off(mask=np.ones((2, 3)))
    with pytest.raises(IndexError):
        bank.command(2, 0)


def test_masked_reset(preset):
    bank = sj.SeaBank(preset, (2, 2), seed=0)
    bank.set_torque(1.0)
    run_bank(bank, 50)
    mask = np.array([[True, False], [False, True]])
    t_before = bank.time_s()
    bank.reset(mask, load_angle_rad=0.1, deflection_rad=np.full((2, 2), 0.01))
    t = bank.time_s()
    assert t[0, 0] == 0.0 and t[1, 1] == 0.0
    assert t[0, 1] == t_before[0, 1] and t[1, 0] == t_before[1, 0]
    assert bank.deflection_rad()[0, 0] == pytest.approx(0.01)
    bank.reset(seed=40)
    assert bank.seed == 40 and np.array_equal(bank.seeds(), 40 + np.arange(4).reshape(2, 2))
    with pytest.raises(ValueError):
        bank.reset(load_angle_rad=np.full((2, 2), np.inf))
    bank.reset_holding(0.0, np.array([[0.5, -0.5], [1.0, 0.0]]))
    assert bank.load_torque_nm() == pytest.approx(np.array([[0.5, -0.5], [1.0, 0.0]]))


def test_state_copy_pickle_replay(preset):
    bank = sj.SeaBank(preset, (E, J), seed=21)
    bank.set_position(np.linspace(-0.1, 0.1, E * J).reshape(E, J))
    run_bank(bank, 77)
    state = bank.get_state()
    assert state.shape == (E, J, sj.STATE_LEN)
    clones = [bank.copy(), copy.copy(bank), copy.deepcopy(bank), pickle.loads(pickle.dumps(bank))]
    ref = run_bank(bank, 150, start=77)
    for c in clones:
        assert bits(run_bank(c, 150, start=77).ravel()) == bits(ref.ravel())
    bank.set_state(state)
    assert bits(run_bank(bank, 150, start=77).ravel()) == bits(ref.ravel())
    # A bank's state goes into a joint and back.
    j = sj.SeaJoint(preset, seed=0)
    j.set_state(state[1, 2])
    assert j.seed == 21 + 1 * J + 2


def test_bad_bank_state_changes_nothing(preset):
    bank = sj.SeaBank(preset, (2, 2))
    run_bank(bank, 10)
    good = bank.get_state()
    with pytest.raises(ValueError, match="shape"):
        bank.set_state(good[:, :, :-1])
    bad = good.copy()
    bad[1, 1, :] = 0.0
    with pytest.raises(ValueError, match=r"joint \(1, 1\)"):
        bank.set_state(bad)
    other = sj.SeaBank(preset.without_losses(), (2, 2))
    with pytest.raises(ValueError, match="other actuator parameters"):
        other.set_state(good)
    assert same_bits(bank.get_state(), good)


def test_get_set_joint(preset):
    bank = sj.SeaBank(preset, (2, 2))
    j = bank.get_joint(0, 1)
    j.set_command(sj.Torque(3.0))
    assert bank.command(0, 1) == sj.Off()  # a copy
    bank.set_joint(0, 1, j)
    assert bank.command(0, 1) == sj.Torque(3.0)
    with pytest.raises(ValueError):
        bank.set_joint(0, 0, sj.SeaJoint(preset.without_losses()))


def test_telemetry_arrays(preset):
    bank = sj.SeaBank(preset, (2, 3))
    bank.set_torque(1.0)
    run_bank(bank, 20)
    for name in ("stored_energy_j", "kinetic_energy_j", "spring_energy_j", "current_a",
                 "spring_twist_rad", "deflection_rad", "load_torque_nm", "motor_angle_rad",
                 "motor_velocity_rad_s", "time_s", "magnetic_energy_j", "desired_current_a",
                 "mechanical_residual_j"):
        a = getattr(bank, name)()
        assert a.shape == (2, 3) and a.dtype == np.float64, name
    assert bank.ticks().dtype == np.uint64
    j = bank.get_joint(1, 1)
    assert bank.stored_energy_j()[1, 1] == j.stored_energy_j
    en = bank.energy()
    assert en["winding_loss_j"][1, 1] == j.energy.winding_loss_j
    ev = bank.events()
    assert ev["gearbox_overload_count"].shape == (2, 3)


def test_bank_constructor_errors(preset):
    with pytest.raises(TypeError):
        sj.SeaBank(preset, 5)
    with pytest.raises(TypeError):
        sj.SeaBank("williamson1995", (1, 1))
    assert sj.SeaBank(preset, (0, 3)).size == 0
