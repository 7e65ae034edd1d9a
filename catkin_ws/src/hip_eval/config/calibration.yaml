# Calibration of the dense benchmark worlds, on baselines only and on
# development layouts 50-59 only: Random, Straight and the global-map Oracle, never
# a learned or hybrid method, never an evaluation layout (>= 100). `make calibrate`
# runs it (resumable) into docs/results/calibration.jsonl; every record carries its
# world file's sha256 (`world_sha256`), so the runs of earlier world versions stay
# told apart. Targets (docs/SIMULATOR.md): Straight success <= 0.35 and Oracle
# success >= 0.65 in both worlds.
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: [random, straight, oracle]
