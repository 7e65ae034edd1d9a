"""Success rates with 95% Wilson intervals, per condition and world, normalised by the
strongest oracle that ran there."""

from __future__ import annotations

from collections import Counter, defaultdict

from scipy.stats import binomtest

from hip_planner import DEFAULT_PHI, DEFAULT_PHI_UNFAMILIAR

# The strong oracle (docs/PLANNER.md): the paper's global-map oracle whose map also blocks
# ground steeper than the capsize angle (0.6 rad = 34.4 degrees). Where it ran, success is
# normalised by it (an upper bound); elsewhere by the paper's oracle.
STRONG_ORACLE = "oracle,oracle_max_slope=34.4"
ORACLES = (STRONG_ORACLE, "oracle")  # the normaliser: the first of these that ran


def wilson(successes: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (0, 1 when n is 0)."""
    if n == 0:
        return 0.0, 1.0
    ci = binomtest(successes, n).proportion_ci(confidence_level=confidence, method="wilson")
    return float(ci.low), float(ci.high)


def adaptive_phi(record: dict) -> bool:
    """Whether a HIP episode's phi followed the learner's unfamiliarity: its spec's
    adaptive_phi, else what hip_planner.yaml said when it ran (`adaptive_phi_used`;
    records from before that field ran the YAML's 0)."""
    value = record.get("adaptive_phi")
    if value is None:
        value = record.get("adaptive_phi_used", False)
    return record["method"] == "hip" and bool(value)


def condition_name(record: dict) -> str:
    """'hip', 'hip,phi=0.5', 'learner,model=dim_rgb.pt': the defaults are left out. Names
    say what ran, whatever the YAML's defaults: 'hip' is HIP with a fixed phi of 0.75,
    'hip,adaptive_phi=1' HIP with adaptive phi from 0.75, 'hip,phi=0.25,adaptive_phi=1' from
    0.25 (the shipped HIP: figures.SHIPPED_HIP). A spec that states no phi (None: the
    YAML's, episode.with_phi) is named without one; every record states it."""
    name = record["method"]
    phi = record.get("phi")
    if record["method"] in ("hip",) and phi is not None and phi != DEFAULT_PHI:
        name += f",phi={record['phi']:g}"
    if (
        record["method"] in ("hip", "learner")
        and record.get("model", "dim_rgbd.pt") != "dim_rgbd.pt"
    ):
        name += f",model={record['model']}"
    if record.get("costmap_variant"):
        name += f",costmap_variant={record['costmap_variant']}"
    if record.get("planner_variant"):
        name += f",planner_variant={record['planner_variant']}"
    for key in (
        "cost_to_go_lookahead",
        "cost_to_go_weight",
        "adaptive_phi",
        "phi_unfamiliar",
        "oracle_max_slope",
    ):
        if key == "adaptive_phi":
            name += ",adaptive_phi=1" if adaptive_phi(record) else ""
        elif key == "phi_unfamiliar" and record.get(key) == DEFAULT_PHI_UNFAMILIAR:
            continue  # the ramp's top before campaign v6, which its records do not state
        elif record.get(key) is not None:
            name += f",{key}={float(record[key]):g}"
    if record.get("privileged"):
        name += ",privileged=1"  # a diagnostic, not a method
    if record.get("privileged_grid"):
        name += ",privileged_grid=1"  # the same
    return name


def summarise(records: list[dict]) -> dict:
    """{world: {condition: {n, successes, rate, ci, normalised, failures, time, path_length}}};
    `normalised` is rate / the oracle's rate on the same world (the first of ORACLES that
    ran there; None without oracle episodes), `normaliser` that oracle's condition;
    `time` and `path_length` are the means over the successful episodes (None without)."""
    groups: dict = defaultdict(lambda: defaultdict(list))
    for r in records:
        groups[r["world"]][condition_name(r)].append(r)
    out: dict = {}
    for world, conditions in groups.items():
        out[world] = {}
        for name, rs in conditions.items():
            n, k = len(rs), sum(bool(r["success"]) for r in rs)
            done = [r for r in rs if r["success"] and "time" in r]
            out[world][name] = {
                "n": n,
                "successes": k,
                "rate": k / n if n else 0.0,
                "ci95": wilson(k, n),
                "failures": dict(Counter(r["failure"] for r in rs if not r["success"])),
                "time": sum(r["time"] for r in done) / len(done) if done else None,
                "path_length": sum(r["path_length"] for r in done) / len(done) if done else None,
            }
        normaliser = next((o for o in ORACLES if o in out[world]), None)
        base = out[world][normaliser]["rate"] if normaliser else 0.0
        for entry in out[world].values():
            entry["normalised"] = entry["rate"] / base if base > 0 else None
            entry["normaliser"] = normaliser if base > 0 else None
    return out


def sign_test(wins: int, losses: int) -> float:
    """Exact two-sided McNemar (sign) test of discordant pairs: the chance of a split at least
    this uneven if either side were as likely to win each pair."""
    if wins + losses == 0:
        return 1.0
    return float(binomtest(wins, wins + losses, 0.5).pvalue)


def holm(pvalues: dict) -> dict:
    """Holm's step-down adjustment of a family of tests' p-values ({test: p} -> {test:
    adjusted p}): the i-th smallest of m times (m - i + 1), never below a smaller one's,
    at most 1. A test holds at level alpha for the whole family when its adjusted p is
    below alpha."""
    adjusted, running = {}, 0.0
    order = sorted(pvalues, key=pvalues.get)
    for i, test in enumerate(order):
        running = max(running, min(1.0, (len(order) - i) * pvalues[test]))
        adjusted[test] = running
    return adjusted


def _outcomes(records: list[dict], world: str) -> dict:
    """condition -> {(layout, seed): success} in `world`."""
    outcome: dict = defaultdict(dict)
    for r in records:
        if r["world"] == world:
            outcome[condition_name(r)][(r.get("layout"), r.get("seed"))] = bool(r["success"])
    return outcome


def shared_successes(records: list[dict], world: str, conditions: list[str]) -> tuple:
    """(pairs, {condition: successes}) on the start/goal pairs every condition ran."""
    outcome = _outcomes(records, world)
    shared = set.intersection(*(set(outcome[c]) for c in conditions)) if conditions else set()
    return len(shared), {c: sum(outcome[c][k] for k in shared) for c in conditions}


def paired(records: list[dict], world: str, a: str, b: str) -> dict:
    """Conditions a and b on the start/goal pairs both ran (same layout and seed): pairs,
    a_only and b_only (one succeeded, the other did not) and the sign test's p."""
    outcome = _outcomes(records, world)
    shared = outcome[a].keys() & outcome[b].keys()
    a_only = sum(outcome[a][k] and not outcome[b][k] for k in shared)
    b_only = sum(outcome[b][k] and not outcome[a][k] for k in shared)
    return {"pairs": len(shared), "a_only": a_only, "b_only": b_only,
            "p": sign_test(a_only, b_only)}  # fmt: skip


def unfamiliarity(records: list[dict], world: str, condition: str) -> list[tuple]:
    """(mean, largest) unfamiliarity of the learner per episode of `condition` in `world`,
    for the episodes that measured it."""
    return [(r["unfamiliarity_mean"], r["unfamiliarity_max"]) for r in records
            if r["world"] == world and condition_name(r) == condition
            and r.get("unfamiliarity_max") is not None]  # fmt: skip


def mapped_collisions(records: list[dict], world: str, condition: str) -> dict | None:
    """Of `condition`'s episodes in `world` that recorded them (a costmap was built):
    how many touched a rigid part that was lethal in the last replan's grid, those
    contacts among all, the stuck failures against such a part, and the trapped
    failures with and without such a contact before them."""
    rs = [r for r in records if r["world"] == world and condition_name(r) == condition
          and r.get("mapped_collisions") is not None]  # fmt: skip
    if not rs:
        return None
    return {
        "of": len(rs),
        "episodes": sum(r["mapped_collisions"] > 0 for r in rs),
        "mapped": sum(r["mapped_collisions"] for r in rs),
        "contacts": sum(r.get("contacts", 0) for r in rs),
        "stuck_on_mapped": sum(bool(r.get("stuck_on_mapped")) for r in rs),
        "trapped": sum(r.get("failure") == "trapped" for r in rs),
        "trapped_after_one": sum(
            r.get("failure") == "trapped" and r["mapped_collisions"] > 0 for r in rs
        ),  # fmt: skip
    }
