import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
const file = process.argv[2];
const code = readFileSync(file, 'utf8');
const map = JSON.parse(readFileSync(file + '.map', 'utf8'));
const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const lines = code.split('\n');
const bytes = new Map();
let src = 0;
const mlines = map.mappings.split(';');
for (let li = 0; li < mlines.length; li++) {
  const line = lines[li] ?? '';
  let col = 0;
  const segs = [];
  for (const seg of mlines[li].split(',')) {
    if (!seg) continue;
    const vals = [];
    let v = 0,
      shift = 0;
    for (const ch of seg) {
      let d = B64.indexOf(ch);
      v += (d & 31) << shift;
      if (d & 32) shift += 5;
      else {
        vals.push(v & 1 ? -(v >> 1) : v >> 1);
        v = 0;
        shift = 0;
      }
    }
    col += vals[0];
    if (vals.length > 1) src += vals[1];
    segs.push([col, vals.length > 1 ? src : -1]);
  }
  for (let i = 0; i < segs.length; i++) {
    const end = i + 1 < segs.length ? segs[i + 1][0] : line.length;
    const s = segs[i][1] < 0 ? '?' : map.sources[segs[i][1]];
    bytes.set(s, (bytes.get(s) ?? 0) + (end - segs[i][0]));
  }
}
const total = code.length;
console.log('total', total, 'gzip', gzipSync(code, { level: 9 }).length);
const dirs = new Map();
for (const [s, b] of bytes) {
  const d = s
    .replace(/^(\.\.\/)+/, '')
    .split('/')
    .slice(0, 2)
    .join('/');
  dirs.set(d, (dirs.get(d) ?? 0) + b);
}
console.log(
  [...dirs]
    .sort((a, b) => b[1] - a[1])
    .map(([d, b]) => `${d} ${b}`)
    .join('\n'),
);
console.log('--- top files');
console.log(
  [...bytes]
    .sort((a, b) => b[1] - a[1])
    .slice(0, Number(process.argv[3] ?? 45))
    .map(([d, b]) => `${d.replace(/^(\.\.\/)+/, '')} ${b}`)
    .join('\n'),
);
