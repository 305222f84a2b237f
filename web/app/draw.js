// Drawing a result: every plot, the legend and the metric table from the last
// good reply (and the pinned one), and the empty frames before the first.
import { linePlot, polePlot, prepare } from '../plot.js';
import { $ } from './dom.js';
import { S } from './state.js';
import { PLOTS, caseStyles } from './view.js';
import { drawTraces } from './traces.js';
import { drawLoops } from './loops.js';
import { drawMetrics } from './metric_table.js';
import { drawSweep, sweepCanvases } from './sweep.js';

export function drawAll() {
  const r = S.result.reply;
  prepare(PLOTS.map($).concat(sweepCanvases()));
  const styles = caseStyles(r);
  drawLegend(styles);
  drawTraces(r, styles);
  drawLoops(r, styles);
  drawMetrics(r, styles);
  drawSweep();
}

// The cases' keys, each a toggle: a click hides the case's curves and poles
// in every plot (S.hidden), another shows them again.
function drawLegend(styles) {
  const items = [];
  for (const [name, s] of styles) {
    const el = document.createElement('button');
    el.className = 'key';
    el.dataset.case = name;
    el.setAttribute('aria-pressed', String(!S.hidden.has(name)));
    el.title = `${S.hidden.has(name) ? 'Show' : 'Hide'} ${name} in the plots`;
    el.innerHTML = `<svg width="26" height="10"><line x1="1" y1="5" x2="25" y2="5" stroke="${s.color}" stroke-width="${s.width}" stroke-dasharray="${s.dash.join(' ')}"/></svg>`;
    el.append(document.createTextNode(name + (s.conventional && name !== 'conventional' ? ' (conventional)' : '')));
    el.addEventListener('click', () => {
      if (S.hidden.has(name)) S.hidden.delete(name);
      else S.hidden.add(name);
      drawAll();
    });
    items.push(el);
  }
  if (S.pinned) {
    const el = document.createElement('span');
    el.className = 'key pinned';
    el.innerHTML = `<svg width="26" height="10"><line x1="1" y1="5" x2="25" y2="5" stroke="#555" stroke-width="2" stroke-dasharray="2 3" opacity="0.6"/></svg>`;
    el.append(document.createTextNode('pinned (dotted, ○)'));
    el.title = S.pinned.label;
    items.push(el);
  }
  $('legend').replaceChildren(...items);
}

// Empty frames while the first result is computed (this also sets up the
// canvases and fonts off the critical path: the worker is busy meanwhile).
export function drawFrames() {
  prepare(PLOTS.map($));
  const titles = { 'plot-y': 'output y₀(t)', 'plot-e': 'error e₀ = y₀ − v₀', 'plot-u': 'input u₀(t)', 'plot-dhat': 'disturbance estimate', 'plot-mag': '|L| [dB]', 'plot-phase': 'phase of L [deg]' };
  for (const id of PLOTS.slice(0, 6))
    linePlot($(id), { series: [{ x: [1, 10], y: [0, 0], color: 'transparent' }], title: titles[id] + ' — computing…', logx: id === 'plot-mag' || id === 'plot-phase' });
  polePlot($('plot-poles'), { sets: [], unitCircle: true, title: 'closed-loop poles' });
}
