#!/usr/bin/env python3
"""A screenshot of rviz showing the running stack, taken on a virtual X screen (Xvfb).

`make rviz-screenshot` (writes docs/images/rviz.png): starts Xvfb, runs
sim.launch with rviz:=true and the demo's seeded goal, waits for a few hybrid
replans, grabs the screen. rviz draws with Mesa's software OpenGL here.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

import rospy

from hip_eval.episode import EpisodeSpec
from hip_eval.ros_episode import sim_launch
from hip_msgs.msg import EpisodeStatus


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--layout", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--replans", type=int, default=8, help="replans before the screenshot")
    parser.add_argument("--display", default=":94")
    parser.add_argument("--out", type=Path, default=Path("docs/images/rviz.png"))
    args = parser.parse_args()

    from PIL import ImageGrab

    xvfb = subprocess.Popen(
        ["Xvfb", args.display, "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.environ["DISPLAY"] = args.display
    spec = EpisodeSpec("in_distribution_sparse", args.layout, args.seed, "hip")  # as the demo
    code = 1
    try:
        with sim_launch(spec, extra=["rviz:=true"]):
            rospy.init_node("hip_rviz_screenshot", disable_signals=True)
            last: list[EpisodeStatus] = []
            rospy.Subscriber("/hip_planner/status", EpisodeStatus, lambda m: last.append(m))
            deadline = time.time() + 240
            while time.time() < deadline and not (last and last[-1].replans >= args.replans):
                time.sleep(0.2)
            if not last:
                print("[rviz-screenshot] the planner never replanned", file=sys.stderr)
            else:
                # Pause the simulation so that rviz catches up with the last replan.
                from std_srvs.srv import SetBool

                rospy.ServiceProxy("/husky_sim/pause", SetBool)(True)
                time.sleep(3.0)
                args.out.parent.mkdir(parents=True, exist_ok=True)
                ImageGrab.grab(xdisplay=args.display).save(args.out)
                print(f"[rviz-screenshot] {args.out} after {last[-1].replans} replans")
                code = 0
    finally:
        xvfb.terminate()
    sys.exit(code)


if __name__ == "__main__":
    import signal

    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    main()
