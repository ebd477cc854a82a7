// The background worker's constructor: a separate file in the served site.
export { default } from './worker?worker';
