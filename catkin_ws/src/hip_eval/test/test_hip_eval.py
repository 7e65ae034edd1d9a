"""hip_eval: seeded in-process episodes, resumable campaigns, success statistics."""

import json
import math
from dataclasses import asdict

import pytest

from hip_eval import campaign, stats
from hip_eval.episode import (
    EpisodeSpec,
    costmap_params,
    navigator_params,
    run_episode,
    with_phi,
)

# These tests check the harness, not the benchmark: they run on the sparse world, whose
# episodes take a third of the dense benchmark worlds' time.
SPARSE = "in_distribution_sparse"


def _without_wall(record: dict) -> dict:
    return {k: v for k, v in record.items() if k != "wall_s"}


def test_conditions_parse_and_refuse_unknown_settings():
    assert campaign.parse_condition("hip") == {"method": "hip"}
    assert campaign.parse_condition("hip, phi=0.5") == {"method": "hip", "phi": 0.5}
    assert campaign.parse_condition("learner,model=dim_rgb.pt")["model"] == "dim_rgb.pt"
    with pytest.raises(ValueError, match="'speed=2' is not key=value with a key of"):
        campaign.parse_condition("hip,speed=2")


def test_planner_and_costmap_settings_parse_and_name_their_condition():
    c = campaign.parse_condition(
        "hip,cost_to_go_lookahead=4.5,adaptive_phi=1,costmap_variant=grass_lethal+alpha_per_cell"
    )
    assert c == {"method": "hip", "cost_to_go_lookahead": 4.5, "adaptive_phi": True,
                 "costmap_variant": "grass_lethal+alpha_per_cell"}  # fmt: skip
    spec = with_phi(EpisodeSpec(world=SPARSE, layout=100, seed=0, **c))  # as campaigns state it
    name = stats.condition_name(asdict(spec))
    assert "cost_to_go_lookahead=4.5" in name and "adaptive_phi=1" in name
    assert navigator_params(spec)["cost_to_go_lookahead"] == 4.5
    # Variants joined by '+' apply in order; an unknown one names its file.
    params = costmap_params("grass_lethal+alpha_per_cell")
    assert params["band_min"] == 0.25 and params["grid_softmax"] == 0
    with pytest.raises(FileNotFoundError, match="hip_costmap_no_such_variant.yaml"):
        costmap_params("no_such_variant")
    # A planner variant's keys reach the Navigator's parameters over the defaults.
    paper = EpisodeSpec(world=SPARSE, layout=100, seed=0, method="hip", planner_variant="paper")
    assert navigator_params(spec)["footprint_length"] > 0.5
    assert navigator_params(paper)["footprint_length"] == 0
    assert navigator_params(paper)["learned_cap"] == 0
    assert "planner_variant=paper" in stats.condition_name(asdict(paper))


def test_a_misspelt_key_in_a_parameter_file_is_refused_by_name(monkeypatch):
    # The nodes warn of a key they do not read; an evaluation refuses it, naming the file.
    from hip_eval import episode

    read = episode._yaml

    def with_typo(name):
        params = read(name)
        if name in ("hip_planner_paper.yaml", "hip_costmap_grass_lethal.yaml"):
            params["directive_widht" if "planner" in name else "band_mni"] = 1.0
        return params

    monkeypatch.setattr(episode, "_yaml", with_typo)
    paper = EpisodeSpec(world=SPARSE, layout=100, seed=0, method="hip", planner_variant="paper")
    with pytest.raises(
        ValueError, match=r"hip_planner_paper.yaml: unknown keys \['directive_widht'\]"
    ):
        navigator_params(paper)
    with pytest.raises(ValueError, match=r"grass_lethal.yaml: unknown keys \['band_mni'\]"):
        costmap_params("grass_lethal")
    # The shipped files alone pass (their node keys included).
    assert navigator_params(EpisodeSpec(world=SPARSE, layout=100, seed=0, method="hip"))
    assert costmap_params("")


