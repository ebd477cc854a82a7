// Saving a file from the page: a Blob and a temporary link (no server involved, works offline
// and from the single file).

/** Offers `data` to the user as a file called `name`. */
export function download(name: string, data: Blob | string, type = 'text/plain'): void {
  const blob = typeof data === 'string' ? new Blob([data], { type: `${type};charset=utf-8` }) : data;
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  // The download has its own reference by now; let the page's go soon after.
  setTimeout(() => URL.revokeObjectURL(url), 30_000);
}

/** A name safe for a file system, from a scenario's name. */
export function fileStem(name: string): string {
  return name.replace(/[^A-Za-z0-9._-]+/g, '_').replace(/^_+|_+$/g, '') || 'scenario';
}
