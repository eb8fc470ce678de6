// Drives a motiongen gallery page in Debian's headless Chromium (playwright-core, no browser download)
// and prints what it saw as one JSON object. Used by tests/gallery/test_gallery_browser.py, benchmarks/gallery.py
// and the docs' screenshots.
//
//   node tests/gallery/drive.mjs '{"page": "/abs/out/index.html", "mode": "check", ...}'
//
// modes: "check" (canvases, animation, joint positions, filters, viewer, review), "bench" (first
// render timings only), "screenshot" ({"grid": png, "viewer": png, "width": px, "height": px}).
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";

const opts = JSON.parse(process.argv[2]);
const CHROMIUM = opts.chromium || process.env.CHROMIUM || "/usr/bin/chromium";

const browser = await chromium.launch({
  executablePath: CHROMIUM,
  // WebGL on the CPU: headless Chromium has no GPU here; SwiftShader is the software GL it ships.
  args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox", "--ignore-gpu-blocklist"],
});
const result = { console_errors: [], page_errors: [], outside_requests: [], requests: 0 };
try {
  const context = await browser.newContext({ viewport: { width: opts.width || 1280, height: opts.height || 900 }, acceptDownloads: true });
  const page = await context.newPage();
  page.on("console", (m) => { if (m.type() === "error") result.console_errors.push(m.text()); });
  page.on("pageerror", (e) => result.page_errors.push(String(e)));
  page.on("request", (r) => {
    result.requests++;
    const u = r.url();
    const home = opts.url ? new URL(opts.url).origin : null;
    const inside = u.startsWith("data:") || u.startsWith("blob:") || (home ? u.startsWith(home + "/") : u.startsWith("file://"));
    if (!inside) result.outside_requests.push(u);
  });
  const url = opts.url || pathToFileURL(opts.page).href;
  const t0 = Date.now();
  await page.goto(url);
  const waitDrawn = async (timeout) => {
    await page.waitForFunction(() => {
      const s = window.MotiongenGallery && window.MotiongenGallery.status();
      return s && s.allVisibleMs !== null;
    }, null, { timeout, polling: 50 });
  };
  await waitDrawn(opts.timeout_ms || 60000);
  result.load_wall_ms = Date.now() - t0;
  result.status = await page.evaluate(() => window.MotiongenGallery.status());

  if (opts.mode === "check") {
    // every visible tile's picture (its view's rectangle of the page's WebGL stage): non-blank, and
    // different between two instants
    const snap = () => page.evaluate(() => window.MotiongenGallery.visibleIds().map((id) => {
      const p = window.MotiongenGallery.tilePixels(id);
      return p ? { id, canvas: true, nonblank: p.nonblank, hash: p.hash, figure: p.figure, figureHash: p.figureHash } : { id, canvas: false };
    }));
    result.first = await snap();
    await page.waitForTimeout(opts.gap_ms || 500);
    result.second = await snap();
    // joint positions three.js computes, at the requested times
    if (opts.joints) {
      result.joints = await page.evaluate(({ id, times }) => times.map((t) => window.MotiongenGallery.jointPositions(id, t)), opts.joints);
    }
    // filters: choose each requested value (the others cleared, unless "keep") and count the tiles shown
    result.filters = [];
    for (const f of opts.filters || []) {
      const shown = await page.evaluate(({ id, value, keep }) => {
        if (!keep) {
          for (const other of ["search", "kind", "model", "group", "review", "max-ik", "max-skating"]) {
            const o = document.getElementById(other); o.value = ""; o.dispatchEvent(new Event("input"));
          }
        }
        const e = document.getElementById(id);
        e.value = value;
        e.dispatchEvent(new Event("input"));
        return [...document.querySelectorAll(".tile")].filter((t) => !t.hidden).map((t) => Number(t.dataset.id));
      }, f);
      result.filters.push({ ...f, shown });
    }
    await page.evaluate(() => {
      for (const id of ["search", "kind", "model", "group", "review", "max-ik", "max-skating"]) {
        const e = document.getElementById(id); e.value = ""; e.dispatchEvent(new Event("input"));
      }
    });
    // the text that tiles show (names with markup must stay text)
    result.tile_names = await page.evaluate(() => [...document.querySelectorAll(".tile-name")].map((e) => e.textContent));
    // the first info line of each tile, and whether it fits its tile uncut (the seed must always show)
    result.tile_lines = await page.evaluate(() => [...document.querySelectorAll(".tile")].filter((t) => t.querySelector(".tile-line")).map((t) => {
      const line = t.querySelector(".tile-line");
      const seed = line.textContent.split(" · ")[0];
      const probe = document.createElement("span"); probe.textContent = seed; probe.style.visibility = "hidden";
      line.prepend(probe); const seedFits = probe.offsetLeft + probe.offsetWidth <= line.clientWidth + line.offsetLeft; probe.remove();
      return [line.textContent, seedFits];
    }));
    result.tile_errors = await page.evaluate(() => [...document.querySelectorAll(".tile-error")].map((e) => [Number(e.closest(".tile").dataset.id), e.textContent]));
    result.script_tags = await page.evaluate(() => [...document.querySelectorAll("script")].map((s) => s.getAttribute("src")));
    result.injected = await page.evaluate(() => window.__motiongen_injected === true);
    // reject a tile by clicking its button, then save review.json through the page's own download
    if (opts.reject !== undefined) {
      await page.click(`.tile[data-id="${opts.reject}"] .tile-reject`);
      const [download] = await Promise.all([page.waitForEvent("download"), page.click("#save-review")]);
      const path = await download.path();
      const fs = await import("node:fs");
      result.review = JSON.parse(fs.readFileSync(path, "utf8"));
      result.download_name = download.suggestedFilename();
    }
    // the large view: opens, draws, scrubs, pauses
    if (opts.viewer !== undefined) {
      await page.click(`.tile[data-id="${opts.viewer}"]`);
      await page.waitForFunction(() => /frame/.test(document.getElementById("viewer-time").textContent), null, { timeout: 20000 });
      await page.waitForTimeout(300);
      const viewerPixels = () => page.evaluate(() => {
        const c = document.getElementById("viewer-canvas");
        const tmp = document.createElement("canvas");
        tmp.width = c.width; tmp.height = c.height;
        tmp.getContext("2d").drawImage(c, 0, 0);
        const px = tmp.getContext("2d").getImageData(0, 0, tmp.width, tmp.height).data;
        let hash = 0, differs = 0;
        for (let i = 0; i < px.length; i += 16) {
          hash = (hash * 31 + px[i] * 7 + px[i + 1] * 3 + px[i + 2]) >>> 0;
          if (Math.abs(px[i] - px[0]) + Math.abs(px[i + 1] - px[1]) + Math.abs(px[i + 2] - px[2]) > 24) differs++;
        }
        return { hash, differs, time: document.getElementById("viewer-time").textContent };
      });
      result.viewer_a = await viewerPixels();
      await page.click("#viewer-play");            // pause
      await page.evaluate(() => { const s = document.getElementById("viewer-scrub"); s.value = "1.5"; s.dispatchEvent(new Event("input")); });
      // a loaded machine may take a while to draw the scrubbed frame: wait for it (the test then checks it)
      await page.waitForFunction(() => /^1\.50 /.test(document.getElementById("viewer-time").textContent), null, { timeout: 10000 }).catch(() => {});
      await page.waitForTimeout(300);
      result.viewer_b = await viewerPixels();
      await page.waitForTimeout(300);
      result.viewer_c = await viewerPixels();      // paused: the same picture
      result.viewer_info = await page.evaluate(() => [...document.querySelectorAll("#viewer-info tr")].map((r) => [r.cells[0].textContent, r.cells[1].textContent]));
      await page.keyboard.press("Escape");
      result.viewer_closed = await page.evaluate(() => document.getElementById("viewer").hidden);
    }
    result.status_end = await page.evaluate(() => window.MotiongenGallery.status());
  } else if (opts.mode === "bench") {
    // playback rate once loaded: frames of the whole page (every visible tile drawn) per second
    const a = await page.evaluate(() => [performance.now(), window.MotiongenGallery.status()]);
    await page.waitForTimeout(opts.fps_ms || 2000);
    const b = await page.evaluate(() => [performance.now(), window.MotiongenGallery.status()]);
    const seconds = (b[0] - a[0]) / 1000;
    result.page_fps = (b[1].frames - a[1].frames) / seconds;
    result.tile_fps = (b[1].tileDraws - a[1].tileDraws) / seconds / Math.max(1, b[1].visible);
    // scrolling far down: the tiles there load and play, the first ones stop
    await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight / 2));
    const t0 = Date.now();
    await page.waitForFunction(() => {
      const s = window.MotiongenGallery.status();
      return s.visible > 0 && s.drawnVisible === s.visible && window.MotiongenGallery.visibleIds()[0] > 500;
    }, null, { timeout: 30000, polling: 50 });
    result.scroll_drawn_ms = Date.now() - t0;
    result.status_scrolled = await page.evaluate(() => window.MotiongenGallery.status());
  } else if (opts.mode === "screenshot") {
    await page.waitForTimeout(opts.settle_ms || 800);
    if (opts.grid) await page.screenshot({ path: opts.grid });
    if (opts.viewer_png) {
      await page.click(`.tile[data-id="${opts.viewer_id || 0}"]`);
      await page.waitForFunction(() => /frame/.test(document.getElementById("viewer-time").textContent), null, { timeout: 20000 });
      await page.waitForTimeout(opts.viewer_ms || 1500);
      await page.screenshot({ path: opts.viewer_png });
    }
  }
} catch (e) {
  result.driver_error = String(e && e.stack ? e.stack : e);
} finally {
  await browser.close();
}
process.stdout.write(JSON.stringify(result) + "\n");
