"""Screenshots of X programs on a private virtual display (Xvfb), for tests and artefacts.

    with VirtualDisplay() as display:
        with running(['rviz', '-d', 'config/urdf.rviz'], display) as proc:
            shot = shoot(proc, 'out.png', 'RViz', display)
            ...  # more checks while the program runs

* :class:`VirtualDisplay` starts Xvfb on a free display number (Xvfb picks it: ``-displayfd``).
* :func:`running` runs a command on that display in its own process group and stops it after.
* :func:`shoot` waits until a window whose title matches a regex is mapped, then grabs the screen
  with ImageMagick ``import`` until ``accept(image, window)`` holds on two equal grabs in a row
  (the picture has settled) and writes it. On timeout the last grab is still written (a person can
  look at what went wrong) and a :class:`GurdyError` is raised.
* :func:`capture` = :func:`running` + :func:`shoot`.

Needs the Debian packages xvfb, x11-utils (xwininfo) and imagemagick.
"""
import contextlib
import os
import re
import select
import shutil
import signal
import subprocess
import tempfile
import time
from collections import namedtuple

import numpy as np

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.tools import image_check

Window = namedtuple('Window', 'id title x y width height')

# xwininfo -tree line:  0x200006 "title": ("res" "class")  359x448+0+0  +0+0
_TREE_LINE = re.compile(r'^\s*(0x[0-9a-f]+) "(.*)": \(.*\)\s+(\d+)x(\d+)\+(-?\d+)\+(-?\d+)')


def _require(program):
    if shutil.which(program) is None:
        raise GurdyError('%s not found (install the Debian packages xvfb, x11-utils, imagemagick)'
                         % program)


