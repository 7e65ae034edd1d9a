"""A recorded drive becomes the examples the simulator's collector makes of the same drive
with heuristic labels (hip_learner.bag). The bag is written as husky_sim_node publishes:
odometry, ground truth and IMU at every frame, colour and depth when the camera is due,
cmd_vel at every command."""

import math
from pathlib import Path

import numpy as np
import pytest
import rosbag
import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image, Imu

import husky_sim
from hip_learner.bag import BagConfig, convert, examples_of, read_bag
from hip_learner.data import ActionSpace, CollectorConfig, episode_examples, run_episode

BRINGUP = Path(__file__).resolve().parents[2] / "hip_bringup"
TINY = str(BRINGUP / "worlds" / "tiny.yaml")
KEYS = ("past", "future", "rgb", "depth", "action", "action_index")


def _odometry(t, x, y, yaw, frame="odom"):
    m = Odometry()
    m.header.stamp = rospy.Time.from_sec(t)
    m.header.frame_id = frame
    m.pose.pose.position.x, m.pose.pose.position.y = x, y
    m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return m


def _image(t, array, encoding):
    m = Image()
    m.header.stamp = rospy.Time.from_sec(t)
    m.height, m.width = array.shape[:2]
    m.encoding = encoding
    m.step = array.strides[0]
    m.is_bigendian = 0
    m.data = np.ascontiguousarray(array).tobytes()
    return m


class _RecordedSim:
    """The simulator, with what husky_sim_node would publish of each frame in a bag."""

    def __init__(self, sim, bag):
        self._sim, self._bag = sim, bag

    def __getattr__(self, name):
        return getattr(self._sim, name)

    def _state(self):
        t, odom, state = self._sim.time, self._sim.odometry(), self._sim.state()
        stamp = rospy.Time.from_sec(t)
        self._bag.write("/odom", _odometry(t, odom.x, odom.y, odom.yaw), stamp)
        self._bag.write(
            "/ground_truth/odom", _odometry(t, state.x, state.y, state.yaw, "map"), stamp
        )
        imu = Imu()
        imu.header.stamp = stamp
        q = self._sim.imu().orientation_xyzw
        imu.orientation.x, imu.orientation.y, imu.orientation.z, imu.orientation.w = q
        self._bag.write("/imu/data", imu, stamp)

    def reset_at(self, *args, **kwargs):
        self._sim.reset_at(*args, **kwargs)
        self._state()

    def step(self, v, w):
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = v, w
        self._bag.write("/cmd_vel", cmd, rospy.Time.from_sec(self._sim.time))
        result = self._sim.step(v, w)
        self._state()
        if result.camera_due:
            rgb, depth, _ = self._sim.camera()
            stamp = rospy.Time.from_sec(self._sim.time)
            self._bag.write("/camera/rgb/image_raw", _image(self._sim.time, rgb, "rgb8"), stamp)
            self._bag.write(
                "/camera/depth/image_raw", _image(self._sim.time, depth, "32FC1"), stamp
            )
        return result


@pytest.fixture(scope="module")
def drive(tmp_path_factory):
    """One collector episode of the tiny world, straight through its grass into its bush
    at 0.5 or 1 m/s until stuck, recorded: (bag path, action space file, the collector's
    examples of it)."""
    folder = tmp_path_factory.mktemp("drive")
    space_file = folder / "action_space.yaml"
    space_file.write_text("speeds: [0.5, 1.0]\nyaw_rates: [0.0]\nhold_frames: [3, 9]\n")
    config = CollectorConfig(
        world=TINY, action_space=str(space_file), out=str(folder), labels="heuristics",
        speed_weights=(0.2, 0.8), yaw_weights=(1.0,),
    )  # fmt: skip
    path = folder / "drive.bag"
    with rosbag.Bag(str(path), "w") as bag:
        sim = _RecordedSim(husky_sim.Simulator(TINY, 0), bag)
        rng = np.random.default_rng(3)
        samples, keep, end = run_episode(sim, rng, ActionSpace.load(space_file), config,
                                         start=(-9.0, 0.0, 0.0))  # fmt: skip
    assert end == "stuck"
    return path, space_file, episode_examples(samples, keep)


def test_the_recorded_drive_gives_the_collectors_examples(drive, tmp_path):
    path, space, expected = drive
    # The heuristics on the ground truth, as the simulator runs them.
    config = BagConfig(bags=(str(path),), out=str(tmp_path), action_space=str(space),
                       heuristics_topic="/ground_truth/odom")  # fmt: skip
    examples, summary = examples_of(read_bag(str(path), config), config)
    assert summary["stuck"] == 1 and summary["segments"] == 1
    # The node publishes no frame before the first step: the collector's first sample
    # (t = 0) is not in the bag, nor its one example that needs it in its past.
    assert len(expected) > 15
    assert [e["time"] for e in examples] == pytest.approx([e["time"] for e in expected[1:]])
    for got, want in zip(examples, expected[1:], strict=True):
        np.testing.assert_allclose(got["past"], want["past"], atol=1e-6)
        np.testing.assert_allclose(got["future"], want["future"], atol=1e-6)
        assert np.array_equal(got["rgb"], want["rgb"])
        assert np.array_equal(got["depth"], want["depth"])
        assert got["action_index"] == want["action_index"]
        assert np.isnan(got["map_pose"]).all() and not got["future_contact"]


def test_odometry_alone_labels_nearly_the_same(drive, tmp_path):
    # What a robot has: the heuristics on its odometry. Wheel odometry slips against a
    # bush, so the stuck window may start a frame apart: the kept examples may differ at
    # the edge of the removed stretch, by at most one sample.
    path, space, expected = drive
    config = BagConfig(bags=(str(path),), out=str(tmp_path), action_space=str(space))
    examples, summary = examples_of(read_bag(str(path), config), config)
    assert summary["stuck"] == 1
    assert abs(len(examples) - (len(expected) - 1)) <= 1


def test_convert_writes_chunks_that_training_reads(drive, tmp_path):
    from hip_learner import dataset

    path, space, expected = drive
    config = BagConfig(bags=(str(path), str(path)), out=str(tmp_path / "data"),
                       action_space=str(space), examples_per_chunk=10,
                       heuristics_topic="/ground_truth/odom")  # fmt: skip
    result = convert(config)
    assert result["examples"] == 2 * (len(expected) - 1)
    assert dataset.count_examples(str(tmp_path / "data")) == result["examples"]
    batch = next(dataset.batches(str(tmp_path / "data"), 8, seed=0))
    assert batch["rgb"].shape[1:] == (100, 100, 3) and batch["future"].shape[1:] == (10, 2)


def test_a_bag_without_the_camera_is_refused_by_topic(tmp_path):
    path = tmp_path / "odom_only.bag"
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/odom", _odometry(1.0, 0, 0, 0), rospy.Time.from_sec(1.0))
    config = BagConfig(bags=(str(path),), out=str(tmp_path), action_space="unused")
    with pytest.raises(ValueError, match="/camera/rgb/image_raw"):
        read_bag(str(path), config)
    with pytest.raises(ValueError, match="pair_slop"):
        BagConfig(bags=(str(path),), out="", action_space="", pair_slop=0.5)
