# The evaluation campaign on the dense benchmark worlds and the appearance world: HIP as
# shipped (adaptive phi from hip_planner.yaml's phi, rising to its phi_unfamiliar; the
# costmap's grass classifier at its 95 % threshold) against its parts, Straight and both
# oracles, and the phi sweep. `make eval` runs it (resumable) into
# docs/results/campaign_v7.jsonl. The change since campaign v6 is the costmap's grass
# classifier (hip_costmap.yaml), which only HIP and Costmap-only read, so the episodes of
# the conditions that never build the costmap (the Learner, whose scorer never refused in
# campaign v6; Straight; both oracles) and of the paper's form (its costmap has no
# classifier) are taken from campaign_v6.jsonl (`--reuse`, `--reuse-conditions`; `hip_eval
# replay` checks them). Run it once, with frozen code and models. campaign_v6.jsonl is
# the run of this file at 2a3ec43 (no classifier: costmap_variant=no_grass replays its HIP
# and Costmap-only), with campaign v5's and v4's ramps as rows; campaign_v5.jsonl to
# campaign_v2.jsonl and the first campaign (docs/results/campaign.jsonl) are older
# configurations, each run by this file at its commit; campaign_sparse.yaml is the same on
# the sparse worlds.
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
  - worlds: [in_distribution, out_of_distribution, in_distribution_autumn]
    # campaign v6's HIP: the costmap without the grass classifier
    conditions: ["hip,costmap_variant=no_grass"]
  - worlds: [in_distribution, out_of_distribution]  # phi 0 = learner, 1 = costmap
    conditions: ["hip,phi=0.25,adaptive_phi=0", "hip,phi=0.5,adaptive_phi=0",
                 "hip,phi=0.75,adaptive_phi=0",  # the paper's phi*, fixed
                 "hip,phi=0.9,adaptive_phi=0",
                 # eq. 1 as the paper writes it (phi 0.75), with the sparse campaign's costmap
                 "hip,planner_variant=paper,costmap_variant=paper"]
  - worlds: [in_distribution_autumn]  # a change of appearance: adaptive against fixed phi
    conditions: ["hip,phi=0.25,adaptive_phi=0", "hip,phi=0.75,adaptive_phi=0"]
