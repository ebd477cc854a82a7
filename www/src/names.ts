// What the page calls each protocol. A protocol this page does not know (a newer core) is
// shown by its own name.

/** The pane titles, by protocol. */
export const TITLES: Record<string, string> = {
  none: 'No avoidance',
  ffp: 'FFP — omnidirectional',
  dffp: 'D-FFP — directional',
};

const SHORT: Record<string, string> = { none: 'No avoidance', ffp: 'FFP', dffp: 'D-FFP' };

/** The short name of a protocol, for labels and sentences. */
export function shortName(protocol: string): string {
  return SHORT[protocol] ?? protocol.toUpperCase();
}

/** The pane title of a protocol. */
export function title(protocol: string): string {
  return TITLES[protocol] ?? protocol.toUpperCase();
}
