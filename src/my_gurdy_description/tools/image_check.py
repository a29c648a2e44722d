"""Checks on screenshots (numpy, no X, no ROS): is a picture blank, what differs from a background.

Images are HxWx3 uint8 arrays (RGB), as :func:`load_rgb` returns them.
"""
import numpy as np
from PIL import Image

from my_gurdy_description.errors import GurdyError


def load_rgb(path):
    """The image at ``path`` as an HxWx3 uint8 RGB array."""
    try:
        with Image.open(path) as image:
            return np.asarray(image.convert('RGB'))
    except OSError as exc:
        raise GurdyError('cannot read image %s: %s' % (path, exc)) from exc


def dominant_colour(image):
    """The most frequent colour of ``image`` as an (r, g, b) tuple."""
    flat = image.reshape(-1, 3)
    colours, counts = np.unique(flat, axis=0, return_counts=True)
    return tuple(int(c) for c in colours[counts.argmax()])


def differs_mask(image, colour, tolerance=24):
    """Boolean HxW mask: pixels whose largest channel difference from ``colour`` > ``tolerance``."""
    diff = np.abs(image.astype(np.int16) - np.asarray(colour, dtype=np.int16)[None, None, :])
    return diff.max(axis=2) > tolerance


def near_mask(image, colour, tolerance=24):
    """Boolean HxW mask: pixels within ``tolerance`` (per channel) of ``colour``."""
    return ~differs_mask(image, colour, tolerance)


def is_blank(image, min_fraction=0.01, tolerance=24):
    """True when fewer than ``min_fraction`` of the pixels differ from the dominant colour."""
    return differs_mask(image, dominant_colour(image), tolerance).mean() < min_fraction


def bounding_box(mask):
    """(x0, y0, x1, y1) (x1/y1 exclusive) of the True pixels of ``mask``; GurdyError if none."""
    ys, xs = np.nonzero(mask)
    if xs.size == 0:
        raise GurdyError('no pixels to bound')
    return int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1


def _runs(flags):
    """[(start, stop)] of the runs of True in a 1-D sequence of bools."""
    runs, start = [], None
    for i, flag in enumerate(list(flags) + [False]):
        if flag and start is None:
            start = i
        elif not flag and start is not None:
            runs.append((start, i))
            start = None
    return runs


def _longest_run(flags, max_gap=0):
    """(start, stop) of the longest run of True, gaps of up to ``max_gap`` False bridged."""
    merged = []
    for start, stop in _runs(flags):
        if merged and start - merged[-1][1] <= max_gap:
            merged[-1] = (merged[-1][0], stop)
        else:
            merged.append((start, stop))
    return max(merged, key=lambda run: run[1] - run[0], default=(0, 0))


def region_of(mask, min_share=0.5, max_gap=8):
    """Box (x0, y0, x1, y1) of the largest block of rows and columns that are mostly True.

    Finds a big flat-coloured area (e.g. a 3D view's background) while ignoring small patches of
    the same colour elsewhere (a colour swatch in a panel); lines or objects across the area up to
    ``max_gap`` pixels wide do not split it. GurdyError if there is none."""
    x0, x1 = _longest_run(mask.mean(axis=0) >= min_share, max_gap)
    y0, y1 = _longest_run(mask[:, x0:x1].mean(axis=1) >= min_share, max_gap) if x1 > x0 else (0, 0)
    if x1 <= x0 or y1 <= y0:
        raise GurdyError('no region where most pixels match')
    return x0, y0, x1, y1


def crop(image, box):
    """The part of ``image`` inside ``box`` = (x0, y0, x1, y1)."""
    x0, y0, x1, y1 = box
    return image[y0:y1, x0:x1]
