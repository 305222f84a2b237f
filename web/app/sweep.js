// The sweep overlay (#sweep-panel): a result table of `adrc sweep --csv` or
// `--json`, read by the library's own reader (the facade's read_table(): the
// same reader as `adrc merge` and `adrc pareto`), drawn as a scatter of two of
// its number columns, one colour per Γ case, with the current design's cases
// where the columns are metrics it has or paths of its controls (the axes).
import { scatterPlot } from '../plot.js';
import { $, fillSelect } from './dom.js';
import { showError, clearError } from './messages.js';
import { call } from './rpc.js';
import { S, controlsByPath } from './state.js';
import { caseStyles, styleOf } from './view.js';

let sweep = null; // the read_table reply: {columns: [{name, kind}], rows: [{name: value}]}

// A cell as a number: the table's JSON has null for missing and "inf" / "-inf".
const num = (v) => (typeof v === 'number' ? v : v === 'inf' ? Infinity : v === '-inf' ? -Infinity : v === '' || v === null || v === undefined ? NaN : Number(v));

export async function loadSweep(file) {
  const m = await call('read_table', { text: await file.text(), source: file.name }, 'sweep');
  if (m.superseded) return; // a newer file is read
  if (!m.reply.ok) return showError(m.reply.error, m.reply.stage);
  clearError();
  sweep = m.reply;
  const names = sweep.columns.map((c) => c.name);
  const numeric = sweep.columns
    .filter((c) => c.kind === 'number' && sweep.rows.some((r) => Number.isFinite(num(r[c.name]))))
    .map((c) => c.name);
  fillSelect($('sweep-x'), numeric);
  fillSelect($('sweep-y'), numeric);
  // x: the first axis (the column after "point"), y: the IAE.
  const axis = names[1] && names[1] !== 'case' && numeric.includes(names[1]) ? names[1] : null;
  const pick = (list, fallback) => list.find((n) => numeric.includes(n)) || fallback;
  $('sweep-x').value = axis || pick(['max_abs_u', 'int_u2'], numeric[0]);
  $('sweep-y').value = pick(['iae', 'iae[0]'], numeric[1] || numeric[0]);
  $('sweep-info').textContent = `${file.name}: ${sweep.rows.length} rows`;
  drawSweep();
}

// The table shown (the read_table reply), or null.
export const sweepTable = () => sweep;

// The canvas to measure with the others (drawAll), when it is drawn.
export const sweepCanvases = () => (sweep && $('sweep-panel').open ? [$('plot-sweep')] : []);

export function drawSweep() {
  if (!sweep || !$('sweep-panel').open) return;
  const xc = $('sweep-x').value, yc = $('sweep-y').value;
  const styles = S.result ? caseStyles(S.result.reply) : new Map();
  const byCase = new Map();
  for (const r of sweep.rows) {
    const k = r.case ?? '';
    if (!byCase.has(k)) byCase.set(k, { x: [], y: [] });
    byCase.get(k).x.push(num(r[xc]));
    byCase.get(k).y.push(num(r[yc]));
  }
  const sets = [...byCase].map(([k, v]) => ({ ...v, color: styleOf(styles, k).color, shape: 'o', label: k }));
  const legend = sets.map((s) => ({ label: `sweep ${s.label}`, color: s.color, shape: 'o' }));
  // The current design, where the columns are metrics it has or the paths of
  // its controls (a sweep's axes), for the cases the sweep has.
  if (S.result && S.result.reply.metrics) {
    const value = (c, name) => {
      if (controlsByPath.has(name)) return S.set.has(name) ? S.set.get(name) : controlsByPath.get(name).value;
      const m = /^(.*)\[(\d+)\]$/.exec(name);
      const v = m ? c[m[1]] && c[m[1]][+m[2]] : c[name];
      return Array.isArray(v) ? v[0] : v;
    };
    const cur = { x: [], y: [] };
    for (const c of S.result.reply.metrics.cases)
      if ((!S.disturbance || c.disturbance === S.disturbance) && (byCase.has(c.Gamma) || byCase.has('')))
        cur.x.push(num(value(c, xc))), cur.y.push(num(value(c, yc)));
    if (cur.x.some(Number.isFinite) && cur.y.some(Number.isFinite)) {
      sets.push({ ...cur, color: '#000', shape: 'x' });
      legend.push({ label: 'current design', color: '#000', shape: 'x' });
    }
  }
  scatterPlot($('plot-sweep'), { sets, xlabel: xc, ylabel: yc, title: `${yc} against ${xc}`, legend });
}
