"""dqanim's math from Python: ScLerp, Slerp, DualQuaternion, the helix and keyframe tracks,
checked against the formulas of the thesis and against `dqanim poses` of the same motion."""

import json
import math
import pickle

import numpy as np
import pytest

import dqanim

RNG = np.random.default_rng(7)


def random_poses(n):
    """n random unit dual quaternions (rotation from a normalized Gaussian, translation in ±3)."""
    q = RNG.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    t = RNG.uniform(-3, 3, size=(n, 3))
    return np.array([np.asarray(dqanim.DualQuaternion.from_rotation_translation(r, x))
                     for r, x in zip(q, t)])


def matrix_of(pose):
    return dqanim.DualQuaternion(pose).matrix()


# ---------------------------------------------------------------- sclerp


def test_sclerp_ends_are_the_keys_and_the_midpoint_is_half_the_screw():
    a, b = random_poses(2)
    got = dqanim.sclerp(a, b, [0.0, 1.0, 0.5])
    np.testing.assert_allclose(got[0], a, atol=1e-14)
    np.testing.assert_allclose(got[1], b, atol=1e-14)
    # Half the screw twice is the whole relative motion: (A* M)² = A* B.
    A, B, M = (dqanim.DualQuaternion(x) for x in (a, b, got[2]))
    half = A.conjugated() * M
    np.testing.assert_allclose(np.asarray(half * half), np.asarray(A.conjugated() * B), atol=1e-12)


def test_sclerp_of_two_translations_is_the_straight_line():
    a = np.asarray(dqanim.DualQuaternion.from_translation([1, 2, 3]))
    b = np.asarray(dqanim.DualQuaternion.from_translation([-3, 0, 5]))
    t = np.linspace(-0.5, 1.5, 9)
    for pose, ti in zip(dqanim.sclerp(a, b, t), t):
        expected = (1 - ti) * np.array([1, 2, 3]) + ti * np.array([-3, 0, 5])
        np.testing.assert_allclose(dqanim.DualQuaternion(pose).translation, expected, atol=1e-14)


def test_sclerp_of_nearly_equal_poses_keeps_full_accuracy():
    a = random_poses(1)[0]
    tiny = np.asarray(dqanim.DualQuaternion.from_rotation_translation(
        [math.cos(1e-9), math.sin(1e-9), 0, 0], [1e-9, 0, 0]))
    b = np.asarray(dqanim.DualQuaternion(a) * dqanim.DualQuaternion(tiny))
    mid = dqanim.DualQuaternion(dqanim.sclerp(a, b, 0.5))
    expected = dqanim.DualQuaternion(a) * dqanim.DualQuaternion(tiny) ** 0.5
    np.testing.assert_allclose(np.asarray(mid), np.asarray(expected), atol=1e-15)
    assert mid.is_unit(1e-15)


def test_sclerp_shortest_path_takes_the_negated_key():
    a = np.asarray(dqanim.DualQuaternion.identity())
    turn = np.asarray(dqanim.DualQuaternion.from_rotation_translation(
        [math.cos(2.5), 0, 0, math.sin(2.5)], [0, 0, 0]))  # primal w < 0: the long way round
    long_way = dqanim.sclerp(a, turn, 0.5)
    short_way = dqanim.sclerp(a, turn, 0.5, shortest_path=True)
    np.testing.assert_allclose(short_way, dqanim.sclerp(a, -turn, 0.5), atol=0)
    assert not np.allclose(long_way, short_way)


def test_sclerp_broadcasts_and_a_batch_equals_one_call_per_row():
    a, b = random_poses(200), random_poses(200)
    t = RNG.uniform(-1, 2, size=200)
    batch = dqanim.sclerp(a, b, t)
    assert batch.shape == (200, 8) and batch.dtype == np.float64
    rows = np.array([dqanim.sclerp(a[i], b[i], float(t[i])) for i in range(200)])
    np.testing.assert_array_equal(batch, rows)
    # one curve at many times, and one time for many pairs
    np.testing.assert_array_equal(dqanim.sclerp(a[0], b[0], t)[5], dqanim.sclerp(a[0], b[0], t[5]))
    np.testing.assert_array_equal(dqanim.sclerp(a, b, 0.25)[3], dqanim.sclerp(a[3], b[3], 0.25))


