"""The generated hip_msgs Python classes serialise and deserialise losslessly."""

import io

import numpy as np

from hip_msgs.msg import CollisionEvent, EpisodeStatus
from hip_msgs.srv import ScoreTrajectoriesRequest, ScoreTrajectoriesResponse


def roundtrip(message):
    buffer = io.BytesIO()
    message.serialize(buffer)
    copy = type(message)()
    copy.deserialize(buffer.getvalue())
    return copy


def test_score_request_roundtrip():
    positions = np.random.default_rng(0).normal(size=200 * 10 * 2).astype(np.float32)
    request = ScoreTrajectoriesRequest(
        num_trajectories=200, horizon=10, positions=positions.tolist()
    )
    request.header.frame_id = "base_link"
    copy = roundtrip(request)
    assert copy.num_trajectories == 200 and copy.horizon == 10
    assert copy.header.frame_id == "base_link"
    np.testing.assert_array_equal(np.asarray(copy.positions, dtype=np.float32), positions)


def test_score_response_roundtrip():
    response = ScoreTrajectoriesResponse(
        success=True, log_likelihoods=[1.5, -2.0], eta=64.0, model_id="dim_rgbd.pt@abc rgbd"
    )
    copy = roundtrip(response)
    assert copy.success and copy.model_id == "dim_rgbd.pt@abc rgbd"
    assert list(copy.log_likelihoods) == [1.5, -2.0]


def test_status_codes_agree_between_messages():
    for name in ("STUCK", "TRAPPED", "CAPSIZED", "CONTACT"):
        assert getattr(CollisionEvent, name) == getattr(EpisodeStatus, name)
    status = roundtrip(EpisodeStatus(state=EpisodeStatus.FAILED, failure=EpisodeStatus.TIMEOUT))
    assert status.state == EpisodeStatus.FAILED and status.failure == EpisodeStatus.TIMEOUT
