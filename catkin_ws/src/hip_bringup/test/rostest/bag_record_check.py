#!/usr/bin/env python3
"""rostest: a drive of the simulated Husky, recorded by `rosbag record` as a robot owner
records one, converts (hip_learner.bag) into the examples that the in-process collector
makes of the same drive with heuristic labels.

The collector drives first, in process (sticky random commands held 3 frames, through
the tiny world's grass into its bush until stuck). husky_sim_node runs in lockstep
(each cmd_vel allows 3 frames), so sending it the collector's commands one per 3
frames, after a reset to the same start, drives the node's robot along the same path
frame for frame. Nothing in the bag is written by this test: it holds what the node
published and `rosbag record` wrote."""

import os
import signal
import subprocess
import tempfile
import time
import unittest
from pathlib import Path

import numpy as np
import rosgraph
import rospkg
import rospy
import rostest
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Clock

import husky_sim
from hip_learner.bag import BagConfig, examples_of, read_bag
from hip_learner.data import ActionSpace, CollectorConfig, episode_examples, run_episode
from hip_msgs.srv import ResetEpisode

TOPICS = ["/odom", "/ground_truth/odom", "/imu/data", "/camera/rgb/image_raw",
          "/camera/depth/image_raw", "/cmd_vel"]  # fmt: skip
START = (-9.0, 0.0, 0.0)
FRAMES_PER_COMMAND = 3  # husky_sim.yaml's lockstep_frames


class _Commands:
    """The simulator, remembering the command of every frame."""

    def __init__(self, sim):
        self._sim, self.commands = sim, []

    def __getattr__(self, name):
        return getattr(self._sim, name)

    def step(self, v, w):
        self.commands.append((v, w))
        return self._sim.step(v, w)


def collector_drive(world: str, space_file: Path):
    config = CollectorConfig(
        world=world, action_space=str(space_file), out="unused", labels="heuristics",
        speed_weights=(0.2, 0.8), yaw_weights=(1.0,),
    )  # fmt: skip
    sim = _Commands(husky_sim.Simulator(world, 0))
    samples, keep, end = run_episode(sim, np.random.default_rng(3), ActionSpace.load(space_file),
                                     config, start=START)  # fmt: skip
    return sim.commands, episode_examples(samples, keep), end


def subscribed(topics: list[str], prefix: str = "/record") -> bool:
    _, subscribers, _ = rosgraph.Master("/bag_record_check").getSystemState()
    nodes = {topic: names for topic, names in subscribers}
    return all(any(n.startswith(prefix) for n in nodes.get(t, [])) for t in topics)


class BagRecordCheck(unittest.TestCase):
    def test_a_recorded_drive_gives_the_collectors_examples(self):
        rospy.init_node("bag_record_check")
        bringup = Path(rospkg.RosPack().get_path("hip_bringup"))
        world = str(bringup / "worlds" / "tiny.yaml")
        folder = Path(tempfile.mkdtemp(prefix="hip_bag_record_"))
        space_file = folder / "action_space.yaml"
        space_file.write_text("speeds: [0.5, 1.0]\nyaw_rates: [0.0]\nhold_frames: [3, 3]\n")
        commands, expected, end = collector_drive(world, space_file)
        self.assertEqual(end, "stuck")
        self.assertGreater(len(expected), 15)

        clock = []
        rospy.Subscriber("/clock", Clock, lambda m: clock.append(m.clock.to_sec()))
        cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1, tcp_nodelay=True)
        rospy.wait_for_service("/husky_sim/reset", timeout=30.0)
        bag = folder / "drive.bag"
        # The recorder itself (rosrun execs it), not the `rosbag` wrapper: on SIGINT the
        # wrapper passes the signal on and exits without waiting for the recorder, which on a
        # loaded machine had not closed the bag yet (drive.bag.active) when this looked.
        recorder = subprocess.Popen(
            ["rosrun", "rosbag", "record", "-O", str(bag), *TOPICS],
            stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
        )  # fmt: skip
        deadline = time.time() + 30.0
        while not (subscribed(TOPICS) and cmd.get_num_connections() > 0):
            self.assertLess(time.time(), deadline, "rosbag record never subscribed")
            time.sleep(0.1)
        time.sleep(1.0)  # the connections of the subscriptions
        while not clock or clock[-1] < FRAMES_PER_COMMAND / 30.0 - 1e-9:
            time.sleep(0.05)  # the node's first frames, after which it waits for cmd_vel

        reset = rospy.ServiceProxy("/husky_sim/reset", ResetEpisode)
        answer = reset(seed=0, use_pose=True, x=START[0], y=START[1], yaw=START[2])
        self.assertTrue(answer.success, answer.message)
        t0 = clock[-1]
        for k in range(0, len(commands), FRAMES_PER_COMMAND):
            held = commands[k : k + FRAMES_PER_COMMAND]
            self.assertEqual(len(set(held)), 1, "the collector held a command for 3 frames")
            message = Twist()
            message.linear.x, message.angular.z = held[0]
            cmd.publish(message)
            target = t0 + (k + FRAMES_PER_COMMAND) / 30.0
            deadline = time.time() + 10.0
            while clock[-1] < target - 1e-6:
                self.assertLess(time.time(), deadline, f"no frames after command {k // 3}")
                time.sleep(0.002)
        time.sleep(1.0)  # the last messages into the bag
        recorder.send_signal(signal.SIGINT)
        self.assertEqual(recorder.wait(timeout=30.0), 0)
        self.assertTrue(bag.exists(), os.listdir(folder))

        # What a robot has is its odometry; the simulator's heuristics read the ground
        # truth, so the conversion does too here, to compare like with like.
        config = BagConfig(bags=(str(bag),), out=str(folder), action_space=str(space_file),
                           heuristics_topic="/ground_truth/odom")  # fmt: skip
        examples, summary = examples_of(read_bag(str(bag), config), config)
        self.assertEqual(summary["stuck"], 1)
        # No frame is published at the reset itself: the collector's first sample (t = 0)
        # is not in the bag, nor the one example that needs it in its past.
        want = expected[1:]
        self.assertEqual(len(examples), len(want))
        np.testing.assert_allclose([e["time"] - t0 for e in examples],
                                   [e["time"] for e in want], atol=1e-6)  # fmt: skip
        actions = [tuple(a) for a in ActionSpace.load(space_file).actions()]
        late = 0
        for got, w in zip(examples, want, strict=True):
            np.testing.assert_allclose(got["past"], w["past"], atol=1e-6)
            np.testing.assert_allclose(got["future"], w["future"], atol=1e-6)
            self.assertTrue(np.array_equal(got["rgb"], w["rgb"]))
            self.assertTrue(np.array_equal(got["depth"], w["depth"]))
            # cmd_vel has no header: the recorder stamps it by its own copy of /clock,
            # which may still read the frame before, so a sample may take the command
            # before (only Behaviour Cloning reads it); never any other.
            frame = round(w["time"] * 30)
            before = actions.index(commands[max(frame - FRAMES_PER_COMMAND, 0)])
            self.assertIn(got["action_index"], {w["action_index"], before})
            late += got["action_index"] != w["action_index"]
        print(f"bag_record: {len(examples)} examples, {late} with the command before")
        self.assertLessEqual(late, len(examples) // 2)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "bag_record_check", BagRecordCheck)