def test_large_batches_split_over_threads_give_the_same_bytes():
    n = 40000  # above the two-thread split
    a, b = random_poses(2)
    A = np.repeat(a[None], n, axis=0)
    t = np.linspace(0, 1, n)
    whole = dqanim.sclerp(A, b, t)
    pieces = np.concatenate([dqanim.sclerp(A[:100], b, t[:100]), dqanim.sclerp(A[100:], b, t[100:])])
    np.testing.assert_array_equal(whole, pieces)
    np.testing.assert_allclose(dqanim.sclerp(a, b, t), whole, atol=1e-14)


def test_sclerp_against_a_two_key_track_of_dqanim_poses(cli_json, tmp_path):
    a, b = random_poses(2)
    scene = {"output": {"frames": 11}, "time": {"start": 0, "end": 1},
             "bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes", "interpolation": "sclerp",
                        "shortest_path": False,
                        "keys": [{"time": 0, "dual_quaternion": a.tolist()},
                                 {"time": 1, "dual_quaternion": b.tolist()}]}}]}
    (tmp_path / "s.json").write_text(json.dumps(scene))
    frames = cli_json("poses", tmp_path / "s.json")["frames"]
    cli = np.array([f["bodies"][0]["dual_quaternion"] for f in frames])
    np.testing.assert_allclose(dqanim.sclerp(a, b, np.linspace(0, 1, 11)), cli, atol=1e-14)


@pytest.mark.parametrize("bad, message", [
    (np.zeros(7), "a: expected shape (8,) or (N, 8), got (7,)"),
    (np.zeros((3, 7)), "a: expected shape (8,) or (N, 8), got (3, 7)"),
    (np.zeros((2, 2, 8)), "a: expected shape (8,) or (N, 8), got (2, 2, 8)"),
    ("abc", "a: expected numbers"),
    (np.ones(8), "a: not a unit dual quaternion"),
    ([1, 0, 0, 0, 0, 0, 0, float("nan")], "a: a number that is not finite"),
])
def test_sclerp_refuses_bad_input_with_a_value_error_naming_it(bad, message):
    with pytest.raises(dqanim.Error) as raised:
        dqanim.sclerp(bad, np.asarray(dqanim.DualQuaternion()), 0.5)
    assert message in str(raised.value)
    assert isinstance(raised.value, ValueError)


def test_sclerp_names_the_row_and_the_lengths():
    a = random_poses(3)
    a[1, 0] = 2
    with pytest.raises(dqanim.Error, match=r"a\[1\]: not a unit dual quaternion"):
        dqanim.sclerp(a, random_poses(3), 0.5)
    with pytest.raises(dqanim.Error, match="a has 3 rows but b has 2"):
        dqanim.sclerp(random_poses(3), random_poses(2), 0.5)
    with pytest.raises(dqanim.Error, match="t: expected a number or shape"):
        dqanim.sclerp(random_poses(3), random_poses(3), np.zeros((3, 1)))


def test_normalize_gives_unit_poses_that_satisfy_the_study_condition():
    x = RNG.normal(size=(50, 8))
    unit = dqanim.normalize(x)
    for row in unit:
        assert dqanim.DualQuaternion(row).is_unit(1e-14)
    with pytest.raises(dqanim.Error, match=r"poses\[0\]: the primal part is zero"):
        dqanim.normalize(np.zeros((2, 8)))


# ---------------------------------------------------------------- slerp


def test_slerp_is_the_primal_part_of_sclerp_for_rotations():
    a, b = random_poses(2)
    ra, rb = a[:4], b[:4]
    t = np.linspace(0, 1, 7)
    rot_a = np.concatenate([ra, np.zeros(4)])
    rot_b = np.concatenate([rb, np.zeros(4)])
    np.testing.assert_allclose(dqanim.slerp(ra, rb, t), dqanim.sclerp(rot_a, rot_b, t)[:, :4],
                               atol=1e-14)


