// A control's values: the slider's scale around the file's value, and the
// number field's text (the facade spells infinities "inf" / "-inf").

export const STEPS = 1000; // slider positions

// The slider's scale around a value: log over a decade each side for a
// nonzero value (by magnitude, sign kept), linear from 0 for a zero Γ entry.
// With a feasible interval {lo, hi} of finite ends (an off-diagonal entry of
// Q, R or Γ, feasible.js), linear over it (widened to v if v lies outside),
// its values rounded inwards so that an end stays accepted.
export function scaleAround(v, control, feasible) {
  const integer = !!control.integer;
  if (feasible && Number.isFinite(feasible.lo) && Number.isFinite(feasible.hi) && Number.isFinite(v)) {
    const sc = { log: false, lo: Math.min(feasible.lo, v), hi: Math.max(feasible.hi, v), integer, bounded: feasible };
    if (sc.hi === sc.lo) sc.fixed = true; // nothing else is accepted: the slider is disabled
    return sc;
  }
  if (!Number.isFinite(v)) return { log: true, sign: v < 0 ? -1 : 1, lo: 1, hi: 1000, integer };
  if (v === 0) {
    if (control.group === 'gamma') return { log: false, lo: 0, hi: 100, integer };
    return { log: false, lo: -1, hi: 1, integer };
  }
  const a = Math.abs(v);
  if (integer && a < 10) return { log: false, lo: v > 0 ? 0 : -10 * a, hi: v > 0 ? 10 * a : 0, integer };
  return { log: true, sign: Math.sign(v), lo: a / 10, hi: a * 10, integer };
}

export function fromSlider(sc, p) {
  const f = p / STEPS;
  let v;
  if (!sc.log) v = sc.lo + f * (sc.hi - sc.lo);
  else if (sc.sign > 0) v = sc.lo * Math.pow(sc.hi / sc.lo, f);
  else v = -sc.hi * Math.pow(sc.lo / sc.hi, f); // left: most negative
  if (sc.integer) return Math.round(v);
  return round4(v, sc.bounded);
}

// v to four significant digits; inside a feasible interval, rounded towards
// its inside (an open end, of a definite matrix, is kept off by 1e-4 relative).
function round4(v, f) {
  const r = Number(v.toPrecision(4));
  if (!f || (r >= f.lo && r <= f.hi && !(f.open && (r === f.lo || r === f.hi)))) return r;
  if (!(v >= f.lo - 1e-9 * Math.abs(f.lo) && v <= f.hi + 1e-9 * Math.abs(f.hi))) return r; // outside: as is
  const span = f.hi - f.lo, shrink = f.open ? 1e-4 * span : 0;
  const c = Math.min(f.hi - shrink, Math.max(f.lo + shrink, v));
  const digits = Math.pow(10, Math.floor(Math.log10(Math.abs(c) || 1)) - 3);
  return Number((r > c ? Math.floor(c / digits) * digits : Math.ceil(c / digits) * digits).toPrecision(4));
}

// A slider end as its label shows it (the value the slider gives there).
export const endValue = (sc, atHi) => fromSlider(sc, atHi ? STEPS : 0);

export function toSlider(sc, v) {
  if (!Number.isFinite(v)) return v > 0 ? STEPS : 0;
  let f;
  if (sc.fixed) f = 0.5;
  else if (!sc.log) f = (v - sc.lo) / (sc.hi - sc.lo);
  else if (v * sc.sign <= 0) f = sc.sign > 0 ? 0 : 1;
  else if (sc.sign > 0) f = Math.log(v / sc.lo) / Math.log(sc.hi / sc.lo);
  else f = Math.log(-v / sc.hi) / Math.log(sc.lo / sc.hi);
  return Math.round(Math.max(0, Math.min(1, f)) * STEPS);
}

export function inScale(sc, v) {
  if (!Number.isFinite(v)) return false;
  if (!sc.log) return v >= sc.lo && v <= sc.hi;
  return v * sc.sign > 0 && Math.abs(v) >= sc.lo * (1 - 1e-12) && Math.abs(v) <= sc.hi * (1 + 1e-12);
}

// A value of the facade (a number, "inf", "-inf", null) as a number.
export const toNumber = (v) => (v === 'inf' ? Infinity : v === '-inf' ? -Infinity : v === null ? NaN : v);

export function formatValue(v) {
  if (v === 'inf' || v === Infinity) return 'inf';
  if (v === '-inf' || v === -Infinity) return '-inf';
  if (v === null || v === undefined) return '';
  return String(v);
}

// A typed number, "inf" / "-inf" (the facade's spelling of infinities); null
// for text that is not a number, {overflow: true} for one beyond a double.
export function parseNumber(text) {
  const t = text.trim();
  if (/^[+]?(inf|infinity)$/i.test(t)) return 'inf';
  if (/^-(inf|infinity)$/i.test(t)) return '-inf';
  if (t === '' || !/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : { overflow: true };
}
