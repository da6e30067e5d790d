// 10,000 hostile requests at hamilton serve (a benchmark, not a test): malformed JSON, huge
// bodies, wrong login links, session cookies and CSRF tokens, path traversal, garbage and
// oversized request lines and headers, and slow clients (silent, or a header byte a second).
// Each request is raw bytes on its own connection (nothing is normalised by a client
// library), 50 at once, the slow clients all at once beside them. Prints, per kind, the count
// of each outcome (HTTP status, "closed" without a reply, "timeout"), flags any outcome not
// in the kind's expected set, then checks that a normal answer and /api/me still get 200 and
// that the server process (PID) is alive. Bounded: 10,000 requests, 15 s each at most.
//   node bench/serve_hostile.js LINKS.csv PORT [PID]
// Exit 1 on an unexpected outcome, a dead server or a failed normal request.
"use strict";
const fs = require("node:fs");
const net = require("node:net");
const crypto = require("node:crypto");

const [linksFile, portArg, pidArg] = process.argv.slice(2);
const port = Number(portArg);
const links = fs.readFileSync(linksFile, "utf8").trim().split(/\r?\n/).slice(1).map((l) => new URL(l.split(",").pop()));

/// Sends raw bytes on a fresh connection; resolves {status, body, ms} ("closed"/"timeout" when no status line).
function raw(bytes, { slow = false } = {}) {
  return new Promise((resolve) => {
    const t0 = Date.now();
    const sock = net.connect(port, "127.0.0.1");
    let data = Buffer.alloc(0), timer, drip, done = false;
    const finish = (status) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      clearInterval(drip);
      sock.destroy();
      const text = data.toString("latin1");
      const m = /^HTTP\/1\.[01] (\d{3})/.exec(text);
      resolve({ status: m ? Number(m[1]) : status, body: text.slice(text.indexOf("\r\n\r\n") + 4), ms: Date.now() - t0 });
    };
    sock.on("connect", () => {
      sock.write(bytes, () => {});
      // a dribbling client: one more header byte a second, never finishing
      if (slow === "dribble") drip = setInterval(() => sock.write("a", () => {}), 1000);
    });
    sock.on("data", (d) => { data = Buffer.concat([data, d]); });
    sock.on("end", () => finish("closed"));
    sock.on("close", () => finish("closed"));
    sock.on("error", () => finish("closed"));
    timer = setTimeout(() => finish("timeout"), slow ? 30000 : 15000);
  });
}

function request(method, path, headers, body = "") {
  const b = Buffer.isBuffer(body) ? body : Buffer.from(body, "latin1");
  let head = `${method} ${path} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nConnection: close\r\n`;
  for (const [k, v] of Object.entries(headers)) head += `${k}: ${v}\r\n`;
  if (method === "POST") head += `Content-Type: application/json\r\nContent-Length: ${b.length}\r\n`;
  return Buffer.concat([Buffer.from(head + "\r\n", "latin1"), b]);
}

const token = () => crypto.randomBytes(32).toString("base64url");

