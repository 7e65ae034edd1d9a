"""A real Ray cluster: a head and a second node started with `ray start`, as a user's
cluster is (docs/EVALUATION.md, "On a Ray cluster"), by `make bench-ray` in a network
namespace of its own."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.ray
BENCH = Path(__file__).resolve().parents[4] / "bench" / "bench_ray.py"


def test_two_nodes_record_what_local_workers_record_and_a_bare_node_is_named(tmp_path):
    pytest.importorskip("ray")
    if subprocess.run(["unshare", "-n", "true"], capture_output=True).returncode != 0:
        pytest.skip("no network namespace for the cluster (unshare -n needs root)")
    out = tmp_path / "ray.json"
    subprocess.run([sys.executable, str(BENCH), "--worlds", "in_distribution_sparse",
                    "--conditions", "straight", "costmap", "--episodes", "2", "--chunks", "2",
                    "--out", str(out)], check=True, timeout=900)  # fmt: skip
    result = json.loads(out.read_text())
    assert result["campaign"] == {**result["campaign"], "episodes": 4, "nodes": 2,
                                  "identical_to_local": 4}  # fmt: skip
    assert result["collect"] == {"chunks": 2, "identical_to_local": 2}
    bare = result["node_without_workspace"]
    assert bare["refused"] and bare["records_written"] == 0
    assert "No module named 'hip_eval'" in bare["message"]
