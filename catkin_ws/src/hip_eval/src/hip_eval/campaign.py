"""Campaigns: many seeded episodes in parallel worker processes, appended to a JSONL file.

`python -m hip_eval run --help`. A condition is a method with optional settings,
written `method[,key=value...]` (keys of EpisodeSpec: phi, model, bc_model,
costmap_variant, time_limit, privileged), e.g. `hip`, `hip,phi=0.5`,
`learner,model=dim_rgb.pt`, `learner,privileged=1` (a diagnostic).
Episode k of a world uses seed `first_seed + k` and layout `first_layout + k // per_layout`,
the same for every condition, so all methods meet the same start/goal pairs.

Each finished episode is appended to the results file at once; a rerun skips the
episodes already there (resume after an interruption) and the order of finishing
does not matter (records carry their whole spec).
"""

from __future__ import annotations

import json
import multiprocessing
import os
import queue
import time
from collections.abc import Iterable, Iterator
from dataclasses import MISSING, asdict, fields
from pathlib import Path

from hip_eval.episode import (
    EpisodeSpec,
    model_path,
    run_episode,
    variant_phi_unfamiliar,
    with_phi,
)
from hip_eval.threads import SINGLE_THREADED

SPEC_KEYS = [f.name for f in fields(EpisodeSpec)]
SPEC_DEFAULTS = {f.name: f.default for f in fields(EpisodeSpec) if f.default is not MISSING}
SETTINGS = {
    "phi": float,
    "model": str,
    "bc_model": str,
    "costmap_variant": str,
    "planner_variant": str,
    "time_limit": float,
    "privileged": lambda v: bool(int(v)),  # a diagnostic: hip_eval.privileged
    "privileged_grid": lambda v: bool(int(v)),  # a diagnostic too
    "cost_to_go_lookahead": float,
    "cost_to_go_weight": float,
    "adaptive_phi": lambda v: bool(int(v)),
    "phi_unfamiliar": float,
    "oracle_max_slope": float,
}


def parse_condition(text: str) -> dict:
    """'hip,phi=0.5' -> {'method': 'hip', 'phi': 0.5}; unknown keys raise ValueError."""
    method, *settings = text.split(",")
    condition: dict = {"method": method.strip()}
    for item in settings:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or key not in SETTINGS:
            raise ValueError(
                f"condition {text!r}: {item!r} is not key=value with a key of {sorted(SETTINGS)}"
            )
        condition[key] = SETTINGS[key](value.strip())
    return condition