def test_ros_episodes_take_one_variant_file_each_and_refuse_in_process_overrides():
    from hip_eval.ros_episode import launch_args

    spec = EpisodeSpec(world=SPARSE, layout=100, seed=0, method="hip", planner_variant="paper",
                       costmap_variant="paper")  # fmt: skip
    args = launch_args(spec, (1.0, 2.0))
    assert "planner_variant:=paper" in args and "costmap_variant:=paper" in args
    with pytest.raises(ValueError, match="one variant file"):
        launch_args(EpisodeSpec(SPARSE, 100, 0, "hip", costmap_variant="rocks+slopes"), (1, 2))
    with pytest.raises(ValueError, match="cost_to_go_lookahead: set in process only"):
        launch_args(EpisodeSpec(SPARSE, 100, 0, "hip", cost_to_go_lookahead=4.5), (1, 2))


def test_the_cost_to_go_turns_the_directive_region_and_hip_reports_unfamiliarity():
    aims = []

    def grab(ctx):
        nav, (x, y, _) = ctx["navigator"], ctx["pose"]
        if nav.status.replans > len(aims):  # a plan, not a wait for the first grid
            aims.append((nav.last_aim(), (x, y)))
        return len(aims) >= 6

    spec = EpisodeSpec(world=SPARSE, layout=100, seed=0, method="costmap",
                       cost_to_go_lookahead=4.5)  # fmt: skip
    run_episode(spec, on_replan=grab)
    # Once the grid has come, the region aims 4.5 m along the cost-to-go, not at the goal.
    later = [math.dist(aim, xy) for aim, xy in aims[2:]]
    assert all(4.0 < d < 5.0 for d in later), later
    record = run_episode(EpisodeSpec(world=SPARSE, layout=100, seed=0, method="hip"))
    assert record["unfamiliarity_mean"] is not None and record["unfamiliarity_mean"] > 0
    assert record["unfamiliarity_max"] >= record["unfamiliarity_mean"]


def test_every_condition_meets_the_same_seeds_and_layouts():
    specs = campaign.episodes(["tiny"], ["hip", "oracle"], 25, first_layout=100, per_layout=10)
    assert len(specs) == 50
    by_method = {m: [(s.seed, s.layout) for s in specs if s.method == m] for m in ("hip", "oracle")}
    assert by_method["hip"] == by_method["oracle"]
    assert by_method["hip"][24] == (24, 102)


def test_a_campaign_file_runs_whole_or_by_group_each_condition_once(tmp_path):
    config = tmp_path / "c.yaml"
    config.write_text(
        "episodes: 4\nfirst_layout: 50\ngroups:\n"
        "  - {worlds: [tiny], conditions: [hip, learner]}\n"
        "  - {worlds: [tiny], conditions: [straight, hip]}\n"
    )
    everything = campaign.from_config(config)
    assert len(everything) == 12 and [s.seed for s in everything] == sorted(
        s.seed for s in everything
    )
    assert {s.method for s in campaign.from_config(config, groups=[2])} == {"straight", "hip"}
    first = campaign.from_config(config, episodes_cap=2, groups=[1])
    assert [(s.seed, s.method) for s in first] == [
        (0, "hip"),
        (0, "learner"),
        (1, "hip"),
        (1, "learner"),
    ]
    with pytest.raises(ValueError, match="1..2"):
        campaign.from_config(config, groups=[3])


def test_an_episode_replays_identically_and_the_oracle_reaches_its_goal():
    spec = EpisodeSpec(world=SPARSE, layout=100, seed=0, method="oracle")
    first, second = run_episode(spec), run_episode(spec)
    assert _without_wall(first) == _without_wall(second)
    assert first["success"] and first["distance_to_goal"] < 1.0
    assert first["goal_distance"] >= 10.0
    assert first["min_clearance"] > 0.0