def test_slerp_between_antipodal_quaternions_stays_unit():
    q = np.array([0.5, 0.5, 0.5, 0.5])
    out = dqanim.slerp(q, -q, np.linspace(0, 1, 5))
    np.testing.assert_allclose(np.linalg.norm(out, axis=1), 1, atol=1e-15)
    with pytest.raises(dqanim.Error, match="qa: expected shape"):
        dqanim.slerp(np.zeros(3), q, 0.5)


# ---------------------------------------------------------------- DualQuaternion


def test_matrix_round_trip_and_the_product_is_the_matrix_product():
    a, b = (dqanim.DualQuaternion(p) for p in random_poses(2))
    np.testing.assert_allclose((a * b).matrix(), a.matrix() @ b.matrix(), atol=1e-13)
    back = dqanim.DualQuaternion.from_matrix(a.matrix())
    assert back.is_same_pose(a, 1e-13)
    half_turn = np.diag([1.0, -1.0, -1.0, 1.0])  # a half-turn about x: w = 0
    assert dqanim.DualQuaternion.from_matrix(half_turn).is_unit(1e-15)


def test_point_map_is_q_times_1_plus_eps_v_times_the_full_conjugate():
    q = dqanim.DualQuaternion(random_poses(1)[0])
    v = np.array([0.3, -1.2, 2.0])
    point = dqanim.DualQuaternion([1, 0, 0, 0, 0, *v])
    image = q * point * q.fully_conjugated()
    np.testing.assert_allclose(np.asarray(image)[5:], q.transform(v), atol=1e-13)
    np.testing.assert_allclose(q.transform(np.stack([v, v])), np.stack([q.transform(v)] * 2))
    np.testing.assert_allclose(q.transform(v), q.matrix()[:3, :3] @ v + q.matrix()[:3, 3], atol=1e-13)


def test_conjugates_inverse_and_log_exp():
    q = dqanim.DualQuaternion(random_poses(1)[0])
    c, f = np.asarray(q.conjugated()), np.asarray(q.fully_conjugated())
    x = np.asarray(q)
    np.testing.assert_array_equal(c, [x[0], -x[1], -x[2], -x[3], x[4], -x[5], -x[6], -x[7]])
    np.testing.assert_array_equal(f, [x[0], -x[1], -x[2], -x[3], -x[4], x[5], x[6], x[7]])
    np.testing.assert_allclose(np.asarray(q * q.inverted()), [1, 0, 0, 0, 0, 0, 0, 0], atol=1e-14)
    np.testing.assert_allclose(np.asarray(dqanim.DualQuaternion.exp(q.log())), x, atol=1e-13)
    screw = q.screw()
    assert 0 <= screw["angle"] <= 2 * math.pi
    np.testing.assert_allclose(np.linalg.norm(screw["direction"]), 1)


def test_from_rotation_translation_takes_a_matrix_or_a_quaternion():
    r = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])  # a quarter turn about z
    a = dqanim.DualQuaternion.from_rotation_translation(r, [1, 2, 3])
    b = dqanim.DualQuaternion.from_rotation_translation([math.sqrt(0.5), 0, 0, math.sqrt(0.5)],
                                                        [1, 2, 3])
    assert a.is_same_pose(b, 1e-15)
    np.testing.assert_allclose(a.translation, [1, 2, 3], atol=1e-15)
    with pytest.raises(dqanim.Error, match="rotation: not a rotation matrix"):
        dqanim.DualQuaternion.from_rotation_translation(2 * r, [0, 0, 0])
    with pytest.raises(dqanim.Error, match="matrix: the last row"):
        dqanim.DualQuaternion.from_matrix(np.ones((4, 4)) * 0 + np.eye(4) + np.eye(4, k=-3))


def test_degenerate_values_raise_instead_of_aborting():
    zero = dqanim.DualQuaternion([0] * 8)
    for call in (zero.inverted, zero.normalized, zero.log, zero.matrix):
        with pytest.raises(dqanim.Error):
            call()
    with pytest.raises(dqanim.Error, match="coefficients: expected shape"):
        dqanim.DualQuaternion(np.zeros((2, 8)))


