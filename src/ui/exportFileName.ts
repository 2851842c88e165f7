/** The local date as YYYY-MM-DD. */
function isoDate(date: Date): string {
  const pad = (n: number): string => String(n).padStart(2, '0');
  return `${date.getFullYear()}-${pad(date.getMonth() + 1)}-${pad(date.getDate())}`;
}

/** The name an export is saved under: `pathlab-<what>-<date>.<extension>`, the date local (YYYY-MM-DD). */
export function exportFileName(what: string, extension: string, date: Date = new Date()): string {
  return `pathlab-${what}-${isoDate(date)}.${extension}`;
}
