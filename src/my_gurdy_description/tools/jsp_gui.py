"""joint_state_publisher_gui that works on Debian 12 (Python 3.11, PyQt5 5.15).

Debian's joint_state_publisher_gui 1.15.1 passes floats to ``QSlider.setValue`` (``RANGE/2`` and
``valueToSlider``); PyQt5 under Python >= 3.10 no longer converts them, so the program dies at start
with ``TypeError: setValue(self, a0: int): argument 1 has unexpected type 'float'``.

:func:`patch` swaps the module's ``QSlider`` for a subclass that rounds the value to an int, and
:func:`main` then runs Debian's own program unchanged (same node name, parameters and arguments).
No system file is edited.
"""
import runpy

from my_gurdy_description.errors import GurdyError

UPSTREAM_PACKAGE = 'joint_state_publisher_gui'
UPSTREAM_NODE = 'joint_state_publisher_gui'


def int_slider_class(qslider):
    """A QSlider subclass whose setValue accepts floats (rounded to the nearest int)."""

    class IntSlider(qslider):
        """QSlider that rounds float values, as Qt did under older PyQt/Python."""

        def setValue(self, value):  # noqa: N802 (Qt's name)
            super().setValue(int(round(value)))

    return IntSlider


def patch():
    """Make the upstream GUI module use the rounding slider. Returns the patched module."""
    import joint_state_publisher_gui as upstream  # the Debian module, imported only when used

    if not getattr(upstream.QSlider, 'gurdy_rounds_floats', False):
        upstream.QSlider = int_slider_class(upstream.QSlider)
        upstream.QSlider.gurdy_rounds_floats = True
    return upstream


def upstream_executable():
    """Path of Debian's joint_state_publisher_gui program."""
    import roslib.packages

    try:
        paths = roslib.packages.find_node(UPSTREAM_PACKAGE, UPSTREAM_NODE)
    except roslib.packages.ROSPkgException as exc:
        raise GurdyError('joint_state_publisher_gui is not installed: %s' % exc) from exc
    if not paths:
        raise GurdyError('joint_state_publisher_gui: no %s program in package %s'
                         % (UPSTREAM_NODE, UPSTREAM_PACKAGE))
    return paths[0]


def main():
    """Patch, then run the upstream program as __main__ (it reads sys.argv itself)."""
    path = upstream_executable()
    patch()
    runpy.run_path(path, run_name='__main__')
