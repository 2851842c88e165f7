import { describe, expect, it } from 'vitest';
import { exportFileName } from '../../src/ui/exportFileName';

describe('exportFileName', () => {
  it('names a file pathlab-<what>-<local date>.<extension>', () => {
    expect(exportFileName('video', 'mp4', new Date(2026, 0, 5, 23, 59))).toBe('pathlab-video-2026-01-05.mp4');
    expect(exportFileName('keyframes', 'csv', new Date(2026, 11, 16))).toBe('pathlab-keyframes-2026-12-16.csv');
  });
});
