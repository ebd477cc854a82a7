// Every word of the lessons, in one place, in English and in Spanish (the same lessons, keys and
// choices in both: tsc checks the shape, an e2e test the choices). No number is written here:
// each sentence with a figure is a function of the runs the core flew with the settings in
// force (`LessonFacts`), so that no text can go stale when a parameter, the core or a setting
// tried changes. The lessons are prose with figures woven in, so each language has its own
// functions rather than catalogue entries cut into pieces; the rest of the page's words are in
// i18n/.

import { type Lang, lang } from '../i18n';
import { fixed } from '../view/format';

/** What a lesson's texts may quote: read off the core's runs and parameters, never typed. */
export interface LessonFacts {
  /** The scenario's name. */
  scenario: string;
  /** The panes' protocols, short names, left to right. */
  names: string[];
  /** Each pane's run, as `dffp run --json` (minimum separation, m; overhead, s; ...). */
  min: (number | null)[];
  overhead: (number | null)[];
  collisions: number[];
  /** The key moment: its pane, time (s), distance (m). */
  pane: number;
  time: number;
  distance: number;
  /** The collision distance, m (metrics.collision_distance_m). */
  cd: number;
  /** The parameters the texts name, as in force. */
  dirFactor: number;
  dirRatio: number;
  ffpReach: number;
  dffpReach: number;
  /** The number of drones. */
  drones: number;
}

/** What the callout on the canvas says caused the moment, from the step inspected there. */
export interface Cause {
  drone: string;
  obstacle: string;
  /** What caught the obstacle: 'own' | 'other' | 'floor' | 'omni' | 'none'. */
  catch: string;
  distance: number;
  /** The angle of the obstacle off the drone's heading, degrees. */
  offNose: number;
}

const m = (v: number | null | undefined) => `${fixed(v, 1)} m`;
const s = (v: number | null | undefined) => `${fixed(v, 1)} s`;

const UI_EN = {
  lessons: 'Lessons',
  progress: (done: number, all: number) => `${done} of ${all} done`,
  heading: (k: number, all: number, title: string) => `Lesson ${k} of ${all}: ${title}`,
  predict: 'Predict first',
  check: 'Check',
  yourGuess: 'Your guess (m)',
  play: '▶ Play and watch',
  skip: 'Go to the moment',
  flying: 'The core is flying the runs…',
  answered: (given: string) => `You said: ${given}. Now watch.`,
  right: 'Right.',
  wrong: 'Not this time.',
  theRun: 'The run',
  tryThis: 'Try this',
  next: 'Next lesson',
  close: 'Close lessons',
  done: '✓',
  again: 'The run was flown again with this setting: predict, then watch.',
  choices: 'Choices',
  at: (d: string, t: string) => `${d} m at ${t} s.`,
  badLesson: (id: string, ids: string[]) => `URL parameter lesson: no lesson "${id}" (one of ${ids.join(', ')})`,
};

/** The callout's words at the moment, from the step inspected. */
function causeEn(c: Cause): string {
  const off = `${fixed(c.offNose, 0)}° off its nose`;
  switch (c.catch) {
    case 'own':
      return `${c.drone}'s own lobe holds ${c.obstacle}, ${off}, heard at ${m(c.distance)}: a strong push.`;
    case 'other':
      return `${c.drone} is in ${c.obstacle}'s lobe, heard at ${m(c.distance)}: the other's push.`;
    case 'floor':
      return `${c.obstacle} is ${off}, outside ${c.drone}'s lobe: only the weak omni floor pushes.`;
    case 'omni':
      return `${c.drone} is pushed away from ${c.obstacle} in every direction, heard at ${m(c.distance)}.`;
    default:
      return `${c.obstacle} is out of ${c.drone}'s reach here, heard at ${m(c.distance)}.`;
  }
}

const closer = (f: LessonFacts) => {
  const [a, b] = f.min;
  return `${f.names[0]} ${m(a)}, ${f.names[1]} ${m(b)}`;
};
const inside = (f: LessonFacts, v: number | null | undefined) => (typeof v === 'number' && v < f.cd ? `inside the ${f.cd} m collision distance` : `outside the ${f.cd} m collision distance`);

