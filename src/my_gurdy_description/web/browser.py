"""A headless Chromium showing a page, for the web view's tests and benchmark.

Runs web/driver/browser.cjs (playwright-core from the web view's npm packages, made by
`make setup`) with Debian's /usr/bin/chromium and a fresh profile folder; no browser is
downloaded. One JSON command a line; see the driver for the commands.
"""
import json
import os
import shutil
import subprocess
import tempfile

from ..errors import GurdyError
from .site import package_root

CHROMIUM = '/usr/bin/chromium'


class Browser:
    """`with Browser() as b: b.open(url); b.eval('1 + 1'); b.screenshot(path)`."""

    def __init__(self, chromium=CHROMIUM, root=None, timeout=120.0):
        root = root or package_root()
        self.driver = os.path.join(root, 'web', 'driver', 'browser.cjs')
        modules = os.path.join(root, 'build', '.web', 'node_modules')
        node = shutil.which('node')
        for what, path in (('node', node), ('chromium', chromium), ('the npm packages', modules)):
            if not path or not os.path.exists(path):
                raise GurdyError('browser: %s not found (make setup installs it)' % what)
        self.profile = tempfile.mkdtemp(prefix='gurdy_chromium_')
        self.timeout = timeout
        self.proc = subprocess.Popen(
            [node, self.driver, chromium, self.profile], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, text=True, bufsize=1,
            env=dict(os.environ, NODE_PATH=modules))

    def call(self, **command):
        if self.proc.poll() is not None:
            raise GurdyError('browser: the driver exited (%s)' % self.proc.returncode)
        self.proc.stdin.write(json.dumps(command) + '\n')
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise GurdyError('browser: the driver exited during %s' % command.get('op'))
        reply = json.loads(line)
        if not reply['ok']:
            raise GurdyError('browser: %s: %s' % (command.get('op'), reply['error']))
        return reply['value']

    def open(self, url, width=960, height=720):
        """Launch chromium on url; returns its version."""
        return self.call(op='open', url=url, width=width, height=height)

    def eval(self, expr):
        return self.call(op='eval', expr=expr)

    def wait(self, expr, timeout=30.0):
        return self.call(op='wait', expr=expr, timeout=int(timeout * 1000))

    def click(self, selector):
        return self.call(op='click', selector=selector)

    def screenshot(self, path):
        return self.call(op='screenshot', path=path)

    def errors(self):
        return self.call(op='errors')

    def close(self):
        if self.proc.poll() is None:
            try:
                self.call(op='close')
                self.proc.stdin.close()
                self.proc.wait(timeout=20)
            except (GurdyError, OSError, subprocess.TimeoutExpired):
                self.proc.kill()
                self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