def test_hip_runs_with_the_shipped_models_in_process():
    record = run_episode(EpisodeSpec(world=SPARSE, layout=100, seed=0, method="hip"), trace=True)
    # The shipped models reach this goal (16.8 m; a regression in any part shows here).
    assert record["success"] and record["replans"] >= 5
    # The learned term acts: the costmap alone drives another path from the same start.
    costmap = run_episode(EpisodeSpec(world=SPARSE, layout=100, seed=0, method="costmap"),
                          trace=True)  # fmt: skip
    assert record["trace"] != costmap["trace"]
    # The first plan waits for the first camera frame: every plan had the learner.
    assert record["learner_missing_replans"] == 0


def test_a_campaign_appends_and_resumes(tmp_path):
    out = tmp_path / "results.jsonl"
    specs = campaign.episodes([SPARSE], ["straight"], 3)
    campaign.run(specs[:2], out, workers=1, progress=False)
    assert len(out.read_text().splitlines()) == 2
    out.write_text(out.read_text() + '{"torn line')  # a kill mid-write
    summary = campaign.run(specs, out, workers=1, progress=False)
    assert summary["skipped"] == 2 and summary["episodes"] == 1
    seeds = sorted(json.loads(line)["seed"] for line in out.read_text().splitlines()[:2])
    assert seeds == [0, 1]


def test_a_free_worker_takes_a_world_it_holds_else_one_nobody_holds():
    def spec(world, layout):
        return EpisodeSpec(world, layout, 0, "straight")

    pending = [spec("a", 1), spec("b", 1), spec("c", 1), spec("b", 2)]
    assert campaign._pick(pending, mine=[("b", 2)], others={("a", 1)}) == 3
    assert campaign._pick(pending, mine=[], others={("a", 1)}) == 1
    assert campaign._pick(pending, mine=[], others={("a", 1), ("b", 1), ("c", 1), ("b", 2)}) == 0
    far = [spec("a", 1)] * campaign.LOOKAHEAD + [spec("b", 2)]
    assert campaign._pick(far, mine=[("b", 2)], others=set()) == 0  # beyond the lookahead


def test_two_local_workers_record_what_one_does():
    specs = campaign.episodes([SPARSE], ["straight", "random"], 3)
    one = {campaign.key_of(r): r for r in campaign._local(specs, 1)}
    two = {campaign.key_of(r): r for r in campaign._local(specs, 2)}
    assert one.keys() == two.keys() and len(one) == len(specs)
    for key, record in one.items():
        assert {k: record[k] for k in campaign.REPLAYED} == {
            k: two[key][k] for k in campaign.REPLAYED
        }


def test_a_replay_reproduces_recorded_episodes_and_names_what_differs(tmp_path):
    out = tmp_path / "results.jsonl"
    campaign.run(campaign.episodes([SPARSE], ["straight"], 2), out, 1, progress=False)
    records = campaign.read_records(out)
    result = campaign.replay(records, sample=2, workers=1)
    assert result == {"replayed": 2, "identical": 2, "differ": []}
    records[0]["time"] += 1.0  # a record this code does not give
    result = campaign.replay(records, sample=2, workers=1)
    assert result["identical"] == 1 and list(result["differ"][0]["changed"]) == ["time"]


