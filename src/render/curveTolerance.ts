/** How far, device px, the curve's polyline may leave out a sample from the line drawn past it. */
export const CURVE_TOLERANCE_PX = 0.1;

/**
 * The tolerance the curve is drawn with, device px: CURVE_TOLERANCE_PX, or 0 to stroke every sample (the
 * reference the picture tests compare with, set through the test build's hook).
 */
export const curveTolerance = { devicePx: CURVE_TOLERANCE_PX };
