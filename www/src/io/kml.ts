// KML files opened in the page: the browser's own XML parser reads the Placemarks (the WASM
// carries no XML reader, which keeps 12 KB gzipped out of the page); the core projects them with
// the same code as `dffp run --scenario FILE.kml` (src/scenario/kml.rs). The rules match the
// native reader's (src/scenario/kml_reader.rs): a Placemark's `<name>` is its direct child, its
// route is the first LineString's first `<coordinates>`; names match in any namespace.

import { t } from '../i18n';

export interface Placemark {
  name: string | null;
  coordinates: string | null;
}

function children(e: Element, local: string): Element[] {
  return Array.from(e.children).filter((c) => c.localName === local);
}

function descendants(e: Element, local: string): Element[] {
  return Array.from(e.getElementsByTagName('*')).filter((c) => c.localName === local);
}

/** The placemarks of KML text; throws `not valid KML: ...` when the XML does not parse. */
export function readPlacemarks(text: string): Placemark[] {
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  const err = doc.getElementsByTagName('parsererror')[0];
  if (err) {
    const detail = (err.textContent ?? '').replace(/\s+/g, ' ').trim().split('Below is')[0]!.trim();
    throw new Error(t('err.kml', { e: detail || t('err.kmlXml') }));
  }
  const root = doc.documentElement;
  // The outermost Placemarks only, as the native reader (a Placemark inside one is part of it).
  const outer = (pm: Element) => {
    for (let up = pm.parentElement; up; up = up.parentElement) if (up.localName === 'Placemark') return false;
    return true;
  };
  const all = root.localName === 'Placemark' ? [root] : descendants(root, 'Placemark').filter(outer);
  return all.map((pm) => {
    const name = children(pm, 'name')[0]?.textContent ?? null;
    const line = descendants(pm, 'LineString')[0];
    const coordinates = line ? (descendants(line, 'coordinates')[0]?.textContent ?? '') : null;
    return { name, coordinates };
  });
}
