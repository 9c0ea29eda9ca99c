import copy
import math
import pickle

import numpy as np
import pytest

import sea_joint as sj
from sea_helpers import DT, bits, load_path, run_explicit, same_bits


def make(params, seed=None, cmd=None):
    j = sj.SeaJoint(params, seed=seed)
    j.set_command(cmd if cmd is not None else sj.Torque(1.0))
    return j


def test_seed_none_is_the_params_seed(preset):
    assert sj.SeaJoint(preset).seed == preset.seed == 1995
    assert sj.SeaJoint(preset, seed=7).seed == 7
    a = run_explicit(make(preset), 200)
    b = run_explicit(make(preset, seed=1995), 200)
    assert bits(a) == bits(b)


def test_same_seed_same_torques_other_seed_other_torques(preset):
    a = run_explicit(make(preset, seed=11), 300)
    b = run_explicit(make(preset, seed=11), 300)
    c = run_explicit(make(preset, seed=12), 300)
    assert bits(a) == bits(b)
    assert bits(a) != bits(c)
    # The noise is small: the torques differ, but not by much.
    assert max(abs(x - y) for x, y in zip(a, c)) < 0.5


def test_toml_round_trip_params_replay_bit_for_bit(preset):
    again = sj.ActuatorParams.from_toml(preset.to_toml())
    a = run_explicit(make(preset, seed=3), 300)
    b = run_explicit(make(again, seed=3), 300)
    assert bits(a) == bits(b)


def test_state_save_restore_replays_bit_for_bit(preset):
    j = make(preset, seed=5)
    run_explicit(j, 137)
    state = j.get_state()
    assert state.dtype == np.float64 and state.shape == (sj.STATE_LEN,)
    assert sj.SeaJoint.STATE_LEN == sj.STATE_LEN
    first = run_explicit(j, 250, start=137)
    j.set_state(state)
    second = run_explicit(j, 250, start=137)
    assert bits(first) == bits(second)
    # Restored into a fresh joint of the same parameters (and a list works too).
    k = make(preset, seed=5)
    k.set_state(state.tolist())
    assert bits(run_explicit(k, 250, start=137)) == bits(first)


def test_state_restore_includes_coupling_memory(preset):
    j = make(preset, seed=5, cmd=sj.Position(0.2))
    q, qd = 0.0, 1.0
    for _ in range(50):
        tau = j.step_coupled(DT, q, qd, 20.0)
        qd += DT * tau * 20.0
        q += DT * qd
    state, q0, qd0 = j.get_state(), q, qd

    def run():
        q, qd, out = q0, qd0, []
        for _ in range(200):
            tau = j.step_coupled(DT, q, qd, 20.0)
            qd += DT * tau * 20.0
            q += DT * qd
            out.append(tau)
        return out

    a = run()
    j.set_state(state)
    assert bits(run()) == bits(a)


def test_copy_and_pickle_replay_bit_for_bit(preset):
    j = make(preset, seed=9, cmd=sj.Impedance(15.0, 0.4, 0.1))
    run_explicit(j, 123)
    clones = [j.copy(), copy.copy(j), copy.deepcopy(j), pickle.loads(pickle.dumps(j))]
    for c in clones:
        assert c is not j
        assert c.seed == 9 and c.command == j.command
    ref = run_explicit(j, 300, start=123)
    for c in clones:
        assert bits(run_explicit(c, 300, start=123)) == bits(ref)


def test_pickle_after_reset_with_new_seed(preset):
    j = make(preset)
    j.reset(load_angle_rad=0.1, seed=77)
    assert j.seed == 77
    run_explicit(j, 10)
    c = pickle.loads(pickle.dumps(j))
    assert c.seed == 77
    assert bits(run_explicit(c, 100, start=10)) == bits(run_explicit(j, 100, start=10))


def test_reset_replays_a_fresh_joint_bit_for_bit(preset):
    j = make(preset, seed=4)
    run_explicit(j, 100)
    j.reset()
    assert j.time_s == 0.0 and j.ticks == 0
    assert bits(run_explicit(j, 100)) == bits(run_explicit(make(preset, seed=4), 100))
    j.reset(seed=5)
    assert bits(run_explicit(j, 100)) == bits(run_explicit(make(preset, seed=5), 100))


def test_reset_restarts_clock_and_reseeds(preset):
    j = make(preset, seed=4)
    a = run_explicit(j, 100)
    j.reset()
    assert j.time_s == 0.0 and j.ticks == 0 and j.seed == 4
    b = run_explicit(j, 100)
    assert max(abs(x - y) for x, y in zip(a, b)) < 1e-12
    j.reset(seed=5)
    assert j.seed == 5
    c = run_explicit(j, 100)
    assert bits(c) != bits(a)
    ref5 = run_explicit(make(preset, seed=5), 100)
    assert max(abs(x - y) for x, y in zip(c, ref5)) < 1e-12