def test_pickle_array_and_repr():
    q = dqanim.DualQuaternion(random_poses(1)[0])
    assert pickle.loads(pickle.dumps(q)) == q
    assert np.asarray(q, dtype=np.float32).dtype == np.float32
    assert eval(repr(q), {"DualQuaternion": dqanim.DualQuaternion}) == q


# ---------------------------------------------------------------- motions


def test_helix_is_example_2_7():
    alpha, beta, T = 2.0, 0.5, 2 * math.pi
    helix = dqanim.helix(alpha, beta, T)
    t = np.linspace(0, 6, 13)
    poses = helix.poses(t)
    for pose, ti in zip(poses, t):
        q = dqanim.DualQuaternion(pose)
        gamma = [alpha * math.cos(ti) - alpha, alpha * math.sin(ti), beta * ti]
        np.testing.assert_allclose(q.translation, gamma, atol=1e-13)
        turn = 2 * math.pi * ti / T
        np.testing.assert_allclose(q.rotation, [math.cos(turn / 2), 0, 0, math.sin(turn / 2)],
                                   atol=1e-14)
    d = helix.derivatives(t)
    np.testing.assert_allclose(d["body_twist"][:, 2], 2 * math.pi / T, atol=1e-14)
    with pytest.raises(dqanim.Error, match="the period T is zero"):
        dqanim.helix(1, 1, 0)


def test_helix_against_the_helix_scene_of_dqanim_poses(cli_json, source_dir):
    frames = cli_json("poses", "scenes/helix_cube.json", "--frames", "0:9")["frames"]
    cli = np.array([f["bodies"][0]["dual_quaternion"] for f in frames])
    times = np.array([f["time"] for f in frames])
    np.testing.assert_allclose(dqanim.helix(2, 0.5, 6.283185307179586).poses(times), cli,
                               atol=1e-14)


@pytest.mark.parametrize("interpolation", ["sclerp", "slerp", "nlerp", "spline", "bspline"])
def test_keyframe_track_is_the_scene_motion_of_dqanim_poses(interpolation, cli_json, tmp_path):
    keys = random_poses(5)
    times = np.array([0.0, 0.7, 1.5, 2.0, 3.1])
    scene = {"output": {"frames": 25}, "time": {"start": -0.5, "end": 3.5},
             "bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes",
                         "interpolation": interpolation,
                         "keys": [{"time": t, "dual_quaternion": k.tolist()}
                                  for t, k in zip(times, keys)]}}]}
    (tmp_path / "s.json").write_text(json.dumps(scene))
    out = cli_json("poses", tmp_path / "s.json", "--derivatives")["frames"]
    track = dqanim.KeyframeTrack(times, keys, interpolation=interpolation)
    frame_times = np.array([f["time"] for f in out])
    np.testing.assert_allclose(track.poses(frame_times),
                               [f["bodies"][0]["dual_quaternion"] for f in out], atol=1e-13)
    d = track.derivatives(frame_times)
    np.testing.assert_allclose(d["body_twist"], [f["bodies"][0]["body_twist"] for f in out],
                               atol=1e-10)
    assert track.poses(1.0).shape == (8,)


def test_keyframe_track_refuses_keys_out_of_order_and_unknown_names():
    keys = random_poses(3)
    with pytest.raises(dqanim.Error, match="key 2: time 1 is not later"):
        dqanim.KeyframeTrack([0, 1, 1], keys)
    with pytest.raises(dqanim.Error, match='interpolation: unknown value "cubic"'):
        dqanim.KeyframeTrack([0, 1, 2], keys, interpolation="cubic")
    with pytest.raises(dqanim.Error, match="times has 2 entries but poses has 3 rows"):
        dqanim.KeyframeTrack([0, 1], keys)
    with pytest.raises(dqanim.Error, match="t: NaN is no time"):
        dqanim.KeyframeTrack([0, 1, 2], keys).poses(float("nan"))


def test_batched_math_releases_the_gil(ticks_during):
    """A Python thread keeps running while a large batch is evaluated."""
    a, b = random_poses(2)
    t = np.linspace(0, 1, 2_000_000)
    assert ticks_during(lambda: dqanim.sclerp(a, b, t)) > 100