def test_wilson_intervals_and_normalisation_by_the_oracle():
    lo, hi = stats.wilson(5, 10)
    assert lo == pytest.approx(0.2366, abs=1e-4) and hi == pytest.approx(0.7634, abs=1e-4)
    assert stats.wilson(0, 10)[0] == 0.0 and stats.wilson(0, 10)[1] == pytest.approx(0.2775, 1e-3)
    records = [
        {"world": "w", "method": m, "phi": 0.75, "model": "dim_rgbd.pt", "success": s,
         "failure": "none" if s else "stuck"}
        for m, s in [("oracle", True), ("oracle", True), ("oracle", False), ("oracle", True),
                     ("hip", True), ("hip", False), ("hip", False), ("hip", True)]
    ]  # fmt: skip
    summary = stats.summarise(records)["w"]
    assert summary["oracle"]["rate"] == 0.75
    assert summary["hip"]["normalised"] == pytest.approx(0.5 / 0.75)
    assert summary["hip"]["normaliser"] == "oracle"
    assert summary["hip"]["failures"] == {"stuck": 2}
    # where the strong oracle (slopes too) ran, it is the normaliser
    strong = [
        dict(r, oracle_max_slope=34.4, success=True) for r in records if r["method"] == "oracle"
    ]
    summary = stats.summarise(records + strong)["w"]
    assert stats.condition_name(strong[0]) == stats.STRONG_ORACLE
    assert summary["hip"]["normaliser"] == stats.STRONG_ORACLE
    assert summary["hip"]["normalised"] == pytest.approx(0.5)
    assert summary["oracle"]["normalised"] == pytest.approx(0.75)


def test_paired_comparison_counts_discordant_pairs_and_tests_them():
    # Exact sign test: 8 wins to 0 on 8 discordant pairs is p = 2 / 2**8.
    assert stats.sign_test(8, 0) == pytest.approx(2 / 256)
    assert stats.sign_test(3, 3) == 1.0 and stats.sign_test(0, 0) == 1.0
    rows = [
        ("hip", 1, True),
        ("hip", 2, True),
        ("hip", 3, False),
        ("hip", 4, True),
        ("learner", 1, True),
        ("learner", 2, False),
        ("learner", 3, True),
        ("learner", 5, True),
    ]  # seed 4 and 5: run by one condition only
    records = [{"world": "w", "layout": 100, "seed": seed, "method": m, "phi": 0.75,
                "model": "dim_rgbd.pt", "success": ok, "failure": "none" if ok else "stuck",
                "time": 10.0 + seed, "path_length": 9.0}
               for m, seed, ok in rows]  # fmt: skip
    c = stats.paired(records, "w", "hip", "learner")
    assert (c["pairs"], c["a_only"], c["b_only"]) == (3, 1, 1) and c["p"] == 1.0
    hip = stats.summarise(records)["w"]["hip"]  # time to goal: over its 3 successes
    assert hip["time"] == pytest.approx((11 + 12 + 14) / 3) and hip["path_length"] == 9.0


@pytest.mark.ros
def test_ros_mode_gives_the_in_process_outcomes():
    """sim.launch in lockstep and the in-process harness on the same episodes (development
    layout 50). The methods without a learner must end all six alike and to within 1 s (both
    clocks start at the first pose after the goal and agree to the 0.1 s tick). This held
    only once the planner node waited, on simulated time, for the odometry of its tick's
    frame (up to 1.5 control periods old): before, which frame's odometry it had when its
    timer fired was up to the scheduler, and Straight on seed 3 went either way (since:
    20 passes in 20 runs on a fresh clone beside a CPU hog, 2026-12-15). HIP's camera
    frames and cost grids reach the planner asynchronously under ROS, so its pairs are
    held to less: at least one of the two ends alike, and a ROS episode that reaches the
    goal as the in-process one did takes 0.5-2x its time. Measured in 6 runs beside other
    jobs (2026-12-15): in 5 both HIP pairs ended alike (ROS 25.7-27.6 s against 19.7 s on
    seed 0, 36.5-46.9 s against 34.6 s on seed 1); in 1 a pair differed in outcome."""
    from hip_eval.ros_episode import compare

    specs = [EpisodeSpec(SPARSE, 50, s, m) for s in (0, 1, 3) for m in ("straight", "oracle")]
    specs += [EpisodeSpec(SPARSE, 50, s, "hip") for s in (0, 1)]
    pairs = compare(specs)
    report = [
        (a["method"], a["seed"], a["outcome"], b["outcome"], a["time"], b["time"]) for a, b in pairs
    ]
    hip_alike = 0
    for a, b in pairs:
        assert b["outcome"] in ("succeeded", "failed"), b  # the ROS episode ended
        alike = (a["outcome"], a["failure"]) == (b["outcome"], b["failure"])
        if a["method"] != "hip":
            assert alike, report
            assert abs(a["time"] - b["time"]) < 1.0, report
            continue
        hip_alike += alike
        if alike and a["success"]:
            assert 0.5 * a["time"] <= b["time"] <= 2.0 * a["time"], report
    assert hip_alike >= 1, report
    print(report)


