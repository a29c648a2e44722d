"""Benchmark: the demo GIF's frames drawn the fast way (record/render.py: TinyRenderer for the
robot only, the ground painted in numpy, worker processes) against full TinyRenderer frames (the
ground drawn by TinyRenderer, one process), on the same recording, in one run.

    python3 -m my_gurdy_description.bench.render [--recording JSON] [--frames N]

Prints wall seconds per frame both ways and the fast rendering time of the whole GIF as a share
of the recorded sim time (the goal: <= 0.5). The recording is the demo's
(build/artifacts/demo_recording.json, written by `make demo`).
"""
import argparse
import logging
import os
import sys
import time

from ..record import render
from ..record.recording import Recording
from ..tools.demo import DEFAULT_OUT, DEFAULT_URDF, FILES


def full_frames(recording, urdf_path, indices, size=(320, 240), fps=20.0, speed=0.5):
    """Frames `indices` drawn as before: the whole scene in TinyRenderer (with its shadows)."""
    start, times, pos, quat, joints, target = render._frame_plan(recording, fps, speed, 0.3, 0.5)
    replay = render.Replay(urdf_path)
    try:
        out = []
        for i in indices:
            replay.pose(pos[i], quat[i], joints[i])
            out.append(replay.render((target[i, 0], target[i, 1], 0.02 + 0.4 * target[i, 2]),
                                     size=size))
        return out
    finally:
        replay.close()


def measure(recording, urdf_path=DEFAULT_URDF, full_sample=20):
    """{'frames', 'sim', 'fast_s', 'full_per_frame'}: the whole GIF drawn fast, and full
    TinyRenderer frames timed on `full_sample` frames spread over the run."""
    t0 = time.perf_counter()
    frames = render.render_frames(recording, urdf_path)
    fast = time.perf_counter() - t0
    n = len(frames)
    sample = list(range(0, n, max(1, n // full_sample)))
    t0 = time.perf_counter()
    full_frames(recording, urdf_path, sample)
    full = (time.perf_counter() - t0) / len(sample)
    start, end = recording.session
    return {'frames': n, 'sim': end - start + 0.8, 'fast_s': fast, 'full_per_frame': full}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--recording', default=os.path.join(DEFAULT_OUT, FILES['recording']))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    if not os.path.exists(args.recording):
        print('bench_render: no %s (make demo writes it)' % args.recording, file=sys.stderr)
        return 1
    r = measure(Recording.load(args.recording))
    print('render: %d frames in %.2f s (%.1f ms a frame; full TinyRenderer frames %.1f ms, %.1fx '
          'slower); %.2f x the recorded %.2f s of sim (goal <= 0.5)'
          % (r['frames'], r['fast_s'], 1000 * r['fast_s'] / r['frames'],
             1000 * r['full_per_frame'], r['full_per_frame'] * r['frames'] / r['fast_s'],
             r['fast_s'] / r['sim'], r['sim']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
