"""record/render.py's cropped robot drawing: TinyRenderer drawing only the rectangle around the
robot gives the pixels drawing the whole frame gives, for poses all over the frame."""
import math

import numpy as np
import pytest

from my_gurdy_description.record import render
from my_gurdy_description.sim_math import quaternion_from_rpy
from my_gurdy_description.tools.demo import DEFAULT_URDF

SIZE = (320, 240)


@pytest.fixture(scope='module')
def replay():
    r = render.Replay(DEFAULT_URDF, ground=False)
    yield r
    r.close()


POSES = [((0.0, 0.0, 0.08), (0.0, 0.0, 0.0), -1.55, 0.0),      # standing, centred
         ((0.12, -0.05, 0.10), (0.3, -0.2, 1.0), -0.6, -2.3),  # off centre, tilted, knees bent
         ((-0.25, 0.2, 0.06), (math.pi, 0.0, 2.0), 0.2, -1.0),  # upside down, near an edge
         ((0.24, 0.1, 0.05), (0.0, 0.0, 0.0), -1.55, 0.0)]      # partly out of the picture


@pytest.mark.parametrize('pose', POSES)
def test_cropped_drawing_is_the_whole_frame_drawing(replay, pose):
    base, rpy, hip, knee = pose
    joints = {}
    for n in (1, 2, 3):
        joints['head_upperlegM%d_joint' % n] = hip
        joints['upperlegM%d_lowerlegM%d_joint' % (n, n)] = knee
    replay.pose(base, quaternion_from_rpy(*rpy), joints)
    view, proj = replay.camera((0.0, 0.0, 0.05), SIZE)
    whole_rgb, whole_drawn = replay.draw(SIZE, view, proj, shadow=0, mask=True)
    rgb, drawn = replay.draw_robot(SIZE, view, proj)
    assert whole_drawn.sum() > 200                       # the robot is in the picture
    box = replay.screen_box(SIZE, view, proj)
    assert (box[2] - box[0]) * (box[3] - box[1]) < 0.6 * SIZE[0] * SIZE[1]   # a real crop
    differ = (drawn != whole_drawn) | (drawn & np.any(rgb != whole_rgb, axis=2))
    assert differ.sum() <= 0.002 * whole_drawn.sum(), differ.sum()


def test_a_robot_off_screen_draws_nothing(replay):
    replay.pose((0.0, 0.0, 0.08), (0.0, 0.0, 0.0, 1.0), {})
    view, proj = replay.camera((5.0, 5.0, 0.05), SIZE)   # looking far away from it
    rgb, drawn = replay.draw_robot(SIZE, view, proj)
    assert rgb.shape == (240, 320, 3) and not drawn.any()
