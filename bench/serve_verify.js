// After bench/serve_kill9.sh's restart: logs in as the teacher and checks that every answer
// in ACKS (student<TAB>answer lines, from serve_load.js --acks) is among the stored attempts.
//   node bench/serve_verify.js TEACHER_LINK ACKS
// Prints the counts; exit 1 if any acknowledged answer is missing.
"use strict";
const fs = require("node:fs");
const http = require("node:http");

const [teacherLink, acksFile] = process.argv.slice(2);

function get(url, headers = {}) {
  return new Promise((resolve, reject) => {
    http.get(url, { headers }, (res) => {
      let data = "";
      res.on("data", (d) => { data += d; });
      res.on("end", () => resolve({ status: res.statusCode, headers: res.headers, body: data }));
    }).on("error", reject);
  });
}

async function main() {
  const login = await get(teacherLink);
  const cookie = login.headers["set-cookie"][0].split(";")[0];
  const r = await get(new URL("/api/attempts", teacherLink), { Cookie: cookie });
  if (r.status !== 200) throw new Error(`/api/attempts: HTTP ${r.status} ${r.body}`);
  const stored = new Set(JSON.parse(r.body).attempts.map((a) => `${a.student}\t${a.answer}`));
  const acks = fs.readFileSync(acksFile, "utf8").split("\n").filter(Boolean);
  const missing = acks.filter((a) => !stored.has(a));
  console.log(`acknowledged before the kill: ${acks.length}; stored after the restart: ${stored.size} ` +
    `(${stored.size - acks.length + missing.length} in flight and stored unacknowledged); acknowledged but missing: ${missing.length}`);
  for (const m of missing.slice(0, 10)) console.log(`missing: ${m}`);
  process.exit(missing.length ? 1 : 0);
}
main().catch((e) => { console.error(e); process.exit(1); });
