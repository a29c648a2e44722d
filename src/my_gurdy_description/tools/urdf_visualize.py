"""A screenshot of the course's URDF tool (urdf_visualize.launch: rviz + joint sliders), and the
check that the robot is really drawn in it.

    python3 -m my_gurdy_description.tools.urdf_visualize [--model PATH] [--out PNG] [--no-gui]

runs ``roslaunch my_gurdy_description urdf_visualize.launch model:=PATH`` on a private Xvfb
display (with a ROS master of its own on a free loopback port unless ROS_MASTER_URI answers),
waits until rviz shows the robot, writes the screenshot (default build/artifacts/urdf_visualize.png)
and exits non-zero with a one-line error if the robot never appears.

The check (:func:`robot_metrics`) looks only at rviz's 3D view, found as the region of rviz's
background colour (read from the rviz config): the share of its pixels that are neither background
nor grid lines (the robot, plus TF axes kept small by the config) and the share that has the hue
of the robot's head material (read from the URDF), both above thresholds.
"""
import argparse
import colorsys
import os
import sys

import numpy as np
import yaml

from my_gurdy_description.description import generate, urdf_model
from my_gurdy_description.description.cli import run_cli
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.resources import artifacts_dir, resource
from my_gurdy_description.tools import image_check, ros_master, screenshot

DEFAULT_CONFIG = resource('config', 'urdf.rviz')
DEFAULT_MODEL = resource('urdf', 'gurdy.urdf')
DEFAULT_OUT = artifacts_dir('urdf_visualize.png')
RVIZ_WINDOW = r'RViz$'

MIN_FOREGROUND = 0.04   # share of the 3D view not background/grid: the robot is big enough
MIN_ROBOT_COLOUR = 0.01  # share of the 3D view with the head material's hue: it is the robot


def _colour(text):
    """'r; g; b' (rviz config) -> (r, g, b) ints."""
    try:
        rgb = tuple(int(part) for part in str(text).split(';'))
    except ValueError as exc:
        raise GurdyError('bad rviz colour %r' % (text,)) from exc
    if len(rgb) != 3:
        raise GurdyError('bad rviz colour %r' % (text,))
    return rgb


def rviz_colours(config_path=DEFAULT_CONFIG):
    """The 3D view's colours from an rviz config: background, grid line colour and alpha."""
    try:
        with open(config_path) as stream:
            config = yaml.safe_load(stream)
        manager = config['Visualization Manager']
        background = _colour(manager['Global Options']['Background Color'])
        grids = [d for d in manager['Displays'] if d.get('Class') == 'rviz/Grid']
    except (OSError, yaml.YAMLError, KeyError, TypeError) as exc:
        raise GurdyError('cannot read rviz config %s: %s' % (config_path, exc)) from exc
    grid = grids[0] if grids else {'Color': '%d; %d; %d' % background, 'Alpha': 0.0}
    return {'background': background, 'grid': _colour(grid['Color']),
            'grid_alpha': float(grid.get('Alpha', 1.0))}


def link_colour(model, link='head_link'):
    """(r, g, b) 0-255 of the material of ``link``'s first visual (a urdf_model.Model)."""
    if link not in model.links or not model.links[link].visuals:
        raise GurdyError('the model has no visual on %s' % link)
    name = model.links[link].visuals[0].material
    rgba = model.materials.get(name)
    if rgba is None:
        raise GurdyError('material %r of %s has no colour' % (name, link))
    return tuple(int(round(255 * c)) for c in rgba[:3])


def hue_mask(image, rgb, hue_tolerance=0.04, min_saturation=0.35, min_value=0.15):
    """Pixels with about the hue of ``rgb`` (a saturated colour), however they are lit."""
    hue, saturation, _ = colorsys.rgb_to_hsv(*(c / 255.0 for c in rgb))
    if saturation < min_saturation:
        raise GurdyError('colour %s is too grey to find by hue' % (rgb,))
    pixels = image.astype(np.float64) / 255.0
    top = pixels.max(axis=2)
    spread = top - pixels.min(axis=2)
    with np.errstate(divide='ignore', invalid='ignore'):
        sat = np.where(top > 0, spread / top, 0.0)
        r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
        h = np.select([top == r, top == g], [(g - b) / spread, 2.0 + (b - r) / spread],
                      4.0 + (r - g) / spread)
    h = np.nan_to_num(h / 6.0) % 1.0
    distance = np.minimum(np.abs(h - hue), 1.0 - np.abs(h - hue))
    return (distance < hue_tolerance) & (sat >= min_saturation) & (top >= min_value)


