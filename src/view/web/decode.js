// Typed arrays of the data block: {"dtype", "shape", "b64", ["scale", "offset"]}, little-endian
// bytes in base64 (src/view/json_writer.hpp writes them). i16 arrays are quantized values:
// value = raw * scale[c] + offset[c] for column c (the last axis); raw -32768 is NaN.
(function (FV) {
  'use strict';

  const TYPES = {
    f64: Float64Array, f32: Float32Array, i16: Int16Array, u8: Uint8Array, u32: Uint32Array,
  };

  function base64ToBytes(s) {
    // Native where the browser has it (Chromium 140+): several times faster than atob.
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(s);
    const bin = atob(s);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  function isTyped(v) {
    return v !== null && typeof v === 'object' && typeof v.dtype === 'string' &&
      typeof v.b64 === 'string' && Array.isArray(v.shape);
  }

  // One typed array; its shape is attached as `.shape`.
  function decodeArray(v) {
    const Type = TYPES[v.dtype];
    if (!Type) throw new Error('unknown dtype ' + v.dtype);
    const bytes = base64ToBytes(v.b64);
    const count = v.shape.reduce((a, b) => a * b, 1);
    if (bytes.length !== count * Type.BYTES_PER_ELEMENT)
      throw new Error('array of shape [' + v.shape + '] holds ' + bytes.length + ' bytes');
    // A fresh Uint8Array starts at offset 0 of its own buffer: aligned for every type.
    let out = new Type(bytes.buffer, 0, count);
    if (v.dtype === 'i16' && v.scale) {
      const cols = v.scale.length;
      const f = new Float32Array(count);
      for (let i = 0; i < count; i++) {
        const c = i % cols;
        f[i] = out[i] === -32768 ? NaN : out[i] * v.scale[c] + v.offset[c];
      }
      out = f;
    }
    out.shape = v.shape.slice();
    return out;
  }

  // Every typed array anywhere in `v` decoded in place of its description. Members named in
  // `later` (e.g. scans, particles: most of a page's bytes) are left as they are and listed in
  // `pending` as [object, key] for decodeLater, so the page can answer input before they are read.
  function decodeAll(v, later, pending) {
    if (isTyped(v)) return decodeArray(v);
    if (Array.isArray(v)) return v.map((x) => decodeAll(x, later, pending));
    if (v !== null && typeof v === 'object') {
      const out = {};
      for (const k of Object.keys(v)) {
        if (later && later.includes(k) && pending) {
          out[k] = v[k];
          pending.push([out, k]);
        } else {
          out[k] = decodeAll(v[k], later, pending);
        }
      }
      return out;
    }
    return v;
  }

  // Decodes what decodeAll left for later.
  function decodeLater(pending) {
    for (const [obj, k] of pending) obj[k] = decodeAll(obj[k]);
    pending.length = 0;
  }

  FV.base64ToBytes = base64ToBytes;
  FV.decodeArray = decodeArray;
  FV.decodeAll = decodeAll;
  FV.decodeLater = decodeLater;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
