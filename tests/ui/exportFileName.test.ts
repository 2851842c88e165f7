import { describe, expect, it } from 'vitest';
import { exportFileName, localDate } from '../../src/ui/exportFileName';

describe('exportFileName', () => {
  it('refuses an empty or malformed kind or extension', () => {
    expect(() => exportFileName('', 'json')).toThrow(RangeError);
    expect(() => exportFileName('Document', 'json')).toThrow(RangeError);
    expect(() => exportFileName('-video', 'mp4')).toThrow(RangeError);
    expect(() => exportFileName('a--b', 'mp4')).toThrow(RangeError);
    expect(() => exportFileName('a/b', 'mp4')).toThrow(RangeError);
    expect(() => exportFileName('video', '')).toThrow(RangeError);
    expect(() => exportFileName('video', '.mp4')).toThrow(RangeError);
  });

  it('names a file pathlab-<what>-<local date>.<extension>', () => {
    expect(exportFileName('video', 'mp4', new Date(2026, 0, 5, 23, 59))).toBe('pathlab-video-2026-01-05.mp4');
    expect(exportFileName('keyframes', 'csv', new Date(2026, 11, 16))).toBe('pathlab-keyframes-2026-12-16.csv');
    expect(exportFileName('unreadable-autosave', 'txt', new Date(2027, 8, 30, 0, 0))).toBe(
      'pathlab-unreadable-autosave-2027-09-30.txt',
    );
  });

  it('dates by the local calendar day, at both ends of it', () => {
    expect(localDate(new Date(2026, 2, 1, 0, 0, 0))).toBe('2026-03-01');
    expect(localDate(new Date(2026, 1, 28, 23, 59, 59, 999))).toBe('2026-02-28');
  });

  it('names today when no date is given', () => {
    const before = localDate(new Date());
    const name = exportFileName('document', 'json');
    expect([before, localDate(new Date())].map((d) => `pathlab-document-${d}.json`)).toContain(name);
  });
});