class VirtualDisplay:
    """A private Xvfb X server on a free display number (context manager)."""

    def __init__(self, width=1400, height=800, depth=24, timeout=15.0):
        self.size = (int(width), int(height))
        self.depth = int(depth)
        self.timeout = float(timeout)
        self.number = None
        self._proc = None
        self._read_fd = None

    @property
    def name(self):
        """The DISPLAY value, e.g. ':3'."""
        if self.number is None:
            raise GurdyError('virtual display not started')
        return ':%d' % self.number

    def env(self, base=None):
        """A copy of ``base`` (default os.environ) with DISPLAY set to this display."""
        env = dict(os.environ if base is None else base)
        env['DISPLAY'] = self.name
        return env

    def start(self):
        _require('Xvfb')
        # Xvfb writes the display number to -displayfd at every server (re)start and dies if it
        # cannot, so: no resets (-noreset) and the pipe stays open until stop().
        self._read_fd, write_fd = os.pipe()
        screen = '%dx%dx%d' % (self.size[0], self.size[1], self.depth)
        try:
            self._proc = subprocess.Popen(
                ['Xvfb', '-displayfd', str(write_fd), '-screen', '0', screen, '-nolisten', 'tcp',
                 '-noreset'],
                pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        finally:
            os.close(write_fd)
        try:
            self.number = self._read_display_number(self._read_fd)
        except GurdyError:
            self.stop()
            raise
        return self

    def _read_display_number(self, read_fd):
        ready, _, _ = select.select([read_fd], [], [], self.timeout)
        text = os.read(read_fd, 64).decode().strip() if ready else ''
        if not text.isdigit():
            raise GurdyError('Xvfb did not start within %.0f s (exit code %s)'
                             % (self.timeout, self._proc.poll()))
        return int(text)

    def stop(self):
        if self._proc is not None and self._proc.poll() is None:
            self._proc.terminate()
            try:
                self._proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self._proc.kill()
                self._proc.wait()
        if self._read_fd is not None:
            os.close(self._read_fd)
        self._proc = None
        self._read_fd = None
        self.number = None

    def alive(self):
        """True while the X server runs."""
        return self._proc is not None and self._proc.poll() is None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()


def list_windows(display, title=None):
    """Every viewable top-level-ish window on ``display`` (whose title matches the regex
    ``title``, if given) as :class:`Window` records."""
    _require('xwininfo')
    out = subprocess.run(['xwininfo', '-display', display.name, '-root', '-tree'],
                         capture_output=True, text=True, check=False).stdout
    pattern = re.compile(title) if title is not None else None
    windows = []
    for line in out.splitlines():
        match = _TREE_LINE.match(line)
        if match:
            wid, name, width, height, x, y = match.groups()
            if pattern is None or pattern.search(name):
                windows.append(Window(wid, name, int(x), int(y), int(width), int(height)))
    # one xwininfo per window: only for the ones the title picked (a Qt program has dozens)
    return [w for w in windows if _is_viewable(display, w.id)]


def _is_viewable(display, window_id):
    out = subprocess.run(['xwininfo', '-display', display.name, '-id', window_id],
                         capture_output=True, text=True, check=False).stdout
    return 'IsViewable' in out


def find_window(display, title):
    """The largest viewable window whose title matches the regex ``title``, or None."""
    matches = [w for w in list_windows(display, title) if w.width > 1]
    return max(matches, key=lambda w: w.width * w.height, default=None)


def grab(display, path, window_id='root'):
    """Screenshot of ``window_id`` (default the whole screen) into ``path`` (PNG) with ``import``."""
    _require('import')
    result = subprocess.run(['import', '-display', display.name, '-window', window_id, str(path)],
                            capture_output=True, text=True, check=False)
    if result.returncode != 0 or not os.path.exists(path):
        raise GurdyError('import failed on display %s: %s'
                         % (display.name, result.stderr.strip().splitlines()[-1:] or 'no output'))
    return path


# seconds in all, window_seconds until the window was there; grabs: a Grabs
Shot = namedtuple('Shot', 'path window seconds window_seconds grabs')
# grabs taken, refused by `accept`, accepted but unlike the one before
Grabs = namedtuple('Grabs', 'taken refused changed')


@contextlib.contextmanager
def running(command, display, env=None, log=None):
    """Run ``command`` on ``display`` in its own process group; stopped (Ctrl-C first) on exit."""
    proc = subprocess.Popen(command, env=display.env(env), start_new_session=True,
                            stdout=log or subprocess.DEVNULL, stderr=subprocess.STDOUT)
    try:
        yield proc
    finally:
        stop_process_group(proc)


def capture(command, out, window, display, accept=None, env=None, timeout=90.0, log=None):
    """Run ``command`` on ``display`` and screenshot it once ready (see :func:`shoot`)."""
    with running(command, display, env=env, log=log) as proc:
        return shoot(proc, out, window, display, accept=accept, timeout=timeout)


def shoot(proc, out, window, display, accept=None, timeout=90.0, interval=1.0, steady=None):
    """Wait for ``proc``'s window ``window`` (regex on the title), screenshot the screen into ``out``.

    ``accept(image, window)`` (the whole screen as an HxWx3 uint8 array, and the
    :class:`Window` found) says whether the picture shows what it should; default: not blank
    (:func:`image_check.is_blank`). The picture is taken when two grabs in a row are accepted
    and equal: the whole screen, or what ``steady(image, window)`` returns of each (the part
    that must have stopped changing). Returns a :class:`Shot`; on timeout the last grab is still written and GurdyError
    raised.
    """
    accept = accept or (lambda image, found: not image_check.is_blank(image))
    out = os.path.abspath(out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    started = time.monotonic()
    found = _wait_for_window(display, window, proc, started + timeout)
    window_seconds = time.monotonic() - started
    part = (lambda image: steady(image, found)) if steady else (lambda image: image)
    grabs = _grab_until_accepted(display, out, lambda image: accept(image, found), part, proc,
                                 started + timeout, interval)
    return Shot(out, found, time.monotonic() - started, window_seconds, grabs)


def _check_running(display, proc, what):
    if not display.alive():
        raise GurdyError('%s: the X server %s died' % (what, display.name))
    if proc.poll() is not None:
        raise GurdyError('%s: the command exited with code %d' % (what, proc.returncode))


def _wait_for_window(display, title, proc, deadline):
    while time.monotonic() < deadline:
        _check_running(display, proc, 'waiting for window %r' % title)
        found = find_window(display, title)
        if found is not None:
            return found
        time.sleep(0.5)
    raise GurdyError('no window matching %r appeared on %s' % (title, display.name))


def _grab_until_accepted(display, out, accept, part, proc, deadline, interval):
    """Grab until two grabs in a row are equal and accepted; returns Grabs (the counts)."""
    previous = None
    counts = Grabs(0, 0, 0)
    with tempfile.TemporaryDirectory(prefix='gurdy_shot_') as tmp:
        frame = os.path.join(tmp, 'frame.png')
        while True:
            _check_running(display, proc, 'waiting for the picture')
            image = image_check.load_rgb(grab(display, frame))
            good = accept(image)
            image = part(image) if good else None
            same = good and previous is not None and np.array_equal(image, previous)
            counts = Grabs(counts.taken + 1, counts.refused + (not good),
                           counts.changed + (good and previous is not None and not same))
            if same:
                shutil.copyfile(frame, out)
                return counts
            previous = image if good else None
            if time.monotonic() >= deadline:
                shutil.copyfile(frame, out)
                raise GurdyError('the picture was not accepted in time; last screenshot: %s' % out)
            time.sleep(interval)


def stop_process_group(proc, grace=10.0):
    """SIGINT the process group ``proc`` leads (as Ctrl-C would), then SIGTERM, then SIGKILL."""
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        if proc.poll() is not None:
            break
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        try:
            proc.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            continue
    # children that outlived their leader (same group) get the same treatment
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
