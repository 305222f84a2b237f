// The loop plots: the Bode plot of the loop broken at input 1 (the facade's
// "loops" columns) with the analysis's margins marked, the closed-loop poles,
// and the slowest mode / largest spectral radius line (#slowest).
import { linePlot, polePlot, fmt } from '../plot.js';
import { $, esc } from './dom.js';
import { S } from './state.js';
import { caseStyles, styleOf, PIN_STYLE, loopKind, analysisOf, partOf, shown, conventionalLast } from './view.js';

const col = (loop, ch, what) => {
  const c = loop.columns;
  if (what === 'mag') return c['|L| [1]'] || c[`|l_${ch + 1}| [1]`];
  return c['phase L [deg]'] || c[`phase l_${ch + 1} [deg]`];
};
const db = (a) => (a || []).map((v) => (v > 0 ? 20 * Math.log10(v) : null));

// Interpolated (log-frequency) value of a curve at w, to place the PM mark on the curve.
function at(ws, ys, w) {
  for (let i = 1; i < ws.length; ++i)
    if (ws[i - 1] <= w && w <= ws[i] && ys[i - 1] !== null && ys[i] !== null) {
      const f = Math.log(w / ws[i - 1]) / Math.log(ws[i] / ws[i - 1]);
      return ys[i - 1] + f * (ys[i] - ys[i - 1]);
    }
  return null;
}

// The Bode plot's view: the magnitude autoscaled to every curve and mark
// (20 or 40 dB steps), so that none leaves the plot (|L| of the case study
// spans −144 .. +153 dB over the library's frequency range), clipped only
// beyond ±DB_CLIP, where a gain heads to ±∞ (an integrator at ω → 0, a zero
// on the frequency axis); the note says what is clipped.
const DB_CLIP = 300;
function bodeView(series, marks) {
  let a = Infinity, b = -Infinity;
  for (const s of series) for (const v of s.y) if (v !== null && Number.isFinite(v)) a = Math.min(a, v), b = Math.max(b, v);
  for (const m of marks) a = Math.min(a, m.y0, m.y1), b = Math.max(b, m.y0, m.y1);
  if (a === Infinity) return {};
  const notes = [];
  if (a < -DB_CLIP) notes.push(`|L| < −${DB_CLIP} dB clipped`);
  if (b > DB_CLIP) notes.push(`|L| > ${DB_CLIP} dB clipped`);
  a = Math.max(a, -DB_CLIP);
  b = Math.min(b, DB_CLIP);
  const step = b - a > 160 ? 40 : 20;
  const lo = Math.floor(a / step) * step, hi = Math.ceil(b / step) * step;
  return { yrange: [lo - (lo === a ? step / 4 : 0), hi + (hi === b ? step / 4 : 0)], note: notes.join('; ') };
}

export function drawLoops(r, styles) {
  const kind = loopKind(r);
  const ch = 0; // the loop broken at input 1
  const analysis = analysisOf(r);
  const magS = [], phS = [], magMarks = [], phMarks = [];
  const addLoops = (reply, sty, pinned) => {
    for (const loop of conventionalLast(reply.loops || [], sty, (l) => l.case)) {
      if (loop.kind !== kind || !shown(loop.case)) continue;
      const s = styleOf(sty, loop.case);
      const st = pinned ? PIN_STYLE(s) : s;
      const w = loop.columns['w [rad/s]'];
      const label = pinned ? `${loop.case} (pinned)` : loop.case;
      magS.push({ x: w, y: db(col(loop, ch, 'mag')), ...st, label });
      phS.push({ x: w, y: col(loop, ch, 'phase'), ...st, label });
      if (pinned) continue;
      const part = partOf(analysis.get(loop.case), kind);
      const m = part && part.input_margins && part.input_margins[ch];
      if (m) {
        if (m.gm_frequency > 0 && m.gain_margin_dB !== null)
          magMarks.push({ x: m.gm_frequency, y0: 0, y1: -m.gain_margin_dB, color: s.color, name: `GM ${loop.case}` });
        const ph = m.pm_frequency > 0 ? at(w, col(loop, ch, 'phase'), m.pm_frequency) : null;
        if (ph !== null && m.phase_margin !== null) {
          const base = -180 + 360 * Math.round((ph - m.phase_margin + 180) / 360);
          phMarks.push({ x: m.pm_frequency, y0: base, y1: base + m.phase_margin, color: s.color, name: `PM ${loop.case}` });
        }
      }
    }
  };
  if (S.pinned) addLoops(S.pinned.reply, caseStyles(S.pinned.reply), true);
  addLoops(r, styles, false);
  const Ts = r.design && r.design.Ts;
  const hl = [{ y: 0, color: '#888' }];
  const vl = kind === 'sampled' && Ts ? [{ x: Math.PI / Ts, color: '#999', label: 'π/Ts' }] : [];
  const what = (kind === 'sampled' ? `sampled loop (Ts = ${fmt(Ts)} s)` : 'continuous loop') +
    (r.loops ? '' : ' — computing…');
  const view = bodeView(magS, magMarks);
  linePlot($('plot-mag'), {
    series: magS, logx: true, title: `|L| at the plant input, ${what}; GM marked`, hlines: hl, ylabel: '|L| [dB]',
    marks: magMarks, yrange: view.yrange, vlines: vl, note: view.note,
  });
  linePlot($('plot-phase'), {
    series: phS, logx: true, title: 'phase of L; PM marked (values in the table)', xlabel: 'ω [rad/s]', ylabel: '∠L [deg]',
    marks: phMarks, hlines: [{ y: -180, color: '#888' }, { y: 180, color: '#888' }], vlines: vl,
  });
  drawPoles(r, styles, kind);
  drawSlowest(r, kind, analysis);
}