def test_reset_holding_preloads_the_spring(preset):
    j = make(preset.passive(), cmd=sj.Off())
    j.reset_holding(0.2, 1.5)
    assert j.load_torque_nm == pytest.approx(1.5, rel=1e-9)
    assert j.motor_velocity_rad_s == 0.0
    assert j.motor_angle_rad > 0.2


def test_telemetry(preset):
    j = make(preset)
    run_explicit(j, 500)
    assert j.time_s == pytest.approx(0.5)
    assert j.ticks in (500, 501)
    assert j.stored_energy_j == pytest.approx(j.kinetic_energy_j + j.spring_energy_j)
    for name in ("current_a", "spring_twist_rad", "deflection_rad", "load_torque_nm",
                 "motor_angle_rad", "motor_velocity_rad_s", "desired_current_a",
                 "magnetic_energy_j", "mechanical_residual_j"):
        assert math.isfinite(getattr(j, name)), name
    assert abs(j.mechanical_residual_j) < 1e-9
    e = j.energy
    assert isinstance(e, sj.EnergyLedger)
    assert e.winding_loss_j > 0 and e.electrical_input_j > 0
    assert e.to_dict()["motor_work_j"] == e.motor_work_j
    assert e.dissipated_j == pytest.approx(
        e.winding_loss_j + e.gearbox_loss_j + e.friction_loss_j + e.spring_loss_j)
    ev = j.events
    assert set(ev) == {"spring_yield", "gearbox_overload", "gearbox_continuous",
                       "current_saturation", "voltage_saturation"}
    assert set(ev["spring_yield"]) == {"count", "first_time_s", "last_time_s", "time_over_s",
                                       "peak_ratio", "peak_time_s", "active"}
    st = j.stats
    assert st["time_s"] == pytest.approx(0.5)
    assert st["peak_gearbox_torque_nm"] > 0.5
    assert j.telemetry["desired_torque_nm"] == pytest.approx(1.0)
    with pytest.raises(AttributeError):
        j.time_s = 1.0


def test_bad_input_raises_value_error(preset):
    j = make(preset)
    for bad in (float("nan"), 0.0, -1e-3, float("inf")):
        with pytest.raises(ValueError, match="dt"):
            j.step(bad, 0.0, 0.0)
    with pytest.raises(ValueError):
        j.step(DT, float("nan"), 0.0)
    with pytest.raises(ValueError):
        j.step_coupled(DT, 0.0, 0.0, -1.0)
    with pytest.raises(ValueError):
        j.step_coupled(DT, 0.0, 0.0, 1.0, substeps=0)
    with pytest.raises(ValueError):
        j.step_coupled(float("nan"), 0.0, 0.0, 1.0)
    with pytest.raises(ValueError):
        j.reset(load_angle_rad=float("nan"))
    with pytest.raises(ValueError):
        j.reset_holding(0.0, float("inf"))
    with pytest.raises(TypeError):
        sj.SeaJoint("williamson1995")
    # The joint still works after every refusal.
    assert math.isfinite(j.step(DT, 0.0, 0.0))


def test_bad_state_raises_and_leaves_joint_unchanged(preset):
    j = make(preset, seed=2)
    run_explicit(j, 50)
    good = j.get_state()
    with pytest.raises(ValueError, match=str(sj.STATE_LEN)):
        j.set_state(good[:-1])
    with pytest.raises(ValueError):
        j.set_state(np.zeros(sj.STATE_LEN))
    garbage = good.copy()
    garbage[5:] = np.nan
    with pytest.raises(ValueError):
        j.set_state(garbage)
    other = sj.SeaJoint(preset.without_losses())
    with pytest.raises(ValueError, match="other actuator parameters"):
        other.set_state(good)
    with pytest.raises(TypeError):
        j.set_state(good.astype(np.float32))
    assert same_bits(j.get_state(), good)


def test_step_coupled_full(preset):
    j = make(preset.without_losses().passive(), cmd=sj.Off())
    j.reset(load_velocity_rad_s=2.0)
    out = j.step_coupled_full(DT, 0.0, 2.0, 20.0)
    assert isinstance(out, sj.DofOutput)
    assert out.load_angle_rad == pytest.approx(-0.5 * DT * 2.0)
    assert out.own_dv_rad_s == pytest.approx(DT * 20.0 * out.torque_nm)
