// The page's decoding of the data block (src/view/web/decode.js) against bytes made here.
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {createRequire} from 'node:module';

const require = createRequire(import.meta.url);
const FV = require('../../src/view/web/decode.js');

const b64 = (typed) => Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength).toString('base64');

test('base64 of every length decodes to the same bytes', () => {
  for (let n = 0; n < 40; n++) {
    const bytes = Uint8Array.from({length: n}, (_, i) => (i * 37 + n) & 255);
    assert.deepEqual([...FV.base64ToBytes(Buffer.from(bytes).toString('base64'))], [...bytes]);
  }
});

test('f64, f32, u8 and u32 arrays keep values and shape', () => {
  const f64 = new Float64Array([0.1, -2.5e300, NaN, 7]);
  const d = FV.decodeArray({dtype: 'f64', shape: [2, 2], b64: b64(f64)});
  assert.deepEqual(d.shape, [2, 2]);
  assert.ok(d instanceof Float64Array);
  assert.equal(d[0], 0.1);
  assert.equal(d[1], -2.5e300);
  assert.ok(Number.isNaN(d[2]));
  const f32 = new Float32Array([1.5, -3.25, 1e-7]);
  assert.deepEqual([...FV.decodeArray({dtype: 'f32', shape: [3], b64: b64(f32)})], [...f32]);
  const u8 = new Uint8Array([0, 128, 255]);
  assert.deepEqual([...FV.decodeArray({dtype: 'u8', shape: [3], b64: b64(u8)})], [0, 128, 255]);
  const u32 = new Uint32Array([0, 300, 4294967295]);
  assert.deepEqual([...FV.decodeArray({dtype: 'u32', shape: [3], b64: b64(u32)})], [0, 300, 4294967295]);
});

test('i16 arrays are dequantized per column, -32768 is NaN', () => {
  const raw = new Int16Array([-32767, 0, 32767, 100, -32768, 5]);
  const d = FV.decodeArray({dtype: 'i16', shape: [2, 3], scale: [0.5, 2, 1], offset: [10, 0, -1], b64: b64(raw)});
  assert.ok(Math.abs(d[0] - (10 - 32767 * 0.5)) < 1e-2);
  assert.equal(d[1], 0);
  assert.equal(d[2], 32766);
  assert.equal(d[3], 60);
  assert.ok(Number.isNaN(d[4]));
  assert.equal(d[5], 4);
});

test('a byte count that does not match the shape is an error', () => {
  assert.throws(() => FV.decodeArray({dtype: 'f32', shape: [3], b64: b64(new Float32Array(2))}), /holds 8 bytes/);
  assert.throws(() => FV.decodeArray({dtype: 'x9', shape: [1], b64: ''}), /unknown dtype/);
});

test('decodeAll replaces typed arrays anywhere and leaves the rest', () => {
  const v = FV.decodeAll({a: 1, s: 'x', list: [{dtype: 'u8', shape: [1], b64: 'Bw=='}], nested: {n: null}});
  assert.equal(v.a, 1);
  assert.equal(v.s, 'x');
  assert.equal(v.list[0][0], 7);
  assert.equal(v.nested.n, null);
});

test('members named for later stay encoded until decodeLater', () => {
  const pending = [];
  const enc = {dtype: 'u8', shape: [1], b64: 'Bw=='};
  const v = FV.decodeAll({robots: [{truth: enc, scans: {time: enc}}]}, ['scans'], pending);
  assert.equal(v.robots[0].truth[0], 7);
  assert.equal(v.robots[0].scans.time.b64, 'Bw==');
  assert.equal(pending.length, 1);
  FV.decodeLater(pending);
  assert.equal(v.robots[0].scans.time[0], 7);
  assert.equal(pending.length, 0);
});
