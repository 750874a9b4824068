// Client side of the bridge's TLS test: the official @foxglove/ws-protocol client over `ws`
// against a bridge with a certificate and a token. It trusts only the test's certificate
// (NODE_EXTRA_CA_CERTS) and reports, as JSON in RESULT.json, what each attempt got: no token, a
// wrong token, the right one (serverInfo and the advertised channels), plain ws:// to the TLS
// port, a client that does not trust the certificate, and the page over https with and without
// the token. The C++ test checks the outcomes and the bridge's log.
// Usage: node tls_client.mjs 127.0.0.1:PORT TOKEN RESULT.json OTHER_CA.pem
import fs from "node:fs";
import WebSocket from "ws";
import wsProtocol from "@foxglove/ws-protocol";

const { FoxgloveClient } = wsProtocol;
const [hostPort, token, resultPath, otherCaPath] = process.argv.slice(2);
const result = {};

// What one WebSocket attempt ends in: "open" (with the first server message's op), "http N"
// (the upgrade refused with status N), or "error <reason>" (no TLS or HTTP exchange at all).
function attempt(url, options = {}) {
  return new Promise((resolve) => {
    const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL], options);
    const timer = setTimeout(() => { ws.terminate(); resolve("timeout"); }, 10000);
    const done = (outcome) => { clearTimeout(timer); ws.terminate(); resolve(outcome); };
    ws.on("unexpected-response", (_, res) => done(`http ${res.statusCode}`));
    ws.on("error", (e) => done(`error ${e.code ?? e.message}`));
    ws.on("message", (data) => done(`open ${JSON.parse(data.toString()).op}`));
  });
}

async function main() {
  const wss = `wss://${hostPort}/`;
  result.noToken = await attempt(wss);
  result.wrongToken = await attempt(`${wss}?token=wrong-${token}`);
  result.rightToken = await attempt(`${wss}?token=${token}`);
  result.bearer = await attempt(wss, { headers: { Authorization: `Bearer ${token}` } });
  result.plainWs = await attempt(`ws://${hostPort}/?token=${token}`);
  // Trusting another CA only: the bridge's certificate must not verify.
  result.untrusted = await attempt(`${wss}?token=${token}`, { ca: fs.readFileSync(otherCaPath) });

  // The Foxglove client with the token: the handshake and the channel list, over TLS.
  const ws = new WebSocket(`${wss}?token=${token}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  let channels = [];
  client.on("advertise", (c) => (channels = channels.concat(c)));
  await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error("timeout: advertisements over wss://")), 10000);
    client.on("serverInfo", (info) => (result.serverName = info.name));
    const tick = () => (channels.length > 0 && result.serverName ? (clearTimeout(timer), resolve()) : setTimeout(tick, 20));
    tick();
  });
  result.channelTopics = channels.map((c) => c.topic).sort();
  result.protocol = ws.protocol;
  client.close();

  // The page over https: redirected to the login without the token, served with it.
  const https = `https://${hostPort}`;
  const page = await fetch(`${https}/`, { redirect: "manual" });
  result.pageWithoutToken = { status: page.status, location: page.headers.get("location") };
  const authorised = await fetch(`${https}/`, { headers: { Authorization: `Bearer ${token}` } });
  result.pageWithToken = { status: authorised.status, hasTitle: (await authorised.text()).includes("orchard_nav mission") };
  const login = await fetch(`${https}/login`, {
    method: "POST", redirect: "manual", body: `token=${token}`,
    headers: { "Content-Type": "application/x-www-form-urlencoded" },
  });
  result.loginCookie = login.headers.get("set-cookie");
}

main()
  .then(() => {
    fs.writeFileSync(resultPath, JSON.stringify(result, null, 1));
    process.exit(0);
  })
  .catch((e) => {
    result.error = String(e?.stack ?? e);
    fs.writeFileSync(resultPath, JSON.stringify(result, null, 1));
    console.error(result.error);
    process.exit(1);
  });
