// Compares every pair of files with Dolos (@dodona/dolos-lib), the template's code not
// counting, and writes the pairs as JSON.
//
//   node dolos_pairs.mjs NODE_MODULES TEMPLATE OUT.json TOP FILE...
//
// NODE_MODULES: the folder npm installed dolos-lib into (build/similarity/node_modules).
// OUT.json: {"pairs": [{"left", "right", "similarity", "longest", "overlap",
// "leftCovered", "rightCovered", "leftTotal", "rightTotal", "fragments"}], "warnings"},
// the pairs sorted by similarity, most similar first; left and right are indices into
// FILE...; fragments (only for the TOP most similar pairs): [[leftStartRow, leftEndRow,
// rightStartRow, rightEndRow]], rows counted from 0; "template": {index: [[startRow,
// endRow]]}, where the template's k-grams lie in each file of the TOP pairs.
// Exit status: 0 done, 1 Dolos failed (the reason on stderr), 2 usage.
import { writeFileSync, renameSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";

const [modules, template, out, top, ...files] = process.argv.slice(2);
if (!modules || !template || !out || !(Number(top) >= 0) || files.length < 2) {
  process.stderr.write("usage: node dolos_pairs.mjs NODE_MODULES TEMPLATE OUT.json TOP FILE FILE...\n");
  process.exit(2);
}

try {
  const { Dolos } = await import(pathToFileURL(join(modules, "@dodona/dolos-lib/dist/index.js")).href);
  // C++ whatever the extension; every pair, however little it shares.
  const dolos = new Dolos({ language: "cpp", minSimilarity: 0, limitResults: null });
  const report = await dolos.analyzePaths(files, template);
  const index = new Map(report.files.map((f) => [f, files.indexOf(f.path)]));
  // k-grams of a file that are the template's, counted as Pair counts its covered and
  // total k-grams: every occurrence (Dolos's own Pair.similarity subtracts each template
  // fingerprint once however often it occurs, so that two identical files that repeat
  // a template line score below 1).
  const templateKgrams = new Map(report.entries().map((e) => [e.file,
    Array.from(e.ignored).reduce((n, shared) => n + shared.occurrencesOf(e.file).length, 0)]));
  const similarity = (p) => {
    const own = p.leftTotal + p.rightTotal - templateKgrams.get(p.leftFile) - templateKgrams.get(p.rightFile);
    return own > 0 ? (p.leftCovered + p.rightCovered) / own : 0;
  };
  const pairs = report.allPairs().map((p) => ({ p, s: similarity(p) })).sort((a, b) => b.s - a.s);
  const rows = pairs.map(({ p, s }, rank) => ({
    left: index.get(p.leftFile),
    right: index.get(p.rightFile),
    similarity: s,
    longest: p.longest,
    overlap: p.overlap,
    leftCovered: p.leftCovered,
    rightCovered: p.rightCovered,
    leftTotal: p.leftTotal,
    rightTotal: p.rightTotal,
    fragments: rank < Number(top)
      ? p.buildFragments().map((f) => [f.leftSelection.startRow, f.leftSelection.endRow,
                                       f.rightSelection.startRow, f.rightSelection.endRow])
      : [],
  }));
  // The rows of the template's k-grams in each file of the top pairs, to grey them.
  const shown = new Set(rows.slice(0, Number(top)).flatMap((r) => [r.left, r.right]));
  const templateRows = {};
  for (const e of report.entries()) {
    if (!shown.has(index.get(e.file)))
      continue;
    templateRows[index.get(e.file)] = Array.from(e.ignored).flatMap((shared) =>
      shared.occurrencesOf(e.file).map((o) => [o.side.location.startRow, o.side.location.endRow]));
  }
  writeFileSync(out + ".tmp", JSON.stringify({ pairs: rows, template: templateRows, warnings: report.warnings }));
  renameSync(out + ".tmp", out);
} catch (e) {
  process.stderr.write(`Dolos failed: ${e && e.stack ? e.stack : e}\n`);
  process.exit(1);
}
