// The one naming rule for every file Pathlab offers for download: `pathlab-<what>-<date>.<extension>`.

/** What a file is, in a name: lowercase letters, digits and single hyphens ("document", "unreadable-autosave"). */
const WHAT = /^[a-z0-9]+(?:-[a-z0-9]+)*$/;

/** `date` in local time as YYYY-MM-DD (the calendar day the user sees, not UTC's). */
export function localDate(date: Date): string {
  const pad = (n: number): string => String(n).padStart(2, '0');
  return `${String(date.getFullYear())}-${pad(date.getMonth() + 1)}-${pad(date.getDate())}`;
}

/**
 * The name an export is saved under: `pathlab-<what>-<date>.<extension>`, the date local time as
 * YYYY-MM-DD (`localDate`), today unless given.
 * @throws RangeError when `what` or `extension` is not lowercase letters, digits and inner hyphens.
 */
export function exportFileName(what: string, extension: string, date: Date = new Date()): string {
  if (!WHAT.test(what))
    throw new RangeError(`An export's kind must be lowercase words joined by hyphens, not “${what}”.`);
  if (!/^[a-z0-9]+$/.test(extension))
    throw new RangeError(`An export's extension must be lowercase, not “${extension}”.`);
  return `pathlab-${what}-${localDate(date)}.${extension}`;
}
