// The live view: the server's event stream drives the 3D scene and the joint plot; the buttons
// call the /gazebo services through the server. `window.gurdyView` lets a test or a console read
// what is shown (sim time, frame rate, latency).
import 'uplot/dist/uPlot.min.css';
import './view.css';
import { SceneView } from './scene.js';
import { JointPlot } from './plot.js';
import { Meter, wallNow } from './meter.js';

const $ = (id) => document.getElementById(id);
const view = new SceneView($('scene'));
const plot = new JointPlot($('plot'), $('plot-panel'), 10);
const meter = new Meter();
let scene = null;       // last scene message
let state = null;       // newest state message of the current scene
let shown = null;       // the state drawn last
let stepAvailable = false;
let connected = false;
const rtfWindow = [];   // [wall, sim] of recent states

function plotModelChanged() {
  const name = $('plot-model').value;
  const m = scene?.models.find((x) => x.name === name);
  if (m) plot.show(m.name, m.joints);
}

function onScene(msg) {
  scene = msg;
  state = null;
  stepAvailable = msg.step;
  view.setScene(msg);
  const select = $('plot-model');
  const previous = select.value;
  select.replaceChildren(...msg.models.map((m) => new Option(m.name, m.name)));
  if (msg.models.some((m) => m.name === previous)) select.value = previous;
  else select.value = (msg.models.find((m) => m.joints.length) || msg.models[0] || {}).name || '';
  plotModelChanged();
  updateButtons();
}

function onState(msg) {
  if (!scene || msg.v !== scene.version) return;
  state = msg;
  meter.state();
  rtfWindow.push([msg.w, msg.t]);
  while (rtfWindow.length > 2 && rtfWindow[0][0] < msg.w - 1.0) rtfWindow.shift();
  const i = scene.models.findIndex((m) => m.name === plot.model);
  if (i >= 0) plot.add(msg.t, msg.m[i].slice(7));
  updateButtons();
}

function updateButtons() {
  const paused = state ? state.paused : false;
  $('play').classList.toggle('active', !paused);
  $('pause').classList.toggle('active', paused);
  $('step').disabled = !(stepAvailable && paused);
  $('step').title = stepAvailable ? '/gazebo/step_physics: advance the paused world by N physics steps'
    : 'the simulator has no /gazebo/step_physics service';
}

async function control(action, extra = {}) {
  $('message').textContent = '';
  try {
    const reply = await fetch('/api/control', {
      method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ action, ...extra }),
    });
    const body = await reply.json();
    if (!body.ok) $('message').textContent = body.message;
    return body;
  } catch (e) {
    $('message').textContent = `no answer from the server (${e})`;
    return { ok: false, message: String(e) };
  }
}

$('play').onclick = () => control('play');
$('pause').onclick = () => control('pause');
$('reset').onclick = () => control('reset');
$('step').onclick = () => control('step', { steps: Number($('steps').value) });
$('plot-model').onchange = plotModelChanged;

const stream = new EventSource('/api/stream');
stream.addEventListener('scene', (e) => onScene(JSON.parse(e.data)));
stream.addEventListener('state', (e) => onState(JSON.parse(e.data)));
stream.onopen = () => { connected = true; };
stream.onerror = () => { connected = false; };

let lastStatus = 0;
function statusLine(r) {
  if (!connected && !state) return 'connecting...';
  if (!state) return 'waiting for the simulation';
  let rtf = '';
  if (rtfWindow.length > 1) {
    const [w0, t0] = rtfWindow[0];
    const [w1, t1] = rtfWindow[rtfWindow.length - 1];
    if (w1 > w0) rtf = ` | real-time factor ${((t1 - t0) / (w1 - w0)).toFixed(2)}`;
  }
  const lat = r.latency_ms.mean === null ? '' : ` | ${r.latency_ms.mean.toFixed(0)} ms behind`;
  return `sim ${state.t.toFixed(3)} s | ${state.paused ? 'paused' : 'running'}${rtf} | ` +
    `${r.fps.toFixed(0)} fps${lat}${connected ? '' : ' | reconnecting'}`;
}

let statusMeter = new Meter();
let frames = 0;     // frames drawn since the page opened
function frame() {
  requestAnimationFrame(frame);
  if (state && state !== shown) {
    view.apply(state);
    shown = state;
  }
  if ($('follow').checked) view.follow($('plot-model').value);
  view.render();
  frames += 1;
  meter.frame(shown ? shown.w : undefined);
  statusMeter.frame(shown ? shown.w : undefined);
  const now = wallNow();
  if (now - lastStatus > 0.1) {
    plot.draw();
    lastStatus = now;
  }
  const recent = statusMeter.report();
  if (recent.seconds > 1) {
    $('status').textContent = statusLine(recent);
    statusMeter = new Meter();
  }
}
requestAnimationFrame(frame);

// For tests and the console: what the page shows now.
window.gurdyView = {
  view, plot,
  get frames() { return frames; },
  get ready() { return view.loaded && shown !== null; },
  get simTime() { return shown ? shown.t : null; },
  get paused() { return shown ? shown.paused : null; },
  get models() { return view.order.slice(); },
  get sceneVersion() { return scene ? scene.version : null; },
  get stepAvailable() { return stepAvailable; },
  meshErrors() { return [...view.models.values()].flatMap((m) => m.errors); },
  plotPoints() { return plot.points(); },
  plotJoints() { return plot.joints.slice(); },
  setModelsVisible(v) { view.setModelsVisible(v); },
  resetStats() { meter.reset(); },
  stats() { return { ...meter.report(), renderer: view.gl.name, antialias: view.antialias, scale: view.scale }; },
};
