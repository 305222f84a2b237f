// Canvas plots for the web tuner: line plots (linear or log x) with axes,
// ticks and a legend, and pole scatters (s-plane, or z-plane with the unit
// circle). No library; every plot is redrawn whole from its data.
//
//   linePlot(canvas, {series, xlabel, ylabel, title, logx, marks, legend, yrange, note})
//     series: [{x: [...], y: [...], color, dash: [..], width, alpha, label}]
//             (null / non-finite values break the line), drawn in order
//     legend: [{label, color, dash, shape}], legendAt: 'tr' | 'tl' | 'br' | 'bl'
//     marks:  [{x, y0, y1, color, label, name, width}] vertical bars (e.g.
//             margins); label is drawn beside the bar, name only described
//     hlines / vlines: [{y | x, color, label}] dashed reference lines
//     note: a line of text in the box's bottom left corner (e.g. what is clipped)
//   polePlot(canvas, {sets, unitCircle, title, legend, xrange, yrange})
//     sets: [{points: [[re, im], ...], color, shape: 'x'|'o', label}];
//     xrange / yrange: the view (a zoom), else every point (and the unit circle)
// Each plot describes what it drew in canvas.dataset.plot (JSON: the title,
// axis labels and ranges, the series' labels in drawing order, the marks and
// their widths): for the tests, and any reader of the page.
//   scatterPlot(canvas, {sets: [{x, y, color, shape}], xlabel, ylabel, title, legend})
//   prepare(canvases): measure several canvases at once before drawing them

const FONT = '11px system-ui, sans-serif';
const AXIS = '#444';
const GRID = '#e4e6ea';

// Canvas sizes measured by prepare(), so that drawing several canvases reads
// the layout once (a read after a canvas was resized would lay out again).
const sizes = new WeakMap();

// Measures every canvas first, then sizes their backing stores.
export function prepare(canvases) {
  const dpr = window.devicePixelRatio || 1;
  const m = canvases.map((c) => [c, Math.max(10, c.clientWidth), Math.max(10, c.clientHeight)]);
  for (const [c, w, h] of m) {
    sizes.set(c, [w, h]);
    if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
  }
}

// The canvas's 2-D context sized to its CSS box at the device's pixel ratio.
function setup(canvas) {
  const dpr = window.devicePixelRatio || 1;
  if (!sizes.has(canvas)) prepare([canvas]);
  const [w, h] = sizes.get(canvas);
  sizes.delete(canvas);
  const g = canvas.getContext('2d');
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, w, h);
  g.font = FONT;
  return { g, w, h };
}

// "Nice" linear ticks covering [lo, hi].
export function niceTicks(lo, hi, count = 5) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const f = raw / mag;
  const step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

// Tick labels of a linear axis: enough digits to tell neighbours apart
// (ticks 0.999, 1, 1.001 are not all "1").
function tickText(ticks) {
  const step = ticks.length > 1 ? Math.abs(ticks[1] - ticks[0]) : 0;
  const big = Math.max(...ticks.map(Math.abs));
  const digits = step > 0 && big > 0 ? Math.max(3, Math.ceil(Math.log10(big / step) + 1e-9) + 1) : 3;
  return (t) => fmt(t, digits);
}

// A tick label: short, exponent form for very large or small magnitudes.
export function fmt(v, digits = 3) {
  if (v === null || v === undefined || Number.isNaN(v)) return '—';
  if (!Number.isFinite(v)) return v > 0 ? '∞' : '−∞';
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a >= 1e4 || a < 1e-3) return v.toExponential(digits - 1).replace('e+', 'e');
  return String(Number(v.toPrecision(digits)));
}