def test_a_campaign_refuses_to_start_without_its_models(tmp_path):
    specs = campaign.episodes([SPARSE], ["learner,model=no_such_model.pt"], 1)
    with pytest.raises(FileNotFoundError, match="no_such_model.pt"):
        campaign.run(specs, tmp_path / "r.jsonl", workers=1, progress=False)


@pytest.mark.ray
def test_a_campaign_runs_on_a_local_ray_instance(tmp_path):
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        specs = campaign.episodes([SPARSE], ["straight"], 2)
        out = tmp_path / "ray.jsonl"
        summary = campaign.run(specs, out, ray_address="local", progress=False)
        assert summary["episodes"] == 2
        records = sorted((json.loads(line) for line in out.read_text().splitlines()),
                         key=lambda r: r["seed"])  # fmt: skip
        # The same episodes as in this process.
        for record, spec in zip(records, specs, strict=True):
            assert _without_wall(record) == _without_wall(run_episode(spec))
    finally:
        ray.shutdown()


def test_the_report_tables_hold_every_method_and_the_paper_numbers(tmp_path):
    from hip_eval import figures, report

    # HIP as campaign v4 shipped it (adaptive phi from 0.75) succeeds once in two; with
    # phi fixed at 0.75 (its spec's adaptive_phi 0, or a record from before the field)
    # it fails where the adaptive one succeeded.
    records = [
        {"world": "in_distribution", "layout": 100, "seed": seed, "method": m, "phi": 0.75,
         "model": "dim_rgbd.pt", "success": s, "failure": "none" if s else "trapped",
         "adaptive_phi_used": m == "hip"}
        for m, s, seed in [("oracle", True, 0), ("hip", True, 0), ("hip", False, 1),
                           ("learner", False, 0)]
    ]  # fmt: skip
    records += [dict(records[1], adaptive_phi=False, success=False),
                dict(records[1], costmap_variant="paper", planner_variant="paper",
                     adaptive_phi_used=False)]  # fmt: skip
    for r, u, hits in zip(records[1:3], (0.5, 2.5), (1, 0), strict=True):
        r.update(unfamiliarity_mean=u / 2, unfamiliarity_max=u, mapped_collisions=hits)
    assert [stats.condition_name(r) for r in records[1:]] == [
        "hip,adaptive_phi=1", "hip,adaptive_phi=1", "learner", "hip",
        "hip,costmap_variant=paper,planner_variant=paper"]  # fmt: skip
    v4 = "hip,adaptive_phi=1"  # the condition these records call HIP
    text = report.tables(records, v4)
    assert "| HIP | 1/2 = 0.50" in text
    # By default HIP is what hip_planner.yaml ships: the ramp from its phi.
    ramp = figures.adaptive_phi_ramp()
    assert figures.SHIPPED_HIP == (
        f"hip,phi={ramp['phi']:g},adaptive_phi=1,phi_unfamiliar={ramp['phi_unfamiliar']:g}"
    )
    # A condition's ramp is read from its settings, not found as a substring.
    assert figures.is_adaptive(v4) and not figures.is_adaptive("hip,adaptive_phi=0")
    assert not figures.is_adaptive("hip,phi=0.25") and figures.is_adaptive(figures.SHIPPED_HIP)
    assert figures.ramp_top(v4) == 0.95 and figures.ramp_top(figures.SHIPPED_HIP) == 1.0
    shipped = [dict(r, phi=ramp["phi"], phi_unfamiliar=ramp["phi_unfamiliar"])
               if stats.condition_name(r) == v4 else r for r in records]  # fmt: skip
    assert "| HIP | 1/2 = 0.50" in report.tables(shipped)
    assert "| HIP | 1/2 = 0.50" not in report.tables(records)
    # campaign v6's HIP run again (no grass classifier) is a row only where it ran
    assert "without the grass classifier" not in report.tables(shipped)
    no_grass = dict(shipped[1], costmap_variant="no_grass", success=False)
    assert stats.condition_name(no_grass) == report.NO_GRASS
    assert ("| HIP without the grass classifier (campaign v6's) | 1 / 0 of 1, p = 1 |"
            in report.tables(shipped + [no_grass]))  # fmt: skip
    assert "success of Oracle (paper's) (in distribution)" in text
    strong = report.tables(records + [dict(records[0], oracle_max_slope=34.4, success=False)], v4)
    assert "| Oracle + slopes | 0/1 = 0.00" in strong and "no oracle (in distribution)" in strong
    assert "| in distribution | 2 | 0.75 | 1.50 | 0.50 | 0.50 |" in text
    assert "| adaptive φ (0.75, rising to 0.95 on unfamiliar scenes) | 1/2 = 0.50" in text
    assert "adaptive φ (0.25, rising" not in text  # a ramp with no records has no row
    # mapped collisions: measured where a costmap was built, said to be not measured elsewhere
    assert "| HIP | 1 of 2 (50%) |" in text and "| Learner | not measured |" in text
    assert "| 0.75 | 0/1 = 0.00" in text  # the sweep's fixed 0.75
    assert "| eq. 1 as the paper writes it (φ = 0.75) | 1/1 = 1.00" in text
    assert "### HIP (adaptive φ from 0.75 to 0.95) against each condition" in text
    assert "| HIP φ = 0.75 fixed | 1 / 0 of 1" in text
    assert "| RGB-D | 0/1 = 0.00" in text and "| 0.76 |" in text
    assert "| Learner (φ = 0) | 1 / 0 of 1, p = 1 |" in text  # HIP's pair against it
    assert "| 0.75 | 1 / 0 of 1, p = 1 (best) |" in text  # adaptive phi against fixed
    assert "| 0 | 1 / 0 of 1, p = 1 (best) |" in text  # ... and against the Learner
    # the families of tests the prose corrects (Holm); a family only of the tests run
    assert "| HIP against its two parts | HIP / Learner | in distribution | 1 / 0 | 1 | 1 |" in text
    assert "HIP / Costmap-only" not in text
    doc = tmp_path / "R.md"
    doc.write_text("intro\n<!-- tables -->\nold\n<!-- /tables -->\nprose\n")
    results = tmp_path / "r.jsonl"
    results.write_text("\n".join(json.dumps(r) for r in records))
    report.main([str(results), "--doc", str(doc), "--images", str(tmp_path), "--hip", v4])
    new = doc.read_text()
    assert new.startswith("intro\n") and new.endswith("prose\n") and "\nold\n" not in new
    assert (tmp_path / "results_success.png").exists()
    assert (tmp_path / "results_unfamiliarity.png").exists()
    # a second campaign's tables in the same document, between their own markers
    doc.write_text(new + "<!-- dense -->\n<!-- /dense -->\n")
    report.main([str(results), "--doc", str(doc), "--images", str(tmp_path),
                 "--marker", "dense", "--prefix", "dense", "--hip", v4])  # fmt: skip
    assert doc.read_text().count("| HIP | 1/2 = 0.50") == 2
    assert (tmp_path / "dense_phi.png").exists()
    # one world of a file holding two benchmarks; a world it lacks is an error naming it
    other = [dict(r, world="in_distribution_sparse", success=False) for r in records]
    results.write_text("\n".join(json.dumps(r) for r in records + other))
    report.main([str(results), "--doc", str(doc), "--images", str(tmp_path),
                 "--worlds", "in_distribution_sparse", "--hip", v4])  # fmt: skip
    only = doc.read_text().split("<!-- tables -->")[1].split("<!-- /tables -->")[0]
    assert "| HIP | 0/2 = 0.00" in only and "(sparse)" in only
    assert "in distribution (success" not in only
    with pytest.raises(SystemExit, match="no_such_world"):
        report.main([str(results), "--doc", str(doc), "--worlds", "no_such_world"])


