// The live plot of one model's joint positions over sim time (uPlot).
import uPlot from 'uplot';

const COLOURS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
  '#7f7f7f', '#bcbd22', '#17becf'];

export class JointPlot {
  // container: the plot's element; panel: the element whose size the plot fills (with the
  // legend below the plot)
  constructor(container, panel, windowSeconds = 10) {
    this.container = container;
    this.panel = panel;
    this.window = windowSeconds;
    this.plot = null;
    this.model = null;
    this.joints = [];
    this.data = [[]];
    this.dirty = false;
  }

  // show `model` (its name and joint names); the history starts afresh
  show(model, joints) {
    if (this.plot && model === this.model && joints.join() === this.joints.join()) return;
    this.model = model;
    this.joints = joints;
    this.data = [[], ...joints.map(() => [])];
    if (this.plot) this.plot.destroy();
    const series = [{ label: 't' },
      ...joints.map((j, k) => ({ label: j, stroke: COLOURS[k % COLOURS.length], width: 1.5 }))];
    this.plot = new uPlot({
      ...this.size(), series,
      scales: { x: { time: false } },
      axes: [{}, { size: 64 }],          // room for a minus sign and four decimals
      legend: { live: true },
    }, this.data, this.container);
    this.resize();    // now that the legend's height is known
  }

  size() {
    const legend = this.plot ? this.plot.root.querySelector('.u-legend')?.offsetHeight || 0 : 24;
    const free = this.panel.getBoundingClientRect().bottom - this.container.getBoundingClientRect().top;
    return { width: Math.max(200, this.panel.clientWidth - 16), height: Math.max(60, free - legend - 8) };
  }

  // fit the panel (checked on each draw: the layout settles after the plot is made)
  resize() {
    if (!this.plot) return;
    const s = this.size();
    if (Math.abs(s.width - this.plot.width) > 1 || Math.abs(s.height - this.plot.height) > 1) this.plot.setSize(s);
  }

  // one sample: sim time and the joint values (in this.joints order); time going back (a reset)
  // starts the history again
  add(t, values) {
    let x = this.data[0];
    if (x.length && t < x[x.length - 1]) {
      this.data = [[], ...this.joints.map(() => [])];
      x = this.data[0];
    }
    if (x.length && t === x[x.length - 1]) return;
    this.data[0].push(t);
    values.forEach((v, k) => this.data[k + 1].push(v));
    let drop = 0;
    while (drop < this.data[0].length && this.data[0][drop] < t - this.window) drop += 1;
    if (drop) this.data = this.data.map((s) => s.slice(drop));
    this.dirty = true;
  }

  points() { return this.data[0].length; }

  draw() {
    this.resize();
    if (this.plot && this.dirty) {
      this.plot.setData(this.data);
      this.dirty = false;
    }
  }
}
