// Scenario files the user opens (the file picker, or a file dropped anywhere on the page):
// `.kml` through the browser's XML parser and the core's projection, `.json` through the core's
// own `dffp-scenario/1` reader, exactly as `dffp run --scenario FILE` reads them.

import { t } from '../i18n';
import { core } from '../core';
import { errorText } from '../model/errors';
import type { Scenario } from '../types';
import { type Placemark, readPlacemarks } from './kml';

/** The scenario in a file's text; throws an Error whose message starts with the file name. */
export function scenarioFromText(fileName: string, text: string): Scenario {
  if (/\.kml$/i.test(fileName)) {
    let placemarks: Placemark[];
    try {
      placemarks = readPlacemarks(text);
    } catch (e) {
      throw new Error(`${fileName}: ${errorText(e)}`);
    }
    return core.scenarioFromPlacemarks(fileName, placemarks) as Scenario;
  }
  return core.scenarioFromJsonFile(fileName, text) as Scenario;
}

/** Reads a File the user picked or dropped. */
export async function scenarioFromFile(file: File): Promise<Scenario> {
  if (file.size > 50_000_000) throw new Error(t('err.tooLarge', { name: file.name, n: file.size }));
  return scenarioFromText(file.name, await file.text());
}
