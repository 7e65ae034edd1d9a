# The evaluation campaign on the dense benchmark worlds and the appearance world: HIP as
# shipped (adaptive phi from hip_planner.yaml's phi, rising to its phi_unfamiliar; the
# costmap's grass classifier at its 95 % threshold; the admissibility rule at q = 1)
# against its parts, Straight and both oracles, and the phi sweep. `make eval` runs it
# (resumable) into docs/results/campaign_v8.jsonl. The change since campaign v7 is the
# admissibility rule's quantile (hip_planner.yaml: 1, 0.5 before), which acts only where
# HIP's learner has a say, so the episodes of every condition that is not HIP with phi
# below 1 (the Learner, Costmap-only, Straight, both oracles, and the paper's form, whose
# rule is off) are taken from campaign_v7.jsonl (`--reuse`, `--reuse-conditions`;
# `hip_eval replay` checks them). Run it once, with frozen code and models.
# campaign_v7.jsonl is the run of this file at 49e34c8 (the rule at q = 0.5:
# planner_variant=quantile05 replays its HIP; campaign v6's HIP as a row,
# costmap_variant=no_grass); campaign_v6.jsonl to campaign_v2.jsonl and the first
# campaign (docs/results/campaign.jsonl) are older configurations, each run by this file
# at its commit; campaign_sparse.yaml is the same on the sparse worlds.
# Episode k of a world: seed first_seed + k, layout first_layout + k // per_layout
# (apart from training layouts 0-9 and development layouts 50-59), the same for
# every condition. A condition without phi takes hip_planner.yaml's (and its variant's).
episodes: 300
first_seed: 0
first_layout: 100
per_layout: 10
groups:
  # 1: the hybrid against its parts (make eval GROUPS=1 runs it first)
  - worlds: [in_distribution, out_of_distribution, in_distribution_autumn]
    conditions: [hip, learner, costmap]
  - worlds: [in_distribution, out_of_distribution, in_distribution_autumn]
    # the paper's oracle (global map), and ours (the slopes it would capsize on too)
    conditions: [straight, oracle, "oracle,oracle_max_slope=34.4"]
  - worlds: [in_distribution, out_of_distribution]  # phi 0 = learner, 1 = costmap
    conditions: ["hip,phi=0.25,adaptive_phi=0", "hip,phi=0.5,adaptive_phi=0",
                 "hip,phi=0.75,adaptive_phi=0",  # the paper's phi*, fixed
                 "hip,phi=0.9,adaptive_phi=0",
                 # eq. 1 as the paper writes it (phi 0.75), with the sparse campaign's costmap
                 "hip,planner_variant=paper,costmap_variant=paper"]
  - worlds: [in_distribution_autumn]  # a change of appearance: adaptive against fixed phi
    conditions: ["hip,phi=0.25,adaptive_phi=0", "hip,phi=0.75,adaptive_phi=0"]
