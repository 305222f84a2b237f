// The time plots: output 0, its error, input 0 and the first disturbance
// estimate of each Γ case under the disturbance case shown, the conventional
// case drawn last (on top); with the estimate, the disturbance d(t) applied
// (the facade's trace "d"). The y axes carry the plant's units (units.js).
import { linePlot } from '../plot.js';
import { $, sub } from './dom.js';
import { S } from './state.js';
import { caseStyles, styleOf, PIN_STYLE, shown, conventionalLast } from './view.js';
import { axisLabel, traceUnit } from './units.js';

function traceSeries(reply, styles, key, pinned) {
  const out = [];
  for (const tr of reply.traces || []) {
    if (S.disturbance && tr.disturbance !== S.disturbance) continue;
    if (!tr[key] || !tr[key].length || !shown(tr.Gamma)) continue;
    const s = styleOf(styles, tr.Gamma);
    out.push({ x: tr.t, y: tr[key], ...(pinned ? PIN_STYLE(s) : s), label: pinned ? `${tr.Gamma} (pinned)` : tr.Gamma });
  }
  return out;
}

// The disturbance applied, where it can be read against ê: ê_{n+1} estimates
// the total disturbance in the design's B_f channel (d as it enters there,
// plus the model's error: in the case study d + 0.5 u + the nonlinear part),
// so d is drawn on its axis when the two have the same unit.
function disturbanceSeries(r) {
  const tr = (r.traces || []).find((t) => (!S.disturbance || t.disturbance === S.disturbance) && t.d && t.d.length);
  if (!tr) return { series: [], why: '' };
  const d = traceUnit('d'), e = traceUnit('ehat');
  if (d.unit !== e.unit)
    return { series: [], why: `; d(t) not drawn (in ${d.text}, ê in ${e.text})` };
  return { series: [{ x: tr.t, y: tr.d, color: '#000', width: 1.3, dash: [2, 2], label: 'd(t) applied' }], why: '' };
}

export function drawTraces(r, styles) {
  const n = r.design && r.design.model ? r.design.model.A.length : 0; // the plant's states
  const e = `ê${sub(n + 1)}`;
  const plots = [
    ['plot-y', 'y', 'output y₀(t)', axisLabel('y₀', 'y')],
    ['plot-e', 'e', 'error e₀ = y₀ − v₀', axisLabel('e₀', 'y')],
    ['plot-u', 'u', 'input u₀(t), as applied', axisLabel('u₀', 'u')],
    ['plot-dhat', 'dhat', '', axisLabel(e, 'ehat')],
  ];
  for (const [id, key, title, ylabel] of plots) {
    const series = [];
    if (S.pinned) series.push(...traceSeries(S.pinned.reply, caseStyles(S.pinned.reply), key, true));
    series.push(...conventionalLast(traceSeries(r, styles, key, false), styles, (s) => s.label));
    let t = title;
    if (key === 'dhat') {
      const d = disturbanceSeries(r);
      series.push(...d.series);
      t = `disturbance estimate ${e}${d.series.length ? ', and d(t) applied (black dots)' : d.why}`;
    }
    linePlot($(id), { series, title: t, xlabel: 't [s]', ylabel });
  }
}
