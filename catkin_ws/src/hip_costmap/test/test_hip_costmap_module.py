"""hip_costmap's Python module: the same core, parameters by name, finite costs."""

from pathlib import Path

import numpy as np
import pytest

import hip_costmap
from hip_costmap.picture import load_params

CONFIG = Path(__file__).resolve().parents[2] / "hip_bringup" / "config"


def test_shipped_configs_load_and_the_extremes_differ_only_in_the_band():
    base = load_params(CONFIG / "hip_costmap.yaml")
    assert set(base) <= set(hip_costmap.param_names())
    lethal = load_params(CONFIG / "hip_costmap.yaml", CONFIG / "hip_costmap_grass_lethal.yaml")
    passable = load_params(CONFIG / "hip_costmap.yaml", CONFIG / "hip_costmap_grass_passable.yaml")
    assert lethal["band_min"] < 0.55 < 0.95 < passable["band_min"]  # grass is 0.55-0.95 m
    assert {k for k in base if base[k] != lethal[k]} <= {"band_min"}
    hip_costmap.TraversabilityMap(lethal)  # valid


def test_unknown_parameter_is_named():
    with pytest.raises(ValueError, match="unknown parameter 'band_mni'"):
        hip_costmap.TraversabilityMap({"band_mni": 0.3})


def test_layers_read_before_the_first_update_are_defined():
    # Empty until update_grid: unknown and nothing found, not whatever the memory held.
    costmap = hip_costmap.TraversabilityMap({"size": 20.0})
    n = costmap.cells
    assert costmap.raw().shape == (n, n) and (costmap.raw() == 255).all()
    for layer in (costmap.obstacles(), costmap.passable(), costmap.cost()):
        assert layer.shape == (n, n) and not layer.any()


def test_wall_is_lethal_and_costs_are_bounded():
    costmap = hip_costmap.TraversabilityMap({"size": 20.0, "band_min": 0.25})
    ground = [
        (x, y, 0.0)
        for x in np.arange(-5, 5, 0.1)
        for y in np.arange(-5, 5, 0.1)
        if np.hypot(x, y) > 1.0
    ]
    wall = [(3.05, y, z) for y in np.arange(-1, 1, 0.05) for z in np.arange(0.05, 1.0, 0.05)]
    pose = np.eye(4)
    pose[2, 3] = 0.165
    stats = costmap.insert_scan(np.array(ground + wall, dtype=np.float32), [0, 0, 0.75], pose)
    assert stats.hits == len(ground) + len(wall)
    costmap.update_grid()
    at = costmap.costs(np.array([[[3.05, 0.0], [0.0, 2.5]]]))
    assert at.shape == (1, 2)
    assert at[0, 0] == pytest.approx(costmap.cost().max(), rel=1e-6)  # the wall: lethal
    assert at[0, 0] > 100 * at[0, 1]
    cost = costmap.cost()
    assert np.isfinite(cost).all() and cost.max() <= 6.4
    assert (costmap.raw() == 254).sum() == costmap.obstacles().sum()


def test_a_written_grass_model_reads_back_to_scikit_learns_probabilities(tmp_path):
    from hip_costmap.grass_model import GrassModelConfig, fit, threshold_keeping, write

    rng = np.random.default_rng(0)
    x = rng.normal(size=(3000, len(hip_costmap.CELL_FEATURES))).astype(np.float32)
    # Rigid where the blob is large and the pass-through share low: a nonlinear rule.
    area, passed = (hip_costmap.CELL_FEATURES.index(n) for n in ("blob_area", "pass_share_5"))
    y = ((x[:, area] > 0.2) & (x[:, passed] < 0.5)).astype(int)
    model = fit(x, y, GrassModelConfig(max_iter=30))
    p = model.predict_proba(x.astype(np.float64))[:, 1]
    threshold = threshold_keeping(p, y, 0.99)
    assert (p[y == 1] >= threshold).mean() >= 0.99
    write(model, tmp_path / "grass.txt", threshold, 8.0)
    classifier = hip_costmap.GrassClassifier(str(tmp_path / "grass.txt"))
    np.testing.assert_allclose(classifier.rigid_probability(x), p, atol=1e-9)
    assert classifier.threshold == threshold and classifier.range == 8.0
    assert ((p < threshold) == (y == 0)).mean() > 0.9  # it learned the rule


def test_a_grass_model_with_other_features_is_refused_by_name(tmp_path):
    path = tmp_path / "grass.txt"
    path.write_text("hip_grass_classifier 1\nfeatures range top\n")
    with pytest.raises(RuntimeError, match="grass classifier .*grass.txt: feature .range. where"):
        hip_costmap.GrassClassifier(str(path))
