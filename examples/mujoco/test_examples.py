"""Short runs of the MuJoCo examples (about 10 s in all).

    target/venv/bin/python -m pytest examples/mujoco -q

They need mujoco and the sea_joint package (crates/sea-joint-py); `scripts/test-all` installs
both. A missing package is an error, not a skip, so a broken install cannot pass unseen.
"""

import importlib
import math
import sys
from pathlib import Path

import pytest

import mujoco  # noqa: F401  (fails the collection where it is not installed)
import sea_joint  # noqa: F401

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))


def example(name):
    """Imports an example module."""
    return importlib.import_module(name)


# ---------------------------------------------------------------------------------------------
# The converted model.


def test_checked_in_mjcf_is_the_converters_output():
    import urdf_to_mjcf

    written = (HERE / "cog_arm.xml").read_text()
    assert written == urdf_to_mjcf.convert(ROOT / "models" / "cog_arm.urdf"), (
        "cog_arm.xml is stale: run `python examples/mujoco/urdf_to_mjcf.py`"
    )


def test_mjcf_has_the_urdfs_masses_and_gravity_torques():
    model = mujoco.MjModel.from_xml_path(str(HERE / "cog_arm.xml"))
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_EULER
    assert model.njnt == 6
    assert all(model.dof_armature == 0.0) and all(model.dof_damping == 0.0)
    # Moving mass 0.528 kg (models/README.md).
    assert sum(model.body_mass[2:]) == pytest.approx(0.528489, abs=1e-6)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    # Gravity torques at the zero pose, outstretched (models/README.md, cog_arm.urdf's header).
    expected = [1.577, 0.0, 0.0, 0.532, 0.0628, 0.0]
    assert list(data.qfrc_bias) == pytest.approx(expected, abs=5e-4)


# ---------------------------------------------------------------------------------------------
# single_hinge.py


def test_coupled_hinge_conserves_energy():
    hinge = example("single_hinge")
    r = hinge.run(coupled=True, duration_s=2.0)
    assert r["e0_j"] == pytest.approx(0.1, rel=1e-12)
    assert abs(r["drift"]) < 1e-6, r["drift"]
    assert r["max_abs_drift"] < 1e-6, r["max_abs_drift"]
    # The link really drove the spring (not a trivially conserved free spin).
    assert r["peak_spring_twist_rad"] > 0.01


def test_naive_hinge_does_not():
    hinge = example("single_hinge")
    r = hinge.run(coupled=False, duration_s=2.0)
    assert abs(r["drift"]) > 1e-2, r["drift"]


def test_hinge_svg(tmp_path):
    hinge = example("single_hinge")
    runs = [hinge.run(coupled=c, duration_s=0.2) for c in (False, True)]
    out = tmp_path / "energy.svg"
    hinge.write_svg(out, runs)
    text = out.read_text()
    assert text.startswith("<svg") and text.count("<polyline") == 2


# ---------------------------------------------------------------------------------------------
# cog_arm_strike.py


def test_timeline_move_ramps_then_holds():
    strike = example("cog_arm_strike")
    tl = [
        {"at_s": 0.0, "joint": "*", "action": {"kind": "hold"}},
        {"at_s": 0.5, "joint": "a", "action": {"kind": "move", "target_rad": -0.3, "speed_rad_s": 1.5}},
    ]
    s = strike.JointTimeline(tl, "a")
    assert s.command(0.0, 0.4) == ("position", 0.4, 0.0)
    assert s.command(0.4, 0.39) == ("position", 0.4, 0.0)
    c = s.command(0.5, 0.38)  # the move starts from the angle measured then
    assert c == ("position", 0.38, -1.5)
    c = s.command(0.7, 0.1)
    assert c[0] == "position" and c[1] == pytest.approx(0.38 - 0.3) and c[2] == -1.5
    assert s.command(2.0, -0.29) == ("position", -0.3, 0.0)
    # A joint the timeline does not name holds the angle it had when the hold began.
    assert strike.JointTimeline(tl, "b").command(0.0, 0.2) == ("position", 0.2, 0.0)


def test_actuator_table_overrides_reach_the_params():
    strike = example("cog_arm_strike")
    names = ["shoulder_pitch", "shoulder_roll", "elbow_yaw", "elbow_pitch", "wrist_pitch", "wrist_roll"]
    p = strike.joint_params(names, scenario_seed=1)
    t = {n: p[n][1] for n in names}
    assert t["wrist_roll"]["controller"]["position"]["kp_nm_per_rad"] == 0.0105
    assert t["shoulder_pitch"]["controller"]["position"]["kd_nm_s_per_rad"] == 1.65
    assert t["elbow_yaw"]["name"] == "williamson1995/elbow_yaw"
    # arm-sim's seeds: table seed + 1000·scenario seed + joint index.
    assert [t[n]["sensors"]["seed"] for n in names] == [1001, 1003, 1005, 1007, 1009, 1011]


def test_arm_strike_runs_and_reports_gearbox_peaks():
    strike = example("cog_arm_strike")
    r = strike.run(duration_s=1.0)
    assert r["diverged_at_s"] is None
    assert r["steps"] == 1000
    assert [j["name"] for j in r["joints"]] == [
        "shoulder_pitch", "shoulder_roll", "elbow_yaw", "elbow_pitch", "wrist_pitch", "wrist_roll",
    ]
    for j in r["joints"]:
        assert j["finite"], j
        assert math.isfinite(j["peak_gearbox_torque_nm"]) and j["peak_gearbox_torque_nm"] >= 0.0, j
    by = {j["name"]: j for j in r["joints"]}
    # The shoulder holds about 1.4 N·m of gravity at 0.4 rad; the elbow about 0.5 N·m.
    assert 1.0 < by["shoulder_pitch"]["peak_gearbox_torque_nm"] < 5.0
    assert 0.3 < by["elbow_pitch"]["peak_gearbox_torque_nm"] < 3.0
    # By 1 s the shoulder has moved from 0.4 rad toward -0.3 rad.
    assert by["shoulder_pitch"]["final_angle_rad"] < 0.0


def test_arm_strike_full_run_strikes_the_plate():
    """The whole 3 s scenario (under a second of wall time): the hand strikes the plate at about
    1 m/s and then presses on it; the coupling converges every step."""
    strike = example("cog_arm_strike")
    r = strike.run()
    assert r["diverged_at_s"] is None and r["steps"] == 3000
    assert r["coupler_unconverged_steps"] == 0
    c = r["contact"]
    assert 0.8 < c["first_contact_s"] < 0.9, c
    assert c["first_touch"]["geom"] == "hand_link_collision"
    assert 0.8 < c["first_touch"]["approach_speed_m_s"] < 1.5, c
    # Pressing: the shoulder's position loop against the plate, a few newtons.
    assert 1.0 < c["final_force_n"] < 5.0, c
    for j in r["joints"]:
        assert j["finite"] and j["yield_ratio"] < 1.0, j