/** One lesson's words. */
export interface LessonText {
  title: string;
  intro: (f: LessonFacts) => string;
  question: (f: LessonFacts) => string;
  /** The labels of the choices, by id (a number question has none). */
  choices?: Record<string, string>;
  explain: (f: LessonFacts) => string;
  tryThis: string;
}

const TEXTS_EN = {
  'one-field': {
    title: 'One field',
    intro: (f) =>
      `One drone flies past a hovering obstacle. FFP (left) pushes away from anything within ${m(f.ffpReach)}, the same in every direction: a disc. D-FFP (right) pushes hard only inside a lobe ahead of the drone (lobe factor ${fixed(f.dirFactor, 1)}) and weakly elsewhere (the omni floor, ${fixed(f.dirRatio, 2)}): the polar plot beside the panes is that pattern. Drag the obstacle around the drone and watch the push arrow R follow.`,
    question: () => 'In which pane does the drone pass closer to the obstacle?',
    choices: { left: 'FFP (left)', right: 'D-FFP (right)', same: 'About the same' },
    explain: (f) =>
      `Closest: ${closer(f)}. The obstacle sits off the drone's track, so for most of the pass it is outside D-FFP's lobe and only the floor pushes; FFP's disc pushes from the first moment it is in reach. A narrower field costs less detour (${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}) and passes closer.`,
    tryThis: 'Widen the lobe: lobe factor 2',
  },
  head: {
    title: 'Head-on (HO)',
    intro: () => 'Two drones fly at each other on one line. Predict, then watch: the lab pauses by itself at the closest approach.',
    question: () => 'Which pane passes closer?',
    choices: { left: 'FFP (left)', right: 'D-FFP (right)' },
    explain: (f) =>
      `${closer(f)}. In D-FFP each drone first has the other dead ahead, in its own lobe: a strong push brakes both and turns them round. Turned round, the lobe points away from the other drone and only the floor is left: they creep together to ${m(f.distance)} at ${s(f.time)}, ${inside(f, f.distance)}. FFP's disc never turns away, at the price of +${s(f.overhead[0])}.`,
    tryThis: 'Raise the omni floor to 0.30',
  },
  lobe: {
    title: "The lobe's width and floor",
    intro: () => 'CR90: two tracks crossing at right angles. The two sliders beside the polar plot are the two numbers of D-FFP that matter: the lobe factor (how narrow the lobe) and the omni floor (how hard it pushes outside the lobe).',
    question: (f) => `At lobe factor ${fixed(f.dirFactor, 1)} and omni floor ${fixed(f.dirRatio, 2)}, how close will the D-FFP drones pass, in metres?`,
    explain: (f) =>
      `D-FFP passes ${m(f.min[1])} apart (${inside(f, f.min[1])}); FFP keeps ${m(f.min[0])}. Each drone sees the other off to its side, outside the lobe, so only the floor pushes until the very end. Now move the two sliders and find a setting that keeps ${f.cd} m: the run is flown again from the start each time, and this line says how close it passes.`,
    tryThis: 'Omni floor 0.25',
  },
  crossings: {
    title: 'Crossings and the take-over',
    intro: (f) => `${f.scenario}: predict which protocol pays more, then watch the closest approach. "Try this" moves on to the next case (SD45, OD45, TO).`,
    question: (f) => `In ${f.scenario}, which protocol adds more time to the mission (overhead against flying with no avoidance)?`,
    choices: { left: 'FFP (left)', right: 'D-FFP (right)' },
    explain: (f) =>
      `Overhead: ${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}; closest ${closer(f)}. FFP pushes from ${m(f.ffpReach)} in every direction, so it starts its detour early and wide; D-FFP reacts to what is ahead.`,
    tryThis: 'The next case',
  },
  vertical: {
    title: 'Vertical avoidance (3D)',
    intro: () => 'Only uav1 avoids; the others climb and descend across its track. The side view under each pane shows altitude along its track, with D-FFP\'s virtual floor and ceiling as a band: D-FFP may push up and down, but only inside it.',
    question: () => "In which pane does uav1 finish later?",
    choices: { left: 'FFP (left)', right: 'D-FFP (right)' },
    explain: (f) =>
      `Overhead: ${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}. FFP pushes only sideways: dead ahead there is no sideways part, and uav1 waits. D-FFP goes over and under between its virtual floor and ceiling; its closest approach is ${m(f.distance)} at ${s(f.time)}.`,
    tryThis: 'Raise the omni floor to 0.5',
  },
  crowds: {
    title: 'Crowds',
    intro: (f) => `${f.drones} drones on random missions. FFP's wide fields make stand-offs; D-FFP's narrow ones let drones slip past each other, sometimes too close.`,
    question: (f) => `With ${f.drones} drones, which protocol has more possible collisions (pairs closer than ${f.cd} m)?`,
    choices: { left: 'FFP (left)', right: 'D-FFP (right)', same: 'The same' },
    explain: (f) =>
      `Possible collisions: ${f.names[0]} ${f.collisions[0]}, ${f.names[1]} ${f.collisions[1]}; closest ${closer(f)}; overhead ${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}. The lab paused at ${f.names[f.pane]}'s closest pair, ${m(f.distance)} at ${s(f.time)}.`,
    tryThis: 'Twice the crowd: 50 drones',
  },
  beyond: {
    title: 'Beyond the thesis',
    intro: () => 'Head-on is where D-FFP loses separation. SD-FFP (ours) adds a protected core round each drone and reacts to the closing speed; ORCA plans velocities that stay clear for a few seconds.',
    question: (f) => `Does ${f.names[1]} keep the ${f.cd} m collision distance in head-on?`,
    choices: { yes: 'Yes', no: 'No' },
    explain: (f) => `Closest: ${closer(f)}. ${f.names[0]} passes ${inside(f, f.min[0])}; ${f.names[1]} ${inside(f, f.min[1])}.`,
    tryThis: 'ORCA in the right pane',
  },
} satisfies Record<string, LessonText>;

