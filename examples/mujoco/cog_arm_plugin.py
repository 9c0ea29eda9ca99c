#!/usr/bin/env python3
"""The Cog arm striking the aluminium plate with a native `sea_joint.sea` plugin SEA on every joint.

    python examples/mujoco/cog_arm_plugin.py [--duration-s 2] [--write]

The model, `cog_arm_plugin.xml`, is written by this script (`--write`; do not edit it by hand):
`cog_arm.xml` (models/cog_arm.urdf, converted by urdf_to_mjcf.py) in the world of
scenarios/strike_aluminium.toml (gravity, step, the plate: `cog_arm_strike.build_model`), plus

- one plugin instance `arm` (preset williamson1995, `command="position"`: ctrl is each joint's
  target angle, held by the SEA's own position loop; `preload="gravity"`: when the joints are
  placed, each spring already carries its joint's gravity load; seed 1, so joint k gets 1 + k);
- one `<plugin>` actuator per hinge, all on that instance (one coupled step for the six);
- the keyframe `raised`: shoulder_pitch at 0.4 rad (the scenario's initial pose), ctrl holding it.

The run: from the keyframe, every joint holds its angle; at 0.5 s shoulder_pitch's target moves
toward -0.3 rad at 1.5 rad/s (the scenario's timeline), and the hand strikes the plate. Prints the
plate's first contact and peak normal force and each joint's peak |SEA torque|. Unlike
cog_arm_strike.py (SeaActuators, the actuator table's per-joint gains and a gravity
feed-forward on every position command) this uses one instance's parameters for all six joints
and no feed-forward, so the numbers differ; what it shows is the plugin in MuJoCo's own loop.
"""

import argparse
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np

import cog_arm_strike as strike

HERE = Path(__file__).resolve().parent
XML = HERE / "cog_arm_plugin.xml"
INSTANCE_CONFIG = {
    "preset": "williamson1995",
    "command": "position",
    "preload": "gravity",
    "seed": "1",
}
RAISED = {"shoulder_pitch": 0.4}


def build_xml(scenario=None):
    """The text of cog_arm_plugin.xml."""
    scenario = strike.load_scenario() if scenario is None else scenario
    spec = strike.build_model(scenario)
    root = ET.fromstring(spec.to_xml())
    model = spec.compile()
    hinges = [model.joint(j).name for j in range(model.njnt)]

    ext = ET.Element("extension")
    plugin = ET.SubElement(ext, "plugin", plugin="sea_joint.sea")
    inst = ET.SubElement(plugin, "instance", name="arm")
    for k, v in INSTANCE_CONFIG.items():
        ET.SubElement(inst, "config", key=k, value=v)
    root.insert(0, ext)

    act = root.find("actuator")
    if act is None:
        act = ET.SubElement(root, "actuator")
    for name in hinges:
        jid = model.joint(name).id
        lo, hi = model.jnt_range[jid]
        ET.SubElement(act, "plugin", name=f"sea_{name}", plugin="sea_joint.sea", instance="arm",
                      joint=name, ctrlrange=f"{float(lo)!r} {float(hi)!r}", ctrllimited="true")

    qpos = [RAISED.get(n, 0.0) for n in hinges]
    key = ET.SubElement(ET.SubElement(root, "keyframe"), "key", name="raised")
    key.set("qpos", " ".join(f"{x:g}" for x in qpos))
    key.set("ctrl", " ".join(f"{x:g}" for x in qpos))

    ET.indent(root, space="  ")
    header = (
        "<!-- Written by examples/mujoco/cog_arm_plugin.py --write (do not edit by hand): cog_arm.xml\n"
        "     in scenarios/strike_aluminium.toml's world, a sea_joint.sea plugin SEA on every joint.\n"
        "     Load the plugin first: sea_joint.mujoco.load_plugin(). -->\n"
    )
    return header + ET.tostring(root, encoding="unicode") + "\n"


def run(duration_s=2.0):
    """Runs the strike; returns a dict of the results."""
    import sea_joint.mujoco as sjm  # noqa: PLC0415

    sjm.load_plugin()
    model = mujoco.MjModel.from_xml_path(str(XML))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("raised").id)
    dt = model.opt.timestep
    shoulder = model.actuator("sea_shoulder_pitch").id
    start, target, speed, at = data.ctrl[shoulder], -0.3, 1.5, 0.5
    plate = model.geom("plate").id
    wrench = np.zeros(6)
    steps = int(round(duration_s / dt))
    force = np.zeros(steps)
    peak_tau = np.zeros(model.nu)
    t0 = time.perf_counter()
    for i in range(steps):
        t = i * dt
        if t >= at:
            data.ctrl[shoulder] = max(target, start - speed * (t - at))
        mujoco.mj_step(model, data)
        peak_tau = np.maximum(peak_tau, np.abs(data.actuator_force))
        for c in range(data.ncon):
            con = data.contact[c]
            if plate in (con.geom1, con.geom2):
                mujoco.mj_contactForce(model, data, c, wrench)
                force[i] += wrench[0]
    wall = time.perf_counter() - t0
    touching = np.nonzero(force > strike.CONTACT_ON_N)[0]
    return {
        "steps": steps,
        "wall_s": wall,
        "first_contact_s": None if len(touching) == 0 else float((touching[0] + 1) * dt),
        "peak_force_n": float(force.max()),
        "peak_torque_nm": {model.actuator(a).name: float(peak_tau[a]) for a in range(model.nu)},
        "finite": bool(np.all(np.isfinite(data.qpos))),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration-s", type=float, default=2.0)
    ap.add_argument("--write", action="store_true", help="(re)write cog_arm_plugin.xml and exit")
    args = ap.parse_args(argv)
    if args.write:
        XML.write_text(build_xml())
        print(f"wrote {XML}")
        return
    r = run(args.duration_s)
    print(f"cog arm, six sea_joint.sea plugin SEAs, {r['steps']} steps in {r['wall_s']:.2f} s wall")
    print(f"first plate contact at {r['first_contact_s']} s, peak normal force {r['peak_force_n']:.1f} N")
    for name, tau in r["peak_torque_nm"].items():
        print(f"  {name:22s} peak |torque| {tau:6.3f} N·m")


if __name__ == "__main__":
    main()
