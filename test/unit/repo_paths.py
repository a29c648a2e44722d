"""Paths of the checkout the unit tests run in: its root, test/fixtures/, and the course's
script beside the checkout."""
import os

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
FIXTURES = os.path.join(ROOT, 'test', 'fixtures')
COURSE_FIXTURE = os.path.join(FIXTURES, 'gurdy_course.urdf')
# The course's own joint-mover script (third-party, not in this repository): beside the checkout,
# in ../shared/course/ (development and CI have it there).
COURSE_SCRIPT = os.path.join(os.path.dirname(ROOT), 'shared', 'course', 'course_joint_mover.py')
COURSE_SCRIPT_MISSING = ("the course's script ../shared/course/course_joint_mover.py is not beside "
                         'this checkout (%s)' % COURSE_SCRIPT)


def fixture(name):
    """The path of test/fixtures/<name>."""
    return os.path.join(FIXTURES, name)


def read_fixture(name):
    with open(fixture(name), encoding='utf-8') as f:
        return f.read()
