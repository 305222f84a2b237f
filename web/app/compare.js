// Compare mode: #pin keeps the current result drawn (dotted, lighter) and the
// metric table shows each value's change from it; #unpin drops it.
import { $ } from './dom.js';
import { formatValue } from './scale.js';
import { S } from './state.js';
import { drawAll } from './draw.js';

export function pin() {
  if (!S.result) return;
  const changes = S.result.set.map(([p, v]) => `${p} = ${formatValue(v)}`)
    .concat(S.result.setText.map(([p, v]) => `${p} = "${v}"`));
  S.pinned = {
    reply: S.result.reply,
    label: `${S.doc.info.name}${changes.length ? ' with ' + changes.join(', ') : ' (file values)'}`,
  };
  $('unpin').disabled = false;
  drawAll();
}

export function unpin() {
  S.pinned = null;
  $('unpin').disabled = true;
  if (S.result) drawAll();
}
