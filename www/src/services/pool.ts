// A pool of background workers (one per core the browser offers), each with its own core
// instance. `call` queues an operation on the least busy worker; `cancel` stops every worker
// at once (terminating it is the only way to stop a WASM call midway) and starts fresh ones.

import { compiledModule } from '../core';
import type { Op, OpArgs, OpResult, Reply, Request } from '../worker';
import WorkerModule from '../worker-ctor';

interface Pending {
  resolve: (v: unknown) => void;
  reject: (e: Error) => void;
}

interface Slot {
  worker: Worker;
  pending: Map<number, Pending>;
}

/** Thrown into every call still running when the pool is cancelled. */
export class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
  }
}

export class Pool {
  #slots: Slot[] = [];
  #next = 1;
  readonly size: number;

  constructor(size = Math.max(1, Math.min(16, navigator.hardwareConcurrency || 2))) {
    this.size = size;
  }

  #spawn(): Slot {
    const worker = new WorkerModule();
    const slot: Slot = { worker, pending: new Map() };
    worker.onmessage = (e: MessageEvent<Reply>) => {
      const r = e.data;
      const p = slot.pending.get(r.id);
      if (!p) return;
      slot.pending.delete(r.id);
      if (r.ok) p.resolve(r.value);
      else p.reject(new Error(r.error));
    };
    worker.onerror = (e) => {
      for (const p of slot.pending.values()) p.reject(new Error(`worker failed: ${e.message}`));
      slot.pending.clear();
    };
    worker.postMessage({ kind: 'init', module: compiledModule() } satisfies Request);
    return slot;
  }

  /** Starts up to `count` workers now, before any call: a worker's start (its script, the core
   * instantiated from the compiled module) is then off the first call's time. */
  warm(count: number): void {
    while (this.#slots.length < Math.min(count, this.size)) this.#slots.push(this.#spawn());
  }

  /** Workers started so far (on first use, or by `warm`). */
  get started(): number {
    return this.#slots.length;
  }

  /** Calls `op` on the least busy worker. */
  call<K extends Op>(op: K, args: OpArgs<K>): Promise<OpResult<K>> {
    let slot = this.#slots.reduce<Slot | null>((best, s) => (!best || s.pending.size < best.pending.size ? s : best), null);
    if (!slot || (slot.pending.size > 0 && this.#slots.length < this.size)) {
      slot = this.#spawn();
      this.#slots.push(slot);
    }
    const id = this.#next++;
    const target = slot;
    return new Promise<OpResult<K>>((resolve, reject) => {
      target.pending.set(id, { resolve: resolve as (v: unknown) => void, reject });
      target.worker.postMessage({ kind: 'call', id, op, args } satisfies Request);
    });
  }

  /** Stops every worker now; their pending calls reject with `Cancelled`. */
  cancel(): void {
    for (const s of this.#slots) {
      s.worker.terminate();
      for (const p of s.pending.values()) p.reject(new Cancelled());
    }
    this.#slots = [];
  }
}