// Extent of finite values, padded; a flat range is widened.
function extent(arrays, log, pad = true) {
  let lo = Infinity, hi = -Infinity;
  for (const a of arrays)
    for (const v of a) {
      if (v === null || !Number.isFinite(v) || (log && v <= 0)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  if (lo === Infinity) return log ? [1, 10] : [0, 1];
  if (log) return [lo, hi > lo ? hi : lo * 10];
  if (hi === lo) {
    const d = Math.abs(lo) > 0 ? Math.abs(lo) * 0.1 : 1;
    return [lo - d, hi + d];
  }
  const p = pad ? (hi - lo) * 0.05 : 0;
  return [lo - p, hi + p];
}

function frame(g, box, title, xlabel, ylabel) {
  g.strokeStyle = AXIS;
  g.lineWidth = 1;
  g.strokeRect(box.x0 + 0.5, box.y0 + 0.5, box.x1 - box.x0, box.y1 - box.y0);
  g.fillStyle = '#222';
  if (title) {
    g.font = 'bold 12px system-ui, sans-serif';
    g.textAlign = 'left';
    g.textBaseline = 'top';
    g.fillText(title, box.x0, 2);
    g.font = FONT;
  }
  if (xlabel) {
    g.textAlign = 'right';
    g.textBaseline = 'bottom';
    g.fillText(xlabel, box.x1, box.h - 1);
  }
  if (ylabel) {
    g.save();
    g.translate(11, (box.y0 + box.y1) / 2);
    g.rotate(-Math.PI / 2);
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(ylabel, 0, 0);
    g.restore();
  }
}

function legendBox(g, box, items, at = 'tr') {
  if (!items.length) return;
  const lh = 14;
  let wmax = 0;
  for (const it of items) wmax = Math.max(wmax, g.measureText(it.label).width);
  const bw = wmax + 34, bh = items.length * lh + 6;
  const x = at[1] === 'l' ? box.x0 + 4 : box.x1 - bw - 4;
  const y = at[0] === 'b' ? box.y1 - bh - 4 : box.y0 + 4;
  g.fillStyle = 'rgba(255,255,255,0.85)';
  g.fillRect(x, y, bw, bh);
  g.strokeStyle = '#ccc';
  g.strokeRect(x + 0.5, y + 0.5, bw, bh);
  items.forEach((it, i) => {
    const yy = y + 3 + lh * i + lh / 2;
    g.strokeStyle = it.color;
    g.fillStyle = it.color;
    g.globalAlpha = it.alpha ?? 1;
    if (it.shape) {
      marker(g, x + 14, yy, it.shape);
    } else {
      g.lineWidth = it.width || 1.5;
      g.setLineDash(it.dash || []);
      g.beginPath();
      g.moveTo(x + 4, yy);
      g.lineTo(x + 24, yy);
      g.stroke();
      g.setLineDash([]);
    }
    g.globalAlpha = 1;
    g.fillStyle = '#222';
    g.textAlign = 'left';
    g.textBaseline = 'middle';
    g.fillText(it.label, x + 28, yy);
  });
}

function marker(g, x, y, shape) {
  g.lineWidth = 1.5;
  g.beginPath();
  if (shape === 'o') {
    g.arc(x, y, 3.5, 0, 2 * Math.PI);
  } else {
    g.moveTo(x - 3.5, y - 3.5);
    g.lineTo(x + 3.5, y + 3.5);
    g.moveTo(x - 3.5, y + 3.5);
    g.lineTo(x + 3.5, y - 3.5);
  }
  g.stroke();
}

// Decade ticks (and labels) for a log axis on [lo, hi].
function logTicks(lo, hi) {
  const major = [], minor = [];
  for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)); ++e) {
    const d = Math.pow(10, e);
    if (d >= lo * 0.999 && d <= hi * 1.001) major.push(d);
    for (let k = 2; k < 10; ++k) if (d * k >= lo && d * k <= hi) minor.push(d * k);
  }
  return { major, minor };
}

// One pixel column of a curve: returns that the pen is down.
function column(g, pen, x, first, lo, hi, last) {
  if (pen) g.lineTo(x, first);
  else g.moveTo(x, first);
  if (lo !== first || hi !== first || last !== first) {
    g.lineTo(x, lo);
    g.lineTo(x, hi);
    g.lineTo(x, last);
  }
  return true;
}

