// The one animation loop: each frame hands the clock the real time since the last (it advances
// the run, clamped), reads the reports again a few times a second and draws the panes; the perf
// counters take the time each part cost. An error stops it with the crash screen.

import type { Clock } from '../model/clock';
import type { LabModel } from '../model/lab';
import type { Panes } from './panes';

export function startFrames(model: LabModel, clock: Clock, panes: Panes): void {
  let last = 0;
  const frame = (now: number): void => {
    if (model.crashed) return;
    try {
      clock.advance((now - (last || now)) / 1000);
      last = now;
      const t1 = performance.now();
      model.refreshReports(false);
      panes.frame();
      model.perf.add('drawMs', performance.now() - t1);
      model.perf.frame();
    } catch (e) {
      model.crash(e);
      return;
    }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}
