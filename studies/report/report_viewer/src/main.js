// The script of a dhsim report.html. The page is readable without it: it adds the 3D viewers of
// the motions, the plots whose cursor follows them and the sorting of tables.
//
// The page carries its data in <script type="application/json" id="dhsim-report-data">:
// {motions: [{section, glb, plot, map, captions}]}, where `section` is the id of the motion's
// <section>, `glb` the id of the <script> holding its glb file in base64, `plot` a CursorPlot spec
// (or null), `map` the animation-to-plot map of animation_map.js and `captions` what each part of
// the animation shows.

import { captionAt, cursorX } from './animation_map.js';
import { CursorPlot } from './cursor_plot.js';
import { decodeBase64, MotionViewer } from './motion_viewer.js';
import { makeSortable } from './sortable_table.js';

function showProblem(container, message) {
  const p = document.createElement('p');
  p.className = 'problem';
  p.textContent = message;
  container.appendChild(p);
}

async function startMotion(motion) {
  const section = document.getElementById(motion.section);
  const glb = document.getElementById(motion.glb);
  if (!section || !glb) return;
  const viewerBox = section.querySelector('.motion-viewer');
  const plotBox = section.querySelector('.motion-plot');
  const plot = motion.plot && plotBox ? new CursorPlot(plotBox, motion.plot) : null;
  const caption = motion.captions?.length ? document.createElement('p') : null;
  if (caption) caption.className = 'caption';
  const onTime = (t) => {
    if (plot && motion.map) plot.setCursor(cursorX(motion.map, t));
    if (caption) caption.textContent = captionAt(motion.captions, t);
  };
  try {
    await MotionViewer.create(viewerBox, decodeBase64(glb.textContent), onTime);
    if (caption) viewerBox.appendChild(caption);
    section.dataset.ready = 'true';
  } catch (error) {
    showProblem(viewerBox, `The 3D view could not be shown: ${error.message ?? error}`);
    section.dataset.ready = 'failed';
  }
}

function main() {
  for (const table of document.querySelectorAll('table.sortable')) makeSortable(table);
  const dataElement = document.getElementById('dhsim-report-data');
  const data = dataElement ? JSON.parse(dataElement.textContent) : { motions: [] };
  Promise.all(data.motions.map(startMotion)).then(() => {
    document.body.dataset.ready = 'true';
  });
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
else main();
