"""A headless Chromium showing a page, for the web view's tests and benchmark.

Runs web/driver/browser.cjs with playwright-core (an npm package of the checkout's
build/.web/node_modules, installed by `make setup`) and Debian's /usr/bin/chromium with a fresh
profile folder; no browser is downloaded. One JSON command a line; see the driver for them.
"""
import json
import os
import shutil
import subprocess
import tempfile

from ..errors import GurdyError
from ..resources import resource

CHROMIUM = '/usr/bin/chromium'


class Browser:
    """`with Browser() as b: b.open(url); b.eval('1 + 1'); b.screenshot(path)`."""

    RAF_RATE = ('new Promise((done) => { let n = 0; const t0 = performance.now(); '
                'const f = () => { n += 1; if (performance.now() - t0 < %d) requestAnimationFrame(f); '
                'else done(1000 * n / (performance.now() - t0)); }; requestAnimationFrame(f); })')

    def __init__(self, chromium=CHROMIUM, disable_gpu=True):
        web = os.path.realpath(resource('web'))
        self.driver = os.path.join(web, 'driver', 'browser.cjs')
        modules = os.path.join(os.path.dirname(web), 'build', '.web', 'node_modules')
        node = shutil.which('node')
        for what, path in (('node', node), ('chromium', chromium), ('the npm packages', modules)):
            if not path or not os.path.exists(path):
                raise GurdyError('browser: %s not found (make setup installs it)' % what)
        self.profile = tempfile.mkdtemp(prefix='gurdy_chromium_')
        self.proc = subprocess.Popen(
            [node, self.driver, chromium, self.profile, '' if disable_gpu else 'gpu'],
            stdin=subprocess.PIPE,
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

    def goto(self, url):
        return self.call(op='goto', url=url)

    def eval(self, expr):
        return self.call(op='eval', expr=expr)

    def wait(self, expr, timeout=30.0):
        return self.call(op='wait', expr=expr, timeout=int(timeout * 1000))

    def frame_rate(self, seconds=2.0):
        """Animation frames per second the browser gives the current page."""
        return self.eval(self.RAF_RATE % int(seconds * 1000))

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