/** The lessons' buttons and headings, as the English ones (the same keys). */
type LessonUi = typeof UI_EN;

const UI_ES: LessonUi = {
  lessons: 'Lecciones',
  progress: (done: number, all: number) => `${done} de ${all} hechas`,
  heading: (k: number, all: number, title: string) => `Lección ${k} de ${all}: ${title}`,
  predict: 'Predice primero',
  check: 'Comprobar',
  yourGuess: 'Tu predicción (m)',
  play: '▶ Reproducir y observar',
  skip: 'Ir al momento',
  flying: 'El núcleo está volando las ejecuciones…',
  answered: (given: string) => `Has dicho: ${given}. Ahora observa.`,
  right: '¡Correcto!',
  wrong: 'Esta vez no.',
  theRun: 'La ejecución',
  tryThis: 'Prueba esto',
  next: 'Siguiente lección',
  close: 'Cerrar las lecciones',
  done: '✓',
  again: 'Se ha volado de nuevo la ejecución con este ajuste: predice y después observa.',
  choices: 'Opciones',
  at: (d: string, t: string) => `${d} m a los ${t} s.`,
  badLesson: (id: string, ids: string[]) => `Parámetro de la URL lesson: no hay ninguna lección «${id}» (una de ${ids.join(', ')})`,
};

function causeEs(c: Cause): string {
  const off = `a ${fixed(c.offNose, 0)}° de su morro`;
  switch (c.catch) {
    case 'own':
      return `El propio lóbulo de ${c.drone} tiene a ${c.obstacle}, ${off}, oído a ${m(c.distance)}: un empuje fuerte.`;
    case 'other':
      return `${c.drone} está en el lóbulo de ${c.obstacle}, oído a ${m(c.distance)}: empuja el campo del otro.`;
    case 'floor':
      return `${c.obstacle} está a ${fixed(c.offNose, 0)}° del morro de ${c.drone}, fuera de su lóbulo: solo empuja el débil suelo omnidireccional.`;
    case 'omni':
      return `${c.drone} es empujado lejos de ${c.obstacle} en todas las direcciones, oído a ${m(c.distance)}.`;
    default:
      return `${c.obstacle} queda fuera del alcance de ${c.drone} aquí, oído a ${m(c.distance)}.`;
  }
}

