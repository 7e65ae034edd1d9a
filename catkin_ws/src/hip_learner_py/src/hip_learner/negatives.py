"""Counterfactual negatives: the library trajectories that would have touched a rigid part.

The paper's imitative model learns only from the futures the robot drove, and
collection keeps those collision-free. But sticky random driving is blind to the
scene: a kept future that misses an obstacle seldom missed it *because* of the
obstacle, so maximum likelihood alone barely ties what the camera sees to where
the robot may go (measured on the shipped model trained that way: collision AUC
0.52, a shuffled image 0.52; see docs/LEARNER.md).

Every example also says what *would* have happened: placed at the robot's pose,
each library trajectory either passes within RADIUS of a rigid part or it does
not. This term ranks, at each example, the trajectories that would have collided
below the future that happened and below the library trajectories that would not
have, by `margin` nats (a logistic pairwise loss, averaged over the pairs):

    L = NLL(future) + weight * mean softplus(log q(collides) - log q(reference) + margin)

q stays a normalised density over futures; the term moves its mass away from
futures the image shows to be blocked. The labels come from the simulator's
ground truth (husky_sim.clearance, the examples' true map poses). On a robot the
same labels would come from a map of the run built afterwards from its own
LiDAR; that path is not built here.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch

from hip_learner.dataset import chunk_files
from hip_learner.frames import to_world_frame


def world_of(folder: str | Path) -> str:
    """The world file a dataset folder was collected in (its dataset.json)."""
    manifest = Path(folder) / "dataset.json"
    if not manifest.exists():
        raise FileNotFoundError(f"{manifest}: no dataset manifest, so no world to label in")
    return json.loads(manifest.read_text())["config"]["world"]


def has_map_poses(folder: str | Path) -> bool:
    with np.load(chunk_files(folder)[0]) as data:
        return "map_pose" in data.files


class CounterfactualLabels:
    """(B, K) whether each of K library trajectories (robot frame) would pass within
    RADIUS of a rigid part, placed at each example's true map pose in its layout."""

    def __init__(self, world: str, library: np.ndarray):
        self.world = world
        self.library = np.asarray(library, dtype=np.float64)
        self._maps: dict[int, object] = {}

    def clearance(self, layout: int):
        if layout not in self._maps:
            import husky_sim
            from husky_sim.clearance import ClearanceMap

            self._maps[layout] = ClearanceMap(husky_sim.Simulator(self.world, int(layout)))
        return self._maps[layout]

    def __call__(self, layouts: np.ndarray, poses: np.ndarray) -> np.ndarray:
        from husky_sim.clearance import colliding

        return np.stack(
            [
                colliding(self.clearance(int(layout)), to_world_frame(self.library, tuple(pose)))
                for layout, pose in zip(layouts, poses, strict=True)
            ]
        )


def pick(
    hit: np.ndarray,
    per_group: int,
    rng: np.random.Generator,
    log_q: np.ndarray | None = None,
    hardest: int = 0,
):
    """Per example, `per_group` colliding and `per_group` free library indices (drawn
    with replacement where fewer exist) and whether the example has any of each.
    With `log_q` (B, K), the first `hardest` colliding picks are the colliding
    trajectories the model likes most (the ones a planner would choose), the rest
    random."""
    batch = hit.shape[0]
    colliding = np.zeros((batch, per_group), dtype=np.int64)
    free = np.zeros((batch, per_group), dtype=np.int64)
    for b in range(batch):
        for out, pool in ((colliding, np.flatnonzero(hit[b])), (free, np.flatnonzero(~hit[b]))):
            if len(pool):
                out[b] = rng.choice(pool, per_group, replace=len(pool) < per_group)
        pool = np.flatnonzero(hit[b])
        if log_q is not None and hardest and len(pool) > hardest:
            colliding[b, :hardest] = pool[np.argsort(-log_q[b, pool], kind="stable")[:hardest]]
    return colliding, free, hit.any(axis=1), (~hit).any(axis=1)


def ranking_loss(
    log_q_colliding: torch.Tensor,
    log_q_reference: torch.Tensor,
    reference_mask: torch.Tensor,
    example_mask: torch.Tensor,
    margin: float,
) -> torch.Tensor:
    """Mean softplus(log q(c) - log q(r) + margin) over each example's colliding c (B, C)
    and references r (B, R) where reference_mask (B, R) holds, over the examples of
    example_mask (B,); 0 when there are none."""
    pairs = torch.nn.functional.softplus(
        log_q_colliding[:, :, None] - log_q_reference[:, None, :] + margin
    )  # (B, C, R)
    weight = (reference_mask[:, None, :] & example_mask[:, None, None]).to(pairs.dtype)
    weight = weight.expand_as(pairs)
    total = weight.sum()
    return (pairs * weight).sum() / total if total > 0 else pairs.sum() * 0.0


class CounterfactualTerm:
    """The training term above for one dataset and library: `loss` takes the batch's
    contexts and its futures' log q, draws `per_group` colliding and free library
    trajectories per example and returns the ranking loss. The draws are seeded by
    (seed, step) so that a resumed run draws what an uninterrupted one would."""

    def __init__(self, folder: str | Path, library: np.ndarray, per_group: int, margin: float,
                 seed: int, hardest: int = 0):  # fmt: skip
        if not has_map_poses(folder):
            raise ValueError(
                f"{folder}: its chunks hold no map_pose (an older collector's): recollect "
                "(`make collect`) to train with counterfactual negatives"
            )
        self.labels = CounterfactualLabels(world_of(folder), library)
        self.library = torch.as_tensor(np.asarray(library), dtype=torch.float32)
        self.per_group = per_group
        self.margin = margin
        self.seed = seed
        if not 0 <= hardest <= per_group:
            raise ValueError(f"hardest negatives {hardest} must lie in [0, per_group={per_group}]")
        self.hardest = hardest

    def loss(self, model, context: torch.Tensor, log_q_future: torch.Tensor, batch: dict,
             step: int):  # fmt: skip
        hit = self.labels(batch["layout"].numpy(), batch["map_pose"].numpy())
        rng = np.random.default_rng([self.seed, step])
        batch_size, group = hit.shape[0], self.per_group
        log_q_all = None
        if self.hardest:
            # The whole library under the batch's contexts, without gradients: the
            # encoder ran once already, the flow is cheap per trajectory.
            with torch.no_grad():
                k = len(self.library)
                log_q_all = (
                    model.log_prob_given_context(
                        self.library.repeat(batch_size, 1, 1),
                        context.detach().repeat_interleave(k, dim=0),
                    )
                    .view(batch_size, k)
                    .numpy()
                )
        colliding, free, has_colliding, has_free = pick(hit, group, rng, log_q_all, self.hardest)
        index = torch.from_numpy(np.concatenate([colliding, free], axis=1))
        trajectories = self.library[index].flatten(0, 1)  # (B * 2G, H, 2)
        contexts = context[:, None].expand(-1, 2 * group, -1).flatten(0, 1)
        log_q = model.log_prob_given_context(trajectories, contexts).view(batch_size, 2 * group)
        reference = torch.cat([log_q_future[:, None], log_q[:, group:]], dim=1)
        reference_mask = torch.cat(
            [
                torch.ones(batch_size, 1, dtype=torch.bool),
                torch.from_numpy(has_free)[:, None].expand(-1, group),
            ],
            dim=1,
        )
        return ranking_loss(
            log_q[:, :group], reference, reference_mask, torch.from_numpy(has_colliding),
            self.margin,
        )  # fmt: skip
