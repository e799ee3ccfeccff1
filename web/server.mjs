// A static file server for the built page, bound to 127.0.0.1 (used by serve.sh and the e2e).
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { extname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".css": "text/css",
  ".toml": "application/toml",
};

/** Serves `root` on 127.0.0.1:`port` (0 picks a free port); resolves to the server. */
export function serve(root, port = 0) {
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
      const file = normalize(join(root, path.endsWith("/") ? path + "index.html" : path));
      if (!file.startsWith(normalize(root))) throw new Error("outside the root");
      const headers = {
        "Content-Type": TYPES[extname(file)] ?? "application/octet-stream",
        "Cache-Control": "no-cache",
        "Vary": "Accept-Encoding",
      };
      // A precompressed copy beside the file (web/precompress.mjs), if the browser takes it.
      const accepts = String(req.headers["accept-encoding"] ?? "");
      let body = null;
      for (const [encoding, suffix] of [["br", ".br"], ["gzip", ".gz"]]) {
        if (body === null && accepts.includes(encoding)) {
          body = await readFile(file + suffix).catch(() => null);
          if (body !== null) headers["Content-Encoding"] = encoding;
        }
      }
      body ??= await readFile(file);
      res.writeHead(200, headers);
      res.end(body);
    } catch {
      res.writeHead(404, { "Content-Type": "text/plain" });
      res.end("not found");
    }
  });
  return new Promise((resolve) => server.listen(port, "127.0.0.1", () => resolve(server)));
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [root, port] = [process.argv[2], Number(process.argv[3] ?? 8080)];
  const server = await serve(root, port);
  console.log(`beamride is served at http://127.0.0.1:${server.address().port}/  (Ctrl-C stops)`);
}