def test_replaying_a_missing_results_file_is_an_error_naming_it(tmp_path, capsys):
    from hip_eval.__main__ import main

    with pytest.raises(SystemExit) as exit_info:
        main(["replay", str(tmp_path / "no_such.jsonl")])
    assert exit_info.value.code == 2
    assert "no_such.jsonl: no such results file" in capsys.readouterr().err


def test_a_learner_whose_scorer_refuses_gets_the_costmap_it_falls_back_on(monkeypatch):
    """A Learner episode builds no costmap until its scorer refuses; then it runs again
    with one, and ends as an episode that had the costmap all along."""
    import hashlib

    from hip_learner.inference import LoadedModel
    from hip_learner.scoring import ScoringError

    score = LoadedModel.score
    seen, refused = [], set()

    def refusing(self, rgb, *args, **kwargs):  # refuses the 4th frame scored, every time
        frame = hashlib.sha256(rgb.tobytes()).hexdigest()
        seen.append(frame)
        if len(seen) == 4:
            refused.add(frame)
        if frame in refused:
            raise ScoringError("a refusal for the test")
        return score(self, rgb, *args, **kwargs)

    monkeypatch.setattr(LoadedModel, "score", refusing)
    spec = EpisodeSpec(world=SPARSE, layout=100, seed=0, method="learner", time_limit=7.5)
    fallback = run_episode(spec)  # no costmap, the refusal, then again with the costmap
    # 8 scored replans from 0.2 s (the first ticks wait for the first camera frame)
    assert len(seen) == 4 + 8, len(seen)
    built = run_episode(spec, on_replan=lambda context: False)  # the costmap throughout
    assert _without_wall(fallback) == _without_wall(built)
    assert built["learner_missing_replans"] == 1  # the refusal


