"""The gait figure (tools/gait_figure.py) draws the walking model's gait from config/gait/walk.yaml."""
from PIL import Image

from my_gurdy_description.gait.walk_config import load_walk_config
from my_gurdy_description.tools import gait_figure


def test_the_figure_shows_each_leg_in_its_colour(tmp_path):
    out = gait_figure.draw(0.0, str(tmp_path / 'gait.png'))
    image = Image.open(out).convert('RGB')
    colours = {c for _, c in image.getcolors(maxcolors=1 << 20)}
    # matplotlib's C0, C1, C2 (one per leg of the swing order): each drawn
    for rgb in ((31, 119, 180), (255, 127, 14), (44, 160, 44)):
        assert rgb in colours
    assert len(load_walk_config().yaw_gait.order) == 3


def test_swing_spans():
    assert gait_figure._runs([0, 1, 2, 3, 4], [False, True, True, False, True]) == [(1, 3), (4, 4)]
