# The evaluation campaign on the dense benchmark worlds and the appearance world: HIP as
# shipped (adaptive phi from hip_planner.yaml's phi, rising to its phi_unfamiliar) against
# its parts, Straight and both oracles, and the phi sweep. `make eval` runs it (resumable)
# into docs/results/campaign_v6.jsonl, taking the episodes of the conditions that the change
# since campaign v5 (the ramp rises to phi 1, where the learner has no say in the
# admissibility rule) leaves as they were from campaign_v5.jsonl (`--reuse`; `hip_eval
# replay` checks them). Run it once, with frozen code and models. campaign_v5.jsonl is its
# run with the ramp from 0.25 to 0.95 (HIP there is "hip,phi=0.25,adaptive_phi=1", the
# condition "hip,phi=0.25,phi_unfamiliar=0.95" below), campaign_v4.jsonl with the ramp from
# 0.75 ("hip,adaptive_phi=1", below "hip,phi=0.75,phi_unfamiliar=0.95"); campaign_v3.jsonl
# with the 1.19 x 1.00 m footprint (planner_variant=body05 replays it), campaign_v2.jsonl
# before the footprint's body discs and the grid update for recovery's replans. The first
# campaign (fixed phi; Random, BC, the Learner's modality ablation) is
# docs/results/campaign.jsonl, run by this file at its commit; campaign_sparse.yaml is the
# same on the sparse worlds.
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
    # campaign v5's HIP (the ramp from 0.25 to 0.95) and campaign v4's (from the paper's phi*)
    conditions: ["hip,phi=0.25,phi_unfamiliar=0.95", "hip,phi=0.75,phi_unfamiliar=0.95"]
  - worlds: [in_distribution, out_of_distribution]  # phi 0 = learner, 1 = costmap
    conditions: ["hip,phi=0.25,adaptive_phi=0", "hip,phi=0.5,adaptive_phi=0",
                 "hip,phi=0.75,adaptive_phi=0",  # the paper's phi*, fixed
                 "hip,phi=0.9,adaptive_phi=0",
                 # eq. 1 as the paper writes it (phi 0.75), with the sparse campaign's costmap
                 "hip,planner_variant=paper,costmap_variant=paper"]
  - worlds: [in_distribution_autumn]  # a change of appearance: adaptive against fixed phi
    conditions: ["hip,phi=0.25,adaptive_phi=0", "hip,phi=0.75,adaptive_phi=0"]
