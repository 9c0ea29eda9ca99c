#!/usr/bin/env python3
"""Times the Cog arm with six native `sea_joint.sea` plugin SEAs against MuJoCo's rotor-and-tendon
SEA approximation of the same arm, side by side in one process on one core.

    python bench/plugin_compare.py [--rounds 5] [--repeat 5] [--cpu 0] [--quick] [--json]

The job is the `strike_aluminium` scenario (scenarios/strike_aluminium.toml: 1 ms steps, 3 s, the
hand swung down onto the aluminium plate), rolled out with MuJoCo's native `rollout` on the
calling thread (one MjData, nthread 0), for both models:

- **plugin SEAs**: examples/mujoco/cog_arm_plugin.xml (cog_arm.xml, the plate, one
  `sea_joint.sea` instance driving the six hinges: williamson1995, position commands,
  springs preloaded by gravity at the start; Euler, as the plugin requires); ctrl = the
  scenario's planned joint angles (every joint holds, then shoulder_pitch ramps toward -0.3 rad
  at 1.5 rad/s from 0.5 s). Six actuator DOFs, the full SEA model in each (motor, gearbox with
  backlash, spring, friction, sensors, the embedded controller at 1 kHz) and the coupled step.
- **rotor + tendon**: bench/mujoco_compare.py's SEA-equivalent arm (its `build_jobs()["sea"]`,
  unchanged): a rotor hinge with armature and damping per joint, a fixed-tendon spring, a
  position servo on each rotor; twelve DOFs, `implicitfast`.

Each round times `--repeat` rollouts of each model, interleaved; the reported figure is the
median over rounds of each round's median, in µs per step, and the ratio plugin / rotor-tendon
(below 1: the plugin arm is faster). The rollouts are checked (finite, the plate touched) on
every run. No timing is asserted anywhere; see bench/README.md.
"""

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
EXAMPLES = ROOT / "examples" / "mujoco"
for p in (HERE, EXAMPLES):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

import sea_joint.mujoco as sjm  # noqa: E402

os.environ.setdefault(sjm.PLUGIN_ENV, str(ROOT / "target" / "release" / "libsea_joint_mujoco.so"))

import cog_arm_plugin  # noqa: E402
import mujoco_compare as mc  # noqa: E402

FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS


class PluginJob:
    """cog_arm_plugin.xml with its initial state (keyframe `raised`) and the planned ctrl."""

    name = "MuJoCo plugin SEAs"

    def __init__(self, scenario, steps):
        sjm.load_plugin()
        m = mujoco.MjModel.from_xml_path(str(cog_arm_plugin.XML))
        self.model, self.steps = m, steps
        names = [m.joint(m.actuator_trnid[a, 0]).name for a in range(m.nu)]
        qd, _ = mc.planned_trajectory(scenario, names, steps)
        self.ctrl = np.ascontiguousarray(qd)
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, m.key("raised").id)
        self.state0 = np.empty(mujoco.mj_stateSize(m, FULL))
        mujoco.mj_getState(m, d, self.state0, FULL)
        self.data = mujoco.MjData(m)
        self.state = np.zeros((1, steps, self.state0.size))
        self.runner = rollout.Rollout(nthread=0)
        self.plate = m.geom("plate").id

    def run(self):
        t0 = time.perf_counter()
        self.runner.rollout(self.model, self.data, self.state0, self.ctrl, nstep=self.steps, state=self.state)
        return time.perf_counter() - t0

    def check(self):
        """Finite, and whether the hand ended on the plate (a contact with it in the last state)."""
        m, d = self.model, mujoco.MjData(self.model)
        mujoco.mj_setState(m, d, self.state[0, -1], FULL)
        mujoco.mj_forward(m, d)
        touching = any(self.plate in (d.contact[i].geom1, d.contact[i].geom2) for i in range(d.ncon))
        return {"finite": bool(np.all(np.isfinite(self.state))), "on_plate_at_end": touching}


def compare(rounds=5, repeat=5, cpu=0, steps=None, log=None):
    pinned = mc.pin_to_cpu(cpu)
    scenario, _, jobs = mc.build_jobs(steps=steps)
    tendon = jobs["sea"]
    n = tendon.steps
    plugin = PluginJob(scenario, n)
    both = {"plugin": plugin, "rotor_tendon": tendon}
    for job in both.values():  # warm-up
        job.run()
    checks = {"plugin": plugin.check(), "rotor_tendon": {
        k: v for k, v in tendon.check().items() if k in ("finite", "contact")}}
    samples = {k: [] for k in both}
    for r in range(rounds):
        for k, job in both.items():
            samples[k].append(statistics.median(job.run() for _ in range(repeat)))
        if log:
            log(f"round {r + 1}/{rounds}: " + ", ".join(f"{k} {samples[k][-1] / n * 1e6:.2f} µs" for k in both))
    us = {k: statistics.median(v) / n * 1e6 for k, v in samples.items()}
    return {
        "scenario": scenario["name"],
        "mujoco": mujoco.__version__,
        "steps": n,
        "rounds": rounds,
        "repeat": repeat,
        "cpu": pinned,
        "plugin": {"integrator": "Euler", "nv": plugin.model.nv, "step_us": us["plugin"],
                   "rounds_us": [t / n * 1e6 for t in samples["plugin"]]},
        "rotor_tendon": {"integrator": "implicitfast", "nv": tendon.model.nv, "step_us": us["rotor_tendon"],
                         "rounds_us": [t / n * 1e6 for t in samples["rotor_tendon"]]},
        "ratio_plugin_over_rotor_tendon": us["plugin"] / us["rotor_tendon"],
        "checks": checks,
    }


def report(res):
    cpu = res["cpu"] if res["cpu"] is not None else "not pinned"
    print(f"{res['scenario']}: MuJoCo {res['mujoco']}, {res['steps']} steps; medians of {res['rounds']} rounds "
          f"× {res['repeat']} rollouts; CPU {cpu}")
    print(f"{'model':28s} {'integrator':13s} {'nv':>3s} {'µs/step':>9s} {'steps/s':>10s}")
    for key, label in (("plugin", "six sea_joint.sea plugins"), ("rotor_tendon", "rotor + armature + tendon")):
        r = res[key]
        print(f"{label:28s} {r['integrator']:13s} {r['nv']:3d} {r['step_us']:9.2f} {1e6 / r['step_us']:10.0f}")
    print(f"plugin / rotor-tendon: {res['ratio_plugin_over_rotor_tendon']:.2f}")
    print(f"checks: {json.dumps(res['checks'])}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--cpu", type=int, default=0, help="the core to run on (default 0; -1: no pinning)")
    ap.add_argument("--quick", action="store_true", help="1 round, 1 rollout of 300 steps (for a test)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rounds, repeat, steps = (1, 1, 300) if args.quick else (args.rounds, args.repeat, None)
    res = compare(rounds, repeat, None if args.cpu < 0 else args.cpu, steps,
                  log=None if args.json else lambda s: print(s, file=sys.stderr))
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        report(res)
    bad = [k for k, c in res["checks"].items() if not c["finite"]]
    if bad:
        print(f"non-finite rollout: {bad}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