export function linePlot(canvas, opt) {
  const { g, w, h } = setup(canvas);
  const series = opt.series || [];
  const box = { x0: 52, y0: opt.title ? 18 : 6, x1: w - 12, y1: h - 28, h };
  const logx = !!opt.logx;
  const xr = (opt.xrange || extent(series.map((s) => s.x), logx, false)).slice();
  if (!(xr[1] > xr[0])) xr[1] = xr[0] + 1;
  const yr = opt.yrange || extent(series.map((s) => s.y).concat((opt.marks || []).map((m) => [m.y0, m.y1])), false);
  const lx0 = logx ? Math.log10(xr[0]) : xr[0], lx1 = logx ? Math.log10(xr[1]) : xr[1];
  const X = (v) => box.x0 + ((logx ? Math.log10(v) : v) - lx0) / (lx1 - lx0) * (box.x1 - box.x0);
  const Y = (v) => box.y1 - (v - yr[0]) / (yr[1] - yr[0]) * (box.y1 - box.y0);

  // Grid and ticks.
  g.lineWidth = 1;
  g.fillStyle = AXIS;
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  const yt = niceTicks(yr[0], yr[1], Math.max(3, Math.round((box.y1 - box.y0) / 28))), ytext = tickText(yt);
  for (const t of yt) {
    const y = Math.round(Y(t)) + 0.5;
    g.strokeStyle = GRID;
    g.beginPath();
    g.moveTo(box.x0, y);
    g.lineTo(box.x1, y);
    g.stroke();
    g.fillText(ytext(t), box.x0 - 4, y);
  }
  g.textAlign = 'center';
  g.textBaseline = 'top';
  if (logx) {
    const { major, minor } = logTicks(xr[0], xr[1]);
    g.strokeStyle = '#f0f1f3';
    for (const t of minor) {
      const x = Math.round(X(t)) + 0.5;
      g.beginPath();
      g.moveTo(x, box.y0);
      g.lineTo(x, box.y1);
      g.stroke();
    }
    for (const t of major) xTick(g, box, X, t, fmt(t, 1));
  } else {
    const xt = niceTicks(xr[0], xr[1], Math.max(2, Math.round((box.x1 - box.x0) / 70))), xtext = tickText(xt);
    for (const t of xt) xTick(g, box, X, t, xtext(t));
  }
  frame(g, box, opt.title, opt.xlabel, opt.ylabel);

  // Curves, clipped to the box; breaks at missing values.
  g.save();
  g.beginPath();
  g.rect(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
  g.clip();
  // Pixel = value * a + b (x in log10 for a log axis).
  const ax = (box.x1 - box.x0) / (lx1 - lx0), bx = box.x0 - lx0 * ax;
  const ay = -(box.y1 - box.y0) / (yr[1] - yr[0]), by = box.y1 - yr[0] * ay;
  for (const s of series) {
    g.strokeStyle = s.color;
    g.lineWidth = s.width || 1.5;
    g.globalAlpha = s.alpha ?? 1;
    g.setLineDash(s.dash || []);
    g.beginPath();
    // Points in one pixel column are merged into its first, min, max and last
    // (what a line through all of them draws); missing values break the line.
    const xs = s.x, ys = s.y, n = Math.min(xs.length, ys.length);
    let pen = false, have = false, col = 0, f = 0, lo = 0, hi = 0, last = 0;
    for (let i = 0; i < n; ++i) {
      const xv = xs[i], yv = ys[i];
      if (xv === null || yv === null || yv - yv !== 0 || (logx && !(xv > 0))) {
        if (have) pen = column(g, pen, col, f, lo, hi, last);
        have = pen = false;
        continue;
      }
      const px = Math.round((logx ? Math.log10(xv) : xv) * ax + bx);
      let py = yv * ay + by;
      if (py < -1e4) py = -1e4;
      else if (py > 1e4) py = 1e4;
      if (have && px === col) {
        if (py < lo) lo = py;
        if (py > hi) hi = py;
        last = py;
      } else {
        if (have) pen = column(g, pen, col, f, lo, hi, last);
        col = px;
        f = lo = hi = last = py;
        have = true;
      }
    }
    if (have) column(g, pen, col, f, lo, hi, last);
    g.stroke();
  }
  g.setLineDash([]);
  g.globalAlpha = 1;
  const drawnMarks = [];
  for (const m of opt.marks || []) {
    if (!(m.x > 0) && logx) continue;
    if (m.y0 === null || m.y1 === null || !Number.isFinite(m.y0) || !Number.isFinite(m.y1)) continue;
    const x = X(m.x), w = m.width || 3.5;
    // A bar from y0 (a cap across it) to y1 (a dot), over a white halo.
    for (const [color, width] of [['#fff', w + 2.5], [m.color, w]]) {
      g.strokeStyle = color;
      g.lineWidth = width;
      g.beginPath();
      g.moveTo(x, Y(m.y0));
      g.lineTo(x, Y(m.y1));
      g.moveTo(x - 5, Y(m.y0));
      g.lineTo(x + 5, Y(m.y0));
      g.stroke();
    }
    g.fillStyle = m.color;
    g.beginPath();
    g.arc(x, Y(m.y1), w / 2 + 2.5, 0, 2 * Math.PI);
    g.fill();
    drawnMarks.push({ x: m.x, y0: m.y0, y1: m.y1, width: w, name: m.name || m.label || '' });
    if (m.label) {
      g.textAlign = 'left';
      g.textBaseline = 'middle';
      g.fillText(m.label, x + 4, (Y(m.y0) + Y(m.y1)) / 2);
    }
  }
  for (const v of opt.vlines || []) {
    if (logx ? !(v.x > xr[0] && v.x < xr[1]) : !(v.x > xr[0] && v.x < xr[1])) continue;
    const x = Math.round(X(v.x)) + 0.5;
    g.strokeStyle = v.color || '#999';
    g.lineWidth = 1;
    g.setLineDash([5, 3]);
    g.beginPath();
    g.moveTo(x, box.y0);
    g.lineTo(x, box.y1);
    g.stroke();
    g.setLineDash([]);
    if (v.label) {
      g.fillStyle = v.color || '#999';
      g.textAlign = 'right';
      g.textBaseline = 'bottom';
      g.fillText(v.label, x - 3, box.y1 - 2);
    }
  }
  for (const r of opt.hlines || []) {
    if (r.y < yr[0] || r.y > yr[1]) continue;
    g.strokeStyle = r.color || '#999';
    g.lineWidth = 1;
    g.setLineDash([2, 3]);
    g.beginPath();
    g.moveTo(box.x0, Y(r.y));
    g.lineTo(box.x1, Y(r.y));
    g.stroke();
    g.setLineDash([]);
  }
  g.restore();
  if (opt.note) {
    g.fillStyle = '#8a5a00';
    g.textAlign = 'left';
    g.textBaseline = 'bottom';
    g.fillText(opt.note, box.x0 + 4, box.y1 - 2);
  }
  if (opt.legend) legendBox(g, box, opt.legend, opt.legendAt);
  describe(canvas, {
    title: opt.title || '', xlabel: opt.xlabel || '', ylabel: opt.ylabel || '', xrange: xr, yrange: yr,
    series: series.map((s) => s.label || ''), marks: drawnMarks, note: opt.note || '',
    legend: (opt.legend || []).map((l) => l.label),
  });
}

// What a plot drew, for its readers (canvas.dataset.plot, JSON).
function describe(canvas, what) {
  canvas.dataset.plot = JSON.stringify(what);
}

// A vertical grid line at x = t, labelled below the box.
function xTick(g, box, X, t, label) {
  const x = Math.round(X(t)) + 0.5;
  g.strokeStyle = GRID;
  g.beginPath();
  g.moveTo(x, box.y0);
  g.lineTo(x, box.y1);
  g.stroke();
  g.fillText(label, x, box.y1 + 3);
}

// Grid lines and tick labels of linear axes [xlo, xhi] x [ylo, yhi] (X, Y: to pixels).
function linearGrid(g, box, xlo, xhi, ylo, yhi, X, Y) {
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  const yt = niceTicks(ylo, yhi, 4), ytext = tickText(yt);
  for (const t of yt) {
    const y = Math.round(Y(t)) + 0.5;
    g.strokeStyle = GRID;
    g.beginPath(); g.moveTo(box.x0, y); g.lineTo(box.x1, y); g.stroke();
    g.fillText(ytext(t), box.x0 - 4, y);
  }
  g.textAlign = 'center';
  g.textBaseline = 'top';
  const xt = niceTicks(xlo, xhi, Math.max(2, Math.round((box.x1 - box.x0) / 70))), xtext = tickText(xt);
  for (const t of xt) {
    const x = Math.round(X(t)) + 0.5;
    g.strokeStyle = GRID;
    g.beginPath(); g.moveTo(x, box.y0); g.lineTo(x, box.y1); g.stroke();
    g.fillText(xtext(t), x, box.y1 + 3);
  }
}

export function polePlot(canvas, opt) {
  const { g, w, h } = setup(canvas);
  const box = { x0: 52, y0: opt.title ? 18 : 6, x1: w - 12, y1: h - 28, h };
  const re = [], im = [];
  for (const s of opt.sets) for (const p of s.points) if (p && Number.isFinite(p[0]) && Number.isFinite(p[1])) {
    re.push(p[0]);
    im.push(p[1]);
  }
  if (opt.unitCircle && !opt.xrange) re.push(-1.05, 1.05), im.push(-1.05, 1.05);
  let [xlo, xhi] = opt.xrange || extent([re], false), [ylo, yhi] = opt.yrange || extent([im], false);
  if (!opt.unitCircle && !opt.xrange) {
    xhi = Math.max(xhi, 0);  // keep the imaginary axis in view
    const span = Math.max(xhi - xlo, 1e-9);
    xhi += span * 0.05;
  }
  // Equal scaling on both axes.
  const pxPerUnit = Math.min((box.x1 - box.x0) / (xhi - xlo), (box.y1 - box.y0) / (yhi - ylo));
  const cx = (xlo + xhi) / 2, cy = (ylo + yhi) / 2;
  const halfW = (box.x1 - box.x0) / pxPerUnit / 2, halfH = (box.y1 - box.y0) / pxPerUnit / 2;
  xlo = cx - halfW; xhi = cx + halfW; ylo = cy - halfH; yhi = cy + halfH;
  const X = (v) => box.x0 + (v - xlo) * pxPerUnit;
  const Y = (v) => box.y1 - (v - ylo) * pxPerUnit;

  g.fillStyle = AXIS;
  g.lineWidth = 1;
  linearGrid(g, box, xlo, xhi, ylo, yhi, X, Y);
  frame(g, box, opt.title, opt.unitCircle ? 'Re z' : 'Re s', opt.unitCircle ? 'Im z' : 'Im s');
  g.save();
  g.beginPath();
  g.rect(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
  g.clip();
  g.strokeStyle = '#999';
  g.beginPath(); g.moveTo(X(0), box.y0); g.lineTo(X(0), box.y1); g.stroke();
  g.beginPath(); g.moveTo(box.x0, Y(0)); g.lineTo(box.x1, Y(0)); g.stroke();
  if (opt.unitCircle) {
    g.strokeStyle = '#666';
    g.setLineDash([4, 3]);
    g.beginPath();
    g.arc(X(0), Y(0), pxPerUnit, 0, 2 * Math.PI);
    g.stroke();
    g.setLineDash([]);
  }
  for (const s of opt.sets) {
    g.strokeStyle = s.color;
    g.globalAlpha = s.alpha ?? 1;
    for (const p of s.points) if (p && Number.isFinite(p[0]) && Number.isFinite(p[1])) marker(g, X(p[0]), Y(p[1]), s.shape || 'x');
    g.globalAlpha = 1;
  }
  g.restore();
  if (opt.legend) legendBox(g, box, opt.legend, opt.legendAt);
  const inView = (p) => p && p[0] >= xlo && p[0] <= xhi && p[1] >= ylo && p[1] <= yhi;
  describe(canvas, {
    title: opt.title || '', xrange: [xlo, xhi], yrange: [ylo, yhi], legend: (opt.legend || []).map((l) => l.label),
    series: opt.sets.map((s) => s.label || ''), shown: opt.sets.map((s) => s.points.filter(inView).length),
  });
}

// A scatter of points (sweep overlays): sets [{x: [...], y: [...], color, shape, label}].
export function scatterPlot(canvas, opt) {
  const { g, w, h } = setup(canvas);
  const box = { x0: 52, y0: opt.title ? 18 : 6, x1: w - 12, y1: h - 28, h };
  const [xlo, xhi] = extent(opt.sets.map((s) => s.x), false);
  const [ylo, yhi] = extent(opt.sets.map((s) => s.y), false);
  const X = (v) => box.x0 + (v - xlo) / (xhi - xlo) * (box.x1 - box.x0);
  const Y = (v) => box.y1 - (v - ylo) / (yhi - ylo) * (box.y1 - box.y0);
  g.fillStyle = AXIS;
  linearGrid(g, box, xlo, xhi, ylo, yhi, X, Y);
  frame(g, box, opt.title, opt.xlabel, opt.ylabel);
  for (const s of opt.sets) {
    g.strokeStyle = s.color;
    for (let i = 0; i < s.x.length; ++i)
      if (Number.isFinite(s.x[i]) && Number.isFinite(s.y[i])) marker(g, X(s.x[i]), Y(s.y[i]), s.shape || 'o');
  }
  if (opt.legend) legendBox(g, box, opt.legend, opt.legendAt);
}
