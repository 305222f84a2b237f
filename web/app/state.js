// The page's state, shared by its modules. Only the modules that own a part
// change it: loading.js the scenario, controls.js the values, evaluate.js the
// results, compare.js the pin.

export const T = { start: performance.now() }; // load milestones (ms since navigation)

export const S = {
  doc: null, // {source, text, info (controls reply)}
  lastSelect: null, // the #scenario-select value of the scenario shown
  set: new Map(), // path -> number or "inf"/"-inf": every modified value
  setText: new Map(), // path -> string: every modified choice (set_text)
  disturbance: null,
  result: null, // the last good evaluate: {reply, ms, set, setText, disturbance, doc, complete (with the analysis), key}
  analysisReply: null, // the latest reply with a design and loop analysis (the warnings)
  pinned: null, // {label, reply}
  hidden: new Set(), // the Γ cases the legend hides from the plots
  results: 0,
  good: 0,
  seq: 0, // evaluate requests made
};

export const controlsByPath = new Map(); // path -> {c, range, num, scale, value}
export const choicesByPath = new Map(); // path -> {c, sel, row}: the string settings
