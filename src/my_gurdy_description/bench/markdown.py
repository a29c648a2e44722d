"""A benchmark's printed report, also written as a Markdown page (`--write FILE`): the command
that printed it, when, on what machine, and the lines as printed. docs/benchmarks.md and
docs/reliability.md are such pages."""
import contextlib
import datetime
import io
import os
import platform
import sys


class _Tee(io.TextIOBase):
    def __init__(self, out):
        self.out, self.lines = out, io.StringIO()

    def write(self, text):
        self.lines.write(text)
        return self.out.write(text)

    def flush(self):
        self.out.flush()


def page(title, command, text, load):
    """The Markdown page of a report; `load`: the load averages before it ran."""
    when = datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')
    machine = '%s, %d cores, Python %s' % (platform.machine(), os.cpu_count() or 0,
                                          platform.python_version())
    return ('# %s\n\nRegenerate with `%s`. This run: %s, %s (load average before it: %s).\n\n'
            '```\n%s```\n' % (title, command, when, machine,
                              ' '.join('%.1f' % v for v in load), text))


@contextlib.contextmanager
def written(path, title, command):
    """Print as usual inside the block; with `path`, also write what was printed as a page
    (a failure to write is one line on stderr, the report stands)."""
    if not path:
        yield
        return
    load = os.getloadavg()
    tee = _Tee(sys.stdout)
    with contextlib.redirect_stdout(tee):
        yield
    text = page(title, command, tee.lines.getvalue(), load)
    try:
        with open(path, 'w', encoding='utf-8') as f:
            f.write(text)
    except OSError as exc:
        print('cannot write %s: %s' % (path, exc.strerror or exc), file=sys.stderr)
