// Load for hamilton serve (a benchmark, not a test): S students log in from LINKS.csv and each
// posts N answers, C at a time overall, over keep-alive connections; prints graded answers/s
// and latency percentiles. Bounded: S·N requests, and it gives up after 120 s.
//   node bench/serve_load.js LINKS.csv [N=20] [C=50]
"use strict";
const fs = require("node:fs");
const http = require("node:http");

const [linksFile, nArg, cArg] = process.argv.slice(2);
const N = Number(nArg || 20), C = Number(cArg || 50);
const agent = new http.Agent({ keepAlive: true, maxSockets: C });
const links = fs.readFileSync(linksFile, "utf8").trim().split(/\r?\n/).slice(1).map((l) => l.split(",").pop());

function request(url, { method = "GET", headers = {}, body } = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request(url, { method, headers, agent }, (res) => {
      let data = "";
      res.on("data", (d) => { data += d; });
      res.on("end", () => resolve({ status: res.statusCode, headers: res.headers, body: data }));
    });
    req.on("error", reject);
    if (body) req.write(body);
    req.end();
  });
}

async function main() {
  const deadline = Date.now() + 120000;
  const students = [];
  for (const link of links) {
    const r = await request(link);
    const cookie = r.headers["set-cookie"][0].split(";")[0];
    const me = JSON.parse((await request(new URL("/api/me", link), { headers: { Cookie: cookie } })).body);
    students.push({ base: new URL("/", link), cookie, csrf: me.csrf });
  }
  const jobs = [];
  for (let i = 0; i < N; i++) for (const s of students) jobs.push([s, i]);
  const latencies = [];
  let next = 0, errors = 0;
  const start = process.hrtime.bigint();
  async function worker() {
    while (next < jobs.length && Date.now() < deadline) {
      const [s, i] = jobs[next++];
      const body = JSON.stringify({ question: "q1", answer: `${i}+13i+8j+13k` });
      const t0 = process.hrtime.bigint();
      const r = await request(new URL("/api/answer", s.base), {
        method: "POST", body,
        headers: { Cookie: s.cookie, "X-CSRF-Token": s.csrf, "Content-Type": "application/json" },
      });
      latencies.push(Number(process.hrtime.bigint() - t0) / 1e6);
      if (r.status !== 200) errors++;
    }
  }
  await Promise.all(Array.from({ length: C }, worker));
  const seconds = Number(process.hrtime.bigint() - start) / 1e9;
  latencies.sort((a, b) => a - b);
  const p = (q) => latencies[Math.min(latencies.length - 1, Math.floor(q * latencies.length))].toFixed(1);
  console.log(`${students.length} students × ${N} answers, ${C} in flight: ${latencies.length} in ${seconds.toFixed(2)} s = ` +
    `${(latencies.length / seconds).toFixed(0)} graded answers/s; latency p50 ${p(0.5)} ms, p99 ${p(0.99)} ms; non-200: ${errors}`);
  agent.destroy();
}
main().catch((e) => { console.error(e); process.exit(1); });
