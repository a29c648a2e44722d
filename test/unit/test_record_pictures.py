"""Pictures of a recording without ROS: replay helpers, a short synthetic run rendered into a GIF
(distinct frames, the robot in its URDF colours, following camera), the still and the plot; the
demo's command line (options passed on to the mover, bad input) and move boundaries."""
import math
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image

from my_gurdy_description.description.urdf_model import load_urdf
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.record import plot, render
from my_gurdy_description.record.recording import MoveRecord, Recording
from my_gurdy_description.sim_math import quaternion_from_rpy
from my_gurdy_description.tools import demo, image_check
from my_gurdy_description.tools.urdf_visualize import hue_mask, link_colour

UPPER = ['head_upperlegM%d_joint' % n for n in (1, 2, 3)]
LOWER = ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)]


def hop_recording(duration=1.0, dt=0.02):
    """Gurdy standing, then hopping (knees alternating) while sliding 0.2 m along x."""
    rec = Recording(sorted(UPPER + LOWER), {j: (-1.55, 0.0) for j in UPPER})
    rec.limits.update({j: (-2.9, 1.5708) for j in LOWER})
    for i in range(int(duration / dt) + 1):
        t = i * dt
        knee = -2.3 if int(t / 0.2) % 2 else -0.8
        rec.add_joints(t, dict({j: -1.55 for j in UPPER}, **{j: knee for j in LOWER}))
        rec.add_base(t, (0.2 * t, 0.0, 0.08), quaternion_from_rpy(0.0, 0.0, 0.5 * t))
    for k in range(5):
        rec.add_command(0.2 * k, dict({j: -1.55 for j in UPPER}, **{j: -2.3 if k % 2 else -0.8 for j in LOWER}))
        rec.moves.append(MoveRecord('hop_%d' % (k + 1), 0.2 * k, 0.15, True))
    rec.session = (0.0, duration - 0.1)
    return rec


def test_interpolation_follow_and_frame_times():
    t = np.array([0.0, 1.0])
    assert render.interpolate(t, [[0.0], [2.0]], np.array([0.5, 2.0]))[:, 0].tolist() == [1.0, 2.0]
    q = render.interpolate_quats(t, [[0, 0, 0, 1], [0, 0, 0, -1]], np.array([0.5]))   # same rotation
    assert np.allclose(np.abs(q[0]), [0, 0, 0, 1])
    target = render.follow(np.arange(0, 2.0, 0.05), np.ones((40, 2)) * [1.0, 0.0])
    assert np.allclose(target, [1.0, 0.0])
    step = render.follow(np.array([0.0, 0.4]), np.array([[0.0], [1.0]]))
    assert step[1, 0] == pytest.approx(1 - math.exp(-1))
    assert len(render.frame_times(0.0, 1.0, fps=20, speed=0.5)) == 40
    with pytest.raises(GurdyError, match='nothing recorded'):
        render.frame_times(1.0, 1.0, 20, 0.5)


def test_gif_of_a_synthetic_hop(tmp_path):
    rec = hop_recording()
    frames = render.render_frames(rec, demo.DEFAULT_URDF, fps=10, speed=1.0, size=(160, 120),
                                  lead=0.0, tail=0.0)
    assert len(frames) == 9 and frames[0].shape == (120, 160, 3)
    assert len({f.tobytes() for f in frames}) == len(frames)
    head = link_colour(load_urdf(demo.DEFAULT_URDF))
    for f in frames:
        assert hue_mask(f, head).mean() > 0.005          # the orange head, seen in every frame
    # the camera follows: the head stays near the middle although the base moved 0.18 m
    xs = [image_check.bounding_box(hue_mask(f, head)) for f in (frames[0], frames[-1])]
    assert all(20 < (x0 + x1) / 2 < 140 for x0, _, x1, _ in xs)
    path = render.write_gif(frames, str(tmp_path / 'hop.gif'), fps=10)
    with Image.open(path) as gif:
        assert gif.n_frames == len(frames) and gif.info['duration'] == 100 and gif.info['loop'] == 0


def test_still_and_plot(tmp_path):
    rec = hop_recording()
    still = image_check.load_rgb(render.write_still(rec, demo.DEFAULT_URDF, str(tmp_path / 's.png'),
                                                    size=(200, 150)))
    assert still.shape == (150, 200, 3) and not image_check.is_blank(still)
    assert hue_mask(still, link_colour(load_urdf(demo.DEFAULT_URDF))).mean() > 0.02
    picture = image_check.load_rgb(plot.write_plot(rec, str(tmp_path / 'p.png')))
    assert not image_check.is_blank(picture)
    red = tuple(int(plot.COMMANDED[i:i + 2], 16) for i in (1, 3, 5))
    assert image_check.near_mask(picture, red, 40).mean() > 0.002


def test_too_few_samples_is_a_clear_error():
    rec = Recording(['a'])
    rec.add_joints(0.0, {'a': 0.0})
    with pytest.raises(GurdyError, match='too few samples'):
        render.states_at(rec, np.array([0.0]))


def test_demo_arguments_go_to_the_mover_and_bad_input_is_refused():
    args, mover = demo.parse_args(['--hops', '3', '--real-time', '--size', '160x120', '--mode', 'hop'])
    assert args.real_time and args.size == (160, 120)
    assert mover == ['--hops', '3', '--mode', 'hop', '--wait-timeout', '60']
    args, mover = demo.parse_args(['--wait-timeout', '5'])
    assert args.real_time and mover == ['--wait-timeout', '5']       # real time by default
    args, _ = demo.parse_args(['--fast'])
    assert not args.real_time
    for bad, message in ((['--size', 'big'], 'WxH'), (['--fps', '0'], 'fps'),
                         (['--loop'], 'never ends'), (['--fast', '--real-time'], 'not allowed')):
        with pytest.raises(GurdyError, match=message):
            demo.parse_args(bad)
    assert demo.main(['--from-bag', '/nonexistent.bag']) == 1


def test_the_movers_moves_start_where_the_bags_moves_start():
    rec = Recording(['a'])
    rec.add_command(1.0, {'a': 0.0})
    rec.moves = [MoveRecord('move %d' % k, t, 0.1, True) for k, t in enumerate((1.0, 1.5, 2.0), 1)]
    results = [SimpleNamespace(name=n, duration=d, arrived=True) for n, d in (('x', 0.4), ('y', 0.3), ('z', 0.1))]
    demo.attach_moves(rec, results)
    assert [(m.name, m.start) for m in rec.moves] == [('x', 1.0), ('y', 1.5), ('z', 2.0)]
    demo.attach_moves(rec, results[:2] + results)         # more results than moves: by durations
    assert [m.start for m in rec.moves] == pytest.approx([1.0, 1.4, 1.7, 2.1, 2.4])