def test_a_recovery_replans_on_the_grid_every_update_would_have_given():
    # Grid updates no replan reads are skipped; a recovery attempt replans between the
    # replans due, and used to read an update older than the ROS stack's.
    # (phi and costmap stated: the episode with a recovery was found with the paper's phi*
    # and the costmap before the grass classifier)
    spec = EpisodeSpec(world="in_distribution", layout=51, seed=19, method="hip", phi=0.75,
                       costmap_variant="no_grass")  # fmt: skip
    fast = run_episode(spec)
    assert fast["recoveries"] >= 1
    built = run_episode(spec, on_replan=lambda context: False)  # every update made
    assert _without_wall(fast) == _without_wall(built)


def test_holm_adjusts_a_family_step_down_and_keeps_the_order():
    adjusted = stats.holm({"a": 0.01, "b": 0.04, "c": 0.03, "d": 0.005})
    assert adjusted == pytest.approx({"a": 0.03, "b": 0.06, "c": 0.06, "d": 0.02})
    assert stats.holm({"x": 0.6, "y": 0.7}) == {"x": 1.0, "y": 1.0}  # capped at 1
    assert stats.holm({}) == {}


def test_a_contact_is_mapped_when_the_touched_part_was_lethal_in_the_grid():
    import numpy as np

    import husky_sim
    from hip_costmap import LETHAL_COST
    from hip_eval.episode import touched_part_was_lethal, world_file

    info = husky_sim.Simulator(str(world_file("tiny")), 0).world_info()
    # A 10 x 4 m grid (0.1 m) from (0, -2) in an odom frame that is the map frame.
    raw = np.zeros((40, 100), np.uint8)
    centre = lambda i, j: (0.05 + 0.1 * i, -1.95 + 0.1 * j)  # noqa: E731
    part, bush = next((k, p) for k, p in enumerate(info.primitives)
                      if p.rigid and abs(p.base[0] - 4.0) < 0.1)  # fmt: skip
    for j in range(40):
        for i in range(100):
            x, y = centre(i, j)
            if np.hypot(x - bush.base[0], y - bush.base[1]) < bush.radius:
                raw[j, i] = LETHAL_COST
    grid = (raw, np.array([0.0, -2.0]), 0.1)
    assert touched_part_was_lethal(info, part, grid, (0.0, 0.0, 0.0))
    # The same lethal cells, 1 m aside in the odom frame: not where the bush is.
    assert not touched_part_was_lethal(info, part, grid, (0.0, 1.0, 0.0))
    assert not touched_part_was_lethal(info, part, (np.zeros_like(raw), grid[1], 0.1),
                                       (0.0, 0.0, 0.0))  # fmt: skip


