// Bundle the viewer (three.js included) into one file for the Python package.
import { build } from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";

await build({
  entryPoints: ["src/main.js"],
  bundle: true,
  minify: true,
  format: "iife",
  target: "es2020",
  outfile: "dist/viewer.js",
  legalComments: "eof",
});
mkdirSync("../src/modalmotion/viewer/static", { recursive: true });
copyFileSync("dist/viewer.js", "../src/modalmotion/viewer/static/viewer.js");
console.log("wrote dist/viewer.js and src/modalmotion/viewer/static/viewer.js");
