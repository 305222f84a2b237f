// The exports: the scenario with the current values (the reply's "resolved"
// text, which adrc reads back) and the facade's emit_header() of one case.
import { $, download, baseName } from './dom.js';
import { showError, clearError } from './messages.js';
import { call } from './rpc.js';
import { S } from './state.js';

export function exportToml() {
  if (!S.result) return;
  download(baseName(S.doc.source), S.result.reply.resolved, 'application/toml');
}

export async function exportHeader() {
  if (!S.doc) return;
  const req = { text: S.doc.text, source: S.doc.source, set: [...S.set.entries()], case: $('header-case').value };
  if (S.setText.size) req.set_text = [...S.setText.entries()];
  const m = await call('emit_header', req);
  if (m.superseded) return;
  if (!m.reply.ok) return showError(m.reply.error, m.reply.stage);
  clearError();
  download(m.reply.file_name, m.reply.header, 'text/x-c');
}
