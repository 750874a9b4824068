// Browser side of the mission page test: Debian's chromium, headless, driven by
// playwright-core. Opens the page the bridge serves, clicks four waypoints on the map, drags the
// third, removes the fourth (right click), sets the second one's speed to 0, publishes and
// presses Start, and reports what the page showed. The
// C++ test that started it checks the mission on DDS and the simulated robot's motion.
// Usage: node mission_page.mjs http[s]://127.0.0.1:PORT/ RESULT.json CHROMIUM [SCREENSHOT.png] [TOKEN]
import fs from "node:fs";
import { chromium } from "playwright-core";

const [pageUrl, resultPath, chromiumPath, screenshotPath, token] = process.argv.slice(2);
// World points [m, odom frame] the operator clicks; the third is then dragged to DRAG_TO and the
// fourth removed, so the mission is (1.5, 0), (3.0, 0.5), (4.5, 0.5), as the C++ test expects.
const CLICKS = [{ x: 1.5, y: 0.0 }, { x: 3.0, y: 0.5 }, { x: 4.0, y: 1.5 }, { x: 6.0, y: -1.0 }];
const DRAG_TO = { x: 4.5, y: 0.5 };
const result = { consoleErrors: [] };

async function main() {
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
  });
  try {
    // Over https:// the bridge's certificate is the test's own (self-signed): accepted here as
    // an operator accepts it once; the page must then talk wss:// to the same origin.
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, ignoreHTTPSErrors: true });
    page.on("console", (m) => { if (m.type() === "error") result.consoleErrors.push(m.text()); });
    page.on("pageerror", (e) => result.consoleErrors.push(String(e)));
    await page.goto(pageUrl);
    if (token) {
      // The bridge runs with a token: the page redirects to the login form; a wrong token is
      // refused, the right one sets the cookie the page and its WebSocket then carry.
      await page.waitForSelector("#login", { timeout: 10000 });
      result.loginPage = new URL(page.url()).pathname;
      await page.fill("#token", "wrong-" + token);
      await Promise.all([page.waitForNavigation(), page.click("#login-button")]);
      result.wrongTokenRefused = await page.isVisible("#login-failed");
      await page.fill("#token", token);
      await Promise.all([page.waitForNavigation(), page.click("#login-button")]);
      result.afterLogin = new URL(page.url()).pathname;
      const cookie = (await page.context().cookies()).find((c) => c.name === "orchard_nav_token");
      result.loginCookie = cookie && { httpOnly: cookie.httpOnly, secure: cookie.secure, sameSite: cookie.sameSite };
    }
    result.pageProtocol = new URL(page.url()).protocol;

    // Connected, odometry arriving and the controller's services offered.
    await page.waitForFunction(() => window.mission?.state.robot !== null &&
      window.mission.bridge.services.has("/track_controller/start"), null, { timeout: 20000 });
    result.connection = await page.textContent("#connection");
    result.bridgeUrl = await page.evaluate(() => window.mission.bridge.url);

    // Keep the view still while clicking (the robot is at rest anyway).
    await page.uncheck("#follow");
    const box = await page.locator("#map").boundingBox();
    const onScreen = async (c) => {
      const p = await page.evaluate(([x, y]) => window.mission.worldToCanvas(x, y), [c.x, c.y]);
      return { x: box.x + p.x, y: box.y + p.y };
    };
    for (const c of CLICKS) {
      const p = await onScreen(c);
      await page.mouse.click(p.x, p.y);
    }
    await page.waitForFunction((n) => window.mission.state.waypoints.length === n, CLICKS.length);

    const from = await onScreen(CLICKS[2]);
    const to = await onScreen(DRAG_TO);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 8 });
    await page.mouse.up();
    const last = await onScreen(CLICKS[3]);
    await page.mouse.click(last.x, last.y, { button: "right" });
    await page.waitForFunction(() => window.mission.state.waypoints.length === 3);
    result.afterEdit = await page.evaluate(() => window.mission.state.waypoints.map((w) => [w.x, w.y]));

    const speed = page.locator("#waypoints tbody tr:nth-child(2) input.speed");
    await speed.fill("0");
    await speed.press("Tab"); // commits the value (change event)
    await page.waitForFunction(() => window.mission.state.waypoints[1].speed === 0);
    result.rowClasses = await page.$$eval("#waypoints tbody tr", (rows) => rows.map((r) => r.className));

    await page.click("#publish");
    // The bridge relays the latched /waypoint_speeds back: the page saw its mission published.
    await page.waitForFunction(() => window.mission.state.published?.speeds?.length === 3, null, { timeout: 10000 });
    result.dirtyHidden = await page.locator("#dirty").isHidden();

    await page.click("#start");
    await page.waitForFunction(() => window.mission.state.lastReply?.service === "start", null, { timeout: 10000 });
    result.lastReply = await page.evaluate(() => window.mission.state.lastReply);
    result.lastReplyText = await page.textContent("#last-reply");

    // The page shows the robot moving.
    await page.waitForFunction(() => Math.abs(window.mission.state.robot.v) > 0.05, null, { timeout: 15000 });
    result.motionText = await page.textContent("#motion");
    result.waypoints = await page.evaluate(() => window.mission.state.waypoints);
    if (screenshotPath) await page.screenshot({ path: screenshotPath });
  } finally {
    await browser.close();
  }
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