const dentro = (f: LessonFacts, v: number | null | undefined) =>
  typeof v === 'number' && v < f.cd ? `por debajo de la distancia de colisión de ${f.cd} m` : `por encima de la distancia de colisión de ${f.cd} m`;
const izq = 'FFP (izquierda)';
const der = 'D-FFP (derecha)';

const TEXTS_ES: Record<keyof typeof TEXTS_EN, LessonText> = {
  'one-field': {
    title: 'Un campo',
    intro: (f) =>
      `Un dron pasa junto a un obstáculo que se mantiene quieto en el aire. FFP (izquierda) empuja lejos de todo lo que esté a menos de ${m(f.ffpReach)}, igual en todas las direcciones: un disco. D-FFP (derecha) solo empuja con fuerza dentro de un lóbulo delante del dron (factor del lóbulo ${fixed(f.dirFactor, 1)}) y débilmente en el resto (el suelo omnidireccional, ${fixed(f.dirRatio, 2)}): la gráfica polar junto a los paneles es ese patrón. Arrastra el obstáculo alrededor del dron y observa cómo lo sigue la flecha de repulsión R.`,
    question: () => '¿En qué panel pasa el dron más cerca del obstáculo?',
    choices: { left: izq, right: der, same: 'Más o menos igual' },
    explain: (f) =>
      `Máximo acercamiento: ${closer(f)}. El obstáculo está fuera de la ruta del dron, así que durante casi toda la pasada queda fuera del lóbulo de D-FFP y solo empuja el suelo; el disco de FFP empuja desde el primer momento en que está a su alcance. Un campo más estrecho cuesta menos rodeo (${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}) y pasa más cerca.`,
    tryThis: 'Ensancha el lóbulo: factor del lóbulo 2',
  },
  head: {
    title: 'De frente (HO)',
    intro: () => 'Dos drones vuelan el uno hacia el otro sobre la misma línea: una colisión frontal. Predice y después observa: el laboratorio se detiene solo en el máximo acercamiento.',
    question: () => '¿Qué panel pasa más cerca?',
    choices: { left: izq, right: der },
    explain: (f) =>
      `${closer(f)}. En D-FFP cada dron tiene primero al otro justo delante, en su propio lóbulo: un empuje fuerte frena a los dos y los hace girar. Una vez girados, el lóbulo apunta lejos del otro dron y solo queda el suelo: se van acercando hasta ${m(f.distance)} a los ${s(f.time)}, ${dentro(f, f.distance)}. El disco de FFP empuja en todas las direcciones y nunca le da la espalda al otro, a costa de +${s(f.overhead[0])}.`,
    tryThis: 'Sube el suelo omnidireccional a 0,30',
  },
  lobe: {
    title: 'La anchura del lóbulo y el suelo',
    intro: () => 'CR90: dos rutas que se cruzan en ángulo casi recto. Los dos deslizadores junto a la gráfica polar son los dos números de D-FFP que importan: el factor del lóbulo (lo estrecho que es) y el suelo omnidireccional (cuánto empuja fuera del lóbulo).',
    question: (f) => `Con el factor del lóbulo a ${fixed(f.dirFactor, 1)} y el suelo omnidireccional a ${fixed(f.dirRatio, 2)}, ¿a cuántos metros pasarán los drones de D-FFP?`,
    explain: (f) =>
      `D-FFP pasa a ${m(f.min[1])} (${dentro(f, f.min[1])}); FFP mantiene ${m(f.min[0])}. Cada dron ve al otro de lado, fuera del lóbulo, así que solo empuja el suelo hasta el último momento. Ahora mueve los dos deslizadores y busca un ajuste que mantenga ${f.cd} m: la ejecución se vuela de nuevo desde el principio cada vez, y esta línea dice a qué distancia pasa.`,
    tryThis: 'Suelo omnidireccional 0,25',
  },
  crossings: {
    title: 'Cruces y adelantamiento',
    intro: (f) => `${f.scenario}: predice qué protocolo paga más y después observa el máximo acercamiento. «Prueba esto» pasa al caso siguiente (SD45, OD45, TO).`,
    question: (f) => `En ${f.scenario}, ¿qué protocolo añade más tiempo a la misión (sobrecarga de tiempo frente a volar sin evasión)?`,
    choices: { left: izq, right: der },
    explain: (f) =>
      `Sobrecarga de tiempo: ${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}; máximo acercamiento ${closer(f)}. FFP empuja desde ${m(f.ffpReach)} en todas las direcciones, así que empieza su rodeo pronto y abierto; D-FFP reacciona a lo que tiene delante.`,
    tryThis: 'El caso siguiente',
  },
  vertical: {
    title: 'Evasión vertical (3D)',
    intro: () => 'Solo uav1 evita; los demás suben y bajan cruzando su ruta. La vista lateral bajo cada panel muestra la altitud a lo largo de su ruta, con el suelo y el techo virtuales de D-FFP como una banda: D-FFP puede empujar hacia arriba y hacia abajo, pero solo dentro de ella.',
    question: () => '¿En qué panel termina uav1 más tarde?',
    choices: { left: izq, right: der },
    explain: (f) =>
      `Sobrecarga de tiempo: ${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}. FFP solo empuja hacia los lados: justo delante no hay componente lateral, y uav1 espera. D-FFP pasa por encima y por debajo entre su suelo y su techo virtuales; su máximo acercamiento es ${m(f.distance)} a los ${s(f.time)}.`,
    tryThis: 'Sube el suelo omnidireccional a 0,5',
  },
  crowds: {
    title: 'Multitudes',
    intro: (f) => `${f.drones} drones en misiones aleatorias. Los campos anchos de FFP provocan bloqueos; los estrechos de D-FFP dejan que los drones se esquiven, a veces demasiado cerca.`,
    question: (f) => `Con ${f.drones} drones, ¿qué protocolo tiene más posibles colisiones (parejas a menos de ${f.cd} m)?`,
    choices: { left: izq, right: der, same: 'Las mismas' },
    explain: (f) =>
      `Posibles colisiones: ${f.names[0]} ${f.collisions[0]}, ${f.names[1]} ${f.collisions[1]}; máximo acercamiento ${closer(f)}; sobrecarga de tiempo ${f.names[0]} +${s(f.overhead[0])}, ${f.names[1]} +${s(f.overhead[1])}. El laboratorio se detuvo en la pareja más cercana de ${f.names[f.pane]}, ${m(f.distance)} a los ${s(f.time)}.`,
    tryThis: 'El doble de drones: 50',
  },
  beyond: {
    title: 'Más allá de la tesis',
    intro: () => 'De frente es donde D-FFP pierde la separación. SD-FFP (nuestro) añade un núcleo protegido alrededor de cada dron y reacciona a la velocidad de aproximación; ORCA planifica velocidades que se mantienen libres durante unos segundos.',
    question: (f) => `¿Mantiene ${f.names[1]} la distancia de colisión de ${f.cd} m en el escenario de frente?`,
    choices: { yes: 'Sí', no: 'No' },
    explain: (f) => `Máximo acercamiento: ${closer(f)}. ${f.names[0]} pasa ${dentro(f, f.min[0])}; ${f.names[1]}, ${dentro(f, f.min[1])}.`,
    tryThis: 'ORCA en el panel derecho',
  },
};

/** Each language's lesson words (the tests read both). */
export const LESSON_TEXTS: Record<Lang, { ui: LessonUi; texts: Record<string, LessonText>; cause: (c: Cause) => string }> = {
  en: { ui: UI_EN, texts: TEXTS_EN, cause: causeEn },
  es: { ui: UI_ES, texts: TEXTS_ES, cause: causeEs },
};

/** The page's language's. */
export const UI: LessonUi = LESSON_TEXTS[lang()].ui;
export const TEXTS: Record<string, LessonText> = LESSON_TEXTS[lang()].texts;
/** The callout's words at the moment, from the step inspected. */
export const causeText = (c: Cause): string => LESSON_TEXTS[lang()].cause(c);
