"""The Cog arm with a `sea_joint.sea` plugin SEA on every joint (cog_arm_plugin.py / .xml).

    target/venv/bin/python -m pytest examples/mujoco/test_plugin_example.py -q

Tolerances: the plugin-against-SeaActuators comparison is exact (bit for bit, float64 equality):
both do the same operations in the same order (docs/mujoco-plugin.md). The strike's window
(first contact between 0.6 and 1.0 s, measured 0.82 s) brackets the contact time the scenario is
built for (the move starts at 0.5 s; the hand reaches the plate near -0.14 rad, 0.36 s later at
1.5 rad/s, less the SEAs' lag), and 10 N is a tenth of the measured 117 N peak: a hand that
misses the plate or stops short fails either.

Needs the plugin library (scripts/test-all builds it): $SEA_JOINT_MUJOCO_PLUGIN or the
workspace's target/release/libsea_joint_mujoco.so; missing, the tests fail.
"""

import os
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

import mujoco
import sea_joint as sj
import sea_joint.mujoco as sjm

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))
os.environ.setdefault(sjm.PLUGIN_ENV, str(ROOT / "target" / "release" / "libsea_joint_mujoco.so"))
sjm.load_plugin()

import cog_arm_plugin  # noqa: E402


def test_checked_in_xml_is_the_generators_output():
    assert cog_arm_plugin.XML.read_text() == cog_arm_plugin.build_xml(), (
        "cog_arm_plugin.xml is stale: run `python examples/mujoco/cog_arm_plugin.py --write`"
    )


def test_the_hand_strikes_the_plate():
    r = cog_arm_plugin.run(duration_s=1.2)
    assert r["finite"]
    assert r["first_contact_s"] is not None and 0.6 < r["first_contact_s"] < 1.0, r
    assert r["peak_force_n"] > 10.0, r


def without_plugin(xml_text):
    """The same model with the plugin's extension and actuators removed (for SeaActuators)."""
    root = ET.fromstring(xml_text.split("-->", 1)[1])
    root.remove(root.find("extension"))
    root.remove(root.find("actuator"))
    key = root.find("keyframe/key")
    del key.attrib["ctrl"]
    return ET.tostring(root, encoding="unicode")


def test_plugin_arm_equals_sea_actuators_bit_for_bit():
    """cog_arm_plugin.xml against the same arm driven by SeaActuators (same preset, seeds 1 + k,
    position commands, springs preloaded by qfrc_bias at the keyframe), through the strike."""
    text = cog_arm_plugin.XML.read_text()
    mp = mujoco.MjModel.from_xml_string(text)
    mq = mujoco.MjModel.from_xml_string(without_plugin(text))
    dp, dq = mujoco.MjData(mp), mujoco.MjData(mq)
    mujoco.mj_resetDataKeyframe(mp, dp, 0)
    mujoco.mj_resetDataKeyframe(mq, dq, 0)
    names = [mp.joint(mp.actuator_trnid[a, 0]).name for a in range(mp.nu)]
    seas = sjm.SeaActuators(mq, names, sj.ActuatorParams.preset("williamson1995"), seed=1)
    mujoco.mj_forward(mq, dq)
    for k, j in enumerate(seas.joints):
        q = float(dq.qpos[seas.qpos_ids[k]])
        j.reset(q, 0.0, 0.0, 0.0)
        j.reset_holding(q, float(dq.qfrc_bias[seas.dof_ids[k]]))
    shoulder = names.index("shoulder_pitch")
    start = dp.ctrl[shoulder]
    contact_steps = 0
    for i in range(1200):
        t = i * mp.opt.timestep
        if t >= 0.5:
            dp.ctrl[shoulder] = max(-0.3, start - 1.5 * (t - 0.5))
        for k, j in enumerate(seas.joints):
            j.set_command(sj.Position(float(dp.ctrl[k]), 0.0, 0.0))
        mujoco.mj_step(mp, dp)
        tau = seas.step(dq)
        mujoco.mj_step(mq, dq)
        contact_steps += dq.ncon > 0
        assert np.array_equal(dp.actuator_force, tau), (i, dp.actuator_force - tau)
        assert np.array_equal(dp.qpos, dq.qpos), i
    assert contact_steps > 100, contact_steps
