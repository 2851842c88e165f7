// Dropping files: a file dropped on the canvas opens; one dropped anywhere else in the window must not
// make the browser navigate away from the user's work.

export interface FileDropOptions {
  /** A file was dropped on the canvas. */
  onFile(file: File): void;
  /** Files were dropped elsewhere in the window (and the browser's navigation to them was prevented). */
  onMissed(): void;
  /** Aborting it removes every listener added here. */
  signal: AbortSignal;
}

const hasFiles = (e: DragEvent): boolean => Array.from(e.dataTransfer?.types ?? []).includes('Files');

/** Listens for files dragged over and dropped on `canvas` (marked `pl-drop-target` while over it) and the window. */
export function listenForFileDrops(canvas: HTMLCanvasElement, options: FileDropOptions): void {
  const { signal } = options;
  const onCanvasOver = (e: DragEvent): void => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
    canvas.classList.add('pl-drop-target');
  };
  const onCanvasLeave = (): void => {
    canvas.classList.remove('pl-drop-target');
  };
  const onCanvasDrop = (e: DragEvent): void => {
    canvas.classList.remove('pl-drop-target');
    const file = e.dataTransfer?.files[0];
    if (!file) return;
    e.preventDefault();
    options.onFile(file);
  };
  const onWindowOver = (e: DragEvent): void => {
    if (hasFiles(e)) e.preventDefault();
  };
  const onWindowDrop = (e: DragEvent): void => {
    if (e.defaultPrevented || !hasFiles(e)) return;
    e.preventDefault();
    options.onMissed();
  };
  canvas.addEventListener('dragover', onCanvasOver, { signal });
  canvas.addEventListener('dragleave', onCanvasLeave, { signal });
  canvas.addEventListener('drop', onCanvasDrop, { signal });
  window.addEventListener('dragover', onWindowOver, { signal });
  window.addEventListener('drop', onWindowDrop, { signal });
}
