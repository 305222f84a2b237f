// The evaluation: the current values sent to the facade's evaluate() in the
// "evaluate" lane (only the newest waiting request is computed), the reply
// applied: drawn when good, the refusal shown in #error otherwise
// (the last good plots stay).
import { $ } from './dom.js';
import { showError, clearError, updateWarning } from './messages.js';
import { onlyCase, mergeCase, isPartOf } from './one_case.js';
import { call } from './rpc.js';
import { S, T } from './state.js';
import { drawAll } from './draw.js';
import { changedControls, fieldsText } from './controls.js';

// Trace rows to ask for: two per pixel of a time plot is all a line can show
// (the metrics are the run's own, on every step, whatever the rows).
function tracePoints() {
  return Math.max(400, Math.min(1500, 2 * Math.round($('plot-y').clientWidth || 750)));
}

// opts.quick: the run alone (no loop analysis); opts.full: every Γ case.
export function evaluate(opts = {}) {
  const doc = S.doc;
  if (!doc) return Promise.resolve();
  const set = [...S.set.entries()];
  const setText = [...S.setText.entries()];
  const disturbance = S.disturbance;
  const req = { text: doc.text, source: doc.source, set, points: tracePoints() };
  if (setText.length) req.set_text = setText;
  if (disturbance) req.disturbance = disturbance;
  const only = opts.full || opts.quick ? null : onlyCase(set, setText);
  if (only !== null) req.cases = [only];
  if (opts.quick) req.analyze = false;
  const complete = !opts.quick;
  const seq = ++S.seq;
  return call('evaluate', req, 'evaluate').then((m) => {
    if (m.superseded || doc !== S.doc) return;
    let reply = m.reply;
    if (reply.ok && only !== null && reply.design.designs.length !== S.doc.info.cases.length) {
      // One case recomputed: merged into the last good result if that still
      // differs from this request only in the case's Γ (else all again).
      if (onlyCase(set, setText) !== only || !isPartOf(reply, only, S.result.reply)) return evaluate({ full: true });
      reply = mergeCase(S.result.reply, reply, only);
    }
    S.results++;
    if (reply.ok) {
      clearError();
      const key = JSON.stringify([set, setText, disturbance]);
      // A pin of the quick reply of these values becomes their complete one.
      if (complete && S.pinned && S.result && !S.result.complete && S.pinned.reply === S.result.reply && S.result.key === key)
        S.pinned.reply = reply;
      S.result = { reply, ms: m.ms, set, setText, disturbance, doc, complete, key };
      S.analysisReply = reply;
      S.good++;
      const t0 = performance.now();
      drawAll();
      const drawMs = performance.now() - t0;
      T.firstResult = T.firstResult || performance.now();
      T.firstLibrary = T.firstLibrary || m.ms;
      if (complete) T.firstComplete = T.firstComplete || performance.now();
      showTiming(m.ms, drawMs, only);
    } else {
      // Every refusal in #error, naming the fields changed since the last
      // good result; the last good plots stay.
      const fields = S.result && S.result.doc === doc ? changedControls(set, S.result.set) : [];
      showError(reply.error, reply.stage, fields.length ? `after ${fieldsText(fields)}` : '');
      S.analysisReply = null; // no warnings of a design that is not the one asked for
      if (reply.stage === 'simulation' && seq === S.seq) {
        // The run diverged: the loop analysis alone says why (the warnings).
        call('evaluate', { ...req, simulate: false }, 'evaluate').then((a) => {
          if (a.superseded || seq !== S.seq || !a.reply.ok) return;
          S.analysisReply = a.reply;
          updateWarning();
        });
      }
    }
    updateWarning();
    document.body.dataset.results = S.results;
    document.body.dataset.good = S.good;
  });
}

function showTiming(ms, drawMs, only) {
  const t = $('timing');
  t.textContent = `library ${ms.toFixed(0)} ms · draw ${drawMs.toFixed(0)} ms`;
  t.title = `The last evaluation: ${ms.toFixed(1)} ms in the worker (the library; ` +
    `${only !== null ? `the one Γ case ${only}` : 'every Γ case'}), ${drawMs.toFixed(1)} ms to draw`;
  t.dataset.ms = ms.toFixed(1);
  t.dataset.drawMs = drawMs.toFixed(1);
  t.dataset.cases = only !== null ? 1 : S.doc.info.cases.length;
}
