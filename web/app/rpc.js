// The worker RPC: the facade's functions (src/web/facade.hpp) called in the
// Web Worker (worker.js), which owns the WebAssembly module.
//
//   ready            resolves {version, ms} once the module is loaded (rejects if it cannot be)
//   call(fn, request, lane)  resolves {reply, ms}, or {superseded: true}
// A call in a lane runs one at a time; while one runs only the newest waits
// (older waiting calls resolve {superseded: true} unsent). body[data-state]
// is "busy" while a lane has work, else "idle".

// index.html starts the worker before the modules load, keeping its early messages.
let worker = window.adrcWorker, workerError = window.adrcWorkerError;
if (!worker && !workerError)
  try {
    worker = new Worker('worker.js');
  } catch (e) {
    workerError = e;
  }
const early = window.adrcWorkerEarly || [];
let nextId = 1;
const waiting = new Map();
const lanes = new Map(); // lane -> {busy, pending}
let moduleReady = null;
export const ready = new Promise((resolve, reject) => (moduleReady = { resolve, reject }));

const onWorkerMessage = (ev) => {
  const m = ev.data;
  if (m.ready) return moduleReady.resolve(m);
  if (m.fatal) return moduleReady.reject(new Error(m.fatal));
  const w = waiting.get(m.id);
  if (!w) return;
  waiting.delete(m.id);
  w(m);
};
if (worker) {
  worker.onmessage = onWorkerMessage;
  worker.onerror = (e) => moduleReady.reject(new Error(e.message || 'the worker failed'));
  for (const data of early.splice(0)) onWorkerMessage({ data });
}
// e.g. the page opened as a file:// URL, where browsers refuse workers
const noWorker = `no Web Worker (${workerError && workerError.message}); serve the site over http, e.g. python3 -m http.server -d build/wasm/web`;
if (!worker) moduleReady.reject(new Error(noWorker));

function send(fn, request) {
  if (!worker) return Promise.resolve({ reply: { ok: false, stage: 'load', error: noWorker } });
  const id = nextId++;
  return new Promise((resolve) => {
    waiting.set(id, resolve);
    worker.postMessage({ id, fn, request });
  });
}

export function call(fn, request, lane) {
  if (!lane) return send(fn, request);
  let L = lanes.get(lane);
  if (!L) lanes.set(lane, (L = { busy: false, pending: null }));
  return new Promise((resolve) => {
    const job = { fn, request, resolve };
    if (L.busy) {
      if (L.pending) L.pending.resolve({ superseded: true });
      L.pending = job;
      return;
    }
    const run = (j) => {
      L.busy = true;
      updateBusy();
      send(j.fn, j.request).then((m) => {
        const next = L.pending;
        L.pending = null;
        L.busy = false;
        if (next) run(next);
        j.resolve(m);
        updateBusy();
      });
    };
    run(job);
  });
}

function updateBusy() {
  let busy = false;
  for (const L of lanes.values()) busy = busy || L.busy || !!L.pending;
  document.body.dataset.state = busy ? 'busy' : 'idle';
}
