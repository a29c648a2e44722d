"""The screenshot checks (no X, no ROS): blank pictures, rviz's 3D view, the robot's pixels, and the
rviz config the course's urdf_visualize.launch opens."""
import os

import numpy as np
import pytest
import yaml

from my_gurdy_description.description.urdf_model import load_urdf
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.tools import image_check, urdf_visualize

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
RVIZ = os.path.join(ROOT, 'config', 'urdf.rviz')
URDF = os.path.join(ROOT, 'urdf', 'gurdy.urdf')

BACKGROUND = (200, 214, 230)
ORANGE = (255, 140, 26)
PANEL = (239, 239, 239)
COLOURS = {'background': BACKGROUND, 'grid': (150, 160, 175), 'grid_alpha': 0.5}


def rviz_window(robot=True, grid=True, width=1000, height=700):
    """A fake rviz window: a grey side panel (with a background-coloured swatch, as rviz's
    'Background Color' property shows) and a 3D view with grid lines and, maybe, an orange robot."""
    image = np.zeros((height, width, 3), np.uint8)
    image[:] = PANEL
    image[130:140, 170:180] = BACKGROUND          # the colour swatch in the Displays panel
    view = image[60:670, 360:980]
    view[:] = BACKGROUND
    if grid:
        line = tuple(int(round(0.5 * g + 0.5 * b)) for g, b in zip(COLOURS['grid'], BACKGROUND))
        view[20::40, :] = line
        view[:, 20::40] = line
    if robot:
        view[150:280, 200:420] = ORANGE             # head, lit
        view[150:200, 200:420] = (200, 110, 20)     # head, in shade: same hue, darker
        view[280:480, 250:256] = (150, 150, 160)    # a grey leg
    return image


def test_blank_and_not_blank():
    flat = np.full((100, 100, 3), 48, np.uint8)
    assert image_check.is_blank(flat)
    flat[10:30, 10:30] = (255, 0, 0)
    assert not image_check.is_blank(flat)
    assert image_check.dominant_colour(flat) == (48, 48, 48)


def test_region_of_finds_the_view_not_the_swatch():
    image = rviz_window()
    box = image_check.region_of(image_check.near_mask(image, BACKGROUND, 6), 0.1)
    assert box == (360, 60, 980, 670)
    with pytest.raises(GurdyError):
        image_check.region_of(np.zeros((10, 10), bool))


def test_hue_mask_finds_lit_and_shaded_orange_only():
    pixels = np.array([[ORANGE, (128, 70, 13), (150, 150, 160), (220, 20, 20), BACKGROUND]],
                      np.uint8)
    assert image_check_list(urdf_visualize.hue_mask(pixels, ORANGE)) == [True, True, False, False,
                                                                        False]
    with pytest.raises(GurdyError):
        urdf_visualize.hue_mask(pixels, (128, 128, 130))


def image_check_list(mask):
    return [bool(v) for v in mask.ravel()]


def test_robot_metrics_tell_robot_from_empty_view():
    with_robot = urdf_visualize.robot_metrics(rviz_window(), COLOURS, ORANGE)
    empty = urdf_visualize.robot_metrics(rviz_window(robot=False), COLOURS, ORANGE)
    assert with_robot['view'] == (360, 60, 980, 670)
    assert urdf_visualize.robot_visible(with_robot)
    assert not urdf_visualize.robot_visible(empty)
    assert empty['foreground'] < 0.005, 'grid lines must not count as robot'
    assert with_robot['robot_colour'] == pytest.approx(130 * 220 / (610 * 620), rel=0.01)


def test_robot_check_waits_for_the_view():
    seen = {}
    accept = urdf_visualize.robot_check(COLOURS, ORANGE, seen)
    window = urdf_visualize.screenshot.Window('0x1', 'urdf.rviz - RViz', 100, 0, 1000, 700)
    screen = np.zeros((800, 1400, 3), np.uint8)
    assert not accept(screen, window)                 # rviz not drawn yet: no 3D view
    screen[0:700, 100:1100] = rviz_window()
    assert accept(screen, window)
    assert seen['view'] == (360, 60, 980, 670)


def test_rviz_config_is_the_course_view():
    with open(RVIZ) as stream:
        config = yaml.safe_load(stream)
    manager = config['Visualization Manager']
    assert manager['Global Options']['Fixed Frame'] == 'base_link'
    classes = {d['Class']: d for d in manager['Displays']}
    assert {'rviz/RobotModel', 'rviz/TF', 'rviz/Grid'} <= set(classes)
    assert all(d['Enabled'] for d in classes.values())
    assert classes['rviz/RobotModel']['Robot Description'] == 'robot_description'
    view = manager['Views']['Current']
    assert 0.2 < view['Distance'] < 1.0, 'the camera frames a ~0.15 m robot'


def test_background_differs_from_every_robot_colour():
    colours = urdf_visualize.rviz_colours(RVIZ)
    model = load_urdf(URDF)
    assert model.materials
    for name, rgba in model.materials.items():
        rgb = np.array([255 * c for c in rgba[:3]])
        distance = np.abs(rgb - np.array(colours['background'])).max()
        assert distance > 40, 'material %s too close to the background' % name


def test_head_colour_from_the_urdf():
    rgb = urdf_visualize.link_colour(load_urdf(URDF))
    assert urdf_visualize.hue_mask(np.array([[rgb]], np.uint8), rgb).all()
    with pytest.raises(GurdyError):
        urdf_visualize.link_colour(load_urdf(URDF), 'no_such_link')


def test_rviz_colours_bad_config(tmp_path):
    bad = tmp_path / 'bad.rviz'
    bad.write_text('Visualization Manager: {Global Options: {Background Color: "1; 2"}}\n')
    with pytest.raises(GurdyError):
        urdf_visualize.rviz_colours(str(bad))
    with pytest.raises(GurdyError):
        urdf_visualize.rviz_colours(str(tmp_path / 'missing.rviz'))


def test_launch_command_is_the_course_command():
    command = urdf_visualize.launch_command('$(find my_gurdy_description)/urdf/gurdy.urdf')
    assert command == ['roslaunch', 'my_gurdy_description', 'urdf_visualize.launch',
                       'model:=$(find my_gurdy_description)/urdf/gurdy.urdf', 'gui:=true']


def test_cli_bad_model_one_line_error(capsys):
    assert urdf_visualize.main(['--model', '/no/such/model.urdf', '--out', '/tmp/x.png']) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith('error: ')
