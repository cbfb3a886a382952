// Debian's Chromium, headless, driven by playwright-core (which never downloads a browser).

import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.DHSIM_CHROMIUM ?? '/usr/bin/chromium';

/** A headless Chromium that renders WebGL in software and reaches no network. */
export function launchChromium() {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--no-sandbox',
      '--disable-gpu',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--disable-quic',
      '--no-first-run',
    ],
  });
}

/**
 * Opens `url` in a new page of `browser` at a laptop's viewport; every console error and
 * uncaught exception is collected into the returned `problems`.
 */
export async function openPage(browser, url, viewport = { width: 1366, height: 768 }) {
  const page = await browser.newPage({ viewport });
  const problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`uncaught: ${error.message}`));
  page.on('requestfailed', (request) => problems.push(`request failed: ${request.url()}`));
  await page.goto(url, { waitUntil: 'load' });
  return { page, problems };
}
