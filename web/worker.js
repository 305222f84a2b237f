// The web tuner's worker: owns the WebAssembly module (adrc_web.js, the
// facade of src/web/facade.hpp) and runs its functions off the page's thread.
//
// Messages in:  {id, fn: 'controls'|'evaluate'|'emit_header'|'read_table'|'describe'|'version', request, lane?}
//               (describe and version take no request)
// Messages out: {id, fn, reply (parsed JSON), ms (time in the module)}
//               {id, fn, superseded: true} for a request dropped unrun
//               {ready: true, version, ms} once, when the module is loaded
//               {fatal: message} if the module cannot be loaded
// Coalescing: a queued request is replaced by a newer one of the same lane
// (default: its fn), so while one evaluation runs only the newest waits.
'use strict';

importScripts('adrc_web.js');

const t0 = performance.now();
let M = null;
const queue = [];
let scheduled = false;
const FUNCTIONS = ['controls', 'evaluate', 'emit_header', 'read_table', 'describe', 'version'];

createAdrc().then(
  (m) => {
    M = m;
    postMessage({ ready: true, version: M.version(), ms: performance.now() - t0 });
    schedule();
  },
  (e) => postMessage({ fatal: String(e && e.message ? e.message : e) })
);

function schedule() {
  if (!scheduled && M && queue.length) {
    scheduled = true;
    setTimeout(pump, 0);
  }
}

function pump() {
  scheduled = false;
  const job = queue.shift();
  if (!job) return;
  const start = performance.now();
  let reply;
  try {
    const out = job.fn === 'version' ? JSON.stringify({ ok: true, version: M.version() })
      : job.fn === 'describe' ? M.describe()
      : M[job.fn](JSON.stringify(job.request));
    reply = JSON.parse(out);
  } catch (e) {
    reply = { ok: false, stage: 'request', error: 'the module failed: ' + (e && e.message ? e.message : e) };
  }
  postMessage({ id: job.id, fn: job.fn, reply, ms: performance.now() - start });
  schedule();
}

onmessage = (ev) => {
  const job = ev.data;
  if (!FUNCTIONS.includes(job.fn)) {
    postMessage({ id: job.id, fn: job.fn, reply: { ok: false, stage: 'request', error: 'unknown function ' + job.fn } });
    return;
  }
  const lane = job.lane || job.fn;
  for (let i = queue.length - 1; i >= 0; --i)
    if ((queue[i].lane || queue[i].fn) === lane) {
      postMessage({ id: queue[i].id, fn: queue[i].fn, superseded: true });
      queue.splice(i, 1);
    }
  queue.push(job);
  schedule();
};
