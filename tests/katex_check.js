// Renders every math span of `shadestep solve PROBLEM` (Markdown) with Debian's KaTeX,
// as GitHub and pandoc would, and fails on the first span KaTeX rejects.
// Usage: node katex_check.js SHADESTEP PROBLEM.json [more solve arguments…]
"use strict";
const { execFileSync } = require("child_process");
const katex = require("/usr/share/nodejs/katex");

const [binary, problem, ...extra] = process.argv.slice(2);
const markdown = execFileSync(binary, ["solve", problem, ...extra], { encoding: "utf8" });

// Display math: $$ … $$ (over several lines); inline math: $ … $ on one line, where an
// escaped \$ is text, not a delimiter.
const spans = [];
const text = markdown.replace(/\$\$([\s\S]*?)\$\$/g, (_, body) => {
  spans.push({ body, display: true });
  return "";
});
for (const line of text.split("\n")) {
  const re = /(?<!\\)\$((?:[^$\\]|\\.)+?)\$/g;
  let m;
  while ((m = re.exec(line)) !== null) spans.push({ body: m[1], display: false });
}
if (spans.length === 0) {
  console.error("no math found in the output");
  process.exit(1);
}
let failed = 0;
for (const { body, display } of spans) {
  try {
    katex.renderToString(body, { displayMode: display, throwOnError: true, strict: "error" });
  } catch (e) {
    failed++;
    console.error(`KaTeX rejects ${display ? "$$" : "$"}${body.trim()}${display ? "$$" : "$"}: ${e.message}`);
  }
}
console.log(`${spans.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
