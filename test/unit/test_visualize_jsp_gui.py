"""The joint_state_publisher_gui patch, on Qt's offscreen platform (no X, no ROS master): Debian's
GUI class crashes on float slider values unpatched and works patched, with upstream behaviour."""
import os

import pytest

os.environ.setdefault('QT_QPA_PLATFORM', 'offscreen')

from python_qt_binding.QtWidgets import QApplication, QSlider  # noqa: E402

from my_gurdy_description.tools import jsp_gui  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


@pytest.fixture(scope='module')
def app():
    return QApplication.instance() or QApplication(['test'])


class FakeJsp:
    """The part of joint_state_publisher.JointStatePublisher the GUI uses."""

    def __init__(self):
        self.joint_list = ['hip', 'knee', 'stuck']
        self.free_joints = {
            'hip': {'min': -1.55, 'max': 0.0, 'zero': 0.0, 'position': 0.0},
            'knee': {'min': -2.9, 'max': 1.5708, 'zero': 0.0, 'position': 0.0},
            'stuck': {'min': 0.3, 'max': 0.3, 'zero': 0.3, 'position': 0.3},
        }

    def set_source_update_cb(self, callback):
        self.callback = callback


def test_debian_gui_crashes_on_floats_without_the_patch(app):
    """The bug the wrapper exists for (if this fails, Debian fixed it and the patch can go)."""
    with pytest.raises(TypeError):
        QSlider().setValue(5000.0)


def test_patched_gui_builds_and_moves_sliders(app):
    upstream = jsp_gui.patch()
    assert jsp_gui.patch() is upstream and upstream.QSlider.gurdy_rounds_floats  # idempotent
    gui = upstream.JointStatePublisherGui('test', FakeJsp())
    assert sorted(gui.joint_map) == ['hip', 'knee']  # as upstream: a joint with min == max gets none
    knee = gui.joint_map['knee']
    assert knee['slider'].value() == round(2.9 / (2.9 + 1.5708) * upstream.RANGE)
    assert knee['joint']['position'] == pytest.approx(0.0, abs=1e-3)
    gui.randomize()
    for info in gui.joint_map.values():
        joint = info['joint']
        assert joint['min'] <= joint['position'] <= joint['max']
        assert info['display'].text() == '%.2f' % joint['position']
    gui.center()
    assert gui.joint_map['hip']['joint']['position'] == pytest.approx(0.0, abs=1e-3)
    gui.jsp.free_joints['hip']['position'] = -0.5  # an external update (source_list)
    gui.update_sliders()
    assert gui.joint_map['hip']['joint']['position'] == pytest.approx(-0.5, abs=1e-3)


def test_upstream_program_is_found():
    path = jsp_gui.upstream_executable()
    assert os.path.basename(path) == 'joint_state_publisher_gui' and os.access(path, os.X_OK)


def test_wrapper_script_is_an_executable_python3_script():
    script = os.path.join(ROOT, 'scripts', 'joint_state_publisher_gui')
    assert os.access(script, os.X_OK)
    with open(script) as stream:
        assert stream.readline().strip() == '#!/usr/bin/env python3'

