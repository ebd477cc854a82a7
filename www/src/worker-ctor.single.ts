// The background worker in the single offline file: its bundled code inlined as text and started
// from a data: URL, the one kind of worker script a file:// page can start (see vite.config.ts).
import source from 'virtual:dffp-worker-source';

const url = `data:text/javascript;charset=utf-8,${encodeURIComponent(source)}`;

export default class InlineWorker extends Worker {
  constructor() {
    super(url, { type: 'module' });
  }
}
