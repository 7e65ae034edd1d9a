"""Long jobs on a Ray cluster: data collection chunks and evaluation episodes.

A Ray worker imports the job's function by its module, so every node must hold the
built workspace (the catkin devel space and the venv, at any path) and the models,
and its raylet must have been started inside that environment (`tools/run.sh ray
start ...`); docs/EVALUATION.md, "On a Ray cluster". Before any job is scheduled,
`check_nodes` runs a caller's check on every alive node, so that a node that lacks
something is named with what it lacks, instead of a campaign of error records or a
wait for a node that never answers.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from typing import Any


class ClusterError(RuntimeError):
    """A node of the cluster cannot run the jobs (named, with the reason)."""


def check_nodes(check: Callable[[], Any], timeout: float = 120.0) -> dict[str, Any]:
    """Runs `check()` on every alive node of the connected cluster, pinned to it; returns
    {node id: what it returned}. Raises ClusterError naming each node whose check raised,
    could not be loaded there, or did not answer within `timeout` seconds."""
    import ray
    from ray.util.scheduling_strategies import NodeAffinitySchedulingStrategy

    def run_check():  # (ray.remote takes functions, not partials)
        return check()

    nodes = [n for n in ray.nodes() if n.get("Alive")]
    remote = ray.remote(num_cpus=0)(run_check)
    pending = {
        n["NodeID"]: remote.options(
            scheduling_strategy=NodeAffinitySchedulingStrategy(n["NodeID"], soft=False)
        ).remote()
        for n in nodes
    }
    address = {n["NodeID"]: n.get("NodeManagerAddress", "?") for n in nodes}
    ready, _ = ray.wait(list(pending.values()), num_returns=len(pending), timeout=timeout)
    answers, problems = {}, []
    for node, ref in pending.items():
        where = f"node {node[:12]} ({address[node]})"
        if ref not in ready:
            problems.append(f"{where}: no answer to the check within {timeout:.0f} s")
            ray.cancel(ref, force=True)
            continue
        try:
            answers[node] = ray.get(ref)
        except Exception as error:  # noqa: BLE001 - every node's reason is reported
            problems.append(f"{where}: {_reason(error)}")
    if problems:
        raise ClusterError(
            "the cluster cannot run these jobs:\n  " + "\n  ".join(problems) + "\n"
            "every node needs the built workspace and the models, and its raylet started "
            "inside them (tools/run.sh ray start ...; docs/EVALUATION.md)"
        )
    return answers


def _reason(error: Exception) -> str:
    """The innermost message of a Ray task error (a traceback would bury it)."""
    cause = getattr(error, "cause", None) or error
    text = f"{type(cause).__name__}: {cause}"
    return text.strip().splitlines()[-1] if "\n" in text else text


def ray_map(
    fn: Callable[[Any], Any],
    jobs: Iterable[Any],
    address: str,
    check: Callable[[], Any],
    env_vars: dict[str, str] | None = None,
) -> Iterator[Any]:
    """fn(job) for every job on the Ray cluster at `address` (one CPU each), results as
    they finish, after `check_nodes(check)`. `env_vars` go to every worker through
    Ray's runtime environment (the only thing it carries here)."""
    import ray

    ray.init(address=address, ignore_reinit_error=True, runtime_env={"env_vars": env_vars or {}})
    check_nodes(check)
    remote = ray.remote(num_cpus=1)(fn)
    pending = [remote.remote(job) for job in jobs]
    while pending:
        ready, pending = ray.wait(pending, num_returns=1)
        yield ray.get(ready[0])
