// Stores each given file precompressed beside itself, FILE.br (Brotli, quality 9) and FILE.gz
// (gzip, level 9), for web/server.mjs and static hosts that serve precompressed files.
import { readFileSync, writeFileSync } from "node:fs";
import { brotliCompressSync, constants, gzipSync } from "node:zlib";

for (const file of process.argv.slice(2)) {
  const body = readFileSync(file);
  writeFileSync(`${file}.br`, brotliCompressSync(body, {
    params: {
      [constants.BROTLI_PARAM_QUALITY]: 9,
      [constants.BROTLI_PARAM_SIZE_HINT]: body.length,
    },
  }));
  writeFileSync(`${file}.gz`, gzipSync(body, { level: 9 }));
}
