"""`make demo` on a full disk: it checks the free space first, and a file it cannot write is
named in one line with the system's reason (no traceback); a partial file is not left behind.
Real file systems: the kernel's /dev/full (every write: ENOSPC) behind the output file, a 1 MiB
tmpfs where mounting is allowed, the real free space of the test's directory."""
import os
import subprocess
import sys

import pytest

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.tools import demo

from test_record_pictures import hop_recording


def test_a_full_disk_while_writing_the_gif_is_one_line(tmp_path):
    args, _ = demo.parse_args(['--out', str(tmp_path), '--fps', '5', '--size', '80x60'])
    gif = tmp_path / demo.FILES['gif']
    gif.symlink_to('/dev/full')
    with pytest.raises(GurdyError) as err:
        demo.make_pictures(hop_recording(), args)
    assert str(err.value) == 'cannot write %s: No space left on device' % gif


def test_too_little_free_space_is_said_before_anything_runs(tmp_path):
    st = os.statvfs(tmp_path)
    free = st.f_bavail * st.f_frsize
    demo.check_free_space(str(tmp_path), needed=1)
    with pytest.raises(GurdyError, match=r'^%s has [\d.]+ MB free: the demo needs \d+ MB'
                       % tmp_path):
        demo.check_free_space(str(tmp_path), needed=free + 10 ** 12)


@pytest.fixture
def tiny_fs(tmp_path):
    mount = tmp_path / 'tiny'
    mount.mkdir()
    done = subprocess.run(['mount', '-t', 'tmpfs', '-o', 'size=1m', 'tmpfs', str(mount)],
                          capture_output=True)
    if done.returncode != 0:
        pytest.skip('cannot mount a tmpfs here (needs root): %s' % done.stderr.decode().strip())
    yield mount
    subprocess.run(['umount', str(mount)], check=True)


def test_make_demo_on_a_tiny_file_system(tiny_fs):
    out = subprocess.run([sys.executable, '-m', 'my_gurdy_description.tools.demo', '--out',
                          str(tiny_fs)], capture_output=True, text=True, timeout=120)
    assert out.returncode == 1
    assert out.stderr.strip().splitlines() == [
        'demo: error: %s has 1.0 MB free: the demo needs 50 MB (its bag, pictures and logs); '
        'free some space or give --out DIR elsewhere' % tiny_fs]
    assert os.listdir(tiny_fs) == []
