"""bench/ is the developers' part of the package (benchmarks, the measuring rig, the ROS stepping
driver): the nodes, the simulator and the tools never import it, and it runs no git (an
installed package has no checkout)."""
import os
import re

from repo_paths import ROOT

PACKAGE = os.path.join(ROOT, 'src', 'my_gurdy_description')
IMPORTS_BENCH = re.compile(r'^\s*(?:from\s+(?:my_gurdy_description\.|\.{1,2})bench\b|'
                           r'from\s+\.\.?\s+import\s+bench\b|import\s+my_gurdy_description\.bench\b)')
RUNS_GIT = re.compile(r"""['"]git['"]""")


def modules(top):
    for folder, _, files in os.walk(top):
        for name in files:
            if name.endswith('.py'):
                yield os.path.join(folder, name)


def matching(pattern, paths):
    found = []
    for path in paths:
        with open(path, encoding='utf-8') as f:
            for number, line in enumerate(f, 1):
                if pattern.search(line.split('#', 1)[0]):
                    found.append('%s:%d: %s' % (os.path.relpath(path, ROOT), number, line.strip()))
    return found


def test_nothing_outside_bench_imports_it():
    bench = os.path.join(PACKAGE, 'bench') + os.sep
    paths = [p for p in modules(PACKAGE) if not p.startswith(bench)]
    paths += list(modules(os.path.join(ROOT, 'scripts'))) + list(modules(os.path.join(ROOT, 'compat')))
    found = matching(IMPORTS_BENCH, paths)
    assert not found, 'the package imports its developer part:\n' + '\n'.join(found)


def test_the_package_runs_no_git():
    found = matching(RUNS_GIT, modules(PACKAGE))
    assert not found, 'git needed by the package:\n' + '\n'.join(found)


def test_the_checks_catch_what_they_should():
    for text in ('from ..bench.rig import GurdyRig', 'from my_gurdy_description.bench import walk',
                 '    from .bench import speed', 'import my_gurdy_description.bench.soak'):
        assert IMPORTS_BENCH.search(text), text
    assert not IMPORTS_BENCH.search('from ..benchmarks_are_elsewhere import x')
    assert RUNS_GIT.search("subprocess.run(['git', 'archive', sha])")
