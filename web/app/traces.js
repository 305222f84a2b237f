// The time plots: output 0, its error, input 0 and the first disturbance
// estimate of each Γ case under the disturbance case shown.
import { linePlot } from '../plot.js';
import { $, sub } from './dom.js';
import { S } from './state.js';
import { caseStyles, styleOf, PIN_STYLE } from './view.js';

function traceSeries(reply, styles, key, pinned) {
  const out = [];
  for (const tr of reply.traces || []) {
    if (S.disturbance && tr.disturbance !== S.disturbance) continue;
    if (!tr[key] || !tr[key].length) continue;
    const s = styleOf(styles, tr.Gamma);
    out.push({ x: tr.t, y: tr[key], ...(pinned ? PIN_STYLE(s) : s), label: tr.Gamma });
  }
  return out;
}

export function drawTraces(r, styles) {
  const n = r.design && r.design.model ? r.design.model.A.length : 0; // the plant's states
  const plots = [
    ['plot-y', 'y', 'output y₀(t)'],
    ['plot-e', 'e', 'error e₀ = y₀ − v₀'],
    ['plot-u', 'u', 'input u₀(t)'],
    ['plot-dhat', 'dhat', `disturbance estimate ê${sub(n + 1)} (the ESO's state n+1)`],
  ];
  for (const [id, key, title] of plots) {
    const series = [];
    if (S.pinned) series.push(...traceSeries(S.pinned.reply, caseStyles(S.pinned.reply), key, true));
    // the conventional case first, so the others draw over it
    const cur = traceSeries(r, styles, key, false);
    cur.sort((a, b) => (styleOf(styles, b.label).conventional ? 1 : 0) - (styleOf(styles, a.label).conventional ? 1 : 0));
    series.push(...cur);
    linePlot($(id), { series, title, xlabel: 't [s]', ylabel: '' });
  }
}
