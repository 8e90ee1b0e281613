#!/usr/bin/env node
// The vendored Foxglove IDL (idl/foxglove/*.idl) is what @foxglove/schemas generates: every
// file equals generateOmgIdl of its schema, and every type the live view's SceneUpdate and
// LocationFix use has its file. Regenerate with --write after updating the package.
// usage: node check_idl.js IDL_DIR [--write]
"use strict";
const fs = require("fs");
const path = require("path");
const { foxgloveMessageSchemas, foxgloveEnumSchemas } = require("@foxglove/schemas/internal");
const { generateOmgIdl } = require("@foxglove/schemas/dist/internal/generateOmgIdl.js");

const [dir, mode] = process.argv.slice(2);
if (!dir) {
  process.stderr.write("usage: node check_idl.js IDL_DIR [--write]\n");
  process.exit(2);
}
const needed = new Map();  // file stem -> schema
function visit(schema) {
  const stem = schema.name === "Timestamp" ? "Time" : schema.name;
  if (needed.has(stem)) return;
  needed.set(stem, schema);
  for (const f of schema.fields ?? []) {
    if (f.type.type === "nested") visit(f.type.schema);
    if (f.type.type === "enum") visit(f.type.enum);
  }
}
visit(foxgloveMessageSchemas.SceneUpdate);
visit(foxgloveMessageSchemas.LocationFix);

let bad = 0;
for (const [stem, schema] of needed) {
  const file = path.join(dir, `${stem}.idl`);
  const expected = generateOmgIdl(foxgloveMessageSchemas[schema.name] ?? foxgloveEnumSchemas[schema.name]);
  if (mode === "--write") {
    fs.writeFileSync(file, expected);
  } else if (!fs.existsSync(file) || fs.readFileSync(file, "utf8") !== expected) {
    process.stderr.write(`check_idl: ${file} differs from @foxglove/schemas\n`);
    bad += 1;
  }
}
const extra = fs.readdirSync(dir).filter((f) => f.endsWith(".idl") && !needed.has(f.slice(0, -4)));
for (const f of extra) process.stderr.write(`check_idl: ${f} is not used by SceneUpdate or LocationFix\n`);
console.log(`check_idl: ${needed.size} files, ${bad + extra.length} problem(s)`);
process.exit(bad + extra.length ? 1 : 0);
