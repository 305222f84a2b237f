// The controls: a slider and a number field per number the facade's
// controls() offers, in groups (Γ and the disturbance amplitudes under their
// case's name), and a select per string setting ("choices"). A label is the
// paper's notation (the facade's "label": Γ₂₂, Q₁₂ = Q₂₁, λ₁, Ts) with its
// unit; the path and the description are its tooltip. A symmetric pair of Q
// or R is one control ("paths": both entries set). A change goes into S.set /
// S.setText and re-evaluates.
import { $, fillSelect, esc } from './dom.js';
import { showError } from './messages.js';
import { STEPS, scaleAround, fromSlider, toSlider, inScale, toNumber, formatValue, parseNumber, endValue } from './scale.js';
import { S, controlsByPath, choicesByPath } from './state.js';
import { feasibleOf } from './feasible.js';
import { unitSuffix } from './units.js';
import { evaluate } from './evaluate.js';

const GROUPS = {
  gamma: 'Γ, the entries that act',
  observer: 'Observer',
  lq: 'LQ weights',
  sampling: 'Sampling',
  limits: 'Input limits',
  plant: 'Plant',
  disturbance: 'Disturbance amplitudes',
  reference: 'Reference',
  simulation: 'Simulation',
};

let entries = []; // every control's entry, once (controlsByPath has a pair's both paths)

const pathsOf = (c) => c.paths || [c.path];
const labelOf = (c) => c.label || c.path;

// The tooltip of a control: its path(s) and the library's description.
const tooltip = (c) => `${pathsOf(c).join(' and ')}${c.description ? `: ${c.description}` : ''}`;

function group(name, title, rows, count) {
  const det = document.createElement('details');
  det.open = name !== 'simulation' && name !== 'reference';
  det.className = 'group';
  det.dataset.group = name;
  const sum = document.createElement('summary');
  sum.textContent = `${title} (${count})`;
  det.append(sum, ...rows);
  return det;
}

// The rows of a group, a heading before each case's first (Γ, disturbances).
function rowsOf(list) {
  const rows = [];
  let last = null;
  for (const c of list) {
    if (c.case !== undefined && c.case !== last) {
      const h = document.createElement('div');
      h.className = 'case-head';
      h.textContent = c.case;
      h.dataset.case = c.case;
      rows.push(h);
      last = c.case;
    }
    rows.push(controlRow(c));
  }
  return rows;
}

// The controls of S.doc.info (a controls() reply).
export function buildControls() {
  const box = $('control-groups');
  box.replaceChildren();
  controlsByPath.clear();
  choicesByPath.clear();
  entries = [];
  const byGroup = new Map();
  for (const c of S.doc.info.controls) {
    if (!byGroup.has(c.group)) byGroup.set(c.group, []);
    byGroup.get(c.group).push(c);
  }
  for (const g of Object.keys(GROUPS).concat([...byGroup.keys()].filter((k) => !(k in GROUPS)))) {
    const list = byGroup.get(g);
    if (list) box.append(group(g, GROUPS[g] || g, rowsOf(list), list.length));
  }
  // The string settings (set_text), where the facade offers them.
  const choices = S.doc.info.choices || [];
  if (choices.length) box.append(group('choices', 'Settings', choices.map(choiceRow), choices.length));
}

function choiceRow(c) {
  const row = document.createElement('div');
  row.className = 'ctl choice';
  const label = document.createElement('label');
  label.textContent = c.path;
  label.title = c.path;
  const sel = document.createElement('select');
  sel.dataset.path = c.path;
  sel.id = 'choice-' + c.path.replace(/\W/g, '-');
  label.htmlFor = sel.id;
  fillSelect(sel, c.options.includes(c.value) ? c.options : [c.value, ...c.options]);
  sel.value = c.value;
  sel.addEventListener('change', () => {
    if (sel.value === c.value) S.setText.delete(c.path);
    else S.setText.set(c.path, sel.value);
    row.classList.toggle('modified', S.setText.has(c.path));
    evaluate();
  });
  choicesByPath.set(c.path, { c, sel, row });
  row.append(label, sel);
  return row;
}

const el = (tag, props) => Object.assign(document.createElement(tag), props);

function controlRow(c) {
  const row = el('div', { className: 'ctl' });
  const label = el('label', { textContent: labelOf(c) + unitSuffix(c.unit), title: tooltip(c) });
  const range = el('input', { type: 'range', min: 0, max: STEPS, step: 1, title: tooltip(c) });
  range.dataset.path = c.path;
  const num = el('input', { type: 'text', inputMode: 'decimal', className: 'num', title: tooltip(c), spellcheck: false });
  num.dataset.path = c.path;
  const lo = el('span', { className: 'end lo' }), hi = el('span', { className: 'end hi' });
  const stripe = el('div', { className: 'feasible' });
  const rail = el('div', { className: 'rail' });
  rail.append(range, stripe);
  const track = el('div', { className: 'track' });
  track.append(lo, rail, hi);
  const value = toNumber(c.value);
  const entry = { c, range, num, lo, hi, stripe, row, value, feasible: null, scale: null };
  entries.push(entry);
  for (const p of pathsOf(c)) controlsByPath.set(p, entry);
  label.htmlFor = `num-${entries.length}`;
  num.id = label.htmlFor;
  num.value = formatValue(c.value);
  rescale(entry, value);
  range.addEventListener('input', () => {
    const v = fromSlider(entry.scale, Number(range.value));
    num.value = formatValue(v);
    num.classList.remove('invalid');
    applyValue(entry, v);
  });
  num.addEventListener('change', () => {
    const parsed = parseNumber(num.value);
    if (typeof parsed === 'object') {
      num.classList.add('invalid');
      const why = parsed && parsed.overflow ? 'is beyond the range of a double' : 'is not a number';
      showError(`${c.path}: "${num.value.trim()}" ${why}: a number is expected (e.g. 12.5, -3e-4, inf)`, 'input',
        fieldsText([entry], false));
      return; // nothing sent, the previous result stays
    }
    num.classList.remove('invalid');
    const v = toNumber(parsed);
    if (!inScale(entry.scale, v) && Number.isFinite(v)) rescale(entry, v);
    else range.value = toSlider(entry.scale, v);
    applyValue(entry, parsed);
  });
  row.dataset.group = c.group;
  row.append(label, num, track);
  return row;
}

