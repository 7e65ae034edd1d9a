#!/usr/bin/env python3
"""make bench-sim: husky_sim's sensor frame against pybullet's, and its realtime factor.

Writes bench/results/sim.json. Both simulators render the same world layout from
the same pose with the world file's default sensors (reported in the JSON):

- sensor_frame_ms: one RGB-D camera frame plus one LiDAR scan (Embree), through
  the Python module, as data collection uses it.
- pybullet_sensor_frame_ms: the same camera through pybullet's TinyRenderer and
  the same LiDAR rays through rayTestBatch, on the same primitives and terrain.
- realtime_factor: simulated seconds per wall second, headless on one core,
  physics at its default rate, camera and LiDAR at their default rates.

Each figure is the median of repeated runs within this one process.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np
from timing import measured_at, median_ms

import husky_sim

ROOT = Path(__file__).resolve().parents[1]
WORLDS = ROOT / "catkin_ws" / "src" / "hip_bringup" / "worlds"


class PybulletScene:
    """The husky_sim world's terrain and primitives as pybullet static bodies."""

    def __init__(self, sim: husky_sim.Simulator):
        import pybullet as p

        self.p = p
        self.client = p.connect(p.DIRECT)
        info = sim.world_info()
        heights = info.heights
        res = info.terrain_resolution
        rows, cols = heights.shape
        terrain = p.createCollisionShape(
            p.GEOM_HEIGHTFIELD,
            meshScale=[res, res, 1.0],
            heightfieldData=heights.flatten().tolist(),
            numHeightfieldRows=cols,
            numHeightfieldColumns=rows,
            physicsClientId=self.client,
        )
        # pybullet centres heightfields on their height range, like Bullet.
        centre_z = 0.5 * (heights.min() + heights.max())
        ox, oy = info.terrain_origin
        p.createMultiBody(
            0,
            terrain,
            basePosition=[ox + res * (cols - 1) / 2, oy + res * (rows - 1) / 2, centre_z],
            physicsClientId=self.client,
        )
        for prim in info.primitives:
            color = list(info.classes[prim.class_index].part_colors[prim.part_index])
            if prim.shape == "box":
                half = [prim.length / 2, prim.width / 2, prim.height / 2]
                col = p.createCollisionShape(
                    p.GEOM_BOX, halfExtents=half, physicsClientId=self.client
                )
                vis = p.createVisualShape(
                    p.GEOM_BOX,
                    halfExtents=half,
                    rgbaColor=color + [1.0],
                    physicsClientId=self.client,
                )
            elif prim.shape == "sphere":  # ellipsoids as spheres
                col = p.createCollisionShape(
                    p.GEOM_SPHERE, radius=prim.radius, physicsClientId=self.client
                )
                vis = p.createVisualShape(
                    p.GEOM_SPHERE,
                    radius=prim.radius,
                    rgbaColor=color + [1.0],
                    physicsClientId=self.client,
                )
            else:  # cylinders; cones as cylinders, pybullet has no cone
                col = p.createCollisionShape(
                    p.GEOM_CYLINDER,
                    radius=prim.radius,
                    height=prim.height,
                    physicsClientId=self.client,
                )
                vis = p.createVisualShape(
                    p.GEOM_CYLINDER,
                    radius=prim.radius,
                    length=prim.height,
                    rgbaColor=color + [1.0],
                    physicsClientId=self.client,
                )
            base = prim.base
            p.createMultiBody(
                0,
                col,
                vis,
                basePosition=[base[0], base[1], base[2] + prim.height / 2],
                baseOrientation=p.getQuaternionFromEuler([0, 0, prim.yaw]),
                physicsClientId=self.client,
            )
        self.intrinsics = sim.camera_intrinsics()
        config = sim.sensor_config()
        self.camera_range = config.camera.max_range
        lidar = config.lidar
        elevations = np.radians(np.linspace(*lidar.vfov_deg, lidar.beams))
        azimuths = 2 * np.pi * np.arange(lidar.horizontal_samples) / lidar.horizontal_samples
        el, az = np.meshgrid(elevations, azimuths, indexing="ij")
        self.lidar_dirs = np.stack(
            [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], axis=-1
        ).reshape(-1, 3)
        self.lidar_range = lidar.max_range

    def render(self, camera_pose: np.ndarray, lidar_pose: np.ndarray) -> None:
        p, k = self.p, self.intrinsics
        eye = camera_pose[:3, 3]
        forward, down = camera_pose[:3, 2], camera_pose[:3, 1]
        view = p.computeViewMatrix(eye.tolist(), (eye + forward).tolist(), (-down).tolist())
        vfov = np.degrees(2 * np.arctan(0.5 * k.height / k.fy))
        projection = p.computeProjectionMatrixFOV(vfov, k.width / k.height, 0.05, self.camera_range)
        p.getCameraImage(
            k.width,
            k.height,
            view,
            projection,
            renderer=p.ER_TINY_RENDERER,
            physicsClientId=self.client,
        )
        origin = lidar_pose[:3, 3]
        dirs = self.lidar_dirs @ lidar_pose[:3, :3].T
        starts = np.repeat(origin[None], len(dirs), axis=0)
        ends = starts + self.lidar_range * dirs
        p.rayTestBatch(starts.tolist(), ends.tolist(), numThreads=1, physicsClientId=self.client)


def realtime_factor(sim: husky_sim.Simulator, seconds: float) -> float:
    sim.reset(1)
    frames = int(round(seconds / sim.frame_dt))
    start = time.perf_counter()
    for k in range(frames):
        frame = sim.step(0.8, 0.5 * np.sin(k / 40))
        if frame.camera_due:
            sim.camera()
        if frame.lidar_due:
            sim.lidar()
    return seconds / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--world", default=str(WORLDS / "in_distribution_sparse.yaml"))
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--sim-seconds", type=float, default=60.0)
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "sim.json")
    args = parser.parse_args()
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # one core, as the target says

    sim = husky_sim.Simulator(args.world, 0)
    sim.reset(0)
    sim.step(0.0, 0.0)

    def ours():
        sim.camera()
        sim.lidar()

    ours_ms = median_ms(ours, args.repeats)
    scene = PybulletScene(sim)
    camera_pose, lidar_pose = sim.camera_pose(), sim.lidar_pose()
    theirs_ms = median_ms(lambda: scene.render(camera_pose, lidar_pose), max(5, args.repeats // 3))
    rtf = statistics.median(realtime_factor(sim, args.sim_seconds) for _ in range(3))
    result = {
        "sensor_frame_ms": round(ours_ms, 3),
        "pybullet_sensor_frame_ms": round(theirs_ms, 3),
        "speedup_vs_pybullet": round(theirs_ms / ours_ms, 1),
        "realtime_factor": round(rtf, 1),
        "targets": {"speedup_vs_pybullet": ">= 20", "realtime_factor": ">= 50"},
        "world": Path(args.world).name,
        "layout_seed": 0,
        "sensor_config": sim.sensor_config().to_dict(),
        "machine": {
            "cpu": platform.processor() or platform.machine(),
            "cores_used": 1,
            "nproc": os.cpu_count(),
        },
        "commit": measured_at(),
        "command": "make bench-sim",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps(result, indent=2, default=lambda o: np.asarray(o).tolist()) + "\n"
    )
    print(
        json.dumps(
            {
                k: result[k]
                for k in (
                    "sensor_frame_ms",
                    "pybullet_sensor_frame_ms",
                    "speedup_vs_pybullet",
                    "realtime_factor",
                )
            }
        )
    )


if __name__ == "__main__":
    main()
