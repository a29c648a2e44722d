// Drives Debian's chromium (headless, software rendering) with playwright-core for the web
// view's tests and benchmark. Reads one JSON command a line on stdin, answers one JSON line on
// stdout: {"ok": true, "value": ...} or {"ok": false, "error": "..."}.
//   {"op": "open", "url": U, "width": W, "height": H}
//   {"op": "goto", "url": U}                          another page in the same browser
//   {"op": "eval", "expr": "JS expression"}            value of the expression (awaited)
//   {"op": "wait", "expr": "JS expression", "timeout": ms}   until it is truthy; its value
//   {"op": "click", "selector": S}
//   {"op": "screenshot", "path": P}                    PNG of the viewport
//   {"op": "errors"}                                   page errors and console errors so far
//   {"op": "close"}
// Arguments: the chromium executable, a fresh profile folder (--user-data-dir), and `gpu` to
// leave out --disable-gpu (chromium then composites with its own software GPU, SwiftShader).
const readline = require('readline');
const { chromium } = require('playwright-core');

const [executablePath, userDataDir, gpu] = process.argv.slice(2);
const FLAGS = ['--headless', '--no-sandbox', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  ...(gpu === 'gpu' ? [] : ['--disable-gpu'])];

let context = null;
let page = null;
const errors = [];

async function handle(cmd) {
  switch (cmd.op) {
    case 'open': {
      context = await chromium.launchPersistentContext(userDataDir, {
        executablePath, headless: true, args: FLAGS,
        viewport: { width: cmd.width || 960, height: cmd.height || 720 },
      });
      page = context.pages()[0] || await context.newPage();
      page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
      page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
      await page.goto(cmd.url, { waitUntil: 'load' });
      return await context.browser()?.version() ?? null;
    }
    case 'goto':
      await page.goto(cmd.url, { waitUntil: 'load' });
      return null;
    case 'eval':
      return await page.evaluate(cmd.expr);
    case 'wait': {
      const handleJs = await page.waitForFunction(cmd.expr, null,
        { timeout: cmd.timeout || 30000, polling: 20 });
      return await handleJs.jsonValue();
    }
    case 'click':
      await page.click(cmd.selector);
      return null;
    case 'screenshot':
      await page.screenshot({ path: cmd.path });
      return cmd.path;
    case 'errors':
      return errors.slice();
    case 'close':
      if (context) await context.close();
      context = null;
      return null;
    default:
      throw new Error(`unknown op ${cmd.op}`);
  }
}

const lines = readline.createInterface({ input: process.stdin });
let queue = Promise.resolve();
lines.on('line', (line) => {
  queue = queue.then(async () => {
    let reply;
    try {
      const value = await handle(JSON.parse(line));
      reply = { ok: true, value: value === undefined ? null : value };
    } catch (e) {
      reply = { ok: false, error: String(e && e.message ? e.message.split('\n')[0] : e) };
    }
    process.stdout.write(JSON.stringify(reply) + '\n');
  });
});
lines.on('close', () => { queue.then(async () => { if (context) await context.close(); }); });
