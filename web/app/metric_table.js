// The metric table (#metrics): one row per Γ case of the disturbance case
// shown, the columns of columns.js, and under each value its change from the
// pinned design's.
import { fmt } from '../plot.js';
import { $, esc } from './dom.js';
import { S } from './state.js';
import { styleOf, loopKind, analysisOf } from './view.js';
import { tableColumns } from './columns.js';

const SAME = 1e-12; // a relative change below this shows no diff

function diffCell(v, p) {
  if (p === undefined || p === null || v === null || v === undefined) return '';
  const rel = p !== 0 ? (v - p) / Math.abs(p) : v === 0 ? 0 : null;
  if (rel !== null && Math.abs(rel) < SAME) return '';
  const d = rel === null ? 'Δ' : `${rel >= 0 ? '+' : '−'}${fmt(Math.abs(100 * rel), 3)}%`;
  return `<small class="diff ${rel < 0 ? 'down' : rel > 0 ? 'up' : ''}" title="pinned: ${p}">${d}</small>`;
}

// Under a persistent disturbance (controls()' "persistent": a sine or noise
// term) the error never stays in its band: the settling column is left out,
// and the note below the table says why.
function shownColumns() {
  const persistent = S.disturbance && ((S.doc && S.doc.info.persistent) || []).includes(S.disturbance);
  const all = tableColumns();
  const out = persistent ? all.filter((k) => k.name !== 'settling_time') : all;
  const left = all.find((k) => k.name === 'settling_time');
  $('table-note').textContent = persistent && left
    ? `${left.head} is left out under "${S.disturbance}": a persistent disturbance (a sine or noise term) keeps |e| moving to the end, so it never stays within its settling band.`
    : '';
  return out;
}

export function drawMetrics(r, styles) {
  const table = $('metrics');
  const columns = shownColumns();
  const cases = ((r.metrics && r.metrics.cases) || []).filter((c) => !S.disturbance || c.disturbance === S.disturbance);
  const kind = loopKind(r);
  const analysis = analysisOf(r);
  const pinned = S.pinned ? { cases: (S.pinned.reply.metrics && S.pinned.reply.metrics.cases) || [], analysis: analysisOf(S.pinned.reply) } : null;
  const head = `<th title="metrics of output 0 and input 0">Γ case</th>` +
    columns.map((k) => `<th title="${esc(k.title)}" data-column="${esc(k.name)}">${esc(k.head)}<small class="unit">${esc(k.unit || '\u00a0')}</small></th>`).join('');
  let html = `<thead><tr>${head}</tr></thead><tbody>`;
  for (const c of cases) {
    const s = styleOf(styles, c.Gamma);
    const a = analysis.get(c.Gamma);
    const row = { c, a, kind };
    const pc = pinned && pinned.cases.find((p) => p.Gamma === c.Gamma && p.disturbance === c.disturbance);
    const pin = pc && { c: pc, a: pinned.analysis.get(c.Gamma), kind };
    const unstable = a && ((a.sampled && a.sampled.stable === false) || (a.continuous && a.continuous.stable === false));
    html += `<tr class="${unstable ? 'bad' : ''}"><td class="case"><i style="background:${s.color}"></i>${esc(c.Gamma)}</td>`;
    for (const k of columns) {
      const v = k.value(row);
      let inner = k.text(v, row);
      if (pin && k.diff) inner += diffCell(v, k.value(pin));
      html += `<td title="${esc(k.cellTitle(v))}">${inner}</td>`;
    }
    html += '</tr>';
  }
  if (!cases.length) html += `<tr><td colspan="${columns.length + 1}">no [simulation] table: no metrics</td></tr>`;
  table.innerHTML = html + '</tbody>';
  table.dataset.rev = S.good;
  $('pin-info').textContent = S.pinned
    ? `Pinned: ${S.pinned.label}. The % after a value is its change from the pinned design's (in its title).`
    : '';
}
