"""The package and its commands use rospy and Python as they are: no entry in sys.modules is
faked and nothing inside rospy is replaced or poked (a patched internal breaks on the next
rospy; a module faked away breaks the first code path that needs it), but for the places listed
in KNOWN (ros_util.leave_clock: rospy has no call to leave /clock)."""
import os
import re

from repo_paths import ROOT, package_sources

PATTERNS = re.compile(r"sys\.modules(\.setdefault|\[[^\]]+\]\s*=)|"
                      r"rospy\.impl\.\w+\.\w+\s*=|from rospy\.impl(\.\w+)* import|"
                      r"import rospy\.impl|simtime\._|get_registration_listeners|RegManager")


# the places that reach into rospy where it has no public call, each with its reason beside it
KNOWN = {('src/my_gurdy_description/ros_util.py', 'from rospy.impl import simtime'),
         ('src/my_gurdy_description/ros_util.py', 'simtime._clock_sub = None')}


def test_nothing_of_rospy_or_sys_modules_is_patched():
    found = []
    for rel in package_sources():
        with open(os.path.join(ROOT, rel), encoding='utf-8', errors='replace') as f:
            for number, line in enumerate(f, 1):
                if PATTERNS.search(line) and (rel, line.strip()) not in KNOWN:
                    found.append('%s:%d: %s' % (rel, number, line.strip()))
    assert not found, 'patched internals:\n' + '\n'.join(found)


def test_the_check_catches_what_it_should():
    for text in ("sys.modules.setdefault('numpy', None)", "sys.modules['numpy'] = None",
                 'from rospy.impl import init', 'simtime._clock_sub = None',
                 'from rospy.impl.registration import RegManager, get_registration_listeners',
                 'import rospy.impl.registration'):
        assert PATTERNS.search(text), text
    assert not PATTERNS.search("mod = sys.modules.get('numpy')")