async function main() {
  // real sessions for the kinds that need one (spread so no session hits its rate limit)
  const sessions = [];
  for (const url of links) {
    const r = await new Promise((resolve) => {
      const sock = net.connect(port, "127.0.0.1", () => sock.write(request("GET", url.pathname, {})));
      let data = "";
      sock.on("data", (d) => { data += d.toString("latin1"); });
      sock.on("close", () => resolve(data));
    });
    const cookie = /set-cookie: ([^;\r\n]+)/i.exec(r)[1];
    const me = await raw(request("GET", "/api/me", { Cookie: cookie }));
    sessions.push({ cookie, csrf: JSON.parse(me.body).csrf });
  }
  let turn = 0;
  const session = () => sessions[turn++ % sessions.length];
  const post = (s, body, csrf = s.csrf) => request("POST", "/api/answer", { Cookie: s.cookie, "X-CSRF-Token": csrf }, body);

  const malformed = ["{", "[]", "null", "\"q1\"", "{\"question\": 1, \"answer\": \"x\"}", "{\"question\": \"q1\"}",
    "{\"question\": \"q1\", \"answer\": [1]}", Buffer.from([0x7b, 0x22, 0xff, 0xfe, 0x22, 0x7d]), "{\"a\":" + "[".repeat(5000),
    "{\"question\": \"q1\", \"answer\": \"\\ud800\"}", ""];
  const traversal = ["/static/../../../../etc/passwd", "/static/%2e%2e/%2e%2e/%2e%2e/etc/passwd", "/static/..%2f..%2f..%2fetc%2fpasswd",
    "/static/katex/../../../CMakeLists.txt", "/../../../etc/passwd", "/static/%252e%252e/etc/passwd", "/static/..\\..\\etc\\passwd",
    "/static/app.js%00.txt", "/static//etc/passwd", "/static/./../server/routes.cpp"];
  // kind → [count, expected outcomes, make the bytes]
  const kinds = {
    "malformed JSON (valid session)": [2000, [400, 429], (i) => post(session(), malformed[i % malformed.length])],
    "huge body (16 KiB + 1 .. 1 MiB)": [1000, [413], (i) => post(session(), "x".repeat(i % 2 ? 16 * 1024 + 1 : 1 << 20))],
    "wrong login link": [1500, [404, 429], (i) => request("GET", `/${i % 2 ? "s" : "t"}/${token()}`, {})],
    "wrong session cookie": [1500, [401, 429], (i) =>
      request(i % 2 ? "GET" : "POST", i % 2 ? "/api/exercises" : "/api/answer", { Cookie: `hamilton_session=${token()}` }, "{}")],
    "wrong CSRF token": [1000, [403, 429], () => post(session(), "{\"question\": \"q1\", \"answer\": \"1\"}", token())],
    "path traversal": [1500, [400, 404], (i) => request("GET", traversal[i % traversal.length], {})],
    "garbage, long URL, huge header": [1300, [400, 414, 431], (i) =>
      i % 3 === 0 ? Buffer.from("\x00\x01\x02 garbage \xff\r\n\r\n", "latin1")
        : i % 3 === 1 ? request("GET", "/api/me?" + "a".repeat(70000), {})
          : request("GET", "/api/me", { "X-Big": "b".repeat(70000) })],
  };
  const slowCount = 200;
  const tally = {};
  let unexpected = 0, leaked = 0;
  const note = (kind, expected, r) => {
    tally[kind] = tally[kind] || {};
    tally[kind][r.status] = (tally[kind][r.status] || 0) + 1;
    if (!expected.includes(r.status)) unexpected++;
    if (/root:x:0:0|cmake_minimum_required|#include/.test(r.body)) leaked++;
  };
  const jobs = [];
  for (const [kind, [count, expected, make]] of Object.entries(kinds))
    for (let i = 0; i < count; i++) jobs.push([kind, expected, make, i]);
  // interleave the kinds
  for (let i = jobs.length - 1; i > 0; i--) {
    const j = (i * 7919) % (i + 1);
    [jobs[i], jobs[j]] = [jobs[j], jobs[i]];
  }
  const t0 = Date.now();
  // slow clients, all at once beside the rest: half send the start of a request and then
  // nothing, half dribble a header byte a second (each read succeeds, so only a deadline on
  // the whole header drops them); the server's 5 s header deadline must close both kinds
  // long before the client gives up at 30 s (docs/SERVE.md)
  const slow = Array.from({ length: slowCount }, (_, i) => {
    const dribble = i % 2 === 1;
    const kind = dribble ? "slow client, a header byte a second" : "slow client, silent after the request line";
    return raw(Buffer.from(`POST /api/answer HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: `, "latin1"), { slow: dribble ? "dribble" : "silent" })
      .then((r) => { note(kind, ["closed", 400, 408], r); return [kind, r.ms]; });
  });
  // a normal request 10 s in, while the dribbling clients hang on
  const during = new Promise((r) => setTimeout(r, 10000)).then(() =>
    raw(post(sessions[0], "{\"question\": \"q1\", \"answer\": \"2+13i+8j+13k\"}")));
  let next = 0;
  await Promise.all(Array.from({ length: 50 }, async () => {
    while (next < jobs.length) {
      const [kind, expected, make, i] = jobs[next++];
      note(kind, expected, await raw(make(i)));
    }
  }));
  const slowMs = {};
  for (const [kind, ms] of await Promise.all(slow)) (slowMs[kind] = slowMs[kind] || []).push(ms);
  const seconds = (Date.now() - t0) / 1000;
  for (const [kind, counts] of Object.entries(tally))
    console.log(`${kind}: ${Object.entries(counts).map(([k, v]) => `${k} ×${v}`).join(", ")}`);
  for (const [kind, ms] of Object.entries(slowMs))
    console.log(`${kind}: connection ended after ${(Math.min(...ms) / 1000).toFixed(1)}–${(Math.max(...ms) / 1000).toFixed(1)} s`);
  const total = Object.values(tally).reduce((n, c) => n + Object.values(c).reduce((a, b) => a + b, 0), 0);
  console.log(`${total} hostile requests in ${seconds.toFixed(1)} s; unexpected outcomes: ${unexpected}; file contents leaked: ${leaked}`);
  const d = await during;
  // afterwards: the service still answers
  const answer = await raw(post(sessions[1], "{\"question\": \"q1\", \"answer\": \"2+13i+8j+13k\"}"));
  const me = await raw(request("GET", "/api/me", { Cookie: sessions[2].cookie }));
  let alive = true;
  if (pidArg) try { process.kill(Number(pidArg), 0); } catch { alive = false; }
  console.log(`normal answer 10 s in: ${d.status} in ${d.ms} ms; after: answer ${answer.status} ` +
    `in ${answer.ms} ms, /api/me ${me.status}; server process ${pidArg ? (alive ? "alive" : "GONE") : "not checked"}`);
  const ok = unexpected === 0 && leaked === 0 && alive && d.status === 200 && answer.status === 200 && me.status === 200;
  process.exit(ok ? 0 : 1);
}
main().catch((e) => { console.error(e); process.exit(1); });
