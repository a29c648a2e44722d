"""Text written for users speaks of the project only, in whole sentences: no file of the
repository names an issue number (or the people who filed it), and every command's --help
description is complete sentences."""
import contextlib
import importlib
import io
import os
import re
import subprocess

import pytest

from repo_paths import ROOT

# An issue number in any form a person would write it (with or without '#', plural, possessive),
# and the process words of the tracker (see test_the_check_catches_what_it_should).
FORBIDDEN = re.compile(r"\bissues?\s*#?\d+|\bthe lead\b|\blead's\b|\bthe brief\b|"
                       r"\bthe (issue|task)('s|s'| text)\b|\bthis session\b|"
                       r"\b(this|the last|one) run's fixes\b|\bgoal (for .* )?was set\b", re.I)
BINARY = ('.png', '.gif', '.dae', '.pdf', '.jpg')
COMMANDS = ['description.generate', 'tools.meshes', 'tools.gait_figure', 'tools.demo',
            'tools.urdf_visualize', 'bench.speed', 'bench.stepping', 'bench.walk',
            'bench.locomotion', 'bench.walk_ros', 'bench.fall', 'bench.jump', 'bench.tuning',
            'bench.rig', 'gait.ros_mover', 'gazebo.spawn_model', 'control.spawner', 'bench.soak',
            'rl.train', 'bench.rl']


def repository_files():
    out = subprocess.run(['git', 'ls-files', '-co', '--exclude-standard', '-z'], cwd=ROOT,
                         capture_output=True, check=True)
    return [f for f in out.stdout.decode().split('\0')
            if f and not f.endswith(BINARY) and os.path.isfile(os.path.join(ROOT, f))]


def test_no_file_names_an_issue_number():
    found = []
    for name in repository_files():
        with open(os.path.join(ROOT, name), encoding='utf-8', errors='replace') as f:
            for number, line in enumerate(f, 1):
                if FORBIDDEN.search(line):
                    found.append('%s:%d: %s' % (name, number, line.strip()))
    assert not found, 'text that names the tracker instead of the project:\n' + '\n'.join(found)


def test_the_check_catches_what_it_should():
    word = 'issue'
    for text in ('see %s 4' % word, "%s 6's note" % word.title(), '%ss 5 and 6' % word,
                 '%s #12' % word, 'ask the %s' % 'lead', 'as the %s says' % 'brief',
                 'the %s\'s goal' % word, 'the %s text' % word, 'this %s' % 'session',
                 'before this run\'s %s' % 'fixes', 'when the goal %s' % 'was set'):
        assert FORBIDDEN.search(text), text
    for text in ('hop_session', 'an issue with the URDF', 'the leading leg', 'brief pause',
                 'a hop session', 'the task of the controller'):
        assert not FORBIDDEN.search(text), text


def help_text(module):
    mod = importlib.import_module('my_gurdy_description.' + module)
    if hasattr(mod, 'build_parser'):
        return mod.build_parser().format_help()
    main = mod.main
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as done:
        main(['--help'])
    assert done.value.code in (0, None)
    return out.getvalue()


def description(text):
    """The paragraph after argparse's usage lines."""
    paragraphs = [p for p in text.split('\n\n') if p.strip()]
    body = [p for p in paragraphs if not p.startswith(('usage:', 'positional arguments',
                                                        'options:', 'optional arguments'))]
    return ' '.join(body[0].split()) if body else ''


@pytest.mark.parametrize('module', COMMANDS)
def test_help_describes_in_whole_sentences(module):
    text = description(help_text(module))
    assert text, 'no description'
    assert text[0].isupper() or text[0] in '`"', text
    assert text.endswith(('.', '.)')), 'cut mid-sentence: %r' % text
    assert text.count('(') == text.count(')'), 'unbalanced parentheses: %r' % text
