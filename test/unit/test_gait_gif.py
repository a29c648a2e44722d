"""bench/gait_gif.py: the learned gait (the committed base-model policy in the environment) beside
the hand-written one (the walking controller in the harness) in one GIF."""
from PIL import Image

from my_gurdy_description.bench import gait_gif


def test_two_films_side_by_side(tmp_path, capsys):
    out = tmp_path / 'gaits.gif'
    assert gait_gif.main(['--seconds', '0.4', '--fps', '5', '--out', str(out)]) == 0
    assert 'gaits.gif (3 frames' in capsys.readouterr().out
    with Image.open(out) as im:
        assert im.size == (2 * gait_gif.SIZE[0], gait_gif.SIZE[1]) and im.n_frames == 3


def test_a_bad_policy_file_is_one_line(tmp_path, capsys):
    assert gait_gif.main(['--policy', str(tmp_path / 'none.npz'), '--seconds', '0.2',
                          '--out', str(tmp_path / 'x.gif')]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith('gait_gif: error: ') and '\n' not in err
