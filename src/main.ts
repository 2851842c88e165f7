// Wiring: builds the pieces and owns the one animation loop.
import './style.css';

const canvas = document.querySelector<HTMLCanvasElement>('#editor');
if (!canvas) throw new Error('Pathlab: the #editor canvas is missing from index.html');
const ctx = canvas.getContext('2d');
if (!ctx) throw new Error('Pathlab: this browser gives no 2D canvas context');

function resize(): void {
  const dpr = window.devicePixelRatio || 1;
  const { width, height } = canvas!.getBoundingClientRect();
  canvas!.width = Math.max(1, Math.round(width * dpr));
  canvas!.height = Math.max(1, Math.round(height * dpr));
}
new ResizeObserver(resize).observe(canvas);
resize();