// The value a control has now (set, else the file's).
export const valueOf = (entry) => (S.set.has(entry.c.path) ? toNumber(S.set.get(entry.c.path)) : entry.value);

// A control's slider scale around v: an off-diagonal entry of Q, R or Γ
// spans its feasible interval (feasible.js); the others a decade each side.
function rescale(entry, v) {
  entry.feasible = feasibleOf(entry.c);
  const m = entry.c.matrix;
  const offDiagonal = m && m.row !== m.col;
  entry.scale = scaleAround(v, entry.c, offDiagonal ? entry.feasible : null);
  entry.range.value = toSlider(entry.scale, v);
  entry.range.disabled = !!entry.scale.fixed;
  entry.lo.textContent = formatValue(endValue(entry.scale, false));
  entry.hi.textContent = formatValue(endValue(entry.scale, true));
  showFeasible(entry);
}

// The feasible part of the slider, drawn under it, and its bound in the tooltip.
function showFeasible(entry) {
  const f = entry.feasible, sc = entry.scale, r = entry.range;
  if (!f) {
    entry.stripe.hidden = true;
    delete r.dataset.feasibleLo;
    delete r.dataset.feasibleHi;
    return;
  }
  const at = (v) => (v === Infinity ? 1 : v === -Infinity ? 0 : sc.fixed ? 0.5 : toSlider(sc, v) / STEPS);
  const a = at(f.lo), b = at(f.hi);
  Object.assign(entry.stripe.style, { left: `${100 * a}%`, width: `${Math.max(0.5, 100 * (b - a))}%` });
  entry.stripe.hidden = a <= 0 && b >= 1; // drawn where the accepted part ends inside the span
  r.dataset.feasibleLo = f.lo;
  r.dataset.feasibleHi = f.hi;
  r.title = `${tooltip(entry.c)}\naccepted: ${f.why}`;
  entry.row.classList.toggle('infeasible', !(valueOf(entry) >= f.lo && valueOf(entry) <= f.hi));
}

// After a change of an entry of a matrix: the other entries' feasible parts
// (an off-diagonal slider's span with them).
function refreshMatrix(name, except) {
  for (const e of entries) {
    if (!e.c.matrix || e.c.matrix.name !== name) continue;
    if (e !== except && e.c.matrix.row !== e.c.matrix.col) {
      rescale(e, valueOf(e));
    } else {
      e.feasible = feasibleOf(e.c);
      showFeasible(e);
    }
  }
}

function applyValue(entry, v) {
  for (const p of pathsOf(entry.c)) {
    if (v === entry.value) S.set.delete(p);
    else S.set.set(p, v);
  }
  markModified(entry);
  if (entry.c.matrix) refreshMatrix(entry.c.matrix.name, entry);
  evaluate();
}

function markModified(entry) {
  entry.row.classList.toggle('modified', S.set.has(entry.c.path));
}

// Controls as a message names them (HTML): "diag(1,10): Γ₂₁ = 7 path".
export function fieldsText(list, withValue = true) {
  const value = (e) => (withValue ? ` = ${esc(formatValue(S.set.has(e.c.path) ? S.set.get(e.c.path) : e.c.value))}` : '');
  const where = (e) => (e.c.case !== undefined ? `${esc(e.c.case)}: ` : '');
  return list
    .map((e) => `${where(e)}<b>${esc(labelOf(e.c))}</b>${value(e)} <code>${esc(pathsOf(e.c).join(', '))}</code>`)
    .join('; ');
}

// The controls whose values differ between two lists of [path, value].
export function changedControls(set, since) {
  const a = new Map(since || []), out = [];
  for (const [p, v] of set) {
    const e = controlsByPath.get(p);
    if (e && a.get(p) !== v && !out.includes(e)) out.push(e);
  }
  for (const [p] of since || []) {
    const e = controlsByPath.get(p);
    if (e && !set.some(([q]) => q === p) && !out.includes(e)) out.push(e);
  }
  return out;
}

// Every control back to the file's value.
export function resetValues() {
  S.set.clear();
  S.setText.clear();
  for (const e of choicesByPath.values()) {
    e.sel.value = e.c.value;
    e.row.classList.remove('modified');
  }
  for (const e of entries) {
    rescale(e, e.value);
    e.num.value = formatValue(e.c.value);
    e.num.classList.remove('invalid');
    markModified(e);
  }
  evaluate();
}
