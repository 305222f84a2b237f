// The message boxes: #error (every refusal, of the page or the library: a
// value that is not a number, a refused scenario or design, a run that
// diverged, a file that does not read; the message as the CLI words it, and
// #error-field naming the fields changed), #warning (unstable loop, spectral
// radius >= 1) and #notes (the design's warnings).
import { fmt } from '../plot.js';
import { $ } from './dom.js';
import { S } from './state.js';

// fields: HTML naming the controls concerned (controls.js, fieldsText), or ''.
export function showError(message, stage, fields = '') {
  $('error-text').textContent = message;
  $('error-stage').textContent = stage ? ` (${stage})` : '';
  $('error-field').innerHTML = fields;
  $('error-field').hidden = !fields;
  $('error').hidden = false;
}

export function clearError() {
  $('error').hidden = true;
  $('error-text').textContent = '';
  $('error-field').replaceChildren();
}

const lines = (box, texts, prefix = '') =>
  box.replaceChildren(...texts.map((l) => Object.assign(document.createElement('div'), { textContent: prefix + l })));

export function updateWarning() {
  const out = [];
  const r = S.analysisReply;
  if (r && r.analysis)
    for (const c of r.analysis.cases) {
      if (c.continuous && c.continuous.stable === false)
        out.push(`${c.name}: the continuous loop is unstable (slowest rate ${fmt(c.continuous.slowest_rate, 4)} 1/s)`);
      const s = c.sampled;
      if (s && (s.stable === false || (s.spectral_radius !== null && s.spectral_radius >= 1)))
        out.push(`${c.name}: the sampled loop is unstable (spectral radius ${fmt(s.spectral_radius, 6)} ≥ 1)`);
    }
  if (r && r.analysis_error) out.push(`Loop analysis failed: ${r.analysis_error}`);
  lines($('warning'), out, '⚠ ');
  $('warning').hidden = out.length === 0;
  const notes = r && r.warnings ? r.warnings : [];
  lines($('notes'), notes);
  $('notes').hidden = notes.length === 0;
}
