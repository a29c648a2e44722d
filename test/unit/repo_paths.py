"""Paths of the checkout the unit tests run in: its root and test/fixtures/."""
import os

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
FIXTURES = os.path.join(ROOT, 'test', 'fixtures')
COURSE_FIXTURE = os.path.join(FIXTURES, 'gurdy_course.urdf')


def fixture(name):
    """The path of test/fixtures/<name>."""
    return os.path.join(FIXTURES, name)


def read_fixture(name):
    with open(fixture(name), encoding='utf-8') as f:
        return f.read()