def test_mapped_collisions_are_counted_per_condition_and_world():
    base = {"world": "w", "method": "hip", "success": False}
    records = [
        {**base, "mapped_collisions": 2, "contacts": 3, "stuck_on_mapped": True},
        {
            **base,
            "mapped_collisions": 0,
            "contacts": 1,
            "stuck_on_mapped": None,
            "failure": "trapped",
        },
        {**base, "mapped_collisions": 1, "contacts": 1, "failure": "trapped"},
        {**base, "method": "learner", "mapped_collisions": None},  # no costmap built
        {**base, "world": "other", "mapped_collisions": 5, "contacts": 5},
    ]
    assert stats.mapped_collisions(records, "w", "hip") == {
        "of": 3, "episodes": 2, "mapped": 3, "contacts": 5, "stuck_on_mapped": 1, "trapped": 2,
        "trapped_after_one": 1}  # fmt: skip
    assert stats.mapped_collisions(records, "w", "learner") is None


def test_a_rerun_campaign_takes_the_episodes_of_unchanged_conditions_from_an_earlier_one(
    tmp_path,
):
    specs = campaign.episodes(["tiny"], ["hip", "costmap"], 3)
    earlier = tmp_path / "v1.jsonl"
    old = [dict(asdict(s), success=True, outcome="succeeded", code_version="v1")
           for s in specs if s.method == "costmap"]  # fmt: skip
    old += [dict(old[0], seed=99)]  # not an episode of this campaign
    old[1]["outcome"] = "error"  # raised: to run again
    earlier.write_text("\n".join(json.dumps(r) for r in old))
    out = tmp_path / "v2.jsonl"
    assert campaign.carry_over(specs, out, [earlier]) == 2
    assert campaign.carry_over(specs, out, [earlier]) == 0  # already there
    left = [s for s in specs if campaign.key_of(asdict(s)) not in campaign.done_keys(out)]
    assert sorted((s.method, s.seed) for s in left) == [
        ("costmap", 1), ("hip", 0), ("hip", 1), ("hip", 2)]  # fmt: skip
    # Only the conditions named: the change left the costmap as it was, not HIP.
    both = [dict(asdict(s), success=True, outcome="succeeded", code_version="v1") for s in specs]
    earlier.write_text("\n".join(json.dumps(r) for r in both))
    out = tmp_path / "v3.jsonl"
    assert campaign.carry_over(specs, out, [earlier], conditions=["costmap"]) == 3
    assert {r["method"] for r in campaign.read_records(out)} == {"costmap"}
    assert campaign.carry_over(specs, out, [earlier], conditions=["hip,phi=0.5"]) == 0
