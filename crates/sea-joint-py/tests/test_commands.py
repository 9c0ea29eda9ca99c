import pickle

import pytest

import sea_joint as sj


ALL = [
    sj.Off(),
    sj.MotorTorque(0.5),
    sj.Torque(-1.25),
    sj.Impedance(10.0, 0.5, equilibrium_rad=0.2, bias_nm=0.1),
    sj.Position(0.3, velocity_rad_s=0.1, feedforward_nm=0.05),
]


@pytest.mark.parametrize("cmd", ALL, ids=lambda c: type(c).__name__)
def test_commands_are_values(cmd):
    assert isinstance(cmd, sj.Command)
    assert pickle.loads(pickle.dumps(cmd)) == cmd
    assert type(pickle.loads(pickle.dumps(cmd))) is type(cmd)
    assert eval(repr(cmd), vars(sj)) == cmd
    assert hash(eval(repr(cmd), vars(sj))) == hash(cmd)
    assert cmd.to_dict()["mode"] == cmd.mode


def test_fields_and_defaults():
    i = sj.Impedance(10.0, 0.5)
    assert (i.stiffness_nm_per_rad, i.damping_nm_s_per_rad, i.equilibrium_rad, i.bias_nm) == (10.0, 0.5, 0.0, 0.0)
    p = sj.Position(0.3)
    assert (p.target_rad, p.velocity_rad_s, p.feedforward_nm) == (0.3, 0.0, 0.0)
    assert sj.Torque(2.0).torque_nm == 2.0
    assert sj.MotorTorque(2.0).torque_nm == 2.0
    assert sj.Torque(1.0) != sj.MotorTorque(1.0)
    assert sj.Torque(1.0) != 1.0


def test_non_finite_command_raises():
    with pytest.raises(ValueError):
        sj.Torque(float("nan"))
    with pytest.raises(ValueError):
        sj.Impedance(float("inf"), 0.0)
    with pytest.raises(TypeError):
        sj.Command()


def test_joint_command_property(preset):
    j = sj.SeaJoint(preset)
    assert j.command == sj.Off()
    for cmd in ALL:
        j.set_command(cmd)
        assert j.command == cmd
    j.command = sj.Torque(0.7)
    assert j.command == sj.Torque(0.7)
    with pytest.raises(TypeError):
        j.set_command("torque")
