// Small DOM helpers shared by the page's modules.

export const $ = (id) => document.getElementById(id);

// Text for HTML (element content and attribute values in double quotes).
export const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

// Digits as subscripts: sub(1) = '₁'.
export const sub = (k) => String(k).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[d]);

export function fillSelect(sel, names) {
  sel.replaceChildren(...names.map((n) => new Option(n, n)));
}

// Saves text as a file of the given name (the browser's download).
export function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.append(a);
  a.click();
  setTimeout(() => (URL.revokeObjectURL(a.href), a.remove()), 1000);
}

export const baseName = (s) => s.split(/[\\/]/).pop();
