// Load for hamilton serve (a benchmark, not a test): the students of LINKS.csv log in, then
// each posts N answers one after another over its own keep-alive connection, C students at
// once (default: all of them); prints graded answers/s and latency percentiles.
// Bounded: students × N requests, and it gives up after 120 s.
//   node bench/serve_load.js LINKS.csv [N=20] [C=all] [--rate R] [--close] [--acks FILE] [--kill-pid PID --kill-after K]
// --rate R: open loop instead: the students together offer R answers/s (each student its
// share, evenly spaced, phases spread), still one at a time each; latency is counted from
// the answer's scheduled time, so falling behind shows (no coordinated omission).
// --close: a new connection for every request (Connection: close) instead of keep-alive.
// --acks FILE: writes every acknowledged answer as "student<TAB>answer" (bench/serve_kill9.sh).
// --kill-pid PID --kill-after K: SIGKILLs PID once K answers are acknowledged; the students
// then stop at their first failed request.
"use strict";
const fs = require("node:fs");
const http = require("node:http");

const args = process.argv.slice(2);
function option(name) {
  const i = args.indexOf(name);
  if (i < 0) return undefined;
  const v = args[i + 1];
  args.splice(i, 2);
  return v;
}
const acksFile = option("--acks");
const killPid = option("--kill-pid");
const killAfter = Number(option("--kill-after") || 0);
const rate = Number(option("--rate") || 0);
const close = args.includes("--close");
if (close) args.splice(args.indexOf("--close"), 1);
const [linksFile, nArg, cArg] = args;
const N = Number(nArg || 20);
const rows = fs.readFileSync(linksFile, "utf8").trim().split(/\r?\n/).slice(1).map((l) => l.split(","));
const C = Number(cArg || rows.length);

// Requests in flight. A request on a keep-alive socket that dies under it can be left with
// no event and no timer, and node then exits (status 0) with the run unfinished: each
// request has its own timer (30 s), and after the SIGKILL those still open are ended.
const inflight = new Set();

function request(agent, url, { method = "GET", headers = {}, body } = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request(url, { method, headers, agent }, (res) => {
      let data = "";
      res.on("data", (d) => { data += d; });
      res.on("end", () => { done(); resolve({ status: res.statusCode, headers: res.headers, body: data }); });
    });
    const timer = setTimeout(() => req.destroy(new Error("timeout")), 30000);
    const done = () => { clearTimeout(timer); inflight.delete(req); };
    inflight.add(req);
    req.on("error", (e) => { done(); reject(e); });
    if (body) req.write(body);
    req.end();
  });
}

async function main() {
  const deadline = Date.now() + 120000;
  const students = [];
  for (const row of rows) {
    const link = row[row.length - 1];
    // one connection per student, as a browser keeps one
    const agent = new http.Agent({ keepAlive: !close, maxSockets: 1 });
    const r = await request(agent, link);
    const cookie = r.headers["set-cookie"][0].split(";")[0];
    const me = JSON.parse((await request(agent, new URL("/api/me", link), { headers: { Cookie: cookie } })).body);
    students.push({ id: row[0], base: new URL("/", link), agent, cookie, csrf: me.csrf });
  }
  const latencies = [];
  const acks = [];
  let errors = 0, failed = 0, killed = false, nextStudent = 0;
  const start = process.hrtime.bigint();
  const cpu0 = process.cpuUsage();
  const startMs = Date.now();
  const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
  async function student(s, k) {
    const period = rate ? (students.length / rate) * 1000 : 0;  // ms between this student's answers
    for (let i = 0; i < N && Date.now() < deadline; i++) {
      const answer = `${i}+13i+8j+13k`;
      let t0 = process.hrtime.bigint();
      if (rate) {
        const due = startMs + (i + k / students.length) * period;
        if (due > Date.now()) await sleep(due - Date.now());
        // latency from the scheduled time: a late start (the previous answer slow) counts
        t0 = process.hrtime.bigint() - BigInt(Math.max(0, Math.round((Date.now() - due) * 1e6)));
      }
      let r;
      try {
        r = await request(s.agent, new URL("/api/answer", s.base), {
          method: "POST", body: JSON.stringify({ question: "q1", answer }),
          headers: { Cookie: s.cookie, "X-CSRF-Token": s.csrf, "Content-Type": "application/json" },
        });
      } catch (e) {
        failed++;
        return;  // the server is gone (killed): this student stops
      }
      if (r.status !== 200) { errors++; continue; }
      latencies.push(Number(process.hrtime.bigint() - t0) / 1e6);
      acks.push(`${s.id}\t${answer}`);
      if (killPid && !killed && acks.length >= killAfter) {
        killed = true;
        process.kill(Number(killPid), "SIGKILL");
        // replies already on their way arrive within this; nothing after can be acknowledged
        setTimeout(() => { for (const r of inflight) r.destroy(new Error("server killed")); }, 3000);
      }
    }
  }
  async function worker() {
    while (nextStudent < students.length) {
      const k = nextStudent++;
      await student(students[k], k);
    }
  }
  await Promise.all(Array.from({ length: Math.min(C, students.length) }, worker));
  const seconds = Number(process.hrtime.bigint() - start) / 1e9;
  const cpu = process.cpuUsage(cpu0);
  latencies.sort((a, b) => a - b);
  const p = (q) => (latencies.length ? latencies[Math.min(latencies.length - 1, Math.floor(q * latencies.length))] : NaN).toFixed(1);
  console.log(`${students.length} students × ${N} answers, ${rate ? `offering ${rate}/s` : `${Math.min(C, students.length)} at once`}: ${latencies.length} acknowledged in ` +
    `${seconds.toFixed(2)} s = ${(latencies.length / seconds).toFixed(0)} graded answers/s; latency p50 ${p(0.5)} ms, ` +
    `p90 ${p(0.9)} ms, p99 ${p(0.99)} ms, max ${p(1)} ms; non-200: ${errors}; failed connections: ${failed}` +
    (killPid ? `; SIGKILL sent after ${killAfter} acknowledged` : "") +
    `; this client used ${((cpu.user + cpu.system) / 1e6).toFixed(2)} s CPU`);
  if (acksFile) fs.writeFileSync(acksFile, acks.join("\n") + (acks.length ? "\n" : ""));
  for (const s of students) s.agent.destroy();
}
main().catch((e) => { console.error(e); process.exit(1); });
