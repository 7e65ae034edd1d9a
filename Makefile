# HIP: the two commands of the README, and the pieces they are made of.
# Every target sets up what it needs first (tools/setup.sh is idempotent).
.PHONY: setup build test test-unit test-ros test-ray test-asan lint format demo install clean bench-sim bench-costmap bench-learner bench-planner bench-eval bench-episode bench-ray bench-train bench-learner-quality fuzz soak costmap-sweep pictures rviz-screenshot eval calibrate world-stats collect train library export

setup:
	tools/setup.sh

build:
	tools/setup.sh

test:
	tools/test.sh

# The same runners split by what they start (tools/test.sh; markers in pyproject.toml):
# no master and no Ray / ROS nodes (rostests, pytest -m ros) / a local Ray instance.
test-unit:
	tools/test.sh unit

test-ros:
	tools/test.sh ros

test-ray:
	tools/test.sh ray

# The gtests under AddressSanitizer + UndefinedBehaviorSanitizer (own build space).
test-asan:
	tools/test_asan.sh

lint: setup
	tools/lint.sh

format: setup
	tools/lint.sh --fix

install: setup
	tools/build.sh install

demo: setup
	tools/demo.sh $(ARGS)

clean:
	rm -rf catkin_ws/build catkin_ws/devel catkin_ws/install catkin_ws/*.log

# husky_sim: sensors against pybullet, realtime factor -> bench/results/sim.json
bench-sim: setup
	tools/run.sh python bench/bench_sim.py

# hip_costmap: one update against OctoMap's plain insertion -> bench/results/costmap.json
bench-costmap: setup
	tools/run.sh python bench/bench_costmap.py

# The costmap's height-band dilemma on held-out layouts -> bench/results/costmap_band_sweep.json
costmap-sweep: setup
	tools/run.sh python bench/costmap_band_sweep.py

# Top-down map and camera frames of the shipped worlds, costmaps, and Straight's and the
# Oracle's paths on one development start/goal pair of each benchmark world -> docs/images/
W := catkin_ws/src/hip_bringup/worlds
# layout seed: the first calibration pair under 25 m where Straight fails and the Oracle succeeds
COMPARE_IN := 50 9
COMPARE_OUT := 50 6
pictures: setup
	tools/run.sh python -m husky_sim.pictures $(W)/in_distribution.yaml --layout-seed 0 --seed 1 --out docs/images
	tools/run.sh python -m husky_sim.pictures $(W)/out_of_distribution.yaml --layout-seed 0 --seed 2 --out docs/images
	tools/run.sh python -m husky_sim.pictures $(W)/in_distribution_sparse.yaml \
	  --layout-seed 0 --x 4.5 --y 3.0 --yaw 0.6 --out docs/images
	tools/run.sh python -m husky_sim.pictures $(W)/out_of_distribution_sparse.yaml \
	  --layout-seed 0 --x -3.0 --y -1.5 --yaw 0.5 --out docs/images
	for v in "" grass_lethal; do \
	  tools/run.sh python -m hip_costmap.picture $(W)/in_distribution_sparse.yaml \
	    --config catkin_ws/src/hip_bringup/config/hip_costmap.yaml \
	    $${v:+--variant catkin_ws/src/hip_bringup/config/hip_costmap_$$v.yaml} \
	    --seed 1 --seconds 20 --out docs/images/costmap_in_distribution$${v:+_$$v}.png; done
	tools/run.sh python -m hip_eval.figures --compare in_distribution $(COMPARE_IN)
	tools/run.sh python -m hip_eval.figures --compare out_of_distribution $(COMPARE_OUT)

# rviz showing the running stack, on a virtual screen (Xvfb) -> docs/images/rviz.png
rviz-screenshot: setup
	tools/run.sh python catkin_ws/src/hip_bringup/scripts/rviz_screenshot.py --out docs/images/rviz.png

# The learner (python -m hip_learner <command> --help). Data in data/ (never committed).
KIND ?= dim
MODALITY ?= rgbd
RUN ?= runs/$(KIND)_$(MODALITY)
# The shipped configuration (docs/LEARNER.md "Training"): a 0.35-wide MobileNetV2 on the
# image area-resized to 64 px, batches of 64, 10 epochs: about 3.5 h on 2 cores.
TRAIN_ARGS ?= --encoder-width 0.35 --encoder-input 64 --batch-size 64 --epochs 10
collect: setup
	tools/run.sh python -m hip_learner collect --out data/train --layouts 0 1 2 3 4 5 6 7 --chunks-per-layout 50
	tools/run.sh python -m hip_learner collect --out data/val --layouts 8 9 --chunks-per-layout 10

train: setup
	tools/run.sh python -m hip_learner train --train data/train --val data/val --out $(RUN) \
	  --kind $(KIND) --modality $(MODALITY) $(TRAIN_ARGS)

library: setup
	tools/run.sh python -m hip_learner library --data data/train --out models/trajectory_library.csv

export: setup
	tools/run.sh python -m hip_learner export --run $(RUN) --out models/$(KIND)_$(MODALITY).pt

# Scoring K=200 trajectories, batched vs one at a time -> bench/results/learner.json
bench-learner: setup
	tools/run.sh python bench/bench_learner.py

# Training steps per second: fp32, channels_last, bf16 autocast, narrower encoders
# -> bench/results/train.json (real batches when data/train exists)
bench-train: setup
	tools/run.sh python bench/bench_train.py $(ARGS)

# Does the imitative model see? image NLL gain, collision AUC, chosen vs random collision
# rate (the gates a model must pass to ship) -> bench/results/learner_quality.json
bench-learner-quality: setup
	tools/run.sh python bench/bench_learner_quality.py $(ARGS)

# hip_planner_node: one replanning step against its scoring-service call -> bench/results/planner.json
# Randomly malformed messages and service requests against the running stack (seeded)
# -> bench/results/fuzz.json (node_deaths, target 0)
fuzz: setup
	tools/run.sh python bench/bench_fuzz.py $(ARGS)

# The real-time stack for 30 minutes with seeded goals and resets: memory, costmap
# insert time, restarts, error lines -> bench/results/soak.json
soak: setup
	tools/run.sh python bench/bench_soak.py $(ARGS)

bench-planner: setup
	tools/run.sh /usr/bin/python3 bench/bench_planner.py

# Where a dense episode spends its time, stage by stage (cProfile of development
# episodes of HIP, Learner, Costmap-only, oracle) -> bench/results/episode_profile.json
bench-episode: setup
	tools/run.sh python bench/bench_episode.py

# A two-node Ray cluster on this machine (its own network namespace): episodes and data
# chunks against local runs, a node without the workspace refused -> bench/results/ray_cluster.json
bench-ray: setup
	tools/run.sh python bench/bench_ray.py

# The dense campaign's cost: a seeded sample of its records run by this code and by the
# baseline commit (a worktree under build/, built once) -> bench/results/eval.json
bench-eval: setup
	tools/run.sh python bench/bench_eval.py

# The evaluation campaign (resumable): HIP, its parts, Straight, both oracles, the phi
# sweep. EPISODES=20 for a shorter run, GROUPS=1 for the file's first group only (the
# main comparison; the rest resumes later); per-episode records in
# docs/results/campaign_v8.jsonl, the conditions the admissibility rule leaves as they
# were taken from campaign_v7.jsonl (earlier campaigns: docs/RESULTS.md).
EPISODES ?=
GROUPS ?=
WORKERS ?= $(shell nproc)
eval: setup
	tools/run.sh python -m hip_eval campaign catkin_ws/src/hip_eval/config/campaign.yaml \
	  --out docs/results/campaign_v8.jsonl --reuse docs/results/campaign_v7.jsonl \
	  --reuse-conditions learner costmap straight oracle "oracle,oracle_max_slope=34.4" \
	  "hip,planner_variant=paper,costmap_variant=paper" \
	  --workers $(WORKERS) $(if $(EPISODES),--episodes $(EPISODES)) \
	  $(if $(GROUPS),--groups $(GROUPS))

# The benchmark worlds' crossing statistics on development layouts 50-59 (their calibration)
# -> bench/results/world_stats.json
world-stats: setup
	tools/run.sh python -m hip_eval.world_stats --out bench/results/world_stats.json

# Baseline episodes (Random, Straight, Oracle) on development layouts 50-59 that the
# dense worlds were calibrated with (resumable) -> docs/results/calibration.jsonl
calibrate: setup
	tools/run.sh python -m hip_eval campaign catkin_ws/src/hip_eval/config/calibration.yaml \
	  --out docs/results/calibration.jsonl --workers $(WORKERS)