// The closed-loop poles of each case: the analysis's, or the design's before it comes.
function polesOf(reply, kind) {
  const out = new Map();
  for (const c of (reply.analysis && reply.analysis.cases) || []) {
    const part = partOf(c, kind);
    if (part && part.poles) out.set(c.name, part.poles);
  }
  if (out.size) return out;
  for (const d of (reply.design && reply.design.designs) || [])
    out.set(d.name, (kind === 'sampled' ? d.sampled_closed_loop_poles : d.closed_loop_poles) || []);
  return out;
}

function drawPoles(r, styles, kind) {
  const sets = [], legend = [];
  const order = (m, sty) => conventionalLast([...m].filter(([name]) => shown(name)), sty, ([name]) => name);
  if (S.pinned)
    for (const [name, pts] of order(polesOf(S.pinned.reply, kind), caseStyles(S.pinned.reply))) {
      const s = styleOf(caseStyles(S.pinned.reply), name);
      sets.push({ points: pts, color: s.color, shape: 'o', alpha: 0.55, label: `${name} (pinned)` });
    }
  for (const [name, pts] of order(polesOf(r, kind), styles)) {
    const color = styleOf(styles, name).color;
    sets.push({ points: pts, color, shape: 'x', label: name });
    legend.push({ label: name, color, shape: 'x' }); // one entry per case
  }
  if (S.pinned) legend.push({ label: 'pinned (○)', color: '#333', shape: 'o', alpha: 0.6 });
  const z = kind === 'sampled';
  const zoom = $('pole-view').value === 'slow' ? slowView(sets, z) : null;
  const where = z ? 'z-plane (unit circle)' : 's-plane';
  polePlot($('plot-poles'), {
    sets, unitCircle: z, legend, legendAt: zoom ? 'tl' : 'tr', ...(zoom || {}),
    title: zoom ? `closed-loop poles near ${z ? 'z = 1' : 's = 0'} (zoom)` : `closed-loop poles, ${where}`,
  });
}

// The zoom on the slowest poles: around z = 1 (s = 0), wide enough for
// each case's pole nearest it (and their conjugates), with a margin.
function slowView(sets, z) {
  const at = z ? 1 : 0;
  let r = 0;
  for (const s of sets) {
    let near = Infinity;
    for (const p of s.points) if (p && Number.isFinite(p[0])) near = Math.min(near, Math.hypot(p[0] - at, p[1]));
    if (near < Infinity) r = Math.max(r, near);
  }
  if (!(r > 0)) return null;
  const h = 1.4 * r;
  return { xrange: [at - 1.7 * h, at + 0.5 * h], yrange: [-h, h] };
}

// The slowest mode over the cases, as analysed (or designed); per case in the table.
function drawSlowest(r, kind, analysis) {
  const z = kind === 'sampled';
  let slow = null, rho = null;
  for (const d of (r.design && r.design.designs) || []) {
    const part = partOf(analysis.get(d.name), kind);
    const rate = part ? part.slowest_rate : z ? d.sampled_slowest_rate : d.slowest_rate;
    const sr = part ? part.spectral_radius : d.spectral_radius;
    if (rate !== null && rate !== undefined && (!slow || rate > slow.rate)) slow = { rate, name: d.name };
    if (z && sr !== null && sr !== undefined && (!rho || sr > rho.v)) rho = { v: sr, name: d.name };
  }
  const parts = [];
  if (slow) parts.push(`slowest mode: <b class="${slow.rate >= 0 ? 'bad' : ''}" title="${slow.rate}">${fmt(slow.rate, 4)} 1/s</b> (${esc(slow.name)})`);
  if (rho) parts.push(`largest spectral radius: <b class="${rho.v >= 1 ? 'bad' : ''}" title="${rho.v}">ρ = ${fmt(rho.v, 6)}</b> (${esc(rho.name)})`);
  $('slowest').innerHTML = parts.join(' · ');
}
