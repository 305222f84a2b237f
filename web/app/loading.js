// Loading a scenario: a shipped one (scenarios/, listed by scenarios/index.json)
// or a file, read by the facade's controls(); the controls and the selects
// built from its reply, then the first evaluations.
import { $, fillSelect } from './dom.js';
import { showError, clearError } from './messages.js';
import { call } from './rpc.js';
import { S, T } from './state.js';
import { buildControls } from './controls.js';
import { evaluate } from './evaluate.js';

// Loads a scenario: true, false if it is refused (the previous one stays), or
// null if a newer load superseded it.
export async function loadScenario(source, text) {
  const m = await call('controls', { text, source }, 'load');
  T.controls = T.controls || performance.now();
  if (m.superseded) return null; // a newer load runs
  if (!m.reply.ok) {
    showError(m.reply.error, m.reply.stage);
    return false;
  }
  clearError();
  const info = m.reply;
  S.doc = { source, text, info };
  S.set.clear();
  S.setText.clear();
  S.analysisReply = null;
  $('scenario-name').textContent = info.name;
  $('scenario-description').textContent = info.description || '';
  buildControls();
  fillSelect($('disturbance-select'), info.disturbances);
  $('disturbance-select').disabled = info.disturbances.length === 0;
  S.disturbance = info.disturbances.length ? info.disturbances[0] : null;
  fillSelect($('header-case'), info.cases);
  const conv = info.cases.indexOf('conventional');
  $('header-case').value = info.cases[info.cases.length > 1 && conv === 0 ? 1 : 0];
  fillSelect($('loop-kind'), info.sampled ? ['sampled', 'continuous'] : ['continuous']);
  // First the run alone (the table and the traces sooner), then everything.
  const quick = evaluate({ quick: true });
  const all = evaluate();
  await Promise.all([quick, all]);
  return true;
}

export async function fetchText(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return r.text();
}

export async function loadShipped(name) {
  try {
    return await loadScenario(name, await fetchText('scenarios/' + name));
  } catch (e) {
    showError(String(e.message || e), 'load');
    return false;
  }
}

// A file opened or dropped: added to #scenario-select (its text kept) once it loads.
export async function loadFile(file) {
  const text = await file.text();
  const ok = await loadScenario(file.name, text);
  const sel = $('scenario-select');
  if (ok) {
    const value = 'file:' + file.name;
    let opt = [...sel.options].find((o) => o.value === value);
    if (!opt) sel.append((opt = new Option('file: ' + file.name, value)));
    opt.dataset.text = text;
    sel.value = value;
    S.lastSelect = value;
  }
}
