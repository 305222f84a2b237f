// Where a matrix entry's accepted values end: the entries of Q, R and each
// Γ case that the library checks as a whole (controls()' "matrices": Q
// symmetric ⪰ 0 and R symmetric ≻ 0, eq. 8, in the LQ design; Γ's symmetric
// part ⪰ 0, eq. 7, when the file is read). This is presentation only: the
// slider spans what can be accepted and shows where that ends. The library
// still decides: a value it refuses is sent, and its message shown.
//
// The bound is that of the 2×2 principal minor of rows i and j. With
// S = (M + Mᵀ)/2 (M itself for Q and R), S ⪰ 0 needs S_ii ≥ 0, S_jj ≥ 0 and
// S_ii S_jj − S_ij² ≥ 0 for every pair i, j. So, with every other entry held:
//   - a symmetric pair t = M_ij = M_ji (Q, R): S_ij = t, |t| ≤ √(S_ii S_jj);
//   - one entry t = Γ_ij of a Γ (which need not be symmetric):
//     S_ij = (t + Γ_ji)/2, so |t + Γ_ji| ≤ 2√(Γ_ii Γ_jj), i.e.
//     t ∈ [−Γ_ji − 2√(Γ_ii Γ_jj), −Γ_ji + 2√(Γ_ii Γ_jj)]
//     (Γ₁₁ = 1, Γ₂₂ = 10, Γ₁₂ = 0: Γ₂₁ ∈ [−6.325, 6.325]);
//   - a diagonal entry t = M_ii: t ≥ S_ij²/S_jj for every j ≠ i with S_jj > 0,
//     and t ≥ 0.
// For a 2×2 matrix (the case study's) this is exact; for a larger one it is
// necessary only: the library may refuse a value inside it. For R (≻ 0) the
// same bounds hold with strict inequalities: the interval is open.
import { S } from './state.js';
import { toNumber } from './scale.js';

// The matrix of controls()' "matrices" by name.
export const matrixOf = (name) => ((S.doc && S.doc.info.matrices) || []).find((m) => m.name === name) || null;

// The matrix's entries as they are now: the file's, with the values set.
function current(m) {
  return m.value.map((row, i) =>
    row.map((v, j) => {
      const p = `${m.name}[${i}][${j}]`;
      return S.set.has(p) ? toNumber(S.set.get(p)) : v;
    }));
}

// The feasible interval {lo, hi, open, why} of control c's entry (its
// "matrix": {name, row, col}; "paths" for a symmetric pair), or null when the
// library checks nothing of it that one entry decides.
export function feasibleOf(c) {
  if (!c.matrix) return null;
  const m = matrixOf(c.matrix.name);
  if (!m) return null;
  const M = current(m);
  const i = c.matrix.row, j = c.matrix.col, n = M.length;
  if (!M.every((r) => r.length === n && r.every(Number.isFinite))) return null;
  const sym = (a, b) => (M[a][b] + M[b][a]) / 2;
  const open = m.requires === 'pd';
  const sub = (a, b) => `${m.symbol}${'₀₁₂₃₄₅₆₇₈₉'[a + 1] || a + 1}${'₀₁₂₃₄₅₆₇₈₉'[b + 1] || b + 1}`;
  const minor = n > 2 ? ' (the 2×2 minor\'s bound: with n > 2 the library may refuse values inside it)' : '';
  if (i === j) {
    let lo = 0;
    for (let k = 0; k < n; ++k) if (k !== i && M[k][k] > 0) lo = Math.max(lo, sym(i, k) ** 2 / M[k][k]);
    return { lo, hi: Infinity, open, why: `${sub(i, i)} ${open ? '>' : '≥'} ${fmtBound(lo)}: ${m.symbol}${m.symmetric ? '' : "'s symmetric part"} must be positive ${open ? 'definite' : 'semidefinite'}${minor}` };
  }
  if (M[i][i] < 0 || M[j][j] < 0) return null; // a diagonal entry is refused already
  const r = Math.sqrt(M[i][i] * M[j][j]);
  const paired = c.paths && c.paths.length === 2;
  if (m.symmetric && !paired) // one entry of a symmetric matrix alone: only its mirror's value
    return { lo: M[j][i], hi: M[j][i], open: false, why: `${sub(i, j)} = ${sub(j, i)}: ${m.symbol} must be symmetric` };
  const [lo, hi] = paired ? [-r, r] : [-M[j][i] - 2 * r, -M[j][i] + 2 * r];
  const le = open ? '<' : '≤';
  const [a, b] = [Math.min(i, j), Math.max(i, j)];
  const what = paired
    ? `|${sub(i, j)}| ${le} √(${sub(a, a)} ${sub(b, b)}) = ${fmtBound(r)}`
    : `|${sub(i, j)} + ${sub(j, i)}| ${le} 2√(${sub(a, a)} ${sub(b, b)}) = ${fmtBound(2 * r)}`;
  return { lo, hi, open, why: `${what}: ${m.symbol}${m.symmetric ? '' : "'s symmetric part"} must be positive ${open ? 'definite' : 'semidefinite'}${minor}` };
}

const fmtBound = (v) => String(Number(v.toPrecision(4)));