def view_region(image, background, tolerance=6):
    """Box (x0, y0, x1, y1) of rviz's 3D view: where the flat background colour is."""
    try:
        return image_check.region_of(image_check.near_mask(image, background, tolerance), 0.1)
    except GurdyError as exc:
        raise GurdyError('no rviz 3D view (background %s) in the picture' % (background,)) from exc


def robot_metrics(image, colours, robot_rgb):
    """Shares of rviz's 3D view: 'foreground' (not background or grid) and 'robot_colour'."""
    box = view_region(image, colours['background'])
    view = image_check.crop(image, box)
    alpha = colours['grid_alpha']
    grid_line = tuple(int(round(alpha * g + (1 - alpha) * b))
                      for g, b in zip(colours['grid'], colours['background']))
    foreground = (image_check.differs_mask(view, colours['background'])
                  & image_check.differs_mask(view, grid_line, 16))
    return {'view': box, 'foreground': float(foreground.mean()),
            'robot_colour': float(hue_mask(view, robot_rgb).mean())}


def robot_visible(metrics, min_foreground=MIN_FOREGROUND, min_robot_colour=MIN_ROBOT_COLOUR):
    """True when the metrics say the robot is drawn (big enough, in its colour)."""
    return metrics['foreground'] > min_foreground and metrics['robot_colour'] > min_robot_colour


def window_image(image, window):
    """The part of a screen grab covered by ``window`` (a screenshot.Window)."""
    return image_check.crop(image, (window.x, window.y, window.x + window.width,
                                    window.y + window.height))


def robot_check(colours, robot_rgb, seen):
    """An accept(image, window) for screenshot.shoot; stores the last metrics in ``seen``."""
    def accept(image, window):
        try:
            seen.update(robot_metrics(window_image(image, window), colours, robot_rgb))
        except GurdyError:
            return False  # the 3D view is not drawn yet
        return robot_visible(seen)
    return accept


def view_part(colours):
    """A steady(image, window) for screenshot.shoot: rviz's 3D view only. Its status bar shows
    the frame rate, which on a loaded machine differs from one grab to the next (two equal
    grabs in a row took 34 s instead of 8)."""
    def steady(image, window):
        inside = window_image(image, window)
        return image_check.crop(inside, view_region(inside, colours['background']))
    return steady


def launch_command(model, gui=True):
    """The course's command: roslaunch my_gurdy_description urdf_visualize.launch model:=..."""
    return ['roslaunch', 'my_gurdy_description', 'urdf_visualize.launch', 'model:=%s' % model,
            'gui:=%s' % str(bool(gui)).lower()]


def load_model(path):
    """The urdf_model.Model of a URDF or xacro file."""
    if path.endswith('.xacro'):
        return urdf_model.parse_urdf(generate.run_xacro(path), path)
    return urdf_model.load_urdf(path)


def take(model, out, gui=True, timeout=120.0, log=None, model_arg=None, while_running=None):
    """Screenshot of urdf_visualize.launch on ``model`` into ``out``; returns the robot metrics.

    ``model_arg``: the launch's model:= value if not ``model`` itself (e.g. with ``$(find ...)``);
    ``while_running()``: called after the screenshot, while everything still runs."""
    robot_rgb = link_colour(load_model(model))
    accept_seen = {}
    colours = rviz_colours()
    accept = robot_check(colours, robot_rgb, accept_seen)
    with ros_master.ensure(), screenshot.VirtualDisplay() as display:
        command = launch_command(model_arg or model, gui)
        with screenshot.running(command, display, log=log) as proc:
            screenshot.shoot(proc, out, RVIZ_WINDOW, display, accept=accept, timeout=timeout,
                             steady=view_part(colours))
            if while_running is not None:
                while_running()
    return accept_seen


def _main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--model', default=DEFAULT_MODEL, help='URDF or xacro file to show')
    parser.add_argument('--out', default=DEFAULT_OUT, help='screenshot file (PNG)')
    parser.add_argument('--no-gui', action='store_true', help='plain joint_state_publisher')
    parser.add_argument('--timeout', type=float, default=120.0, help='seconds to wait for rviz')
    args = parser.parse_args(argv)
    metrics = take(os.path.abspath(args.model), args.out, gui=not args.no_gui,
                   timeout=args.timeout)
    sys.stdout.write('%s: the robot covers %.1f%% of the 3D view\n'
                     % (args.out, 100 * metrics['foreground']))


def main(argv=None):
    return run_cli(_main, argv)


if __name__ == '__main__':
    sys.exit(main())
