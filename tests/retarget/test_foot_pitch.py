"""The foot's pitch as the turn about its own lateral axis from rest (solve.foot_pitch), and a level foot built on it
(solve._level_feet): a rig whose toe joint lies far below its ankle (CesiumMan's, 64 degrees down) is read and turned
as any other — the ankle->toe line's own angle folds where that line passes the vertical."""

import numpy as np

from motiongen.core import rotations as R
from motiongen.retarget.solve import _level_feet, _pitch, foot_pitch, source_foot_pitch

#: CesiumMan's rest ankle->toe vector turned to face +Z (3 cm ahead, 6.5 cm down: -64 degrees)
STEEP = np.array([0.0, -0.065, 0.031])


def test_a_steep_foot_reads_its_heel_raise():
    lateral = np.array([1.0, 0.0, 0.0])            # +X is the character's left: turning about it by -a lifts the heel
    for deg in (-60.0, -45.0, -10.0, 0.0, 15.0):
        turn = R.from_axis_angle(lateral, np.radians(-deg))
        assert abs(np.degrees(foot_pitch(turn, STEEP)) - deg) < 1e-9, deg
        # the ankle->toe line's elevation change reads the same only until the line passes the vertical (-26 deg)
        line = np.degrees(source_foot_pitch(R.apply(turn, STEEP), STEEP))
        assert (abs(line - deg) < 1e-9) == (deg > -26.0), (deg, line)
    # yaw and roll about the foot's length leave it unchanged
    yaw = R.from_axis_angle(np.array([0.0, 1.0, 0.0]), 1.0)
    roll = R.from_axis_angle(np.array([0.0, 0.0, 1.0]), 0.4)
    pitch = R.from_axis_angle(lateral, np.radians(30.0))
    assert abs(np.degrees(foot_pitch(R.multiply(yaw, R.multiply(pitch, roll)), STEEP)) + 30.0) < 1e-9


class _Rig:
    """Two joints, ankle and toe, rest frames the world's (all that _level_feet reads)."""

    def __init__(self):
        self._P = np.array([[0.0, 0.086, 0.0], STEEP + [0.0, 0.086, 0.0]])

    def rest_positions(self):
        return self._P

    def rest_world(self):
        M = np.tile(np.eye(4), (2, 1, 1))
        M[:, :3, 3] = self._P
        return M


def test_level_foot_on_a_steep_rig_keeps_facing_forward():
    """A source pitch of -45 degrees (heel up) on the steep foot: the foot turns 45 degrees about its lateral axis,
    still facing +Z (the level frame built on the ankle->toe line turned it round: that line then points back)."""
    T = 3
    Qw = np.broadcast_to(R.identity((2,)), (T, 2, 4)).copy()
    pitch = {"Left": np.radians([-45.0, -10.0, 20.0]), "Right": np.zeros(T)}
    _level_feet(_Rig(), {"LeftFoot": 0, "LeftToeBase": 1, "RightFoot": 0}, Qw, np.array([[1.0, 0.0]] * T), pitch,
                bounds=np.array([0, T]))
    lateral = np.array([1.0, 0.0, 0.0])
    for t, deg in enumerate((-45.0, -10.0, 20.0)):
        want = R.from_axis_angle(lateral, np.radians(-deg))
        assert np.degrees(2 * np.arccos(min(1.0, abs(float(np.sum(Qw[t, 0] * want)))))) < 1e-6, (deg, Qw[t, 0])
        assert abs(np.degrees(foot_pitch(Qw[t, 0], STEEP)) - deg) < 1e-6
        assert R.apply(Qw[t, 0], np.array([0.0, 0.0, 1.0]))[2] > 0.5          # faces forward
    # ... where the line's own angle, from -64.5 to -109.5 degrees, reads -70.5: 6 degrees from rest, not 45
    rest = np.degrees(_pitch(STEEP))
    assert abs(np.degrees(_pitch(R.apply(Qw[0, 0], STEEP))) - (-180.0 - (rest - 45.0))) < 1e-6
