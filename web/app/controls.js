// The controls: a slider and a number field per number the facade's
// controls() offers, in groups, and a select per string setting ("choices").
// A change goes into S.set / S.setText and re-evaluates.
import { $, fillSelect } from './dom.js';
import { showError } from './messages.js';
import { STEPS, scaleAround, fromSlider, toSlider, inScale, toNumber, formatValue, parseNumber } from './scale.js';
import { S, controlsByPath, choicesByPath } from './state.js';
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

// The label of a path within its group: the leading table names dropped.
function shortLabel(c) {
  if (c.label) return c.label;
  const p = c.path;
  const cut = {
    gamma: 'compensator.Gamma',
    observer: 'observer.',
    lq: 'lq.',
    sampling: 'sampling.',
    limits: 'limits.',
    disturbance: 'simulation.disturbance',
    reference: 'simulation.reference',
    simulation: 'simulation.',
  }[c.group];
  if (p.startsWith('simulation.plant.')) return p.slice(17) + ' (simulated plant)';
  let s = cut && p.startsWith(cut) ? p.slice(cut.length) : p;
  if (c.group === 'gamma') s = s.replace('].value', '] ');
  return s.replace(/^\./, '');
}

function group(name, title, rows) {
  const det = document.createElement('details');
  det.open = name !== 'simulation' && name !== 'reference';
  det.className = 'group';
  det.dataset.group = name;
  const sum = document.createElement('summary');
  sum.textContent = `${title} (${rows.length})`;
  det.append(sum, ...rows);
  return det;
}

// The controls of S.doc.info (a controls() reply).
export function buildControls() {
  const box = $('control-groups');
  box.replaceChildren();
  controlsByPath.clear();
  choicesByPath.clear();
  const byGroup = new Map();
  for (const c of S.doc.info.controls) {
    if (!byGroup.has(c.group)) byGroup.set(c.group, []);
    byGroup.get(c.group).push(c);
  }
  for (const g of Object.keys(GROUPS).concat([...byGroup.keys()].filter((k) => !(k in GROUPS)))) {
    const list = byGroup.get(g);
    if (list) box.append(group(g, GROUPS[g] || g, list.map(controlRow)));
  }
  // The string settings (set_text), where the facade offers them.
  const choices = S.doc.info.choices || [];
  if (choices.length) box.append(group('choices', 'Settings', choices.map(choiceRow)));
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

function controlRow(c) {
  const row = document.createElement('div');
  row.className = 'ctl';
  const label = document.createElement('label');
  label.textContent = shortLabel(c);
  label.title = c.path;
  const range = document.createElement('input');
  range.type = 'range';
  range.min = 0;
  range.max = STEPS;
  range.step = 1;
  range.dataset.path = c.path;
  range.title = c.path;
  const num = document.createElement('input');
  num.type = 'text';
  num.inputMode = 'decimal';
  num.className = 'num';
  num.dataset.path = c.path;
  num.title = c.path;
  num.spellcheck = false;
  const value = toNumber(c.value);
  const entry = { c, range, num, scale: scaleAround(value, c), value };
  controlsByPath.set(c.path, entry);
  label.htmlFor = `num-${controlsByPath.size}`;
  num.id = label.htmlFor;
  num.value = formatValue(c.value);
  range.value = toSlider(entry.scale, value);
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
      showError(`${c.path}: "${num.value.trim()}" ${why}: a number is expected (e.g. 12.5, -3e-4, inf)`, 'input');
      return; // nothing sent, the previous result stays
    }
    num.classList.remove('invalid');
    const v = toNumber(parsed);
    if (!inScale(entry.scale, v) && Number.isFinite(v)) entry.scale = scaleAround(v, c);
    range.value = toSlider(entry.scale, v);
    applyValue(entry, parsed);
  });
  row.dataset.group = c.group;
  row.append(label, range, num);
  return row;
}

function applyValue(entry, v) {
  if (v === entry.value) S.set.delete(entry.c.path);
  else S.set.set(entry.c.path, v);
  markModified(entry);
  evaluate();
}

function markModified(entry) {
  entry.range.parentElement.classList.toggle('modified', S.set.has(entry.c.path));
}

// Every control back to the file's value.
export function resetValues() {
  S.set.clear();
  S.setText.clear();
  for (const e of choicesByPath.values()) {
    e.sel.value = e.c.value;
    e.row.classList.remove('modified');
  }
  for (const e of controlsByPath.values()) {
    e.scale = scaleAround(e.value, e.c);
    e.range.value = toSlider(e.scale, e.value);
    e.num.value = formatValue(e.c.value);
    e.num.classList.remove('invalid');
    markModified(e);
  }
  evaluate();
}
