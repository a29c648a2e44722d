"""The package and its commands use rospy and Python as they are: no entry in sys.modules is
faked and nothing inside rospy is replaced or poked (a patched internal breaks on the next
rospy; a module faked away breaks the first code path that needs it)."""
import os
import re

from repo_paths import ROOT

PATTERNS = re.compile(r"sys\.modules(\.setdefault|\[[^\]]+\]\s*=)|"
                      r"rospy\.impl\.\w+\.\w+\s*=|from rospy\.impl import|simtime\._")


def sources():
    for top in ('src', 'scripts', 'compat'):
        for folder, _, files in os.walk(os.path.join(ROOT, top)):
            for name in files:
                path = os.path.join(folder, name)
                if name.endswith('.py') or (os.access(path, os.X_OK) and '.' not in name):
                    yield path


def test_nothing_of_rospy_or_sys_modules_is_patched():
    found = []
    for path in sources():
        with open(path, encoding='utf-8', errors='replace') as f:
            for number, line in enumerate(f, 1):
                if PATTERNS.search(line):
                    found.append('%s:%d: %s' % (os.path.relpath(path, ROOT), number,
                                                line.strip()))
    assert not found, 'patched internals:\n' + '\n'.join(found)


def test_the_check_catches_what_it_should():
    for text in ("sys.modules.setdefault('numpy', None)", "sys.modules['numpy'] = None",
                 'from rospy.impl import init', 'simtime._clock_sub = None'):
        assert PATTERNS.search(text), text
    assert not PATTERNS.search("mod = sys.modules.get('numpy')")
