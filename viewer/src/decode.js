// The scene's binaries: base64 text of a gzip stream (written by the mb-report-html crate):
// each mesh a glTF binary, the input points little-endian arrays, each 4-byte aligned, at the
// byte offsets the scene's JSON gives.

function base64ToBytes(text) {
  const bin = atob(text.replace(/\s+/g, ''));
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

export async function unpack(text) {
  const gz = base64ToBytes(text);
  // DecompressionStream reads from a Blob: no fetch, so file:// pages work.
  const stream = new Blob([gz]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(stream).arrayBuffer();
}

// A typed view of `count` elements at `offset` of `buffer`, checked against its length.
export function slice(buffer, kind, offset, count) {
  const size = kind === 'f32' ? 4 : 1;
  if (offset % 4 !== 0 || offset + count * size > buffer.byteLength) {
    throw new Error(`array at byte ${offset} of ${count} ${kind} overruns the ${buffer.byteLength}-byte scene data`);
  }
  if (kind === 'f32') return new Float32Array(buffer, offset, count);
  return new Uint8Array(buffer, offset, count);
}
