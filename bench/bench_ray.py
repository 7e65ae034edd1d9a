#!/usr/bin/env python3
"""make bench-ray: a real two-node Ray cluster on this machine, against local runs.

Writes bench/results/ray_cluster.json. Re-runs itself inside a network namespace of
its own (`unshare -n`: loopback plus one test address on it), so that the cluster's
traffic never leaves this process tree. There it starts a head and a second node with
`ray start` (one CPU each), then:

- runs a seeded sample of dense development episodes (layouts 50-59) on the cluster
  and with local workers, and compares every record (outcome, time, path, clearance);
- collects data chunks on the cluster and locally, and compares their arrays;
- starts a third node without the workspace's environment and requires the
  campaign to stop with a ClusterError naming it before any episode is recorded.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RAY = str(Path(sys.executable).with_name("ray"))
HOST = "10.77.0.1"  # the namespace's test address (on its loopback device)
COMPARED = ["success", "outcome", "failure", "time", "path_length", "distance_to_goal",
            "replans", "min_clearance", "unfamiliarity_mean", "start", "goal"]  # fmt: skip


def in_namespace(argv: list[str]) -> int:
    """Runs this script again in a new network namespace (root, or unshare's rights)."""
    setup = (f"ip link set lo up && ip addr add {HOST}/32 dev lo && "
             f"ip route add default dev lo src {HOST}")  # fmt: skip
    command = shlex.join([sys.executable, __file__, "--inside", *argv])
    # (a multi-node cluster needs Ray's cluster mode, which this variable would switch off)
    env = {k: v for k, v in os.environ.items() if k != "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"}
    return subprocess.run(["unshare", "-n", "sh", "-c", f"{setup} && exec {command}"],
                          env=env).returncode  # fmt: skip


def ray(*args: str, env: dict | None = None) -> None:
    subprocess.run([RAY, *args], env=env or os.environ, check=True, capture_output=True,
                   timeout=180)  # fmt: skip


def same_chunks(a: Path, b: Path) -> bool:
    import numpy as np

    with np.load(a) as x, np.load(b) as y:
        if set(x.files) != set(y.files):
            return False
        events_x, events_y = json.loads(str(x["events"])), json.loads(str(y["events"]))
        events_x.pop("wall_s"), events_y.pop("wall_s")
        arrays = all(np.array_equal(x[k], y[k]) for k in x.files if k != "events")
        return arrays and events_x == events_y


def inside(args: argparse.Namespace) -> dict:
    from timing import without_workspace

    from hip_eval import campaign
    from hip_learner.cli import CONFIG, WORLDS
    from hip_learner.cluster import ClusterError
    from hip_learner.data import CollectorConfig, chunk_path, collect

    scratch = Path(tempfile.mkdtemp(prefix="hipray", dir="/tmp"))  # short: socket paths
    address = f"{HOST}:6379"
    node = ("--num-cpus", "1", "--disable-usage-stats")
    result: dict = {}
    try:
        ray("start", "--head", "--port", "6379", "--include-dashboard", "false",
            "--temp-dir", str(scratch / "ray"), *node)  # fmt: skip
        ray("start", "--address", address, *node)
        import ray as ray_api

        specs = campaign.episodes(args.worlds, args.conditions, args.episodes,
                                  first_seed=args.first_seed, first_layout=50)  # fmt: skip
        start = time.perf_counter()
        summary = campaign.run(specs, scratch / "cluster.jsonl", ray_address=address,
                               progress=False)  # fmt: skip
        cluster_s = time.perf_counter() - start
        nodes = sum(n["Alive"] for n in ray_api.nodes())
        start = time.perf_counter()
        campaign.run(specs, scratch / "local.jsonl", workers=2, progress=False)
        local_s = time.perf_counter() - start
        records = campaign.read_records(scratch / "cluster.jsonl")
        on_cluster = {campaign.key_of(r): r for r in records}
        local = campaign.read_records(scratch / "local.jsonl")
        identical = sum(
            all(on_cluster[campaign.key_of(r)].get(k) == r.get(k) for k in COMPARED) for r in local
        )
        result["campaign"] = {"episodes": summary["episodes"], "nodes": nodes,
                              "identical_to_local": identical, "cluster_s": round(cluster_s, 1),
                              "local_s": round(local_s, 1)}  # fmt: skip

        data = dict(world=str(WORLDS / "in_distribution.yaml"),
                    action_space=str(CONFIG / "action_space.yaml"), layouts=(0,),
                    chunks_per_layout=args.chunks, examples_per_chunk=60, workers=2)  # fmt: skip
        collect(CollectorConfig(out=str(scratch / "ray_chunks"), **data), ray_address=address)
        collect(CollectorConfig(out=str(scratch / "local_chunks"), **data))
        same = sum(
            same_chunks(
                chunk_path(scratch / "ray_chunks", 0, c), chunk_path(scratch / "local_chunks", 0, c)
            )
            for c in range(args.chunks)
        )
        result["collect"] = {"chunks": args.chunks, "identical_to_local": same}

        bare = without_workspace(dict(os.environ))
        ray("start", "--address", address, *node, env=bare)
        try:
            campaign.run(specs[:2], scratch / "bare.jsonl", ray_address=address, progress=False)
            result["node_without_workspace"] = {"refused": False}
        except ClusterError as error:
            recorded = campaign.read_records(scratch / "bare.jsonl")
            result["node_without_workspace"] = {"refused": True, "message": str(error),
                                                "records_written": len(recorded)}  # fmt: skip
        ray_api.shutdown()
    finally:
        subprocess.run([RAY, "stop", "--force"], capture_output=True, timeout=180)
        subprocess.run(["rm", "-rf", str(scratch)], check=False)
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", nargs="+", default=["in_distribution", "out_of_distribution"])
    # HIP at 0.75 to 0.95, the workload ray_cluster.json measured (hip_planner.yaml's phi and
    # phi_unfamiliar changed since)
    parser.add_argument(
        "--conditions",
        nargs="+",
        default=["hip,phi=0.75,phi_unfamiliar=0.95", "costmap", "learner", "oracle"],
    )
    parser.add_argument("--episodes", type=int, default=5, help="per world and condition")
    parser.add_argument("--first-seed", type=int, default=500)
    parser.add_argument("--chunks", type=int, default=4)
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "ray_cluster.json")
    parser.add_argument("--inside", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if not args.inside:
        sys.exit(in_namespace(sys.argv[1:]))
    from timing import measured_at

    result = {**inside(args), "ray": __import__("ray").__version__, "commit": measured_at(),
              "command": "make bench-ray"}  # fmt: skip
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