def episodes(
    worlds: Iterable[str],
    conditions: Iterable[str],
    count: int,
    first_seed: int = 0,
    first_layout: int = 100,
    per_layout: int = 10,
) -> list[EpisodeSpec]:
    """Every (world, condition, episode) as a spec, episode-major so that partial results
    cover all conditions evenly."""
    parsed = [parse_condition(c) for c in conditions]
    # phi stated (the YAML's where the condition has none), as the records state it, so
    # that a results file resumes
    return [
        with_phi(
            EpisodeSpec(world=w, layout=first_layout + k // per_layout, seed=first_seed + k, **c)
        )
        for k in range(count)
        for w in worlds
        for c in parsed
    ]


def from_config(
    path: Path, episodes_cap: int | None = None, groups: list[int] | None = None
) -> list[EpisodeSpec]:
    """The specs of a campaign file (config/campaign.yaml), optionally fewer episodes each
    or only some of its groups (numbered from 1 in file order): a long campaign can run
    its main comparison first and the rest later into the same results file."""
    import yaml

    config = yaml.safe_load(Path(path).read_text())
    count = config["episodes"] if episodes_cap is None else min(episodes_cap, config["episodes"])
    n = len(config["groups"])
    if groups is not None and not all(1 <= g <= n for g in groups):
        raise ValueError(f"{path}: groups are numbered 1..{n}, got {groups}")
    specs: list[EpisodeSpec] = []
    for number, group in enumerate(config["groups"], start=1):
        if groups is not None and number not in groups:
            continue
        specs += episodes(
            group["worlds"],
            group["conditions"],
            count,
            config.get("first_seed", 0),
            config.get("first_layout", 100),
            config.get("per_layout", 10),
        )
    # A condition in two groups of one world runs once.
    unique = list({key_of(asdict(s)): s for s in specs}.values())
    # Episode-major across groups too: a partial campaign covers every condition evenly.
    return sorted(unique, key=lambda s: s.seed)


def key_of(record: dict) -> tuple:
    """The spec a record was run with; fields added to EpisodeSpec after the record was
    written take their defaults (so older results files still resume), and a HIP record
    without phi_unfamiliar the one it ran (spec_of)."""
    values = _top_as_ran({k: record.get(k, SPEC_DEFAULTS.get(k)) for k in SPEC_KEYS})
    return tuple(values[k] for k in SPEC_KEYS)


def _top_as_ran(spec: dict) -> dict:
    """A HIP spec's phi_unfamiliar stated: records from before campaign v6 state none, and
    ran their planner variant's, else DEFAULT_PHI_UNFAMILIAR."""
    if spec["method"] == "hip" and spec.get("phi_unfamiliar") is None:
        spec["phi_unfamiliar"] = variant_phi_unfamiliar(spec.get("planner_variant") or "")
    return spec


def spec_of(record: dict) -> EpisodeSpec:
    """The spec that reruns a record as it ran, whatever the YAML says now: a HIP
    record's adaptive phi is stated (records from before `adaptive_phi_used` ran the
    YAML's 0), and so is where it rose to (records from before campaign v6 state none:
    they ran their variant's, else DEFAULT_PHI_UNFAMILIAR)."""
    spec = {k: record[k] for k in SPEC_KEYS if k in record}
    if record["method"] == "hip" and spec.get("adaptive_phi") is None:
        spec["adaptive_phi"] = bool(record.get("adaptive_phi_used", False))
    return EpisodeSpec(**_top_as_ran(spec))


def read_records(*paths: Path) -> list[dict]:
    """The records of results files; a torn last line (a kill mid-write) is left out."""
    records = []
    for path in paths:
        if not Path(path).exists():
            continue
        for line in Path(path).read_text().splitlines():
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    return records


def done_keys(path: Path) -> set[tuple]:
    """The specs already in a results file."""
    return {key_of(r) for r in read_records(path)}


def carry_over(specs: list[EpisodeSpec], out: Path, sources: Iterable[Path],
               conditions: Iterable[str] | None = None) -> int:  # fmt: skip
    """Appends to `out` the records of earlier results files (`sources`) whose spec is
    among `specs` (and, if given, of one of `conditions`) and not yet in `out`, and
    returns how many: a campaign rerun after a change that leaves some of its conditions
    as they were takes their episodes as they ran. Each keeps its code_version; `hip_eval
    replay` on them checks that this code still gives them. Records of episodes that
    raised are left to run again."""
    if conditions is not None:
        # A condition names the same spec whatever the world and episode: the specs of
        # these conditions at the campaign's own episodes.
        parsed = [parse_condition(c) for c in conditions]
        mine = {(s.world, s.layout, s.seed) for s in specs}
        allowed = {key_of(asdict(with_phi(EpisodeSpec(world=w, layout=layout, seed=seed, **c))))
                   for w, layout, seed in mine for c in parsed}  # fmt: skip
        specs = [s for s in specs if key_of(asdict(s)) in allowed]
    wanted = {key_of(asdict(s)) for s in specs} - done_keys(out)
    taken = []
    for record in read_records(*sources):
        key = key_of(record)
        if key in wanted and record.get("outcome") != "error":
            taken.append(record)
            wanted.discard(key)
    if taken:
        out.parent.mkdir(parents=True, exist_ok=True)
        with out.open("a") as f:
            f.writelines(json.dumps(r) + "\n" for r in taken)
    return len(taken)


def _error(spec: EpisodeSpec, message: str) -> dict:
    """The record of an episode that could not run to its end."""
    return {**asdict(spec), "success": False, "outcome": "error", "failure": "error",
            "message": message}  # fmt: skip


def _run(spec: EpisodeSpec) -> dict:
    try:
        return run_episode(spec)
    except Exception as error:  # noqa: BLE001 - an episode's crash is a result to record
        return _error(spec, f"{type(error).__name__}: {error}")


def _serve(tasks, results) -> None:
    """A local worker: runs the specs it is sent until it is sent None."""
    while (task := tasks.get()) is not None:
        index, spec = task
        results.put((index, _run(spec)))


LOOKAHEAD = 32  # pending specs a free worker may pick from


def _pick(pending: list[EpisodeSpec], mine: list[tuple], others: set[tuple]) -> int:
    """Which pending spec a free worker runs: among the next LOOKAHEAD, the first of a
    world it holds (`mine`: its simulators' (world, layout)), else the first of a
    world no worker holds (`others`), else the next."""
    window = [(s.world, s.layout) for s in pending[:LOOKAHEAD]]
    for wanted in (lambda w: w in mine, lambda w: w not in others):
        for k, world in enumerate(window):
            if wanted(world):
                return k
    return 0


def _local(specs: list[EpisodeSpec], workers: int) -> Iterator[dict]:
    """Records of the specs run by `workers` processes, as they finish. Building a dense
    world costs more than an episode on it, and a worker keeps the last SIMULATORS_KEPT
    it built (hip_eval.episode.simulator): each free worker is given a spec of a world
    it holds where the next few have one. A worker that dies (a crash in C++) records
    its episode as an error and is replaced."""
    from hip_eval.episode import SIMULATORS_KEPT

    if workers <= 1:
        yield from map(_run, specs)
        return
    for name, value in SINGLE_THREADED.items():
        os.environ.setdefault(name, value)  # inherited by the spawned workers
    context = multiprocessing.get_context("spawn")
    results = context.Queue()
    pending = list(specs)
    held: list[list[tuple]] = [[] for _ in range(workers)]  # most recent last
    running: list[EpisodeSpec | None] = [None] * workers
    procs, queues = [None] * workers, [None] * workers

    def start(w: int) -> None:
        queues[w] = context.Queue()
        procs[w] = context.Process(target=_serve, args=(queues[w], results), daemon=True)
        procs[w].start()
        held[w] = []

    def give(w: int) -> None:
        if not pending:
            running[w] = None
            return
        if not procs[w].is_alive():  # it sent its last record and died
            start(w)
        others = {world for v in range(workers) if v != w for world in held[v]}
        spec = pending.pop(_pick(pending, held[w], others))
        world = (spec.world, spec.layout)
        held[w] = ([x for x in held[w] if x != world] + [world])[-SIMULATORS_KEPT:]
        running[w] = spec
        queues[w].put((w, spec))

    try:
        for w in range(workers):
            start(w)
            give(w)
        while any(s is not None for s in running):
            try:
                w, record = results.get(timeout=1.0)
            except queue.Empty:
                for w, proc in enumerate(procs):
                    if running[w] is not None and not proc.is_alive():
                        yield _error(running[w], f"the worker died (exit code {proc.exitcode})")
                        start(w)
                        give(w)
                continue
            yield record
            give(w)
    finally:
        for w, proc in enumerate(procs):
            if proc is not None and proc.is_alive():
                queues[w].put(None)
        for proc in procs:
            if proc is not None:
                proc.join(timeout=5)
                if proc.is_alive():
                    proc.terminate()


def _sha256(path: Path) -> str:
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def needed_files(specs: list[EpisodeSpec]) -> dict[str, str]:
    """{'model NAME' or 'world NAME': sha256} of every file the specs read."""
    from hip_eval.episode import models_dir, world_file

    files = {f"world {s.world}": world_file(s.world) for s in specs}
    files["model trajectory_library.csv"] = models_dir() / "trajectory_library.csv"
    for path in {model_path(s) for s in specs} - {None}:
        files[f"model {path.name}"] = path
    return {name: _sha256(path) for name, path in sorted(files.items())}


def node_check(expected: dict[str, str], version: str) -> str:
    """Run on each Ray node before a campaign: the episode code and its C++ cores import,
    every file the episodes read is there with the driver's contents, and the code is the
    driver's version (records name it). Raises naming what is missing or different."""
    from hip_eval.episode import _code_version, models_dir, world_file

    here = {}
    for name in expected:
        kind, file = name.split(" ", 1)
        path = world_file(file) if kind == "world" else models_dir() / file
        if not path.is_file():
            raise FileNotFoundError(f"no {kind} file {path}")
        here[name] = _sha256(path)
    differ = sorted(n for n in expected if here[n] != expected[n])
    if differ:
        raise ValueError(f"files differ from the driver's: {', '.join(differ)}")
    if _code_version() != version:
        raise ValueError(f"code version {_code_version()}, the driver's is {version}")
    return version


def _ray(specs: list[EpisodeSpec], address: str) -> Iterator[dict]:
    from functools import partial

    from hip_eval.episode import _code_version
    from hip_learner.cluster import ray_map

    check = partial(node_check, needed_files(specs), _code_version())
    yield from ray_map(_run, specs, address, check, env_vars=SINGLE_THREADED)


def run(
    specs: list[EpisodeSpec],
    out: Path,
    workers: int = 2,
    ray_address: str | None = None,
    progress: bool = True,
) -> dict:
    """Runs the specs not yet in `out`, appending each record as it finishes."""
    from tqdm import tqdm

    out.parent.mkdir(parents=True, exist_ok=True)
    done = done_keys(out)
    todo = [s for s in specs if key_of(asdict(s)) not in done]
    missing = sorted({str(p) for p in map(model_path, todo) if p is not None and not p.is_file()})
    if missing:
        raise FileNotFoundError(f"the campaign needs model files that do not exist: {missing}")
    started = time.time()
    bar = tqdm(total=len(specs), initial=len(specs) - len(todo), unit="ep", disable=not progress)
    results = _ray(todo, ray_address) if ray_address else _local(todo, workers)
    successes = 0
    with out.open("a") as f:
        for record in results:
            f.write(json.dumps(record) + "\n")
            f.flush()
            successes += bool(record.get("success"))
            bar.update(1)
            bar.set_postfix(ok=f"{successes}/{bar.n - (len(specs) - len(todo))}")
    bar.close()
    seconds = time.time() - started
    return {
        "episodes": len(todo),
        "skipped": len(specs) - len(todo),
        "seconds": round(seconds, 1),
        "episodes_per_hour": round(3600 * len(todo) / seconds, 1) if todo else None,
    }


# What a replay must reproduce exactly (wall time and the code version may differ).
REPLAYED = ["success", "outcome", "failure", "time", "path_length", "distance_to_goal", "replans"]


def replay(records: list[dict], sample: int, seed: int = 0, workers: int = 2) -> dict:
    """Reruns `sample` recorded episodes drawn with `seed` and compares what they record:
    the check that a results file is what this code gives."""
    import random

    drawn = random.Random(seed).sample(records, min(sample, len(records)))
    specs = [spec_of(r) for r in drawn]
    by_key = {key_of(asdict(s)): r for s, r in zip(specs, drawn, strict=True)}
    differ = []
    for rerun in _local(specs, workers):
        old = by_key[key_of(rerun)]
        changed = {k: (old.get(k), rerun.get(k)) for k in REPLAYED if old.get(k) != rerun.get(k)}
        if changed:
            differ.append({"spec": {k: old.get(k) for k in SPEC_KEYS}, "changed": changed,
                           "recorded_with": old.get("code_version")})  # fmt: skip
    return {"replayed": len(specs), "identical": len(specs) - len(differ), "differ": differ}
