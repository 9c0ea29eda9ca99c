"""A --quick run of bench/plugin_compare.py (the plugin arm against the rotor-and-tendon arm).

    target/venv/bin/python -m pytest bench/test_plugin_compare.py -q

No timing is asserted (the numbers depend on the machine and its load); the test checks that
both rollouts run, stay finite and that the report has its figures. Needs the plugin library
(scripts/test-all builds it): $SEA_JOINT_MUJOCO_PLUGIN or target/release/libsea_joint_mujoco.so.
"""

import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def test_quick_run_reports_both_models():
    out = subprocess.run(
        [sys.executable, str(HERE / "plugin_compare.py"), "--quick", "--json", "--cpu", "-1"],
        capture_output=True, text=True, check=True, timeout=300,
    )
    res = json.loads(out.stdout)
    assert res["steps"] == 300 and res["rounds"] == 1
    assert res["plugin"]["nv"] == 6 and res["rotor_tendon"]["nv"] == 12
    for k in ("plugin", "rotor_tendon"):
        assert res[k]["step_us"] > 0
        assert res["checks"][k]["finite"]
    assert res["ratio_plugin_over_rotor_tendon"] == res["plugin"]["step_us"] / res["rotor_tendon"]["step_us"]
