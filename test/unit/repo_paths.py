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


def package_sources():
    """Paths (from ROOT) of the package's Python sources: src/, scripts/, compat/ (a script is
    an executable file without a dot in its name)."""
    for top in ('src', 'scripts', 'compat'):
        for folder, _, files in os.walk(os.path.join(ROOT, top)):
            for name in files:
                path = os.path.join(folder, name)
                if name.endswith('.py') or (os.access(path, os.X_OK) and '.' not in name):
                    yield os.path.relpath(path, ROOT)


def fixture(name):
    """The path of test/fixtures/<name>."""
    return os.path.join(FIXTURES, name)


def read_fixture(name):
    with open(fixture(name), encoding='utf-8') as f:
        return f.read()


def assert_one_line_error(proc, code, prefix, *words):
    """A command failed as the tools should: exit `code`, one line on stderr starting with
    `prefix` and holding every word, no traceback."""
    assert proc.returncode == code, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(prefix), proc.stderr
    assert 'Traceback' not in proc.stderr
    for word in words:
        assert word in lines[0], lines[0]
