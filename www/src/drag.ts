// Dragging a drone with a mouse, pen or finger, in either pane: it moves in every pane, hovers at
// the pointer and keeps beaconing; released, it resumes its mission. A drag ends cleanly however
// the pointer goes: released outside the canvas or the window (the capture keeps it), cancelled
// by the browser, the capture lost, or the window losing focus mid-drag.

import type { App } from './app';

export function wireDrag(app: App, canvas: HTMLCanvasElement, pane: number): void {
  let pointer: number | null = null;

  const world = (e: PointerEvent) => {
    const r = canvas.getBoundingClientRect();
    const v = app.views[pane]!;
    const px = e.clientX - r.left, py = e.clientY - r.top;
    return { x: v.wx(px), y: v.wy(py), px, py };
  };

  const end = () => {
    if (pointer === null) return;
    const id = pointer;
    pointer = null;
    if (canvas.hasPointerCapture(id)) canvas.releasePointerCapture(id);
    canvas.classList.remove('dragging');
    app.lab.drop();
    app.draw();
  };

  canvas.addEventListener('pointerdown', (e) => {
    if (pointer !== null) return;
    const p = world(e);
    const i = app.nearestDrone(pane, p.px, p.py, e.pointerType === 'touch' ? 32 : 18);
    if (i < 0) return;
    // Capture keeps the drag when the pointer leaves the canvas; the id check does not rely on it.
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      /* a synthetic pointer may not be capturable */
    }
    pointer = e.pointerId;
    canvas.classList.add('dragging');
    app.lab.grab(i, p.x, p.y);
    app.draw();
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (pointer !== e.pointerId || !app.lab.held) return;
    const p = world(e);
    app.lab.moveHeld(p.x, p.y);
    app.draw();
  });
  const up = (e: PointerEvent) => {
    if (pointer === e.pointerId) end();
  };
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('lostpointercapture', up);
  window.addEventListener('blur', end);
  app.on('loaded', () => {
    pointer = null;
    canvas.classList.remove('dragging');
  });
}
