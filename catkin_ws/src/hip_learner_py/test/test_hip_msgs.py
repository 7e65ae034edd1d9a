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


def test_the_cores_name_tables_are_the_messages_codes():
    # The Python side names codes only through these tables (bound from the C++ enums).
    import husky_sim
    from hip_planner import FAILURE_CODES, STATE_CODES

    assert STATE_CODES == {n.lower(): getattr(EpisodeStatus, n)
                           for n in ("IDLE", "ACTIVE", "SUCCEEDED", "FAILED")}  # fmt: skip
    failures = (
        "NONE",
        "STUCK",
        "TRAPPED",
        "CAPSIZED",
        "CONTACT",
        "TIMEOUT",
        "UNREACHABLE",
        "NO_PROGRESS",
        "SIM_FAULT",
    )
    assert FAILURE_CODES == {n.lower(): getattr(EpisodeStatus, n) for n in failures}
    events = ("STUCK", "TRAPPED", "CAPSIZED", "CONTACT", "SIM_FAULT")
    assert husky_sim.EVENT_CODES == {n.lower(): getattr(CollisionEvent, n) for n in events}
    assert husky_sim.HEURISTIC_EVENTS == ("stuck", "trapped", "capsized")
