// Read .ktx2 files with ktx-parse and .dds files with three.js's DDSLoader (readers tamkit did
// not write) and print what they see as JSON: header fields and every level's bytes (base64).
import fs from "node:fs";
import { read } from "ktx-parse";
import { DDSLoader } from "three/examples/jsm/loaders/DDSLoader.js";

const out = {};
for (const file of process.argv.slice(2)) {
  const buf = fs.readFileSync(file);
  const bytes = new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
  const b64 = (u8) => Buffer.from(u8.buffer, u8.byteOffset, u8.byteLength).toString("base64");
  if (file.endsWith(".ktx2")) {
    const c = read(bytes);
    const dfd = c.dataFormatDescriptor[0];
    out[file] = {
      vkFormat: c.vkFormat, width: c.pixelWidth, height: c.pixelHeight, depth: c.pixelDepth,
      layerCount: c.layerCount, faceCount: c.faceCount, levelCount: c.levels.length,
      supercompression: c.supercompressionScheme, typeSize: c.typeSize,
      dfd: { colorModel: dfd.colorModel, transfer: dfd.transferFunction, primaries: dfd.colorPrimaries,
             bytesPlane: dfd.bytesPlane, samples: dfd.samples.map((s) => [s.bitOffset, s.bitLength, s.channelType]) },
      keyValue: Object.fromEntries(Object.entries(c.keyValue).map(([k, v]) => [k, typeof v === "string" ? v : b64(v)])),
      levels: c.levels.map((l) => b64(l.levelData)),
    };
  } else {
    const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength);
    const dds = new DDSLoader().parse(ab, true);
    out[file] = { width: dds.width, height: dds.height, mipmapCount: dds.mipmapCount, format: dds.format,
                  levels: dds.mipmaps.map((m) => b64(m.data)) };
  }
}
console.log(JSON.stringify(out));
